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

/* The page cache of livemail-wapd (pcache.c). */

#ifndef LM_WAPD_PCACHE_H
#define LM_WAPD_PCACHE_H

#include <stddef.h>
#include <stdint.h>

/*
 * Page cache: rendered pages by key, least recently used out first,
 * at most max_bytes of bodies. Keys carry the store generation, the
 * viewer and the markup, so an entry is never wrong, only unused.
 */
struct pcache;

struct pcache	*pcache_new(size_t max_bytes);
void		 pcache_free(struct pcache *);
/* The cached body of key (valid until the next put or clear), or NULL. */
const char	*pcache_get(struct pcache *, const char *key, size_t *len,
		    int *status);
/* Store a copy; -1 when out of memory (the page is simply not kept). */
int		 pcache_put(struct pcache *, const char *key, int status,
		    const char *body, size_t len);
void		 pcache_clear(struct pcache *);
void		 pcache_stats(const struct pcache *, size_t *entries,
		    size_t *bytes, uint64_t *hits, uint64_t *misses);

#endif
