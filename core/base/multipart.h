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
 * multipart/form-data (RFC 7578 over RFC 2046 section 5.1): the bodies
 * browsers post with a file. A bounded, I/O-free parser of a whole body
 * whose parts point into the caller's bytes: nothing is copied.
 */

#ifndef LM_MULTIPART_H
#define LM_MULTIPART_H

#include <stddef.h>
#include <stdint.h>

#define MULTIPART_BOUNDARY_MAX	70	/* RFC 2046 section 5.1.1 */
#define MULTIPART_PARTS_MAX	16	/* fields of one form */
#define MULTIPART_HEADER_MAX	2048	/* header block of one part */
#define MULTIPART_NAME_MAX	64	/* a field name, with its NUL */
#define MULTIPART_FILENAME_MAX	256
#define MULTIPART_TYPE_MAX	128

/* Returns of multipart_parse(). */
#define MULTIPART_OK		0
#define MULTIPART_ERR_SYNTAX	(-1)	/* not a well-formed body */
#define MULTIPART_ERR_LIMIT	(-2)	/* well-formed so far, too large */

struct multipart_limits {
	size_t	body;		/* bytes of the whole body */
	size_t	file;		/* bytes of a part that has a filename */
	size_t	field;		/* bytes of any other part */
	size_t	parts;		/* at most MULTIPART_PARTS_MAX */
};

struct multipart_part {
	char		 name[MULTIPART_NAME_MAX];
	char		 filename[MULTIPART_FILENAME_MAX];
	int		 is_file;	/* filename= was given, maybe "" */
	char		 type[MULTIPART_TYPE_MAX]; /* Content-Type or "" */
	const uint8_t	*data;		/* inside the body given */
	size_t		 len;
};

struct multipart {
	struct multipart_part	part[MULTIPART_PARTS_MAX];
	size_t			nparts;
};

/*
 * The boundary of a Content-Type header value, which must be
 * multipart/form-data with a boundary parameter of 1 to 70 characters
 * (RFC 2046 bchars), into buf (MULTIPART_BOUNDARY_MAX + 1 bytes
 * suffice). Returns 0, or -1 with the reason in err.
 */
int	multipart_boundary(const char *ctype, char *buf, size_t len,
	    char *err, size_t errlen);

/*
 * Parse body (len bytes) delimited by boundary into mp. Each part
 * needs a Content-Disposition of form-data with a name, unique in the
 * body; Content-Type is kept, a Content-Transfer-Encoding other than
 * 7bit, 8bit or binary is refused, other headers are ignored (RFC 7578
 * section 4.8). Lines end in CRLF; the close delimiter must be there (a
 * body cut short is refused); preamble and epilogue are ignored. The
 * limits are checked before anything is looked at past them. Returns
 * MULTIPART_OK, MULTIPART_ERR_SYNTAX or MULTIPART_ERR_LIMIT with the
 * reason in err, which names the field when there is one.
 */
int	multipart_parse(const void *body, size_t len, const char *boundary,
	    const struct multipart_limits *lim, struct multipart *mp,
	    char *err, size_t errlen);

/* The part called name, or NULL. */
const struct multipart_part *
	multipart_get(const struct multipart *mp, const char *name);

#endif
