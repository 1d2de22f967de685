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
 * The framing of an HTTP request as evhttp parsed it, checked before
 * its body is believed: RFC 9112 §6.3 lets a recipient take a request
 * with two Content-Length values, or with both Content-Length and
 * Transfer-Encoding, only as an attack (request smuggling). wapd and
 * the gateway both answer such a request 400 and close.
 */

#ifndef LM_HDRCHECK_H
#define LM_HDRCHECK_H

#include <stddef.h>

struct evkeyvalq;

/*
 * 0 when the request's headers frame its body in one way only: at most
 * one Content-Length, of digits only; at most one Transfer-Encoding,
 * "chunked" and nothing else; never both. -1 with the reason in err.
 */
int	hdrcheck_framing(const struct evkeyvalq *, char *err, size_t errlen);

#endif
