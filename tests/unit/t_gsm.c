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
 * Unit tests of core/msg/gsm.c: the 7-bit alphabet both ways, packing,
 * UCS-2 with surrogates, the UDH and splitting into parts.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gsm.h"
#include "tap.h"

/* Every character of TS 23.038's default and extension tables. */
static const char gsm_all[] =
    "@£$¥èéùìòÇ\nØø\rÅåΔ_ΦΓΛΩΠΨΣΘΞÆæßÉ !\"#¤%&'()*+,-./0123456789:;<=>?"
    "¡ABCDEFGHIJKLMNOPQRSTUVWXYZÄÖÑÜ§¿abcdefghijklmnopqrstuvwxyzäöñüà"
    "\f^{}\\[~]|€";

static void
test_alphabet(void)
{
	uint8_t		sept[400];
	char		out[600], err[128];
	long		n, m;

	n = gsm_encode(gsm_all, strlen(gsm_all), sept, sizeof(sept), err,
	    sizeof(err));
	tap_ok(n == 127 + 2 * 10, "all 127 + 10 extension characters "
	    "encode (%ld septets)", n);
	tap_ok(gsm_septets(gsm_all, strlen(gsm_all)) == n,
	    "gsm_septets agrees");
	m = gsm_decode(sept, (size_t)n, out, sizeof(out));
	tap_ok(m == (long)strlen(gsm_all) && strcmp(out, gsm_all) == 0,
	    "and decode to the same UTF-8");
	tap_ok(sept[0] == 0x00 && sept[1] == 0x01 && sept[127 + 19] == 0x65 &&
	    sept[127 + 18] == 0x1B, "@ is 0x00, £ 0x01, € is 1B 65");
	tap_ok(gsm_septets("Hello", 5) == 5 && gsm_septets("{x}", 3) == 5,
	    "extension characters count 2");
	tap_ok(gsm_septets("\xc3\xa7", 2) == -1, "ç is not in the alphabet");
	tap_ok(gsm_septets("\t", 1) == -1, "a tab is not either");
	tap_ok(gsm_septets("\xc0\x80", 2) == -1, "overlong UTF-8 refused");
	tap_ok(gsm_septets("\xed\xa0\x80", 3) == -1, "UTF-8 surrogate refused");
	tap_ok(gsm_septets("\xe2\x82", 2) == -1, "cut UTF-8 refused");
	tap_ok(gsm_septets("\xf4\x90\x80\x80", 4) == -1,
	    "past U+10FFFF refused");
	tap_ok(gsm_utf8_valid("caf\xc3\xa9 \xf0\x9f\x98\x80", 10) &&
	    !gsm_utf8_valid("\xc3", 1) && !gsm_utf8_valid("\xe0\x80\xaf", 3),
	    "gsm_utf8_valid");
	n = gsm_encode("\xc3\xa7", 2, sept, sizeof(sept), err, sizeof(err));
	tap_ok(n == -1 && strstr(err, "U+00E7"), "encode names U+00E7: %s",
	    err);
	n = gsm_encode("abc", 3, sept, 2, err, sizeof(err));
	tap_ok(n == -1 && strstr(err, "more than 2"), "encode overflow");
	tap_ok(gsm_choose("Hi €", 6) == GSM_CODING_7BIT &&
	    gsm_choose("Hi \xc3\xa7", 5) == GSM_CODING_UCS2,
	    "choose: 7-bit, else UCS-2");

	memcpy(sept, "\x1b\x41\x1b\x1b\x80x\x1b", 7);
	n = gsm_decode(sept, 7, out, sizeof(out));
	tap_ok(n > 0 && strcmp(out, "A \xef\xbf\xbdx") == 0,
	    "unknown escape -> default table; lone escape dropped; 0x80 "
	    "-> U+FFFD");
	memcpy(sept, "\x04\x04\x04", 3);	/* è, 2 octets each */
	n = gsm_decode(sept, 3, out, 6);
	tap_ok(n == -1 && strcmp(out, "\xc3\xa8\xc3\xa8") == 0,
	    "decode into a small buffer: -1, whole characters");
}

static void
test_pack(void)
{
	uint8_t		sept[200], packed[200], back[200];
	size_t		n, i;
	static const uint8_t	want[] = {
		0xE8, 0x32, 0x9B, 0xFD, 0x46, 0x97, 0xD9, 0xEC, 0x37
	};
	unsigned	fill;
	int		ok;

	n = (size_t)gsm_encode("hellohello", 10, sept, sizeof(sept), NULL, 0);
	tap_ok(gsm_pack(sept, n, 0, packed, sizeof(packed)) == 9 &&
	    memcmp(packed, want, 9) == 0, "hellohello packs to E8329BFD46"
	    "97D9EC37");
	tap_ok(gsm_unpack(packed, 9, 0, back, n) == n &&
	    memcmp(back, sept, n) == 0, "and unpacks");
	for (i = 0; i < 160; i++)
		sept[i] = (uint8_t)(i * 37 % 128);
	tap_ok(gsm_pack(sept, 160, 0, packed, sizeof(packed)) == 140,
	    "160 septets in 140 octets");
	tap_ok(gsm_unpack(packed, 140, 0, back, 160) == 160 &&
	    memcmp(back, sept, 160) == 0, "160 septets back");
	ok = 1;
	for (fill = 1; fill <= 6; fill++) {
		n = gsm_pack(sept, 153, fill, packed, sizeof(packed));
		ok = ok && n == (fill + 7 * 153 + 7) / 8 &&
		    gsm_unpack(packed, n, fill, back, 153) == 153 &&
		    memcmp(back, sept, 153) == 0 && (packed[0] &
		    ((1u << fill) - 1)) == 0;
	}
	tap_ok(ok, "fill bits 1..6 round trip, fill bits zero");
	tap_ok(gsm_fill_bits(6) == 1 && gsm_fill_bits(7) == 0 &&
	    gsm_fill_bits(12) == 2, "fill bits after 6, 7, 12 octets");
	tap_ok(gsm_pack(sept, 160, 0, packed, 139) == 0,
	    "pack refuses a small buffer");
	tap_ok(gsm_unpack(packed, 3, 0, back, 10) == 3,
	    "unpack stops at the end of the octets");
}

static void
test_ucs2(void)
{
	uint8_t		b[64];
	char		out[64], err[128];
	long		n;

	n = gsm_ucs2_encode("A\xe2\x82\xac\xf0\x9f\x98\x80", 8, b, sizeof(b),
	    err, sizeof(err));
	tap_ok(n == 8 && memcmp(b, "\x00\x41\x20\xac\xd8\x3d\xde\x00", 8) == 0,
	    "A € 😀 in UTF-16BE with a surrogate pair");
	n = gsm_ucs2_decode(b, 8, out, sizeof(out));
	tap_ok(n == 8 && strcmp(out, "A\xe2\x82\xac\xf0\x9f\x98\x80") == 0,
	    "and back");
	n = gsm_ucs2_decode((const uint8_t *)"\xd8\x3d\x00\x41\xdc\x00\x00", 7,
	    out, sizeof(out));
	tap_ok(strcmp(out, "\xef\xbf\xbd" "A" "\xef\xbf\xbd" "\xef\xbf\xbd")
	    == 0 && n == 10, "lone surrogates and an odd octet -> U+FFFD");
	n = gsm_ucs2_encode("\xff", 1, b, sizeof(b), err, sizeof(err));
	tap_ok(n == -1 && strstr(err, "bad UTF-8"), "encode refuses bad UTF-8");
	n = gsm_ucs2_encode("\xf0\x9f\x98\x80", 4, b, 3, err, sizeof(err));
	tap_ok(n == -1, "encode refuses a pair that does not fit");
	n = gsm_latin1_decode((const uint8_t *)"caf\xe9", 4, out, sizeof(out));
	tap_ok(n == 5 && strcmp(out, "caf\xc3\xa9") == 0, "Latin-1 é");
}

static void
test_udh(void)
{
	struct gsm_udh	h;

	tap_ok(gsm_udh_parse((const uint8_t *)"\x05\x00\x03\x2a\x02\x01hi",
	    8, &h) == 0 && h.len == 6 && h.concat && h.ref == 0x2a &&
	    h.total == 2 && h.seq == 1, "UDH 05 00 03 2A 02 01");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x0b\x05\x04\x0b\x84\x23\xf0"
	    "\x00\x03\x07\x03\x03", 12, &h) == 0 && h.ports &&
	    h.dst_port == 2948 && h.src_port == 9200 && h.concat &&
	    h.seq == 3, "WAP Push ports and concatenation");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x06\x08\x04\x12\x34\x05\x02",
	    7, &h) == 0 && h.ref == 0x1234 && h.total == 5 && h.seq == 2,
	    "16-bit reference");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x03\x70\x01\x00", 4, &h) == 0 &&
	    !h.concat && h.len == 4, "unknown element skipped");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x06\x00\x03\x01\x02", 5, &h)
	    == -1, "UDHL past the data");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x03\x00\x03\x01", 4, &h) == -1,
	    "element past the UDH");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x05\x00\x03\x01\x02\x03", 6,
	    &h) == -1, "part 3 of 2 refused");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x05\x00\x03\x01\x00\x00", 6,
	    &h) == -1, "part 0 of 0 refused");
	tap_ok(gsm_udh_parse((const uint8_t *)"\x04\x00\x02\x01\x01", 5, &h)
	    == -1, "concatenation IE of 2 octets refused");
	tap_ok(gsm_udh_parse((const uint8_t *)"", 0, &h) == -1, "empty");
}

static void
test_split(void)
{
	static struct gsm_part	p[GSM_PARTS_MAX];
	enum gsm_coding		c;
	static char		text[160 * 256];
	char			err[128];
	uint8_t			u[400];
	static const uint8_t	wap[] = { 0x05, 0x04, 0x0B, 0x84, 0x23, 0xF0 };
	int			n;

	memset(text, 'a', 400);
	n = gsm_split_text(text, 160, 7, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 1 && c == GSM_CODING_7BIT && p[0].udh_len == 0 &&
	    p[0].data_len == 160, "160 characters: one SMS, no UDH");
	n = gsm_split_text(text, 161, 7, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 2 && p[0].data_len == 153 && p[1].data_len == 8 &&
	    p[0].udh_len == 6 && memcmp(p[0].udh, "\x05\x00\x03\x07\x02\x01",
	    6) == 0 && memcmp(p[1].udh, "\x05\x00\x03\x07\x02\x02", 6) == 0,
	    "161 characters: 153 + 8 under 05 00 03 07 02 0i");
	memcpy(text + 152, "\xe2\x82\xac", 3);	/* € at septets 152-153 */
	n = gsm_split_text(text, 165, 7, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 2 && p[0].data_len == 152 && p[1].data_len == 12 &&
	    p[1].data[0] == GSM_ESC && p[1].data[1] == 0x65,
	    "an escape pair is not split (152 + 12)");
	memset(text, 'a', 160 * 255);
	n = gsm_split_text(text, 153 * 255, 7, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 255 && p[254].udh[5] == 255, "255 parts is the most");
	n = gsm_split_text(text, 153 * 255 + 1, 7, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == -1 && strstr(err, "more than 255 parts"), "256 refused");
	n = gsm_split_text(text, 400, 7, &c, p, 2, err, sizeof(err));
	tap_ok(n == -1 && strstr(err, "more than 2 parts"), "maxparts kept");

	/* UCS-2: 70 units in one, then 67 a part. */
	memcpy(text, "\xc3\xa7", 2);
	memset(text + 2, 'b', 69);
	n = gsm_split_text(text, 71, 1, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 1 && c == GSM_CODING_UCS2 && p[0].data_len == 140,
	    "70 UCS-2 characters: one SMS");
	n = gsm_split_text(text, 72, 1, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 2 && p[0].data_len == 134 && p[1].data_len == 8,
	    "71 UCS-2 characters: 67 + 4");
	memset(text + 2, 'b', 65);
	memcpy(text + 67, "\xf0\x9f\x98\x80", 4);	/* units 66, 67 */
	memset(text + 71, 'c', 10);
	n = gsm_split_text(text, 81, 1, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 2 && p[0].data_len == 132 && p[1].data[0] == 0xD8 &&
	    p[1].data_len == 24, "a surrogate pair is not split (66 + 12)");

	/* 16-bit reference: 7-octet UDH, 152 septets a part. */
	memset(text, 'a', 400);
	n = gsm_split_text(text, 400, 0x1234, &c, p, GSM_PARTS_MAX, err,
	    sizeof(err));
	tap_ok(n == 3 && p[0].udh_len == 7 && p[0].data_len == 152 &&
	    memcmp(p[2].udh, "\x06\x08\x04\x12\x34\x03\x03", 7) == 0,
	    "16-bit reference: 06 08 04 12 34 03 0i, 152 septets");

	/* 8-bit with WAP Push ports. */
	memset(u, 0x42, sizeof(u));
	n = gsm_split(GSM_CODING_8BIT, u, 133, wap, sizeof(wap), 9, p,
	    GSM_PARTS_MAX, err, sizeof(err));
	tap_ok(n == 1 && p[0].udh_len == 7 && p[0].data_len == 133 &&
	    memcmp(p[0].udh, "\x06\x05\x04\x0b\x84\x23\xf0", 7) == 0,
	    "WAP Push in one SMS: UDH 06 05 04 0B 84 23 F0, 133 octets");
	n = gsm_split(GSM_CODING_8BIT, u, 134, wap, sizeof(wap), 9, p,
	    GSM_PARTS_MAX, err, sizeof(err));
	tap_ok(n == 2 && p[0].udh_len == 12 && p[0].data_len == 128 &&
	    memcmp(p[1].udh, "\x0b\x05\x04\x0b\x84\x23\xf0\x00\x03\x09\x02"
	    "\x02", 12) == 0, "WAP Push in two: ports then 00 03 09 02 0i");
	n = gsm_split(GSM_CODING_UCS2, u, 3, NULL, 0, 1, p, 4, err,
	    sizeof(err));
	tap_ok(n == -1 && strstr(err, "odd"), "odd UCS-2 refused");
	n = gsm_split(GSM_CODING_8BIT, u, 0, NULL, 0, 1, p, 4, err,
	    sizeof(err));
	tap_ok(n == 1 && p[0].data_len == 0, "an empty text is one SMS");
	n = gsm_split(GSM_CODING_8BIT, u, 10, u, 135, 1, p, 4, err,
	    sizeof(err));
	tap_ok(n == -1 && strstr(err, "no room"), "a UDH too long refused");
}

int
main(void)
{
	test_alphabet();
	test_pack();
	test_ucs2();
	test_udh();
	test_split();
	return tap_done();
}
