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
 * Text to speech through espeak-ng's C API (1.51): 16-bit mono PCM at
 * 22050 Hz with phoneme and word events in samples.
 *
 * espeak-ng keeps global state and is not thread-safe: one synthesis at
 * a time per process, from one thread; concurrency means processes (the
 * render pool). espeak-ng also carries state from one utterance to the
 * next (noise generator, pitch flutter, timing), so only the first
 * synthesis after speech_init() matches a fresh process byte for byte;
 * espeak_Terminate() hangs in synchronous mode, so there is no in-process
 * reset. For identical output every time, fork each job from a process
 * that called speech_init() and has not spoken yet, or call
 * speech_synth_fork(), which does exactly that per call.
 */

#ifndef LM_SPEECH_H
#define LM_SPEECH_H

#include <stddef.h>
#include <stdint.h>

#define SPEECH_SAMPLE_RATE	22050	/* espeak-ng's native rate, Hz */
#define SPEECH_TEXT_MAX		1000	/* code points */
#define SPEECH_MAX_SECONDS	300	/* longer speech is refused */
#define SPEECH_VOICE_MAX	64	/* bytes of a voice name, with NUL */
#define SPEECH_PHONEME_MAX	8	/* bytes of an espeak-ng mnemonic */
#define SPEECH_RATE_MIN		80	/* words per minute */
#define SPEECH_RATE_MAX		450
#define SPEECH_RATE_DEFAULT	175
#define SPEECH_PITCH_DEFAULT	50	/* 0..100 */

struct speech_opts {
	const char	*voice;		/* NULL: speech_init()'s */
	int		 rate;		/* SPEECH_RATE_MIN..MAX */
	int		 pitch;		/* 0..100 */
	int		 ssml;		/* 1: the text is SSML */
};

/* Stress of a vowel, from espeak-ng's phoneme string ("h@l'oU"). */
#define SPEECH_STRESS_UNKNOWN	(-1)
#define SPEECH_STRESS_NONE	0
#define SPEECH_STRESS_SECONDARY	1	/* "," */
#define SPEECH_STRESS_PRIMARY	2	/* "'" */

struct speech_phoneme {
	char		name[SPEECH_PHONEME_MAX + 1]; /* "oU" */
	uint32_t	start;		/* first sample */
	uint32_t	len;		/* samples, to the next phoneme */
	int		stress;		/* SPEECH_STRESS_* */
	int		word;		/* into words; -1: pause */
};

struct speech_word {
	uint32_t	start;		/* first sample */
	uint32_t	len;		/* to its last phoneme's end */
	int		text_pos;	/* code points into the text */
	int		text_len;	/* code points */
};

struct speech_result {
	int16_t			*pcm;		/* mono, 22050 Hz */
	size_t			 nsamples;
	struct speech_phoneme	*phonemes;	/* in time order */
	size_t			 nphonemes;
	struct speech_word	*words;		/* in time order */
	size_t			 nwords;
};

struct speech_voice {
	char	name[SPEECH_VOICE_MAX];	/* "English (America)" */
	char	id[SPEECH_VOICE_MAX];	/* "gmw/en-US"; "adam" */
	char	lang[SPEECH_VOICE_MAX];	/* "en-us"; "variant" */
	int	gender;			/* 0 ?, 1 male, 2 female */
	int	variant;		/* 1: use as "en+adam" */
};

/*
 * Initialises espeak-ng (synchronous mode, phoneme events) and selects
 * voice (NULL: "en"), the default for speech_synth(). Once per process;
 * a second call fails. -1 with a reason if espeak-ng's data is missing or
 * the voice is unknown.
 */
int	speech_init(const char *voice, char *err, size_t errlen);

/* Defaults: the init voice, 175 words per minute, pitch 50, plain text. */
void	speech_opts_init(struct speech_opts *o);

/*
 * Checks text the way speech_synth() does: 1..SPEECH_TEXT_MAX code
 * points of valid UTF-8 (no overlong forms, surrogates or code points
 * above U+10FFFF), not only white space. Returns the number of code
 * points, or -1 with a reason.
 */
long	speech_check_text(const char *text, char *err, size_t errlen);

/*
 * Speaks text. Plain text is spoken as text: espeak-ng's SSML and
 * "[[phoneme]]" input stay off, so "<break/>" and "[[a]]" are read out
 * or dropped, never obeyed; control characters (espeak-ng's embedded
 * commands start with one) become spaces. o->ssml turns SSML on.
 * Fills r (free with speech_result_free()); -1 with a reason on bad
 * text, an unknown voice, rate or pitch out of range, speech longer than
 * SPEECH_MAX_SECONDS, or an espeak-ng error. Not reentrant.
 */
int	speech_synth(const char *text, const struct speech_opts *o,
	    struct speech_result *r, char *err, size_t errlen);

/*
 * As speech_synth(), run in a child process forked for this call, so
 * this process's espeak-ng state stays as speech_init() left it: the same
 * text and options give the same samples on every call, and a crash in
 * espeak-ng fails the call instead of the process. Costs a fork(), the
 * copy-on-write faults of the child and a pipe copy: 6 to 20 ms more
 * than speech_synth() on the shared 2-core build machine (fork and exit
 * alone take about 6 ms there; see bench_speech). The caller must not
 * have SIGCHLD ignored.
 */
int	speech_synth_fork(const char *text, const struct speech_opts *o,
	    struct speech_result *r, char *err, size_t errlen);

/*
 * Whether espeak-ng has the voice name: a voice's file ("gmw/en-US" or
 * "en-US"), language ("en-us") or name ("English (America)"), any case,
 * optionally with "+variant" ("en+adam"). espeak-ng itself takes any
 * name and falls back to some voice, so callers refuse unknown names
 * with this first. 1 known, 0 unknown, -1 before speech_init().
 */
int	speech_voice_known(const char *name);

void	speech_result_free(struct speech_result *r);

/* Duration of r in seconds. */
double	speech_duration(const struct speech_result *r);

/*
 * Every installed voice and variant (espeak_ListVoices), voices first.
 * *v is malloc'd (free() it). -1 before speech_init() or without memory.
 */
int	speech_voices(struct speech_voice **v, size_t *n, char *err,
	    size_t errlen);

#endif
