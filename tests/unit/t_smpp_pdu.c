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
 * Unit tests of gateway/smpp_pdu.c: every PDU round trip, bytes made by
 * the npm smpp package 0.5.1 (the test SMSC), and every bad input.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "smpp_pdu.h"
#include "tap.h"

static uint8_t	buf[SMPP_PDU_MAX + 64];

/*
 * A submit_sm or deliver_sm body up to sm_length: SM_HEAD is service
 * type to destination_addr, SM_TAIL esm_class to sm_default_msg_id.
 */
#define SM_HEAD	"00" "0000" "3100" "0000" "3100"
#define SM_TAIL	"000000" "00" "00" "00000000"

static size_t
unhex(const char *h, uint8_t *out)
{
	size_t	n = 0;
	unsigned v;

	while (h[0] && h[1]) {
		sscanf(h, "%2x", &v);
		out[n++] = (uint8_t)v;
		h += 2;
	}
	return n;
}

static void
put32(uint8_t *b, uint32_t v)
{
	b[0] = (uint8_t)(v >> 24);
	b[1] = (uint8_t)(v >> 16);
	b[2] = (uint8_t)(v >> 8);
	b[3] = (uint8_t)v;
}

/* Pack p, unpack the bytes, pack again: the same bytes, status ROK. */
static void
roundtrip(const struct smpp_pdu *p, const char *name)
{
	static uint8_t	a[SMPP_PDU_MAX], b[SMPP_PDU_MAX];
	struct smpp_pdu	q;
	char		err[256] = "";
	size_t		na = 0, nb = 0;
	uint32_t	st;
	int		ok;

	ok = smpp_pdu_pack(p, a, sizeof(a), &na, err, sizeof(err)) == 0;
	st = smpp_pdu_unpack(&q, a, na, err, sizeof(err));
	ok = ok && st == SMPP_ESME_ROK &&
	    smpp_pdu_pack(&q, b, sizeof(b), &nb, err, sizeof(err)) == 0 &&
	    na == nb && memcmp(a, b, na) == 0 &&
	    q.command_id == p->command_id &&
	    q.sequence_number == p->sequence_number &&
	    q.tlv_present == p->tlv_present;
	tap_ok(ok, "round trip %s (%zu octets)", name, na);
	if (!ok)
		tap_diag("status %s err \"%s\"", smpp_pdu_status_name(st),
		    err);
}

/* Unpack the bytes; expect status want and err containing why. */
static void
bad_bytes(size_t n, uint32_t want, const char *why, const char *name)
{
	struct smpp_pdu	p;
	char		err[256] = "";
	uint32_t	st;

	st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(st == want && strstr(err, why) != NULL, "%s: %s", name,
	    smpp_pdu_status_name(want));
	if (st != want || strstr(err, why) == NULL)
		tap_diag("got %s \"%s\", want %s \"%s\"",
		    smpp_pdu_status_name(st), err, smpp_pdu_status_name(want),
		    why);
}

/* The raw octets in hex, command_length as written. */
static void
bad(const char *hex, uint32_t want, const char *why, const char *name)
{
	bad_bytes(unhex(hex, buf), want, why, name);
}

/* A header for id and the body in hex, with a true command_length. */
static size_t
mk(uint32_t id, const char *body)
{
	size_t	n = unhex(body, buf + SMPP_HEADER_LEN) + SMPP_HEADER_LEN;

	put32(buf, (uint32_t)n);
	put32(buf + 4, id);
	put32(buf + 8, 0);
	put32(buf + 12, 1);
	return n;
}

static void
bad_body(uint32_t id, const char *body, uint32_t want, const char *why,
    const char *name)
{
	bad_bytes(mk(id, body), want, why, name);
}

static void
fill_sm(struct smpp_pdu *p, uint32_t id, uint32_t seq)
{
	smpp_pdu_init(p, id, seq);
	strcpy(p->service_type, "WAP");
	p->source_addr_ton = SMPP_TON_NETWORK;
	strcpy(p->source_addr, "1234");
	p->dest_addr_ton = SMPP_TON_INTERNATIONAL;
	p->dest_addr_npi = SMPP_NPI_E164;
	strcpy(p->destination_addr, "447700900123");
	p->esm_class = SMPP_ESM_UDHI;
	p->priority_flag = 1;
	strcpy(p->validity_period, "000001000000000R");
	p->registered_delivery = 1;
	p->data_coding = SMPP_DC_UCS2;
	p->sm_length = 254;
	memset(p->short_message, 0xA5, 254);
}

static void
test_roundtrips(void)
{
	static const uint32_t	 plain[] = {
		SMPP_GENERIC_NACK, SMPP_UNBIND, SMPP_UNBIND_RESP,
		SMPP_ENQUIRE_LINK, SMPP_ENQUIRE_LINK_RESP
	};
	static const uint32_t	 binds[] = {
		SMPP_BIND_RECEIVER, SMPP_BIND_TRANSMITTER,
		SMPP_BIND_TRANSCEIVER
	};
	static const uint8_t	 payload[300] = { 1, 2, 3 };
	struct smpp_pdu		 p;
	size_t			 i;

	for (i = 0; i < sizeof(plain) / sizeof(plain[0]); i++) {
		smpp_pdu_init(&p, plain[i], 100 + (uint32_t)i);
		roundtrip(&p, smpp_pdu_name(plain[i]));
	}
	for (i = 0; i < sizeof(binds) / sizeof(binds[0]); i++) {
		smpp_pdu_init(&p, binds[i], 1);
		strcpy(p.system_id, "livemail_esme_1");	/* 15, the most */
		strcpy(p.password, "12345678");
		strcpy(p.system_type, "VMA");
		p.addr_ton = 1;
		p.addr_npi = 1;
		strcpy(p.address_range, "^44");
		roundtrip(&p, smpp_pdu_name(binds[i]));
		tap_ok(p.interface_version == SMPP_VERSION,
		    "%s gets interface_version 0x34", smpp_pdu_name(binds[i]));
		smpp_pdu_init(&p, binds[i] | SMPP_RESP_BIT, 1);
		strcpy(p.system_id, "SMSC");
		p.sc_interface_version = 0x34;
		SMPP_TLV_SET(&p, sc_interface_version);
		roundtrip(&p, smpp_pdu_name(binds[i] | SMPP_RESP_BIT));
	}
	smpp_pdu_init(&p, SMPP_OUTBIND, 3);
	strcpy(p.system_id, "smsc");
	strcpy(p.password, "pw");
	roundtrip(&p, "outbind");

	fill_sm(&p, SMPP_SUBMIT_SM, 7);
	roundtrip(&p, "submit_sm with 254 octets");
	fill_sm(&p, SMPP_DELIVER_SM, 8);
	p.validity_period[0] = '\0';
	p.esm_class = SMPP_ESM_RECEIPT;
	strcpy(p.receipted_message_id, "0123456789abcdef");
	SMPP_TLV_SET(&p, receipted_message_id);
	p.message_state = 2;
	SMPP_TLV_SET(&p, message_state);
	memcpy(p.network_error_code, "\x03\x00\x01", 3);
	p.network_error_code_len = 3;
	SMPP_TLV_SET(&p, network_error_code);
	roundtrip(&p, "deliver_sm receipt with TLVs");

	fill_sm(&p, SMPP_SUBMIT_SM, 9);
	p.sm_length = 0;
	p.message_payload = payload;
	p.message_payload_len = sizeof(payload);
	SMPP_TLV_SET(&p, message_payload);
	p.sar_msg_ref_num = 0xBEEF;
	SMPP_TLV_SET(&p, sar_msg_ref_num);
	p.qos_time_to_live = 0x01020304;
	SMPP_TLV_SET(&p, qos_time_to_live);
	SMPP_TLV_SET(&p, alert_on_message_delivery);
	roundtrip(&p, "submit_sm with message_payload, INT2, INT4, flag");

	smpp_pdu_init(&p, SMPP_SUBMIT_SM_RESP, 7);
	strcpy(p.message_id, "hm000001");
	roundtrip(&p, "submit_sm_resp");
	smpp_pdu_init(&p, SMPP_DELIVER_SM_RESP, 8);
	roundtrip(&p, "deliver_sm_resp");
	smpp_pdu_init(&p, SMPP_DATA_SM_RESP, 8);
	strcpy(p.message_id, "x");
	p.delivery_failure_reason = 1;
	SMPP_TLV_SET(&p, delivery_failure_reason);
	roundtrip(&p, "data_sm_resp");

	smpp_pdu_init(&p, SMPP_DATA_SM, 10);
	memset(p.source_addr, '1', 64);		/* 65 in data_sm */
	memset(p.destination_addr, '2', 64);
	p.data_coding = SMPP_DC_BINARY;
	p.destination_port = 2948;
	SMPP_TLV_SET(&p, destination_port);
	roundtrip(&p, "data_sm with 64-digit addresses");
	smpp_pdu_init(&p, SMPP_ALERT_NOTIFICATION, 11);
	strcpy(p.source_addr, "447700900123");
	strcpy(p.esme_addr, "1234");
	p.ms_availability_status = 0;
	SMPP_TLV_SET(&p, ms_availability_status);
	roundtrip(&p, "alert_notification");
}

/* Bytes from npm smpp 0.5.1 (tests/integ/smsc.mjs's peer). */
static void
test_npm_bytes(void)
{
	struct smpp_pdu	p;
	char		err[256] = "", dump[1024];
	uint8_t		out[512];
	size_t		n, m;
	uint32_t	st;
	struct {
		const char	*name, *hex;
	} same[] = {
		{ "bind_transceiver", "0000001f00000009000000000000000"
		    "16c6d00736563726574000034000000" },
		{ "bind_transceiver_resp", "0000001a8000000900000000000000"
		    "01736d7363000210000134" },
		{ "submit_sm", "000000360000000400000000000000070003003132"
		    "3334000101343437373030393030313233000000000000010000"
		    "000548656c6c6f" },
		{ "submit_sm_resp", "000000198000000400000000000000076"
		    "86d30303030303100" },
		{ "throttled submit_sm_resp", "000000108000000400000058"
		    "00000008" },
		{ "enquire_link", "00000010000000150000000000000005" },
		{ "generic_nack", "00000010800000000000000300000006" },
		{ "deliver_sm_resp", "00000011800000050000000000000003"
		    "00" },
	};
	size_t		i;

	for (i = 0; i < sizeof(same) / sizeof(same[0]); i++) {
		n = unhex(same[i].hex, buf);
		st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
		tap_ok(st == SMPP_ESME_ROK &&
		    smpp_pdu_pack(&p, out, sizeof(out), &m, err,
		    sizeof(err)) == 0 && m == n && memcmp(out, buf, n) == 0,
		    "npm %s: unpacked and packed to the same bytes",
		    same[i].name);
	}
	n = unhex(same[2].hex, buf);
	smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(p.source_addr_ton == 3 && strcmp(p.source_addr, "1234") == 0 &&
	    strcmp(p.destination_addr, "447700900123") == 0 &&
	    p.registered_delivery == 1 && p.sm_length == 5 &&
	    memcmp(p.short_message, "Hello", 5) == 0, "npm submit_sm fields");
	n = unhex(same[4].hex, buf);
	smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(p.command_status == SMPP_ESME_RTHROTTLED &&
	    p.message_id[0] == '\0', "a failed response may have no body");

	n = unhex("000000ac0000000500000000000000030001013434373730303930"
	    "3031323300030031323334000400000000000000006969643a686d303030"
	    "303031207375623a30303120646c7672643a303031207375626d69742064"
	    "6174653a3236303130313132303020646f6e6520646174653a3236303130"
	    "313132303120737461743a44454c49565244206572723a30303020746578"
	    "743a48656c6c6f001e0009686d303030303031000427000102", buf);
	st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(st == SMPP_ESME_ROK && p.esm_class == SMPP_ESM_RECEIPT &&
	    SMPP_TLV_HAS(&p, receipted_message_id) &&
	    strcmp(p.receipted_message_id, "hm000001") == 0 &&
	    SMPP_TLV_HAS(&p, message_state) && p.message_state == 2 &&
	    p.sm_length == 105, "npm receipt: esm_class 4 and two TLVs");
	tap_ok(smpp_pdu_pack(&p, out, sizeof(out), &m, err,
	    sizeof(err)) == 0 && m == n && memcmp(out, buf, n) == 0,
	    "npm receipt packs to the same bytes");

	n = unhex("000000490000000400000000000000090000003132333400000034"
	    "3437373030393030313233000000000000000008000004240004004800"
	    "69020c00021234020e000102020f000101", buf);
	st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(st == SMPP_ESME_ROK && p.message_payload_len == 4 &&
	    p.message_payload == buf + 0x35 &&
	    memcmp(p.message_payload, "\x00\x48\x00\x69", 4) == 0 &&
	    p.sar_msg_ref_num == 0x1234 && p.sar_total_segments == 2 &&
	    p.sar_segment_seqnum == 1, "npm message_payload and sar_* TLVs");
	smpp_pdu_dump(&p, dump, sizeof(dump));
	tap_ok(strstr(dump, "submit_sm seq=9 status=ESME_ROK") == dump &&
	    strstr(dump, " destination_addr=\"447700900123\"") != NULL &&
	    strstr(dump, " sar_msg_ref_num=4660") != NULL &&
	    strstr(dump, " message_payload=hex:00480069") != NULL,
	    "dump: %s", dump);
}

static void
test_bad(void)
{
	bad("0000001000000015000000", SMPP_ESME_RINVCMDLEN,
	    "fewer than a header", "11 octets");
	bad("000000108000000400000000000000", SMPP_ESME_RINVCMDLEN,
	    "fewer than a header", "15 octets");
	bad("00000020000000150000000000000005", SMPP_ESME_RINVCMDLEN,
	    "command_length 32", "command_length over the octets");
	bad("0000000f000000150000000000000005", SMPP_ESME_RINVCMDLEN,
	    "command_length 15", "command_length under the octets");
	bad_body(SMPP_ENQUIRE_LINK, "00", SMPP_ESME_RINVCMDLEN,
	    "after the body", "enquire_link with a body octet");
	bad_body(0x00000099, "", SMPP_ESME_RINVCMDID, "0x00000099",
	    "unknown command_id");
	bad_body(0x80000099, "", SMPP_ESME_RINVCMDID, "0x80000099",
	    "unknown response id");
	bad_body(SMPP_BIND_TRANSCEIVER_RESP, "7300021000",
	    SMPP_ESME_RINVOPTPARSTREAM,
	    "3 octets left, too few for a TLV", "truncated TLV header");
	bad_body(SMPP_BIND_TRANSCEIVER_RESP, "730002100002" "34",
	    SMPP_ESME_RINVOPTPARSTREAM, "TLV 0x0210 of 2 octets, 1 left",
	    "truncated TLV value");
	bad_body(SMPP_BIND_TRANSCEIVER_RESP, "730002100002" "3434",
	    SMPP_ESME_RINVPARLEN, "sc_interface_version of 2 octets",
	    "TLV longer than its type");
	bad_body(SMPP_BIND_TRANSCEIVER_RESP, "7300" "04230002aabb",
	    SMPP_ESME_RINVPARLEN, "network_error_code of 2 octets",
	    "network_error_code shorter than 3");
	bad_body(SMPP_BIND_TRANSCEIVER_RESP, "7300" "130c000100",
	    SMPP_ESME_RINVPARLEN, "alert_on_message_delivery of 1",
	    "a flag TLV with a value");
	bad_body(SMPP_SUBMIT_SM_RESP, "68696869", SMPP_ESME_RINVCMDLEN,
	    "ends inside message_id", "unterminated message_id");
	bad_body(SMPP_SUBMIT_SM_RESP, "", SMPP_ESME_RINVCMDLEN,
	    "ends before message_id", "submit_sm_resp OK with no body");
	/* source_addr of 21 digits: 22 octets with the NUL. */
	bad_body(SMPP_SUBMIT_SM, "000000"
	    "313233343536373839303132333435363738393031" "00"
	    "00003100" SM_TAIL "00", SMPP_ESME_RINVSRCADR,
	    "source_addr longer than 20", "source_addr too long");
	bad_body(SMPP_SUBMIT_SM, "0000003100" "0000"
	    "313233343536373839303132333435363738393031" "00"
	    SM_TAIL "00", SMPP_ESME_RINVDSTADR,
	    "destination_addr longer than 20", "destination_addr too long");
	bad_body(SMPP_SUBMIT_SM, "4142434445464700" "0000310000003100"
	    SM_TAIL "00", SMPP_ESME_RINVSERTYP,
	    "service_type longer than 5", "service_type too long");
	bad_body(SMPP_BIND_TRANSMITTER, "6c6d00" "31323334353637383900"
	    "00340000" "00", SMPP_ESME_RINVPASWD,
	    "password longer than 8", "password too long");
	bad_body(SMPP_BIND_TRANSMITTER,
	    "31323334353637383930313233343536" "00" "00" "00340000" "00",
	    SMPP_ESME_RINVSYSID, "system_id longer than 15",
	    "system_id too long");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD "000000" "31323300" "00000000000000",
	    SMPP_ESME_RINVSCHED, "schedule_delivery_time is not",
	    "bad schedule_delivery_time");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD "000000" "00"
	    "3236303130313132303030303030302b00" "0000000000",
	    SMPP_ESME_ROK, "", "validity_period in the §7.1 format");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD "000000" "00"
	    "3236303130313132303030303030305800" "0000000000",
	    SMPP_ESME_RINVEXPIRY, "validity_period is not",
	    "validity_period ending in X");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD SM_TAIL "ff", SMPP_ESME_RINVMSGLEN,
	    "sm_length 255", "sm_length over 254");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD SM_TAIL "0568656c",
	    SMPP_ESME_RINVCMDLEN, "sm_length 5, 3 octets left",
	    "short_message cut short");
	bad_body(SMPP_SUBMIT_SM, SM_HEAD "000000", SMPP_ESME_RINVCMDLEN,
	    "ends before schedule_delivery_time", "submit_sm cut short");
	bad_body(SMPP_DELIVER_SM, SM_HEAD SM_TAIL "ff", SMPP_ESME_RINVMSGLEN,
	    "sm_length 255", "deliver_sm sm_length over 254");
	bad_body(SMPP_DELIVER_SM, SM_HEAD SM_TAIL "00" "0424",
	    SMPP_ESME_RINVOPTPARSTREAM, "2 octets left",
	    "deliver_sm with half a TLV");
	bad_body(SMPP_DELIVER_SM, SM_HEAD SM_TAIL "00" "04240010" "0102",
	    SMPP_ESME_RINVOPTPARSTREAM, "TLV 0x0424 of 16 octets, 2 left",
	    "deliver_sm message_payload cut short");
	bad_body(SMPP_DELIVER_SM, SM_HEAD SM_TAIL "00" "001e0003616263",
	    SMPP_ESME_ROK, "", "deliver_sm with a NUL-less message id");
	bad_body(SMPP_DELIVER_SM, SM_HEAD SM_TAIL "00" "001e0041"
	    "3030303030303030303030303030303030303030303030303030303030303030"
	    "3030303030303030303030303030303030303030303030303030303030303030"
	    "30", SMPP_ESME_RINVPARLEN, "receipted_message_id longer than 64",
	    "receipted_message_id of 65 octets, no NUL");
}

/* Errors keep the header; the frame limit; unknown TLVs. */
static void
test_bad_frame(void)
{
	struct smpp_pdu	p;
	char		err[256];
	uint32_t	len, st;
	size_t		n;

	/* The header survives an error: the session nacks with it. */
	n = unhex("00000010000000990000000000002a2a", buf);
	st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(st == SMPP_ESME_RINVCMDID && p.sequence_number == 0x2a2a &&
	    p.command_id == 0x99, "header fields kept on error");

	/* Oversized: command_length past 64 KiB. */
	memset(buf, 0, SMPP_PDU_MAX + 16);
	put32(buf, SMPP_PDU_MAX + 16);
	put32(buf + 4, SMPP_SUBMIT_SM);
	st = smpp_pdu_unpack(&p, buf, SMPP_PDU_MAX + 16, err, sizeof(err));
	tap_ok(st == SMPP_ESME_RINVCMDLEN && strstr(err, "limit 65536"),
	    "oversized PDU: ESME_RINVCMDLEN (%s)", err);
	tap_ok(smpp_pdu_frame(buf, 3, &len) == 0, "frame: 3 octets, more");
	tap_ok(smpp_pdu_frame(buf, 4, &len) == -1 &&
	    len == SMPP_PDU_MAX + 16, "frame: oversized is -1");
	put32(buf, 15);
	tap_ok(smpp_pdu_frame(buf, 4, &len) == -1, "frame: 15 is -1");
	put32(buf, SMPP_PDU_MAX);
	tap_ok(smpp_pdu_frame(buf, 4, &len) == 1 && len == SMPP_PDU_MAX,
	    "frame: 65536 is fine");

	/* Unknown TLVs are skipped; NUL-less CSTR TLVs are read. */
	n = mk(SMPP_BIND_TRANSCEIVER_RESP, "7300" "1400000378797a"
	    "001e0003616263");
	st = smpp_pdu_unpack(&p, buf, n, err, sizeof(err));
	tap_ok(st == SMPP_ESME_ROK && p.tlv_unknown == 1 &&
	    SMPP_TLV_HAS(&p, receipted_message_id) &&
	    strcmp(p.receipted_message_id, "abc") == 0,
	    "unknown TLV skipped, receipted_message_id without NUL read");
}

static void
test_pack_errors(void)
{
	struct smpp_pdu	p;
	char		err[256];
	uint8_t		out[64];
	size_t		n;

	smpp_pdu_init(&p, 0x1234, 1);
	tap_ok(smpp_pdu_pack(&p, out, sizeof(out), &n, err,
	    sizeof(err)) == -1 && strstr(err, "unknown"),
	    "pack refuses an unknown command");
	smpp_pdu_init(&p, SMPP_SUBMIT_SM, 1);
	strcpy(p.source_addr, "1234567890123456789012");
	tap_ok(smpp_pdu_pack(&p, buf, sizeof(buf), &n, err,
	    sizeof(err)) == -1 && strstr(err, "source_addr longer"),
	    "pack refuses a 22-digit source_addr");
	smpp_pdu_init(&p, SMPP_SUBMIT_SM, 1);
	strcpy(p.schedule_delivery_time, "tomorrow");
	tap_ok(smpp_pdu_pack(&p, buf, sizeof(buf), &n, err,
	    sizeof(err)) == -1 && strstr(err, "time"),
	    "pack refuses a bad time");
	smpp_pdu_init(&p, SMPP_ENQUIRE_LINK, 1);
	SMPP_TLV_SET(&p, message_state);
	tap_ok(smpp_pdu_pack(&p, buf, sizeof(buf), &n, err,
	    sizeof(err)) == -1 && strstr(err, "takes no TLVs"),
	    "pack refuses TLVs on enquire_link");
	smpp_pdu_init(&p, SMPP_SUBMIT_SM, 1);
	p.sm_length = 100;
	tap_ok(smpp_pdu_pack(&p, out, sizeof(out), &n, err,
	    sizeof(err)) == -1 && strstr(err, "buffer"),
	    "pack refuses a small buffer");
	smpp_pdu_init(&p, SMPP_SUBMIT_SM, 1);
	SMPP_TLV_SET(&p, callback_num);
	p.callback_num_len = 2;
	tap_ok(smpp_pdu_pack(&p, buf, sizeof(buf), &n, err,
	    sizeof(err)) == -1 && strstr(err, "callback_num of 2"),
	    "pack refuses a short callback_num");
	smpp_pdu_init(&p, SMPP_SUBMIT_SM_RESP, 1);
	p.command_status = SMPP_ESME_RTHROTTLED;
	strcpy(p.message_id, "dropped");
	tap_ok(smpp_pdu_pack(&p, out, sizeof(out), &n, err,
	    sizeof(err)) == 0 && n == SMPP_HEADER_LEN,
	    "a failed response is packed without a body");
	TAP_STREQ(smpp_pdu_status_name(SMPP_ESME_RTHROTTLED),
	    "ESME_RTHROTTLED", "status name");
	TAP_STREQ(smpp_pdu_status_name(0x4242), "ESME_R?",
	    "unnamed status");
	TAP_STREQ(smpp_pdu_section(SMPP_SUBMIT_SM), "4.4.1",
	    "submit_sm cites §4.4.1");
	tap_ok(smpp_pdu_name(0x42) == NULL, "no name for 0x42");
}

int
main(void)
{
	test_roundtrips();
	test_npm_bytes();
	test_bad();
	test_bad_frame();
	test_pack_errors();
	return tap_done();
}
