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

/* Unit tests of core/base/conf.c: defaults, every type, every error. */

#include <stdio.h>
#include <string.h>

#include "conf.h"
#include "tap.h"

static int
parse(struct conf *c, const char *text, char *err, size_t errlen)
{
	conf_defaults(c);
	err[0] = '\0';
	return conf_parse(c, text, strlen(text), "t.conf", err, errlen);
}

static void
bad(const char *text, const char *want, const char *name)
{
	struct conf	c;
	char		err[512];
	int		rv;

	rv = parse(&c, text, err, sizeof(err));
	tap_refuses(1, rv, err, want, name);
}

/* What the parser refuses, each with file:line; listen addresses. */
static void
t_bad(void)
{
	static const struct tap_bad	refused[] = {
#include "t_conf_bad.def"
	};
	struct conf	c;
	char		err[512];
	size_t		i;

	for (i = 0; i < sizeof(refused) / sizeof(refused[0]); i++)
		bad(refused[i].text, refused[i].want, refused[i].name);

	{
		char	big[CONF_MAX_LINE + 20];

		memset(big, 'a', sizeof(big) - 1);
		big[sizeof(big) - 1] = '\0';
		bad(big, "t.conf:1: line longer than", "over-long line");
	}
	{
		char	text[] = "user a\0b\n";

		conf_defaults(&c);
		tap_ok(conf_parse(&c, text, sizeof(text) - 1, "t.conf", err,
		    sizeof(err)) == -1 && strstr(err, "NUL") != NULL,
		    "refuses NUL byte");
	}
	{
		struct conf_listen	l;

		tap_ok(conf_parse_listen(&l, "localhost:80") == 0 &&
		    strcmp(l.host, "localhost") == 0 && l.port == 80,
		    "listen with a name");
		tap_ok(conf_parse_listen(&l, "::1:80") == -1,
		    "bare IPv6 needs brackets");
		tap_ok(conf_parse_listen(&l, "a b:80") == -1,
		    "space in host refused");
	}
	tap_ok(conf_load(&c, "/nonexistent/livemail.conf", err,
	    sizeof(err)) == -1 && strstr(err, "/nonexistent") != NULL,
	    "missing file names the path");
}

int
main(void)
{
	struct conf	c;
	char		err[512], dump[16384];
	struct conf	c2;

	conf_defaults(&c);
	tap_ok(c.wapd.listen.port == 8080, "default wapd port 8080");
	TAP_STREQ(c.base_url, "http://127.0.0.1:8080", "default base-url");
	tap_ok(c.gateway.line_listen.port == 7070 &&
	    c.gateway.http_listen.port == 8081, "default gateway ports");
	tap_ok(c.gateway.carrier_listen.port == 8082 &&
	    strcmp(c.gateway.carrier_listen.host, "127.0.0.1") == 0 &&
	    strcmp(c.gateway.carrier_allow, "127.0.0.1/8 ::1") == 0 &&
	    c.gateway.carrier_secret[0] == '\0',
	    "the carrier listener: 127.0.0.1:8082, loopback, no secret");
	tap_ok(c.limits.max_upload == 10L * 1024 * 1024,
	    "default upload limit 10 MB");

	tap_ok(parse(&c, "", err, sizeof(err)) == 0, "empty file is fine");
	tap_ok(parse(&c, "# only a comment\n\n   \n", err,
	    sizeof(err)) == 0, "comments and blank lines");

	tap_ok(parse(&c,
	    "data-dir \"./data dir\"  # comment\r\n"
	    "base-url https://lm.example.org/\n"
	    "user nobody\n"
	    "wapd {\n"
	    "\tlisten [::1]:8000\n"
	    "\tmax-body 2M\n"
	    "\ttimeout 2m\n"
	    "\tpage-cache off\n"
	    "\tdefault-markup wml\n"
	    "}\n"
	    "gateway {\n"
	    "  listen 0.0.0.0:7000\n"
	    "  smpp \"smpp://sys:pw@127.0.0.1:2775?source=1234\"\n"
	    "  country-code 44\n"
	    "}\n"
	    "limits {\n rate-limits no\n max-upload 512K\n}\n",
	    err, sizeof(err)) == 0, "full file parses");
	tap_diag("%s", err);
	TAP_STREQ(c.data_dir, "./data dir", "quoted value with space");
	TAP_STREQ(c.base_url, "https://lm.example.org",
	    "base-url loses its trailing slash");
	TAP_STREQ(c.wapd.listen.host, "::1", "IPv6 listen host");
	tap_ok(c.wapd.listen.port == 8000, "IPv6 listen port");
	tap_ok(c.wapd.max_body == 2 * 1024 * 1024, "size with M");
	tap_ok(c.wapd.timeout == 120, "duration with m");
	tap_ok(c.wapd.page_cache == 0, "bool off");
	TAP_STREQ(c.wapd.default_markup, "wml", "choice");
	TAP_STREQ(c.gateway.country_code, "44", "country code");
	tap_ok(c.limits.rate_limits == 0, "rate limits off");
	tap_ok(c.limits.max_upload == 512 * 1024, "size with K");

	/* The dump reads back as the same configuration. */
	tap_ok(conf_dump(&c, dump, sizeof(dump)) == 0, "dump fits");
	conf_defaults(&c2);
	tap_ok(conf_parse(&c2, dump, strlen(dump), "dump", err,
	    sizeof(err)) == 0, "dump parses back");
	tap_ok(strcmp(c2.data_dir, c.data_dir) == 0 &&
	    c2.wapd.listen.port == c.wapd.listen.port &&
	    c2.limits.max_upload == c.limits.max_upload &&
	    strcmp(c2.gateway.smpp, c.gateway.smpp) == 0,
	    "dump round trip keeps values");

	conf_defaults(&c2);
	tap_ok(c2.database[0] == '\0' && conf_parse(&c2, "database "
	    "\"postgresql://lm@db.example.org:5432/livemail?sslmode=require\"\n",
	    72, "t.conf", err, sizeof(err)) == 0 &&
	    strcmp(c2.database, "postgresql://lm@db.example.org:5432/"
	    "livemail?sslmode=require") == 0, "database: libpq's URI");
	tap_ok(c2.database_pool == 2 && conf_parse(&c2, "database-pool 8\n",
	    16, "t.conf", err, sizeof(err)) == 0 && c2.database_pool == 8,
	    "database-pool: 2 by default, 8 read");

	t_bad();
	return tap_done();
}
