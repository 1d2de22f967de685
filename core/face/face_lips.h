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
 * The adapted face's lips opened to the photo's own (issue 13): a photo
 * smiling with its teeth has its lips apart, and the 26-point mask does
 * not say where; the mesh then shut the mouth across the teeth, which
 * rode on the lips when they moved. This finds the teeth (or the dark
 * of an open mouth) between the lips in the photo, puts the inner lip
 * contour on their edges, so the lips carry only lips and the model's
 * teeth and cavity show between them, and records the opening as the
 * model's lipgap for face_model_deform() to close on p, b, m.
 */

#ifndef LM_FACE_LIPS_H
#define LM_FACE_LIPS_H

#include "face_model.h"
#include "image.h"

#define FACE_LIPS_MIN_GAP	0.04	/* of the mouth's width: "apart" */

/*
 * m: a model adapted to photo (face_adapt()). Returns 1 when the lips
 * were found apart and opened (m->lipgap set, the FAP units derived
 * again since 2.2 moved), 0 when the mouth is shut or the model lacks
 * the lip points (m unchanged), -1 with err when the moved points leave
 * no FAP units.
 */
int	face_lips_fit(struct face_model *m, const struct image *photo,
	    char *err, size_t errlen);

#endif
