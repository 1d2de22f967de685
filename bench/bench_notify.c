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
 * LISTEN/NOTIFY wake-up latency over the store (PostgreSQL): one
 * handle LISTENs on lm_job as renderd's supervisor does, another
 * submits a message (its job's INSERT notifies at COMMIT); the time
 * from the commit's return to the listener's socket waking, and from
 * the submit's start, each message in turn. Target: median <= 10 ms.
 * The baseline in the same run: one SELECT 1 round trip.
 *
 *	bench/bench_notify [-n messages] postgresql://...
 */

#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "clock.h"
#include "store.h"

static int
notify_setup(struct store *s, int64_t *ch)
{
	struct store_character	c;
	int64_t			user;

	if (store_user_add(s, "+385919999999", NULL, "h", NULL, &user) != 0)
		return -1;
	memset(&c, 0, sizeof(c));
	c.owner = user;
	snprintf(c.name, sizeof(c.name), "Bench");
	if (store_character_add(s, &c) != 0)
		return -1;
	*ch = c.id;
	return 0;
}

static void
notify_print(const char *what, double *v, int n)
{
	printf("%s: median %.2f ms, p99 %.2f ms (%d)\n", what,
	    1000 * bench_median(v, (size_t)n),
	    1000 * bench_quantile(v, (size_t)n, 0.99), n);
}

int
main(int argc, char *argv[])
{
	static const char	 usage[] = "usage: bench_notify [-n messages] "
				    "postgresql://...\n";
	struct bench_opt	 opts[] = { { 'n', NULL, NULL, NULL },
				    { 0, NULL, NULL, NULL } };
	struct store		*a, *b;
	struct store_message	 m;
	struct store_delivery	 d;
	struct pollfd		 pfd;
	char			 err[512], chan[32], buf[128];
	double			*commit, *whole, *rtt, t0, t1, t2;
	int64_t			 ch;
	int			 i, n = 200, fd, got = 0;

	opts[0].i = &n;
	if ((i = bench_getopt(argc, argv, opts, usage)) == -1 || i >= argc ||
	    n < 1) {
		fputs(usage, stderr);
		return 2;
	}
	if ((a = store_open(argv[i], err, sizeof(err))) == NULL ||
	    (b = store_open(argv[i], err, sizeof(err))) == NULL) {
		fprintf(stderr, "bench_notify: %s\n", err);
		return 1;
	}
	if ((fd = store_listen(a, STORE_CHAN_JOB)) < 0 ||
	    notify_setup(b, &ch) == -1) {
		fprintf(stderr, "bench_notify: a PostgreSQL store is needed "
		    "(%s)\n", store_errmsg(b));
		return 1;
	}
	commit = calloc((size_t)n, sizeof(double));
	whole = calloc((size_t)n, sizeof(double));
	rtt = calloc((size_t)n, sizeof(double));
	if (commit == NULL || whole == NULL || rtt == NULL)
		return 1;
	memset(&d, 0, sizeof(d));
	snprintf(d.channel, sizeof(d.channel), "link");
	snprintf(d.address, sizeof(d.address), "+385917654321");
	for (i = 0; i < n; i++) {
		t0 = clock_mono_sec();
		(void)store_job_count(b, STORE_JOB_DONE);
		rtt[i] = clock_mono_sec() - t0;
		memset(&m, 0, sizeof(m));
		m.sender = 0;
		m.character = ch;
		snprintf(m.recipient, sizeof(m.recipient), "+385917654321");
		snprintf(m.text, sizeof(m.text), "bench %d", i);
		snprintf(m.voice, sizeof(m.voice), "en");
		t0 = clock_mono_sec();
		if (store_message_submit(b, &m, &d, 1) != 0) {
			fprintf(stderr, "bench_notify: %s\n", store_errmsg(b));
			return 1;
		}
		t1 = clock_mono_sec();
		pfd.fd = fd;
		pfd.events = POLLIN;
		got = 0;
		while (got == 0 && poll(&pfd, 1, 5000) > 0)
			while (store_notify_next(a, chan, sizeof(chan), buf,
			    sizeof(buf)) == 1)
				got++;
		t2 = clock_mono_sec();
		if (got == 0) {
			fprintf(stderr, "bench_notify: no wake-up in 5 s\n");
			return 1;
		}
		commit[i] = t2 - t1;
		whole[i] = t2 - t0;
	}
	notify_print("baseline SELECT round trip", rtt, n);
	notify_print("wake-up after COMMIT", commit, n);
	notify_print("submit to wake-up", whole, n);
	printf("target: wake-up median <= 10 ms: %s\n",
	    bench_median(commit, (size_t)n) <= 0.010 ? "met" : "missed");
	store_close(a);
	store_close(b);
	free(commit);
	free(whole);
	free(rtt);
	return 0;
}
