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
 * Mask detection in two passes. First a 128-pixel thumbnail is split
 * into skin and not-skin by the chroma of the pixel (a Gaussian around
 * the skin cluster in JPEG YCbCr, ITU-T T.871): the largest blob is the
 * face box. Then the box is resampled to 128 pixels wide and the dark
 * features (pupils, lashes, brows, nostrils, the line between the lips)
 * stand out in a black top-hat of the luma; the best symmetric pair in
 * the upper part is the pupils and the darkest row below them the
 * mouth. mask_fit() places the other points.
 */

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "mask.h"
#include "mask_detect.h"
#include "mask_landmark.h"

#define MD_SMALL	128	/* the skin thumbnail's longer side */
#define MD_FACEW	128	/* the face crop's width */
#define MD_MAXH		224	/* the face crop's height at most */
#define MD_NCAND	12	/* dark blobs tried as pupils */
#define MD_NBOX		3	/* skin blobs tried as faces */
#define MD_MINBLOB	8.0	/* top-hat response of a pupil at least */
#define MD_MINMOUTH	4.0	/* mean response along the mouth at least */
#define MD_TPL_MOUTH	0.98	/* mouth below the eyes if none is seen */

/* The skin cluster in Cb, Cr and its spread, and the least luma. */
#define MD_SKIN_CB	110.0
#define MD_SKIN_CR	150.0
#define MD_SKIN_SD	8.0
#define MD_SKIN_Y	70.0

struct mask_detect_cand {
	float	v;
	int	x, y;
};

static void
mask_detect_ycc(double r, double g, double b, double *y, double *cb, double *cr)
{
	*y = 0.299 * r + 0.587 * g + 0.114 * b;
	*cb = 128 - 0.168736 * r - 0.331264 * g + 0.5 * b;
	*cr = 128 + 0.5 * r - 0.418688 * g - 0.081312 * b;
}

/* 3x3 erosion (op 0) or dilation (op 1) of a 0/1 map; outside is 0. */
static void
mask_detect_morph(const uint8_t *src, uint8_t *dst, int w, int h, int op)
{
	int	x, y, dx, dy, v, xx, yy;

	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			v = op == 0;
			for (dy = -1; dy <= 1; dy++)
				for (dx = -1; dx <= 1; dx++) {
					xx = x + dx;
					yy = y + dy;
					if (xx < 0 || yy < 0 || xx >= w ||
					    yy >= h) {
						if (op == 0)
							v = 0;
						continue;
					}
					if (op == 0 && !src[yy * w + xx])
						v = 0;
					if (op == 1 && src[yy * w + xx])
						v = 1;
				}
			dst[y * w + x] = (uint8_t)v;
		}
}

/*
 * Face boxes (x0, y0, x1, y1 in photo pixels) around the MD_NBOX largest
 * skin blobs, largest first. Returns how many, or -1 if out of memory.
 */
static int
mask_detect_face_boxes(const struct image *rgb, int box[][4])
{
	uint8_t		*skin, *tmp;
	int		*stack;
	int		 k, w2, h2, x, y, i, j, n, sp, area, nb = 0;
	int		 barea[MD_NBOX], cx0, cy0, cx1, cy1;
	double		 r, g, b, yy, cb, cr, d2;
	const uint8_t	*p;

	k = (int)ceil((rgb->w > rgb->h ? rgb->w : rgb->h) / (double)MD_SMALL);
	if (k < 1)
		k = 1;
	w2 = rgb->w / k;
	h2 = rgb->h / k;
	if (w2 < 8 || h2 < 8)
		return 0;
	skin = calloc((size_t)w2 * h2, 1);
	tmp = calloc((size_t)w2 * h2, 1);
	stack = calloc((size_t)w2 * h2, sizeof(*stack));
	if (skin == NULL || tmp == NULL || stack == NULL) {
		free(skin);
		free(tmp);
		free(stack);
		return -1;
	}
	for (y = 0; y < h2; y++)
		for (x = 0; x < w2; x++) {
			r = g = b = 0;
			for (j = 0; j < k; j++) {
				p = rgb->px + (size_t)(y * k + j) *
				    rgb->stride + (size_t)x * k * 3;
				for (i = 0; i < k; i++, p += 3) {
					r += p[0];
					g += p[1];
					b += p[2];
				}
			}
			n = k * k;
			mask_detect_ycc(r / n, g / n, b / n, &yy, &cb, &cr);
			d2 = ((cb - MD_SKIN_CB) * (cb - MD_SKIN_CB) +
			    (cr - MD_SKIN_CR) * (cr - MD_SKIN_CR)) /
			    (MD_SKIN_SD * MD_SKIN_SD);
			skin[y * w2 + x] = d2 < 4 && yy > MD_SKIN_Y;
		}
	/* An opening drops thin skin-coloured edges in the background. */
	mask_detect_morph(skin, tmp, w2, h2, 0);
	mask_detect_morph(tmp, skin, w2, h2, 1);
	for (i = 0; i < w2 * h2; i++) {
		if (skin[i] != 1)
			continue;
		/* Flood fill with an explicit stack; 2 marks visited. */
		sp = 0;
		stack[sp++] = i;
		skin[i] = 2;
		area = 0;
		cx0 = cx1 = i % w2;
		cy0 = cy1 = i / w2;
		while (sp > 0) {
			j = stack[--sp];
			x = j % w2;
			y = j / w2;
			area++;
			cx0 = x < cx0 ? x : cx0;
			cx1 = x > cx1 ? x : cx1;
			cy0 = y < cy0 ? y : cy0;
			cy1 = y > cy1 ? y : cy1;
			if (x > 0 && skin[j - 1] == 1)
				skin[stack[sp++] = j - 1] = 2;
			if (x < w2 - 1 && skin[j + 1] == 1)
				skin[stack[sp++] = j + 1] = 2;
			if (y > 0 && skin[j - w2] == 1)
				skin[stack[sp++] = j - w2] = 2;
			if (y < h2 - 1 && skin[j + w2] == 1)
				skin[stack[sp++] = j + w2] = 2;
		}
		if (area < 16 || area * 100 < w2 * h2)
			continue;
		/* Insert by area, dropping the smallest when full. */
		if (nb == MD_NBOX && barea[MD_NBOX - 1] >= area)
			continue;
		if (nb < MD_NBOX)
			nb++;
		for (j = nb - 1; j > 0 && barea[j - 1] < area; j--) {
			barea[j] = barea[j - 1];
			memcpy(box[j], box[j - 1], sizeof(box[j]));
		}
		barea[j] = area;
		box[j][0] = cx0 * k;
		box[j][1] = cy0 * k;
		box[j][2] = (cx1 + 1) * k;
		box[j][3] = (cy1 + 1) * k;
	}
	free(skin);
	free(tmp);
	free(stack);
	return nb;
}

static int
mask_detect_isskin(const uint8_t *p)
{
	double	y, cb, cr;

	mask_detect_ycc(p[0], p[1], p[2], &y, &cb, &cr);
	return ((cb - MD_SKIN_CB) * (cb - MD_SKIN_CB) +
	    (cr - MD_SKIN_CR) * (cr - MD_SKIN_CR)) /
	    (MD_SKIN_SD * MD_SKIN_SD) < 4 && y > MD_SKIN_Y;
}

/*
 * The hairline (11.1): going up the face's midline from between the
 * brows, the first band across it that is no longer forehead: mostly
 * not skin-coloured, or a fifth darker or lighter than the forehead
 * (blond hair has the chroma of skin). The template's guess stays if
 * the scan finds no forehead or no end to it.
 */
static void
mask_detect_hairline(const struct image *rgb, struct mask *m)
{
	const uint8_t	*p;
	double		 ex, ey, ux, uy, s, t, a, x, y, step, yy, cb, cr;
	double		 lum, ref = 0;
	int		 n, k, i = 0;

	ex = (m->x[MASK_FP_3_5] + m->x[MASK_FP_3_6]) / 2;
	ey = (m->y[MASK_FP_3_5] + m->y[MASK_FP_3_6]) / 2;
	s = hypot(m->x[MASK_FP_3_5] - m->x[MASK_FP_3_6],
	    m->y[MASK_FP_3_5] - m->y[MASK_FP_3_6]);
	ux = (m->x[MASK_FP_3_5] - m->x[MASK_FP_3_6]) / s;
	uy = (m->y[MASK_FP_3_5] - m->y[MASK_FP_3_6]) / s;
	step = fmax(1, s / 40);
	for (t = 0.3 * s; t < 1.8 * s; t += step, i++) {
		n = k = 0;
		lum = 0;
		for (a = -0.12 * s; a <= 0.12 * s; a += step) {
			/* Up the midline: minus the down axis (-uy, ux). */
			x = ex + uy * t + ux * a;
			y = ey - ux * t + uy * a;
			if (x < 0 || y < 0 || x >= rgb->w || y >= rgb->h)
				continue;
			p = rgb->px + (size_t)y * rgb->stride + (size_t)x * 3;
			mask_detect_ycc(p[0], p[1], p[2], &yy, &cb, &cr);
			lum += yy;
			n++;
			k += mask_detect_isskin(p);
		}
		if (n == 0)
			return;
		lum /= n;
		if (i < 3) {
			if (k * 10 < n * 7)
				return;		/* no forehead to follow */
			ref += lum / 3;
			continue;
		}
		if (k * 10 < n * 4 || fabs(lum - ref) > 0.2 * ref)
			break;
	}
	if (t >= 1.8 * s)
		return;
	m->x[MASK_FP_11_1] = ex + uy * t;
	m->y[MASK_FP_11_1] = ey - ux * t;
	/* The top of the skull at least 0.4 pupil distances above it. */
	if ((m->x[MASK_FP_11_4] - ex) * -uy + (m->y[MASK_FP_11_4] - ey) * ux >
	    -(t + 0.4 * s)) {
		m->x[MASK_FP_11_4] = ex + uy * (t + 0.4 * s);
		m->y[MASK_FP_11_4] = ey - ux * (t + 0.4 * s);
	}
}

/* Luma of the box resampled to cw x ch: area mean or bilinear. */
static void
mask_detect_crop(const struct image *rgb, const int box[4], double s,
    float *out, int cw, int ch)
{
	const uint8_t	*p;
	double		 fx, fy, ax, ay, v, sum;
	int		 x, y, sx0, sx1, sy0, sy1, i, j, ix, iy, c;

	for (y = 0; y < ch; y++)
		for (x = 0; x < cw; x++) {
			if (s < 1) {
				sx0 = box[0] + (int)(x / s);
				sx1 = box[0] + (int)((x + 1) / s);
				sy0 = box[1] + (int)(y / s);
				sy1 = box[1] + (int)((y + 1) / s);
				sx1 = sx1 > sx0 ? sx1 : sx0 + 1;
				sy1 = sy1 > sy0 ? sy1 : sy0 + 1;
				sx1 = sx1 < rgb->w ? sx1 : rgb->w;
				sy1 = sy1 < rgb->h ? sy1 : rgb->h;
				sum = 0;
				for (j = sy0; j < sy1; j++) {
					p = rgb->px + (size_t)j * rgb->stride +
					    (size_t)sx0 * 3;
					for (i = sx0; i < sx1; i++, p += 3)
						sum += 0.299 * p[0] +
						    0.587 * p[1] + 0.114 * p[2];
				}
				c = (sx1 - sx0) * (sy1 - sy0);
				out[y * cw + x] = c > 0 ? (float)(sum / c) : 0;
				continue;
			}
			fx = box[0] + (x + 0.5) / s - 0.5;
			fy = box[1] + (y + 0.5) / s - 0.5;
			fx = fmin(fmax(fx, 0), rgb->w - 1.001);
			fy = fmin(fmax(fy, 0), rgb->h - 1.001);
			ix = (int)fx;
			iy = (int)fy;
			ax = fx - ix;
			ay = fy - iy;
			v = 0;
			for (j = 0; j < 2; j++)
				for (i = 0; i < 2; i++) {
					p = rgb->px + (size_t)(iy + j) *
					    rgb->stride + (size_t)(ix + i) * 3;
					v += (0.299 * p[0] + 0.587 * p[1] +
					    0.114 * p[2]) * (i ? ax : 1 - ax) *
					    (j ? ay : 1 - ay);
				}
			out[y * cw + x] = (float)v;
		}
}

/* Running max (op 1) or min (op 0) over 2r+1 along x (dx 1) or y. */
static void
mask_detect_extreme(const float *src, float *dst, int w, int h, int r,
    int alongx, int op)
{
	int	x, y, t, lo, hi, n = alongx ? w : h;
	float	v, q;

	for (y = 0; y < (alongx ? h : w); y++)
		for (x = 0; x < n; x++) {
			lo = x - r < 0 ? 0 : x - r;
			hi = x + r >= n ? n - 1 : x + r;
			v = alongx ? src[y * w + lo] : src[lo * w + y];
			for (t = lo + 1; t <= hi; t++) {
				q = alongx ? src[y * w + t] : src[t * w + y];
				v = op ? (q > v ? q : v) : (q < v ? q : v);
			}
			if (alongx)
				dst[y * w + x] = v;
			else
				dst[x * w + y] = v;
		}
}

/*
 * The binomial kernel 1 4 6 4 1 along one axis: n lines of len samples,
 * a sample step apart and the lines line apart; weights renormalised at
 * the edges.
 */
static void
mask_detect_pass(const float *in, float *out, int n, int len, int step,
    int line)
{
	static const float	 k[5] = { 1, 4, 6, 4, 1 };
	int			 l, i, t, ii;
	float			 s, ws;

	for (l = 0; l < n; l++)
		for (i = 0; i < len; i++) {
			s = ws = 0;
			for (t = -2; t <= 2; t++) {
				ii = i + t;
				if (ii < 0 || ii >= len)
					continue;
				s += k[t + 2] * in[l * line + ii * step];
				ws += k[t + 2];
			}
			out[l * line + i * step] = s / ws;
		}
}

/* One pass of the kernel along x and y. */
static void
mask_detect_smooth(float *v, float *tmp, int w, int h)
{
	mask_detect_pass(v, tmp, h, w, 1, w);
	mask_detect_pass(tmp, v, w, h, w, 1);
}

static int
mask_detect_cand_cmp(const void *a, const void *b)
{
	const struct mask_detect_cand	*p = a, *q = b;

	return p->v < q->v ? 1 : p->v > q->v ? -1 : 0;
}

/*
 * Pupils and mouth in the crop. th is the black top-hat, sm its
 * smoothed copy. Returns 1 with the three points, 0 if none fit.
 */
static int
mask_detect_features(const float *th, const float *sm, int cw, int ch,
    double mind, double *rx, double *ry, double *lx, double *ly, double *mx,
    double *my)
{
	struct mask_detect_cand	 c[MD_NCAND * 8];
	int		 nc = 0, x, y, dx, dy, i, j, ok, n;
	double		 best = -1e9, sc, sym, mid, ey, d, prof, bprof;
	double		 ux, uy, t, a;

	for (y = 0; y < ch; y++)
		for (x = 0; x < cw; x++) {
			if (sm[y * cw + x] <= MD_MINBLOB)
				continue;
			ok = 1;
			for (dy = -3; dy <= 3 && ok; dy++)
				for (dx = -3; dx <= 3; dx++) {
					if (x + dx < 0 || x + dx >= cw ||
					    y + dy < 0 || y + dy >= ch ||
					    (dx == 0 && dy == 0))
						continue;
					if (sm[(y + dy) * cw + x + dx] >
					    sm[y * cw + x]) {
						ok = 0;
						break;
					}
				}
			if (!ok)
				continue;
			if (nc == (int)(sizeof(c) / sizeof(c[0]))) {
				qsort(c, (size_t)nc, sizeof(c[0]),
				    mask_detect_cand_cmp);
				nc = MD_NCAND;
			}
			c[nc].v = sm[y * cw + x];
			c[nc].x = x;
			c[nc].y = y;
			nc++;
		}
	qsort(c, (size_t)nc, sizeof(c[0]), mask_detect_cand_cmp);
	if (nc > MD_NCAND)
		nc = MD_NCAND;
	*rx = *ry = *lx = *ly = 0;
	for (i = 0; i < nc; i++)
		for (j = 0; j < nc; j++) {
			dx = c[j].x - c[i].x;
			dy = c[j].y - c[i].y;
			if (dx < mind * cw || dx > 0.6 * cw ||
			    abs(dy) > 0.45 * dx || c[i].y > 0.7 * ch ||
			    c[j].y > 0.7 * ch)
				continue;
			mid = (c[i].x + c[j].x) / 2.0;
			sym = fabs(mid - cw / 2.0) / (cw / 2.0);
			sc = c[i].v + c[j].v - 40 * sym -
			    40 * abs(dy) / (double)dx;
			if (sc > best) {
				best = sc;
				*rx = c[i].x;
				*ry = c[i].y;
				*lx = c[j].x;
				*ly = c[j].y;
			}
		}
	if (best == -1e9)
		return 0;
	/*
	 * The mouth: the darkest line across the face between 0.6 and 1.4
	 * pupil distances below the eyes, searched along the face's own
	 * down axis so that a tilted head is followed.
	 */
	d = hypot(*lx - *rx, *ly - *ry);
	ux = (*lx - *rx) / d;
	uy = (*ly - *ry) / d;
	mid = (*rx + *lx) / 2;
	ey = (*ry + *ly) / 2;
	*mx = mid - uy * MD_TPL_MOUTH * d;
	*my = ey + ux * MD_TPL_MOUTH * d;
	bprof = MD_MINMOUTH;
	for (t = 0.6 * d; t <= 1.4 * d; t += 1) {
		prof = 0;
		n = 0;
		for (a = -0.3 * d; a <= 0.3 * d; a += 1) {
			x = (int)lround(mid - uy * t + ux * a);
			y = (int)lround(ey + ux * t + uy * a);
			if (x < 0 || y < 0 || x >= cw || y >= ch)
				continue;
			prof += th[y * cw + x];
			n++;
		}
		if (n > 0 && (prof /= n) > bprof) {
			bprof = prof;
			*mx = mid - uy * t;
			*my = ey + ux * t;
		}
	}
	return 1;
}

/*
 * Pull the points into the photo. Only the top of the skull may be cut
 * off by the frame; any other point well outside means a wrong guess:
 * returns -1 then.
 */
static int
mask_detect_clamp(struct mask *m, int w, int h)
{
	double	s, x, y;
	int	i;

	s = hypot(m->x[MASK_FP_3_5] - m->x[MASK_FP_3_6],
	    m->y[MASK_FP_3_5] - m->y[MASK_FP_3_6]);
	for (i = 0; i < MASK_NPOINTS; i++) {
		x = fmin(fmax(m->x[i], 0), w);
		y = fmin(fmax(m->y[i], 0), h);
		if (i != MASK_FP_11_4 &&
		    hypot(x - m->x[i], y - m->y[i]) > 0.25 * s)
			return -1;
		m->x[i] = x;
		m->y[i] = y;
	}
	/* 11.4 pressed onto the top edge must stay above 11.1. */
	if (m->y[MASK_FP_11_4] > m->y[MASK_FP_11_1] - 0.1 * s)
		return -1;
	return 0;
}

/*
 * Detect in one face box, where the pupils are at least mind of its
 * width apart; 1 found, 0 not, -1 out of memory.
 */
static int
mask_detect_try(const struct image *rgb, const int box[4], double mind,
    struct mask *m)
{
	float	*v = NULL, *cl = NULL, *t = NULL, *sm = NULL;
	int	 cw, ch, i, found = 0;
	double	 s, rx, ry, lx, ly, mx, my;

	if (box[2] - box[0] < 8 || box[3] - box[1] < 8)
		return 0;
	s = (double)MD_FACEW / (box[2] - box[0]);
	cw = MD_FACEW;
	ch = (int)lround((box[3] - box[1]) * s);
	if (ch > MD_MAXH)
		ch = MD_MAXH;	/* a face box run into the neck: keep the top */
	if (ch < 16)
		return 0;
	v = calloc((size_t)cw * ch, sizeof(*v));
	cl = calloc((size_t)cw * ch, sizeof(*cl));
	t = calloc((size_t)cw * ch, sizeof(*t));
	sm = calloc((size_t)cw * ch, sizeof(*sm));
	if (v == NULL || cl == NULL || t == NULL || sm == NULL) {
		found = -1;
		goto out;
	}
	mask_detect_crop(rgb, box, s, v, cw, ch);
	/* Black top-hat: a 15x9 closing minus the luma. */
	mask_detect_extreme(v, t, cw, ch, 7, 1, 1);
	mask_detect_extreme(t, cl, cw, ch, 4, 0, 1);
	mask_detect_extreme(cl, t, cw, ch, 7, 1, 0);
	mask_detect_extreme(t, cl, cw, ch, 4, 0, 0);
	for (i = 0; i < cw * ch; i++)
		sm[i] = cl[i] = cl[i] - v[i];
	mask_detect_smooth(sm, t, cw, ch);
	mask_detect_smooth(sm, t, cw, ch);
	if (!mask_detect_features(cl, sm, cw, ch, mind, &rx, &ry, &lx, &ly, &mx,
	    &my))
		goto out;
	mask_fit(box[0] + (rx + 0.5) / s, box[1] + (ry + 0.5) / s,
	    box[0] + (lx + 0.5) / s, box[1] + (ly + 0.5) / s,
	    box[0] + (mx + 0.5) / s, box[1] + (my + 0.5) / s, m);
	mask_detect_hairline(rgb, m);
	found = mask_detect_clamp(m, rgb->w, rgb->h) == 0 &&
	    mask_validate(m, rgb->w, rgb->h, NULL, 0) == 0;
 out:
	free(v);
	free(cl);
	free(t);
	free(sm);
	return found;
}

/* The skin-colour detector: 1 found, 0 the default, -1 out of memory. */
static int
mask_detect_skin(const struct image *rgb, struct mask *m)
{
	int	box[MD_NBOX + 1][4], nb, i, r = 0;

	mask_default(rgb->w, rgb->h, m);
	if (rgb->channels != 3 || rgb->px == NULL)
		return 0;
	if ((nb = mask_detect_face_boxes(rgb, box)) == -1)
		return -1;
	/* Last, for no skin (grey photo, colour cast): where portraits
	 * usually have the face. */
	box[nb][2] = (rgb->w < rgb->h ? rgb->w : rgb->h) / 2;
	box[nb][0] = (rgb->w - box[nb][2]) / 2;
	box[nb][2] += box[nb][0];
	box[nb][1] = rgb->h / 10;
	box[nb][3] = box[nb][1] + (int)((box[nb][2] - box[nb][0]) * 1.3);
	if (box[nb][3] > rgb->h)
		box[nb][3] = rgb->h;
	for (i = 0; i <= nb && r == 0; i++)
		r = mask_detect_try(rgb, box[i], i < nb ? 0.25 : 0.12, m);
	if (r != 1)
		mask_default(rgb->w, rgb->h, m);
	return r;
}

int
mask_detect_full(const struct image *rgb, struct mask *m, double *confidence,
    enum mask_detect_how *how)
{
	enum mask_detect_how	 h = MASK_DETECT_NONE;
	double			 c = 0;
	char			 err[256];
	int			 r;

	r = mask_landmark_detect(rgb, m, &c, err, sizeof(err));
	if (r == 1)
		h = MASK_DETECT_LANDMARKS;
	else if (r == 0) {
		/* The model saw no face: say so, never guess by colour. */
		mask_default(rgb->w, rgb->h, m);
		c = 0;
	} else {
		/* No model (built without dlib, or no file): skin colour. */
		r = mask_detect_skin(rgb, m);
		if (r == 1) {
			h = MASK_DETECT_SKIN;
			c = MASK_DETECT_SKIN_CONF;
		}
	}
	if (confidence != NULL)
		*confidence = c;
	if (how != NULL)
		*how = h;
	return r;
}

int
mask_detect_conf(const struct image *rgb, struct mask *m, double *confidence)
{
	return mask_detect_full(rgb, m, confidence, NULL);
}

int
mask_detect(const struct image *rgb, struct mask *m)
{
	return mask_detect_full(rgb, m, NULL, NULL);
}

const char *
mask_detect_how_name(enum mask_detect_how how)
{
	switch (how) {
	case MASK_DETECT_LANDMARKS:
		return "landmarks";
	case MASK_DETECT_SKIN:
		return "skin";
	default:
		return "none";
	}
}
