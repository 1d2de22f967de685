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
 * A thread pool whose completions come back on the event loop: jobs run
 * in a few threads, each with a context of its own (a store connection),
 * and their done() runs afterwards in the loop, in the order they ended.
 */

#ifndef LM_POOL_H
#define LM_POOL_H

#include <stddef.h>

#include <event2/event.h>

struct pool;
struct pool_job;

/* In a thread, with that thread's context. */
typedef void	(*pool_run_fn)(struct pool_job *, void *ctx);
/* In the event loop, after run. */
typedef void	(*pool_done_fn)(struct pool_job *);
/* A thread's context, made before the threads start: NULL on error. */
typedef void	*(*pool_open_fn)(void *arg, char *err, size_t errlen);
typedef void	(*pool_close_fn)(void *ctx);

/* Embed first in the job's own struct; the pool owns it till done. */
struct pool_job {
	struct pool_job	*pj_next;
	pool_run_fn	 pj_run;
	pool_done_fn	 pj_done;
};

/*
 * nthreads threads (1 to POOL_THREADS_MAX), each with open(arg)'s
 * context (NULL for all when open is NULL), closed by close. At most
 * max_queued jobs wait for a thread. NULL with err on failure.
 */
#define POOL_THREADS_MAX	16

struct pool	*pool_new(struct event_base *, int nthreads,
		    size_t max_queued, pool_open_fn open, pool_close_fn close,
		    void *arg, char *err, size_t errlen);

/* Queue j; -1 when max_queued jobs wait already or the pool stops. */
int		 pool_submit(struct pool *, struct pool_job *j, pool_run_fn run,
		    pool_done_fn done);

/* Jobs queued, running or done but not yet reported. */
size_t		 pool_pending(struct pool *);

/* Run what is queued, then every completion, and free the pool. */
void		 pool_free(struct pool *);

/*
 * Drop what is queued and free the pool after the running jobs end,
 * calling no completion: for a loop that can no longer take them.
 */
void		 pool_discard(struct pool *);

#endif
