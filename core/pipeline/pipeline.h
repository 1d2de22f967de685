/*
 * Copyright (c) 2026 The LiveMail authors
 *
 * Permission to use, copy, modify, and distribute this software for any
 * purpose with or without fee is hereby granted, provided that the above
 * copyright notice and this permission notice appear in all copies.
 *
 * THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 * WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 * MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 * ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 * WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 * ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 * OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.
 */

/*
 * The media pipeline of a message (DESIGN.md section 3): text to speech
 * to visemes and FAPs, or an external FAP stream, to deformed meshes to
 * rasterised frames to every output asked for, streaming frame by frame
 * so memory stays flat. `livemail say`, `livemail play` and the render
 * workers all call it.
 */

#ifndef LM_PIPELINE_H
#define LM_PIPELINE_H

#include <stddef.h>
#include <stdint.h>

#include "character.h"
#include "face_render.h"
#include "fap.h"
#include "speech.h"

#define PIPELINE_EBAD		(-2)	/* bad input (exit status 2) */
#define PIPELINE_MAX_OUTS	16
#define PIPELINE_VIDEO_FPS_MAX	25

enum pipeline_kind {
	PIPELINE_GIF = 0,
	PIPELINE_3GP,
	PIPELINE_MP4,
	PIPELINE_WAV,
	PIPELINE_FAP,
	PIPELINE_PNG,
	PIPELINE_WBMP,
	PIPELINE_FBA,		/* the binary FAP stream, livemail-fba(5) */
	PIPELINE_OGG,		/* the speech as Opus in Ogg */
	PIPELINE_M4A,		/* the speech as AAC in MP4 (the MP4's own) */
	PIPELINE_AMR,		/* the speech as AMR-NB (the 3GP's own) */
	PIPELINE_NKINDS
};

struct pipeline_out {
	enum pipeline_kind	 kind;
	const char		*path;
};

struct pipeline_opts {
	enum face_render_mode	 mode;
	int			 w, h;		/* 0 0: the photo's size */
	int			 fps;		/* say: 10..25 */
	struct speech_opts	 speech;
	uint32_t		 seed;		/* blinks and head motion */
	int			 whole_photo;	/* 1: not framed on the head */
	/* NULL, or called after each frame with frames done and total. */
	void			(*progress)(void *, size_t, size_t);
	void			*progress_arg;
};

struct pipeline_stats {
	double	t_speech, t_anim, t_frames, t_encode;	/* seconds */
	size_t	nframes;
	double	duration;				/* seconds */
};

/* The kind of an output by its file name's extension, or -1. */
int		 pipeline_kind_of(const char *path);
const char	*pipeline_kind_ext(enum pipeline_kind);
const char	*pipeline_kind_mime(enum pipeline_kind);

/*
 * Defaults: photo mode, 176x144, 12 fps, the speech defaults. At a size
 * of its own (w, h not 0) photo mode frames the head: the part of the
 * photo around it with the output's aspect, so the face fills the frame
 * instead of a whole photo shrunk between bars (whole_photo 1 turns this
 * off). At the photo's size (0 0) the whole photo shows, pixel for pixel.
 * 3GP is 176x144 whatever the size: when the frames differ, its own are
 * rendered at 176x144, framed the same way, never stretched.
 */
void	pipeline_opts_init(struct pipeline_opts *o);

/*
 * The framing of a head in a pw x ph photo for a w x h output: the
 * rectangle x, y, width, height in photo pixels (origin top left) with
 * the output's aspect (to the pixel), inside the photo, that shows the
 * head box (left, top, right, bottom; top of the skull to the chin) at
 * two thirds of its height, a fifth of the head above the skull, centred
 * across. Returns 1 with rect, 0 if that is the whole photo, -1 for an
 * empty box or size.
 */
int	pipeline_frame_rect(int pw, int ph, const double head[4], int w,
	    int h, int rect[4]);

/*
 * Speak text with character c into every output. Returns 0, -1 on a
 * runtime failure or PIPELINE_EBAD on bad input (text, voice, size),
 * with the reason in err. stats may be NULL. Calls speech_synth(): the
 * process must have run speech_init().
 */
int	pipeline_say(const struct character *c, const char *text,
	    const struct pipeline_opts *o, const struct pipeline_out *outs,
	    size_t nouts, struct pipeline_stats *stats, char *err,
	    size_t errlen);

/*
 * Play FAP stream fs on c: at the stream's own rate where the output
 * allows it (up to 25 fps), resampled otherwise; as long as the stream.
 */
int	pipeline_play(const struct character *c, const struct fap_stream *fs,
	    const struct pipeline_opts *o, const struct pipeline_out *outs,
	    size_t nouts, struct pipeline_stats *stats, char *err,
	    size_t errlen);

#endif
