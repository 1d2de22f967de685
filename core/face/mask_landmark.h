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
 * The automatic mask from a face-landmark model (issue 17): dlib's HOG
 * face detector and 68-point iBUG shape predictor (landmark68.h) on a
 * grey, equalised and resized copy of the photo, the 68 points mapped to
 * the 26 FDPs of mask.h, and a confidence. The model (about 95 MB) is
 * loaded once per process, under a lock, by mask_landmark_preload() or
 * on first use; built without dlib (no HAVE_DLIB) every detection says
 * "unavailable".
 */

#ifndef LM_MASK_LANDMARK_H
#define LM_MASK_LANDMARK_H

#include <stddef.h>

#include "image.h"
#include "mask.h"

#define MASK_LANDMARK_N		68
#define MASK_LANDMARK_MIN_SIDE	400	/* working copy's shorter side */
#define MASK_LANDMARK_MAX_SIDE	1024	/* working copy's longer side */
#define MASK_LANDMARK_MAX_UP	4.0	/* enlarged at most this much */
#define MASK_LANDMARK_MIN_CONF	0.25	/* less is "no face" */

/*
 * Choose the model file before the first detection: NULL for the
 * default (/usr/share/dlib/shape_predictor_68_face_landmarks.dat), ""
 * for none (the skin-colour detector alone, as fuzz targets use).
 * Returns 0, or -1 once a model was loaded or tried.
 */
int	mask_landmark_model(const char *path);

/*
 * 1 if the landmark detector can be used (loading the model the first
 * time, which takes about a second), 0 if not, with the reason in err.
 */
int	mask_landmark_ready(char *err, size_t errlen);

/*
 * Start loading the model in a detached thread (daemons at start-up, so
 * their first photo finds it ready), logging
 * "- WHO landmark-model loaded ms=N" or why it is unavailable; who must
 * outlive the thread. A detection meanwhile waits for this load. The
 * process may exit during the load. Returns 0, or -1 if no thread.
 */
int	mask_landmark_preload(const char *who);

/*
 * Find the face in a photo of 1, 3 or 4 channels. Returns 1 with m and
 * confidence (0 to 1: the detector's score times the shape check) when
 * a face is found, its confidence is MASK_LANDMARK_MIN_CONF or more and
 * its mask passes mask_validate(), 0 when no face is found (m
 * untouched, confidence 0), -1 when the detector cannot be
 * used or on error (reason in err).
 */
int	mask_landmark_detect(const struct image *im, struct mask *m,
	    double *confidence, char *err, size_t errlen);

/*
 * The working copy: the luma of im, histogram-equalised (so grey and
 * colour-cast photos look alike to the detector), resized by *scale so
 * the shorter side is at least MASK_LANDMARK_MIN_SIDE (by at most
 * MASK_LANDMARK_MAX_UP) and the longer at most MASK_LANDMARK_MAX_SIDE.
 * Returns 0, or -1 on bad input or out of memory. No I/O.
 */
int	mask_landmark_prepare(const struct image *im, struct image *grey,
	    double *scale);

/*
 * Place the 26 points from the 68 iBUG landmarks (x0, y0, ... in the
 * photo's pixels) on a w x h photo: the points the landmarks carry
 * directly, the pupils as the eye contours' centres, and the skull,
 * hairline, jaw corners and cheek bones built from the face's own
 * axes. Points are pulled into the photo. Returns 0, or -1 if the
 * result fails mask_validate().
 */
int	mask_landmark_place(const double pts[2 * MASK_LANDMARK_N], int w,
	    int h, struct mask *m);

/*
 * How face-like the 68 landmarks are, 0 to 1: the mouth, nose and chin
 * below the eyes at their usual distances, the face's width, both eyes
 * of a size and the nose between them (a turned head scores lower).
 */
double	mask_landmark_shape(const double pts[2 * MASK_LANDMARK_N]);

#endif
