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
 * The outbound queue of livemail-gateway: due deliveries and MTs claimed
 * from the store, each sent by its channel's struct deliver_ops.
 */

#ifndef LM_DELIVER_H
#define LM_DELIVER_H

#include "deliver_out.h"

/* Empty queues; the caller fills in the rest of struct deliver. */
void	deliver_init(struct deliver *);

/* Look for due work now (or after the scan that runs). */
void	deliver_scan(struct deliver *);

/* The SMSC's answer to one part that deliver's send gave it (cookie). */
void	deliver_sent(struct deliver *, void *cookie,
	    const struct smsc_sent *);

/* Drop everything: the rows stay "sending" until their leases end. */
void	deliver_cancel_all(struct deliver *);

/* Cut the HTTP and SMTP attempts; SMS in flight still report. */
void	deliver_cancel_io(struct deliver *);

#endif
