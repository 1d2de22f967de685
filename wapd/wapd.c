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
 * livemail-wapd(8): the WAP, XHTML-MP and web front end on evhttp. One
 * event loop routes each request, negotiates its markup, finds its
 * viewer and answers from the page cache or the views; Argon2id and
 * store writes that wait for fsync run in worker threads (wapd.h).
 */

#include <sys/queue.h>
#include <sys/stat.h>

#include <ctype.h>
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include <event2/buffer.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>
#include <event2/thread.h>

#include <libavutil/log.h>

#include "auth.h"
#include "cmdline.h"
#include "conf.h"
#include "daemon.h"
#include "log.h"
#include "negotiate.h"
#include "notify.h"
#include "rand.h"
#include "store.h"
#include "valid.h"
#include "view.h"
#include "wapd.h"

#define WAPD_THREADS		2	/* Argon2id at 64 MiB each */
#define WAPD_QUEUE_MAX		256	/* actions waiting: then 503 */
#define WAPD_PHOTO_THREADS	2	/* decode, detect, adapt */
#define WAPD_PHOTO_QUEUE	8	/* each may hold a 10 MB photo */
#define WAPD_CACHE_BYTES	(16 * 1024 * 1024)
#define WAPD_LIMIT_KEYS		65536
#define WAPD_DRAIN_MAX		10	/* seconds to drain on TERM */
#define WAPD_SESSION_TTL	(30 * 24 * 3600)
#define WAPD_COOKIE		"lm"	/* session */
#define WAPD_FORM_COOKIE	"lmf"	/* anonymous form token */

enum wapd_arg {
	WAPD_ARG_NONE = 0,
	WAPD_ARG_ID,		/* a character id */
	WAPD_ARG_TOKEN		/* a capability token */
};

#define WAPD_GET	(EVHTTP_REQ_GET | EVHTTP_REQ_HEAD)
#define WAPD_POST	EVHTTP_REQ_POST

struct wapd_route {
	int		 methods;
	const char	*prefix;
	enum wapd_arg	 arg;
	const char	*suffix;	/* after the argument; NULL: ".ext" */
	void		(*fn)(struct wreq *, const char *arg,
			    const char *ext);
};

static void	wapd_get_home(struct wreq *, const char *, const char *);
static void	wapd_get_sign(struct wreq *, const char *, const char *);
static void	wapd_get_verify(struct wreq *, const char *, const char *);
static void	wapd_get_characters(struct wreq *, const char *,
		    const char *);
static void	wapd_get_compose(struct wreq *, const char *, const char *);
static void	wapd_get_progress(struct wreq *, const char *, const char *);
static void	wapd_get_message(struct wreq *, const char *, const char *);
static void	wapd_get_box(struct wreq *, const char *, const char *);
static void	wapd_get_preview(struct wreq *, const char *, const char *);
static void	wapd_get_media(struct wreq *, const char *, const char *);
static void	wapd_get_wait(struct wreq *, const char *, const char *);
static void	wapd_get_mms(struct wreq *, const char *, const char *);
static void	wapd_post(struct wreq *, const char *, const char *);

/*
 * Every URL of livemail-wapd(8), URLS. The web's character creation
 * (create.c: the photo upload, multipart/form-data up to
 * limits.max-upload, and the mask editor) is HTML only, as are the
 * scripts and the progress page's long poll.
 */
static const struct wapd_route wapd_routes[] = {
	{ WAPD_GET, "/", WAPD_ARG_NONE, "", wapd_get_home },
	{ WAPD_GET, "/signin", WAPD_ARG_NONE, "", wapd_get_sign },
	{ WAPD_POST, "/signin", WAPD_ARG_NONE, "", wapd_post },
	{ WAPD_GET, "/signup", WAPD_ARG_NONE, "", wapd_get_sign },
	{ WAPD_POST, "/signup", WAPD_ARG_NONE, "", wapd_post },
	{ WAPD_GET, "/verify", WAPD_ARG_NONE, "", wapd_get_verify },
	{ WAPD_POST, "/verify", WAPD_ARG_NONE, "", wapd_post },
	{ WAPD_POST, "/signout", WAPD_ARG_NONE, "", wapd_post },
	{ WAPD_GET, "/c", WAPD_ARG_NONE, "", wapd_get_characters },
	{ WAPD_GET, "/c/", WAPD_ARG_ID, "/preview.gif", wapd_get_preview },
	{ WAPD_GET, "/c/", WAPD_ARG_ID, "/preview.wbmp", wapd_get_preview },
	{ WAPD_POST, "/c/", WAPD_ARG_ID, "/delete", wapd_post },
	{ WAPD_GET, "/compose", WAPD_ARG_NONE, "", wapd_get_compose },
	{ WAPD_POST, "/send", WAPD_ARG_NONE, "", wapd_post },
	{ WAPD_GET, "/create", WAPD_ARG_NONE, "", create_get },
	{ WAPD_POST, "/create", WAPD_ARG_NONE, "", create_post },
	{ WAPD_GET, "/create/", WAPD_ARG_TOKEN, "", create_get_draft },
	{ WAPD_POST, "/create/", WAPD_ARG_TOKEN, "", create_post_draft },
	{ WAPD_GET, "/create/", WAPD_ARG_TOKEN, "/photo", create_get_photo },
	{ WAPD_GET, "/p/", WAPD_ARG_TOKEN, "", wapd_get_progress },
	{ WAPD_GET, "/p/", WAPD_ARG_TOKEN, "/wait", wapd_get_wait },
	{ WAPD_GET, "/m/", WAPD_ARG_TOKEN, "", wapd_get_message },
	{ WAPD_GET, "/m/", WAPD_ARG_TOKEN, NULL, wapd_get_media },
	{ WAPD_POST, "/m/", WAPD_ARG_TOKEN, "/delete", wapd_post },
	{ WAPD_GET, "/mms/", WAPD_ARG_TOKEN, "", wapd_get_mms },
	{ WAPD_GET, "/inbox", WAPD_ARG_NONE, "", wapd_get_box },
	{ WAPD_GET, "/outbox", WAPD_ARG_NONE, "", wapd_get_box },
	{ WAPD_GET, "/editor.js", WAPD_ARG_NONE, "", asset_get },
	{ WAPD_GET, "/progress.js", WAPD_ARG_NONE, "", asset_get },
};

static void
wapd_complete(struct evhttp_request *req, void *arg)
{
	struct wapd	*w = arg;

	(void)req;
	if (w->inflight > 0)
		w->inflight--;
}

void
wapd_done(struct wreq *wr)
{
	evhttp_clear_headers(&wr->query);
	evhttp_clear_headers(&wr->form);
	free(wr->a_msg);
	explicit_bzero(wr->a_secret, sizeof(wr->a_secret));
	free(wr);
}

const char *
wapd_param(struct wreq *wr, const char *name)
{
	const char	*v;

	if ((v = evhttp_find_header(&wr->form, name)) != NULL)
		return v;
	return evhttp_find_header(&wr->query, name);
}

/* The value of cookie name in the request, or NULL. */
static const char *
wapd_cookie(struct wreq *wr, const char *name, char *buf, size_t len)
{
	const char	*h, *p, *end;
	size_t		 nlen = strlen(name), vlen;

	h = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    "Cookie");
	if (h == NULL || strlen(h) > NEGOTIATE_HEADER_MAX)
		return NULL;
	for (p = h; *p != '\0'; p = *end ? end + 1 : end) {
		while (*p == ' ' || *p == '\t')
			p++;
		if ((end = strchr(p, ';')) == NULL)
			end = p + strlen(p);
		if ((size_t)(end - p) > nlen && strncmp(p, name, nlen) == 0 &&
		    p[nlen] == '=') {
			vlen = (size_t)(end - p) - nlen - 1;
			if (vlen >= len)
				return NULL;
			memcpy(buf, p + nlen + 1, vlen);
			buf[vlen] = '\0';
			return buf;
		}
	}
	return NULL;
}

static void
wapd_headers(struct wreq *wr, const char *ctype)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);

	if (ctype != NULL)
		evhttp_add_header(h, "Content-Type", ctype);
	evhttp_add_header(h, "X-Content-Type-Options", "nosniff");
	/* Session ids and capabilities travel in URLs: never refer. */
	evhttp_add_header(h, "Referrer-Policy", "no-referrer");
	if (wr->cookie[0] != '\0')
		evhttp_add_header(h, "Set-Cookie", wr->cookie);
	if (wr->w->stopping)
		evhttp_add_header(h, "Connection", "close");
}

static const char *
wapd_reason(int status)
{
	switch (status) {
	case 200: return "OK";
	case 206: return "Partial Content";
	case 302: return "Found";
	case 303: return "See Other";
	case 304: return "Not Modified";
	case 400: return "Bad Request";
	case 401: return "Unauthorized";
	case 403: return "Forbidden";
	case 404: return "Not Found";
	case 405: return "Method Not Allowed";
	case 409: return "Conflict";
	case 410: return "Gone";
	case 413: return "Payload Too Large";
	case 414: return "URI Too Long";
	case 415: return "Unsupported Media Type";
	case 416: return "Range Not Satisfiable";
	case 429: return "Too Many Requests";
	case 503: return "Service Unavailable";
	default: return "Internal Server Error";
	}
}

static void
wapd_send_body(struct wreq *wr, int status, const char *body, size_t len)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);
	struct evbuffer		*out;

	out = evhttp_request_get_output_buffer(wr->req);
	wapd_headers(wr, wr->neg.ctype);
	evhttp_add_header(h, "Vary", "Accept, User-Agent, X-Wap-Profile, "
	    "Cookie");
	evhttp_add_header(h, "Cache-Control", "private, no-cache");
	if (status == 429)
		evhttp_add_header(h, "Retry-After", "60");
	evbuffer_add(out, body, len);
	log_debug("%" PRIu64 " wapd reply status=%d markup=%s why=%s "
	    "bytes=%zu", wr->id, status, negotiate_markup_name(wr->neg.markup),
	    wr->neg.why, len);
	evhttp_send_reply(wr->req, status, wapd_reason(status), NULL);
	wapd_done(wr);
}

void
wapd_send_type(struct wreq *wr, int status, const char *ctype,
    const char *cache, const void *body, size_t len)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);

	wapd_headers(wr, ctype);
	if (cache != NULL)
		evhttp_add_header(h, "Cache-Control", cache);
	if (len > 0)
		evbuffer_add(evhttp_request_get_output_buffer(wr->req), body,
		    len);
	log_debug("%" PRIu64 " wapd reply status=%d type=%s bytes=%zu",
	    wr->id, status, ctype, len);
	evhttp_send_reply(wr->req, status, wapd_reason(status), NULL);
	wapd_done(wr);
}

void
wapd_send_page(struct wreq *wr, struct page_out *po)
{
	wapd_send_body(wr, po->status, po->body, po->len);
	page_out_free(po);
}

void
wapd_page_ctx(struct wreq *wr, struct page_ctx *c)
{
	memset(c, 0, sizeof(*c));
	c->store = wr->w->store;
	c->view = wr->w->view;
	c->base = wr->w->base_url;
	c->markup = wr->neg.markup;
	if (wr->signed_in) {
		c->user = &wr->user;
		c->csrf = wr->ses.csrf;
		if (wr->url_session)
			c->session = wr->ses.token;
	} else if (wr->pre[0] != '\0')
		c->csrf = wr->pre;
}

static void
wapd_fail(struct wreq *wr, const char *why)
{
	log_warnx("%" PRIu64 " wapd error path=%s reason=\"%s\"", wr->id,
	    wr->path, why);
	evhttp_send_error(wr->req, 500, "Internal Server Error");
	wapd_done(wr);
}

void
wapd_notice(struct wreq *wr, int status, const char *text)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	wapd_page_ctx(wr, &c);
	if (page_notice(&c, status, text, &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	wapd_send_page(wr, &po);
}

void
wapd_redirect(struct wreq *wr, const char *path)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);
	char			 loc[CONF_STR + WREQ_PATH_MAX + 64];
	int			 status;

	if (wr->signed_in && wr->url_session)
		snprintf(loc, sizeof(loc), "%s%s%cs=%s", wr->w->base_url, path,
		    strchr(path, '?') ? '&' : '?', wr->ses.token);
	else
		snprintf(loc, sizeof(loc), "%s%s", wr->w->base_url, path);
	/* WAP 1.x browsers know 302; 303 says "GET it" to the web. */
	status = wr->neg.markup == NEGOTIATE_HTML ? 303 : 302;
	wapd_headers(wr, NULL);
	evhttp_add_header(h, "Location", loc);
	evhttp_add_header(h, "Cache-Control", "no-store");
	log_debug("%" PRIu64 " wapd redirect status=%d to=%s", wr->id, status,
	    path);
	evhttp_send_reply(wr->req, status, wapd_reason(status), NULL);
	wapd_done(wr);
}

/*
 * The viewer of the page, as the cache key sees it: a session (its
 * token and form token appear in the page), an anonymous form token,
 * or nobody.
 */
static const char *
wapd_viewer(struct wreq *wr, char *buf, size_t len)
{
	if (wr->signed_in)
		snprintf(buf, len, "s:%s", wr->ses.token);
	else if (wr->pre[0] != '\0')
		snprintf(buf, len, "f:%s", wr->pre);
	else
		snprintf(buf, len, "-");
	return buf;
}

typedef int	(*wapd_page_fn)(struct wreq *, const struct page_ctx *,
		    struct page_out *, char *, size_t);

/*
 * Send a page from the cache, or render it with fn and keep it. The key
 * is the page and its parameters (what), the viewer, the markup and
 * the store generation: what a page shows of users and characters.
 */
static void
wapd_cached(struct wreq *wr, const char *what, wapd_page_fn fn)
{
	struct wapd	*w = wr->w;
	struct page_ctx	 c;
	struct page_out	 po;
	const char	*body;
	char		 key[512], viewer[96], err[256];
	int64_t		 gen;
	size_t		 len;
	int		 status;

	wapd_page_ctx(wr, &c);
	if (!w->conf.wapd.page_cache || (gen = store_generation(w->store)) <
	    0) {
		if (fn(wr, &c, &po, err, sizeof(err)) == -1) {
			page_out_free(&po);
			wapd_fail(wr, err);
			return;
		}
		wapd_send_page(wr, &po);
		return;
	}
	if (gen != w->generation) {
		/* Entries of older generations can never be hit again. */
		pcache_clear(w->cache);
		w->generation = gen;
	}
	snprintf(key, sizeof(key), "%s|%s|%s|%" PRId64, what,
	    wapd_viewer(wr, viewer, sizeof(viewer)),
	    negotiate_markup_name(wr->neg.markup), gen);
	if ((body = pcache_get(w->cache, key, &len, &status)) != NULL) {
		wapd_send_body(wr, status, body, len);
		return;
	}
	if (fn(wr, &c, &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	if (po.status == 200)
		pcache_put(w->cache, key, po.status, po.body, po.len);
	wapd_send_page(wr, &po);
}

/* A non-negative integer parameter, or def if absent or malformed. */
static long long
wapd_int(struct wreq *wr, const char *name, long long def, long long max)
{
	const char	*v = wapd_param(wr, name);
	long long	 n = 0;

	if (v == NULL || *v == '\0' || strlen(v) > 18)
		return def;
	for (; *v != '\0'; v++) {
		if (!isdigit((unsigned char)*v))
			return def;
		n = n * 10 + (*v - '0');
	}
	return n > max ? def : n;
}

static int
wapd_page_home(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	(void)wr;
	return page_home(c, po, err, errlen);
}

static void
wapd_get_home(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	wapd_cached(wr, "home", wapd_page_home);
}

static int
wapd_page_sign(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_sign(c, wr->path + 1, NULL, NULL, NULL, 200, po, err,
	    errlen);
}

/* An anonymous web form needs its token cookie (login CSRF). */
static void
wapd_form_token(struct wreq *wr)
{
	if (wr->signed_in || wr->neg.markup != NEGOTIATE_HTML ||
	    wr->pre[0] != '\0')
		return;
	if (rand_token(wr->pre, sizeof(wr->pre)) == -1) {
		wr->pre[0] = '\0';
		return;
	}
	snprintf(wr->cookie, sizeof(wr->cookie), "%s=%s; Path=%s; HttpOnly; "
	    "SameSite=Lax%s", WAPD_FORM_COOKIE, wr->pre, wr->w->cookie_path,
	    wr->w->conf.wapd.secure_cookies ? "; Secure" : "");
}

static void
wapd_get_sign(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	if (wr->signed_in) {
		wapd_redirect(wr, "/");
		return;
	}
	wapd_form_token(wr);
	wapd_cached(wr, wr->path + 1, wapd_page_sign);
}

static void
wapd_get_verify(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	 c;
	struct page_out	 po;
	const char	*n = wapd_param(wr, "n"), *why;
	char		 err[256];

	(void)arg;
	(void)ext;
	if (n == NULL || !valid_msisdn(n, &why)) {
		wapd_notice(wr, 400, "Which phone number?");
		return;
	}
	wapd_form_token(wr);
	wapd_page_ctx(wr, &c);
	if (page_verify(&c, n, NULL, 200, &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	wapd_send_page(wr, &po);
}

static int
wapd_page_characters(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_characters(c, (int)wapd_int(wr, "o", 0, 1000000), po, err,
	    errlen);
}

static void
wapd_get_characters(struct wreq *wr, const char *arg, const char *ext)
{
	char	what[64];

	(void)arg;
	(void)ext;
	snprintf(what, sizeof(what), "c|%lld", wapd_int(wr, "o", 0, 1000000));
	wapd_cached(wr, what, wapd_page_characters);
}

static int
wapd_page_compose(struct wreq *wr, const struct page_ctx *c,
    struct page_out *po, char *err, size_t errlen)
{
	return page_compose(c, wapd_int(wr, "c", 0, INT64_MAX / 2), NULL,
	    NULL, NULL, 200, po, err, errlen);
}

static void
wapd_get_compose(struct wreq *wr, const char *arg, const char *ext)
{
	char	what[64];

	(void)arg;
	(void)ext;
	snprintf(what, sizeof(what), "compose|%lld",
	    wapd_int(wr, "c", 0, INT64_MAX / 2));
	wapd_cached(wr, what, wapd_page_compose);
}

static void
wapd_get_progress(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)ext;
	wapd_page_ctx(wr, &c);
	if (page_progress(&c, arg, &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	wapd_send_page(wr, &po);
}

static void
wapd_get_message(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)ext;
	wapd_page_ctx(wr, &c);
	if (page_message(&c, arg, (int)wapd_int(wr, "t", 0, STORE_TEXT_MAX),
	    &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	wapd_send_page(wr, &po);
}

static void
wapd_get_box(struct wreq *wr, const char *arg, const char *ext)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	(void)arg;
	(void)ext;
	wapd_page_ctx(wr, &c);
	if (page_box(&c, strcmp(wr->path, "/outbox") == 0,
	    (int)wapd_int(wr, "o", 0, 1000000), &po, err, sizeof(err)) == -1) {
		page_out_free(&po);
		wapd_fail(wr, err);
		return;
	}
	wapd_send_page(wr, &po);
}

static void
wapd_get_preview(struct wreq *wr, const char *arg, const char *ext)
{
	(void)ext;
	media_preview(wr, strtoll(arg, NULL, 10),
	    strstr(wr->path, ".wbmp") ? "wbmp" : "gif");
}

static void
wapd_get_media(struct wreq *wr, const char *arg, const char *ext)
{
	media_message(wr, arg, ext);
}

static void
wapd_get_wait(struct wreq *wr, const char *arg, const char *ext)
{
	(void)ext;
	longpoll_get(wr, arg);
}

static void
wapd_get_mms(struct wreq *wr, const char *arg, const char *ext)
{
	(void)ext;
	mmsget_get(wr, arg);
}

int
wapd_form(struct wreq *wr)
{
	struct evbuffer	*in = evhttp_request_get_input_buffer(wr->req);
	const char	*ct;
	size_t		 len = evbuffer_get_length(in);
	char		*body;

	ct = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    "Content-Type");
	if (len > 65536) {
		wapd_notice(wr, 413, "That is too long.");
		return -1;
	}
	if (len > 0 && ct != NULL && strncasecmp(ct,
	    "application/x-www-form-urlencoded", 33) != 0) {
		wapd_notice(wr, 415, "Forms only.");
		return -1;
	}
	if ((body = malloc(len + 1)) == NULL) {
		wapd_fail(wr, "out of memory");
		return -1;
	}
	evbuffer_copyout(in, body, len);
	body[len] = '\0';
	if (strlen(body) != len || evhttp_parse_query_str(body,
	    &wr->form) == -1) {
		free(body);
		wapd_notice(wr, 400, "The form did not arrive whole.");
		return -1;
	}
	free(body);
	return 0;
}

/*
 * CSRF: a signed-in form carries the session's token; an anonymous web
 * form the token of its cookie. WAP browsers without cookies have no
 * anonymous token to carry (their sessions are in the URL, which a
 * foreign page cannot know).
 */
int
wapd_csrf_ok(struct wreq *wr, int need_session)
{
	const char	*t = wapd_param(wr, "csrf");

	if (wr->signed_in)
		return t != NULL && auth_streq(t, wr->ses.csrf);
	if (need_session)
		return 0;
	if (wr->pre[0] != '\0')
		return t != NULL && auth_streq(t, wr->pre);
	return wr->neg.markup != NEGOTIATE_HTML;
}

static void
wapd_post(struct wreq *wr, const char *arg, const char *ext)
{
	int	signed_only;

	(void)ext;
	if (wapd_form(wr) == -1)
		return;
	signed_only = strcmp(wr->path, "/signin") != 0 &&
	    strcmp(wr->path, "/signup") != 0 &&
	    strcmp(wr->path, "/verify") != 0;
	if (signed_only && !wr->signed_in) {
		wapd_notice(wr, 403, "Sign in first.");
		return;
	}
	if (!wapd_csrf_ok(wr, signed_only)) {
		log_info("%" PRIu64 " wapd csrf-refused path=%s addr=%s",
		    wr->id, wr->path, wr->addr);
		wapd_notice(wr, 403, "This form has expired; please try "
		    "again.");
		return;
	}
	if (strcmp(wr->path, "/signin") == 0)
		action_signin(wr);
	else if (strcmp(wr->path, "/signup") == 0)
		action_signup(wr);
	else if (strcmp(wr->path, "/verify") == 0)
		action_verify(wr);
	else if (strcmp(wr->path, "/signout") == 0)
		action_signout(wr);
	else if (strcmp(wr->path, "/send") == 0)
		action_send(wr);
	else if (strncmp(wr->path, "/c/", 3) == 0)
		action_delete_character(wr, strtoll(arg, NULL, 10));
	else
		action_delete_message(wr, arg);
}

/* Does path match route r? Copies the argument and extension. */
static int
wapd_match(const struct wapd_route *r, const char *path, char *arg,
    size_t arglen, char *ext, size_t extlen)
{
	size_t		 plen = strlen(r->prefix), n;
	const char	*p, *rest;

	arg[0] = ext[0] = '\0';
	if (r->arg == WAPD_ARG_NONE)
		return strcmp(path, r->prefix) == 0;
	if (strncmp(path, r->prefix, plen) != 0)
		return 0;
	p = path + plen;
	n = strcspn(p, "/.");
	if (n == 0 || n >= arglen)
		return 0;
	memcpy(arg, p, n);
	arg[n] = '\0';
	rest = p + n;
	if (r->arg == WAPD_ARG_ID) {
		if (n > 18 || strspn(arg, "0123456789") != n)
			return 0;
	} else if (!page_token_ok(arg))
		return 0;
	if (r->suffix != NULL)
		return strcmp(rest, r->suffix) == 0;
	if (rest[0] != '.' || (n = strlen(rest + 1)) == 0 || n >= extlen ||
	    strspn(rest + 1, "abcdefghijklmnopqrstuvwxyz0123456789") != n)
		return 0;
	memcpy(ext, rest + 1, n + 1);
	return 1;
}

static void
wapd_route(struct wreq *wr)
{
	const struct wapd_route	*r;
	enum evhttp_cmd_type	 cmd = evhttp_request_get_command(wr->req);
	char			 arg[64], ext[16];
	size_t			 i;
	int			 path_known = 0;

	for (i = 0; i < sizeof(wapd_routes) / sizeof(wapd_routes[0]); i++) {
		r = &wapd_routes[i];
		if (!wapd_match(r, wr->path, arg, sizeof(arg), ext,
		    sizeof(ext)))
			continue;
		path_known = 1;
		if (!(r->methods & (int)cmd))
			continue;
		r->fn(wr, arg, ext);
		return;
	}
	if (path_known) {
		evhttp_add_header(evhttp_request_get_output_headers(wr->req),
		    "Allow", cmd == EVHTTP_REQ_POST ? "GET, HEAD" : "POST");
		wapd_notice(wr, 405, "Not like that.");
		return;
	}
	wapd_notice(wr, 404, "There is no such page.");
}

/* Numbers from a gateway may come without "+": E.164 either way. */
static int
wapd_msisdn_norm(const char *in, char *out, size_t len)
{
	const char	*why;

	if (strlen(in) >= len - 1)
		return -1;
	snprintf(out, len, "%s%s", in[0] == '+' ? "" : "+", in);
	return valid_msisdn(out, &why) ? 0 : -1;
}

/* Remember the device a number uses, for choosing its media later. */
static void
wapd_device(struct wreq *wr, const char *msisdn)
{
	struct evkeyvalq	*h = evhttp_request_get_input_headers(wr->req);
	struct store_device	 d, old;
	const char		*v;

	memset(&d, 0, sizeof(d));
	if ((v = evhttp_find_header(h, "User-Agent")) != NULL)
		snprintf(d.user_agent, sizeof(d.user_agent), "%s", v);
	if ((v = evhttp_find_header(h, "X-Wap-Profile")) != NULL)
		snprintf(d.uaprof, sizeof(d.uaprof), "%s", v);
	if ((v = evhttp_find_header(h, "Accept")) != NULL)
		snprintf(d.accept, sizeof(d.accept), "%s", v);
	if (store_device_get(wr->w->store, msisdn, &old) == 0 &&
	    strcmp(old.user_agent, d.user_agent) == 0 &&
	    strcmp(old.uaprof, d.uaprof) == 0 &&
	    strcmp(old.accept, d.accept) == 0)
		return;
	if (store_device_put(wr->w->store, msisdn, &d) != 0)
		log_warnx("%" PRIu64 " wapd device-failed reason=\"%s\"",
		    wr->id, store_errmsg(wr->w->store));
}

/*
 * The trusted gateway's MSISDN header signs the user in (creating the
 * account the first time: the operator's gateway vouches for the
 * number). A session still carries the form token.
 */
static void
wapd_trusted_msisdn(struct wreq *wr, const char *value)
{
	struct wapd	*w = wr->w;
	struct store	*s = w->store;
	const char	*t;
	char		 msisdn[STORE_MSISDN_MAX];
	int64_t		 id;
	int		 rv;

	if (wapd_msisdn_norm(value, msisdn, sizeof(msisdn)) == -1) {
		log_info("%" PRIu64 " wapd msisdn-header-bad", wr->id);
		return;
	}
	rv = store_user_by_msisdn(s, msisdn, &wr->user);
	if (rv == STORE_NOTFOUND) {
		if (store_user_add(s, msisdn, NULL, "", "", &id) != 0 ||
		    store_user_set_flags(s, id, 1, 0) != 0 ||
		    store_user_get(s, id, &wr->user) != 0) {
			log_warnx("%" PRIu64 " wapd user-add-failed "
			    "reason=\"%s\"", wr->id, store_errmsg(s));
			return;
		}
		log_info("%" PRIu64 " wapd user-added msisdn=%s via=header",
		    wr->id, msisdn);
	} else if (rv != 0)
		return;
	if (wr->user.blocked)
		return;
	if (!wr->user.verified)
		store_user_set_flags(s, wr->user.id, 1, 0);
	/*
	 * An MMS client's fetch tells less about the phone than its
	 * browser (often no Accept at all), and mmsget.c reads the record
	 * the browser left: it does not overwrite it.
	 */
	if (strncmp(wr->path, "/mms/", 5) != 0)
		wapd_device(wr, msisdn);
	snprintf(wr->addr, sizeof(wr->addr), "%s", msisdn);
	wr->url_session = 1;
	t = evhttp_find_header(&wr->query, "s");
	if (t != NULL && page_token_ok(t) && store_session_get(s, t,
	    &wr->ses) == 0 && wr->ses.user == wr->user.id) {
		wr->signed_in = 1;
		return;
	}
	/* A bookmark without s= reuses the number's session. */
	if (store_session_find(s, wr->user.id, "wap", &wr->ses) == 0 ||
	    action_session(s, wr->user.id, "wap", &wr->ses) == 0)
		wr->signed_in = 1;
}

/* Who is asking: trusted header, session cookie, or URL session. */
static void
wapd_identify(struct wreq *wr)
{
	struct wapd	*w = wr->w;
	const char	*t, *h;
	char		 buf[STORE_TOKEN_MAX + 8];

	if (wapd_cookie(wr, WAPD_FORM_COOKIE, buf, sizeof(buf)) != NULL &&
	    page_token_ok(buf))
		memcpy(wr->pre, buf, RAND_TOKEN_LEN + 1);
	if (w->conf.wapd.msisdn_header[0] != '\0' &&
	    (h = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    w->conf.wapd.msisdn_header)) != NULL) {
		wapd_trusted_msisdn(wr, h);
		if (wr->signed_in)
			return;
	}
	if ((t = wapd_cookie(wr, WAPD_COOKIE, buf, sizeof(buf))) != NULL &&
	    page_token_ok(t) && store_session_get(w->store, t,
	    &wr->ses) == 0 && strcmp(wr->ses.kind, "web") == 0)
		wr->url_session = 0;
	else if ((t = evhttp_find_header(&wr->query, "s")) != NULL &&
	    page_token_ok(t) && store_session_get(w->store, t,
	    &wr->ses) == 0 && strcmp(wr->ses.kind, "wap") == 0)
		wr->url_session = 1;
	else
		return;
	if (store_user_get(w->store, wr->ses.user, &wr->user) != 0 ||
	    wr->user.blocked)
		return;
	wr->signed_in = 1;
}

static void
wapd_request(struct evhttp_request *req, void *arg)
{
	struct wapd		*w = arg;
	struct evkeyvalq	*in = evhttp_request_get_input_headers(req);
	const struct evhttp_uri	*uri;
	struct wreq		*wr;
	const char		*path, *query;
	char			*host = NULL, key[96];
	ev_uint16_t		 port = 0;

	uri = evhttp_request_get_evhttp_uri(req);
	if ((wr = calloc(1, sizeof(*wr))) == NULL) {
		evhttp_send_error(req, 503, "Service Unavailable");
		return;
	}
	w->inflight++;
	evhttp_request_set_on_complete_cb(req, wapd_complete, w);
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
		wapd_notice(wr, 414, "That address is too long.");
		return;
	}
	snprintf(wr->path, sizeof(wr->path), "%s", path);
	if (query != NULL && evhttp_parse_query_str(query, &wr->query) == -1) {
		wapd_notice(wr, 400, "That address is malformed.");
		return;
	}
	log_debug("%" PRIu64 " wapd request method=%d path=%s addr=%s",
	    wr->id, (int)evhttp_request_get_command(req), wr->path, wr->addr);
	if (w->conf.limits.rate_limits) {
		snprintf(key, sizeof(key), "req:%s", wr->addr);
		if (!limit_hit(w->limits, key,
		    w->conf.limits.requests_per_minute, 60, time(NULL))) {
			log_info("%" PRIu64 " wapd rate-limited addr=%s",
			    wr->id, wr->addr);
			wapd_notice(wr, 429, "Too many requests; wait a "
			    "minute.");
			return;
		}
	}
	wapd_identify(wr);
	wapd_route(wr);
}

static void
wapd_finish(struct wapd *w)
{
	size_t		entries, bytes;
	uint64_t	hits, misses;

	pcache_stats(w->cache, &entries, &bytes, &hits, &misses);
	log_info("- wapd stopped requests=%" PRIu64 " cache-hits=%" PRIu64
	    " cache-misses=%" PRIu64, w->next_id, hits, misses);
	evhttp_free(w->http);
	w->http = NULL;
	workers_free(w->workers);
	w->workers = NULL;
	workers_free(w->photo);
	w->photo = NULL;
	longpoll_free(w->longpoll);
	w->longpoll = NULL;
	create_expire(w, 0);
	asset_free(w->assets);
	event_free(w->tick);
	w->tick = NULL;
	pcache_free(w->cache);
	limit_free(w->limits);
	view_close(w->view);
	store_close(w->store);
	daemon_exit(w->base);
}

static void
wapd_tick(evutil_socket_t fd, short ev, void *arg)
{
	struct wapd	*w = arg;
	time_t		 now = time(NULL);

	(void)fd;
	(void)ev;
	if (w->stopping) {
		if ((w->inflight == 0 && workers_pending(w->workers) == 0 &&
		    workers_pending(w->photo) == 0) ||
		    now - w->stop_at >= WAPD_DRAIN_MAX)
			wapd_finish(w);
		return;
	}
	longpoll_tick(w->longpoll, now);
	create_expire(w, now);
	if (now - w->last_purge >= 60) {
		w->last_purge = now;
		limit_expire(w->limits, now);
		store_session_purge(w->store);
		create_clean_tmp(w->tmp_dir);
	}
}

static int
wapd_flag(void *arg, int ch, const char *optarg)
{
	struct wapd	*w = arg;

	if (ch != 'l')
		return -1;
	w->listen = optarg;
	return 0;
}

static int
wapd_apply(void *arg, struct conf *c, char *err, size_t errlen)
{
	struct wapd	*w = arg;
	char		 why[512];

	if (w->listen != NULL && conf_set_key(c, "wapd", "listen", w->listen,
	    why, sizeof(why)) == -1) {
		snprintf(err, errlen, "-l %s: %s", w->listen, why);
		return -1;
	}
	return 0;
}

/* base-url without its trailing '/', and the path cookies live under. */
static void
wapd_set_conf(struct wapd *w, const struct conf *c)
{
	const char	*p;
	size_t		 n;

	w->conf = *c;
	snprintf(w->base_url, sizeof(w->base_url), "%s", c->base_url);
	n = strlen(w->base_url);
	while (n > 0 && w->base_url[n - 1] == '/')
		w->base_url[--n] = '\0';
	p = strstr(w->base_url, "://");
	p = p ? strchr(p + 3, '/') : NULL;
	snprintf(w->cookie_path, sizeof(w->cookie_path), "%s", p ? p : "/");
	if ((w->dflt = negotiate_markup_parse(c->wapd.default_markup)) ==
	    NEGOTIATE_NONE)
		w->dflt = NEGOTIATE_HTML;
}

static void
wapd_set_limits(struct wapd *w)
{
	evhttp_set_max_body_size(w->http, (ev_ssize_t)w->conf.wapd.max_body);
	evhttp_set_max_headers_size(w->http,
	    (ev_ssize_t)w->conf.wapd.max_headers);
	evhttp_set_timeout(w->http, w->conf.wapd.timeout);
}

static int
wapd_start(void *arg, struct event_base *base, struct conf *c, char *err,
    size_t errlen)
{
	struct wapd	*w = arg;
	const char	*dir = getenv("LIVEMAIL_WML_DIR");
	struct timeval	 one = { 1, 0 };

	wapd_set_conf(w, c);
	w->base = base;
	snprintf(w->wml_dir, sizeof(w->wml_dir), "%s", dir && *dir ? dir :
	    LM_DATADIR "/wml");
	cmdline_db_path(c, w->db_path, sizeof(w->db_path));
	if (auth_init() == -1) {
		snprintf(err, errlen, "libsodium failed to start");
		return -1;
	}
	if ((w->view = view_open(w->wml_dir, err, errlen)) == NULL)
		return -1;
	if ((w->store = store_open(w->db_path, err, errlen)) == NULL)
		return -1;
	/* Unknown users still cost one verification (no timing oracle). */
	if (auth_hash("not a pin", AUTH_COST_INTERACTIVE, w->dummy_hash,
	    sizeof(w->dummy_hash)) == -1) {
		snprintf(err, errlen, "Argon2id failed");
		return -1;
	}
	if ((w->cache = pcache_new(WAPD_CACHE_BYTES)) == NULL ||
	    (w->limits = limit_new(WAPD_LIMIT_KEYS)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if ((w->workers = workers_new(base, WAPD_THREADS, w->db_path,
	    WAPD_QUEUE_MAX, err, errlen)) == NULL)
		return -1;
	/* Photos: their own threads, so uploads never delay sign-ins. */
	if ((w->photo = workers_new(base, WAPD_PHOTO_THREADS, w->db_path,
	    WAPD_PHOTO_QUEUE, err, errlen)) == NULL)
		return -1;
	snprintf(w->tmp_dir, sizeof(w->tmp_dir), "%s/tmp", c->data_dir);
	snprintf(w->chars_dir, sizeof(w->chars_dir), "%s/characters",
	    c->data_dir);
	notify_dir(c->data_dir, w->notify_dir, sizeof(w->notify_dir));
	if ((mkdir(w->tmp_dir, 0700) == -1 && errno != EEXIST) ||
	    (mkdir(w->chars_dir, 0750) == -1 && errno != EEXIST)) {
		snprintf(err, errlen, "%s or %s: %s", w->tmp_dir,
		    w->chars_dir, strerror(errno));
		return -1;
	}
	/* libav* logs through one global; photos are decoded here. */
	av_log_set_level(AV_LOG_QUIET);
	create_clean_tmp(w->tmp_dir);
	if (asset_load(w->assets, w->wml_dir, err, errlen) == -1)
		return -1;
	if ((w->longpoll = longpoll_new(w)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if ((w->http = evhttp_new(base)) == NULL) {
		snprintf(err, errlen, "evhttp_new failed");
		return -1;
	}
	wapd_set_limits(w);
	evhttp_set_allowed_methods(w->http, EVHTTP_REQ_GET | EVHTTP_REQ_HEAD |
	    EVHTTP_REQ_POST);
	evhttp_set_gencb(w->http, wapd_request, w);
	if ((w->sock = evhttp_bind_socket_with_handle(w->http,
	    c->wapd.listen.host, (ev_uint16_t)c->wapd.listen.port)) == NULL) {
		snprintf(err, errlen, "cannot listen on %s:%d",
		    c->wapd.listen.host, c->wapd.listen.port);
		return -1;
	}
	if ((w->tick = event_new(base, -1, EV_PERSIST, wapd_tick, w)) ==
	    NULL || event_add(w->tick, &one) == -1) {
		snprintf(err, errlen, "cannot start the timer");
		return -1;
	}
	log_info("- wapd listening addr=%s:%d base-url=%s wml=%s",
	    c->wapd.listen.host, c->wapd.listen.port, c->base_url, w->wml_dir);
	return 0;
}

static void
wapd_reload(void *arg, const struct conf *c)
{
	struct wapd	*w = arg;
	struct view	*v;
	struct asset	 assets[ASSET_N];
	char		 err[1024];

	/* Listen addresses and the data folder need a restart. */
	wapd_set_conf(w, c);
	wapd_set_limits(w);
	if ((v = view_open(w->wml_dir, err, sizeof(err))) == NULL)
		log_warnx("- wapd stylesheets-kept reason=\"%s\"", err);
	else {
		view_close(w->view);
		w->view = v;
	}
	if (asset_load(assets, w->wml_dir, err, sizeof(err)) == -1)
		log_warnx("- wapd scripts-kept reason=\"%s\"", err);
	else {
		asset_free(w->assets);
		memcpy(w->assets, assets, sizeof(assets));
	}
	pcache_clear(w->cache);
	log_info("- wapd reloaded wml=%s", w->wml_dir);
}

static void
wapd_stop(void *arg)
{
	struct wapd	*w = arg;

	/* Accept nothing new; finish what is in flight (wapd_tick). */
	w->stopping = 1;
	w->stop_at = time(NULL);
	if (w->sock != NULL) {
		evhttp_del_accept_socket(w->http, w->sock);
		w->sock = NULL;
	}
	/* Long polls answer at once: their clients poll somewhere else. */
	longpoll_stop(w->longpoll);
	log_info("- wapd draining inflight=%u actions=%zu photos=%zu",
	    w->inflight, workers_pending(w->workers),
	    workers_pending(w->photo));
	if (w->inflight == 0 && workers_pending(w->workers) == 0 &&
	    workers_pending(w->photo) == 0)
		wapd_finish(w);
}

int
main(int argc, char *argv[])
{
	static const struct daemon_ops ops = {
		.name = "livemail-wapd",
		.opts = "l:",
		.usage = "[-l address:port]",
		.flag = wapd_flag,
		.apply = wapd_apply,
		.start = wapd_start,
		.reload = wapd_reload,
		.stop = wapd_stop,
	};
	static struct wapd	w;

	/* Worker threads call event_active(): a locking event base. */
	if (evthread_use_pthreads() == -1) {
		fprintf(stderr, "livemail-wapd: evthread_use_pthreads "
		    "failed\n");
		return 1;
	}
	memset(&w, 0, sizeof(w));
	return daemon_main(&ops, &w, argc, argv);
}
