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
 * A test mesh for the writers' tests: a sphere in photo space (a "head"
 * of radius R at (CX, CY, 0)), textured except for a dark "mouth" and a
 * white "teeth" patch, plus one material no triangle uses.
 */

#ifndef LM_TESTMESH_H
#define LM_TESTMESH_H

#include <math.h>
#include <string.h>

#include "image.h"
#include "mesh.h"

#define TESTMESH_CX	256.0
#define TESTMESH_CY	300.0
#define TESTMESH_R	120.0

static void
testmesh_material(struct mesh_material *mt, const char *name, float r,
    float g, float b, float a, int textured)
{
	memset(mt, 0, sizeof(*mt));
	strncpy(mt->name, name, sizeof(mt->name) - 1);
	mt->rgba[0] = r;
	mt->rgba[1] = g;
	mt->rgba[2] = b;
	mt->rgba[3] = a;
	mt->textured = textured;
}

/*
 * nlat rings of nlon vertices plus two poles; every triangle faces out
 * (counter-clockwise seen from outside). -1 on allocation failure.
 */
static int __attribute__((unused))
testmesh_make(struct mesh *m, int nlat, int nlon)
{
	size_t	nv = (size_t)(nlat - 1) * (size_t)nlon + 2, t = 0, i;
	size_t	nt = 2 * (size_t)nlon * (size_t)(nlat - 1);
	int	a, b;

	if (mesh_alloc(m, nv, nt) == -1)
		return -1;
	m->pos[0] = (float)TESTMESH_CX;
	m->pos[1] = (float)(TESTMESH_CY + TESTMESH_R);
	m->pos[3 * (nv - 1)] = (float)TESTMESH_CX;
	m->pos[3 * (nv - 1) + 1] = (float)(TESTMESH_CY - TESTMESH_R);
	for (a = 1; a < nlat; a++)
		for (b = 0; b < nlon; b++) {
			double	th = M_PI * a / nlat, ph = 2 * M_PI * b / nlon;
			float	*p = m->pos + 3 * (1 + (size_t)(a - 1) * nlon +
			    (size_t)b);

			p[0] = (float)(TESTMESH_CX + TESTMESH_R * sin(th) *
			    sin(ph));
			p[1] = (float)(TESTMESH_CY + TESTMESH_R * cos(th));
			p[2] = (float)(TESTMESH_R * sin(th) * cos(ph));
		}
	for (i = 0; i < nv; i++) {
		m->uv[2 * i] = (float)((m->pos[3 * i] - TESTMESH_CX +
		    TESTMESH_R) / (2 * TESTMESH_R));
		m->uv[2 * i + 1] = (float)((m->pos[3 * i + 1] - TESTMESH_CY +
		    TESTMESH_R) / (2 * TESTMESH_R));
	}
#define RING(a, b)	((uint32_t)(1 + (size_t)((a) - 1) * nlon + \
			    (size_t)(((b) + nlon) % nlon)))
	for (b = 0; b < nlon; b++) {
		uint32_t	*q = m->tris + 3 * t++;

		q[0] = 0;
		q[1] = RING(1, b);
		q[2] = RING(1, b + 1);
	}
	for (a = 1; a < nlat - 1; a++)
		for (b = 0; b < nlon; b++) {
			uint32_t	*q = m->tris + 3 * t++;

			q[0] = RING(a, b);
			q[1] = RING(a + 1, b);
			q[2] = RING(a + 1, b + 1);
			q = m->tris + 3 * t++;
			q[0] = RING(a, b);
			q[1] = RING(a + 1, b + 1);
			q[2] = RING(a, b + 1);
		}
	for (b = 0; b < nlon; b++) {
		uint32_t	*q = m->tris + 3 * t++;

		q[0] = (uint32_t)(nv - 1);
		q[1] = RING(nlat - 1, b + 1);
		q[2] = RING(nlat - 1, b);
	}
#undef RING
	/* Orient every triangle outwards and pick its material. */
	for (t = 0; t < nt; t++) {
		uint32_t	*q = m->tris + 3 * t, tmp;
		const float	*p0 = m->pos + 3 * q[0];
		const float	*p1 = m->pos + 3 * q[1];
		const float	*p2 = m->pos + 3 * q[2];
		double		 e1[3], e2[3], n[3], c[3];
		int		 k;

		for (k = 0; k < 3; k++) {
			e1[k] = p1[k] - p0[k];
			e2[k] = p2[k] - p0[k];
			c[k] = (p0[k] + p1[k] + p2[k]) / 3;
		}
		c[0] -= TESTMESH_CX;
		c[1] -= TESTMESH_CY;
		n[0] = e1[1] * e2[2] - e1[2] * e2[1];
		n[1] = e1[2] * e2[0] - e1[0] * e2[2];
		n[2] = e1[0] * e2[1] - e1[1] * e2[0];
		if (n[0] * c[0] + n[1] * c[1] + n[2] * c[2] < 0) {
			tmp = q[1];
			q[1] = q[2];
			q[2] = tmp;
		}
		if (c[2] > 0.8 * TESTMESH_R && c[1] < -0.1 * TESTMESH_R)
			m->mat[t] = 1;
		else if (c[2] > 0.8 * TESTMESH_R && c[1] < 0)
			m->mat[t] = 2;
		else
			m->mat[t] = 0;
	}
	m->nmaterials = 4;
	testmesh_material(&m->materials[0], "skin", 1, 1, 1, 1, 1);
	testmesh_material(&m->materials[1], "mouth", 0.2f, 0.02f, 0.02f, 1,
	    0);
	testmesh_material(&m->materials[2], "teeth \"white\"", 0.9f, 0.9f,
	    0.85f, 1, 0);
	testmesh_material(&m->materials[3], "unused", 0, 1, 0, 0.5f, 0);
	return 0;
}

/* A w x h RGB texture: a colour gradient with a grid, so it is visible. */
/* How many times needle occurs in a writer's text, without overlaps. */
static int __attribute__((unused))
testmesh_count(const char *hay, const char *needle)
{
	int	n = 0;

	while ((hay = strstr(hay, needle)) != NULL) {
		n++;
		hay += strlen(needle);
	}
	return n;
}

static int __attribute__((unused))
testmesh_texture(struct image *im, int w, int h)
{
	int	x, y;

	if (image_alloc(im, w, h, 3) == -1)
		return -1;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			uint8_t	*p = im->px + (size_t)y * im->stride +
			    (size_t)x * 3;
			int	 grid = (x % 32 == 0 || y % 32 == 0);

			p[0] = grid ? 40 : (uint8_t)(255 * x / w);
			p[1] = grid ? 40 : (uint8_t)(255 * y / h);
			p[2] = grid ? 40 : 160;
		}
	return 0;
}

#endif
