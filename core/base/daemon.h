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
 * What every daemon does the same way: parse the common flags and its
 * own, build the configuration (-n: check and exit), log, detach, drop
 * root after binding, and run an event loop that reloads on SIGHUP and
 * stops cleanly on SIGTERM or SIGINT.
 */

#ifndef LM_DAEMON_H
#define LM_DAEMON_H

#include <event2/event.h>

#include "cmdline.h"
#include "conf.h"

struct daemon_ops {
	const char	*name;		/* program name, for logs and usage */
	const char	*opts;		/* getopt letters of its own flags */
	const char	*usage;		/* its own flags, for the usage line */
	/* Take one of its own flags; -1 if the argument is bad. */
	int		(*flag)(void *, int ch, const char *arg);
	/* Apply its flags over the configuration; -1 with err. */
	int		(*apply)(void *, struct conf *, char *err, size_t);
	/* Bind and set up (before dropping root); -1 with err. */
	int		(*start)(void *, struct event_base *, struct conf *,
			    char *err, size_t);
	/* SIGHUP: the new configuration has been checked. */
	void		(*reload)(void *, const struct conf *);
	/* SIGTERM: stop accepting, finish in-flight work, then the loop
	   ends when no events remain or daemon_exit() is called. */
	void		(*stop)(void *);
};

/* Run the daemon; returns the exit status for main(). */
int	daemon_main(const struct daemon_ops *, void *arg, int argc,
	    char *argv[]);

/* Leave the event loop (after a stop). */
void	daemon_exit(struct event_base *);

#endif
