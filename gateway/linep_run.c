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
 * The verbs carried out (the run column of gateway/linep_verbs.def).
 * Each runs in the event loop, hands what may block to a pool (the
 * store to the database threads; Argon2id and photos to the CPU
 * threads) and answers in the completion. Store errors are logged and
 * answered "ERR 500 internal error": no internals reach the client.
 */

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <event2/buffer.h>

#include "auth.h"
#include "bucket.h"
#include "character.h"
#include "clock.h"
#include "file.h"
#include "gateway_state.h"
#include "linep.h"
#include "linep_run.h"
#include "log.h"
#include "mask.h"
#include "mask_detect.h"
#include "notify.h"
#include "photo.h"
#include "pool.h"
#include "rand.h"
#include "session.h"
#include "store.h"
#include "store_limit.h"
#include "valid.h"
#include "voice_menu.h"

static void	linep_run_login(struct ses_req *);
static void	linep_run_list(struct ses_req *);
static void	linep_run_send(struct ses_req *);
static void	linep_run_status(struct ses_req *);
static void	linep_run_wait(struct ses_req *);
static void	linep_run_url(struct ses_req *);
static void	linep_run_mask(struct ses_req *);
static void	linep_run_create(struct ses_req *);
static void	linep_run_ping(struct ses_req *);
static void	linep_run_voices(struct ses_req *);
static void	linep_run_help(struct ses_req *);
static void	linep_run_quit(struct ses_req *);

static void (*const linep_run_verb[LINEP_VERB_MAX])(struct ses_req *) = {
#define LINEP_VERB(v, st, nmin, nmax, rest, check, run, usage, sec) \
	[LINEP_VERB_##v] = run,
#include "linep_verbs.def"
#undef LINEP_VERB
};

static const char *linep_run_states[] = {
	"queued", "rendering", "ready", "failed"
};

#define R_FAIL(r, code, ...) do {					\
	(r)->r_code = (code);						\
	snprintf((r)->r_msg, sizeof((r)->r_msg), __VA_ARGS__);		\
} while (0)

/* A store failure: the reason for the log, a plain 500 for the client. */
static void
linep_run_internal(struct ses_req *r, struct store *s, const char *what)
{
	r->r_code = LINEP_ERR_INTERNAL;
	snprintf(r->r_msg, sizeof(r->r_msg), "%s: %s", what,
	    s != NULL ? store_errmsg(s) : "failed");
}

/* Answer r, logging an internal error's reason and hiding it. */
static void
linep_run_finish(struct ses_req *r)
{
	if (r->r_code == LINEP_ERR_RATE)
		log_info(SES_FMT " linep rate-limited verb=%s addr=%s",
		    SES_ARGS(r->r_ses), linep_verbs[r->r_lp.verb].name,
		    r->r_ses->ses_addr);
	if (r->r_code == LINEP_ERR_INTERNAL) {
		log_warnx(SES_FMT " linep internal-error verb=%s reason=\"%s\"",
		    SES_ARGS(r->r_ses), linep_verbs[r->r_lp.verb].name,
		    r->r_msg);
		snprintf(r->r_msg, sizeof(r->r_msg), "internal error");
	}
	session_answer(r);
}

/* Completion of a job that only answers. */
static void
linep_run_answer(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;

	if (session_job_back(r))
		return;
	linep_run_finish(r);
}

/*
 * A job's request back in the loop to go on with, or NULL when there
 * is nothing to go on with: its session went, or it failed (answered).
 */
static struct ses_req *
linep_run_next(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;

	if (session_job_back(r))
		return NULL;
	if (r->r_code != 0) {
		linep_run_finish(r);
		return NULL;
	}
	return r;
}

/* A job's request back in the loop, its failure only logged. */
static struct ses_req *
linep_run_back(struct pool_job *w, const char *verb)
{
	struct ses_req	*r = (struct ses_req *)w;

	if (session_job_back(r))
		return NULL;
	if (r->r_code != 0)
		log_warnx(SES_FMT " linep internal-error verb=%s reason=\"%s\"",
		    SES_ARGS(r->r_ses), verb, r->r_msg);
	return r;
}

static void
linep_run_db(struct ses_req *r, pool_run_fn run, pool_done_fn done)
{
	(void)session_submit(r, r->r_ses->ses_gw->db, run,
	    done != NULL ? done : linep_run_answer);
}

/* Over an account's hourly limit (store_limit.h): 1, answered 429. */
static int
linep_run_over(struct ses_req *r, struct store *s, const char *kind)
{
	int	rv;

	rv = store_limit_account(s, &r->r_ses->ses_gw->conf.limits, kind,
	    r->r_user);
	if (rv == -1)
		linep_run_internal(r, s, "limit");
	else if (rv == 0)
		R_FAIL(r, LINEP_ERR_RATE, "rate limited");
	return rv != 1;
}

void
linep_run(struct ses_req *r)
{
	linep_run_verb[r->r_lp.verb](r);
}

/* PING, HELP, QUIT. */

static void
linep_run_ping(struct ses_req *r)
{
	session_ok(r->r_ses, "PONG");
	session_done(r->r_ses);
}

/*
 * VOICES: the voices SEND's voice=NAME takes (core/talk/voice_menu.h),
 * one "name language description" line each, like LIST.
 */
static void
linep_run_voices(struct ses_req *r)
{
	struct session	*ses = r->r_ses;
	const char	*id;
	char		 line[128];
	size_t		 i;
	int		 n;

	session_ok(ses, "%zu", voice_menu_len);
	for (i = 0; i < voice_menu_len; i++) {
		id = voice_menu[i].id;
		n = snprintf(line, sizeof(line), "%s %.*s %s", id,
		    (int)strcspn(id, "+"), id, voice_menu[i].label);
		session_data(ses, line, (size_t)n);
	}
	session_end(ses);
	session_done(ses);
}

static void
linep_run_help(struct ses_req *r)
{
	struct session	*ses = r->r_ses;
	char		 line[128];
	int		 i, n;

	session_ok(ses, "%d", LINEP_VERB_MAX);
	for (i = 0; i < LINEP_VERB_MAX; i++) {
		n = snprintf(line, sizeof(line), "%s%s%s", linep_verbs[i].name,
		    linep_verbs[i].usage[0] ? " " : "", linep_verbs[i].usage);
		session_data(ses, line, (size_t)n);
	}
	session_end(ses);
	session_done(ses);
}

static void
linep_run_logout_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;

	/* Unknown or expired already: logged out all the same. */
	if (store_login_delete(s, r->r_token) == -1)
		linep_run_internal(r, s, "login delete");
}

static void
linep_run_logout_done(struct pool_job *w)
{
	struct ses_req	*r;
	struct session	*ses;

	if ((r = linep_run_back(w, "QUIT")) == NULL)
		return;
	ses = r->r_ses;
	ses->ses_token[0] = '\0';
	ses->ses_user = 0;
	session_ok(ses, "bye");
	session_close(ses, "quit");
	session_done(ses);
}

static void
linep_run_quit(struct ses_req *r)
{
	struct session	*ses = r->r_ses;

	/* Over HTTP QUIT also ends the login token. */
	if ((ses->ses_flags & SES_F_HTTP) && ses->ses_token[0] != '\0') {
		snprintf(r->r_token, sizeof(r->r_token), "%s", ses->ses_token);
		linep_run_db(r, linep_run_logout_run, linep_run_logout_done);
		return;
	}
	session_ok(ses, "bye");
	session_close(ses, "quit");
	session_done(ses);
}

/* LOGIN: look the user up, verify off the loop, then (HTTP) a token. */

static pthread_once_t	linep_run_dummy_once = PTHREAD_ONCE_INIT;
static char		linep_run_dummy[AUTH_HASH_MAX];

static void
linep_run_dummy_init(void)
{
	/* Unknown numbers cost the same as known ones: no enumeration. */
	if (auth_hash("00000000", AUTH_COST_INTERACTIVE, linep_run_dummy,
	    sizeof(linep_run_dummy)) == -1)
		linep_run_dummy[0] = '\0';
}

static void
linep_run_login_find(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct ses_req		*r = (struct ses_req *)w;
	struct store_user	 u;
	int			 rv;

	/* Counted with wapd's, known number or not (store_limit.h). */
	rv = store_guess_take(s, &r->r_ses->ses_gw->conf.limits,
	    r->r_lp.argv[0], r->r_ses->ses_addr);
	if (rv == 0) {
		R_FAIL(r, LINEP_ERR_RATE, "rate limited");
		return;
	}
	if (rv == 1)
		rv = store_user_by_msisdn(s, r->r_lp.argv[0], &u);
	if (rv == -1) {
		linep_run_internal(r, s, "user lookup");
		return;
	}
	if (rv == 0 && !u.blocked && u.pin_hash[0] != '\0') {
		r->r_user = u.id;
		r->r_verified = u.verified;
		snprintf(r->r_hash, sizeof(r->r_hash), "%s", u.pin_hash);
	}
}

static void
linep_run_login_verify(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;

	(void)s;
	if (r->r_user == 0) {
		pthread_once(&linep_run_dummy_once, linep_run_dummy_init);
		if (linep_run_dummy[0] != '\0')
			(void)auth_verify(linep_run_dummy, r->r_lp.argv[1]);
	} else if (auth_verify(r->r_hash, r->r_lp.argv[1]) == 1) {
		/* Said only to whoever knows the PIN: no enumeration. */
		if (!r->r_verified) {
			r->r_user = 0;
			R_FAIL(r, LINEP_ERR_NOTYOURS, "number not verified");
		}
		return;
	}
	r->r_user = 0;
	R_FAIL(r, LINEP_ERR_LOGIN, "bad msisdn or pin");
}

static void
linep_run_login_token(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;

	/* The right PIN: this pair's guesses are forgotten. */
	if (store_guess_right(s, r->r_lp.argv[0], r->r_ses->ses_addr) != 0)
		linep_run_internal(r, s, "guess count");
	else if ((r->r_ses->ses_flags & SES_F_HTTP) &&
	    store_login_add(s, r->r_user, SERVER_LOGIN_TTL, r->r_token,
	    sizeof(r->r_token)) != 0)
		linep_run_internal(r, s, "login token");
}

static void
linep_run_login_success(struct ses_req *r)
{
	struct session	*ses = r->r_ses;
	char		 q[64];

	ses->ses_user = r->r_user;
	log_info(SES_FMT " linep login user=%" PRId64 " msisdn=%s",
	    SES_ARGS(ses), r->r_user, log_quote(q, sizeof(q),
	    r->r_lp.argv[0]));
	if (ses->ses_flags & SES_F_HTTP) {
		snprintf(ses->ses_token, sizeof(ses->ses_token), "%s",
		    r->r_token);
		snprintf(r->r_msg, sizeof(r->r_msg), "%s", r->r_token);
	}
	session_answer(r);
}

static void
linep_run_login_ok(struct pool_job *w)
{
	struct ses_req	*r;

	if ((r = linep_run_next(w)) != NULL)
		linep_run_login_success(r);
}

static void
linep_run_login_verified(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;
	struct session	*ses = r->r_ses;
	char		 q[64];

	if (session_job_back(r))
		return;
	if (r->r_code == LINEP_ERR_LOGIN)
		log_info(SES_FMT " linep login-failed msisdn=%s addr=%s",
		    SES_ARGS(ses), log_quote(q, sizeof(q), r->r_lp.argv[0]),
		    ses->ses_addr);
	if (r->r_code != 0)
		linep_run_finish(r);
	else
		linep_run_db(r, linep_run_login_token, linep_run_login_ok);
}

static void
linep_run_login_found(struct pool_job *w)
{
	struct ses_req	*r;

	/* A refused guess (429) leaves the session as it was. */
	if ((r = linep_run_next(w)) != NULL) {
		r->r_ses->ses_user = 0;
		(void)session_submit(r, r->r_ses->ses_gw->cpu,
		    linep_run_login_verify, linep_run_login_verified);
	}
}

static void
linep_run_login(struct ses_req *r)
{
	/* Guesses are counted in the store, before any Argon2id is spent. */
	r->r_verified = 0;
	linep_run_db(r, linep_run_login_find, linep_run_login_found);
}

/* HTTP: the user of X-LM-Token. */

static void
linep_run_token_find(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;
	int		 rv;

	rv = store_login_get(s, r->r_token, &r->r_user);
	if (rv == -1)
		linep_run_internal(r, s, "login get");
	if (rv != 0)
		r->r_user = 0;
}

static void
linep_run_token_found(struct pool_job *w)
{
	struct ses_req	*r;
	struct session	*ses;

	if ((r = linep_run_back(w, "token")) == NULL)
		return;
	ses = r->r_ses;
	/* An unknown or expired token reads as not logged in: 401 later. */
	if (r->r_user != 0) {
		ses->ses_user = r->r_user;
		snprintf(ses->ses_token, sizeof(ses->ses_token), "%s",
		    r->r_token);
	}
	session_done(ses);
}

void
linep_run_http_token(struct session *ses, const char *token)
{
	struct ses_req	*r;
	const char	*why;

	if (strlen(token) >= STORE_TOKEN_MAX || !valid_id(token, &why) ||
	    (r = session_req_new(ses)) == NULL) {
		session_done(ses);
		return;
	}
	snprintf(r->r_token, sizeof(r->r_token), "%s", token);
	ses->ses_req = r;
	linep_run_db(r, linep_run_token_find, linep_run_token_found);
}

/* LIST. */

struct linep_run_list_arg {
	struct evbuffer	*out;
	int		 n;
};

static int
linep_run_list_one(void *arg, const struct store_character *c)
{
	struct linep_run_list_arg	*la = arg;
	char				 line[STORE_NAME_MAX + 32];
	char				 buf[sizeof(line) + 4];
	int				 n;

	n = snprintf(line, sizeof(line), "%" PRId64 " %s", c->id, c->name);
	evbuffer_add(la->out, buf, linep_stuff(line, (size_t)n, buf,
	    sizeof(buf)));
	la->n++;
	return 0;
}

static void
linep_run_list_run(struct pool_job *w, void *ctx)
{
	struct store			*s = ctx;
	struct ses_req			*r = (struct ses_req *)w;
	struct linep_run_list_arg	 la;

	if ((la.out = evbuffer_new()) == NULL) {
		linep_run_internal(r, NULL, "out of memory");
		return;
	}
	la.n = 0;
	if (store_character_list(s, r->r_user, 0, LINEP_LIST_MAX,
	    linep_run_list_one, &la) != 0) {
		evbuffer_free(la.out);
		linep_run_internal(r, s, "character list");
		return;
	}
	evbuffer_add(la.out, ".\r\n", 3);
	r->r_out = la.out;
	snprintf(r->r_msg, sizeof(r->r_msg), "%d", la.n);
}

static void
linep_run_list(struct ses_req *r)
{
	/* Own and public ones; before LOGIN (user 0) public ones only. */
	r->r_user = r->r_ses->ses_user;
	linep_run_db(r, linep_run_list_run, NULL);
}

/* SEND. */

/* A character id of this store: decimal digits; 0 if it is not one. */
static int64_t
linep_run_char_id(const char *s)
{
	size_t	n = strlen(s);

	if (n == 0 || n > 18 || strspn(s, "0123456789") != n)
		return 0;
	return (int64_t)strtoll(s, NULL, 10);
}

static void
linep_run_send_run(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct ses_req		*r = (struct ses_req *)w;
	struct store_character	 c;
	struct store_message	 m;
	struct store_delivery	 d;
	int64_t			 id = linep_run_char_id(r->r_lp.argv[0]);
	char			 err[256];
	int			 rv;

	if (linep_run_over(r, s, "send"))
		return;
	rv = id == 0 ? STORE_NOTFOUND : store_character_get(s, id, &c);
	if (rv == STORE_NOTFOUND) {
		R_FAIL(r, LINEP_ERR_NOTFOUND, "no such character");
		return;
	}
	if (rv != 0) {
		linep_run_internal(r, s, "character get");
		return;
	}
	if (!c.public && c.owner != r->r_user) {
		R_FAIL(r, LINEP_ERR_NOTYOURS, "not your character");
		return;
	}
	memset(&m, 0, sizeof(m));
	memset(&d, 0, sizeof(d));
	m.sender = r->r_user;
	m.character = id;
	snprintf(m.recipient, sizeof(m.recipient), "%s", r->r_lp.argv[1]);
	snprintf(m.text, sizeof(m.text), "%s", r->r_lp.text);
	/* "=NAME" from voice=NAME; else the character's, or default-voice. */
	snprintf(m.voice, sizeof(m.voice), "%.*s", (int)sizeof(m.voice) - 1,
	    r->r_aux[0] == '=' ? r->r_aux + 1 : c.voice[0] != '\0' ? c.voice :
	    r->r_aux);
	switch (r->r_lp.rcpt) {
	case LINEP_RCPT_LINK:
		snprintf(d.channel, sizeof(d.channel), "link");
		break;
	case LINEP_RCPT_MSISDN:
		snprintf(d.channel, sizeof(d.channel), "%s", r->r_channel);
		snprintf(d.address, sizeof(d.address), "%s", r->r_lp.argv[1]);
		break;
	case LINEP_RCPT_EMAIL:
		snprintf(d.channel, sizeof(d.channel), "email");
		snprintf(d.address, sizeof(d.address), "%s", r->r_lp.argv[1]);
		break;
	}
	/* #6 2 and DESIGN 5: durable before the client hears OK. */
	if (store_message_submit(s, &m, &d, 1) != 0) {
		linep_run_internal(r, s, "message submit");
		return;
	}
	snprintf(r->r_msg, sizeof(r->r_msg), "%s", m.token);
	/* Wake the render pool now rather than at its next poll. */
	(void)notify_post(r->r_ses->ses_gw->notify_dir, m.token, err,
	    sizeof(err));
}

static void
linep_run_send_done(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;

	if (r->r_code == 0 && !(r->r_ses->ses_flags & SES_F_DEAD))
		log_info(SES_FMT " linep send message=%s character=%s "
		    "channel=%s", SES_ARGS(r->r_ses), r->r_msg,
		    r->r_lp.argv[0], r->r_lp.rcpt == LINEP_RCPT_LINK ? "link" :
		    r->r_lp.rcpt == LINEP_RCPT_EMAIL ? "email" : r->r_channel);
	linep_run_answer(w);
}

static void
linep_run_send(struct ses_req *r)
{
	struct session	*ses = r->r_ses;
	struct gateway	*gw = ses->ses_gw;
	const char	*dev = gw->conf.gateway.default_device;

	r->r_user = ses->ses_user;
	/* SEND voice=NAME (checked by the parser) as "=NAME", or
	   default-voice for a character without its own. */
	snprintf(r->r_aux, sizeof(r->r_aux), "%s%s", r->r_lp.voice != NULL ?
	    "=" : "", r->r_lp.voice != NULL ? r->r_lp.voice :
	    gw->conf.render.default_voice);
	/* default-device: a link by SMS, a GIF by WAP Push, a 3GP by MMS. */
	snprintf(r->r_channel, sizeof(r->r_channel), "%s",
	    strcmp(dev, "gif") == 0 ? "wappush" : strcmp(dev, "3gp") == 0 ?
	    "mms" : "sms");
	linep_run_db(r, linep_run_send_run, linep_run_send_done);
}

/* STATUS, WAIT, URL. */

static void
linep_run_url_of(const struct ses_req *r, const char *token,
    enum linep_media k, char *buf, size_t len)
{
	size_t	n = strlen(r->r_aux);

	/* base-url without its last "/": every URL starts with it. */
	while (n > 0 && r->r_aux[n - 1] == '/')
		n--;
	snprintf(buf, len, "%.*s/m/%s%s%s", (int)n, r->r_aux, token,
	    k == LINEP_MEDIA_PAGE ? "" : ".", linep_media_ext(k));
}

struct linep_run_status_arg {
	char	*buf;
	size_t	 len, off;
};

static int
linep_run_status_dlv(void *arg, const struct store_delivery *d)
{
	struct linep_run_status_arg	*sa = arg;
	int				 n;

	if (sa->off >= sa->len)
		return 1;
	n = snprintf(sa->buf + sa->off, sa->len - sa->off,
	    " delivery=%s:%s", d->channel, d->state);
	if (n > 0)
		sa->off += (size_t)n;
	if (sa->off >= sa->len) {
		/* Cut at the last whole field. */
		sa->buf[sa->off - (size_t)n] = '\0';
		sa->off = sa->len;
		return 1;
	}
	return 0;
}

static void
linep_run_status_run(struct pool_job *w, void *ctx)
{
	struct store			*s = ctx;
	struct ses_req			*r = (struct ses_req *)w;
	struct store_message		*m;
	struct linep_run_status_arg	 sa;
	char				 url[CONF_STR + 64], q[200];
	int				 rv, pct;

	if ((m = malloc(sizeof(*m))) == NULL) {
		linep_run_internal(r, NULL, "out of memory");
		return;
	}
	rv = store_message_get(s, r->r_lp.argv[0], m);
	if (rv == STORE_NOTFOUND)
		R_FAIL(r, LINEP_ERR_NOTFOUND, "no such message");
	else if (rv != 0)
		linep_run_internal(r, s, "message get");
	if (rv != 0) {
		free(m);
		return;
	}
	if ((unsigned)m->state > STORE_MSG_FAILED)
		m->state = STORE_MSG_FAILED;
	pct = m->state == STORE_MSG_READY ? 100 : m->progress < 0 ? 0 :
	    m->progress > 100 ? 100 : m->progress;
	r->r_final = m->state == STORE_MSG_READY ||
	    m->state == STORE_MSG_FAILED;
	sa.buf = r->r_msg;
	sa.len = sizeof(r->r_msg);
	sa.off = (size_t)snprintf(r->r_msg, sizeof(r->r_msg), "%s %d",
	    linep_run_states[m->state], pct);
	if (m->state == STORE_MSG_READY) {
		linep_run_url_of(r, m->token, LINEP_MEDIA_PAGE, url,
		    sizeof(url));
		sa.off += (size_t)snprintf(r->r_msg + sa.off,
		    sizeof(r->r_msg) - sa.off, " %s", url);
	}
	if (m->state == STORE_MSG_FAILED && m->reason[0] != '\0')
		sa.off += (size_t)snprintf(r->r_msg + sa.off,
		    sizeof(r->r_msg) - sa.off, " reason=%s",
		    log_quote(q, sizeof(q), m->reason));
	if (sa.off < sa.len && store_delivery_list(s, m->id,
	    linep_run_status_dlv, &sa) != 0)
		linep_run_internal(r, s, "delivery list");
	free(m);
}

static void
linep_run_status(struct ses_req *r)
{
	snprintf(r->r_aux, sizeof(r->r_aux), "%s",
	    r->r_ses->ses_gw->conf.base_url);
	linep_run_db(r, linep_run_status_run, NULL);
}

static void	linep_run_wait_check(struct ses_req *);

static void
linep_run_wait_done(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;
	struct session	*ses = r->r_ses;

	if (session_job_back(r))
		return;
	/* Answer once final, out of time, or the daemon stops. */
	if (r->r_code != 0 || r->r_final || clock_mono_ms() >=
	    ses->ses_deadline || (ses->ses_flags & SES_F_STOP)) {
		linep_run_finish(r);
		return;
	}
	r->r_next = linep_run_wait_check;
	session_park(ses, ses->ses_deadline);
}

static void
linep_run_wait_check(struct ses_req *r)
{
	r->r_code = 0;
	r->r_msg[0] = '\0';
	linep_run_db(r, linep_run_status_run, linep_run_wait_done);
}

static void
linep_run_wait(struct ses_req *r)
{
	r->r_ses->ses_deadline = clock_mono_ms() + r->r_lp.seconds * 1000L;
	snprintf(r->r_aux, sizeof(r->r_aux), "%s",
	    r->r_ses->ses_gw->conf.base_url);
	linep_run_wait_check(r);
}

/*
 * URL <id> 3d: the character's model at its hash, the FAP stream and
 * the Opus speech, on one line (livemail-protocol(7)).
 */
static void
linep_run_url_3d(struct ses_req *r, struct store *s,
    const struct store_message *m)
{
	struct store_media	md;
	char			model[STORE_TOKEN_MAX];
	size_t			n = strlen(r->r_aux);

	if (store_media_stat(s, 0, m->character, "glb", &md) != 0) {
		R_FAIL(r, LINEP_ERR_NOTREADY, "no 3D model");
		return;
	}
	snprintf(model, sizeof(model), "%s", md.etag);
	if (store_media_stat(s, m->id, 0, "fba", &md) != 0 ||
	    store_media_stat(s, m->id, 0, "ogg", &md) != 0) {
		R_FAIL(r, LINEP_ERR_NOTREADY, "no 3D media");
		return;
	}
	while (n > 0 && r->r_aux[n - 1] == '/')
		n--;
	snprintf(r->r_msg, sizeof(r->r_msg), "%.*s/g/%s.glb %.*s/m/%s.fba "
	    "%.*s/m/%s.ogg", (int)n, r->r_aux, model, (int)n, r->r_aux,
	    m->token, (int)n, r->r_aux, m->token);
}

static void
linep_run_url_run(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct ses_req		*r = (struct ses_req *)w;
	struct store_message	*m;
	int			 rv;

	if ((m = malloc(sizeof(*m))) == NULL) {
		linep_run_internal(r, NULL, "out of memory");
		return;
	}
	rv = store_message_get(s, r->r_lp.argv[0], m);
	if (rv == STORE_NOTFOUND)
		R_FAIL(r, LINEP_ERR_NOTFOUND, "no such message");
	else if (rv != 0)
		linep_run_internal(r, s, "message get");
	else if (m->state != STORE_MSG_READY)
		R_FAIL(r, LINEP_ERR_NOTREADY, "not ready");
	else if (r->r_lp.media == LINEP_MEDIA_3D)
		linep_run_url_3d(r, s, m);
	else
		linep_run_url_of(r, m->token, r->r_lp.media, r->r_msg,
		    sizeof(r->r_msg));
	free(m);
}

static void
linep_run_url(struct ses_req *r)
{
	snprintf(r->r_aux, sizeof(r->r_aux), "%s",
	    r->r_ses->ses_gw->conf.base_url);
	linep_run_db(r, linep_run_url_run, NULL);
}

/* MASK and CREATE: the photo is read by the session first. */

static int
linep_run_decode(struct ses_req *r, struct image *rgb)
{
	const void	*buf;
	size_t		 len = evbuffer_get_length(r->r_photo);
	char		 err[256];
	int		 rv;

	buf = evbuffer_pullup(r->r_photo, -1);
	rv = photo_decode(buf, len, rgb, NULL, err, sizeof(err));
	if (rv == PHOTO_ERR_INPUT)
		R_FAIL(r, LINEP_ERR_SYNTAX, "photo: %s", err);
	else if (rv != PHOTO_OK)
		R_FAIL(r, LINEP_ERR_INTERNAL, "photo decode: %s", err);
	/* The bytes are no longer needed: free them early. */
	evbuffer_drain(r->r_photo, len);
	return rv == PHOTO_OK ? 0 : -1;
}

static void
linep_run_mask_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;
	struct image	 rgb;
	struct mask	 m;
	double		 conf;
	int		 found;

	(void)s;
	memset(&rgb, 0, sizeof(rgb));
	if (linep_run_decode(r, &rgb) == -1)
		return;
	/*
	 * A guess for the phone to show and the user to correct, from the
	 * landmark model (in this worker: the model loads once, lazily).
	 * No face found: the generic face, and the reply says so.
	 */
	found = mask_detect_conf(&rgb, &m, &conf) == 1;
	image_free(&rgb);
	if (linep_mask_format(&m, found, conf, r->r_msg,
	    sizeof(r->r_msg)) == -1)
		linep_run_internal(r, NULL, "points format");
}

static void
linep_run_mask_photo(struct ses_req *r)
{
	(void)session_submit(r, r->r_ses->ses_gw->cpu, linep_run_mask_run,
	    linep_run_answer);
}

static void
linep_run_mask(struct ses_req *r)
{
	session_body(r, linep_run_mask_photo);
}

/*
 * Adapt the face into a fresh folder (core/face/character.h), named by a
 * random token until the store gives the character its id.
 */
static void
linep_run_create_run(struct pool_job *w, void *ctx)
{
	struct store	*s = ctx;
	struct ses_req	*r = (struct ses_req *)w;
	const void	*photo;
	size_t		 len = evbuffer_get_length(r->r_photo);
	char		 err[512], mtext[MASK_FORMAT_MAX];
	char		 generic[PATH_MAX], tok[RAND_TOKEN_LEN + 1];
	int		 n, rv;

	(void)s;
	if (linep_points_parse(r->r_points, strlen(r->r_points), &r->r_mask,
	    err, sizeof(err)) == -1) {
		R_FAIL(r, LINEP_ERR_SYNTAX, "%s", err);
		return;
	}
	if ((n = mask_format(&r->r_mask, mtext, sizeof(mtext))) == -1) {
		R_FAIL(r, LINEP_ERR_SYNTAX, "points out of range");
		return;
	}
	if (rand_token(tok, sizeof(tok)) == -1 ||
	    asprintf(&r->r_tmp, "%s/.new-%s", r->r_dir, tok) == -1) {
		r->r_tmp = NULL;
		linep_run_internal(r, NULL, "out of memory");
		return;
	}
	if (mkdir(r->r_dir, 0750) == -1 && errno != EEXIST) {
		R_FAIL(r, LINEP_ERR_INTERNAL, "%s: %s", r->r_dir,
		    strerror(errno));
		return;
	}
	photo = evbuffer_pullup(r->r_photo, -1);
	character_generic_path(generic, sizeof(generic));
	rv = character_build(photo, len, mtext, (size_t)n, generic, r->r_tmp,
	    NULL, err, sizeof(err));
	evbuffer_drain(r->r_photo, len);
	if (rv == CHARACTER_EPHOTO)
		R_FAIL(r, LINEP_ERR_SYNTAX, "photo: %s", err);
	else if (rv == CHARACTER_EMASK)
		R_FAIL(r, LINEP_ERR_SYNTAX, "%s", err);
	else if (rv != 0)
		R_FAIL(r, LINEP_ERR_INTERNAL, "character build: %s", err);
	if (rv != 0)
		file_rmdir(r->r_tmp);
}

/* Keep the stored preview (for lists) as livemail character add does. */
static int
linep_run_preview(struct store *s, int64_t id, const char *dir)
{
	struct stat	 st;
	char		 path[PATH_MAX];
	uint8_t		*buf;
	int		 fd, rv = -1;

	if ((size_t)snprintf(path, sizeof(path), "%s/preview.gif", dir) >=
	    sizeof(path) || (fd = open(path, O_RDONLY | O_CLOEXEC)) == -1)
		return -1;
	if (fstat(fd, &st) == 0 && st.st_size > 0 && st.st_size < 1048576 &&
	    (buf = malloc((size_t)st.st_size)) != NULL) {
		if (read(fd, buf, (size_t)st.st_size) == st.st_size)
			rv = store_media_put(s, 0, id, "preview", "image/gif",
			    buf, (size_t)st.st_size) == 0 ? 0 : -1;
		free(buf);
	}
	close(fd);
	return rv;
}

static void
linep_run_create_store(struct pool_job *w, void *ctx)
{
	struct store		*s = ctx;
	struct ses_req		*r = (struct ses_req *)w;
	struct store_character	 c;
	char			 model[STORE_PATH_MAX], dir[PATH_MAX];

	memset(&c, 0, sizeof(c));
	c.owner = r->r_user;
	snprintf(c.name, sizeof(c.name), "%s", r->r_lp.argv[0]);
	if (mask_format(&r->r_mask, c.mask, sizeof(c.mask)) == -1) {
		linep_run_internal(r, NULL, "mask too long for the store");
		file_rmdir(r->r_tmp);
		return;
	}
	/* Its own voice from CREATE voice=NAME (checked by the parser);
	   without it, default-voice. */
	if (store_character_add(s, &c) != 0 || (r->r_lp.voice != NULL &&
	    store_character_set_voice(s, c.id, r->r_lp.voice) != 0)) {
		linep_run_internal(r, s, "character add");
		if (c.id != 0)
			(void)store_character_delete(s, c.id, c.owner);
		file_rmdir(r->r_tmp);
		return;
	}
	/* DATA/characters/<id>, as livemail character add makes it. */
	snprintf(model, sizeof(model), "characters/%" PRId64, c.id);
	snprintf(dir, sizeof(dir), "%s/%" PRId64, r->r_dir, c.id);
	if (rename(r->r_tmp, dir) == -1) {
		R_FAIL(r, LINEP_ERR_INTERNAL, "rename: %s", strerror(errno));
		(void)store_character_delete(s, c.id, c.owner);
		file_rmdir(r->r_tmp);
		return;
	}
	if (linep_run_preview(s, c.id, dir) == -1 ||
	    store_media_put_files(s, c.id, dir, character_files) != 0 ||
	    store_character_set_model(s, c.id, model, c.mask) != 0) {
		linep_run_internal(r, s, "character media");
		(void)store_character_delete(s, c.id, c.owner);
		file_rmdir(dir);
		return;
	}
	snprintf(r->r_msg, sizeof(r->r_msg), "%" PRId64, c.id);
}

static void
linep_run_create_done(struct pool_job *w)
{
	struct ses_req	*r = (struct ses_req *)w;

	if (r->r_code == 0 && !(r->r_ses->ses_flags & SES_F_DEAD))
		log_info(SES_FMT " linep create character=%s voice=%s",
		    SES_ARGS(r->r_ses), r->r_msg, r->r_lp.voice != NULL ?
		    r->r_lp.voice : "default");
	linep_run_answer(w);
}

static void
linep_run_create_checked(struct pool_job *w)
{
	struct ses_req	*r;

	if ((r = linep_run_next(w)) != NULL)
		linep_run_db(r, linep_run_create_store, linep_run_create_done);
}

static void
linep_run_create_limit(struct pool_job *w, void *ctx)
{
	/* Counted as the web's new characters, before any work is done. */
	(void)linep_run_over((struct ses_req *)w, ctx, "character");
}

static void
linep_run_create_allowed(struct pool_job *w)
{
	struct ses_req	*r;

	if ((r = linep_run_next(w)) != NULL)
		(void)session_submit(r, r->r_ses->ses_gw->cpu,
		    linep_run_create_run, linep_run_create_checked);
}

static void
linep_run_create_photo(struct ses_req *r)
{
	linep_run_db(r, linep_run_create_limit, linep_run_create_allowed);
}

static void
linep_run_create(struct ses_req *r)
{
	r->r_user = r->r_ses->ses_user;
	if (asprintf(&r->r_dir, "%s/characters",
	    r->r_ses->ses_gw->conf.data_dir) == -1) {
		r->r_dir = NULL;
		r->r_discard = 1;
		R_FAIL(r, LINEP_ERR_INTERNAL, "internal error");
	}
	session_body(r, linep_run_create_photo);
}

/* WAIT's poll. */

struct linep_run_poll_job {
	struct pool_job		 w;
	struct gateway		*gw;
	size_t			 n;
	char			(*tok)[STORE_TOKEN_MAX];
	unsigned char		*final;
};

static void
linep_run_poll_run(struct pool_job *w, void *ctx)
{
	struct store			*s = ctx;
	struct linep_run_poll_job	*pj = (struct linep_run_poll_job *)w;
	struct store_message		*m;
	size_t				 i;

	if ((m = malloc(sizeof(*m))) == NULL)
		return;
	for (i = 0; i < pj->n; i++)
		pj->final[i] = store_message_get(s, pj->tok[i], m) != 0 ||
		    m->state == STORE_MSG_READY || m->state == STORE_MSG_FAILED;
	free(m);
}

static void
linep_run_poll_done(struct pool_job *w)
{
	struct linep_run_poll_job	*pj = (struct linep_run_poll_job *)w;
	size_t				 i;

	pj->gw->polling = 0;
	for (i = 0; i < pj->n; i++)
		if (pj->final[i])
			session_wake(pj->gw, pj->tok[i]);
	free(pj->tok);
	free(pj->final);
	free(pj);
}

void
linep_run_poll(struct gateway *gw)
{
	struct linep_run_poll_job	*pj;
	struct session			*ses;
	size_t				 n = 0;

	if (gw->polling || gw->finished)
		return;
	TAILQ_FOREACH(ses, &gw->waiters, ses_wait)
		n++;
	if (n == 0 || (pj = calloc(1, sizeof(*pj))) == NULL)
		return;
	pj->gw = gw;
	if ((pj->tok = calloc(n, sizeof(*pj->tok))) == NULL ||
	    (pj->final = calloc(n, 1)) == NULL) {
		free(pj->tok);
		free(pj);
		return;
	}
	TAILQ_FOREACH(ses, &gw->waiters, ses_wait)
		snprintf(pj->tok[pj->n++], STORE_TOKEN_MAX, "%s",
		    ses->ses_req->r_lp.argv[0]);
	if (pool_submit(gw->db, &pj->w, linep_run_poll_run,
	    linep_run_poll_done) == -1) {
		free(pj->tok);
		free(pj->final);
		free(pj);
		return;
	}
	gw->polling = 1;
}
