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
 * livemail-wapd(8), the WAP, XHTML-MP and web front end: the daemon's
 * flags, listening socket, one-second tick and drain on SIGTERM. What
 * it answers is in server.c and the handler files' route tables.
 */

#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <event2/event.h>
#include <event2/http.h>
#include <event2/thread.h>

#include "conf.h"
#include "daemon.h"
#include "err.h"
#include "http.h"
#include "log.h"
#include "longpoll.h"
#include "mask_landmark.h"
#include "pcache.h"
#include "server.h"
#include "workers.h"

#define WAPD_DRAIN_MAX		10	/* seconds to drain on TERM */

static void
wapd_finish(struct wapd *w)
{
	size_t		entries, bytes;
	uint64_t	hits, misses;

	pcache_stats(w->cache, &entries, &bytes, &hits, &misses);
	log_info("- wapd stopped requests=%" PRIu64 " cache-hits=%" PRIu64
	    " cache-misses=%" PRIu64, w->next_id, hits, misses);
	event_free(w->tick);
	w->tick = NULL;
	server_close(w);
	daemon_exit(w->base);
}

static void
wapd_tick(evutil_socket_t fd, short ev, void *arg)
{
	struct wapd	*w = arg;
	time_t		 now = time(NULL);

	(void)fd;
	(void)ev;
	if (w->stopping) {
		if (server_pending(w) == 0 || now - w->stop_at >=
		    WAPD_DRAIN_MAX)
			wapd_finish(w);
		return;
	}
	server_tick(w, now);
}

static int
wapd_flag(void *arg, int ch, const char *optarg)
{
	struct wapd	*w = arg;

	if (ch != 'l')
		return -1;
	w->listen = optarg;
	return 0;
}

static int
wapd_apply(void *arg, struct conf *c, char *err, size_t errlen)
{
	struct wapd	*w = arg;
	char		 why[512];

	if (w->listen != NULL && conf_set_key(c, "wapd", "listen", w->listen,
	    why, sizeof(why)) == -1)
		return err_set(err, errlen, "-l %s: %s", w->listen, why);
	return 0;
}

static int
wapd_start(void *arg, struct event_base *base, struct conf *c, char *err,
    size_t errlen)
{
	struct wapd	*w = arg;
	struct timeval	 one = { 1, 0 };

	if (server_open(w, base, c, err, errlen) == -1)
		return -1;
	if ((w->sock = evhttp_bind_socket_with_handle(w->http,
	    c->wapd.listen.host, (ev_uint16_t)c->wapd.listen.port)) == NULL)
		return err_set(err, errlen, "cannot listen on %s:%d",
		    c->wapd.listen.host, c->wapd.listen.port);
	if ((w->tick = event_new(base, -1, EV_PERSIST, wapd_tick, w)) ==
	    NULL || event_add(w->tick, &one) == -1)
		return err_set(err, errlen, "cannot start the timer");
	/* The landmark model (~95 MB) now, not on the first photo. */
	if (mask_landmark_preload("wapd") == -1)
		log_warnx("- wapd landmark-preload-off reason=\"no thread\"");
	log_info("- wapd listening addr=%s:%d base-url=%s wml=%s",
	    c->wapd.listen.host, c->wapd.listen.port, c->base_url, w->wml_dir);
	return 0;
}

static void
wapd_reload(void *arg, const struct conf *c)
{
	server_reload(arg, c);
}

static void
wapd_stop(void *arg)
{
	struct wapd	*w = arg;

	/* Accept nothing new; finish what is in flight (wapd_tick). */
	w->stopping = 1;
	w->stop_at = time(NULL);
	if (w->sock != NULL) {
		evhttp_del_accept_socket(w->http, w->sock);
		w->sock = NULL;
	}
	/* Long polls answer at once: their clients poll somewhere else. */
	longpoll_stop(w->longpoll);
	log_info("- wapd draining inflight=%u actions=%zu photos=%zu",
	    w->inflight, workers_pending(w->workers),
	    workers_pending(w->photo));
	if (server_pending(w) == 0)
		wapd_finish(w);
}

int
main(int argc, char *argv[])
{
	static const struct daemon_ops ops = {
		.name = "livemail-wapd",
		.opts = "l:",
		.usage = "[-l address:port]",
		.flag = wapd_flag,
		.apply = wapd_apply,
		.start = wapd_start,
		.reload = wapd_reload,
		.stop = wapd_stop,
	};
	static struct wapd	w;

	/* Worker threads call event_active(): a locking event base. */
	if (evthread_use_pthreads() == -1) {
		fprintf(stderr, "livemail-wapd: evthread_use_pthreads "
		    "failed\n");
		return 1;
	}
	memset(&w, 0, sizeof(w));
	return daemon_main(&ops, &w, argc, argv);
}
