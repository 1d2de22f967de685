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

/* Fixed-window buckets in a chained hash table (core/base/bucket.h). */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bucket.h"

#define BUCKET_SLOTS_MIN	64
#define BUCKET_SLOTS_MAX	(1u << 20)

struct bucket_key {
	struct bucket_key	*next;
	long			 end;		/* the window ends */
	int			 count;		/* tokens taken */
	char			 key[];
};

struct bucket {
	struct bucket_key	**slots;
	size_t			  nslots;	/* a power of two */
	size_t			  n, max, key_max;
	long			  last_expire;
	int			  expired;	/* last_expire is set */
};

struct bucket *
bucket_new(size_t max_keys, size_t key_max)
{
	struct bucket	*b;

	if ((b = calloc(1, sizeof(*b))) == NULL)
		return NULL;
	for (b->nslots = BUCKET_SLOTS_MIN; b->nslots < max_keys &&
	    b->nslots < BUCKET_SLOTS_MAX; b->nslots *= 2)
		;
	if ((b->slots = calloc(b->nslots, sizeof(*b->slots))) == NULL) {
		free(b);
		return NULL;
	}
	b->max = max_keys;
	b->key_max = key_max;
	return b;
}

void
bucket_free(struct bucket *b)
{
	struct bucket_key	*k, *next;
	size_t			 i;

	if (b == NULL)
		return;
	for (i = 0; i < b->nslots; i++)
		for (k = b->slots[i]; k != NULL; k = next) {
			next = k->next;
			free(k);
		}
	free(b->slots);
	free(b);
}

/* FNV-1a, 32 bits, over the first len bytes. */
static uint32_t
bucket_hash(const char *s, size_t len)
{
	uint32_t	h = 2166136261u;

	for (; len > 0; s++, len--)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

static struct bucket_key *
bucket_add(struct bucket *b, size_t slot, const char *key, size_t len,
    long now, int window)
{
	struct bucket_key	*k;

	/* Full: only ended windows make room (once a second at most). */
	if (b->n >= b->max && (!b->expired || now != b->last_expire))
		(void)bucket_expire(b, now);
	if (b->n >= b->max || (k = calloc(1, sizeof(*k) + len + 1)) == NULL)
		return NULL;
	memcpy(k->key, key, len);
	k->end = now + window;
	k->next = b->slots[slot];
	b->slots[slot] = k;
	b->n++;
	return k;
}

int
bucket_take(struct bucket *b, const char *key, int limit, int window,
    long now)
{
	struct bucket_key	*k;
	size_t			 len = strnlen(key, b->key_max), slot;

	slot = bucket_hash(key, len) & (b->nslots - 1);
	for (k = b->slots[slot]; k != NULL; k = k->next)
		if (strncmp(k->key, key, len) == 0 && k->key[len] == '\0')
			break;
	if (k == NULL && (k = bucket_add(b, slot, key, len, now, window)) ==
	    NULL)
		return 1;
	if (now >= k->end) {
		k->end = now + window;
		k->count = 0;
	}
	if (k->count >= limit)
		return 0;
	k->count++;
	return 1;
}

size_t
bucket_expire(struct bucket *b, long now)
{
	struct bucket_key	**kp, *k;
	size_t			  i, dropped = 0;

	for (i = 0; i < b->nslots; i++) {
		kp = &b->slots[i];
		while ((k = *kp) != NULL) {
			if (now >= k->end) {
				*kp = k->next;
				free(k);
				dropped++;
			} else
				kp = &k->next;
		}
	}
	b->n -= dropped;
	b->last_expire = now;
	b->expired = 1;
	return dropped;
}

size_t
bucket_count(const struct bucket *b)
{
	return b->n;
}
