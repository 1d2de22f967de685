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
 * The character's face model as glTF 2.0 binary (face.glb, see
 * livemail-glb(5)): the adapted mesh with its head texture as JPEG, a
 * morph target per piece of every FAP's deformation table and per
 * viseme and expression, the head and eye rotations as joints of a skin
 * turning about their pivots, and in mesh extras the tables a player
 * needs to deform the face exactly as face_model_deform() does. The
 * same writer serves a plain mesh (gltf_model_write_mesh()).
 */

#ifndef LM_GLTF_MODEL_H
#define LM_GLTF_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "face_model.h"
#include "face_tex.h"

struct gltf_model_opts {
	const void		*jpeg;		/* the head texture (face_tex) */
	size_t			 jpeglen;
	struct face_tex_box	 box;		/* where it is in the photo */
	int			 photo_w, photo_h;
	const char		*generator;	/* NULL: LiveMail's */
	double			 size;		/* metres; 0: photo pixels */
	uint8_t			 bg[3];		/* the 3d render's background */
};

/*
 * The 3d render's camera for a square output (face_render.c's framing
 * of the neutral head): eye, look-at point, vertical field of view in
 * degrees, near and far planes.
 */
struct gltf_model_camera {
	double	eye[3], at[3], fovy, znear, zfar;
};

void	gltf_model_camera(const struct mesh *m, struct gltf_model_camera *c);

/*
 * Write m (adapted, in photo space) as a .glb into a malloc'd buffer
 * (*out, *outlen). Returns 0, or -1 with a reason in err.
 */
int	gltf_model_write(const struct face_model *m,
	    const struct gltf_model_opts *o, uint8_t **out, size_t *outlen,
	    char *err, size_t errlen);

/* A plain mesh as glTF: one node, one mesh, a primitive per material. */
struct gltf_model_mesh_opts {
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
 * frees it), with the writer of gltf_model_write(). o may be NULL when
 * no triangle is textured. Flat materials become baseColorFactor
 * (alphaMode BLEND when alpha < 1), textured ones baseColorTexture.
 * Normals are computed (area-weighted), v is flipped to glTF's top-left
 * origin, indices are UNSIGNED_SHORT up to 65535 vertices, else
 * UNSIGNED_INT. Returns 0, or -1 with a reason in err.
 */
int	gltf_model_write_mesh(const struct mesh *m,
	    const struct gltf_model_mesh_opts *o, uint8_t **out,
	    size_t *outlen, char *err, size_t errlen);

#endif
