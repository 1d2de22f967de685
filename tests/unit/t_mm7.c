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
 * core/msg/mm7.c: the SubmitReq taken apart again (MIME split here, the SOAP
 * envelope read by libxml2 with XPath and namespaces), the refusals with
 * their messages, and the SubmitRsp / fault parser.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include "mm7.h"
#include "mms.h"
#include "tap.h"
#include "wbuf.h"
#include "testmms.h"

/* A 2x2 GIF89a. */
static const uint8_t gif[] = {
	'G', 'I', 'F', '8', '9', 'a', 2, 0, 2, 0, 0x80, 0, 0,
	0xff, 0xff, 0xff, 0, 0, 0, 0x2c, 0, 0, 0, 0, 2, 0, 2, 0, 0,
	2, 2, 0x84, 0x51, 0, 0x3b
};
static const char text[] = "Alice says: \xc3\xa7" "a va? \xf0\x9f\x98\x80";

struct tpart {
	const uint8_t	*head, *body;
	size_t		 headlen, bodylen;
};

static struct wbuf	smil;
static struct mms_part	parts[3];

static void
sample(struct mm7_submit *s)
{
	char	err[128];

	if (smil.len == 0 && mms_smil(&smil, "face.gif", 0, "text.txt", 8000,
	    176, 144, err, sizeof(err)) == -1) {
		fprintf(stderr, "smil: %s\n", err);
		exit(1);
	}
	testmms_parts(parts, &smil, "image/gif", "face.gif", gif, sizeof(gif),
	    text);
	memset(s, 0, sizeof(*s));
	s->transaction_id = "lm-tx-7";
	s->vasp_id = "livemail";
	s->vas_id = "faces";
	s->sender = "84444";
	s->to = "+447700900999";
	s->subject = "A message from Alice \xe2\x98\xba";
	s->service_code = "lm-mms";
	s->delivery_report = 1;
	s->parts = parts;
	s->nparts = 3;
}

/* The value of parameter name in a Content-Type value, into buf. */
static int
param(const char *ctype, size_t len, const char *name, char *buf,
    size_t buflen)
{
	char		 pat[64];
	const char	*p, *end = ctype + len, *q;

	snprintf(pat, sizeof(pat), "; %s=\"", name);
	for (p = ctype; p + strlen(pat) <= end; p++)
		if (strncmp(p, pat, strlen(pat)) == 0) {
			p += strlen(pat);
			if ((q = memchr(p, '"', (size_t)(end - p))) == NULL ||
			    (size_t)(q - p) >= buflen)
				return -1;
			memcpy(buf, p, (size_t)(q - p));
			buf[q - p] = '\0';
			return 0;
		}
	return -1;
}

/* The value of header name in a part's head (one line), or NULL. */
static const char *
header(const struct tpart *t, const char *name, char *buf, size_t buflen)
{
	const char	*h = (const char *)t->head, *end = h + t->headlen;
	const char	*eol;
	size_t		 n = strlen(name);

	while (h < end) {
		eol = memchr(h, '\r', (size_t)(end - h));
		if (eol == NULL)
			eol = end;
		if ((size_t)(eol - h) > n + 2 && strncasecmp(h, name, n) == 0 &&
		    h[n] == ':' && h[n + 1] == ' ') {
			snprintf(buf, buflen, "%.*s", (int)(eol - h - n - 2),
			    h + n + 2);
			return buf;
		}
		h = eol + 2;
	}
	return NULL;
}

/* Split a multipart body (RFC 2046 §5.1.1) at boundary; -1 if malformed. */
static int
split(const uint8_t *b, size_t len, const char *boundary, struct tpart *out,
    int max)
{
	char		 dash[128];
	const uint8_t	*p, *end = b + len, *q, *hend;
	size_t		 dl;
	int		 n = 0;

	snprintf(dash, sizeof(dash), "--%s", boundary);
	dl = strlen(dash);
	if (len < dl + 2 || memcmp(b, dash, dl) != 0 ||
	    memcmp(b + dl, "\r\n", 2) != 0)
		return -1;
	p = b + dl + 2;
	for (;;) {
		for (q = p; q + dl + 2 <= end; q++)
			if (q[0] == '\r' && q[1] == '\n' &&
			    memcmp(q + 2, dash, dl) == 0)
				break;
		if (q + dl + 2 > end || n == max)
			return -1;
		for (hend = p; hend + 4 <= q; hend++)
			if (memcmp(hend, "\r\n\r\n", 4) == 0)
				break;
		if (hend + 4 > q + 2)
			return -1;
		out[n].head = p;
		out[n].headlen = (size_t)(hend - p);
		out[n].body = hend + 4;
		out[n].bodylen = (size_t)(q - hend - 4);
		n++;
		q += 2 + dl;
		/* The close delimiter, then nothing or CRLF (epilogue). */
		if (q + 2 <= end && memcmp(q, "--", 2) == 0)
			return q + 2 == end || (q + 4 == end &&
			    memcmp(q + 2, "\r\n", 2) == 0) ? n : -1;
		if (q + 2 > end || memcmp(q, "\r\n", 2) != 0)
			return -1;
		p = q + 2;
	}
}

static int
b64val(int c)
{
	const char	*a = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
			    "abcdefghijklmnopqrstuvwxyz0123456789+/";
	const char	*p = c ? strchr(a, c) : NULL;

	return p ? (int)(p - a) : -1;
}

/* Strict enough: lines of at most 76, padding only at the end. */
static size_t
unbase64(const struct tpart *t, uint8_t *out, size_t max)
{
	uint32_t	v = 0;
	size_t		i, n = 0, col = 0, k = 0, pad = 0;

	for (i = 0; i < t->bodylen; i++) {
		int	c = t->body[i], d;

		if (c == '\r' && i + 1 < t->bodylen && t->body[i + 1] == '\n') {
			i++;
			col = 0;
			continue;
		}
		if (++col > 76)
			return (size_t)-1;
		if (c == '=') {
			pad++;
			d = 0;
		} else if (pad || (d = b64val(c)) < 0)
			return (size_t)-1;
		v = v << 6 | (uint32_t)d;
		if (++k == 4) {
			if (n + 3 > max)
				return (size_t)-1;
			out[n++] = (uint8_t)(v >> 16);
			out[n++] = (uint8_t)(v >> 8);
			out[n++] = (uint8_t)v;
			k = 0;
			v = 0;
		}
	}
	return k == 0 && pad <= 2 ? n - pad : (size_t)-1;
}

/* The text of the first node at xpath (in buf), or NULL. */
static const char *
xp(xmlXPathContextPtr x, const char *path, char *buf, size_t buflen)
{
	xmlXPathObjectPtr	 o;
	xmlChar			*t;

	o = xmlXPathEvalExpression((const xmlChar *)path, x);
	if (o == NULL || o->nodesetval == NULL ||
	    o->nodesetval->nodeNr == 0) {
		xmlXPathFreeObject(o);
		return NULL;
	}
	t = xmlNodeGetContent(o->nodesetval->nodeTab[0]);
	snprintf(buf, buflen, "%s", t ? (const char *)t : "");
	xmlFree(t);
	xmlXPathFreeObject(o);
	return buf;
}

struct req {
	struct wbuf		 body;
	char			 ctype[256];
	char			 outer[64], inner[64];
	struct tpart		 top[4], in[MM7_PARTS_MAX + 1];
	int			 ntop, nin;
	xmlDocPtr		 doc;
	xmlXPathContextPtr	 x;
};

static int
req_build(const struct mm7_submit *s, struct req *r)
{
	char	err[256], buf[256];

	memset(r, 0, sizeof(*r));
	wbuf_init(&r->body);
	if (mm7_submit_req(s, &r->body, r->ctype, sizeof(r->ctype), err,
	    sizeof(err)) == -1) {
		tap_diag("mm7_submit_req: %s", err);
		return -1;
	}
	if (param(r->ctype, strlen(r->ctype), "boundary", r->outer,
	    sizeof(r->outer)) == -1 ||
	    (r->ntop = split(r->body.data, r->body.len, r->outer, r->top, 4))
	    != 2 || header(&r->top[1], "Content-Type", buf, sizeof(buf)) ==
	    NULL || param(buf, strlen(buf), "boundary", r->inner,
	    sizeof(r->inner)) == -1)
		return -1;
	r->nin = split(r->top[1].body, r->top[1].bodylen, r->inner, r->in,
	    MM7_PARTS_MAX + 1);
	r->doc = xmlReadMemory((const char *)r->top[0].body,
	    (int)r->top[0].bodylen, NULL, NULL, XML_PARSE_NONET |
	    XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	if (r->doc == NULL || (r->x = xmlXPathNewContext(r->doc)) == NULL)
		return -1;
	xmlXPathRegisterNs(r->x, (const xmlChar *)"env",
	    (const xmlChar *)MM7_NS_SOAP_ENV);
	xmlXPathRegisterNs(r->x, (const xmlChar *)"mm7",
	    (const xmlChar *)(s->mm7_ns ? s->mm7_ns : MM7_NS_DEFAULT));
	return 0;
}

static void
req_free(struct req *r)
{
	xmlXPathFreeContext(r->x);
	xmlFreeDoc(r->doc);
	wbuf_free(&r->body);
}

#define SR	"/env:Envelope/env:Body/mm7:SubmitReq/mm7:"

/* The schema's xs:sequence: SubmitReq's elements in order. */
static void
t_envelope_order(struct req *r)
{
	char			 buf[512];
	const char		*v;
	xmlNode			*n;
	struct wbuf		 order;

	wbuf_init(&order);
	v = xp(r->x, "/env:Envelope/env:Body/mm7:SubmitReq", buf, sizeof(buf));
	if (v != NULL) {
		xmlXPathObjectPtr o = xmlXPathEvalExpression((const xmlChar *)
		    "/env:Envelope/env:Body/mm7:SubmitReq/*", r->x);

		for (int i = 0; o && o->nodesetval &&
		    i < o->nodesetval->nodeNr; i++) {
			n = o->nodesetval->nodeTab[i];
			wbuf_printf(&order, "%s%s", i ? " " : "", n->name);
		}
		xmlXPathFreeObject(o);
	}
	wbuf_addc(&order, 0);
	TAP_STREQ((const char *)order.data, "MM7Version SenderIdentification "
	    "Recipients ServiceCode DeliveryReport Subject Content",
	    "SubmitReq's elements in the schema's order");
	wbuf_free(&order);
}

/* The content part: multipart/related with the SMIL, GIF and text. */
static void
t_envelope_parts(struct req *r)
{
	char	buf[512];

	TAP_STREQ(header(&r->top[1], "Content-ID", buf, sizeof(buf)),
	    "<mm7-content>", "the second part has the Content-ID of href");
	header(&r->top[1], "Content-Type", buf, sizeof(buf));
	tap_ok(strncmp(buf, "multipart/related; ", 19) == 0 &&
	    strstr(buf, "type=\"application/smil\"") &&
	    strstr(buf, "start=\"<smil>\""), "it is multipart/related, type "
	    "application/smil, start <smil>");
	tap_ok(r->nin == 3, "with the three parts (%d)", r->nin);
	if (r->nin == 3) {
		uint8_t	dec[256];
		size_t	n64;

		TAP_STREQ(header(&r->in[0], "Content-ID", buf, sizeof(buf)),
		    "<smil>", "inner part 1: the SMIL");
		tap_ok(r->in[0].bodylen == smil.len && memcmp(r->in[0].body,
		    smil.data, smil.len) == 0 && strcmp(header(&r->in[0],
		    "Content-Transfer-Encoding", buf, sizeof(buf)), "7bit") ==
		    0, "the SMIL as it is, 7bit");
		TAP_STREQ(header(&r->in[1], "Content-Type", buf, sizeof(buf)),
		    "image/gif", "inner part 2: image/gif");
		TAP_STREQ(header(&r->in[1], "Content-Transfer-Encoding", buf,
		    sizeof(buf)), "base64", "in base64");
		n64 = unbase64(&r->in[1], dec, sizeof(dec));
		tap_ok(n64 == sizeof(gif) && memcmp(dec, gif, n64) == 0,
		    "the GIF decodes to the same octets");
		TAP_STREQ(header(&r->in[1], "Content-Location", buf,
		    sizeof(buf)), "face.gif", "with its Content-Location");
		TAP_STREQ(header(&r->in[2], "Content-Type", buf, sizeof(buf)),
		    "text/plain; charset=\"utf-8\"", "inner part 3: text/plain "
		    "UTF-8");
		tap_ok(r->in[2].bodylen == strlen(text) && memcmp(r->in[2].body,
		    text, strlen(text)) == 0 && strcmp(header(&r->in[2],
		    "Content-Transfer-Encoding", buf, sizeof(buf)), "8bit") ==
		    0, "the text as it is, 8bit");
	}
}

/* Every SMIL src is a Content-Location of a part. */
static void
t_envelope_smil(struct req *r)
{
	char	buf[512];

	{
		xmlDocPtr		sd = xmlReadMemory((const char *)
		    smil.data, (int)smil.len, NULL, NULL, XML_PARSE_NONET);
		xmlXPathContextPtr	sx = xmlXPathNewContext(sd);
		xmlXPathObjectPtr	o = xmlXPathEvalExpression(
		    (const xmlChar *)"//@src", sx);
		int			good = o && o->nodesetval &&
		    o->nodesetval->nodeNr == 2;

		for (int i = 0; good && i < o->nodesetval->nodeNr; i++) {
			xmlChar	*src = xmlNodeGetContent(
			    o->nodesetval->nodeTab[i]);
			int	found = 0;

			for (int k = 0; k < r->nin; k++)
				if (header(&r->in[k], "Content-Location", buf,
				    sizeof(buf)) && strcmp(buf,
				    (const char *)src) == 0)
					found = 1;
			good = found;
			xmlFree(src);
		}
		tap_ok(good, "each SMIL src names a part's Content-Location");
		xmlXPathFreeObject(o);
		xmlXPathFreeContext(sx);
		xmlFreeDoc(sd);
	}
}

static void
t_envelope(void)
{
	struct mm7_submit	 s;
	struct req		 r;
	char			 buf[512];

	sample(&s);
	tap_ok(req_build(&s, &r) == 0, "a SubmitReq is built, split in two "
	    "parts and its SOAP part is well-formed XML");
	tap_ok(strncmp(r.ctype, "multipart/related; boundary=\"", 29) == 0 &&
	    strstr(r.ctype, "; type=\"text/xml\"") != NULL &&
	    strstr(r.ctype, "; start=\"<soap-start>\"") != NULL,
	    "Content-Type: multipart/related, type text/xml, start "
	    "<soap-start>");
	TAP_STREQ(header(&r.top[0], "Content-ID", buf, sizeof(buf)),
	    "<soap-start>", "the first part is the start");
	TAP_STREQ(header(&r.top[0], "Content-Type", buf, sizeof(buf)),
	    "text/xml; charset=\"utf-8\"", "the SOAP part is text/xml UTF-8");
	TAP_STREQ(header(&r.top[0], "Content-Transfer-Encoding", buf,
	    sizeof(buf)), "8bit", "a UTF-8 subject makes it 8bit");
	TAP_STREQ(xp(r.x, "/env:Envelope/env:Header/mm7:TransactionID", buf,
	    sizeof(buf)), "lm-tx-7", "Header/TransactionID in the MM7 "
	    "namespace");
	TAP_STREQ(xp(r.x, "/env:Envelope/env:Header/mm7:TransactionID/"
	    "@env:mustUnderstand", buf, sizeof(buf)), "1",
	    "TransactionID has env:mustUnderstand=\"1\"");
	TAP_STREQ(xp(r.x, SR "MM7Version", buf, sizeof(buf)), "5.3.0",
	    "Body/SubmitReq/MM7Version 5.3.0 (REL-5-MM7-1-0)");
	TAP_STREQ(xp(r.x, SR "SenderIdentification/mm7:VASPID", buf,
	    sizeof(buf)), "livemail", "SenderIdentification/VASPID");
	TAP_STREQ(xp(r.x, SR "SenderIdentification/mm7:VASID", buf,
	    sizeof(buf)), "faces", "SenderIdentification/VASID");
	TAP_STREQ(xp(r.x, SR "SenderIdentification/mm7:SenderAddress/"
	    "mm7:ShortCode", buf, sizeof(buf)), "84444",
	    "SenderAddress/ShortCode");
	TAP_STREQ(xp(r.x, SR "Recipients/mm7:To/mm7:Number", buf,
	    sizeof(buf)), "447700900999", "Recipients/To/Number, no +");
	TAP_STREQ(xp(r.x, SR "ServiceCode", buf, sizeof(buf)), "lm-mms",
	    "ServiceCode");
	TAP_STREQ(xp(r.x, SR "DeliveryReport", buf, sizeof(buf)), "true",
	    "DeliveryReport true");
	TAP_STREQ(xp(r.x, SR "Subject", buf, sizeof(buf)),
	    "A message from Alice \xe2\x98\xba", "Subject, UTF-8");
	TAP_STREQ(xp(r.x, SR "Content/@href", buf, sizeof(buf)),
	    "cid:mm7-content", "Content href=\"cid:mm7-content\"");
	t_envelope_order(&r);
	t_envelope_parts(&r);
	t_envelope_smil(&r);
	req_free(&r);
}

static void
t_variants(void)
{
	struct mm7_submit	 s;
	struct req		 r, r2;
	char			 buf[512], bnd[64], txt[256];
	struct mms_part		 p2[3];

	sample(&s);
	req_build(&s, &r);
	req_build(&s, &r2);
	tap_ok(r.body.len == r2.body.len && memcmp(r.body.data, r2.body.data,
	    r.body.len) == 0 && strcmp(r.ctype, r2.ctype) == 0,
	    "the same message gives the same bytes");
	req_free(&r2);
	snprintf(bnd, sizeof(bnd), "%s", r.inner);
	req_free(&r);

	sample(&s);
	s.subject = "<b> & \"quotes\" 'too' ]]> \xc3\xa9";
	s.transaction_id = "tx&<1>";
	req_build(&s, &r);
	TAP_STREQ(xp(r.x, SR "Subject", buf, sizeof(buf)), s.subject,
	    "markup in the subject reads back as text");
	TAP_STREQ(xp(r.x, "/env:Envelope/env:Header/mm7:TransactionID", buf,
	    sizeof(buf)), "tx&<1>", "and in the TransactionID");
	tap_ok(!strstr((const char *)r.top[0].body, "<b>") &&
	    strstr((const char *)r.top[0].body, "&lt;b&gt; &amp;") != NULL,
	    "escaped as &lt; &gt; &amp;");
	req_free(&r);

	sample(&s);
	s.keep_plus = 1;
	s.vas_id = NULL;
	s.service_code = NULL;
	s.subject = NULL;
	s.delivery_report = 0;
	s.mm7_ns = MM7_NS_PREFIX "REL-6-MM7-1-4";
	s.mm7_version = "6.8.0";
	req_build(&s, &r);
	TAP_STREQ(xp(r.x, SR "Recipients/mm7:To/mm7:Number", buf,
	    sizeof(buf)), "+447700900999", "keep_plus keeps the +");
	tap_ok(xp(r.x, SR "SenderIdentification/mm7:VASID", buf, sizeof(buf))
	    == NULL && xp(r.x, SR "ServiceCode", buf, sizeof(buf)) == NULL &&
	    xp(r.x, SR "Subject", buf, sizeof(buf)) == NULL,
	    "no VASID, ServiceCode or Subject when not given");
	TAP_STREQ(xp(r.x, SR "DeliveryReport", buf, sizeof(buf)), "false",
	    "DeliveryReport false");
	TAP_STREQ(xp(r.x, SR "MM7Version", buf, sizeof(buf)), "6.8.0",
	    "another namespace and MM7Version when asked (REL-6-MM7-1-4)");
	TAP_STREQ(header(&r.top[0], "Content-Transfer-Encoding", buf,
	    sizeof(buf)), "7bit", "an ASCII envelope is 7bit");
	req_free(&r);

	/* A text that holds the boundary the message would get. */
	sample(&s);
	snprintf(txt, sizeof(txt), "look:\r\n--%s\r\nContent-Type: x/y\r\n",
	    bnd);
	parts[2].data = (const uint8_t *)txt;
	parts[2].len = strlen(txt);
	req_build(&s, &r);
	tap_ok(strcmp(r.inner, bnd) != 0 && r.nin == 3 &&
	    r.in[2].bodylen == strlen(txt) &&
	    memcmp(r.in[2].body, txt, strlen(txt)) == 0,
	    "a text holding the boundary gets another boundary (%s)",
	    r.inner);
	req_free(&r);

	sample(&s);
	parts[2].data = (const uint8_t *)"two\nlines";
	parts[2].len = 9;
	req_build(&s, &r);
	{
		uint8_t	dec[64];
		size_t	n = r.nin == 3 ? unbase64(&r.in[2], dec, sizeof(dec)) :
			    0;

		tap_ok(r.nin == 3 && strcmp(header(&r.in[2],
		    "Content-Transfer-Encoding", buf, sizeof(buf)), "base64")
		    == 0 && n == 9 && memcmp(dec, "two\nlines", 9) == 0,
		    "a text with bare LF goes base64 (RFC 2045 §2.7)");
	}
	req_free(&r);

	sample(&s);
	memcpy(p2, parts, sizeof(p2));
	p2[0].content_id = NULL;
	p2[1].content_id = NULL;
	s.parts = p2;
	req_build(&s, &r);
	tap_ok(r.nin == 3 && strcmp(header(&r.in[0], "Content-ID", buf,
	    sizeof(buf)), "<smil>") == 0 && strcmp(header(&r.in[1],
	    "Content-ID", buf, sizeof(buf)), "<part2>") == 0 &&
	    strstr(r.ctype, "start=\"<soap-start>\"") != NULL,
	    "parts without Content-ID get <smil> and <partN>");
	req_free(&r);
}

static void
t_refused(void)
{
	static char		 big[MM7_SUBJECT_MAX + 2];
	static const uint8_t	 badutf[] = { 'a', 0xc3, 0x28 };
	struct mm7_submit	 s;
	struct mms_part		 p2[3];
	struct wbuf		 out;
	char			 ctype[256], err[256];
	size_t			 i;
	static const struct {
		const char	*what, *want;
	} cases[] = {
		{ "no transaction id", "transaction_id is missing" },
		{ "no vasp id", "vasp_id is missing" },
		{ "no sender", "sender is missing" },
		{ "no to", "to is missing" },
		{ "national number",
		    "to is not an E.164 number (+ and 1 to 15 digits)" },
		{ "16 digits",
		    "to is not an E.164 number (+ and 1 to 15 digits)" },
		{ "+0 number",
		    "to is not an E.164 number (+ and 1 to 15 digits)" },
		{ "subject not UTF-8", "subject is not UTF-8" },
		{ "subject with a control character",
		    "subject has a character XML or a header cannot carry "
		    "(U+0001)" },
		{ "subject with a newline",
		    "subject has a character XML or a header cannot carry "
		    "(U+000A)" },
		{ "subject too long", "subject is longer than 160 octets" },
		{ "transaction id with U+FFFE",
		    "transaction_id has a character XML or a header cannot "
		    "carry (U+FFFE)" },
		{ "vasp id with a blank at the end",
		    "vasp_id has leading or trailing spaces" },
		{ "no parts", "a message needs parts" },
		{ "too many parts", "more than 16 parts" },
		{ "SMIL not first",
		    "part 1 must be the SMIL (application/smil)" },
		{ "bad content type",
		    "part 2: no or a bad content type (type/subtype)" },
		{ "bad Content-ID",
		    "part 2: bad Content-ID (<id> of printable ASCII)" },
		{ "Content-ID twice",
		    "part 3: Content-ID <face> is used twice" },
		{ "reserved Content-ID",
		    "part 2: Content-ID <mm7-content> is reserved" },
		{ "Content-Location with a blank", "part 2: bad "
		    "Content-Location (printable ASCII, no blanks or quotes)" },
		{ "text/plain utf-8 that is not", "part 3: text is not UTF-8" },
		{ "part with no data", "part 2: no data" },
		{ "bad charset", "part 3: bad charset" },
		{ "bad namespace", "mm7_ns is not an MM7 schema namespace" },
		{ "bad version", "mm7_version is not x.y.z" },
		{ "ctype too small", "ctype needs 93 octets" },
	};

	memset(big, 'x', sizeof(big) - 1);
	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		size_t	ctlen = sizeof(ctype);

		sample(&s);
		memcpy(p2, parts, sizeof(p2));
		s.parts = p2;
		switch (i) {
		case 0: s.transaction_id = NULL; break;
		case 1: s.vasp_id = ""; break;
		case 2: s.sender = NULL; break;
		case 3: s.to = NULL; break;
		case 4: s.to = "07700900999"; break;
		case 5: s.to = "+4477009009991234"; break;
		case 6: s.to = "+0447700900999"; break;
		case 7: s.subject = "caf\xe9"; break;
		case 8: s.subject = "a\x01"; break;
		case 9: s.subject = "two\nlines"; break;
		case 10: s.subject = big; break;
		case 11: s.transaction_id = "t\xef\xbf\xbe"; break;
		case 12: s.vasp_id = "livemail "; break;
		case 13: s.nparts = 0; break;
		case 14: s.nparts = 17; break;
		case 15: p2[0].content_type = "text/plain"; break;
		case 16: p2[1].content_type = "image gif"; break;
		case 17: p2[1].content_id = "face"; break;
		case 18: p2[2].content_id = "<face>"; break;
		case 19: p2[1].content_id = MM7_CONTENT_CID; break;
		case 20: p2[1].location = "my face.gif"; break;
		case 21:
			p2[2].data = badutf;
			p2[2].len = sizeof(badutf);
			break;
		case 22: p2[1].data = NULL; break;
		case 23: p2[2].charset = "utf 8"; break;
		case 24: s.mm7_ns = "http://example.org/mm7"; break;
		case 25: s.mm7_version = "5.3"; break;
		case 26: ctlen = 40; break;
		}
		wbuf_init(&out);
		wbuf_addstr(&out, "kept");
		err[0] = '\0';
		tap_ok(mm7_submit_req(&s, &out, ctype, ctlen, err,
		    sizeof(err)) == -1 && out.len == 4 &&
		    strcmp(err, cases[i].want) == 0, "refused: %s (%s)",
		    cases[i].what, err);
		wbuf_free(&out);
	}
}

static const char rsp_ok[] =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<soap-env:Envelope xmlns:soap-env=\"http://schemas.xmlsoap.org/soap/"
    "envelope/\" xmlns=\"" MM7_NS_PREFIX "REL-6-MM7-1-4\">\n"
    "<soap-env:Header><TransactionID soap-env:mustUnderstand=\"1\">\n"
    "  lm-tx-7\n</TransactionID></soap-env:Header>\n"
    "<soap-env:Body><SubmitRsp><MM7Version>6.8.0</MM7Version>"
    "<Status><StatusCode> 1000 </StatusCode><StatusText>Success"
    "</StatusText></Status><MessageID>\n mmsc-42 \n</MessageID>"
    "</SubmitRsp></soap-env:Body></soap-env:Envelope>\n";

static const char rsp_fault[] =
    "<env:Envelope xmlns:env=\"http://schemas.xmlsoap.org/soap/envelope/\">"
    "<env:Header><mm7:TransactionID xmlns:mm7=\"" MM7_NS_DEFAULT "\" "
    "env:mustUnderstand=\"1\">lm-tx-7</mm7:TransactionID></env:Header>"
    "<env:Body><env:Fault><faultcode>env:Client</faultcode>"
    "<faultstring>Client error</faultstring><detail>"
    "<mm7:RSErrorRsp xmlns:mm7=\"" MM7_NS_DEFAULT "\"><MM7Version>5.3.0"
    "</MM7Version><Status><StatusCode>4004</StatusCode><StatusText>"
    "Validation error</StatusText><Details>Content href cid:x names no "
    "part</Details></Status></mm7:RSErrorRsp></detail></env:Fault>"
    "</env:Body></env:Envelope>";

static int
rsp(const char *xml, struct mm7_submit_rsp *r, char *err, size_t errlen)
{
	err[0] = '\0';
	return mm7_submit_rsp_parse(xml, strlen(xml), r, err, errlen);
}

#define ENV_OPEN "<e:Envelope xmlns:e=\"" MM7_NS_SOAP_ENV "\"><e:Body>"
#define ENV_CLOSE "</e:Body></e:Envelope>"
#define TEN "0123456789"

static void
t_rsp(void)
{
	struct mm7_submit_rsp	 r;
	char			 err[256];
	static char		 huge[MM7_RSP_MAX + 2];
	size_t			 i;
	static const struct {
		const char	*what, *xml, *want;
	} bad[] = {
		{ "empty", "", "empty answer" },
		{ "not XML", "HTTP/1.1 500 oops",
		    "not well-formed XML: line 1: Start tag expected, '<' not "
		    "found" },
		{ "cut short", ENV_OPEN "<SubmitRsp>",
		    "not well-formed XML: line 1: Premature end of data in tag "
		    "SubmitRsp line 1" },
		{ "a DTD (billion laughs)", "<!DOCTYPE e:Envelope [<!ENTITY a "
		    "\"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\">]>"
		    ENV_OPEN "<SubmitRsp>&b;</SubmitRsp>" ENV_CLOSE,
		    "the answer has a DTD (SOAP 1.1 §3 forbids one)" },
		{ "an external entity", "<!DOCTYPE x SYSTEM \"file:///etc/"
		    "passwd\"><x/>",
		    "the answer has a DTD (SOAP 1.1 §3 forbids one)" },
		{ "SOAP 1.2", "<e:Envelope xmlns:e=\"http://www.w3.org/2003/05/"
		    "soap-envelope\"><e:Body/></e:Envelope>",
		    "not a SOAP 1.1 Envelope" },
		{ "no Body", "<e:Envelope xmlns:e=\"" MM7_NS_SOAP_ENV "\"/>",
		    "no SOAP Body or an empty one" },
		{ "empty Body", ENV_OPEN ENV_CLOSE,
		    "no SOAP Body or an empty one" },
		{ "another answer", ENV_OPEN "<DeliverRsp/>" ENV_CLOSE,
		    "the Body holds DeliverRsp, not a SubmitRsp" },
		{ "SubmitRsp in a foreign namespace", ENV_OPEN "<SubmitRsp "
		    "xmlns=\"urn:x\"/>" ENV_CLOSE,
		    "the Body holds SubmitRsp, not a SubmitRsp" },
		{ "no StatusCode", ENV_OPEN "<SubmitRsp><Status><StatusText>x"
		    "</StatusText></Status></SubmitRsp>" ENV_CLOSE,
		    "SubmitRsp has no Status/StatusCode" },
		{ "StatusCode not a number", ENV_OPEN "<SubmitRsp><Status>"
		    "<StatusCode>OK</StatusCode></Status></SubmitRsp>"
		    ENV_CLOSE,
		    "StatusCode is not a number of 1 to 4 digits" },
		{ "StatusCode of 5 digits", ENV_OPEN "<SubmitRsp><Status>"
		    "<StatusCode>10000</StatusCode></Status></SubmitRsp>"
		    ENV_CLOSE,
		    "StatusCode is not a number of 1 to 4 digits" },
		{ "negative StatusCode", ENV_OPEN "<SubmitRsp><Status>"
		    "<StatusCode>-1</StatusCode></Status></SubmitRsp>"
		    ENV_CLOSE,
		    "StatusCode is not a number of 1 to 4 digits" },
		{ "MessageID too long", ENV_OPEN "<SubmitRsp><Status>"
		    "<StatusCode>1000</StatusCode></Status><MessageID>"
		    TEN TEN TEN TEN TEN TEN TEN TEN TEN TEN TEN TEN TEN
		    "</MessageID></SubmitRsp>" ENV_CLOSE,
		    "MessageID is over 127 octets" },
		{ "a Fault without faultcode", ENV_OPEN "<e:Fault><faultstring>"
		    "x</faultstring></e:Fault>" ENV_CLOSE,
		    "Fault has no faultcode" },
		{ "multipart without parts", "--b1\r\n\r\n",
		    "a multipart answer without a first part" },
		{ "an undefined entity", ENV_OPEN "<SubmitRsp>&nope;"
		    "</SubmitRsp>" ENV_CLOSE,
		    "not well-formed XML: line 1: Entity 'nope' not defined" },
	};

	tap_ok(rsp(rsp_ok, &r, err, sizeof(err)) == 0 && r.status_code ==
	    1000 && r.fault == 0 && strcmp(r.message_id, "mmsc-42") == 0 &&
	    strcmp(r.transaction_id, "lm-tx-7") == 0 &&
	    strcmp(r.status_text, "Success") == 0, "SubmitRsp 1000 in a "
	    "default namespace: id, transaction and text, trimmed (%s)", err);
	tap_ok(rsp(rsp_fault, &r, err, sizeof(err)) == 0 && r.fault == 1 &&
	    r.status_code == 4004 && r.message_id[0] == '\0' &&
	    strcmp(r.transaction_id, "lm-tx-7") == 0 &&
	    strcmp(r.status_text, "Validation error: Content href cid:x "
	    "names no part") == 0, "a Fault with RSErrorRsp 4004 and "
	    "Details (%s)", r.status_text);
	tap_ok(rsp(ENV_OPEN "<e:Fault><faultcode>e:Client.Auth</faultcode>"
	    "<faultstring>bad\npassword</faultstring></e:Fault>" ENV_CLOSE,
	    &r, err, sizeof(err)) == 0 && r.fault && r.status_code == 2000 &&
	    strcmp(r.status_text, "bad password") == 0,
	    "a bare Client Fault is 2000, its newline made a space");
	tap_ok(rsp(ENV_OPEN "<e:Fault><e:faultcode>e:Server</e:faultcode>"
	    "</e:Fault>" ENV_CLOSE, &r, err, sizeof(err)) == 0 && r.fault &&
	    r.status_code == 3000, "a bare Server Fault is 3000");
	tap_ok(rsp(ENV_OPEN "<RSErrorRsp xmlns=\"" MM7_NS_DEFAULT "\"><Status>"
	    "<StatusCode>3000</StatusCode></Status></RSErrorRsp>" ENV_CLOSE,
	    &r, err, sizeof(err)) == 0 && r.fault && r.status_code == 3000,
	    "an RSErrorRsp in the Body");
	tap_ok(rsp(ENV_OPEN "<SubmitRsp><Status><StatusCode>1000</StatusCode>"
	    "</Status></SubmitRsp>" ENV_CLOSE, &r, err, sizeof(err)) == 0 &&
	    r.status_code == 1000 && r.message_id[0] == '\0' &&
	    r.transaction_id[0] == '\0', "a success without MessageID or "
	    "Header is still a success");
	tap_ok(rsp(ENV_OPEN "<e:Fault><faultcode>e:Client</faultcode><detail>"
	    "<RSErrorRsp><Status/></RSErrorRsp></detail></e:Fault>"
	    ENV_CLOSE, &r, err, sizeof(err)) == 0 && r.fault &&
	    r.status_code == 2000, "a Fault whose RSErrorRsp has no status: "
	    "by its faultcode");
	tap_ok(rsp("--b1\r\nContent-Type: text/xml\r\nContent-ID: <a>\r\n"
	    "\r\n" ENV_OPEN "<SubmitRsp><Status><StatusCode>1000"
	    "</StatusCode></Status><MessageID>m-9</MessageID></SubmitRsp>"
	    ENV_CLOSE "\r\n--b1--\r\n", &r, err, sizeof(err)) == 0 &&
	    r.status_code == 1000 && strcmp(r.message_id, "m-9") == 0,
	    "a multipart answer: its first part (%s)", err);
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		memset(&r, 0xaa, sizeof(r));
		tap_ok(rsp(bad[i].xml, &r, err, sizeof(err)) == -1 &&
		    strcmp(err, bad[i].want) == 0 && r.status_code == 0 &&
		    r.message_id[0] == '\0', "malformed: %s (%s)",
		    bad[i].what, err);
	}
	memset(huge, ' ', sizeof(huge) - 1);
	tap_ok(mm7_submit_rsp_parse(huge, sizeof(huge) - 1, &r, err,
	    sizeof(err)) == -1 && strcmp(err, "the answer is over 65536 "
	    "octets") == 0, "malformed: over 64 KiB (%s)", err);
}

static void
t_class(void)
{
	static const struct {
		int		code;
		enum mm7_class	want;
	} c[] = {
		{ 1000, MM7_OK }, { 1100, MM7_OK }, { 1999, MM7_OK },
		{ 2000, MM7_PERMFAIL }, { 2004, MM7_PERMFAIL },
		{ 2999, MM7_PERMFAIL }, { 3000, MM7_TEMPFAIL },
		{ 3002, MM7_PERMFAIL }, { 3999, MM7_TEMPFAIL },
		{ 4000, MM7_TEMPFAIL }, { 4004, MM7_PERMFAIL },
		{ 4006, MM7_TEMPFAIL }, { 4007, MM7_PERMFAIL },
		{ 0, MM7_TEMPFAIL }, { 5000, MM7_TEMPFAIL },
	};
	size_t	i;
	int	good = 1;

	for (i = 0; i < sizeof(c) / sizeof(c[0]); i++)
		if (mm7_status_class(c[i].code) != c[i].want) {
			tap_diag("class of %d is %d", c[i].code,
			    mm7_status_class(c[i].code));
			good = 0;
		}
	tap_ok(good, "mm7_status_class: 1xxx ok, 2xxx perm, 3000/4000/4005/"
	    "4006 temp, 3001-3004/4001-4004/4007 perm");
	TAP_STREQ(mm7_status_name(4004), "Validation error",
	    "mm7_status_name(4004)");
	tap_ok(mm7_status_name(1234) == NULL, "no name for 1234");
}

/* DeliveryReportReq (23.140 §8.7.5) as an MMSC sends it, with holes. */
#define DR_HEAD \
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<env:Envelope " \
    "xmlns:env=\"" MM7_NS_SOAP_ENV "\"><env:Header><mm7:TransactionID " \
    "xmlns:mm7=\"" MM7_NS_PREFIX "REL-6-MM7-1-4\" env:mustUnderstand=\"1\">" \
    " dr-77 </mm7:TransactionID></env:Header><env:Body>"
#define DR_OPEN \
    "<DeliveryReportReq xmlns=\"" MM7_NS_PREFIX "REL-6-MM7-1-4\">" \
    "<MM7Version>6.8.0</MM7Version><MMSRelayServerID>mmsc.example" \
    "</MMSRelayServerID>"
#define DR_TAIL	"</DeliveryReportReq></env:Body></env:Envelope>"

/* A report with MessageID m-1 and the MMStatus and Date given. */
static const char *
dr(const char *status, const char *date, const char *stext)
{
	static char	buf[2048];

	snprintf(buf, sizeof(buf), DR_HEAD DR_OPEN "<MessageID>m-1"
	    "</MessageID><Recipient><Number>447700900999</Number></Recipient>"
	    "<Sender><ShortCode>84444</ShortCode></Sender>%s%s%s"
	    "<MMStatus>%s</MMStatus>%s%s%s" DR_TAIL,
	    date ? "<Date>" : "", date ? date : "", date ? "</Date>" : "",
	    status, stext ? "<StatusText>" : "", stext ? stext : "",
	    stext ? "</StatusText>" : "");
	return buf;
}

static int
report(const char *body, const char *ctype, struct mm7_report *r,
    char *err, size_t errlen)
{
	err[0] = '\0';
	return mm7_report_parse(body, strlen(body), ctype, r, err, errlen);
}

/* SOAP with attachments: the start part, wherever it is. */
static void
t_report_soap(void)
{
	struct mm7_report	 r;
	char			 err[256], body[4096];

	snprintf(body, sizeof(body), "preamble\r\n--b=1\r\nContent-Type: "
	    "text/plain\r\nContent-ID: <other>\r\n\r\nnot this\r\n"
	    "--b=1\r\nContent-Type: text/xml;\r\n charset=utf-8\r\n"
	    "Content-ID:\r\n <dr-soap>\r\nContent-Transfer-Encoding: 8bit"
	    "\r\n\r\n%s\r\n--b=1--\r\nepilogue", dr("Retrieved", NULL, NULL));
	tap_ok(report(body, "multipart/related; type=\"text/xml\"; "
	    "boundary=\"b=1\"; start=\"<dr-soap>\"", &r, err,
	    sizeof(err)) == 0 && strcmp(r.message_id, "m-1") == 0 &&
	    r.delivered, "multipart/related: the start part, second, "
	    "folded headers (%s)", err);
	snprintf(body, sizeof(body), "--xyz\nContent-Type: text/xml\n\n%s\n"
	    "--xyz\nContent-Type: image/gif\n\nGIF\n--xyz--\n",
	    dr("Deferred", NULL, NULL));
	tap_ok(report(body, "Multipart/Related; boundary=xyz", &r, err,
	    sizeof(err)) == 0 && strcmp(r.status, "Deferred") == 0 &&
	    !r.final, "multipart without start: the first part; bare LF "
	    "(%s)", err);
}

/* Reports refused, each with its reason. */
static const struct report_bad {
	const char	*what, *ctype, *body, *want;
} report_bad[] = {
	{ "empty", "text/xml", "", "empty request" },
	{ "not XML", "text/xml", "hello",
	    "not well-formed XML: line 1: Start tag expected, "
	    "'<' not found" },
	{ "billion laughs", "text/xml", "<!DOCTYPE e:Envelope "
	    "[<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;"
	    "&a;&a;&a;\">]>" ENV_OPEN "<DeliveryReportReq>&b;"
	    "</DeliveryReportReq>" ENV_CLOSE,
	    "the request has a DTD (SOAP 1.1 §3 forbids one)" },
	{ "external entity", "text/xml", "<!DOCTYPE x SYSTEM "
	    "\"file:///etc/passwd\"><x/>",
	    "the request has a DTD (SOAP 1.1 §3 forbids one)" },
	{ "undefined entity", "text/xml", DR_HEAD DR_OPEN
	    "&xxe;" DR_TAIL, "not well-formed XML: line 2: "
	    "Entity 'xxe' not defined" },
	{ "SOAP 1.2 type", "application/soap+xml",
	    "<x/>", "Content-Type application/soap+xml is not "
	    "text/xml or multipart/related" },
	{ "a SubmitRsp", "text/xml", DR_HEAD "<SubmitRsp/>"
	    "</env:Body></env:Envelope>", "the Body holds "
	    "SubmitRsp, not a DeliveryReportReq" },
	{ "a ReadReplyReq", "text/xml", DR_HEAD
	    "<ReadReplyReq/></env:Body></env:Envelope>",
	    "the Body holds ReadReplyReq, not a "
	    "DeliveryReportReq" },
	{ "DeliveryReportReq of another namespace", "text/xml",
	    DR_HEAD "<DeliveryReportReq xmlns=\"urn:x\"/>"
	    "</env:Body></env:Envelope>", "the Body holds "
	    "DeliveryReportReq, not a DeliveryReportReq" },
	{ "no MessageID", "text/xml", DR_HEAD DR_OPEN
	    "<Recipient><Number>1</Number></Recipient>"
	    "<MMStatus>Retrieved</MMStatus>" DR_TAIL,
	    "no MessageID, an empty one or one over 127 "
	    "octets" },
	{ "empty MessageID", "text/xml", DR_HEAD DR_OPEN
	    "<MessageID> </MessageID>" DR_TAIL,
	    "no MessageID, an empty one or one over 127 "
	    "octets" },
	{ "no Recipient", "text/xml", DR_HEAD DR_OPEN
	    "<MessageID>m</MessageID><MMStatus>Retrieved"
	    "</MMStatus>" DR_TAIL, "no Recipient with a "
	    "Number, RFC2822Address or ShortCode of 1 to 127 "
	    "octets" },
	{ "Recipient without an address", "text/xml", DR_HEAD
	    DR_OPEN "<MessageID>m</MessageID><Recipient>1"
	    "</Recipient>" DR_TAIL, "no Recipient with a "
	    "Number, RFC2822Address or ShortCode of 1 to 127 "
	    "octets" },
	{ "no MMStatus", "text/xml", DR_HEAD DR_OPEN
	    "<MessageID>m</MessageID><Recipient><Number>1"
	    "</Number></Recipient>" DR_TAIL, "no MMStatus" },
	{ "unknown MMStatus", "text/xml", NULL,
	    "MMStatus Delivered is not one of 23.140's" },
	{ "30 February", "text/xml", NULL,
	    "Date is not an xs:dateTime from 1970" },
	{ "Date without T", "text/xml", NULL,
	    "Date is not an xs:dateTime from 1970" },
	{ "Date before 1970", "text/xml", NULL,
	    "Date is not an xs:dateTime from 1970" },
	{ "bad MM7Version", "text/xml", DR_HEAD
	    "<DeliveryReportReq><MM7Version>6</MM7Version>"
	    DR_TAIL, "MM7Version is not x.y.z" },
	{ "multipart without boundary",
	    "multipart/related; start=\"<a>\"", "--b\r\n",
	    "multipart/related without a boundary of 1 to 70 "
	    "characters" },
	{ "multipart without delimiters",
	    "multipart/related; boundary=zz", "<x/>",
	    "a multipart body without its delimiters" },
	{ "multipart not closed", "multipart/related; "
	    "boundary=zz", "--zz\r\nContent-Type: text/xml"
	    "\r\n\r\n<x/>", "a multipart body without its "
	    "delimiters" },
	{ "multipart start not found", "multipart/related; "
	    "boundary=zz; start=\"<s>\"", "--zz\r\nContent-ID: "
	    "<t>\r\n\r\n<x/>\r\n--zz--\r\n",
	    "no part has the start Content-ID <s>" },
	{ "SOAP part in base64", "multipart/related; "
	    "boundary=zz", "--zz\r\nContent-Transfer-Encoding: "
	    "base64\r\n\r\nPHgvPg==\r\n--zz--\r\n",
	    "the SOAP part comes in base64, not 7bit, 8bit or "
	    "binary" },
	{ "SOAP part not XML", "multipart/related; "
	    "boundary=zz", "--zz\r\nContent-Type: image/gif"
	    "\r\n\r\nGIF\r\n--zz--\r\n",
	    "the SOAP part is image/gif, not text/xml" },
	{ "SOAP part empty", "multipart/related; boundary=zz",
	    "--zz\r\n\r\n\r\n--zz--\r\n",
	    "an empty SOAP part" },
};

static void
t_report_bad(void)
{
	struct mm7_report	 r;
	char			 err[256];
	size_t			 i;

	for (i = 0; i < sizeof(report_bad) / sizeof(report_bad[0]); i++) {
		const struct report_bad	*rb = &report_bad[i];
		const char		*b = rb->body;

		if (strcmp(rb->what, "unknown MMStatus") == 0)
			b = dr("Delivered", NULL, NULL);
		else if (strcmp(rb->what, "30 February") == 0)
			b = dr("Retrieved", "2026-02-30T00:00:00Z",
			    NULL);
		else if (strcmp(rb->what, "Date without T") == 0)
			b = dr("Retrieved", "2026-03-01 12:00:00Z",
			    NULL);
		else if (strcmp(rb->what, "Date before 1970") == 0)
			b = dr("Retrieved", "1969-12-31T23:59:59Z",
			    NULL);
		memset(&r, 0xaa, sizeof(r));
		tap_ok(report(b, rb->ctype, &r, err,
		    sizeof(err)) == -1 && strcmp(err, rb->want) ==
		    0 && r.message_id[0] == '\0' && r.status[0] ==
		    '\0' && r.final == 0 && r.date == 0,
		    "report refused: %s (%s)", rb->what, err);
	}
}

/* What a refused report keeps for the answer; the size limit. */
static void
t_report_answer(void)
{
	struct mm7_report	 r;
	char			 err[256];
	static char		 huge[MM7_RSP_MAX + 2];

	report(dr("Delivered", NULL, NULL), "text/xml", &r, err, sizeof(err));
	tap_ok(strcmp(r.transaction_id, "dr-77") == 0 &&
	    strcmp(r.mm7_ns, MM7_NS_PREFIX "REL-6-MM7-1-4") == 0,
	    "a refused report keeps its TransactionID and namespace for the "
	    "answer");
	memset(huge, ' ', sizeof(huge) - 1);
	tap_ok(mm7_report_parse(huge, sizeof(huge) - 1, "text/xml", &r, err,
	    sizeof(err)) == -1 && strcmp(err, "the request is over 65536 "
	    "octets") == 0, "report refused: over 64 KiB (%s)", err);
}

static void
t_report(void)
{
	static const struct {
		const char	*in, *want;
		int		 final, delivered;
	} st[] = {
		{ "Retrieved", "Retrieved", 1, 1 },
		{ "Forwarded", "Forwarded", 1, 1 },
		{ "Deferred", "Deferred", 0, 0 },
		{ "Indeterminate", "Indeterminate", 1, 0 },
		{ "Rejected", "Rejected", 1, 0 },
		{ "Expired", "Expired", 1, 0 },
		{ "Unrecognised", "Unrecognised", 1, 0 },
		{ "DeliveryConditionNotMet", "DeliveryConditionNotMet", 1, 0 },
		{ " retrieved\n", "Retrieved", 1, 1 },
	};
	struct mm7_report	 r;
	char			 err[256];
	size_t			 i;

	for (i = 0; i < sizeof(st) / sizeof(st[0]); i++) {
		memset(&r, 0xaa, sizeof(r));
		tap_ok(report(dr(st[i].in, NULL, NULL), "text/xml", &r, err,
		    sizeof(err)) == 0 && strcmp(r.status, st[i].want) == 0 &&
		    r.final == st[i].final && r.delivered == st[i].delivered &&
		    r.date == 0 && r.status_text[0] == '\0',
		    "report %s: final %d, delivered %d (%s)", st[i].want,
		    st[i].final, st[i].delivered, err);
	}
	tap_ok(report(dr("Retrieved", "2026-03-01T12:34:56Z", "Retrieved by "
	    "the phone"), "text/xml; charset=\"utf-8\"", &r, err,
	    sizeof(err)) == 0 && strcmp(r.transaction_id, "dr-77") == 0 &&
	    strcmp(r.message_id, "m-1") == 0 &&
	    strcmp(r.recipient, "447700900999") == 0 &&
	    strcmp(r.sender, "84444") == 0 && r.date == 1772368496L &&
	    strcmp(r.status_text, "Retrieved by the phone") == 0 &&
	    strcmp(r.mm7_ns, MM7_NS_PREFIX "REL-6-MM7-1-4") == 0 &&
	    strcmp(r.mm7_version, "6.8.0") == 0, "every field of a report, "
	    "trimmed; Date in UTC (%s)", err);
	tap_ok(report(dr("Expired", "2024-02-29T23:59:59.250+01:30", NULL),
	    NULL, &r, err, sizeof(err)) == 0 && r.date == 1709245799L,
	    "Date with a fraction and a +01:30 zone; no Content-Type is "
	    "XML");
	tap_ok(report(dr("Expired", NULL, NULL), " ", &r, err, sizeof(err)) ==
	    0 && strcmp(r.status, "Expired") == 0, "an empty Content-Type "
	    "is none: XML (%s)", err);
	tap_ok(report(dr("Expired", "2000-01-01T00:00:00-05:00", NULL),
	    "application/xml", &r, err, sizeof(err)) == 0 &&
	    r.date == 946702800L, "Date -05:00");
	tap_ok(report(dr("Rejected", "2026-03-01T12:34:56", NULL), "text/xml",
	    &r, err, sizeof(err)) == 0 && r.date == 1772368496L,
	    "Date without a zone taken as UTC");
	tap_ok(report(DR_HEAD "<mm7:DeliveryReportReq xmlns:mm7=\""
	    MM7_NS_DEFAULT "\"><mm7:MM7Version>5.3.0</mm7:MM7Version>"
	    "<mm7:MessageID>m-2</mm7:MessageID><mm7:Recipient>"
	    "<mm7:RFC2822Address>alice@example.org</mm7:RFC2822Address>"
	    "</mm7:Recipient><mm7:MMStatus>Retrieved</mm7:MMStatus>"
	    "</mm7:DeliveryReportReq>" "</env:Body></env:Envelope>",
	    "text/xml", &r, err, sizeof(err)) == 0 &&
	    strcmp(r.recipient, "alice@example.org") == 0 &&
	    r.sender[0] == '\0' && strcmp(r.mm7_ns, MM7_NS_DEFAULT) == 0,
	    "prefixed REL-5 report, RFC2822Address, no Sender (%s)", err);
	tap_ok(report(ENV_OPEN "<DeliveryReportReq><MessageID>m-3</MessageID>"
	    "<Recipient><ShortCode>123</ShortCode></Recipient><MMStatus>"
	    "Deferred</MMStatus></DeliveryReportReq>" ENV_CLOSE, "text/xml",
	    &r, err, sizeof(err)) == -1 && strcmp(err, "no Header/"
	    "TransactionID") == 0, "no TransactionID is refused (%s)", err);
	t_report_soap();
	t_report_bad();
	t_report_answer();
}

/* The DeliveryReportRsp read back with XPath. */
static void
t_report_rsp(void)
{
	struct wbuf		 out;
	struct mm7_report	 r;
	char			 err[256], why[256], buf[256];
	xmlDocPtr		 doc;
	xmlXPathContextPtr	 x;
	static const char	*ns6 = MM7_NS_PREFIX "REL-6-MM7-1-4";

#define RSP "/env:Envelope/env:Body/mm7:DeliveryReportRsp/"
	wbuf_init(&out);
	err[0] = '\0';
	tap_ok(mm7_report_rsp("dr-&<77>", ns6, 1000, NULL, &out, err,
	    sizeof(err)) == 0, "a DeliveryReportRsp 1000 (%s)", err);
	doc = xmlReadMemory((const char *)out.data, (int)out.len, NULL, NULL,
	    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	x = doc != NULL ? xmlXPathNewContext(doc) : NULL;
	tap_ok(x != NULL, "is well-formed XML");
	if (x != NULL) {
		xmlXPathRegisterNs(x, (const xmlChar *)"env",
		    (const xmlChar *)MM7_NS_SOAP_ENV);
		xmlXPathRegisterNs(x, (const xmlChar *)"mm7",
		    (const xmlChar *)ns6);
		TAP_STREQ(xp(x, "/env:Envelope/env:Header/mm7:TransactionID",
		    buf, sizeof(buf)), "dr-&<77>", "the same TransactionID, "
		    "escaped");
		TAP_STREQ(xp(x, "/env:Envelope/env:Header/mm7:TransactionID/"
		    "@env:mustUnderstand", buf, sizeof(buf)), "1",
		    "with mustUnderstand=\"1\"");
		TAP_STREQ(xp(x, RSP "mm7:MM7Version", buf, sizeof(buf)),
		    "6.8.0", "MM7Version 6.8.0 for REL-6");
		TAP_STREQ(xp(x, RSP "mm7:Status/mm7:StatusCode", buf,
		    sizeof(buf)), "1000", "Status/StatusCode 1000");
		TAP_STREQ(xp(x, RSP "mm7:Status/mm7:StatusText", buf,
		    sizeof(buf)), "Success", "StatusText Success by default");
	}
	xmlXPathFreeContext(x);
	xmlFreeDoc(doc);

	/* A refused report, answered with what could be read of it. */
	report(dr("Delivered", NULL, NULL), "text/xml", &r, why, sizeof(why));
	out.len = 0;
	tap_ok(mm7_report_rsp(r.transaction_id, r.mm7_ns, 4004, why, &out,
	    err, sizeof(err)) == 0, "a DeliveryReportRsp 4004 for it");
	doc = xmlReadMemory((const char *)out.data, (int)out.len, NULL, NULL,
	    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	x = doc != NULL ? xmlXPathNewContext(doc) : NULL;
	if (x != NULL) {
		xmlXPathRegisterNs(x, (const xmlChar *)"env",
		    (const xmlChar *)MM7_NS_SOAP_ENV);
		xmlXPathRegisterNs(x, (const xmlChar *)"mm7",
		    (const xmlChar *)ns6);
		tap_ok(strcmp(xp(x, "/env:Envelope/env:Header/"
		    "mm7:TransactionID", buf, sizeof(buf)) ? buf : "",
		    "dr-77") == 0 && strcmp(xp(x, RSP "mm7:Status/"
		    "mm7:StatusCode", buf, sizeof(buf)) ? buf : "", "4004") ==
		    0 && strcmp(xp(x, RSP "mm7:Status/mm7:StatusText", buf,
		    sizeof(buf)) ? buf : "", "MMStatus Delivered is not one "
		    "of 23.140's") == 0, "with TransactionID dr-77, 4004 and "
		    "the reason");
	} else
		tap_ok(0, "with TransactionID dr-77, 4004 and the reason");
	xmlXPathFreeContext(x);
	xmlFreeDoc(doc);

	out.len = 0;
	tap_ok(mm7_report_rsp(NULL, NULL, 4004, "", &out, err, sizeof(err)) ==
	    0 && (wbuf_addc(&out, 0), 1) &&
	    strstr((const char *)out.data, "Header") == NULL &&
	    strstr((const char *)out.data, "<MM7Version>5.3.0</MM7Version>") !=
	    NULL && strstr((const char *)out.data, "StatusText") == NULL &&
	    strstr((const char *)out.data, "xmlns=\"" MM7_NS_DEFAULT "\"") !=
	    NULL, "no TransactionID: no Header; default namespace, 5.3.0; "
	    "empty text: none");

	out.len = 0;
	wbuf_addstr(&out, "kept");
	tap_ok(mm7_report_rsp("t", "urn:x", 1000, NULL, &out, err,
	    sizeof(err)) == -1 && out.len == 4 && strcmp(err, "mm7_ns is not "
	    "an MM7 schema namespace") == 0, "rsp refused: %s", err);
	tap_ok(mm7_report_rsp("t", NULL, 999, NULL, &out, err,
	    sizeof(err)) == -1 && out.len == 4 && strcmp(err, "status_code "
	    "999 is not 1000 to 4999") == 0, "rsp refused: %s", err);
	tap_ok(mm7_report_rsp("t\n", NULL, 1000, NULL, &out, err,
	    sizeof(err)) == -1 && out.len == 4, "rsp refused: %s", err);
	tap_ok(mm7_report_rsp("t", NULL, 4004, "a\x01", &out, err,
	    sizeof(err)) == -1 && out.len == 4, "rsp refused: %s", err);
	wbuf_free(&out);
#undef RSP
}

/* A DeliverReq as an MMSC posts it; content is the message part. */
#define D_CT	"multipart/related; boundary=\"=_o\"; type=\"text/xml\"; " \
		"start=\"<soap>\""
#define D_SOAP	"--=_o\r\nContent-Type: text/xml\r\nContent-ID: <soap>" \
		"\r\n\r\n<?xml version=\"1.0\"?><env:Envelope xmlns:env=\"" \
		MM7_NS_SOAP_ENV "\"><env:Header><mm7:TransactionID " \
		"xmlns:mm7=\"" MM7_NS_DEFAULT "\">d-1</mm7:TransactionID>" \
		"</env:Header><env:Body><DeliverReq xmlns=\"" MM7_NS_DEFAULT \
		"\"><MM7Version>5.3.0</MM7Version><Sender><Number>" \
		"+385911234567</Number></Sender><Recipients><To><ShortCode>" \
		"54321</ShortCode></To></Recipients><Subject>Me</Subject>" \
		"<Content href=\"cid:c\"/></DeliverReq></env:Body>" \
		"</env:Envelope>\r\n"
#define D_MIXED	"--=_o\r\nContent-Type: multipart/mixed; boundary=i\r\n" \
		"Content-ID: <c>\r\n\r\n--i\r\nContent-Type: text/plain\r\n" \
		"\r\nhi\r\n--i\r\nContent-Type: image/jpeg\r\n" \
		"Content-Transfer-Encoding: base64\r\n\r\n/9j/4AAQ\r\nSkZJ" \
		"\r\n--i--\r\n\r\n--=_o--\r\n"

static int
t_deliver_one(const char *body, const char *ct, size_t max,
    struct mm7_deliver *d, char *err, size_t errlen)
{
	return mm7_deliver_parse(body, strlen(body), ct, max, d, err, errlen);
}

static void
t_deliver(void)
{
	static const struct {
		const char	*body, *ct, *want, *name;
	} bad[] = {
		{ D_SOAP D_MIXED, "text/xml", "multipart/related",
		    "a DeliverReq that is not SOAP with attachments" },
		{ D_SOAP, D_CT, "delimiters", "a body cut after its SOAP" },
		{ D_SOAP "--=_o\r\nContent-Type: image/jpeg\r\nContent-ID: "
		    "<x>\r\n\r\nab\r\n--=_o--\r\n", D_CT, "Content-ID c",
		    "a Content href to no part" },
		{ D_SOAP "--=_o\r\nContent-Type: image/jpeg\r\nContent-ID: "
		    "<c>\r\nContent-Transfer-Encoding: base64\r\n\r\n!!!!\r\n"
		    "--=_o--\r\n", D_CT, "base64", "broken base64" },
		{ D_SOAP "--=_o\r\nContent-Type: image/jpeg\r\nContent-ID: "
		    "<c>\r\nContent-Transfer-Encoding: quoted-printable\r\n\r\n"
		    "ab\r\n--=_o--\r\n", D_CT, "quoted-printable",
		    "an image in quoted-printable" },
	};
	struct mm7_deliver	 d;
	struct wbuf		 out;
	char			 err[256], body[8192];
	size_t			 i, o;
	int			 rv;

	rv = t_deliver_one(D_SOAP D_MIXED, D_CT, 1024, &d, err, sizeof(err));
	tap_ok(rv == 0 && strcmp(d.transaction_id, "d-1") == 0 &&
	    strcmp(d.sender, "+385911234567") == 0 &&
	    strcmp(d.recipient, "54321") == 0 && strcmp(d.subject, "Me") ==
	    0 && d.nparts == 2, "a DeliverReq: its transaction, sender, "
	    "short code, subject and parts");
	tap_ok(rv == 0 && d.photo_len == 9 && memcmp(d.photo,
	    "\xff\xd8\xff\xe0\x00\x10JFI", 9) == 0 &&
	    strcmp(d.photo_type, "image/jpeg") == 0,
	    "its JPEG part decoded from base64 across lines");
	free(d.photo);
	rv = t_deliver_one(D_SOAP D_MIXED, D_CT, 8, &d, err, sizeof(err));
	tap_ok(rv == -2 && d.photo == NULL && strstr(err, "over 8") != NULL,
	    "an image over the cap: -2, no photo");
	o = (size_t)snprintf(body, sizeof(body), "%s--=_o\r\nContent-Type: "
	    "multipart/mixed; boundary=i\r\nContent-ID: <c>\r\n\r\n",
	    D_SOAP);
	for (i = 0; i < MM7_PARTS_MAX + 1; i++)
		o += (size_t)snprintf(body + o, sizeof(body) - o, "--i\r\n"
		    "Content-Type: text/plain\r\n\r\nx\r\n");
	snprintf(body + o, sizeof(body) - o, "--i--\r\n\r\n--=_o--\r\n");
	tap_refuses(1, t_deliver_one(body, D_CT, 1024, &d, err, sizeof(err)),
	    err, "more than 16 parts", "a message of 17 parts");
	snprintf(body, sizeof(body), "%s--=_o\r\nContent-Type: text/plain"
	    "\r\nContent-ID: <c>\r\n\r\nno photo\r\n--=_o--\r\n", D_SOAP);
	rv = t_deliver_one(body, D_CT, 1024, &d, err, sizeof(err));
	tap_ok(rv == 0 && d.photo == NULL && d.nparts == 1,
	    "a message with no image parses without a photo");
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		rv = t_deliver_one(bad[i].body, bad[i].ct, 1024, &d, err,
		    sizeof(err));
		tap_refuses(d.photo == NULL, rv, err, bad[i].want,
		    bad[i].name);
	}
	wbuf_init(&out);
	tap_ok(mm7_deliver_rsp("d-1", NULL, 1000, NULL, &out, err,
	    sizeof(err)) == 0 && !wbuf_failed(&out) && out.len > 0 &&
	    strstr((const char *)out.data, "<DeliverRsp xmlns=") != NULL &&
	    strstr((const char *)out.data, "</DeliverRsp>") != NULL &&
	    strstr((const char *)out.data, "<StatusCode>1000<") != NULL,
	    "a DeliverRsp 1000 for it");
	wbuf_free(&out);
}

int
main(void)
{
	xmlInitParser();
	t_envelope();
	t_variants();
	t_refused();
	t_rsp();
	t_class();
	t_report();
	t_report_rsp();
	t_deliver();
	wbuf_free(&smil);
	xmlCleanupParser();
	return tap_done();
}
