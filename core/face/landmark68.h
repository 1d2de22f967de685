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
 * A face and its 68 iBUG landmarks in an image, through dlib's HOG
 * frontal face detector and its shape predictor (Debian libdlib-data's
 * shape_predictor_68_face_landmarks.dat). A C interface over C++, built
 * only where dlib is found (configure: pkg-config dlib-1, HAVE_DLIB):
 * the product's automatic mask (mask_landmark.h) and the test suite's
 * judge use it. A struct landmark68 may be shared by threads: detection
 * never changes it.
 */

#ifndef LM_LANDMARK68_H
#define LM_LANDMARK68_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LANDMARK68_N		68
#define LANDMARK68_DEFAULT_MODEL \
	"/usr/share/dlib/shape_predictor_68_face_landmarks.dat"
#define LANDMARK68_MAX_SIDE	4096	/* image sides accepted */

struct landmark68;

/*
 * Load the predictor from path (NULL: LANDMARK68_DEFAULT_MODEL). NULL
 * with a reason in err if it cannot be read.
 */
struct landmark68	*landmark68_open(const char *path, char *err,
			    size_t errlen);

/*
 * Find a face in an 8-bit image of w x h pixels, channels 3
 * (RGB) or 4 (RGBA), rows stride bytes apart; the image is enlarged
 * (up to twice, by two each time) until a face is found or its shorter
 * side passes 1024. The face taken is the one whose centre lies nearest
 * near (x, y in the image's pixels), or the largest if near is NULL.
 * On success pts gets x0, y0, ... x67, y67 in the
 * image's pixels and box (if not NULL) the face's left, top, right,
 * bottom; returns the number of faces found (>= 1), 0 if none, -1 with
 * a reason in err on bad arguments.
 */
int	landmark68_detect(struct landmark68 *lm, const uint8_t *px, int w,
	    int h, size_t stride, int channels, const double *near,
	    double pts[2 * LANDMARK68_N], double box[4], char *err,
	    size_t errlen);

/*
 * Find the face of the highest score in an 8-bit grey image of w x h pixels, rows
 * stride bytes apart, as it is (no enlarging: the caller sizes it; a
 * face smaller than about 80 pixels is not found). On success pts gets
 * the 68 points in the image's pixels, box (if not NULL) the face's
 * left, top, right, bottom and score the HOG detector's score (0 at its
 * threshold, 1 to 3 for a clear frontal face); returns the number of
 * faces found (>= 1), 0 if none, -1 with a reason in err.
 */
int	landmark68_detect_grey(const struct landmark68 *lm,
	    const uint8_t *px, int w, int h, size_t stride,
	    double pts[2 * LANDMARK68_N], double box[4], double *score,
	    char *err, size_t errlen);

void	landmark68_close(struct landmark68 *lm);

#ifdef __cplusplus
}
#endif

#endif
