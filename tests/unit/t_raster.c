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
 * Unit tests of core/face/raster.c: exact texture reproduction, the fill rule
 * (no cracks, no pixel twice), depth, culling, near-plane clipping,
 * perspective-correct interpolation, bilinear filtering, lighting.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "raster.h"
#include "tap.h"

static uint32_t	lcg = 12345;

static double
rnd(void)
{
	lcg = lcg * 1103515245u + 12345u;
	return ((lcg >> 8) & 0xffffff) / 16777216.0;
}

static double
psnr_rgb(const struct image *a, const struct image *b, const uint8_t *mask,
    size_t *count)
{
	double	se = 0;
	size_t	n = 0;
	int	x, y, k;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++) {
			const uint8_t	*p = a->px + y * a->stride +
			    x * a->channels;
			const uint8_t	*q = b->px + y * b->stride +
			    x * b->channels;

			if (mask != NULL && !mask[y * a->w + x])
				continue;
			for (k = 0; k < 3; k++) {
				double d = (double)p[k] - q[k];

				se += d * d;
			}
			n++;
		}
	if (count != NULL)
		*count = n;
	if (n == 0)
		return 0;
	if (se == 0)
		return 99;
	return 10 * log10(255.0 * 255.0 / (se / (3.0 * n)));
}

/* A quad x0..x1, y0..y1 at depth z, uv 0..1, one material. */
static int
quad(struct mesh *m, float x0, float y0, float x1, float y1, float z)
{
	static const uint32_t	t[6] = { 0, 1, 2, 0, 2, 3 };
	const float		p[12] = { x0, y0, z, x1, y0, z, x1, y1, z,
				    x0, y1, z };
	static const float	uv[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };

	if (mesh_alloc(m, 4, 2) == -1)
		return -1;
	memcpy(m->pos, p, sizeof(p));
	memcpy(m->uv, uv, sizeof(uv));
	memcpy(m->tris, t, sizeof(t));
	return 0;
}

static void
flat(struct mesh *m, float r, float g, float b)
{
	m->nmaterials = 1;
	m->materials[0].rgba[0] = r;
	m->materials[0].rgba[1] = g;
	m->materials[0].rgba[2] = b;
	m->materials[0].rgba[3] = 1;
	m->materials[0].textured = 0;
}

static const uint8_t *
pix(const struct raster_target *t, int x, int y)
{
	return t->color.px + y * t->color.stride + 4 * x;
}

static void
t_reproduce(void)
{
	struct raster_target	t;
	struct raster_camera	c;
	struct raster_opts	o;
	struct image		tex, g;
	struct mesh		m;
	char			err[256];
	int			x, y, k, ok;
	double			p;

	image_alloc(&tex, 67, 45, 3);
	for (y = 0; y < tex.h; y++)
		for (x = 0; x < tex.w; x++)
			for (k = 0; k < 3; k++)
				tex.px[y * tex.stride + 3 * x + k] =
				    (uint8_t)(rnd() * 256);
	raster_target_init(&t, tex.w, tex.h);
	raster_camera_ortho(&c, 0, 0, tex.w, tex.h, tex.w, tex.h,
	    RASTER_FIT_LETTERBOX);
	quad(&m, 0, 0, tex.w, tex.h, 0);
	raster_opts_defaults(&o);
	o.tex = &tex;
	ok = raster_draw(&t, &c, &m, &o, err, sizeof(err)) == 0;
	p = psnr_rgb(&t.color, &tex, NULL, NULL);
	tap_ok(ok && p > 40, "flat quad reproduces its noise texture "
	    "(PSNR %.1f dB)", p);

	/* Gray textures are expanded to RGB. */
	image_alloc(&g, tex.w, tex.h, 1);
	for (y = 0; y < g.h; y++)
		for (x = 0; x < g.w; x++)
			g.px[y * g.stride + x] = tex.px[y * tex.stride + 3 * x];
	o.tex = &g;
	raster_target_clear_depth(&t);
	raster_draw(&t, &c, &m, &o, err, sizeof(err));
	ok = 1;
	for (y = 0; y < g.h; y++)
		for (x = 0; x < g.w; x++) {
			const uint8_t *q = pix(&t, x, y);

			if (q[0] != g.px[y * g.stride + x] || q[1] != q[0] ||
			    q[2] != q[0] || q[3] != 255)
				ok = 0;
		}
	tap_ok(ok, "gray texture reproduced exactly, alpha 255");
	image_free(&g);
	mesh_free(&m);
	raster_target_free(&t);
	image_free(&tex);
}

/* A fan of 16 thin triangles around a vertex on a pixel centre. */
static void
t_fill_fan(struct raster_target *t, const struct raster_camera *c,
    struct raster_opts *o, int *count, int W, int H)
{
	struct mesh		one;
	char			err[256];
	int			i;
	size_t			tr;

	/* A fan of 16 thin triangles around a vertex on a pixel centre. */
	{
		struct mesh	f;
		int		k, bad = 0;

		mesh_alloc(&f, 17, 16);
		f.pos[0] = 20.5f;
		f.pos[1] = 20.5f;
		for (k = 0; k < 16; k++) {
			double th = 2 * M_PI * k / 16 + 0.1;

			f.pos[3 * (k + 1)] = (float)(20.5 + 12 * cos(th));
			f.pos[3 * (k + 1) + 1] = (float)(20.5 + 12 * sin(th));
			f.tris[3 * k] = 0;
			f.tris[3 * k + 1] = 1 + k;
			f.tris[3 * k + 2] = 1 + (k + 1) % 16;
		}
		memset(count, 0, W * H * sizeof(int));
		o->flags = RASTER_NO_DEPTH | RASTER_CULL_BACK;
		for (tr = 0; tr < 16; tr++) {
			one = f;
			one.tris = f.tris + 3 * tr;
			one.mat = f.mat + tr;
			one.ntris = 1;
			raster_target_clear_depth(t);
			raster_draw(t, c, &one, o, err, sizeof(err));
			for (i = 0; i < W * H; i++)
				count[i] += t->covered[i] != 0;
		}
		for (i = 0; i < W * H; i++)
			bad += count[i] > 1;
		/* Pixel (20, H - 21) has its centre on the fan's hub. */
		tap_ok(bad == 0 && count[(H - 21) * W + 20] == 1,
		    "fan around a pixel centre: hub drawn once, no overlap");
		mesh_free(&f);
	}
}

/*
 * A grid over a rectangle whose outline avoids pixel centres, inner
 * vertices jittered (some exactly on pixel centres or edges), windings
 * mixed, drawn a triangle at a time: each pixel centre inside must be
 * drawn exactly once, none outside.
 */
static void
t_fill_rule(void)
{
	struct raster_target	 t;
	struct raster_camera	 c;
	struct raster_opts	 o;
	struct mesh		 m, one;
	char			 err[256];
	const int		 W = 64, H = 48, N = 7;
	const double		 x0 = 3.3, x1 = 60.7, y0 = 2.6, y1 = 45.2;
	int			*count, i, j, x, y, twice = 0, holes = 0;
	int			 stray = 0, whole = 0, folded = 0;
	size_t			 tr;

	raster_target_init(&t, W, H);
	raster_camera_ortho(&c, 0, 0, W, H, W, H, RASTER_FIT_LETTERBOX);
	mesh_alloc(&m, (N + 1) * (N + 1), 2 * N * N);
	for (j = 0; j <= N; j++)
		for (i = 0; i <= N; i++) {
			float	*p = m.pos + 3 * (j * (N + 1) + i);
			double	 px = x0 + (x1 - x0) * i / N;
			double	 py = y0 + (y1 - y0) * j / N;

			if (i > 0 && i < N && j > 0 && j < N) {
				double r = rnd();

				px += (rnd() - 0.5) * 2;
				py += (rnd() - 0.5) * 2;
				if (r < 0.3) {	/* on a pixel centre */
					px = floor(px) + 0.5;
					py = floor(py) + 0.5;
				} else if (r < 0.5) {	/* on pixel edges */
					px = floor(px);
					py = floor(py);
				}
			}
			p[0] = (float)px;
			p[1] = (float)py;
		}
	tr = 0;
	for (j = 0; j < N; j++)
		for (i = 0; i < N; i++) {
			uint32_t a = j * (N + 1) + i, b = a + 1;
			uint32_t d = a + N + 1, e = d + 1;
			uint32_t q[6] = { a, b, e, a, e, d };

			if (rnd() < 0.5) {	/* the other diagonal */
				q[0] = a; q[1] = b; q[2] = d;
				q[3] = b; q[4] = e; q[5] = d;
			}
			for (x = 0; x < 2; x++) {
				uint32_t *T = m.tris + 3 * tr++;
				const float *A = m.pos + 3 * q[3 * x];
				const float *B = m.pos + 3 * q[3 * x + 1];
				const float *C = m.pos + 3 * q[3 * x + 2];

				/* The jitter must not fold the grid. */
				if ((B[0] - A[0]) * (C[1] - A[1]) -
				    (B[1] - A[1]) * (C[0] - A[0]) <= 0)
					folded++;
				T[0] = q[3 * x];
				if (rnd() < 0.5) {	/* flip winding */
					T[1] = q[3 * x + 2];
					T[2] = q[3 * x + 1];
				} else {
					T[1] = q[3 * x + 1];
					T[2] = q[3 * x + 2];
				}
			}
		}
	flat(&m, 1, 1, 1);
	count = calloc(W * H, sizeof(int));
	raster_opts_defaults(&o);
	o.flags = RASTER_NO_DEPTH;
	for (tr = 0; tr < m.ntris; tr++) {
		one = m;
		one.tris = m.tris + 3 * tr;
		one.mat = m.mat + tr;
		one.ntris = 1;
		raster_target_clear_depth(&t);
		raster_draw(&t, &c, &one, &o, err, sizeof(err));
		for (i = 0; i < W * H; i++)
			count[i] += t.covered[i] != 0;
	}
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			double	cx = x + 0.5, cy = H - (y + 0.5);
			int	in = cx > x0 && cx < x1 && cy > y0 && cy < y1;
			int	n = count[y * W + x];

			if (n > 1)
				twice++;
			if (in && n == 0)
				holes++;
			if (!in && n != 0)
				stray++;
		}
	tap_ok(folded == 0, "jittered grid is a proper triangulation");
	tap_ok(twice == 0, "shared edges: no pixel drawn twice (%d)", twice);
	tap_ok(holes == 0, "shared edges: no holes (%d)", holes);
	tap_ok(stray == 0, "nothing drawn outside the outline (%d)", stray);

	/* The whole mesh at once, depth on, covers the same pixels. */
	raster_target_clear_depth(&t);
	o.flags = 0;
	raster_draw(&t, &c, &m, &o, err, sizeof(err));
	for (i = 0; i < W * H; i++)
		whole += (t.covered[i] != 0) != (count[i] != 0);
	tap_ok(whole == 0, "one draw covers the same pixels");

	t_fill_fan(&t, &c, &o, count, W, H);
	free(count);
	mesh_free(&m);
	raster_target_free(&t);
}

static void
t_depth_cull(void)
{
	struct raster_target	t;
	struct raster_camera	c;
	struct raster_opts	o;
	struct mesh		a, b;
	char			err[256];
	static const uint8_t	clr[4] = { 0, 0, 0, 0 };
	const uint8_t		*p;
	int			ok1, ok2;

	raster_target_init(&t, 32, 32);
	raster_camera_ortho(&c, 0, 0, 32, 32, 32, 32, RASTER_FIT_LETTERBOX);
	quad(&a, 2, 2, 20, 20, 10);
	flat(&a, 1, 0, 0);
	quad(&b, 10, 10, 30, 30, 20);
	flat(&b, 0, 0, 1);
	raster_opts_defaults(&o);
	raster_target_clear(&t, clr);
	raster_draw(&t, &c, &a, &o, err, sizeof(err));
	raster_draw(&t, &c, &b, &o, err, sizeof(err));
	p = pix(&t, 15, 32 - 15);
	ok1 = p[2] == 255 && p[0] == 0;
	raster_target_clear(&t, clr);
	raster_draw(&t, &c, &b, &o, err, sizeof(err));
	raster_draw(&t, &c, &a, &o, err, sizeof(err));
	p = pix(&t, 15, 32 - 15);
	ok2 = p[2] == 255 && p[0] == 0;
	tap_ok(ok1 && ok2, "depth test keeps the nearer quad in either order");
	p = pix(&t, 5, 32 - 5);
	tap_ok(p[0] == 255 && t.covered[(32 - 5) * 32 + 5] == 1,
	    "the farther quad shows where alone");

	/* Reverse a's winding: seen from behind. */
	a.tris[1] = 2;
	a.tris[2] = 1;
	a.tris[4] = 3;
	a.tris[5] = 2;
	raster_target_clear(&t, clr);
	raster_draw(&t, &c, &a, &o, err, sizeof(err));
	tap_ok(t.covered[(32 - 5) * 32 + 5] == 0, "back faces culled");
	o.flags = 0;
	raster_draw(&t, &c, &a, &o, err, sizeof(err));
	tap_ok(t.covered[(32 - 5) * 32 + 5] == 1,
	    "back faces drawn when culling is off");
	mesh_free(&a);
	mesh_free(&b);
	raster_target_free(&t);
}

/*
 * A ground plane y = -1 running from behind a perspective camera at the
 * origin to z = -90: every pixel whose ray meets it must be covered.
 */
static void
t_near_clip(void)
{
	struct raster_target	t;
	struct raster_camera	c;
	struct raster_opts	o;
	struct mesh		g;
	char			err[256];
	const double		eye[3] = { 0, 0, 0 }, at[3] = { 0, 0, -1 };
	const double		up[3] = { 0, 1, 0 };
	const int		W = 64, H = 48;
	double			ty = tan(30 * M_PI / 180);
	int			x, y, want = 0, miss = 0, extra = 0;
	static const float	p[12] = { -50, -1, 10, 50, -1, 10,
				    50, -1, -90, -50, -1, -90 };

	raster_target_init(&t, W, H);
	raster_camera_look_at(&c, eye, at, up, 60, W, H, 0.5, 100);
	quad(&g, 0, 0, 1, 1, 0);
	memcpy(g.pos, p, sizeof(p));
	flat(&g, 0.5f, 0.5f, 0.5f);
	raster_opts_defaults(&o);
	raster_draw(&t, &c, &g, &o, err, sizeof(err));
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			double	nx = (x + 0.5) / W * 2 - 1;
			double	ny = 1 - (y + 0.5) / H * 2;
			double	dx = nx * ty * W / H, dy = ny * ty, z, px;
			int	in = 0, cov = t.covered[y * W + x] != 0;

			if (dy < 0) {
				/* The ray (dx, dy, -1) meets y = -1. */
				z = 1 / dy;
				px = -dx / dy;
				in = z > -90 && fabs(px) < 50;
				/* Stay clear of the far edge's pixel row. */
				if (fabs(z + 90) < 25)
					continue;
			}
			want += in;
			miss += in && !cov;
			extra += !in && cov;
		}
	tap_ok(want > W * H / 3 && miss == 0 && extra == 0,
	    "near-plane clipping keeps the visible ground (%d px, %d "
	    "missing, %d extra)", want, miss, extra);
	mesh_free(&g);
	raster_target_free(&t);
}

/* Where the ray through pixel (x, y) meets O + u E1 + v E2; -1 if not. */
static int
ray_uv(const struct raster_camera *c, double x, double y, const double O[3],
    const double E1[3], const double E2[3], double *u, double *v)
{
	double	ty = tan(30 * M_PI / 180);
	double	d[3], det, b[3];

	d[0] = ((x / c->w) * 2 - 1) * ty * c->w / c->h;
	d[1] = (1 - (y / c->h) * 2) * ty;
	d[2] = -1;
	/* Solve u E1 + v E2 - t d = -O by Cramer's rule. */
	b[0] = -O[0];
	b[1] = -O[1];
	b[2] = -O[2];
#define DET3(a, b, c) ((a)[0] * ((b)[1] * (c)[2] - (b)[2] * (c)[1]) -	\
	(b)[0] * ((a)[1] * (c)[2] - (a)[2] * (c)[1]) +			\
	(c)[0] * ((a)[1] * (b)[2] - (a)[2] * (b)[1]))
	{
		double	nd[3] = { -d[0], -d[1], -d[2] };

		det = DET3(E1, E2, nd);
		if (fabs(det) < 1e-12)
			return -1;
		*u = DET3(b, E2, nd) / det;
		*v = DET3(E1, b, nd) / det;
	}
#undef DET3
	return 0;
}

static void
t_perspective(void)
{
	struct raster_target	t;
	struct raster_camera	c;
	struct raster_opts	o;
	struct image		grad, chk;
	struct mesh		q;
	char			err[256];
	const double		eye[3] = { 0, 0, 0 }, at[3] = { 0, 0, -1 };
	const double		up[3] = { 0, 1, 0 };
	const double		O[3] = { -1.2, -1, -2 }, E1[3] = { 2.4, 0, 0 };
	const double		E2[3] = { 0, 2.2, -7 };
	const int		W = 96, H = 72;
	double			u, v, maxerr = 0;
	int			x, y, k, n = 0, bad = 0, nchk = 0;

	raster_target_init(&t, W, H);
	raster_camera_look_at(&c, eye, at, up, 60, W, H, 0.1, 100);
	quad(&q, 0, 0, 1, 1, 0);
	for (k = 0; k < 3; k++) {
		q.pos[k] = (float)O[k];
		q.pos[3 + k] = (float)(O[k] + E1[k]);
		q.pos[6 + k] = (float)(O[k] + E1[k] + E2[k]);
		q.pos[9 + k] = (float)(O[k] + E2[k]);
	}
	/* R, G = texel column, row: bilinear reproduces u, v exactly. */
	image_alloc(&grad, 256, 256, 3);
	image_alloc(&chk, 256, 256, 3);
	for (y = 0; y < 256; y++)
		for (x = 0; x < 256; x++) {
			grad.px[y * grad.stride + 3 * x] = (uint8_t)x;
			grad.px[y * grad.stride + 3 * x + 1] = (uint8_t)y;
			memset(chk.px + y * chk.stride + 3 * x,
			    ((x / 32 + y / 32) & 1) ? 255 : 0, 3);
		}
	raster_opts_defaults(&o);
	o.tex = &grad;
	raster_draw(&t, &c, &q, &o, err, sizeof(err));
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			const uint8_t	*p = pix(&t, x, y);
			double		 eu, ev;

			if (ray_uv(&c, x + 0.5, y + 0.5, O, E1, E2, &u, &v) ||
			    u < 0.01 || u > 0.99 || v < 0.01 || v > 0.99)
				continue;
			eu = fmin(fmax(u * 256 - 0.5, 0), 255);
			ev = fmin(fmax((1 - v) * 256 - 0.5, 0), 255);
			maxerr = fmax(maxerr, fabs(p[0] - eu));
			maxerr = fmax(maxerr, fabs(p[1] - ev));
			n++;
		}
	tap_ok(n > 1000 && maxerr < 1.5, "perspective-correct u, v on a "
	    "slanted plane (%d px, max error %.2f texels)", n, maxerr);

	o.tex = &chk;
	raster_target_clear_depth(&t);
	raster_draw(&t, &c, &q, &o, err, sizeof(err));
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			int	cell = -1, same = 1, dxy;
			double	ou, ov;

			/* Only pixels whose footprint stays in one square. */
			for (dxy = 0; dxy < 5; dxy++) {
				int	cc;

				ou = x + 0.5 + ((dxy == 1) - (dxy == 2)) * 0.6;
				ov = y + 0.5 + ((dxy == 3) - (dxy == 4)) * 0.6;
				if (ray_uv(&c, ou, ov, O, E1, E2, &u, &v) ||
				    u < 0 || u > 1 || v < 0 || v > 1) {
					same = 0;
					break;
				}
				cc = ((int)(u * 8) + (int)((1 - v) * 8)) & 1;
				if (cell == -1)
					cell = cc;
				else if (cc != cell)
					same = 0;
			}
			if (!same)
				continue;
			nchk++;
			if (abs((int)pix(&t, x, y)[0] - (cell ? 255 : 0)) > 8)
				bad++;
		}
	tap_ok(nchk > 1000 && bad == 0, "checkerboard matches the analytic "
	    "one (%d px checked, %d wrong)", nchk, bad);
	image_free(&grad);
	image_free(&chk);
	mesh_free(&q);
	raster_target_free(&t);
}

static void
t_bilinear_light(void)
{
	struct raster_target	t;
	struct raster_camera	c;
	struct raster_opts	o;
	struct image		tex;
	struct mesh		q;
	char			err[256];
	const uint8_t		*p;
	static const float	tilt[12] = { 0, 0, 0, 8, 0, -13.8564f,
				    8, 8, -13.8564f, 0, 8, 0 };

	image_alloc(&tex, 2, 2, 3);
	memset(tex.px + 3, 255, 3);	/* (1, 0) white */
	memset(tex.px + tex.stride, 255, 3);	/* (0, 1) white */
	raster_target_init(&t, 8, 8);
	raster_camera_ortho(&c, 0, 0, 8, 8, 8, 8, RASTER_FIT_LETTERBOX);
	quad(&q, 0, 0, 8, 8, 0);
	raster_opts_defaults(&o);
	o.tex = &tex;
	raster_draw(&t, &c, &q, &o, err, sizeof(err));
	/* Pixel 3 samples texel x 0.375: 255 * 0.375 = 95.6. */
	p = pix(&t, 3, 0);
	/* (3, 3) samples (0.375, 0.375): 255 * 0.46875 = 119.5. */
	tap_ok(abs(p[0] - 96) <= 1 && pix(&t, 0, 0)[0] == 0 &&
	    pix(&t, 7, 0)[0] == 255 && abs(pix(&t, 3, 3)[0] - 120) <= 1,
	    "bilinear magnification and clamp-to-edge (%d %d %d %d)", p[0],
	    pix(&t, 0, 0)[0], pix(&t, 7, 0)[0], pix(&t, 3, 3)[0]);

	/* Lambert: facing the light 1, tilted 60 degrees 0.2 + 0.8 / 2. */
	o.tex = NULL;
	o.flags |= RASTER_LIGHT;
	o.light[0] = 0;
	o.light[1] = 0;
	o.light[2] = 1;
	o.ambient = 0.2f;
	o.diffuse = 0.8f;
	flat(&q, 0.5f, 0.5f, 0.5f);
	raster_target_clear_depth(&t);
	raster_draw(&t, &c, &q, &o, err, sizeof(err));
	p = pix(&t, 4, 4);
	tap_ok(abs(p[0] - 188) <= 1, "lit facing the light: sRGB of "
	    "linear 0.5 (%d)", p[0]);
	memcpy(q.pos, tilt, sizeof(tilt));
	raster_target_clear_depth(&t);
	raster_draw(&t, &c, &q, &o, err, sizeof(err));
	p = pix(&t, 4, 4);
	tap_ok(abs(p[0] - 113) <= 2, "lit at 60 degrees: 0.6 of it (%d)",
	    p[0]);
	mesh_free(&q);
	image_free(&tex);
	raster_target_free(&t);
}

static void
t_bounds_errors(void)
{
	struct raster_target	t, t2;
	struct raster_camera	c;
	struct raster_opts	o;
	struct mesh		m;
	char			err[256];
	double			pr[3], pt[3] = { 10, 20, 0 };
	int			i, all = 1;

	raster_target_init(&t, 64, 48);
	raster_camera_ortho(&c, 0, 0, 64, 48, 64, 48, RASTER_FIT_LETTERBOX);
	quad(&m, 0, 0, 1, 1, 0);
	m.ntris = 1;
	m.pos[0] = -1e7f;
	m.pos[1] = -1e7f;
	m.pos[3] = 1e7f;
	m.pos[4] = -1e7f;
	m.pos[6] = 0;
	m.pos[7] = 1e7f;
	raster_opts_defaults(&o);
	tap_ok(raster_draw(&t, &c, &m, &o, err, sizeof(err)) == 0,
	    "huge triangle drawn");
	for (i = 0; i < 64 * 48; i++)
		all &= t.covered[i] != 0;
	tap_ok(all, "huge triangle covers the whole screen (guard band)");

	i = raster_camera_project(&c, pt, pr);
	tap_ok(i == 0 && fabs(pr[0] - 10) < 1e-9 && fabs(pr[1] - 28) < 1e-9,
	    "ortho projection: photo space to pixels (%.3f %.3f)", pr[0],
	    pr[1]);

	m.tris[2] = 4;
	err[0] = '\0';
	tap_ok(raster_draw(&t, &c, &m, &o, err, sizeof(err)) == -1 &&
	    strstr(err, "triangle 0") != NULL, "vertex index out of range "
	    "refused: %s", err);
	m.tris[2] = 2;
	m.nmaterials = 1;
	m.mat[0] = 3;
	tap_ok(raster_draw(&t, &c, &m, &o, err, sizeof(err)) == -1 &&
	    strstr(err, "material") != NULL, "material out of range "
	    "refused: %s", err);
	m.mat[0] = 0;
	raster_target_init(&t2, 32, 32);
	tap_ok(raster_draw(&t2, &c, &m, &o, err, sizeof(err)) == -1 &&
	    strstr(err, "camera") != NULL, "camera/target size mismatch "
	    "refused: %s", err);
	m.pos[0] = NAN;
	tap_ok(raster_draw(&t, &c, &m, &o, err, sizeof(err)) == 0,
	    "NaN vertex skipped");
	raster_target_free(&t2);
	mesh_free(&m);
	raster_target_free(&t);
}

int
main(void)
{
	t_reproduce();
	t_fill_rule();
	t_depth_cull();
	t_near_clip();
	t_perspective();
	t_bilinear_light();
	t_bounds_errors();
	return tap_done();
}
