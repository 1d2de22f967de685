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
 * VRML97 writer (ISO/IEC 14772-1:1997). The coordinates are written once
 * (DEF/USE) and shared by every Shape, so vertex indices stay the mesh's.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "vrml.h"
#include "wbuf.h"

#define VRML_COORD_DEF		"LM_COORD"
#define VRML_TEXCOORD_DEF	"LM_TEXCOORD"
#define VRML_CREASE		"1"	/* radians: smooth within a part */

/*
 * VRML97 colours have no colour space of their own; browsers put them
 * in the frame buffer as they are, that is as sRGB. struct mesh keeps
 * linear colours (as glTF does), hence the transfer function.
 */
static double
vrml_srgb(double c)
{
	if (c <= 0)
		return 0;
	if (c >= 1)
		return 1;
	return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

/* SFString (14772-1 5.9): double quotes, with \" and \\ escaped. */
static int
vrml_string(struct wbuf *b, const char *s)
{
	wbuf_addc(b, '"');
	for (; *s != '\0'; s++) {
		if ((unsigned char)*s < 0x20 || *s == 0x7f)
			return -1;
		if (*s == '"' || *s == '\\')
			wbuf_addc(b, '\\');
		wbuf_addc(b, *s);
	}
	wbuf_addc(b, '"');
	return 0;
}

/*
 * A DEF name (14772-1 Annex A, Id) from the material's name: letters,
 * digits and '_' only, prefixed so it never starts with a digit.
 */
static void
vrml_defname(struct wbuf *b, size_t i, const char *name)
{
	size_t	k;

	wbuf_addc(b, 'M');
	wbuf_uint(b, i);
	if (name[0] != '\0')
		wbuf_addc(b, '_');
	for (k = 0; k < sizeof(((struct mesh_material *)0)->name) &&
	    name[k] != '\0'; k++) {
		if ((name[k] >= 'a' && name[k] <= 'z') ||
		    (name[k] >= 'A' && name[k] <= 'Z') ||
		    (name[k] >= '0' && name[k] <= '9'))
			wbuf_addc(b, name[k]);
		else
			wbuf_addc(b, '_');
	}
}

static void
vrml_faces(struct wbuf *b, const struct mesh *m, size_t mat,
    const char *field)
{
	size_t	t;
	int	k, n = 0;

	wbuf_printf(b, "\t\t\t\t%s [\n", field);
	for (t = 0; t < m->ntris; t++) {
		if (m->mat[t] != mat)
			continue;
		wbuf_addstr(b, n == 0 ? "\t\t\t\t\t" : " ");
		for (k = 0; k < 3; k++) {
			wbuf_uint(b, m->tris[3 * t + k]);
			wbuf_addc(b, ' ');
		}
		wbuf_addstr(b, "-1,");
		if (++n == 6) {
			wbuf_addc(b, '\n');
			n = 0;
		}
	}
	if (n != 0)
		wbuf_addc(b, '\n');
	wbuf_addstr(b, "\t\t\t\t]\n");
}

static void
vrml_points(struct wbuf *b, const float *v, size_t n, int dim, int decimals)
{
	size_t	i;
	int	k;

	for (i = 0; i < n; i++) {
		wbuf_addstr(b, "\t\t\t\t\t\t");
		for (k = 0; k < dim; k++) {
			if (k > 0)
				wbuf_addc(b, ' ');
			wbuf_fixed(b, v[(size_t)dim * i + (size_t)k], decimals);
		}
		wbuf_addstr(b, ",\n");
	}
}

static void
vrml_shape(struct wbuf *b, const struct mesh *m, size_t mat,
    const char *url, int pos_dec, int uv_dec, int *coord_done,
    int *tc_done)
{
	const struct mesh_material	*mt = &m->materials[mat];
	int				 k;

	wbuf_addstr(b, "\t\tDEF ");
	vrml_defname(b, mat, mt->name);
	wbuf_addstr(b, " Shape {\n\t\t\tappearance Appearance {\n");
	if (mt->textured) {
		/*
		 * No Material node: lighting is off and the texture shows as
		 * it is (14772-1 4.14.2): the photo carries its own light.
		 * Clamped, so border texels do not bleed across.
		 */
		wbuf_addstr(b, "\t\t\t\ttexture ImageTexture {\n"
		    "\t\t\t\t\turl ");
		vrml_string(b, url);
		wbuf_addstr(b, "\n\t\t\t\t\trepeatS FALSE\n"
		    "\t\t\t\t\trepeatT FALSE\n\t\t\t\t}\n");
	} else {
		wbuf_addstr(b, "\t\t\t\tmaterial Material {\n"
		    "\t\t\t\t\tdiffuseColor");
		for (k = 0; k < 3; k++) {
			wbuf_addc(b, ' ');
			wbuf_fixed(b, vrml_srgb(mt->rgba[k]), 4);
		}
		wbuf_addc(b, '\n');
		if (mt->rgba[3] < 1) {
			wbuf_addstr(b, "\t\t\t\t\ttransparency ");
			wbuf_fixed(b, 1 - (mt->rgba[3] < 0 ? 0 : mt->rgba[3]),
			    4);
			wbuf_addc(b, '\n');
		}
		wbuf_addstr(b, "\t\t\t\t}\n");
	}
	wbuf_addstr(b, "\t\t\t}\n\t\t\tgeometry IndexedFaceSet {\n"
	    "\t\t\t\tsolid TRUE\n\t\t\t\tccw TRUE\n"
	    "\t\t\t\tcreaseAngle " VRML_CREASE "\n");
	if (*coord_done)
		wbuf_addstr(b, "\t\t\t\tcoord USE " VRML_COORD_DEF "\n");
	else {
		wbuf_addstr(b, "\t\t\t\tcoord DEF " VRML_COORD_DEF
		    " Coordinate {\n\t\t\t\t\tpoint [\n");
		vrml_points(b, m->pos, m->nverts, 3, pos_dec);
		wbuf_addstr(b, "\t\t\t\t\t]\n\t\t\t\t}\n");
		*coord_done = 1;
	}
	if (mt->textured) {
		if (*tc_done)
			wbuf_addstr(b, "\t\t\t\ttexCoord USE "
			    VRML_TEXCOORD_DEF "\n");
		else {
			wbuf_addstr(b, "\t\t\t\ttexCoord DEF "
			    VRML_TEXCOORD_DEF " TextureCoordinate {\n"
			    "\t\t\t\t\tpoint [\n");
			vrml_points(b, m->uv, m->nverts, 2, uv_dec);
			wbuf_addstr(b, "\t\t\t\t\t]\n\t\t\t\t}\n");
			*tc_done = 1;
		}
	}
	vrml_faces(b, m, mat, "coordIndex");
	/* Per-vertex uv: the same indices (14772-1 6.23, IndexedFaceSet). */
	if (mt->textured)
		vrml_faces(b, m, mat, "texCoordIndex");
	wbuf_addstr(b, "\t\t\t}\n\t\t}\n");
}

int
vrml_write(const struct mesh *m, const struct vrml_opts *o, uint8_t **out,
    size_t *outlen, char *err, size_t errlen)
{
	struct vrml_opts	 def;
	struct wbuf		 b;
	float			 lo[3], hi[3];
	double			 ext, s;
	size_t			 i, t, used[MESH_MAX_MATERIALS];
	const char		*url, *title;
	int			 k, pos_dec, uv_dec, coord_done = 0;
	int			 tc_done = 0;

	*out = NULL;
	*outlen = 0;
	if (o == NULL) {
		memset(&def, 0, sizeof(def));
		o = &def;
	}
	if (mesh_check(m, err, errlen) == -1)
		return -1;
	url = o->texture_url ? o->texture_url : VRML_TEXTURE_URL;
	title = o->title ? o->title : "LiveMail face";
	pos_dec = o->pos_decimals > 0 ? o->pos_decimals : VRML_POS_DECIMALS;
	uv_dec = o->uv_decimals > 0 ? o->uv_decimals : VRML_UV_DECIMALS;
	if (!(o->size >= 0) || !isfinite(o->size)) {
		snprintf(err, errlen, "vrml: bad size");
		return -1;
	}
	for (i = 0; url[i] != '\0'; i++)
		if ((unsigned char)url[i] < 0x20 || url[i] == 0x7f) {
			snprintf(err, errlen, "vrml: control character in "
			    "texture url");
			return -1;
		}
	if (url[0] == '\0') {
		snprintf(err, errlen, "vrml: empty texture url");
		return -1;
	}
	memset(used, 0, sizeof(used));
	for (t = 0; t < m->ntris; t++)
		used[m->mat[t]]++;

	wbuf_init(&b);
	/* The header line is fixed byte for byte (14772-1 4.2.2, Header). */
	wbuf_addstr(&b, "#VRML V2.0 utf8\n");
	wbuf_printf(&b, "# %zu vertices, %zu triangles\n\nWorldInfo {\n"
	    "\ttitle ", m->nverts, m->ntris);
	if (vrml_string(&b, title) == -1) {
		wbuf_free(&b);
		snprintf(err, errlen, "vrml: control character in title");
		return -1;
	}
	wbuf_addstr(&b, "\n\tinfo [ \"generator: LiveMail " PACKAGE_VERSION
	    "\" ]\n}\n\nTransform {\n");
	if (o->size > 0) {
		mesh_bounds(m, lo, hi);
		ext = 0;
		for (k = 0; k < 3; k++)
			if (hi[k] - lo[k] > ext)
				ext = hi[k] - lo[k];
		s = ext > 0 ? o->size / ext : 1;
		wbuf_addstr(&b, "\ttranslation");
		for (k = 0; k < 3; k++) {
			wbuf_addc(&b, ' ');
			wbuf_fixed(&b, -s * (lo[k] + hi[k]) / 2, 6);
		}
		wbuf_addstr(&b, "\n\tscale ");
		for (k = 0; k < 3; k++) {
			/* Enough significant digits for any pixel scale. */
			if (k > 0)
				wbuf_addc(&b, ' ');
			wbuf_float(&b, (float)s);
		}
		wbuf_addc(&b, '\n');
	}
	wbuf_addstr(&b, "\tchildren [\n");
	for (i = 0; i < m->nmaterials; i++) {
		if (used[i] == 0)
			continue;
		vrml_shape(&b, m, i, url, pos_dec, uv_dec, &coord_done,
		    &tc_done);
	}
	wbuf_addstr(&b, "\t]\n}\n");
	if (wbuf_finish(&b, out, outlen) == -1) {
		snprintf(err, errlen, "vrml: out of memory or a number out "
		    "of range");
		return -1;
	}
	return 0;
}
