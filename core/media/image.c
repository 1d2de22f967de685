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

/* Allocation helpers for struct image. */

#include <stdlib.h>
#include <string.h>

#include "image.h"

int
image_alloc(struct image *im, int w, int h, int channels)
{
	memset(im, 0, sizeof(*im));
	if (w <= 0 || h <= 0 || w > IMAGE_MAX_DIM || h > IMAGE_MAX_DIM ||
	    channels < 1 || channels > 4)
		return -1;
	im->stride = (size_t)w * (size_t)channels;
	if ((im->px = calloc((size_t)h, im->stride)) == NULL)
		return -1;
	im->w = w;
	im->h = h;
	im->channels = channels;
	return 0;
}

void
image_free(struct image *im)
{
	free(im->px);
	memset(im, 0, sizeof(*im));
}

int
image_copy(struct image *dst, const struct image *src)
{
	if (image_alloc(dst, src->w, src->h, src->channels) == -1)
		return -1;
	for (int y = 0; y < src->h; y++)
		memcpy(dst->px + (size_t)y * dst->stride,
		    src->px + (size_t)y * src->stride,
		    (size_t)src->w * (size_t)src->channels);
	return 0;
}
