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
 * livemail-gateway(8): the midlet line protocol livemail-protocol(7) on
 * TCP (-L) and as POST /lmp on the HTTP listener (-H), and the carrier
 * side (gateway/carrier.c): the SMSC by SMPP (-S) or Kannel (-K), the
 * Kannel and MM7 hooks on a listener of their own (-C), the delivery
 * queue, mail through -M.
 */

#include <sys/resource.h>
#include <sys/socket.h>

#include <netinet/in.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/listener.h>
#include <event2/util.h>

#include <libavutil/log.h>

#include "auth.h"
#include "bucket.h"
#include "carrier.h"
#include "clock.h"
#include "cmdline.h"
#include "conf.h"
#include "daemon.h"
#include "gateway_state.h"
#include "hdrcheck.h"
#include "linep.h"
#include "linep_run.h"
#include "log.h"
#include "mask_landmark.h"
#include "mm7.h"
#include "notify.h"
#include "relisten.h"
#include "session.h"
#include "store.h"
#include "store_limit.h"
#include "valid.h"
#include "work.h"

#define GATEWAY_RESUME_MS	250	/* retry accept after EMFILE */
#define GATEWAY_RL_KEYS	100000	/* rate-limit keys held at most */
/* post-url MOs, MM7 reports, and MM7 DeliverReqs with a photo */
#define GATEWAY_CARRIER_BODY	MM7_DELIVER_MAX

static void
gateway_limits(struct gateway *gw)
{
	struct rlimit	rl;
	long		cap = gw->conf.gateway.max_sessions;

	gw->limits.max_photo = (size_t)gw->conf.limits.max_upload;
	if (gw->limits.max_photo > LINEP_PHOTO_MAX)
		gw->limits.max_photo = LINEP_PHOTO_MAX;
	gw->limits.max_text = gw->conf.limits.max_text;
	if (gw->limits.max_text > LINEP_TEXT_MAX)
		gw->limits.max_text = LINEP_TEXT_MAX;
	/* Keep descriptors for the store, logs, 503 replies and HTTP. */
	if (getrlimit(RLIMIT_NOFILE, &rl) == 0 && rl.rlim_cur !=
	    RLIM_INFINITY && (long)rl.rlim_cur - SERVER_FD_RESERVE < cap)
		cap = (long)rl.rlim_cur - SERVER_FD_RESERVE;
	gw->max_sessions = cap < 1 ? 1 : (int)cap;
}

/* Accepting, pausing on EMFILE. */

static void
gateway_listeners(struct gateway *gw, int on)
{
	if (gw->lst != NULL)
		(on ? evconnlistener_enable : evconnlistener_disable)(gw->lst);
	if (gw->http_lst != NULL)
		(on ? evconnlistener_enable : evconnlistener_disable)
		    (gw->http_lst);
	if (gw->carrier_lst != NULL)
		(on ? evconnlistener_enable : evconnlistener_disable)
		    (gw->carrier_lst);
}

static void
gateway_resume(evutil_socket_t fd, short ev, void *arg)
{
	struct gateway	*gw = arg;

	(void)fd;
	(void)ev;
	if (!gw->accept_paused || gw->stopping)
		return;
	gw->accept_paused = 0;
	gateway_listeners(gw, 1);
	log_info("- gateway accept-resumed sessions=%d", gw->nsessions);
}

/*
 * evhttp owns its listener's callback argument, so the HTTP listener's
 * error callback finds the (one) gateway here.
 */
static struct gateway	*gateway_self;

static void
gateway_accept_error(struct evconnlistener *l, void *arg)
{
	struct gateway	*gw = gateway_self;
	struct timeval	 tv = { 0, GATEWAY_RESUME_MS * 1000 };
	int		 e = EVUTIL_SOCKET_ERROR();

	(void)l;
	(void)arg;
	if (e != EMFILE && e != ENFILE && e != ENOBUFS && e != ENOMEM) {
		log_warnx("- gateway accept-error reason=\"%s\"", strerror(e));
		return;
	}
	/*
	 * Out of descriptors: the connection stays in the backlog, so a
	 * level-triggered listener would spin. Pause until a session ends
	 * or a moment passes.
	 */
	if (!gw->accept_paused)
		log_warnx("- gateway accept-paused reason=\"%s\" sessions=%d",
		    strerror(e), gw->nsessions);
	gw->accept_paused = 1;
	gateway_listeners(gw, 0);
	evtimer_add(gw->ev_resume, &tv);
}

static void
gateway_accept(struct evconnlistener *l, evutil_socket_t fd,
    struct sockaddr *sa, int salen, void *arg)
{
	static const char	 busy[] = "ERR 503 busy\r\n";
	struct gateway		*gw = arg;

	(void)l;
	if (gw->nsessions >= gw->max_sessions || gw->stopping) {
		/* #6 3: 503 busy; one write to a fresh socket cannot block. */
		if (write(fd, busy, sizeof(busy) - 1) == -1)
			(void)0;
		evutil_closesocket(fd);
		log_debug("- gateway busy sessions=%d", gw->nsessions);
		return;
	}
	(void)session_new_tcp(gw, fd, sa, salen);
}

static void
gateway_session_gone(struct gateway *gw)
{
	if (gw->accept_paused)
		gateway_resume(-1, 0, gw);
	if (gw->stopping && gw->nsessions == 0 && carrier_idle(gw))
		event_active(gw->ev_stop, EV_TIMEOUT, 0);
}

/* HTTP: POST /lmp, the line protocol over HTTP. */

static void
gateway_http_reply(struct evhttp_request *req, int code, const char *reason,
    const char *body)
{
	carrier_http_text(req, code, reason, "text/plain; charset=utf-8",
	    NULL, body);
}

/*
 * A request framed two ways (two Content-Length, or one with
 * Transfer-Encoding: RFC 9112 §6.3) is refused whole, and the
 * connection closed so that what follows is never read as a request.
 */
static int
gateway_http_framed(struct evhttp_request *req)
{
	char	err[128];

	if (hdrcheck_framing(evhttp_request_get_input_headers(req), err,
	    sizeof(err)) == 0)
		return 1;
	log_warnx("- gateway http-refused code=400 reason=\"%s\"", err);
	evhttp_add_header(evhttp_request_get_output_headers(req),
	    "Connection", "close");
	gateway_http_reply(req, 400, "Bad Request", "ERR 400 bad framing\r\n");
	return 0;
}

static void
gateway_http_lmp(struct evhttp_request *req, void *arg)
{
	struct gateway	*gw = arg;

	if (!gateway_http_framed(req))
		return;
	if (evhttp_request_get_command(req) != EVHTTP_REQ_POST) {
		evhttp_add_header(evhttp_request_get_output_headers(req),
		    "Allow", "POST");
		gateway_http_reply(req, 405, "Method Not Allowed",
		    "ERR 400 POST request lines to /lmp\r\n");
		return;
	}
	if (gw->nsessions >= gw->max_sessions || gw->stopping ||
	    session_new_http(gw, req) == -1)
		gateway_http_reply(req, 503, "Service Unavailable",
		    "ERR 503 busy\r\n");
}

/* Everything else, the carrier's hooks too: they are on -C only. */
static void
gateway_http_other(struct evhttp_request *req, void *arg)
{
	(void)arg;
	if (gateway_http_framed(req))
		gateway_http_reply(req, 404, "Not Found", "not found\n");
}

/* Notifications, the tick, tokens. */

static void
gateway_notify(evutil_socket_t fd, short ev, void *arg)
{
	struct gateway	*gw = arg;
	char		 buf[NOTIFY_MSG_MAX + 1];
	const char	*why;
	int		 i, n;

	(void)ev;
	for (i = 0; i < 1024 && (n = notify_recv(fd, buf, sizeof(buf))) > 0;
	    i++) {
		buf[strcspn(buf, " \r\n")] = '\0';
		if (valid_id(buf, &why))
			session_wake(gw, buf);
	}
	/* A message became ready or an SMS was queued: deliveries. */
	if (i > 0)
		carrier_kick(gw);
}

/*
 * PostgreSQL: the wake-ups of every host (store.h's channels), as the
 * notify socket's datagrams are on one: a message ready or failed
 * wakes its WAITs, it or a queued MT the carrier's queue.
 */
static int
gateway_listen_open(void *arg)
{
	struct gateway	*gw = arg;
	char		 err[512];
	int		 fd;

	if ((gw->listen_store = store_open(gw->db_path, err,
	    sizeof(err))) == NULL)
		return -1;
	if ((fd = store_listen(gw->listen_store, STORE_CHAN_MESSAGE)) < 0 ||
	    store_listen(gw->listen_store, STORE_CHAN_MT) < 0) {
		store_close(gw->listen_store);
		gw->listen_store = NULL;
		return -1;
	}
	return fd;
}

static int
gateway_listen_read(void *arg)
{
	struct gateway	*gw = arg;
	char		 chan[32], buf[NOTIFY_MSG_MAX];
	const char	*why;
	int		 i, n = 0;

	for (i = 0; i < 1024 && (n = store_notify_next(gw->listen_store,
	    chan, sizeof(chan), buf, sizeof(buf))) == 1; i++)
		if (strcmp(chan, STORE_CHAN_MESSAGE) == 0 &&
		    valid_id(buf, &why))
			session_wake(gw, buf);
	if (i > 0)
		carrier_kick(gw);
	if (n == -1)
		log_warnx("- gateway listen-lost reason=\"%s\"",
		    store_errmsg(gw->listen_store));
	return n == -1 ? -1 : 0;
}

static void
gateway_listen_close(void *arg)
{
	struct gateway	*gw = arg;

	store_close(gw->listen_store);
	gw->listen_store = NULL;
}

/* Listening again: what was missed meanwhile is looked up now. */
static void
gateway_listen_again(void *arg)
{
	struct gateway	*gw = arg;

	log_info("- gateway listen-again");
	carrier_kick(gw);
	gw->hooks.poll(gw);
}

static const struct relisten_ops gateway_listen_ops = {
	gateway_listen_open, gateway_listen_read, gateway_listen_close,
	gateway_listen_again
};

struct gateway_purge {
	struct pool_job	w;
	int		logins;	/* the hourly purge of login tokens too */
};

/*
 * The limiter's spent counts every minute, as livemail-wapd does, so a
 * gateway alone (no wapd on the store) keeps the table small; login
 * tokens every hour.
 */
static void
gateway_purge_run(struct pool_job *w, void *ctx)
{
	struct gateway_purge	*p = (struct gateway_purge *)w;

	(void)store_limit_purge(ctx);
	(void)store_user_unproved_purge(ctx, 86400);	/* as wapd */
	if (p->logins)
		(void)store_login_purge(ctx);
}

static void
gateway_purge_done(struct pool_job *w)
{
	free(w);
}

static void
gateway_tick(evutil_socket_t fd, short ev, void *arg)
{
	struct gateway	*gw = arg;
	struct gateway_purge	*p;
	int		 listening;

	(void)fd;
	(void)ev;
	gw->ticks++;
	/*
	 * Listening (PostgreSQL), WAITs and the queue are woken: the store
	 * is asked only for a safety net (or a retry that comes due).
	 */
	listening = relisten_up(gw->listen);
	if (!listening || gw->ticks % SERVER_SAFETY_S == 0)
		session_tick(gw);
	carrier_tick(gw, listening);
	if (gw->ticks % 60 == 0)
		bucket_expire(gw->rl, clock_mono_ms() / 1000);
	if (gw->ticks % 60 == 1 && (p = malloc(sizeof(*p))) != NULL) {
		p->logins = gw->ticks % 3600 == 1;
		if (pool_submit(gw->db, &p->w, gateway_purge_run,
		    gateway_purge_done) == -1)
			free(p);
	}
}

/* Start-up. */

/*
 * The daemon's own flags: each sets one key of [gateway] over the file
 * (livemail-gateway(8), livemail.conf(5)).
 */
static const struct gateway_opt {
	int		 ch;
	const char	*key;
} gateway_flags[GATEWAY_NFLAGS] = {
	{ 'L', "listen" }, { 'H', "http-listen" }, { 'S', "smpp" },
	{ 'K', "kannel" }, { 'M', "smtp" }, { 'C', "carrier-listen" },
};

static int
gateway_flag(void *arg, int ch, const char *optarg)
{
	struct gateway	*gw = arg;
	size_t		 i;

	for (i = 0; i < GATEWAY_NFLAGS; i++)
		if (gateway_flags[i].ch == ch) {
			gw->flags[i] = optarg;
			return 0;
		}
	return -1;
}

static int
gateway_apply(void *arg, struct conf *c, char *err, size_t errlen)
{
	struct gateway	*gw = arg;
	char		 why[512];
	size_t		 i;

	for (i = 0; i < GATEWAY_NFLAGS; i++)
		if (gw->flags[i] != NULL && conf_set_key(c, "gateway",
		    gateway_flags[i].key, gw->flags[i], why,
		    sizeof(why)) == -1) {
			snprintf(err, errlen, "-%c %s: %s", gateway_flags[i].ch,
			    gw->flags[i], why);
			return -1;
		}
	return 0;
}

static int
gateway_bind_line(struct gateway *gw, const struct conf_listen *l, char *err,
    size_t errlen)
{
	struct evutil_addrinfo	 hints, *ai = NULL;
	char			 port[16];

	memset(&hints, 0, sizeof(hints));
	hints.ai_family = AF_UNSPEC;
	hints.ai_socktype = SOCK_STREAM;
	hints.ai_flags = EVUTIL_AI_PASSIVE | EVUTIL_AI_NUMERICSERV;
	snprintf(port, sizeof(port), "%d", l->port);
	if (evutil_getaddrinfo(l->host, port, &hints, &ai) != 0 ||
	    ai == NULL) {
		snprintf(err, errlen, "cannot resolve %s", l->host);
		return -1;
	}
	gw->lst = evconnlistener_new_bind(gw->base, gateway_accept, gw,
	    LEV_OPT_CLOSE_ON_FREE | LEV_OPT_REUSEABLE | LEV_OPT_CLOSE_ON_EXEC,
	    1024, ai->ai_addr, (int)ai->ai_addrlen);
	evutil_freeaddrinfo(ai);
	if (gw->lst == NULL) {
		snprintf(err, errlen, "cannot listen on %s:%d: %s", l->host,
		    l->port, strerror(errno));
		return -1;
	}
	evconnlistener_set_error_cb(gw->lst, gateway_accept_error);
	return 0;
}

static int
gateway_bind_http(struct gateway *gw, const struct conf_listen *l, char *err,
    size_t errlen)
{
	struct evhttp_bound_socket	*bs;
	const struct conf		*c = &gw->conf;

	if ((gw->http = evhttp_new(gw->base)) == NULL) {
		snprintf(err, errlen, "evhttp_new failed");
		return -1;
	}
	/* A body holds request lines and at most one photo. */
	evhttp_set_max_body_size(gw->http, (ev_ssize_t)gw->limits.max_photo +
	    64 * 1024);
	evhttp_set_max_headers_size(gw->http, 8192);
	/* Long enough for WAIT's longest wait. */
	evhttp_set_timeout(gw->http, c->gateway.line_timeout >
	    LINEP_WAIT_MAX + 10 ? c->gateway.line_timeout :
	    LINEP_WAIT_MAX + 10);
	evhttp_set_allowed_methods(gw->http, EVHTTP_REQ_GET |
	    EVHTTP_REQ_POST | EVHTTP_REQ_HEAD | EVHTTP_REQ_PUT |
	    EVHTTP_REQ_DELETE | EVHTTP_REQ_OPTIONS);
	evhttp_set_cb(gw->http, "/lmp", gateway_http_lmp, gw);
	evhttp_set_gencb(gw->http, gateway_http_other, gw);
	if ((bs = evhttp_bind_socket_with_handle(gw->http, l->host,
	    (ev_uint16_t)l->port)) == NULL) {
		snprintf(err, errlen, "cannot listen on %s:%d", l->host,
		    l->port);
		return -1;
	}
	gw->http_lst = evhttp_bound_socket_get_listener(bs);
	evconnlistener_set_error_cb(gw->http_lst, gateway_accept_error);
	return 0;
}

/*
 * -C: the carrier's listener, apart from the phones' -H: Kannel's
 * sms-service and dlr-url, the MMSC's MM7 requests. Small bodies (an MO
 * of post-url, an MM7 DeliveryReportReq), short timeouts.
 */
static int
gateway_bind_carrier(struct gateway *gw, const struct conf_listen *l,
    char *err, size_t errlen)
{
	struct evhttp_bound_socket	*bs;

	if ((gw->carrier_http = evhttp_new(gw->base)) == NULL) {
		snprintf(err, errlen, "evhttp_new failed");
		return -1;
	}
	evhttp_set_max_body_size(gw->carrier_http, GATEWAY_CARRIER_BODY);
	evhttp_set_max_headers_size(gw->carrier_http, 8192);
	evhttp_set_timeout(gw->carrier_http, 30);
	evhttp_set_allowed_methods(gw->carrier_http, EVHTTP_REQ_GET |
	    EVHTTP_REQ_POST | EVHTTP_REQ_HEAD);
	evhttp_set_gencb(gw->carrier_http, carrier_http_dispatch, gw);
	if ((bs = evhttp_bind_socket_with_handle(gw->carrier_http, l->host,
	    (ev_uint16_t)l->port)) == NULL) {
		snprintf(err, errlen, "cannot listen on %s:%d (-C)", l->host,
		    l->port);
		return -1;
	}
	gw->carrier_lst = evhttp_bound_socket_get_listener(bs);
	evconnlistener_set_error_cb(gw->carrier_lst, gateway_accept_error);
	return 0;
}

static void	gateway_finish(evutil_socket_t, short, void *);

static int
gateway_start(void *arg, struct event_base *base, struct conf *c, char *err,
    size_t errlen)
{
	struct gateway	*gw = arg;
	struct store	*s;
	struct rlimit	 rl;
	struct timeval	 tick = { SERVER_POLL_MS / 1000,
			    (SERVER_POLL_MS % 1000) * 1000 };
	char		 why[512];

	gw->conf = *c;
	gw->base = base;
	gw->notify_fd = -1;
	gateway_self = gw;
	gw->hooks.session_gone = gateway_session_gone;
	gw->hooks.run = linep_run;
	gw->hooks.http_token = linep_run_http_token;
	gw->hooks.poll = linep_run_poll;
	TAILQ_INIT(&gw->sessions);
	TAILQ_INIT(&gw->waiters);
	av_log_set_level(AV_LOG_QUIET);
	if (auth_init() == -1) {
		snprintf(err, errlen, "libsodium initialisation failed");
		return -1;
	}
	/* As many descriptors as we may: the session cap needs them. */
	if (getrlimit(RLIMIT_NOFILE, &rl) == 0 && rl.rlim_cur < rl.rlim_max) {
		rl.rlim_cur = rl.rlim_max;
		(void)setrlimit(RLIMIT_NOFILE, &rl);
	}
	gateway_limits(gw);

	cmdline_db_path(c, gw->db_path, sizeof(gw->db_path));
	if ((s = store_open(gw->db_path, err, errlen)) == NULL)
		return -1;
	store_close(s);
	/* database-pool: a thread a connection (livemail.conf(5)). */
	if ((gw->db = work_pool_new(base, gw->conf.database_pool, gw->db_path,
	    SERVER_DB_PENDING, err, errlen)) == NULL ||
	    (gw->cpu = work_pool_new(base, SERVER_CPU_THREADS, NULL,
	    SERVER_CPU_PENDING, err, errlen)) == NULL)
		return -1;
	if ((gw->rl = bucket_new(GATEWAY_RL_KEYS, SERVER_RL_KEY_MAX)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}

	/* WAIT wakes on a datagram from whoever changes a message. */
	notify_dir(c->data_dir, gw->notify_dir, sizeof(gw->notify_dir));
	gw->notify_fd = notify_listen(gw->notify_dir, "gateway",
	    gw->notify_path, sizeof(gw->notify_path), why, sizeof(why));
	if (gw->notify_fd == -1)
		log_warnx("- gateway notify-off reason=\"%s\" poll=%dms", why,
		    SERVER_POLL_MS);
	else if ((gw->ev_notify = event_new(base, gw->notify_fd,
	    EV_READ | EV_PERSIST, gateway_notify, gw)) == NULL ||
	    event_add(gw->ev_notify, NULL) == -1) {
		snprintf(err, errlen, "event_new failed");
		return -1;
	}

	if (strncmp(gw->db_path, "postgres", 8) == 0 &&
	    (gw->listen = relisten_new(base, &gateway_listen_ops, gw)) ==
	    NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}

	if (gateway_bind_line(gw, &c->gateway.line_listen, err, errlen) == -1 ||
	    gateway_bind_http(gw, &c->gateway.http_listen, err, errlen) == -1 ||
	    gateway_bind_carrier(gw, &c->gateway.carrier_listen, err,
	    errlen) == -1)
		return -1;
	if ((gw->ev_resume = evtimer_new(base, gateway_resume, gw)) == NULL ||
	    (gw->ev_stop = evtimer_new(base, gateway_finish, gw)) == NULL ||
	    (gw->ev_tick = event_new(base, -1, EV_PERSIST, gateway_tick,
	    gw)) == NULL || event_add(gw->ev_tick, &tick) == -1) {
		snprintf(err, errlen, "event_new failed");
		return -1;
	}
	if (carrier_start(gw, err, errlen) == -1)
		return -1;
	/* The landmark model (~95 MB) now, not on the first photo. */
	if (mask_landmark_preload("gateway") == -1)
		log_warnx("- gateway landmark-preload-off reason=\"no thread\"");
	log_info("- gateway listening line=%s:%d http=%s:%d carrier=%s:%d "
	    "sessions=%d", c->gateway.line_listen.host,
	    c->gateway.line_listen.port, c->gateway.http_listen.host,
	    c->gateway.http_listen.port, c->gateway.carrier_listen.host,
	    c->gateway.carrier_listen.port, gw->max_sessions);
	return 0;
}

static void
gateway_reload(void *arg, const struct conf *c)
{
	struct gateway	*gw = arg;

	/* Timeouts and limits apply from now on; listeners stay. */
	gw->conf = *c;
	gateway_limits(gw);
	carrier_reload(gw);
}

/* Everything has ended, or the time to finish is up. */
static void
gateway_finish(evutil_socket_t fd, short ev, void *arg)
{
	struct gateway	*gw = arg;

	(void)fd;
	(void)ev;
	if (gw->finished++)
		return;
	log_info("- gateway finished sessions=%d", gw->nsessions);
	carrier_free(gw);
	/* Completions run here; new work is refused with 503. */
	pool_free(gw->db);
	pool_free(gw->cpu);
	gw->db = gw->cpu = NULL;
	if (gw->http != NULL)
		evhttp_free(gw->http);
	gw->http = NULL;
	gw->http_lst = NULL;
	if (gw->carrier_http != NULL)
		evhttp_free(gw->carrier_http);
	gw->carrier_http = NULL;
	gw->carrier_lst = NULL;
	if (gw->ev_notify != NULL)
		event_free(gw->ev_notify);
	relisten_free(gw->listen);
	gw->listen = NULL;
	notify_close(gw->notify_fd, gw->notify_path);
	event_free(gw->ev_tick);
	event_free(gw->ev_resume);
	bucket_free(gw->rl);
	/* Freeing the running event is allowed: it is not run again. */
	event_free(gw->ev_stop);
	daemon_exit(gw->base);
}

static void
gateway_stop(void *arg)
{
	struct gateway	*gw = arg;
	struct timeval	 tv = { SERVER_STOP_MS / 1000, 0 };

	gw->stopping = 1;
	if (gw->lst != NULL)
		evconnlistener_free(gw->lst);
	gw->lst = NULL;
	if (gw->http_lst != NULL)
		evconnlistener_disable(gw->http_lst);
	if (gw->carrier_lst != NULL)
		evconnlistener_disable(gw->carrier_lst);
	/* Finish what is in flight (a SEND commits), then close. */
	session_shutdown_all(gw);
	carrier_stop(gw);
	if (gw->nsessions == 0 && carrier_idle(gw))
		event_active(gw->ev_stop, EV_TIMEOUT, 0);
	else
		evtimer_add(gw->ev_stop, &tv);
}

int
main(int argc, char *argv[])
{
	static const struct daemon_ops ops = {
		.name = "livemail-gateway",
		.opts = "L:H:S:K:M:C:",
		.usage = "[-C address:port] [-H address:port] [-K sendsms-url] "
		    "[-L address:port] [-M smtp://host:port] [-S smpp://...]",
		.flag = gateway_flag,
		.apply = gateway_apply,
		.start = gateway_start,
		.reload = gateway_reload,
		.stop = gateway_stop,
	};
	struct gateway	gw;

	memset(&gw, 0, sizeof(gw));
	return daemon_main(&ops, &gw, argc, argv);
}
