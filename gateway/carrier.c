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
 * The carrier side of livemail-gateway (gateway/carrier.h): the SMSC
 * and its callbacks, the Kannel hooks, MOs and receipts through the
 * carrier's store thread, the charging log.
 */

#include <sys/queue.h>

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sodium.h>

#include <event2/buffer.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "allow.h"
#include "carrier.h"
#include "charging.h"
#include "clock.h"
#include "conf.h"
#include "err.h"
#include "gateway_state.h"
#include "hdrcheck.h"
#include "kannel.h"
#include "log.h"
#include "mm7.h"
#include "mmsmo.h"
#include "mo.h"
#include "notify.h"
#include "outmsg.h"
#include "smsc.h"
#include "smtp.h"
#include "store.h"
#include "wbuf.h"
#include "work.h"

#define CARRIER_BODY_MAX	(64 * 1024)	/* of a post-url MO */

/* An MO on its way through the store, from SMPP or from Kannel. */
struct mo_work {
	struct pool_job		 w;
	TAILQ_ENTRY(mo_work)	 entry;
	struct carrier		*c;
	struct smsc_mo		 mo;
	struct mo_env		 env;
	struct mo_result	 res;
	struct evhttp_request	*req;	/* Kannel's get-url or post-url */
	long			 t0;
};

struct rcpt_work {
	struct pool_job		 w;
	struct carrier		*c;
	struct smsc_receipt	 r;
	int64_t			 delivery, mt;	/* Kannel: our own id */
	char			 via[16];	/* the link it came by */
	int			 rv;
	struct evhttp_request	*req;
	int			 mm7;		/* answer a DeliveryReportRsp */
	char			 tid[128];
	char			 ns[256];	/* the MMSC's MM7 namespace */
};

static void	carrier_mm7_answer(struct evhttp_request *, const char *,
		    const char *, int, const char *);

static struct carrier *
carrier_of(struct gateway *gw)
{
	return gw->carrier;
}

static void
carrier_charge(struct carrier *c, const char *event, int64_t id,
    const char *msisdn, const char *peer, const char *channel,
    const char *status, const char *via)
{
	struct charging_rec	rec;

	if (c->charging == NULL)
		return;
	memset(&rec, 0, sizeof(rec));
	rec.when = time(NULL);
	rec.event = event;
	rec.id = id;
	rec.msisdn = msisdn;
	rec.peer = peer;
	rec.channel = channel;
	rec.parts = 1;
	rec.status = status;
	rec.via = via;
	(void)charging_write(c->charging, &rec);
}

/* MOs. */

/*
 * MOs that arrive while a batch is in the store go in the next batch,
 * all in one transaction, each under its own mark: one commit (one wait
 * for the disk) for all of them, and none acknowledged before it.
 */
struct mo_batch {
	struct pool_job		 w;
	struct carrier		*c;
	struct mo_list		 list;
};

static void
carrier_mo_batch_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct mo_batch	*b = (struct mo_batch *)w;
	struct mo_work	*mw;
	int		 tx = store_tx_begin(s) == 0;

	TAILQ_FOREACH(mw, &b->list, entry)
		mo_exec(s, &mw->env, &mw->mo, tx, &mw->res);
	if (tx && store_tx_commit(s) == -1)
		TAILQ_FOREACH(mw, &b->list, entry) {
			if (mw->res.duplicate)
				continue;
			mw->res.stored = 0;
			mw->res.mo = mw->res.mt = mw->res.message = 0;
			mw->res.token[0] = '\0';
			mw->res.reply[0] = '\0';
			snprintf(mw->res.why, sizeof(mw->res.why), "%s",
			    store_errmsg(s));
		}
}

void
carrier_http_text(struct evhttp_request *req, int code, const char *reason,
    const char *ctype, const char *coding, const char *body)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(req);
	struct evbuffer		*b = evbuffer_new();

	evhttp_add_header(h, "Content-Type", ctype);
	if (coding != NULL)
		evhttp_add_header(h, "X-Kannel-Coding", coding);
	if (b != NULL)
		evbuffer_add(b, body, strlen(body));
	evhttp_send_reply(req, code, reason, b);
	if (b != NULL)
		evbuffer_free(b);
}

static void
carrier_mo_work_done(struct pool_job *w)
{
	struct mo_work		*mw = (struct mo_work *)w;
	struct carrier		*c = mw->c;
	struct mo_result	*r = &mw->res;
	struct kannel_reply	 kr;
	char			 err[128], from[2 * SMSC_ADDR_MAX];
	char			 to[2 * SMSC_ADDR_MAX], verb[40], why[300];

	if (r->stored && !r->duplicate) {
		c->mo++;
		carrier_charge(c, "mo", r->mo, mw->mo.from, mw->mo.to, "sms",
		    r->verb, mw->mo.via);
	}
	/* Every value from outside quoted as log_quote() does. */
	log_info("- gateway mo via=%s from=%s to=%s verb=%s stored=%d%s%s "
	    "mo=%" PRId64 " mt=%" PRId64 " ms=%ld%s%s", mw->mo.via,
	    log_quote(from, sizeof(from), mw->mo.from),
	    log_quote(to, sizeof(to), mw->mo.to),
	    log_quote(verb, sizeof(verb), r->verb), r->stored,
	    r->duplicate ? " duplicate=1" : "", r->quiet ? " quiet=1" : "",
	    r->mo, r->mt, clock_mono_ms() - mw->t0, r->why[0] ? " reason=" :
	    "", r->why[0] ? log_quote(why, sizeof(why), r->why) : "");
	if (mw->req != NULL) {
		/* Kannel sends our answer as the reply SMS. */
		if (!r->stored)
			carrier_http_text(mw->req, 503, "Service Unavailable",
			    "text/plain; charset=UTF-8", NULL, "");
		else if (r->quiet || r->reply[0] == '\0' ||
		    kannel_reply(r->reply, strlen(r->reply), &kr, err,
		    sizeof(err)) == -1)
			carrier_http_text(mw->req, 200, "OK",
			    "text/plain; charset=UTF-8", NULL, "");
		else
			carrier_http_text(mw->req, 200, "OK", kr.content_type,
			    kr.coding, r->reply);
	} else if (c->smsc != NULL)
		c->smsc->ops->ack(c->smsc, mw->mo.token, r->stored);
	/* Wake the render pool now, as the line protocol's SEND does, not
	   at its idle worker's next look at the store (up to an hour). */
	if (r->message > 0 && r->token[0] != '\0' &&
	    notify_post(c->gw->notify_dir, r->token, err, sizeof(err)) == -1)
		log_debug("- gateway mo notify-failed reason=\"%s\"", err);
	if (r->mt != 0 || r->message != 0)
		carrier_kick(c->gw);
	free(mw);
}

static void	carrier_mo_flush(struct carrier *);

static void
carrier_mo_batch_done(struct pool_job *w)
{
	struct mo_batch	*b = (struct mo_batch *)w;
	struct carrier	*c = b->c;
	struct mo_work	*mw;

	while ((mw = TAILQ_FIRST(&b->list)) != NULL) {
		TAILQ_REMOVE(&b->list, mw, entry);
		carrier_mo_work_done(&mw->w);
	}
	free(b);
	c->mo_busy = 0;
	carrier_mo_flush(c);
}

static void
carrier_mo_flush(struct carrier *c)
{
	struct mo_batch	*b;
	struct mo_work	*mw;
	int		 n;

	if (c->mo_busy || TAILQ_EMPTY(&c->mo_q) ||
	    (b = calloc(1, sizeof(*b))) == NULL)
		return;
	b->c = c;
	TAILQ_INIT(&b->list);
	for (n = 0; n < CARRIER_MO_BATCH &&
	    (mw = TAILQ_FIRST(&c->mo_q)) != NULL; n++) {
		TAILQ_REMOVE(&c->mo_q, mw, entry);
		c->mo_queued--;
		TAILQ_INSERT_TAIL(&b->list, mw, entry);
	}
	if (pool_submit(c->db, &b->w, carrier_mo_batch_run,
	    carrier_mo_batch_done) == -1) {
		/* Back in front; the next MO or receipt tries again. */
		while ((mw = TAILQ_LAST(&b->list, mo_list)) != NULL) {
			TAILQ_REMOVE(&b->list, mw, entry);
			TAILQ_INSERT_HEAD(&c->mo_q, mw, entry);
			c->mo_queued++;
		}
		free(b);
		return;
	}
	c->mo_busy = 1;
}

/* Queue an MO for the store: -1 when too many wait already. */
static int
carrier_mo_submit(struct carrier *c, struct mo_work *mw)
{
	if (c->mo_queued >= CARRIER_PENDING)
		return -1;
	TAILQ_INSERT_TAIL(&c->mo_q, mw, entry);
	c->mo_queued++;
	carrier_mo_flush(c);
	return 0;
}

static struct mo_work *
carrier_mo_work(struct carrier *c, const struct smsc_mo *mo, int queue)
{
	struct gateway	*gw = c->gw;
	struct mo_work	*mw;

	if ((mw = calloc(1, sizeof(*mw))) == NULL)
		return NULL;
	mw->c = c;
	mw->mo = *mo;
	mw->env.conf = &gw->conf;
	mw->env.limits = gw->limits;
	mw->env.sms_per_hour = gw->conf.limits.sms_per_hour;
	mw->env.queue_reply = queue;
	mw->t0 = clock_mono_ms();
	return mw;
}

/*
 * The sender as E.164 into out, or -1 with a log line (the sender as
 * log_quote() writes it): such an MO is stored nowhere.
 */
static int
carrier_mo_sender(struct carrier *c, const char *via, const char *from,
    char *out, size_t outsz)
{
	char	err[128], q[2 * SMSC_ADDR_MAX];

	if (mo_sender(from, c->gw->conf.gateway.country_code, out, outsz, err,
	    sizeof(err)) == 0)
		return 0;
	log_warnx("- gateway mo-refused via=%s from=%s reason=\"%s\"", via,
	    log_quote(q, sizeof(q), from), err);
	return -1;
}

static int
carrier_smsc_mo(void *arg, const struct smsc_mo *mo)
{
	struct carrier	*c = arg;
	struct mo_work	*mw;
	struct smsc_mo	 m = *mo;

	if (carrier_mo_sender(c, m.via, mo->from, m.from, sizeof(m.from)) ==
	    -1)
		return 0;	/* taken, and dropped: no one to answer */
	if (c->stopping || (mw = carrier_mo_work(c, &m, 1)) == NULL)
		return 1;	/* the SMSC tries again later */
	if (carrier_mo_submit(c, mw) == -1) {
		free(mw);
		return 1;
	}
	return SMSC_DEFER;
}

/* Receipts. */

static void
carrier_rcpt_run(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct rcpt_work	*rw = (struct rcpt_work *)w;

	rw->rv = store_receipt_add(s, rw->via, rw->r.smsc_id, rw->delivery,
	    rw->mt,
	    rw->r.status, rw->r.final, rw->r.delivered, rw->r.text);
}

static void
carrier_rcpt_done(struct pool_job *w)
{
	struct rcpt_work	*rw = (struct rcpt_work *)w;
	struct carrier		*c = rw->c;
	char			 id[2 * SMSC_ID_MAX], st[80];
	int			 mine = rw->rv == 0, busy = rw->rv == -1;

	log_info("- gateway receipt via=%s smsc-id=%s delivery=%" PRId64
	    " mt=%" PRId64 " status=%s final=%d matched=%d%s", rw->via,
	    log_quote(id, sizeof(id), rw->r.smsc_id), rw->delivery, rw->mt,
	    log_quote(st, sizeof(st), rw->r.status), rw->r.final, mine,
	    mine || busy ? "" : " stored=0 reason=\"not sent by this link\"");
	if (mine) {
		c->receipts++;
		carrier_charge(c, "receipt", rw->delivery ? rw->delivery :
		    rw->mt, rw->r.handset, rw->r.smsc_id, rw->mm7 ? "mms" :
		    "sms", rw->r.status, rw->via);
	}
	/*
	 * Not ours: stored nowhere, yet answered as taken (Kannel's 200,
	 * SMPP's ack) so that it is not sent again; MM7 says 4004.
	 */
	if (rw->req != NULL && rw->mm7)
		carrier_mm7_answer(rw->req, rw->tid, rw->ns, busy ? 3000 :
		    mine ? 1000 : 4004, busy ? "the store cannot take it now" :
		    mine ? NULL : "no such message was sent to this MMSC");
	else if (rw->req != NULL)
		carrier_http_text(rw->req, busy ? 503 : 200, busy ?
		    "Service Unavailable" : "OK", "text/plain; charset=UTF-8",
		    NULL, mine ? "ok\n" : "");
	else if (c->smsc != NULL)
		c->smsc->ops->ack(c->smsc, rw->r.token, !busy);
	free(rw);
}

static int
carrier_smsc_receipt(void *arg, const struct smsc_receipt *r)
{
	struct carrier		*c = arg;
	struct rcpt_work	*rw;

	if (c->stopping || (rw = calloc(1, sizeof(*rw))) == NULL)
		return 1;
	rw->c = c;
	rw->r = *r;
	snprintf(rw->via, sizeof(rw->via), "%s", c->smsc != NULL ?
	    c->smsc->ops->name : "");
	if (pool_submit(c->db, &rw->w, carrier_rcpt_run,
	    carrier_rcpt_done) == -1) {
		free(rw);
		return 1;
	}
	return SMSC_DEFER;
}

static void
carrier_smsc_sent(void *arg, void *cookie, const struct smsc_sent *st)
{
	struct carrier	*c = arg;

	deliver_sent(&c->dl, cookie, st);
}

static void
carrier_smsc_link(void *arg, int up, const char *why)
{
	struct carrier	*c = arg;

	log_info("- gateway smsc-%s smsc=\"%s\"%s%s%s", up ? "up" : "down",
	    c->smsc ? c->smsc->desc : "", why && *why ? " reason=\"" : "",
	    why ? why : "", why && *why ? "\"" : "");
	if (up)
		carrier_kick(c->gw);
}

/* Kannel's hooks on the -H listener. */

static const char *
carrier_header(void *arg, const char *name)
{
	return evhttp_find_header(arg, name);
}

/*
 * The duplicate key of a Kannel MO: Kannel's own id (%I) when the
 * get-url passes it, else FNV-1a over what identifies the MO.
 */
static void
carrier_kannel_key(const struct kannel_mo *k, char *out, size_t len)
{
	uint64_t	h = 0xcbf29ce484222325ULL;
	const char	*f[3] = { k->from, k->to, k->smsc };
	size_t		 i, j;

	if (k->id[0] != '\0') {
		snprintf(out, len, "K%.*s", (int)(len > 2 ? len - 2 : 0),
		    k->id);
		return;
	}
	for (i = 0; i < 3; i++)
		for (j = 0; j <= strlen(f[i]); j++) {
			h ^= (unsigned char)f[i][j];
			h *= 0x100000001b3ULL;
		}
	for (j = 0; j < k->data_len; j++) {
		h ^= k->data[j];
		h *= 0x100000001b3ULL;
	}
	snprintf(out, len, "k%016" PRIx64, h);
}

static void
carrier_http_mo(struct evhttp_request *req, void *arg)
{
	struct gateway		*gw = arg;
	struct carrier		*c = carrier_of(gw);
	const struct evhttp_uri	*uri = evhttp_request_get_evhttp_uri(req);
	struct evbuffer		*in = evhttp_request_get_input_buffer(req);
	struct kannel_mo	*k;
	struct smsc_mo		 mo;
	struct mo_work		*mw;
	const char		*q;
	char			 err[256], q2[600];
	size_t			 len;
	int			 rv;

	if (c == NULL || c->stopping) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	if ((k = calloc(1, sizeof(*k))) == NULL) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	if (evhttp_request_get_command(req) == EVHTTP_REQ_POST) {
		len = evbuffer_get_length(in);
		if (len > CARRIER_BODY_MAX) {
			snprintf(err, sizeof(err), "body over %d bytes",
			    CARRIER_BODY_MAX);
			rv = -1;
		} else
			rv = kannel_mo_post(k, carrier_header,
			    evhttp_request_get_input_headers(req),
			    evbuffer_pullup(in, -1), len, err, sizeof(err));
	} else {
		q = uri != NULL ? evhttp_uri_get_query(uri) : NULL;
		rv = kannel_mo_query(k, q ? q : "", q ? strlen(q) : 0, err,
		    sizeof(err));
	}
	if (rv == -1) {
		log_warnx("- gateway kannel-mo-refused reason=%s",
		    log_quote(q2, sizeof(q2), err));
		/* 400 with the reason; smsbox logs it, no SMS goes back. */
		carrier_http_text(req, 400, "Bad Request",
		    "text/plain; charset=UTF-8", NULL, err);
		free(k);
		return;
	}
	memset(&mo, 0, sizeof(mo));
	snprintf(mo.via, sizeof(mo.via), "kannel");
	if (carrier_mo_sender(c, mo.via, k->from, mo.from,
	    sizeof(mo.from)) == -1) {
		carrier_http_text(req, 400, "Bad Request",
		    "text/plain; charset=UTF-8", NULL,
		    "from is not an E.164 number\n");
		free(k);
		return;
	}
	snprintf(mo.to, sizeof(mo.to), "%s", k->to);
	mo.text_len = k->text_len < sizeof(mo.text) ? k->text_len :
	    sizeof(mo.text) - 1;
	memcpy(mo.text, k->text, mo.text_len);
	mo.binary = k->binary;
	carrier_kannel_key(k, mo.key, sizeof(mo.key));
	free(k);
	if ((mw = carrier_mo_work(c, &mo, 0)) == NULL) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	mw->req = req;
	if (carrier_mo_submit(c, mw) == -1) {
		free(mw);
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
	}
}

static void
carrier_http_dlr(struct evhttp_request *req, void *arg)
{
	struct gateway		*gw = arg;
	struct carrier		*c = carrier_of(gw);
	const struct evhttp_uri	*uri = evhttp_request_get_evhttp_uri(req);
	struct kannel_dlr	 d;
	struct rcpt_work	*rw;
	const char		*q;
	char			 err[256], *end;
	long long		 id;

	q = uri != NULL ? evhttp_uri_get_query(uri) : NULL;
	if (c == NULL || c->stopping) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	if (kannel_dlr_parse(&d, q ? q : "", q ? strlen(q) : 0, err,
	    sizeof(err)) == -1 || (d.id[0] != 'd' && d.id[0] != 't') ||
	    (id = strtoll(d.id + 1, &end, 10)) <= 0 || *end != '\0') {
		if (err[0] == '\0' || d.id[0] != '\0')
			snprintf(err, sizeof(err), "id is not one of ours");
		carrier_http_text(req, 400, "Bad Request",
		    "text/plain; charset=UTF-8", NULL, err);
		return;
	}
	if ((rw = calloc(1, sizeof(*rw))) == NULL) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	rw->c = c;
	rw->req = req;
	snprintf(rw->via, sizeof(rw->via), "kannel");
	if (d.id[0] == 'd')
		rw->delivery = id;
	else
		rw->mt = id;
	snprintf(rw->r.status, sizeof(rw->r.status), "%s",
	    kannel_dlr_name(d.type));
	rw->r.final = d.final;
	rw->r.delivered = (d.type & KANNEL_DLR_DELIVERED) != 0;
	snprintf(rw->r.text, sizeof(rw->r.text), "%.*s",
	    (int)sizeof(rw->r.text) - 1, d.answer);
	snprintf(rw->r.handset, sizeof(rw->r.handset), "%s", d.to);
	if (pool_submit(c->db, &rw->w, carrier_rcpt_run,
	    carrier_rcpt_done) == -1) {
		free(rw);
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
	}
}

/*
 * MM7 DeliveryReportReq from the MMSC (3GPP TS 23.140 §8.7.5): the
 * receipt of an MMS sent by SubmitReq, by its MessageID. The answer is
 * a DeliveryReportRsp: 1000 once stored, 3000 (HTTP 500) when the store
 * cannot take it now, so that the MMSC sends it again.
 */
static void
carrier_mm7_answer(struct evhttp_request *req, const char *tid,
    const char *ns, int code, const char *text)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(req);
	struct wbuf		 b;
	struct evbuffer		*eb = evbuffer_new();
	char			 err[256];

	wbuf_init(&b);
	if (mm7_report_rsp(tid, ns != NULL && *ns != '\0' ? ns : NULL, code,
	    text, &b, err, sizeof(err)) == -1 || wbuf_failed(&b) ||
	    eb == NULL) {
		wbuf_free(&b);
		if (eb != NULL)
			evbuffer_free(eb);
		carrier_http_text(req, 500, "Internal Server Error",
		    "text/plain; charset=UTF-8", NULL, err);
		return;
	}
	evhttp_add_header(h, "Content-Type", "text/xml; charset=\"utf-8\"");
	evbuffer_add(eb, b.data, b.len);
	evhttp_send_reply(req, code >= 2000 ? 500 : 200, code >= 2000 ?
	    "Internal Server Error" : "OK", eb);
	evbuffer_free(eb);
	wbuf_free(&b);
}

static void
carrier_http_mm7(struct evhttp_request *req, void *arg)
{
	struct gateway		*gw = arg;
	struct carrier		*c = carrier_of(gw);
	struct evbuffer		*in = evhttp_request_get_input_buffer(req);
	const char		*ct;
	struct mm7_report	 rep;
	struct rcpt_work	*rw;
	char			 err[256], q[600];
	size_t			 len = evbuffer_get_length(in);

	if (c == NULL || c->stopping) {
		carrier_http_text(req, 503, "Service Unavailable",
		    "text/plain; charset=UTF-8", NULL, "");
		return;
	}
	if (evhttp_request_get_command(req) != EVHTTP_REQ_POST) {
		evhttp_add_header(evhttp_request_get_output_headers(req),
		    "Allow", "POST");
		carrier_http_text(req, 405, "Method Not Allowed",
		    "text/plain; charset=UTF-8", NULL, "POST MM7 requests\n");
		return;
	}
	ct = evhttp_find_header(evhttp_request_get_input_headers(req),
	    "Content-Type");
	/* A phone's MMS to the short code: a photo (mmsmo.c). */
	if (mmsmo_is_deliver(evbuffer_pullup(in, -1), len)) {
		mmsmo_http(req, gw, carrier_kick);
		return;
	}
	if (len > MM7_RSP_MAX) {
		snprintf(err, sizeof(err), "request over %u bytes",
		    MM7_RSP_MAX);
		goto bad;
	}
	if (mm7_report_parse(evbuffer_pullup(in, -1), len, ct ? ct : "",
	    &rep, err, sizeof(err)) == -1) {
		/* 4004 Validation error, in the request's own terms. */
		log_warnx("- gateway mm7-refused reason=%s",
		    log_quote(q, sizeof(q), err));
		carrier_mm7_answer(req, rep.transaction_id, rep.mm7_ns, 4004,
		    err);
		return;
	}
	if ((rw = calloc(1, sizeof(*rw))) == NULL) {
		carrier_mm7_answer(req, rep.transaction_id, rep.mm7_ns, 3000,
		    "out of memory");
		return;
	}
	rw->c = c;
	rw->req = req;
	rw->mm7 = 1;
	snprintf(rw->via, sizeof(rw->via), "mm7");
	snprintf(rw->tid, sizeof(rw->tid), "%s", rep.transaction_id);
	snprintf(rw->ns, sizeof(rw->ns), "%s", rep.mm7_ns);
	snprintf(rw->r.smsc_id, sizeof(rw->r.smsc_id), "%.*s",
	    SMSC_ID_MAX - 1, rep.message_id);
	snprintf(rw->r.status, sizeof(rw->r.status), "%.31s", rep.status);
	rw->r.final = rep.final;
	rw->r.delivered = rep.delivered;
	snprintf(rw->r.text, sizeof(rw->r.text), "%.*s",
	    (int)sizeof(rw->r.text) - 1, rep.status_text);
	snprintf(rw->r.handset, sizeof(rw->r.handset), "%.*s",
	    SMSC_ADDR_MAX - 1, rep.recipient);
	if (pool_submit(c->db, &rw->w, carrier_rcpt_run,
	    carrier_rcpt_done) == -1) {
		free(rw);
		carrier_mm7_answer(req, rep.transaction_id, rep.mm7_ns, 3000,
		    "busy");
	}
	return;
bad:
	log_warnx("- gateway mm7-refused reason=%s",
	    log_quote(q, sizeof(q), err));
	carrier_http_text(req, 400, "Bad Request",
	    "text/plain; charset=UTF-8", NULL, err);
}

/*
 * The carrier listener (-C) and its doors, each with its proof: Kannel's
 * hooks the secret= of the sms-service's URLs and our dlr-url, MM7 the
 * MMSC's HTTP Basic credentials (livemail-gateway(8), CARRIER HOOKS).
 */
enum carrier_proof { CARRIER_PROOF_SECRET, CARRIER_PROOF_BASIC };

static const struct carrier_route {
	const char		*path;
	void			(*fn)(struct evhttp_request *, void *);
	enum carrier_proof	 proof;
} carrier_routes[] = {
	{ "/kannel/mo", carrier_http_mo, CARRIER_PROOF_SECRET },
	{ "/kannel/dlr", carrier_http_dlr, CARRIER_PROOF_SECRET },
	{ "/mm7", carrier_http_mm7, CARRIER_PROOF_BASIC },
};

/* A refusal; the connection closes, so nothing after it is read. */
static void
carrier_refuse(struct evhttp_request *req, int code, const char *reason,
    const char *body)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(req);

	evhttp_add_header(h, "Connection", "close");
	if (code == 401)
		evhttp_add_header(h, "WWW-Authenticate",
		    "Basic realm=\"livemail-carrier\"");
	carrier_http_text(req, code, reason, "text/plain; charset=UTF-8",
	    NULL, body);
}

/* 1 when req proves it comes from the carrier, as r asks. */
static int
carrier_proved(const struct gateway *gw, const struct carrier_route *r,
    struct evhttp_request *req)
{
	const struct conf_gateway	*g = &gw->conf.gateway;
	const struct evhttp_uri		*uri;
	const char			*q;
	char				 given[CONF_STR + 1];
	int				 ok;

	if (r->proof == CARRIER_PROOF_BASIC) {
		if (g->carrier_mm7_user[0] == '\0')
			/* A secret for Kannel, none for MM7: MM7 is shut. */
			return g->carrier_secret[0] == '\0';
		return allow_basic_eq(evhttp_find_header(
		    evhttp_request_get_input_headers(req), "Authorization"),
		    g->carrier_mm7_user, g->carrier_mm7_password);
	}
	if (g->carrier_secret[0] == '\0')
		return 1;
	uri = evhttp_request_get_evhttp_uri(req);
	q = uri != NULL ? evhttp_uri_get_query(uri) : NULL;
	if (q == NULL || kannel_secret(q, strlen(q), given,
	    sizeof(given)) == -1)
		return 0;
	ok = allow_secret_eq(given, strlen(given), g->carrier_secret);
	sodium_memzero(given, sizeof(given));
	return ok;
}

void
carrier_http_dispatch(struct evhttp_request *req, void *arg)
{
	struct gateway		*gw = arg;
	struct carrier		*c = carrier_of(gw);
	struct evhttp_connection *evcon = evhttp_request_get_connection(req);
	const struct evhttp_uri	*uri = evhttp_request_get_evhttp_uri(req);
	const struct sockaddr	*sa = evcon != NULL ?
				    evhttp_connection_get_addr(evcon) : NULL;
	const char		*path = uri ? evhttp_uri_get_path(uri) : NULL;
	char			 addr[64], err[128], p[160];
	size_t			 i;

	/* The peer first, before anything it sent is looked at. */
	allow_addr_text(sa, sizeof(struct sockaddr_storage), addr,
	    sizeof(addr));
	if (c == NULL || !allow_match(&c->allow, sa,
	    sizeof(struct sockaddr_storage))) {
		log_warnx("- gateway carrier-refused addr=%s code=403 "
		    "reason=\"not in carrier-allow\"", addr);
		carrier_refuse(req, 403, "Forbidden", "forbidden\n");
		return;
	}
	if (hdrcheck_framing(evhttp_request_get_input_headers(req), err,
	    sizeof(err)) == -1) {
		log_warnx("- gateway carrier-refused addr=%s code=400 "
		    "reason=\"%s\"", addr, err);
		carrier_refuse(req, 400, "Bad Request", "bad framing\n");
		return;
	}
	for (i = 0; path != NULL && i < sizeof(carrier_routes) /
	    sizeof(carrier_routes[0]); i++)
		if (strcmp(path, carrier_routes[i].path) == 0)
			break;
	if (path == NULL || i == sizeof(carrier_routes) /
	    sizeof(carrier_routes[0])) {
		carrier_http_text(req, 404, "Not Found",
		    "text/plain; charset=UTF-8", NULL, "not found\n");
		return;
	}
	if (!carrier_proved(gw, &carrier_routes[i], req)) {
		/* Who, never what: the secret given stays out of the log. */
		log_warnx("- gateway carrier-refused addr=%s path=%s code=401 "
		    "reason=\"%s\"", addr, log_quote(p, sizeof(p), path),
		    carrier_routes[i].proof == CARRIER_PROOF_BASIC ?
		    "wrong or missing MM7 credentials" :
		    "wrong or missing secret");
		carrier_refuse(req, 401, "Unauthorized", "unauthorized\n");
		return;
	}
	carrier_routes[i].fn(req, gw);
}

/* The listener's allow list, from carrier-allow; -1 with err. */
static int
carrier_allow_load(struct carrier *c, char *err, size_t errlen)
{
	struct allow	a;
	char		why[256];

	if (allow_parse(&a, c->gw->conf.gateway.carrier_allow, why,
	    sizeof(why)) == -1)
		return err_set(err, errlen, "carrier-allow: %s", why);
	c->allow = a;
	return 0;
}

/* Life. */

/* The SMSC's close finished: what it had in flight has reported. */
static void
carrier_smsc_closed(void *arg)
{
	struct carrier	*c = arg;

	c->smsc = c->dl.smsc = NULL;
	log_info("- gateway smsc-closed");
	c->gw->hooks.session_gone(c->gw);
}

int
carrier_start(struct gateway *gw, char *err, size_t errlen)
{
	const struct conf	*cf = &gw->conf;
	struct carrier		*c;
	struct smsc_cb		 cb = {
		.sent = carrier_smsc_sent,
		.mo = carrier_smsc_mo,
		.receipt = carrier_smsc_receipt,
		.link = carrier_smsc_link,
		.closed = carrier_smsc_closed,
	};
	struct outmsg_url	 mmsc;
	char			 why[512];
	const char		*host;

	if ((c = calloc(1, sizeof(*c))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	gw->carrier = c;
	c->gw = gw;
	deliver_init(&c->dl);
	TAILQ_INIT(&c->mo_q);
	if ((c->db = work_pool_new(gw->base, 1, gw->db_path,
	    CARRIER_PENDING, err, errlen)) == NULL)
		return -1;
	if (cf->gateway.charging_log[0] != '\0' &&
	    (c->charging = charging_open(cf->gateway.charging_log, err,
	    errlen)) == NULL)
		return -1;
	if (carrier_allow_load(c, err, errlen) == -1)
		return -1;
	/* Kannel calls back to our carrier listener, with the secret. */
	host = cf->gateway.carrier_listen.host;
	if (strcmp(host, "0.0.0.0") == 0 || strcmp(host, "::") == 0)
		host = "127.0.0.1";
	snprintf(c->dlr_url, sizeof(c->dlr_url), strchr(host, ':') ?
	    "http://[%s]:%d/kannel/dlr%s%s" : "http://%s:%d/kannel/dlr%s%s",
	    host, cf->gateway.carrier_listen.port,
	    cf->gateway.carrier_secret[0] ? "?secret=" : "",
	    cf->gateway.carrier_secret);
	if (cf->gateway.carrier_secret[0] == '\0')
		log_warnx("- gateway carrier-open reason=\"no carrier-secret: "
		    "the hooks trust every address of carrier-allow\"");
	else if (cf->gateway.carrier_mm7_user[0] == '\0')
		log_info("- gateway carrier-mm7-shut reason=\"a carrier-secret "
		    "and no carrier-mm7-user: /mm7 answers 401\"");

	cb.arg = c;
	if (cf->gateway.smpp[0] != '\0') {
		if ((c->smsc = smsc_open_smpp(gw->base, cf->gateway.smpp,
		    cf->gateway.country_code, &cb, why, sizeof(why))) == NULL) {
			snprintf(err, errlen, "-S: %s", why);
			return -1;
		}
	} else if (cf->gateway.kannel[0] != '\0' &&
	    (c->smsc = smsc_open_kannel(gw->base, cf->gateway.kannel,
	    c->dlr_url, cf->gateway.short_code[0] ? cf->gateway.short_code :
	    NULL, &cb, why, sizeof(why))) == NULL) {
		snprintf(err, errlen, "-K: %s", why);
		return -1;
	}
	if (cf->gateway.mmsc[0] != '\0' && outmsg_url_parse(cf->gateway.mmsc,
	    &mmsc, why, sizeof(why)) == -1) {
		snprintf(err, errlen, "mmsc %s: %s", cf->gateway.mmsc, why);
		return -1;
	}
	smtp_conf_defaults(&c->smtp);
	if (cf->gateway.smtp[0] != '\0') {
		if (smtp_url_parse(&c->smtp, cf->gateway.smtp, why,
		    sizeof(why)) == -1) {
			snprintf(err, errlen, "-M: %s", why);
			return -1;
		}
		snprintf(c->smtp.helo, sizeof(c->smtp.helo), "%s",
		    cf->server_name);
		c->have_smtp = 1;
	}
	log_info("- gateway carrier smsc=\"%s\" smtp=%s%s%d mmsc=\"%s\" "
	    "interface=%s charging=\"%s\"", c->smsc ? c->smsc->desc : "none",
	    c->have_smtp ? c->smtp.host : "none", c->have_smtp ? ":" : "",
	    c->have_smtp ? c->smtp.port : 0, cf->gateway.mmsc,
	    cf->gateway.mmsc_interface, cf->gateway.charging_log);
	c->dl.base = gw->base;
	c->dl.conf = &gw->conf;
	c->dl.db = c->db;
	c->dl.charging = c->charging;
	c->dl.smsc = c->smsc;
	c->dl.smtp = c->have_smtp ? &c->smtp : NULL;
	c->dl.kick = deliver_scan;
	deliver_scan(&c->dl);
	return 0;
}

void
carrier_kick(struct gateway *gw)
{
	if (gw->carrier != NULL)
		deliver_scan(&gw->carrier->dl);
}

void
carrier_tick(struct gateway *gw, int listening)
{
	struct carrier	*c = carrier_of(gw);

	if (c == NULL || (listening && time(NULL) < c->dl.wake_at))
		return;
	carrier_kick(gw);
}

void
carrier_reload(struct gateway *gw)
{
	struct carrier	*c = carrier_of(gw);
	char		 err[256];

	if (c != NULL && c->charging != NULL &&
	    charging_reopen(c->charging, err, sizeof(err)) == -1)
		log_warnx("- gateway charging-reopen reason=\"%s\"", err);
	if (c != NULL && carrier_allow_load(c, err, sizeof(err)) == -1)
		log_warnx("- gateway carrier-allow-kept reason=\"%s\"", err);
}

int
carrier_idle(struct gateway *gw)
{
	struct carrier	*c = carrier_of(gw);

	return c == NULL || c->smsc == NULL;
}

void
carrier_stop(struct gateway *gw)
{
	struct carrier	*c = carrier_of(gw);
	if (c == NULL || c->stopping)
		return;
	c->stopping = c->dl.stopping = 1;
	/*
	 * SMS in flight get their responses (or SMPP_LOCAL_CLOSED, and
	 * wait again) while the session unbinds; mail and MMSC requests
	 * are cut: their rows' leases run out and they go after restart.
	 */
	deliver_cancel_io(&c->dl);
	if (c->smsc != NULL)
		c->smsc->ops->close(c->smsc);
}

void
carrier_free(struct gateway *gw)
{
	struct carrier	*c = carrier_of(gw);
	struct mo_work	*mw;

	if (c == NULL)
		return;
	c->stopping = c->dl.stopping = 1;
	if (c->smsc != NULL) {
		/* Out of time: no callbacks any more. */
		c->smsc->ops->free(c->smsc);
		c->smsc = c->dl.smsc = NULL;
	}
	/* Completions run here and see stopping. */
	pool_free(c->db);
	while ((mw = TAILQ_FIRST(&c->mo_q)) != NULL) {
		/* Not stored, not acknowledged: the SMSC sends it again. */
		TAILQ_REMOVE(&c->mo_q, mw, entry);
		free(mw);
	}
	deliver_cancel_all(&c->dl);
	charging_close(c->charging);
	free(c);
	gw->carrier = NULL;
}
