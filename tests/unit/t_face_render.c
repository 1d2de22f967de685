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
 * Unit tests of core/face/face_render.c on a synthetic character: face mode
 * reproduces the photo on transparency, photo mode shows no ghost of the
 * chin or a second mouth when the jaw moves, 3d mode frames and lights.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_render.h"
#include "synth_face.h"
#include "tap.h"

static double
lum(const uint8_t *p)
{
	return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

static const uint8_t *
at(const struct image *im, int x, int y)
{
	return im->px + (size_t)y * im->stride + (size_t)x * im->channels;
}

static double
psnr(const struct image *a, const struct image *b, const uint8_t *mask)
{
	double	se = 0;
	size_t	n = 0;
	int	x, y, k;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++) {
			if (mask != NULL && !mask[y * a->w + x])
				continue;
			for (k = 0; k < 3; k++) {
				double d = (double)at(a, x, y)[k] -
				    at(b, x, y)[k];

				se += d * d;
			}
			n++;
		}
	if (n == 0)
		return 0;
	return se == 0 ? 99 : 10 * log10(65025.0 * 3 * n / se);
}

static int
mouthlike(const uint8_t *p)
{
	return p[0] - p[1] > 80;
}

static void
t_face(const struct synth_face *s, const struct image *photo,
    const struct mesh *neutral)
{
	struct face_render_opts	 o;
	struct face_render	 fr;
	char			 err[256];
	uint8_t			*mask;
	int			 x, y, out = 0, in = 0, cov = 0, bars = 0;
	int			 mid = 0;
	double			 p;

	face_render_opts_defaults(&o);
	o.mode = FACE_RENDER_FACE;
	tap_ok(face_render_init(&fr, &o, neutral, photo, err,
	    sizeof(err)) == 0 && face_render_frame(&fr, neutral, err,
	    sizeof(err)) == 0, "face mode renders: %s", err);
	mask = calloc((size_t)s->w * s->h, 1);
	for (y = 0; y < s->h; y++)
		for (x = 0; x < s->w; x++) {
			int	a = at(&fr.t.color, x, y)[3];

			if (synth_face_rho(s, x, y) > 1) {
				out += a != 0;
				continue;
			}
			in++;
			cov += a == 255;
			mask[y * s->w + x] = a == 255;
		}
	p = psnr(&fr.t.color, photo, mask);
	tap_ok(out == 0, "face mode: alpha 0 outside the face (%d wrong)",
	    out);
	tap_ok(cov >= 0.99 * in, "face mode covers %.2f %% of the face",
	    100.0 * cov / in);
	tap_ok(p >= 40, "face mode matches the photo: PSNR %.1f dB", p);
	face_render_free(&fr);

	/* 80x60 from 160x200, letterboxed: scale 0.3, bars x < 16, >= 64. */
	o.w = 80;
	o.h = 60;
	face_render_init(&fr, &o, neutral, photo, err, sizeof(err));
	face_render_frame(&fr, neutral, err, sizeof(err));
	for (y = 0; y < 60; y++)
		for (x = 0; x < 80; x++) {
			int	a = at(&fr.t.color, x, y)[3];

			if (x < 16 || x >= 64)
				bars += a != 0;
			else if (x >= 35 && x < 45 && y > 25 && y < 35)
				mid += a == 255;
		}
	tap_ok(bars == 0 && mid == 90, "face mode at 80x60 letterboxed: "
	    "bars transparent, face opaque (%d %d)", bars, mid);
	face_render_free(&fr);
	free(mask);
}

/* Chin-line pixels left uncovered: how dark the output shows them. */
static void
line_stats(const struct synth_face *s, const struct face_render *fr,
    const struct image *photo, int *n, double *mean, double *lo,
    double *naive)
{
	int	x, y;

	*n = 0;
	*mean = *naive = 0;
	*lo = 255;
	for (y = 0; y < s->h; y++)
		for (x = 0; x < s->w; x++) {
			double	l;

			if (!synth_face_is_line(s, x, y) ||
			    fr->t.covered[y * s->w + x])
				continue;
			l = lum(at(&fr->t.color, x, y));
			*mean += l;
			*naive += lum(at(photo, x, y));
			if (l < *lo)
				*lo = l;
			(*n)++;
		}
	if (*n) {
		*mean /= *n;
		*naive /= *n;
	}
}

static void
t_photo(const struct synth_face *s, const struct image *photo,
    const struct mesh *neutral)
{
	struct face_render_opts	 o;
	struct face_render	 fr;
	struct mesh		 cur;
	char			 err[256];
	int			 n, x, y, m0 = 0, m1 = 0, ok, dark;
	double			 p, mean, lo, naive;

	face_render_opts_defaults(&o);
	ok = face_render_init(&fr, &o, neutral, photo, err, sizeof(err)) == 0;
	tap_ok(ok, "photo mode set up, plate built: %s", ok ? "" : err);
	face_render_photo(&fr, neutral, err, sizeof(err));
	p = psnr(&fr.t.color, photo, NULL);
	tap_ok(p >= 40, "neutral photo mode reproduces the photo: PSNR "
	    "%.1f dB", p);
	for (y = 0; y < s->h; y++)
		for (x = 0; x < s->w; x++)
			m0 += mouthlike(at(photo, x, y));

	/* Jaw up: the lower face shrinks, uncovering the chin line. */
	mesh_copy(&cur, neutral);
	synth_face_jaw(s, &cur, 0.7);
	face_render_photo(&fr, &cur, err, sizeof(err));
	line_stats(s, &fr, photo, &n, &mean, &lo, &naive);
	tap_ok(n > 100 && naive < 40 && mean > 110 && lo > 70,
	    "jaw up: no ghost chin (%d uncovered line px, luminance mean "
	    "%.0f min %.0f, the photo has %.0f there)", n, mean, lo, naive);
	for (y = 0; y < s->h; y++)
		for (x = 0; x < s->w; x++)
			m1 += mouthlike(at(&fr.t.color, x, y));
	tap_ok(m1 > 0.55 * m0 && m1 < 0.85 * m0, "jaw up: one mouth, "
	    "squeezed (%d px, neutral %d)", m1, m0);
	mesh_free(&cur);

	/* Jaw down: the old line is covered, the line moved down with it. */
	mesh_copy(&cur, neutral);
	synth_face_jaw(s, &cur, 1.3);
	face_render_photo(&fr, &cur, err, sizeof(err));
	ok = 1;
	for (y = 0; y < s->h; y++)
		for (x = 0; x < s->w; x++)
			if (synth_face_is_line(s, x, y) &&
			    lum(at(&fr.t.color, x, y)) < 100)
				ok = 0;
	/* The new chin bottom: photo y = cy - 1.3 b, row h - that. */
	dark = 255;
	y = (int)(s->h - (s->cy - 1.3 * s->b));
	for (n = y - 8; n <= y + 2 && n < s->h; n++)
		if (lum(at(&fr.t.color, (int)s->cx, n)) < dark)
			dark = (int)lum(at(&fr.t.color, (int)s->cx, n));
	tap_ok(ok && dark < 60, "jaw down: old chin line gone, the line "
	    "moved with the chin (darkest %d)", dark);
	mesh_free(&cur);
	face_render_free(&fr);

	/* Another size: bars of bg, the jaw-up frame still renders. */
	o.w = 88;
	o.h = 72;
	ok = face_render_init(&fr, &o, neutral, photo, err, sizeof(err)) == 0;
	mesh_copy(&cur, neutral);
	synth_face_jaw(s, &cur, 0.7);
	ok = ok && face_render_photo(&fr, &cur, err, sizeof(err)) == 0;
	/* scale 0.36: 57.6 x 72 centred, bars x < 15 and x >= 73. */
	for (y = 0; y < 72; y++)
		for (x = 0; x < 88; x++)
			if ((x < 15 || x >= 73) &&
			    memcmp(at(&fr.t.color, x, y), o.bg, 3) != 0)
				ok = 0;
	tap_ok(ok, "photo mode at 88x72: letterbox bars in bg");
	mesh_free(&cur);
	face_render_free(&fr);
}

static void
t_3d(const struct synth_face *s, const struct image *photo,
    const struct mesh *neutral)
{
	struct face_render_opts	 o;
	struct face_render	 fr;
	struct mesh		 cur;
	char			 err[256];
	uint8_t			*cov0, *col0;
	int			 x, y, x0 = 999, x1 = -1, y0 = 999, y1 = -1;
	int			 diff = 0, ncov = 0, ok, nl = 0, nr = 0;
	double			 left = 0, right = 0;
	const int		 W = 120, H = 100;

	face_render_opts_defaults(&o);
	o.mode = FACE_RENDER_3D;
	o.w = W;
	o.h = H;
	ok = face_render_init(&fr, &o, neutral, photo, err, sizeof(err)) == 0 &&
	    face_render_frame(&fr, neutral, err, sizeof(err)) == 0;
	tap_ok(ok, "3d mode renders: %s", ok ? "" : err);
	cov0 = malloc(W * H);
	col0 = malloc(W * H * 4);
	memcpy(cov0, fr.t.covered, W * H);
	memcpy(col0, fr.t.color.px, W * H * 4);
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			if (!cov0[y * W + x])
				continue;
			ncov++;
			x0 = x < x0 ? x : x0;
			x1 = x > x1 ? x : x1;
			y0 = y < y0 ? y : y0;
			y1 = y > y1 ? y : y1;
			if (x < W / 2) {
				left += lum(at(&fr.t.color, x, y));
				nl++;
			} else {
				right += lum(at(&fr.t.color, x, y));
				nr++;
			}
		}
	tap_ok(x0 > 2 && y0 > 2 && x1 < W - 3 && y1 < H - 3 &&
	    y1 - y0 > H / 2 && memcmp(at(&fr.t.color, 0, 0), o.bg, 3) == 0,
	    "3d mode frames the head on the background (%d..%d x %d..%d)",
	    x0, x1, y0, y1);
	tap_ok(nl && nr && left / nl > right / nr + 5, "lit from the left "
	    "(%.0f vs %.0f)", left / nl, right / nr);

	mesh_copy(&cur, neutral);
	synth_face_yaw(s, &cur, 25);
	face_render_3d(&fr, &cur, err, sizeof(err));
	for (x = 0; x < W * H; x++)
		diff += cov0[x] != fr.t.covered[x] ||
		    abs(col0[4 * x] - fr.t.color.px[4 * x]) > 12;
	tap_ok(diff > ncov / 10, "a head turn shows in 3d mode (%d of %d px "
	    "changed)", diff, ncov);
	mesh_free(&cur);
	free(cov0);
	free(col0);
	face_render_free(&fr);
}

static void
t_errors(const struct image *photo, const struct mesh *neutral)
{
	struct face_render_opts	 o;
	struct face_render	 fr;
	struct mesh		 small;
	char			 err[256];

	tap_ok(face_render_mode_parse("photo") == FACE_RENDER_PHOTO &&
	    face_render_mode_parse("face") == FACE_RENDER_FACE &&
	    face_render_mode_parse("3d") == FACE_RENDER_3D &&
	    face_render_mode_parse("3D") == -1, "mode names");
	face_render_opts_defaults(&o);
	o.w = 10;
	tap_ok(face_render_init(&fr, &o, neutral, photo, err,
	    sizeof(err)) == -1 && strstr(err, "size") != NULL,
	    "half a size refused: %s", err);
	o.w = 0;
	o.mode = FACE_RENDER_FACE;
	face_render_init(&fr, &o, neutral, photo, err, sizeof(err));
	mesh_alloc(&small, 3, 1);
	tap_ok(face_render_frame(&fr, &small, err, sizeof(err)) == -1 &&
	    strstr(err, "vertices") != NULL, "another mesh refused: %s", err);
	mesh_free(&small);
	face_render_free(&fr);
}

int
main(void)
{
	struct synth_face	s;
	struct image		photo;
	struct mesh		neutral;

	synth_face_defaults(&s, 160, 200);
	if (synth_face_photo(&s, &photo) == -1 ||
	    synth_face_mesh(&s, &neutral) == -1) {
		tap_ok(0, "synthetic character");
		return tap_done();
	}
	t_face(&s, &photo, &neutral);
	t_photo(&s, &photo, &neutral);
	t_3d(&s, &photo, &neutral);
	t_errors(&photo, &neutral);
	mesh_free(&neutral);
	image_free(&photo);
	return tap_done();
}
