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
 * What the files of the store share and nothing else includes: the
 * handle, the statement table's names (store_sql.def), the one row
 * helper every query goes through and the driver under it: SQLite
 * (store.c) or PostgreSQL (store_pg.c, store_pg_sql.def). The table
 * families (store_user.c ...) see only cursors, never a driver.
 */

#ifndef LM_STORE_INT_H
#define LM_STORE_INT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <sqlite3.h>

enum store_q {
#define STORE_Q(name, sql)	Q_##name,
#include "store_sql.def"
#undef STORE_Q
	Q_MAX
};

struct store;
struct store_pg;

/*
 * A prepared statement of the table with its current row: SQLite's
 * statement, or PostgreSQL's result (run when bound) and a row index.
 */
struct store_cur {
	struct store	*s;
	enum store_q	 q;
	sqlite3_stmt	*st;		/* SQLite */
	void		*res;		/* PostgreSQL: a PGresult */
	void		*blob;		/* PostgreSQL: a bytea, unescaped */
	int		 row, nrows;
};

/*
 * A back end: bind (and for PostgreSQL run) q by spec, step to the
 * next row (1), its end (0), a constraint (STORE_CONFLICT) or an error
 * (-1); reset lets go of the arguments and the result. Columns count
 * from 0 on the current row.
 */
struct store_drv {
	const char	*name;
	void		(*bind)(struct store *, struct store_cur *,
			    const char *, va_list *);
	int		(*step)(struct store *, struct store_cur *);
	void		(*reset)(struct store_cur *);
	int64_t		(*col_int64)(struct store_cur *, int);
	const char	*(*col_text)(struct store_cur *, int);
	const void	*(*col_blob)(struct store_cur *, int, size_t *);
	int		(*changes)(struct store *);
	int		(*exec)(struct store *, const char *, const char *);
	const char	*(*errmsg)(struct store *);
	int		(*in_tx)(struct store *);
	int		(*version)(struct store *);
	int		(*check)(struct store *, char *, size_t);
	void		(*close)(struct store *);
};

struct store {
	const struct store_drv	*drv;
	sqlite3			*db;
	struct store_pg		*pg;
	struct store_cur	 q[Q_MAX];
	int			 tx;	/* in store_tx_begin()'s transaction */
	int			 constraint; /* the last error was one */
	int64_t			 last_id; /* of the last INSERT */
	char			 err[512];
};

/* A char array and its size, for store_cols()'s 's'. */
#define STORE_STR(a)	(a), sizeof(a)

/*
 * Bind specs name one parameter a letter, ?1 first: 'i' int, 'I'
 * int64_t, 's' text (NULL as NULL), 'S' text (NULL as ''), 'z' text
 * (NULL or "" as NULL), 'b' a blob (const void *, size_t; not copied:
 * it must live until the statement has run). Column specs read a row
 * the same way: 'i' int *, 'I' int64_t *, 's' char *, size_t
 * (STORE_STR()).
 */
struct store_cur *store_bind(struct store *, enum store_q, const char *spec,
		    ...);
void		 store_cols(struct store_cur *, const char *spec, ...);
/* Column i of the row as an int64_t; as a blob (its length in *len). */
int64_t		 store_col_int64(struct store_cur *, int i);
const void	*store_col_blob(struct store_cur *, int i, size_t *len);
/* The id of the row the last INSERT run made. */
int64_t		 store_last_id(struct store *);

/*
 * The one row helper: bind q's parameters by spec and step it to its
 * end. A row (the first) is handed to row(st, out) when row is not NULL.
 * 0 when a row came (or, without row, the statement ran), STORE_NOTFOUND
 * when a row was wanted and none came, STORE_CONFLICT on a constraint,
 * -1 with the reason in s->err.
 */
int	store_row(struct store *, enum store_q q,
	    void (*row)(struct store_cur *, void *), void *out, const char *spec,
	    ...);
/* As store_row() without a row: 0, STORE_CONFLICT or -1. */
int	store_run(struct store *, enum store_q q, const char *spec, ...);
/* store_run() that must change one row: 0, miss if none, -1. */
int	store_change(struct store *, int miss, enum store_q q,
	    const char *spec, ...);
/* store_run() that tells how many rows it changed, or -1. */
int	store_count(struct store *, enum store_q q, const char *spec, ...);
/* The int of the first column of q's row, or -1. */
int	store_int(struct store *, enum store_q q, const char *spec, ...);
/*
 * Lists: store_next() hands the next row of st (bound by store_bind())
 * to row(st, out) and returns 1; 0 at its end, -1 on error. store_end()
 * resets st and turns the last of those into 0 or -1.
 */
int	store_next(struct store *, enum store_q q, struct store_cur *st,
	    void (*row)(struct store_cur *, void *), void *out);
int	store_end(struct store_cur *, int);

/*
 * The loop of a list: each row of st, read by ROW into a T (on the
 * heap: messages are large), to cb until cb returns non-zero. A macro so
 * that every list keeps its typed callback. It returns.
 */
#define STORE_LIST(s, q, st, T, ROW, cb, arg) do {			\
	T	*store_r_;						\
	int	 store_rc_;						\
									\
	if ((store_r_ = malloc(sizeof(*store_r_))) == NULL)		\
		return store_err((s), "out of memory");			\
	while ((store_rc_ = store_next((s), (q), (st), (ROW),		\
	    store_r_)) == 1)						\
		if ((cb)((arg), store_r_) != 0)				\
			break;						\
	free(store_r_);							\
	return store_end((st), store_rc_);				\
} while (0)

/* Row readers: column 0 as an int64_t; columns 0 and 1 as a pair. */
struct store_pair {
	int64_t	a;
	int64_t	b;
};
void	store_row_int64(struct store_cur *, void *);
void	store_row_pair(struct store_cur *, void *);

int	store_fail(struct store *, const char *, ...)
	    __attribute__((format(printf, 2, 3)));
int	store_err(struct store *, const char *, ...)
	    __attribute__((format(printf, 2, 3)));
int64_t	store_now(void);
void	store_copy(char *, size_t, const unsigned char *);

/* A function's own transaction, or a savepoint in the caller's. */
int	store_begin(struct store *);
int	store_commit(struct store *);
void	store_rollback(struct store *);

/* The outcome of an attempt, q DLV_RESULT or MT_RESULT (store_delivery.c). */
int	store_result(struct store *, enum store_q q, int64_t id,
	    const char *state, int64_t next_try, const char *smsc_id,
	    const char *reason);

/*
 * A handle for a back end's open: its driver, its cursors named, the
 * rest zero; NULL when out of memory. store_close() frees it after the
 * driver's close has let go of what the driver holds.
 */
struct store	*store_alloc(const struct store_drv *);
/* The SQLite back end (store.c): NULL with the reason in err. */
struct store	*store_sq_open(const char *path, int version, char *err,
		    size_t errlen);
/* The PostgreSQL back end (store_pg.c): NULL with the reason in err. */
struct store	*store_pg_open(const char *uri, int version, int latest,
		    char *err, size_t errlen);
int		 store_pg_listen(struct store *, const char *channel);
int		 store_pg_notified(struct store *, char *, size_t);
int		 store_pg_notify_next(struct store *, char *, size_t, char *,
		    size_t);

#endif
