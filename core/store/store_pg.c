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
 * The PostgreSQL back end of the store (libpq): one connection per
 * store handle, the statements of store_pg_sql.def prepared on it once,
 * the migrations of store_pg_schema.def under an advisory lock, and the
 * driver the row helper of store.c goes through. Arguments go as text
 * (blobs as binary) and rows come back as text.
 *
 * The table families' transactions were written for SQLite's one
 * writer (BEGIN IMMEDIATE: read, then write): here a transaction takes
 * one advisory lock for the same guarantee. Claims (jobs, attempts) are
 * single statements outside it and scale across hosts with SKIP LOCKED.
 * A statement that may break a constraint runs inside a transaction
 * under a savepoint, so that a conflict leaves the transaction usable
 * as SQLite does.
 */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "store.h"
#include "store_int.h"

/*
 * The store's doors that pick a back end (store.h), here so that this
 * file calls store.c and never the other way round: "postgresql://..."
 * or "postgres://..." (libpq's URI), "sqlite:PATH", or a file's path.
 */
struct store *
store_open_version(const char *path, int version, char *err, size_t errlen)
{
	if (strncmp(path, "postgresql://", 13) == 0 ||
	    strncmp(path, "postgres://", 11) == 0)
		return store_pg_open(path, version, store_schema_latest(),
		    err, errlen);
	if (strncmp(path, "postgresql:", 11) == 0) {
		snprintf(err, errlen, "database \"%s\": a postgresql:// URI "
		    "is needed", path);
		return NULL;
	}
	if (strncmp(path, "sqlite:", 7) == 0)
		path += 7;
	return store_sq_open(path, version, err, errlen);
}

struct store *
store_open(const char *path, char *err, size_t errlen)
{
	return store_open_version(path, store_schema_latest(), err, errlen);
}

int
store_listen(struct store *s, const char *channel)
{
	return s->pg != NULL ? store_pg_listen(s, channel) : -1;
}

int
store_notified(struct store *s, char *buf, size_t len)
{
	return s->pg != NULL ? store_pg_notified(s, buf, len) : 0;
}

int
store_notify_next(struct store *s, char *chan, size_t chanlen, char *buf,
    size_t len)
{
	return s->pg != NULL ? store_pg_notify_next(s, chan, chanlen, buf,
	    len) : 0;
}

#ifndef HAVE_LIBPQ

struct store *
store_pg_open(const char *uri, int version, int latest, char *err,
    size_t errlen)
{
	(void)version;
	(void)latest;
	snprintf(err, errlen, "database \"%.64s...\": postgresql: is not "
	    "supported by this build (configure found no libpq)", uri);
	return NULL;
}

int
store_transfer(struct store *from, struct store *to, char *err,
    size_t errlen)
{
	(void)from;
	(void)to;
	snprintf(err, errlen, "postgresql: is not supported by this build");
	return -1;
}

int
store_pg_listen(struct store *s, const char *channel)
{
	(void)s;
	(void)channel;
	return -1;
}

int
store_pg_notified(struct store *s, char *buf, size_t len)
{
	(void)s;
	(void)buf;
	(void)len;
	return 0;
}

int
store_pg_notify_next(struct store *s, char *chan, size_t chanlen, char *buf,
    size_t len)
{
	(void)s;
	(void)chan;
	(void)chanlen;
	(void)buf;
	(void)len;
	return 0;
}

#else

#include <errno.h>
#include <inttypes.h>
#include <time.h>
#include <unistd.h>

#include <libpq-fe.h>

#define PG_USER_COLS "id, coalesce(msisdn,''), coalesce(email,''), " \
	"pin_hash, pw_hash, verified, blocked, created"
#define PG_CHAR_COLS "id, owner, name, public, model, mask, created, " \
	"voice"
#define PG_MSG_COLS "id, token, coalesce(sender,0), " \
	"coalesce(\"character\",0), recipient, text, voice, state, " \
	"progress, reason, created, updated, preview"
#define PG_JOB_COLS "id, message, kind, state, attempts, lease_until, " \
	"worker, reason"
#define PG_DLV_COLS "d.id, d.message, d.channel, d.address, d.state, " \
	"d.attempts, d.next_try, d.smsc_id, d.reason"
#define PG_MO_COLS "id, dup_key, source, dest, via, text, state, received"
#define PG_MT_COLS "id, kind, source, dest, text, coalesce(mo, 0), state, " \
	"attempts, next_try, smsc_id, reason, created"
#define PG_MEDIA_WHERE "(($1::bigint != 0 AND message = $1::bigint) OR" \
	" ($2::bigint != 0 AND \"character\" = $2::bigint)) AND kind = $3"
/* SQLite's LIMIT -1 (all) is PostgreSQL's LIMIT NULL. */
#define PG_LIMIT(n) "(CASE WHEN " n "::bigint < 0 THEN NULL ELSE " n \
	"::bigint END)"
/* As store.c's STORE_SETTLE. */
#define PG_SETTLE(t, set) "UPDATE " t " SET state = 'delivered',"	\
	" updated = $2" set " WHERE id = $1 AND state NOT IN"		\
	" ('delivered', 'failed') AND CASE WHEN EXISTS (SELECT 1 FROM"	\
	" part WHERE " t " = $1) THEN state = 'sent' AND NOT EXISTS"	\
	" (SELECT 1 FROM part p WHERE p." t " = $1 AND NOT EXISTS"	\
	" (SELECT 1 FROM receipt r WHERE r.smsc_id = p.smsc_id AND"	\
	" r.final = 1 AND r.delivered = 1)) ELSE $3::int != 0 END"

static const char *store_pg_sql[Q_MAX] = {
#define STORE_Q(name, sql)	[Q_##name] = sql,
#include "store_pg_sql.def"
#undef STORE_Q
};

static const char *store_pg_qname[Q_MAX] = {
#define STORE_Q(name, sql)	[Q_##name] = #name,
#include "store_sql.def"
#undef STORE_Q
};

static const char *store_pg_migrations[] = {
#define STORE_PG_MIGRATION(n, sql)	[(n) - 1] = sql,
#include "store_pg_schema.def"
#undef STORE_PG_MIGRATION
};

#define STORE_PG_NMIGRATIONS \
	((int)(sizeof(store_pg_migrations) / sizeof(store_pg_migrations[0])))

/* The advisory lock of migrations and of every transaction ("LM"). */
#define STORE_PG_LOCK		"7610"
#define STORE_PG_MAXARGS	16
#define STORE_PG_TIMEOUT	"30s"	/* a statement's longest run */
#define STORE_PG_IDLE_TX	"60s"	/* a transaction left open */
#define STORE_PG_RETRY_TRIES	8	/* connecting again, ~6 s */

/* A statement of the open transaction, kept for its replay. */
struct store_pg_log {
	int		 q;		/* the table's, or -1 and sql */
	char		*sql;
	int		 n;
	char		*val[STORE_PG_MAXARGS];
	int		 len[STORE_PG_MAXARGS], fmt[STORE_PG_MAXARGS];
	uint64_t	 hash;		/* of its result */
	int64_t		 id;		/* an INSERT's new row */
};

struct store_pg {
	PGconn		*conn;
	int		 changes;
	char		 err[256];	/* the last result's error */
	unsigned char	 wrap[Q_MAX];	/* under a savepoint in a tx */
	int		 intx;		/* BEGIN ran, no COMMIT yet */
	int64_t		 xid;		/* its transaction id */
	struct store_pg_log *log;
	size_t		 nlog, logcap;
	int		 nolog;		/* the log broke: no retry */
	int		 retrying;
	int64_t		 next_try;	/* ms, monotonic: the next connect */
	int		 backoff;	/* ms */
	int		 reconnects, retried;
};

static void
store_pg_seterr(struct store_pg *pg, const char *msg)
{
	size_t	n;

	snprintf(pg->err, sizeof(pg->err), "%s", msg ? msg : "?");
	if ((n = strlen(pg->err)) > 0 && pg->err[n - 1] == '\n')
		pg->err[n - 1] = '\0';
}

static int
store_pg_run(struct store_pg *pg, const char *sql)
{
	PGresult	*r = PQexec(pg->conn, sql);
	int		 ok;

	ok = PQresultStatus(r) == PGRES_COMMAND_OK ||
	    PQresultStatus(r) == PGRES_TUPLES_OK;
	if (!ok)
		store_pg_seterr(pg, PQerrorMessage(pg->conn));
	PQclear(r);
	return ok ? 0 : -1;
}

/* Every statement of the table, prepared on this connection. */
static int
store_pg_prepare(struct store *s)
{
	PGresult	*r;
	char		 name[16];
	int		 i, ok;

	for (i = 0; i < Q_MAX; i++) {
		if (store_pg_sql[i] == NULL)
			return store_err(s, "statement %s has no PostgreSQL "
			    "form (store_pg_sql.def)", store_pg_qname[i]);
		snprintf(name, sizeof(name), "q%d", i);
		r = PQprepare(s->pg->conn, name, store_pg_sql[i], 0, NULL);
		ok = PQresultStatus(r) == PGRES_COMMAND_OK;
		PQclear(r);
		if (!ok)
			return store_err(s, "statement %s: %s",
			    store_pg_qname[i], PQerrorMessage(s->pg->conn));
		s->pg->wrap[i] = strncmp(store_pg_sql[i], "INSERT", 6) == 0 ||
		    i == Q_DLV_ATTEMPT;
	}
	return 0;
}

/*
 * A connection that is gone is seen at once (the server's goodbye is
 * read without blocking), before a statement is sent on it.
 */
static int
store_pg_alive(struct store_pg *pg)
{
	if (PQstatus(pg->conn) == CONNECTION_OK &&
	    PQtransactionStatus(pg->conn) == PQTRANS_IDLE)
		(void)PQconsumeInput(pg->conn);
	return PQstatus(pg->conn) == CONNECTION_OK;
}

/* The session's settings, again on every new connection. */
static int
store_pg_session(struct store_pg *pg)
{
	return store_pg_run(pg, "SET client_min_messages = warning;"
	    " SELECT set_config('statement_timeout', '" STORE_PG_TIMEOUT
	    "', false) WHERE current_setting('statement_timeout') = '0';"
	    " SELECT set_config('idle_in_transaction_session_timeout', '"
	    STORE_PG_IDLE_TX "', false) WHERE"
	    " current_setting('idle_in_transaction_session_timeout') = '0'");
}

/*
 * Connect again: one try, unless the last failed less than the
 * back-off ago (100 ms doubling to 5 s), so that callers fail fast
 * while the server is away. The statements are prepared again.
 */
static int
store_pg_revive(struct store *s)
{
	struct store_pg	*pg = s->pg;
	struct timespec	 ts;
	int64_t		 now;

	if (PQstatus(pg->conn) == CONNECTION_OK)
		return 0;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	now = (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
	if (now < pg->next_try) {
		store_pg_seterr(pg, "the database is unreachable (trying "
		    "again shortly)");
		return -1;
	}
	PQreset(pg->conn);
	if (PQstatus(pg->conn) != CONNECTION_OK ||
	    store_pg_session(pg) == -1 || store_pg_prepare(s) == -1) {
		store_pg_seterr(pg, PQerrorMessage(pg->conn));
		pg->backoff = pg->backoff ? pg->backoff * 2 : 100;
		if (pg->backoff > 5000)
			pg->backoff = 5000;
		pg->next_try = now + pg->backoff;
		return -1;
	}
	pg->backoff = 0;
	pg->reconnects++;
	return 0;
}

/* Connect again for a retry: the server restarting takes a few s. */
static int
store_pg_revive_wait(struct store *s)
{
	int	i;

	for (i = 0; i < STORE_PG_RETRY_TRIES; i++) {
		s->pg->next_try = 0;
		if (store_pg_revive(s) == 0)
			return 0;
		usleep(200000U << (i < 3 ? i : 3));
	}
	return -1;
}

/* Run one statement: q prepared, or sql when q is -1. */
static PGresult *
store_pg_send(struct store_pg *pg, int q, const char *sql, int n,
    const char *const *val, const int *len, const int *fmt)
{
	char	name[16];

	if (q < 0)
		return PQexec(pg->conn, sql);
	snprintf(name, sizeof(name), "q%d", q);
	return PQexecPrepared(pg->conn, name, n, val, len, fmt, 0);
}

static int
store_pg_ok(const PGresult *r)
{
	return PQresultStatus(r) == PGRES_TUPLES_OK ||
	    PQresultStatus(r) == PGRES_COMMAND_OK;
}

/* FNV-1a over a result's status and cells: a replay must match. */
static uint64_t
store_pg_hash(const PGresult *r)
{
	uint64_t	 h = 14695981039346656037ULL;
	const char	*v;
	int		 i, j, k;

	h = (h ^ (uint64_t)PQresultStatus(r)) * 1099511628211ULL;
	for (i = 0; i < PQntuples(r); i++)
		for (j = 0; j < PQnfields(r); j++) {
			v = PQgetisnull(r, i, j) ? "\1" : PQgetvalue(r, i, j);
			for (k = 0; k < PQgetlength(r, i, j) || k == 0; k++) {
				h = (h ^ (unsigned char)v[k]) * 1099511628211ULL;
				if (v[k] == '\0')
					break;
			}
		}
	return h;
}

static void
store_pg_log_clear(struct store_pg *pg)
{
	size_t	i;
	int	j;

	for (i = 0; i < pg->nlog; i++) {
		for (j = 0; j < pg->log[i].n; j++)
			free(pg->log[i].val[j]);
		free(pg->log[i].sql);
	}
	pg->nlog = 0;
}

/*
 * Keep a statement of the open transaction, its arguments copied and
 * its result's hash, for a replay on a new connection. Out of memory,
 * the transaction only loses its retry.
 */
static void
store_pg_log_add(struct store_pg *pg, int q, const char *sql, int n,
    const char *const *val, const int *len, const int *fmt,
    const PGresult *r)
{
	struct store_pg_log	*l;
	size_t			 sz;
	int			 j;

	if (pg->nolog)
		return;
	if (pg->nlog == pg->logcap) {
		sz = pg->logcap ? pg->logcap * 2 : 16;
		if ((l = reallocarray(pg->log, sz, sizeof(*l))) == NULL) {
			pg->nolog = 1;
			return;
		}
		pg->log = l;
		pg->logcap = sz;
	}
	l = &pg->log[pg->nlog];
	memset(l, 0, sizeof(*l));
	l->q = q;
	l->sql = sql ? strdup(sql) : NULL;
	for (j = 0; j < n; j++) {
		l->len[j] = len ? len[j] : 0;
		l->fmt[j] = fmt ? fmt[j] : 0;
		if (val[j] == NULL)
			continue;
		sz = l->fmt[j] ? (size_t)l->len[j] : strlen(val[j]) + 1;
		if ((l->val[j] = malloc(sz ? sz : 1)) == NULL) {
			pg->nolog = 1;
			return;
		}
		memcpy(l->val[j], val[j], sz);
	}
	l->n = n;
	l->hash = store_pg_hash(r);
	if (q >= 0 && strncmp(store_pg_sql[q], "INSERT", 6) == 0 &&
	    PQntuples(r) == 1 && PQnfields(r) >= 1)
		l->id = strtoll(PQgetvalue(r, 0, 0), NULL, 10);
	pg->nlog++;
}

/*
 * An INSERT replayed took a new id (sequences are not transactional):
 * its row takes the first one again, which nobody else can hold, so
 * that the statements after it, which name it, still hold.
 */
static int
store_pg_reid(struct store_pg *pg, const struct store_pg_log *l,
    const PGresult *r)
{
	char	table[40], sql[160];
	int64_t	id;

	if (PQntuples(r) != 1 || sscanf(store_pg_sql[l->q],
	    "INSERT INTO %39[a-z_\"]", table) != 1)
		return -1;
	if ((id = strtoll(PQgetvalue(r, 0, 0), NULL, 10)) == l->id)
		return 0;
	snprintf(sql, sizeof(sql), "UPDATE %s SET id = %" PRId64
	    " WHERE id = %" PRId64, table, l->id, id);
	return store_pg_run(pg, sql);
}

/*
 * The transaction's statements again on a new connection, each to the
 * same result; the advisory lock's entry takes the new transaction id.
 */
static int
store_pg_replay(struct store *s)
{
	struct store_pg		*pg = s->pg;
	struct store_pg_log	*l;
	PGresult		*r;
	size_t			 i;
	int			 ok;

	for (i = 0; i < pg->nlog; i++) {
		l = &pg->log[i];
		r = store_pg_send(pg, l->q, l->sql, l->n,
		    (const char *const *)l->val, l->len, l->fmt);
		ok = store_pg_ok(r);
		if (ok && l->sql != NULL && strstr(l->sql, "txid_current"))
			pg->xid = strtoll(PQgetvalue(r, 0, 1), NULL, 10);
		else if (ok && l->id != 0)
			ok = store_pg_reid(pg, l, r) == 0;
		else if (ok)
			ok = store_pg_hash(r) == l->hash;
		PQclear(r);
		if (!ok)
			return -1;
	}
	return 0;
}

/* Did the transaction whose COMMIT got no answer commit? 1, 0, -1. */
static int
store_pg_committed(struct store_pg *pg)
{
	char		 sql[80];
	PGresult	*r;
	int		 rv = -1;

	snprintf(sql, sizeof(sql), "SELECT txid_status(%" PRId64 ")",
	    pg->xid);
	r = PQexec(pg->conn, sql);
	if (PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) == 1)
		rv = strcmp(PQgetvalue(r, 0, 0), "committed") == 0 ? 1 :
		    strcmp(PQgetvalue(r, 0, 0), "aborted") == 0 ? 0 : -1;
	PQclear(r);
	return rv;
}

/*
 * The connection went while q ran (r its failure). A transaction is
 * retried once on a new connection if it never committed: a COMMIT
 * without an answer asks the server what became of it; one cut short
 * is replayed. Outside one, a read runs again; a write whose outcome is
 * unknown fails (its caller acknowledged nothing).
 */
static PGresult *
store_pg_lost(struct store *s, int q, const char *sql, int n,
    const char *const *val, const int *len, const int *fmt, PGresult *r)
{
	struct store_pg	*pg = s->pg;
	int		 c, read = q >= 0 ?
			    strncmp(store_pg_sql[q], "SELECT", 6) == 0 : 0;

	if (pg->retrying || (!pg->intx && !read && q != Q_BEGIN) ||
	    (pg->intx && pg->nolog))
		return r;
	pg->retrying = 1;
	if (store_pg_revive_wait(s) == -1)
		goto fail;
	if (q == Q_COMMIT && (c = store_pg_committed(pg)) != 0) {
		if (c == -1)
			goto fail;
		PQclear(r);
		r = PQmakeEmptyPGresult(pg->conn, PGRES_COMMAND_OK);
		goto done;
	}
	if (pg->intx && (store_pg_replay(s) == -1))
		goto fail;
	PQclear(r);
	r = store_pg_send(pg, q, sql, n, val, len, fmt);
done:
	pg->retried++;
	pg->retrying = 0;
	return r;
fail:
	pg->retrying = 0;
	return r;
}

/*
 * Every statement goes here: logged while a transaction is open and,
 * if the connection goes under it, retried as store_pg_lost() allows.
 */
static PGresult *
store_pg_q(struct store *s, int q, const char *sql, int n,
    const char *const *val, const int *len, const int *fmt)
{
	struct store_pg	*pg = s->pg;
	PGresult	*r;

	if (!store_pg_alive(pg) && !pg->intx)
		(void)store_pg_revive(s);
	r = store_pg_send(pg, q, sql, n, val, len, fmt);
	if (PQstatus(pg->conn) == CONNECTION_BAD)
		r = store_pg_lost(s, q, sql, n, val, len, fmt, r);
	if (!store_pg_ok(r)) {
		store_pg_seterr(pg, PQresultErrorMessage(r)[0] ?
		    PQresultErrorMessage(r) : PQerrorMessage(pg->conn));
		if (q == Q_BEGIN || q == Q_COMMIT || q == Q_ROLLBACK ||
		    PQstatus(pg->conn) == CONNECTION_BAD) {
			pg->intx = 0;
			store_pg_log_clear(pg);
		}
		return r;
	}
	if (q == Q_BEGIN) {
		pg->intx = 1;
		pg->nolog = 0;
		store_pg_log_clear(pg);
	}
	if (q == Q_COMMIT || q == Q_ROLLBACK) {
		pg->intx = 0;
		store_pg_log_clear(pg);
	} else if (pg->intx && !pg->retrying)
		store_pg_log_add(pg, q, sql, n, val, len, fmt, r);
	return r;
}

/* Raw SQL in the table's path (savepoints, the lock): logged too. */
static int
store_pg_sql_run(struct store *s, const char *sql)
{
	PGresult	*r = store_pg_q(s, -1, sql, 0, NULL, NULL, NULL);
	int		 ok = store_pg_ok(r);

	if (ok && strstr(sql, "txid_current") && PQntuples(r) == 1)
		s->pg->xid = strtoll(PQgetvalue(r, 0, 1), NULL, 10);
	PQclear(r);
	return ok ? 0 : -1;
}

static void
store_pg_bind(struct store *s, struct store_cur *c, const char *spec,
    va_list *ap)
{
	struct store_pg	*pg = s->pg;
	const char	*val[STORE_PG_MAXARGS];
	int		 len[STORE_PG_MAXARGS], fmt[STORE_PG_MAXARGS];
	char		 num[STORE_PG_MAXARGS][24];
	const char	*v;
	int		 i, n, wrap;

	PQclear(c->res);
	c->res = NULL;
	c->row = -1;
	c->nrows = 0;
	for (n = 0; spec[n] != '\0' && n < STORE_PG_MAXARGS; n++) {
		len[n] = fmt[n] = 0;
		switch (spec[n]) {
		case 'i':
			snprintf(num[n], sizeof(num[n]), "%d",
			    va_arg(*ap, int));
			val[n] = num[n];
			break;
		case 'I':
			snprintf(num[n], sizeof(num[n]), "%" PRId64,
			    va_arg(*ap, int64_t));
			val[n] = num[n];
			break;
		case 'b':
			val[n] = va_arg(*ap, const char *);
			len[n] = (int)va_arg(*ap, size_t);
			fmt[n] = 1;
			if (val[n] == NULL)
				val[n] = "";
			break;
		default:
			v = va_arg(*ap, const char *);
			if (v == NULL && spec[n] == 'S')
				v = "";
			if (v != NULL && spec[n] == 'z' && *v == '\0')
				v = NULL;
			val[n] = v;
			break;
		}
	}
	wrap = pg->wrap[c->q] && pg->intx;
	if (wrap)
		(void)store_pg_sql_run(s, "SAVEPOINT store_q");
	c->res = store_pg_q(s, (int)c->q, NULL, n, val, len, fmt);
	i = PQresultStatus(c->res);
	if (i == PGRES_TUPLES_OK || i == PGRES_COMMAND_OK) {
		c->nrows = PQntuples(c->res);
		if (wrap)
			(void)store_pg_sql_run(s, "RELEASE store_q");
	} else if (wrap)
		(void)store_pg_sql_run(s, "ROLLBACK TO store_q;"
		    " RELEASE store_q");
	/*
	 * As SQLite's BEGIN IMMEDIATE: one writer's transaction at once;
	 * its id tells after a lost COMMIT whether it committed.
	 */
	if (c->q == Q_BEGIN && i == PGRES_COMMAND_OK &&
	    store_pg_sql_run(s, "SELECT pg_advisory_xact_lock("
	    STORE_PG_LOCK "), txid_current()") == -1) {
		PQclear(c->res);
		c->res = NULL;
	}
}

static int
store_pg_step(struct store *s, struct store_cur *c)
{
	const char	*state;
	int		 st = c->res ? (int)PQresultStatus(c->res) :
			    PGRES_FATAL_ERROR;

	if (st != PGRES_TUPLES_OK && st != PGRES_COMMAND_OK) {
		state = c->res ? PQresultErrorField(c->res,
		    PG_DIAG_SQLSTATE) : NULL;
		if (state != NULL && strncmp(state, "23", 2) == 0) {
			s->constraint = 1;
			return STORE_CONFLICT;
		}
		return store_err(s, "%s: %s", store_pg_qname[c->q], s->pg->err);
	}
	if (++c->row < c->nrows)
		return 1;
	s->pg->changes = atoi(PQcmdTuples(c->res));
	if (c->nrows > 0 && strncmp(PQcmdStatus(c->res), "INSERT", 6) == 0)
		s->last_id = strtoll(PQgetvalue(c->res, 0, 0), NULL, 10);
	c->row = c->nrows;
	return 0;
}

static void
store_pg_reset(struct store_cur *c)
{
	PQclear(c->res);
	c->res = NULL;
	PQfreemem(c->blob);
	c->blob = NULL;
	c->row = -1;
	c->nrows = 0;
}

static const char *
store_pg_text(struct store_cur *c, int i)
{
	if (c->res == NULL || c->row < 0 || c->row >= c->nrows ||
	    i >= PQnfields(c->res) || PQgetisnull(c->res, c->row, i))
		return NULL;
	return PQgetvalue(c->res, c->row, i);
}

static int64_t
store_pg_int64(struct store_cur *c, int i)
{
	const char	*v = store_pg_text(c, i);

	return v ? strtoll(v, NULL, 10) : 0;
}

static const void *
store_pg_blob(struct store_cur *c, int i, size_t *len)
{
	const char	*v = store_pg_text(c, i);

	PQfreemem(c->blob);
	*len = 0;
	if (v == NULL ||
	    (c->blob = PQunescapeBytea((const unsigned char *)v, len)) ==
	    NULL)
		return "";
	return c->blob;
}

static int
store_pg_changes(struct store *s)
{
	return s->pg->changes;
}

static int
store_pg_exec(struct store *s, const char *sql, const char *what)
{
	if (store_pg_sql_run(s, sql) == -1)
		return store_err(s, "%s: %s", what, s->pg->err);
	return 0;
}

static const char *
store_pg_errmsg(struct store *s)
{
	return s->pg->err;
}

static int
store_pg_in_tx(struct store *s)
{
	return s->pg->intx;
}

/* One value of a query without arguments, or -1. */
static int64_t
store_pg_value(struct store_pg *pg, const char *sql)
{
	PGresult	*r = PQexec(pg->conn, sql);
	int64_t		 v = -1;

	if (PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) == 1 &&
	    !PQgetisnull(r, 0, 0))
		v = strtoll(PQgetvalue(r, 0, 0), NULL, 10);
	else if (PQresultStatus(r) != PGRES_TUPLES_OK)
		store_pg_seterr(pg, PQerrorMessage(pg->conn));
	PQclear(r);
	return v;
}

static int
store_pg_version(struct store *s)
{
	return (int)store_pg_value(s->pg, "SELECT max(version) FROM "
	    "lm_schema");
}

/*
 * Each migration in its own transaction, which reads the version again
 * once it holds the advisory lock: programs opening a new database at
 * once never run a step twice.
 */
static int
store_pg_migrate(struct store *s, int target)
{
	struct store_pg	*pg = s->pg;
	char		 sql[96];
	int64_t		 v;

	for (;;) {
		if (store_pg_run(pg, "BEGIN") == -1 ||
		    store_pg_run(pg, "SELECT pg_advisory_xact_lock("
		    STORE_PG_LOCK ")") == -1 ||
		    store_pg_run(pg, "CREATE TABLE IF NOT EXISTS lm_schema"
		    " (version BIGINT NOT NULL)") == -1 ||
		    (v = store_pg_value(pg, "SELECT coalesce(max(version), 0)"
		    " FROM lm_schema")) < 0)
			goto fail;
		if (v > STORE_PG_NMIGRATIONS) {
			(void)store_pg_run(pg, "ROLLBACK");
			return store_err(s, "database schema version %" PRId64
			    " is newer than this program's %d", v,
			    STORE_PG_NMIGRATIONS);
		}
		if (v >= target)
			return store_pg_run(pg, "COMMIT") == 0 ? 0 :
			    store_err(s, "migration: %s", pg->err);
		snprintf(sql, sizeof(sql), "DELETE FROM lm_schema; INSERT INTO"
		    " lm_schema VALUES (%d)", (int)v + 1);
		if (store_pg_run(pg, store_pg_migrations[v]) == -1 ||
		    store_pg_run(pg, sql) == -1 ||
		    store_pg_run(pg, "COMMIT") == -1) {
			(void)store_err(s, "migration %d: %s", (int)v + 1,
			    pg->err);
			(void)store_pg_run(pg, "ROLLBACK");
			return -1;
		}
	}
fail:
	(void)store_err(s, "migration: %s", pg->err);
	(void)store_pg_run(pg, "ROLLBACK");
	return -1;
}

/* store.c's checks but SQLite's integrity pragmas: the server keeps those. */
static int
store_pg_check(struct store *s, char *err, size_t errlen)
{
	static const char *checks[] = {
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
	PGresult	*r;
	size_t		 i;
	int		 problems = 0;

	if (errlen > 0)
		err[0] = '\0';
	for (i = 0; i < sizeof(checks) / sizeof(checks[0]); i++) {
		r = PQexec(s->pg->conn, checks[i]);
		if (PQresultStatus(r) != PGRES_TUPLES_OK) {
			snprintf(err, errlen, "check %zu: %s", i,
			    PQerrorMessage(s->pg->conn));
			PQclear(r);
			return -1;
		}
		if (PQntuples(r) > 0 && problems == 0)
			snprintf(err, errlen, "%s", PQgetvalue(r, 0, 0));
		problems += PQntuples(r);
		PQclear(r);
	}
	return problems;
}

static void
store_pg_close(struct store *s)
{
	int	i;

	for (i = 0; i < Q_MAX; i++)
		store_pg_reset(&s->q[i]);
	if (s->pg != NULL) {
		PQfinish(s->pg->conn);
		store_pg_log_clear(s->pg);
		free(s->pg->log);
		free(s->pg);
	}
}

int
store_pg_listen(struct store *s, const char *channel)
{
	char	sql[64];

	if (strspn(channel, "abcdefghijklmnopqrstuvwxyz_") != strlen(channel)
	    || strlen(channel) > 32)
		return store_err(s, "listen: bad channel");
	snprintf(sql, sizeof(sql), "LISTEN %s", channel);
	if (store_pg_exec(s, sql, "listen") == -1)
		return -1;
	return PQsocket(s->pg->conn);
}

int
store_pg_notified(struct store *s, char *buf, size_t len)
{
	PGnotify	*n;
	int		 count = 0;

	if (PQconsumeInput(s->pg->conn) == 0)
		return store_err(s, "notify: %s",
		    PQerrorMessage(s->pg->conn));
	while ((n = PQnotifies(s->pg->conn)) != NULL) {
		if (buf != NULL && len > 0)
			snprintf(buf, len, "%s", n->extra);
		PQfreemem(n);
		count++;
	}
	return count;
}

int
store_pg_notify_next(struct store *s, char *chan, size_t chanlen, char *buf,
    size_t len)
{
	PGnotify	*n;

	if ((n = PQnotifies(s->pg->conn)) == NULL) {
		if (PQconsumeInput(s->pg->conn) == 0)
			return store_err(s, "notify: %s",
			    PQerrorMessage(s->pg->conn));
		if ((n = PQnotifies(s->pg->conn)) == NULL)
			return 0;
	}
	snprintf(chan, chanlen, "%s", n->relname);
	snprintf(buf, len, "%s", n->extra);
	PQfreemem(n);
	return 1;
}

/* The tables in the order their foreign keys allow; 1: an identity. */
static const struct {
	const char	*name;
	int		 identity;
} store_pg_tables[] = {
	{ "user", 1 }, { "character", 1 }, { "message", 1 }, { "media", 1 },
	{ "job", 1 }, { "delivery", 1 }, { "login", 0 }, { "session", 0 },
	{ "otp", 0 }, { "device", 0 }, { "mo", 1 }, { "mt", 1 },
	{ "part", 0 }, { "receipt", 1 }, { "blocked", 0 }, { "limiter", 0 },
	{ "email_link", 0 }, { "generation", 0 }
};

/* INSERT INTO "t" ("a", ...) VALUES ($1, ...) for st's columns. */
static int
store_pg_insert_sql(sqlite3_stmt *st, const char *table, char *sql,
    size_t len)
{
	size_t	n;
	int	i, ncol = sqlite3_column_count(st);

	n = (size_t)snprintf(sql, len, "INSERT INTO \"%s\" (", table);
	for (i = 0; i < ncol && n < len; i++)
		n += (size_t)snprintf(sql + n, len - n, "%s\"%s\"",
		    i ? ", " : "", sqlite3_column_name(st, i));
	n += (size_t)snprintf(sql + n, n < len ? len - n : 0, ") VALUES (");
	for (i = 0; i < ncol && n < len; i++)
		n += (size_t)snprintf(sql + n, len - n, "%s$%d", i ? ", " : "",
		    i + 1);
	if (strcmp(table, "generation") == 0)
		n += (size_t)snprintf(sql + n, n < len ? len - n : 0, ") ON"
		    " CONFLICT (id) DO UPDATE SET value = excluded.value");
	else
		n += (size_t)snprintf(sql + n, n < len ? len - n : 0, ")");
	return n < len && ncol <= STORE_PG_MAXARGS ? 0 : -1;
}

/* One row of st into the statement prepared as "copy". */
static int
store_pg_copy_row(PGconn *conn, sqlite3_stmt *st)
{
	const char	*val[STORE_PG_MAXARGS];
	int		 len[STORE_PG_MAXARGS], fmt[STORE_PG_MAXARGS];
	int		 i, ok, ncol = sqlite3_column_count(st);
	PGresult	*r;

	for (i = 0; i < ncol; i++) {
		len[i] = fmt[i] = 0;
		switch (sqlite3_column_type(st, i)) {
		case SQLITE_NULL:
			val[i] = NULL;
			break;
		case SQLITE_BLOB:
			val[i] = sqlite3_column_blob(st, i);
			len[i] = sqlite3_column_bytes(st, i);
			fmt[i] = 1;
			if (val[i] == NULL)
				val[i] = "";
			break;
		default:
			val[i] = (const char *)sqlite3_column_text(st, i);
			break;
		}
	}
	r = PQexecPrepared(conn, "copy", ncol, val, len, fmt, 0);
	ok = PQresultStatus(r) == PGRES_COMMAND_OK;
	PQclear(r);
	return ok ? 0 : -1;
}

/* Every row of table; its identity moves past the ids copied. */
static int
store_pg_copy_table(struct store *from, PGconn *conn, const char *table,
    int identity, char *err, size_t errlen)
{
	sqlite3_stmt	*st;
	PGresult	*r;
	char		 sql[1024];
	int		 rc, ok;
	long		 rows = 0;

	snprintf(sql, sizeof(sql), "SELECT * FROM \"%s\"", table);
	if (sqlite3_prepare_v2(from->db, sql, -1, &st, NULL) != SQLITE_OK) {
		snprintf(err, errlen, "%s: %s", table, sqlite3_errmsg(from->db));
		return -1;
	}
	if (store_pg_insert_sql(st, table, sql, sizeof(sql)) == -1) {
		sqlite3_finalize(st);
		snprintf(err, errlen, "%s: too many columns", table);
		return -1;
	}
	r = PQprepare(conn, "copy", sql, 0, NULL);
	ok = PQresultStatus(r) == PGRES_COMMAND_OK;
	PQclear(r);
	while (ok && (rc = sqlite3_step(st)) == SQLITE_ROW) {
		ok = store_pg_copy_row(conn, st) == 0;
		rows++;
	}
	sqlite3_finalize(st);
	if (ok) {
		snprintf(sql, sizeof(sql), "DEALLOCATE copy; SELECT setval("
		    "pg_get_serial_sequence('\"%s\"', 'id'), coalesce((SELECT"
		    " max(id) FROM \"%s\"), 0) + 1, false)", table, table);
		r = PQexec(conn, identity ? sql : "DEALLOCATE copy");
		ok = PQresultStatus(r) == PGRES_TUPLES_OK ||
		    PQresultStatus(r) == PGRES_COMMAND_OK;
		PQclear(r);
	}
	if (!ok) {
		snprintf(err, errlen, "%s row %ld: %s", table, rows,
		    PQerrorMessage(conn));
		return -1;
	}
	return 0;
}

int
store_transfer(struct store *from, struct store *to, char *err,
    size_t errlen)
{
	size_t	i;

	if (from->db == NULL || to->pg == NULL)
		return snprintf(err, errlen, "copy: from an embedded store to "
		    "PostgreSQL only"), -1;
	if (from->drv->version(from) != to->drv->version(to))
		return snprintf(err, errlen, "copy: schema versions differ "
		    "(%d, %d)", from->drv->version(from),
		    to->drv->version(to)), -1;
	if (store_pg_value(to->pg, "SELECT (SELECT count(*) FROM \"user\") +"
	    " (SELECT count(*) FROM message) + (SELECT count(*) FROM mo)") !=
	    0)
		return snprintf(err, errlen, "copy: the destination is not "
		    "empty"), -1;
	if (store_pg_run(to->pg, "BEGIN") == -1)
		return snprintf(err, errlen, "copy: %s", to->pg->err), -1;
	for (i = 0; i < sizeof(store_pg_tables) / sizeof(store_pg_tables[0]);
	    i++)
		if (store_pg_copy_table(from, to->pg->conn,
		    store_pg_tables[i].name, store_pg_tables[i].identity, err,
		    errlen) == -1) {
			(void)store_pg_run(to->pg, "ROLLBACK");
			return -1;
		}
	if (store_pg_run(to->pg, "COMMIT") == -1)
		return snprintf(err, errlen, "copy: %s", to->pg->err), -1;
	return 0;
}

static const struct store_drv store_pg_drv = {
	"postgresql", store_pg_bind, store_pg_step, store_pg_reset,
	store_pg_int64, store_pg_text, store_pg_blob, store_pg_changes,
	store_pg_exec, store_pg_errmsg, store_pg_in_tx, store_pg_version,
	store_pg_check, store_pg_close
};

/*
 * Connect by libpq's URI; the program's name is the application_name
 * unless the URI names one, and a statement runs for STORE_PG_TIMEOUT
 * at most unless the URI's options say otherwise. TCP keepalives find
 * a server (or a host in front of it) gone silent within 25 s.
 */
/* Library code prints nothing: the server's notices are dropped. */
static void
store_pg_notice(void *arg, const char *msg)
{
	(void)arg;
	(void)msg;
}

static PGconn *
store_pg_connect(const char *uri)
{
	extern char	*program_invocation_short_name;
	const char	*keys[] = { "dbname", "fallback_application_name",
			    "connect_timeout", "keepalives_idle",
			    "keepalives_interval", "keepalives_count", NULL };
	const char	*vals[] = { uri, program_invocation_short_name, "10",
			    "10", "5", "3", NULL };

	PGconn		*conn = PQconnectdbParams(keys, vals, 1);

	if (conn != NULL)
		PQsetNoticeProcessor(conn, store_pg_notice, NULL);
	return conn;
}

struct store *
store_pg_open(const char *uri, int version, int latest, char *err,
    size_t errlen)
{
	struct store	*s;

	if ((s = store_alloc(&store_pg_drv)) == NULL ||
	    (s->pg = calloc(1, sizeof(*s->pg))) == NULL) {
		free(s);
		snprintf(err, errlen, "postgresql: out of memory");
		return NULL;
	}
	if (STORE_PG_NMIGRATIONS != latest) {
		snprintf(err, errlen, "postgresql: %d migrations of %d have "
		    "a PostgreSQL form (store_pg_schema.def)",
		    STORE_PG_NMIGRATIONS, latest);
		goto fail;
	}
	s->pg->conn = store_pg_connect(uri);
	if (PQstatus(s->pg->conn) != CONNECTION_OK) {
		store_pg_seterr(s->pg, PQerrorMessage(s->pg->conn));
		snprintf(err, errlen, "postgresql: %s", s->pg->err);
		goto fail;
	}
	if (store_pg_session(s->pg) == -1 || store_pg_migrate(s, version) == -1 ||
	    (version >= STORE_PG_NMIGRATIONS && store_pg_prepare(s) == -1)) {
		snprintf(err, errlen, "postgresql: %s", s->err[0] ? s->err :
		    s->pg->err);
		goto fail;
	}
	return s;
fail:
	store_close(s);
	return NULL;
}

#endif /* HAVE_LIBPQ */
