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
 * livemail-wapd's route tables and handlers without the daemon: the
 * state of server_open() over a real store in a temporary folder, its
 * evhttp on a loopback port of this process, and requests made here
 * (method, path, query, form body, cookie) with what they answer.
 */

#include <sys/socket.h>

#include <netinet/in.h>

#include <ftw.h>

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>
#include <event2/thread.h>

#include "auth.h"
#include "conf.h"
#include "http.h"
#include "server.h"
#include "store.h"
#include "tap.h"
#include "viewer.h"

#define WML	"text/vnd.wap.wml"
#define FORM	"application/x-www-form-urlencoded"

struct resp {
	int	 status;
	char	 ctype[128], location[512], allow[64], cookie[256];
	char	 etag[64], cache[64], retry[16];
	char	*body;
	size_t	 len;
};

static struct event_base	*base;
static ev_uint16_t		 port;
static const char		*ask_inm;	/* If-None-Match */

static void
resp_header(struct evkeyvalq *h, const char *name, char *buf, size_t len)
{
	const char	*v = evhttp_find_header(h, name);

	snprintf(buf, len, "%s", v ? v : "");
}

static void
resp_done(struct evhttp_request *req, void *arg)
{
	struct resp		*r = arg;
	struct evkeyvalq	*h;
	struct evbuffer		*b;

	event_base_loopbreak(base);
	if (req == NULL)
		return;
	h = evhttp_request_get_input_headers(req);
	r->status = evhttp_request_get_response_code(req);
	resp_header(h, "Content-Type", r->ctype, sizeof(r->ctype));
	resp_header(h, "Location", r->location, sizeof(r->location));
	resp_header(h, "Allow", r->allow, sizeof(r->allow));
	resp_header(h, "Set-Cookie", r->cookie, sizeof(r->cookie));
	resp_header(h, "ETag", r->etag, sizeof(r->etag));
	resp_header(h, "Cache-Control", r->cache, sizeof(r->cache));
	resp_header(h, "Retry-After", r->retry, sizeof(r->retry));
	b = evhttp_request_get_input_buffer(req);
	r->len = evbuffer_get_length(b);
	if ((r->body = malloc(r->len + 1)) != NULL) {
		evbuffer_remove(b, r->body, r->len);
		r->body[r->len] = '\0';
	}
}

/*
 * One request: method, path with its query, the Accept (NULL: a web
 * browser's), the Cookie and Content-Type headers, and the body.
 */
static void
ask(struct resp *r, enum evhttp_cmd_type cmd, const char *path,
    const char *accept, const char *cookie, const char *ctype,
    const char *body)
{
	struct evhttp_connection	*conn;
	struct evhttp_request		*req;
	struct evkeyvalq		*h;

	free(r->body);
	memset(r, 0, sizeof(*r));
	conn = evhttp_connection_base_new(base, NULL, "127.0.0.1", port);
	req = evhttp_request_new(resp_done, r);
	h = evhttp_request_get_output_headers(req);
	evhttp_add_header(h, "Host", "127.0.0.1");
	evhttp_add_header(h, "Accept", accept ? accept : "text/html");
	if (cookie != NULL)
		evhttp_add_header(h, "Cookie", cookie);
	if (ctype != NULL)
		evhttp_add_header(h, "Content-Type", ctype);
	if (ask_inm != NULL)
		evhttp_add_header(h, "If-None-Match", ask_inm);
	if (body != NULL)
		evbuffer_add(evhttp_request_get_output_buffer(req), body,
		    strlen(body));
	if (evhttp_make_request(conn, req, cmd, path) == 0)
		event_base_dispatch(base);
	evhttp_connection_free(conn);
	if (r->body == NULL)
		r->body = strdup("");
}

static int
has(const struct resp *r, const char *s)
{
	return r->body != NULL && strstr(r->body, s) != NULL;
}

/* A user with a PIN, verified, and a web session of theirs. */
static int64_t
user(struct store *s, const char *msisdn, const char *pin,
    struct store_session *ses, char *cookie, size_t len)
{
	char	hash[AUTH_HASH_MAX];
	int64_t	id;

	if (auth_hash(pin, AUTH_COST_INTERACTIVE, hash, sizeof(hash)) == -1 ||
	    store_user_add(s, msisdn, NULL, hash, "", &id) != 0 ||
	    store_user_set_flags(s, id, 1, 0) != 0 ||
	    viewer_session_new(s, id, "web", ses) == -1)
		return -1;
	snprintf(cookie, len, "%s=%s", HTTP_COOKIE, ses->token);
	return id;
}

static int64_t
character(struct store *s, int64_t owner, const char *name, int pub)
{
	struct store_character	c;

	memset(&c, 0, sizeof(c));
	c.owner = owner;
	c.public = pub;
	snprintf(c.name, sizeof(c.name), "%s", name);
	return store_character_add(s, &c) == 0 ? c.id : -1;
}

static int
rm_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
	(void)st;
	(void)ftw;
	return flag == FTW_DP ? rmdir(path) : unlink(path);
}

static void
test_refusals(struct wapd *w, const char *ann, const struct store_session *as)
{
	struct resp	r = { 0 };
	char		body[256], path[64];

	ask(&r, EVHTTP_REQ_GET, "/nope", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 404 && has(&r, "no such page"), "unknown path: 404");
	ask(&r, EVHTTP_REQ_POST, "/c", NULL, NULL, FORM, "");
	tap_ok(r.status == 405 && strcmp(r.allow, "GET, HEAD") == 0 &&
	    has(&r, "Not like that"), "POST to a page: 405, Allow: GET, HEAD");
	ask(&r, EVHTTP_REQ_GET, "/signout", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 405 && strcmp(r.allow, "POST") == 0,
	    "GET of a form: 405, Allow: POST");
	ask(&r, EVHTTP_REQ_POST, "/send", NULL, NULL, FORM, "to=%2B1&text=x");
	tap_ok(r.status == 403 && has(&r, "Sign in first"),
	    "send without a session: 403, sign in first");
	ask(&r, EVHTTP_REQ_POST, "/send", NULL, ann, FORM, "to=%2B1&text=x");
	tap_ok(r.status == 403 && has(&r, "expired"),
	    "send without its form token: 403");
	snprintf(body, sizeof(body), "csrf=%s&text=x", as->token);
	ask(&r, EVHTTP_REQ_POST, "/send", NULL, ann, FORM, body);
	tap_ok(r.status == 403 && has(&r, "expired"),
	    "send with the session token as form token: 403");
	ask(&r, EVHTTP_REQ_POST, "/signin", NULL, NULL, FORM,
	    "n=%2B385911234567&pin=1234");
	tap_ok(r.status == 403, "web sign-in without its form token: 403");
	/* A malformed body answers before a missing session, as before. */
	ask(&r, EVHTTP_REQ_POST, "/signout", NULL, NULL, "text/plain", "x");
	tap_ok(r.status == 415 && has(&r, "Forms only"),
	    "a form that is not urlencoded: 415");
	snprintf(path, sizeof(path), "/create/%s", as->token);
	ask(&r, EVHTTP_REQ_POST, path, NULL, NULL, "text/plain", "x");
	tap_ok(r.status == 403 && has(&r, "Sign in first"),
	    "the mask of a draft without a session: 403 before the body");
	ask(&r, EVHTTP_REQ_GET, path, NULL, NULL, NULL, NULL);
	tap_ok(r.status == 403 && has(&r, "Sign in first"),
	    "a draft without a session: 403");
	ask(&r, EVHTTP_REQ_GET, path, NULL, ann, NULL, NULL);
	tap_ok(r.status == 404 && has(&r, "upload it again"),
	    "someone's unknown draft: 404");
	ask(&r, EVHTTP_REQ_GET, "/create", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 403 && has(&r, "Sign in to make a character"),
	    "the upload form signed out: 403 with a way to sign in");
	ask(&r, EVHTTP_REQ_GET, "/create", WML, ann, NULL, NULL);
	tap_ok(r.status == 200 && strncmp(r.ctype, WML, strlen(WML)) == 0 &&
	    has(&r, "made on the web: http://localhost/create"),
	    "the upload form in WML: a notice that sends to the web");
	(void)w;
	free(r.body);
}

static void
test_pages(void)
{
	struct resp	r = { 0 };
	char		etag[64];

	ask(&r, EVHTTP_REQ_GET, "/", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 200 && strncmp(r.ctype, "text/html", 9) == 0 &&
	    strcmp(r.cache, "private, no-cache") == 0, "home: an HTML page");
	ask(&r, EVHTTP_REQ_GET, "/", WML, NULL, NULL, NULL);
	tap_ok(r.status == 200 && strncmp(r.ctype, WML, strlen(WML)) == 0 &&
	    has(&r, "<wml>"), "home in WML for a WAP browser");
	ask(&r, EVHTTP_REQ_GET, "/signin", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 200 && strncmp(r.cookie, HTTP_FORM_COOKIE "=", 4) ==
	    0 && strstr(r.cookie, "; Path=/; HttpOnly; SameSite=Lax") != NULL &&
	    strstr(r.cookie, "Max-Age") == NULL,
	    "the web sign-in form sets its form token cookie");
	ask(&r, EVHTTP_REQ_GET, "/verify", NULL, NULL, NULL, NULL);
	tap_ok(r.status == 400 && has(&r, "Which phone number"),
	    "the code form without a number: 400");
	ask(&r, EVHTTP_REQ_GET, "/progress.js", NULL, NULL, NULL, NULL);
	snprintf(etag, sizeof(etag), "%s", r.etag);
	tap_ok(r.status == 200 && r.etag[0] == '"' && strncmp(r.ctype,
	    "text/javascript", 15) == 0 && strcmp(r.cache, "no-cache") == 0,
	    "a script with its ETag");
	ask_inm = etag;
	ask(&r, EVHTTP_REQ_GET, "/progress.js", NULL, NULL, NULL, NULL);
	ask_inm = NULL;
	tap_ok(r.status == 304 && r.len == 0, "the same script again: 304");
	ask(&r, EVHTTP_REQ_GET, "/m/abcdefghijklmnopqrstuvwxyz.exe", NULL,
	    NULL, NULL, NULL);
	tap_ok(r.status == 404, "a message medium of no known type: 404");
	free(r.body);
}

/* Sign in through the form: the worker's Argon2id, then the cookie. */
static void
test_signin(void)
{
	struct resp	r = { 0 };
	char		tok[64], cookie[128], body[256];
	const char	*p;

	ask(&r, EVHTTP_REQ_GET, "/signin", NULL, NULL, NULL, NULL);
	p = r.cookie + strlen(HTTP_FORM_COOKIE "=");
	snprintf(tok, sizeof(tok), "%.*s", (int)strcspn(p, ";"), p);
	snprintf(cookie, sizeof(cookie), "%s=%s", HTTP_FORM_COOKIE, tok);
	snprintf(body, sizeof(body), "n=%%2B385911234567&pin=9999&csrf=%s",
	    tok);
	ask(&r, EVHTTP_REQ_POST, "/signin", NULL, cookie, FORM, body);
	tap_ok(r.status == 401 && has(&r, "Wrong number or PIN"),
	    "a wrong PIN: 401 and the form again");
	snprintf(body, sizeof(body), "n=385911234567&pin=1234&csrf=%s", tok);
	ask(&r, EVHTTP_REQ_POST, "/signin", NULL, cookie, FORM, body);
	tap_ok(r.status == 303 && strcmp(r.location, "http://localhost/") ==
	    0 && strncmp(r.cookie, HTTP_COOKIE "=", 3) == 0 &&
	    strstr(r.cookie, "; Max-Age=2592000; HttpOnly") != NULL,
	    "the right PIN: 303 home with the session cookie (%s)",
	    r.location);
	free(r.body);
}

/* A message just sent, still queued, through its other routes. */
static void
test_message(const char *token, int64_t chr)
{
	struct resp	r = { 0 };
	char		path[96];

	snprintf(path, sizeof(path), "/p/%s/wait", token);
	ask(&r, EVHTTP_REQ_GET, path, NULL, NULL, NULL, NULL);
	tap_ok(r.status == 200 && strcmp(r.ctype, "application/json") == 0 &&
	    strcmp(r.cache, "no-store") == 0 &&
	    has(&r, "\"state\":\"queued\""),
	    "its long poll without a state answers at once: queued");
	snprintf(path, sizeof(path), "/mms/%s", token);
	ask(&r, EVHTTP_REQ_GET, path, NULL, NULL, NULL, NULL);
	tap_ok(r.status == 503 && strcmp(r.retry, "5") == 0 &&
	    has(&r, "still being made"),
	    "its MMS while queued: 503 with Retry-After");
	snprintf(path, sizeof(path), "/m/%s.gif", token);
	ask(&r, EVHTTP_REQ_GET, path, NULL, NULL, NULL, NULL);
	tap_ok(r.status == 404 && has(&r, "no such file"),
	    "its GIF before the render: 404");
	snprintf(path, sizeof(path), "/c/%" PRId64 "/preview.gif", chr);
	ask(&r, EVHTTP_REQ_GET, path, NULL, NULL, NULL, NULL);
	tap_ok(r.status == 404, "a character without a preview: 404");
	free(r.body);
}

static void
test_actions(struct wapd *w, const char *ann, const struct store_session *as,
    const char *bob, const struct store_session *bs, int64_t ann_id,
    int64_t chr)
{
	struct resp		 r = { 0 };
	struct store_message	*m;
	struct store_character	 ch;
	struct store_session	 ws;
	char			 body[256], path[96], want[64];
	const char		*t;

	snprintf(body, sizeof(body), "to=%%2B385917654321&text=Hello&csrf=%s",
	    as->csrf);
	snprintf(path, sizeof(path), "/send?c=%" PRId64, chr);
	ask(&r, EVHTTP_REQ_POST, path, NULL, ann, FORM, body);
	t = strstr(r.location, "/p/");
	m = calloc(1, sizeof(*m));
	tap_ok(r.status == 303 && t != NULL && m != NULL &&
	    store_message_get(w->store, t + 3, m) == 0 && m->sender ==
	    ann_id && m->character == chr && strcmp(m->text, "Hello") == 0 &&
	    strcmp(m->recipient, "+385917654321") == 0,
	    "send: 303 to its progress page, the message in the store");
	if (m != NULL && t != NULL)
		test_message(m->token, chr);
	snprintf(body, sizeof(body), "to=nobody&text=Hello&csrf=%s", as->csrf);
	ask(&r, EVHTTP_REQ_POST, path, NULL, ann, FORM, body);
	tap_ok(r.status == 400 && has(&r, "country code"),
	    "send to a bad address: 400 and the form again");
	if (m != NULL && t != NULL) {
		snprintf(path, sizeof(path), "/m/%s/delete", m->token);
		snprintf(body, sizeof(body), "csrf=%s", bs->csrf);
		ask(&r, EVHTTP_REQ_POST, path, NULL, bob, FORM, body);
		tap_ok(r.status == 403 && has(&r, "not yours"),
		    "a stranger deletes a message: 403, not yours");
	}
	/* A WAP session travels in the URL, and so in the redirect. */
	tap_ok(viewer_session_new(w->store, bs->user, "wap", &ws) == 0,
	    "a WAP session");
	snprintf(path, sizeof(path), "/send?c=%" PRId64 "&s=%s", chr,
	    ws.token);
	snprintf(body, sizeof(body), "to=%%2B385911234567&text=Hi&csrf=%s",
	    ws.csrf);
	ask(&r, EVHTTP_REQ_POST, path, WML, NULL, FORM, body);
	snprintf(want, sizeof(want), "?s=%s", ws.token);
	tap_ok(r.status == 302 && strncmp(r.location, "http://localhost/p/",
	    19) == 0 && strstr(r.location, want) != NULL,
	    "send from WAP: 302 to the progress page, with the session");
	snprintf(path, sizeof(path), "/c/%" PRId64 "/delete", chr);
	snprintf(body, sizeof(body), "csrf=%s", as->csrf);
	ask(&r, EVHTTP_REQ_POST, path, NULL, ann, FORM, body);
	tap_ok(r.status == 303 && strcmp(r.location, "http://localhost/c") ==
	    0 && store_character_get(w->store, chr, &ch) == STORE_NOTFOUND,
	    "the owner deletes her character: 303 to the list, gone");
	ask(&r, EVHTTP_REQ_POST, path, NULL, ann, FORM, body);
	tap_ok(r.status == 404, "deleted twice: 404");
	free(m);
	free(r.body);
}

int
main(void)
{
	static struct wapd	 w;
	struct store_session	 as, bs;
	struct sockaddr_in	 sin;
	struct conf		 c;
	socklen_t		 slen = sizeof(sin);
	struct evhttp_bound_socket *sock;
	char			 dir[] = "/tmp/lm-t-wapd-routes.XXXXXX";
	char			 err[1024], ann[128], bob[128];
	int64_t			 a, chr = -1;

	if (getenv("LIVEMAIL_WML_DIR") == NULL)
		setenv("LIVEMAIL_WML_DIR", BENCH_SRCDIR "/wml", 1);
	if (evthread_use_pthreads() == -1 || mkdtemp(dir) == NULL ||
	    (base = event_base_new()) == NULL)
		return 1;
	err[0] = '\0';
	conf_defaults(&c);
	snprintf(c.data_dir, sizeof(c.data_dir), "%s", dir);
	snprintf(c.base_url, sizeof(c.base_url), "http://localhost/");
	c.limits.rate_limits = 0;
	memset(&w, 0, sizeof(w));
	tap_ok(server_open(&w, base, &c, err, sizeof(err)) == 0,
	    "the state opens over a new store (%s)", err);
	sock = w.http ? evhttp_bind_socket_with_handle(w.http, "127.0.0.1", 0)
	    : NULL;
	tap_ok(sock != NULL && getsockname(evhttp_bound_socket_get_fd(sock),
	    (struct sockaddr *)&sin, &slen) == 0, "on a loopback port");
	if (sock == NULL)
		return tap_done();
	port = ntohs(sin.sin_port);
	a = user(w.store, "+385911234567", "1234", &as, ann, sizeof(ann));
	tap_ok(a > 0 && user(w.store, "+385917654321", "5678", &bs, bob,
	    sizeof(bob)) > 0 && (chr = character(w.store, a, "Ann", 1)) > 0,
	    "two users and a character in the store");
	test_pages();
	test_refusals(&w, ann, &as);
	test_signin();
	test_actions(&w, ann, &as, bob, &bs, a, chr);
	server_close(&w);
	event_base_free(base);
	nftw(dir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
	return tap_done();
}
