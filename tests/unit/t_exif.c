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
 * Unit tests of core/media/exif.c: both byte orders, every value, every
 * refusal.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "exif.h"
#include "tap.h"

static void
put16(uint8_t *p, int big, unsigned v)
{
	p[big ? 0 : 1] = (uint8_t)(v >> 8);
	p[big ? 1 : 0] = (uint8_t)v;
}

static void
put32(uint8_t *p, int big, uint32_t v)
{
	int	i;

	for (i = 0; i < 4; i++)
		p[big ? i : 3 - i] = (uint8_t)(v >> (24 - 8 * i));
}

/*
 * "Exif\0\0" (if prefix), a TIFF header and IFD0 with an unrelated tag
 * (ImageWidth) and the Orientation tag of the given type and value.
 */
static size_t
mkexif(uint8_t *b, int big, int prefix, unsigned type, uint32_t count,
    uint32_t value)
{
	uint8_t	*t = b;
	size_t	 n = 0;

	if (prefix) {
		memcpy(b, "Exif\0\0", 6);
		t = b + 6;
		n = 6;
	}
	memcpy(t, big ? "MM" : "II", 2);
	put16(t + 2, big, 42);
	put32(t + 4, big, 8);
	put16(t + 8, big, 2);
	put16(t + 10, big, 0x0100);	/* ImageWidth SHORT 1 = 64 */
	put16(t + 12, big, 3);
	put32(t + 14, big, 1);
	put16(t + 18, big, 64);
	put16(t + 20, big, 0);
	put16(t + 22, big, 0x0112);
	put16(t + 24, big, type);
	put32(t + 26, big, count);
	if (type == 4)
		put32(t + 30, big, value);
	else {
		put16(t + 30, big, value);
		put16(t + 32, big, 0);
	}
	put32(t + 34, big, 0);		/* no IFD1 */
	return n + 38;
}

static void
bad(const uint8_t *b, size_t n, const char *want, const char *name)
{
	char	err[256] = "";
	int	o = 7, r;

	r = exif_orientation(b, n, &o, err, sizeof(err));
	tap_ok(r == -1 && o == 1 && strstr(err, want) != NULL, "refuses %s",
	    name);
	if (!(r == -1 && o == 1 && strstr(err, want) != NULL))
		tap_diag("r %d o %d err \"%s\", want \"%s\"", r, o, err, want);
}

int
main(void)
{
	uint8_t	b[256];
	char	err[256];
	size_t	n, k;
	int	big, prefix, v, o, r, ok;

	for (big = 0; big <= 1; big++)
		for (prefix = 0; prefix <= 1; prefix++) {
			ok = 1;
			for (v = 1; v <= 8; v++) {
				n = mkexif(b, big, prefix, 3, 1, (uint32_t)v);
				r = exif_orientation(b, n, &o, err,
				    sizeof(err));
				if (r != 0 || o != v)
					ok = 0;
			}
			tap_ok(ok, "orientations 1..8, %s, %s", big ?
			    "big-endian (MM)" : "little-endian (II)", prefix ?
			    "APP1 payload" : "bare TIFF");
		}
	n = mkexif(b, 1, 1, 4, 1, 6);
	tap_ok(exif_orientation(b, n, &o, NULL, 0) == 0 && o == 6,
	    "Orientation as a LONG is read too");

	/* No Orientation tag: upright, not an error. */
	n = mkexif(b, 0, 1, 3, 1, 6);
	b[6 + 22] = 0x13;		/* tag 0x0113 */
	tap_ok(exif_orientation(b, n, &o, NULL, 0) == 0 && o == 1,
	    "absent tag gives 1");
	n = mkexif(b, 0, 0, 3, 1, 6);
	put16(b + 8, 0, 0);
	tap_ok(exif_orientation(b, n, &o, NULL, 0) == 0 && o == 1,
	    "empty IFD0 gives 1");

	bad(NULL, 0, "truncated", "no data");
	bad((const uint8_t *)"Exif\0\0II*", 9, "truncated", "short header");
	n = mkexif(b, 0, 0, 3, 1, 6);
	memcpy(b, "IM", 2);
	bad(b, n, "byte order", "a bad byte order mark");
	n = mkexif(b, 1, 0, 3, 1, 6);
	put16(b + 2, 1, 43);
	bad(b, n, "magic", "a bad TIFF magic");
	n = mkexif(b, 0, 0, 3, 1, 6);
	put32(b + 4, 0, 4000);
	bad(b, n, "outside", "an IFD0 offset past the end");
	put32(b + 4, 0, 0xffffffffu);
	bad(b, n, "outside", "an IFD0 offset of 2^32-1");
	put32(b + 4, 0, 4);
	bad(b, n, "outside", "an IFD0 offset inside the header");
	put32(b + 4, 0, (uint32_t)n - 1);
	bad(b, n, "outside", "an IFD0 offset one byte from the end");
	n = mkexif(b, 0, 0, 3, 1, 6);
	put16(b + 8, 0, 3);
	bad(b, n, "truncated", "more entries than bytes");
	put16(b + 8, 0, 65535);
	bad(b, n, "entries", "65535 entries");
	n = mkexif(b, 0, 0, 2, 1, 6);
	bad(b, n, "type", "Orientation as ASCII");
	n = mkexif(b, 0, 0, 3, 2, 6);
	bad(b, n, "count", "Orientation with count 2");
	n = mkexif(b, 1, 0, 3, 1, 0);
	bad(b, n, "not 1..8", "Orientation 0");
	n = mkexif(b, 1, 0, 3, 1, 9);
	bad(b, n, "not 1..8", "Orientation 9");

	/* Every prefix of a valid block is refused or read, never overrun. */
	n = mkexif(b, 1, 1, 3, 1, 8);
	ok = 1;
	for (k = 0; k < n; k++) {
		uint8_t	cut[64];

		memcpy(cut, b, k);
		r = exif_orientation(cut, k, &o, err, sizeof(err));
		if (r != -1 && !(r == 0 && o == 8 && k >= 6 + 34))
			ok = 0;
	}
	tap_ok(ok, "every truncation of a block is refused");

	tap_ok(!exif_swaps_axes(1) && !exif_swaps_axes(4) &&
	    exif_swaps_axes(5) && exif_swaps_axes(8) && !exif_swaps_axes(9),
	    "orientations 5..8 swap width and height");
	return tap_done();
}
