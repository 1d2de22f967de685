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
 * core/base/multipart: boundaries from Content-Type, the bodies Chromium,
 * Firefox and curl send, and bad input of every kind: cut short,
 * malformed, oversized, ambiguous.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "multipart.h"
#include "tap.h"

#define B	"----WebKitFormBoundaryx7Yk3aPq9ZrT2mLs"

static const struct multipart_limits lim = {
	.body = 1 << 20, .file = 1000, .field = 100, .parts = 8
};

static int
parse(const char *body, size_t len, struct multipart *mp, char *err,
    size_t errlen)
{
	return multipart_parse(body, len, B, &lim, mp, err, errlen);
}

static int
parse_s(const char *body, struct multipart *mp, char *err, size_t errlen)
{
	return parse(body, strlen(body), mp, err, errlen);
}

static void
t_boundary(void)
{
	char	b[MULTIPART_BOUNDARY_MAX + 1], err[128], big[200];

	tap_ok(multipart_boundary("multipart/form-data; boundary=" B, b,
	    sizeof(b), err, sizeof(err)) == 0 && strcmp(b, B) == 0,
	    "boundary of Chromium's Content-Type");
	tap_ok(multipart_boundary("Multipart/Form-Data;charset=utf-8; "
	    "BOUNDARY=\"a b'c\"", b, sizeof(b), err, sizeof(err)) == 0 &&
	    strcmp(b, "a b'c") == 0, "case, other parameters, quoted");
	tap_ok(multipart_boundary("multipart/mixed; boundary=x", b,
	    sizeof(b), err, sizeof(err)) == -1, "multipart/mixed refused: %s",
	    err);
	tap_ok(multipart_boundary("multipart/form-datax; boundary=x", b,
	    sizeof(b), err, sizeof(err)) == -1, "a longer type refused");
	tap_ok(multipart_boundary("multipart/form-data", b, sizeof(b), err,
	    sizeof(err)) == -1 && strstr(err, "no boundary") != NULL,
	    "no boundary: %s", err);
	tap_ok(multipart_boundary("multipart/form-data; boundary=", b,
	    sizeof(b), err, sizeof(err)) == -1, "empty boundary refused");
	tap_ok(multipart_boundary("multipart/form-data; boundary=\"ab \"", b,
	    sizeof(b), err, sizeof(err)) == -1,
	    "boundary ending in a space refused");
	tap_ok(multipart_boundary("multipart/form-data; boundary=\"a<b\"", b,
	    sizeof(b), err, sizeof(err)) == -1, "a non-bchar refused: %s",
	    err);
	snprintf(big, sizeof(big), "multipart/form-data; boundary=%071d", 0);
	tap_ok(multipart_boundary(big, b, sizeof(b), err, sizeof(err)) == -1,
	    "71 characters refused");
	big[strlen(big) - 1] = '\0';
	tap_ok(multipart_boundary(big, b, sizeof(b), err, sizeof(err)) == 0,
	    "70 characters accepted");
	tap_ok(multipart_boundary("multipart/form-data; boundary=a; "
	    "boundary=b", b, sizeof(b), err, sizeof(err)) == -1,
	    "two boundaries refused");
	tap_ok(multipart_boundary("multipart/form-data; boundary=\"abc", b,
	    sizeof(b), err, sizeof(err)) == -1, "unclosed quote refused");
	tap_ok(multipart_boundary(NULL, b, sizeof(b), err, sizeof(err)) == -1,
	    "no Content-Type refused");
}

/* A "photo" with CRLFs and a line that almost is the delimiter. */
#define PHOTO	"\xff\xd8\xff\xe0\r\n--" \
	"----WebKitFormBoundaryx7Yk3aPq9ZrT2mL" "\r\n\r\n\r\nx--" B "\xff\xd9"

/* What Chromium posts for the create form (name, public, photo, csrf). */
static const char chromium[] =
    "--" B "\r\n"
    "Content-Disposition: form-data; name=\"name\"\r\n\r\n"
    "Eileen\r\n"
    "--" B "\r\n"
    "Content-Disposition: form-data; name=\"public\"\r\n\r\n"
    "1\r\n"
    "--" B "\r\n"
    "Content-Disposition: form-data; name=\"photo\"; "
    "filename=\"astronaut \\ %22x%22.jpg\"\r\n"
    "Content-Type: image/jpeg\r\n\r\n"
    PHOTO "\r\n"
    "--" B "\r\n"
    "Content-Disposition: form-data; name=\"csrf\"\r\n\r\n"
    "abcdefghijklmnopqrstuvwxyz\r\n"
    "--" B "--\r\n";

static void
t_good(void)
{
	struct multipart		 mp;
	const struct multipart_part	*p;
	char				 err[128] = "";
	char				 body[512];
	int				 n;

	tap_ok(parse(chromium, sizeof(chromium) - 1, &mp, err,
	    sizeof(err)) == MULTIPART_OK && mp.nparts == 4,
	    "Chromium's body: 4 fields (%s)", err);
	p = multipart_get(&mp, "name");
	tap_ok(p != NULL && p->len == 6 && memcmp(p->data, "Eileen", 6) == 0 &&
	    !p->is_file, "a text field");
	p = multipart_get(&mp, "photo");
	tap_ok(p != NULL && p->is_file && p->len == sizeof(PHOTO) - 1 &&
	    memcmp(p->data, PHOTO, sizeof(PHOTO) - 1) == 0,
	    "the file whole: CRLFs and boundary-like lines inside it kept");
	TAP_STREQ(p ? p->filename : NULL, "astronaut \\ %22x%22.jpg",
	    "file name as sent (backslash literal, quotes percent-encoded)");
	TAP_STREQ(p ? p->type : NULL, "image/jpeg", "its Content-Type");
	tap_ok(p != NULL && p->data > (const uint8_t *)chromium &&
	    p->data < (const uint8_t *)chromium + sizeof(chromium),
	    "parts point into the body (no copy)");
	tap_ok(multipart_get(&mp, "nope") == NULL, "an absent field is NULL");

	/* Preamble, padding after a delimiter, an epilogue, case. */
	n = snprintf(body, sizeof(body), "preamble\r\n--" B " \t\r\n"
	    "content-disposition: FORM-DATA ; NAME=a\r\n"
	    "X-Other: ignored\r\n\r\n1\r\n--" B "--\r\nepilogue");
	tap_ok(parse(body, (size_t)n, &mp, err, sizeof(err)) == MULTIPART_OK &&
	    mp.nparts == 1 && mp.part[0].len == 1 &&
	    strcmp(mp.part[0].name, "a") == 0, "preamble, padding, epilogue, "
	    "bare token (%s)", err);
	n = snprintf(body, sizeof(body), "--" B "\r\nContent-Disposition: "
	    "form-data; name=\"f\"; filename=\"\"\r\n"
	    "Content-Transfer-Encoding: binary\r\n\r\n\r\n--" B "--");
	tap_ok(parse(body, (size_t)n, &mp, err, sizeof(err)) == MULTIPART_OK &&
	    mp.part[0].is_file && mp.part[0].len == 0 &&
	    mp.part[0].filename[0] == '\0',
	    "an empty file input (no file chosen)");
	n = snprintf(body, sizeof(body), "--" B "--\r\n");
	tap_ok(parse(body, (size_t)n, &mp, err, sizeof(err)) == MULTIPART_OK &&
	    mp.nparts == 0, "no fields at all");
}

static void
t_bad(void)
{
	static const struct {
		const char	*body;
		const char	*why;
		int		 rv;
	} cases[] = {
		{ "", "no boundary", MULTIPART_ERR_SYNTAX },
		{ "hello", "no boundary", MULTIPART_ERR_SYNTAX },
		{ "--" B, "malformed boundary line", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\n", "ends inside part headers",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n\r\n"
		    "value", "ends inside field \"a\"", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n\r\n"
		    "v\r\n--" B, "malformed boundary line",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n\r\n"
		    "v\r\n--" B "junk\r\n", "malformed boundary line",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "x\r\n", "malformed boundary line",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\n\r\nv\r\n--" B "--", "without "
		    "Content-Disposition", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: attachment; name=a\r\n\r\n"
		    "v\r\n--" B "--", "not form-data", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data\r\n\r\n"
		    "v\r\n--" B "--", "without a name", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=\"\"\r\n\r\n"
		    "v\r\n--" B "--", "without a name", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=\"a\r\n\r\n"
		    "v\r\n--" B "--", "malformed Content-Disposition",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a; name=b"
		    "\r\n\r\nv\r\n--" B "--", "given twice",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n"
		    "Content-Disposition: form-data; name=b\r\n\r\n"
		    "v\r\n--" B "--", "two Content-Disposition",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n"
		    "Content-Type: text/plain;\r\n charset=utf-8\r\n\r\n"
		    "v\r\n--" B "--", "folded", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition form-data; name=a\r\n\r\n"
		    "v\r\n--" B "--", "without a name", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n"
		    "Content-Transfer-Encoding: base64\r\n\r\n"
		    "dg==\r\n--" B "--", "Content-Transfer-Encoding",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\r\n\r\n"
		    "1\r\n--" B "\r\nContent-Disposition: form-data; "
		    "name=a\r\n\r\n2\r\n--" B "--", "field \"a\" given twice",
		    MULTIPART_ERR_SYNTAX },
		{ "--" B "\nContent-Disposition: form-data; name=a\n\nv\n--" B
		    "--\n", "malformed boundary line", MULTIPART_ERR_SYNTAX },
		{ "--" B "\r\nContent-Disposition: form-data; name=a\x01\r\n"
		    "\r\nv\r\n--" B "--", "control character",
		    MULTIPART_ERR_SYNTAX },
	};
	static const char	nul[] = "--" B "\r\nContent-Disposition: "
	    "form-data; name=\"a\0b\"\r\n\r\nv\r\n--" B "--";
	struct multipart	mp;
	char			err[128];
	size_t			i;
	int			rv;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		err[0] = '\0';
		rv = parse_s(cases[i].body, &mp, err, sizeof(err));
		tap_ok(rv == cases[i].rv && strstr(err, cases[i].why) != NULL,
		    "bad body %zu refused: %s", i, err);
	}
	/* A NUL in a name would cut the C string: refused. */
	rv = parse(nul, sizeof(nul) - 1, &mp, err, sizeof(err));
	tap_ok(rv == MULTIPART_ERR_SYNTAX, "a NUL in a header refused: %s",
	    err);
	tap_ok(multipart_parse("--x--", 5, "", &lim, &mp, err,
	    sizeof(err)) == MULTIPART_ERR_SYNTAX, "empty boundary refused");
}

static void
t_limits(void)
{
	struct multipart_limits	 small = lim;
	struct multipart	 mp;
	char			 err[128], *body;
	size_t			 cap = 64 * 1024, n, i;
	int			 rv;

	if ((body = malloc(cap)) == NULL)
		return;
	/* A text field of field bytes passes; one more does not. */
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=t\r\n\r\n%0100d\r\n--" B "--", 0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_OK,
	    "a field of exactly the limit");
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=t\r\n\r\n%0101d\r\n--" B "--", 0);
	rv = parse(body, n, &mp, err, sizeof(err));
	tap_ok(rv == MULTIPART_ERR_LIMIT && strstr(err, "\"t\" over 100"),
	    "one byte over: limit, naming the field (%s)", err);
	/* A file of 1000 passes, 1001 does not, even when cut short. */
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=p; filename=x\r\n\r\n%01000d\r\n--" B "--", 0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_OK &&
	    mp.part[0].len == 1000, "a file of exactly its limit");
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=p; filename=x\r\n\r\n%05000d", 0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_ERR_LIMIT,
	    "an oversized file cut short: limit (%s)", err);
	/* Too many parts. */
	n = 0;
	for (i = 0; i < 9; i++)
		n += (size_t)snprintf(body + n, cap - n, "--" B "\r\n"
		    "Content-Disposition: form-data; name=f%zu\r\n\r\nv\r\n",
		    i);
	n += (size_t)snprintf(body + n, cap - n, "--" B "--");
	rv = parse(body, n, &mp, err, sizeof(err));
	tap_ok(rv == MULTIPART_ERR_LIMIT && strstr(err, "more than 8"),
	    "nine fields over a limit of eight (%s)", err);
	small.parts = 100;
	tap_ok(multipart_parse(body, n, B, &small, &mp, err, sizeof(err)) ==
	    MULTIPART_OK && mp.nparts == 9, "parts capped at "
	    "MULTIPART_PARTS_MAX, nine fit");
	/* Headers over MULTIPART_HEADER_MAX, with or without an end. */
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=a\r\nX: %03000d\r\n\r\nv\r\n--" B "--", 0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_ERR_LIMIT,
	    "a 3000-byte header line: limit (%s)", err);
	n = (size_t)snprintf(body, cap, "--" B "\r\nX: %03000d", 0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_ERR_LIMIT,
	    "endless headers: limit");
	small = lim;
	small.body = 10;
	tap_ok(multipart_parse(chromium, sizeof(chromium) - 1, B, &small, &mp,
	    err, sizeof(err)) == MULTIPART_ERR_LIMIT, "the body limit first");
	/* A file name too long for its buffer. */
	n = (size_t)snprintf(body, cap, "--" B "\r\nContent-Disposition: "
	    "form-data; name=p; filename=\"%0300d\"\r\n\r\nv\r\n--" B "--",
	    0);
	tap_ok(parse(body, n, &mp, err, sizeof(err)) == MULTIPART_ERR_SYNTAX,
	    "a 300-byte file name refused");
	free(body);
}

int
main(void)
{
	t_boundary();
	t_good();
	t_bad();
	t_limits();
	return tap_done();
}
