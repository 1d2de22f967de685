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
 * What the store test programs share: a message and a delivery to
 * submit, and the removal of a database with the files SQLite keeps
 * beside it. Header-only, as tap.h is.
 */
#ifndef LM_TESTSTORE_H
#define LM_TESTSTORE_H

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "store.h"

/* A message in English from sender, with character, to recipient. */
static __attribute__((unused)) void
teststore_message(struct store_message *m, int64_t sender,
    int64_t character, const char *recipient, const char *text)
{
	memset(m, 0, sizeof(*m));
	m->sender = sender;
	m->character = character;
	snprintf(m->recipient, sizeof(m->recipient), "%s", recipient);
	snprintf(m->text, sizeof(m->text), "%s", text);
	snprintf(m->voice, sizeof(m->voice), "en");
}

/* A delivery of a message to address over channel. */
static __attribute__((unused)) void
teststore_delivery(struct store_delivery *d, const char *channel,
    const char *address)
{
	snprintf(d->channel, sizeof(d->channel), "%s", channel);
	snprintf(d->address, sizeof(d->address), "%s", address);
}

/* A list callback's body that counts the rows in *(int *)arg. */
static __attribute__((unused)) int
teststore_count(void *arg)
{
	(*(int *)arg)++;
	return 0;
}

/* Remove dir/name and its -wal, -shm and -journal files (sqlite3 WAL). */
static __attribute__((unused)) void
teststore_remove(const char *dir, const char *name)
{
	static const char	*sfx[] = { "", "-wal", "-shm", "-journal" };
	char			 path[512];
	size_t			 i;

	for (i = 0; i < sizeof(sfx) / sizeof(sfx[0]); i++) {
		snprintf(path, sizeof(path), "%s/%s%s", dir, name, sfx[i]);
		unlink(path);
	}
}

#endif /* LM_TESTSTORE_H */
