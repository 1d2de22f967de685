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
 * The web's character creation (create.c): the photo upload, the mask
 * editor over its draft and the draft's pixels, decoded and adapted in
 * the photo pool, never in the loop.
 */

#ifndef LM_WAPD_CREATE_H
#define LM_WAPD_CREATE_H

#include <time.h>

#include "http.h"
#include "route.h"

/* Their routes, ended by a NULL handler. */
extern const struct route	create_routes[];

/* The drafts waiting for their mask; NULL when out of memory. */
struct create_drafts	*create_drafts_new(void);
void			 create_drafts_free(struct create_drafts *);
/* Drop drafts older than CREATE_DRAFT_TTL (all with now 0). */
void	create_expire(struct wapd *, time_t now);
/* At start: remove draft files left over by a wapd that died. */
void	create_clean_tmp(const char *tmp_dir);

#endif
