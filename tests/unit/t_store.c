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

/* Unit tests of core/store/store.c: every query, migrations, ownership. */

#include <sys/stat.h>
#include <sys/wait.h>

#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <sqlite3.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

static int
count_user(void *arg, const struct store_user *u)
{
	(void)u;
	return teststore_count(arg);
}

struct names {
	int	n;
	char	first[64];
	int	saw_private;
};

static int
collect_char(void *arg, const struct store_character *c)
{
	struct names	*nm = arg;

	if (nm->n++ == 0)
		snprintf(nm->first, sizeof(nm->first), "%s", c->name);
	if (!c->public)
		nm->saw_private = 1;
	return 0;
}

static int
count_msg(void *arg, const struct store_message *m)
{
	(void)m;
	return teststore_count(arg);
}

static int
count_dlv(void *arg, const struct store_delivery *d)
{
	(*(int *)arg)++;
	return strcmp(d->state, "waiting") != 0;
}

/* Migrations: an old database is upgraded with its data kept. */
static struct store *
t_migrate(const char *path)
{
	char			 err[512];
	struct store		*s;
	struct store_user	 u;

	s = store_open_version(path, 1, err, sizeof(err));
	tap_ok(s != NULL && store_schema_version(s) == 1,
	    "database at schema version 1");
	store_close(s);
	{
		sqlite3	*db;

		sqlite3_open(path, &db);
		tap_ok(sqlite3_exec(db, "INSERT INTO user (msisdn, created) "
		    "VALUES ('+10000000001', 1)", NULL, NULL, NULL) ==
		    SQLITE_OK, "row written at version 1");
		sqlite3_close(db);
	}
	s = store_open(path, err, sizeof(err));
	tap_ok(s != NULL, "reopen migrates");
	if (s == NULL) {
		tap_diag("%s", err);
		return NULL;
	}
	tap_ok(store_schema_version(s) == store_schema_latest() &&
	    store_schema_latest() >= 3, "schema at the latest version");
	tap_ok(store_user_by_msisdn(s, "+10000000001", &u) == 0,
	    "row from version 1 survives migration");
	tap_ok(store_generation(s) >= 0, "generation readable");
	store_close(s);
	s = store_open(path, err, sizeof(err));
	tap_ok(s != NULL && store_schema_version(s) == store_schema_latest(),
	    "reopen at latest is a no-op");
	return s;
}

/* Users. */
static void
t_users(struct store *s, int64_t *alice, int64_t *bob)
{
	struct store_user	 u;
	int			 n;

	tap_ok(store_user_add(s, "+385911234567", NULL, "pinhash", NULL,
	    alice) == 0 && *alice > 0, "user add by msisdn");
	tap_ok(store_user_add(s, NULL, "Bob@Example.org", NULL, "pwhash",
	    bob) == 0, "user add by email");
	tap_ok(store_user_add(s, "+385911234567", NULL, "x", NULL, NULL) ==
	    STORE_CONFLICT, "duplicate msisdn conflicts");
	tap_ok(store_user_add(s, NULL, "bob@example.ORG", NULL, "x", NULL) ==
	    STORE_CONFLICT, "email unique ignoring case");
	tap_ok(store_user_add(s, NULL, NULL, "x", NULL, NULL) == -1,
	    "user without msisdn or email refused");
	tap_ok(store_user_get(s, *alice, &u) == 0 &&
	    strcmp(u.msisdn, "+385911234567") == 0 &&
	    strcmp(u.pin_hash, "pinhash") == 0 && u.verified == 0,
	    "user get");
	tap_ok(store_user_by_email(s, "BOB@example.org", &u) == 0 &&
	    u.id == *bob && strcmp(u.pw_hash, "pwhash") == 0,
	    "user by email");
	tap_ok(store_user_by_msisdn(s, "+999", &u) == STORE_NOTFOUND,
	    "unknown msisdn not found");
	tap_ok(store_user_get(s, 99999, &u) == STORE_NOTFOUND,
	    "unknown id not found");
	tap_ok(store_user_set_flags(s, *alice, 1, 0) == 0 &&
	    store_user_get(s, *alice, &u) == 0 && u.verified == 1,
	    "user verified");
	tap_ok(store_user_set_flags(s, 99999, 1, 0) == STORE_NOTFOUND,
	    "flags of unknown user");
	n = 0;
	tap_ok(store_user_list(s, count_user, &n) == 0 && n == 3,
	    "user list");
}

/* Characters and the page-cache generation. */
static void
t_characters(struct store *s, int64_t alice, int64_t bob,
    struct store_character *c, struct store_character *pub)
{
	struct store_character	 c2;
	struct names		 nm;
	int64_t			 g0;

	g0 = store_generation(s);
	memset(c, 0, sizeof(*c));
	c->owner = alice;
	snprintf(c->name, sizeof(c->name), "Zed private");
	tap_ok(store_character_add(s, c) == 0 && c->id > 0,
	    "character add");
	tap_ok(store_generation(s) > g0, "adding bumps the generation");
	memset(pub, 0, sizeof(*pub));
	pub->owner = bob;
	pub->public = 1;
	snprintf(pub->name, sizeof(pub->name), "Anna public");
	tap_ok(store_character_add(s, pub) == 0, "public character add");
	memset(&c2, 0, sizeof(c2));
	c2.owner = 424242;
	snprintf(c2.name, sizeof(c2.name), "orphan");
	tap_ok(store_character_add(s, &c2) == STORE_CONFLICT,
	    "character of unknown owner refused (foreign key)");
	tap_ok(store_character_set_model(s, c->id, "characters/1",
	    "8.3 1 2\n") == 0 && store_character_get(s, c->id, &c2) == 0 &&
	    strcmp(c2.model, "characters/1") == 0 &&
	    strcmp(c2.mask, "8.3 1 2\n") == 0, "character model set");
	memset(&nm, 0, sizeof(nm));
	store_character_list(s, 0, 0, 0, collect_char, &nm);
	tap_ok(nm.n == 1 && !nm.saw_private, "anonymous sees public only");
	memset(&nm, 0, sizeof(nm));
	store_character_list(s, alice, 0, 0, collect_char, &nm);
	tap_ok(nm.n == 2 && strcmp(nm.first, "Zed private") == 0,
	    "owner sees own first, then public");
	memset(&nm, 0, sizeof(nm));
	store_character_list(s, bob, 0, 0, collect_char, &nm);
	tap_ok(nm.n == 1 && !nm.saw_private, "others never see private");
	memset(&nm, 0, sizeof(nm));
	store_character_list(s, alice, 1, 1, collect_char, &nm);
	tap_ok(nm.n == 1 && strcmp(nm.first, "Anna public") == 0,
	    "list paging with offset and limit");
	tap_ok(store_character_delete(s, pub->id, alice) == STORE_CONFLICT,
	    "cannot delete another's character");
}

/* Messages, jobs, deliveries. */
static void
t_jobs(struct store *s, int64_t alice, int64_t pub_id)
{
	char			 err[512];
	struct store_message	 m, m2;
	struct store_delivery	 d[2];
	struct store_job	 j;
	int			 n, rv;

	teststore_message(&m, alice, pub_id, "+385917654321", "Hello there");
	memset(d, 0, sizeof(d));
	teststore_delivery(&d[0], "sms", "+385917654321");
	teststore_delivery(&d[1], "link", "-");
	tap_ok(store_message_submit(s, &m, d, 2) == 0 && m.id > 0 &&
	    strlen(m.token) == 26, "message submit with 128-bit token");
	tap_ok(store_message_get(s, m.token, &m2) == 0 && m2.id == m.id &&
	    strcmp(m2.text, "Hello there") == 0 &&
	    m2.state == STORE_MSG_QUEUED, "message get by token");
	tap_ok(store_message_get(s, "aaaaaaaaaaaaaaaaaaaaaaaaaa", &m2) ==
	    STORE_NOTFOUND, "guessed token not found");
	tap_ok(store_message_get_id(s, m.id, &m2) == 0, "message get by id");
	n = 0;
	tap_ok(store_delivery_list(s, m.id, count_dlv, &n) == 0 && n == 2,
	    "deliveries stored, waiting");
	snprintf(d[0].channel, sizeof(d[0].channel), "pigeon");
	rv = store_message_submit(s, &m2, d, 1);
	tap_ok(rv == STORE_CONFLICT, "bad channel refuses the whole message");
	n = 0;
	store_message_list(s, alice, 0, 0, count_msg, &n);
	tap_ok(n == 1, "refused message left nothing behind");
	tap_ok(store_check(s, err, sizeof(err)) == 0, "store check is clean");

	tap_ok(store_job_claim(s, "w1", 60, &j) == 0 && j.message == m.id &&
	    j.state == STORE_JOB_RUNNING && j.attempts == 1,
	    "job claimed");
	tap_ok(store_job_claim(s, "w2", 60, &j) == STORE_NOTFOUND,
	    "claimed job not claimed twice");
	tap_ok(store_job_fail(s, j.id, "crash", 2) == 0 &&
	    store_job_get(s, j.id, &j) == 0 && j.state == STORE_JOB_QUEUED,
	    "failed attempt requeues");
	tap_ok(store_job_claim(s, "w2", 60, &j) == 0 && j.attempts == 2,
	    "requeued job claimed again");
	tap_ok(store_job_fail(s, j.id, "espeak died", 2) == 0 &&
	    store_job_get(s, j.id, &j) == 0 && j.state == STORE_JOB_FAILED &&
	    store_message_get(s, m.token, &m2) == 0 &&
	    m2.state == STORE_MSG_FAILED &&
	    strcmp(m2.reason, "espeak died") == 0,
	    "last attempt fails job and message with reason");
	tap_ok(store_job_fail(s, 777777, "x", 2) == STORE_NOTFOUND,
	    "fail of unknown job");
}

/* Job leases and progress; m2 is left for the media tests. */
static void
t_leases(struct store *s, int64_t alice, int64_t c_id,
    struct store_message *m2)
{
	struct store_message	 m;
	struct store_job	 j;

	teststore_message(m2, alice, c_id, "-", "second");
	tap_ok(store_message_submit(s, m2, NULL, 0) == 0, "second message");
	tap_ok(store_job_claim(s, "w1", 0, &j) == 0, "claim with no lease");
	sleep(1);
	tap_ok(store_job_claim(s, "w3", 60, &j) == 0 &&
	    strcmp(j.worker, "w3") == 0, "expired lease is reclaimed");
	tap_ok(store_message_progress(s, m2->id, STORE_MSG_RENDERING, 40,
	    NULL) == 0 && store_message_get(s, m2->token, &m) == 0 &&
	    m.progress == 40 && m.state == STORE_MSG_RENDERING,
	    "progress recorded");
	tap_ok(store_job_renew(s, j.id, "w3", 60) == 0, "lease renewed");
	tap_ok(store_job_renew(s, j.id, "w1", 60) == STORE_CONFLICT,
	    "a worker that lost the lease cannot renew it");
	tap_ok(store_job_count(s, STORE_JOB_RUNNING) == 1, "job count");
	tap_ok(store_job_release(s, "w9") == 0, "release of an idle worker");
	tap_ok(store_job_complete(s, j.id) == 0 && store_job_get(s, j.id, &j) ==
	    0 && j.state == STORE_JOB_DONE &&
	    store_message_get(s, m2->token, &m) == 0 &&
	    m.state == STORE_MSG_READY && m.progress == 100,
	    "job complete marks the message ready");
}

/* Media. */
static void
t_media(struct store *s, int64_t m2_id, int64_t c_id)
{
	struct store_media	 md;

	tap_ok(store_media_put(s, m2_id, 0, "gif", "image/gif", "GIF89a",
	    6) == 0, "media put");
	tap_ok(store_media_get(s, m2_id, 0, "gif", &md) == 0 && md.len == 6 &&
	    memcmp(md.bytes, "GIF89a", 6) == 0 &&
	    strcmp(md.mime, "image/gif") == 0 && strlen(md.etag) == 26,
	    "media get with etag");
	{
		char	etag[64];

		snprintf(etag, sizeof(etag), "%s", md.etag);
		store_media_free(&md);
		store_media_put(s, m2_id, 0, "gif", "image/gif", "GIF87a", 6);
		tap_ok(store_media_get(s, m2_id, 0, "gif", &md) == 0 &&
		    strcmp(md.etag, etag) != 0 &&
		    memcmp(md.bytes, "GIF87a", 6) == 0,
		    "replacing media changes its etag");
		store_media_free(&md);
	}
	tap_ok(store_media_get(s, m2_id, 0, "3gp", &md) == STORE_NOTFOUND,
	    "missing media not found");
	tap_ok(store_media_put(s, 0, c_id, "preview", "image/gif", "x", 1) ==
	    0 && store_media_get(s, 0, c_id, "preview", &md) == 0,
	    "character media");
	store_media_free(&md);
	tap_ok(store_media_put(s, m2_id, c_id, "x", "x", "x", 1) == -1,
	    "media with two owners refused");
}

/* Deletion checks ownership and cascades. */
static void
t_delete(struct store *s, int64_t m2_id, int64_t c_id, int64_t alice,
    int64_t bob)
{
	struct store_character	 c2;
	struct store_media	 md;

	tap_ok(store_message_delete(s, m2_id, bob) == STORE_CONFLICT,
	    "cannot delete another's message");
	tap_ok(store_message_delete(s, m2_id, alice) == 0 &&
	    store_media_get(s, m2_id, 0, "gif", &md) == STORE_NOTFOUND,
	    "message delete cascades to media");
	tap_ok(store_character_delete(s, c_id, alice) == 0 &&
	    store_character_get(s, c_id, &c2) == STORE_NOTFOUND,
	    "owner deletes character");
}

/* Sessions, one-time codes, devices. */
static void
t_sessions(struct store *s, int64_t alice, int64_t bob)
{
	struct store_session	ses;
	struct store_device	dev, dev2;
	char			hash[64];
	int			tries = -1;

	tap_ok(store_session_add(s, "tok1", alice, "web", "csrf1",
	    3600) == 0, "session add");
	tap_ok(store_session_get(s, "tok1", &ses) == 0 &&
	    ses.user == alice && strcmp(ses.csrf, "csrf1") == 0 &&
	    strcmp(ses.kind, "web") == 0, "session get");
	tap_ok(store_session_add(s, "tok1", bob, "web", "", 60) ==
	    STORE_CONFLICT, "session tokens are unique");
	tap_ok(store_session_add(s, "old", alice, "lmp", "", -1) == 0 &&
	    store_session_get(s, "old", &ses) == STORE_NOTFOUND,
	    "expired session not returned");
	tap_ok(store_session_purge(s) == 0, "purge");
	tap_ok(store_session_delete(s, "tok1") == 0 &&
	    store_session_get(s, "tok1", &ses) == STORE_NOTFOUND,
	    "session delete");
	tap_ok(store_otp_put(s, "+385911234567", "h1", 300) == 0 &&
	    store_otp_get(s, "+385911234567", hash, sizeof(hash),
	    &tries) == 0 && strcmp(hash, "h1") == 0 && tries == 0,
	    "one-time code stored");
	tap_ok(store_otp_get(s, "+385911234567", hash, sizeof(hash),
	    &tries) == 0 && tries == 1, "each get counts a try");
	tap_ok(store_otp_put(s, "+385911234568", "h2", -1) == 0 &&
	    store_otp_get(s, "+385911234568", hash, sizeof(hash),
	    &tries) == STORE_NOTFOUND, "expired code not returned");
	tap_ok(store_otp_delete(s, "+385911234567") == 0 &&
	    store_otp_get(s, "+385911234567", hash, sizeof(hash),
	    &tries) == STORE_NOTFOUND, "code deleted");
	memset(&dev, 0, sizeof(dev));
	snprintf(dev.user_agent, sizeof(dev.user_agent), "Nokia6600");
	snprintf(dev.uaprof, sizeof(dev.uaprof),
	    "http://nds.nokia.com/uaprof/N6600r100.xml");
	tap_ok(store_device_put(s, "+385911234567", &dev) == 0 &&
	    store_device_get(s, "+385911234567", &dev2) == 0 &&
	    strcmp(dev2.user_agent, "Nokia6600") == 0 &&
	    dev2.seen > 0, "device remembered per MSISDN");
	tap_ok(store_device_get(s, "+1555", &dev2) == STORE_NOTFOUND,
	    "unknown device");
}

/* A database from a newer program is refused, not damaged. */
static void
t_newer(const char *path)
{
	char		 err[512];
	struct store	*s;
	sqlite3		*db;

	sqlite3_open(path, &db);
	sqlite3_exec(db, "PRAGMA user_version = 999", NULL, NULL, NULL);
	sqlite3_close(db);
	s = store_open(path, err, sizeof(err));
	tap_ok(s == NULL && strstr(err, "newer") != NULL,
	    "newer schema refused");
}

/* Regression: daemons migrating a new database at the same moment. */
static void
t_race(const char *dir)
{
	char		 err[512];
	char	race[300];
	pid_t	kids[6];
	int	i, st, good = 0;

	snprintf(race, sizeof(race), "%s/race.db", dir);
	for (i = 0; i < 6; i++)
		if ((kids[i] = fork()) == 0) {
			struct store *rs = store_open(race, err,
			    sizeof(err));

			int v = rs ? store_schema_version(rs) : -1;

			if (rs == NULL || v != store_schema_latest()) {
				/* _exit() flushes nothing: say it now. */
				printf("# child %d: version %d: %s\n", i, v,
				    rs ? "" : err);
				fflush(stdout);
			}
			_exit(v == store_schema_latest() ? 0 : 1);
		}
	for (i = 0; i < 6; i++)
		if (waitpid(kids[i], &st, 0) == kids[i] &&
		    WIFEXITED(st) && WEXITSTATUS(st) == 0)
			good++;
	tap_ok(good == 6, "six processes migrating a new database at "
	    "once all succeed (%d of 6)", good);
}

/* The next notification on fd within 5 s: its channel; "" if none. */
static void
t_listen_next(struct store *s, int fd, char *chan, size_t len, char *tok,
    size_t toklen)
{
	struct pollfd	pfd = { fd, POLLIN, 0 };

	chan[0] = '\0';
	if (store_notify_next(s, chan, len, tok, toklen) == 1)
		return;
	chan[0] = '\0';
	if (poll(&pfd, 1, 5000) == 1)
		(void)store_notify_next(s, chan, len, tok, toklen);
}

/*
 * A progress that is not final wakes the long polls on lm_progress, a
 * changed character the page caches on lm_generation (migration 15).
 */
static void
t_listen_more(struct store *a, struct store *b, int fa, int fb,
    int64_t sender, int64_t character)
{
	struct store_message	 m;
	struct store_delivery	 d;
	struct store_character	 c;
	char			 chan[32], tok[STORE_TOKEN_MAX];

	while (store_notified(a, NULL, 0) > 0 || store_notified(b, NULL, 0) > 0)
		;
	tap_ok(store_listen(b, STORE_CHAN_PROGRESS) >= 0 &&
	    store_listen(a, STORE_CHAN_GENERATION) >= 0,
	    "listen: lm_progress and lm_generation");
	teststore_message(&m, sender, character, "+385910000008", "more");
	teststore_delivery(&d, "link", "+385910000008");
	(void)store_message_submit(a, &m, &d, 1);
	(void)store_notified(a, NULL, 0);
	tap_ok(store_message_progress(a, m.id, STORE_MSG_RENDERING, 10,
	    NULL) == 0, "listen: progress 10");
	t_listen_next(b, fb, chan, sizeof(chan), tok, sizeof(tok));
	tap_ok(strcmp(chan, STORE_CHAN_PROGRESS) == 0 &&
	    strcmp(tok, m.token) == 0, "listen: progress wakes lm_progress "
	    "with its token (%s)", chan);
	while (store_notified(a, NULL, 0) > 0)
		;
	tap_ok(store_character_get(b, character, &c) == 0 &&
	    store_character_set_voice(b, character, "en+f3") == 0,
	    "listen: a character changes");
	t_listen_next(a, fa, chan, sizeof(chan), tok, sizeof(tok));
	tap_ok(strcmp(chan, STORE_CHAN_GENERATION) == 0,
	    "listen: its new generation wakes lm_generation (%s)", chan);
	(void)store_character_set_voice(b, character, c.voice);
}

/*
 * PostgreSQL: one handle LISTENs, another submits and renders; the first
 * is woken, by the job and then by the message's token.
 */
static void
t_listen(const char *db, int64_t sender, int64_t character)
{
	struct store		*a, *b;
	struct store_message	 m;
	struct store_delivery	 d;
	struct store_job	 j;
	struct pollfd		 pfd;
	char			 err[512], tok[STORE_TOKEN_MAX] = "";
	int			 fa, fb, n = 0;

	a = store_open(db, err, sizeof(err));
	b = store_open(db, err, sizeof(err));
	fa = a ? store_listen(a, STORE_CHAN_JOB) : -1;
	fb = b ? store_listen(b, STORE_CHAN_MESSAGE) : -1;
	tap_ok(fa >= 0 && fb >= 0, "listen: two handles listen");
	if (fa < 0 || fb < 0)
		goto out;
	teststore_message(&m, sender, character, "+385910000009", "wake");
	teststore_delivery(&d, "link", "+385910000009");
	pfd.fd = fa;
	pfd.events = POLLIN;
	if (store_message_submit(b, &m, &d, 1) == 0 && poll(&pfd, 1, 5000) == 1)
		n = store_notified(a, NULL, 0);
	tap_ok(n >= 1, "listen: a submit wakes the job listener (%d)", n);
	pfd.fd = fb;
	tap_ok(store_job_claim(a, "wl", 60, &j) == 0 &&
	    store_job_complete(a, j.id) == 0 && poll(&pfd, 1, 5000) == 1 &&
	    store_notified(b, tok, sizeof(tok)) >= 1 &&
	    strcmp(tok, m.token) == 0,
	    "listen: a ready message wakes the other with its token");
	tap_ok(store_listen(a, "no such; channel") == -1,
	    "listen: a bad channel name is refused");
	t_listen_more(a, b, fa, fb, sender, character);
out:
	store_close(a);
	store_close(b);
}

static int
t_preview_dlv(void *arg, const struct store_delivery *d)
{
	snprintf(arg, 16, "%s", d->state);
	return 0;
}

static int
t_preview_count(void *arg, const struct store_message *m)
{
	(void)m;
	(*(int *)arg)++;
	return 0;
}

/*
 * Previews: rendered as a message, no delivery and in no list until
 * sent, sent once by their sender only, purged after their hour; and a
 * character's own voice.
 */
static void
t_preview(struct store *s, int64_t alice, int64_t bob, int64_t c_id)
{
	struct store_message	 m, got;
	struct store_delivery	 d;
	struct store_character	 ch;
	struct store_job	 j;
	char			 state[16] = "";
	int			 n = 0, before = 0;

	store_message_list(s, alice, 0, 0, t_preview_count, &before);
	teststore_message(&m, alice, c_id, "+385917650042", "preview me");
	tap_ok(store_message_preview(s, &m) == 0 && m.id > 0 && m.preview &&
	    store_message_get(s, m.token, &got) == 0 && got.preview == 1 &&
	    got.state == STORE_MSG_QUEUED, "a preview is a queued message");
	store_message_list(s, alice, 0, 0, t_preview_count, &n);
	tap_ok(n == before, "a preview is in no list (%d, %d)", n, before);
	n = 0;
	store_message_inbox(s, "+385917650042", NULL, 0, 0, t_preview_count,
	    &n);
	tap_ok(n == 0, "nor in its recipient's inbox");
	/* The jobs left by the tests before it go first. */
	while (store_job_claim(s, "wp", 60, &j) == 0 && j.message != m.id)
		store_job_complete(s, j.id);
	tap_ok(j.message == m.id && store_job_complete(s, j.id) == 0,
	    "renderd renders it as any other");
	teststore_delivery(&d, "link", "");
	tap_ok(store_message_preview_send(s, m.id, bob, "-", &d, 1) ==
	    STORE_NOTFOUND, "another user cannot send it");
	tap_ok(store_message_preview_send(s, m.id, alice, "-", &d, 1) == 0 &&
	    store_message_get_id(s, m.id, &got) == 0 && got.preview == 0 &&
	    got.state == STORE_MSG_READY && store_job_count(s,
	    STORE_JOB_QUEUED) == 0, "its sender sends it: no render again");
	store_delivery_list(s, m.id, t_preview_dlv, state);
	tap_ok(strcmp(state, "sent") == 0, "a link of a ready preview is sent "
	    "at once (%s)", state);
	tap_ok(store_message_preview_send(s, m.id, alice, "-", &d, 1) ==
	    STORE_NOTFOUND, "a preview is sent once");
	teststore_message(&m, alice, c_id, "-", "left");
	tap_ok(store_message_preview(s, &m) == 0 &&
	    store_message_preview_purge(s, m.created) == 0 &&
	    store_message_preview_purge(s, m.created + 1) == 1 &&
	    store_message_get(s, m.token, &got) == STORE_NOTFOUND &&
	    store_job_count(s, STORE_JOB_QUEUED) == 0,
	    "an unsent preview is purged after its hour, with its job");
	tap_ok(store_character_set_voice(s, c_id, "en+f3") == 0 &&
	    store_character_get(s, c_id, &ch) == 0 &&
	    strcmp(ch.voice, "en+f3") == 0, "a character keeps its voice");
	tap_ok(store_character_set_voice(s, 999999, "en") == STORE_NOTFOUND,
	    "no voice for no character");
}

int
main(void)
{
	char			 dir[] = "/tmp/t_store.XXXXXX";
	char			 path[256], err[512];
	struct store		*s;
	struct store_character	 c, pub;
	struct store_message	 m2;
	int64_t			 alice, bob;

	if (mkdtemp(dir) == NULL)
		return 1;
	snprintf(path, sizeof(path), "%s/lm.db", dir);

	/* On PostgreSQL: the API's sections; the file's checks are SQLite's. */
	if (teststore_pg()) {
		/* As t_migrate()'s row of version 1. */
		if ((s = store_open(teststore_db(path), err, sizeof(err))) !=
		    NULL)
			store_user_add(s, "+10000000001", NULL, "", "", NULL);
	} else
		s = t_migrate(path);
	if (s == NULL) {
		tap_ok(0, "open: %s", teststore_pg() ? err : "migrate");
		return tap_done();
	}
	t_users(s, &alice, &bob);
	t_characters(s, alice, bob, &c, &pub);
	t_jobs(s, alice, pub.id);
	t_leases(s, alice, c.id, &m2);
	t_media(s, m2.id, c.id);
	t_delete(s, m2.id, c.id, alice, bob);
	t_sessions(s, alice, bob);
	t_preview(s, alice, bob, pub.id);
	tap_ok(store_check(s, err, sizeof(err)) == 0, "store still sound");
	store_close(s);
	if (teststore_pg()) {
		t_listen(teststore_db(path), alice, pub.id);
		rmdir(dir);
		return tap_done();
	}

	t_newer(path);
	t_race(dir);
	s = store_open("/nonexistent/dir/lm.db", err, sizeof(err));
	tap_ok(s == NULL && strstr(err, "/nonexistent/dir/lm.db") != NULL,
	    "unopenable path names the path");

	snprintf(path, sizeof(path), "rm -rf %s", dir);
	if (system(path) != 0)
		tap_diag("cleanup failed");
	return tap_done();
}