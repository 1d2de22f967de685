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
 * The inside of the mouth as a recipient sees it (issue 13): the model's
 * cavity, teeth and tongue come out of the rasteriser in flat colours;
 * this shades them per pixel in screen space: the lips' shadow over what
 * they part on, a narrow opening darker than a wide one, each row of
 * teeth falling off toward the corners with the gaps between the teeth
 * drawn, the teeth toned to the photo's own where it shows them. It
 * scales the colour each material was drawn in, so a render in other
 * colours (black and white masks) keeps them; teeth textured with the
 * photo (face_lips.h) keep their texture, and then, where the mouth
 * has hardly moved from the photo's, the inside shows the photo's own
 * (so the neutral frame is the photo), the model's as it opens. Lips
 * the model shuts over such a photo's teeth meet in a soft dark crease,
 * as shut lips do (a seam of flesh, not one skin).
 */

#ifndef LM_FACE_MOUTH_H
#define LM_FACE_MOUTH_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"
#include "mesh.h"
#include "raster.h"

struct face_mouth {
	int		 mat_mouth, mat_teeth, mat_tongue;	/* -1: none */
	uint32_t	*vert;		/* the inner parts' vertices */
	uint8_t		*upper;		/* per entry of vert: upper teeth */
	size_t		 nvert;
	uint32_t	*rim;		/* the lips' inner edges, pairs */
	size_t		 nrim;
	float		 tooth[3];	/* the teeth's colour, sRGB 0..255 */
	int		 toned;		/* tooth[] taken from the photo */
	int		 textured;	/* the teeth are the photo's own */
	struct mesh_material	 cavity;	/* the mouth's material */
	const struct mesh	*neutral;	/* borrowed */
	const struct image	*photo;		/* framed in the output */
};

/*
 * Find the inner parts of neutral (its materials named mouth, teeth and
 * tongue) and tone the teeth to the photo's where the photo, framed in
 * the output as backdrop (RGBA, cam's size), shows teeth between the
 * lips. neutral and backdrop are borrowed and must outlive fm. 0 (also
 * for a mesh without a mouth: shading then does nothing), -1 on
 * allocation failure.
 */
int	face_mouth_init(struct face_mouth *fm, const struct mesh *neutral,
	    const struct image *backdrop, const struct raster_camera *cam);

/* Shade the inner mouth of cur as t has it after raster_draw(). */
void	face_mouth_shade(const struct face_mouth *fm, struct raster_target *t,
	    const struct mesh *cur, const struct raster_camera *cam);

void	face_mouth_free(struct face_mouth *fm);

/*
 * The two rows of teeth of m (material t, two parts apart in the mesh):
 * row[v] (m->nverts, zeroed) becomes 1 for the upper row's vertices, 2
 * for the lower's (the part lower on average). 0, -1 when the teeth are
 * not two parts (row is then partly written) or memory is short.
 */
int	face_mouth_rows(const struct mesh *m, int t, uint8_t *row);

#endif
