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
 * Who may talk to a door: allow lists of IPv4 and IPv6 addresses and
 * CIDR prefixes (RFC 4632, RFC 4291 §2.3) parsed from a configuration
 * value, matched against a peer's address, and shared secrets compared
 * in constant time. No I/O.
 */

#ifndef LM_ALLOW_H
#define LM_ALLOW_H

#include <stddef.h>

#define ALLOW_MAX	32	/* entries in one list */
#define ALLOW_TEXT_MAX	1024	/* octets of the value */

struct allow_net {
	int		v6;		/* 0: IPv4 in addr[0..3] */
	unsigned char	addr[16];	/* network order, no host bits */
	int		prefix;		/* 0..32 or 0..128 */
};

struct allow {
	struct allow_net	net[ALLOW_MAX];
	int			n;
};

/*
 * Parse spec, addresses and ADDRESS/PREFIX separated by spaces or tabs
 * ("127.0.0.1/8 ::1"): numeric only, host bits of a prefix must be zero,
 * at most ALLOW_MAX of them, at least one. -1 with err naming the word.
 */
int	allow_parse(struct allow *, const char *spec, char *err,
	    size_t errlen);

/*
 * 1 when the address (a struct sockaddr_in or sockaddr_in6 of len
 * octets) is in the list, else 0. An IPv4-mapped IPv6 address
 * (::ffff:a.b.c.d) is taken as the IPv4 address it carries.
 */
struct sockaddr;
int	allow_match(const struct allow *, const struct sockaddr *,
	    size_t len);

/* The peer's numeric address as text, for logs ("?" when unknown). */
void	allow_addr_text(const struct sockaddr *, size_t len, char *out,
	    size_t outsz);

/*
 * 1 when given (glen octets) equals want, compared in time that does
 * not depend on where they differ: both are hashed (BLAKE2b) and the
 * digests compared with sodium_memcmp(). 0 when want is empty.
 */
int	allow_secret_eq(const void *given, size_t glen, const char *want);

/*
 * 1 when an Authorization header's value is "Basic" and the base64 of
 * "user:pass" (RFC 7617 §2), compared as allow_secret_eq() does (the
 * expected credentials are encoded, the given ones never decoded).
 */
int	allow_basic_eq(const char *authorization, const char *user,
	    const char *pass);

#endif
