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
 * The store's messages: a submit (message, render job and deliveries in
 * one transaction), the sender's list and the recipient's inbox, the
 * media rendered for a message or a character, and the render jobs.
 */

#include <sys/stat.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "file.h"
#include "rand.h"
#include "store.h"
#include "store_int.h"

static void
store_row_message(struct store_cur *st, void *p)
{
	struct store_message	*m = p;
	int			 state;

	memset(m, 0, sizeof(*m));
	store_cols(st, "IsIIsssiisIIi", &m->id, STORE_STR(m->token),
	    &m->sender, &m->character, STORE_STR(m->recipient),
	    STORE_STR(m->text), STORE_STR(m->voice), &state, &m->progress,
	    STORE_STR(m->reason), &m->created, &m->updated, &m->preview);
	m->state = (enum store_msg_state)state;
}

static int
store_message_add(struct store *s, struct store_message *m,
    const struct store_delivery *d, size_t nd, int64_t now)
{
	size_t	i;
	int	rv;

	if ((rv = store_run(s, Q_MSG_ADD, "sIIsssII", m->token, m->sender,
	    m->character, m->recipient, m->text, m->voice, now,
	    (int64_t)nd)) != 0)
		return rv;
	m->id = store_last_id(s);
	if ((rv = store_run(s, Q_JOB_ADD, "II", m->id, now)) != 0)
		return rv;
	for (i = 0; i < nd; i++)
		if ((rv = store_run(s, Q_DLV_ADD, "IssI", m->id, d[i].channel,
		    d[i].address, now)) != 0)
			return rv;
	return 0;
}

int
store_message_submit(struct store *s, struct store_message *m,
    const struct store_delivery *d, size_t nd)
{
	int64_t	now = store_now();
	int	rv;

	if (rand_token(m->token, sizeof(m->token)) == -1)
		return store_err(s, "getrandom: %s", strerror(errno));
	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_message_add(s, m, d, nd, now)) == 0 &&
	    (rv = store_commit(s)) == 0) {
		m->state = STORE_MSG_QUEUED;
		m->progress = 0;
		m->created = m->updated = now;
		return 0;
	}
	if (rv == STORE_CONFLICT)
		store_err(s, "message refused: no such character or bad "
		    "delivery channel");
	store_rollback(s);
	m->id = 0;
	return rv;
}

int
store_message_preview(struct store *s, struct store_message *m)
{
	int64_t	now = store_now();
	int	rv;

	if (rand_token(m->token, sizeof(m->token)) == -1)
		return store_err(s, "getrandom: %s", strerror(errno));
	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_message_add(s, m, NULL, 0, now)) == 0 &&
	    (rv = store_run(s, Q_MSG_PREVIEW_MARK, "I", m->id)) == 0 &&
	    (rv = store_commit(s)) == 0) {
		m->state = STORE_MSG_QUEUED;
		m->progress = 0;
		m->preview = 1;
		m->created = m->updated = now;
		return 0;
	}
	if (rv == STORE_CONFLICT)
		store_err(s, "preview refused: no such character");
	store_rollback(s);
	m->id = 0;
	return rv;
}

int
store_message_preview_send(struct store *s, int64_t id, int64_t sender,
    const char *recipient, const struct store_delivery *d, size_t nd)
{
	int64_t	now = store_now();
	size_t	i;
	int	rv;

	if (store_begin(s) == -1)
		return -1;
	rv = store_change(s, STORE_NOTFOUND, Q_MSG_PREVIEW_SEND, "IIsII", id,
	    sender, recipient, (int64_t)nd, now);
	for (i = 0; rv == 0 && i < nd; i++)
		rv = store_run(s, Q_DLV_ADD, "IssI", id, d[i].channel,
		    d[i].address, now);
	if (rv == 0 && (rv = store_run(s, Q_DLV_LINK_READY, "II", id,
	    now)) == 0 && (rv = store_commit(s)) == 0)
		return 0;
	store_rollback(s);
	return rv;
}

int
store_message_preview_purge(struct store *s, int64_t before)
{
	return store_count(s, Q_MSG_PREVIEW_PURGE, "I", before);
}

int
store_message_get(struct store *s, const char *token,
    struct store_message *m)
{
	return store_row(s, Q_MSG_GET, store_row_message, m, "s", token);
}

int
store_message_get_id(struct store *s, int64_t id, struct store_message *m)
{
	return store_row(s, Q_MSG_GET_ID, store_row_message, m, "I", id);
}

int
store_message_progress(struct store *s, int64_t id,
    enum store_msg_state state, int progress, const char *reason)
{
	return store_change(s, STORE_NOTFOUND, Q_MSG_PROGRESS, "IiiSI", id,
	    (int)state, progress, reason, store_now());
}

int
store_message_list(struct store *s, int64_t sender, int offset, int limit,
    int (*cb)(void *, const struct store_message *), void *arg)
{
	struct store_cur	*st = store_bind(s, Q_MSG_LIST, "Iii", sender,
			    offset < 0 ? 0 : offset, limit <= 0 ? -1 : limit);

	STORE_LIST(s, Q_MSG_LIST, st, struct store_message, store_row_message,
	    cb, arg);
}

int
store_message_inbox(struct store *s, const char *msisdn, const char *email,
    int offset, int limit, int (*cb)(void *, const struct store_message *),
    void *arg)
{
	struct store_cur	*st;
	char		 lower[STORE_EMAIL_MAX + 1];
	size_t		 i;

	/* "" matches no message: recipients are never empty. */
	snprintf(lower, sizeof(lower), "%s", email ? email : "");
	for (i = 0; lower[i] != '\0'; i++)
		if (lower[i] >= 'A' && lower[i] <= 'Z')
			lower[i] = (char)(lower[i] - 'A' + 'a');
	st = store_bind(s, Q_MSG_INBOX, "ssii", msisdn && *msisdn ? msisdn :
	    "", lower, offset < 0 ? 0 : offset, limit <= 0 ? -1 : limit);
	STORE_LIST(s, Q_MSG_INBOX, st, struct store_message,
	    store_row_message, cb, arg);
}

int
store_message_delete(struct store *s, int64_t id, int64_t owner)
{
	return store_change(s, STORE_CONFLICT, Q_MSG_DELETE, "II", id, owner);
}

/* Media. */

int
store_media_put(struct store *s, int64_t message, int64_t character,
    const char *kind, const char *mime, const void *bytes, size_t len)
{
	char	etag[STORE_TOKEN_MAX];
	int	rv;

	if ((message == 0) == (character == 0) || len > 64 * 1024 * 1024)
		return store_err(s, "media needs one owner and at most "
		    "64 MiB");
	/* A fresh random ETag per version: cheap and never reused. */
	if (rand_token(etag, sizeof(etag)) == -1)
		return store_err(s, "getrandom failed");
	rv = store_run(s, Q_MEDIA_PUT, "IIsssbI", message, character, kind,
	    mime, etag, bytes, len, store_now());
	if (rv == STORE_CONFLICT)
		store_err(s, "no such message or character");
	return rv;
}

/* MEDIA_STAT's row; MEDIA_GET's adds the bytes. */
static void
store_row_media_stat(struct store_cur *st, void *p)
{
	struct store_media	*md = p;

	store_cols(st, "Isss", &md->id, STORE_STR(md->kind),
	    STORE_STR(md->mime), STORE_STR(md->etag));
	md->len = (size_t)store_col_int64(st, 4);
}

static void
store_row_media(struct store_cur *st, void *p)
{
	struct store_media	*md = p;
	const void		*b;

	store_row_media_stat(st, md);
	b = store_col_blob(st, 4, &md->len);
	if ((md->bytes = malloc(md->len ? md->len : 1)) != NULL && md->len)
		memcpy(md->bytes, b, md->len);
}

int
store_media_get(struct store *s, int64_t message, int64_t character,
    const char *kind, struct store_media *md)
{
	int	rv;

	memset(md, 0, sizeof(*md));
	rv = store_row(s, Q_MEDIA_GET, store_row_media, md, "IIs", message,
	    character, kind);
	if (rv == 0 && md->bytes == NULL)
		return store_err(s, "media get: out of memory");
	return rv;
}

int
store_media_stat(struct store *s, int64_t message, int64_t character,
    const char *kind, struct store_media *md)
{
	memset(md, 0, sizeof(*md));
	return store_row(s, Q_MEDIA_STAT, store_row_media_stat, md, "IIs",
	    message, character, kind);
}

int
store_media_put_etag(struct store *s, int64_t message, int64_t character,
    const char *kind, const char *mime, const char *etag, const void *bytes,
    size_t len)
{
	int	rv;

	if ((message == 0) == (character == 0) || len > 64 * 1024 * 1024 ||
	    strlen(etag) >= STORE_TOKEN_MAX)
		return store_err(s, "media needs one owner, at most 64 MiB "
		    "and an ETag of at most %d characters",
		    STORE_TOKEN_MAX - 1);
	rv = store_run(s, Q_MEDIA_PUT, "IIsssbI", message, character, kind,
	    mime, etag, bytes, len, store_now());
	if (rv == STORE_CONFLICT)
		store_err(s, "no such message or character");
	return rv;
}

struct store_media_found {
	struct store_media	*md;
	int64_t			*character;
};

static void
store_row_media_found(struct store_cur *st, void *p)
{
	struct store_media_found	*f = p;

	store_row_media_stat(st, f->md);
	*f->character = store_col_int64(st, 5);
}

int
store_media_find(struct store *s, const char *kind, const char *etag,
    int64_t *character, struct store_media *md)
{
	struct store_media_found	f = { md, character };

	memset(md, 0, sizeof(*md));
	*character = 0;
	return store_row(s, Q_MEDIA_FIND, store_row_media_found, &f, "ss",
	    kind, etag);
}

void
store_media_free(struct store_media *md)
{
	free(md->bytes);
	md->bytes = NULL;
	md->len = 0;
}

/* Jobs. */

static void
store_row_job(struct store_cur *st, void *p)
{
	struct store_job	*j = p;
	int			 state;

	memset(j, 0, sizeof(*j));
	store_cols(st, "IIsiiIss", &j->id, &j->message, STORE_STR(j->kind),
	    &state, &j->attempts, &j->lease_until, STORE_STR(j->worker),
	    STORE_STR(j->reason));
	j->state = (enum store_job_state)state;
}

int
store_job_claim(struct store *s, const char *worker, int lease,
    struct store_job *j)
{
	return store_row(s, Q_JOB_CLAIM, store_row_job, j, "Isi",
	    store_now(), worker, lease);
}

int
store_job_get(struct store *s, int64_t job, struct store_job *j)
{
	return store_row(s, Q_JOB_GET, store_row_job, j, "I", job);
}

int
store_job_done(struct store *s, int64_t job)
{
	return store_change(s, STORE_NOTFOUND, Q_JOB_DONE, "II", job,
	    store_now());
}

int
store_job_fail(struct store *s, int64_t job, const char *reason,
    int max_attempts)
{
	struct store_pair	f;	/* the job's new state, its message */
	int			rv;

	if (store_begin(s) == -1)
		return -1;
	rv = store_row(s, Q_JOB_FAIL, store_row_pair, &f, "IsiI", job,
	    reason, max_attempts, store_now());
	if (rv == 0 && f.a == STORE_JOB_FAILED &&
	    store_message_progress(s, f.b, STORE_MSG_FAILED, 0,
	    reason) == -1)
		rv = -1;
	else if (rv == 0 && f.a == STORE_JOB_QUEUED &&
	    store_message_progress(s, f.b, STORE_MSG_QUEUED, 0,
	    "") == -1)
		rv = -1;
	if (rv != 0) {
		store_rollback(s);
		return rv;
	}
	return store_commit(s);
}

int
store_job_renew(struct store *s, int64_t job, const char *worker, int lease)
{
	return store_change(s, STORE_CONFLICT, Q_JOB_RENEW, "IIis", job,
	    store_now(), lease, worker);
}

int
store_job_release(struct store *s, const char *worker)
{
	return store_count(s, Q_JOB_RELEASE, "sI", worker, store_now());
}

int
store_job_complete(struct store *s, int64_t job)
{
	struct store_job	j;
	int			rv;

	if (store_begin(s) == -1)
		return -1;
	if ((rv = store_job_get(s, job, &j)) != 0 ||
	    (rv = store_job_done(s, job)) != 0 ||
	    (rv = store_message_progress(s, j.message, STORE_MSG_READY, 100,
	    "")) != 0) {
		store_rollback(s);
		return rv;
	}
	return store_commit(s);
}

int
store_job_count(struct store *s, enum store_job_state state)
{
	return store_int(s, Q_JOB_COUNT, "i", (int)state);
}

int
store_job_next_lease(struct store *s, int64_t *when)
{
	return store_row(s, Q_JOB_NEXT_LEASE, store_row_int64, when, "");
}

int
store_media_put_files(struct store *s, int64_t character, const char *dir,
    const char *const *files)
{
	char	 path[4096], err[512], *buf;
	size_t	 i, len;
	int	 rv;

	for (i = 0; files[i] != NULL && files[i + 1] != NULL &&
	    files[i + 2] != NULL; i += 3) {
		snprintf(path, sizeof(path), "%s/%s", dir, files[i]);
		if (file_read(path, 64 * 1024 * 1024, &buf, &len, err,
		    sizeof(err)) == -1)
			return store_err(s, "%s", err);
		rv = store_media_put(s, 0, character, files[i + 1],
		    files[i + 2], buf, len);
		free(buf);
		if (rv != 0)
			return -1;
	}
	return 0;
}

int
store_media_get_files(struct store *s, int64_t character, const char *dir,
    const char *const *files)
{
	struct store_media	 md;
	char			 path[4096], tmp[4096], err[512];
	size_t			 i;
	int			 rv;

	if (mkdir(dir, 0750) == -1 && errno != EEXIST)
		return store_err(s, "%s: %s", dir, strerror(errno));
	for (i = 0; files[i] != NULL && files[i + 1] != NULL &&
	    files[i + 2] != NULL; i += 3) {
		snprintf(path, sizeof(path), "%s/%s", dir, files[i]);
		if (access(path, R_OK) == 0)
			continue;
		if ((rv = store_media_get(s, 0, character, files[i + 1],
		    &md)) != 0)
			return rv == STORE_NOTFOUND ? store_err(s, "%s: not in "
			    "the store", files[i]) : -1;
		snprintf(tmp, sizeof(tmp), "%s/.%s.%ld", dir, files[i],
		    (long)getpid());
		rv = file_write(path, tmp, md.bytes, md.len, err, sizeof(err));
		store_media_free(&md);
		if (rv == -1)
			return store_err(s, "%s", err);
	}
	return 0;
}
