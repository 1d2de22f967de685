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
 * A starting mask from the photo itself: the 68 landmarks of dlib's
 * shape predictor mapped to the 26 FDPs (mask_landmark.h) where dlib
 * and its model are present; else the face found by its skin colour,
 * the pupils and the mouth as dark blobs inside it, and the generic
 * face fitted to them. A guess for the user to correct, never trusted.
 */

#ifndef LM_MASK_DETECT_H
#define LM_MASK_DETECT_H

#include "image.h"
#include "mask.h"

/* How the mask was found. */
enum mask_detect_how {
	MASK_DETECT_NONE,	/* no face: mask_default() */
	MASK_DETECT_LANDMARKS,	/* dlib's 68 landmarks */
	MASK_DETECT_SKIN	/* the skin-colour fallback */
};

#define MASK_DETECT_SKIN_CONF	0.3	/* the fallback's confidence */

/*
 * Fill m with a mask for the RGB photo: the detected face if one is
 * found and the result passes mask_validate(), else mask_default().
 * Returns 1 when detected, 0 for the default (no face found), -1 on
 * allocation failure (m then holds the default too).
 */
int	mask_detect(const struct image *rgb, struct mask *m);

/*
 * As mask_detect(), also giving the confidence (0 to 1; 0 when no face
 * is found, MASK_DETECT_SKIN_CONF for the skin-colour fallback) and how
 * the mask was found; either may be NULL.
 */
int	mask_detect_full(const struct image *rgb, struct mask *m,
	    double *confidence, enum mask_detect_how *how);

/* mask_detect_full() without the how. */
int	mask_detect_conf(const struct image *rgb, struct mask *m,
	    double *confidence);

/* "landmarks", "skin" or "none". */
const char	*mask_detect_how_name(enum mask_detect_how how);

#endif
