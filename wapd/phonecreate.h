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
 * The phone's mask editor (phonecreate.c): the image of a draft's mask
 * and the nudges of its points, for XHTML-MP browsers without script.
 */

#ifndef LM_WAPD_PHONECREATE_H
#define LM_WAPD_PHONECREATE_H

#include <stddef.h>

#include "image.h"
#include "mask.h"
#include "route.h"

/* Their routes, ended by a NULL handler. */
extern const struct route	phonecreate_routes[];

struct phonecreate_nudge {
	int	point;		/* enum mask_point */
	int	dx, dy;		/* photo pixels */
};

/*
 * A nudge's parameters, no I/O: p an FDP ("2.1"), dx and dy whole
 * numbers (absent: 0) of at most large each way, not both 0. 0, or -1
 * with the reason in err ("unknown point", "step out of range").
 */
int	phonecreate_nudge_parse(const char *p, const char *dx,
	    const char *dy, int large, struct phonecreate_nudge *out,
	    char *err, size_t errlen);
/* Move the point of m (on a w x h photo) by n, kept on the photo. */
void	phonecreate_move(struct mask *m, int w, int h,
	    const struct phonecreate_nudge *n);
/*
 * Draw m (photo pixels) on im, the view of the photo's region crop (x,
 * y, w, h); the point sel crossed in red, or -1. Points off the view
 * are not drawn.
 */
void	phonecreate_draw(struct image *im, const struct mask *m,
	    const int crop[4], int sel);

#endif
