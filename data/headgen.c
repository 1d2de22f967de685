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
 * headgen: builds LiveMail's generic head model, data/head.lmm, from
 * nothing but the numbers in this file (no third-party model is used).
 * Usage: headgen [OUTPUT]; without OUTPUT the model goes to stdout.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_model.h"
#include "fdp.h"

/*
 * The head is one implicit surface (a smooth union of ellipsoids, in
 * millimetres: x to the subject's left, y up, z toward the viewer, the
 * pupils at y = 0 and the corneas at z = 0). Skin vertices are found by
 * casting rays outward from a vertical axis: param (theta, t) is the
 * ray's azimuth (0 = front) and height; above HEADGEN_T0 the rays tilt
 * up toward the top of the skull. The left half is triangulated
 * (Delaunay) in the plane (theta * rho, t) and mirrored.
 */
#define HEADGEN_ZA	(-88.0)		/* the axis, behind the face */
#define HEADGEN_T0	75.0		/* rays tilt above this height */
#define HEADGEN_RT	69.0		/* param length per radian of tilt */
#define HEADGEN_RS	92.0		/* param length per radian around */
#define HEADGEN_TBOT	(-215.0)	/* bottom of the neck */
#define HEADGEN_MOUTH	(-70.0)		/* the lips meet here */
#define HEADGEN_SLIT	1.2		/* lips held apart while meshing */
#define HEADGEN_EYE_X	32.0		/* pupil of the left eye */
#define HEADGEN_EYE_Z	(-15.0)		/* eyeball centre */
#define HEADGEN_EYE_RAD	15.0		/* eyeball radius */
#define HEADGEN_LID	1.6		/* lids this far outside the ball */

#ifndef HEADGEN_FLARE
#define HEADGEN_FLARE	20.0		/* mm the neck widens under the jaw */
#endif
#define HEADGEN_NECK_Y0	(-130.0)	/* the flare starts */
#define HEADGEN_NECK_Y1	(-86.0)		/* and is whole */

#define HEADGEN_MAXP	512
#define HEADGEN_MAXT	1536
#define HEADGEN_MAXV	1024

enum headgen_part {
	HEADGEN_SKIN, HEADGEN_EYE_L, HEADGEN_EYE_R, HEADGEN_TEETH_UP,
	HEADGEN_TEETH_LO, HEADGEN_TONGUE, HEADGEN_CAVITY, HEADGEN_CAVITY_LO
};

enum headgen_mat {
	HEADGEN_MAT_SKIN, HEADGEN_MAT_EYE, HEADGEN_MAT_MOUTH,
	HEADGEN_MAT_TEETH, HEADGEN_MAT_TONGUE
};

/* One skin point of the left half while it is being meshed. */
struct headgen_sp {
	double	th, t;		/* ray param */
	double	P[2];		/* plane for the triangulation */
	double	pos[3];
	int	fdp;		/* table index, or -1 */
	int	mid;		/* 1 front midline, 2 back midline, 3 pole */
	int	v, vr;		/* vertex left, vertex right (mirror) */
};

struct headgen_vert {
	double	p[3];
	double	anchor[2];
	int	part;
	double	tt;		/* skin: param height, lips held apart */
	int	mirror;
};

struct headgen {
	struct headgen_sp	sp[HEADGEN_MAXP];
	int			nsp;
	int			tri[HEADGEN_MAXT][3];	/* into sp, left half */
	int			ntri;
	struct headgen_vert	v[HEADGEN_MAXV];
	int			nv;
	int			f[HEADGEN_MAXT][4];	/* a b c material */
	int			nf;
	int			fdpv[FDP_COUNT];
	double			mns, irisd, es, ens, mw;	/* FAPU, mm */
};

/* ---- The shape ---------------------------------------------------- */

struct headgen_ell {
	double	c[3], r[3];
};

/* A bound of the distance to an ellipsoid (Inigo Quilez's). */
static double
headgen_ell(const double *p, const struct headgen_ell *e)
{
	double	k0 = 0, k1 = 0, q;
	int	i;

	for (i = 0; i < 3; i++) {
		q = (p[i] - e->c[i]) / e->r[i];
		k0 += q * q;
		q /= e->r[i];
		k1 += q * q;
	}
	k0 = sqrt(k0);
	k1 = sqrt(k1);
	if (k1 < 1e-12)
		return -e->r[0];
	return k0 * (k0 - 1) / k1;
}

static double
headgen_smin(double a, double b, double k)
{
	double	h = fmax(k - fabs(a - b), 0) / k;

	return fmin(a, b) - h * h * k / 4;
}

static double
headgen_smax(double a, double b, double k)
{
	return -headgen_smin(-a, -b, k);
}

static const struct headgen_ell headgen_cranium = {
	{ 0, 40, -92 }, { 74, 76, 98 } };
static const struct headgen_ell headgen_midface = {
	{ 0, -20, -46 }, { 64, 55, 56 } };
static const struct headgen_ell headgen_jaw = {
	{ 0, -78, -52 }, { 58.5, 32, 56 } };
static const struct headgen_ell headgen_chin = {
	{ 0, -106, -7 }, { 20, 18, 13 } };
static const struct headgen_ell headgen_muzzle = {
	{ 0, -68, -20 }, { 32, 24, 31 } };
static const struct headgen_ell headgen_lip_up = {
	{ 0, -65.5, 7 }, { 25, 5.5, 8.5 } };
static const struct headgen_ell headgen_lip_lo = {
	{ 0, -75, 6 }, { 23, 6, 8.5 } };
static const struct headgen_ell headgen_bridge = {
	{ 0, -18, 7 }, { 8, 26, 12 } };
static const struct headgen_ell headgen_tip = {
	{ 0, -40, 19 }, { 9.5, 9, 11 } };
static const struct headgen_ell headgen_brow = {
	{ 0, 16, -18 }, { 62, 13, 24 } };

static double
headgen_sdf(const double *p)
{
	struct headgen_ell	e;
	double			q[3], d, r, f;

	/* Work on the left half: the head is symmetric. */
	q[0] = fabs(p[0]);
	q[1] = p[1];
	q[2] = p[2];
	d = headgen_ell(q, &headgen_cranium);
	d = headgen_smin(d, headgen_ell(q, &headgen_midface), 16);
	d = headgen_smin(d, headgen_ell(q, &headgen_jaw), 12);
	d = headgen_smin(d, headgen_ell(q, &headgen_muzzle), 10);
	d = headgen_smin(d, headgen_ell(q, &headgen_chin), 10);
	d = headgen_smin(d, headgen_ell(q, &headgen_brow), 10);
	e = (struct headgen_ell){ { 50, -12, -30 }, { 20, 15, 20 } };
	d = headgen_smin(d, headgen_ell(q, &e), 10);	/* cheek bone */
	e = (struct headgen_ell){ { 36, -36, -24 }, { 22, 20, 22 } };
	d = headgen_smin(d, headgen_ell(q, &e), 12);	/* cheek */
	e = (struct headgen_ell){ { 46, -52, -56 }, { 16, 34, 26 } };
	d = headgen_smin(d, headgen_ell(q, &e), 12);	/* jaw muscle */
	/*
	 * The neck: an elliptic column from the jaw down, flaring under
	 * the jaw's corners so they do not jut over it seen from the side.
	 */
	f = fmin(1, fmax(0, (q[1] - HEADGEN_NECK_Y0) /
	    (HEADGEN_NECK_Y1 - HEADGEN_NECK_Y0)));
	f = f * f * (3 - 2 * f);
	r = hypot(q[0] / (50 + HEADGEN_FLARE * f), (q[2] + 90) / 55);
	d = headgen_smin(d, fmax((r - 1) * 50, q[1] + 40), 18);
	e = (struct headgen_ell){ { 73, -20, -95 }, { 8, 29, 15 } };
	d = headgen_smin(d, headgen_ell(q, &e), 4);	/* ear */
	/* Eye socket carved out, then the lids on the eyeball. */
	e = (struct headgen_ell){ { HEADGEN_EYE_X, 1, -3 }, { 17, 12, 13 } };
	d = headgen_smax(d, -headgen_ell(q, &e), 6);
	r = sqrt((q[0] - HEADGEN_EYE_X) * (q[0] - HEADGEN_EYE_X) + q[1] * q[1] +
	    (q[2] - HEADGEN_EYE_Z) * (q[2] - HEADGEN_EYE_Z)) -
	    (HEADGEN_EYE_RAD + HEADGEN_LID);
	d = headgen_smin(d, r, 3);
	d = headgen_smin(d, headgen_ell(q, &headgen_bridge), 5);
	d = headgen_smin(d, headgen_ell(q, &headgen_tip), 5);
	e = (struct headgen_ell){ { 12, -44, 9 }, { 7.5, 6.5, 8 } };
	d = headgen_smin(d, headgen_ell(q, &e), 3);	/* nostril wing */
	d = headgen_smin(d, headgen_ell(q, &headgen_lip_up), 3);
	d = headgen_smin(d, headgen_ell(q, &headgen_lip_lo), 3);
	return d;
}

/* The outermost point of the surface on the ray o + s u, s > 0. */
static int
headgen_cast(const double *o, const double *u, double *hit)
{
	double	s = 400, a, b, m, p[3], d;
	int	i, k;

	for (i = 0; i < 4000; i++) {
		for (k = 0; k < 3; k++)
			p[k] = o[k] + s * u[k];
		d = headgen_sdf(p);
		if (d < 0.05)
			break;
		s -= fmax(d * 0.6, 0.02);
		if (s <= 0)
			return -1;
	}
	/* Bisect between just outside and just inside. */
	a = s + 0.5;
	b = s - 0.5;
	for (k = 0; k < 3; k++)
		p[k] = o[k] + b * u[k];
	while (headgen_sdf(p) > 0 && b > 0) {
		b -= 0.5;
		for (k = 0; k < 3; k++)
			p[k] = o[k] + b * u[k];
	}
	for (i = 0; i < 40; i++) {
		m = (a + b) / 2;
		for (k = 0; k < 3; k++)
			p[k] = o[k] + m * u[k];
		if (headgen_sdf(p) > 0)
			a = m;
		else
			b = m;
	}
	for (k = 0; k < 3; k++)
		hit[k] = o[k] + (a + b) / 2 * u[k];
	return 0;
}

static double
headgen_psi(double t)
{
	return t > HEADGEN_T0 ? (t - HEADGEN_T0) / HEADGEN_RT : 0;
}

/* The skin point of param (th, t). */
static void
headgen_skin(double th, double t, double *pos)
{
	double	o[3], u[3], psi = headgen_psi(t);

	o[0] = 0;
	o[1] = t > HEADGEN_T0 ? HEADGEN_T0 : t;
	o[2] = HEADGEN_ZA;
	u[0] = sin(th) * cos(psi);
	u[1] = sin(psi);
	u[2] = cos(th) * cos(psi);
	if (headgen_cast(o, u, pos) == -1) {
		fprintf(stderr, "headgen: ray %g %g misses the head\n", th, t);
		exit(1);
	}
	if (th == 0 || th == M_PI)
		pos[0] = 0;
}

static void	headgen_rim(double, double *);

/*
 * The azimuth at which the skin at height t is x to the side, on the
 * front of the head (before the outline seen from the front).
 */
static double
headgen_theta_of_x(double x, double t)
{
	double	a = 0, b, m, pos[3], rim[3];
	int	i;

	if (x <= 0)
		return 0;
	headgen_rim(t, rim);
	b = rim[2];
	headgen_skin(b, t, pos);
	if (x >= pos[0]) {
		fprintf(stderr, "headgen: %g is beyond the outline (%g) at "
		    "%g\n", x, pos[0], t);
		exit(1);
	}
	for (i = 0; i < 50; i++) {
		m = (a + b) / 2;
		headgen_skin(m, t, pos);
		if (pos[0] < x)
			a = m;
		else
			b = m;
	}
	return (a + b) / 2;
}

/* ---- Skin points of the left half ---------------------------------- */

static int
headgen_fdp(const char *s)
{
	int	i = fdp_parse(s, strlen(s));

	if (i == -1) {
		fprintf(stderr, "headgen: bad point %s\n", s);
		exit(1);
	}
	return i;
}

static int
headgen_add_param(struct headgen *g, double th, double t, double tp,
    const char *fdp, int mid)
{
	struct headgen_sp	*p;
	double			 rho;

	if (g->nsp == HEADGEN_MAXP) {
		fprintf(stderr, "headgen: too many points\n");
		exit(1);
	}
	p = &g->sp[g->nsp];
	memset(p, 0, sizeof(*p));
	p->th = th;
	p->t = t;
	rho = HEADGEN_RS * cos(headgen_psi(t));
	p->P[0] = th * rho;
	p->P[1] = tp;
	p->fdp = fdp ? headgen_fdp(fdp) : -1;
	p->mid = mid;
	if (mid == 3) {
		/* The pole: straight up from the top of the axis. */
		double	o[3] = { 0, HEADGEN_T0, HEADGEN_ZA };
		double	u[3] = { 0, 1, 0 };

		headgen_cast(o, u, p->pos);
		p->pos[0] = 0;
		p->P[0] = 0;
	} else
		headgen_skin(th, t, p->pos);
	return g->nsp++;
}

/* A point designed in the frontal view at (x, y), meshed at height tp. */
static int
headgen_add_xy(struct headgen *g, double x, double y, double tp,
    const char *fdp)
{
	return headgen_add_param(g, headgen_theta_of_x(x, y), y, tp, fdp,
	    x <= 0 ? 1 : 0);
}

struct headgen_xy {
	double		 x, y;
	const char	*fdp;
};

/* Designed points of the left face (mm, frontal view). */
static const struct headgen_xy headgen_face[] = {
	/* Eye opening, inner corner first, upper lid then lower. */
	{ 18, -0.5, "3.11" }, { 22.5, 3.4, NULL }, { 32, 5, "3.1" },
	{ 41, 4.3, NULL }, { 46, 0.5, "3.7" }, { 41, -3.6, NULL },
	{ 32, -5, "3.3" }, { 22.5, -3.6, NULL },
	/* Lid ring: crease above, lower lid below. */
	{ 14.5, 0, NULL }, { 22, 8.3, NULL }, { 32, 10.5, "3.13" },
	{ 42, 9.2, NULL }, { 50.5, 1.5, NULL }, { 41.5, -8.5, NULL },
	{ 32, -10, "3.9" }, { 22.5, -8.5, NULL },
	/* Eyebrow. */
	{ 13, 18, "4.1" }, { 22, 22.5, NULL }, { 32, 24.5, "4.3" },
	{ 43, 22.5, NULL }, { 53, 16, "4.5" },
	/* Nose. */
	{ 7, 5, "9.7" }, { 13.5, -12, NULL }, { 8.5, -22, "9.13" },
	{ 7, -36, NULL }, { 13, -37.5, NULL }, { 17.5, -45, "9.1" },
	{ 8, -49.5, "9.5" }, { 15, -51.5, NULL },
	/* Lips: outer contour, then around the mouth. */
	{ 6, -61.5, "8.10" }, { 14, -64, "8.5" }, { 25, -70, "8.3" },
	{ 13.5, -78, "8.7" },
	{ 10, -56.5, NULL }, { 22, -60, NULL }, { 31, -66.5, NULL },
	{ 31, -74.5, NULL }, { 22, -83, NULL }, { 10, -88, NULL },
	/* Chin and jaw. */
	{ 19, -110, "2.11" }, { 9, -117.5, NULL }, { 33, -103, NULL },
	{ 45, -93, NULL }, { 56.5, -78, "2.13" }, { 59.5, -58, NULL },
	/* Cheek. */
	{ 40, -38, "5.1" }, { 67, -14, "5.3" }, { 56, -5, NULL },
	{ 28, -20, NULL }, { 43, -21, NULL }, { 27, -40, NULL },
	{ 52, -48, NULL }, { 38, -58, NULL },
	/* Forehead and temple. */
	{ 45, 62, "11.3" }, { 63, 24, NULL }, { 24, 44, NULL },
	{ 0, 0, NULL }
};

/* Inner lips: held apart in the mesh plane, closed in the model. */
static const struct headgen_xy headgen_inner_up[] = {
	{ 12, HEADGEN_MOUTH, "2.6" }, { 0, 0, NULL }
};
static const struct headgen_xy headgen_inner_lo[] = {
	{ 12, HEADGEN_MOUTH, "2.8" }, { 0, 0, NULL }
};

struct headgen_mid {
	double		 t;
	const char	*fdp;
};

static const struct headgen_mid headgen_front[] = {
	{ 75, NULL }, { 70, "11.1" }, { 42, NULL }, { 18, NULL },
	{ 5, NULL }, { -10, NULL }, { -24, "9.12" }, { -34, NULL },
	{ -42, "9.3" }, { -50, "9.15" }, { -56.5, NULL }, { -62.5, "8.1" },
	{ -80, "8.2" }, { -90, NULL }, { -104, "2.10" }, { -120, "2.1" },
	{ -128, NULL }, { -150, NULL }, { -180, NULL },
	{ HEADGEN_TBOT, NULL }, { 0, NULL }
};

static const struct headgen_mid headgen_back[] = {
	{ 75, NULL }, { 45, "11.6" }, { 10, NULL }, { -25, NULL },
	{ -60, NULL }, { -100, NULL }, { -140, NULL }, { -178, NULL },
	{ HEADGEN_TBOT, NULL }, { 0, NULL }
};

/* Ears and the side of the head, placed by param (theta, t). */
static const struct {
	double		 th, t;
	const char	*fdp;
} headgen_side[] = {
	{ 1.50, 0, "10.9" }, { 1.70, 7, "10.1" }, { 1.88, -20, "10.3" },
	{ 1.70, -47, "10.5" }, { 1.50, -40, "10.7" }, { 1.66, -20, NULL },
	{ 0, 0, NULL }
};

static void
headgen_points(struct headgen *g)
{
	const double	 tpole = HEADGEN_T0 + HEADGEN_RT * M_PI / 2;
	const double	 capt[] = { 0.45, 0.9, 1.25 };
	double		 t;
	int		 i, k;

	for (i = 0; headgen_front[i].t != 0; i++)
		headgen_add_param(g, 0, headgen_front[i].t, headgen_front[i].t,
		    headgen_front[i].fdp, 1);
	/* The lips meet on the midline: 2.2 above, 2.3 below. */
	headgen_add_param(g, 0, HEADGEN_MOUTH, HEADGEN_MOUTH + HEADGEN_SLIT,
	    "2.2", 1);
	headgen_add_param(g, 0, HEADGEN_MOUTH, HEADGEN_MOUTH - HEADGEN_SLIT,
	    "2.3", 1);
	for (i = 0; headgen_back[i].t != 0; i++)
		headgen_add_param(g, M_PI, headgen_back[i].t,
		    headgen_back[i].t, headgen_back[i].fdp, 2);
	/* The top of the skull is the pole; 11.5 is tied to it too. */
	headgen_add_param(g, 0, tpole, tpole, "11.4", 3);
	for (k = 0; k < 3; k++) {
		t = HEADGEN_T0 + HEADGEN_RT * capt[k];
		headgen_add_param(g, 0, t, t, NULL, 1);
		headgen_add_param(g, M_PI, t, t, NULL, 2);
	}
	for (i = 0; headgen_face[i].fdp != NULL || headgen_face[i].x != 0;
	    i++)
		headgen_add_xy(g, headgen_face[i].x, headgen_face[i].y,
		    headgen_face[i].y, headgen_face[i].fdp);
	headgen_add_xy(g, 12, HEADGEN_MOUTH, HEADGEN_MOUTH + HEADGEN_SLIT,
	    headgen_inner_up[0].fdp);
	headgen_add_xy(g, 12, HEADGEN_MOUTH, HEADGEN_MOUTH - HEADGEN_SLIT,
	    headgen_inner_lo[0].fdp);
	headgen_add_xy(g, 23, HEADGEN_MOUTH, HEADGEN_MOUTH, "2.4");
	for (i = 0; headgen_side[i].th != 0; i++)
		headgen_add_param(g, headgen_side[i].th, headgen_side[i].t,
		    headgen_side[i].t, headgen_side[i].fdp, 0);
	/* The bottom rim of the neck. */
	for (k = 1; k < 6; k++)
		headgen_add_param(g, M_PI * k / 6, HEADGEN_TBOT, HEADGEN_TBOT,
		    NULL, 0);
}

/* Fill the rest of the half with a jittered lattice, finer on the face. */
static void
headgen_fill(struct headgen *g)
{
	const double	tpole = HEADGEN_T0 + HEADGEN_RT * M_PI / 2;
	unsigned	seed = 12345;
	double		h, s, t, smax, dmin, dx, dy, jx, jy, P[2];
	int		row, i, ok;

	for (row = 0, t = HEADGEN_TBOT + 14; t < tpole - 8; row++) {
		h = (t > -130 && t < 80) ? 26 : 44;
		smax = HEADGEN_RS * cos(headgen_psi(t)) * M_PI;
		for (s = (row % 2) * h / 2 + h / 2; s < smax - h * 0.4;
		    s += h) {
			seed = seed * 1103515245u + 12345u;
			jx = ((seed >> 16) % 1000) / 1000.0 - 0.5;
			seed = seed * 1103515245u + 12345u;
			jy = ((seed >> 16) % 1000) / 1000.0 - 0.5;
			/* The face region is coarser off its front. */
			h = (t > -130 && t < 80 && s < 85) ? 26 : 44;
			P[0] = s + jx * h * 0.25;
			P[1] = t + jy * h * 0.25;
			if (P[0] < h * 0.4)
				continue;
			dmin = h * 0.75;
			ok = 1;
			for (i = 0; i < g->nsp && ok; i++) {
				dx = g->sp[i].P[0] - P[0];
				dy = g->sp[i].P[1] - P[1];
				if (dx * dx + dy * dy < dmin * dmin)
					ok = 0;
			}
			if (!ok)
				continue;
			headgen_add_param(g, P[0] / (HEADGEN_RS *
			    cos(headgen_psi(P[1]))), P[1], P[1], NULL, 0);
		}
		t += h * 0.866;
	}
}

/* ---- Delaunay triangulation (Bowyer-Watson) ------------------------ */

struct headgen_dt {
	int	v[3];
	double	cx, cy, r2;
};

static void
headgen_circum(const double (*P)[2], struct headgen_dt *t)
{
	const double	*a = P[t->v[0]], *b = P[t->v[1]], *c = P[t->v[2]];
	double		 d, ax = a[0], ay = a[1], bx = b[0], by = b[1];
	double		 cx = c[0], cy = c[1];

	d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
	t->cx = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) *
	    (cy - ay) + (cx * cx + cy * cy) * (ay - by)) / d;
	t->cy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) *
	    (ax - cx) + (cx * cx + cy * cy) * (bx - ax)) / d;
	t->r2 = (ax - t->cx) * (ax - t->cx) + (ay - t->cy) * (ay - t->cy);
}

static double
headgen_orient(const double *a, const double *b, const double *c)
{
	return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static void
headgen_delaunay(struct headgen *g)
{
	static double		 P[HEADGEN_MAXP + 3][2];
	static struct headgen_dt tri[4 * HEADGEN_MAXP], nt[4 * HEADGEN_MAXP];
	static int		 edge[3 * HEADGEN_MAXP][2];
	static int		 bad[4 * HEADGEN_MAXP];
	int			 n = g->nsp, ntri = 0, i, j, k, e, ne, nn, nb;
	double			 dx, dy;

	for (i = 0; i < n; i++) {
		P[i][0] = g->sp[i].P[0];
		P[i][1] = g->sp[i].P[1];
	}
	/* A super triangle far around the domain. */
	P[n][0] = -3000;
	P[n][1] = -3000;
	P[n + 1][0] = 3000;
	P[n + 1][1] = -3000;
	P[n + 2][0] = 0;
	P[n + 2][1] = 3000;
	tri[0].v[0] = n;
	tri[0].v[1] = n + 1;
	tri[0].v[2] = n + 2;
	headgen_circum(P, &tri[0]);
	ntri = 1;
	for (i = 0; i < n; i++) {
		nb = 0;
		for (j = 0; j < ntri; j++) {
			dx = P[i][0] - tri[j].cx;
			dy = P[i][1] - tri[j].cy;
			bad[j] = dx * dx + dy * dy < tri[j].r2 * (1 - 1e-12);
			nb += bad[j];
		}
		/* The cavity's boundary: edges of one bad triangle only. */
		ne = 0;
		for (j = 0; j < ntri; j++) {
			if (!bad[j])
				continue;
			for (e = 0; e < 3; e++) {
				int	a = tri[j].v[e];
				int	b = tri[j].v[(e + 1) % 3];
				int	shared = 0;

				for (k = 0; k < ntri && !shared; k++) {
					int	f;

					if (k == j || !bad[k])
						continue;
					for (f = 0; f < 3; f++)
						if (tri[k].v[f] == b &&
						    tri[k].v[(f + 1) % 3] == a)
							shared = 1;
				}
				if (!shared) {
					edge[ne][0] = a;
					edge[ne][1] = b;
					ne++;
				}
			}
		}
		nn = 0;
		for (j = 0; j < ntri; j++)
			if (!bad[j])
				nt[nn++] = tri[j];
		for (e = 0; e < ne; e++) {
			nt[nn].v[0] = edge[e][0];
			nt[nn].v[1] = edge[e][1];
			nt[nn].v[2] = i;
			headgen_circum(P, &nt[nn]);
			nn++;
		}
		memcpy(tri, nt, (size_t)nn * sizeof(tri[0]));
		ntri = nn;
		(void)nb;
	}
	g->ntri = 0;
	for (j = 0; j < ntri; j++) {
		if (tri[j].v[0] >= n || tri[j].v[1] >= n || tri[j].v[2] >= n)
			continue;
		if (headgen_orient(P[tri[j].v[0]], P[tri[j].v[1]],
		    P[tri[j].v[2]]) <= 1e-9)
			continue;	/* a sliver along a straight border */
		memcpy(g->tri[g->ntri++], tri[j].v, sizeof(tri[j].v));
	}
}

static int
headgen_has_edge(const struct headgen *g, int a, int b)
{
	int	i, e;

	for (i = 0; i < g->ntri; i++)
		for (e = 0; e < 3; e++)
			if ((g->tri[i][e] == a &&
			    g->tri[i][(e + 1) % 3] == b) ||
			    (g->tri[i][e] == b &&
			    g->tri[i][(e + 1) % 3] == a))
				return 1;
	return 0;
}

/* Do segments ab and cd cross in their interiors? */
static int
headgen_cross(const double *a, const double *b, const double *c,
    const double *d)
{
	double	d1 = headgen_orient(a, b, c), d2 = headgen_orient(a, b, d);
	double	d3 = headgen_orient(c, d, a), d4 = headgen_orient(c, d, b);

	return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) &&
	    ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/* Recover edge ab by flipping the edges that cross it. */
static int
headgen_force_edge(struct headgen *g, int a, int b)
{
	const double	*A = g->sp[a].P, *B = g->sp[b].P;
	int		 iter, i, j, e, f, c, d, x, y;

	for (iter = 0; iter < 200 && !headgen_has_edge(g, a, b); iter++) {
		for (i = 0; i < g->ntri; i++)
			for (e = 0; e < 3; e++) {
				c = g->tri[i][e];
				d = g->tri[i][(e + 1) % 3];
				if (c == a || c == b || d == a || d == b ||
				    !headgen_cross(A, B, g->sp[c].P,
				    g->sp[d].P))
					continue;
				x = g->tri[i][(e + 2) % 3];
				for (j = 0; j < g->ntri; j++)
					for (f = 0; f < 3; f++) {
						if (g->tri[j][f] != d ||
						    g->tri[j][(f + 1) % 3] != c)
							continue;
						y = g->tri[j][(f + 2) % 3];
						/* Flip cd to xy if convex. */
						if (headgen_orient(g->sp[x].P,
						    g->sp[y].P, g->sp[d].P) <=
						    0 || headgen_orient(
						    g->sp[y].P, g->sp[x].P,
						    g->sp[c].P) <= 0)
							continue;
						g->tri[i][0] = x;
						g->tri[i][1] = c;
						g->tri[i][2] = y;
						g->tri[j][0] = y;
						g->tri[j][1] = d;
						g->tri[j][2] = x;
						goto next;
					}
			}
		return -1;
next:
		;
	}
	return headgen_has_edge(g, a, b) ? 0 : -1;
}

static int
headgen_find_sp(const struct headgen *g, const char *fdp, double x,
    double t)
{
	int	i, want = fdp ? headgen_fdp(fdp) : -1;

	for (i = 0; i < g->nsp; i++) {
		if (want >= 0 ? g->sp[i].fdp == want :
		    (g->sp[i].fdp == -1 && fabs(g->sp[i].pos[0] - x) < 1e-6 &&
		    fabs(g->sp[i].P[1] - t) < 1e-6))
			return i;
	}
	fprintf(stderr, "headgen: no point %s %g %g\n", fdp ? fdp : "-", x, t);
	exit(1);
}

static int
headgen_inside(const struct headgen *g, const int *poly, int n,
    const double *q)
{
	int	i, j, in = 0;

	for (i = 0, j = n - 1; i < n; j = i++) {
		const double	*a = g->sp[poly[i]].P, *b = g->sp[poly[j]].P;

		if (((a[1] > q[1]) != (b[1] > q[1])) &&
		    q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0])
			in = !in;
	}
	return in;
}

/* Open the eye and the mouth: contours become edges, insides holes. */
static void
headgen_holes(struct headgen *g)
{
	int	eye[8], mouth[5], i, j, k;
	double	c[2];

	eye[0] = headgen_find_sp(g, "3.11", 0, 0);
	eye[1] = headgen_find_sp(g, NULL, 22.5, 3.4);
	eye[2] = headgen_find_sp(g, "3.1", 0, 0);
	eye[3] = headgen_find_sp(g, NULL, 41, 4.3);
	eye[4] = headgen_find_sp(g, "3.7", 0, 0);
	eye[5] = headgen_find_sp(g, NULL, 41, -3.6);
	eye[6] = headgen_find_sp(g, "3.3", 0, 0);
	eye[7] = headgen_find_sp(g, NULL, 22.5, -3.6);
	mouth[0] = headgen_find_sp(g, "2.2", 0, 0);
	mouth[1] = headgen_find_sp(g, "2.6", 0, 0);
	mouth[2] = headgen_find_sp(g, "2.4", 0, 0);
	mouth[3] = headgen_find_sp(g, "2.8", 0, 0);
	mouth[4] = headgen_find_sp(g, "2.3", 0, 0);
	for (i = 0; i < 8; i++)
		if (headgen_force_edge(g, eye[i], eye[(i + 1) % 8]) == -1) {
			fprintf(stderr, "headgen: eye contour edge %d\n", i);
			exit(1);
		}
	for (i = 0; i < 4; i++)
		if (headgen_force_edge(g, mouth[i], mouth[i + 1]) == -1) {
			fprintf(stderr, "headgen: lip contour edge %d\n", i);
			exit(1);
		}
	for (i = k = 0; i < g->ntri; i++) {
		for (j = 0; j < 2; j++)
			c[j] = (g->sp[g->tri[i][0]].P[j] +
			    g->sp[g->tri[i][1]].P[j] +
			    g->sp[g->tri[i][2]].P[j]) / 3;
		if (headgen_inside(g, eye, 8, c) ||
		    headgen_inside(g, mouth, 5, c))
			continue;
		memcpy(g->tri[k++], g->tri[i], sizeof(g->tri[i]));
	}
	g->ntri = k;
}

/* ---- Vertices ------------------------------------------------------ */

static int
headgen_vert(struct headgen *g, const double *p, int part, double tt)
{
	struct headgen_vert	*v;

	if (g->nv == HEADGEN_MAXV) {
		fprintf(stderr, "headgen: too many vertices\n");
		exit(1);
	}
	v = &g->v[g->nv];
	memset(v, 0, sizeof(*v));
	memcpy(v->p, p, sizeof(v->p));
	v->anchor[0] = p[0];
	v->anchor[1] = p[1];
	v->part = part;
	v->tt = tt;
	v->mirror = g->nv;
	return g->nv++;
}

static int
headgen_mirror_vert(struct headgen *g, int a)
{
	double	p[3];
	int	b;

	p[0] = -g->v[a].p[0];
	p[1] = g->v[a].p[1];
	p[2] = g->v[a].p[2];
	b = headgen_vert(g, p, g->v[a].part, g->v[a].tt);
	if (g->v[b].part == HEADGEN_EYE_L)
		g->v[b].part = HEADGEN_EYE_R;
	g->v[b].anchor[0] = -g->v[a].anchor[0];
	g->v[b].anchor[1] = g->v[a].anchor[1];
	g->v[a].mirror = b;
	g->v[b].mirror = a;
	return b;
}

static void
headgen_face_raw(struct headgen *g, int a, int b, int c, int mat)
{
	if (g->nf == HEADGEN_MAXT) {
		fprintf(stderr, "headgen: too many triangles\n");
		exit(1);
	}
	g->f[g->nf][0] = a;
	g->f[g->nf][1] = b;
	g->f[g->nf][2] = c;
	g->f[g->nf][3] = mat;
	g->nf++;
}

static void
headgen_normal(const struct headgen *g, int a, int b, int c, double *n)
{
	const double	*A = g->v[a].p, *B = g->v[b].p, *C = g->v[c].p;
	int		 i, j, k;

	/* n = (B - A) x (C - A), component k from the other two, i and j. */
	for (k = 0; k < 3; k++) {
		i = (k + 1) % 3;
		j = (k + 2) % 3;
		n[k] = (B[i] - A[i]) * (C[j] - A[j]) -
		    (B[j] - A[j]) * (C[i] - A[i]);
	}
}

/* A triangle facing away from point q (or toward it when toward). */
static void
headgen_face_from(struct headgen *g, int a, int b, int c, int mat,
    const double *q, int toward)
{
	double	n[3], d = 0;
	int	k;

	headgen_normal(g, a, b, c, n);
	for (k = 0; k < 3; k++)
		d += n[k] * ((g->v[a].p[k] + g->v[b].p[k] + g->v[c].p[k]) / 3 -
		    q[k]);
	if ((d < 0) != (toward != 0))
		headgen_face_raw(g, a, c, b, mat);
	else
		headgen_face_raw(g, a, b, c, mat);
}

/* The azimuth of the silhouette seen from the front at height t. */
static void
headgen_rim(double t, double *anchor)
{
	double	pos[3], best = -1, bth = 0, th, a, b, m;
	int	i;

	for (i = 0; i <= 96; i++) {
		th = M_PI * i / 96;
		headgen_skin(th, t, pos);
		if (pos[0] > best) {
			best = pos[0];
			bth = th;
		}
	}
	/* Sample the photo a little inside the outline, not on it. */
	a = 0;
	b = bth;
	for (i = 0; i < 40; i++) {
		m = (a + b) / 2;
		headgen_skin(m, t, pos);
		if (pos[0] < best * 0.9)
			a = m;
		else
			b = m;
	}
	headgen_skin((a + b) / 2, t, pos);
	anchor[0] = pos[0];
	anchor[1] = pos[1];
	anchor[2] = bth;
}

static void
headgen_skin_verts(struct headgen *g)
{
	struct headgen_sp	*p;
	double			 rim[3];
	int			 i;

	for (i = 0; i < g->nsp; i++) {
		p = &g->sp[i];
		p->v = headgen_vert(g, p->pos, HEADGEN_SKIN, p->P[1]);
		if (p->mid != 3) {
			headgen_rim(p->t, rim);
			/* Behind the outline: the rim's texture. */
			if (p->th > rim[2] + 0.05) {
				g->v[p->v].anchor[0] = rim[0];
				g->v[p->v].anchor[1] = rim[1];
			}
		}
		if (p->mid == 1 || p->mid == 3)
			p->vr = p->v;
		else
			p->vr = headgen_mirror_vert(g, p->v);
		if (p->fdp >= 0) {
			g->fdpv[p->fdp] = p->v;
			if (fdp_mirror(p->fdp) != p->fdp)
				g->fdpv[fdp_mirror(p->fdp)] = p->vr;
		}
	}
	for (i = 0; i < g->ntri; i++) {
		struct headgen_sp	*a = &g->sp[g->tri[i][0]];
		struct headgen_sp	*b = &g->sp[g->tri[i][1]];
		struct headgen_sp	*c = &g->sp[g->tri[i][2]];

		headgen_face_raw(g, a->v, b->v, c->v, HEADGEN_MAT_SKIN);
		headgen_face_raw(g, c->vr, b->vr, a->vr, HEADGEN_MAT_SKIN);
	}
	g->fdpv[headgen_fdp("11.5")] = g->fdpv[headgen_fdp("11.4")];
}

/* The neck's open bottom, closed by a fan. */
static void
headgen_neck_cap(struct headgen *g)
{
	int	ring[64], n = 0, i, j, c, tmp;
	double	p[3] = { 0, HEADGEN_TBOT, HEADGEN_ZA };
	double	q[3] = { 0, HEADGEN_TBOT + 60, HEADGEN_ZA };

	for (i = 0; i < g->nsp; i++)
		if (g->sp[i].t == HEADGEN_TBOT && n < 62)
			ring[n++] = i;
	/* Sort by azimuth: insertion sort, n is small. */
	for (i = 1; i < n; i++)
		for (j = i; j > 0 && g->sp[ring[j]].th < g->sp[ring[j - 1]].th;
		    j--) {
			tmp = ring[j];
			ring[j] = ring[j - 1];
			ring[j - 1] = tmp;
		}
	c = headgen_vert(g, p, HEADGEN_SKIN, HEADGEN_TBOT);
	for (i = 0; i + 1 < n; i++) {
		headgen_face_from(g, c, g->sp[ring[i]].v, g->sp[ring[i + 1]].v,
		    HEADGEN_MAT_SKIN, q, 0);
		headgen_face_from(g, c, g->sp[ring[i]].vr,
		    g->sp[ring[i + 1]].vr, HEADGEN_MAT_SKIN, q, 0);
	}
}

/* An eyeball: the pupil, a ring around it, the iris, the rest. */
static void
headgen_eye(struct headgen *g)
{
	static const double	alpha[] = { 0.16, 0.72, 1.40 };
	double			 e[3] = { HEADGEN_EYE_X, 0, HEADGEN_EYE_Z };
	double			 p[3], phi;
	int			 ring[3][8], c, i, k, a, b;

	p[0] = e[0];
	p[1] = e[1];
	p[2] = e[2] + HEADGEN_EYE_RAD;
	c = headgen_vert(g, p, HEADGEN_EYE_L, 0);
	for (i = 0; i < 3; i++)
		for (k = 0; k < 8; k++) {
			phi = 2 * M_PI * k / 8;
			p[0] = e[0] + HEADGEN_EYE_RAD * sin(alpha[i]) *
			    cos(phi);
			p[1] = e[1] + HEADGEN_EYE_RAD * sin(alpha[i]) *
			    sin(phi);
			p[2] = e[2] + HEADGEN_EYE_RAD * cos(alpha[i]);
			ring[i][k] = headgen_vert(g, p, HEADGEN_EYE_L, 0);
		}
	g->fdpv[headgen_fdp("3.5")] = c;
	g->fdpv[headgen_fdp("3.6")] = headgen_mirror_vert(g, c);
	for (i = 0; i < 3; i++)
		for (k = 0; k < 8; k++)
			headgen_mirror_vert(g, ring[i][k]);
	for (k = 0; k < 8; k++) {
		a = ring[0][k];
		b = ring[0][(k + 1) % 8];
		headgen_face_from(g, c, a, b, HEADGEN_MAT_EYE, e, 0);
		headgen_face_from(g, g->v[c].mirror, g->v[a].mirror,
		    g->v[b].mirror, HEADGEN_MAT_EYE, e, 0);
	}
	for (i = 0; i < 2; i++)
		for (k = 0; k < 8; k++) {
			int	q[4];
			double	er[3] = { -e[0], e[1], e[2] };
			int	j;

			q[0] = ring[i][k];
			q[1] = ring[i + 1][k];
			q[2] = ring[i + 1][(k + 1) % 8];
			q[3] = ring[i][(k + 1) % 8];
			headgen_face_from(g, q[0], q[1], q[2], HEADGEN_MAT_EYE,
			    e, 0);
			headgen_face_from(g, q[0], q[2], q[3], HEADGEN_MAT_EYE,
			    e, 0);
			for (j = 0; j < 4; j++)
				q[j] = g->v[q[j]].mirror;
			headgen_face_from(g, q[0], q[1], q[2], HEADGEN_MAT_EYE,
			    er, 0);
			headgen_face_from(g, q[0], q[2], q[3], HEADGEN_MAT_EYE,
			    er, 0);
		}
}

/* A row of vertices x = -xs[n-1] .. xs[n-1], mirrored pairs. */
static void
headgen_row(struct headgen *g, const double *xs, int n, double y,
    double z0, double bend, int part, int *out, const char *fdp)
{
	double	p[3];
	int	i;

	for (i = 0; i < n; i++) {
		p[0] = xs[i];
		p[1] = y;
		p[2] = z0 - bend * xs[i] * xs[i];
		out[n - 1 + i] = headgen_vert(g, p, part, y);
		if (i == 0) {
			if (fdp != NULL)
				g->fdpv[headgen_fdp(fdp)] = out[n - 1];
		} else
			out[n - 1 - i] = headgen_mirror_vert(g, out[n - 1 + i]);
	}
}

static void
headgen_strip(struct headgen *g, const int *lo, const int *hi, int n,
    int mat, const double *q, int toward)
{
	int	i;

	for (i = 0; i + 1 < n; i++) {
		headgen_face_from(g, lo[i], lo[i + 1], hi[i + 1], mat, q,
		    toward);
		headgen_face_from(g, lo[i], hi[i + 1], hi[i], mat, q, toward);
	}
}

/* Teeth, tongue and the dark cavity behind the lips. */
static void
headgen_mouth(struct headgen *g)
{
	static const double	xs[] = { 0, 10, 19 };
	static const double	tx[] = { 0, 13 };
	double			 behind[3] = { 0, -70, -40 };
	double			 below[3] = { 0, -110, -10 };
	double			 front[3] = { 0, -76, 12 };
	double			 p[3], phi;
	int			 top[5], bot[5], t0[3], t1[3], t2[3];
	int			 rim[8], mid[8], back, k;

	headgen_row(g, xs, 3, -63, 6, 0.032, HEADGEN_TEETH_UP, top, "9.8");
	headgen_row(g, xs, 3, -72.5, 6, 0.032, HEADGEN_TEETH_UP, bot, "9.10");
	headgen_strip(g, bot, top, 5, HEADGEN_MAT_TEETH, behind, 0);
	headgen_row(g, xs, 3, -68.5, 4.5, 0.032, HEADGEN_TEETH_LO, top,
	    "9.11");
	headgen_row(g, xs, 3, -78, 4.5, 0.032, HEADGEN_TEETH_LO, bot, "9.9");
	headgen_strip(g, bot, top, 5, HEADGEN_MAT_TEETH, behind, 0);
	/* The tongue lies on the floor of the mouth behind the teeth. */
	headgen_row(g, tx, 2, -75.5, 1, 0.006, HEADGEN_TONGUE, t0, "6.1");
	headgen_row(g, tx, 2, -73.5, -9, 0.012, HEADGEN_TONGUE, t1, "6.2");
	headgen_row(g, tx, 2, -74.5, -20, 0.006, HEADGEN_TONGUE, t2, NULL);
	g->fdpv[headgen_fdp("6.3")] = t1[2];
	g->fdpv[headgen_fdp("6.4")] = t1[0];
	headgen_strip(g, t0, t1, 3, HEADGEN_MAT_TONGUE, below, 0);
	headgen_strip(g, t1, t2, 3, HEADGEN_MAT_TONGUE, below, 0);
	/* The cavity: a bowl open toward the lips, seen from inside. */
	for (k = 0; k < 8; k++) {
		phi = 2 * M_PI * k / 8;
		p[0] = 24 * cos(phi);
		p[1] = -75 + 21 * sin(phi);
		p[2] = -6;
		/* Its floor goes down with the jaw. */
		rim[k] = headgen_vert(g, p, k > 4 ? HEADGEN_CAVITY_LO :
		    HEADGEN_CAVITY, p[1]);
		p[0] = 24 * 0.7 * cos(phi);
		p[1] = -75 + 21 * 0.7 * sin(phi);
		p[2] = -20;
		mid[k] = headgen_vert(g, p, k > 4 ? HEADGEN_CAVITY_LO :
		    HEADGEN_CAVITY, p[1]);
	}
	p[0] = 0;
	p[1] = -75;
	p[2] = -27;
	back = headgen_vert(g, p, HEADGEN_CAVITY, p[1]);
	/* Mirror pairs for the morph tables: phi and pi - phi. */
	for (k = 0; k < 8; k++) {
		g->v[rim[k]].mirror = rim[(12 - k) % 8];
		g->v[mid[k]].mirror = mid[(12 - k) % 8];
	}
	for (k = 0; k < 8; k++) {
		headgen_face_from(g, rim[k], rim[(k + 1) % 8],
		    mid[(k + 1) % 8], HEADGEN_MAT_MOUTH, front, 1);
		headgen_face_from(g, rim[k], mid[(k + 1) % 8], mid[k],
		    HEADGEN_MAT_MOUTH, front, 1);
		headgen_face_from(g, mid[k], mid[(k + 1) % 8], back,
		    HEADGEN_MAT_MOUTH, front, 1);
	}
}

/* ---- Animation tables ---------------------------------------------- */

struct headgen_tab {
	int	n;				/* keys */
	double	key[FACE_MODEL_MAX_KEYS];
	double	d[FACE_MODEL_MAX_KEYS][HEADGEN_MAXV][3];	/* FAPU */
};

static double
headgen_lin(double a, double b, double x)
{
	double	u;

	if (a == b)
		return x >= b;
	u = (x - a) / (b - a);
	return u < 0 ? 0 : u > 1 ? 1 : u;
}

static double
headgen_hat(double x, double a, double b, double c)
{
	return x <= b ? headgen_lin(a, b, x) : 1 - headgen_lin(b, c, x);
}

static double
headgen_bump(double dx, double dy, double rx, double ry)
{
	double	r2 = (dx / rx) * (dx / rx) + (dy / ry) * (dy / ry);

	return r2 >= 1 ? 0 : (1 - r2) * (1 - r2);
}

/*
 * A bump of radii rx, ry at (x, y) on the left cheek's skin: 0 for other
 * parts, right of the middle (x < 0) or behind z.
 */
static double
headgen_cheek(const struct headgen_vert *v, double z, double x, double y,
    double rx, double ry)
{
	if (v->part != HEADGEN_SKIN || v->p[2] < z || v->p[0] < 0)
		return 0;
	return headgen_bump(v->p[0] - x, v->p[1] - y, rx, ry);
}

/* Piecewise-linear y(x) through points sorted by x. */
static double
headgen_pl(const double (*pt)[2], int n, double x)
{
	int	i;

	if (x <= pt[0][0])
		return pt[0][1];
	for (i = 0; i + 1 < n; i++)
		if (x <= pt[i + 1][0])
			return pt[i][1] + (pt[i + 1][1] - pt[i][1]) *
			    (x - pt[i][0]) / (pt[i + 1][0] - pt[i][0]);
	return pt[n - 1][1];
}

static const double headgen_lip_up_out[][2] = {
	{ 0, -62.5 }, { 6, -61.5 }, { 14, -64 }, { 25, -70 }
};
static const double headgen_lip_lo_out[][2] = {
	{ 0, -80 }, { 13.5, -78 }, { 25, -70 }
};
static const double headgen_lid_up[][2] = {
	{ 18, -0.5 }, { 22.5, 3.4 }, { 32, 5 }, { 41, 4.3 }, { 46, 0.5 }
};
static const double headgen_lid_lo[][2] = {
	{ 18, -0.5 }, { 22.5, -3.6 }, { 32, -5 }, { 41, -3.6 },
	{ 46, 0.5 }
};
static const double headgen_brow_line[][2] = {
	{ 13, 18 }, { 32, 24.5 }, { 53, 16 }
};

/*
 * How much a lip vertex follows its lip: win on the inner contour,
 * wout on the outer, fading over `fade` mm of skin beyond.
 */
static double
headgen_lipw(const struct headgen_vert *v, int upper, double win,
    double wout, double fade)
{
	double	x = fabs(v->p[0]), dy, yo;

	if (v->part != HEADGEN_SKIN || v->p[2] < -45)
		return 0;
	if (upper ? v->tt < HEADGEN_MOUTH - 1e-9 : v->tt > HEADGEN_MOUTH + 1e-9)
		return 0;
	dy = fabs(v->p[1] - HEADGEN_MOUTH);
	yo = 0;
	if (x < 25)
		yo = fabs((upper ? headgen_pl(headgen_lip_up_out, 4, x) :
		    headgen_pl(headgen_lip_lo_out, 3, x)) - HEADGEN_MOUTH);
	if (dy <= yo && yo > 0)
		return win + (wout - win) * dy / yo;
	return wout * fmax(0, 1 - (dy - yo) / fade);
}

/*
 * How a vertex follows the lower jaw: *rot of the mandible's turn (the
 * jaw, the lower lip, the lower teeth, the tongue), or *neck of the
 * chin's drop for the skin under the jaw, which stretches rather than
 * folds behind the chin.
 */
static void
headgen_jaww(const struct headgen_vert *v, double *rot, double *neck)
{
	double	x = fabs(v->p[0]), y = v->p[1], z = v->p[2], line, w, d;

	*rot = *neck = 0;
	if (v->part == HEADGEN_TEETH_LO || v->part == HEADGEN_TONGUE ||
	    v->part == HEADGEN_CAVITY_LO) {
		*rot = 1;
		return;
	}
	if (v->part != HEADGEN_SKIN || z < -80)
		return;
	if (x <= 24.5 && fabs(y - HEADGEN_MOUTH) < 12) {
		if (v->tt < HEADGEN_MOUTH - 1e-9)
			w = 1;
		else if (v->tt > HEADGEN_MOUTH + 1e-9)
			w = 0;
		else
			w = 0.5;
	} else {
		/* The mandible: below a line from the lip corner to the ear. */
		line = x <= 25 ? HEADGEN_MOUTH :
		    fmin(HEADGEN_MOUTH + (x - 25) * 25 / 40, -40);
		d = y - line;
		w = 1 - headgen_lin(-7, 7, d);
		w = w * w * (3 - 2 * w);
	}
	w *= headgen_lin(-80, -60, z);
	/* Below the jaw's lower border (chin to gonion) is the neck. */
	d = y - (-120 + 42 * fmin(x, 56) / 56);
	if (d >= -2) {
		*rot = w;
		return;
	}
	w = 1 - headgen_lin(2, 55, -d);
	*neck = w * w * (3 - 2 * w) * headgen_lin(-80, -50, z);
}

static void
headgen_rotx(const double *p, const double *c, double a, double *out)
{
	double	y = p[1] - c[1], z = p[2] - c[2];

	out[0] = p[0];
	out[1] = c[1] + y * cos(a) - z * sin(a);
	out[2] = c[2] + y * sin(a) + z * cos(a);
}

/* A linear table from lo to hi: slope w[v] * dir[v] FAPU per unit. */
static void
headgen_linear(struct headgen_tab *tab, const struct headgen *g, double lo,
    double hi, const double *w, const double (*dir)[3])
{
	int	i, k, c;

	tab->n = 0;
	if (lo < 0)
		tab->key[tab->n++] = lo;
	tab->key[tab->n++] = 0;
	if (hi > 0)
		tab->key[tab->n++] = hi;
	for (k = 0; k < tab->n; k++)
		for (i = 0; i < g->nv; i++)
			for (c = 0; c < 3; c++)
				tab->d[k][i][c] = tab->key[k] * w[i] *
				    dir[i][c];
}

static void
headgen_emit(struct face_model *m, const struct headgen *g, int n,
    const struct headgen_tab *tab)
{
	struct face_model_target	*t = &m->target[n];
	int				 i, k, c, j, cnt = 0;

	for (i = 0; i < g->nv; i++) {
		int	nz = 0;

		for (k = 0; k < tab->n; k++)
			for (c = 0; c < 3; c++)
				nz |= fabs(tab->d[k][i][c]) > 1e-7;
		cnt += nz;
	}
	t->kind = FACE_MODEL_MORPH;
	t->n = (size_t)cnt;
	t->nkeys = (size_t)tab->n;
	for (k = 0; k < tab->n; k++)
		t->key[k] = (float)tab->key[k];
	t->vert = calloc((size_t)cnt + 1, sizeof(uint32_t));
	t->disp = calloc((size_t)(cnt + 1) * (size_t)tab->n * 3,
	    sizeof(double));
	t->scaled = calloc((size_t)(cnt + 1) * (size_t)tab->n * 3,
	    sizeof(float));
	if (t->vert == NULL || t->disp == NULL || t->scaled == NULL) {
		fprintf(stderr, "headgen: out of memory\n");
		exit(1);
	}
	for (i = j = 0; i < g->nv; i++) {
		int	nz = 0;

		for (k = 0; k < tab->n; k++)
			for (c = 0; c < 3; c++)
				nz |= fabs(tab->d[k][i][c]) > 1e-7;
		if (!nz)
			continue;
		t->vert[j] = (uint32_t)i;
		for (k = 0; k < tab->n; k++)
			for (c = 0; c < 3; c++)
				t->disp[((size_t)k * (size_t)cnt + (size_t)j) *
				    3 + (size_t)c] = tab->d[k][i][c];
		j++;
	}
}

/* The right-side table of a left-side one. */
static void
headgen_mirror_tab(const struct headgen *g, const struct headgen_tab *a,
    struct headgen_tab *b)
{
	int	i, k, mi;

	b->n = a->n;
	memcpy(b->key, a->key, sizeof(a->key));
	for (k = 0; k < a->n; k++)
		for (i = 0; i < g->nv; i++) {
			mi = g->v[i].mirror;
			b->d[k][mi][0] = -a->d[k][i][0];
			b->d[k][mi][1] = a->d[k][i][1];
			b->d[k][mi][2] = a->d[k][i][2];
		}
}

static struct headgen_tab	headgen_tab_a, headgen_tab_b;
static double			headgen_w[HEADGEN_MAXV];
static double			headgen_dir[HEADGEN_MAXV][3];

static void
headgen_emit_pair(struct face_model *m, const struct headgen *g, int left,
    int right, const struct headgen_tab *tab)
{
	headgen_emit(m, g, left, tab);
	if (right > 0) {
		headgen_mirror_tab(g, tab, &headgen_tab_b);
		headgen_emit(m, g, right, &headgen_tab_b);
	}
}

static void
headgen_set_dir(const struct headgen *g, double dx, double dy, double dz)
{
	int	i;

	for (i = 0; i < g->nv; i++) {
		headgen_dir[i][0] = dx;
		headgen_dir[i][1] = dy;
		headgen_dir[i][2] = dz;
	}
}

/* Scale w so the FAP's own feature point moves exactly one unit. */
static void
headgen_norm(const struct headgen *g, const char *fdp)
{
	double	s = headgen_w[g->fdpv[headgen_fdp(fdp)]];
	int	i;

	if (!(s > 0)) {
		fprintf(stderr, "headgen: %s does not move\n", fdp);
		exit(1);
	}
	for (i = 0; i < g->nv; i++)
		headgen_w[i] = fmin(headgen_w[i] / s, 1);
}

static void
headgen_lin_fap(struct face_model *m, const struct headgen *g, int left,
    int right, const char *fdp, double lo, double hi)
{
	if (fdp != NULL)
		headgen_norm(g, fdp);
	headgen_linear(&headgen_tab_a, g, lo, hi, headgen_w, headgen_dir);
	headgen_emit_pair(m, g, left, right, &headgen_tab_a);
}

/*
 * FAP 3, open_jaw: the mandible turns about its hinge while the condyles
 * slide forward and down the articular eminence (45 mm per radian), so
 * the chin drops more than a pure turn allows; keyed every 256 MNS up
 * to 2048 (40 mm on this head).
 */
static void
headgen_jaw_move(const double *p, double a, double w, double *q)
{
	static const double	hinge[3] = { 0, -25, -80 };
	static const double	slide[3] = { 0, -0.4, 0.9165 };
	int			c;

	headgen_rotx(p, hinge, a * w, q);
	for (c = 0; c < 3; c++)
		q[c] += slide[c] * 45 * a * w;
}

static void
headgen_jaw_fap(struct face_model *m, const struct headgen *g)
{
	const double	*chin = g->v[g->fdpv[headgen_fdp("2.1")]].p;
	double		 q[3], a, b, mid, drop, wr, wn, d[3];
	int		 k, i, c;

	headgen_tab_a.n = 9;
	for (k = 0; k < 9; k++) {
		headgen_tab_a.key[k] = 256.0 * k;
		drop = headgen_tab_a.key[k] * g->mns / 1024;
		a = 0;
		b = 0.8;
		for (i = 0; i < 60; i++) {
			mid = (a + b) / 2;
			headgen_jaw_move(chin, mid, 1, q);
			if (chin[1] - q[1] < drop)
				a = mid;
			else
				b = mid;
		}
		headgen_jaw_move(chin, (a + b) / 2, 1, q);
		if (fabs(chin[1] - q[1] - drop) > 0.01) {
			fprintf(stderr, "headgen: the chin (%g %g) cannot drop "
			    "%g mm\n", chin[1], chin[2], drop);
			exit(1);
		}
		for (i = 0; i < g->nv; i++) {
			headgen_jaww(&g->v[i], &wr, &wn);
			d[0] = d[1] = d[2] = 0;
			if (wr > 0) {
				headgen_jaw_move(g->v[i].p, (a + b) / 2, wr, q);
				for (c = 0; c < 3; c++)
					d[c] = q[c] - g->v[i].p[c];
			} else if (wn > 0)
				d[1] = -drop * wn * (1 - 0.85 *
				    fmin(fabs(g->v[i].p[0]), 56) / 56);
			for (c = 0; c < 3; c++)
				headgen_tab_a.d[k][i][c] = d[c] /
				    (g->mns / 1024);
		}
	}
	headgen_emit(m, g, 3, &headgen_tab_a);
}

/*
 * Eyelids (FAPs 19 and 21, mirrored to 20 and 22): the lid turns about
 * the eyeball's horizontal axis, so it slides over the cornea; at 1024
 * IRISD its margin has met the other lid's.
 */
static void
headgen_lid_fap(struct face_model *m, const struct headgen *g, int upper)
{
	const double	 eye[3] = { HEADGEN_EYE_X, 0, HEADGEN_EYE_Z };
	const double	 keys[] = { -400, 0, 256, 512, 768, 1024 };
	double		 lam[HEADGEN_MAXV], q[3], x, y, del, hx, travel;
	double		 a, b, mid, want;
	int		 i, k, c, it;

	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		lam[i] = 0;
		x = v->p[0];
		y = v->p[1];
		if (v->part != HEADGEN_SKIN || x < 14 || x > 51 ||
		    fabs(y) > 16 || v->p[2] < -30)
			continue;
		hx = fmin(headgen_lin(18, 21, x), headgen_lin(46, 43, x));
		del = upper ? y - headgen_pl(headgen_lid_up, 5, x) :
		    headgen_pl(headgen_lid_lo, 5, x) - y;
		if (del < -0.01)
			continue;
		if (del <= 5.5)
			lam[i] = hx * (1 - 0.45 * del / 5.5);
		else
			lam[i] = 0.55 * hx * (1 - headgen_lin(5.5, 12, del));
	}
	headgen_tab_a.n = 6;
	memcpy(headgen_tab_a.key, keys, sizeof(keys));
	for (k = 0; k < 6; k++)
		for (i = 0; i < g->nv; i++)
			for (c = 0; c < 3; c++)
				headgen_tab_a.d[k][i][c] = 0;
	for (i = 0; i < g->nv; i++) {
		if (lam[i] == 0)
			continue;
		x = g->v[i].p[0];
		travel = headgen_pl(headgen_lid_up, 5, x) -
		    headgen_pl(headgen_lid_lo, 5, x);
		for (k = 2; k < 6; k++) {
			want = keys[k] / 1024 * lam[i] * travel;
			a = 0;
			b = 1.2;
			for (it = 0; it < 60; it++) {
				mid = (a + b) / 2;
				headgen_rotx(g->v[i].p, eye, upper ? mid : -mid,
				    q);
				if (fabs(q[1] - g->v[i].p[1]) < want)
					a = mid;
				else
					b = mid;
			}
			headgen_rotx(g->v[i].p, eye, upper ? (a + b) / 2 :
			    -(a + b) / 2, q);
			for (c = 0; c < 3; c++)
				headgen_tab_a.d[k][i][c] =
				    (q[c] - g->v[i].p[c]) / (g->irisd / 1024);
		}
		/* Opening wider: the first segment's slope, continued. */
		for (c = 0; c < 3; c++)
			headgen_tab_a.d[0][i][c] = headgen_tab_a.d[2][i][c] *
			    keys[0] / keys[2];
	}
	headgen_emit_pair(m, g, upper ? 19 : 21, upper ? 20 : 22,
	    &headgen_tab_a);
}

static void
headgen_lips(struct face_model *m, const struct headgen *g)
{
	double	x;
	int	i, up;

	/* Inner lip FAPs 4 5 8 9 10 11 and outer 51 52 55 56 57 58. */
	for (up = 0; up < 2; up++) {
		for (i = 0; i < g->nv; i++) {
			x = fabs(g->v[i].p[0]);
			headgen_w[i] = (1 - headgen_lin(0, 12, x)) *
			    headgen_lipw(&g->v[i], up, 1, 0.6, 10);
		}
		headgen_set_dir(g, 0, up ? -1 : 1, 0);
		headgen_lin_fap(m, g, up ? 4 : 5, 0, up ? "2.2" : "2.3",
		    -1024, 1024);
		for (i = 0; i < g->nv; i++) {
			x = g->v[i].p[0];
			headgen_w[i] = headgen_hat(x, 0, 12, 23) *
			    headgen_lipw(&g->v[i], up, 1, 0.6, 10);
		}
		headgen_lin_fap(m, g, up ? 8 : 10, up ? 9 : 11,
		    up ? "2.6" : "2.8", -1024, 1024);
		for (i = 0; i < g->nv; i++) {
			x = fabs(g->v[i].p[0]);
			headgen_w[i] = (1 - headgen_lin(0, up ? 14 : 13.5, x)) *
			    headgen_lipw(&g->v[i], up, 0.8, 1, 12);
		}
		headgen_lin_fap(m, g, up ? 51 : 52, 0, up ? "8.1" : "8.2",
		    -1024, 1024);
		for (i = 0; i < g->nv; i++) {
			x = g->v[i].p[0];
			headgen_w[i] = headgen_hat(x, 0, up ? 14 : 13.5, 25) *
			    headgen_lipw(&g->v[i], up, 0.8, 1, 12);
		}
		headgen_lin_fap(m, g, up ? 55 : 57, up ? 56 : 58,
		    up ? "8.5" : "8.7", -1024, 1024);
		/* push_t_lip 17 and push_b_lip 16: the whole lip forward. */
		for (i = 0; i < g->nv; i++) {
			x = fabs(g->v[i].p[0]);
			headgen_w[i] = (1 - headgen_lin(0, 27, x) *
			    headgen_lin(0, 27, x)) *
			    headgen_lipw(&g->v[i], up, 1, 0.8, 10);
		}
		headgen_set_dir(g, 0, 0, 1);
		headgen_lin_fap(m, g, up ? 17 : 16, 0, up ? "2.2" : "2.3",
		    -1024, 1024);
	}
	/* Corners: raise (12, 59) and stretch (6, 53) take both lips. */
	for (up = 0; up < 2; up++) {
		for (i = 0; i < g->nv; i++) {
			x = g->v[i].p[0];
			headgen_w[i] = headgen_hat(x, up ? 12 : 14,
			    up ? 23 : 25, 40) *
			    fmax(headgen_lipw(&g->v[i], 1, 1, 0.8, 12),
			    headgen_lipw(&g->v[i], 0, 1, 0.8, 12));
		}
		headgen_set_dir(g, 0, 1, 0);
		headgen_lin_fap(m, g, up ? 12 : 59, up ? 13 : 60,
		    up ? "2.4" : "8.3", -1024, 1024);
		for (i = 0; i < g->nv; i++) {
			double	cx = up ? 23 : 25;

			x = g->v[i].p[0];
			headgen_w[i] = (x <= cx ? headgen_lin(0, cx, x) :
			    1 - headgen_lin(cx, 48, x)) *
			    fmax(headgen_lipw(&g->v[i], 1, 1, 0.85, 14),
			    headgen_lipw(&g->v[i], 0, 1, 0.85, 14));
		}
		headgen_set_dir(g, 1, 0, -0.25);
		headgen_lin_fap(m, g, up ? 6 : 53, up ? 7 : 54,
		    up ? "2.4" : "8.3", -512, 512);
	}
}

static void
headgen_jaw_extra(struct face_model *m, const struct headgen *g)
{
	double	wr, wn;
	int	i;

	for (i = 0; i < g->nv; i++) {
		headgen_jaww(&g->v[i], &wr, &wn);
		headgen_w[i] = wr + wn;
	}
	headgen_set_dir(g, 0, 0, 1);
	headgen_lin_fap(m, g, 14, 0, NULL, 0, 600);
	headgen_set_dir(g, -1, 0, 0);
	headgen_lin_fap(m, g, 15, 0, NULL, -300, 300);
	for (i = 0; i < g->nv; i++)
		headgen_w[i] = (g->v[i].part == HEADGEN_SKIN &&
		    g->v[i].tt < HEADGEN_MOUTH - 4 && g->v[i].p[2] > -30) ?
		    headgen_bump(g->v[i].p[0], g->v[i].p[1] + 104, 24, 16) : 0;
	headgen_set_dir(g, 0, 1, 0);
	headgen_lin_fap(m, g, 18, 0, "2.10", -400, 400);
}

/* Brows (31 33 35 37), cheeks (39 41), nose (61 63 64). */
static void
headgen_upper(struct face_model *m, const struct headgen *g)
{
	double	x, y, d, vert;
	int	i, k;

	for (k = 0; k < 3; k++) {
		for (i = 0; i < g->nv; i++) {
			const struct headgen_vert	*v = &g->v[i];

			headgen_w[i] = 0;
			x = v->p[0];
			y = v->p[1];
			if (v->part != HEADGEN_SKIN || x < -3 || x > 72 ||
			    v->p[2] < -60 || y < 2 || y > 70)
				continue;
			d = y - headgen_pl(headgen_brow_line, 3, x);
			vert = d >= 0 ? 1 - headgen_lin(0, 40, d) :
			    1 - 0.65 * headgen_lin(0, 12, -d) -
			    0.35 * headgen_lin(12, 16, -d);
			if (y < 9)
				vert *= headgen_lin(4, 9, y);
			if (k == 0)
				headgen_w[i] = (x < 13 ?
				    0.5 + 0.5 * headgen_lin(0, 13, x) :
				    1 - headgen_lin(13, 32, x)) * vert;
			else if (k == 1)
				headgen_w[i] = headgen_hat(x, 13, 32, 53) *
				    vert;
			else
				headgen_w[i] = headgen_hat(x, 32, 53, 70) *
				    vert;
			if (x < 0)
				headgen_w[i] *= headgen_lin(-3, 0, x);
		}
		headgen_set_dir(g, 0, 1, 0);
		headgen_lin_fap(m, g, 31 + 2 * k, 32 + 2 * k,
		    k == 0 ? "4.1" : k == 1 ? "4.3" : "4.5", -512, 512);
	}
	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		x = v->p[0];
		y = v->p[1];
		headgen_w[i] = 0;
		if (v->part != HEADGEN_SKIN || v->p[2] < -60 || y < 6 ||
		    x < 0)
			continue;
		d = y - headgen_pl(headgen_brow_line, 3, x);
		headgen_w[i] = headgen_lin(0, 13, x) * (1 - headgen_lin(13, 32,
		    x)) * (d >= 0 ? 1 - headgen_lin(0, 25, d) :
		    1 - headgen_lin(0, 10, -d));
	}
	headgen_set_dir(g, -1, 0, 0);
	headgen_lin_fap(m, g, 37, 38, "4.1", -256, 256);

	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		headgen_w[i] = headgen_cheek(v, -60, 40, -38, 26, 26);
		/* Keep the lips and the nose out. */
		headgen_w[i] *= headgen_lin(14, 24, hypot(v->p[0],
		    (v->p[1] - HEADGEN_MOUTH) * 1.6));
		headgen_w[i] *= headgen_lin(14, 22, v->p[0]);
	}
	headgen_set_dir(g, 1, 0, 0.6);
	headgen_lin_fap(m, g, 39, 40, "5.1", -256, 256);
	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		headgen_w[i] = headgen_cheek(v, -70, 56, -22, 32, 24);
		if (v->p[1] > -6)
			headgen_w[i] *= 0.35 * (1 - headgen_lin(-6, 4,
			    v->p[1]));
	}
	headgen_set_dir(g, 0, 1, 0);
	headgen_lin_fap(m, g, 41, 42, "5.3", 0, 512);

	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		headgen_w[i] = (v->part == HEADGEN_SKIN && v->p[2] > -20 &&
		    v->p[0] > 0) ? headgen_bump(v->p[0] - 17.5,
		    v->p[1] + 45, 11, 10) : 0;
	}
	headgen_set_dir(g, 1, 0, 0);
	headgen_lin_fap(m, g, 61, 62, "9.1", -256, 256);
	for (i = 0; i < g->nv; i++) {
		const struct headgen_vert	*v = &g->v[i];

		headgen_w[i] = (v->part == HEADGEN_SKIN && v->p[2] > -20 &&
		    v->tt > HEADGEN_MOUTH + 8) ? headgen_bump(v->p[0],
		    v->p[1] + 43, 22, 14) : 0;
	}
	headgen_set_dir(g, 0, 1, 0);
	headgen_lin_fap(m, g, 63, 0, "9.3", -256, 256);
	headgen_set_dir(g, -1, 0, 0);
	headgen_lin_fap(m, g, 64, 0, "9.3", -256, 256);
}

static void
headgen_rot_fap(struct face_model *m, const struct headgen *g, int n,
    int axis, int pivot, double range, const double *w)
{
	struct face_model_target	*t = &m->target[n];
	int				 i, j, cnt = 0;

	for (i = 0; i < g->nv; i++)
		cnt += w[i] > 0;
	t->kind = FACE_MODEL_ROTATE;
	t->axis = axis;
	t->sign = 1;
	t->pivot = pivot;
	t->lo = (float)-range;
	t->hi = (float)range;
	t->n = (size_t)cnt;
	t->vert = calloc((size_t)cnt + 1, sizeof(uint32_t));
	t->weight = calloc((size_t)cnt + 1, sizeof(float));
	if (t->vert == NULL || t->weight == NULL) {
		fprintf(stderr, "headgen: out of memory\n");
		exit(1);
	}
	for (i = j = 0; i < g->nv; i++)
		if (w[i] > 0) {
			t->vert[j] = (uint32_t)i;
			t->weight[j++] = (float)(round(w[i] * 1000) / 1000);
		}
}

static void
headgen_eyes(struct face_model *m, const struct headgen *g)
{
	double	r;
	int	i, side;

	for (side = 0; side < 2; side++) {
		for (i = 0; i < g->nv; i++)
			headgen_w[i] = g->v[i].part == (side ? HEADGEN_EYE_R :
			    HEADGEN_EYE_L);
		/* Annex C: yaw positive to the left, pitch positive down. */
		headgen_rot_fap(m, g, side ? 24 : 23, 1, side ? 2 : 1, 50000,
		    headgen_w);
		headgen_rot_fap(m, g, side ? 26 : 25, 0, side ? 2 : 1, 50000,
		    headgen_w);
	}
	for (i = 0; i < g->nv; i++)
		headgen_w[i] = g->v[i].part == HEADGEN_EYE_L;
	headgen_set_dir(g, 0, 0, 1);
	headgen_lin_fap(m, g, 27, 28, "3.5", -64, 64);
	/* The pupil ring moves out: the dark of the photo's pupil grows. */
	for (i = 0; i < g->nv; i++) {
		headgen_w[i] = 0;
		headgen_dir[i][0] = headgen_dir[i][1] = headgen_dir[i][2] = 0;
		if (g->v[i].part != HEADGEN_EYE_L)
			continue;
		r = hypot(g->v[i].p[0] - HEADGEN_EYE_X, g->v[i].p[1]);
		if (r > 0.5 && r < 4) {
			headgen_w[i] = 0.5;
			headgen_dir[i][0] = (g->v[i].p[0] - HEADGEN_EYE_X) / r;
			headgen_dir[i][1] = g->v[i].p[1] / r;
		}
	}
	headgen_lin_fap(m, g, 29, 30, NULL, -300, 300);
}

static void
headgen_head(struct face_model *m, const struct headgen *g)
{
	int	i, n;

	for (i = 0; i < g->nv; i++) {
		double	u = headgen_lin(HEADGEN_TBOT + 15, -125, g->v[i].p[1]);

		headgen_w[i] = g->v[i].part != HEADGEN_SKIN ? 1 :
		    u * u * (3 - 2 * u);
	}
	/* Annex C: pitch down, yaw left, roll right are all positive turns. */
	for (n = 48; n <= 50; n++)
		headgen_rot_fap(m, g, n, n - 48, 0, 157080, headgen_w);
}

struct headgen_mix {
	int		 k;
	const char	*def;
};

/* The 14 visemes of Table C-5 and 6 expressions of Table C-4. */
static const struct headgen_mix headgen_visemes[] = {
	{ 1, "3=0 51=120 52=120 55=100 56=100 57=100 58=100" },	/* p b m */
	{ 2, "3=150 4=-120 8=-100 9=-100 5=200 10=180 11=180 16=-250 "
	    "52=150 57=130 58=130" },				/* f v */
	{ 3, "3=250 4=-100 8=-80 9=-80" },			/* T D */
	{ 4, "3=250 4=-60 5=-40 53=30 54=30" },			/* t d */
	{ 5, "3=350 4=-80 5=-60" },				/* k g */
	{ 6, "3=250 16=250 17=250 53=-120 54=-120 4=-180 8=-150 9=-150 "
	    "5=-120 10=-100 11=-100" },				/* tS dZ S */
	{ 7, "3=150 53=100 54=100 6=60 7=60 4=-120 8=-100 9=-100 5=-60" },
	{ 8, "3=280 4=-60 5=-40" },				/* n l */
	{ 9, "3=250 53=-120 54=-120 16=180 17=180 4=-100 5=-80" }, /* r */
	{ 10, "3=900 4=-100 5=-50 53=40 54=40" },		/* A: */
	{ 11, "3=500 53=120 54=120 6=80 7=80 4=-120 5=-60" },	/* e */
	{ 12, "3=300 53=200 54=200 6=150 7=150 59=60 60=60 4=-100 5=-40" },
	{ 13, "3=700 53=-180 54=-180 6=-120 7=-120 16=200 17=200 4=-120 "
	    "5=-80" },						/* Q */
	{ 14, "3=350 53=-280 54=-280 6=-200 7=-200 16=300 17=300 4=-80 "
	    "5=-60" },						/* U */
	{ 0, NULL }
};

static const struct headgen_mix headgen_expressions[] = {
	/* Joy. */
	{ 1, "53=150 54=150 59=200 60=200 12=180 13=180 6=100 7=100 "
	    "41=200 42=200 21=150 22=150 33=40 34=40 3=80 4=-60" },
	{ 2, "31=200 32=200 35=-80 36=-80 33=40 34=40 19=250 20=250 "
	    "59=-150 60=-150 12=-120 13=-120 18=100" },		/* sadness */
	{ 3, "31=-250 32=-250 33=-150 34=-150 35=-50 36=-50 37=80 38=80 "
	    "21=200 22=200 61=80 62=80 51=60 52=60 53=-50 54=-50 59=-60 "
	    "60=-60" },						/* anger */
	/* Fear. */
	{ 4, "31=300 32=300 33=200 34=200 35=100 36=100 37=60 38=60 "
	    "19=-200 20=-200 3=200 53=150 54=150 4=-80 5=-60" },
	{ 5, "63=150 55=-200 56=-200 51=-100 4=-100 8=-150 9=-150 61=60 "
	    "62=60 31=-150 32=-150 33=-100 34=-100 41=120 42=120 59=-60 "
	    "60=-60 21=120 22=120" },				/* disgust */
	{ 6, "31=220 32=220 33=220 34=220 35=200 36=200 19=-250 20=-250 "
	    "21=-100 22=-100 3=600 53=-60 54=-60" },		/* surprise */
	{ 0, NULL }
};

static void
headgen_mixes(struct face_model *m)
{
	const char	*s;
	char		*e;
	long		 n, v;
	int		 i, ex;

	for (ex = 0; ex < 2; ex++) {
		const struct headgen_mix *t = ex ? headgen_expressions :
		    headgen_visemes;

		for (i = 0; t[i].def != NULL; i++)
			for (s = t[i].def; *s != '\0';) {
				n = strtol(s, &e, 10);
				v = strtol(e + 1, &e, 10);
				if (ex)
					m->expression[t[i].k][n] = (float)v;
				else
					m->viseme[t[i].k][n] = (float)v;
				s = e;
				while (*s == ' ')
					s++;
			}
	}
}

/* ---- Output -------------------------------------------------------- */

static void
headgen_check(const struct headgen *g)
{
	const struct fdp_point	*fp;
	int			 i, bad = 0;
	double			 n[3], c[3], d;

	for (i = 0; i < FDP_COUNT; i++) {
		fp = fdp_get(i);
		if (fp->required && g->fdpv[i] < 0) {
			fprintf(stderr, "headgen: %d.%d has no vertex\n",
			    fp->group, fp->index);
			bad = 1;
		}
	}
	/* Skin faces outward from the axis; the inner parts are inside. */
	for (i = 0; i < g->nf; i++) {
		const int	*f = g->f[i];
		int		 k;

		if (f[3] != HEADGEN_MAT_SKIN || g->v[f[0]].p[1] <= HEADGEN_TBOT)
			continue;
		headgen_normal(g, f[0], f[1], f[2], n);
		for (k = 0; k < 3; k++)
			c[k] = (g->v[f[0]].p[k] + g->v[f[1]].p[k] +
			    g->v[f[2]].p[k]) / 3;
		d = n[0] * c[0] + n[2] * (c[2] - HEADGEN_ZA) +
		    n[1] * (c[1] > HEADGEN_T0 ? c[1] - HEADGEN_T0 : 0);
		if (d <= 0) {
			fprintf(stderr, "headgen: skin triangle %d faces in\n",
			    i);
			bad = 1;
		}
	}
	for (i = 0; i < g->nv; i++)
		if (g->v[i].part == HEADGEN_TEETH_UP ||
		    g->v[i].part == HEADGEN_TEETH_LO ||
		    g->v[i].part == HEADGEN_TONGUE ||
		    g->v[i].part == HEADGEN_CAVITY ||
		    g->v[i].part == HEADGEN_CAVITY_LO)
			if (headgen_sdf(g->v[i].p) > -0.5) {
				fprintf(stderr, "headgen: mouth vertex %d "
				    "(%.1f %.1f %.1f) is not inside the head\n",
				    i, g->v[i].p[0], g->v[i].p[1],
				    g->v[i].p[2]);
				bad = 1;
			}
	if (bad)
		exit(1);
}

static void
headgen_fapu(struct headgen *g)
{
	const double	*p31 = g->v[g->fdpv[headgen_fdp("3.1")]].p;
	const double	*p33 = g->v[g->fdpv[headgen_fdp("3.3")]].p;
	const double	*p35 = g->v[g->fdpv[headgen_fdp("3.5")]].p;
	const double	*p36 = g->v[g->fdpv[headgen_fdp("3.6")]].p;
	const double	*p915 = g->v[g->fdpv[headgen_fdp("9.15")]].p;
	const double	*p22 = g->v[g->fdpv[headgen_fdp("2.2")]].p;
	const double	*p83 = g->v[g->fdpv[headgen_fdp("8.3")]].p;
	const double	*p84 = g->v[g->fdpv[headgen_fdp("8.4")]].p;

	/* Annex C, Table C-2, in millimetres. */
	g->irisd = p31[1] - p33[1];
	g->es = p35[0] - p36[0];
	g->ens = p35[1] - p915[1];
	g->mns = p915[1] - p22[1];
	g->mw = p83[0] - p84[0];
}

static void
headgen_model(const struct headgen *g, struct face_model *m)
{
	static const struct {
		const char	*name;
		int		 tex;
		float		 rgba[4];
	} mat[] = {
		{ "skin", 1, { 0.8f, 0.55f, 0.45f, 1 } },
		{ "eye", 1, { 0.85f, 0.85f, 0.85f, 1 } },
		{ "mouth", 0, { 0.06f, 0.015f, 0.015f, 1 } },
		{ "teeth", 0, { 0.8f, 0.76f, 0.66f, 1 } },
		{ "tongue", 0, { 0.5f, 0.12f, 0.12f, 1 } }
	};
	double	lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
	int	i, k;

	memset(m, 0, sizeof(*m));
	for (i = 0; i < FDP_COUNT; i++)
		m->fdp[i] = g->fdpv[i];
	snprintf(m->name, sizeof(m->name), "livemail-head");
	if (mesh_alloc(&m->mesh, (size_t)g->nv, (size_t)g->nf) == -1 ||
	    (m->anchor = calloc((size_t)g->nv * 2, sizeof(float))) == NULL) {
		fprintf(stderr, "headgen: out of memory\n");
		exit(1);
	}
	m->mesh.nmaterials = sizeof(mat) / sizeof(mat[0]);
	for (i = 0; i < (int)m->mesh.nmaterials; i++) {
		snprintf(m->mesh.materials[i].name,
		    sizeof(m->mesh.materials[i].name), "%s", mat[i].name);
		m->mesh.materials[i].textured = mat[i].tex;
		memcpy(m->mesh.materials[i].rgba, mat[i].rgba,
		    sizeof(mat[i].rgba));
	}
	for (i = 0; i < g->nv; i++)
		for (k = 0; k < 2; k++) {
			lo[k] = fmin(lo[k], g->v[i].anchor[k]);
			hi[k] = fmax(hi[k], g->v[i].anchor[k]);
		}
	/*
	 * Positions are rounded as the file will hold them, so the model
	 * read back is this one exactly.
	 */
	for (i = 0; i < g->nv; i++) {
		for (k = 0; k < 3; k++)
			m->mesh.pos[3 * i + k] =
			    (float)(round(g->v[i].p[k] * 1e4) / 1e4);
		for (k = 0; k < 2; k++) {
			m->anchor[2 * i + k] =
			    (float)(round(g->v[i].anchor[k] * 1e4) / 1e4);
			m->mesh.uv[2 * i + k] = (float)(round(
			    (g->v[i].anchor[k] - lo[k]) / (hi[k] - lo[k]) *
			    1e6) / 1e6);
		}
	}
	for (i = 0; i < g->nf; i++) {
		for (k = 0; k < 3; k++)
			m->mesh.tris[3 * i + k] = (uint32_t)g->f[i][k];
		m->mesh.mat[i] = (uint8_t)g->f[i][3];
	}
	m->npivots = 3;
	snprintf(m->pivot[0].name, FACE_MODEL_NAME, "head");
	m->pivot[0].p[0] = 0;
	m->pivot[0].p[1] = -50;
	m->pivot[0].p[2] = -90;
	snprintf(m->pivot[1].name, FACE_MODEL_NAME, "leye");
	m->pivot[1].p[0] = HEADGEN_EYE_X;
	m->pivot[1].p[2] = HEADGEN_EYE_Z;
	snprintf(m->pivot[2].name, FACE_MODEL_NAME, "reye");
	m->pivot[2].p[0] = -HEADGEN_EYE_X;
	m->pivot[2].p[2] = HEADGEN_EYE_Z;
}

int
main(int argc, char *argv[])
{
	static struct headgen	 g;
	struct face_model	 m;
	uint8_t			*out;
	size_t			 len;
	char			 err[256];
	FILE			*fp = stdout;
	int			 i;

	if (argc > 2) {
		fprintf(stderr, "usage: headgen [output]\n");
		return 2;
	}
	for (i = 0; i < FDP_COUNT; i++)
		g.fdpv[i] = -1;
	headgen_points(&g);
	headgen_fill(&g);
	headgen_delaunay(&g);
	headgen_holes(&g);
	headgen_skin_verts(&g);
	headgen_neck_cap(&g);
	headgen_eye(&g);
	headgen_mouth(&g);
	headgen_fapu(&g);
	headgen_check(&g);
	headgen_model(&g, &m);
	headgen_jaw_fap(&m, &g);
	headgen_lips(&m, &g);
	headgen_jaw_extra(&m, &g);
	headgen_lid_fap(&m, &g, 1);
	headgen_lid_fap(&m, &g, 0);
	headgen_eyes(&m, &g);
	headgen_upper(&m, &g);
	headgen_head(&m, &g);
	headgen_mixes(&m);
	/*
	 * Write, read back and write again: the file is then what the
	 * parser and the writer make of it (floats round here, once).
	 */
	for (i = 0; i < 2; i++) {
		if (face_model_update(&m, err, sizeof(err)) == -1 ||
		    face_model_write(&m, &out, &len, err, sizeof(err)) == -1) {
			fprintf(stderr, "headgen: %s\n", err);
			return 1;
		}
		if (i == 1)
			break;
		face_model_free(&m);
		if (face_model_parse(out, len, &m, err, sizeof(err)) == -1) {
			fprintf(stderr, "headgen: own output: %s\n", err);
			return 1;
		}
		free(out);
	}
	if (argc == 2 && (fp = fopen(argv[1], "w")) == NULL) {
		perror(argv[1]);
		return 1;
	}
	if (fwrite(out, 1, len, fp) != len || fflush(fp) != 0) {
		fprintf(stderr, "headgen: write failed\n");
		return 1;
	}
	if (fp != stdout)
		fclose(fp);
	free(out);
	face_model_free(&m);
	fprintf(stderr, "headgen: %d vertices, %d triangles, %d skin points\n",
	    g.nv, g.nf, g.nsp);
	return 0;
}
