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
 * The store's carrier side (livemail-gateway(8)): MOs with their
 * duplicate keys, the MTs queued to send, the SMSC ids of the SMS parts
 * that receipts come back for, the receipts, and the STOP block list.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "store.h"
#include "store_int.h"

/* MOs. */

static void
store_row_mo(struct store_cur *st, void *p)
{
	struct store_mo	*mo = p;

	memset(mo, 0, sizeof(*mo));
	store_cols(st, "IssssssI", &mo->id, STORE_STR(mo->dup_key),
	    STORE_STR(mo->source), STORE_STR(mo->dest), STORE_STR(mo->via),
	    STORE_STR(mo->text), STORE_STR(mo->state), &mo->received);
}

int
store_mo_add(struct store *s, struct store_mo *mo, int window)
{
	int64_t	now = store_now();
	int	rv;

	/* The look-up and the insert under one write lock: no twins. */
	if (store_begin(s) == -1)
		return -1;
	rv = store_row(s, Q_MO_FIND, store_row_int64, &mo->id, "sI",
	    mo->dup_key, now - window);
	if (rv == 0) {
		store_rollback(s);
		return STORE_CONFLICT;
	}
	if (rv == STORE_NOTFOUND && (rv = store_run(s, Q_MO_ADD, "sssssI",
	    mo->dup_key, mo->source, mo->dest, mo->via, mo->text, now)) == 0) {
		mo->id = store_last_id(s);
		mo->received = now;
		snprintf(mo->state, sizeof(mo->state), "new");
		rv = store_commit(s);
	}
	if (rv != 0)
		store_rollback(s);
	return rv == STORE_CONFLICT ? -1 : rv;
}

int
store_mo_done(struct store *s, int64_t id)
{
	return store_run(s, Q_MO_DONE, "I", id);
}

int
store_mo_count(struct store *s, const char *source, int64_t since)
{
	return store_int(s, Q_MO_COUNT, "sI", source, since);
}

int
store_mo_pending(struct store *s, int limit,
    int (*cb)(void *, const struct store_mo *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_MO_PENDING, "i", limit);

	STORE_LIST(s, Q_MO_PENDING, st, struct store_mo, store_row_mo, cb,
	    arg);
}

/* MTs. */

static void
store_row_mt(struct store_cur *st, void *p)
{
	struct store_mt	*mt = p;

	memset(mt, 0, sizeof(*mt));
	store_cols(st, "IssssIsiIssI", &mt->id, STORE_STR(mt->kind),
	    STORE_STR(mt->source), STORE_STR(mt->dest), STORE_STR(mt->text),
	    &mt->mo, STORE_STR(mt->state), &mt->attempts, &mt->next_try,
	    STORE_STR(mt->smsc_id), STORE_STR(mt->reason), &mt->created);
}

int
store_mt_add(struct store *s, struct store_mt *mt)
{
	int64_t	now = store_now();
	int	rv;

	rv = store_run(s, Q_MT_ADD, "ssssII", mt->kind, mt->source, mt->dest,
	    mt->text, mt->mo, now);
	if (rv == STORE_CONFLICT)
		store_err(s, "MT refused: kind \"%s\" or its MO is unknown",
		    mt->kind);
	if (rv != 0)
		return rv;
	mt->id = store_last_id(s);
	mt->created = now;
	snprintf(mt->state, sizeof(mt->state), "waiting");
	return 0;
}

int
store_mt_get(struct store *s, int64_t id, struct store_mt *mt)
{
	return store_row(s, Q_MT_GET, store_row_mt, mt, "I", id);
}

int
store_mt_due(struct store *s, int64_t now, int limit,
    int (*cb)(void *, const struct store_mt *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_MT_DUE, "Ii", now, limit);

	STORE_LIST(s, Q_MT_DUE, st, struct store_mt, store_row_mt, cb, arg);
}

int
store_mt_attempt(struct store *s, int64_t id, int lease)
{
	return store_change(s, STORE_CONFLICT, Q_MT_ATTEMPT, "IIi", id,
	    store_now(), lease);
}

int
store_mt_result(struct store *s, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	return store_result(s, Q_MT_RESULT, id, state, next_try, smsc_id,
	    reason);
}

/* Parts and receipts. */

int
store_part_add(struct store *s, const char *smsc_id, int64_t delivery,
    int64_t mt)
{
	return store_run(s, Q_PART_ADD, "sII", smsc_id, delivery, mt);
}

int
store_attempt_via(struct store *s, int64_t delivery, int64_t mt,
    const char *via)
{
	return store_run(s, delivery ? Q_DLV_VIA : Q_MT_VIA, "Is",
	    delivery ? delivery : mt, via);
}

/*
 * Whom a receipt from via is for (o->a a delivery, o->b an MT, one of
 * them 0): the one given, else the one whose part has smsc_id; and only
 * when it went out by via (a part proves it was sent, our own id needs
 * an attempt that is not waiting again). Else none. 0, or -1.
 */
static int
store_receipt_owner(struct store *s, const char *via, const char *smsc_id,
    struct store_pair *o)
{
	int64_t	one;
	int	rv, by_part = 0;

	if (o->a == 0 && o->b == 0 && smsc_id != NULL &&
	    *smsc_id != '\0') {
		if ((rv = store_row(s, Q_PART_FIND, store_row_pair, o, "s",
		    smsc_id)) == -1)
			return -1;
		by_part = 1;
	}
	if (o->a != 0 && (rv = store_row(s, Q_DLV_SENT_BY, store_row_int64,
	    &one, "ISi", o->a, via, by_part)) != 0) {
		if (rv == -1)
			return -1;
		o->a = 0;
	}
	if (o->b != 0 && (rv = store_row(s, Q_MT_SENT_BY, store_row_int64,
	    &one, "ISi", o->b, via, by_part)) != 0) {
		if (rv == -1)
			return -1;
		o->b = 0;
	}
	return 0;
}

int
store_receipt_add(struct store *s, const char *via, const char *smsc_id,
    int64_t delivery, int64_t mt, const char *status, int final,
    int delivered, const char *text)
{
	struct store_pair	o = { delivery, mt };
	int64_t			now = store_now(), id;
	int			rv, dlv;

	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_receipt_owner(s, via, smsc_id, &o)) != 0)
		goto fail;
	dlv = o.a != 0;
	id = dlv ? o.a : o.b;
	if (id == 0) {
		/* Not ours, or not from where it went: nothing is kept. */
		store_rollback(s);
		return STORE_NOTFOUND;
	}
	delivered = final && delivered;
	if ((rv = store_run(s, Q_RCPT_ADD, "IISSiSIi", o.a, o.b, smsc_id,
	    status, final != 0, text, now, delivered)) != 0)
		goto fail;
	if (final && !delivered)
		rv = store_run(s, dlv ? Q_DLV_RECEIPT : Q_MT_RECEIPT, "ISI", id,
		    status, now);
	else if (delivered)
		rv = store_run(s, dlv ? Q_DLV_SETTLE : Q_MT_SETTLE, "IIi", id,
		    now, 1);
	if (rv != 0 || (rv = store_commit(s)) != 0)
		goto fail;
	return 0;
fail:
	store_rollback(s);
	return rv == STORE_CONFLICT ? -1 : rv;
}

/* The block list. */

int
store_block_set(struct store *s, const char *msisdn, int blocked,
    const char *via)
{
	if (!blocked)
		return store_run(s, Q_BLOCK_CLEAR, "s", msisdn);
	return store_run(s, Q_BLOCK_SET, "sSI", msisdn, via, store_now());
}

int
store_block_get(struct store *s, const char *msisdn)
{
	int64_t	one;
	int	rv;

	rv = store_row(s, Q_BLOCK_GET, store_row_int64, &one, "s", msisdn);
	return rv == -1 ? -1 : rv == 0;
}
