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
 * The line protocol tests' helper: make users and characters with the
 * store API, and play livemail-renderd (claim jobs, mark messages
 * rendering then ready or failed, notify the waiters) until told to
 * stop, since the render pipeline is not wired to the store yet.
 *
 *   linep_helper setup DATA N	 N users +3859100000NN with PIN 1234
 *				 and three characters; prints ids
 *   linep_helper render DATA N	 render N jobs (ready), then exit
 *   linep_helper state DATA TOKEN queued|rendering|ready|failed [why]
 *   linep_helper state-quiet ...  the same without a notification
 *   linep_helper check DATA	 store_check, then messages and jobs
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "auth.h"
#include "notify.h"
#include "store.h"

static struct store *
helper_open(const char *data)
{
	struct store	*s;
	char		 path[1024], err[1024];
	const char	*db = getenv("LM_TEST_DATABASE");

	/* LM_TEST_DATABASE (tests/integ/store_pg.sh): that store instead. */
	if (db != NULL && strncmp(db, "postgresql://", 13) == 0)
		snprintf(path, sizeof(path), "%s", db);
	else
		snprintf(path, sizeof(path), "%s/livemail.db", data);
	if ((s = store_open(path, err, sizeof(err))) == NULL) {
		fprintf(stderr, "linep_helper: %s\n", err);
		exit(1);
	}
	return s;
}

static void
helper_notify(const char *data, const char *token)
{
	char	dir[1024], err[256];

	notify_dir(data, dir, sizeof(dir));
	if (notify_post(dir, token, err, sizeof(err)) == -1)
		fprintf(stderr, "linep_helper: notify: %s\n", err);
}

static int64_t
helper_user(struct store *s, const char *msisdn, const char *hash)
{
	struct store_user	u;
	int64_t			id;

	/* An operator's users: their numbers are verified. */
	if (store_user_add(s, msisdn, NULL, hash, NULL, &id) == 0 &&
	    store_user_set_flags(s, id, 1, 0) == 0)
		return id;
	if (store_user_by_msisdn(s, msisdn, &u) != 0) {
		fprintf(stderr, "linep_helper: %s\n", store_errmsg(s));
		exit(1);
	}
	return u.id;
}

static int64_t
helper_character(struct store *s, int64_t owner, const char *name, int pub)
{
	struct store_character	c;

	c = (struct store_character){ .owner = owner, .public = pub };
	snprintf(c.name, sizeof(c.name), "%s", name);
	if (store_character_add(s, &c) != 0) {
		fprintf(stderr, "linep_helper: %s\n", store_errmsg(s));
		exit(1);
	}
	return c.id;
}

static int
helper_setup(const char *data, int n)
{
	struct store	*s = helper_open(data);
	char		 hash[AUTH_HASH_MAX], blocked[AUTH_HASH_MAX];
	char		 msisdn[32];
	int64_t		 owner, other, pub, priv, own, dot;
	int		 i;

	/* The minimum cost keeps 500 logins fast; the gateway is the same. */
	if (auth_init() == -1 || auth_hash("1234", AUTH_COST_MIN, hash,
	    sizeof(hash)) == -1 || auth_hash("5678", AUTH_COST_MIN, blocked,
	    sizeof(blocked)) == -1)
		return 1;
	for (i = 0; i < n; i++) {
		snprintf(msisdn, sizeof(msisdn), "+3859100%05d", i);
		(void)helper_user(s, msisdn, hash);
	}
	owner = helper_user(s, "+385990000001", hash);
	other = helper_user(s, "+385990000002", hash);
	store_user_set_flags(s, helper_user(s, "+385990000003", blocked),
	    1, 1);
	pub = helper_character(s, owner, "Ana", 1);
	dot = helper_character(s, owner, ".dot name", 1);
	priv = helper_character(s, other, "Secret of two", 0);
	own = helper_character(s, owner, "Mine", 0);
	printf("PUBLIC=%" PRId64 " DOT=%" PRId64 " PRIVATE=%" PRId64
	    " OWN=%" PRId64 "\n", pub, dot, priv, own);
	store_close(s);
	return 0;
}

static int
helper_render(const char *data, int n)
{
	struct store		*s = helper_open(data);
	struct store_job	 j;
	struct store_message	 m;
	time_t			 end = time(NULL) + 60;
	int			 done = 0, rv;

	while (done < n && time(NULL) < end) {
		if ((rv = store_job_claim(s, "linep_helper", 60, &j)) ==
		    STORE_NOTFOUND) {
			usleep(2000);
			continue;
		}
		if (rv != 0 || store_message_get_id(s, j.message, &m) != 0) {
			fprintf(stderr, "linep_helper: %s\n", store_errmsg(s));
			return 1;
		}
		store_message_progress(s, m.id, STORE_MSG_RENDERING, 50, NULL);
		helper_notify(data, m.token);
		if (store_message_progress(s, m.id, STORE_MSG_READY, 100,
		    NULL) != 0 || store_job_done(s, j.id) != 0) {
			fprintf(stderr, "linep_helper: %s\n", store_errmsg(s));
			return 1;
		}
		helper_notify(data, m.token);
		done++;
	}
	printf("rendered=%d\n", done);
	store_close(s);
	return done == n ? 0 : 1;
}

static int
helper_state(const char *data, const char *token, const char *state,
    const char *why, int quiet)
{
	static const char	*names[] = { "queued", "rendering", "ready",
				    "failed" };
	struct store		*s = helper_open(data);
	struct store_message	 m;
	struct timespec		 ts;
	int			 i;

	for (i = 0; i < 4; i++)
		if (strcmp(state, names[i]) == 0)
			break;
	if (i == 4 || store_message_get(s, token, &m) != 0 ||
	    store_message_progress(s, m.id, (enum store_msg_state)i,
	    i == 1 ? 40 : i == 2 ? 100 : 0, why) != 0) {
		fprintf(stderr, "linep_helper: state %s %s failed\n", token,
		    state);
		return 1;
	}
	clock_gettime(CLOCK_REALTIME, &ts);
	if (!quiet)
		helper_notify(data, token);
	/* When the change was made known, for latency checks. */
	printf("notified=%.6f\n", (double)ts.tv_sec + ts.tv_nsec / 1e9);
	store_close(s);
	return 0;
}

struct helper_count {
	int	messages, ready;
};

static int
helper_count_msg(void *arg, const struct store_message *m)
{
	struct helper_count	*hc = arg;

	hc->messages++;
	if (m->state == STORE_MSG_READY)
		hc->ready++;
	return 0;
}

static int
helper_check(const char *data)
{
	struct store		*s = helper_open(data);
	struct helper_count	 hc;
	char			 err[512];
	int64_t			 id;
	int			 problems;

	problems = store_check(s, err, sizeof(err));
	memset(&hc, 0, sizeof(hc));
	/* Users are numbered from 1 without gaps here. */
	for (id = 1; id < 100000; id++) {
		struct store_user	u;

		if (store_user_get(s, id, &u) != 0)
			break;
		store_message_list(s, id, 0, 0, helper_count_msg, &hc);
	}
	printf("problems=%d messages=%d ready=%d%s%s\n", problems,
	    hc.messages, hc.ready, problems ? " first=" : "",
	    problems ? err : "");
	store_close(s);
	return problems == 0 ? 0 : 1;
}

int
main(int argc, char *argv[])
{
	if (argc == 4 && strcmp(argv[1], "setup") == 0)
		return helper_setup(argv[2], atoi(argv[3]));
	if (argc == 4 && strcmp(argv[1], "render") == 0)
		return helper_render(argv[2], atoi(argv[3]));
	if ((argc == 5 || argc == 6) && (strcmp(argv[1], "state") == 0 ||
	    strcmp(argv[1], "state-quiet") == 0))
		return helper_state(argv[2], argv[3], argv[4],
		    argc == 6 ? argv[5] : NULL, argv[1][5] != '\0');
	if (argc == 3 && strcmp(argv[1], "check") == 0)
		return helper_check(argv[2]);
	fprintf(stderr, "usage: linep_helper setup|render|state|check ...\n");
	return 2;
}
