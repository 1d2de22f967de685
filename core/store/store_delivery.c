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
 * The store's deliveries: how a message reaches each recipient (link,
 * SMS, WAP Push, MMS, e-mail), queued once the message is ready and
 * leased to a sender for each attempt.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "store.h"
#include "store_int.h"

static void
store_row_delivery(struct store_cur *st, void *p)
{
	struct store_delivery	*d = p;

	memset(d, 0, sizeof(*d));
	store_cols(st, "IIsssiIss", &d->id, &d->message, STORE_STR(d->channel),
	    STORE_STR(d->address), STORE_STR(d->state), &d->attempts,
	    &d->next_try, STORE_STR(d->smsc_id), STORE_STR(d->reason));
}

int
store_delivery_list(struct store *s, int64_t message,
    int (*cb)(void *, const struct store_delivery *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_DLV_LIST, "I", message);

	STORE_LIST(s, Q_DLV_LIST, st, struct store_delivery,
	    store_row_delivery, cb, arg);
}

int
store_delivery_due(struct store *s, int64_t now, int limit,
    int (*cb)(void *, const struct store_delivery *), void *arg)
{
	struct store_cur	*st;

	st = store_bind(s, Q_DLV_DUE, "Ii", now, limit);

	STORE_LIST(s, Q_DLV_DUE, st, struct store_delivery,
	    store_row_delivery, cb, arg);
}

int
store_delivery_get(struct store *s, int64_t id, struct store_delivery *d)
{
	return store_row(s, Q_DLV_GET, store_row_delivery, d, "I", id);
}

int
store_delivery_attempt(struct store *s, int64_t id, const char *channel,
    int lease)
{
	int	rv;

	rv = store_change(s, STORE_CONFLICT, Q_DLV_ATTEMPT, "IIiz", id,
	    store_now(), lease, channel);
	/* A constraint here is the channel's CHECK: a bad name. */
	if (rv == STORE_CONFLICT && s->constraint)
		return store_fail(s, "delivery channel \"%s\"", channel);
	return rv;
}

/*
 * The outcome of an attempt, a delivery's (DLV_RESULT) or an MT's
 * (MT_RESULT). Receipts may have beaten it: once it is in, one sent as
 * several parts whose parts were all delivered is delivered.
 */
int
store_result(struct store *s, enum store_q q, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	int64_t	now = store_now();
	int	rv;

	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_change(s, STORE_NOTFOUND, q, "IsISSI", id, state,
	    next_try, smsc_id, reason, now)) == 0)
		rv = store_run(s, q == Q_MT_RESULT ? Q_MT_SETTLE : Q_DLV_SETTLE,
		    "IIi", id, now, 0);
	if (rv != 0 || (rv = store_commit(s)) != 0) {
		store_rollback(s);
		return rv == STORE_CONFLICT ? -1 : rv;
	}
	return 0;
}

int
store_delivery_result(struct store *s, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	return store_result(s, Q_DLV_RESULT, id, state, next_try, smsc_id,
	    reason);
}

int
store_delivery_expire(struct store *s)
{
	return store_count(s, Q_DLV_EXPIRE, "I", store_now());
}

int64_t
store_due_next(struct store *s)
{
	int64_t	t = 0;

	return store_row(s, Q_DUE_NEXT, store_row_int64, &t, "") == 0 ? t :
	    -1;
}
