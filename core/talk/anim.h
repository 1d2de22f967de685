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
 * Speech to a FAP track: visemes with two-viseme coarticulation, the
 * mouth as low-level FAPs, blinks, head motion, eyebrows, emoticons.
 */

#ifndef LM_ANIM_H
#define LM_ANIM_H

#include <stddef.h>
#include <stdint.h>

#include "fap.h"
#include "speech.h"

#define ANIM_FPS_MIN		10
#define ANIM_FPS_MAX		25
#define ANIM_FPS_DEFAULT	25
#define ANIM_EMOTICONS_MAX	64

enum anim_emo {
	ANIM_EMO_JOY = 1,	/* :) :-) :D =) */
	ANIM_EMO_SADNESS,	/* :( :-( :'( */
	ANIM_EMO_SURPRISE,	/* :o :O :-o :-O */
	ANIM_EMO_WINK		/* ;) ;-) ;D: one eyelid, a little joy */
};

struct anim_emoticon {
	int	type;		/* ANIM_EMO_* */
	int	pos;		/* code points into the stripped text */
};

struct anim_opts {
	int		 fps;		/* ANIM_FPS_MIN..ANIM_FPS_MAX */
	uint32_t	 seed;		/* blinks and head sway */
	int		 blinks;	/* 1: blink every 2 to 6 s */
	int		 head;		/* 1: sway, nods; 3 degrees */
	int		 brows;		/* 1: up on stress */
	const char	*name;		/* NULL: "livemail" */
};

/* 25 fps, seed 1, blinks, head motion and eyebrows on. */
void	anim_opts_init(struct anim_opts *o);

/*
 * Removes the emoticons from text (UTF-8) into out, so they are not
 * spoken, and lists them in emo (at most maxemo; more are removed but
 * not listed) with their position in out. An emoticon is one of the
 * forms above, not followed by a letter or digit ("10:30", "http://"
 * and "Note:Do" are text). -1 with a reason if out is too small.
 */
int	anim_strip_emoticons(const char *text, char *out, size_t outlen,
	    struct anim_emoticon *emo, size_t maxemo, size_t *nemo,
	    char *err, size_t errlen);

/*
 * The FAP track for speech sr at o->fps (frame i at i / fps seconds,
 * ceil(duration * fps) frames, so the track lasts as long as the audio).
 * Every frame sets the same FAPs: 1 (viseme_select1/2 and blend, the
 * next viseme anticipated), 2 when there are emoticons, the inner and
 * outer lips and jaw (3-13, 16, 17, 51-60) driven from the phonemes,
 * eyelids 19-22, eyebrows 31-36, head 48-50. fs is freed with
 * fap_stream_free(). -1 with a reason on bad options.
 */
int	anim_build(const struct speech_result *sr,
	    const struct anim_emoticon *emo, size_t nemo,
	    const struct anim_opts *o, struct fap_stream *fs, char *err,
	    size_t errlen);

/* The viseme a frame shows most: select1 if blend >= 32, else select2. */
int	anim_frame_viseme(const struct fap_frame *f);

/*
 * Inner-lip opening at the middle of the mouth in MNS units/1024:
 * open_jaw - lower_t_midlip - raise_b_midlip (the neutral mouth is
 * closed, Annex C). <= 0: the lips touch.
 */
int	anim_lip_gap(const struct fap_frame *f);

/* 1 if the lips are rounded: corners drawn in and the lips pushed out. */
int	anim_lips_rounded(const struct fap_frame *f);

#endif
