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

/* Unit tests of core/pipeline/pipeline.c: output kinds by extension, and the
 * framing of the head (aspect kept, inside the photo, head in view). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pipeline.h"
#include "tap.h"

/* rect has w:h to within a pixel of the longer side, lies in the photo. */
static int
rect_ok(const int r[4], int pw, int ph, int w, int h)
{
	double	err = fabs((double)r[2] * h - (double)r[3] * w) /
	    (w > h ? h : w);

	return r[0] >= 0 && r[1] >= 0 && r[2] >= 1 && r[3] >= 1 &&
	    r[0] + r[2] <= pw && r[1] + r[3] <= ph && err <= 1.0;
}

static int
contains(const int r[4], const double b[4])
{
	return r[0] <= b[0] && r[1] <= b[1] && r[0] + r[2] >= b[2] &&
	    r[1] + r[3] >= b[3];
}

int
main(void)
{
	/* The head of tests/data/photo/astronaut-256 as adapted. */
	static const double	astro[4] = { 84, 12, 139.5, 89.2 };
	static const double	empty[4] = { 10, 10, 10, 40 };
	static const double	big[4] = { 0, 0, 176, 144 };
	static const double	edge[4] = { 380, 20, 400, 60 };
	static const double	tall[4] = { 40, 20, 80, 700 };
	static const struct {
		int	w, h;
	} sizes[] = { { 176, 144 }, { 128, 96 }, { 352, 288 },
	    { 320, 180 }, { 144, 176 }, { 16, 4096 } };
	int	r[4], rv;
	size_t	i;

	tap_ok(pipeline_kind_of("a/b.GIF") == PIPELINE_GIF,
	    "kind by extension, any case");
	tap_ok(pipeline_kind_of("x.3gp") == PIPELINE_3GP &&
	    pipeline_kind_of("x.mp4") == PIPELINE_MP4 &&
	    pipeline_kind_of("x.wav") == PIPELINE_WAV &&
	    pipeline_kind_of("x.fap") == PIPELINE_FAP &&
	    pipeline_kind_of("x.png") == PIPELINE_PNG &&
	    pipeline_kind_of("x.wbmp") == PIPELINE_WBMP, "every kind");
	tap_ok(pipeline_kind_of("x.doc") == -1 &&
	    pipeline_kind_of("gif") == -1 &&
	    pipeline_kind_of("a.gif/b") == -1, "no kind without extension");

	rv = pipeline_frame_rect(256, 256, astro, 176, 144, r);
	tap_ok(rv == 1, "a half-length portrait is cropped for 176x144");
	tap_ok(rect_ok(r, 256, 256, 176, 144),
	    "the crop has the output's aspect and lies in the photo "
	    "(%d,%d %dx%d)", r[0], r[1], r[2], r[3]);
	tap_ok(contains(r, astro), "the whole head is in view");
	tap_ok(fabs((astro[3] - astro[1]) / r[3] - 2.0 / 3) < 0.02,
	    "the head is two thirds of the frame's height (%.3f)",
	    (astro[3] - astro[1]) / r[3]);
	tap_ok(fabs(r[0] + r[2] / 2.0 - (astro[0] + astro[2]) / 2) <= 1,
	    "centred across the head");

	for (i = 0; i < sizeof(sizes) / sizeof(sizes[0]); i++) {
		rv = pipeline_frame_rect(256, 256, astro, sizes[i].w,
		    sizes[i].h, r);
		tap_ok(rv >= 0 && rect_ok(r, 256, 256, sizes[i].w,
		    sizes[i].h), "%dx%d: aspect kept, inside the photo "
		    "(%d,%d %dx%d)", sizes[i].w, sizes[i].h, r[0], r[1],
		    r[2], r[3]);
	}

	rv = pipeline_frame_rect(176, 144, big, 176, 144, r);
	tap_ok(rv == 0 && r[0] == 0 && r[1] == 0 && r[2] == 176 &&
	    r[3] == 144, "a head filling a photo of the output's aspect: "
	    "the whole photo");
	rv = pipeline_frame_rect(400, 300, edge, 176, 144, r);
	tap_ok(rv == 1 && rect_ok(r, 400, 300, 176, 144) && contains(r, edge),
	    "a head at the photo's edge: the crop slides inside");
	rv = pipeline_frame_rect(200, 720, tall, 176, 144, r);
	tap_ok(rv == 1 && rect_ok(r, 200, 720, 176, 144) && r[2] == 200,
	    "a head taller than the photo allows: the widest crop there is");
	tap_ok(pipeline_frame_rect(256, 256, empty, 176, 144, r) == -1,
	    "an empty head box is refused");
	tap_ok(pipeline_frame_rect(256, 256, astro, 0, 144, r) == -1 &&
	    pipeline_frame_rect(0, 256, astro, 176, 144, r) == -1,
	    "an empty size is refused");
	return tap_done();
}
