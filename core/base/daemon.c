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

/* The start-up and signal handling shared by every daemon. */

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <event2/event.h>

#include "daemon.h"
#include "log.h"
#include "priv.h"

struct daemon_state {
	const struct daemon_ops	*ops;
	void			*arg;
	struct cmdline		 cl;
	struct conf		 conf;
	struct event_base	*base;
	int			 stopping;
};

static void __attribute__((noreturn))
daemon_usage(const struct daemon_ops *ops)
{
	fprintf(stderr, "usage: %s [-dhnv] [-D dir] [-f file] "
	    "[-u base-url]%s%s\n", ops->name, ops->usage[0] ? " " : "",
	    ops->usage);
	exit(2);
}

/* -h and --help: the usage and the common flags on stdout, exit 0. */
static void __attribute__((noreturn))
daemon_help(const struct daemon_ops *ops)
{
	printf("usage: %s [-dhnv] [-D dir] [-f file] [-u base-url]%s%s\n"
	    "  -d            stay in the foreground, log to stderr\n"
	    "  -D dir        data folder (the store)\n"
	    "  -f file       configuration file, livemail.conf(5)\n"
	    "  -h, --help    this help\n"
	    "  -n            check the configuration and exit\n"
	    "  -u base-url   the public address every link begins with\n"
	    "  -v            verbose\n"
	    "Its own flags and more: %s(8).\n", ops->name,
	    ops->usage[0] ? " " : "", ops->usage, ops->name);
	exit(0);
}

static void
daemon_signal(evutil_socket_t sig, short ev, void *arg)
{
	struct daemon_state	*ds = arg;
	struct conf		 c;
	char			 err[1024];

	(void)ev;
	if (sig == SIGHUP) {
		if (cmdline_conf(&ds->cl, &c, err, sizeof(err)) == -1 ||
		    (ds->ops->apply && ds->ops->apply(ds->arg, &c, err,
		    sizeof(err)) == -1)) {
			log_warnx("- %s reload-refused reason=\"%s\"",
			    ds->ops->name, err);
			return;
		}
		log_info("- %s reload", ds->ops->name);
		ds->conf = c;
		if (ds->ops->reload)
			ds->ops->reload(ds->arg, &ds->conf);
		return;
	}
	if (ds->stopping++) {
		log_info("- %s stop-now", ds->ops->name);
		event_base_loopbreak(ds->base);
		return;
	}
	log_info("- %s stopping signal=%d", ds->ops->name, (int)sig);
	if (ds->ops->stop)
		ds->ops->stop(ds->arg);
	else
		event_base_loopexit(ds->base, NULL);
}

void
daemon_exit(struct event_base *base)
{
	event_base_loopexit(base, NULL);
}

int
daemon_main(const struct daemon_ops *ops, void *arg, int argc, char *argv[])
{
	struct daemon_state	 ds;
	struct event		*ev_hup, *ev_term, *ev_int;
	char			 opts[64], err[1024];
	int			 ch;

	memset(&ds, 0, sizeof(ds));
	ds.ops = ops;
	ds.arg = arg;
	for (ch = 1; ch < argc && strcmp(argv[ch], "--") != 0; ch++)
		if (strcmp(argv[ch], "--help") == 0)
			daemon_help(ops);
	snprintf(opts, sizeof(opts), "%s%sh", CMDLINE_COMMON_OPTS, ops->opts);
	while ((ch = getopt(argc, argv, opts)) != -1) {
		if (ch == 'h')
			daemon_help(ops);
		if (cmdline_common(&ds.cl, ch, optarg))
			continue;
		if (ch == '?' || ops->flag == NULL ||
		    ops->flag(arg, ch, optarg) == -1)
			daemon_usage(ops);
	}
	if (optind != argc)
		daemon_usage(ops);
	log_init(ops->name, ds.cl.foreground || ds.cl.check_only,
	    ds.cl.verbose);
	if (cmdline_conf(&ds.cl, &ds.conf, err, sizeof(err)) == -1 ||
	    (ops->apply && ops->apply(arg, &ds.conf, err, sizeof(err)) == -1)) {
		fprintf(stderr, "%s: %s\n", ops->name, err);
		return 1;
	}
	if (ds.cl.check_only) {
		fprintf(stderr, "configuration OK\n");
		return 0;
	}
	if (cmdline_data_dir(&ds.conf, err, sizeof(err)) == -1) {
		fprintf(stderr, "%s: %s\n", ops->name, err);
		return 1;
	}
	signal(SIGPIPE, SIG_IGN);
	if (!ds.cl.foreground && priv_daemonize(err, sizeof(err)) == -1) {
		fprintf(stderr, "%s: %s\n", ops->name, err);
		return 1;
	}
	if ((ds.base = event_base_new()) == NULL)
		fatalx("event_base_new failed");
	if (ops->start(arg, ds.base, &ds.conf, err, sizeof(err)) == -1) {
		log_warnx("- %s start-failed reason=\"%s\"", ops->name, err);
		if (ds.cl.foreground)
			fprintf(stderr, "%s: %s\n", ops->name, err);
		return 1;
	}
	if (priv_drop(ds.conf.user, ds.conf.data_dir, err, sizeof(err)) == -1)
		fatalx("%s", err);
	ev_hup = evsignal_new(ds.base, SIGHUP, daemon_signal, &ds);
	ev_term = evsignal_new(ds.base, SIGTERM, daemon_signal, &ds);
	ev_int = evsignal_new(ds.base, SIGINT, daemon_signal, &ds);
	evsignal_add(ev_hup, NULL);
	evsignal_add(ev_term, NULL);
	evsignal_add(ev_int, NULL);
	log_info("- %s started pid=%ld", ops->name, (long)getpid());
	event_base_dispatch(ds.base);
	log_info("- %s stopped", ops->name);
	event_free(ev_hup);
	event_free(ev_term);
	event_free(ev_int);
	event_base_free(ds.base);
	return 0;
}
