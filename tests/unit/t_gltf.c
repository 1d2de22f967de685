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
 * Unit tests of core/face/gltf_model.c's plain mesh writer
 * (gltf_model_write_mesh()): the GLB container, the data, errors.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gltf_model.h"
#include "image.h"
#include "mesh.h"
#include "png.h"
#include "tap.h"
#include "testmesh.h"

static uint32_t
rd32(const uint8_t *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[3] << 24;
}

static float
rdf(const uint8_t *p)
{
	uint32_t	u = rd32(p);
	float		f;

	memcpy(&f, &u, sizeof(f));
	return f;
}

struct glb {
	uint8_t		*data;
	size_t		 len;
	char		*json;		/* NUL-terminated copy */
	size_t		 jsonlen;	/* chunk length, padding included */
	const uint8_t	*bin;
	size_t		 binlen;
};

/* Split a GLB as §4.4 describes; -1 (with a diagnostic) if malformed. */
static int
glb_split(struct glb *g)
{
	size_t	jl, bl;

	if (g->len < 28 || rd32(g->data) != 0x46546c67u ||
	    rd32(g->data + 4) != 2 || rd32(g->data + 8) != g->len) {
		tap_diag("bad GLB header");
		return -1;
	}
	jl = rd32(g->data + 12);
	if (rd32(g->data + 16) != 0x4e4f534au || 20 + jl + 8 > g->len) {
		tap_diag("bad JSON chunk");
		return -1;
	}
	bl = rd32(g->data + 20 + jl);
	if (rd32(g->data + 24 + jl) != 0x004e4942u ||
	    28 + jl + bl != g->len) {
		tap_diag("bad BIN chunk");
		return -1;
	}
	if ((g->json = malloc(jl + 1)) == NULL)
		return -1;
	memcpy(g->json, g->data + 20, jl);
	g->json[jl] = '\0';
	g->jsonlen = jl;
	g->bin = g->data + 28 + jl;
	g->binlen = bl;
	return 0;
}

static void
glb_free(struct glb *g)
{
	free(g->data);
	free(g->json);
	memset(g, 0, sizeof(*g));
}

/* The number after `key` in the n-th (0-based) place it occurs. */
static long
jnum(const char *json, const char *key, int n)
{
	const char	*p = json;

	/* Views: count from the bufferViews array on. */
	if (strcmp(key, "\"byteOffset\":") == 0 &&
	    (p = strstr(json, "\"bufferViews\"")) == NULL)
		return -1;

	while ((p = strstr(p, key)) != NULL) {
		p += strlen(key);
		if (n-- == 0)
			return strtol(p, NULL, 10);
	}
	return -1;
}

static void
bad(const struct mesh *m, const struct gltf_model_mesh_opts *o,
    const char *want, const char *name)
{
	uint8_t	*out = NULL;
	size_t	 len;
	char	 err[256] = "";
	int	 rv = gltf_model_write_mesh(m, o, &out, &len, err,
		    sizeof(err));

	tap_refuses(out == NULL, rv, err, want, name);
	free(out);
}

/* The JSON chunk: padding, asset, primitives, materials. */
static void
t_json(const struct glb *g)
{
	size_t			pad;

	tap_ok(g->len % 4 == 0 && g->jsonlen % 4 == 0 && g->binlen % 4 == 0,
	    "file and chunks 4-byte aligned");
	for (pad = 0; pad < g->jsonlen && g->json[g->jsonlen - 1 - pad] == ' ';
	    pad++)
		;
	tap_ok(g->json[0] == '{' && g->json[g->jsonlen - 1 - pad] == '}' &&
	    pad < 4 && strlen(g->json) == g->jsonlen,
	    "JSON padded with spaces");
	tap_ok(strstr(g->json, "\"asset\":{\"version\":\"2.0\",\"generator\":"
	    "\"LiveMail ") != NULL, "asset version 2.0 and a generator");
	tap_ok(testmesh_count(g->json, "\"attributes\"") == 3 &&
	    testmesh_count(g->json, "TEXCOORD_0") == 1, "three primitives, "
	    "TEXCOORD_0 only on the textured one");
	tap_ok(testmesh_count(g->json, "\"baseColorTexture\":{\"index\":0}") ==
	    1 && testmesh_count(g->json, "\"baseColorFactor\"") == 2,
	    "one textured and two flat materials");
	tap_ok(strstr(g->json, "\"name\":\"teeth \\\"white\\\"\"") != NULL,
	    "names escaped as JSON");
	tap_ok(strstr(g->json, "\"mimeType\":\"image/png\"") != NULL &&
	    strstr(g->json, "KHR_materials_unlit") != NULL,
	    "PNG image, unlit extension");
	tap_ok(strstr(g->json, "\"componentType\":5123") != NULL &&
	    strstr(g->json, "5125") == NULL, "UNSIGNED_SHORT indices");
	tap_ok(strstr(g->json, "translation") == NULL, "no node transform "
	    "unless asked");
}

/* The BIN chunk: positions, normals, uv, indices, the PNG. */
static void
t_bin(const struct glb *g, const struct mesh *m, const uint8_t *png,
    size_t pnglen)
{
	size_t			i, j;
	long			off, len;
	int			ok;
	double			maxd = 0, dot;

	len = jnum(g->json, "\"buffers\":[{\"byteLength\":", 0);
	tap_ok(len >= 0 && (size_t)len <= g->binlen && g->binlen - len < 4,
	    "buffer byteLength within 3 bytes of the BIN chunk");
	for (ok = 1, i = (size_t)len; i < g->binlen; i++)
		ok &= g->bin[i] == 0;
	tap_ok(ok, "BIN padded with zeros");

	for (i = 0, ok = 1; i < 3 * m->nverts; i++)
		ok &= rdf(g->bin + 4 * i) == m->pos[i];
	tap_ok(ok, "POSITION is the mesh's, bit for bit");
	off = jnum(g->json, "\"byteOffset\":", 1);
	for (i = 0; off > 0 && i < m->nverts; i++) {
		const uint8_t	*n = g->bin + off + 12 * i;
		double		 nx = rdf(n), ny = rdf(n + 4), nz = rdf(n + 8);
		double		 px = m->pos[3 * i] - TESTMESH_CX;
		double		 py = m->pos[3 * i + 1] - TESTMESH_CY;
		double		 pz = m->pos[3 * i + 2];

		if (fabs(sqrt(nx * nx + ny * ny + nz * nz) - 1) > maxd)
			maxd = fabs(sqrt(nx * nx + ny * ny + nz * nz) - 1);
		dot = (nx * px + ny * py + nz * pz) / TESTMESH_R;
		if (dot < 0.95)
			maxd = 1;
	}
	tap_ok(off == (long)(12 * m->nverts) && maxd < 1e-6,
	    "NORMAL unit length and pointing out of the sphere");
	off = jnum(g->json, "\"byteOffset\":", 2);
	for (i = 0, ok = off > 0; ok && i < m->nverts; i++)
		ok = rdf(g->bin + off + 8 * i) == m->uv[2 * i] &&
		    rdf(g->bin + off + 8 * i + 4) == 1.0f - m->uv[2 * i + 1];
	tap_ok(ok, "TEXCOORD_0 with v flipped");
	off = jnum(g->json, "\"byteOffset\":", 3);
	for (i = 0, j = 0, ok = off > 0; ok && i < m->ntris; i++) {
		const uint8_t	*ix;

		if (m->mat[i] != 0)
			continue;
		ix = g->bin + off + 6 * j++;
		ok = (uint32_t)(ix[0] | ix[1] << 8) == m->tris[3 * i] &&
		    (uint32_t)(ix[4] | ix[5] << 8) == m->tris[3 * i + 2];
	}
	tap_ok(ok && (long)(3 * j) == jnum(g->json,
	    "\"componentType\":5123,\"count\":", 0),
	    "indices of the first primitive in order");
	off = strstr(g->json, "\"images\":[{\"bufferView\":4,") ?
	    jnum(g->json, "\"byteOffset\":", 4) : -1;
	tap_ok(off > 0 && off % 4 == 0 && memcmp(g->bin + off, png, pnglen)
	    == 0 && jnum(g->json, "\"byteLength\":", 4) == (long)pnglen,
	    "the PNG embedded as bufferView 4");
}

/* Deterministic; size, name and lighting; flat only; big meshes; errors. */
static void
t_variants(struct mesh *m, struct gltf_model_mesh_opts *o, const struct glb *g,
    uint8_t *png, size_t pnglen)
{
	struct mesh		m2;
	struct glb		g2;
	char			err[256];
	int			rv;

	memset(&g2, 0, sizeof(g2));
	gltf_model_write_mesh(m, o, &g2.data, &g2.len, err, sizeof(err));
	tap_ok(g2.len == g->len && memcmp(g->data, g2.data, g->len) == 0,
	    "deterministic");
	glb_free(&g2);

	o->size = 0.2;
	o->name = "Zoë";
	o->generator = "test";
	o->lit = 1;
	gltf_model_write_mesh(m, o, &g2.data, &g2.len, err, sizeof(err));
	glb_split(&g2);
	tap_ok(g2.json && strstr(g2.json, "\"scale\":[0.00083333335,"
	    "0.00083333335,0.00083333335]") != NULL &&
	    strstr(g2.json, "\"translation\":[-0.21333334,-0.25,0]"),
	    "size 0.2 sets the node's scale and translation");
	tap_ok(g2.json && strstr(g2.json, "\"name\":\"Zoë\"") &&
	    strstr(g2.json, "\"generator\":\"test\"") &&
	    !strstr(g2.json, "unlit"), "name, generator, lit");
	glb_free(&g2);

	/* Flat only: no uv, no image, views renumbered. */
	mesh_copy(&m2, m);
	m2.materials[0].textured = 0;
	rv = gltf_model_write_mesh(&m2, NULL, &g2.data, &g2.len, err, sizeof(err));
	tap_ok(rv == 0 && glb_split(&g2) == 0 && !strstr(g2.json,
	    "TEXCOORD") && !strstr(g2.json, "images") &&
	    !strstr(g2.json, "\"bufferView\":3"), "flat-only mesh: no uv, no "
	    "image, three views");
	glb_free(&g2);
	mesh_free(&m2);

	/* 70000 vertices: UNSIGNED_INT indices. */
	if (testmesh_make(&m2, 200, 351) == 0) {
		tap_diag("%zu vertices", m2.nverts);
		rv = gltf_model_write_mesh(&m2, o, &g2.data, &g2.len, err, sizeof(err));
		tap_ok(rv == 0 && glb_split(&g2) == 0 &&
		    strstr(g2.json, "\"componentType\":5125") &&
		    !strstr(g2.json, "5123"), "UNSIGNED_INT above 65535 "
		    "vertices");
		glb_free(&g2);
		mesh_free(&m2);
	}

	o->png = NULL;
	bad(m, o, "needs the texture", "a textured mesh without PNG");
	o->png = "GIF89a\0\0\0\0";
	o->pnglen = 10;
	bad(m, o, "needs the texture", "a texture that is no PNG");
	o->png = png;
	o->pnglen = pnglen;
	o->size = -2;
	bad(m, o, "bad size", "a negative size");
	o->size = 0;
	mesh_copy(&m2, m);
	m2.tris[0] = 100000;
	bad(&m2, o, "uses vertex", "an index out of range");
	mesh_free(&m2);
}

int
main(void)
{
	struct mesh		 m;
	struct image		 tex;
	struct gltf_model_mesh_opts	 o;
	struct glb		 g;
	uint8_t			*png;
	size_t			 pnglen;
	char			 err[256];
	int			 rv;

	if (testmesh_make(&m, 12, 16) == -1 ||
	    testmesh_texture(&tex, 64, 64) == -1 ||
	    png_encode(&tex, &png, &pnglen, err, sizeof(err)) == -1)
		return 1;

	memset(&o, 0, sizeof(o));
	o.png = png;
	o.pnglen = pnglen;
	memset(&g, 0, sizeof(g));
	rv = gltf_model_write_mesh(&m, &o, &g.data, &g.len, err, sizeof(err));
	tap_ok(rv == 0, "writes the test mesh");
	if (rv != 0) {
		tap_diag("%s", err);
		return tap_done();
	}
	tap_ok(glb_split(&g) == 0, "header and two chunks, lengths agree");
	if (g.json == NULL)
		return tap_done();
	t_json(&g);
	t_bin(&g, &m, png, pnglen);

	t_variants(&m, &o, &g, png, pnglen);

	glb_free(&g);
	free(png);
	image_free(&tex);
	mesh_free(&m);
	return tap_done();
}
