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
 * A character from a phone's MMS: the MMSC's MM7 DeliverReq (23.140
 * §8.7.3) to /mm7 carries a photo; the sender's account (the MMSC
 * vouches for the number, as for an SMS MO) gets a character with the
 * automatic mask, and an SMS reply with its link. The store is read
 * on its thread, the photo decoded and adapted on the CPU pool, and the
 * character and its reply commit together before the DeliverRsp.
 */

#include <sys/stat.h>

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/http.h>

#include "character.h"
#include "err.h"
#include "file.h"
#include "gateway_state.h"
#include "image.h"
#include "log.h"
#include "mask.h"
#include "mask_detect.h"
#include "mm7.h"
#include "mmsmo.h"
#include "mo.h"
#include "photo.h"
#include "pool.h"
#include "rand.h"
#include "store.h"
#include "store_limit.h"
#include "valid.h"
#include "wbuf.h"

/*
 * MMS in the works at once (each holds its photo, up to 4 MB): more get
 * 3000 at once, and the MMSC sends them again later.
 */
#define MMSMO_INFLIGHT_MAX	8

static int	mmsmo_inflight;		/* one gateway a process */

enum mmsmo_stage {
	MMSMO_CHECK,		/* db: the sender, the block list, the limit */
	MMSMO_BUILD,		/* cpu: decode, find the face, adapt */
	MMSMO_STORE		/* db: the character and the reply */
};

struct mmsmo_job {
	struct pool_job		 w;		/* first: w is the job */
	struct gateway		*gw;
	struct evhttp_request	*req;
	void			(*kick)(struct gateway *);
	enum mmsmo_stage	 stage;
	struct mm7_deliver	 d;
	int			 too_big;	/* the image was over the cap */
	char			 from[STORE_MSISDN_MAX];
	char			 name[STORE_NAME_MAX];
	int64_t			 user;
	int			 quiet;		/* STOPped: no reply */
	int			 built;		/* tmp holds the character */
	int			 code;		/* the DeliverRsp's */
	struct mask		 mask;
	char			 dir[CONF_PATH + 16];	/* DATA/characters */
	char			 tmp[CONF_PATH + 64];
	char			 reply[MO_REPLY_MAX + 1];
	char			 why[256];	/* for the log */
	int64_t			 id, mt;
};

static void	mmsmo_done(struct pool_job *);

static void
mmsmo_answer(struct evhttp_request *req, const char *tid, const char *ns,
    int code, const char *text)
{
	struct wbuf	 b;
	struct evbuffer	*eb = evbuffer_new();
	char		 err[256];

	wbuf_init(&b);
	if (eb == NULL || mm7_deliver_rsp(tid, ns, code, text, &b, err,
	    sizeof(err)) == -1 || wbuf_failed(&b)) {
		wbuf_free(&b);
		if (eb != NULL)
			evbuffer_free(eb);
		evhttp_send_error(req, 500, "Internal Server Error");
		return;
	}
	evhttp_add_header(evhttp_request_get_output_headers(req),
	    "Content-Type", "text/xml; charset=\"utf-8\"");
	evbuffer_add(eb, b.data, b.len);
	evhttp_send_reply(req, code >= 2000 ? 500 : 200, code >= 2000 ?
	    "Internal Server Error" : "OK", eb);
	evbuffer_free(eb);
	wbuf_free(&b);
}

static void __attribute__((format(printf, 2, 3)))
mmsmo_reply(struct mmsmo_job *j, const char *fmt, ...)
{
	va_list	ap;

	va_start(ap, fmt);
	(void)err_vset(j->reply, sizeof(j->reply), fmt, ap);
	va_end(ap);
}

/* On the store's thread: may this sender make a character now? */
static void
mmsmo_check(struct mmsmo_job *j, struct store *s)
{
	const struct conf	*cf = &j->gw->conf;
	struct store_user	 u;
	int			 rv;

	/* A STOPped number gets nothing, as for an SMS MO. */
	if ((rv = store_block_get(s, j->from)) != 0) {
		j->quiet = rv == 1;
		j->code = rv == 1 ? 1000 : 3000;
		return;
	}
	/* The MMSC vouches for the number: it is the account. */
	if ((rv = store_user_by_msisdn(s, j->from, &u)) == STORE_NOTFOUND)
		rv = store_user_add(s, j->from, NULL, "", "", &j->user);
	else if (rv == 0 && u.blocked) {
		mmsmo_reply(j, "This number may not make LiveMail "
		    "characters.");
		return;
	} else if (rv == 0)
		j->user = u.id;
	if (rv != 0 || store_user_proved(s, j->from) == -1) {
		j->code = 3000;
		snprintf(j->why, sizeof(j->why), "%s", store_errmsg(s));
		return;
	}
	if (j->d.photo == NULL) {
		if (j->too_big)
			mmsmo_reply(j, "LiveMail: that photo is over %zu kB; "
			    "send a smaller one.", j->gw->limits.max_photo /
			    1024);
		else
			mmsmo_reply(j, "LiveMail: send a photo of a face (JPEG, "
			    "PNG or GIF) by MMS to make a character.");
		return;
	}
	if ((rv = store_limit_account(s, &cf->limits, "character",
	    j->user)) != 1) {
		if (rv == 0)
			mmsmo_reply(j, "LiveMail: that is enough new characters "
			    "for this hour.");
		else
			j->code = 3000;
		return;
	}
	j->stage = MMSMO_BUILD;
}

/*
 * No face found: the photo, re-encoded without its metadata, waits as
 * DATA/tmp/mms-USER-TOKEN.jpg for its owner's phone to place the points
 * (livemail-wapd(8), /create/mms/TOKEN), and the SMS carries that link.
 */
static void
mmsmo_draft(struct mmsmo_job *j, const struct image *rgb)
{
	const struct conf	*cf = &j->gw->conf;
	uint8_t			*jpg = NULL;
	size_t			 len = 0;
	char			 tok[STORE_TOKEN_MAX], path[CONF_PATH + 96];
	char			 err[256], dir[CONF_PATH + 16];
	FILE			*fp;
	int			 ok = 0;

	snprintf(dir, sizeof(dir), "%s/tmp", cf->data_dir);
	if (rand_token(tok, sizeof(tok)) == 0 && (mkdir(dir, 0700) == 0 ||
	    errno == EEXIST) && photo_encode_jpeg(rgb, 92, &jpg, &len, err,
	    sizeof(err)) == PHOTO_OK) {
		snprintf(path, sizeof(path), "%s/mms-%" PRId64 "-%s.jpg", dir,
		    j->user, tok);
		if ((fp = fopen(path, "wx")) != NULL) {
			ok = fwrite(jpg, 1, len, fp) == len;
			if (fclose(fp) != 0 || !ok) {
				ok = 0;
				(void)unlink(path);
			}
		}
	}
	free(jpg);
	if (ok)
		mmsmo_reply(j, "LiveMail: no face found in your photo, place "
		    "the points: %s/create/mms/%s", cf->base_url, tok);
	else
		mmsmo_reply(j, "LiveMail: no face found in your photo, place "
		    "the points: %s/create", cf->base_url);
}

/* On the CPU pool: the photo, its face, the adapted character. */
static void
mmsmo_build(struct mmsmo_job *j)
{
	struct image		 rgb;
	char			 err[512], mtext[MASK_FORMAT_MAX];
	char			 generic[PATH_MAX], tok[STORE_TOKEN_MAX];
	int			 rv, n;

	memset(&rgb, 0, sizeof(rgb));
	rv = photo_decode(j->d.photo, j->d.photo_len, &rgb, NULL, err,
	    sizeof(err));
	if (rv != PHOTO_OK) {
		if (rv == PHOTO_ERR_INPUT)
			mmsmo_reply(j, "LiveMail: that photo cannot be used: "
			    "%s.", err);
		else
			j->code = 3000;
		return;
	}
	rv = mask_detect(&rgb, &j->mask);
	if (rv != 1) {
		/* Never a generic face in silence: the user places them. */
		mmsmo_draft(j, &rgb);
		image_free(&rgb);
		return;
	}
	image_free(&rgb);
	if ((n = mask_format(&j->mask, mtext, sizeof(mtext))) == -1 ||
	    rand_token(tok, sizeof(tok)) == -1 || (mkdir(j->dir, 0750) == -1 &&
	    errno != EEXIST)) {
		j->code = 3000;
		snprintf(j->why, sizeof(j->why), "cannot prepare %.200s",
		    j->dir);
		return;
	}
	snprintf(j->tmp, sizeof(j->tmp), "%s/.new-%s", j->dir, tok);
	character_generic_path(generic, sizeof(generic));
	rv = character_build(j->d.photo, j->d.photo_len, mtext, (size_t)n,
	    generic, j->tmp, NULL, err, sizeof(err));
	if (rv == 0) {
		j->built = 1;
		j->stage = MMSMO_STORE;
		return;
	}
	file_rmdir(j->tmp);
	if (rv == CHARACTER_EPHOTO || rv == CHARACTER_EMASK)
		mmsmo_reply(j, "LiveMail: that photo cannot be used: %s.",
		    err);
	else {
		j->code = 3000;
		snprintf(j->why, sizeof(j->why), "character build: %.200s",
		    err);
	}
}

/* Keep preview.gif in the store for the lists (as linep and the CLI). */
static int
mmsmo_preview(struct store *s, int64_t id, const char *dir)
{
	char	path[PATH_MAX], err[64], *buf;
	size_t	len;
	int	rv;

	if ((size_t)snprintf(path, sizeof(path), "%s/preview.gif", dir) >=
	    sizeof(path) || file_read(path, 1024 * 1024, &buf, &len, err, sizeof(err)) == -1)
		return -1;
	rv = store_media_put(s, 0, id, "preview", "image/gif", buf, len);
	free(buf);
	return rv == 0 ? 0 : -1;
}

/* On the store's thread: the character (if built) and the reply. */
static void
mmsmo_store(struct mmsmo_job *j, struct store *s)
{
	struct store_character	 c;
	struct store_mt		 mt;
	char			 dir[PATH_MAX], model[STORE_PATH_MAX];

	if (store_tx_begin(s) == -1)
		goto fail;
	if (j->built) {
		memset(&c, 0, sizeof(c));
		c.owner = j->user;
		snprintf(c.name, sizeof(c.name), "%s", j->name);
		if (mask_format(&j->mask, c.mask, sizeof(c.mask)) == -1 ||
		    store_character_add(s, &c) != 0)
			goto rollback;
		snprintf(model, sizeof(model), "characters/%" PRId64, c.id);
		snprintf(dir, sizeof(dir), "%s/%" PRId64, j->dir, c.id);
		if (store_character_set_model(s, c.id, model, c.mask) != 0 ||
		    rename(j->tmp, dir) == -1)
			goto rollback;
		j->built = 0;
		if (mmsmo_preview(s, c.id, dir) == -1)
			goto rollback_dir;
		j->id = c.id;
		mmsmo_reply(j, "LiveMail: your character %s is ready (number "
		    "%" PRId64 "): %s/compose?c=%" PRId64, c.name, c.id,
		    j->gw->conf.base_url, c.id);
	}
	if (!j->quiet && j->reply[0] != '\0') {
		memset(&mt, 0, sizeof(mt));
		snprintf(mt.kind, sizeof(mt.kind), "reply");
		snprintf(mt.dest, sizeof(mt.dest), "%s", j->from);
		snprintf(mt.text, sizeof(mt.text), "%s", j->reply);
		if (store_mt_add(s, &mt) != 0)
			goto rollback_dir;
		j->mt = mt.id;
	}
	if (store_tx_commit(s) == -1)
		goto rollback_dir;
	j->code = 1000;
	return;
rollback_dir:
	if (j->id != 0) {
		file_rmdir(dir);
		j->id = 0;
	}
rollback:
	store_tx_rollback(s);
fail:
	snprintf(j->why, sizeof(j->why), "%s", store_errmsg(s));
	j->code = 3000;
}

static void
mmsmo_run(struct pool_job *w, void *ctx)
{
	struct mmsmo_job	*j = (struct mmsmo_job *)w;

	switch (j->stage) {
	case MMSMO_CHECK:
		mmsmo_check(j, ctx);
		break;
	case MMSMO_BUILD:
		mmsmo_build(j);
		break;
	case MMSMO_STORE:
		mmsmo_store(j, ctx);
		break;
	}
}

/* The next stage's pool, or the answer to the MMSC once code is set. */
static void
mmsmo_next(struct mmsmo_job *j)
{
	struct pool	*p;
	char		 q[600];

	if (j->code == 0) {
		p = j->stage == MMSMO_BUILD ? j->gw->cpu : j->gw->db;
		if (pool_submit(p, &j->w, mmsmo_run, mmsmo_done) == 0)
			return;
		j->code = 3000;
		snprintf(j->why, sizeof(j->why), "busy");
	}
	if (j->built)
		file_rmdir(j->tmp);
	log_info("- gateway mms-mo from=%s parts=%d photo=%zu code=%d "
	    "character=%" PRId64 " mt=%" PRId64 " reason=%s", j->from,
	    j->d.nparts, j->d.photo_len, j->code, j->id, j->mt,
	    log_quote(q, sizeof(q), j->code == 1000 ? j->reply : j->why));
	mmsmo_answer(j->req, j->d.transaction_id, j->d.mm7_ns, j->code,
	    NULL);
	if (j->mt != 0 && j->kick != NULL)
		j->kick(j->gw);
	mmsmo_inflight--;
	free(j->d.photo);
	free(j);
}

/*
 * After a stage: a STOPped sender is answered at once; a refusal goes
 * to the store with its reply; MMSMO_STORE always sets the code.
 */
static void
mmsmo_done(struct pool_job *w)
{
	struct mmsmo_job	*j = (struct mmsmo_job *)w;

	if (j->code == 0 && j->quiet)
		j->code = 1000;
	else if (j->code == 0 && j->stage != MMSMO_STORE &&
	    j->reply[0] != '\0')
		j->stage = MMSMO_STORE;
	mmsmo_next(j);
}

int
mmsmo_is_deliver(const void *buf, size_t len)
{
	/* A DeliveryReportReq names "DeliveryReportReq", never this. */
	return memmem(buf, len, "DeliverReq", 10) != NULL &&
	    memmem(buf, len, "DeliveryReportReq", 17) == NULL;
}

void
mmsmo_http(struct evhttp_request *req, struct gateway *gw,
    void (*kick)(struct gateway *))
{
	struct evbuffer		*in = evhttp_request_get_input_buffer(req);
	struct mmsmo_job	*j;
	const char		*ct;
	const char		*why;
	char			 err[256], q[600];
	size_t			 len = evbuffer_get_length(in);
	size_t			 max = gw->limits.max_photo;
	int			 rv;

	if (mmsmo_inflight >= MMSMO_INFLIGHT_MAX ||
	    (j = calloc(1, sizeof(*j))) == NULL) {
		log_warnx("- gateway mms-mo-busy in-flight=%d", mmsmo_inflight);
		mmsmo_answer(req, "", NULL, 3000, "busy");
		return;
	}
	j->gw = gw;
	j->req = req;
	j->kick = kick;
	ct = evhttp_find_header(evhttp_request_get_input_headers(req),
	    "Content-Type");
	if (max == 0 || max > MM7_CONTENT_MAX)
		max = MM7_CONTENT_MAX;
	rv = mm7_deliver_parse(evbuffer_pullup(in, -1), len, ct, max, &j->d,
	    err, sizeof(err));
	if (rv == -2)
		j->too_big = 1;
	else if (rv == -1 || mo_sender(j->d.sender,
	    gw->conf.gateway.country_code, j->from, sizeof(j->from), err,
	    sizeof(err)) == -1) {
		/* 4004 Validation error: nothing is stored, nobody told. */
		log_warnx("- gateway mms-mo-refused bytes=%zu reason=%s", len,
		    log_quote(q, sizeof(q), err));
		mmsmo_answer(req, j->d.transaction_id, j->d.mm7_ns, 4004, err);
		free(j->d.photo);
		free(j);
		return;
	}
	if (rv == -2 && mo_sender(j->d.sender, gw->conf.gateway.country_code,
	    j->from, sizeof(j->from), err, sizeof(err)) == -1) {
		mmsmo_answer(req, j->d.transaction_id, j->d.mm7_ns, 4004, err);
		free(j);
		return;
	}
	/* The subject names the character when it can. */
	if (strlen(j->d.subject) >= sizeof(j->name) ||
	    !valid_name(j->d.subject, &why))
		snprintf(j->name, sizeof(j->name), "My photo");
	else
		memcpy(j->name, j->d.subject, strlen(j->d.subject) + 1);
	snprintf(j->dir, sizeof(j->dir), "%s/characters", gw->conf.data_dir);
	j->stage = MMSMO_CHECK;
	mmsmo_inflight++;
	mmsmo_next(j);
}
