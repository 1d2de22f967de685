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
 * mkstill DIR W H: write test stills of W x H pixels for the ImageMagick
 * check: DIR/still-{gray,graya,rgb,rgba}.png and DIR/still.wbmp (a
 * left-to-right ramp, so its mean is about one half).
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "png.h"
#include "wbmp.h"
#include "testfile.h"

int
main(int argc, char *argv[])
{
	static const char	*names[5] = {
		NULL, "still-gray.png", "still-graya.png", "still-rgb.png",
		"still-rgba.png"
	};
	struct image		 im;
	uint8_t			*out;
	size_t			 len;
	char			 err[256];
	int			 w, h, ch, x, y, k;

	if (argc != 4 || (w = atoi(argv[2])) <= 0 ||
	    (h = atoi(argv[3])) <= 0) {
		fprintf(stderr, "usage: mkstill DIR W H\n");
		return 2;
	}
	for (ch = 1; ch <= 4; ch++) {
		if (image_alloc(&im, w, h, ch) == -1) {
			fprintf(stderr, "mkstill: bad size\n");
			return 2;
		}
		for (y = 0; y < h; y++)
			for (x = 0; x < w; x++)
				for (k = 0; k < ch; k++)
					im.px[(size_t)y * im.stride +
					    (size_t)(x * ch + k)] = (k == 3 ||
					    (ch == 2 && k == 1)) ? 255 :
					    (uint8_t)(255 * x / (w > 1 ?
					    w - 1 : 1));
		if (png_encode(&im, &out, &len, err, sizeof(err)) == -1) {
			fprintf(stderr, "mkstill: %s\n", err);
			return 1;
		}
		if (testfile_write(argv[1], names[ch], out, len) == -1)
			return 1;
		free(out);
		if (ch == 3) {
			if (wbmp_encode(&im, 0, &out, &len, err,
			    sizeof(err)) == -1) {
				fprintf(stderr, "mkstill: %s\n", err);
				return 1;
			}
			if (testfile_write(argv[1], "still.wbmp", out, len) == -1)
				return 1;
			free(out);
		}
		image_free(&im);
	}
	return 0;
}
