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
 * espeak-ng 1.51 in AUDIO_OUTPUT_SYNCHRONOUS mode: PCM and events come
 * through the synth callback; vowel stress comes from the phoneme trace
 * (what `espeak-ng -x` prints), aligned with the phoneme events.
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include <espeak-ng/speak_lib.h>

#include "err.h"
#include "file.h"
#include "speech.h"
#include "valid.h"

/* Events kept from the callback until the result is built. */
struct speech_event {
	int		type;		/* espeakEVENT_PHONEME, _WORD */
	uint32_t	sample;
	int		text_pos;
	int		length;
	char		name[SPEECH_PHONEME_MAX + 1];
};

/* One synthesis; espeak-ng hands it back as the events' user_data. */
struct speech_ctx {
	int16_t			*pcm;
	size_t			 npcm, cappcm;
	struct speech_event	*ev;
	size_t			 nev, capev;
	size_t			 maxsamples;
	int			 failed;	/* SPEECH_FAIL_* */
};

#define SPEECH_FAIL_MEMORY	1
#define SPEECH_FAIL_LONG	2
#define SPEECH_MAX_EVENTS	(1024 * 1024)
#define SPEECH_FORK_MAGIC	0x4c4d5350u	/* "LMSP" */

/*
 * espeak-ng is one global instance per process; this mirrors that: set
 * once by speech_init(), read by the rest.
 */
static struct {
	int	started;	/* espeak_Initialize() done */
	int	ready;		/* and a voice selected */
	char	voice[SPEECH_VOICE_MAX];
} speech_state;

static int
speech_callback(short *wav, int n, espeak_EVENT *ev)
{
	struct speech_ctx	*c;
	struct speech_event	*e;
	void			*p;
	size_t			 need;

	if (ev == NULL || (c = ev->user_data) == NULL)
		return 1;
	if (c->failed)
		return 1;
	if (wav != NULL && n > 0) {
		need = c->npcm + (size_t)n;
		if (need > c->maxsamples) {
			c->failed = SPEECH_FAIL_LONG;
			return 1;
		}
		if (need > c->cappcm) {
			size_t cap = c->cappcm ? c->cappcm : 65536;

			while (cap < need)
				cap *= 2;
			if ((p = realloc(c->pcm, cap * sizeof(*c->pcm))) ==
			    NULL) {
				c->failed = SPEECH_FAIL_MEMORY;
				return 1;
			}
			c->pcm = p;
			c->cappcm = cap;
		}
		memcpy(c->pcm + c->npcm, wav, (size_t)n * sizeof(*c->pcm));
		c->npcm = need;
	}
	for (; ev->type != espeakEVENT_LIST_TERMINATED; ev++) {
		if (ev->type != espeakEVENT_PHONEME &&
		    ev->type != espeakEVENT_WORD)
			continue;
		if (c->nev == c->capev) {
			size_t cap = c->capev ? c->capev * 2 : 256;

			if (cap > SPEECH_MAX_EVENTS || (p = realloc(c->ev,
			    cap * sizeof(*c->ev))) == NULL) {
				c->failed = SPEECH_FAIL_MEMORY;
				return 1;
			}
			c->ev = p;
			c->capev = cap;
		}
		e = &c->ev[c->nev++];
		memset(e, 0, sizeof(*e));
		e->type = ev->type;
		e->sample = ev->sample < 0 ? 0 : (uint32_t)ev->sample;
		e->text_pos = ev->text_position;
		e->length = ev->length;
		/*
		 * id.string: up to 8 bytes, NUL-terminated only if shorter;
		 * what follows the NUL is stale, keep it out of the result.
		 */
		if (ev->type == espeakEVENT_PHONEME)
			memcpy(e->name, ev->id.string, strnlen(ev->id.string,
			    SPEECH_PHONEME_MAX));
	}
	return 0;
}

int
speech_init(const char *voice, char *err, size_t errlen)
{
	int	rate;

	if (speech_state.ready)
		return err_set(err, errlen, "speech_init: espeak-ng is "
		    "initialised once per process");
	if (voice == NULL)
		voice = "en";
	if (strlen(voice) == 0 || strlen(voice) >= SPEECH_VOICE_MAX)
		return err_set(err, errlen, "voice name must be 1..%d "
		    "bytes", SPEECH_VOICE_MAX - 1);
	/*
	 * DONT_EXIT: without it espeak-ng calls exit() if data is missing.
	 * A retry after an unknown voice must not initialise twice.
	 */
	if (!speech_state.started) {
		rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, NULL,
		    espeakINITIALIZE_PHONEME_EVENTS |
		    espeakINITIALIZE_DONT_EXIT);
		if (rate != SPEECH_SAMPLE_RATE)
			return err_set(err, errlen, "espeak-ng failed to "
			    "start (sample rate %d; is espeak-ng-data "
			    "installed?)", rate);
		espeak_SetSynthCallback(speech_callback);
		speech_state.started = 1;
	}
	if (espeak_SetVoiceByName(voice) != EE_OK)
		return err_set(err, errlen, "unknown voice \"%s\" (see "
		    "espeak-ng --voices)", voice);
	snprintf(speech_state.voice, sizeof(speech_state.voice), "%s", voice);
	speech_state.ready = 1;
	return 0;
}

void
speech_opts_init(struct speech_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->rate = SPEECH_RATE_DEFAULT;
	o->pitch = SPEECH_PITCH_DEFAULT;
}

long
speech_check_text(const char *text, char *err, size_t errlen)
{
	size_t	len;
	long	n;

	if (text == NULL || (len = strlen(text)) == 0)
		return err_set(err, errlen, "text is empty");
	/* Bound the work before decoding: 4 bytes per code point at most. */
	if (len > 4 * SPEECH_TEXT_MAX)
		return err_set(err, errlen, "text is too long (%zu bytes;"
		    " at most %d characters)", len, SPEECH_TEXT_MAX);
	if ((n = valid_utf8(text, len)) < 0)
		return err_set(err, errlen, "text is not valid UTF-8 "
		    "(bad, overlong or truncated sequence, or a surrogate)");
	if (n > SPEECH_TEXT_MAX)
		return err_set(err, errlen, "text is too long (%ld "
		    "characters; at most %d)", n, SPEECH_TEXT_MAX);
	if (strspn(text, " \t\r\n\v\f") == len)
		return err_set(err, errlen, "text is empty (only white "
		    "space)");
	return n;
}

/*
 * A copy of text safe to hand to espeak-ng: C0 and C1 control
 * characters and DEL become one space each, so the code point count and
 * every word's position stay as they were. espeak-ng reads "\001" as the
 * start of an embedded command (voice, speed, pitch) even in plain text.
 */
static char *
speech_sanitise(const char *text)
{
	const unsigned char	*s = (const unsigned char *)text;
	char			*out, *o;

	if ((out = malloc(strlen(text) + 1)) == NULL)
		return NULL;
	for (o = out; *s != '\0'; s++) {
		if (*s == 0xc2 && s[1] >= 0x80 && s[1] <= 0x9f) {
			*o++ = ' ';
			s++;
		} else if ((*s < 0x20 && *s != '\t' && *s != '\n' &&
		    *s != '\r') || *s == 0x7f)
			*o++ = ' ';
		else
			*o++ = (char)*s;
	}
	*o = '\0';
	return out;
}

static int
speech_sep(int c)
{
	return c == '|' || c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

static int
speech_stress_mark(int c)
{
	return c == '\'' || c == ',' || c == '%' || c == '=';
}

static int
speech_is_pause(const char *name)
{
	return name[0] == '_' || strcmp(name, "||") == 0;
}

/* 1 if the trace holds name at q as a whole token. */
static int
speech_token_at(const char *tr, size_t tlen, size_t q, const char *name,
    size_t n)
{
	if (q + n > tlen || memcmp(tr + q, name, n) != 0)
		return 0;
	return q + n == tlen || speech_sep((unsigned char)tr[q + n]) ||
	    speech_stress_mark((unsigned char)tr[q + n]) || tr[q + n] == '_';
}

/*
 * Phoneme events carry no stress; the phoneme trace does ("h|@|l|'oU",
 * one clause a line, stress marks before the vowel). Walk both in order:
 * a pause event matches only the next token (clause-final pauses are not
 * in the trace); any other event is looked for within the next few
 * tokens, skipping trace tokens that make no event, and the marks in
 * front of it give its stress.
 */
static void
speech_stress(struct speech_result *r, const char *tr, size_t tlen)
{
	struct speech_phoneme	*ph;
	size_t			 i, q, t, n, pos = 0;
	int			 k, stress;

	for (i = 0; i < r->nphonemes; i++) {
		ph = &r->phonemes[i];
		n = strlen(ph->name);
		if (speech_is_pause(ph->name)) {
			ph->stress = SPEECH_STRESS_NONE;
			for (q = pos; q < tlen &&
			    speech_sep((unsigned char)tr[q]); q++)
				;
			if (tr != NULL && speech_token_at(tr, tlen, q, ph->name,
			    n))
				pos = q + n;
			continue;
		}
		ph->stress = SPEECH_STRESS_UNKNOWN;
		if (tr == NULL || n == 0)
			continue;
		for (k = 0, q = pos; k < 4 && q < tlen; k++) {
			while (q < tlen && speech_sep((unsigned char)tr[q]))
				q++;
			stress = SPEECH_STRESS_NONE;
			for (t = q; t < tlen && speech_stress_mark(
			    (unsigned char)tr[t]); t++)
				if (tr[t] == '\'')
					stress = SPEECH_STRESS_PRIMARY;
				else if (tr[t] == ',' &&
				    stress == SPEECH_STRESS_NONE)
					stress = SPEECH_STRESS_SECONDARY;
			if (speech_token_at(tr, tlen, t, ph->name, n)) {
				ph->stress = stress;
				pos = t + n;
				break;
			}
			while (q < tlen && !speech_sep((unsigned char)tr[q]))
				q++;
		}
	}
}

/* Events (in callback order, which is time order) into the result. */
static int
speech_build(struct speech_ctx *c, struct speech_result *r, char *err,
    size_t errlen)
{
	struct speech_event	*e;
	struct speech_phoneme	*ph;
	struct speech_word	*w;
	size_t			 i, np = 0, nw = 0;
	uint32_t		 prev = 0, end;
	int			 word = -1;

	for (i = 0; i < c->nev; i++)
		if (c->ev[i].type == espeakEVENT_PHONEME)
			np++;
		else
			nw++;
	r->phonemes = calloc(np ? np : 1, sizeof(*r->phonemes));
	r->words = calloc(nw ? nw : 1, sizeof(*r->words));
	if (r->phonemes == NULL || r->words == NULL)
		return err_set(err, errlen, "out of memory for %zu "
		    "events", c->nev);
	for (i = 0; i < c->nev; i++) {
		e = &c->ev[i];
		/* Keep time monotonic and inside the audio. */
		if (e->sample > c->npcm)
			e->sample = (uint32_t)c->npcm;
		if (e->sample < prev)
			e->sample = prev;
		prev = e->sample;
		if (e->type == espeakEVENT_WORD) {
			w = &r->words[r->nwords];
			w->start = e->sample;
			w->text_pos = e->text_pos > 0 ? e->text_pos - 1 : 0;
			w->text_len = e->length > 0 ? e->length : 0;
			word = (int)r->nwords++;
			continue;
		}
		ph = &r->phonemes[r->nphonemes++];
		memcpy(ph->name, e->name, SPEECH_PHONEME_MAX);
		ph->start = e->sample;
		ph->word = speech_is_pause(ph->name) ? -1 : word;
	}
	for (i = 0; i < r->nphonemes; i++) {
		ph = &r->phonemes[i];
		end = i + 1 < r->nphonemes ? r->phonemes[i + 1].start :
		    (uint32_t)c->npcm;
		ph->len = end - ph->start;
		if (ph->word >= 0) {
			w = &r->words[ph->word];
			w->len = end - w->start;
		}
	}
	return 0;
}

void
speech_result_free(struct speech_result *r)
{
	free(r->pcm);
	free(r->phonemes);
	free(r->words);
	memset(r, 0, sizeof(*r));
}

double
speech_duration(const struct speech_result *r)
{
	return (double)r->nsamples / SPEECH_SAMPLE_RATE;
}

int
speech_synth(const char *text, const struct speech_opts *o,
    struct speech_result *r, char *err, size_t errlen)
{
	struct speech_ctx	 c;
	struct speech_opts	 def;
	const char		*voice;
	char			*clean = NULL, *trace = NULL;
	size_t			 tracelen = 0;
	FILE			*tf;
	espeak_ERROR		 rv;
	unsigned int		 flags;

	memset(r, 0, sizeof(*r));
	if (!speech_state.ready)
		return err_set(err, errlen, "speech_init() was not "
		    "called");
	if (o == NULL) {
		speech_opts_init(&def);
		o = &def;
	}
	if (speech_check_text(text, err, errlen) < 0)
		return -1;
	voice = o->voice != NULL ? o->voice : speech_state.voice;
	if (strlen(voice) == 0 || strlen(voice) >= SPEECH_VOICE_MAX)
		return err_set(err, errlen, "voice name must be 1..%d "
		    "bytes", SPEECH_VOICE_MAX - 1);
	if (o->rate < SPEECH_RATE_MIN || o->rate > SPEECH_RATE_MAX)
		return err_set(err, errlen, "rate %d out of range %d..%d "
		    "words per minute", o->rate, SPEECH_RATE_MIN,
		    SPEECH_RATE_MAX);
	if (o->pitch < 0 || o->pitch > 100)
		return err_set(err, errlen, "pitch %d out of range "
		    "0..100", o->pitch);
	if (espeak_SetVoiceByName(voice) != EE_OK)
		return err_set(err, errlen, "unknown voice \"%s\" (see "
		    "espeak-ng --voices)", voice);
	/* Global parameters: set every time, a voice change may reset them. */
	espeak_SetParameter(espeakRATE, o->rate, 0);
	espeak_SetParameter(espeakPITCH, o->pitch, 0);
	espeak_SetParameter(espeakVOLUME, 100, 0);
	espeak_SetParameter(espeakRANGE, 50, 0);
	espeak_SetParameter(espeakPUNCTUATION, espeakPUNCT_NONE, 0);
	espeak_SetParameter(espeakCAPITALS, 0, 0);
	espeak_SetParameter(espeakWORDGAP, 0, 0);

	if ((clean = speech_sanitise(text)) == NULL)
		return err_set(err, errlen, "out of memory");
	memset(&c, 0, sizeof(c));
	c.maxsamples = (size_t)SPEECH_MAX_SECONDS * SPEECH_SAMPLE_RATE;
	if ((tf = open_memstream(&trace, &tracelen)) != NULL)
		espeak_SetPhonemeTrace(espeakPHONEMES_SHOW | ('|' << 8), tf);
	/* Never espeakPHONEMES: "[[...]]" must be read, not obeyed. */
	flags = espeakCHARS_UTF8 | (o->ssml ? espeakSSML : 0);
	rv = espeak_Synth(clean, strlen(clean) + 1, 0, POS_CHARACTER, 0,
	    flags, NULL, &c);
	if (tf != NULL) {
		espeak_SetPhonemeTrace(0, NULL);
		fclose(tf);
	}
	free(clean);
	if (rv != EE_OK || c.failed) {
		if (c.failed == SPEECH_FAIL_LONG)
			err_set(err, errlen, "speech longer than %d s",
			    SPEECH_MAX_SECONDS);
		else if (c.failed == SPEECH_FAIL_MEMORY)
			err_set(err, errlen, "out of memory for speech");
		else
			err_set(err, errlen, "espeak-ng synthesis failed "
			    "(error %d)", (int)rv);
		goto fail;
	}
	r->pcm = c.pcm;
	r->nsamples = c.npcm;
	c.pcm = NULL;
	if (speech_build(&c, r, err, errlen) == -1)
		goto fail;
	speech_stress(r, trace, trace != NULL ? tracelen : 0);
	free(trace);
	free(c.ev);
	return 0;
fail:
	free(trace);
	free(c.pcm);
	free(c.ev);
	speech_result_free(r);
	return -1;
}

/* The child's answer: this header, then the arrays it counts. */
struct speech_fork_hdr {
	uint32_t	magic;
	int32_t		rv;
	uint64_t	nsamples;
	uint64_t	nphonemes;
	uint64_t	nwords;
	char		err[256];
};

static void __attribute__((noreturn))
speech_fork_child(int fd, const char *text, const struct speech_opts *o)
{
	struct speech_fork_hdr	h;
	struct speech_result	r;

	memset(&h, 0, sizeof(h));
	h.magic = SPEECH_FORK_MAGIC;
	h.rv = speech_synth(text, o, &r, h.err, sizeof(h.err));
	if (h.rv == 0) {
		h.nsamples = r.nsamples;
		h.nphonemes = r.nphonemes;
		h.nwords = r.nwords;
	}
	if (file_all(file_vwrite, fd, &h, sizeof(h)) == -1 || (h.rv == 0 &&
	    (file_all(file_vwrite, fd, r.pcm, r.nsamples *
	    sizeof(*r.pcm)) == -1 || file_all(file_vwrite, fd, r.phonemes,
	    r.nphonemes * sizeof(*r.phonemes)) == -1 ||
	    file_all(file_vwrite, fd, r.words, r.nwords *
	    sizeof(*r.words)) == -1)))
		_exit(1);
	_exit(0);
}

int
speech_synth_fork(const char *text, const struct speech_opts *o,
    struct speech_result *r, char *err, size_t errlen)
{
	struct speech_fork_hdr	h;
	pid_t			pid;
	int			fd[2], status, ok;

	memset(r, 0, sizeof(*r));
	if (!speech_state.ready)
		return err_set(err, errlen, "speech_init() was not "
		    "called");
	if (speech_check_text(text, err, errlen) < 0)
		return -1;
	if (pipe(fd) == -1)
		return err_set(err, errlen, "pipe: %s", strerror(errno));
	if ((pid = fork()) == -1) {
		close(fd[0]);
		close(fd[1]);
		return err_set(err, errlen, "fork: %s", strerror(errno));
	}
	if (pid == 0) {
		close(fd[0]);
		speech_fork_child(fd[1], text, o);
	}
	close(fd[1]);
	ok = file_all(read, fd[0], &h, sizeof(h)) == 0 &&
	    h.magic == SPEECH_FORK_MAGIC;
	if (ok && h.rv == 0) {
		/* Trust but bound: the child is us, yet counts size memory. */
		if (h.nsamples > (uint64_t)SPEECH_MAX_SECONDS *
		    SPEECH_SAMPLE_RATE || h.nphonemes > SPEECH_MAX_EVENTS ||
		    h.nwords > SPEECH_MAX_EVENTS)
			ok = 0;
		else {
			r->nsamples = (size_t)h.nsamples;
			r->nphonemes = (size_t)h.nphonemes;
			r->nwords = (size_t)h.nwords;
			r->pcm = malloc(r->nsamples ? r->nsamples *
			    sizeof(*r->pcm) : 1);
			r->phonemes = malloc(r->nphonemes ? r->nphonemes *
			    sizeof(*r->phonemes) : 1);
			r->words = malloc(r->nwords ? r->nwords *
			    sizeof(*r->words) : 1);
			ok = r->pcm != NULL && r->phonemes != NULL &&
			    r->words != NULL &&
			    file_all(read, fd[0], r->pcm, r->nsamples *
			    sizeof(*r->pcm)) == 0 &&
			    file_all(read, fd[0], r->phonemes, r->nphonemes *
			    sizeof(*r->phonemes)) == 0 &&
			    file_all(read, fd[0], r->words, r->nwords *
			    sizeof(*r->words)) == 0;
		}
	}
	close(fd[0]);
	while (waitpid(pid, &status, 0) == -1 && errno == EINTR)
		;
	if (!ok) {
		speech_result_free(r);
		if (WIFSIGNALED(status))
			return err_set(err, errlen, "speech process "
			    "killed by signal %d", WTERMSIG(status));
		return err_set(err, errlen, "speech process failed "
		    "(exit %d)", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
	}
	if (h.rv != 0) {
		h.err[sizeof(h.err) - 1] = '\0';
		return err_set(err, errlen, "%s", h.err);
	}
	return 0;
}

int
speech_voices(struct speech_voice **out, size_t *nout, char *err,
    size_t errlen)
{
	const espeak_VOICE	**v, **var;
	espeak_VOICE		  spec;
	struct speech_voice	 *sv;
	size_t			  n = 0, nv = 0, i, k = 0;
	const char		 *id;

	*out = NULL;
	*nout = 0;
	if (!speech_state.ready)
		return err_set(err, errlen, "speech_init() was not "
		    "called");
	v = espeak_ListVoices(NULL);
	for (n = 0; v != NULL && v[n] != NULL; n++)
		;
	if ((sv = calloc(n + 1, sizeof(*sv))) == NULL)
		return err_set(err, errlen, "out of memory");
	for (i = 0; i < n; i++, k++) {
		snprintf(sv[k].name, sizeof(sv[k].name), "%s",
		    v[i]->name ? v[i]->name : "");
		snprintf(sv[k].id, sizeof(sv[k].id), "%s",
		    v[i]->identifier ? v[i]->identifier : "");
		/* languages: priority byte, name, NUL, ... */
		snprintf(sv[k].lang, sizeof(sv[k].lang), "%s",
		    v[i]->languages && v[i]->languages[0] ?
		    v[i]->languages + 1 : "");
		sv[k].gender = v[i]->gender;
	}
	/* The list is espeak-ng's static buffer: copy before listing again. */
	memset(&spec, 0, sizeof(spec));
	spec.languages = "variant";
	var = espeak_ListVoices(&spec);
	for (nv = 0; var != NULL && var[nv] != NULL; nv++)
		;
	if (nv > 0) {
		struct speech_voice *p;

		if ((p = realloc(sv, (n + nv) * sizeof(*sv))) == NULL) {
			free(sv);
			return err_set(err, errlen, "out of memory");
		}
		sv = p;
		for (i = 0; i < nv; i++, k++) {
			memset(&sv[k], 0, sizeof(sv[k]));
			id = var[i]->identifier ? var[i]->identifier : "";
			if (strncmp(id, "!v/", 3) == 0)
				id += 3;
			snprintf(sv[k].name, sizeof(sv[k].name), "%s",
			    var[i]->name ? var[i]->name : "");
			snprintf(sv[k].id, sizeof(sv[k].id), "%s", id);
			snprintf(sv[k].lang, sizeof(sv[k].lang), "variant");
			sv[k].gender = var[i]->gender;
			sv[k].variant = 1;
		}
	}
	*out = sv;
	*nout = k;
	return 0;
}

/* name is one of espeak-ng's own voice names, without a "+variant". */
static int
speech_voice_match(const struct speech_voice *v, size_t n, const char *name,
    size_t len, int variant)
{
	const char	*base;
	size_t		 i;

	for (i = 0; i < n; i++) {
		if (v[i].variant != variant)
			continue;
		base = strrchr(v[i].id, '/');
		base = base != NULL ? base + 1 : v[i].id;
		if ((strlen(v[i].id) == len &&
		    strncasecmp(v[i].id, name, len) == 0) ||
		    (strlen(base) == len && strncasecmp(base, name, len) == 0) ||
		    (!variant && strlen(v[i].lang) == len &&
		    strncasecmp(v[i].lang, name, len) == 0) ||
		    (strlen(v[i].name) == len &&
		    strncasecmp(v[i].name, name, len) == 0))
			return 1;
	}
	return 0;
}

int
speech_voice_known(const char *name)
{
	struct speech_voice	*v;
	const char		*plus;
	size_t			 n, len;
	char			 err[128];
	int			 ok;

	if (name == NULL || (len = strlen(name)) == 0 ||
	    len >= SPEECH_VOICE_MAX)
		return 0;
	if (speech_voices(&v, &n, err, sizeof(err)) == -1)
		return -1;
	/* "en", "gmw/en-US", "en-us", "English (America)", "en+adam". */
	if ((plus = strchr(name, '+')) != NULL)
		ok = plus > name && plus[1] != '\0' &&
		    speech_voice_match(v, n, name, (size_t)(plus - name), 0) &&
		    speech_voice_match(v, n, plus + 1, strlen(plus + 1), 1);
	else
		ok = speech_voice_match(v, n, name, len, 0);
	free(v);
	return ok;
}
