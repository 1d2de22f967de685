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
 * Golden pages of livemail-wapd without HTTP: fill a store with fixed
 * content, render every page in every markup through the real
 * stylesheets into a folder (random tokens replaced by fixed ones), or
 * seed a database for the HTTP tests and print what it holds.
 *
 *	wapd_pages render WMLDIR OUTDIR
 *	wapd_pages seed DBPATH
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "auth.h"
#include "mask.h"
#include "negotiate.h"
#include "page.h"
#include "store.h"
#include "view.h"

#define TOKLEN	26

struct fixture {
	struct store_user	a, b;
	int64_t			ann, secret, bob, hidden;
	char			tok[7][STORE_TOKEN_MAX]; /* messages */
};

static const char *fixture_tok_names[7] = {
	"ready", "rendering", "queued", "failed", "long", "bobs", "preview"
};

/* A 1x1 GIF and a 2x2 WBMP: previews and stills. */
static const unsigned char tiny_gif[] = {
	'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0x80, 0, 0, 0xff, 0xff,
	0xff, 0, 0, 0, 0x2c, 0, 0, 0, 0, 1, 0, 1, 0, 0, 2, 2, 0x44, 1, 0,
	0x3b
};
static const unsigned char tiny_wbmp[] = { 0, 0, 2, 2, 0x40, 0x80 };

static void
die(const char *what, struct store *s)
{
	fprintf(stderr, "wapd_pages: %s: %s\n", what, s ? store_errmsg(s) :
	    "failed");
	exit(1);
}

static void
user(struct store *s, const char *msisdn, const char *email,
    const char *pin, const char *pw, struct store_user *u)
{
	char	ph[AUTH_HASH_MAX] = "", wh[AUTH_HASH_MAX] = "";
	int64_t	id;

	if (auth_hash(pin, AUTH_COST_MIN, ph, sizeof(ph)) == -1 ||
	    (pw != NULL && auth_hash(pw, AUTH_COST_MIN, wh,
	    sizeof(wh)) == -1))
		die("auth_hash", NULL);
	if (store_user_add(s, msisdn, email, ph, wh, &id) != 0 ||
	    store_user_set_flags(s, id, 1, 0) != 0 ||
	    store_user_get(s, id, u) != 0)
		die("user", s);
}

static int64_t
character(struct store *s, int64_t owner, const char *name, int pub,
    int previews)
{
	struct store_character	c;

	memset(&c, 0, sizeof(c));
	c.owner = owner;
	c.public = pub;
	snprintf(c.name, sizeof(c.name), "%s", name);
	if (store_character_add(s, &c) != 0)
		die("character", s);
	if (previews && (store_media_put(s, 0, c.id, "preview", "image/gif",
	    tiny_gif, sizeof(tiny_gif)) != 0 || store_media_put(s, 0, c.id,
	    "preview-wbmp", "image/vnd.wap.wbmp", tiny_wbmp,
	    sizeof(tiny_wbmp)) != 0))
		die("preview", s);
	return c.id;
}

static void
message(struct store *s, int64_t sender, int64_t ch, const char *to,
    const char *text, enum store_msg_state state, int progress,
    const char *reason, char *token)
{
	struct store_message	*m;
	struct store_delivery	 d;

	if ((m = calloc(1, sizeof(*m))) == NULL)
		die("calloc", NULL);
	m->sender = sender;
	m->character = ch;
	snprintf(m->recipient, sizeof(m->recipient), "%s", to);
	snprintf(m->text, sizeof(m->text), "%s", text);
	snprintf(m->voice, sizeof(m->voice), "en");
	memset(&d, 0, sizeof(d));
	snprintf(d.channel, sizeof(d.channel), "%s", strchr(to, '@') ?
	    "email" : "sms");
	snprintf(d.address, sizeof(d.address), "%s", to);
	if (store_message_submit(s, m, &d, 1) != 0 ||
	    store_message_progress(s, m->id, state, progress, reason) != 0)
		die("message", s);
	snprintf(token, STORE_TOKEN_MAX, "%s", m->token);
	free(m);
}

static void message_media(struct store *, const char *);

/* Ann's preview to Bob, rendered, in a voice of the menu. */
static void
preview(struct store *s, int64_t sender, int64_t ch, char *token)
{
	struct store_message	*m;

	if ((m = calloc(1, sizeof(*m))) == NULL)
		die("calloc", NULL);
	m->sender = sender;
	m->character = ch;
	snprintf(m->recipient, sizeof(m->recipient), "+385917654321");
	snprintf(m->text, sizeof(m->text), "Preview me, $5 & <all>");
	snprintf(m->voice, sizeof(m->voice), "en+f3");
	if (store_message_preview(s, m) != 0 ||
	    store_message_progress(s, m->id, STORE_MSG_READY, 100, "") != 0)
		die("preview", s);
	snprintf(token, STORE_TOKEN_MAX, "%s", m->token);
	free(m);
	message_media(s, token);
}

static void
message_media(struct store *s, const char *token)
{
	struct store_message	m;
	unsigned char		*blob;
	size_t			 i, n = 20000;

	/* Patterned bytes stand in for video: enough for byte ranges. */
	if ((blob = malloc(n)) == NULL)
		die("malloc", NULL);
	for (i = 0; i < n; i++)
		blob[i] = (unsigned char)(i % 251);
	if (store_message_get(s, token, &m) != 0 ||
	    store_media_put(s, m.id, 0, "gif", "image/gif", tiny_gif,
	    sizeof(tiny_gif)) != 0 ||
	    store_media_put(s, m.id, 0, "wbmp", "image/vnd.wap.wbmp",
	    tiny_wbmp, sizeof(tiny_wbmp)) != 0 ||
	    store_media_put(s, m.id, 0, "3gp", "video/3gpp", blob, n) != 0 ||
	    store_media_put(s, m.id, 0, "mp4", "video/mp4", blob, n) != 0 ||
	    store_media_put(s, m.id, 0, "wav", "audio/wav", blob, 1000) != 0)
		die("media", s);
	free(blob);
}

static int
delivery_first(void *arg, const struct store_delivery *d)
{
	*(int64_t *)arg = d->id;
	return 1;
}

/* Move the delivery of message token on, as the gateway would. */
static void
delivery_set(struct store *s, const char *token, const char *state,
    int attempts, const char *reason)
{
	struct store_message	m;
	int64_t			id = 0;

	if (store_message_get(s, token, &m) != 0 ||
	    store_delivery_list(s, m.id, delivery_first, &id) == -1 ||
	    id == 0)
		die("delivery", s);
	for (; attempts > 0; attempts--)
		if (store_delivery_attempt(s, id, NULL, 0) != 0 ||
		    store_delivery_result(s, id, attempts > 1 ? "waiting" :
		    state, 0, "", attempts > 1 ? "" : reason) != 0)
			die("delivery attempt", s);
}

static void
fixture_fill(struct store *s, struct fixture *f)
{
	char	name[STORE_NAME_MAX], text[1400];
	int	i;

	memset(f, 0, sizeof(*f));
	user(s, "+385911234567", "ann@example.org", "4321", "correct horse",
	    &f->a);
	user(s, "+385917654321", NULL, "9876", NULL, &f->b);
	f->ann = character(s, f->a.id, "Ann", 1, 1);
	f->secret = character(s, f->a.id, "Secret $5 & <more>", 0, 1);
	f->bob = character(s, f->b.id, "Bob \"the\" Builder", 1, 0);
	f->hidden = character(s, f->b.id, "Hidden", 0, 1);
	/* Enough long-named public characters to page a WML deck. */
	for (i = 1; i <= 24; i++) {
		snprintf(name, sizeof(name), "Extra character number %02d "
		    "with a long name \xc5\xa1\xc4\x87", i);
		character(s, f->b.id, name, 1, i % 2);
	}
	message(s, f->a.id, f->ann, "+385917654321", "Hello Bob! It costs "
	    "$5 & <nothing>.", STORE_MSG_READY, 100, "", f->tok[0]);
	message_media(s, f->tok[0]);
	message(s, f->a.id, f->ann, "+385917654321", "Second one",
	    STORE_MSG_RENDERING, 40, "", f->tok[1]);
	message(s, f->a.id, f->secret, "bob@example.org", "Third",
	    STORE_MSG_QUEUED, 0, "", f->tok[2]);
	message(s, f->a.id, f->ann, "+385917654321", "Fourth",
	    STORE_MSG_FAILED, 0, "speech synthesis failed", f->tok[3]);
	text[0] = '\0';
	for (i = 0; i < 25; i++)
		snprintf(text + strlen(text), sizeof(text) - strlen(text),
		    "Sentence %02d of a long message \xe2\x82\xac. ", i);
	message(s, f->a.id, f->ann, "+385917654321", text, STORE_MSG_READY,
	    100, "", f->tok[4]);
	message(s, f->b.id, f->bob, "+385911234567", "Hi Ann", STORE_MSG_READY,
	    100, "", f->tok[5]);
	preview(s, f->a.id, f->ann, f->tok[6]);
	/* Deliveries in every state (the outbox and the sender's page). */
	delivery_set(s, f->tok[0], "delivered", 1, "");
	delivery_set(s, f->tok[3], "failed", 1, "the message failed: "
	    "speech synthesis failed");
	delivery_set(s, f->tok[4], "waiting", 2, "SMSC busy, $5 & <retry>");
}

/* Replace every random message token by a fixed one of its length. */
static void
untoken(const struct fixture *f, char *buf)
{
	char	fixed[TOKLEN + 1], *p;
	size_t	n;
	int	i;

	for (i = 0; i < 7; i++) {
		memset(fixed, 'a', TOKLEN);
		fixed[TOKLEN] = '\0';
		n = strlen(fixture_tok_names[i]);
		memcpy(fixed, "tok", 3);
		memcpy(fixed + 3, fixture_tok_names[i], n);
		while ((p = strstr(buf, f->tok[i])) != NULL)
			memcpy(p, fixed, TOKLEN);
	}
}

struct render {
	struct fixture	*f;
	struct store	*s;
	struct view	*v;
	const char	*out;
	FILE		*est;
	int		 n;
};

enum who { ANON, ANN, BOB };

static void
render_one(struct render *r, const char *name, enum negotiate_markup m,
    enum who who, int (*fn)(const struct page_ctx *, struct page_out *,
    char *, size_t, void *), void *arg)
{
	static const char	*ext[] = { "", "wml", "xhtml", "html" };
	struct page_ctx		 c;
	struct page_out		 po;
	char			 path[4096], err[256];
	FILE			*fp;

	memset(&c, 0, sizeof(c));
	c.store = r->s;
	c.view = r->v;
	c.base = "http://wap.example.net:8080";
	c.short_code = "54321";
	c.markup = m;
	if (who != ANON) {
		c.user = who == ANN ? &r->f->a : &r->f->b;
		c.csrf = "csrftokenaaaaaaaaaaaaaaaaa";
		if (m != NEGOTIATE_HTML)
			c.session = "sessiontokenaaaaaaaaaaaaaa";
	} else if (m == NEGOTIATE_HTML)
		c.csrf = "formtokenaaaaaaaaaaaaaaaaa";
	if (fn(&c, &po, err, sizeof(err), arg) == -1) {
		fprintf(stderr, "wapd_pages: %s: %s\n", name, err);
		exit(1);
	}
	untoken(r->f, po.body);
	snprintf(path, sizeof(path), "%s/%s.%s", r->out, name, ext[m]);
	if ((fp = fopen(path, "w")) == NULL ||
	    fwrite(po.body, 1, po.len, fp) != po.len || fclose(fp) != 0) {
		perror(path);
		exit(1);
	}
	if (m == NEGOTIATE_WML)
		fprintf(r->est, "%s.wml %zu %d\n", name,
		    view_wml_size(po.body, po.len), po.status);
	page_out_free(&po);
	r->n++;
}

/*
 * Adapters: each page with the arguments of one golden case, of the type
 * render_one() takes; a is the case's argument when it has one.
 */
#define G_PAGE(name)							\
static int								\
name(const struct page_ctx *c, struct page_out *o, char *e, size_t l,	\
    void *a __attribute__((unused)))

G_PAGE(g_home)
{
	return page_home(c, o, e, l);
}

G_PAGE(g_signin)
{
	return page_sign(c, "signin", NULL, NULL, NULL, 200, o, e, l);
}

G_PAGE(g_signin_error)
{
	return page_sign(c, "signin", "+385911234567", "", "Wrong number or "
	    "PIN.", 401, o, e, l);
}

G_PAGE(g_signup)
{
	return page_sign(c, "signup", NULL, NULL, NULL, 200, o, e, l);
}

G_PAGE(g_verify)
{
	return page_verify(c, "+385911234567", NULL, 200, o, e, l);
}

G_PAGE(g_characters)
{
	return page_characters(c, *(int *)a, o, e, l);
}

G_PAGE(g_compose)
{
	return page_compose(c, *(int64_t *)a, NULL, NULL, NULL, NULL, 200, o, e,
	    l);
}

G_PAGE(g_compose_error)
{
	return page_compose(c, *(int64_t *)a, "12345", "Price: $10", "fr+f3",
	    "Send to a number with its country code, or an e-mail address.",
	    400, o, e, l);
}

G_PAGE(g_progress)
{
	return page_progress(c, a, o, e, l);
}

G_PAGE(g_message)
{
	return page_message(c, a, 0, o, e, l);
}

G_PAGE(g_edit)
{
	return page_edit(c, a, o, e, l);
}

G_PAGE(g_message_part)
{
	return page_message(c, a, 500, o, e, l);
}

G_PAGE(g_inbox)
{
	return page_box(c, 0, 0, o, e, l);
}

G_PAGE(g_outbox)
{
	return page_box(c, 1, 0, o, e, l);
}

G_PAGE(g_notice)
{
	return page_notice(c, 404, "There is no such page.", o, e, l);
}

G_PAGE(g_create)
{
	return page_create(c, NULL, 0, NULL, 10L * 1024 * 1024, NULL, 200, o, e, l);
}

G_PAGE(g_create_error)
{
	return page_create(c, "Eileen <3 $5", 1, "en+f3", 10L * 1024 * 1024,
	    "That photo cannot be used: not an image.", 400, o, e, l);
}

/* A 256 x 192 draft with the default face, moved a little. */
static void
g_draft(struct page_draft *pd, struct mask *m, int detected)
{
	memset(pd, 0, sizeof(*pd));
	pd->token = "tokdraftaaaaaaaaaaaaaaaaaa";
	pd->name = "Eileen & co";
	pd->w = 256;
	pd->h = 192;
	pd->detected = detected;
	/* The phone editor's: a 176 x 132 view, 2.1 picked when found. */
	pd->vw = 176;
	pd->vh = 132;
	pd->seq = 3;
	pd->sel = detected ? MASK_FP_2_1 : -1;
	pd->small = 1;
	pd->large = 5;
	mask_default(pd->w, pd->h, m);
	m->y[MASK_FP_2_1] += 1.5;
}

G_PAGE(g_mask)
{
	struct page_draft	pd;
	struct mask		m;

	g_draft(&pd, &m, 1);
	return page_mask(c, &pd, &m, NULL, NULL, 200, o, e, l);
}

G_PAGE(g_mask_error)
{
	struct page_draft	pd;
	struct mask		m;

	g_draft(&pd, &m, 0);
	return page_mask(c, &pd, &m, "2.1 10 10\n<b>&amp;</b>\n",
	    "Please check the points: missing points: 11.4 11.1.", 400, o, e,
	    l);
}

static int
cmd_render(const char *wmldir, const char *out)
{
	struct fixture	 f;
	struct render	 r;
	char		 db[4096], err[512], path[4096];
	int		 m, zero = 0, ten = 10, o;
	int64_t		 none = 0;
	size_t		 i;
	const struct {
		const char	*name;
		enum who	 who;
		int		(*fn)(const struct page_ctx *, struct page_out *,
		    char *, size_t, void *);
		void		*arg;
	} page[] = {
#define PAGE(name, who, fn, arg)	{ name, who, fn, arg },
#include "wapd_pages.def"
#undef PAGE
	};

	snprintf(db, sizeof(db), "%s/golden.db", out);
	unlink(db);
	memset(&r, 0, sizeof(r));
	r.f = &f;
	r.out = out;
	if (auth_init() == -1 || (r.s = store_open(db, err,
	    sizeof(err))) == NULL || (r.v = view_open(wmldir, err,
	    sizeof(err))) == NULL) {
		fprintf(stderr, "wapd_pages: %s\n", err);
		return 1;
	}
	fixture_fill(r.s, &f);
	snprintf(path, sizeof(path), "%s/estimates.txt", out);
	if ((r.est = fopen(path, "w")) == NULL) {
		perror(path);
		return 1;
	}
	o = 1000;
	for (m = NEGOTIATE_WML; m <= NEGOTIATE_HTML; m++) {
		enum negotiate_markup mk = (enum negotiate_markup)m;

		for (i = 0; i < sizeof(page) / sizeof(page[0]); i++)
			render_one(&r, page[i].name, mk, page[i].who,
			    page[i].fn, page[i].arg);
	}
	fclose(r.est);
	view_close(r.v);
	store_close(r.s);
	unlink(db);
	printf("%d pages\n", r.n);
	return 0;
}

static int
cmd_seed(const char *db)
{
	struct fixture	 f;
	struct store	*s;
	char		 err[512];
	int		 i;

	if (auth_init() == -1 || (s = store_open(db, err,
	    sizeof(err))) == NULL) {
		fprintf(stderr, "wapd_pages: %s\n", err);
		return 1;
	}
	fixture_fill(s, &f);
	printf("ANN_ID=%" PRId64 "\nBOB_ID=%" PRId64 "\n", f.a.id, f.b.id);
	printf("CHAR_ANN=%" PRId64 "\nCHAR_SECRET=%" PRId64 "\n"
	    "CHAR_BOB=%" PRId64 "\nCHAR_HIDDEN=%" PRId64 "\n", f.ann,
	    f.secret, f.bob, f.hidden);
	for (i = 0; i < 7; i++)
		printf("TOK_%s=%s\n", fixture_tok_names[i], f.tok[i]);
	store_close(s);
	return 0;
}

int
main(int argc, char *argv[])
{
	if (argc == 4 && strcmp(argv[1], "render") == 0)
		return cmd_render(argv[2], argv[3]);
	if (argc == 3 && strcmp(argv[1], "seed") == 0)
		return cmd_seed(argv[2]);
	fprintf(stderr, "usage: wapd_pages render WMLDIR OUTDIR | "
	    "seed DBPATH\n");
	return 2;
}
