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

/* Unit tests of core/base/valid.c, auth.c, rand.c and err_cat(). */

#include <string.h>

#include "auth.h"
#include "err.h"
#include "rand.h"
#include "tap.h"
#include "valid.h"

/*
 * Sign-up takes only what delivery takes: one validator for both
 * (valid_addr_spec), with a dotted domain for a user's mailbox.
 */
static void
test_email_as_delivery(void)
{
	static const char	*good[] = {
		"alice@example.net", "first.last+tag@sub.example.org",
		"o'brien@x-y.example", "a1@b2.c3",
	};
	static const char	*bad[] = {
		"user@my_host.example", "a..b@example.com",
		"x@-bad.example.com", "x@bad-.example.com", ".a@example.com",
		"a.@example.com", "a@example..com", "a@example.com.",
	};
	const char		*why;
	size_t			 i;

	for (i = 0; i < sizeof(good) / sizeof(good[0]); i++)
		tap_ok(valid_email(good[i], &why) &&
		    valid_addr_spec(good[i], strlen(good[i])),
		    "e-mail ok: %s", good[i]);
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		why = NULL;
		tap_ok(!valid_email(bad[i], &why) && why != NULL &&
		    !valid_addr_spec(bad[i], strlen(bad[i])),
		    "e-mail refused: %s", bad[i]);
	}
	tap_ok(valid_addr_spec("a@b", 3) && !valid_email("a@b", &why),
	    "a@b: an addr-spec, not a user's mailbox");
}

/* err_cat appends after a prefix and stops quietly at the buffer's end. */
static void
test_err_cat(void)
{
	char	e[16];

	tap_ok(err_set(e, sizeof(e), "line %d: ", 7) == -1 &&
	    err_cat(e, sizeof(e), "%s", "bad") == -1 &&
	    strcmp(e, "line 7: bad") == 0, "err_cat after a prefix");
	err_cat(e, sizeof(e), " and more than fits");
	tap_ok(strcmp(e, "line 7: bad and") == 0, "err_cat truncates: %s", e);
	err_cat(e, sizeof(e), "x");
	tap_ok(strcmp(e, "line 7: bad and") == 0, "err_cat on a full buffer");
	tap_ok(err_cat(NULL, 0, "x") == -1, "err_cat without a buffer");
}

int
main(void)
{
	static const struct {
		int		(*valid)(const char *, const char **);
		int		 ok;
		const char	*in, *name;
	} cases[] = {
#define VALID(fn, ok, in, name)	{ fn, ok, in, name },
#include "t_valid_cases.def"
#undef VALID
	};
	size_t		 i;
	const char	*why = NULL;
	char		 h[AUTH_HASH_MAX], t1[32], t2[32];

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++)
		tap_ok(!cases[i].valid(cases[i].in, &why) == !cases[i].ok, "%s",
		    cases[i].name);
	test_email_as_delivery();
	test_err_cat();
	tap_ok(valid_pin("4321", &why) && valid_pin("12345678", &why),
	    "PINs of 4 and 8 digits");
	tap_ok(!valid_pin("123", &why) && !valid_pin("123456789", &why) &&
	    !valid_pin("12a4", &why), "bad PINs");
	tap_ok(valid_password("correct horse", &why), "password");
	tap_ok(!valid_password("short", &why), "short password");
	tap_ok(!valid_password("tab\there ok?", &why), "control character");
	tap_ok(valid_name("Ana \xc5\xa0" "tefi\xc4\x87", &why),
	    "UTF-8 name");
	tap_ok(!valid_name("", &why), "empty name");
	tap_ok(!valid_name("bad \xc0\xaf", &why), "overlong UTF-8 in name");
	tap_ok(valid_id("abc-DEF_123", &why), "protocol id");
	tap_ok(!valid_id("a.b", &why) && !valid_id("", &why) &&
	    !valid_id("0123456789012345678901234567890123", &why),
	    "bad ids");
	tap_ok(valid_utf8("h\xc3\xa9llo", 6) == 5, "code points counted");
	tap_ok(valid_utf8("\xed\xa0\x80", 3) == -1, "surrogate refused");
	tap_ok(valid_utf8("\xf4\x90\x80\x80", 4) == -1, "above U+10FFFF");
	tap_ok(valid_utf8("\xe2\x82", 2) == -1, "truncated sequence");
	tap_ok(valid_utf8("\xf0\x9f\x98\x80", 4) == 1, "emoji");

	tap_ok(auth_init() == 0, "libsodium starts");
	tap_ok(auth_hash("4321", AUTH_COST_MIN, h, sizeof(h)) == 0 &&
	    strncmp(h, "$argon2id$", 10) == 0, "Argon2id hash");
	tap_ok(auth_verify(h, "4321") == 1, "right PIN verifies");
	tap_ok(auth_verify(h, "4322") == 0, "wrong PIN does not");
	tap_ok(auth_verify("plaintext", "x") == -1, "malformed hash");
	tap_ok(auth_streq("abc", "abc") && !auth_streq("abc", "abd") &&
	    !auth_streq("abc", "ab"), "constant-time compare");

	tap_ok(rand_token(t1, sizeof(t1)) == 0 &&
	    strlen(t1) == RAND_TOKEN_LEN &&
	    strspn(t1, "abcdefghijklmnopqrstuvwxyz234567") == RAND_TOKEN_LEN,
	    "token is 26 base32 characters (128 bits)");
	tap_ok(rand_token(t2, sizeof(t2)) == 0 && strcmp(t1, t2) != 0,
	    "tokens differ");
	tap_ok(rand_token(t2, 10) == -1, "short buffer refused");
	return tap_done();
}
