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
 * livemail-gateway's own header: struct gateway, the daemon's state that
 * the sessions, the verbs and the carrier share. The daemon (gateway.c)
 * sits on top and fills in the hooks the others call upward.
 */

#ifndef LM_GATEWAY_STATE_H
#define LM_GATEWAY_STATE_H

#include <sys/queue.h>

#include <stddef.h>
#include <stdint.h>

#include <event2/event.h>

#include "conf.h"
#include "linep.h"

#define SERVER_FD_RESERVE	64	/* descriptors kept from sessions */
#define SERVER_PHOTO_INFLIGHT	(128L * 1024 * 1024) /* photo bytes held */
#define SERVER_CPU_THREADS	2
#define SERVER_CPU_PENDING	1024	/* Argon2id and photos queued */
#define SERVER_DB_PENDING	20000
#define SERVER_POLL_MS		1000	/* WAIT's fallback poll of the store */
#define SERVER_SAFETY_S		30	/* listening: WAIT's net */
#define SERVER_LOGIN_TTL	86400	/* HTTP login tokens, seconds */
#define SERVER_RL_KEY_MAX	64	/* bytes of a rate-limit key */
#define SERVER_STOP_MS		5000	/* at most this long to finish */

struct session;
struct ses_req;
struct carrier;
struct gateway;
TAILQ_HEAD(session_list, session);

/*
 * What the sessions and the carrier call upward, filled in by the daemon
 * (gateway/gateway.c) so that they need not know it or the verbs.
 */
struct server_hooks {
	/* A session or the SMSC link is gone: accept again, or stop. */
	void	(*session_gone)(struct gateway *);
	/* Run a parsed, allowed request (linep_run()). */
	void	(*run)(struct ses_req *);
	/* An HTTP request with X-LM-Token (linep_run_http_token()). */
	void	(*http_token)(struct session *, const char *token);
	/* Look in the store for what WAIT waits for (linep_run_poll()). */
	void	(*poll)(struct gateway *);
};

/* The daemon's own flags, as gateway.c's gateway_flags lists them. */
#define GATEWAY_NFLAGS	6

struct gateway {
	struct server_hooks	 hooks;
	struct conf		 conf;
	struct linep_limits	 limits;
	struct event_base	*base;
	struct evconnlistener	*lst;		/* -L */
	struct evhttp		*http;		/* -H */
	struct evconnlistener	*http_lst;
	struct evhttp		*carrier_http;	/* -C: Kannel, MM7 */
	struct evconnlistener	*carrier_lst;
	struct event		*ev_resume;	/* accept again after EMFILE */
	struct event		*ev_tick;	/* WAIT poll, limits, tokens */
	struct event		*ev_notify;
	struct relisten		*listen;	/* PostgreSQL: LISTEN */
	struct store		*listen_store;
	struct event		*ev_stop;
	struct pool		*db;		/* store connections */
	struct pool		*cpu;		/* Argon2id, photos */
	struct bucket		*rl;		/* rate limits */
	struct carrier		*carrier;	/* -S -K -M, gateway/carrier.c */
	struct session_list	 sessions;
	struct session_list	 waiters;	/* in WAIT */
	int			 notify_fd;
	char			 notify_path[256];
	char			 notify_dir[CONF_PATH + 16];
	char			 db_path[CONF_PATH + 32];
	const char		*flags[GATEWAY_NFLAGS];	/* -LHSKMC */
	unsigned long		 next_id;
	int			 nsessions;	/* TCP sessions, HTTP requests */
	int			 max_sessions;	/* the cap in force */
	int			 accept_paused;
	int			 polling;	/* a poll of the store runs */
	int			 stopping;
	int			 finished;
	long			 photo_bytes;	/* of photos being read */
	long			 ticks;
};

#endif
