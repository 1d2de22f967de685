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
 * Fuzz target: core/base/multipart.c. The input is a Content-Type line, LF,
 * then the body; a fixed boundary is tried as well, so that bodies in
 * the corpus reach the part parser even when the first line is broken.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "multipart.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static void
fuzz_check(const uint8_t *body, size_t len, const char *boundary)
{
	static const struct multipart_limits	lim = {
		.body = 1 << 20, .file = 4096, .field = 256, .parts = 8
	};
	struct multipart	mp;
	char			err[256];
	size_t			i;
	int			rv;

	rv = multipart_parse(body, len, boundary, &lim, &mp, err, sizeof(err));
	if (rv != MULTIPART_OK) {
		if (rv != MULTIPART_ERR_SYNTAX && rv != MULTIPART_ERR_LIMIT)
			abort();
		return;
	}
	if (mp.nparts > lim.parts)
		abort();
	for (i = 0; i < mp.nparts; i++) {
		/* Every part lies inside the body, within its limit. */
		if (mp.part[i].data < body || mp.part[i].len > len ||
		    mp.part[i].data + mp.part[i].len > body + len ||
		    mp.part[i].len > (mp.part[i].is_file ? lim.file :
		    lim.field) || mp.part[i].name[0] == '\0' ||
		    multipart_get(&mp, mp.part[i].name) != &mp.part[i])
			abort();
	}
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const uint8_t	*nl;
	char		*ctype, boundary[MULTIPART_BOUNDARY_MAX + 1];
	char		 err[256];
	size_t		 n;

	if ((nl = memchr(data, '\n', size)) == NULL)
		n = size;
	else
		n = (size_t)(nl - data);
	if ((ctype = malloc(n + 1)) == NULL)
		return 0;
	memcpy(ctype, data, n);
	ctype[n] = '\0';
	if (nl != NULL)
		n++;
	if (multipart_boundary(ctype, boundary, sizeof(boundary), err,
	    sizeof(err)) == 0) {
		fuzz_valid = 1;
		if (boundary[0] == '\0' || strlen(boundary) >
		    MULTIPART_BOUNDARY_MAX)
			abort();
		fuzz_check(data + n, size - n, boundary);
	}
	free(ctype);
	fuzz_check(data + n, size - n, "XyZ");
	return 0;
}
