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
store_row_delivery(sqlite3_stmt *st, void *p)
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
	sqlite3_stmt	*st = store_bind(s, Q_DLV_LIST, "I", message);

	STORE_LIST(s, Q_DLV_LIST, st, struct store_delivery,
	    store_row_delivery, cb, arg);
}

int
store_delivery_due(struct store *s, int64_t now, int limit,
    int (*cb)(void *, const struct store_delivery *), void *arg)
{
	sqlite3_stmt	*st = store_bind(s, Q_DLV_DUE, "Ii", now, limit);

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
	if (rv == STORE_CONFLICT && sqlite3_errcode(s->db) == SQLITE_CONSTRAINT)
		return store_fail(s, "delivery channel \"%s\"", channel);
	return rv;
}

/*
 * The outcome of an attempt, a delivery's (DLV_RESULT) or an MT's
 * (MT_RESULT).
 */
int
store_result(struct store *s, enum store_q q, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	int	rv;

	rv = store_change(s, STORE_NOTFOUND, q, "IsISSI", id, state, next_try,
	    smsc_id, reason, store_now());
	return rv == STORE_CONFLICT ? STORE_NOTFOUND : rv;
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
