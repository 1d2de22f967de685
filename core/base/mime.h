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
 * MIME content transfer encodings shared by e-mail (msg/mail) and MM7
 * (msg/mm7): base64 (RFC 2045 §6.8); the header token syntax shared by
 * multipart.c and web/negotiate.c. Multipart bodies are multipart.h.
 */
#ifndef LM_MIME_H
#define LM_MIME_H

#include <stddef.h>
#include <stdint.h>

struct wbuf;

/* Length of the base64 of n octets, without line breaks. */
#define MIME_B64_LEN(n)	(((n) + 2) / 3 * 4)

/* The base64 of n octets at p into out (MIME_B64_LEN(n) bytes); its length. */
size_t	mime_base64(const void *p, size_t n, char *out);

/*
 * The base64 of len octets appended to b in lines of at most cols
 * characters (a multiple of 4, 76 at most by RFC 2045 §6.8), each ended
 * by CRLF; the last line too.
 */
void	mime_base64_lines(struct wbuf *b, const void *p, size_t len,
	    size_t cols);

/*
 * Decode the base64 of n characters at p (RFC 2045 §6.8: line breaks
 * and blanks skipped, '=' padding only at the end) into out, which
 * holds max octets; the length decoded, or -1 on any other character,
 * misplaced padding, a stray final character or more than max octets.
 */
long	mime_base64_decode(const char *p, size_t n, uint8_t *out, size_t max);

/* RFC 7230 §3.2.6 tchar: what a header token or a bare value holds. */
int	mime_tchar(int c);

/* p past optional white space (RFC 7230 §3.2.3 OWS), at most to end. */
const char *mime_ows(const char *p, const char *end);

#endif
