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
 * The pool: a queue under a mutex for the threads, a done list, and an
 * eventfd(2) that wakes the loop when the done list stops being empty
 * (so the event base needs no locking).
 */

#include <sys/eventfd.h>

#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pool.h"

struct pool {
	pthread_mutex_t	 mtx;
	pthread_cond_t	 cond;
	struct pool_job	*head, *tail;		/* queued */
	struct pool_job	*done_head, *done_tail;	/* finished */
	size_t		 queued, max_queued, pending;
	int		 stopping;
	int		 discard;		/* drop the queue on stop */
	int		 efd;
	struct event	*ev;
	int		 nthreads;		/* started */
	pthread_t	 threads[POOL_THREADS_MAX];
	void		*ctx[POOL_THREADS_MAX];
	pool_close_fn	 close;
};

struct pool_thread {
	struct pool	*p;
	void		*ctx;
};

static void
pool_append(struct pool_job **head, struct pool_job **tail,
    struct pool_job *j)
{
	j->pj_next = NULL;
	if (*tail != NULL)
		(*tail)->pj_next = j;
	else
		*head = j;
	*tail = j;
}

static void *
pool_thread(void *arg)
{
	struct pool	*p = ((struct pool_thread *)arg)->p;
	void		*ctx = ((struct pool_thread *)arg)->ctx;
	struct pool_job	*j;
	uint64_t	 one = 1;
	int		 wake;

	free(arg);
	pthread_mutex_lock(&p->mtx);
	for (;;) {
		while (p->head == NULL && !p->stopping)
			pthread_cond_wait(&p->cond, &p->mtx);
		if ((j = p->head) == NULL || (p->stopping && p->discard))
			break;
		if ((p->head = j->pj_next) == NULL)
			p->tail = NULL;
		p->queued--;
		pthread_mutex_unlock(&p->mtx);

		j->pj_run(j, ctx);

		pthread_mutex_lock(&p->mtx);
		wake = p->done_head == NULL;
		pool_append(&p->done_head, &p->done_tail, j);
		/* One write per batch: the loop takes the whole list. */
		if (wake && write(p->efd, &one, sizeof(one)) == -1 &&
		    errno != EAGAIN)
			abort();
	}
	pthread_mutex_unlock(&p->mtx);
	return NULL;
}

/* Run the completions of everything finished so far, in order. */
static void
pool_reap(struct pool *p)
{
	struct pool_job	*j, *next;

	pthread_mutex_lock(&p->mtx);
	j = p->done_head;
	p->done_head = p->done_tail = NULL;
	pthread_mutex_unlock(&p->mtx);
	for (; j != NULL; j = next) {
		next = j->pj_next;
		/* Not pending in its own completion (a stop may wait on 0). */
		pthread_mutex_lock(&p->mtx);
		p->pending--;
		pthread_mutex_unlock(&p->mtx);
		j->pj_done(j);
	}
}

static void
pool_wakeup(evutil_socket_t fd, short ev, void *arg)
{
	uint64_t	v;

	(void)ev;
	if (read(fd, &v, sizeof(v)) == -1 && errno != EAGAIN)
		return;
	pool_reap(arg);
}

static int
pool_start(struct pool *p, int nthreads, char *err, size_t errlen)
{
	struct pool_thread	*pt;
	int			 i;

	for (i = 0; i < nthreads; i++) {
		if ((pt = malloc(sizeof(*pt))) == NULL) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		pt->p = p;
		pt->ctx = p->ctx[i];
		if ((errno = pthread_create(&p->threads[i], NULL, pool_thread,
		    pt)) != 0) {
			snprintf(err, errlen, "pthread_create: %s",
			    strerror(errno));
			free(pt);
			return -1;
		}
		p->nthreads++;
	}
	return 0;
}

struct pool *
pool_new(struct event_base *base, int nthreads, size_t max_queued,
    pool_open_fn open, pool_close_fn close, void *arg, char *err,
    size_t errlen)
{
	struct pool	*p;
	int		 i;

	if (nthreads < 1 || nthreads > POOL_THREADS_MAX) {
		snprintf(err, errlen, "1 to %d threads", POOL_THREADS_MAX);
		return NULL;
	}
	if ((p = calloc(1, sizeof(*p))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	pthread_mutex_init(&p->mtx, NULL);
	pthread_cond_init(&p->cond, NULL);
	p->max_queued = max_queued;
	p->close = close;
	if ((p->efd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) == -1) {
		snprintf(err, errlen, "eventfd: %s", strerror(errno));
		goto fail;
	}
	if ((p->ev = event_new(base, p->efd, EV_READ | EV_PERSIST,
	    pool_wakeup, p)) == NULL || event_add(p->ev, NULL) == -1) {
		snprintf(err, errlen, "event_new failed");
		goto fail;
	}
	for (i = 0; i < nthreads && open != NULL; i++)
		if ((p->ctx[i] = open(arg, err, errlen)) == NULL)
			goto fail;
	if (pool_start(p, nthreads, err, errlen) == -1)
		goto fail;
	return p;
fail:
	pool_free(p);
	return NULL;
}

int
pool_submit(struct pool *p, struct pool_job *j, pool_run_fn run,
    pool_done_fn done)
{
	j->pj_run = run;
	j->pj_done = done;
	pthread_mutex_lock(&p->mtx);
	if (p->stopping || p->queued >= p->max_queued) {
		pthread_mutex_unlock(&p->mtx);
		return -1;
	}
	p->queued++;
	p->pending++;
	pool_append(&p->head, &p->tail, j);
	pthread_cond_signal(&p->cond);
	pthread_mutex_unlock(&p->mtx);
	return 0;
}

size_t
pool_pending(struct pool *p)
{
	size_t	n;

	pthread_mutex_lock(&p->mtx);
	n = p->pending;
	pthread_mutex_unlock(&p->mtx);
	return n;
}

static void
pool_stop(struct pool *p, int discard)
{
	int	i;

	if (p == NULL)
		return;
	pthread_mutex_lock(&p->mtx);
	p->stopping = 1;
	p->discard = discard;
	pthread_cond_broadcast(&p->cond);
	pthread_mutex_unlock(&p->mtx);
	for (i = 0; i < p->nthreads; i++)
		pthread_join(p->threads[i], NULL);
	if (!discard)
		pool_reap(p);
	if (p->ev != NULL)
		event_free(p->ev);
	if (p->efd != -1)
		close(p->efd);
	for (i = 0; i < POOL_THREADS_MAX && p->close != NULL; i++)
		if (p->ctx[i] != NULL)
			p->close(p->ctx[i]);
	pthread_mutex_destroy(&p->mtx);
	pthread_cond_destroy(&p->cond);
	free(p);
}

void
pool_free(struct pool *p)
{
	pool_stop(p, 0);
}

void
pool_discard(struct pool *p)
{
	pool_stop(p, 1);
}
