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
 * The face mask: parser, geometric checks, canonical writer and the
 * default face. Feature points after ISO/IEC 14496-2 Annex C, figure
 * C-1 and table C-1 (facial definition parameters).
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "mask.h"

#define L	MASK_SIDE_LEFT
#define R	MASK_SIDE_RIGHT
#define M	MASK_SIDE_MID

/* Annex C table C-1, in file order; names as the standard gives them. */
const struct mask_point_info mask_points[MASK_NPOINTS] = {
	{ 11, 4, "11.4", "top of skull", M, MASK_FP_11_4 },
	{ 11, 1, "11.1", "middle border between hair and forehead", M,
	    MASK_FP_11_1 },
	{ 2, 1, "2.1", "bottom of the chin", M, MASK_FP_2_1 },
	{ 2, 13, "2.13", "left corner of jaw bone", L, MASK_FP_2_14 },
	{ 2, 14, "2.14", "right corner of jaw bone", R, MASK_FP_2_13 },
	{ 5, 3, "5.3", "left cheek bone", L, MASK_FP_5_4 },
	{ 5, 4, "5.4", "right cheek bone", R, MASK_FP_5_3 },
	{ 4, 1, "4.1", "right corner of left eyebrow", L, MASK_FP_4_2 },
	{ 4, 2, "4.2", "left corner of right eyebrow", R, MASK_FP_4_1 },
	{ 4, 3, "4.3", "uppermost point of the left eyebrow", L,
	    MASK_FP_4_4 },
	{ 4, 4, "4.4", "uppermost point of the right eyebrow", R,
	    MASK_FP_4_3 },
	{ 4, 5, "4.5", "left corner of left eyebrow", L, MASK_FP_4_6 },
	{ 4, 6, "4.6", "right corner of right eyebrow", R, MASK_FP_4_5 },
	{ 3, 5, "3.5", "centre of the pupil of the left eye", L,
	    MASK_FP_3_6 },
	{ 3, 6, "3.6", "centre of the pupil of the right eye", R,
	    MASK_FP_3_5 },
	{ 3, 7, "3.7", "left corner of left eye", L, MASK_FP_3_12 },
	{ 3, 8, "3.8", "left corner of right eye", R, MASK_FP_3_11 },
	{ 3, 11, "3.11", "right corner of left eye", L, MASK_FP_3_8 },
	{ 3, 12, "3.12", "right corner of right eye", R, MASK_FP_3_7 },
	{ 9, 1, "9.1", "left nostril border", L, MASK_FP_9_2 },
	{ 9, 2, "9.2", "right nostril border", R, MASK_FP_9_1 },
	{ 9, 3, "9.3", "nose tip", M, MASK_FP_9_3 },
	{ 8, 1, "8.1", "middle point of outer upper lip contour", M,
	    MASK_FP_8_1 },
	{ 8, 2, "8.2", "middle point of outer lower lip contour", M,
	    MASK_FP_8_2 },
	{ 8, 3, "8.3", "left corner of outer lip contour", L, MASK_FP_8_4 },
	{ 8, 4, "8.4", "right corner of outer lip contour", R, MASK_FP_8_3 },
};

#undef L
#undef R
#undef M

/*
 * The generic face: x to the image's right, y down, in units of the
 * pupil distance, origin between the pupils. Average adult proportions
 * (facial thirds, eye width about half the pupil distance), checked on
 * the hand-placed astronaut mask in tests/data/photo.
 */
static const double mask_template[MASK_NPOINTS][2] = {
	[MASK_FP_11_4] = { 0, -1.95 },
	[MASK_FP_11_1] = { 0, -1.10 },
	[MASK_FP_2_1] = { 0, 1.80 },
	[MASK_FP_2_13] = { 0.90, 1.15 },
	[MASK_FP_2_14] = { -0.90, 1.15 },
	[MASK_FP_5_3] = { 1.00, 0.40 },
	[MASK_FP_5_4] = { -1.00, 0.40 },
	[MASK_FP_4_1] = { 0.22, -0.28 },
	[MASK_FP_4_2] = { -0.22, -0.28 },
	[MASK_FP_4_3] = { 0.52, -0.36 },
	[MASK_FP_4_4] = { -0.52, -0.36 },
	[MASK_FP_4_5] = { 0.80, -0.25 },
	[MASK_FP_4_6] = { -0.80, -0.25 },
	[MASK_FP_3_5] = { 0.50, 0 },
	[MASK_FP_3_6] = { -0.50, 0 },
	[MASK_FP_3_7] = { 0.77, 0 },
	[MASK_FP_3_8] = { -0.25, 0.01 },
	[MASK_FP_3_11] = { 0.25, 0.01 },
	[MASK_FP_3_12] = { -0.77, 0 },
	[MASK_FP_9_1] = { 0.26, 0.60 },
	[MASK_FP_9_2] = { -0.26, 0.60 },
	[MASK_FP_9_3] = { 0, 0.56 },
	[MASK_FP_8_1] = { 0, 0.85 },
	[MASK_FP_8_2] = { 0, 1.20 },
	[MASK_FP_8_3] = { 0.45, 0.98 },
	[MASK_FP_8_4] = { -0.45, 0.98 },
};
#define MASK_TPL_TOP	(-1.95)
#define MASK_TPL_BOTTOM	1.80
#define MASK_TPL_HALFW	1.00
#define MASK_TPL_MOUTH	0.98	/* the lip corners' midpoint */
#define MASK_DEFAULT_FILL 0.6	/* of the photo's height or width */

int
mask_lookup(const char *fdp, size_t len)
{
	int	i;

	for (i = 0; i < MASK_NPOINTS; i++)
		if (strlen(mask_points[i].fdp) == len &&
		    memcmp(mask_points[i].fdp, fdp, len) == 0)
			return i;
	return -1;
}

/* A token of at most 24 bytes, unprintable bytes as '?', for errors. */
static void
mask_quote(const char *s, size_t n, char *out, size_t outlen)
{
	size_t	i, j = 0;

	for (i = 0; i < n && j + 4 < outlen; i++) {
		if (i == 24) {
			out[j++] = '.';
			out[j++] = '.';
			out[j++] = '.';
			break;
		}
		out[j++] = s[i] >= 0x20 && s[i] < 0x7f ? s[i] : '?';
	}
	out[j] = '\0';
}

static int
mask_isspace(int c)
{
	return c == ' ' || c == '\t';
}

static int
mask_isdigit(int c)
{
	return c >= '0' && c <= '9';
}

/*
 * A coordinate: -?[0-9]+(\.[0-9]*)? or -?\.[0-9]+, no exponent, no
 * inf or nan (so strtod and its locale are not used). Fraction digits
 * past the 15th are dropped: they are far below a pixel.
 */
static int
mask_number(const char *s, size_t n, double *v)
{
	size_t		 i = 0;
	int		 neg = 0, idig = 0, fdig = 0;
	double		 ip = 0, fp = 0, scale = 1;

	if (i < n && s[i] == '-') {
		neg = 1;
		i++;
	}
	for (; i < n && mask_isdigit(s[i]); i++, idig++)
		if (idig < 9)
			ip = ip * 10 + (s[i] - '0');
		else
			return -1;	/* a billion pixels: not a photo */
	if (i < n && s[i] == '.') {
		for (i++; i < n && mask_isdigit(s[i]); i++, fdig++)
			if (fdig < 15) {
				fp = fp * 10 + (s[i] - '0');
				scale *= 10;
			}
	}
	if (i != n || (idig == 0 && fdig == 0))
		return -1;
	*v = ip + fp / scale;
	if (neg)
		*v = -*v;
	return 0;
}

/* The length of the token at s (up to blank, '#' or the end). */
static size_t
mask_token(const char *s, size_t n)
{
	size_t	i;

	for (i = 0; i < n && !mask_isspace(s[i]) && s[i] != '#'; i++)
		;
	return i;
}

/*
 * One line (no LF, no trailing CR). Returns 0 blank, 1 with a point,
 * or -1 with the reason in err.
 */
static int
mask_line(const char *s, size_t n, int lineno, int *pt, const char **fdp,
    size_t *fdplen, double *x, double *y, char *err, size_t errlen)
{
	char		 q[32];
	const char	*what[2] = { "X", "Y" };
	double		*v[2] = { x, y };
	size_t		 i = 0, t, k;
	int		 j;

	for (k = 0; k < n; k++)
		if (s[k] == '#')
			break;
		else if ((unsigned char)s[k] < 0x20 && s[k] != '\t') {
			err_set(err, errlen, "line %d: control character "
			    "0x%02x", lineno, (unsigned char)s[k]);
			return -1;
		}
	n = k;		/* the comment is ignored */
	while (i < n && mask_isspace(s[i]))
		i++;
	if (i == n)
		return 0;
	t = mask_token(s + i, n - i);
	*fdp = s + i;
	*fdplen = t;
	for (k = 0; k < t && mask_isdigit(s[i + k]); k++)
		;
	if (k == 0 || k == t || s[i + k] != '.' || k + 1 == t) {
		mask_quote(s + i, t, q, sizeof(q));
		err_set(err, errlen, "line %d: '%s' is not a feature point "
		    "(expected FDP X Y, e.g. 8.3 246 141.5)", lineno, q);
		return -1;
	}
	for (k++; k < t; k++)
		if (!mask_isdigit(s[i + k])) {
			mask_quote(s + i, t, q, sizeof(q));
			err_set(err, errlen, "line %d: '%s' is not a feature "
			    "point (expected FDP X Y, e.g. 8.3 246 141.5)",
			    lineno, q);
			return -1;
		}
	*pt = mask_lookup(s + i, t);
	i += t;
	for (j = 0; j < 2; j++) {
		while (i < n && mask_isspace(s[i]))
			i++;
		mask_quote(*fdp, *fdplen, q, sizeof(q));
		if (i == n) {
			err_set(err, errlen, "line %d: point %s has no %s "
			    "coordinate", lineno, q, what[j]);
			return -1;
		}
		t = mask_token(s + i, n - i);
		if (mask_number(s + i, t, v[j]) == -1) {
			mask_quote(s + i, t, q, sizeof(q));
			err_set(err, errlen, "line %d: bad %s coordinate '%s' "
			    "(a decimal number of pixels, e.g. 141.5)", lineno,
			    what[j], q);
			return -1;
		}
		i += t;
	}
	while (i < n && mask_isspace(s[i]))
		i++;
	if (i < n) {
		mask_quote(s + i, mask_token(s + i, n - i), q, sizeof(q));
		err_set(err, errlen, "line %d: unexpected '%s' after the "
		    "coordinates", lineno, q);
		return -1;
	}
	return 1;
}

#define MASK_MAX_LISTED	8	/* unknown or repeated points named */

int
mask_parse(const char *buf, size_t len, struct mask *m, char *err,
    size_t errlen)
{
	struct {
		char	fdp[16];
		int	line, first;
	}		 unk[MASK_MAX_LISTED], rep[MASK_MAX_LISTED];
	int		 seen[MASK_NPOINTS] = { 0 };
	int		 nunk = 0, nrep = 0, nmiss = 0, lineno = 0, r, pt, i;
	const char	*s, *eol, *fdp;
	size_t		 pos = 0, n, fdplen;
	double		 x, y;

	memset(m, 0, sizeof(*m));
	if (err != NULL && errlen > 0)
		err[0] = '\0';
	if (buf == NULL)
		len = 0;
	if (len > MASK_MAX_BYTES) {
		err_set(err, errlen, "mask is %zu bytes (at most %d)", len,
		    MASK_MAX_BYTES);
		return -1;
	}
	if (len >= 3 && memcmp(buf, "\xef\xbb\xbf", 3) == 0)
		pos = 3;	/* a UTF-8 byte order mark, as Notepad saves */
	while (pos < len) {
		lineno++;
		s = buf + pos;
		eol = memchr(s, '\n', len - pos);
		n = eol != NULL ? (size_t)(eol - s) : len - pos;
		pos += n + (eol != NULL);
		if (n > 0 && s[n - 1] == '\r')
			n--;
		if (n > MASK_MAX_LINE) {
			err_set(err, errlen, "line %d: longer than %d bytes",
			    lineno, MASK_MAX_LINE);
			return -1;
		}
		if ((r = mask_line(s, n, lineno, &pt, &fdp, &fdplen, &x, &y,
		    err, errlen)) == -1)
			return -1;
		if (r == 0)
			continue;
		if (pt == -1) {
			if (nunk < MASK_MAX_LISTED) {
				mask_quote(fdp, fdplen, unk[nunk].fdp,
				    sizeof(unk[nunk].fdp));
				unk[nunk].line = lineno;
			}
			nunk++;
			continue;
		}
		if (seen[pt]) {
			if (nrep < MASK_MAX_LISTED) {
				snprintf(rep[nrep].fdp, sizeof(rep[nrep].fdp),
				    "%s", mask_points[pt].fdp);
				rep[nrep].first = seen[pt];
				rep[nrep].line = lineno;
			}
			nrep++;
			continue;
		}
		seen[pt] = lineno;
		m->x[pt] = x;
		m->y[pt] = y;
	}
	for (i = 0; i < MASK_NPOINTS; i++)
		nmiss += !seen[i];
	if (nunk == 0 && nrep == 0 && nmiss == 0)
		return 0;
	if (nunk == 0 && nrep == 0 && nmiss == MASK_NPOINTS) {
		err_set(err, errlen, "no points in the mask (%d expected)",
		    MASK_NPOINTS);
		return -1;
	}
	if (nunk > 0) {
		err_cat(err, errlen, "unknown points:");
		for (i = 0; i < nunk && i < MASK_MAX_LISTED; i++)
			err_cat(err, errlen, " %s (line %d)", unk[i].fdp,
			    unk[i].line);
		if (nunk > MASK_MAX_LISTED)
			err_cat(err, errlen, " and %d more",
			    nunk - MASK_MAX_LISTED);
	}
	if (nrep > 0) {
		err_cat(err, errlen, "%srepeated points:",
		    nunk ? "; " : "");
		for (i = 0; i < nrep && i < MASK_MAX_LISTED; i++)
			err_cat(err, errlen, " %s (lines %d and %d)",
			    rep[i].fdp, rep[i].first, rep[i].line);
		if (nrep > MASK_MAX_LISTED)
			err_cat(err, errlen, " and %d more",
			    nrep - MASK_MAX_LISTED);
	}
	if (nmiss > 0) {
		err_cat(err, errlen, "%smissing points:",
		    nunk || nrep ? "; " : "");
		for (i = 0; i < MASK_NPOINTS; i++)
			if (!seen[i])
				err_cat(err, errlen, " %s",
				    mask_points[i].fdp);
	}
	return -1;
}

#define B(p)	(1u << (p))
#define EYE_L	(B(MASK_FP_3_5) | B(MASK_FP_3_7) | B(MASK_FP_3_11))
#define EYE_R	(B(MASK_FP_3_6) | B(MASK_FP_3_8) | B(MASK_FP_3_12))
#define BROW_L	(B(MASK_FP_4_1) | B(MASK_FP_4_3) | B(MASK_FP_4_5))
#define BROW_R	(B(MASK_FP_4_2) | B(MASK_FP_4_4) | B(MASK_FP_4_6))
#define NOSE	(B(MASK_FP_9_1) | B(MASK_FP_9_2) | B(MASK_FP_9_3))
#define MOUTH	(B(MASK_FP_8_1) | B(MASK_FP_8_2) | B(MASK_FP_8_3) | \
		    B(MASK_FP_8_4))
#define JAW	(B(MASK_FP_2_13) | B(MASK_FP_2_14))
#define CHEEK	(B(MASK_FP_5_3) | B(MASK_FP_5_4))

/* Every point of one set above (in the face's axes) every one of another. */
static const struct mask_above {
	const char	*upper, *lower;
	uint32_t	 a, b;
} mask_above[] = {
	{ "the top of the skull", "the hairline", B(MASK_FP_11_4),
	    B(MASK_FP_11_1) },
	{ "the hairline", "the eyebrows", B(MASK_FP_11_1), BROW_L | BROW_R },
	{ "the left eyebrow", "the left eye", BROW_L, EYE_L },
	{ "the right eyebrow", "the right eye", BROW_R, EYE_R },
	{ "the eyebrows", "the cheek bones", BROW_L | BROW_R, CHEEK },
	{ "the eyes", "the nose", EYE_L | EYE_R, NOSE },
	{ "the eyes", "the jaw corners", EYE_L | EYE_R, JAW },
	{ "the nose", "the mouth", NOSE, MOUTH & ~B(MASK_FP_8_2) },
	{ "the upper lip", "the lower lip", B(MASK_FP_8_1), B(MASK_FP_8_2) },
	{ "the cheek bones", "the jaw corners", CHEEK, JAW },
	{ "the mouth", "the chin", MOUTH, B(MASK_FP_2_1) },
	{ "the jaw corners", "the chin", JAW, B(MASK_FP_2_1) },
};

/* Points in order from the image's left to its right, in face axes. */
static const struct mask_chain {
	const char	*what;
	int		 n;
	enum mask_point	 p[3];
} mask_chains[] = {
	{ "right eye", 3, { MASK_FP_3_12, MASK_FP_3_6, MASK_FP_3_8 } },
	{ "left eye", 3, { MASK_FP_3_11, MASK_FP_3_5, MASK_FP_3_7 } },
	{ "right eyebrow", 3, { MASK_FP_4_6, MASK_FP_4_4, MASK_FP_4_2 } },
	{ "left eyebrow", 3, { MASK_FP_4_1, MASK_FP_4_3, MASK_FP_4_5 } },
	{ "nose", 3, { MASK_FP_9_2, MASK_FP_9_3, MASK_FP_9_1 } },
	{ "upper lip", 3, { MASK_FP_8_4, MASK_FP_8_1, MASK_FP_8_3 } },
	{ "lower lip", 3, { MASK_FP_8_4, MASK_FP_8_2, MASK_FP_8_3 } },
	{ "jaw", 3, { MASK_FP_2_14, MASK_FP_2_1, MASK_FP_2_13 } },
	{ "right cheek bone and pupil", 2, { MASK_FP_5_4, MASK_FP_3_6 } },
	{ "left cheek bone and pupil", 2, { MASK_FP_3_5, MASK_FP_5_3 } },
	{ "right jaw and mouth corners", 2, { MASK_FP_2_14, MASK_FP_8_4 } },
	{ "left jaw and mouth corners", 2, { MASK_FP_8_3, MASK_FP_2_13 } },
};

/*
 * Triangles of the main features that the adaptation's triangle net
 * leans on; each must keep an area of MASK_MIN_AREA pupil distances
 * squared.
 */
static const enum mask_point mask_tris[][3] = {
	{ MASK_FP_3_12, MASK_FP_3_7, MASK_FP_2_1 },
	{ MASK_FP_3_6, MASK_FP_3_5, MASK_FP_9_3 },
	{ MASK_FP_3_12, MASK_FP_3_8, MASK_FP_4_4 },
	{ MASK_FP_3_11, MASK_FP_3_7, MASK_FP_4_3 },
	{ MASK_FP_9_2, MASK_FP_9_1, MASK_FP_8_1 },
	/*
	 * The mouth by its halves, each corner with the lips' middle: a
	 * closed, thin-lipped mouth has 8.1 on the corners' line (a
	 * triangle of both corners and 8.1 would collapse), yet its halves
	 * keep the lips' height.
	 */
	{ MASK_FP_8_4, MASK_FP_8_1, MASK_FP_8_2 },
	{ MASK_FP_8_3, MASK_FP_8_2, MASK_FP_8_1 },
	{ MASK_FP_8_4, MASK_FP_8_3, MASK_FP_2_1 },
	{ MASK_FP_2_14, MASK_FP_2_13, MASK_FP_2_1 },
	{ MASK_FP_5_4, MASK_FP_5_3, MASK_FP_11_1 },
	{ MASK_FP_2_14, MASK_FP_2_13, MASK_FP_11_4 },
};
#define MASK_MIN_AREA	0.01
#define MASK_MIN_GAP	0.02	/* of the pupil distance, at least 0.5 px */
#define MASK_MAX_ROLL	45.0	/* degrees */

#define nitems(a)	(sizeof(a) / sizeof((a)[0]))

static void
mask_setnames(char *err, size_t errlen, uint32_t set)
{
	int	i, first = 1;

	for (i = 0; i < MASK_NPOINTS; i++)
		if (set & B(i)) {
			err_cat(err, errlen, "%s%s", first ? "" : " ",
			    mask_points[i].fdp);
			first = 0;
		}
}

/* Every point finite and on the w x h photo; the first few listed. */
static int
mask_check_inside(const struct mask *m, int w, int h, char *err,
    size_t errlen)
{
	int	i, bad = 0;

	for (i = 0; i < MASK_NPOINTS; i++)
		if (!isfinite(m->x[i]) || !isfinite(m->y[i]) ||
		    m->x[i] < 0 || m->x[i] > w || m->y[i] < 0 ||
		    m->y[i] > h) {
			if (bad++ == 0)
				err_cat(err, errlen, "points outside the "
				    "%dx%d photo:", w, h);
			if (bad <= MASK_MAX_LISTED)
				err_cat(err, errlen, " %s (%.6g, %.6g)",
				    mask_points[i].fdp, m->x[i], m->y[i]);
		}
	return bad ? -1 : 0;
}

/*
 * No two points closer than *gap, a share of the pupils' distance *s,
 * which must itself be large enough.
 */
static int
mask_check_gaps(const struct mask *m, double *s, double *gap, char *err,
    size_t errlen)
{
	double	d;
	int	i, j;

	*s = hypot(m->x[MASK_FP_3_5] - m->x[MASK_FP_3_6],
	    m->y[MASK_FP_3_5] - m->y[MASK_FP_3_6]);
	*gap = fmax(0.5, MASK_MIN_GAP * *s);
	for (i = 0; i < MASK_NPOINTS; i++)
		for (j = i + 1; j < MASK_NPOINTS; j++) {
			d = hypot(m->x[i] - m->x[j], m->y[i] - m->y[j]);
			if (d >= *gap)
				continue;
			if (d == 0)
				return err_set(err, errlen, "points %s and %s "
				    "coincide", mask_points[i].fdp,
				    mask_points[j].fdp);
			return err_set(err, errlen, "points %s and %s are "
			    "too close (%.2f pixels, at least %.2f)",
			    mask_points[i].fdp, mask_points[j].fdp, d, *gap);
		}
	if (*s < MASK_MIN_EYES)
		return err_set(err, errlen, "pupils 3.5 and 3.6 are %.2f "
		    "pixels apart (at least %.0f)", *s, MASK_MIN_EYES);
	return 0;
}

/*
 * The points in the face's own axes: a across (to the image's right
 * when upright), b down from the eyes' centroid to the mouth's. Both
 * centroids are symmetric, so swapped left and right labels do not
 * move them. -1 when the face is upside down or turned too far.
 */
static int
mask_axes(const struct mask *m, double gap, double *a, double *b, char *err,
    size_t errlen)
{
	static const int	 eyes[6] = { MASK_FP_3_5, MASK_FP_3_6,
				    MASK_FP_3_7, MASK_FP_3_8, MASK_FP_3_11,
				    MASK_FP_3_12 };
	double			 cx, cy, mx, my, vx, vy, vl, roll;
	int			 i;

	cx = cy = mx = my = 0;
	for (i = 0; i < 6; i++) {
		cx += m->x[eyes[i]] / 6;
		cy += m->y[eyes[i]] / 6;
	}
	for (i = MASK_FP_8_1; i <= MASK_FP_8_4; i++) {
		mx += m->x[i] / 4;
		my += m->y[i] / 4;
	}
	vx = mx - cx;
	vy = my - cy;
	vl = hypot(vx, vy);
	if (vl < gap || vy <= 0)
		return err_set(err, errlen, "the eyes (3.5 3.6 3.7 3.8 3.11 "
		    "3.12) must be above the mouth (8.1 8.2 8.3 8.4)");
	roll = atan2(fabs(vx), vy) * 180 / M_PI;
	if (roll > MASK_MAX_ROLL)
		return err_set(err, errlen, "the face is turned by %.0f "
		    "degrees (at most %.0f): from the eyes (3.5 3.6 3.7 3.8 "
		    "3.11 3.12) to the mouth (8.1 8.2 8.3 8.4)", roll,
		    MASK_MAX_ROLL);
	vx /= vl;
	vy /= vl;
	for (i = 0; i < MASK_NPOINTS; i++) {
		a[i] = (m->x[i] - cx) * vy - (m->y[i] - cy) * vx;
		b[i] = (m->x[i] - cx) * vx + (m->y[i] - cy) * vy;
	}
	return 0;
}

/* Left and right across the face: mirror pairs, chains, the nose line. */
static int
mask_check_across(const double *a, double gap, char *err, size_t errlen)
{
	size_t	t;
	int	i, j, k, bad = 0;

	for (i = 0; i < MASK_NPOINTS; i++) {
		if (mask_points[i].side != MASK_SIDE_LEFT)
			continue;
		j = mask_points[i].mirror;
		if (a[i] - a[j] >= gap)
			continue;
		if (bad++ == 0)
			err_cat(err, errlen, "left and right swapped (the "
			    "subject's left is on the image's right):");
		err_cat(err, errlen, " %s/%s", mask_points[i].fdp,
		    mask_points[j].fdp);
	}
	if (bad)
		return -1;
	for (t = 0; t < nitems(mask_chains); t++)
		for (k = 1; k < mask_chains[t].n; k++) {
			i = mask_chains[t].p[k - 1];
			j = mask_chains[t].p[k];
			if (a[j] - a[i] >= gap)
				continue;
			return err_set(err, errlen, "%s out of order: %s must "
			    "be on the image's left of %s",
			    mask_chains[t].what, mask_points[i].fdp,
			    mask_points[j].fdp);
		}
	for (i = MASK_FP_11_4; i <= MASK_FP_11_1; i++)
		if (a[i] <= fmin(a[MASK_FP_5_4], a[MASK_FP_2_14]) ||
		    a[i] >= fmax(a[MASK_FP_5_3], a[MASK_FP_2_13]))
			return err_set(err, errlen, "point %s is beside the "
			    "face (outside 5.4 2.14 .. 5.3 2.13)",
			    mask_points[i].fdp);
	return 0;
}

/* Above and below down the face, and no triangle collapsed. */
static int
mask_check_down(const double *a, const double *b, double gap, double s,
    char *err, size_t errlen)
{
	double	area;
	size_t	t;
	int	i, j, k;

	for (t = 0; t < nitems(mask_above); t++)
		for (i = 0; i < MASK_NPOINTS; i++)
			for (j = 0; j < MASK_NPOINTS; j++) {
				if (!(mask_above[t].a & B(i)) ||
				    !(mask_above[t].b & B(j)) ||
				    b[j] - b[i] >= gap)
					continue;
				err_set(err, errlen, "%s (",
				    mask_above[t].upper);
				mask_setnames(err, errlen, mask_above[t].a);
				err_cat(err, errlen, ") must be above %s (",
				    mask_above[t].lower);
				mask_setnames(err, errlen, mask_above[t].b);
				err_cat(err, errlen, "): %s is not above "
				    "%s", mask_points[i].fdp,
				    mask_points[j].fdp);
				return -1;
			}
	for (t = 0; t < nitems(mask_tris); t++) {
		i = mask_tris[t][0];
		j = mask_tris[t][1];
		k = mask_tris[t][2];
		area = fabs((a[j] - a[i]) * (b[k] - b[i]) -
		    (a[k] - a[i]) * (b[j] - b[i])) / 2;
		if (area >= MASK_MIN_AREA * s * s)
			continue;
		return err_set(err, errlen, "collapsed triangle %s %s %s (%.2f "
		    "square pixels, at least %.2f)", mask_points[i].fdp,
		    mask_points[j].fdp, mask_points[k].fdp, area,
		    MASK_MIN_AREA * s * s);
	}
	return 0;
}

int
mask_validate(const struct mask *m, int w, int h, char *err, size_t errlen)
{
	double	a[MASK_NPOINTS], b[MASK_NPOINTS], s, gap;

	if (err != NULL && errlen > 0)
		err[0] = '\0';
	if (mask_check_inside(m, w, h, err, errlen) == -1 ||
	    mask_check_gaps(m, &s, &gap, err, errlen) == -1 ||
	    mask_axes(m, gap, a, b, err, errlen) == -1 ||
	    mask_check_across(a, gap, err, errlen) == -1 ||
	    mask_check_down(a, b, gap, s, err, errlen) == -1)
		return -1;
	return 0;
}

/* A coordinate to 0.01 pixel, without locale or exponent. */
static void
mask_fmtnum(double v, char *out, size_t outlen)
{
	long long	c;
	int		n;

	c = llround(v * 100);
	n = snprintf(out, outlen, "%s%lld.%02lld", c < 0 ? "-" : "",
	    llabs(c) / 100, llabs(c) % 100);
	/* Trim "246.50" to "246.5" and "246.00" to "246". */
	while (n > 0 && out[n - 1] == '0')
		out[--n] = '\0';
	if (n > 0 && out[n - 1] == '.')
		out[--n] = '\0';
	if (strcmp(out, "-0") == 0)
		snprintf(out, outlen, "0");
}

int
mask_format(const struct mask *m, char *buf, size_t len)
{
	char	x[32], y[32];
	size_t	n = 0;
	int	i, r;

	r = snprintf(buf, len,
	    "# LiveMail face mask: MPEG-4 feature points (ISO/IEC 14496-2 "
	    "Annex C)\n"
	    "# FDP X Y in pixels of the photo as displayed, origin "
	    "top-left\n");
	if (r < 0 || (size_t)r >= len)
		return -1;
	n = (size_t)r;
	for (i = 0; i < MASK_NPOINTS; i++) {
		if (!isfinite(m->x[i]) || !isfinite(m->y[i]) ||
		    fabs(m->x[i]) > 1e9 || fabs(m->y[i]) > 1e9)
			return -1;
		mask_fmtnum(m->x[i], x, sizeof(x));
		mask_fmtnum(m->y[i], y, sizeof(y));
		r = snprintf(buf + n, len - n, "%s %s %s\t# %s\n",
		    mask_points[i].fdp, x, y, mask_points[i].name);
		if (r < 0 || (size_t)r >= len - n)
			return -1;
		n += (size_t)r;
	}
	return (int)n;
}

void
mask_fit(double rx, double ry, double lx, double ly, double mouth_x,
    double mouth_y, struct mask *m)
{
	double	ex, ey, s, ux, uy, dm, shear, kv;
	int	i;

	ex = (rx + lx) / 2;
	ey = (ry + ly) / 2;
	s = hypot(lx - rx, ly - ry);
	if (s <= 0)
		s = 1;
	ux = (lx - rx) / s;
	uy = (ly - ry) / s;
	/* The mouth in the face's axes: down (u turned 90 cw), across. */
	dm = (mouth_x - ex) * -uy + (mouth_y - ey) * ux;
	shear = (mouth_x - ex) * ux + (mouth_y - ey) * uy;
	kv = dm / (MASK_TPL_MOUTH * s);
	kv = fmin(fmax(kv, 0.75), 1.35);
	shear = fmin(fmax(shear / (MASK_TPL_MOUTH * s), -0.3), 0.3);
	for (i = 0; i < MASK_NPOINTS; i++) {
		double	tx = mask_template[i][0], ty = mask_template[i][1] * kv;
		double	across = (tx + shear * ty / kv) * s, down = ty * s;

		m->x[i] = ex + across * ux - down * uy;
		m->y[i] = ey + across * uy + down * ux;
	}
}

void
mask_default(int w, int h, struct mask *m)
{
	double	k, cx, cy;

	k = fmin(MASK_DEFAULT_FILL * h / (MASK_TPL_BOTTOM - MASK_TPL_TOP),
	    MASK_DEFAULT_FILL * w / (2 * MASK_TPL_HALFW));
	cx = w / 2.0;
	cy = h / 2.0 - k * (MASK_TPL_TOP + MASK_TPL_BOTTOM) / 2;
	mask_fit(cx - k / 2, cy, cx + k / 2, cy, cx, cy + MASK_TPL_MOUTH * k,
	    m);
}
