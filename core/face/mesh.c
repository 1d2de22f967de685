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

/* Allocation helpers for struct mesh. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"

int
mesh_alloc(struct mesh *m, size_t nverts, size_t ntris)
{
	memset(m, 0, sizeof(*m));
	if (nverts == 0 || ntris == 0 || nverts > (1u << 24) ||
	    ntris > (1u << 24))
		return -1;
	m->pos = calloc(nverts * 3, sizeof(float));
	m->uv = calloc(nverts * 2, sizeof(float));
	m->tris = calloc(ntris * 3, sizeof(uint32_t));
	m->mat = calloc(ntris, 1);
	if (m->pos == NULL || m->uv == NULL || m->tris == NULL ||
	    m->mat == NULL) {
		mesh_free(m);
		return -1;
	}
	m->nverts = nverts;
	m->ntris = ntris;
	return 0;
}

void
mesh_free(struct mesh *m)
{
	free(m->pos);
	free(m->uv);
	free(m->tris);
	free(m->mat);
	memset(m, 0, sizeof(*m));
}

int
mesh_copy(struct mesh *dst, const struct mesh *src)
{
	if (mesh_alloc(dst, src->nverts, src->ntris) == -1)
		return -1;
	memcpy(dst->pos, src->pos, src->nverts * 3 * sizeof(float));
	memcpy(dst->uv, src->uv, src->nverts * 2 * sizeof(float));
	memcpy(dst->tris, src->tris, src->ntris * 3 * sizeof(uint32_t));
	memcpy(dst->mat, src->mat, src->ntris);
	dst->nmaterials = src->nmaterials;
	memcpy(dst->materials, src->materials, sizeof(src->materials));
	return 0;
}

int
mesh_check(const struct mesh *m, char *err, size_t errlen)
{
	size_t	i;

	if (m->nverts == 0 || m->ntris == 0 || m->pos == NULL ||
	    m->uv == NULL || m->tris == NULL || m->mat == NULL) {
		snprintf(err, errlen, "mesh is empty");
		return -1;
	}
	if (m->nverts > (1u << 24) || m->ntris > (1u << 24)) {
		snprintf(err, errlen, "mesh too large: %zu vertices, %zu "
		    "triangles", m->nverts, m->ntris);
		return -1;
	}
	if (m->nmaterials == 0 || m->nmaterials > MESH_MAX_MATERIALS) {
		snprintf(err, errlen, "mesh has %zu materials (1 to %d)",
		    m->nmaterials, MESH_MAX_MATERIALS);
		return -1;
	}
	for (i = 0; i < m->nmaterials; i++)
		if (!isfinite(m->materials[i].rgba[0]) ||
		    !isfinite(m->materials[i].rgba[1]) ||
		    !isfinite(m->materials[i].rgba[2]) ||
		    !isfinite(m->materials[i].rgba[3])) {
			snprintf(err, errlen, "material %zu has a non-finite "
			    "colour", i);
			return -1;
		}
	for (i = 0; i < m->nverts; i++)
		if (!isfinite(m->pos[3 * i]) || !isfinite(m->pos[3 * i + 1]) ||
		    !isfinite(m->pos[3 * i + 2]) || !isfinite(m->uv[2 * i]) ||
		    !isfinite(m->uv[2 * i + 1])) {
			snprintf(err, errlen, "vertex %zu is not finite", i);
			return -1;
		}
	for (i = 0; i < 3 * m->ntris; i++)
		if (m->tris[i] >= m->nverts) {
			snprintf(err, errlen, "triangle %zu uses vertex %u of "
			    "%zu", i / 3, m->tris[i], m->nverts);
			return -1;
		}
	for (i = 0; i < m->ntris; i++)
		if (m->mat[i] >= m->nmaterials) {
			snprintf(err, errlen, "triangle %zu uses material %u "
			    "of %zu", i, m->mat[i], m->nmaterials);
			return -1;
		}
	return 0;
}

void
mesh_bounds(const struct mesh *m, float min[3], float max[3])
{
	size_t	i;
	int	k;

	for (k = 0; k < 3; k++)
		min[k] = max[k] = m->pos[k];
	for (i = 1; i < m->nverts; i++)
		for (k = 0; k < 3; k++) {
			if (m->pos[3 * i + k] < min[k])
				min[k] = m->pos[3 * i + k];
			if (m->pos[3 * i + k] > max[k])
				max[k] = m->pos[3 * i + k];
		}
}
