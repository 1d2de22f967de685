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
 * Wake-ups between processes of one host: a process that waits for
 * messages to change (the gateway's WAIT) binds a unix datagram socket
 * in DATA/notify; a process that changes a message (livemail-renderd)
 * sends the message's token to every socket there. Best effort: a lost
 * datagram only leaves the waiter to its next poll of the store.
 */

#ifndef LM_NOTIFY_H
#define LM_NOTIFY_H

#include <stddef.h>

#define NOTIFY_DIR	"notify"	/* inside the data folder */
#define NOTIFY_MSG_MAX	128		/* bytes of one datagram */

/* The notify folder of data folder data_dir, into buf. */
void	notify_dir(const char *data_dir, char *buf, size_t len);

/*
 * Bind a non-blocking socket "<name>-<pid>.sock" in dir (made 0700 if
 * missing), its path into path. Returns the descriptor, or -1 with the
 * reason in err (for example a path too long for a unix socket).
 */
int	notify_listen(const char *dir, const char *name, char *path,
	    size_t pathlen, char *err, size_t errlen);

/*
 * Take one pending datagram into buf (NUL-terminated, cut to len - 1).
 * Returns its length, 0 when none is pending, -1 on error.
 */
int	notify_recv(int fd, char *buf, size_t len);

/*
 * Send msg to every socket in dir without blocking; sockets nobody has
 * bound any more (their process died) are removed. Returns how many
 * were reached, or -1 with the reason in err.
 */
int	notify_post(const char *dir, const char *msg, char *err,
	    size_t errlen);

/*
 * As notify_post, but only to the sockets that processes bound with
 * notify_listen(dir, name, ...): a wake-up for one kind of daemon.
 */
int	notify_post_name(const char *dir, const char *name, const char *msg,
	    char *err, size_t errlen);

/*
 * Messages besides a message's token. NOTIFY_MT: an SMS was queued for
 * the gateway (store_mt_add()); the datagram is "mt <id>", the MT's
 * id, sent to the sockets named NOTIFY_NAME_GATEWAY. Neither word can
 * be mistaken for a capability token.
 */
#define NOTIFY_MT		"mt"
#define NOTIFY_NAME_GATEWAY	"gateway"

/* Close a socket from notify_listen() and remove its file. */
void	notify_close(int fd, const char *path);

#endif
