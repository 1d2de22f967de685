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
 * Unit tests of core/media/photo_probe.c and photo.c: every format the
 * decoder takes, EXIF orientations, and every refusal (too small, too
 * large, too many bytes, truncated, corrupt, empty, not an image).
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <libavutil/log.h>

#include "exif.h"
#include "image.h"
#include "photo.h"
#include "photo_probe.h"
#include "tap.h"
#include "testfile.h"

/* The quadrants of tests/data/photo/make-photos.sh. */
static const uint8_t quad[4][3] = {
	{ 220, 30, 30 }, { 30, 200, 30 }, { 30, 30, 220 }, { 230, 220, 40 }
};

static uint8_t *
slurp(const char *name, size_t *len)
{
	char	*buf = testfile_photo(name, len);

	if (buf == NULL)
		tap_diag("cannot read %s", name);
	return (uint8_t *)buf;
}

/* The mean colour of a 5x5 patch centred on (x, y). */
static void
patch(const struct image *im, int x, int y, double c[3])
{
	int	dx, dy, k;

	c[0] = c[1] = c[2] = 0;
	for (dy = -2; dy <= 2; dy++)
		for (dx = -2; dx <= 2; dx++)
			for (k = 0; k < 3; k++)
				c[k] += im->px[(size_t)(y + dy) * im->stride +
				    (size_t)(x + dx) * 3 + k] / 25.0;
}

/* Do the quadrant centres of im match want[4] within tol? */
static int
quadrants(const struct image *im, const uint8_t want[4][3], double tol)
{
	double	c[3];
	int	q, k, ok = 1;

	for (q = 0; q < 4; q++) {
		patch(im, q % 2 ? 3 * im->w / 4 : im->w / 4,
		    q / 2 ? 3 * im->h / 4 : im->h / 4, c);
		for (k = 0; k < 3; k++)
			if (fabs(c[k] - want[q][k]) > tol) {
				ok = 0;
				tap_diag("quadrant %d channel %d: %.1f, want "
				    "%d", q, k, c[k], want[q][k]);
			}
	}
	return ok;
}

static void
decodes(const char *name, enum photo_format fmt, const uint8_t want[4][3],
    double tol, const char *what)
{
	struct photo_info	 info;
	struct image		 im;
	char			 err[256];
	uint8_t			*buf;
	size_t			 len;
	int			 r;

	buf = slurp(name, &len);
	r = photo_decode(buf, len, &im, &info, err, sizeof(err));
	tap_ok(r == PHOTO_OK && info.format == fmt && im.w == 64 &&
	    im.h == 48 && im.channels == 3 && quadrants(&im, want, tol),
	    "decodes %s (%s)", name, what);
	if (r != PHOTO_OK)
		tap_diag("%s", err);
	image_free(&im);
	free(buf);
}

static void
refuses(const void *buf, size_t len, int want_r, const char *want,
    const char *name)
{
	struct image	im;
	char		err[256] = "";
	int		r;

	r = photo_decode(buf, len, &im, NULL, err, sizeof(err));
	tap_ok(r == want_r && im.px == NULL && strstr(err, want) != NULL,
	    "refuses %s", name);
	if (!(r == want_r && strstr(err, want) != NULL))
		tap_diag("r %d err \"%s\", want \"%s\"", r, err, want);
	image_free(&im);
}

/* The file, with byte `at` set to `to` when at is not NOPOKE, is refused. */
#define NOPOKE	SIZE_MAX
static void
refuses_file(const char *file, size_t at, uint8_t to, const char *want,
    const char *name)
{
	uint8_t	*buf;
	size_t	 len;

	buf = slurp(file, &len);
	if (at != NOPOKE)
		buf[at] = to;
	refuses(buf, len, PHOTO_ERR_INPUT, want, name);
	free(buf);
}

/* Every prefix of the file is refused, and nothing is allocated. */
static void
truncations(const char *file, size_t step, size_t keep)
{
	struct image	 im;
	uint8_t		*buf, *cut;
	size_t		 len, k;
	int		 ok = 1;

	buf = slurp(file, &len);
	for (k = 0; k + keep < len; k += step) {
		cut = malloc(k + 1);
		memcpy(cut, buf, k);
		if (photo_decode(cut, k, &im, NULL, NULL, 0) != PHOTO_ERR_INPUT)
			ok = 0;
		image_free(&im);
		free(cut);
	}
	tap_ok(ok, "every truncation of %s is refused", file);
	free(buf);
}

/* A 4-quadrant test card of colours quad[], w x h. */
static void
card(struct image *im, int w, int h)
{
	int	x, y, q;

	image_alloc(im, w, h, 3);
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			q = (y >= h / 2) * 2 + (x >= w / 2);
			memcpy(im->px + (size_t)y * im->stride + (size_t)x * 3,
			    quad[q], 3);
		}
}

/* Insert an APP1 Exif segment with the orientation after SOI. */
static uint8_t *
with_orientation(const uint8_t *jpg, size_t len, int o, int big,
    size_t *outlen)
{
	static const uint8_t	 le[] = { 'I', 'I', 42, 0, 8, 0, 0, 0, 1, 0,
				    0x12, 0x01, 3, 0, 1, 0, 0, 0, 0, 0, 0, 0,
				    0, 0, 0, 0 };
	static const uint8_t	 be[] = { 'M', 'M', 0, 42, 0, 0, 0, 8, 0, 1,
				    0x01, 0x12, 0, 3, 0, 0, 0, 1, 0, 0, 0, 0,
				    0, 0, 0, 0 };
	uint8_t			*out, *p;
	size_t			 seg = 2 + 6 + sizeof(le);

	out = malloc(len + 2 + seg);
	memcpy(out, jpg, 2);
	p = out + 2;
	*p++ = 0xff;
	*p++ = 0xe1;
	*p++ = (uint8_t)(seg >> 8);
	*p++ = (uint8_t)seg;
	memcpy(p, "Exif\0\0", 6);
	p += 6;
	memcpy(p, big ? be : le, sizeof(le));
	p[big ? 19 : 18] = (uint8_t)o;
	p += sizeof(le);
	memcpy(p, jpg + 2, len - 2);
	*outlen = len + 2 + seg;
	return out;
}

static double
psnr(const struct image *a, const struct image *b)
{
	double	se = 0, d;
	int	x, y;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w * a->channels; x++) {
			d = a->px[(size_t)y * a->stride + x] -
			    b->px[(size_t)y * b->stride + x];
			se += d * d;
		}
	se /= (double)a->w * a->h * a->channels;
	return se == 0 ? 99 : 10 * log10(255.0 * 255.0 / se);
}

static void
test_formats(void)
{
	static const uint8_t	 white_left[4][3] = {
		{ 255, 255, 255 }, { 30, 200, 30 }, { 255, 255, 255 },
		{ 230, 220, 40 }
	};
	uint8_t			 gray[4][3];
	struct photo_info	 info;
	uint8_t			*buf;
	size_t			 len;
	char			 err[256];
	int			 q;
	size_t			 i;
	const struct {
		enum photo_format	 fmt;
		const char		*file;
		const uint8_t		(*want)[3];
		double			 tol;
		const char		*name;
	} card[] = {
#define DECODES(f, file, want, tol, name)	{ f, file, want, tol, name },
#include "t_photo_decodes.def"
#undef DECODES
	};

	for (q = 0; q < 4; q++)
		gray[q][0] = gray[q][1] = gray[q][2] = (uint8_t)lround(0.299 *
		    quad[q][0] + 0.587 * quad[q][1] + 0.114 * quad[q][2]);
	for (i = 0; i < sizeof(card) / sizeof(card[0]); i++)
		decodes(card[i].file, card[i].fmt, card[i].want, card[i].tol,
		    card[i].name);

	buf = slurp("jpeg-progressive.jpg", &len);
	tap_ok(photo_probe(buf, len, &info, err, sizeof(err)) == 0 &&
	    info.progressive && info.components == 3 && info.depth == 8,
	    "probe: progressive JPEG, 3 components");
	free(buf);
	buf = slurp("jpeg-cmyk.jpg", &len);
	tap_ok(photo_probe(buf, len, &info, err, sizeof(err)) == 0 &&
	    info.components == 4, "probe: CMYK JPEG has 4 components");
	free(buf);
	buf = slurp("png-rgba16.png", &len);
	tap_ok(photo_probe(buf, len, &info, err, sizeof(err)) == 0 &&
	    info.alpha && info.depth == 16 && info.width == 64 &&
	    info.height == 48, "probe: 16-bit RGBA PNG 64x48");
	free(buf);
	TAP_STREQ(photo_probe_format_name(PHOTO_FORMAT_WEBP), "WebP",
	    "format names");
}

/*
 * Orientation n shows the stored quadrants TL TR BL BR (0 1 2 3) in
 * this order (Exif 2.32 table 4.6.4).
 */
static const int orient_quads[9][4] = {
	[1] = { 0, 1, 2, 3 }, [2] = { 1, 0, 3, 2 }, [3] = { 3, 2, 1, 0 },
	[4] = { 2, 3, 0, 1 }, [5] = { 0, 2, 1, 3 }, [6] = { 2, 0, 3, 1 },
	[7] = { 3, 1, 2, 0 }, [8] = { 1, 3, 0, 2 },
};

static void
test_orientation(void)
{
	struct photo_info	 info;
	struct image		 src, im, up;
	uint8_t			*jpg, *ex, *a, *b;
	uint8_t			 want[4][3];
	size_t			 len, exlen, alen, blen;
	char			 err[256];
	int			 o, q, r, ok;

	card(&src, 64, 40);
	photo_encode_jpeg(&src, 95, &jpg, &len, err, sizeof(err));
	for (o = 1; o <= 8; o++) {
		ex = with_orientation(jpg, len, o, o % 2, &exlen);
		for (q = 0; q < 4; q++)
			memcpy(want[q], quad[orient_quads[o][q]], 3);
		r = photo_decode(ex, exlen, &im, &info, err, sizeof(err));
		ok = r == 0 && info.orientation == o &&
		    im.w == (o >= 5 ? 40 : 64) && im.h == (o >= 5 ? 64 : 40) &&
		    info.display_w == im.w && info.display_h == im.h &&
		    quadrants(&im, want, 14);
		tap_ok(ok, "EXIF orientation %d (%s) comes out as displayed",
		    o, o % 2 ? "II" : "MM");
		image_free(&im);
		free(ex);
	}
	free(jpg);
	image_free(&src);
	tap_ok(photo_orient(&src, 9, &im) == -1, "orientation 9 refused");

	/* A portrait stored on its side with orientation 6, as phones do. */
	a = slurp("astronaut-192-exif6.jpg", &alen);
	b = slurp("astronaut-256.jpg", &blen);
	photo_decode(a, alen, &im, &info, err, sizeof(err));
	photo_decode(b, blen, &src, NULL, err, sizeof(err));
	photo_scale(&src, 192, 192, &up);
	tap_ok(info.orientation == 6 && im.w == 192 && psnr(&im, &up) > 24,
	    "phone portrait with orientation 6 is upright (PSNR %.1f dB)",
	    psnr(&im, &up));
	image_free(&im);
	image_free(&src);
	image_free(&up);
	free(a);
	free(b);
}

static void
test_refusals(void)
{
	static const uint8_t	 jpeg_sof[] = {
		0xff, 0xd8, 0xff, 0xc0, 0, 11, 8, 0x10, 0x00, 0x10, 0x01, 1,
		1, 0x11, 0, 0xff, 0xda, 0, 8, 1, 1, 0, 0, 63, 0, 0, 0xff, 0xd9
	};
	uint8_t			 hdr[64], *buf, *big;
	size_t			 len;

	refuses(NULL, 0, PHOTO_ERR_INPUT, "empty", "an empty file");
	refuses("", 0, PHOTO_ERR_INPUT, "empty", "zero bytes");
	refuses_file("not-an-image.txt", NOPOKE, 0, "not an image",
	    "a text file");
	refuses_file("too-small.png", NOPOKE, 0, "16x16", "a 16x16 photo");
	refuses_file("bomb-100000.png", NOPOKE, 0, "100000x100000",
	    "a PNG header claiming 100000x100000");
	refuses("\xff\xd8", 2, PHOTO_ERR_INPUT, "truncated JPEG",
	    "a bare JPEG SOI");
	refuses("\x89PNG", 4, PHOTO_ERR_INPUT, "truncated PNG",
	    "half a PNG signature");
	refuses("RIFF\x10\0\0\0WAVEfmt ", 16, PHOTO_ERR_INPUT, "not WebP",
	    "a RIFF WAVE file");

	/* A JPEG frame header of 4097 x 256, and of 256 x 16. */
	memcpy(hdr, jpeg_sof, sizeof(jpeg_sof));
	refuses(hdr, sizeof(jpeg_sof), PHOTO_ERR_INPUT, "4097x4096",
	    "a JPEG of 4097x4096");
	hdr[7] = 0;
	hdr[8] = 16;
	hdr[9] = 1;
	hdr[10] = 0;
	refuses(hdr, sizeof(jpeg_sof), PHOTO_ERR_INPUT, "256x16",
	    "a JPEG of 256x16");
	hdr[7] = hdr[8] = 0;
	refuses(hdr, sizeof(jpeg_sof), PHOTO_ERR_INPUT, "256x0",
	    "a JPEG of height 0 (DNL)");
	hdr[3] = 0xc9;
	refuses(hdr, sizeof(jpeg_sof), PHOTO_ERR_INPUT, "arithmetic",
	    "arithmetic-coded JPEG");

	/* BMP info header of 5000 x -5000 (top-down). */
	memset(hdr, 0, sizeof(hdr));
	memcpy(hdr, "BM", 2);
	hdr[10] = 54;
	hdr[14] = 40;
	hdr[18] = 0x88;
	hdr[19] = 0x13;
	hdr[22] = 0x78;
	hdr[23] = 0xec;
	hdr[24] = hdr[25] = 0xff;
	hdr[28] = 24;
	refuses(hdr, 54, PHOTO_ERR_INPUT, "5000x5000", "a BMP of 5000x5000");
	/* GIF logical screen 32 x 4097. */
	memcpy(hdr, "GIF89a\x20\x00\x01\x10\x00\x00\x00,", 14);
	refuses(hdr, 14, PHOTO_ERR_INPUT, "truncated GIF",
	    "a GIF cut after its screen");

	/* Over 10 MB: refused before the decoder sees a byte. */
	buf = slurp("png-rgb.png", &len);
	big = calloc(1, PHOTO_MAX_BYTES + 1);
	memcpy(big, buf, len);
	refuses(big, PHOTO_MAX_BYTES + 1, PHOTO_ERR_INPUT, "at most 10485760",
	    "a file of 10 MB + 1 byte");
	free(big);

	/* Corrupt: a bit flipped in the PNG image data fails its CRC. */
	buf[len - 20] ^= 0x10;
	refuses(buf, len, PHOTO_ERR_INPUT, "corrupt PNG",
	    "a PNG with a flipped bit");
	free(buf);
	refuses_file("jpeg-baseline.jpg", 3, 0x00, "corrupt JPEG",
	    "a JPEG with garbage after SOI");
	buf = slurp("jpeg-baseline.jpg", &len);
	memset(buf + len / 2, 0xff, 16);	/* markers in the scan */
	refuses(buf, len, PHOTO_ERR_INPUT, "corrupt JPEG",
	    "a JPEG with garbage in the scan");
	free(buf);
	refuses_file("webp-lossless.webp", 20, 0, "VP8L", "a WebP with a bad "
	    "VP8L header");
	buf = slurp("gif.gif", &len);
	buf[13 + (buf[10] & 0x80 ? 3 << ((buf[10] & 7) + 1) : 0)] = 0x42;
	refuses(buf, len, PHOTO_ERR_INPUT, "corrupt GIF", "a GIF with an "
	    "unknown block");
	free(buf);
	refuses_file("bmp-24.bmp", 14, 20, "corrupt BMP", "a BMP with a bad "
	    "header size");

	truncations("jpeg-baseline.jpg", 1, 0);
	truncations("jpeg-progressive.jpg", 1, 0);
	truncations("png-palette.png", 1, 0);
	truncations("png-rgba16.png", 1, 0);
	truncations("gif.gif", 1, 1);		/* the trailer may go */
	truncations("bmp-8.bmp", 7, 0);
	truncations("webp-lossy.webp", 1, 0);
	truncations("webp-alpha.webp", 1, 0);
}

static void
test_encode_scale(void)
{
	struct photo_info	 info;
	struct image		 a, b, c, g, s;
	uint8_t			*buf, *jpg;
	size_t			 len, jlen, i;
	char			 err[256];
	double			 ma = 0, mb = 0;
	int			 app1 = 0, x, y, w, ok, r;
	struct timespec		 t0, t1;
	double			 ms;

	buf = slurp("astronaut-256.jpg", &len);
	photo_decode(buf, len, &a, NULL, err, sizeof(err));
	free(buf);
	r = photo_encode_jpeg(&a, 90, &jpg, &jlen, err, sizeof(err));
	tap_ok(r == PHOTO_OK && jlen > 1000 && jpg[0] == 0xff &&
	    jpg[1] == 0xd8, "encodes a JPEG (%zu bytes)", jlen);
	for (i = 2; i + 4 < jlen && jpg[i] == 0xff && jpg[i + 1] != 0xda;
	    i += 2 + (size_t)(jpg[i + 2] << 8 | jpg[i + 3]))
		if (jpg[i + 1] == 0xe1)
			app1 = 1;
	tap_ok(!app1, "the encoded JPEG carries no APP1 (EXIF, XMP)");
	photo_decode(jpg, jlen, &b, &info, err, sizeof(err));
	tap_ok(b.w == 256 && info.orientation == 1 && psnr(&a, &b) > 35,
	    "round trip at quality 90: PSNR %.1f dB", psnr(&a, &b));
	image_free(&b);
	free(jpg);

	/* Sizes that are no multiple of the MCU: the decoder pads rows. */
	ok = 1;
	for (w = 32; w <= 70; w += 19) {
		card(&c, w, 33);
		photo_encode_jpeg(&c, 90, &jpg, &jlen, err, sizeof(err));
		if (photo_decode(jpg, jlen, &b, NULL, err, sizeof(err)) != 0 ||
		    b.w != w || b.h != 33) {
			ok = 0;
			tap_diag("%dx33: %s", w, err);
		}
		image_free(&b);
		image_free(&c);
		free(jpg);
	}
	tap_ok(ok, "JPEGs of 32x33, 51x33, 70x33 decode (padded widths)");

	tap_ok(photo_scale(&a, 128, 96, &s) == 0 && s.w == 128 && s.h == 96 &&
	    s.channels == 3, "scales 256x256 to 128x96");
	for (y = 0; y < a.h; y++)
		for (x = 0; x < a.w * 3; x++)
			ma += a.px[(size_t)y * a.stride + x] /
			    (double)(a.w * a.h * 3);
	for (y = 0; y < s.h; y++)
		for (x = 0; x < s.w * 3; x++)
			mb += s.px[(size_t)y * s.stride + x] /
			    (double)(s.w * s.h * 3);
	tap_ok(fabs(ma - mb) < 1.5, "area scaling keeps the mean (%.2f, "
	    "%.2f)", ma, mb);
	image_free(&s);
	image_alloc(&g, 40, 40, 1);
	memset(g.px, 77, g.stride * 40);
	tap_ok(photo_scale(&g, 80, 50, &s) == 0 && s.channels == 1 &&
	    s.px[25 * s.stride + 40] == 77, "enlarges a grey image");
	image_free(&s);
	image_free(&g);
	g.channels = 2;
	tap_ok(photo_scale(&g, 10, 10, &s) == -1, "refuses 2 channels");

	/* Decode time of a 512x512 JPEG (the adapt budget is 50 ms). */
	photo_scale(&a, 512, 512, &s);
	photo_encode_jpeg(&s, 85, &jpg, &jlen, err, sizeof(err));
	clock_gettime(CLOCK_MONOTONIC, &t0);
	for (i = 0; i < 10; i++) {
		photo_decode(jpg, jlen, &b, NULL, err, sizeof(err));
		image_free(&b);
	}
	clock_gettime(CLOCK_MONOTONIC, &t1);
	ms = ((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) /
	    1e6) / 10;
	tap_ok(ms < 50, "a 512x512 JPEG (%zu bytes) decodes in %.2f ms", jlen,
	    ms);
	free(jpg);
	image_free(&s);
	image_free(&a);
}

int
main(void)
{
	av_log_set_level(AV_LOG_QUIET);
	test_formats();
	test_orientation();
	test_refusals();
	test_encode_scale();
	return tap_done();
}
