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
 * Unit tests of core/msg/mail.c: the MIME structure, the encodings read
 * back by decoders written here, line lengths, and each refusal with
 * its reason. tests/integ/smtp_aiosmtpd.sh reads it with Python too.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gif_enc.h"
#include "image.h"
#include "mail.h"
#include "tap.h"
#include "wbuf.h"

#define T_DATE	1772368496	/* Sun, 01 Mar 2026 12:34:56 UTC */

static uint8_t	*gif;
static size_t	 gif_len;
static char	 msg[4 * 1024 * 1024];
static char	 hbuf[8192];

static void
base_msg(struct mail_msg *m)
{
	*m = (struct mail_msg){
		.from = "LiveMail <livemail@example.org>",
		.to = "alice@example.net",
		.subject = "A message from Bob",
		.text = "Hello Alice,\nsee you at 8.\n",
		.link = "https://lm.example.org/m/abc?x=1&y=2",
		.gif = gif,
		.gif_len = gif_len,
		.message_id_domain = "example.org",
		.date = T_DATE,
	};
}

/* Build into msg (NUL-terminated); 0 or -1 with err. */
static int
build(const struct mail_msg *m, char *err, size_t errlen)
{
	struct wbuf	b;
	int		rc;

	wbuf_init(&b);
	err[0] = '\0';
	rc = mail_build(m, &b, err, errlen);
	msg[0] = '\0';
	if (rc == 0 && b.len < sizeof(msg)) {
		memcpy(msg, b.data, b.len);
		msg[b.len] = '\0';
	}
	wbuf_free(&b);
	return rc;
}

/* CRLF only, 7-bit, no line over 78; the longest line in *longest. */
static int
lines_ok(const char *s, size_t *longest)
{
	size_t	col = 0, i, len = strlen(s);

	*longest = 0;
	for (i = 0; i < len; i++) {
		if ((unsigned char)s[i] > 0x7E)
			return 0;
		if (s[i] == '\r') {
			if (s[i + 1] != '\n')
				return 0;
			if (col > *longest)
				*longest = col;
			col = 0;
			i++;
			continue;
		}
		if (s[i] == '\n')
			return 0;
		col++;
	}
	return col == 0 && *longest <= MAIL_LINE_MAX;
}

/* Build m into msg and check its lines as lines_ok() does. */
static int
build_lines_ok(const struct mail_msg *m, size_t *longest)
{
	char	err[256];

	build(m, err, sizeof(err));
	return lines_ok(msg, longest);
}

/* A header's unfolded value (CRLFs removed), or NULL. */
static const char *
header(const char *s, const char *name)
{
	const char	*p = s, *end;
	size_t		 n = strlen(name), o = 0;

	end = strstr(s, "\r\n\r\n");
	for (;;) {
		if (strncmp(p, name, n) == 0 && p[n] == ':')
			break;
		if ((p = strstr(p, "\r\n")) == NULL || p >= end)
			return NULL;
		p += 2;
	}
	for (p += n + 1; *p == ' '; p++)
		;
	while (*p && o + 1 < sizeof(hbuf)) {
		if (p[0] == '\r' && p[1] == '\n') {
			if (p[2] != ' ' && p[2] != '\t')
				break;
			p += 2;
			continue;
		}
		hbuf[o++] = *p++;
	}
	hbuf[o] = '\0';
	return hbuf;
}

static int
qp_hex(int c)
{
	/* RFC 2045 6.7: the hexadecimal digits of =XX are upper case. */
	static const char	 hex[] = "0123456789ABCDEF";
	const char		*p = c != '\0' ? strchr(hex, c) : NULL;

	return p != NULL ? (int)(p - hex) : -1;
}

/* Quoted-printable to octets (CRLF hard breaks kept as "\n"). */
static size_t
qp_decode(const char *s, size_t len, char *out)
{
	size_t	i, o = 0;

	for (i = 0; i < len; i++) {
		if (s[i] == '=' && i + 2 < len && s[i + 1] == '\r' &&
		    s[i + 2] == '\n') {
			i += 2;
		} else if (s[i] == '=' && i + 2 < len &&
		    qp_hex(s[i + 1]) >= 0 && qp_hex(s[i + 2]) >= 0) {
			out[o++] = (char)(qp_hex(s[i + 1]) << 4 |
			    qp_hex(s[i + 2]));
			i += 2;
		} else if (s[i] == '\r' && i + 1 < len && s[i + 1] == '\n') {
			out[o++] = '\n';
			i++;
		} else
			out[o++] = s[i];
	}
	out[o] = '\0';
	return o;
}

static int
b64_val(int c)
{
	const char	*a = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
			    "abcdefghijklmnopqrstuvwxyz0123456789+/", *p;

	return c && (p = strchr(a, c)) != NULL ? (int)(p - a) : -1;
}

/* Base64 to octets, skipping CRLF; -1 on other junk. */
static long
b64_decode(const char *s, size_t len, uint8_t *out)
{
	uint32_t	acc = 0;
	size_t		i, o = 0;
	int		bits = 0, v;

	for (i = 0; i < len; i++) {
		if (s[i] == '\r' || s[i] == '\n' || s[i] == '=')
			continue;
		if ((v = b64_val(s[i])) < 0)
			return -1;
		acc = acc << 6 | (uint32_t)v;
		if ((bits += 6) >= 8) {
			bits -= 8;
			out[o++] = (uint8_t)(acc >> bits);
		}
	}
	return (long)o;
}

/* "=?UTF-8?B?...?=" words separated by spaces, decoded and joined. */
static int
ew_decode(const char *v, char *out, size_t outsz)
{
	const char	*p = v, *e;
	size_t		 o = 0;
	long		 n;

	while (*p) {
		while (*p == ' ')
			p++;
		if (strncmp(p, "=?UTF-8?B?", 10) != 0 ||
		    (e = strstr(p + 10, "?=")) == NULL ||
		    e - p > 75 || o + (size_t)(e - p) >= outsz)
			return -1;
		if ((n = b64_decode(p + 10, (size_t)(e - p - 10),
		    (uint8_t *)out + o)) < 0)
			return -1;
		o += (size_t)n;
		p = e + 2;
	}
	out[o] = '\0';
	return 0;
}

/*
 * The body of the part after "--bound\r\n" number k (0 first) and its
 * header block; NULL when there is no such part.
 */
static const char *
part(const char *s, const char *bound, int k, const char **body,
    size_t *bodylen)
{
	char		 delim[128];
	const char	*p = s, *q;
	int		 i;

	snprintf(delim, sizeof(delim), "\r\n--%s", bound);
	for (i = 0; i <= k; i++) {
		if ((p = strstr(p, delim)) == NULL)
			return NULL;
		p += strlen(delim);
		if (p[0] == '-' && p[1] == '-')
			return NULL;
		p += 2;
	}
	if ((q = strstr(p, "\r\n\r\n")) == NULL)
		return NULL;
	*body = q + 4;
	if ((q = strstr(*body, delim)) == NULL)
		return NULL;
	*bodylen = (size_t)(q - *body);
	return p;
}

static int
boundary(const char *ctype, char *out, size_t outsz)
{
	const char	*p = strstr(ctype, "boundary=\""), *q;

	if (p == NULL || (q = strchr(p + 10, '"')) == NULL ||
	    (size_t)(q - p - 10) >= outsz)
		return -1;
	memcpy(out, p + 10, (size_t)(q - p - 10));
	out[q - p - 10] = '\0';
	return 0;
}

static void
test_structure(void)
{
	struct mail_msg	 m;
	char		 err[256], rel[128], alt[128], cid[128], mid[128];
	char		 *dec = malloc(sizeof(msg));
	const char	*v, *hdrs, *body;
	size_t		 blen, longest;
	uint8_t		*raw = malloc(sizeof(msg));
	long		 n;
	int		 lok;

	base_msg(&m);
	tap_ok(build(&m, err, sizeof(err)) == 0, "a message builds (%s)", err);
	lok = lines_ok(msg, &longest);
	tap_ok(lok, "CRLF, 7-bit, lines <= 78 (longest "
	    "%zu)", longest);
	TAP_STREQ(header(msg, "Date"), "Sun, 01 Mar 2026 12:34:56 +0000",
	    "Date in RFC 5322 form, UTC");
	TAP_STREQ(header(msg, "From"), "LiveMail <livemail@example.org>",
	    "From with its display name");
	TAP_STREQ(header(msg, "To"), "alice@example.net", "To");
	TAP_STREQ(header(msg, "Subject"), "A message from Bob",
	    "an ASCII subject as it is");
	TAP_STREQ(header(msg, "MIME-Version"), "1.0", "MIME-Version");
	v = header(msg, "Message-ID");
	tap_ok(v != NULL && v[0] == '<' && strlen(v) == 1 + 26 + 13 &&
	    strcmp(v + 27, "@example.org>") == 0, "Message-ID <token@domain> "
	    "(%s)", v ? v : "none");
	snprintf(mid, sizeof(mid), "%s", v ? v : "");
	v = header(msg, "Content-Type");
	tap_ok(v && strncmp(v, "multipart/related;", 18) == 0 &&
	    strstr(v, "type=\"multipart/alternative\"") != NULL,
	    "multipart/related; type=multipart/alternative");
	tap_ok(v && boundary(v, rel, sizeof(rel)) == 0 &&
	    strncmp(rel, "=_lm_r_", 7) == 0, "its boundary %s", rel);

	hdrs = part(msg, rel, 0, &body, &blen);
	tap_ok(hdrs && strncmp(hdrs, "Content-Type: multipart/alternative;",
	    36) == 0 && boundary(hdrs, alt, sizeof(alt)) == 0,
	    "first part multipart/alternative, boundary %s", alt);
	hdrs = part(msg, alt, 0, &body, &blen);
	tap_ok(hdrs && strncmp(hdrs, "Content-Type: text/plain; "
	    "charset=UTF-8\r\nContent-Transfer-Encoding: quoted-printable",
	    84) == 0, "text/plain, UTF-8, quoted-printable");
	if (hdrs) {
		qp_decode(body, blen, dec);
		TAP_STREQ(dec, "Hello Alice,\nsee you at 8.\n\n"
		    "https://lm.example.org/m/abc?x=1&y=2",
		    "the text, then the link on its own line");
	}
	hdrs = part(msg, alt, 1, &body, &blen);
	tap_ok(hdrs && strncmp(hdrs, "Content-Type: text/html; charset=UTF-8",
	    38) == 0, "then text/html");
	if (hdrs) {
		qp_decode(body, blen, dec);
		tap_ok(strstr(dec, "<p>Hello Alice,<br>\nsee you at 8.<br>\n"
		    "</p>") != NULL, "HTML: the text with <br>");
		tap_ok(strstr(dec, "href=\"https://lm.example.org/m/abc?"
		    "x=1&amp;y=2\"") != NULL, "HTML: the link escaped in href");
		v = strstr(dec, "<img src=\"cid:");
		tap_ok(v != NULL && strstr(v, "width=\"4\" height=\"3\"") !=
		    NULL, "HTML: <img src=cid:...> with the GIF's size");
		if (v) {
			snprintf(cid, sizeof(cid), "<%.*s>",
			    (int)strcspn(v + 14, "\""), v + 14);
		}
	}
	tap_ok(part(msg, alt, 2, &body, &blen) == NULL, "two alternatives");
	hdrs = part(msg, rel, 1, &body, &blen);
	tap_ok(hdrs && strncmp(hdrs, "Content-Type: image/gif", 23) == 0 &&
	    strstr(hdrs, "Content-Transfer-Encoding: base64\r\n") &&
	    strstr(hdrs, "Content-Disposition: inline"),
	    "then image/gif, base64, inline");
	if (hdrs) {
		v = header(hdrs, "Content-ID");
		TAP_STREQ(v, cid, "Content-ID is the <img>'s cid:");
		n = b64_decode(body, blen, raw);
		tap_ok(n == (long)gif_len && memcmp(raw, gif, gif_len) == 0,
		    "the GIF decodes to the same %zu octets", gif_len);
	}
	tap_ok(part(msg, rel, 2, &body, &blen) == NULL, "two related parts");
	snprintf(dec, 256, "\r\n--%s--\r\n", rel);
	tap_ok(strlen(msg) > strlen(dec) &&
	    strcmp(msg + strlen(msg) - strlen(dec), dec) == 0,
	    "ends with the closing delimiter");

	/* Each message has its own ids. */
	build(&m, err, sizeof(err));
	v = header(msg, "Message-ID");
	tap_ok(v && strcmp(v, mid) != 0, "a new Message-ID each time");
	v = header(msg, "Content-Type");
	tap_ok(v && boundary(v, alt, sizeof(alt)) == 0 && strcmp(alt, rel) != 0,
	    "a new boundary each time");

	/* No picture: the alternatives alone. */
	m.gif = NULL;
	tap_ok(build(&m, err, sizeof(err)) == 0, "without a GIF (%s)", err);
	v = header(msg, "Content-Type");
	tap_ok(v && strncmp(v, "multipart/alternative;", 22) == 0,
	    "  it is multipart/alternative");
	tap_ok(strstr(msg, "image/gif") == NULL && strstr(msg, "cid:") == NULL,
	    "  with no image and no cid:");
	free(dec);
	free(raw);
}

/* Display names: atoms plain, the rest encoded. */
/* m with its From set to from, built: the From header it got. */
static const char *
from_header(struct mail_msg *m, const char *from)
{
	char	err[256];

	m->from = from;
	build(m, err, sizeof(err));
	return header(msg, "From");
}

static void
test_names(void)
{
	struct mail_msg	 m;
	char		 err[256];
	const char	*v;

	/* Display names: atoms plain, the rest encoded. */
	m = (struct mail_msg){ 0 };
	base_msg(&m);
	TAP_STREQ(from_header(&m, "Live Mail Service <lm@example.org>"),
	    "Live Mail Service <lm@example.org>", "From: atoms as they are");
	v = from_header(&m, "J\xc3\xb6rg, M. <lm@example.org>");
	tap_ok(v && strncmp(v, "=?UTF-8?B?", 10) == 0 &&
	    strstr(v, "?= <lm@example.org>") != NULL, "From: a name with "
	    "UTF-8 and specials is encoded (%s)", v ? v : "");
	TAP_STREQ(from_header(&m, "\"LiveMail\" <lm@example.org>"),
	    "LiveMail <lm@example.org>",
	    "From: a quoted name loses its quotes");
	TAP_STREQ(from_header(&m, "lm@example.org"), "lm@example.org",
	    "From: a bare address");
	m.from = "<lm@example.org>";
	tap_ok(build(&m, err, sizeof(err)) == 0 &&
	    strcmp(header(msg, "From"), "lm@example.org") == 0,
	    "From: <addr> alone (%s)", err);
}

/* The text part: quoted-printable corners, the link, long addresses. */
static void
test_text(void)
{
	struct mail_msg	 m;
	char		 err[256], dec[4096], longtext[600];
	const char	*v, *body, *hdrs;
	size_t		 blen, longest;
	int		 lok;

	/* Quoted-printable corners. */
	base_msg(&m);
	memset(longtext, 'a', 200);
	memcpy(longtext + 200, " trailing \r\n= equals\rFrom here\n.dot", 36);
	longtext[236] = '\0';
	m.text = longtext;
	lok = build_lines_ok(&m, &longest);
	tap_ok(lok, "a 200-octet line is soft-broken "
	    "(longest %zu)", longest);
	hdrs = NULL;
	v = header(msg, "Content-Type");
	if (v && boundary(v, dec, sizeof(dec)) == 0) {
		char	alt[128];

		hdrs = part(msg, dec, 0, &body, &blen);
		if (hdrs && boundary(hdrs, alt, sizeof(alt)) == 0)
			hdrs = part(msg, alt, 0, &body, &blen);
	}
	tap_ok(hdrs != NULL, "found the text part");
	if (hdrs) {
		char	enc[1024];

		snprintf(enc, sizeof(enc), "%.*s", (int)blen, body);
		tap_ok(strstr(enc, "trailing=20\r\n") != NULL,
		    "a space at the end of a line is =20");
		tap_ok(strstr(enc, "=3D equals") != NULL, "'=' is =3D");
		tap_ok(strstr(enc, "\r\n=46rom here") != NULL,
		    "\"From \" at a line's start is =46rom");
		tap_ok(strstr(enc, "\r\n.dot") != NULL,
		    "a leading dot is left for SMTP to stuff");
		qp_decode(body, blen, dec);
		tap_ok(strncmp(dec + 200, " trailing \n= equals\nFrom here\n"
		    ".dot\n\nhttps://", 44) == 0, "  all decode back, CR and "
		    "CRLF as line breaks");
	}
	/* The text holds the link: not twice. */
	m.text = "Look: https://lm.example.org/m/abc?x=1&y=2 !";
	build(&m, err, sizeof(err));
	v = strstr(msg, "text/plain");
	tap_ok(v && strstr(v, "abc?x=3D1&y=3D2 !\r\n--") != NULL,
	    "a link already in the text is not added again");
	m.text = "<b>bold</b> & \"quotes\" 'too'";
	build(&m, err, sizeof(err));
	tap_ok(strstr(msg, "&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quotes&quot; "
	    "&#39;too&#39;") != NULL, "HTML escapes the text");

	/* Found by fuzz_smtp: "<addr>" over 127 octets overran a buffer. */
	memset(longtext, 'f', 64);
	snprintf(longtext + 64, sizeof(longtext) - 64, "@%0189d", 0);
	memcpy(longtext + 64 + 1 + 60, ".", 1);
	memcpy(longtext + 64 + 1 + 120, ".", 1);
	memcpy(longtext + 64 + 1 + 180, ".x", 2);
	snprintf(dec, sizeof(dec), "LiveMail <%s>", longtext);
	m.from = dec;
	tap_ok(build(&m, err, sizeof(err)) == 0 &&
	    strstr(header(msg, "From"), longtext) != NULL,
	    "a From address of %zu octets in <>", strlen(longtext));
	m.from = "LiveMail <livemail@example.org>";

	/* An address longer than a line keeps a line of its own. */
	memset(longtext, 'l', 64);
	snprintf(longtext + 64, sizeof(longtext) - 64, "@%s.example.org",
	    "very-long-subdomain-name-for-the-test");
	m.to = longtext;
	tap_ok(build(&m, err, sizeof(err)) == 0 &&
	    strcmp(header(msg, "To"), longtext) == 0,
	    "a %zu-octet address goes out whole", strlen(longtext));
}

static void
test_encodings(void)
{
	struct mail_msg	 m;
	char		 err[256], dec[4096], longsub[400];
	const char	*v;
	size_t		 longest, i;
	int		 words, lok;

	base_msg(&m);
	m.subject = "Gr\xc3\xbc\xc3\x9f" "e aus K\xc3\xb6ln";
	build(&m, err, sizeof(err));
	v = header(msg, "Subject");
	tap_ok(v && strncmp(v, "=?UTF-8?B?", 10) == 0, "a UTF-8 subject is an "
	    "encoded-word");
	tap_ok(v && ew_decode(v, dec, sizeof(dec)) == 0 &&
	    strcmp(dec, m.subject) == 0, "  and decodes back");

	/* 100 two-octet characters: several words, none split. */
	for (i = 0; i < 200; i += 2)
		memcpy(longsub + i, "\xc3\xa9", 2);
	longsub[200] = '\0';
	m.subject = longsub;
	lok = build_lines_ok(&m, &longest);
	tap_ok(lok, "a long UTF-8 subject folds to <= 78 "
	    "(%zu)", longest);
	v = header(msg, "Subject");
	words = 0;
	for (i = 0; v && v[i]; i++)
		words += strncmp(v + i, "=?UTF-8?B?", 10) == 0;
	tap_ok(v && ew_decode(v, dec, sizeof(dec)) == 0 &&
	    strcmp(dec, longsub) == 0 && words == 5,
	    "  in %d words that decode back", words);
	/* Every word on its own is whole UTF-8: é never split. */
	tap_ok(v && strstr(v, "=?UTF-8?B?w6nDqcOpw6nDqcOpw6nDqcOpw6nDqcOp"
	    "w6nDqcOpw6nDqcOpw6nDqcOp?=") != NULL,
	    "  42 octets to a word, on a character boundary");

	/* A long ASCII subject folds at spaces and unfolds exactly. */
	longsub[0] = '\0';
	for (i = 0; i < 20; i++)
		strcat(longsub, i ? " word" : "Subject");
	strcat(longsub, "  two spaces");
	m.subject = longsub;
	lok = build_lines_ok(&m, &longest);
	tap_ok(lok && strstr(msg, "Subject: Subject word")
	    != NULL, "a long ASCII subject folds (longest %zu)", longest);
	TAP_STREQ(header(msg, "Subject"), longsub, "  and unfolds to itself");
	m.subject = "looks =?like?= a word";
	build(&m, err, sizeof(err));
	v = header(msg, "Subject");
	tap_ok(v && ew_decode(v, dec, sizeof(dec)) == 0 &&
	    strcmp(dec, m.subject) == 0, "\"=?\" in a subject is encoded");
	memset(longsub, 'x', 100);
	longsub[100] = '\0';
	m.subject = longsub;
	lok = build_lines_ok(&m, &longest);
	tap_ok(lok && (v = header(msg, "Subject")) &&
	    ew_decode(v, dec, sizeof(dec)) == 0 && strcmp(dec, longsub) == 0,
	    "a 100-octet word is encoded to fold");
	m.subject = "";
	tap_ok(build(&m, err, sizeof(err)) == 0 && strstr(msg,
	    "\r\nSubject:\r\n") != NULL, "an empty subject");

	test_names();
	test_text();
}

struct bad_case {
	const char	*what;
	int		 field;
	const char	*value;
	const char	*want;
};

/* Refused: no date, no message, a long address, a bad or big picture,
 * a long text. */
static void
test_errors_limits(void)
{
	struct mail_msg	 m;
	struct wbuf	 b;
	char		 err[256], big[MAIL_ADDR_MAX + 10];

	base_msg(&m);
	m.date = 0;
	tap_ok(build(&m, err, sizeof(err)) == -1 &&
	    strcmp(err, "missing field: date") == 0, "refused: no date (%s)",
	    err);
	wbuf_init(&b);
	tap_ok(mail_build(NULL, &b, err, sizeof(err)) == -1 &&
	    strcmp(err, "missing field: message") == 0, "refused: no message");
	wbuf_free(&b);
	base_msg(&m);
	memset(big, 'a', 64);
	big[64] = '@';
	memset(big + 65, 'b', MAIL_ADDR_MAX - 64);
	big[MAIL_ADDR_MAX + 1] = '\0';
	m.to = big;
	tap_ok(build(&m, err, sizeof(err)) == -1 &&
	    strcmp(err, "To: not an address we send to") == 0,
	    "refused: a 255-octet address");
	base_msg(&m);
	m.gif = (const uint8_t *)"JFIF not a GIF";
	m.gif_len = 14;
	tap_ok(build(&m, err, sizeof(err)) == -1 &&
	    strcmp(err, "picture: not a GIF") == 0, "refused: a picture that "
	    "is not a GIF (%s)", err);
	m.gif_len = MAIL_GIF_MAX + 1;
	tap_ok(build(&m, err, sizeof(err)) == -1 &&
	    strncmp(err, "picture: larger than", 20) == 0,
	    "refused before reading: a GIF over the limit (%s)", err);
	base_msg(&m);
	{
		char *t = malloc(MAIL_TEXT_MAX + 2);

		memset(t, 'a', MAIL_TEXT_MAX + 1);
		t[MAIL_TEXT_MAX + 1] = '\0';
		m.text = t;
		tap_ok(build(&m, err, sizeof(err)) == -1 &&
		    strcmp(err, "text: longer than 65536 octets") == 0,
		    "refused: text over the limit (%s)", err);
		free(t);
	}
}

static void
test_errors(void)
{
	static const struct bad_case	cases[] = {
		{ "no from", 0, NULL, "missing field: from" },
		{ "no to", 1, NULL, "missing field: to" },
		{ "no subject", 2, NULL, "missing field: subject" },
		{ "no text", 3, NULL, "missing field: text" },
		{ "no link", 4, NULL, NULL },
		{ "no message-id domain", 5, NULL,
		    "missing field: message_id_domain" },
		{ "From with CRLF", 0, "lm@example.org\r\nBcc: x@y.z",
		    "From: not an address we send to" },
		{ "From without @", 0, "LiveMail <livemail>",
		    "From: not an address we send to" },
		{ "From without >", 0, "LiveMail <lm@example.org",
		    "From: not an address we send to" },
		{ "From with text after >", 0, "A <lm@example.org> x",
		    "From: not an address we send to" },
		{ "From name with LF", 0, "Live\nMail <lm@example.org>",
		    "From: display name holds 0x0a" },
		{ "From name with a quote", 0, "\"L\"M\" <lm@example.org>",
		    "From: display name holds 0x22" },
		{ "From name bad UTF-8", 0, "Live\xc3 <lm@example.org>",
		    "From: display name: bad UTF-8" },
		{ "To with CRLF", 1, "a@example.net\r\n",
		    "To: not an address we send to" },
		{ "To without @", 1, "alice", "To: not an address we send to" },
		{ "To with <>", 1, "<a@example.net>",
		    "To: not an address we send to" },
		{ "To with a space", 1, "a b@example.net",
		    "To: not an address we send to" },
		{ "To, two addresses", 1, "a@x.org,b@y.org",
		    "To: not an address we send to" },
		{ "subject with CRLF", 2, "Hi\r\nBcc: x@y.z",
		    "subject: control character 0x0d at octet 2" },
		{ "subject bad UTF-8", 2, "caf\xe9",
		    "subject: bad UTF-8 at octet 3" },
		{ "subject overlong UTF-8", 2, "\xc0\xaf",
		    "subject: bad UTF-8 at octet 0" },
		{ "subject surrogate", 2, "a\xed\xa0\x80",
		    "subject: bad UTF-8 at octet 1" },
		{ "text bad UTF-8", 3, "ok\n\xff",
		    "text: bad UTF-8 at octet 3" },
		{ "link not http", 4, "javascript:alert(1)",
		    "link: not an http:// or https:// URL" },
		{ "link with a space", 4, "http://x.org/a b",
		    "link: octet 0x20 at 14" },
		{ "link with UTF-8", 4, "http://x.org/\xc3\xa9",
		    "link: octet 0xc3 at 13" },
		{ "link too long", 4, NULL, "link: longer than 2048 octets" },
		{ "message-id domain bad", 5, "exa mple.org",
		    "message_id_domain: not a host name" },
		{ "message-id domain dot", 5, ".org",
		    "message_id_domain: not a host name" },
	};
	struct mail_msg	 m;
	/* The field a case sets, by its number. */
	const char	**field[] = { &m.from, &m.to, &m.subject, &m.text,
	    &m.link, &m.message_id_domain };
	struct wbuf	 b;
	char		 err[256];
	size_t		 i;
	int		 rc;
	static char	 longlink[MAIL_LINK_MAX + 2];

	memcpy(longlink, "http://", 7);
	memset(longlink + 7, 'a', MAIL_LINK_MAX - 6);

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		base_msg(&m);
		*field[cases[i].field] = cases[i].value;
		/* Link NULL: too long (want set) or missing. */
		if (field[cases[i].field] == &m.link && m.link == NULL)
			m.link = cases[i].want ? longlink : NULL;
		wbuf_init(&b);
		wbuf_addstr(&b, "keep");
		err[0] = '\0';
		rc = mail_build(&m, &b, err, sizeof(err));
		if (cases[i].want)
			tap_ok(rc == -1 && strcmp(err, cases[i].want) == 0 &&
			    b.len == 4 && !b.failed, "refused: %s (%s)",
			    cases[i].what, err);
		else
			tap_ok(rc == -1 && strcmp(err, "missing field: link") ==
			    0 && b.len == 4, "refused: %s (%s)", cases[i].what,
			    err);
		wbuf_free(&b);
	}
	test_errors_limits();
}

static void
test_addr(void)
{
	static const char	*good[] = {
		"a@b", "alice@example.net", "first.last+tag@sub.example.org",
		"o'brien@x-y.example", "{x}|~!#$%&*/=?^_`@example.org",
	};
	static const char	*bad[] = {
		"", "@example.org", "alice@", "alice", "a@@b", "a b@c.d",
		"a@b c", "<a@b>", "a@b\r\n", "a\n@b", ".a@b", "a.@b", "a..b@c",
		"a@.b", "a@b.", "a@b..c", "a@-b.c", "a@b-.c", "\"a\"@b",
		"a(b)@c", "a,b@c", "a;b@c", "a:b@c", "a\\b@c", "a[b]@c",
		"a@[1.2.3.4]", "caf\xc3\xa9@x.org", "a@b_c.d", "a\x7f@b",
	};
	char	 s[300];
	size_t	 i;

	for (i = 0; i < sizeof(good) / sizeof(good[0]); i++)
		tap_ok(mail_addr_valid(good[i]) == 0, "address ok: %s",
		    good[i]);
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
		tap_ok(mail_addr_valid(bad[i]) == -1, "address refused: #%zu",
		    i);
	tap_ok(mail_addr_valid(NULL) == -1, "address refused: NULL");
	memset(s, 'a', 65);
	strcpy(s + 65, "@b");
	tap_ok(mail_addr_valid(s) == -1, "address refused: 65-octet local");
	s[64] = '@';
	s[65] = 'b';
	s[66] = '\0';
	tap_ok(mail_addr_valid(s) == 0, "address ok: 64-octet local");
	/* 64 + 1 + 189 = 254 octets, labels of 63 at most. */
	memset(s + 65, 'c', 189);
	s[65 + 63] = s[65 + 127] = '.';
	s[254] = '\0';
	tap_ok(mail_addr_valid(s) == 0, "address ok: 254 octets");
	strcpy(s + 254, "c");
	tap_ok(mail_addr_valid(s) == -1, "address refused: 255 octets");
	memset(s, 'c', 70);
	s[0] = 'a';
	s[1] = '@';
	s[70] = '\0';
	tap_ok(mail_addr_valid(s) == -1, "address refused: a 68-octet label");

	tap_ok(mail_from_addr("LiveMail <lm@example.org>", s, sizeof(s)) ==
	    0 && strcmp(s, "lm@example.org") == 0, "from_addr: Name <addr>");
	tap_ok(mail_from_addr("\"Live Mail\" <lm@x.org>", s, sizeof(s)) ==
	    0 && strcmp(s, "lm@x.org") == 0, "from_addr: \"Name\" <addr>");
	tap_ok(mail_from_addr("lm@x.org", s, sizeof(s)) == 0 &&
	    strcmp(s, "lm@x.org") == 0, "from_addr: addr");
	tap_ok(mail_from_addr("LM <lm@x.org", s, sizeof(s)) == -1 &&
	    mail_from_addr("LM <lm> x", s, sizeof(s)) == -1 &&
	    mail_from_addr("lm@x.org", s, 8) == -1 &&
	    mail_from_addr(NULL, s, sizeof(s)) == -1, "from_addr: refusals");
}

/* The 3D player's link: in both parts when given, checked as the link. */
static void
test_link3d(void)
{
	struct mail_msg	 m;
	char		 err[256];
	const char	*v;

	base_msg(&m);
	tap_ok(build(&m, err, sizeof(err)) == 0 &&
	    strstr(msg, "Turn the head") == NULL, "no link3d: no 3D link");
	m.link3d = "https://lm.example.org/m/abc#3d";
	tap_ok(build(&m, err, sizeof(err)) == 0, "link3d: builds (%s)", err);
	v = strstr(msg, "text/plain");
	tap_ok(v != NULL && strstr(v, MAIL_3D_TEXT
	    "https://lm.example.org/m/abc#3d") != NULL, "text: \"%s\" and "
	    "the 3D link", MAIL_3D_TEXT);
	v = strstr(msg, "text/html");
	tap_ok(v != NULL && strstr(v, "<a href=3D\"https://lm.example.org/m/"
	    "abc#3d\">" MAIL_3D_HTML "</a>") != NULL, "HTML: the 3D link");
	m.link3d = "javascript:alert(1)";
	tap_ok(build(&m, err, sizeof(err)) == -1 && strcmp(err, "link3d: not "
	    "an http:// or https:// URL") == 0, "a bad link3d refused (%s)",
	    err);
}

int
main(void)
{
	struct image	im;
	char		err[256];
	int		x, y;

	/* A real 4 x 3 GIF from the project's own encoder. */
	if (image_alloc(&im, 4, 3, 3) == -1)
		return 1;
	for (y = 0; y < 3; y++)
		for (x = 0; x < 4; x++)
			im.px[y * im.stride + x * 3] = (uint8_t)(x * 60 + y);
	if (gif_enc_still(&im, &gif, &gif_len, err, sizeof(err)) == -1) {
		printf("Bail out! %s\n", err);
		return 1;
	}
	image_free(&im);
	test_structure();
	test_encodings();
	test_errors();
	test_addr();
	test_link3d();
	free(gif);
	return tap_done();
}
