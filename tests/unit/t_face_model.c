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
 * Unit tests of core/face/face_model.c with the generic head data/head.lmm:
 * parse errors, FAP units, feature points, the writer's round trip, and
 * the direction of every FAP group the model shows (Annex C, Table C-1).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "clock.h"
#include "face_model.h"
#include "tap.h"
#include "synth_face.h"
#include "testfile.h"

static char	*head_text;
static size_t	 head_len;

static void
bad(const char *text, const char *want, const char *name)
{
	struct face_model	m;
	char			err[256];
	int			rv;

	err[0] = '\0';
	rv = face_model_parse(text, strlen(text), &m, err, sizeof(err));
	tap_refuses(1, rv, err, want, name);
	if (rv == 0)
		face_model_free(&m);
}

/* The head with `add` appended. */
static void
bad_head(const char *add, const char *want, const char *name)
{
	char	*t = malloc(head_len + strlen(add) + 1);

	memcpy(t, head_text, head_len);
	strcpy(t + head_len, add);
	bad(t, want, name);
	free(t);
}

/* The head without its line starting with `line`. */
static void
bad_without(const char *line, const char *want, const char *name)
{
	char	*t = strdup(head_text), *p = strstr(t, line), *nl;

	if (p == NULL) {
		tap_ok(0, "%s: no line \"%s\" in the head", name, line);
		free(t);
		return;
	}
	nl = strchr(p, '\n');
	memmove(p, nl + 1, strlen(nl + 1) + 1);
	bad(t, want, name);
	free(t);
}

static const float *
pos(const struct mesh *me, const struct face_model *m, const char *fdp)
{
	int	i = fdp_parse(fdp, strlen(fdp));

	return &me->pos[3 * m->fdp[i]];
}

/* Deform with one FAP set and return the moved point's displacement. */
static void
move1(const struct face_model *m, struct mesh *cur, int fap, int value,
    const char *fdp, double *d)
{
	struct fap_frame	f;
	const float		*a, *b;
	int			k;

	memset(&f, 0, sizeof(f));
	f.set[fap] = 1;
	f.value[fap] = value;
	face_model_deform(m, &f, cur);
	a = pos(&m->mesh, m, fdp);
	b = pos(cur, m, fdp);
	for (k = 0; k < 3; k++)
		d[k] = b[k] - a[k];
}

/* Deform by f and return the feature point's move along y. */
static double
deform_dy(const struct face_model *m, const struct fap_frame *f,
    struct mesh *cur, const char *fdp)
{
	face_model_deform(m, f, cur);
	return pos(cur, m, fdp)[1] - pos(&m->mesh, m, fdp)[1];
}

/* A FAP moving its feature point along an axis, sign +1 or -1. */
struct fapmove {
	int		 fap, value;
	const char	*fdp;
	int		 axis, sign;
};

enum { X, Y, Z };
enum { FAPDIR_JAW, FAPDIR_LIPS, FAPDIR_EYES, FAPDIR_BROWS };

/* One or two such moves (fap 0: none) and the check's name. */
static const struct fapdir {
	int		 group;
	struct fapmove	 a, b;
	const char	*name;
} fapdir[] = {
#define FAPDIR(g, f, v, p, x, s, f2, v2, p2, x2, s2, n) \
	{ FAPDIR_##g, { f, v, p, x, s }, { f2, v2, p2, x2, s2 }, n },
#include "t_face_model_dirs.def"
#undef FAPDIR
};

static int
fapmoved(const struct face_model *m, struct mesh *cur,
    const struct fapmove *mv)
{
	double	d[3];

	if (mv->fap == 0)
		return 1;
	move1(m, cur, mv->fap, mv->value, mv->fdp, d);
	return mv->sign > 0 ? d[mv->axis] > 0 : d[mv->axis] < 0;
}

/* The rows of one group of t_face_model_dirs.def, each a check. */
static void
fapdirs(const struct face_model *m, struct mesh *cur, int group)
{
	const struct fapdir	*t;
	size_t			 i;
	int			 a, b;

	for (i = 0; i < sizeof(fapdir) / sizeof(fapdir[0]); i++) {
		t = &fapdir[i];
		if (t->group != group)
			continue;
		a = fapmoved(m, cur, &t->a);
		b = fapmoved(m, cur, &t->b);
		tap_ok(a && b, "%s", t->name);
	}
}

static int
cmpd(const void *a, const void *b)
{
	double	x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* The feature points and FAPs of ISO/IEC 14496-2 Annex C. */
static void
t_fdp(void)
{
	int			k, ok;

	/* The feature point table of Figure C-1. */
	tap_ok(fdp_get(0) != NULL && fdp_get(FDP_COUNT - 1) != NULL &&
	    fdp_get(FDP_COUNT) == NULL, "%d feature points", FDP_COUNT);
	tap_ok(fdp_parse("2.1", 3) == fdp_find(2, 1) && fdp_parse("11.6", 4) ==
	    fdp_find(11, 6) && fdp_parse("10.10", 5) == fdp_find(10, 10),
	    "fdp_parse names points");
	tap_ok(fdp_parse("12.1", 4) == -1 && fdp_parse("2.15", 4) == -1 &&
	    fdp_parse("02.1", 4) == -1 && fdp_parse("2.", 2) == -1 &&
	    fdp_parse(".1", 2) == -1 && fdp_parse("2.1.1", 5) == -1 &&
	    fdp_parse("", 0) == -1, "fdp_parse refuses non-points");
	tap_ok(fdp_mirror(fdp_find(3, 7)) == fdp_find(3, 12) &&
	    fdp_mirror(fdp_find(3, 11)) == fdp_find(3, 8) &&
	    fdp_mirror(fdp_find(8, 9)) == fdp_find(8, 10) &&
	    fdp_mirror(fdp_find(11, 2)) == fdp_find(11, 3) &&
	    fdp_mirror(fdp_find(9, 3)) == fdp_find(9, 3),
	    "mirrors pair the subject's left with the right");
	for (k = 0, ok = 1; k < FDP_COUNT; k++) {
		const struct fdp_point	*a = fdp_get(k);
		const struct fdp_point	*b = fdp_get(fdp_mirror(k));

		ok &= b != NULL && fdp_mirror(fdp_mirror(k)) == k &&
		    a->side == -b->side;
	}
	tap_ok(ok, "every mirror is mutual and on the other side");
	tap_ok(strcmp(fdp_fap_get(3)->name, "open_jaw") == 0 &&
	    fdp_fap_get(3)->unit == FDP_UNIT_MNS &&
	    strcmp(fdp_fap_get(3)->dir, "down") == 0 &&
	    fdp_fap_get(49)->unit == FDP_UNIT_AU &&
	    strcmp(fdp_fap_get(68)->name, "pull_r_ear") == 0 &&
	    fdp_fap_get(69) == NULL && fdp_fap_get(0) == NULL,
	    "the FAP table (Table C-1)");
}

/* The generic head: materials, tied points, FAPU, tables. */
static void
t_head(struct face_model *m)
{
	size_t			i;
	double			mns, irisd;
	float			lo, hi;
	int			k, ok;

	tap_diag("%zu vertices, %zu triangles, %zu materials",
	    m->mesh.nverts, m->mesh.ntris, m->mesh.nmaterials);
	tap_ok(m->mesh.ntris >= 200 && m->mesh.ntris <= 650,
	    "200 to 650 triangles (%zu)", m->mesh.ntris);
	tap_ok(m->mesh.nmaterials == 5 &&
	    strcmp(m->mesh.materials[0].name, "skin") == 0 &&
	    m->mesh.materials[0].textured &&
	    strcmp(m->mesh.materials[1].name, "eye") == 0 &&
	    m->mesh.materials[1].textured &&
	    strcmp(m->mesh.materials[2].name, "mouth") == 0 &&
	    !m->mesh.materials[2].textured &&
	    strcmp(m->mesh.materials[3].name, "teeth") == 0 &&
	    strcmp(m->mesh.materials[4].name, "tongue") == 0,
	    "materials skin eye (textured), mouth teeth tongue");
	for (i = 0, ok = 1; i < FDP_COUNT; i++) {
		const struct fdp_point	*fp = fdp_get((int)i);

		if (fp->required && m->fdp[i] < 0) {
			tap_diag("%d.%d not tied", fp->group, fp->index);
			ok = 0;
		}
	}
	tap_ok(ok, "every FDP of groups 2-5 and 8-11 is tied to a vertex");
	mns = m->fapu[FDP_UNIT_MNS] * 1024;
	irisd = m->fapu[FDP_UNIT_IRISD] * 1024;
	tap_diag("FAPU0: IRISD %g ES %g ENS %g MNS %g MW %g (mm)", irisd,
	    m->fapu[FDP_UNIT_ES] * 1024, m->fapu[FDP_UNIT_ENS] * 1024, mns,
	    m->fapu[FDP_UNIT_MW] * 1024);
	tap_ok(irisd > 5 && irisd < 20, "IRISD0 like an iris");
	tap_ok(m->fapu[FDP_UNIT_ES] * 1024 > 50 &&
	    m->fapu[FDP_UNIT_ES] * 1024 < 80, "ES0 like eyes");
	tap_ok(m->fapu[FDP_UNIT_ENS] * 1024 > 30 &&
	    m->fapu[FDP_UNIT_ENS] * 1024 < 70, "ENS0 like a nose");
	tap_ok(mns > 10 && mns < 30, "MNS0 like a philtrum");
	tap_ok(m->fapu[FDP_UNIT_MW] * 1024 > 35 &&
	    m->fapu[FDP_UNIT_MW] * 1024 < 70, "MW0 like a mouth");
	tap_ok(m->fapu[FDP_UNIT_AU] == 1e-5, "AU is 1e-5 rad");
	for (k = 3, ok = 1; k <= 64; k++) {
		if (k >= 43 && k <= 47)
			continue;
		if (!face_model_range(m, k, &lo, &hi) || !(lo < hi)) {
			tap_diag("FAP %d not shown", k);
			ok = 0;
		}
	}
	tap_ok(ok, "FAPs 3-42 and 48-64 have tables");
	for (k = 1, ok = 1; k < FAP_VISEMES; k++) {
		int	j, any = 0;

		for (j = 3; j <= FDP_FAP_COUNT; j++)
			any |= m->viseme[k][j] != 0;
		ok &= any || k == 1;
	}
	tap_ok(ok, "the visemes are defined");
	for (k = 1, ok = 1; k < FAP_EXPRESSIONS; k++) {
		int	j, any = 0;

		for (j = 3; j <= FDP_FAP_COUNT; j++)
			any |= m->expression[k][j] != 0;
		ok &= any;
	}
	tap_ok(ok, "the 6 expressions are defined");
}

/* The writer's text reads back as the same model. */
static void
t_round_trip(struct face_model *m)
{
	struct face_model	 m2;
	char			 err[256];
	uint8_t			*out;
	size_t			 outlen, i;
	int			 k, ok;

	tap_ok(face_model_write(m, &out, &outlen, err, sizeof(err)) == 0,
	    "model writes");
	tap_ok(face_model_parse(out, outlen, &m2, err, sizeof(err)) == 0,
	    "written model parses");
	ok = m2.mesh.nverts == m->mesh.nverts && m2.mesh.ntris == m->mesh.ntris;
	for (i = 0; ok && i < 3 * m->mesh.nverts; i++)
		ok = fabsf(m2.mesh.pos[i] - m->mesh.pos[i]) < 1e-3f;
	for (k = 3; ok && k <= FDP_FAP_COUNT; k++)
		ok = m2.target[k].kind == m->target[k].kind &&
		    m2.target[k].n == m->target[k].n;
	tap_ok(ok, "round trip keeps vertices and tables");
	tap_ok(outlen == head_len && memcmp(out, head_text, outlen) == 0,
	    "round trip gives the same bytes");
	free(out);
	face_model_free(&m2);
}

/* Jaw and lips (Table C-1). */
static void
t_mouth(struct face_model *m, struct mesh *cur)
{
	double			d[3], d2[3];
	float			lo, hi;

	/* Jaw, Table C-1: open_jaw is MNS, positive down. */
	move1(m, cur, 3, 512, "2.1", d);
	tap_ok(fabs(d[1] + 512 * m->fapu[FDP_UNIT_MNS]) < 0.05,
	    "FAP 3 = 512 drops the chin 512 MNS (%.2f mm)", d[1]);
	move1(m, cur, 3, 512, "2.3", d);
	move1(m, cur, 3, 512, "2.2", d2);
	tap_ok(d[1] < -5 && fabs(d2[1]) < 1e-4, "FAP 3 opens the mouth: "
	    "lower lip down, upper lip still");
	move1(m, cur, 3, 100000, "2.1", d);
	face_model_range(m, 3, &lo, &hi);
	move1(m, cur, 3, (int)hi, "2.1", d2);
	tap_ok(d[1] == d2[1] && hi > 1024, "FAP 3 clamps at %g", hi);
	move1(m, cur, 3, -500, "2.1", d);
	tap_ok(d[1] == 0, "FAP 3 is unidirectional");
	fapdirs(m, cur, FAPDIR_JAW);

	/* Lips. */
	move1(m, cur, 4, 100, "2.2", d);
	tap_ok(fabs(d[1] + 100 * m->fapu[FDP_UNIT_MNS]) < 0.01,
	    "FAP 4 lowers 2.2 by 100 MNS");
	move1(m, cur, 5, 100, "2.3", d);
	tap_ok(fabs(d[1] - 100 * m->fapu[FDP_UNIT_MNS]) < 0.01,
	    "FAP 5 raises 2.3 by 100 MNS");
	move1(m, cur, 6, 100, "2.4", d);
	move1(m, cur, 7, 100, "2.5", d2);
	tap_ok(fabs(d[0] - 100 * m->fapu[FDP_UNIT_MW]) < 0.01 &&
	    fabs(d2[0] + 100 * m->fapu[FDP_UNIT_MW]) < 0.01,
	    "FAPs 6 and 7 stretch the corners outward (MW)");
	fapdirs(m, cur, FAPDIR_LIPS);
}

/* Eyes. */
static void
t_eyes(struct face_model *m, struct mesh *cur)
{
	struct fap_frame	f;
	size_t			i;
	double			d[3], d2[3];

	/* Eyes. */
	move1(m, cur, 19, 1024, "3.1", d);
	tap_ok(fabs(pos(cur, m, "3.1")[1] - pos(&m->mesh, m, "3.3")[1]) <
	    0.05, "FAP 19 = 1024 closes the left upper lid onto the lower");
	move1(m, cur, 19, 1024, "3.2", d2);
	tap_ok(d2[1] == 0, "FAP 19 leaves the right eye open");
	move1(m, cur, 19, 512, "3.1", d);
	tap_ok(fabs(d[1] + 512 * m->fapu[FDP_UNIT_IRISD]) < 0.05 && d[2] > 0,
	    "half closed lid halfway down and over the cornea");
	move1(m, cur, 20, 1024, "3.2", d);
	tap_ok(fabs(pos(cur, m, "3.2")[1] - pos(&m->mesh, m, "3.4")[1]) <
	    0.05, "FAP 20 closes the right upper lid");
	fapdirs(m, cur, FAPDIR_EYES);
	{
		/* The pupil ring: a vertex of the eye near 3.5. */
		const float	*c = pos(&m->mesh, m, "3.5");
		double		 r0 = 0, r1 = 0;

		memset(&f, 0, sizeof(f));
		f.set[29] = 1;
		f.value[29] = 200;
		face_model_deform(m, &f, cur);
		for (i = 0; i < m->mesh.nverts; i++) {
			const float	*p = &m->mesh.pos[3 * i];
			double		 r = hypot(p[0] - c[0], p[1] - c[1]);

			if (r > 0.5 && r < 4 && fabsf(p[2] - c[2]) < 1) {
				r0 = r;
				r1 = hypot(cur->pos[3 * i] - c[0],
				    cur->pos[3 * i + 1] - c[1]);
				break;
			}
		}
		tap_ok(r0 > 0 && r1 > r0, "FAP 29 dilates the left pupil "
		    "(%.2f -> %.2f mm)", r0, r1);
	}
}

/* Brows, cheeks, nose, head; tongue and ears ignored. */
static void
t_brows_head(struct face_model *m, struct mesh *cur)
{
	struct fap_frame	f;
	size_t			i;
	double			d[3], d2[3];
	int			k;

	/* Brows, cheeks, nose. */
	move1(m, cur, 31, 100, "4.1", d);
	move1(m, cur, 36, 100, "4.6", d2);
	tap_ok(fabs(d[1] - 100 * m->fapu[FDP_UNIT_ENS]) < 0.01 && d2[1] > 0,
	    "FAPs 31 and 36 raise the brows (ENS)");
	fapdirs(m, cur, FAPDIR_BROWS);

	/* Head: AU, pitch down, yaw left, roll right. */
	move1(m, cur, 48, 20000, "9.3", d);
	tap_ok(d[1] < 0, "FAP 48 pitches the head down");
	move1(m, cur, 49, 20000, "9.3", d);
	tap_ok(d[0] > 0, "FAP 49 yaws the head to its left (+x)");
	move1(m, cur, 49, 20000, "11.4", d2);
	{
		const float	*a = pos(&m->mesh, m, "9.3");
		double		 ang = atan2(d[0], a[2] - m->pivot[0].p[2]);

		tap_ok(fabs(ang - 0.2) < 0.05, "yaw of 20000 AU is 0.2 rad "
		    "(%.3f)", ang);
	}
	move1(m, cur, 50, 20000, "11.4", d);
	tap_ok(d[0] < 0, "FAP 50 rolls the head to its right (-x)");
	{
		int	nb = 0;

		memset(&f, 0, sizeof(f));
		f.set[49] = 1;
		f.value[49] = 30000;
		face_model_deform(m, &f, cur);
		for (i = 0; i < m->mesh.nverts; i++)
			if (m->mesh.pos[3 * i + 1] < -210 &&
			    fabsf(cur->pos[3 * i] - m->mesh.pos[3 * i]) > 0.5f)
				nb++;
		tap_ok(nb == 0, "the neck's base stays while the head turns");
	}

	/* Accepted and ignored: tongue and ears. */
	memset(&f, 0, sizeof(f));
	for (k = 43; k <= 47; k++) {
		f.set[k] = 1;
		f.value[k] = 500;
	}
	for (k = 65; k <= 68; k++) {
		f.set[k] = 1;
		f.value[k] = 500;
	}
	tap_ok(face_model_deform(m, &f, cur) == 0 &&
	    memcmp(cur->pos, m->mesh.pos, m->mesh.nverts * 12) == 0,
	    "tongue and ear FAPs are ignored");
}

/* High level: visemes blend, expressions by intensity. */
static void
t_high_level(struct face_model *m, struct mesh *cur)
{
	struct fap_frame	f;
	double			d[3], d2[3];

	f = (struct fap_frame){ .set[1] = 1,
	    .viseme = { .select1 = 10, .blend = 63 } };
	d[1] = deform_dy(m, &f, cur, "2.1");
	f.viseme.select2 = 10;
	f.viseme.select1 = 1;
	f.viseme.blend = 0;
	d2[1] = deform_dy(m, &f, cur, "2.1");
	tap_ok(d[1] < -10 && d[1] == d2[1], "viseme 10 (A:) opens the jaw, "
	    "by select1 or select2");
	f.viseme.blend = 32;
	d2[1] = deform_dy(m, &f, cur, "2.1");
	tap_ok(d2[1] < 0 && d2[1] > d[1], "blend between visemes 1 and 10");
	f = (struct fap_frame){ .set[2] = 1,
	    .expression = { .select1 = 1, .intensity1 = 63 } };
	d[1] = deform_dy(m, &f, cur, "8.3");
	f.expression.intensity1 = 20;
	d2[1] = deform_dy(m, &f, cur, "8.3");
	tap_ok(d[1] > 0 && d2[1] > 0 && d2[1] < d[1],
	    "joy raises the lip corners, less at lower intensity");
	f.expression.select1 = 6;
	f.expression.intensity1 = 63;
	d[1] = deform_dy(m, &f, cur, "4.3");
	tap_ok(d[1] > 0, "surprise raises the brows");
}

/* The player runs per frame: well under a millisecond. */
static void
t_player(struct face_model *m, struct mesh *cur)
{
	struct fap_frame	f;
	double			t[101];
	int			k, n;

	synth_face_busy_frame(&f, 3, 20, 40);
	for (n = 0; n < 101; n++) {
		double	t0 = clock_mono_sec();

		for (k = 0; k < 10; k++)
			face_model_deform(m, &f, cur);
		t[n] = (clock_mono_sec() - t0) / 10;
	}
	qsort(t, 101, sizeof(t[0]), cmpd);
	tap_diag("deform with 64 FAPs: median %.1f us", t[50] * 1e6);
	tap_ok(t[50] < 1e-3, "deform under 1 ms");
	{
		struct mesh	small;

		mesh_alloc(&small, 3, 1);
		tap_ok(face_model_deform(m, &f, &small) == -1,
		    "deform refuses a mesh of another model");
		mesh_free(&small);
	}
}

/*
 * A model whose lips are apart at rest (issue 13): lipgap survives the
 * writer, the neutral frame keeps them apart, a frame that presses the
 * lips (FAPs 3, 4, 5) shuts them, an open vowel leaves them open.
 */
static void
t_lipgap(const struct face_model *m0)
{
	struct face_model	 m;
	struct fap_frame	 f;
	struct mesh		 cur;
	uint8_t			*buf = NULL;
	size_t			 len;
	char			 err[256];
	int			 up, lo, ok;
	float			 y0, gap0, gap;

	if (face_model_copy(&m, m0) == -1 ||
	    face_model_mesh_init(&m, &cur) == -1) {
		tap_ok(0, "copy the head");
		return;
	}
	up = face_model_fdp_vertex(&m, 2, 2);
	lo = face_model_fdp_vertex(&m, 2, 3);
	/* Open the neutral lips by 6 units, as face_lips_fit() would. */
	m.mesh.pos[3 * up + 1] += 3;
	m.mesh.pos[3 * lo + 1] -= 3;
	m.lipgap = 6;
	gap0 = m.mesh.pos[3 * up + 1] - m.mesh.pos[3 * lo + 1];
	ok = face_model_write(&m, &buf, &len, err, sizeof(err)) == 0;
	tap_ok(ok && memmem(buf, len, "\nlipgap 6\n", 10) != NULL,
	    "lipgap is written");
	if (ok) {
		struct face_model	back;

		ok = face_model_parse(buf, len, &back, err, sizeof(err)) == 0;
		tap_ok(ok && back.lipgap == 6, "and read back: %s", err);
		if (ok)
			face_model_free(&back);
	}
	free(buf);
	fap_frame_clear(&f);
	face_model_deform(&m, &f, &cur);
	tap_ok(cur.pos[3 * up + 1] - cur.pos[3 * lo + 1] == gap0,
	    "no FAPs: the lips stay apart as the photo's");
	/* p, b, m: the jaw nearly shut, both lips pressed. */
	f.set[3] = f.set[4] = f.set[5] = 1;
	f.value[3] = 20;
	f.value[4] = 40;
	f.value[5] = 60;
	face_model_deform(&m, &f, &cur);
	gap = cur.pos[3 * up + 1] - cur.pos[3 * lo + 1];
	tap_ok(gap <= 0.1f * gap0, "pressed lips shut: gap %.2f of %.2f",
	    gap, gap0);
	f.value[3] = 800;
	f.value[4] = f.value[5] = 0;
	y0 = cur.pos[3 * up + 1];
	face_model_deform(&m, &f, &cur);
	gap = cur.pos[3 * up + 1] - cur.pos[3 * lo + 1];
	tap_ok(gap > gap0 && cur.pos[3 * up + 1] > y0,
	    "an open vowel opens them wider: gap %.2f", gap);
	mesh_free(&cur);
	face_model_free(&m);
}

/* Errors: what the parser refuses, line by line. */
static void
t_errors(void)
{
	static const struct tap_bad	refused[] = {
#include "t_face_model_bad.def"
	};
	size_t	i;

	for (i = 0; i < sizeof(refused) / sizeof(refused[0]); i++)
		bad(refused[i].text, refused[i].want, refused[i].name);
}

/* Errors: long lines, NUL, the head broken; CRLF and loading. */
static void
t_errors_head(const char *path)
{
	struct face_model	m2;
	char			err[256];

	{
		char	big[FACE_MODEL_MAX_LINE + 40];

		memset(big, ' ', sizeof(big));
		memcpy(big, "lmm 1\n#", 7);
		big[sizeof(big) - 1] = '\0';
		bad(big, "line 2: line longer than", "over-long line");
	}
	{
		static const char	nul[] = "lmm 1\nname a\0b\n";
		struct face_model	mm;

		tap_ok(face_model_parse(nul, sizeof(nul) - 1, &mm, err,
		    sizeof(err)) == -1 && strstr(err, "NUL") != NULL,
		    "refuses a NUL byte");
	}
	bad_head("fap 3 morph\n", "fap 3 defined twice", "a FAP twice");
	bad_head("v 0 0 0 0 0\n", "more than", "vertex beyond the count");
	bad_without("fdp 2.1 ", "feature point 2.1 is not tied",
	    "a required point untied");
	bad_without("fdp 10.3 ", "feature point 10.3 is not tied",
	    "an ear point untied");
	{
		/* 3.1 below 3.3: IRISD0 negative. */
		char	*tx = strdup(head_text), *p31, *p33, tmp[32];

		p31 = strstr(tx, "fdp 3.1 ");
		p33 = strstr(tx, "fdp 3.3 ");
		if (p31 && p33) {
			memcpy(tmp, p31 + 4, 3);
			memcpy(p31 + 4, p33 + 4, 3);
			memcpy(p33 + 4, tmp, 3);
		}
		bad(tx, "IRISD0", "FAPU not positive");
		free(tx);
	}
	{
		/* CRLF line ends and trailing comments are fine. */
		size_t	 j, n2 = 0;
		char	*crlf = malloc(head_len * 2 + 1);

		for (j = 0; j < head_len; j++) {
			if (head_text[j] == '\n')
				crlf[n2++] = '\r';
			crlf[n2++] = head_text[j];
		}
		tap_ok(face_model_parse(crlf, n2, &m2, err, sizeof(err)) == 0,
		    "CRLF model parses");
		face_model_free(&m2);
		free(crlf);
	}
	tap_ok(face_model_load("/nonexistent/head.lmm", &m2, err,
	    sizeof(err)) == -1 && strstr(err, "/nonexistent") != NULL,
	    "missing file names the path");
	tap_ok(face_model_load(path, &m2, err, sizeof(err)) == 0,
	    "face_model_load reads the head");
	face_model_free(&m2);
}

int
main(void)
{
	struct face_model	 m;
	struct mesh		 cur;
	const char		*dir = getenv("LM_DATADIR");
	char			 path[1024], err[256];
	int			 ok;

	t_fdp();
	snprintf(path, sizeof(path), "%s/head.lmm", dir ? dir : "data");
	head_text = testfile_read(path, &head_len);
	tap_ok(head_text != NULL, "read %s", path);
	if (head_text == NULL)
		return tap_done();
	ok = face_model_parse(head_text, head_len, &m, err, sizeof(err)) == 0;
	tap_ok(ok, "generic head parses");
	if (!ok) {
		tap_diag("%s", err);
		return tap_done();
	}
	t_head(&m);

	/* The writer's text reads back as the same model. */
	t_round_trip(&m);

	tap_ok(face_model_mesh_init(&m, &cur) == 0, "mesh init");
	tap_ok(face_model_deform(&m, NULL, &cur) == 0 &&
	    memcmp(cur.pos, m.mesh.pos, m.mesh.nverts * 12) == 0,
	    "no FAPs: the neutral face");

	t_mouth(&m, &cur);
	t_eyes(&m, &cur);
	t_brows_head(&m, &cur);
	t_high_level(&m, &cur);
	t_player(&m, &cur);
	mesh_free(&cur);
	t_lipgap(&m);

	t_errors();
	t_errors_head(path);
	face_model_free(&m);
	free(head_text);
	return tap_done();
}
