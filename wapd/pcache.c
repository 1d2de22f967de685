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
 * The page cache of livemail-wapd: a hash table of rendered pages with
 * a least-recently-used list, bounded in bytes. Event loop only.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pcache.h"

#define PCACHE_BUCKETS	1024	/* a power of two */

struct pcache_entry {
	struct pcache_entry	*pe_hnext;	/* hash chain */
	struct pcache_entry	*pe_prev;	/* LRU, most recent first */
	struct pcache_entry	*pe_next;
	uint32_t		 pe_hash;
	int			 pe_status;
	char			*pe_key;
	char			*pe_body;
	size_t			 pe_len;
};

struct pcache {
	struct pcache_entry	*buckets[PCACHE_BUCKETS];
	struct pcache_entry	*head, *tail;
	size_t			 max_bytes, bytes, entries;
	uint64_t		 hits, misses;
};

/* FNV-1a, 32 bits. */
static uint32_t
pcache_hash(const char *s)
{
	uint32_t	h = 2166136261u;

	for (; *s != '\0'; s++) {
		h ^= (unsigned char)*s;
		h *= 16777619u;
	}
	return h;
}

struct pcache *
pcache_new(size_t max_bytes)
{
	struct pcache	*pc;

	if ((pc = calloc(1, sizeof(*pc))) == NULL)
		return NULL;
	pc->max_bytes = max_bytes;
	return pc;
}

static void
pcache_unlink(struct pcache *pc, struct pcache_entry *e)
{
	if (e->pe_prev != NULL)
		e->pe_prev->pe_next = e->pe_next;
	else
		pc->head = e->pe_next;
	if (e->pe_next != NULL)
		e->pe_next->pe_prev = e->pe_prev;
	else
		pc->tail = e->pe_prev;
	e->pe_prev = e->pe_next = NULL;
}

static void
pcache_push(struct pcache *pc, struct pcache_entry *e)
{
	e->pe_prev = NULL;
	e->pe_next = pc->head;
	if (pc->head != NULL)
		pc->head->pe_prev = e;
	pc->head = e;
	if (pc->tail == NULL)
		pc->tail = e;
}

static void
pcache_drop(struct pcache *pc, struct pcache_entry *e)
{
	struct pcache_entry	**pp;

	pp = &pc->buckets[e->pe_hash & (PCACHE_BUCKETS - 1)];
	while (*pp != e)
		pp = &(*pp)->pe_hnext;
	*pp = e->pe_hnext;
	pcache_unlink(pc, e);
	pc->bytes -= e->pe_len + strlen(e->pe_key);
	pc->entries--;
	free(e->pe_key);
	free(e->pe_body);
	free(e);
}

static struct pcache_entry *
pcache_find(struct pcache *pc, const char *key, uint32_t h)
{
	struct pcache_entry	*e;

	for (e = pc->buckets[h & (PCACHE_BUCKETS - 1)]; e != NULL;
	    e = e->pe_hnext)
		if (e->pe_hash == h && strcmp(e->pe_key, key) == 0)
			return e;
	return NULL;
}

const char *
pcache_get(struct pcache *pc, const char *key, size_t *len, int *status)
{
	struct pcache_entry	*e;

	if ((e = pcache_find(pc, key, pcache_hash(key))) == NULL) {
		pc->misses++;
		return NULL;
	}
	pc->hits++;
	pcache_unlink(pc, e);
	pcache_push(pc, e);
	*len = e->pe_len;
	*status = e->pe_status;
	return e->pe_body;
}

int
pcache_put(struct pcache *pc, const char *key, int status, const char *body,
    size_t len)
{
	struct pcache_entry	*e;
	uint32_t		 h = pcache_hash(key);
	size_t			 klen = strlen(key);

	if (len + klen > pc->max_bytes / 4)
		return -1;	/* one page may not push out most others */
	if ((e = pcache_find(pc, key, h)) != NULL)
		pcache_drop(pc, e);
	while (pc->tail != NULL && pc->bytes + len + klen > pc->max_bytes)
		pcache_drop(pc, pc->tail);
	if ((e = calloc(1, sizeof(*e))) == NULL)
		return -1;
	if ((e->pe_key = strdup(key)) == NULL ||
	    (e->pe_body = malloc(len ? len : 1)) == NULL) {
		free(e->pe_key);
		free(e);
		return -1;
	}
	memcpy(e->pe_body, body, len);
	e->pe_len = len;
	e->pe_status = status;
	e->pe_hash = h;
	e->pe_hnext = pc->buckets[h & (PCACHE_BUCKETS - 1)];
	pc->buckets[h & (PCACHE_BUCKETS - 1)] = e;
	pcache_push(pc, e);
	pc->bytes += len + klen;
	pc->entries++;
	return 0;
}

void
pcache_clear(struct pcache *pc)
{
	while (pc->head != NULL)
		pcache_drop(pc, pc->head);
}

void
pcache_stats(const struct pcache *pc, size_t *entries, size_t *bytes,
    uint64_t *hits, uint64_t *misses)
{
	*entries = pc->entries;
	*bytes = pc->bytes;
	*hits = pc->hits;
	*misses = pc->misses;
}

void
pcache_free(struct pcache *pc)
{
	if (pc == NULL)
		return;
	pcache_clear(pc);
	free(pc);
}
