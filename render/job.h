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
 * One render job in a child process of a worker (job.c): the message's
 * media into the store. The render pool: renderd.c forks workers
 * (worker.h), each worker forks one child per job from its initialised
 * state, so a crash stays local and every synthesis starts from the same
 * espeak-ng state (byte-identical output).
 */

#ifndef LM_RENDER_JOB_H
#define LM_RENDER_JOB_H

#include <stddef.h>

#include "conf.h"
#include "store.h"

/* Exit statuses of a job child, read by its worker. */
#define RENDER_JOB_OK		0
#define RENDER_JOB_RETRY	1	/* runtime failure: try again */
#define RENDER_JOB_BAD		2	/* bad input: fail at once */

/*
 * Where a job's time went, in seconds: loading the message and its
 * character, the pipeline's stages, writing the media to the store; and
 * the child's time on a CPU and waiting for one (runq: a host busy with
 * other work; -1 where the kernel does not say).
 */
struct render_job_times {
	double	setup, speech, anim, frames, encode, store;
	double	cpu, runq;
};

/* Run in every worker once, before it claims anything. */
int	render_job_init(const struct conf *, char *err, size_t errlen);

/*
 * Render one job in a fresh child process (s is the child's own store
 * connection): media into the store, then the job complete. Returns a
 * RENDER_JOB_* status with the times t filled in or, on failure, a
 * reason the user may see.
 */
int	render_job_run(const struct conf *, struct store *s,
	    const struct store_job *, struct render_job_times *t,
	    char *reason, size_t reasonlen);

#endif
