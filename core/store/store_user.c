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
 * The store's people: users, the line protocol's login tokens, web and
 * WAP sessions, one-time codes and the devices seen by the WAP gateway.
 */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "auth.h"
#include "rand.h"
#include "store.h"
#include "store_int.h"

/* Users. */

static void
store_row_user(struct store_cur *st, void *p)
{
	struct store_user	*u = p;

	memset(u, 0, sizeof(*u));
	store_cols(st, "IssssiiI", &u->id, STORE_STR(u->msisdn),
	    STORE_STR(u->email), STORE_STR(u->pin_hash),
	    STORE_STR(u->pw_hash), &u->verified, &u->blocked, &u->created);
}

int
store_user_add(struct store *s, const char *msisdn, const char *email,
    const char *pin_hash, const char *pw_hash, int64_t *id)
{
	int	rv;

	if ((msisdn == NULL || *msisdn == '\0') &&
	    (email == NULL || *email == '\0'))
		return store_err(s, "user needs an MSISDN or an e-mail "
		    "address");
	rv = store_run(s, Q_USER_ADD, "zzSSI", msisdn, email, pin_hash,
	    pw_hash, store_now());
	if (rv == STORE_CONFLICT)
		store_err(s, "user exists");
	if (rv == 0 && id != NULL)
		*id = store_last_id(s);
	return rv;
}

int
store_user_get(struct store *s, int64_t id, struct store_user *u)
{
	return store_row(s, Q_USER_GET, store_row_user, u, "I", id);
}

int
store_user_by_msisdn(struct store *s, const char *msisdn,
    struct store_user *u)
{
	return store_row(s, Q_USER_BY_MSISDN, store_row_user, u, "s", msisdn);
}

int
store_user_by_email(struct store *s, const char *email,
    struct store_user *u)
{
	return store_row(s, Q_USER_BY_EMAIL, store_row_user, u, "s", email);
}

int
store_user_set_flags(struct store *s, int64_t id, int verified, int blocked)
{
	return store_change(s, STORE_NOTFOUND, Q_USER_FLAGS, "Iii", id,
	    verified, blocked);
}

int
store_user_set_pin(struct store *s, int64_t id, const char *pin_hash)
{
	return store_change(s, STORE_NOTFOUND, Q_USER_PIN, "Is", id,
	    pin_hash);
}

int
store_user_list(struct store *s, int (*cb)(void *, const struct store_user *),
    void *arg)
{
	struct store_cur	*st = store_bind(s, Q_USER_LIST, "");

	STORE_LIST(s, Q_USER_LIST, st, struct store_user, store_row_user, cb,
	    arg);
}

/* Login tokens. */

int
store_login_add(struct store *s, int64_t user, int ttl, char *token,
    size_t len)
{
	char	h[AUTH_TOKEN_HASH_MAX];
	int	rv;

	if (len < STORE_TOKEN_MAX || ttl <= 0)
		return store_err(s, "bad login token arguments");
	if (rand_token(token, len) == -1)
		return store_err(s, "getrandom: %s", strerror(errno));
	/* Only the hash is kept: the token is the client's alone. */
	(void)auth_token_hash(token, h, sizeof(h));
	rv = store_run(s, Q_LOGIN_ADD, "sIIi", h, user, store_now(), ttl);
	if (rv == STORE_CONFLICT)
		store_err(s, "no such user");
	if (rv != 0)
		token[0] = '\0';
	return rv;
}

int
store_login_get(struct store *s, const char *token, int64_t *user)
{
	char	h[AUTH_TOKEN_HASH_MAX];

	(void)auth_token_hash(token, h, sizeof(h));
	return store_row(s, Q_LOGIN_GET, store_row_int64, user, "sI", h,
	    store_now());
}

int
store_login_delete(struct store *s, const char *token)
{
	char	h[AUTH_TOKEN_HASH_MAX];

	(void)auth_token_hash(token, h, sizeof(h));
	return store_change(s, STORE_NOTFOUND, Q_LOGIN_DELETE, "s", h);
}

int
store_login_purge(struct store *s)
{
	return store_count(s, Q_LOGIN_PURGE, "I", store_now());
}

/* Sessions. */

int
store_session_add(struct store *s, const char *token, int64_t user,
    const char *kind, const char *csrf, int ttl)
{
	char	h[AUTH_TOKEN_HASH_MAX];

	(void)auth_token_hash(token, h, sizeof(h));
	return store_run(s, Q_SES_ADD, "sIsSIi", h, user, kind, csrf,
	    store_now(), ttl);
}

/* SES_GET's row: the token is the caller's. */
static void
store_row_session(struct store_cur *st, void *p)
{
	struct store_session	*ses = p;

	store_cols(st, "IssI", &ses->user, STORE_STR(ses->kind),
	    STORE_STR(ses->csrf), &ses->expires);
}

int
store_session_get(struct store *s, const char *token,
    struct store_session *ses)
{
	struct store_session	r;
	char			h[AUTH_TOKEN_HASH_MAX];
	int			rv;

	memset(&r, 0, sizeof(r));
	(void)auth_token_hash(token, h, sizeof(h));
	rv = store_row(s, Q_SES_GET, store_row_session, &r, "sI", h,
	    store_now());
	if (rv == 0) {
		snprintf(r.token, sizeof(r.token), "%s", token);
		*ses = r;
	}
	return rv;
}

int
store_session_delete(struct store *s, const char *token)
{
	char	h[AUTH_TOKEN_HASH_MAX];

	(void)auth_token_hash(token, h, sizeof(h));
	return store_run(s, Q_SES_DELETE, "s", h);
}

int
store_session_purge(struct store *s)
{
	return store_run(s, Q_SES_PURGE, "I", store_now());
}

/* One-time codes. */

int
store_otp_put(struct store *s, const char *msisdn, const char *code_hash,
    int ttl)
{
	return store_run(s, Q_OTP_PUT, "ssI", msisdn, code_hash,
	    store_now() + ttl);
}

struct store_otp_row {
	char	code_hash[STORE_HASH_MAX];
	int64_t	expires;
	int	tries;
};

static void
store_row_otp(struct store_cur *st, void *p)
{
	struct store_otp_row	*o = p;

	store_cols(st, "sIi", STORE_STR(o->code_hash), &o->expires,
	    &o->tries);
}

int
store_otp_get(struct store *s, const char *msisdn, char *code_hash,
    size_t len, int *tries)
{
	struct store_otp_row	o;
	int			rv;

	rv = store_row(s, Q_OTP_GET, store_row_otp, &o, "s", msisdn);
	if (rv == 0 && o.expires <= store_now())
		rv = STORE_NOTFOUND;
	if (rv != 0)
		return rv;
	snprintf(code_hash, len, "%s", o.code_hash);
	*tries = o.tries;
	return store_run(s, Q_OTP_TRY, "s", msisdn);
}

int
store_otp_pending(struct store *s, const char *msisdn, const char *code_hash,
    const char *pin_hash, int ttl)
{
	return store_run(s, Q_OTP_PENDING, "ssIS", msisdn, code_hash,
	    store_now() + ttl, pin_hash);
}

static void
store_row_pin(struct store_cur *st, void *p)
{
	struct store_user	*u = p;

	store_cols(st, "s", STORE_STR(u->pin_hash));
}

int
store_otp_pin(struct store *s, const char *msisdn, char *pin_hash,
    size_t len)
{
	struct store_user	u;
	int			rv;

	u.pin_hash[0] = '\0';
	if ((rv = store_row(s, Q_OTP_PIN, store_row_pin, &u, "s",
	    msisdn)) == 0)
		snprintf(pin_hash, len, "%s", u.pin_hash);
	return rv;
}

int
store_otp_delete(struct store *s, const char *msisdn)
{
	return store_run(s, Q_OTP_DELETE, "s", msisdn);
}

/* Devices. */

int
store_device_put(struct store *s, const char *msisdn,
    const struct store_device *d)
{
	return store_run(s, Q_DEV_PUT, "ssssI", msisdn, d->user_agent,
	    d->uaprof, d->accept, store_now());
}

static void
store_row_device(struct store_cur *st, void *p)
{
	struct store_device	*d = p;

	memset(d, 0, sizeof(*d));
	store_cols(st, "sssI", STORE_STR(d->user_agent), STORE_STR(d->uaprof),
	    STORE_STR(d->accept), &d->seen);
}

int
store_device_get(struct store *s, const char *msisdn, struct store_device *d)
{
	return store_row(s, Q_DEV_GET, store_row_device, d, "s", msisdn);
}

/* Proving a number or an address. */

int
store_user_proved(struct store *s, const char *msisdn)
{
	int	rv;

	/* The number's owner sent an SMS: no code is needed any more. */
	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_count(s, Q_USER_PROVED, "s", msisdn)) == -1 ||
	    store_run(s, Q_OTP_DELETE, "s", msisdn) != 0) {
		store_rollback(s);
		return -1;
	}
	if (store_commit(s) == -1)
		return -1;
	return rv;
}

int
store_email_link_add(struct store *s, int64_t user, const char *pw_hash,
    int ttl, char *token, size_t len)
{
	char	h[AUTH_TOKEN_HASH_MAX];
	int	rv;

	if (len < STORE_TOKEN_MAX || ttl <= 0)
		return store_err(s, "bad e-mail link arguments");
	if (rand_token(token, len) == -1)
		return store_err(s, "getrandom: %s", strerror(errno));
	(void)auth_token_hash(token, h, sizeof(h));
	/*
	 * Each sign-up's link waits beside the others (no one voids
	 * another's): only the expired go.
	 */
	if (store_begin(s) == -1)
		return -1;
	if (store_run(s, Q_ELINK_CLEAR, "II", (int64_t)0, store_now()) != 0 ||
	    (rv = store_run(s, Q_ELINK_ADD, "sIIs", h, user,
	    store_now() + ttl, pw_hash != NULL ? pw_hash : "")) != 0) {
		store_rollback(s);
		token[0] = '\0';
		return -1;
	}
	return store_commit(s);
}

struct store_link_row {
	int64_t	user;
	char	pw_hash[STORE_HASH_MAX];
};

static void
store_row_link(struct store_cur *st, void *p)
{
	struct store_link_row	*l = p;

	store_cols(st, "Is", &l->user, STORE_STR(l->pw_hash));
}

int
store_email_link_get(struct store *s, const char *token, int64_t *user,
    char *pw_hash, size_t len)
{
	struct store_link_row	l;
	char			h[AUTH_TOKEN_HASH_MAX];
	int			rv;

	memset(&l, 0, sizeof(l));
	(void)auth_token_hash(token, h, sizeof(h));
	if ((rv = store_row(s, Q_ELINK_GET, store_row_link, &l, "sI", h,
	    store_now())) == 0) {
		*user = l.user;
		snprintf(pw_hash, len, "%s", l.pw_hash);
	}
	return rv;
}

int
store_email_link_take(struct store *s, const char *token, int64_t *user)
{
	char	h[AUTH_TOKEN_HASH_MAX], pw[STORE_HASH_MAX] = "";
	int	rv;

	(void)auth_token_hash(token, h, sizeof(h));
	if (store_begin(s) == -1)
		return -1;
	rv = store_email_link_get(s, token, user, pw, sizeof(pw));
	if (rv == 0)
		rv = store_row(s, Q_ELINK_TAKE, store_row_int64, user, "sI",
		    h, store_now());
	/* The password this link's sign-up chose; the others' links go. */
	if (rv == 0 && pw[0] != '\0' &&
	    store_run(s, Q_USER_PW, "Is", *user, pw) != 0)
		rv = -1;
	if (rv == 0 && (rv = store_user_verify(s, *user)) != 0)
		rv = rv == STORE_NOTFOUND ? STORE_NOTFOUND : -1;
	if (rv == -1) {
		store_rollback(s);
		return -1;
	}
	return store_commit(s) == -1 ? -1 : rv;
}

int
store_user_unproved_purge(struct store *s, int age)
{
	return store_count(s, Q_USER_UNPROVED_PURGE, "II", store_now() - age,
	    store_now());
}

int
store_user_verify(struct store *s, int64_t id)
{
	struct store_user	u;
	int			rv;

	if ((rv = store_user_get(s, id, &u)) != 0)
		return rv;
	if (store_run(s, Q_ELINK_CLEAR, "II", id, store_now()) != 0)
		return -1;
	return store_user_set_flags(s, id, 1, u.blocked);
}
