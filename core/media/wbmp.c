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
 * WBMP type 0 writer and reader (WAP-237-WAEMT-20010515-a, and before it
 * the WAE Specification 1.1 of 1999, chapter "WBMP"): a multi-byte
 * TypeField (0), a FixHeaderField byte (0: no extension headers),
 * multi-byte width and height, then the rows top to bottom, each packed
 * leftmost pixel in the most significant bit and 0-padded to a byte.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wbmp.h"
#include "wbuf.h"

/* A multi-byte integer takes 7 bits a byte; 4 bytes reach 2^28. */
#define WBMP_MBINT_MAX_BYTES	4

/* Luma (ITU-R BT.601 weights) of pixel x, alpha composited over white. */
static int
wbmp_luma(const struct image *im, const uint8_t *row, int x)
{
	const uint8_t	*p = row + (size_t)x * (size_t)im->channels;
	int		 y, a;

	if (im->channels >= 3)
		y = (299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000;
	else
		y = p[0];
	if (im->channels == 2 || im->channels == 4) {
		a = p[im->channels - 1];
		y = (y * a + 255 * (255 - a) + 127) / 255;
	}
	return y;
}

/* Round-to-nearest division by 16 that is symmetric around zero. */
static int
wbmp_div16(int v)
{
	return v >= 0 ? (v + 8) / 16 : -((-v + 8) / 16);
}

int
wbmp_encode(const struct image *im, int flags, uint8_t **out,
    size_t *outlen, char *err, size_t errlen)
{
	struct wbuf	 b;
	int		*cur, *nxt, *tmp;
	uint8_t		*bits;
	size_t		 rowbytes;
	int		 x, y, dir, v, e, white;

	*out = NULL;
	*outlen = 0;
	if (im->px == NULL || im->w <= 0 || im->h <= 0 ||
	    im->w > WBMP_MAX_DIM || im->h > WBMP_MAX_DIM ||
	    im->channels < 1 || im->channels > 4 ||
	    im->stride < (size_t)im->w * (size_t)im->channels) {
		snprintf(err, errlen, "wbmp: bad image");
		return -1;
	}
	rowbytes = ((size_t)im->w + 7) / 8;
	/* Error rows carry one guard cell on each side. */
	cur = calloc((size_t)im->w + 2, sizeof(*cur));
	nxt = calloc((size_t)im->w + 2, sizeof(*nxt));
	bits = calloc(rowbytes, 1);
	if (cur == NULL || nxt == NULL || bits == NULL) {
		free(cur);
		free(nxt);
		free(bits);
		snprintf(err, errlen, "wbmp: out of memory");
		return -1;
	}
	wbuf_init(&b);
	wbuf_uintvar(&b, 0);		/* TypeField: type 0 */
	wbuf_addc(&b, 0);		/* FixHeaderField: no ext headers */
	wbuf_uintvar(&b, (uint32_t)im->w);
	wbuf_uintvar(&b, (uint32_t)im->h);
	for (y = 0; y < im->h; y++) {
		const uint8_t	*row = im->px + (size_t)y * im->stride;

		memset(bits, 0, rowbytes);
		memset(nxt, 0, ((size_t)im->w + 2) * sizeof(*nxt));
		/*
		 * Floyd-Steinberg (1976) weights 7, 3, 5, 1 sixteenths, in
		 * serpentine order so the error does not drift to one side.
		 * Errors are kept in sixteenths of a grey level.
		 */
		dir = (y % 2 == 0) ? 1 : -1;
		for (x = dir > 0 ? 0 : im->w - 1; x >= 0 && x < im->w;
		    x += dir) {
			v = wbmp_luma(im, row, x);
			if (!(flags & WBMP_F_THRESHOLD))
				v += wbmp_div16(cur[x + 1]);
			white = v >= 128;
			if (white)
				bits[x / 8] |= 0x80 >> (x % 8);
			if (flags & WBMP_F_THRESHOLD)
				continue;
			e = v - (white ? 255 : 0);
			cur[x + 1 + dir] += 7 * e;
			nxt[x + 1 - dir] += 3 * e;
			nxt[x + 1] += 5 * e;
			nxt[x + 1 + dir] += e;
		}
		wbuf_add(&b, bits, rowbytes);
		tmp = cur;
		cur = nxt;
		nxt = tmp;
	}
	free(cur);
	free(nxt);
	free(bits);
	if (wbuf_finish(&b, out, outlen) == -1) {
		snprintf(err, errlen, "wbmp: out of memory");
		return -1;
	}
	return 0;
}

static int
wbmp_read_mbint(const uint8_t **p, const uint8_t *end, uint32_t *v)
{
	int	n;

	*v = 0;
	for (n = 0; n < WBMP_MBINT_MAX_BYTES; n++) {
		if (*p >= end)
			return -1;
		*v = (*v << 7) | (**p & 0x7f);
		if ((*(*p)++ & 0x80) == 0)
			return 0;
	}
	return -1;
}

int
wbmp_parse(const void *buf, size_t len, struct image *im, char *err,
    size_t errlen)
{
	const uint8_t	*p = buf, *end = p + len;
	uint32_t	 type, w, h;
	size_t		 rowbytes;
	int		 x, y;

	memset(im, 0, sizeof(*im));
	if (len == 0 || buf == NULL) {
		snprintf(err, errlen, "wbmp: empty file");
		return -1;
	}
	if (wbmp_read_mbint(&p, end, &type) == -1) {
		snprintf(err, errlen, "wbmp: truncated or overlong type");
		return -1;
	}
	if (type != 0) {
		snprintf(err, errlen, "wbmp: type %u, only type 0 is "
		    "supported", type);
		return -1;
	}
	if (p >= end) {
		snprintf(err, errlen, "wbmp: truncated header");
		return -1;
	}
	/*
	 * FixHeaderField: bit 7 announces extension headers, bits 6-5 their
	 * type, 4-0 are reserved; type 0 uses none of them.
	 */
	if (*p++ != 0) {
		snprintf(err, errlen, "wbmp: extension headers or reserved "
		    "bits set (FixHeaderField 0x%02x)", p[-1]);
		return -1;
	}
	if (wbmp_read_mbint(&p, end, &w) == -1 ||
	    wbmp_read_mbint(&p, end, &h) == -1) {
		snprintf(err, errlen, "wbmp: truncated or overlong size");
		return -1;
	}
	if (w == 0 || h == 0 || w > WBMP_MAX_DIM || h > WBMP_MAX_DIM) {
		snprintf(err, errlen, "wbmp: size %ux%u out of range (1 to "
		    "%d)", w, h, WBMP_MAX_DIM);
		return -1;
	}
	rowbytes = ((size_t)w + 7) / 8;
	if ((size_t)(end - p) != rowbytes * h) {
		snprintf(err, errlen, "wbmp: %zu bytes of data for %ux%u, "
		    "want %zu", (size_t)(end - p), w, h, rowbytes * h);
		return -1;
	}
	if (image_alloc(im, (int)w, (int)h, 1) == -1) {
		snprintf(err, errlen, "wbmp: out of memory");
		return -1;
	}
	for (y = 0; y < (int)h; y++, p += rowbytes)
		for (x = 0; x < (int)w; x++)
			im->px[(size_t)y * im->stride + (size_t)x] =
			    (p[x / 8] & (0x80 >> (x % 8))) ? 255 : 0;
	return 0;
}
