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

/* core/base/bucket.c: tokens per key per window, keys cut, table bounded. */

#include <stdio.h>
#include <string.h>

#include "bucket.h"
#include "tap.h"

int
main(void)
{
	struct bucket	*b;
	char		 k1[300], k2[300];
	int		 i, ok;

	b = bucket_new(1000, 8);
	tap_ok(b != NULL && bucket_count(b) == 0, "new and empty");
	tap_ok(bucket_take(b, "abcdefgh-one", 1, 10, 0) &&
	    !bucket_take(b, "abcdefgh-two", 1, 10, 0) && bucket_count(b) == 1,
	    "keys equal in their first key_max bytes share a bucket");
	tap_ok(bucket_take(b, "abcdefg", 1, 10, 0) && bucket_count(b) == 2,
	    "a prefix of a key is another key");
	tap_ok(bucket_take(b, "", 1, 10, 0) && !bucket_take(b, "", 1, 10, 5),
	    "the empty key is a key");
	tap_ok(!bucket_take(b, "zero", 0, 10, 0) && bucket_count(b) == 4,
	    "a limit of 0 takes nothing, the key is held");
	tap_ok(!bucket_take(b, "neg", -1, 10, 0), "a negative limit takes "
	    "nothing");
	tap_ok(bucket_take(b, "w", 2, 10, 100) && bucket_take(b, "w", 2, 10,
	    109) && !bucket_take(b, "w", 2, 10, 109) && bucket_take(b, "w", 2,
	    10, 110), "the window starts at the first token, refills whole "
	    "at its end");
	tap_ok(bucket_take(b, "late", 1, 10, -5) && bucket_expire(b, 4) == 0 &&
	    bucket_expire(b, 5) >= 1, "negative times; the window ends at "
	    "now >= start + window");
	i = (int)bucket_count(b);
	tap_ok(i > 0 && bucket_expire(b, 1000) == (size_t)i &&
	    bucket_count(b) == 0, "expire drops every ended window, counted");
	bucket_free(b);
	bucket_free(NULL);
	tap_ok(1, "free of NULL");

	/* Many keys: the table holds all within max_keys, in any slot. */
	b = bucket_new(5000, 64);
	for (i = 0, ok = 1; i < 5000; i++) {
		snprintf(k1, sizeof(k1), "k%d", i);
		ok &= bucket_take(b, k1, 1, 60, 0);
	}
	tap_ok(ok && bucket_count(b) == 5000, "5000 keys held");
	for (i = 0, ok = 1; i < 5000; i++) {
		snprintf(k1, sizeof(k1), "k%d", i);
		ok &= !bucket_take(b, k1, 1, 60, 1);
	}
	tap_ok(ok, "and each counted on its own");
	tap_ok(bucket_take(b, "new", 1, 60, 1) && bucket_take(b, "new", 1, 60,
	    1) && bucket_count(b) == 5000, "full: a new key passes uncounted");
	tap_ok(bucket_take(b, "new", 1, 60, 60) && !bucket_take(b, "new", 1,
	    60, 60) && bucket_count(b) == 1, "full: ended windows make room");
	bucket_free(b);

	/* A table of no keys counts nothing and holds nothing. */
	b = bucket_new(0, 64);
	tap_ok(b != NULL && bucket_take(b, "a", 1, 60, 0) &&
	    bucket_take(b, "a", 1, 60, 0) && bucket_count(b) == 0,
	    "max_keys 0: everything passes, nothing held");
	bucket_free(b);

	/* A key cut at key_max of a long one; key_max 0 makes one key. */
	memset(k1, 'x', sizeof(k1) - 1);
	k1[sizeof(k1) - 1] = '\0';
	memcpy(k2, k1, sizeof(k2));
	k2[sizeof(k2) - 2] = 'y';
	b = bucket_new(10, 0);
	tap_ok(bucket_take(b, k1, 1, 60, 0) && !bucket_take(b, "other", 1,
	    60, 0), "key_max 0: every key is the empty one");
	bucket_free(b);
	b = bucket_new(10, 256);
	tap_ok(bucket_take(b, k1, 1, 60, 0) && !bucket_take(b, k2, 1, 60, 0),
	    "keys cut at 256 bytes: a difference after is not seen");
	bucket_free(b);
	return tap_done();
}
