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
 * Worker threads of livemail-wapd: a pool (core/base/pool.h) whose
 * threads hold a store connection each, for jobs typed by wapd.h.
 */

#include <stdio.h>
#include <stdlib.h>

#include "pool.h"
#include "store.h"
#include "workers.h"

struct workers {
	struct pool	*pool;
};

static void *
workers_store(void *db_path, char *err, size_t errlen)
{
	return store_open(db_path, err, errlen);
}

static void
workers_unstore(void *ctx)
{
	store_close(ctx);
}

/* The pool's job is the first member of wapd's. */
static void
workers_run(struct pool_job *pj, void *ctx)
{
	struct workers_job	*j = (struct workers_job *)pj;

	j->wj_run(j, ctx);
}

static void
workers_done(struct pool_job *pj)
{
	struct workers_job	*j = (struct workers_job *)pj;

	j->wj_done(j);
}

struct workers *
workers_new(struct event_base *base, int nthreads, const char *db_path,
    size_t max_queued, char *err, size_t errlen)
{
	struct workers	*w = calloc(1, sizeof(*w));

	if (w == NULL)
		snprintf(err, errlen, "out of memory");
	else if ((w->pool = pool_new(base, nthreads, max_queued,
	    db_path != NULL ? workers_store : NULL, workers_unstore,
	    (void *)db_path, err, errlen)) == NULL) {
		free(w);
		w = NULL;
	}
	return w;
}

size_t
workers_pending(struct workers *w)
{
	return pool_pending(w->pool);
}

int
workers_submit(struct workers *w, struct workers_job *j, workers_run_fn run,
    workers_done_fn done)
{
	j->wj_run = run;
	j->wj_done = done;
	return pool_submit(w->pool, &j->wj_job, workers_run, workers_done);
}

void
workers_free(struct workers *w)
{
	if (w == NULL)
		return;
	pool_discard(w->pool);
	free(w);
}
