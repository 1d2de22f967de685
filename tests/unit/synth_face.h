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
 * A synthetic character for tests and benches that must not depend on
 * the real head model: a photo with an elliptic "face" (eyes, mouth, a
 * dark chin line on its lower outline) and a tessellated half-ellipsoid
 * mesh over it in photo space, uv its projection.
 */

#ifndef LM_SYNTH_FACE_H
#define LM_SYNTH_FACE_H

#include <math.h>
#include <string.h>

#include "fap.h"
#include "image.h"
#include "mask.h"
#include "mesh.h"

struct synth_face {
	int	w, h;		/* photo size */
	double	cx, cy;		/* centre, photo space (y up) */
	double	a, b;		/* semi-axes, pixels */
	double	depth;		/* z of the tip */
	int	rings, sectors;
	double	line;		/* chin line half-width, pixels */
};

static void __attribute__((unused))
synth_face_defaults(struct synth_face *s, int w, int h)
{
	s->w = w;
	s->h = h;
	s->cx = w / 2.0;
	s->cy = h * 0.55;
	s->a = w * 0.3;
	s->b = h * 0.36;
	s->depth = s->a * 0.8;
	s->rings = 12;
	s->sectors = 48;
	s->line = 2.0;
}

/* Ellipse "radius" of photo pixel (px, py): 1 on the outline. */
static double __attribute__((unused))
synth_face_rho(const struct synth_face *s, int px, int py)
{
	double	x = px + 0.5, y = s->h - (py + 0.5);
	double	dx = (x - s->cx) / s->a, dy = (y - s->cy) / s->b;

	return sqrt(dx * dx + dy * dy);
}

/* 1 where the painted chin line is (lower part of the outline). */
static int __attribute__((unused))
synth_face_is_line(const struct synth_face *s, int px, int py)
{
	double	y = s->h - (py + 0.5);
	double	rho = synth_face_rho(s, px, py);
	double	r = s->a < s->b ? s->a : s->b;

	return y < s->cy - 0.5 * s->b && fabs(rho - 1) * r <= s->line;
}

static int __attribute__((unused))
synth_face_photo(const struct synth_face *s, struct image *im)
{
	int	px, py, k;

	if (image_alloc(im, s->w, s->h, 3) == -1)
		return -1;
	for (py = 0; py < s->h; py++)
		for (px = 0; px < s->w; px++) {
			uint8_t	*p = im->px + (size_t)py * im->stride + 3 * px;
			double	 x = px + 0.5, y = s->h - (py + 0.5);
			double	 rho = synth_face_rho(s, px, py);
			double	 c[3];

			c[0] = 110 + 40.0 * px / s->w;
			c[1] = 135;
			c[2] = 170 - 30.0 * py / s->h;
			if (rho <= 1) {
				double	t = 12 * sin(x * 0.37) * cos(y * 0.29);
				double	ex = (x - s->cx) / s->a;
				double	ey = (y - s->cy) / s->b;

				c[0] = 215 + t;
				c[1] = 172 + t;
				c[2] = 148 + t;
				if (hypot(fabs(ex) - 0.4, (ey - 0.3) * s->b /
				    s->a) < 0.12)
					c[0] = c[1] = c[2] = 40;
				if (hypot(ex / 0.35, (ey + 0.45) / 0.06) < 1) {
					c[0] = 150;
					c[1] = 40;
					c[2] = 50;
				}
			}
			if (synth_face_is_line(s, px, py)) {
				c[0] = 30;
				c[1] = 20;
				c[2] = 20;
			}
			for (k = 0; k < 3; k++)
				p[k] = (uint8_t)lrint(c[k] < 0 ? 0 :
				    c[k] > 255 ? 255 : c[k]);
		}
	return 0;
}

/*
 * Centre vertex, then rings of sectors vertices out to the outline;
 * counter-clockwise seen from +z. One material, "skin", textured.
 */
static int __attribute__((unused))
synth_face_mesh(const struct synth_face *s, struct mesh *m)
{
	size_t	nv, nt, t = 0;
	int	i, j, S = s->sectors, R = s->rings;

	nv = 1 + (size_t)R * S;
	nt = (size_t)S + 2 * (size_t)S * (R - 1);
	if (mesh_alloc(m, nv, nt) == -1)
		return -1;
	for (i = 0; i <= R; i++)
		for (j = 0; j < (i ? S : 1); j++) {
			size_t	v = i ? 1 + (size_t)(i - 1) * S + j : 0;
			double	r = (double)i / R, th = 2 * M_PI * j / S;
			double	x = s->cx + s->a * r * cos(th);
			double	y = s->cy + s->b * r * sin(th);

			m->pos[3 * v] = (float)x;
			m->pos[3 * v + 1] = (float)y;
			m->pos[3 * v + 2] = (float)(s->depth *
			    sqrt(r < 1 ? 1 - r * r : 0));
			m->uv[2 * v] = (float)(x / s->w);
			m->uv[2 * v + 1] = (float)(y / s->h);
		}
#define SF_RING(i, j)	((uint32_t)(1 + ((i) - 1) * S + ((j) % S)))
	for (j = 0; j < S; j++) {
		m->tris[3 * t] = 0;
		m->tris[3 * t + 1] = SF_RING(1, j);
		m->tris[3 * t + 2] = SF_RING(1, j + 1);
		t++;
	}
	for (i = 1; i < R; i++)
		for (j = 0; j < S; j++) {
			m->tris[3 * t] = SF_RING(i, j);
			m->tris[3 * t + 1] = SF_RING(i + 1, j);
			m->tris[3 * t + 2] = SF_RING(i + 1, j + 1);
			t++;
			m->tris[3 * t] = SF_RING(i, j);
			m->tris[3 * t + 1] = SF_RING(i + 1, j + 1);
			m->tris[3 * t + 2] = SF_RING(i, j + 1);
			t++;
		}
#undef SF_RING
	m->nmaterials = 1;
	strcpy(m->materials[0].name, "skin");
	m->materials[0].rgba[0] = m->materials[0].rgba[1] = 0.8f;
	m->materials[0].rgba[2] = 0.7f;
	m->materials[0].rgba[3] = 1;
	m->materials[0].textured = 1;
	return 0;
}

/* Scale the lower half's distance below the centre by k: the "jaw". */
static void __attribute__((unused))
synth_face_jaw(const struct synth_face *s, struct mesh *m, double k)
{
	size_t	i;

	for (i = 0; i < m->nverts; i++) {
		float	*y = &m->pos[3 * i + 1];

		if (*y < s->cy)
			*y = (float)(s->cy - (s->cy - *y) * k);
	}
}

/* Turn the head by deg degrees about the vertical axis through its centre. */
static void __attribute__((unused))
synth_face_yaw(const struct synth_face *s, struct mesh *m, double deg)
{
	double	c = cos(deg * M_PI / 180), sn = sin(deg * M_PI / 180);
	size_t	i;

	for (i = 0; i < m->nverts; i++) {
		float	*p = &m->pos[3 * i];
		double	 x = p[0] - s->cx, z = p[2];

		p[0] = (float)(s->cx + c * x + sn * z);
		p[2] = (float)(-sn * x + c * z);
	}
}


/*
 * A busy frame of the player: low-level FAPs 3..64 all set, a blend of
 * viseme select1 into 11 and expression 1 (joy) at intensity.
 */
static void __attribute__((unused))
synth_face_busy_frame(struct fap_frame *f, int select1, int blend,
    int intensity)
{
	int	k;

	memset(f, 0, sizeof(*f));
	for (k = 3; k <= 64; k++) {
		f->set[k] = 1;
		f->value[k] = (k * 37) % 200 - 60;
	}
	f->set[1] = f->set[2] = 1;
	f->viseme.select1 = select1;
	f->viseme.select2 = 11;
	f->viseme.blend = blend;
	f->expression.select1 = 1;
	f->expression.intensity1 = intensity;
}


/* Rotate the mask's points by ang radians about (cx, cy). */
static void __attribute__((unused))
synth_face_rotate_mask(struct mask *m, double cx, double cy, double ang)
{
	double	x, y;
	int	k;

	for (k = 0; k < MASK_NPOINTS; k++) {
		x = m->x[k] - cx;
		y = m->y[k] - cy;
		m->x[k] = cx + x * cos(ang) - y * sin(ang);
		m->y[k] = cy + x * sin(ang) + y * cos(ang);
	}
}

#endif
