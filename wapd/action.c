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
 * The forms of livemail-wapd: sign in, sign up, the one-time code,
 * sign out, send, delete. Checks happen in the event loop; Argon2id and
 * the store writes that wait for fsync run in the worker threads, and
 * the answer is sent when they are done.
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sodium.h>

#include <event2/http.h>

#include "action.h"
#include "auth.h"
#include "create.h"
#include "file.h"
#include "http.h"
#include "log.h"
#include "notify.h"
#include "page.h"
#include "rand.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "store_limit.h"
#include "valid.h"
#include "viewer.h"
#include "voice_menu.h"
#include "workers.h"

#define ACTION_OTP_TTL		600	/* seconds a code lives */
#define ACTION_OTP_TRIES	5
#define ACTION_LINK_TTL		86400	/* seconds an e-mail link lives */

/*
 * The hash of a one-time code, bound to its number and to the nonce of
 * the page that asked for it: the code proves the phone, the nonce that
 * whoever types it is the one who signed up (not someone who signed up
 * for another's number and hopes its owner types the code in).
 */
static void
action_code_hash(const char *msisdn, const char *nonce, const char *code,
    char *hex, size_t len)
{
	unsigned char	h[32];
	char		in[STORE_MSISDN_MAX + STORE_TOKEN_MAX + 16];

	snprintf(in, sizeof(in), "%s:%s:%s", msisdn, nonce, code);
	crypto_generichash(h, sizeof(h), (const unsigned char *)in,
	    strlen(in), NULL, 0);
	sodium_bin2hex(hex, len, h, sizeof(h));
}

/*
 * A new six-digit code for msisdn, stored hashed, and the SMS that
 * carries it queued for the gateway (livemail-gateway(8) sends MTs of
 * kind "otp" and forgets their text once sent), both in one
 * transaction: a code nobody is told of, or an SMS with a code that
 * does not verify, never exists. *mt_id is the SMS's id; -1 on failure.
 * pin_hash, when not NULL, is the PIN the code will set once it proves
 * the number (a sign-up for an account that exists).
 */
static int
action_otp(struct store *s, const char *msisdn, const char *nonce,
    const char *pin_hash, char *code, size_t len, int64_t *mt_id)
{
	struct store_mt	*mt;
	uint32_t	 r;
	char		 hex[65];

	/* Uniform over 000000-999999: reject the top of the range. */
	do {
		if (rand_bytes(&r, sizeof(r)) == -1)
			return -1;
	} while (r >= 4294000000u);
	snprintf(code, len, "%06u", (unsigned)(r % 1000000));
	action_code_hash(msisdn, nonce, code, hex, sizeof(hex));
	if ((mt = calloc(1, sizeof(*mt))) == NULL)
		return -1;
	snprintf(mt->kind, sizeof(mt->kind), "otp");
	snprintf(mt->dest, sizeof(mt->dest), "%s", msisdn);
	snprintf(mt->text, sizeof(mt->text), "LiveMail code: %s. It expires "
	    "in %d minutes.", code, ACTION_OTP_TTL / 60);
	if (store_tx_begin(s) == -1 ||
	    store_otp_pending(s, msisdn, hex, pin_hash, ACTION_OTP_TTL) != 0 ||
	    store_mt_add(s, mt) != 0) {
		store_tx_rollback(s);
		explicit_bzero(mt, sizeof(*mt));
		free(mt);
		return -1;
	}
	*mt_id = mt->id;
	explicit_bzero(mt, sizeof(*mt));
	free(mt);
	return store_tx_commit(s) == 0 ? 0 : -1;
}

/* The outcome of a worker's run: status and the text for the user. */
static void
action_set(struct wreq *wr, int status, const char *notice)
{
	wr->a_status = status;
	snprintf(wr->a_notice, sizeof(wr->a_notice), "%s", notice);
}

static const char *
action_kind(const struct wreq *wr)
{
	return wr->neg.markup == NEGOTIATE_HTML ? "web" : "wap";
}

/* In a worker: create the session the reply will hand out. */
static void
action_sign_in_as(struct wreq *wr, struct store *s, int64_t user)
{
	if (viewer_session_new(s, user, action_kind(wr), &wr->ses) == -1) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	wr->a_id = user;
	wr->a_status = 0;
	snprintf(wr->a_location, sizeof(wr->a_location), "/");
}

static void
action_verify_code(struct wreq *wr, struct store *s, const char *msisdn,
    const char *pin_hash)
{
	char	code[16], err[256], msg[NOTIFY_MSG_MAX];
	int	rv;

	/* One code per code-interval, codes-per-day: the last one holds. */
	if ((rv = store_limit_code(s, &wr->w->conf.limits, msisdn)) != 1) {
		action_set(wr, rv == 0 ? 429 : 500, rv == 0 ? "A code went "
		    "out a short while ago: type it where it was asked for, "
		    "or try again later." : "Please try again later.");
		snprintf(wr->a_log, sizeof(wr->a_log), "otp-limited "
		    "msisdn=%s", msisdn);
		return;
	}
	if (rand_token(wr->a_nonce, sizeof(wr->a_nonce)) == -1) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	snprintf(wr->a_location, sizeof(wr->a_location), "/verify?n=%%2B%s"
	    "&p=%s", msisdn + 1, wr->a_nonce);
	rv = action_otp(s, msisdn, wr->a_nonce, pin_hash, code, sizeof(code),
	    &wr->a_mt);
	/* The code lives on in the SMS only: never in memory or a log. */
	explicit_bzero(code, sizeof(code));
	if (rv == -1) {
		wr->a_mt = 0;
		action_set(wr, 500, "Please try again later.");
		snprintf(wr->a_log, sizeof(wr->a_log), "otp-failed msisdn=%s "
		    "reason=\"%.100s\"", msisdn, store_errmsg(s));
		return;
	}
	/* Wake the gateway now rather than at its next look at the store. */
	snprintf(msg, sizeof(msg), "%s %" PRId64, NOTIFY_MT, wr->a_mt);
	wr->a_woke = notify_post_name(wr->w->notify_dir, NOTIFY_NAME_GATEWAY,
	    msg, err, sizeof(err));
	wr->a_status = 0;
}

/*
 * With a mail relay (the smtp key of the gateway block), the link's
 * mail is queued for the gateway in the transaction that makes the
 * link, as action_otp() does a code's SMS: an MT of kind "otp" to the
 * address, its text the link, forgotten once sent (store.h). 0 or -1.
 */
static int
action_link_mail(struct wreq *wr, struct store *s, int64_t user,
    const char *pw_hash)
{
	struct store_mt	*mt;
	char		 token[STORE_TOKEN_MAX];
	int		 rv = -1;

	if ((mt = calloc(1, sizeof(*mt))) == NULL)
		return -1;
	if (store_tx_begin(s) == -1)
		goto out;
	if (store_email_link_add(s, user, pw_hash, ACTION_LINK_TTL, token,
	    sizeof(token)) == 0) {
		snprintf(mt->kind, sizeof(mt->kind), "otp");
		snprintf(mt->dest, sizeof(mt->dest), "%s", wr->a_email);
		snprintf(mt->text, sizeof(mt->text), "%s/confirm?t=%s",
		    wr->w->base_url, token);
		rv = store_mt_add(s, mt) == 0 ? 0 : -1;
	}
	if (rv == 0 && store_tx_commit(s) == 0)
		wr->a_mt = mt->id;
	else {
		store_tx_rollback(s);
		rv = -1;
	}
out:
	explicit_bzero(token, sizeof(token));
	explicit_bzero(mt, sizeof(*mt));
	free(mt);
	return rv;
}

/*
 * A link that proves wr->a_email for user with pw_hash (NULL: the
 * account's own password), kept hashed and mailed by the gateway; with
 * no mail relay the operator proves it by hand (livemail user verify
 * --email). Links to an address are limited per address and source:
 * a squatter's sign-ups never stop its owner's link.
 */
static void
action_email_link(struct wreq *wr, struct store *s, int64_t user,
    const char *pw_hash)
{
	char	token[STORE_TOKEN_MAX], err[256], msg[NOTIFY_MSG_MAX];
	char	key[STORE_EMAIL_MAX + sizeof(wr->addr) + 2];
	int	rv;

	snprintf(key, sizeof(key), "%s %s", wr->a_email, wr->addr);
	rv = store_limit_code(s, &wr->w->conf.limits, key);
	if (rv == 1 && wr->w->conf.gateway.smtp[0] != '\0') {
		if (action_link_mail(wr, s, user, pw_hash) == -1)
			rv = -1;
	} else if (rv == 1 && store_email_link_add(s, user, pw_hash,
	    ACTION_LINK_TTL, token, sizeof(token)) != 0)
		rv = -1;
	explicit_bzero(token, sizeof(token));
	snprintf(wr->a_log, sizeof(wr->a_log), "email-link %s user=%" PRId64
	    " mt=%" PRId64, rv == 1 ? "issued" : rv == 0 ? "limited" :
	    "failed", user, wr->a_mt);
	if (rv == -1) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	if (wr->a_mt != 0) {
		snprintf(msg, sizeof(msg), "%s %" PRId64, NOTIFY_MT, wr->a_mt);
		wr->a_woke = notify_post_name(wr->w->notify_dir,
		    NOTIFY_NAME_GATEWAY, msg, err, sizeof(err));
		wr->a_mt = 0;	/* not a code's SMS (action_done()) */
	}
	action_set(wr, 202, "Follow the link sent to that address and type "
	    "this password there to use it (the link lives 24 hours; an "
	    "address not proved by then is free again).");
}

/*
 * In a worker: count a guess of account's secret from wr->addr in the
 * store, with the gateway's (store_limit.h); 0 when limited (answered
 * 429 alike whether the account exists or not).
 */
static int
action_guess(struct wreq *wr, struct store *s, const char *account)
{
	int	rv;

	rv = store_guess_take(s, &wr->w->conf.limits, account, wr->addr);
	if (rv == 1)
		return 1;
	if (rv == 0)
		snprintf(wr->a_log, sizeof(wr->a_log), "login-rate-limited "
		    "addr=%s", wr->addr);
	action_set(wr, rv == 0 ? 429 : 500, rv == 0 ? "Too many tries; "
	    "wait a while." : "Please try again later.");
	return 0;
}

static void
action_run_signin(struct wreq *wr, struct store *s)
{
	struct store_user	 u;
	const char		*hash, *account;
	int			 found, ok;

	account = wr->a_email[0] ? wr->a_email : wr->a_msisdn;
	if (!action_guess(wr, s, account))
		return;
	if (wr->a_email[0] != '\0') {
		found = store_user_by_email(s, wr->a_email, &u) == 0;
		hash = found && u.pw_hash[0] ? u.pw_hash : wr->w->dummy_hash;
	} else {
		found = store_user_by_msisdn(s, wr->a_msisdn, &u) == 0;
		hash = found && u.pin_hash[0] ? u.pin_hash : wr->w->dummy_hash;
	}
	/* Verify even for unknown users: the time tells nothing. */
	ok = auth_verify(hash, wr->a_secret) == 1 && found &&
	    hash != wr->w->dummy_hash && !u.blocked;
	if (!ok) {
		wr->a_status = 401;
		snprintf(wr->a_notice, sizeof(wr->a_notice), "%s",
		    wr->a_email[0] ? "Wrong e-mail address or password." :
		    "Wrong number or PIN.");
		return;
	}
	(void)store_guess_right(s, account, wr->addr);
	if (wr->a_email[0] == '\0' && !u.verified) {
		action_verify_code(wr, s, wr->a_msisdn, NULL);
		return;
	}
	/* An address not yet proved sees nothing: a link again. */
	if (!u.verified) {
		action_email_link(wr, s, u.id, NULL);
		if (wr->a_status == 202)
			wr->a_status = 403;
		return;
	}
	action_sign_in_as(wr, s, u.id);
}

/*
 * An e-mail sign-up. An address nobody proved may have been signed up
 * by anyone: this sign-up's password waits with its own link beside
 * the others, and whichever link is followed with its sign-up's
 * password sets that password (store_email_link_take()). Unproved
 * addresses are free again after ACTION_LINK_TTL.
 */
static void
action_signup_email(struct wreq *wr, struct store *s, const char *hash)
{
	struct store_user	u;
	int64_t			id;
	int			rv;

	(void)store_user_unproved_purge(s, ACTION_LINK_TTL);
	rv = store_user_add(s, NULL, wr->a_email, "", hash, &id);
	if (rv == STORE_CONFLICT && store_user_by_email(s, wr->a_email,
	    &u) == 0 && !u.verified && !u.blocked) {
		snprintf(wr->a_log, sizeof(wr->a_log), "signup-pending "
		    "user=%" PRId64, u.id);
		action_email_link(wr, s, u.id, hash);
		return;
	}
	if (rv == STORE_CONFLICT) {
		action_set(wr, 409, "That address has an account: sign in.");
		return;
	}
	if (rv != 0) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	/* Nothing of the address is shown before it is proved. */
	action_email_link(wr, s, id, NULL);
}

static void
action_run_signup(struct wreq *wr, struct store *s)
{
	struct store_user	u;
	char			hash[AUTH_HASH_MAX];
	int64_t			id;
	int			rv;

	if (auth_hash(wr->a_secret, AUTH_COST_INTERACTIVE, hash,
	    sizeof(hash)) == -1) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	if (wr->a_email[0] != '\0') {
		action_signup_email(wr, s, hash);
		return;
	}
	rv = store_user_by_msisdn(s, wr->a_msisdn, &u);
	if (rv == 0 && ((u.verified && u.pin_hash[0] != '\0') || u.blocked)) {
		action_set(wr, 409, "That number has an account: sign in.");
		return;
	}
	/*
	 * An account without a verified PIN (a pending sign-up, or one an
	 * SMS made): its PIN stays; the one asked for waits with the code
	 * and is set only when the code proves the number (no one resets
	 * another's), at most as often as store_limit_code() allows.
	 */
	if (rv == 0) {
		action_verify_code(wr, s, wr->a_msisdn, hash);
		return;
	}
	if (rv == STORE_NOTFOUND)
		rv = store_user_add(s, wr->a_msisdn, NULL, hash, "", &id);
	if (rv != 0) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	snprintf(wr->a_log, sizeof(wr->a_log), "user-added msisdn=%s "
	    "verified=0", wr->a_msisdn);
	action_verify_code(wr, s, wr->a_msisdn, NULL);
}

static void
action_run_verify(struct wreq *wr, struct store *s)
{
	struct store_user	u;
	char			want[80], got[65], pin[STORE_HASH_MAX] = "";
	int			tries = 0;

	if (!action_guess(wr, s, wr->a_msisdn))
		return;
	if (store_otp_get(s, wr->a_msisdn, want, sizeof(want), &tries) != 0) {
		action_set(wr, 400, "That code has expired: sign in again "
		    "for a new one.");
		return;
	}
	if (tries >= ACTION_OTP_TRIES) {
		store_otp_delete(s, wr->a_msisdn);
		action_set(wr, 429, "Too many tries: sign in again for a "
		    "new code.");
		return;
	}
	action_code_hash(wr->a_msisdn, wr->a_nonce, wr->a_secret, got,
	    sizeof(got));
	if (!auth_streq(want, got)) {
		action_set(wr, 400, "Wrong code.");
		return;
	}
	/* The code proved the number: the PIN its sign-up asked for. */
	if (store_user_by_msisdn(s, wr->a_msisdn, &u) != 0 || u.blocked ||
	    store_otp_pin(s, wr->a_msisdn, pin, sizeof(pin)) == -1 ||
	    (pin[0] != '\0' && store_user_set_pin(s, u.id, pin) != 0) ||
	    store_otp_delete(s, wr->a_msisdn) != 0 ||
	    store_user_set_flags(s, u.id, 1, 0) != 0) {
		action_set(wr, 500, "Please try again later.");
		return;
	}
	(void)store_guess_right(s, wr->a_msisdn, wr->addr);
	snprintf(wr->a_log, sizeof(wr->a_log), "user-verified msisdn=%s",
	    wr->a_msisdn);
	action_sign_in_as(wr, s, u.id);
}

static void
action_run_send(struct wreq *wr, struct store *s)
{
	struct store_delivery	d;
	char			err[256];
	int			rv;

	/* Counted with the line protocol's SENDs (store_limit.h). */
	if ((rv = store_limit_account(s, &wr->w->conf.limits, "send",
	    wr->user.id)) != 1) {
		if (rv == 0)
			snprintf(wr->a_log, sizeof(wr->a_log), "send-rate-"
			    "limited user=%" PRId64, wr->user.id);
		action_set(wr, rv == 0 ? 429 : 500, rv == 0 ? "That is enough "
		    "messages for this hour." : "Please try again later.");
		return;
	}
	memset(&d, 0, sizeof(d));
	snprintf(d.channel, sizeof(d.channel), "%s",
	    wr->a_msg->recipient[0] == '+' ? "sms" : "email");
	snprintf(d.address, sizeof(d.address), "%s", wr->a_msg->recipient);
	/* A preview renders as a message but has no delivery yet. */
	if ((wr->a_preview ? store_message_preview(s, wr->a_msg) :
	    store_message_submit(s, wr->a_msg, &d, 1)) != 0) {
		action_set(wr, 500, "The message could not be accepted; "
		    "please try again.");
		snprintf(wr->a_log, sizeof(wr->a_log), "send-failed "
		    "reason=\"%.100s\"", store_errmsg(s));
		return;
	}
	/* Wake renderd now rather than at its next look (core/base/notify.h). */
	(void)notify_post(wr->w->notify_dir, wr->a_msg->token, err,
	    sizeof(err));
	wr->a_status = 0;
	snprintf(wr->a_location, sizeof(wr->a_location), "/p/%s",
	    wr->a_msg->token);
	snprintf(wr->a_log, sizeof(wr->a_log), "%s id=%" PRId64
	    " character=%" PRId64 " channel=%s", wr->a_preview ?
	    "preview-accepted" : "message-accepted", wr->a_msg->id,
	    wr->a_msg->character, wr->a_preview ? "none" : d.channel);
}

/*
 * Send a preview (POST /m/TOKEN/send): its deliveries, now, with the
 * media already rendered; the gateway is woken for a ready one.
 */
static void
action_run_preview_send(struct wreq *wr, struct store *s)
{
	struct store_delivery	d;
	char			err[256];
	int			rv;

	memset(&d, 0, sizeof(d));
	snprintf(d.channel, sizeof(d.channel), "%s",
	    wr->a_msg->recipient[0] == '+' ? "sms" : "email");
	snprintf(d.address, sizeof(d.address), "%s", wr->a_msg->recipient);
	rv = store_message_preview_send(s, wr->a_msg->id, wr->user.id,
	    wr->a_msg->recipient, &d, 1);
	if (rv != 0) {
		action_set(wr, rv == STORE_NOTFOUND ? 404 : 500, rv ==
		    STORE_NOTFOUND ? "This preview has gone: it was sent, "
		    "or its hour is over." : "Please try again later.");
		return;
	}
	(void)notify_post(wr->w->notify_dir, wr->a_msg->token, err,
	    sizeof(err));
	wr->a_status = 0;
	snprintf(wr->a_location, sizeof(wr->a_location), "/m/%s",
	    wr->a_msg->token);
	snprintf(wr->a_log, sizeof(wr->a_log), "preview-sent id=%" PRId64
	    " channel=%s", wr->a_msg->id, d.channel);
}

/*
 * Delete a character the viewer owns, and its folder with the photo
 * (only the folder the store names, DATA/characters/ID): once gone from
 * the lists nothing may render it again.
 */
static void
action_run_delete_character(struct wreq *wr, struct store *s)
{
	struct store_character	ch;
	char			model[STORE_PATH_MAX], dir[CONF_PATH + 48];
	int			rv;

	snprintf(model, sizeof(model), "characters/%" PRId64, wr->a_id);
	rv = store_character_get(s, wr->a_id, &ch);
	if (rv == 0)
		rv = store_character_delete(s, wr->a_id, wr->user.id);
	wr->a_status = rv == 0 ? 0 : rv == STORE_CONFLICT ? 403 :
	    rv == STORE_NOTFOUND ? 404 : 500;
	snprintf(wr->a_location, sizeof(wr->a_location), "/c");
	snprintf(wr->a_notice, sizeof(wr->a_notice), "%s", rv ==
	    STORE_CONFLICT ? "That is not yours." : rv == STORE_NOTFOUND ?
	    "No such character." : "Please try again later.");
	if (rv != 0)
		return;
	if (strcmp(ch.model, model) == 0) {
		snprintf(dir, sizeof(dir), "%s/%" PRId64, wr->w->chars_dir,
		    wr->a_id);
		file_rmdir(dir);
	}
	snprintf(wr->a_log, sizeof(wr->a_log), "character-deleted id=%"
	    PRId64 " user=%" PRId64, wr->a_id, wr->user.id);
}

static void
action_run_signout(struct wreq *wr, struct store *s)
{
	store_session_delete(s, wr->ses.token);
	wr->a_status = 0;
	snprintf(wr->a_location, sizeof(wr->a_location), "/");
}

static void
action_run_delete_message(struct wreq *wr, struct store *s)
{
	int	rv;

	rv = store_message_delete(s, wr->a_id, wr->user.id);
	wr->a_status = rv == 0 ? 0 : rv == STORE_CONFLICT ? 403 : 500;
	snprintf(wr->a_location, sizeof(wr->a_location), "/outbox");
	snprintf(wr->a_notice, sizeof(wr->a_notice), "%s", rv ==
	    STORE_CONFLICT ? "That is not yours." : "Please try again later.");
}

/*
 * POST /confirm t=TOKEN password=...: the e-mail link with the password
 * its sign-up chose proves the address (store.h), then signs in.
 */
static void
action_run_confirm(struct wreq *wr, struct store *s)
{
	struct store_user	u;
	char			pw[STORE_HASH_MAX] = "";
	const char		*hash;
	int64_t			user = 0;
	int			rv, ok;

	rv = store_email_link_get(s, wr->a_nonce, &user, pw, sizeof(pw));
	if (rv == 0 && (rv = store_user_get(s, user, &u)) == 0 &&
	    !action_guess(wr, s, u.email))
		return;
	if (rv != 0) {
		action_set(wr, rv == STORE_NOTFOUND ? 404 : 500, rv ==
		    STORE_NOTFOUND ? "That link is used or has expired: sign "
		    "in for a new one." : "Please try again later.");
		return;
	}
	hash = pw[0] != '\0' ? pw : u.pw_hash[0] ? u.pw_hash :
	    wr->w->dummy_hash;
	ok = auth_verify(hash, wr->a_secret) == 1 && hash != wr->w->dummy_hash;
	if (!ok) {
		action_set(wr, 401, "Wrong password for this link: type the "
		    "one you chose when you signed up.");
		return;
	}
	(void)store_guess_right(s, u.email, wr->addr);
	if ((rv = store_email_link_take(s, wr->a_nonce, &user)) != 0) {
		action_set(wr, rv == STORE_NOTFOUND ? 404 : 500, rv ==
		    STORE_NOTFOUND ? "That link is used or has expired." :
		    "Please try again later.");
		return;
	}
	snprintf(wr->a_log, sizeof(wr->a_log), "email-verified user=%" PRId64,
	    user);
	action_sign_in_as(wr, s, user);
}

/* What each action does in its worker, with the worker's store. */
static void (*const action_runs[])(struct wreq *, struct store *) = {
	[WREQ_SIGNIN] = action_run_signin,
	[WREQ_SIGNUP] = action_run_signup,
	[WREQ_VERIFY] = action_run_verify,
	[WREQ_SIGNOUT] = action_run_signout,
	[WREQ_SEND] = action_run_send,
	[WREQ_PREVIEW_SEND] = action_run_preview_send,
	[WREQ_DELETE_CHARACTER] = action_run_delete_character,
	[WREQ_DELETE_MESSAGE] = action_run_delete_message,
	[WREQ_CONFIRM] = action_run_confirm,
};

static void
action_run(struct workers_job *j, struct store *s)
{
	struct wreq	*wr = (struct wreq *)j;

	action_set(wr, 500, "Please try again later.");
	if (s != NULL && (size_t)wr->act < sizeof(action_runs) /
	    sizeof(action_runs[0]) && action_runs[wr->act] != NULL)
		action_runs[wr->act](wr, s);
	explicit_bzero(wr->a_secret, sizeof(wr->a_secret));
}

static void
action_set_cookie(struct wreq *wr, int clear)
{
	reply_cookie(wr, HTTP_COOKIE, clear ? "" : wr->ses.token, clear ? 0 :
	    HTTP_SESSION_TTL);
}

/* Show the form again with what went wrong. */
static void
action_refuse(struct wreq *wr, int status, const char *notice)
{
	struct page_ctx	 c;
	struct page_out	 po;
	char		 err[256];
	int		 rv;

	reply_page_ctx(wr, &c);
	switch (wr->act) {
	case WREQ_SIGNIN:
	case WREQ_SIGNUP:
		rv = page_sign(&c, wr->act == WREQ_SIGNIN ? "signin" :
		    "signup", wr->a_msisdn, wr->a_email, notice, status, &po,
		    err, sizeof(err));
		break;
	case WREQ_VERIFY:
		rv = page_verify_for(&c, wr->a_msisdn, wr->a_nonce, notice,
		    status, &po, err, sizeof(err));
		break;
	case WREQ_CONFIRM:
		rv = page_confirm(&c, status == 404 ? NULL : wr->a_nonce,
		    notice, status, &po, err, sizeof(err));
		break;
	case WREQ_SEND:
		rv = page_compose(&c, wr->a_msg ? wr->a_msg->character : 0,
		    wr->a_msg ? wr->a_msg->recipient : NULL,
		    wr->a_msg ? wr->a_msg->text : NULL,
		    wr->a_msg ? wr->a_voice : NULL, notice, status, &po,
		    err, sizeof(err));
		break;
	default:
		reply_notice(wr, status, notice);
		return;
	}
	reply_built(wr, rv, &po, err);
}

static void
action_done(struct workers_job *j)
{
	struct wreq	*wr = (struct wreq *)j;

	if (wr->a_log[0] != '\0')
		log_info("%" PRIu64 " wapd %s", wr->id, wr->a_log);
	if (wr->a_mt != 0)
		log_debug("%" PRIu64 " wapd otp-issued msisdn=%s mt=%" PRId64
		    " gateways-woken=%d", wr->id, wr->a_msisdn, wr->a_mt,
		    wr->a_woke);
	if (wr->a_status != 0) {
		action_refuse(wr, wr->a_status, wr->a_notice);
		return;
	}
	switch (wr->act) {
	case WREQ_SIGNIN:
	case WREQ_SIGNUP:
	case WREQ_VERIFY:
	case WREQ_CONFIRM:
		if (wr->ses.token[0] == '\0')
			break;		/* on to the code */
		if (store_user_get(wr->w->store, wr->a_id, &wr->user) != 0) {
			action_refuse(wr, 500, "Please try again later.");
			return;
		}
		wr->signed_in = 1;
		wr->url_session = strcmp(wr->ses.kind, "wap") == 0;
		if (!wr->url_session)
			action_set_cookie(wr, 0);
		log_info("%" PRIu64 " wapd signed-in user=%" PRId64 " kind=%s",
		    wr->id, wr->a_id, wr->ses.kind);
		break;
	case WREQ_SIGNOUT:
		if (!wr->url_session)
			action_set_cookie(wr, 1);
		wr->signed_in = 0;
		break;
	default:
		break;
	}
	reply_redirect(wr, wr->a_location);
}

static void
action_submit(struct wreq *wr, enum wreq_action act)
{
	wr->act = act;
	if (workers_submit(wr->w->workers, &wr->job, action_run,
	    action_done) == -1) {
		log_warnx("%" PRIu64 " wapd workers-full", wr->id);
		reply_busy(wr);
	}
}

static void
action_lower(char *s)
{
	for (; *s != '\0'; s++)
		if (*s >= 'A' && *s <= 'Z')
			*s = (char)(*s - 'A' + 'a');
}

/* Read the sign-in/up form into wr; 0 after replying. */
static int
action_credentials(struct wreq *wr, int signup)
{
	const char	*email = http_param(wr, "email");
	const char	*pw = http_param(wr, "password");
	const char	*n = http_param(wr, "n");
	const char	*pin = http_param(wr, "pin");
	const char	*why = NULL;

	if (email != NULL && *email != '\0') {
		snprintf(wr->a_email, sizeof(wr->a_email), "%s", email);
		if (!valid_email(email, &why))
			why = "That e-mail address does not look right.";
		else if (pw == NULL || !valid_password(pw, &why))
			why = signup ? "A password needs 8 characters or "
			    "more." : "Wrong e-mail address or password.";
		else
			snprintf(wr->a_secret, sizeof(wr->a_secret), "%s", pw);
	} else {
		if (n != NULL)
			snprintf(wr->a_msisdn, sizeof(wr->a_msisdn), "%s", n);
		if (viewer_msisdn(n, wr->a_msisdn, sizeof(wr->a_msisdn)) == -1)
			why = "Give your number with its country code, like "
			    "+385911234567.";
		else if (pin == NULL || !valid_pin(pin, &why))
			why = "A PIN is 4 to 8 digits.";
		else
			snprintf(wr->a_secret, sizeof(wr->a_secret), "%s", pin);
	}
	if (why != NULL) {
		action_refuse(wr, 400, why);
		return 0;
	}
	return 1;
}

/* POST /signin and /signup: the same form, to two ends. */
static void
action_sign(struct wreq *wr, const char *arg, const char *ext)
{
	int	signup = strcmp(wr->path, "/signup") == 0;

	(void)arg;
	(void)ext;
	wr->act = signup ? WREQ_SIGNUP : WREQ_SIGNIN;
	if (action_credentials(wr, signup))
		action_submit(wr, wr->act);
}

static void
action_verify(struct wreq *wr, const char *arg, const char *ext)
{
	const char	*n = http_param(wr, "n");
	const char	*code = http_param(wr, "code"), *p;

	(void)arg;
	(void)ext;
	wr->act = WREQ_VERIFY;
	if (viewer_msisdn(n, wr->a_msisdn, sizeof(wr->a_msisdn)) == -1) {
		reply_notice(wr, 400, "Which phone number?");
		return;
	}
	if (code == NULL || strlen(code) != 6 ||
	    strspn(code, "0123456789") != 6) {
		action_refuse(wr, 400, "The code is six digits.");
		return;
	}
	/* The page that asked for the code (action_code_hash()). */
	if ((p = http_param(wr, "p")) != NULL && page_token_ok(p))
		snprintf(wr->a_nonce, sizeof(wr->a_nonce), "%s", p);
	/* The code tried is a secret: wiped after the worker. */
	snprintf(wr->a_secret, sizeof(wr->a_secret), "%s", code);
	action_submit(wr, WREQ_VERIFY);
}

/* POST /confirm: the link's form (pageget_confirm()). */
static void
action_confirm(struct wreq *wr, const char *arg, const char *ext)
{
	const char	*t = http_param(wr, "t");
	const char	*pw = http_param(wr, "password"), *why = NULL;

	(void)arg;
	(void)ext;
	wr->act = WREQ_CONFIRM;
	if (t == NULL || !page_token_ok(t)) {
		reply_notice(wr, 404, "That link is used or has expired: sign "
		    "in for a new one.");
		return;
	}
	snprintf(wr->a_nonce, sizeof(wr->a_nonce), "%s", t);
	if (pw == NULL || !valid_password(pw, &why)) {
		action_refuse(wr, 401, "Wrong password for this link: type "
		    "the one you chose when you signed up.");
		return;
	}
	snprintf(wr->a_secret, sizeof(wr->a_secret), "%s", pw);
	action_submit(wr, WREQ_CONFIRM);
}

static void
action_signout(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	action_submit(wr, WREQ_SIGNOUT);
}

/*
 * The text of /send by the one rule of every interface (valid.h), its
 * wording the line protocol's; NULL when it passes. A textarea's line
 * breaks are blanks, as a phone's keyboard's would be.
 */
static const char *
action_text(struct wreq *wr, const char *text)
{
	char		*why = wr->a_notice;
	const char	*w;
	char		*t = wr->a_msg->text, *p;
	long		 rv;
	size_t		 n;

	if (text == NULL || strlen(text) >= STORE_TEXT_MAX)
		return "Type a text (it may be long, but not too long).";
	for (p = t; *p != '\0'; p++)
		if (*p == '\r' || *p == '\n')
			*p = ' ';
	/* A %00 stays in: the text is refused, never cut there. */
	n = strlen(t) + (strcmp(wr->form_nul, "text") == 0);
	rv = valid_message_text(t, n, wr->w->conf.limits.max_text, &w);
	if (rv == VALID_TEXT_LONG)
		snprintf(why, sizeof(wr->a_notice), "text longer than %d "
		    "characters", wr->w->conf.limits.max_text);
	else if (rv < 0)
		snprintf(why, sizeof(wr->a_notice), "%s", w);
	return rv < 0 ? why : NULL;
}

static void
action_send(struct wreq *wr, const char *arg, const char *ext)
{
	const struct conf	*c = &wr->w->conf;
	struct store_character	 ch;
	const char		*to = http_param(wr, "to");
	const char		*text = http_param(wr, "text");
	const char		*cs = http_param(wr, "c"), *why = NULL;
	const char		*voice = http_param(wr, "voice");
	const char		*pv = http_param(wr, "preview");
	int64_t			 id = 0;

	(void)arg;
	(void)ext;
	wr->act = WREQ_SEND;
	/* The compose form's Preview button (livemail-wapd(8), PREVIEW). */
	wr->a_preview = pv != NULL && pv[0] != '\0';
	/* Only a proved number or address sends. */
	if (!wr->user.verified) {
		reply_notice(wr, 403, "Verify your number or address first.");
		return;
	}
	if ((wr->a_msg = calloc(1, sizeof(*wr->a_msg))) == NULL) {
		reply_busy(wr);
		return;
	}
	if (cs != NULL && strlen(cs) <= 18 && strspn(cs, "0123456789") ==
	    strlen(cs))
		id = strtoll(cs, NULL, 10);
	/* Private characters are usable only by their owner. */
	if (id <= 0 || store_character_get(wr->w->store, id, &ch) != 0 ||
	    (!ch.public && ch.owner != wr->user.id)) {
		reply_notice(wr, 404, "No such character.");
		return;
	}
	wr->a_msg->character = id;
	wr->a_msg->sender = wr->user.id;
	snprintf(wr->a_voice, sizeof(wr->a_voice), "%s", voice != NULL ?
	    voice : "");
	/* The voice chosen, else the character's own, else default-voice. */
	snprintf(wr->a_msg->voice, sizeof(wr->a_msg->voice), "%s",
	    voice != NULL && voice[0] != '\0' ? voice : ch.voice[0] != '\0' ?
	    ch.voice : c->render.default_voice);
	if (to != NULL)
		snprintf(wr->a_msg->recipient, sizeof(wr->a_msg->recipient),
		    "%s", to);
	if (text != NULL)
		snprintf(wr->a_msg->text, sizeof(wr->a_msg->text), "%s", text);
	if (to != NULL && strchr(to, '@') != NULL) {
		if (!valid_email(to, &why))
			why = "That e-mail address does not look right.";
		else
			action_lower(wr->a_msg->recipient);
	} else if (viewer_msisdn(to, wr->a_msg->recipient,
	    sizeof(wr->a_msg->recipient)) == -1)
		why = "Send to a number with its country code, or an e-mail "
		    "address.";
	/* A voice of the compose pages' menu, or "" for default-voice. */
	if (why == NULL && voice != NULL && voice[0] != '\0' &&
	    voice_menu_find(voice) == NULL) {
		/* Named back only when it is a plain short word. */
		snprintf(wr->a_notice, sizeof(wr->a_notice), "Unknown voice "
		    "\"%s\": choose one from the list.", strlen(voice) <= 32 &&
		    strspn(voice, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMN"
		    "OPQRSTUVWXYZ0123456789+-_/") == strlen(voice) ? voice :
		    "?");
		why = wr->a_notice;
		wr->a_voice[0] = '\0';
	}
	if (why == NULL)
		why = action_text(wr, text);
	if (why != NULL) {
		action_refuse(wr, 400, why);
		return;
	}
	action_submit(wr, WREQ_SEND);
}

static void
action_delete_character(struct wreq *wr, const char *arg, const char *ext)
{
	struct store_character	ch;
	int64_t			id = strtoll(arg, NULL, 10);

	(void)ext;
	wr->act = WREQ_DELETE_CHARACTER;
	/* Someone else's private character does not exist for you. */
	if (store_character_get(wr->w->store, id, &ch) != 0 ||
	    (!ch.public && ch.owner != wr->user.id)) {
		reply_notice(wr, 404, "No such character.");
		return;
	}
	if (ch.owner != wr->user.id) {
		log_info("%" PRIu64 " wapd not-owner user=%" PRId64
		    " character=%" PRId64, wr->id, wr->user.id, id);
		reply_notice(wr, 403, "That is not yours.");
		return;
	}
	wr->a_id = id;
	action_submit(wr, WREQ_DELETE_CHARACTER);
}

/* POST /m/TOKEN/send: the preview's Send, by its sender only. */
static void
action_preview_send(struct wreq *wr, const char *token, const char *ext)
{
	struct store_message	*m;

	(void)ext;
	wr->act = WREQ_PREVIEW_SEND;
	if (!wr->user.verified) {
		reply_notice(wr, 403, "Verify your number or address first.");
		return;
	}
	/*
	 * reply_message() hides another's preview: 404, and frees wr with
	 * its reply, so its answer goes to a local first.
	 */
	if ((m = reply_message(wr, token, "No such preview.")) == NULL)
		return;
	if (!m->preview) {
		free(m);
		reply_notice(wr, 404, "This message has gone already.");
		return;
	}
	wr->a_msg = m;
	action_submit(wr, WREQ_PREVIEW_SEND);
}

static void
action_delete_message(struct wreq *wr, const char *token, const char *ext)
{
	struct store_message	*m;

	(void)ext;
	wr->act = WREQ_DELETE_MESSAGE;
	if ((m = reply_message(wr, token, "No such message.")) == NULL)
		return;
	if (m->sender != wr->user.id) {
		free(m);
		log_info("%" PRIu64 " wapd not-owner user=%" PRId64, wr->id,
		    wr->user.id);
		reply_notice(wr, 403, "That is not yours.");
		return;
	}
	wr->a_id = m->id;
	free(m);
	action_submit(wr, WREQ_DELETE_MESSAGE);
}

/*
 * livemail-wapd(8), URLS: the forms. Signing in needs no session, but
 * a web form still carries its anonymous token (login CSRF).
 */
const struct route action_routes[] = {
	{ ROUTE_POST, "/signin", ROUTE_ARG_NONE, "", ROUTE_FORM | ROUTE_CSRF,
	    action_sign },
	{ ROUTE_POST, "/signup", ROUTE_ARG_NONE, "", ROUTE_FORM | ROUTE_CSRF,
	    action_sign },
	{ ROUTE_POST, "/verify", ROUTE_ARG_NONE, "", ROUTE_FORM | ROUTE_CSRF,
	    action_verify },
	{ ROUTE_POST, "/confirm", ROUTE_ARG_NONE, "", ROUTE_FORM | ROUTE_CSRF,
	    action_confirm },
	{ ROUTE_POST, "/signout", ROUTE_ARG_NONE, "", ROUTE_FORM |
	    ROUTE_CSRF_SESSION, action_signout },
	{ ROUTE_POST, "/send", ROUTE_ARG_NONE, "", ROUTE_FORM |
	    ROUTE_CSRF_SESSION, action_send },
	{ ROUTE_POST, "/c/", ROUTE_ARG_ID, "/delete", ROUTE_FORM |
	    ROUTE_CSRF_SESSION, action_delete_character },
	{ ROUTE_POST, "/m/", ROUTE_ARG_TOKEN, "/send", ROUTE_FORM |
	    ROUTE_CSRF_SESSION, action_preview_send },
	{ ROUTE_POST, "/m/", ROUTE_ARG_TOKEN, "/delete", ROUTE_FORM |
	    ROUTE_CSRF_SESSION, action_delete_message },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
