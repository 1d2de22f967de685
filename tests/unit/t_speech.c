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
 * Unit tests of core/talk/speech.c with the real espeak-ng: audio and events,
 * determinism through speech_synth_fork(), every refusal, markup.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "speech.h"
#include "tap.h"

static void
bad(const char *text, const struct speech_opts *o, const char *want,
    const char *name)
{
	struct speech_result	r;
	char			err[256] = "";
	int			rv;

	rv = speech_synth(text, o, &r, err, sizeof(err));
	tap_refuses(r.pcm == NULL, rv, err, want, name);
	if (rv == 0)
		speech_result_free(&r);
}

/* Phoneme names without pauses, space separated. */
static void
names(const struct speech_result *r, char *buf, size_t len)
{
	size_t	i, o = 0;

	buf[0] = '\0';
	for (i = 0; i < r->nphonemes && o + 12 < len; i++) {
		if (r->phonemes[i].name[0] == '_')
			continue;
		o += (size_t)snprintf(buf + o, len - o, "%s%s", o ? " " : "",
		    r->phonemes[i].name);
	}
}

static int
same(const struct speech_result *a, const struct speech_result *b)
{
	return a->nsamples == b->nsamples && a->nphonemes == b->nphonemes &&
	    memcmp(a->pcm, b->pcm, a->nsamples * sizeof(*a->pcm)) == 0 &&
	    memcmp(a->phonemes, b->phonemes, a->nphonemes *
	    sizeof(*a->phonemes)) == 0;
}

static void
test_basic(void)
{
	struct speech_result	 r;
	struct speech_opts	 o;
	char			 err[256], buf[512];
	size_t			 i, sum = 0;
	int			 ordered = 1, peak = 0, inword = 1;

	speech_opts_init(&o);
	tap_ok(speech_synth("Hello world", &o, &r, err, sizeof(err)) == 0,
	    "speaks \"Hello world\"");
	if (r.pcm == NULL) {
		tap_diag("%s", err);
		return;
	}
	for (i = 0; i < r.nsamples; i++)
		if (abs(r.pcm[i]) > peak)
			peak = abs(r.pcm[i]);
	tap_ok(r.nsamples > SPEECH_SAMPLE_RATE / 2 && peak > 1000,
	    "PCM: %zu samples (%.2f s), peak %d", r.nsamples,
	    speech_duration(&r), peak);
	names(&r, buf, sizeof(buf));
	TAP_STREQ(buf, "h @ l oU w 3: l d", "phonemes as espeak-ng names "
	    "them");
	for (i = 0; i < r.nphonemes; i++) {
		if (i > 0 && r.phonemes[i].start < r.phonemes[i - 1].start)
			ordered = 0;
		sum += r.phonemes[i].len;
		if (r.phonemes[i].name[0] != '_' && r.phonemes[i].word < 0)
			inword = 0;
	}
	tap_ok(ordered && r.nphonemes > 0 && r.phonemes[r.nphonemes - 1].start
	    <= r.nsamples, "phoneme events in time order, inside the audio");
	tap_ok(r.nphonemes > 0 && r.phonemes[0].start + sum == r.nsamples,
	    "phoneme durations add up to the audio");
	tap_ok(r.nwords == 2 && r.words[0].text_pos == 0 &&
	    r.words[0].text_len == 5 && r.words[1].text_pos == 6 &&
	    r.words[1].start > r.words[0].start, "two word events, "
	    "positions 0 and 6");
	tap_ok(inword && r.phonemes[1].word == 0 &&
	    r.phonemes[r.nphonemes - 3].word == 1, "each phoneme knows its "
	    "word");
	for (i = 0; i < r.nphonemes; i++)
		if (strcmp(r.phonemes[i].name, "oU") == 0)
			break;
	tap_ok(i < r.nphonemes && r.phonemes[i].stress ==
	    SPEECH_STRESS_PRIMARY && r.phonemes[1].stress ==
	    SPEECH_STRESS_NONE, "stress: h@l'oU, oU primary, @ unstressed");

	o.voice = "en-us";
	o.rate = 300;
	o.pitch = 80;
	i = r.nsamples;
	speech_result_free(&r);
	speech_synth("Hello world", &o, &r, err, sizeof(err));
	tap_ok(r.pcm != NULL && r.nsamples < i * 3 / 4, "en-us at 300 wpm, "
	    "pitch 80: shorter (%zu samples, was %zu)", r.nsamples, i);
	speech_result_free(&r);
	o.voice = "de";
	o.rate = SPEECH_RATE_DEFAULT;
	tap_ok(speech_synth("Grüße aus München", &o, &r, err, sizeof(err)) ==
	    0 && r.nwords == 3 && r.words[1].text_pos == 6 &&
	    r.words[2].text_pos == 10, "German; word positions count code "
	    "points, not bytes");
	speech_result_free(&r);
	o.voice = "en+f3";
	tap_ok(speech_synth("Hello", &o, &r, err, sizeof(err)) == 0,
	    "a variant: en+f3");
	speech_result_free(&r);
}

static void
test_errors(void)
{
	struct speech_opts	o;
	char			text[1100], err[256];

	speech_opts_init(&o);
	bad("", &o, "empty", "empty text");
	bad(" \t\n ", &o, "empty", "white space only");
	memset(text, 'a', 1001);
	text[1001] = '\0';
	bad(text, &o, "too long (1001 characters", "1001 characters");
	text[1000] = '\0';
	tap_ok(speech_check_text(text, err, sizeof(err)) == 1000,
	    "1000 characters are fine");
	/* 1000 characters of two bytes each: counted as characters. */
	for (int i = 0; i < 500; i++)
		memcpy(text + 2 * i, "\xc3\xa9", 2);
	text[1000] = '\0';
	tap_ok(speech_check_text(text, err, sizeof(err)) == 500,
	    "500 e-acute in 1000 bytes are 500 characters");
	bad("abc\xff", &o, "not valid UTF-8", "a stray 0xff");
	bad("\xc0\xaf", &o, "not valid UTF-8", "an overlong '/'");
	bad("a\xe0\x80\xaf", &o, "not valid UTF-8", "a 3-byte overlong");
	bad("\xed\xa0\x80", &o, "not valid UTF-8", "a surrogate");
	bad("\xf4\x90\x80\x80", &o, "not valid UTF-8", "above U+10FFFF");
	bad("ab\xe2\x82", &o, "not valid UTF-8", "a truncated sequence");
	o.voice = "xx-nosuchvoice";
	bad("hello", &o, "unknown voice \"xx-nosuchvoice\"", "an unknown "
	    "voice");
	o.voice = NULL;
	o.rate = 10;
	bad("hello", &o, "rate 10 out of range", "rate 10");
	o.rate = SPEECH_RATE_DEFAULT;
	o.pitch = 101;
	bad("hello", &o, "pitch 101", "pitch 101");
}

static void
test_markup(void)
{
	struct speech_result	r, s;
	struct speech_opts	o;
	char			err[256], a[512], b[512];
	int			rv;
	const char		*brk = "wait <break time=\"5s\"/> done";

	speech_opts_init(&o);
	rv = speech_synth(brk, &o, &r, err, sizeof(err));
	tap_ok(rv == 0, "plain text with an SSML tag");
	o.ssml = 1;
	rv = speech_synth(brk, &o, &s, err, sizeof(err));
	tap_ok(rv == 0, "the same as SSML");
	tap_ok(r.nwords >= 5 && s.nwords == 2 && speech_duration(&s) > 5 &&
	    speech_duration(&r) < speech_duration(&s) - 1,
	    "plain: the tag is read out (%zu words, %.2f s), not obeyed; "
	    "SSML: a 5 s break (%zu words, %.2f s)", r.nwords,
	    speech_duration(&r), s.nwords, speech_duration(&s));
	speech_result_free(&r);
	speech_result_free(&s);

	o.ssml = 0;
	tap_ok(speech_synth("&amp;", &o, &r, err, sizeof(err)) == 0 &&
	    r.nwords == 2, "plain: \"&amp;\" is two words, not an entity");
	speech_result_free(&r);

	/* "[[h@l'oU]]" would be "hello" with espeakPHONEMES. */
	speech_synth("[[h@l'oU]]", &o, &r, err, sizeof(err));
	speech_synth("hello", &o, &s, err, sizeof(err));
	names(&r, a, sizeof(a));
	names(&s, b, sizeof(b));
	tap_ok(r.pcm != NULL && strcmp(a, b) != 0 && r.nwords > 1,
	    "\"[[h@l'oU]]\" is not taken as phonemes (%s)", a);
	speech_result_free(&r);
	speech_result_free(&s);

	/* "\001" starts an espeak-ng embedded command, e.g. speed 450. */
	speech_synth("one \001" "450S two three", &o, &r, err, sizeof(err));
	speech_synth("one  450S two three", &o, &s, err, sizeof(err));
	names(&r, a, sizeof(a));
	names(&s, b, sizeof(b));
	tap_ok(r.pcm != NULL && s.pcm != NULL && r.nwords == s.nwords &&
	    strcmp(a, b) == 0, "a control character is a space: no "
	    "embedded commands (%zu words)", r.nwords);
	speech_result_free(&r);
	speech_result_free(&s);
}

static void
test_determinism(void)
{
	struct speech_result	a, b, c, d;
	struct speech_opts	o;
	char			err[256];
	const char		*text = "The same words, the same samples.";

	speech_opts_init(&o);
	tap_ok(speech_synth_fork(text, &o, &a, err, sizeof(err)) == 0,
	    "speech_synth_fork");
	tap_ok(speech_synth_fork(text, &o, &b, err, sizeof(err)) == 0 &&
	    a.pcm != NULL && same(&a, &b), "forked twice: identical samples "
	    "and events");
	tap_ok(a.nwords == 6 && a.words[5].text_pos == 25,
	    "words travel through the pipe");
	/* This process has only spoken in children so far... */
	speech_synth(text, &o, &c, err, sizeof(err));
	speech_synth(text, &o, &d, err, sizeof(err));
	tap_ok(c.pcm != NULL && same(&a, &c), "the first synthesis in a "
	    "process equals the forked one");
	tap_diag("a second in-process synthesis is %s (espeak-ng carries "
	    "state between utterances)", same(&c, &d) ? "identical" :
	    "different");
	speech_result_free(&a);
	speech_result_free(&b);
	speech_result_free(&c);
	speech_result_free(&d);
	tap_ok(speech_synth_fork("", &o, &a, err, sizeof(err)) == -1 &&
	    strstr(err, "empty") != NULL, "forked: errors come back");
	o.voice = "xx-nosuchvoice";
	tap_ok(speech_synth_fork("hello", &o, &a, err, sizeof(err)) == -1 &&
	    strstr(err, "unknown voice") != NULL,
	    "forked: an unknown voice is reported from the child");
}

static void
test_voices(void)
{
	struct speech_voice	*v;
	size_t			 n, i, nv = 0;
	char			 err[256];
	int			 us = 0, de = 0;

	tap_ok(speech_voices(&v, &n, err, sizeof(err)) == 0, "speech_voices");
	for (i = 0; i < n; i++) {
		if (strcmp(v[i].id, "gmw/en-US") == 0 &&
		    strcmp(v[i].lang, "en-us") == 0)
			us = 1;
		if (strcmp(v[i].lang, "de") == 0)
			de = 1;
		nv += v[i].variant;
	}
	tap_ok(n > 100 && us && de && nv > 10, "%zu voices and variants "
	    "(%zu variants), en-us and de among them", n, nv);
	free(v);
}

int
main(void)
{
	char	err[256];

	tap_ok(speech_synth("hi", NULL, &(struct speech_result){ 0 }, err,
	    sizeof(err)) == -1 && strstr(err, "speech_init") != NULL,
	    "speech_synth before speech_init fails");
	tap_ok(speech_init("xx-nosuchvoice", err, sizeof(err)) == -1 &&
	    strstr(err, "unknown voice") != NULL, "speech_init: an unknown "
	    "voice");
	/* Determinism first: the process has not spoken yet. */
	tap_ok(speech_init(NULL, err, sizeof(err)) == 0, "speech_init");
	tap_ok(speech_init(NULL, err, sizeof(err)) == -1 &&
	    strstr(err, "once") != NULL, "only once per process");
	test_determinism();
	test_basic();
	test_errors();
	test_markup();
	test_voices();
	return tap_done();
}
