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
 * The routes of livemail-wapd (livemail-wapd(8), URLS): each handler
 * file exports a table of its URLs, as tmux's cmd-*.c their cmd_entry;
 * server.c concatenates them, route.c dispatches from them.
 */

#ifndef LM_WAPD_ROUTE_H
#define LM_WAPD_ROUTE_H

#include <stddef.h>

#include <event2/http.h>

#include "http.h"

#define ROUTE_GET	(EVHTTP_REQ_GET | EVHTTP_REQ_HEAD)
#define ROUTE_POST	EVHTTP_REQ_POST

enum route_arg {
	ROUTE_ARG_NONE = 0,	/* the path is the prefix */
	ROUTE_ARG_ID,		/* prefix, a character id, suffix */
	ROUTE_ARG_TOKEN,	/* prefix, a capability token, suffix */
	ROUTE_ARG_HEX		/* prefix, a content hash in hex, suffix */
};

/*
 * What the router checks, in this order, before the handler runs:
 * ROUTE_SESSION refuses anonymous viewers (403) before anything is
 * read; ROUTE_FORM reads the urlencoded body into wr->form; ROUTE_CSRF
 * wants the form's csrf field to be the viewer's token (the session's,
 * or an anonymous web form's cookie), ROUTE_CSRF_SESSION the session's
 * (anonymous viewers: 403). A multipart form has its token in the body
 * its handler parses: the handler checks it (route_csrf_ok).
 */
#define ROUTE_SESSION		0x01
#define ROUTE_FORM		0x02
#define ROUTE_CSRF		0x04
#define ROUTE_CSRF_SESSION	(0x08 | ROUTE_CSRF)

typedef void	(*route_fn)(struct wreq *, const char *arg, const char *ext);

struct route {
	int		 methods;	/* ROUTE_GET, ROUTE_POST */
	const char	*prefix;
	enum route_arg	 arg;
	const char	*suffix;	/* after the argument; NULL: ".ext" */
	int		 flags;
	route_fn	 fn;		/* NULL: the end of a table */
};

#define ROUTE_ARG_MAX	64
#define ROUTE_EXT_MAX	16

/*
 * Does path match r? Copies its argument (arg, ROUTE_ARG_MAX) and
 * extension (ext, ROUTE_EXT_MAX).
 */
int	route_match(const struct route *r, const char *path, char *arg,
	    char *ext);
/*
 * Answer wr from the n routes: the first that matches its path and
 * method runs after its checks; a known path with another method gets
 * 405, any other path 404.
 */
void	route_dispatch(struct wreq *, const struct route *routes, size_t n);
/* Is token the viewer's form token (need_session: its session's)? */
int	route_csrf_ok(struct wreq *, const char *token, int need_session);
/* 403 for a form whose token is not the viewer's (logged). */
void	route_csrf_refuse(struct wreq *);

#endif
