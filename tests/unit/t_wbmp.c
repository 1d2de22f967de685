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
 * Unit tests of core/media/wbmp.c: the header bytes, bit order and padding,
 * dithering keeps the grey level, the reader round-trips and refuses
 * every malformed header.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "tap.h"
#include "wbmp.h"

static struct image
gray(int w, int h, int ch, int v)
{
	struct image	im;

	if (image_alloc(&im, w, h, ch) == -1)
		exit(1);
	memset(im.px, v, im.stride * (size_t)h);
	return im;
}

/* The fraction of white pixels in a parsed image's rectangle. */
static double
white(const struct image *im, int x0, int y0, int w, int h)
{
	int	x, y, n = 0;

	for (y = y0; y < y0 + h; y++)
		for (x = x0; x < x0 + w; x++)
			n += im->px[(size_t)y * im->stride + (size_t)x] == 255;
	return (double)n / (w * h);
}

static void
refuse(const char *bytes, size_t len, const char *want, const char *name)
{
	struct image	im;
	char		err[256] = "";
	int		rv = wbmp_parse(bytes, len, &im, err, sizeof(err));

	tap_refuses(im.px == NULL, rv, err, want, name);
	if (rv == 0)
		image_free(&im);
}

int
main(void)
{
	struct image	 im, back;
	uint8_t		*out;
	size_t		 len, i;
	char		 err[256];
	double		 f, maxdev = 0;
	int		 ok, x, y, rv;

	im = gray(13, 5, 1, 255);
	rv = wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	tap_ok(rv == 0 && len == 4 + 2 * 5 && memcmp(out, "\0\0\x0d\x05", 4)
	    == 0, "13x5: header 00 00 0d 05 and 2 bytes a row");
	for (i = 4, ok = rv == 0; ok && i < len; i += 2)
		ok = out[i] == 0xff && out[i + 1] == 0xf8;
	tap_ok(ok, "white is 1, most significant bit first, pad bits 0");
	free(out);
	image_free(&im);

	im = gray(200, 3, 3, 0);
	rv = wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	tap_ok(rv == 0 && len == 5 + 25 * 3 && memcmp(out,
	    "\0\0\x81\x48\x03", 5) == 0, "width 200 as the multi-byte 81 48");
	for (i = 5, ok = rv == 0; ok && i < len; i++)
		ok = out[i] == 0;
	tap_ok(ok, "black is 0");
	free(out);
	image_free(&im);

	/* A horizontal ramp: the local share of white follows the grey. */
	if (image_alloc(&im, 256, 64, 3) == -1)
		return 1;
	for (y = 0; y < 64; y++)
		for (x = 0; x < 256; x++)
			memset(im.px + (size_t)y * im.stride + (size_t)x * 3,
			    x, 3);
	rv = wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	tap_ok(rv == 0 && wbmp_parse(out, len, &back, err, sizeof(err)) == 0 &&
	    back.w == 256 && back.h == 64, "dithered ramp parses back");
	for (x = 0; rv == 0 && x < 256; x += 32) {
		f = white(&back, x, 0, 32, 64) - (x + 15.5) / 255;
		if (f < 0)
			f = -f;
		if (f > maxdev)
			maxdev = f;
	}
	tap_ok(maxdev < 0.03, "every 32-column band keeps its grey level "
	    "(worst %.3f)", maxdev);
	tap_ok(white(&back, 0, 0, 8, 64) < 0.05 &&
	    white(&back, 248, 0, 8, 64) > 0.95, "the ends stay black and "
	    "white");
	free(out);
	image_free(&back);
	rv = wbmp_encode(&im, WBMP_F_THRESHOLD, &out, &len, err, sizeof(err));
	tap_ok(rv == 0 && wbmp_parse(out, len, &back, err, sizeof(err)) == 0 &&
	    white(&back, 0, 0, 128, 64) == 0 &&
	    white(&back, 128, 0, 128, 64) == 1, "WBMP_F_THRESHOLD cuts at 128");
	free(out);
	image_free(&back);
	image_free(&im);

	im = gray(40, 40, 1, 64);
	wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	wbmp_parse(out, len, &back, err, sizeof(err));
	f = white(&back, 0, 0, 40, 40);
	tap_ok(f > 0.22 && f < 0.28, "grey 64 dithers to 25 %% white (%.3f)",
	    f);
	free(out);
	image_free(&back);
	image_free(&im);

	im = gray(16, 16, 4, 0);
	for (y = 0; y < 16; y++)
		for (x = 0; x < 8; x++)
			im.px[(size_t)y * im.stride + (size_t)x * 4 + 3] = 255;
	wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	wbmp_parse(out, len, &back, err, sizeof(err));
	tap_ok(white(&back, 0, 0, 8, 16) == 0 && white(&back, 8, 0, 8, 16) == 1,
	    "RGBA: transparent is white, opaque black stays black");
	free(out);
	image_free(&back);
	image_free(&im);

	im = gray(2, 2, 2, 255);
	tap_ok(wbmp_encode(&im, 0, &out, &len, err, sizeof(err)) == 0 &&
	    len == 6 && out[4] == 0xc0 && out[5] == 0xc0, "gray + alpha");
	free(out);
	image_free(&im);
	memset(&im, 0, sizeof(im));
	tap_ok(wbmp_encode(&im, 0, &out, &len, err, sizeof(err)) == -1 &&
	    out == NULL, "refuses an empty image");

	rv = wbmp_parse("\0\0\x03\x02\xa0\x40", 6, &back, err, sizeof(err));
	tap_ok(rv == 0 && back.w == 3 && back.h == 2 && back.channels == 1 &&
	    memcmp(back.px, "\xff\x00\xff\x00\xff\x00", 6) == 0,
	    "parses a hand-made 3x2 file");
	if (rv == 0)
		image_free(&back);
	refuse("", 0, "empty", "an empty file");
	refuse("\x01\0\x01\x01\x80", 5, "type 1", "type 1");
	refuse("\0\x80\x01\x01\x80", 5, "extension headers", "extension "
	    "headers");
	refuse("\0\0\x01", 3, "truncated", "a missing height");
	refuse("\0\0\x81", 3, "truncated", "a cut multi-byte width");
	refuse("\0\0\x81\x80\x80\x80\x01\x01", 8, "overlong",
	    "a five-byte integer");
	refuse("\0\0\0\x01", 4, "out of range", "width 0");
	refuse("\0\0\x81\x80\x01\x01", 6, "out of range", "width 16385");
	refuse("\0\0\xc0\x80\x00\x01", 6, "out of range",
	    "width 1048576");
	refuse("\0\0\xc0\x00\xc0\x00", 6, "want 8388608",
	    "8192x8192 without data, before allocating");
	refuse("\0\0\x02\x02\xc0", 5, "want 2", "short data");
	refuse("\0\0\x02\x02\xc0\xc0\x00", 7, "want 2", "trailing data");
	refuse("\x80", 1, "truncated", "a cut type");
	return tap_done();
}
