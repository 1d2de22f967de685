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
 * The talking face judged by an independent landmark detector (dlib's
 * 68-point iBUG predictor, landmark68.h), issue 13's acceptance. Every
 * frame is rendered in photo mode at the photo's size as the pipeline
 * draws it; on each the detector gives the lips and the eyes.
 *
 *   lipjudge mask PHOTO
 *	prints a livemail-mask(5) placed from the 68 landmarks
 *   lipjudge say CHARACTER-DIR TEXT [SHEET-DIR]
 *	speaks TEXT and prints, TAP: the face found on every frame, the
 *	lip opening against loudness (best r over lags -5..+1), closed on
 *	p/b/m frames, its 90th percentile, eyes and nose stable, the
 *	neutral frame equal to the photo, the seam figure
 *   lipjudge play CHARACTER-DIR FILE.fap [SHEET-DIR]
 *	the same without the speech checks (face found, seams)
 *
 * SHEET-DIR gets every 10th frame's face, cropped and doubled, as
 * NNNN.png for a contact sheet. Figures are "# figure NAME VALUE"
 * lines for the before/after tables.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "character.h"
#include "face_render.h"
#include "landmark68.h"
#include "mask.h"
#include "photo.h"
#include "png.h"
#include "speech.h"
#include "tap.h"

#define LJ_MAX_IN	(16 * 1024 * 1024)
#define LJ_LAG_LEAD	5	/* the mouth leads the voice by up to */
#define LJ_LAG_LAG	1	/* ... or lags by up to, frames */
#define LJ_EDGE		48	/* a new edge: gradient this much above */
#define LJ_TOUCH	3	/* a pixel changed: by more than this */

struct lj_run {
	struct character	 c;
	struct mask		 m;
	struct face_render	 fr;
	struct mesh		 cur;
	struct landmark68	*lm;
	double			 p0[2 * LANDMARK68_N];	/* the photo's own */
	double			 iod;		/* 36-45 in the photo */
	double			 near[2];	/* the mask's nose tip */
	int			 cx0, cy0, cx1, cy1;	/* the sheet's crop */
	const char		*sheet;
	/* Per frame: */
	size_t			 n, found;
	double			*open, *stab, *seam;
};

static char *
lj_read(const char *path, size_t *len)
{
	FILE	*fp;
	char	*buf;

	if ((fp = fopen(path, "rb")) == NULL)
		return NULL;
	if ((buf = malloc(LJ_MAX_IN + 1)) == NULL) {
		fclose(fp);
		return NULL;
	}
	*len = fread(buf, 1, LJ_MAX_IN, fp);
	fclose(fp);
	buf[*len] = '\0';
	return buf;
}

static double
lj_dist(const double *p, int i, int j)
{
	return hypot(p[2 * i] - p[2 * j], p[2 * i + 1] - p[2 * j + 1]);
}

/* The mean inner-lip gap over the outer-eye-corner distance. */
static double
lj_opening(const double *p)
{
	return (lj_dist(p, 61, 67) + lj_dist(p, 62, 66) +
	    lj_dist(p, 63, 65)) / 3 / lj_dist(p, 36, 45);
}

static int
lj_cmp(const void *a, const void *b)
{
	double	x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* The q-quantile (0..1) of n values, nearest rank; NAN if none. */
static double
lj_quantile(const double *v, size_t n, double q)
{
	double	*s, r;
	size_t	 k;

	if (n == 0 || (s = malloc(n * sizeof(*s))) == NULL)
		return NAN;
	memcpy(s, v, n * sizeof(*s));
	qsort(s, n, sizeof(*s), lj_cmp);
	k = (size_t)lrint(q * (double)(n - 1));
	r = s[k];
	free(s);
	return r;
}

static double
lj_pearson(const double *a, const double *b, size_t n)
{
	double	ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
	size_t	i;

	if (n < 3)
		return 0;
	for (i = 0; i < n; i++) {
		ma += a[i];
		mb += b[i];
	}
	ma /= (double)n;
	mb /= (double)n;
	for (i = 0; i < n; i++) {
		sab += (a[i] - ma) * (b[i] - mb);
		saa += (a[i] - ma) * (a[i] - ma);
		sbb += (b[i] - mb) * (b[i] - mb);
	}
	return saa > 0 && sbb > 0 ? sab / sqrt(saa * sbb) : 0;
}

/*
 * Print a mask from the landmarks (image coordinates; the subject's
 * left is the image's right). The skull and hair line, which the
 * detector does not see, are put up from the eyes by the face's height.
 */
static void
lj_print_mask(const char *photo, const double *p)
{
	static const struct { const char *fdp; int a, b; } pt[] = {
		{ "2.1", 8, 8 }, { "2.13", 12, 12 }, { "2.14", 4, 4 },
		{ "5.3", 15, 15 }, { "5.4", 1, 1 },
		{ "4.1", 22, 22 }, { "4.2", 21, 21 }, { "4.3", 24, 24 },
		{ "4.4", 19, 19 }, { "4.5", 26, 26 }, { "4.6", 17, 17 },
		{ "3.5", 43, 46 }, { "3.6", 37, 40 }, { "3.7", 45, 45 },
		{ "3.8", 39, 39 }, { "3.11", 42, 42 }, { "3.12", 36, 36 },
		{ "9.1", 35, 35 }, { "9.2", 31, 31 }, { "9.3", 30, 30 },
		{ "8.1", 51, 51 }, { "8.2", 57, 57 }, { "8.3", 54, 54 },
		{ "8.4", 48, 48 }
	};
	double	ex, ey, dx, dy;
	size_t	i;

	ex = (p[72] + p[90]) / 2;	/* 36 and 45 */
	ey = (p[73] + p[91]) / 2;
	dx = p[16] - ex;		/* eyes to chin */
	dy = p[17] - ey;
	printf("# %s: placed from dlib's 68 landmarks (lipjudge mask)\n",
	    photo);
	printf("# LiveMail face mask: MPEG-4 feature points (ISO/IEC "
	    "14496-2 Annex C)\n");
	printf("11.4 %.2f %.2f\n", ex - dx * 1.05, ey - dy * 1.05);
	printf("11.1 %.2f %.2f\n", ex - dx * 0.4, ey - dy * 0.4);
	for (i = 0; i < sizeof(pt) / sizeof(pt[0]); i++)
		printf("%s %.2f %.2f\n", pt[i].fdp,
		    (p[2 * pt[i].a] + p[2 * pt[i].b]) / 2,
		    (p[2 * pt[i].a + 1] + p[2 * pt[i].b + 1]) / 2);
}

static int
cmd_mask(const char *photo)
{
	struct landmark68	*lm;
	struct image		 im;
	double			 p[2 * LANDMARK68_N];
	char			 err[512], *buf;
	size_t			 len;

	if ((buf = lj_read(photo, &len)) == NULL) {
		perror(photo);
		return 2;
	}
	if (photo_decode(buf, len, &im, NULL, err, sizeof(err)) != 0) {
		fprintf(stderr, "%s: %s\n", photo, err);
		return 2;
	}
	free(buf);
	if ((lm = landmark68_open(NULL, err, sizeof(err))) == NULL) {
		fprintf(stderr, "%s\n", err);
		return 2;
	}
	if (landmark68_detect(lm, im.px, im.w, im.h, im.stride, im.channels,
	    NULL, p, NULL, err, sizeof(err)) < 1) {
		fprintf(stderr, "%s: no face found\n", photo);
		return 1;
	}
	lj_print_mask(photo, p);
	landmark68_close(lm);
	image_free(&im);
	return 0;
}

/* The character, its mask, the detector, the renderer, the photo's points. */
static int
lj_open(struct lj_run *r, const char *dir, const char *sheet)
{
	struct face_render_opts	 fo;
	char			 err[1024], path[4096], *buf;
	size_t			 len;
	double			 box[4], bw;
	int			 rv;

	memset(r, 0, sizeof(*r));
	r->sheet = sheet;
	if (character_load(dir, &r->c, err, sizeof(err)) == -1) {
		tap_ok(0, "load character: %s", err);
		return -1;
	}
	snprintf(path, sizeof(path), "%s/mask.txt", dir);
	if ((buf = lj_read(path, &len)) == NULL)
		return -1;
	rv = mask_parse(buf, len, &r->m, err, sizeof(err));
	free(buf);
	if (rv == -1) {
		tap_ok(0, "mask: %s", err);
		return -1;
	}
	r->near[0] = r->m.x[MASK_FP_9_3];
	r->near[1] = r->m.y[MASK_FP_9_3];
	if ((r->lm = landmark68_open(NULL, err, sizeof(err))) == NULL) {
		tap_ok(0, "dlib's predictor: %s", err);
		return -1;
	}
	face_render_opts_defaults(&fo);
	fo.mode = FACE_RENDER_PHOTO;
	fo.w = fo.h = 0;
	if (face_render_init(&r->fr, &fo, &r->c.model.mesh, &r->c.photo,
	    err, sizeof(err)) == -1 ||
	    face_model_mesh_init(&r->c.model, &r->cur) == -1) {
		tap_ok(0, "render: %s", err);
		return -1;
	}
	rv = landmark68_detect(r->lm, r->c.photo.px, r->c.photo.w,
	    r->c.photo.h, r->c.photo.stride, r->c.photo.channels, r->near,
	    r->p0, box,
	    err, sizeof(err));
	tap_ok(rv >= 1, "the detector finds the face in the photo");
	if (rv < 1)
		return -1;
	r->iod = lj_dist(r->p0, 36, 45);
	bw = box[2] - box[0];
	r->cx0 = (int)fmax(0, box[0] - bw * 0.35);
	r->cx1 = (int)fmin(r->c.photo.w, box[2] + bw * 0.35);
	r->cy0 = (int)fmax(0, box[1] - bw * 0.55);
	r->cy1 = (int)fmin(r->c.photo.h, box[3] + bw * 0.35);
	return 0;
}

static void
lj_close(struct lj_run *r)
{
	free(r->open);
	free(r->stab);
	free(r->seam);
	mesh_free(&r->cur);
	face_render_free(&r->fr);
	landmark68_close(r->lm);
	character_free(&r->c);
}

/* The largest of the channels' |dx| + |dy| (central differences). */
static int
lj_grad(const struct image *im, int x, int y)
{
	const uint8_t	*l, *rr, *u, *d;
	int		 c, g, best = 0;

	if (x < 1 || y < 1 || x >= im->w - 1 || y >= im->h - 1)
		return 0;
	l = im->px + (size_t)y * im->stride + (size_t)(x - 1) * im->channels;
	rr = l + 2 * im->channels;
	u = im->px + (size_t)(y - 1) * im->stride + (size_t)x * im->channels;
	d = u + 2 * im->stride;
	for (c = 0; c < 3; c++) {
		g = abs(rr[c] - l[c]) + abs(d[c] - u[c]);
		if (g > best)
			best = g;
	}
	return best;
}

static int
lj_touched(const struct image *a, const struct image *b, int x, int y)
{
	const uint8_t	*p, *q;
	int		 c;

	p = a->px + (size_t)y * a->stride + (size_t)x * a->channels;
	q = b->px + (size_t)y * b->stride + (size_t)x * b->channels;
	for (c = 0; c < 3; c++)
		if (abs(p[c] - q[c]) > LJ_TOUCH)
			return 1;
	return 0;
}

/* Grow (max) or shrink (min) the set t by r pixels, a square, in place. */
static void
lj_morph(uint8_t *t, uint8_t *tmp, int w, int h, int r, int grow)
{
	int	x, y, k, v;

	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			v = !grow;
			for (k = -r; k <= r; k++) {
				int	xx = x + k < 0 ? 0 : x + k >= w ?
				    w - 1 : x + k;
				uint8_t	b = t[(size_t)y * w + xx];

				v = grow ? v | b : v & b;
			}
			tmp[(size_t)y * w + x] = (uint8_t)v;
		}
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			v = !grow;
			for (k = -r; k <= r; k++) {
				int	yy = y + k < 0 ? 0 : y + k >= h ?
				    h - 1 : y + k;
				uint8_t	b = tmp[(size_t)yy * w + x];

				v = grow ? v | b : v & b;
			}
			t[(size_t)y * w + x] = (uint8_t)v;
		}
}

/*
 * The changed region of a frame as one solid piece: the pixels that
 * differ from the photo, closed by r (a texture moved by a fraction of
 * a pixel changes some pixels and not their neighbours).
 */
static int
lj_changed(const struct image *fr, const struct image *ph, uint8_t *t,
    int r)
{
	uint8_t	*tmp;
	int	 w = ph->w, h = ph->h, x, y;

	if ((tmp = malloc((size_t)w * h)) == NULL)
		return -1;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++)
			t[(size_t)y * w + x] = (uint8_t)lj_touched(fr, ph, x, y);
	lj_morph(t, tmp, w, h, r, 1);
	lj_morph(t, tmp, w, h, r, 0);
	free(tmp);
	return 0;
}

/*
 * The seam figure of one frame: along the border of the changed region
 * (where the rendered face meets the untouched photo; its pixels and
 * their outside neighbours), the pixels whose gradient is LJ_EDGE above
 * the photo's, in inter-ocular distances (a seam's length). 0 for an
 * invisible join. dump, if not NULL, gets them marked.
 */
static double
lj_seam(const struct image *fr, const struct image *ph, double iod,
    uint8_t *dump)
{
	static const int	 dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
	uint8_t			*t, *z;
	long			 n = 0;
	int			 w = ph->w, h = ph->h, x, y, k, r;

	r = (int)lrint(iod / 20);
	t = calloc((size_t)w * h, 1);
	z = calloc((size_t)w * h, 1);
	if (t == NULL || z == NULL || lj_changed(fr, ph, t, r < 1 ? 1 :
	    r) == -1) {
		free(t);
		free(z);
		return NAN;
	}
	for (y = 1; y < h - 1; y++)
		for (x = 1; x < w - 1; x++) {
			if (!t[(size_t)y * w + x])
				continue;
			for (k = 0; k < 4; k++)
				if (!t[(size_t)(y + dy[k]) * w + x + dx[k]]) {
					z[(size_t)y * w + x] = 1;
					z[(size_t)(y + dy[k]) * w + x +
					    dx[k]] = 1;
				}
		}
	for (y = 1; y < h - 1; y++)
		for (x = 1; x < w - 1; x++)
			if (z[(size_t)y * w + x] && lj_grad(fr, x, y) -
			    lj_grad(ph, x, y) > LJ_EDGE) {
				n++;
				if (dump != NULL)
					dump[(size_t)y * w + x] = 2;
			} else if (dump != NULL)
				dump[(size_t)y * w + x] = t[(size_t)y * w + x];
	free(t);
	free(z);
	return (double)n / iod;
}

/*
 * LJ_SEAM_DUMP=N:FILE.png: frame N with the changed region tinted and
 * the seam pixels green, to see what the seam figure counts.
 */
static void
lj_seam_dump(const struct lj_run *r, const struct image *im, size_t i)
{
	const char	*e = getenv("LJ_SEAM_DUMP"), *c;
	struct image	 o;
	uint8_t		*m, *png;
	size_t		 len, k;
	char		 err[128];
	FILE		*fp;

	if (e == NULL || (c = strchr(e, ':')) == NULL ||
	    strtoul(e, NULL, 10) != i || image_alloc(&o, im->w, im->h,
	    3) == -1)
		return;
	if ((m = calloc((size_t)im->w * im->h, 1)) == NULL) {
		image_free(&o);
		return;
	}
	lj_seam(im, &r->c.photo, r->iod, m);
	for (k = 0; k < (size_t)im->w * im->h; k++) {
		const uint8_t	*p = im->px + (k / im->w) * im->stride +
		    (k % im->w) * 4;
		uint8_t		*q = o.px + (k / im->w) * o.stride +
		    (k % im->w) * 3;

		q[0] = m[k] == 2 ? 0 : m[k] ? (uint8_t)(p[0] / 2 + 100) : p[0];
		q[1] = m[k] == 2 ? 255 : p[1];
		q[2] = m[k] == 2 ? 0 : m[k] ? (uint8_t)(p[2] / 2 + 100) : p[2];
	}
	if (png_encode(&o, &png, &len, err, sizeof(err)) == 0) {
		if ((fp = fopen(c + 1, "wb")) != NULL) {
			fwrite(png, 1, len, fp);
			fclose(fp);
		}
		free(png);
	}
	free(m);
	image_free(&o);
}

/* Which frames the sheet gets: every 10th, or every LJ_EVERY-th. */
static size_t
lj_every(void)
{
	const char	*e = getenv("LJ_EVERY");
	long		 n = e != NULL ? strtol(e, NULL, 10) : 10;

	return n >= 1 && n <= 1000 ? (size_t)n : 10;
}

/* Every 10th frame's face, cropped and doubled, into the sheet folder. */
static void
lj_sheet(const struct lj_run *r, const struct image *im, size_t i)
{
	struct image	 o;
	uint8_t		*png;
	size_t		 len;
	char		 path[4096], err[256];
	int		 x, y, w = r->cx1 - r->cx0, h = r->cy1 - r->cy0;
	FILE		*fp;

	if (r->sheet == NULL || i % lj_every() != 0 || w < 1 || h < 1 ||
	    image_alloc(&o, 2 * w, 2 * h, 3) == -1)
		return;
	for (y = 0; y < 2 * h; y++)
		for (x = 0; x < 2 * w; x++)
			memcpy(o.px + (size_t)y * o.stride + (size_t)x * 3,
			    im->px + (size_t)(r->cy0 + y / 2) * im->stride +
			    (size_t)(r->cx0 + x / 2) * im->channels, 3);
	if (png_encode(&o, &png, &len, err, sizeof(err)) == 0) {
		snprintf(path, sizeof(path), "%s/%04zu.png", r->sheet, i);
		if ((fp = fopen(path, "wb")) != NULL) {
			fwrite(png, 1, len, fp);
			fclose(fp);
		}
		free(png);
	}
	image_free(&o);
}

/*
 * Per frame: the median distance of the eye and nose points (27-47)
 * from the photo's own once the frame's mean shift is taken out, in
 * inter-ocular distances.
 */
static double
lj_stability(const struct lj_run *r, const double *p)
{
	double	mx = 0, my = 0, d[21];
	int	i;

	for (i = 27; i <= 47; i++) {
		mx += p[2 * i] - r->p0[2 * i];
		my += p[2 * i + 1] - r->p0[2 * i + 1];
	}
	mx /= 21;
	my /= 21;
	for (i = 27; i <= 47; i++)
		d[i - 27] = hypot(p[2 * i] - r->p0[2 * i] - mx,
		    p[2 * i + 1] - r->p0[2 * i + 1] - my);
	return lj_quantile(d, 21, 0.5) / r->iod;
}

/* Render every frame of fs, detect, measure. */
static int
lj_frames(struct lj_run *r, const struct fap_stream *fs)
{
	double	p[2 * LANDMARK68_N];
	char	err[512];
	size_t	i;
	int	rv;

	r->n = fs->nframes;
	r->open = calloc(r->n + 1, sizeof(double));
	r->stab = calloc(r->n + 1, sizeof(double));
	r->seam = calloc(r->n + 1, sizeof(double));
	if (r->open == NULL || r->stab == NULL || r->seam == NULL)
		return -1;
	for (i = 0; i < r->n; i++) {
		struct fap_frame	f = fs->frames[i];

		if (f.set[1] && (f.set[3] || f.set[4] || f.set[5]))
			f.set[1] = 0;	/* as the pipeline draws it */
		if (face_model_deform(&r->c.model, &f, &r->cur) == -1 ||
		    face_render_frame(&r->fr, &r->cur, err,
		    sizeof(err)) == -1) {
			tap_ok(0, "frame %zu: %s", i, err);
			return -1;
		}
		lj_sheet(r, &r->fr.t.color, i);
		r->seam[i] = lj_seam(&r->fr.t.color, &r->c.photo, r->iod,
		    NULL);
		lj_seam_dump(r, &r->fr.t.color, i);
		rv = landmark68_detect(r->lm, r->fr.t.color.px,
		    r->fr.t.color.w, r->fr.t.color.h, r->fr.t.color.stride,
		    r->fr.t.color.channels, r->near, p, NULL, err,
		    sizeof(err));
		if (rv < 1) {
			r->open[i] = r->stab[i] = NAN;
			continue;
		}
		r->found++;
		if (getenv("LJ_POINTS") != NULL && i % lj_every() == 0)
			for (rv = 48; rv < LANDMARK68_N; rv++)
				tap_diag("point %zu %d %.1f %.1f", i, rv,
				    2 * (p[2 * rv] - r->cx0),
				    2 * (p[2 * rv + 1] - r->cy0));
		r->open[i] = lj_opening(p);
		r->stab[i] = lj_stability(r, p);
	}
	return 0;
}

/*
 * The neutral frame against the photo inside the mask's bounding box
 * (which holds its hull).
 */
static void
lj_neutral(struct lj_run *r)
{
	struct fap_frame	 z;
	char			 err[256];
	double			 se = 0, psnr;
	long			 n = 0;
	int			 x, y, c, i, bx0, by0, bx1, by1;

	bx0 = r->c.photo.w;
	by0 = r->c.photo.h;
	bx1 = by1 = 0;
	for (i = 0; i < MASK_NPOINTS; i++) {
		bx0 = (int)fmin(bx0, floor(r->m.x[i]));
		by0 = (int)fmin(by0, floor(r->m.y[i]));
		bx1 = (int)fmax(bx1, ceil(r->m.x[i]));
		by1 = (int)fmax(by1, ceil(r->m.y[i]));
	}
	fap_frame_clear(&z);
	face_model_deform(&r->c.model, &z, &r->cur);
	face_render_frame(&r->fr, &r->cur, err, sizeof(err));
	for (y = by0; y < by1 && y < r->c.photo.h; y++)
		for (x = bx0; x < bx1 && x < r->c.photo.w; x++) {
			const uint8_t *p = r->fr.t.color.px +
			    (size_t)y * r->fr.t.color.stride + (size_t)x * 4;
			const uint8_t *q = r->c.photo.px +
			    (size_t)y * r->c.photo.stride +
			    (size_t)x * r->c.photo.channels;

			for (c = 0; c < 3; c++)
				se += (double)(p[c] - q[c]) * (p[c] - q[c]);
			n += 3;
		}
	psnr = se > 0 && n > 0 ? 10 * log10(255.0 * 255 * n / se) : 99;
	tap_diag("figure psnr %.2f", psnr);
	tap_ok(psnr >= 30, "the neutral frame is the photo inside the mask's "
	    "box: PSNR %.1f dB (want >= 30)", psnr);
}

/* Face found, stable eyes and nose, the seams: for say and play. */
static void
lj_common(struct lj_run *r)
{
	double	*v, s, smax = 0;
	size_t	 i, k = 0;

	tap_diag("figure found %.4f", (double)r->found / (double)r->n);
	tap_ok(r->found == r->n, "the face found on %zu of %zu frames",
	    r->found, r->n);
	if ((v = calloc(r->n + 1, sizeof(double))) == NULL)
		return;
	for (i = 0; i < r->n; i++)
		if (!isnan(r->stab[i]))
			v[k++] = r->stab[i];
	s = lj_quantile(v, k, 0.5);
	tap_diag("figure stability %.4f", s);
	tap_ok(s <= 0.02, "eyes and nose (27-47) stay: median %.4f IOD "
	    "(want <= 0.02)", s);
	s = 0;
	for (i = 0; i < r->n; i++) {
		s += r->seam[i];
		smax = fmax(smax, r->seam[i]);
	}
	tap_diag("figure seam-mean %.4f", s / (double)r->n);
	tap_diag("figure seam-max %.4f", smax);
	free(v);
}

/* The speech's loudness per frame (RMS). */
static double *
lj_loudness(const struct speech_result *sr, size_t n, int fps)
{
	double	*loud, sum;
	size_t	 i, k, s0, s1;

	if ((loud = calloc(n + 1, sizeof(double))) == NULL)
		return NULL;
	for (i = 0; i < n; i++) {
		s0 = (size_t)((double)i / fps * SPEECH_SAMPLE_RATE);
		s1 = (size_t)((double)(i + 1) / fps * SPEECH_SAMPLE_RATE);
		if (s1 > sr->nsamples)
			s1 = sr->nsamples;
		sum = 0;
		for (k = s0; k < s1; k++)
			sum += (double)sr->pcm[k] * sr->pcm[k];
		loud[i] = s1 > s0 ? sqrt(sum / (double)(s1 - s0)) : 0;
	}
	return loud;
}

/*
 * The opening against loudness at the best lag: lag L pairs the mouth
 * of frame i with the voice of frame i + L (L > 0: the mouth leads).
 * Frames without a face are left out.
 */
static double
lj_lag_best(const struct lj_run *r, const double *loud, int *best_lag)
{
	double	*a, *b, best = -2, rr;
	size_t	 i, k;
	int	 lag;

	a = calloc(r->n + 1, sizeof(double));
	b = calloc(r->n + 1, sizeof(double));
	*best_lag = 99;
	for (lag = -LJ_LAG_LAG; a != NULL && b != NULL && lag <= LJ_LAG_LEAD;
	    lag++) {
		for (i = k = 0; i < r->n; i++) {
			long	j = (long)i + lag;

			if (j < 0 || j >= (long)r->n || isnan(r->open[i]))
				continue;
			a[k] = r->open[i];
			b[k++] = loud[j];
		}
		rr = lj_pearson(a, b, k);
		tap_diag("lag %+d frames (mouth leads): r = %.3f", lag, rr);
		if (rr > best) {
			best = rr;
			*best_lag = lag;
		}
	}
	free(a);
	free(b);
	return best;
}

/* Lip sync: r, closed on p/b/m, the 90th percentile. */
static void
lj_speech(const struct lj_run *r, const struct fap_stream *fs,
    const double *loud)
{
	double	*v, q;
	size_t	 i, k = 0, all = 0;
	int	 lag;

	if (getenv("LJ_SERIES") != NULL)
		for (i = 0; i < r->n; i++)
			tap_diag("series %zu %.4f %.0f %d %d %d", i, r->open[i],
			    loud[i], anim_frame_viseme(&fs->frames[i]),
			    anim_lip_gap(&fs->frames[i]),
			    anim_lips_rounded(&fs->frames[i]));
	q = lj_lag_best(r, loud, &lag);
	tap_diag("figure r %.3f", q);
	tap_diag("figure lag %d", lag);
	tap_ok(q >= 0.6, "lip opening follows loudness: r = %.3f at lag %+d "
	    "(want >= 0.6)", q, lag);
	if ((v = calloc(r->n + 1, sizeof(double))) == NULL)
		return;
	for (i = 0; i < r->n; i++)
		if (fs->frames[i].set[1] &&
		    anim_frame_viseme(&fs->frames[i]) == 1 &&
		    !isnan(r->open[i]))
			v[k++] = r->open[i];
	q = lj_quantile(v, k, 0.5);
	tap_diag("figure pbm-median %.4f", q);
	tap_ok(k > 0 && q <= 0.03, "lips shut on p, b, m: median opening "
	    "%.4f on %zu frames (want <= 0.03)", q, k);
	for (i = 0; i < r->n; i++)
		if (!isnan(r->open[i]))
			v[all++] = r->open[i];
	q = lj_quantile(v, all, 0.9);
	tap_diag("figure open-p90 %.4f", q);
	tap_diag("figure open-median %.4f", lj_quantile(v, all, 0.5));
	tap_ok(q >= 0.15 && q <= 0.35, "90th percentile opening %.4f (want "
	    "0.15..0.35)", q);
	tap_diag("figure open-neutral %.4f", lj_opening(r->p0));
	free(v);
}

static int
cmd_say(const char *dir, const char *text, const char *sheet)
{
	struct lj_run		 r;
	struct speech_result	 sr;
	struct anim_opts	 ao;
	struct fap_stream	 fs;
	char			 err[1024];
	double			*loud;

	memset(&fs, 0, sizeof(fs));
	if (lj_open(&r, dir, sheet) == -1)
		goto out;
	if (speech_init("en", err, sizeof(err)) == -1 ||
	    speech_synth(text, NULL, &sr, err, sizeof(err)) == -1) {
		tap_ok(0, "speech: %s", err);
		goto out;
	}
	anim_opts_init(&ao);	/* as livemail say: blinks, head, brows */
	ao.fps = 25;
	if (anim_build(&sr, NULL, 0, &ao, &fs, err, sizeof(err)) == -1) {
		tap_ok(0, "anim: %s", err);
		speech_result_free(&sr);
		goto out;
	}
	lj_neutral(&r);
	if (lj_frames(&r, &fs) == 0) {
		tap_ok(r.n > 25, "%zu frames rendered in photo mode at %dx%d",
		    r.n, r.c.photo.w, r.c.photo.h);
		lj_common(&r);
		if ((loud = lj_loudness(&sr, r.n, ao.fps)) != NULL)
			lj_speech(&r, &fs, loud);
		free(loud);
	}
	speech_result_free(&sr);
out:
	fap_stream_free(&fs);
	lj_close(&r);
	return tap_done();
}

static int
cmd_play(const char *dir, const char *fap, const char *sheet)
{
	struct lj_run		 r;
	struct fap_stream	 fs;
	char			 err[1024], *buf;
	size_t			 len;

	memset(&fs, 0, sizeof(fs));
	if (lj_open(&r, dir, sheet) == -1)
		goto out;
	if ((buf = lj_read(fap, &len)) == NULL ||
	    fap_file_parse(buf, len, &fs, err, sizeof(err)) == -1) {
		tap_ok(0, "%s: %s", fap, buf == NULL ? "cannot read" : err);
		free(buf);
		goto out;
	}
	free(buf);
	if (lj_frames(&r, &fs) == 0) {
		tap_ok(r.n > 0, "%zu frames rendered", r.n);
		lj_common(&r);
	}
out:
	fap_stream_free(&fs);
	lj_close(&r);
	return tap_done();
}

int
main(int argc, char *argv[])
{
	if (argc == 3 && strcmp(argv[1], "mask") == 0)
		return cmd_mask(argv[2]);
	if ((argc == 4 || argc == 5) && strcmp(argv[1], "say") == 0)
		return cmd_say(argv[2], argv[3], argc == 5 ? argv[4] : NULL);
	if ((argc == 4 || argc == 5) && strcmp(argv[1], "play") == 0)
		return cmd_play(argv[2], argv[3], argc == 5 ? argv[4] : NULL);
	fprintf(stderr, "usage: lipjudge mask PHOTO | say DIR TEXT [SHEETS] "
	    "| play DIR FILE.fap [SHEETS]\n");
	return 2;
}
