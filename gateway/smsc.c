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
 * The SMSC drivers: SMPP 3.4 (gateway/smpp.c) and Kannel's sendsms
 * (gateway/kannel.c on gateway/httpc.c), behind struct smsc_ops.
 */

#include <sys/queue.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/event.h>

#include "httpc.h"
#include "kannel.h"
#include "smpp.h"
#include "smsc.h"

/* SMPP. */

struct smsc_smpp {
	struct smpp	*smpp;
	struct smpp_conf conf;
};

static struct smsc_smpp *
smsc_smpp_of(struct smsc *s)
{
	return s->impl;
}

static int
smsc_smpp_ready(struct smsc *s)
{
	return smpp_bound(smsc_smpp_of(s)->smpp);
}

/*
 * SMPP 3.4 §5.1.3: the statuses worth another try later; the rest are
 * final. RTHROTTLED and RMSGQFUL are retried inside the session and
 * only reach us when it closes.
 */
static enum smsc_result
smsc_smpp_class(uint32_t st)
{
	switch (st) {
	case SMPP_ESME_ROK:
		return SMSC_OK;
	case SMPP_LOCAL_CLOSED:
	case SMPP_ESME_RSYSERR:
	case SMPP_ESME_RTHROTTLED:
	case SMPP_ESME_RMSGQFUL:
	case SMPP_ESME_RX_T_APPN:
	case SMPP_ESME_RSUBMITFAIL:
		return SMSC_TEMPFAIL;
	default:
		return SMSC_PERMFAIL;
	}
}

static void
smsc_smpp_submitted(void *arg, void *cookie, const struct smpp_result *res)
{
	struct smsc		*s = arg;
	struct smsc_sent	 st;
	char			 why[128];

	memset(&st, 0, sizeof(st));
	st.result = smsc_smpp_class(res->status);
	st.smsc_id = res->status == 0 && res->message_id ? res->message_id :
	    "";
	st.part = res->part;
	st.nparts = res->nparts;
	st.possible_dup = res->possible_dup;
	if (res->status == SMPP_LOCAL_CLOSED)
		snprintf(why, sizeof(why), "the SMPP session closed");
	else if (res->status == SMPP_LOCAL_INVALID)
		snprintf(why, sizeof(why), "the text cannot be sent as SMS");
	else if (res->status != 0)
		snprintf(why, sizeof(why), "SMSC: %s (0x%08x)",
		    smpp_pdu_status_name(res->status), res->status);
	else
		why[0] = '\0';
	st.reason = why;
	s->cb.sent(s->cb.arg, cookie, &st);
}

static int
smsc_smpp_mo(void *arg, const struct smpp_mo *m)
{
	struct smsc	*s = arg;
	struct smsc_mo	*mo;
	int		 rv;

	if ((mo = calloc(1, sizeof(*mo))) == NULL)
		return SMPP_ESME_RX_T_APPN;
	snprintf(mo->via, sizeof(mo->via), "smpp");
	snprintf(mo->from, sizeof(mo->from), "%s", m->from);
	snprintf(mo->to, sizeof(mo->to), "%s", m->to);
	mo->text_len = m->text_len < sizeof(mo->text) ? m->text_len :
	    sizeof(mo->text) - 1;
	memcpy(mo->text, m->text, mo->text_len);
	mo->text[mo->text_len] = '\0';
	mo->binary = m->binary;
	snprintf(mo->key, sizeof(mo->key), "s%s", m->key);
	mo->token = m->token;
	rv = s->cb.mo(s->cb.arg, mo);
	free(mo);
	if (rv == SMSC_DEFER)
		return SMPP_DEFER;
	return rv == 0 ? SMPP_ESME_ROK : SMPP_ESME_RX_T_APPN;
}

static int
smsc_smpp_receipt(void *arg, const struct smpp_receipt *r)
{
	struct smsc		*s = arg;
	struct smsc_receipt	 rc;
	int			 rv;

	memset(&rc, 0, sizeof(rc));
	snprintf(rc.smsc_id, sizeof(rc.smsc_id), "%s", r->message_id);
	snprintf(rc.status, sizeof(rc.status), "%s", r->stat[0] ? r->stat :
	    "UNKNOWN");
	rc.final = r->final;
	rc.delivered = r->state == SMPP_STATE_DELIVERED ||
	    strcmp(r->stat, "DELIVRD") == 0;
	snprintf(rc.text, sizeof(rc.text), "stat:%s err:%s done:%s", r->stat,
	    r->err, r->done_date);
	snprintf(rc.handset, sizeof(rc.handset), "%s", r->from);
	rc.token = r->token;
	rv = s->cb.receipt(s->cb.arg, &rc);
	if (rv == SMSC_DEFER)
		return SMPP_DEFER;
	return rv == 0 ? SMPP_ESME_ROK : SMPP_ESME_RX_T_APPN;
}

static void
smsc_smpp_link(void *arg, int up, const char *why)
{
	struct smsc	*s = arg;

	if (s->cb.link != NULL)
		s->cb.link(s->cb.arg, up, why);
}

static void
smsc_smpp_closed(void *arg)
{
	struct smsc	*s = arg;
	struct smsc_cb	 cb = s->cb;

	free(s->impl);
	free(s);
	if (cb.closed != NULL)
		cb.closed(cb.arg);
}

static int
smsc_smpp_text(struct smsc *s, const char *to, const char *text, size_t len,
    int receipt, const char *ref, void *cookie, char *err, size_t errlen)
{
	(void)ref;
	return smpp_submit(smsc_smpp_of(s)->smpp, NULL, to, text, len,
	    receipt, cookie, err, errlen);
}

static int
smsc_smpp_binary(struct smsc *s, const char *to, const uint8_t *udh,
    size_t udh_len, const uint8_t *data, size_t len, int receipt,
    const char *ref, void *cookie, char *err, size_t errlen)
{
	(void)ref;
	/* data_coding 0x04: 8-bit data (GSM 03.38 §4), as WAP Push is. */
	return smpp_submit_data(smsc_smpp_of(s)->smpp, NULL, to, 0x04, udh,
	    udh_len, data, len, receipt, cookie, err, errlen);
}

static void
smsc_smpp_ack(struct smsc *s, uint64_t token, int ok)
{
	(void)smpp_ack(smsc_smpp_of(s)->smpp, token, ok ? SMPP_ESME_ROK :
	    SMPP_ESME_RX_T_APPN);
}

static void
smsc_smpp_close(struct smsc *s)
{
	/* smpp_close() unbinds; smsc_smpp_closed() frees. */
	smpp_close(smsc_smpp_of(s)->smpp);
}

static void
smsc_smpp_free(struct smsc *s)
{
	smpp_free(smsc_smpp_of(s)->smpp);
	free(s->impl);
	free(s);
}

static const struct smsc_ops smsc_smpp_ops = {
	.name = "smpp",
	.ready = smsc_smpp_ready,
	.text = smsc_smpp_text,
	.binary = smsc_smpp_binary,
	.ack = smsc_smpp_ack,
	.close = smsc_smpp_close,
	.free = smsc_smpp_free,
};

struct smsc *
smsc_open_smpp(struct event_base *base, const char *url, const char *cc,
    const struct smsc_cb *cb, char *err, size_t errlen)
{
	struct smsc		*s;
	struct smsc_smpp	*p;
	struct smpp_cb		 scb = {
		.link = smsc_smpp_link,
		.submitted = smsc_smpp_submitted,
		.mo = smsc_smpp_mo,
		.receipt = smsc_smpp_receipt,
		.closed = smsc_smpp_closed,
	};

	if ((s = calloc(1, sizeof(*s))) == NULL ||
	    (p = calloc(1, sizeof(*p))) == NULL) {
		free(s);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	s->ops = &smsc_smpp_ops;
	s->cb = *cb;
	s->impl = p;
	smpp_conf_defaults(&p->conf);
	if (cc != NULL && *cc != '\0')
		snprintf(p->conf.country_code, sizeof(p->conf.country_code),
		    "%s", cc);
	if (smpp_url_parse(&p->conf, url, err, errlen) == -1)
		goto fail;
	snprintf(s->desc, sizeof(s->desc), "smpp %.15s@%.60s:%d",
	    p->conf.system_id, p->conf.host, p->conf.port);
	scb.arg = s;
	if ((p->smpp = smpp_open(base, &p->conf, &scb, err, errlen)) == NULL)
		goto fail;
	return s;
fail:
	free(p);
	free(s);
	return NULL;
}

void
smsc_stats(struct smsc *s, char *buf, size_t len)
{
	struct smpp_stats	st;

	if (s == NULL || s->ops != &smsc_smpp_ops) {
		snprintf(buf, len, "driver=%s", s ? s->ops->name : "none");
		return;
	}
	smpp_stats(smsc_smpp_of(s)->smpp, &st);
	snprintf(buf, len, "driver=smpp bound=%d queued=%lu inflight=%lu "
	    "submitted=%lu accepted=%lu failed=%lu resent=%lu throttled=%lu "
	    "mo=%lu receipts=%lu duplicates=%lu nacks=%lu binds=%lu drops=%lu",
	    smpp_bound(smsc_smpp_of(s)->smpp), st.queued, st.inflight,
	    st.submitted, st.accepted, st.failed, st.resent, st.throttled,
	    st.mo, st.receipts, st.duplicates, st.nacks, st.binds, st.drops);
}

/* Kannel's sendsms. */

struct smsc_kreq;
TAILQ_HEAD(smsc_kreqs, smsc_kreq);

struct smsc_kannel {
	struct event_base	*base;
	struct kannel_conf	 conf;
	char			 from[32];	/* our short code, or "" */
	struct smsc_kreqs	 reqs;
};

struct smsc_kreq {
	TAILQ_ENTRY(smsc_kreq)	 entry;
	struct smsc		*s;
	struct httpc		*h;
	void			*cookie;
};

static int
smsc_kannel_ready(struct smsc *s)
{
	(void)s;
	return 1;	/* each SMS is a request; a refusal says more */
}

static void
smsc_kannel_done(void *arg, int status, const char *body, size_t len,
    const char *why)
{
	struct smsc_kreq	*k = arg;
	struct smsc		*s = k->s;
	struct smsc_kannel	*p = s->impl;
	struct smsc_sent	 st;
	char			 reason[256];
	void			*cookie = k->cookie;

	TAILQ_REMOVE(&p->reqs, k, entry);
	free(k);
	memset(&st, 0, sizeof(st));
	st.part = st.nparts = 1;
	st.smsc_id = "";
	/* sendsms: 202 "0: Accepted for delivery" or "3: Queued ..." */
	if (status >= 200 && status < 300) {
		st.result = SMSC_OK;
		reason[0] = '\0';
	} else {
		st.result = status >= 400 && status < 500 ? SMSC_PERMFAIL :
		    SMSC_TEMPFAIL;
		if (status == 0)
			snprintf(reason, sizeof(reason), "Kannel: %s", why);
		else
			snprintf(reason, sizeof(reason), "Kannel: HTTP %d %.*s",
			    status, (int)(len > 120 ? 120 : len), body);
		reason[strcspn(reason, "\r\n")] = '\0';
	}
	st.reason = reason;
	s->cb.sent(s->cb.arg, cookie, &st);
}

static int
smsc_kannel_send(struct smsc *s, const struct kannel_mt *mt, void *cookie,
    char *err, size_t errlen)
{
	struct smsc_kannel	*p = s->impl;
	struct smsc_kreq	*k;
	struct httpc_req	 r;
	char			*path;

	if ((path = malloc(KANNEL_URL_MAX)) == NULL ||
	    (k = calloc(1, sizeof(*k))) == NULL) {
		free(path);
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (kannel_sendsms_path(&p->conf, mt, path, KANNEL_URL_MAX, err,
	    errlen) == -1) {
		free(path);
		free(k);
		return -1;
	}
	memset(&r, 0, sizeof(r));
	r.host = p->conf.host;
	r.port = p->conf.port;
	r.method = "GET";
	r.path = path;
	r.timeout = 30;
	k->s = s;
	k->cookie = cookie;
	TAILQ_INSERT_TAIL(&p->reqs, k, entry);
	k->h = httpc_request(p->base, &r, smsc_kannel_done, k, err, errlen);
	free(path);
	if (k->h == NULL) {
		TAILQ_REMOVE(&p->reqs, k, entry);
		free(k);
		return -1;
	}
	return 1;
}

/* What every sendsms of ours carries: from, to, our id, the receipt. */
static void
smsc_kannel_mt(struct smsc *s, struct kannel_mt *mt, const char *to,
    const char *ref, int receipt)
{
	const struct smsc_kannel	*p = s->impl;

	memset(mt, 0, sizeof(*mt));
	mt->from = p->from[0] ? p->from : NULL;
	mt->to = to;
	mt->id = ref;
	mt->want_receipt = receipt;
}

static int
smsc_kannel_text(struct smsc *s, const char *to, const char *text,
    size_t len, int receipt, const char *ref, void *cookie, char *err,
    size_t errlen)
{
	struct kannel_mt	mt;

	/* Kannel splits long texts itself (sendsms-user max-messages). */
	smsc_kannel_mt(s, &mt, to, ref, receipt);
	mt.text = text;
	mt.text_len = len;
	return smsc_kannel_send(s, &mt, cookie, err, errlen);
}

static int
smsc_kannel_binary(struct smsc *s, const char *to, const uint8_t *udh,
    size_t udh_len, const uint8_t *data, size_t len, int receipt,
    const char *ref, void *cookie, char *err, size_t errlen)
{
	struct kannel_mt	mt;

	smsc_kannel_mt(s, &mt, to, ref, receipt);
	mt.udh = udh;
	mt.udh_len = udh_len;
	mt.data = data;
	mt.data_len = len;
	return smsc_kannel_send(s, &mt, cookie, err, errlen);
}

static void
smsc_kannel_ack(struct smsc *s, uint64_t token, int ok)
{
	(void)s;
	(void)token;
	(void)ok;
}

static void
smsc_kannel_free(struct smsc *s)
{
	struct smsc_kannel	*p = s->impl;
	struct smsc_kreq	*k;

	/* What is in flight stays "sending" and is tried after restart. */
	while ((k = TAILQ_FIRST(&p->reqs)) != NULL) {
		TAILQ_REMOVE(&p->reqs, k, entry);
		httpc_cancel(k->h);
		free(k);
	}
	free(p);
	free(s);
}

static void
smsc_kannel_close(struct smsc *s)
{
	struct smsc_cb	cb = s->cb;

	/* Requests in flight are cancelled: their rows' leases run out. */
	smsc_kannel_free(s);
	if (cb.closed != NULL)
		cb.closed(cb.arg);
}

static const struct smsc_ops smsc_kannel_ops = {
	.name = "kannel",
	.ready = smsc_kannel_ready,
	.text = smsc_kannel_text,
	.binary = smsc_kannel_binary,
	.ack = smsc_kannel_ack,
	.close = smsc_kannel_close,
	.free = smsc_kannel_free,
};

struct smsc *
smsc_open_kannel(struct event_base *base, const char *url,
    const char *dlr_url, const char *from, const struct smsc_cb *cb,
    char *err, size_t errlen)
{
	struct smsc		*s;
	struct smsc_kannel	*p;

	if ((s = calloc(1, sizeof(*s))) == NULL ||
	    (p = calloc(1, sizeof(*p))) == NULL) {
		free(s);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	s->ops = &smsc_kannel_ops;
	s->cb = *cb;
	s->impl = p;
	p->base = base;
	TAILQ_INIT(&p->reqs);
	if (kannel_url_parse(&p->conf, url, err, errlen) == -1) {
		free(p);
		free(s);
		return NULL;
	}
	if (from != NULL)
		snprintf(p->from, sizeof(p->from), "%s", from);
	if (dlr_url != NULL)
		snprintf(p->conf.dlr_url, sizeof(p->conf.dlr_url), "%s",
		    dlr_url);
	snprintf(s->desc, sizeof(s->desc), "kannel %.60s:%d%.40s", p->conf.host,
	    p->conf.port, p->conf.path);
	return s;
}
