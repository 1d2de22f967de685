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
 * Fuzz the phone editor's nudge (wapd/phonecreate.c) as a GET's p, dx
 * and dy give it (three NUL-separated strings): a nudge taken names a
 * point and stays within the large step, and moves a mask only onto
 * its photo.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mask.h"
#include "phonecreate.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct phonecreate_nudge	 n;
	struct mask			 m;
	char				 s[3][64], err[128];
	size_t				 at = 0, i, k;

	for (k = 0; k < 3; k++) {
		for (i = 0; at < size && data[at] != 0 && i < sizeof(s[k]) - 1;
		    at++)
			s[k][i++] = (char)data[at];
		s[k][i] = '\0';
		at++;
	}
	if (phonecreate_nudge_parse(s[0], s[1], s[2], 7, &n, err,
	    sizeof(err)) == -1) {
		if (err[0] == '\0')
			abort();
		return 0;
	}
	fuzz_valid = 1;
	if (n.point < 0 || n.point >= MASK_NPOINTS || n.dx < -7 || n.dx > 7 ||
	    n.dy < -7 || n.dy > 7 || (n.dx == 0 && n.dy == 0))
		abort();
	mask_default(40, 50, &m);
	phonecreate_move(&m, 40, 50, &n);
	if (m.x[n.point] < 0 || m.x[n.point] > 39 || m.y[n.point] < 0 ||
	    m.y[n.point] > 49)
		abort();
	return 0;
}
