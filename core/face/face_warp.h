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
 * The photo around the face follows the face (issue 13: no seams): a
 * smooth displacement field over the output, equal to the face's own
 * motion where the face is and fading to none a band away from it, so
 * the hair, the neck and the background beside a moving head move with
 * its border instead of tearing from it or smearing.
 */

#ifndef LM_FACE_WARP_H
#define LM_FACE_WARP_H

#include <stddef.h>
#include <stdint.h>

#include "mesh.h"
#include "raster.h"

struct face_warp {
	int	 gw, gh;	/* the grid, cells of cs output pixels */
	int	 cs;
	int	 reach;		/* cells: the field fades to 0 beyond */
	float	*f;		/* 2 per cell: dx, dy in output pixels */
	float	*acc;		/* 3 per cell: sums and weight */
	uint8_t	*near;		/* cells within reach of the face */
	uint8_t	*live;		/* cells whose field is worth sampling */
	uint8_t	*front;		/* per vertex: carries the field */
	size_t	 nverts;
	int	 moved;		/* the last field is not all 0 */
};

/*
 * Set w up for a face of neutral's vertices seen through the
 * orthographic cam (w x h pixels), size its extent in output pixels.
 * -1 on allocation failure.
 */
int	face_warp_init(struct face_warp *w, const struct mesh *neutral,
	    const struct raster_camera *cam, int size);

/*
 * The field of cur against neutral (same vertices): 1 if anything
 * moves by a tenth of a pixel or more, else 0.
 */
int	face_warp_field(struct face_warp *w, const struct mesh *neutral,
	    const struct mesh *cur, const struct raster_camera *cam);

/*
 * 0 where the field around output pixel (x, y) is too small to move
 * anything (a quarter of a pixel): the caller can skip it.
 */
int	face_warp_live(const struct face_warp *w, int x, int y);

/* The displacement at output pixel centre (x, y), bilinear. */
void	face_warp_at(const struct face_warp *w, double x, double y,
	    float *dx, float *dy);

void	face_warp_free(struct face_warp *w);

#endif
