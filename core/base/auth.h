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
 * Password and PIN hashing with a memory-hard function: libsodium's
 * crypto_pwhash_str (Argon2id), self-describing strings.
 */

#ifndef LM_AUTH_H
#define LM_AUTH_H

#include <stddef.h>

#define AUTH_HASH_MAX	128	/* crypto_pwhash_STRBYTES */
#define AUTH_SECRET_MAX	256
#define AUTH_TOKEN_HASH_MAX	65	/* 64 hex digits and the NUL */

enum auth_cost {
	AUTH_COST_INTERACTIVE = 0,	/* 64 MiB, the default */
	AUTH_COST_MIN			/* libsodium's minimum: tests only */
};

/* Process-wide start-up (sodium_init); -1 on failure. */
int	auth_init(void);

/* Hash secret into out (AUTH_HASH_MAX bytes); -1 on failure. */
int	auth_hash(const char *secret, enum auth_cost cost, char *out,
	    size_t outlen);

/* 1 if secret matches hash, 0 if not, -1 on a malformed hash. */
int	auth_verify(const char *hash, const char *secret);

/* Constant-time comparison of two NUL-terminated strings. */
int	auth_streq(const char *a, const char *b);

/*
 * The hash kept in place of a random token (sessions, login tokens,
 * e-mail links): BLAKE2b-256 in hex, len at least AUTH_TOKEN_HASH_MAX.
 * A stolen database then holds nothing that signs anyone in. -1 if len
 * is too short.
 */
int	auth_token_hash(const char *token, char *hex, size_t len);

#endif
