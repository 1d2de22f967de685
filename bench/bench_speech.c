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
 * Speech and animation bench: espeak-ng synthesis (in process and
 * forked), the FAP track and its .fap text for 5 to 25 words of 6
 * letters on average (the paper's Figure 12), medians of -n runs; then
 * the lip-sync figures measured on the track.
 * Usage: bench_speech [-n runs] [-f fps]
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "anim.h"
#include "bench.h"
#include "clock.h"
#include "fap.h"
#include "speech.h"
#include "viseme.h"

#define MAXRUNS	101

/* 25 words in 5 groups of 5, 6.0 letters a word on average. */
static const char *const groups[5] = {
	"Please bring twelve purple balloons.",
	"Tomorrow evening little Robert turns",
	"eight; cousins, uncles and friends",
	"gather around grandma's garden table",
	"for chocolate cake, music, games.",
};

/* The paper's end-to-end figures (Athlon XP 2800+), seconds. */
static const double paper[5] = { 4.89, -1, -1, -1, 13.34 };

static double
letters(const char *s, int *words)
{
	int	n = 0, w = 0, in = 0;

	for (; *s != '\0'; s++) {
		if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z')) {
			n++;
			if (!in)
				w++;
			in = 1;
		} else if (*s == ' ')
			in = 0;
	}
	*words = w;
	return w ? (double)n / w : 0;
}

/* Share of p/b/m with a closed PP frame, of rounded vowels with
 * rounding, within one frame; and of the phonemes' visemes shown. */
static void
lipsync(const struct speech_result *sr, const struct fap_stream *fs,
    int fps, double *closed, double *rounded, double *shown)
{
	const struct speech_phoneme	*ph;
	struct viseme_info		 vi;
	size_t				 i, k, f0, f1, nb = 0, okb = 0;
	size_t				 nr = 0, okr = 0, nv = 0, okv = 0;
	double				 s, e;
	int				 hitb, hitr, hitv, v, j;

	for (i = 0; i < sr->nphonemes; i++) {
		ph = &sr->phonemes[i];
		viseme_lookup(ph->name, &vi);
		if (vi.n == 0)
			continue;
		s = (double)ph->start / SPEECH_SAMPLE_RATE - 1.0 / fps;
		e = (double)(ph->start + ph->len) / SPEECH_SAMPLE_RATE +
		    1.0 / fps;
		f0 = s < 0 ? 0 : (size_t)(s * fps + 0.999999);
		f1 = (size_t)(e * fps);
		if (f1 >= fs->nframes)
			f1 = fs->nframes - 1;
		hitb = hitr = hitv = 0;
		for (k = f0; k <= f1; k++) {
			v = anim_frame_viseme(&fs->frames[k]);
			if (v == VISEME_PP && anim_lip_gap(&fs->frames[k]) <= 0)
				hitb = 1;
			if (v == VISEME_OH || v == VISEME_OU ||
			    anim_lips_rounded(&fs->frames[k]))
				hitr = 1;
			for (j = 0; j < vi.n; j++)
				if (v == vi.v[j])
					hitv = 1;
		}
		if (vi.flags & VISEME_F_BILABIAL) {
			nb++;
			okb += hitb;
		}
		if ((vi.flags & VISEME_F_VOWEL) &&
		    (vi.flags & VISEME_F_ROUNDED)) {
			nr++;
			okr += hitr;
		}
		nv++;
		okv += hitv;
	}
	*closed = nb ? 100.0 * okb / nb : 100;
	*rounded = nr ? 100.0 * okr / nr : 100;
	*shown = nv ? 100.0 * okv / nv : 100;
}

/*
 * One row of the table: text through espeak-ng (forked and in process),
 * the FAP track and its .fap, runs times each; -1 with err set.
 */
static int
time_group(const char *text, int g, int runs, const struct speech_opts *so,
    const struct anim_opts *ao, char *err, size_t errlen)
{
	static double		 t_sp[MAXRUNS], t_fk[MAXRUNS];
	static double		 t_an[MAXRUNS], t_wr[MAXRUNS], c_sp[MAXRUNS];
	struct speech_result	 sr;
	struct fap_stream	 fs;
	char			*buf;
	size_t			 len;
	double			 t0, c0, avg, sp, fk, an, wr;
	int			 i, words;

	avg = letters(text, &words);
	for (i = 0; i < runs; i++) {
		t0 = clock_mono_sec();
		if (speech_synth_fork(text, so, &sr, err, errlen) == -1)
			return -1;
		t_fk[i] = clock_mono_sec() - t0;
		speech_result_free(&sr);
	}
	for (i = 0; i < runs; i++) {
		t0 = clock_mono_sec();
		c0 = bench_cpu();
		if (speech_synth(text, so, &sr, err, errlen) == -1)
			return -1;
		t_sp[i] = clock_mono_sec() - t0;
		c_sp[i] = bench_cpu() - c0;
		t0 = clock_mono_sec();
		if (anim_build(&sr, NULL, 0, ao, &fs, err, errlen) == -1)
			return -1;
		t_an[i] = clock_mono_sec() - t0;
		t0 = clock_mono_sec();
		if (fap_file_write(&fs, &buf, &len, err, errlen) == -1)
			return -1;
		t_wr[i] = clock_mono_sec() - t0;
		free(buf);
		if (i + 1 < runs) {
			fap_stream_free(&fs);
			speech_result_free(&sr);
		}
	}
	sp = bench_median(t_sp, runs);
	fk = bench_median(t_fk, runs);
	an = bench_median(t_an, runs);
	wr = bench_median(t_wr, runs);
	printf("%5d %7.2f %7.2f %6zu | %9.2f (%5.2f) %7.2f %7.3f %11.3f "
	    "| %11.3f ", words, avg, speech_duration(&sr), fs.nframes,
	    sp * 1e3, bench_median(c_sp, runs) * 1e3, fk * 1e3, an * 1e3,
	    wr * 1e3, an / sp);
	if (paper[g] > 0)
		printf("%.5f (paper %.2f s)\n", (sp + an) / paper[g],
		    paper[g]);
	else
		printf("-\n");
	fap_stream_free(&fs);
	speech_result_free(&sr);
	return 0;
}

/* The lip-sync figures of text's track at 25, 15 and 10 fps. */
static int
lipsync_table(const char *text, const struct speech_opts *so,
    struct anim_opts *ao, char *err, size_t errlen)
{
	struct speech_result	 sr;
	struct fap_stream	 fs;
	double			 c, r, v;
	int			 i;

	printf("\nlip sync on the 25-word track (within one frame of "
	    "espeak-ng's events):\n");
	printf("fps  p/b/m closed  rounded vowels rounded  phonemes' visemes "
	    "shown\n");
	for (i = 0; i < 3; i++) {
		ao->fps = i == 0 ? 25 : i == 1 ? 15 : 10;
		if (speech_synth(text, so, &sr, err, errlen) == -1 ||
		    anim_build(&sr, NULL, 0, ao, &fs, err, errlen) == -1)
			return -1;
		lipsync(&sr, &fs, ao->fps, &c, &r, &v);
		printf("%3d  %11.1f %%  %21.1f %%  %21.1f %%\n", ao->fps, c, r,
		    v);
		fap_stream_free(&fs);
		speech_result_free(&sr);
	}
	return 0;
}

int
main(int argc, char *argv[])
{
	struct speech_opts	 so;
	struct anim_opts	 ao;
	char			 text[1024], err[256];
	double			 t0;
	int			 runs = 21, fps = ANIM_FPS_DEFAULT, g;
	const struct bench_opt	 opts[] = {
		{ .ch = 'n', .i = &runs }, { .ch = 'f', .i = &fps }, { .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, "usage: bench_speech [-n runs] "
	    "[-f fps]\n") == -1)
		return 2;
	if (runs < 1 || runs > MAXRUNS || fps < ANIM_FPS_MIN ||
	    fps > ANIM_FPS_MAX) {
		fprintf(stderr, "bench_speech: 1..%d runs, %d..%d fps\n",
		    MAXRUNS, ANIM_FPS_MIN, ANIM_FPS_MAX);
		return 2;
	}
	t0 = clock_mono_sec();
	if (speech_init(NULL, err, sizeof(err)) == -1)
		goto fail;
	printf("espeak-ng init %.1f ms; median of %d runs, %d fps, one "
	    "core\n\n", (clock_mono_sec() - t0) * 1e3, runs, fps);
	printf("words letters audio_s frames | speech_ms (cpu) fork_ms "
	    "anim_ms fapwrite_ms | anim/speech (speech+anim)/paper\n");
	speech_opts_init(&so);
	anim_opts_init(&ao);
	ao.fps = fps;
	text[0] = '\0';
	for (g = 0; g < 5; g++) {
		if (g > 0)
			strcat(text, " ");
		strcat(text, groups[g]);
		if (time_group(text, g, runs, &so, &ao, err, sizeof(err)) == -1)
			goto fail;
	}
	if (lipsync_table(text, &so, &ao, err, sizeof(err)) == -1)
		goto fail;
	return 0;
fail:
	fprintf(stderr, "bench_speech: %s\n", err);
	return 1;
}
