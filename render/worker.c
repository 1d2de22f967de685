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
 * A render worker: one process per concurrent synthesis (espeak-ng is
 * not thread-safe). It claims a job under a lease, forks a child for it,
 * renews the lease while the child works, and records the outcome; a
 * child that crashes fails only that attempt, which another worker (or
 * this one) retries until max-attempts.
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "clock.h"
#include "cmdline.h"
#include "job.h"
#include "log.h"
#include "notify.h"
#include "worker.h"
#include "store.h"

/* An idle worker's longest sleep, a safety net only. */
#define WORKER_IDLE_MAX_MS	(3600 * 1000)

static volatile sig_atomic_t	worker_stop;
static sigset_t			worker_sigmask;	/* as before we blocked */

static void
worker_signal(int sig)
{
	(void)sig;
	worker_stop = 1;
}

/*
 * Wait up to ms for a wake-up byte; drain what is there. SIGTERM and
 * SIGINT are blocked everywhere else, and let in only inside ppoll():
 * one that came while the worker was claiming (in SQLite's busy wait,
 * say) is taken here at once, not after a sleep of up to a lease.
 * The wake pipe at its end means the supervisor is gone (killed whole):
 * stop, rather than spin on a descriptor that is always readable.
 */
static void
worker_sleep(int wake_fd, int ms)
{
	struct pollfd	pfd = { wake_fd, POLLIN, 0 };
	struct timespec	ts;
	char		buf[64];
	ssize_t		n;

	ts.tv_sec = ms / 1000;
	ts.tv_nsec = (long)(ms % 1000) * 1000000L;
	if (ppoll(&pfd, 1, &ts, &worker_sigmask) <= 0 ||
	    !(pfd.revents & (POLLIN | POLLHUP)))
		return;
	while ((n = read(wake_fd, buf, sizeof(buf))) > 0)
		;
	if (n == 0)
		worker_stop = 1;
}

/*
 * How long an idle worker sleeps: until renderd wakes it (a new or
 * requeued job, from this host's notify socket or PostgreSQL's LISTEN)
 * or the earliest running lease runs out, on whichever host; no poll.
 */
static int
worker_idle_ms(struct store *s)
{
	int64_t	when, ms;

	if (store_job_next_lease(s, &when) != 0)
		return WORKER_IDLE_MAX_MS;
	ms = (when - (int64_t)time(NULL) + 1) * 1000;
	return ms < 100 ? 100 : ms > WORKER_IDLE_MAX_MS ? WORKER_IDLE_MAX_MS :
	    (int)ms;
}

/* Wake whoever waits for this message, in any process. */
static void
worker_notify(const struct conf *conf, struct store *s, int64_t message)
{
	struct store_message	*m;
	char			 dir[CONF_PATH + 16], err[256];

	if ((m = malloc(sizeof(*m))) == NULL)
		return;
	notify_dir(conf->data_dir, dir, sizeof(dir));
	if (store_message_get_id(s, message, m) == 0 &&
	    notify_post(dir, m->token, err, sizeof(err)) == -1)
		log_debug("- render notify-failed reason=\"%s\"", err);
	free(m);
}

static void
worker_child(const struct conf *conf, const char *db,
    const struct store_job *job)
{
	struct store		*s;
	struct render_job_times	 t;
	char			 err[1024], reason[STORE_REASON_MAX];
	int			 rv;

	signal(SIGTERM, SIG_DFL);
	signal(SIGINT, SIG_DFL);
	sigprocmask(SIG_SETMASK, &worker_sigmask, NULL);
	/* SQLite connections must not cross fork(): open our own. */
	if ((s = store_open(db, err, sizeof(err))) == NULL) {
		log_warnx("job-%lld render store-open-failed reason=\"%s\"",
		    (long long)job->id, err);
		_exit(RENDER_JOB_RETRY);
	}
	reason[0] = '\0';
	rv = render_job_run(conf, s, job, &t, reason, sizeof(reason));
	if (rv != RENDER_JOB_OK)
		/* The worker records the failure; tell it why. */
		printf("%s\n", reason);
	else
		/* Or where the time went, for its log line. */
		printf("setup=%.3f speech=%.3f anim=%.3f frames=%.3f "
		    "encode=%.3f store=%.3f cpu=%.3f runq=%.3f\n", t.setup,
		    t.speech, t.anim, t.frames, t.encode, t.store, t.cpu,
		    t.runq);
	fflush(stdout);
	store_close(s);
	_exit(rv);
}

/* Wait for the child, renewing the job's lease every third of it. */
static int
worker_wait(const struct conf *conf, struct store *s, const char *name,
    const struct store_job *job, pid_t pid, int fd)
{
	time_t	renewed = time(NULL);
	int	status = 0;

	for (;;) {
		struct pollfd	pfd = { fd, POLLIN, 0 };
		pid_t		w;

		poll(&pfd, 1, 200);
		w = waitpid(pid, &status, WNOHANG);
		if (w == pid)
			break;
		if (w == -1 && errno != EINTR)
			break;
		if (time(NULL) - renewed >= conf->render.lease / 3) {
			store_job_renew(s, job->id, name, conf->render.lease);
			renewed = time(NULL);
		}
	}
	return status;
}

/* The child's one line: its times, or why it failed. */
static void
worker_read_line(int fd, char *line, size_t linelen)
{
	ssize_t	n = read(fd, line, linelen - 1);

	line[n > 0 ? n : 0] = '\0';
	line[strcspn(line, "\n")] = '\0';
}

/* Record how the child ended: done, refused (bad input), or failed. */
static void
worker_outcome(const struct conf *conf, struct store *s,
    const struct store_job *job, int status, char *reason, size_t reasonlen,
    double claimed)
{
	if (WIFEXITED(status) && WEXITSTATUS(status) == RENDER_JOB_OK) {
		/* reason holds the child's times here. */
		log_info("job-%lld render done secs=%.3f %s",
		    (long long)job->id, clock_mono_sec() - claimed, reason);
		return;
	}
	if (WIFEXITED(status) && WEXITSTATUS(status) == RENDER_JOB_BAD) {
		log_info("job-%lld render refused reason=\"%s\"",
		    (long long)job->id, reason);
		store_job_fail(s, job->id, reason[0] ? reason :
		    "cannot render this message", 0);
		return;
	}
	if (WIFSIGNALED(status))
		snprintf(reason, reasonlen, "render worker crashed (signal %d)",
		    WTERMSIG(status));
	else if (reason[0] == '\0')
		snprintf(reason, reasonlen, "render failed");
	log_warnx("job-%lld render failed attempt=%d reason=\"%s\"",
	    (long long)job->id, job->attempts, reason);
	store_job_fail(s, job->id, reason, conf->render.max_attempts);
}

/* One claimed job: fork its child, wait, record the outcome. */
static void
worker_run(const struct conf *conf, struct store *s, const char *db,
    const char *name, const struct store_job *job)
{
	char	reason[STORE_REASON_MAX];
	int	status, fds[2];
	double	claimed = clock_mono_sec();
	pid_t	pid;

	log_info("job-%lld render claimed worker=%s attempt=%d",
	    (long long)job->id, name, job->attempts);
	store_message_progress(s, job->message, STORE_MSG_RENDERING, 0, NULL);
	worker_notify(conf, s, job->message);
	if (pipe(fds) == -1 || (pid = fork()) == -1) {
		store_job_fail(s, job->id, "internal error",
		    conf->render.max_attempts);
		return;
	}
	if (pid == 0) {
		close(fds[0]);
		dup2(fds[1], STDOUT_FILENO);
		close(fds[1]);
		worker_child(conf, db, job);
	}
	close(fds[1]);
	log_info("job-%lld render started child=%ld", (long long)job->id,
	    (long)pid);
	status = worker_wait(conf, s, name, job, pid, fds[0]);
	worker_read_line(fds[0], reason, sizeof(reason));
	close(fds[0]);
	worker_outcome(conf, s, job, status, reason, sizeof(reason), claimed);
	worker_notify(conf, s, job->message);
}

void
render_worker_main(const struct conf *conf, int index, int wake_fd)
{
	struct sigaction	 sa;
	struct store		*s;
	struct store_job	 job;
	sigset_t		 block;
	char			 db[CONF_PATH + 32], err[1024], name[64];
	int			 rv;

	sigemptyset(&block);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGINT);
	sigprocmask(SIG_BLOCK, &block, &worker_sigmask);
	sigdelset(&worker_sigmask, SIGTERM);
	sigdelset(&worker_sigmask, SIGINT);
	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = worker_signal;
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGINT, &sa, NULL);
	signal(SIGHUP, SIG_IGN);
	/* libav* would print to our stderr: warnings only when verbose. */
	av_log_set_level(log_getverbose() ? AV_LOG_WARNING : AV_LOG_QUIET);
	snprintf(name, sizeof(name), "w%d-%ld", index, (long)getpid());
	cmdline_db_path(conf, db, sizeof(db));
	if ((s = store_open(db, err, sizeof(err))) == NULL) {
		log_warnx("%s render store-open-failed reason=\"%s\"", name,
		    err);
		_exit(1);
	}
	if (render_job_init(conf, err, sizeof(err)) == -1) {
		log_warnx("%s render init-failed reason=\"%s\"", name, err);
		_exit(1);
	}
	log_info("%s render worker-ready", name);
	while (!worker_stop) {
		rv = store_job_claim(s, name, conf->render.lease, &job);
		if (rv == STORE_NOTFOUND) {
			worker_sleep(wake_fd, worker_idle_ms(s));
			continue;
		}
		if (rv != 0) {
			log_warnx("%s render claim-failed reason=\"%s\"", name,
			    store_errmsg(s));
			worker_sleep(wake_fd, 1000);
			continue;
		}
		worker_run(conf, s, db, name, &job);
	}
	log_info("%s render worker-stopped", name);
	store_close(s);
	_exit(0);
}
