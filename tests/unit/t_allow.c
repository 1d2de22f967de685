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
 * core/base/allow.c and hdrcheck.c: carrier-allow lists (good, bad,
 * matched against IPv4, IPv6 and IPv4-mapped peers), secrets and Basic
 * credentials compared, and the framing check of wapd and the gateway.
 */

#include <sys/queue.h>
#include <sys/socket.h>

#include <netinet/in.h>
#include <arpa/inet.h>

#include <stdio.h>
#include <string.h>

#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "allow.h"
#include "hdrcheck.h"
#include "tap.h"

/* A list that must be refused, with err naming why. */
static const struct tap_bad	allow_bad[] = {
	TAP_BAD("", "no address", "an empty list")
	TAP_BAD("   \t ", "no address", "spaces only")
	TAP_BAD("localhost", "not a numeric", "a name")
	TAP_BAD("127.0.0.1/33", "prefix must be 0 to 32",
	    "an IPv4 prefix over 32")
	TAP_BAD("::1/129", "prefix must be 0 to 128", "an IPv6 prefix over 128")
	TAP_BAD("10.0.0.0/", "prefix", "a slash and no prefix")
	TAP_BAD("10.0.0.0/-1", "prefix", "a negative prefix")
	TAP_BAD("10.0.0.0/+8", "prefix", "a signed prefix")
	TAP_BAD("10.0.0.0/08", "prefix", "a prefix with a leading zero")
	TAP_BAD("10.0.0.0/8/8", "prefix", "two slashes")
	TAP_BAD("10.0.0.0/8x", "prefix", "a prefix with a letter")
	TAP_BAD("10.0.0", "not a numeric", "three octets")
	TAP_BAD("10.0.0.256", "not a numeric", "an octet over 255")
	TAP_BAD("010.0.0.1", "not a numeric", "an octal-looking octet")
	TAP_BAD("0x7f.0.0.1", "not a numeric", "a hex octet")
	TAP_BAD("1.2.3.4,5.6.7.8", "not a numeric", "commas")
	TAP_BAD("127.0.0.1 ::1 fe80::1%eth0", "not a numeric",
	    "a zone index")
	TAP_BAD(":::1", "not a numeric", "three colons")
	TAP_BAD("[::1]", "not a numeric", "brackets")
	TAP_BAD("127.0.0.1/8 nonsense", "nonsense", "a bad second word")
	TAP_BAD("1111:2222:3333:4444:5555:6666:7777:8888:9999:aaaa:bbbb:"
	    "cccc:dddd:eeee"
	    "/128", "too long", "a word over 64 octets")
};

static int
peer4(const struct allow *a, const char *ip)
{
	struct sockaddr_in	sin;

	memset(&sin, 0, sizeof(sin));
	sin.sin_family = AF_INET;
	inet_pton(AF_INET, ip, &sin.sin_addr);
	return allow_match(a, (struct sockaddr *)&sin, sizeof(sin));
}

static int
peer6(const struct allow *a, const char *ip)
{
	struct sockaddr_in6	sin6;

	memset(&sin6, 0, sizeof(sin6));
	sin6.sin6_family = AF_INET6;
	inet_pton(AF_INET6, ip, &sin6.sin6_addr);
	return allow_match(a, (struct sockaddr *)&sin6, sizeof(sin6));
}

static void
t_parse(void)
{
	struct allow	a;
	char		err[256], big[ALLOW_TEXT_MAX + 2];
	size_t		i;
	int		rv;

	for (i = 0; i < sizeof(allow_bad) / sizeof(allow_bad[0]); i++) {
		err[0] = '\0';
		rv = allow_parse(&a, allow_bad[i].text, err, sizeof(err));
		tap_refuses(1, rv, err, allow_bad[i].want, allow_bad[i].name);
	}
	memset(big, ' ', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	tap_refuses(1, allow_parse(&a, big, err, sizeof(err)), err,
	    "over", "a value over ALLOW_TEXT_MAX");
	big[0] = '\0';
	for (i = 0; i <= ALLOW_MAX; i++)
		strcat(big, "10.0.0.1 ");
	tap_refuses(1, allow_parse(&a, big, err, sizeof(err)), err,
	    "more than", "more than ALLOW_MAX addresses");

	tap_ok(allow_parse(&a, "127.0.0.1/8 ::1", err, sizeof(err)) == 0 &&
	    a.n == 2 && !a.net[0].v6 && a.net[0].prefix == 8 &&
	    a.net[0].addr[0] == 127 && a.net[0].addr[3] == 0 &&
	    a.net[1].v6 && a.net[1].prefix == 128, "the default list (%s)",
	    err);
	tap_ok(allow_parse(&a, "\t192.0.2.0/24\t 2001:db8::/32  ", err,
	    sizeof(err)) == 0 && a.n == 2, "tabs and spaces around words");
	tap_ok(allow_parse(&a, "::ffff:192.0.2.0/120", err, sizeof(err)) ==
	    0 && a.n == 1 && !a.net[0].v6 && a.net[0].prefix == 24,
	    "an IPv4-mapped prefix is the IPv4 prefix it maps");
	tap_ok(allow_parse(&a, "0.0.0.0/0 ::/0", err, sizeof(err)) == 0 &&
	    a.n == 2, "everyone, said so");
}

static void
t_match(void)
{
	struct allow	a;
	char		err[128], txt[64];
	struct sockaddr_in6	sin6;

	allow_parse(&a, "127.0.0.1/8 ::1", err, sizeof(err));
	tap_ok(peer4(&a, "127.0.0.1") && peer4(&a, "127.255.0.9") &&
	    !peer4(&a, "128.0.0.1") && !peer4(&a, "10.0.0.1"),
	    "127.0.0.1/8 is 127.x");
	tap_ok(peer6(&a, "::1") && !peer6(&a, "::2") &&
	    !peer6(&a, "fe80::1"), "::1 alone");
	tap_ok(peer6(&a, "::ffff:127.0.0.9") && !peer6(&a, "::ffff:10.0.0.1"),
	    "an IPv4-mapped peer is matched as IPv4");
	allow_parse(&a, "127.0.0.1/32", err, sizeof(err));
	tap_ok(peer4(&a, "127.0.0.1") && !peer4(&a, "127.0.0.9"),
	    "127.0.0.1/32 is that address only");
	allow_parse(&a, "192.0.2.128/25 2001:db8:1::/48", err, sizeof(err));
	tap_ok(peer4(&a, "192.0.2.200") && !peer4(&a, "192.0.2.127") &&
	    peer6(&a, "2001:db8:1:ffff::5") && !peer6(&a, "2001:db8:2::5"),
	    "prefixes that end inside an octet or a group");
	allow_parse(&a, "10.1.2.3/0", err, sizeof(err));
	tap_ok(peer4(&a, "203.0.113.1") && !peer6(&a, "2001:db8::1"),
	    "/0 is every IPv4 peer, no IPv6 one");
	tap_ok(!allow_match(&a, NULL, 0) &&
	    !allow_match(&a, (struct sockaddr *)&sin6, 2),
	    "no peer, or a short one, is never allowed");
	memset(&sin6, 0, sizeof(sin6));
	sin6.sin6_family = AF_INET6;
	inet_pton(AF_INET6, "::ffff:127.0.0.9", &sin6.sin6_addr);
	allow_addr_text((struct sockaddr *)&sin6, sizeof(sin6), txt,
	    sizeof(txt));
	TAP_STREQ(txt, "127.0.0.9", "a mapped peer is logged as IPv4");
	allow_addr_text(NULL, 0, txt, sizeof(txt));
	TAP_STREQ(txt, "?", "no peer is logged as ?");
}

static void
t_secret(void)
{
	tap_ok(allow_secret_eq("s3cret-value", 12, "s3cret-value"),
	    "the right secret");
	tap_ok(!allow_secret_eq("s3cret-valuf", 12, "s3cret-value") &&
	    !allow_secret_eq("s3cret", 6, "s3cret-value") &&
	    !allow_secret_eq("s3cret-value-and-more", 21, "s3cret-value") &&
	    !allow_secret_eq("", 0, "s3cret-value"),
	    "a wrong one, a prefix, a longer one, an empty one");
	tap_ok(!allow_secret_eq("", 0, "") && !allow_secret_eq("x", 1, NULL),
	    "nothing is equal to no secret");
	tap_ok(allow_secret_eq("a\0b", 3, "a") == 0,
	    "a NUL does not end the comparison early");
	/* "mmsc:pw" is bW1zYzpwdw== */
	tap_ok(allow_basic_eq("Basic bW1zYzpwdw==", "mmsc", "pw") &&
	    allow_basic_eq("basic   bW1zYzpwdw==  ", "mmsc", "pw"),
	    "Basic credentials, the scheme in any case");
	tap_ok(!allow_basic_eq("Basic bW1zYzpwdx==", "mmsc", "pw") &&
	    !allow_basic_eq("Basic bW1zYzpwdw", "mmsc", "pw") &&
	    !allow_basic_eq("Bearer bW1zYzpwdw==", "mmsc", "pw") &&
	    !allow_basic_eq("BasicbW1zYzpwdw==", "mmsc", "pw") &&
	    !allow_basic_eq("Basic bW1zYzpwdw== extra", "mmsc", "pw") &&
	    !allow_basic_eq("Basic ", "mmsc", "pw") &&
	    !allow_basic_eq(NULL, "mmsc", "pw") &&
	    !allow_basic_eq("Basic Og==", "", ""),
	    "wrong, unpadded, another scheme, glued, trailing words, empty, "
	    "absent, no user");
}

/* Headers as evhttp would hand them over, "Name: value" each. */
static int
framing(const char *h1, const char *h2, const char *h3, char *err,
    size_t errlen)
{
	struct evkeyvalq	 q;
	const char		*h[3] = { h1, h2, h3 };
	char			 name[64];
	int			 i, rv;

	TAILQ_INIT(&q);
	for (i = 0; i < 3 && h[i] != NULL; i++) {
		snprintf(name, sizeof(name), "%.*s",
		    (int)strcspn(h[i], ":"), h[i]);
		evhttp_add_header(&q, name, strchr(h[i], ':') + 2);
	}
	err[0] = '\0';
	rv = hdrcheck_framing(&q, err, errlen);
	evhttp_clear_headers(&q);
	return rv;
}

static void
t_framing(void)
{
	char	err[128];

	tap_ok(framing("Host: x", "Content-Length: 12", NULL, err,
	    sizeof(err)) == 0 && framing("Transfer-Encoding: chunked", NULL,
	    NULL, err, sizeof(err)) == 0 && framing("Host: x", NULL, NULL,
	    err, sizeof(err)) == 0, "one Content-Length, chunked, or none");
	tap_refuses(1, framing("Content-Length: 3", "Content-Length: 6",
	    NULL, err, sizeof(err)), err, "more than one Content-Length",
	    "two different Content-Length");
	tap_refuses(1, framing("Content-Length: 6", "content-length: 6",
	    NULL, err, sizeof(err)), err, "more than one Content-Length",
	    "two equal Content-Length, in any case");
	tap_refuses(1, framing("Content-Length: 6, 6", NULL, NULL, err,
	    sizeof(err)), err, "not a number", "a Content-Length list");
	tap_refuses(1, framing("Content-Length: +6", NULL, NULL, err,
	    sizeof(err)), err, "not a number", "a signed Content-Length");
	tap_refuses(1, framing("Content-Length: ", NULL, NULL, err,
	    sizeof(err)), err, "not a number", "an empty Content-Length");
	tap_refuses(1, framing("Content-Length: 99999999999999999999", NULL,
	    NULL, err, sizeof(err)), err, "not a number",
	    "a Content-Length of 20 digits");
	tap_refuses(1, framing("Content-Length: 6",
	    "Transfer-Encoding: chunked", NULL, err, sizeof(err)), err,
	    "both", "Content-Length with Transfer-Encoding");
	tap_refuses(1, framing("Transfer-Encoding: chunked",
	    "Transfer-Encoding: chunked", NULL, err, sizeof(err)), err,
	    "more than one Transfer-Encoding", "two Transfer-Encoding");
	tap_refuses(1, framing("Transfer-Encoding: gzip, chunked", NULL,
	    NULL, err, sizeof(err)), err, "other than chunked",
	    "a Transfer-Encoding evhttp would not unchunk");
	tap_refuses(1, framing("Transfer-Encoding: chunked ", NULL, NULL,
	    err, sizeof(err)), err, "other than chunked",
	    "chunked with a trailing space");
}

int
main(void)
{
	t_parse();
	t_match();
	t_secret();
	t_framing();
	return tap_done();
}
