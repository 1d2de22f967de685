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
 * MMS PDUs: WAP-209's binary headers over WSP's encodings, and the
 * multipart body of WAP-230 §8.5.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "err.h"
#include "mms.h"
#include "utf8.h"
#include "wbuf.h"
#include "wsp.h"

/* WAP-209 header field codes (assigned numbers), sent with 0x80 set. */
#define MMS_H_CONTENT_LOCATION	0x03
#define MMS_H_CONTENT_TYPE	0x04
#define MMS_H_DATE		0x05
#define MMS_H_EXPIRY		0x08
#define MMS_H_FROM		0x09
#define MMS_H_MESSAGE_CLASS	0x0A
#define MMS_H_MESSAGE_ID	0x0B
#define MMS_H_MESSAGE_TYPE	0x0C
#define MMS_H_MMS_VERSION	0x0D
#define MMS_H_MESSAGE_SIZE	0x0E
#define MMS_H_SUBJECT		0x16
#define MMS_H_TO		0x17
#define MMS_H_TRANSACTION_ID	0x18

#define MMS_CLASS_PERSONAL	0x80
#define MMS_ADDRESS_PRESENT	0x80
#define MMS_INSERT_ADDRESS	0x81
#define MMS_EXPIRY_RELATIVE	0x81

/* WSP header fields and parameters (WAP-230 Tables 38, 39). */
#define WSP_H_CONTENT_LOCATION	0x0E
#define WSP_H_CONTENT_ID	0x40
#define WSP_P_CHARSET		0x01
#define WSP_P_TYPE		0x09	/* of multipart/related */
#define WSP_P_START		0x0A

static int
mms_ascii(const char *s)
{
	for (; *s; s++)
		if ((unsigned char)*s >= 0x80)
			return 0;
	return 1;
}

static void
mms_field(struct wbuf *b, int field)
{
	wbuf_addc(b, 0x80 | field);
}

/*
 * Encoded-string-value (WAP-209 §7.2.9): a Text-string when it is
 * ASCII, else Value-length, Charset UTF-8 and the Text-string.
 */
static void
mms_encoded_string(struct wbuf *b, const char *s)
{
	size_t	n = strlen(s) + 1 + ((unsigned char)s[0] >= 0x80);

	if (mms_ascii(s)) {
		wsp_text(b, s);
		return;
	}
	wsp_value_length(b, 1 + n);
	wsp_short_int(b, WSP_CHARSET_UTF8);
	wsp_text(b, s);
}

/* An optional Encoded-string-value header: nothing when s is NULL. */
static void
mms_encoded_field(struct wbuf *b, int field, const char *s)
{
	if (s == NULL)
		return;
	mms_field(b, field);
	mms_encoded_string(b, s);
}

static size_t
mms_encoded_len(const char *s)
{
	struct wbuf	t;
	size_t		n;

	wbuf_init(&t);
	mms_encoded_string(&t, s);
	n = t.len;
	wbuf_free(&t);
	return n;
}

/* From: Value-length, then the address or the insert-address-token. */
static void
mms_from(struct wbuf *b, const char *from)
{
	mms_field(b, MMS_H_FROM);
	if (from == NULL) {
		wsp_value_length(b, 1);
		wbuf_addc(b, MMS_INSERT_ADDRESS);
		return;
	}
	wsp_value_length(b, 1 + mms_encoded_len(from));
	wbuf_addc(b, MMS_ADDRESS_PRESENT);
	mms_encoded_string(b, from);
}

/* WAP-230 Table 40: the content types we send by number. */
static int
mms_wellknown(const char *type)
{
	static const struct {
		const char	*type;
		int		 code;
	} t[] = {
		{ "text/plain", WSP_CT_TEXT_PLAIN },
		{ "image/gif", WSP_CT_IMAGE_GIF },
		{ "image/jpeg", 0x1E },
		{ "image/png", 0x20 },
		{ "image/vnd.wap.wbmp", 0x21 },
		{ "application/vnd.wap.multipart.mixed",
		    WSP_CT_MULTIPART_MIXED },
		{ "application/vnd.wap.multipart.related",
		    WSP_CT_MULTIPART_RELATED },
	};
	size_t	i;

	for (i = 0; i < sizeof(t) / sizeof(t[0]); i++)
		if (strcasecmp(type, t[i].type) == 0)
			return t[i].code;
	return -1;
}

/* Content-type-value (WAP-230 §8.4.2.24), with a charset if given. */
static void
mms_content_type(struct wbuf *b, const char *type, const char *charset)
{
	struct wbuf	v;
	int		code = mms_wellknown(type);

	if (charset == NULL) {
		if (code >= 0)
			wsp_short_int(b, (unsigned)code);
		else
			wsp_text(b, type);
		return;
	}
	wbuf_init(&v);
	if (code >= 0)
		wsp_short_int(&v, (unsigned)code);
	else
		wsp_text(&v, type);
	wsp_short_int(&v, WSP_P_CHARSET);
	/* Only UTF-8 is ever sent; others would need the MIBenum table. */
	wsp_short_int(&v, WSP_CHARSET_UTF8);
	wsp_value_length(b, v.len);
	wbuf_add(b, v.data, v.len);
	wbuf_free(&v);
}

static int
mms_check(const char *what, const char *s, int need, char *err,
    size_t errlen)
{
	if (s == NULL) {
		if (need)
			err_set(err, errlen, "no %s", what);
		return need ? -1 : 0;
	}
	if (utf8_bad(s, strlen(s)) >= 0)
		return err_set(err, errlen, "%s is not UTF-8", what);
	return 0;
}

static void
mms_start(struct wbuf *b, int type, const char *tid)
{
	mms_field(b, MMS_H_MESSAGE_TYPE);
	wbuf_addc(b, type);
	if (tid) {
		mms_field(b, MMS_H_TRANSACTION_ID);
		wsp_text(b, tid);
	}
	mms_field(b, MMS_H_MMS_VERSION);
	wsp_short_int(b, MMS_VERSION_10);
}

int
mms_notification_ind(const struct mms_notification *n, struct wbuf *out,
    char *err, size_t errlen)
{
	struct wbuf	e;

	if (mms_check("transaction id", n->transaction_id, 1, err,
	    errlen) || mms_check("content location", n->location, 1, err,
	    errlen) || mms_check("from", n->from, 0, err, errlen) ||
	    mms_check("subject", n->subject, 0, err, errlen))
		return -1;
	mms_start(out, MMS_M_NOTIFICATION_IND, n->transaction_id);
	if (n->from)
		mms_from(out, n->from);
	mms_encoded_field(out, MMS_H_SUBJECT, n->subject);
	mms_field(out, MMS_H_MESSAGE_CLASS);
	wbuf_addc(out, MMS_CLASS_PERSONAL);
	mms_field(out, MMS_H_MESSAGE_SIZE);
	wsp_long_int(out, n->size);
	/* Expiry: Value-length, Relative-token, Delta-seconds. */
	wbuf_init(&e);
	wbuf_addc(&e, MMS_EXPIRY_RELATIVE);
	wsp_long_int(&e, n->expiry);
	mms_field(out, MMS_H_EXPIRY);
	wsp_value_length(out, e.len);
	wbuf_add(out, e.data, e.len);
	wbuf_free(&e);
	mms_field(out, MMS_H_CONTENT_LOCATION);
	wsp_text(out, n->location);
	if (wbuf_failed(out))
		return err_set(err, errlen, "out of memory");
	return 0;
}

/* The message's Content-Type header and its multipart body. */
static int
mms_body(const struct mms_message *m, struct wbuf *out, char *err,
    size_t errlen)
{
	const struct mms_part	*p;
	struct wbuf		 v, h;
	size_t			 i;

	if (m->nparts == 0)
		return err_set(err, errlen, "a message needs parts");
	mms_field(out, MMS_H_CONTENT_TYPE);
	if (m->start == NULL)
		wsp_short_int(out, WSP_CT_MULTIPART_MIXED);
	else {
		/* multipart.related; type="application/smil"; start=<...> */
		wbuf_init(&v);
		wsp_short_int(&v, WSP_CT_MULTIPART_RELATED);
		wsp_short_int(&v, WSP_P_TYPE);
		wsp_text(&v, "application/smil");
		wsp_short_int(&v, WSP_P_START);
		wsp_text(&v, m->start);
		wsp_value_length(out, v.len);
		wbuf_add(out, v.data, v.len);
		wbuf_free(&v);
	}
	wsp_uintvar(out, (uint32_t)m->nparts);
	for (i = 0; i < m->nparts; i++) {
		p = &m->parts[i];
		if (p->content_type == NULL || (p->data == NULL && p->len) ||
		    mms_check("Content-ID", p->content_id, 0, err, errlen) ||
		    mms_check("Content-Location", p->location, 0, err,
		    errlen)) {
			err_set(err, errlen, "part %zu is incomplete", i + 1);
			return -1;
		}
		wbuf_init(&h);
		mms_content_type(&h, p->content_type, p->charset);
		if (p->content_id) {
			wsp_short_int(&h, WSP_H_CONTENT_ID);
			wsp_quoted(&h, p->content_id);
		}
		if (p->location) {
			wsp_short_int(&h, WSP_H_CONTENT_LOCATION);
			wsp_text(&h, p->location);
		}
		wsp_uintvar(out, (uint32_t)h.len);
		wsp_uintvar(out, (uint32_t)p->len);
		wbuf_add(out, h.data, h.len);
		if (p->len)
			wbuf_add(out, p->data, p->len);
		wbuf_free(&h);
	}
	return 0;
}

static int
mms_message(int type, const struct mms_message *m, struct wbuf *out,
    char *err, size_t errlen)
{
	if (mms_check("transaction id", m->transaction_id,
	    type == MMS_M_SEND_REQ, err, errlen) ||
	    mms_check("message id", m->message_id, 0, err, errlen) ||
	    mms_check("from", m->from, 0, err, errlen) ||
	    mms_check("to", m->to, type == MMS_M_SEND_REQ, err, errlen) ||
	    mms_check("subject", m->subject, 0, err, errlen) ||
	    mms_check("start", m->start, 0, err, errlen))
		return -1;
	mms_start(out, type, m->transaction_id);
	if (m->message_id) {
		mms_field(out, MMS_H_MESSAGE_ID);
		wsp_text(out, m->message_id);
	}
	mms_field(out, MMS_H_DATE);
	wsp_long_int(out, (uint64_t)(m->date > 0 ? m->date : 0));
	mms_from(out, m->from);
	mms_encoded_field(out, MMS_H_TO, m->to);
	mms_encoded_field(out, MMS_H_SUBJECT, m->subject);
	mms_field(out, MMS_H_MESSAGE_CLASS);
	wbuf_addc(out, MMS_CLASS_PERSONAL);
	if (mms_body(m, out, err, errlen) == -1)
		return -1;
	if (wbuf_failed(out))
		return err_set(err, errlen, "out of memory");
	return 0;
}

int
mms_retrieve_conf(const struct mms_message *m, struct wbuf *out, char *err,
    size_t errlen)
{
	return mms_message(MMS_M_RETRIEVE_CONF, m, out, err, errlen);
}

int
mms_send_req(const struct mms_message *m, struct wbuf *out, char *err,
    size_t errlen)
{
	return mms_message(MMS_M_SEND_REQ, m, out, err, errlen);
}

/* An XML attribute value: no quotes, angle brackets or ampersands. */
static int
mms_smil_name(const char *s)
{
	return s != NULL && *s != '\0' && strpbrk(s, "\"'<>&") == NULL &&
	    utf8_bad(s, strlen(s)) < 0;
}

int
mms_smil(struct wbuf *out, const char *media, int is_video,
    const char *text_src, unsigned dur_ms, unsigned width, unsigned height,
    char *err, size_t errlen)
{
	return mms_smil_audio(out, media, is_video, NULL, text_src, dur_ms,
	    width, height, err, errlen);
}

int
mms_smil_audio(struct wbuf *out, const char *media, int is_video,
    const char *audio_src, const char *text_src, unsigned dur_ms,
    unsigned width, unsigned height, char *err, size_t errlen)
{
	unsigned	th = text_src ? height / 6 : 0;

	if (!mms_smil_name(media) || (text_src && !mms_smil_name(text_src)) ||
	    (audio_src && !mms_smil_name(audio_src)) ||
	    width == 0 || height <= th)
		return err_set(err, errlen, "bad SMIL source name or size");
	wbuf_printf(out, "<smil><head><layout><root-layout width=\"%u\" "
	    "height=\"%u\"/><region id=\"Image\" top=\"0\" left=\"0\" "
	    "width=\"%u\" height=\"%u\" fit=\"meet\"/>", width, height,
	    width, height - th);
	if (text_src)
		wbuf_printf(out, "<region id=\"Text\" top=\"%u\" left=\"0\" "
		    "width=\"%u\" height=\"%u\"/>", height - th, width, th);
	wbuf_printf(out, "</layout></head><body><par dur=\"%ums\">"
	    "<%s src=\"%s\" region=\"Image\"/>", dur_ms,
	    is_video ? "video" : "img", media);
	/* OMA MMS SMIL: an image, a text and an audio in one par. */
	if (audio_src)
		wbuf_printf(out, "<audio src=\"%s\"/>", audio_src);
	if (text_src)
		wbuf_printf(out, "<text src=\"%s\" region=\"Text\"/>",
		    text_src);
	wbuf_addstr(out, "</par></body></smil>");
	if (wbuf_failed(out))
		return err_set(err, errlen, "out of memory");
	return 0;
}
