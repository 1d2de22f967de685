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

/* core/store/store.c: the login tokens of migration 3. */

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

int
main(void)
{
	char		 tmpl[] = "/tmp/t_store_login.XXXXXX", path[256];
	char		 err[512], tok[STORE_TOKEN_MAX], tok2[STORE_TOKEN_MAX];
	struct store	*s;
	struct testraw	*db;
	int64_t		 u1, u2, who = 0;

	if (mkdtemp(tmpl) == NULL)
		return 1;
	snprintf(path, sizeof(path), "%s/db", tmpl);
	s = store_open(teststore_db(path), err, sizeof(err));
	tap_ok(s != NULL && store_schema_version(s) >= 3,
	    "schema has the login table (version %d)",
	    s ? store_schema_version(s) : -1);
	store_user_add(s, "+385911111111", NULL, "h", NULL, &u1);
	store_user_add(s, "+385912222222", NULL, "h", NULL, &u2);

	tap_ok(store_login_add(s, u1, 60, tok, sizeof(tok)) == 0 &&
	    strlen(tok) == 26, "add gives a 128-bit token");
	tap_ok(store_login_add(s, u1, 60, tok2, sizeof(tok2)) == 0 &&
	    strcmp(tok, tok2) != 0, "each token is fresh");
	tap_ok(store_login_get(s, tok, &who) == 0 && who == u1,
	    "get finds its user");
	tap_ok(store_login_get(s, "nosuchtoken", &who) == STORE_NOTFOUND,
	    "unknown token");
	tap_ok(store_login_add(s, 999, 60, tok2, sizeof(tok2)) ==
	    STORE_CONFLICT && tok2[0] == '\0', "no such user");
	tap_ok(store_login_add(s, u1, 60, tok2, 8) == -1,
	    "a buffer too small is refused");
	store_user_set_flags(s, u1, 1, 1);
	tap_ok(store_login_get(s, tok, &who) == STORE_NOTFOUND,
	    "a blocked user's token does not work");
	store_user_set_flags(s, u1, 1, 0);
	tap_ok(store_login_delete(s, tok) == 0 &&
	    store_login_get(s, tok, &who) == STORE_NOTFOUND,
	    "delete ends a token");
	tap_ok(store_login_delete(s, tok) == STORE_NOTFOUND,
	    "delete twice: not found");

	/* Expiry: age a token by hand. */
	tap_ok(store_login_add(s, u2, 60, tok, sizeof(tok)) == 0,
	    "another token");
	if ((db = testraw_open(teststore_db(path))) != NULL)
		testraw_exec(db, "UPDATE login SET expires = 1");
	testraw_close(db);
	tap_ok(store_login_get(s, tok, &who) == STORE_NOTFOUND,
	    "an expired token does not work");
	tap_ok(store_login_purge(s) == 2, "purge removes the expired ones");
	tap_ok(store_login_purge(s) == 0, "nothing left to purge");
	tap_ok(store_check(s, err, sizeof(err)) == 0, "store still sound");
	store_close(s);
	teststore_remove(tmpl, "db");
	rmdir(tmpl);
	return tap_done();
}
