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
 * The face mask (livemail-mask(5)): the 26 MPEG-4 feature points
 * (ISO/IEC 14496-2 Annex C) a user places on a photo. Parser, checks,
 * canonical writer and a default face; no I/O.
 */

#ifndef LM_MASK_H
#define LM_MASK_H

#include <stddef.h>

#define MASK_NPOINTS	26
#define MASK_MAX_BYTES	(64 * 1024)	/* a mask file at most */
#define MASK_MAX_LINE	256		/* a line at most, without LF */
#define MASK_FORMAT_MAX	4096		/* mask_format() never needs more */
#define MASK_MIN_EYES	4.0		/* pupils at least this far apart */

/*
 * The 26 points in file order. "Left" and "right" are the subject's own
 * (Annex C): in a frontal photo the subject's left eye is on the image's
 * right.
 */
enum mask_point {
	MASK_FP_11_4,	/* top of skull */
	MASK_FP_11_1,	/* middle border between hair and forehead */
	MASK_FP_2_1,	/* bottom of the chin */
	MASK_FP_2_13,	/* left corner of jaw bone */
	MASK_FP_2_14,	/* right corner of jaw bone */
	MASK_FP_5_3,	/* left cheek bone */
	MASK_FP_5_4,	/* right cheek bone */
	MASK_FP_4_1,	/* right corner of left eyebrow */
	MASK_FP_4_2,	/* left corner of right eyebrow */
	MASK_FP_4_3,	/* uppermost point of the left eyebrow */
	MASK_FP_4_4,	/* uppermost point of the right eyebrow */
	MASK_FP_4_5,	/* left corner of left eyebrow */
	MASK_FP_4_6,	/* right corner of right eyebrow */
	MASK_FP_3_5,	/* centre of the pupil of the left eye */
	MASK_FP_3_6,	/* centre of the pupil of the right eye */
	MASK_FP_3_7,	/* left corner of left eye */
	MASK_FP_3_8,	/* left corner of right eye */
	MASK_FP_3_11,	/* right corner of left eye */
	MASK_FP_3_12,	/* right corner of right eye */
	MASK_FP_9_1,	/* left nostril border */
	MASK_FP_9_2,	/* right nostril border */
	MASK_FP_9_3,	/* nose tip */
	MASK_FP_8_1,	/* middle point of outer upper lip contour */
	MASK_FP_8_2,	/* middle point of outer lower lip contour */
	MASK_FP_8_3,	/* left corner of outer lip contour */
	MASK_FP_8_4	/* right corner of outer lip contour */
};

/* Which side of the subject a point is on. */
#define MASK_SIDE_MID	0
#define MASK_SIDE_LEFT	1	/* subject's left: image right */
#define MASK_SIDE_RIGHT	(-1)

struct mask_point_info {
	int		 group, index;	/* Annex C feature point group.index */
	const char	*fdp;		/* "11.4" */
	const char	*name;		/* "top of skull" */
	int		 side;		/* MASK_SIDE_* */
	enum mask_point	 mirror;	/* the point on the other side */
};

/* Indexed by enum mask_point. */
extern const struct mask_point_info mask_points[MASK_NPOINTS];

/* Pixel coordinates in the displayed photo, origin top-left, y down. */
struct mask {
	double	x[MASK_NPOINTS], y[MASK_NPOINTS];
};

/* The index of feature point "g.i" (len bytes, no NUL needed), or -1. */
int	mask_lookup(const char *fdp, size_t len);

/*
 * Parse a mask file: "FDP X Y" per line, '#' comments, blank lines,
 * LF or CRLF. All 26 points must appear exactly once. Returns 0, or -1
 * with the reason in err: a syntax error with its line number, or the
 * unknown, repeated and missing points named ("missing points: 8.3
 * 9.2"). Geometry is not checked here: see mask_validate().
 */
int	mask_parse(const char *buf, size_t len, struct mask *m, char *err,
	    size_t errlen);

/*
 * Check that the mask fits a w x h photo and is a possible face: every
 * point inside the photo; no two points on top of each other; eyes
 * above nose above mouth above chin, brows above eyes, 11.4 above 11.1
 * above the brows; the subject's left features on the image's right of
 * the right ones; each feature's points in order; no collapsed triangle
 * among the main features. A roll of the head up to 45 degrees is
 * allowed: the checks run in the face's own axes. Returns 0, or -1 with
 * the first failed check in err, naming its points.
 */
int	mask_validate(const struct mask *m, int w, int h, char *err,
	    size_t errlen);

/*
 * Write the canonical text of m (a comment header, then the 26 points in
 * file order, coordinates rounded to 0.01 pixel, each with its name as
 * a comment) into buf. Returns the length (without NUL), or -1 if len
 * is too small (MASK_FORMAT_MAX always suffices).
 */
int	mask_format(const struct mask *m, char *buf, size_t len);

/*
 * A generic frontal face scaled to fit a w x h photo (the head 60 % of
 * the height or the face 60 % of the width, whichever is smaller) and
 * centred. Valid for every photo of PHOTO_MIN_DIM or more pixels a side.
 */
void	mask_default(int w, int h, struct mask *m);

/*
 * Place the generic face by its pupils and mouth centre: the template
 * scaled to the pupil distance, turned to their axis, and stretched
 * vertically so the outer lip corners' midpoint falls on mouth_x/y.
 */
void	mask_fit(double rx, double ry, double lx, double ly, double mouth_x,
	    double mouth_y, struct mask *m);

#endif
