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
 * Video files with sound: 3GP for MMS (H.263 baseline + AMR-NB, 3GPP
 * TS 26.244) and MP4 for the web (H.264 + AAC, moov first), through
 * libavcodec, libavformat, libswscale, libswresample and opencore-amrnb.
 *
 * libav* report warnings through av_log(); a program that wants them
 * quiet calls av_log_set_level() itself (the library sets no globals).
 */

#ifndef LM_VIDEO_ENC_H
#define LM_VIDEO_ENC_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"

enum video_kind {
	VIDEO_3GP,	/* H.263 + AMR-NB 8 kHz mono 12.2 kbit/s */
	VIDEO_MP4	/* H.264 (libx264) yuv420p + AAC, faststart */
};

#define VIDEO_ENC_MAX_FPS	30
#define VIDEO_ENC_MAX_RATE	192000	/* input PCM rate limit, Hz */
/* Frames that run ahead of the audio are held up to this many bytes. */
#define VIDEO_ENC_MAX_QUEUE	(32u * 1024 * 1024)

struct video_enc;

/*
 * Start writing a kind file to path: w x h pixels (VIDEO_3GP: an H.263
 * size, 128x96, 176x144 or 352x288; VIDEO_MP4: 16 to 4096, odd sizes
 * rounded down to even), fps frames a second (1 to VIDEO_ENC_MAX_FPS),
 * speech arriving as 16-bit mono PCM at pcm_rate Hz. With pcm_rate 0 no
 * audio is expected: the sound track is silence as long as the frames.
 * NULL and a reason in err on bad arguments or when path cannot be
 * created.
 */
struct video_enc	*video_enc_open(enum video_kind kind, int w, int h,
			    int fps, int pcm_rate, const char *path,
			    char *err, size_t errlen);

/*
 * Add the next frame (1, 3 or 4 channels; alpha ignored; scaled to the
 * file's size when it differs). Frame i is encoded once the audio given
 * so far reaches its middle, (i + 0.5) / fps; until then it is held, so
 * give the audio first (or along) to keep memory flat. -1 and a reason
 * in err on failure, after which only video_enc_close and
 * video_enc_abort work.
 */
int	video_enc_frame(struct video_enc *enc, const struct image *frame,
	    char *err, size_t errlen);

/*
 * As video_enc_frame, for a frame that like (a video of the same size)
 * took last: its converted picture is shared, not converted again.
 * Where like is NULL or of another size, frame is converted.
 */
int	video_enc_frame_like(struct video_enc *enc,
	    const struct video_enc *like, const struct image *frame,
	    char *err, size_t errlen);

/*
 * Add n samples of speech (any number per call; resampled to 8 kHz for
 * AMR-NB, kept or taken to 44.1 kHz for AAC). -1 and a reason in err.
 */
int	video_enc_audio(struct video_enc *enc, const int16_t *pcm, size_t n,
	    char *err, size_t errlen);

/*
 * Finish the file and free enc. The video is cut or padded (the last
 * frame repeated) to round(audio seconds * fps) frames, so both tracks
 * last as long as the speech within half a frame. The same calls give a
 * byte-identical file. -1 and a reason in err (the file is then removed).
 */
int	video_enc_close(struct video_enc *enc, char *err, size_t errlen);

/*
 * FFmpeg's AAC coder for the files opened from now on: "fast" (the
 * default), or "twoloop" (FFmpeg's own default, 20 times the CPU) for
 * a bench to compare. NULL: the default.
 */
void	video_enc_aac_coder(const char *name);

/* Free enc and remove its unfinished file. */
void	video_enc_abort(struct video_enc *enc);

#endif
