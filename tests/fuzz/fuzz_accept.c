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

/* Fuzz target: the request-header parsers of core/web/negotiate.c. */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "negotiate.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct negotiate_accept	 a;
	struct negotiate_result	 r;
	uint64_t		 first, last;
	char			*s;
	int			 t;

	negotiate_accept(data, size, &a);
	for (t = 0; t < NEGOTIATE_T_MAX; t++)
		if (a.q[t] < 0 || a.q[t] > 1000)
			abort();
	if (negotiate_range(data, size, 1000, &first, &last) ==
	    NEGOTIATE_RANGE_OK && (first > last || last >= 1000))
		abort();
	negotiate_range(data, size, 0, &first, &last);
	negotiate_etag_match(data, size, "abc");
	/* The string forms stop at a NUL, as headers do. */
	if ((s = malloc(size + 1)) == NULL)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	negotiate_markup(s, s, s, NEGOTIATE_HTML, &r);
	if (r.markup == NEGOTIATE_NONE || r.ctype == NULL)
		abort();
	negotiate_uaprof(s, NULL);
	free(s);
	return 0;
}
