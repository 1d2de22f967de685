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
 * livemail-renderd(8): the render pool's supervisor. It forks the
 * workers (-w, default one per core), restarts one that dies, wakes them
 * when a front end announces new work through the notify folder, and on
 * SIGTERM lets each finish its job before it exits. Jobs live in the
 * store under leases, so nothing is lost if renderd itself is killed.
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <event2/event.h>

#include "cmdline.h"
#include "conf.h"
#include "daemon.h"
#include "log.h"
#include "notify.h"
#include "worker.h"
#include "store.h"

#define RENDERD_MAX_WORKERS	64

struct renderd_worker {
	pid_t	pid;
	int	wake_fd;		/* write end of its wake pipe */
	time_t	started;
	int	quick_deaths;
};

struct renderd {
	int			 nworkers;	/* -w, 0 = from config */
	struct conf		 conf;
	struct event_base	*base;
	struct event		*ev_chld;
	struct event		*ev_notify;
	struct store		*listen;	/* PostgreSQL: LISTEN lm_job */
	struct event		*ev_listen;
	struct event		*ev_relisten;	/* after a lost connection */
	int			 relisten_secs;	/* its back-off */
	struct event		*ev_tick;
	int			 notify_fd;
	char			 notify_path[CONF_PATH + 64];
	int			 stopping;
	struct renderd_worker	 w[RENDERD_MAX_WORKERS];
};

static void	renderd_wake(struct renderd *);

static int
renderd_spawn(struct renderd *r, int i)
{
	int	fds[2];
	pid_t	pid;

	if (pipe2(fds, O_CLOEXEC) == -1)
		return -1;
	fcntl(fds[0], F_SETFL, O_NONBLOCK);
	fcntl(fds[1], F_SETFL, O_NONBLOCK);
	if ((pid = fork()) == -1) {
		close(fds[0]);
		close(fds[1]);
		return -1;
	}
	if (pid == 0) {
		int	k;

		close(fds[1]);
		if (r->notify_fd != -1)
			close(r->notify_fd);
		for (k = 0; k < r->nworkers; k++)
			if (k != i && r->w[k].wake_fd != -1)
				close(r->w[k].wake_fd);
		/* The event base belongs to the parent. */
		signal(SIGCHLD, SIG_DFL);
		render_worker_main(&r->conf, i, fds[0]);
	}
	close(fds[0]);
	r->w[i].pid = pid;
	r->w[i].wake_fd = fds[1];
	r->w[i].started = time(NULL);
	log_info("- renderd worker-started index=%d pid=%ld", i, (long)pid);
	return 0;
}

/* Requeue what a dead worker held, so another takes it at once. */
static void
renderd_release(struct renderd *r, int i, pid_t pid)
{
	struct store	*s;
	char		 db[CONF_PATH + 32], err[512], name[64];
	int		 n;

	snprintf(name, sizeof(name), "w%d-%ld", i, (long)pid);
	cmdline_db_path(&r->conf, db, sizeof(db));
	if ((s = store_open(db, err, sizeof(err))) == NULL)
		return;		/* the lease will run out instead */
	if ((n = store_job_release(s, name)) > 0)
		log_info("- renderd requeued jobs=%d worker=%s", n, name);
	store_close(s);
	renderd_wake(r);
}

static void
renderd_wake(struct renderd *r)
{
	int	i;

	for (i = 0; i < r->nworkers; i++)
		if (r->w[i].wake_fd != -1)
			(void)write(r->w[i].wake_fd, "!", 1);
}

static void
renderd_chld(evutil_socket_t sig, short ev, void *arg)
{
	struct renderd	*r = arg;
	int		 status, i, alive = 0;
	pid_t		 pid;

	(void)sig;
	(void)ev;
	while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
		for (i = 0; i < r->nworkers; i++) {
			if (r->w[i].pid != pid)
				continue;
			r->w[i].pid = 0;
			close(r->w[i].wake_fd);
			r->w[i].wake_fd = -1;
			if (r->stopping)
				break;
			log_warnx("- renderd worker-died index=%d status=%d", i,
			    WIFEXITED(status) ? WEXITSTATUS(status) :
			    128 + WTERMSIG(status));
			renderd_release(r, i, pid);
			if (time(NULL) - r->w[i].started < 2)
				r->w[i].quick_deaths++;
			else
				r->w[i].quick_deaths = 0;
			if (r->w[i].quick_deaths > 5) {
				log_warnx("- renderd worker-keeps-dying "
				    "index=%d", i);
				continue;
			}
			renderd_spawn(r, i);
		}
	}
	for (i = 0; i < r->nworkers; i++)
		if (r->w[i].pid > 0)
			alive++;
	if (r->stopping && alive == 0) {
		event_free(r->ev_chld);
		r->ev_chld = NULL;
		daemon_exit(r->base);
	}
}

static void
renderd_notified(evutil_socket_t fd, short ev, void *arg)
{
	struct renderd	*r = arg;
	char		 buf[NOTIFY_MSG_MAX];

	(void)ev;
	while (notify_recv((int)fd, buf, sizeof(buf)) > 0)
		;
	renderd_wake(r);
}

static void	renderd_listened(evutil_socket_t, short, void *);

/*
 * LISTEN for jobs on s, kept open for it (PostgreSQL; SQLite has no
 * LISTEN: s is closed and notify.c's socket does the waking).
 */
static void
renderd_listen(struct renderd *r, struct store *s)
{
	int	fd;

	if ((fd = store_listen(s, STORE_CHAN_JOB)) < 0) {
		store_close(s);
		return;
	}
	r->listen = s;
	r->ev_listen = event_new(r->base, fd, EV_READ | EV_PERSIST,
	    renderd_listened, r);
	event_add(r->ev_listen, NULL);
}

/* Connect again after a lost LISTEN, backing off from 1 s to 32 s. */
static void
renderd_relisten(evutil_socket_t fd, short ev, void *arg)
{
	struct renderd	*r = arg;
	struct store	*s;
	struct timeval	 tv = { 0, 0 };
	char		 db[CONF_PATH + 32], err[512];

	(void)fd;
	(void)ev;
	cmdline_db_path(&r->conf, db, sizeof(db));
	if (!r->stopping && (s = store_open(db, err, sizeof(err))) != NULL) {
		log_info("- renderd listen-again");
		r->relisten_secs = 0;
		renderd_wake(r);	/* what was queued meanwhile */
		renderd_listen(r, s);
		return;
	}
	if (r->stopping)
		return;
	r->relisten_secs = r->relisten_secs ? r->relisten_secs * 2 : 1;
	if (r->relisten_secs > 32)
		r->relisten_secs = 32;
	tv.tv_sec = r->relisten_secs;
	event_add(r->ev_relisten, &tv);
}

/* PostgreSQL: a job was queued on some host (STORE_CHAN_JOB). */
static void
renderd_listened(evutil_socket_t fd, short ev, void *arg)
{
	struct renderd	*r = arg;
	struct timeval	 tv = { 1, 0 };
	int		 n;

	(void)fd;
	(void)ev;
	if ((n = store_notified(r->listen, NULL, 0)) > 0)
		renderd_wake(r);
	else if (n == -1) {
		/* Lost: the workers' own polling carries on meanwhile. */
		log_warnx("- renderd listen-lost reason=\"%s\"",
		    store_errmsg(r->listen));
		event_free(r->ev_listen);
		r->ev_listen = NULL;
		store_close(r->listen);
		r->listen = NULL;
		if (r->ev_relisten == NULL)
			r->ev_relisten = evtimer_new(r->base,
			    renderd_relisten, r);
		event_add(r->ev_relisten, &tv);
	}
}

static int
renderd_flag(void *arg, int ch, const char *optarg)
{
	struct renderd	*r = arg;
	char		*end;
	long		 n;

	if (ch != 'w')
		return -1;
	n = strtol(optarg, &end, 10);
	if (*optarg == '\0' || *end != '\0' || n < 1 ||
	    n > RENDERD_MAX_WORKERS)
		return -1;
	r->nworkers = (int)n;
	return 0;
}

static int
renderd_start(void *arg, struct event_base *base, struct conf *c, char *err,
    size_t errlen)
{
	struct renderd	*r = arg;
	struct store	*s;
	char		 db[CONF_PATH + 32], dir[CONF_PATH + 16];
	long		 cores = sysconf(_SC_NPROCESSORS_ONLN);
	int		 i;

	r->conf = *c;
	r->base = base;
	if (r->nworkers == 0)
		r->nworkers = c->render.workers ? c->render.workers :
		    (cores > 0 ? (int)cores : 1);
	if (r->nworkers > RENDERD_MAX_WORKERS)
		r->nworkers = RENDERD_MAX_WORKERS;
	/* Migrate (or refuse a newer schema) before any worker starts. */
	cmdline_db_path(c, db, sizeof(db));
	if ((s = store_open(db, err, errlen)) == NULL)
		return -1;
	renderd_listen(r, s);
	notify_dir(c->data_dir, dir, sizeof(dir));
	r->notify_fd = notify_listen(dir, "renderd", r->notify_path,
	    sizeof(r->notify_path), err, errlen);
	if (r->notify_fd == -1)
		return -1;
	r->ev_notify = event_new(base, r->notify_fd, EV_READ | EV_PERSIST,
	    renderd_notified, r);
	event_add(r->ev_notify, NULL);
	r->ev_chld = evsignal_new(base, SIGCHLD, renderd_chld, r);
	evsignal_add(r->ev_chld, NULL);
	for (i = 0; i < r->nworkers; i++) {
		r->w[i].wake_fd = -1;
		if (renderd_spawn(r, i) == -1) {
			snprintf(err, errlen, "fork: %s", strerror(errno));
			return -1;
		}
	}
	/* A URI may hold a password: only the back end is logged. */
	log_info("- renderd ready workers=%d db=%s", r->nworkers,
	    strncmp(db, "postgres", 8) == 0 ? "postgresql" : db);
	return 0;
}

static void
renderd_stop(void *arg)
{
	struct renderd	*r = arg;
	int		 i, alive = 0;

	r->stopping = 1;
	event_free(r->ev_notify);
	r->ev_notify = NULL;
	if (r->ev_listen != NULL)
		event_free(r->ev_listen);
	r->ev_listen = NULL;
	store_close(r->listen);
	r->listen = NULL;
	if (r->ev_relisten != NULL)
		event_free(r->ev_relisten);
	r->ev_relisten = NULL;
	notify_close(r->notify_fd, r->notify_path);
	r->notify_fd = -1;
	/*
	 * Each worker finishes its job in hand, then exits. A byte on its
	 * wake pipe too: one whose signal came between its last look at
	 * the flag and its poll() would otherwise sleep out its idle time
	 * (up to an hour) before it saw it.
	 */
	for (i = 0; i < r->nworkers; i++)
		if (r->w[i].pid > 0) {
			kill(r->w[i].pid, SIGTERM);
			alive++;
		}
	renderd_wake(r);
	if (alive == 0) {
		event_free(r->ev_chld);
		r->ev_chld = NULL;
		daemon_exit(r->base);
	}
}

int
main(int argc, char *argv[])
{
	static const struct daemon_ops ops = {
		.name = "livemail-renderd",
		.opts = "w:",
		.usage = "[-w workers]",
		.flag = renderd_flag,
		.start = renderd_start,
		.stop = renderd_stop,
	};
	struct renderd	r;
	int		rv;

	memset(&r, 0, sizeof(r));
	r.notify_fd = -1;
	rv = daemon_main(&ops, &r, argc, argv);
	return rv;
}
