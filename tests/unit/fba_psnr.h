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
 * Shared by tests/unit/t_fba_psnr.c and bench/bench_fba.c: a character
 * built from a test photo, the FAP track of a spoken text, and the 3D
 * renders (176x144, the head framed) of two FAP streams compared frame
 * by frame. Header-only, static functions.
 */

#ifndef LM_FBA_PSNR_H
#define LM_FBA_PSNR_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "character.h"
#include "face_model.h"
#include "face_render.h"
#include "fap.h"
#include "speech.h"

/* 25 words, bench/bench_say.c's message. */
#define FBA_PSNR_TEXT	"Please bring twelve purple balloons. Tomorrow " \
	"evening little Robert turns eight; cousins, uncles and friends " \
	"gather around grandma's garden table for chocolate cake, music, " \
	"games."

/* tests/data/photo/NAME.jpg and .mask adapted into dir. */
static __attribute__((unused)) int
fba_psnr_character(const char *srcdir, const char *name, const char *dir,
    struct character *c, char *err, size_t errlen)
{
	char	 path[1024], model[1024];
	char	*buf[2] = { NULL, NULL };
	size_t	 n[2] = { 0, 0 };
	FILE	*fp;
	int	 i, rv = -1;

	for (i = 0; i < 2; i++) {
		snprintf(path, sizeof(path), "%s/tests/data/photo/%s.%s",
		    srcdir, name, i ? "mask" : "jpg");
		if ((fp = fopen(path, "rb")) == NULL) {
			snprintf(err, errlen, "%s: cannot open", path);
			goto out;
		}
		buf[i] = malloc(1 << 20);
		n[i] = buf[i] ? fread(buf[i], 1, 1 << 20, fp) : 0;
		fclose(fp);
		if (n[i] == 0) {
			snprintf(err, errlen, "%s: cannot read", path);
			goto out;
		}
	}
	character_generic_path(model, sizeof(model));
	if (character_build(buf[0], n[0], buf[1], n[1], model, dir, NULL, err,
	    errlen) != 0 || character_load(dir, c, err, errlen) != 0)
		goto out;
	rv = 0;
out:
	free(buf[0]);
	free(buf[1]);
	return rv;
}

/* The animation of text at fps, as livemail say makes it (seed 1). */
static __attribute__((unused)) int
fba_psnr_track(const char *text, int fps, struct fap_stream *fs,
    double *seconds, char *err, size_t errlen)
{
	struct speech_opts	so;
	struct speech_result	sr;
	struct anim_opts	ao;
	static int		inited;	/* espeak-ng: once a process */
	int			rv;

	if (!inited && speech_init(NULL, err, errlen) == -1)
		return -1;
	inited = 1;
	speech_opts_init(&so);
	memset(&sr, 0, sizeof(sr));
	if (speech_synth(text, &so, &sr, err, errlen) == -1)
		return -1;
	anim_opts_init(&ao);
	ao.fps = fps;
	ao.seed = 1;
	rv = anim_build(&sr, NULL, 0, &ao, fs, err, errlen);
	*seconds = speech_duration(&sr);
	speech_result_free(&sr);
	return rv;
}

/*
 * How a frame is deformed: as `livemail say` and `play` do (low-level
 * lips win over the viseme, pipeline.c), or as `livemail render` and the
 * page's 3D player do (FAP 1 and 2 averaged with the low-level FAPs,
 * face_model_deform()).
 */
enum fba_psnr_rule {
	FBA_PSNR_PIPELINE,
	FBA_PSNR_RENDER
};

/* Frame f of the stream deformed by rule, rendered. */
static int
fba_psnr_render(struct face_render *fr, const struct character *c,
    const struct fap_frame *in, struct mesh *cur, enum fba_psnr_rule rule,
    char *err, size_t errlen)
{
	struct fap_frame	f = *in;

	if (rule == FBA_PSNR_PIPELINE && f.set[1] && (f.set[3] || f.set[4] ||
	    f.set[5]))
		f.set[1] = 0;
	if (face_model_deform(&c->model, &f, cur) == -1) {
		snprintf(err, errlen, "deform failed");
		return -1;
	}
	return face_render_frame(fr, cur, err, errlen);
}

static double
fba_psnr_mse(const struct image *a, const struct image *b)
{
	double	s = 0, d;
	int	x, y, k;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++)
			for (k = 0; k < 3; k++) {
				d = (double)a->px[(size_t)y * a->stride +
				    (size_t)x * a->channels + k] -
				    b->px[(size_t)y * b->stride +
				    (size_t)x * b->channels + k];
				s += d * d;
			}
	return s / ((double)a->w * a->h * 3);
}

static double
fba_psnr_db(double mse)
{
	return mse <= 0 ? 99 : fmin(99, 10 * log10(255.0 * 255.0 / mse));
}

/*
 * The 3D renders (w x h) of ref and test, frame by frame: *avg is the
 * PSNR of the mean squared error over all frames, *min the worst
 * frame's PSNR (at *worst); 99 for identical frames.
 */
static __attribute__((unused)) int
fba_psnr_compare(const struct character *c, const struct fap_stream *ref,
    const struct fap_stream *test, int w, int h, enum fba_psnr_rule rule,
    double *avg, double *min, size_t *worst, char *err, size_t errlen)
{
	struct face_render_opts	 fo;
	struct face_render	 fa, fb;
	struct mesh		 ma, mb;
	double			 sum = 0, mse, worstmse = 0;
	size_t			 i;
	int			 rv = -1;

	if (ref->nframes != test->nframes) {
		snprintf(err, errlen, "%zu frames against %zu", ref->nframes,
		    test->nframes);
		return -1;
	}
	memset(&ma, 0, sizeof(ma));
	memset(&mb, 0, sizeof(mb));
	face_render_opts_defaults(&fo);
	fo.mode = FACE_RENDER_3D;
	fo.w = w;
	fo.h = h;
	if (face_render_init(&fa, &fo, &c->model.mesh, &c->photo, err,
	    errlen) == -1)
		return -1;
	if (face_render_init(&fb, &fo, &c->model.mesh, &c->photo, err,
	    errlen) == -1) {
		face_render_free(&fa);
		return -1;
	}
	if (face_model_mesh_init(&c->model, &ma) == -1 ||
	    face_model_mesh_init(&c->model, &mb) == -1)
		goto out;
	*worst = 0;
	for (i = 0; i < ref->nframes; i++) {
		if (fba_psnr_render(&fa, c, &ref->frames[i], &ma, rule, err,
		    errlen) == -1 || fba_psnr_render(&fb, c, &test->frames[i],
		    &mb, rule, err, errlen) == -1)
			goto out;
		mse = fba_psnr_mse(&fa.t.color, &fb.t.color);
		sum += mse;
		if (mse > worstmse) {
			worstmse = mse;
			*worst = i;
		}
	}
	*avg = fba_psnr_db(sum / (double)ref->nframes);
	*min = fba_psnr_db(worstmse);
	rv = 0;
out:
	mesh_free(&ma);
	mesh_free(&mb);
	face_render_free(&fa);
	face_render_free(&fb);
	return rv;
}

#endif
