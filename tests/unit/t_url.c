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

/* core/base/url.c: evhttp_uri_parse() into fixed buffers, bad parts named. */

#include <stdio.h>
#include <string.h>

#include "tap.h"
#include "url.h"

static void
bad(const char *s, enum url_part part, const char *want)
{
	struct url	u;
	char		err[128] = "";
	int		rv;

	rv = url_parse(s, &u, err, sizeof(err));
	tap_ok(rv == -1 && u.bad == part && strstr(err, want) != NULL,
	    "refused: %s (%s)", s, err);
	if (rv != -1 || u.bad != part || strstr(err, want) == NULL)
		tap_diag("rv %d part %d err \"%s\", want %d \"%s\"", rv,
		    (int)u.bad, err, (int)part, want);
}

int
main(void)
{
	struct url	u;
	char		err[128] = "", big[3000];

	tap_ok(url_parse("smpp://lm:s%40cret@smsc.example.net:2776/?source="
	    "1234&tps=5", &u, err, sizeof(err)) == 0, "a full URL (%s)", err);
	TAP_STREQ(u.scheme, "smpp", "scheme");
	tap_ok(u.has_userinfo && strcmp(u.userinfo, "lm:s%40cret") == 0,
	    "userinfo as written, still %%-encoded");
	TAP_STREQ(u.host, "smsc.example.net", "host");
	tap_ok(u.port == 2776 && !u.ipv6, "port");
	TAP_STREQ(u.path, "/", "path");
	tap_ok(u.has_query && strcmp(u.query, "source=1234&tps=5") == 0,
	    "query without its ?");

	tap_ok(url_parse("SMTP://[::1]", &u, err, sizeof(err)) == 0 &&
	    strcmp(u.scheme, "SMTP") == 0 && strcmp(u.host, "::1") == 0 &&
	    u.ipv6 && u.port == -1 && !u.has_userinfo && !u.has_query &&
	    u.path[0] == '\0', "[::1]: no brackets, no port, nothing else");
	tap_ok(url_parse("http://h?", &u, err, sizeof(err)) == 0 &&
	    u.has_query && u.query[0] == '\0', "an empty query is there");
	tap_ok(url_parse("http://@h", &u, err, sizeof(err)) == 0 &&
	    u.has_userinfo && u.userinfo[0] == '\0', "an empty userinfo is "
	    "there");
	tap_ok(url_parse("http://", &u, err, sizeof(err)) == 0 &&
	    u.host[0] == '\0', "no host is an empty one (callers refuse it)");
	tap_ok(url_parse("http://h:0/", &u, err, sizeof(err)) == 0 &&
	    u.port == 0, "port 0 parses (callers check their range)");
	tap_ok(url_parse("http://h:65535", &u, err, sizeof(err)) == 0 &&
	    u.port == 65535, "port 65535");

	bad("", URL_BAD_SYNTAX, "scheme://");
	bad("h:25", URL_BAD_SYNTAX, "scheme://");
	bad("://h", URL_BAD_SYNTAX, "scheme://");
	bad("1http://h", URL_BAD_SYNTAX, "bad scheme");
	bad("ht_tp://h", URL_BAD_SYNTAX, "bad scheme");
	bad("httu:pp://h", URL_BAD_SYNTAX, "bad scheme");
	bad("x:/a://h", URL_BAD_SYNTAX, "bad scheme");
	bad("http://h/#frag", URL_BAD_SYNTAX, "fragment");
	bad("http://h:", URL_BAD_PORT, "bad port");
	bad("http://h:/p", URL_BAD_PORT, "bad port");
	bad("http://h:65536", URL_BAD_PORT, "bad port");
	bad("http://h:99999999999999999999", URL_BAD_PORT, "bad port");
	bad("http://h:8o", URL_BAD_PORT, "bad port");
	bad("http://h:-1", URL_BAD_PORT, "bad port");
	bad("http://h:+1", URL_BAD_PORT, "bad port");
	bad("http://[::1]:x", URL_BAD_PORT, "bad port");
	bad("http://[::1]x", URL_BAD_PORT, "bad port");
	bad("http://[::1", URL_BAD_IPV6, "no ]");
	bad("http://[zz]", URL_BAD_IPV6, "IPv6");
	bad("http://[]", URL_BAD_IPV6, "IPv6");
	bad("http://h h", URL_BAD_HOST, "bad host");
	bad("http://h<h", URL_BAD_HOST, "bad host");
	bad("http://u:p%4@h", URL_BAD_USERINFO, "user information");
	bad("http://u:p%zz@h", URL_BAD_USERINFO, "user information");
	bad("http://u p@h", URL_BAD_USERINFO, "user information");
	bad("http://h/a b", URL_BAD_PATH, "path");
	bad("http://h/?a\"b", URL_BAD_PATH, "path");

	memset(big, 'a', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	memcpy(big, "http://h/", 9);
	bad(big, URL_BAD_PATH, "too long");
	memset(big, 'a', 300);
	memcpy(big, "http://", 7);
	big[300] = '\0';
	bad(big, URL_BAD_HOST, "too long");
	memset(big, 'q', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	memcpy(big, "http://h/?", 10);
	bad(big, URL_BAD_PATH, "too long");
	tap_ok(url_parse("h\0ttp://x", &u, err, sizeof(err)) == -1,
	    "a NUL ends the URL");
	return tap_done();
}
