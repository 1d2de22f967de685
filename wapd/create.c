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
 * The web's character creation, in place of the paper's Java applet: a
 * photo uploaded as multipart/form-data is decoded and its face found
 * in the photo pool, then the user drags the 26 points (wml/editor.js)
 * and the face is adapted and stored, again off the event loop.
 */

#include <sys/stat.h>

#include <dirent.h>
#include <fcntl.h>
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

#include "auth.h"
#include "character.h"
#include "create.h"
#include "err.h"
#include "file.h"
#include "http.h"
#include "image.h"
#include "log.h"
#include "mask.h"
#include "mask_detect.h"
#include "multipart.h"
#include "page.h"
#include "photo.h"
#include "png.h"
#include "rand.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "store_limit.h"
#include "valid.h"
#include "voice_menu.h"
#include "workers.h"

/*
 * Photos uploaded on the web for a new character, waiting in the loop's
 * memory for their mask. The pixels, re-encoded without any
 * metadata (PNG, or JPEG when a PNG would pass PHOTO_MAX_BYTES), wait
 * in DATA/tmp/draft-TOKEN; the uploaded bytes never reach the disk.
 */
/*
 * Room for many accounts' drafts: each account holds at most
 * drafts-per-account and uploads at most uploads-per-hour (both counted
 * per account, the uploads in the store), so a few accounts cannot fill
 * it; when it is full all the same the oldest waiting draft goes.
 */
#define CREATE_DRAFTS_MAX	1024
#define CREATE_DRAFT_TTL	3600	/* seconds */

/* Every draft the loop holds. */
struct create_drafts {
	struct create_draft	 d[CREATE_DRAFTS_MAX];
};

#define CREATE_FIELD_MAX	4096	/* a text field of the upload */
#define CREATE_JPEG_QUALITY	95	/* drafts too large for PNG */
#define CREATE_PREVIEW_MAX	(1024 * 1024)

enum create_kind {
	CREATE_JOB_DECODE,
	CREATE_JOB_BUILD
};

/* A job of the photo pool; the loop does not touch it meanwhile. */
struct create_job {
	struct workers_job	 job;		/* first: job is create_job */
	struct wreq		*wr;
	enum create_kind	 kind;
	int			 slot;
	char			 path[CONF_PATH + 64];	/* the draft file */
	char			 view[CONF_PATH + 64];	/* and its view */
	char			 chars_dir[CONF_PATH + 16];
	uint8_t			*photo;		/* decode: the upload */
	size_t			 photolen;
	int64_t			 user;		/* build: the character */
	char			 name[STORE_NAME_MAX];
	char			 voice[STORE_NAME_MAX];
	int			 public;
	struct mask		 mask;		/* detected, or to build */
	int			 status;	/* 0, or the HTTP status */
	char			 notice[512];	/* for the user */
	int			 w, h, detected, jpeg;
	int			 vw, vh;	/* the phone's view */
	int			 crop[4];	/* of the photo: x, y, w, h */
	double			 conf;		/* the detector's */
	int64_t			 id;
	char			 log[700];
};

static void
create_draft_path(const struct wapd *w, const char *token, char *buf,
    size_t len)
{
	snprintf(buf, len, "%s/draft-%s", w->tmp_dir, token);
}

void
create_view_path(const struct wapd *w, const char *token, char *buf,
    size_t len)
{
	snprintf(buf, len, "%s/view-%s", w->tmp_dir, token);
}

/* The slot of draft token if user owns it, else -1. */
static int
create_find(struct wapd *w, const char *token, int64_t user)
{
	int	i;

	if (!page_token_ok(token))
		return -1;
	for (i = 0; i < CREATE_DRAFTS_MAX; i++)
		if (w->drafts->d[i].state != CREATE_DRAFT_FREE &&
		    w->drafts->d[i].user == user &&
		    auth_streq(w->drafts->d[i].token, token))
			return i;
	return -1;
}

static void
create_release(struct wapd *w, int slot)
{
	char	path[CONF_PATH + 64];

	create_draft_path(w, w->drafts->d[slot].token, path, sizeof(path));
	(void)unlink(path);
	create_view_path(w, w->drafts->d[slot].token, path, sizeof(path));
	(void)unlink(path);
	memset(&w->drafts->d[slot], 0, sizeof(w->drafts->d[slot]));
}

/* The oldest waiting draft (of user, or of anyone if user is 0), or -1. */
static int
create_oldest(struct wapd *w, int64_t user)
{
	int	i, oldest = -1;

	for (i = 0; i < CREATE_DRAFTS_MAX; i++)
		if (w->drafts->d[i].state == CREATE_DRAFT_READY &&
		    (user == 0 || w->drafts->d[i].user == user) &&
		    (oldest == -1 || w->drafts->d[i].created <
		    w->drafts->d[oldest].created))
			oldest = i;
	return oldest;
}

/*
 * A free slot for user's next draft. A user keeps at most
 * drafts-per-account: their oldest waiting one goes first; when every
 * slot is taken, the oldest waiting draft of all goes. -1 only when
 * every draft is in a job.
 */
static int
create_slot(struct wapd *w, int64_t user)
{
	int	i, mine, oldest;

	for (;;) {
		mine = 0;
		oldest = -1;
		for (i = 0; i < CREATE_DRAFTS_MAX; i++) {
			if (w->drafts->d[i].state == CREATE_DRAFT_FREE ||
			    w->drafts->d[i].user != user)
				continue;
			mine++;
			if (w->drafts->d[i].state == CREATE_DRAFT_READY &&
			    (oldest == -1 || w->drafts->d[i].created <
			    w->drafts->d[oldest].created))
				oldest = i;
		}
		if (mine < w->conf.limits.drafts_per_account)
			break;
		if (oldest == -1)
			return -1;
		create_release(w, oldest);
	}
	for (i = 0; i < CREATE_DRAFTS_MAX; i++)
		if (w->drafts->d[i].state == CREATE_DRAFT_FREE)
			return i;
	if ((oldest = create_oldest(w, 0)) == -1)
		return -1;
	create_release(w, oldest);
	return oldest;
}

struct create_drafts *
create_drafts_new(void)
{
	return calloc(1, sizeof(struct create_drafts));
}

void
create_drafts_free(struct create_drafts *d)
{
	free(d);
}

void
create_expire(struct wapd *w, time_t now)
{
	int	i;

	/* Drafts in a job belong to it until it is done. */
	for (i = 0; i < CREATE_DRAFTS_MAX; i++)
		if ((now == 0 && w->drafts->d[i].state != CREATE_DRAFT_FREE) ||
		    (w->drafts->d[i].state == CREATE_DRAFT_READY &&
		    now - w->drafts->d[i].created > CREATE_DRAFT_TTL))
			create_release(w, i);
}

void
create_clean_tmp(const char *tmp_dir)
{
	struct dirent	*de;
	struct stat	 st;
	DIR		*d;
	char		 path[PATH_MAX];
	time_t		 now = time(NULL);

	if ((d = opendir(tmp_dir)) == NULL)
		return;
	while ((de = readdir(d)) != NULL) {
		/* mms-: photos of MMS with no face (livemail-gateway). */
		if ((strncmp(de->d_name, "draft-", 6) != 0 &&
		    strncmp(de->d_name, "view-", 5) != 0 &&
		    strncmp(de->d_name, "mms-", 4) != 0) ||
		    (size_t)snprintf(path, sizeof(path), "%s/%s", tmp_dir,
		    de->d_name) >= sizeof(path))
			continue;
		if (lstat(path, &st) == 0 && now - st.st_mtime >
		    CREATE_DRAFT_TTL)
			(void)unlink(path);
	}
	closedir(d);
}

/* Read at most max bytes of file path (core/base/file.h). */
static int
create_slurp(const char *path, size_t max, uint8_t **buf, size_t *len)
{
	char	err[64], *b;

	*buf = NULL;
	if (file_read(path, max, &b, len, err, sizeof(err)) == -1)
		return -1;
	if (*len == 0) {
		free(b);
		return -1;
	}
	*buf = (uint8_t *)b;
	return 0;
}

/* Write a new file path (0600, never over another) with len bytes. */
static int
create_write(const char *path, const uint8_t *buf, size_t len)
{
	ssize_t	n;
	size_t	done = 0;
	int	fd;

	if ((fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
	    0600)) == -1)
		return -1;
	while (done < len && (n = write(fd, buf + done, len - done)) > 0)
		done += (size_t)n;
	if (close(fd) == -1 || done != len) {
		(void)unlink(path);
		return -1;
	}
	return 0;
}

/*
 * The region of the photo a phone shows: the points' box with a third
 * of its size round it, on the photo, so the face fills a small screen.
 */
static void
create_view_crop(const struct mask *m, int w, int h, int crop[4])
{
	double	x0 = w, y0 = h, x1 = 0, y1 = 0, mg;
	int	i;

	for (i = 0; i < MASK_NPOINTS; i++) {
		x0 = m->x[i] < x0 ? m->x[i] : x0;
		y0 = m->y[i] < y0 ? m->y[i] : y0;
		x1 = m->x[i] > x1 ? m->x[i] : x1;
		y1 = m->y[i] > y1 ? m->y[i] : y1;
	}
	mg = ((x1 - x0) > (y1 - y0) ? x1 - x0 : y1 - y0) / 3 + 8;
	x0 = x0 - mg < 0 ? 0 : x0 - mg;
	y0 = y0 - mg < 0 ? 0 : y0 - mg;
	x1 = x1 + mg > w ? w : x1 + mg;
	y1 = y1 + mg > h ? h : y1 + mg;
	crop[0] = (int)x0;
	crop[1] = (int)y0;
	crop[2] = (int)(x1 + 0.5) - crop[0];
	crop[3] = (int)(y1 + 0.5) - crop[1];
	if (crop[2] < 16 || crop[3] < 16) {
		crop[0] = crop[1] = 0;
		crop[2] = w;
		crop[3] = h;
	}
}

/*
 * The face's region of the photo shrunk for a phone's screen
 * (CREATE_VIEW_W x CREATE_VIEW_H at most), as raw RGB rows beside the
 * draft: the phone editor (phonecreate.c) draws the mask on it for
 * every look without decoding the photo again.
 */
static int
create_write_view(struct create_job *cj, const struct image *rgb)
{
	struct image	c, v;
	double		s;
	int		rv, y;

	create_view_crop(&cj->mask, rgb->w, rgb->h, cj->crop);
	s = (double)CREATE_VIEW_W / cj->crop[2];
	if ((double)CREATE_VIEW_H / cj->crop[3] < s)
		s = (double)CREATE_VIEW_H / cj->crop[3];
	cj->vw = (int)(cj->crop[2] * s + 0.5);
	cj->vh = (int)(cj->crop[3] * s + 0.5);
	cj->vw = cj->vw < 1 ? 1 : cj->vw > CREATE_VIEW_W ? CREATE_VIEW_W :
	    cj->vw;
	cj->vh = cj->vh < 1 ? 1 : cj->vh > CREATE_VIEW_H ? CREATE_VIEW_H :
	    cj->vh;
	memset(&c, 0, sizeof(c));
	memset(&v, 0, sizeof(v));
	if (image_alloc(&c, cj->crop[2], cj->crop[3], 3) == -1)
		return -1;
	for (y = 0; y < c.h; y++)
		memcpy(c.px + (size_t)y * c.stride, rgb->px +
		    (size_t)(y + cj->crop[1]) * rgb->stride +
		    (size_t)cj->crop[0] * 3, (size_t)c.w * 3);
	rv = photo_scale(&c, cj->vw, cj->vh, &v);
	image_free(&c);
	if (rv == -1)
		return -1;
	rv = create_write(cj->view, v.px, v.stride * (size_t)v.h);
	image_free(&v);
	return rv;
}

static void __attribute__((format(printf, 3, 4)))
create_fail(struct create_job *cj, int status, const char *fmt, ...)
{
	va_list	ap;

	cj->status = status;
	va_start(ap, fmt);
	(void)err_vset(cj->notice, sizeof(cj->notice), fmt, ap);
	va_end(ap);
}

/*
 * In a worker: decode the upload, free it, find the face, and keep the
 * pixels alone as the draft. PNG keeps them exactly; a photo whose PNG
 * would be refused by photo_probe() later goes as a fine JPEG.
 */
static void
create_run_decode(struct create_job *cj)
{
	struct image	 rgb;
	uint8_t		*enc = NULL;
	size_t		 enclen = 0;
	char		 err[256];
	int		 rv, q;

	memset(&rgb, 0, sizeof(rgb));
	rv = photo_decode(cj->photo, cj->photolen, &rgb, NULL, err,
	    sizeof(err));
	/* The upload, with whatever EXIF and GPS it carried, goes now. */
	free(cj->photo);
	cj->photo = NULL;
	if (rv == PHOTO_ERR_INPUT) {
		create_fail(cj, 400, "That photo cannot be used: %s.", err);
		return;
	}
	if (rv != PHOTO_OK) {
		create_fail(cj, 500, "Please try again later.");
		snprintf(cj->log, sizeof(cj->log), "photo-failed "
		    "reason=\"%s\"", err);
		return;
	}
	cj->w = rgb.w;
	cj->h = rgb.h;
	/* The landmark model (issue 17), loaded once, in this worker. */
	cj->detected = mask_detect_conf(&rgb, &cj->mask, &cj->conf) == 1;
	if (create_write_view(cj, &rgb) == -1) {
		image_free(&rgb);
		create_fail(cj, 500, "Please try again later.");
		return;
	}
	if (png_encode(&rgb, &enc, &enclen, err, sizeof(err)) == -1)
		enc = NULL;
	/* Noise-like photos: a lower quality until the bytes fit. */
	for (q = CREATE_JPEG_QUALITY; enc != NULL && enclen > PHOTO_MAX_BYTES &&
	    q >= 60; q -= 15) {
		free(enc);
		cj->jpeg = 1;
		if (photo_encode_jpeg(&rgb, q, &enc, &enclen, err,
		    sizeof(err)) != PHOTO_OK)
			enc = NULL;
	}
	image_free(&rgb);
	if (enc == NULL || enclen > PHOTO_MAX_BYTES ||
	    create_write(cj->path, enc, enclen) == -1) {
		create_fail(cj, 500, "Please try again later.");
		snprintf(cj->log, sizeof(cj->log), "draft-failed path=%.600s",
		    cj->path);
		free(enc);
		return;
	}
	free(enc);
	cj->status = 0;
}

/* Keep preview.gif in the store for the lists (as linep and the CLI). */
static int
create_preview(struct store *s, int64_t id, const char *dir)
{
	uint8_t	*buf;
	size_t	 len;
	char	 path[PATH_MAX];
	int	 rv;

	if ((size_t)snprintf(path, sizeof(path), "%s/preview.gif", dir) >=
	    sizeof(path) || create_slurp(path, CREATE_PREVIEW_MAX, &buf,
	    &len) == -1)
		return -1;
	rv = store_media_put(s, 0, id, "preview", "image/gif", buf, len);
	free(buf);
	return rv == 0 ? 0 : -1;
}

/* In a worker: adapt the face into DATA/characters/ID and store it. */
static void
create_run_build(struct create_job *cj, struct store *s)
{
	struct character_build_stats	 st;
	struct store_character		 c;
	uint8_t				*photo;
	size_t				 len;
	char				 err[512], mtext[MASK_FORMAT_MAX];
	char				 generic[PATH_MAX], tmp[PATH_MAX];
	char				 dir[PATH_MAX], model[STORE_PATH_MAX];
	char				 tok[STORE_TOKEN_MAX];
	int				 n, rv;

	if (s == NULL || create_slurp(cj->path, PHOTO_MAX_BYTES, &photo,
	    &len) == -1) {
		create_fail(cj, 500, "Please try again later.");
		snprintf(cj->log, sizeof(cj->log), "draft-lost path=%.600s",
		    cj->path);
		return;
	}
	if ((n = mask_format(&cj->mask, mtext, sizeof(mtext))) == -1 ||
	    rand_token(tok, sizeof(tok)) == -1) {
		free(photo);
		create_fail(cj, 500, "Please try again later.");
		return;
	}
	snprintf(tmp, sizeof(tmp), "%s/.new-%s", cj->chars_dir, tok);
	character_generic_path(generic, sizeof(generic));
	rv = character_build(photo, len, mtext, (size_t)n, generic, tmp, &st,
	    err, sizeof(err));
	free(photo);
	if (rv != 0) {
		file_rmdir(tmp);
		if (rv == CHARACTER_EMASK)
			create_fail(cj, 400, "Please move the points: %s.",
			    err);
		else if (rv == CHARACTER_EPHOTO)
			create_fail(cj, 400, "That photo cannot be used: %s.",
			    err);
		else
			create_fail(cj, 500, "Please try again later.");
		snprintf(cj->log, sizeof(cj->log), "character-build-failed "
		    "rv=%d reason=\"%.500s\"", rv, err);
		return;
	}
	memset(&c, 0, sizeof(c));
	c.owner = cj->user;
	c.public = cj->public;
	snprintf(c.name, sizeof(c.name), "%s", cj->name);
	if (mask_format(&cj->mask, c.mask, sizeof(c.mask)) == -1 ||
	    store_character_add(s, &c) != 0 || (cj->voice[0] != '\0' &&
	    store_character_set_voice(s, c.id, cj->voice) != 0)) {
		file_rmdir(tmp);
		create_fail(cj, 500, "Please try again later.");
		snprintf(cj->log, sizeof(cj->log), "character-add-failed "
		    "reason=\"%s\"", store_errmsg(s));
		return;
	}
	/* DATA/characters/<id>, as livemail character add makes it. */
	snprintf(model, sizeof(model), "characters/%" PRId64, c.id);
	snprintf(dir, sizeof(dir), "%s/%" PRId64, cj->chars_dir, c.id);
	if (rename(tmp, dir) == -1 || create_preview(s, c.id, dir) == -1 ||
	    store_media_put_files(s, c.id, dir, character_files) != 0 ||
	    store_character_set_model(s, c.id, model, c.mask) != 0) {
		snprintf(cj->log, sizeof(cj->log), "character-store-failed "
		    "id=%" PRId64 " reason=\"%s\"", c.id, store_errmsg(s));
		(void)store_character_delete(s, c.id, c.owner);
		file_rmdir(tmp);
		file_rmdir(dir);
		create_fail(cj, 500, "Please try again later.");
		return;
	}
	(void)unlink(cj->path);
	cj->id = c.id;
	cj->status = 0;
	snprintf(cj->log, sizeof(cj->log), "character-created id=%" PRId64
	    " user=%" PRId64 " size=%dx%d public=%d adapt=%.3fs total=%.3fs",
	    c.id, c.owner, st.w, st.h, c.public, st.t_adapt, st.t_total);
}

static void
create_run(struct workers_job *j, struct store *s)
{
	struct create_job	*cj = (struct create_job *)j;

	if (cj->kind == CREATE_JOB_DECODE)
		create_run_decode(cj);
	else
		create_run_build(cj, s);
}

/* The upload form again, with what went wrong. */
static void
create_form(struct wreq *wr, int status, const char *notice,
    const char *name, int public, const char *voice)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	reply_page_ctx(wr, &c);
	reply_built(wr, page_create(&c, name, public, voice,
	    wr->w->conf.limits.max_upload, notice, status, &po, err,
	    sizeof(err)), &po, err);
}

void
create_steps(const struct create_draft *d, int *small, int *large)
{
	int	m = d->crop[2] > d->crop[3] ? d->crop[2] : d->crop[3];

	/* About a view pixel and five: what a thumb can aim on 176 px. */
	*small = (m + CREATE_VIEW_W / 2) / CREATE_VIEW_W;
	if (*small < 1)
		*small = 1;
	*large = 5 * *small;
}

/* The mask editor over draft slot, starting from m. */
static void
create_editor(struct wreq *wr, int slot, const struct mask *m,
    const char *text, const char *notice, int status)
{
	const struct create_draft	*d = &wr->w->drafts->d[slot];
	struct page_draft		 pd;
	struct page_ctx			 c;
	struct page_out			 po;
	const char			*sel;
	char				 err[256];

	memset(&pd, 0, sizeof(pd));
	pd.token = d->token;
	pd.name = d->name;
	pd.public = d->public;
	pd.w = d->w;
	pd.h = d->h;
	pd.detected = d->detected;
	/* The phone editor's: its view, the point picked, the steps. */
	pd.vw = d->vw;
	pd.vh = d->vh;
	pd.seq = d->seq;
	sel = http_param(wr, "p");
	pd.sel = sel != NULL ? mask_lookup(sel, strlen(sel)) : -1;
	create_steps(d, &pd.small, &pd.large);
	reply_page_ctx(wr, &c);
	reply_built(wr, page_mask(&c, &pd, m, text, notice, status, &po, err,
	    sizeof(err)), &po, err);
}

struct create_draft *
create_draft_get(struct wreq *wr, const char *token, int *slot)
{
	int	i;

	if (!wr->signed_in || (i = create_find(wr->w, token,
	    wr->user.id)) == -1 || wr->w->drafts->d[i].state ==
	    CREATE_DRAFT_DECODING) {
		reply_notice(wr, 404, "That photo is gone; upload it again.");
		return NULL;
	}
	if (wr->w->drafts->d[i].state == CREATE_DRAFT_BUILDING) {
		reply_notice(wr, 409, "This character is being made.");
		return NULL;
	}
	if (slot != NULL)
		*slot = i;
	return &wr->w->drafts->d[i];
}

void
create_show(struct wreq *wr, int slot, const char *notice, int status)
{
	create_editor(wr, slot, &wr->w->drafts->d[slot].mask, NULL, notice,
	    status);
}

static void
create_done(struct workers_job *j)
{
	struct create_job	*cj = (struct create_job *)j;
	struct wreq		*wr = cj->wr;
	struct wapd		*w = wr->w;
	struct create_draft	*d = &w->drafts->d[cj->slot];
	char			 loc[WREQ_PATH_MAX];

	if (cj->log[0] != '\0')
		log_info("%" PRIu64 " wapd %s", wr->id, cj->log);
	if (cj->kind == CREATE_JOB_DECODE) {
		if (cj->status != 0) {
			create_release(w, cj->slot);
			create_form(wr, cj->status, cj->notice, cj->name,
			    cj->public, cj->voice);
		} else {
			d->state = CREATE_DRAFT_READY;
			d->w = cj->w;
			d->h = cj->h;
			d->detected = cj->detected;
			d->jpeg = cj->jpeg;
			d->vw = cj->vw;
			d->vh = cj->vh;
			memcpy(d->crop, cj->crop, sizeof(d->crop));
			d->mask = cj->mask;
			log_info("%" PRIu64 " wapd photo-uploaded user=%" PRId64
			    " bytes=%zu size=%dx%d face=%s confidence=%.2f"
			    " view=%dx%d+%d+%d",
			    wr->id, d->user, cj->photolen, d->w, d->h,
			    d->detected ? "detected" : "default", cj->conf,
			    d->crop[2], d->crop[3], d->crop[0], d->crop[1]);
			snprintf(loc, sizeof(loc), "/create/%s", d->token);
			reply_redirect(wr, loc);
		}
	} else if (cj->status == 0) {
		create_release(w, cj->slot);
		snprintf(loc, sizeof(loc), "/compose?c=%" PRId64, cj->id);
		reply_redirect(wr, loc);
	} else {
		d->state = CREATE_DRAFT_READY;
		create_editor(wr, cj->slot, &cj->mask, NULL, cj->notice,
		    cj->status);
	}
	free(cj->photo);
	free(cj);
}

static struct create_job *
create_job_new(struct wreq *wr, enum create_kind kind, int slot)
{
	struct create_job	*cj;

	if ((cj = calloc(1, sizeof(*cj))) == NULL)
		return NULL;
	cj->wr = wr;
	cj->kind = kind;
	cj->slot = slot;
	cj->user = wr->user.id;
	create_draft_path(wr->w, wr->w->drafts->d[slot].token, cj->path,
	    sizeof(cj->path));
	create_view_path(wr->w, wr->w->drafts->d[slot].token, cj->view,
	    sizeof(cj->view));
	snprintf(cj->chars_dir, sizeof(cj->chars_dir), "%s",
	    wr->w->chars_dir);
	return cj;
}

static void
create_get(struct wreq *wr, const char *arg, const char *ext)
{
	(void)arg;
	(void)ext;
	create_form(wr, wr->signed_in ? 200 : 403, NULL, NULL, 0, NULL);
}

/* A text field of the upload as a string, or "" (absent, too long). */
static void
create_field(const struct multipart *mp, const char *name, char *buf,
    size_t len)
{
	const struct multipart_part	*p = multipart_get(mp, name);

	buf[0] = '\0';
	if (p == NULL || p->is_file || p->len >= len ||
	    memchr(p->data, '\0', p->len) != NULL)
		return;
	memcpy(buf, p->data, p->len);
	buf[p->len] = '\0';
}

/* Parse the upload into mp (parts point into the request); 0: replied. */
static int
create_upload(struct wreq *wr, struct multipart *mp)
{
	struct wapd		*w = wr->w;
	struct evbuffer		*in = evhttp_request_get_input_buffer(wr->req);
	struct multipart_limits	 lim;
	const char		*ct;
	unsigned char		*body;
	char			 boundary[MULTIPART_BOUNDARY_MAX + 1];
	char			 err[256], notice[320];
	size_t			 len = evbuffer_get_length(in);
	int			 rv;

	ct = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    "Content-Type");
	if (multipart_boundary(ct, boundary, sizeof(boundary), err,
	    sizeof(err)) == -1) {
		log_info("%" PRIu64 " wapd upload-refused reason=\"%s\"",
		    wr->id, err);
		create_form(wr, 415, "Send the photo with this form.", NULL, 0,
		    NULL);
		return 0;
	}
	lim.body = (size_t)w->conf.wapd.max_body;
	lim.file = (size_t)w->conf.limits.max_upload;
	lim.field = CREATE_FIELD_MAX;
	lim.parts = 8;
	if ((body = evbuffer_pullup(in, -1)) == NULL && len > 0) {
		reply_busy(wr);
		return 0;
	}
	rv = multipart_parse(body, len, boundary, &lim, mp, err, sizeof(err));
	if (rv == MULTIPART_OK)
		return 1;
	log_info("%" PRIu64 " wapd upload-refused bytes=%zu reason=\"%s\"",
	    wr->id, len, err);
	if (rv == MULTIPART_ERR_LIMIT && strstr(err, "\"photo\""))
		snprintf(notice, sizeof(notice), "A photo may have %ld kB at "
		    "most.", w->conf.limits.max_upload / 1024);
	else
		snprintf(notice, sizeof(notice), "The form did not arrive "
		    "whole (%s).", err);
	create_form(wr, rv == MULTIPART_ERR_LIMIT ? 413 : 400, notice, NULL,
	    0, NULL);
	return 0;
}

/* A new draft of the viewer's for photo, decoded in the photo pool. */
static void
create_start(struct wreq *wr, const char *name, int public,
    const char *voice, const struct multipart_part *photo)
{
	create_from_photo(wr, name, public, voice, photo->data, photo->len);
}

void
create_from_photo(struct wreq *wr, const char *name, int public,
    const char *voice, const uint8_t *data, size_t len)
{
	struct wapd		*w = wr->w;
	struct create_draft	*d;
	struct create_job	*cj;
	int			 slot;

	if ((slot = create_slot(w, wr->user.id)) == -1) {
		reply_busy(wr);
		return;
	}
	d = &w->drafts->d[slot];
	memset(d, 0, sizeof(*d));
	if (rand_token(d->token, sizeof(d->token)) == -1) {
		reply_busy(wr);
		return;
	}
	d->state = CREATE_DRAFT_DECODING;
	d->user = wr->user.id;
	d->created = time(NULL);
	d->public = public;
	snprintf(d->name, sizeof(d->name), "%s", name);
	snprintf(d->voice, sizeof(d->voice), "%s", voice);
	if ((cj = create_job_new(wr, CREATE_JOB_DECODE, slot)) == NULL ||
	    (cj->photo = malloc(len)) == NULL) {
		free(cj);
		memset(d, 0, sizeof(*d));
		reply_busy(wr);
		return;
	}
	/* A copy for the worker: the request's buffer is the loop's. */
	memcpy(cj->photo, data, len);
	cj->photolen = len;
	cj->public = public;
	snprintf(cj->name, sizeof(cj->name), "%s", name);
	snprintf(cj->voice, sizeof(cj->voice), "%s", voice);
	if (workers_submit(w->photo, &cj->job, create_run, create_done) ==
	    -1) {
		free(cj->photo);
		free(cj);
		memset(d, 0, sizeof(*d));
		log_warnx("%" PRIu64 " wapd photo-workers-full", wr->id);
		reply_busy(wr);
	}
}

static void
create_post(struct wreq *wr, const char *arg, const char *ext)
{
	struct wapd			*w = wr->w;
	struct multipart		 mp;
	const struct multipart_part	*photo;
	const char			*why;
	char				 csrf[STORE_TOKEN_MAX];
	char				 name[STORE_NAME_MAX], pub[8];
	char				 voice[STORE_NAME_MAX];
	int				 public, rv;

	(void)arg;
	(void)ext;
	if (!create_upload(wr, &mp))
		return;
	/* The token is in the body: nothing is done before it is checked. */
	create_field(&mp, "csrf", csrf, sizeof(csrf));
	if (!route_csrf_ok(wr, csrf, 1)) {
		route_csrf_refuse(wr);
		return;
	}
	create_field(&mp, "name", name, sizeof(name));
	create_field(&mp, "public", pub, sizeof(pub));
	public = strcmp(pub, "1") == 0 || strcmp(pub, "on") == 0;
	/* Its own voice, one of the compose pages' ("": default-voice). */
	create_field(&mp, "voice", voice, sizeof(voice));
	if (voice[0] != '\0' && voice_menu_find(voice) == NULL) {
		create_form(wr, 400, "Unknown voice: choose one from the list.",
		    name, public, NULL);
		return;
	}
	if (!valid_name(name, &why)) {
		create_form(wr, 400, "Give the character a name (up to 63 "
		    "characters).", name, public, voice);
		return;
	}
	photo = multipart_get(&mp, "photo");
	if (photo == NULL || !photo->is_file || photo->len == 0) {
		create_form(wr, 400, "Choose a photo of a face.", name,
		    public, voice);
		return;
	}
	/* Per account in the store, as the line protocol's (store_limit.h). */
	if ((rv = store_limit_account(w->store, &w->conf.limits, "upload",
	    wr->user.id)) != 1) {
		create_form(wr, rv == 0 ? 429 : 500, rv == 0 ? "That is enough "
		    "uploads for this hour." : "Please try again later.", name,
		    public, voice);
		return;
	}
	create_start(wr, name, public, voice, photo);
}

static void
create_get_draft(struct wreq *wr, const char *arg, const char *ext)
{
	int	slot;

	(void)ext;
	if (create_draft_get(wr, arg, &slot) != NULL)
		create_show(wr, slot, NULL, 200);
}

static void
create_get_photo(struct wreq *wr, const char *arg, const char *ext)
{
	struct evkeyvalq	*out;
	struct create_draft	*d;
	struct stat		 st;
	char			 path[CONF_PATH + 64];
	int			 slot, fd;

	(void)ext;
	if (!wr->signed_in || (slot = create_find(wr->w, arg,
	    wr->user.id)) == -1 || wr->w->drafts->d[slot].state ==
	    CREATE_DRAFT_DECODING) {
		reply_notice(wr, 404, "There is no such photo.");
		return;
	}
	d = &wr->w->drafts->d[slot];
	out = evhttp_request_get_output_headers(wr->req);
	create_draft_path(wr->w, d->token, path, sizeof(path));
	if ((fd = open(path, O_RDONLY | O_CLOEXEC)) == -1 ||
	    fstat(fd, &st) == -1 || st.st_size <= 0) {
		if (fd != -1)
			close(fd);
		reply_notice(wr, 404, "There is no such photo.");
		return;
	}
	/* sendfile(2) from the draft: the loop copies nothing. */
	if (evbuffer_add_file(evhttp_request_get_output_buffer(wr->req), fd,
	    0, st.st_size) == -1) {
		close(fd);
		reply_busy(wr);
		return;
	}
	evhttp_add_header(out, "Content-Disposition", "inline");
	reply_type(wr, 200, d->jpeg ? "image/jpeg" : "image/png",
	    "private, max-age=3600", NULL, 0);
}

static void
create_post_draft(struct wreq *wr, const char *arg, const char *ext)
{
	struct wapd		*w = wr->w;
	struct create_draft	*d;
	struct create_job	*cj;
	struct mask		 m;
	const char		*text, *dr;
	char			 err[512], notice[600];
	char			 mtext[MASK_FORMAT_MAX];
	int			 slot, rv;

	(void)ext;
	if ((slot = create_find(w, arg, wr->user.id)) == -1 ||
	    w->drafts->d[slot].state == CREATE_DRAFT_DECODING) {
		reply_notice(wr, 404, "That photo is gone; upload it again.");
		return;
	}
	d = &w->drafts->d[slot];
	if (d->state == CREATE_DRAFT_BUILDING) {
		reply_notice(wr, 409, "This character is being made.");
		return;
	}
	text = evhttp_find_header(&wr->form, "mask");
	/* The phone editor posts "draft": the points as nudged. */
	if ((text == NULL || *text == '\0') && (dr = evhttp_find_header(
	    &wr->form, "draft")) != NULL && strcmp(dr, "1") == 0 &&
	    mask_format(&d->mask, mtext, sizeof(mtext)) > 0)
		text = mtext;
	if (text == NULL || *text == '\0') {
		create_editor(wr, slot, &d->mask, NULL, "Place the points "
		    "first.", 400);
		return;
	}
	/* The user's text stays in the form, with what is wrong in it. */
	if (mask_parse(text, strlen(text), &m, err, sizeof(err)) == -1) {
		snprintf(notice, sizeof(notice), "Please check the points: "
		    "%s.", err);
		create_editor(wr, slot, &d->mask, text, notice, 400);
		return;
	}
	if (mask_validate(&m, d->w, d->h, err, sizeof(err)) == -1) {
		snprintf(notice, sizeof(notice), "Please move the points: "
		    "%s.", err);
		create_editor(wr, slot, &m, text, notice, 400);
		return;
	}
	/* A new character counts as the line protocol's CREATE does. */
	if ((rv = store_limit_account(w->store, &w->conf.limits, "character",
	    wr->user.id)) != 1) {
		create_editor(wr, slot, &m, text, rv == 0 ? "That is enough new "
		    "characters for this hour." : "Please try again later.",
		    rv == 0 ? 429 : 500);
		return;
	}
	if ((cj = create_job_new(wr, CREATE_JOB_BUILD, slot)) == NULL) {
		reply_busy(wr);
		return;
	}
	cj->mask = m;
	cj->public = d->public;
	snprintf(cj->name, sizeof(cj->name), "%s", d->name);
	snprintf(cj->voice, sizeof(cj->voice), "%s", d->voice);
	d->state = CREATE_DRAFT_BUILDING;
	if (workers_submit(w->photo, &cj->job, create_run, create_done) ==
	    -1) {
		free(cj);
		d->state = CREATE_DRAFT_READY;
		log_warnx("%" PRIu64 " wapd photo-workers-full", wr->id);
		reply_busy(wr);
	}
}

/*
 * livemail-wapd(8), URLS: the web's character creation, HTML only. The
 * upload is multipart/form-data (its token is checked in the body).
 */
const struct route create_routes[] = {
	{ ROUTE_GET, "/create", ROUTE_ARG_NONE, "", 0, create_get },
	{ ROUTE_POST, "/create", ROUTE_ARG_NONE, "", ROUTE_SESSION,
	    create_post },
	{ ROUTE_GET, "/create/", ROUTE_ARG_TOKEN, "", ROUTE_SESSION,
	    create_get_draft },
	{ ROUTE_POST, "/create/", ROUTE_ARG_TOKEN, "", ROUTE_SESSION |
	    ROUTE_FORM | ROUTE_CSRF_SESSION, create_post_draft },
	{ ROUTE_GET, "/create/", ROUTE_ARG_TOKEN, "/photo", 0,
	    create_get_photo },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
