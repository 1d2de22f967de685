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

#include <stdint.h>
#include <time.h>

#include "http.h"
#include "mask.h"
#include "route.h"
#include "store.h"

/* The phone's view of a draft's photo, in pixels at most. */
#define CREATE_VIEW_W	176
#define CREATE_VIEW_H	208

enum create_draft_state {
	CREATE_DRAFT_FREE = 0,
	CREATE_DRAFT_DECODING,		/* upload job in the photo pool */
	CREATE_DRAFT_READY,		/* waiting for its mask */
	CREATE_DRAFT_BUILDING		/* build job in the photo pool */
};

struct create_draft {
	enum create_draft_state	 state;
	char			 token[STORE_TOKEN_MAX];
	int64_t			 user;
	time_t			 created;
	int			 w, h, detected, public;
	int			 jpeg;		/* the file's format */
	int			 vw, vh;	/* its phone view */
	int			 crop[4];	/* the view's region: x y w h */
	unsigned		 seq;		/* nudges so far */
	char			 name[STORE_NAME_MAX];
	char			 voice[STORE_NAME_MAX];	/* "": default-voice */
	struct mask		 mask;		/* the points (nudged) */
};

/* Their routes, ended by a NULL handler. */
extern const struct route	create_routes[];

/* The drafts waiting for their mask; NULL when out of memory. */
struct create_drafts	*create_drafts_new(void);
void			 create_drafts_free(struct create_drafts *);
/* Drop drafts older than CREATE_DRAFT_TTL (all with now 0). */
void	create_expire(struct wapd *, time_t now);
/* At start: remove draft files left over by a wapd that died. */
void	create_clean_tmp(const char *tmp_dir);

/*
 * For the phone editor (phonecreate.c): the viewer's own draft token,
 * ready for its mask (its slot in *slot), else NULL after a 404 or 409
 * reply; the mask page over it (reply_* frees wr); the path of its
 * view (the face's region crop of the photo as CREATE_VIEW_W x
 * CREATE_VIEW_H RGB rows at most, vw x vh); the small and large nudges
 * in photo pixels.
 */
struct create_draft	*create_draft_get(struct wreq *, const char *token,
			    int *slot);
void	create_show(struct wreq *, int slot, const char *notice, int status);
void	create_view_path(const struct wapd *, const char *token, char *buf,
	    size_t len);
void	create_steps(const struct create_draft *, int *small, int *large);
/*
 * A new draft of the viewer's from len bytes of a photo (copied), as an
 * upload, speaking with voice ("": default-voice): decoded in the photo pool, then a redirect to its editor.
 */
void	create_from_photo(struct wreq *, const char *name, int public,
	    const char *voice, const uint8_t *data, size_t len);

#endif
