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
 * Unit tests of core/face/mask.c and mask_detect.c: the livemail-mask(5)
 * syntax and every refusal, the geometric checks, the canonical writer,
 * the default face, and detection on a real portrait against points
 * placed by hand.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavutil/log.h>

#include "image.h"
#include "mask.h"
#include "mask_detect.h"
#include "mask_landmark.h"
#include "photo.h"
#include "synth_face.h"
#include "tap.h"
#include "testfile.h"

/* A test photo or mask; empty (and a diagnostic) when it is missing. */
static char *
slurp(const char *name, size_t *len)
{
	char	*buf = testfile_photo(name, len);

	if (buf == NULL) {
		tap_diag("cannot read %s", name);
		buf = calloc(1, 1);
	}
	return buf;
}

/* The hand-placed mask of astronaut-256.jpg. */
static struct mask	hand;

static void
parse_bad(const char *text, size_t len, const char *want, const char *name)
{
	struct mask	m;
	char		err[512] = "";
	int		r;

	r = mask_parse(text, len, &m, err, sizeof(err));
	tap_refuses(1, r, err, want, name);
}

/* The hand mask as text with line `line` (0-based) replaced. */
static char *
edit(int line, const char *with)
{
	static char	buf[8192];
	size_t		n = 0;
	int		i;

	for (i = 0; i < MASK_NPOINTS; i++) {
		if (i == line)
			n += (size_t)snprintf(buf + n, sizeof(buf) - n, "%s\n",
			    with);
		else
			n += (size_t)snprintf(buf + n, sizeof(buf) - n,
			    "%s %.2f %.2f\n", mask_points[i].fdp, hand.x[i],
			    hand.y[i]);
	}
	return buf;
}

static void
test_table(void)
{
	char	fdp[16];
	int	i, ok = 1;

	for (i = 0; i < MASK_NPOINTS; i++) {
		snprintf(fdp, sizeof(fdp), "%d.%d", mask_points[i].group,
		    mask_points[i].index);
		if (strcmp(fdp, mask_points[i].fdp) != 0 ||
		    mask_lookup(fdp, strlen(fdp)) != i ||
		    (int)mask_points[mask_points[i].mirror].mirror != i ||
		    mask_points[mask_points[i].mirror].side !=
		    -mask_points[i].side)
			ok = 0;
	}
	tap_ok(ok, "point table: names, lookup, mirrors and sides agree");
	tap_ok(mask_lookup("8.3", 3) == MASK_FP_8_3 &&
	    mask_lookup("8.30", 4) == -1 && mask_lookup("2.2", 3) == -1,
	    "lookup is exact");
	TAP_STREQ(mask_points[MASK_FP_8_3].name,
	    "left corner of outer lip contour", "8.3 is the subject's left "
	    "mouth corner");
	tap_ok(mask_points[MASK_FP_3_5].side == MASK_SIDE_LEFT &&
	    mask_points[MASK_FP_11_4].side == MASK_SIDE_MID,
	    "3.5 is on the subject's left, 11.4 on the midline");
}

/* Completeness: missing, repeated and unknown points. */
static void
test_parse_complete(void)
{
	struct mask	 m;
	char		 err[512];
	char		*text;

	/* Completeness. */
	text = edit(MASK_FP_8_3, "# 8.3 removed");
	parse_bad(text, strlen(text), "missing points: 8.3", "a missing 8.3");
	text = edit(MASK_FP_8_3, "9.1 1 2");
	parse_bad(text, strlen(text), "repeated points: 9.1 (lines 20 and 25)",
	    "a repeated 9.1");
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == -1 &&
	    strstr(err, "; missing points: 8.3") != NULL,
	    "... and names the missing 8.3 too");
	text = edit(MASK_FP_9_2, "2.2 1 2");
	parse_bad(text, strlen(text), "unknown points: 2.2 (line 21); "
	    "missing points: 9.2", "an unknown 2.2 for 9.2");
	text = edit(MASK_FP_8_3, "8.30 1 2");
	parse_bad(text, strlen(text), "unknown points: 8.30", "8.30 for 8.3");
	parse_bad("", 0, "no points", "an empty mask");
	parse_bad("# nothing\n\n", 11, "no points", "only comments");
	parse_bad("8.3 246 141.5\n9.2 1 1\n", 22, "missing points: 11.4 11.1",
	    "a mask of two points");
}

/* Syntax errors, each with its line; the size limits (big: a buffer
 * of MASK_MAX_BYTES + 16, freed here). */
static void
test_parse_syntax(char *big)
{
	static const struct tap_bad	syntax[] = {
#include "t_mask_bad.def"
	};
	struct mask	 m;
	char		 err[512];
	char		*text, line[400];
	size_t		 len, i;

	for (i = 0; i < sizeof(syntax) / sizeof(syntax[0]); i++) {
		text = edit(2, syntax[i].text);
		parse_bad(text, strlen(text), syntax[i].want, syntax[i].name);
	}
	text = edit(2, "2.1 3 4X");
	len = strlen(text);
	*strchr(text, 'X') = '\0';
	parse_bad(text, len, "line 3: control character 0x00", "a NUL byte");

	memset(line, ' ', sizeof(line));
	memcpy(line, "2.1 3 4", 7);
	line[MASK_MAX_LINE] = '\0';
	text = edit(2, line);
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == 0,
	    "a line of exactly %d bytes", MASK_MAX_LINE);
	line[MASK_MAX_LINE] = '#';
	line[MASK_MAX_LINE + 1] = '\0';
	text = edit(2, line);
	parse_bad(text, strlen(text), "line 3: longer than 256 bytes",
	    "a line of 257 bytes");
	memset(big, '\n', MASK_MAX_BYTES + 1);
	parse_bad(big, MASK_MAX_BYTES + 1, "at most 65536", "a mask over "
	    "64 KiB");
	free(big);
}

static void
test_parse(void)
{
	struct mask	 m;
	char		 err[512], out[MASK_FORMAT_MAX], out2[MASK_FORMAT_MAX];
	char		*text, *big;
	size_t		 len;
	int		 i, n;

	text = slurp("astronaut-256.mask", &len);
	tap_ok(mask_parse(text, len, &hand, err, sizeof(err)) == 0,
	    "parses the hand-placed astronaut mask");
	tap_ok(hand.x[MASK_FP_8_3] == 122 && hand.y[MASK_FP_8_3] == 70.5,
	    "8.3 at 122 70.5");
	free(text);

	n = mask_format(&hand, out, sizeof(out));
	tap_ok(n > 0 && (size_t)n == strlen(out) && out[0] == '#',
	    "formats (%d bytes) with a comment header", n);
	tap_ok(mask_parse(out, (size_t)n, &m, err, sizeof(err)) == 0 &&
	    memcmp(&m, &hand, sizeof(m)) == 0, "format then parse is exact");
	mask_format(&m, out2, sizeof(out2));
	TAP_STREQ(out2, out, "the canonical text is stable");
	tap_ok(strstr(out, "\n8.3 122 70.5\t# left corner of outer lip "
	    "contour\n") != NULL, "a canonical line: 8.3 122 70.5 # name");
	tap_ok(mask_format(&hand, out, 100) == -1, "a small buffer is -1");
	m = hand;
	m.x[0] = 1.0 / 3;
	m.y[0] = 1e-7;
	mask_format(&m, out, sizeof(out));
	tap_ok(strstr(out, "11.4 0.33 0\t") != NULL,
	    "coordinates rounded to 0.01, no exponent");

	/* Syntax the format allows. */
	text = edit(0, "  11.4\t112   12 # top, with blanks and tabs");
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == 0 &&
	    m.x[0] == 112 && m.y[0] == 12, "blanks, tabs, comment at line end");
	text = edit(0, "11.4 112.#12");
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == -1,
	    "a comment right after a number cuts the line");
	text = edit(0, "11.4 112. .5#x");
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == 0 &&
	    m.x[0] == 112 && m.y[0] == 0.5, "112. and .5 are numbers");
	text = edit(0, "11.4 0112.25000000000000000001 -3");
	tap_ok(mask_parse(text, strlen(text), &m, err, sizeof(err)) == 0 &&
	    fabs(m.x[0] - 112.25) < 1e-9 && m.y[0] == -3,
	    "long fractions and a minus sign parse");
	n = 0;
	big = malloc(MASK_MAX_BYTES + 16);
	n += snprintf(big + n, 64, "\xef\xbb\xbf# BOM, CRLF, blank lines\r\n");
	for (i = 0; i < MASK_NPOINTS; i++)
		n += snprintf(big + n, 64, "\r\n%s %.2f %.2f\r\n",
		    mask_points[MASK_NPOINTS - 1 - i].fdp,
		    hand.x[MASK_NPOINTS - 1 - i], hand.y[MASK_NPOINTS - 1 - i]);
	tap_ok(mask_parse(big, (size_t)n, &m, err, sizeof(err)) == 0 &&
	    memcmp(&m, &hand, sizeof(m)) == 0,
	    "UTF-8 BOM, CRLF, blank lines, any order");
	big[n - 2] = '\0';	/* no final newline */
	tap_ok(mask_parse(big, (size_t)n - 2, &m, err, sizeof(err)) == 0,
	    "no newline at the end");

	test_parse_complete();
	test_parse_syntax(big);
}

static void
valid_bad(const struct mask *m, int w, int h, const char *want,
    const char *name)
{
	char	err[512] = "";
	int	r;

	r = mask_validate(m, w, h, err, sizeof(err));
	tap_refuses(1, r, err, want, name);
}

/* The hand mask with point p's y set to point from's + dy is refused. */
static void
y_bad(int p, int from, double dy, const char *want, const char *name)
{
	struct mask	m = hand;

	m.y[p] = hand.y[from] + dy;
	valid_bad(&m, 256, 256, want, name);
}

/* Rotate m by deg degrees about (cx, cy). */
static void
rotate(struct mask *m, double deg, double cx, double cy)
{
	synth_face_rotate_mask(m, cx, cy, deg * M_PI / 180);
}

/* Points out of order: sides swapped, eyes, lips and chin misplaced. */
static void
test_validate_order(void)
{
	struct mask	m;
	int		j;

	/* Left and right swapped: every label moved to its mirror. */
	for (j = 0; j < MASK_NPOINTS; j++) {
		m.x[mask_points[j].mirror] = hand.x[j];
		m.y[mask_points[j].mirror] = hand.y[j];
	}
	valid_bad(&m, 256, 256, "left and right swapped (the subject's left "
	    "is on the image's right): 2.13/2.14 5.3/5.4", "all left and right "
	    "labels swapped");
	m = hand;
	m.x[MASK_FP_3_5] = hand.x[MASK_FP_3_6];
	m.x[MASK_FP_3_6] = hand.x[MASK_FP_3_5];
	valid_bad(&m, 256, 256, "swapped (the subject's left is on the image's "
	    "right): 3.5/3.6", "the pupils swapped");
	m = hand;
	m.x[MASK_FP_3_7] = m.x[MASK_FP_3_11];
	m.y[MASK_FP_3_7] = m.y[MASK_FP_3_11];
	valid_bad(&m, 256, 256, "points 3.7 and 3.11 coincide",
	    "eye corners on one point");
	m = hand;
	m.x[MASK_FP_8_3] = m.x[MASK_FP_8_4] + 0.1;
	m.y[MASK_FP_8_3] = m.y[MASK_FP_8_4];
	valid_bad(&m, 256, 256, "points 8.3 and 8.4 are too close",
	    "mouth corners 0.1 pixel apart");
	m = hand;
	for (j = 0; j < MASK_NPOINTS; j++) {
		m.x[j] = 128 + (m.x[j] - 128) / 8;
		m.y[j] = 128 + (m.y[j] - 128) / 8;
	}
	valid_bad(&m, 256, 256, "pupils 3.5 and 3.6 are 2.72 pixels apart",
	    "a face of 3 pixels between the pupils");

	y_bad(MASK_FP_8_1, MASK_FP_3_5, -2, "the nose (9.1 9.2 9.3) must be "
	    "above the mouth", "the upper lip above the eyes");
	y_bad(MASK_FP_2_1, MASK_FP_8_2, -1, "the mouth (8.1 8.2 8.3 8.4) must "
	    "be above the chin (2.1): 8.2 is not above 2.1",
	    "the chin above the lip");
	y_bad(MASK_FP_11_4, MASK_FP_11_1, 2, "the top of the skull (11.4) must "
	    "be above the hairline (11.1)", "11.4 below 11.1");
	y_bad(MASK_FP_4_3, MASK_FP_3_5, 3, "the left eyebrow (4.1 4.3 4.5) "
	    "must be above the left eye (3.5 3.7 3.11): 4.3 is not above",
	    "a brow under its eye");
	m = hand;
	m.y[MASK_FP_9_3] = hand.y[MASK_FP_3_6] - 2;
	m.y[MASK_FP_9_1] = m.y[MASK_FP_9_2] = hand.y[MASK_FP_3_6] - 1;
	valid_bad(&m, 256, 256, "the eyes (3.5 3.6 3.7 3.8 3.11 3.12) must be "
	    "above the nose", "the nose above the eyes");
	m = hand;
	m.x[MASK_FP_3_6] = hand.x[MASK_FP_3_12] - 1;
	valid_bad(&m, 256, 256, "right eye out of order: 3.12 must be on the "
	    "image's left of 3.6", "a pupil outside its eye");
	m = hand;
	m.x[MASK_FP_11_1] = hand.x[MASK_FP_5_3] + 10;
	valid_bad(&m, 256, 256, "point 11.1 is beside the face",
	    "the hairline beside the head");

	/* A triangle collapsed but not out of order: 8.1 just under 9.x. */
	m = hand;
	m.y[MASK_FP_9_1] = m.y[MASK_FP_9_2] = m.y[MASK_FP_9_3] = 64;
	m.y[MASK_FP_8_1] = 64.8;
	m.x[MASK_FP_8_1] = m.x[MASK_FP_9_3] + 0.5;
	valid_bad(&m, 256, 256, "collapsed triangle 9.2 9.1 8.1",
	    "the lip on the nostril line");
}


static void
test_validate_closed_mouth(void)
{
	struct mask	m;
	char		err[512];

	/*
	 * A closed, thin-lipped mouth as a landmark detector places it
	 * (issue 13): 8.1 on the corners' line, even above it, is a mouth;
	 * 8.1 and 8.2 all but on each other is not.
	 */
	m = hand;
	m.y[MASK_FP_8_3] = m.y[MASK_FP_8_4] = 70;
	m.y[MASK_FP_8_1] = 70;
	m.y[MASK_FP_8_2] = 73;
	tap_ok(mask_validate(&m, 256, 256, err, sizeof(err)) == 0,
	    "a closed thin-lipped mouth is taken: %s", err);
	m.y[MASK_FP_8_1] = 69.5;
	m.y[MASK_FP_8_3] = m.y[MASK_FP_8_4] = 68.5;
	tap_ok(mask_validate(&m, 256, 256, err, sizeof(err)) == 0,
	    "its corners above the lips' middle too: %s", err);
	m = hand;
	m.y[MASK_FP_8_1] = 70.2;
	m.y[MASK_FP_8_2] = 71;
	valid_bad(&m, 256, 256, "collapsed triangle 8.4 8.1 8.2",
	    "the lips' middle points on each other");
}

static void
test_validate(void)
{
	static const int	sizes[][2] = {
		{ 32, 32 }, { 32, 4096 }, { 4096, 32 }, { 4096, 4096 },
		{ 640, 480 }, { 33, 97 }
	};
	struct mask		m;
	char			err[512];
	size_t			i;
	int			ok = 1;

	tap_ok(mask_validate(&hand, 256, 256, err, sizeof(err)) == 0,
	    "the hand mask is valid on its 256x256 photo");
	for (i = 0; i < sizeof(sizes) / sizeof(sizes[0]); i++) {
		mask_default(sizes[i][0], sizes[i][1], &m);
		if (mask_validate(&m, sizes[i][0], sizes[i][1], err,
		    sizeof(err)) == -1) {
			ok = 0;
			tap_diag("%dx%d: %s", sizes[i][0], sizes[i][1], err);
		}
	}
	tap_ok(ok, "the default mask is valid from 32x32 to 4096x4096");
	mask_default(640, 480, &m);
	tap_ok(fabs((m.x[MASK_FP_3_5] + m.x[MASK_FP_3_6]) / 2 - 320) < 1e-9 &&
	    m.x[MASK_FP_3_5] > m.x[MASK_FP_3_6] &&
	    m.y[MASK_FP_11_4] > 480 * 0.15 && m.y[MASK_FP_2_1] < 480 * 0.85,
	    "the default is centred, upright, the subject's left on the right");

	m = hand;
	rotate(&m, 30, 128, 128);
	tap_ok(mask_validate(&m, 256, 256, err, sizeof(err)) == 0,
	    "a head rolled by 30 degrees is valid");
	m = hand;
	rotate(&m, -60, 128, 128);
	valid_bad(&m, 256, 256, "the face is turned by",
	    "a roll of 60 degrees");
	m = hand;
	rotate(&m, 180, 128, 128);
	valid_bad(&m, 256, 256, "the eyes (3.5 3.6 3.7 3.8 3.11 3.12) must be "
	    "above the mouth", "an upside-down face");

	m = hand;
	m.x[MASK_FP_2_1] = 256.5;
	m.y[MASK_FP_11_4] = -1;
	valid_bad(&m, 256, 256, "outside the 256x256 photo: 11.4 (112, -1) "
	    "2.1 (256.5, ", "points outside the photo");
	m = hand;
	m.x[MASK_FP_3_5] = NAN;
	valid_bad(&m, 256, 256, "outside the 256x256 photo: 3.5", "NaN");
	m = hand;
	m.y[MASK_FP_11_4] = 0;
	m.y[MASK_FP_2_1] = 256;
	tap_ok(mask_validate(&m, 256, 256, err, sizeof(err)) == 0,
	    "the photo's edges (y 0 and 256) are inside");

	test_validate_order();
	test_validate_closed_mouth();
}

/* Mean and largest distance of a to b, in pupil distances of b. */
static void
distance(const struct mask *a, const struct mask *b, double *mean,
    double *max, double *pupils)
{
	double	s, d;
	int	i;

	s = hypot(b->x[MASK_FP_3_5] - b->x[MASK_FP_3_6],
	    b->y[MASK_FP_3_5] - b->y[MASK_FP_3_6]);
	*mean = *max = 0;
	for (i = 0; i < MASK_NPOINTS; i++) {
		d = hypot(a->x[i] - b->x[i], a->y[i] - b->y[i]) / s;
		*mean += d / MASK_NPOINTS;
		*max = d > *max ? d : *max;
	}
	*pupils = (hypot(a->x[MASK_FP_3_5] - b->x[MASK_FP_3_5],
	    a->y[MASK_FP_3_5] - b->y[MASK_FP_3_5]) +
	    hypot(a->x[MASK_FP_3_6] - b->x[MASK_FP_3_6],
	    a->y[MASK_FP_3_6] - b->y[MASK_FP_3_6])) / 2 / s;
}

static void
test_detect(void)
{
	struct image	 im, flat;
	struct mask	 m, d, h2;
	char		*buf, err[256];
	size_t		 len;
	double		 mean, max, pupils;
	int		 i, r;

	buf = slurp("astronaut-256.jpg", &len);
	photo_decode(buf, len, &im, NULL, err, sizeof(err));
	free(buf);
	r = mask_detect(&im, &m);
	distance(&m, &hand, &mean, &max, &pupils);
	tap_ok(r == 1 && mean < 0.12 && pupils < 0.06 &&
	    mask_validate(&m, 256, 256, err, sizeof(err)) == 0,
	    "detects the astronaut: mean %.3f, max %.3f, pupils %.3f pupil "
	    "distances from the hand mask", mean, max, pupils);
	mask_default(256, 256, &d);
	distance(&d, &hand, &mean, &max, &pupils);
	tap_diag("the default mask is %.3f pupil distances off (max %.3f)",
	    mean, max);
	image_free(&im);

	buf = slurp("astronaut-192-exif6.jpg", &len);
	photo_decode(buf, len, &im, NULL, err, sizeof(err));
	free(buf);
	for (i = 0; i < MASK_NPOINTS; i++) {
		h2.x[i] = hand.x[i] * 0.75;
		h2.y[i] = hand.y[i] * 0.75;
	}
	r = mask_detect(&im, &m);
	distance(&m, &h2, &mean, &max, &pupils);
	tap_ok(r == 1 && mean < 0.15 && pupils < 0.08,
	    "detects the phone portrait (EXIF 6): mean %.3f, pupils %.3f",
	    mean, pupils);
	image_free(&im);

	image_alloc(&flat, 64, 48, 3);
	memset(flat.px, 128, flat.stride * 48);
	mask_default(64, 48, &d);
	r = mask_detect(&flat, &m);
	tap_ok(r == 0 && memcmp(&m, &d, sizeof(m)) == 0,
	    "a blank photo gets the default mask");
	image_free(&flat);
	/*
	 * Three skin-coloured blobs, largest first in scan order: the third
	 * once left its face box uninitialised (found by fuzz_photo).
	 */
	image_alloc(&flat, 128, 96, 3);
	memset(flat.px, 128, flat.stride * 96);
	for (i = 0; i < 3; i++) {
		int	x, y, side = 30 - 8 * i;

		for (y = 4 + 32 * i; y < 4 + 32 * i + side; y++)
			for (x = 8 + 40 * i; x < 8 + 40 * i + side; x++)
				memcpy(flat.px + (size_t)y * flat.stride +
				    (size_t)x * 3, "\xe0\xb8\xa0", 3);
	}
	r = mask_detect(&flat, &m);
	tap_ok(r >= 0 && mask_validate(&m, 128, 96, err, sizeof(err)) == 0,
	    "three skin blobs of falling size give a valid mask");
	image_free(&flat);
	image_alloc(&flat, 32, 32, 1);
	tap_ok(mask_detect(&flat, &m) == 0 &&
	    mask_validate(&m, 32, 32, err, sizeof(err)) == 0,
	    "a grey-channel image gets the default mask");
	image_free(&flat);
}

/* The example in livemail-mask(5) parses and passes the checks. */
static void
test_manual(void)
{
	struct mask	 m;
	char		 path[1024], err[512], *buf, *a, *b;
	FILE		*fp;
	long		 n;

	snprintf(path, sizeof(path), "%s/man/livemail-mask.5",
	    getenv("top_srcdir") ? getenv("top_srcdir") : ".");
	if ((fp = fopen(path, "rb")) == NULL) {
		tap_ok(0, "the manual's example mask: cannot open %s", path);
		return;
	}
	fseek(fp, 0, SEEK_END);
	n = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	buf = calloc(1, (size_t)n + 1);
	n = (long)fread(buf, 1, (size_t)n, fp);
	fclose(fp);
	a = strstr(buf, ".Sh EXAMPLES");
	a = a != NULL ? strstr(a, ".Bd -literal -offset indent\n") : NULL;
	b = a != NULL ? strstr(a, ".Ed\n") : NULL;
	if (a == NULL || b == NULL) {
		tap_ok(0, "the manual's example mask: not found");
		free(buf);
		return;
	}
	a += strlen(".Bd -literal -offset indent\n");
	tap_ok(mask_parse(a, (size_t)(b - a), &m, err, sizeof(err)) == 0 &&
	    mask_validate(&m, 256, 256, err, sizeof(err)) == 0 &&
	    memcmp(&m, &hand, sizeof(m)) == 0,
	    "the example in livemail-mask(5) is the hand mask and valid");
	free(buf);
}

int
main(void)
{
	av_log_set_level(AV_LOG_QUIET);
	/* The skin-colour fallback (t_mask_landmark tests the landmarks). */
	(void)mask_landmark_model("");
	test_table();
	test_parse();
	test_validate();
	test_detect();
	test_manual();
	return tap_done();
}
