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

/* Rate limits of livemail-wapd (limit.c). */

#ifndef LM_WAPD_LIMIT_H
#define LM_WAPD_LIMIT_H

#include <stddef.h>
#include <time.h>

/*
 * Rate limits: count events per key in fixed windows, at most max_keys
 * keys (new keys pass uncounted when full, so memory stays bounded).
 */
struct limit;

struct limit	*limit_new(size_t max_keys);
void		 limit_free(struct limit *);
/* 1 if one more event of key fits max per window seconds (counted). */
int		 limit_hit(struct limit *, const char *key, int max,
		    int window, time_t now);
/* Forget windows that ended; returns how many keys went. */
size_t		 limit_expire(struct limit *, time_t now);

#endif
