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
 * Characters from phones' MMS (mmsmo.c): the MMSC's MM7 DeliverReq on
 * the carrier listener's /mm7 (livemail-gateway(8), MMS PHOTOS).
 */

#ifndef LM_GATEWAY_MMSMO_H
#define LM_GATEWAY_MMSMO_H

#include <stddef.h>

struct evhttp_request;
struct gateway;

/* Is the /mm7 body buf a DeliverReq (not a DeliveryReportReq)? */
int	mmsmo_is_deliver(const void *buf, size_t len);

/*
 * Make a character from the DeliverReq req carries, for its sender,
 * and answer the MMSC with a DeliverRsp: 1000 once the character (or
 * the refusal) and its SMS reply are stored, 4004 for a request that
 * cannot be read, 3000 when the store or the pools fail now. kick
 * wakes the delivery queue for the reply (the carrier's, passed down so
 * that this file calls nothing above it).
 */
void	mmsmo_http(struct evhttp_request *req, struct gateway *gw,
	    void (*kick)(struct gateway *));

#endif
