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
 * Animated GIF (GIF89a, CompuServe 1990) with giflib, written into
 * memory: one global palette, frame differencing, looping.
 */

#ifndef LM_GIF_ENC_H
#define LM_GIF_ENC_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"

#define GIF_ENC_LOOP_NONE	(-1)	/* no NETSCAPE2.0: play once */
#define GIF_ENC_LOOP_FOREVER	0	/* NETSCAPE2.0 loop count 0 */
#define GIF_ENC_MAX_FPS		50	/* delays >= 2 centiseconds */
#define GIF_ENC_MAX_BYTES	(64u * 1024 * 1024)	/* output limit */
/*
 * The global palette is built from the first frames: up to this many are
 * held (and at most GIF_ENC_PALETTE_BYTES of them) before any is written.
 */
#define GIF_ENC_PALETTE_FRAMES	12
#define GIF_ENC_PALETTE_BYTES	(4u * 1024 * 1024)

struct gif_enc;

/*
 * Start an animation of w x h frames at fps frames per second (1 to
 * GIF_ENC_MAX_FPS). loop is GIF_ENC_LOOP_NONE, GIF_ENC_LOOP_FOREVER or a
 * repeat count (1 to 65535). NULL and a reason in err on bad arguments or
 * out of memory.
 */
struct gif_enc	*gif_enc_open(int w, int h, int fps, int loop, char *err,
		    size_t errlen);

/*
 * Add a frame: w x h as given to gif_enc_open, 1 (gray), 3 (RGB) or 4
 * (RGBA, alpha ignored) channels. Only the rectangle that changed since
 * the previous frame is stored, with unchanged pixels in it transparent
 * (a pixel within about 3 % of the colour shown counts as unchanged); a
 * frame equal to the previous one lengthens its delay. Delays are in
 * centiseconds with the rounding error carried over, so n frames last
 * n / fps seconds within 5 ms. -1 and a reason in err on failure, after
 * which only gif_enc_close works.
 */
int	gif_enc_frame(struct gif_enc *enc, const struct image *frame,
	    char *err, size_t errlen);

/*
 * Finish and free enc. With out non-NULL, the GIF is returned in a new
 * buffer (*out, *len; the caller frees *out); with out NULL, the work is
 * discarded. -1 and a reason in err if no frame was given or an earlier
 * step failed (then *out is NULL).
 */
int	gif_enc_close(struct gif_enc *enc, uint8_t **out, size_t *len,
	    char *err, size_t errlen);

/*
 * Encode one image as a still GIF (no animation blocks), into a new
 * buffer (*out, *len; the caller frees *out). -1 and a reason in err.
 */
int	gif_enc_still(const struct image *im, uint8_t **out, size_t *len,
	    char *err, size_t errlen);

#endif
