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
 * The store's tests on either back end: teststore_db() names the store
 * a test opens (LM_TEST_DATABASE, a postgresql:// URI given by
 * tests/integ/store_pg.sh, or else the test's own SQLite file), and a
 * raw second handle on it sees what is really stored, past the store's
 * API: SQLite's or libpq's.
 */

#ifndef LM_TESTRAW_H
#define LM_TESTRAW_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sqlite3.h>
#ifdef HAVE_LIBPQ
#include <libpq-fe.h>
#endif

#include "tap.h"

struct testraw {
	sqlite3	*db;
#ifdef HAVE_LIBPQ
	PGconn	*pg;
#endif
};

/* The store to open: LM_TEST_DATABASE if set, else path. */
static __attribute__((unused)) const char *
teststore_db(const char *path)
{
	const char	*db = getenv("LM_TEST_DATABASE");

	return db != NULL && *db != '\0' ? db : path;
}

/* Whether the tests run on PostgreSQL (SQLite-only checks skip). */
static __attribute__((unused)) int
teststore_pg(void)
{
	return strncmp(teststore_db(""), "postgresql://", 13) == 0;
}

static __attribute__((unused)) struct testraw *
testraw_open(const char *path)
{
	struct testraw	*r;

	if ((r = calloc(1, sizeof(*r))) == NULL)
		return NULL;
#ifdef HAVE_LIBPQ
	if (strncmp(path, "postgresql://", 13) == 0) {
		r->pg = PQconnectdb(path);
		if (PQstatus(r->pg) != CONNECTION_OK) {
			tap_diag("raw: %s", PQerrorMessage(r->pg));
			PQfinish(r->pg);
			free(r);
			return NULL;
		}
		return r;
	}
#endif
	if (sqlite3_open(path, &r->db) != SQLITE_OK) {
		sqlite3_close(r->db);
		free(r);
		return NULL;
	}
	sqlite3_busy_timeout(r->db, 5000);
	return r;
}

static __attribute__((unused)) void
testraw_close(struct testraw *r)
{
	if (r == NULL)
		return;
#ifdef HAVE_LIBPQ
	PQfinish(r->pg);
#endif
	sqlite3_close(r->db);
	free(r);
}

/* sqlite3_exec() callback: the first column of the first row. */
static int
testraw_row(void *arg, int ncol, char **val, char **name)
{
	(void)name;
	*(int64_t *)arg = ncol > 0 && val[0] != NULL ?
	    strtoll(val[0], NULL, 10) : 0;
	return 1;	/* the first row is all we want: SQLITE_ABORT */
}

/* One integer of sql, or -1. */
static __attribute__((unused)) int64_t
testraw_int(struct testraw *r, const char *sql)
{
	int64_t	v = -1;
	int	rv;

#ifdef HAVE_LIBPQ
	if (r->pg != NULL) {
		PGresult	*res = PQexec(r->pg, sql);

		if (PQresultStatus(res) == PGRES_TUPLES_OK &&
		    PQntuples(res) > 0)
			v = strtoll(PQgetvalue(res, 0, 0), NULL, 10);
		PQclear(res);
		return v;
	}
#endif
	rv = sqlite3_exec(r->db, sql, testraw_row, &v, NULL);
	return rv == SQLITE_OK || rv == SQLITE_ABORT ? v : -1;
}

/* Run sql: 0, or -1 with why in a TAP comment. */
static __attribute__((unused)) int
testraw_exec(struct testraw *r, const char *sql)
{
	char	*msg = NULL;

#ifdef HAVE_LIBPQ
	if (r->pg != NULL) {
		PGresult	*res = PQexec(r->pg, sql);
		int		 ok = PQresultStatus(res) == PGRES_COMMAND_OK ||
				    PQresultStatus(res) == PGRES_TUPLES_OK;

		if (!ok)
			tap_diag("sql: %s: %s", sql, PQerrorMessage(r->pg));
		PQclear(res);
		return ok ? 0 : -1;
	}
#endif
	if (sqlite3_exec(r->db, sql, NULL, NULL, &msg) != SQLITE_OK) {
		tap_diag("sql: %s: %s", sql, msg ? msg : "?");
		sqlite3_free(msg);
		return -1;
	}
	return 0;
}

#endif /* LM_TESTRAW_H */
