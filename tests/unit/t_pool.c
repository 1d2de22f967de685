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

/* core/base/pool.c: jobs in threads, completions in the loop, in order. */

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/event.h>

#include "pool.h"
#include "tap.h"

#define T_JOBS	200

struct t_job {
	struct pool_job	 j;		/* first */
	int		 n;
	void		*ctx;		/* the thread's, seen by run */
	int		*order;		/* completions, in the order run */
	int		*ndone;
	struct event_base *base;
	int		 stop_at;
};

static int		t_opened, t_closed;
static pthread_mutex_t	t_mtx = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t	t_cond = PTHREAD_COND_INITIALIZER;
static int		t_gate_in, t_gate_open;

static void *
t_open(void *arg, char *err, size_t errlen)
{
	int	*ctx;

	if (strcmp(arg, "fail") == 0) {
		snprintf(err, errlen, "cannot open %s", (char *)arg);
		return NULL;
	}
	if ((ctx = malloc(sizeof(*ctx))) == NULL)
		return NULL;
	*ctx = ++t_opened;
	return ctx;
}

static void
t_close(void *ctx)
{
	t_closed++;
	free(ctx);
}

static void
t_run(struct pool_job *pj, void *ctx)
{
	struct t_job	*t = (struct t_job *)pj;

	pthread_mutex_lock(&t_mtx);
	t->ctx = ctx;
	pthread_mutex_unlock(&t_mtx);
}

/* Holds its thread until the test opens the gate. */
static void
t_gate(struct pool_job *pj, void *ctx)
{
	t_run(pj, ctx);
	pthread_mutex_lock(&t_mtx);
	t_gate_in = 1;
	pthread_cond_broadcast(&t_cond);
	while (!t_gate_open)
		pthread_cond_wait(&t_cond, &t_mtx);
	pthread_mutex_unlock(&t_mtx);
}

static void
t_done(struct pool_job *pj)
{
	struct t_job	*t = (struct t_job *)pj;

	t->order[(*t->ndone)++] = t->n;
	if (*t->ndone == t->stop_at)
		event_base_loopbreak(t->base);
}

int
main(void)
{
	struct event_base	*base = event_base_new();
	struct pool		*p;
	struct t_job		 jobs[T_JOBS], extra[4];
	int			 order[T_JOBS + 8], ndone = 0, i, ok;
	char			 err[128];

	tap_ok(pool_new(base, 0, 10, NULL, NULL, NULL, err, sizeof(err)) ==
	    NULL && strstr(err, "threads") != NULL, "no threads: refused");
	tap_ok(pool_new(base, POOL_THREADS_MAX + 1, 10, NULL, NULL, NULL, err,
	    sizeof(err)) == NULL, "too many threads: refused");
	tap_ok(pool_new(base, 2, 10, t_open, t_close, "fail", err,
	    sizeof(err)) == NULL && strcmp(err, "cannot open fail") == 0,
	    "a context that cannot open fails the pool, with its reason");

	p = pool_new(base, 3, T_JOBS, t_open, t_close, "db", err,
	    sizeof(err));
	tap_ok(p != NULL && t_opened == 3, "three threads, three contexts");
	memset(jobs, 0, sizeof(jobs));
	for (i = 0, ok = 1; i < T_JOBS; i++) {
		jobs[i].n = i;
		jobs[i].order = order;
		jobs[i].ndone = &ndone;
		jobs[i].base = base;
		jobs[i].stop_at = T_JOBS;
		ok &= pool_submit(p, &jobs[i].j, t_run, t_done) == 0;
	}
	tap_ok(ok, "%d jobs queued", T_JOBS);
	tap_ok(pool_pending(p) == T_JOBS, "all pending before the loop");
	event_base_dispatch(base);
	tap_ok(ndone == T_JOBS, "every completion ran in the loop");
	tap_ok(pool_pending(p) == 0, "none pending after");
	for (i = 0, ok = 1; i < T_JOBS; i++)
		ok &= jobs[i].ctx != NULL && *(int *)jobs[i].ctx >= 1 &&
		    *(int *)jobs[i].ctx <= 3;
	tap_ok(ok, "each run saw its thread's context");
	pool_free(p);
	tap_ok(t_closed == 3, "free closes the contexts");

	/*
	 * A bound on what waits: the first job holds the one thread, two
	 * more wait, the fourth is refused; free runs the queue and every
	 * completion.
	 */
	p = pool_new(base, 1, 2, NULL, NULL, NULL, err, sizeof(err));
	ndone = 0;
	memset(extra, 0, sizeof(extra));
	for (i = 0; i < 4; i++) {
		extra[i].n = i;
		extra[i].order = order;
		extra[i].ndone = &ndone;
		extra[i].base = base;
		extra[i].stop_at = -1;
	}
	ok = pool_submit(p, &extra[0].j, t_gate, t_done) == 0;
	pthread_mutex_lock(&t_mtx);
	while (!t_gate_in)
		pthread_cond_wait(&t_cond, &t_mtx);
	pthread_mutex_unlock(&t_mtx);
	ok &= pool_submit(p, &extra[1].j, t_run, t_done) == 0 &&
	    pool_submit(p, &extra[2].j, t_run, t_done) == 0;
	tap_ok(ok && pool_submit(p, &extra[3].j, t_run, t_done) == -1,
	    "max_queued bounds the jobs waiting, not those running");
	tap_ok(pool_pending(p) == 3, "pending counts the running one too");
	pthread_mutex_lock(&t_mtx);
	t_gate_open = 1;
	pthread_cond_broadcast(&t_cond);
	pthread_mutex_unlock(&t_mtx);
	pool_free(p);
	tap_ok(ndone == 3, "free runs what was queued and its completions");
	for (i = 1, ok = 1; i < ndone; i++)
		ok &= order[i] > order[i - 1];
	tap_ok(ok, "completions in the order the jobs ran");

	/* Discard: what waits is dropped and no completion runs. */
	p = pool_new(base, 1, 8, NULL, NULL, NULL, err, sizeof(err));
	ndone = 0;
	for (i = 0; i < 4; i++)
		(void)pool_submit(p, &extra[i].j, t_run, t_done);
	pool_discard(p);
	tap_ok(ndone == 0, "discard calls no completion");
	event_base_free(base);
	return tap_done();
}
