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
 * The .lmm face model: an I/O-free parser, a writer, and the per-frame
 * player (FAT-style linear interpolation of morph targets, then the
 * rotations) of ISO/IEC 14496-2 Annex C.
 */

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "face_model.h"
#include "file.h"
#include "wbuf.h"

#define FACE_MODEL_MAX_TOKENS	80

/* A d or w line while its FAP block is read. */
struct face_model_entry {
	uint32_t	vert;
	int		seg;
	double		v[3];
};

struct face_model_parser {
	struct face_model	*m;
	int			 lineno;
	char			*err;
	size_t			 errlen;
	int			 magic;
	long			 nverts, ntris;	/* declared; -1 until then */
	size_t			 vseen, tseen;
	uint8_t			*anchor_set;
	uint32_t		*stamp;		/* per vertex: block, segment */
	uint32_t		 block;
	int			 fap;		/* open block, 0 if none */
	int			 nseg;
	float			 border[FACE_MODEL_MAX_KEYS];
	struct face_model_entry		*ent;
	size_t			 nent, capent, total;
};

/* The order rotations are applied in: eyeballs, then the head. */
static const int face_model_rot_order[] = { 25, 23, 26, 24, 47, 50, 48, 49 };

static int __attribute__((format(printf, 2, 3)))
face_model_fail(struct face_model_parser *p, const char *fmt, ...)
{
	va_list	ap;

	if (p->lineno > 0)
		err_set(p->err, p->errlen, "line %d: ", p->lineno);
	else
		err_set(p->err, p->errlen, "%s", "");
	va_start(ap, fmt);
	err_vcat(p->err, p->errlen, fmt, ap);
	va_end(ap);
	return -1;
}

/*
 * A decimal number "[-]digits[.digits]" (no exponent, no inf or nan),
 * parsed without strtod so the C locale never matters.
 */
static int
face_model_number(const char *s, double *out)
{
	double	 v = 0, scale = 1;
	int	 neg = 0, digits = 0, frac = 0;

	if (*s == '-' || *s == '+') {
		neg = (*s == '-');
		s++;
	}
	for (; *s != '\0'; s++) {
		if (*s == '.' && !frac) {
			frac = 1;
			continue;
		}
		if (*s < '0' || *s > '9')
			return -1;
		if (++digits > 30)
			return -1;
		if (frac) {
			scale /= 10;
			v += (*s - '0') * scale;
		} else
			v = v * 10 + (*s - '0');
	}
	if (digits == 0)
		return -1;
	*out = neg ? -v : v;
	return 0;
}

static int
face_model_uint(const char *s, long max, long *out)
{
	long	v = 0;

	if (*s == '\0')
		return -1;
	for (; *s != '\0'; s++) {
		if (*s < '0' || *s > '9')
			return -1;
		v = v * 10 + (*s - '0');
		if (v > max)
			return -1;
	}
	*out = v;
	return 0;
}

static int
face_model_num(struct face_model_parser *p, const char *s, const char *what,
    double *v)
{
	if (face_model_number(s, v) == -1 || fabs(*v) > 1e9)
		return face_model_fail(p, "%s \"%.32s\" is not a number", what,
		    s);
	return 0;
}

/* n numbers from tok[0 .. n - 1] into v, as face_model_num. */
static int
face_model_nums(struct face_model_parser *p, char **tok, int n,
    const char *what, double *v)
{
	int	k;

	for (k = 0; k < n; k++)
		if (face_model_num(p, tok[k], what, &v[k]) == -1)
			return -1;
	return 0;
}

static int
face_model_vertex(struct face_model_parser *p, const char *s, uint32_t *v)
{
	long	n;

	if (p->nverts < 0)
		return face_model_fail(p, "\"vertices\" must come first");
	if (face_model_uint(s, p->nverts - 1, &n) == -1)
		return face_model_fail(p, "vertex \"%.32s\" is not 0 to %ld", s,
		    p->nverts - 1);
	*v = (uint32_t)n;
	return 0;
}

static int
face_model_word(const char *s)
{
	size_t	n = strlen(s);

	if (n == 0 || n >= FACE_MODEL_NAME)
		return -1;
	for (; *s != '\0'; s++)
		if (*s <= ' ' || *s > '~')
			return -1;
	return 0;
}

static int
face_model_alloc(struct face_model_parser *p)
{
	struct face_model	*m = p->m;

	if (mesh_alloc(&m->mesh, (size_t)p->nverts, (size_t)p->ntris) == -1)
		return face_model_fail(p, "out of memory");
	m->anchor = calloc((size_t)p->nverts * 2, sizeof(float));
	p->anchor_set = calloc((size_t)p->nverts, 1);
	p->stamp = calloc((size_t)p->nverts, sizeof(uint32_t));
	if (m->anchor == NULL || p->anchor_set == NULL || p->stamp == NULL)
		return face_model_fail(p, "out of memory");
	return 0;
}

static int
face_model_need_mesh(struct face_model_parser *p)
{
	if (p->nverts < 0 || p->ntris < 0)
		return face_model_fail(p, "\"vertices\" and \"triangles\" must "
		    "come first");
	return 0;
}

/* Integral of the segment slopes from 0 to b, for entry slopes s[]. */
static double
face_model_integral(const float *border, int nseg, const double *slope,
    double b)
{
	double	lo = b < 0 ? b : 0, hi = b < 0 ? 0 : b, sum = 0, a, z;
	int	j;

	for (j = 0; j < nseg; j++) {
		a = border[j] > lo ? border[j] : lo;
		z = border[j + 1] < hi ? border[j + 1] : hi;
		if (z > a)
			sum += slope[j] * (z - a);
	}
	return b < 0 ? -sum : sum;
}

/* Turn the entries of the open block into its target table. */
static int
face_model_close_block(struct face_model_parser *p)
{
	struct face_model_target	*t;
	double				 slope[FACE_MODEL_MAX_KEYS];
	double				*sl = NULL;
	size_t				 i, j, n = 0, k, ns;
	int				*slot = NULL, c, s;

	if (p->fap == 0)
		return 0;
	t = &p->m->target[p->fap];
	if (t->kind == FACE_MODEL_MORPH && p->nseg == 0)
		return face_model_fail(p, "fap %d has no segment", p->fap);
	if ((slot = malloc((size_t)p->nverts * sizeof(int))) == NULL)
		return face_model_fail(p, "out of memory");
	for (i = 0; i < (size_t)p->nverts; i++)
		slot[i] = -1;
	for (i = 0; i < p->nent; i++)
		if (slot[p->ent[i].vert] == -1)
			slot[p->ent[i].vert] = (int)n++;
	t->n = n;
	t->vert = calloc(n ? n : 1, sizeof(uint32_t));
	if (t->vert == NULL)
		goto oom;
	for (i = 0; i < (size_t)p->nverts; i++)
		if (slot[i] != -1)
			t->vert[slot[i]] = (uint32_t)i;
	if (t->kind == FACE_MODEL_ROTATE) {
		if ((t->weight = calloc(n ? n : 1, sizeof(float))) == NULL)
			goto oom;
		for (i = 0; i < p->nent; i++)
			t->weight[slot[p->ent[i].vert]] =
			    (float)p->ent[i].v[0];
	} else {
		ns = (size_t)p->nseg;
		t->nkeys = ns + 1;
		memcpy(t->key, p->border, t->nkeys * sizeof(float));
		t->disp = calloc(t->nkeys * (n ? n : 1) * 3, sizeof(double));
		t->scaled = calloc(t->nkeys * (n ? n : 1) * 3, sizeof(float));
		sl = calloc((n ? n : 1) * ns * 3, sizeof(double));
		if (t->disp == NULL || t->scaled == NULL || sl == NULL)
			goto oom;
		/* Slopes per vertex and segment, then integrate from 0. */
		for (i = 0; i < p->nent; i++) {
			j = (size_t)slot[p->ent[i].vert];
			s = p->ent[i].seg;
			for (c = 0; c < 3; c++)
				sl[(j * ns + (size_t)s) * 3 + c] =
				    p->ent[i].v[c];
		}
		for (j = 0; j < n; j++)
			for (c = 0; c < 3; c++) {
				for (k = 0; k < ns; k++)
					slope[k] = sl[(j * ns + k) * 3 + c];
				for (k = 0; k < t->nkeys; k++)
					t->disp[(k * n + j) * 3 + c] =
					    face_model_integral(t->key,
					    (int)ns, slope, t->key[k]);
			}
	}
	free(sl);
	free(slot);
	p->fap = 0;
	p->nent = 0;
	return 0;
oom:
	free(sl);
	free(slot);
	return face_model_fail(p, "out of memory");
}

static int
face_model_add_entry(struct face_model_parser *p, uint32_t v, int seg,
    const double *val)
{
	struct face_model_entry	*e;
	uint32_t	 st = (p->block << 5) | (uint32_t)seg;

	if (p->stamp[v] == st)
		return face_model_fail(p, "vertex %u listed twice", v);
	p->stamp[v] = st;
	if (++p->total > FACE_MODEL_MAX_ENTRIES)
		return face_model_fail(p, "more than %d d and w lines",
		    FACE_MODEL_MAX_ENTRIES);
	if (p->nent == p->capent) {
		size_t	ncap = p->capent ? p->capent * 2 : 256;

		e = realloc(p->ent, ncap * sizeof(*e));
		if (e == NULL)
			return face_model_fail(p, "out of memory");
		p->ent = e;
		p->capent = ncap;
	}
	e = &p->ent[p->nent++];
	e->vert = v;
	e->seg = seg;
	e->v[0] = val[0];
	e->v[1] = val[1];
	e->v[2] = val[2];
	return 0;
}

static int
face_model_read_material(struct face_model_parser *p, char **tok, int ntok)
{
	struct mesh		*me = &p->m->mesh;
	struct mesh_material	*mat;
	double			 c;
	size_t			 i;
	int			 k;

	if (ntok != 7)
		return face_model_fail(p, "material needs NAME textured|plain "
		    "R G B A");
	if (face_model_need_mesh(p) == -1)
		return -1;
	if (me->nmaterials == MESH_MAX_MATERIALS)
		return face_model_fail(p, "more than %d materials",
		    MESH_MAX_MATERIALS);
	if (face_model_word(tok[1]) == -1)
		return face_model_fail(p, "bad material name");
	for (i = 0; i < me->nmaterials; i++)
		if (strcmp(me->materials[i].name, tok[1]) == 0)
			return face_model_fail(p, "material \"%s\" defined "
			    "twice", tok[1]);
	mat = &me->materials[me->nmaterials];
	if (strcmp(tok[2], "textured") == 0)
		mat->textured = 1;
	else if (strcmp(tok[2], "plain") != 0)
		return face_model_fail(p, "material is textured or plain, not "
		    "\"%.32s\"", tok[2]);
	for (k = 0; k < 4; k++) {
		if (face_model_num(p, tok[3 + k], "colour", &c) == -1)
			return -1;
		if (c < 0 || c > 1)
			return face_model_fail(p, "colour %g is not 0 to 1", c);
		mat->rgba[k] = (float)c;
	}
	snprintf(mat->name, sizeof(mat->name), "%s", tok[1]);
	me->nmaterials++;
	return 0;
}

static int
face_model_fapnum(struct face_model_parser *p, const char *s, long *n)
{
	if (face_model_uint(s, 68, n) == -1 || *n < 3)
		return face_model_fail(p, "FAP \"%.32s\" is not 3 to 68", s);
	return 0;
}

static int
face_model_read_fap(struct face_model_parser *p, char **tok, int ntok)
{
	struct face_model		*m = p->m;
	struct face_model_target	*t;
	const struct fdp_fap		*info;
	double				 lo, hi;
	long				 n = 0;
	size_t				 i;
	int				 ax;

	if (face_model_close_block(p) == -1)
		return -1;
	if (ntok < 3)
		return face_model_fail(p, "fap needs N morph|rotate");
	if (face_model_fapnum(p, tok[1], &n) == -1)
		return -1;
	t = &m->target[n];
	if (t->kind != FACE_MODEL_NONE)
		return face_model_fail(p, "fap %ld defined twice", n);
	p->block++;
	p->nseg = 0;
	if (strcmp(tok[2], "morph") == 0) {
		if (ntok != 3)
			return face_model_fail(p, "fap N morph takes nothing "
			    "more");
		t->kind = FACE_MODEL_MORPH;
		p->fap = (int)n;
		return 0;
	}
	if (strcmp(tok[2], "rotate") != 0)
		return face_model_fail(p, "fap %ld is morph or rotate", n);
	info = fdp_fap_get((int)n);
	if (info->unit != FDP_UNIT_AU)
		return face_model_fail(p, "fap %ld is not an angle", n);
	if (ntok != 7)
		return face_model_fail(p, "fap N rotate AXIS PIVOT LO HI");
	t->sign = 1;
	if (tok[3][0] == '-' && tok[3][1] != '\0') {
		t->sign = -1;
		tok[3]++;
	}
	if (strcmp(tok[3], "x") == 0)
		ax = 0;
	else if (strcmp(tok[3], "y") == 0)
		ax = 1;
	else if (strcmp(tok[3], "z") == 0)
		ax = 2;
	else
		return face_model_fail(p, "axis is x, y or z (or -x, -y, -z)");
	t->axis = ax;
	t->pivot = -1;
	for (i = 0; i < m->npivots; i++)
		if (strcmp(m->pivot[i].name, tok[4]) == 0)
			t->pivot = (int)i;
	if (t->pivot == -1)
		return face_model_fail(p, "no pivot \"%.32s\" before this line",
		    tok[4]);
	if (face_model_num(p, tok[5], "range", &lo) == -1 ||
	    face_model_num(p, tok[6], "range", &hi) == -1)
		return -1;
	if (!(lo <= 0 && 0 <= hi && lo < hi))
		return face_model_fail(p, "range %g %g must hold 0", lo, hi);
	t->lo = (float)lo;
	t->hi = (float)hi;
	t->kind = FACE_MODEL_ROTATE;
	p->fap = (int)n;
	return 0;
}

static int
face_model_read_seg(struct face_model_parser *p, char **tok, int ntok)
{
	double	lo, hi;

	if (p->fap == 0 || p->m->target[p->fap].kind != FACE_MODEL_MORPH)
		return face_model_fail(p, "seg outside a \"fap N morph\" "
		    "block");
	if (ntok != 3)
		return face_model_fail(p, "seg needs LO HI");
	if (face_model_num(p, tok[1], "border", &lo) == -1 ||
	    face_model_num(p, tok[2], "border", &hi) == -1)
		return -1;
	if (lo >= hi)
		return face_model_fail(p, "seg %g %g is empty", lo, hi);
	if (p->nseg + 1 >= FACE_MODEL_MAX_KEYS)
		return face_model_fail(p, "more than %d segments",
		    FACE_MODEL_MAX_KEYS - 1);
	if (p->nseg == 0) {
		if (lo > 0)
			return face_model_fail(p, "first segment must start at "
			    "0 or below");
		p->border[0] = (float)lo;
	} else if ((float)lo != p->border[p->nseg])
		return face_model_fail(p, "seg %g does not follow %g", lo,
		    p->border[p->nseg]);
	p->border[++p->nseg] = (float)hi;
	return 0;
}

/* "viseme N FAP=V ..." or "expression N ...": one row of the table. */
static int
face_model_read_mix(struct face_model_parser *p, char **tok, int ntok)
{
	float	*row;
	double	 v;
	long	 k, n = 0;
	char	*eq;
	int	 i, expr = tok[0][0] == 'e';

	if (ntok < 2)
		return face_model_fail(p, "%s needs a number",
		    expr ? "expression" : "viseme");
	if (face_model_uint(tok[1], expr ? FAP_EXPRESSIONS - 1 :
	    FAP_VISEMES - 1, &k) == -1 || k < 1)
		return face_model_fail(p, "%s \"%.32s\" is not 1 to %d",
		    expr ? "expression" : "viseme", tok[1],
		    expr ? FAP_EXPRESSIONS - 1 : FAP_VISEMES - 1);
	row = expr ? p->m->expression[k] : p->m->viseme[k];
	for (i = 2; i < ntok; i++) {
		if ((eq = strchr(tok[i], '=')) == NULL)
			return face_model_fail(p, "\"%.32s\" is not FAP=VALUE",
			    tok[i]);
		*eq = '\0';
		if (face_model_fapnum(p, tok[i], &n) == -1 ||
		    face_model_num(p, eq + 1, "value", &v) == -1)
			return -1;
		row[n] = (float)v;
	}
	return 0;
}

static int
face_model_read_name(struct face_model_parser *p, char **tok, int ntok)
{
	if (ntok != 2 || face_model_word(tok[1]) == -1)
		return face_model_fail(p, "name needs one word");
	snprintf(p->m->name, sizeof(p->m->name), "%s", tok[1]);
	return 0;
}

/* "vertices N" or "triangles N": the mesh is allocated once both come. */
static int
face_model_read_count(struct face_model_parser *p, char **tok, int ntok)
{
	int	vx = tok[0][0] == 'v';
	long	max = vx ? FACE_MODEL_MAX_VERTS : FACE_MODEL_MAX_TRIS, n;

	if ((vx ? p->nverts : p->ntris) >= 0)
		return face_model_fail(p, "%s given twice", tok[0]);
	if (ntok != 2 || face_model_uint(tok[1], max, &n) == -1 || n < 1)
		return face_model_fail(p, "%s must be 1 to %ld", tok[0], max);
	if (vx)
		p->nverts = n;
	else
		p->ntris = n;
	if (p->nverts >= 0 && p->ntris >= 0 && face_model_alloc(p) == -1)
		return -1;
	return 0;
}

static int
face_model_read_v(struct face_model_parser *p, char **tok, int ntok)
{
	struct face_model	*m = p->m;
	double			 v[5];
	size_t			 i;
	int			 k;

	if (ntok != 6)
		return face_model_fail(p, "v needs X Y Z U V");
	if (p->vseen == (size_t)p->nverts)
		return face_model_fail(p, "more than %ld vertices", p->nverts);
	if (face_model_nums(p, tok + 1, 5, "coordinate", v) == -1)
		return -1;
	i = p->vseen++;
	for (k = 0; k < 3; k++)
		m->mesh.pos[3 * i + k] = (float)v[k];
	m->mesh.uv[2 * i] = (float)v[3];
	m->mesh.uv[2 * i + 1] = (float)v[4];
	if (!p->anchor_set[i]) {
		m->anchor[2 * i] = (float)v[0];
		m->anchor[2 * i + 1] = (float)v[1];
	}
	return 0;
}

static int
face_model_read_f(struct face_model_parser *p, char **tok, int ntok)
{
	struct mesh	*me = &p->m->mesh;
	uint32_t	 a[3];
	size_t		 i;
	int		 k;

	if (ntok != 5)
		return face_model_fail(p, "f needs A B C MATERIAL");
	if (p->tseen == (size_t)p->ntris)
		return face_model_fail(p, "more than %ld triangles", p->ntris);
	for (k = 0; k < 3; k++)
		if (face_model_vertex(p, tok[1 + k], &a[k]) == -1)
			return -1;
	if (a[0] == a[1] || a[1] == a[2] || a[0] == a[2])
		return face_model_fail(p, "triangle uses a vertex twice");
	for (i = 0; i < me->nmaterials; i++)
		if (strcmp(me->materials[i].name, tok[4]) == 0)
			break;
	if (i == me->nmaterials)
		return face_model_fail(p, "no material \"%.32s\" before this "
		    "line", tok[4]);
	memcpy(&me->tris[3 * p->tseen], a, sizeof(a));
	me->mat[p->tseen++] = (uint8_t)i;
	return 0;
}

static int
face_model_read_anchor(struct face_model_parser *p, char **tok, int ntok)
{
	double		x, y;
	uint32_t	v;

	if (ntok != 4)
		return face_model_fail(p, "anchor needs VERTEX X Y");
	if (face_model_vertex(p, tok[1], &v) == -1 ||
	    face_model_num(p, tok[2], "coordinate", &x) == -1 ||
	    face_model_num(p, tok[3], "coordinate", &y) == -1)
		return -1;
	p->m->anchor[2 * v] = (float)x;
	p->m->anchor[2 * v + 1] = (float)y;
	p->anchor_set[v] = 1;
	return 0;
}

static int
face_model_read_fdp(struct face_model_parser *p, char **tok, int ntok)
{
	uint32_t	v;
	int		fdp;

	if (ntok != 3)
		return face_model_fail(p, "fdp needs G.I VERTEX");
	if ((fdp = fdp_parse(tok[1], strlen(tok[1]))) == -1)
		return face_model_fail(p, "\"%.16s\" is not a feature point",
		    tok[1]);
	if (p->m->fdp[fdp] != -1)
		return face_model_fail(p, "feature point %s tied twice",
		    tok[1]);
	if (face_model_vertex(p, tok[2], &v) == -1)
		return -1;
	p->m->fdp[fdp] = (int)v;
	return 0;
}

static int
face_model_read_pivot(struct face_model_parser *p, char **tok, int ntok)
{
	struct face_model	*m = p->m;
	double			 v[3];
	size_t			 i;

	if (ntok != 5 || face_model_word(tok[1]) == -1)
		return face_model_fail(p, "pivot needs NAME X Y Z");
	if (m->npivots == FACE_MODEL_MAX_PIVOTS)
		return face_model_fail(p, "more than %d pivots",
		    FACE_MODEL_MAX_PIVOTS);
	for (i = 0; i < m->npivots; i++)
		if (strcmp(m->pivot[i].name, tok[1]) == 0)
			return face_model_fail(p, "pivot \"%s\" defined twice",
			    tok[1]);
	if (face_model_nums(p, tok + 2, 3, "coordinate", v) == -1)
		return -1;
	snprintf(m->pivot[m->npivots].name, FACE_MODEL_NAME, "%s", tok[1]);
	memcpy(m->pivot[m->npivots++].p, v, 3 * sizeof(double));
	return 0;
}

/* "d VERTEX DX DY DZ" in a morph block, "w VERTEX WEIGHT" in a rotation. */
static int
face_model_read_dw(struct face_model_parser *p, char **tok, int ntok)
{
	double		v[3];
	uint32_t	vert;
	int		d = tok[0][0] == 'd';

	if (p->fap == 0 || p->m->target[p->fap].kind !=
	    (d ? FACE_MODEL_MORPH : FACE_MODEL_ROTATE))
		return face_model_fail(p, "%s outside a \"fap N %s\" block",
		    tok[0], d ? "morph" : "rotate");
	if (d && p->nseg == 0)
		return face_model_fail(p, "d before the first seg");
	if (ntok != (d ? 5 : 3))
		return face_model_fail(p, d ? "d needs VERTEX DX DY DZ" :
		    "w needs VERTEX WEIGHT");
	if (face_model_vertex(p, tok[1], &vert) == -1)
		return -1;
	v[1] = v[2] = 0;
	if (face_model_nums(p, tok + 2, d ? 3 : 1, "value", v) == -1)
		return -1;
	if (!d && (v[0] < 0 || v[0] > 1))
		return face_model_fail(p, "weight %g is not 0 to 1", v[0]);
	return face_model_add_entry(p, vert, d ? p->nseg - 1 : 0, v);
}

/* "lipgap N": the photo's lips apart at rest, in model units. */
static int
face_model_read_lipgap(struct face_model_parser *p, char **tok, int ntok)
{
	double	v;

	if (ntok != 2)
		return face_model_fail(p, "lipgap needs one number");
	if (face_model_num(p, tok[1], "lipgap", &v) == -1)
		return -1;
	if (v < 0 || v > FACE_MODEL_MAX_LIPGAP)
		return face_model_fail(p, "lipgap %.4g out of range 0..%d", v,
		    FACE_MODEL_MAX_LIPGAP);
	p->m->lipgap = (float)v;
	return 0;
}

/*
 * The lines of livemail-model(5) after "lmm 1", by keyword; mesh: the
 * line needs "vertices" and "triangles" before it.
 */
static const struct {
	const char	*kw;
	int		 mesh;
	int		(*read)(struct face_model_parser *, char **, int);
} face_model_keywords[] = {
	{ "name", 0, face_model_read_name },
	{ "vertices", 0, face_model_read_count },
	{ "triangles", 0, face_model_read_count },
	{ "material", 0, face_model_read_material },
	{ "v", 1, face_model_read_v },
	{ "f", 1, face_model_read_f },
	{ "anchor", 1, face_model_read_anchor },
	{ "fdp", 0, face_model_read_fdp },
	{ "pivot", 0, face_model_read_pivot },
	{ "fap", 1, face_model_read_fap },
	{ "seg", 0, face_model_read_seg },
	{ "d", 0, face_model_read_dw },
	{ "w", 0, face_model_read_dw },
	{ "viseme", 0, face_model_read_mix },
	{ "expression", 0, face_model_read_mix },
	{ "lipgap", 0, face_model_read_lipgap },
};

static int
face_model_line(struct face_model_parser *p, char **tok, int ntok)
{
	size_t	i;

	if (!p->magic) {
		if (ntok != 2 || strcmp(tok[0], "lmm") != 0)
			return face_model_fail(p, "not a LiveMail model (no "
			    "\"lmm 1\")");
		if (strcmp(tok[1], "1") != 0)
			return face_model_fail(p, "version %.16s not supported",
			    tok[1]);
		p->magic = 1;
		return 0;
	}
	for (i = 0; i < sizeof(face_model_keywords) /
	    sizeof(face_model_keywords[0]); i++) {
		if (strcmp(tok[0], face_model_keywords[i].kw) != 0)
			continue;
		if (face_model_keywords[i].mesh &&
		    face_model_need_mesh(p) == -1)
			return -1;
		return face_model_keywords[i].read(p, tok, ntok);
	}
	return face_model_fail(p, "unknown keyword \"%.32s\"", tok[0]);
}

static void
face_model_init(struct face_model *m)
{
	int	i;

	memset(m, 0, sizeof(*m));
	for (i = 0; i < FDP_COUNT; i++)
		m->fdp[i] = -1;
}

int
face_model_parse(const void *buf, size_t len, struct face_model *m,
    char *err, size_t errlen)
{
	struct face_model_parser	 p;
	const char		*s = buf, *end = s + len, *nl;
	char			 line[FACE_MODEL_MAX_LINE + 1];
	char			*tok[FACE_MODEL_MAX_TOKENS];
	size_t			 n, i;
	int			 ntok, rv = -1;

	face_model_init(m);
	memset(&p, 0, sizeof(p));
	p.m = m;
	p.err = err;
	p.errlen = errlen;
	p.nverts = p.ntris = -1;
	if (len > FACE_MODEL_MAX_BYTES) {
		face_model_fail(&p, "model larger than %d bytes",
		    FACE_MODEL_MAX_BYTES);
		goto done;
	}
	while (s < end) {
		p.lineno++;
		nl = memchr(s, '\n', (size_t)(end - s));
		n = (size_t)((nl ? nl : end) - s);
		if (n > FACE_MODEL_MAX_LINE) {
			face_model_fail(&p, "line longer than %d bytes",
			    FACE_MODEL_MAX_LINE);
			goto done;
		}
		memcpy(line, s, n);
		line[n] = '\0';
		s += n + (nl ? 1 : 0);
		if (memchr(line, '\0', n) != NULL) {
			face_model_fail(&p, "NUL byte");
			goto done;
		}
		if (n > 0 && line[n - 1] == '\r')
			line[--n] = '\0';
		for (i = 0; i < n; i++)
			if (line[i] == '#') {
				line[i] = '\0';
				break;
			}
		ntok = 0;
		for (i = 0; line[i] != '\0';) {
			while (line[i] == ' ' || line[i] == '\t')
				line[i++] = '\0';
			if (line[i] == '\0')
				break;
			if (ntok == FACE_MODEL_MAX_TOKENS) {
				face_model_fail(&p, "more than %d words",
				    FACE_MODEL_MAX_TOKENS);
				goto done;
			}
			tok[ntok++] = &line[i];
			while (line[i] != '\0' && line[i] != ' ' &&
			    line[i] != '\t')
				i++;
		}
		if (ntok > 0 && face_model_line(&p, tok, ntok) == -1)
			goto done;
	}
	p.lineno = 0;
	if (face_model_close_block(&p) == -1)
		goto done;
	if (!p.magic) {
		face_model_fail(&p, "empty model");
		goto done;
	}
	if (p.nverts < 0 || p.ntris < 0) {
		face_model_fail(&p, "no \"vertices\" and \"triangles\"");
		goto done;
	}
	if (p.vseen != (size_t)p.nverts || p.tseen != (size_t)p.ntris) {
		face_model_fail(&p, "%zu of %ld vertices and %zu of %ld "
		    "triangles", p.vseen, p.nverts, p.tseen, p.ntris);
		goto done;
	}
	for (i = 0; i < FDP_COUNT; i++) {
		const struct fdp_point	*fp = fdp_get((int)i);

		if (fp->required && m->fdp[i] == -1) {
			face_model_fail(&p, "feature point %d.%d is not tied "
			    "to a vertex", fp->group, fp->index);
			goto done;
		}
	}
	if (face_model_update(m, err, errlen) == -1)
		goto done;
	rv = 0;
done:
	free(p.anchor_set);
	free(p.stamp);
	free(p.ent);
	if (rv == -1)
		face_model_free(m);
	return rv;
}

int
face_model_load(const char *path, struct face_model *m, char *err,
    size_t errlen)
{
	char	*buf;
	size_t	 len;
	int	 rv;

	face_model_init(m);
	if (file_read(path, FACE_MODEL_MAX_BYTES, &buf, &len, err,
	    errlen) == -1) {
		if (errno == EINVAL || errno == EFBIG)
			snprintf(err, errlen, "%s: not a regular file of at "
			    "most %d bytes", path, FACE_MODEL_MAX_BYTES);
		return -1;
	}
	rv = face_model_parse(buf, len, m, err, errlen);
	free(buf);
	if (rv == -1) {
		char	tmp[512];

		snprintf(tmp, sizeof(tmp), "%s: %s", path, err);
		snprintf(err, errlen, "%s", tmp);
	}
	return rv;
}

static const float *
face_model_pos(const struct face_model *m, int group, int index)
{
	int	i = fdp_find(group, index);

	if (i < 0 || m->fdp[i] < 0)
		return NULL;
	return &m->mesh.pos[3 * m->fdp[i]];
}

int
face_model_update(struct face_model *m, char *err, size_t errlen)
{
	static const struct {
		int		 u, g1, i1, g2, i2, axis;
		const char	*what;
	} def[] = {
		/* Annex C, Table C-2 (FAPU), in the face's own axes. */
		{ FDP_UNIT_IRISD, 3, 1, 3, 3, 1, "IRISD0 (3.1 - 3.3)" },
		{ FDP_UNIT_ES, 3, 5, 3, 6, 0, "ES0 (3.5 - 3.6)" },
		{ FDP_UNIT_ENS, 3, 5, 9, 15, 1, "ENS0 (3.5 - 9.15)" },
		{ FDP_UNIT_MNS, 9, 15, 2, 2, 1, "MNS0 (9.15 - 2.2)" },
		{ FDP_UNIT_MW, 8, 3, 8, 4, 0, "MW0 (8.3 - 8.4)" }
	};
	const float	*top, *chin, *a, *b;
	double		 up[2], len, d;
	size_t		 i, j, k;
	int		 n, c, e;

	top = face_model_pos(m, 11, 4);
	chin = face_model_pos(m, 2, 1);
	if (top == NULL || chin == NULL) {
		snprintf(err, errlen, "feature points 11.4 and 2.1 needed");
		return -1;
	}
	/* The symmetry axis, chin to top of skull, is the face's "up". */
	up[0] = top[0] - chin[0];
	up[1] = top[1] - chin[1];
	len = hypot(up[0], up[1]);
	if (!(len > 0) || !isfinite(len)) {
		snprintf(err, errlen, "11.4 and 2.1 coincide");
		return -1;
	}
	up[0] /= len;
	up[1] /= len;
	memset(m->axes, 0, sizeof(m->axes));
	m->axes[0][0] = up[1];
	m->axes[0][1] = -up[0];
	m->axes[1][0] = up[0];
	m->axes[1][1] = up[1];
	m->axes[2][2] = 1;
	m->fapu[FDP_UNIT_NONE] = 0;
	m->fapu[FDP_UNIT_AU] = 1e-5;
	for (i = 0; i < sizeof(def) / sizeof(def[0]); i++) {
		a = face_model_pos(m, def[i].g1, def[i].i1);
		b = face_model_pos(m, def[i].g2, def[i].i2);
		if (a == NULL || b == NULL) {
			snprintf(err, errlen, "FAPU %s: point missing",
			    def[i].what);
			return -1;
		}
		d = (a[0] - b[0]) * m->axes[def[i].axis][0] +
		    (a[1] - b[1]) * m->axes[def[i].axis][1];
		if (!(d > 0) || !isfinite(d)) {
			snprintf(err, errlen, "FAPU %s is not positive",
			    def[i].what);
			return -1;
		}
		m->fapu[def[i].u] = d / 1024;
	}
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		struct face_model_target	*t = &m->target[n];
		double				 f;

		if (t->kind != FACE_MODEL_MORPH)
			continue;
		f = m->fapu[fdp_fap_get(n)->unit];
		for (k = 0; k < t->nkeys; k++)
			for (j = 0; j < t->n; j++) {
				size_t		 at = (k * t->n + j) * 3;
				const double	*s = &t->disp[at];
				float		*o = &t->scaled[at];

				for (c = 0; c < 3; c++) {
					d = 0;
					for (e = 0; e < 3; e++)
						d += s[e] * m->axes[e][c];
					o[c] = (float)(d * f);
				}
			}
	}
	return 0;
}

void
face_model_free(struct face_model *m)
{
	int	n;

	mesh_free(&m->mesh);
	free(m->anchor);
	for (n = 0; n <= FDP_FAP_COUNT; n++) {
		free(m->target[n].vert);
		free(m->target[n].disp);
		free(m->target[n].scaled);
		free(m->target[n].weight);
	}
	face_model_init(m);
}

static void *
face_model_dup(const void *p, size_t n)
{
	void	*q;

	if (p == NULL)
		return NULL;
	if ((q = malloc(n ? n : 1)) != NULL)
		memcpy(q, p, n);
	return q;
}

int
face_model_copy(struct face_model *dst, const struct face_model *src)
{
	int	n;

	memcpy(dst, src, sizeof(*dst));
	memset(&dst->mesh, 0, sizeof(dst->mesh));
	dst->anchor = NULL;
	for (n = 0; n <= FDP_FAP_COUNT; n++) {
		dst->target[n].vert = NULL;
		dst->target[n].disp = NULL;
		dst->target[n].scaled = NULL;
		dst->target[n].weight = NULL;
	}
	if (mesh_copy(&dst->mesh, &src->mesh) == -1)
		goto fail;
	if ((dst->anchor = face_model_dup(src->anchor, src->mesh.nverts * 2 *
	    sizeof(float))) == NULL)
		goto fail;
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*s = &src->target[n];
		struct face_model_target	*d = &dst->target[n];
		size_t				 nd = s->nkeys * s->n * 3;

		if (s->kind == FACE_MODEL_NONE)
			continue;
		if ((d->vert = face_model_dup(s->vert,
		    s->n * sizeof(uint32_t))) == NULL)
			goto fail;
		if (s->kind == FACE_MODEL_MORPH &&
		    ((d->disp = face_model_dup(s->disp,
		    nd * sizeof(double))) == NULL ||
		    (d->scaled = face_model_dup(s->scaled,
		    nd * sizeof(float))) == NULL))
			goto fail;
		if (s->kind == FACE_MODEL_ROTATE && (d->weight =
		    face_model_dup(s->weight, s->n * sizeof(float))) == NULL)
			goto fail;
	}
	return 0;
fail:
	face_model_free(dst);
	return -1;
}

int
face_model_mesh_init(const struct face_model *m, struct mesh *out)
{
	return mesh_copy(out, &m->mesh);
}

/* Rotation matrix about unit axis a by angle t (Rodrigues). */
static void
face_model_rotmat(const double *a, double t, float r[9])
{
	double	c = cos(t), s = sin(t), k = 1 - c;

	r[0] = (float)(c + a[0] * a[0] * k);
	r[1] = (float)(a[0] * a[1] * k - a[2] * s);
	r[2] = (float)(a[0] * a[2] * k + a[1] * s);
	r[3] = (float)(a[1] * a[0] * k + a[2] * s);
	r[4] = (float)(c + a[1] * a[1] * k);
	r[5] = (float)(a[1] * a[2] * k - a[0] * s);
	r[6] = (float)(a[2] * a[0] * k - a[1] * s);
	r[7] = (float)(a[2] * a[1] * k + a[0] * s);
	r[8] = (float)(c + a[2] * a[2] * k);
}

static void
face_model_rotate(const struct face_model *m, const struct face_model_target *t,
    double value, float *pos)
{
	const double	*pv = m->pivot[t->pivot].p;
	double		 axis[3], angle;
	float		 r1[9], rw[9], *r, x, y, z, w;
	size_t		 i;
	int		 c;

	if (value < t->lo)
		value = t->lo;
	if (value > t->hi)
		value = t->hi;
	angle = value * m->fapu[FDP_UNIT_AU];
	for (c = 0; c < 3; c++)
		axis[c] = m->axes[t->axis][c] * t->sign;
	face_model_rotmat(axis, angle, r1);
	for (i = 0; i < t->n; i++) {
		float	*p = &pos[3 * t->vert[i]];

		w = t->weight[i];
		if (w == 0)
			continue;
		if (w == 1)
			r = r1;
		else {
			face_model_rotmat(axis, angle * w, rw);
			r = rw;
		}
		x = p[0] - (float)pv[0];
		y = p[1] - (float)pv[1];
		z = p[2] - (float)pv[2];
		p[0] = r[0] * x + r[1] * y + r[2] * z + (float)pv[0];
		p[1] = r[3] * x + r[4] * y + r[5] * z + (float)pv[1];
		p[2] = r[6] * x + r[7] * y + r[8] * z + (float)pv[2];
	}
}

static int
face_model_clampi(int v, int lo, int hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/*
 * A model whose neutral lips are apart (the photo's smile) closes them
 * as far as the FAPs press the lips (face_model.h).
 */
static void
face_model_lipgap(const struct face_model *m, float *eff)
{
	static const int	up[] = { 4, 8, 9 }, lo[] = { 5, 10, 11 };
	static const int	upo[] = { 51, 55, 56 }, loo[] = { 52, 57, 58 };
	float			g, c, gap;
	size_t			i;

	if (m->lipgap <= 0 || !(m->fapu[FDP_UNIT_MNS] > 0))
		return;
	gap = (float)(m->lipgap / m->fapu[FDP_UNIT_MNS]);
	g = eff[3] - eff[4] - eff[5];
	c = (FACE_MODEL_SPEAK - g) / (FACE_MODEL_SPEAK + FACE_MODEL_PRESS);
	if (c <= 0)
		return;
	if (c > 1)
		c = 1;
	for (i = 0; i < 3; i++) {
		/*
		 * The FAPs' own press is for lips that start shut. An
		 * adapted face's tables move its lips about 1.5 times as
		 * far as the units say: 0.25 + 0.45 meets them rather
		 * than crossing one lip over the other (0.4 + 0.56 hid
		 * half the upper lip under the lower).
		 */
		eff[up[i]] = eff[up[i]] * (1 - 0.9f * c) + 0.25f * c * gap;
		eff[lo[i]] = eff[lo[i]] * (1 - 0.9f * c) + 0.45f * c * gap;
		eff[upo[i]] += 0.21f * c * gap;
		eff[loo[i]] += 0.31f * c * gap;
	}
}

int
face_model_deform(const struct face_model *m, const struct fap_frame *f,
    struct mesh *out)
{
	float	eff[FDP_FAP_COUNT + 1], vis[FDP_FAP_COUNT + 1];
	float	ex[FDP_FAP_COUNT + 1];
	size_t	i, j;
	int	n, k;

	if (out->nverts != m->mesh.nverts || out->pos == NULL)
		return -1;
	memcpy(out->pos, m->mesh.pos, m->mesh.nverts * 3 * sizeof(float));
	if (f == NULL)
		return 0;
	memset(vis, 0, sizeof(vis));
	memset(ex, 0, sizeof(ex));
	for (n = 0; n <= FDP_FAP_COUNT; n++)
		eff[n] = (n >= 3 && f->set[n]) ? (float)f->value[n] : 0;
	if (f->set[1]) {
		int	s1 = face_model_clampi(f->viseme.select1, 0,
		    FAP_VISEMES - 1);
		int	s2 = face_model_clampi(f->viseme.select2, 0,
		    FAP_VISEMES - 1);
		float	w = face_model_clampi(f->viseme.blend, 0, 63) / 63.0f;

		for (n = 3; n <= FDP_FAP_COUNT; n++)
			vis[n] = w * m->viseme[s1][n] +
			    (1 - w) * m->viseme[s2][n];
	}
	if (f->set[2]) {
		int	s1 = face_model_clampi(f->expression.select1, 0,
			    FAP_EXPRESSIONS - 1);
		int	s2 = face_model_clampi(f->expression.select2, 0,
			    FAP_EXPRESSIONS - 1);
		float	i1 = face_model_clampi(f->expression.intensity1, 0,
		    63) / 63.0f;
		float	i2 = face_model_clampi(f->expression.intensity2, 0,
		    63) / 63.0f;

		for (n = 3; n <= FDP_FAP_COUNT; n++)
			ex[n] = i1 * m->expression[s1][n] +
			    i2 * m->expression[s2][n];
	}
	/* High-level FAPs average where both move a FAP, then add. */
	for (n = 3; n <= FDP_FAP_COUNT; n++)
		eff[n] += (vis[n] != 0 && ex[n] != 0) ?
		    (vis[n] + ex[n]) / 2 : vis[n] + ex[n];
	/* A frame that shapes the jaw: the photo's lips apart are its to close. */
	if (f->set[3])
		face_model_lipgap(m, eff);

	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*t = &m->target[n];
		const float			*d0, *d1;
		float				 v = eff[n], u;

		if (t->kind != FACE_MODEL_MORPH || v == 0)
			continue;
		if (v <= t->key[0])
			v = t->key[0];
		if (v >= t->key[t->nkeys - 1])
			v = t->key[t->nkeys - 1];
		for (k = 0; k + 2 < (int)t->nkeys && v > t->key[k + 1]; k++)
			;
		u = (v - t->key[k]) / (t->key[k + 1] - t->key[k]);
		d0 = &t->scaled[(size_t)k * t->n * 3];
		d1 = d0 + t->n * 3;
		for (i = 0; i < t->n; i++) {
			float	*p = &out->pos[3 * t->vert[i]];

			for (j = 0; j < 3; j++)
				p[j] += d0[3 * i + j] +
				    u * (d1[3 * i + j] - d0[3 * i + j]);
		}
	}
	for (k = 0; k < (int)(sizeof(face_model_rot_order) /
	    sizeof(int)); k++) {
		n = face_model_rot_order[k];
		if (m->target[n].kind == FACE_MODEL_ROTATE && eff[n] != 0)
			face_model_rotate(m, &m->target[n], eff[n], out->pos);
	}
	return 0;
}

int
face_model_range(const struct face_model *m, int n, float *lo, float *hi)
{
	const struct face_model_target	*t;

	*lo = *hi = 0;
	if (n < 3 || n > FDP_FAP_COUNT)
		return 0;
	t = &m->target[n];
	if (t->kind == FACE_MODEL_MORPH) {
		*lo = t->key[0];
		*hi = t->key[t->nkeys - 1];
		return 1;
	}
	if (t->kind == FACE_MODEL_ROTATE) {
		*lo = t->lo;
		*hi = t->hi;
		return 1;
	}
	return 0;
}

int
face_model_fdp_vertex(const struct face_model *m, int group, int index)
{
	int	i = fdp_find(group, index);

	return i < 0 ? -1 : m->fdp[i];
}

/* The writer: the inverse of the parser, numbers without the locale. */

static void
face_model_wnum(struct wbuf *b, double v, int decimals)
{
	wbuf_addc(b, ' ');
	wbuf_fixed(b, v, decimals);
}

static void
face_model_wword(struct wbuf *b, const char *s)
{
	wbuf_addc(b, ' ');
	wbuf_addstr(b, s);
}

/* The mesh: counts, materials, v and f lines, anchors, fdp ties. */
static void
face_model_write_mesh(struct wbuf *b, const struct face_model *m)
{
	const struct mesh	*me = &m->mesh;
	char			 lab[8];
	size_t			 i;
	int			 n, c;

	wbuf_addstr(b, "vertices ");
	wbuf_uint(b, me->nverts);
	wbuf_addstr(b, "\ntriangles ");
	wbuf_uint(b, me->ntris);
	wbuf_addc(b, '\n');
	for (i = 0; i < me->nmaterials; i++) {
		wbuf_addstr(b, "material");
		face_model_wword(b, me->materials[i].name);
		face_model_wword(b, me->materials[i].textured ? "textured" :
		    "plain");
		for (c = 0; c < 4; c++)
			face_model_wnum(b, me->materials[i].rgba[c], 4);
		wbuf_addc(b, '\n');
	}
	for (i = 0; i < me->nverts; i++) {
		wbuf_addc(b, 'v');
		for (c = 0; c < 3; c++)
			face_model_wnum(b, me->pos[3 * i + c], 4);
		face_model_wnum(b, me->uv[2 * i], 6);
		face_model_wnum(b, me->uv[2 * i + 1], 6);
		wbuf_addc(b, '\n');
	}
	for (i = 0; i < me->ntris; i++) {
		wbuf_addc(b, 'f');
		for (c = 0; c < 3; c++) {
			wbuf_addc(b, ' ');
			wbuf_uint(b, me->tris[3 * i + c]);
		}
		face_model_wword(b, me->materials[me->mat[i]].name);
		wbuf_addc(b, '\n');
	}
	for (i = 0; i < me->nverts; i++) {
		if (m->anchor[2 * i] == me->pos[3 * i] &&
		    m->anchor[2 * i + 1] == me->pos[3 * i + 1])
			continue;
		wbuf_addstr(b, "anchor ");
		wbuf_uint(b, i);
		face_model_wnum(b, m->anchor[2 * i], 4);
		face_model_wnum(b, m->anchor[2 * i + 1], 4);
		wbuf_addc(b, '\n');
	}
	for (n = 0; n < FDP_COUNT; n++) {
		if (m->fdp[n] < 0)
			continue;
		wbuf_addstr(b, "fdp");
		face_model_wword(b, fdp_label(n, lab, sizeof(lab)));
		wbuf_addc(b, ' ');
		wbuf_uint(b, (uint64_t)m->fdp[n]);
		wbuf_addc(b, '\n');
	}
}

/* "fap N rotate AXIS PIVOT LO HI" and its w lines. */
static void
face_model_write_rotate(struct wbuf *b, const struct face_model *m, int n)
{
	static const char		*ax[] = { "x", "y", "z" };
	const struct face_model_target	*t = &m->target[n];
	size_t				 i;

	wbuf_addstr(b, " rotate ");
	if (t->sign < 0)
		wbuf_addc(b, '-');
	wbuf_addstr(b, ax[t->axis]);
	face_model_wword(b, m->pivot[t->pivot].name);
	face_model_wnum(b, t->lo, 0);
	face_model_wnum(b, t->hi, 0);
	wbuf_addstr(b, "  # ");
	wbuf_addstr(b, fdp_fap_get(n)->name);
	wbuf_addc(b, '\n');
	for (i = 0; i < t->n; i++) {
		wbuf_addstr(b, "w ");
		wbuf_uint(b, t->vert[i]);
		face_model_wnum(b, t->weight[i], 6);
		wbuf_addc(b, '\n');
	}
}

/* "fap N morph", then per segment its seg line and d lines (slopes). */
static void
face_model_write_morph(struct wbuf *b, const struct face_model *m, int n)
{
	const struct face_model_target	*t = &m->target[n];
	size_t				 j, k;
	int				 c;

	wbuf_addstr(b, " morph  # ");
	wbuf_addstr(b, fdp_fap_get(n)->name);
	wbuf_addc(b, '\n');
	for (k = 0; k + 1 < t->nkeys; k++) {
		double	span = (double)t->key[k + 1] - t->key[k];

		wbuf_addstr(b, "seg");
		face_model_wnum(b, t->key[k], 3);
		face_model_wnum(b, t->key[k + 1], 3);
		wbuf_addc(b, '\n');
		for (j = 0; j < t->n; j++) {
			const double	*d0 = &t->disp[(k * t->n + j) * 3];
			const double	*d1 = d0 + t->n * 3;
			double		 s[3];
			int		 nz = 0;

			for (c = 0; c < 3; c++) {
				s[c] = (d1[c] - d0[c]) / span;
				/* 1e-6 FAPU a unit is below any use. */
				if (fabs(s[c]) < 5e-7)
					s[c] = 0;
				nz |= s[c] != 0;
			}
			if (!nz)
				continue;
			wbuf_addstr(b, "d ");
			wbuf_uint(b, t->vert[j]);
			for (c = 0; c < 3; c++)
				face_model_wnum(b, s[c], 6);
			wbuf_addc(b, '\n');
		}
	}
}

/* The viseme and expression tables, one row a line. */
static void
face_model_write_mix(struct wbuf *b, const struct face_model *m)
{
	size_t	k;
	int	n, c;

	for (c = 0; c < 2; c++) {
		int	 rows = c ? FAP_EXPRESSIONS : FAP_VISEMES;

		for (k = 1; k < (size_t)rows; k++) {
			const float	*row = c ? m->expression[k] :
			    m->viseme[k];

			wbuf_addstr(b, c ? "expression " : "viseme ");
			wbuf_uint(b, k);
			for (n = 3; n <= FDP_FAP_COUNT; n++) {
				if (row[n] == 0)
					continue;
				wbuf_addc(b, ' ');
				wbuf_uint(b, (uint64_t)n);
				wbuf_addc(b, '=');
				wbuf_fixed(b, row[n], 3);
			}
			wbuf_addc(b, '\n');
		}
	}
}

int
face_model_write(const struct face_model *m, uint8_t **out, size_t *outlen,
    char *err, size_t errlen)
{
	struct wbuf	b;
	size_t		i;
	int		n, c;

	wbuf_init(&b);
	wbuf_addstr(&b, "# LiveMail face model, see livemail-model(5)\n"
	    "lmm 1\n");
	if (m->name[0] != '\0') {
		wbuf_addstr(&b, "name");
		face_model_wword(&b, m->name);
		wbuf_addc(&b, '\n');
	}
	face_model_write_mesh(&b, m);
	for (i = 0; i < m->npivots; i++) {
		wbuf_addstr(&b, "pivot");
		face_model_wword(&b, m->pivot[i].name);
		for (c = 0; c < 3; c++)
			face_model_wnum(&b, m->pivot[i].p[c], 4);
		wbuf_addc(&b, '\n');
	}
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		if (m->target[n].kind == FACE_MODEL_NONE)
			continue;
		wbuf_addstr(&b, "fap ");
		wbuf_uint(&b, (uint64_t)n);
		if (m->target[n].kind == FACE_MODEL_ROTATE)
			face_model_write_rotate(&b, m, n);
		else
			face_model_write_morph(&b, m, n);
	}
	face_model_write_mix(&b, m);
	if (m->lipgap > 0) {
		wbuf_addstr(&b, "lipgap");
		face_model_wnum(&b, m->lipgap, 2);
		wbuf_addc(&b, '\n');
	}
	if (wbuf_finish(&b, out, outlen) == -1) {
		snprintf(err, errlen, "cannot write the model (out of memory "
		    "or a non-finite number)");
		return -1;
	}
	return 0;
}
