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
 * The pages livemail-wapd answers GET with (wml/README): home, the
 * sign-in forms, the lists, compose, progress and message pages. Pages
 * that show only users and characters come from the page cache.
 */

#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "http.h"
#include "longpoll.h"
#include "negotiate.h"
#include "page.h"
#include "pageget.h"
#include "pcache.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "valid.h"
#include "viewer.h"

/*
 * The viewer of the page, as the cache key sees it: a session (its
 * token and form token appear in the page), an anonymous form token,
 * or nobody.
 */
static const char *
pageget_viewer(struct wreq *wr, char *buf, size_t len)
{
	if (wr->signed_in)
		snprintf(buf, len, "s:%s", wr->ses.token);
	else if (wr->pre[0] != '\0')
		snprintf(buf, len, "f:%s", wr->pre);
	else
		snprintf(buf, len, "-");
	return buf;
}

typedef int	(*pageget_fn)(struct wreq *, const struct page_ctx *,
		    struct page_out *, char *, size_t);

/*
 * Send a page from the cache, or render it with fn and keep it. The key
 * is the page and its parameters (what), the viewer, the markup and
 * the store generation: what a page shows of users and characters.
 */
static void
pageget_cached(struct wreq *wr, const char *what, pageget_fn fn)
{
	struct wapd	*w = wr->w;
	struct page_ctx	 c;
	struct page_out	 po;
	const char	*body;
	char		 key[512], viewer[96], err[256];
	int64_t		 gen = -1;
	size_t		 len;
	int		 status;

	reply_page_ctx(wr, &c);
	if (w->listening && w->gen_live)
		longpoll_drain(w->longpoll);
	/*
	 * Listening (PostgreSQL), the generation is known until a change
	 * is announced (lm_generation) or this wapd answers a POST;
	 * otherwise it is read from the store, one row a page.
	 */
	if (!w->conf.wapd.page_cache || (!(w->listening && w->gen_live) &&
	    (gen = store_generation(w->store)) < 0)) {
		reply_built(wr, fn(wr, &c, &po, err, sizeof(err)), &po, err);
		return;
	}
	if (w->listening && w->gen_live)
		gen = w->generation;
	else if (gen != w->generation) {
		/* Entries of older generations can never be hit again. */
		pcache_clear(w->cache);
		w->generation = gen;
	}
	w->gen_live = w->listening;
	snprintf(key, sizeof(key), "%s|%s|%s|%" PRId64, what,
	    pageget_viewer(wr, viewer, sizeof(viewer)),
	    negotiate_markup_name(wr->neg.markup), gen);
	if ((body = pcache_get(w->cache, key, &len, &status)) != NULL) {
		reply_body(wr, status, body, len);
		return;
	}
	if (fn(wr, &c, &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		reply_fail(wr, err);
		return;
	}
	if (po.status == 200)
		pcache_put(w->cache, key, po.status, po.body, po.len);
	reply_page(wr, &po);
}

static int
pageget_page_home(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	(void)wr;
	return page_home(c, po, err, errlen);
}

static void
pageget_home(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	pageget_cached(wr, "home", pageget_page_home);
}

static int
pageget_page_sign(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_sign(c, wr->path + 1, NULL, NULL, NULL, 200, po, err,
	    errlen);
}

static void
pageget_sign(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	if (wr->signed_in) {
		reply_redirect(wr, "/");
		return;
	}
	viewer_form_token(wr);
	pageget_cached(wr, wr->path + 1, pageget_page_sign);
}

static void
pageget_verify(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	 c;
	struct page_out	 po;
	const char	*n = http_param(wr, "n"), *why;
	char		 err[256];

	(void)arg;
	(void)ext;
	if (n == NULL || !valid_msisdn(n, &why)) {
		reply_notice(wr, 400, "Which phone number?");
		return;
	}
	viewer_form_token(wr);
	reply_page_ctx(wr, &c);
	reply_built(wr, page_verify_for(&c, n, http_param(wr, "p"), NULL, 200,
	    &po, err, sizeof(err)), &po, err);
}

/*
 * GET /confirm?t=TOKEN, the e-mail link: only the form that proves the
 * address by POST with the sign-up's password. Nothing changes here, so
 * a mail scanner that opens links proves nothing.
 */
static void
pageget_confirm(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	 c;
	struct page_out	 po;
	const char	*t = http_param(wr, "t");
	char		 err[256];

	(void)arg;
	(void)ext;
	if (t == NULL || !page_token_ok(t)) {
		reply_notice(wr, 404, "That link is used or has expired: sign "
		    "in for a new one.");
		return;
	}
	viewer_form_token(wr);
	reply_page_ctx(wr, &c);
	reply_built(wr, page_confirm(&c, t, NULL, 200, &po, err,
	    sizeof(err)), &po, err);
}

static int
pageget_page_characters(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_characters(c, (int)http_int(wr, "o", 0, 1000000), po, err,
	    errlen);
}

static void
pageget_characters(struct wreq *wr, const char *arg, const char *ext)
{
	char	what[64];

	(void)arg;
	(void)ext;
	snprintf(what, sizeof(what), "c|%lld", http_int(wr, "o", 0, 1000000));
	pageget_cached(wr, what, pageget_page_characters);
}

static int
pageget_page_compose(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_compose(c, http_int(wr, "c", 0, INT64_MAX / 2), NULL,
	    NULL, NULL, NULL, 200, po, err, errlen);
}

static void
pageget_compose(struct wreq *wr, const char *arg, const char *ext)
{
	char	what[64];

	(void)arg;
	(void)ext;
	snprintf(what, sizeof(what), "compose|%lld",
	    http_int(wr, "c", 0, INT64_MAX / 2));
	pageget_cached(wr, what, pageget_page_compose);
}

static void
pageget_progress(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)ext;
	reply_page_ctx(wr, &c);
	reply_built(wr, page_progress(&c, arg, &po, err, sizeof(err)), &po,
	    err);
}

static void
pageget_message(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)ext;
	reply_page_ctx(wr, &c);
	reply_built(wr, page_message(&c, arg, (int)http_int(wr, "t", 0,
	    STORE_TEXT_MAX), &po, err, sizeof(err)), &po, err);
}

/* GET /m/TOKEN/edit: a preview's Edit, back to compose filled in. */
static void
pageget_edit(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)ext;
	reply_page_ctx(wr, &c);
	reply_built(wr, page_edit(&c, arg, &po, err, sizeof(err)), &po, err);
}

static void
pageget_box(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)arg;
	(void)ext;
	reply_page_ctx(wr, &c);
	reply_built(wr, page_box(&c, strcmp(wr->path, "/outbox") == 0,
	    (int)http_int(wr, "o", 0, 1000000), &po, err, sizeof(err)), &po,
	    err);
}

/* livemail-wapd(8), URLS: the pages. */
const struct route pageget_routes[] = {
	{ ROUTE_GET, "/", ROUTE_ARG_NONE, "", 0, pageget_home },
	{ ROUTE_GET, "/signin", ROUTE_ARG_NONE, "", 0, pageget_sign },
	{ ROUTE_GET, "/signup", ROUTE_ARG_NONE, "", 0, pageget_sign },
	{ ROUTE_GET, "/verify", ROUTE_ARG_NONE, "", 0, pageget_verify },
	{ ROUTE_GET, "/confirm", ROUTE_ARG_NONE, "", 0, pageget_confirm },
	{ ROUTE_GET, "/c", ROUTE_ARG_NONE, "", 0, pageget_characters },
	{ ROUTE_GET, "/compose", ROUTE_ARG_NONE, "", 0, pageget_compose },
	{ ROUTE_GET, "/p/", ROUTE_ARG_TOKEN, "", 0, pageget_progress },
	{ ROUTE_GET, "/m/", ROUTE_ARG_TOKEN, "", 0, pageget_message },
	{ ROUTE_GET, "/m/", ROUTE_ARG_TOKEN, "/edit", 0, pageget_edit },
	{ ROUTE_GET, "/inbox", ROUTE_ARG_NONE, "", 0, pageget_box },
	{ ROUTE_GET, "/outbox", ROUTE_ARG_NONE, "", 0, pageget_box },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
