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
 * A render worker process (worker.c), forked by the supervisor
 * (renderd.c): it claims jobs from the store under a lease and runs each
 * in a child (job.h).
 */

#ifndef LM_RENDER_WORKER_H
#define LM_RENDER_WORKER_H

#include "conf.h"

/*
 * A worker process: claim, fork, wait (renewing the lease), record the
 * outcome, wake waiters; until stop is set. wake_fd becomes readable
 * when new work may be there. Never returns.
 */
void	render_worker_main(const struct conf *, int index, int wake_fd)
	    __attribute__((noreturn));

#endif
