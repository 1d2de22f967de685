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
 * Photo header sniffer: the format, the pixel dimensions and the EXIF
 * orientation from the bytes alone, before any pixel buffer exists, so
 * that a decompression bomb is refused at the cost of a header read.
 */

#ifndef LM_PHOTO_PROBE_H
#define LM_PHOTO_PROBE_H

#include <stddef.h>

#define PHOTO_MAX_BYTES	(10 * 1024 * 1024)
#define PHOTO_MIN_DIM	32
#define PHOTO_MAX_DIM	4096

/* Return values of the photo functions. */
#define PHOTO_OK	0
#define PHOTO_ERR_INPUT	(-1)	/* the bytes are not an acceptable photo */
#define PHOTO_ERR_SYSTEM (-2)	/* out of memory, codec missing */

enum photo_format {
	PHOTO_FORMAT_NONE = 0,
	PHOTO_FORMAT_JPEG,	/* ITU-T T.81, JFIF / Exif */
	PHOTO_FORMAT_PNG,	/* ISO/IEC 15948 */
	PHOTO_FORMAT_GIF,	/* GIF87a / GIF89a */
	PHOTO_FORMAT_BMP,	/* Windows and OS/2 bitmap */
	PHOTO_FORMAT_WEBP	/* RIFF WebP, lossy or lossless */
};

struct photo_info {
	enum photo_format	 format;
	int			 width, height;	/* as stored */
	int			 orientation;	/* EXIF 1..8, 1 if none */
	int			 display_w, display_h; /* after orientation */
	int			 progressive;	/* or interlaced */
	int			 components;	/* colour channels stored */
	int			 depth;		/* bits a channel or pixel */
	int			 alpha;		/* may carry transparency */
};

/*
 * Identify the photo in buf and read its dimensions and orientation.
 * Refuses (PHOTO_ERR_INPUT, reason in err) an empty buffer, more than
 * PHOTO_MAX_BYTES, bytes that are not one of the formats above, a
 * truncated or inconsistent header, a file cut short before its end
 * marker, and width or height outside PHOTO_MIN_DIM..PHOTO_MAX_DIM.
 * A malformed EXIF block is ignored (orientation 1): the pixels are
 * still good.
 */
int	photo_probe(const void *buf, size_t len, struct photo_info *info,
	    char *err, size_t errlen);

/* "JPEG", "PNG", ...; "unknown" for PHOTO_FORMAT_NONE. */
const char *photo_probe_format_name(enum photo_format);

#endif
