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
 * Line protocol sessions (gateway/session.h): framing with a length
 * limit, the state machine with its one timeout, the 10-errors rule,
 * photo bodies, WAIT's parking, and the two transports.
 */

#include <sys/socket.h>

#include <arpa/inet.h>
#include <netinet/in.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "bucket.h"
#include "clock.h"
#include "gateway_state.h"
#include "linep.h"
#include "log.h"
#include "session.h"

static void	session_pump(struct session *);
static void	session_kill(struct session *, const char *);
static void	session_arm(struct session *);
static void	session_resume(struct session *);

void
session_state(struct session *ses, enum linep_state st)
{
	if (ses->ses_state == st)
		return;
	log_debug(SES_FMT " linep state from=%s to=%s", SES_ARGS(ses),
	    linep_state_name(ses->ses_state), linep_state_name(st));
	ses->ses_state = st;
}

static int
session_commands(const struct session *ses)
{
	return ses->ses_state == LINEP_STATE_ANON ||
	    ses->ses_state == LINEP_STATE_USER;
}

/* Replies. */

static void	session_line(struct session *, const char *, ...)
		    __attribute__((format(printf, 2, 3)));

static void
session_line(struct session *ses, const char *fmt, ...)
{
	va_list	ap;

	if (ses->ses_out == NULL)
		return;
	va_start(ap, fmt);
	evbuffer_add_vprintf(ses->ses_out, fmt, ap);
	va_end(ap);
	evbuffer_add(ses->ses_out, "\r\n", 2);
}

void
session_ok(struct session *ses, const char *fmt, ...)
{
	char	buf[LINEP_LINE_MAX];
	va_list	ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof(buf), fmt, ap);
	va_end(ap);
	ses->ses_errors = 0;
	session_line(ses, "OK%s%s", buf[0] ? " " : "", buf);
}

void
session_error(struct session *ses, int code, const char *fmt, ...)
{
	char	buf[LINEP_LINE_MAX];
	va_list	ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof(buf), fmt, ap);
	va_end(ap);
	session_line(ses, "ERR %03d %s", code, buf);
	log_debug(SES_FMT " linep error code=%d", SES_ARGS(ses), code);
	if (!linep_counts(code) || ++ses->ses_errors < LINEP_ERRORS_MAX)
		return;
	/* #6 3: after 10 errors in a row, say so and close. */
	session_line(ses, "ERR 400 too many errors");
	session_close(ses, "too-many-errors");
}

void
session_data(struct session *ses, const char *line, size_t len)
{
	char	buf[LINEP_LINE_MAX + 4];

	if (ses->ses_out == NULL)
		return;
	if (len > LINEP_LINE_MAX)
		len = LINEP_LINE_MAX;
	evbuffer_add(ses->ses_out, buf, linep_stuff(line, len, buf,
	    sizeof(buf)));
}

void
session_end(struct session *ses)
{
	session_line(ses, ".");
}

/* Requests. */

struct ses_req *
session_req_new(struct session *ses)
{
	struct ses_req	*r;

	if ((r = malloc(sizeof(*r))) == NULL)
		return NULL;
	memset(r, 0, sizeof(*r) - sizeof(r->r_lp));
	r->r_ses = ses;
	return r;
}

void
session_req_free(struct ses_req *r)
{
	if (r == NULL)
		return;
	if (r->r_ses != NULL && r->r_ses->ses_req == r)
		r->r_ses->ses_req = NULL;
	if (r->r_photo_held)
		r->r_ses->ses_gw->photo_bytes -= r->r_photo_held;
	if (r->r_photo != NULL)
		evbuffer_free(r->r_photo);
	if (r->r_out != NULL)
		evbuffer_free(r->r_out);
	free(r->r_points);
	free(r->r_dir);
	free(r->r_tmp);
	free(r);
}

void
session_done(struct session *ses)
{
	session_req_free(ses->ses_req);
	ses->ses_req = NULL;
	if (ses->ses_flags & SES_F_DEAD)
		return;
	if (ses->ses_state != LINEP_STATE_CLOSING) {
		session_state(ses, ses->ses_user ? LINEP_STATE_USER :
		    LINEP_STATE_ANON);
		if (ses->ses_flags & SES_F_STOP)
			session_close(ses, "shutdown");
	}
	ses->ses_active = clock_mono_ms();
	/* Synchronous verbs return into the pump; completions restart it. */
	if (!(ses->ses_flags & SES_F_PUMPING))
		session_pump(ses);
}

void
session_answer(struct ses_req *r)
{
	struct session	*ses = r->r_ses;

	if (r->r_code != 0)
		session_error(ses, r->r_code, "%s", r->r_msg);
	else {
		session_ok(ses, "%s", r->r_msg);
		if (r->r_out != NULL && ses->ses_out != NULL)
			evbuffer_add_buffer(ses->ses_out, r->r_out);
	}
	session_done(ses);
}

int
session_submit(struct ses_req *r, struct pool *pool, pool_run_fn run,
    pool_done_fn done)
{
	struct session	*ses = r->r_ses;

	/* Full, or the pools are being freed at the end of a stop. */
	if (ses->ses_gw->finished ||
	    pool_submit(pool, &r->r_work, run, done) == -1) {
		r->r_code = LINEP_ERR_BUSY;
		snprintf(r->r_msg, sizeof(r->r_msg), "busy");
		session_answer(r);
		return -1;
	}
	ses->ses_refs++;
	ses->ses_req = r;
	session_state(ses, LINEP_STATE_BUSY);
	return 0;
}

int
session_job_back(struct ses_req *r)
{
	struct session	*ses = r->r_ses;

	ses->ses_refs--;
	if (!(ses->ses_flags & SES_F_DEAD))
		return 0;
	session_req_free(r);
	if (ses->ses_refs == 0)
		free(ses);
	return 1;
}

void
session_close(struct session *ses, const char *reason)
{
	if (ses->ses_state == LINEP_STATE_CLOSING)
		return;
	log_info(SES_FMT " linep closing reason=%s", SES_ARGS(ses), reason);
	if (ses->ses_flags & SES_F_WAITING) {
		TAILQ_REMOVE(&ses->ses_gw->waiters, ses, ses_wait);
		ses->ses_flags &= ~SES_F_WAITING;
	}
	session_state(ses, LINEP_STATE_CLOSING);
	ses->ses_active = clock_mono_ms();
	if (ses->ses_bev != NULL)
		bufferevent_disable(ses->ses_bev, EV_READ);
}

/* Framing and dispatch. */

static void
session_dispatch(struct session *ses, struct ses_req *r, int rc,
    const char *why)
{
	struct gateway	*gw = ses->ses_gw;
	char		 key[SERVER_RL_KEY_MAX], err[256];

	snprintf(err, sizeof(err), "%s", why);
	if (rc == LINEP_IGNORE) {
		session_req_free(r);
		return;
	}
	ses->ses_active = clock_mono_ms();
	snprintf(key, sizeof(key), "a:%s", ses->ses_addr);
	if (gw->conf.limits.rate_limits && !bucket_take(gw->rl, key,
	    gw->conf.limits.requests_per_minute, 60,
	    ses->ses_active / 1000)) {
		rc = LINEP_ERR_RATE;
		snprintf(err, sizeof(err), "rate limited");
	}
	if (rc == LINEP_OK)
		rc = linep_allowed(&r->r_lp, ses->ses_state, err, sizeof(err));
	if (rc == LINEP_OK) {
		ses->ses_req = r;
		ses->ses_gw->hooks.run(r);
		return;
	}
	if (r->r_lp.close) {
		/* #6 2: a photo over the limit cannot be skipped. */
		session_error(ses, rc, "%s", err);
		session_req_free(r);
		session_close(ses, "photo-too-large");
		return;
	}
	if (r->r_lp.nbytes > 0 || r->r_lp.points) {
		/* #6 2: the announced bytes are read even when refused. */
		r->r_code = rc;
		snprintf(r->r_msg, sizeof(r->r_msg), "%s", err);
		r->r_discard = 1;
		ses->ses_req = r;
		session_body(r, NULL);
		return;
	}
	session_error(ses, rc, "%s", err);
	session_req_free(r);
}

/*
 * Take one line of input, if there is one. evbuffer_readln() would
 * search the whole buffer and take a line of any length, so the search
 * is bounded here: linep_frame() over at most LINEP_LINE_MAX + 2 bytes.
 * With EOF the rest, however it ends, is the last line. Returns 1 with
 * a line, 0 when it is not complete yet, -1 when it is too long.
 */
static int
session_read_line(struct session *ses, const char **line, size_t *ll,
    size_t *used)
{
	struct evbuffer	*in = ses->ses_in;
	size_t		 len = evbuffer_get_length(in), n;
	const char	*p;
	int		 rc;

	n = len < LINEP_LINE_MAX + 2 ? len : LINEP_LINE_MAX + 2;
	if (n == 0)
		return 0;
	p = (const char *)evbuffer_pullup(in, (ev_ssize_t)n);
	rc = linep_frame(p, n, ll, used);
	if (rc == 0 && (ses->ses_flags & SES_F_EOF)) {
		*ll = *used = n;
		if (*ll > 0 && p[*ll - 1] == '\r')
			(*ll)--;
		rc = 1;
	}
	if (rc == 0) {
		if (ses->ses_partial == 0)
			ses->ses_partial = clock_mono_ms();
		return 0;
	}
	if (rc == -1) {
		/* Drop it up to its LF, then answer 413 once. */
		evbuffer_drain(in, n);
		ses->ses_flags |= SES_F_SKIP;
		return -1;
	}
	ses->ses_partial = 0;
	*line = p;
	return 1;
}

/* Finish skipping a long line; 1 when its end was found. */
static int
session_skip(struct session *ses)
{
	struct evbuffer		*in = ses->ses_in;
	struct evbuffer_ptr	 pos;

	pos = evbuffer_search(in, "\n", 1, NULL);
	if (pos.pos < 0) {
		evbuffer_drain(in, evbuffer_get_length(in));
		if (!(ses->ses_flags & SES_F_EOF))
			return 0;
	} else
		evbuffer_drain(in, (size_t)pos.pos + 1);
	ses->ses_flags &= ~SES_F_SKIP;
	return 1;
}

static int
session_command(struct session *ses)
{
	struct ses_req	*r;
	const char	*line;
	size_t		 ll, used;
	char		 err[256];
	int		 rc;

	if (ses->ses_flags & SES_F_SKIP) {
		if (!session_skip(ses))
			return 0;
		session_error(ses, LINEP_ERR_TOOLONG, "line too long");
		return 1;
	}
	if ((rc = session_read_line(ses, &line, &ll, &used)) == 0)
		return 0;
	if (rc == -1)
		return 1;
	if ((r = session_req_new(ses)) == NULL) {
		evbuffer_drain(ses->ses_in, used);
		session_error(ses, LINEP_ERR_INTERNAL, "internal error");
		return 1;
	}
	err[0] = '\0';
	rc = linep_parse(line, ll, &ses->ses_gw->limits, &r->r_lp, err,
	    sizeof(err));
	evbuffer_drain(ses->ses_in, used);
	session_dispatch(ses, r, rc, err);
	return 1;
}

void
session_body(struct ses_req *r, ses_next_fn next)
{
	struct session	*ses = r->r_ses;
	struct gateway	*gw = ses->ses_gw;

	r->r_next = next;
	r->r_need = r->r_lp.nbytes;
	if (!r->r_discard && (long)r->r_need > SERVER_PHOTO_INFLIGHT -
	    gw->photo_bytes) {
		/* Too many photos in memory at once: read, drop, say so. */
		r->r_discard = 1;
		r->r_code = LINEP_ERR_BUSY;
		snprintf(r->r_msg, sizeof(r->r_msg), "busy");
	}
	if (!r->r_discard) {
		if ((r->r_photo = evbuffer_new()) == NULL) {
			r->r_discard = 1;
			r->r_code = LINEP_ERR_INTERNAL;
			snprintf(r->r_msg, sizeof(r->r_msg), "internal error");
		} else {
			r->r_photo_held = (long)r->r_need;
			gw->photo_bytes += r->r_photo_held;
		}
	}
	if (ses->ses_bev != NULL)
		bufferevent_setwatermark(ses->ses_bev, EV_READ, 0,
		    SES_BODY_HIGH);
	ses->ses_req = r;
	session_state(ses, r->r_need > 0 ? LINEP_STATE_BODY :
	    LINEP_STATE_POINTS);
}

/* The photo (and points line) are in: answer a refusal or go on. */
static void
session_body_end(struct session *ses)
{
	struct ses_req	*r = ses->ses_req;

	if (ses->ses_bev != NULL)
		bufferevent_setwatermark(ses->ses_bev, EV_READ, 0,
		    SES_READ_HIGH);
	session_state(ses, LINEP_STATE_BUSY);
	if (r->r_discard || r->r_next == NULL)
		session_answer(r);
	else
		r->r_next(r);
}

static int
session_read_body(struct session *ses)
{
	struct ses_req	*r = ses->ses_req;
	size_t		 avail = evbuffer_get_length(ses->ses_in), take;

	take = avail < r->r_need ? avail : r->r_need;
	if (take > 0) {
		if (r->r_discard)
			evbuffer_drain(ses->ses_in, take);
		else
			evbuffer_remove_buffer(ses->ses_in, r->r_photo, take);
		r->r_need -= take;
		ses->ses_active = clock_mono_ms();
	}
	if (r->r_need > 0) {
		if (!(ses->ses_flags & SES_F_EOF))
			return 0;
		/* The input ended inside the photo. */
		r->r_discard = 1;
		r->r_code = LINEP_ERR_SYNTAX;
		snprintf(r->r_msg, sizeof(r->r_msg), "photo cut short");
		r->r_need = 0;
		r->r_lp.points = 0;
	}
	if (r->r_lp.points) {
		session_state(ses, LINEP_STATE_POINTS);
		return 1;
	}
	session_body_end(ses);
	return 1;
}

static int
session_read_points(struct session *ses)
{
	struct ses_req	*r = ses->ses_req;
	const char	*line;
	size_t		 ll, used;
	int		 rc;

	if (ses->ses_flags & SES_F_SKIP) {
		if (!session_skip(ses))
			return 0;
		session_body_end(ses);
		return 1;
	}
	if (evbuffer_get_length(ses->ses_in) == 0 &&
	    (ses->ses_flags & SES_F_EOF)) {
		line = "";
		ll = used = 0;
		rc = 1;
	} else
		rc = session_read_line(ses, &line, &ll, &used);
	if (rc == 0)
		return 0;
	if (rc == -1) {
		r->r_discard = 1;
		r->r_code = LINEP_ERR_TOOLONG;
		snprintf(r->r_msg, sizeof(r->r_msg), "points line too long");
		return 1;
	}
	if (!r->r_discard && (r->r_points = malloc(ll + 1)) != NULL) {
		memcpy(r->r_points, line, ll);
		r->r_points[ll] = '\0';
	} else if (!r->r_discard) {
		r->r_discard = 1;
		r->r_code = LINEP_ERR_INTERNAL;
		snprintf(r->r_msg, sizeof(r->r_msg), "internal error");
	}
	evbuffer_drain(ses->ses_in, used);
	session_body_end(ses);
	return 1;
}

/*
 * Take input as far as the state allows; then close what has ended and
 * arm the timeout. Every event of a session ends here.
 */
static void
session_pump(struct session *ses)
{
	struct timeval	zero = { 0, 0 };
	int		more, turns = 0;

	if (ses->ses_flags & (SES_F_DEAD | SES_F_PUMPING))
		return;
	ses->ses_flags |= SES_F_PUMPING;
	for (more = 1; more;) {
		if (++turns > SES_BATCH) {
			/*
			 * A long pipeline (a big HTTP body) goes on in the
			 * next turn of the loop: other sessions run between.
			 */
			ses->ses_flags |= SES_F_MORE;
			break;
		}
		if (ses->ses_bev != NULL &&
		    evbuffer_get_length(ses->ses_out) > SES_OUT_HIGH) {
			/* The client does not read: stop reading it. */
			ses->ses_flags |= SES_F_OUTFULL;
			bufferevent_disable(ses->ses_bev, EV_READ);
			break;
		}
		switch (ses->ses_state) {
		case LINEP_STATE_ANON:
		case LINEP_STATE_USER:
			more = session_command(ses);
			break;
		case LINEP_STATE_BODY:
			more = session_read_body(ses);
			break;
		case LINEP_STATE_POINTS:
			more = session_read_points(ses);
			break;
		default:
			more = 0;
		}
	}
	ses->ses_flags &= ~SES_F_PUMPING;

	if (session_commands(ses) && (ses->ses_flags & SES_F_EOF) &&
	    evbuffer_get_length(ses->ses_in) == 0)
		session_close(ses, ses->ses_flags & SES_F_HTTP ? "done" :
		    "eof");
	if (ses->ses_state == LINEP_STATE_CLOSING &&
	    ((ses->ses_flags & SES_F_HTTP) ||
	    evbuffer_get_length(ses->ses_out) == 0)) {
		session_kill(ses, NULL);
		return;
	}
	if (ses->ses_flags & SES_F_MORE) {
		evtimer_add(ses->ses_timer, &zero);
		ses->ses_armed = clock_mono_ms();
		return;
	}
	session_arm(ses);
}

/* The one timeout. */

static long
session_deadline(const struct session *ses)
{
	const struct conf	*c = &ses->ses_gw->conf;
	long			 d, idle = c->gateway.idle_timeout * 1000L;
	long			 line = c->gateway.line_timeout * 1000L;

	switch (ses->ses_state) {
	case LINEP_STATE_ANON:
	case LINEP_STATE_USER:
		d = ses->ses_active + idle;
		if (ses->ses_partial && ses->ses_partial + line < d)
			d = ses->ses_partial + line;
		return d;
	case LINEP_STATE_BODY:
	case LINEP_STATE_POINTS:
		return ses->ses_active + line;
	case LINEP_STATE_WAIT:
		return ses->ses_deadline;
	case LINEP_STATE_CLOSING:
		return ses->ses_active + SES_CLOSE_MS;
	default:
		return ses->ses_active + idle;
	}
}

static void
session_arm(struct session *ses)
{
	struct timeval	tv;
	long		d = session_deadline(ses), now;

	/* An earlier timer fires, finds it early and arms again. */
	if (ses->ses_armed != 0 && ses->ses_armed <= d)
		return;
	now = clock_mono_ms();
	if (d < now)
		d = now;
	tv.tv_sec = (d - now) / 1000;
	tv.tv_usec = ((d - now) % 1000) * 1000;
	evtimer_add(ses->ses_timer, &tv);
	ses->ses_armed = d;
}

static void
session_timeout(evutil_socket_t fd, short ev, void *arg)
{
	struct session	*ses = arg;
	long		 now = clock_mono_ms();

	(void)fd;
	(void)ev;
	ses->ses_armed = 0;
	if (ses->ses_flags & SES_F_MORE) {
		ses->ses_flags &= ~SES_F_MORE;
		session_pump(ses);
		return;
	}
	if (now < session_deadline(ses)) {
		session_arm(ses);
		return;
	}
	switch (ses->ses_state) {
	case LINEP_STATE_ANON:
	case LINEP_STATE_USER:
		session_close(ses, ses->ses_partial ? "line-timeout" :
		    "idle-timeout");
		/* Nothing more is sent: the client has stopped listening. */
		if (ses->ses_out != NULL)
			evbuffer_drain(ses->ses_out,
			    evbuffer_get_length(ses->ses_out));
		break;
	case LINEP_STATE_BODY:
	case LINEP_STATE_POINTS:
		session_close(ses, "photo-timeout");
		if (ses->ses_out != NULL)
			evbuffer_drain(ses->ses_out,
			    evbuffer_get_length(ses->ses_out));
		break;
	case LINEP_STATE_WAIT:
		session_resume(ses);
		return;
	case LINEP_STATE_CLOSING:
		session_kill(ses, "close-timeout");
		return;
	default:
		break;
	}
	session_pump(ses);
}

/* WAIT. */

void
session_park(struct session *ses, long deadline)
{
	ses->ses_deadline = deadline;
	if (!(ses->ses_flags & SES_F_WAITING)) {
		TAILQ_INSERT_TAIL(&ses->ses_gw->waiters, ses, ses_wait);
		ses->ses_flags |= SES_F_WAITING;
	}
	session_state(ses, LINEP_STATE_WAIT);
	session_arm(ses);
}

/*
 * Run a parked request's next step with the pump held, so that nothing
 * it answers frees the session under us, then pump once.
 */
static void
session_resume(struct session *ses)
{
	struct ses_req	*r = ses->ses_req;

	if (ses->ses_flags & SES_F_WAITING) {
		TAILQ_REMOVE(&ses->ses_gw->waiters, ses, ses_wait);
		ses->ses_flags &= ~SES_F_WAITING;
	}
	session_state(ses, LINEP_STATE_BUSY);
	ses->ses_flags |= SES_F_PUMPING;
	r->r_next(r);
	ses->ses_flags &= ~SES_F_PUMPING;
	session_pump(ses);
}

void
session_wake(struct gateway *gw, const char *token)
{
	struct session	*ses, *next;
	struct ses_req	*r;

	for (ses = TAILQ_FIRST(&gw->waiters); ses != NULL; ses = next) {
		next = TAILQ_NEXT(ses, ses_wait);
		r = ses->ses_req;
		if (token != NULL && strcmp(r->r_lp.argv[0], token) != 0)
			continue;
		session_resume(ses);
	}
}

void
session_tick(struct gateway *gw)
{
	if (!TAILQ_EMPTY(&gw->waiters))
		gw->hooks.poll(gw);
}

void
session_shutdown_all(struct gateway *gw)
{
	struct session	*ses, *next;

	for (ses = TAILQ_FIRST(&gw->sessions); ses != NULL; ses = next) {
		next = TAILQ_NEXT(ses, ses_all);
		ses->ses_flags |= SES_F_STOP;
		if (session_commands(ses) ||
		    ses->ses_state == LINEP_STATE_BODY ||
		    ses->ses_state == LINEP_STATE_POINTS) {
			session_close(ses, "shutdown");
			session_pump(ses);
		}
	}
	/* Waiters answer with the status they have, then close. */
	session_wake(gw, NULL);
}

/* Transports. */

static void
session_kill(struct session *ses, const char *reason)
{
	struct gateway		*gw = ses->ses_gw;
	struct evkeyvalq	*h;

	if (ses->ses_flags & SES_F_DEAD)
		return;
	if (reason != NULL)
		log_info(SES_FMT " linep closing reason=%s", SES_ARGS(ses),
		    reason);
	ses->ses_flags |= SES_F_DEAD;
	if (ses->ses_flags & SES_F_WAITING)
		TAILQ_REMOVE(&gw->waiters, ses, ses_wait);
	TAILQ_REMOVE(&gw->sessions, ses, ses_all);
	gw->nsessions--;
	event_free(ses->ses_timer);
	if (ses->ses_flags & SES_F_HTTP) {
		if (ses->ses_http != NULL) {
			h = evhttp_request_get_output_headers(ses->ses_http);
			evhttp_add_header(h, "Content-Type",
			    "text/plain; charset=utf-8");
			evhttp_add_header(h, "Cache-Control", "no-store");
			evhttp_send_reply(ses->ses_http, 200, "OK",
			    ses->ses_out);
		}
		evbuffer_free(ses->ses_in);
		evbuffer_free(ses->ses_out);
	} else
		bufferevent_free(ses->ses_bev);
	ses->ses_http = NULL;
	ses->ses_bev = NULL;
	ses->ses_in = ses->ses_out = NULL;
	log_debug(SES_FMT " linep closed", SES_ARGS(ses));
	if (ses->ses_refs == 0) {
		session_req_free(ses->ses_req);
		free(ses);
	}
	gw->hooks.session_gone(gw);
}

static void
session_readcb(struct bufferevent *bev, void *arg)
{
	(void)bev;
	session_pump(arg);
}

static void
session_writecb(struct bufferevent *bev, void *arg)
{
	struct session	*ses = arg;

	(void)bev;
	if (ses->ses_flags & SES_F_OUTFULL) {
		ses->ses_flags &= ~SES_F_OUTFULL;
		if (ses->ses_state != LINEP_STATE_CLOSING &&
		    !(ses->ses_flags & SES_F_EOF))
			bufferevent_enable(ses->ses_bev, EV_READ);
	}
	ses->ses_active = clock_mono_ms();
	session_pump(ses);
}

static void
session_eventcb(struct bufferevent *bev, short what, void *arg)
{
	struct session	*ses = arg;

	(void)bev;
	if (what & BEV_EVENT_EOF) {
		/* A half close: answer what came before it, then close. */
		ses->ses_flags |= SES_F_EOF;
		bufferevent_disable(ses->ses_bev, EV_READ);
		session_pump(ses);
		return;
	}
	session_kill(ses, "error");
}

static void
session_addr(struct session *ses, const struct sockaddr *sa)
{
	const void	*a = NULL;

	if (sa->sa_family == AF_INET)
		a = &((const struct sockaddr_in *)sa)->sin_addr;
	else if (sa->sa_family == AF_INET6)
		a = &((const struct sockaddr_in6 *)sa)->sin6_addr;
	if (a == NULL || inet_ntop(sa->sa_family, a, ses->ses_addr,
	    sizeof(ses->ses_addr)) == NULL)
		snprintf(ses->ses_addr, sizeof(ses->ses_addr), "-");
}

static struct session *
session_new(struct gateway *gw, unsigned flags)
{
	struct session	*ses;

	if ((ses = calloc(1, sizeof(*ses))) == NULL)
		return NULL;
	if ((ses->ses_timer = evtimer_new(gw->base, session_timeout,
	    ses)) == NULL) {
		free(ses);
		return NULL;
	}
	ses->ses_gw = gw;
	ses->ses_id = ++gw->next_id;
	ses->ses_flags = flags;
	ses->ses_state = LINEP_STATE_ANON;
	ses->ses_active = clock_mono_ms();
	return ses;
}

struct session *
session_new_tcp(struct gateway *gw, evutil_socket_t fd,
    const struct sockaddr *sa, int salen)
{
	struct session	*ses;

	(void)salen;
	if ((ses = session_new(gw, 0)) == NULL) {
		evutil_closesocket(fd);
		return NULL;
	}
	if ((ses->ses_bev = bufferevent_socket_new(gw->base, fd,
	    BEV_OPT_CLOSE_ON_FREE)) == NULL) {
		evutil_closesocket(fd);
		event_free(ses->ses_timer);
		free(ses);
		return NULL;
	}
	session_addr(ses, sa);
	ses->ses_in = bufferevent_get_input(ses->ses_bev);
	ses->ses_out = bufferevent_get_output(ses->ses_bev);
	bufferevent_setcb(ses->ses_bev, session_readcb, session_writecb,
	    session_eventcb, ses);
	/* A line at most waits in our buffer: the rest stays in the kernel. */
	bufferevent_setwatermark(ses->ses_bev, EV_READ, 0, SES_READ_HIGH);
	bufferevent_enable(ses->ses_bev, EV_READ | EV_WRITE);
	TAILQ_INSERT_TAIL(&gw->sessions, ses, ses_all);
	gw->nsessions++;
	log_info(SES_FMT " linep open addr=%s", SES_ARGS(ses), ses->ses_addr);
	session_line(ses, "LM 1 %s ready", gw->conf.server_name);
	session_arm(ses);
	return ses;
}

int
session_new_http(struct gateway *gw, struct evhttp_request *req)
{
	struct session		*ses;
	struct evhttp_connection *evcon;
	const char		*token;
	char			*host = NULL;
	ev_uint16_t		 port;

	if ((ses = session_new(gw, SES_F_HTTP | SES_F_EOF)) == NULL)
		return -1;
	if ((ses->ses_in = evbuffer_new()) == NULL ||
	    (ses->ses_out = evbuffer_new()) == NULL) {
		if (ses->ses_in != NULL)
			evbuffer_free(ses->ses_in);
		event_free(ses->ses_timer);
		free(ses);
		return -1;
	}
	evbuffer_add_buffer(ses->ses_in, evhttp_request_get_input_buffer(req));
	ses->ses_http = req;
	if ((evcon = evhttp_request_get_connection(req)) != NULL)
		evhttp_connection_get_peer(evcon, &host, &port);
	snprintf(ses->ses_addr, sizeof(ses->ses_addr), "%s",
	    host != NULL ? host : "-");
	TAILQ_INSERT_TAIL(&gw->sessions, ses, ses_all);
	gw->nsessions++;
	log_debug(SES_FMT " linep http addr=%s bytes=%zu", SES_ARGS(ses),
	    ses->ses_addr, evbuffer_get_length(ses->ses_in));
	token = evhttp_find_header(evhttp_request_get_input_headers(req),
	    "X-LM-Token");
	if (token != NULL && token[0] != '\0')
		gw->hooks.http_token(ses, token);
	else
		session_pump(ses);
	return 0;
}
