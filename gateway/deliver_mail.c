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
 * E-mail: the message as RFC 5322 mail with the GIF attached, handed to
 * the relay (-M) by SMTP (RFC 5321).
 */

#include <sys/queue.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "conf.h"
#include "deliver_out.h"
#include "mail.h"
#include "smtp.h"
#include "wbuf.h"

/* The Message-ID's domain: the From address's, else localhost's. */
static const char *
deliver_mail_domain(const struct conf *cf, char *addr, size_t len)
{
	if (mail_from_addr(cf->gateway.mail_from, addr, len) == -1 ||
	    strchr(addr, '@') == NULL)
		snprintf(addr, len, "livemail@localhost");
	return strchr(addr, '@') + 1;
}

static void
deliver_mail_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	const struct conf	*cf = o->dl->conf;
	struct store_media	 md, fba;
	struct mail_msg		 mail;
	struct wbuf		 b;
	char			 err[256], subj[96], link3d[2100];
	int			 three;
	char			 addr[STORE_EMAIL_MAX + 1];

	snprintf(o->via, sizeof(o->via), "smtp");
	memset(&md, 0, sizeof(md));
	(void)store_media_get(s, dm->m->id, 0, "gif", &md);
	snprintf(subj, sizeof(subj), "A LiveMail from %s", dm->from[0] ?
	    dm->from : "a friend");
	memset(&mail, 0, sizeof(mail));
	mail.from = cf->gateway.mail_from;
	mail.to = o->address;
	mail.subject = subj;
	mail.text = dm->m->text;
	mail.link = dm->url;
	/* The 3D player of the page, once the message has its stream. */
	three = store_media_stat(s, dm->m->id, 0, "fba", &fba) == 0;
	snprintf(link3d, sizeof(link3d), "%s#3d", dm->url);
	mail.link3d = three ? link3d : NULL;
	mail.gif = md.bytes;
	mail.gif_len = md.len;
	mail.message_id_domain = deliver_mail_domain(cf, addr, sizeof(addr));
	mail.date = time(NULL);
	wbuf_init(&b);
	if (mail_build(&mail, &b, err, sizeof(err)) == -1)
		deliver_out_fail(o, "e-mail: %s", err);
	else
		deliver_out_body(o, &b);
	wbuf_free(&b);
	store_media_free(&md);
}

/*
 * A sign-up's one-time link (an "otp" MT to an address, o->text the
 * link livemail-wapd made): a mail with no picture. The link is a
 * secret: the body is wiped once sent (deliver_mail_done()).
 */
static void
deliver_mail_link_prepare(struct store *s, struct out *o,
    const struct deliver_msg *dm)
{
	const struct conf	*cf = o->dl->conf;
	struct mail_msg		 mail;
	struct wbuf		 b;
	char			 err[256], addr[STORE_EMAIL_MAX + 1];

	(void)s;
	(void)dm;
	snprintf(o->via, sizeof(o->via), "smtp");
	memset(&mail, 0, sizeof(mail));
	mail.from = cf->gateway.mail_from;
	mail.to = o->address;
	mail.subject = "Prove your LiveMail address";
	mail.text = "Someone, we hope you, signed up to LiveMail with this "
	    "address. Open the link within 24 hours and type the password "
	    "you chose when you signed up: that proves the address for that "
	    "password. If someone else signed up with it too, the link you "
	    "follow with your own password is the one that counts and theirs "
	    "stops working. If it was not you, do nothing: an address nobody "
	    "proves is free again after 24 hours.";
	mail.link = o->text;
	mail.message_id_domain = deliver_mail_domain(cf, addr, sizeof(addr));
	mail.date = time(NULL);
	wbuf_init(&b);
	if (mail_build(&mail, &b, err, sizeof(err)) == -1)
		deliver_out_fail(o, "e-mail: %s", err);
	else
		deliver_out_body(o, &b);
	wbuf_free(&b);
}

static void
deliver_mail_done(void *arg, enum smtp_result r, int code, const char *reply)
{
	struct out	*o = arg;

	(void)code;
	o->smtp = NULL;
	if (o->kind == OUT_MT && o->body != NULL)
		explicit_bzero(o->body, o->bodylen);
	o->reported = o->nparts = 1;
	if (r == SMTP_OK)
		deliver_out_end(o, SMSC_OK, NULL);
	else
		deliver_out_end(o, r == SMTP_TEMPFAIL ? SMSC_TEMPFAIL :
		    SMSC_PERMFAIL, "mail relay: %s", reply);
}

static void
deliver_mail_send(struct out *o)
{
	struct deliver	*dl = o->dl;
	char		 err[256], from[STORE_EMAIL_MAX + 1];

	if (dl->smtp == NULL) {
		deliver_out_end(o, SMSC_TEMPFAIL, "no mail relay "
		    "(livemail-gateway -M)");
		return;
	}
	if (mail_from_addr(dl->conf->gateway.mail_from, from,
	    sizeof(from)) == -1)
		from[0] = '\0';	/* the null reverse-path */
	if ((o->smtp = smtp_send(dl->base, dl->smtp, from, o->address,
	    o->body, o->bodylen, deliver_mail_done, o, err,
	    sizeof(err))) == NULL)
		/* A bad address fails for good; the rest may pass. */
		deliver_out_end(o, mail_addr_valid(o->address) == 0 ?
		    SMSC_TEMPFAIL : SMSC_PERMFAIL, "e-mail: %.200s", err);
}

const struct deliver_ops deliver_mail_ops = {
	.channel = "email",
	.prepare = deliver_mail_prepare,
	.send = deliver_mail_send,
};

const struct deliver_ops deliver_mail_link_ops = {
	.channel = "email",
	.prepare = deliver_mail_link_prepare,
	.send = deliver_mail_send,
};
