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
 * Unit tests of core/media/gif_enc.c, read back with giflib's own decoder
 * (DGifSlurp): size, frame count, loop block, delays that add up to the
 * frames' duration, disposal, every displayed frame close to its
 * source, the size budget, byte-identical output, errors.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gif_lib.h>

#include "gif_enc.h"
#include "media_synth.h"
#include "tap.h"

struct mem {
	const uint8_t	*p;
	size_t		 len, off;
};

static int
mem_read(GifFileType *gif, GifByteType *buf, int n)
{
	struct mem	*m = gif->UserData;

	if (n < 0 || (size_t)n > m->len - m->off)
		n = (int)(m->len - m->off);
	memcpy(buf, m->p + m->off, (size_t)n);
	m->off += (size_t)n;
	return n;
}

static GifFileType *
slurp(const uint8_t *buf, size_t len, struct mem *m)
{
	GifFileType	*gif;
	int		 e;

	m->p = buf;
	m->len = len;
	m->off = 0;
	if ((gif = DGifOpen(m, mem_read, &e)) == NULL)
		return NULL;
	if (DGifSlurp(gif) == GIF_ERROR) {
		DGifCloseFile(gif, &e);
		return NULL;
	}
	return gif;
}

/* An encoded GIF and its decoded reading. */
struct readback {
	uint8_t		*buf;
	size_t		 len;
	struct mem	 m;
	GifFileType	*gif;
};

/*
 * Read back what enc made (gif_enc_close) or, with enc NULL, the still
 * of im (gif_enc_still); or fail the check `what`.
 */
static int
readback(struct gif_enc *enc, const struct image *im, struct readback *r,
    const char *what)
{
	char	err[256] = "";
	int	rv;

	r->buf = NULL;
	if (enc != NULL)
		rv = gif_enc_close(enc, &r->buf, &r->len, err, sizeof(err));
	else
		rv = gif_enc_still(im, &r->buf, &r->len, err, sizeof(err));
	if (rv == -1 || (r->gif = slurp(r->buf, r->len, &r->m)) == NULL) {
		tap_ok(0, "%s: %s", what, err);
		free(r->buf);
		return -1;
	}
	return 0;
}

static void
readback_free(struct readback *r)
{
	int	e;

	DGifCloseFile(r->gif, &e);
	free(r->buf);
}

/* NETSCAPE2.0 loop count, or -1 when the block is absent. */
static int
loop_count(const GifFileType *gif)
{
	const SavedImage	*si;
	int			 i;

	if (gif->ImageCount < 1)
		return -1;
	si = &gif->SavedImages[0];
	for (i = 0; i + 1 < si->ExtensionBlockCount; i++) {
		if (si->ExtensionBlocks[i].Function ==
		    APPLICATION_EXT_FUNC_CODE &&
		    si->ExtensionBlocks[i].ByteCount == 11 &&
		    memcmp(si->ExtensionBlocks[i].Bytes, "NETSCAPE2.0", 11) ==
		    0 && si->ExtensionBlocks[i + 1].ByteCount == 3 &&
		    si->ExtensionBlocks[i + 1].Bytes[0] == 1)
			return si->ExtensionBlocks[i + 1].Bytes[1] |
			    si->ExtensionBlocks[i + 1].Bytes[2] << 8;
	}
	return -1;
}

static double
psnr(const uint8_t *a, const struct image *b)
{
	double	se = 0, d;
	int	x, y, c;

	for (y = 0; y < b->h; y++)
		for (x = 0; x < b->w; x++)
			for (c = 0; c < 3; c++) {
				d = (double)a[((size_t)y * b->w + x) * 3 + c] -
				    b->px[(size_t)y * b->stride +
				    (size_t)x * b->channels + c];
				se += d * d;
			}
	se /= (double)b->w * b->h * 3;
	return se == 0 ? 99 : 10 * log10(255.0 * 255.0 / se);
}

/* Paint image i onto an RGB canvas as a viewer would (disposal 1). */
static void
paint(const GifFileType *gif, int i, uint8_t *canvas)
{
	const SavedImage	*si = &gif->SavedImages[i];
	const ColorMapObject	*map;
	GraphicsControlBlock	 gcb;
	int			 x, y, v;

	map = si->ImageDesc.ColorMap ? si->ImageDesc.ColorMap : gif->SColorMap;
	gcb.TransparentColor = NO_TRANSPARENT_COLOR;
	DGifSavedExtensionToGCB((GifFileType *)gif, i, &gcb);
	for (y = 0; y < si->ImageDesc.Height; y++)
		for (x = 0; x < si->ImageDesc.Width; x++) {
			v = si->RasterBits[y * si->ImageDesc.Width + x];
			if (v == gcb.TransparentColor || v >= map->ColorCount)
				continue;
			uint8_t *p = canvas + ((size_t)(y +
			    si->ImageDesc.Top) * gif->SWidth + (size_t)(x +
			    si->ImageDesc.Left)) * 3;
			p[0] = map->Colors[v].Red;
			p[1] = map->Colors[v].Green;
			p[2] = map->Colors[v].Blue;
		}
}

/* Image 0 of gif painted on a canvas of im's size, against im: dB. */
static double
first_psnr(const GifFileType *gif, const struct image *im)
{
	uint8_t	*canvas = calloc((size_t)im->w * (size_t)im->h, 3);
	double	 p;

	paint(gif, 0, canvas);
	p = psnr(canvas, im);
	free(canvas);
	return p;
}

static int
encode(int w, int h, int fps, int nframes, double sway, int channels,
    uint8_t **out, size_t *len)
{
	struct gif_enc	*enc;
	struct image	 im;
	char		 err[256];
	int		 k;

	if (image_alloc(&im, w, h, channels) == -1)
		return -1;
	if ((enc = gif_enc_open(w, h, fps, GIF_ENC_LOOP_FOREVER, err,
	    sizeof(err))) == NULL) {
		tap_diag("open: %s", err);
		image_free(&im);
		return -1;
	}
	for (k = 0; k < nframes; k++) {
		media_synth_face(&im, k, fps, sway);
		if (gif_enc_frame(enc, &im, err, sizeof(err)) == -1) {
			tap_diag("frame %d: %s", k, err);
			gif_enc_close(enc, NULL, NULL, NULL, 0);
			image_free(&im);
			return -1;
		}
	}
	image_free(&im);
	if (gif_enc_close(enc, out, len, err, sizeof(err)) == -1) {
		tap_diag("close: %s", err);
		return -1;
	}
	return 0;
}

/*
 * The animation as a viewer shows it: every source frame, at its start
 * time, matches the canvas then on screen.
 */
static void
check_animation(const char *name, int w, int h, int fps, int nframes,
    double sway)
{
	GifFileType		*gif;
	GraphicsControlBlock	 gcb;
	struct mem		 m;
	struct image		 src;
	uint8_t			*buf = NULL, *canvas;
	size_t			 len;
	long			 sum = 0, start, want;
	double			 p, worst = 99;
	int			 i, k, e, disposal_ok = 1, clear_ok = 1;
	int			 shown_ok = 1;

	if (encode(w, h, fps, nframes, sway, 3, &buf, &len) == -1 ||
	    (gif = slurp(buf, len, &m)) == NULL) {
		tap_ok(0, "%s: encodes and reads back", name);
		free(buf);
		return;
	}
	tap_ok(1, "%s: encodes and reads back (%zu bytes, %d images)", name,
	    len, gif->ImageCount);
	tap_ok(memcmp(buf, "GIF89a", 6) == 0, "%s: GIF89a", name);
	tap_ok(gif->SWidth == w && gif->SHeight == h, "%s: screen %dx%d",
	    name, gif->SWidth, gif->SHeight);
	tap_ok(loop_count(gif) == 0, "%s: NETSCAPE2.0 loops forever", name);
	tap_ok(gif->ImageCount >= 1 && gif->ImageCount <= nframes,
	    "%s: 1 to %d images", name, nframes);
	for (i = 0; i < gif->ImageCount; i++) {
		if (DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_ERROR) {
			disposal_ok = 0;
			continue;
		}
		sum += gcb.DelayTime;
		if (gcb.DisposalMode != DISPOSE_DO_NOT)
			disposal_ok = 0;
		if (i > 0 && gcb.TransparentColor == NO_TRANSPARENT_COLOR)
			clear_ok = 0;
	}
	want = ((long)nframes * 100 + fps / 2) / fps;
	tap_ok(sum == want && fabs(sum * 10.0 - nframes * 1000.0 / fps) <=
	    10, "%s: delays add up to %ld cs (%d frames at %d fps)", name,
	    sum, nframes, fps);
	tap_ok(disposal_ok, "%s: every frame \"do not dispose\"", name);
	tap_ok(clear_ok, "%s: later frames have a transparent index", name);

	/* Replay: image i covers [start, start + delay) in centiseconds. */
	canvas = calloc((size_t)w * h, 3);
	image_alloc(&src, w, h, 3);
	start = 0;
	k = 0;
	for (i = 0; i < gif->ImageCount && canvas != NULL; i++) {
		DGifSavedExtensionToGCB(gif, i, &gcb);
		paint(gif, i, canvas);
		for (; k < nframes && ((long)k * 100 + fps / 2) / fps <
		    start + gcb.DelayTime; k++) {
			if (((long)k * 100 + fps / 2) / fps < start)
				shown_ok = 0;
			media_synth_face(&src, k, fps, sway);
			p = psnr(canvas, &src);
			if (p < worst)
				worst = p;
		}
		start += gcb.DelayTime;
	}
	tap_ok(shown_ok && k == nframes && worst >= 30,
	    "%s: each frame shown on time, PSNR >= 30 dB (worst %.1f)", name,
	    worst);
	free(canvas);
	image_free(&src);
	DGifCloseFile(gif, &e);
	free(buf);
}

static void
check_budget(void)
{
	uint8_t	*a = NULL, *b = NULL;
	size_t	 alen = 0, blen = 0;

	if (encode(176, 144, 12, 120, 0, 3, &a, &alen) == -1) {
		tap_ok(0, "10 s at 176x144 12 fps encodes");
		return;
	}
	tap_ok(alen <= 300000, "10 s at 176x144 12 fps: %zu <= 300000 bytes",
	    alen);
	if (encode(176, 144, 12, 120, 0, 3, &b, &blen) == 0)
		tap_ok(alen == blen && memcmp(a, b, alen) == 0,
		    "re-encode is byte-identical");
	else
		tap_ok(0, "re-encode is byte-identical");
	free(a);
	free(b);
	if (encode(176, 144, 15, 150, 0, 4, &a, &alen) == 0)
		tap_ok(alen <= 300000,
		    "10 s at 15 fps from RGBA: %zu <= 300000 bytes", alen);
	else
		tap_ok(0, "10 s at 15 fps from RGBA");
	free(a);
}

/* Equal frames merge into one image; a long hold is split at 655 s. */
static void
check_merge(void)
{
	struct gif_enc		*enc;
	struct image		 im;
	struct readback		 r;
	GifFileType		*gif;
	GraphicsControlBlock	 gcb;
	char			 err[256];
	long			 sum = 0;
	int			 i;

	image_alloc(&im, 16, 8, 3);
	memset(im.px, 200, im.stride * 8);
	enc = gif_enc_open(16, 8, 10, 3, err, sizeof(err));
	for (i = 0; i < 5; i++)
		gif_enc_frame(enc, &im, err, sizeof(err));
	im.px[0] = 0;
	gif_enc_frame(enc, &im, err, sizeof(err));
	if (readback(enc, NULL, &r, "equal frames") == -1) {
		image_free(&im);
		return;
	}
	gif = r.gif;
	DGifSavedExtensionToGCB(gif, 0, &gcb);
	tap_ok(gif->ImageCount == 2 && gcb.DelayTime == 50,
	    "5 equal frames at 10 fps: one image of 50 cs");
	tap_ok(gif->ImageCount == 2 && gif->SavedImages[1].ImageDesc.Width ==
	    1 && gif->SavedImages[1].ImageDesc.Height == 1,
	    "one changed pixel: a 1x1 image");
	tap_ok(loop_count(gif) == 3, "loop count 3 written");
	readback_free(&r);

	enc = gif_enc_open(16, 8, 1, GIF_ENC_LOOP_NONE, err, sizeof(err));
	for (i = 0; i < 700; i++)
		gif_enc_frame(enc, &im, err, sizeof(err));
	if (readback(enc, NULL, &r, "700 s hold") == -1) {
		image_free(&im);
		return;
	}
	gif = r.gif;
	for (i = 0; i < gif->ImageCount; i++) {
		DGifSavedExtensionToGCB(gif, i, &gcb);
		sum += gcb.DelayTime;
	}
	tap_ok(gif->ImageCount == 2 && sum == 70000,
	    "700 s hold: 2 images, 70000 cs (%d, %ld)", gif->ImageCount, sum);
	tap_ok(loop_count(gif) == -1, "GIF_ENC_LOOP_NONE: no loop block");
	readback_free(&r);
	image_free(&im);
}

static void
check_still(void)
{
	struct image	 im;
	struct readback	 r;
	GifFileType	*gif;
	double		 p;

	image_alloc(&im, 176, 144, 3);
	media_synth_face(&im, 0, 12, 0);
	if (readback(NULL, &im, &r, "still") == -1) {
		image_free(&im);
		return;
	}
	gif = r.gif;
	tap_ok(gif->ImageCount == 1 && loop_count(gif) == -1 &&
	    gif->SavedImages[0].ExtensionBlockCount == 0,
	    "still: one image, no extensions (%zu bytes)", r.len);
	tap_ok(gif->SavedImages[0].ImageDesc.Width == 176 &&
	    gif->SavedImages[0].ImageDesc.Height == 144, "still: full frame");
	p = first_psnr(gif, &im);
	tap_ok(p >= 32, "still: PSNR %.1f dB >= 32", p);
	readback_free(&r);
	image_free(&im);
}

/* Many colours: a smooth RGB ramp survives the 255-entry palette. */
static void
check_colours(void)
{
	struct image	 im;
	struct readback	 r;
	double		 p;
	int		 x, y;

	image_alloc(&im, 128, 128, 1 + 2);
	for (y = 0; y < 128; y++)
		for (x = 0; x < 128; x++) {
			im.px[y * im.stride + x * 3] = (uint8_t)(x * 2);
			im.px[y * im.stride + x * 3 + 1] = (uint8_t)(y * 2);
			im.px[y * im.stride + x * 3 + 2] = (uint8_t)(255 - x -
			    y);
		}
	if (readback(NULL, &im, &r, "ramp") == -1) {
		image_free(&im);
		return;
	}
	p = first_psnr(r.gif, &im);
	tap_ok(p >= 30, "16384-colour ramp: PSNR %.1f dB", p);
	readback_free(&r);
	image_free(&im);
}

/* Teeth that appear after the palette frames still find a near entry. */
static void
check_late_colours(void)
{
	struct gif_enc	*enc;
	struct image	 im;
	struct readback	 r;
	uint8_t		*canvas, *p;
	char		 err[256];
	int		 i, k, x, y, e, worst = 0;

	image_alloc(&im, 176, 144, 3);
	enc = gif_enc_open(176, 144, 12, 0, err, sizeof(err));
	for (k = 0; k < GIF_ENC_PALETTE_FRAMES + 4; k++) {
		media_synth_face(&im, 0, 12, 0);
		for (y = 100; k >= GIF_ENC_PALETTE_FRAMES && y < 106; y++)
			for (x = 78; x < 98; x++) {
				p = im.px + y * im.stride + x * 3;
				p[0] = 240;
				p[1] = 238;
				p[2] = 230;
			}
		gif_enc_frame(enc, &im, err, sizeof(err));
	}
	if (readback(enc, NULL, &r, "late colours") == -1) {
		image_free(&im);
		return;
	}
	canvas = calloc(176 * 144, 3);
	for (i = 0; i < r.gif->ImageCount; i++)
		paint(r.gif, i, canvas);
	for (y = 100; y < 106; y++)
		for (x = 78; x < 98; x++)
			for (k = 0; k < 3; k++) {
				e = abs(canvas[(y * 176 + x) * 3 + k] -
				    im.px[y * im.stride + x * 3 + k]);
				if (e > worst)
					worst = e;
			}
	tap_ok(worst <= 32, "teeth first seen in frame %d: off by <= %d",
	    GIF_ENC_PALETTE_FRAMES, worst);
	free(canvas);
	readback_free(&r);
	image_free(&im);
}

static void
check_errors(void)
{
	struct gif_enc	*enc;
	struct image	 im;
	uint8_t		*buf;
	size_t		 len;
	char		 err[256];

	err[0] = '\0';
	tap_ok(gif_enc_open(0, 10, 10, 0, err, sizeof(err)) == NULL &&
	    strstr(err, "size") != NULL, "refuses size 0x10");
	tap_ok(gif_enc_open(10, 10, 0, 0, err, sizeof(err)) == NULL &&
	    strstr(err, "frame rate") != NULL, "refuses 0 fps");
	tap_ok(gif_enc_open(10, 10, 51, 0, err, sizeof(err)) == NULL,
	    "refuses 51 fps");
	tap_ok(gif_enc_open(10, 10, 10, -2, err, sizeof(err)) == NULL &&
	    strstr(err, "loop") != NULL, "refuses loop -2");
	enc = gif_enc_open(10, 10, 10, 0, err, sizeof(err));
	tap_ok(gif_enc_close(enc, &buf, &len, err, sizeof(err)) == -1 &&
	    strstr(err, "no frames") != NULL && buf == NULL,
	    "close without frames fails");
	enc = gif_enc_open(10, 10, 10, 0, err, sizeof(err));
	image_alloc(&im, 11, 10, 3);
	tap_ok(gif_enc_frame(enc, &im, err, sizeof(err)) == -1 &&
	    strstr(err, "want 10x10") != NULL, "refuses an 11x10 frame");
	image_free(&im);
	image_alloc(&im, 10, 10, 2);
	tap_ok(gif_enc_frame(enc, &im, err, sizeof(err)) == -1,
	    "refuses 2 channels");
	image_free(&im);
	image_alloc(&im, 10, 10, 1);
	tap_ok(gif_enc_frame(enc, &im, err, sizeof(err)) == 0 &&
	    gif_enc_close(enc, &buf, &len, err, sizeof(err)) == 0 &&
	    len > 0, "gray frame accepted");
	free(buf);
	image_free(&im);
}

int
main(void)
{
	check_animation("3 s 176x144 12 fps", 176, 144, 12, 36, 0);
	check_animation("2 s 176x144 15 fps swaying", 176, 144, 15, 30, 2);
	check_animation("1 s 97x61 7 fps", 97, 61, 7, 7, 1);
	check_budget();
	check_merge();
	check_still();
	check_colours();
	check_late_colours();
	check_errors();
	return tap_done();
}
