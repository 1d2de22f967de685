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

/* Screen-space shading of the inner mouth (face_mouth.h). */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "face_mouth.h"

#define FACE_MOUTH_SOFT	0.6f	/* how far an edge pixel takes the tent */
#define FACE_MOUTH_CREASE 0.45f	/* how dark shut lips' crease is */
#define FACE_MOUTH_EDGE	16	/* points of the upper teeth's edge */

/* Where the gaps between the teeth lie, from the middle (0) out (1). */
static const float face_mouth_gaps[] = {
	0.0f, 0.25f, 0.46f, 0.64f, 0.80f, 0.93f
};

/* The frame's teeth in output pixels: the rows' spans and heights. */
struct face_mouth_frame {
	float	cx, hw;			/* the teeth's middle, half width */
	float	uy0, uy1, ly0, ly1;	/* upper and lower rows, top down */
	float	mw;			/* the opening's scale, pixels */
	int	x0, y0, x1, y1;		/* the inner parts' box */
	float	ex[FACE_MOUTH_EDGE], ey[FACE_MOUTH_EDGE];	/* upper edge */
	int	ne;
	float	show;			/* face_mouth_moved() */
};

static int
face_mouth_mat(const struct mesh *m, const char *name)
{
	size_t	i;

	for (i = 0; i < m->nmaterials; i++)
		if (strcmp(m->materials[i].name, name) == 0)
			return (int)i;
	return -1;
}

static int
face_mouth_inner(const struct face_mouth *fm, int mat)
{
	return mat >= 0 && (mat == fm->mat_mouth || mat == fm->mat_teeth ||
	    mat == fm->mat_tongue);
}

/*
 * The teeth's tone from the photo: inside the neutral teeth's box, the
 * brightest, least saturated pixels, if enough of them look like teeth.
 */
static void
face_mouth_tone(struct face_mouth *fm, const struct image *bd,
    const struct face_mouth_frame *f)
{
	long	n = 0, hist[256] = { 0 }, cut, acc = 0;
	double	sum[3] = { 0, 0, 0 };
	int	x, y, c;

	for (y = f->y0; y < f->y1; y++)
		for (x = f->x0; x < f->x1; x++) {
			const uint8_t *p = bd->px + (size_t)y * bd->stride +
			    4 * (size_t)x;
			int l = (p[0] + p[1] + p[2]) / 3;

			hist[l]++;
			n++;
		}
	if (n < 16)
		return;
	/* The brightest fifth. */
	for (cut = 255; cut > 0 && acc < n / 5; cut--)
		acc += hist[cut];
	n = 0;
	for (y = f->y0; y < f->y1; y++)
		for (x = f->x0; x < f->x1; x++) {
			const uint8_t *p = bd->px + (size_t)y * bd->stride +
			    4 * (size_t)x;
			int l = (p[0] + p[1] + p[2]) / 3, mx, mn;

			mx = p[0] > p[1] ? p[0] : p[1];
			mx = mx > p[2] ? mx : p[2];
			mn = p[0] < p[1] ? p[0] : p[1];
			mn = mn < p[2] ? mn : p[2];
			if (l <= cut || mx - mn > 0.22 * mx || l < 140)
				continue;
			for (c = 0; c < 3; c++)
				sum[c] += p[c];
			n++;
		}
	/* Teeth, not a highlight on the lips: a good part of the box. */
	if (n < 8 || n < (long)(f->x1 - f->x0) * (f->y1 - f->y0) / 25)
		return;
	/* Teeth are ivory to white, never bluer than red (a highlight). */
	if (sum[2] > sum[0] || sum[1] > sum[0] * 1.02)
		return;
	for (c = 0; c < 3; c++)
		fm->tooth[c] = (float)(sum[c] / n);
	fm->toned = 1;
}

/* The teeth's two rows (face_mouth.h). */
int
face_mouth_rows(const struct mesh *me, int t, uint8_t *row)
{
	uint32_t	*lab;
	double		 sum[2] = { 0, 0 };
	size_t		 i, k, n[2] = { 0, 0 };
	uint32_t	 a = UINT32_MAX, b = UINT32_MAX;
	int		 moved = 1;

	if ((lab = malloc(me->nverts * sizeof(*lab))) == NULL)
		return -1;
	for (i = 0; i < me->nverts; i++)
		lab[i] = (uint32_t)i;
	while (moved) {
		moved = 0;
		for (i = 0; i < me->ntris; i++) {
			const uint32_t	*v = me->tris + 3 * i;
			uint32_t	 m;

			if (me->mat[i] != t)
				continue;
			m = lab[v[0]] < lab[v[1]] ? lab[v[0]] : lab[v[1]];
			m = m < lab[v[2]] ? m : lab[v[2]];
			for (k = 0; k < 3; k++)
				if (lab[v[k]] != m) {
					lab[v[k]] = m;
					moved = 1;
				}
		}
	}
	for (i = 0; i < me->ntris; i++) {
		uint32_t l = lab[me->tris[3 * i]];

		if (me->mat[i] != t || l == a || l == b)
			continue;
		if (a == UINT32_MAX)
			a = l;
		else if (b == UINT32_MAX)
			b = l;
		else
			a = b = UINT32_MAX - 1;	/* three parts */
	}
	for (i = 0; i < me->ntris; i++)
		if (me->mat[i] == t)
			for (k = 0; k < 3; k++) {
				uint32_t v = me->tris[3 * i + k];

				row[v] = lab[v] == a ? 1 : 2;
			}
	for (i = 0; i < me->nverts; i++)
		if (row[i]) {
			sum[row[i] - 1] += me->pos[3 * i + 1];
			n[row[i] - 1]++;
		}
	free(lab);
	if (b >= UINT32_MAX - 1 || n[0] == 0 || n[1] == 0)
		return -1;
	/* The upper row is the higher one. */
	if (sum[0] / n[0] < sum[1] / n[1])
		for (i = 0; i < me->nverts; i++)
			if (row[i])
				row[i] = (uint8_t)(3 - row[i]);
	return 0;
}

/* The teeth and the inner parts' box as cur shows them. */
static int
face_mouth_frame(const struct face_mouth *fm, const struct mesh *cur,
    const struct raster_camera *cam, struct face_mouth_frame *f)
{
	float	tx0 = 1e9f, tx1 = -1e9f, bx0 = 1e9f, bx1 = -1e9f;
	float	by0 = 1e9f, by1 = -1e9f;
	size_t	i;

	f->uy0 = f->ly0 = 1e9f;
	f->uy1 = f->ly1 = -1e9f;
	f->ne = 0;
	for (i = 0; i < fm->nvert; i++) {
		const float	*p = cur->pos + 3 * fm->vert[i];
		double		 a[3] = { p[0], p[1], p[2] }, o[3];
		float		 x, y;

		if (raster_camera_project(cam, a, o) == -1)
			continue;
		x = (float)o[0];
		y = (float)o[1];
		bx0 = fminf(bx0, x);
		bx1 = fmaxf(bx1, x);
		by0 = fminf(by0, y);
		by1 = fmaxf(by1, y);
		if (fm->upper[i] == 0)
			continue;
		tx0 = fminf(tx0, x);
		tx1 = fmaxf(tx1, x);
		if (fm->upper[i] == 3 && f->ne < FACE_MOUTH_EDGE) {
			int k = f->ne++;

			/* Sorted by x as they come. */
			for (; k > 0 && f->ex[k - 1] > x; k--) {
				f->ex[k] = f->ex[k - 1];
				f->ey[k] = f->ey[k - 1];
			}
			f->ex[k] = x;
			f->ey[k] = y;
		}
		if (fm->upper[i] != 2) {
			f->uy0 = fminf(f->uy0, y);
			f->uy1 = fmaxf(f->uy1, y);
		} else {
			f->ly0 = fminf(f->ly0, y);
			f->ly1 = fmaxf(f->ly1, y);
		}
	}
	if (bx1 <= bx0 || by1 <= by0)
		return -1;
	f->cx = tx1 > tx0 ? (tx0 + tx1) / 2 : (bx0 + bx1) / 2;
	f->hw = tx1 > tx0 ? (tx1 - tx0) / 2 : (bx1 - bx0) / 2;
	if (f->hw < 0.5f)
		f->hw = 0.5f;
	f->mw = bx1 - bx0;
	f->x0 = (int)floorf(bx0) - 1;
	f->y0 = (int)floorf(by0) - 1;
	f->x1 = (int)ceilf(bx1) + 2;
	f->y1 = (int)ceilf(by1) + 2;
	f->x0 = f->x0 < 0 ? 0 : f->x0;
	f->y0 = f->y0 < 0 ? 0 : f->y0;
	f->x1 = f->x1 > cam->w ? cam->w : f->x1;
	f->y1 = f->y1 > cam->h ? cam->h : f->y1;
	return f->x1 > f->x0 && f->y1 > f->y0 ? 0 : -1;
}

/*
 * The lips' inner edges: edges of one skin triangle only (the mouth's
 * hole in the skin) inside the inner parts' box, widened a quarter
 * each side for the corners. 0, -1 on allocation failure.
 */
static int
face_mouth_rim(struct face_mouth *fm, const struct mesh *m, int eye)
{
	float		 x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f, w;
	uint32_t	*e;
	size_t		 i, j, k, n = 0;

	for (i = 0; i < fm->nvert; i++) {
		const float *p = m->pos + 3 * fm->vert[i];

		x0 = fminf(x0, p[0]);
		x1 = fmaxf(x1, p[0]);
		y0 = fminf(y0, p[1]);
		y1 = fmaxf(y1, p[1]);
	}
	w = (x1 - x0) / 4;
	if ((e = calloc(6 * m->ntris + 2, sizeof(*e))) == NULL)
		return -1;
	/* Skin edges in the box, each as (low, high) vertex. */
	for (i = 0; i < m->ntris; i++) {
		if (face_mouth_inner(fm, m->mat[i]) || m->mat[i] == eye)
			continue;
		for (k = 0; k < 3; k++) {
			uint32_t	 a = m->tris[3 * i + k];
			uint32_t	 b = m->tris[3 * i + (k + 1) % 3];
			const float	*pa = m->pos + 3 * a, *pb = m->pos + 3 * b;

			if (pa[0] < x0 - w || pa[0] > x1 + w || pb[0] < x0 -
			    w || pb[0] > x1 + w || pa[1] < y0 || pa[1] > y1 ||
			    pb[1] < y0 || pb[1] > y1)
				continue;
			e[2 * n] = a < b ? a : b;
			e[2 * n++ + 1] = a < b ? b : a;
		}
	}
	/* Those no other skin triangle shares. */
	for (i = 0; i < n; i++) {
		for (j = 0; j < n; j++)
			if (j != i && e[2 * j] == e[2 * i] &&
			    e[2 * j + 1] == e[2 * i + 1])
				break;
		if (j == n) {
			e[2 * fm->nrim] = e[2 * i];
			e[2 * fm->nrim++ + 1] = e[2 * i + 1];
		}
	}
	fm->rim = e;
	return 0;
}

int
face_mouth_init(struct face_mouth *fm, const struct mesh *neutral,
    const struct image *backdrop, const struct raster_camera *cam)
{
	struct face_mouth_frame	 f;
	uint8_t			*mark;
	float			 ymin, ymax;
	size_t			 i, k;

	memset(fm, 0, sizeof(*fm));
	fm->tooth[0] = 236;	/* ivory, a little warmer than the model's */
	fm->tooth[1] = 226;
	fm->tooth[2] = 204;
	fm->mat_mouth = face_mouth_mat(neutral, "mouth");
	fm->mat_teeth = face_mouth_mat(neutral, "teeth");
	fm->mat_tongue = face_mouth_mat(neutral, "tongue");
	if (fm->mat_mouth >= 0)
		fm->cavity = neutral->materials[fm->mat_mouth];
	fm->textured = fm->mat_teeth >= 0 &&
	    neutral->materials[fm->mat_teeth].textured;
	fm->neutral = neutral;
	fm->photo = backdrop != NULL && backdrop->px != NULL &&
	    backdrop->channels == 4 && backdrop->w == cam->w &&
	    backdrop->h == cam->h ? backdrop : NULL;
	if ((mark = calloc(neutral->nverts, 1)) == NULL)
		return -1;
	/* 1 inner part, 2 upper teeth, 3 lower teeth. */
	if (fm->mat_teeth >= 0 && face_mouth_rows(neutral, fm->mat_teeth,
	    mark) == -1)
		memset(mark, 0, neutral->nverts);
	for (i = 0; i < neutral->nverts; i++)
		mark[i] = mark[i] ? (uint8_t)(mark[i] + 1) : 0;
	for (i = 0; i < neutral->ntris; i++) {
		const uint32_t	*t = neutral->tris + 3 * i;

		if (!face_mouth_inner(fm, neutral->mat[i]))
			continue;
		for (k = 0; k < 3; k++)
			if (mark[t[k]] == 0)
				mark[t[k]] = 1;
	}
	for (i = 0; i < neutral->nverts; i++)
		fm->nvert += mark[i] != 0;
	fm->vert = calloc(fm->nvert + 1, sizeof(*fm->vert));
	fm->upper = calloc(fm->nvert + 1, 1);
	if (fm->vert == NULL || fm->upper == NULL) {
		free(mark);
		face_mouth_free(fm);
		return -1;
	}
	ymin = 1e9f;
	ymax = -1e9f;
	for (i = 0; i < neutral->nverts; i++)
		if (mark[i] == 2) {
			ymin = fminf(ymin, neutral->pos[3 * i + 1]);
			ymax = fmaxf(ymax, neutral->pos[3 * i + 1]);
		}
	/* 3: the upper row's lower half, its biting edge. */
	for (i = k = 0; i < neutral->nverts; i++)
		if (mark[i]) {
			fm->vert[k] = (uint32_t)i;
			fm->upper[k++] = (uint8_t)(mark[i] == 2 &&
			    neutral->pos[3 * i + 1] < (ymin + ymax) / 2 ? 3 :
			    mark[i] - 1);
		}
	free(mark);
	if (fm->textured && fm->nvert > 0 && face_mouth_rim(fm, neutral,
	    face_mouth_mat(neutral, "eye")) == -1) {
		face_mouth_free(fm);
		return -1;
	}
	if (fm->nvert > 0 && backdrop != NULL && backdrop->px != NULL &&
	    face_mouth_frame(fm, neutral, cam, &f) == 0)
		face_mouth_tone(fm, backdrop, &f);
	return 0;
}

void
face_mouth_free(struct face_mouth *fm)
{
	free(fm->vert);
	free(fm->upper);
	free(fm->rim);
	memset(fm, 0, sizeof(*fm));
}

/* How dark the gaps between the teeth make pixel x of a row: 0..1. */
static float
face_mouth_gap(const struct face_mouth_frame *f, float x, float tip)
{
	float	s = fabsf(x - f->cx) / f->hw, d = 1e9f, w;
	size_t	k;

	for (k = 0; k < sizeof(face_mouth_gaps) / sizeof(face_mouth_gaps[0]);
	    k++)
		d = fminf(d, fabsf(s - face_mouth_gaps[k]));
	d *= f->hw;
	/*
	 * Gaps over half a pixel at the gum, wider at the rounded tips: a
	 * gentle shading between teeth, never a comb of hairlines.
	 */
	w = 0.55f + 0.5f * tip * tip + 0.01f * f->hw;
	return expf(-(d * d) / (w * w));
}

/* The upper teeth's biting edge at x, output pixels down. */
static float
face_mouth_edge(const struct face_mouth_frame *f, float x)
{
	int	k;

	if (f->ne == 0)
		return f->uy1;
	if (x <= f->ex[0])
		return f->ey[0];
	for (k = 1; k < f->ne; k++)
		if (x <= f->ex[k])
			return f->ex[k] > f->ex[k - 1] ? f->ey[k - 1] +
			    (f->ey[k] - f->ey[k - 1]) * (x - f->ex[k - 1]) /
			    (f->ex[k] - f->ex[k - 1]) : f->ey[k];
	return f->ey[f->ne - 1];
}

/* One inner pixel's colour: material m, x, y, the lips' shade ao. */
static void
face_mouth_pixel(const struct face_mouth *fm, const struct face_mouth_frame *f,
    int m, float x, float y, float ao, float open, uint8_t *o)
{
	float	s = (x - f->cx) / f->hw, base[3], ref[3], k, tip;
	int	c, flat = 0;

	s = s > 1 ? 1 : s < -1 ? -1 : s;
	if (m == fm->mat_teeth) {
		/* The upper row stands in front of the lower one. */
		int up = f->uy1 > f->uy0 && y <= face_mouth_edge(f, x) + 0.5f;

		if (up)
			tip = f->uy1 > f->uy0 ? (y - f->uy0) /
			    (f->uy1 - f->uy0) : 0.5f;
		else
			tip = f->ly1 > f->ly0 ? (f->ly1 - y) /
			    (f->ly1 - f->ly0) : 0.5f;
		tip = tip < 0 ? 0 : tip > 1 ? 1 : tip;
		k = (1 - 0.2f * s * s) * (up ? 1 : 0.88f) *
		    (1 - 0.15f * (0.3f + 0.7f * tip) *
		    face_mouth_gap(f, x, tip));
		/* A tooth is a little brighter across its middle. */
		k *= 0.93f + 0.07f * sinf(3.14159f * tip);
		/* The photo's teeth are its upper row's; the lower, ours. */
		if (fm->textured && up)
			return;
		memcpy(base, fm->tooth, sizeof(base));
		ref[0] = 232;	/* the model's teeth as drawn */
		ref[1] = 226;
		ref[2] = 212;
		open = 0.85f + 0.15f * open;	/* teeth catch the light */
		/*
		 * One soft-shaded row, the tone itself rather than the
		 * drawn colour: the rasteriser lights each small tooth
		 * triangle on its own, a comb of stripes at this size.
		 */
		flat = 1;
		k *= 1.2f;
		ao = 0.8f + 0.2f * ao;
	} else if (m == fm->mat_tongue) {
		k = 1 - 0.5f * s * s;
		base[0] = base[1] = base[2] = 1.15f;
		ref[0] = ref[1] = ref[2] = 1;
	} else {
		/* The cavity a little lighter than drawn, dark in depth. */
		k = 1 - 0.45f * s * s;
		base[0] = base[1] = base[2] = 1.35f;
		ref[0] = ref[1] = ref[2] = 1;
	}
	k *= ao * open;
	for (c = 0; c < 3; c++) {
		/* The drawn colour, retoned: black stays black. */
		float v = (flat ? base[c] : o[c] * (base[c] / ref[c])) * k;

		/* The photo's lower row as drawn, ours as the jaw moves. */
		if (fm->textured && m == fm->mat_teeth)
			v = o[c] + (v - o[c]) * f->show;
		o[c] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : lrintf(v));
	}
}

/*
 * How far the inner parts moved from the neutral face, 0 (not at all)
 * to 1 (a tenth of the mouth's width or more): a photo whose lips are
 * apart (its teeth textured) shows its own inside until the mouth moves.
 */
static float
face_mouth_moved(const struct face_mouth *fm, const struct mesh *cur,
    const struct raster_camera *cam, float mw)
{
	float	d = 0;
	size_t	i;

	if (!fm->textured || fm->photo == NULL || fm->neutral == NULL ||
	    fm->neutral->nverts != cur->nverts)
		return 1;
	for (i = 0; i < fm->nvert; i++) {
		const float	*a = fm->neutral->pos + 3 * fm->vert[i];
		const float	*b = cur->pos + 3 * fm->vert[i];

		d = fmaxf(d, fabsf(a[0] - b[0]) + fabsf(a[1] - b[1]));
	}
	d *= (float)cam->scale / (0.1f * mw + 1e-3f);
	return d > 1 ? 1 : d;
}

/* The inside where the mouth hardly moved: toward the photo's own. */
static void
face_mouth_blend(const struct face_mouth *fm, int m, float show, int x,
    int y, uint8_t *o)
{
	const uint8_t	*p;
	int		 c;

	if (show >= 1 || m == fm->mat_teeth)
		return;
	p = fm->photo->px + (size_t)y * fm->photo->stride + 4 * (size_t)x;
	for (c = 0; c < 3; c++)
		o[c] = (uint8_t)lrintf(p[c] + (o[c] - p[c]) * show);
}

/*
 * Where the lips part wider than the cavity reaches (the corners of a
 * wide mouth), nothing is drawn: inside the face that is the cavity too,
 * drawn in its colour and marked so (not the plate).
 */
static void
face_mouth_close_gaps(const struct face_mouth *fm, struct raster_target *t,
    const struct face_mouth_frame *f, float show)
{
	const struct mesh_material	*mm;
	uint8_t				 col[3];
	int				 x, y, a, b, c, w = t->color.w;

	if (fm->mat_mouth < 0 || fm->mat_mouth >= MESH_MAX_MATERIALS)
		return;
	mm = &fm->cavity;
	for (c = 0; c < 3; c++)
		col[c] = (uint8_t)lrintf(255 * powf(mm->rgba[c], 1 / 2.2f));
	/* The lips' corners stretch beyond the cavity: a quarter more. */
	a = f->x0 - (f->x1 - f->x0) / 4;
	b = f->x1 + (f->x1 - f->x0) / 4;
	a = a < 0 ? 0 : a;
	b = b > w ? w : b;
	for (y = f->y0; y < f->y1; y++) {
		uint8_t	*cv = t->covered + (size_t)y * w;

		for (x = a; x < b; x++) {
			uint8_t	*o;

			if (cv[x] != 0)
				continue;
			cv[x] = (uint8_t)(fm->mat_mouth + 1);
			o = t->color.px + (size_t)y * t->color.stride + 4 * x;
			memcpy(o, col, 3);
			o[3] = 255;
			face_mouth_blend(fm, fm->mat_mouth, show, x, y, o);
		}
	}
}

/*
 * Where the inner mouth meets another material (the lips, or teeth
 * against cavity) its border pixel takes a 3x3 tent of its neighbours:
 * the one-sample edges of the rasteriser become a soft ramp, as an
 * antialiased edge, scaled by show (the photo's own inside, at rest,
 * stays sharp). The lips' pixels stay as drawn.
 */
static void
face_mouth_smooth(const struct face_mouth *fm, struct raster_target *t,
    const struct face_mouth_frame *f, float show)
{
	uint8_t		*c, *o;
	const uint8_t	*cv;
	int		 x, y, i, j, k, a, b, y0, y1, bw, w = t->color.w;
	int		 h = t->color.h, inner, diff, sum[3], m;

	a = f->x0 - (f->x1 - f->x0) / 4 - 1;
	b = f->x1 + (f->x1 - f->x0) / 4 + 1;
	a = a < 1 ? 1 : a;
	b = b > w - 1 ? w - 1 : b;
	y0 = f->y0 - 1 < 1 ? 1 : f->y0 - 1;
	y1 = f->y1 + 1 > h - 1 ? h - 1 : f->y1 + 1;
	if (show <= 0 || b <= a || y1 <= y0)
		return;
	bw = b - a + 2;
	if ((c = malloc((size_t)bw * (size_t)(y1 - y0 + 2) * 3)) == NULL)
		return;
	for (y = y0 - 1; y <= y1; y++)
		for (x = a - 1; x <= b; x++)
			memcpy(c + 3 * ((size_t)(y - y0 + 1) * bw + x - a + 1),
			    t->color.px + (size_t)y * t->color.stride + 4 * x,
			    3);
	for (y = y0; y < y1; y++)
		for (x = a; x < b; x++) {
			cv = t->covered + (size_t)y * w + x;
			m = cv[0];
			inner = face_mouth_inner(fm, m - 1);
			diff = 0;
			for (j = -1; j <= 1; j++)
				for (i = -1; i <= 1; i++) {
					k = cv[j * w + i];
					inner |= face_mouth_inner(fm, k - 1);
					diff |= k != m;
				}
			/* The inside's own border pixels: the lips stay. */
			if (!inner || !diff || !face_mouth_inner(fm, m - 1))
				continue;
			sum[0] = sum[1] = sum[2] = 0;
			for (j = -1; j <= 1; j++)
				for (i = -1; i <= 1; i++) {
					const uint8_t *p = c + 3 * ((size_t)(y -
					    y0 + 1 + j) * bw + x - a + 1 + i);
					int wt = (2 - abs(i)) * (2 - abs(j));

					for (k = 0; k < 3; k++)
						sum[k] += wt * p[k];
				}
			o = t->color.px + (size_t)y * t->color.stride + 4 * x;
			for (k = 0; k < 3; k++)
				o[k] = (uint8_t)lrintf(o[k] + (sum[k] / 16.0f -
				    o[k]) * show * FACE_MOUTH_SOFT);
		}
	free(c);
}

/*
 * One column of the crease about height m: pixels darkened by up to k,
 * and (by fill) none much darker than the lips above and below it (the
 * photo's dark mouth corners, which a shut mouth has not).
 */
static void
face_mouth_crease_col(struct raster_target *t, int x, float m, float wd,
    float k, float fill)
{
	const uint8_t	*pa, *pb;
	int		 y, c, ya, yb, h = t->color.h;

	ya = (int)floorf(m - 3 * wd) - 1;
	yb = (int)floorf(m + 3 * wd) + 1;
	if (ya < 0 || yb >= h || x < 0 || x >= t->color.w)
		return;
	pa = t->color.px + (size_t)ya * t->color.stride + 4 * (size_t)x;
	pb = t->color.px + (size_t)yb * t->color.stride + 4 * (size_t)x;
	for (y = ya + 1; y < yb; y++) {
		uint8_t	*o = t->color.px + (size_t)y * t->color.stride + 4 *
			    (size_t)x;
		float	 d = y + 0.5f - m, v = 1 - k * expf(-d * d / (wd * wd));

		for (c = 0; c < 3; c++) {
			float	dark = o[c] * v;
			float	floor_ = 0.85f * v * (pa[c] + pb[c]) / 2;

			if (dark < floor_)
				dark += (floor_ - dark) * fill;
			o[c] = (uint8_t)lrintf(dark);
		}
	}
}

/*
 * Where the model shuts lips the photo shows apart, they meet in a soft
 * dark crease (shut lips are two, with a shadow between): per column,
 * the lips' inner edges crossing it; where they are within two pixels
 * of each other, a line darkens the pixels about their middle, as much
 * as they are shut and the mouth moved.
 */
static void
face_mouth_crease(const struct face_mouth *fm, struct raster_target *t,
    const struct mesh *cur, const struct raster_camera *cam,
    const struct face_mouth_frame *f, float show)
{
	float	*lo, *hi, wd;
	int	 x0, x1, x, c, n, w = t->color.w;
	size_t	 i;

	x0 = f->x0 - (f->x1 - f->x0) / 4;
	x1 = f->x1 + (f->x1 - f->x0) / 4;
	x0 = x0 < 0 ? 0 : x0;
	x1 = x1 > w ? w : x1;
	n = x1 - x0;
	if (fm->nrim == 0 || show <= 0 || n <= 0 ||
	    (lo = malloc(2 * (size_t)n * sizeof(*lo))) == NULL)
		return;
	hi = lo + n;
	for (x = 0; x < n; x++) {
		lo[x] = 1e9f;
		hi[x] = -1e9f;
	}
	for (i = 0; i < fm->nrim; i++) {
		const float	*p = cur->pos + 3 * fm->rim[2 * i];
		const float	*q = cur->pos + 3 * fm->rim[2 * i + 1];
		double		 a[3] = { p[0], p[1], p[2] }, b[3] = { q[0], q[1],
				    q[2] }, oa[3], ob[3];
		float		 ax, bx, s;

		if (raster_camera_project(cam, a, oa) == -1 ||
		    raster_camera_project(cam, b, ob) == -1)
			continue;
		ax = (float)fmin(oa[0], ob[0]);
		bx = (float)fmax(oa[0], ob[0]);
		for (x = (int)ceilf(ax - 0.5f); x + 0.5f <= bx; x++) {
			float yy;

			if (x < x0 || x >= x1)
				continue;
			s = bx > ax ? (x + 0.5f - (float)oa[0]) /
			    (float)(ob[0] - oa[0]) : 0.5f;
			yy = (float)(oa[1] + (ob[1] - oa[1]) * s);
			lo[x - x0] = fminf(lo[x - x0], yy);
			hi[x - x0] = fmaxf(hi[x - x0], yy);
		}
	}
	wd = 0.55f + 0.012f * f->mw;
	for (x = 0; x < n; x++) {
		float	g = hi[x] - lo[x], m = (hi[x] + lo[x]) / 2;

		if (g < 0 || g > 2)
			continue;
		face_mouth_crease_col(t, x + x0, m, wd, FACE_MOUTH_CREASE *
		    show * (g < 0.5f ? 1 : (2 - g) / 1.5f), show);
		/* The photo's dark corners beyond the lips' ends, lifted. */
		for (c = 1; c <= 3; c++) {
			if (x - c >= 0 && hi[x - c] < lo[x - c])
				face_mouth_crease_col(t, x + x0 - c, m, wd,
				    FACE_MOUTH_CREASE * show / (1 + c), show);
			if (x + c < n && hi[x + c] < lo[x + c])
				face_mouth_crease_col(t, x + x0 + c, m, wd,
				    FACE_MOUTH_CREASE * show / (1 + c), show);
		}
	}
	free(lo);
}

void
face_mouth_shade(const struct face_mouth *fm, struct raster_target *t,
    const struct mesh *cur, const struct raster_camera *cam)
{
	struct face_mouth_frame	 f;
	float			 lt, lb, open, show;
	int			 x, y, ya, yb, w = t->color.w;

	if (fm->nvert == 0 || cur->nverts == 0 ||
	    face_mouth_frame(fm, cur, cam, &f) == -1)
		return;
	show = f.show = face_mouth_moved(fm, cur, cam, f.mw);
	face_mouth_close_gaps(fm, t, &f, show);
	lt = 0.10f * f.mw + 0.5f;	/* the upper lip's shadow reach */
	lb = 0.07f * f.mw + 0.5f;
	for (x = f.x0; x < f.x1; x++)
		for (y = f.y0; y < f.y1; y = yb) {
			const uint8_t *cv = t->covered + x;

			/* A run of inner pixels down the column. */
			for (; y < f.y1 && !face_mouth_inner(fm,
			    (int)cv[(size_t)y * w] - 1); y++)
				;
			for (ya = yb = y; yb < f.y1 && face_mouth_inner(fm,
			    (int)cv[(size_t)yb * w] - 1); yb++)
				;
			if (yb == ya) {
				yb = y + 1;
				continue;
			}
			/* A narrow opening lets little light in. */
			open = (float)(yb - ya) / (0.22f * f.mw + 1);
			open = 0.4f + 0.6f * (open > 1 ? 1 : open);
			for (y = ya; y < yb; y++) {
				float	dt = (float)(y - ya) + 0.5f;
				float	db = (float)(yb - y) - 0.5f;
				float	ao = (1 - 0.6f * expf(-dt / lt)) *
				    (1 - 0.3f * expf(-db / lb));

				face_mouth_pixel(fm, &f, (int)cv[(size_t)y *
				    w] - 1, x + 0.5f, y + 0.5f, ao, open,
				    t->color.px + (size_t)y * t->color.stride +
				    4 * (size_t)x);
				face_mouth_blend(fm, (int)cv[(size_t)y * w] - 1,
				    show, x, y, t->color.px + (size_t)y *
				    t->color.stride + 4 * (size_t)x);
			}
		}
	face_mouth_smooth(fm, t, &f, show);
	face_mouth_crease(fm, t, cur, cam, &f, show);
}
