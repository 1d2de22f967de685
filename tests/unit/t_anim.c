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
 * Unit tests of core/talk/anim.c, lip sync measured on the FAP track: closed
 * lips at every p/b/m espeak-ng reports, rounding at rounded vowels, the
 * viseme sequence against `espeak-ng -x`, blinks, head, emoticons.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "fap.h"
#include "speech.h"
#include "tap.h"
#include "viseme.h"

#define MAXSEQ	4096

static const char pbm_text[] =
    "Peter Piper picked a peck of pickled peppers. Bob bought a big blue "
    "balloon for mum, maybe; remember the bumpy map of Bombay.";
static const char round_text[] =
    "Who knew you would go through those rooms? Oh no, I thought so. "
    "Look, a good book on the moon.";
static const char seq_text[] =
    "Good morning. The weather is lovely today, so we will walk to the "
    "old harbour and then have lunch by the water.";
static const char long_text[] =
    "This message is long enough to show that the character blinks at "
    "natural intervals while it speaks, moves its head a little, and "
    "raises its eyebrows on the stressed syllables, just as a person "
    "would do when talking about the weather, the news and the plans for "
    "the coming weekend with a good friend.";

static int
build(const char *text, int fps, struct speech_result *sr,
    struct fap_stream *fs, const struct anim_emoticon *emo, size_t nemo)
{
	struct speech_opts	so;
	struct anim_opts	ao;
	char			err[256];

	speech_opts_init(&so);
	if (speech_synth(text, &so, sr, err, sizeof(err)) == -1) {
		tap_diag("speech: %s", err);
		return -1;
	}
	anim_opts_init(&ao);
	ao.fps = fps;
	if (anim_build(sr, emo, nemo, &ao, fs, err, sizeof(err)) == -1) {
		tap_diag("anim: %s", err);
		speech_result_free(sr);
		return -1;
	}
	return 0;
}

/* Frames whose time lies within one frame of [s, e]. */
static void
window(const struct speech_phoneme *ph, int fps, size_t nframes,
    size_t *f0, size_t *f1)
{
	double	s = (double)ph->start / SPEECH_SAMPLE_RATE;
	double	e = (double)(ph->start + ph->len) / SPEECH_SAMPLE_RATE;
	double	a = ceil((s - 1.0 / fps) * fps - 1e-9);

	*f0 = a < 0 ? 0 : (size_t)a;
	*f1 = (size_t)floor((e + 1.0 / fps) * fps + 1e-9);
	if (*f1 >= nframes)
		*f1 = nframes - 1;
}

/* Does a frame within one frame of the phoneme satisfy want()? */
static int
any_near(const struct speech_phoneme *ph, int fps,
    const struct fap_stream *fs, int (*want)(const struct fap_frame *))
{
	size_t	k, f0, f1;

	window(ph, fps, fs->nframes, &f0, &f1);
	for (k = f0; k <= f1; k++)
		if (want(&fs->frames[k]))
			return 1;
	return 0;
}

/* Lips closed: viseme 1 (p, b, m) and no gap. */
static int
closed_pp(const struct fap_frame *f)
{
	return anim_frame_viseme(f) == VISEME_PP && anim_lip_gap(f) <= 0;
}

/* Lips rounded: viseme OH or OU, or rounded by the FAPs. */
static int
rounded(const struct fap_frame *f)
{
	int	v = anim_frame_viseme(f);

	return v == VISEME_OH || v == VISEME_OU || anim_lips_rounded(f);
}

static void
test_bilabial(int fps)
{
	struct speech_result	 sr;
	struct fap_stream	 fs;
	size_t			 i, k, n = 0, ok = 0;
	int			 maxjaw = 0;

	if (build(pbm_text, fps, &sr, &fs, NULL, 0) == -1) {
		tap_ok(0, "build at %d fps", fps);
		return;
	}
	for (i = 0; i < sr.nphonemes; i++) {
		if (!viseme_is_bilabial(sr.phonemes[i].name))
			continue;
		n++;
		if (any_near(&sr.phonemes[i], fps, &fs, closed_pp))
			ok++;
		else
			tap_diag("%d fps: no closed PP frame near %s at %.3f s",
			    fps, sr.phonemes[i].name,
			    (double)sr.phonemes[i].start / SPEECH_SAMPLE_RATE);
	}
	tap_ok(n >= 25 && ok == n, "%d fps: lips closed (viseme 1, gap <= 0) "
	    "within one frame of all %zu p/b/m espeak-ng reports (%zu ok)",
	    fps, n, ok);
	/* And open elsewhere: the jaw follows the phonemes. */
	for (k = 0; k < fs.nframes; k++)
		if (fs.frames[k].value[FAP_OPEN_JAW] > maxjaw)
			maxjaw = fs.frames[k].value[FAP_OPEN_JAW];
	tap_ok(maxjaw >= 400, "%d fps: open vowels open the jaw (max "
	    "open_jaw %d)", fps, maxjaw);
	speech_result_free(&sr);
	fap_stream_free(&fs);
}

static void
test_rounded(int fps)
{
	struct speech_result	 sr;
	struct fap_stream	 fs;
	struct viseme_info	 vi;
	size_t			 i, n = 0, ok = 0;

	if (build(round_text, fps, &sr, &fs, NULL, 0) == -1) {
		tap_ok(0, "build at %d fps", fps);
		return;
	}
	for (i = 0; i < sr.nphonemes; i++) {
		viseme_lookup(sr.phonemes[i].name, &vi);
		if (!(vi.flags & VISEME_F_VOWEL) ||
		    !viseme_is_rounded(sr.phonemes[i].name))
			continue;
		n++;
		if (any_near(&sr.phonemes[i], fps, &fs, rounded))
			ok++;
		else
			tap_diag("%d fps: no rounding near %s at %.3f s", fps,
			    sr.phonemes[i].name,
			    (double)sr.phonemes[i].start / SPEECH_SAMPLE_RATE);
	}
	tap_ok(n >= 15 && ok == n, "%d fps: visemes 13/14 or rounded lips at "
	    "all %zu rounded vowels espeak-ng reports (%zu ok)", fps, n, ok);
	speech_result_free(&sr);
	fap_stream_free(&fs);
}

/* Length of the longest common subsequence. */
static size_t
lcs(const int *a, size_t na, const int *b, size_t nb)
{
	size_t	*row, *prev, *t, i, j, r;

	row = calloc(nb + 1, sizeof(*row));
	prev = calloc(nb + 1, sizeof(*prev));
	if (row == NULL || prev == NULL) {
		free(row);
		free(prev);
		return 0;
	}
	for (i = 1; i <= na; i++) {
		for (j = 1; j <= nb; j++)
			row[j] = a[i - 1] == b[j - 1] ? prev[j - 1] + 1 :
			    row[j - 1] > prev[j] ? row[j - 1] : prev[j];
		t = prev;
		prev = row;
		row = t;
	}
	r = prev[nb];
	free(row);
	free(prev);
	return r;
}

static void
push(int *seq, size_t *n, int v)
{
	if (v == VISEME_NONE || *n == MAXSEQ || (*n > 0 && seq[*n - 1] == v))
		return;
	seq[(*n)++] = v;
}

/*
 * The reference: espeak-ng's own command line, `espeak-ng -x`, phoneme
 * by phoneme, each to its visemes.
 */
static int
reference(const char *text, int *seq, size_t *n, char *tokens,
    size_t toklen)
{
	struct viseme_info	 vi;
	FILE			*p;
	char			 cmd[2048], tok[64];
	int			 c, len = 0, j;
	size_t			 o = 0;

	snprintf(cmd, sizeof(cmd), "espeak-ng -q -x --sep='|' -v en '%s'",
	    text);
	if ((p = popen(cmd, "r")) == NULL)
		return -1;
	*n = 0;
	tokens[0] = '\0';
	do {
		c = fgetc(p);
		if (c != EOF && c != '|' && c != ' ' && c != '\n') {
			if (len < (int)sizeof(tok) - 1)
				tok[len++] = (char)c;
			continue;
		}
		tok[len] = '\0';
		len = 0;
		if (tok[0] == '\0')
			continue;
		viseme_lookup(tok, &vi);
		for (j = 0; j < vi.n; j++)
			push(seq, n, vi.v[j]);
		if (vi.n > 0 && o + strlen(tok) + 2 < toklen) {
			const char *t = tok + strspn(tok, "',%=");

			o += (size_t)snprintf(tokens + o, toklen - o, "%s%s",
			    o ? " " : "", t);
		}
	} while (c != EOF);
	return pclose(p) == 0 && *n > 0 ? 0 : -1;
}

static void
test_sequence(int fps)
{
	static int		 ref[MAXSEQ], got[MAXSEQ], a[MAXSEQ];
	static char		 clitok[8192], libtok[8192];
	struct speech_result	 sr;
	struct fap_stream	 fs;
	struct viseme_info	 vi;
	size_t			 nref, ngot = 0, i, k, common, na = 0;
	size_t			 o = 0;
	double			 prec, recall;

	if (reference(seq_text, ref, &nref, clitok, sizeof(clitok)) == -1) {
		tap_ok(0, "run espeak-ng -x for the reference");
		return;
	}
	if (build(seq_text, fps, &sr, &fs, NULL, 0) == -1) {
		tap_ok(0, "build at %d fps", fps);
		return;
	}
	/* espeak-ng's events name the phonemes the command line prints. */
	libtok[0] = '\0';
	for (i = 0; i < sr.nphonemes; i++) {
		viseme_lookup(sr.phonemes[i].name, &vi);
		if (vi.n > 0 && o + 12 < sizeof(libtok))
			o += (size_t)snprintf(libtok + o, sizeof(libtok) - o,
			    "%s%s", o ? " " : "", sr.phonemes[i].name);
	}
	if (fps == ANIM_FPS_MAX) {
		TAP_STREQ(libtok, clitok, "phoneme events = espeak-ng -x");
		for (i = 0; i < sr.nphonemes; i++) {
			viseme_lookup(sr.phonemes[i].name, &vi);
			for (k = 0; k < (size_t)vi.n; k++)
				push(a, &na, vi.v[k]);
		}
		tap_ok(na == nref && memcmp(a, ref, na * sizeof(int)) == 0,
		    "the track's phonemes map to the reference visemes (%zu)",
		    nref);
	}
	for (k = 0; k < fs.nframes; k++)
		push(got, &ngot, anim_frame_viseme(&fs.frames[k]));
	common = lcs(got, ngot, ref, nref);
	prec = ngot ? (double)common / ngot : 0;
	recall = (double)common / nref;
	/*
	 * At 25 fps a phoneme lasts 2 frames on average, so some short
	 * ones are seen only blended; what shows must be in order.
	 */
	tap_ok(prec >= 0.9 && recall >= (fps >= 20 ? 0.6 : 0.4),
	    "%d fps: frame visemes follow espeak-ng -x: %zu of %zu shown "
	    "are in its order (%.0f %%), %.0f %% of its %zu visemes shown",
	    fps, common, ngot, 100 * prec, 100 * recall, nref);
	speech_result_free(&sr);
	fap_stream_free(&fs);
}

static void
test_motion(void)
{
	struct speech_result	 sr;
	struct fap_stream	 fs, fs2;
	const struct fap_frame	*f;
	double			 t, last = -1, dur, maxhead = 0, d;
	size_t			 k, nblink = 0, run = 0, longest = 0;
	int			 intervals = 1, shut = 1, brow = 0, same = 1;
	int			 k2, peak = 0;

	if (build(long_text, 25, &sr, &fs, NULL, 0) == -1) {
		tap_ok(0, "build");
		return;
	}
	dur = speech_duration(&sr);
	tap_ok(fs.nframes == (size_t)ceil(dur * 25 - 1e-9) &&
	    fs.fps == 25, "%zu frames at 25 fps for %.2f s of speech",
	    fs.nframes, dur);
	for (k = 0; k <= fs.nframes; k++) {
		f = k < fs.nframes ? &fs.frames[k] : NULL;
		if (f != NULL && f->value[FAP_CLOSE_T_R_EYELID] >= 450) {
			run++;
			if (f->value[FAP_CLOSE_T_R_EYELID] > peak)
				peak = f->value[FAP_CLOSE_T_R_EYELID];
			continue;
		}
		if (run > 0) {
			t = (double)(k - run) / 25;
			if (last >= 0 && (t - last < 2 - 0.1 || t - last >
			    6 + 0.1)) {
				intervals = 0;
				tap_diag("blink interval %.2f s", t - last);
			}
			if (peak < 800)
				shut = 0;
			last = t;
			nblink++;
			if (run > longest)
				longest = run;
		}
		run = 0;
		peak = 0;
	}
	tap_ok(nblink >= (size_t)(dur / 6) && nblink <= (size_t)(dur / 2) + 1
	    && intervals, "%zu blinks in %.1f s, 2 to 6 s apart", nblink, dur);
	tap_ok(shut && longest * 1000 / 25 <= 160, "blinks shut the eyes "
	    "and last about 150 ms (at most %zu ms half-closed)",
	    longest * 1000 / 25);
	for (k = 0; k < fs.nframes; k++) {
		f = &fs.frames[k];
		for (k2 = FAP_HEAD_PITCH; k2 <= FAP_HEAD_ROLL; k2++) {
			d = fabs((double)f->value[k2]) / (M_PI / 180 * 1e5);
			if (d > maxhead)
				maxhead = d;
		}
		if (f->value[FAP_RAISE_L_I_EYEBROW] > 50)
			brow++;
		for (k2 = 1; k2 <= FAP_COUNT; k2++)
			if (f->set[k2] != fs.frames[0].set[k2])
				same = 0;
	}
	tap_ok(maxhead > 0.5 && maxhead <= 3.0, "head moves, within 3 "
	    "degrees (max %.2f)", maxhead);
	tap_ok(brow > 0, "eyebrows rise on stressed syllables (%d frames)",
	    brow);
	tap_ok(same && fs.frames[0].set[FAP_VISEME] &&
	    !fs.frames[0].set[FAP_EXPRESSION] &&
	    fs.frames[0].set[FAP_OPEN_JAW] && fs.frames[0].set[FAP_HEAD_YAW],
	    "every frame sets the same FAPs; no FAP 2 without emoticons");
	{
		struct anim_opts	ao;
		char			err[256];

		anim_opts_init(&ao);
		tap_ok(anim_build(&sr, NULL, 0, &ao, &fs2, err,
		    sizeof(err)) == 0 && fs2.nframes == fs.nframes &&
		    memcmp(fs.frames, fs2.frames, fs.nframes *
		    sizeof(*fs.frames)) == 0, "the same speech and seed give "
		    "the same track");
		fap_stream_free(&fs2);
		ao.seed = 2;
		tap_ok(anim_build(&sr, NULL, 0, &ao, &fs2, err,
		    sizeof(err)) == 0 && memcmp(fs.frames, fs2.frames,
		    fs.nframes * sizeof(*fs.frames)) != 0, "another seed, "
		    "other blinks and sway");
		fap_stream_free(&fs2);
	}

	/* A blink at 10 fps still shows a shut frame. */
	speech_result_free(&sr);
	fap_stream_free(&fs);
	if (build(long_text, 10, &sr, &fs, NULL, 0) == 0) {
		nblink = 0;
		for (k = 0; k < fs.nframes; k++)
			if (fs.frames[k].value[FAP_CLOSE_T_R_EYELID] >= 800)
				nblink++;
		tap_ok(nblink >= (size_t)(dur / 6), "10 fps: %zu shut frames",
		    nblink);
		speech_result_free(&sr);
		fap_stream_free(&fs);
	}
}

static void
test_emoticons(void)
{
	struct anim_emoticon	 emo[8];
	struct speech_result	 sr, plain;
	struct fap_stream	 fs;
	struct speech_opts	 so;
	char			 out[512], err[256];
	size_t			 n, k;
	int			 joy = 0, sad = 0, wink = 0, words;

	tap_ok(anim_strip_emoticons("Hello :) how are you? :( fine ;-) at "
	    "10:30, see http://x.org :Do it:))", out, sizeof(out), emo, 8, &n,
	    err, sizeof(err)) == 0, "anim_strip_emoticons");
	TAP_STREQ(out, "Hello how are you? fine at 10:30, see http://x.org "
	    ":Do it", "emoticons removed, 10:30, a URL and :Do kept");
	tap_ok(n == 4 && emo[0].type == ANIM_EMO_JOY && emo[0].pos == 6 &&
	    emo[1].type == ANIM_EMO_SADNESS && emo[1].pos == 19 &&
	    emo[2].type == ANIM_EMO_WINK && emo[3].type == ANIM_EMO_JOY,
	    "four: joy at 6, sadness at 19, a wink, joy");
	tap_ok(anim_strip_emoticons("Oh :o really :O", out, sizeof(out), emo,
	    8, &n, err, sizeof(err)) == 0 && n == 2 &&
	    emo[0].type == ANIM_EMO_SURPRISE && strcmp(out, "Oh really") == 0,
	    "surprise :o and :O");
	tap_ok(anim_strip_emoticons("a long text", out, 5, emo, 8, &n, err,
	    sizeof(err)) == -1, "refuses a small output buffer");

	anim_strip_emoticons("I passed the exam :) but my cat is ill :( see "
	    "you ;)", out, sizeof(out), emo, 8, &n, err, sizeof(err));
	if (build(out, 25, &sr, &fs, emo, n) == -1) {
		tap_ok(0, "build with emoticons");
		return;
	}
	for (k = 0; k < fs.nframes; k++) {
		const struct fap_frame *f = &fs.frames[k];

		if (!f->set[FAP_EXPRESSION])
			continue;
		if (f->expression.select1 == FAP_EXPR_JOY &&
		    f->expression.intensity1 >= 40)
			joy++;
		if (f->expression.select1 == FAP_EXPR_SADNESS &&
		    f->expression.intensity1 >= 40)
			sad++;
		if (f->value[FAP_CLOSE_T_L_EYELID] >= 800 &&
		    f->value[FAP_CLOSE_T_R_EYELID] < 100)
			wink++;
	}
	tap_ok(fs.frames[0].set[FAP_EXPRESSION] && joy > 10 && sad > 10,
	    "FAP 2: joy (%d frames), then sadness (%d frames)", joy, sad);
	tap_ok(wink >= 2, "\";)\" closes one eyelid (%d frames)", wink);
	/* Not spoken: the words are those of the text without them. */
	speech_opts_init(&so);
	speech_synth("I passed the exam but my cat is ill see you", &so,
	    &plain, err, sizeof(err));
	words = (int)sr.nwords;
	tap_ok(plain.pcm != NULL && words == (int)plain.nwords &&
	    sr.nphonemes == plain.nphonemes, "the emoticons are not spoken "
	    "(%d words, %zu phonemes)", words, sr.nphonemes);
	speech_result_free(&plain);
	speech_result_free(&sr);
	fap_stream_free(&fs);
}

static void
test_misc(void)
{
	struct speech_result	 sr;
	struct fap_stream	 fs, back;
	struct anim_opts	 ao;
	struct speech_opts	 so;
	char			 err[256], *buf;
	size_t			 len;

	speech_opts_init(&so);
	if (speech_synth("Short.", &so, &sr, err, sizeof(err)) == -1) {
		tap_ok(0, "speech");
		return;
	}
	anim_opts_init(&ao);
	ao.fps = 9;
	tap_ok(anim_build(&sr, NULL, 0, &ao, &fs, err, sizeof(err)) == -1 &&
	    strstr(err, "frame rate 9") != NULL, "refuses 9 fps");
	ao.fps = 26;
	tap_ok(anim_build(&sr, NULL, 0, &ao, &fs, err, sizeof(err)) == -1,
	    "refuses 26 fps");
	ao.fps = 15;
	ao.name = "short-message";
	tap_ok(anim_build(&sr, NULL, 0, &ao, &fs, err, sizeof(err)) == 0,
	    "15 fps");
	tap_ok(fap_file_write(&fs, &buf, &len, err, sizeof(err)) == 0 &&
	    strncmp(buf, "2.1 short-message 15 ", 21) == 0,
	    "the track writes as .fap");
	tap_ok(fap_file_parse(buf, len, &back, err, sizeof(err)) == 0 &&
	    back.nframes == fs.nframes && back.frames[3].value[3] ==
	    fs.frames[3].value[3], "and reads back");
	tap_ok(anim_lip_gap(&fs.frames[0]) <= 0 &&
	    anim_frame_viseme(&fs.frames[0]) == VISEME_NONE,
	    "the first frame is the neutral face, lips closed");
	fap_stream_free(&back);
	fap_stream_free(&fs);
	free(buf);
	speech_result_free(&sr);
}

int
main(void)
{
	char	err[256];

	if (speech_init(NULL, err, sizeof(err)) == -1) {
		tap_ok(0, "speech_init: %s", err);
		return tap_done();
	}
	test_bilabial(25);
	test_bilabial(10);
	test_rounded(25);
	test_rounded(10);
	test_sequence(25);
	test_sequence(15);
	test_sequence(10);
	test_motion();
	test_emoticons();
	test_misc();
	return tap_done();
}
