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
 * core/store/store_limit.c and the proving of numbers and addresses
 * (store_user.c): the limiter shared by two store handles as by wapd
 * and the gateway, doubling pauses, the soft per-account cap, codes,
 * hashed tokens, MO proofs, e-mail links and the migration that voids
 * sessions kept in the clear.
 */

#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "conf.h"
#include "store.h"
#include "store_limit.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

static char	tmpl[] = "/tmp/t_store_limit.XXXXXX", path[256];

/* The store the raw helpers read: the SQLite file, or the test's. */
static const char	*where = path;

/* The first column of sql's row in the store at p, read past its API. */
static int64_t
sql_int_at(const char *p, const char *sql)
{
	struct testraw	*db;
	int64_t		 v = -1;

	if ((db = testraw_open(p)) != NULL)
		v = testraw_int(db, sql);
	testraw_close(db);
	return v;
}

static int64_t
sql_int(const char *sql)
{
	return sql_int_at(where, sql);
}

static void
sql_exec(const char *sql)
{
	struct testraw	*db;

	if ((db = testraw_open(where)) != NULL)
		testraw_exec(db, sql);
	testraw_close(db);
}

static void
test_take(struct store *s)
{
	const struct store_limit	l = { 3, 60, 0 }, p = { 2, 100, 1 };
	char				big[STORE_LIMIT_KEY_MAX + 2], sql[128];
	int64_t				wait = 0;
	int				i, ok = 1;

	for (i = 0; i < 3; i++)
		ok &= store_limit_take(s, "k", &l, NULL) == 1;
	tap_ok(ok, "three in a window fit");
	tap_ok(store_limit_take(s, "k", &l, &wait) == 0 && wait > 0 &&
	    wait <= 60, "the fourth does not, for the rest of the window");
	tap_ok(store_limit_take(s, "other", &l, NULL) == 1,
	    "another key counts alone");
	ok = store_limit_take(s, "p", &p, NULL) == 1 &&
	    store_limit_take(s, "p", &p, NULL) == 1;
	tap_ok(ok && store_limit_take(s, "p", &p, &wait) == 0 && wait == 100,
	    "over the max: a pause of one window");
	tap_ok(store_limit_take(s, "p", &p, &wait) == 0 && wait <= 100 &&
	    wait > 0, "nothing fits during the pause");
	snprintf(sql, sizeof(sql), "UPDATE limiter SET until = %lld,"
	    " since = %lld WHERE key = 'p'", (long long)time(NULL) - 1,
	    (long long)time(NULL) - 1);
	sql_exec(sql);
	ok = store_limit_take(s, "p", &p, NULL) == 1 &&
	    store_limit_take(s, "p", &p, NULL) == 1;
	tap_ok(ok && store_limit_take(s, "p", &p, &wait) == 0 && wait == 200,
	    "after it, the next pause is twice as long");
	tap_ok(store_limit_forget(s, "p") == 0 &&
	    store_limit_take(s, "p", &p, NULL) == 1, "forgotten: it fits");
	memset(big, 'x', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	tap_ok(store_limit_take(s, big, &l, NULL) == -1,
	    "a key too long is refused");
	tap_ok(store_limit_take(s, "k", &(struct store_limit){ 0, 60, 0 },
	    NULL) == -1, "a limit of 0 is refused");
}

/* Guesses through two handles, as wapd and the gateway make them. */
static void
test_guess(struct store *a, struct store *b)
{
	struct conf	c;
	int		i, ok = 1;

	conf_defaults(&c);
	for (i = 0; i < 5; i++)
		ok &= store_guess_take(i % 2 ? a : b, &c.limits,
		    "+385911111111", "192.0.2.1") == 1;
	tap_ok(ok, "five guesses, split between two processes, go on");
	tap_ok(store_guess_take(a, &c.limits, "+385911111111",
	    "192.0.2.1") == 0 && store_guess_take(b, &c.limits,
	    "+385911111111", "192.0.2.1") == 0, "the sixth is refused by both");
	tap_ok(store_guess_take(b, &c.limits, "+385911111111",
	    "192.0.2.2") == 1, "another address still may");
	for (i = 0, ok = 1; i < 5; i++)
		ok &= store_guess_take(a, &c.limits, "nobody@example.org",
		    "192.0.2.3") == 1;
	tap_ok(ok && store_guess_take(b, &c.limits, "nobody@example.org",
	    "192.0.2.3") == 0, "an account that does not exist alike");
	tap_ok(store_guess_right(a, "+385911111111", "192.0.2.2") == 0 &&
	    sql_int("SELECT count(*) FROM limiter WHERE key = "
	    "'guess:+385911111111 192.0.2.2'") == 0,
	    "a right guess forgets the pair");
	c.limits.account_guesses = 3;
	c.limits.login_guesses = 2;
	tap_ok(store_guess_take(a, &c.limits, "+385912222222", "192.0.2.4") &&
	    store_guess_take(a, &c.limits, "+385912222222", "192.0.2.5") &&
	    store_guess_take(a, &c.limits, "+385912222222", "192.0.2.6") &&
	    store_guess_take(b, &c.limits, "+385912222222", "192.0.2.7") == 0,
	    "many addresses together meet the account's cap");
	c.limits.rate_limits = 0;
	tap_ok(store_guess_take(a, &c.limits, "+385911111111",
	    "192.0.2.1") == 1, "limits off: guesses go on");
}

static void
test_account(struct store *a, struct store *b)
{
	struct conf	c;

	conf_defaults(&c);
	c.limits.messages_per_hour = 2;
	tap_ok(store_limit_account(a, &c.limits, "send", 7) == 1 &&
	    store_limit_account(b, &c.limits, "send", 7) == 1 &&
	    store_limit_account(a, &c.limits, "send", 7) == 0,
	    "sends per account per hour, across processes");
	tap_ok(store_limit_account(a, &c.limits, "send", 8) == 1,
	    "another account's are its own");
	c.limits.characters_per_hour = 1;
	tap_ok(store_limit_account(b, &c.limits, "character", 7) == 1 &&
	    store_limit_account(a, &c.limits, "character", 7) == 0,
	    "new characters per account per hour");
	tap_ok(store_limit_account(a, &c.limits, "nonsense", 7) == -1,
	    "an unknown kind is an error");
	tap_ok(store_limit_code(a, &c.limits, "+385913333333") == 1 &&
	    store_limit_code(b, &c.limits, "+385913333333") == 0,
	    "one code per interval per number");
	sql_exec("UPDATE limiter SET since = 1 WHERE key = "
	    "'code:+385913333333'");
	tap_ok(store_limit_code(a, &c.limits, "+385913333333") == 1 &&
	    (sql_exec("UPDATE limiter SET since = 1 WHERE key = "
	    "'code:+385913333333'"), 1) &&
	    store_limit_code(a, &c.limits, "+385913333333") == 1 &&
	    (sql_exec("UPDATE limiter SET since = 1 WHERE key = "
	    "'code:+385913333333'"), 1) &&
	    store_limit_code(a, &c.limits, "+385913333333") == 0,
	    "and three a day");
}

static void
test_tokens(struct store *s)
{
	struct store_session	ses;
	char			tok[STORE_TOKEN_MAX];
	int64_t			u, who = 0;

	store_user_add(s, "+385914444444", NULL, "h", NULL, &u);
	tap_ok(store_session_add(s, "sessiontokensessiontoken00", u, "web",
	    "c", 60) == 0 && store_session_get(s,
	    "sessiontokensessiontoken00", &ses) == 0 && ses.user == u,
	    "a session is found by its token");
	tap_ok(sql_int("SELECT count(*) FROM session WHERE token = "
	    "'sessiontokensessiontoken00'") == 0 && sql_int("SELECT "
	    "count(*) FROM session WHERE length(token) = 64") == 1,
	    "but the store keeps only its hash");
	tap_ok(store_login_add(s, u, 60, tok, sizeof(tok)) == 0 &&
	    store_login_get(s, tok, &who) == 0 && who == u,
	    "a login token works");
	tap_ok(sql_int("SELECT count(*) FROM login WHERE length(token) = 64")
	    == 1, "and is kept hashed too");
}

static void
test_proofs(struct store *s)
{
	struct store_user	u;
	char			tok[STORE_TOKEN_MAX], tok2[STORE_TOKEN_MAX];
	char			pw[STORE_HASH_MAX];
	int64_t			id, e, sq, who = 0;

	store_user_add(s, "+385915555555", NULL, "$argon2id$pin", NULL, &id);
	store_otp_put(s, "+385915555555", "codehash", 600);
	tap_ok(store_user_proved(s, "+385915555555") == 1 &&
	    store_user_get(s, id, &u) == 0 && u.verified &&
	    u.pin_hash[0] == '\0', "an MO verifies its number, the PIN void");
	tap_ok(sql_int("SELECT count(*) FROM otp WHERE msisdn = "
	    "'+385915555555'") == 0, "and the pending code");
	store_user_set_pin(s, id, "$argon2id$mine");
	tap_ok(store_user_proved(s, "+385915555555") == 0 &&
	    store_user_get(s, id, &u) == 0 &&
	    strcmp(u.pin_hash, "$argon2id$mine") == 0,
	    "a verified account's PIN is left alone");
	tap_ok(store_user_proved(s, "+385916666666") == 0,
	    "no account: nothing");
	tap_ok(store_otp_pending(s, "+385915555555", "c2", "$argon2id$new",
	    600) == 0 && store_otp_pin(s, "+385915555555", tok,
	    sizeof(tok)) == 0 && strcmp(tok, "$argon2id$new") == 0 &&
	    store_user_get(s, id, &u) == 0 &&
	    strcmp(u.pin_hash, "$argon2id$mine") == 0,
	    "a sign-up's PIN waits with its code, the account's untouched");
	tap_ok(store_user_proved(s, "+385915555555") == 0 &&
	    store_otp_pin(s, "+385915555555", tok, sizeof(tok)) ==
	    STORE_NOTFOUND, "an MO voids it with the code");
	store_user_add(s, NULL, "ann@example.org", "", "$argon2id$pw", &e);
	tap_ok(store_email_link_add(s, e, NULL, 86400, tok, sizeof(tok)) ==
	    0 && store_email_link_add(s, e, "$argon2id$second", 86400, tok2,
	    sizeof(tok2)) == 0, "two links for an address");
	tap_ok(sql_int("SELECT count(*) FROM email_link WHERE length("
	    "token_hash) = 64") == 2, "both wait, kept as hashes");
	tap_ok(store_email_link_get(s, tok2, &who, pw, sizeof(pw)) == 0 &&
	    who == e && strcmp(pw, "$argon2id$second") == 0 &&
	    store_user_get(s, e, &u) == 0 && !u.verified &&
	    strcmp(u.pw_hash, "$argon2id$pw") == 0,
	    "get reads a link's password, changes nothing");
	tap_ok(store_email_link_take(s, tok2, &who) == 0 && who == e &&
	    store_user_get(s, e, &u) == 0 && u.verified &&
	    strcmp(u.pw_hash, "$argon2id$second") == 0,
	    "following one proves the address with its sign-up's password");
	tap_ok(store_email_link_take(s, tok2, &who) == STORE_NOTFOUND &&
	    store_email_link_take(s, tok, &who) == STORE_NOTFOUND,
	    "once only, and the other link is void");
	store_email_link_add(s, e, NULL, 86400, tok, sizeof(tok));
	sql_exec("UPDATE email_link SET expires = 1");
	tap_ok(store_email_link_take(s, tok, &who) == STORE_NOTFOUND,
	    "an expired link proves nothing");
	store_user_add(s, NULL, "sq@example.org", "", "$argon2id$sq", &sq);
	store_email_link_add(s, sq, NULL, 86400, tok, sizeof(tok));
	tap_ok(store_user_unproved_purge(s, 86400) == 0,
	    "a fresh unproved account stays");
	sql_exec("UPDATE \"user\" SET created = 1 WHERE email = 'sq@example.org'");
	tap_ok(store_user_unproved_purge(s, 86400) == 0,
	    "an old one with a live link stays");
	sql_exec("UPDATE email_link SET expires = 1");
	sql_exec("UPDATE \"user\" SET created = 1");
	tap_ok(store_user_unproved_purge(s, 86400) == 1 &&
	    store_user_get(s, sq, &u) == STORE_NOTFOUND &&
	    store_user_get(s, e, &u) == 0 && store_user_get(s, id, &u) == 0,
	    "an old unproved address is freed; proved ones and numbers stay");
	tap_ok(store_email_link_add(s, e, NULL, 0, tok, sizeof(tok)) == -1 &&
	    store_email_link_add(s, e, NULL, 60, tok, 8) == -1,
	    "bad arguments");
}

/*
 * The migration that made the limiter, found by opening scratch stores
 * at each version (later migrations may follow it): 0 if none.
 */
static int
limiter_version(void)
{
	struct store	*s;
	char		 err[512], scratch[300];
	int		 v, found = 0;

	snprintf(scratch, sizeof(scratch), "%s.v", path);
	for (v = store_schema_latest(); v > 0; v--) {
		unlink(scratch);
		if ((s = store_open_version(scratch, v, err,
		    sizeof(err))) == NULL)
			break;
		store_close(s);
		if (!sql_int_at(scratch, "SELECT count(*) FROM sqlite_master"
		    " WHERE name = 'limiter'"))
			break;
		found = v;
	}
	unlink(scratch);
	return found;
}

/* The migration voids the sessions stored in the clear before it. */
static void
test_migration(void)
{
	struct store	*s;
	char		 err[512];
	int		 v;

	v = limiter_version();
	tap_ok(v > 1, "the limiter's migration is %d", v);
	s = store_open_version(path, v - 1, err, sizeof(err));
	tap_ok(s != NULL, "a store before the limiter");
	if (s == NULL)
		return;
	store_close(s);
	/* That store's statements are not prepared: SQL by hand. */
	sql_exec("INSERT INTO user (msisdn, created) VALUES"
	    " ('+385917777777', 0);"
	    "INSERT INTO session (token, user, kind, created, expires)"
	    " VALUES ('oldcleartoken', 1, 'web', 0, 99999999999);"
	    "INSERT INTO login (token, user, created, expires)"
	    " VALUES ('oldlogin', 1, 0, 99999999999)");
	tap_ok(sql_int("SELECT count(*) FROM session") == 1,
	    "a session kept in the clear");
	s = store_open(path, err, sizeof(err));
	tap_ok(s != NULL && sql_int("SELECT count(*) FROM session") == 0 &&
	    sql_int("SELECT count(*) FROM login") == 0,
	    "migrating voids sessions and login tokens kept in the clear");
	if (s != NULL)
		store_close(s);
}

int
main(void)
{
	struct store	*a, *b;
	char		 err[512];

	if (mkdtemp(tmpl) == NULL)
		return 1;
	snprintf(path, sizeof(path), "%s/db", tmpl);
	test_migration();
	where = teststore_db(path);
	a = store_open(where, err, sizeof(err));
	b = store_open(teststore_db(path), err, sizeof(err));
	tap_ok(a != NULL && b != NULL, "two handles on one store");
	if (a == NULL || b == NULL)
		return tap_done();
	test_take(a);
	test_guess(a, b);
	test_account(a, b);
	test_tokens(a);
	test_proofs(b);
	tap_ok(store_limit_purge(a) >= 0, "purge runs");
	tap_ok(store_check(a, err, sizeof(err)) == 0, "store sound");
	store_close(a);
	store_close(b);
	teststore_remove(tmpl, "db");
	rmdir(tmpl);
	return tap_done();
}
