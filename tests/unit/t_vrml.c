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

/* Unit tests of core/face/vrml.c: structure, numbers, options, errors. */

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "tap.h"
#include "testmesh.h"
#include "vrml.h"

static char	*text;

static int
write(const struct mesh *m, const struct vrml_opts *o, char *err,
    size_t errlen)
{
	uint8_t	*out;
	size_t	 len;

	free(text);
	text = NULL;
	err[0] = '\0';
	if (vrml_write(m, o, &out, &len, err, errlen) == -1)
		return -1;
	if ((text = malloc(len + 1)) == NULL)
		return -1;
	memcpy(text, out, len);
	text[len] = '\0';
	free(out);
	return (int)strlen(text) == (int)len ? 0 : -1;
}

/* Read n numbers after the first "point [" following `after`. */
static int
points(const char *after, float *v, size_t n)
{
	const char	*p = strstr(text, after);
	char		*end;
	size_t		 i;

	if (p == NULL || (p = strstr(p, "point [")) == NULL)
		return -1;
	p += strlen("point [");
	for (i = 0; i < n; i++) {
		while (*p == ' ' || *p == '\n' || *p == '\t' || *p == ',')
			p++;
		v[i] = strtof(p, &end);
		if (end == p)
			return -1;
		p = end;
	}
	while (*p == ' ' || *p == '\n' || *p == '\t' || *p == ',')
		p++;
	return *p == ']' ? 0 : -1;
}

/* Read n numbers as points() does; *maxd: their largest distance from want. */
static int
points_diff(const char *after, const float *want, size_t n, double *maxd)
{
	float	*v = calloc(n, sizeof(*v));
	size_t	 i;
	int	 rv;

	*maxd = 0;
	if (v == NULL)
		return -1;
	rv = points(after, v, n);
	for (i = 0; rv == 0 && i < n; i++)
		if (fabs(v[i] - want[i]) > *maxd)
			*maxd = fabs(v[i] - want[i]);
	free(v);
	return rv;
}

static void
bad(const struct mesh *m, const struct vrml_opts *o, const char *want,
    const char *name)
{
	char	err[256];
	int	rv = write(m, o, err, sizeof(err));

	tap_refuses(1, rv, err, want, name);
}

/* The same bytes again, and in a comma-decimal locale. */
static void
t_same(struct mesh *m)
{
	char			err[256], *first;

	first = strdup(text);
	write(m, NULL, err, sizeof(err));
	tap_ok(first != NULL && strcmp(first, text) == 0, "deterministic");
	if (setlocale(LC_ALL, "de_DE.UTF-8") != NULL ||
	    setlocale(LC_ALL, "fr_FR.UTF-8") != NULL) {
		write(m, NULL, err, sizeof(err));
		tap_ok(strcmp(first, text) == 0, "the same bytes in a "
		    "comma-decimal locale");
		setlocale(LC_ALL, "C");
	} else
		tap_diag("no de_DE/fr_FR locale to try");
	free(first);
}

/* Options: strings escaped, size, precision. */
static void
t_options(struct mesh *m)
{
	struct vrml_opts	o;
	char			err[256], *p;
	double			ext;
	int			rv;

	memset(&o, 0, sizeof(o));
	o.texture_url = "my \"tex\"\\1.png";
	o.title = "Zoë";
	o.size = 0.2;
	rv = write(m, &o, err, sizeof(err));
	tap_ok(rv == 0 && strstr(text, "url \"my \\\"tex\\\"\\\\1.png\"") &&
	    strstr(text, "title \"Zoë\""), "strings escaped as SFString");
	p = rv == 0 ? strstr(text, "\tscale ") : NULL;
	ext = p ? strtod(p + 7, NULL) * 2 * TESTMESH_R : 0;
	tap_ok(fabs(ext - 0.2) < 1e-4, "size 0.2 scales the largest extent "
	    "to 0.2 (%g)", ext);
	tap_ok(rv == 0 && strstr(text, "\ttranslation -0.213333 -0.25 0\n"),
	    "and centres the bounding box");

	memset(&o, 0, sizeof(o));
	o.pos_decimals = 1;
	write(m, &o, err, sizeof(err));
	tap_ok(strstr(text, "\t376 300 0,\n") != NULL,
	    "pos_decimals bounds the precision");
}

/* What the writer refuses. */
static void
t_bad(struct mesh *m)
{
	struct mesh		m2;
	struct vrml_opts	o;

	memset(&o, 0, sizeof(o));
	o.texture_url = "a\nb";
	bad(m, &o, "control character", "a newline in the url");
	o.texture_url = "";
	bad(m, &o, "empty texture url", "an empty url");
	o.texture_url = NULL;
	o.size = -1;
	bad(m, &o, "bad size", "a negative size");
	o.size = NAN;
	bad(m, &o, "bad size", "a NaN size");

	mesh_copy(&m2, m);
	m2.tris[7] = (uint32_t)m2.nverts;
	bad(&m2, NULL, "uses vertex", "an index out of range");
	m2.tris[7] = 0;
	m2.mat[3] = 9;
	bad(&m2, NULL, "uses material 9", "a material out of range");
	m2.mat[3] = 0;
	m2.pos[5] = NAN;
	bad(&m2, NULL, "vertex 1 is not finite", "a NaN position");
	m2.pos[5] = 1e30f;
	bad(&m2, NULL, "out of range", "a position too large to print");
	m2.pos[5] = 0;
	m2.nmaterials = 0;
	bad(&m2, NULL, "materials", "no materials");
	mesh_free(&m2);
	memset(&m2, 0, sizeof(m2));
	bad(&m2, NULL, "empty", "an empty mesh");
}

int
main(void)
{
	struct mesh		 m;
	char			 err[256], *p;
	double			 maxd;
	size_t			 i, ntex = 0;
	int			 digitcomma = 0, rv;

	if (testmesh_make(&m, 12, 16) == -1)
		return 1;
	for (i = 0; i < m.ntris; i++)
		ntex += m.mat[i] == 0;
	tap_diag("%zu vertices, %zu triangles, %zu textured", m.nverts,
	    m.ntris, ntex);

	rv = write(&m, NULL, err, sizeof(err));
	tap_ok(rv == 0, "writes the test mesh");
	if (rv != 0) {
		tap_diag("%s", err);
		return tap_done();
	}
	tap_ok(strncmp(text, "#VRML V2.0 utf8\n", 16) == 0,
	    "the VRML97 header line");
	tap_ok(testmesh_count(text, "DEF LM_COORD Coordinate") == 1 &&
	    testmesh_count(text, "coord USE LM_COORD") == 2,
	    "one Coordinate, shared by the other two Shapes");
	tap_ok(testmesh_count(text, "DEF LM_TEXCOORD TextureCoordinate") ==
	    1 && testmesh_count(text, "USE LM_TEXCOORD") == 0,
	    "one TextureCoordinate");
	tap_ok(testmesh_count(text, " Shape {") == 3,
	    "a Shape per used material");
	tap_ok(strstr(text, "unused") == NULL, "the unused material is left "
	    "out");
	tap_ok(strstr(text, "DEF M2_teeth__white_ Shape") != NULL,
	    "material names become valid DEF names");
	tap_ok(testmesh_count(text, "-1,") == (int)(m.ntris + ntex),
	    "one -1 per face in coordIndex and texCoordIndex");
	tap_ok(testmesh_count(text, "texCoordIndex") == 1 &&
	    testmesh_count(text, "coordIndex") == 3, "texCoordIndex only where "
	    "textured");
	tap_ok(testmesh_count(text, "url \"texture.png\"") == 1,
	    "ImageTexture url texture.png");
	tap_ok(testmesh_count(text, "solid TRUE") == 3 &&
	    testmesh_count(text, "ccw TRUE") == 3, "solid TRUE ccw TRUE");
	tap_ok(strstr(text, "diffuseColor 0.4845 0.1517 0.1517") != NULL,
	    "flat colours converted from linear to sRGB");
	tap_ok(strstr(text, "Transform {\n\tchildren") != NULL,
	    "no normalisation unless asked");
	for (p = text; p[0] != '\0' && p[1] != '\0' && p[2] != '\0'; p++)
		if (p[0] >= '0' && p[0] <= '9' && p[1] == ',' &&
		    p[2] >= '0' && p[2] <= '9')
			digitcomma++;
	tap_ok(digitcomma == 0, "no comma between digits");

	rv = points_diff("Coordinate {", m.pos, m.nverts * 3, &maxd);
	tap_ok(rv == 0 && maxd <= 0.0006, "points read back within 0.0006 "
	    "(max %g)", maxd);
	rv = points_diff("TextureCoordinate {", m.uv, m.nverts * 2, &maxd);
	tap_ok(rv == 0 && maxd <= 0.000005, "uv read back within 5e-6 "
	    "(max %g)", maxd);

	t_same(&m);
	t_options(&m);
	t_bad(&m);

	mesh_free(&m);
	free(text);
	return tap_done();
}
