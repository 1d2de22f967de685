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

/* Unit tests of livemail-wapd's page cache and rate limits. */

#include <stdio.h>
#include <string.h>

#include "bucket.h"
#include "pcache.h"
#include "tap.h"

static void
test_pcache(void)
{
	struct pcache	*pc = pcache_new(4096);
	const char	*b;
	char		 key[32], body[600];
	size_t		 len, entries, bytes;
	uint64_t	 hits, misses;
	int		 status, i;

	tap_ok(pc != NULL, "cache made");
	tap_ok(pcache_get(pc, "a", &len, &status) == NULL, "miss");
	tap_ok(pcache_put(pc, "a", 200, "hello", 5) == 0, "put");
	b = pcache_get(pc, "a", &len, &status);
	tap_ok(b != NULL && len == 5 && memcmp(b, "hello", 5) == 0 &&
	    status == 200, "hit gives the body and status");
	tap_ok(pcache_put(pc, "a", 200, "bye", 3) == 0 &&
	    (b = pcache_get(pc, "a", &len, &status)) != NULL && len == 3,
	    "put replaces");
	memset(body, 'x', sizeof(body));
	tap_ok(pcache_put(pc, "huge", 200, body, 1100) == -1,
	    "a page over a quarter of the cache is not kept");
	for (i = 0; i < 20; i++) {
		snprintf(key, sizeof(key), "k%d", i);
		pcache_put(pc, key, 200, body, 500);
	}
	pcache_stats(pc, &entries, &bytes, &hits, &misses);
	tap_ok(bytes <= 4096 && entries < 20, "bounded in bytes");
	tap_ok(pcache_get(pc, "k19", &len, &status) != NULL &&
	    pcache_get(pc, "k0", &len, &status) == NULL,
	    "least recently used went first");
	pcache_clear(pc);
	pcache_stats(pc, &entries, &bytes, &hits, &misses);
	tap_ok(entries == 0 && bytes == 0 && hits == 3, "clear");
	pcache_free(pc);
}

static void
test_limit(void)
{
	/* wapd's request limit: the bucket of core/base, as it uses it. */
	struct bucket	*l = bucket_new(2, 79);
	int		 i, ok = 1;

	tap_ok(l != NULL, "limits made");
	for (i = 0; i < 3; i++)
		ok &= bucket_take(l, "a", 3, 60, 1000);
	tap_ok(ok, "three in a window pass");
	tap_ok(!bucket_take(l, "a", 3, 60, 1001), "the fourth does not");
	tap_ok(bucket_take(l, "b", 3, 60, 1001), "another key has its own");
	tap_ok(bucket_take(l, "c", 1, 60, 1001) && bucket_take(l, "c", 1, 60,
	    1001), "full table: new keys pass uncounted");
	tap_ok(bucket_take(l, "a", 3, 60, 1060), "a new window");
	tap_ok(bucket_expire(l, 2000) == 2, "ended windows expire");
	bucket_free(l);
}

int
main(void)
{
	test_pcache();
	test_limit();
	return tap_done();
}
