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
 * Fuzz target: core/base/allow.c, carrier-allow values. An accepted
 * list has 1 to ALLOW_MAX entries, each with a prefix in range and no
 * host bits; a refusal always says why. Each accepted list is matched
 * against an IPv4, an IPv6 and an IPv4-mapped peer.
 */

#include <sys/socket.h>

#include <netinet/in.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "allow.h"

int	fuzz_valid;	/* the parser took the input (standalone.c counts) */
int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static void
fuzz_allow_check(const struct allow *a)
{
	struct sockaddr_in	sin;
	struct sockaddr_in6	sin6;
	int			i, j, bytes;

	if (a->n < 1 || a->n > ALLOW_MAX)
		abort();
	for (i = 0; i < a->n; i++) {
		bytes = a->net[i].v6 ? 16 : 4;
		if (a->net[i].prefix < 0 || a->net[i].prefix > bytes * 8)
			abort();
		for (j = 0; j < 16; j++) {
			int keep = a->net[i].prefix - j * 8;
			unsigned m = keep >= 8 ? 0xff : keep <= 0 ? 0 :
			    (0xff << (8 - keep)) & 0xff;

			if (j >= bytes ? a->net[i].addr[j] != 0 :
			    (a->net[i].addr[j] & ~m) != 0)
				abort();	/* host bits left */
		}
	}
	memset(&sin, 0, sizeof(sin));
	sin.sin_family = AF_INET;
	sin.sin_addr.s_addr = htonl(0x7f000009);
	(void)allow_match(a, (struct sockaddr *)&sin, sizeof(sin));
	memset(&sin6, 0, sizeof(sin6));
	sin6.sin6_family = AF_INET6;
	sin6.sin6_addr.s6_addr[15] = 1;
	(void)allow_match(a, (struct sockaddr *)&sin6, sizeof(sin6));
	sin6.sin6_addr.s6_addr[10] = sin6.sin6_addr.s6_addr[11] = 0xff;
	sin6.sin6_addr.s6_addr[12] = 127;
	if (allow_match(a, (struct sockaddr *)&sin6, sizeof(sin6)) !=
	    allow_match(a, (struct sockaddr *)&(struct sockaddr_in){
	    .sin_family = AF_INET, .sin_addr.s_addr = htonl(0x7f000001) },
	    sizeof(struct sockaddr_in)))
		abort();	/* a mapped peer is its IPv4 address */
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct allow	 a;
	char		*s, err[256];

	if (size > ALLOW_TEXT_MAX + 16 || (s = malloc(size + 1)) == NULL)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	err[0] = '\0';
	if (allow_parse(&a, s, err, sizeof(err)) == 0) {
		fuzz_valid = 1;
		fuzz_allow_check(&a);
	} else if (err[0] == '\0')
		abort();	/* a refusal always says why */
	free(s);
	return 0;
}
