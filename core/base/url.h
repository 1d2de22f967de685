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
 * One URL parser for the carrier and mail URLs (-S smpp://, -K http://,
 * -M smtp://, the MMSC's http://): RFC 3986 by libevent's
 * evhttp_uri_parse(), into fixed buffers, with the part that is wrong
 * named when it refuses. Callers check the scheme, port range and
 * query keys they want.
 */

#ifndef LM_URL_H
#define LM_URL_H

#include <stddef.h>

#define URL_PART_MAX	1024	/* bytes of a path or query */

/* Which part a refused URL has wrong. */
enum url_part {
	URL_BAD_SYNTAX,		/* no scheme://, a fragment, too long */
	URL_BAD_USERINFO,
	URL_BAD_HOST,
	URL_BAD_IPV6,		/* [...] */
	URL_BAD_PORT,
	URL_BAD_PATH		/* or the query */
};

struct url {
	char		scheme[16];	/* as written: compare without case */
	int		has_userinfo;	/* an @ after the authority */
	char		userinfo[256];	/* as written, still %-encoded */
	char		host[256];	/* an IP literal without its [] */
	int		ipv6;		/* the host was an [IP literal] */
	int		port;		/* -1 when absent */
	char		path[URL_PART_MAX];	/* "" when absent */
	int		has_query;
	char		query[URL_PART_MAX];	/* without '?', %-encoded */
	enum url_part	bad;		/* when url_parse() refused it */
};

/*
 * Parse s, an absolute URL with an authority (scheme://host), into u.
 * -1 with the reason in err and u->bad set: syntax, a fragment, an
 * empty port, a part too long for u.
 */
int	url_parse(const char *s, struct url *u, char *err, size_t errlen);

#endif
