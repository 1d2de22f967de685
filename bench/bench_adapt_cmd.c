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
 * bench_adapt_cmd: the whole `livemail adapt` of a 512x512 JPEG (issue
 * 3; target <= 50 ms, the paper's 7.16 s): as a process, fork and exec
 * of livemail reading, decoding, adapting and writing the seven files,
 * and in process, character_build() on the bytes; median of many runs.
 * Usage: bench_adapt_cmd [-n runs] [-l livemail] [photo mask]
 * Run it from the build folder; the photo defaults to the astronaut.
 */

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "bench.h"
#include "character.h"
#include "clock.h"

#ifndef BENCH_SRCDIR
#define BENCH_SRCDIR	"."
#endif
#define PAPER_ADAPT	7.16	/* s, Athlon XP 2800+ (MobiSys 2005) */
#define TARGET		0.050	/* s, issue 3 */
#define RUNS_MIN	20
#define RUNS_MAX	1000

/*
 * One `livemail adapt`, start to exit, and the CPU time it used (user
 * and system: what a shared machine's load does not add); -1 unless it
 * exits 0. With photo NULL, a usage error: start-up and exit alone.
 */
static double
run_cmd(const char *lm, const char *photo, const char *mask, const char *out,
    double *cpu)
{
	struct rusage	ru;
	double		t0 = clock_mono_sec();
	pid_t		pid;
	int		status, fd;

	if ((pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		if ((fd = open("/dev/null", O_WRONLY)) != -1)
			dup2(fd, STDOUT_FILENO);
		if (photo == NULL)	/* usage: start-up and exit only */
			dup2(fd, STDERR_FILENO);
		execl(lm, lm, "adapt", photo ? "--photo" : NULL, photo,
		    "--mask", mask, "--out", out, (char *)NULL);
		_exit(127);
	}
	if (wait4(pid, &status, 0, &ru) == -1 || !WIFEXITED(status))
		return -1;
	*cpu = bench_ru_cpu(&ru);
	if (WEXITSTATUS(status) != (photo ? 0 : 2))
		return -1;
	return clock_mono_sec() - t0;
}

static void
report(const char *what, double *t, int n)
{
	bench_sort(t, (size_t)n);
	printf("%s: median %.1f ms (min %.1f, p90 %.1f), target <= %.0f ms "
	    "%s; %.0f times faster than the paper's %.2f s\n", what,
	    t[n / 2] * 1e3, t[0] * 1e3, t[n * 9 / 10] * 1e3, TARGET * 1e3,
	    t[n / 2] <= TARGET ? "met" : "MISSED", PAPER_ADAPT / t[n / 2],
	    PAPER_ADAPT);
}

int
main(int argc, char *argv[])
{
	static double			 t[RUNS_MAX], tc[RUNS_MAX];
	static double			 tu[RUNS_MAX];
	static double			 ta[RUNS_MAX], td[RUNS_MAX];
	struct character_build_stats	 st;
	const char			*lm = "./livemail";
	const char			*photo, *mask;
	char				 dir[] = "/tmp/lm-bench-adapt.XXXXXX";
	char				 out[64], model[4096], err[512];
	char				 dphoto[1024], dmask[1024];
	char				*pbuf, *mbuf;
	size_t				 plen, mlen;
	int				 i, runs = 31;
	const struct bench_opt		 opts[] = {
		{ .ch = 'l', .s = &lm }, { .ch = 'n', .i = &runs }, { .ch = 0 }
	};

	if ((i = bench_getopt(argc, argv, opts, "")) == -1)
		goto usage;
	argc -= i;
	argv += i;
	if ((argc != 0 && argc != 2) || runs < RUNS_MIN || runs > RUNS_MAX)
		goto usage;
	snprintf(dphoto, sizeof(dphoto), "%s/tests/data/photo/"
	    "astronaut-512.jpg", BENCH_SRCDIR);
	snprintf(dmask, sizeof(dmask), "%s/tests/data/photo/"
	    "astronaut-512.mask", BENCH_SRCDIR);
	photo = argc ? argv[0] : dphoto;
	mask = argc ? argv[1] : dmask;
	/* The build tree's head, for this process and livemail alike. */
	if (getenv("LM_DATADIR") == NULL)
		setenv("LM_DATADIR", BENCH_SRCDIR "/data", 1);
	character_generic_path(model, sizeof(model));
	av_log_set_level(AV_LOG_QUIET);
	if (mkdtemp(dir) == NULL) {
		fprintf(stderr, "bench_adapt_cmd: %s: %s\n", dir,
		    strerror(errno));
		return 1;
	}
	snprintf(out, sizeof(out), "%s/ch", dir);
	pbuf = bench_slurp("bench_adapt_cmd", photo, &plen);
	mbuf = bench_slurp("bench_adapt_cmd", mask, &mlen);

	/* The process: what `livemail adapt` costs its caller. */
	for (i = -1; i < runs; i++) {
		double	c, s = run_cmd(lm, photo, mask, out, &c);

		if (s < 0) {
			fprintf(stderr, "bench_adapt_cmd: %s adapt --photo %s "
			    "--mask %s failed\n", lm, photo, mask);
			return 1;
		}
		if (i >= 0) {	/* the first warms the caches */
			t[i] = s;
			tc[i] = c;
		}
	}
	/* The same process refusing its arguments: start-up and exit. */
	for (i = 0; i < runs; i++)
		if (run_cmd(lm, NULL, NULL, NULL, &tu[i]) < 0) {
			fprintf(stderr, "bench_adapt_cmd: %s adapt: no usage "
			    "error\n", lm);
			return 1;
		}
	/* In process: the same work without exec and dynamic linking. */
	for (i = -1; i < runs; i++) {
		double	t0 = clock_mono_sec();

		if (character_build(pbuf, plen, mbuf, mlen, model, out, &st,
		    err, sizeof(err)) != 0) {
			fprintf(stderr, "bench_adapt_cmd: %s\n", err);
			return 1;
		}
		if (i < 0)
			continue;
		ta[i] = clock_mono_sec() - t0;
		td[i] = st.t_decode;
	}
	printf("livemail adapt of %s: %dx%d, %zu bytes; %zu vertices, %zu "
	    "triangles; %d runs each\n", photo, st.w, st.h, plen, st.nverts,
	    st.ntris, runs);
	report("  the command (fork, exec, read, decode, adapt, write 7 "
	    "files)", t, runs);
	report("  its CPU time (user and system)", tc, runs);
	bench_sort(tu, (size_t)runs);
	printf("  of which starting livemail (%s adapt, a usage error): CPU "
	    "median %.1f ms\n", lm, tu[runs / 2] * 1e3);
	report("  in process (character_build: decode, adapt, write)", ta,
	    runs);
	bench_sort(td, (size_t)runs);
	printf("  of which decoding the JPEG (and its mask, model): median "
	    "%.1f ms\n", td[runs / 2] * 1e3);
	free(pbuf);
	free(mbuf);
	bench_rmtree(dir);
	return 0;
usage:
	fprintf(stderr, "usage: bench_adapt_cmd [-n runs (%d..%d)] "
	    "[-l livemail] [photo mask]\n", RUNS_MIN, RUNS_MAX);
	return 1;
}
