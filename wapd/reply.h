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
 * The replies of livemail-wapd: pages in the negotiated markup, notice
 * pages, redirects, other bodies, and the headers every reply carries.
 * Each reply_* sends and frees the request.
 */

#ifndef LM_WAPD_REPLY_H
#define LM_WAPD_REPLY_H

#include <stddef.h>

#include "http.h"
#include "page.h"

/* The page context of wr's viewer (its session, form token, markup). */
void	reply_page_ctx(struct wreq *, struct page_ctx *);
/* A page body in the negotiated markup (private, Vary on the viewer). */
void	reply_body(struct wreq *, int status, const char *body, size_t len);
/* Send page po (and free it). */
void	reply_page(struct wreq *, struct page_out *po);
/*
 * A page a page_*() function built: rv is its return value; -1 frees
 * po and answers 500, logging err.
 */
void	reply_built(struct wreq *, int rv, struct page_out *po,
	    const char *err);
/* Any body of type ctype with Cache-Control cache (not a page). */
void	reply_type(struct wreq *, int status, const char *ctype,
	    const char *cache, const void *body, size_t len);
/* Send the reply as the handler left it: status, its headers, body. */
void	reply_send(struct wreq *, int status);
/* libevent's own short error page, for when nothing else can be said. */
void	reply_error(struct wreq *, int status);
/* 500, with why in the log. */
void	reply_fail(struct wreq *, const char *why);
/* The notice page: status and one sentence, in the viewer's markup. */
void	reply_notice(struct wreq *, int status, const char *text);
/* 503: out of memory or workers, for a moment. */
void	reply_busy(struct wreq *);
/* 302 (WAP) or 303 (web) to base-url + path, with the URL session. */
void	reply_redirect(struct wreq *, const char *path);
/*
 * Set cookie name=value under the cookie path (max_age -1: for the
 * browser's session), HttpOnly, SameSite=Lax, Secure when configured.
 */
void	reply_cookie(struct wreq *, const char *name, const char *value,
	    int max_age);
/*
 * 1 if m is a preview that the viewer of wr may not see: previews are
 * their signed-in sender's only (livemail-wapd(8), PREVIEW).
 */
int	reply_hidden(const struct wreq *, const struct store_message *m);
/*
 * The message of capability token (malloc'd), or NULL after replying
 * 404 with notfound (503 when out of memory). Another's preview is none.
 */
struct store_message	*reply_message(struct wreq *, const char *token,
			    const char *notfound);
/* The reason phrase of an HTTP status (RFC 9110 §15). */
const char	*reply_reason(int status);

#endif
