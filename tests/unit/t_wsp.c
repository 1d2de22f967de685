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
 * Unit tests of core/msg/wsp.c and core/msg/mms.c: the WSP encodings, the SI
 * in WBXML and the push PDU byte for byte, the MMS headers, and the
 * errors. tests/integ/mms_tshark.sh has tshark and libwbxml read them.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gsm.h"
#include "mms.h"
#include "tap.h"
#include "wbuf.h"
#include "wsp.h"

/* b holds the octets in hex (spaces ignored). */
static int
bytes(struct wbuf *b, const char *hex)
{
	char		h[2048];
	unsigned	v;
	size_t		i, n = 0;

	for (i = 0; hex[i] && n < sizeof(h) - 1; i++)
		if (hex[i] != ' ')
			h[n++] = hex[i];
	h[n] = '\0';
	if (b->len != n / 2)
		return 0;
	for (i = 0; i < n / 2; i++) {
		sscanf(h + 2 * i, "%2x", &v);
		if (b->data[i] != v)
			return 0;
	}
	return 1;
}

static void
show(struct wbuf *b)
{
	char	hex[2048];
	size_t	i;

	for (i = 0; i < b->len && i < sizeof(hex) / 2 - 1; i++)
		snprintf(hex + 2 * i, 3, "%02x", b->data[i]);
	tap_diag("got %s", hex);
}

#define CHECK(b, hex, ...) do {						\
	int ok_ = bytes((b), (hex));					\
	tap_ok(ok_, __VA_ARGS__);					\
	if (!ok_)							\
		show(b);						\
	wbuf_free(b);							\
	wbuf_init(b);							\
} while (0)

static void
test_encodings(void)
{
	struct wbuf	b;
	uint32_t	v;
	size_t		used;
	static const uint32_t	vals[] = { 0, 127, 128, 16383, 16384,
	    0x0FFFFFFF, 0xFFFFFFFF };
	uint8_t		o[8];
	int		i, ok;

	wbuf_init(&b);
	wsp_uintvar(&b, 0);
	wsp_uintvar(&b, 127);
	wsp_uintvar(&b, 128);
	wsp_uintvar(&b, 0x3FFF);
	CHECK(&b, "00 7f 8100 ff7f", "uintvar 0, 127, 128, 0x3FFF");
	ok = 1;
	for (i = 0; i < (int)(sizeof(vals) / sizeof(vals[0])); i++) {
		wsp_uintvar(&b, vals[i]);
		ok = ok && wsp_uintvar_decode(b.data, b.len, &v, &used) == 0 &&
		    v == vals[i] && used == b.len;
		wbuf_free(&b);
		wbuf_init(&b);
	}
	tap_ok(ok, "uintvar round trips up to 0xFFFFFFFF");
	memcpy(o, "\x81\x80", 2);
	tap_ok(wsp_uintvar_decode(o, 2, &v, &used) == -1,
	    "a uintvar cut short is refused");
	memcpy(o, "\x90\x80\x80\x80\x00", 5);
	tap_ok(wsp_uintvar_decode(o, 5, &v, &used) == -1,
	    "a uintvar past 32 bits is refused");
	memcpy(o, "\x80\x80\x80\x80\x80\x00", 6);
	tap_ok(wsp_uintvar_decode(o, 6, &v, &used) == -1,
	    "a uintvar of 6 octets is refused");

	wsp_value_length(&b, 30);
	wsp_value_length(&b, 31);
	wsp_value_length(&b, 200);
	CHECK(&b, "1e" "1f1f" "1f8148", "value-length 30, 31, 200");
	wsp_short_int(&b, 0x10);
	wsp_long_int(&b, 0);
	wsp_long_int(&b, 24000);
	wsp_long_int(&b, 1767225600);
	CHECK(&b, "90" "0100" "025dc0" "046955b900",
	    "short-integer, long-integers 0, 24000 and a date");
	wsp_integer(&b, 127);
	wsp_integer(&b, 128);
	CHECK(&b, "ff" "0180", "integer-value: short below 128, else long");
	wsp_text(&b, "ab");
	wsp_text(&b, "\xc3\xa7");
	wsp_quoted(&b, "<smil>");
	CHECK(&b, "616200" "7fc3a700" "223c736d696c3e00",
	    "text-string, quoted for a first octet >= 128, quoted-string");
}

static void
test_si(void)
{
	struct wsp_si		si;
	struct wbuf		b, p;
	static struct gsm_part	parts[8];
	char			err[128];
	uint8_t			big[400];
	size_t			sil;
	int			n;

	wbuf_init(&b);
	wbuf_init(&p);
	memset(&si, 0, sizeof(si));
	si.href = "http://www.lm.example/m/1";
	si.text = "Hi";
	tap_ok(wsp_si_encode(&si, &b, err, sizeof(err)) == 0, "SI encodes");
	wsp_push_encode(&p, 7, WSP_CT_SIC, WSP_APP_WML_UA, b.data, b.len);
	sil = b.len;
	/*
	 * WBXML 1.2, public id 5 (SI 1.0), UTF-8, no string table; <si>,
	 * <indication href="http://www." STR_I si-id STR_I signal-medium>.
	 */
	CHECK(&b, "02056a00" "45" "c6" "0d03" "6c6d2e6578616d706c652f6d2f3100"
	    "1103" "687474703a2f2f7777772e6c6d2e6578616d706c652f6d2f3100"
	    "07" "01" "03486900" "01" "01",
	    "SI bytes: header, tokens 0x45 0xC6, href \"http://www.\" 0x0D, "
	    "si-id, signal-medium, END");
	tap_ok(p.len == 6 + sil && memcmp(p.data, "\x07\x06\x03\xae\xaf\x82",
	    6) == 0, "push PDU: tid, Push, 3 octets of headers: sic, "
	    "X-Wap-Application-Id wml.ua");
	wbuf_free(&p);
	wbuf_init(&p);

	si.href = "ftp://lm.example/x";
	si.si_id = "id1";
	si.created = 1767225600;		/* 2026-01-01T00:00:00Z */
	si.expires = 1767225600 + 86400 * 31 + 3723;
	si.action = WSP_SI_DELETE;
	si.text = "";
	wsp_si_encode(&si, &b, err, sizeof(err));
	CHECK(&b, "02056a00" "45" "c6" "0b03" "6674703a2f2f6c6d2e6578616d706c65"
	    "2f7800" "1103" "69643100" "0ac30420260101" "10c3072026020101"
	    "0203" "09" "01" "01" "01", "other href (0x0B), opaque BCD dates "
	    "without trailing zeros, delete, no text");
	si.href = NULL;
	tap_ok(wsp_si_encode(&si, &b, err, sizeof(err)) == -1 &&
	    strstr(err, "href"), "an SI without href refused");
	si.href = "http://x/";
	si.text = "\xff";
	tap_ok(wsp_si_encode(&si, &b, err, sizeof(err)) == -1,
	    "an SI text that is not UTF-8 refused");
	si.text = "ok";
	si.action = (enum wsp_si_action)9;
	tap_ok(wsp_si_encode(&si, &b, err, sizeof(err)) == -1,
	    "a bad action refused");
	wbuf_free(&b);

	memset(big, 0x55, sizeof(big));
	n = wsp_push_sms(big, 133, 5, parts, 8, err, sizeof(err));
	tap_ok(n == 1 && parts[0].udh_len == 7 && memcmp(parts[0].udh,
	    "\x06\x05\x04\x0b\x84\x23\xf0", 7) == 0 &&
	    parts[0].data_len == 133, "133 octets: one SMS, ports 2948/9200");
	n = wsp_push_sms(big, 300, 5, parts, 8, err, sizeof(err));
	tap_ok(n == 3 && parts[2].udh_len == 12 && parts[0].data_len == 128 &&
	    memcmp(parts[2].udh, "\x0b\x05\x04\x0b\x84\x23\xf0\x00\x03\x05"
	    "\x03\x03", 12) == 0, "300 octets: 3 SMS, ports then 00 03 05 03 "
	    "0i");
}

static void
test_mms(void)
{
	struct mms_notification	n;
	struct mms_message	m;
	struct mms_part		part;
	struct wbuf		b;
	char			err[128];

	wbuf_init(&b);
	memset(&n, 0, sizeof(n));
	n.transaction_id = "t1";
	n.size = 300;
	n.expiry = 3600;
	n.location = "http://x/m";
	tap_ok(mms_notification_ind(&n, &b, err, sizeof(err)) == 0,
	    "m-notification-ind encodes");
	CHECK(&b, "8c82" "987431 00" "8d90" "8a80" "8e02012c"
	    "8804 81020e10" "83687474703a2f2f782f6d00",
	    "type, tid, version 1.0, class, size, relative expiry, location");
	n.from = "+44/TYPE=PLMN";
	n.subject = "\xc3\xa7";
	mms_notification_ind(&n, &b, err, sizeof(err));
	tap_ok(b.len > 20 && memcmp(b.data + 8, "\x89\x0f\x80" "+44/TYPE=PLMN",
	    16) == 0 && memcmp(b.data + 25, "\x96\x05\xea\x7f\xc3\xa7\x00",
	    7) == 0, "From with address-present; UTF-8 Subject with charset "
	    "106, quoted");
	wbuf_free(&b);
	wbuf_init(&b);
	n.location = NULL;
	tap_ok(mms_notification_ind(&n, &b, err, sizeof(err)) == -1 &&
	    strstr(err, "content location"), "no Content-Location refused");

	memset(&part, 0, sizeof(part));
	part.content_type = "text/plain";
	part.charset = "utf-8";
	part.data = (const uint8_t *)"hi";
	part.len = 2;
	memset(&m, 0, sizeof(m));
	m.transaction_id = "s";
	m.date = 1;
	m.to = "+4/TYPE=PLMN";
	m.parts = &part;
	m.nparts = 1;
	tap_ok(mms_send_req(&m, &b, err, sizeof(err)) == 0, "m-send-req");
	CHECK(&b, "8c80" "987300" "8d90" "85 0101" "89 0181"
	    "97 2b342f545950453d504c4d4e00" "8a80" "84a3"
	    "01" "04" "02" "038381ea" "6869",
	    "m-send-req: date, insert-address From, To, multipart.mixed, "
	    "one text/plain;charset=utf-8 part");
	m.to = NULL;
	tap_ok(mms_send_req(&m, &b, err, sizeof(err)) == -1 &&
	    strstr(err, "no to"), "m-send-req without To refused");
	m.to = "+4/TYPE=PLMN";
	m.nparts = 0;
	tap_ok(mms_retrieve_conf(&m, &b, err, sizeof(err)) == -1 &&
	    strstr(err, "parts"), "a message without parts refused");
	wbuf_free(&b);
	wbuf_init(&b);

	/* The buffer holds bytes, not a string: end it before strstr. */
	tap_ok(mms_smil(&b, "face.gif", 0, "t.txt", 5000, 176, 144, err,
	    sizeof(err)) == 0 && (wbuf_addc(&b, 0), !wbuf_failed(&b)) &&
	    strstr((char *)b.data, "<img src=\"face.gif\""
	    " region=\"Image\"/><text src=\"t.txt\" region=\"Text\"/>") &&
	    strstr((char *)b.data, "<par dur=\"5000ms\">"),
	    "SMIL: an img and a text for 5 s");
	wbuf_free(&b);
	wbuf_init(&b);
	tap_ok(mms_smil(&b, "a\"b", 0, NULL, 1, 1, 1, err, sizeof(err)) ==
	    -1, "SMIL refuses a source name with a quote");
	wbuf_free(&b);
	wbuf_init(&b);
	tap_ok(mms_smil_audio(&b, "face.gif", 0, "face.amr", "t.txt", 5000,
	    176, 144, err, sizeof(err)) == 0 && (wbuf_addc(&b, 0),
	    !wbuf_failed(&b)) && strstr((char *)b.data, "<img src=\"face.gif\""
	    " region=\"Image\"/><audio src=\"face.amr\"/><text src=\"t.txt\"")
	    != NULL, "SMIL: a GIF slide plays its AMR with the picture");
	wbuf_free(&b);
	wbuf_init(&b);
	tap_ok(mms_smil_audio(&b, "face.gif", 0, "a<b", NULL, 1, 1, 1, err,
	    sizeof(err)) == -1, "SMIL refuses a bad audio source name");
	wbuf_free(&b);
}

int
main(void)
{
	test_encodings();
	test_si();
	test_mms();
	return tap_done();
}
