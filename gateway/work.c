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

/* The gateway's pools: threads with a store connection each. */

#include <stddef.h>

#include "store.h"
#include "work.h"

static void *
work_open(void *db_path, char *err, size_t errlen)
{
	return store_open(db_path, err, errlen);
}

static void
work_close(void *s)
{
	store_close(s);
}

struct pool *
work_pool_new(struct event_base *base, int nthreads, const char *db_path,
    size_t max_queued, char *err, size_t errlen)
{
	return pool_new(base, nthreads, max_queued, db_path ? work_open : NULL,
	    work_close, (void *)db_path, err, errlen);
}
