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
 * Line protocol sessions (livemail-protocol(7)) over TCP (a bufferevent)
 * and over HTTP (one POST /lmp body): the state machine, its one
 * timeout, framing and the replies. The verbs are in linep_run.c.
 */

#ifndef LM_SESSION_H
#define LM_SESSION_H

#include <sys/queue.h>
#include <sys/socket.h>

#include <netinet/in.h>

#include <stdint.h>

#include <event2/bufferevent.h>
#include <event2/http.h>

#include "gateway_state.h"
#include "linep.h"
#include "mask.h"
#include "pool.h"
#include "store.h"

/* For logs: "L12" is TCP session 12, "H7" HTTP request 7. */
#define SES_FMT		"%c%lu"
#define SES_ARGS(s)	(((s)->ses_flags & SES_F_HTTP) ? 'H' : 'L'), \
			(s)->ses_id

/* Session flags. */
#define SES_F_HTTP	0x01	/* a POST /lmp body, not a TCP session */
#define SES_F_EOF	0x02	/* no more input will come */
#define SES_F_SKIP	0x04	/* dropping a line that is too long */
#define SES_F_DEAD	0x08	/* transport gone; freed when unreferenced */
#define SES_F_OUTFULL	0x10	/* input paused until the output drains */
#define SES_F_WAITING	0x20	/* on the gateway's list of waiters */
#define SES_F_STOP	0x40	/* the daemon stops: close after this reply */
#define SES_F_PUMPING	0x80	/* inside session_pump() */
#define SES_F_MORE	0x100	/* input left over after a batch */

#define SES_OUT_HIGH	(64 * 1024)	/* unread replies: stop reading */
#define SES_READ_HIGH	(LINEP_LINE_MAX + 2) /* a line at most in bev input */
#define SES_BODY_HIGH	(256 * 1024)	/* while reading a photo */
#define SES_CLOSE_MS	10000		/* for the last reply to leave */
#define SES_BATCH	64		/* requests per turn of the loop */

struct ses_req;
typedef void	(*ses_next_fn)(struct ses_req *);

/* One request in flight: at most one per session. */
struct ses_req {
	struct pool_job		 r_work;	/* first: the pool's handle */
	struct session		*r_ses;
	int			 r_code;	/* 0 or the error code */
	char			 r_msg[1024];	/* the OK line, or the error */
	struct evbuffer		*r_out;		/* further reply lines */
	size_t			 r_need;	/* photo bytes still to read */
	int			 r_discard;	/* drop them, answer r_code */
	long			 r_photo_held;	/* counted in photo_bytes */
	struct evbuffer		*r_photo;
	char			*r_points;	/* CREATE's points line */
	ses_next_fn		 r_next;	/* once the photo is read */
	int64_t			 r_user;	/* LOGIN: who */
	int			 r_verified;	/* LOGIN: its number is */
	char			 r_hash[STORE_HASH_MAX];
	char			 r_token[STORE_TOKEN_MAX];
	int			 r_final;	/* WAIT: ready or failed */
	int			 r_skip;	/* dropping a points line */
	char			 r_aux[CONF_STR];  /* base-url, voice */
	char			 r_channel[16];	/* SEND to an MSISDN */
	struct mask		 r_mask;	/* CREATE */
	char			*r_dir;		/* CREATE: characters folder */
	char			*r_tmp;		/* CREATE: being built */
	struct linep_req	 r_lp;		/* last: the line */
};

struct session {
	unsigned long		 ses_id;
	enum linep_state	 ses_state;
	unsigned		 ses_flags;
	int			 ses_errors;	/* in a row */
	int			 ses_refs;	/* jobs in flight */
	int64_t			 ses_user;	/* 0: not logged in */
	long			 ses_active;	/* ms: last request or progress */
	long			 ses_partial;	/* ms: a partial line since */
	long			 ses_deadline;	/* ms: WAIT runs out */
	long			 ses_armed;	/* ms: the timer fires */
	struct gateway		*ses_gw;
	struct bufferevent	*ses_bev;	/* TCP */
	struct evhttp_request	*ses_http;	/* HTTP */
	struct evbuffer		*ses_in, *ses_out;
	struct event		*ses_timer;
	struct ses_req		*ses_req;
	TAILQ_ENTRY(session)	 ses_all;
	TAILQ_ENTRY(session)	 ses_wait;
	char			 ses_addr[INET6_ADDRSTRLEN];
	char			 ses_token[STORE_TOKEN_MAX]; /* HTTP login */
};

/* A TCP session on an accepted socket; NULL (socket closed) on failure. */
struct session	*session_new_tcp(struct gateway *, evutil_socket_t,
		    const struct sockaddr *, int);

/*
 * An HTTP session for one POST /lmp; it answers req itself, perhaps
 * before this returns. -1 (nothing sent) when out of memory.
 */
int	session_new_http(struct gateway *, struct evhttp_request *);

/* The one place where a session changes state; it logs the change. */
void	session_state(struct session *, enum linep_state);

/* Reply lines: "OK ...", "ERR <code> ...", data lines (dot-stuffed). */
void	session_ok(struct session *, const char *fmt, ...)
	    __attribute__((format(printf, 2, 3)));
void	session_error(struct session *, int code, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
void	session_data(struct session *, const char *line, size_t len);
/* The "." that ends a multi-line reply. */
void	session_end(struct session *);

/*
 * The request is answered: free it, go back to reading commands and
 * take the next one.
 */
void	session_done(struct session *);

/* Answer r's result (r_code, r_msg, r_out), then session_done(). */
void	session_answer(struct ses_req *);

/* Close after the replies queued so far have left. */
void	session_close(struct session *, const char *reason);

/* A new request for ses; NULL when out of memory. */
struct ses_req	*session_req_new(struct session *);
void		 session_req_free(struct ses_req *);

/*
 * Queue r on a pool with the session referenced until done; answers 503
 * itself and returns -1 when the pool is full.
 */
int	session_submit(struct ses_req *, struct pool *, pool_run_fn,
	    pool_done_fn);

/*
 * First thing in a job's completion: drop the job's reference. Returns
 * 1 when the session's transport went away meanwhile (r and, if nothing
 * else holds it, the session are then freed): the caller stops.
 */
int	session_job_back(struct ses_req *);

/* MASK and CREATE: read r->r_need photo bytes, then call next. */
void	session_body(struct ses_req *, ses_next_fn next);

/*
 * WAIT: park the session until session_wake() or the deadline (ms of
 * clock_mono_ms()), then its request's r_next runs.
 */
void	session_park(struct session *, long deadline);

/* Every session in WAIT for token (or all, token NULL) checks again. */
void	session_wake(struct gateway *, const char *token);

/* Called once a second by the gateway. */
void	session_tick(struct gateway *);

/* The daemon stops: end every session. */
void	session_shutdown_all(struct gateway *);

#endif
