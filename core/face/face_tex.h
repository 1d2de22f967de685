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
 * The head's texture for face.glb and the 3d render: the photo cropped
 * to the box the model's texture coordinates reach, with the texels the
 * photo does not show of the head (the sides and the back, seen at a
 * grazing angle or not at all) filled by carrying the colours round
 * from the part it does show.
 */

#ifndef LM_FACE_TEX_H
#define LM_FACE_TEX_H

#include "face_model.h"
#include "image.h"

#define FACE_TEX_MARGIN	2	/* pixels round the texture coordinates */

/* A box of photo pixels, top-left origin, rows down. */
struct face_tex_box {
	int	x0, y0, w, h;
};

/*
 * The box of a pw x ph photo that holds the head texture's coordinate
 * of every textured vertex of m (the photo's, with the sides and back
 * moved round the face, see face_tex.c), with FACE_TEX_MARGIN pixels
 * round it, clamped to the photo. -1 when no vertex is textured, the
 * photo is empty or memory runs out.
 */
int	face_tex_box(const struct face_model *m, int pw, int ph,
	    struct face_tex_box *b);

/*
 * A texture coordinate of the photo (u right, v up, 0..1 over pw x ph)
 * as one of the box (u right, v up, 0..1 over the box).
 */
void	face_tex_uv(const struct face_tex_box *b, int pw, int ph,
	    const float in[2], float out[2]);

/*
 * out's uv (out a copy of m's mesh, deformed or not) become the head
 * texture's, in box b: what face.glb carries. -1 on a mismatch or when
 * memory runs out.
 */
int	face_tex_remap(const struct face_model *m,
	    const struct face_tex_box *b, int pw, int ph, struct mesh *out);

/*
 * The head's texture (3 channels, b->w x b->h) from photo (the one m
 * was adapted to, 1, 3 or 4 channels): the box of face_tex_box(), with
 * every texel outside the triangles that face the camera (within 60
 * degrees, textured, no vertex anchored on the rim or moved round)
 * filled by a membrane interpolation of those inside, so skin and hair
 * colour go round the sides and the back instead of the photo's
 * background or a stretched copy of the cheek. -1 on failure with a
 * reason in err.
 */
int	face_tex_make(const struct face_model *m, const struct image *photo,
	    struct image *out, struct face_tex_box *b, char *err,
	    size_t errlen);

#endif
