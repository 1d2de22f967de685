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
 * The progress page's long poll: GET /p/TOKEN/wait parks the request
 * until the message leaves the state the page shows. renderd posts
 * each message it changes to the notify folder (core/base/notify.h), which
 * wakes the waiters of that token at once; the store is also polled
 * each second, for progress renderd does not announce and for lost
 * datagrams. On PostgreSQL one LISTEN connection carries every change
 * (lm_message, lm_progress) and the page cache's generation
 * (lm_generation): while it is up nothing is polled, a waiter is looked
 * at when its message changes or its time is up.
 */

#include <sys/queue.h>

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <event2/event.h>
#include <event2/http.h>

#include "http.h"
#include "log.h"
#include "longpoll.h"
#include "notify.h"
#include "page.h"
#include "relisten.h"
#include "reply.h"
#include "route.h"
#include "store.h"

#define LONGPOLL_MAX	1024	/* waiters at once: then 503 */
#define LONGPOLL_WAIT	20	/* seconds at most, below evhttp's timeout */

struct longpoll_waiter {
	TAILQ_ENTRY(longpoll_waiter)	 entry;
	struct wreq			*wr;
	char				 token[STORE_TOKEN_MAX];
	int				 state, progress;
	time_t				 deadline;
};

TAILQ_HEAD(longpoll_list, longpoll_waiter);

struct longpoll {
	struct wapd		*w;
	struct longpoll_list	 waiters;
	size_t			 n;
	int			 fd;
	char			 path[CONF_PATH + 64];
	struct event		*ev;
	struct relisten		*listen;	/* PostgreSQL: LISTEN */
	struct store		*ls;
	struct store_message	 m;		/* scratch, for the loop */
};

static const char *longpoll_states[] = {
	[STORE_MSG_QUEUED] = "queued",
	[STORE_MSG_RENDERING] = "rendering",
	[STORE_MSG_READY] = "ready",
	[STORE_MSG_FAILED] = "failed",
};

static const char *
longpoll_state_name(int state)
{
	return state >= 0 && state <= STORE_MSG_FAILED ?
	    longpoll_states[state] : "failed";
}

/* RFC 8259 string contents: quotes, backslashes, control characters. */
static void
longpoll_json_str(char *buf, size_t len, const char *s)
{
	size_t	o = 0;

	for (; *s != '\0' && o + 7 < len; s++) {
		if (*s == '"' || *s == '\\') {
			buf[o++] = '\\';
			buf[o++] = *s;
		} else if ((unsigned char)*s < 0x20)
			o += (size_t)snprintf(buf + o, len - o, "\\u%04x",
			    (unsigned char)*s);
		else
			buf[o++] = *s;
	}
	buf[o] = '\0';
}

static void
longpoll_answer(struct wreq *wr, const struct store_message *m)
{
	char	body[STORE_REASON_MAX * 6 + CONF_STR * 6 + 256];
	char	reason[STORE_REASON_MAX * 6 + 8], base[CONF_STR * 6 + 8];
	int	n;

	longpoll_json_str(reason, sizeof(reason), m->reason);
	longpoll_json_str(base, sizeof(base), wr->w->base_url);
	n = snprintf(body, sizeof(body), "{\"state\":\"%s\",\"progress\":%d,"
	    "\"reason\":\"%s\",\"message\":\"%s/m/%s\"}\n",
	    longpoll_state_name(m->state), m->progress, reason, base,
	    m->token);
	if (n < 0 || (size_t)n >= sizeof(body))
		n = snprintf(body, sizeof(body), "{\"state\":\"%s\"}\n",
		    longpoll_state_name(m->state));
	reply_type(wr, 200, "application/json", "no-store", body,
	    (size_t)n);
}

static void
longpoll_error(struct wreq *wr, int status, const char *what)
{
	char	body[128];
	int	n;

	n = snprintf(body, sizeof(body), "{\"error\":\"%s\"}\n", what);
	reply_type(wr, status, "application/json", "no-store", body,
	    (size_t)n);
}

/* Has the message left what the waiter saw? */
static int
longpoll_changed(const struct longpoll_waiter *lw,
    const struct store_message *m)
{
	return (int)m->state != lw->state || m->progress != lw->progress ||
	    m->state == STORE_MSG_READY || m->state == STORE_MSG_FAILED;
}

static void
longpoll_remove(struct longpoll *lp, struct longpoll_waiter *lw)
{
	TAILQ_REMOVE(&lp->waiters, lw, entry);
	lp->n--;
	free(lw);
}

/*
 * Look at the store for waiter lw: answer when its message changed (or
 * went), or when its time is up (force). 1 if answered and removed.
 */
static int
longpoll_check(struct longpoll *lp, struct longpoll_waiter *lw, int force,
    const char *why)
{
	struct wreq	*wr = lw->wr;
	int		 rv;

	rv = store_message_get(lp->w->store, lw->token, &lp->m);
	if (rv == STORE_NOTFOUND) {
		longpoll_remove(lp, lw);
		longpoll_error(wr, 404, "no such message");
		return 1;
	}
	if (rv != 0 && !force)
		return 0;
	if (rv != 0) {
		longpoll_remove(lp, lw);
		longpoll_error(wr, 503, "try again");
		return 1;
	}
	if (!force && !longpoll_changed(lw, &lp->m))
		return 0;
	log_debug("%" PRIu64 " wapd wait-done why=%s state=%s progress=%d",
	    wr->id, why, longpoll_state_name(lp->m.state), lp->m.progress);
	longpoll_remove(lp, lw);
	longpoll_answer(wr, &lp->m);
	return 1;
}

/* A message changed: its waiters look again. */
static void
longpoll_token(struct longpoll *lp, char *buf)
{
	struct longpoll_waiter	*lw, *next;

	buf[strcspn(buf, " \r\n")] = '\0';
	if (!page_token_ok(buf))
		return;
	for (lw = TAILQ_FIRST(&lp->waiters); lw != NULL; lw = next) {
		next = TAILQ_NEXT(lw, entry);
		if (strcmp(lw->token, buf) == 0)
			longpoll_check(lp, lw, 0, "notify");
	}
}

static void
longpoll_notified(evutil_socket_t fd, short ev, void *arg)
{
	struct longpoll		*lp = arg;
	char			 buf[NOTIFY_MSG_MAX + 1];
	int			 i, n;

	(void)ev;
	for (i = 0; i < 1024 && (n = notify_recv(fd, buf, sizeof(buf))) > 0;
	    i++)
		longpoll_token(lp, buf);
}

/* PostgreSQL: a message ready or failed on any host (lm_message). */
static int
longpoll_listen_open(void *arg)
{
	struct longpoll	*lp = arg;
	char		 err[512];
	int		 fd;

	if ((lp->ls = store_open(lp->w->db_path, err, sizeof(err))) == NULL)
		return -1;
	if ((fd = store_listen(lp->ls, STORE_CHAN_MESSAGE)) < 0 ||
	    store_listen(lp->ls, STORE_CHAN_PROGRESS) < 0 ||
	    store_listen(lp->ls, STORE_CHAN_GENERATION) < 0) {
		store_close(lp->ls);
		lp->ls = NULL;
		return -1;
	}
	lp->w->listening = 1;
	lp->w->gen_live = 0;
	return fd;
}

static int
longpoll_listen_read(void *arg)
{
	struct longpoll	*lp = arg;
	char		 chan[32], buf[NOTIFY_MSG_MAX + 1];
	int		 i, n = 0;

	for (i = 0; i < 1024 && (n = store_notify_next(lp->ls, chan,
	    sizeof(chan), buf, sizeof(buf))) == 1; i++) {
		if (strcmp(chan, STORE_CHAN_GENERATION) == 0)
			lp->w->gen_live = 0;	/* the next page asks */
		else
			longpoll_token(lp, buf);
	}
	if (n == -1)
		log_warnx("- wapd listen-lost reason=\"%s\"",
		    store_errmsg(lp->ls));
	return n == -1 ? -1 : 0;
}

static void
longpoll_listen_close(void *arg)
{
	struct longpoll	*lp = arg;

	store_close(lp->ls);
	lp->ls = NULL;
	lp->w->listening = lp->w->gen_live = 0;
}

/* Listening again: what changed meanwhile is looked up now. */
static void
longpoll_listen_again(void *arg)
{
	struct longpoll		*lp = arg;
	struct longpoll_waiter	*lw, *next;

	for (lw = TAILQ_FIRST(&lp->waiters); lw != NULL; lw = next) {
		next = TAILQ_NEXT(lw, entry);
		longpoll_check(lp, lw, 0, "again");
	}
}

static const struct relisten_ops longpoll_listen_ops = {
	longpoll_listen_open, longpoll_listen_read, longpoll_listen_close,
	longpoll_listen_again
};

struct longpoll *
longpoll_new(struct wapd *w)
{
	struct longpoll	*lp;
	char		 err[512];

	if ((lp = calloc(1, sizeof(*lp))) == NULL)
		return NULL;
	lp->w = w;
	TAILQ_INIT(&lp->waiters);
	/* Without the socket the waiters still see the store each second. */
	lp->fd = notify_listen(w->notify_dir, "wapd", lp->path,
	    sizeof(lp->path), err, sizeof(err));
	if (lp->fd == -1)
		log_warnx("- wapd notify-off reason=\"%s\" poll=1s", err);
	else if ((lp->ev = event_new(w->base, lp->fd, EV_READ | EV_PERSIST,
	    longpoll_notified, lp)) == NULL || event_add(lp->ev, NULL) == -1) {
		log_warnx("- wapd notify-off reason=\"event_new failed\"");
		if (lp->ev != NULL)
			event_free(lp->ev);
		lp->ev = NULL;
		notify_close(lp->fd, lp->path);
		lp->fd = -1;
	}
	if (strncmp(w->db_path, "postgres", 8) == 0)
		lp->listen = relisten_new(w->base, &longpoll_listen_ops, lp);
	return lp;
}

/* A state name and a percentage from the query, as the page saw them. */
static int
longpoll_seen(struct wreq *wr, int *state, int *progress)
{
	const char	*s = evhttp_find_header(&wr->query, "state");
	const char	*p = evhttp_find_header(&wr->query, "progress");
	int		 i;

	*state = -1;
	*progress = -1;
	if (s == NULL)
		return -1;
	for (i = 0; i <= STORE_MSG_FAILED; i++)
		if (strcmp(s, longpoll_states[i]) == 0)
			*state = i;
	if (p != NULL && strlen(p) <= 3 && strspn(p, "0123456789") ==
	    strlen(p) && *p != '\0')
		*progress = atoi(p);
	return *state == -1 ? -1 : 0;
}

static void
longpoll_get(struct wreq *wr, const char *token, const char *ext)
{
	struct wapd		*w = wr->w;
	struct longpoll		*lp = w->longpoll;
	struct longpoll_waiter	*lw;
	time_t			 now = time(NULL);
	int			 state, progress, wait;

	(void)ext;
	if (store_message_get(w->store, token, &lp->m) != 0 ||
	    reply_hidden(wr, &lp->m)) {
		longpoll_error(wr, 404, "no such message");
		return;
	}
	/* A page that says nothing, or is behind, gets the news now. */
	if (longpoll_seen(wr, &state, &progress) == -1 || w->stopping ||
	    (int)lp->m.state != state || lp->m.progress != progress ||
	    lp->m.state == STORE_MSG_READY || lp->m.state == STORE_MSG_FAILED) {
		longpoll_answer(wr, &lp->m);
		return;
	}
	if (lp->n >= LONGPOLL_MAX || (lw = calloc(1, sizeof(*lw))) == NULL) {
		log_info("%" PRIu64 " wapd wait-refused waiters=%zu", wr->id,
		    lp->n);
		longpoll_error(wr, 503, "busy");
		return;
	}
	/* Answer before evhttp's own timeout could close the connection. */
	wait = w->conf.wapd.timeout - 2;
	if (wait > LONGPOLL_WAIT)
		wait = LONGPOLL_WAIT;
	if (wait < 1)
		wait = 1;
	lw->wr = wr;
	snprintf(lw->token, sizeof(lw->token), "%s", token);
	lw->state = state;
	lw->progress = progress;
	lw->deadline = now + wait;
	TAILQ_INSERT_TAIL(&lp->waiters, lw, entry);
	lp->n++;
	log_debug("%" PRIu64 " wapd wait token=%.6s... state=%s progress=%d "
	    "waiters=%zu", wr->id, token, longpoll_state_name(state), progress,
	    lp->n);
}

void
longpoll_tick(struct longpoll *lp, time_t now)
{
	struct longpoll_waiter	*lw, *next;

	if (lp == NULL)
		return;
	for (lw = TAILQ_FIRST(&lp->waiters); lw != NULL; lw = next) {
		next = TAILQ_NEXT(lw, entry);
		/* Listening, a waiter is woken: only its time is kept here. */
		if (!lp->w->listening || now >= lw->deadline)
			longpoll_check(lp, lw, now >= lw->deadline, "poll");
	}
}

void
longpoll_drain(struct longpoll *lp)
{
	if (lp != NULL && lp->ls != NULL && longpoll_listen_read(lp) == -1)
		lp->w->gen_live = 0;	/* lost: relisten sees it next */
}

void
longpoll_stop(struct longpoll *lp)
{
	struct longpoll_waiter	*lw;

	if (lp == NULL)
		return;
	while ((lw = TAILQ_FIRST(&lp->waiters)) != NULL)
		longpoll_check(lp, lw, 1, "stop");
}

void
longpoll_free(struct longpoll *lp)
{
	if (lp == NULL)
		return;
	longpoll_stop(lp);
	relisten_free(lp->listen);
	if (lp->ev != NULL)
		event_free(lp->ev);
	if (lp->fd != -1)
		notify_close(lp->fd, lp->path);
	free(lp);
}

/* livemail-wapd(8), URLS: the progress page's long poll. */
const struct route longpoll_routes[] = {
	{ ROUTE_GET, "/p/", ROUTE_ARG_TOKEN, "/wait", 0, longpoll_get },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
