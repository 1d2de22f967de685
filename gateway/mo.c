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
 * An MO's command against the store (gateway/mo.h), run in a store
 * thread; the SMS language is livemail-protocol(7) SMS COMMANDS.
 */

#include <ctype.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "conf.h"
#include "err.h"
#include "mo.h"
#include "smscmd.h"
#include "store.h"

static void	mo_reply(struct mo_result *, const char *, ...)
		    __attribute__((format(printf, 2, 3)));

static void
mo_reply(struct mo_result *r, const char *fmt, ...)
{
	va_list	ap;

	va_start(ap, fmt);
	vsnprintf(r->reply, sizeof(r->reply), fmt, ap);
	va_end(ap);
}

/* LIST: the characters a sender may use, named as SEND takes them. */
struct mo_list {
	char	*buf;
	size_t	 len, off;
	int	 n;
};

static int
mo_list_cb(void *arg, const struct store_character *c)
{
	struct mo_list	*l = arg;
	int		 n;

	n = snprintf(l->buf + l->off, l->len - l->off, "%s%s (%" PRId64 ")",
	    l->n ? ", " : "", c->name, c->id);
	if (n < 0 || (size_t)n >= l->len - l->off) {
		l->buf[l->off] = '\0';
		return 1;
	}
	l->off += (size_t)n;
	return ++l->n >= MO_LIST_MAX;
}

static void
mo_list(struct store *s, int64_t user, struct mo_result *r)
{
	char		names[MO_REPLY_MAX - 80];
	struct mo_list	l = { names, sizeof(names), 0, 0 };

	names[0] = '\0';
	if (store_character_list(s, user, 0, MO_LIST_MAX, mo_list_cb,
	    &l) != 0) {
		mo_reply(r, "LiveMail cannot list the characters now; please "
		    "try again later.");
		return;
	}
	if (l.n == 0)
		mo_reply(r, "LiveMail has no characters yet.");
	else
		mo_reply(r, "Characters: %s. Send: <name> <recipient> "
		    "<text>", names);
}

/* A character by id, or by name (own before public, any case). */
struct mo_find {
	const char		*name;
	struct store_character	*c;
	int			 found;
};

static int
mo_find_cb(void *arg, const struct store_character *c)
{
	struct mo_find	*f = arg;

	if (strcasecmp(c->name, f->name) != 0)
		return 0;
	*f->c = *c;
	f->found = 1;
	return 1;
}

static int
mo_character(struct store *s, int64_t user, const char *name,
    struct store_character *c)
{
	struct mo_find	f = { name, c, 0 };
	char		*end;
	long long	 id;

	if (name[0] >= '0' && name[0] <= '9') {
		id = strtoll(name, &end, 10);
		if (*end == '\0' && id > 0 &&
		    store_character_get(s, id, c) == 0 &&
		    (c->public || c->owner == user))
			return 0;
	}
	/* Own characters come first in the list (store.c). */
	if (store_character_list(s, user, 0, 1000, mo_find_cb, &f) != 0)
		return -1;
	return f.found ? 0 : STORE_NOTFOUND;
}

/* Messages sender sent in the last hour, up to max + 1. */
struct mo_count {
	int64_t	since;
	int	n;
};

static int
mo_count_cb(void *arg, const struct store_message *m)
{
	struct mo_count	*c = arg;

	if (m->created < c->since)
		return 1;
	c->n++;
	return 0;
}

static void
mo_send(struct store *s, const struct mo_env *env, const struct smsc_mo *in,
    struct smscmd *cmd, struct mo_result *r)
{
	const struct conf	*cf = env->conf;
	struct store_user	 u;
	struct store_character	 c;
	struct store_message	 m;
	struct store_delivery	 d;
	struct mo_count		 cnt;
	const char		*dev = cf->gateway.default_device;
	const char		*rcpt = cmd->req.argv[1];
	int64_t			 uid;
	int			 rv;

	/* The carrier vouches for the number: it is the account. */
	if ((rv = store_user_by_msisdn(s, in->from, &u)) == STORE_NOTFOUND) {
		if (in->from[0] != '+') {
			mo_reply(r, "LiveMail takes messages from phone "
			    "numbers only.");
			return;
		}
		if (store_user_add(s, in->from, NULL, "", "", &uid) != 0) {
			mo_reply(r, "LiveMail cannot take your message now; "
			    "please try again later.");
			return;
		}
	} else if (rv != 0) {
		mo_reply(r, "LiveMail cannot take your message now; please "
		    "try again later.");
		return;
	} else if (u.blocked) {
		mo_reply(r, "This number may not send LiveMail messages.");
		return;
	} else
		uid = u.id;

	cnt.since = (int64_t)time(NULL) - 3600;
	cnt.n = 0;
	if (cf->limits.rate_limits && store_message_list(s, uid, 0,
	    cf->limits.messages_per_hour + 1, mo_count_cb, &cnt) == 0 &&
	    cnt.n >= cf->limits.messages_per_hour) {
		mo_reply(r, "You have sent %d LiveMail messages this hour, "
		    "the most there may be. Please wait a while.", cnt.n);
		return;
	}
	if ((rv = mo_character(s, uid, cmd->req.argv[0], &c)) != 0) {
		if (rv == STORE_NOTFOUND)
			mo_reply(r, "There is no character \"%.32s\". Send "
			    "LIST for their names.", cmd->req.argv[0]);
		else
			mo_reply(r, "LiveMail cannot take your message now; "
			    "please try again later.");
		return;
	}
	if (cmd->req.rcpt == LINEP_RCPT_MSISDN && store_block_get(s, rcpt) ==
	    1) {
		mo_reply(r, "%s does not take LiveMail messages.", rcpt);
		return;
	}

	memset(&m, 0, sizeof(m));
	memset(&d, 0, sizeof(d));
	m.sender = uid;
	m.character = c.id;
	snprintf(m.recipient, sizeof(m.recipient), "%s", rcpt);
	snprintf(m.text, sizeof(m.text), "%.*s", (int)cmd->req.textlen,
	    cmd->req.text);
	/* voice=NAME (livemail-protocol(7)), the character's, or default. */
	snprintf(m.voice, sizeof(m.voice), "%s", cmd->req.voice != NULL ?
	    cmd->req.voice : c.voice[0] != '\0' ? c.voice :
	    cf->render.default_voice);
	switch (cmd->req.rcpt) {
	case LINEP_RCPT_LINK:
		snprintf(d.channel, sizeof(d.channel), "link");
		break;
	case LINEP_RCPT_MSISDN:
		/* default-device: a link by SMS, a GIF by WAP Push, a 3GP
		   by MMS; the queue may choose by the phone's device. */
		snprintf(d.channel, sizeof(d.channel), "%s",
		    strcmp(dev, "gif") == 0 ? "wappush" :
		    strcmp(dev, "3gp") == 0 ? "mms" : "sms");
		snprintf(d.address, sizeof(d.address), "%s", rcpt);
		break;
	case LINEP_RCPT_EMAIL:
		snprintf(d.channel, sizeof(d.channel), "email");
		snprintf(d.address, sizeof(d.address), "%s", rcpt);
		break;
	}
	if (store_message_submit(s, &m, &d, 1) != 0) {
		mo_reply(r, "LiveMail cannot take your message now; please "
		    "try again later.");
		r->message = -1;
		return;
	}
	r->message = m.id;
	snprintf(r->token, sizeof(r->token), "%s", m.token);
	if (cmd->req.rcpt == LINEP_RCPT_LINK)
		mo_reply(r, "LiveMail: %s speaks your words at %s/m/%s",
		    c.name, cf->base_url, m.token);
	else
		mo_reply(r, "LiveMail: %s will say it to %s. See it at "
		    "%s/m/%s", c.name, rcpt, cf->base_url, m.token);
}

static void
mo_status(struct store *s, const struct conf *cf, const char *token,
    struct mo_result *r)
{
	static const char	*states[] = { "queued", "being made", "ready",
				    "failed" };
	struct store_message	 m;

	if (store_message_get(s, token, &m) != 0) {
		mo_reply(r, "There is no message %.40s.", token);
		return;
	}
	if (m.state == STORE_MSG_FAILED)
		mo_reply(r, "Message %s failed: %.200s", token, m.reason);
	else if (m.state == STORE_MSG_READY)
		mo_reply(r, "Message %s is ready: %s/m/%s", token,
		    cf->base_url, token);
	else
		mo_reply(r, "Message %s is %s (%d%%).", token,
		    states[m.state], m.progress);
}

/* The command, inside the caller's transaction. */
static int
mo_command(struct store *s, const struct mo_env *env,
    const struct smsc_mo *in, struct mo_result *r)
{
	struct smscmd		 cmd;
	struct store_user	 u;
	int64_t			 since = (int64_t)time(NULL) - 3600;
	int			 blocked, n, code;
	char			 err[MO_REPLY_MAX + 1];

	if ((blocked = store_block_get(s, in->from)) == -1)
		return -1;
	code = smscmd_parse(in->text, in->text_len, &env->limits, &cmd, err,
	    sizeof(err));
	snprintf(r->verb, sizeof(r->verb), "%s", in->binary ? "binary" :
	    smscmd_verb_name(cmd.verb));
	/* A STOPped number gets nothing until it says START. */
	if (in->binary || (blocked && (code != 0 ||
	    cmd.verb != SMSCMD_START))) {
		r->quiet = 1;
		return 0;
	}
	/* Opting out (or in) is never held back by the quota. */
	if (env->conf->limits.rate_limits && (code != 0 ||
	    (cmd.verb != SMSCMD_STOP && cmd.verb != SMSCMD_START)) &&
	    (n = store_mo_count(s, in->from, since)) > env->sms_per_hour) {
		/* One notice, then silence: a reply to a flood is one. */
		if (n == env->sms_per_hour + 1)
			mo_reply(r, "LiveMail has had %d messages from you "
			    "this hour and answers again within the hour.",
			    env->sms_per_hour);
		else
			r->quiet = 1;
		snprintf(r->verb, sizeof(r->verb), "over-quota");
		return 0;
	}
	if (code != 0) {
		mo_reply(r, "%s", err);
		return 0;
	}
	switch (cmd.verb) {
	case SMSCMD_HELP:
		mo_reply(r, "%s", smscmd_help());
		break;
	case SMSCMD_STOP:
		if (store_block_set(s, in->from, 1, in->via) != 0)
			return -1;
		mo_reply(r, "LiveMail: you will get no more messages from "
		    "us. Send START to get them again.");
		break;
	case SMSCMD_START:
		if (store_block_set(s, in->from, 0, in->via) != 0)
			return -1;
		mo_reply(r, "LiveMail: welcome back. Send HELP for help.");
		break;
	case SMSCMD_LIST:
		mo_list(s, store_user_by_msisdn(s, in->from, &u) == 0 ? u.id :
		    0, r);
		break;
	case SMSCMD_STATUS:
		mo_status(s, env->conf, cmd.req.argv[0], r);
		break;
	case SMSCMD_SEND:
		mo_send(s, env, in, &cmd, r);
		if (r->message == -1)
			return -1;
		break;
	default:
		mo_reply(r, "%s", smscmd_help());
		break;
	}
	return 0;
}

void
mo_exec(struct store *s, const struct mo_env *env, const struct smsc_mo *in,
    int in_tx, struct mo_result *r)
{
	struct store_mo	mo;
	struct store_mt	mt;
	int		rv, own;

	memset(r, 0, sizeof(*r));
	memset(&mo, 0, sizeof(mo));
	snprintf(mo.dup_key, sizeof(mo.dup_key), "%s", in->key);
	snprintf(mo.source, sizeof(mo.source), "%.31s", in->from);
	snprintf(mo.dest, sizeof(mo.dest), "%.31s", in->to);
	snprintf(mo.via, sizeof(mo.via), "%s", in->via);
	snprintf(mo.text, sizeof(mo.text), "%.*s", (int)in->text_len,
	    in->text);

	/*
	 * The MO, its command's effects and the reply are one unit: all of
	 * it or none, under a mark in the caller's transaction (or in one
	 * of its own), so that MOs arriving together share a commit.
	 */
	own = !in_tx;
	if ((own ? store_tx_begin(s) : store_tx_mark(s)) == -1) {
		snprintf(r->why, sizeof(r->why), "%s", store_errmsg(s));
		return;
	}
	if ((rv = store_mo_add(s, &mo, MO_DUP_WINDOW)) == STORE_CONFLICT) {
		if (own)
			store_tx_rollback(s);
		else
			(void)store_tx_unmark(s, 0);
		r->stored = r->duplicate = r->quiet = 1;
		r->mo = mo.id;
		snprintf(r->verb, sizeof(r->verb), "duplicate");
		return;
	}
	/* An MO proves its number (livemail-gateway(8)): verified. */
	if (rv != 0 || mo_command(s, env, in, r) == -1 ||
	    store_user_proved(s, mo.source) == -1)
		goto fail;
	r->mo = mo.id;
	if (!r->quiet && r->reply[0] != '\0') {
		memset(&mt, 0, sizeof(mt));
		snprintf(mt.kind, sizeof(mt.kind), "reply");
		snprintf(mt.dest, sizeof(mt.dest), "%.31s", in->from);
		snprintf(mt.text, sizeof(mt.text), "%s", r->reply);
		mt.mo = mo.id;
		if (store_mt_add(s, &mt) != 0)
			goto fail;
		r->mt = mt.id;
		/* Kannel carries the reply in its HTTP answer. */
		if (!env->queue_reply && store_mt_result(s, mt.id, "sent", 0,
		    "", "in the answer to Kannel's get-url") != 0)
			goto fail;
	}
	if (store_mo_done(s, mo.id) != 0 ||
	    (own ? store_tx_commit(s) : store_tx_unmark(s, 1)) == -1)
		goto fail;
	r->stored = 1;
	return;
fail:
	snprintf(r->why, sizeof(r->why), "%s", store_errmsg(s));
	if (own)
		store_tx_rollback(s);
	else
		(void)store_tx_unmark(s, 0);
	r->stored = 0;
	r->mo = r->mt = r->message = 0;
	r->token[0] = '\0';
	r->reply[0] = '\0';
}

/* Digits only, 8 to 15 of them, the first not 0. */
static int
mo_e164_digits(const char *d)
{
	size_t	n = strspn(d, "0123456789");

	return d[n] == '\0' && n >= 8 && n <= 15 && d[0] != '0';
}

int
mo_sender(const char *in, const char *cc, char *out, size_t outsz,
    char *err, size_t errlen)
{
	char	d[40];
	int	n;

	if (in[0] == '+')
		n = snprintf(d, sizeof(d), "%s", in + 1);
	else if (in[0] == '0' && in[1] == '0')
		n = snprintf(d, sizeof(d), "%s", in + 2);
	else if (in[0] == '0') {
		/* National: 0 and the number, the country code before it. */
		if (cc == NULL || *cc == '\0' || strspn(cc, "0123456789") !=
		    strlen(cc))
			return err_set(err, errlen, "a national number and "
			    "no country-code");
		n = snprintf(d, sizeof(d), "%s%s", cc, in + 1);
	} else
		n = snprintf(d, sizeof(d), "%s", in);
	if (n < 0 || (size_t)n >= sizeof(d) || !mo_e164_digits(d))
		return err_set(err, errlen, "the sender is not an E.164 "
		    "number (+ and 8 to 15 digits)");
	if ((size_t)n + 2 > outsz)
		return err_set(err, errlen, "the sender is too long");
	snprintf(out, outsz, "+%s", d);
	return 0;
}
