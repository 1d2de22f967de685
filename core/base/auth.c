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

/* Argon2id hashing of passwords and PINs through libsodium. */

#include <string.h>

#include <sodium.h>

#include "auth.h"

int
auth_init(void)
{
	return sodium_init() < 0 ? -1 : 0;
}

int
auth_hash(const char *secret, enum auth_cost cost, char *out, size_t outlen)
{
	unsigned long long	ops;
	size_t			mem, len = strlen(secret);

	if (outlen < crypto_pwhash_STRBYTES || len > AUTH_SECRET_MAX)
		return -1;
	if (cost == AUTH_COST_MIN) {
		ops = crypto_pwhash_OPSLIMIT_MIN;
		mem = crypto_pwhash_MEMLIMIT_MIN;
	} else {
		ops = crypto_pwhash_OPSLIMIT_INTERACTIVE;
		mem = crypto_pwhash_MEMLIMIT_INTERACTIVE;
	}
	if (crypto_pwhash_str(out, secret, len, ops, mem) != 0)
		return -1;
	return 0;
}

int
auth_verify(const char *hash, const char *secret)
{
	size_t	len = strlen(secret);

	if (len > AUTH_SECRET_MAX || strncmp(hash, "$argon2", 7) != 0)
		return -1;
	return crypto_pwhash_str_verify(hash, secret, len) == 0 ? 1 : 0;
}

int
auth_streq(const char *a, const char *b)
{
	size_t	la = strlen(a), lb = strlen(b);

	if (la != lb)
		return 0;
	return sodium_memcmp(a, b, la) == 0;
}

int
auth_token_hash(const char *token, char *hex, size_t len)
{
	unsigned char	h[32];

	if (len < AUTH_TOKEN_HASH_MAX)
		return -1;
	/* BLAKE2b: tokens are random, so no salt or stretching is needed. */
	crypto_generichash(h, sizeof(h), (const unsigned char *)token,
	    strlen(token), NULL, 0);
	sodium_bin2hex(hex, len, h, sizeof(h));
	return 0;
}
