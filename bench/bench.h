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
 * What the benches share: CPU time, medians and quantiles of runs, a
 * whole file, a folder removed. Wall time is clock_mono_sec() (clock.h).
 */
#ifndef LM_BENCH_H
#define LM_BENCH_H

#include <sys/resource.h>

#include <stddef.h>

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
int	bench_getopt(int, char *[], const struct bench_opt *, const char *);

/* CPU seconds of this process: steadier than wall time on a busy host. */
double	bench_cpu(void);

/* User and system seconds of a struct rusage (a child's, by wait4). */
double	bench_ru_cpu(const struct rusage *);

/* Sorts n values in place, smallest first. */
void	bench_sort(double *, size_t);

/* The median of n values (the mean of the middle two when n is even);
 * the values stay as they are, so paired runs stay paired. */
double	bench_median(const double *, size_t);

/* The q-quantile (0..1) of n values, sorted in place (nearest rank). */
double	bench_quantile(double *, size_t, double);

/* The whole file, NUL-terminated, its length in *len; exits 1 naming
 * prog when it cannot be read. */
char	*bench_slurp(const char *prog, const char *path, size_t *len);

/* Removes dir and everything under it; -1 when something stayed. */
int	bench_rmtree(const char *dir);

#endif
