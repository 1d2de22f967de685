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
 * The character as glTF 2.0 binary (.glb, the Khronos glTF 2.0 spec's
 * "GLB File Format Specification"):
 * one mesh, a primitive per material, the texture PNG embedded.
 */

#ifndef LM_GLTF_H
#define LM_GLTF_H

#include <stddef.h>
#include <stdint.h>

#include "mesh.h"

struct gltf_opts {
	/*
	 * The texture as PNG bytes, embedded in the BIN chunk; needed when
	 * a triangle uses a textured material, ignored otherwise.
	 */
	const void	*png;
	size_t		 pnglen;
	const char	*name;		/* node and mesh name; NULL: "face" */
	const char	*generator;	/* asset.generator; NULL: LiveMail's */
	/*
	 * > 0: the node centres the bounding box on the origin and scales
	 * its largest extent to this many metres; 0: photo pixels as they
	 * are. POSITION data are always photo space.
	 */
	double		 size;
	/*
	 * 0: textured materials carry KHR_materials_unlit, since the photo
	 * has its light baked in (as VRML without a Material node); 1: lit.
	 */
	int		 lit;
};

/*
 * Write m as a .glb into a malloc'd buffer (*out, *outlen; the caller
 * frees it). o may be NULL when no triangle is textured. Flat materials
 * become baseColorFactor (linear RGBA, alphaMode BLEND when alpha < 1),
 * textured ones baseColorTexture. Normals are computed (area-weighted),
 * v is flipped to glTF's top-left origin, indices are UNSIGNED_SHORT up
 * to 65535 vertices. Returns 0, or -1 with a reason in err.
 */
int	gltf_write(const struct mesh *m, const struct gltf_opts *o,
	    uint8_t **out, size_t *outlen, char *err, size_t errlen);

#endif
