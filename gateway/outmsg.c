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

/* What goes out to a phone, decided without I/O (gateway/outmsg.h). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "err.h"
#include "gsm.h"
#include "outmsg.h"
#include "url.h"

static int
outmsg_has(const char *hay, const char *needle)
{
	size_t	n = strlen(needle);

	for (; hay != NULL && *hay != '\0'; hay++)
		if (strncasecmp(hay, needle, n) == 0)
			return 1;
	return 0;
}

const char *
outmsg_channel(const char *channel, const char *accept,
    const char *user_agent)
{
	if (strcmp(channel, "sms") != 0 && strcmp(channel, "wappush") != 0 &&
	    strcmp(channel, "mms") != 0)
		return channel;
	if (accept == NULL && user_agent == NULL)
		return channel;
	if (outmsg_has(accept, "application/vnd.wap.mms-message"))
		return "mms";
	if (outmsg_has(accept, "text/vnd.wap.wml") ||
	    outmsg_has(accept, "application/vnd.wap.") ||
	    outmsg_has(accept, "application/vnd.wap.xhtml+xml"))
		return "wappush";
	return "sms";
}

long
outmsg_backoff(int attempts, int min, int max)
{
	long	d = min > 0 ? min : 1;
	int	i;

	for (i = 1; i < attempts && d < max; i++)
		d *= 2;
	return d > max ? max : d;
}

/* Cut s to at most n bytes, not inside a UTF-8 sequence. */
static size_t
outmsg_cut(const char *s, size_t n)
{
	size_t	len = strlen(s);

	if (len <= n)
		return len;
	while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80)
		n--;
	return n;
}

void
outmsg_link_text(const char *from, const char *text, const char *url,
    char *out, size_t len)
{
	char		head[96];
	const char	*who = from != NULL && *from != '\0' ? from : "a friend";
	size_t		room, n, fixed;
	long		septets;
	int		ucs2;

	/* A long sender (an e-mail address) is cut at a character. */
	snprintf(head, sizeof(head), "LiveMail from %.*s: \"",
	    (int)outmsg_cut(who, 60), who);
	/* One SMS: 160 septets, or 70 UCS-2 units when the text needs it. */
	ucs2 = gsm_choose(text, strlen(text)) == GSM_CODING_UCS2 ||
	    gsm_choose(head, strlen(head)) == GSM_CODING_UCS2;
	room = ucs2 ? 70 : 160;
	septets = (long)strlen(head) + 3 + (long)strlen(url);
	n = septets < (long)room ? room - (size_t)septets : 0;
	if (n < 8)
		n = 8;	/* a few words even if it takes two SMS */
	/* The link is never cut: the words give way to it in out. */
	fixed = strlen(head) + strlen("...\" ") + strlen(url) + 1;
	if (len <= fixed) {
		snprintf(out, len, "%s", url);
		return;
	}
	if (n > len - fixed)
		n = len - fixed;
	/* Bytes are an upper bound of characters: cut by characters. */
	if (strlen(text) > n) {
		n = outmsg_cut(text, n > 3 ? n - 3 : n);
		snprintf(out, len, "%s%.*s...\" %s", head, (int)n, text, url);
	} else
		snprintf(out, len, "%s%s\" %s", head, text, url);
}


int
outmsg_url_parse(const char *url, struct outmsg_url *u, char *err,
    size_t errlen)
{
	struct url	 p;
	const char	*c;

	memset(u, 0, sizeof(*u));
	for (c = url; *c != '\0'; c++)
		if ((unsigned char)*c <= ' ' || *c == 0x7f)
			return err_set(err, errlen, "white space or a control "
			    "character in the URL");
	if (strncasecmp(url, "http://", 7) != 0)
		return err_set(err, errlen, "not an http:// URL");
	if (url_parse(url, &p, err, errlen) == -1)
		return -1;
	/* Basic credentials as written (RFC 7617): USER:PASS. */
	if (p.has_userinfo && (strchr(p.userinfo, ':') == NULL ||
	    snprintf(u->auth, sizeof(u->auth), "%s", p.userinfo) >=
	    (int)sizeof(u->auth)))
		return err_set(err, errlen, "user information is not "
		    "USER:PASS");
	if (p.host[0] == '\0')
		return err_set(err, errlen, "no host");
	if (p.ipv6)
		return err_set(err, errlen, "an [IPv6] host is not supported");
	if (snprintf(u->host, sizeof(u->host), "%s", p.host) >=
	    (int)sizeof(u->host))
		return err_set(err, errlen, "host too long");
	if (p.port != -1 && (p.port < 1 || p.port > 65535))
		return err_set(err, errlen, "bad port");
	u->port = p.port != -1 ? p.port : 80;
	if (snprintf(u->path, sizeof(u->path), "%s%s%s", p.path[0] ? p.path :
	    "/", p.has_query ? "?" : "", p.query) >= (int)sizeof(u->path))
		return err_set(err, errlen, "path too long");
	return 0;
}
