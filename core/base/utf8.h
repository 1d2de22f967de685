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
 * Strict UTF-8 (RFC 3629 §3-4): no overlong forms, no surrogates
 * (U+D800..U+DFFF), nothing past U+10FFFF. The one decoder every parser
 * and writer shares.
 */
#ifndef LM_UTF8_H
#define LM_UTF8_H

#include <stddef.h>
#include <stdint.h>

/*
 * Decode the code point at s (len bytes available) into *cp; returns
 * its length in bytes (1 to 4), or -1 when s does not start with a
 * whole, strict UTF-8 sequence (or len is 0).
 */
int	utf8_decode(const void *s, size_t len, uint32_t *cp);

/* Offset of the first byte that is not strict UTF-8, or -1 if all are. */
long	utf8_bad(const void *s, size_t len);

/* Code points in s, or -1 when s is not strict UTF-8. */
long	utf8_count(const void *s, size_t len);

/* Encode cp into out (4 bytes); returns the length, 0 if cp is invalid. */
int	utf8_encode(uint32_t cp, char out[4]);

#endif
