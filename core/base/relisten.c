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
 * Wake-up sources made again after a loss (relisten.h): one read event
 * while the source is up, one timer while it is down.
 */

#include <stdlib.h>

#include <event2/event.h>

#include "relisten.h"

#define RELISTEN_MAX_SECS	32

struct relisten {
	struct event_base		*base;
	const struct relisten_ops	*ops;
	void				*arg;
	struct event			*ev;	/* reading, while up */
	struct event			*timer;	/* opening again, while down */
	int				 secs;	/* the back-off */
	int				 opened;
};

static void	relisten_open(evutil_socket_t, short, void *);

static void
relisten_down(struct relisten *rl)
{
	struct timeval	tv = { 0, 0 };

	if (rl->ev != NULL) {
		event_free(rl->ev);
		rl->ev = NULL;
		rl->ops->close(rl->arg);
	}
	rl->secs = rl->secs ? rl->secs * 2 : 1;
	if (rl->secs > RELISTEN_MAX_SECS)
		rl->secs = RELISTEN_MAX_SECS;
	tv.tv_sec = rl->secs;
	evtimer_add(rl->timer, &tv);
}

static void
relisten_read(evutil_socket_t fd, short ev, void *arg)
{
	struct relisten	*rl = arg;

	(void)fd;
	(void)ev;
	if (rl->ops->read(rl->arg) == -1)
		relisten_down(rl);
}

static void
relisten_open(evutil_socket_t unused, short ev, void *arg)
{
	struct relisten	*rl = arg;
	int		 fd;

	(void)unused;
	(void)ev;
	if ((fd = rl->ops->open(rl->arg)) < 0 ||
	    (rl->ev = event_new(rl->base, fd, EV_READ | EV_PERSIST,
	    relisten_read, rl)) == NULL || event_add(rl->ev, NULL) == -1) {
		if (fd >= 0 && rl->ev == NULL)
			rl->ops->close(rl->arg);
		relisten_down(rl);
		return;
	}
	rl->secs = 0;
	if (rl->opened++ > 0 && rl->ops->again != NULL)
		rl->ops->again(rl->arg);
}

struct relisten *
relisten_new(struct event_base *base, const struct relisten_ops *ops,
    void *arg)
{
	struct relisten	*rl;

	if ((rl = calloc(1, sizeof(*rl))) == NULL)
		return NULL;
	rl->base = base;
	rl->ops = ops;
	rl->arg = arg;
	if ((rl->timer = evtimer_new(base, relisten_open, rl)) == NULL) {
		free(rl);
		return NULL;
	}
	relisten_open(-1, 0, rl);
	return rl;
}

int
relisten_up(const struct relisten *rl)
{
	return rl != NULL && rl->ev != NULL;
}

void
relisten_free(struct relisten *rl)
{
	if (rl == NULL)
		return;
	if (rl->ev != NULL) {
		event_free(rl->ev);
		rl->ops->close(rl->arg);
	}
	event_free(rl->timer);
	free(rl);
}
