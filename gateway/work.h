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
 * Work off the event loop: a pool (core/base/pool.h) of threads, each
 * with its own store connection (or none), runs jobs that may block
 * (SQLite commits with synchronous=FULL, Argon2id verification, photo
 * decoding); a job's run gets its thread's struct store * as ctx.
 */

#ifndef LM_WORK_H
#define LM_WORK_H

#include <stddef.h>

#include <event2/event.h>

#include "pool.h"

/* nthreads threads with a store on db_path each (NULL: no store). */
struct pool	*work_pool_new(struct event_base *, int nthreads,
		    const char *db_path, size_t max_queued, char *err,
		    size_t errlen);

#endif
