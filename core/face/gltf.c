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
 * glTF 2.0 binary writer. Comments name sections of the Khronos glTF 2.0
 * specification; the JSON is written by hand, in a fixed order, so the
 * same mesh always gives the same bytes.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "gltf.h"
#include "utf8.h"
#include "wbuf.h"

#define GLTF_MAGIC		0x46546c67u	/* "glTF" */
#define GLTF_VERSION		2
#define GLTF_CHUNK_JSON		0x4e4f534au	/* "JSON" */
#define GLTF_CHUNK_BIN		0x004e4942u	/* "BIN\0" */

/* OpenGL enums glTF borrows (accessor, bufferView and sampler). */
#define GLTF_FLOAT		5126
#define GLTF_UNSIGNED_SHORT	5123
#define GLTF_UNSIGNED_INT	5125
#define GLTF_ARRAY_BUFFER	34962
#define GLTF_ELEMENT_ARRAY	34963
#define GLTF_LINEAR		9729
#define GLTF_LINEAR_MIPMAP	9987
#define GLTF_CLAMP		33071

struct gltf_view {
	size_t	off, len;
	int	target;		/* 0: none (the image) */
};

/* A JSON string (RFC 8259 §7); bytes that are not UTF-8 become '?'. */
static void
gltf_string(struct wbuf *b, const char *s, size_t max)
{
	int	utf8 = utf8_bad(s, strlen(s)) < 0;
	size_t	i;

	wbuf_addc(b, '"');
	for (i = 0; i < max && s[i] != '\0'; i++) {
		unsigned char	c = (unsigned char)s[i];

		if (c == '"' || c == '\\') {
			wbuf_addc(b, '\\');
			wbuf_addc(b, c);
		} else if (c < 0x20)
			wbuf_printf(b, "\\u%04x", c);
		else if (c >= 0x80 && !utf8)
			wbuf_addc(b, '?');
		else
			wbuf_addc(b, c);
	}
	wbuf_addc(b, '"');
}

/* Pad to a multiple of 4 (GLB "Chunks"; here every bufferView too). */
static void
gltf_align(struct wbuf *b, int c)
{
	wbuf_fill(b, c, (4 - b->len % 4) % 4);
}

static void
gltf_floats(struct wbuf *b, const float *v, int n)
{
	int	k;

	wbuf_addc(b, '[');
	for (k = 0; k < n; k++) {
		if (k > 0)
			wbuf_addc(b, ',');
		wbuf_float(b, v[k]);
	}
	wbuf_addc(b, ']');
}

/* Area-weighted vertex normals; (0, 0, 1) where the faces cancel out. */
static void
gltf_normals(const struct mesh *m, struct wbuf *bin)
{
	double		*acc;
	const float	*a, *b, *c;
	double		 e1[3], e2[3], n[3], len;
	size_t		 i, t;
	int		 k;

	if ((acc = calloc(m->nverts * 3, sizeof(*acc))) == NULL) {
		bin->failed = 1;
		return;
	}
	for (t = 0; t < m->ntris; t++) {
		a = m->pos + 3 * m->tris[3 * t];
		b = m->pos + 3 * m->tris[3 * t + 1];
		c = m->pos + 3 * m->tris[3 * t + 2];
		for (k = 0; k < 3; k++) {
			e1[k] = (double)b[k] - a[k];
			e2[k] = (double)c[k] - a[k];
		}
		n[0] = e1[1] * e2[2] - e1[2] * e2[1];
		n[1] = e1[2] * e2[0] - e1[0] * e2[2];
		n[2] = e1[0] * e2[1] - e1[1] * e2[0];
		for (k = 0; k < 3; k++) {
			acc[3 * m->tris[3 * t] + k] += n[k];
			acc[3 * m->tris[3 * t + 1] + k] += n[k];
			acc[3 * m->tris[3 * t + 2] + k] += n[k];
		}
	}
	for (i = 0; i < m->nverts; i++) {
		double	*v = acc + 3 * i;

		len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
		if (!(len > 1e-12)) {
			v[0] = v[1] = 0;
			v[2] = len = 1;
		}
		for (k = 0; k < 3; k++)
			wbuf_lef32(bin, (float)(v[k] / len));
	}
	free(acc);
}

static void
gltf_view(struct wbuf *j, const struct gltf_view *v, int first)
{
	wbuf_addstr(j, first ? "" : ",");
	wbuf_addstr(j, "{\"buffer\":0,\"byteOffset\":");
	wbuf_uint(j, v->off);
	wbuf_addstr(j, ",\"byteLength\":");
	wbuf_uint(j, v->len);
	if (v->target) {
		wbuf_addstr(j, ",\"target\":");
		wbuf_uint(j, (uint64_t)v->target);
	}
	wbuf_addc(j, '}');
}

static void
gltf_material(struct wbuf *j, const struct mesh_material *mt, int lit)
{
	int	k;

	wbuf_addstr(j, "{\"name\":");
	gltf_string(j, mt->name, sizeof(mt->name));
	wbuf_addstr(j, ",\"pbrMetallicRoughness\":{");
	if (mt->textured)
		wbuf_addstr(j, "\"baseColorTexture\":{\"index\":0},"
		    "\"metallicFactor\":0,\"roughnessFactor\":1}");
	else {
		wbuf_addstr(j, "\"baseColorFactor\":[");
		for (k = 0; k < 4; k++) {
			float	c = mt->rgba[k];

			if (k > 0)
				wbuf_addc(j, ',');
			/* pbrMetallicRoughness: each factor in [0, 1]. */
			wbuf_fixed(j, c < 0 ? 0 : c > 1 ? 1 : c, 6);
		}
		wbuf_addstr(j, "],\"metallicFactor\":0,"
		    "\"roughnessFactor\":0.7}");
		if (mt->rgba[3] < 1)
			wbuf_addstr(j, ",\"alphaMode\":\"BLEND\"");
	}
	if (mt->textured && !lit)
		wbuf_addstr(j, ",\"extensions\":{\"KHR_materials_unlit\":{}}");
	wbuf_addc(j, '}');
}

/* One file being written: the mesh, its options and the BIN layout. */
struct gltf_doc {
	const struct mesh	*m;
	const struct gltf_opts	*o;
	size_t			 used[MESH_MAX_MATERIALS];	/* triangles */
	size_t			 ioff[MESH_MAX_MATERIALS];	/* in vidx */
	int			 gmat[MESH_MAX_MATERIALS];	/* or -1 */
	int			 textured, ushort;
	struct gltf_view	 vpos, vnorm, vuv, vidx, vimg;
	float			 uvlo[2], uvhi[2];
	size_t			 binlen;	/* without the padding */
};

/* The materials triangles use, and whether the PNG a texture needs is. */
static int
gltf_plan(struct gltf_doc *d, char *err, size_t errlen)
{
	static const uint8_t	 pngsig[8] = {
		0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'
	};
	const struct mesh	*m = d->m;
	size_t			 i, t;
	int			 ngmat = 0;

	for (t = 0; t < m->ntris; t++)
		d->used[m->mat[t]]++;
	for (i = 0; i < m->nmaterials; i++) {
		d->gmat[i] = -1;
		if (d->used[i] == 0)
			continue;
		d->gmat[i] = ngmat++;
		if (m->materials[i].textured)
			d->textured = 1;
	}
	if (d->textured && (d->o->png == NULL || d->o->pnglen <
	    sizeof(pngsig) || memcmp(d->o->png, pngsig, sizeof(pngsig)) != 0)) {
		snprintf(err, errlen, "gltf: a textured material needs the "
		    "texture as PNG");
		return -1;
	}
	if (d->textured && d->o->pnglen > WBUF_MAX / 2) {
		snprintf(err, errlen, "gltf: texture too large");
		return -1;
	}
	/*
	 * "Meshes": indices must not hold the type's largest value (65535
	 * for UNSIGNED_SHORT, kept for primitive restart).
	 */
	d->ushort = m->nverts <= 65535;
	return 0;
}

/* BIN: positions, normals, uv, indices, image; each 4-aligned. */
static void
gltf_bin(struct gltf_doc *d, struct wbuf *bin)
{
	const struct mesh	*m = d->m;
	size_t			 i, t;
	float			 f;
	int			 k;

	d->vpos.off = 0;
	for (i = 0; i < 3 * m->nverts; i++)
		wbuf_lef32(bin, m->pos[i]);
	d->vpos.len = bin->len;
	d->vpos.target = GLTF_ARRAY_BUFFER;
	d->vnorm.off = bin->len;
	gltf_normals(m, bin);
	d->vnorm.len = bin->len - d->vnorm.off;
	d->vnorm.target = GLTF_ARRAY_BUFFER;
	d->uvlo[0] = d->uvlo[1] = INFINITY;
	d->uvhi[0] = d->uvhi[1] = -INFINITY;
	d->vuv.off = bin->len;
	if (d->textured)
		for (i = 0; i < m->nverts; i++)
			for (k = 0; k < 2; k++) {
				/* "Images": uv (0, 0) is the top-left. */
				f = k == 0 ? m->uv[2 * i] :
				    1.0f - m->uv[2 * i + 1];
				wbuf_lef32(bin, f);
				if (f < d->uvlo[k])
					d->uvlo[k] = f;
				if (f > d->uvhi[k])
					d->uvhi[k] = f;
			}
	d->vuv.len = bin->len - d->vuv.off;
	d->vuv.target = GLTF_ARRAY_BUFFER;
	d->vidx.off = bin->len;
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		d->ioff[i] = bin->len - d->vidx.off;
		for (t = 0; t < m->ntris; t++) {
			if (m->mat[t] != i)
				continue;
			for (k = 0; k < 3; k++)
				if (d->ushort)
					wbuf_le16(bin,
					    (uint16_t)m->tris[3 * t + k]);
				else
					wbuf_le32(bin, m->tris[3 * t + k]);
		}
		gltf_align(bin, 0);
	}
	d->vidx.len = bin->len - d->vidx.off;
	d->vidx.target = GLTF_ELEMENT_ARRAY;
	d->vimg.off = bin->len;
	d->vimg.len = 0;
	d->vimg.target = 0;
	if (d->textured) {
		wbuf_add(bin, d->o->png, d->o->pnglen);
		d->vimg.len = d->o->pnglen;
	}
	/* GLB "Binary buffer": byteLength is the data, without padding. */
	d->binlen = bin->len;
	gltf_align(bin, 0);
}

/* The node: centred and scaled to o->size metres when that is > 0. */
static void
gltf_node(const struct gltf_doc *d, struct wbuf *j, const char *name)
{
	float	lo[3], hi[3], ext = 0, tr[3], s;
	int	k;

	wbuf_addstr(j, ",\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
	    "\"nodes\":[{\"name\":");
	gltf_string(j, name, 256);
	wbuf_addstr(j, ",\"mesh\":0");
	if (d->o->size > 0) {
		mesh_bounds(d->m, lo, hi);
		for (k = 0; k < 3; k++)
			if (hi[k] - lo[k] > ext)
				ext = hi[k] - lo[k];
		s = ext > 0 ? (float)(d->o->size / ext) : 1.0f;
		for (k = 0; k < 3; k++)
			tr[k] = -s * (lo[k] + hi[k]) / 2;
		wbuf_addstr(j, ",\"translation\":");
		gltf_floats(j, tr, 3);
		wbuf_addstr(j, ",\"scale\":");
		gltf_floats(j, (float[3]){ s, s, s }, 3);
	}
	wbuf_addstr(j, "}]");
}

/* The mesh, a primitive per material used; the materials; the texture. */
static void
gltf_meshes(const struct gltf_doc *d, struct wbuf *j, const char *name)
{
	const struct mesh	*m = d->m;
	size_t			 i;
	int			 first = 1, acc = d->textured ? 3 : 2;

	wbuf_addstr(j, ",\"meshes\":[{\"name\":");
	gltf_string(j, name, 256);
	wbuf_addstr(j, ",\"primitives\":[");
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		wbuf_addstr(j, first ? "" : ",");
		wbuf_addstr(j, "{\"attributes\":{\"POSITION\":0,"
		    "\"NORMAL\":1");
		if (m->materials[i].textured)
			wbuf_addstr(j, ",\"TEXCOORD_0\":2");
		wbuf_addstr(j, "},\"indices\":");
		wbuf_uint(j, (uint64_t)acc++);
		wbuf_addstr(j, ",\"material\":");
		wbuf_uint(j, (uint64_t)d->gmat[i]);
		wbuf_addstr(j, ",\"mode\":4}");
		first = 0;
	}
	wbuf_addstr(j, "]}],\"materials\":[");
	first = 1;
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		wbuf_addstr(j, first ? "" : ",");
		gltf_material(j, &m->materials[i], d->o->lit);
		first = 0;
	}
	wbuf_addc(j, ']');
	if (d->textured) {
		/* Clamped: the photo's border must not wrap round. */
		wbuf_addstr(j, ",\"textures\":[{\"sampler\":0,\"source\":0}],"
		    "\"images\":[{\"bufferView\":4,"
		    "\"mimeType\":\"image/png\"}]");
		wbuf_printf(j, ",\"samplers\":[{\"magFilter\":%d,"
		    "\"minFilter\":%d,\"wrapS\":%d,\"wrapT\":%d}]",
		    GLTF_LINEAR, GLTF_LINEAR_MIPMAP, GLTF_CLAMP, GLTF_CLAMP);
	}
}

/* Accessors: 0 POSITION, 1 NORMAL, [2 TEXCOORD_0], then indices. */
static void
gltf_accessors(const struct gltf_doc *d, struct wbuf *j)
{
	const struct mesh	*m = d->m;
	float			 lo[3], hi[3];
	size_t			 i;

	mesh_bounds(m, lo, hi);
	wbuf_addstr(j, ",\"accessors\":[{\"bufferView\":0,\"componentType\":");
	wbuf_printf(j, "%d,\"count\":%zu,\"type\":\"VEC3\",\"min\":",
	    GLTF_FLOAT, m->nverts);
	gltf_floats(j, lo, 3);
	wbuf_addstr(j, ",\"max\":");
	gltf_floats(j, hi, 3);
	wbuf_printf(j, "},{\"bufferView\":1,\"componentType\":%d,"
	    "\"count\":%zu,\"type\":\"VEC3\"}", GLTF_FLOAT, m->nverts);
	if (d->textured) {
		wbuf_printf(j, ",{\"bufferView\":2,\"componentType\":%d,"
		    "\"count\":%zu,\"type\":\"VEC2\",\"min\":", GLTF_FLOAT,
		    m->nverts);
		gltf_floats(j, d->uvlo, 2);
		wbuf_addstr(j, ",\"max\":");
		gltf_floats(j, d->uvhi, 2);
		wbuf_addc(j, '}');
	}
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		wbuf_printf(j, ",{\"bufferView\":%d,\"byteOffset\":%zu,"
		    "\"componentType\":%d,\"count\":%zu,\"type\":\"SCALAR\"}",
		    d->textured ? 3 : 2, d->ioff[i],
		    d->ushort ? GLTF_UNSIGNED_SHORT : GLTF_UNSIGNED_INT,
		    3 * d->used[i]);
	}
	/*
	 * Views: 0 positions, 1 normals, then uv, indices and image when
	 * textured (2, 3, 4), or indices alone (2): views are never empty.
	 */
	wbuf_addstr(j, "],\"bufferViews\":[");
	gltf_view(j, &d->vpos, 1);
	gltf_view(j, &d->vnorm, 0);
	if (d->textured)
		gltf_view(j, &d->vuv, 0);
	gltf_view(j, &d->vidx, 0);
	if (d->textured)
		gltf_view(j, &d->vimg, 0);
	wbuf_printf(j, "],\"buffers\":[{\"byteLength\":%zu}]}", d->binlen);
}

/* GLB "Header", then the "Chunks": JSON first, then BIN. */
static int
gltf_glb(const struct wbuf *j, const struct wbuf *bin, uint8_t **out,
    size_t *outlen, char *err, size_t errlen)
{
	struct wbuf	b;

	wbuf_init(&b);
	wbuf_le32(&b, GLTF_MAGIC);
	wbuf_le32(&b, GLTF_VERSION);
	wbuf_le32(&b, (uint32_t)(12 + 8 + j->len + 8 + bin->len));
	wbuf_le32(&b, (uint32_t)j->len);
	wbuf_le32(&b, GLTF_CHUNK_JSON);
	wbuf_add(&b, j->data, j->len);
	wbuf_le32(&b, (uint32_t)bin->len);
	wbuf_le32(&b, GLTF_CHUNK_BIN);
	wbuf_add(&b, bin->data, bin->len);
	if (wbuf_finish(&b, out, outlen) == -1) {
		snprintf(err, errlen, "gltf: out of memory");
		return -1;
	}
	return 0;
}

int
gltf_write(const struct mesh *m, const struct gltf_opts *o, uint8_t **out,
    size_t *outlen, char *err, size_t errlen)
{
	struct gltf_opts	 def;
	struct gltf_doc		 d;
	struct wbuf		 j, bin;
	const char		*name, *gen;
	int			 rv;

	*out = NULL;
	*outlen = 0;
	if (o == NULL) {
		memset(&def, 0, sizeof(def));
		o = &def;
	}
	if (mesh_check(m, err, errlen) == -1)
		return -1;
	if (!(o->size >= 0) || !isfinite(o->size)) {
		snprintf(err, errlen, "gltf: bad size");
		return -1;
	}
	memset(&d, 0, sizeof(d));
	d.m = m;
	d.o = o;
	if (gltf_plan(&d, err, errlen) == -1)
		return -1;
	name = o->name ? o->name : "face";
	gen = o->generator ? o->generator : "LiveMail " PACKAGE_VERSION;

	wbuf_init(&bin);
	gltf_bin(&d, &bin);
	wbuf_init(&j);
	wbuf_addstr(&j, "{\"asset\":{\"version\":\"2.0\",\"generator\":");
	gltf_string(&j, gen, 256);
	wbuf_addc(&j, '}');
	if (d.textured && !o->lit)
		wbuf_addstr(&j, ",\"extensionsUsed\":"
		    "[\"KHR_materials_unlit\"]");
	gltf_node(&d, &j, name);
	gltf_meshes(&d, &j, name);
	gltf_accessors(&d, &j);
	gltf_align(&j, ' ');

	if (wbuf_failed(&j) || wbuf_failed(&bin) ||
	    12 + 8 + j.len + 8 + bin.len > 0xffffffffu) {
		snprintf(err, errlen, "gltf: out of memory or too large");
		rv = -1;
	} else
		rv = gltf_glb(&j, &bin, out, outlen, err, errlen);
	wbuf_free(&j);
	wbuf_free(&bin);
	return rv;
}
