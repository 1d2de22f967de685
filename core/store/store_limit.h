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
 * The limiter of every process (livemail.conf(5), limits): counts kept
 * in the store, so that livemail-wapd and livemail-gateway, however many
 * of each, count the same PIN guesses, sends and uploads. The in-memory
 * token bucket (core/base/bucket.h) stays the flood guard of a single
 * process; what an account or a credential may do is counted here.
 */

#ifndef LM_STORE_LIMIT_H
#define LM_STORE_LIMIT_H

#include <stdint.h>

struct store;
struct conf_limits;

#define STORE_LIMIT_KEY_MAX	400	/* longer keys are refused */
#define STORE_LIMIT_STRIKES_MAX	10	/* pauses double at most so often */

/*
 * At most max events of a key in window seconds. With pause set, the
 * event after the max starts a pause of window seconds, twice as long
 * each time it happens again (a right guess forgets them).
 */
struct store_limit {
	int	max;
	int	window;
	int	pause;
};

/*
 * Count one event of key: 1 when it fits (it is counted), 0 when it is
 * over the limit (nothing is counted; *wait, if not NULL, is how many
 * seconds until one fits again), -1 on error.
 */
int	store_limit_take(struct store *, const char *key,
	    const struct store_limit *, int64_t *wait);
/* Forget key's count and pauses (a right guess, for the pair). */
int	store_limit_forget(struct store *, const char *key);
/* Give back one counted event of key. */
int	store_limit_undo(struct store *, const char *key);
/* Delete the counts that can no longer matter; how many, or -1. */
int	store_limit_purge(struct store *);

/*
 * PIN, password and code guesses for account (an E.164 number or an
 * e-mail address, as typed) from addr (the client's IP address):
 * counted by the pair (login-guesses in login-window, then a doubling
 * pause), by the account alone (account-guesses in login-window: many
 * addresses together) and by the address alone (logins-per-minute:
 * many accounts from one), before the secret is checked and whether or
 * not the account exists. 1 to go on, 0 limited, -1 on error; all pass
 * when limits are off. store_guess_right() after the secret was right:
 * the pair's count and pauses go and the account's guess is given back.
 */
int	store_guess_take(struct store *, const struct conf_limits *,
	    const char *account, const char *addr);
int	store_guess_right(struct store *, const char *account,
	    const char *addr);

/*
 * An account's events by kind ("send", "character", "upload"), per
 * hour by the limits of livemail.conf(5) (messages-per-hour,
 * characters-per-hour, uploads-per-hour), the same in every interface;
 * and the one-time codes sent to a number (one per code-interval,
 * codes-per-day a day). 1, 0 or -1 as store_limit_take().
 */
int	store_limit_account(struct store *, const struct conf_limits *,
	    const char *kind, int64_t user);
int	store_limit_code(struct store *, const struct conf_limits *,
	    const char *msisdn);

#endif
