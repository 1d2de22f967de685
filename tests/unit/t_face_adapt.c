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
 * Unit tests of core/face/face_adapt.c: the net tiles its space, synthetic
 * masks (default, jittered, rolled, stretched) put every feature vertex
 * within 1 pixel of its point with finite vertices and unturned
 * triangles, the FAP units follow, folded masks are refused, and the
 * adaptation is fast.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "clock.h"
#include "face_adapt.h"
#include "synth_face.h"
#include "tap.h"

static struct face_model	generic;

static int
cmpd(const void *a, const void *b)
{
	double	x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* How squarely triangle i faces the camera: the z of its unit normal. */
static double
facing(const struct mesh *me, size_t i)
{
	const float	*a = &me->pos[3 * me->tris[3 * i]];
	const float	*b = &me->pos[3 * me->tris[3 * i + 1]];
	const float	*c = &me->pos[3 * me->tris[3 * i + 2]];
	double		 u[3], v[3], n[3];
	int		 k;

	for (k = 0; k < 3; k++) {
		u[k] = b[k] - a[k];
		v[k] = c[k] - a[k];
	}
	/* n = u x v, component k from the other two. */
	for (k = 0; k < 3; k++)
		n[k] = u[(k + 1) % 3] * v[(k + 2) % 3] -
		    u[(k + 2) % 3] * v[(k + 1) % 3];
	return n[2] / (sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-30);
}

/* Signed area of triangle i seen from the front. */
static double
area2(const struct mesh *me, size_t i)
{
	const float	*a = &me->pos[3 * me->tris[3 * i]];
	const float	*b = &me->pos[3 * me->tris[3 * i + 1]];
	const float	*c = &me->pos[3 * me->tris[3 * i + 2]];

	return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* Adapt to mk and check what every mask must give; 0 when all held. */
static int
check(const struct mask *mk, int w, int h, const char *name)
{
	struct face_model	a;
	char			err[256];
	double			worst = 0, d;
	size_t			i, flipped = 0, front = 0;
	int			k, v, finite = 1;

	if (face_adapt(&generic, mk, w, h, &a, err, sizeof(err)) != 0) {
		tap_ok(0, "%s: adapts", name);
		tap_diag("%s", err);
		return -1;
	}
	for (k = 0; k < MASK_NPOINTS; k++) {
		v = face_model_fdp_vertex(&a, mask_points[k].group,
		    mask_points[k].index);
		d = hypot(a.mesh.pos[3 * v] - mk->x[k],
		    a.mesh.pos[3 * v + 1] - (h - mk->y[k]));
		if (d > worst)
			worst = d;
		if (fabs(a.mesh.uv[2 * v] - mk->x[k] / w) > 1.0 / w ||
		    fabs(a.mesh.uv[2 * v + 1] - (1 - mk->y[k] / h)) > 1.0 / h) {
			tap_diag("%s: %s has u v %.4f %.4f, want %.4f %.4f",
			    name, mask_points[k].fdp, a.mesh.uv[2 * v],
			    a.mesh.uv[2 * v + 1], mk->x[k] / w,
			    1 - mk->y[k] / h);
			worst = 99;
		}
	}
	tap_ok(worst < 1, "%s: feature vertices within 1 px, u and v too "
	    "(%.3g px)", name, worst);
	for (i = 0; i < 3 * a.mesh.nverts; i++)
		finite &= isfinite(a.mesh.pos[i]) != 0;
	for (i = 0; i < 2 * a.mesh.nverts; i++)
		finite &= isfinite(a.mesh.uv[i]) != 0;
	tap_ok(finite, "%s: all vertices finite", name);
	/*
	 * Triangles facing the camera keep facing it, none turns over (those
	 * seen edge-on along the outline are left out).
	 */
	for (i = 0; i < a.mesh.ntris; i++) {
		if (facing(&generic.mesh, i) < 0.3 ||
		    area2(&generic.mesh, i) < 1)
			continue;
		front++;
		if (area2(&a.mesh, i) <= 0) {
			flipped++;
			tap_diag("%s: triangle %zu (%u %u %u) turned over",
			    name, i, a.mesh.tris[3 * i], a.mesh.tris[3 * i + 1],
			    a.mesh.tris[3 * i + 2]);
		}
	}
	tap_ok(flipped == 0, "%s: %zu front triangles keep their "
	    "orientation (%zu flipped)", name, front, flipped);
	tap_ok(a.fapu[FDP_UNIT_MNS] > 0 && a.fapu[FDP_UNIT_IRISD] > 0 &&
	    a.fapu[FDP_UNIT_ES] > 0 && a.fapu[FDP_UNIT_ENS] > 0 &&
	    a.fapu[FDP_UNIT_MW] > 0, "%s: adapted FAPU positive", name);
	face_model_free(&a);
	return 0;
}

static void
rotate(struct mask *mk, double cx, double cy, double ang)
{
	synth_face_rotate_mask(mk, cx, cy, ang);
}

/* The net over the generic face tiles the border's rectangle. */
static void
t_net(void)
{
	const struct face_adapt_tri	*net;
	double				 pt[FACE_ADAPT_NPOINTS][2], sum = 0;
	double				 d;
	size_t				 nt, i;
	int				 k, ok, v;

	/* The net over the generic face tiles the border's rectangle. */
	net = face_adapt_net(&nt);
	{
		double	top = -1e9, bot = 1e9;
		int	c;

		for (k = 0; k < MASK_NPOINTS; k++) {
			v = face_model_fdp_vertex(&generic,
			    mask_points[k].group, mask_points[k].index);
			pt[k][0] = generic.mesh.pos[3 * v];
			pt[k][1] = generic.mesh.pos[3 * v + 1];
		}
		/* Normalise as face_adapt() does: the generic is upright. */
		top = pt[MASK_FP_11_4][1];
		bot = pt[MASK_FP_2_1][1];
		d = pt[MASK_FP_5_3][0] - pt[MASK_FP_5_4][0];
		for (k = 0; k < MASK_NPOINTS; k++) {
			pt[k][0] = (pt[k][0] - pt[MASK_FP_11_4][0]) / d;
			pt[k][1] = (pt[k][1] - top) / (top - bot);
		}
		for (c = 0; c < 2; c++)
			pt[FACE_ADAPT_NASION][c] = (pt[MASK_FP_4_1][c] +
			    pt[MASK_FP_4_2][c] + pt[MASK_FP_3_8][c] +
			    pt[MASK_FP_3_11][c]) / 4;
		for (k = 0; k < FACE_ADAPT_BORDER; k++)
			face_adapt_border(k, &pt[FACE_ADAPT_NASION + 1 + k][0],
			    &pt[FACE_ADAPT_NASION + 1 + k][1]);
		for (i = 0, ok = 1; i < nt; i++) {
			const double	*p0 = pt[net[i].p[0]];
			const double	*p1 = pt[net[i].p[1]];
			const double	*p2 = pt[net[i].p[2]];
			double		 ar = ((p1[0] - p0[0]) *
			    (p2[1] - p0[1]) - (p1[1] - p0[1]) *
			    (p2[0] - p0[0])) / 2;

			if (ar <= 0)
				ok = 0;
			sum += ar;
			for (c = 0; c < 3; c++)
				if (net[i].p[c] < 0 ||
				    net[i].p[c] >= FACE_ADAPT_NPOINTS)
					ok = 0;
		}
	}
	tap_ok(nt == 60, "the net has 60 triangles");
	tap_ok(ok, "every net triangle turns counter-clockwise");
	tap_ok(fabs(sum - 3.0 * 2.6) < 1e-9, "the net covers the border's "
	    "rectangle exactly once (area %.6f)", sum);
	{
		/* Each inner edge has a twin: no overlaps, no holes. */
		size_t	j, e, f2;
		int	open = 0;

		for (i = 0; i < nt; i++)
			for (e = 0; e < 3; e++) {
				int	p = net[i].p[e];
				int	q = net[i].p[(e + 1) % 3];
				int	twin = 0;

				for (j = 0; j < nt && !twin; j++)
					for (f2 = 0; f2 < 3; f2++)
						if (net[j].p[f2] == q &&
						    net[j].p[(f2 + 1) % 3] == p)
							twin = 1;
				if (!twin && !(p > FACE_ADAPT_NASION &&
				    q > FACE_ADAPT_NASION))
					open++;
			}
		tap_ok(open == 0, "inner edges are shared (%d open)", open);
	}
}

/* Synthetic masks, a hand-placed one, rolled, wide and long faces. */
static void
t_masks(void)
{
	struct mask			mk, mj;
	char				err[256], name[64];
	double				d;
	unsigned			seed = 7;
	int				k, n;

	/* Synthetic masks. */
	mask_default(512, 512, &mk);
	tap_ok(mask_validate(&mk, 512, 512, err, sizeof(err)) == 0,
	    "default mask is valid");
	check(&mk, 512, 512, "default 512x512");
	mask_default(640, 480, &mk);
	check(&mk, 640, 480, "default 640x480");
	mask_default(32, 32, &mk);
	check(&mk, 32, 32, "default 32x32");
	mask_default(4096, 4096, &mk);
	check(&mk, 4096, 4096, "default 4096x4096");
	for (n = 0; n < 12; n++) {
		mask_default(400, 500, &mj);
		d = (mj.y[MASK_FP_2_1] - mj.y[MASK_FP_11_4]) * 0.012;
		for (k = 0; k < MASK_NPOINTS; k++) {
			seed = seed * 1103515245u + 12345u;
			mj.x[k] += (((seed >> 16) % 2001) / 1000.0 - 1) * d;
			seed = seed * 1103515245u + 12345u;
			mj.y[k] += (((seed >> 16) % 2001) / 1000.0 - 1) * d;
		}
		snprintf(name, sizeof(name), "jittered %d", n);
		if (mask_validate(&mj, 400, 500, err, sizeof(err)) == -1) {
			tap_skip("%s: not a valid mask (%s)", name, err);
			continue;
		}
		check(&mj, 400, 500, name);
	}
	{
		/* A real portrait's mask, placed by hand (tests/data/photo). */
		const char	*src = getenv("top_srcdir");
		char		 mp[1024], text[MASK_MAX_BYTES];
		FILE		*fp;
		size_t		 len;

		snprintf(mp, sizeof(mp), "%s/tests/data/photo/"
		    "astronaut-256.mask", src ? src : ".");
		if ((fp = fopen(mp, "rb")) == NULL) {
			tap_skip("no %s", mp);
		} else {
			len = fread(text, 1, sizeof(text), fp);
			fclose(fp);
			tap_ok(mask_parse(text, len, &mk, err,
			    sizeof(err)) == 0, "astronaut mask parses");
			check(&mk, 256, 256, "astronaut 256x256");
		}
	}
	mask_default(600, 600, &mk);
	rotate(&mk, 300, 300, 0.26);
	check(&mk, 600, 600, "rolled 15 degrees");
	mask_default(600, 600, &mk);
	for (k = 0; k < MASK_NPOINTS; k++)
		mk.x[k] = 300 + (mk.x[k] - 300) * 1.3;
	check(&mk, 600, 600, "a wide face");
	mask_default(600, 600, &mk);
	for (k = 0; k < MASK_NPOINTS; k++)
		mk.y[k] = 300 + (mk.y[k] - 300) * 1.25;
	check(&mk, 600, 600, "a long face");
}

/* The morph tables follow the adapted FAP units. */
static void
t_morph(void)
{
	struct face_model		a;
	struct mask			mk;
	struct fap_frame		f;
	struct mesh			cur;
	char				err[256];
	double				x, y, d;
	int				k, v;

	/* The morph tables follow the adapted FAP units. */
	mask_default(512, 512, &mk);
	tap_ok(face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err)) == 0,
	    "adapt for the animation checks");
	face_model_mesh_init(&a, &cur);
	memset(&f, 0, sizeof(f));
	f.set[3] = 1;
	f.value[3] = 512;
	face_model_deform(&a, &f, &cur);
	v = face_model_fdp_vertex(&a, 2, 1);
	d = cur.pos[3 * v + 1] - a.mesh.pos[3 * v + 1];
	tap_ok(fabs(d + 512 * a.fapu[FDP_UNIT_MNS]) < 0.05,
	    "adapted FAP 3 drops the chin 512 adapted MNS (%.2f px)", d);
	memset(&f, 0, sizeof(f));
	f.set[19] = 1;
	f.value[19] = 1024;
	face_model_deform(&a, &f, &cur);
	v = face_model_fdp_vertex(&a, 3, 1);
	k = face_model_fdp_vertex(&a, 3, 3);
	tap_ok(fabs(cur.pos[3 * v + 1] - a.mesh.pos[3 * k + 1]) < 0.2,
	    "adapted FAP 19 closes the left eye");
	mesh_free(&cur);
	x = a.mesh.pos[3 * face_model_fdp_vertex(&a, 3, 5) + 2];
	y = a.mesh.pos[3 * face_model_fdp_vertex(&a, 9, 3) + 2];
	tap_ok(y > x, "the nose tip is nearer the camera than the pupil");
	face_model_free(&a);
}

/* Folded masks are refused with the points named. */
static void
t_folded(void)
{
	struct face_model		a;
	struct mask			mk;
	char				err[256];
	double				x;

	/* Folded masks are refused with the points named. */
	mask_default(512, 512, &mk);
	x = mk.x[MASK_FP_3_5];
	mk.x[MASK_FP_3_5] = mk.x[MASK_FP_3_7] + 30;
	mk.x[MASK_FP_3_7] = x;
	tap_ok(face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err)) ==
	    FACE_ADAPT_ERR_MASK && strstr(err, "fold") != NULL &&
	    strstr(err, "3.") != NULL,
	    "pupil beyond the eye corner refused");
	tap_diag("%s", err);
	mask_default(512, 512, &mk);
	mk.x[MASK_FP_5_3] = mk.x[MASK_FP_5_4] - 10;
	tap_ok(face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err)) ==
	    FACE_ADAPT_ERR_MASK,
	    "cheek bones swapped refused");
	mask_default(512, 512, &mk);
	mk.y[MASK_FP_2_1] = mk.y[MASK_FP_11_4];
	mk.x[MASK_FP_2_1] = mk.x[MASK_FP_11_4];
	tap_ok(face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err)) ==
	    FACE_ADAPT_ERR_MASK,
	    "chin on the top of the skull refused");
	mask_default(512, 512, &mk);
	mk.x[MASK_FP_8_1] = NAN;
	tap_ok(face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err)) ==
	    FACE_ADAPT_ERR_MASK && strstr(err, "8.1") != NULL,
	    "a NaN point refused");
}

/* Adaptation alone, median of many runs: far under 5 ms. */
static void
t_timing(void)
{
	struct face_model		a;
	struct mask			mk;
	char				err[256];
	double				t[201];
	int				n;

	/* Adaptation alone, median of many runs: far under 5 ms. */
	mask_default(512, 512, &mk);
	for (n = 0; n < 201; n++) {
		double	t0 = clock_mono_sec();

		face_adapt(&generic, &mk, 512, 512, &a, err, sizeof(err));
		t[n] = clock_mono_sec() - t0;
		face_model_free(&a);
	}
	qsort(t, 201, sizeof(t[0]), cmpd);
	tap_diag("adaptation: median %.3f ms, %.0f times the paper's 7.16 s",
	    t[100] * 1e3, 7.16 / t[100]);
	tap_ok(t[100] < 5e-3, "adaptation under 5 ms");
}

int
main(void)
{
	const char			*dir = getenv("LM_DATADIR");
	char				 path[1024], err[256];

	snprintf(path, sizeof(path), "%s/head.lmm", dir ? dir : "data");
	if (face_model_load(path, &generic, err, sizeof(err)) == -1) {
		tap_ok(0, "load %s", path);
		tap_diag("%s", err);
		return tap_done();
	}

	t_net();
	t_masks();
	t_morph();
	t_folded();
	t_timing();
	face_model_free(&generic);
	return tap_done();
}
