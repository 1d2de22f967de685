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
 * WBMP type 0 (WAP-237-WAEMT, Wireless Application Environment Media
 * Types, chapter "WBMP"), the still image of WML 1.x phones: 1 bit per
 * pixel, 1 white and 0 black. A writer with Floyd-Steinberg dithering
 * and an I/O-free reader.
 */

#ifndef LM_WBMP_H
#define LM_WBMP_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"

/* The reader's limit on either dimension (phones show ~100 px). */
#define WBMP_MAX_DIM	IMAGE_MAX_DIM

#define WBMP_F_THRESHOLD	0x01	/* no dithering: luma < 128 black */

/*
 * Encode im (1 gray, 2 gray + alpha, 3 RGB, 4 RGBA; alpha composited
 * over white) as WBMP type 0 into a malloc'd buffer (*out, *outlen; the
 * caller frees it). Luma per ITU-R BT.601, dithered by Floyd-Steinberg
 * error diffusion unless WBMP_F_THRESHOLD. Returns 0, or -1 with err.
 */
int	wbmp_encode(const struct image *im, int flags, uint8_t **out,
	    size_t *outlen, char *err, size_t errlen);

/*
 * Parse a WBMP type 0 file from buf into a new 1-channel image (0 black,
 * 255 white; free with image_free()). The header and the dimensions are
 * checked before anything is allocated; a short or over-long file,
 * another type, extension headers and dimensions above WBMP_MAX_DIM are
 * refused. Returns 0, or -1 with a reason in err.
 */
int	wbmp_parse(const void *buf, size_t len, struct image *im, char *err,
	    size_t errlen);

#endif
