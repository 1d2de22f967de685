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
 * Adapting the generic face model to a photo and its 26-point mask
 * (the LiveMail paper, section 4): normalisation, barycentric
 * interpolation in a triangle net over the feature points,
 * renormalisation into the photo's pixel space, texture coordinates.
 */

#ifndef LM_FACE_ADAPT_H
#define LM_FACE_ADAPT_H

#include <stddef.h>

#include "face_model.h"
#include "mask.h"

/*
 * The net's corners: the 26 mask points (enum mask_point), the bridge
 * of the nose (FACE_ADAPT_NASION, the mean of 4.1 4.2 3.8 3.11), then 8
 * border points fixed in the normalised space.
 */
#define FACE_ADAPT_NASION	MASK_NPOINTS
#define FACE_ADAPT_BORDER	8
#define FACE_ADAPT_NPOINTS	(MASK_NPOINTS + 1 + FACE_ADAPT_BORDER)

#define FACE_ADAPT_ERR_MASK	(-1)
#define FACE_ADAPT_ERR_OTHER	(-2)

struct face_adapt_tri {
	int	p[3];		/* 0 .. FACE_ADAPT_NPOINTS - 1 */
};

/*
 * The triangle net (counter-clockwise in the normalised space, x to the
 * subject's left, y up); *n gets the number of triangles.
 */
const struct face_adapt_tri	*face_adapt_net(size_t *n);

/* Border point i (0 <= i < FACE_ADAPT_BORDER) in normalised space. */
void	face_adapt_border(int i, double *x, double *y);

/*
 * Adapt generic to a w x h photo whose feature points are mask (pixels,
 * origin top-left, y down, as mask_parse() gives them). out becomes a
 * new model in photo space: x right and y up in pixels (y = h - row), z
 * toward the camera in pixels, so that an orthographic view of the
 * photo's rectangle reproduces the photo; each of the 26 feature
 * vertices lies on its mask point. Texture coordinates are u = x / w,
 * v = y / h of each vertex's texture anchor; the FAP units are those of
 * the adapted face. Returns 0; FACE_ADAPT_ERR_MASK when the mask is
 * refused (a point not finite, or points that fold the net, named in
 * err); FACE_ADAPT_ERR_OTHER when the model lacks a point or memory ran
 * out.
 */
int	face_adapt(const struct face_model *generic, const struct mask *mask,
	    int w, int h, struct face_model *out, char *err, size_t errlen);

#endif
