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
 * The router of livemail-wapd (route.h): match a request's path and
 * method against the handlers' tables, make the checks the route asks
 * for, and call its handler.
 */

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "auth.h"
#include "http.h"
#include "log.h"
#include "negotiate.h"
#include "page.h"
#include "reply.h"
#include "route.h"

int
route_match(const struct route *r, const char *path, char *arg, char *ext)
{
	size_t		 plen = strlen(r->prefix), n;
	const char	*p, *rest;

	arg[0] = ext[0] = '\0';
	if (r->arg == ROUTE_ARG_NONE)
		return strcmp(path, r->prefix) == 0;
	if (strncmp(path, r->prefix, plen) != 0)
		return 0;
	p = path + plen;
	n = strcspn(p, "/.");
	if (n == 0 || n >= ROUTE_ARG_MAX)
		return 0;
	memcpy(arg, p, n);
	arg[n] = '\0';
	rest = p + n;
	if (r->arg == ROUTE_ARG_ID) {
		if (n > 18 || strspn(arg, "0123456789") != n)
			return 0;
	} else if (r->arg == ROUTE_ARG_HEX) {
		if (strspn(arg, "0123456789abcdef") != n)
			return 0;
	} else if (!page_token_ok(arg))
		return 0;
	if (r->suffix != NULL)
		return strcmp(rest, r->suffix) == 0;
	if (rest[0] != '.' || (n = strlen(rest + 1)) == 0 ||
	    n >= ROUTE_EXT_MAX ||
	    strspn(rest + 1, "abcdefghijklmnopqrstuvwxyz0123456789") != n)
		return 0;
	memcpy(ext, rest + 1, n + 1);
	return 1;
}

/*
 * CSRF: a signed-in form carries the session's token; an anonymous web
 * form the token of its cookie. WAP browsers without cookies have no
 * anonymous token to carry (their sessions are in the URL, which a
 * foreign page cannot know).
 */
int
route_csrf_ok(struct wreq *wr, const char *t, int need_session)
{
	if (wr->signed_in)
		return t != NULL && auth_streq(t, wr->ses.csrf);
	if (need_session)
		return 0;
	if (wr->pre[0] != '\0')
		return t != NULL && auth_streq(t, wr->pre);
	return wr->neg.markup != NEGOTIATE_HTML;
}

void
route_csrf_refuse(struct wreq *wr)
{
	char	q[2 * WREQ_PATH_MAX + 3];

	log_info("%" PRIu64 " wapd csrf-refused path=%s addr=%s", wr->id,
	    log_quote(q, sizeof(q), wr->path), wr->addr);
	reply_notice(wr, 403, "This form has expired; please try again.");
}

/* The checks of r's flags; 0 after replying. */
static int
route_check(struct wreq *wr, const struct route *r)
{
	const char	*why;
	int		 status;

	if ((r->flags & ROUTE_SESSION) && !wr->signed_in) {
		reply_notice(wr, 403, "Sign in first.");
		return 0;
	}
	if ((r->flags & ROUTE_FORM) && (status = http_form(wr, &why)) != 0) {
		if (status == 500)
			reply_fail(wr, why);
		else
			reply_notice(wr, status, why);
		return 0;
	}
	if ((r->flags & ROUTE_CSRF_SESSION) == ROUTE_CSRF_SESSION &&
	    !wr->signed_in) {
		reply_notice(wr, 403, "Sign in first.");
		return 0;
	}
	if ((r->flags & ROUTE_CSRF) && !route_csrf_ok(wr, http_param(wr,
	    "csrf"), (r->flags & ROUTE_CSRF_SESSION) == ROUTE_CSRF_SESSION)) {
		route_csrf_refuse(wr);
		return 0;
	}
	return 1;
}

void
route_dispatch(struct wreq *wr, const struct route *routes, size_t n)
{
	const struct route	*r;
	enum evhttp_cmd_type	 cmd = evhttp_request_get_command(wr->req);
	char			 arg[ROUTE_ARG_MAX], ext[ROUTE_EXT_MAX];
	size_t			 i;
	int			 path_known = 0;

	for (i = 0; i < n; i++) {
		r = &routes[i];
		if (!route_match(r, wr->path, arg, ext))
			continue;
		path_known = 1;
		if (!(r->methods & (int)cmd))
			continue;
		if (route_check(wr, r))
			r->fn(wr, arg, ext);
		return;
	}
	if (path_known) {
		evhttp_add_header(evhttp_request_get_output_headers(wr->req),
		    "Allow", cmd == EVHTTP_REQ_POST ? "GET, HEAD" : "POST");
		reply_notice(wr, 405, "Not like that.");
		return;
	}
	reply_notice(wr, 404, "There is no such page.");
}
