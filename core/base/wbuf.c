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
 * Growable output buffer and locale-free number formatting for the
 * writers: integers and fixed-point decimals are built digit by digit.
 */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wbuf.h"

/* Powers of ten that a double holds exactly. */
static const double wbuf_p10[] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

void
wbuf_init(struct wbuf *b)
{
	memset(b, 0, sizeof(*b));
}

void
wbuf_free(struct wbuf *b)
{
	free(b->data);
	memset(b, 0, sizeof(*b));
}

int
wbuf_failed(const struct wbuf *b)
{
	return b->failed;
}

uint8_t *
wbuf_take(struct wbuf *b, size_t *len)
{
	uint8_t	*p;

	if (b->data == NULL && !b->failed)
		b->data = malloc(1);	/* an empty result is not an error */
	p = b->data;
	*len = b->len;
	memset(b, 0, sizeof(*b));
	return p;
}

int
wbuf_finish(struct wbuf *b, uint8_t **out, size_t *len)
{
	if (b->failed) {
		wbuf_free(b);
		return -1;
	}
	*out = wbuf_take(b, len);
	return 0;
}

/* Make room for n more bytes; 0 or -1 (and the buffer marked failed). */
static int
wbuf_reserve(struct wbuf *b, size_t n)
{
	uint8_t	*p;
	size_t	 cap;

	if (b->failed)
		return -1;
	if (n > WBUF_MAX - b->len) {
		b->failed = 1;
		return -1;
	}
	if (b->len + n <= b->cap)
		return 0;
	cap = b->cap ? b->cap : 4096;
	while (cap < b->len + n)
		cap = cap > WBUF_MAX / 2 ? WBUF_MAX : cap * 2;
	if ((p = realloc(b->data, cap)) == NULL) {
		b->failed = 1;
		return -1;
	}
	b->data = p;
	b->cap = cap;
	return 0;
}

void
wbuf_add(struct wbuf *b, const void *p, size_t n)
{
	if (n == 0 || wbuf_reserve(b, n) == -1)
		return;
	memcpy(b->data + b->len, p, n);
	b->len += n;
}

void
wbuf_addstr(struct wbuf *b, const char *s)
{
	wbuf_add(b, s, strlen(s));
}

void
wbuf_addesc(struct wbuf *b, const char *s, size_t n,
    const char *const esc[256])
{
	size_t	i, run = 0;

	/* Unescaped runs go in whole, so plain text costs one copy. */
	for (i = 0; i < n; i++) {
		const char	*e = esc[(unsigned char)s[i]];

		if (e == NULL)
			continue;
		wbuf_add(b, s + run, i - run);
		wbuf_addstr(b, e);
		run = i + 1;
	}
	wbuf_add(b, s + run, n - run);
}

void
wbuf_uintvar(struct wbuf *b, uint32_t v)
{
	uint8_t	o[5];
	int	n = 0, i;

	do {
		o[n++] = v & 0x7F;
		v >>= 7;
	} while (v != 0);
	for (i = n - 1; i >= 0; i--)
		wbuf_addc(b, o[i] | (i ? 0x80 : 0));
}

void
wbuf_addc(struct wbuf *b, int c)
{
	uint8_t	ch = (uint8_t)c;

	wbuf_add(b, &ch, 1);
}

void
wbuf_fill(struct wbuf *b, int c, size_t n)
{
	if (n == 0 || wbuf_reserve(b, n) == -1)
		return;
	memset(b->data + b->len, c, n);
	b->len += n;
}

void
wbuf_le32(struct wbuf *b, uint32_t v)
{
	uint8_t	p[4];

	p[0] = v & 0xff;
	p[1] = (v >> 8) & 0xff;
	p[2] = (v >> 16) & 0xff;
	p[3] = (v >> 24) & 0xff;
	wbuf_add(b, p, 4);
}

void
wbuf_le16(struct wbuf *b, uint16_t v)
{
	uint8_t	p[2];

	p[0] = v & 0xff;
	p[1] = (v >> 8) & 0xff;
	wbuf_add(b, p, 2);
}

void
wbuf_lef32(struct wbuf *b, float v)
{
	uint32_t	u;

	memcpy(&u, &v, sizeof(u));
	wbuf_le32(b, u);
}

void
wbuf_uint(struct wbuf *b, uint64_t v)
{
	char	tmp[24];
	size_t	i = sizeof(tmp);

	do {
		tmp[--i] = (char)('0' + v % 10);
		v /= 10;
	} while (v != 0);
	wbuf_add(b, tmp + i, sizeof(tmp) - i);
}

void
wbuf_int(struct wbuf *b, int64_t v)
{
	if (v < 0) {
		wbuf_addc(b, '-');
		wbuf_uint(b, (uint64_t)0 - (uint64_t)v);
	} else
		wbuf_uint(b, (uint64_t)v);
}

void
wbuf_fixed(struct wbuf *b, double v, int decimals)
{
	char		 frac[WBUF_MAX_DECIMALS];
	double		 s;
	uint64_t	 r, scale;
	int		 i, n;

	if (decimals < 0)
		decimals = 0;
	if (decimals > WBUF_MAX_DECIMALS)
		decimals = WBUF_MAX_DECIMALS;
	s = v * wbuf_p10[decimals];
	if (!isfinite(s) || fabs(s) >= 9e18) {
		b->failed = 1;
		return;
	}
	s = round(fabs(s));
	r = (uint64_t)s;
	if (r == 0) {
		wbuf_addc(b, '0');
		return;
	}
	if (v < 0)
		wbuf_addc(b, '-');
	scale = (uint64_t)wbuf_p10[decimals];
	wbuf_uint(b, r / scale);
	r %= scale;
	for (i = decimals - 1; i >= 0; i--) {
		frac[i] = (char)('0' + r % 10);
		r /= 10;
	}
	for (n = decimals; n > 0 && frac[n - 1] == '0'; n--)
		;
	if (n > 0) {
		wbuf_addc(b, '.');
		wbuf_add(b, frac, (size_t)n);
	}
}

/* a * 10^k for k in about -60..60, with a few ulps of error at most. */
static double
wbuf_scale10(double a, int k)
{
	while (k > 22) {
		a *= 1e22;
		k -= 22;
	}
	while (k < -22) {
		a /= 1e22;
		k += 22;
	}
	return k >= 0 ? a * wbuf_p10[k] : a / wbuf_p10[-k];
}

/*
 * a rounded to p significant digits: *m in [10^(p-1), 10^p) with
 * a ~= *m * 10^(*e - p + 1).
 */
static void
wbuf_digits(double a, int p, uint64_t *m, int *e)
{
	uint64_t	lo = (uint64_t)wbuf_p10[p - 1];

	*e = (int)floor(log10(a));
	*m = (uint64_t)round(wbuf_scale10(a, p - 1 - *e));
	/* log10() may be off by one near powers of ten. */
	if (*m < lo) {
		(*e)--;
		*m = (uint64_t)round(wbuf_scale10(a, p - 1 - *e));
	}
	if (*m >= 10 * lo) {
		(*e)++;
		*m = (uint64_t)round(wbuf_scale10(a, p - 1 - *e));
	}
}

void
wbuf_float(struct wbuf *b, float f)
{
	char		 dig[9];
	double		 a = f, ulp, cand;
	uint64_t	 m;
	int		 e, i, nd, p;

	if (!isfinite(a)) {
		b->failed = 1;
		return;
	}
	if (a == 0) {
		wbuf_addc(b, '0');
		return;
	}
	if (a < 0) {
		wbuf_addc(b, '-');
		a = -a;
	}
	/*
	 * The fewest significant digits (at most 9, which always do) whose
	 * value lies clearly within half a float ulp of a, so that any
	 * correctly rounding reader gets a back: 0.1f prints as 0.1.
	 */
	ulp = fmin((double)nextafterf((float)a, INFINITY) - a,
	    a - (double)nextafterf((float)a, 0));
	for (p = 1; p < 9; p++) {
		wbuf_digits(a, p, &m, &e);
		cand = wbuf_scale10((double)m, e - p + 1);
		if (fabs(cand - a) < 0.45 * ulp)
			break;
	}
	if (p == 9)
		wbuf_digits(a, 9, &m, &e);
	for (i = p - 1; i >= 0; i--) {
		dig[i] = (char)('0' + m % 10);
		m /= 10;
	}
	for (nd = p; nd > 1 && dig[nd - 1] == '0'; nd--)
		;
	if (e >= -6 && e <= 15) {
		if (e < 0) {
			wbuf_addstr(b, "0.");
			wbuf_fill(b, '0', (size_t)(-e - 1));
			wbuf_add(b, dig, (size_t)nd);
			return;
		}
		for (i = 0; i <= e; i++)
			wbuf_addc(b, i < nd ? dig[i] : '0');
		if (nd > e + 1) {
			wbuf_addc(b, '.');
			wbuf_add(b, dig + e + 1, (size_t)(nd - e - 1));
		}
		return;
	}
	wbuf_addc(b, dig[0]);
	if (nd > 1) {
		wbuf_addc(b, '.');
		wbuf_add(b, dig + 1, (size_t)(nd - 1));
	}
	wbuf_addc(b, 'e');
	wbuf_int(b, e);
}

void
wbuf_printf(struct wbuf *b, const char *fmt, ...)
{
	va_list	ap;
	int	n;

	if (b->failed)
		return;
	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0) {
		b->failed = 1;
		return;
	}
	/* One more byte for vsnprintf's NUL, which len does not count. */
	if (wbuf_reserve(b, (size_t)n + 1) == -1)
		return;
	va_start(ap, fmt);
	vsnprintf((char *)b->data + b->len, (size_t)n + 1, fmt, ap);
	va_end(ap);
	b->len += (size_t)n;
}
