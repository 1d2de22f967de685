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
 * livemail-gateway's carrier side: the SMSC (-S SMPP or -K Kannel), the
 * hooks /kannel/mo, /kannel/dlr and /mm7 on -C, MOs as commands, the
 * outbound queue of deliveries and MTs (gateway/deliver.c), receipts and
 * the charging log. One store thread of its own keeps its store work in
 * order: an SMS part's id is stored before its receipt can be.
 */

#ifndef LM_CARRIER_H
#define LM_CARRIER_H

#include <sys/queue.h>

#include <stddef.h>
#include <stdint.h>

#include "allow.h"
#include "deliver.h"
#include "smtp.h"

#define CARRIER_SCAN_MS		1000	/* look for due work at least this often */
#define CARRIER_PENDING		20000	/* store jobs queued at most */
#define CARRIER_MO_BATCH	256	/* MOs sharing one commit */

struct gateway;
struct evhttp;
struct smsc;
struct charging;
struct pool;
struct mo_work;
TAILQ_HEAD(mo_list, mo_work);

struct carrier {
	struct gateway		*gw;
	struct smsc		*smsc;		/* -S, else -K, else NULL */
	struct charging		*charging;
	struct pool		*db;		/* one thread: in order */
	struct smtp_conf	 smtp;
	int			 have_smtp;	/* -M */
	char			 dlr_url[512];	/* with the secret */
	struct allow		 allow;		/* carrier-allow */
	struct deliver		 dl;		/* the outbound queue */
	struct mo_list		 mo_q;		/* MOs for the next batch */
	int			 mo_queued;
	int			 mo_busy;	/* a batch is in the store */
	int			 stopping;
	unsigned long		 mo, receipts;
};

/* From the configuration and -S -K -M: open the SMSC and the log. */
int	carrier_start(struct gateway *, char *err, size_t errlen);

/*
 * The carrier listener's (-C) one callback: the peer against
 * carrier-allow (403), the request's framing (400), the door (404),
 * its secret or MM7 credentials (401), then /kannel/mo, /kannel/dlr or
 * /mm7. arg is the gateway.
 */
struct evhttp_request;
void	carrier_http_dispatch(struct evhttp_request *, void *arg);

/* Answer req: code, reason, body as ctype, X-Kannel-Coding if coding. */
struct evhttp_request;
void	carrier_http_text(struct evhttp_request *req, int code,
	    const char *reason, const char *ctype, const char *coding,
	    const char *body);

/* Look for due work now (a message became ready, an OTP was queued). */
void	carrier_kick(struct gateway *);

/*
 * Each second: due retries. Listening (PostgreSQL's LISTEN wakes the
 * queue), the store is looked at only when its next row is due, or
 * after DELIVER_SAFETY_SECS at the latest.
 */
void	carrier_tick(struct gateway *, int listening);

/* SIGHUP: reopen the charging log. */
void	carrier_reload(struct gateway *);

/* Stop sending; unbind; what is in flight is tried again on restart. */
void	carrier_stop(struct gateway *);

/* 1 once the SMSC has closed (or there is none). */
int	carrier_idle(struct gateway *);

/* After the event loop is done with it. */
void	carrier_free(struct gateway *);

/* The outbound queue (gateway/deliver.c), used by carrier.c. */

#endif
