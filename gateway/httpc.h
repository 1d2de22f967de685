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
 * One HTTP/1.1 request on libevent's evhttp client, for the gateway's
 * outbound HTTP: Kannel's sendsms, an MMSC's MM7 or MM1 interface.
 */

#ifndef LM_HTTPC_H
#define LM_HTTPC_H

#include <stddef.h>

#define HTTPC_BODY_MAX		(1024 * 1024)	/* of an answer */

struct event_base;

/*
 * The outcome: status is the HTTP status, or 0 when no answer came (why
 * says what happened: refused, timed out, too large ...); body is the
 * answer, valid during the call.
 */
typedef void	(*httpc_done_fn)(void *arg, int status, const char *body,
		    size_t len, const char *why);

struct httpc_req {
	const char	*host;
	int		 port;
	const char	*method;	/* "GET" or "POST" */
	const char	*path;		/* with the query */
	const char	*content_type;	/* POST: its type */
	const char	*auth;		/* "user:pass" for Basic, or NULL */
	const char	*const *headers; /* name, value, ..., NULL; or NULL */
	const void	*body;
	size_t		 len;
	int		 timeout;	/* seconds */
};

struct httpc;

/*
 * Send r (copied); done is called exactly once, from the event loop,
 * unless httpc_cancel() comes first. NULL with err when it cannot even
 * start.
 */
struct httpc	*httpc_request(struct event_base *, const struct httpc_req *r,
		    httpc_done_fn done, void *arg, char *err, size_t errlen);

/* Give up: no callback; the connection is closed. */
void	httpc_cancel(struct httpc *);

#endif
