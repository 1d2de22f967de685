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
 * The carrier's I/O-free parts: the channel a phone's device gets, the
 * SMS that carries a link, the backoff, the charging log's lines.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "charging.h"
#include "gsm.h"
#include "outmsg.h"
#include "tap.h"

static void
t_channel(void)
{
	TAP_STREQ(outmsg_channel("sms", "application/vnd.wap.mms-message, "
	    "video/3gpp", "SonyEricssonK750i"), "mms",
	    "an MMS phone gets MMS");
	TAP_STREQ(outmsg_channel("sms", "text/vnd.wap.wml, image/gif",
	    "Nokia6230"), "wappush", "a WML phone gets WAP Push");
	TAP_STREQ(outmsg_channel("mms", "APPLICATION/VND.WAP.XHTML+XML",
	    NULL), "wappush", "types compare in any case");
	TAP_STREQ(outmsg_channel("mms", "text/html, image/png", "Mozilla"),
	    "sms", "a phone that takes neither gets the link by SMS");
	TAP_STREQ(outmsg_channel("wappush", NULL, NULL), "wappush",
	    "an unknown device keeps the configured channel");
	TAP_STREQ(outmsg_channel("email", "application/vnd.wap.mms-message",
	    NULL), "email", "e-mail stays e-mail");
	TAP_STREQ(outmsg_channel("link", "text/vnd.wap.wml", NULL), "link",
	    "a link stays a link");
}

static void
t_backoff(void)
{
	tap_ok(outmsg_backoff(1, 30, 3600) == 30, "first retry after min");
	tap_ok(outmsg_backoff(2, 30, 3600) == 60, "then doubling");
	tap_ok(outmsg_backoff(5, 30, 3600) == 480, "480 s before the 6th");
	tap_ok(outmsg_backoff(50, 30, 3600) == 3600, "at most max");
	tap_ok(outmsg_backoff(1000000, 1, 2) == 2, "no overflow");
	tap_ok(outmsg_backoff(0, 0, 10) == 1, "at least a second");
}

/* Characters of UTF-8 s. */
static size_t
t_chars(const char *s)
{
	size_t	n = 0;

	for (; *s != '\0'; s++)
		if (((unsigned char)*s & 0xC0) != 0x80)
			n++;
	return n;
}

static void
t_link(void)
{
	const char	*url = "http://lm.example/m/abcdefghijklmnopqrstuvwxyz";
	char		 out[1024], longtext[600];

	outmsg_link_text("+385991234567", "Hello there", url, out,
	    sizeof(out));
	TAP_STREQ(out, "LiveMail from +385991234567: \"Hello there\" "
	    "http://lm.example/m/abcdefghijklmnopqrstuvwxyz",
	    "a short text goes whole");
	outmsg_link_text(NULL, "Hi", url, out, sizeof(out));
	tap_ok(strncmp(out, "LiveMail from a friend: ", 24) == 0,
	    "no sender: from a friend");
	memset(longtext, 'a', sizeof(longtext) - 1);
	longtext[sizeof(longtext) - 1] = '\0';
	outmsg_link_text("+385991234567", longtext, url, out, sizeof(out));
	tap_ok(gsm_septets(out, strlen(out)) <= 160 && strstr(out, url) &&
	    strstr(out, "...\""), "a long text is cut to one SMS of 160, "
	    "the link whole (%ld septets)", gsm_septets(out, strlen(out)));
	/* Ž needs UCS-2: 70 characters. */
	snprintf(longtext, sizeof(longtext), "%s", "Žžžžžžžžžžžžžžžžžžžžžžžžžž"
	    "žžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžž");
	outmsg_link_text("+385991234567", longtext, url, out, sizeof(out));
	/* The link alone is over 70 with its words: a few words stay. */
	TAP_STREQ(out, "LiveMail from +385991234567: \"Žž...\" "
	    "http://lm.example/m/abcdefghijklmnopqrstuvwxyz",
	    "a UCS-2 text that cannot fit keeps a few words, cut whole");
	outmsg_link_text("+385991234567", longtext, "http://x.hr/m/a", out,
	    sizeof(out));
	tap_ok(t_chars(out) <= 70 && strstr(out, "http://x.hr/m/a"),
	    "with a short link it fits one UCS-2 SMS (%zu characters)",
	    t_chars(out));
	tap_ok(gsm_utf8_valid(out, strlen(out)), "never inside a character");

	/* A sender of 80 e-mail octets with a two-octet letter at the cut. */
	memset(longtext, 'a', 59);
	memcpy(longtext + 59, "\xc5\xbe", 2);
	snprintf(longtext + 61, sizeof(longtext) - 61, "%s",
	    "bbbbbbbbbbbbbbbbb@example.org");
	outmsg_link_text(longtext, "Hi", url, out, sizeof(out));
	tap_ok(gsm_utf8_valid(out, strlen(out)) &&
	    strstr(out, "aaaaa: \"Hi\" ") != NULL,
	    "a long sender is cut before a split character: %.90s", out);
	/* The link is never cut, whatever the room. */
	outmsg_link_text("+385991234567", "Hello there", url, out, 60);
	TAP_STREQ(out, url, "no room for the words: the link alone");
	outmsg_link_text("+385991234567", "Hello there, this is long", url,
	    out, 100);
	tap_ok(strlen(out) < 100 && strstr(out, url) != NULL &&
	    strstr(out, "...\"") != NULL, "little room: fewer words, the "
	    "link whole (%s)", out);
}

static void
t_charging(void)
{
	struct charging_rec	 r;
	struct charging		*c;
	char			 line[CHARGING_LINE_MAX], path[] =
				    "/tmp/t_carrier.XXXXXX", file[64], buf[512];
	FILE			*f;
	size_t			 n;

	memset(&r, 0, sizeof(r));
	r.when = 1797156000;	/* 2026-12-13T10:00:00Z */
	r.event = "delivery";
	r.id = 42;
	r.msisdn = "+385991234567";
	r.peer = "d42";
	r.channel = "sms";
	r.parts = 2;
	r.status = "sent";
	r.via = "smpp";
	tap_ok(charging_format(&r, line, sizeof(line)) > 0, "formats");
	TAP_STREQ(line, "2026-12-13T10:00:00Z,delivery,42,+385991234567,d42,"
	    "sms,2,sent,smpp\n", "one CSV line, time in UTC");
	r.status = "a \"quoted\", reason";
	r.msisdn = NULL;
	charging_format(&r, line, sizeof(line));
	TAP_STREQ(line, "2026-12-13T10:00:00Z,delivery,42,,d42,sms,2,"
	    "\"a \"\"quoted\"\", reason\",smpp\n",
	    "RFC 4180 quoting; NULL is an empty field");
	r.status = "line\nbreak";
	charging_format(&r, line, sizeof(line));
	tap_ok(strstr(line, "\"line\nbreak\"") != NULL,
	    "a line break is quoted, not a new record");
	tap_ok(charging_format(&r, line, 20) == -1, "too small: -1");

	if (mkdtemp(path) == NULL) {
		tap_ok(0, "mkdtemp");
		return;
	}
	snprintf(file, sizeof(file), "%s/charging.csv", path);
	c = charging_open(file, buf, sizeof(buf));
	tap_ok(c != NULL, "opens %s", file);
	r.status = "sent";
	tap_ok(charging_write(c, &r) == 0 && charging_write(c, &r) == 0,
	    "writes");
	tap_ok(charging_reopen(c, buf, sizeof(buf)) == 0 &&
	    charging_write(c, &r) == 0, "reopens and goes on");
	charging_close(c);
	c = charging_open(file, buf, sizeof(buf));
	charging_close(c);
	f = fopen(file, "r");
	n = f ? fread(buf, 1, sizeof(buf) - 1, f) : 0;
	buf[n] = '\0';
	if (f)
		fclose(f);
	tap_ok(strncmp(buf, charging_header, strlen(charging_header)) == 0 &&
	    strstr(buf + 1, charging_header) == NULL,
	    "the header once, at the start of a new file");
	tap_ok(strlen(buf) == strlen(charging_header) + 3 * strlen(
	    "2026-12-13T10:00:00Z,delivery,42,,d42,sms,2,sent,smpp\n"),
	    "three records appended");
	tap_ok(charging_open("/nonexistent/dir/x.csv", buf, sizeof(buf)) ==
	    NULL && strstr(buf, "/nonexistent/dir/x.csv") != NULL,
	    "an unwritable path is named: %s", buf);
	unlink(file);
	rmdir(path);
}

static void
t_url(void)
{
	struct outmsg_url	u;
	char			err[256];
	static const char	*bad[] = {
		"https://mmsc/mm7", "ftp://x/", "http://", "http:///mm7",
		"http://mmsc:/mm7", "http://mmsc:0/mm7", "http://mmsc:65536/",
		"http://mmsc:8o/", "http://mmsc:-1/", "http://user@mmsc/",
		"http://mm sc/", "http://mmsc/a\tb", "mmsc/mm7",
	};
	size_t			i;

	tap_ok(outmsg_url_parse("http://mmsc.example:8080/mm7/submit", &u,
	    err, sizeof(err)) == 0 && strcmp(u.host, "mmsc.example") == 0 &&
	    u.port == 8080 && strcmp(u.path, "/mm7/submit") == 0 &&
	    u.auth[0] == '\0', "url: host, port, path");
	tap_ok(outmsg_url_parse("HTTP://vasp:s3cret@10.0.0.1", &u, err,
	    sizeof(err)) == 0 && strcmp(u.auth, "vasp:s3cret") == 0 &&
	    u.port == 80 && strcmp(u.path, "/") == 0,
	    "url: USER:PASS, port 80 and / by default");
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		err[0] = '\0';
		tap_ok(outmsg_url_parse(bad[i], &u, err, sizeof(err)) == -1 &&
		    err[0] != '\0', "url: \"%s\" refused: %s", bad[i], err);
	}
}

int
main(void)
{
	t_url();
	t_channel();
	t_backoff();
	t_link();
	t_charging();
	return tap_done();
}
