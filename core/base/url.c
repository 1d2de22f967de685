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
 * URLs by evhttp_uri_parse() (RFC 3986 §3, strict). libevent says only
 * that a URL is bad; when it is, url_why() names the part, so that a
 * -S or -K typo gets a message that points at it.
 */

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/http.h>

#include "err.h"
#include "url.h"

/* RFC 3986 §2.2, §2.3: unreserved and sub-delims, and the extra ones. */
static int
url_ok_chars(const char *s, size_t n, const char *extra)
{
	size_t	i;

	for (i = 0; i < n; i++) {
		if (s[i] == '%') {
			if (i + 2 >= n ||
			    !isxdigit((unsigned char)s[i + 1]) ||
			    !isxdigit((unsigned char)s[i + 2]))
				return 0;
			i += 2;
		} else if (!isalnum((unsigned char)s[i]) &&
		    strchr("-._~!$&'()*+,;=", s[i]) == NULL &&
		    strchr(extra, s[i]) == NULL)
			return 0;
	}
	return 1;
}

/* 1 when p..end is a port of digits only, 0 to 65535. */
static int
url_port_ok(const char *p, const char *end)
{
	long	v = 0;

	if (p == end)
		return 0;
	for (; p < end; p++) {
		if (!isdigit((unsigned char)*p))
			return 0;
		if ((v = v * 10 + (*p - '0')) > 65535)
			return 0;
	}
	return 1;
}

/* RFC 3986 §3.1: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ). */
static int
url_scheme_ok(const char *s, const char *end)
{
	const char	*c;

	for (c = s; c < end; c++)
		if (!isalpha((unsigned char)*c) && (c == s ||
		    (!isdigit((unsigned char)*c) && strchr("+-.", *c) == NULL)))
			return 0;
	return end > s;
}

/* Why evhttp_uri_parse() refused s, whose authority starts at a. */
static int
url_why(struct url *u, const char *a, char *err, size_t errlen)
{
	const char	*end = a + strcspn(a, "/?#"), *at = NULL, *c, *h;

	for (c = a; c < end; c++)
		if (*c == '@')
			at = c;
	if (at != NULL && !url_ok_chars(a, (size_t)(at - a), ":")) {
		u->bad = URL_BAD_USERINFO;
		return err_set(err, errlen, "bad user information");
	}
	h = at != NULL ? at + 1 : a;
	if (*h == '[') {
		u->bad = URL_BAD_IPV6;
		if ((c = memchr(h, ']', (size_t)(end - h))) == NULL)
			return err_set(err, errlen, "no ] after the IPv6 "
			    "address");
		if (c + 1 < end && (c[1] != ':' || !url_port_ok(c + 2, end))) {
			u->bad = URL_BAD_PORT;
			return err_set(err, errlen, "bad port");
		}
		return err_set(err, errlen, "bad IPv6 address");
	}
	if ((c = memchr(h, ':', (size_t)(end - h))) != NULL &&
	    url_ok_chars(h, (size_t)(c - h), "") && !url_port_ok(c + 1, end)) {
		u->bad = URL_BAD_PORT;
		return err_set(err, errlen, "bad port");
	}
	if (!url_ok_chars(h, (size_t)(end - h), ":")) {
		u->bad = URL_BAD_HOST;
		return err_set(err, errlen, "bad host");
	}
	u->bad = URL_BAD_PATH;
	return err_set(err, errlen, "bad character in the path or query");
}

static int
url_copy(char *dst, size_t len, const char *src)
{
	if (src == NULL)
		src = "";
	return snprintf(dst, len, "%s", src) >= (int)len ? -1 : 0;
}

/* evhttp's parts into u's buffers. */
static int
url_take(struct url *u, const struct evhttp_uri *e, char *err,
    size_t errlen)
{
	const char	*host = evhttp_uri_get_host(e);
	const char	*q = evhttp_uri_get_query(e);
	size_t		 n;

	u->bad = URL_BAD_SYNTAX;
	if (url_copy(u->scheme, sizeof(u->scheme),
	    evhttp_uri_get_scheme(e)) == -1)
		return err_set(err, errlen, "scheme too long");
	u->has_userinfo = evhttp_uri_get_userinfo(e) != NULL;
	u->bad = URL_BAD_USERINFO;
	if (url_copy(u->userinfo, sizeof(u->userinfo),
	    evhttp_uri_get_userinfo(e)) == -1)
		return err_set(err, errlen, "user information too long");
	u->bad = URL_BAD_HOST;
	if (host == NULL)
		return err_set(err, errlen, "not scheme://host");
	if (host[0] == '[') {
		u->ipv6 = 1;
		host++;
	}
	n = strlen(host) - (size_t)u->ipv6;
	if (n >= sizeof(u->host))
		return err_set(err, errlen, "host too long");
	if (n > 0)
		memcpy(u->host, host, n);
	u->host[n] = '\0';
	u->port = evhttp_uri_get_port(e);
	u->bad = URL_BAD_PATH;
	if (url_copy(u->path, sizeof(u->path), evhttp_uri_get_path(e)) == -1)
		return err_set(err, errlen, "path too long");
	u->has_query = q != NULL;
	if (url_copy(u->query, sizeof(u->query), q) == -1)
		return err_set(err, errlen, "query too long");
	if (evhttp_uri_get_fragment(e) != NULL) {
		u->bad = URL_BAD_SYNTAX;
		return err_set(err, errlen, "a #fragment is not allowed");
	}
	return 0;
}

int
url_parse(const char *s, struct url *u, char *err, size_t errlen)
{
	struct evhttp_uri	*e;
	const char		*a, *end;
	int			 rv;

	memset(u, 0, sizeof(*u));
	u->port = -1;
	u->bad = URL_BAD_SYNTAX;
	if ((a = strstr(s, "://")) == NULL || a == s)
		return err_set(err, errlen, "not scheme://host");
	if (!url_scheme_ok(s, a))
		return err_set(err, errlen, "bad scheme");
	a += 3;
	/* RFC 3986 §3.2.3 allows "host:"; none of ours does. */
	end = a + strcspn(a, "/?#");
	if (end > a && end[-1] == ':') {
		u->bad = URL_BAD_PORT;
		return err_set(err, errlen, "bad port: empty");
	}
	if ((e = evhttp_uri_parse(s)) == NULL)
		return url_why(u, a, err, errlen);
	rv = url_take(u, e, err, errlen);
	evhttp_uri_free(e);
	return rv;
}
