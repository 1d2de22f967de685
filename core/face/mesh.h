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
 * A triangle mesh with per-vertex texture coordinates and a material
 * per triangle: the adapted face as the rasteriser and the VRML97 and
 * glTF writers see it.
 */

#ifndef LM_MESH_H
#define LM_MESH_H

#include <stddef.h>
#include <stdint.h>

#define MESH_MAX_MATERIALS	16

struct mesh_material {
	char	name[32];
	float	rgba[4];	/* base colour, linear 0..1 */
	int	textured;	/* 1: sample the texture with uv */
};

struct mesh {
	size_t			 nverts;
	float			*pos;	/* 3 * nverts, x right, y up, z out */
	float			*uv;	/* 2 * nverts, u right, v up (0..1) */
	size_t			 ntris;
	uint32_t		*tris;	/* 3 * ntris, counter-clockwise front */
	uint8_t			*mat;	/* ntris material indices */
	size_t			 nmaterials;
	struct mesh_material	 materials[MESH_MAX_MATERIALS];
};

/* Allocate arrays for nverts and ntris (zeroed); -1 on failure. */
int	mesh_alloc(struct mesh *m, size_t nverts, size_t ntris);
void	mesh_free(struct mesh *m);
int	mesh_copy(struct mesh *dst, const struct mesh *src);
/*
 * Check that m is consistent before a writer or renderer trusts it:
 * counts, every index below nverts, every material index below
 * nmaterials, finite positions, uv and colours. 0, or -1 and a reason.
 */
int	mesh_check(const struct mesh *m, char *err, size_t errlen);
/* Axis-aligned bounding box of the positions (nverts > 0). */
void	mesh_bounds(const struct mesh *m, float min[3], float max[3]);

#endif
