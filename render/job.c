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
 * One render job, in its own child process: load the message and its
 * character, run the pipeline into a scratch folder, put every medium
 * into the store, and complete the job.
 */

#include <sys/resource.h>
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <sodium.h>

#include "character.h"
#include "clock.h"
#include "log.h"
#include "pipeline.h"
#include "job.h"
#include "speech.h"
#include "store.h"

/* What every message gets: the outputs its pages and deliveries use. */
static const enum pipeline_kind job_kinds[] = {
	PIPELINE_GIF, PIPELINE_3GP, PIPELINE_MP4, PIPELINE_WAV, PIPELINE_FAP,
	PIPELINE_PNG, PIPELINE_WBMP, PIPELINE_FBA, PIPELINE_OGG, PIPELINE_M4A,
	PIPELINE_AMR
};
/* The model's address: the first 128 bits of its SHA-256, in hex. */
#define JOB_MODEL_HASH	32
#define JOB_NKINDS	(sizeof(job_kinds) / sizeof(job_kinds[0]))
#define JOB_GIF_LARGE	(1024 * 1024)	/* bytes: larger than its use */

int
render_job_init(const struct conf *conf, char *err, size_t errlen)
{
	/* Once per worker: every job's child starts from this state. */
	return speech_init(conf->render.default_voice, err, errlen);
}

/*
 * This process's CPU time and its time runnable but waiting for a CPU
 * (the second field of Linux's /proc/self/schedstat, in ns). A fresh
 * child starts both at zero, so they cover the job alone.
 */
static void
job_cpu(struct render_job_times *t)
{
	struct rusage		 ru;
	unsigned long long	 run, wait;
	FILE			*fp;

	getrusage(RUSAGE_SELF, &ru);
	t->cpu = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6 +
	    ru.ru_stime.tv_sec + ru.ru_stime.tv_usec * 1e-6;
	t->runq = -1;
	if ((fp = fopen("/proc/self/schedstat", "r")) != NULL) {
		if (fscanf(fp, "%llu %llu", &run, &wait) == 2)
			t->runq = wait * 1e-9;
		fclose(fp);
	}
}

static int
job_slurp(const char *path, uint8_t **buf, size_t *len)
{
	struct stat	st;
	ssize_t		n;
	size_t		got = 0;
	int		fd;

	if ((fd = open(path, O_RDONLY | O_CLOEXEC)) == -1)
		return -1;
	if (fstat(fd, &st) == -1 || (*buf = malloc((size_t)st.st_size + 1)) ==
	    NULL) {
		close(fd);
		return -1;
	}
	while (got < (size_t)st.st_size &&
	    (n = read(fd, *buf + got, (size_t)st.st_size - got)) > 0)
		got += (size_t)n;
	close(fd);
	*len = got;
	return 0;
}

/*
 * The character's glTF model as character media "glb" under its hash
 * (livemail-wapd(8), /g/HASH.glb), unless it is there already: the
 * page's 3D player loads it once for all the character's messages.
 */
static int
job_model(struct store *s, int64_t character, const char *mdir, char *err,
    size_t errlen)
{
	struct store_media	 md;
	unsigned char		 h[crypto_hash_sha256_BYTES];
	char			 path[CONF_PATH + 320], hex[2 * sizeof(h) + 1];
	uint8_t			*buf;
	size_t			 len;
	int			 rv;

	snprintf(path, sizeof(path), "%s/face.glb", mdir);
	if (job_slurp(path, &buf, &len) == -1) {
		snprintf(err, errlen, "face.glb: %s", strerror(errno));
		return -1;
	}
	crypto_hash_sha256(h, buf, len);
	sodium_bin2hex(hex, sizeof(hex), h, sizeof(h));
	hex[JOB_MODEL_HASH] = '\0';
	rv = store_media_stat(s, 0, character, "glb", &md);
	if (rv == 0 && strcmp(md.etag, hex) == 0) {
		free(buf);
		return 0;
	}
	rv = store_media_put_etag(s, 0, character, "glb", "model/gltf-binary",
	    hex, buf, len);
	free(buf);
	if (rv != 0) {
		snprintf(err, errlen, "store: %s", store_errmsg(s));
		return -1;
	}
	return 0;
}

/*
 * DATA/characters/ID from the store where this host has no folder for
 * it (made on another host); a folder here, even broken, is the one.
 */
static int
job_folder(struct store *s, const struct store_character *ch,
    const char *data, const char *mdir)
{
	char	path[CONF_PATH + 320];

	if (access(mdir, F_OK) == 0)
		return 0;
	snprintf(path, sizeof(path), "%s/characters", data);
	(void)mkdir(path, 0750);
	return store_media_get_files(s, ch->id, mdir, character_files);
}

/* Each output of the job into the store as the message's media. */
static int
job_store_outs(struct store *s, const struct store_job *job, int64_t msg,
    char paths[][CONF_PATH + 96], char *reason, size_t reasonlen)
{
	size_t	i;

	for (i = 0; i < JOB_NKINDS; i++) {
		uint8_t	*buf;
		size_t	 len;

		if (job_slurp(paths[i], &buf, &len) == -1) {
			snprintf(reason, reasonlen, "output lost");
			return RENDER_JOB_RETRY;
		}
		/* Over 1 MB a GIF goes by no MMS and few mailboxes: say so. */
		if (job_kinds[i] == PIPELINE_GIF && len > JOB_GIF_LARGE)
			log_warnx("job-%" PRId64 " render large-output kind=gif "
			    "bytes=%zu limit=%d message=%" PRId64, job->id, len,
			    JOB_GIF_LARGE, msg);
		if (store_media_put(s, msg, 0, pipeline_kind_ext(job_kinds[i]),
		    pipeline_kind_mime(job_kinds[i]), buf, len) != 0) {
			free(buf);
			snprintf(reason, reasonlen, "store: %s",
			    store_errmsg(s));
			return RENDER_JOB_RETRY;
		}
		free(buf);
	}
	return RENDER_JOB_OK;
}

int
render_job_run(const struct conf *conf, struct store *s,
    const struct store_job *job, struct render_job_times *t, char *reason,
    size_t reasonlen)
{
	struct store_message	*m;
	struct store_character	 ch;
	struct character	 c;
	struct pipeline_opts	 po;
	struct pipeline_out	 outs[JOB_NKINDS];
	struct pipeline_stats	 st;
	char			 dir[CONF_PATH + 64], mdir[CONF_PATH + 300];
	char			 paths[JOB_NKINDS][CONF_PATH + 96], err[1024];
	size_t			 i;
	int			 rv = RENDER_JOB_RETRY;
	double			 t0 = clock_mono_sec(), t1;

	memset(t, 0, sizeof(*t));
	if ((m = malloc(sizeof(*m))) == NULL) {
		snprintf(reason, reasonlen, "out of memory");
		return RENDER_JOB_RETRY;
	}
	if (store_message_get_id(s, job->message, m) != 0) {
		snprintf(reason, reasonlen, "message gone");
		free(m);
		return RENDER_JOB_BAD;
	}
	if (store_character_get(s, m->character, &ch) != 0) {
		snprintf(reason, reasonlen, "the character was deleted");
		free(m);
		return RENDER_JOB_BAD;
	}
	snprintf(mdir, sizeof(mdir), "%s/%s", conf->data_dir, ch.model);
	/* Made on another host: the folder comes from the store. */
	if (job_folder(s, &ch, conf->data_dir, mdir) == -1)
		log_warnx("job-%" PRId64 " render character-fetch reason=\"%s\"",
		    job->id, store_errmsg(s));
	if (character_load(mdir, &c, err, sizeof(err)) == -1) {
		log_warnx("job-%" PRId64 " render character-load reason=\"%s\"",
		    job->id, err);
		snprintf(reason, reasonlen, "the character cannot be loaded");
		free(m);
		return RENDER_JOB_BAD;
	}
	snprintf(dir, sizeof(dir), "%s/tmp/job-%" PRId64, conf->data_dir,
	    job->id);
	{
		char	tmp[CONF_PATH + 16];

		snprintf(tmp, sizeof(tmp), "%s/tmp", conf->data_dir);
		mkdir(tmp, 0750);
		mkdir(dir, 0750);
	}
	for (i = 0; i < JOB_NKINDS; i++) {
		snprintf(paths[i], sizeof(paths[i]), "%s/message.%s", dir,
		    pipeline_kind_ext(job_kinds[i]));
		outs[i].kind = job_kinds[i];
		outs[i].path = paths[i];
	}
	pipeline_opts_init(&po);
	po.fps = conf->render.fps;
	if (m->voice[0] != '\0')
		po.speech.voice = m->voice;
	store_message_progress(s, m->id, STORE_MSG_RENDERING, 10, NULL);
	memset(&st, 0, sizeof(st));
	t1 = clock_mono_sec();
	t->setup = t1 - t0;
	rv = pipeline_say(&c, m->text, &po, outs, JOB_NKINDS, &st, err,
	    sizeof(err));
	if (rv != 0) {
		snprintf(reason, reasonlen, "%s", err);
		rv = rv == PIPELINE_EBAD ? RENDER_JOB_BAD : RENDER_JOB_RETRY;
		goto done;
	}
	t->speech = st.t_speech;
	t->anim = st.t_anim;
	t->frames = st.t_frames;
	t->encode = st.t_encode;
	t1 = clock_mono_sec();
	store_message_progress(s, m->id, STORE_MSG_RENDERING, 90, NULL);
	if ((rv = job_store_outs(s, job, m->id, paths, reason,
	    reasonlen)) != RENDER_JOB_OK)
		goto done;
	if (job_model(s, m->character, mdir, err, sizeof(err)) == -1) {
		/* The 2D media stand without it: say so, do not fail. */
		log_warnx("job-%" PRId64 " render model reason=\"%s\"",
		    job->id, err);
	}
	if (store_job_complete(s, job->id) != 0) {
		snprintf(reason, reasonlen, "store: %s", store_errmsg(s));
		rv = RENDER_JOB_RETRY;
		goto done;
	}
	rv = RENDER_JOB_OK;
	t->store = clock_mono_sec() - t1;
	job_cpu(t);
done:
	for (i = 0; i < JOB_NKINDS; i++)
		unlink(paths[i]);
	rmdir(dir);
	character_free(&c);
	free(m);
	return rv;
}
