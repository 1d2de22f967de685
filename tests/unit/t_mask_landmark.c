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
 * Unit tests of core/face/mask_landmark.c and mask_detect_full()
 * (issue 17): the working copy's bounds and bad input, the placement's
 * checks, and with dlib the detector against hand-placed masks in
 * colour, grey, two strong colour casts and at the paper's photo sizes
 * (120x160, 160x160): the mean error of the 22 points below the
 * hairline without the jaw corners, in inter-ocular distances (3.5 to
 * 3.6 of the hand mask), per condition and per FDP. Photos without a
 * face (a meadow, a coffee cup, a cat) give the default mask, "none"
 * and confidence 0. Without dlib those skip (and fail when CI is set).
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "mask.h"
#include "mask_detect.h"
#include "mask_landmark.h"
#include "photo.h"
#include "tap.h"
#include "testfile.h"

#define T_NCOND		6
#define T_TARGET	0.08	/* mean error per point, iods (issue 17) */

static const char *const t_cond[T_NCOND] = {
	"colour", "grey", "orange cast", "blue cast", "120x160", "160x160"
};

/* The hand-masked photos. */
static const char *const t_faces[] = {
	"astronaut-512", "astronaut-crop", "astronaut-256-roll",
	"astronaut-256-mirror", "hopper"
};
#define T_NFACES	(sizeof(t_faces) / sizeof(t_faces[0]))

/* Error sums per condition and FDP, and the worst point. */
static double	t_sum[T_NCOND][MASK_NPOINTS];
static int	t_n[T_NCOND];
static double	t_worst[T_NCOND];
static char	t_worstname[T_NCOND][64];

/* The 22 points scored: not 11.4, 11.1 (hair), 2.13, 2.14 (jaw). */
static int
t_scored(int i)
{
	return i != MASK_FP_11_4 && i != MASK_FP_11_1 && i != MASK_FP_2_13 &&
	    i != MASK_FP_2_14;
}

static int
t_load(const char *name, struct image *im)
{
	char	*buf, err[256];
	size_t	 len;
	int	 rv;

	memset(im, 0, sizeof(*im));
	if ((buf = testfile_photo(name, &len)) == NULL)
		return -1;
	rv = photo_decode(buf, len, im, NULL, err, sizeof(err));
	free(buf);
	return rv == PHOTO_OK ? 0 : -1;
}

static int
t_mask(const char *name, struct mask *m)
{
	char	*buf, err[256];
	size_t	 len;
	int	 rv;

	if ((buf = testfile_photo(name, &len)) == NULL)
		return -1;
	rv = mask_parse(buf, len, m, err, sizeof(err));
	free(buf);
	return rv;
}

/* Grey, or a strong cast: 0 orange (tungsten), 1 blue (shade). */
static void
t_tint(struct image *im, int how)
{
	uint8_t	*p;
	double	 r, g, b, y;
	int	 x, j;

	for (j = 0; j < im->h; j++)
		for (x = 0; x < im->w; x++) {
			p = im->px + (size_t)j * im->stride + (size_t)x * 3;
			r = p[0];
			g = p[1];
			b = p[2];
			y = 0.299 * r + 0.587 * g + 0.114 * b;
			if (how == 0) {
				r = fmin(255, 60 + r * 0.9);
				g = g * 0.62;
				b = b * 0.25;
			} else if (how == 1) {
				r = r * 0.3;
				g = 20 + g * 0.6;
				b = fmin(255, 90 + b * 0.8);
			} else
				r = g = b = y;
			p[0] = (uint8_t)lround(r);
			p[1] = (uint8_t)lround(g);
			p[2] = (uint8_t)lround(b);
		}
}

/*
 * A head-and-shoulders crop of src around the hand mask, the head
 * (11.4 to 2.1) 55 % of its height, resized by area to w x h; hm is
 * moved along. -1 out of memory.
 */
static int
t_small(const struct image *src, struct mask *hm, int w, int h,
    struct image *dst)
{
	double	cx = 0, cy = 0, ch, cw, x0, y0, s, v[3], n, fx, fy;
	int	i, x, y, k, j, a, b, a1, b1;

	for (i = 0; i < MASK_NPOINTS; i++) {
		cx += hm->x[i] / MASK_NPOINTS;
		cy += hm->y[i] / MASK_NPOINTS;
	}
	ch = fmin(src->h, 1.8 * (hm->y[MASK_FP_2_1] - hm->y[MASK_FP_11_4]));
	cw = ch * w / h;
	if (cw > src->w) {
		cw = src->w;
		ch = cw * h / w;
	}
	x0 = fmin(fmax(cx - cw / 2, 0), src->w - cw);
	y0 = fmin(fmax(cy - ch / 2, 0), src->h - ch);
	s = w / cw;
	if (image_alloc(dst, w, h, 3) == -1)
		return -1;
	fx = cw / w;
	fy = ch / h;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			a = (int)(x0 + x * fx);
			b = (int)(y0 + y * fy);
			a1 = (int)ceil(x0 + (x + 1) * fx);
			b1 = (int)ceil(y0 + (y + 1) * fy);
			a1 = a1 > src->w ? src->w : a1 <= a ? a + 1 : a1;
			b1 = b1 > src->h ? src->h : b1 <= b ? b + 1 : b1;
			v[0] = v[1] = v[2] = n = 0;
			for (j = b; j < b1; j++)
				for (i = a; i < a1; i++, n++)
					for (k = 0; k < 3; k++)
						v[k] += src->px[(size_t)j *
						    src->stride + (size_t)i *
						    3 + (size_t)k];
			for (k = 0; k < 3; k++)
				dst->px[(size_t)y * dst->stride + (size_t)x *
				    3 + (size_t)k] = (uint8_t)lround(v[k] / n);
		}
	for (i = 0; i < MASK_NPOINTS; i++) {
		hm->x[i] = (hm->x[i] - x0) * s;
		hm->y[i] = (hm->y[i] - y0) * s;
	}
	return 0;
}

/* Detect on im, score against hm under condition c. */
static void
t_score(const char *name, int c, const struct image *im,
    const struct mask *hm)
{
	enum mask_detect_how	how;
	struct mask		m;
	char			err[256];
	double			conf, iod, d, mean = 0, worst = 0;
	int			i, r, wi = 0;

	r = mask_detect_full(im, &m, &conf, &how);
	iod = hypot(hm->x[MASK_FP_3_5] - hm->x[MASK_FP_3_6],
	    hm->y[MASK_FP_3_5] - hm->y[MASK_FP_3_6]);
	for (i = 0; i < MASK_NPOINTS; i++) {
		if (!t_scored(i))
			continue;
		d = hypot(m.x[i] - hm->x[i], m.y[i] - hm->y[i]) / iod;
		t_sum[c][i] += d;
		mean += d / 22;
		if (d > worst) {
			worst = d;
			wi = i;
		}
	}
	t_n[c]++;
	if (worst > t_worst[c]) {
		t_worst[c] = worst;
		snprintf(t_worstname[c], sizeof(t_worstname[c]), "%s of %s",
		    mask_points[wi].fdp, name);
	}
	tap_ok(r == 1 && how == MASK_DETECT_LANDMARKS && conf > 0.5 &&
	    conf <= 1 && mask_validate(&m, im->w, im->h, err,
	    sizeof(err)) == 0 && mean < 2 * T_TARGET,
	    "%s, %s (%dx%d): found by %s, confidence %.2f, mean %.3f, "
	    "worst %.3f (%s) iod", name, t_cond[c], im->w, im->h,
	    mask_detect_how_name(how), conf, mean, worst,
	    mask_points[wi].fdp);
}

static void
t_face(const char *name)
{
	struct image	im, v;
	struct mask	hm, sm;
	char		file[128];
	int		c;

	snprintf(file, sizeof(file), "%s.jpg", name);
	if (t_load(file, &im) == -1) {
		tap_ok(0, "%s: cannot decode", file);
		return;
	}
	snprintf(file, sizeof(file), "%s%s.mask", name,
	    strcmp(name, "hopper") == 0 ? "-hand" : "");
	if (t_mask(file, &hm) == -1) {
		tap_ok(0, "%s: cannot read", file);
		image_free(&im);
		return;
	}
	for (c = 0; c < T_NCOND; c++) {
		sm = hm;
		if (c < 4) {
			if (image_copy(&v, &im) == -1)
				continue;
			if (c > 0)
				t_tint(&v, c == 1 ? 2 : c - 2);
		} else if (t_small(&im, &sm, c == 4 ? 120 : 160, 160,
		    &v) == -1)
			continue;
		t_score(name, c, &v, &sm);
		image_free(&v);
	}
	image_free(&im);
}

/* The per-FDP table, and each condition's mean against the target. */
static void
t_report(void)
{
	char	line[256];
	double	mean, all;
	size_t	off;
	int	i, c;

	tap_diag("mean error per FDP in iods, over %zu hand-masked photos:",
	    T_NFACES);
	off = (size_t)snprintf(line, sizeof(line), "%-5s", "FDP");
	for (c = 0; c < T_NCOND; c++)
		off += (size_t)snprintf(line + off, sizeof(line) - off,
		    " %11s", t_cond[c]);
	tap_diag("%s", line);
	for (i = 0; i < MASK_NPOINTS; i++) {
		if (!t_scored(i))
			continue;
		off = (size_t)snprintf(line, sizeof(line), "%-5s",
		    mask_points[i].fdp);
		for (c = 0; c < T_NCOND; c++)
			off += (size_t)snprintf(line + off, sizeof(line) - off,
			    " %11.3f", t_n[c] ? t_sum[c][i] / t_n[c] : 0);
		tap_diag("%s", line);
	}
	for (c = 0; c < T_NCOND; c++) {
		for (all = 0, i = 0; i < MASK_NPOINTS; i++)
			all += t_sum[c][i];
		mean = t_n[c] ? all / t_n[c] / 22 : 1;
		tap_ok(t_n[c] == (int)T_NFACES && mean <= T_TARGET,
		    "%s: mean error per point %.3f iod (<= %.2f), worst %.3f "
		    "(%s)", t_cond[c], mean, T_TARGET, t_worst[c],
		    t_worstname[c]);
	}
}

/* No face: the default mask, "none", confidence 0. */
static void
t_noface(const char *file)
{
	enum mask_detect_how	how = MASK_DETECT_SKIN;
	struct image		im;
	struct mask		m, d;
	double			conf = 1;
	int			r;

	if (t_load(file, &im) == -1) {
		tap_ok(0, "%s: cannot decode", file);
		return;
	}
	r = mask_detect_full(&im, &m, &conf, &how);
	mask_default(im.w, im.h, &d);
	tap_ok(r == 0 && how == MASK_DETECT_NONE && conf == 0 &&
	    memcmp(&m, &d, sizeof(m)) == 0,
	    "%s: no face found, the default mask, confidence %.2f", file,
	    conf);
	image_free(&im);
}

/* The working copy: bounds and bad input (no dlib needed). */
static void
t_prepare(void)
{
	struct image	im, g;
	double		s;
	size_t		i;
	int		r;
	static const int sizes[][3] = {
		{ 120, 160, 3 }, { 160, 160, 3 }, { 4000, 3000, 3 },
		{ 1, 1, 1 }, { 8192, 16, 4 }, { 600, 512, 3 }
	};

	for (i = 0; i < sizeof(sizes) / sizeof(sizes[0]); i++) {
		image_alloc(&im, sizes[i][0], sizes[i][1], sizes[i][2]);
		memset(im.px, (int)(i * 40), im.stride * (size_t)im.h);
		r = mask_landmark_prepare(&im, &g, &s);
		tap_ok(r == 0 && g.channels == 1 &&
		    g.w <= MASK_LANDMARK_MAX_SIDE &&
		    g.h <= MASK_LANDMARK_MAX_SIDE && s > 0 &&
		    s <= MASK_LANDMARK_MAX_UP &&
		    ((g.w < g.h ? g.w : g.h) >= MASK_LANDMARK_MIN_SIDE - 1 ||
		    s == MASK_LANDMARK_MAX_UP ||
		    (g.w > g.h ? g.w : g.h) >= MASK_LANDMARK_MAX_SIDE - 1),
		    "%dx%dx%d: working copy %dx%d, scale %.3f", sizes[i][0],
		    sizes[i][1], sizes[i][2], g.w, g.h, s);
		image_free(&g);
		image_free(&im);
	}
	image_alloc(&im, 8, 8, 3);
	im.channels = 2;
	tap_ok(mask_landmark_prepare(&im, &g, &s) == -1,
	    "two channels refused");
	im.channels = 3;
	im.stride = 4;
	tap_ok(mask_landmark_prepare(&im, &g, &s) == -1,
	    "a stride shorter than a row refused");
	im.stride = 24;
	im.w = 0;
	tap_ok(mask_landmark_prepare(&im, &g, &s) == -1,
	    "zero width refused");
	im.w = IMAGE_MAX_DIM + 1;
	tap_ok(mask_landmark_prepare(&im, &g, &s) == -1,
	    "over IMAGE_MAX_DIM refused");
	image_free(&im);
	memset(&im, 0, sizeof(im));
	im.w = im.h = 8;
	im.channels = 3;
	im.stride = 24;
	tap_ok(mask_landmark_prepare(&im, &g, &s) == -1 &&
	    mask_landmark_prepare(NULL, &g, &s) == -1,
	    "no pixels refused");
}

/* A grey photo and a strong cast of it look alike to the detector. */
static void
t_equalise(void)
{
	struct image	im, a, b, ga, gb;
	double		s, d = 0;
	int		x, y;

	if (t_load("astronaut-256.jpg", &im) == -1) {
		tap_ok(0, "astronaut-256.jpg: cannot decode");
		return;
	}
	image_copy(&a, &im);
	image_copy(&b, &im);
	t_tint(&a, 2);
	t_tint(&b, 0);
	mask_landmark_prepare(&a, &ga, &s);
	mask_landmark_prepare(&b, &gb, &s);
	for (y = 0; y < ga.h; y++)
		for (x = 0; x < ga.w; x++)
			d += fabs((double)ga.px[(size_t)y * ga.stride + x] -
			    gb.px[(size_t)y * gb.stride + x]);
	d /= (double)ga.w * ga.h;
	tap_ok(d < 25, "grey and orange-cast working copies differ by %.1f "
	    "grey levels on average", d);
	image_free(&ga);
	image_free(&gb);
	image_free(&a);
	image_free(&b);
	image_free(&im);
}

/* Placement refuses points that are not a face. */
static void
t_place(void)
{
	struct mask	m;
	double		p[2 * MASK_LANDMARK_N];
	int		i;

	for (i = 0; i < 2 * MASK_LANDMARK_N; i++)
		p[i] = 50;
	tap_ok(mask_landmark_place(p, 100, 100, &m) == -1 &&
	    mask_landmark_shape(p) == 0, "68 points on one spot: refused, "
	    "shape 0");
	p[7] = NAN;
	tap_ok(mask_landmark_place(p, 100, 100, &m) == -1,
	    "a NaN landmark refused");
	for (i = 0; i < 2 * MASK_LANDMARK_N; i++)
		p[i] = (i * 7919) % 97;
	tap_ok(mask_landmark_place(p, 100, 100, &m) == -1,
	    "scattered points refused");
}

int
main(void)
{
	char	err[256];
	size_t	i;

	t_prepare();
	t_equalise();
	t_place();
	if (!mask_landmark_ready(err, sizeof(err))) {
		if (getenv("CI") != NULL && getenv("CI")[0] != '\0')
			tap_ok(0, "the landmark detector: %s", err);
		else
			tap_skip("the landmark detector: %s", err);
		return tap_done();
	}
	tap_ok(mask_landmark_model(NULL) == -1,
	    "the model cannot change once loaded");
	for (i = 0; i < T_NFACES; i++)
		t_face(t_faces[i]);
	t_report();
	t_noface("noface-meadow.jpg");
	t_noface("noface-coffee.jpg");
	t_noface("noface-cat.jpg");
	return tap_done();
}
