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
 * Lip sync measured from the rendered pixels: speak a text with a
 * character, render every frame in photo mode at the photo's size, and
 * correlate how far the mouth and chin region has changed from the
 * neutral face with the loudness of the speech in that frame. TAP.
 *
 * usage: lipsync CHARACTER-DIR "text"
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "character.h"
#include "face_render.h"
#include "mask.h"
#include "speech.h"
#include "tap.h"

static double
pearson(const double *a, const double *b, size_t n)
{
	double	ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
	size_t	i;

	for (i = 0; i < n; i++) {
		ma += a[i];
		mb += b[i];
	}
	ma /= (double)n;
	mb /= (double)n;
	for (i = 0; i < n; i++) {
		sab += (a[i] - ma) * (b[i] - mb);
		saa += (a[i] - ma) * (a[i] - ma);
		sbb += (b[i] - mb) * (b[i] - mb);
	}
	return saa > 0 && sbb > 0 ? sab / sqrt(saa * sbb) : 0;
}

/*
 * The lag of mouth motion behind loudness, -2 to +2 frames, whose
 * correlation is best; each lag's r is shown.
 */
static double
lag_best(const double *motion, const double *loud, size_t n, int *best_lag)
{
	double	best = -2;
	int	lag;

	*best_lag = 99;
	for (lag = -2; lag <= 2; lag++) {
		size_t	off = (size_t)(lag < 0 ? -lag : lag);
		double	r;

		if (off >= n)
			continue;
		r = lag >= 0 ? pearson(motion + off, loud, n - off) :
		    pearson(motion, loud + off, n - off);
		tap_diag("lag %+d frames: r = %.3f", lag, r);
		if (r > best) {
			best = r;
			*best_lag = lag;
		}
	}
	return best;
}

int
main(int argc, char *argv[])
{
	struct speech_result	 sr;
	struct anim_opts	 ao;
	struct fap_stream	 fs;
	struct character	 c;
	struct face_render_opts	 fo;
	struct face_render	 fr;
	struct mesh		 cur;
	struct mask		 m;
	struct image		 neutral;
	char			 err[1024], path[4096], *buf;
	double			*motion, *loud, best;
	size_t			 n, i, len;
	int			 x0, x1, y0, y1, best_lag;
	FILE			*fp;

	if (argc != 3)
		return 2;
	if (character_load(argv[1], &c, err, sizeof(err)) == -1) {
		tap_ok(0, "load character: %s", err);
		return tap_done();
	}
	snprintf(path, sizeof(path), "%s/mask.txt", argv[1]);
	if ((fp = fopen(path, "r")) == NULL || (buf = malloc(65536)) == NULL)
		return 1;
	len = fread(buf, 1, 65535, fp);
	fclose(fp);
	if (mask_parse(buf, len, &m, err, sizeof(err)) == -1) {
		tap_ok(0, "mask: %s", err);
		return tap_done();
	}
	free(buf);
	if (speech_init("en", err, sizeof(err)) == -1 ||
	    speech_synth(argv[2], NULL, &sr, err, sizeof(err)) == -1) {
		tap_ok(0, "speech: %s", err);
		return tap_done();
	}
	anim_opts_init(&ao);
	ao.fps = 25;
	ao.blinks = ao.head = ao.brows = 0;	/* only the mouth moves */
	if (anim_build(&sr, NULL, 0, &ao, &fs, err, sizeof(err)) == -1) {
		tap_ok(0, "anim: %s", err);
		return tap_done();
	}
	face_render_opts_defaults(&fo);
	fo.mode = FACE_RENDER_PHOTO;
	fo.w = fo.h = 0;
	if (face_render_init(&fr, &fo, &c.model.mesh, &c.photo, err,
	    sizeof(err)) == -1 || face_model_mesh_init(&c.model, &cur) == -1) {
		tap_ok(0, "render: %s", err);
		return tap_done();
	}
	/* The mouth and chin: lip corners, upper lip to below the chin. */
	x0 = (int)m.x[MASK_FP_8_4];
	x1 = (int)m.x[MASK_FP_8_3];
	y0 = (int)m.y[MASK_FP_8_1];
	y1 = (int)(m.y[MASK_FP_2_1] + 0.3 * (m.y[MASK_FP_2_1] -
	    m.y[MASK_FP_8_1]));
	if (y1 > c.photo.h)
		y1 = c.photo.h;
	{
		struct fap_frame	z;

		fap_frame_clear(&z);
		face_model_deform(&c.model, &z, &cur);
		face_render_frame(&fr, &cur, err, sizeof(err));
		image_copy(&neutral, &fr.t.color);
	}
	n = fs.nframes;
	motion = calloc(n, sizeof(double));
	loud = calloc(n, sizeof(double));
	for (i = 0; i < n; i++) {
		struct fap_frame	f = fs.frames[i];
		size_t			s0, s1, k;
		double			sum = 0;

		if (f.set[1] && f.set[3])
			f.set[1] = 0;	/* as the pipeline draws it */
		face_model_deform(&c.model, &f, &cur);
		face_render_frame(&fr, &cur, err, sizeof(err));
		for (int y = y0; y < y1; y++)
			for (int x = x0; x < x1; x++) {
				const uint8_t *p = fr.t.color.px +
				    (size_t)y * fr.t.color.stride + x * 4;
				const uint8_t *q = neutral.px +
				    (size_t)y * neutral.stride + x * 4;

				sum += abs(p[0] - q[0]) + abs(p[1] - q[1]) +
				    abs(p[2] - q[2]);
			}
		motion[i] = sum / ((double)(x1 - x0) * (y1 - y0));
		s0 = (size_t)((double)i / ao.fps * SPEECH_SAMPLE_RATE);
		s1 = (size_t)((double)(i + 1) / ao.fps * SPEECH_SAMPLE_RATE);
		if (s1 > sr.nsamples)
			s1 = sr.nsamples;
		sum = 0;
		for (k = s0; k < s1; k++)
			sum += (double)sr.pcm[k] * sr.pcm[k];
		loud[i] = s1 > s0 ? sqrt(sum / (double)(s1 - s0)) : 0;
	}
	best = lag_best(motion, loud, n, &best_lag);
	tap_ok(n > 10, "%zu frames rendered in photo mode at %dx%d", n,
	    c.photo.w, c.photo.h);
	tap_ok(best >= 0.5, "mouth motion follows loudness: r = %.3f "
	    "(want >= 0.5)", best);
	tap_ok(best_lag >= -1 && best_lag <= 1, "best lag %+d frames "
	    "(want within one)", best_lag);
	free(motion);
	free(loud);
	image_free(&neutral);
	mesh_free(&cur);
	face_render_free(&fr);
	fap_stream_free(&fs);
	speech_result_free(&sr);
	character_free(&c);
	return tap_done();
}
