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
 * livemail-gateway's rate limits (core/base/bucket.c with 64-byte keys):
 * fixed windows per key, bounded memory.
 */

#include <stdio.h>
#include <string.h>

#include "bucket.h"
#include "gateway_state.h"
#include "tap.h"

int
main(void)
{
	struct bucket	*rl = bucket_new(4, SERVER_RL_KEY_MAX);
	char		 key[200];
	int		 i, ok;

	tap_ok(rl != NULL, "new");
	for (i = 0, ok = 1; i < 3; i++)
		ok &= bucket_take(rl, "a:1.2.3.4", 3, 60, 1000);
	tap_ok(ok, "three within a limit of three");
	tap_ok(!bucket_take(rl, "a:1.2.3.4", 3, 60, 1000),
	    "the fourth is over");
	tap_ok(!bucket_take(rl, "a:1.2.3.4", 3, 60, 1059),
	    "still over until the window ends");
	tap_ok(bucket_take(rl, "a:1.2.3.4", 3, 60, 1060),
	    "a new window counts afresh");
	tap_ok(bucket_take(rl, "a:5.6.7.8", 3, 60, 1000),
	    "another key has its own count");
	tap_ok(bucket_count(rl) == 2, "two keys held");
	tap_ok(bucket_take(rl, "u:+385911234567", 1, 3600, 1000) &&
	    !bucket_take(rl, "u:+385911234567", 1, 3600, 4599) &&
	    bucket_take(rl, "u:+385911234567", 1, 3600, 4600),
	    "an hour's window");
	bucket_take(rl, "x", 1, 10, 1000);
	tap_ok(bucket_count(rl) == 4, "four keys: full");
	tap_ok(bucket_take(rl, "y", 1, 10, 1001) &&
	    bucket_take(rl, "y", 1, 10, 1001) && bucket_count(rl) == 4,
	    "full: a new key passes uncounted");
	tap_ok(!bucket_take(rl, "x", 1, 10, 1001),
	    "full: known keys are still limited");
	tap_ok(bucket_take(rl, "z", 1, 10, 1100) && bucket_count(rl) < 4,
	    "full: ended windows make room");
	i = (int)bucket_count(rl);
	tap_ok(bucket_expire(rl, 100000) == (size_t)i &&
	    bucket_count(rl) == 0, "expire drops every ended window");
	memset(key, 'k', sizeof(key) - 1);
	key[sizeof(key) - 1] = '\0';
	tap_ok(bucket_take(rl, key, 1, 10, 0) &&
	    !bucket_take(rl, key, 1, 10, 0), "a long key is cut, still "
	    "counted");
	bucket_free(rl);
	return tap_done();
}
