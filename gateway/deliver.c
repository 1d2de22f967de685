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

#include <ctype.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "carrier.h"
#include "charging.h"
#include "conf.h"
#include "gateway.h"
#include "gsm.h"
#include "httpc.h"
#include "log.h"
#include "mail.h"
#include "mm7.h"
#include "mms.h"
#include "outmsg.h"
#include "smsc.h"
#include "smtp.h"
#include "store.h"
#include "valid.h"
#include "wbuf.h"
#include "work.h"
#include "wsp.h"

#define DELIVER_PARTS_MAX	8	/* SMS of one WAP Push */
#define DELIVER_IDS_MAX		16
#define DELIVER_EXPIRY		(7 * 86400)	/* MMS notification */

enum out_kind {
	OUT_DELIVERY,
	OUT_MT
};

enum out_how {
	OUT_NONE,	/* nothing to send: a link */
	OUT_TEXT,	/* an SMS text */
	OUT_BINARY,	/* binary SMS (WAP Push) */
	OUT_HTTP,	/* POST to the MMSC (MM7, MM1) */
	OUT_MAIL,	/* SMTP */
	OUT_FAIL,	/* cannot be made: fail it */
	OUT_WAIT	/* no way out now: wait */
};

struct out {
	struct work		 w;
	TAILQ_ENTRY(out)	 entry;
	struct carrier		*c;
	enum out_kind		 kind;
	enum out_how		 how;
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

/* The parts' ids, stored as each comes, before a receipt can. */
struct out_part {
	struct work	w;
	char		smsc_id[SMSC_ID_MAX];
	int64_t		delivery, mt;
};

static void	deliver_finish(struct out *);
static void	deliver_free(struct out *);

/* Building the payload, in the store thread. */

static void
deliver_wait(struct out *o, const char *why)
{
	o->how = OUT_WAIT;
	snprintf(o->reason, sizeof(o->reason), "%s", why);
}

static void
deliver_fail(struct out *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void
deliver_fail(struct out *o, const char *fmt, ...)
{
	va_list	ap;

	o->how = OUT_FAIL;
	va_start(ap, fmt);
	vsnprintf(o->reason, sizeof(o->reason), fmt, ap);
	va_end(ap);
}

/* A WSP push PDU as binary SMS parts. */
static void
deliver_push(struct out *o, struct wbuf *body, unsigned ctype, unsigned app)
{
	struct wbuf	pdu;
	char		err[256];

	wbuf_init(&pdu);
	wsp_push_encode(&pdu, (uint8_t)(o->id & 0xff), ctype, app,
	    body->data, body->len);
	if (wbuf_failed(&pdu) || (o->parts = calloc(DELIVER_PARTS_MAX,
	    sizeof(*o->parts))) == NULL) {
		wbuf_free(&pdu);
		deliver_wait(o, "out of memory");
		return;
	}
	o->nparts = wsp_push_sms(pdu.data, pdu.len, (unsigned)(o->id & 0xff),
	    o->parts, DELIVER_PARTS_MAX, err, sizeof(err));
	wbuf_free(&pdu);
	if (o->nparts < 1)
		deliver_fail(o, "WAP Push: %s", err);
	else
		o->how = OUT_BINARY;
}

static void
deliver_take(struct out *o, struct wbuf *b)
{
	o->body = wbuf_take(b, &o->bodylen);
}

/* The MMS content: SMIL, the picture or video, the text. */
static int
deliver_mms_parts(struct store *s, const struct store_message *m,
    struct store_media *md, struct wbuf *smil, struct mms_part *parts,
    char *err, size_t errlen)
{
	int	video;

	memset(md, 0, sizeof(*md));
	video = store_media_get(s, m->id, 0, "3gp", md) == 0;
	if (!video && store_media_get(s, m->id, 0, "gif", md) != 0) {
		snprintf(err, errlen, "the message has no GIF or 3GP");
		return -1;
	}
	wbuf_init(smil);
	if (mms_smil(smil, video ? "face.3gp" : "face.gif", video, "text.txt",
	    10000, 176, 208, err, errlen) == -1)
		return -1;
	memset(parts, 0, 3 * sizeof(*parts));
	parts[0].content_type = "application/smil";
	parts[0].content_id = "<smil>";
	parts[0].location = "smil.xml";
	parts[0].data = smil->data;
	parts[0].len = smil->len;
	parts[1].content_type = video ? "video/3gpp" : "image/gif";
	parts[1].content_id = video ? "<face.3gp>" : "<face.gif>";
	parts[1].location = video ? "face.3gp" : "face.gif";
	parts[1].data = md->bytes;
	parts[1].len = md->len;
	parts[2].content_type = "text/plain";
	parts[2].charset = "utf-8";
	parts[2].content_id = "<text.txt>";
	parts[2].location = "text.txt";
	parts[2].data = (const uint8_t *)m->text;
	parts[2].len = strlen(m->text);
	return 0;
}

static void
deliver_mms(struct store *s, struct out *o, const struct conf *cf,
    const struct store_message *m, const char *from)
{
	struct store_media	md;
	struct mms_part		parts[3];
	struct mms_message	mm;
	struct mm7_submit	req;
	struct mms_notification	n;
	struct wbuf		b, smil;
	char			err[256], loc[1024], subj[96], to[96], tid[48];
	int			rv;

	snprintf(subj, sizeof(subj), "LiveMail from %s", from[0] ? from :
	    "a friend");
	wbuf_init(&b);
	wbuf_init(&smil);
	memset(&md, 0, sizeof(md));
	if (strcmp(cf->gateway.mmsc_interface, "push") == 0 ||
	    cf->gateway.mmsc[0] == '\0') {
		/* WAP-209 §6.2: the phone fetches it from wapd. */
		if (store_media_stat(s, m->id, 0, "3gp", &md) != 0 &&
		    store_media_stat(s, m->id, 0, "gif", &md) != 0)
			md.len = 0;
		snprintf(loc, sizeof(loc), "%s/mms/%s", cf->base_url, m->token);
		memset(&n, 0, sizeof(n));
		n.transaction_id = m->token;
		n.subject = subj;
		n.size = (uint32_t)md.len + 2048;
		n.expiry = DELIVER_EXPIRY;
		n.location = loc;
		if (mms_notification_ind(&n, &b, err, sizeof(err)) == -1)
			deliver_fail(o, "MMS notification: %s", err);
		else
			deliver_push(o, &b, WSP_CT_MMS, WSP_APP_MMS_UA);
		snprintf(o->via, sizeof(o->via), "push");
		wbuf_free(&b);
		return;
	}
	if (deliver_mms_parts(s, m, &md, &smil, parts, err, sizeof(err)) ==
	    -1) {
		deliver_fail(o, "MMS: %s", err);
		goto out;
	}
	if (strcmp(cf->gateway.mmsc_interface, "mm7") == 0) {
		memset(&req, 0, sizeof(req));
		snprintf(tid, sizeof(tid), "lm-%s-%d", o->ref, o->attempts);
		req.transaction_id = tid;
		req.vasp_id = cf->gateway.mm7_vasp_id;
		req.vas_id = cf->gateway.mm7_vas_id;
		req.sender = cf->gateway.short_code[0] ?
		    cf->gateway.short_code : "livemail";
		req.to = o->address;
		req.subject = subj;
		req.delivery_report = 1;
		req.parts = parts;
		req.nparts = 3;
		rv = mm7_submit_req(&req, &b, o->ctype, sizeof(o->ctype), err,
		    sizeof(err));
		snprintf(o->via, sizeof(o->via), "mm7");
	} else {
		memset(&mm, 0, sizeof(mm));
		snprintf(to, sizeof(to), "%.32s/TYPE=PLMN", o->address);
		mm.transaction_id = o->ref;
		mm.date = (time_t)m->created;
		mm.to = to;
		mm.subject = subj;
		mm.parts = parts;
		mm.nparts = 3;
		mm.start = "<smil>";
		rv = mms_send_req(&mm, &b, err, sizeof(err));
		snprintf(o->ctype, sizeof(o->ctype), "%s", MMS_CONTENT_TYPE);
		snprintf(o->via, sizeof(o->via), "mm1");
	}
	if (rv == -1)
		deliver_fail(o, "MMS: %s", err);
	else {
		deliver_take(o, &b);
		o->how = o->body ? OUT_HTTP : OUT_WAIT;
	}
out:
	wbuf_free(&b);
	wbuf_free(&smil);
	store_media_free(&md);
}

static void
deliver_prepare(struct store *s, struct carrier *c, struct out *o,
    const struct store_delivery *d)
{
	const struct conf	*cf = &c->gw->conf;
	struct store_message	 m;
	struct store_user	 u;
	struct store_device	 dev;
	struct store_media	 md;
	struct mail_msg		 mail;
	struct wbuf		 b;
	struct wsp_si		 si;
	char			 url[1024], from[STORE_MSISDN_MAX + 8];
	char			 err[256], subj[96], text[1024];
	char			 addr[STORE_EMAIL_MAX + 1];
	const char		*ch = d->channel;

	if (store_message_get_id(s, d->message, &m) != 0) {
		deliver_fail(o, "the message is gone");
		return;
	}
	snprintf(url, sizeof(url), "%s/m/%s", cf->base_url, m.token);
	from[0] = '\0';
	if (m.sender != 0 && store_user_get(s, m.sender, &u) == 0)
		snprintf(from, sizeof(from), "%.*s", (int)sizeof(from) - 1,
		    u.msisdn[0] ? u.msisdn :
		    u.email);
	if (d->address[0] == '+' && store_block_get(s, d->address) == 1) {
		deliver_fail(o, "the recipient sent STOP");
		return;
	}
	/* The phone's device, as wapd last saw it, chooses the channel. */
	if (d->address[0] == '+' && store_device_get(s, d->address, &dev) ==
	    0)
		ch = outmsg_channel(ch, dev.accept, dev.user_agent);
	snprintf(o->channel, sizeof(o->channel), "%s", ch);

	if (strcmp(ch, "link") == 0) {
		o->how = OUT_NONE;
		snprintf(o->via, sizeof(o->via), "none");
	} else if (strcmp(ch, "sms") == 0) {
		outmsg_link_text(from, m.text, url, text, sizeof(text));
		if ((o->text = strdup(text)) == NULL)
			deliver_wait(o, "out of memory");
		else
			o->how = OUT_TEXT;
	} else if (strcmp(ch, "wappush") == 0) {
		memset(&si, 0, sizeof(si));
		snprintf(subj, sizeof(subj), "LiveMail from %s", from[0] ?
		    from : "a friend");
		si.href = url;
		si.text = subj;
		si.created = (time_t)m.created;
		wbuf_init(&b);
		if (wsp_si_encode(&si, &b, err, sizeof(err)) == -1)
			deliver_fail(o, "WAP Push: %s", err);
		else
			deliver_push(o, &b, WSP_CT_SIC, WSP_APP_WML_UA);
		wbuf_free(&b);
	} else if (strcmp(ch, "mms") == 0)
		deliver_mms(s, o, cf, &m, from);
	else if (strcmp(ch, "email") == 0) {
		snprintf(o->via, sizeof(o->via), "smtp");
		memset(&md, 0, sizeof(md));
		(void)store_media_get(s, m.id, 0, "gif", &md);
		snprintf(subj, sizeof(subj), "A LiveMail from %s", from[0] ?
		    from : "a friend");
		memset(&mail, 0, sizeof(mail));
		mail.from = cf->gateway.mail_from;
		mail.to = d->address;
		mail.subject = subj;
		mail.text = m.text;
		mail.link = url;
		mail.gif = md.bytes;
		mail.gif_len = md.len;
		if (mail_from_addr(cf->gateway.mail_from, addr,
		    sizeof(addr)) == -1 || strchr(addr, '@') == NULL)
			snprintf(addr, sizeof(addr), "livemail@localhost");
		mail.message_id_domain = strchr(addr, '@') + 1;
		mail.date = time(NULL);
		wbuf_init(&b);
		if (mail_build(&mail, &b, err, sizeof(err)) == -1)
			deliver_fail(o, "e-mail: %s", err);
		else {
			deliver_take(o, &b);
			o->how = o->body ? OUT_MAIL : OUT_WAIT;
		}
		wbuf_free(&b);
		store_media_free(&md);
	} else
		deliver_fail(o, "unknown channel %s", ch);
}

/* The scan: due work claimed in the store thread. */

struct scan {
	struct work		 w;
	struct carrier		*c;
	int			 slots;
	int			 smsc;		/* an SMSC is configured */
	struct out_list		 outs;
	int64_t			 ids[CARRIER_OUT_MAX];
	int			 nids;
};

static int
scan_mt_cb(void *arg, const struct store_mt *mt)
{
	struct scan	*sc = arg;

	sc->ids[sc->nids++] = mt->id;
	return sc->nids >= sc->slots;
}

static int
scan_dlv_cb(void *arg, const struct store_delivery *d)
{
	struct scan	*sc = arg;

	sc->ids[sc->nids++] = d->id;
	return sc->nids >= sc->slots;
}

static struct out *
scan_out(struct scan *sc, enum out_kind kind, int64_t id)
{
	struct out	*o;

	if ((o = calloc(1, sizeof(*o))) == NULL)
		return NULL;
	o->c = sc->c;
	o->kind = kind;
	o->id = id;
	snprintf(o->ref, sizeof(o->ref), "%c%" PRId64, kind == OUT_MT ? 't' :
	    'd', id);
	TAILQ_INSERT_TAIL(&sc->outs, o, entry);
	return o;
}

static void
scan_run(struct work *w, struct store *s)
{
	struct scan		*sc = (struct scan *)w;
	struct store_mt		 mt;
	struct store_delivery	 d;
	struct out		*o;
	int64_t			 now = (int64_t)time(NULL);
	int			 i, n, tx;

	/* One commit for all the attempts of a scan. */
	tx = store_tx_begin(s) == 0;
	(void)store_delivery_expire(s);
	/* MTs (replies, codes) first: someone waits for them. */
	sc->nids = 0;
	if (sc->smsc && store_mt_due(s, now, sc->slots, scan_mt_cb, sc) == 0)
		for (i = 0, n = sc->nids; i < n; i++) {
			if (store_mt_attempt(s, sc->ids[i], CARRIER_LEASE) != 0 ||
			    store_mt_get(s, sc->ids[i], &mt) != 0 ||
			    (o = scan_out(sc, OUT_MT, mt.id)) == NULL)
				continue;
			sc->slots--;
			o->attempts = mt.attempts;
			snprintf(o->channel, sizeof(o->channel), "sms");
			snprintf(o->mtkind, sizeof(o->mtkind), "%s", mt.kind);
			snprintf(o->address, sizeof(o->address), "%s", mt.dest);
			if (store_block_get(s, mt.dest) == 1 &&
			    strcmp(mt.kind, "reply") != 0)
				deliver_fail(o, "the recipient sent STOP");
			else if ((o->text = strdup(mt.text)) == NULL)
				deliver_wait(o, "out of memory");
			else
				o->how = OUT_TEXT;
		}
	sc->nids = 0;
	if (sc->slots > 0 && store_delivery_due(s, now, sc->slots,
	    scan_dlv_cb, sc) == 0)
		for (i = 0, n = sc->nids; i < n; i++) {
			if (store_delivery_get(s, sc->ids[i], &d) != 0 ||
			    (o = scan_out(sc, OUT_DELIVERY, d.id)) == NULL)
				continue;
			o->message = d.message;
			snprintf(o->address, sizeof(o->address), "%s",
			    d.address);
			deliver_prepare(s, sc->c, o, &d);
			if (store_delivery_attempt(s, d.id, o->channel,
			    CARRIER_LEASE) != 0) {
				/* Someone else has it now. */
				TAILQ_REMOVE(&sc->outs, o, entry);
				free(o->text);
				free(o->parts);
				free(o->body);
				free(o);
				continue;
			}
			o->attempts = d.attempts + 1;
		}
	if (tx && store_tx_commit(s) == -1) {
		/* Nothing was claimed: send nothing, the rows stay due. */
		while ((o = TAILQ_FIRST(&sc->outs)) != NULL) {
			TAILQ_REMOVE(&sc->outs, o, entry);
			deliver_free(o);
		}
	}
}

/* Outcomes. */

static void
deliver_http_done(void *arg, int status, const char *body, size_t len,
    const char *why)
{
	struct out		*o = arg;
	struct mm7_submit_rsp	 rsp;
	char			 err[256];

	o->h = NULL;
	if (status == 0) {
		o->worst = SMSC_TEMPFAIL;
		snprintf(o->reason, sizeof(o->reason), "MMSC: %s", why);
	} else if (strcmp(o->via, "mm7") == 0 &&
	    mm7_submit_rsp_parse(body, len, &rsp, err, sizeof(err)) == 0) {
		/* 23.140 §8.7.1: the status, not the HTTP code, decides. */
		switch (mm7_status_class(rsp.status_code)) {
		case MM7_OK:
			o->worst = SMSC_OK;
			if (rsp.message_id[0] != '\0')
				snprintf(o->ids[o->nids++], SMSC_ID_MAX, "%.*s",
				    SMSC_ID_MAX - 1, rsp.message_id);
			break;
		case MM7_TEMPFAIL:
			o->worst = SMSC_TEMPFAIL;
			break;
		default:
			o->worst = SMSC_PERMFAIL;
			break;
		}
		if (o->worst != SMSC_OK)
			snprintf(o->reason, sizeof(o->reason), "MMSC: %d %.200s",
			    rsp.status_code, rsp.status_text);
	} else if (strcmp(o->via, "mm7") == 0) {
		o->worst = status >= 500 ? SMSC_TEMPFAIL : SMSC_PERMFAIL;
		snprintf(o->reason, sizeof(o->reason), "MMSC: HTTP %d, %.200s",
		    status, err);
	} else {
		/* MM1: m-send-conf; the HTTP status is what we go by. */
		o->worst = status >= 200 && status < 300 ? SMSC_OK :
		    status >= 400 && status < 500 ? SMSC_PERMFAIL :
		    SMSC_TEMPFAIL;
		if (o->worst != SMSC_OK)
			snprintf(o->reason, sizeof(o->reason), "MMSC: HTTP %d",
			    status);
	}
	o->reported = o->nparts = 1;
	deliver_finish(o);
}

static void
deliver_mail_done(void *arg, enum smtp_result r, int code, const char *reply)
{
	struct out	*o = arg;

	(void)code;
	o->smtp = NULL;
	o->worst = r == SMTP_OK ? SMSC_OK : r == SMTP_TEMPFAIL ?
	    SMSC_TEMPFAIL : SMSC_PERMFAIL;
	if (r != SMTP_OK)
		snprintf(o->reason, sizeof(o->reason), "mail relay: %s",
		    reply);
	o->reported = o->nparts = 1;
	deliver_finish(o);
}

static void
part_run(struct work *w, struct store *s)
{
	struct out_part	*p = (struct out_part *)w;

	(void)store_part_add(s, p->smsc_id, p->delivery, p->mt);
}

static void
part_done(struct work *w)
{
	free(w);
}

void
deliver_sent(struct carrier *c, void *cookie, const struct smsc_sent *st)
{
	struct out	*o = cookie;
	struct out_part	*p;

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
			if (work_submit(c->db, &p->w, part_run, part_done) ==
			    -1)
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
		deliver_finish(o);
}

/*
 * Outcomes go to the store in batches, one transaction each: a commit
 * waits for the disk (synchronous=FULL), and the outcomes that finish
 * while one is written share the next.
 */
struct results {
	struct work		 w;
	struct carrier		*c;
	struct out_list		 list;
};

static void
result_one(struct store *s, struct out *o)
{
	int	i;

	for (i = 0; i < o->nids && strcmp(o->via, "mm7") == 0; i++)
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
results_run(struct work *w, struct store *s)
{
	struct results	*rs = (struct results *)w;
	struct out	*o;
	int		 tx = store_tx_begin(s) == 0;

	TAILQ_FOREACH(o, &rs->list, entry)
		result_one(s, o);
	if (tx && store_tx_commit(s) == -1)
		/* Each on its own, then (the leases cover a crash). */
		TAILQ_FOREACH(o, &rs->list, entry)
			result_one(s, o);
}

static void
deliver_free(struct out *o)
{
	free(o->text);
	free(o->parts);
	free(o->body);
	free(o);
}

static void
result_done(struct carrier *c, struct out *o)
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
	(void)charging_write(c->charging, &rec);
	log_info("- gateway %s id=%" PRId64 " channel=%s via=%s to=%s "
	    "state=%s attempts=%d parts=%d%s%s%s%s", rec.event, o->id,
	    o->channel, o->via, o->address, o->state, o->attempts, rec.parts,
	    o->possible_dup ? " possible-duplicate=1" : "",
	    o->reason[0] ? " reason=\"" : "", o->reason,
	    o->reason[0] ? "\"" : "");
	deliver_free(o);
}

static void	results_flush(struct carrier *);

static void
results_done(struct work *w)
{
	struct results	*rs = (struct results *)w;
	struct carrier	*c = rs->c;
	struct out	*o;

	while ((o = TAILQ_FIRST(&rs->list)) != NULL) {
		TAILQ_REMOVE(&rs->list, o, entry);
		result_done(c, o);
	}
	free(rs);
	c->results_busy = 0;
	results_flush(c);
	carrier_kick(c->gw);
}

static void
results_flush(struct carrier *c)
{
	struct results	*rs;

	if (c->results_busy || TAILQ_EMPTY(&c->done_q) ||
	    (rs = calloc(1, sizeof(*rs))) == NULL)
		return;
	rs->c = c;
	TAILQ_INIT(&rs->list);
	TAILQ_CONCAT(&rs->list, &c->done_q, entry);
	if (work_submit(c->db, &rs->w, results_run, results_done) == -1) {
		/* Try with the next outcome; the leases cover the rest. */
		TAILQ_CONCAT(&c->done_q, &rs->list, entry);
		free(rs);
		return;
	}
	c->results_busy = 1;
}

static void
deliver_finish(struct out *o)
{
	struct carrier		*c = o->c;
	const struct conf	*cf = &c->gw->conf;

	TAILQ_REMOVE(&c->outs, o, entry);
	c->nouts--;
	o->next_try = 0;
	if (o->worst == SMSC_OK) {
		snprintf(o->state, sizeof(o->state), "sent");
		c->sent++;
		/* At least once: say so where the operator looks. */
		if (o->possible_dup)
			snprintf(o->reason, sizeof(o->reason), "possible "
			    "duplicate: sent again after the SMSC link broke");
	} else if (o->worst == SMSC_PERMFAIL ||
	    o->attempts >= cf->gateway.delivery_attempts) {
		snprintf(o->state, sizeof(o->state), "failed");
		c->failed++;
	} else {
		snprintf(o->state, sizeof(o->state), "waiting");
		o->next_try = (int64_t)time(NULL) + outmsg_backoff(
		    o->attempts, cf->gateway.retry_min, cf->gateway.retry_max);
		c->retried++;
	}
	TAILQ_INSERT_TAIL(&c->done_q, o, entry);
	results_flush(c);
}

static void
deliver_go(struct out *o)
{
	struct carrier		*c = o->c;
	const struct conf	*cf = &c->gw->conf;
	struct httpc_req	 r;
	struct outmsg_url	 u;
	char			 err[256], from[STORE_EMAIL_MAX + 1];
	int			 i, n;

	switch (o->how) {
	case OUT_NONE:
		o->worst = SMSC_OK;
		snprintf(o->reason, sizeof(o->reason), "a link: nothing to "
		    "send");
		deliver_finish(o);
		return;
	case OUT_FAIL:
		o->worst = SMSC_PERMFAIL;
		deliver_finish(o);
		return;
	case OUT_WAIT:
		o->worst = SMSC_TEMPFAIL;
		deliver_finish(o);
		return;
	case OUT_TEXT:
	case OUT_BINARY:
		if (c->smsc == NULL) {
			o->worst = SMSC_TEMPFAIL;
			snprintf(o->reason, sizeof(o->reason), "no SMSC "
			    "(livemail-gateway -S or -K)");
			deliver_finish(o);
			return;
		}
		snprintf(o->via, sizeof(o->via), "%s", c->smsc->ops->name);
		if (o->how == OUT_TEXT) {
			n = c->smsc->ops->text(c->smsc, o->address, o->text,
			    strlen(o->text), 1, o->ref, o, err, sizeof(err));
			if (n > 0)
				o->nparts = n;
		} else {
			for (i = 0, n = 0; i < o->nparts; i++)
				if ((n = c->smsc->ops->binary(c->smsc,
				    o->address, o->parts[i].udh,
				    o->parts[i].udh_len, o->parts[i].data,
				    o->parts[i].data_len, i == 0, o->ref, o,
				    err, sizeof(err))) < 0)
					break;
			if (n < 0 && i > 0) {
				/* Parts queued report back; count the rest. */
				o->reported += o->nparts - i;
				o->worst = SMSC_TEMPFAIL;
				snprintf(o->reason, sizeof(o->reason), "%s",
				    err);
				return;
			}
		}
		if (n < 0) {
			o->worst = SMSC_TEMPFAIL;
			snprintf(o->reason, sizeof(o->reason), "%s", err);
			deliver_finish(o);
		}
		return;
	case OUT_HTTP:
		if (outmsg_url_parse(cf->gateway.mmsc, &u, err,
		    sizeof(err)) == -1) {
			o->worst = SMSC_TEMPFAIL;
			snprintf(o->reason, sizeof(o->reason), "mmsc: %.200s",
			    err);
			deliver_finish(o);
			return;
		}
		memset(&r, 0, sizeof(r));
		r.host = u.host;
		r.port = u.port;
		r.method = "POST";
		r.path = u.path;
		r.auth = u.auth;
		r.content_type = o->ctype;
		r.body = o->body;
		r.len = o->bodylen;
		r.timeout = 60;
		if (strcmp(o->via, "mm7") == 0) {
			static const char *const soap[] = { "SOAPAction",
			    "\"\"", NULL };

			r.headers = soap;
		}
		if ((o->h = httpc_request(c->gw->base, &r, deliver_http_done, o, err,
		    sizeof(err))) == NULL) {
			o->worst = SMSC_TEMPFAIL;
			snprintf(o->reason, sizeof(o->reason), "%s", err);
			deliver_finish(o);
		}
		return;
	case OUT_MAIL:
		if (!c->have_smtp) {
			o->worst = SMSC_TEMPFAIL;
			snprintf(o->reason, sizeof(o->reason), "no mail relay "
			    "(livemail-gateway -M)");
			deliver_finish(o);
			return;
		}
		if (mail_from_addr(cf->gateway.mail_from, from,
		    sizeof(from)) == -1)
			from[0] = '\0';	/* the null reverse-path */
		if ((o->smtp = smtp_send(c->gw->base, &c->smtp, from,
		    o->address, o->body, o->bodylen, deliver_mail_done, o,
		    err, sizeof(err))) == NULL) {
			/* A bad address fails for good; the rest may pass. */
			o->worst = mail_addr_valid(o->address) == 0 ?
			    SMSC_TEMPFAIL : SMSC_PERMFAIL;
			snprintf(o->reason, sizeof(o->reason), "e-mail: %.200s",
			    err);
			deliver_finish(o);
		}
		return;
	}
}

static void
scan_done(struct work *w)
{
	struct scan	*sc = (struct scan *)w;
	struct carrier	*c = sc->c;
	struct out	*o;

	c->scanning = 0;
	while ((o = TAILQ_FIRST(&sc->outs)) != NULL) {
		TAILQ_REMOVE(&sc->outs, o, entry);
		if (c->stopping) {
			/* Leased: it is tried again after the restart. */
			deliver_free(o);
			continue;
		}
		TAILQ_INSERT_TAIL(&c->outs, o, entry);
		c->nouts++;
		if (o->kind == OUT_MT)
			c->mt++;
		deliver_go(o);
	}
	free(sc);
	if (c->rescan && !c->stopping) {
		c->rescan = 0;
		deliver_scan(c);
	}
}

void
deliver_scan(struct carrier *c)
{
	struct scan	*sc;

	if (c->stopping)
		return;
	if (c->scanning || c->nouts >= CARRIER_OUT_MAX) {
		c->rescan = 1;
		return;
	}
	if ((sc = calloc(1, sizeof(*sc))) == NULL)
		return;
	sc->c = c;
	sc->slots = CARRIER_OUT_MAX - c->nouts;
	sc->smsc = c->smsc != NULL;
	TAILQ_INIT(&sc->outs);
	c->scanning = 1;
	if (work_submit(c->db, &sc->w, scan_run, scan_done) == -1) {
		c->scanning = 0;
		free(sc);
	}
}

void
deliver_cancel_all(struct carrier *c)
{
	struct out	*o;

	while ((o = TAILQ_FIRST(&c->done_q)) != NULL) {
		TAILQ_REMOVE(&c->done_q, o, entry);
		deliver_free(o);
	}
	/* Their rows stay "sending" and come due when the lease ends. */
	while ((o = TAILQ_FIRST(&c->outs)) != NULL) {
		TAILQ_REMOVE(&c->outs, o, entry);
		c->nouts--;
		if (o->h != NULL)
			httpc_cancel(o->h);
		if (o->smtp != NULL)
			smtp_cancel(o->smtp);
		deliver_free(o);
	}
}

void
deliver_cancel_io(struct carrier *c)
{
	struct out	*o, *next;

	for (o = TAILQ_FIRST(&c->outs); o != NULL; o = next) {
		next = TAILQ_NEXT(o, entry);
		if (o->h == NULL && o->smtp == NULL)
			continue;
		TAILQ_REMOVE(&c->outs, o, entry);
		c->nouts--;
		if (o->h != NULL)
			httpc_cancel(o->h);
		if (o->smtp != NULL)
			smtp_cancel(o->smtp);
		deliver_free(o);
	}
}
