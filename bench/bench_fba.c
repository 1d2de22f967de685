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
 * Usage: bench_fba [-g gap] [-t tol] [-q FAP=MULT,...] [-o outdir]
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
	if (fba_psnr_compare(c, fs, &dec, 176, 144, &avg, &min, &worst, err,
	    sizeof(err)) == -1) {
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

static __attribute__((unused)) long
file_size(const char *path)
{
	struct stat	st;

	return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

int
main(int argc, char *argv[])
{
	struct character	 c;
	struct fap_stream	 fs;
	struct fba_opts		 o, lo;
	char			 dir[512], cdir[600], err[2048];
	const char		*quant = NULL, *odir = NULL;
	double			 secs;
	int			 gap = -1, tol = -1, rv = 1;
	const struct bench_opt	 opts[] = {
		{ .ch = 'g', .i = &gap }, { .ch = 't', .i = &tol },
		{ .ch = 'q', .s = &quant }, { .ch = 'o', .s = &odir },
		{ .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, "usage: bench_fba [-g gap] "
	    "[-t tol] [-q FAP=MULT,...] [-o outdir]\n") == -1)
		return 2;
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
	    sizeof(err)) == -1 || fba_psnr_track(FBA_PSNR_TEXT, 25, &fs,
	    &secs, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_fba: %s\n", err);
		return 1;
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
	fap_stream_free(&fs);
	character_free(&c);
	if (odir == NULL)
		bench_rmtree(dir);
	return rv;
}
