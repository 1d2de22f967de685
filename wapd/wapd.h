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
 * livemail-wapd's own shared structs: the pages (page.c, also linked by
 * the golden tests), the page cache, rate limits and the worker pool.
 */

#ifndef LM_WAPD_H
#define LM_WAPD_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "auth.h"
#include "conf.h"
#include "mask.h"
#include "negotiate.h"
#include "pool.h"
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
int	page_characters(const struct page_ctx *, int offset,
	    struct page_out *, char *err, size_t errlen);
int	page_compose(const struct page_ctx *, int64_t character,
	    const char *to, const char *text, const char *notice, int status,
	    struct page_out *, char *err, size_t errlen);
int	page_progress(const struct page_ctx *, const char *token,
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
 * The web's character creation, HTML only (other markups get a notice
 * that sends them to the web): the upload form, prefilled after an
 * error (max_upload: the size a photo may have, for the form's text),
 * and the mask editor over an uploaded photo, with points m and the
 * text of the mask field (the user's own after an error; NULL: m's).
 */
struct page_draft {
	const char	*token;		/* capability of the draft */
	const char	*name;
	int		 public;
	int		 w, h;		/* the photo as displayed */
	int		 detected;	/* m is mask_detect()'s, not default */
};

int	page_create(const struct page_ctx *, const char *name, int public,
	    long max_upload, const char *notice, int status,
	    struct page_out *, char *err, size_t errlen);
int	page_mask(const struct page_ctx *, const struct page_draft *,
	    const struct mask *m, const char *text, const char *notice,
	    int status, struct page_out *, char *err, size_t errlen);

/* The user's label on pages: the number, else the e-mail address. */
const char	*page_user_label(const struct store_user *);
/* 1 if s is a capability or session token (core/rand.h alphabet). */
int		 page_token_ok(const char *s);

/*
 * Page cache: rendered pages by key, least recently used out first,
 * at most max_bytes of bodies. Keys carry the store generation, the
 * viewer and the markup, so an entry is never wrong, only unused.
 */
struct pcache;

struct pcache	*pcache_new(size_t max_bytes);
void		 pcache_free(struct pcache *);
/* The cached body of key (valid until the next put or clear), or NULL. */
const char	*pcache_get(struct pcache *, const char *key, size_t *len,
		    int *status);
/* Store a copy; -1 when out of memory (the page is simply not kept). */
int		 pcache_put(struct pcache *, const char *key, int status,
		    const char *body, size_t len);
void		 pcache_clear(struct pcache *);
void		 pcache_stats(const struct pcache *, size_t *entries,
		    size_t *bytes, uint64_t *hits, uint64_t *misses);

/*
 * Rate limits: count events per key in fixed windows, at most max_keys
 * keys (new keys pass uncounted when full, so memory stays bounded).
 */
struct limit;

struct limit	*limit_new(size_t max_keys);
void		 limit_free(struct limit *);
/* 1 if one more event of key fits max per window seconds (counted). */
int		 limit_hit(struct limit *, const char *key, int max,
		    int window, time_t now);
/* Forget windows that ended; returns how many keys went. */
size_t		 limit_expire(struct limit *, time_t now);

/*
 * Worker threads for what must not stall the event loop: Argon2id
 * (about 150 ms and 64 MiB a hash) and store writes that wait for
 * fsync. Each thread has its own store connection. run() is called in
 * a worker thread, done() afterwards in the event loop (a pool of
 * core/base/pool.h).
 */
struct workers;
struct workers_job;

typedef void	(*workers_run_fn)(struct workers_job *, struct store *);
typedef void	(*workers_done_fn)(struct workers_job *);

struct workers_job {
	struct pool_job		 wj_job;	/* first: core/base/pool.h */
	workers_run_fn		 wj_run;
	workers_done_fn		 wj_done;
};

struct workers	*workers_new(struct event_base *, int nthreads,
		    const char *db_path, size_t max_queued, char *err,
		    size_t errlen);
/* Queue j; -1 when max_queued jobs wait already (answer 503). */
int		 workers_submit(struct workers *, struct workers_job *j,
		    workers_run_fn run, workers_done_fn done);
/* Jobs queued, running or done but not yet reported. */
size_t		 workers_pending(struct workers *);
/* Stop the threads after the jobs they run; queued jobs are dropped. */
void		 workers_free(struct workers *);

/*
 * Photos uploaded on the web for a new character, waiting in the loop's
 * memory for their mask (create.c). The pixels, re-encoded without any
 * metadata (PNG, or JPEG when a PNG would pass PHOTO_MAX_BYTES), wait
 * in DATA/tmp/draft-TOKEN; the uploaded bytes never reach the disk.
 */
#define CREATE_DRAFTS_MAX	64
#define CREATE_DRAFTS_USER	3	/* a user's; the oldest goes first */
#define CREATE_DRAFT_TTL	3600	/* seconds */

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
	char			 name[STORE_NAME_MAX];
	struct mask		 mask;		/* the starting points */
};

/* Files wapd serves from the stylesheet folder (asset.c). */
#define ASSET_MAX_BYTES		(256 * 1024)
#define ASSET_N			2	/* editor.js, progress.js */

struct asset {
	char	*body;
	size_t	 len;
	char	 etag[40];
};

struct longpoll;

/* The daemon. */
struct wapd {
	const char			*listen;	/* -l */
	struct conf			 conf;
	struct event_base		*base;
	struct evhttp			*http;
	struct evhttp_bound_socket	*sock;
	struct store			*store;	/* the loop's own */
	struct view			*view;
	struct pcache			*cache;
	struct limit			*limits;
	struct workers			*workers;
	struct event			*tick;	/* 1 s: expiry, drain */
	enum negotiate_markup		 dflt;
	char				 base_url[CONF_STR];
	char				 cookie_path[CONF_STR];
	char				 db_path[CONF_PATH + 32];
	char				 wml_dir[CONF_PATH];
	char				 dummy_hash[AUTH_HASH_MAX];
	struct workers			*photo;	/* decode, adapt */
	struct create_draft		 drafts[CREATE_DRAFTS_MAX];
	struct asset			 assets[ASSET_N];
	struct longpoll			*longpoll;
	char				 tmp_dir[CONF_PATH + 16];
	char				 chars_dir[CONF_PATH + 16];
	char				 notify_dir[CONF_PATH + 16];
	int64_t				 generation;
	uint64_t			 next_id;
	unsigned			 inflight;
	int				 stopping;
	time_t				 stop_at;
	time_t				 last_purge;
};

enum wreq_action {
	WREQ_NONE = 0,
	WREQ_SIGNIN,
	WREQ_SIGNUP,
	WREQ_VERIFY,
	WREQ_SIGNOUT,
	WREQ_SEND,
	WREQ_DELETE_CHARACTER,
	WREQ_DELETE_MESSAGE
};

#define WREQ_PATH_MAX	512

/* One HTTP request; a job for the workers while an action runs. */
struct wreq {
	struct workers_job	 job;		/* first: job is wreq */
	struct wapd		*w;
	struct evhttp_request	*req;
	uint64_t		 id;
	char			 path[WREQ_PATH_MAX];
	struct evkeyvalq	 query;
	struct evkeyvalq	 form;
	struct negotiate_result	 neg;
	char			 addr[64];	/* rate-limit key */
	struct store_user	 user;
	int			 signed_in;
	struct store_session	 ses;		/* when signed in */
	int			 url_session;	/* links carry s= */
	char			 pre[STORE_TOKEN_MAX]; /* form cookie */
	int			 set_pre;
	char			 cookie[CONF_STR + 128]; /* Set-Cookie */

	/* An action (action.c): its input, then its result. */
	enum wreq_action	 act;
	char			 a_msisdn[STORE_MSISDN_MAX];
	char			 a_email[STORE_EMAIL_MAX + 1];
	char			 a_secret[AUTH_SECRET_MAX + 1];
	int64_t			 a_mt;		/* the code's SMS or 0 */
	int			 a_woke;	/* gateways woken */
	int64_t			 a_id;
	struct store_message	*a_msg;
	int			 a_status;	/* 0: to a_location */
	char			 a_notice[160];
	char			 a_location[WREQ_PATH_MAX];
	char			 a_token[STORE_TOKEN_MAX];
	char			 a_csrf[STORE_TOKEN_MAX];
	char			 a_log[STORE_EMAIL_MAX + 160]; /* to log */
};

/* wapd.c: replies, for the handlers of action.c and media.c. */
void	wapd_page_ctx(struct wreq *, struct page_ctx *);
void	wapd_send_page(struct wreq *, struct page_out *);
/* Any body of type ctype with Cache-Control cache (not a page). */
void	wapd_send_type(struct wreq *, int status, const char *ctype,
	    const char *cache, const void *body, size_t len);
/* Read the urlencoded form body into wr->form; -1 after replying. */
int	wapd_form(struct wreq *);
/* The form's csrf field is the viewer's (wapd.c explains which). */
int	wapd_csrf_ok(struct wreq *, int need_session);
void	wapd_notice(struct wreq *, int status, const char *text);
/* 302 (WAP) or 303 (web) to base-url + path, with the URL session. */
void	wapd_redirect(struct wreq *, const char *path);
void	wapd_done(struct wreq *);
const char	*wapd_param(struct wreq *, const char *name);

/* action.c: the POST forms. */
void	action_signin(struct wreq *);
void	action_signup(struct wreq *);
void	action_verify(struct wreq *);
void	action_signout(struct wreq *);
void	action_send(struct wreq *);
void	action_delete_character(struct wreq *, int64_t id);
void	action_delete_message(struct wreq *, const char *token);
/* Create a session for user in the event loop (trusted MSISDN). */
int	action_session(struct store *, int64_t user, const char *kind,
	    struct store_session *);

/* media.c: stored media with ETag, Range and the right type. */
void	media_message(struct wreq *, const char *token, const char *ext);
void	media_preview(struct wreq *, int64_t character, const char *ext);

/*
 * mmsget.c: GET /mms/TOKEN, the message as an m-retrieve-conf (WAP-209)
 * for the phone that fetches it from an m-notification-ind: 3GP when
 * it takes video/3gpp, else the GIF; 503 while it renders, 410 if it
 * failed, 413 when it would pass the MMS size bound.
 */
void	mmsget_get(struct wreq *, const char *token);

/*
 * create.c: GET/POST /create (the upload, multipart/form-data), GET/POST
 * /create/TOKEN (the mask editor and its mask), GET /create/TOKEN/photo
 * (the draft's pixels). Decoding, detection and adaptation run in the
 * photo pool, never in the loop.
 */
void	create_get(struct wreq *, const char *arg, const char *ext);
void	create_post(struct wreq *, const char *arg, const char *ext);
void	create_get_draft(struct wreq *, const char *arg, const char *ext);
void	create_post_draft(struct wreq *, const char *arg, const char *ext);
void	create_get_photo(struct wreq *, const char *arg, const char *ext);
/* Drop drafts older than CREATE_DRAFT_TTL (all with now 0). */
void	create_expire(struct wapd *, time_t now);
/* At start: remove draft files left over by a wapd that died. */
void	create_clean_tmp(const char *tmp_dir);
/* Remove folder dir and the files in it (a character's). */
void	create_rmdir(const char *dir);

/*
 * longpoll.c: GET /p/TOKEN/wait?state=S&progress=N answers in JSON as
 * soon as the message is no longer in that state (a datagram in the
 * notify folder, or the store polled each second), or after a timeout.
 */
struct longpoll	*longpoll_new(struct wapd *);
void		 longpoll_get(struct wreq *, const char *token);
void		 longpoll_tick(struct longpoll *, time_t now);
/* Answer every waiter now (SIGTERM). */
void		 longpoll_stop(struct longpoll *);
void		 longpoll_free(struct longpoll *);

/* asset.c: the editor's and the progress page's scripts. */
int	asset_load(struct asset *, const char *dir, char *err,
	    size_t errlen);
void	asset_free(struct asset *);
void	asset_get(struct wreq *, const char *arg, const char *ext);

#endif
