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
 * Unit tests of gateway/smpp.c's I/O-free parts: the -S URL, E.164
 * from TON/NPI, MO decoding, the duplicate key and receipts. The
 * session itself is tested against npm smpp (tests/integ/smpp_npm.sh).
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "smpp.h"
#include "tap.h"

static void
url_bad(const char *url, const char *want)
{
	struct smpp_conf	c;
	char			err[256] = "";
	int			rv;

	smpp_conf_defaults(&c);
	rv = smpp_url_parse(&c, url, err, sizeof(err));
	tap_refuses(1, rv, err, want, url);
}

static void
test_url(void)
{
	struct smpp_conf	c;
	char			err[256] = "";
	int			rv;

	smpp_conf_defaults(&c);
	rv = smpp_url_parse(&c, "smpp://lm:s%40cret@smsc.example.net:2776"
	    "?source=1234&system_type=VMA&bind=txrx&tps=50", err,
	    sizeof(err));
	tap_ok(rv == 0, "the issue's URL parses (%s)", err);
	TAP_STREQ(c.system_id, "lm", "system_id");
	TAP_STREQ(c.password, "s@cret", "password %-decoded");
	TAP_STREQ(c.host, "smsc.example.net", "host");
	tap_ok(c.port == 2776 && c.bind == SMPP_BIND_TXRX && c.tps == 50,
	    "port, bind=txrx, tps");
	TAP_STREQ(c.system_type, "VMA", "system_type");
	tap_ok(strcmp(c.source, "1234") == 0 &&
	    c.source_ton == SMPP_TON_NETWORK && c.source_npi == 0,
	    "a short code is TON 3 NPI 0");
	tap_ok(c.window == SMPP_WINDOW_DEFAULT && c.enquire_ms == 30000,
	    "defaults kept: window 10, enquire_link 30 s");

	smpp_conf_defaults(&c);
	rv = smpp_url_parse(&c, "SMPP://id:@[::1]?source=%2B447700900000"
	    "&window=20&country=44&address_range=%5E44", err, sizeof(err));
	tap_ok(rv == 0 && strcmp(c.host, "::1") == 0 && c.port == 2775 &&
	    c.password[0] == '\0' && c.window == 20 &&
	    strcmp(c.country_code, "44") == 0 &&
	    strcmp(c.address_range, "^44") == 0 && c.bind == SMPP_BIND_TRX,
	    "[::1], default port, empty password, extensions (%s)", err);
	tap_ok(strcmp(c.source, "447700900000") == 0 &&
	    c.source_ton == SMPP_TON_INTERNATIONAL && c.source_npi == 1,
	    "+E.164 source is TON 1 NPI 1");
	smpp_conf_defaults(&c);
	rv = smpp_url_parse(&c, "smpp://id:pw@127.0.0.1:1/?source=LiveMail",
	    err, sizeof(err));
	tap_ok(rv == 0 && c.source_ton == SMPP_TON_ALPHANUMERIC,
	    "alphanumeric source is TON 5");

	url_bad("http://id:pw@h:1?source=1", "not an smpp://");
	url_bad("smpp://h:1?source=1", "no SYSTEM_ID:PASSWORD@");
	url_bad("smpp://idonly@h:1?source=1", "no SYSTEM_ID:PASSWORD@");
	url_bad("smpp://:pw@h:1?source=1", "system_id must be");
	url_bad("smpp://0123456789abcdef:pw@h?source=1", "system_id must be");
	url_bad("smpp://id:123456789@h?source=1", "password over 8");
	url_bad("smpp://id:p%4@h?source=1", "password");
	url_bad("smpp://id:p%00@h?source=1", "password");
	url_bad("smpp://id:pw@?source=1", "no host");
	url_bad("smpp://id:pw@h:0?source=1", "bad port");
	url_bad("smpp://id:pw@h:65536?source=1", "bad port");
	url_bad("smpp://id:pw@h:x?source=1", "bad port");
	url_bad("smpp://id:pw@h:?source=1", "bad port");
	url_bad("smpp://id:pw@[::1?source=1", "no ]");
	url_bad("smpp://id:pw@h h?source=1", "bad host");
	url_bad("smpp://id:pw@h", "no ?source=SHORTCODE");
	url_bad("smpp://id:pw@h/path?source=1", "a path is not allowed");
	url_bad("smpp://id:pw@h?tps=5", "no source=SHORTCODE");
	url_bad("smpp://id:pw@h?source=", "source must be");
	url_bad("smpp://id:pw@h?source=123456789012345678901",
	    "source must be");
	url_bad("smpp://id:pw@h?source=1&source=2", "source given twice");
	url_bad("smpp://id:pw@h?source=1&bind=rx", "bind must be");
	url_bad("smpp://id:pw@h?source=1&tps=-1", "tps must be");
	url_bad("smpp://id:pw@h?source=1&tps=1x", "tps must be");
	url_bad("smpp://id:pw@h?source=1&window=0", "window must be");
	url_bad("smpp://id:pw@h?source=1&window=257", "window must be");
	url_bad("smpp://id:pw@h?source=1&country=044", "country must be");
	url_bad("smpp://id:pw@h?source=1&colour=red", "unknown parameter");
	url_bad("smpp://id:pw@h?source=1&novalue", "bad parameter");
	url_bad("smpp://id:pw@h?source=1&system_type=1234567890123",
	    "system_type over 12");
}

static void
e164(const char *addr, int ton, int npi, const char *cc, const char *want,
    int wantrv)
{
	char	out[SMPP_ADDR_MAX];
	int	rv;

	rv = smpp_addr_e164(addr, ton, npi, cc, out, sizeof(out));
	tap_ok(rv == wantrv && strcmp(out, want) == 0, "%s TON %d NPI %d cc "
	    "%s -> %s", addr, ton, npi, cc, want);
	if (rv != wantrv || strcmp(out, want) != 0)
		tap_diag("got %d \"%s\"", rv, out);
}

static void
test_e164(void)
{
	char	out[8];

	e164("447700900123", 1, 1, "", "+447700900123", 1);
	e164("+447700900123", 1, 1, "", "+447700900123", 1);
	e164("00447700900123", 1, 1, "", "+447700900123", 1);
	e164("07700900123", 2, 1, "44", "+447700900123", 1);
	e164("7700900123", 2, 1, "44", "+447700900123", 1);
	e164("07700900123", 0, 1, "44", "+447700900123", 1);
	e164("07700900123", 0, 0, "", "07700900123", 0);
	e164("07700900123", 2, 1, "", "07700900123", 0);
	e164("+33612345678", 0, 1, "44", "+33612345678", 1);
	e164("0033612345678", 0, 0, "44", "+33612345678", 1);
	e164("33612345678", 0, 1, "44", "+33612345678", 1);
	e164("1234", 0, 1, "44", "1234", 0);
	e164("1234", 3, 0, "44", "1234", 0);
	e164("LiveMail", 5, 0, "44", "LiveMail", 0);
	e164("447700900123", 1, 9, "", "447700900123", 0);
	e164("12", 1, 1, "", "12", 0);
	e164("4477009001231234", 1, 1, "", "4477009001231234", 0);
	e164("44770090012x", 1, 1, "", "44770090012x", 0);
	tap_ok(smpp_addr_e164("447700900123", 1, 1, "", out, sizeof(out))
	    == -1, "-1 when the output is too small");
}

static void
sm(struct smpp_pdu *p, uint8_t dc, const void *b, size_t n)
{
	smpp_pdu_init(p, SMPP_DELIVER_SM, 5);
	p->source_addr_ton = 1;
	p->source_addr_npi = 1;
	strcpy(p->source_addr, "447700900123");
	strcpy(p->destination_addr, "1234");
	p->data_coding = dc;
	p->sm_length = (uint8_t)n;
	memcpy(p->short_message, b, n);
}

static void
test_mo(void)
{
	static struct smpp_mo	mo, mo2;
	struct smpp_pdu		p;
	char			err[256] = "";
	static const uint8_t	gsm[] = { 'L', 'I', 'S', 'T', ' ', 0x1B, 0x65,
				    0x10 };
	static const uint8_t	ucs2[] = { 0x05, 0x00, 0x03, 0x2a, 0x02,
				    0x01, 0x00, 'h', 0xd8, 0x3d, 0xde, 0x00 };

	sm(&p, 0, gsm, sizeof(gsm));
	tap_ok(smpp_mo_decode(&p, "44", &mo, err, sizeof(err)) == 0 &&
	    strcmp(mo.from, "+447700900123") == 0 &&
	    strcmp(mo.to, "1234") == 0 && mo.parts == 1,
	    "MO from E.164, to the short code");
	TAP_STREQ(mo.text, "LIST \xe2\x82\xac\xce\x94", "GSM 7-bit text with "
	    "€ and Δ");
	tap_ok(mo.text_len == 10 && !mo.binary && !mo.udh.concat &&
	    strlen(mo.key) == SMPP_KEY_LEN, "length, no UDH, a 16-digit key");

	sm(&p, SMPP_DC_UCS2, ucs2, sizeof(ucs2));
	p.esm_class = SMPP_ESM_UDHI;
	tap_ok(smpp_mo_decode(&p, "44", &mo, err, sizeof(err)) == 0 &&
	    mo.udh.concat && mo.udh.ref == 0x2a && mo.udh.total == 2 &&
	    mo.udh.seq == 1 && mo.data_len == 6, "UCS-2 with a UDH");
	TAP_STREQ(mo.text, "h\xf0\x9f\x98\x80", "UCS-2 text after the UDH");
	p.short_message[0] = 0x20;
	tap_ok(smpp_mo_decode(&p, "44", &mo, err, sizeof(err)) == -1 &&
	    strstr(err, "user data header"), "a UDH past the data refused");

	sm(&p, SMPP_DC_LATIN1, "caf\xe9", 4);
	smpp_mo_decode(&p, "", &mo, err, sizeof(err));
	TAP_STREQ(mo.text, "caf\xc3\xa9", "Latin-1 (data_coding 3)");
	sm(&p, 0xF4, "\x01\x02", 2);
	smpp_mo_decode(&p, "", &mo, err, sizeof(err));
	tap_ok(mo.binary && mo.text[0] == '\0' && mo.data_len == 2,
	    "data_coding 0xF4 is 8-bit data");
	sm(&p, 0x18, "\x00\x41", 2);
	smpp_mo_decode(&p, "", &mo, err, sizeof(err));
	TAP_STREQ(mo.text, "A", "data_coding 0x18 is UCS-2 (TS 23.038 §4)");

	sm(&p, 0, "", 0);
	p.message_payload = (const uint8_t *)"HELP me";
	p.message_payload_len = 7;
	SMPP_TLV_SET(&p, message_payload);
	p.sar_msg_ref_num = 7;
	p.sar_total_segments = 3;
	p.sar_segment_seqnum = 2;
	SMPP_TLV_SET(&p, sar_msg_ref_num);
	SMPP_TLV_SET(&p, sar_total_segments);
	SMPP_TLV_SET(&p, sar_segment_seqnum);
	tap_ok(smpp_mo_decode(&p, "", &mo, err, sizeof(err)) == 0 &&
	    strcmp(mo.text, "HELP me") == 0 && mo.udh.concat &&
	    mo.udh.ref == 7 && mo.udh.total == 3 && mo.udh.seq == 2,
	    "message_payload and sar_* TLVs");
	p.sar_segment_seqnum = 4;
	tap_ok(smpp_mo_decode(&p, "", &mo, err, sizeof(err)) == -1,
	    "sar segment 4 of 3 refused");

	/* The duplicate key: the same deliver_sm, the same key. */
	sm(&p, 0, gsm, sizeof(gsm));
	smpp_mo_decode(&p, "44", &mo, err, sizeof(err));
	p.sequence_number = 99;		/* a redelivery has a new one */
	smpp_mo_decode(&p, "44", &mo2, err, sizeof(err));
	TAP_STREQ(mo2.key, mo.key, "a redelivered MO has the same key");
	p.source_addr_ton = 2;		/* national: the same E.164 */
	strcpy(p.source_addr, "07700900123");
	smpp_mo_decode(&p, "44", &mo2, err, sizeof(err));
	TAP_STREQ(mo2.key, mo.key, "... also when the SMSC writes the "
	    "number nationally");
	p.short_message[0] = 'l';
	smpp_mo_decode(&p, "44", &mo2, err, sizeof(err));
	tap_ok(strcmp(mo2.key, mo.key) != 0, "another text, another key");
	sm(&p, 0, gsm, sizeof(gsm));
	p.user_message_reference = 1;
	SMPP_TLV_SET(&p, user_message_reference);
	smpp_mo_decode(&p, "44", &mo2, err, sizeof(err));
	tap_ok(strcmp(mo2.key, mo.key) != 0,
	    "another user_message_reference, another key");
}

static void
test_receipt(void)
{
	struct smpp_receipt	r;
	struct smpp_pdu		p;
	const char		*t = "id:hm000001 sub:001 dlvrd:001 submit "
				    "date:2601011200 done date:2601011201 "
				    "stat:DELIVRD err:000 text:Hello there";

	sm(&p, 0, t, strlen(t));
	tap_ok(smpp_receipt_parse(&p, &r) == 0, "esm_class 0: not a receipt");
	p.esm_class = SMPP_ESM_RECEIPT;
	tap_ok(smpp_receipt_parse(&p, &r) == 1, "esm_class 4: a receipt");
	TAP_STREQ(r.message_id, "hm000001", "id from the text");
	TAP_STREQ(r.stat, "DELIVRD", "stat");
	TAP_STREQ(r.err, "000", "err");
	TAP_STREQ(r.submit_date, "2601011200", "submit date");
	TAP_STREQ(r.done_date, "2601011201", "done date");
	tap_ok(r.state == SMPP_STATE_DELIVERED && r.final,
	    "DELIVRD is state 2, final");
	strcpy(p.receipted_message_id, "0A1B");
	SMPP_TLV_SET(&p, receipted_message_id);
	p.message_state = SMPP_STATE_UNDELIVERABLE;
	SMPP_TLV_SET(&p, message_state);
	tap_ok(smpp_receipt_parse(&p, &r) == 1 &&
	    strcmp(r.message_id, "0A1B") == 0 &&
	    r.state == SMPP_STATE_UNDELIVERABLE,
	    "TLVs win over the text");
	t = "ID:x9 SUB:001 DLVRD:000 SUBMIT DATE:2601011200 DONE "
	    "DATE:2601011201 STAT:UNDELIV ERR:012 TEXT:";
	sm(&p, 0, t, strlen(t));
	p.esm_class = SMPP_ESM_RECEIPT;
	tap_ok(smpp_receipt_parse(&p, &r) == 1 &&
	    strcmp(r.message_id, "x9") == 0 &&
	    r.state == SMPP_STATE_UNDELIVERABLE && strcmp(r.err, "012") == 0,
	    "upper-case keys");
	t = "id:7 stat:ENROUTE";
	sm(&p, 0, t, strlen(t));
	p.esm_class = SMPP_ESM_INTERMEDIATE;
	tap_ok(smpp_receipt_parse(&p, &r) == 1 && !r.final &&
	    r.state == SMPP_STATE_ENROUTE, "an intermediate notification is "
	    "not final");
	t = "sub:001 stat:DELIVRD";
	sm(&p, 0, t, strlen(t));
	p.esm_class = SMPP_ESM_RECEIPT;
	tap_ok(smpp_receipt_parse(&p, &r) == -1, "no id: -1");
	t = "xid:1 stat:DELIVRD";
	sm(&p, 0, t, strlen(t));
	p.esm_class = SMPP_ESM_RECEIPT;
	tap_ok(smpp_receipt_parse(&p, &r) == -1, "xid: is not id:");
}

int
main(void)
{
	test_url();
	test_e164();
	test_mo();
	test_receipt();
	return tap_done();
}
