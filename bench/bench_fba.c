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
 * The 3D message's figures (livemail-fba(5)): the 25-word message's FAP
 * track as .fba at 25 fps, its bit rate against the paper's 0.3 kbit/s
 * and its 3D render (176x144) against the unquantised one's (PSNR);
 * then, for 10 s of speech, the bytes of the model, the .fba stream and
 * the Opus speech against the paper's ~50 KB, 0.3 and 13 kbit/s, and
 * the same message as 3GP and as MP4.
 * Usage: bench_fba [-g gap] [-t tol] [-q FAP=MULT,...] [-n runs]
 *     [-b runs] [-r 1] [-x text] [-o outdir]
 * -b: only each output's own CPU in the render budget (runs of each).
 * -r 1: only the first table (the rate and PSNR), to try options;
 * -x: another text than the 25-word message for it.
 */

#include <sys/stat.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "bench.h"
#include "clock.h"
#include "fba.h"
#include "fba_psnr.h"
#include "pipeline.h"
#include "audio_enc.h"
#include "speech.h"
#include "video_enc.h"

#ifndef BENCH_SRCDIR
#define BENCH_SRCDIR	"."
#endif

/* "3=4,48=2": step multipliers by FAP into o. */
static int
quant_arg(const char *s, struct fba_opts *o)
{
	int	j, m, n;

	while (*s != '\0') {
		if (sscanf(s, "%d=%d%n", &j, &m, &n) != 2 || j < 3 ||
		    j > FAP_COUNT || m < 1 || m > FBA_MAX_QUANT)
			return -1;
		o->quant[j] = (uint8_t)m;
		s += n;
		if (*s == ',')
			s++;
	}
	return 0;
}

/* The track through the coder and back; its rate and PSNR printed. */
static int
rate_psnr(const struct character *c, const struct fap_stream *fs,
    double secs, const struct fba_opts *o, const char *name)
{
	struct fap_stream	 dec;
	uint8_t			*buf;
	size_t			 len, worst;
	double			 avg, min, t0, te, td;
	char			 err[512];

	t0 = clock_mono_sec();
	if (fba_encode(fs, o, &buf, &len, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_fba: %s\n", err);
		return -1;
	}
	te = clock_mono_sec() - t0;
	t0 = clock_mono_sec();
	if (fba_decode(buf, len, &dec, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_fba: decode: %s\n", err);
		free(buf);
		return -1;
	}
	td = clock_mono_sec() - t0;
	free(buf);
	if (fba_psnr_compare(c, fs, &dec, 176, 144, FBA_PSNR_RENDER, &avg,
	    &min, &worst, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_fba: %s\n", err);
		fap_stream_free(&dec);
		return -1;
	}
	fap_stream_free(&dec);
	printf("%-10s %6zu %8.3f %8.3f %7.1f %7.1f %6zu %7.2f %7.2f\n", name,
	    len, len * 8 / secs / 1000, len * 8 / (fs->nframes / fs->fps) /
	    1000, avg, min, worst, te * 1e3, td * 1e3);
	return 0;
}

static long
file_size(const char *path)
{
	struct stat	st;

	return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* The outputs of renderd (render/job.c): the first 7 before the 3D ones. */
static const enum pipeline_kind all_kinds[] = {
	PIPELINE_GIF, PIPELINE_3GP, PIPELINE_MP4, PIPELINE_WAV, PIPELINE_FAP,
	PIPELINE_PNG, PIPELINE_WBMP, PIPELINE_FBA, PIPELINE_OGG, PIPELINE_M4A
};
#define NKINDS	(sizeof(all_kinds) / sizeof(all_kinds[0]))
/* Every output renderd makes (render/job.c): the ten and the .amr. */
static const enum pipeline_kind job_kinds[] = {
	PIPELINE_GIF, PIPELINE_3GP, PIPELINE_MP4, PIPELINE_WAV, PIPELINE_FAP,
	PIPELINE_PNG, PIPELINE_WBMP, PIPELINE_FBA, PIPELINE_OGG, PIPELINE_M4A,
	PIPELINE_AMR
};
#define NJOB	(sizeof(job_kinds) / sizeof(job_kinds[0]))
#define RUNS	15		/* most runs of table 2 */

static int	runs = 7;
static int	only_budget;	/* -b N: N runs of the 10 outputs alone */
static int	only_rate;	/* -r 1: the first table alone */

/* The message into dir once as renderd makes it: CPU seconds, or -1. */
static double
budget_once(const struct character *c, const char *dir,
    const enum pipeline_kind *kinds, size_t nk, const char *coder,
    struct pipeline_stats *st)
{
	struct pipeline_opts	po;
	struct pipeline_out	outs[NJOB];
	char			paths[NJOB][600], err[512];
	double			c0;
	size_t			i;

	video_enc_aac_coder(coder);
	pipeline_opts_init(&po);	/* 176x144, 12 fps: renderd's */
	for (i = 0; i < nk; i++) {
		snprintf(paths[i], sizeof(paths[i]), "%s/budget.%s", dir,
		    pipeline_kind_ext(kinds[i]));
		outs[i].kind = kinds[i];
		outs[i].path = paths[i];
	}
	c0 = bench_cpu();
	if (pipeline_say(c, FBA_PSNR_TEXT, &po, outs, nk, st, err,
	    sizeof(err)) != 0) {
		fprintf(stderr, "bench_fba: %s\n", err);
		video_enc_aac_coder(NULL);
		return -1;
	}
	c0 = bench_cpu() - c0;
	video_enc_aac_coder(NULL);
	return c0;
}

/* Median CPU seconds of runs, or -1. */
static double
budget_of(const struct character *c, const char *dir,
    const enum pipeline_kind *kinds, size_t nk, const char *coder)
{
	struct pipeline_stats	st;
	double			cpu[RUNS], sp[RUNS], fr[RUNS], en[RUNS];
	int			r;

	for (r = 0; r < runs; r++) {
		if ((cpu[r] = budget_once(c, dir, kinds, nk, coder, &st)) < 0)
			return -1;
		sp[r] = st.t_speech + st.t_anim;
		fr[r] = st.t_frames;
		en[r] = st.t_encode;
	}
	if (nk == NKINDS && kinds == all_kinds && strcmp(coder, "fast") == 0)
		printf("  (all, fast: speech+animation %.1f ms, frames %.1f ms, "
		    "encoding %.1f ms, wall clock)\n", bench_median(sp, runs) *
		    1e3, bench_median(fr, runs) * 1e3, bench_median(en, runs) *
		    1e3);
	return bench_median(cpu, runs);
}

static double
budget(const struct character *c, const char *dir, size_t nk,
    const char *coder)
{
	return budget_of(c, dir, all_kinds, nk, coder);
}

/*
 * Each output's own CPU: with the .fap against the .fap alone, runs
 * taken in turn so the machine's load falls on all alike (the GIF, 3GP
 * and MP4 each carry the frames, rendered once when all are made).
 */
static int
budget_each(const struct character *c, const char *dir)
{
	enum pipeline_kind	k[2] = { PIPELINE_FAP, PIPELINE_FAP };
	double			t[NKINDS + 2][RUNS], m[NKINDS + 2];
	size_t			i, base = 0;
	int			r;

	for (r = 0; r < runs; r++)
		for (i = 0; i <= NKINDS + 1; i++) {
			k[1] = i < NKINDS ? all_kinds[i] : PIPELINE_FAP;
			if (i == NKINDS)
				t[i][r] = budget_once(c, dir, all_kinds, NKINDS,
				    "fast", NULL);
			else if (i == NKINDS + 1)
				t[i][r] = budget_once(c, dir, job_kinds, NJOB,
				    "fast", NULL);
			else
				t[i][r] = budget_once(c, dir, k, k[1] ==
				    PIPELINE_FAP ? 1 : 2, "fast", NULL);
			if (t[i][r] < 0)
				return -1;
			if (i < NKINDS && k[1] == PIPELINE_FAP)
				base = i;
		}
	for (i = 0; i <= NKINDS + 1; i++)
		m[i] = bench_median(t[i], runs) * 1e3;
	printf("each output's own CPU ms, fast (with the .fap less the .fap "
	    "alone, %.1f ms: speech, animation):", m[base]);
	for (i = 0; i < NKINDS; i++)
		if (i != base)
			printf(" %s %.1f", pipeline_kind_ext(all_kinds[i]),
			    m[i] - m[base]);
	printf("\nall 10 together %.1f ms (target 200: %s)\n", m[NKINDS],
	    m[NKINDS] <= 200 ? "met" : "NOT met");
	printf("every output of renderd (the 10 and the .amr) %.1f ms CPU "
	    "(target 200: %s)\n", m[NKINDS + 1], m[NKINDS + 1] <= 200 ?
	    "met" : "NOT met");
	return 0;
}

/*
 * Table 2, the render budget (livemail-renderd(8)): every output of a
 * message in one process, FFmpeg's default AAC coder against "fast".
 */
static int
budget_table(const struct character *c, const char *dir)
{
	double	b7, b10, a7, a10;

	printf("2. the render budget: the 25-word message at 176x144, 12 fps, "
	    "CPU ms (median of %d; target <= 200 ms for every output)\n",
	    runs);
	if ((b7 = budget(c, dir, 7, "twoloop")) < 0 ||
	    (b10 = budget(c, dir, NKINDS, "twoloop")) < 0 ||
	    (a7 = budget(c, dir, 7, "fast")) < 0 ||
	    (a10 = budget(c, dir, NKINDS, "fast")) < 0)
		return -1;
	printf("%-44s %8s %8s\n", "outputs", "twoloop", "fast");
	printf("%-44s %8.1f %8.1f\n", "gif 3gp mp4 wav fap png wbmp (before)",
	    b7 * 1e3, a7 * 1e3);
	printf("%-44s %8.1f %8.1f\n", "+ fba ogg m4a (m4a remuxed from the mp4)",
	    b10 * 1e3, a10 * 1e3);
	printf("before (7 outputs, twoloop) %.1f ms; after (10, fast) %.1f ms; "
	    "target 200: %s\n", b7 * 1e3, a10 * 1e3, a10 <= 0.2 ? "met" :
	    "NOT met");
	if (budget_each(c, dir) == -1)
		return -1;
	printf("\n");
	return 0;
}

/* Table 3: 10 s of speech as the 3D message and as video. */
static int
sizes_table(const char *cdir, const char *dir, const struct fap_stream *fs,
    double secs, const struct character *c)
{
	struct pipeline_opts	po;
	struct pipeline_out	outs[4];
	const char		*ext[4] = { "fba", "ogg", "3gp", "mp4" };
	char			paths[4][600], err[512], glb[700];
	long			sz[4], model;
	double			k = 10 / secs;
	size_t			i;

	(void)fs;
	pipeline_opts_init(&po);
	po.fps = 25;
	for (i = 0; i < 4; i++) {
		snprintf(paths[i], sizeof(paths[i]), "%s/m.%s", dir, ext[i]);
		outs[i].kind = (enum pipeline_kind)pipeline_kind_of(paths[i]);
		outs[i].path = paths[i];
	}
	if (pipeline_say(c, FBA_PSNR_TEXT, &po, outs, 4, NULL, err,
	    sizeof(err)) != 0) {
		fprintf(stderr, "bench_fba: %s\n", err);
		return -1;
	}
	for (i = 0; i < 4; i++)
		sz[i] = file_size(paths[i]);
	snprintf(glb, sizeof(glb), "%s/face.glb", cdir);
	model = file_size(glb);
	printf("3. 10 s of speech (the 25-word message, %.2f s, scaled by "
	    "%.3f), bytes\n", secs, k);
	printf("%-28s %9s %9s %10s\n", "part", "bytes", "kbit/s", "paper");
	printf("%-28s %9ld %9s %10s\n", "model (face.glb, once)", model, "-",
	    "~50 KB");
	printf("%-28s %9.0f %9.3f %10s\n", "FAP stream (.fba, 25 fps)",
	    sz[0] * k, sz[0] * 8 / secs / 1000, "0.3 kbit/s");
	printf("%-28s %9.0f %9.2f %10s\n", "speech (Opus in Ogg)", sz[1] * k,
	    sz[1] * 8 / secs / 1000, "13 kbit/s");
	printf("%-28s %9.0f %9.2f %10s\n", "3D message (stream+speech)",
	    (sz[0] + sz[1]) * k, (sz[0] + sz[1]) * 8 / secs / 1000, "");
	printf("%-28s %9.0f %9.2f %10s\n", "same message as 3GP", sz[2] * k,
	    sz[2] * 8 / secs / 1000, "");
	printf("%-28s %9.0f %9.2f %10s\n", "same message as MP4", sz[3] * k,
	    sz[3] * 8 / secs / 1000, "");
	printf("first 3D message (model+stream+speech): %.0f bytes; the MP4 is "
	    "%.1fx the stream+speech\n\n", model + (sz[0] + sz[1]) * k,
	    (double)sz[3] / (sz[0] + sz[1]));
	return 0;
}

int
main(int argc, char *argv[])
{
	struct character	 c;
	struct fap_stream	 fs;
	struct fba_opts		 o, lo;
	char			 dir[512], cdir[600], err[2048];
	const char		*quant = NULL, *odir = NULL;
	const char		*text = FBA_PSNR_TEXT;
	double			 secs;
	int			 gap = -1, tol = -1, rv = 1;
	const struct bench_opt	 opts[] = {
		{ .ch = 'g', .i = &gap }, { .ch = 't', .i = &tol },
		{ .ch = 'q', .s = &quant }, { .ch = 'o', .s = &odir },
		{ .ch = 'n', .i = &runs }, { .ch = 'b', .i = &only_budget },
		{ .ch = 'r', .i = &only_rate }, { .ch = 'x', .s = &text },
		{ .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, "usage: bench_fba [-g gap] "
	    "[-t tol] [-q FAP=MULT,...] [-n runs] [-b runs] [-r 1] "
	    "[-x text] [-o outdir]\n") == -1)
		return 2;
	if (runs < 1 || runs > RUNS) {
		fprintf(stderr, "bench_fba: -n %d: want 1 to %d\n", runs, RUNS);
		return 2;
	}
	av_log_set_level(AV_LOG_QUIET);
	fba_opts_init(&o);
	if (gap >= 0)
		o.gap = gap;
	if (tol >= 0)
		o.tol = tol;
	if (quant != NULL && quant_arg(quant, &o) == -1) {
		fprintf(stderr, "bench_fba: -q %s: want FAP=MULT,...\n", quant);
		return 2;
	}
	snprintf(dir, sizeof(dir), "%s", odir ? odir : "/tmp/bench_fba.XXXXXX");
	if (odir == NULL ? mkdtemp(dir) == NULL : mkdir(dir, 0755) == -1 &&
	    access(dir, W_OK) == -1) {
		perror(dir);
		return 1;
	}
	snprintf(cdir, sizeof(cdir), "%s/character", dir);
	if (fba_psnr_character(BENCH_SRCDIR, "astronaut-256", cdir, &c, err,
	    sizeof(err)) == -1 || fba_psnr_track(text, 25, &fs,
	    &secs, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_fba: %s\n", err);
		return 1;
	}
	if (only_budget > 0) {
		runs = only_budget > RUNS ? RUNS : only_budget;
		rv = budget_each(&c, dir) == -1;
		goto out;
	}
	printf("# bench_fba: the 25-word message, %zu frames at 25 fps, "
	    "%.2f s of speech\n", fs.nframes, secs);
	printf("1. the FAP track as .fba (paper: 0.3 kbit/s; target PSNR "
	    ">= 35 dB average, >= 30 every frame)\n");
	printf("%-10s %6s %8s %8s %7s %7s %6s %7s %7s\n", "coding", "bytes",
	    "kbit/s", "k/track", "psnr", "min", "worst", "enc ms", "dec ms");
	fba_opts_init(&lo);
	lo.lossless = 1;
	if (rate_psnr(&c, &fs, secs, &lo, "lossless") == 0 &&
	    rate_psnr(&c, &fs, secs, &o, "default") == 0)
		rv = 0;
	printf("\n");
	if (rv == 0 && !only_rate && (budget_table(&c, dir) == -1 ||
	    sizes_table(cdir, dir, &fs, secs, &c) == -1))
		rv = 1;
out:
	fap_stream_free(&fs);
	character_free(&c);
	if (odir == NULL)
		bench_rmtree(dir);
	return rv;
}
