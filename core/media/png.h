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
 * PNG (ISO/IEC 15948) encoding of a struct image through libavcodec's
 * png encoder: the texture beside face.wrl, the glb's image, stills.
 */

#ifndef LM_PNG_H
#define LM_PNG_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"

/*
 * Encode im as an 8-bit PNG of its own colour type (1 channel gray,
 * 2 gray + alpha, 3 RGB, 4 RGBA) into a malloc'd buffer (*out, *outlen;
 * the caller frees it). Chunks: IHDR, pHYs (square pixels), IDAT, IEND;
 * no gamma or colour-space chunks. The bytes depend only on the pixels
 * (and the libavcodec/zlib build). Returns 0, or -1 with a reason in err.
 */
int	png_encode(const struct image *im, uint8_t **out, size_t *outlen,
	    char *err, size_t errlen);

#endif
