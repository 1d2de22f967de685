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
 * An attempt's end: its state (sent, failed, waiting with backoff), then
 * its row, charged and logged. Outcomes go to the store in batches.
 */

#include <sys/queue.h>

#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "charging.h"
#include "conf.h"
#include "deliver_out.h"
#include "gsm.h"
#include "log.h"
#include "outmsg.h"
#include "pool.h"
#include "wbuf.h"
#include "wsp.h"

#define DELIVER_PARTS_MAX	8	/* SMS of one WAP Push */

void
deliver_out_wait(struct out *o, const char *why)
{
	o->ready = OUT_WAIT;
	snprintf(o->reason, sizeof(o->reason), "%s", why);
}

void
deliver_out_fail(struct out *o, const char *fmt, ...)
{
	va_list	ap;

	o->ready = OUT_FAIL;
	va_start(ap, fmt);
	vsnprintf(o->reason, sizeof(o->reason), fmt, ap);
	va_end(ap);
}

void
deliver_out_push(struct out *o, struct wbuf *body, unsigned ctype,
    unsigned app)
{
	struct wbuf	pdu;
	char		err[256];

	wbuf_init(&pdu);
	wsp_push_encode(&pdu, (uint8_t)(o->id & 0xff), ctype, app,
	    body->data, body->len);
	if (wbuf_failed(&pdu) || (o->parts = calloc(DELIVER_PARTS_MAX,
	    sizeof(*o->parts))) == NULL) {
		wbuf_free(&pdu);
		deliver_out_wait(o, "out of memory");
		return;
	}
	o->nparts = wsp_push_sms(pdu.data, pdu.len, (unsigned)(o->id & 0xff),
	    o->parts, DELIVER_PARTS_MAX, err, sizeof(err));
	wbuf_free(&pdu);
	if (o->nparts < 1)
		deliver_out_fail(o, "WAP Push: %s", err);
	else
		o->ready = OUT_READY;
}

void
deliver_out_body(struct out *o, struct wbuf *b)
{
	o->body = wbuf_take(b, &o->bodylen);
	o->ready = o->body ? OUT_READY : OUT_WAIT;
}

void
deliver_out_end(struct out *o, enum smsc_result r, const char *fmt, ...)
{
	va_list	ap;

	o->worst = r;
	if (fmt != NULL) {
		va_start(ap, fmt);
		vsnprintf(o->reason, sizeof(o->reason), fmt, ap);
		va_end(ap);
	}
	deliver_out_finish(o);
}

void
deliver_out_free(struct out *o)
{
	free(o->text);
	free(o->parts);
	free(o->body);
	free(o);
}

/*
 * Outcomes go to the store in batches, one transaction each: a commit
 * waits for the disk (synchronous=FULL), and the outcomes that finish
 * while one is written share the next.
 */
struct deliver_out_batch {
	struct pool_job		 w;
	struct deliver		*dl;
	struct out_list		 list;
};

static void
deliver_out_store(struct store *s, struct out *o)
{
	int	i;

	for (i = 0; i < o->nids && o->ops != NULL && o->ops->ids_in_answer;
	    i++)
		(void)store_part_add(s, o->ids[i], o->kind == OUT_DELIVERY ?
		    o->id : 0, o->kind == OUT_MT ? o->id : 0);
	if (o->kind == OUT_MT)
		(void)store_mt_result(s, o->id, o->state, o->next_try,
		    o->nids ? o->ids[0] : "", o->reason);
	else
		(void)store_delivery_result(s, o->id, o->state, o->next_try,
		    o->nids ? o->ids[0] : "", o->reason);
}

static void
deliver_out_batch_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct deliver_out_batch	*rs = (struct deliver_out_batch *)w;
	struct out	*o;
	int		 tx = store_tx_begin(s) == 0;

	TAILQ_FOREACH(o, &rs->list, entry)
		deliver_out_store(s, o);
	if (tx && store_tx_commit(s) == -1)
		/* Each on its own, then (the leases cover a crash). */
		TAILQ_FOREACH(o, &rs->list, entry)
			deliver_out_store(s, o);
}

static void
deliver_out_log(struct deliver *dl, struct out *o)
{
	struct charging_rec	 rec;

	memset(&rec, 0, sizeof(rec));
	rec.when = time(NULL);
	rec.event = o->kind == OUT_MT ? "mt" : "delivery";
	rec.id = o->id;
	rec.msisdn = o->address;
	rec.peer = o->kind == OUT_MT ? o->mtkind : o->ref;
	rec.channel = o->channel;
	rec.parts = o->nparts > 0 ? o->nparts : 1;
	rec.status = o->state;
	rec.via = o->via;
	(void)charging_write(dl->charging, &rec);
	log_info("- gateway %s id=%" PRId64 " channel=%s via=%s to=%s "
	    "state=%s attempts=%d parts=%d%s%s%s%s", rec.event, o->id,
	    o->channel, o->via, o->address, o->state, o->attempts, rec.parts,
	    o->possible_dup ? " possible-duplicate=1" : "",
	    o->reason[0] ? " reason=\"" : "", o->reason,
	    o->reason[0] ? "\"" : "");
	deliver_out_free(o);
}

static void	deliver_out_flush(struct deliver *);

static void
deliver_out_batch_done(struct pool_job *w)
{
	struct deliver_out_batch	*rs = (struct deliver_out_batch *)w;
	struct deliver	*dl = rs->dl;
	struct out	*o;

	while ((o = TAILQ_FIRST(&rs->list)) != NULL) {
		TAILQ_REMOVE(&rs->list, o, entry);
		deliver_out_log(dl, o);
	}
	free(rs);
	dl->results_busy = 0;
	deliver_out_flush(dl);
	dl->kick(dl);
}

static void
deliver_out_flush(struct deliver *dl)
{
	struct deliver_out_batch	*rs;

	if (dl->results_busy || TAILQ_EMPTY(&dl->done_q) ||
	    (rs = calloc(1, sizeof(*rs))) == NULL)
		return;
	rs->dl = dl;
	TAILQ_INIT(&rs->list);
	TAILQ_CONCAT(&rs->list, &dl->done_q, entry);
	if (pool_submit(dl->db, &rs->w, deliver_out_batch_run,
	    deliver_out_batch_done) == -1) {
		/* Try with the next outcome; the leases cover the rest. */
		TAILQ_CONCAT(&dl->done_q, &rs->list, entry);
		free(rs);
		return;
	}
	dl->results_busy = 1;
}

void
deliver_out_finish(struct out *o)
{
	struct deliver		*dl = o->dl;
	const struct conf	*cf = dl->conf;

	TAILQ_REMOVE(&dl->outs, o, entry);
	dl->nouts--;
	o->next_try = 0;
	if (o->worst == SMSC_OK) {
		snprintf(o->state, sizeof(o->state), "sent");
		dl->sent++;
		/* At least once: say so where the operator looks. */
		if (o->possible_dup)
			snprintf(o->reason, sizeof(o->reason), "possible "
			    "duplicate: sent again after the SMSC link broke");
	} else if (o->worst == SMSC_PERMFAIL ||
	    o->attempts >= cf->gateway.delivery_attempts) {
		snprintf(o->state, sizeof(o->state), "failed");
		dl->failed++;
	} else {
		snprintf(o->state, sizeof(o->state), "waiting");
		o->next_try = (int64_t)time(NULL) + outmsg_backoff(
		    o->attempts, cf->gateway.retry_min, cf->gateway.retry_max);
		dl->retried++;
	}
	TAILQ_INSERT_TAIL(&dl->done_q, o, entry);
	deliver_out_flush(dl);
}
