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
 * EXIF Orientation: walk the TIFF header and IFD0 (TIFF 6.0 section 2,
 * Exif 2.32 section 4.5.4) with every offset checked against the buffer.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "err.h"
#include "exif.h"

#define EXIF_TAG_ORIENTATION	0x0112
#define EXIF_TYPE_SHORT		3
#define EXIF_TYPE_LONG		4

struct exif_tiff {
	const uint8_t	*p;
	size_t		 len;
	int		 big;	/* "MM": Motorola, big-endian */
};

static uint32_t
exif_u16(const struct exif_tiff *t, size_t off)
{
	const uint8_t	*q = t->p + off;

	return t->big ? (uint32_t)q[0] << 8 | q[1] : (uint32_t)q[1] << 8 | q[0];
}

static uint32_t
exif_u32(const struct exif_tiff *t, size_t off)
{
	const uint8_t	*q = t->p + off;

	if (t->big)
		return (uint32_t)q[0] << 24 | (uint32_t)q[1] << 16 |
		    (uint32_t)q[2] << 8 | q[3];
	return (uint32_t)q[3] << 24 | (uint32_t)q[2] << 16 |
	    (uint32_t)q[1] << 8 | q[0];
}

int
exif_orientation(const void *buf, size_t len, int *orientation, char *err,
    size_t errlen)
{
	struct exif_tiff	 t;
	const uint8_t		*p = buf;
	uint32_t		 ifd, n, i, type, count, v;
	size_t			 e;

	*orientation = EXIF_ORIENT_NORMAL;
	if (p == NULL)
		len = 0;
	if (len >= 6 && memcmp(p, "Exif\0\0", 6) == 0) {
		p += 6;
		len -= 6;
	}
	if (len < 8)
		return err_set(err, errlen, "EXIF: TIFF header truncated");
	t.p = p;
	t.len = len;
	if (memcmp(p, "II", 2) == 0)
		t.big = 0;
	else if (memcmp(p, "MM", 2) == 0)
		t.big = 1;
	else {
		return err_set(err, errlen, "EXIF: bad byte order mark");
	}
	if (exif_u16(&t, 2) != 42)
		return err_set(err, errlen, "EXIF: bad TIFF magic");
	ifd = exif_u32(&t, 4);
	if (ifd < 8 || ifd > len || len - ifd < 2) {
		err_set(err, errlen, "EXIF: IFD0 offset %u outside %zu bytes",
		    ifd, len);
		return -1;
	}
	n = exif_u16(&t, ifd);
	if (n > EXIF_MAX_ENTRIES) {
		err_set(err, errlen, "EXIF: IFD0 has %u entries (at most %d)",
		    n, EXIF_MAX_ENTRIES);
		return -1;
	}
	if ((len - ifd - 2) / 12 < n)
		return err_set(err, errlen, "EXIF: IFD0 truncated");
	for (i = 0; i < n; i++) {
		e = ifd + 2 + (size_t)i * 12;
		if (exif_u16(&t, e) != EXIF_TAG_ORIENTATION)
			continue;
		type = exif_u16(&t, e + 2);
		count = exif_u32(&t, e + 4);
		if (count != 1 || (type != EXIF_TYPE_SHORT &&
		    type != EXIF_TYPE_LONG)) {
			err_set(err, errlen, "EXIF: Orientation has type %u "
			    "count %u", type, count);
			return -1;
		}
		/* A single SHORT or LONG sits left-justified in the entry. */
		v = type == EXIF_TYPE_SHORT ? exif_u16(&t, e + 8) :
		    exif_u32(&t, e + 8);
		if (v < EXIF_ORIENT_NORMAL || v > EXIF_ORIENT_ROT270) {
			err_set(err, errlen, "EXIF: Orientation %u not 1..8",
			    v);
			return -1;
		}
		*orientation = (int)v;
		return 0;
	}
	return 0;
}

int
exif_swaps_axes(int orientation)
{
	return orientation >= EXIF_ORIENT_TRANSPOSE &&
	    orientation <= EXIF_ORIENT_ROT270;
}
