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
 * What the benches share: options from a table, CPU time, medians and
 * quantiles of runs, a whole file, a folder removed; header-only, as
 * tests/unit/tap.h is. Wall time is clock_mono_sec() (clock.h).
 */
#ifndef LM_BENCH_H
#define LM_BENCH_H

#include <sys/resource.h>
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/*
 * An option of a bench, -ch ARG, and what it sets: *i = atoi(ARG),
 * *d = atof(ARG) or *s = ARG (one of the three). A table of them ends
 * with ch 0.
 */
struct bench_opt {
	int		  ch;
	int		 *i;
	double		 *d;
	const char	**s;
};

/* getopt(3) over the table; optind, or -1 after printing usage (a whole
 * line) to stderr for an option not in it. */
static __attribute__((unused)) int
bench_getopt(int argc, char *argv[], const struct bench_opt *o,
    const char *usage)
{
	char	spec[64];
	size_t	n = 0, i;
	int	ch;

	for (i = 0; o[i].ch != 0 && n + 3 < sizeof(spec); i++) {
		spec[n++] = (char)o[i].ch;
		spec[n++] = ':';
	}
	spec[n] = '\0';
	while ((ch = getopt(argc, argv, spec)) != -1) {
		for (i = 0; o[i].ch != 0 && o[i].ch != ch; i++)
			;
		if (o[i].ch == 0) {
			fputs(usage, stderr);
			return -1;
		}
		if (o[i].i != NULL)
			*o[i].i = atoi(optarg);
		else if (o[i].d != NULL)
			*o[i].d = atof(optarg);
		else
			*o[i].s = optarg;
	}
	return optind;
}

/* CPU seconds of this process: steadier than wall time on a busy host. */
static __attribute__((unused)) double
bench_cpu(void)
{
	struct timespec	ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + ts.tv_nsec / 1e9;
}

/* User and system seconds of a struct rusage (a child's, by wait4). */
static __attribute__((unused)) double
bench_ru_cpu(const struct rusage *ru)
{
	return ru->ru_utime.tv_sec + ru->ru_utime.tv_usec / 1e6 +
	    ru->ru_stime.tv_sec + ru->ru_stime.tv_usec / 1e6;
}

static int
bench_cmp(const void *a, const void *b)
{
	double	x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* Sorts n values in place, smallest first. */
static __attribute__((unused)) void
bench_sort(double *v, size_t n)
{
	qsort(v, n, sizeof(*v), bench_cmp);
}

/* The median of n values (the mean of the middle two when n is even);
 * the values stay as they are, so paired runs stay paired. */
static __attribute__((unused)) double
bench_median(const double *v, size_t n)
{
	double	*s, m;

	if (n == 0 || (s = malloc(n * sizeof(*s))) == NULL)
		return 0;
	memcpy(s, v, n * sizeof(*s));
	bench_sort(s, n);
	m = n % 2 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
	free(s);
	return m;
}

/* The q-quantile (0..1) of n values, sorted in place (nearest rank). */
static __attribute__((unused)) double
bench_quantile(double *v, size_t n, double q)
{
	long	k;

	if (n == 0)
		return 0;
	bench_sort(v, n);
	k = (long)(q * (double)n + 0.999999) - 1;
	if (k < 0)
		k = 0;
	if (k >= (long)n)
		k = (long)n - 1;
	return v[k];
}

/* The whole file, NUL-terminated, its length in *len; exits 1 naming
 * prog when it cannot be read. */
static __attribute__((unused)) char *
bench_slurp(const char *prog, const char *path, size_t *len)
{
	struct stat	 st;
	char		*buf;
	int		 fd;

	if ((fd = open(path, O_RDONLY)) == -1 || fstat(fd, &st) == -1 ||
	    (buf = malloc((size_t)st.st_size + 1)) == NULL ||
	    read(fd, buf, (size_t)st.st_size) != st.st_size) {
		fprintf(stderr, "%s: %s: %s\n", prog, path, strerror(errno));
		exit(1);
	}
	close(fd);
	buf[st.st_size] = '\0';
	*len = (size_t)st.st_size;
	return buf;
}

static int
bench_rm_one(const char *path, const struct stat *st, int flag,
    struct FTW *f)
{
	(void)st;
	(void)flag;
	(void)f;
	return remove(path);
}

/* Removes dir and everything under it; -1 when something stayed. */
static __attribute__((unused)) int
bench_rmtree(const char *dir)
{
	return nftw(dir, bench_rm_one, 8, FTW_DEPTH | FTW_PHYS);
}

#endif
