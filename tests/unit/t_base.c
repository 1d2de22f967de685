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
 * Unit tests of the helpers of core/base that every library shares:
 * err.h, utf8.h (RFC 3629), clock.h and mime.h (RFC 4648 §10 vectors).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "clock.h"
#include "err.h"
#include "mime.h"
#include "tap.h"
#include "utf8.h"
#include "wbuf.h"

static void
t_err(void)
{
	char	buf[8];

	tap_ok(err_set(buf, sizeof(buf), "n=%d", 42) == -1 &&
	    strcmp(buf, "n=42") == 0, "err_set formats and returns -1");
	tap_ok(err_set(buf, sizeof(buf), "%s", "much too long") == -1 &&
	    strcmp(buf, "much to") == 0, "err_set cuts at the buffer");
	tap_ok(err_set(NULL, 0, "x") == -1, "err_set takes no buffer");
	tap_ok(err_code(7, buf, sizeof(buf), "c") == 7 &&
	    strcmp(buf, "c") == 0, "err_code returns its code");
}

static const struct {
	const char	*in;
	size_t		 len;
	int		 n;		/* utf8_decode's answer */
	uint32_t	 cp;
	const char	*what;
} utf8_cases[] = {
	{ "A", 1, 1, 0x41, "ASCII" },
	{ "\xc3\xa9", 2, 2, 0xe9, "two bytes" },
	{ "\xe2\x82\xac", 3, 3, 0x20ac, "three bytes" },
	{ "\xf0\x9f\x98\x80", 4, 4, 0x1f600, "four bytes" },
	{ "\xf4\x8f\xbf\xbf", 4, 4, 0x10ffff, "U+10FFFF" },
	{ "\xc0\x80", 2, -1, 0, "overlong NUL (C0 80)" },
	{ "\xc1\xbf", 2, -1, 0, "overlong two bytes (C1)" },
	{ "\xe0\x80\x80", 3, -1, 0, "overlong three bytes" },
	{ "\xf0\x80\x80\x80", 4, -1, 0, "overlong four bytes" },
	{ "\xed\xa0\x80", 3, -1, 0, "surrogate U+D800" },
	{ "\xed\xbf\xbf", 3, -1, 0, "surrogate U+DFFF" },
	{ "\xf4\x90\x80\x80", 4, -1, 0, "past U+10FFFF" },
	{ "\xf5\x80\x80\x80", 4, -1, 0, "F5 lead byte" },
	{ "\x80", 1, -1, 0, "lone continuation byte" },
	{ "\xc3", 1, -1, 0, "truncated sequence" },
	{ "\xe2\x28\xa1", 3, -1, 0, "bad continuation byte" },
	{ "", 0, -1, 0, "empty input" },
};

static void
t_utf8(void)
{
	uint32_t	cp, c;
	char		out[4];
	size_t		i;
	int		n, bad = 0;

	for (i = 0; i < sizeof(utf8_cases) / sizeof(utf8_cases[0]); i++) {
		cp = 0;
		n = utf8_decode(utf8_cases[i].in, utf8_cases[i].len, &cp);
		tap_ok(n == utf8_cases[i].n && (n < 0 ||
		    cp == utf8_cases[i].cp), "utf8_decode: %s",
		    utf8_cases[i].what);
	}
	tap_ok(utf8_bad("ok \xc3\xa9 \xed\xa0\x80", 9) == 6,
	    "utf8_bad: the offset of the first bad byte");
	tap_ok(utf8_bad("h\xc3\xa9llo", 6) == -1, "utf8_bad: -1 when all good");
	tap_ok(utf8_count("h\xc3\xa9llo", 6) == 5, "utf8_count: code points");
	tap_ok(utf8_count("h\xc3", 2) == -1, "utf8_count: -1 on bad input");
	for (c = 0; c <= 0x10ffff; c++) {
		n = utf8_encode(c, out);
		if (c >= 0xd800 && c <= 0xdfff) {
			bad += n != 0;
			continue;
		}
		if (n == 0 || utf8_decode(out, (size_t)n, &cp) != n || cp != c)
			bad++;
	}
	tap_ok(bad == 0, "utf8_encode and utf8_decode agree on every code "
	    "point, surrogates refused (%d wrong)", bad);
	tap_ok(utf8_encode(0x110000, out) == 0, "utf8_encode: past U+10FFFF");
}

static void
t_clock(void)
{
	int64_t	ms0 = clock_mono_ms(), us0 = clock_mono_us(), us1;
	double	s0 = clock_mono_sec();
	int	back = 0, i;

	for (i = 0; i < 100000; i++) {
		us1 = clock_mono_us();
		back += us1 < us0;
		us0 = us1;
	}
	tap_ok(back == 0, "clock_mono_us never goes back");
	tap_ok(clock_mono_ms() >= ms0 && clock_mono_sec() >= s0,
	    "ms and seconds move on");
	tap_ok(llabs(clock_mono_ms() - (int64_t)(clock_mono_sec() * 1000)) < 50,
	    "ms and seconds read the same clock");
}

/* mime_base64_decode(): the lines back, and what it refuses. */
static void
t_base64_decode(const struct wbuf *b, const uint8_t *in, size_t len)
{
	static const char *const	 bad[] = { "Zm9v!", "Zm9vY", "Zm=9v",
					    "Zg===", "Z===", "Zm9vYg=x" };
	uint8_t				 out[128];
	long				 n;
	size_t				 i;

	n = mime_base64_decode((const char *)b->data, b->len, out,
	    sizeof(out));
	tap_ok(n == (long)len && memcmp(out, in, len) == 0,
	    "base64 lines decode back to the 100 octets");
	tap_ok(mime_base64_decode("Zm9vYg==", 8, out, 4) == 4 &&
	    memcmp(out, "foob", 4) == 0 && mime_base64_decode("Zm9vYmE", 7,
	    out, 5) == 5 && memcmp(out, "fooba", 5) == 0,
	    "padding optional at the end, never past the buffer");
	tap_ok(mime_base64_decode("Zm9vYmFy", 8, out, 5) == -1,
	    "refuses output over its buffer");
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
		tap_ok(mime_base64_decode(bad[i], strlen(bad[i]), out,
		    sizeof(out)) == -1, "refuses base64 \"%s\"", bad[i]);
}

static void
t_mime(void)
{
	static const char *const vec[][2] = {	/* RFC 4648 §10 */
		{ "", "" }, { "f", "Zg==" }, { "fo", "Zm8=" },
		{ "foo", "Zm9v" }, { "foob", "Zm9vYg==" },
		{ "fooba", "Zm9vYmE=" }, { "foobar", "Zm9vYmFy" },
	};
	struct wbuf	b;
	uint8_t		in[100];
	char		out[16];
	size_t		i, n, lines = 0, longest = 0, run = 0;

	for (i = 0; i < sizeof(vec) / sizeof(vec[0]); i++) {
		n = mime_base64(vec[i][0], strlen(vec[i][0]), out);
		tap_ok(n == strlen(vec[i][1]) && memcmp(out, vec[i][1], n) == 0,
		    "base64 of \"%s\" is \"%s\"", vec[i][0], vec[i][1]);
	}
	for (i = 0; i < sizeof(in); i++)
		in[i] = (uint8_t)i;
	wbuf_init(&b);
	mime_base64_lines(&b, in, sizeof(in), 76);
	for (i = 0; i < b.len; i++)
		if (b.data[i] == '\r' && i + 1 < b.len && b.data[i + 1] == '\n') {
			lines++;
			longest = run > longest ? run : longest;
			run = 0;
			i++;
		} else
			run++;
	tap_ok(!wbuf_failed(&b) && lines == 2 && longest == 76 && run == 0 &&
	    b.len == MIME_B64_LEN(sizeof(in)) + 2 * lines,
	    "100 octets in lines of 76, each ended by CRLF");
	t_base64_decode(&b, in, sizeof(in));
	wbuf_free(&b);
}

int
main(void)
{
	t_err();
	t_utf8();
	t_clock();
	t_mime();
	return tap_done();
}
