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
 * An HTTP client request on evhttp: a connection per request (these are
 * rare next to the SMS), a timeout, a cap on the answer, and a
 * completion that runs once. The connection is freed from a deferred
 * callback: evhttp must not lose it inside its own callback.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/buffer.h>
#include <event2/event.h>
#include <event2/http.h>

#include <sodium.h>

#include "httpc.h"

struct httpc {
	struct event_base		*base;
	struct evhttp_connection	*conn;
	struct evhttp_request		*req;
	struct event			*ev_free;
	httpc_done_fn			 done;
	void				*arg;
	enum evhttp_request_error	 error;
	int				 failed;
	int				 finished;
};

static void
httpc_free_cb(evutil_socket_t fd, short ev, void *arg)
{
	struct httpc	*h = arg;

	(void)fd;
	(void)ev;
	if (h->conn != NULL)
		evhttp_connection_free(h->conn);
	event_free(h->ev_free);
	free(h);
}

static void
httpc_release(struct httpc *h)
{
	h->finished = 1;
	event_active(h->ev_free, EV_TIMEOUT, 0);
}

static const char *
httpc_error_name(enum evhttp_request_error e)
{
	switch (e) {
	case EVREQ_HTTP_TIMEOUT:
		return "timed out";
	case EVREQ_HTTP_EOF:
		return "connection closed before an answer";
	case EVREQ_HTTP_INVALID_HEADER:
		return "bad answer headers";
	case EVREQ_HTTP_BUFFER_ERROR:
		return "connection refused or reset";
	case EVREQ_HTTP_DATA_TOO_LONG:
		return "answer too large";
	default:
		return "request cancelled";
	}
}

static void
httpc_error_cb(enum evhttp_request_error e, void *arg)
{
	struct httpc	*h = arg;

	h->failed = 1;
	h->error = e;
}

static void
httpc_done_cb(struct evhttp_request *req, void *arg)
{
	struct httpc	*h = arg;
	struct evbuffer	*in;
	const char	*body = "";
	size_t		 len = 0;
	int		 status;

	h->req = NULL;		/* evhttp frees it after this returns */
	if (h->finished)
		return;
	status = req != NULL ? evhttp_request_get_response_code(req) : 0;
	if (status == 0 || h->failed) {
		h->done(h->arg, 0, "", 0, h->failed ?
		    httpc_error_name(h->error) :
		    "no answer (connection refused or closed)");
		httpc_release(h);
		return;
	}
	in = evhttp_request_get_input_buffer(req);
	if ((len = evbuffer_get_length(in)) > 0) {
		/* NUL-terminate for callers that read it as text. */
		evbuffer_add(in, "", 1);
		body = (const char *)evbuffer_pullup(in, -1);
		if (body == NULL) {
			body = "";
			len = 0;
		}
	}
	h->done(h->arg, status, body, len, NULL);
	httpc_release(h);
}

struct httpc *
httpc_request(struct event_base *base, const struct httpc_req *r,
    httpc_done_fn done, void *arg, char *err, size_t errlen)
{
	struct httpc		*h;
	struct evkeyvalq	*hdr;
	enum evhttp_cmd_type	 cmd;
	char			 hostport[300], basic[256];
	size_t			 i;

	if (strcmp(r->method, "GET") == 0)
		cmd = EVHTTP_REQ_GET;
	else if (strcmp(r->method, "POST") == 0)
		cmd = EVHTTP_REQ_POST;
	else {
		snprintf(err, errlen, "method %s not supported", r->method);
		return NULL;
	}
	if ((h = calloc(1, sizeof(*h))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	h->base = base;
	h->done = done;
	h->arg = arg;
	if ((h->ev_free = event_new(base, -1, 0, httpc_free_cb, h)) == NULL ||
	    (h->conn = evhttp_connection_base_new(base, NULL, r->host,
	    (ev_uint16_t)r->port)) == NULL ||
	    (h->req = evhttp_request_new(httpc_done_cb, h)) == NULL) {
		snprintf(err, errlen, "cannot start a request to %s:%d",
		    r->host, r->port);
		goto fail;
	}
	evhttp_connection_set_timeout(h->conn, r->timeout > 0 ? r->timeout :
	    30);
	evhttp_connection_set_retries(h->conn, 0);
	evhttp_connection_set_max_body_size(h->conn, HTTPC_BODY_MAX);
	evhttp_connection_set_max_headers_size(h->conn, 16 * 1024);
	evhttp_request_set_error_cb(h->req, httpc_error_cb);

	hdr = evhttp_request_get_output_headers(h->req);
	snprintf(hostport, sizeof(hostport), strchr(r->host, ':') ?
	    "[%s]:%d" : "%s:%d", r->host, r->port);
	evhttp_add_header(hdr, "Host", hostport);
	evhttp_add_header(hdr, "User-Agent", "livemail-gateway");
	evhttp_add_header(hdr, "Connection", "close");
	if (r->auth != NULL && *r->auth != '\0') {
		memcpy(basic, "Basic ", 6);
		if (strlen(r->auth) > 160) {
			snprintf(err, errlen, "credentials too long");
			goto fail;
		}
		sodium_bin2base64(basic + 6, sizeof(basic) - 6,
		    (const unsigned char *)r->auth, strlen(r->auth),
		    sodium_base64_VARIANT_ORIGINAL);
		evhttp_add_header(hdr, "Authorization", basic);
	}
	for (i = 0; r->headers != NULL && r->headers[i] != NULL &&
	    r->headers[i + 1] != NULL; i += 2)
		evhttp_add_header(hdr, r->headers[i], r->headers[i + 1]);
	if (cmd == EVHTTP_REQ_POST) {
		if (r->content_type != NULL)
			evhttp_add_header(hdr, "Content-Type",
			    r->content_type);
		if (r->len > 0 && evbuffer_add(evhttp_request_get_output_buffer(
		    h->req), r->body, r->len) == -1) {
			snprintf(err, errlen, "out of memory");
			goto fail;
		}
	}
	if (evhttp_make_request(h->conn, h->req, cmd, r->path) == -1) {
		/* evhttp has freed the request. */
		h->req = NULL;
		snprintf(err, errlen, "cannot send a request to %s:%d",
		    r->host, r->port);
		goto fail;
	}
	return h;
fail:
	if (h->req != NULL)
		evhttp_request_free(h->req);
	if (h->conn != NULL)
		evhttp_connection_free(h->conn);
	if (h->ev_free != NULL)
		event_free(h->ev_free);
	free(h);
	return NULL;
}

void
httpc_cancel(struct httpc *h)
{
	if (h == NULL || h->finished)
		return;
	/* Freeing the connection (deferred) cancels the request. */
	h->finished = 1;
	httpc_release(h);
}
