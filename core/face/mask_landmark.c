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
 * The 68 iBUG points (0-16 jaw from the image's left, 17-21 and 22-26
 * the brows, 27-35 the nose, 36-41 and 42-47 the eyes, 48-59 the outer
 * lips, 60-67 the inner) and the 26 FDPs of ISO/IEC 14496-2 Annex C.
 * The subject's left is the image's right: iBUG 42-47 is the left eye.
 */

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "image.h"
#include "log.h"
#include "mask.h"
#include "mask_landmark.h"
#ifdef HAVE_DLIB
#include "landmark68.h"
#endif

#define ML_PATH_MAX	1024

static pthread_mutex_t	 ml_lock = PTHREAD_MUTEX_INITIALIZER;
static int		 ml_state;	/* 0 untried, 1 loaded, -1 failed */
static char		 ml_path[ML_PATH_MAX];
static int		 ml_pathset;
static char		 ml_err[256];
#ifdef HAVE_DLIB
static struct landmark68	*ml_model;	/* kept for the process */
#endif

/*
 * The FDPs the landmarks give directly: a or the mean of a..b, moved
 * out (away from the face's midline) by dout and down by ddown, in
 * iods. Hand masks put the outer eye corners where the lids meet, a
 * little outside iBUG 36 and 45, and the brows' outer corners on the
 * brow's middle line, above iBUG 17 and 26 (hand masks of
 * tests/data/photo: 0.05 to 0.1 iod).
 */
static const struct {
	enum mask_point	fp;
	int		a, b;
	double		dout, ddown;
} ml_direct[] = {
	{ MASK_FP_2_1, 8, 8, 0, 0 },
	{ MASK_FP_4_1, 22, 22, 0, 0 }, { MASK_FP_4_2, 21, 21, 0, 0 },
	{ MASK_FP_4_3, 24, 24, 0, 0 }, { MASK_FP_4_4, 19, 19, 0, 0 },
	{ MASK_FP_4_5, 26, 26, 0, -0.08 }, { MASK_FP_4_6, 17, 17, 0, -0.08 },
	{ MASK_FP_3_5, 42, 47, 0, 0 }, { MASK_FP_3_6, 36, 41, 0, 0 },
	{ MASK_FP_3_7, 45, 45, 0.05, 0 }, { MASK_FP_3_8, 39, 39, 0, 0 },
	{ MASK_FP_3_11, 42, 42, 0, 0 }, { MASK_FP_3_12, 36, 36, 0.05, 0 },
	{ MASK_FP_9_3, 30, 30, 0, 0 },
	{ MASK_FP_8_1, 51, 51, 0, 0 }, { MASK_FP_8_2, 57, 57, 0, 0 },
	{ MASK_FP_8_3, 54, 54, 0, 0 }, { MASK_FP_8_4, 48, 48, 0, 0 }
};

int
mask_landmark_model(const char *path)
{
	int	rv = -1;

	pthread_mutex_lock(&ml_lock);
	if (ml_state == 0) {
		ml_pathset = path != NULL;
		snprintf(ml_path, sizeof(ml_path), "%s", path ? path : "");
		rv = 0;
	}
	pthread_mutex_unlock(&ml_lock);
	return rv;
}

int
mask_landmark_ready(char *err, size_t errlen)
{
	int	st;

	pthread_mutex_lock(&ml_lock);
	if (ml_state == 0) {
#ifdef HAVE_DLIB
		if (ml_pathset && ml_path[0] == '\0')
			snprintf(ml_err, sizeof(ml_err), "no landmark model");
		else
			ml_model = landmark68_open(ml_pathset ? ml_path : NULL,
			    ml_err, sizeof(ml_err));
		ml_state = ml_model != NULL ? 1 : -1;
#else
		snprintf(ml_err, sizeof(ml_err), "built without dlib");
		ml_state = -1;
#endif
	}
	st = ml_state;
	if (st != 1 && err != NULL && errlen > 0)
		snprintf(err, errlen, "%s", ml_err);
	pthread_mutex_unlock(&ml_lock);
	return st == 1;
}

/*
 * The preloader takes the same lock as the first detection would, so a
 * request that comes meanwhile waits for this load instead of starting
 * another. At the usual priority: such a request waits on it.
 */
static void *
mask_landmark_preloader(void *arg)
{
	const char	*who = arg;
	struct timespec	 t0, t1;
	char		 err[256];
	long		 ms;

	clock_gettime(CLOCK_MONOTONIC, &t0);
	if (mask_landmark_ready(err, sizeof(err))) {
		clock_gettime(CLOCK_MONOTONIC, &t1);
		ms = (t1.tv_sec - t0.tv_sec) * 1000 +
		    (t1.tv_nsec - t0.tv_nsec) / 1000000;
		log_info("- %s landmark-model loaded ms=%ld", who, ms);
	} else
		log_info("- %s landmark-model unavailable reason=\"%s\" "
		    "fallback=skin-colour", who, err);
	return NULL;
}

int
mask_landmark_preload(const char *who)
{
	pthread_attr_t	 attr;
	pthread_t	 t;
	int		 rv;

	if (pthread_attr_init(&attr) != 0)
		return -1;
	(void)pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
	rv = pthread_create(&t, &attr, mask_landmark_preloader,
	    (void *)(uintptr_t)who) == 0 ? 0 : -1;
	pthread_attr_destroy(&attr);
	return rv;
}

/* Resample the grey src into dst: box average down, bilinear up. */
static void
mask_landmark_resample(const uint8_t *src, int sw, int sh, int sstride,
    struct image *dst)
{
	double	fx = (double)sw / dst->w, fy = (double)sh / dst->h;
	double	sx, sy, ax, ay, v, n;
	int	x, y, i, j, x0, x1, y0, y1;

	for (y = 0; y < dst->h; y++)
		for (x = 0; x < dst->w; x++) {
			if (fx > 1 || fy > 1) {
				x0 = (int)(x * fx);
				x1 = (int)ceil((x + 1) * fx);
				y0 = (int)(y * fy);
				y1 = (int)ceil((y + 1) * fy);
				x1 = x1 > sw ? sw : x1 <= x0 ? x0 + 1 : x1;
				y1 = y1 > sh ? sh : y1 <= y0 ? y0 + 1 : y1;
				for (v = n = 0, j = y0; j < y1; j++)
					for (i = x0; i < x1; i++, n++)
						v += src[(size_t)j * sstride +
						    (size_t)i];
				v /= n;
			} else {
				sx = fmin(fmax((x + 0.5) * fx - 0.5, 0),
				    sw - 1);
				sy = fmin(fmax((y + 0.5) * fy - 0.5, 0),
				    sh - 1);
				x0 = (int)sx;
				y0 = (int)sy;
				x1 = x0 + 1 < sw ? x0 + 1 : x0;
				y1 = y0 + 1 < sh ? y0 + 1 : y0;
				ax = sx - x0;
				ay = sy - y0;
#define ML_PX(a, b)	src[(size_t)(b) * sstride + (size_t)(a)]
				v = (1 - ay) * ((1 - ax) * ML_PX(x0, y0) +
				    ax * ML_PX(x1, y0)) + ay * ((1 - ax) *
				    ML_PX(x0, y1) + ax * ML_PX(x1, y1));
#undef ML_PX
			}
			dst->px[(size_t)y * dst->stride + (size_t)x] =
			    (uint8_t)lround(fmin(fmax(v, 0), 255));
		}
}

/* Equalise the histogram of a grey image in place. */
static void
mask_landmark_equalise(struct image *g)
{
	size_t	hist[256], cdf, n = (size_t)g->w * g->h, lo = 0;
	uint8_t	map[256];
	int	x, y, i;

	memset(hist, 0, sizeof(hist));
	for (y = 0; y < g->h; y++)
		for (x = 0; x < g->w; x++)
			hist[g->px[(size_t)y * g->stride + (size_t)x]]++;
	for (i = 0; i < 256 && hist[i] == 0; i++)
		;
	if (i < 256)
		lo = hist[i];
	for (cdf = 0, i = 0; i < 256; i++) {
		cdf += hist[i];
		map[i] = n > lo ? (uint8_t)lround(255.0 * (double)(cdf -
		    (cdf < lo ? cdf : lo)) / (double)(n - lo)) : (uint8_t)i;
	}
	for (y = 0; y < g->h; y++)
		for (x = 0; x < g->w; x++) {
			uint8_t	*p = g->px + (size_t)y * g->stride + x;

			*p = map[*p];
		}
}

int
mask_landmark_prepare(const struct image *im, struct image *grey,
    double *scale)
{
	struct image	 luma;
	const uint8_t	*p;
	double		 s = 1, lo, hi;
	int		 x, y, w, h;

	memset(grey, 0, sizeof(*grey));
	if (im == NULL || im->px == NULL || im->w < 1 || im->h < 1 ||
	    im->w > IMAGE_MAX_DIM || im->h > IMAGE_MAX_DIM ||
	    (im->channels != 1 && im->channels != 3 && im->channels != 4) ||
	    im->stride < (size_t)im->w * (size_t)im->channels)
		return -1;
	lo = im->w < im->h ? im->w : im->h;
	hi = im->w < im->h ? im->h : im->w;
	if (lo < MASK_LANDMARK_MIN_SIDE)
		s = fmin(MASK_LANDMARK_MIN_SIDE / lo, MASK_LANDMARK_MAX_UP);
	if (hi * s > MASK_LANDMARK_MAX_SIDE)
		s = MASK_LANDMARK_MAX_SIDE / hi;
	w = (int)lround(im->w * s);
	h = (int)lround(im->h * s);
	if (w < 1 || h < 1 || image_alloc(&luma, im->w, im->h, 1) == -1)
		return -1;
	for (y = 0; y < im->h; y++) {
		p = im->px + (size_t)y * im->stride;
		for (x = 0; x < im->w; x++, p += im->channels)
			luma.px[(size_t)y * luma.stride + (size_t)x] =
			    im->channels == 1 ? p[0] : (uint8_t)((77 * p[0] +
			    150 * p[1] + 29 * p[2] + 128) >> 8);
	}
	if (image_alloc(grey, w, h, 1) == -1) {
		image_free(&luma);
		return -1;
	}
	mask_landmark_resample(luma.px, luma.w, luma.h, (int)luma.stride,
	    grey);
	image_free(&luma);
	mask_landmark_equalise(grey);
	/* The exact factors differ by rounding: report the mean. */
	*scale = ((double)w / im->w + (double)h / im->h) / 2;
	return 0;
}

/* The mean of landmarks a..b. */
static void
mask_landmark_mean(const double *p, int a, int b, double *x, double *y)
{
	int	i;

	*x = *y = 0;
	for (i = a; i <= b; i++) {
		*x += p[2 * i] / (b - a + 1);
		*y += p[2 * i + 1] / (b - a + 1);
	}
}

/* The face's axes: eyes' midpoint, across (to the image's right), iod. */
struct ml_axes {
	double	ex, ey, ux, uy, iod;
};

static void
mask_landmark_axes(const double *p, struct ml_axes *ax)
{
	double	rx, ry, lx, ly;

	mask_landmark_mean(p, 36, 41, &rx, &ry);
	mask_landmark_mean(p, 42, 47, &lx, &ly);
	ax->ex = (rx + lx) / 2;
	ax->ey = (ry + ly) / 2;
	ax->iod = hypot(lx - rx, ly - ry);
	if (ax->iod <= 0)
		ax->iod = 1e-9;
	ax->ux = (lx - rx) / ax->iod;
	ax->uy = (ly - ry) / ax->iod;
}

/* Point i in the face's axes, in iods: across a, down b. */
static void
mask_landmark_local(const double *p, int i, const struct ml_axes *ax,
    double *a, double *b)
{
	double	dx = p[2 * i] - ax->ex, dy = p[2 * i + 1] - ax->ey;

	*a = (dx * ax->ux + dy * ax->uy) / ax->iod;
	*b = (-dx * ax->uy + dy * ax->ux) / ax->iod;
}

/* A point at across a, down b (iods) from the eyes' midpoint. */
static void
mask_landmark_put(struct mask *m, enum mask_point fp,
    const struct ml_axes *ax, double a, double b)
{
	m->x[fp] = ax->ex + ax->iod * (a * ax->ux - b * ax->uy);
	m->y[fp] = ax->ey + ax->iod * (a * ax->uy + b * ax->ux);
}

/*
 * The points no landmark carries. Cheek bones: 0.4 iod below the outer
 * eye corner, four fifths of the way out to the face's edge (iBUG 1,
 * 15). Jaw corners: iBUG 4 and 12 (the gonion of hand masks lies
 * there within 0.3 iod). Hairline and skull top by the face's
 * proportions: the forehead (brows to hairline) half the brows to chin,
 * the head's top as far above the eyes as the chin is below them.
 */
static void
mask_landmark_build(const double *p, const struct ml_axes *ax,
    struct mask *m)
{
	double	ea, eb, ja, jb, ca, cb, t, bb, b2;

	mask_landmark_local(p, 45, ax, &ea, &eb);
	mask_landmark_local(p, 15, ax, &ja, &jb);
	mask_landmark_put(m, MASK_FP_5_3, ax, ea + (ja - ea) * 0.8,
	    eb + 0.4);
	mask_landmark_local(p, 36, ax, &ea, &eb);
	mask_landmark_local(p, 1, ax, &ja, &jb);
	mask_landmark_put(m, MASK_FP_5_4, ax, ea + (ja - ea) * 0.8,
	    eb + 0.4);
	m->x[MASK_FP_2_13] = p[2 * 12];
	m->y[MASK_FP_2_13] = p[2 * 12 + 1];
	m->x[MASK_FP_2_14] = p[2 * 4];
	m->y[MASK_FP_2_14] = p[2 * 4 + 1];
	mask_landmark_local(p, 8, ax, &ca, &cb);
	mask_landmark_local(p, 19, ax, &t, &bb);
	mask_landmark_local(p, 24, ax, &t, &b2);
	bb = fmin(bb, b2);
	mask_landmark_put(m, MASK_FP_11_1, ax, ca * 0.2, bb - (cb - bb) / 2);
	mask_landmark_put(m, MASK_FP_11_4, ax, ca * 0.3, -cb);
}

/*
 * The nostril borders (9.1, 9.2): the nose's wings, iBUG 31 and 35,
 * drawn a little in and up to the nostril's outer edge.
 */
static void
mask_landmark_nose(const double *p, const struct ml_axes *ax,
    struct mask *m)
{
	double	a, b;

	mask_landmark_local(p, 35, ax, &a, &b);
	mask_landmark_put(m, MASK_FP_9_1, ax, a, b);
	mask_landmark_local(p, 31, ax, &a, &b);
	mask_landmark_put(m, MASK_FP_9_2, ax, a, b);
}

/* Into the photo; the skull's top may sit on the top edge. */
static void
mask_landmark_clamp(struct mask *m, int w, int h)
{
	int	i;

	for (i = 0; i < MASK_NPOINTS; i++) {
		m->x[i] = fmin(fmax(m->x[i], 0), w);
		m->y[i] = fmin(fmax(m->y[i], 0), h);
	}
	if (m->y[MASK_FP_11_1] < 2)
		m->y[MASK_FP_11_1] = 2;
	if (m->y[MASK_FP_11_4] > m->y[MASK_FP_11_1] - 1)
		m->y[MASK_FP_11_4] = m->y[MASK_FP_11_1] - 1;
}

int
mask_landmark_place(const double pts[2 * MASK_LANDMARK_N], int w, int h,
    struct mask *m)
{
	struct ml_axes	ax;
	size_t		i;
	int		k;

	for (k = 0; k < 2 * MASK_LANDMARK_N; k++)
		if (!isfinite(pts[k]) || fabs(pts[k]) > 1e6)
			return -1;
	mask_landmark_axes(pts, &ax);
	for (i = 0; i < sizeof(ml_direct) / sizeof(ml_direct[0]); i++) {
		enum mask_point	fp = ml_direct[i].fp;
		double		a, b;

		mask_landmark_mean(pts, ml_direct[i].a, ml_direct[i].b,
		    &m->x[fp], &m->y[fp]);
		if (ml_direct[i].dout == 0 && ml_direct[i].ddown == 0)
			continue;
		a = ((m->x[fp] - ax.ex) * ax.ux + (m->y[fp] - ax.ey) *
		    ax.uy) / ax.iod;
		b = (-(m->x[fp] - ax.ex) * ax.uy + (m->y[fp] - ax.ey) *
		    ax.ux) / ax.iod;
		a += mask_points[fp].side == MASK_SIDE_LEFT ?
		    ml_direct[i].dout : -ml_direct[i].dout;
		mask_landmark_put(m, fp, &ax, a, b + ml_direct[i].ddown);
	}
	mask_landmark_nose(pts, &ax, m);
	mask_landmark_build(pts, &ax, m);
	mask_landmark_clamp(m, w, h);
	return mask_validate(m, w, h, NULL, 0) == 0 ? 0 : -1;
}

/* 1 inside [lo, hi], falling to 0 at a margin of d outside. */
static double
mask_landmark_band(double v, double lo, double hi, double d)
{
	if (v >= lo && v <= hi)
		return 1;
	v = v < lo ? lo - v : v - hi;
	return v >= d ? 0 : 1 - v / d;
}

double
mask_landmark_shape(const double pts[2 * MASK_LANDMARK_N])
{
	struct ml_axes	ax;
	double		a, b, a2, b2, mb, nb, cb, wr, wl, s = 1;

	mask_landmark_axes(pts, &ax);
	if (ax.iod < 1e-6)
		return 0;
	mask_landmark_local(pts, 51, &ax, &a, &mb);
	mask_landmark_local(pts, 57, &ax, &a, &b);
	mb = (mb + b) / 2;
	mask_landmark_local(pts, 30, &ax, &a, &nb);
	/* A turned head: the nose tip off the midline. */
	s *= mask_landmark_band(fabs(a), 0, 0.2, 0.4);
	mask_landmark_local(pts, 8, &ax, &a, &cb);
	s *= mask_landmark_band(nb, 0.45, 0.95, 0.3);
	s *= mask_landmark_band(mb, 0.8, 1.45, 0.4);
	s *= mask_landmark_band(cb, 1.35, 2.2, 0.5);
	s *= mask_landmark_band(nb / mb, 0.45, 0.8, 0.2);
	mask_landmark_local(pts, 0, &ax, &a, &b);
	mask_landmark_local(pts, 16, &ax, &a2, &b2);
	s *= mask_landmark_band(a2 - a, 1.7, 2.7, 0.6);
	wr = hypot(pts[2 * 39] - pts[2 * 36], pts[2 * 39 + 1] - pts[73]);
	wl = hypot(pts[2 * 45] - pts[2 * 42], pts[2 * 45 + 1] - pts[85]);
	s *= wr > 0 && wl > 0 ? mask_landmark_band(wr / wl, 0.75, 1.33,
	    0.5) : 0;
	return s;
}

int
mask_landmark_detect(const struct image *im, struct mask *m,
    double *confidence, char *err, size_t errlen)
{
#ifdef HAVE_DLIB
	struct image	grey;
	struct mask	tmp;
	double		pts[2 * MASK_LANDMARK_N], scale, score, c;
	int		i, n;

	*confidence = 0;
	if (!mask_landmark_ready(err, errlen))
		return -1;
	if (mask_landmark_prepare(im, &grey, &scale) == -1) {
		snprintf(err, errlen, "bad image or out of memory");
		return -1;
	}
	n = landmark68_detect_grey(ml_model, grey.px, grey.w, grey.h,
	    grey.stride, pts, NULL, &score, err, errlen);
	image_free(&grey);
	if (n <= 0)
		return n;
	for (i = 0; i < 2 * MASK_LANDMARK_N; i++)
		pts[i] = (pts[i] + 0.5) / scale - 0.5;
	/* Score 0 (the detector's threshold) 0.5, 1 0.89, 2 0.98. */
	c = (1 - 0.5 * exp(-1.5 * fmax(score, 0))) *
	    mask_landmark_shape(pts);
	if (c < MASK_LANDMARK_MIN_CONF ||
	    mask_landmark_place(pts, im->w, im->h, &tmp) == -1)
		return 0;
	*m = tmp;
	*confidence = c;
	return 1;
#else
	(void)im;
	(void)m;
	*confidence = 0;
	if (!mask_landmark_ready(err, errlen))
		return -1;
	return -1;
#endif
}
