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
 * Unit tests of the store queries livemail-wapd added: the inbox, media
 * without their bytes, a new PIN, and the session of a number.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

struct seen {
	int	n;
	char	first[STORE_TEXT_MAX];
};

static int
seen_cb(void *arg, const struct store_message *m)
{
	struct seen	*s = arg;

	if (s->n++ == 0)
		snprintf(s->first, sizeof(s->first), "%s", m->text);
	return 0;
}

static int64_t
submit(struct store *s, int64_t from, int64_t ch, const char *to,
    const char *text)
{
	struct store_message	m;

	memset(&m, 0, sizeof(m));
	m.sender = from;
	m.character = ch;
	snprintf(m.recipient, sizeof(m.recipient), "%s", to);
	snprintf(m.text, sizeof(m.text), "%s", text);
	snprintf(m.voice, sizeof(m.voice), "en");
	return store_message_submit(s, &m, NULL, 0) == 0 ? m.id : 0;
}

int
main(void)
{
	char			 path[] = "/tmp/lm-t-store-wapd.XXXXXX", db[64];
	char			 err[256];
	struct store		*s;
	struct store_character	 c;
	struct store_media	 md;
	struct store_session	 ses;
	struct store_user	 u;
	struct seen		 seen;
	int64_t			 a, b, m1;

	if (mkdtemp(path) == NULL)
		return 1;
	snprintf(db, sizeof(db), "%s/t.db", path);
	s = store_open(teststore_db(db), err, sizeof(err));
	tap_ok(s != NULL, "store opens at schema %d", store_schema_latest());
	if (s == NULL)
		return tap_done();
	store_user_add(s, "+385911234567", "Ann@Example.org", "", "", &a);
	store_user_add(s, "+385917654321", NULL, "", "", &b);
	memset(&c, 0, sizeof(c));
	c.owner = a;
	snprintf(c.name, sizeof(c.name), "Ann");
	store_character_add(s, &c);

	m1 = submit(s, a, c.id, "+385917654321", "one");
	submit(s, a, c.id, "ann@example.org", "two");
	submit(s, b, c.id, "+385917654321", "three");
	memset(&seen, 0, sizeof(seen));
	tap_ok(store_message_inbox(s, "+385917654321", NULL, 0, 10, seen_cb,
	    &seen) == 0 && seen.n == 2 && strcmp(seen.first, "three") == 0,
	    "inbox by number, newest first");
	memset(&seen, 0, sizeof(seen));
	store_message_inbox(s, "+385911234567", "ANN@example.ORG", 0, 10,
	    seen_cb, &seen);
	tap_ok(seen.n == 1 && strcmp(seen.first, "two") == 0,
	    "inbox by e-mail address, in any case");
	memset(&seen, 0, sizeof(seen));
	store_message_inbox(s, "+385917654321", "", 1, 10, seen_cb, &seen);
	tap_ok(seen.n == 1 && strcmp(seen.first, "one") == 0, "inbox offset");
	memset(&seen, 0, sizeof(seen));
	store_message_inbox(s, "", NULL, 0, 10, seen_cb, &seen);
	tap_ok(seen.n == 0, "no address, no messages");

	tap_ok(store_media_put(s, m1, 0, "mp4", "video/mp4", "0123456789",
	    10) == 0, "media stored");
	tap_ok(store_media_stat(s, m1, 0, "mp4", &md) == 0 && md.len == 10 &&
	    md.bytes == NULL && strcmp(md.mime, "video/mp4") == 0 &&
	    strlen(md.etag) == 26, "stat: length, type and ETag, no bytes");
	tap_ok(store_media_stat(s, m1, 0, "gif", &md) == STORE_NOTFOUND,
	    "stat of missing media");

	tap_ok(store_user_set_pin(s, b, "$argon2id$x") == 0 &&
	    store_user_get(s, b, &u) == 0 &&
	    strcmp(u.pin_hash, "$argon2id$x") == 0, "a new PIN hash");
	tap_ok(store_user_set_pin(s, 9999, "x") == STORE_NOTFOUND,
	    "no such user");

	store_session_add(s, "aaaaaaaaaaaaaaaaaaaaaaaaaa", a, "wap", "c1", 60);
	tap_ok(store_session_get(s, "aaaaaaaaaaaaaaaaaaaaaaaaaa", &ses) == 0 &&
	    strcmp(ses.csrf, "c1") == 0 && ses.user == a,
	    "a session is found by its token");
	store_session_add(s, "dddddddddddddddddddddddddd", b, "wap", "c4", -1);
	tap_ok(store_session_get(s, "dddddddddddddddddddddddddd", &ses) ==
	    STORE_NOTFOUND, "expired sessions are not found");
	tap_ok(store_check(s, err, sizeof(err)) == 0, "store sound");
	store_close(s);
	teststore_remove(path, "t.db");
	rmdir(path);
	return tap_done();
}
