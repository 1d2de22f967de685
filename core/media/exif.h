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
 * The EXIF Orientation tag (TIFF 6.0 tag 274 = 0x0112, Exif 2.32
 * section 4.6.4) from a JPEG APP1 segment or a bare TIFF header: I/O-free,
 * bounded, every offset checked.
 */

#ifndef LM_EXIF_H
#define LM_EXIF_H

#include <stddef.h>

/*
 * Orientation values (Exif 2.32 table 4.6.4): where the stored image's
 * row 0 and column 0 are on the displayed image.
 */
#define EXIF_ORIENT_NORMAL	1	/* row 0 top, column 0 left */
#define EXIF_ORIENT_MIRROR_H	2	/* row 0 top, column 0 right */
#define EXIF_ORIENT_ROT180	3	/* row 0 bottom, column 0 right */
#define EXIF_ORIENT_MIRROR_V	4	/* row 0 bottom, column 0 left */
#define EXIF_ORIENT_TRANSPOSE	5	/* row 0 left, column 0 top */
#define EXIF_ORIENT_ROT90	6	/* row 0 right, column 0 top: cw */
#define EXIF_ORIENT_TRANSVERSE	7	/* row 0 right, column 0 bottom */
#define EXIF_ORIENT_ROT270	8	/* row 0 left, column 0 bottom: ccw */

/* The most IFD0 entries looked at; real files have a dozen or two. */
#define EXIF_MAX_ENTRIES	1024

/*
 * Find the Orientation tag in IFD0. buf holds either an APP1 payload
 * (starting "Exif\0\0", after the segment length) or the TIFF header
 * itself ("II*\0" or "MM\0*", as in PNG eXIf and WebP EXIF chunks).
 * Returns 0 with *orientation 1..8 (1 when the tag is absent), or -1
 * with the reason in err if the data is malformed or the value is not
 * 1..8; *orientation is then 1.
 */
int	exif_orientation(const void *buf, size_t len, int *orientation,
	    char *err, size_t errlen);

/* 1 if the orientation swaps width and height (5..8), else 0. */
int	exif_swaps_axes(int orientation);

#endif
