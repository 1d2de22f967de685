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
 * Fuzz target: core/msg/mm7.c's SubmitRsp parser on any octets (what an
 * MMSC answers), and the SubmitReq encoder on strings cut from them:
 * whatever it accepts must give a well-formed SOAP envelope and a MIME
 * body whose inner boundary occurs exactly once per part plus one. The
 * DeliveryReportReq parser reads the same octets as text/xml and as
 * multipart/related; each report it takes must be answerable.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>

#include "mm7.h"
#include "mms.h"
#include "wbuf.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static void
check_str(const char *s, size_t size, int empty_ok)
{
	size_t	i;

	if (memchr(s, 0, size) == NULL || (!empty_ok && s[0] == '\0'))
		abort();
	for (i = 0; s[i]; i++)
		if ((unsigned char)s[i] < 0x20 || s[i] == 0x7f)
			abort();
}

/* A report taken: its fields hold, and the answer to it is XML. */
static void
check_report(const void *data, size_t size, const char *ctype)
{
	struct mm7_report	 r;
	struct wbuf		 out;
	char			 err[256];
	xmlDocPtr		 doc;

	if (mm7_report_parse(data, size, ctype, &r, err, sizeof(err)) == -1) {
		if (r.message_id[0] != '\0' || r.recipient[0] != '\0' ||
		    r.status[0] != '\0' || r.date != 0 || r.final ||
		    r.delivered || err[0] == '\0')
			abort();
		check_str(r.transaction_id, sizeof(r.transaction_id), 1);
		return;
	}
	check_str(r.transaction_id, sizeof(r.transaction_id), 0);
	check_str(r.message_id, sizeof(r.message_id), 0);
	check_str(r.recipient, sizeof(r.recipient), 0);
	check_str(r.sender, sizeof(r.sender), 1);
	check_str(r.status, sizeof(r.status), 0);
	check_str(r.status_text, sizeof(r.status_text), 1);
	check_str(r.mm7_ns, sizeof(r.mm7_ns), 1);
	check_str(r.mm7_version, sizeof(r.mm7_version), 1);
	if (r.date < 0 || (r.delivered && !r.final) ||
	    (!r.final && strcmp(r.status, "Deferred") != 0))
		abort();
	wbuf_init(&out);
	if (mm7_report_rsp(r.transaction_id, r.mm7_ns, 1000, NULL, &out, err,
	    sizeof(err)) == -1)
		abort();
	doc = xmlReadMemory((const char *)out.data, (int)out.len, NULL, NULL,
	    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	if (doc == NULL)
		abort();
	xmlFreeDoc(doc);
	wbuf_free(&out);
}

/* A DeliverReq taken: its fields hold, its photo is within the cap. */
static void
check_deliver(const void *data, size_t size, const char *ctype)
{
	struct mm7_deliver	 d;
	char			 err[256];
	int			 rv;

	rv = mm7_deliver_parse(data, size, ctype, 4096, &d, err, sizeof(err));
	if (rv < 0) {
		if (d.photo != NULL || err[0] == '\0')
			abort();
		check_str(d.transaction_id, sizeof(d.transaction_id), 1);
		return;
	}
	check_str(d.transaction_id, sizeof(d.transaction_id), 0);
	check_str(d.sender, sizeof(d.sender), 0);
	check_str(d.recipient, sizeof(d.recipient), 1);
	check_str(d.linked_id, sizeof(d.linked_id), 1);
	check_str(d.subject, sizeof(d.subject), 1);
	if (d.nparts < 0 || d.nparts > MM7_PARTS_MAX ||
	    (d.photo == NULL) != (d.photo_len == 0) || d.photo_len > 4096 ||
	    (d.photo != NULL && d.photo_type[0] == '\0'))
		abort();
	free(d.photo);
}

static void
check_rsp(const struct mm7_submit_rsp *r)
{
	size_t	i;

	fuzz_valid = 1;
	if (memchr(r->status_text, 0, sizeof(r->status_text)) == NULL ||
	    memchr(r->message_id, 0, sizeof(r->message_id)) == NULL ||
	    memchr(r->transaction_id, 0, sizeof(r->transaction_id)) == NULL ||
	    r->status_code < 0 || r->status_code > 9999 ||
	    (r->fault != 0 && r->fault != 1))
		abort();
	for (i = 0; r->status_text[i]; i++)
		if ((unsigned char)r->status_text[i] < 0x20)
			abort();
	switch (mm7_status_class(r->status_code)) {
	case MM7_OK:
	case MM7_TEMPFAIL:
	case MM7_PERMFAIL:
		break;
	default:
		abort();
	}
}

#define INNER_CT	"\r\nContent-Type: multipart/related; boundary=\""

static const uint8_t *
find(const uint8_t *p, size_t len, const char *needle)
{
	size_t	n = strlen(needle), i;

	for (i = 0; i + n <= len; i++)
		if (memcmp(p + i, needle, n) == 0)
			return p + i;
	return NULL;
}

static size_t
count(const uint8_t *p, size_t len, const char *needle)
{
	size_t	n = strlen(needle), i, k = 0;

	for (i = 0; i + n <= len; i++)
		if (memcmp(p + i, needle, n) == 0)
			k++;
	return k;
}

static void
check_req(const char *subject, const char *tid, const uint8_t *text,
    size_t textlen)
{
	static const uint8_t	 gif[] = "GIF89a\x01\x00\x01\x00\x00\x00\x00;";
	static const char	 smil[] = "<smil><body><par><img "
				    "src=\"f.gif\"/></par></body></smil>";
	struct mms_part		 p[3];
	struct mm7_submit	 s;
	struct wbuf		 out;
	char			 ctype[256], err[256], dash[80];
	const uint8_t		*x, *e;
	const char		*b;
	xmlDocPtr		 doc;

	memset(p, 0, sizeof(p));
	p[0].content_type = "application/smil";
	p[0].data = (const uint8_t *)smil;
	p[0].len = sizeof(smil) - 1;
	p[1].content_type = "image/gif";
	p[1].location = "f.gif";
	p[1].data = gif;
	p[1].len = sizeof(gif) - 1;
	p[2].content_type = "text/plain";
	p[2].data = text;
	p[2].len = textlen;
	memset(&s, 0, sizeof(s));
	s.transaction_id = tid;
	s.vasp_id = "v";
	s.sender = "1";
	s.to = "+1555";
	s.subject = subject;
	s.parts = p;
	s.nparts = 3;
	wbuf_init(&out);
	if (mm7_submit_req(&s, &out, ctype, sizeof(ctype), err,
	    sizeof(err)) == -1) {
		if (out.len != 0)
			abort();
		wbuf_free(&out);
		return;
	}
	/* The SOAP part: after the first blank line, to the delimiter. */
	if ((b = strstr(ctype, "boundary=\"")) == NULL)
		abort();
	b += 10;
	snprintf(dash, sizeof(dash), "\r\n--%.*s", (int)strcspn(b, "\""), b);
	for (x = out.data; x + 4 <= out.data + out.len &&
	    memcmp(x, "\r\n\r\n", 4) != 0; x++)
		;
	x += 4;
	for (e = x; e + strlen(dash) <= out.data + out.len &&
	    memcmp(e, dash, strlen(dash)) != 0; e++)
		;
	if (e + strlen(dash) > out.data + out.len || count(out.data, out.len,
	    dash + 2) != 3)
		abort();
	doc = xmlReadMemory((const char *)x, (int)(e - x), NULL, NULL,
	    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	if (doc == NULL)
		abort();
	xmlFreeDoc(doc);
	/*
	 * The inner boundary, from the header (a header line: no field
	 * can hold CRLF): "--" + it once per part and once closing.
	 */
	if ((x = find(out.data, out.len, INNER_CT)) == NULL)
		abort();
	x += strlen(INNER_CT);
	for (e = x; e < out.data + out.len && *e != '"'; e++)
		;
	snprintf(dash, sizeof(dash), "--%.*s", (int)(e - x), x);
	if (count(out.data, out.len, dash) != 4)
		abort();
	wbuf_free(&out);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct mm7_submit_rsp	 r;
	char			 err[256], s[2][200];
	size_t			 i, k, at = 0;

	if (mm7_submit_rsp_parse(data, size, &r, err, sizeof(err)) == 0)
		check_rsp(&r);
	else if (r.status_code != 0 || r.message_id[0] != '\0')
		abort();

	check_report(data, size, "text/xml");
	check_report(data, size, "multipart/related; boundary=\"=_b\"; "
	    "type=\"text/xml\"; start=\"<s>\"");
	check_report(data, size, "multipart/related; boundary=b");
	check_deliver(data, size, "multipart/related; boundary=\"=_b\"; "
	    "type=\"text/xml\"; start=\"<s>\"");
	check_deliver(data, size, "multipart/related; boundary=b");

	/* Two NUL-separated strings, then the text part. */
	for (k = 0; k < 2; k++) {
		for (i = 0; at < size && data[at] != 0 && i < 199; at++)
			s[k][i++] = (char)data[at];
		s[k][i] = '\0';
		at++;
	}
	if (at > size)
		at = size;
	check_req(s[0], s[1], data + at, size - at);
	return 0;
}
