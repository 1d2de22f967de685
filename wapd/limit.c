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
 * Rate limits of livemail-wapd (livemail.conf(5), limits): buckets of
 * core/base/bucket.h, keys cut at 79 bytes. No clock of its own.
 */

#include <stdlib.h>

#include "bucket.h"
#include "limit.h"

#define LIMIT_KEY_MAX	79	/* longer keys are cut */

struct limit {
	struct bucket	*b;
};

struct limit *
limit_new(size_t max_keys)
{
	struct limit	*l;

	if ((l = malloc(sizeof(*l))) == NULL)
		return NULL;
	if ((l->b = bucket_new(max_keys, LIMIT_KEY_MAX)) == NULL) {
		free(l);
		return NULL;
	}
	return l;
}

void
limit_free(struct limit *l)
{
	if (l != NULL)
		bucket_free(l->b);
	free(l);
}

size_t
limit_expire(struct limit *l, time_t now)
{
	return bucket_expire(l->b, (long)now);
}

int
limit_hit(struct limit *l, const char *key, int max, int window, time_t now)
{
	return bucket_take(l->b, key, max, window, (long)now);
}
