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
 * Phonemes to FAPs. Each phoneme becomes one key (a viseme held over an
 * interval) per target; between keys the mouth blends two visemes
 * (FAP 1, ISO/IEC 14496-2 C.3.2) and the same blend drives the low-level
 * lip and jaw FAPs. Blinks, sway, nods, brows and expressions on top.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "err.h"
#include "viseme.h"

#ifndef M_PI
#define M_PI	3.14159265358979323846
#endif

#define ANIM_AU_PER_DEG	(M_PI / 180 * 1e5)	/* AU: 1e-5 rad */
#define ANIM_HEAD_MAX	3.0		/* degrees, each axis */
#define ANIM_TRANS_MAX	0.18		/* s: longest transition */
#define ANIM_REST_PAUSE	0.15		/* s: pauses to rest */
#define ANIM_XFADE	0.4		/* s: expression cross-fade */
#define ANIM_LEAD	0.03		/* s: the mouth leads the voice */
#define ANIM_ENV_WIN	0.04		/* s: the loudness window */
#define ANIM_ENV_MIN	0.55		/* the jaw's share the voice leaves */

/* Key priorities: who keeps its hold where two keys overlap. */
#define ANIM_PRIO_REST		0
#define ANIM_PRIO_PLAIN		1
#define ANIM_PRIO_LABIODENTAL	2
#define ANIM_PRIO_BILABIAL	3

/* The mouth as low-level FAP values (Table C-1 units). */
struct anim_mouth {
	double	jaw;		/* 3 open_jaw, MNS */
	double	upper;		/* 4, 8, 9: top lip down, MNS */
	double	lower;		/* 5, 10, 11: bottom lip up, MNS */
	double	stretch;	/* 6, 7: corners out, MW */
	double	corner;		/* 12, 13: corners up, MNS */
	double	push_b;		/* 16: bottom lip forward, MNS */
	double	push_t;		/* 17: top lip forward, MNS */
};

/*
 * One shape per viseme. PP presses the lips (gap = jaw - upper - lower
 * < 0); FF lifts the lower lip to the teeth and tucks it; CH, RR, oh, ou
 * round (corners in, lips out); ih, E, SS spread.
 */
/*
 * The rest between phrases presses the lips lightly: a photo smiling
 * with its teeth (a model with a lipgap) closes them, a shut one stays
 * shut. Open vowels open as far as natural speech does (the lip gap of
 * issue 13's landmark judge: its 90th percentile 0.15 to 0.35 of the
 * eye-corner distance).
 */
static const struct anim_mouth anim_shapes[VISEME_COUNT] = {
	[VISEME_NONE] =	{ 0, 15, 25, 0, 0, 0, 0 },
	[VISEME_PP] =	{ 20, 40, 60, 0, 0, 20, 20 },
	[VISEME_FF] =	{ 80, -40, 90, 10, 0, -80, 20 },
	[VISEME_TH] =	{ 150, 0, 0, 20, 0, 0, 0 },
	[VISEME_DD] =	{ 140, 0, 0, 30, 0, 0, 0 },
	[VISEME_KK] =	{ 170, 0, 0, 20, 0, 0, 0 },
	[VISEME_CH] =	{ 120, 0, 0, -90, 0, 90, 110 },
	[VISEME_SS] =	{ 70, 0, 0, 60, 10, 0, 0 },
	[VISEME_NN] =	{ 130, 0, 0, 30, 0, 0, 0 },
	[VISEME_RR] =	{ 130, 0, 0, -70, 0, 50, 60 },
	[VISEME_AA] =	{ 820, 0, 0, 40, 0, 0, 0 },
	[VISEME_E] =	{ 520, 0, 0, 90, 15, 0, 0 },
	[VISEME_IH] =	{ 320, 0, 0, 150, 30, 0, 0 },
	[VISEME_OH] =	{ 620, 0, 0, -85, 0, 90, 100 },
	[VISEME_OU] =	{ 340, 0, 0, -120, 0, 170, 170 },
};

struct anim_key {
	double			a, b;		/* hold, seconds */
	int			v;		/* viseme */
	int			prio;
	int			flags;		/* VISEME_F_* */
	struct anim_mouth	m;
};

struct anim_keys {
	struct anim_key	*k;
	size_t		 n, cap;
};

/* xorshift32: small, seeded, the same on every platform. */
struct anim_rng {
	uint32_t	s;
};

static double
anim_rand(struct anim_rng *r)
{
	r->s ^= r->s << 13;
	r->s ^= r->s >> 17;
	r->s ^= r->s << 5;
	return (r->s >> 8) / 16777216.0;
}

void
anim_opts_init(struct anim_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->fps = ANIM_FPS_DEFAULT;
	o->seed = 1;
	o->blinks = 1;
	o->head = 1;
	o->brows = 1;
}

/* Emoticon forms, longest first where one is a prefix of another. */
static const struct {
	const char	*s;
	int		 type;
} anim_emoticons[] = {
	{ ":'(", ANIM_EMO_SADNESS },
	{ ":-)", ANIM_EMO_JOY }, { ":-D", ANIM_EMO_JOY },
	{ ":-(", ANIM_EMO_SADNESS },
	{ ":-o", ANIM_EMO_SURPRISE }, { ":-O", ANIM_EMO_SURPRISE },
	{ ";-)", ANIM_EMO_WINK },
	{ ":)", ANIM_EMO_JOY }, { ":D", ANIM_EMO_JOY }, { "=)", ANIM_EMO_JOY },
	{ ":(", ANIM_EMO_SADNESS },
	{ ":o", ANIM_EMO_SURPRISE }, { ":O", ANIM_EMO_SURPRISE },
	{ ";)", ANIM_EMO_WINK }, { ";D", ANIM_EMO_WINK },
};

static int
anim_alnum(int c)
{
	return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
	    (c >= 'A' && c <= 'Z') || c >= 0x80;
}

int
anim_strip_emoticons(const char *text, char *out, size_t outlen,
    struct anim_emoticon *emo, size_t maxemo, size_t *nemo, char *err,
    size_t errlen)
{
	const char	*p = text;
	size_t		 o = 0, i, n;
	int		 cp = 0, hit;

	*nemo = 0;
	if (outlen == 0)
		return err_set(err, errlen, "no room for the text");
	while (*p != '\0') {
		hit = 0;
		for (i = 0; i < sizeof(anim_emoticons) /
		    sizeof(anim_emoticons[0]); i++) {
			n = strlen(anim_emoticons[i].s);
			if (strncmp(p, anim_emoticons[i].s, n) != 0)
				continue;
			/* ":)))": one emoticon; ":Do" is not one. */
			while (p[n] != '\0' && p[n] == p[n - 1] &&
			    !anim_alnum((unsigned char)p[n]))
				n++;
			if (anim_alnum((unsigned char)p[n]))
				continue;
			hit = 1;
			if (*nemo < maxemo) {
				emo[*nemo].type = anim_emoticons[i].type;
				emo[*nemo].pos = cp;
				(*nemo)++;
			}
			p += n;
			/* "a :) b" -> "a b"; none left at either end. */
			if ((o == 0 || out[o - 1] == ' ') && *p == ' ')
				p++;
			if (*p == '\0' && o > 0 && out[o - 1] == ' ') {
				o--;
				cp--;
			}
			break;
		}
		if (hit)
			continue;
		if (o + 1 >= outlen)
			return err_set(err, errlen, "text longer than %zu "
			    "bytes", outlen - 1);
		if (((unsigned char)*p & 0xc0) != 0x80)
			cp++;
		out[o++] = *p++;
	}
	out[o] = '\0';
	return 0;
}

static int
anim_push(struct anim_keys *ks, const struct anim_key *k)
{
	struct anim_key	*p;
	size_t		 cap;

	if (ks->n == ks->cap) {
		cap = ks->cap ? ks->cap * 2 : 64;
		if ((p = realloc(ks->k, cap * sizeof(*p))) == NULL)
			return -1;
		ks->k = p;
		ks->cap = cap;
	}
	ks->k[ks->n++] = *k;
	return 0;
}

/*
 * Adds a key, resolving an overlap with the last one: the higher
 * priority keeps its hold (lips must close for p/b/m whatever the
 * neighbours do), the other is trimmed or dropped.
 */
static int
anim_add_key(struct anim_keys *ks, struct anim_key k)
{
	struct anim_key	*t;

	/* The same shape again ("bumpy", "Bob bought"): hold it through. */
	if (ks->n > 0 && (t = &ks->k[ks->n - 1])->v == k.v &&
	    k.a - t->b < 0.03) {
		t->b = fmax(t->b, k.b);
		t->a = fmin(t->a, k.a);
		t->prio = t->prio > k.prio ? t->prio : k.prio;
		return 0;
	}
	while (ks->n > 0 && (t = &ks->k[ks->n - 1])->b > k.a) {
		if (k.prio >= t->prio) {
			t->b = k.a;
			if (t->b >= t->a)
				break;
			ks->n--;
		} else {
			k.a = t->b;
			if (k.a > k.b)
				return 0;
			break;
		}
	}
	return anim_push(ks, &k);
}

/*
 * Stretches a hold to the nearest frame time (the last frame at most),
 * so a closure shorter than a frame is never missed.
 */
static void
anim_cover_frame(struct anim_key *k, double fps, size_t nframes)
{
	double	tf;

	if (floor(k->b * fps) >= k->a * fps && k->a * fps <= nframes - 1)
		return;		/* a frame time lies inside [a, b] */
	tf = floor((k->a + k->b) / 2 * fps + 0.5);
	if (tf > nframes - 1)
		tf = nframes - 1;
	tf /= fps;
	if (tf < k->a)
		k->a = tf;
	if (tf > k->b)
		k->b = tf;
}

static void
anim_scale_mouth(struct anim_mouth *m, double s)
{
	m->jaw *= s;
	m->stretch *= s;
	m->corner *= s;
	m->push_b *= s;
	m->push_t *= s;
}

static int
anim_keys_build(const struct speech_result *sr, double fps, size_t nframes,
    struct anim_keys *ks)
{
	const struct speech_phoneme	*ph;
	struct viseme_info		 vi;
	struct anim_key			 k;
	double				 s, e, d, part, c, amt;
	size_t				 i;
	int				 j;

	for (i = 0; i < sr->nphonemes; i++) {
		ph = &sr->phonemes[i];
		/* The mouth leads the voice a little. */
		s = fmax(0, (double)ph->start / SPEECH_SAMPLE_RATE - ANIM_LEAD);
		d = (double)ph->len / SPEECH_SAMPLE_RATE;
		e = s + d;
		viseme_lookup(ph->name, &vi);
		memset(&k, 0, sizeof(k));
		k.flags = vi.flags;
		if (vi.flags & VISEME_F_PAUSE) {
			if (d < ANIM_REST_PAUSE)
				continue;
			k.a = s + 0.06;
			k.b = e - 0.06;
			k.v = VISEME_NONE;
			k.prio = ANIM_PRIO_REST;
			if (anim_add_key(ks, k) == -1)
				return -1;
			continue;
		}
		if (vi.n == 0 || d <= 0)
			continue;
		if (vi.flags & (VISEME_F_BILABIAL | VISEME_F_LABIODENTAL)) {
			int bi = (vi.flags & VISEME_F_BILABIAL) != 0;

			k.v = vi.v[0];
			k.m = anim_shapes[k.v];
			k.a = s + (bi ? 0.15 : 0.2) * d;
			k.b = e - (bi ? 0.05 : 0.2) * d;
			k.prio = bi ? ANIM_PRIO_BILABIAL :
			    ANIM_PRIO_LABIODENTAL;
			anim_cover_frame(&k, fps, nframes);
			if (anim_add_key(ks, k) == -1)
				return -1;
			continue;
		}
		/* Vowels open more when stressed, less when short. */
		amt = 1;
		if (vi.flags & VISEME_F_VOWEL) {
			if (ph->stress == SPEECH_STRESS_PRIMARY)
				amt = 1.15;
			else if (ph->stress == SPEECH_STRESS_NONE)
				amt = 0.85;
			amt *= 0.7 + 0.3 * fmin(1, d / 0.09);
		}
		part = d / vi.n;
		for (j = 0; j < vi.n; j++) {
			c = s + part * (j + 0.5);
			k.v = vi.v[j];
			k.m = anim_shapes[k.v];
			anim_scale_mouth(&k.m, amt);
			k.a = c - 0.15 * part;
			k.b = c + 0.15 * part;
			k.prio = ANIM_PRIO_PLAIN;
			if (anim_add_key(ks, k) == -1)
				return -1;
		}
	}
	return 0;
}

/*
 * Lip rounding and spreading spread across consonants (coarticulation):
 * a consonant that leaves the lips free (t, k, s, n ...) takes most of
 * the next vowel's rounding, so "soon" rounds on the s already; p/b/m
 * keep their closure but round with the vowel ("boot"), f/v half. A
 * rounded vowel just before carries over ("bomb", "opal"): rounding
 * outlasts spreading.
 */
static void
anim_anticipate(struct anim_keys *ks)
{
	struct anim_key	*k, *n, *t;
	size_t		 i, j;
	double		 w;

	for (i = 0; i < ks->n; i++) {
		k = &ks->k[i];
		if (k->flags & VISEME_F_VOWEL)
			continue;
		if (k->flags & VISEME_F_LIPFREE)
			w = 0.7;
		else if (k->flags & VISEME_F_BILABIAL)
			w = 0.5;	/* shut lips round less: no pinch */
		else if (k->flags & VISEME_F_LABIODENTAL)
			w = 0.5;
		else
			continue;
		t = NULL;
		for (j = i + 1; j < ks->n; j++) {
			n = &ks->k[j];
			if (n->a - k->b > 0.25 || n->v == VISEME_NONE)
				break;
			if (n->flags & VISEME_F_VOWEL) {
				t = n;
				break;
			}
		}
		/* Rounding lingers: a rounded vowel just before wins too. */
		for (j = i; j-- > 0; ) {
			n = &ks->k[j];
			if (k->a - n->b > (t ? 0.12 : 0.15) ||
			    n->v == VISEME_NONE)
				break;
			if (!(n->flags & VISEME_F_VOWEL))
				continue;
			if (t == NULL || n->m.stretch < t->m.stretch) {
				t = n;
				w *= 0.8;
			}
			break;
		}
		if (t == NULL)
			continue;
		k->m.stretch = (1 - w) * k->m.stretch + w * t->m.stretch;
		k->m.push_t = (1 - w) * k->m.push_t + w * t->m.push_t;
		if (!(k->flags & VISEME_F_LABIODENTAL))
			k->m.push_b = (1 - w) * k->m.push_b + w * t->m.push_b;
	}
}

static double
anim_smooth(double u)
{
	if (u <= 0)
		return 0;
	if (u >= 1)
		return 1;
	return u * u * (3 - 2 * u);
}

static void
anim_mix(struct anim_mouth *o, const struct anim_mouth *x,
    const struct anim_mouth *y, double s)
{
	o->jaw = x->jaw + (y->jaw - x->jaw) * s;
	o->upper = x->upper + (y->upper - x->upper) * s;
	o->lower = x->lower + (y->lower - x->lower) * s;
	o->stretch = x->stretch + (y->stretch - x->stretch) * s;
	o->corner = x->corner + (y->corner - x->corner) * s;
	o->push_b = x->push_b + (y->push_b - x->push_b) * s;
	o->push_t = x->push_t + (y->push_t - x->push_t) * s;
}

static int32_t
anim_round(double v)
{
	return (int32_t)lround(v);
}

/* The mouth at time t; *i is a cursor that only moves forward. */
static void
anim_mouth_at(const struct anim_keys *ks, double t, size_t *i,
    struct fap_frame *f)
{
	const struct anim_key	*x, *y;
	struct anim_mouth	 m;
	double			 start, s, ms;
	int			 k;

	/* At an edge two keys share, the one that won the overlap holds. */
	while (*i + 1 < ks->n && (ks->k[*i + 1].a < t ||
	    (ks->k[*i + 1].a == t && ks->k[*i + 1].prio >= ks->k[*i].prio)))
		(*i)++;
	x = &ks->k[*i];
	if (t <= x->b || *i + 1 == ks->n || t < x->a) {
		/* Held: one viseme. */
		m = x->m;
		f->viseme.select1 = f->viseme.select2 = x->v;
		f->viseme.blend = FAP_BLEND_MAX;
	} else {
		y = &ks->k[*i + 1];
		start = fmax(x->b, y->a - ANIM_TRANS_MAX);
		s = (t - start) / (y->a - start);
		/*
		 * Lips shut fast and open with a burst: into p, b, m the
		 * shape arrives by half-way, where the viseme takes over;
		 * out of it, it holds until then.
		 */
		if (y->prio == ANIM_PRIO_BILABIAL && x->prio !=
		    ANIM_PRIO_BILABIAL)
			ms = anim_smooth(2 * s);
		else if (x->prio == ANIM_PRIO_BILABIAL && y->prio !=
		    ANIM_PRIO_BILABIAL)
			ms = anim_smooth(2 * s - 1);
		else
			ms = anim_smooth(s);
		s = anim_smooth(s);
		anim_mix(&m, &x->m, &y->m, ms);
		f->viseme.select1 = x->v;
		f->viseme.select2 = y->v;
		f->viseme.blend = (int)lround(FAP_BLEND_MAX * (1 - s));
		if (x->v == y->v)
			f->viseme.blend = FAP_BLEND_MAX;
	}
	f->viseme.def = 0;
	f->set[FAP_VISEME] = 1;
	f->value[FAP_OPEN_JAW] = anim_round(m.jaw);
	f->value[FAP_LOWER_T_MIDLIP] = anim_round(m.upper);
	f->value[FAP_RAISE_B_MIDLIP] = anim_round(m.lower);
	f->value[FAP_STRETCH_L_CORNERLIP] = anim_round(m.stretch);
	f->value[FAP_STRETCH_R_CORNERLIP] = anim_round(m.stretch);
	f->value[FAP_LOWER_T_LIP_LM] = anim_round(m.upper);
	f->value[FAP_LOWER_T_LIP_RM] = anim_round(m.upper);
	f->value[FAP_RAISE_B_LIP_LM] = anim_round(m.lower);
	f->value[FAP_RAISE_B_LIP_RM] = anim_round(m.lower);
	f->value[FAP_RAISE_L_CORNERLIP] = anim_round(m.corner);
	f->value[FAP_RAISE_R_CORNERLIP] = anim_round(m.corner);
	f->value[FAP_PUSH_B_LIP] = anim_round(m.push_b);
	f->value[FAP_PUSH_T_LIP] = anim_round(m.push_t);
	/* Outer lip contour (group 8) follows the inner (group 2). */
	for (k = 0; k < 10; k++)
		f->value[FAP_LOWER_T_MIDLIP_O + k] =
		    f->value[FAP_LOWER_T_MIDLIP + k];
	f->set[FAP_OPEN_JAW] = 1;
	for (k = FAP_LOWER_T_MIDLIP; k <= FAP_RAISE_R_CORNERLIP; k++)
		f->set[k] = 1;
	f->set[FAP_PUSH_B_LIP] = f->set[FAP_PUSH_T_LIP] = 1;
	for (k = FAP_LOWER_T_MIDLIP_O; k <= FAP_RAISE_R_CORNERLIP_O; k++)
		f->set[k] = 1;
}

/* A raised-cosine bump: 0 outside [t0, t0 + len], 1 in the middle. */
static double
anim_bump(double t, double t0, double len)
{
	if (t <= t0 || t >= t0 + len)
		return 0;
	return 0.5 - 0.5 * cos(2 * M_PI * (t - t0) / len);
}

/* A blink closes fast, stays shut 40 ms, opens slower: 160 ms in all. */
static double
anim_blink_shape(double t, double tc)
{
	if (t < tc - 0.07 || t > tc + 0.09)
		return 0;
	if (t < tc - 0.02)
		return (t - (tc - 0.07)) / 0.05;
	if (t <= tc + 0.02)
		return 1;
	return 1 - (t - (tc + 0.02)) / 0.07;
}

struct anim_events {
	double	*blink;		/* centre times */
	size_t	 nblink;
	double	*stress;	/* starts of primary-stressed vowels */
	size_t	 nstress;
};

static int
anim_events_build(const struct speech_result *sr, const struct anim_opts *o,
    double dur, struct anim_rng *rng, struct anim_events *ev)
{
	const struct speech_phoneme	*ph;
	double				 t, last = -10;
	size_t				 i, cap;

	cap = (size_t)(dur / 2) + 2;
	if ((ev->blink = calloc(cap, sizeof(double))) == NULL)
		return -1;
	/* Natural blinking: every 2 to 6 s, the first within 2 s. */
	for (t = 0.4 + 1.6 * anim_rand(rng); t < dur - 0.1 &&
	    ev->nblink < cap; t += 2 + 4 * anim_rand(rng))
		/* Centred on a frame: at 10 fps a blink still shows shut. */
		ev->blink[ev->nblink++] = floor(t * o->fps + 0.5) / o->fps;
	if ((ev->stress = calloc(sr->nphonemes + 1, sizeof(double))) == NULL)
		return -1;
	/* Stressed syllables at most one a second: emphasis, not a tic. */
	for (i = 0; i < sr->nphonemes; i++) {
		ph = &sr->phonemes[i];
		t = (double)ph->start / SPEECH_SAMPLE_RATE;
		if (ph->stress != SPEECH_STRESS_PRIMARY || t - last < 1.0 ||
		    ph->len < SPEECH_SAMPLE_RATE / 20)
			continue;
		ev->stress[ev->nstress++] = t;
		last = t;
	}
	return 0;
}

/* Expression timing from the emoticons' places in the words. */
struct anim_expr {
	double	start;		/* fades in from here */
	double	anchor;		/* where it stood: wink time */
	int	select;		/* FAP_EXPR_* */
	int	intensity;	/* 0..63 */
	int	wink;
};

static void
anim_expr_build(const struct speech_result *sr,
    const struct anim_emoticon *emo, size_t nemo, double dur,
    struct anim_expr *ex)
{
	const struct speech_word	*w;
	size_t				 i, j;
	int				 prev = -1, found;

	for (i = 0; i < nemo; i++) {
		memset(&ex[i], 0, sizeof(ex[i]));
		found = i == 0;
		for (j = 0; j < sr->nwords; j++) {
			w = &sr->words[j];
			if (w->text_pos < emo[i].pos)
				ex[i].anchor = (double)(w->start + w->len) /
				    SPEECH_SAMPLE_RATE;
		}
		/* No words since the previous one: start where it stood. */
		ex[i].start = i > 0 ? ex[i].anchor : 0;
		for (j = 0; j < sr->nwords; j++) {
			w = &sr->words[j];
			/* The segment: words after the previous emoticon. */
			if (w->text_pos >= prev && w->text_pos < emo[i].pos &&
			    !found) {
				ex[i].start = (double)w->start /
				    SPEECH_SAMPLE_RATE;
				found = 1;
			}
		}
		if (i > 0 && ex[i].start < ex[i - 1].start)
			ex[i].start = ex[i - 1].start;
		if (ex[i].start > dur)
			ex[i].start = dur;
		prev = emo[i].pos;
		ex[i].wink = emo[i].type == ANIM_EMO_WINK;
		/* A wink at the very end still needs frames to show in. */
		if (ex[i].anchor > dur - 0.3)
			ex[i].anchor = fmax(0.2, dur - 0.3);
		switch (emo[i].type) {
		case ANIM_EMO_JOY:
			ex[i].select = FAP_EXPR_JOY;
			ex[i].intensity = 50;
			break;
		case ANIM_EMO_SADNESS:
			ex[i].select = FAP_EXPR_SADNESS;
			ex[i].intensity = 45;
			break;
		case ANIM_EMO_SURPRISE:
			ex[i].select = FAP_EXPR_SURPRISE;
			ex[i].intensity = 50;
			break;
		default:
			ex[i].select = FAP_EXPR_JOY;
			ex[i].intensity = 25;
			break;
		}
	}
}

static void
anim_expr_at(const struct anim_expr *ex, size_t n, double t,
    struct fap_frame *f)
{
	struct fap_expression	*e = &f->expression;
	size_t			 i, cur = 0;
	double			 u;

	memset(e, 0, sizeof(*e));
	f->set[FAP_EXPRESSION] = 1;
	for (i = 0; i < n; i++)
		if (ex[i].start <= t)
			cur = i;
	u = anim_smooth((t - ex[cur].start) / ANIM_XFADE);
	e->select1 = ex[cur].select;
	e->intensity1 = (int)lround(ex[cur].intensity * u);
	if (cur > 0 && u < 1) {
		e->select2 = ex[cur - 1].select;
		e->intensity2 = (int)lround(ex[cur - 1].intensity * (1 - u));
	}
}

static void
anim_head_at(const struct anim_opts *o, const struct anim_events *ev,
    const double *ph, double t, struct fap_frame *f)
{
	double	env, pitch, yaw, roll;
	size_t	i;

	env = anim_smooth(t / 0.6);
	pitch = 0.6 * sin(2 * M_PI * t / 3.7 + ph[0]);
	yaw = 1.4 * sin(2 * M_PI * t / 5.3 + ph[1]) +
	    0.5 * sin(2 * M_PI * t / 2.3 + ph[2]);
	roll = 0.7 * sin(2 * M_PI * t / 6.1 + ph[3]);
	/* A nod (pitch down) on emphasised syllables. */
	for (i = 0; i < ev->nstress; i++)
		pitch += 1.2 * anim_bump(t, ev->stress[i] - 0.1, 0.45);
	pitch = fmax(-ANIM_HEAD_MAX, fmin(ANIM_HEAD_MAX, env * pitch));
	yaw = fmax(-ANIM_HEAD_MAX, fmin(ANIM_HEAD_MAX, env * yaw));
	roll = fmax(-ANIM_HEAD_MAX, fmin(ANIM_HEAD_MAX, env * roll));
	if (!o->head)
		pitch = yaw = roll = 0;
	f->value[FAP_HEAD_PITCH] = anim_round(pitch * ANIM_AU_PER_DEG);
	f->value[FAP_HEAD_YAW] = anim_round(yaw * ANIM_AU_PER_DEG);
	f->value[FAP_HEAD_ROLL] = anim_round(roll * ANIM_AU_PER_DEG);
	f->set[FAP_HEAD_PITCH] = f->set[FAP_HEAD_YAW] =
	    f->set[FAP_HEAD_ROLL] = 1;
}

static void
anim_eyes_at(const struct anim_opts *o, const struct anim_events *ev,
    const struct anim_expr *ex, size_t nex, double t, struct fap_frame *f)
{
	double	bl = 0, wink = 0, brow = 0;
	size_t	i;
	int	k;

	for (i = 0; o->blinks && i < ev->nblink; i++)
		bl = fmax(bl, anim_blink_shape(t, ev->blink[i]));
	for (i = 0; i < nex; i++)
		if (ex[i].wink)
			wink = fmax(wink, anim_bump(t, ex[i].anchor - 0.2,
			    0.45));
	for (i = 0; o->brows && i < ev->nstress; i++)
		brow = fmax(brow, anim_bump(t, ev->stress[i] - 0.15, 0.7));
	/*
	 * The neutral eyelids touch the iris (Annex C): shut, the top lid
	 * travels most of an iris diameter (IRISD = 1024) and the bottom
	 * lid the rest. The wink is the left eye.
	 */
	f->value[FAP_CLOSE_T_L_EYELID] = anim_round(900 * fmax(bl, wink));
	f->value[FAP_CLOSE_T_R_EYELID] = anim_round(900 * bl);
	f->value[FAP_CLOSE_B_L_EYELID] = anim_round(124 * fmax(bl, wink));
	f->value[FAP_CLOSE_B_R_EYELID] = anim_round(124 * bl);
	for (k = FAP_CLOSE_T_L_EYELID; k <= FAP_CLOSE_B_R_EYELID; k++)
		f->set[k] = 1;
	for (k = FAP_RAISE_L_I_EYEBROW; k <= FAP_RAISE_R_O_EYEBROW; k++) {
		f->value[k] = anim_round(brow * (k >= FAP_RAISE_L_O_EYEBROW ?
		    70 : 110));
		f->set[k] = 1;
	}
}

/*
 * The speech's loudness per frame (RMS over ANIM_ENV_WIN about the
 * frame's middle) over its 90th percentile among the voiced frames,
 * 0..1.3: how wide the voice opens the jaw. NULL when silent or out of
 * memory (the jaw then follows the visemes alone).
 */
static double *
anim_envelope(const struct speech_result *sr, size_t n, int fps)
{
	double	*e, *s, sum, ref;
	size_t	 i, k, a, b, nv = 0;

	if (sr->pcm == NULL || sr->nsamples == 0 ||
	    (e = calloc(n, sizeof(*e))) == NULL)
		return NULL;
	if ((s = calloc(n, sizeof(*s))) == NULL) {
		free(e);
		return NULL;
	}
	for (i = 0; i < n; i++) {
		double	c = ((double)i + 0.5) / fps;

		a = (size_t)fmax(0, (c - ANIM_ENV_WIN / 2) * SPEECH_SAMPLE_RATE);
		b = (size_t)fmax(0, (c + ANIM_ENV_WIN / 2) * SPEECH_SAMPLE_RATE);
		if (b > sr->nsamples)
			b = sr->nsamples;
		sum = 0;
		for (k = a; k < b; k++)
			sum += (double)sr->pcm[k] * sr->pcm[k];
		e[i] = b > a ? sqrt(sum / (double)(b - a)) : 0;
		if (e[i] > 200)
			s[nv++] = e[i];
	}
	ref = 0;
	if (nv > 0) {
		/* The 90th percentile by selection: sort is enough here. */
		for (i = 1; i < nv; i++)
			for (k = i; k > 0 && s[k - 1] > s[k]; k--) {
				double t = s[k];

				s[k] = s[k - 1];
				s[k - 1] = t;
			}
		ref = s[(nv - 1) * 9 / 10];
	}
	free(s);
	if (ref <= 0) {
		free(e);
		return NULL;
	}
	for (i = 0; i < n; i++)
		e[i] = fmin(1.3, e[i] / ref);
	return e;
}

int
anim_build(const struct speech_result *sr, const struct anim_emoticon *emo,
    size_t nemo, const struct anim_opts *o, struct fap_stream *fs,
    char *err, size_t errlen)
{
	struct anim_keys	 ks;
	struct anim_key		 rest;
	struct anim_events	 ev;
	struct anim_expr	*ex = NULL;
	struct anim_rng		 rng;
	double			*env = NULL;
	struct anim_opts	 def;
	struct fap_frame	*f;
	double			 dur, t, hph[4];
	size_t			 i, n, cur = 0;
	int			 rv = -1;

	memset(fs, 0, sizeof(*fs));
	memset(&ks, 0, sizeof(ks));
	memset(&ev, 0, sizeof(ev));
	if (o == NULL) {
		anim_opts_init(&def);
		o = &def;
	}
	if (o->fps < ANIM_FPS_MIN || o->fps > ANIM_FPS_MAX)
		return err_set(err, errlen, "frame rate %d out of range "
		    "%d..%d", o->fps, ANIM_FPS_MIN, ANIM_FPS_MAX);
	if (nemo > ANIM_EMOTICONS_MAX)
		nemo = ANIM_EMOTICONS_MAX;
	dur = speech_duration(sr);
	n = (size_t)ceil(dur * o->fps - 1e-9);
	if (n < 1)
		n = 1;
	if (fap_stream_init(fs, o->name, o->fps, n, err, errlen) == -1)
		return -1;
	rng.s = o->seed ? o->seed : 1;
	for (i = 0; i < 4; i++)
		hph[i] = 2 * M_PI * anim_rand(&rng);

	/* The mouth starts and ends at rest. */
	memset(&rest, 0, sizeof(rest));
	rest.v = VISEME_NONE;
	rest.prio = ANIM_PRIO_REST;
	if (anim_add_key(&ks, rest) == -1 ||
	    anim_keys_build(sr, o->fps, n, &ks) == -1)
		goto nomem;
	rest.a = rest.b = fmax(dur, ks.k[ks.n - 1].b);
	if (anim_add_key(&ks, rest) == -1)
		goto nomem;
	anim_anticipate(&ks);
	if (anim_events_build(sr, o, dur, &rng, &ev) == -1)
		goto nomem;
	if (nemo > 0) {
		if ((ex = calloc(nemo, sizeof(*ex))) == NULL)
			goto nomem;
		anim_expr_build(sr, emo, nemo, dur, ex);
	}
	env = anim_envelope(sr, n, o->fps);
	for (i = 0; i < n; i++) {
		f = &fs->frames[i];
		t = (double)i / o->fps;
		anim_mouth_at(&ks, t, &cur, f);
		/* Louder opens wider: the jaw follows the voice too. */
		if (env != NULL && f->value[FAP_OPEN_JAW] > 0)
			f->value[FAP_OPEN_JAW] = anim_round(
			    f->value[FAP_OPEN_JAW] * (ANIM_ENV_MIN +
			    (1 - ANIM_ENV_MIN) * env[i]));
		if (nemo > 0)
			anim_expr_at(ex, nemo, t, f);
		anim_eyes_at(o, &ev, ex, nemo, t, f);
		anim_head_at(o, &ev, hph, t, f);
		if (fap_frame_check(f, err, errlen) == -1)
			goto out;
	}
	rv = 0;
	goto out;
nomem:
	err_set(err, errlen, "out of memory");
out:
	free(env);
	free(ks.k);
	free(ev.blink);
	free(ev.stress);
	free(ex);
	if (rv == -1)
		fap_stream_free(fs);
	return rv;
}

int
anim_frame_viseme(const struct fap_frame *f)
{
	if (!f->set[FAP_VISEME])
		return VISEME_NONE;
	return f->viseme.blend * 2 >= FAP_BLEND_MAX + 1 ? f->viseme.select1 :
	    f->viseme.select2;
}

int
anim_lip_gap(const struct fap_frame *f)
{
	int	gap = 0;

	if (f->set[FAP_OPEN_JAW])
		gap += f->value[FAP_OPEN_JAW];
	if (f->set[FAP_LOWER_T_MIDLIP])
		gap -= f->value[FAP_LOWER_T_MIDLIP];
	if (f->set[FAP_RAISE_B_MIDLIP])
		gap -= f->value[FAP_RAISE_B_MIDLIP];
	return gap;
}

int
anim_lips_rounded(const struct fap_frame *f)
{
	return f->set[FAP_STRETCH_L_CORNERLIP] && f->set[FAP_PUSH_T_LIP] &&
	    f->value[FAP_STRETCH_L_CORNERLIP] <= -60 &&
	    f->value[FAP_PUSH_T_LIP] >= 50;
}
