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
 * MM7 SubmitReq (3GPP TS 23.140 §8.7.1) as a SOAP message with
 * attachments (W3C Note "SOAP Messages with Attachments", RFC 2387
 * multipart/related), and the SubmitRsp / fault parser on libxml2.
 */

#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlversion.h>

#include "err.h"
#include "mime.h"
#include "mm7.h"
#include "utf8.h"
#include "wbuf.h"

#define MM7_LINE_MAX	998	/* RFC 2045 §2.8: 7bit/8bit lines */
#define MM7_B64_COLS	76	/* RFC 2045 §6.8 */

/* Boundaries: "=_" never occurs in base64 (RFC 2045 §6.8). */
#define MM7_BOUNDARY_OUTER	"=_lm7o_"
#define MM7_BOUNDARY_INNER	"=_lm7i_"
#define MM7_BOUNDARY_TRIES	16

enum mm7_cte {
	MM7_CTE_7BIT,
	MM7_CTE_8BIT,
	MM7_CTE_BASE64
};

static const char *const mm7_cte_names[] = { "7bit", "8bit", "base64" };

/*
 * 0 when s is UTF-8 of XML 1.0 Chars (§2.2) on one line: no control
 * characters at all (identifiers, the subject). -1 with a reason.
 */
static int
mm7_text_ok(const char *what, const char *s, size_t max, char *err,
    size_t errlen)
{
	const uint8_t	*p = (const uint8_t *)s;
	size_t		 len = strlen(s), i;
	uint32_t	 c;
	int		 n;

	if (len > max) {
		err_set(err, errlen, "%s is longer than %zu octets", what, max);
		return -1;
	}
	for (i = 0; i < len; i += (size_t)n) {
		if ((n = utf8_decode(p + i, len - i, &c)) < 0)
			return err_set(err, errlen, "%s is not UTF-8", what);
		if (c < 0x20 || c == 0x7f || c == 0xfffe || c == 0xffff) {
			err_set(err, errlen, "%s has a character XML or a "
			    "header cannot carry (U+%04lX)", what,
			    (unsigned long)c);
			return -1;
		}
	}
	return 0;
}

/* A mandatory identifier: present, not empty, no outer blanks. */
static int
mm7_id_ok(const char *what, const char *s, int need, char *err,
    size_t errlen)
{
	if (s == NULL || *s == '\0') {
		if (!need)
			return 0;
		return err_set(err, errlen, "%s is missing", what);
	}
	if (mm7_text_ok(what, s, MM7_ID_MAX, err, errlen) == -1)
		return -1;
	if (s[0] == ' ' || s[strlen(s) - 1] == ' ') {
		err_set(err, errlen, "%s has leading or trailing spaces", what);
		return -1;
	}
	return 0;
}

/* RFC 2045 §5.1 token characters. */
static int
mm7_token_char(int c)
{
	return c > 0x20 && c < 0x7f && strchr("()<>@,;:\\\"/[]?=", c) == NULL;
}

static int
mm7_token(const char *s, size_t len)
{
	size_t	i;

	if (len == 0 || len > MM7_ID_MAX)
		return 0;
	for (i = 0; i < len; i++)
		if (!mm7_token_char((unsigned char)s[i]))
			return 0;
	return 1;
}

/* type "/" subtype, both tokens, no parameters. */
static int
mm7_media_type(const char *s)
{
	const char	*slash;

	return s != NULL && (slash = strchr(s, '/')) != NULL &&
	    mm7_token(s, (size_t)(slash - s)) &&
	    mm7_token(slash + 1, strlen(slash + 1));
}

/*
 * "<" id ">" (RFC 2392 / RFC 5322 msg-id, loosely: MMS ids such as
 * <smil> have no "@"): printable ASCII without specials or blanks.
 */
static int
mm7_cid_ok(const char *s)
{
	size_t	len, i;

	if (s == NULL || (len = strlen(s)) < 3 || len > MM7_ID_MAX ||
	    s[0] != '<' || s[len - 1] != '>')
		return 0;
	for (i = 1; i < len - 1; i++)
		if (s[i] <= 0x20 || s[i] >= 0x7f ||
		    strchr("<>\"\\()[],;:", s[i]) != NULL)
			return 0;
	return 1;
}

/* A Content-Location (RFC 2557 §4.2): a URI, so no blanks or quotes. */
static int
mm7_location_ok(const char *s)
{
	size_t	len, i;

	if ((len = strlen(s)) == 0 || len > MM7_ID_MAX)
		return 0;
	for (i = 0; i < len; i++)
		if (s[i] <= 0x20 || s[i] >= 0x7f || s[i] == '"' ||
		    s[i] == '\\')
			return 0;
	return 1;
}

/* "+" and 1 to 15 digits, no leading zero (ITU-T E.164 §6). */
static int
mm7_e164(const char *s)
{
	size_t	i;

	if (s == NULL || s[0] != '+' || s[1] < '1' || s[1] > '9')
		return 0;
	for (i = 1; s[i]; i++)
		if (s[i] < '0' || s[i] > '9' || i > 15)
			return 0;
	return 1;
}

/* "x.y.z" with 1 to 3 digits each, as MM7Version is. */
static int
mm7_version_ok(const char *s)
{
	int	 dots = 0, digits = 0;

	for (; *s; s++) {
		if (*s >= '0' && *s <= '9') {
			if (++digits > 3)
				return 0;
		} else if (*s == '.' && digits > 0 && dots < 2) {
			dots++;
			digits = 0;
		} else
			return 0;
	}
	return dots == 2 && digits > 0;
}

static int
mm7_ns_ok(const char *s)
{
	size_t	i;

	if (strncmp(s, MM7_NS_PREFIX, strlen(MM7_NS_PREFIX)) != 0 ||
	    strlen(s) > 200)
		return 0;
	for (i = 0; s[i]; i++)
		if (s[i] <= 0x20 || s[i] >= 0x7f || strchr("\"<>&'", s[i]))
			return 0;
	return 1;
}

/* Element content: &, <, > escaped (">" for "]]>"), CR kept as CR. */
static const char *const mm7_xml_esc[256] = {
	['&'] = "&amp;", ['<'] = "&lt;", ['>'] = "&gt;",
	['\r'] = "&#13;",	/* XML 1.0 §2.11 would turn it into LF */
};

static void
mm7_xml_escape(struct wbuf *b, const char *s)
{
	wbuf_addesc(b, s, strlen(s), mm7_xml_esc);
}

static void
mm7_element(struct wbuf *b, const char *name, const char *text)
{
	wbuf_printf(b, "<%s>", name);
	mm7_xml_escape(b, text);
	wbuf_printf(b, "</%s>\r\n", name);
}

static int
mm7_is_text(const struct mms_part *p)
{
	return strncasecmp(p->content_type, "text/", 5) == 0 ||
	    strcasecmp(p->content_type, "application/smil") == 0;
}

/*
 * How a part travels: text that keeps to RFC 2045 §2.7/§2.8 (no NUL,
 * CR and LF only as CRLF, lines of at most 998 octets) as 7bit or
 * 8bit, everything else base64.
 */
static enum mm7_cte
mm7_cte(const struct mms_part *p)
{
	size_t	i, col = 0;
	int	high = 0;

	if (!mm7_is_text(p))
		return MM7_CTE_BASE64;
	for (i = 0; i < p->len; i++) {
		if (p->data[i] == 0)
			return MM7_CTE_BASE64;
		if (p->data[i] == '\r') {
			if (i + 1 == p->len || p->data[i + 1] != '\n')
				return MM7_CTE_BASE64;
			i++;
			col = 0;
			continue;
		}
		if (p->data[i] == '\n')
			return MM7_CTE_BASE64;
		if (++col > MM7_LINE_MAX)
			return MM7_CTE_BASE64;
		if (p->data[i] >= 0x80)
			high = 1;
	}
	return high ? MM7_CTE_8BIT : MM7_CTE_7BIT;
}

/* 1 when needle occurs in the len octets at p (which may be NULL if 0). */
static int
mm7_has(const uint8_t *p, size_t len, const char *needle)
{
	return len > 0 && memmem(p, len, needle, strlen(needle)) != NULL;
}

/* FNV-1a, 64 bits: the boundaries follow the message, not a clock. */
static uint64_t
mm7_hash(uint64_t h, const void *p, size_t len)
{
	const uint8_t	*s = p;
	size_t		 i;

	for (i = 0; i < len; i++)
		h = (h ^ s[i]) * 0x100000001b3ull;
	return h;
}

/*
 * A boundary (prefix and hash) that no 7bit/8bit part and not the SOAP
 * text holds (RFC 2046 §5.1.1). On a clash the hash is hashed again: a
 * text can hold the one boundary it can guess, not the next ones, so a
 * second try practically always does; -1 after MM7_BOUNDARY_TRIES.
 */
static int
mm7_boundary(char *out, size_t outlen, const char *prefix, uint64_t h,
    const struct mms_part *parts, const enum mm7_cte *cte, size_t nparts,
    const struct wbuf *soap)
{
	size_t	i, n;
	int	clash;

	for (n = 0; n < MM7_BOUNDARY_TRIES; n++) {
		snprintf(out, outlen, "%s%016llx", prefix,
		    (unsigned long long)h);
		clash = mm7_has(soap->data, soap->len, out);
		for (i = 0; i < nparts && !clash; i++)
			if (cte[i] != MM7_CTE_BASE64)
				clash = mm7_has(parts[i].data,
				    parts[i].len, out);
		if (!clash)
			return 0;
		h = mm7_hash(h, &h, sizeof(h));
	}
	return -1;
}

/* The SOAP 1.1 Envelope with the SubmitReq (23.140 §8.7.1). */
static void
mm7_envelope(const struct mm7_submit *s, const char *ns,
    const char *version, struct wbuf *b)
{
	wbuf_addstr(b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
	    "<env:Envelope xmlns:env=\"" MM7_NS_SOAP_ENV "\">\r\n"
	    "<env:Header>\r\n");
	/* mustUnderstand: an MMSC that cannot match ids must refuse. */
	wbuf_printf(b, "<mm7:TransactionID xmlns:mm7=\"%s\" "
	    "env:mustUnderstand=\"1\">", ns);
	mm7_xml_escape(b, s->transaction_id);
	wbuf_addstr(b, "</mm7:TransactionID>\r\n</env:Header>\r\n"
	    "<env:Body>\r\n");
	/* The schema's elements are qualified: a default namespace. */
	wbuf_printf(b, "<SubmitReq xmlns=\"%s\">\r\n", ns);
	mm7_element(b, "MM7Version", version);
	wbuf_addstr(b, "<SenderIdentification>\r\n");
	mm7_element(b, "VASPID", s->vasp_id);
	if (s->vas_id != NULL && *s->vas_id != '\0')
		mm7_element(b, "VASID", s->vas_id);
	wbuf_addstr(b, "<SenderAddress>\r\n");
	mm7_element(b, "ShortCode", s->sender);
	wbuf_addstr(b, "</SenderAddress>\r\n</SenderIdentification>\r\n"
	    "<Recipients>\r\n<To>\r\n");
	mm7_element(b, "Number", s->to + (s->keep_plus ? 0 : 1));
	wbuf_addstr(b, "</To>\r\n</Recipients>\r\n");
	/* The schema's sequence: ServiceCode ... DeliveryReport, Subject. */
	if (s->service_code != NULL)
		mm7_element(b, "ServiceCode", s->service_code);
	mm7_element(b, "DeliveryReport", s->delivery_report ? "true" :
	    "false");
	if (s->subject != NULL)
		mm7_element(b, "Subject", s->subject);
	/* RFC 2392: cid: and the Content-ID without its angle brackets. */
	wbuf_printf(b, "<Content href=\"cid:%.*s\"/>\r\n",
	    (int)strlen(MM7_CONTENT_CID) - 2, &MM7_CONTENT_CID[1]);
	wbuf_addstr(b, "</SubmitReq>\r\n</env:Body>\r\n</env:Envelope>");
}

static int
mm7_check(const struct mm7_submit *s, const char *ns, const char *version,
    char *err, size_t errlen)
{
	if (mm7_id_ok("transaction_id", s->transaction_id, 1, err,
	    errlen) == -1 ||
	    mm7_id_ok("vasp_id", s->vasp_id, 1, err, errlen) == -1 ||
	    mm7_id_ok("vas_id", s->vas_id, 0, err, errlen) == -1 ||
	    mm7_id_ok("sender", s->sender, 1, err, errlen) == -1)
		return -1;
	if (s->service_code != NULL && mm7_id_ok("service_code",
	    s->service_code, 1, err, errlen) == -1)
		return -1;
	if (s->to == NULL)
		return err_set(err, errlen, "to is missing");
	if (!mm7_e164(s->to))
		return err_set(err, errlen, "to is not an E.164 number "
		    "(+ and 1 to 15 digits)");
	if (s->subject != NULL && mm7_text_ok("subject", s->subject,
	    MM7_SUBJECT_MAX, err, errlen) == -1)
		return -1;
	if (!mm7_ns_ok(ns)) {
		err_set(err, errlen, "mm7_ns is not an MM7 schema namespace");
		return -1;
	}
	if (!mm7_version_ok(version))
		return err_set(err, errlen, "mm7_version is not x.y.z");
	return 0;
}

/* Checks each part; the ids given or made up go to cid[]. */
static int
mm7_check_parts(const struct mm7_submit *s, char cid[][MM7_ID_MAX + 1],
    enum mm7_cte *cte, char *err, size_t errlen)
{
	const struct mms_part	*p;
	size_t			 i, j, total = 0;

	if (s->parts == NULL || s->nparts == 0)
		return err_set(err, errlen, "a message needs parts");
	if (s->nparts > MM7_PARTS_MAX) {
		err_set(err, errlen, "more than %d parts", MM7_PARTS_MAX);
		return -1;
	}
	for (i = 0; i < s->nparts; i++) {
		p = &s->parts[i];
		if (!mm7_media_type(p->content_type))
			return err_set(err, errlen, "part %zu: no or a bad "
			    "content type (type/subtype)", i + 1);
		if (i == 0 && strcasecmp(p->content_type,
		    "application/smil") != 0)
			return err_set(err, errlen, "part 1 must be the SMIL "
			    "(application/smil)");
		if (p->charset != NULL && !mm7_token(p->charset,
		    strlen(p->charset))) {
			err_set(err, errlen, "part %zu: bad charset", i + 1);
			return -1;
		}
		if (p->data == NULL && p->len > 0)
			return err_set(err, errlen, "part %zu: no data", i + 1);
		if (p->len > MM7_CONTENT_MAX - total) {
			err_set(err, errlen, "the parts are over %u octets",
			    MM7_CONTENT_MAX);
			return -1;
		}
		total += p->len;
		if (p->charset != NULL && (strcasecmp(p->charset, "utf-8") ==
		    0 || strcasecmp(p->charset, "utf8") == 0)) {
			if (utf8_bad(p->data, p->len) >= 0)
				return err_set(err, errlen, "part %zu: text "
				    "is not UTF-8", i + 1);
		}
		if (p->location != NULL && !mm7_location_ok(p->location)) {
			err_set(err, errlen, "part %zu: bad Content-Location "
			    "(printable ASCII, no blanks or quotes)", i + 1);
			return -1;
		}
		if (p->content_id == NULL)
			snprintf(cid[i], MM7_ID_MAX + 1, i == 0 ? "<smil>" :
			    "<part%zu>", i + 1);
		else if (!mm7_cid_ok(p->content_id)) {
			return err_set(err, errlen, "part %zu: bad Content-ID "
			    "(<id> of printable ASCII)", i + 1);
		} else
			snprintf(cid[i], MM7_ID_MAX + 1, "%s", p->content_id);
		if (strcmp(cid[i], MM7_SOAP_CID) == 0 ||
		    strcmp(cid[i], MM7_CONTENT_CID) == 0) {
			err_set(err, errlen, "part %zu: Content-ID %s is "
			    "reserved", i + 1, cid[i]);
			return -1;
		}
		for (j = 0; j < i; j++)
			if (strcmp(cid[i], cid[j]) == 0) {
				err_set(err, errlen, "part %zu: Content-ID %s "
				    "is used twice", i + 1, cid[i]);
				return -1;
			}
		cte[i] = mm7_cte(p);
	}
	return 0;
}

int
mm7_submit_req(const struct mm7_submit *s, struct wbuf *out, char *ctype,
    size_t ctypelen, char *err, size_t errlen)
{
	char		 cid[MM7_PARTS_MAX][MM7_ID_MAX + 1];
	char		 outer[64], inner[64];
	enum mm7_cte	 cte[MM7_PARTS_MAX];
	const char	*ns, *version;
	struct wbuf	 soap;
	size_t		 start = out->len, i;
	uint64_t	 h;
	int		 n;

	ns = s->mm7_ns != NULL ? s->mm7_ns : MM7_NS_DEFAULT;
	version = s->mm7_version != NULL ? s->mm7_version :
	    MM7_VERSION_DEFAULT;
	if (mm7_check(s, ns, version, err, errlen) == -1 ||
	    mm7_check_parts(s, cid, cte, err, errlen) == -1)
		return -1;

	wbuf_init(&soap);
	mm7_envelope(s, ns, version, &soap);
	if (wbuf_failed(&soap)) {
		wbuf_free(&soap);
		return err_set(err, errlen, "out of memory");
	}
	/* The same transaction and media give the same boundaries. */
	h = mm7_hash(0xcbf29ce484222325ull, s->transaction_id,
	    strlen(s->transaction_id));
	for (i = 0; i < s->nparts; i++)
		if (cte[i] == MM7_CTE_BASE64)
			h = mm7_hash(h, s->parts[i].data, s->parts[i].len);
	if (mm7_boundary(outer, sizeof(outer), MM7_BOUNDARY_OUTER, h,
	    s->parts, cte, s->nparts, &soap) == -1 ||
	    mm7_boundary(inner, sizeof(inner), MM7_BOUNDARY_INNER, h,
	    s->parts, cte, s->nparts, &soap) == -1) {
		wbuf_free(&soap);
		err_set(err, errlen, "the text holds every boundary tried");
		return -1;
	}

	n = snprintf(ctype, ctypelen, "multipart/related; boundary=\"%s\"; "
	    "type=\"text/xml\"; start=\"%s\"", outer, MM7_SOAP_CID);
	if (n < 0 || (size_t)n >= ctypelen) {
		wbuf_free(&soap);
		return err_set(err, errlen, "ctype needs %d octets", n + 1);
	}

	/* The root part first: SOAP with attachments §3. */
	for (i = 0; i < soap.len && soap.data[i] < 0x80; i++)
		;
	wbuf_printf(out, "--%s\r\nContent-Type: text/xml; charset=\"utf-8\""
	    "\r\nContent-Transfer-Encoding: %s\r\nContent-ID: %s\r\n\r\n",
	    outer, i < soap.len ? "8bit" : "7bit", MM7_SOAP_CID);
	wbuf_add(out, soap.data, soap.len);
	wbuf_free(&soap);
	wbuf_printf(out, "\r\n--%s\r\nContent-Type: multipart/related; "
	    "boundary=\"%s\"; type=\"application/smil\"; start=\"%s\"\r\n"
	    "Content-ID: %s\r\n\r\n", outer, inner, cid[0], MM7_CONTENT_CID);
	for (i = 0; i < s->nparts; i++) {
		const struct mms_part	*p = &s->parts[i];

		wbuf_printf(out, "--%s\r\nContent-Type: %s", inner,
		    p->content_type);
		if (p->charset != NULL)
			wbuf_printf(out, "; charset=\"%s\"", p->charset);
		wbuf_printf(out, "\r\nContent-Transfer-Encoding: %s\r\n"
		    "Content-ID: %s\r\n", mm7_cte_names[cte[i]], cid[i]);
		if (p->location != NULL)
			wbuf_printf(out, "Content-Location: %s\r\n",
			    p->location);
		wbuf_addstr(out, "\r\n");
		/* The CRLF before a delimiter is the delimiter's (§5.1.1). */
		if (cte[i] == MM7_CTE_BASE64 && p->len > 0)
			mime_base64_lines(out, p->data, p->len, MM7_B64_COLS);
		else {
			if (p->len > 0)
				wbuf_add(out, p->data, p->len);
			wbuf_addstr(out, "\r\n");
		}
	}
	wbuf_printf(out, "--%s--\r\n--%s--\r\n", inner, outer);
	if (wbuf_failed(out)) {
		out->len = start;
		return err_set(err, errlen, "out of memory");
	}
	return 0;
}

/* 23.140's MM7 request status codes, their texts and retry classes. */
static const struct {
	int		 code;
	const char	*name;
	enum mm7_class	 class;
} mm7_status[] = {
	{ 1000, "Success", MM7_OK },
	{ 1100, "Partial success", MM7_OK },
	{ 2000, "Client error", MM7_PERMFAIL },
	{ 2001, "Operation restricted", MM7_PERMFAIL },
	{ 2002, "Address Error", MM7_PERMFAIL },
	{ 2003, "Address Not Found", MM7_PERMFAIL },
	{ 2004, "Multimedia content refused", MM7_PERMFAIL },
	{ 2005, "Message ID Not found", MM7_PERMFAIL },
	{ 2006, "LinkedID not found", MM7_PERMFAIL },
	{ 2007, "Message format corrupt", MM7_PERMFAIL },
	{ 2008, "Application ID not found", MM7_PERMFAIL },
	{ 2009, "Reply Application ID not found", MM7_PERMFAIL },
	{ 3000, "Server Error", MM7_TEMPFAIL },
	{ 3001, "Not Possible", MM7_PERMFAIL },
	{ 3002, "Message rejected", MM7_PERMFAIL },
	{ 3003, "Multiple addresses not supported", MM7_PERMFAIL },
	{ 3004, "Application Addressing not supported", MM7_PERMFAIL },
	{ 4000, "General service error", MM7_TEMPFAIL },
	{ 4001, "Improper identification", MM7_PERMFAIL },
	{ 4002, "Unsupported version", MM7_PERMFAIL },
	{ 4003, "Unsupported operation", MM7_PERMFAIL },
	{ 4004, "Validation error", MM7_PERMFAIL },
	{ 4005, "Service error", MM7_TEMPFAIL },
	{ 4006, "Service unavailable", MM7_TEMPFAIL },
	{ 4007, "Service denied", MM7_PERMFAIL },
	{ 4008, "Application denied", MM7_PERMFAIL },
};

enum mm7_class
mm7_status_class(int code)
{
	size_t	i;

	for (i = 0; i < sizeof(mm7_status) / sizeof(mm7_status[0]); i++)
		if (mm7_status[i].code == code)
			return mm7_status[i].class;
	if (code >= 1000 && code <= 1999)
		return MM7_OK;
	if (code >= 2000 && code <= 2999)
		return MM7_PERMFAIL;
	return MM7_TEMPFAIL;
}

const char *
mm7_status_name(int code)
{
	size_t	i;

	for (i = 0; i < sizeof(mm7_status) / sizeof(mm7_status[0]); i++)
		if (mm7_status[i].code == code)
			return mm7_status[i].name;
	return NULL;
}

/* Where a name must be: SOAP's namespace, an MM7 one (or none), none. */
enum mm7_where {
	MM7_IN_ENV,
	MM7_IN_MM7,
	MM7_IN_FAULT	/* faultcode etc: unqualified, or SOAP's */
};

static int
mm7_elem_is(const xmlNode *n, const char *name, enum mm7_where where)
{
	const char	*href;

	if (n == NULL || n->type != XML_ELEMENT_NODE ||
	    strcmp((const char *)n->name, name) != 0)
		return 0;
	href = n->ns != NULL && n->ns->href != NULL ?
	    (const char *)n->ns->href : NULL;
	switch (where) {
	case MM7_IN_ENV:
		return href != NULL && strcmp(href, MM7_NS_SOAP_ENV) == 0;
	case MM7_IN_MM7:
		return href == NULL || strncmp(href, MM7_NS_PREFIX,
		    strlen(MM7_NS_PREFIX)) == 0;
	case MM7_IN_FAULT:
		return href == NULL || strcmp(href, MM7_NS_SOAP_ENV) == 0;
	}
	return 0;
}

static xmlNode *
mm7_child(const xmlNode *parent, const char *name, enum mm7_where where)
{
	xmlNode	*n;

	if (parent == NULL)
		return NULL;
	for (n = parent->children; n != NULL; n = n->next)
		if (mm7_elem_is(n, name, where))
			return n;
	return NULL;
}

static xmlNode *
mm7_first_element(const xmlNode *parent)
{
	xmlNode	*n;

	for (n = parent->children; n != NULL; n = n->next)
		if (n->type == XML_ELEMENT_NODE)
			return n;
	return NULL;
}

/*
 * The text of n, blanks trimmed, control characters made spaces (it
 * ends up in logs), into buf; cut at a character when it does not fit
 * and may be cut (cut 1), else -1.
 */
static int
mm7_text(const xmlNode *n, char *buf, size_t buflen, int cut)
{
	xmlChar		*t;
	const char	*s;
	size_t		 len, i;

	buf[0] = '\0';
	if ((t = xmlNodeGetContent(n)) == NULL)
		return 0;
	s = (const char *)t;
	len = strlen(s);
	while (len > 0 && strchr(" \t\r\n", s[len - 1]) != NULL)
		len--;
	while (len > 0 && strchr(" \t\r\n", s[0]) != NULL) {
		s++;
		len--;
	}
	if (len >= buflen) {
		if (!cut) {
			xmlFree(t);
			return -1;
		}
		len = buflen - 1;
		while (len > 0 && ((unsigned char)s[len] & 0xc0) == 0x80)
			len--;
	}
	for (i = 0; i < len; i++)
		buf[i] = (unsigned char)s[i] < 0x20 || s[i] == 0x7f ? ' ' :
		    s[i];
	buf[len] = '\0';
	xmlFree(t);
	return 0;
}

/* Status/StatusCode, StatusText and Details of a response element. */
static int
mm7_status_parse(const xmlNode *rsp, struct mm7_submit_rsp *r, char *err,
    size_t errlen)
{
	xmlNode		*st, *code, *n;
	char		 buf[32], *end;
	size_t		 len;
	long		 v;

	if ((st = mm7_child(rsp, "Status", MM7_IN_MM7)) == NULL ||
	    (code = mm7_child(st, "StatusCode", MM7_IN_MM7)) == NULL)
		return err_set(err, errlen, "%s has no Status/StatusCode",
		    (const char *)rsp->name);
	if (mm7_text(code, buf, sizeof(buf), 0) == -1 || buf[0] < '0' ||
	    buf[0] > '9' || (v = strtol(buf, &end, 10)) > 9999 ||
	    *end != '\0') {
		err_set(err, errlen, "StatusCode is not a number of 1 to 4 "
		    "digits");
		return -1;
	}
	r->status_code = (int)v;
	if ((n = mm7_child(st, "StatusText", MM7_IN_MM7)) != NULL)
		mm7_text(n, r->status_text, sizeof(r->status_text), 1);
	/* Details say which element was wrong: worth the log line. */
	if ((n = mm7_child(st, "Details", MM7_IN_MM7)) != NULL &&
	    (len = strlen(r->status_text)) + 3 < sizeof(r->status_text)) {
		if (len > 0) {
			memcpy(r->status_text + len, ": ", 3);
			len += 2;
		}
		mm7_text(n, r->status_text + len, sizeof(r->status_text) - len,
		    1);
		if (r->status_text[len] == '\0')
			r->status_text[len > 2 ? len - 2 : len] = '\0';
	}
	return 0;
}

/* SOAP 1.1 §4.4: a Fault, with 23.140's RSErrorRsp in its detail. */
static int
mm7_fault_parse(const xmlNode *fault, struct mm7_submit_rsp *r, char *err,
    size_t errlen)
{
	xmlNode		*n, *detail, *e;
	char		 code[128];
	const char	*local;

	r->fault = 1;
	/* An RSErrorRsp without a usable status: the faultcode says. */
	if ((detail = mm7_child(fault, "detail", MM7_IN_FAULT)) != NULL) {
		for (e = detail->children; e != NULL; e = e->next)
			if ((mm7_elem_is(e, "RSErrorRsp", MM7_IN_MM7) ||
			    mm7_elem_is(e, "VASPErrorRsp", MM7_IN_MM7)) &&
			    mm7_status_parse(e, r, err, errlen) == 0)
				return 0;
	}
	r->status_text[0] = '\0';
	if ((n = mm7_child(fault, "faultcode", MM7_IN_FAULT)) == NULL)
		return err_set(err, errlen, "Fault has no faultcode");
	mm7_text(n, code, sizeof(code), 1);
	/* A QName: env:Client or env:Client.Something (§4.4.1). */
	local = strchr(code, ':') != NULL ? strchr(code, ':') + 1 : code;
	r->status_code = strncmp(local, "Client", 6) == 0 &&
	    (local[6] == '\0' || local[6] == '.') ? 2000 : 3000;
	if ((n = mm7_child(fault, "faultstring", MM7_IN_FAULT)) != NULL)
		mm7_text(n, r->status_text, sizeof(r->status_text), 1);
	return 0;
}

/* SAX hook: a DTD ends the parse before any entity is declared. */
static void
mm7_no_dtd(void *ctx, const xmlChar *name, const xmlChar *ext,
    const xmlChar *sys)
{
	xmlParserCtxtPtr	 ctxt = ctx;

	(void)name;
	(void)ext;
	(void)sys;
	*(int *)ctxt->_private = 1;
	xmlStopParser(ctxt);
}

/* Parser messages go nowhere (the library never prints). */
#if LIBXML_VERSION >= 21200
static void
mm7_quiet(void *ctx, const xmlError *e)
#else
static void
mm7_quiet(void *ctx, xmlErrorPtr e)
#endif
{
	(void)ctx;
	(void)e;
}

static int
mm7_rsp_tree(const xmlDoc *doc, struct mm7_submit_rsp *r, char *err,
    size_t errlen)
{
	xmlNode	*root, *header, *body, *n, *rsp;

	root = xmlDocGetRootElement(doc);
	if (!mm7_elem_is(root, "Envelope", MM7_IN_ENV))
		return err_set(err, errlen, "not a SOAP 1.1 Envelope");
	if ((header = mm7_child(root, "Header", MM7_IN_ENV)) != NULL &&
	    (n = mm7_child(header, "TransactionID", MM7_IN_MM7)) != NULL &&
	    mm7_text(n, r->transaction_id, sizeof(r->transaction_id), 0) ==
	    -1)
		return err_set(err, errlen, "TransactionID is over %zu octets",
		    sizeof(r->transaction_id) - 1);
	if ((body = mm7_child(root, "Body", MM7_IN_ENV)) == NULL ||
	    (rsp = mm7_first_element(body)) == NULL)
		return err_set(err, errlen, "no SOAP Body or an empty one");
	if (mm7_elem_is(rsp, "Fault", MM7_IN_ENV))
		return mm7_fault_parse(rsp, r, err, errlen);
	if (mm7_elem_is(rsp, "RSErrorRsp", MM7_IN_MM7)) {
		r->fault = 1;
		return mm7_status_parse(rsp, r, err, errlen);
	}
	if (!mm7_elem_is(rsp, "SubmitRsp", MM7_IN_MM7)) {
		err_set(err, errlen, "the Body holds %.64s, not a SubmitRsp",
		    (const char *)rsp->name);
		return -1;
	}
	if (mm7_status_parse(rsp, r, err, errlen) == -1)
		return -1;
	if ((n = mm7_child(rsp, "MessageID", MM7_IN_MM7)) != NULL &&
	    mm7_text(n, r->message_id, sizeof(r->message_id), 0) == -1)
		return err_set(err, errlen, "MessageID is over %zu octets",
		    sizeof(r->message_id) - 1);
	return 0;
}

/* A body to parse: not empty, at most MM7_RSP_MAX octets. */
static int
mm7_body_len(size_t len, const char *what, char *err, size_t errlen)
{
	if (len == 0)
		return err_set(err, errlen, "empty %s", what);
	if (len > MM7_RSP_MAX)
		return err_set(err, errlen, "the %s is over %u octets", what,
		    MM7_RSP_MAX);
	return 0;
}

/*
 * An answer sent as SOAP with attachments: the first part's body (the
 * root, §3 of the Note), from its blank line to the next delimiter.
 */
static int
mm7_first_part(const uint8_t **buf, size_t *len)
{
	const uint8_t	*p = *buf, *end = p + *len, *eol, *body, *q;
	size_t		 dl;

	if ((eol = memchr(p, '\r', *len)) == NULL || eol + 1 >= end ||
	    eol[1] != '\n' || (dl = (size_t)(eol - p)) < 3 || dl > 72)
		return -1;
	for (body = eol; body + 4 <= end; body++)
		if (memcmp(body, "\r\n\r\n", 4) == 0)
			break;
	if (body + 4 > end)
		return -1;
	body += 4;
	for (q = body; q + 2 + dl <= end; q++)
		if (q[0] == '\r' && q[1] == '\n' && memcmp(q + 2, p, dl) == 0) {
			*buf = body;
			*len = (size_t)(q - body);
			return 0;
		}
	return -1;
}

/*
 * buf as an XML document, hardened: no network, no DTD (stopped before
 * any entity is declared: billion laughs, external entities), no
 * entity expansion. NULL with the reason in err, what naming the text.
 */
static xmlDocPtr
mm7_xml_read(const uint8_t *in, size_t len, const char *what, char *err,
    size_t errlen)
{
	xmlParserCtxtPtr	 ctxt;
	xmlDocPtr		 doc;
	const xmlError		*e;
	int			 dtd = 0;

	xmlInitParser();
	if ((ctxt = xmlNewParserCtxt()) == NULL) {
		err_set(err, errlen, "out of memory");
		return NULL;
	}
	ctxt->_private = &dtd;
	ctxt->sax->internalSubset = mm7_no_dtd;
	ctxt->sax->serror = mm7_quiet;
	/* No XML_PARSE_NOENT (entities stay unexpanded), no network. */
	doc = xmlCtxtReadMemory(ctxt, (const char *)in, (int)len, NULL, NULL,
	    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	if (dtd) {
		err_set(err, errlen, "the %s has a DTD (SOAP 1.1 §3 "
		    "forbids one)", what);
		xmlFreeDoc(doc);
		doc = NULL;
	} else if (doc == NULL) {
		e = xmlCtxtGetLastError(ctxt);
		err_set(err, errlen, "not well-formed XML: line %d: %.100s",
		    e != NULL ? e->line : 0, e != NULL && e->message != NULL ?
		    e->message : "?");
		/* libxml2's messages end with a newline. */
		if (err != NULL && errlen > 0 && strlen(err) > 0 &&
		    err[strlen(err) - 1] == '\n')
			err[strlen(err) - 1] = '\0';
	}
	xmlFreeParserCtxt(ctxt);
	return doc;
}

int
mm7_submit_rsp_parse(const void *buf, size_t len, struct mm7_submit_rsp *r,
    char *err, size_t errlen)
{
	xmlDocPtr		 doc;
	const uint8_t		*in = buf;
	int			 rv = -1;

	memset(r, 0, sizeof(*r));
	if (mm7_body_len(len, "answer", err, errlen) == -1)
		return -1;
	if (len > 2 && memcmp(in, "--", 2) == 0 &&
	    mm7_first_part(&in, &len) == -1) {
		err_set(err, errlen, "a multipart answer without a first part");
		return -1;
	}
	if ((doc = mm7_xml_read(in, len, "answer", err, errlen)) != NULL)
		rv = mm7_rsp_tree(doc, r, err, errlen);
	xmlFreeDoc(doc);
	if (rv == -1)
		memset(r, 0, sizeof(*r));
	return rv;
}

/*
 * DeliveryReportReq (23.140 §8.7.5). mmDeliveryStatusType of the
 * REL-5/REL-6 schemas: what each MMStatus means for the receipt.
 */
static const struct {
	const char	*name;
	int		 final;
	int		 delivered;
} mm7_mmstatus[] = {
	{ "Retrieved", 1, 1 },
	{ "Forwarded", 1, 1 },		/* sent on unfetched: it reached them */
	{ "Deferred", 0, 0 },		/* the phone may fetch it later */
	{ "Indeterminate", 1, 0 },	/* the MMSC cannot learn more */
	{ "Rejected", 1, 0 },
	{ "Expired", 1, 0 },
	{ "Unrecognised", 1, 0 },
	{ "DeliveryConditionNotMet", 1, 0 },	/* REL-6 */
};

/*
 * The value of parameter name (a token or a quoted-string, RFC 2045
 * §5.1) of a Content-Type into buf; -1 when absent, empty, too long or
 * the parameters are malformed.
 */
static int
mm7_ctype_param(const char *ct, const char *name, char *buf, size_t buflen)
{
	const char	*p = ct + strcspn(ct, ";");
	size_t		 n = strlen(name), nl, k;
	int		 match;

	while (*p == ';') {
		for (p++; *p == ' ' || *p == '\t'; p++)
			;
		nl = strcspn(p, "=; \t");
		match = nl == n && strncasecmp(p, name, n) == 0;
		for (p += nl; *p == ' ' || *p == '\t'; p++)
			;
		if (*p++ != '=')
			return -1;
		for (; *p == ' ' || *p == '\t'; p++)
			;
		k = 0;
		if (*p == '"') {
			for (p++; *p != '"'; p++) {
				if (*p == '\\' && p[1] != '\0')
					p++;
				if (*p == '\0' || (match && k + 1 >= buflen))
					return -1;
				if (match)
					buf[k++] = *p;
			}
			p++;
		} else
			for (; mm7_token_char((unsigned char)*p); p++) {
				if (match && k + 1 >= buflen)
					return -1;
				if (match)
					buf[k++] = *p;
			}
		if (match) {
			buf[k] = '\0';
			return k > 0 ? 0 : -1;
		}
		for (; *p == ' ' || *p == '\t'; p++)
			;
	}
	return -1;
}

/* Is the media type of ct (parameters ignored) type, any case? */
static int
mm7_ctype_is(const char *ct, const char *type)
{
	size_t	n = strlen(type);

	while (*ct == ' ' || *ct == '\t')
		ct++;
	return strncasecmp(ct, type, n) == 0 && (ct[n] == '\0' ||
	    ct[n] == ';' || ct[n] == ' ' || ct[n] == '\t');
}

/*
 * The value of header name in the part head [h, end) into buf, folded
 * lines joined (RFC 5322 §2.2.3), blanks trimmed; -1 when absent or
 * longer than buf.
 */
static int
mm7_part_header(const uint8_t *h, const uint8_t *end, const char *name,
    char *buf, size_t buflen)
{
	const uint8_t	*eol;
	size_t		 n = strlen(name), k = 0;
	int		 in = 0;

	for (; h < end; h = eol + 1) {
		if ((eol = memchr(h, '\n', (size_t)(end - h))) == NULL)
			eol = end;
		if (in && (h[0] == ' ' || h[0] == '\t'))
			;	/* a continuation of the header we want */
		else if (in)
			break;
		else if ((size_t)(eol - h) > n && strncasecmp((const char *)h,
		    name, n) == 0 && h[n] == ':') {
			in = 1;
			h += n + 1;
		} else
			continue;
		for (; h < eol; h++) {
			if (*h == '\r')
				continue;
			if (k + 1 >= buflen)
				return -1;
			buf[k++] = *h == '\t' ? ' ' : (char)*h;
		}
	}
	if (!in)
		return -1;
	buf[k] = '\0';
	while (k > 0 && buf[k - 1] == ' ')
		buf[--k] = '\0';
	for (k = 0; buf[k] == ' '; k++)
		;
	memmove(buf, buf + k, strlen(buf + k) + 1);
	return 0;
}

/* Content-IDs compared without their angle brackets: <a> and a. */
static int
mm7_cid_eq(const char *a, const char *b)
{
	size_t	al = strlen(a), bl = strlen(b);

	if (al >= 2 && a[0] == '<' && a[al - 1] == '>') {
		a++;
		al -= 2;
	}
	if (bl >= 2 && b[0] == '<' && b[bl - 1] == '>') {
		b++;
		bl -= 2;
	}
	return al == bl && memcmp(a, b, al) == 0;
}

/*
 * The first multipart delimiter dash (dl bytes) in p..end: at the very
 * start or at the start of a line after a preamble; NULL if none.
 */
static const uint8_t *
mm7_first_delim(const uint8_t *p, const uint8_t *end, const char *dash,
    size_t dl)
{
	const uint8_t	*q;

	if ((size_t)(end - p) >= dl && memcmp(p, dash, dl) == 0)
		return p;
	for (q = p; (q = memchr(q, '\n', (size_t)(end - q))) != NULL; q++)
		if ((size_t)(end - q - 1) >= dl && memcmp(q + 1, dash, dl) == 0)
			return q + 1;
	return NULL;
}

/*
 * The SOAP part of a multipart/related body (RFC 2387, SOAP with
 * attachments §3): the part whose Content-ID is start, or the first
 * one. Delimiters as RFC 2046 §5.1.1 (CRLF, a bare LF taken too).
 */
static int
mm7_soap_part(const uint8_t **buf, size_t *len, const char *ctype,
    char *err, size_t errlen)
{
	char		 bnd[80], dash[84], start[MM7_ID_MAX + 1];
	char		 hv[MM7_ID_MAX + 1];
	const uint8_t	*p = *buf, *end = p + *len, *q, *body, *hend;
	size_t		 dl;
	int		 nparts = 0, have_start;

	if (mm7_ctype_param(ctype, "boundary", bnd, sizeof(bnd)) == -1 ||
	    strlen(bnd) > 70) {
		err_set(err, errlen, "multipart/related without a boundary "
		    "of 1 to 70 characters");
		return -1;
	}
	have_start = mm7_ctype_param(ctype, "start", start,
	    sizeof(start)) == 0;
	dl = (size_t)snprintf(dash, sizeof(dash), "--%s", bnd);
	/* The first delimiter: at the very start or after a preamble. */
	if ((q = mm7_first_delim(p, end, dash, dl)) == NULL)
		goto nodelim;
	for (;;) {
		/* q: at a delimiter line. */
		q += dl;
		if (end - q >= 2 && q[0] == '-' && q[1] == '-')
			break;
		while (q < end && (*q == ' ' || *q == '\t'))
			q++;
		if (q < end && *q == '\r')
			q++;
		if (q >= end || *q != '\n')
			goto nodelim;
		body = ++q;
		/* The next delimiter ends this part. */
		for (;; q++) {
			if ((q = memchr(q, '\n', (size_t)(end - q))) == NULL)
				goto nodelim;
			if ((size_t)(end - q - 1) >= dl &&
			    memcmp(q + 1, dash, dl) == 0)
				break;
		}
		if (++nparts > MM7_PARTS_MAX + 2)
			return err_set(err, errlen, "more than %d parts",
			    MM7_PARTS_MAX + 2);
		/* Its head ends at the first empty line. */
		if (body < q && (body[0] == '\n' || (body[0] == '\r' &&
		    body + 1 < q && body[1] == '\n')))
			hend = body;
		else if ((hend = memmem(body, (size_t)(q + 1 - body),
		    "\n\r\n", 3)) == NULL && (hend = memmem(body,
		    (size_t)(q + 1 - body), "\n\n", 2)) == NULL) {
			err_set(err, errlen, "multipart part %d has no empty "
			    "line after its header", nparts);
			return -1;
		} else
			hend++;
		if (!have_start || (mm7_part_header(body, hend, "Content-ID",
		    hv, sizeof(hv)) == 0 && mm7_cid_eq(hv, start))) {
			if (mm7_part_header(body, hend, "Content-Type", hv,
			    sizeof(hv)) == 0 && !mm7_ctype_is(hv, "text/xml") &&
			    !mm7_ctype_is(hv, "application/xml")) {
				err_set(err, errlen, "the SOAP part is %.64s, "
				    "not text/xml", hv);
				return -1;
			}
			if (mm7_part_header(body, hend,
			    "Content-Transfer-Encoding", hv, sizeof(hv)) == 0 &&
			    strcasecmp(hv, "7bit") != 0 &&
			    strcasecmp(hv, "8bit") != 0 &&
			    strcasecmp(hv, "binary") != 0) {
				err_set(err, errlen, "the SOAP part comes in "
				    "%.32s, not 7bit, 8bit or binary", hv);
				return -1;
			}
			hend += hend[0] == '\r' ? 2 : 1;
			*buf = hend;
			/* The CRLF before the delimiter is the delimiter's. */
			*len = hend >= q ? 0 : (size_t)(q - hend) -
			    (q[-1] == '\r');
			return 0;
		}
		q++;
	}
	if (have_start)
		err_set(err, errlen, "no part has the start Content-ID %s",
		    start);
	else
		err_set(err, errlen, "a multipart body without parts");
	return -1;
nodelim:
	return err_set(err, errlen, "a multipart body without its delimiters");
}

/* Days from 1970-01-01 to y-m-d, proleptic Gregorian. */
static long long
mm7_days(long long y, int m, int d)
{
	long long	era, yoe, doy;

	y -= m <= 2;
	era = y / 400;
	yoe = y - era * 400;
	doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
	return era * 146097 + yoe * 365 + yoe / 4 - yoe / 100 + doy - 719468;
}

static int
mm7_digits(const char *s, int n, int *v)
{
	int	i;

	*v = 0;
	for (i = 0; i < n; i++) {
		if (s[i] < '0' || s[i] > '9')
			return -1;
		*v = *v * 10 + (s[i] - '0');
	}
	return 0;
}

/*
 * xs:dateTime (XML Schema Part 2 §3.2.7) as Unix time: years 1970 to
 * 9999, optional fraction (dropped) and zone (none: taken as UTC,
 * which is what MMSCs mean when they leave it out).
 */
static int
mm7_datetime(const char *s, long *t)
{
	static const int	 mdays[] = { 31, 29, 31, 30, 31, 30, 31, 31,
				    30, 31, 30, 31 };
	int			 y, mo, d, h, mi, sec, oh = 0, om = 0, sign = 0;
	long long		 v;

	if (strlen(s) < 19 || mm7_digits(s, 4, &y) == -1 || s[4] != '-' ||
	    mm7_digits(s + 5, 2, &mo) == -1 || s[7] != '-' ||
	    mm7_digits(s + 8, 2, &d) == -1 || s[10] != 'T' ||
	    mm7_digits(s + 11, 2, &h) == -1 || s[13] != ':' ||
	    mm7_digits(s + 14, 2, &mi) == -1 || s[16] != ':' ||
	    mm7_digits(s + 17, 2, &sec) == -1)
		return -1;
	if (y < 1970 || mo < 1 || mo > 12 || d < 1 || d > mdays[mo - 1] ||
	    (mo == 2 && d == 29 && (y % 4 != 0 || (y % 100 == 0 &&
	    y % 400 != 0))) || h > 23 || mi > 59 || sec > 59)
		return -1;
	s += 19;
	if (*s == '.') {
		if (s[1] < '0' || s[1] > '9')
			return -1;
		for (s++; *s >= '0' && *s <= '9'; s++)
			;
	}
	if (*s == 'Z')
		s++;
	else if (*s == '+' || *s == '-') {
		sign = *s == '+' ? 1 : -1;
		if (mm7_digits(s + 1, 2, &oh) == -1 || s[3] != ':' ||
		    mm7_digits(s + 4, 2, &om) == -1 || oh > 14 || om > 59 ||
		    (oh == 14 && om != 0))
			return -1;
		s += 6;
	}
	if (*s != '\0')
		return -1;
	v = mm7_days(y, mo, d) * 86400 + h * 3600 + mi * 60 + sec -
	    sign * (oh * 3600 + om * 60);
	if (v < 0 || v > (long long)LONG_MAX)
		return -1;
	*t = (long)v;
	return 0;
}

/* The address in an addressType element (RFC2822Address, Number, ...). */
static int
mm7_address(const xmlNode *n, char *buf, size_t buflen)
{
	static const char *const	 kinds[] = { "Number",
					    "RFC2822Address", "ShortCode" };
	xmlNode				*a;
	size_t				 i;

	for (i = 0; i < sizeof(kinds) / sizeof(kinds[0]); i++)
		if ((a = mm7_child(n, kinds[i], MM7_IN_MM7)) != NULL)
			return mm7_text(a, buf, buflen, 0) == -1 ||
			    buf[0] == '\0' ? -1 : 0;
	return -1;
}

static int
mm7_report_tree(const xmlDoc *doc, struct mm7_report *r, char *err,
    size_t errlen)
{
	xmlNode		*root, *header, *body, *req, *n;
	char		 date[64];
	const char	*href;
	size_t		 i;

	root = xmlDocGetRootElement(doc);
	if (!mm7_elem_is(root, "Envelope", MM7_IN_ENV))
		return err_set(err, errlen, "not a SOAP 1.1 Envelope");
	if ((header = mm7_child(root, "Header", MM7_IN_ENV)) == NULL ||
	    (n = mm7_child(header, "TransactionID", MM7_IN_MM7)) == NULL)
		return err_set(err, errlen, "no Header/TransactionID");
	/* Only one the answer can echo (mm7_report_rsp() checks alike). */
	if (mm7_text(n, r->transaction_id, sizeof(r->transaction_id), 0) ==
	    -1 || mm7_id_ok("TransactionID", r->transaction_id, 1, NULL, 0) ==
	    -1) {
		r->transaction_id[0] = '\0';
		return err_set(err, errlen, "TransactionID is empty, over %zu "
		    "octets or has outer blanks", sizeof(r->transaction_id) -
		    1);
	}
	if ((body = mm7_child(root, "Body", MM7_IN_ENV)) == NULL ||
	    (req = mm7_first_element(body)) == NULL)
		return err_set(err, errlen, "no SOAP Body or an empty one");
	if (!mm7_elem_is(req, "DeliveryReportReq", MM7_IN_MM7))
		return err_set(err, errlen, "the Body holds %.64s, not a "
		    "DeliveryReportReq", (const char *)req->name);
	/* Echoed in the answer: only a namespace the answer may carry. */
	href = req->ns != NULL && req->ns->href != NULL ?
	    (const char *)req->ns->href : "";
	if (mm7_ns_ok(href))
		snprintf(r->mm7_ns, sizeof(r->mm7_ns), "%s", href);
	if ((n = mm7_child(req, "MM7Version", MM7_IN_MM7)) != NULL &&
	    (mm7_text(n, r->mm7_version, sizeof(r->mm7_version), 0) == -1 ||
	    !mm7_version_ok(r->mm7_version)))
		return err_set(err, errlen, "MM7Version is not x.y.z");
	if ((n = mm7_child(req, "MessageID", MM7_IN_MM7)) == NULL ||
	    mm7_text(n, r->message_id, sizeof(r->message_id), 0) == -1 ||
	    r->message_id[0] == '\0') {
		err_set(err, errlen, "no MessageID, an empty one or one over "
		    "%zu octets", sizeof(r->message_id) - 1);
		return -1;
	}
	if ((n = mm7_child(req, "Recipient", MM7_IN_MM7)) == NULL ||
	    mm7_address(n, r->recipient, sizeof(r->recipient)) == -1)
		return err_set(err, errlen, "no Recipient with a Number, "
		    "RFC2822Address or ShortCode of 1 to %zu octets",
		    sizeof(r->recipient) - 1);
	/* The schema wants a Sender; the receipt does not need one. */
	if ((n = mm7_child(req, "Sender", MM7_IN_MM7)) != NULL &&
	    mm7_address(n, r->sender, sizeof(r->sender)) == -1)
		r->sender[0] = '\0';
	if ((n = mm7_child(req, "Date", MM7_IN_MM7)) != NULL &&
	    (mm7_text(n, date, sizeof(date), 0) == -1 ||
	    mm7_datetime(date, &r->date) == -1)) {
		err_set(err, errlen, "Date is not an xs:dateTime from 1970");
		return -1;
	}
	if ((n = mm7_child(req, "MMStatus", MM7_IN_MM7)) == NULL ||
	    mm7_text(n, r->status, sizeof(r->status), 0) == -1)
		return err_set(err, errlen, "no MMStatus");
	for (i = 0; i < sizeof(mm7_mmstatus) / sizeof(mm7_mmstatus[0]); i++)
		if (strcasecmp(r->status, mm7_mmstatus[i].name) == 0)
			break;
	if (i == sizeof(mm7_mmstatus) / sizeof(mm7_mmstatus[0])) {
		err_set(err, errlen, "MMStatus %.32s is not one of 23.140's",
		    r->status);
		return -1;
	}
	snprintf(r->status, sizeof(r->status), "%s", mm7_mmstatus[i].name);
	r->final = mm7_mmstatus[i].final;
	r->delivered = mm7_mmstatus[i].delivered;
	if ((n = mm7_child(req, "StatusText", MM7_IN_MM7)) != NULL)
		mm7_text(n, r->status_text, sizeof(r->status_text), 1);
	return 0;
}

int
mm7_report_parse(const void *buf, size_t len, const char *content_type,
    struct mm7_report *r, char *err, size_t errlen)
{
	char		 tid[sizeof(r->transaction_id)], ns[sizeof(r->mm7_ns)];
	xmlDocPtr	 doc;
	const uint8_t	*in = buf;
	int		 rv = -1;

	memset(r, 0, sizeof(*r));
	if (mm7_body_len(len, "request", err, errlen) == -1)
		return -1;
	/* evhttp gives no header as NULL, some callers as "". */
	if (content_type != NULL && content_type[strspn(content_type,
	    " \t")] == '\0')
		content_type = NULL;
	if (content_type != NULL && mm7_ctype_is(content_type,
	    "multipart/related")) {
		if (mm7_soap_part(&in, &len, content_type, err, errlen) == -1)
			return -1;
	} else if (content_type != NULL && !mm7_ctype_is(content_type,
	    "text/xml") && !mm7_ctype_is(content_type, "application/xml")) {
		err_set(err, errlen, "Content-Type %.64s is not text/xml or "
		    "multipart/related", content_type);
		return -1;
	}
	if (len == 0)
		return err_set(err, errlen, "an empty SOAP part");
	if ((doc = mm7_xml_read(in, len, "request", err, errlen)) != NULL)
		rv = mm7_report_tree(doc, r, err, errlen);
	xmlFreeDoc(doc);
	if (rv == -1) {
		memcpy(tid, r->transaction_id, sizeof(tid));
		memcpy(ns, r->mm7_ns, sizeof(ns));
		memset(r, 0, sizeof(*r));
		memcpy(r->transaction_id, tid, sizeof(tid));
		memcpy(r->mm7_ns, ns, sizeof(ns));
	}
	return rv;
}

static int
mm7_rsp(const char *element, const char *transaction_id, const char *mm7_ns,
    int status_code, const char *status_text, struct wbuf *out, char *err,
    size_t errlen)
{
	const char	*ns, *text;
	size_t		 start = out->len;

	ns = mm7_ns != NULL && *mm7_ns != '\0' ? mm7_ns : MM7_NS_DEFAULT;
	if (!mm7_ns_ok(ns)) {
		err_set(err, errlen, "mm7_ns is not an MM7 schema namespace");
		return -1;
	}
	if (mm7_id_ok("transaction_id", transaction_id, 0, err, errlen) ==
	    -1)
		return -1;
	if (status_code < 1000 || status_code > 4999) {
		err_set(err, errlen, "status_code %d is not 1000 to 4999",
		    status_code);
		return -1;
	}
	text = status_text != NULL ? status_text :
	    mm7_status_name(status_code);
	if (text != NULL && mm7_text_ok("status_text", text, 255, err,
	    errlen) == -1)
		return -1;

	wbuf_addstr(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
	    "<env:Envelope xmlns:env=\"" MM7_NS_SOAP_ENV "\">\r\n");
	if (transaction_id != NULL && *transaction_id != '\0') {
		wbuf_printf(out, "<env:Header>\r\n<mm7:TransactionID "
		    "xmlns:mm7=\"%s\" env:mustUnderstand=\"1\">", ns);
		mm7_xml_escape(out, transaction_id);
		wbuf_addstr(out, "</mm7:TransactionID>\r\n</env:Header>\r\n");
	}
	wbuf_printf(out, "<env:Body>\r\n<%s xmlns=\"%s\">\r\n", element,
	    ns);
	/* The version's major must be the schema's release (REL-5: 5.x). */
	mm7_element(out, "MM7Version", strstr(ns, "/REL-5-") != NULL ?
	    MM7_VERSION_DEFAULT : "6.8.0");
	wbuf_printf(out, "<Status>\r\n<StatusCode>%d</StatusCode>\r\n",
	    status_code);
	if (text != NULL && *text != '\0')
		mm7_element(out, "StatusText", text);
	wbuf_printf(out, "</Status>\r\n</%s>\r\n</env:Body>\r\n"
	    "</env:Envelope>\r\n", element);
	if (wbuf_failed(out)) {
		out->len = start;
		return err_set(err, errlen, "out of memory");
	}
	return 0;
}

int
mm7_report_rsp(const char *transaction_id, const char *mm7_ns,
    int status_code, const char *status_text, struct wbuf *out, char *err,
    size_t errlen)
{
	return mm7_rsp("DeliveryReportRsp", transaction_id, mm7_ns,
	    status_code, status_text, out, err, errlen);
}

int
mm7_deliver_rsp(const char *transaction_id, const char *mm7_ns,
    int status_code, const char *status_text, struct wbuf *out, char *err,
    size_t errlen)
{
	return mm7_rsp("DeliverRsp", transaction_id, mm7_ns, status_code,
	    status_text, out, err, errlen);
}

/* One part of a multipart body: its head's fields and its body. */
struct mm7_mpart {
	char		 ctype[MM7_ID_MAX + 1];	/* "" when none */
	char		 cid[MM7_ID_MAX + 1];
	char		 cte[32];
	const uint8_t	*data;
	size_t		 len;
};

/*
 * The parts of a multipart body of type ctype (RFC 2046 §5.1.1, CRLF or
 * a bare LF), at most max of them, into parts; their number, or -1.
 */
static int
mm7_split(const uint8_t *buf, size_t len, const char *ctype,
    struct mm7_mpart *parts, int max, char *err, size_t errlen)
{
	char		 bnd[80], dash[84];
	const uint8_t	*end = buf + len, *q, *body, *hend;
	size_t		 dl;
	int		 n = 0;

	if (mm7_ctype_param(ctype, "boundary", bnd, sizeof(bnd)) == -1 ||
	    strlen(bnd) > 70)
		return err_set(err, errlen, "a multipart without a boundary "
		    "of 1 to 70 characters");
	dl = (size_t)snprintf(dash, sizeof(dash), "--%s", bnd);
	if ((q = mm7_first_delim(buf, end, dash, dl)) == NULL)
		goto nodelim;
	for (;;) {
		q += dl;
		if (end - q >= 2 && q[0] == '-' && q[1] == '-')
			return n;
		while (q < end && (*q == ' ' || *q == '\t'))
			q++;
		if (q < end && *q == '\r')
			q++;
		if (q >= end || *q != '\n')
			goto nodelim;
		body = ++q;
		for (;; q++) {
			if ((q = memchr(q, '\n', (size_t)(end - q))) == NULL)
				goto nodelim;
			if ((size_t)(end - q - 1) >= dl &&
			    memcmp(q + 1, dash, dl) == 0)
				break;
		}
		if (n == max)
			return err_set(err, errlen, "more than %d parts", max);
		if (body < q && (body[0] == '\n' || (body[0] == '\r' &&
		    body + 1 < q && body[1] == '\n')))
			hend = body;
		else if ((hend = memmem(body, (size_t)(q + 1 - body),
		    "\n\r\n", 3)) == NULL && (hend = memmem(body,
		    (size_t)(q + 1 - body), "\n\n", 2)) == NULL)
			return err_set(err, errlen, "part %d has no empty line "
			    "after its header", n + 1);
		else
			hend++;
		memset(&parts[n], 0, sizeof(parts[n]));
		(void)mm7_part_header(body, hend, "Content-Type",
		    parts[n].ctype, sizeof(parts[n].ctype));
		(void)mm7_part_header(body, hend, "Content-ID", parts[n].cid,
		    sizeof(parts[n].cid));
		(void)mm7_part_header(body, hend, "Content-Transfer-Encoding",
		    parts[n].cte, sizeof(parts[n].cte));
		hend += hend[0] == '\r' ? 2 : 1;
		parts[n].data = hend;
		parts[n].len = hend >= q ? 0 : (size_t)(q - hend) -
		    (q[-1] == '\r');
		n++;
		q++;
	}
nodelim:
	return err_set(err, errlen, "a multipart body without its delimiters");
}

/* The fields of the DeliverReq in doc; its Content href into cid. */
static int
mm7_deliver_tree(const xmlDoc *doc, struct mm7_deliver *d, char *cid,
    size_t cidlen, char *err, size_t errlen)
{
	xmlNode		*root, *header, *body, *req, *n;
	xmlChar		*href;
	const char	*ns;

	root = xmlDocGetRootElement(doc);
	if (!mm7_elem_is(root, "Envelope", MM7_IN_ENV))
		return err_set(err, errlen, "not a SOAP 1.1 Envelope");
	if ((header = mm7_child(root, "Header", MM7_IN_ENV)) == NULL ||
	    (n = mm7_child(header, "TransactionID", MM7_IN_MM7)) == NULL ||
	    mm7_text(n, d->transaction_id, sizeof(d->transaction_id), 0) ==
	    -1 || mm7_id_ok("TransactionID", d->transaction_id, 1, NULL, 0) ==
	    -1) {
		d->transaction_id[0] = '\0';
		return err_set(err, errlen, "no usable Header/TransactionID");
	}
	if ((body = mm7_child(root, "Body", MM7_IN_ENV)) == NULL ||
	    (req = mm7_first_element(body)) == NULL)
		return err_set(err, errlen, "no SOAP Body or an empty one");
	if (!mm7_elem_is(req, "DeliverReq", MM7_IN_MM7))
		return err_set(err, errlen, "the Body holds %.64s, not a "
		    "DeliverReq", (const char *)req->name);
	ns = req->ns != NULL && req->ns->href != NULL ?
	    (const char *)req->ns->href : "";
	if (mm7_ns_ok(ns))
		snprintf(d->mm7_ns, sizeof(d->mm7_ns), "%s", ns);
	if ((n = mm7_child(req, "Sender", MM7_IN_MM7)) == NULL ||
	    mm7_address(n, d->sender, sizeof(d->sender)) == -1)
		return err_set(err, errlen, "no Sender with a Number, "
		    "RFC2822Address or ShortCode of 1 to %zu octets",
		    sizeof(d->sender) - 1);
	if ((n = mm7_child(req, "Recipients", MM7_IN_MM7)) != NULL &&
	    (n = mm7_first_element(n)) != NULL &&
	    mm7_address(n, d->recipient, sizeof(d->recipient)) == -1)
		d->recipient[0] = '\0';
	if ((n = mm7_child(req, "LinkedID", MM7_IN_MM7)) != NULL &&
	    mm7_text(n, d->linked_id, sizeof(d->linked_id), 0) == -1)
		return err_set(err, errlen, "LinkedID over %zu octets",
		    sizeof(d->linked_id) - 1);
	if ((n = mm7_child(req, "Subject", MM7_IN_MM7)) != NULL)
		(void)mm7_text(n, d->subject, sizeof(d->subject), 1);
	if ((n = mm7_child(req, "Content", MM7_IN_MM7)) == NULL ||
	    (href = xmlGetProp(n, (const xmlChar *)"href")) == NULL)
		return err_set(err, errlen, "no Content href: a DeliverReq "
		    "without a message");
	if (strncasecmp((const char *)href, "cid:", 4) != 0 ||
	    strlen((const char *)href + 4) == 0 ||
	    strlen((const char *)href + 4) >= cidlen) {
		xmlFree(href);
		return err_set(err, errlen, "Content href is not a cid: URL");
	}
	snprintf(cid, cidlen, "%s", (const char *)href + 4);
	xmlFree(href);
	return 0;
}

/* Is a part's type one of the photos we read? */
static int
mm7_is_photo(const char *ct)
{
	return mm7_ctype_is(ct, "image/jpeg") || mm7_ctype_is(ct,
	    "image/jpg") || mm7_ctype_is(ct, "image/png") ||
	    mm7_ctype_is(ct, "image/gif") || mm7_ctype_is(ct, "image/bmp");
}

/* The photo part p decoded into d; -2 when over max octets. */
static int
mm7_take_photo(const struct mm7_mpart *p, size_t max, struct mm7_deliver *d,
    char *err, size_t errlen)
{
	long	n;

	if (p->cte[0] != '\0' && strcasecmp(p->cte, "base64") != 0 &&
	    strcasecmp(p->cte, "binary") != 0 && strcasecmp(p->cte,
	    "8bit") != 0)
		return err_set(err, errlen, "the image comes in %.32s, not "
		    "base64, binary or 8bit", p->cte);
	if (strcasecmp(p->cte, "base64") != 0 ? p->len > max :
	    p->len / 4 * 3 > max + max / 16 + 3) {
		err_set(err, errlen, "the image is over %zu octets", max);
		return -2;
	}
	if ((d->photo = malloc(p->len > 0 ? p->len : 1)) == NULL)
		return err_set(err, errlen, "out of memory");
	if (strcasecmp(p->cte, "base64") == 0) {
		if ((n = mime_base64_decode((const char *)p->data, p->len,
		    d->photo, p->len)) < 0) {
			free(d->photo);
			d->photo = NULL;
			return err_set(err, errlen, "the image's base64 is "
			    "broken");
		}
		d->photo_len = (size_t)n;
	} else {
		memcpy(d->photo, p->data, p->len);
		d->photo_len = p->len;
	}
	if (d->photo_len > max || d->photo_len == 0) {
		free(d->photo);
		d->photo = NULL;
		err_set(err, errlen, "the image is empty or over %zu octets",
		    max);
		return d->photo_len == 0 ? -1 : -2;
	}
	snprintf(d->photo_type, sizeof(d->photo_type), "%.*s",
	    (int)strcspn(p->ctype, "; \t"), p->ctype);
	return 0;
}

/* The message's part (content) to d: its first photo, its parts. */
static int
mm7_deliver_content(const struct mm7_mpart *content, size_t max,
    struct mm7_deliver *d, char *err, size_t errlen)
{
	struct mm7_mpart	parts[MM7_PARTS_MAX];
	int			n, i;

	if (!mm7_ctype_is(content->ctype, "multipart/mixed") &&
	    !mm7_ctype_is(content->ctype, "multipart/related")) {
		d->nparts = 1;
		return mm7_is_photo(content->ctype) ? mm7_take_photo(content,
		    max, d, err, errlen) : 0;
	}
	if ((n = mm7_split(content->data, content->len, content->ctype,
	    parts, MM7_PARTS_MAX, err, errlen)) == -1)
		return -1;
	d->nparts = n;
	for (i = 0; i < n; i++)
		if (mm7_is_photo(parts[i].ctype))
			return mm7_take_photo(&parts[i], max, d, err, errlen);
	return 0;
}

int
mm7_deliver_parse(const void *buf, size_t len, const char *content_type,
    size_t photo_max, struct mm7_deliver *d, char *err, size_t errlen)
{
	struct mm7_mpart	 top[MM7_PARTS_MAX + 2];
	char			 cid[MM7_ID_MAX + 1], start[MM7_ID_MAX + 1];
	xmlDocPtr		 doc;
	int			 n, i, soap = 0, rv = -1;

	memset(d, 0, sizeof(*d));
	if (len == 0 || len > MM7_DELIVER_MAX)
		return err_set(err, errlen, "a request of 1 to %u octets, not "
		    "%zu", MM7_DELIVER_MAX, len);
	if (content_type == NULL || !mm7_ctype_is(content_type,
	    "multipart/related"))
		return err_set(err, errlen, "a DeliverReq comes as "
		    "multipart/related (SOAP with attachments)");
	if ((n = mm7_split(buf, len, content_type, top, MM7_PARTS_MAX + 2,
	    err, errlen)) == -1)
		return -1;
	if (mm7_ctype_param(content_type, "start", start, sizeof(start)) ==
	    0) {
		for (soap = -1, i = 0; i < n; i++)
			if (mm7_cid_eq(top[i].cid, start))
				soap = i;
	}
	if (n < 2 || soap < 0 || (!mm7_ctype_is(top[soap].ctype, "text/xml") &&
	    !mm7_ctype_is(top[soap].ctype, "application/xml")))
		return err_set(err, errlen, "no text/xml SOAP part and a "
		    "message part");
	if (top[soap].len == 0 || top[soap].len > MM7_RSP_MAX)
		return err_set(err, errlen, "the SOAP part is empty or over "
		    "%u octets", MM7_RSP_MAX);
	if ((doc = mm7_xml_read(top[soap].data, top[soap].len, "request",
	    err, errlen)) == NULL)
		return -1;
	rv = mm7_deliver_tree(doc, d, cid, sizeof(cid), err, errlen);
	xmlFreeDoc(doc);
	if (rv == -1)
		return -1;
	for (i = 0; i < n; i++)
		if (i != soap && mm7_cid_eq(top[i].cid, cid))
			return mm7_deliver_content(&top[i], photo_max, d, err,
			    errlen);
	return err_set(err, errlen, "no part has the Content-ID %s of the "
	    "Content href", cid);
}
