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
 * The pages of livemail-wapd(8) as XML documents built from the store
 * (their vocabulary is in wml/README), transformed by core/web/view. No
 * HTTP here: the daemon and the golden tests call the same functions.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "conf.h"
#include "err.h"
#include "mask.h"
#include "negotiate.h"
#include "page.h"
#include "rand.h"
#include "store.h"
#include "view.h"
#include "voice_menu.h"

#define PAGE_EXCERPT	24	/* code points of a text in a list */
#define PAGE_TEXT_WML	600	/* text bytes a WML deck tries */
#define PAGE_DELIVERIES	4	/* of a message, shown to its sender */

static const char *page_states[] = {
	[STORE_MSG_QUEUED] = "queued",
	[STORE_MSG_RENDERING] = "rendering",
	[STORE_MSG_READY] = "ready",
	[STORE_MSG_FAILED] = "failed",
};

/* Media a message page may show, in the order they are offered. */
static const char *page_media_kinds[] = {
	"gif", "wbmp", "png", "3gp", "mp4", "wav", "fap"
};

const char *
page_user_label(const struct store_user *u)
{
	return u->msisdn[0] != '\0' ? u->msisdn : u->email;
}

int
page_token_ok(const char *s)
{
	return s != NULL && strlen(s) == RAND_TOKEN_LEN &&
	    strspn(s, "abcdefghijklmnopqrstuvwxyz234567") ==
	    RAND_TOKEN_LEN;
}

void
page_out_free(struct page_out *out)
{
	free(out->body);
	out->body = NULL;
	out->len = 0;
}

static int
page_list_max(enum negotiate_markup m)
{
	switch (m) {
	case NEGOTIATE_WML:
		return PAGE_LIST_WML;
	case NEGOTIATE_XHTMLMP:
		return PAGE_LIST_XHTML;
	case NEGOTIATE_HTML:
	default:
		return PAGE_LIST_HTML;
	}
}

/* A new document name for c; -1 (d freed) with err when out of memory. */
static int
page_start(const struct page_ctx *c, const char *name, struct view_doc *d,
    char *err, size_t errlen)
{
	if (view_doc_init(d, name, c->markup) == -1) {
		view_doc_free(d);
		return err_set(err, errlen, "out of memory");
	}
	view_attr(d, d->root, "base", c->base);
	if (c->session != NULL && *c->session != '\0')
		view_attr(d, d->root, "session", c->session);
	if (c->csrf != NULL && *c->csrf != '\0')
		view_attr(d, d->root, "csrf", c->csrf);
	if (c->user != NULL)
		view_attr(d, d->root, "user", page_user_label(c->user));
	if (d->failed) {
		view_doc_free(d);
		return err_set(err, errlen, "out of memory");
	}
	return 0;
}

static void
page_notice_node(struct view_doc *d, const char *notice)
{
	if (notice != NULL && *notice != '\0')
		view_text(d, view_node(d, NULL, "notice"), notice,
		    strlen(notice));
}

/*
 * A page whose form needs a user: document name and its form node,
 * with notice (anon's when signed out); NULL with err.
 */
static xmlNodePtr
page_form(const struct page_ctx *c, const char *name, const char *anon,
    const char *notice, struct view_doc *d, char *err, size_t errlen)
{
	if (page_start(c, name, d, err, errlen) == -1)
		return NULL;
	page_notice_node(d, c->user == NULL ? anon : notice);
	return view_node(d, NULL, name);
}

/* Transform d into out and free it; -1 with err on failure. */
static int
page_finish(const struct page_ctx *c, struct view_doc *d, int status,
    struct page_out *out, char *err, size_t errlen)
{
	int	rv;

	memset(out, 0, sizeof(*out));
	if (d->failed) {
		snprintf(err, errlen, "out of memory building the page");
		view_doc_free(d);
		return -1;
	}
	rv = view_render(c->view, c->markup, d, &out->body, &out->len, err,
	    errlen);
	view_doc_free(d);
	out->status = status;
	return rv;
}

/* Does a rendered page fit the markup's limits? */
static int
page_fits(const struct page_ctx *c, const struct page_out *out)
{
	if (c->markup != NEGOTIATE_WML)
		return 1;
	return view_wml_size(out->body, out->len) <= VIEW_WML_DECK_MAX;
}

/* Percent-encode s for a query string (RFC 3986 unreserved pass). */
static void
page_qencode(const char *s, char *buf, size_t len)
{
	static const char	 hex[] = "0123456789ABCDEF";
	size_t			 o = 0;
	unsigned char		 ch;

	for (; *s != '\0' && o + 4 < len; s++) {
		ch = (unsigned char)*s;
		if ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ||
		    (ch >= '0' && ch <= '9') || strchr("-._~", ch) != NULL)
			buf[o++] = (char)ch;
		else {
			buf[o++] = '%';
			buf[o++] = hex[ch >> 4];
			buf[o++] = hex[ch & 15];
		}
	}
	buf[o] = '\0';
}

int
page_notice(const struct page_ctx *c, int status, const char *text,
    struct page_out *out, char *err, size_t errlen)
{
	struct view_doc	d;

	if (page_start(c, "notice", &d, err, errlen) == -1)
		return -1;
	view_attr_int(&d, d.root, "status", status);
	page_notice_node(&d, text);
	return page_finish(c, &d, status, out, err, errlen);
}

int
page_home(const struct page_ctx *c, struct page_out *out, char *err,
    size_t errlen)
{
	struct view_doc	d;

	if (page_start(c, "home", &d, err, errlen) == -1)
		return -1;
	return page_finish(c, &d, 200, out, err, errlen);
}

int
page_sign(const struct page_ctx *c, const char *which, const char *msisdn,
    const char *email, const char *notice, int status, struct page_out *out,
    char *err, size_t errlen)
{
	struct view_doc	d;
	xmlNodePtr	n;

	if (strcmp(which, "signin") != 0 && strcmp(which, "signup") != 0)
		return err_set(err, errlen, "no page %s", which);
	if (page_start(c, which, &d, err, errlen) == -1)
		return -1;
	page_notice_node(&d, notice);
	n = view_node(&d, NULL, which);
	view_attr(&d, n, "msisdn", msisdn ? msisdn : "");
	view_attr(&d, n, "email", email ? email : "");
	return page_finish(c, &d, status, out, err, errlen);
}

int
page_verify(const struct page_ctx *c, const char *msisdn, const char *notice,
    int status, struct page_out *out, char *err, size_t errlen)
{
	return page_verify_for(c, msisdn, NULL, notice, status, out, err,
	    errlen);
}

int
page_verify_for(const struct page_ctx *c, const char *msisdn,
    const char *nonce, const char *notice, int status, struct page_out *out,
    char *err, size_t errlen)
{
	struct view_doc	d;
	xmlNodePtr	n;
	char		q[3 * STORE_MSISDN_MAX + STORE_TOKEN_MAX + 4];
	size_t		len;

	if (page_start(c, "verify", &d, err, errlen) == -1)
		return -1;
	page_notice_node(&d, notice);
	n = view_node(&d, NULL, "verify");
	view_attr(&d, n, "msisdn", msisdn);
	page_qencode(msisdn, q, sizeof(q));
	/* The nonce is a token (base32): safe in a query as it is. */
	len = strlen(q);
	if (nonce != NULL && nonce[0] != '\0' && page_token_ok(nonce))
		snprintf(q + len, sizeof(q) - len, "&p=%s", nonce);
	view_attr(&d, n, "q", q);
	return page_finish(c, &d, status, out, err, errlen);
}

int
page_confirm(const struct page_ctx *c, const char *token, const char *notice,
    int status, struct page_out *out, char *err, size_t errlen)
{
	struct view_doc	d;
	xmlNodePtr	n;

	if (page_start(c, "confirm", &d, err, errlen) == -1)
		return -1;
	page_notice_node(&d, notice);
	n = view_node(&d, NULL, "confirm");
	view_attr(&d, n, "t", token != NULL && page_token_ok(token) ? token :
	    "");
	return page_finish(c, &d, status, out, err, errlen);
}

/* The preview kind a character has for this markup, or NULL. */
static const char *
page_thumb(const struct page_ctx *c, int64_t character)
{
	struct store_media	md;

	if (c->markup == NEGOTIATE_WML)
		return store_media_stat(c->store, 0, character, "preview-wbmp",
		    &md) == 0 ? "wbmp" : NULL;
	return store_media_stat(c->store, 0, character, "preview",
	    &md) == 0 ? "gif" : NULL;
}

static void
page_character_node(const struct page_ctx *c, struct view_doc *d,
    xmlNodePtr parent, const struct store_character *ch, const char *thumb)
{
	xmlNodePtr	n = view_node(d, parent, "character");

	view_attr_int(d, n, "id", ch->id);
	view_attr(d, n, "name", ch->name);
	view_attr_int(d, n, "public", ch->public ? 1 : 0);
	view_attr_int(d, n, "own", c->user != NULL &&
	    ch->owner == c->user->id ? 1 : 0);
	if (thumb != NULL)
		view_attr(d, n, "thumb", thumb);
}

/* Pagination attributes of a list that shows shown of got items. */
static void
page_pager(const struct page_ctx *c, struct view_doc *d, xmlNodePtr list,
    int offset, int shown, int more)
{
	int	prev;

	view_attr_int(d, list, "offset", offset);
	if (more)
		view_attr_int(d, list, "next", offset + shown);
	if (offset > 0) {
		/* A deck's length varies, so WML goes back to the start. */
		prev = c->markup == NEGOTIATE_WML ? 0 :
		    offset - page_list_max(c->markup);
		view_attr_int(d, list, "prev", prev < 0 ? 0 : prev);
	}
}

/* The rows of a store list, kept up to max (then the list stops). */
struct page_rows {
	void	*v;
	size_t	 size;
	int	 n, max;
};

static int
page_rows_add(struct page_rows *r, const void *row)
{
	if (r->n >= r->max)
		return 1;
	memcpy((char *)r->v + (size_t)r->n++ * r->size, row, r->size);
	return 0;
}

static int
page_chars_cb(void *arg, const struct store_character *ch)
{
	return page_rows_add(arg, ch);
}

int
page_characters(const struct page_ctx *c, int offset, struct page_out *out,
    char *err, size_t errlen)
{
	struct page_rows	 pc;
	struct store_character	*v;
	struct view_doc		 d;
	const char		*thumbs[PAGE_LIST_HTML + 1];
	xmlNodePtr		 list;
	int			 limit = page_list_max(c->markup), shown, i;

	if (offset < 0)
		offset = 0;
	if ((v = calloc((size_t)limit + 1, sizeof(*v))) == NULL)
		return err_set(err, errlen, "out of memory");
	pc = (struct page_rows){ v, sizeof(*v), 0, limit + 1 };
	if (store_character_list(c->store, c->user ? c->user->id : 0, offset,
	    limit + 1, page_chars_cb, &pc) == -1) {
		snprintf(err, errlen, "%s", store_errmsg(c->store));
		free(v);
		return -1;
	}
	for (i = 0; i < pc.n; i++)
		thumbs[i] = page_thumb(c, v[i].id);
	memset(out, 0, sizeof(*out));
	for (shown = pc.n < limit ? pc.n : limit; ; shown--) {
		page_out_free(out);
		if (page_start(c, "characters", &d, err, errlen) == -1) {
			free(v);
			return -1;
		}
		view_attr(&d, d.root, "path", "c");
		list = view_node(&d, NULL, "list");
		page_pager(c, &d, list, offset, shown, pc.n > shown);
		for (i = 0; i < shown; i++)
			page_character_node(c, &d, list, &v[i], thumbs[i]);
		if (page_finish(c, &d, 200, out, err, errlen) == -1) {
			free(v);
			return -1;
		}
		if (shown <= 1 || page_fits(c, out))
			break;
	}
	free(v);
	return 0;
}

/* A character the viewer may use: public or their own. */
static int
page_visible(const struct page_ctx *c, int64_t id,
    struct store_character *ch)
{
	if (id <= 0 || store_character_get(c->store, id, ch) != 0)
		return 0;
	return ch->public || (c->user != NULL && ch->owner == c->user->id);
}

/* The compose pages' voices (core/talk/voice_menu.h) under n. */
static void
page_voices(struct view_doc *d, xmlNodePtr n)
{
	xmlNodePtr	v;
	size_t		i;

	for (i = 0; i < voice_menu_len; i++) {
		v = view_node(d, n, "voice");
		view_attr(d, v, "id", voice_menu[i].id);
		view_attr(d, v, "label", voice_menu[i].label);
	}
}

int
page_compose(const struct page_ctx *c, int64_t character, const char *to,
    const char *text, const char *voice, const char *notice, int status,
    struct page_out *out, char *err, size_t errlen)
{
	struct store_character	ch;
	struct view_doc		d;
	xmlNodePtr		n;

	if (character != 0 && !page_visible(c, character, &ch))
		return page_notice(c, 404, "No such character.", out, err,
		    errlen);
	if ((n = page_form(c, "compose", "Sign in to send a message.", notice,
	    &d, err, errlen)) == NULL)
		return -1;
	view_attr(&d, n, "to", to ? to : "");
	view_attr(&d, n, "text", text ? text : "");
	/* The voices to choose from; "" is the character's. */
	view_attr(&d, n, "voice", voice ? voice : "");
	page_voices(&d, n);
	if (character != 0 && c->user != NULL)
		page_character_node(c, &d, n, &ch, page_thumb(c, ch.id));
	return page_finish(c, &d, status, out, err, errlen);
}

static void
page_message_attrs(struct view_doc *d, xmlNodePtr n,
    const struct store_message *m)
{
	view_attr(d, n, "token", m->token);
	view_attr(d, n, "state", (unsigned)m->state < 4 ?
	    page_states[m->state] : "failed");
	view_attr_int(d, n, "progress", m->progress);
	view_attr(d, n, "reason", m->reason);
}

/* A message's deliveries (channel, state, reason) for its sender. */
static int
page_dlvs_cb(void *arg, const struct store_delivery *dl)
{
	return page_rows_add(arg, dl);
}

/* Up to PAGE_DELIVERIES of message into v; their number, or -1. */
static int
page_dlvs_get(const struct page_ctx *c, int64_t message,
    struct store_delivery *v)
{
	struct page_rows	pd = { v, sizeof(*v), 0, PAGE_DELIVERIES };

	if (store_delivery_list(c->store, message, page_dlvs_cb, &pd) == -1)
		return -1;
	return pd.n;
}

static void
page_dlvs_nodes(struct view_doc *d, xmlNodePtr parent,
    const struct store_delivery *v, int n, int address)
{
	xmlNodePtr	dn;
	int		i;

	for (i = 0; i < n; i++) {
		dn = view_node(d, parent, "delivery");
		view_attr(d, dn, "channel", v[i].channel);
		if (address)
			view_attr(d, dn, "address", v[i].address);
		/* "pending" is the store's older word for waiting. */
		view_attr(d, dn, "state", strcmp(v[i].state, "pending") == 0 ?
		    "waiting" : v[i].state);
		view_attr(d, dn, "reason", v[i].reason);
		view_attr_int(d, dn, "attempts", v[i].attempts);
	}
}

static void
page_character_name(const struct page_ctx *c, int64_t id, char *buf,
    size_t len)
{
	struct store_character	ch;

	if (id != 0 && store_character_get(c->store, id, &ch) == 0)
		snprintf(buf, len, "%s", ch.name);
	else
		snprintf(buf, len, "LiveMail");
}

/*
 * The message of token into *m (malloc'd): 1, or the return value of a
 * page_* function, having built the 404 notice when there is none.
 */
static int
page_message_get(const struct page_ctx *c, const char *token,
    struct store_message **m, struct page_out *out, char *err,
    size_t errlen)
{
	if ((*m = malloc(sizeof(**m))) == NULL)
		return err_set(err, errlen, "out of memory");
	/* A preview is its signed-in sender's only. */
	if (!page_token_ok(token) || store_message_get(c->store, token,
	    *m) != 0 || ((*m)->preview && (c->user == NULL ||
	    (*m)->sender != c->user->id))) {
		free(*m);
		*m = NULL;
		return page_notice(c, 404, "No such message.", out, err,
		    errlen);
	}
	return 1;
}

int
page_progress(const struct page_ctx *c, const char *token,
    struct page_out *out, char *err, size_t errlen)
{
	struct store_message	*m;
	struct view_doc		 d;
	xmlNodePtr		 n;
	int			 rv;

	if ((rv = page_message_get(c, token, &m, out, err, errlen)) != 1)
		return rv;
	if (page_start(c, "progress", &d, err, errlen) == -1) {
		free(m);
		return -1;
	}
	n = view_node(&d, NULL, "message");
	page_message_attrs(&d, n, m);
	if (m->state == STORE_MSG_QUEUED || m->state == STORE_MSG_RENDERING)
		view_attr_int(&d, n, "refresh", PAGE_REFRESH);
	free(m);
	rv = page_finish(c, &d, 200, out, err, errlen);
	return rv;
}

int
page_edit(const struct page_ctx *c, const char *token,
    struct page_out *out, char *err, size_t errlen)
{
	struct store_message	*m;
	int			 rv;

	if ((rv = page_message_get(c, token, &m, out, err, errlen)) != 1)
		return rv;
	if (!m->preview)
		rv = page_notice(c, 404, "This message has gone already.", out,
		    err, errlen);
	else
		rv = page_compose(c, m->character, m->recipient, m->text,
		    voice_menu_find(m->voice) != NULL ? m->voice : "", NULL,
		    200, out, err, errlen);
	free(m);
	return rv;
}

/* The byte length of at most max bytes of s that ends on a character. */
static size_t
page_utf8_cut(const char *s, size_t len, size_t max)
{
	if (len <= max)
		return len;
	while (max > 0 && ((unsigned char)s[max] & 0xc0) == 0x80)
		max--;
	return max;
}

/* What a message's 3D player needs, where the message has it. */
struct page_3d {
	char	model[STORE_TOKEN_MAX];		/* the glb's hash, or "" */
	int	fba, ogg, m4a;
};

static void
page_3d_get(const struct page_ctx *c, const struct store_message *m,
    struct page_3d *p)
{
	struct store_media	md;

	memset(p, 0, sizeof(*p));
	if (store_media_stat(c->store, 0, m->character, "glb", &md) == 0)
		snprintf(p->model, sizeof(p->model), "%s", md.etag);
	p->fba = store_media_stat(c->store, m->id, 0, "fba", &md) == 0;
	p->ogg = store_media_stat(c->store, m->id, 0, "ogg", &md) == 0;
	p->m4a = store_media_stat(c->store, m->id, 0, "m4a", &md) == 0;
}

/*
 * The 3D message (livemail-wapd(8)): the character's model at its
 * hash, the FAP stream and the speech, each with its MIME type.
 */
static void
page_3d_nodes(struct view_doc *d, xmlNodePtr n, const struct store_message *m,
    const struct page_3d *p)
{
	xmlNodePtr	e;
	char		href[STORE_TOKEN_MAX + 16];

	if (p->model[0] != '\0') {
		e = view_node(d, n, "model");
		snprintf(href, sizeof(href), "/g/%s.glb", p->model);
		view_attr(d, e, "href", href);
		view_attr(d, e, "type", "model/gltf-binary");
	}
	if (p->fba) {
		e = view_node(d, n, "fba");
		snprintf(href, sizeof(href), "/m/%s.fba", m->token);
		view_attr(d, e, "href", href);
		view_attr(d, e, "type", "application/x-livemail-fba");
	}
	if (p->ogg) {
		e = view_node(d, n, "speech");
		snprintf(href, sizeof(href), "/m/%s.ogg", m->token);
		view_attr(d, e, "href", href);
		view_attr(d, e, "type", "audio/ogg; codecs=opus");
	}
	if (p->m4a) {
		e = view_node(d, n, "speech");
		snprintf(href, sizeof(href), "/m/%s.m4a", m->token);
		view_attr(d, e, "href", href);
		view_attr(d, e, "type", "audio/mp4");
	}
}

static int
page_message_doc(const struct page_ctx *c, const struct store_message *m,
    const struct page_3d *p3, const char *character, const char *kinds[],
    int nkinds,
    const struct store_delivery *dlvs, int ndlvs, size_t offset,
    size_t shown, struct page_out *out, char *err, size_t errlen)
{
	struct store_character	ch;
	struct view_doc		d;
	xmlNodePtr		n, t, md;
	size_t			len = strlen(m->text);
	int			i;

	if (page_start(c, "message", &d, err, errlen) == -1)
		return -1;
	n = view_node(&d, NULL, "message");
	page_message_attrs(&d, n, m);
	view_attr(&d, n, "character", character);
	/* A reply may use the same face where the viewer may. */
	if (page_visible(c, m->character, &ch))
		view_attr_int(&d, n, "cid", m->character);
	/* Not sent yet: the page offers Send and Edit. */
	if (m->preview) {
		view_attr(&d, n, "preview", "1");
		view_attr(&d, n, "to", m->recipient);
		view_attr(&d, n, "voice", voice_menu_find(m->voice) != NULL ?
		    voice_menu_find(m->voice)->label : m->voice);
	}
	t = view_node(&d, n, "text");
	view_attr_int(&d, t, "offset", (long long)offset);
	if (offset + shown < len)
		view_attr_int(&d, t, "next", (long long)(offset + shown));
	view_text(&d, t, m->text + offset, shown);
	for (i = 0; i < nkinds; i++) {
		md = view_node(&d, n, "media");
		view_attr(&d, md, "kind", kinds[i]);
	}
	page_3d_nodes(&d, n, m, p3);
	page_dlvs_nodes(&d, n, dlvs, ndlvs, 1);
	return page_finish(c, &d, 200, out, err, errlen);
}

int
page_message(const struct page_ctx *c, const char *token, int offset,
    struct page_out *out, char *err, size_t errlen)
{
	struct store_message	*m;
	struct store_media	 md;
	const char		*kinds[sizeof(page_media_kinds) /
				    sizeof(page_media_kinds[0])];
	struct store_delivery	 dlvs[PAGE_DELIVERIES];
	struct page_3d		 p3;
	char			 name[STORE_NAME_MAX];
	size_t			 len, off, shown, i;
	int			 nk = 0, nd = 0, rv;

	if ((rv = page_message_get(c, token, &m, out, err, errlen)) != 1)
		return rv;
	/*
	 * Where it went and how that went is the sender's business; the
	 * capability URL alone (a recipient's) does not show it.
	 */
	if (c->user != NULL && m->sender != 0 && m->sender == c->user->id &&
	    (nd = page_dlvs_get(c, m->id, dlvs)) == -1) {
		snprintf(err, errlen, "%s", store_errmsg(c->store));
		free(m);
		return -1;
	}
	page_character_name(c, m->character, name, sizeof(name));
	for (i = 0; i < sizeof(page_media_kinds) / sizeof(kinds[0]); i++)
		if (store_media_stat(c->store, m->id, 0, page_media_kinds[i],
		    &md) == 0)
			kinds[nk++] = page_media_kinds[i];
	page_3d_get(c, m, &p3);
	len = strlen(m->text);
	off = offset < 0 || (size_t)offset >= len ? 0 : (size_t)offset;
	/* Start on a character, not inside one. */
	while (off > 0 && ((unsigned char)m->text[off] & 0xc0) == 0x80)
		off--;
	shown = len - off;
	if (c->markup == NEGOTIATE_WML)
		shown = page_utf8_cut(m->text + off, shown, PAGE_TEXT_WML);
	memset(out, 0, sizeof(*out));
	for (;;) {
		page_out_free(out);
		if ((rv = page_message_doc(c, m, &p3, name, kinds, nk, dlvs, nd,
		    off, shown, out, err, errlen)) == -1 || shown <= 16 ||
		    page_fits(c, out))
			break;
		shown = page_utf8_cut(m->text + off, shown, shown * 3 / 4);
	}
	free(m);
	return rv;
}

static int
page_msgs_cb(void *arg, const struct store_message *m)
{
	return page_rows_add(arg, m);
}

/* The first PAGE_EXCERPT code points of s, "..." marking a cut. */
static void
page_excerpt(const char *s, char *buf, size_t len)
{
	size_t	i = 0, cps = 0;

	while (s[i] != '\0' && cps < PAGE_EXCERPT) {
		i++;
		while (((unsigned char)s[i] & 0xc0) == 0x80)
			i++;
		cps++;
	}
	snprintf(buf, len, "%.*s%s", (int)i, s, s[i] != '\0' ? "..." : "");
}

int
page_box(const struct page_ctx *c, int outbox, int offset,
    struct page_out *out, char *err, size_t errlen)
{
	struct page_rows	 pm;
	struct store_message	*v;
	struct view_doc		 d;
	xmlNodePtr		 list, n;
	char			(*names)[STORE_NAME_MAX];
	char			 excerpt[PAGE_EXCERPT * 4 + 4];
	struct store_delivery	(*dlvs)[PAGE_DELIVERIES] = NULL;
	int			*nd = NULL;
	int			 limit = page_list_max(c->markup), shown, i;
	int			 rv;

	if (c->user == NULL)
		return page_notice(c, 403, "Sign in first.", out, err, errlen);
	if (offset < 0)
		offset = 0;
	v = calloc((size_t)limit + 1, sizeof(*v));
	names = calloc((size_t)limit + 1, sizeof(*names));
	pm = (struct page_rows){ v, sizeof(*v), 0, limit + 1 };
	if (v == NULL || names == NULL) {
		free(v);
		free(names);
		return err_set(err, errlen, "out of memory");
	}
	if (outbox)
		rv = store_message_list(c->store, c->user->id, offset,
		    limit + 1, page_msgs_cb, &pm);
	else
		/* Messages to an address show once it is proved. */
		rv = store_message_inbox(c->store, c->user->verified ?
		    c->user->msisdn : NULL, c->user->verified ?
		    c->user->email : NULL, offset, limit + 1, page_msgs_cb,
		    &pm);
	if (rv == -1) {
		snprintf(err, errlen, "%s", store_errmsg(c->store));
		free(v);
		free(names);
		return -1;
	}
	for (i = 0; i < pm.n; i++)
		page_character_name(c, v[i].character, names[i],
		    sizeof(names[i]));
	/* The outbox is the sender's: each message's deliveries. */
	if (outbox && pm.n > 0) {
		dlvs = calloc((size_t)pm.n, sizeof(*dlvs));
		nd = calloc((size_t)pm.n, sizeof(*nd));
		if (dlvs == NULL || nd == NULL) {
			snprintf(err, errlen, "out of memory");
			rv = -1;
			goto done;
		}
		for (i = 0; i < pm.n; i++)
			if ((nd[i] = page_dlvs_get(c, v[i].id,
			    dlvs[i])) == -1) {
				snprintf(err, errlen, "%s",
				    store_errmsg(c->store));
				rv = -1;
				goto done;
			}
	}
	memset(out, 0, sizeof(*out));
	for (shown = pm.n < limit ? pm.n : limit; ; shown--) {
		page_out_free(out);
		if (page_start(c, outbox ? "outbox" : "inbox", &d, err,
		    errlen) == -1) {
			rv = -1;
			break;
		}
		view_attr(&d, d.root, "path", outbox ? "outbox" : "inbox");
		list = view_node(&d, NULL, "list");
		page_pager(c, &d, list, offset, shown, pm.n > shown);
		for (i = 0; i < shown; i++) {
			n = view_node(&d, list, "message");
			page_message_attrs(&d, n, &v[i]);
			view_attr(&d, n, "character", names[i]);
			if (outbox)
				view_attr(&d, n, "to", v[i].recipient);
			page_excerpt(v[i].text, excerpt, sizeof(excerpt));
			view_attr(&d, n, "excerpt", excerpt);
			if (outbox)
				page_dlvs_nodes(&d, n, dlvs[i], nd[i], 0);
		}
		if ((rv = page_finish(c, &d, 200, out, err, errlen)) == -1 ||
		    shown <= 1 || page_fits(c, out))
			break;
	}
done:
	free(dlvs);
	free(nd);
	free(v);
	free(names);
	return rv;
}

/*
 * WML 1.x cannot upload: the photo goes by MMS to the short code
 * (livemail-gateway(8), MMS PHOTOS), or the character is made on the
 * web.
 */
static int
page_web_only(const struct page_ctx *c, struct page_out *out, char *err,
    size_t errlen)
{
	char	text[2 * CONF_STR + 160];

	if (c->short_code != NULL && *c->short_code != '\0')
		snprintf(text, sizeof(text), "Send a photo of a face by MMS "
		    "to %s: your new character comes back by SMS. Or make it "
		    "on the web: %s/create", c->short_code, c->base);
	else
		snprintf(text, sizeof(text), "New characters are made on the "
		    "web: %s/create", c->base);
	return page_notice(c, 200, text, out, err, errlen);
}

int
page_create(const struct page_ctx *c, const char *name, int public,
    const char *voice, long max_upload, const char *notice, int status, struct page_out *out,
    char *err, size_t errlen)
{
	struct view_doc	d;
	xmlNodePtr	n;
	char		max[32];

	if (c->markup == NEGOTIATE_WML)
		return page_web_only(c, out, err, errlen);
	if ((n = page_form(c, "create", "Sign in to make a character.", notice,
	    &d, err, errlen)) == NULL)
		return -1;
	view_attr(&d, n, "name", name ? name : "");
	view_attr_int(&d, n, "public", public ? 1 : 0);
	/* The voice chosen before a refusal stays chosen. */
	if (voice != NULL && *voice != '\0')
		view_attr(&d, n, "voice", voice);
	if (max_upload >= 1024 * 1024)
		snprintf(max, sizeof(max), "%ld MB",
		    max_upload / (1024 * 1024));
	else
		snprintf(max, sizeof(max), "%ld kB", max_upload / 1024);
	view_attr(&d, n, "max", max);
	if (c->short_code != NULL && *c->short_code != '\0')
		view_attr(&d, n, "mms", c->short_code);
	page_voices(&d, n);
	return page_finish(c, &d, status, out, err, errlen);
}

static void
page_attr_num(struct view_doc *d, xmlNodePtr n, const char *name, double v)
{
	char	buf[32];

	snprintf(buf, sizeof(buf), "%.2f", v);
	view_attr(d, n, name, buf);
}

/* The phone editor's image of the mask and its nudges (wml/README). */
static void
page_mask_view(struct view_doc *d, xmlNodePtr n, const struct page_draft *dr)
{
	xmlNodePtr	v;

	v = view_node(d, n, "view");
	view_attr_int(d, v, "w", dr->vw);
	view_attr_int(d, v, "h", dr->vh);
	view_attr_int(d, v, "seq", (long long)dr->seq);
	view_attr_int(d, v, "small", dr->small);
	view_attr_int(d, v, "large", dr->large);
	if (dr->sel >= 0 && dr->sel < MASK_NPOINTS) {
		view_attr(d, v, "sel", mask_points[dr->sel].fdp);
		view_attr(d, v, "selname", mask_points[dr->sel].name);
	}
}

int
page_mask(const struct page_ctx *c, const struct page_draft *dr,
    const struct mask *m, const char *text, const char *notice, int status,
    struct page_out *out, char *err, size_t errlen)
{
	struct view_doc	 d;
	xmlNodePtr	 n, p, t;
	char		 buf[MASK_FORMAT_MAX];
	int		 i, len;
	double		 r;

	if (c->markup == NEGOTIATE_WML)
		return page_web_only(c, out, err, errlen);
	if (page_start(c, "mask", &d, err, errlen) == -1)
		return -1;
	page_notice_node(&d, notice);
	n = view_node(&d, NULL, "mask");
	view_attr(&d, n, "token", dr->token);
	view_attr(&d, n, "name", dr->name);
	view_attr_int(&d, n, "public", dr->public ? 1 : 0);
	view_attr_int(&d, n, "detected", dr->detected ? 1 : 0);
	/* Handles a fixed share of the photo: the editor rescales them. */
	r = (dr->w > dr->h ? dr->w : dr->h) / 120.0;
	page_attr_num(&d, n, "r", r < 1 ? 1 : r);
	p = view_node(&d, n, "photo");
	view_attr_int(&d, p, "w", dr->w);
	view_attr_int(&d, p, "h", dr->h);
	if (c->markup == NEGOTIATE_XHTMLMP)
		page_mask_view(&d, n, dr);
	for (i = 0; i < MASK_NPOINTS; i++) {
		p = view_node(&d, n, "point");
		view_attr(&d, p, "id", mask_points[i].fdp);
		view_attr(&d, p, "name", mask_points[i].name);
		view_attr(&d, p, "side", mask_points[i].side ==
		    MASK_SIDE_LEFT ? "l" : mask_points[i].side ==
		    MASK_SIDE_RIGHT ? "r" : "m");
		page_attr_num(&d, p, "x", m->x[i]);
		page_attr_num(&d, p, "y", m->y[i]);
	}
	if (text == NULL) {
		if ((len = mask_format(m, buf, sizeof(buf))) < 0)
			len = 0;
		text = buf;
	} else
		len = (int)strlen(text);
	t = view_node(&d, n, "text");
	view_text(&d, t, text, (size_t)len);
	return page_finish(c, &d, status, out, err, errlen);
}
