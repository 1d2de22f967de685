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
 * livemail-wapd's state (server.h): opened at start, reloaded on SIGHUP,
 * and the entry of every request: its markup, its viewer, its rate
 * limit, then the route of one of the handler files.
 */

#include <sys/queue.h>
#include <sys/stat.h>

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include <libavutil/log.h>

#include "action.h"
#include "asset.h"
#include "auth.h"
#include "bucket.h"
#include "cmdline.h"
#include "conf.h"
#include "create.h"
#include "err.h"
#include "hdrcheck.h"
#include "http.h"
#include "log.h"
#include "longpoll.h"
#include "media.h"
#include "mmsget.h"
#include "negotiate.h"
#include "notify.h"
#include "pageget.h"
#include "pcache.h"
#include "phonecreate.h"
#include "reply.h"
#include "route.h"
#include "server.h"
#include "store.h"
#include "store_limit.h"
#include "view.h"
#include "viewer.h"
#include "workers.h"

#define SERVER_QUEUE_MAX	256	/* actions waiting: then 503 */
#define SERVER_PHOTO_THREADS	2	/* decode, detect, adapt */
#define SERVER_PHOTO_QUEUE	8	/* each may hold a 10 MB photo */
#define SERVER_CACHE_BYTES	(16 * 1024 * 1024)
#define SERVER_LIMIT_KEYS	65536
#define SERVER_LIMIT_KEY_MAX	79	/* longer keys are cut */

/*
 * Every URL of livemail-wapd(8), URLS: each handler file's table. The
 * web's character creation (create.c: the photo upload, multipart/
 * form-data up to limits.max-upload, and the mask editor) is HTML and
 * XHTML-MP (phonecreate.c nudges the points on phones); the scripts and
 * the progress page's long poll are HTML only.
 */
static const struct route *const server_tables[] = {
	pageget_routes,
	action_routes,
	create_routes,
	phonecreate_routes,
	media_routes,
	longpoll_routes,
	mmsget_routes,
	asset_routes,
};

/* The tables as one, in the order above. */
static struct route *
server_routes(size_t *n)
{
	struct route	*all;
	const struct route *r;
	size_t		 i, k = 0;

	*n = 0;
	for (i = 0; i < sizeof(server_tables) / sizeof(server_tables[0]); i++)
		for (r = server_tables[i]; r->fn != NULL; r++)
			(*n)++;
	if ((all = calloc(*n, sizeof(*all))) == NULL)
		return NULL;
	for (i = 0; i < sizeof(server_tables) / sizeof(server_tables[0]); i++)
		for (r = server_tables[i]; r->fn != NULL; r++)
			all[k++] = *r;
	return all;
}

static void
server_complete(struct evhttp_request *req, void *arg)
{
	struct wapd	*w = arg;

	(void)req;
	if (w->inflight > 0)
		w->inflight--;
}

/* A new request of w: its markup, its path and query; 0 after replying. */
static int
server_wreq(struct wapd *w, struct evhttp_request *req, struct wreq *wr)
{
	struct evkeyvalq	*in = evhttp_request_get_input_headers(req);
	const struct evhttp_uri	*uri = evhttp_request_get_evhttp_uri(req);
	const char		*path, *query;
	char			*host = NULL;
	ev_uint16_t		 port = 0;

	wr->w = w;
	wr->req = req;
	wr->id = ++w->next_id;
	TAILQ_INIT(&wr->query);
	TAILQ_INIT(&wr->form);
	negotiate_markup(evhttp_find_header(in, "Accept"),
	    evhttp_find_header(in, "User-Agent"),
	    evhttp_find_header(in, "X-Wap-Profile"), w->dflt, &wr->neg);
	evhttp_connection_get_peer(evhttp_request_get_connection(req), &host,
	    &port);
	snprintf(wr->addr, sizeof(wr->addr), "%s", host ? host : "-");
	path = uri ? evhttp_uri_get_path(uri) : NULL;
	query = uri ? evhttp_uri_get_query(uri) : NULL;
	if (path == NULL || *path == '\0')
		path = "/";
	if (strlen(path) >= sizeof(wr->path)) {
		reply_notice(wr, 414, "That address is too long.");
		return 0;
	}
	snprintf(wr->path, sizeof(wr->path), "%s", path);
	if (query != NULL && evhttp_parse_query_str(query, &wr->query) == -1) {
		reply_notice(wr, 400, "That address is malformed.");
		return 0;
	}
	return 1;
}

static void
server_request(struct evhttp_request *req, void *arg)
{
	struct wapd	*w = arg;
	struct wreq	*wr;
	char		 key[96], err[128], qpath[2 * WREQ_PATH_MAX + 3];

	/*
	 * Framed two ways (RFC 9112 §6.3: request smuggling): 400, and
	 * the connection closes so that the rest is never a request.
	 */
	if (hdrcheck_framing(evhttp_request_get_input_headers(req), err,
	    sizeof(err)) == -1) {
		log_info("- wapd http-refused code=400 reason=\"%s\"", err);
		evhttp_add_header(evhttp_request_get_output_headers(req),
		    "Connection", "close");
		evhttp_send_error(req, 400, "Bad Request");
		return;
	}
	if ((wr = calloc(1, sizeof(*wr))) == NULL) {
		evhttp_send_error(req, 503, "Service Unavailable");
		return;
	}
	w->inflight++;
	evhttp_request_set_on_complete_cb(req, server_complete, w);
	if (!server_wreq(w, req, wr))
		return;
	/* The raw path may hold quotes and tabs: quoted as log.c does. */
	log_debug("%" PRIu64 " wapd request method=%d path=%s addr=%s",
	    wr->id, (int)evhttp_request_get_command(req),
	    log_quote(qpath, sizeof(qpath), wr->path), wr->addr);
	if (w->conf.limits.rate_limits) {
		snprintf(key, sizeof(key), "req:%s", wr->addr);
		if (!bucket_take(w->limits, key,
		    w->conf.limits.requests_per_minute, 60, (long)time(NULL))) {
			log_info("%" PRIu64 " wapd rate-limited addr=%s",
			    wr->id, wr->addr);
			reply_notice(wr, 429, "Too many requests; wait a "
			    "minute.");
			return;
		}
	}
	viewer_identify(wr);
	route_dispatch(wr, w->routes, w->nroutes);
}

/* base-url without its trailing '/', and the path cookies live under. */
static void
server_set_conf(struct wapd *w, const struct conf *c)
{
	const char	*p;
	char		 err[128];
	size_t		 n;

	w->conf = *c;
	snprintf(w->base_url, sizeof(w->base_url), "%s", c->base_url);
	n = strlen(w->base_url);
	while (n > 0 && w->base_url[n - 1] == '/')
		w->base_url[--n] = '\0';
	p = strstr(w->base_url, "://");
	p = p ? strchr(p + 3, '/') : NULL;
	snprintf(w->cookie_path, sizeof(w->cookie_path), "%s", p ? p : "/");
	/* Checked by conf.c: a list that does not parse trusts nobody. */
	if (allow_parse(&w->msisdn_allow, c->wapd.msisdn_header_allow, err,
	    sizeof(err)) == -1)
		w->msisdn_allow.n = 0;
	/* Behind TLS a cookie never goes out in the clear, key or not. */
	w->secure_cookie = c->wapd.secure_cookies ||
	    strncasecmp(w->base_url, "https://", 8) == 0;
	if ((w->dflt = negotiate_markup_parse(c->wapd.default_markup)) ==
	    NEGOTIATE_NONE)
		w->dflt = NEGOTIATE_HTML;
}

static void
server_set_limits(struct wapd *w)
{
	evhttp_set_max_body_size(w->http, (ev_ssize_t)w->conf.wapd.max_body);
	evhttp_set_max_headers_size(w->http,
	    (ev_ssize_t)w->conf.wapd.max_headers);
	evhttp_set_timeout(w->http, w->conf.wapd.timeout);
}

/* The data folder's tmp/ and characters/, and the notify folder. */
static int
server_dirs(struct wapd *w, const struct conf *c, char *err, size_t errlen)
{
	snprintf(w->tmp_dir, sizeof(w->tmp_dir), "%s/tmp", c->data_dir);
	snprintf(w->chars_dir, sizeof(w->chars_dir), "%s/characters",
	    c->data_dir);
	notify_dir(c->data_dir, w->notify_dir, sizeof(w->notify_dir));
	if ((mkdir(w->tmp_dir, 0700) == -1 && errno != EEXIST) ||
	    (mkdir(w->chars_dir, 0750) == -1 && errno != EEXIST))
		return err_set(err, errlen, "%s or %s: %s", w->tmp_dir,
		    w->chars_dir, strerror(errno));
	return 0;
}

/* The evhttp of w, its limits and its one callback (not listening). */
static int
server_http(struct wapd *w, char *err, size_t errlen)
{
	if ((w->routes = server_routes(&w->nroutes)) == NULL ||
	    (w->longpoll = longpoll_new(w)) == NULL ||
	    (w->drafts = create_drafts_new()) == NULL)
		return err_set(err, errlen, "out of memory");
	if ((w->http = evhttp_new(w->base)) == NULL)
		return err_set(err, errlen, "evhttp_new failed");
	server_set_limits(w);
	evhttp_set_allowed_methods(w->http, EVHTTP_REQ_GET | EVHTTP_REQ_HEAD |
	    EVHTTP_REQ_POST);
	evhttp_set_gencb(w->http, server_request, w);
	return 0;
}

int
server_open(struct wapd *w, struct event_base *base, const struct conf *c,
    char *err, size_t errlen)
{
	const char	*dir = getenv("LIVEMAIL_WML_DIR");

	server_set_conf(w, c);
	w->base = base;
	snprintf(w->wml_dir, sizeof(w->wml_dir), "%s", dir && *dir ? dir :
	    LM_DATADIR "/wml");
	cmdline_db_path(c, w->db_path, sizeof(w->db_path));
	if (auth_init() == -1)
		return err_set(err, errlen, "libsodium failed to start");
	if ((w->view = view_open(w->wml_dir, err, errlen)) == NULL ||
	    (w->store = store_open(w->db_path, err, errlen)) == NULL)
		return -1;
	/* Unknown users still cost one verification (no timing oracle). */
	if (auth_hash("not a pin", AUTH_COST_INTERACTIVE, w->dummy_hash,
	    sizeof(w->dummy_hash)) == -1)
		return err_set(err, errlen, "Argon2id failed");
	if ((w->cache = pcache_new(SERVER_CACHE_BYTES)) == NULL ||
	    (w->mcache = pcache_new((size_t)c->wapd.media_cache)) == NULL ||
	    (w->limits = bucket_new(SERVER_LIMIT_KEYS,
	    SERVER_LIMIT_KEY_MAX)) == NULL)
		return err_set(err, errlen, "out of memory");
	/* database-pool: a thread a connection, and the loop's own. */
	if ((w->workers = workers_new(base, c->database_pool, w->db_path,
	    SERVER_QUEUE_MAX, err, errlen)) == NULL)
		return -1;
	/* Photos: their own threads, so uploads never delay sign-ins. */
	if ((w->photo = workers_new(base, SERVER_PHOTO_THREADS, w->db_path,
	    SERVER_PHOTO_QUEUE, err, errlen)) == NULL)
		return -1;
	if (server_dirs(w, c, err, errlen) == -1)
		return -1;
	/* libav* logs through one global; photos are decoded here. */
	av_log_set_level(AV_LOG_QUIET);
	create_clean_tmp(w->tmp_dir);
	if ((w->assets = asset_load(w->wml_dir, err, errlen)) == NULL)
		return -1;
	return server_http(w, err, errlen);
}

void
server_reload(struct wapd *w, const struct conf *c)
{
	struct view	*v;
	struct assets	*a;
	char		 err[1024];

	/* Listen addresses and the data folder need a restart. */
	server_set_conf(w, c);
	server_set_limits(w);
	if ((v = view_open(w->wml_dir, err, sizeof(err))) == NULL)
		log_warnx("- wapd stylesheets-kept reason=\"%s\"", err);
	else {
		view_close(w->view);
		w->view = v;
	}
	if ((a = asset_load(w->wml_dir, err, sizeof(err))) == NULL)
		log_warnx("- wapd scripts-kept reason=\"%s\"", err);
	else {
		asset_free(w->assets);
		w->assets = a;
	}
	pcache_clear(w->cache);
	log_info("- wapd reloaded wml=%s", w->wml_dir);
}

void
server_tick(struct wapd *w, time_t now)
{
	longpoll_tick(w->longpoll, now);
	create_expire(w, now);
	if (now - w->last_purge >= 60) {
		w->last_purge = now;
		bucket_expire(w->limits, (long)now);
		store_session_purge(w->store);
		(void)store_limit_purge(w->store);
		(void)store_user_unproved_purge(w->store, 86400);
		/* An unsent preview is kept an hour (livemail-wapd(8)). */
		(void)store_message_preview_purge(w->store,
		    (int64_t)now - HTTP_PREVIEW_TTL);
		create_clean_tmp(w->tmp_dir);
	}
}

size_t
server_pending(struct wapd *w)
{
	return w->inflight + workers_pending(w->workers) +
	    workers_pending(w->photo);
}

void
server_close(struct wapd *w)
{
	/* The daemon's last act, or a test's: nothing is used after it. */
	if (w->http != NULL)
		evhttp_free(w->http);
	workers_free(w->workers);
	workers_free(w->photo);
	longpoll_free(w->longpoll);
	if (w->drafts != NULL)
		create_expire(w, 0);
	create_drafts_free(w->drafts);
	asset_free(w->assets);
	pcache_free(w->cache);
	pcache_free(w->mcache);
	bucket_free(w->limits);
	view_close(w->view);
	store_close(w->store);
	free((void *)w->routes);
	w->http = NULL;
	w->workers = w->photo = NULL;
	w->routes = NULL;
}
