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

/* The worker threads of livemail-wapd (workers.c). */

#ifndef LM_WAPD_WORKERS_H
#define LM_WAPD_WORKERS_H

#include <stddef.h>

#include <event2/event.h>

#include "pool.h"
#include "store.h"

/*
 * Worker threads for what must not stall the event loop: Argon2id
 * (about 150 ms and 64 MiB a hash) and store writes that wait for
 * fsync. Each thread has its own store connection. run() is called in
 * a worker thread, done() afterwards in the event loop (a pool of
 * core/base/pool.h).
 */
struct workers;
struct workers_job;

typedef void	(*workers_run_fn)(struct workers_job *, struct store *);
typedef void	(*workers_done_fn)(struct workers_job *);

struct workers_job {
	struct pool_job		 wj_job;	/* first: core/base/pool.h */
	workers_run_fn		 wj_run;
	workers_done_fn		 wj_done;
};

struct workers	*workers_new(struct event_base *, int nthreads,
		    const char *db_path, size_t max_queued, char *err,
		    size_t errlen);
/* Queue j; -1 when max_queued jobs wait already (answer 503). */
int		 workers_submit(struct workers *, struct workers_job *j,
		    workers_run_fn run, workers_done_fn done);
/* Jobs queued, running or done but not yet reported. */
size_t		 workers_pending(struct workers *);
/* Stop the threads after the jobs they run; queued jobs are dropped. */
void		 workers_free(struct workers *);

#endif
