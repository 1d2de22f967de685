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
 * Random bytes from getrandom(2) and capability tokens: 128 random bits
 * in lowercase base32 (RFC 4648 alphabet), 26 characters.
 */

#ifndef LM_RAND_H
#define LM_RAND_H

#include <stddef.h>

#define RAND_TOKEN_LEN	26	/* characters, without the NUL */

/* Fill buf with len random bytes; -1 on failure. */
int	rand_bytes(void *buf, size_t len);

/* Write a fresh token (RAND_TOKEN_LEN + 1 bytes with NUL); -1 on failure. */
int	rand_token(char *buf, size_t len);

#endif
