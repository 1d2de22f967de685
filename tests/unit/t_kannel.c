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
 * Unit tests of gateway/kannel.c: sms-service get-url and post-url MOs,
 * the reply, sendsms requests and dlr-url callbacks, with the forms
 * Kannel 1.4.5 was seen to use (tests/integ/kannel_sms.sh runs it).
 */

#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "kannel.h"
#include "mo.h"
#include "tap.h"

static struct kannel_mo	mo;

static int
q(const char *query, char *err, size_t errlen)
{
	return kannel_mo_query(&mo, query, strlen(query), err, errlen);
}

static void
test_get_url(void)
{
	char	err[256] = "";

	tap_ok(q("from=%2B447700900123&to=1234&text=LIST+all&smsc=carrier"
	    "&coding=0&charset=UTF-8", err, sizeof(err)) == 0,
	    "a 7-bit MO parses (%s)", err);
	TAP_STREQ(mo.from, "+447700900123", "from %2B...");
	TAP_STREQ(mo.to, "1234", "to");
	TAP_STREQ(mo.smsc, "carrier", "smsc");
	TAP_STREQ(mo.text, "LIST all", "text, + is a space");
	tap_ok(mo.coding == 0 && !mo.binary, "coding 0");
	TAP_STREQ(mo.id, "", "no id= : none");
	tap_ok(q("from=%2B447700900123&text=hi&id=0f4f3d2a-6a3c-4a31-9b58-"
	    "1c7de1a5e2f0", err, sizeof(err)) == 0 && strcmp(mo.id,
	    "0f4f3d2a-6a3c-4a31-9b58-1c7de1a5e2f0") == 0,
	    "id=%%I: Kannel's message id is kept");
	memset(err, 0, sizeof(err));
	tap_ok(q("from=1&text=hi&id=0123456789012345678901234567890123456789"
	    "0123456789012345678901234", err, sizeof(err)) == -1 &&
	    strstr(err, "id too long") != NULL, "an id of 64 is too long: %s",
	    err);

	/* UCS-2: charset=UTF-16BE, coding=2, the raw octets in %b. */
	tap_ok(q("from=447700900123&to=1234&text=%00S%00E%00N%00D%00+%20%AC"
	    "%D8%3D%DE%00&coding=2&charset=UTF-16BE", err, sizeof(err)) == 0,
	    "a UCS-2 MO parses (%s)", err);
	TAP_STREQ(mo.text, "SEND \xe2\x82\xac\xf0\x9f\x98\x80",
	    "UTF-16BE with € and a surrogate pair to UTF-8");
	tap_ok(mo.data_len == 16, "the raw octets are kept too");

	tap_ok(q("from=%2B44&text=caf%E9&charset=ISO-8859-1", err,
	    sizeof(err)) == 0 && strcmp(mo.text, "caf\xc3\xa9") == 0,
	    "ISO-8859-1");
	tap_ok(q("from=+447700900123&text=hi", err, sizeof(err)) == 0 &&
	    strcmp(mo.from, "+447700900123") == 0,
	    "a raw + in from is a +, not a space");
	tap_ok(q("from=1&text=%01%02&coding=1&udh=%06%05%04%0B%84%23%F0", err,
	    sizeof(err)) == 0 && mo.binary && mo.data_len == 2 &&
	    mo.udh_len == 7 && mo.udh[6] == 0xF0 && mo.text[0] == '\0',
	    "8-bit with a UDH is binary");
	tap_ok(q("to=1234&text=hi", err, sizeof(err)) == -1 &&
	    strstr(err, "no from"), "no from refused");
	tap_ok(q("from=1&text=%C3", err, sizeof(err)) == -1 &&
	    strstr(err, "not UTF-8"), "bad UTF-8 refused");
	tap_ok(q("from=1&text=%zz", err, sizeof(err)) == -1 &&
	    strstr(err, "bad or too long text"), "a bad escape refused");
	tap_ok(q("from=1&text=hi&coding=3", err, sizeof(err)) == -1 &&
	    strstr(err, "coding must be"), "coding 3 refused");
	tap_ok(q("from=1&text=hi&charset=EBCDIC", err, sizeof(err)) == -1 &&
	    strstr(err, "unknown charset"), "unknown charset refused");
	tap_ok(q("from=1%0a2&text=hi", err, sizeof(err)) == -1,
	    "a newline in from refused");
	tap_ok(q("from=1&text=&other=x&&", err, sizeof(err)) == 0 &&
	    mo.text_len == 0, "empty text and unknown keys are fine");
}

struct hdrs {
	const char	*names[8];
	const char	*values[8];
};

static const char *
hdr(void *arg, const char *name)
{
	struct hdrs	*h = arg;
	int		 i;

	for (i = 0; i < 8 && h->names[i]; i++)
		if (strcasecmp(h->names[i], name) == 0)
			return h->values[i];
	return NULL;
}

static void
test_post_url(void)
{
	struct hdrs	h = {
		{ "X-Kannel-From", "X-Kannel-To", "X-Kannel-SMSC",
		    "X-Kannel-Coding", "Content-Type", NULL },
		{ "+447700900123", "1234", "carrier", "2",
		    "text/plain; charset=UTF-16BE", NULL }
	};
	struct hdrs	h2 = {
		{ "X-Kannel-To", "Content-Type", NULL },
		{ "1234", "text/plain", NULL }
	};
	struct hdrs	h3 = {
		{ "X-Kannel-From", "X-Kannel-UDH", "X-Kannel-Coding", NULL },
		{ "1", "0605040B8423F0", "1", NULL }
	};
	char		err[256] = "";

	tap_ok(kannel_mo_post(&mo, hdr, &h, "\x00H\x00I", 4, err,
	    sizeof(err)) == 0 && strcmp(mo.text, "HI") == 0 &&
	    strcmp(mo.from, "+447700900123") == 0 &&
	    strcmp(mo.charset, "UTF-16BE") == 0 && mo.coding == 2,
	    "post-url with X-Kannel headers and a UTF-16BE body (%s)", err);
	tap_ok(kannel_mo_post(&mo, hdr, &h2, "HI", 2, err, sizeof(err)) ==
	    -1 && strstr(err, "send-sender"),
	    "post-url without X-Kannel-From says to set send-sender");
	tap_ok(kannel_mo_post(&mo, hdr, &h3, "\x01", 1, err, sizeof(err)) ==
	    0 && mo.binary && mo.udh_len == 7,
	    "post-url 8-bit with X-Kannel-UDH in hex");
	h3.values[1] = "0G";
	tap_ok(kannel_mo_post(&mo, hdr, &h3, "\x01", 1, err, sizeof(err)) ==
	    -1, "bad X-Kannel-UDH refused");
}

static void
test_reply(void)
{
	struct kannel_reply	r;
	char			err[128];

	tap_ok(kannel_reply("Your characters: bob", 20, &r, err,
	    sizeof(err)) == 0 && r.coding == NULL &&
	    strcmp(r.content_type, "text/plain; charset=UTF-8") == 0,
	    "a GSM 7-bit reply: UTF-8, no X-Kannel-Coding");
	tap_ok(kannel_reply("\xc3\xa7" "a va", 6, &r, err, sizeof(err)) == 0 &&
	    r.coding != NULL && strcmp(r.coding, "2") == 0,
	    "ç needs UCS-2: X-Kannel-Coding: 2");
	tap_ok(kannel_reply("\xff", 1, &r, err, sizeof(err)) == -1,
	    "a reply that is not UTF-8 refused");
}

static void
test_sendsms(void)
{
	struct kannel_conf	c;
	struct kannel_mt	mt;
	char			err[256] = "", out[2048];
	int			n;

	tap_ok(kannel_url_parse(&c, "http://lm:p%40ss@127.0.0.1:13013"
	    "/cgi-bin/sendsms", err, sizeof(err)) == 0 &&
	    strcmp(c.user, "lm") == 0 && strcmp(c.pass, "p@ss") == 0 &&
	    strcmp(c.host, "127.0.0.1") == 0 && c.port == 13013 &&
	    strcmp(c.path, "/cgi-bin/sendsms") == 0 && c.dlr_mask == 27,
	    "the -K URL parses (%s)", err);
	tap_ok(kannel_url_parse(&c, "http://u:p@[::1]/s", err,
	    sizeof(err)) == 0 && c.port == 80 && strcmp(c.host, "::1") == 0,
	    "[::1], port 80");
	tap_ok(kannel_url_parse(&c, "https://u:p@h/s", err, sizeof(err)) ==
	    -1, "https refused");
	tap_ok(kannel_url_parse(&c, "http://h:1/s", err, sizeof(err)) == -1 &&
	    strstr(err, "USER:PASS"), "no user refused");
	tap_ok(kannel_url_parse(&c, "http://u:p@h:1", err, sizeof(err)) ==
	    -1 && strstr(err, "path"), "no path refused");
	tap_ok(kannel_url_parse(&c, "http://u:p@h:99999/s", err,
	    sizeof(err)) == -1, "port 99999 refused");

	kannel_url_parse(&c, "http://lm:p%40ss@127.0.0.1:13013"
	    "/cgi-bin/sendsms", err, sizeof(err));
	snprintf(c.dlr_url, sizeof(c.dlr_url), "http://127.0.0.1:8081/kannel/"
	    "dlr");
	memset(&mt, 0, sizeof(mt));
	mt.from = "1234";
	mt.to = "+447700900123";
	mt.text = "Hi & bye \xe2\x82\xac";
	mt.text_len = strlen(mt.text);
	mt.id = "d42";
	mt.want_receipt = 1;
	n = kannel_sendsms_path(&c, &mt, out, sizeof(out), err, sizeof(err));
	tap_ok(n > 0 && strstr(out, "&charset=UTF-8&coding=0&dlr-mask=27"),
	    "7-bit sendsms: charset=UTF-8, coding=0, dlr-mask 27");
	tap_ok(strstr(out, "dlr-url=http%3A%2F%2F127.0.0.1%3A8081%2Fkannel"
	    "%2Fdlr%3Fid%3Dd42%26type%3D%25d%26answer%3D%25A") != NULL,
	    "the dlr-url carries our id and Kannel's %%d, %%A");
	TAP_STREQ(out, "/cgi-bin/sendsms?user=lm&pass=p%40ss&from=1234&to="
	    "%2B447700900123&text=Hi%20%26%20bye%20%E2%82%AC&charset=UTF-8&"
	    "coding=0&dlr-mask=27&dlr-url=http%3A%2F%2F127.0.0.1%3A8081%2F"
	    "kannel%2Fdlr%3Fid%3Dd42%26type%3D%25d%26answer%3D%25A%26ts%3D"
	    "%25T%26to%3D%25p%26from%3D%25P%26smsc%3D%25i", "the whole path");
	mt.text = "\xc3\xa7" "a va";
	mt.text_len = strlen(mt.text);
	mt.want_receipt = 0;
	n = kannel_sendsms_path(&c, &mt, out, sizeof(out), err, sizeof(err));
	tap_ok(n > 0 && strstr(out, "&text=%C3%A7a%20va&charset=UTF-8"
	    "&coding=2") && !strstr(out, "dlr"),
	    "UCS-2 is charset=UTF-8&coding=2; no receipt, no dlr-url");
	mt.data = (const uint8_t *)"\x01\x06\x00\xae";
	mt.data_len = 4;
	mt.udh = (const uint8_t *)"\x06\x05\x04\x0b\x84\x23\xf0";
	mt.udh_len = 7;
	n = kannel_sendsms_path(&c, &mt, out, sizeof(out), err, sizeof(err));
	tap_ok(n > 0 && strstr(out, "&text=%01%06%00%AE&coding=1&udh=%06%05"
	    "%04%0B%84%23%F0") && !strstr(out, "charset"),
	    "binary: coding=1 and udh=, %%-encoded, NUL as %%00");
	n = kannel_sendsms_path(&c, &mt, out, 40, err, sizeof(err));
	tap_ok(n == -1 && strstr(err, "over 40"), "a small buffer refused");
	mt.to = "";
	tap_ok(kannel_sendsms_path(&c, &mt, out, sizeof(out), err,
	    sizeof(err)) == -1, "no recipient refused");
}

static void
test_dlr(void)
{
	struct kannel_dlr	d;
	char			err[256] = "";
	const char		*s;

	s = "id=d42&type=1&answer=id%3A0123+stat%3ADELIVRD&ts=1767225600"
	    "&to=%2B447700900123&from=1234&smsc=carrier";
	tap_ok(kannel_dlr_parse(&d, s, strlen(s), err, sizeof(err)) == 0 &&
	    strcmp(d.id, "d42") == 0 && d.type == 1 && d.final &&
	    strcmp(d.answer, "id:0123 stat:DELIVRD") == 0 &&
	    d.ts == 1767225600 && strcmp(d.to, "+447700900123") == 0 &&
	    strcmp(d.smsc, "carrier") == 0, "a delivered report (%s)", err);
	TAP_STREQ(kannel_dlr_name(d.type), "delivered", "named delivered");
	s = "id=d42&type=8&answer=ACK%2F";
	tap_ok(kannel_dlr_parse(&d, s, strlen(s), err, sizeof(err)) == 0 &&
	    d.type == KANNEL_DLR_SMSC_ACK && !d.final &&
	    strcmp(kannel_dlr_name(d.type), "smsc-ack") == 0,
	    "an SMSC ack is not final");
	s = "id=d42&type=x";
	tap_ok(kannel_dlr_parse(&d, s, strlen(s), err, sizeof(err)) == -1 &&
	    strstr(err, "bad type"), "type x refused");
	s = "type=1";
	tap_ok(kannel_dlr_parse(&d, s, strlen(s), err, sizeof(err)) == -1,
	    "no id refused");
	s = "id=d42&type=%d";
	tap_ok(kannel_dlr_parse(&d, s, strlen(s), err, sizeof(err)) == -1,
	    "an escape Kannel left unfilled refused");
}

/* The secret= of get-url, post-url and our dlr-url. */
static void
test_secret(void)
{
	char		 out[32];
	const char	*s;

	s = "from=%2B385911&secret=s3cret&text=hi";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == 0 &&
	    strcmp(out, "s3cret") == 0, "secret= among the parameters");
	s = "secret=a%2Db";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == 0 &&
	    strcmp(out, "a-b") == 0, "secret= %%-decoded");
	s = "from=%2B385911&text=hi";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == -1 &&
	    out[0] == '\0', "no secret= refused");
	s = "secret=wrong&secret=s3cret";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == -1 &&
	    out[0] == '\0', "two secret= refused, neither kept");
	s = "secret";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == -1,
	    "secret without a value refused");
	s = "secret=%0a";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == -1,
	    "a control character refused");
	s = "secret=0123456789012345678901234567890123456789";
	tap_ok(kannel_secret(s, strlen(s), out, sizeof(out)) == -1,
	    "a secret longer than the buffer refused, not cut");
	s = "secret=s3cret";
	tap_ok(kannel_secret(s, 9, out, sizeof(out)) == 0 &&
	    strcmp(out, "s3") == 0, "only len octets are read");
}

/* MO senders as E.164, from the forms Kannel and SMSCs pass. */
static void
test_sender(void)
{
	static const struct { const char *in, *want; } good[] = {
		{ "+385911234567", "+385911234567" },
		{ "00385911234567", "+385911234567" },
		{ "0911234567", "+385911234567" },
		{ "385911234567", "+385911234567" },
		{ "+12025550123", "+12025550123" },
		{ "+12345678", "+12345678" },
		{ "+123456789012345", "+123456789012345" },
	};
	static const char *bad[] = {
		"", "+", "abc", "LiveMail", "+385 91 1234567",
		"+385919999004 stored=1 verb=fake", "+385-91-1234567",
		"+1234567", "+1234567890123456", "+0385911234567", "000385911",
		"0", "+385911234567\t", "\"+385911234567\"", "++385911234567",
	};
	char	out[40], err[128];
	size_t	i;

	for (i = 0; i < sizeof(good) / sizeof(good[0]); i++) {
		err[0] = '\0';
		tap_ok(mo_sender(good[i].in, "385", out, sizeof(out), err,
		    sizeof(err)) == 0 && strcmp(out, good[i].want) == 0,
		    "sender %s is %s (%s)", good[i].in, good[i].want, err);
	}
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		err[0] = '\0';
		tap_ok(mo_sender(bad[i], "385", out, sizeof(out), err,
		    sizeof(err)) == -1 && err[0] != '\0',
		    "sender \"%s\" refused (%s)", bad[i], err);
	}
	tap_ok(mo_sender("0911234567", "", out, sizeof(out), err,
	    sizeof(err)) == -1 && strstr(err, "country-code") != NULL,
	    "a national number without a country code refused");
	tap_ok(mo_sender("+385911234567", "385", out, 10, err,
	    sizeof(err)) == -1, "no room for the number refused");
}

int
main(void)
{
	test_secret();
	test_sender();
	test_get_url();
	test_post_url();
	test_reply();
	test_sendsms();
	test_dlr();
	return tap_done();
}
