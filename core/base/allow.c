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
 * Allow lists of addresses and CIDR prefixes, and shared secrets
 * compared in constant time (core/base/allow.h). No I/O.
 */

#include <sys/socket.h>

#include <netinet/in.h>
#include <arpa/inet.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <sodium.h>

#include "allow.h"
#include "err.h"
#include "mime.h"

#define ALLOW_WORD_MAX	64	/* "ffff:...:ffff/128" and more */
#define ALLOW_SECRET_MAX 256	/* a user or a password, CONF_STR */

/* The prefix length after '/': decimal digits only, 0..max. */
static int
allow_prefix(const char *s, int max)
{
	int	v = 0;

	if (*s == '\0' || strlen(s) > 3 || (s[0] == '0' && s[1] != '\0'))
		return -1;
	for (; *s != '\0'; s++) {
		if (*s < '0' || *s > '9')
			return -1;
		v = v * 10 + (*s - '0');
	}
	return v <= max ? v : -1;
}

/* Zero the host bits: 127.0.0.1/8 is 127.0.0.0/8. */
static void
allow_mask(struct allow_net *n)
{
	int	bytes = n->v6 ? 16 : 4, i;

	for (i = 0; i < bytes; i++) {
		int	keep = n->prefix - i * 8;

		if (keep <= 0)
			n->addr[i] = 0;
		else if (keep < 8)
			n->addr[i] &= (unsigned char)(0xff << (8 - keep));
	}
}

static const unsigned char allow_v4mapped[12] = {
	0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff
};

static int
allow_word(struct allow_net *n, const char *w, size_t len, char *err,
    size_t errlen)
{
	char		 buf[ALLOW_WORD_MAX + 1], *slash;
	struct in_addr	 a4;
	struct in6_addr	 a6;

	if (len > ALLOW_WORD_MAX)
		return err_set(err, errlen, "\"%.*s...\" is too long", 16, w);
	memcpy(buf, w, len);
	buf[len] = '\0';
	memset(n, 0, sizeof(*n));
	if ((slash = strchr(buf, '/')) != NULL)
		*slash++ = '\0';
	if (inet_pton(AF_INET, buf, &a4) == 1) {
		memcpy(n->addr, &a4, 4);
		n->prefix = 32;
	} else if (inet_pton(AF_INET6, buf, &a6) == 1) {
		n->v6 = 1;
		memcpy(n->addr, &a6, 16);
		n->prefix = 128;
	} else
		return err_set(err, errlen, "\"%s\" is not a numeric IPv4 or "
		    "IPv6 address", buf);
	if (slash != NULL && (n->prefix = allow_prefix(slash,
	    n->prefix)) == -1)
		return err_set(err, errlen, "\"%s/%s\": the prefix must be 0 "
		    "to %d", buf, slash, n->v6 ? 128 : 32);
	/* ::ffff:a.b.c.d/p is a.b.c.d/(p - 96), as peers are matched. */
	if (n->v6 && n->prefix >= 96 && memcmp(n->addr, allow_v4mapped,
	    sizeof(allow_v4mapped)) == 0) {
		memmove(n->addr, n->addr + 12, 4);
		memset(n->addr + 4, 0, 12);
		n->v6 = 0;
		n->prefix -= 96;
	}
	allow_mask(n);
	return 0;
}

int
allow_parse(struct allow *a, const char *spec, char *err, size_t errlen)
{
	const char	*p = spec;
	size_t		 len;

	memset(a, 0, sizeof(*a));
	if (strlen(spec) > ALLOW_TEXT_MAX)
		return err_set(err, errlen, "over %d octets", ALLOW_TEXT_MAX);
	for (;;) {
		p += strspn(p, " \t");
		if (*p == '\0')
			break;
		len = strcspn(p, " \t");
		if (a->n == ALLOW_MAX)
			return err_set(err, errlen, "more than %d addresses",
			    ALLOW_MAX);
		if (allow_word(&a->net[a->n], p, len, err, errlen) == -1)
			return -1;
		a->n++;
		p += len;
	}
	if (a->n == 0)
		return err_set(err, errlen, "no address");
	return 0;
}

static int
allow_in(const struct allow_net *n, const unsigned char *addr, int v6)
{
	int	full = n->prefix / 8, rest = n->prefix % 8;

	if (n->v6 != v6 || memcmp(n->addr, addr, (size_t)full) != 0)
		return 0;
	return rest == 0 || ((addr[full] ^ n->addr[full]) &
	    (0xff << (8 - rest))) == 0;
}

/* The peer as 4 or 16 octets; v4-mapped IPv6 as IPv4. -1: neither. */
static int
allow_peer(const struct sockaddr *sa, size_t len, unsigned char out[16])
{
	const struct sockaddr_in	*s4;
	const struct sockaddr_in6	*s6;

	if (sa == NULL)
		return -1;
	if (sa->sa_family == AF_INET && len >= sizeof(*s4)) {
		s4 = (const struct sockaddr_in *)(const void *)sa;
		memcpy(out, &s4->sin_addr, 4);
		return 0;
	}
	if (sa->sa_family != AF_INET6 || len < sizeof(*s6))
		return -1;
	s6 = (const struct sockaddr_in6 *)(const void *)sa;
	if (memcmp(&s6->sin6_addr, allow_v4mapped,
	    sizeof(allow_v4mapped)) == 0) {
		memcpy(out, (const unsigned char *)&s6->sin6_addr + 12, 4);
		return 0;
	}
	memcpy(out, &s6->sin6_addr, 16);
	return 1;
}

int
allow_match(const struct allow *a, const struct sockaddr *sa, size_t len)
{
	unsigned char	addr[16];
	int		v6, i;

	if ((v6 = allow_peer(sa, len, addr)) == -1)
		return 0;
	for (i = 0; i < a->n; i++)
		if (allow_in(&a->net[i], addr, v6))
			return 1;
	return 0;
}

void
allow_addr_text(const struct sockaddr *sa, size_t len, char *out,
    size_t outsz)
{
	unsigned char	addr[16];
	int		v6;

	if (outsz == 0)
		return;
	if ((v6 = allow_peer(sa, len, addr)) == -1 ||
	    inet_ntop(v6 ? AF_INET6 : AF_INET, addr, out,
	    (socklen_t)outsz) == NULL)
		snprintf(out, outsz, "?");
}

int
allow_secret_eq(const void *given, size_t glen, const char *want)
{
	unsigned char	h1[crypto_generichash_BYTES];
	unsigned char	h2[crypto_generichash_BYTES];

	if (want == NULL || *want == '\0' || sodium_init() < 0)
		return 0;
	/* Equal-length digests: neither the length nor the content leaks. */
	crypto_generichash(h1, sizeof(h1), given, glen, NULL, 0);
	crypto_generichash(h2, sizeof(h2), (const unsigned char *)want,
	    strlen(want), NULL, 0);
	return sodium_memcmp(h1, h2, sizeof(h1)) == 0;
}

int
allow_basic_eq(const char *authorization, const char *user,
    const char *pass)
{
	char	 plain[2 * ALLOW_SECRET_MAX + 2], *b64;
	size_t	 n, glen;
	int	 ok;

	if (authorization == NULL || user == NULL || pass == NULL ||
	    *user == '\0' || strncasecmp(authorization, "Basic", 5) != 0 ||
	    (authorization[5] != ' ' && authorization[5] != '\t'))
		return 0;
	authorization += 5 + strspn(authorization + 5, " \t");
	glen = strcspn(authorization, " \t");
	if (authorization[glen + strspn(authorization + glen, " \t")] != '\0')
		return 0;
	n = (size_t)snprintf(plain, sizeof(plain), "%s:%s", user, pass);
	if (n >= sizeof(plain) || (b64 = malloc(MIME_B64_LEN(n) + 1)) ==
	    NULL)
		return 0;
	b64[mime_base64(plain, n, b64)] = '\0';
	ok = allow_secret_eq(authorization, glen, b64);
	sodium_memzero(plain, sizeof(plain));
	free(b64);
	return ok;
}
