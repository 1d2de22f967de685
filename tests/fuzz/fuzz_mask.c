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
 * Fuzz target: the mask parser and checks (core/face/mask.c). A mask that
 * parses must survive mask_validate() and come back unchanged from its
 * canonical text (to the 0.01 pixel the writer keeps).
 */

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "mask.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct mask	m, m2;
	char		err[512], out[MASK_FORMAT_MAX];
	int		i, n;

	if (mask_parse((const char *)data, size, &m, err, sizeof(err)) != 0)
		return 0;
	fuzz_valid = 1;
	mask_validate(&m, 640, 480, err, sizeof(err));
	if ((n = mask_format(&m, out, sizeof(out))) == -1)
		return 0;	/* coordinates beyond any photo */
	if (mask_parse(out, (size_t)n, &m2, err, sizeof(err)) != 0)
		__builtin_trap();
	for (i = 0; i < MASK_NPOINTS; i++)
		if (fabs(m.x[i] - m2.x[i]) > 0.006 ||
		    fabs(m.y[i] - m2.y[i]) > 0.006)
			__builtin_trap();
	return 0;
}
