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
 * multipart/form-data parser: delimiters and part headers after RFC 2046
 * section 5.1.1, field names and files after RFC 7578 and the encoding
 * browsers use (WHATWG HTML, "multipart/form-data encoding algorithm").
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "err.h"
#include "mime.h"
#include "multipart.h"

/* RFC 2046 bchars: DIGIT / ALPHA / "'()+_,-./:=?" and space. */
static int
multipart_bchar(int ch)
{
	return (ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'z') ||
	    (ch >= 'A' && ch <= 'Z') || (ch != '\0' &&
	    strchr("'()+_,-./:=? ", ch) != NULL);
}

/*
 * One parameter "; key=value" of a header value at *pp (before end):
 * the key and the value, unquoted, into their buffers. Values are
 * quoted-strings without backslash escapes: browsers percent-encode
 * '"', CR and LF in names and file names instead, and a backslash is
 * a literal one (an old Windows path). 1 for a parameter, 0 at the
 * end, -1 when malformed or too long.
 */
static int
multipart_param(const char **pp, const char *end, char *key, size_t klen,
    char *val, size_t vlen)
{
	const char	*p = mime_ows(*pp, end), *q;
	size_t		 n;

	if (p == end)
		return 0;
	if (*p != ';')
		return -1;
	p = mime_ows(p + 1, end);
	for (q = p; q < end && mime_tchar((unsigned char)*q); q++)
		;
	if ((n = (size_t)(q - p)) == 0 || n >= klen)
		return -1;
	memcpy(key, p, n);
	key[n] = '\0';
	p = mime_ows(q, end);
	if (p == end || *p != '=')
		return -1;
	p = mime_ows(p + 1, end);
	if (p < end && *p == '"') {
		p++;
		if ((q = memchr(p, '"', (size_t)(end - p))) == NULL)
			return -1;
		n = (size_t)(q - p);
		q++;
	} else {
		for (q = p; q < end && mime_tchar((unsigned char)*q); q++)
			;
		n = (size_t)(q - p);
	}
	if (n >= vlen || memchr(p, '\0', n) != NULL)
		return -1;
	memcpy(val, p, n);
	val[n] = '\0';
	*pp = q;
	return 1;
}

int
multipart_boundary(const char *ctype, char *buf, size_t len, char *err,
    size_t errlen)
{
	static const char	 mt[] = "multipart/form-data";
	const char		*p, *end;
	char			 key[32], val[MULTIPART_BOUNDARY_MAX + 2];
	size_t			 n;
	int			 rv, found = 0;

	if (ctype == NULL || strlen(ctype) > 1024)
		return err_code(-1, err, errlen, "no Content-Type");
	end = ctype + strlen(ctype);
	p = mime_ows(ctype, end);
	if ((size_t)(end - p) < sizeof(mt) - 1 ||
	    strncasecmp(p, mt, sizeof(mt) - 1) != 0 ||
	    (p[sizeof(mt) - 1] != ';' && p[sizeof(mt) - 1] != ' ' &&
	    p[sizeof(mt) - 1] != '\t' && p[sizeof(mt) - 1] != '\0'))
		return err_code(-1, err, errlen,
		    "not multipart/form-data");
	p += sizeof(mt) - 1;
	while ((rv = multipart_param(&p, end, key, sizeof(key), val,
	    sizeof(val))) == 1) {
		if (strcasecmp(key, "boundary") != 0)
			continue;
		if (found)
			return err_code(-1, err, errlen, "two boundaries");
		found = 1;
		n = strlen(val);
		if (n == 0 || n > MULTIPART_BOUNDARY_MAX || val[n - 1] == ' ')
			return err_code(-1, err, errlen, "a boundary has "
			    "1 to %d characters", MULTIPART_BOUNDARY_MAX);
		while (n-- > 0)
			if (!multipart_bchar((unsigned char)val[n]))
				return err_code(-1, err, errlen, "a "
				    "character the boundary may not have");
		if (strlen(val) >= len)
			return err_code(-1, err, errlen, "boundary buffer "
			    "too small");
		memcpy(buf, val, strlen(val) + 1);
	}
	if (rv == -1)
		return err_code(-1, err, errlen, "malformed Content-Type "
		    "parameters");
	if (!found)
		return err_code(-1, err, errlen, "no boundary");
	return 0;
}

/* Copy a header value (trimmed) into buf; -1 if it does not fit. */
static int
multipart_value(const char *p, const char *end, char *buf, size_t len)
{
	size_t	n;

	p = mime_ows(p, end);
	while (end > p && (end[-1] == ' ' || end[-1] == '\t'))
		end--;
	if ((n = (size_t)(end - p)) >= len)
		return -1;
	memcpy(buf, p, n);
	buf[n] = '\0';
	return 0;
}

/* Content-Disposition: form-data; name="..."[; filename="..."]. */
static int
multipart_disposition(const char *p, const char *end,
    struct multipart_part *pt, char *err, size_t errlen)
{
	static const char	 fd[] = "form-data";
	char			 key[32], val[MULTIPART_FILENAME_MAX];
	int			 rv, named = 0;

	p = mime_ows(p, end);
	if ((size_t)(end - p) < sizeof(fd) - 1 ||
	    strncasecmp(p, fd, sizeof(fd) - 1) != 0)
		return err_code(-1, err, errlen, "a part that is not "
		    "form-data");
	p += sizeof(fd) - 1;
	while ((rv = multipart_param(&p, end, key, sizeof(key), val,
	    sizeof(val))) == 1) {
		if (strcasecmp(key, "name") == 0) {
			if (named || strlen(val) >= sizeof(pt->name))
				return err_code(-1, err, errlen, "a field "
				    "name too long or given twice");
			memcpy(pt->name, val, strlen(val) + 1);
			named = 1;
		} else if (strcasecmp(key, "filename") == 0) {
			if (pt->is_file)
				return err_code(-1, err, errlen, "two "
				    "file names");
			memcpy(pt->filename, val, strlen(val) + 1);
			pt->is_file = 1;
		}
		/* filename* (RFC 5987) is not for forms: RFC 7578 4.2. */
	}
	if (rv == -1)
		return err_code(-1, err, errlen, "a malformed "
		    "Content-Disposition");
	if (!named || pt->name[0] == '\0')
		return err_code(-1, err, errlen, "a part without a name");
	return 0;
}

/* One header line [p, end) of a part. */
static int
multipart_header(const char *p, const char *end, struct multipart_part *pt,
    int *seen, char *err, size_t errlen)
{
	const char	*colon, *q;
	char		 cte[32];
	size_t		 n;

	if (p < end && (*p == ' ' || *p == '\t'))
		return err_code(-1, err, errlen, "a folded header line");
	for (q = p; q < end; q++)
		if ((unsigned char)*q < 0x20 && *q != '\t')
			return err_code(-1, err, errlen, "a control "
			    "character in a part header");
	if ((colon = memchr(p, ':', (size_t)(end - p))) == NULL ||
	    colon == p)
		return err_code(-1, err, errlen, "a part header without "
		    "a name");
	for (q = p; q < colon; q++)
		if (!mime_tchar((unsigned char)*q))
			return err_code(-1, err, errlen, "a malformed "
			    "part header name");
	n = (size_t)(colon - p);
	if (n == 19 && strncasecmp(p, "Content-Disposition", n) == 0) {
		if (*seen)
			return err_code(-1, err, errlen, "two "
			    "Content-Disposition headers");
		*seen = 1;
		return multipart_disposition(colon + 1, end, pt, err, errlen);
	}
	if (n == 12 && strncasecmp(p, "Content-Type", n) == 0) {
		if (multipart_value(colon + 1, end, pt->type,
		    sizeof(pt->type)) == -1)
			return err_code(-1, err, errlen, "a Content-Type "
			    "too long");
		return 0;
	}
	if (n == 25 && strncasecmp(p, "Content-Transfer-Encoding", n) == 0) {
		if (multipart_value(colon + 1, end, cte, sizeof(cte)) == -1 ||
		    (strcasecmp(cte, "binary") != 0 &&
		    strcasecmp(cte, "8bit") != 0 &&
		    strcasecmp(cte, "7bit") != 0))
			return err_code(-1, err, errlen, "a "
			    "Content-Transfer-Encoding other than binary");
		return 0;
	}
	return 0;
}

/*
 * The header block at p (before end): lines up to an empty one. Returns
 * the start of the part's data, or NULL with err set (*rv says why).
 */
static const char *
multipart_headers(const char *p, const char *end, struct multipart_part *pt,
    int *rv, char *err, size_t errlen)
{
	const char	*hend, *eol;
	int		 seen = 0;

	/* The block and its final CRLF within MULTIPART_HEADER_MAX. */
	hend = (size_t)(end - p) > MULTIPART_HEADER_MAX + 2 ?
	    p + MULTIPART_HEADER_MAX + 2 : end;
	*rv = MULTIPART_ERR_SYNTAX;
	for (;;) {
		if ((eol = memmem(p, (size_t)(hend - p), "\r\n", 2)) == NULL) {
			if (hend < end) {
				*rv = MULTIPART_ERR_LIMIT;
				err_code(0, err, errlen, "part headers "
				    "over %d bytes", MULTIPART_HEADER_MAX);
			} else
				err_code(0, err, errlen, "the body ends "
				    "inside part headers");
			return NULL;
		}
		if (eol == p)
			break;
		if (multipart_header(p, eol, pt, &seen, err, errlen) == -1)
			return NULL;
		p = eol + 2;
	}
	if (!seen) {
		err_code(0, err, errlen, "a part without "
		    "Content-Disposition");
		return NULL;
	}
	return eol + 2;
}

int
multipart_parse(const void *body, size_t len, const char *boundary,
    const struct multipart_limits *lim, struct multipart *mp, char *err,
    size_t errlen)
{
	const char		*b = body, *end = b + len, *p, *data, *next;
	char			 delim[MULTIPART_BOUNDARY_MAX + 5];
	struct multipart_part	*pt;
	size_t			 blen, dlen, i, max, maxparts;
	int			 rv;

	memset(mp, 0, sizeof(*mp));
	blen = boundary ? strlen(boundary) : 0;
	if (blen == 0 || blen > MULTIPART_BOUNDARY_MAX)
		return err_code(MULTIPART_ERR_SYNTAX, err, errlen,
		    "a boundary has 1 to %d characters",
		    MULTIPART_BOUNDARY_MAX);
	if (len > lim->body)
		return err_code(MULTIPART_ERR_LIMIT, err, errlen, "a body "
		    "over %zu bytes", lim->body);
	maxparts = lim->parts < MULTIPART_PARTS_MAX ? lim->parts :
	    MULTIPART_PARTS_MAX;
	/* delim is CRLF "--" boundary; the first may lack the CRLF. */
	dlen = (size_t)snprintf(delim, sizeof(delim), "\r\n--%s", boundary);
	if (len >= dlen - 2 && memcmp(b, delim + 2, dlen - 2) == 0)
		p = b + dlen - 2;
	else if ((p = memmem(b, len, delim, dlen)) != NULL)
		p += dlen;		/* after a preamble */
	else
		return err_code(MULTIPART_ERR_SYNTAX, err, errlen, "no "
		    "boundary in the body");
	for (;;) {
		/* After a delimiter: "--" closes, else padding and CRLF. */
		if (end - p >= 2 && p[0] == '-' && p[1] == '-')
			return MULTIPART_OK;
		p = mime_ows(p, end);
		if (end - p < 2 || p[0] != '\r' || p[1] != '\n')
			return err_code(MULTIPART_ERR_SYNTAX, err, errlen,
			    "a malformed boundary line");
		p += 2;
		if (mp->nparts >= maxparts)
			return err_code(MULTIPART_ERR_LIMIT, err, errlen,
			    "more than %zu fields", maxparts);
		pt = &mp->part[mp->nparts];
		if ((data = multipart_headers(p, end, pt, &rv, err,
		    errlen)) == NULL)
			return rv;
		for (i = 0; i < mp->nparts; i++)
			if (strcmp(mp->part[i].name, pt->name) == 0)
				return err_code(MULTIPART_ERR_SYNTAX, err,
				    errlen, "field \"%s\" given twice",
				    pt->name);
		/* Look no further than the part may be long. */
		max = pt->is_file ? lim->file : lim->field;
		i = (size_t)(end - data);
		if (i > max + dlen)
			i = max + dlen;
		if ((next = memmem(data, i, delim, dlen)) == NULL) {
			if ((size_t)(end - data) > max + dlen)
				return err_code(MULTIPART_ERR_LIMIT, err,
				    errlen, "field \"%s\" over %zu bytes",
				    pt->name, max);
			return err_code(MULTIPART_ERR_SYNTAX, err, errlen,
			    "the body ends inside field \"%s\"", pt->name);
		}
		if ((size_t)(next - data) > max)
			return err_code(MULTIPART_ERR_LIMIT, err, errlen,
			    "field \"%s\" over %zu bytes", pt->name, max);
		pt->data = (const uint8_t *)data;
		pt->len = (size_t)(next - data);
		mp->nparts++;
		p = next + dlen;
	}
}

const struct multipart_part *
multipart_get(const struct multipart *mp, const char *name)
{
	size_t	i;

	for (i = 0; i < mp->nparts; i++)
		if (strcmp(mp->part[i].name, name) == 0)
			return &mp->part[i];
	return NULL;
}
