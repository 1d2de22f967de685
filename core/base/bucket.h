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
 * Rate limits in memory: a bucket of `limit` tokens per key, filled
 * whole again when its window of `window` seconds ends (a fixed-window
 * counter), in a hash table of at most max_keys keys. No clock of its
 * own: the caller says what time it is.
 */

#ifndef LM_BUCKET_H
#define LM_BUCKET_H

#include <stddef.h>

struct bucket;

/* Keys longer than key_max bytes are cut to it. NULL without memory. */
struct bucket	*bucket_new(size_t max_keys, size_t key_max);
void		 bucket_free(struct bucket *);

/*
 * Take one token of key's bucket at now (seconds): 1 if there was one,
 * 0 when limit were taken in this window. A new key when the table is
 * full passes uncounted (1) unless ended windows make room, so memory
 * stays bounded and an attacker cannot lock others out by filling it.
 */
int		 bucket_take(struct bucket *, const char *key, int limit,
		    int window, long now);

/* Forget the keys whose window has ended by now; returns how many. */
size_t		 bucket_expire(struct bucket *, long now);

/* Keys held. */
size_t		 bucket_count(const struct bucket *);

#endif
