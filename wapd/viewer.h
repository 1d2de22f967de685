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
 * The viewer of a livemail-wapd request (viewer.c): who is signed in,
 * by which session, and the tokens their forms carry.
 */

#ifndef LM_WAPD_VIEWER_H
#define LM_WAPD_VIEWER_H

#include <stddef.h>
#include <stdint.h>

#include "http.h"
#include "store.h"

/* The msisdn-header's value from a peer in msisdn-header-allow, or NULL. */
const char	*viewer_msisdn_header(struct wreq *);
/* Find wr's viewer: trusted header, session cookie, or URL session. */
void	viewer_identify(struct wreq *);
/* A new session for user, of kind "web" or "wap"; -1 on failure. */
int	viewer_session_new(struct store *, int64_t user, const char *kind,
	    struct store_session *);
/* An anonymous web form needs its token cookie (login CSRF). */
void	viewer_form_token(struct wreq *);
/* A phone number as typed or sent: E.164, the "+" optional; -1. */
int	viewer_msisdn(const char *in, char *out, size_t len);

#endif
