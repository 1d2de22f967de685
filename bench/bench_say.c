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
 * End-to-end bench of a message (issue 4, the paper's Figure 12): speech,
 * animation, frames, GIF and 3GP for 5 to 25 words on one pinned core,
 * against espeak-ng alone and the paper; peak memory of one message in a
 * fresh process; two messages in two processes against one at a time.
 * Usage: bench_say [-n runs] [-c cpu] [-m character_dir] [-o outdir]
 *     [-t tables]: -t 13 prints tables 1 and 3 only (default 1234).
 */

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <ctype.h>
#include <errno.h>
#include <sched.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "bench.h"
#include "character.h"
#include "clock.h"
#include "pipeline.h"
#include "speech.h"

#ifndef BENCH_SRCDIR
#define BENCH_SRCDIR	"."
#endif

#define MAXRUNS		51
#define NSIZES		5

/* 25 words of 6.0 letters on average; the first 5, 10 ... are used. */
static const char *const words25[25] = {
	"Please", "bring", "twelve", "purple", "balloons.",
	"Tomorrow", "evening", "little", "Robert", "turns",
	"eight;", "cousins,", "uncles", "and", "friends",
	"gather", "around", "grandma's", "garden", "table",
	"for", "chocolate", "cake,", "music,", "games.",
};

/*
 * The paper's Figure 12 (Athlon XP 2800+): 4.89 s for 5 words and 13.34 s
 * for 25 are the figures the issue quotes; 10, 15 and 20 words are
 * interpolated linearly between them (marked "~" in the output).
 */
#define PAPER_5		4.89
#define PAPER_25	13.34

struct bench {
	struct character	 c;
	struct pipeline_opts	 po;
	char			 dir[256];
	int			 cpu[2];	/* the cores to pin to */
	int			 ncpu;
};

static double
paper(int words, int *interpolated)
{
	*interpolated = words != 5 && words != 25;
	return PAPER_5 + (PAPER_25 - PAPER_5) * (words - 5) / 20.0;
}

static void
text_of(int words, char *buf, size_t len)
{
	size_t	o = 0;
	int	i;

	buf[0] = '\0';
	for (i = 0; i < words && o < len; i++)
		o += (size_t)snprintf(buf + o, len - o, "%s%s", i ? " " : "",
		    words25[i]);
}

static double
letters(int words)
{
	const char	*s;
	int		 i, n = 0;

	for (i = 0; i < words; i++)
		for (s = words25[i]; *s != '\0'; s++)
			n += isalpha((unsigned char)*s) != 0;
	return (double)n / words;
}

static int
pin(int cpu)
{
	cpu_set_t	set;

	CPU_ZERO(&set);
	CPU_SET(cpu, &set);
	return sched_setaffinity(0, sizeof(set), &set);
}

/* This process (its threads to come) on both our cores. */
static int
pin2(const struct bench *b)
{
	cpu_set_t	set;

	CPU_ZERO(&set);
	CPU_SET(b->cpu[0], &set);
	CPU_SET(b->cpu[1], &set);
	return sched_setaffinity(0, sizeof(set), &set);
}

/* Peak resident set, and now in anonymous and file pages, KiB. */
static void
vm(long *hwm, long *anon, long *file)
{
	char	 line[256];
	FILE	*fp;

	*hwm = *anon = *file = -1;
	if ((fp = fopen("/proc/self/status", "r")) == NULL)
		return;
	while (fgets(line, sizeof(line), fp) != NULL) {
		sscanf(line, "VmHWM: %ld", hwm);
		sscanf(line, "RssAnon: %ld", anon);
		sscanf(line, "RssFile: %ld", file);
	}
	fclose(fp);
}

static int
say(struct bench *b, const char *text, const char *tag, int kinds,
    struct pipeline_stats *st)
{
	struct pipeline_out	outs[3];
	char			path[3][320], err[512];
	size_t			n = 0;
	int			rv;

	if (kinds & 1) {
		snprintf(path[n], sizeof(path[n]), "%s/%s.gif", b->dir, tag);
		outs[n].kind = PIPELINE_GIF;
		outs[n].path = path[n];
		n++;
	}
	if (kinds & 2) {
		snprintf(path[n], sizeof(path[n]), "%s/%s.3gp", b->dir, tag);
		outs[n].kind = PIPELINE_3GP;
		outs[n].path = path[n];
		n++;
	}
	if (kinds & 4) {
		snprintf(path[n], sizeof(path[n]), "%s/%s.mp4", b->dir, tag);
		outs[n].kind = PIPELINE_MP4;
		outs[n].path = path[n];
		n++;
	}
	rv = pipeline_say(&b->c, text, &b->po, outs, n, st, err, sizeof(err));
	if (rv != 0)
		fprintf(stderr, "bench_say: %s\n", err);
	return rv;
}

static long
file_size(const char *dir, const char *name)
{
	struct stat	st;
	char		path[320];

	snprintf(path, sizeof(path), "%s/%s", dir, name);
	return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Seconds of one synthesis by synth (in process or forked). */
static int
timed_synth(int (*synth)(const char *, const struct speech_opts *,
    struct speech_result *, char *, size_t), const char *text,
    const struct speech_opts *o, double *secs, char *err, size_t errlen)
{
	struct speech_result	sr;
	double			t0 = clock_mono_sec();

	if (synth(text, o, &sr, err, errlen) == -1)
		return -1;
	*secs = clock_mono_sec() - t0;
	speech_result_free(&sr);
	return 0;
}

/* Table 1: each size on one core, interleaved with espeak-ng alone. */
static int
bench_sizes(struct bench *b, int runs)
{
	static double		 e2e[MAXRUNS], cpu[MAXRUNS], sp[MAXRUNS];
	static double		 an[MAXRUNS], fr[MAXRUNS], en[MAXRUNS];
	static double		 es[MAXRUNS], fk[MAXRUNS];
	struct pipeline_stats	 st;
	char			 text[512], err[256];
	double			 t0, c0, m, p, msp, man, mfr, men, other;
	int			 w, r, interp;

	printf("1. one message on cpu %d, outputs GIF + 3GP 176x144 %d fps, "
	    "median of %d runs (ms)\n", b->cpu[0], b->po.fps, runs);
	printf("words ltr/w audio_s frames |   e2e (cpu) | speech  anim "
	    "frames encode other (share %%)          | espeak fork | "
	    "e2e/espeak | paper_s  e2e/paper  speedup\n");
	for (w = 5; w <= 25; w += 5) {
		text_of(w, text, sizeof(text));
		for (r = 0; r < runs; r++) {
			if (timed_synth(speech_synth, text, &b->po.speech,
			    &es[r], err, sizeof(err)) == -1 ||
			    timed_synth(speech_synth_fork, text, &b->po.speech,
			    &fk[r], err, sizeof(err)) == -1)
				goto fail;
			t0 = clock_mono_sec();
			c0 = bench_cpu();
			if (say(b, text, "sizes", 3, &st) != 0)
				return -1;
			e2e[r] = clock_mono_sec() - t0;
			cpu[r] = bench_cpu() - c0;
			sp[r] = st.t_speech;
			an[r] = st.t_anim;
			fr[r] = st.t_frames;
			en[r] = st.t_encode;
		}
		m = bench_median(e2e, runs);
		msp = bench_median(sp, runs);
		man = bench_median(an, runs);
		mfr = bench_median(fr, runs);
		men = bench_median(en, runs);
		other = m - msp - man - mfr - men;
		p = paper(w, &interp);
		printf("%5d %5.2f %7.2f %6zu | %5.1f (%5.1f) | %6.1f %5.2f "
		    "%6.1f %6.1f %5.1f (%2.0f/%3.1f/%2.0f/%2.0f/%2.0f) | "
		    "%6.2f %4.1f | %10.1f | %s%5.2f %10.5f %8.0f\n", w,
		    letters(w), st.duration, st.nframes, m * 1e3,
		    bench_median(cpu, runs) * 1e3, msp * 1e3, man * 1e3,
		    mfr * 1e3, men * 1e3, other * 1e3, 100 * msp / m,
		    100 * man / m, 100 * mfr / m, 100 * men / m,
		    100 * other / m,
		    bench_median(es, runs) * 1e3, bench_median(fk, runs) * 1e3,
		    m / bench_median(es, runs), interp ? "~" : " ", p, m / p,
		    p / m);
	}
	printf("   sizes of the 25-word message: GIF %ld bytes, 3GP %ld "
	    "bytes\n", file_size(b->dir, "sizes.gif"),
	    file_size(b->dir, "sizes.3gp"));
	printf("   other = e2e - stages: face_render_init (the plate), "
	    "emoticons, mesh copy; encode = open + frames + close + write\n");
	printf("   paper ~ : linear interpolation between the paper's 5 and "
	    "25 words\n\n");
	return 0;
fail:
	fprintf(stderr, "bench_say: %s\n", err);
	return -1;
}

/* CPU seconds of the calling thread. */
static double
thread_cpu(void)
{
	struct timespec	ts;

	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return ts.tv_sec + ts.tv_nsec / 1e9;
}

/*
 * The render budget's first half (livemail-renderd(8)): the 25-word
 * message to GIF + 3GP in process, wall clock, the process free to use
 * both cores (the GIF and the 3GP's AMR-NB are coded on threads of
 * their own beside the frames), against the same on one core (table
 * 2's gif+3gp row). The main thread's CPU is the wall clock of an idle
 * host, whatever the load of this one.
 */
static int
bench_budget(struct bench *b, int runs, double one, double cone)
{
	double	e2e[MAXRUNS], cpu[MAXRUNS], th[MAXRUNS], t0, c0, h0, two;
	double	mt;
	char	text[512];
	int	r;

	text_of(25, text, sizeof(text));
	if (b->ncpu < 2 || pin2(b) == -1) {
		printf("gif+3gp on 2 cores: only one core available\n\n");
		return 0;
	}
	for (r = 0; r < runs; r++) {
		t0 = clock_mono_sec();
		c0 = bench_cpu();
		h0 = thread_cpu();
		if (say(b, text, "kinds", 3, NULL) != 0)
			return -1;
		e2e[r] = clock_mono_sec() - t0;
		cpu[r] = bench_cpu() - c0;
		th[r] = thread_cpu() - h0;
	}
	if (pin(b->cpu[0]) == -1)
		return -1;
	two = bench_median(e2e, runs);
	mt = bench_median(th, runs);
	printf("%-12s %8.1f %8.1f %8s %8s  (cpu %d and %d)\n", "gif+3gp 2cpu",
	    two * 1e3, bench_median(cpu, runs) * 1e3, "-", "-", b->cpu[0],
	    b->cpu[1]);
	printf("render budget, GIF + 3GP of the 25-word message in process: "
	    "%.1f ms on two cores (CPU %.1f ms, %.1f of it the main "
	    "thread's), %.1f ms on one (CPU %.1f ms); target 100: %s\n\n",
	    two * 1e3, bench_median(cpu, runs) * 1e3, mt * 1e3, one * 1e3,
	    cone * 1e3, two <= 0.1 ? "met" : mt <= 0.1 ? "met by the main "
	    "thread's CPU, not on this host's wall clock" : "NOT met");
	return 0;
}

/* Table 2: the 25-word message by output, to see what each one costs. */
static int
bench_kinds(struct bench *b, int runs)
{
	static const struct {
		const char	*name;
		int		 kinds;
	} set[] = {
		{ "none (wav)", 0 }, { "gif", 1 }, { "3gp", 2 },
		{ "gif+3gp", 3 }, { "mp4", 4 }, { "gif+3gp+mp4", 7 },
	};
	struct pipeline_stats	st;
	struct pipeline_out	wav;
	double			e2e[MAXRUNS], en[MAXRUNS], cpu[MAXRUNS];
	double			flt[MAXRUNS], t0, c0;
	struct rusage		ru0, ru1;
	char			text[512], path[320], err[512];
	double			one = 0, cone = 0;
	size_t			k;
	int			r;

	text_of(25, text, sizeof(text));
	snprintf(path, sizeof(path), "%s/kinds.wav", b->dir);
	wav.kind = PIPELINE_WAV;
	wav.path = path;
	printf("2. the 25-word message by output (ms, median of %d)\n", runs);
	printf("%-12s %8s %8s %8s %8s\n", "outputs", "e2e", "cpu", "encode",
	    "faults");
	for (k = 0; k < sizeof(set) / sizeof(set[0]); k++) {
		for (r = 0; r < runs; r++) {
			t0 = clock_mono_sec();
			c0 = bench_cpu();
			getrusage(RUSAGE_SELF, &ru0);
			if (set[k].kinds == 0) {
				if (pipeline_say(&b->c, text, &b->po, &wav, 1,
				    &st, err, sizeof(err)) != 0) {
					fprintf(stderr, "bench_say: %s\n", err);
					return -1;
				}
			} else if (say(b, text, "kinds", set[k].kinds,
			    &st) != 0)
				return -1;
			e2e[r] = clock_mono_sec() - t0;
			cpu[r] = bench_cpu() - c0;
			getrusage(RUSAGE_SELF, &ru1);
			flt[r] = (double)(ru1.ru_minflt - ru0.ru_minflt);
			en[r] = st.t_encode;
		}
		printf("%-12s %8.1f %8.1f %8.1f %8.0f\n", set[k].name,
		    bench_median(e2e, runs) * 1e3,
		    bench_median(cpu, runs) * 1e3,
		    bench_median(en, runs) * 1e3, bench_median(flt, runs));
		if (set[k].kinds == 3) {
			one = bench_median(e2e, runs);
			cone = bench_median(cpu, runs);
		}
	}
	return bench_budget(b, runs, one, cone);
}

/*
 * One message in a child forked from this initialised process (the
 * render worker's model), pinned to cpu; returns the pid. With tag NULL
 * the child only spins the CPU, the control: what the two cores give
 * two processes that share nothing, under the host's current load.
 */
static pid_t
spawn(struct bench *b, int cpu, const char *tag)
{
	volatile double	x = 0;
	char		text[512];
	pid_t		pid;
	long		i;

	text_of(25, text, sizeof(text));
	if ((pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		pin(cpu);
		if (tag == NULL) {
			for (i = 0; i < 40 * 1000 * 1000; i++)
				x += i * 0.5;
			_exit(0);
		}
		_exit(say(b, text, tag, 3, NULL) == 0 ? 0 : 1);
	}
	return pid;
}

static int
reap(pid_t pid, struct rusage *ru)
{
	int	status;

	while (wait4(pid, &status, 0, ru) == -1)
		if (errno != EINTR)
			return -1;
	return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

/* Wall seconds of one job, two in a row, two at once; and their CPU. */
struct pair {
	double	one, seq, par;
	double	cseq, cpar;	/* CPU seconds of both children */
};

static int
pair(struct bench *b, const char *t0, const char *t1, struct pair *pr)
{
	struct rusage	ru0, ru1;
	double		s;
	pid_t		p0, p1;
	int		bad = 0;

	s = clock_mono_sec();
	p0 = spawn(b, b->cpu[0], t0);
	bad |= reap(p0, &ru0);
	pr->one = clock_mono_sec() - s;
	p1 = spawn(b, b->cpu[1], t1);
	bad |= reap(p1, &ru1);
	pr->seq = clock_mono_sec() - s;
	pr->cseq = bench_ru_cpu(&ru0) + bench_ru_cpu(&ru1);
	s = clock_mono_sec();
	p0 = spawn(b, b->cpu[0], t0);
	p1 = spawn(b, b->cpu[1], t1);
	bad |= reap(p0, &ru0);
	bad |= reap(p1, &ru1);
	pr->par = clock_mono_sec() - s;
	pr->cpar = bench_ru_cpu(&ru0) + bench_ru_cpu(&ru1);
	if (bad)
		fprintf(stderr, "bench_say: a child failed\n");
	return bad ? -1 : 0;
}

/* Median of one member of runs pairs, in ms. */
static double
pair_ms(const struct pair *p, int runs, size_t off)
{
	double	v[MAXRUNS];
	int	r;

	for (r = 0; r < runs; r++)
		memcpy(&v[r], (const char *)&p[r] + off, sizeof(double));
	return bench_median(v, runs) * 1e3;
}

/* A row of the two-at-once table: the member's median for m and l. */
static void
pair_row(const char *label, const struct pair *m, const struct pair *l,
    int runs, size_t off)
{
	printf("   %-30s %10.1f %10.1f\n", label, pair_ms(m, runs, off),
	    pair_ms(l, runs, off));
}

/* Table 3: a job per forked child, then two at once on two cores. */
static int
bench_parallel(struct bench *b, int runs)
{
	static struct pair	m[MAXRUNS], l[MAXRUNS];
	char			label[64];
	int			r;

	printf("3. the 25-word message (GIF + 3GP) in forked children, "
	    "each pinned to its own core (ms, median of %d)\n", runs);
	if (b->ncpu < 2) {
		printf("   only one core available: skipped\n\n");
		return 0;
	}
	for (r = 0; r < runs; r++)
		if (pair(b, "par0", "par1", &m[r]) == -1 ||
		    pair(b, NULL, NULL, &l[r]) == -1)
			return -1;
	snprintf(label, sizeof(label), "two at once (cpu %d and %d)",
	    b->cpu[0], b->cpu[1]);
	printf("   %-30s %10s %10s\n", "", "messages", "cpu loop");
	pair_row("one job (fork, run, exit)", m, l, runs,
	    offsetof(struct pair, one));
	pair_row("two one after the other", m, l, runs,
	    offsetof(struct pair, seq));
	pair_row(label, m, l, runs,
	    offsetof(struct pair, par));
	printf("   %-30s %10.2f %10.2f (target >= 1.7)\n",
	    "ratio sequential/parallel",
	    pair_ms(m, runs, offsetof(struct pair, seq)) /
	    pair_ms(m, runs, offsetof(struct pair, par)),
	    pair_ms(l, runs, offsetof(struct pair, seq)) /
	    pair_ms(l, runs, offsetof(struct pair, par)));
	pair_row("CPU of both, one after other", m, l, runs,
	    offsetof(struct pair, cseq));
	pair_row("CPU of both, at once", m, l, runs,
	    offsetof(struct pair, cpar));
	printf("   the cpu loop shares nothing: its ratio is what the host's "
	    "two cores give right now;\n   equal CPU at once and one after "
	    "the other means the jobs do not slow each other\n\n");
	return 0;
}

/*
 * Child mode (-M kinds): a fresh process that loads what a worker loads
 * and says the 25-word message once, printing its resident set after
 * each step. The parent execs it, so nothing of the parent's is counted.
 */
static int
memory_child(struct bench *b, int kinds, const char *chardir)
{
	struct pipeline_stats	st;
	char			text[512], err[512];
	long			h[4], a[4], f[4];

	vm(&h[0], &a[0], &f[0]);
	if (speech_init(NULL, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_say: %s\n", err);
		return 1;
	}
	vm(&h[1], &a[1], &f[1]);
	if (character_load(chardir, &b->c, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_say: %s\n", err);
		return 1;
	}
	vm(&h[2], &a[2], &f[2]);
	text_of(25, text, sizeof(text));
	if (say(b, text, "mem", kinds, &st) != 0)
		return 1;
	vm(&h[3], &a[3], &f[3]);
	printf("   %-3s%-4s%-4s  %5.1f (%4.1f + %4.1f)  %5.1f (%4.1f + %4.1f)"
	    "  %5.1f (%4.1f + %4.1f)  %5.1f (%4.1f + %4.1f)",
	    kinds & 1 ? "gif" : "", kinds & 2 ? "+3gp" : "",
	    kinds & 4 ? "+mp4" : "", h[0] / 1024.0, f[0] / 1024.0,
	    a[0] / 1024.0, h[1] / 1024.0, f[1] / 1024.0, a[1] / 1024.0,
	    h[2] / 1024.0, f[2] / 1024.0, a[2] / 1024.0, h[3] / 1024.0,
	    f[3] / 1024.0, a[3] / 1024.0);
	printf("\n");
	fflush(stdout);
	character_free(&b->c);
	return 0;
}

static int
bench_memory(struct bench *b, const char *self, const char *chardir)
{
	static const int	 kinds[] = { 1, 2, 3, 4, 7 };
	char			 k[8], cpu[8];
	size_t			 i;
	pid_t			 pid;

	/*
	 * Not ru_maxrss: Linux carries it over exec from the forked parent,
	 * so it would report this bench's own size.
	 */
	printf("4. peak memory of a fresh process saying the 25-word "
	    "message once (MiB; target <= 64)\n");
	printf("   VmHWM after each step (resident then: file pages + "
	    "anonymous pages)\n");
	printf("   %-11s  %-19s  %-19s  %-19s  %s\n", "outputs",
	    "exec", "+espeak init", "+character", "+message");
	for (i = 0; i < sizeof(kinds) / sizeof(kinds[0]); i++) {
		fflush(stdout);
		snprintf(k, sizeof(k), "%d", kinds[i]);
		snprintf(cpu, sizeof(cpu), "%d", b->cpu[0]);
		if ((pid = fork()) == -1)
			return -1;
		if (pid == 0) {
			execl(self, self, "-M", k, "-m", chardir, "-o",
			    b->dir, "-c", cpu, (char *)NULL);
			_exit(127);
		}
		if (reap(pid, NULL) == -1) {
			fprintf(stderr, "bench_say: memory child failed\n");
			return -1;
		}
	}
	printf("\n");
	return 0;
}

static int
make_character(struct bench *b, char *chardir, size_t len)
{
	char	 path[1024], model[1024], err[512];
	char	*photo = NULL, *mask = NULL;
	size_t	 plen = 0, mlen = 0;
	FILE	*fp;
	int	 rv;

	snprintf(chardir, len, "%s/character", b->dir);
	for (int i = 0; i < 2; i++) {
		char	**buf = i ? &mask : &photo;
		size_t	 *n = i ? &mlen : &plen;

		snprintf(path, sizeof(path), "%s/tests/data/photo/"
		    "astronaut-256.%s", BENCH_SRCDIR, i ? "mask" : "jpg");
		if ((fp = fopen(path, "rb")) == NULL) {
			fprintf(stderr, "bench_say: %s: %s\n", path,
			    strerror(errno));
			return -1;
		}
		*buf = malloc(1 << 20);
		*n = *buf ? fread(*buf, 1, 1 << 20, fp) : 0;
		fclose(fp);
		if (*n == 0)
			return -1;
	}
	character_generic_path(model, sizeof(model));
	rv = character_build(photo, plen, mask, mlen, model, chardir, NULL,
	    err, sizeof(err));
	free(photo);
	free(mask);
	if (rv != 0) {
		fprintf(stderr, "bench_say: %s\n", err);
		return -1;
	}
	return 0;
}

int
main(int argc, char *argv[])
{
	struct bench	 b;
	cpu_set_t	 set;
	char		 chardir[512], err[512], self[1024];
	const char	*cdir = NULL, *odir = NULL, *tables = "1234";
	double		 la[3], t0;
	ssize_t		 n;
	int		 runs = 9, mem = -1, i, own = 0;
	const struct bench_opt	 opts[] = {
		{ .ch = 'c', .i = &b.cpu[0] }, { .ch = 'm', .s = &cdir },
		{ .ch = 'M', .i = &mem }, { .ch = 'n', .i = &runs },
		{ .ch = 'o', .s = &odir }, { .ch = 't', .s = &tables },
		{ .ch = 0 }
	};

	memset(&b, 0, sizeof(b));
	b.cpu[0] = -1;
	if (bench_getopt(argc, argv, opts, "usage: bench_say [-n runs] "
	    "[-c cpu] [-m character_dir] [-o outdir] [-t tables]\n") == -1)
		return 2;
	if (runs < 1 || runs > MAXRUNS) {
		fprintf(stderr, "bench_say: 1..%d runs\n", MAXRUNS);
		return 2;
	}
	av_log_set_level(AV_LOG_ERROR);
	pipeline_opts_init(&b.po);
	/* Our cores: -c (or the first we may use), then another one. */
	if (sched_getaffinity(0, sizeof(set), &set) == -1)
		CPU_ZERO(&set);
	b.cpu[1] = -1;
	for (i = 0; i < CPU_SETSIZE; i++) {
		if (!CPU_ISSET(i, &set))
			continue;
		if (b.cpu[0] < 0)
			b.cpu[0] = i;
		else if (i != b.cpu[0] && b.cpu[1] < 0)
			b.cpu[1] = i;
	}
	b.ncpu = (b.cpu[0] >= 0) + (b.cpu[1] >= 0);
	if (b.cpu[0] < 0 || pin(b.cpu[0]) == -1) {
		fprintf(stderr, "bench_say: cannot pin to cpu %d\n", b.cpu[0]);
		return 1;
	}
	if (odir != NULL)
		snprintf(b.dir, sizeof(b.dir), "%s", odir);
	else {
		snprintf(b.dir, sizeof(b.dir), "/tmp/bench_say.XXXXXX");
		if (mkdtemp(b.dir) == NULL) {
			perror("mkdtemp");
			return 1;
		}
		own = 1;
	}
	if (mem >= 0)
		return memory_child(&b, mem, cdir);

	if (cdir == NULL) {
		if (make_character(&b, chardir, sizeof(chardir)) == -1)
			return 1;
		cdir = chardir;
	}
	t0 = clock_mono_sec();
	if (speech_init(NULL, err, sizeof(err)) == -1 ||
	    character_load(cdir, &b.c, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_say: %s\n", err);
		return 1;
	}
	if (getloadavg(la, 3) == -1)
		la[0] = la[1] = la[2] = -1;
	printf("# bench_say: character %s (%dx%d photo, %zu triangles), "
	    "init %.1f ms; load average %.2f %.2f %.2f\n\n", cdir,
	    b.c.photo.w, b.c.photo.h, b.c.model.mesh.ntris,
	    (clock_mono_sec() - t0) * 1e3, la[0], la[1], la[2]);
	/* Warm the caches once: the first run pays page faults. */
	{
		char	text[512];

		text_of(25, text, sizeof(text));
		if (say(&b, text, "warm", 3, NULL) != 0)
			return 1;
	}
	if ((strchr(tables, '1') && bench_sizes(&b, runs) == -1) ||
	    (strchr(tables, '2') && bench_kinds(&b, runs) == -1) ||
	    (strchr(tables, '3') && bench_parallel(&b, runs) == -1))
		return 1;
	if (strchr(tables, '4') &&
	    (n = readlink("/proc/self/exe", self, sizeof(self) - 1)) > 0) {
		self[n] = '\0';
		if (bench_memory(&b, self, cdir) == -1)
			return 1;
	}
	if (getloadavg(la, 3) == 0)
		printf("# load average at the end %.2f %.2f %.2f\n", la[0],
		    la[1], la[2]);
	character_free(&b.c);
	if (own && bench_rmtree(b.dir) == -1)
		fprintf(stderr, "bench_say: could not remove %s\n", b.dir);
	return 0;
}
