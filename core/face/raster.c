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
 * The software rasteriser: vertices to clip space, homogeneous clipping
 * (near plane, guard band), fixed-point edge functions with the top-left
 * rule, perspective-correct attributes, bilinear texels.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "raster.h"

#define RASTER_SUB	8		/* sub-pixel bits */
#define RASTER_ONE	(1 << RASTER_SUB)
#define RASTER_HALF	(RASTER_ONE / 2)
#define RASTER_ZSCALE	(1.0 / 1048576.0)	/* ortho depth: 2^20 px */
#define RASTER_POLY	12		/* 3 vertices + one per clip plane */
#define RASTER_PLANES	5		/* near, x+, x-, y+, y- */
#define RASTER_BAD	0x80		/* outcode: vertex not finite */
#define RASTER_LIMIT	2097152.0	/* |screen px| past the guard band */

/* A vertex in clip space with what is interpolated across triangles. */
struct raster_vtx {
	float	c[4];		/* clip x y z w */
	float	u, v;		/* texel coordinates, texel centres integer */
	float	l;		/* light intensity */
};

/* A vertex after the perspective divide. */
struct raster_svtx {
	int64_t	x, y;		/* pixels << RASTER_SUB */
	float	iw, z;		/* 1 / w, NDC z */
	float	u, v, l;	/* pre-multiplied by iw when perspective */
};

struct raster_mat {
	int	textured;
	uint8_t	rgb[3];
};

/* Everything one triangle needs; set up once per raster_draw(). */
struct raster_ctx {
	uint8_t		*px;
	size_t		 stride;
	float		*depth;
	uint8_t		*cov;
	int		 w, h;
	float		 guard;		/* guard band, in NDC units */
	const uint8_t	*tpx;
	size_t		 tstride;
	int		 tw, th, tch;
	int		 cull, ztest, persp, lit;
	int		 textured;	/* current triangle's material */
	uint8_t		 rgb[3];
	uint8_t		 cv;
};

int
raster_target_init(struct raster_target *t, int w, int h)
{
	size_t	n;

	memset(t, 0, sizeof(*t));
	if (image_alloc(&t->color, w, h, 4) == -1)
		return -1;
	n = (size_t)w * (size_t)h;
	t->depth = malloc(n * sizeof(float));
	t->covered = calloc(n, 1);
	if (t->depth == NULL || t->covered == NULL) {
		raster_target_free(t);
		return -1;
	}
	raster_target_clear_depth(t);
	return 0;
}

void
raster_target_free(struct raster_target *t)
{
	image_free(&t->color);
	free(t->depth);
	free(t->covered);
	free(t->scratch);
	memset(t, 0, sizeof(*t));
}

void
raster_target_clear(struct raster_target *t, const uint8_t rgba[4])
{
	uint8_t	*row;
	int	 x, y;

	row = t->color.px;
	for (x = 0; x < t->color.w; x++)
		memcpy(row + 4 * x, rgba, 4);
	for (y = 1; y < t->color.h; y++)
		memcpy(t->color.px + (size_t)y * t->color.stride, row,
		    (size_t)t->color.w * 4);
	raster_target_clear_depth(t);
}

void
raster_target_clear_depth(struct raster_target *t)
{
	size_t	i, n;

	n = (size_t)t->color.w * (size_t)t->color.h;
	for (i = 0; i < n; i++)
		t->depth[i] = INFINITY;
	memset(t->covered, 0, n);
}

int
raster_camera_ortho(struct raster_camera *c, double x0, double y0,
    double rw, double rh, int w, int h, enum raster_fit fit)
{
	double	sx, sy, s;

	memset(c, 0, sizeof(*c));
	if (!(rw > 0) || !(rh > 0) || w <= 0 || h <= 0)
		return -1;
	sx = w / rw;
	sy = h / rh;
	s = fit == RASTER_FIT_CROP ? fmax(sx, sy) : fmin(sx, sy);
	c->w = w;
	c->h = h;
	c->scale = s;
	c->ox = (w - rw * s) / 2;
	c->oy = (h - rh * s) / 2;
	/* NDC x = 2 * sx / w - 1, NDC y = 1 - 2 * sy / h (see raster.h). */
	c->m[0] = 2 * s / w;
	c->m[3] = 2 * (c->ox - x0 * s) / w - 1;
	c->m[5] = 2 * s / h;
	c->m[7] = 1 - 2 * ((y0 + rh) * s + c->oy) / h;
	c->m[10] = -RASTER_ZSCALE;
	c->m[15] = 1;
	return 0;
}

static void
raster_cross(const double a[3], const double b[3], double r[3])
{
	r[0] = a[1] * b[2] - a[2] * b[1];
	r[1] = a[2] * b[0] - a[0] * b[2];
	r[2] = a[0] * b[1] - a[1] * b[0];
}

static double
raster_unit(double v[3])
{
	double	n;

	n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	if (n > 0) {
		v[0] /= n;
		v[1] /= n;
		v[2] /= n;
	}
	return n;
}

int
raster_camera_look_at(struct raster_camera *c, const double eye[3],
    const double at[3], const double up[3], double fovy, int w, int h,
    double znear, double zfar)
{
	double	f[3], s[3], u[3], v[16], p[16], ff, aspect;
	int	i, j, k;

	memset(c, 0, sizeof(*c));
	if (w <= 0 || h <= 0 || !(fovy > 0 && fovy < 179) ||
	    !(znear > 0) || !(zfar > znear))
		return -1;
	for (i = 0; i < 3; i++)
		f[i] = at[i] - eye[i];
	if (!(raster_unit(f) > 0))
		return -1;
	raster_cross(f, up, s);
	if (!(raster_unit(s) > 1e-9))
		return -1;
	raster_cross(s, f, u);

	/* The view matrix of gluLookAt, then gluPerspective. */
	memset(v, 0, sizeof(v));
	for (i = 0; i < 3; i++) {
		v[i] = s[i];
		v[4 + i] = u[i];
		v[8 + i] = -f[i];
	}
	v[3] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
	v[7] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
	v[11] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
	v[15] = 1;
	memset(p, 0, sizeof(p));
	aspect = (double)w / h;
	ff = 1 / tan(fovy * M_PI / 360);
	p[0] = ff / aspect;
	p[5] = ff;
	p[10] = (zfar + znear) / (znear - zfar);
	p[11] = 2 * zfar * znear / (znear - zfar);
	p[14] = -1;
	for (i = 0; i < 4; i++)
		for (j = 0; j < 4; j++) {
			c->m[4 * i + j] = 0;
			for (k = 0; k < 4; k++)
				c->m[4 * i + j] += p[4 * i + k] * v[4 * k + j];
		}
	c->w = w;
	c->h = h;
	c->perspective = 1;
	c->scale = 0;
	return 0;
}

int
raster_camera_project(const struct raster_camera *c, const double p[3],
    double out[3])
{
	double	q[4];
	int	i;

	for (i = 0; i < 4; i++)
		q[i] = c->m[4 * i] * p[0] + c->m[4 * i + 1] * p[1] +
		    c->m[4 * i + 2] * p[2] + c->m[4 * i + 3];
	if (!(q[3] > 0) || q[2] + q[3] < 0)
		return -1;
	out[0] = (q[0] / q[3] + 1) * 0.5 * c->w;
	out[1] = (1 - q[1] / q[3]) * 0.5 * c->h;
	out[2] = q[2] / q[3];
	return 0;
}

void
raster_opts_defaults(struct raster_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->flags = RASTER_CULL_BACK;
	o->light[0] = -0.35f;
	o->light[1] = 0.45f;
	o->light[2] = 0.82f;
	o->ambient = 0.45f;
	o->diffuse = 0.6f;
}

void
raster_normals(const struct mesh *m, float *n)
{
	size_t		 i, k;
	const float	*a, *b, *c;
	float		 e1[3], e2[3], fn[3], len;

	memset(n, 0, m->nverts * 3 * sizeof(float));
	for (i = 0; i < m->ntris; i++) {
		if (m->tris[3 * i] >= m->nverts ||
		    m->tris[3 * i + 1] >= m->nverts ||
		    m->tris[3 * i + 2] >= m->nverts)
			continue;
		a = m->pos + 3 * m->tris[3 * i];
		b = m->pos + 3 * m->tris[3 * i + 1];
		c = m->pos + 3 * m->tris[3 * i + 2];
		for (k = 0; k < 3; k++) {
			e1[k] = b[k] - a[k];
			e2[k] = c[k] - a[k];
		}
		/* Unnormalised, so larger triangles weigh more. */
		fn[0] = e1[1] * e2[2] - e1[2] * e2[1];
		fn[1] = e1[2] * e2[0] - e1[0] * e2[2];
		fn[2] = e1[0] * e2[1] - e1[1] * e2[0];
		for (k = 0; k < 3; k++) {
			n[3 * m->tris[3 * i] + k] += fn[k];
			n[3 * m->tris[3 * i + 1] + k] += fn[k];
			n[3 * m->tris[3 * i + 2] + k] += fn[k];
		}
	}
	for (i = 0; i < m->nverts; i++) {
		float *v = n + 3 * i;

		len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
		if (len > 0 && isfinite(len)) {
			v[0] /= len;
			v[1] /= len;
			v[2] /= len;
		} else {
			v[0] = v[1] = 0;
			v[2] = 1;
		}
	}
}

static uint8_t
raster_srgb(float c)
{
	double	s;

	if (!(c > 0))
		return 0;
	if (c >= 1)
		return 255;
	/* IEC 61966-2-1 transfer function. */
	s = c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
	return (uint8_t)lrint(s * 255);
}

static int64_t
raster_floordiv(int64_t a, int64_t b)
{
	int64_t	q;

	q = a / b;
	if ((a % b != 0) && ((a < 0) != (b < 0)))
		q--;
	return q;
}

/*
 * Colours travel as three 16-bit lanes of a uint64_t (R bits 0-7, G
 * 16-23, B 32-39), so one multiply scales all channels: 255 * 256 + 128
 * still fits a lane.
 */
#define RASTER_LANES	0x000000ff00ff00ffULL
#define RASTER_ROUND	0x0000008000800080ULL

static inline __attribute__((always_inline)) uint64_t
raster_texel(const uint8_t *p, int ch)
{
	if (ch >= 3)
		return p[0] | (uint64_t)p[1] << 16 | (uint64_t)p[2] << 32;
	return p[0] * 0x0000000100010001ULL;
}

static inline __attribute__((always_inline)) uint64_t
raster_sample(const struct raster_ctx *x, float u, float v)
{
	const uint8_t	*r0, *r1;
	uint64_t	 fx, fy, top, bot;
	int		 ix, iy, x0, y0, dx, ch = x->tch;

	/* Clamp-to-edge; the negated tests also catch NaN. */
	if (!(u > 0))
		u = 0;
	else if (u > x->tw - 1)
		u = (float)(x->tw - 1);
	if (!(v > 0))
		v = 0;
	else if (v > x->th - 1)
		v = (float)(x->th - 1);
	ix = (int)(u * RASTER_ONE + 0.5f);
	iy = (int)(v * RASTER_ONE + 0.5f);
	x0 = ix >> RASTER_SUB;
	y0 = iy >> RASTER_SUB;
	fx = (unsigned)ix & (RASTER_ONE - 1);
	fy = (unsigned)iy & (RASTER_ONE - 1);
	dx = x0 < x->tw - 1 ? ch : 0;
	r0 = x->tpx + (size_t)y0 * x->tstride + (size_t)x0 * ch;
	r1 = y0 < x->th - 1 ? r0 + x->tstride : r0;
	top = ((raster_texel(r0, ch) * (RASTER_ONE - fx) +
	    raster_texel(r0 + dx, ch) * fx + RASTER_ROUND) >> RASTER_SUB) &
	    RASTER_LANES;
	bot = ((raster_texel(r1, ch) * (RASTER_ONE - fx) +
	    raster_texel(r1 + dx, ch) * fx + RASTER_ROUND) >> RASTER_SUB) &
	    RASTER_LANES;
	return ((top * (RASTER_ONE - fy) + bot * fy + RASTER_ROUND) >>
	    RASTER_SUB) & RASTER_LANES;
}

/* A triangle's attribute planes over its barycentric coordinates. */
struct raster_setup {
	float	ia;			/* 1 / twice the area */
	float	z0, dz1, dz2;
	float	w0, dw1, dw2;		/* 1 / w */
	float	u0, du1, du2;
	float	v0, dv1, dv2;
	float	l0, dl1, dl2;
	int64_t	st1, st2;		/* edge steps per pixel */
};

/*
 * One span of a row, e1 and e2 the edge functions at its first pixel.
 * Inlined with constant persp, tex and lit into the eight variants
 * below, so the per-pixel loop carries no mode tests.
 */
static inline __attribute__((always_inline)) void
raster_span(const struct raster_ctx *x, const struct raster_setup *q,
    int y, int lo, int hi, int64_t e1, int64_t e2, const int persp,
    const int tex, const int lit)
{
	uint8_t		*prow = x->px + (size_t)y * x->stride;
	float		*zrow = x->depth + (size_t)y * x->w;
	uint8_t		*crow = x->cov + (size_t)y * x->w;
	uint64_t	 flatc;
	int		 xx;

	flatc = x->rgb[0] | (uint64_t)x->rgb[1] << 16 |
	    (uint64_t)x->rgb[2] << 32;
	for (xx = lo; xx <= hi; xx++, e1 += q->st1, e2 += q->st2) {
		float		 b1 = (float)e1 * q->ia;
		float		 b2 = (float)e2 * q->ia;
		float		 z = q->z0 + b1 * q->dz1 + b2 * q->dz2;
		float		 pw = 1;
		uint64_t	 c;
		uint8_t		*o;

		if (x->ztest) {
			if (!(z < zrow[xx]))
				continue;
			zrow[xx] = z;
		}
		if (persp && (tex || lit))
			pw = 1.0f / (q->w0 + b1 * q->dw1 + b2 * q->dw2);
		if (tex)
			c = raster_sample(x,
			    (q->u0 + b1 * q->du1 + b2 * q->du2) * pw,
			    (q->v0 + b1 * q->dv1 + b2 * q->dv2) * pw);
		else
			c = flatc;
		if (lit) {
			float		l = (q->l0 + b1 * q->dl1 +
			    b2 * q->dl2) * pw;
			uint64_t	li;

			/* Intensity clamped to 0..1, in 1/256. */
			li = !(l > 0) ? 0 : l >= 1 ? RASTER_ONE :
			    (uint64_t)(l * RASTER_ONE + 0.5f);
			c = ((c * li + RASTER_ROUND) >> RASTER_SUB) &
			    RASTER_LANES;
		}
		o = prow + 4 * (size_t)xx;
		o[0] = (uint8_t)c;
		o[1] = (uint8_t)(c >> 16);
		o[2] = (uint8_t)(c >> 32);
		o[3] = 255;
		crow[xx] = x->cv;
	}
}

#define RASTER_SPAN(name, p, t, l)					\
static void								\
name(const struct raster_ctx *x, const struct raster_setup *q, int y,	\
    int lo, int hi, int64_t e1, int64_t e2)				\
{									\
	raster_span(x, q, y, lo, hi, e1, e2, p, t, l);			\
}
RASTER_SPAN(raster_span_000, 0, 0, 0)
RASTER_SPAN(raster_span_001, 0, 0, 1)
RASTER_SPAN(raster_span_010, 0, 1, 0)
RASTER_SPAN(raster_span_011, 0, 1, 1)
RASTER_SPAN(raster_span_100, 1, 0, 0)
RASTER_SPAN(raster_span_101, 1, 0, 1)
RASTER_SPAN(raster_span_110, 1, 1, 0)
RASTER_SPAN(raster_span_111, 1, 1, 1)
#undef RASTER_SPAN

static void (*const raster_spans[8])(const struct raster_ctx *,
    const struct raster_setup *, int, int, int, int64_t, int64_t) = {
	raster_span_000, raster_span_001, raster_span_010, raster_span_011,
	raster_span_100, raster_span_101, raster_span_110, raster_span_111
};

/*
 * The first k in 0..len + 1 with e + k * s >= 0 (s > 0, e < 0), and the
 * last k in -1..len with it (s < 0). A floating-point guess, then exact
 * integer steps: a 64-bit division per edge and row costs more than the
 * pixels of a small triangle.
 */
static inline int64_t
raster_first(int64_t e, int64_t s, int64_t len)
{
	double	g = (double)-e / (double)s;
	int64_t	k = g > len + 1 ? len + 1 : (int64_t)g;

	while (k <= len && e + k * s < 0)
		k++;
	while (k > 0 && e + (k - 1) * s >= 0)
		k--;
	return k;
}

static inline int64_t
raster_last(int64_t e, int64_t s, int64_t len)
{
	double	g = (double)e / (double)-s;
	int64_t	k = g > len ? len : g < -1 ? -1 : (int64_t)g;

	while (k < len && e + (k + 1) * s >= 0)
		k++;
	while (k >= 0 && e + k * s < 0)
		k--;
	return k;
}

/*
 * The same span by testing each pixel of a narrow box: the edge
 * functions are linear, so the pixels where all three are >= 0 are one
 * run, found exactly without the divisions above (most triangles of a
 * face at 176x144 are a few pixels wide).
 */
#define RASTER_SCAN	8

static inline void
raster_row_scan(const int64_t *er, const int64_t *st, int64_t *lo,
    int64_t *hi)
{
	int64_t	k, len = *hi;

	*lo = 0;
	*hi = -1;
	for (k = 0; k <= len; k++)
		if (er[0] + k * st[0] >= 0 && er[1] + k * st[1] >= 0 &&
		    er[2] + k * st[2] >= 0)
			break;
	if (k > len)
		return;
	*lo = k;
	for (k++; k <= len; k++)
		if (er[0] + k * st[0] < 0 || er[1] + k * st[1] < 0 ||
		    er[2] + k * st[2] < 0)
			break;
	*hi = k - 1;
}

/* The k in 0..len where all three edge functions e + k * s are >= 0. */
static inline void
raster_row(const int64_t *er, const int64_t *st, int64_t len, int64_t *lo,
    int64_t *hi)
{
	int64_t	k;
	int	i;

	*lo = 0;
	*hi = len;
	if (len < RASTER_SCAN) {
		raster_row_scan(er, st, lo, hi);
		return;
	}
	for (i = 0; i < 3 && *lo <= *hi; i++) {
		if (st[i] > 0) {
			if (er[i] < 0 && (k = raster_first(er[i], st[i],
			    len)) > *lo)
				*lo = k;
		} else if (st[i] < 0) {
			if ((k = raster_last(er[i], st[i], len)) < *hi)
				*hi = k;
		} else if (er[i] < 0)
			*hi = -1;
	}
}

/*
 * Vertex v to the screen, in fixed point, with what the spans
 * interpolate; -1 when the triangle is not to be drawn.
 */
static inline int
raster_project(const struct raster_ctx *x, const struct raster_vtx *v,
    struct raster_svtx *s)
{
	const float	*c = v->c;
	double		 iw, sx, sy;

	if (!(c[3] > 0))
		return -1;
	iw = 1.0 / c[3];
	sx = (c[0] * iw + 1) * 0.5 * x->w;
	sy = (1 - c[1] * iw) * 0.5 * x->h;
	/*
	 * Clipping keeps vertices in the guard band; only rounding in
	 * degenerate cameras (huge coordinates, w near 0) gets past it,
	 * and such triangles are not worth an overflow.
	 */
	if (!(fabs(sx) < RASTER_LIMIT && fabs(sy) < RASTER_LIMIT))
		return -1;
	s->x = llrint(sx * RASTER_ONE);
	s->y = llrint(sy * RASTER_ONE);
	s->z = (float)(c[2] * iw);
	if (x->persp) {
		s->iw = (float)iw;
		s->u = (float)(v->u * iw);
		s->v = (float)(v->v * iw);
		s->l = (float)(v->l * iw);
	} else {
		s->iw = 1;
		s->u = v->u;
		s->v = v->v;
		s->l = v->l;
	}
	return 0;
}

/* The attributes at vertex 0 and their differences to 1 and 2. */
static inline void
raster_setup_init(struct raster_setup *q, const struct raster_svtx *s,
    int64_t area, const int64_t *st)
{
	q->ia = 1.0f / (float)area;
	q->z0 = s[0].z;
	q->dz1 = s[1].z - s[0].z;
	q->dz2 = s[2].z - s[0].z;
	q->w0 = s[0].iw;
	q->dw1 = s[1].iw - s[0].iw;
	q->dw2 = s[2].iw - s[0].iw;
	q->u0 = s[0].u;
	q->du1 = s[1].u - s[0].u;
	q->du2 = s[2].u - s[0].u;
	q->v0 = s[0].v;
	q->dv1 = s[1].v - s[0].v;
	q->dv2 = s[2].v - s[0].v;
	q->l0 = s[0].l;
	q->dl1 = s[1].l - s[0].l;
	q->dl2 = s[2].l - s[0].l;
	q->st1 = st[1];
	q->st2 = st[2];
}

/*
 * Rasterise one triangle whose vertices lie inside the near plane and
 * the guard band. Edge function i belongs to the edge opposite vertex
 * i and is evaluated exactly in 64-bit fixed point at pixel centres.
 */
static void
raster_tri(const struct raster_ctx *x, const struct raster_vtx *v0,
    const struct raster_vtx *v1, const struct raster_vtx *v2)
{
	const struct raster_vtx	*v[3] = { v0, v1, v2 };
	struct raster_svtx	 s[3], tmp;
	struct raster_setup	 q;
	void			(*span)(const struct raster_ctx *,
				    const struct raster_setup *, int, int, int,
				    int64_t, int64_t);
	int64_t			 area, a[3], b[3], e[3], er[3], st[3];
	int64_t			 lx, hx, lo, hi, k, px0, py0;
	int			 i, xmin, xmax, ymin, ymax, y;

	for (i = 0; i < 3; i++)
		if (raster_project(x, v[i], &s[i]) == -1)
			return;
	area = (s[1].x - s[0].x) * (s[2].y - s[0].y) -
	    (s[1].y - s[0].y) * (s[2].x - s[0].x);
	if (area == 0)
		return;
	/*
	 * Screen y points down, so a triangle counter-clockwise in the
	 * world (the front) has negative area here. Make every triangle
	 * positive so one fill rule serves both faces.
	 */
	if (area > 0) {
		if (x->cull)
			return;
	} else {
		tmp = s[1];
		s[1] = s[2];
		s[2] = tmp;
		area = -area;
	}

	lx = hx = s[0].x;
	lo = hi = s[0].y;
	for (i = 1; i < 3; i++) {
		if (s[i].x < lx)
			lx = s[i].x;
		if (s[i].x > hx)
			hx = s[i].x;
		if (s[i].y < lo)
			lo = s[i].y;
		if (s[i].y > hi)
			hi = s[i].y;
	}
	/* Pixels whose centre lies in the bounding box, on screen. */
	k = -raster_floordiv(-(lx - RASTER_HALF), RASTER_ONE);
	xmin = k < 0 ? 0 : (int)k;
	k = raster_floordiv(hx - RASTER_HALF, RASTER_ONE);
	xmax = k >= x->w ? x->w - 1 : (int)k;
	k = -raster_floordiv(-(lo - RASTER_HALF), RASTER_ONE);
	ymin = k < 0 ? 0 : (int)k;
	k = raster_floordiv(hi - RASTER_HALF, RASTER_ONE);
	ymax = k >= x->h ? x->h - 1 : (int)k;
	if (xmin > xmax || ymin > ymax)
		return;

	px0 = (int64_t)xmin * RASTER_ONE + RASTER_HALF;
	py0 = (int64_t)ymin * RASTER_ONE + RASTER_HALF;
	for (i = 0; i < 3; i++) {
		const struct raster_svtx	*p = &s[(i + 1) % 3];
		const struct raster_svtx	*r = &s[(i + 2) % 3];
		int64_t				 dy = r->y - p->y;
		int64_t				 dx = r->x - p->x;

		a[i] = -dy;
		b[i] = dx;
		/*
		 * Top-left rule (D3D10): pixel centres exactly on an edge
		 * belong to the triangle only if the edge is a top or a
		 * left one; elsewhere the bias makes "on" count as out.
		 */
		e[i] = a[i] * (px0 - p->x) + b[i] * (py0 - p->y) +
		    ((dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1);
		st[i] = a[i] * RASTER_ONE;
	}

	raster_setup_init(&q, s, area, st);
	span = raster_spans[(x->persp ? 4 : 0) | (x->textured ? 2 : 0) |
	    (x->lit ? 1 : 0)];

	for (y = ymin; y <= ymax; y++) {
		for (i = 0; i < 3; i++)
			er[i] = e[i] + (int64_t)(y - ymin) * b[i] * RASTER_ONE;
		/* The span of this row where all three functions are >= 0. */
		raster_row(er, st, xmax - xmin, &lo, &hi);
		lo += xmin;
		hi += xmin;
		if (lo > hi)
			continue;
		span(x, &q, y, (int)lo, (int)hi, er[1] + (lo - xmin) * st[1],
		    er[2] + (lo - xmin) * st[2]);
	}
}

static float
raster_plane(const struct raster_vtx *v, int p, float g)
{
	switch (p) {
	case 0:
		return v->c[2] + v->c[3];
	case 1:
		return g * v->c[3] - v->c[0];
	case 2:
		return g * v->c[3] + v->c[0];
	case 3:
		return g * v->c[3] - v->c[1];
	default:
		return g * v->c[3] + v->c[1];
	}
}

static unsigned
raster_outcode(const struct raster_vtx *v, float g)
{
	unsigned	out = 0;
	int		p;

	for (p = 0; p < 4; p++)
		if (!isfinite(v->c[p]))
			return RASTER_BAD;
	for (p = 0; p < RASTER_PLANES; p++)
		if (raster_plane(v, p, g) < 0)
			out |= 1u << p;
	return out;
}

/*
 * Sutherland-Hodgman against each plane in mask, in clip space (before
 * the divide, so attributes interpolate linearly). Returns the number of
 * vertices left in poly.
 */
static int
raster_clip(struct raster_vtx *poly, int n, unsigned mask, float g)
{
	struct raster_vtx	 buf[RASTER_POLY], *in, *out, *t;
	int			 p, i, m, j;

	in = poly;
	out = buf;
	for (p = 0; p < RASTER_PLANES && n >= 3; p++) {
		if (!(mask & (1u << p)))
			continue;
		m = 0;
		for (i = 0; i < n; i++) {
			const struct raster_vtx	*a = &in[i];
			const struct raster_vtx	*b = &in[(i + 1) % n];
			float			 da = raster_plane(a, p, g);
			float			 db = raster_plane(b, p, g);

			if (da >= 0)
				out[m++] = *a;
			if ((da >= 0) != (db >= 0) && m < RASTER_POLY) {
				float	 f = da / (da - db);
				struct raster_vtx *r = &out[m++];

				for (j = 0; j < 4; j++)
					r->c[j] = a->c[j] + f * (b->c[j] -
					    a->c[j]);
				r->u = a->u + f * (b->u - a->u);
				r->v = a->v + f * (b->v - a->v);
				r->l = a->l + f * (b->l - a->l);
			}
			if (m >= RASTER_POLY - 1)
				break;
		}
		n = m;
		t = in;
		in = out;
		out = t;
	}
	if (in != poly)
		memcpy(poly, in, (size_t)n * sizeof(*poly));
	return n;
}

static int
raster_check(const struct raster_target *t, const struct raster_camera *c,
    const struct mesh *m, const struct raster_opts *o, char *err,
    size_t errlen)
{
	const struct image	*tex = o->tex;
	size_t			 i;

	if (t->color.px == NULL || t->color.channels != 4) {
		snprintf(err, errlen, "raster: target not initialised");
		return -1;
	}
	if (c->w != t->color.w || c->h != t->color.h) {
		snprintf(err, errlen, "raster: camera is for %dx%d, target "
		    "is %dx%d", c->w, c->h, t->color.w, t->color.h);
		return -1;
	}
	if ((m->nverts > 0 && (m->pos == NULL || m->uv == NULL)) ||
	    (m->ntris > 0 && (m->tris == NULL || m->mat == NULL)) ||
	    m->nverts > (1u << 24) || m->ntris > (1u << 24)) {
		snprintf(err, errlen, "raster: mesh arrays missing or too "
		    "large");
		return -1;
	}
	if (m->nmaterials > MESH_MAX_MATERIALS) {
		snprintf(err, errlen, "raster: %zu materials, at most %d",
		    m->nmaterials, MESH_MAX_MATERIALS);
		return -1;
	}
	for (i = 0; i < m->ntris; i++) {
		if (m->tris[3 * i] >= m->nverts ||
		    m->tris[3 * i + 1] >= m->nverts ||
		    m->tris[3 * i + 2] >= m->nverts) {
			snprintf(err, errlen, "raster: triangle %zu indexes "
			    "a vertex beyond %zu", i, m->nverts);
			return -1;
		}
		if (m->nmaterials > 0 && m->mat[i] >= m->nmaterials) {
			snprintf(err, errlen, "raster: triangle %zu has "
			    "material %u of %zu", i, m->mat[i], m->nmaterials);
			return -1;
		}
	}
	if (tex != NULL && (tex->px == NULL || tex->w <= 0 || tex->h <= 0 ||
	    tex->w > IMAGE_MAX_DIM || tex->h > IMAGE_MAX_DIM ||
	    (tex->channels != 1 && tex->channels != 3 &&
	    tex->channels != 4) ||
	    tex->stride < (size_t)tex->w * (size_t)tex->channels)) {
		snprintf(err, errlen, "raster: bad texture");
		return -1;
	}
	return 0;
}

/* What every triangle of one raster_draw() shares. */
static void
raster_ctx_init(struct raster_ctx *x, struct raster_target *t,
    const struct raster_camera *c, const struct raster_opts *o)
{
	const struct image	*tex = o->tex;

	memset(x, 0, sizeof(*x));
	x->px = t->color.px;
	x->stride = t->color.stride;
	x->depth = t->depth;
	x->cov = t->covered;
	x->w = t->color.w;
	x->h = t->color.h;
	/* Keep |screen coordinates| < 2^21 px, so edge products fit 2^63. */
	x->guard = (float)((1 << 21) / (double)(x->w > x->h ? x->w : x->h));
	x->cull = (o->flags & RASTER_CULL_BACK) != 0;
	x->ztest = (o->flags & RASTER_NO_DEPTH) == 0;
	x->persp = c->perspective;
	x->lit = (o->flags & RASTER_LIGHT) != 0;
	if (tex != NULL) {
		x->tpx = tex->px;
		x->tstride = tex->stride;
		x->tw = tex->w;
		x->th = tex->h;
		x->tch = tex->channels;
	}
}

/* The mesh's materials in sRGB bytes; without any, one light grey. */
static void
raster_materials(struct raster_mat *mats, const struct mesh *m,
    const struct image *tex)
{
	size_t	i;
	int	k;

	if (m->nmaterials == 0) {
		mats[0].textured = tex != NULL;
		mats[0].rgb[0] = mats[0].rgb[1] = mats[0].rgb[2] = 200;
	}
	for (i = 0; i < m->nmaterials; i++) {
		mats[i].textured = m->materials[i].textured && tex != NULL;
		for (k = 0; k < 3; k++)
			mats[i].rgb[k] = raster_srgb(m->materials[i].rgba[k]);
	}
}

/*
 * Every vertex in clip space with its texel coordinates and light
 * (nrm: the vertex normals, or NULL unlit), and its outcode in oc.
 */
static void
raster_vertices(const struct raster_ctx *x, const struct raster_camera *c,
    const struct mesh *m, const struct raster_opts *o, const float *nrm,
    struct raster_vtx *vt, uint8_t *oc)
{
	float	mf[16], lv[3], ln;
	size_t	i;
	int	k;

	for (k = 0; k < 16; k++)
		mf[k] = (float)c->m[k];
	lv[0] = o->light[0];
	lv[1] = o->light[1];
	lv[2] = o->light[2];
	ln = sqrtf(lv[0] * lv[0] + lv[1] * lv[1] + lv[2] * lv[2]);
	if (ln > 0)
		for (k = 0; k < 3; k++)
			lv[k] /= ln;
	for (i = 0; i < m->nverts; i++) {
		const float	*p = m->pos + 3 * i;
		struct raster_vtx *q = &vt[i];

		for (k = 0; k < 4; k++)
			q->c[k] = mf[4 * k] * p[0] + mf[4 * k + 1] * p[1] +
			    mf[4 * k + 2] * p[2] + mf[4 * k + 3];
		q->u = m->uv[2 * i] * x->tw - 0.5f;
		q->v = (1 - m->uv[2 * i + 1]) * x->th - 0.5f;
		q->l = 1;
		if (nrm != NULL) {
			float	d = nrm[3 * i] * lv[0] +
			    nrm[3 * i + 1] * lv[1] + nrm[3 * i + 2] * lv[2];

			q->l = o->ambient + o->diffuse * (d > 0 ? d : 0);
		}
		oc[i] = (uint8_t)raster_outcode(q, x->guard);
	}
}

int
raster_draw(struct raster_target *t, const struct raster_camera *c,
    const struct mesh *m, const struct raster_opts *o, char *err,
    size_t errlen)
{
	struct raster_ctx	 x;
	struct raster_mat	 mats[MESH_MAX_MATERIALS];
	struct raster_vtx	*vt, poly[RASTER_POLY];
	const struct image	*tex = o->tex;
	float			*nrm = NULL;
	uint8_t			*oc;
	size_t			 need, i, j;
	int			 n, k;

	if (raster_check(t, c, m, o, err, errlen) == -1)
		return -1;
	if (m->nverts == 0 || m->ntris == 0)
		return 0;

	need = m->nverts * (sizeof(struct raster_vtx) + 1);
	if (o->flags & RASTER_LIGHT)
		need += m->nverts * 3 * sizeof(float) + sizeof(float);
	if (need > t->scratch_len) {
		void	*p;

		if ((p = realloc(t->scratch, need)) == NULL) {
			snprintf(err, errlen, "raster: out of memory");
			return -1;
		}
		t->scratch = p;
		t->scratch_len = need;
	}
	vt = t->scratch;
	oc = (uint8_t *)(vt + m->nverts);
	if (o->flags & RASTER_LIGHT) {
		/* Align the normals past the outcodes. */
		uintptr_t	a = (uintptr_t)(oc + m->nverts);

		a = (a + sizeof(float) - 1) & ~(uintptr_t)(sizeof(float) - 1);
		nrm = (float *)a;
		raster_normals(m, nrm);
	}

	raster_ctx_init(&x, t, c, o);
	raster_materials(mats, m, tex);
	raster_vertices(&x, c, m, o, nrm, vt, oc);

	for (i = 0; i < m->ntris; i++) {
		const uint32_t		*tr = m->tris + 3 * i;
		unsigned		 o0 = oc[tr[0]], o1 = oc[tr[1]];
		unsigned		 o2 = oc[tr[2]];
		const struct raster_mat	*mt;

		if ((o0 | o1 | o2) & RASTER_BAD)
			continue;
		if (o0 & o1 & o2)
			continue;
		k = m->nmaterials > 0 ? m->mat[i] : 0;
		mt = &mats[k];
		x.textured = mt->textured;
		memcpy(x.rgb, mt->rgb, 3);
		x.cv = (uint8_t)(k + 1);
		if ((o0 | o1 | o2) == 0) {
			raster_tri(&x, &vt[tr[0]], &vt[tr[1]], &vt[tr[2]]);
			continue;
		}
		for (j = 0; j < 3; j++)
			poly[j] = vt[tr[j]];
		n = raster_clip(poly, 3, o0 | o1 | o2, x.guard);
		for (k = 1; k + 1 < n; k++)
			raster_tri(&x, &poly[0], &poly[k], &poly[k + 1]);
	}
	return 0;
}
