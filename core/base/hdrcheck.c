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


/* The framing of an HTTP request (core/base/hdrcheck.h). No I/O. */

#include <sys/queue.h>

#include <stddef.h>
#include <string.h>
#include <strings.h>

#include <event2/keyvalq_struct.h>

#include "err.h"
#include "hdrcheck.h"

#define HDRCHECK_LEN_DIGITS	18	/* no overflow of a 64-bit size */

int
hdrcheck_framing(const struct evkeyvalq *h, char *err, size_t errlen)
{
	const struct evkeyval	*kv;
	const char		*v;
	int			 ncl = 0, nte = 0;
	size_t			 n;

	TAILQ_FOREACH(kv, h, next) {
		if (strcasecmp(kv->key, "Content-Length") == 0) {
			if (++ncl > 1)
				return err_set(err, errlen,
				    "more than one Content-Length");
			v = kv->value;
			n = strspn(v, "0123456789");
			if (n == 0 || v[n] != '\0' ||
			    n > HDRCHECK_LEN_DIGITS)
				return err_set(err, errlen,
				    "Content-Length is not a number");
		} else if (strcasecmp(kv->key, "Transfer-Encoding") == 0) {
			if (++nte > 1)
				return err_set(err, errlen,
				    "more than one Transfer-Encoding");
			/* evhttp knows chunked only: the rest misframes. */
			if (strcasecmp(kv->value, "chunked") != 0)
				return err_set(err, errlen,
				    "Transfer-Encoding other than chunked");
		}
	}
	if (ncl > 0 && nte > 0)
		return err_set(err, errlen,
		    "both Content-Length and Transfer-Encoding");
	return 0;
}
