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
 * The store's characters: a user's talking faces, their model folder
 * and mask (livemail-mask(5)), public or the owner's own.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "store.h"
#include "store_int.h"

static void
store_row_character(struct store_cur *st, void *p)
{
	struct store_character	*c = p;

	memset(c, 0, sizeof(*c));
	store_cols(st, "IIsissIs", &c->id, &c->owner, STORE_STR(c->name),
	    &c->public, STORE_STR(c->model), STORE_STR(c->mask), &c->created,
	    STORE_STR(c->voice));
}

int
store_character_add(struct store *s, struct store_character *c)
{
	int	rv;

	c->created = store_now();
	rv = store_run(s, Q_CHAR_ADD, "IsissI", c->owner, c->name,
	    c->public ? 1 : 0, c->model, c->mask, c->created);
	if (rv == STORE_CONFLICT)
		store_err(s, "no such owner");
	if (rv == 0)
		c->id = store_last_id(s);
	return rv;
}

int
store_character_set_voice(struct store *s, int64_t id, const char *voice)
{
	return store_change(s, STORE_NOTFOUND, Q_CHAR_VOICE, "Is", id, voice);
}

int
store_character_get(struct store *s, int64_t id, struct store_character *c)
{
	return store_row(s, Q_CHAR_GET, store_row_character, c, "I", id);
}

int
store_character_set_model(struct store *s, int64_t id, const char *model,
    const char *mask)
{
	return store_change(s, STORE_NOTFOUND, Q_CHAR_MODEL, "Iss", id, model,
	    mask);
}

int
store_character_list(struct store *s, int64_t viewer, int offset, int limit,
    int (*cb)(void *, const struct store_character *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_CHAR_LIST, "Iii", viewer,
			    offset < 0 ? 0 : offset, limit <= 0 ? -1 : limit);

	STORE_LIST(s, Q_CHAR_LIST, st, struct store_character,
	    store_row_character, cb, arg);
}

int
store_character_list_all(struct store *s,
    int (*cb)(void *, const struct store_character *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_CHAR_ALL, "");

	STORE_LIST(s, Q_CHAR_ALL, st, struct store_character,
	    store_row_character, cb, arg);
}

int
store_character_delete(struct store *s, int64_t id, int64_t owner)
{
	return store_change(s, STORE_CONFLICT, Q_CHAR_DELETE, "II", id,
	    owner);
}
