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
 * The head's texture: crop, the part of the photo that shows the head,
 * and a pull-push membrane fill (Gortler et al., "The Lumigraph", 1996,
 * section 3.3) of the rest.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_tex.h"
#include "mask.h"
#include "raster.h"

/* A triangle counts as seen when its normal is within this of the view. */
#define FACE_TEX_FRONT	0.5	/* cos 60 degrees */
#define FACE_TEX_LEVELS	16
/* Normal z: from FACE_TEX_SIDE0 on vertices go round, all at SIDE1. */
#define FACE_TEX_SIDE0	0.35	/* 70 degrees */
#define FACE_TEX_SIDE1	(-0.1)
#define FACE_TEX_PUSH	0.35	/* of the face's height, at most */
#define FACE_TEX_FLAT	0.3	/* vertical share of the push's way */
#define FACE_TEX_EDGE	6	/* texels a row's edge colour is taken over */
#define FACE_TEX_ROWS	8	/* rows each side of an edge colour's mean */
/*
 * Rows each side of an edge colour's median, as a share of the
 * texture's height (at least FACE_TEX_ROWS): wide enough that the
 * outer rim of a pair of glasses, the face's edge over a tenth of the
 * face's height, drops out; a cap's or the hair's edge, taller, stays.
 */
#define FACE_TEX_MEDIAN	16	/* the height over this */
#define FACE_TEX_CARRY	0.75f	/* the edge colour's share past the edge */

/* One level of the fill: colour (premultiplied while pulled) and weight. */
struct face_tex_level {
	int	 w, h;
	float	*c;		/* 3 * w * h */
	float	*a;		/* w * h */
};

/*
 * The head texture's coordinate of each vertex, in the photo (u = x / w,
 * v = y / h): its texture anchor, moved out from the face's centre (the
 * mean of the mask points) by up to FACE_TEX_PUSH of the face's height
 * as its normal turns away from the camera past FACE_TEX_SIDE0 (the
 * eyes, which have their own material, stay). So the
 * sides and the back, which the photo shows foreshortened or not at
 * all, take texels round the face that face_tex_make() fills, not a
 * second, stretched copy of the cheek or the ear. *t gets per vertex
 * how far it went (0 on the face). -1 when memory runs out.
 */
static int
face_tex_coords(const struct face_model *m, int pw, int ph, float *uv,
    float *t)
{
	const struct mesh	*me = &m->mesh;
	double			 c[2] = { 0, 0 }, top[2] = { 0, 0 }, len, d[2];
	float			*nrm;
	uint8_t			*stay;
	size_t			 i;
	int			 k, n = 0, v, vt, vc, first = -1;

	nrm = calloc(me->nverts * 3, sizeof(float));
	stay = calloc(me->nverts + 1, 1);
	if (nrm == NULL || stay == NULL) {
		free(nrm);
		free(stay);
		return -1;
	}
	raster_normals(me, nrm);
	for (i = 0; i < me->ntris; i++) {
		int	mt = me->nmaterials > 0 ? me->mat[i] : 0;

		if (me->nmaterials > 0 && !me->materials[mt].textured)
			continue;
		if (first < 0)
			first = mt;
		for (k = 0; mt != first && k < 3; k++)
			stay[me->tris[3 * i + k]] = 1;
	}
	for (k = 0; k < MASK_NPOINTS; k++) {
		if ((v = face_model_fdp_vertex(m, mask_points[k].group,
		    mask_points[k].index)) < 0)
			continue;
		c[0] += me->pos[3 * v];
		c[1] += me->pos[3 * v + 1];
		n++;
	}
	if (n > 0) {
		c[0] /= n;
		c[1] /= n;
	}
	vt = face_model_fdp_vertex(m, 11, 4);
	vc = face_model_fdp_vertex(m, 2, 1);
	if (vt >= 0 && vc >= 0) {
		top[0] = me->pos[3 * vt] - me->pos[3 * vc];
		top[1] = me->pos[3 * vt + 1] - me->pos[3 * vc + 1];
	}
	len = hypot(top[0], top[1]) * FACE_TEX_PUSH;
	for (i = 0; i < me->nverts; i++) {
		double	x = m->anchor ? m->anchor[2 * i] : me->pos[3 * i];
		double	y = m->anchor ? m->anchor[2 * i + 1] : me->pos[3 * i + 1];
		double	s = (FACE_TEX_SIDE0 - nrm[3 * i + 2]) /
		    (FACE_TEX_SIDE0 - FACE_TEX_SIDE1), r;

		s = stay[i] || s < 0 ? 0 : s > 1 ? 1 : s;
		/* Mostly sideways: a side takes its own height's colour. */
		d[0] = x - c[0];
		d[1] = (y - c[1]) * FACE_TEX_FLAT;
		r = hypot(d[0], d[1]);
		if (r > 1e-9 && n > 0) {
			x += d[0] / r * s * len;
			y += d[1] / r * s * len;
		}
		uv[2 * i] = (float)(x / pw);
		uv[2 * i + 1] = (float)(y / ph);
		if (t != NULL)
			t[i] = (float)s;
	}
	free(nrm);
	free(stay);
	return 0;
}

/* The box of the coordinates uv of m's textured vertices. */
static int
face_tex_bounds(const struct mesh *m, const float *uvs, int pw, int ph,
    struct face_tex_box *b)
{
	double	lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
	double	x, y;
	size_t	t;
	int	k, any = 0, x1, y1;

	for (t = 0; t < m->ntris; t++) {
		if (m->nmaterials > 0 && !m->materials[m->mat[t]].textured)
			continue;
		for (k = 0; k < 3; k++) {
			const float	*uv = uvs + 2 * m->tris[3 * t + k];

			if (!isfinite(uv[0]) || !isfinite(uv[1]))
				continue;
			x = uv[0] * pw;
			y = (1 - uv[1]) * ph;
			lo[0] = fmin(lo[0], x);
			lo[1] = fmin(lo[1], y);
			hi[0] = fmax(hi[0], x);
			hi[1] = fmax(hi[1], y);
			any = 1;
		}
	}
	if (!any)
		return -1;
	b->x0 = (int)fmax(0, floor(lo[0]) - FACE_TEX_MARGIN);
	b->y0 = (int)fmax(0, floor(lo[1]) - FACE_TEX_MARGIN);
	x1 = (int)fmin(pw, ceil(hi[0]) + FACE_TEX_MARGIN);
	y1 = (int)fmin(ph, ceil(hi[1]) + FACE_TEX_MARGIN);
	if (x1 <= b->x0 || y1 <= b->y0)
		return -1;
	b->w = x1 - b->x0;
	b->h = y1 - b->y0;
	return 0;
}

int
face_tex_box(const struct face_model *m, int pw, int ph,
    struct face_tex_box *b)
{
	float	*uv;
	int	 rv;

	if (pw <= 0 || ph <= 0 ||
	    (uv = calloc(m->mesh.nverts * 2 + 1, sizeof(float))) == NULL)
		return -1;
	rv = face_tex_coords(m, pw, ph, uv, NULL) == -1 ? -1 :
	    face_tex_bounds(&m->mesh, uv, pw, ph, b);
	free(uv);
	return rv;
}

void
face_tex_uv(const struct face_tex_box *b, int pw, int ph, const float in[2],
    float out[2])
{
	double	x = (double)in[0] * pw, ytop = (1 - (double)in[1]) * ph;

	out[0] = (float)((x - b->x0) / b->w);
	out[1] = (float)(1 - (ytop - b->y0) / b->h);
}

int
face_tex_remap(const struct face_model *m, const struct face_tex_box *b,
    int pw, int ph, struct mesh *out)
{
	size_t	i;

	if (out->nverts != m->mesh.nverts ||
	    face_tex_coords(m, pw, ph, out->uv, NULL) == -1)
		return -1;
	for (i = 0; i < out->nverts; i++)
		face_tex_uv(b, pw, ph, out->uv + 2 * i, out->uv + 2 * i);
	return 0;
}

/* Is vertex i where the photo shows it (not anchored elsewhere)? */
static int
face_tex_own(const struct face_model *m, size_t i)
{
	return m->anchor == NULL ||
	    (m->anchor[2 * i] == m->mesh.pos[3 * i] &&
	    m->anchor[2 * i + 1] == m->mesh.pos[3 * i + 1]);
}

/* Mark the texels (box coordinates) triangle t of m covers at uvs. */
static void
face_tex_cover(const struct face_model *m, const float *uvs, size_t t,
    const struct face_tex_box *b, int pw, int ph, uint8_t *known)
{
	const struct mesh	*me = &m->mesh;
	double			 px[3], py[3], area, w0, w1, w2, cx, cy;
	int			 k, x, y, xa, xb, ya, yb;

	for (k = 0; k < 3; k++) {
		const float	*uv = uvs + 2 * me->tris[3 * t + k];

		px[k] = uv[0] * pw - b->x0;
		py[k] = (1 - uv[1]) * ph - b->y0;
	}
	area = (px[1] - px[0]) * (py[2] - py[0]) -
	    (px[2] - px[0]) * (py[1] - py[0]);
	if (fabs(area) < 1e-9)
		return;
	xa = (int)fmax(0, floor(fmin(px[0], fmin(px[1], px[2]))));
	xb = (int)fmin(b->w - 1, ceil(fmax(px[0], fmax(px[1], px[2]))));
	ya = (int)fmax(0, floor(fmin(py[0], fmin(py[1], py[2]))));
	yb = (int)fmin(b->h - 1, ceil(fmax(py[0], fmax(py[1], py[2]))));
	for (y = ya; y <= yb; y++)
		for (x = xa; x <= xb; x++) {
			cx = x + 0.5;
			cy = y + 0.5;
			w0 = (px[1] - cx) * (py[2] - cy) -
			    (px[2] - cx) * (py[1] - cy);
			w1 = (px[2] - cx) * (py[0] - cy) -
			    (px[0] - cx) * (py[2] - cy);
			w2 = (px[0] - cx) * (py[1] - cy) -
			    (px[1] - cx) * (py[0] - cy);
			if (area < 0) {
				w0 = -w0;
				w1 = -w1;
				w2 = -w2;
			}
			if (w0 >= 0 && w1 >= 0 && w2 >= 0)
				known[(size_t)y * b->w + x] = 1;
		}
}

/*
 * Which texels the photo shows of the head: the triangles it sees, none
 * of whose vertices went round (uvs, st of face_tex_coords()), eroded.
 */
static void
face_tex_known(const struct face_model *m, const float *uvs, const float *st,
    const struct face_tex_box *b, int pw, int ph, uint8_t *known,
    uint8_t *tmp)
{
	const struct mesh	*me = &m->mesh;
	size_t			 t;
	int			 x, y, k, dx, dy;

	memset(tmp, 0, (size_t)b->w * b->h);
	for (t = 0; t < me->ntris; t++) {
		const uint32_t	*tr = me->tris + 3 * t;
		const float	*a = me->pos + 3 * tr[0];
		const float	*p1 = me->pos + 3 * tr[1];
		const float	*p2 = me->pos + 3 * tr[2];
		double		 e1[3], e2[3], n[3], len;

		if (me->nmaterials > 0 && !me->materials[me->mat[t]].textured)
			continue;
		if (!face_tex_own(m, tr[0]) || !face_tex_own(m, tr[1]) ||
		    !face_tex_own(m, tr[2]) || st[tr[0]] > 0 || st[tr[1]] > 0 ||
		    st[tr[2]] > 0)
			continue;
		for (k = 0; k < 3; k++) {
			e1[k] = (double)p1[k] - a[k];
			e2[k] = (double)p2[k] - a[k];
		}
		n[0] = e1[1] * e2[2] - e1[2] * e2[1];
		n[1] = e1[2] * e2[0] - e1[0] * e2[2];
		n[2] = e1[0] * e2[1] - e1[1] * e2[0];
		len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
		if (!(len > 0) || n[2] / len < FACE_TEX_FRONT)
			continue;
		face_tex_cover(m, uvs, t, b, pw, ph, tmp);
	}
	/* One texel off the edge: the photo's background bleeds there. */
	for (y = 0; y < b->h; y++)
		for (x = 0; x < b->w; x++) {
			int	v = tmp[(size_t)y * b->w + x];

			for (dy = -1; dy <= 1 && v; dy++)
				for (dx = -1; dx <= 1 && v; dx++) {
					int	xx = x + dx, yy = y + dy;

					if (xx < 0 || yy < 0 || xx >= b->w ||
					    yy >= b->h ||
					    !tmp[(size_t)yy * b->w + xx])
						v = 0;
				}
			known[(size_t)y * b->w + x] = (uint8_t)v;
		}
}

static void
face_tex_free_levels(struct face_tex_level *lv, int n)
{
	int	i;

	for (i = 0; i < n; i++) {
		free(lv[i].c);
		free(lv[i].a);
	}
}

/* Level l + 1 from level l: 2 x 2 weighted means, weight capped at 1. */
static void
face_tex_pull(const struct face_tex_level *f, struct face_tex_level *g)
{
	int	x, y, dx, dy, k;

	for (y = 0; y < g->h; y++)
		for (x = 0; x < g->w; x++) {
			float	s[3] = { 0, 0, 0 }, a = 0;
			size_t	o = (size_t)y * g->w + x;

			for (dy = 0; dy < 2; dy++)
				for (dx = 0; dx < 2; dx++) {
					int	xx = 2 * x + dx, yy = 2 * y + dy;
					size_t	i;

					if (xx >= f->w || yy >= f->h)
						continue;
					i = (size_t)yy * f->w + xx;
					a += f->a[i];
					for (k = 0; k < 3; k++)
						s[k] += f->a[i] * f->c[3 * i + k];
				}
			for (k = 0; k < 3; k++)
				g->c[3 * o + k] = a > 0 ? s[k] / a : 0;
			g->a[o] = a > 1 ? 1 : a;
		}
}

/* Level l's missing weight from level l + 1, bilinearly. */
static void
face_tex_push(struct face_tex_level *f, const struct face_tex_level *g)
{
	int	x, y, k, x0, y0, x1, y1;
	float	gx, gy, fx, fy, v, top, bot;

	for (y = 0; y < f->h; y++)
		for (x = 0; x < f->w; x++) {
			size_t	o = (size_t)y * f->w + x;
			float	a = f->a[o];

			if (a >= 1)
				continue;
			gx = fmaxf(0, (x + 0.5f) / 2 - 0.5f);
			gy = fmaxf(0, (y + 0.5f) / 2 - 0.5f);
			x0 = (int)gx;
			y0 = (int)gy;
			x1 = x0 + 1 < g->w ? x0 + 1 : x0;
			y1 = y0 + 1 < g->h ? y0 + 1 : y0;
			fx = gx - x0;
			fy = gy - y0;
			for (k = 0; k < 3; k++) {
				top = g->c[3 * ((size_t)y0 * g->w + x0) + k] *
				    (1 - fx) +
				    g->c[3 * ((size_t)y0 * g->w + x1) + k] * fx;
				bot = g->c[3 * ((size_t)y1 * g->w + x0) + k] *
				    (1 - fx) +
				    g->c[3 * ((size_t)y1 * g->w + x1) + k] * fx;
				v = top * (1 - fy) + bot * fy;
				f->c[3 * o + k] = a * f->c[3 * o + k] +
				    (1 - a) * v;
			}
			f->a[o] = 1;
		}
}

/*
 * The colour row y of out shows at its left (side 0) or right edge of
 * known texels: the mean of FACE_TEX_EDGE texels in; 0 if none known.
 */
static int
face_tex_edge(const struct image *out, const uint8_t *known, int y,
    int side, float c[3])
{
	float	s[3] = { 0, 0, 0 };
	int	x, k, i, n = 0;

	for (x = 0; x < out->w; x++)
		if (known[(size_t)y * out->w + (side ? out->w - 1 - x : x)])
			break;
	for (i = 0; x < out->w && i < FACE_TEX_EDGE; i++, x++) {
		int	xx = side ? out->w - 1 - x : x;

		if (!known[(size_t)y * out->w + xx])
			break;
		for (k = 0; k < 3; k++)
			s[k] += out->px[(size_t)y * out->stride + 3 * xx + k];
		n++;
	}
	if (n == 0)
		return 0;
	for (k = 0; k < 3; k++)
		c[k] = s[k] / n;
	return 1;
}

static int
face_tex_cmpf(const void *a, const void *b)
{
	float	x = *(const float *)a, y = *(const float *)b;

	return x < y ? -1 : x > y;
}

/*
 * The median of the edge colours e (have: known) of the rows within
 * rows of y, each channel alone, v room for 2 * rows + 1 values: thin
 * lines and bands (a rim of the glasses, a wrinkle) drop out, the
 * hair's or a cap's edge stays.
 */
static int
face_tex_median(const float *e, const uint8_t *have, int h, int y,
    int rows, float *v, float c[3])
{
	int	k, yy, n;

	for (k = 0; k < 3; k++) {
		n = 0;
		for (yy = y - rows; yy <= y + rows; yy++)
			if (yy >= 0 && yy < h && have[yy])
				v[n++] = e[3 * yy + k];
		if (n == 0)
			return 0;
		qsort(v, (size_t)n, sizeof(v[0]), face_tex_cmpf);
		c[k] = v[n / 2];
	}
	return 1;
}

/* The mean of the colours e (have: known) within FACE_TEX_ROWS of y. */
static int
face_tex_mean(const float *e, const uint8_t *have, int h, int y, float c[3])
{
	float	s[3] = { 0, 0, 0 };
	int	k, yy, n = 0;

	for (yy = y - FACE_TEX_ROWS; yy <= y + FACE_TEX_ROWS; yy++) {
		if (yy < 0 || yy >= h || !have[yy])
			continue;
		for (k = 0; k < 3; k++)
			s[k] += e[3 * yy + k];
		n++;
	}
	if (n == 0)
		return 0;
	for (k = 0; k < 3; k++)
		c[k] = s[k] / n;
	return 1;
}

/*
 * The unknown texels of each row outside its known ones take the
 * colour at the row's edge (the hair, a cap, the cheek at that
 * height), so the sides carry it round; a row with none near keeps the
 * smooth fill. The fill's colour c (out->w x out->h, 3 floats a texel)
 * is changed in place. -1 when memory runs out.
 */
static int
face_tex_carry(const struct image *out, const uint8_t *known, float *c)
{
	float	*e, *md, *v, m[2][3];
	uint8_t	*have, *hmd;
	int	 x, y, k, side, got[2], lo, hi, rows;
	size_t	 n2 = (size_t)out->h * 2;

	rows = out->h / FACE_TEX_MEDIAN;
	if (rows < FACE_TEX_ROWS)
		rows = FACE_TEX_ROWS;
	e = calloc(n2 * 3, sizeof(*e));
	md = calloc(n2 * 3, sizeof(*md));
	v = calloc((size_t)rows * 2 + 1, sizeof(*v));
	have = calloc(n2, 1);
	hmd = calloc(n2, 1);
	if (e == NULL || md == NULL || v == NULL || have == NULL ||
	    hmd == NULL) {
		free(e);
		free(md);
		free(v);
		free(have);
		free(hmd);
		return -1;
	}
	for (side = 0; side < 2; side++)
		for (y = 0; y < out->h; y++)
			have[side * out->h + y] = (uint8_t)face_tex_edge(out,
			    known, y, side, e + 3 * ((size_t)side * out->h + y));
	/* The medians, then their running mean: no bands. */
	for (side = 0; side < 2; side++)
		for (y = 0; y < out->h; y++)
			hmd[side * out->h + y] = (uint8_t)face_tex_median(e +
			    3 * (size_t)side * out->h, have + side * out->h,
			    out->h, y, rows, v,
			    md + 3 * ((size_t)side * out->h + y));
	for (y = 0; y < out->h; y++) {
		for (lo = 0; lo < out->w && !known[(size_t)y * out->w + lo];
		    lo++)
			;
		for (hi = out->w - 1; hi >= 0 &&
		    !known[(size_t)y * out->w + hi]; hi--)
			;
		for (side = 0; side < 2; side++)
			got[side] = face_tex_mean(md + 3 * (size_t)side *
			    out->h, hmd + side * out->h, out->h, y, m[side]);
		if (lo > hi) {		/* no known texel: the nearer side */
			lo = out->w / 2;
			hi = lo - 1;
		}
		for (x = 0; x < out->w; x++) {
			side = x > hi;
			if ((x >= lo && x <= hi) || !got[side])
				continue;
			for (k = 0; k < 3; k++) {
				float	*t = &c[3 * ((size_t)y * out->w + x) + k];

				*t = FACE_TEX_CARRY * m[side][k] +
				    (1 - FACE_TEX_CARRY) * *t;
			}
		}
	}
	free(e);
	free(md);
	free(v);
	free(have);
	free(hmd);
	return 0;
}

/* Fill the texels of out that known does not mark. */
static int
face_tex_fill(struct image *out, const uint8_t *known)
{
	struct face_tex_level	lv[FACE_TEX_LEVELS];
	int			n = 0, x, y, k, rv = -1;

	memset(lv, 0, sizeof(lv));
	lv[0].w = out->w;
	lv[0].h = out->h;
	for (;;) {
		size_t	np = (size_t)lv[n].w * lv[n].h;

		lv[n].c = calloc(np * 3, sizeof(float));
		lv[n].a = calloc(np, sizeof(float));
		if (lv[n].c == NULL || lv[n].a == NULL) {
			n++;
			goto out;
		}
		if (n > 0)
			face_tex_pull(&lv[n - 1], &lv[n]);
		else
			for (y = 0; y < out->h; y++)
				for (x = 0; x < out->w; x++) {
					size_t	o = (size_t)y * out->w + x;

					lv[0].a[o] = known[o];
					for (k = 0; k < 3; k++)
						lv[0].c[3 * o + k] = out->px[
						    (size_t)y * out->stride +
						    3 * x + k];
				}
		n++;
		if ((lv[n - 1].w == 1 && lv[n - 1].h == 1) ||
		    n == FACE_TEX_LEVELS)
			break;
		lv[n].w = (lv[n - 1].w + 1) / 2;
		lv[n].h = (lv[n - 1].h + 1) / 2;
	}
	for (k = n - 2; k >= 0; k--)
		face_tex_push(&lv[k], &lv[k + 1]);
	if (face_tex_carry(out, known, lv[0].c) == -1)
		goto out;
	for (y = 0; y < out->h; y++)
		for (x = 0; x < out->w; x++) {
			size_t	o = (size_t)y * out->w + x;

			if (known[o])
				continue;
			for (k = 0; k < 3; k++)
				out->px[(size_t)y * out->stride + 3 * x + k] =
				    (uint8_t)lrintf(fminf(255, fmaxf(0,
				    lv[0].c[3 * o + k])));
		}
	rv = 0;
out:
	face_tex_free_levels(lv, n);
	return rv;
}

int
face_tex_make(const struct face_model *m, const struct image *photo,
    struct image *out, struct face_tex_box *b, char *err, size_t errlen)
{
	uint8_t	*known = NULL, *tmp = NULL;
	float	*uv, *st;
	int	 x, y, k, ch = photo->channels;

	memset(out, 0, sizeof(*out));
	uv = calloc(m->mesh.nverts * 2 + 1, sizeof(float));
	st = calloc(m->mesh.nverts + 1, sizeof(float));
	if (uv == NULL || st == NULL || photo->px == NULL ||
	    (ch != 1 && ch != 3 && ch != 4) || photo->w <= 0 ||
	    photo->h <= 0 || face_tex_coords(m, photo->w, photo->h, uv,
	    st) == -1 || face_tex_bounds(&m->mesh, uv, photo->w, photo->h,
	    b) == -1) {
		free(uv);
		free(st);
		snprintf(err, errlen, "texture: no textured vertex or no "
		    "photo");
		return -1;
	}
	if (image_alloc(out, b->w, b->h, 3) == -1)
		goto oom;
	for (y = 0; y < b->h; y++)
		for (x = 0; x < b->w; x++) {
			const uint8_t	*s = photo->px + (size_t)(b->y0 + y) *
			    photo->stride + (size_t)(b->x0 + x) * ch;
			uint8_t		*d = out->px + (size_t)y * out->stride +
			    3 * x;

			for (k = 0; k < 3; k++)
				d[k] = s[ch < 3 ? 0 : k];
		}
	known = malloc((size_t)b->w * b->h);
	tmp = malloc((size_t)b->w * b->h);
	if (known == NULL || tmp == NULL)
		goto oom;
	face_tex_known(m, uv, st, b, photo->w, photo->h, known, tmp);
	if (face_tex_fill(out, known) == -1)
		goto oom;
	free(known);
	free(tmp);
	free(uv);
	free(st);
	return 0;
oom:
	free(known);
	free(tmp);
	free(uv);
	free(st);
	image_free(out);
	snprintf(err, errlen, "texture: out of memory");
	return -1;
}
