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
 * The outbound queue: deliveries of ready messages (SMS with the link,
 * WAP Push SI, MMS by WAP Push or an MMSC's MM7 or MM1, e-mail) and MTs
 * (replies, one-time codes). Each attempt is committed (the row marked
 * sending for a lease) before it is made; its outcome is committed
 * after: sent, failed, or waiting again with backoff. A gateway that
 * dies mid-attempt leaves the row to come due when the lease ends, so
 * an SMS may go twice but is never lost (livemail-gateway(8)).
 */

#include <sys/queue.h>

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "conf.h"
#include "deliver.h"
#include "httpc.h"
#include "outmsg.h"
#include "pool.h"
#include "smtp.h"
#include "store.h"

/* The channels, by the row's channel and (mms) the MMSC's interface. */
static const struct deliver_ops *const deliver_channels[] = {
	&deliver_sms_link_ops,
	&deliver_sms_text_ops,
	&deliver_sms_wappush_ops,
	&deliver_mms_push_ops,
	&deliver_mms_mm7_ops,
	&deliver_mms_mm1_ops,
	&deliver_mail_ops,
};

/* The parts' ids, stored as each comes, before a receipt can. */
struct deliver_part {
	struct pool_job	w;
	char		smsc_id[SMSC_ID_MAX];
	int64_t		delivery, mt;
};

static const struct deliver_ops *
deliver_channel(const struct conf *cf, const char *ch)
{
	const char	*in = cf->gateway.mmsc_interface;
	size_t		 i;

	/* WAP-209 §6.2: without an MMSC the phone fetches it from wapd. */
	if (cf->gateway.mmsc[0] == '\0' || strcmp(in, "push") == 0)
		in = "push";
	else if (strcmp(in, "mm7") != 0)
		in = "mm1";
	for (i = 0; i < sizeof(deliver_channels) /
	    sizeof(deliver_channels[0]); i++)
		if (strcmp(deliver_channels[i]->channel, ch) == 0 &&
		    (deliver_channels[i]->interface == NULL ||
		    strcmp(deliver_channels[i]->interface, in) == 0))
			return deliver_channels[i];
	return NULL;
}

/* Building the payload, in the store thread. */
static void
deliver_prepare(struct store *s, struct out *o,
    const struct store_delivery *d)
{
	const struct conf	*cf = o->dl->conf;
	struct store_message	 m;
	struct store_user	 u;
	struct store_device	 dev;
	struct deliver_msg	 dm;
	char			 url[1024], from[STORE_MSISDN_MAX + 8];
	const char		*ch = d->channel;

	if (store_message_get_id(s, d->message, &m) != 0) {
		deliver_out_fail(o, "the message is gone");
		return;
	}
	snprintf(url, sizeof(url), "%s/m/%s", cf->base_url, m.token);
	from[0] = '\0';
	if (m.sender != 0 && store_user_get(s, m.sender, &u) == 0)
		snprintf(from, sizeof(from), "%.*s", (int)sizeof(from) - 1,
		    u.msisdn[0] ? u.msisdn : u.email);
	if (d->address[0] == '+' && store_block_get(s, d->address) == 1) {
		deliver_out_fail(o, "the recipient sent STOP");
		return;
	}
	/* The phone's device, as wapd last saw it, chooses the channel. */
	if (d->address[0] == '+' && store_device_get(s, d->address, &dev) ==
	    0)
		ch = outmsg_channel(ch, dev.accept, dev.user_agent);
	snprintf(o->channel, sizeof(o->channel), "%s", ch);
	if ((o->ops = deliver_channel(cf, ch)) == NULL) {
		deliver_out_fail(o, "unknown channel %s", ch);
		return;
	}
	dm.m = &m;
	dm.from = from;
	dm.url = url;
	o->ops->prepare(s, o, &dm);
}

/* The scan: due work claimed in the store thread. */

struct deliver_claim {
	struct pool_job		 w;
	struct deliver		*dl;
	int			 slots;
	int			 smsc;		/* an SMSC is configured */
	int			 smtp;		/* a mail relay is */
	char			 smsc_name[16];	/* smpp, kannel */
	struct out_list		 outs;
	int64_t			 ids[DELIVER_OUT_MAX];
	int			 nids;
	int64_t			 due_next;	/* store_due_next() */
};

static int
deliver_scan_mt_cb(void *arg, const struct store_mt *mt)
{
	struct deliver_claim	*sc = arg;

	sc->ids[sc->nids++] = mt->id;
	return sc->nids >= sc->slots;
}

static int
deliver_scan_dlv_cb(void *arg, const struct store_delivery *d)
{
	struct deliver_claim	*sc = arg;

	sc->ids[sc->nids++] = d->id;
	return sc->nids >= sc->slots;
}

static struct out *
deliver_scan_out(struct deliver_claim *sc, enum out_kind kind, int64_t id)
{
	struct out	*o;

	if ((o = calloc(1, sizeof(*o))) == NULL)
		return NULL;
	o->dl = sc->dl;
	o->kind = kind;
	o->id = id;
	snprintf(o->ref, sizeof(o->ref), "%c%" PRId64, kind == OUT_MT ? 't' :
	    'd', id);
	TAILQ_INSERT_TAIL(&sc->outs, o, entry);
	return o;
}

/*
 * The link o's attempt goes out by, recorded with the attempt so that
 * only that link's receipts count: mail and MMSC requests name their
 * own, SMS (text, WAP Push, MMS by push) go by the SMSC. NULL: none.
 */
static const char *
deliver_via(const struct deliver_claim *sc, const struct out *o)
{
	if (o->ready != OUT_READY || o->ops == NULL ||
	    strcmp(o->via, "none") == 0)
		return NULL;
	if (o->via[0] != '\0' && strcmp(o->via, "push") != 0)
		return o->via;
	return sc->smsc_name[0] != '\0' ? sc->smsc_name : NULL;
}

/*
 * Due MTs: SMS by the SMSC; a one-time link to an e-mail address (an
 * "otp" MT whose dest holds '@', livemail-wapd's sign-up) by the mail
 * relay. One whose way out is not configured is left as it is.
 */
static void
deliver_scan_mts(struct store *s, struct deliver_claim *sc, int64_t now)
{
	struct store_mt	 mt;
	struct out	*o;
	int		 i, n, mail;

	sc->nids = 0;
	if ((!sc->smsc && !sc->smtp) || store_mt_due(s, now, sc->slots,
	    deliver_scan_mt_cb, sc) != 0)
		return;
	for (i = 0, n = sc->nids; i < n; i++) {
		if (store_mt_get(s, sc->ids[i], &mt) != 0)
			continue;
		mail = strchr(mt.dest, '@') != NULL;
		if ((mail ? !sc->smtp || strcmp(mt.kind, "otp") != 0 :
		    !sc->smsc) ||
		    store_mt_attempt(s, sc->ids[i], DELIVER_LEASE) != 0 ||
		    (o = deliver_scan_out(sc, OUT_MT, mt.id)) == NULL)
			continue;
		sc->slots--;
		o->attempts = mt.attempts + 1;
		snprintf(o->channel, sizeof(o->channel), mail ? "email" :
		    "sms");
		snprintf(o->mtkind, sizeof(o->mtkind), "%s", mt.kind);
		snprintf(o->address, sizeof(o->address), "%s", mt.dest);
		if (!mail && store_block_get(s, mt.dest) == 1 &&
		    strcmp(mt.kind, "reply") != 0)
			deliver_out_fail(o, "the recipient sent STOP");
		else if ((o->text = strdup(mt.text)) == NULL)
			deliver_out_wait(o, "out of memory");
		else if (mail) {
			o->ops = &deliver_mail_link_ops;
			o->ops->prepare(s, o, NULL);
			(void)store_attempt_via(s, 0, mt.id, o->via);
		} else {
			o->ops = &deliver_sms_text_ops;
			(void)store_attempt_via(s, 0, mt.id, sc->smsc_name);
		}
	}
	explicit_bzero(&mt, sizeof(mt));
}

static void
deliver_scan_run(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct deliver_claim		*sc = (struct deliver_claim *)w;
	struct store_delivery	 d;
	struct out		*o;
	const char		*via;
	int64_t			 now = (int64_t)time(NULL);
	int			 i, n, tx;

	/* One commit for all the attempts of a scan. */
	tx = store_tx_begin(s) == 0;
	(void)store_delivery_expire(s);
	/* MTs (replies, codes) first: someone waits for them. */
	deliver_scan_mts(s, sc, now);
	sc->nids = 0;
	if (sc->slots > 0 && store_delivery_due(s, now, sc->slots,
	    deliver_scan_dlv_cb, sc) == 0)
		for (i = 0, n = sc->nids; i < n; i++) {
			if (store_delivery_get(s, sc->ids[i], &d) != 0 ||
			    (o = deliver_scan_out(sc, OUT_DELIVERY, d.id)) ==
			    NULL)
				continue;
			o->message = d.message;
			snprintf(o->address, sizeof(o->address), "%s",
			    d.address);
			deliver_prepare(s, o, &d);
			if (store_delivery_attempt(s, d.id, o->channel,
			    DELIVER_LEASE) != 0) {
				/* Someone else has it now. */
				TAILQ_REMOVE(&sc->outs, o, entry);
				deliver_out_free(o);
				continue;
			}
			o->attempts = d.attempts + 1;
			if ((via = deliver_via(sc, o)) != NULL)
				(void)store_attempt_via(s, d.id, 0, via);
		}
	sc->due_next = store_due_next(s);
	if (tx && store_tx_commit(s) == -1) {
		/* Nothing was claimed: send nothing, the rows stay due. */
		while ((o = TAILQ_FIRST(&sc->outs)) != NULL) {
			TAILQ_REMOVE(&sc->outs, o, entry);
			deliver_out_free(o);
		}
	}
}

static void
deliver_part_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct deliver_part	*p = (struct deliver_part *)w;

	(void)store_part_add(s, p->smsc_id, p->delivery, p->mt);
}

static void
deliver_part_done(struct pool_job *w)
{
	free(w);
}

void
deliver_sent(struct deliver *dl, void *cookie, const struct smsc_sent *st)
{
	struct out	*o = cookie;
	struct deliver_part	*p;

	if (st->result == SMSC_OK && st->smsc_id[0] != '\0') {
		if (o->nids < DELIVER_IDS_MAX)
			snprintf(o->ids[o->nids++], SMSC_ID_MAX, "%s",
			    st->smsc_id);
		if ((p = calloc(1, sizeof(*p))) != NULL) {
			snprintf(p->smsc_id, sizeof(p->smsc_id), "%s",
			    st->smsc_id);
			if (o->kind == OUT_MT)
				p->mt = o->id;
			else
				p->delivery = o->id;
			if (pool_submit(dl->db, &p->w, deliver_part_run,
			    deliver_part_done) == -1)
				free(p);
		}
	}
	if (st->result > o->worst) {
		o->worst = st->result;
		snprintf(o->reason, sizeof(o->reason), "%s", st->reason);
	}
	o->possible_dup |= st->possible_dup;
	if (st->nparts > o->nparts)
		o->nparts = st->nparts;
	if (++o->reported >= o->nparts)
		deliver_out_finish(o);
}

/* The attempt, in the event loop: the channel sends it. */
static void
deliver_go(struct out *o)
{
	static const enum smsc_result	 now[] = {
		[OUT_FAIL] = SMSC_PERMFAIL,
		[OUT_WAIT] = SMSC_TEMPFAIL,
	};

	if (o->ready != OUT_READY)
		deliver_out_end(o, now[o->ready], NULL);
	else
		o->ops->send(o);
}

/*
 * When the queue looks again without a wake-up: at its next row due,
 * within DELIVER_SAFETY_SECS; rows due now that the scan left (no way
 * out configured; the queue full, which looks again as it empties)
 * wait for the net too. A store that failed is asked again in 1 s.
 */
static void
deliver_wake_at(struct deliver *dl, int64_t next)
{
	time_t	now = time(NULL);

	dl->wake_at = now + (next < 0 ? 1 : DELIVER_SAFETY_SECS);
	if (next > (int64_t)now && next < (int64_t)dl->wake_at)
		dl->wake_at = (time_t)next;
}

static void
deliver_scan_done(struct pool_job *w)
{
	struct deliver_claim	*sc = (struct deliver_claim *)w;
	struct deliver	*dl = sc->dl;
	struct out	*o;

	dl->scanning = 0;
	deliver_wake_at(dl, sc->due_next);
	while ((o = TAILQ_FIRST(&sc->outs)) != NULL) {
		TAILQ_REMOVE(&sc->outs, o, entry);
		if (dl->stopping) {
			/* Leased: it is tried again after the restart. */
			deliver_out_free(o);
			continue;
		}
		TAILQ_INSERT_TAIL(&dl->outs, o, entry);
		dl->nouts++;
		if (o->kind == OUT_MT)
			dl->mt++;
		deliver_go(o);
	}
	free(sc);
	if (dl->rescan && !dl->stopping) {
		dl->rescan = 0;
		deliver_scan(dl);
	}
}

void
deliver_scan(struct deliver *dl)
{
	struct deliver_claim	*sc;

	if (dl->stopping)
		return;
	if (dl->scanning || dl->nouts >= DELIVER_OUT_MAX) {
		dl->rescan = 1;
		return;
	}
	if ((sc = calloc(1, sizeof(*sc))) == NULL)
		return;
	sc->dl = dl;
	sc->slots = DELIVER_OUT_MAX - dl->nouts;
	sc->smsc = dl->smsc != NULL;
	sc->smtp = dl->smtp != NULL;
	if (dl->smsc != NULL)
		snprintf(sc->smsc_name, sizeof(sc->smsc_name), "%s",
		    dl->smsc->ops->name);
	TAILQ_INIT(&sc->outs);
	dl->scanning = 1;
	if (pool_submit(dl->db, &sc->w, deliver_scan_run,
	    deliver_scan_done) == -1) {
		dl->scanning = 0;
		free(sc);
	}
}

/* Out of the queue, its I/O cut: the row stays "sending" for its lease. */
static void
deliver_drop(struct deliver *dl, struct out *o)
{
	TAILQ_REMOVE(&dl->outs, o, entry);
	dl->nouts--;
	if (o->h != NULL)
		httpc_cancel(o->h);
	if (o->smtp != NULL)
		smtp_cancel(o->smtp);
	deliver_out_free(o);
}

void
deliver_cancel_all(struct deliver *dl)
{
	struct out	*o;

	while ((o = TAILQ_FIRST(&dl->done_q)) != NULL) {
		TAILQ_REMOVE(&dl->done_q, o, entry);
		deliver_out_free(o);
	}
	while ((o = TAILQ_FIRST(&dl->outs)) != NULL)
		deliver_drop(dl, o);
}

void
deliver_cancel_io(struct deliver *dl)
{
	struct out	*o, *next;

	for (o = TAILQ_FIRST(&dl->outs); o != NULL; o = next) {
		next = TAILQ_NEXT(o, entry);
		if (o->h != NULL || o->smtp != NULL)
			deliver_drop(dl, o);
	}
}

void
deliver_init(struct deliver *dl)
{
	TAILQ_INIT(&dl->outs);
	TAILQ_INIT(&dl->done_q);
}
