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
 * Crash test of the store: a writer submitting messages (message, job
 * and two deliveries in one transaction) is killed with SIGKILL at many
 * points, first at every n-th SQLite VM step of the operation, then at
 * random times while it loops. After each kill the database is reopened:
 * every operation the writer reported as committed must be whole, and no
 * partial one may be visible.
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "store.h"
#include "tap.h"
#include "teststore.h"

static char	 db_path[256];
static int64_t	 char_id, user_id;
static long	 kill_at, steps;

static int
crash_progress(void *arg)
{
	(void)arg;
	if (++steps == kill_at)
		kill(getpid(), SIGKILL);
	return 0;
}

static int
crash_submit(struct store *s, struct store_message *m)
{
	struct store_delivery	d[2];

	teststore_message(m, user_id, char_id, "+385911111111",
	    "crash test message");
	memset(d, 0, sizeof(d));
	teststore_delivery(&d[0], "sms", "+385911111111");
	teststore_delivery(&d[1], "email", "a@example.org");
	return store_message_submit(s, m, d, 2);
}

/*
 * Child: submit once (kill_at > 0: die at that VM step) or in a loop,
 * writing each committed token to fd. Never returns.
 */
static void
crash_child(int fd, int loop)
{
	struct store		*s;
	struct store_message	 m;
	char			 err[256], line[64];

	if ((s = store_open(db_path, err, sizeof(err))) == NULL)
		_exit(3);
	if (kill_at > 0)
		store_debug_progress(s, 1, crash_progress, NULL);
	do {
		if (crash_submit(s, &m) != 0)
			_exit(4);
		snprintf(line, sizeof(line), "%s\n", m.token);
		if (write(fd, line, strlen(line)) != (ssize_t)strlen(line))
			_exit(5);
	} while (loop);
	store_close(s);
	_exit(0);
}

static int
count_dlv(void *arg, const struct store_delivery *d)
{
	(void)d;
	return teststore_count(arg);
}

/* Check that the message the child reported as line is whole. */
static int
crash_verify_token(struct store *s, char *line, int *ncommitted)
{
	struct store_message	m;
	int			n;

	line[strcspn(line, "\n")] = '\0';
	if (strlen(line) != 26)
		return 0;	/* the write itself was cut */
	if (store_message_get(s, line, &m) != 0)
		return -1;
	n = 0;
	store_delivery_list(s, m.id, count_dlv, &n);
	if (n != 2 || strcmp(m.text, "crash test message") != 0)
		return -1;
	(*ncommitted)++;
	return 0;
}

/* Read the tokens the child reported; check each is whole. */
static int
crash_verify(struct store *s, FILE *fp, int *ncommitted)
{
	char	line[64];

	while (fgets(line, sizeof(line), fp) != NULL)
		if (crash_verify_token(s, line, ncommitted) == -1)
			return -1;
	return 0;
}

static int
crash_run(long at, int loop, useconds_t delay, int *status, int *ncommitted)
{
	struct store	*s;
	FILE		*fp;
	char		 err[256], first[64] = "";
	int		 fds[2], problems;
	pid_t		 pid;

	if (pipe(fds) == -1)
		return -1;
	kill_at = at;
	steps = 0;
	if ((pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		close(fds[0]);
		crash_child(fds[1], loop);
	}
	close(fds[1]);
	fp = fdopen(fds[0], "r");
	if (loop) {
		/*
		 * Let the first commit through, however loaded the machine:
		 * the kill must land in the middle of a stream of commits.
		 */
		if (fgets(first, sizeof(first), fp) == NULL)
			first[0] = '\0';
		usleep(delay);
		kill(pid, SIGKILL);
	}
	waitpid(pid, status, 0);
	if ((s = store_open(db_path, err, sizeof(err))) == NULL) {
		tap_diag("reopen: %s", err);
		fclose(fp);
		return -1;
	}
	problems = store_check(s, err, sizeof(err));
	if (problems != 0)
		tap_diag("after kill: %s", err);
	if (problems == 0 && first[0] != '\0' &&
	    crash_verify_token(s, first, ncommitted) == -1) {
		tap_diag("the first committed message is not whole");
		problems = 1;
	}
	if (problems == 0 && crash_verify(s, fp, ncommitted) == -1) {
		tap_diag("a committed message is not whole");
		problems = 1;
	}
	fclose(fp);
	store_close(s);
	return problems;
}

/*
 * A fresh database dir/name with the sender and the character, so that
 * each part of the test is judged on its own.
 */
static int
crash_db(const char *dir, const char *name)
{
	struct store		*s;
	struct store_character	 c;
	char			 err[256];

	snprintf(db_path, sizeof(db_path), "%s/%s", dir, name);
	if ((s = store_open(db_path, err, sizeof(err))) == NULL) {
		tap_diag("open: %s", err);
		return -1;
	}
	store_user_add(s, "+385910000000", NULL, "h", NULL, &user_id);
	memset(&c, 0, sizeof(c));
	c.owner = user_id;
	snprintf(c.name, sizeof(c.name), "crash");
	store_character_add(s, &c);
	char_id = c.id;
	store_close(s);
	return char_id > 0 ? 0 : -1;
}

int
main(void)
{
	char			 dir[] = "/tmp/t_crash.XXXXXX", err[256];
	long			 at, completed_at = 0;
	int			 status, bad = 0, killed = 0, runs = 0, i;
	int			 committed = 0, loops_bad = 0, loop_commits = 0;

	if (mkdtemp(dir) == NULL || crash_db(dir, "steps.db") == -1)
		return 1;

	/*
	 * Kill at VM step 1, 2, 3, ... of one submit until it completes:
	 * every statement boundary and the steps inside each statement.
	 */
	for (at = 1; at < 100000; at += (at < 200 ? 1 : 7)) {
		int	before = committed;

		if (crash_run(at, 0, 0, &status, &committed) != 0)
			bad++;
		runs++;
		if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
			killed++;
			if (committed != before)
				bad++;	/* reported, yet killed first */
		} else {
			completed_at = at;
			break;
		}
	}
	tap_ok(killed > 50, "writer killed at %d VM steps of one submit",
	    killed);
	tap_ok(completed_at > 0, "the submit completes past step %ld",
	    completed_at);
	tap_ok(bad == 0, "after each of %d kills: nothing partial visible, "
	    "the store is sound", runs);

	/* Random kills of a writer looping submits, mid-commit included. */
	if (crash_db(dir, "loop.db") == -1)
		return 1;
	srand((unsigned)time(NULL));
	for (i = 0; i < 40; i++) {
		int before = loop_commits;

		if (crash_run(0, 1, (useconds_t)(1000 + rand() % 30000),
		    &status, &loop_commits) != 0)
			loops_bad++;
		(void)before;
	}
	tap_ok(loops_bad == 0, "40 random kills of a looping writer leave "
	    "every one of %d reported commits whole", loop_commits);
	tap_ok(loop_commits > 0, "the looping writer committed work");

	snprintf(err, sizeof(err), "rm -rf %s", dir);
	if (system(err) != 0)
		tap_diag("cleanup failed");
	return tap_done();
}
