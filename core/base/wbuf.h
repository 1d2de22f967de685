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
 * A growable output buffer for the file writers (VRML97, glTF, WBMP) with
 * number formatting that never consults the C locale: a writer run under
 * de_DE must still print "0.5", never "0,5".
 */

#ifndef LM_WBUF_H
#define LM_WBUF_H

#include <stddef.h>
#include <stdint.h>

/* The largest buffer a writer may grow (a face file is well under 1 MiB). */
#define WBUF_MAX	(256u * 1024 * 1024)

/* Most decimals wbuf_fixed() prints. */
#define WBUF_MAX_DECIMALS	9

/*
 * Errors are sticky: after a failed append (out of memory, WBUF_MAX
 * reached, a non-finite number) every later append does nothing and
 * wbuf_failed() is true, so a writer checks once at the end.
 */
struct wbuf {
	uint8_t	*data;
	size_t	 len;
	size_t	 cap;
	int	 failed;
};

void	wbuf_init(struct wbuf *b);
void	wbuf_free(struct wbuf *b);
/* 1 if any append failed since wbuf_init(). */
int	wbuf_failed(const struct wbuf *b);
/* Hand the bytes to the caller (free() them); the buffer is empty again. */
uint8_t	*wbuf_take(struct wbuf *b, size_t *len);
/*
 * The end of a writer that builds a whole output: the bytes to *out as
 * wbuf_take gives them, or, if any append failed, freed and -1.
 */
int	wbuf_finish(struct wbuf *b, uint8_t **out, size_t *len);

void	wbuf_add(struct wbuf *b, const void *p, size_t n);
void	wbuf_addstr(struct wbuf *b, const char *s);
void	wbuf_addc(struct wbuf *b, int c);
/* n copies of byte c (padding). */
void	wbuf_fill(struct wbuf *b, int c, size_t n);
/*
 * The n bytes of s, each byte c that has a string esc[c] replaced by
 * it: an escaping table (HTML, XML) indexed by byte.
 */
void	wbuf_addesc(struct wbuf *b, const char *s, size_t n,
	    const char *const esc[256]);
/*
 * WAP's multi-byte integer (WAP-230 §8.1.2 uintvar, the WBMP header's
 * of WAP-237): 7 bits an octet, most significant first, the top bit
 * set on all but the last.
 */
void	wbuf_uintvar(struct wbuf *b, uint32_t v);
void	wbuf_le32(struct wbuf *b, uint32_t v);
void	wbuf_le16(struct wbuf *b, uint16_t v);
void	wbuf_lef32(struct wbuf *b, float v);
/* Decimal integers. */
void	wbuf_uint(struct wbuf *b, uint64_t v);
void	wbuf_int(struct wbuf *b, int64_t v);

/*
 * v rounded to at most `decimals` digits after the point, trailing zeros
 * and a lone point dropped, "-0" printed as "0": 0.5, -12.25, 3.
 * Fails on non-finite values or when |v| * 10^decimals >= 9e18.
 */
void	wbuf_fixed(struct wbuf *b, double v, int decimals);

/*
 * A float with the fewest significant digits (9 at most, IEEE 754-2008
 * 5.12.2) that read back as the same float: 0.1, 415.911, 1.5e-7;
 * plain notation for exponents -6 to 15. Used where a reader compares
 * numbers exactly (glTF accessor min/max).
 */
void	wbuf_float(struct wbuf *b, float v);

/*
 * Format into a small stack buffer; no floating point conversions here
 * (%f and %g would follow LC_NUMERIC): use wbuf_fixed()/wbuf_float().
 */
void	wbuf_printf(struct wbuf *b, const char *fmt, ...)
	    __attribute__((format(printf, 2, 3)));

#endif
