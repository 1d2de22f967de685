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
 * core/store/store.c: the carrier tables of migration 6 (MOs and their
 * duplicate keys, the MT and delivery queues, parts and receipts, the
 * block list) and store_tx_*(), against a real SQLite file.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

#define IDS_MAX	64

/* The ids a due or pending list handed to its callback, in order. */
struct ids {
	int64_t	id[IDS_MAX];
	int	n;
};

static int
ids_add(void *arg, int64_t id)
{
	struct ids	*l = arg;

	if (l->n < IDS_MAX)
		l->id[l->n++] = id;
	return 0;
}

static int
ids_mo(void *arg, const struct store_mo *mo)
{
	return ids_add(arg, mo->id);
}

static int
ids_mt(void *arg, const struct store_mt *mt)
{
	return ids_add(arg, mt->id);
}

static int
ids_dlv(void *arg, const struct store_delivery *d)
{
	return ids_add(arg, d->id);
}

static int
ids_has(const struct ids *l, int64_t id)
{
	int	i;

	for (i = 0; i < l->n; i++)
		if (l->id[i] == id)
			return 1;
	return 0;
}

/* The lists ids_due() reads. */
enum ids_list {
	IDS_MO,		/* store_mo_pending() */
	IDS_MT,		/* store_mt_due() */
	IDS_DLV		/* store_delivery_due() */
};

/* Whether id is on the list at now: 1 or 0, -1 when it cannot be read. */
static int
ids_due(struct store *s, enum ids_list which, int64_t now, int64_t id)
{
	struct ids	l = { .n = 0 };
	int		rv;

	if (which == IDS_MO)
		rv = store_mo_pending(s, IDS_MAX, ids_mo, &l);
	else if (which == IDS_MT)
		rv = store_mt_due(s, now, IDS_MAX, ids_mt, &l);
	else
		rv = store_delivery_due(s, now, IDS_MAX, ids_dlv, &l);
	return rv != 0 ? -1 : ids_has(&l, id);
}

/* One integer from a second, raw handle (what is really stored). */
static int64_t
sql_int(struct testraw *db, const char *sql)
{
	return testraw_int(db, sql);
}

static int
sql_exec(struct testraw *db, const char *sql)
{
	return testraw_exec(db, sql);
}

static int
mo_add(struct store *s, struct store_mo *mo, const char *key,
    const char *source, const char *text, int window)
{
	memset(mo, 0, sizeof(*mo));
	snprintf(mo->dup_key, sizeof(mo->dup_key), "%s", key);
	snprintf(mo->source, sizeof(mo->source), "%s", source);
	snprintf(mo->dest, sizeof(mo->dest), "4411");
	snprintf(mo->via, sizeof(mo->via), "smpp");
	snprintf(mo->text, sizeof(mo->text), "%s", text);
	return store_mo_add(s, mo, window);
}

static int
mt_add(struct store *s, struct store_mt *mt, const char *kind,
    const char *text, int64_t mo)
{
	memset(mt, 0, sizeof(*mt));
	snprintf(mt->kind, sizeof(mt->kind), "%s", kind);
	snprintf(mt->dest, sizeof(mt->dest), "+385915550001");
	snprintf(mt->text, sizeof(mt->text), "%s", text);
	mt->mo = mo;
	return store_mt_add(s, mt);
}

/* A message with up to two deliveries; their ids in dlv[]. */
static int
submit(struct store *s, struct store_message *m, int64_t user, int64_t ch,
    const char *c1, const char *c2, int64_t dlv[2])
{
	struct store_delivery	d[2];
	struct ids		l = { .n = 0 };
	size_t			nd = 0;
	int			rv;

	teststore_message(m, user, ch, "+385915550002", "hello there");
	memset(d, 0, sizeof(d));
	if (c1 != NULL) {
		teststore_delivery(&d[nd++], c1, "+385915550002");
	}
	if (c2 != NULL) {
		teststore_delivery(&d[nd++], c2, "a@example.org");
	}
	if ((rv = store_message_submit(s, m, d, nd)) != 0)
		return rv;
	if (dlv != NULL) {
		dlv[0] = dlv[1] = 0;
		if (store_delivery_list(s, m->id, ids_dlv, &l) != 0)
			return -1;
		if (l.n > 0)
			dlv[0] = l.id[0];
		if (l.n > 1)
			dlv[1] = l.id[1];
	}
	return 0;
}

static void
t_mo(struct store *s, struct testraw *db)
{
	struct store_mo	a, b, c, e, f, z, z2;
	struct ids	l = { .n = 0 };
	int64_t		now = (int64_t)time(NULL);
	int		rv;

	tap_ok(mo_add(s, &a, "k1", "+385911000001", "LIST", 60) == 0 &&
	    a.id > 0 && strcmp(a.state, "new") == 0 && a.received >= now,
	    "mo: first MO recorded as new");
	rv = mo_add(s, &b, "k1", "+385911000001", "LIST", 60);
	tap_ok(rv == STORE_CONFLICT && b.id == a.id,
	    "mo: same key within the window is a duplicate of the first");
	if (rv != STORE_CONFLICT || b.id != a.id)
		tap_diag("rv %d id %lld, want %d id %lld", rv,
		    (long long)b.id, STORE_CONFLICT, (long long)a.id);
	tap_ok(mo_add(s, &c, "k2", "+385911000002", "HELP", 60) == 0 &&
	    c.id != a.id, "mo: a different key is a different MO");
	tap_ok(sql_int(db, "SELECT count(*) FROM mo") == 2,
	    "mo: the duplicate wrote no row");

	/* Age the first beyond the window: the SMSC's resend is new. */
	sql_exec(db, "UPDATE mo SET received = received - 120"
	    " WHERE dup_key = 'k1'");
	tap_ok(mo_add(s, &e, "k1", "+385911000001", "LIST", 60) == 0 &&
	    e.id != a.id, "mo: same key after the window is a new MO");
	rv = mo_add(s, &f, "k1", "+385911000001", "LIST", 60);
	tap_ok(rv == STORE_CONFLICT && f.id == e.id,
	    "mo: its duplicate points at the one within the window");

	tap_ok(store_mo_count(s, "+385911000001", 0) == 2,
	    "mo: count per source");
	tap_ok(store_mo_count(s, "+385911000001", now - 60) == 1,
	    "mo: count since (the aged one is left out)");
	tap_ok(store_mo_count(s, "+385911000002", 0) == 1,
	    "mo: count of another source");
	tap_ok(store_mo_count(s, "+385911000001", now + 3600) == 0,
	    "mo: none since the future");
	tap_ok(store_mo_count(s, "+385919999999", 0) == 0,
	    "mo: none from an unknown source");

	tap_ok(store_mo_pending(s, 10, ids_mo, &l) == 0 && l.n == 3 &&
	    l.id[0] == a.id && l.id[1] == c.id && l.id[2] == e.id,
	    "mo: pending lists the new ones, oldest first");
	l.n = 0;
	tap_ok(store_mo_pending(s, 1, ids_mo, &l) == 0 && l.n == 1 &&
	    l.id[0] == a.id, "mo: pending honours its limit");
	tap_ok(store_mo_done(s, a.id) == 0 &&
	    ids_due(s, IDS_MO, 0, a.id) == 0 &&
	    ids_due(s, IDS_MO, 0, c.id) == 1,
	    "mo: done leaves the pending list");
	store_mo_done(s, c.id);
	store_mo_done(s, e.id);
	l.n = 0;
	tap_ok(store_mo_pending(s, 10, ids_mo, &l) == 0 && l.n == 0,
	    "mo: nothing pending once all are answered");

	/*
	 * Window 0: no duplicate detection (the brief's reading of "within
	 * window seconds"); a resend in the same second is then a new MO.
	 */
	mo_add(s, &z, "kz", "+385911000003", "LIST", 60);
	rv = mo_add(s, &z2, "kz", "+385911000003", "LIST", 0);
	tap_ok(rv == 0 && z2.id != z.id, "mo: window 0 detects no duplicate");
	if (rv != 0)
		tap_diag("BUG? store_mo_add(window 0) returned %d (id %lld = "
		    "the first %lld): Q_MO_FIND uses received >= now - window,"
		    " so window 0 still matches an MO of the same second",
		    rv, (long long)z2.id, (long long)z.id);
	store_mo_done(s, z.id);
	if (rv == 0)
		store_mo_done(s, z2.id);
}

/* Marks inside a transaction: a batch of MOs, each all or nothing. */
static void
t_mark(struct store *s)
{
	struct store_mo	a, b, dup;
	struct store_mt	got;

	tap_ok(store_tx_mark(s) == -1, "mark: none outside a transaction");
	tap_ok(store_tx_begin(s) == 0 && store_tx_mark(s) == 0 &&
	    mo_add(s, &a, "mark-a", "+385912300001", "HELP", 60) == 0 &&
	    store_tx_unmark(s, 1) == 0, "mark: the first MO kept");
	tap_ok(store_tx_mark(s) == 0 && mo_add(s, &b, "mark-b",
	    "+385912300002", "HELP", 60) == 0 && mt_add(s, &got, "reply",
	    "undone", b.id) == 0 && store_tx_unmark(s, 0) == 0,
	    "mark: the second MO and its reply undone");
	tap_ok(store_tx_mark(s) == 0 && mo_add(s, &dup, "mark-a",
	    "+385912300001", "HELP", 60) == STORE_CONFLICT && dup.id == a.id &&
	    store_tx_unmark(s, 0) == 0,
	    "mark: a copy of the first is seen inside the same transaction");
	tap_ok(store_tx_commit(s) == 0, "mark: one commit for the batch");
	tap_ok(store_mo_count(s, "+385912300001", 0) == 1 &&
	    store_mo_count(s, "+385912300002", 0) == 0 &&
	    store_mt_get(s, got.id, &got) == STORE_NOTFOUND,
	    "mark: after the commit the kept one is there, the undone not");
}

static void
t_tx(struct store *s, struct store *s2, struct testraw *db, int64_t user,
    int64_t ch)
{
	struct store_message	m, m2, got;
	struct store_mo		mo, mo2, mo3;
	struct store_mt		mt, mt2, gotmt;
	struct ids		l = { .n = 0 };
	int64_t			nmsg, njob;
	int			rv;

	tap_ok(store_tx_begin(s) == 0, "tx: begin");
	tap_ok(store_tx_begin(s) == -1 && store_errmsg(s)[0] != '\0',
	    "tx: a nested begin is refused");
	tap_ok(mo_add(s, &mo, "tx1", "+385912000001", "SEND ana +38591 hi",
	    60) == 0, "tx: MO inside");
	tap_ok(submit(s, &m, user, ch, "sms", NULL, NULL) == 0, "tx: message "
	    "submitted inside");
	tap_ok(mt_add(s, &mt, "reply", "queued", mo.id) == 0, "tx: MT inside");
	tap_ok(store_mo_done(s, mo.id) == 0, "tx: MO done inside");
	tap_ok(store_message_get_id(s2, m.id, &got) == STORE_NOTFOUND &&
	    store_mt_get(s2, mt.id, &gotmt) == STORE_NOTFOUND &&
	    store_mo_count(s2, "+385912000001", 0) == 0,
	    "tx: nothing visible to another handle before commit");
	tap_ok(store_tx_commit(s) == 0, "tx: commit");
	tap_ok(store_message_get_id(s2, m.id, &got) == 0 &&
	    strcmp(got.token, m.token) == 0, "tx: the message is visible "
	    "after commit");
	tap_ok(store_delivery_list(s2, m.id, ids_dlv, &l) == 0 && l.n == 1,
	    "tx: its delivery too");
	tap_ok(store_mt_get(s2, mt.id, &gotmt) == 0 && gotmt.mo == mo.id &&
	    strcmp(gotmt.state, "waiting") == 0, "tx: the MT too, with its MO");
	tap_ok(store_mo_count(s2, "+385912000001", 0) == 1 &&
	    ids_due(s2, IDS_MO, 0, mo.id) == 0, "tx: the MO too, and done");

	/* Rollback: none of it, in either handle. */
	tap_ok(store_tx_begin(s) == 0, "tx: begin again after commit");
	mo_add(s, &mo2, "tx2", "+385912000002", "LIST", 60);
	rv = submit(s, &m2, user, ch, "sms", "email", NULL);
	mt_add(s, &mt2, "reply", "list", mo2.id);
	store_mo_done(s, mo2.id);
	tap_ok(rv == 0 && mo2.id > 0 && mt2.id > 0, "tx: MO, message and MT "
	    "written inside");
	store_tx_rollback(s);
	tap_ok(store_message_get_id(s2, m2.id, &got) == STORE_NOTFOUND &&
	    store_message_get(s2, m2.token, &got) == STORE_NOTFOUND,
	    "tx: rolled back message invisible to another handle");
	tap_ok(store_mt_get(s2, mt2.id, &gotmt) == STORE_NOTFOUND &&
	    store_mo_count(s2, "+385912000002", 0) == 0,
	    "tx: rolled back MT and MO invisible to another handle");
	tap_ok(store_message_get_id(s, m2.id, &got) == STORE_NOTFOUND &&
	    store_mt_get(s, mt2.id, &gotmt) == STORE_NOTFOUND &&
	    store_mo_count(s, "+385912000002", 0) == 0,
	    "tx: and to the handle that rolled back");
	tap_ok(sql_int(db, "SELECT count(*) FROM delivery WHERE address ="
	    " 'a@example.org'") == 0, "tx: no delivery of it on disk");

	/* Back in autocommit: each call durable on its own again. */
	tap_ok(mo_add(s, &mo3, "tx3", "+385912000003", "HELP", 60) == 0 &&
	    store_mo_count(s2, "+385912000003", 0) == 1,
	    "tx: after rollback calls commit by themselves again");
	store_mo_done(s, mo3.id);

	/* store_message_submit(): "nothing of it is visible if it fails". */
	nmsg = sql_int(db, "SELECT count(*) FROM message");
	njob = sql_int(db, "SELECT count(*) FROM job");
	store_tx_begin(s);
	rv = submit(s, &m2, user, ch, "sms", "fax", NULL);
	tap_ok(rv == STORE_CONFLICT, "tx: a bad channel fails the submit "
	    "inside (%d)", rv);
	tap_ok(store_tx_commit(s) == 0, "tx: the caller commits the rest");
	tap_ok(sql_int(db, "SELECT count(*) FROM message") == nmsg &&
	    sql_int(db, "SELECT count(*) FROM job") == njob,
	    "tx: a failed submit inside a transaction leaves nothing");
	if (sql_int(db, "SELECT count(*) FROM message") != nmsg)
		tap_diag("BUG: messages %lld -> %lld, jobs %lld -> %lld: "
		    "store_rollback() is a no-op inside store_tx_begin(), so "
		    "the message and job rows written before the failing "
		    "delivery insert stay in the caller's transaction (an "
		    "orphan message the renderer will pick up)",
		    (long long)nmsg,
		    (long long)sql_int(db, "SELECT count(*) FROM message"),
		    (long long)njob,
		    (long long)sql_int(db, "SELECT count(*) FROM job"));
}

static void
t_mt(struct store *s)
{
	struct store_mt	mt, mt2, otp, otp2, otp3, bad, got;
	int64_t		now;

	tap_ok(mt_add(s, &mt, "reply", "usage: LIST | SEND", 0) == 0 &&
	    mt.id > 0 && strcmp(mt.state, "waiting") == 0,
	    "mt: add queues a waiting MT");
	now = (int64_t)time(NULL);
	tap_ok(ids_due(s, IDS_MT, now, mt.id) == 1, "mt: due at once");
	tap_ok(store_due_next(s) >= 1 && store_due_next(s) <= now,
	    "mt: the next due time says now (%lld)",
	    (long long)store_due_next(s));
	tap_ok(store_mt_attempt(s, mt.id, 60) == 0, "mt: attempt");
	tap_ok(store_mt_get(s, mt.id, &got) == 0 &&
	    strcmp(got.state, "sending") == 0 && got.attempts == 1,
	    "mt: attempt -> sending, one attempt");
	now = (int64_t)time(NULL);
	tap_ok(ids_due(s, IDS_MT, now, mt.id) == 0, "mt: not due while leased");
	tap_ok(store_mt_attempt(s, mt.id, 60) == STORE_CONFLICT,
	    "mt: a second attempt while leased conflicts");
	tap_ok(ids_due(s, IDS_MT, now + 61, mt.id) == 1,
	    "mt: due again when the lease ran out");

	/* Lease 0: the sender died mid-attempt; another picks it up. */
	mt_add(s, &mt2, "notice", "your message is ready", 0);
	tap_ok(store_mt_attempt(s, mt2.id, 0) == 0 &&
	    ids_due(s, IDS_MT, (int64_t)time(NULL), mt2.id) == 1,
	    "mt: a lapsed lease makes it due again");
	tap_ok(store_mt_attempt(s, mt2.id, 60) == 0 &&
	    store_mt_get(s, mt2.id, &got) == 0 && got.attempts == 2,
	    "mt: the crashed sender's work is taken over (attempt 2)");
	now = (int64_t)time(NULL);
	tap_ok(store_mt_result(s, mt2.id, "waiting", now + 100, NULL,
	    "throttled") == 0 && store_mt_get(s, mt2.id, &got) == 0 &&
	    strcmp(got.state, "waiting") == 0 && got.next_try == now + 100 &&
	    strcmp(got.reason, "throttled") == 0, "mt: result waiting");
	tap_ok(ids_due(s, IDS_MT, now, mt2.id) == 0 &&
	    ids_due(s, IDS_MT, now + 99, mt2.id) == 0,
	    "mt: not due before its next try");
	tap_ok(ids_due(s, IDS_MT, now + 100, mt2.id) == 1,
	    "mt: due when now reaches its next try");
	tap_ok(store_mt_result(s, mt2.id, "sent", 0, "smsc-7", NULL) == 0 &&
	    store_mt_get(s, mt2.id, &got) == 0 &&
	    strcmp(got.state, "sent") == 0 &&
	    strcmp(got.smsc_id, "smsc-7") == 0 &&
	    strcmp(got.text, "your message is ready") == 0,
	    "mt: result sent keeps the SMSC id (and a notice's text)");
	tap_ok(ids_due(s, IDS_MT, now + 1000000, mt2.id) == 0,
	    "mt: a sent MT is never due");
	tap_ok(store_mt_result(s, 987654, "sent", 0, "", "") ==
	    STORE_NOTFOUND, "mt: result of an unknown MT");
	tap_ok(store_mt_get(s, 987654, &got) == STORE_NOTFOUND,
	    "mt: get of an unknown MT");
	tap_ok(mt_add(s, &bad, "spam", "x", 0) == STORE_CONFLICT,
	    "mt: an unknown kind is refused");
	tap_ok(mt_add(s, &bad, "reply", "x", 987654) == STORE_CONFLICT,
	    "mt: a reply to an unknown MO is refused");

	/* One-time codes: the code lives only as long as it may go out. */
	mt_add(s, &otp, "otp", "LiveMail code 424242", 0);
	store_mt_attempt(s, otp.id, 60);
	tap_ok(store_mt_result(s, otp.id, "waiting", 0, NULL, "busy") == 0 &&
	    store_mt_get(s, otp.id, &got) == 0 &&
	    strcmp(got.text, "LiveMail code 424242") == 0,
	    "mt: an OTP's text is kept while waiting");
	tap_ok(store_mt_attempt(s, otp.id, 60) == 0 &&
	    store_mt_result(s, otp.id, "sent", 0, "smsc-8", NULL) == 0 &&
	    store_mt_get(s, otp.id, &got) == 0 && got.text[0] == '\0' &&
	    strcmp(got.state, "sent") == 0, "mt: an OTP's text is cleared "
	    "once sent");
	mt_add(s, &otp2, "otp", "LiveMail code 515151", 0);
	store_mt_attempt(s, otp2.id, 60);
	tap_ok(store_mt_result(s, otp2.id, "failed", 0, NULL, "rejected") ==
	    0 && store_mt_get(s, otp2.id, &got) == 0 && got.text[0] == '\0' &&
	    strcmp(got.state, "failed") == 0, "mt: an OTP's text is cleared "
	    "once failed");
	/* Kannel's dlr-url can fail it before we record the result. */
	mt_add(s, &otp3, "otp", "LiveMail code 636363", 0);
	store_mt_attempt(s, otp3.id, 60);
	store_attempt_via(s, 0, otp3.id, "kannel");
	tap_ok(store_receipt_add(s, "kannel", "", 0, otp3.id, "16", 1, 0,
	    "") == 0 &&
	    store_mt_get(s, otp3.id, &got) == 0 &&
	    strcmp(got.state, "failed") == 0, "mt: a failed receipt fails "
	    "an OTP being sent");
	tap_ok(got.text[0] == '\0', "mt: an OTP failed by receipt forgets "
	    "its code");
	if (got.text[0] != '\0')
		tap_diag("BUG: OTP %lld failed by store_receipt_add() still "
		    "holds \"%s\": only Q_MT_RESULT clears an OTP's text, "
		    "Q_MT_RECEIPT does not", (long long)otp3.id, got.text);
}

static void
t_delivery(struct store *s, int64_t user, int64_t ch, int64_t *sent_dlv)
{
	struct store_message	m, m2, m3;
	struct store_delivery	d;
	int64_t			dl[2], dl2[2], dl3[2], now;

	tap_ok(submit(s, &m, user, ch, "sms", "email", dl) == 0 &&
	    dl[0] > 0 && dl[1] > 0, "dlv: a message with two deliveries");
	now = (int64_t)time(NULL);
	tap_ok(ids_due(s, IDS_DLV, now + 1000, dl[0]) == 0 &&
	    ids_due(s, IDS_DLV, now + 1000, dl[1]) == 0,
	    "dlv: not due while the message is queued");
	store_message_progress(s, m.id, STORE_MSG_RENDERING, 50, NULL);
	tap_ok(ids_due(s, IDS_DLV, now + 1000, dl[0]) == 0,
	    "dlv: not due while it renders");
	tap_ok(store_message_progress(s, m.id, STORE_MSG_READY, 100, NULL) ==
	    0 && ids_due(s, IDS_DLV, now, dl[0]) == 1 &&
	    ids_due(s, IDS_DLV, now, dl[1]) == 1,
	    "dlv: due once the message is ready");

	tap_ok(store_delivery_attempt(s, dl[0], "wappush", 60) == 0 &&
	    store_delivery_get(s, dl[0], &d) == 0 &&
	    strcmp(d.channel, "wappush") == 0 &&
	    strcmp(d.state, "sending") == 0 && d.attempts == 1,
	    "dlv: attempt records the channel chosen for the device");
	tap_ok(store_delivery_attempt(s, dl[0], NULL, 60) == STORE_CONFLICT,
	    "dlv: a second attempt while leased conflicts");
	tap_ok(ids_due(s, IDS_DLV, (int64_t)time(NULL), dl[0]) == 0 &&
	    ids_due(s, IDS_DLV, (int64_t)time(NULL) + 61, dl[0]) == 1,
	    "dlv: due again only when the lease ran out");
	tap_ok(store_delivery_attempt(s, dl[1], "fax", 60) == -1 &&
	    store_errmsg(s)[0] != '\0', "dlv: a bad channel is an error");
	tap_diag("bad channel: %s", store_errmsg(s));
	tap_ok(store_delivery_get(s, dl[1], &d) == 0 &&
	    strcmp(d.channel, "email") == 0 &&
	    strcmp(d.state, "waiting") == 0 && d.attempts == 0,
	    "dlv: ... and changes nothing");
	tap_ok(store_delivery_attempt(s, dl[1], NULL, 0) == 0 &&
	    store_delivery_get(s, dl[1], &d) == 0 &&
	    strcmp(d.channel, "email") == 0 && d.attempts == 1 &&
	    ids_due(s, IDS_DLV, (int64_t)time(NULL), dl[1]) == 1,
	    "dlv: no channel keeps it; a lapsed lease is due again");
	now = (int64_t)time(NULL);
	tap_ok(store_delivery_result(s, dl[1], "waiting", now + 300, NULL,
	    "relay down") == 0 && ids_due(s, IDS_DLV, now, dl[1]) == 0 &&
	    ids_due(s, IDS_DLV, now + 300, dl[1]) == 1 &&
	    store_delivery_get(s, dl[1], &d) == 0 &&
	    strcmp(d.reason, "relay down") == 0 && d.next_try == now + 300,
	    "dlv: result waiting defers it to its next try");
	tap_ok(store_delivery_result(s, dl[0], "sent", 0, "smsc-d1", NULL) ==
	    0 && store_delivery_get(s, dl[0], &d) == 0 &&
	    strcmp(d.state, "sent") == 0 && strcmp(d.smsc_id, "smsc-d1") == 0
	    && ids_due(s, IDS_DLV, now + 1000000, dl[0]) == 0,
	    "dlv: result sent, never due again");
	tap_ok(store_delivery_result(s, 987654, "sent", 0, NULL, NULL) ==
	    STORE_NOTFOUND && store_delivery_get(s, 987654, &d) ==
	    STORE_NOTFOUND, "dlv: an unknown delivery");
	*sent_dlv = dl[0];

	/* A message that failed to render: its deliveries fail with it. */
	submit(s, &m2, user, ch, "sms", "mms", dl2);
	submit(s, &m3, user, ch, "link", NULL, dl3);
	store_message_progress(s, m2.id, STORE_MSG_FAILED, 0,
	    "espeak-ng crashed");
	tap_ok(ids_due(s, IDS_DLV, now + 1000, dl2[0]) == 0,
	    "dlv: a failed message's delivery is not due");
	tap_ok(store_delivery_expire(s) == 2, "dlv: expire fails the two "
	    "deliveries of the failed message");
	tap_ok(store_delivery_get(s, dl2[0], &d) == 0 &&
	    strcmp(d.state, "failed") == 0 &&
	    strstr(d.reason, "espeak-ng crashed") != NULL,
	    "dlv: with the message's reason");
	tap_diag("expired: %s", d.reason);
	tap_ok(store_delivery_get(s, dl2[1], &d) == 0 &&
	    strcmp(d.state, "failed") == 0, "dlv: both of them");
	tap_ok(store_delivery_get(s, dl3[0], &d) == 0 &&
	    strcmp(d.state, "waiting") == 0 &&
	    store_delivery_get(s, dl[1], &d) == 0 &&
	    strcmp(d.state, "waiting") == 0,
	    "dlv: those of queued and ready messages are left alone");
	tap_ok(store_delivery_expire(s) == 0, "dlv: expire again: none");
	store_message_progress(s, m3.id, STORE_MSG_READY, 100, NULL);
	tap_ok(ids_due(s, IDS_DLV, now + 1000, dl3[0]) == 0 &&
	    store_delivery_get(s, dl3[0], &d) == 0 &&
	    strcmp(d.state, "sent") == 0,
	    "dlv: a link is never due: nothing to send; sent once ready");
}

/* Nothing of the row or the receipts changed since before. */
static int
unchanged(struct testraw *db, int64_t dlv, const char *state, int64_t nrcpt)
{
	char	q[128];

	snprintf(q, sizeof(q), "SELECT count(*) FROM delivery WHERE id ="
	    " %lld AND state = '%s'", (long long)dlv, state);
	return sql_int(db, q) == 1 && sql_int(db, "SELECT count(*) FROM"
	    " receipt") == nrcpt;
}

/*
 * Receipts for what never went, or went by another link, are stored
 * nowhere and change nothing (livemail-gateway(8), RECEIPTS).
 */
static void
t_receipt_forged(struct store *s, struct testraw *db, int64_t user, int64_t ch)
{
	struct store_message	m;
	int64_t			dl[2], n = sql_int(db, "SELECT count(*) FROM"
				    " receipt");

	submit(s, &m, user, ch, "sms", "email", dl);
	store_message_progress(s, m.id, STORE_MSG_READY, 100, NULL);
	tap_ok(store_receipt_add(s, "kannel", NULL, dl[0], 0, "1", 1, 1,
	    "") == STORE_NOTFOUND && unchanged(db, dl[0], "waiting", n),
	    "rcpt: a delivery never attempted is not delivered by a DLR");
	store_delivery_attempt(s, dl[1], NULL, 60);
	store_attempt_via(s, dl[1], 0, "smtp");
	tap_ok(store_receipt_add(s, "kannel", NULL, dl[1], 0, "2", 1, 0,
	    "") == STORE_NOTFOUND && unchanged(db, dl[1], "sending", n),
	    "rcpt: an e-mail delivery is not failed by an SMS DLR");
	store_delivery_attempt(s, dl[0], NULL, 60);
	store_attempt_via(s, dl[0], 0, "kannel");
	store_delivery_result(s, dl[0], "waiting", 0, "", "Kannel: 503");
	tap_ok(store_receipt_add(s, "kannel", NULL, dl[0], 0, "1", 1, 1,
	    "") == STORE_NOTFOUND && unchanged(db, dl[0], "waiting", n),
	    "rcpt: a delivery waiting again after its attempt failed is not "
	    "delivered by our id");
	tap_ok(store_receipt_add(s, "smpp", NULL, dl[0], 0, "1", 1, 1, "") ==
	    STORE_NOTFOUND && unchanged(db, dl[0], "waiting", n),
	    "rcpt: nor by another SMSC's");
	store_part_add(s, "MMSC-7", dl[1], 0);
	tap_ok(store_receipt_add(s, "mm7", "MMSC-7", 0, 0, "Retrieved", 1, 1,
	    "") == STORE_NOTFOUND && store_receipt_add(s, "smpp", "MMSC-7", 0,
	    0, "DELIVRD", 1, 1, "") == STORE_NOTFOUND &&
	    unchanged(db, dl[1], "sending", n),
	    "rcpt: a part of an e-mail gets no MM7 or SMPP receipt");
	store_attempt_via(s, dl[1], 0, "mm7");
	store_delivery_result(s, dl[1], "sent", 0, "MMSC-7", NULL);
	tap_ok(store_receipt_add(s, "smpp", "MMSC-7", 0, 0, "DELIVRD", 1, 1,
	    "") == STORE_NOTFOUND && unchanged(db, dl[1], "sent", n),
	    "rcpt: an MMS sent by MM7 gets no SMPP receipt for its id");
	tap_ok(store_receipt_add(s, "mm7", "MMSC-7", 0, 0, "Retrieved", 1, 1,
	    "") == 0 && unchanged(db, dl[1], "delivered", n + 1),
	    "rcpt: its MMSC's report counts");
}

static void
t_receipt(struct store *s, struct testraw *db, int64_t user, int64_t ch,
    int64_t sent_dlv)
{
	struct store_message	m;
	struct store_delivery	d;
	struct store_mt		mt, mt2, got;
	int64_t			dl[2], n;

	tap_ok(store_attempt_via(s, sent_dlv, 0, "smpp") == 0 &&
	    store_part_add(s, "SMSC-1", sent_dlv, 0) == 0,
	    "rcpt: part of a delivery sent by SMPP");
	tap_ok(store_receipt_add(s, "smpp", "SMSC-1", 0, 0, "DELIVRD", 1, 1,
	    "id:SMSC-1 stat:DELIVRD") == 0 &&
	    store_delivery_get(s, sent_dlv, &d) == 0 &&
	    strcmp(d.state, "delivered") == 0,
	    "rcpt: a final receipt by SMSC id -> delivered");
	tap_ok(store_receipt_add(s, "smpp", "SMSC-1", 0, 0, "ENROUTE", 0, 0, "") ==
	    0 && store_delivery_get(s, sent_dlv, &d) == 0 &&
	    strcmp(d.state, "delivered") == 0,
	    "rcpt: a later non-final receipt does not undo delivered");
	tap_ok(store_receipt_add(s, "smpp", "SMSC-1", 0, 0, "UNDELIV", 1, 0, "") ==
	    0 && store_delivery_get(s, sent_dlv, &d) == 0 &&
	    strcmp(d.state, "delivered") == 0 && d.reason[0] == '\0',
	    "rcpt: a later failed receipt does not undo delivered");
	tap_ok(sql_int(db, "SELECT count(*) FROM receipt WHERE smsc_id ="
	    " 'SMSC-1'") == 3, "rcpt: all three receipts kept");

	/* Kannel: the dlr-url carries the delivery's own id. */
	submit(s, &m, user, ch, "sms", "wappush", dl);
	store_message_progress(s, m.id, STORE_MSG_READY, 100, NULL);
	store_delivery_attempt(s, dl[0], NULL, 60);
	store_delivery_attempt(s, dl[1], NULL, 60);
	store_attempt_via(s, dl[0], 0, "kannel");
	store_attempt_via(s, dl[1], 0, "kannel");
	tap_ok(store_receipt_add(s, "kannel", NULL, dl[0], 0, "1", 1, 1, "") ==
	    0 &&
	    store_delivery_get(s, dl[0], &d) == 0 &&
	    strcmp(d.state, "delivered") == 0,
	    "rcpt: by delivery id (Kannel) -> delivered");
	tap_ok(store_receipt_add(s, "kannel", "", dl[1], 0, "16", 1, 0,
	    "rejected") ==
	    0 && store_delivery_get(s, dl[1], &d) == 0 &&
	    strcmp(d.state, "failed") == 0 && strcmp(d.reason, "16") == 0,
	    "rcpt: by delivery id, failed with the status as reason");

	/* MTs: by our id, and by SMSC id through a part. */
	mt_add(s, &mt, "reply", "ok", 0);
	store_mt_attempt(s, mt.id, 60);
	store_mt_result(s, mt.id, "sent", 0, "", NULL);
	store_attempt_via(s, 0, mt.id, "kannel");
	tap_ok(store_receipt_add(s, "kannel", "", 0, mt.id, "1", 1, 1, "") ==
	    0 &&
	    store_mt_get(s, mt.id, &got) == 0 &&
	    strcmp(got.state, "delivered") == 0,
	    "rcpt: by MT id -> delivered");
	mt_add(s, &mt2, "reply", "ok", 0);
	store_mt_attempt(s, mt2.id, 60);
	store_attempt_via(s, 0, mt2.id, "smpp");
	tap_ok(store_part_add(s, "SMSC-MT-a", 0, mt2.id) == 0 &&
	    store_part_add(s, "SMSC-MT-b", 0, mt2.id) == 0,
	    "rcpt: two parts of an MT");
	store_mt_result(s, mt2.id, "sent", 0, "SMSC-MT-a", NULL);
	tap_ok(store_receipt_add(s, "smpp", "SMSC-MT-b", 0, 0, "REJECTD", 1, 0, "")
	    == 0 && store_mt_get(s, mt2.id, &got) == 0 &&
	    strcmp(got.state, "failed") == 0 &&
	    strcmp(got.reason, "REJECTD") == 0,
	    "rcpt: by the SMSC id of its second part -> failed");
	tap_ok(store_receipt_add(s, "smpp", "SMSC-MT-a", 0, 0, "DELIVRD", 1, 1, "")
	    == 0 && store_mt_get(s, mt2.id, &got) == 0 &&
	    strcmp(got.state, "failed") == 0,
	    "rcpt: a final state is never undone, failed either");

	n = sql_int(db, "SELECT count(*) FROM receipt");
	tap_ok(store_receipt_add(s, "smpp", "NOSUCH", 0, 0, "DELIVRD", 1, 1,
	    "id:NOSUCH") == STORE_NOTFOUND, "rcpt: an unknown SMSC id");
	tap_ok(sql_int(db, "SELECT count(*) FROM receipt") == n,
	    "rcpt: ... is stored nowhere");
	tap_ok(store_receipt_add(s, "kannel", NULL, 987654, 0, "1", 1, 1,
	    "") == STORE_NOTFOUND && sql_int(db, "SELECT count(*) FROM"
	    " receipt") == n, "rcpt: an unknown delivery id: not found, "
	    "not kept");
	t_receipt_forged(s, db, user, ch);
	tap_ok(store_part_add(s, "SMSC-X", 0, 0) != 0 &&
	    store_part_add(s, "SMSC-Y", 987654, 0) != 0,
	    "rcpt: a part of nothing, or of an unknown delivery, is refused");
}

/* An MT sent as n parts with SMSC ids "tag-0", "tag-1", ... */
static int64_t
mp_mt(struct store *s, const char *tag, int n)
{
	struct store_mt	mt;
	char		id[32];
	int		i;

	if (mt_add(s, &mt, "reply", "a reply too long for one SMS", 0) != 0 ||
	    store_mt_attempt(s, mt.id, 60) != 0 ||
	    store_attempt_via(s, 0, mt.id, "smpp") != 0)
		return 0;
	for (i = 0; i < n; i++) {
		snprintf(id, sizeof(id), "%s-%d", tag, i);
		if (store_part_add(s, id, 0, mt.id) != 0)
			return 0;
	}
	return mt.id;
}

static int
mp_rcpt(struct store *s, const char *tag, int part, int delivered)
{
	char	id[32];

	snprintf(id, sizeof(id), "%s-%d", tag, part);
	return store_receipt_add(s, "smpp", id, 0, 0, delivered ? "DELIVRD" :
	    "UNDELIV", 1, delivered, "");
}

/* The MT's state is want (and its reason has reason, if not NULL). */
static int
mp_is(struct store *s, int64_t id, const char *want, const char *reason)
{
	struct store_mt	got;

	if (store_mt_get(s, id, &got) != 0)
		return 0;
	if (strcmp(got.state, want) != 0) {
		tap_diag("MT %lld is %s, not %s", (long long)id, got.state,
		    want);
		return 0;
	}
	return reason == NULL || strstr(got.reason, reason) != NULL;
}

/*
 * A long SMS goes as several parts, each with its own SMSC id and its
 * own receipt (SMPP 3.4 appendix B): delivered when every part is,
 * failed as soon as one fails, whatever the order.
 */
static void
t_multipart(struct store *s)
{
	static const int	 order[6][3] = { { 0, 1, 2 }, { 0, 2, 1 },
				    { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
				    { 2, 1, 0 } };
	char			 tag[16];
	int64_t			 id;
	int			 k, ok;

	for (k = 0; k < 6; k++) {
		snprintf(tag, sizeof(tag), "MP%d", k);
		id = mp_mt(s, tag, 3);
		ok = id != 0 && store_mt_result(s, id, "sent", 0, "", NULL) ==
		    0 && mp_rcpt(s, tag, order[k][0], 1) == 0 &&
		    mp_is(s, id, "sent", NULL) &&
		    mp_rcpt(s, tag, order[k][1], 1) == 0 &&
		    mp_is(s, id, "sent", NULL) &&
		    mp_rcpt(s, tag, order[k][2], 1) == 0 &&
		    mp_is(s, id, "delivered", NULL);
		tap_ok(ok, "multipart: receipts of parts %d %d %d: delivered "
		    "with the last, not before", order[k][0], order[k][1],
		    order[k][2]);
	}

	/* The receipts beat the outcome (its batch is still being written). */
	id = mp_mt(s, "MPR", 3);
	tap_ok(id != 0 && mp_rcpt(s, "MPR", 0, 1) == 0 &&
	    mp_rcpt(s, "MPR", 2, 1) == 0 && mp_rcpt(s, "MPR", 1, 1) == 0 &&
	    mp_is(s, id, "sending", NULL),
	    "multipart: every part delivered before the outcome: not yet");
	tap_ok(store_mt_result(s, id, "sent", 0, "MPR-0", "possible "
	    "duplicate: sent again") == 0 &&
	    mp_is(s, id, "delivered", "possible duplicate"),
	    "multipart: delivered with the outcome, its reason kept");

	/* A failed part fails the MT at once; nothing undoes it. */
	id = mp_mt(s, "MPF", 3);
	tap_ok(id != 0 && store_mt_result(s, id, "sent", 0, "", NULL) == 0 &&
	    mp_rcpt(s, "MPF", 1, 1) == 0 && mp_rcpt(s, "MPF", 2, 0) == 0 &&
	    mp_is(s, id, "failed", "UNDELIV"),
	    "multipart: a failed part fails the MT");
	tap_ok(mp_rcpt(s, "MPF", 0, 1) == 0 && mp_is(s, id, "failed",
	    "UNDELIV"), "multipart: the other parts delivered do not undo it");
	id = mp_mt(s, "MPG", 3);
	tap_ok(id != 0 && mp_rcpt(s, "MPG", 0, 0) == 0 &&
	    mp_is(s, id, "failed", NULL) &&
	    store_mt_result(s, id, "sent", 0, "MPG-0", "") == 0 &&
	    mp_is(s, id, "failed", "UNDELIV"),
	    "multipart: failed before the outcome stays failed, with why");

	/* Only final receipts count. */
	id = mp_mt(s, "MPN", 2);
	tap_ok(id != 0 && store_mt_result(s, id, "sent", 0, "", NULL) == 0 &&
	    mp_rcpt(s, "MPN", 0, 1) == 0 &&
	    store_receipt_add(s, "smpp", "MPN-1", 0, 0, "ENROUTE", 0, 0, "") ==
	    0 &&
	    mp_is(s, id, "sent", NULL) && mp_rcpt(s, "MPN", 1, 1) == 0 &&
	    mp_is(s, id, "delivered", NULL),
	    "multipart: a part's non-final receipt does not count");
}

/* A delivery sent as two SMS: the same rule. */
static void
t_multipart_delivery(struct store *s, int64_t user, int64_t ch)
{
	struct store_message	m;
	struct store_delivery	d;
	int64_t			dl[2];

	submit(s, &m, user, ch, "sms", NULL, dl);
	store_message_progress(s, m.id, STORE_MSG_READY, 100, NULL);
	tap_ok(store_delivery_attempt(s, dl[0], NULL, 60) == 0 &&
	    store_attempt_via(s, dl[0], 0, "smpp") == 0 &&
	    store_part_add(s, "MPD-0", dl[0], 0) == 0 &&
	    store_part_add(s, "MPD-1", dl[0], 0) == 0 &&
	    store_delivery_result(s, dl[0], "sent", 0, "MPD-0", NULL) == 0 &&
	    mp_rcpt(s, "MPD", 1, 1) == 0 &&
	    store_delivery_get(s, dl[0], &d) == 0 &&
	    strcmp(d.state, "sent") == 0,
	    "multipart: a delivery with one of two parts delivered is sent");
	tap_ok(mp_rcpt(s, "MPD", 0, 1) == 0 &&
	    store_delivery_get(s, dl[0], &d) == 0 &&
	    strcmp(d.state, "delivered") == 0,
	    "multipart: and delivered with the second");
}

static void
t_block(struct store *s)
{
	tap_ok(store_block_get(s, "+385913000001") == 0,
	    "block: not blocked at first");
	tap_ok(store_block_set(s, "+385913000001", 1, "smpp") == 0 &&
	    store_block_get(s, "+385913000001") == 1, "block: STOP blocks");
	tap_ok(store_block_set(s, "+385913000001", 1, "kannel") == 0 &&
	    store_block_get(s, "+385913000001") == 1, "block: twice is fine");
	tap_ok(store_block_get(s, "+385913000002") == 0,
	    "block: another number is not blocked");
	tap_ok(store_block_set(s, "+385913000001", 0, NULL) == 0 &&
	    store_block_get(s, "+385913000001") == 0, "block: clear");
	tap_ok(store_block_set(s, "+385913000001", 0, NULL) == 0,
	    "block: clear twice is fine");
}

/*
 * store_check() holds every message to its submit: the deliveries it was
 * accepted with and its job (a crash between them would lose some).
 */
static void
t_check(struct store *s, struct testraw *db, int64_t user, int64_t ch)
{
	struct store_message	m;
	char			err[256], sql[128];
	int64_t			dl[2];
	int			n;

	tap_ok(submit(s, &m, user, ch, "sms", "email", dl) == 0 &&
	    store_check(s, err, sizeof(err)) == 0,
	    "check: a whole submit is sound");
	snprintf(sql, sizeof(sql), "DELETE FROM delivery WHERE id = %lld",
	    (long long)dl[1]);
	n = sql_exec(db, sql) == 0 ? store_check(s, err, sizeof(err)) : -1;
	tap_ok(n == 1 && strstr(err, "has 1 of its 2 deliveries") != NULL,
	    "check: a message that lost a delivery is a problem (%d: %s)", n,
	    err);
	snprintf(sql, sizeof(sql), "DELETE FROM job WHERE message = %lld",
	    (long long)m.id);
	n = sql_exec(db, sql) == 0 ? store_check(s, err, sizeof(err)) : -1;
	tap_ok(n == 2, "check: and one without its job too (%d)", n);
	/* (This raw handle has no foreign keys on: no cascade.) */
	snprintf(sql, sizeof(sql), "DELETE FROM delivery WHERE message ="
	    " %lld; DELETE FROM message WHERE id = %lld", (long long)m.id,
	    (long long)m.id);
	tap_ok(sql_exec(db, sql) == 0 && store_check(s, err, sizeof(err)) ==
	    0, "check: sound again once the message is gone");
}

/* Data written at schema version 5 survives migration 6. */
static void
t_migrate(const char *path)
{
	struct store		*s;
	struct store_user	 u;
	struct store_message	 m;
	struct store_mo		 mo;
	struct ids		 l = { .n = 0 };
	struct testraw		*db;
	char			 err[512];
	int			 ok = 0;

	s = store_open_version(path, 5, err, sizeof(err));
	tap_ok(s != NULL && store_schema_version(s) == 5,
	    "migrate: a database at version 5");
	store_close(s);
	if ((db = testraw_open(path)) != NULL) {
		ok = sql_exec(db, "PRAGMA foreign_keys = ON;"
		    "INSERT INTO user (id, msisdn, created)"
		    "  VALUES (1, '+385914000001', 1);"
		    "INSERT INTO character (id, owner, name, created)"
		    "  VALUES (1, 1, 'Ana', 1);"
		    "INSERT INTO message (id, token, sender, character,"
		    "  recipient, text, voice, created, updated)"
		    "  VALUES (1, 'tok5', 1, 1, '+385914000002', 'from v5',"
		    "  'en', 1, 1);"
		    "INSERT INTO job (message, created, updated)"
		    "  VALUES (1, 1, 1);"
		    "INSERT INTO delivery (message, channel, address, updated)"
		    "  VALUES (1, 'sms', '+385914000002', 1);"
		    "INSERT INTO device (msisdn, user_agent, seen)"
		    "  VALUES ('+385914000002', 'Nokia6600', 1);") == 0;
		testraw_close(db);
	}
	tap_ok(ok, "migrate: rows written at version 5");

	if ((s = store_open(path, err, sizeof(err))) == NULL) {
		tap_ok(0, "migrate: open migrates (%s)", err);
		return;
	}
	tap_ok(store_schema_version(s) == store_schema_latest() &&
	    store_schema_latest() >= 6, "migrate: now at version %d",
	    store_schema_version(s));
	tap_ok(store_user_by_msisdn(s, "+385914000001", &u) == 0 &&
	    u.id == 1, "migrate: the user survives");
	tap_ok(store_message_get(s, "tok5", &m) == 0 &&
	    strcmp(m.text, "from v5") == 0 && m.character == 1,
	    "migrate: the message survives");
	tap_ok(store_delivery_list(s, 1, ids_dlv, &l) == 0 && l.n == 1,
	    "migrate: its delivery survives");
	tap_ok(store_message_progress(s, 1, STORE_MSG_READY, 100, NULL) == 0 &&
	    ids_due(s, IDS_DLV, (int64_t)time(NULL), l.id[0]) == 1,
	    "migrate: and goes out through the new queue");
	tap_ok(mo_add(s, &mo, "m1", "+385914000001", "LIST", 60) == 0 &&
	    store_block_set(s, "+385914000001", 1, "smpp") == 0,
	    "migrate: the new tables work");
	tap_ok(store_check(s, err, sizeof(err)) == 0,
	    "migrate: store_check finds nothing");
	if (err[0] != '\0')
		tap_diag("store_check: %s", err);
	store_close(s);
}


int
main(void)
{
	char			 tmpl[] = "/tmp/t_store_carrier.XXXXXX";
	char			 path[256], err[512];
	struct store		*s, *s2;
	struct store_character	 c;
	struct testraw		*db;
	const char		*where;
	int64_t			 user = 0, sent_dlv = 0;
	int			 n;

	if (mkdtemp(tmpl) == NULL)
		return 1;
	snprintf(path, sizeof(path), "%s/db", tmpl);
	where = teststore_db(path);
	if ((s = store_open(where, err, sizeof(err))) == NULL ||
	    (s2 = store_open(where, err, sizeof(err))) == NULL ||
	    (db = testraw_open(where)) == NULL) {
		tap_ok(0, "open: %s", err);
		return tap_done();
	}
	tap_ok(store_schema_version(s) >= 6, "schema has the carrier tables "
	    "(version %d)", store_schema_version(s));
	memset(&c, 0, sizeof(c));
	store_user_add(s, "+385915550000", NULL, "h", NULL, &user);
	c.owner = user;
	snprintf(c.name, sizeof(c.name), "Ana");
	tap_ok(user > 0 && store_character_add(s, &c) == 0,
	    "a user and a character");

	t_mo(s, db);
	t_tx(s, s2, db, user, c.id);
	t_mark(s);
	t_mt(s);
	t_delivery(s, user, c.id, &sent_dlv);
	t_receipt(s, db, user, c.id, sent_dlv);
	t_multipart(s);
	t_multipart_delivery(s, user, c.id);
	t_block(s);
	t_check(s, db, user, c.id);
	n = store_check(s, err, sizeof(err));
	tap_ok(n == 0, "store_check: %d problems%s%s", n, n ? ": " : "",
	    n ? err : "");
	store_close(s2);
	store_close(s);
	testraw_close(db);
	teststore_remove(tmpl, "db");

	/* A SQLite file at version 5: the migrations of the embedded store. */
	snprintf(path, sizeof(path), "%s/v5", tmpl);
	t_migrate(path);
	teststore_remove(tmpl, "v5");
	rmdir(tmpl);
	return tap_done();
}
