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
 * livemail-wapd's state and its requests (server.c): everything the
 * daemon (wapd.c) starts, and the HTTP callback that answers from the
 * routes of every handler file. Tests drive the same functions.
 */

#ifndef LM_WAPD_SERVER_H
#define LM_WAPD_SERVER_H

#include <stddef.h>
#include <time.h>

#include <event2/event.h>

#include "conf.h"
#include "http.h"

/*
 * Open w's store, views, caches, worker pools, scripts and drafts for
 * configuration c on base (the stylesheets from $LIVEMAIL_WML_DIR, else
 * the installed ones), and its evhttp, not yet listening; -1 with err.
 */
int	server_open(struct wapd *w, struct event_base *base,
	    const struct conf *c, char *err, size_t errlen);
/* SIGHUP: the new configuration, stylesheets and scripts. */
void	server_reload(struct wapd *, const struct conf *);
/* Each second: long polls, expired drafts, rate limits, sessions. */
void	server_tick(struct wapd *, time_t now);
/* Requests, actions and photos still in flight (drain on SIGTERM). */
size_t	server_pending(struct wapd *);
/* Free what server_open() made. */
void	server_close(struct wapd *);

#endif
