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
 * The displacement field of face_warp.h: the front-facing vertices'
 * screen motion splatted onto a coarse grid, the cells far from the face
 * held at 0, the rest relaxed to a membrane between the two.
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "face_warp.h"

#define FACE_WARP_CELLS		20	/* cells across the face */
#define FACE_WARP_REACH		0.2	/* of the face: where it fades out */
#define FACE_WARP_ITERS		12	/* relaxation sweeps */
#define FACE_WARP_MIN		0.25f	/* px: a shift too small to see */

int
face_warp_init(struct face_warp *w, const struct mesh *neutral,
    const struct raster_camera *cam, int size)
{
	float	*n;
	size_t	 i;

	memset(w, 0, sizeof(*w));
	w->cs = size / FACE_WARP_CELLS;
	if (w->cs < 2)
		w->cs = 2;
	w->gw = cam->w / w->cs + 2;
	w->gh = cam->h / w->cs + 2;
	w->reach = (int)ceil(size * FACE_WARP_REACH / w->cs);
	if (w->reach < 2)
		w->reach = 2;
	w->nverts = neutral->nverts;
	w->f = calloc((size_t)w->gw * w->gh * 2, sizeof(float));
	w->acc = calloc((size_t)w->gw * w->gh * 3, sizeof(float));
	w->near = calloc((size_t)w->gw * w->gh, 1);
	w->live = calloc((size_t)w->gw * w->gh, 1);
	w->front = calloc(neutral->nverts, 1);
	n = calloc(neutral->nverts * 3, sizeof(float));
	if (w->f == NULL || w->acc == NULL || w->near == NULL ||
	    w->live == NULL || w->front == NULL || n == NULL) {
		free(n);
		face_warp_free(w);
		return -1;
	}
	/* The face seen from the front: its skin, facing the camera. */
	raster_normals(neutral, n);
	for (i = 0; i < neutral->ntris; i++) {
		const uint32_t	*t = neutral->tris + 3 * i;
		int		 k;

		if (neutral->nmaterials > 0 &&
		    !neutral->materials[neutral->mat[i]].textured)
			continue;
		for (k = 0; k < 3; k++)
			if (n[3 * t[k] + 2] > 0.25f)
				w->front[t[k]] = 1;
	}
	free(n);
	return 0;
}

void
face_warp_free(struct face_warp *w)
{
	free(w->f);
	free(w->acc);
	free(w->near);
	free(w->live);
	free(w->front);
	memset(w, 0, sizeof(*w));
}

/*
 * The cells within reach of a cell the face moved (Chebyshev): a
 * square dilation, rows then columns, through live as scratch.
 */
static void
face_warp_near(struct face_warp *w)
{
	int	x, y, k, r = w->reach, v;

	for (y = 0; y < w->gh; y++)
		for (x = 0; x < w->gw; x++) {
			v = 0;
			for (k = x - r < 0 ? 0 : x - r; !v && k <= x + r &&
			    k < w->gw; k++)
				v = w->acc[3 * ((size_t)y * w->gw + k) + 2] > 0;
			w->live[(size_t)y * w->gw + x] = (uint8_t)v;
		}
	for (y = 0; y < w->gh; y++)
		for (x = 0; x < w->gw; x++) {
			v = 0;
			for (k = y - r < 0 ? 0 : y - r; !v && k <= y + r &&
			    k < w->gh; k++)
				v = w->live[(size_t)k * w->gw + x];
			w->near[(size_t)y * w->gw + x] = (uint8_t)v;
		}
}

/* Gauss-Seidel sweeps over the cells near the face but not on it. */
static void
face_warp_relax(struct face_warp *w)
{
	int	x, y, it, c;

	for (it = 0; it < FACE_WARP_ITERS; it++)
		for (y = 1; y < w->gh - 1; y++)
			for (x = 1; x < w->gw - 1; x++) {
				size_t	q = (size_t)y * w->gw + x;

				if (!w->near[q] || w->acc[3 * q + 2] > 0)
					continue;
				for (c = 0; c < 2; c++)
					w->f[2 * q + c] = (w->f[2 * (q - 1) +
					    c] + w->f[2 * (q + 1) + c] +
					    w->f[2 * (q - w->gw) + c] +
					    w->f[2 * (q + w->gw) + c]) / 4;
			}
}

/*
 * A cell is live when it or a neighbour (the bilinear reach) moves by a
 * quarter of a pixel or more.
 */
static void
face_warp_mark_live(struct face_warp *w)
{
	int	x, y, i, j;

	memset(w->live, 0, (size_t)w->gw * w->gh);
	for (y = 0; y < w->gh; y++)
		for (x = 0; x < w->gw; x++) {
			size_t	q = (size_t)y * w->gw + x;

			if (fabsf(w->f[2 * q]) + fabsf(w->f[2 * q + 1]) <
			    FACE_WARP_MIN)
				continue;
			for (j = y - 1; j <= y + 1; j++)
				for (i = x - 1; i <= x + 1; i++)
					if (i >= 0 && j >= 0 && i < w->gw &&
					    j < w->gh)
						w->live[(size_t)j * w->gw +
						    i] = 1;
		}
}

int
face_warp_field(struct face_warp *w, const struct mesh *neutral,
    const struct mesh *cur, const struct raster_camera *cam)
{
	size_t	i, ncell = (size_t)w->gw * w->gh;
	float	big = 0;

	memset(w->acc, 0, ncell * 3 * sizeof(float));
	memset(w->f, 0, ncell * 2 * sizeof(float));
	w->moved = 0;
	if (cur->nverts != w->nverts)
		return 0;
	for (i = 0; i < w->nverts; i++) {
		const float	*a = neutral->pos + 3 * i, *b = cur->pos + 3 * i;
		double		 pa[3], pb[3], pp[3], pc[3];
		float		 dx, dy;
		int		 gx, gy, k;
		size_t		 q;

		if (!w->front[i])
			continue;
		for (k = 0; k < 3; k++) {
			pa[k] = a[k];
			pb[k] = b[k];
		}
		if (raster_camera_project(cam, pa, pp) == -1)
			continue;
		if (raster_camera_project(cam, pb, pc) == -1)
			continue;
		dx = (float)(pc[0] - pp[0]);
		dy = (float)(pc[1] - pp[1]);
		gx = (int)floor(pp[0] / w->cs);
		gy = (int)floor(pp[1] / w->cs);
		if (gx < 0 || gy < 0 || gx >= w->gw || gy >= w->gh)
			continue;
		q = (size_t)gy * w->gw + gx;
		w->acc[3 * q] += dx;
		w->acc[3 * q + 1] += dy;
		w->acc[3 * q + 2] += 1;
	}
	for (i = 0; i < ncell; i++)
		if (w->acc[3 * i + 2] > 0) {
			w->f[2 * i] = w->acc[3 * i] / w->acc[3 * i + 2];
			w->f[2 * i + 1] = w->acc[3 * i + 1] / w->acc[3 * i + 2];
			big = fmaxf(big, fabsf(w->f[2 * i]) +
			    fabsf(w->f[2 * i + 1]));
		}
	if (big < 0.1f)
		return 0;
	face_warp_near(w);
	face_warp_relax(w);
	face_warp_mark_live(w);
	w->moved = 1;
	return 1;
}

int
face_warp_live(const struct face_warp *w, int x, int y)
{
	int	gx = x / w->cs, gy = y / w->cs;

	if (!w->moved || gx >= w->gw || gy >= w->gh)
		return 0;
	return w->live[(size_t)gy * w->gw + gx];
}

void
face_warp_at(const struct face_warp *w, double x, double y, float *dx,
    float *dy)
{
	double	gx = x / w->cs - 0.5, gy = y / w->cs - 0.5, fx, fy;
	int	x0, y0, x1, y1;
	size_t	a, b, c, d;

	*dx = *dy = 0;
	if (!w->moved)
		return;
	gx = gx < 0 ? 0 : gx > w->gw - 1 ? w->gw - 1 : gx;
	gy = gy < 0 ? 0 : gy > w->gh - 1 ? w->gh - 1 : gy;
	x0 = (int)gx;
	y0 = (int)gy;
	x1 = x0 + 1 < w->gw ? x0 + 1 : x0;
	y1 = y0 + 1 < w->gh ? y0 + 1 : y0;
	fx = gx - x0;
	fy = gy - y0;
	a = 2 * ((size_t)y0 * w->gw + x0);
	b = 2 * ((size_t)y0 * w->gw + x1);
	c = 2 * ((size_t)y1 * w->gw + x0);
	d = 2 * ((size_t)y1 * w->gw + x1);
	*dx = (float)((w->f[a] * (1 - fx) + w->f[b] * fx) * (1 - fy) +
	    (w->f[c] * (1 - fx) + w->f[d] * fx) * fy);
	*dy = (float)((w->f[a + 1] * (1 - fx) + w->f[b + 1] * fx) * (1 - fy) +
	    (w->f[c + 1] * (1 - fx) + w->f[d + 1] * fx) * fy);
}
