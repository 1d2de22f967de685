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
 * An image in memory: 8-bit channels, interleaved, rows top to bottom.
 * Shared by the photo decoder, the rasteriser and the encoders.
 */

#ifndef LM_IMAGE_H
#define LM_IMAGE_H

#include <stddef.h>
#include <stdint.h>

struct image {
	int		 w, h;
	int		 channels;	/* 1 gray, 3 RGB, 4 RGBA */
	size_t		 stride;	/* bytes per row */
	uint8_t		*px;
};

/* Allocate a zeroed w x h image; -1 if too large or out of memory. */
int	image_alloc(struct image *im, int w, int h, int channels);
void	image_free(struct image *im);
/* Deep copy; -1 on allocation failure. */
int	image_copy(struct image *dst, const struct image *src);

#define IMAGE_MAX_DIM	8192

#endif
