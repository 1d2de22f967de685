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

/* Random bytes and capability tokens (core/base/rand.h). */

#include <sys/random.h>

#include <errno.h>
#include <stdint.h>

#include "rand.h"

int
rand_bytes(void *buf, size_t len)
{
	uint8_t	*p = buf;
	ssize_t	 n;

	while (len > 0) {
		n = getrandom(p, len, 0);
		if (n == -1 && errno == EINTR)
			continue;
		if (n <= 0)
			return -1;
		p += n;
		len -= (size_t)n;
	}
	return 0;
}

int
rand_token(char *buf, size_t len)
{
	static const char	 alpha[] = "abcdefghijklmnopqrstuvwxyz234567";
	uint8_t			 raw[17];
	unsigned int		 acc = 0, bits = 0;
	size_t			 i, o = 0;

	if (len < RAND_TOKEN_LEN + 1 || rand_bytes(raw, 16) == -1)
		return -1;
	raw[16] = 0;
	for (i = 0; i < 17 && o < RAND_TOKEN_LEN; i++) {
		acc = (acc << 8) | raw[i];
		bits += 8;
		while (bits >= 5 && o < RAND_TOKEN_LEN) {
			buf[o++] = alpha[(acc >> (bits - 5)) & 31];
			bits -= 5;
		}
	}
	buf[o] = '\0';
	return 0;
}
