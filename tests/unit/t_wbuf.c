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

/* Unit tests of core/base/wbuf.c: growth, the sticky error, number output. */

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "wbuf.h"

static char	out[128];

static const char *
fixed(double v, int dec)
{
	struct wbuf	b;

	wbuf_init(&b);
	wbuf_fixed(&b, v, dec);
	snprintf(out, sizeof(out), "%.*s%s", (int)b.len, (char *)b.data,
	    wbuf_failed(&b) ? "(failed)" : "");
	wbuf_free(&b);
	return out;
}

static const char *
flt(float v)
{
	struct wbuf	b;

	wbuf_init(&b);
	wbuf_float(&b, v);
	snprintf(out, sizeof(out), "%.*s%s", (int)b.len, (char *)b.data,
	    wbuf_failed(&b) ? "(failed)" : "");
	wbuf_free(&b);
	return out;
}

/* A comma-decimal locale if the system has one; NULL otherwise. */
static const char *
comma_locale(void)
{
	static const char	*names[] = {
		"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8",
		"nl_NL.UTF-8", "ru_RU.UTF-8", NULL
	};
	int			 i;

	for (i = 0; names[i] != NULL; i++)
		if (setlocale(LC_ALL, names[i]) != NULL)
			return names[i];
	return NULL;
}

/* An escaping table replaces its bytes and copies the rest as they are. */
static void
test_addesc(void)
{
	static const char *const esc[256] = {
		['&'] = "&amp;", ['<'] = "&lt;", ['\0'] = "\\0",
	};
	struct wbuf	 b;

	wbuf_init(&b);
	wbuf_addesc(&b, "a<b & c", 7, esc);
	wbuf_addesc(&b, "", 0, esc);
	wbuf_addesc(&b, "<<", 2, esc);
	wbuf_addesc(&b, "x\0y", 3, esc);
	wbuf_addc(&b, '\0');
	tap_ok(!wbuf_failed(&b) && strcmp((char *)b.data,
	    "a&lt;b &amp; c&lt;&lt;x\\0y") == 0, "addesc: %s",
	    (char *)b.data);
	wbuf_free(&b);
}

int
main(void)
{
	struct wbuf	 b;
	uint8_t		*p;
	size_t		 len, i;
	uint32_t	 seed = 12345, u;
	float		 f, back;
	int		 bad = 0, shown = 0;
	const char	*loc;

	test_addesc();
	wbuf_init(&b);
	for (i = 0; i < 100000; i++)
		wbuf_addstr(&b, "0123456789");
	tap_ok(!wbuf_failed(&b) && b.len == 1000000, "grows to 1 MB");
	p = wbuf_take(&b, &len);
	tap_ok(p != NULL && len == 1000000 && memcmp(p + 999990,
	    "0123456789", 10) == 0, "take hands over the bytes");
	free(p);
	tap_ok(b.data == NULL && b.len == 0, "take empties the buffer");
	p = wbuf_take(&b, &len);
	tap_ok(p != NULL && len == 0, "an empty buffer takes as 0 bytes");
	free(p);

	wbuf_init(&b);
	wbuf_fill(&b, 'x', WBUF_MAX);
	wbuf_addc(&b, 'y');
	tap_ok(wbuf_failed(&b) && b.len == WBUF_MAX, "WBUF_MAX is a hard "
	    "limit and the error sticks");
	wbuf_free(&b);

	wbuf_init(&b);
	wbuf_le32(&b, 0x46546c67u);
	wbuf_le16(&b, 0x0102);
	wbuf_lef32(&b, 1.0f);
	tap_ok(b.len == 10 && memcmp(b.data, "glTF\x02\x01\x00\x00\x80\x3f",
	    10) == 0, "little-endian integers and floats");
	wbuf_free(&b);

	wbuf_init(&b);
	wbuf_int(&b, -9223372036854775807LL - 1);
	wbuf_addc(&b, ' ');
	wbuf_uint(&b, 18446744073709551615ULL);
	wbuf_printf(&b, " %s=%d", "n", 42);
	tap_ok(b.len == strlen("-9223372036854775808 18446744073709551615 "
	    "n=42") && memcmp(b.data, "-9223372036854775808 "
	    "18446744073709551615 n=42", b.len) == 0, "integers, printf");
	wbuf_free(&b);

	TAP_STREQ(fixed(0.5, 3), "0.5", "fixed 0.5");
	TAP_STREQ(fixed(-12.25, 3), "-12.25", "fixed -12.25");
	TAP_STREQ(fixed(3, 3), "3", "fixed 3 has no point");
	TAP_STREQ(fixed(-0.0001, 3), "0", "fixed -0.0001 is 0, never -0");
	TAP_STREQ(fixed(1.23456, 3), "1.235", "fixed rounds");
	TAP_STREQ(fixed(-0.0015, 2), "0", "fixed -0.0015 at 2 decimals");
	TAP_STREQ(fixed(0.000123456789, 9), "0.000123457",
	    "fixed 9 decimals");
	TAP_STREQ(fixed(1e12, 3), "1000000000000", "fixed 1e12");
	TAP_STREQ(fixed(NAN, 3), "(failed)", "fixed NaN fails");
	TAP_STREQ(fixed(INFINITY, 3), "(failed)", "fixed inf fails");
	TAP_STREQ(fixed(1e17, 3), "(failed)", "fixed beyond 9e18 fails");

	TAP_STREQ(flt(0), "0", "float 0");
	TAP_STREQ(flt(-0.0f), "0", "float -0");
	TAP_STREQ(flt(1), "1", "float 1");
	TAP_STREQ(flt(0.5f), "0.5", "float 0.5");
	TAP_STREQ(flt(-256), "-256", "float -256");
	TAP_STREQ(flt(0.1f), "0.1", "float 0.1 (shortest)");
	TAP_STREQ(flt(1e20f), "1e20", "float 1e20");
	TAP_STREQ(flt(1.5e-7f), "1.5e-7", "float 1.5e-7");
	TAP_STREQ(flt(16777217.0f), "16777216", "float 2^24 + 1 is 2^24");
	TAP_STREQ(flt(1e-45f), "1e-45", "float smallest subnormal");
	TAP_STREQ(flt(1.0f / 3), "0.33333334", "float 1/3 (eight)");
	TAP_STREQ(flt(109.4886245727539f), "109.488625",
	    "float that needs nine");
	TAP_STREQ(flt(FLT_MAX), "3.4028235e38", "float FLT_MAX");
	TAP_STREQ(flt(NAN), "(failed)", "float NaN fails");

	/* Every float (random bit patterns) reads back as itself. */
	for (i = 0; i < 100000; i++) {
		seed = seed * 1103515245u + 12345u;
		u = seed ^ (seed >> 13) * 2654435761u;
		memcpy(&f, &u, sizeof(f));
		if (!isfinite(f))
			continue;
		flt(f);
		back = strtof(out, NULL);
		if (memcmp(&back, &f, sizeof(f)) != 0 && !(f == 0 &&
		    back == 0)) {
			if (shown++ < 5)
				tap_diag("%a printed %s, read %a", f, out,
				    back);
			bad++;
		}
	}
	tap_ok(bad == 0, "100000 random floats round-trip (%d did not)", bad);

	if ((loc = comma_locale()) != NULL) {
		TAP_STREQ(fixed(-12.25, 3), "-12.25",
		    "fixed ignores LC_NUMERIC");
		TAP_STREQ(flt(0.5f), "0.5", "float ignores LC_NUMERIC");
		tap_diag("locale %s", loc);
		setlocale(LC_ALL, "C");
	} else
		tap_diag("no comma-decimal locale installed; the formatter "
		    "never calls the C library's float formatting anyway");
	return tap_done();
}
