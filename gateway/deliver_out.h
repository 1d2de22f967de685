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
 * One outbound attempt (struct out) of the delivery queue, the channel
 * ops that make and send it, and its outcome: committed to the store in
 * batches, charged and logged. The queue itself is gateway/deliver.c.
 */

#ifndef LM_DELIVER_OUT_H
#define LM_DELIVER_OUT_H

#include <sys/queue.h>

#include <stddef.h>
#include <stdint.h>

#include <event2/event.h>

#include "smsc.h"
#include "store.h"

#define DELIVER_OUT_MAX		64	/* deliveries and MTs at once */
#define DELIVER_LEASE		300	/* seconds an attempt holds its row */
#define DELIVER_IDS_MAX		16
#define DELIVER_SAFETY_SECS	30	/* listening: the store looked at */

struct charging;
struct conf;
struct gsm_part;
struct httpc;
struct out;
struct pool;
struct smtp_conf;
struct smtp_txn;
struct wbuf;
TAILQ_HEAD(out_list, out);

/* The queue's state, embedded in the carrier (gateway/carrier.h). */
struct deliver {
	struct event_base	*base;
	const struct conf	*conf;
	struct pool		*db;		/* one thread: in order */
	struct charging		*charging;	/* or NULL */
	struct smsc		*smsc;		/* -S, else -K, else NULL */
	const struct smtp_conf	*smtp;		/* -M, else NULL */
	/* Called when a batch of outcomes is stored: look for more. */
	void			(*kick)(struct deliver *);
	struct out_list		 outs;		/* in flight */
	struct out_list		 done_q;	/* outcomes to store */
	int			 results_busy;
	int			 nouts;
	int			 scanning;
	int			 rescan;	/* kicked during a scan */
	time_t			 wake_at;	/* the next row due, or a net */
	int			 stopping;
	unsigned long		 mt, sent, failed, retried;
};

enum out_kind {
	OUT_DELIVERY,
	OUT_MT
};

enum out_ready {
	OUT_READY,	/* made: the channel's send goes */
	OUT_FAIL,	/* cannot be made: fail it */
	OUT_WAIT	/* no way out now: wait */
};

/* What a channel's prepare gets of the message, in the store thread. */
struct deliver_msg {
	const struct store_message	*m;
	const char			*from;	/* the sender's MSISDN, e-mail */
	const char			*url;	/* the message's page */
};

/*
 * A delivery channel, like struct smsc_ops for carrier links: prepare
 * builds the payload in the store thread (setting o->ready), send runs
 * in the event loop and ends, now or later, in deliver_out_finish().
 */
struct deliver_ops {
	const char	*channel;	/* the row's channel */
	const char	*interface;	/* mms: gateway.mmsc_interface */
	int		 ids_in_answer;	/* message ids come with the outcome */
	void		(*prepare)(struct store *, struct out *,
			    const struct deliver_msg *);
	void		(*send)(struct out *);
};

struct out {
	TAILQ_ENTRY(out)	 entry;
	struct deliver		*dl;
	const struct deliver_ops *ops;
	enum out_kind		 kind;
	enum out_ready		 ready;
	int64_t			 id;
	int64_t			 message;
	int			 attempts;
	char			 ref[24];	/* d12, t34: in dlr-urls */
	char			 channel[16];
	char			 via[8];
	char			 address[STORE_ADDR_MAX];
	char			 mtkind[16];
	/* The payload. */
	char			*text;
	struct gsm_part		*parts;
	int			 nparts;
	uint8_t			*body;
	size_t			 bodylen;
	char			 ctype[256];
	/* The outcome. */
	int			 reported;
	enum smsc_result	 worst;
	int			 possible_dup;
	char			 ids[DELIVER_IDS_MAX][SMSC_ID_MAX];
	int			 nids;
	char			 reason[STORE_REASON_MAX];
	char			 state[16];
	int64_t			 next_try;
	struct httpc		*h;
	struct smtp_txn		*smtp;
};

/* The channels (gateway/deliver_sms.c, deliver_mms.c, deliver_mail.c). */
extern const struct deliver_ops	deliver_sms_link_ops;
extern const struct deliver_ops	deliver_sms_text_ops;
extern const struct deliver_ops	deliver_sms_wappush_ops;
extern const struct deliver_ops	deliver_mms_push_ops;
extern const struct deliver_ops	deliver_mms_mm7_ops;
extern const struct deliver_ops	deliver_mms_mm1_ops;
extern const struct deliver_ops	deliver_mail_ops;
extern const struct deliver_ops	deliver_mail_link_ops;	/* "otp" MTs */

/* Send o's binary parts through the SMSC (WAP Push, MMS push). */
void	deliver_sms_binary_send(struct out *o);

/* Mark o as not to be made now (waits) or ever (fails), with why. */
void	deliver_out_wait(struct out *o, const char *why);
void	deliver_out_fail(struct out *o, const char *fmt, ...)
	    __attribute__((format(printf, 2, 3)));

/* Give o a WSP push PDU (WAP-230 §8.2.4) as binary SMS parts. */
void	deliver_out_push(struct out *o, struct wbuf *body, unsigned ctype,
	    unsigned app);

/* Take b's bytes as o's body; o waits when there are none. */
void	deliver_out_body(struct out *o, struct wbuf *b);

/* The attempt ends now with result r and why (or NULL): stored soon. */
void	deliver_out_end(struct out *o, enum smsc_result r, const char *fmt,
	    ...) __attribute__((format(printf, 3, 4)));

/* The attempt ended: o->worst says how; its outcome goes to the store. */
void	deliver_out_finish(struct out *o);

void	deliver_out_free(struct out *o);

#endif
