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
 * The adaptation of the LiveMail paper, section 4. Both the generic
 * model's feature points and the mask are normalised: translated so
 * 11.4 (top of skull) is the origin, turned so the symmetry axis from
 * 2.1 (chin) to 11.4 is vertical, and scaled so that axis is 1 long and
 * the cheek bones 5.3 and 5.4 are 1 apart. A fixed triangle net over
 * the 26 points, the bridge of the nose (the mean of the inner brow and
 * eye corners) and 8 border points covers the whole normalised space;
 * the border points are the same for both, so beyond the face the
 * mapping is uniform. Every vertex keeps its barycentric coordinates in
 * the net, is moved with it, and is renormalised into photo pixels;
 * depth is scaled by the mean of the two scale factors.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_adapt.h"

#define P(g, i)	MASK_FP_##g##_##i
#define N	MASK_NPOINTS		/* nasion: mean of 4.1 4.2 3.8 3.11 */
#define B(i)	(MASK_NPOINTS + 1 + (i))

/* Border points: top, top-left, left, bottom-left, bottom, then right. */
static const double face_adapt_borders[FACE_ADAPT_BORDER][2] = {
	{ 0, 0.6 }, { 1.5, 0.6 }, { 1.5, -0.5 }, { 1.5, -2.0 },
	{ 0, -2.0 }, { -1.5, 0.6 }, { -1.5, -0.5 }, { -1.5, -2.0 }
};

/*
 * The net, built for the generic face and checked against each mask:
 * the subject's left half, its mirror image, and six triangles around
 * the midline.
 */
static const struct face_adapt_tri face_adapt_tris[] = {
	/* Left half, inside the face outline 11.4 4.5 5.3 2.13 2.1. */
	{ { P(11, 4), P(11, 1), P(4, 3) } },
	{ { P(11, 4), P(4, 3), P(4, 5) } },
	{ { P(11, 1), P(4, 1), P(4, 3) } },
	{ { P(4, 1), P(3, 11), P(4, 3) } },
	{ { P(3, 11), P(3, 5), P(4, 3) } },
	{ { P(3, 5), P(3, 7), P(4, 3) } },
	{ { P(3, 7), P(4, 5), P(4, 3) } },
	{ { P(3, 7), P(5, 3), P(4, 5) } },
	{ { P(3, 11), P(9, 3), P(9, 1) } },
	{ { P(3, 11), P(9, 1), P(3, 5) } },
	{ { P(3, 5), P(9, 1), P(3, 7) } },
	{ { P(3, 7), P(9, 1), P(5, 3) } },
	{ { P(9, 1), P(8, 3), P(5, 3) } },
	{ { P(8, 3), P(2, 13), P(5, 3) } },
	{ { P(8, 3), P(2, 1), P(2, 13) } },
	{ { P(8, 3), P(8, 2), P(2, 1) } },
	{ { P(9, 1), P(8, 1), P(8, 3) } },
	{ { P(8, 1), P(8, 2), P(8, 3) } },
	{ { P(9, 3), P(8, 1), P(9, 1) } },
	/* Left half, outside the face up to the border. */
	{ { P(11, 4), P(4, 5), B(1) } },
	{ { P(4, 5), P(5, 3), B(1) } },
	{ { P(5, 3), B(2), B(1) } },
	{ { P(5, 3), P(2, 13), B(2) } },
	{ { P(2, 13), B(3), B(2) } },
	{ { P(2, 13), P(2, 1), B(3) } },
	{ { P(2, 1), B(4), B(3) } },
	{ { P(11, 4), B(1), B(0) } },
	/* The right half: the left mirrored, so wound the other way. */
	{ { P(11, 4), P(4, 4), P(11, 1) } },
	{ { P(11, 4), P(4, 6), P(4, 4) } },
	{ { P(11, 1), P(4, 4), P(4, 2) } },
	{ { P(4, 2), P(4, 4), P(3, 8) } },
	{ { P(3, 8), P(4, 4), P(3, 6) } },
	{ { P(3, 6), P(4, 4), P(3, 12) } },
	{ { P(3, 12), P(4, 4), P(4, 6) } },
	{ { P(3, 12), P(4, 6), P(5, 4) } },
	{ { P(3, 8), P(9, 2), P(9, 3) } },
	{ { P(3, 8), P(3, 6), P(9, 2) } },
	{ { P(3, 6), P(3, 12), P(9, 2) } },
	{ { P(3, 12), P(5, 4), P(9, 2) } },
	{ { P(9, 2), P(5, 4), P(8, 4) } },
	{ { P(8, 4), P(5, 4), P(2, 14) } },
	{ { P(8, 4), P(2, 14), P(2, 1) } },
	{ { P(8, 4), P(2, 1), P(8, 2) } },
	{ { P(9, 2), P(8, 4), P(8, 1) } },
	{ { P(8, 1), P(8, 4), P(8, 2) } },
	{ { P(9, 3), P(9, 2), P(8, 1) } },
	{ { P(11, 4), B(5), P(4, 6) } },
	{ { P(4, 6), B(5), P(5, 4) } },
	{ { P(5, 4), B(5), B(6) } },
	{ { P(5, 4), B(6), P(2, 14) } },
	{ { P(2, 14), B(6), B(7) } },
	{ { P(2, 14), B(7), P(2, 1) } },
	{ { P(2, 1), B(7), B(4) } },
	{ { P(11, 4), B(0), B(5) } },
	/* The midline, around the bridge of the nose N. */
	{ { P(11, 1), P(4, 2), P(4, 1) } },
	{ { P(4, 1), P(4, 2), N } },
	{ { P(4, 2), P(3, 8), N } },
	{ { P(3, 8), P(3, 11), N } },
	{ { P(3, 11), P(4, 1), N } },
	{ { P(3, 8), P(9, 3), P(3, 11) } }
};

#define FACE_ADAPT_NTRIS \
	(sizeof(face_adapt_tris) / sizeof(face_adapt_tris[0]))

const struct face_adapt_tri *
face_adapt_net(size_t *n)
{
	*n = FACE_ADAPT_NTRIS;
	return face_adapt_tris;
}

void
face_adapt_border(int i, double *x, double *y)
{
	*x = face_adapt_borders[i][0];
	*y = face_adapt_borders[i][1];
}

/* A normalisation: origin, unit axes and the two lengths. */
struct face_adapt_frame {
	double	o[2], right[2], up[2];
	double	len, width;
};

static int
face_adapt_frame(const double (*pt)[2], struct face_adapt_frame *f)
{
	double	d;

	f->o[0] = pt[MASK_FP_11_4][0];
	f->o[1] = pt[MASK_FP_11_4][1];
	f->up[0] = f->o[0] - pt[MASK_FP_2_1][0];
	f->up[1] = f->o[1] - pt[MASK_FP_2_1][1];
	f->len = hypot(f->up[0], f->up[1]);
	if (!(f->len > 1e-9))
		return -1;
	f->up[0] /= f->len;
	f->up[1] /= f->len;
	f->right[0] = f->up[1];
	f->right[1] = -f->up[0];
	d = (pt[MASK_FP_5_3][0] - pt[MASK_FP_5_4][0]) * f->right[0] +
	    (pt[MASK_FP_5_3][1] - pt[MASK_FP_5_4][1]) * f->right[1];
	f->width = d;
	return d > 1e-9 ? 0 : -1;
}

static void
face_adapt_norm(const struct face_adapt_frame *f, double x, double y,
    double *n)
{
	x -= f->o[0];
	y -= f->o[1];
	n[0] = (x * f->right[0] + y * f->right[1]) / f->width;
	n[1] = (x * f->up[0] + y * f->up[1]) / f->len;
}

static void
face_adapt_denorm(const struct face_adapt_frame *f, const double *n,
    double *x, double *y)
{
	double	a = n[0] * f->width, b = n[1] * f->len;

	*x = f->o[0] + a * f->right[0] + b * f->up[0];
	*y = f->o[1] + a * f->right[1] + b * f->up[1];
}

static double
face_adapt_area(const double (*n)[2], const struct face_adapt_tri *t)
{
	const double	*a = n[t->p[0]], *b = n[t->p[1]], *c = n[t->p[2]];

	return ((b[0] - a[0]) * (c[1] - a[1]) -
	    (b[1] - a[1]) * (c[0] - a[0])) / 2;
}

static const char *
face_adapt_name(int p)
{
	if (p == N)
		return "nose-bridge";
	return p < MASK_NPOINTS ? mask_points[p].fdp : "border";
}

/* The nasion, a corner of the net made from four mask points. */
static void
face_adapt_nasion(double (*n)[2])
{
	static const int	c[4] = { P(4, 1), P(4, 2), P(3, 8), P(3, 11) };
	int			i, k;

	for (k = 0; k < 2; k++) {
		n[N][k] = 0;
		for (i = 0; i < 4; i++)
			n[N][k] += n[c[i]][k] / 4;
	}
}

/*
 * Move point q (generic normalised) through the net: its barycentric
 * coordinates in the generic triangle holding it, applied to the mask's.
 * Beyond the border the mapping is the identity, as on the border.
 */
static void
face_adapt_map(const struct face_adapt_tri *net, size_t nt,
    const double (*gn)[2], const double (*mn)[2], const double *inv,
    const double *q, double *out)
{
	double	l0, l1, l2;
	size_t	i, best = 0;
	double	bestmin = -1e300;

	for (i = 0; i < nt; i++) {
		const double	*a = gn[net[i].p[0]], *b = gn[net[i].p[1]];
		const double	*c = gn[net[i].p[2]];
		double		 m;

		l1 = ((q[0] - a[0]) * (c[1] - a[1]) - (q[1] - a[1]) *
		    (c[0] - a[0])) * inv[i];
		l2 = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) *
		    (q[0] - a[0])) * inv[i];
		l0 = 1 - l1 - l2;
		m = fmin(l0, fmin(l1, l2));
		if (m >= -1e-12) {
			best = i;
			bestmin = m;
			break;
		}
		if (m > bestmin) {
			bestmin = m;
			best = i;
		}
	}
	if (bestmin < -1e-6) {
		out[0] = q[0];
		out[1] = q[1];
		return;
	}
	{
		const double	*a = gn[net[best].p[0]];
		const double	*b = gn[net[best].p[1]];
		const double	*c = gn[net[best].p[2]];

		l1 = ((q[0] - a[0]) * (c[1] - a[1]) - (q[1] - a[1]) *
		    (c[0] - a[0])) * inv[best];
		l2 = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) *
		    (q[0] - a[0])) * inv[best];
		l0 = 1 - l1 - l2;
	}
	out[0] = l0 * mn[net[best].p[0]][0] + l1 * mn[net[best].p[1]][0] +
	    l2 * mn[net[best].p[2]][0];
	out[1] = l0 * mn[net[best].p[0]][1] + l1 * mn[net[best].p[1]][1] +
	    l2 * mn[net[best].p[2]][1];
}

/*
 * The mask's feature points in gp (on the generic model) and mp (on
 * the photo, y up); 0 or a FACE_ADAPT_ERR_* with the reason in err.
 */
static int
face_adapt_points(const struct face_model *generic, const struct mask *mask,
    int h, double gp[][2], double mp[][2], char *err, size_t errlen)
{
	const struct mesh	*gm = &generic->mesh;
	int			 k, v;

	for (k = 0; k < MASK_NPOINTS; k++) {
		v = face_model_fdp_vertex(generic, mask_points[k].group,
		    mask_points[k].index);
		if (v < 0) {
			snprintf(err, errlen, "model has no vertex for %s",
			    mask_points[k].fdp);
			return FACE_ADAPT_ERR_OTHER;
		}
		gp[k][0] = gm->pos[3 * v];
		gp[k][1] = gm->pos[3 * v + 1];
		/* Photo rows grow downward; the model's y grows upward. */
		mp[k][0] = mask->x[k];
		mp[k][1] = h - mask->y[k];
		if (!isfinite(mp[k][0]) || !isfinite(mp[k][1])) {
			snprintf(err, errlen, "point %s is not finite",
			    mask_points[k].fdp);
			return FACE_ADAPT_ERR_MASK;
		}
	}
	return 0;
}

/* The reason a triangle of the net folds over; returns rv. */
static int
face_adapt_folded(const struct face_adapt_tri *t, int rv, const char *who,
    const char *what, char *err, size_t errlen)
{
	snprintf(err, errlen, "%spoints %s %s %s fold %sover", who,
	    face_adapt_name(t->p[0]), face_adapt_name(t->p[1]),
	    face_adapt_name(t->p[2]), what);
	return rv;
}

/*
 * 1 / (2 area) of each triangle of the net on the generic points gn,
 * for face_adapt_map(); a triangle folded over on either side is an
 * error of the model (gn) or of the mask (mn).
 */
static int
face_adapt_inverses(const struct face_adapt_tri *net, size_t nt,
    const double gn[][2], const double mn[][2], double *inv, char *err,
    size_t errlen)
{
	size_t	i;

	for (i = 0; i < nt; i++) {
		double	ag = face_adapt_area(gn, &net[i]);
		double	am = face_adapt_area(mn, &net[i]);

		if (!(ag > 1e-9))
			return face_adapt_folded(&net[i], FACE_ADAPT_ERR_OTHER,
			    "model: ", "", err, errlen);
		if (!(am > 1e-9))
			return face_adapt_folded(&net[i], FACE_ADAPT_ERR_MASK,
			    "", "the face ", err, errlen);
		inv[i] = 1 / (2 * ag);
	}
	return 0;
}

int
face_adapt(const struct face_model *generic, const struct mask *mask,
    int w, int h, struct face_model *out, char *err, size_t errlen)
{
	const struct face_adapt_tri	*net;
	struct face_adapt_frame		 gf, mf;
	double				 gp[MASK_NPOINTS][2];
	double				 mp[MASK_NPOINTS][2];
	double				 gn[FACE_ADAPT_NPOINTS][2];
	double				 mn[FACE_ADAPT_NPOINTS][2];
	double				 inv[FACE_ADAPT_NTRIS], q[2], r[2], sz;
	const struct mesh		*gm = &generic->mesh;
	size_t				 nt, i;
	int				 k, v, r0;

	memset(out, 0, sizeof(*out));
	if (w < 1 || h < 1) {
		snprintf(err, errlen, "photo size %dx%d", w, h);
		return FACE_ADAPT_ERR_OTHER;
	}
	if ((r0 = face_adapt_points(generic, mask, h, gp, mp, err,
	    errlen)) != 0)
		return r0;
	if (face_adapt_frame(gp, &gf) == -1) {
		snprintf(err, errlen, "model: 11.4, 2.1, 5.3 and 5.4 give no "
		    "frame");
		return FACE_ADAPT_ERR_OTHER;
	}
	if (face_adapt_frame(mp, &mf) == -1) {
		snprintf(err, errlen, "11.4 and 2.1 coincide or 5.3 is not on "
		    "the subject's left of 5.4");
		return FACE_ADAPT_ERR_MASK;
	}
	for (k = 0; k < MASK_NPOINTS; k++) {
		face_adapt_norm(&gf, gp[k][0], gp[k][1], gn[k]);
		face_adapt_norm(&mf, mp[k][0], mp[k][1], mn[k]);
	}
	face_adapt_nasion(gn);
	face_adapt_nasion(mn);
	for (k = 0; k < FACE_ADAPT_BORDER; k++) {
		gn[B(k)][0] = mn[B(k)][0] = face_adapt_borders[k][0];
		gn[B(k)][1] = mn[B(k)][1] = face_adapt_borders[k][1];
	}
	net = face_adapt_net(&nt);
	if ((r0 = face_adapt_inverses(net, nt, gn, mn, inv, err, errlen)) != 0)
		return r0;
	if (face_model_copy(out, generic) == -1) {
		snprintf(err, errlen, "out of memory");
		return FACE_ADAPT_ERR_OTHER;
	}
	/* Depth follows the mean of the horizontal and vertical scales. */
	sz = sqrt((mf.width / gf.width) * (mf.len / gf.len));
	for (i = 0; i < gm->nverts; i++) {
		face_adapt_norm(&gf, gm->pos[3 * i], gm->pos[3 * i + 1], q);
		face_adapt_map(net, nt, gn, mn, inv, q, r);
		face_adapt_denorm(&mf, r, &q[0], &q[1]);
		out->mesh.pos[3 * i] = (float)q[0];
		out->mesh.pos[3 * i + 1] = (float)q[1];
		out->mesh.pos[3 * i + 2] = (float)(gm->pos[3 * i + 2] * sz);
		face_adapt_norm(&gf, generic->anchor[2 * i],
		    generic->anchor[2 * i + 1], q);
		face_adapt_map(net, nt, gn, mn, inv, q, r);
		face_adapt_denorm(&mf, r, &q[0], &q[1]);
		out->anchor[2 * i] = (float)q[0];
		out->anchor[2 * i + 1] = (float)q[1];
		out->mesh.uv[2 * i] = (float)(q[0] / w);
		out->mesh.uv[2 * i + 1] = (float)(q[1] / h);
	}
	/* The feature vertices land on their mask points exactly. */
	for (k = 0; k < MASK_NPOINTS; k++) {
		v = face_model_fdp_vertex(generic, mask_points[k].group,
		    mask_points[k].index);
		out->mesh.pos[3 * v] = (float)mp[k][0];
		out->mesh.pos[3 * v + 1] = (float)mp[k][1];
	}
	for (i = 0; i < out->npivots; i++) {
		face_adapt_norm(&gf, generic->pivot[i].p[0],
		    generic->pivot[i].p[1], q);
		face_adapt_map(net, nt, gn, mn, inv, q, r);
		face_adapt_denorm(&mf, r, &out->pivot[i].p[0],
		    &out->pivot[i].p[1]);
		out->pivot[i].p[2] = generic->pivot[i].p[2] * sz;
	}
	for (i = 0; i < 3 * gm->nverts; i++)
		if (!isfinite(out->mesh.pos[i])) {
			face_model_free(out);
			snprintf(err, errlen, "the points give a vertex at "
			    "infinity");
			return FACE_ADAPT_ERR_MASK;
		}
	if (face_model_update(out, err, errlen) == -1) {
		/* A FAP unit of the adapted face is not positive. */
		face_model_free(out);
		return FACE_ADAPT_ERR_MASK;
	}
	return 0;
}
