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
 * The SQLite store (core/store.h): numbered migrations, one table of
 * prepared statements, and the few multi-table operations in explicit
 * transactions. No other file of LiveMail holds SQL.
 */

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sqlite3.h>

#include "rand.h"
#include "store.h"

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
};

#define STORE_NMIGRATIONS \
	((int)(sizeof(store_migrations) / sizeof(store_migrations[0])))

enum store_q {
	Q_BEGIN,
	Q_COMMIT,
	Q_ROLLBACK,
	Q_GENERATION,
	Q_USER_ADD,
	Q_USER_GET,
	Q_USER_BY_MSISDN,
	Q_USER_BY_EMAIL,
	Q_USER_FLAGS,
	Q_USER_LIST,
	Q_CHAR_ADD,
	Q_CHAR_GET,
	Q_CHAR_MODEL,
	Q_CHAR_LIST,
	Q_CHAR_DELETE,
	Q_CHAR_ALL,
	Q_MSG_ADD,
	Q_MSG_GET,
	Q_MSG_GET_ID,
	Q_MSG_PROGRESS,
	Q_MSG_LIST,
	Q_MSG_DELETE,
	Q_JOB_ADD,
	Q_JOB_CLAIM,
	Q_JOB_DONE,
	Q_JOB_FAIL,
	Q_JOB_GET,
	Q_JOB_RENEW,
	Q_JOB_RELEASE,
	Q_JOB_COUNT,
	Q_DLV_ADD,
	Q_DLV_LIST,
	Q_MEDIA_PUT,
	Q_MEDIA_GET,
	Q_LOGIN_ADD,
	Q_LOGIN_GET,
	Q_LOGIN_DELETE,
	Q_LOGIN_PURGE,
	Q_SES_ADD,
	Q_SES_GET,
	Q_SES_DELETE,
	Q_SES_PURGE,
	Q_OTP_PUT,
	Q_OTP_GET,
	Q_OTP_TRY,
	Q_OTP_DELETE,
	Q_DEV_PUT,
	Q_DEV_GET,
	Q_MSG_INBOX,
	Q_MEDIA_STAT,
	Q_USER_PIN,
	Q_SES_FIND,
	Q_MO_FIND,
	Q_MO_ADD,
	Q_MO_DONE,
	Q_MO_COUNT,
	Q_MO_PENDING,
	Q_MT_ADD,
	Q_MT_GET,
	Q_MT_DUE,
	Q_MT_ATTEMPT,
	Q_MT_RESULT,
	Q_DLV_DUE,
	Q_DLV_ATTEMPT,
	Q_DLV_RESULT,
	Q_DLV_GET,
	Q_DLV_EXPIRE,
	Q_PART_ADD,
	Q_PART_FIND,
	Q_RCPT_ADD,
	Q_DLV_RECEIPT,
	Q_MT_RECEIPT,
	Q_BLOCK_SET,
	Q_BLOCK_CLEAR,
	Q_BLOCK_GET,
	Q_MAX
};

#define USER_COLS "id, ifnull(msisdn,''), ifnull(email,''), pin_hash, " \
	"pw_hash, verified, blocked, created"
#define CHAR_COLS "id, owner, name, public, model, mask, created"
#define MSG_COLS "id, token, ifnull(sender,0), ifnull(character,0), " \
	"recipient, text, voice, state, progress, reason, created, updated"
#define JOB_COLS "id, message, kind, state, attempts, lease_until, " \
	"worker, reason"
#define DLV_COLS "d.id, d.message, d.channel, d.address, d.state, " \
	"d.attempts, d.next_try, d.smsc_id, d.reason"
#define MO_COLS "id, dup_key, source, dest, via, text, state, received"
#define MT_COLS "id, kind, source, dest, text, ifnull(mo, 0), state, " \
	"attempts, next_try, smsc_id, reason, created"

static const char *store_sql[Q_MAX] = {
	[Q_BEGIN] = "BEGIN IMMEDIATE",
	[Q_COMMIT] = "COMMIT",
	[Q_ROLLBACK] = "ROLLBACK",
	[Q_GENERATION] = "SELECT value FROM generation WHERE id = 1",
	[Q_USER_ADD] = "INSERT INTO user (msisdn, email, pin_hash, pw_hash,"
	    " created) VALUES (?1, ?2, ?3, ?4, ?5)",
	[Q_USER_GET] = "SELECT " USER_COLS " FROM user WHERE id = ?1",
	[Q_USER_BY_MSISDN] = "SELECT " USER_COLS " FROM user"
	    " WHERE msisdn = ?1",
	[Q_USER_BY_EMAIL] = "SELECT " USER_COLS " FROM user"
	    " WHERE email = ?1",
	[Q_USER_FLAGS] = "UPDATE user SET verified = ?2, blocked = ?3"
	    " WHERE id = ?1",
	[Q_USER_LIST] = "SELECT " USER_COLS " FROM user ORDER BY id",
	[Q_CHAR_ADD] = "INSERT INTO character (owner, name, public, model,"
	    " mask, created) VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
	[Q_CHAR_GET] = "SELECT " CHAR_COLS " FROM character WHERE id = ?1",
	[Q_CHAR_MODEL] = "UPDATE character SET model = ?2, mask = ?3"
	    " WHERE id = ?1",
	[Q_CHAR_LIST] = "SELECT " CHAR_COLS " FROM character"
	    " WHERE public = 1 OR (?1 != 0 AND owner = ?1)"
	    " ORDER BY owner != ?1, name COLLATE NOCASE, id"
	    " LIMIT ?3 OFFSET ?2",
	[Q_CHAR_ALL] = "SELECT " CHAR_COLS " FROM character ORDER BY id",
	[Q_CHAR_DELETE] = "DELETE FROM character WHERE id = ?1"
	    " AND owner = ?2",
	[Q_MSG_ADD] = "INSERT INTO message (token, sender, character,"
	    " recipient, text, voice, created, updated)"
	    " VALUES (?1, nullif(?2, 0), ?3, ?4, ?5, ?6, ?7, ?7)",
	[Q_MSG_GET] = "SELECT " MSG_COLS " FROM message WHERE token = ?1",
	[Q_MSG_GET_ID] = "SELECT " MSG_COLS " FROM message WHERE id = ?1",
	[Q_MSG_PROGRESS] = "UPDATE message SET state = ?2, progress = ?3,"
	    " reason = ?4, updated = ?5 WHERE id = ?1",
	[Q_MSG_LIST] = "SELECT " MSG_COLS " FROM message WHERE sender = ?1"
	    " ORDER BY id DESC LIMIT ?3 OFFSET ?2",
	[Q_MSG_DELETE] = "DELETE FROM message WHERE id = ?1 AND sender = ?2",
	[Q_JOB_ADD] = "INSERT INTO job (message, kind, created, updated)"
	    " VALUES (?1, 'render', ?2, ?2)",
	[Q_JOB_CLAIM] = "UPDATE job SET state = 1, attempts = attempts + 1,"
	    " lease_until = ?1 + ?3, worker = ?2, updated = ?1"
	    " WHERE id = (SELECT id FROM job WHERE state = 0"
	    "   OR (state = 1 AND lease_until < ?1) ORDER BY id LIMIT 1)"
	    " RETURNING " JOB_COLS,
	[Q_JOB_DONE] = "UPDATE job SET state = 2, updated = ?2 WHERE id = ?1",
	[Q_JOB_FAIL] = "UPDATE job SET state = CASE WHEN attempts >= ?3"
	    " THEN 3 ELSE 0 END, reason = ?2, lease_until = 0, updated = ?4"
	    " WHERE id = ?1 RETURNING state, message",
	[Q_JOB_GET] = "SELECT " JOB_COLS " FROM job WHERE id = ?1",
	[Q_JOB_RENEW] = "UPDATE job SET lease_until = ?2 + ?3, updated = ?2"
	    " WHERE id = ?1 AND state = 1 AND worker = ?4",
	[Q_JOB_RELEASE] = "UPDATE job SET state = 0, lease_until = 0,"
	    " updated = ?2 WHERE state = 1 AND worker = ?1",
	[Q_JOB_COUNT] = "SELECT count(*) FROM job WHERE state = ?1",
	[Q_DLV_ADD] = "INSERT INTO delivery (message, channel, address,"
	    " updated) VALUES (?1, ?2, ?3, ?4)",
	[Q_DLV_LIST] = "SELECT " DLV_COLS " FROM delivery d"
	    " WHERE d.message = ?1 ORDER BY d.id",
	[Q_MEDIA_PUT] = "INSERT OR REPLACE INTO media (message, character,"
	    " kind, mime, etag, bytes, created)"
	    " VALUES (nullif(?1, 0), nullif(?2, 0), ?3, ?4, ?5, ?6, ?7)",
	[Q_MEDIA_GET] = "SELECT id, kind, mime, etag, bytes FROM media"
	    " WHERE ((?1 != 0 AND message = ?1) OR (?2 != 0 AND"
	    " character = ?2)) AND kind = ?3",
	[Q_LOGIN_ADD] = "INSERT INTO login (token, user, created, expires)"
	    " VALUES (?1, ?2, ?3, ?3 + ?4)",
	[Q_LOGIN_GET] = "SELECT l.user FROM login l JOIN user u"
	    " ON u.id = l.user WHERE l.token = ?1 AND l.expires > ?2"
	    " AND u.blocked = 0",
	[Q_LOGIN_DELETE] = "DELETE FROM login WHERE token = ?1",
	[Q_LOGIN_PURGE] = "DELETE FROM login WHERE expires <= ?1",
	[Q_SES_ADD] = "INSERT INTO session (token, user, kind, csrf, created,"
	    " expires) VALUES (?1, ?2, ?3, ?4, ?5, ?5 + ?6)",
	[Q_SES_GET] = "SELECT user, kind, csrf, expires FROM session"
	    " WHERE token = ?1 AND expires > ?2",
	[Q_SES_DELETE] = "DELETE FROM session WHERE token = ?1",
	[Q_SES_PURGE] = "DELETE FROM session WHERE expires <= ?1",
	[Q_OTP_PUT] = "INSERT OR REPLACE INTO otp (msisdn, code_hash, expires,"
	    " tries) VALUES (?1, ?2, ?3, 0)",
	[Q_OTP_GET] = "SELECT code_hash, expires, tries FROM otp"
	    " WHERE msisdn = ?1",
	[Q_OTP_TRY] = "UPDATE otp SET tries = tries + 1 WHERE msisdn = ?1",
	[Q_OTP_DELETE] = "DELETE FROM otp WHERE msisdn = ?1",
	[Q_DEV_PUT] = "INSERT OR REPLACE INTO device (msisdn, user_agent,"
	    " uaprof, accept, seen) VALUES (?1, ?2, ?3, ?4, ?5)",
	[Q_DEV_GET] = "SELECT user_agent, uaprof, accept, seen FROM device"
	    " WHERE msisdn = ?1",
	[Q_MSG_INBOX] = "SELECT " MSG_COLS " FROM message"
	    " WHERE recipient IN (?1, ?2) ORDER BY id DESC LIMIT ?4 OFFSET ?3",
	[Q_MEDIA_STAT] = "SELECT id, kind, mime, etag, length(bytes) FROM media"
	    " WHERE ((?1 != 0 AND message = ?1) OR (?2 != 0 AND"
	    " character = ?2)) AND kind = ?3",
	[Q_USER_PIN] = "UPDATE user SET pin_hash = ?2 WHERE id = ?1",
	[Q_SES_FIND] = "SELECT token, csrf, expires FROM session"
	    " WHERE user = ?1 AND kind = ?2 AND expires > ?3"
	    " ORDER BY expires DESC LIMIT 1",
	[Q_MO_FIND] = "SELECT id FROM mo WHERE dup_key = ?1"
	    " AND received > ?2 ORDER BY id LIMIT 1",
	[Q_MO_ADD] = "INSERT INTO mo (dup_key, source, dest, via, text,"
	    " received) VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
	[Q_MO_DONE] = "UPDATE mo SET state = 'done' WHERE id = ?1",
	[Q_MO_COUNT] = "SELECT count(*) FROM mo WHERE source = ?1"
	    " AND received >= ?2",
	[Q_MO_PENDING] = "SELECT " MO_COLS " FROM mo WHERE state = 'new'"
	    " ORDER BY id LIMIT ?1",
	[Q_MT_ADD] = "INSERT INTO mt (kind, source, dest, text, mo, created,"
	    " updated) VALUES (?1, ?2, ?3, ?4, nullif(?5, 0), ?6, ?6)",
	[Q_MT_GET] = "SELECT " MT_COLS " FROM mt WHERE id = ?1",
	[Q_MT_DUE] = "SELECT " MT_COLS " FROM mt"
	    " WHERE state IN ('waiting', 'sending') AND next_try <= ?1"
	    " ORDER BY next_try, id LIMIT ?2",
	[Q_MT_ATTEMPT] = "UPDATE mt SET state = 'sending',"
	    " attempts = attempts + 1, next_try = ?2 + ?3, updated = ?2"
	    " WHERE id = ?1 AND state IN ('waiting', 'sending')"
	    " AND next_try <= ?2",
	/* An OTP's code is forgotten once it is out (or never will be). */
	/* A receipt may beat the result: "sent" never undoes it (the
	   reason, a possible duplicate's, is still kept). */
	[Q_MT_RESULT] = "UPDATE mt SET state = CASE WHEN ?2 = 'sent' AND"
	    " state IN ('delivered', 'failed') THEN state ELSE ?2 END,"
	    " next_try = ?3, smsc_id = ?4, reason = ?5, updated = ?6,"
	    " text = CASE WHEN kind = 'otp' AND ?2 != 'waiting' THEN ''"
	    " ELSE text END WHERE id = ?1",
	/* A link has nothing to send: the sender passes it on. */
	[Q_DLV_DUE] = "SELECT " DLV_COLS " FROM delivery d"
	    " JOIN message m ON m.id = d.message"
	    " WHERE d.state IN ('waiting', 'sending') AND d.next_try <= ?1"
	    " AND m.state = 2 AND d.channel != 'link'"
	    " ORDER BY d.next_try, d.id LIMIT ?2",
	[Q_DLV_ATTEMPT] = "UPDATE delivery SET state = 'sending',"
	    " attempts = attempts + 1, next_try = ?2 + ?3, updated = ?2,"
	    " channel = coalesce(?4, channel)"
	    " WHERE id = ?1 AND state IN ('waiting', 'sending')"
	    " AND next_try <= ?2",
	[Q_DLV_RESULT] = "UPDATE delivery SET state = CASE WHEN ?2 = 'sent'"
	    " AND state IN ('delivered', 'failed') THEN state ELSE ?2 END,"
	    " next_try = ?3, smsc_id = ?4, reason = ?5, updated = ?6"
	    " WHERE id = ?1",
	[Q_DLV_GET] = "SELECT " DLV_COLS " FROM delivery d WHERE d.id = ?1",
	[Q_DLV_EXPIRE] = "UPDATE delivery SET state = 'failed',"
	    " reason = 'the message failed: ' || (SELECT reason FROM message"
	    "   WHERE id = delivery.message), updated = ?1"
	    " WHERE state IN ('waiting', 'sending') AND message IN"
	    " (SELECT id FROM message WHERE state = 3)",
	[Q_PART_ADD] = "INSERT OR REPLACE INTO part (smsc_id, delivery, mt)"
	    " VALUES (?1, nullif(?2, 0), nullif(?3, 0))",
	[Q_PART_FIND] = "SELECT ifnull(delivery, 0), ifnull(mt, 0) FROM part"
	    " WHERE smsc_id = ?1",
	[Q_RCPT_ADD] = "INSERT INTO receipt (delivery, mt, smsc_id, status,"
	    " final, text, received) VALUES (nullif(?1, 0), nullif(?2, 0),"
	    " ?3, ?4, ?5, ?6, ?7)",
	/* A receipt never undoes a final state. */
	[Q_DLV_RECEIPT] = "UPDATE delivery SET state = ?2,"
	    " reason = CASE WHEN ?3 = '' THEN reason ELSE ?3 END,"
	    " updated = ?4 WHERE id = ?1 AND state NOT IN"
	    " ('delivered', 'failed')",
	[Q_MT_RECEIPT] = "UPDATE mt SET state = ?2,"
	    " reason = CASE WHEN ?3 = '' THEN reason ELSE ?3 END,"
	    " updated = ?4, text = CASE WHEN kind = 'otp' THEN '' ELSE text"
	    " END WHERE id = ?1 AND state NOT IN"
	    " ('delivered', 'failed')",
	[Q_BLOCK_SET] = "INSERT OR REPLACE INTO blocked (msisdn, via, since)"
	    " VALUES (?1, ?2, ?3)",
	[Q_BLOCK_CLEAR] = "DELETE FROM blocked WHERE msisdn = ?1",
	[Q_BLOCK_GET] = "SELECT 1 FROM blocked WHERE msisdn = ?1",
};

struct store {
	sqlite3		*db;
	sqlite3_stmt	*q[Q_MAX];
	int		 tx;		/* in store_tx_begin()'s transaction */
	char		 err[512];
};

static int	store_fail(struct store *, const char *, ...)
		    __attribute__((format(printf, 2, 3)));

static int
store_fail(struct store *s, const char *fmt, ...)
{
	va_list	ap;
	int	n;

	va_start(ap, fmt);
	n = vsnprintf(s->err, sizeof(s->err), fmt, ap);
	va_end(ap);
	if (n >= 0 && (size_t)n < sizeof(s->err))
		snprintf(s->err + n, sizeof(s->err) - (size_t)n, ": %s",
		    sqlite3_errmsg(s->db));
	return -1;
}

/*
 * The loop of a list: step st, fill a row of type T with ROW and hand it
 * to cb until cb returns non-zero; -1 naming what when SQLite fails. A
 * macro so that every list keeps its typed callback. It returns.
 */
#define STORE_LIST(s, st, T, ROW, cb, arg, what) do {			\
	T	store_row_;						\
	int	store_rc_;						\
									\
	while ((store_rc_ = sqlite3_step(st)) == SQLITE_ROW) {		\
		ROW((st), &store_row_);					\
		if ((cb)((arg), &store_row_) != 0)			\
			break;						\
	}								\
	sqlite3_reset(st);						\
	if (store_rc_ != SQLITE_ROW && store_rc_ != SQLITE_DONE)	\
		return store_fail((s), "%s", (what));			\
	return 0;							\
} while (0)

static int64_t
store_now(void)
{
	return (int64_t)time(NULL);
}

static void
store_copy(char *dst, size_t len, const unsigned char *src)
{
	snprintf(dst, len, "%s", src ? (const char *)src : "");
}

/* Bind text, or NULL for a NULL or empty string where nullable. */
static void
store_bind_text(sqlite3_stmt *st, int i, const char *v, int nullable)
{
	if (v == NULL || (nullable && *v == '\0'))
		sqlite3_bind_null(st, i);
	else
		sqlite3_bind_text(st, i, v, -1, SQLITE_TRANSIENT);
}

static sqlite3_stmt *
store_q(struct store *s, enum store_q q)
{
	sqlite3_stmt	*st = s->q[q];

	sqlite3_reset(st);
	sqlite3_clear_bindings(st);
	return st;
}

/* Run a statement that returns no rows; 0, STORE_CONFLICT or -1. */
static int
store_exec(struct store *s, enum store_q q, sqlite3_stmt *st)
{
	int	rc = sqlite3_step(st);

	sqlite3_reset(st);
	if (rc == SQLITE_DONE || rc == SQLITE_ROW)
		return 0;
	if (rc == SQLITE_CONSTRAINT)
		return STORE_CONFLICT;
	return store_fail(s, "query %d", (int)q);
}

/*
 * A function's own transaction; inside the caller's (store_tx_begin())
 * it joins that one, and the caller commits or rolls back.
 */
static int
store_begin(struct store *s)
{
	if (s->tx)
		return sqlite3_exec(s->db, "SAVEPOINT store_fn", NULL, NULL,
		    NULL) == SQLITE_OK ? 0 : store_fail(s, "savepoint");
	return store_exec(s, Q_BEGIN, store_q(s, Q_BEGIN)) == 0 ? 0 : -1;
}

static int
store_commit(struct store *s)
{
	if (s->tx)
		return sqlite3_exec(s->db, "RELEASE store_fn", NULL, NULL,
		    NULL) == SQLITE_OK ? 0 : store_fail(s, "release");
	return store_exec(s, Q_COMMIT, store_q(s, Q_COMMIT)) == 0 ? 0 : -1;
}

static void
store_rollback(struct store *s)
{
	if (s->tx)
		(void)sqlite3_exec(s->db, "ROLLBACK TO store_fn;"
		    " RELEASE store_fn", NULL, NULL, NULL);
	else if (!sqlite3_get_autocommit(s->db))
		(void)store_exec(s, Q_ROLLBACK, store_q(s, Q_ROLLBACK));
}

int
store_tx_begin(struct store *s)
{
	if (s->tx) {
		snprintf(s->err, sizeof(s->err), "transaction already open");
		return -1;
	}
	if (store_exec(s, Q_BEGIN, store_q(s, Q_BEGIN)) != 0)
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
	if (!s->tx) {
		snprintf(s->err, sizeof(s->err), "no transaction open");
		return -1;
	}
	return sqlite3_exec(s->db, "SAVEPOINT store_mark", NULL, NULL,
	    NULL) == SQLITE_OK ? 0 : store_fail(s, "savepoint");
}

int
store_tx_unmark(struct store *s, int keep)
{
	if (sqlite3_exec(s->db, keep ? "RELEASE store_mark" :
	    "ROLLBACK TO store_mark; RELEASE store_mark", NULL, NULL,
	    NULL) != SQLITE_OK)
		return store_fail(s, keep ? "release" : "rollback to");
	return 0;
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
		    sqlite3_exec(s->db, pragma, NULL, NULL, &msg) != SQLITE_OK ||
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

struct store *
store_open_version(const char *path, int version, char *err, size_t errlen)
{
	struct store	*s;
	char		*msg = NULL;
	int		 i;

	if ((s = calloc(1, sizeof(*s))) == NULL) {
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
	/*
	 * WAL lets readers in other processes go on while one writes;
	 * synchronous=FULL makes every commit durable before we answer.
	 */
	if (sqlite3_exec(s->db, "PRAGMA journal_mode = WAL;"
	    "PRAGMA synchronous = FULL;"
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
		    SQLITE_PREPARE_PERSISTENT, &s->q[i], NULL) != SQLITE_OK) {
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

struct store *
store_open(const char *path, char *err, size_t errlen)
{
	return store_open_version(path, STORE_NMIGRATIONS, err, errlen);
}

void
store_close(struct store *s)
{
	int	i;

	if (s == NULL)
		return;
	for (i = 0; i < Q_MAX; i++)
		sqlite3_finalize(s->q[i]);
	sqlite3_close(s->db);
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
	return store_version_read(s);
}

int64_t
store_generation(struct store *s)
{
	sqlite3_stmt	*st = store_q(s, Q_GENERATION);
	int64_t		 v = -1;

	if (sqlite3_step(st) == SQLITE_ROW)
		v = sqlite3_column_int64(st, 0);
	sqlite3_reset(st);
	return v;
}

/* Users. */

static void
store_row_user(sqlite3_stmt *st, struct store_user *u)
{
	memset(u, 0, sizeof(*u));
	u->id = sqlite3_column_int64(st, 0);
	store_copy(u->msisdn, sizeof(u->msisdn), sqlite3_column_text(st, 1));
	store_copy(u->email, sizeof(u->email), sqlite3_column_text(st, 2));
	store_copy(u->pin_hash, sizeof(u->pin_hash),
	    sqlite3_column_text(st, 3));
	store_copy(u->pw_hash, sizeof(u->pw_hash), sqlite3_column_text(st, 4));
	u->verified = sqlite3_column_int(st, 5);
	u->blocked = sqlite3_column_int(st, 6);
	u->created = sqlite3_column_int64(st, 7);
}

int
store_user_add(struct store *s, const char *msisdn, const char *email,
    const char *pin_hash, const char *pw_hash, int64_t *id)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_ADD);
	int		 rv;

	if ((msisdn == NULL || *msisdn == '\0') &&
	    (email == NULL || *email == '\0')) {
		snprintf(s->err, sizeof(s->err), "user needs an MSISDN or "
		    "an e-mail address");
		return -1;
	}
	store_bind_text(st, 1, msisdn, 1);
	store_bind_text(st, 2, email, 1);
	store_bind_text(st, 3, pin_hash ? pin_hash : "", 0);
	store_bind_text(st, 4, pw_hash ? pw_hash : "", 0);
	sqlite3_bind_int64(st, 5, store_now());
	if ((rv = store_exec(s, Q_USER_ADD, st)) == STORE_CONFLICT)
		snprintf(s->err, sizeof(s->err), "user exists");
	if (rv == 0 && id != NULL)
		*id = sqlite3_last_insert_rowid(s->db);
	return rv;
}

static int
store_user_one(struct store *s, enum store_q q, sqlite3_stmt *st,
    struct store_user *u)
{
	int	rc = sqlite3_step(st), rv = 0;

	if (rc == SQLITE_ROW)
		store_row_user(st, u);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "query %d", (int)q);
	sqlite3_reset(st);
	return rv;
}

int
store_user_get(struct store *s, int64_t id, struct store_user *u)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_GET);

	sqlite3_bind_int64(st, 1, id);
	return store_user_one(s, Q_USER_GET, st, u);
}

int
store_user_by_msisdn(struct store *s, const char *msisdn,
    struct store_user *u)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_BY_MSISDN);

	store_bind_text(st, 1, msisdn, 0);
	return store_user_one(s, Q_USER_BY_MSISDN, st, u);
}

int
store_user_by_email(struct store *s, const char *email,
    struct store_user *u)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_BY_EMAIL);

	store_bind_text(st, 1, email, 0);
	return store_user_one(s, Q_USER_BY_EMAIL, st, u);
}

int
store_user_set_flags(struct store *s, int64_t id, int verified, int blocked)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_FLAGS);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int(st, 2, verified);
	sqlite3_bind_int(st, 3, blocked);
	if ((rv = store_exec(s, Q_USER_FLAGS, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_user_list(struct store *s, int (*cb)(void *, const struct store_user *),
    void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_USER_LIST);
	STORE_LIST(s, st, struct store_user, store_row_user, cb, arg,
	    "user list");
}

/* Characters. */

static void
store_row_character(sqlite3_stmt *st, struct store_character *c)
{
	memset(c, 0, sizeof(*c));
	c->id = sqlite3_column_int64(st, 0);
	c->owner = sqlite3_column_int64(st, 1);
	store_copy(c->name, sizeof(c->name), sqlite3_column_text(st, 2));
	c->public = sqlite3_column_int(st, 3);
	store_copy(c->model, sizeof(c->model), sqlite3_column_text(st, 4));
	store_copy(c->mask, sizeof(c->mask), sqlite3_column_text(st, 5));
	c->created = sqlite3_column_int64(st, 6);
}

int
store_character_add(struct store *s, struct store_character *c)
{
	sqlite3_stmt	*st = store_q(s, Q_CHAR_ADD);
	int		 rv;

	c->created = store_now();
	sqlite3_bind_int64(st, 1, c->owner);
	store_bind_text(st, 2, c->name, 0);
	sqlite3_bind_int(st, 3, c->public ? 1 : 0);
	store_bind_text(st, 4, c->model, 0);
	store_bind_text(st, 5, c->mask, 0);
	sqlite3_bind_int64(st, 6, c->created);
	if ((rv = store_exec(s, Q_CHAR_ADD, st)) == STORE_CONFLICT)
		snprintf(s->err, sizeof(s->err), "no such owner");
	if (rv == 0)
		c->id = sqlite3_last_insert_rowid(s->db);
	return rv;
}

int
store_character_get(struct store *s, int64_t id, struct store_character *c)
{
	sqlite3_stmt	*st = store_q(s, Q_CHAR_GET);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, id);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW)
		store_row_character(st, c);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "character get");
	sqlite3_reset(st);
	return rv;
}

int
store_character_set_model(struct store *s, int64_t id, const char *model,
    const char *mask)
{
	sqlite3_stmt	*st = store_q(s, Q_CHAR_MODEL);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	store_bind_text(st, 2, model, 0);
	store_bind_text(st, 3, mask, 0);
	if ((rv = store_exec(s, Q_CHAR_MODEL, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_character_list(struct store *s, int64_t viewer, int offset, int limit,
    int (*cb)(void *, const struct store_character *), void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_CHAR_LIST);

	sqlite3_bind_int64(st, 1, viewer);
	sqlite3_bind_int(st, 2, offset < 0 ? 0 : offset);
	sqlite3_bind_int(st, 3, limit <= 0 ? -1 : limit);
	STORE_LIST(s, st, struct store_character, store_row_character, cb, arg,
	    "character list");
}

int
store_character_list_all(struct store *s,
    int (*cb)(void *, const struct store_character *), void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_CHAR_ALL);
	STORE_LIST(s, st, struct store_character, store_row_character, cb, arg,
	    "character list");
}

int
store_character_delete(struct store *s, int64_t id, int64_t owner)
{
	sqlite3_stmt	*st = store_q(s, Q_CHAR_DELETE);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int64(st, 2, owner);
	if ((rv = store_exec(s, Q_CHAR_DELETE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_CONFLICT;
}

/* Messages. */

static void
store_row_message(sqlite3_stmt *st, struct store_message *m)
{
	memset(m, 0, sizeof(*m));
	m->id = sqlite3_column_int64(st, 0);
	store_copy(m->token, sizeof(m->token), sqlite3_column_text(st, 1));
	m->sender = sqlite3_column_int64(st, 2);
	m->character = sqlite3_column_int64(st, 3);
	store_copy(m->recipient, sizeof(m->recipient),
	    sqlite3_column_text(st, 4));
	store_copy(m->text, sizeof(m->text), sqlite3_column_text(st, 5));
	store_copy(m->voice, sizeof(m->voice), sqlite3_column_text(st, 6));
	m->state = (enum store_msg_state)sqlite3_column_int(st, 7);
	m->progress = sqlite3_column_int(st, 8);
	store_copy(m->reason, sizeof(m->reason), sqlite3_column_text(st, 9));
	m->created = sqlite3_column_int64(st, 10);
	m->updated = sqlite3_column_int64(st, 11);
}

int
store_message_submit(struct store *s, struct store_message *m,
    const struct store_delivery *d, size_t nd)
{
	sqlite3_stmt	*st;
	int64_t		 now = store_now();
	size_t		 i;
	int		 rv;

	if (rand_token(m->token, sizeof(m->token)) == -1) {
		snprintf(s->err, sizeof(s->err), "getrandom: %s",
		    strerror(errno));
		return -1;
	}
	if (store_begin(s) == -1)
		return -1;
	st = store_q(s, Q_MSG_ADD);
	store_bind_text(st, 1, m->token, 0);
	sqlite3_bind_int64(st, 2, m->sender);
	sqlite3_bind_int64(st, 3, m->character);
	store_bind_text(st, 4, m->recipient, 0);
	store_bind_text(st, 5, m->text, 0);
	store_bind_text(st, 6, m->voice, 0);
	sqlite3_bind_int64(st, 7, now);
	if ((rv = store_exec(s, Q_MSG_ADD, st)) != 0)
		goto fail;
	m->id = sqlite3_last_insert_rowid(s->db);
	m->state = STORE_MSG_QUEUED;
	m->progress = 0;
	m->created = m->updated = now;

	st = store_q(s, Q_JOB_ADD);
	sqlite3_bind_int64(st, 1, m->id);
	sqlite3_bind_int64(st, 2, now);
	if ((rv = store_exec(s, Q_JOB_ADD, st)) != 0)
		goto fail;

	for (i = 0; i < nd; i++) {
		st = store_q(s, Q_DLV_ADD);
		sqlite3_bind_int64(st, 1, m->id);
		store_bind_text(st, 2, d[i].channel, 0);
		store_bind_text(st, 3, d[i].address, 0);
		sqlite3_bind_int64(st, 4, now);
		if ((rv = store_exec(s, Q_DLV_ADD, st)) != 0)
			goto fail;
	}
	if (store_commit(s) == -1) {
		rv = -1;
		goto fail;
	}
	return 0;
fail:
	if (rv == STORE_CONFLICT)
		snprintf(s->err, sizeof(s->err), "message refused: no such "
		    "character or bad delivery channel");
	store_rollback(s);
	m->id = 0;
	return rv;
}

static int
store_message_one(struct store *s, sqlite3_stmt *st, struct store_message *m)
{
	int	rc = sqlite3_step(st), rv = 0;

	if (rc == SQLITE_ROW)
		store_row_message(st, m);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "message get");
	sqlite3_reset(st);
	return rv;
}

int
store_message_get(struct store *s, const char *token,
    struct store_message *m)
{
	sqlite3_stmt	*st = store_q(s, Q_MSG_GET);

	store_bind_text(st, 1, token, 0);
	return store_message_one(s, st, m);
}

int
store_message_get_id(struct store *s, int64_t id, struct store_message *m)
{
	sqlite3_stmt	*st = store_q(s, Q_MSG_GET_ID);

	sqlite3_bind_int64(st, 1, id);
	return store_message_one(s, st, m);
}

int
store_message_progress(struct store *s, int64_t id,
    enum store_msg_state state, int progress, const char *reason)
{
	sqlite3_stmt	*st = store_q(s, Q_MSG_PROGRESS);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int(st, 2, (int)state);
	sqlite3_bind_int(st, 3, progress);
	store_bind_text(st, 4, reason ? reason : "", 0);
	sqlite3_bind_int64(st, 5, store_now());
	if ((rv = store_exec(s, Q_MSG_PROGRESS, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_message_list(struct store *s, int64_t sender, int offset, int limit,
    int (*cb)(void *, const struct store_message *), void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_MSG_LIST);
	struct store_message	*m;
	int			 rc;

	if ((m = malloc(sizeof(*m))) == NULL) {
		snprintf(s->err, sizeof(s->err), "out of memory");
		return -1;
	}
	sqlite3_bind_int64(st, 1, sender);
	sqlite3_bind_int(st, 2, offset < 0 ? 0 : offset);
	sqlite3_bind_int(st, 3, limit <= 0 ? -1 : limit);
	while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
		store_row_message(st, m);
		if (cb(arg, m) != 0)
			break;
	}
	sqlite3_reset(st);
	free(m);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(s, "message list");
	return 0;
}

int
store_message_delete(struct store *s, int64_t id, int64_t owner)
{
	sqlite3_stmt	*st = store_q(s, Q_MSG_DELETE);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int64(st, 2, owner);
	if ((rv = store_exec(s, Q_MSG_DELETE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_CONFLICT;
}

/* Media. */

int
store_media_put(struct store *s, int64_t message, int64_t character,
    const char *kind, const char *mime, const void *bytes, size_t len)
{
	sqlite3_stmt	*st = store_q(s, Q_MEDIA_PUT);
	char		 etag[STORE_TOKEN_MAX];
	int		 rv;

	if ((message == 0) == (character == 0) || len > 64 * 1024 * 1024) {
		snprintf(s->err, sizeof(s->err), "media needs one owner and "
		    "at most 64 MiB");
		return -1;
	}
	/* A fresh random ETag per version: cheap and never reused. */
	if (rand_token(etag, sizeof(etag)) == -1) {
		snprintf(s->err, sizeof(s->err), "getrandom failed");
		return -1;
	}
	sqlite3_bind_int64(st, 1, message);
	sqlite3_bind_int64(st, 2, character);
	store_bind_text(st, 3, kind, 0);
	store_bind_text(st, 4, mime, 0);
	store_bind_text(st, 5, etag, 0);
	sqlite3_bind_blob64(st, 6, len ? bytes : "", (sqlite3_uint64)len,
	    SQLITE_STATIC);
	sqlite3_bind_int64(st, 7, store_now());
	rv = store_exec(s, Q_MEDIA_PUT, st);
	sqlite3_clear_bindings(st);
	if (rv == STORE_CONFLICT)
		snprintf(s->err, sizeof(s->err), "no such message or "
		    "character");
	return rv;
}

int
store_media_get(struct store *s, int64_t message, int64_t character,
    const char *kind, struct store_media *md)
{
	sqlite3_stmt	*st = store_q(s, Q_MEDIA_GET);
	const void	*blob;
	int		 rc, rv = 0;

	memset(md, 0, sizeof(*md));
	sqlite3_bind_int64(st, 1, message);
	sqlite3_bind_int64(st, 2, character);
	store_bind_text(st, 3, kind, 0);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		md->id = sqlite3_column_int64(st, 0);
		store_copy(md->kind, sizeof(md->kind),
		    sqlite3_column_text(st, 1));
		store_copy(md->mime, sizeof(md->mime),
		    sqlite3_column_text(st, 2));
		store_copy(md->etag, sizeof(md->etag),
		    sqlite3_column_text(st, 3));
		blob = sqlite3_column_blob(st, 4);
		md->len = (size_t)sqlite3_column_bytes(st, 4);
		if ((md->bytes = malloc(md->len ? md->len : 1)) == NULL)
			rv = -1;
		else if (md->len)
			memcpy(md->bytes, blob, md->len);
	} else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "media get");
	sqlite3_reset(st);
	return rv;
}

void
store_media_free(struct store_media *md)
{
	free(md->bytes);
	md->bytes = NULL;
	md->len = 0;
}

/* Jobs. */

static void
store_row_job(sqlite3_stmt *st, struct store_job *j)
{
	memset(j, 0, sizeof(*j));
	j->id = sqlite3_column_int64(st, 0);
	j->message = sqlite3_column_int64(st, 1);
	store_copy(j->kind, sizeof(j->kind), sqlite3_column_text(st, 2));
	j->state = (enum store_job_state)sqlite3_column_int(st, 3);
	j->attempts = sqlite3_column_int(st, 4);
	j->lease_until = sqlite3_column_int64(st, 5);
	store_copy(j->worker, sizeof(j->worker), sqlite3_column_text(st, 6));
	store_copy(j->reason, sizeof(j->reason), sqlite3_column_text(st, 7));
}

int
store_job_claim(struct store *s, const char *worker, int lease,
    struct store_job *j)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_CLAIM);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, store_now());
	store_bind_text(st, 2, worker, 0);
	sqlite3_bind_int(st, 3, lease);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW)
		store_row_job(st, j);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "job claim");
	/* Stepping to the end commits the implicit transaction. */
	while (rc == SQLITE_ROW)
		rc = sqlite3_step(st);
	sqlite3_reset(st);
	return rv;
}

int
store_job_done(struct store *s, int64_t job)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_DONE);
	int		 rv;

	sqlite3_bind_int64(st, 1, job);
	sqlite3_bind_int64(st, 2, store_now());
	if ((rv = store_exec(s, Q_JOB_DONE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_job_fail(struct store *s, int64_t job, const char *reason,
    int max_attempts)
{
	sqlite3_stmt	*st;
	int64_t		 message = 0;
	int		 rc, state = -1;

	if (store_begin(s) == -1)
		return -1;
	st = store_q(s, Q_JOB_FAIL);
	sqlite3_bind_int64(st, 1, job);
	store_bind_text(st, 2, reason, 0);
	sqlite3_bind_int(st, 3, max_attempts);
	sqlite3_bind_int64(st, 4, store_now());
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		state = sqlite3_column_int(st, 0);
		message = sqlite3_column_int64(st, 1);
		while (rc == SQLITE_ROW)
			rc = sqlite3_step(st);
	}
	sqlite3_reset(st);
	if (rc != SQLITE_DONE) {
		store_fail(s, "job fail");
		store_rollback(s);
		return -1;
	}
	if (state == -1) {
		store_rollback(s);
		return STORE_NOTFOUND;
	}
	if (state == STORE_JOB_FAILED &&
	    store_message_progress(s, message, STORE_MSG_FAILED, 0,
	    reason) == -1) {
		store_rollback(s);
		return -1;
	}
	if (state == STORE_JOB_QUEUED &&
	    store_message_progress(s, message, STORE_MSG_QUEUED, 0, "") == -1) {
		store_rollback(s);
		return -1;
	}
	return store_commit(s);
}

int
store_job_renew(struct store *s, int64_t job, const char *worker, int lease)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_RENEW);
	int		 rv;

	sqlite3_bind_int64(st, 1, job);
	sqlite3_bind_int64(st, 2, store_now());
	sqlite3_bind_int(st, 3, lease);
	store_bind_text(st, 4, worker, 0);
	if ((rv = store_exec(s, Q_JOB_RENEW, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_CONFLICT;
}

int
store_job_release(struct store *s, const char *worker)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_RELEASE);
	int		 rv;

	store_bind_text(st, 1, worker, 0);
	sqlite3_bind_int64(st, 2, store_now());
	if ((rv = store_exec(s, Q_JOB_RELEASE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db);
}

int
store_job_complete(struct store *s, int64_t job)
{
	struct store_job	j;
	int			rv;

	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_job_get(s, job, &j)) != 0 ||
	    (rv = store_job_done(s, job)) != 0 ||
	    (rv = store_message_progress(s, j.message, STORE_MSG_READY, 100,
	    "")) != 0) {
		store_rollback(s);
		return rv;
	}
	return store_commit(s);
}

int
store_job_count(struct store *s, enum store_job_state state)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_COUNT);
	int		 n = -1;

	sqlite3_bind_int(st, 1, (int)state);
	if (sqlite3_step(st) == SQLITE_ROW)
		n = sqlite3_column_int(st, 0);
	sqlite3_reset(st);
	return n;
}

int
store_job_get(struct store *s, int64_t job, struct store_job *j)
{
	sqlite3_stmt	*st = store_q(s, Q_JOB_GET);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, job);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW)
		store_row_job(st, j);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "job get");
	sqlite3_reset(st);
	return rv;
}

/* Deliveries. */

static void
store_row_delivery(sqlite3_stmt *st, struct store_delivery *d)
{
	memset(d, 0, sizeof(*d));
	d->id = sqlite3_column_int64(st, 0);
	d->message = sqlite3_column_int64(st, 1);
	store_copy(d->channel, sizeof(d->channel), sqlite3_column_text(st, 2));
	store_copy(d->address, sizeof(d->address), sqlite3_column_text(st, 3));
	store_copy(d->state, sizeof(d->state), sqlite3_column_text(st, 4));
	d->attempts = sqlite3_column_int(st, 5);
	d->next_try = sqlite3_column_int64(st, 6);
	store_copy(d->smsc_id, sizeof(d->smsc_id), sqlite3_column_text(st, 7));
	store_copy(d->reason, sizeof(d->reason), sqlite3_column_text(st, 8));
}

int
store_delivery_list(struct store *s, int64_t message,
    int (*cb)(void *, const struct store_delivery *), void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_DLV_LIST);

	sqlite3_bind_int64(st, 1, message);
	STORE_LIST(s, st, struct store_delivery, store_row_delivery, cb, arg,
	    "delivery list");
}

void
store_debug_progress(struct store *s, int n, int (*fn)(void *), void *arg)
{
	sqlite3_progress_handler(s->db, n, fn, arg);
}

int
store_check(struct store *s, char *err, size_t errlen)
{
	static const char *checks[] = {
		"SELECT 'integrity: ' || integrity_check FROM"
		"  pragma_integrity_check WHERE integrity_check != 'ok'",
		"SELECT 'foreign key: ' || \"table\" || ' row ' || rowid FROM"
		"  pragma_foreign_key_check",
		"SELECT 'message ' || m.id || ' has ' || count(j.id) || ' jobs'"
		"  FROM message m LEFT JOIN job j ON j.message = m.id"
		"  GROUP BY m.id HAVING count(j.id) != 1",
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

/* Login tokens. */

int
store_login_add(struct store *s, int64_t user, int ttl, char *token,
    size_t len)
{
	sqlite3_stmt	*st = store_q(s, Q_LOGIN_ADD);
	int		 rv;

	if (len < STORE_TOKEN_MAX || ttl <= 0) {
		snprintf(s->err, sizeof(s->err), "bad login token arguments");
		return -1;
	}
	if (rand_token(token, len) == -1) {
		snprintf(s->err, sizeof(s->err), "getrandom: %s",
		    strerror(errno));
		return -1;
	}
	store_bind_text(st, 1, token, 0);
	sqlite3_bind_int64(st, 2, user);
	sqlite3_bind_int64(st, 3, store_now());
	sqlite3_bind_int(st, 4, ttl);
	if ((rv = store_exec(s, Q_LOGIN_ADD, st)) == STORE_CONFLICT)
		snprintf(s->err, sizeof(s->err), "no such user");
	if (rv != 0)
		token[0] = '\0';
	return rv;
}

int
store_login_get(struct store *s, const char *token, int64_t *user)
{
	sqlite3_stmt	*st = store_q(s, Q_LOGIN_GET);
	int		 rc, rv = 0;

	store_bind_text(st, 1, token, 0);
	sqlite3_bind_int64(st, 2, store_now());
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW)
		*user = sqlite3_column_int64(st, 0);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "login get");
	sqlite3_reset(st);
	return rv;
}

int
store_login_delete(struct store *s, const char *token)
{
	sqlite3_stmt	*st = store_q(s, Q_LOGIN_DELETE);
	int		 rv;

	store_bind_text(st, 1, token, 0);
	if ((rv = store_exec(s, Q_LOGIN_DELETE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_login_purge(struct store *s)
{
	sqlite3_stmt	*st = store_q(s, Q_LOGIN_PURGE);
	int		 rv;

	sqlite3_bind_int64(st, 1, store_now());
	if ((rv = store_exec(s, Q_LOGIN_PURGE, st)) != 0)
		return rv;
	return sqlite3_changes(s->db);
}

/* Sessions. */

int
store_session_add(struct store *s, const char *token, int64_t user,
    const char *kind, const char *csrf, int ttl)
{
	sqlite3_stmt	*st = store_q(s, Q_SES_ADD);

	store_bind_text(st, 1, token, 0);
	sqlite3_bind_int64(st, 2, user);
	store_bind_text(st, 3, kind, 0);
	store_bind_text(st, 4, csrf ? csrf : "", 0);
	sqlite3_bind_int64(st, 5, store_now());
	sqlite3_bind_int(st, 6, ttl);
	return store_exec(s, Q_SES_ADD, st);
}

int
store_session_get(struct store *s, const char *token,
    struct store_session *ses)
{
	sqlite3_stmt	*st = store_q(s, Q_SES_GET);
	int		 rc, rv = 0;

	store_bind_text(st, 1, token, 0);
	sqlite3_bind_int64(st, 2, store_now());
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		memset(ses, 0, sizeof(*ses));
		snprintf(ses->token, sizeof(ses->token), "%s", token);
		ses->user = sqlite3_column_int64(st, 0);
		store_copy(ses->kind, sizeof(ses->kind),
		    sqlite3_column_text(st, 1));
		store_copy(ses->csrf, sizeof(ses->csrf),
		    sqlite3_column_text(st, 2));
		ses->expires = sqlite3_column_int64(st, 3);
	} else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "session get");
	sqlite3_reset(st);
	return rv;
}

int
store_session_delete(struct store *s, const char *token)
{
	sqlite3_stmt	*st = store_q(s, Q_SES_DELETE);

	store_bind_text(st, 1, token, 0);
	return store_exec(s, Q_SES_DELETE, st);
}

int
store_session_purge(struct store *s)
{
	sqlite3_stmt	*st = store_q(s, Q_SES_PURGE);

	sqlite3_bind_int64(st, 1, store_now());
	return store_exec(s, Q_SES_PURGE, st);
}

/* One-time codes. */

int
store_otp_put(struct store *s, const char *msisdn, const char *code_hash,
    int ttl)
{
	sqlite3_stmt	*st = store_q(s, Q_OTP_PUT);

	store_bind_text(st, 1, msisdn, 0);
	store_bind_text(st, 2, code_hash, 0);
	sqlite3_bind_int64(st, 3, store_now() + ttl);
	return store_exec(s, Q_OTP_PUT, st);
}

int
store_otp_get(struct store *s, const char *msisdn, char *code_hash,
    size_t len, int *tries)
{
	sqlite3_stmt	*st = store_q(s, Q_OTP_GET);
	int		 rc, rv = 0;

	store_bind_text(st, 1, msisdn, 0);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW && sqlite3_column_int64(st, 1) > store_now()) {
		store_copy(code_hash, len, sqlite3_column_text(st, 0));
		*tries = sqlite3_column_int(st, 2);
	} else if (rc == SQLITE_ROW || rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "otp get");
	sqlite3_reset(st);
	if (rv == 0) {
		st = store_q(s, Q_OTP_TRY);
		store_bind_text(st, 1, msisdn, 0);
		rv = store_exec(s, Q_OTP_TRY, st);
	}
	return rv;
}

int
store_otp_delete(struct store *s, const char *msisdn)
{
	sqlite3_stmt	*st = store_q(s, Q_OTP_DELETE);

	store_bind_text(st, 1, msisdn, 0);
	return store_exec(s, Q_OTP_DELETE, st);
}

/* Devices. */

int
store_device_put(struct store *s, const char *msisdn,
    const struct store_device *d)
{
	sqlite3_stmt	*st = store_q(s, Q_DEV_PUT);

	store_bind_text(st, 1, msisdn, 0);
	store_bind_text(st, 2, d->user_agent, 0);
	store_bind_text(st, 3, d->uaprof, 0);
	store_bind_text(st, 4, d->accept, 0);
	sqlite3_bind_int64(st, 5, store_now());
	return store_exec(s, Q_DEV_PUT, st);
}

int
store_device_get(struct store *s, const char *msisdn, struct store_device *d)
{
	sqlite3_stmt	*st = store_q(s, Q_DEV_GET);
	int		 rc, rv = 0;

	store_bind_text(st, 1, msisdn, 0);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		memset(d, 0, sizeof(*d));
		store_copy(d->user_agent, sizeof(d->user_agent),
		    sqlite3_column_text(st, 0));
		store_copy(d->uaprof, sizeof(d->uaprof),
		    sqlite3_column_text(st, 1));
		store_copy(d->accept, sizeof(d->accept),
		    sqlite3_column_text(st, 2));
		d->seen = sqlite3_column_int64(st, 3);
	} else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "device get");
	sqlite3_reset(st);
	return rv;
}

/* Queries of the web and WAP front end. */

int
store_message_inbox(struct store *s, const char *msisdn, const char *email,
    int offset, int limit, int (*cb)(void *, const struct store_message *),
    void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_MSG_INBOX);
	struct store_message	*m;
	char			 lower[STORE_EMAIL_MAX + 1];
	size_t			 i;
	int			 rc;

	/* "" matches no message: recipients are never empty. */
	snprintf(lower, sizeof(lower), "%s", email ? email : "");
	for (i = 0; lower[i] != '\0'; i++)
		if (lower[i] >= 'A' && lower[i] <= 'Z')
			lower[i] = (char)(lower[i] - 'A' + 'a');
	if ((m = malloc(sizeof(*m))) == NULL) {
		snprintf(s->err, sizeof(s->err), "out of memory");
		return -1;
	}
	store_bind_text(st, 1, msisdn && *msisdn ? msisdn : "", 0);
	store_bind_text(st, 2, lower, 0);
	sqlite3_bind_int(st, 3, offset < 0 ? 0 : offset);
	sqlite3_bind_int(st, 4, limit <= 0 ? -1 : limit);
	while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
		store_row_message(st, m);
		if (cb(arg, m) != 0)
			break;
	}
	sqlite3_reset(st);
	free(m);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(s, "message inbox");
	return 0;
}

int
store_media_stat(struct store *s, int64_t message, int64_t character,
    const char *kind, struct store_media *md)
{
	sqlite3_stmt	*st = store_q(s, Q_MEDIA_STAT);
	int		 rc, rv = 0;

	memset(md, 0, sizeof(*md));
	sqlite3_bind_int64(st, 1, message);
	sqlite3_bind_int64(st, 2, character);
	store_bind_text(st, 3, kind, 0);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		md->id = sqlite3_column_int64(st, 0);
		store_copy(md->kind, sizeof(md->kind),
		    sqlite3_column_text(st, 1));
		store_copy(md->mime, sizeof(md->mime),
		    sqlite3_column_text(st, 2));
		store_copy(md->etag, sizeof(md->etag),
		    sqlite3_column_text(st, 3));
		md->len = (size_t)sqlite3_column_int64(st, 4);
	} else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "media stat");
	sqlite3_reset(st);
	return rv;
}

int
store_user_set_pin(struct store *s, int64_t id, const char *pin_hash)
{
	sqlite3_stmt	*st = store_q(s, Q_USER_PIN);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	store_bind_text(st, 2, pin_hash, 0);
	if ((rv = store_exec(s, Q_USER_PIN, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_NOTFOUND;
}

int
store_session_find(struct store *s, int64_t user, const char *kind,
    struct store_session *ses)
{
	sqlite3_stmt	*st = store_q(s, Q_SES_FIND);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, user);
	store_bind_text(st, 2, kind, 0);
	sqlite3_bind_int64(st, 3, store_now());
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		memset(ses, 0, sizeof(*ses));
		store_copy(ses->token, sizeof(ses->token),
		    sqlite3_column_text(st, 0));
		ses->user = user;
		snprintf(ses->kind, sizeof(ses->kind), "%s", kind);
		store_copy(ses->csrf, sizeof(ses->csrf),
		    sqlite3_column_text(st, 1));
		ses->expires = sqlite3_column_int64(st, 2);
	} else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "session find");
	sqlite3_reset(st);
	return rv;
}

/* Carrier: MOs, MTs, the outbound queues, receipts, the block list. */

static void
store_row_mo(sqlite3_stmt *st, struct store_mo *mo)
{
	memset(mo, 0, sizeof(*mo));
	mo->id = sqlite3_column_int64(st, 0);
	store_copy(mo->dup_key, sizeof(mo->dup_key), sqlite3_column_text(st, 1));
	store_copy(mo->source, sizeof(mo->source), sqlite3_column_text(st, 2));
	store_copy(mo->dest, sizeof(mo->dest), sqlite3_column_text(st, 3));
	store_copy(mo->via, sizeof(mo->via), sqlite3_column_text(st, 4));
	store_copy(mo->text, sizeof(mo->text), sqlite3_column_text(st, 5));
	store_copy(mo->state, sizeof(mo->state), sqlite3_column_text(st, 6));
	mo->received = sqlite3_column_int64(st, 7);
}

static void
store_row_mt(sqlite3_stmt *st, struct store_mt *mt)
{
	memset(mt, 0, sizeof(*mt));
	mt->id = sqlite3_column_int64(st, 0);
	store_copy(mt->kind, sizeof(mt->kind), sqlite3_column_text(st, 1));
	store_copy(mt->source, sizeof(mt->source), sqlite3_column_text(st, 2));
	store_copy(mt->dest, sizeof(mt->dest), sqlite3_column_text(st, 3));
	store_copy(mt->text, sizeof(mt->text), sqlite3_column_text(st, 4));
	mt->mo = sqlite3_column_int64(st, 5);
	store_copy(mt->state, sizeof(mt->state), sqlite3_column_text(st, 6));
	mt->attempts = sqlite3_column_int(st, 7);
	mt->next_try = sqlite3_column_int64(st, 8);
	store_copy(mt->smsc_id, sizeof(mt->smsc_id),
	    sqlite3_column_text(st, 9));
	store_copy(mt->reason, sizeof(mt->reason), sqlite3_column_text(st, 10));
	mt->created = sqlite3_column_int64(st, 11);
}

int
store_mo_add(struct store *s, struct store_mo *mo, int window)
{
	sqlite3_stmt	*st;
	int64_t		 now = store_now();
	int		 rc, rv;

	/* The look-up and the insert under one write lock: no twins. */
	if (store_begin(s) == -1)
		return -1;
	st = store_q(s, Q_MO_FIND);
	store_bind_text(st, 1, mo->dup_key, 0);
	sqlite3_bind_int64(st, 2, now - window);
	rc = sqlite3_step(st);
	if (rc == SQLITE_ROW) {
		mo->id = sqlite3_column_int64(st, 0);
		sqlite3_reset(st);
		store_rollback(s);
		return STORE_CONFLICT;
	}
	sqlite3_reset(st);
	if (rc != SQLITE_DONE) {
		rv = store_fail(s, "mo find");
		goto fail;
	}
	st = store_q(s, Q_MO_ADD);
	store_bind_text(st, 1, mo->dup_key, 0);
	store_bind_text(st, 2, mo->source, 0);
	store_bind_text(st, 3, mo->dest, 0);
	store_bind_text(st, 4, mo->via, 0);
	store_bind_text(st, 5, mo->text, 0);
	sqlite3_bind_int64(st, 6, now);
	if ((rv = store_exec(s, Q_MO_ADD, st)) != 0)
		goto fail;
	mo->id = sqlite3_last_insert_rowid(s->db);
	mo->received = now;
	snprintf(mo->state, sizeof(mo->state), "new");
	if (store_commit(s) == -1) {
		rv = -1;
		goto fail;
	}
	return 0;
fail:
	store_rollback(s);
	return rv == STORE_CONFLICT ? -1 : rv;
}

int
store_mo_done(struct store *s, int64_t id)
{
	sqlite3_stmt	*st = store_q(s, Q_MO_DONE);

	sqlite3_bind_int64(st, 1, id);
	return store_exec(s, Q_MO_DONE, st);
}

int
store_mo_count(struct store *s, const char *source, int64_t since)
{
	sqlite3_stmt	*st = store_q(s, Q_MO_COUNT);
	int		 n = -1;

	store_bind_text(st, 1, source, 0);
	sqlite3_bind_int64(st, 2, since);
	if (sqlite3_step(st) == SQLITE_ROW)
		n = sqlite3_column_int(st, 0);
	else
		store_fail(s, "mo count");
	sqlite3_reset(st);
	return n;
}

int
store_mo_pending(struct store *s, int limit,
    int (*cb)(void *, const struct store_mo *), void *arg)
{
	sqlite3_stmt	*st = store_q(s, Q_MO_PENDING);

	sqlite3_bind_int(st, 1, limit);
	STORE_LIST(s, st, struct store_mo, store_row_mo, cb, arg,
	    "mo pending");
}

int
store_mt_add(struct store *s, struct store_mt *mt)
{
	sqlite3_stmt	*st = store_q(s, Q_MT_ADD);
	int64_t		 now = store_now();
	int		 rv;

	store_bind_text(st, 1, mt->kind, 0);
	store_bind_text(st, 2, mt->source, 0);
	store_bind_text(st, 3, mt->dest, 0);
	store_bind_text(st, 4, mt->text, 0);
	sqlite3_bind_int64(st, 5, mt->mo);
	sqlite3_bind_int64(st, 6, now);
	if ((rv = store_exec(s, Q_MT_ADD, st)) != 0) {
		if (rv == STORE_CONFLICT)
			snprintf(s->err, sizeof(s->err), "MT refused: kind "
			    "\"%s\" or its MO is unknown", mt->kind);
		return rv;
	}
	mt->id = sqlite3_last_insert_rowid(s->db);
	mt->created = now;
	snprintf(mt->state, sizeof(mt->state), "waiting");
	return 0;
}

int
store_mt_get(struct store *s, int64_t id, struct store_mt *mt)
{
	sqlite3_stmt	*st = store_q(s, Q_MT_GET);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, id);
	if ((rc = sqlite3_step(st)) == SQLITE_ROW)
		store_row_mt(st, mt);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "mt get");
	sqlite3_reset(st);
	return rv;
}

int
store_mt_due(struct store *s, int64_t now, int limit,
    int (*cb)(void *, const struct store_mt *), void *arg)
{
	sqlite3_stmt	*st = store_q(s, Q_MT_DUE);

	sqlite3_bind_int64(st, 1, now);
	sqlite3_bind_int(st, 2, limit);
	STORE_LIST(s, st, struct store_mt, store_row_mt, cb, arg,
	    "mt due");
}

/* An UPDATE that must touch one row: 0, STORE_CONFLICT if none, -1. */
static int
store_exec_one(struct store *s, enum store_q q, sqlite3_stmt *st)
{
	int	rv;

	if ((rv = store_exec(s, q, st)) != 0)
		return rv;
	return sqlite3_changes(s->db) == 1 ? 0 : STORE_CONFLICT;
}

int
store_mt_attempt(struct store *s, int64_t id, int lease)
{
	sqlite3_stmt	*st = store_q(s, Q_MT_ATTEMPT);

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int64(st, 2, store_now());
	sqlite3_bind_int(st, 3, lease);
	return store_exec_one(s, Q_MT_ATTEMPT, st);
}

static int
store_result(struct store *s, enum store_q q, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	sqlite3_stmt	*st = store_q(s, q);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	store_bind_text(st, 2, state, 0);
	sqlite3_bind_int64(st, 3, next_try);
	store_bind_text(st, 4, smsc_id ? smsc_id : "", 0);
	store_bind_text(st, 5, reason ? reason : "", 0);
	sqlite3_bind_int64(st, 6, store_now());
	rv = store_exec_one(s, q, st);
	return rv == STORE_CONFLICT ? STORE_NOTFOUND : rv;
}

int
store_mt_result(struct store *s, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	return store_result(s, Q_MT_RESULT, id, state, next_try, smsc_id,
	    reason);
}

int
store_delivery_due(struct store *s, int64_t now, int limit,
    int (*cb)(void *, const struct store_delivery *), void *arg)
{
	sqlite3_stmt		*st = store_q(s, Q_DLV_DUE);

	sqlite3_bind_int64(st, 1, now);
	sqlite3_bind_int(st, 2, limit);
	STORE_LIST(s, st, struct store_delivery, store_row_delivery, cb, arg,
	    "delivery due");
}

int
store_delivery_attempt(struct store *s, int64_t id, const char *channel,
    int lease)
{
	sqlite3_stmt	*st = store_q(s, Q_DLV_ATTEMPT);
	int		 rv;

	sqlite3_bind_int64(st, 1, id);
	sqlite3_bind_int64(st, 2, store_now());
	sqlite3_bind_int(st, 3, lease);
	store_bind_text(st, 4, channel, 1);
	/* A constraint here is the channel's CHECK: a bad name. */
	if ((rv = store_exec_one(s, Q_DLV_ATTEMPT, st)) == STORE_CONFLICT &&
	    sqlite3_errcode(s->db) == SQLITE_CONSTRAINT)
		return store_fail(s, "delivery channel \"%s\"", channel);
	return rv;
}

int
store_delivery_result(struct store *s, int64_t id, const char *state,
    int64_t next_try, const char *smsc_id, const char *reason)
{
	return store_result(s, Q_DLV_RESULT, id, state, next_try, smsc_id,
	    reason);
}

int
store_delivery_get(struct store *s, int64_t id, struct store_delivery *d)
{
	sqlite3_stmt	*st = store_q(s, Q_DLV_GET);
	int		 rc, rv = 0;

	sqlite3_bind_int64(st, 1, id);
	if ((rc = sqlite3_step(st)) == SQLITE_ROW)
		store_row_delivery(st, d);
	else if (rc == SQLITE_DONE)
		rv = STORE_NOTFOUND;
	else
		rv = store_fail(s, "delivery get");
	sqlite3_reset(st);
	return rv;
}

int
store_delivery_expire(struct store *s)
{
	sqlite3_stmt	*st = store_q(s, Q_DLV_EXPIRE);

	sqlite3_bind_int64(st, 1, store_now());
	if (store_exec(s, Q_DLV_EXPIRE, st) != 0)
		return -1;
	return sqlite3_changes(s->db);
}

int
store_part_add(struct store *s, const char *smsc_id, int64_t delivery,
    int64_t mt)
{
	sqlite3_stmt	*st = store_q(s, Q_PART_ADD);

	store_bind_text(st, 1, smsc_id, 0);
	sqlite3_bind_int64(st, 2, delivery);
	sqlite3_bind_int64(st, 3, mt);
	return store_exec(s, Q_PART_ADD, st);
}

int
store_receipt_add(struct store *s, const char *smsc_id, int64_t delivery,
    int64_t mt, const char *status, int final, int delivered,
    const char *text)
{
	sqlite3_stmt	*st;
	int64_t		 now = store_now();
	int		 rc, rv, found;

	if (store_begin(s) == -1)
		return -1;
	if (delivery == 0 && mt == 0 && smsc_id != NULL && *smsc_id != '\0') {
		st = store_q(s, Q_PART_FIND);
		store_bind_text(st, 1, smsc_id, 0);
		if ((rc = sqlite3_step(st)) == SQLITE_ROW) {
			delivery = sqlite3_column_int64(st, 0);
			mt = sqlite3_column_int64(st, 1);
		}
		sqlite3_reset(st);
		if (rc != SQLITE_ROW && rc != SQLITE_DONE) {
			rv = store_fail(s, "part find");
			goto fail;
		}
	}
	/* An id of ours that is gone (deleted) is kept as none. */
	st = store_q(s, Q_DLV_GET);
	sqlite3_bind_int64(st, 1, delivery);
	if (delivery != 0 && sqlite3_step(st) != SQLITE_ROW)
		delivery = 0;
	sqlite3_reset(st);
	st = store_q(s, Q_MT_GET);
	sqlite3_bind_int64(st, 1, mt);
	if (mt != 0 && sqlite3_step(st) != SQLITE_ROW)
		mt = 0;
	sqlite3_reset(st);
	found = delivery != 0 || mt != 0;

	st = store_q(s, Q_RCPT_ADD);
	sqlite3_bind_int64(st, 1, delivery);
	sqlite3_bind_int64(st, 2, mt);
	store_bind_text(st, 3, smsc_id ? smsc_id : "", 0);
	store_bind_text(st, 4, status ? status : "", 0);
	sqlite3_bind_int(st, 5, final != 0);
	store_bind_text(st, 6, text ? text : "", 0);
	sqlite3_bind_int64(st, 7, now);
	if ((rv = store_exec(s, Q_RCPT_ADD, st)) != 0)
		goto fail;
	if (final && found) {
		st = store_q(s, delivery != 0 ? Q_DLV_RECEIPT : Q_MT_RECEIPT);
		sqlite3_bind_int64(st, 1, delivery != 0 ? delivery : mt);
		store_bind_text(st, 2, delivered ? "delivered" : "failed", 0);
		store_bind_text(st, 3, delivered ? "" : status ? status : "",
		    0);
		sqlite3_bind_int64(st, 4, now);
		if ((rv = store_exec(s, delivery != 0 ? Q_DLV_RECEIPT :
		    Q_MT_RECEIPT, st)) != 0)
			goto fail;
	}
	if (store_commit(s) == -1) {
		rv = -1;
		goto fail;
	}
	return found ? 0 : STORE_NOTFOUND;
fail:
	store_rollback(s);
	return rv == STORE_CONFLICT ? -1 : rv;
}

int
store_block_set(struct store *s, const char *msisdn, int blocked,
    const char *via)
{
	sqlite3_stmt	*st;

	if (!blocked) {
		st = store_q(s, Q_BLOCK_CLEAR);
		store_bind_text(st, 1, msisdn, 0);
		return store_exec(s, Q_BLOCK_CLEAR, st);
	}
	st = store_q(s, Q_BLOCK_SET);
	store_bind_text(st, 1, msisdn, 0);
	store_bind_text(st, 2, via ? via : "", 0);
	sqlite3_bind_int64(st, 3, store_now());
	return store_exec(s, Q_BLOCK_SET, st);
}

int
store_block_get(struct store *s, const char *msisdn)
{
	sqlite3_stmt	*st = store_q(s, Q_BLOCK_GET);
	int		 rc;

	store_bind_text(st, 1, msisdn, 0);
	rc = sqlite3_step(st);
	sqlite3_reset(st);
	if (rc == SQLITE_ROW)
		return 1;
	if (rc == SQLITE_DONE)
		return 0;
	return store_fail(s, "block get");
}
