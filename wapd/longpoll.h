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
 * The progress page's long poll (longpoll.c): GET /p/TOKEN/wait answers
 * in JSON once the message leaves the state and progress the page saw
 * (told by renderd's datagram, or the store polled), or at a timeout.
 */

#ifndef LM_WAPD_LONGPOLL_H
#define LM_WAPD_LONGPOLL_H

#include <time.h>

#include "http.h"
#include "route.h"

/* Their routes, ended by a NULL handler. */
extern const struct route	longpoll_routes[];

struct longpoll	*longpoll_new(struct wapd *);
void		 longpoll_tick(struct longpoll *, time_t now);
/*
 * Take in the notifications already come (PostgreSQL), without waiting:
 * a page about to trust the generation sees a change committed before
 * its request even if the event loop has not read it yet.
 */
void		 longpoll_drain(struct longpoll *);
/* Answer every waiter now (SIGTERM). */
void		 longpoll_stop(struct longpoll *);
void		 longpoll_free(struct longpoll *);

#endif
