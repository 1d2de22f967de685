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

/* base64 for MIME bodies and RFC 2047 encoded-words; header tokens. */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "mime.h"
#include "wbuf.h"

static const char mime_b64[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

size_t
mime_base64(const void *src, size_t n, char *out)
{
	const uint8_t	*p = src;
	size_t		 i, o = 0;
	uint32_t	 v;

	for (i = 0; i + 2 < n; i += 3) {
		v = (uint32_t)p[i] << 16 | (uint32_t)p[i + 1] << 8 | p[i + 2];
		out[o++] = mime_b64[v >> 18];
		out[o++] = mime_b64[(v >> 12) & 63];
		out[o++] = mime_b64[(v >> 6) & 63];
		out[o++] = mime_b64[v & 63];
	}
	if (i < n) {
		v = (uint32_t)p[i] << 16;
		if (i + 1 < n)
			v |= (uint32_t)p[i + 1] << 8;
		out[o++] = mime_b64[v >> 18];
		out[o++] = mime_b64[(v >> 12) & 63];
		out[o++] = i + 1 < n ? mime_b64[(v >> 6) & 63] : '=';
		out[o++] = '=';
	}
	return o;
}

long
mime_base64_decode(const char *p, size_t n, uint8_t *out, size_t max)
{
	uint32_t	v = 0;
	size_t		i, o = 0;
	int		k = 0, pad = 0, c;

	for (i = 0; i < n; i++) {
		c = (unsigned char)p[i];
		if (c == '\r' || c == '\n' || c == ' ' || c == '\t')
			continue;
		if (c == '=') {
			pad++;
			continue;
		}
		if (pad > 0)
			return -1;
		if (c >= 'A' && c <= 'Z')
			c -= 'A';
		else if (c >= 'a' && c <= 'z')
			c = c - 'a' + 26;
		else if (c >= '0' && c <= '9')
			c = c - '0' + 52;
		else if (c == '+')
			c = 62;
		else if (c == '/')
			c = 63;
		else
			return -1;
		v = v << 6 | (uint32_t)c;
		if (++k == 4) {
			if (o + 3 > max)
				return -1;
			out[o++] = (uint8_t)(v >> 16);
			out[o++] = (uint8_t)(v >> 8);
			out[o++] = (uint8_t)v;
			v = 0;
			k = 0;
		}
	}
	/* A last group of 2 or 3 characters: 1 or 2 octets. */
	if (k == 1 || pad > 2 || (pad > 0 && k + pad != 4))
		return -1;
	if (k > 1) {
		if (o + (size_t)(k - 1) > max)
			return -1;
		v <<= 6 * (4 - k);
		out[o++] = (uint8_t)(v >> 16);
		if (k == 3)
			out[o++] = (uint8_t)(v >> 8);
	}
	return (long)o;
}

void
mime_base64_lines(struct wbuf *b, const void *src, size_t len, size_t cols)
{
	const uint8_t	*p = src;
	char		 line[76];
	size_t		 i, n, per;

	if (cols < 4 || cols > sizeof(line))
		cols = sizeof(line);
	per = cols / 4 * 3;
	for (i = 0; i < len; i += n) {
		n = len - i < per ? len - i : per;
		wbuf_add(b, line, mime_base64(p + i, n, line));
		wbuf_addstr(b, "\r\n");
	}
}

int
mime_tchar(int c)
{
	return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
	    (c >= 'A' && c <= 'Z') || (c != '\0' &&
	    strchr("!#$%&'*+-.^_`|~", c) != NULL);
}

const char *
mime_ows(const char *p, const char *end)
{
	while (p < end && (*p == ' ' || *p == '\t'))
		p++;
	return p;
}
