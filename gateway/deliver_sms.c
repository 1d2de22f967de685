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
 * The channels that go by SMS through the carrier link (SMPP or Kannel):
 * a text with the link, a WAP Push SI (binary SMS), and a link with
 * nothing to send at all.
 */

#include <sys/queue.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "deliver_out.h"
#include "gsm.h"
#include "outmsg.h"
#include "wbuf.h"
#include "wsp.h"

static void
deliver_sms_link_send(struct out *o)
{
	deliver_out_end(o, SMSC_OK, "a link: nothing to send");
}

static void
deliver_sms_link_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	(void)s;
	(void)dm;
	o->ready = OUT_READY;
	snprintf(o->via, sizeof(o->via), "none");
}

/* The link to the SMSC, or why the SMS waits. */
static struct smsc *
deliver_sms_smsc(struct out *o)
{
	struct smsc	*sc = o->dl->smsc;

	if (sc == NULL) {
		deliver_out_end(o, SMSC_TEMPFAIL, "no SMSC "
		    "(livemail-gateway -S or -K)");
		return NULL;
	}
	snprintf(o->via, sizeof(o->via), "%s", sc->ops->name);
	return sc;
}

static void
deliver_sms_text_send(struct out *o)
{
	struct smsc	*sc;
	char		 err[256];
	int		 n;

	if ((sc = deliver_sms_smsc(o)) == NULL)
		return;
	n = sc->ops->text(sc, o->address, o->text, strlen(o->text), 1, o->ref,
	    o, err, sizeof(err));
	if (n > 0)
		o->nparts = n;
	else if (n < 0)
		deliver_out_end(o, SMSC_TEMPFAIL, "%s", err);
}

static void
deliver_sms_text_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	char	text[1024];

	(void)s;
	outmsg_link_text(dm->from, dm->m->text, dm->url, text, sizeof(text));
	if ((o->text = strdup(text)) == NULL)
		deliver_out_wait(o, "out of memory");
	else
		o->ready = OUT_READY;
}

void
deliver_sms_binary_send(struct out *o)
{
	struct smsc	*sc;
	char		 err[256];
	int		 i, n;

	if ((sc = deliver_sms_smsc(o)) == NULL)
		return;
	for (i = 0, n = 0; i < o->nparts; i++)
		if ((n = sc->ops->binary(sc, o->address, o->parts[i].udh,
		    o->parts[i].udh_len, o->parts[i].data,
		    o->parts[i].data_len, i == 0, o->ref, o, err,
		    sizeof(err))) < 0)
			break;
	if (n < 0 && i > 0) {
		/* Parts queued report back; count the rest. */
		o->reported += o->nparts - i;
		o->worst = SMSC_TEMPFAIL;
		snprintf(o->reason, sizeof(o->reason), "%s", err);
	} else if (n < 0)
		deliver_out_end(o, SMSC_TEMPFAIL, "%s", err);
}

/* WAP-167 (Service Indication): the link, pushed. */
static void
deliver_sms_wappush_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	struct wsp_si	si;
	struct wbuf	b;
	char		err[256], subj[96];

	(void)s;
	memset(&si, 0, sizeof(si));
	snprintf(subj, sizeof(subj), "LiveMail from %s", dm->from[0] ?
	    dm->from : "a friend");
	si.href = dm->url;
	si.text = subj;
	si.created = (time_t)dm->m->created;
	wbuf_init(&b);
	if (wsp_si_encode(&si, &b, err, sizeof(err)) == -1)
		deliver_out_fail(o, "WAP Push: %s", err);
	else
		deliver_out_push(o, &b, WSP_CT_SIC, WSP_APP_WML_UA);
	wbuf_free(&b);
}

const struct deliver_ops deliver_sms_link_ops = {
	.channel = "link",
	.prepare = deliver_sms_link_prepare,
	.send = deliver_sms_link_send,
};

const struct deliver_ops deliver_sms_text_ops = {
	.channel = "sms",
	.prepare = deliver_sms_text_prepare,
	.send = deliver_sms_text_send,
};

const struct deliver_ops deliver_sms_wappush_ops = {
	.channel = "wappush",
	.prepare = deliver_sms_wappush_prepare,
	.send = deliver_sms_binary_send,
};
