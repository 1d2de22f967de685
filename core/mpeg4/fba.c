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
 * The .fba stream (core/mpeg4/fba.h, livemail-fba(5)). One syntax
 * serves both ways: each fba_sym_*() codes a value when encoding and
 * returns the decoded one when decoding, so writer and reader cannot
 * drift apart. The FAPs fall into tracks (the mouth with FAP 1 and 2,
 * the eyes, the brows, the head, the rest), each with key frames of its
 * own; between keys a track is rebuilt by interpolation.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "fba.h"
#include "wbuf.h"

#define FBA_PROB_BITS	12		/* LZMA's range coder, counts */
#define FBA_PROB_INIT	0		/* no zeros, no ones yet */
#ifndef FBA_COUNT_MAX
#define FBA_COUNT_MAX	60
#endif
#define FBA_TOP		(1u << 24)
#define FBA_EXP_MAX	20		/* magnitudes below 2^21 */
#ifndef FBA_MOUTH_TRACK
#define FBA_MOUTH_TRACK	1
#endif
#define FBA_TRACKS	6	/* FAP 1-2, mouth, eyes, brows, head, rest */
#define FBA_SLOW_TRACK	2	/* the eyes and after */
#define FBA_BLEND_STEP	9	/* viseme_blend in 8 steps, 0..63 */
#define FBA_VOWEL	10	/* visemes 10..14 are vowels (Table C-3) */
#define FBA_DEFAULT_NAME "livemail"	/* a name of length 0 */
/* magic, version, name length, fps, frames, intra, gap, the check sum
 * (a payload may be empty: all its bytes zeros, left off) */
#define FBA_MIN_BYTES	(4 + 1 + 1 + 3 + 3 + 1 + 1 + 4)
#define FBA_PAD		4	/* zero bytes the decoder may read past */
/* The jaw's tolerance, eighths of a step: it moves the most pixels. */
#define FBA_JAW_TOL	3
/* Most error of a rebuilt viseme (63ths of a mouth) or intensity. */
#define FBA_BLEND_TOL	12
#define FBA_SNAP	18	/* 63ths: a viseme this near whole is whole */

struct fba_rc {
	int		 dec;
	/* encoder */
	struct wbuf	*out;
	uint64_t	 low;
	uint64_t	 cache_size;
	uint8_t		 cache;
	/* decoder */
	const uint8_t	*in;
	size_t		 len, pos;
	uint32_t	 code;
	int		 bad;		/* 1 past the payload, 2 corrupt */
	uint32_t	 range;
};

/* An adaptive signed integer: zero, sign, exponent unary, mantissa. */
struct fba_imodel {
	uint16_t	zero, sign;
	uint16_t	exp[FBA_EXP_MAX];
	uint16_t	mant[FBA_EXP_MAX + 1];
};

struct fba_models {
	uint16_t		map, tdef;
	uint16_t		copy[4], copyp, mprev, mdef;
	struct fba_imodel	copyk, mult, bstep;
	uint16_t		mask_same;
	uint16_t		mask[FAP_COUNT + 1][2];
	uint16_t		smooth[FBA_TRACKS][2], dlim[FBA_TRACKS];
	struct fba_imodel	dist[FBA_TRACKS];
	struct fba_imodel	abs[FAP_COUNT + 1], dif[FAP_COUNT + 1][3];
	struct fba_imodel	vpred[FAP_COUNT + 1][3];
	uint16_t		vis_same[2], vis_s1p2, vis_s1p1, vis_s1[2][16];
	uint16_t		vis_s2eq, vis_s2p, vis_s2[2][16];
	uint16_t		vis_bp, vis_blend[64], vis_def;
	uint16_t		exp_same, exp_fsame[6];
	uint16_t		exp_sel[2][8], exp_int[2][64], exp_bit[2];
};

/* What both sides know while coding a stream. */
struct fba_codec {
	struct fba_rc		 rc;
	struct fba_models	 m;
	size_t			 nframes;
	int			 intra, gap;
	uint8_t			 map[FAP_COUNT + 1];	/* FAP occurs */
	uint8_t			 copy[FAP_COUNT + 1];	/* of FAP k, or 0 */
	uint8_t			 mult[FAP_COUNT + 1];	/* step multiplier */
	uint8_t			 live[FBA_TRACKS];	/* a FAP to code */
	int32_t			 step[FAP_COUNT + 1];
	int			 bstep;			/* viseme_blend */
	uint8_t			 pset[FAP_COUNT + 1];	/* previous frame */
	/* per FAP: its value at its track's last key, if set there */
	int32_t			 pq[FAP_COUNT + 1];
	uint8_t			 pknown[FAP_COUNT + 1];
	/* per track: the last key, the next, the last mode */
	size_t			 lastkey[FBA_TRACKS], next[FBA_TRACKS];
	int			 psmooth[FBA_TRACKS];
	/* the previous key's FAP 1 and 2 */
	struct fap_viseme	 pv;
	struct fap_expression	 pe;
	int			 pvchanged;
	/* the mouth of each viseme where last held, quantised */
	int32_t			 vtab[FAP_VISEMES][FAP_COUNT + 1];
	uint8_t			 vknown[FAP_VISEMES][FAP_COUNT + 1];
	/* per frame and track: 0 no key, 1 key after a linear run, 2 smooth */
	uint8_t			*key;
	/* the encoder's: per track its FAPs 3..68 coded, not copies */
	uint8_t			 tfap[FBA_TRACKS][FAP_COUNT];
	int			 ntfap[FBA_TRACKS];
};

static const uint32_t *
fba_crc_table(void)
{
	static uint32_t	t[256];
	static int	done;
	uint32_t	c;
	int		i, k;

	if (!done) {
		for (i = 0; i < 256; i++) {
			c = (uint32_t)i;
			for (k = 0; k < 8; k++)
				c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
			t[i] = c;
		}
		done = 1;
	}
	return t;
}

uint32_t
fba_crc32(const void *buf, size_t len)
{
	const uint32_t	*t = fba_crc_table();
	const uint8_t	*p = buf;
	uint32_t	 c = 0xffffffffu;

	while (len-- > 0)
		c = t[(c ^ *p++) & 0xff] ^ (c >> 8);
	return c ^ 0xffffffffu;
}

int
fba_sniff(const void *buf, size_t len)
{
	return len >= 4 && memcmp(buf, FBA_MAGIC, 4) == 0;
}

/* The range coder (LZMA's): low carries into the bytes already out. */
static void
fba_rc_shift(struct fba_rc *rc)
{
	uint8_t	carry;

	if ((uint32_t)rc->low < 0xff000000u || (rc->low >> 32) != 0) {
		carry = (uint8_t)(rc->low >> 32);
		do {
			wbuf_addc(rc->out, (uint8_t)(rc->cache + carry));
			rc->cache = 0xff;
		} while (--rc->cache_size != 0);
		rc->cache = (uint8_t)(rc->low >> 24);
	}
	rc->cache_size++;
	rc->low = (rc->low & 0x00ffffffu) << 8;
}

static uint8_t
fba_rc_byte(struct fba_rc *rc)
{
	if (rc->pos >= rc->len) {
		if (++rc->pos > rc->len + FBA_PAD)
			rc->bad = 1;
		return 0;
	}
	return rc->in[rc->pos++];
}

/*
 * A context is two counts (zeros in the high byte, ones in the low):
 * the probability of a zero is (2 n0 + 1) / (2 (n0 + n1) + 2) in
 * 12 bits, the counts halved when their sum passes FBA_COUNT_MAX, so a
 * context learns from its first few bits (a stream is short).
 */
static uint32_t
fba_p0(uint16_t s)
{
	uint32_t	n0 = s >> 8, n1 = s & 0xff;

	return ((2 * n0 + 1) << FBA_PROB_BITS) / (2 * (n0 + n1) + 2);
}

static int
fba_bit(struct fba_rc *rc, uint16_t *p, int bit)
{
	uint32_t	bound = (rc->range >> FBA_PROB_BITS) * fba_p0(*p);
	uint32_t	n0 = *p >> 8, n1 = *p & 0xff;

	if (rc->dec)
		bit = rc->code >= bound;
	if (!bit) {
		rc->range = bound;
		n0++;
	} else {
		if (rc->dec)
			rc->code -= bound;
		else
			rc->low += bound;
		rc->range -= bound;
		n1++;
	}
	if (n0 + n1 > FBA_COUNT_MAX) {
		n0 = (n0 + 1) / 2;
		n1 = (n1 + 1) / 2;
	}
	*p = (uint16_t)(n0 << 8 | n1);
	while (rc->range < FBA_TOP) {
		rc->range <<= 8;
		if (rc->dec)
			rc->code = (rc->code << 8) | fba_rc_byte(rc);
		else
			fba_rc_shift(rc);
	}
	return bit;
}

/* An nbits symbol down a binary tree of 2^nbits - 1 probabilities. */
static int
fba_tree(struct fba_rc *rc, uint16_t *p, int nbits, int v)
{
	int	m = 1, i, b;

	for (i = nbits - 1; i >= 0; i--) {
		b = fba_bit(rc, &p[m], (v >> i) & 1);
		m = (m << 1) | b;
	}
	return m - (1 << nbits);
}

static int32_t
fba_int_(struct fba_rc *rc, struct fba_imodel *m, int32_t v, int sign)
{
	uint32_t	mag = v < 0 ? (uint32_t)-(int64_t)v : (uint32_t)v, r;
	int		e = 0, t, neg = 0;

	if (!fba_bit(rc, &m->zero, v != 0))
		return 0;
	if (sign)
		neg = fba_bit(rc, &m->sign, v < 0);
	if (!rc->dec)
		while ((mag >> (e + 1)) != 0)
			e++;
	for (t = 0; t < FBA_EXP_MAX; t++)
		if (!fba_bit(rc, &m->exp[t], t < e))
			break;
	e = t;
	r = 1;
	for (t = e - 1; t >= 0; t--)
		r = (r << 1) | (uint32_t)fba_bit(rc, &m->mant[e],
		    (int)((mag >> t) & 1));
	return neg ? -(int32_t)r : (int32_t)r;
}

static int32_t
fba_int(struct fba_rc *rc, struct fba_imodel *m, int32_t v)
{
	return fba_int_(rc, m, v, 1);
}

/* An integer >= 0: no sign. */
static int32_t
fba_uint(struct fba_rc *rc, struct fba_imodel *m, int32_t v)
{
	return fba_int_(rc, m, v, 0);
}

static void
fba_models_init(struct fba_models *m)
{
	uint16_t	*p = (uint16_t *)m;
	size_t		 i;

	for (i = 0; i < sizeof(*m) / sizeof(*p); i++)
		p[i] = FBA_PROB_INIT;
}

/* The track of FAP j: 0 FAP 1 and 2, 1 the mouth (groups 2, 6, 8),
 * 2 eyes, 3 brows, 4 head, 5 the rest (cheeks, nose, ears). */
static int
fba_track(int j)
{
	switch (fap_def(j)->group) {
	case 1:
		return 0;
	case 2:
	case 6:
	case 8:
		return FBA_MOUTH_TRACK;
	case 3:
		return 2;
	case 4:
		return 3;
	case 7:
		return 4;
	default:
		return 5;
	}
}

/* The farthest next key after a key at frame i: within the gap, at
 * the next I-frame at the latest, at the last frame at the latest. */
static size_t
fba_key_limit(const struct fba_codec *c, size_t i)
{
	size_t	lim = (i / (size_t)c->intra + 1) * (size_t)c->intra;

	if (lim > c->nframes - 1)
		lim = c->nframes - 1;
	if (lim > i + (size_t)c->gap)
		lim = i + (size_t)c->gap;
	return lim;
}

/* Round half away from zero of num / den, den > 0. */
static int64_t
fba_div_round(int64_t num, int64_t den)
{
	return num >= 0 ? (2 * num + den) / (2 * den) :
	    -((-2 * num + den) / (2 * den));
}

/*
 * A value at frame i between coded a and b: linear, or smooth (the
 * cubic u^2 (3 - 2u) of u = (i - a) / (b - a), flat at both ends).
 */
static int32_t
fba_interp(int32_t va, int32_t vb, size_t a, size_t b, size_t i, int smooth)
{
	int64_t	k = (int64_t)(i - a), n = (int64_t)(b - a);

	if (!smooth)
		return (int32_t)(va + fba_div_round((int64_t)(vb - va) * k, n));
	return (int32_t)(va + fba_div_round((int64_t)(vb - va) * k * k *
	    (3 * n - 2 * k), n * n * n));
}

static int32_t
fba_quant(int32_t v, int32_t step, int32_t max)
{
	int64_t	q = fba_div_round(v, step);

	while (q * step > max)
		q--;
	while (q * step < -max)
		q++;
	return (int32_t)q;
}

/*
 * A new viseme, neither a nor b (the previous key's), coded as its
 * rank among the others, and back.
 */
static int
fba_exclude(int v, int a, int b)
{
	return v - (a < v) - (b != a && b < v);
}

static int
fba_unexclude(int r, int a, int b)
{
	int	lo = a < b ? a : b, hi = a < b ? b : a;

	if (r >= lo)
		r++;
	if (hi != lo && r >= hi)
		r++;
	return r;
}

/* FAP 1 of a frame: each field the previous one or coded afresh. */
static void
fba_sym_viseme(struct fba_codec *c, struct fap_viseme *v)
{
	struct fba_models	*m = &c->m;
	struct fba_rc		*rc = &c->rc;
	struct fap_viseme	*p = &c->pv;
	int			 same, bq, vc = p->select2 >= FBA_VOWEL;

	/* Both sides see the blend as the step leaves it. */
	if (!rc->dec)
		v->blend = (int)fmin(FAP_BLEND_MAX, (double)c->bstep *
		    lround((double)v->blend / c->bstep));

	same = fba_bit(rc, &m->vis_same[c->pvchanged], !rc->dec &&
	    memcmp(v, p, sizeof(*v)) == 0);
	if (same) {
		*v = *p;
		c->pvchanged = 0;
		return;
	}
	c->pvchanged = 1;
	if (fba_bit(rc, &m->vis_s1p2, v->select1 == p->select2))
		v->select1 = p->select2;
	else if (p->select1 != p->select2 && fba_bit(rc, &m->vis_s1p1,
	    v->select1 == p->select1))
		v->select1 = p->select1;
	else
		v->select1 = fba_unexclude(fba_tree(rc, m->vis_s1[vc], 4,
		    fba_exclude(v->select1, p->select1, p->select2)),
		    p->select1, p->select2);
	if (v->select1 >= FAP_VISEMES) {
		rc->bad = 2;
		v->select1 = 0;
	}
	if (fba_bit(rc, &m->vis_s2eq, v->select2 == v->select1))
		v->select2 = v->select1;
	else if (fba_bit(rc, &m->vis_s2p, v->select2 == p->select2))
		v->select2 = p->select2;
	else
		v->select2 = fba_tree(rc, m->vis_s2[vc], 4, v->select2);
	if (v->select2 >= FAP_VISEMES) {
		rc->bad = 2;
		v->select2 = 0;
	}
	if (fba_bit(rc, &m->vis_bp, v->blend == p->blend))
		v->blend = p->blend;
	else
	{
		bq = fba_tree(rc, m->vis_blend, 6, v->blend / c->bstep +
		    (v->blend == FAP_BLEND_MAX && FAP_BLEND_MAX % c->bstep));
		if ((bq - 1) * c->bstep >= FAP_BLEND_MAX) {
			rc->bad = 2;
			bq = 0;
		}
		v->blend = bq * c->bstep > FAP_BLEND_MAX ? FAP_BLEND_MAX :
		    bq * c->bstep;
	}
	v->def = fba_bit(rc, &m->vis_def, v->def);
	*p = *v;
}

/* FAP 2 of a frame: the six fields, each the previous one or afresh. */
static void
fba_sym_expression(struct fba_codec *c, struct fap_expression *e)
{
	struct fba_models	*m = &c->m;
	struct fba_rc		*rc = &c->rc;
	struct fap_expression	*p = &c->pe;
	int			*f[6], *pf[6], k;

	if (fba_bit(rc, &m->exp_same, !rc->dec &&
	    memcmp(e, p, sizeof(*e)) == 0)) {
		*e = *p;
		return;
	}
	f[0] = &e->select1, f[1] = &e->intensity1, f[2] = &e->select2;
	f[3] = &e->intensity2, f[4] = &e->init_face, f[5] = &e->def;
	pf[0] = &p->select1, pf[1] = &p->intensity1, pf[2] = &p->select2;
	pf[3] = &p->intensity2, pf[4] = &p->init_face, pf[5] = &p->def;
	for (k = 0; k < 6; k++) {
		if (fba_bit(rc, &m->exp_fsame[k], *f[k] == *pf[k])) {
			*f[k] = *pf[k];
			continue;
		}
		if (k == 0 || k == 2) {
			*f[k] = fba_tree(rc, m->exp_sel[k / 2], 3, *f[k]);
			if (*f[k] >= FAP_EXPRESSIONS) {
				rc->bad = 2;
				*f[k] = 0;
			}
		}
		else if (k == 1 || k == 3)
			*f[k] = fba_tree(rc, m->exp_int[k / 2], 6, *f[k]);
		else
			*f[k] = fba_bit(rc, &m->exp_bit[k - 4], *f[k]);
	}
	*p = *e;
}

/* Does the viseme table predict FAP j: the jaw, lips, tongue (2, 6, 8)? */
static int
fba_mouth(int j)
{
	int	g = fap_def(j)->group;

	return g == 2 || g == 6 || g == 8;
}

/*
 * The prediction of mouth FAP j from the viseme table: the two
 * visemes' mouths mixed by the blend, when both are known; else -1.
 */
static int
fba_vpredict(const struct fba_codec *c, const struct fap_frame *f, int j,
    int32_t *pred)
{
	const struct fap_viseme	*v = &f->viseme;
	int64_t			 b = v->blend;

	if (!f->set[FAP_VISEME] || !fba_mouth(j) ||
	    !c->vknown[v->select1][j] || !c->vknown[v->select2][j])
		return -1;
	*pred = (int32_t)(((int64_t)c->vtab[v->select1][j] * b +
	    (int64_t)c->vtab[v->select2][j] * (FAP_BLEND_MAX - b) +
	    FAP_BLEND_MAX / 2) / FAP_BLEND_MAX);
	return 0;
}

/* A frame that shows one viseme whole teaches the table its mouth. */
static void
fba_vlearn(struct fba_codec *c, const struct fap_frame *f, const int32_t *q)
{
	const struct fap_viseme	*v = &f->viseme;
	int			 j, k;

	if (!f->set[FAP_VISEME])
		return;
	if (v->select1 == v->select2 || v->blend == FAP_BLEND_MAX)
		k = v->select1;
	else if (v->blend == 0)
		k = v->select2;
	else
		return;
	for (j = 3; j <= FAP_COUNT; j++)
		if (f->set[j] && !c->copy[j] && fba_mouth(j)) {
			c->vtab[k][j] = q[j];
			c->vknown[k][j] = 1;
		}
}

/*
 * The default step multiplier of FAP j (livemail-fba(5)), chosen with
 * bench/bench_fba against the 3D render at 176x144: coarse for the
 * lips and brows, whose FAPU are small on a phone's screen, coarsest
 * for the eyelids, a few pixels there; the lower lip's middle, the
 * left corner, the chin and the right brow's middle coarser still,
 * where the render does not tell.
 */
static int
fba_default_quant(int j)
{
	const struct fap_def	*d = fap_def(j);

	switch (j) {
	case 5:
	case 17:
		return 96;
	case 6:
		return 80;
	case 35:
		return 72;
	}
	switch (d->group) {
	case 2:		/* jaw, inner lips */
	case 8:		/* outer lips */
		return 64;
	case 3:		/* eyelids; eyeballs in 128 AU */
		return d->unit == FAP_UNIT_AU ? 4 : FBA_MAX_QUANT;
	case 4:		/* eyebrows */
		return 48;
	case 7:		/* head: 6 x 170 AU, 0.6 degree */
		return 6;
	default:
		return 8;
	}
}

/*
 * The FAP that FAP j most likely copies (0: none): the other side's
 * twin, a lip's middle, the inner lip of an outer one, the inner brow
 * of the left middle one; livemail-fba(5).
 */
static int
fba_partner(int j)
{
	if (j >= 51 && j <= 60)
		return j - 47;
	switch (j) {
	case 8:
	case 9:
		return 4;
	case 33:	/* the brow's middle follows its inner end */
		return 31;
	case 10:
	case 11:
		return 5;
	case 7: case 13: case 20: case 22: case 24: case 26: case 28:
	case 30: case 32: case 34: case 36: case 38: case 40: case 42:
	case 62: case 66: case 68:
		return j - 1;
	default:
		return 0;
	}
}

/*
 * The FAPs livemail say sets (FAP 1, the jaw and lips inner and outer,
 * the eyelids, the brows, the head): the map is coded against them.
 */
static int
fba_speech_fap(int j)
{
	return j == FAP_VISEME || (j >= 3 && j <= 13) || j == 16 ||
	    j == 17 || (j >= 19 && j <= 22) || (j >= 31 && j <= 36) ||
	    (j >= 48 && j <= 60);
}

/* The map: for each FAP 1..68, whether it differs from the speech's. */
static void
fba_sym_map(struct fba_codec *c)
{
	int	j, s;

	for (j = 1; j <= FAP_COUNT; j++) {
		s = fba_speech_fap(j);
		c->map[j] = (uint8_t)(s ^ fba_bit(&c->rc, &c->m.map,
		    c->map[j] != s));
	}
}

/*
 * The default table of the map: FAP 1's blend in steps of
 * FBA_BLEND_STEP; each FAP a copy of its partner (or what the partner
 * copies) where that is in the map, else its default step.
 */
static void
fba_default_table_of(const uint8_t *map, uint8_t *copy, uint8_t *mult,
    int *bstep)
{
	int	j, p;

	*bstep = map[FAP_VISEME] ? FBA_BLEND_STEP : 0;
	for (j = 3; j <= FAP_COUNT; j++) {
		copy[j] = mult[j] = 0;
		if (!map[j])
			continue;
		if ((p = fba_partner(j)) != 0 && copy[p])
			p = copy[p];
		if (p != 0 && map[p])
			copy[j] = (uint8_t)p;
		else
			mult[j] = (uint8_t)fba_default_quant(j);
	}
}

static void
fba_default_table(struct fba_codec *c)
{
	int	j;

	fba_default_table_of(c->map, c->copy, c->mult, &c->bstep);
	for (j = 3; j <= FAP_COUNT; j++)
		if (c->map[j])
			c->step[j] = c->copy[j] ? c->step[c->copy[j]] :
			    c->mult[j] * fap_def(j)->step;
}

/* The encoder's: is its table the default one of its map? */
static int
fba_table_is_default(const struct fba_codec *c)
{
	uint8_t	copy[FAP_COUNT + 1], mult[FAP_COUNT + 1];
	int	bstep, j;

	fba_default_table_of(c->map, copy, mult, &bstep);
	if (c->map[FAP_VISEME] && bstep != c->bstep)
		return 0;
	for (j = 3; j <= FAP_COUNT; j++)
		if (c->map[j] && (copy[j] != c->copy[j] || (!copy[j] &&
		    mult[j] != c->mult[j])))
			return 0;
	return 1;
}

/* Which tracks have a FAP to code: FAP 1 or 2, or one not a copy. */
static void
fba_live(struct fba_codec *c)
{
	int	j;

	memset(c->live, 0, sizeof(c->live));
	c->live[0] = c->map[FAP_VISEME] || c->map[FAP_EXPRESSION];
	for (j = 3; j <= FAP_COUNT; j++)
		if (c->map[j] && !c->copy[j])
			c->live[fba_track(j)] = 1;
}

/* The table FAP by FAP, when not the default (fba_sym_table()). */
static void
fba_sym_steps(struct fba_codec *c)
{
	struct fba_rc	*rc = &c->rc;
	int		 j, k, p, prevc = 0, prevm = 0, v;

	if (c->map[FAP_VISEME]) {
		c->bstep = 1 + fba_int(rc, &c->m.bstep, c->bstep - 1);
		if (c->bstep < 1 || c->bstep > FAP_BLEND_MAX) {
			rc->bad = 2;
			c->bstep = 1;
		}
	}
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!c->map[j])
			continue;
		if ((p = fba_partner(j)) != 0 && c->copy[p])
			p = c->copy[p];
		if (p != 0 && !c->map[p])
			p = 0;
		prevc = fba_bit(rc, &c->m.copy[(p != 0) * 2 + prevc],
		    c->copy[j] != 0);
		if (prevc) {
			if (p != 0 && fba_bit(rc, &c->m.copyp,
			    c->copy[j] == p))
				k = p;
			else
				k = j - 1 - fba_int(rc, &c->m.copyk, j - 1 -
				    c->copy[j]);
			if (k < 3 || k >= j || !c->map[k] || c->copy[k]) {
				rc->bad = 2;
				k = 3;
			}
			c->copy[j] = (uint8_t)k;
			c->step[j] = c->step[k];
			continue;
		}
		if (fba_bit(rc, &c->m.mprev, c->mult[j] == prevm))
			v = prevm;
		else if (fba_bit(rc, &c->m.mdef, c->mult[j] ==
		    fba_default_quant(j)))
			v = fba_default_quant(j);
		else
			v = prevm + fba_int(rc, &c->m.mult, c->mult[j] - prevm);
		if (v < 0 || v > FBA_MAX_QUANT) {
			rc->bad = 2;
			v = 1;
		}
		c->mult[j] = (uint8_t)v;
		c->step[j] = v ? v * fap_def(j)->step : 1;
		prevm = v;
	}
}

/*
 * The FAP table at the head of the payload: the map, then a bit for
 * the default table of the map, else for each FAP of the map a copy of
 * an earlier FAP k (the MPEG-4 FIT's simplest rule: its partner, or
 * coded) or its step multiplier (0: step 1): the previous one's, the
 * default, or coded as a change from the previous.
 */
static void
fba_sym_table(struct fba_codec *c)
{
	struct fba_rc	*rc = &c->rc;

	fba_sym_map(c);
	if (fba_bit(rc, &c->m.tdef, !rc->dec && fba_table_is_default(c)))
		fba_default_table(c);
	else
		fba_sym_steps(c);
	fba_live(c);
}

/* The mask of frame i: the previous frame's, or each FAP of the map. */
static void
fba_sym_mask(struct fba_codec *c, size_t i, struct fap_frame *f)
{
	struct fba_rc	*rc = &c->rc;
	int		 j, same = 0;

	if (i == 0)
		memcpy(c->pset, c->map, sizeof(c->pset));
	same = fba_bit(rc, &c->m.mask_same, !rc->dec &&
	    memcmp(f->set, c->pset, sizeof(c->pset)) == 0);
	for (j = 1; j <= FAP_COUNT; j++) {
		if (same)
			f->set[j] = c->pset[j];
		else if (c->map[j])
			f->set[j] = (uint8_t)fba_bit(rc,
			    &c->m.mask[j][c->pset[j]], f->set[j]);
		else
			f->set[j] = 0;
	}
	memcpy(c->pset, f->set, sizeof(c->pset));
}

/*
 * The values of track t at its key frame i (q: quantised, the
 * encoder's or filled when decoding). An I-frame's stand alone; else
 * each is predicted by the viseme table (the mouth) or its last key.
 */
static void
fba_sym_values(struct fba_codec *c, size_t i, int t, struct fap_frame *f,
    int32_t *q)
{
	struct fba_models	*m = &c->m;
	struct fba_rc		*rc = &c->rc;
	int32_t			 pred, r;
	int			 j, ctx = 0, intra = i % (size_t)c->intra == 0;
	int			 vis = (t == 0 || c->lastkey[0] == i) &&
				    f->set[FAP_VISEME];

	if (t == 0 && f->set[FAP_VISEME])
		fba_sym_viseme(c, &f->viseme);
	if (t == 0 && f->set[FAP_EXPRESSION])
		fba_sym_expression(c, &f->expression);
	for (j = 3; j <= FAP_COUNT; j++) {
		if (fba_track(j) != t || !f->set[j] || c->copy[j])
			continue;
		if (intra)
			q[j] = fba_int(rc, &m->abs[j], q[j]);
		else if (vis && fba_vpredict(c, f, j, &pred) == 0) {
			r = fba_int(rc, &m->vpred[j][ctx], q[j] - pred);
			q[j] = pred + r;
			ctx = r < 0 ? 1 : r > 0 ? 2 : 0;
		} else if (c->pknown[j]) {
			r = fba_int(rc, &m->dif[j][ctx], q[j] - c->pq[j]);
			q[j] = c->pq[j] + r;
			ctx = r < 0 ? 1 : r > 0 ? 2 : 0;
		} else
			q[j] = fba_int(rc, &m->abs[j], q[j]);
		c->pq[j] = q[j];
	}
	for (j = 3; j <= FAP_COUNT; j++)
		if (fba_track(j) == t)
			c->pknown[j] = f->set[j];
	if (t == FBA_MOUTH_TRACK && vis)
		fba_vlearn(c, f, q);
}

/*
 * Frame i: its mask, then each track with a key here: how the frames
 * since its last key are rebuilt (linear or smooth), its values, and
 * how far its next key is. key[t] is the encoder's plan (1 linear, 2
 * smooth, 0 none) and the decoder's result.
 */
static void
fba_sym_frame(struct fba_codec *c, size_t i, struct fap_frame *f,
    int32_t *q, uint8_t *key, const size_t *dist)
{
	struct fba_rc	*rc = &c->rc;
	size_t		 d, lim;
	int		 t, smooth;

	fba_sym_mask(c, i, f);
	for (t = 0; t < FBA_TRACKS; t++) {
		if (i != c->next[t]) {
			key[t] = 0;
			continue;
		}
		smooth = key[t] == 2;
		if (i > 0 && i - c->lastkey[t] > 1) {
			smooth = fba_bit(rc, &c->m.smooth[t][c->psmooth[t]],
			    smooth);
			c->psmooth[t] = smooth;
		} else
			smooth = 0;
		key[t] = (uint8_t)(1 + smooth);
		fba_sym_values(c, i, t, f, q);
		c->lastkey[t] = i;
		if (i + 1 == c->nframes)
			continue;
		if (!c->live[t]) {	/* nothing to code: frame 0 alone */
			c->next[t] = SIZE_MAX;
			continue;
		}
		lim = fba_key_limit(c, i);
		/* The eyes, brows and head often hold to the limit. */
		if (t >= FBA_SLOW_TRACK && fba_bit(rc, &c->m.dlim[t],
		    !rc->dec && dist[t] == lim - i))
			d = lim - i;
		else
			d = 1 + (size_t)fba_uint(rc, &c->m.dist[t], rc->dec ?
			    0 : (int32_t)(dist[t] - 1));
		if (d < 1 || d > lim - i) {
			rc->bad = 2;
			d = lim - i;
		}
		c->next[t] = i + d;
	}
}

void
fba_opts_init(struct fba_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->gap = FBA_MAX_INTRA;
	o->tol = 4;
}

static void
fba_be24(struct wbuf *b, uint32_t v)
{
	wbuf_addc(b, (int)(v >> 16) & 0xff);
	wbuf_addc(b, (int)(v >> 8) & 0xff);
	wbuf_addc(b, (int)v & 0xff);
}

static uint32_t
fba_get24(const uint8_t *p)
{
	return (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
}

static uint32_t
fba_get32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | fba_get24(p + 1);
}

static int
fba_opts_check(const struct fba_opts *o, double fps, char *err,
    size_t errlen)
{
	int	two = (int)floor(2 * fps + 1e-9), j;

	if (two < 1)
		two = 1;
	if (o->intra < 0 || o->intra > FBA_MAX_INTRA || o->intra > two)
		return err_set(err, errlen, "intra period %d: not 1..%d frames "
		    "(2 s)", o->intra, two > FBA_MAX_INTRA ? FBA_MAX_INTRA :
		    two);
	if (o->gap < 0 || o->gap > FBA_MAX_INTRA)
		return err_set(err, errlen, "gap %d: not 1..%d frames",
		    o->gap, FBA_MAX_INTRA);
	if (o->tol < 0 || o->tol > 64)
		return err_set(err, errlen, "tolerance %d: not 0..64", o->tol);
	for (j = 3; j <= FAP_COUNT; j++)
		if (o->quant[j] > FBA_MAX_QUANT)
			return err_set(err, errlen, "FAP %d: step multiplier "
			    "%d over %d", j, o->quant[j], FBA_MAX_QUANT);
	return 0;
}

/* Is FAP j, everywhere it is set, FAP k's value (k set too)? */
static int
fba_same_fap(const struct fap_stream *fs, int j, int k)
{
	size_t	i;

	for (i = 0; i < fs->nframes; i++) {
		const struct fap_frame	*f = &fs->frames[i];

		if (f->set[j] && (!f->set[k] || f->value[j] != f->value[k]))
			return 0;
	}
	return 1;
}

/* The map, steps and copies (fba_encode()). */
static void
fba_plan_faps(struct fba_codec *c, const struct fap_stream *fs,
    const struct fba_opts *o)
{
	size_t	i;
	int	j, k, mult;

	for (i = 0; i < fs->nframes; i++)
		for (j = 1; j <= FAP_COUNT; j++)
			c->map[j] |= fs->frames[i].set[j];
	c->bstep = o->lossless ? 1 : FBA_BLEND_STEP;
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!c->map[j])
			continue;
		for (k = 3; k < j; k++)
			if (c->map[k] && !c->copy[k] && fba_same_fap(fs, j, k))
				break;
		if (k < j) {
			c->copy[j] = (uint8_t)k;
			c->step[j] = c->step[k];
			continue;
		}
		mult = o->lossless ? 0 : o->quant[j] ? o->quant[j] :
		    fba_default_quant(j);
		c->mult[j] = (uint8_t)mult;
		c->step[j] = mult ? mult * fap_def(j)->step : 1;
	}
}

/* A viseme as weights of the 15 visemes, in 63ths. */
static void
fba_vweights(const struct fap_viseme *v, int w[FAP_VISEMES])
{
	memset(w, 0, FAP_VISEMES * sizeof(*w));
	w[v->select1] += v->blend;
	w[v->select2] += FAP_BLEND_MAX - v->blend;
}

/* The viseme one selects whole, or -1 for a mix. */
static int
fba_vpure(const struct fap_viseme *v)
{
	if (v->select1 == v->select2 || v->blend == FAP_BLEND_MAX)
		return v->select1;
	if (v->blend == 0)
		return v->select2;
	return -1;
}

/*
 * FAP 1 at frame i rebuilt from keys a and b (livemail-fba(5)): from
 * one whole viseme to another, a blend between them; else the keys'
 * selects kept and their blend interpolated. -1 if neither applies.
 */
static int
fba_vrebuild(const struct fap_viseme *va, const struct fap_viseme *vb,
    size_t a, size_t b, size_t i, int smooth, struct fap_viseme *out)
{
	int	pa = fba_vpure(va), pb = fba_vpure(vb);

	if (va->def != vb->def)
		return -1;
	out->def = va->def;
	if (pa >= 0 && pb >= 0) {
		out->select1 = pa;
		out->select2 = pb;
		out->blend = pa == pb ? FAP_BLEND_MAX : fba_interp(FAP_BLEND_MAX,
		    0, a, b, i, smooth);
		return 0;
	}
	if (va->select1 != vb->select1 || va->select2 != vb->select2)
		return -1;
	out->select1 = va->select1;
	out->select2 = va->select2;
	out->blend = fba_interp(va->blend, vb->blend, a, b, i, smooth);
	return 0;
}

/* FAP 2 at frame i rebuilt from keys a and b; -1 if it cannot be. */
static int
fba_erebuild(const struct fap_expression *ea, const struct fap_expression *eb,
    size_t a, size_t b, size_t i, int smooth, struct fap_expression *out)
{
	if (ea->select1 != eb->select1 || ea->select2 != eb->select2 ||
	    ea->init_face != eb->init_face || ea->def != eb->def)
		return -1;
	*out = *ea;
	out->intensity1 = fba_interp(ea->intensity1, eb->intensity1, a, b, i,
	    smooth);
	out->intensity2 = fba_interp(ea->intensity2, eb->intensity2, a, b, i,
	    smooth);
	return 0;
}

/* Is the rebuilt FAP 1 and 2 of frame f close enough (exact: tol 0)? */
static int
fba_high_ok(const struct fap_frame *fa, const struct fap_frame *fb,
    const struct fap_frame *f, size_t a, size_t b, size_t i, int smooth,
    int tol)
{
	struct fap_viseme	v;
	struct fap_expression	e;
	int			wa[FAP_VISEMES], wb[FAP_VISEMES], k, d = 0;

	if (f->set[FAP_VISEME]) {
		if (fba_vrebuild(&fa->viseme, &fb->viseme, a, b, i, smooth,
		    &v) == -1)
			return 0;
		if (tol == 0 && memcmp(&v, &f->viseme, sizeof(v)) != 0)
			return 0;
		fba_vweights(&v, wa);
		fba_vweights(&f->viseme, wb);
		for (k = 0; k < FAP_VISEMES; k++)
			d += abs(wa[k] - wb[k]);
		if (d / 2 > FBA_BLEND_TOL || v.def != f->viseme.def)
			return 0;
	}
	if (f->set[FAP_EXPRESSION]) {
		if (fba_erebuild(&fa->expression, &fb->expression, a, b, i,
		    smooth, &e) == -1 || e.select1 != f->expression.select1 ||
		    e.select2 != f->expression.select2 || e.init_face !=
		    f->expression.init_face || e.def != f->expression.def)
			return 0;
		d = tol ? FBA_BLEND_TOL : 0;
		if (abs(e.intensity1 - f->expression.intensity1) > d ||
		    abs(e.intensity2 - f->expression.intensity2) > d)
			return 0;
	}
	return 1;
}

/* The FAPs of track t (FAP 1 and 2 with the mouth) set alike? */
static int
fba_track_mask_eq(const struct fap_frame *x, const struct fap_frame *y,
    int t)
{
	int	j;

	for (j = 1; j <= FAP_COUNT; j++)
		if (fba_track(j) == t && x->set[j] != y->set[j])
			return 0;
	return 1;
}

/*
 * May track t at frames a+1 .. b-1 of fs be rebuilt from keys a and b
 * of w (fs as coded: its visemes snapped)? If so *sse is the squared
 * error of the run, in steps.
 */
static int
fba_seg_ok(const struct fba_codec *c, const struct fap_stream *fs,
    const struct fap_stream *w, const int32_t *q, int t, size_t a, size_t b,
    int tol, int smooth, double *sse)
{
	const struct fap_frame	*fa = &w->frames[a], *fb = &w->frames[b];
	size_t			 i, nq = FAP_COUNT + 1;
	int32_t			 v, lim;
	double			 d;
	int			 j, k;

	*sse = 0;
	for (i = a + 1; i < b; i++) {
		const struct fap_frame	*f = &fs->frames[i];

		if (t == 0 && !fba_high_ok(fa, fb, f, a, b, i, smooth, tol))
			return 0;
		for (k = 0; k < c->ntfap[t]; k++) {
			j = c->tfap[t][k];
			if (!f->set[j])
				continue;
			v = fba_interp(q[a * nq + j] * c->step[j],
			    q[b * nq + j] * c->step[j], a, b, i, smooth);
			lim = (int32_t)((int64_t)tol * c->step[j] / 4);
			if (j == 3 && lim > FBA_JAW_TOL * c->step[j] / 8)
				lim = FBA_JAW_TOL * c->step[j] / 8;
			if (abs(v - f->value[j]) > lim)
				return 0;
			d = (double)(v - f->value[j]) / c->step[j];
			*sse += d * d;
		}
	}
	return 1;
}

/* Runs past a failed one that the key planner still tries. */
#define FBA_PLAN_LOOK	2

/* The best way (fewest keys, then least error) to reach each frame. */
struct fba_plan {
	size_t	keys, from;
	double	sse;
	int	mode;		/* 1 linear, 2 smooth before the key */
};

/*
 * The keys of track t (c->key, 1 linear or 2 smooth before them): the
 * fewest keys whose runs all rebuild within the tolerance, never across
 * a change of the track's mask, and of those the least squared error
 * (a shortest path over the frames; livemail-fba(5)).
 */
static void
fba_plan_track(struct fba_codec *c, const struct fap_stream *fs,
    const struct fap_stream *w, const int32_t *q, int t, int tol,
    struct fba_plan *p)
{
	size_t	a, b, lim, n = fs->nframes, miss;
	double	e, best;
	int	m, bm;

	c->key[t] = 1;
	if (n == 0)
		return;
	for (b = 0; b < n; b++)
		p[b].keys = SIZE_MAX;
	p[0].keys = 1;
	p[0].sse = 0;
	for (a = 0; a + 1 < n; a++) {
		if (p[a].keys == SIZE_MAX)
			continue;
		lim = fba_key_limit(c, a);
		/* The next frame may always be a key; no run past a change. */
		for (b = a + 1, miss = 0; b <= lim && miss <= FBA_PLAN_LOOK &&
		    (b == a + 1 || fba_track_mask_eq(&fs->frames[a],
		    &fs->frames[b - 1], t)); b++) {
			if (b > a + 1 && !fba_track_mask_eq(&fs->frames[a],
			    &fs->frames[b], t))
				break;
			best = -1;
			bm = 1;
			for (m = 1; m <= 2; m++)
				if (b == a + 1 ? (e = 0, m == 1) :
				    fba_seg_ok(c, fs, w, q, t, a, b, tol, m - 1,
				    &e))
					if (best < 0) {
						best = e;
						bm = m;
					}
			if (best < 0) {
				miss++;
				continue;
			}
			miss = 0;
			best += p[a].sse;
			if (p[a].keys + 1 < p[b].keys || (p[a].keys + 1 ==
			    p[b].keys && best < p[b].sse)) {
				p[b].keys = p[a].keys + 1;
				p[b].sse = best;
				p[b].from = a;
				p[b].mode = bm;
			}
		}
	}
	for (b = n - 1; b > 0; b = p[b].from)
		c->key[b * FBA_TRACKS + (size_t)t] = (uint8_t)p[b].mode;
}

static int
fba_name_ok(const char *name)
{
	size_t	n = strlen(name), i;

	if (n < 1 || n > 255)
		return 0;
	for (i = 0; i < n; i++)
		if (name[i] < 0x21 || name[i] > 0x7e)
			return 0;
	return 1;
}

static void
fba_header(struct wbuf *b, const struct fba_codec *c,
    const struct fap_stream *fs, uint32_t fpsm)
{
	int	dflt = strcmp(fs->name, FBA_DEFAULT_NAME) == 0;

	wbuf_add(b, FBA_MAGIC, 4);
	wbuf_addc(b, FBA_VERSION);
	wbuf_addc(b, dflt ? 0 : (int)strlen(fs->name));
	if (!dflt)
		wbuf_addstr(b, fs->name);
	fba_be24(b, fpsm);
	fba_be24(b, (uint32_t)fs->nframes);
	wbuf_addc(b, c->intra);
	wbuf_addc(b, c->gap);
}

/*
 * The coder's end: low moved within its range to the value with the
 * most zero bits below, shifted out; the first byte (always 0) and the
 * zero bytes at the end, when 1 to FBA_PAD, are left off, the decoder
 * reading zeros in their place (so a payload that leaves bytes off
 * never ends in 0).
 */
static void
fba_rc_flush(struct fba_rc *rc)
{
	uint64_t	m, v;
	int		k, i;

	for (k = 32; k > 0; k--) {
		m = ((uint64_t)1 << k) - 1;
		v = (rc->low + m) & ~m;
		if (v < rc->low + rc->range)
			break;
	}
	if (k > 0)
		rc->low = v;
	for (i = 0; i < 5; i++)
		fba_rc_shift(rc);
	for (i = 0; i <= FBA_PAD && (size_t)i + 1 < rc->out->len &&
	    rc->out->data[rc->out->len - 1 - (size_t)i] == 0; i++)
		;
	if (i <= FBA_PAD && !wbuf_failed(rc->out))
		rc->out->len -= (size_t)i;
}

/* The payload of fs: the FAP table, every frame, the coder's flush. */
static void
fba_payload(struct fba_codec *c, const struct fap_stream *fs,
    int32_t *q, struct wbuf *pay)
{
	struct fap_frame	f;
	size_t			i, k, t, dist[FBA_TRACKS];
	uint8_t			key[FBA_TRACKS];

	c->rc.out = pay;
	c->rc.range = 0xffffffffu;
	c->rc.cache_size = 1;
	fba_sym_table(c);
	for (i = 0; i < fs->nframes; i++) {
		f = fs->frames[i];
		for (t = 0; t < FBA_TRACKS; t++) {
			key[t] = c->key[i * FBA_TRACKS + t];
			for (k = i + 1; k < fs->nframes &&
			    !c->key[k * FBA_TRACKS + t]; k++)
				;
			dist[t] = k - i;
		}
		fba_sym_frame(c, i, &f, &q[i * (FAP_COUNT + 1)], key, dist);
	}
	fba_rc_flush(&c->rc);
}

/* The arguments fba_encode() takes; 0 or -1 with the reason. */
static int
fba_encode_check(const struct fap_stream *fs, const struct fba_opts *o,
    char *err, size_t errlen)
{
	double	fpsm = fs->fps * 1000;
	size_t	i;

	if (fs->nframes < 1 || fs->nframes > FAP_FILE_MAX_FRAMES)
		return err_set(err, errlen, "%zu frames, not 1..%d",
		    fs->nframes, FAP_FILE_MAX_FRAMES);
	if (!(fs->fps >= FAP_FILE_MIN_FPS && fs->fps <= FAP_FILE_MAX_FPS) ||
	    fabs(fpsm - round(fpsm)) > 1e-6)
		return err_set(err, errlen, "frame rate %g: not a multiple of "
		    "0.001 in %g..%d", fs->fps, FAP_FILE_MIN_FPS,
		    FAP_FILE_MAX_FPS);
	if (!fba_name_ok(fs->name))
		return err_set(err, errlen, "stream name \"%s\": not 1..255 "
		    "printable bytes without white space", fs->name);
	if (fba_opts_check(o, fs->fps, err, errlen) == -1)
		return -1;
	for (i = 0; i < fs->nframes; i++)
		if (fap_frame_check(&fs->frames[i], err, errlen) == -1)
			return -1;
	return 0;
}

/*
 * fs as it is coded (*w, its frames malloc'd): a viseme within snap
 * 63ths of one whole is taken whole, so the keys of FAP 1 fall on
 * whole visemes, which cost least and rebuild the transitions between.
 */
static int
fba_snap(const struct fap_stream *fs, int snap, struct fap_stream *w)
{
	struct fap_viseme	*v;
	size_t			 i;

	*w = *fs;
	if ((w->frames = malloc(fs->nframes * sizeof(*w->frames))) == NULL)
		return -1;
	memcpy(w->frames, fs->frames, fs->nframes * sizeof(*w->frames));
	for (i = 0; i < fs->nframes; i++) {
		v = &w->frames[i].viseme;
		if (!w->frames[i].set[FAP_VISEME])
			continue;
		if (v->blend >= FAP_BLEND_MAX - snap)
			v->select2 = v->select1;
		else if (v->blend <= snap)
			v->select1 = v->select2;
		else
			continue;
		v->blend = FAP_BLEND_MAX;
	}
	return 0;
}

int
fba_encode(const struct fap_stream *fs, const struct fba_opts *o,
    uint8_t **out, size_t *outlen, char *err, size_t errlen)
{
	struct fap_stream	 w;
	struct fba_opts		 def;
	struct fba_codec	*c;
	struct fba_plan		*plan;
	struct wbuf		 b, pay;
	int32_t			*q;
	size_t			 i, nq = FAP_COUNT + 1;
	int			 j, t, rv = -1;

	if (o == NULL) {
		fba_opts_init(&def);
		o = &def;
	}
	if (fba_encode_check(fs, o, err, errlen) == -1)
		return -1;
	c = calloc(1, sizeof(*c));
	q = calloc(fs->nframes, nq * sizeof(*q));
	wbuf_init(&b);
	wbuf_init(&pay);
	plan = calloc(fs->nframes ? fs->nframes : 1, sizeof(*plan));
	if (fba_snap(fs, o->lossless ? -1 : FBA_SNAP, &w) == -1)
		w.frames = NULL;
	if (c == NULL || q == NULL || w.frames == NULL || plan == NULL ||
	    (c->key = calloc(fs->nframes, FBA_TRACKS)) == NULL) {
		err_set(err, errlen, "out of memory");
		goto done;
	}
	c->nframes = fs->nframes;
	c->intra = o->intra ? o->intra : (int)fmin(FBA_MAX_INTRA,
	    fmax(1, floor(2 * fs->fps + 1e-9)));
	c->gap = o->gap > 0 ? o->gap : 1;
	if (c->gap > c->intra)
		c->gap = c->intra;
	fba_plan_faps(c, fs, o);
	for (i = 0; i < fs->nframes; i++)
		for (j = 3; j <= FAP_COUNT; j++)
			if (fs->frames[i].set[j] && !c->copy[j])
				q[i * nq + j] = fba_quant(fs->frames[i].value[j],
				    c->step[j], fap_def(j)->max);
	for (j = 3; j <= FAP_COUNT; j++)
		if (c->map[j] && !c->copy[j])
			c->tfap[fba_track(j)][c->ntfap[fba_track(j)]++] =
			    (uint8_t)j;
	fba_live(c);
	for (t = 0; t < FBA_TRACKS; t++)
		if (c->live[t])
			fba_plan_track(c, fs, &w, q, t, o->lossless ? 0 :
			    o->tol, plan);
		else
			c->key[t] = 1;
	fba_models_init(&c->m);
	fba_payload(c, &w, q, &pay);
	fba_header(&b, c, fs, (uint32_t)llround(fs->fps * 1000));
	if (pay.len > 0)	/* the coder's first byte, 0, left off */
		wbuf_add(&b, pay.data + 1, pay.len - 1);
	if (!wbuf_failed(&b)) {
		uint32_t	crc = fba_crc32(b.data, b.len);

		wbuf_addc(&b, (int)(crc >> 24));
		fba_be24(&b, crc);
	}
	if (wbuf_finish(&b, out, outlen) == -1) {
		err_set(err, errlen, "out of memory");
		goto done;
	}
	rv = 0;
done:
	wbuf_free(&b);
	wbuf_free(&pay);
	if (c != NULL)
		free(c->key);
	free(c);
	free(q);
	free(plan);
	free(w.frames);
	return rv;
}

/* The header of a stream whose size and check sum are right. */
static int
fba_parse_header(struct fba_codec *c, const uint8_t *p, size_t len,
    struct fap_stream *fs, size_t *paypos, char *err, size_t errlen)
{
	size_t		pos, n, nframes;
	uint32_t	fpsm;
	int		two;
	char		name[256];

	if (p[4] != FBA_VERSION)
		return err_set(err, errlen, "version %d, not %d", p[4],
		    FBA_VERSION);
	n = p[5];
	if (n + FBA_MIN_BYTES > len)
		return err_set(err, errlen, "name of %zu bytes past the end",
		    n);
	memcpy(name, p + 6, n);
	name[n] = '\0';
	if (n == 0)
		snprintf(name, sizeof(name), "%s", FBA_DEFAULT_NAME);
	if (!fba_name_ok(name))
		return err_set(err, errlen, "name: not printable bytes "
		    "without white space");
	pos = 6 + n;
	fpsm = fba_get24(p + pos);
	nframes = fba_get24(p + pos + 3);
	c->intra = p[pos + 6];
	c->gap = p[pos + 7];
	pos += 8;
	if (fpsm < 10 || fpsm > 1000u * FAP_FILE_MAX_FPS)
		return err_set(err, errlen, "frame rate %u/1000 out of range "
		    "0.01..%d", fpsm, FAP_FILE_MAX_FPS);
	if (nframes < 1 || nframes > FAP_FILE_MAX_FRAMES)
		return err_set(err, errlen, "%zu frames, not 1..%d", nframes,
		    FAP_FILE_MAX_FRAMES);
	two = (int)(2 * fpsm / 1000);
	if (two < 1)
		two = 1;
	if (c->intra < 1 || c->intra > two)
		return err_set(err, errlen, "intra period %d: not 1..%d "
		    "frames (2 s)", c->intra, two);
	if (c->gap < 1 || c->gap > c->intra)
		return err_set(err, errlen, "gap %d: not 1..%d", c->gap,
		    c->intra);
	*paypos = pos;
	c->nframes = nframes;
	return fap_stream_init(fs, name, fpsm / 1000.0, nframes, err, errlen);
}

/* Frame i's values decoded at its keys: in range, from steps. */
static int
fba_check_decoded(const struct fba_codec *c, size_t i, struct fap_frame *f,
    const int32_t *q, const uint8_t *key, char *err, size_t errlen)
{
	int	j;

	if (c->rc.bad == 1)
		return err_set(err, errlen, "frame %zu: the payload ends "
		    "early", i);
	if (c->rc.bad)
		return err_set(err, errlen, "frame %zu: corrupt payload", i);
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!f->set[j] || c->copy[j] || !key[fba_track(j)])
			continue;
		if ((int64_t)q[j] * c->step[j] > fap_def(j)->max ||
		    (int64_t)q[j] * c->step[j] < fap_def(j)->min)
			return err_set(err, errlen, "frame %zu: FAP %d (%s) "
			    "out of range", i, j, fap_def(j)->name);
		f->value[j] = q[j] * c->step[j];
	}
	return 0;
}

/* Track t over frames a+1 .. b-1 from its keys a and b. */
static int
fba_rebuild_seg(const struct fba_codec *c, struct fap_stream *fs, int t,
    size_t a, size_t b, int sm)
{
	const struct fap_frame	*fa = &fs->frames[a], *fb = &fs->frames[b];
	struct fap_frame	*f;
	size_t			 i;
	int			 j;

	for (i = a + 1; i <= b; i++)
		if (!fba_track_mask_eq(fa, &fs->frames[i], t))
			return -1;
	for (i = a + 1; i < b; i++) {
		f = &fs->frames[i];
		if (t == 0 && fa->set[FAP_VISEME] && fba_vrebuild(&fa->viseme,
		    &fb->viseme, a, b, i, sm, &f->viseme) == -1)
			return -1;
		if (t == 0 && fa->set[FAP_EXPRESSION] && fba_erebuild(
		    &fa->expression, &fb->expression, a, b, i, sm,
		    &f->expression) == -1)
			return -1;
		for (j = 3; j <= FAP_COUNT; j++)
			if (fba_track(j) == t && fa->set[j] && !c->copy[j])
				f->value[j] = fba_interp(fa->value[j],
				    fb->value[j], a, b, i, sm);
	}
	return 0;
}

/* The frames between keys, track by track, then the copies. */
static int
fba_rebuild(const struct fba_codec *c, struct fap_stream *fs, char *err,
    size_t errlen)
{
	struct fap_frame	*f;
	size_t			 a, b, i;
	int			 j, k, t, m;

	for (t = 0; t < FBA_TRACKS; t++)
		for (a = 0, b = 1; b < fs->nframes; b++) {
			if ((m = c->key[b * FBA_TRACKS + (size_t)t]) == 0)
				continue;
			if (b > a + 1 && fba_rebuild_seg(c, fs, t, a, b,
			    m == 2) == -1)
				return err_set(err, errlen, "frames %zu..%zu: "
				    "the mask or a viseme changes between "
				    "keys", a, b);
			a = b;
		}
	for (i = 0; i < fs->nframes; i++) {
		f = &fs->frames[i];
		if (!f->set[FAP_VISEME])
			memset(&f->viseme, 0, sizeof(f->viseme));
		if (!f->set[FAP_EXPRESSION])
			memset(&f->expression, 0, sizeof(f->expression));
		for (j = 3; j <= FAP_COUNT; j++) {
			if (!f->set[j])
				f->value[j] = 0;
			if (!f->set[j] || !(k = c->copy[j]))
				continue;
			if (!f->set[k])
				return err_set(err, errlen, "frame %zu: FAP %d "
				    "copies FAP %d, which is not set", i, j, k);
			f->value[j] = f->value[k];
		}
		if (fap_frame_check(f, err, errlen) == -1)
			return -1;
	}
	return 0;
}

/* The payload after the header: the FAP table, then every frame. */
static int
fba_decode_payload(struct fba_codec *c, struct fap_stream *fs, char *err,
    size_t errlen)
{
	int32_t	q[FAP_COUNT + 1];
	size_t	i;
	uint8_t	*key;

	c->rc.dec = 1;
	c->rc.range = 0xffffffffu;
	for (i = 0; i < 4; i++)
		c->rc.code = (c->rc.code << 8) | fba_rc_byte(&c->rc);
	fba_sym_table(c);
	if (c->rc.bad)
		return err_set(err, errlen, "payload: corrupt FAP table");
	for (i = 0; i < fs->nframes; i++) {
		memset(q, 0, sizeof(q));
		key = &c->key[i * FBA_TRACKS];
		fba_sym_frame(c, i, &fs->frames[i], q, key, NULL);
		if (fba_check_decoded(c, i, &fs->frames[i], q, key, err,
		    errlen) == -1)
			return -1;
	}
	if (c->rc.pos < c->rc.len)
		return err_set(err, errlen, "payload: %zu bytes left over",
		    c->rc.len - c->rc.pos);
	if (c->rc.pos > c->rc.len && c->rc.len > 0 &&
	    c->rc.in[c->rc.len - 1] == 0)
		return err_set(err, errlen, "payload: ends in a zero byte "
		    "where zeros are left off");
	return fba_rebuild(c, fs, err, errlen);
}

int
fba_decode(const void *buf, size_t len, struct fap_stream *fs, char *err,
    size_t errlen)
{
	const uint8_t		*p = buf;
	struct fba_codec	*c;
	size_t			 pos = 0;
	int			 rv = -1;

	memset(fs, 0, sizeof(*fs));
	if (!fba_sniff(buf, len))
		return err_set(err, errlen, "not a .fba stream (no magic)");
	if (len < FBA_MIN_BYTES || len > FBA_MAX_BYTES)
		return err_set(err, errlen, "%zu bytes: not %d..%u", len,
		    FBA_MIN_BYTES, FBA_MAX_BYTES);
	if (fba_get32(p + len - 4) != fba_crc32(p, len - 4))
		return err_set(err, errlen, "check sum mismatch: truncated or "
		    "corrupt");
	if ((c = calloc(1, sizeof(*c))) == NULL)
		return err_set(err, errlen, "out of memory");
	if (fba_parse_header(c, p, len, fs, &pos, err, errlen) == -1)
		goto done;
	if ((c->key = calloc(c->nframes, FBA_TRACKS)) == NULL) {
		err_set(err, errlen, "out of memory");
		goto done;
	}
	fba_models_init(&c->m);
	c->rc.in = p + pos;
	c->rc.len = len - 4 - pos;
	rv = fba_decode_payload(c, fs, err, errlen);
done:
	if (rv == -1)
		fap_stream_free(fs);
	if (c != NULL)
		free(c->key);
	free(c);
	return rv;
}

int
fba_parse_any(const void *buf, size_t len, struct fap_stream *fs,
    char *err, size_t errlen)
{
	if (fba_sniff(buf, len))
		return fba_decode(buf, len, fs, err, errlen);
	return fap_file_parse(buf, len, fs, err, errlen);
}
