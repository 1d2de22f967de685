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
 * Fuzz target: core/base/url.c on fuzzed strings. An accepted URL has
 * bounded, consistent parts (a host without [] / @, a port of -1 to
 * 65535, a path that is empty or starts with /); a refusal always says
 * why and names a part.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "url.h"

int	fuzz_valid;	/* the parser took the input (standalone.c counts) */
int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct url	 u;
	char		*s, err[256];

	if (size > 8192 || (s = malloc(size + 1)) == NULL)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	err[0] = '\0';
	if (url_parse(s, &u, err, sizeof(err)) == 0) {
		fuzz_valid = 1;
		if (u.scheme[0] == '\0' || strpbrk(u.host, "[]@/?#") != NULL ||
		    u.port < -1 || u.port > 65535 ||
		    (u.path[0] != '\0' && u.path[0] != '/') ||
		    strchr(u.query, '#') != NULL ||
		    (!u.has_query && u.query[0] != '\0') ||
		    (!u.has_userinfo && u.userinfo[0] != '\0') ||
		    strlen(u.path) >= sizeof(u.path))
			abort();
	} else if (err[0] == '\0' || u.bad > URL_BAD_PATH)
		abort();	/* a refusal always says why, and where */
	free(s);
	return 0;
}
