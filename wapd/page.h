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
 * The pages of livemail-wapd (page.c) as documents of the views: no
 * HTTP, so the daemon and the golden tests call the same functions.
 */

#ifndef LM_WAPD_PAGE_H
#define LM_WAPD_PAGE_H

#include <stddef.h>
#include <stdint.h>

#include "mask.h"
#include "negotiate.h"
#include "store.h"
#include "view.h"

/* Items per list page; WML decks hold fewer when 1400 bytes demand. */
#define PAGE_LIST_WML		8
#define PAGE_LIST_XHTML		10
#define PAGE_LIST_HTML		20
#define PAGE_REFRESH		3	/* seconds between looks */

/* What a page is built for: the viewer, the markup, the links. */
struct page_ctx {
	struct store		*store;
	struct view		*view;
	const char		*base;		/* base-url, no final / */
	enum negotiate_markup	 markup;
	const struct store_user	*user;		/* NULL: signed out */
	const char		*session;	/* put in links, or NULL */
	const char		*csrf;		/* form token or NULL */
	const char		*short_code;	/* MMS photos; NULL: none */
};

struct page_out {
	int	 status;
	char	*body;			/* malloc'd */
	size_t	 len;
};

/*
 * The pages (wml/README): each builds its document from the store and
 * transforms it; 0 with out filled (a missing or foreign object gives a
 * 404 notice page), -1 on an internal error with the reason in err.
 */
int	page_home(const struct page_ctx *, struct page_out *, char *err,
	    size_t errlen);
/* which is "signin" or "signup"; prefill and notice may be NULL. */
int	page_sign(const struct page_ctx *, const char *which,
	    const char *msisdn, const char *email, const char *notice,
	    int status, struct page_out *, char *err, size_t errlen);
int	page_verify(const struct page_ctx *, const char *msisdn,
	    const char *notice, int status, struct page_out *, char *err,
	    size_t errlen);
/*
 * As page_verify, for the sign-up that asked for the code with nonce
 * (its page's form carries it back: a code proves the phone only
 * together with the page that asked for it).
 */
int	page_verify_for(const struct page_ctx *, const char *msisdn,
	    const char *nonce, const char *notice, int status,
	    struct page_out *, char *err, size_t errlen);
/*
 * The form an e-mail link opens (GET /confirm?t=): the link's token and
 * a password field; only its POST proves the address.
 */
int	page_confirm(const struct page_ctx *, const char *token,
	    const char *notice, int status, struct page_out *, char *err,
	    size_t errlen);
int	page_characters(const struct page_ctx *, int offset,
	    struct page_out *, char *err, size_t errlen);
int	page_compose(const struct page_ctx *, int64_t character,
	    const char *to, const char *text, const char *voice,
	    const char *notice, int status, struct page_out *, char *err,
	    size_t errlen);
int	page_progress(const struct page_ctx *, const char *token,
	    struct page_out *, char *err, size_t errlen);
/*
 * The compose page again with a preview's character, recipient, text and
 * voice (its Edit); 404 for none, another's or one sent already.
 */
int	page_edit(const struct page_ctx *, const char *token,
	    struct page_out *, char *err, size_t errlen);
/* offset: byte offset of the text shown (WML shows it in parts). */
int	page_message(const struct page_ctx *, const char *token, int offset,
	    struct page_out *, char *err, size_t errlen);
int	page_box(const struct page_ctx *, int outbox, int offset,
	    struct page_out *, char *err, size_t errlen);
int	page_notice(const struct page_ctx *, int status, const char *text,
	    struct page_out *, char *err, size_t errlen);
void	page_out_free(struct page_out *);

/*
 * Character creation: the upload form, prefilled after an error
 * (max_upload: the size a photo may have, for the form's text), and
 * the mask editor over an uploaded photo, with points m and the text
 * of the mask field (the user's own after an error; NULL: m's). HTML
 * drags the points (editor.js), XHTML-MP nudges them with links over
 * an image of the mask; WML 1.x, which cannot upload, is told to send
 * the photo by MMS to the short code, or to use the web.
 */
struct page_draft {
	const char	*token;		/* capability of the draft */
	const char	*name;
	int		 public;
	int		 w, h;		/* the photo as displayed */
	int		 detected;	/* m is mask_detect()'s, not default */
	/* XHTML-MP (the phone editor): the image of the mask, vw x vh. */
	int		 vw, vh;
	unsigned	 seq;		/* changes with every nudge */
	int		 sel;		/* the point picked, or -1 */
	int		 small, large;	/* the nudges, photo pixels */
};

int	page_create(const struct page_ctx *, const char *name, int public,
	    const char *voice, long max_upload, const char *notice, int status,
	    struct page_out *, char *err, size_t errlen);
int	page_mask(const struct page_ctx *, const struct page_draft *,
	    const struct mask *m, const char *text, const char *notice,
	    int status, struct page_out *, char *err, size_t errlen);

/* The user's label on pages: the number, else the e-mail address. */
const char	*page_user_label(const struct store_user *);
/* 1 if s is a capability or session token (core/base/rand.h alphabet). */
int		 page_token_ok(const char *s);

#endif
