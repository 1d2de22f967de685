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
 * The SQLite store (store.h): numbered migrations, the table of prepared
 * statements (store_sql.def), the one row helper the table families
 * (store_user.c, store_character.c, store_message.c, store_delivery.c,
 * store_carrier.c) go through, transactions and the check. No other file
 * of LiveMail holds SQL.
 */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sqlite3.h>

#include "store.h"
#include "store_int.h"

/*
 * Migrations, applied in order at open; PRAGMA user_version holds the
 * number of the last one applied. Never edit one that has shipped: add.
 */
static const char *store_migrations[] = {
	/* 1: the schema of DESIGN.md section 4. */
	"CREATE TABLE user ("
	"  id INTEGER PRIMARY KEY,"
	"  msisdn TEXT UNIQUE,"
	"  email TEXT UNIQUE COLLATE NOCASE,"
	"  pin_hash TEXT NOT NULL DEFAULT '',"
	"  pw_hash TEXT NOT NULL DEFAULT '',"
	"  verified INTEGER NOT NULL DEFAULT 0,"
	"  blocked INTEGER NOT NULL DEFAULT 0,"
	"  created INTEGER NOT NULL,"
	"  CHECK (msisdn IS NOT NULL OR email IS NOT NULL));"
	"CREATE TABLE character ("
	"  id INTEGER PRIMARY KEY,"
	"  owner INTEGER NOT NULL REFERENCES user(id) ON DELETE CASCADE,"
	"  name TEXT NOT NULL,"
	"  public INTEGER NOT NULL DEFAULT 0,"
	"  model TEXT NOT NULL DEFAULT '',"
	"  mask TEXT NOT NULL DEFAULT '',"
	"  created INTEGER NOT NULL);"
	"CREATE INDEX character_owner ON character(owner);"
	"CREATE TABLE message ("
	"  id INTEGER PRIMARY KEY,"
	"  token TEXT NOT NULL UNIQUE,"
	"  sender INTEGER REFERENCES user(id) ON DELETE SET NULL,"
	"  character INTEGER REFERENCES character(id) ON DELETE SET NULL,"
	"  recipient TEXT NOT NULL,"
	"  text TEXT NOT NULL,"
	"  voice TEXT NOT NULL,"
	"  state INTEGER NOT NULL DEFAULT 0 CHECK (state BETWEEN 0 AND 3),"
	"  progress INTEGER NOT NULL DEFAULT 0,"
	"  reason TEXT NOT NULL DEFAULT '',"
	"  created INTEGER NOT NULL,"
	"  updated INTEGER NOT NULL);"
	"CREATE INDEX message_sender ON message(sender, id);"
	"CREATE TABLE media ("
	"  id INTEGER PRIMARY KEY,"
	"  message INTEGER REFERENCES message(id) ON DELETE CASCADE,"
	"  character INTEGER REFERENCES character(id) ON DELETE CASCADE,"
	"  kind TEXT NOT NULL,"
	"  mime TEXT NOT NULL,"
	"  etag TEXT NOT NULL,"
	"  bytes BLOB NOT NULL,"
	"  created INTEGER NOT NULL,"
	"  CHECK ((message IS NULL) != (character IS NULL)));"
	"CREATE UNIQUE INDEX media_message ON media(message, kind)"
	"  WHERE message IS NOT NULL;"
	"CREATE UNIQUE INDEX media_character ON media(character, kind)"
	"  WHERE character IS NOT NULL;"
	"CREATE TABLE job ("
	"  id INTEGER PRIMARY KEY,"
	"  message INTEGER NOT NULL REFERENCES message(id) ON DELETE CASCADE,"
	"  kind TEXT NOT NULL DEFAULT 'render',"
	"  state INTEGER NOT NULL DEFAULT 0 CHECK (state BETWEEN 0 AND 3),"
	"  attempts INTEGER NOT NULL DEFAULT 0,"
	"  lease_until INTEGER NOT NULL DEFAULT 0,"
	"  worker TEXT NOT NULL DEFAULT '',"
	"  reason TEXT NOT NULL DEFAULT '',"
	"  created INTEGER NOT NULL,"
	"  updated INTEGER NOT NULL);"
	"CREATE INDEX job_state ON job(state, id);"
	"CREATE TABLE delivery ("
	"  id INTEGER PRIMARY KEY,"
	"  message INTEGER NOT NULL REFERENCES message(id) ON DELETE CASCADE,"
	"  channel TEXT NOT NULL CHECK (channel IN"
	"    ('link','sms','wappush','mms','email')),"
	"  address TEXT NOT NULL,"
	"  state TEXT NOT NULL DEFAULT 'waiting',"
	"  attempts INTEGER NOT NULL DEFAULT 0,"
	"  next_try INTEGER NOT NULL DEFAULT 0,"
	"  smsc_id TEXT NOT NULL DEFAULT '',"
	"  receipt TEXT NOT NULL DEFAULT '',"
	"  reason TEXT NOT NULL DEFAULT '',"
	"  updated INTEGER NOT NULL);"
	"CREATE INDEX delivery_message ON delivery(message);"
	"CREATE INDEX delivery_state ON delivery(state, next_try);",

	/* 2: page-cache generations, kept by triggers in every process. */
	"CREATE TABLE generation ("
	"  id INTEGER PRIMARY KEY CHECK (id = 1),"
	"  value INTEGER NOT NULL);"
	"INSERT INTO generation VALUES (1, 0);"
	"CREATE TRIGGER gen_character_ins AFTER INSERT ON character BEGIN"
	"  UPDATE generation SET value = value + 1; END;"
	"CREATE TRIGGER gen_character_upd AFTER UPDATE ON character BEGIN"
	"  UPDATE generation SET value = value + 1; END;"
	"CREATE TRIGGER gen_character_del AFTER DELETE ON character BEGIN"
	"  UPDATE generation SET value = value + 1; END;"
	"CREATE TRIGGER gen_user_upd AFTER UPDATE ON user BEGIN"
	"  UPDATE generation SET value = value + 1; END;"
	"CREATE TRIGGER gen_user_del AFTER DELETE ON user BEGIN"
	"  UPDATE generation SET value = value + 1; END;",

	/* 3: login tokens of the line protocol's HTTP form. */
	"CREATE TABLE login ("
	"  token TEXT PRIMARY KEY,"
	"  user INTEGER NOT NULL REFERENCES user(id) ON DELETE CASCADE,"
	"  created INTEGER NOT NULL,"
	"  expires INTEGER NOT NULL);"
	"CREATE INDEX login_expires ON login(expires);",

	/*
	 * 4: web and WAP sessions (cookie or URL) with their CSRF token,
	 * one-time codes that verify a phone number, and the device each
	 * MSISDN was last seen with.
	 */
	"CREATE TABLE session ("
	"  token TEXT PRIMARY KEY,"
	"  user INTEGER NOT NULL REFERENCES user(id) ON DELETE CASCADE,"
	"  kind TEXT NOT NULL,"
	"  csrf TEXT NOT NULL DEFAULT '',"
	"  created INTEGER NOT NULL,"
	"  expires INTEGER NOT NULL);"
	"CREATE INDEX session_expires ON session(expires);"
	"CREATE TABLE otp ("
	"  msisdn TEXT PRIMARY KEY,"
	"  code_hash TEXT NOT NULL,"
	"  expires INTEGER NOT NULL,"
	"  tries INTEGER NOT NULL DEFAULT 0);"
	"CREATE TABLE device ("
	"  msisdn TEXT PRIMARY KEY,"
	"  user_agent TEXT NOT NULL DEFAULT '',"
	"  uaprof TEXT NOT NULL DEFAULT '',"
	"  accept TEXT NOT NULL DEFAULT '',"
	"  seen INTEGER NOT NULL);",

	/* 5: the inbox: messages by recipient, newest first. */
	"CREATE INDEX message_recipient ON message(recipient, id);",

	/*
	 * 6: the carrier (livemail-gateway(8)): MOs with their duplicate
	 * keys, MTs queued like deliveries, SMSC ids of the SMS parts
	 * that receipts come back for, receipts, the STOP block list.
	 */
	"CREATE TABLE mo ("
	"  id INTEGER PRIMARY KEY,"
	"  dup_key TEXT NOT NULL,"
	"  source TEXT NOT NULL,"
	"  dest TEXT NOT NULL,"
	"  via TEXT NOT NULL,"
	"  text TEXT NOT NULL,"
	"  state TEXT NOT NULL DEFAULT 'new' CHECK (state IN ('new','done')),"
	"  received INTEGER NOT NULL);"
	"CREATE INDEX mo_key ON mo(dup_key, received);"
	"CREATE INDEX mo_source ON mo(source, received);"
	"CREATE INDEX mo_new ON mo(state, id) WHERE state = 'new';"
	"CREATE TABLE mt ("
	"  id INTEGER PRIMARY KEY,"
	"  kind TEXT NOT NULL CHECK (kind IN ('reply','otp','notice')),"
	"  source TEXT NOT NULL DEFAULT '',"
	"  dest TEXT NOT NULL,"
	"  text TEXT NOT NULL,"
	"  mo INTEGER REFERENCES mo(id) ON DELETE SET NULL,"
	"  state TEXT NOT NULL DEFAULT 'waiting',"
	"  attempts INTEGER NOT NULL DEFAULT 0,"
	"  next_try INTEGER NOT NULL DEFAULT 0,"
	"  smsc_id TEXT NOT NULL DEFAULT '',"
	"  reason TEXT NOT NULL DEFAULT '',"
	"  created INTEGER NOT NULL,"
	"  updated INTEGER NOT NULL);"
	"CREATE INDEX mt_state ON mt(state, next_try);"
	"CREATE TABLE part ("
	"  smsc_id TEXT PRIMARY KEY,"
	"  delivery INTEGER REFERENCES delivery(id) ON DELETE CASCADE,"
	"  mt INTEGER REFERENCES mt(id) ON DELETE CASCADE,"
	"  CHECK ((delivery IS NULL) != (mt IS NULL)));"
	"CREATE TABLE receipt ("
	"  id INTEGER PRIMARY KEY,"
	"  delivery INTEGER REFERENCES delivery(id) ON DELETE CASCADE,"
	"  mt INTEGER REFERENCES mt(id) ON DELETE CASCADE,"
	"  smsc_id TEXT NOT NULL,"
	"  status TEXT NOT NULL,"
	"  final INTEGER NOT NULL,"
	"  text TEXT NOT NULL,"
	"  received INTEGER NOT NULL);"
	"CREATE INDEX receipt_delivery ON receipt(delivery);"
	"CREATE TABLE blocked ("
	"  msisdn TEXT PRIMARY KEY,"
	"  via TEXT NOT NULL DEFAULT '',"
	"  since INTEGER NOT NULL);",

	/*
	 * 7: how many deliveries a message was accepted with, written in
	 * the transaction of its submit, so that store_check() can tell a
	 * message that lost some from one that never had them.
	 */
	"ALTER TABLE message ADD COLUMN ndeliveries INTEGER NOT NULL"
	"  DEFAULT 0;"
	"UPDATE message SET ndeliveries = (SELECT count(*) FROM delivery"
	"  WHERE delivery.message = message.id);",

	/*
	 * 8: whether a receipt said delivered, so that a message sent as
	 * several SMS is delivered only once each of its parts is; the
	 * receipts of the rows delivered so far count as such.
	 */
	"ALTER TABLE receipt ADD COLUMN delivered INTEGER NOT NULL"
	"  DEFAULT 0;"
	"UPDATE receipt SET delivered = 1 WHERE final = 1 AND"
	"  (delivery IN (SELECT id FROM delivery WHERE state = 'delivered')"
	"  OR mt IN (SELECT id FROM mt WHERE state = 'delivered'));"
	"CREATE INDEX receipt_smsc ON receipt(smsc_id);"
	"CREATE INDEX part_delivery ON part(delivery);"
	"CREATE INDEX part_mt ON part(mt);",

	/*
	 * The link each delivery and MT went out by (smpp, kannel, mm7,
	 * mm1, smtp), recorded with its attempt: a receipt counts only
	 * from the link it went to (livemail-gateway(8), RECEIPTS).
	 */
	"ALTER TABLE delivery ADD COLUMN via TEXT NOT NULL DEFAULT '';"
	"ALTER TABLE mt ADD COLUMN via TEXT NOT NULL DEFAULT '';",

	/*
	 * The limiter (store_limit.h) that every process counts in, the
	 * links that prove an e-mail address (their tokens hashed), the
	 * PIN a sign-up asks for, kept with its code until the code proves
	 * the number, and
	 * sessions and login tokens kept as hashes from now on: the ones
	 * stored in the clear are void (everyone signs in again).
	 */
	"CREATE TABLE limiter ("
	"  key TEXT PRIMARY KEY,"
	"  n INTEGER NOT NULL,"
	"  since INTEGER NOT NULL,"
	"  until INTEGER NOT NULL DEFAULT 0,"
	"  strikes INTEGER NOT NULL DEFAULT 0,"
	"  expires INTEGER NOT NULL);"
	"CREATE INDEX limiter_expires ON limiter(expires);"
	"CREATE TABLE email_link ("
	"  token_hash TEXT PRIMARY KEY,"
	"  user INTEGER NOT NULL REFERENCES user(id) ON DELETE CASCADE,"
	"  expires INTEGER NOT NULL);"
	"CREATE INDEX email_link_user ON email_link(user);"
	"ALTER TABLE otp ADD COLUMN pin_hash TEXT NOT NULL DEFAULT '';"
	"DELETE FROM session;"
	"DELETE FROM login;",

	/*
	 * A character's glTF model is served at its content's hash
	 * (livemail-wapd(8), /g/): media found by kind and ETag.
	 */
	"CREATE INDEX media_etag ON media(kind, etag);",

	/*
	 * A link-only delivery has nothing to send: it is sent as soon as
	 * its message is ready (livemail-gateway(8)), not waiting for ever;
	 * the ones already waiting on a ready message too.
	 */
	"CREATE TRIGGER delivery_link_ready AFTER UPDATE OF state ON message"
	"  WHEN NEW.state = 2 BEGIN"
	"  UPDATE delivery SET state = 'sent',"
	"   updated = CAST(strftime('%s', 'now') AS INTEGER)"
	"   WHERE message = NEW.id AND channel = 'link' AND state = 'waiting';"
	" END;"
	"UPDATE delivery SET state = 'sent' WHERE channel = 'link'"
	"  AND state = 'waiting' AND message IN"
	"  (SELECT id FROM message WHERE state = 2);",

	/*
	 * Each e-mail sign-up's password waits with its own link (as a
	 * PIN with its code): whichever link is followed sets its own;
	 * "" for a link that proves the account's password.
	 */
	"ALTER TABLE email_link ADD COLUMN pw_hash TEXT NOT NULL"
	"  DEFAULT '';",

	/*
	 * 14: a character's own voice, chosen at creation ("" is
	 * default-voice); a preview, a message rendered and kept an hour
	 * for its sender only, with no delivery until it is sent
	 * (livemail-wapd(8), PREVIEW).
	 */
	"ALTER TABLE character ADD COLUMN voice TEXT NOT NULL DEFAULT '';"
	"ALTER TABLE message ADD COLUMN preview INTEGER NOT NULL DEFAULT 0;"
	"CREATE INDEX message_preview ON message(preview, created);",

	/*
	 * 15: PostgreSQL's generation trigger notifies the page caches
	 * (lm_generation). SQLite has no NOTIFY: its page caches read
	 * the generation from the file, one indexed row a page.
	 */
	"SELECT 1;",
};

/* Turning a new database to WAL: 500 tries 10 ms apart, the busy timeout. */
#define STORE_WAL_TRIES		500
#define STORE_WAL_SLEEP_MS	10

#define STORE_NMIGRATIONS \
	((int)(sizeof(store_migrations) / sizeof(store_migrations[0])))

#define USER_COLS "id, ifnull(msisdn,''), ifnull(email,''), pin_hash, " \
	"pw_hash, verified, blocked, created"
#define CHAR_COLS "id, owner, name, public, model, mask, created, voice"
#define MSG_COLS "id, token, ifnull(sender,0), ifnull(character,0), " \
	"recipient, text, voice, state, progress, reason, created, updated, " \
	"preview"
#define JOB_COLS "id, message, kind, state, attempts, lease_until, " \
	"worker, reason"
#define DLV_COLS "d.id, d.message, d.channel, d.address, d.state, " \
	"d.attempts, d.next_try, d.smsc_id, d.reason"
#define MO_COLS "id, dup_key, source, dest, via, text, state, received"
#define MT_COLS "id, kind, source, dest, text, ifnull(mo, 0), state, " \
	"attempts, next_try, smsc_id, reason, created"


/*
 * Delivered, by receipts (SMPP 3.4 appendix B: one for each submit_sm):
 * one sent as several parts once every part has a final delivered
 * receipt and the outcome of its attempt is in (state "sent": all its
 * parts are known); one without parts (by our id: Kannel's) when ?3.
 */
#define STORE_SETTLE(t, set) "UPDATE " t " SET state = 'delivered',"	\
	" updated = ?2" set " WHERE id = ?1 AND state NOT IN"		\
	" ('delivered', 'failed') AND CASE WHEN EXISTS (SELECT 1 FROM"	\
	" part WHERE " t " = ?1) THEN state = 'sent' AND NOT EXISTS"	\
	" (SELECT 1 FROM part p WHERE p." t " = ?1 AND NOT EXISTS"	\
	" (SELECT 1 FROM receipt r WHERE r.smsc_id = p.smsc_id AND"	\
	" r.final = 1 AND r.delivered = 1)) ELSE ?3 END"

static const char *store_sql[Q_MAX] = {
#define STORE_Q(name, sql)	[Q_##name] = sql,
#include "store_sql.def"
#undef STORE_Q
};

static const char *store_qname[Q_MAX] = {
#define STORE_Q(name, sql)	[Q_##name] = #name,
#include "store_sql.def"
#undef STORE_Q
};

int
store_fail(struct store *s, const char *fmt, ...)
{
	va_list	ap;
	int	n;

	va_start(ap, fmt);
	n = vsnprintf(s->err, sizeof(s->err), fmt, ap);
	va_end(ap);
	if (n >= 0 && (size_t)n < sizeof(s->err))
		snprintf(s->err + n, sizeof(s->err) - (size_t)n, ": %s",
		    s->drv->errmsg(s));
	return -1;
}

int
store_err(struct store *s, const char *fmt, ...)
{
	va_list	ap;

	va_start(ap, fmt);
	vsnprintf(s->err, sizeof(s->err), fmt, ap);
	va_end(ap);
	return -1;
}

int64_t
store_now(void)
{
	return (int64_t)time(NULL);
}

void
store_copy(char *dst, size_t len, const unsigned char *src)
{
	snprintf(dst, len, "%s", src ? (const char *)src : "");
}

/* The SQLite driver: bind q's statement by spec. */
static void
store_sq_bind(struct store *s, struct store_cur *c, const char *spec,
    va_list *ap)
{
	sqlite3_stmt	*st = c->st;
	const char	*v;
	const void	*blob;
	size_t		 len;
	int		 i;

	(void)s;
	sqlite3_reset(st);
	sqlite3_clear_bindings(st);
	for (i = 1; spec[i - 1] != '\0'; i++) {
		switch (spec[i - 1]) {
		case 'i':
			sqlite3_bind_int(st, i, va_arg(*ap, int));
			break;
		case 'I':
			sqlite3_bind_int64(st, i, va_arg(*ap, int64_t));
			break;
		case 'b':
			blob = va_arg(*ap, const void *);
			len = va_arg(*ap, size_t);
			sqlite3_bind_blob64(st, i, len ? blob : "",
			    (sqlite3_uint64)len, SQLITE_STATIC);
			break;
		default:
			v = va_arg(*ap, const char *);
			if (v == NULL && spec[i - 1] == 'S')
				v = "";
			if (v == NULL || (spec[i - 1] == 'z' && *v == '\0'))
				sqlite3_bind_null(st, i);
			else
				sqlite3_bind_text(st, i, v, -1,
				    SQLITE_TRANSIENT);
			break;
		}
	}
}

static int
store_sq_step(struct store *s, struct store_cur *c)
{
	int	rc;

	if ((rc = sqlite3_step(c->st)) == SQLITE_ROW)
		return 1;
	if (rc == SQLITE_DONE) {
		s->last_id = sqlite3_last_insert_rowid(s->db);
		return 0;
	}
	if (rc == SQLITE_CONSTRAINT) {
		s->constraint = 1;
		return STORE_CONFLICT;
	}
	return store_fail(s, "%s", store_qname[c->q]);
}

/* Let go of the arguments too: a blob is bound without a copy. */
static void
store_sq_reset(struct store_cur *c)
{
	sqlite3_reset(c->st);
	sqlite3_clear_bindings(c->st);
}

static int64_t
store_sq_int64(struct store_cur *c, int i)
{
	return sqlite3_column_int64(c->st, i);
}

static const char *
store_sq_text(struct store_cur *c, int i)
{
	return (const char *)sqlite3_column_text(c->st, i);
}

static const void *
store_sq_blob(struct store_cur *c, int i, size_t *len)
{
	const void	*b = sqlite3_column_blob(c->st, i);

	*len = (size_t)sqlite3_column_bytes(c->st, i);
	return b;
}

static int
store_sq_changes(struct store *s)
{
	return sqlite3_changes(s->db);
}

static int
store_sq_exec(struct store *s, const char *sql, const char *what)
{
	return sqlite3_exec(s->db, sql, NULL, NULL, NULL) == SQLITE_OK ? 0 :
	    store_fail(s, "%s", what);
}

static const char *
store_sq_errmsg(struct store *s)
{
	return sqlite3_errmsg(s->db);
}

static int
store_sq_in_tx(struct store *s)
{
	return !sqlite3_get_autocommit(s->db);
}

static int	store_version_read(struct store *);
static int	store_sq_check(struct store *, char *, size_t);
static void	store_sq_close(struct store *);

static const struct store_drv store_sqlite = {
	"sqlite", store_sq_bind, store_sq_step, store_sq_reset,
	store_sq_int64, store_sq_text, store_sq_blob, store_sq_changes,
	store_sq_exec, store_sq_errmsg, store_sq_in_tx, store_version_read,
	store_sq_check, store_sq_close
};

/* st: q with the arguments after spec bound by it. */
#define STORE_VBIND(st, s, q, spec) do {				\
	va_list	store_ap_;						\
									\
	va_start(store_ap_, (spec));					\
	(st) = store_vq((s), (q), (spec), &store_ap_);			\
	va_end(store_ap_);						\
} while (0)

static struct store_cur *
store_vq(struct store *s, enum store_q q, const char *spec, va_list *ap)
{
	struct store_cur	*c = &s->q[q];

	s->constraint = 0;
	s->drv->bind(s, c, spec, ap);
	return c;
}

struct store_cur *
store_bind(struct store *s, enum store_q q, const char *spec, ...)
{
	struct store_cur	*st;

	STORE_VBIND(st, s, q, spec);
	return st;
}

void
store_cols(struct store_cur *st, const char *spec, ...)
{
	const struct store_drv	*drv = st->s->drv;
	va_list			 ap;
	char			*dst;
	size_t			 len;
	int			 i;

	va_start(ap, spec);
	for (i = 0; spec[i] != '\0'; i++) {
		switch (spec[i]) {
		case 'i':
			*va_arg(ap, int *) = (int)drv->col_int64(st, i);
			break;
		case 'I':
			*va_arg(ap, int64_t *) = drv->col_int64(st, i);
			break;
		default:
			dst = va_arg(ap, char *);
			len = va_arg(ap, size_t);
			store_copy(dst, len, (const unsigned char *)
			    drv->col_text(st, i));
			break;
		}
	}
	va_end(ap);
}

int64_t
store_col_int64(struct store_cur *st, int i)
{
	return st->s->drv->col_int64(st, i);
}

const void *
store_col_blob(struct store_cur *st, int i, size_t *len)
{
	return st->s->drv->col_blob(st, i, len);
}

int64_t
store_last_id(struct store *s)
{
	return s->last_id;
}

/*
 * Step st to its end: an UPDATE ... RETURNING is done only then. The
 * first row goes to row; the result as store_row()'s.
 */
static int
store_vrow(struct store *s, struct store_cur *st,
    void (*row)(struct store_cur *, void *), void *out)
{
	int	rc, rv;

	if ((rc = s->drv->step(s, st)) == 1 && row != NULL)
		row(st, out);
	rv = rc == 1 || row == NULL ? 0 : STORE_NOTFOUND;
	while (rc == 1)
		rc = s->drv->step(s, st);
	if (rc != 0)
		rv = rc;
	s->drv->reset(st);
	return rv;
}

int
store_row(struct store *s, enum store_q q,
    void (*row)(struct store_cur *, void *), void *out, const char *spec,
    ...)
{
	struct store_cur	*st;

	STORE_VBIND(st, s, q, spec);
	return store_vrow(s, st, row, out);
}

int
store_run(struct store *s, enum store_q q, const char *spec, ...)
{
	struct store_cur	*st;

	STORE_VBIND(st, s, q, spec);
	return store_vrow(s, st, NULL, NULL);
}

int
store_change(struct store *s, int miss, enum store_q q, const char *spec,
    ...)
{
	struct store_cur	*st;
	int			 rv;

	STORE_VBIND(st, s, q, spec);
	if ((rv = store_vrow(s, st, NULL, NULL)) != 0)
		return rv;
	return s->drv->changes(s) == 1 ? 0 : miss;
}

int
store_count(struct store *s, enum store_q q, const char *spec, ...)
{
	struct store_cur	*st;

	STORE_VBIND(st, s, q, spec);
	if (store_vrow(s, st, NULL, NULL) != 0)
		return -1;
	return s->drv->changes(s);
}

void
store_row_int64(struct store_cur *st, void *out)
{
	*(int64_t *)out = store_col_int64(st, 0);
}

void
store_row_pair(struct store_cur *st, void *out)
{
	struct store_pair	*p = out;

	p->a = store_col_int64(st, 0);
	p->b = store_col_int64(st, 1);
}

static void
store_row_int(struct store_cur *st, void *out)
{
	*(int *)out = (int)store_col_int64(st, 0);
}

int
store_int(struct store *s, enum store_q q, const char *spec, ...)
{
	struct store_cur	*st;
	int			 n = -1;

	STORE_VBIND(st, s, q, spec);
	if (store_vrow(s, st, store_row_int, &n) != 0)
		return -1;
	return n;
}

int
store_next(struct store *s, enum store_q q, struct store_cur *st,
    void (*row)(struct store_cur *, void *), void *out)
{
	int	rc;

	(void)q;
	if ((rc = s->drv->step(s, st)) == 1) {
		row(st, out);
		return 1;
	}
	return rc == 0 ? 0 : -1;
}

int
store_end(struct store_cur *st, int rc)
{
	st->s->drv->reset(st);
	return rc < 0 ? -1 : 0;
}

static int
store_sql_exec(struct store *s, const char *sql, const char *what)
{
	return s->drv->exec(s, sql, what);
}

/*
 * A function's own transaction; inside the caller's (store_tx_begin())
 * it joins that one, and the caller commits or rolls back.
 */
int
store_begin(struct store *s)
{
	if (s->tx)
		return store_sql_exec(s, "SAVEPOINT store_fn", "savepoint");
	return store_run(s, Q_BEGIN, "") == 0 ? 0 : -1;
}

int
store_commit(struct store *s)
{
	if (s->tx)
		return store_sql_exec(s, "RELEASE store_fn", "release");
	return store_run(s, Q_COMMIT, "") == 0 ? 0 : -1;
}

void
store_rollback(struct store *s)
{
	if (s->tx)
		(void)store_sql_exec(s, "ROLLBACK TO store_fn;"
		    " RELEASE store_fn", "rollback to");
	else if (s->drv->in_tx(s))
		(void)store_run(s, Q_ROLLBACK, "");
}

int
store_tx_begin(struct store *s)
{
	if (s->tx)
		return store_err(s, "transaction already open");
	if (store_run(s, Q_BEGIN, "") != 0)
		return -1;
	s->tx = 1;
	return 0;
}

int
store_tx_commit(struct store *s)
{
	s->tx = 0;
	if (store_commit(s) == -1) {
		store_rollback(s);
		return -1;
	}
	return 0;
}

void
store_tx_rollback(struct store *s)
{
	s->tx = 0;
	store_rollback(s);
}

int
store_tx_mark(struct store *s)
{
	if (!s->tx)
		return store_err(s, "no transaction open");
	return store_sql_exec(s, "SAVEPOINT store_mark", "savepoint");
}

int
store_tx_unmark(struct store *s, int keep)
{
	return store_sql_exec(s, keep ? "RELEASE store_mark" :
	    "ROLLBACK TO store_mark; RELEASE store_mark", keep ? "release" :
	    "rollback to");
}

/* PRAGMA user_version: the number of the last migration applied. */
static int
store_version_read(struct store *s)
{
	sqlite3_stmt	*st;
	int		 v = -1;

	if (sqlite3_prepare_v2(s->db, "PRAGMA user_version", -1, &st,
	    NULL) != SQLITE_OK)
		return -1;
	if (sqlite3_step(st) == SQLITE_ROW)
		v = sqlite3_column_int(st, 0);
	sqlite3_finalize(st);
	return v;
}

/*
 * Apply migrations up to target, each in its own IMMEDIATE transaction
 * that reads the version again once it holds the write lock, so that
 * daemons opening a new database at the same moment never run a step
 * twice.
 */
static int
store_migrate(struct store *s, int target)
{
	char	*msg = NULL;
	char	 pragma[64];
	int	 version;

	for (;;) {
		if (sqlite3_exec(s->db, "BEGIN IMMEDIATE", NULL, NULL,
		    &msg) != SQLITE_OK) {
			snprintf(s->err, sizeof(s->err), "migration: %s",
			    msg ? msg : "cannot lock");
			sqlite3_free(msg);
			return -1;
		}
		if ((version = store_version_read(s)) == -1) {
			sqlite3_exec(s->db, "ROLLBACK", NULL, NULL, NULL);
			return store_fail(s, "user_version");
		}
		if (version > STORE_NMIGRATIONS) {
			sqlite3_exec(s->db, "ROLLBACK", NULL, NULL, NULL);
			snprintf(s->err, sizeof(s->err), "database schema "
			    "version %d is newer than this program's %d",
			    version, STORE_NMIGRATIONS);
			return -1;
		}
		if (version >= target) {
			sqlite3_exec(s->db, "COMMIT", NULL, NULL, NULL);
			return 0;
		}
		snprintf(pragma, sizeof(pragma), "PRAGMA user_version = %d",
		    version + 1);
		if (sqlite3_exec(s->db, store_migrations[version], NULL, NULL,
		    &msg) != SQLITE_OK ||
		    sqlite3_exec(s->db, pragma, NULL, NULL, &msg) !=
		    SQLITE_OK ||
		    sqlite3_exec(s->db, "COMMIT", NULL, NULL, &msg) !=
		    SQLITE_OK) {
			snprintf(s->err, sizeof(s->err), "migration %d: %s",
			    version + 1, msg ? msg : "failed");
			sqlite3_free(msg);
			sqlite3_exec(s->db, "ROLLBACK", NULL, NULL, NULL);
			return -1;
		}
	}
}

int
store_schema_latest(void)
{
	return STORE_NMIGRATIONS;
}

/*
 * WAL lets readers in other processes go on while one writes. Turning a
 * new database to WAL needs its exclusive lock, and SQLite answers
 * SQLITE_BUSY at once, without the busy handler, to a connection that
 * would deadlock waiting for it (another process converting it at the
 * same moment): try again for as long as the busy timeout would wait.
 */
static int
store_open_wal(struct store *s, char **msg)
{
	int	rc, tries;

	for (tries = 0; tries < STORE_WAL_TRIES; tries++) {
		rc = sqlite3_exec(s->db, "PRAGMA journal_mode = WAL;", NULL,
		    NULL, msg);
		if (rc != SQLITE_BUSY && rc != SQLITE_LOCKED)
			return rc;
		sqlite3_free(*msg);
		*msg = NULL;
		sqlite3_sleep(STORE_WAL_SLEEP_MS);
	}
	return rc;
}

struct store *
store_alloc(const struct store_drv *drv)
{
	struct store	*s;
	int		 i;

	if ((s = calloc(1, sizeof(*s))) == NULL)
		return NULL;
	s->drv = drv;
	for (i = 0; i < Q_MAX; i++) {
		s->q[i].s = s;
		s->q[i].q = (enum store_q)i;
	}
	return s;
}

struct store *
store_sq_open(const char *path, int version, char *err, size_t errlen)
{
	struct store	*s;
	char		*msg = NULL;
	int		 i;

	if ((s = store_alloc(&store_sqlite)) == NULL) {
		snprintf(err, errlen, "%s: out of memory", path);
		return NULL;
	}
	if (sqlite3_open_v2(path, &s->db, SQLITE_OPEN_READWRITE |
	    SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
		snprintf(err, errlen, "%s: %s", path, s->db ?
		    sqlite3_errmsg(s->db) : "cannot open");
		goto fail;
	}
	sqlite3_busy_timeout(s->db, 5000);
	sqlite3_extended_result_codes(s->db, 0);
	/* synchronous=FULL makes every commit durable before we answer. */
	if (store_open_wal(s, &msg) != SQLITE_OK ||
	    sqlite3_exec(s->db, "PRAGMA synchronous = FULL;"
	    "PRAGMA foreign_keys = ON;", NULL, NULL, &msg) != SQLITE_OK) {
		snprintf(err, errlen, "%s: %s", path, msg ? msg : "pragma");
		sqlite3_free(msg);
		goto fail;
	}
	if (store_migrate(s, version) == -1) {
		snprintf(err, errlen, "%s: %s", path, s->err);
		goto fail;
	}
	if (version < STORE_NMIGRATIONS)
		return s;	/* tests of old schemas use no statements */
	for (i = 0; i < Q_MAX; i++) {
		if (store_sql[i] == NULL) {
			snprintf(err, errlen, "%s: statement %d has no SQL",
			    path, i);
			goto fail;
		}
		if (sqlite3_prepare_v3(s->db, store_sql[i], -1,
		    SQLITE_PREPARE_PERSISTENT, &s->q[i].st, NULL) != SQLITE_OK) {
			snprintf(err, errlen, "%s: statement %d: %s", path, i,
			    sqlite3_errmsg(s->db));
			goto fail;
		}
	}
	return s;
fail:
	store_close(s);
	return NULL;
}

static void
store_sq_close(struct store *s)
{
	int	i;

	for (i = 0; i < Q_MAX; i++)
		sqlite3_finalize(s->q[i].st);
	sqlite3_close(s->db);
}

void
store_close(struct store *s)
{
	if (s == NULL)
		return;
	s->drv->close(s);
	free(s);
}

const char *
store_errmsg(struct store *s)
{
	return s->err;
}

int
store_schema_version(struct store *s)
{
	return s->drv->version(s);
}

int64_t
store_generation(struct store *s)
{
	int64_t	v = -1;

	return store_row(s, Q_GENERATION, store_row_int64, &v, "") == 0 ?
	    v : -1;
}

/* SQLite only: PostgreSQL's crash tests kill the server's client. */
void
store_debug_progress(struct store *s, int n, int (*fn)(void *), void *arg)
{
	if (s->db != NULL)
		sqlite3_progress_handler(s->db, n, fn, arg);
}

int
store_check(struct store *s, char *err, size_t errlen)
{
	return s->drv->check(s, err, errlen);
}

static int
store_sq_check(struct store *s, char *err, size_t errlen)
{
	static const char *checks[] = {
		"SELECT 'integrity: ' || integrity_check FROM"
		"  pragma_integrity_check WHERE integrity_check != 'ok'",
		"SELECT 'foreign key: ' || \"table\" || ' row ' || rowid FROM"
		"  pragma_foreign_key_check",
		"SELECT 'message ' || m.id || ' has ' || count(j.id) || ' jobs'"
		"  FROM message m LEFT JOIN job j ON j.message = m.id"
		"  GROUP BY m.id HAVING count(j.id) != 1",
		"SELECT 'message ' || m.id || ' has ' || count(d.id) ||"
		"  ' of its ' || m.ndeliveries || ' deliveries' FROM message m"
		"  LEFT JOIN delivery d ON d.message = m.id"
		"  GROUP BY m.id HAVING count(d.id) != m.ndeliveries",
		"SELECT 'job ' || id || ' without message' FROM job"
		"  WHERE message NOT IN (SELECT id FROM message)",
		"SELECT 'delivery ' || id || ' without message' FROM delivery"
		"  WHERE message NOT IN (SELECT id FROM message)",
	};
	sqlite3_stmt	*st;
	size_t		 i;
	int		 problems = 0, rc;

	if (errlen > 0)
		err[0] = '\0';
	for (i = 0; i < sizeof(checks) / sizeof(checks[0]); i++) {
		if (sqlite3_prepare_v2(s->db, checks[i], -1, &st, NULL) !=
		    SQLITE_OK) {
			snprintf(err, errlen, "check %zu: %s", i,
			    sqlite3_errmsg(s->db));
			return -1;
		}
		while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
			if (problems++ == 0)
				snprintf(err, errlen, "%s",
				    sqlite3_column_text(st, 0));
		}
		sqlite3_finalize(st);
		if (rc != SQLITE_DONE) {
			snprintf(err, errlen, "check %zu: %s", i,
			    sqlite3_errmsg(s->db));
			return -1;
		}
	}
	return problems;
}

