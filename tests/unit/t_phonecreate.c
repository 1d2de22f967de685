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

/* The phone editor's nudges and its drawing (wapd/phonecreate.c). */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "image.h"
#include "mask.h"
#include "phonecreate.h"
#include "tap.h"

static void
t_parse(void)
{
	static const struct {
		const char	*p, *dx, *dy, *want, *name;
	} bad[] = {
		{ NULL, "1", "0", "no point", "no point" },
		{ "", "1", "0", "no point", "an empty point" },
		{ "9.99", "1", "0", "unknown point 9.99", "an unknown point" },
		{ "2.1.1", "1", "0", "unknown point", "a point with a tail" },
		{ "2.1xxxxxxxxx", "1", "0", "unknown point",
		    "a long point name" },
		{ "2.1", "6", "0", "step out of range", "dx over the large step" },
		{ "2.1", "0", "-6", "step out of range", "dy under it" },
		{ "2.1", "0", "0", "step out of range (zero)", "no move" },
		{ "2.1", "1e3", "0", "whole number", "a float" },
		{ "2.1", "", "0", "whole number", "an empty step" },
		{ "2.1", "-", "0", "whole number", "a lone minus" },
		{ "2.1", "123456", "0", "whole number", "six digits" },
		{ "2.1", " 1", "0", "whole number", "a blank" },
	};
	struct phonecreate_nudge	n;
	char				err[128];
	size_t				i;
	int				rv;

	rv = phonecreate_nudge_parse("3.5", "-5", NULL, 5, &n, err,
	    sizeof(err));
	tap_ok(rv == 0 && n.point == MASK_FP_3_5 && n.dx == -5 && n.dy == 0,
	    "3.5 left by the large step, dy absent");
	rv = phonecreate_nudge_parse("2.1", "0", "1", 5, &n, err, sizeof(err));
	tap_ok(rv == 0 && n.point == MASK_FP_2_1 && n.dy == 1,
	    "2.1 down by one");
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		rv = phonecreate_nudge_parse(bad[i].p, bad[i].dx, bad[i].dy, 5,
		    &n, err, sizeof(err));
		tap_refuses(n.point == -1 || rv == -1, rv, err, bad[i].want,
		    bad[i].name);
	}
}

static void
t_move_draw(void)
{
	struct phonecreate_nudge	n = { MASK_FP_2_1, -5, 5 };
	struct image			im;
	struct mask			m;
	const uint8_t			*px;
	int				crop[4] = { 10, 20, 40, 40 };
	int				i, red = 0, drawn = 0;

	mask_default(60, 80, &m);
	m.x[MASK_FP_2_1] = 2;
	m.y[MASK_FP_2_1] = 77;
	phonecreate_move(&m, 60, 80, &n);
	tap_ok(m.x[MASK_FP_2_1] == 0 && m.y[MASK_FP_2_1] == 79,
	    "a nudge stops at the photo's edge");
	memset(&im, 0, sizeof(im));
	if (image_alloc(&im, 20, 20, 3) == -1) {
		tap_ok(0, "out of memory");
		return;
	}
	memset(im.px, 128, im.stride * 20);
	m.x[MASK_FP_3_5] = 30;	/* the view's middle: (10, 10) */
	m.y[MASK_FP_3_5] = 40;
	phonecreate_draw(&im, &m, crop, MASK_FP_3_5);
	px = im.px + 10 * im.stride + 10 * 3;
	tap_ok(px[0] == 255 && px[1] == 0 && px[2] == 40,
	    "the point picked is red where the crop puts it");
	for (i = 0; i < 20 * 20; i++) {
		px = im.px + (size_t)(i / 20) * im.stride + (size_t)(i % 20) * 3;
		red += px[0] == 255 && px[1] == 0;
		drawn += px[0] != 128;
	}
	tap_ok(red >= 11 && red <= 25, "as a cross (%d red pixels)", red);
	tap_ok(drawn > red, "the other points drawn too");
	image_free(&im);
}

int
main(void)
{
	t_parse();
	t_move_draw();
	return tap_done();
}
