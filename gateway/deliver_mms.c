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
 * MMS: a notification by WAP Push that the phone fetches from wapd
 * (WAP-209 §6.2), or the message itself posted to an MMSC by MM7
 * (3GPP TS 23.140 §8.7) or MM1 (OMA-WAP-MMS-ENC m-send-req).
 */

#include <sys/queue.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "conf.h"
#include "deliver_out.h"
#include "httpc.h"
#include "mm7.h"
#include "mms.h"
#include "outmsg.h"
#include "wbuf.h"
#include "wsp.h"

#define DELIVER_MMS_EXPIRY	(7 * 86400)	/* the notification */

static void
deliver_mms_subject(const struct deliver_msg *dm, char *subj, size_t len)
{
	snprintf(subj, len, "LiveMail from %s", dm->from[0] ? dm->from :
	    "a friend");
}

static void
deliver_mms_push_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	const struct conf	*cf = o->dl->conf;
	struct store_media	 md;
	struct mms_notification	 n;
	struct wbuf		 b;
	char			 err[256], loc[1024], subj[96];

	deliver_mms_subject(dm, subj, sizeof(subj));
	memset(&md, 0, sizeof(md));
	if (store_media_stat(s, dm->m->id, 0, "3gp", &md) != 0 &&
	    store_media_stat(s, dm->m->id, 0, "gif", &md) != 0)
		md.len = 0;
	snprintf(loc, sizeof(loc), "%s/mms/%s", cf->base_url, dm->m->token);
	memset(&n, 0, sizeof(n));
	n.transaction_id = dm->m->token;
	n.subject = subj;
	n.size = (uint32_t)md.len + 2048;
	n.expiry = DELIVER_MMS_EXPIRY;
	n.location = loc;
	wbuf_init(&b);
	if (mms_notification_ind(&n, &b, err, sizeof(err)) == -1)
		deliver_out_fail(o, "MMS notification: %s", err);
	else
		deliver_out_push(o, &b, WSP_CT_MMS, WSP_APP_MMS_UA);
	snprintf(o->via, sizeof(o->via), "push");
	wbuf_free(&b);
}

/* The MMS content: SMIL, the picture or video, the text, a GIF's AMR. */
struct deliver_mms_content {
	struct store_media	md, amr;
	struct wbuf		smil;
	struct mms_part		parts[4];
	size_t			nparts;
	char			subj[96];
};

static int
deliver_mms_content(struct store *s, struct out *o,
    const struct deliver_msg *dm, struct deliver_mms_content *mc)
{
	const struct store_message	*m = dm->m;
	struct mms_part			*parts = mc->parts;
	char				 err[256];
	int				 video;

	memset(mc, 0, sizeof(*mc));
	wbuf_init(&mc->smil);
	deliver_mms_subject(dm, mc->subj, sizeof(mc->subj));
	video = store_media_get(s, m->id, 0, "3gp", &mc->md) == 0;
	if (!video && store_media_get(s, m->id, 0, "gif", &mc->md) != 0) {
		deliver_out_fail(o, "MMS: the message has no GIF or 3GP");
		return -1;
	}
	/* A GIF is silent: the slide plays the message's AMR speech. */
	if (!video && store_media_get(s, m->id, 0, "amr", &mc->amr) != 0)
		mc->amr.len = 0;
	if (mms_smil_audio(&mc->smil, video ? "face.3gp" : "face.gif", video,
	    mc->amr.len > 0 ? "face.amr" : NULL, "text.txt", 10000, 176, 208,
	    err, sizeof(err)) == -1) {
		deliver_out_fail(o, "MMS: %s", err);
		return -1;
	}
	parts[0].content_type = "application/smil";
	parts[0].content_id = "<smil>";
	parts[0].location = "smil.xml";
	parts[0].data = mc->smil.data;
	parts[0].len = mc->smil.len;
	parts[1].content_type = video ? "video/3gpp" : "image/gif";
	parts[1].content_id = video ? "<face.3gp>" : "<face.gif>";
	parts[1].location = video ? "face.3gp" : "face.gif";
	parts[1].data = mc->md.bytes;
	parts[1].len = mc->md.len;
	parts[2].content_type = "text/plain";
	parts[2].charset = "utf-8";
	parts[2].content_id = "<text.txt>";
	parts[2].location = "text.txt";
	parts[2].data = (const uint8_t *)m->text;
	parts[2].len = strlen(m->text);
	mc->nparts = 3;
	if (mc->amr.len > 0) {
		parts[3].content_type = "audio/amr";
		parts[3].content_id = "<face.amr>";
		parts[3].location = "face.amr";
		parts[3].data = mc->amr.bytes;
		parts[3].len = mc->amr.len;
		mc->nparts = 4;
	}
	return 0;
}

static void
deliver_mms_content_free(struct deliver_mms_content *mc)
{
	wbuf_free(&mc->smil);
	store_media_free(&mc->md);
	store_media_free(&mc->amr);
}

/* The request for the MMSC, in b; -1 with err. */
typedef int	(*deliver_mms_req_fn)(struct out *,
		    const struct deliver_msg *, struct deliver_mms_content *,
		    struct wbuf *, char *, size_t);

static void
deliver_mms_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm, deliver_mms_req_fn req)
{
	struct deliver_mms_content	mc;
	struct wbuf			b;
	char				err[256];

	wbuf_init(&b);
	if (deliver_mms_content(s, o, dm, &mc) == 0) {
		if (req(o, dm, &mc, &b, err, sizeof(err)) == -1)
			deliver_out_fail(o, "MMS: %s", err);
		else
			deliver_out_body(o, &b);
	}
	wbuf_free(&b);
	deliver_mms_content_free(&mc);
}

/* MM7 SubmitReq (23.140 §8.7.1) as SOAP with attachments. */
static int
deliver_mms_mm7_req(struct out *o, const struct deliver_msg *dm,
    struct deliver_mms_content *mc, struct wbuf *b, char *err,
    size_t errlen)
{
	const struct conf	*cf = o->dl->conf;
	struct mm7_submit	 req;
	char			 tid[48];

	(void)dm;
	memset(&req, 0, sizeof(req));
	snprintf(tid, sizeof(tid), "lm-%s-%d", o->ref, o->attempts);
	req.transaction_id = tid;
	req.vasp_id = cf->gateway.mm7_vasp_id;
	req.vas_id = cf->gateway.mm7_vas_id;
	req.sender = cf->gateway.short_code[0] ? cf->gateway.short_code :
	    "livemail";
	req.to = o->address;
	req.subject = mc->subj;
	req.delivery_report = 1;
	req.parts = mc->parts;
	req.nparts = mc->nparts;
	snprintf(o->via, sizeof(o->via), "mm7");
	return mm7_submit_req(&req, b, o->ctype, sizeof(o->ctype), err,
	    errlen);
}

/* MM1 m-send-req (OMA-WAP-MMS-ENC §6.1.1). */
static int
deliver_mms_mm1_req(struct out *o, const struct deliver_msg *dm,
    struct deliver_mms_content *mc, struct wbuf *b, char *err,
    size_t errlen)
{
	struct mms_message	mm;
	char			to[96];

	memset(&mm, 0, sizeof(mm));
	snprintf(to, sizeof(to), "%.32s/TYPE=PLMN", o->address);
	mm.transaction_id = o->ref;
	mm.date = (time_t)dm->m->created;
	mm.to = to;
	mm.subject = mc->subj;
	mm.parts = mc->parts;
	mm.nparts = mc->nparts;
	mm.start = "<smil>";
	snprintf(o->ctype, sizeof(o->ctype), "%s", MMS_CONTENT_TYPE);
	snprintf(o->via, sizeof(o->via), "mm1");
	return mms_send_req(&mm, b, err, errlen);
}

static void
deliver_mms_mm7_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	deliver_mms_prepare(s, o, dm, deliver_mms_mm7_req);
}

static void
deliver_mms_mm1_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	deliver_mms_prepare(s, o, dm, deliver_mms_mm1_req);
}

/* 23.140 §8.7.1: the MM7 status, not the HTTP code, decides. */
static void
deliver_mms_mm7_done(void *arg, int status, const char *body, size_t len,
    const char *why)
{
	static const enum smsc_result	 cls[] = {
		[MM7_OK] = SMSC_OK,
		[MM7_TEMPFAIL] = SMSC_TEMPFAIL,
		[MM7_PERMFAIL] = SMSC_PERMFAIL,
	};
	struct out		*o = arg;
	struct mm7_submit_rsp	 rsp;
	char			 err[256];

	o->h = NULL;
	o->reported = o->nparts = 1;
	if (status == 0) {
		deliver_out_end(o, SMSC_TEMPFAIL, "MMSC: %s", why);
		return;
	}
	if (mm7_submit_rsp_parse(body, len, &rsp, err, sizeof(err)) == -1) {
		deliver_out_end(o, status >= 500 ? SMSC_TEMPFAIL :
		    SMSC_PERMFAIL, "MMSC: HTTP %d, %.200s", status, err);
		return;
	}
	o->worst = cls[mm7_status_class(rsp.status_code)];
	if (o->worst == SMSC_OK && rsp.message_id[0] != '\0')
		snprintf(o->ids[o->nids++], SMSC_ID_MAX, "%.*s",
		    SMSC_ID_MAX - 1, rsp.message_id);
	if (o->worst != SMSC_OK)
		snprintf(o->reason, sizeof(o->reason), "MMSC: %d %.200s",
		    rsp.status_code, rsp.status_text);
	deliver_out_finish(o);
}

/* MM1: m-send-conf; the HTTP status is what we go by. */
static void
deliver_mms_mm1_done(void *arg, int status, const char *body, size_t len,
    const char *why)
{
	struct out	*o = arg;

	(void)body;
	(void)len;
	o->h = NULL;
	o->reported = o->nparts = 1;
	if (status == 0)
		deliver_out_end(o, SMSC_TEMPFAIL, "MMSC: %s", why);
	else if (status >= 200 && status < 300)
		deliver_out_end(o, SMSC_OK, NULL);
	else
		deliver_out_end(o, status >= 400 && status < 500 ?
		    SMSC_PERMFAIL : SMSC_TEMPFAIL, "MMSC: HTTP %d", status);
}

static void
deliver_mms_post(struct out *o, const char *const *headers,
    httpc_done_fn done)
{
	struct httpc_req	r;
	struct outmsg_url	u;
	char			err[256];

	if (outmsg_url_parse(o->dl->conf->gateway.mmsc, &u, err,
	    sizeof(err)) == -1) {
		deliver_out_end(o, SMSC_TEMPFAIL, "mmsc: %.200s", err);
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
	r.headers = headers;
	if ((o->h = httpc_request(o->dl->base, &r, done, o, err,
	    sizeof(err))) == NULL)
		deliver_out_end(o, SMSC_TEMPFAIL, "%s", err);
}

static void
deliver_mms_mm7_send(struct out *o)
{
	static const char *const soap[] = { "SOAPAction", "\"\"", NULL };

	deliver_mms_post(o, soap, deliver_mms_mm7_done);
}

static void
deliver_mms_mm1_send(struct out *o)
{
	deliver_mms_post(o, NULL, deliver_mms_mm1_done);
}

const struct deliver_ops deliver_mms_push_ops = {
	.channel = "mms",
	.interface = "push",
	.prepare = deliver_mms_push_prepare,
	.send = deliver_sms_binary_send,
};

const struct deliver_ops deliver_mms_mm7_ops = {
	.channel = "mms",
	.interface = "mm7",
	.ids_in_answer = 1,
	.prepare = deliver_mms_mm7_prepare,
	.send = deliver_mms_mm7_send,
};

const struct deliver_ops deliver_mms_mm1_ops = {
	.channel = "mms",
	.interface = "mm1",
	.prepare = deliver_mms_mm1_prepare,
	.send = deliver_mms_mm1_send,
};
