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
 * A wake-up source that can be lost and made again, such as
 * PostgreSQL's LISTEN (store_listen()): its descriptor under the event
 * loop, made again after a loss with a back-off of 1 s doubling to
 * 32 s. No I/O of its own: the owner's ops open, read and close it.
 */

#ifndef LM_RELISTEN_H
#define LM_RELISTEN_H

struct event_base;

/*
 * open returns the descriptor to wait on, or -1 (tried again later);
 * read consumes what came and returns -1 when the source is lost;
 * close lets go of it; again runs after each successful open but the
 * first, since wake-ups may have been missed meanwhile.
 */
struct relisten_ops {
	int	(*open)(void *arg);
	int	(*read)(void *arg);
	void	(*close)(void *arg);
	void	(*again)(void *arg);
};

struct relisten;

/* Open the source and wait on it; NULL when out of memory. */
struct relisten	*relisten_new(struct event_base *, const struct relisten_ops *,
		    void *arg);
/* Whether the source is open now. */
int		 relisten_up(const struct relisten *);
void		 relisten_free(struct relisten *);

#endif
