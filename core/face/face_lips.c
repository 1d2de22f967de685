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

/* The inner lips put on the photo's teeth (face_lips.h). */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "face_lips.h"
#include "face_mouth.h"

/* The inner lip points, upper then lower at the same place. */
static const char *const face_lips_pairs[3][2] = {
	{ "2.2", "2.3" }, { "2.6", "2.8" }, { "2.7", "2.9" }
};

struct face_lips_box {
	const struct image	*im;
	int			 x0, x1;	/* columns of the mouth */
	int			 r0, r1;	/* rows: outer upper, lower lip */
	double			 lmed;		/* the box's median lightness */
	double			 smed;		/* and relative saturation */
};

static int
face_lips_vertex(const struct face_model *m, const char *name)
{
	int	g, i;

	g = atoi(name);
	i = atoi(strchr(name, '.') + 1);
	return face_model_fdp_vertex(m, g, i);
}

static const uint8_t *
face_lips_px(const struct image *im, int x, int r)
{
	return im->px + (size_t)r * im->stride + (size_t)x * im->channels;
}

static int
face_lips_light(const struct image *im, const uint8_t *p)
{
	return im->channels < 3 ? p[0] : (p[0] + p[1] + p[2]) / 3;
}

/* Teeth (light, hardly coloured) or the dark inside of the mouth. */
static int
face_lips_inner(const struct face_lips_box *b, int x, int r)
{
	const uint8_t	*p = face_lips_px(b->im, x, r);
	int		 l = face_lips_light(b->im, p), mx, mn;

	if (b->im->channels < 3)
		return l > 1.25 * b->lmed || l < 0.4 * b->lmed;
	mx = p[0] > p[1] ? p[0] : p[1];
	mx = mx > p[2] ? mx : p[2];
	mn = p[0] < p[1] ? p[0] : p[1];
	mn = mn < p[2] ? mn : p[2];
	if (l < 0.4 * b->lmed)
		return 1;
	/* Teeth are far less coloured than the lips and skin around. */
	return l > 0.85 * b->lmed && l > 90 &&
	    mx - mn < fmin(0.21, 0.75 * b->smed) * mx;
}

static int
face_lips_median(struct face_lips_box *b)
{
	long	hist[256] = { 0 }, n = 0, acc = 0;
	int	x, r, l;

	for (r = b->r0; r <= b->r1; r++)
		for (x = b->x0; x <= b->x1; x++) {
			hist[face_lips_light(b->im, face_lips_px(b->im, x,
			    r))]++;
			n++;
		}
	if (n < 16)
		return -1;
	for (l = 0; l < 256 && acc < n / 2; l++)
		acc += hist[l];
	b->lmed = l > 0 ? l : 1;
	memset(hist, 0, sizeof(hist));
	for (r = b->r0; r <= b->r1; r++)
		for (x = b->x0; x <= b->x1; x++) {
			const uint8_t	*p = face_lips_px(b->im, x, r);
			int		 mx, mn;

			if (b->im->channels < 3)
				break;
			mx = p[0] > p[1] ? p[0] : p[1];
			mx = mx > p[2] ? mx : p[2];
			mn = p[0] < p[1] ? p[0] : p[1];
			mn = mn < p[2] ? mn : p[2];
			hist[mx > 0 ? 255 * (mx - mn) / mx : 0]++;
		}
	for (l = 0, acc = 0; l < 256 && acc < n / 2; l++)
		acc += hist[l];
	b->smed = l / 255.0;
	return 0;
}

/*
 * In column x, the longest run of inner pixels between the outer lips
 * that takes in the mouth line's row rm (or comes within 2 rows of it):
 * its first and last rows. -1 if none.
 */
static int
face_lips_run(const struct face_lips_box *b, int x, int rm, int *top,
    int *bot)
{
	int	r, a, best = 0;

	for (r = b->r0 + 1; r < b->r1; r = a + 1) {
		for (a = r; a < b->r1 && face_lips_inner(b, x, a); a++)
			;
		if (a > r && r <= rm + 2 && a - 1 >= rm - 2 && a - r > best) {
			best = a - r;
			*top = r;
			*bot = a - 1;
		}
	}
	return best > 0 ? 0 : -1;
}

/* The run at x, the median of three columns; its height, or 0. */
static int
face_lips_at(const struct face_lips_box *b, double x, int rm, int *top,
    int *bot)
{
	int	t[3], o[3], n = 0, k, xi;

	for (k = -1; k <= 1; k++) {
		xi = (int)lrint(x) + k;
		if (xi < b->x0 || xi > b->x1 ||
		    face_lips_run(b, xi, rm, &t[n], &o[n]) == -1)
			continue;
		n++;
	}
	if (n < 2)
		return 0;
	/* Of two or three: the middle, or the smaller of two. */
	if (n == 3) {
		for (k = 0; k < 3; k++)
			if ((t[k] - t[(k + 1) % 3]) * (t[k] - t[(k + 2) % 3]) <= 0)
				*top = t[k];
		for (k = 0; k < 3; k++)
			if ((o[k] - o[(k + 1) % 3]) * (o[k] - o[(k + 2) % 3]) <= 0)
				*bot = o[k];
	} else {
		*top = t[0] > t[1] ? t[0] : t[1];
		*bot = o[0] < o[1] ? o[0] : o[1];
	}
	return *bot >= *top ? *bot - *top + 1 : 0;
}

/* Move vertex v (and its anchor and uv) to photo-space height y. */
static void
face_lips_move(struct face_model *m, int v, double y, int w, int h)
{
	m->mesh.pos[3 * v + 1] = (float)y;
	m->anchor[2 * v] = m->mesh.pos[3 * v];
	m->anchor[2 * v + 1] = (float)y;
	m->mesh.uv[2 * v] = m->mesh.pos[3 * v] / (float)w;
	m->mesh.uv[2 * v + 1] = (float)(y / h);
}

/* The photo's teeth band at x: bottom and top, from the three columns. */
static void
face_lips_band(const double *bx, const double *ytop, const double *ybot,
    double x, double *bot, double *top)
{
	int	i = 0, j = 0, k;
	double	s;

	/* The two measured columns about x (or the nearest one). */
	for (k = 0; k < 3; k++) {
		if (bx[k] <= x && (bx[i] > x || bx[k] > bx[i]))
			i = k;
		if (bx[k] >= x && (bx[j] < x || bx[k] < bx[j]))
			j = k;
	}
	if (bx[i] > x)
		i = j;
	if (bx[j] < x)
		j = i;
	s = bx[j] > bx[i] ? (x - bx[i]) / (bx[j] - bx[i]) : 0;
	*bot = ybot[i] + (ybot[j] - ybot[i]) * s;
	*top = ytop[i] + (ytop[j] - ytop[i]) * s;
}

/*
 * The model's teeth on the photo's: a smile shows its upper teeth, so
 * the upper row carries the whole band the photo shows (its edge on
 * the band's bottom, its root behind the upper lip) and is textured
 * with the photo there, clamped to the band (the teeth carry teeth,
 * never lip); the photo's teeth stay one row when the jaw drops. The
 * lower row stands behind it and the lower lip, half a pixel tall,
 * its root at the band's bottom: the jaw shows it as it opens
 * (face_mouth.h shades it). Each vertex is the top or the bottom of
 * its row by the row's vertex nearest across.
 */
static void
face_lips_teeth(struct face_model *m, const double *bx, const double *ytop,
    const double *ybot, int w, int h)
{
	struct mesh	*me = &m->mesh;
	uint8_t		*row;
	size_t		 i, j;
	int		 t = -1;

	for (i = 0; i < me->nmaterials; i++)
		if (strcmp(me->materials[i].name, "teeth") == 0)
			t = (int)i;
	if (t < 0 || (row = calloc(me->nverts, 1)) == NULL)
		return;
	if (face_mouth_rows(me, t, row) == -1) {
		free(row);
		return;
	}
	/* Whether each is its row's top (4) or bottom, as the model has it. */
	for (i = 0; i < me->nverts; i++) {
		float	d = 1e9f;
		size_t	n = i;

		if (!row[i])
			continue;
		for (j = 0; j < me->nverts; j++)
			if (j != i && (row[j] & 3) == row[i] && fabsf(me->pos[3 *
			    j] - me->pos[3 * i]) + 0.01f * fabsf(me->pos[3 * j +
			    1] - me->pos[3 * i + 1]) < d) {
				d = fabsf(me->pos[3 * j] - me->pos[3 * i]) +
				    0.01f * fabsf(me->pos[3 * j + 1] -
				    me->pos[3 * i + 1]);
				n = j;
			}
		if (n != i && me->pos[3 * i + 1] > me->pos[3 * n + 1])
			row[i] |= 4;
	}
	for (i = 0; i < me->nverts; i++) {
		double	bot, top, y;

		if (!row[i])
			continue;
		/* The band holds a pixel of each lip: the photo's own edges. */
		face_lips_band(bx, ytop, ybot, me->pos[3 * i], &bot, &top);
		/* Inside the band, as the photo: uv the projection itself. */
		if ((row[i] & 3) == 1)
			y = row[i] & 4 ? top : bot;
		else
			y = row[i] & 4 ? bot + 0.5 : bot;
		me->pos[3 * i + 1] = (float)y;
		m->anchor[2 * i + 1] = (float)y;
		y = y > top ? top : y < bot ? bot : y;
		me->uv[2 * i] = me->pos[3 * i] / (float)w;
		me->uv[2 * i + 1] = (float)(y / h);
	}
	me->materials[t].textured = 1;
	free(row);
}

int
face_lips_fit(struct face_model *m, const struct image *photo, char *err,
    size_t errlen)
{
	struct face_lips_box	 b;
	double			 cx, cl, cr, mw, gap[3], ytop[3], ybot[3], bx[3];
	int			 v[3][2], v81, v82, v84, v83, k, i, top = 0, bot = 0;
	int			 w = photo->w, h = photo->h, rm;

	v81 = face_lips_vertex(m, "8.1");
	v82 = face_lips_vertex(m, "8.2");
	v83 = face_lips_vertex(m, "8.3");
	v84 = face_lips_vertex(m, "8.4");
	if (v81 < 0 || v82 < 0 || v83 < 0 || v84 < 0 || m->anchor == NULL)
		return 0;
	for (k = 0; k < 3; k++)
		for (i = 0; i < 2; i++)
			if ((v[k][i] = face_lips_vertex(m,
			    face_lips_pairs[k][i])) < 0)
				return 0;
	memset(&b, 0, sizeof(b));
	b.im = photo;
	cl = m->mesh.pos[3 * v84];
	cr = m->mesh.pos[3 * v83];
	mw = cr - cl;
	b.x0 = (int)floor(cl + 0.15 * mw);
	b.x1 = (int)ceil(cr - 0.15 * mw);
	b.r0 = (int)floor(h - m->mesh.pos[3 * v81 + 1]);
	b.r1 = (int)ceil(h - m->mesh.pos[3 * v82 + 1]);
	if (mw < 8 || b.x0 < 0 || b.x1 >= w || b.r0 < 0 || b.r1 >= h ||
	    b.r1 - b.r0 < 3 || face_lips_median(&b) == -1)
		return 0;
	for (k = 0; k < 3; k++) {
		cx = m->mesh.pos[3 * v[k][0]];
		rm = (int)floor(h - m->mesh.pos[3 * v[k][0] + 1]);
		gap[k] = face_lips_at(&b, cx, rm, &top, &bot);
		/* A pixel into the lips: no fringe of teeth on them. */
		ytop[k] = h - top + 1;
		ybot[k] = h - (bot + 1) - 1;
	}
	if (gap[0] < FACE_LIPS_MIN_GAP * mw || gap[0] < 2)
		return 0;
	/* The outer lips keep a pixel of lip each. */
	if (ytop[0] > m->mesh.pos[3 * v81 + 1] - 1)
		ytop[0] = m->mesh.pos[3 * v81 + 1] - 1;
	if (ybot[0] < m->mesh.pos[3 * v82 + 1] + 1)
		ybot[0] = m->mesh.pos[3 * v82 + 1] + 1;
	if (ytop[0] - ybot[0] < 2)
		return 0;
	for (k = 0; k < 3; k++) {
		double	ym = m->mesh.pos[3 * v[k][0] + 1];

		/* Beside the middle: as found, or the middle's, narrowed. */
		if (k > 0 && (gap[k] < 2 || ytop[k] < ym || ybot[k] > ym ||
		    ytop[k] - ybot[k] > ytop[0] - ybot[0])) {
			ytop[k] = ym + (ytop[0] - m->mesh.pos[3 * v[0][0] +
			    1]) * 0.85;
			ybot[k] = ym + (ybot[0] - m->mesh.pos[3 * v[0][0] +
			    1]) * 0.85;
		}
		face_lips_move(m, v[k][0], ytop[k], w, h);
		face_lips_move(m, v[k][1], ybot[k], w, h);
	}
	for (k = 0; k < 3; k++)
		bx[k] = m->mesh.pos[3 * v[k][0]];
	face_lips_teeth(m, bx, ytop, ybot, w, h);
	m->lipgap = (float)(ytop[0] - ybot[0]);
	if (m->lipgap > FACE_MODEL_MAX_LIPGAP)
		m->lipgap = FACE_MODEL_MAX_LIPGAP;
	/*
	 * The inner lips carry 2.2, so MNS moved: derive the units again,
	 * as loading the written model does, so every player of m (the
	 * renderer, face.glb) animates it as the saved character.
	 */
	if (face_model_update(m, err, errlen) == -1)
		return -1;
	return 1;
}
