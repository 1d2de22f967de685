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

/* Fuzz target: the WBMP type 0 reader, and the writer on what it read. */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "wbmp.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct image	 im, back;
	uint8_t		*out;
	size_t		 len;
	char		 err[256];

	if (wbmp_parse(data, size, &im, err, sizeof(err)) == -1)
		return 0;
	fuzz_valid = 1;
	/* Black and white re-encode to the same bits without dithering. */
	if (wbmp_encode(&im, WBMP_F_THRESHOLD, &out, &len, err,
	    sizeof(err)) == 0) {
		if (wbmp_parse(out, len, &back, err, sizeof(err)) != 0 ||
		    back.w != im.w || back.h != im.h ||
		    memcmp(back.px, im.px, (size_t)im.w * (size_t)im.h) != 0)
			abort();
		image_free(&back);
		free(out);
	}
	image_free(&im);
	return 0;
}
