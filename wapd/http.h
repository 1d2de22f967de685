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
 * One HTTP request of livemail-wapd and the daemon state its handlers
 * see (every module below wapd.c shares these two structs), with the
 * request's own accessors: parameters, cookies, the form body.
 */

#ifndef LM_WAPD_HTTP_H
#define LM_WAPD_HTTP_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "allow.h"
#include "auth.h"
#include "conf.h"
#include "negotiate.h"
#include "store.h"
#include "view.h"
#include "workers.h"

#define HTTP_COOKIE		"lm"	/* session */
#define HTTP_FORM_COOKIE	"lmf"	/* anonymous form token */
#define HTTP_SESSION_TTL	(30 * 24 * 3600)
#define HTTP_PREVIEW_TTL	3600	/* an unsent preview, seconds */
#define HTTP_FORM_MAX		65536	/* an urlencoded form body */

struct assets;
struct create_drafts;
struct bucket;
struct longpoll;
struct pcache;
struct route;

/* The daemon: its configuration, its store and views, its caches. */
struct wapd {
	const char			*listen;	/* -l */
	struct conf			 conf;
	struct event_base		*base;
	struct evhttp			*http;
	struct evhttp_bound_socket	*sock;
	struct store			*store;	/* the loop's own */
	struct view			*view;
	struct pcache			*cache;
	struct pcache			*mcache;	/* media bytes */
	struct bucket			*limits;	/* requests */
	struct workers			*workers;
	struct event			*tick;	/* 1 s: expiry, drain */
	enum negotiate_markup		 dflt;
	char				 base_url[CONF_STR];
	char				 cookie_path[CONF_STR];
	int				 secure_cookie;	/* https or the key */
	struct allow			 msisdn_allow;	/* who may send it */
	char				 db_path[CONF_PATH + 32];
	char				 wml_dir[CONF_PATH];
	char				 dummy_hash[AUTH_HASH_MAX];
	struct workers			*photo;	/* decode, adapt */
	struct create_drafts		*drafts;
	struct assets			*assets;
	struct longpoll			*longpoll;
	const struct route		*routes;	/* every handler's */
	size_t				 nroutes;
	char				 tmp_dir[CONF_PATH + 16];
	char				 chars_dir[CONF_PATH + 16];
	char				 notify_dir[CONF_PATH + 16];
	int64_t				 generation;
	int				 listening;	/* LISTEN is up */
	int				 gen_live;	/* generation is current */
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
	WREQ_DELETE_MESSAGE,
	WREQ_CONFIRM,
	WREQ_PREVIEW_SEND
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
	int			 by_header;	/* the trusted MSISDN header */
	struct store_session	 ses;		/* when signed in */
	int			 url_session;	/* links carry s= */
	char			 pre[STORE_TOKEN_MAX]; /* form cookie */
	char			 cookie[CONF_STR + 128]; /* Set-Cookie */
	char			 form_nul[32];	/* a field that had %00 */

	/* An action (action.c): its input, then its result. */
	enum wreq_action	 act;
	char			 a_msisdn[STORE_MSISDN_MAX];
	char			 a_email[STORE_EMAIL_MAX + 1];
	char			 a_secret[AUTH_SECRET_MAX + 1];
	char			 a_nonce[STORE_TOKEN_MAX]; /* a code's page */
	int64_t			 a_mt;		/* the code's SMS or 0 */
	int			 a_woke;	/* gateways woken */
	int64_t			 a_id;
	struct store_message	*a_msg;
	int			 a_status;	/* 0: to a_location */
	char			 a_notice[160];
	char			 a_voice[64];	/* /send: as chosen, "" default */
	int			 a_preview;	/* /send: a preview, not sent */
	char			 a_location[WREQ_PATH_MAX];
	char			 a_log[STORE_EMAIL_MAX + 160]; /* to log */
};

/* Free wr (after its reply). */
void		 http_free(struct wreq *);
/* A form field, else a query parameter, else NULL. */
const char	*http_param(struct wreq *, const char *name);
/* A non-negative integer parameter, or def if absent or malformed. */
long long	 http_int(struct wreq *, const char *name, long long def,
		    long long max);
/* The value of cookie name in the request, or NULL. */
const char	*http_cookie(struct wreq *, const char *name, char *buf,
		    size_t len);
/*
 * Read the urlencoded form body into wr->form: 0, or the HTTP status
 * to refuse it with and the text for the notice page. A field whose
 * value held %00 is named in wr->form_nul (its value reads cut there).
 */
int		 http_form(struct wreq *, const char **why);

#endif
