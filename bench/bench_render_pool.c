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
 * bench_render_pool: messages rendered per second by livemail-renderd
 * with 1 and 2 workers (issue 5 item 8: target ratio >= 1.7). Each
 * round makes a fresh data folder (a user, a character), queues M
 * messages of 10 to 15 words, starts renderd with -w N and waits, woken
 * through the notify folder like any waiter (store polled every 100 ms
 * as the fallback), until all are ready.
 *
 *   bench_render_pool [-k] [-b builddir] [-l n] [-m messages] [-r rounds]
 *       [-w workers,workers]
 *
 * Per round: wall time from renderd's start to the last message ready,
 * messages per second, submit-to-ready latency (median, p95; all are
 * queued at once, so this is mostly queueing) and claimed-to-ready (one
 * message while the others render); then -l messages sent one at a time
 * into the idle pool (submit to ready and to claimed: the wake-ups). From
 * the "render done" lines of renderd's log: where each job's time went,
 * its CPU time and its time runnable but waiting for a CPU, which on a
 * shared host is other work's, not renderd's; the wall time less that
 * wait gives a second ratio, of the pool on cores of its own. Each
 * round also times a control, processes that only spin the CPU, two at
 * once against one: what the host's cores give right then.
 */

#include <sys/stat.h>
#include <sys/wait.h>

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "clock.h"
#include "conf.h"
#include "notify.h"
#include "store.h"

#ifndef BENCH_SRCDIR
#define BENCH_SRCDIR	"."
#endif

#define POOL_MAX_MSG	1000
#define POOL_MAX_ROUNDS	16
#define POOL_TIMEOUT	900	/* seconds for one round */
#define POOL_MSISDN	"+385911234567"

/* Ten to fifteen words each, cycled over the messages. */
static const char *pool_texts[] = {
	"Peter bought a big map of the old town before the long trip",
	"Mama made apple pie for the whole family on a rainy Sunday",
	"Please call me when you arrive at the station so I can pick you up",
	"The meeting moved to Thursday afternoon because the boss is away",
	"Happy birthday my friend and I hope this year brings you joy",
	"We are waiting for you at the cafe near the harbour",
	"Do not forget to buy milk bread and eggs on your way home tonight",
	"The concert starts at eight so we should leave the house by seven",
	"I found your keys under the sofa in the living room this morning",
	"Our train is late again and we will miss the first half",
	"Thank you so much for the lovely flowers you sent yesterday",
	"The weather at the seaside is perfect and the water is warm",
	"Can you send me the address of the new office before noon",
	"My phone battery is almost empty so I will write later",
	"See you tomorrow at the usual place with the rest of the team",
	"The children loved the puppet show and want to go again next week",
};
#define POOL_NTEXTS	(sizeof(pool_texts) / sizeof(pool_texts[0]))

struct pool_msg {
	int64_t	id;
	double	submitted;
	double	claimed;		/* first seen rendering, or 0 */
	double	ready;			/* first seen ready, or 0 */
	int	failed;
};

struct pool_round {
	int	workers;
	int	nmsg;
	double	wall;
	double	rate;
	double	lat50, lat95;
	double	ren50, ren95;
	double	first_claim;		/* renderd start to first claim */
	double	cpu;			/* s, the jobs' children */
	int	nlat;			/* then one at a time: */
	double	one50, one95;		/* submit to ready */
	double	pick50, pick95;		/* submit to claimed */
	int	njobs;			/* "render done" lines read */
	double	job[8];			/* their mean times, as below */
	double	idle_wall;		/* wall less the jobs' runq / workers */
	char	load0[64], load1[64];
};

/* The times livemail-renderd logs on each "render done" line. */
static const char *pool_times[] = {
	"secs", "setup", "speech", "frames", "encode", "store", "cpu", "runq"
};
#define POOL_NTIMES	(sizeof(pool_times) / sizeof(pool_times[0]))

struct pool_poll {
	struct pool_msg	*msg;		/* the messages waited for */
	int		 nmsg;
	int64_t		 sender;
	int		 done;
	int		 failed;
	double		 t;
};

static const char	*builddir = ".";

static void
loadavg(char *buf, size_t len)
{
	FILE	*fp;

	buf[0] = '\0';
	if ((fp = fopen("/proc/loadavg", "r")) == NULL)
		return;
	if (fgets(buf, (int)len, fp) != NULL)
		buf[strcspn(buf, "\n")] = '\0';
	fclose(fp);
}

/* A fixed amount of CPU work sharing nothing (about 0.2 s here). */
static void
spin(void)
{
	volatile unsigned int	h = 1;
	unsigned long		i;

	for (i = 0; i < 60000000UL; i++)
		h = h * 1664525u + 1013904223u;
}

/*
 * The control: the speed-up two processes that only spin the CPU get
 * over one, right now. On an idle two-core host it is 2; it is less
 * when other work holds the cores, and then no pool can do better.
 */
static double
pool_control(void)
{
	double	t, one, two;
	int	i, k;
	pid_t	pid;

	for (k = 1, one = two = 0; k <= 2; k++) {
		t = clock_mono_sec();
		for (i = 0; i < k; i++)
			if ((pid = fork()) == 0) {
				spin();
				_exit(0);
			}
		while (wait(NULL) > 0)
			;
		if (k == 1)
			one = clock_mono_sec() - t;
		else
			two = clock_mono_sec() - t;
	}
	return 2 * one / two;
}

/* Run argv from the build folder; its first line of output into out. */
static int
run(char *const argv[], char *out, size_t outlen)
{
	char	path[PATH_MAX];
	int	fds[2], status;
	ssize_t	n;
	size_t	got = 0;
	pid_t	pid;

	snprintf(path, sizeof(path), "%s/%s", builddir, argv[0]);
	if (pipe(fds) == -1 || (pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		close(fds[0]);
		dup2(fds[1], STDOUT_FILENO);
		execv(path, argv);
		fprintf(stderr, "bench_render_pool: %s: %s\n", path,
		    strerror(errno));
		_exit(127);
	}
	close(fds[1]);
	while (got + 1 < outlen &&
	    (n = read(fds[0], out + got, outlen - 1 - got)) > 0)
		got += (size_t)n;
	out[got] = '\0';
	out[strcspn(out, "\n")] = '\0';
	close(fds[0]);
	if (waitpid(pid, &status, 0) == -1 || !WIFEXITED(status) ||
	    WEXITSTATUS(status) != 0)
		return -1;
	return 0;
}

/* A user and a public character in data folder dir; the character id. */
static long
pool_setup(const char *dir)
{
	char	photo[PATH_MAX], mask[PATH_MAX], out[256];
	char	*user[] = { "livemail", "-D", (char *)dir, "user", "add",
		    "--msisdn", POOL_MSISDN, "--pin", "4321", NULL };
	char	*chr[] = { "livemail", "-D", (char *)dir, "character", "add",
		    "--owner", POOL_MSISDN, "--name", "Bench", "--photo", photo,
		    "--mask", mask, "--public", NULL };

	snprintf(photo, sizeof(photo), "%s/tests/data/photo/astronaut-256.jpg",
	    BENCH_SRCDIR);
	snprintf(mask, sizeof(mask), "%s/tests/data/photo/astronaut-256.mask",
	    BENCH_SRCDIR);
	if (run(user, out, sizeof(out)) == -1 ||
	    run(chr, out, sizeof(out)) == -1)
		return -1;
	return strtol(out, NULL, 10);
}

/*
 * Queue n messages as `livemail send` does, timing each commit, with
 * texts from first on; wake renderd through ndir unless it is NULL.
 */
static int
pool_queue(struct store *s, long character, struct pool_msg *msg, int n,
    int first, const char *ndir, int64_t *sender)
{
	struct store_message	*m;
	struct store_user	 u;
	struct conf		 conf;
	int			 i;

	conf_defaults(&conf);
	if (store_user_by_msisdn(s, POOL_MSISDN, &u) != 0 ||
	    (m = malloc(sizeof(*m))) == NULL)
		return -1;
	*sender = u.id;
	for (i = 0; i < n; i++) {
		memset(m, 0, sizeof(*m));
		m->sender = u.id;
		m->character = character;
		snprintf(m->recipient, sizeof(m->recipient), "-");
		snprintf(m->text, sizeof(m->text), "%s",
		    pool_texts[(first + i) % POOL_NTEXTS]);
		snprintf(m->voice, sizeof(m->voice), "%s",
		    conf.render.default_voice);
		if (store_message_submit(s, m, NULL, 0) != 0) {
			free(m);
			return -1;
		}
		msg[i].id = m->id;
		msg[i].submitted = clock_mono_sec();
		msg[i].claimed = msg[i].ready = 0;
		msg[i].failed = 0;
		if (ndir != NULL) {
			char	err[256];

			(void)notify_post(ndir, m->token, err, sizeof(err));
		}
	}
	free(m);
	return 0;
}

static int
pool_poll_cb(void *arg, const struct store_message *m)
{
	struct pool_poll	*p = arg;
	int			 i;

	for (i = 0; i < p->nmsg; i++) {
		struct pool_msg	*pm = &p->msg[i];

		if (pm->id != m->id)
			continue;
		if (m->state != STORE_MSG_QUEUED && pm->claimed == 0)
			pm->claimed = p->t;
		if (m->state == STORE_MSG_READY && pm->ready == 0) {
			pm->ready = p->t;
			p->done++;
		} else if (m->state == STORE_MSG_FAILED && !pm->failed) {
			pm->failed = 1;
			p->failed++;
		}
		break;
	}
	return 0;
}

/*
 * Read renderd's log: the mean of each time over the jobs done, and the
 * wall time the round would have taken with the cores to itself. Each
 * worker renders its jobs one after the other, so the time its children
 * spent runnable but waiting for a CPU (other work on the host) lies on
 * its path: take their sum over the workers off the wall time.
 */
static void
pool_log(const char *dir, struct pool_round *r)
{
	char	path[PATH_MAX], line[1024], key[32], *p;
	long	job;
	double	sum[POOL_NTIMES];
	size_t	i;
	FILE	*fp;

	memset(sum, 0, sizeof(sum));
	snprintf(path, sizeof(path), "%s/renderd.log", dir);
	if ((fp = fopen(path, "r")) == NULL)
		return;
	while (fgets(line, sizeof(line), fp) != NULL) {
		/* Fresh store: the backlog's jobs are 1..nmsg. */
		if (strstr(line, " render done ") == NULL ||
		    (p = strstr(line, " job-")) == NULL ||
		    (job = strtol(p + 5, NULL, 10)) < 1 || job > r->nmsg)
			continue;
		r->njobs++;
		for (i = 0; i < POOL_NTIMES; i++) {
			snprintf(key, sizeof(key), " %s=", pool_times[i]);
			if ((p = strstr(line, key)) != NULL)
				sum[i] += strtod(p + strlen(key), NULL);
		}
	}
	fclose(fp);
	for (i = 0; i < POOL_NTIMES && r->njobs > 0; i++)
		r->job[i] = sum[i] / r->njobs;
	r->cpu = sum[POOL_NTIMES - 2];
	r->idle_wall = r->wall - sum[POOL_NTIMES - 1] / r->workers;
}

static pid_t
pool_renderd(const char *dir, int workers)
{
	char	path[PATH_MAX], log[PATH_MAX], w[16];
	pid_t	pid;
	int	fd;

	snprintf(path, sizeof(path), "%s/livemail-renderd", builddir);
	snprintf(log, sizeof(log), "%s/renderd.log", dir);
	snprintf(w, sizeof(w), "%d", workers);
	if ((pid = fork()) != 0)
		return pid;
	if ((fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644)) != -1) {
		dup2(fd, STDERR_FILENO);
		close(fd);
	}
	execl(path, "livemail-renderd", "-d", "-D", dir, "-w", w,
	    (char *)NULL);
	fprintf(stderr, "bench_render_pool: %s: %s\n", path, strerror(errno));
	_exit(127);
}

/*
 * Wait until every message of p is ready or failed, woken by renderd's
 * notify datagrams (the store is the truth; polled every 100 ms should
 * one be lost). Returns 0, or -1 if renderd died (*pid becomes -1), the
 * store failed or the time ran out.
 */
static int
pool_wait(struct store *s, int fd, pid_t *pid, struct pool_poll *p,
    double deadline)
{
	char	buf[NOTIFY_MSG_MAX];
	int	status;

	p->done = p->failed = 0;
	while (p->done + p->failed < p->nmsg) {
		struct pollfd	pfd = { fd, POLLIN, 0 };

		p->t = clock_mono_sec();
		if (store_message_list(s, p->sender, 0, 0, pool_poll_cb,
		    p) != 0) {
			fprintf(stderr, "bench_render_pool: poll: %s\n",
			    store_errmsg(s));
			return -1;
		}
		if (p->done + p->failed == p->nmsg)
			break;
		if (waitpid(*pid, &status, WNOHANG) == *pid) {
			fprintf(stderr, "bench_render_pool: renderd died\n");
			*pid = -1;
			return -1;
		}
		if (clock_mono_sec() > deadline)
			return -1;
		poll(&pfd, 1, 100);
		while (notify_recv(fd, buf, sizeof(buf)) > 0)
			;
	}
	return p->failed == 0 ? 0 : -1;
}

/*
 * The round's figures from the times of its messages (started at t0):
 * wall time and rate of the batch, then the quantiles; v holds as many
 * values as there are messages.
 */
static void
pool_figures(const struct pool_msg *msg, double t0, double *v,
    struct pool_round *r)
{
	int	i, nmsg = r->nmsg, nlat = r->nlat;

	r->wall = 0;
	r->first_claim = 1e9;
	for (i = 0; i < nmsg; i++) {
		if (msg[i].ready - t0 > r->wall)
			r->wall = msg[i].ready - t0;
		if (msg[i].claimed - t0 < r->first_claim)
			r->first_claim = msg[i].claimed - t0;
	}
	r->rate = nmsg / r->wall;
	for (i = 0; i < nmsg; i++)
		v[i] = msg[i].ready - msg[i].submitted;
	r->lat50 = bench_quantile(v, (size_t)nmsg, 0.5);
	r->lat95 = bench_quantile(v, (size_t)nmsg, 0.95);
	for (i = 0; i < nmsg; i++)
		v[i] = msg[i].ready - msg[i].claimed;
	r->ren50 = bench_quantile(v, (size_t)nmsg, 0.5);
	r->ren95 = bench_quantile(v, (size_t)nmsg, 0.95);
	if (nlat > 0) {
		for (i = 0; i < nlat; i++)
			v[i] = msg[nmsg + i].ready - msg[nmsg + i].submitted;
		r->one50 = bench_quantile(v, (size_t)nlat, 0.5);
		r->one95 = bench_quantile(v, (size_t)nlat, 0.95);
		for (i = 0; i < nlat; i++)
			v[i] = msg[nmsg + i].claimed - msg[nmsg + i].submitted;
		r->pick50 = bench_quantile(v, (size_t)nlat, 0.5);
		r->pick95 = bench_quantile(v, (size_t)nlat, 0.95);
	}
}

static int
pool_round(int workers, int nmsg, int nlat, int keep, struct pool_round *r)
{
	struct pool_msg		*msg;
	struct pool_poll	 p;
	struct store		*s;
	char			 dir[] = "/tmp/lm-poolbench.XXXXXX";
	char			 db[PATH_MAX], ndir[PATH_MAX], sock[PATH_MAX];
	char			 err[512];
	double			 t0, *v;
	long			 character;
	int			 i, fd, status, rv = -1;
	pid_t			 pid;

	memset(r, 0, sizeof(*r));
	r->workers = workers;
	r->nmsg = nmsg;
	r->nlat = nlat;
	if (mkdtemp(dir) == NULL || (msg = calloc((size_t)(nmsg + nlat),
	    sizeof(*msg))) == NULL || (v = calloc((size_t)(nmsg + nlat),
	    sizeof(*v))) == NULL)
		return -1;
	if ((character = pool_setup(dir)) < 1) {
		fprintf(stderr, "bench_render_pool: setup failed in %s\n", dir);
		return -1;
	}
	snprintf(db, sizeof(db), "%s/livemail.db", dir);
	if ((s = store_open(db, err, sizeof(err))) == NULL) {
		fprintf(stderr, "bench_render_pool: %s\n", err);
		return -1;
	}
	memset(&p, 0, sizeof(p));
	p.msg = msg;
	p.nmsg = nmsg;
	if (pool_queue(s, character, msg, nmsg, 0, NULL, &p.sender) == -1) {
		fprintf(stderr, "bench_render_pool: queue: %s\n",
		    store_errmsg(s));
		goto out;
	}
	/* Listen before renderd starts so no wake-up is missed. */
	notify_dir(dir, ndir, sizeof(ndir));
	if ((fd = notify_listen(ndir, "bench", sock, sizeof(sock), err,
	    sizeof(err))) == -1) {
		fprintf(stderr, "bench_render_pool: %s\n", err);
		goto out;
	}
	loadavg(r->load0, sizeof(r->load0));
	t0 = clock_mono_sec();
	if ((pid = pool_renderd(dir, workers)) == -1)
		goto out_fd;
	if (pool_wait(s, fd, &pid, &p, t0 + POOL_TIMEOUT) == -1)
		goto fail;
	loadavg(r->load1, sizeof(r->load1));
	/*
	 * Then one message at a time into an idle pool: the latency a
	 * sender sees, wake-ups included (renderd's workers and ours).
	 */
	for (i = 0; i < nlat; i++) {
		struct pool_poll	q = p;

		q.msg = &msg[nmsg + i];
		q.nmsg = 1;
		if (pool_queue(s, character, q.msg, 1, nmsg + i, ndir,
		    &q.sender) == -1 ||
		    pool_wait(s, fd, &pid, &q, clock_mono_sec() +
		    POOL_TIMEOUT) == -1)
			goto fail;
	}
	kill(pid, SIGTERM);
	waitpid(pid, &status, 0);
	pid = -1;
	pool_figures(msg, t0, v, r);
	pool_log(dir, r);
	rv = 0;
	goto out_fd;
fail:
	fprintf(stderr, "bench_render_pool: stopped waiting (see "
	    "%s/renderd.log)\n", dir);
	keep = 1;
	if (pid != -1) {
		kill(pid, SIGTERM);
		waitpid(pid, &status, 0);
	}
out_fd:
	notify_close(fd, sock);
out:
	store_close(s);
	free(msg);
	free(v);
	if (!keep)
		bench_rmtree(dir);
	else
		fprintf(stderr, "bench_render_pool: kept %s\n", dir);
	return rv;
}

static void
pool_print(const struct pool_round *r)
{
	printf("workers=%d messages=%d wall=%.2fs rate=%.3f msg/s\n"
	    "  queued at once: submit-to-ready p50=%.2fs p95=%.2fs, "
	    "claimed-to-ready p50=%.3fs p95=%.3fs, first claim %.3fs after "
	    "start\n", r->workers, r->nmsg, r->wall, r->rate, r->lat50,
	    r->lat95, r->ren50, r->ren95, r->first_claim);
	if (r->nlat > 0)
		printf("  one at a time (%d): submit-to-ready p50=%.3fs "
		    "p95=%.3fs, submit-to-claimed p50=%.3fs p95=%.3fs\n",
		    r->nlat, r->one50, r->one95, r->pick50, r->pick95);
	printf("  loadavg before: %s\n  loadavg after:  %s\n", r->load0,
	    r->load1);
	printf("  jobs' CPU %.3fs/msg, CPU use %.2f of %d workers\n",
	    r->njobs ? r->cpu / r->njobs : 0, r->cpu / r->wall, r->workers);
	if (r->njobs > 0) {
		size_t	i;

		printf("  per job (renderd's log, mean s):");
		for (i = 0; i < POOL_NTIMES; i++)
			printf(" %s=%.3f", pool_times[i], r->job[i]);
		printf("\n  without the jobs' run-queue wait: wall=%.2fs "
		    "rate=%.3f msg/s\n", r->idle_wall,
		    r->nmsg / r->idle_wall);
	}
	fflush(stdout);
}

static void
usage(void)
{
	fprintf(stderr, "usage: bench_render_pool [-k] [-b builddir] "
	    "[-l one-at-a-time] [-m messages] [-r rounds] "
	    "[-w workers,workers]\n");
	exit(2);
}

int
main(int argc, char *argv[])
{
	struct pool_round	 r[POOL_MAX_ROUNDS][2];
	double			 ratios[POOL_MAX_ROUNDS];
	double			 iratios[POOL_MAX_ROUNDS];
	double			 ctl0, ctl1;
	char			 load[64], *end;
	int			 ch, i, k, nmsg = 40, nlat = 10, rounds = 1;
	int			 keep = 0;
	int			 w[2] = { 1, 2 };

	while ((ch = getopt(argc, argv, "b:kl:m:r:w:")) != -1) {
		switch (ch) {
		case 'b':
			builddir = optarg;
			break;
		case 'k':
			keep = 1;
			break;
		case 'l':
			nlat = (int)strtol(optarg, &end, 10);
			if (*end != '\0' || nlat < 0 || nlat > POOL_MAX_MSG)
				usage();
			break;
		case 'm':
			nmsg = (int)strtol(optarg, &end, 10);
			if (*end != '\0' || nmsg < 1 || nmsg > POOL_MAX_MSG)
				usage();
			break;
		case 'r':
			rounds = (int)strtol(optarg, &end, 10);
			if (*end != '\0' || rounds < 1 ||
			    rounds > POOL_MAX_ROUNDS)
				usage();
			break;
		case 'w':
			if (sscanf(optarg, "%d,%d", &w[0], &w[1]) != 2 ||
			    w[0] < 1 || w[1] < 1)
				usage();
			break;
		default:
			usage();
		}
	}
	if (argc != optind)
		usage();
	/* The CLI finds espeak-ng data and the face model through this. */
	setenv("LM_DATADIR", BENCH_SRCDIR "/data", 0);
	loadavg(load, sizeof(load));
	printf("bench_render_pool: %d messages of 10-15 words, workers %d "
	    "and %d, %ld cores, loadavg %s\n", nmsg, w[0], w[1],
	    sysconf(_SC_NPROCESSORS_ONLN), load);
	for (i = 0; i < rounds; i++) {
		ctl0 = pool_control();
		/* Alternate the order so a drifting load favours neither. */
		for (k = 0; k < 2; k++) {
			int	j = i % 2 ? 1 - k : k;

			if (pool_round(w[j], nmsg, nlat, keep, &r[i][j]) ==
			    -1)
				return 1;
			pool_print(&r[i][j]);
		}
		ctl1 = pool_control();
		ratios[i] = r[i][1].rate / r[i][0].rate;
		iratios[i] = r[i][0].idle_wall / r[i][1].idle_wall;
		printf("round %d: ratio %d:%d workers = %.2f (target >= 1.7); "
		    "without the run-queue wait %.2f; control (two spinning "
		    "processes over one, before and after) %.2f %.2f\n", i + 1,
		    w[1], w[0], ratios[i], iratios[i], ctl0, ctl1);
		fflush(stdout);
	}
	if (rounds > 1)
		printf("median ratio over %d rounds = %.2f; without the "
		    "run-queue wait %.2f\n", rounds,
		    bench_quantile(ratios, (size_t)rounds, 0.5),
		    bench_quantile(iratios, (size_t)rounds, 0.5));
	return 0;
}
