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
 * Photo decoding from memory (libavformat, libavcodec, libswscale) to
 * RGB as displayed, JPEG encoding of a cleaned copy, and scaling.
 */

#ifndef LM_PHOTO_H
#define LM_PHOTO_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"
#include "photo_probe.h"

/*
 * Decode the photo in buf (JPEG, PNG, GIF first frame, BMP, WebP) into
 * rgb, a new 3-channel image as displayed: transparency composited over
 * white and the EXIF orientation applied, so rgb is info->display_w x
 * info->display_h. photo_probe() runs first, so nothing is allocated
 * for a photo whose header is refused, and the decoder may not allocate
 * more than the probed size. Returns PHOTO_OK, PHOTO_ERR_INPUT (the
 * bytes are refused: truncated, corrupt, not an image, too large) or
 * PHOTO_ERR_SYSTEM (out of memory, decoder missing), with the reason in
 * err. info may be NULL. Sets no global state: the caller chooses how
 * loud libav* logs (av_log_set_level()).
 */
int	photo_decode(const void *buf, size_t len, struct image *rgb,
	    struct photo_info *info, char *err, size_t errlen);

/*
 * Encode a 1-, 3- or 4-channel image (alpha ignored) as a baseline JFIF
 * JPEG with libavcodec's mjpeg encoder, quality 1..100 (a libjpeg-like
 * scale). No EXIF or other metadata is written: this is how photos are
 * stored stripped of camera and GPS data. *out is malloc'd; free it.
 * Returns PHOTO_OK or PHOTO_ERR_SYSTEM with the reason in err.
 */
int	photo_encode_jpeg(const struct image *im, int quality, uint8_t **out,
	    size_t *outlen, char *err, size_t errlen);

/*
 * Resample src to a new w x h image dst with the same channels (1, 3 or
 * 4): area averaging when shrinking, bilinear when enlarging. -1 on bad
 * arguments or allocation failure.
 */
int	photo_scale(const struct image *src, int w, int h, struct image *dst);

/*
 * Apply an EXIF orientation (1..8, see exif.h) to src, giving a new
 * image dst as it is meant to be displayed. -1 on failure.
 */
int	photo_orient(const struct image *src, int orientation,
	    struct image *dst);

#endif
