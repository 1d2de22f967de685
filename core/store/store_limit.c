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
 * The limiter kept in the store (store_limit.h): fixed windows with
 * doubling pauses, one row a key, changed in one transaction so that
 * two processes counting at once count both.
 */

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "conf.h"
#include "store.h"
#include "store_int.h"
#include "store_limit.h"

#define STORE_LIMIT_KEEP	86400	/* pauses are remembered a day */

struct store_limit_row {
	int64_t	n, since, until, strikes;
};

static void
store_row_limit(struct store_cur *st, void *p)
{
	struct store_limit_row	*r = p;

	store_cols(st, "IIII", &r->n, &r->since, &r->until, &r->strikes);
}

/* The decision of one take on row r at now: 1 fits, 0 over. */
static int
store_limit_decide(struct store_limit_row *r, const struct store_limit *l,
    int64_t now, int64_t *wait)
{
	int64_t	len;

	if (r->until > now) {
		*wait = r->until - now;
		return 0;
	}
	/* A day without a pause: the next one is short again. */
	if (r->until != 0 && now - r->until > STORE_LIMIT_KEEP)
		r->strikes = 0;
	if (now - r->since >= l->window) {
		r->n = 0;
		r->since = now;
	}
	if (r->n < l->max) {
		r->n++;
		return 1;
	}
	if (!l->pause) {
		*wait = r->since + l->window - now;
		return 0;
	}
	len = (int64_t)l->window << (r->strikes < STORE_LIMIT_STRIKES_MAX ?
	    r->strikes : STORE_LIMIT_STRIKES_MAX);
	r->strikes++;
	r->until = now + len;
	r->n = 0;
	r->since = r->until;
	*wait = len;
	return -2;	/* over, and the pause is to be written */
}

int
store_limit_take(struct store *s, const char *key,
    const struct store_limit *l, int64_t *wait)
{
	struct store_limit_row	r;
	int64_t			now = store_now(), w = 0, exp;
	int			rv, fit;

	if (strlen(key) > STORE_LIMIT_KEY_MAX || l->max < 1 || l->window < 1)
		return store_err(s, "bad limit arguments");
	if (store_begin(s) == -1)
		return -1;
	memset(&r, 0, sizeof(r));
	rv = store_row(s, Q_LIMIT_GET, store_row_limit, &r, "s", key);
	if (rv == STORE_NOTFOUND)
		r.since = now;
	else if (rv != 0)
		goto fail;
	fit = store_limit_decide(&r, l, now, &w);
	if (fit != 0) {
		exp = (r.until > r.since ? r.until : r.since) + l->window;
		if (l->pause)
			exp += STORE_LIMIT_KEEP;
		if (store_run(s, Q_LIMIT_PUT, "sIIIII", key, r.n, r.since,
		    r.until, r.strikes, exp) != 0)
			goto fail;
	}
	if (store_commit(s) == -1)
		return -1;
	if (wait != NULL)
		*wait = w;
	return fit == 1;
fail:
	store_rollback(s);
	return -1;
}

int
store_limit_forget(struct store *s, const char *key)
{
	return store_run(s, Q_LIMIT_DELETE, "s", key) == 0 ? 0 : -1;
}

int
store_limit_undo(struct store *s, const char *key)
{
	return store_run(s, Q_LIMIT_UNDO, "s", key) == 0 ? 0 : -1;
}

int
store_limit_purge(struct store *s)
{
	return store_count(s, Q_LIMIT_PURGE, "I", store_now());
}

/* The limiter's keys: a kind, then what it counts, cut never. */
static int
store_limit_key(char *buf, size_t len, const char *kind, const char *a,
    const char *b)
{
	int	n;

	n = snprintf(buf, len, "%s:%s%s%s", kind, a, b ? " " : "",
	    b ? b : "");
	return n < 0 || (size_t)n >= len ? -1 : 0;
}

int
store_guess_take(struct store *s, const struct conf_limits *c,
    const char *account, const char *addr)
{
	const struct store_limit	 pair = { c->login_guesses,
					    c->login_window, 1 };
	const struct store_limit	 acct = { c->account_guesses,
					    c->login_window, 0 };
	const struct store_limit	 from = { c->logins_per_minute, 60, 0 };
	char				 kp[STORE_LIMIT_KEY_MAX + 1];
	char				 ka[STORE_LIMIT_KEY_MAX + 1];
	char				 kf[STORE_LIMIT_KEY_MAX + 1];
	int				 rv;

	if (!c->rate_limits)
		return 1;
	if (store_limit_key(kp, sizeof(kp), "guess", account, addr) == -1 ||
	    store_limit_key(ka, sizeof(ka), "guess-account", account,
	    NULL) == -1 ||
	    store_limit_key(kf, sizeof(kf), "guess-from", addr, NULL) == -1)
		return store_err(s, "limit key too long");
	/* The pair first: a paused pair costs the account nothing. */
	if ((rv = store_limit_take(s, kp, &pair, NULL)) != 1)
		return rv;
	if ((rv = store_limit_take(s, kf, &from, NULL)) != 1)
		return rv;
	return store_limit_take(s, ka, &acct, NULL);
}

int
store_guess_right(struct store *s, const char *account, const char *addr)
{
	char	kp[STORE_LIMIT_KEY_MAX + 1], ka[STORE_LIMIT_KEY_MAX + 1];

	if (store_limit_key(kp, sizeof(kp), "guess", account, addr) == -1 ||
	    store_limit_key(ka, sizeof(ka), "guess-account", account,
	    NULL) == -1)
		return store_err(s, "limit key too long");
	if (store_limit_forget(s, kp) == -1)
		return -1;
	return store_limit_undo(s, ka);
}

int
store_limit_account(struct store *s, const struct conf_limits *c,
    const char *kind, int64_t user)
{
	struct store_limit	l = { 0, 3600, 0 };
	char			who[32], key[64];

	if (!c->rate_limits)
		return 1;
	if (strcmp(kind, "send") == 0)
		l.max = c->messages_per_hour;
	else if (strcmp(kind, "character") == 0)
		l.max = c->characters_per_hour;
	else if (strcmp(kind, "upload") == 0)
		l.max = c->uploads_per_hour;
	else
		return store_err(s, "no limit of kind %s", kind);
	snprintf(who, sizeof(who), "%" PRId64, user);
	if (store_limit_key(key, sizeof(key), kind, who, NULL) == -1)
		return store_err(s, "limit key too long");
	return store_limit_take(s, key, &l, NULL);
}

int
store_limit_code(struct store *s, const struct conf_limits *c,
    const char *msisdn)
{
	const struct store_limit	gap = { 1, c->code_interval, 0 };
	const struct store_limit	day = { c->codes_per_day, 86400, 0 };
	char				kg[STORE_LIMIT_KEY_MAX + 1];
	char				kd[STORE_LIMIT_KEY_MAX + 1];
	int				rv;

	/* Codes are SMS to someone's phone: counted even with limits off. */
	if (store_limit_key(kg, sizeof(kg), "code", msisdn, NULL) == -1 ||
	    store_limit_key(kd, sizeof(kd), "code-day", msisdn, NULL) == -1)
		return store_err(s, "limit key too long");
	if (c->code_interval > 0 &&
	    (rv = store_limit_take(s, kg, &gap, NULL)) != 1)
		return rv;
	return store_limit_take(s, kd, &day, NULL);
}
