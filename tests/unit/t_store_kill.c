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
 * The store under failure, on either back end (LM_TEST_DATABASE):
 * writers killed with SIGKILL mid-transaction leave every message
 * they reported accepted whole; on PostgreSQL a connection cut under
 * an open transaction (pg_terminate_backend, as a restart or a
 * failover does) is retried once on a new one, ids kept, and an idle
 * one is replaced before its next statement.
 */

#include <sys/wait.h>

#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"
#include "testraw.h"

#define KILL_ROUNDS	6

/* Submit messages until killed, each token on fd once committed. */
static void
kill_writer(const char *db, int64_t user, int64_t ch, int fd)
{
	struct store		*s;
	struct store_message	 m;
	struct store_delivery	 d[2];
	char			 err[512], line[64];
	int			 i;

	if ((s = store_open(db, err, sizeof(err))) == NULL)
		_exit(1);
	teststore_delivery(&d[0], "sms", "+385917654321");
	teststore_delivery(&d[1], "link", "+385917654321");
	for (i = 0;; i++) {
		teststore_message(&m, user, ch, "+385917654321", "Hello");
		if (store_message_submit(s, &m, d, 2) != 0)
			continue;
		snprintf(line, sizeof(line), "%s\n", m.token);
		if (write(fd, line, strlen(line)) < 0)
			_exit(1);
	}
}

/*
 * One round: a writer, once it has reported its first message, for a
 * random 5-100 ms more (connecting may be slow), then SIGKILL; its
 * tokens into buf.
 */
static int
kill_round(const char *db, int64_t user, int64_t ch, char *buf, size_t len)
{
	struct timespec	 ts = { 0, (5 + rand() % 95) * 1000000L };
	struct pollfd	 pfd;
	size_t		 n = 0;
	ssize_t		 r;
	int		 fds[2], st;
	pid_t		 pid;

	if (pipe(fds) == -1 || (pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		close(fds[0]);
		kill_writer(db, user, ch, fds[1]);
	}
	close(fds[1]);
	pfd.fd = fds[0];
	pfd.events = POLLIN;
	(void)poll(&pfd, 1, 30000);
	nanosleep(&ts, NULL);
	kill(pid, SIGKILL);
	waitpid(pid, &st, 0);
	while (n + 1 < len && (r = read(fds[0], buf + n, len - n - 1)) > 0)
		n += (size_t)r;
	buf[n] = '\0';
	close(fds[0]);
	return WIFSIGNALED(st) ? 0 : -1;
}

/* Every token reported is a message with its job (store_check()). */
static int
kill_check(struct store *s, char *buf, int *count)
{
	struct store_message	 m;
	char			*line, *save = NULL;
	int			 missing = 0;

	for (line = strtok_r(buf, "\n", &save); line != NULL;
	    line = strtok_r(NULL, "\n", &save)) {
		if (strlen(line) < 8)
			continue;	/* cut by the kill: not reported */
		(*count)++;
		if (store_message_get(s, line, &m) != 0)
			missing++;
	}
	return missing;
}

static void
kill_test(const char *db)
{
	struct store		*s;
	struct store_character	 ch;
	static char		 buf[1 << 20];
	char			 err[512];
	int64_t			 user;
	int			 i, bad = 0, missing = 0, count = 0, rounds = 0;

	s = store_open(db, err, sizeof(err));
	tap_ok(s != NULL, "open %s", s ? "" : err);
	if (s == NULL)
		return;
	store_user_add(s, "+385911234567", NULL, "h", NULL, &user);
	memset(&ch, 0, sizeof(ch));
	ch.owner = user;
	snprintf(ch.name, sizeof(ch.name), "Eileen");
	store_character_add(s, &ch);
	for (i = 0; i < KILL_ROUNDS; i++) {
		if (kill_round(db, user, ch.id, buf, sizeof(buf)) == 0)
			rounds++;
		missing += kill_check(s, buf, &count);
		if (store_check(s, err, sizeof(err)) != 0)
			bad++;
	}
	tap_ok(rounds == KILL_ROUNDS, "%d writers killed with SIGKILL", rounds);
	tap_ok(count > 0, "they reported %d messages accepted", count);
	tap_ok(missing == 0, "every one reported is in the store (%d missing)",
	    missing);
	tap_ok(bad == 0 && store_check(s, err, sizeof(err)) == 0,
	    "store_check finds every message whole %s", err);
	store_close(s);
}

#ifdef HAVE_LIBPQ
/* Cut the store's connection as a server restart does. */
static int
retry_cut(struct testraw *raw)
{
	return (int)testraw_int(raw, "SELECT count(pg_terminate_backend(pid))"
	    " FROM pg_stat_activity WHERE application_name = 't_store_kill'"
	    " AND pid != pg_backend_pid()");
}

static void
retry_test(const char *db)
{
	struct store		*s;
	struct store_user	 u;
	struct testraw		*raw;
	char			 err[512], sql[160];
	int64_t			 a = 0, b = 0, c = 0;

	s = store_open(db, err, sizeof(err));
	raw = testraw_open(db);
	if (s == NULL || raw == NULL) {
		tap_ok(0, "open for the retries");
		return;
	}
	tap_ok(testraw_int(raw, "SELECT count(*) FROM pg_stat_activity WHERE"
	    " application_name = 't_store_kill'") == 1,
	    "the store connects under the program's application_name");
	tap_ok(store_tx_begin(s) == 0 &&
	    store_user_add(s, "+385910000001", NULL, "h", NULL, &a) == 0,
	    "a transaction writes a row");
	tap_ok(retry_cut(raw) == 1, "its connection is cut mid-transaction");
	/* Someone else takes the next id meanwhile. */
	testraw_exec(raw, "INSERT INTO \"user\" (msisdn, created) VALUES"
	    " ('+385910000009', 0)");
	tap_ok(store_user_add(s, "+385910000002", NULL, "h", NULL, &b) == 0,
	    "the next statement replays the transaction on a new connection");
	tap_ok(store_tx_commit(s) == 0, "and it commits");
	snprintf(sql, sizeof(sql), "SELECT id FROM \"user\" WHERE msisdn ="
	    " '+385910000001'");
	c = testraw_int(raw, sql);
	tap_ok(c == a && store_user_get(s, b, &u) == 0 &&
	    strcmp(u.msisdn, "+385910000002") == 0,
	    "both rows committed, the first under the id it was given (%lld)",
	    (long long)c);
	tap_ok(retry_cut(raw) == 1 && store_user_get(s, a, &u) == 0,
	    "an idle connection cut is replaced before the next statement");
	tap_ok(store_tx_begin(s) == 0 && retry_cut(raw) == 1 &&
	    store_user_add(s, "+385910000003", NULL, "h", NULL, &c) == 0 &&
	    store_tx_commit(s) == 0 && store_user_by_msisdn(s,
	    "+385910000003", &u) == 0, "a cut right after BEGIN is retried");
	store_close(s);
	testraw_close(raw);
}
#endif

int
main(void)
{
	char		 tmpl[] = "/tmp/t_store_kill.XXXXXX", path[256];

	if (mkdtemp(tmpl) == NULL)
		return 1;
	srand((unsigned)getpid());
	snprintf(path, sizeof(path), "%s/db", tmpl);
	kill_test(teststore_db(path));
#ifdef HAVE_LIBPQ
	if (teststore_pg())
		retry_test(teststore_db(path));
#endif
	teststore_remove(tmpl, "db");
	rmdir(tmpl);
	return tap_done();
}
