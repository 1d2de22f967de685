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
 * drift apart.
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "fba.h"
#include "wbuf.h"

#define FBA_PROB_BITS	11		/* LZMA's binary range coder */
#define FBA_PROB_INIT	(1u << (FBA_PROB_BITS - 1))
#define FBA_PROB_SHIFT	5
#define FBA_TOP		(1u << 24)
#define FBA_EXP_MAX	20		/* magnitudes below 2^21 */
#define FBA_MAP_BYTES	9		/* 68 bits, FAP 1 first */
#define FBA_COPY	0x80		/* the FAP byte: a copy of FAP k */
#define FBA_CODED_CTX	16
/* magic, version, name length, 1 name byte, fps, frames, intra, gap,
 * map, payload length, the coder's 5 flushed bytes, the check sum */
#define FBA_MIN_BYTES	(4 + 1 + 1 + 1 + 4 + 4 + 1 + 1 + FBA_MAP_BYTES + \
			    4 + 5 + 4)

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
	int		 bad;		/* read past the payload */
	uint32_t	 range;
};

/* An adaptive signed integer: zero, sign, exponent unary, mantissa. */
struct fba_imodel {
	uint16_t	zero, sign;
	uint16_t	exp[FBA_EXP_MAX];
	uint16_t	mant[FBA_EXP_MAX + 1];
};

struct fba_models {
	uint16_t		coded[FBA_CODED_CTX];
	uint16_t		smooth[2];
	uint16_t		mask_same;
	uint16_t		mask[FAP_COUNT + 1][2];
	struct fba_imodel	abs[FAP_COUNT + 1], dif[FAP_COUNT + 1];
	uint16_t		vis_same[2], vis_s1p2, vis_s1p1, vis_s1[16];
	uint16_t		vis_s2eq, vis_s2p, vis_s2[16];
	uint16_t		vis_bp, vis_blend[64], vis_def;
	uint16_t		exp_same, exp_fsame[6];
	uint16_t		exp_sel[2][8], exp_int[2][64], exp_bit[2];
	struct fba_imodel	vpred[FAP_COUNT + 1];
};

/* What both sides know while coding a stream. */
struct fba_codec {
	struct fba_rc		 rc;
	struct fba_models	 m;
	size_t			 nframes;
	int			 intra, gap;
	uint8_t			 map[FAP_COUNT + 1];	/* FAP occurs */
	uint8_t			 copy[FAP_COUNT + 1];	/* of FAP k, or 0 */
	uint8_t			 qbyte[FAP_COUNT + 1];	/* header byte */
	int32_t			 step[FAP_COUNT + 1];
	/* the previous coded frame: its mask and quantised values */
	uint8_t			 pset[FAP_COUNT + 1];
	int32_t			 pq[FAP_COUNT + 1];
	/* the previous frame's FAP 1 and 2 */
	struct fap_viseme	 pv;
	struct fap_expression	 pe;
	int			 pvchanged;
	int			 psmooth;
	size_t			 last;			/* coded frame */
	/* the mouth of each viseme where last held, quantised */
	int32_t			 vtab[FAP_VISEMES][FAP_COUNT + 1];
	uint8_t			 vknown[FAP_VISEMES][FAP_COUNT + 1];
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

void
fba_opts_init(struct fba_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->gap = 25;
	o->tol = 6;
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
		rc->bad = 1;
		return 0;
	}
	return rc->in[rc->pos++];
}

static int
fba_bit(struct fba_rc *rc, uint16_t *p, int bit)
{
	uint32_t	bound = (rc->range >> FBA_PROB_BITS) * *p;

	if (rc->dec)
		bit = rc->code >= bound;
	if (!bit) {
		rc->range = bound;
		*p += ((1u << FBA_PROB_BITS) - *p) >> FBA_PROB_SHIFT;
	} else {
		if (rc->dec)
			rc->code -= bound;
		else
			rc->low += bound;
		rc->range -= bound;
		*p -= *p >> FBA_PROB_SHIFT;
	}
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
fba_int(struct fba_rc *rc, struct fba_imodel *m, int32_t v)
{
	uint32_t	mag = v < 0 ? (uint32_t)-(int64_t)v : (uint32_t)v, r;
	int		e = 0, t, neg;

	if (!fba_bit(rc, &m->zero, v != 0))
		return 0;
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

static void
fba_models_init(struct fba_models *m)
{
	uint16_t	*p = (uint16_t *)m;
	size_t		 i;

	for (i = 0; i < sizeof(*m) / sizeof(*p); i++)
		p[i] = FBA_PROB_INIT;
}

/* Whether frame i must be coded, whatever the encoder wants. */
static int
fba_forced(const struct fba_codec *c, size_t i)
{
	return i % (size_t)c->intra == 0 || i + 1 == c->nframes ||
	    i - c->last >= (size_t)c->gap;
}

/* FAP 1 of a frame: each field the previous one or coded afresh. */
static void
fba_sym_viseme(struct fba_codec *c, struct fap_viseme *v)
{
	struct fba_models	*m = &c->m;
	struct fba_rc		*rc = &c->rc;
	struct fap_viseme	*p = &c->pv;
	int			 same;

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
	else if (fba_bit(rc, &m->vis_s1p1, v->select1 == p->select1))
		v->select1 = p->select1;
	else
		v->select1 = fba_tree(rc, m->vis_s1, 4, v->select1);
	if (v->select1 >= FAP_VISEMES) {
		rc->bad = 2;
		v->select1 = 0;
	}
	if (fba_bit(rc, &m->vis_s2eq, v->select2 == v->select1))
		v->select2 = v->select1;
	else if (fba_bit(rc, &m->vis_s2p, v->select2 == p->select2))
		v->select2 = p->select2;
	else
		v->select2 = fba_tree(rc, m->vis_s2, 4, v->select2);
	if (v->select2 >= FAP_VISEMES) {
		rc->bad = 2;
		v->select2 = 0;
	}
	if (fba_bit(rc, &m->vis_bp, v->blend == p->blend))
		v->blend = p->blend;
	else
		v->blend = fba_tree(rc, m->vis_blend, 6, v->blend);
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
 * The mask, FAP 1 and 2 and the quantised low-level values of coded
 * frame i (q: the encoder's, or filled when decoding). An I-frame's
 * values stand alone; a P-frame's are predicted from the viseme table
 * or the previous coded frame.
 */
static void
fba_sym_coded(struct fba_codec *c, size_t i, struct fap_frame *f,
    int32_t *q)
{
	struct fba_models	*m = &c->m;
	struct fba_rc		*rc = &c->rc;
	int32_t			 pred;
	int			 j, same, intra = i % (size_t)c->intra == 0;

	same = fba_bit(rc, &m->mask_same, !rc->dec &&
	    memcmp(f->set, c->pset, sizeof(c->pset)) == 0);
	for (j = 1; j <= FAP_COUNT; j++) {
		if (same)
			f->set[j] = c->pset[j];
		else if (c->map[j])
			f->set[j] = (uint8_t)fba_bit(rc, &m->mask[j][c->pset[j]],
			    f->set[j]);
		else
			f->set[j] = 0;
	}
	if (f->set[FAP_VISEME])
		fba_sym_viseme(c, &f->viseme);
	if (f->set[FAP_EXPRESSION])
		fba_sym_expression(c, &f->expression);
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!f->set[j] || c->copy[j])
			continue;
		if (intra)
			q[j] = fba_int(rc, &m->abs[j], q[j]);
		else if (fba_vpredict(c, f, j, &pred) == 0)
			q[j] = pred + fba_int(rc, &m->vpred[j], q[j] - pred);
		else if (c->pset[j])
			q[j] = c->pq[j] + fba_int(rc, &m->dif[j],
			    q[j] - c->pq[j]);
		else
			q[j] = fba_int(rc, &m->abs[j], q[j]);
	}
	fba_vlearn(c, f, q);
	memcpy(c->pset, f->set, sizeof(c->pset));
	memcpy(c->pq, q, sizeof(c->pq));
	c->last = i;
}

/*
 * One frame: whether it is coded, and for a coded one after skipped
 * frames how they are rebuilt (linear or smooth), then what it carries.
 * mode: the encoder's 0 skipped, 1 coded linear, 2 coded smooth; the
 * decoder leaves it in f->value[0].
 */
static void
fba_sym_frame(struct fba_codec *c, size_t i, struct fap_frame *f,
    int32_t *q, int mode)
{
	size_t	since = i - c->last;
	int	coded = mode != 0, smooth = mode == 2;

	if (i > 0 && !fba_forced(c, i))
		coded = fba_bit(&c->rc, &c->m.coded[since < FBA_CODED_CTX ?
		    since : FBA_CODED_CTX - 1], coded);
	else
		coded = 1;
	if (!coded) {
		if (c->rc.dec) {
			memcpy(f->set, c->pset, sizeof(f->set));
			f->value[0] = 0;
		}
		return;
	}
	if (since > 1) {
		smooth = fba_bit(&c->rc, &c->m.smooth[c->psmooth], smooth);
		c->psmooth = smooth;
	} else
		smooth = 0;
	fba_sym_coded(c, i, f, q);
	if (c->rc.dec)
		f->value[0] = 1 + smooth;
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

static void
fba_be32(struct wbuf *b, uint32_t v)
{
	wbuf_addc(b, (int)(v >> 24));
	wbuf_addc(b, (int)(v >> 16) & 0xff);
	wbuf_addc(b, (int)(v >> 8) & 0xff);
	wbuf_addc(b, (int)v & 0xff);
}

static uint32_t
fba_get32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
	    (uint32_t)p[2] << 8 | p[3];
}

/*
 * The default step multiplier of FAP j (livemail-fba(5)), chosen with
 * bench/bench_fba against the 3D render at 176x144: coarse for the
 * lips and brows, whose FAPU are small on a phone's screen.
 */
static int
fba_default_quant(int j)
{
	const struct fap_def	*d = fap_def(j);

	switch (d->group) {
	case 2:		/* jaw, inner lips */
	case 8:		/* outer lips */
		return 40;
	case 3:		/* eyelids; eyeballs in 128 AU */
		return d->unit == FAP_UNIT_AU ? 4 : 32;
	case 4:		/* eyebrows */
		return 32;
	case 7:		/* head: 8 x 170 AU, 0.8 degree */
		return 8;
	default:
		return 8;
	}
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

/* The map, steps and copies of the header (fba_encode()). */
static void
fba_plan_faps(struct fba_codec *c, const struct fap_stream *fs,
    const struct fba_opts *o)
{
	size_t	i;
	int	j, k, mult;

	for (i = 0; i < fs->nframes; i++)
		for (j = 1; j <= FAP_COUNT; j++)
			c->map[j] |= fs->frames[i].set[j];
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!c->map[j])
			continue;
		for (k = 3; k < j; k++)
			if (c->map[k] && !c->copy[k] && fba_same_fap(fs, j, k))
				break;
		if (k < j) {
			c->copy[j] = (uint8_t)k;
			c->qbyte[j] = (uint8_t)(FBA_COPY | k);
			c->step[j] = c->step[k];
			continue;
		}
		mult = o->lossless ? 0 : o->quant[j] ? o->quant[j] :
		    fba_default_quant(j);
		c->qbyte[j] = (uint8_t)mult;
		c->step[j] = mult ? mult * fap_def(j)->step : 1;
	}
}

/* Most error of a rebuilt viseme blend or expression intensity. */
#define FBA_BLEND_TOL	3

/* May FAP 1 and 2 of frame f be rebuilt from fa and fb? */
static int
fba_high_ok(const struct fap_frame *fa, const struct fap_frame *fb,
    const struct fap_frame *f, size_t a, size_t b, size_t i, int smooth)
{
	const struct fap_viseme		*va = &fa->viseme, *vb = &fb->viseme;
	const struct fap_expression	*ea = &fa->expression;
	const struct fap_expression	*eb = &fb->expression;
	int				 v;

	if (f->set[FAP_VISEME]) {
		if (va->select1 != vb->select1 || va->select2 != vb->select2 ||
		    va->def != vb->def || f->viseme.select1 != va->select1 ||
		    f->viseme.select2 != va->select2 || f->viseme.def !=
		    va->def)
			return 0;
		v = fba_interp(va->blend, vb->blend, a, b, i, smooth);
		if (abs(v - f->viseme.blend) > FBA_BLEND_TOL)
			return 0;
	}
	if (f->set[FAP_EXPRESSION]) {
		if (ea->select1 != eb->select1 || ea->select2 != eb->select2 ||
		    ea->init_face != eb->init_face || ea->def != eb->def ||
		    f->expression.select1 != ea->select1 ||
		    f->expression.select2 != ea->select2 ||
		    f->expression.init_face != ea->init_face ||
		    f->expression.def != ea->def)
			return 0;
		v = fba_interp(ea->intensity1, eb->intensity1, a, b, i, smooth);
		if (abs(v - f->expression.intensity1) > FBA_BLEND_TOL)
			return 0;
		v = fba_interp(ea->intensity2, eb->intensity2, a, b, i, smooth);
		if (abs(v - f->expression.intensity2) > FBA_BLEND_TOL)
			return 0;
	}
	return 1;
}

/* May frames a+1 .. b-1 be rebuilt from coded a and b? */
static int
fba_run_ok(const struct fba_codec *c, const struct fap_stream *fs,
    const int32_t *q, size_t a, size_t b, int tol, int smooth)
{
	const struct fap_frame	*fa = &fs->frames[a], *fb = &fs->frames[b];
	size_t			 i, nq = FAP_COUNT + 1;
	int32_t			 v, lim;
	int			 j;

	if (memcmp(fa->set, fb->set, sizeof(fa->set)) != 0)
		return 0;
	for (i = a + 1; i < b; i++) {
		const struct fap_frame	*f = &fs->frames[i];

		if (memcmp(fa->set, f->set, sizeof(f->set)) != 0 ||
		    !fba_high_ok(fa, fb, f, a, b, i, tol ? smooth : 0))
			return 0;
		if (tol == 0 && (memcmp(&f->viseme, &fa->viseme,
		    sizeof(f->viseme)) != 0 || memcmp(&f->expression,
		    &fa->expression, sizeof(f->expression)) != 0 ||
		    memcmp(&fb->viseme, &fa->viseme, sizeof(f->viseme)) != 0 ||
		    memcmp(&fb->expression, &fa->expression,
		    sizeof(f->expression)) != 0))
			return 0;
		for (j = 3; j <= FAP_COUNT; j++) {
			if (!f->set[j] || c->copy[j])
				continue;
			v = fba_interp(q[a * nq + j] * c->step[j],
			    q[b * nq + j] * c->step[j], a, b, i, smooth);
			lim = (int32_t)((int64_t)tol * c->step[j] / 4);
			if (abs(v - f->value[j]) > lim)
				return 0;
		}
	}
	return 1;
}

/*
 * Which frames are coded, and how the skipped ones before each are
 * rebuilt (mode[i]: 0 skipped, 1 linear, 2 smooth): from each coded
 * frame, the farthest next one (within the gap, not past an I-frame)
 * whose run rebuilds within the tolerance either way.
 */
static void
fba_plan_frames(struct fba_codec *c, const struct fap_stream *fs,
    const int32_t *q, const struct fba_opts *o, uint8_t *mode)
{
	size_t	a = 0, b, best, lim, n = fs->nframes, next;
	int	tol = o->lossless ? 0 : o->tol, bm, m;

	mode[0] = 1;
	while (a + 1 < n) {
		lim = a + (size_t)c->gap;
		if (lim > n - 1)
			lim = n - 1;
		next = (a / (size_t)c->intra + 1) * (size_t)c->intra;
		if (next < lim)
			lim = next;
		best = a + 1;
		bm = 1;
		for (b = a + 2; b <= lim; b++) {
			for (m = 1; m <= 2; m++)
				if (fba_run_ok(c, fs, q, a, b, tol, m - 1))
					break;
			if (m > 2)
				break;
			best = b;
			bm = m;
		}
		mode[best] = (uint8_t)bm;
		a = best;
	}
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
	uint8_t	map[FBA_MAP_BYTES];
	int	j;

	wbuf_add(b, FBA_MAGIC, 4);
	wbuf_addc(b, FBA_VERSION);
	wbuf_addc(b, (int)strlen(fs->name));
	wbuf_addstr(b, fs->name);
	fba_be32(b, fpsm);
	fba_be32(b, (uint32_t)fs->nframes);
	wbuf_addc(b, c->intra);
	wbuf_addc(b, c->gap);
	memset(map, 0, sizeof(map));
	for (j = 1; j <= FAP_COUNT; j++)
		if (c->map[j])
			map[(j - 1) / 8] |= (uint8_t)(0x80 >> ((j - 1) % 8));
	wbuf_add(b, map, sizeof(map));
	for (j = 3; j <= FAP_COUNT; j++)
		if (c->map[j])
			wbuf_addc(b, c->qbyte[j]);
}

/* The payload of fs: every frame through the coder, then the flush. */
static void
fba_payload(struct fba_codec *c, const struct fap_stream *fs,
    int32_t *q, const uint8_t *coded, struct wbuf *pay)
{
	struct fap_frame	f;
	size_t			i;

	c->rc.out = pay;
	c->rc.range = 0xffffffffu;
	c->rc.cache_size = 1;
	for (i = 0; i < fs->nframes; i++) {
		f = fs->frames[i];
		fba_sym_frame(c, i, &f, &q[i * (FAP_COUNT + 1)], coded[i]);
	}
	for (i = 0; i < 5; i++)
		fba_rc_shift(&c->rc);
}

int
fba_encode(const struct fap_stream *fs, const struct fba_opts *o,
    uint8_t **out, size_t *outlen, char *err, size_t errlen)
{
	struct fba_opts		 def;
	struct fba_codec	*c;
	struct wbuf		 b, pay;
	int32_t			*q;
	uint8_t			*coded;
	size_t			 i, nq = FAP_COUNT + 1;
	double			 fpsm;
	int			 j, rv = -1;

	if (o == NULL) {
		fba_opts_init(&def);
		o = &def;
	}
	if (fs->nframes < 1 || fs->nframes > FAP_FILE_MAX_FRAMES)
		return err_set(err, errlen, "%zu frames, not 1..%d",
		    fs->nframes, FAP_FILE_MAX_FRAMES);
	fpsm = fs->fps * 1000;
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
	c = calloc(1, sizeof(*c));
	q = calloc(fs->nframes, nq * sizeof(*q));
	coded = calloc(fs->nframes, 1);
	wbuf_init(&b);
	wbuf_init(&pay);
	if (c == NULL || q == NULL || coded == NULL) {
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
	fba_plan_frames(c, fs, q, o, coded);
	fba_models_init(&c->m);
	fba_payload(c, fs, q, coded, &pay);
	fba_header(&b, c, fs, (uint32_t)llround(fpsm));
	fba_be32(&b, (uint32_t)pay.len);
	wbuf_add(&b, pay.data, pay.len);
	if (!wbuf_failed(&b))
		fba_be32(&b, fba_crc32(b.data, b.len));
	if (wbuf_finish(&b, out, outlen) == -1) {
		err_set(err, errlen, "out of memory");
		goto done;
	}
	rv = 0;
done:
	wbuf_free(&b);
	wbuf_free(&pay);
	free(c);
	free(q);
	free(coded);
	return rv;
}

/* The header of a stream whose size and check sum are right. */
static int
fba_parse_header(struct fba_codec *c, const uint8_t *p, size_t len,
    struct fap_stream *fs, size_t *paypos, char *err, size_t errlen)
{
	size_t		pos, n, nframes, paylen;
	uint32_t	fpsm;
	int		j, two, k;
	char		name[256];

	if (p[4] != FBA_VERSION)
		return err_set(err, errlen, "version %d, not %d", p[4],
		    FBA_VERSION);
	n = p[5];
	if (n < 1 || 6 + n + 4 + 4 + 2 + FBA_MAP_BYTES + 4 + 5 + 4 > len)
		return err_set(err, errlen, "name length %zu: not 1..255 or "
		    "past the end", n);
	memcpy(name, p + 6, n);
	name[n] = '\0';
	if (!fba_name_ok(name))
		return err_set(err, errlen, "name: not printable bytes "
		    "without white space");
	pos = 6 + n;
	fpsm = fba_get32(p + pos);
	nframes = fba_get32(p + pos + 4);
	c->intra = p[pos + 8];
	c->gap = p[pos + 9];
	pos += 10;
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
	for (j = 1; j <= FAP_COUNT; j++)
		c->map[j] = (p[pos + (j - 1) / 8] >> (7 - (j - 1) % 8)) & 1;
	if ((p[pos + FBA_MAP_BYTES - 1] & 0x0f) != 0)
		return err_set(err, errlen, "FAP map: bits past FAP 68");
	pos += FBA_MAP_BYTES;
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!c->map[j])
			continue;
		if (pos >= len)
			return err_set(err, errlen, "FAP steps past the end");
		c->qbyte[j] = p[pos++];
		k = c->qbyte[j] & ~FBA_COPY;
		if (c->qbyte[j] & FBA_COPY) {
			if (k < 3 || k >= j || !c->map[k] || c->copy[k])
				return err_set(err, errlen, "FAP %d: copy of "
				    "FAP %d, not an earlier coded one", j, k);
			c->copy[j] = (uint8_t)k;
			c->step[j] = c->step[k];
		} else
			c->step[j] = k ? k * fap_def(j)->step : 1;
	}
	if (pos + 4 > len - 4)
		return err_set(err, errlen, "no payload length");
	paylen = fba_get32(p + pos);
	pos += 4;
	if (paylen < 5 || paylen != len - 4 - pos)
		return err_set(err, errlen, "payload of %zu bytes where %zu "
		    "are left", paylen, len - 4 - pos);
	*paypos = pos;
	c->nframes = nframes;
	return fap_stream_init(fs, name, fpsm / 1000.0, nframes, err, errlen);
}

/* Frame i decoded: values from steps, FAP 1 and 2 in range. */
static int
fba_check_decoded(const struct fba_codec *c, size_t i, struct fap_frame *f,
    const int32_t *q, char *err, size_t errlen)
{
	int	j;

	if (c->rc.bad == 1)
		return err_set(err, errlen, "frame %zu: the payload ends "
		    "early", i);
	if (c->rc.bad)
		return err_set(err, errlen, "frame %zu: corrupt payload", i);
	if (f->set[FAP_VISEME] && (f->viseme.select1 >= FAP_VISEMES ||
	    f->viseme.select2 >= FAP_VISEMES))
		return err_set(err, errlen, "frame %zu: viseme %d/%d out of "
		    "range", i, f->viseme.select1, f->viseme.select2);
	if (f->set[FAP_EXPRESSION] && (f->expression.select1 >=
	    FAP_EXPRESSIONS || f->expression.select2 >= FAP_EXPRESSIONS))
		return err_set(err, errlen, "frame %zu: expression %d/%d out "
		    "of range", i, f->expression.select1,
		    f->expression.select2);
	if (!f->value[0])
		return 0;
	for (j = 3; j <= FAP_COUNT; j++) {
		if (!f->set[j] || c->copy[j])
			continue;
		if ((int64_t)q[j] * c->step[j] > fap_def(j)->max ||
		    (int64_t)q[j] * c->step[j] < fap_def(j)->min)
			return err_set(err, errlen, "frame %zu: FAP %d (%s) "
			    "out of range", i, j, fap_def(j)->name);
		f->value[j] = q[j] * c->step[j];
	}
	return 0;
}

/* Frame i of the run from coded fa to fb, FAP 1 and 2 and values. */
static void
fba_rebuild_one(const struct fba_codec *c, const struct fap_frame *fa,
    const struct fap_frame *fb, struct fap_frame *f, size_t a, size_t b,
    size_t i)
{
	int	j, sm = fb->value[0] == 2;

	f->viseme = fa->viseme;
	f->viseme.blend = fba_interp(fa->viseme.blend, fb->viseme.blend, a, b,
	    i, sm);
	f->expression = fa->expression;
	f->expression.intensity1 = fba_interp(fa->expression.intensity1,
	    fb->expression.intensity1, a, b, i, sm);
	f->expression.intensity2 = fba_interp(fa->expression.intensity2,
	    fb->expression.intensity2, a, b, i, sm);
	for (j = 3; j <= FAP_COUNT; j++)
		if (fa->set[j] && !c->copy[j])
			f->value[j] = fba_interp(fa->value[j], fb->value[j], a,
			    b, i, sm);
}

/* Do the run's ends agree on what a skipped frame cannot change? */
static int
fba_run_ends(const struct fap_frame *fa, const struct fap_frame *fb)
{
	const struct fap_viseme		*va = &fa->viseme, *vb = &fb->viseme;
	const struct fap_expression	*ea = &fa->expression;
	const struct fap_expression	*eb = &fb->expression;

	if (memcmp(fa->set, fb->set, sizeof(fa->set)) != 0)
		return 0;
	if (fa->set[FAP_VISEME] && (va->select1 != vb->select1 ||
	    va->select2 != vb->select2 || va->def != vb->def))
		return 0;
	if (fa->set[FAP_EXPRESSION] && (ea->select1 != eb->select1 ||
	    ea->select2 != eb->select2 || ea->init_face != eb->init_face ||
	    ea->def != eb->def))
		return 0;
	return 1;
}

/* The skipped frames from their coded neighbours, then the copies. */
static int
fba_rebuild(const struct fba_codec *c, struct fap_stream *fs, char *err,
    size_t errlen)
{
	struct fap_frame	*fa, *fb, *f;
	size_t			 a = 0, b, i;
	int			 j, k;

	for (b = 1; b < fs->nframes; b++) {
		fb = &fs->frames[b];
		if (!fb->value[0])
			continue;
		fa = &fs->frames[a];
		if (b > a + 1 && !fba_run_ends(fa, fb))
			return err_set(err, errlen, "frames %zu..%zu: the mask "
			    "or a viseme changes over skipped frames", a, b);
		for (i = a + 1; i < b; i++)
			fba_rebuild_one(c, fa, fb, &fs->frames[i], a, b, i);
		a = b;
	}
	for (i = 0; i < fs->nframes; i++) {
		f = &fs->frames[i];
		f->value[0] = 0;
		if (!f->set[FAP_VISEME])
			memset(&f->viseme, 0, sizeof(f->viseme));
		if (!f->set[FAP_EXPRESSION])
			memset(&f->expression, 0, sizeof(f->expression));
		for (j = 3; j <= FAP_COUNT; j++) {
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

int
fba_decode(const void *buf, size_t len, struct fap_stream *fs, char *err,
    size_t errlen)
{
	const uint8_t		*p = buf;
	struct fba_codec	*c;
	int32_t			 q[FAP_COUNT + 1];
	size_t			 pos = 0, i;
	int			 rv = -1;

	memset(fs, 0, sizeof(*fs));
	if (len < 4 || !fba_sniff(buf, len))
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
	fba_models_init(&c->m);
	c->rc.dec = 1;
	c->rc.in = p + pos;
	c->rc.len = len - 4 - pos;
	c->rc.range = 0xffffffffu;
	if (fba_rc_byte(&c->rc) != 0) {
		err_set(err, errlen, "payload: bad first byte");
		goto done;
	}
	for (i = 0; i < 4; i++)
		c->rc.code = (c->rc.code << 8) | fba_rc_byte(&c->rc);
	for (i = 0; i < fs->nframes; i++) {
		memset(q, 0, sizeof(q));
		fba_sym_frame(c, i, &fs->frames[i], q, 0);
		if (fba_check_decoded(c, i, &fs->frames[i], q, err,
		    errlen) == -1)
			goto done;
	}
	if (c->rc.pos != c->rc.len) {
		err_set(err, errlen, "payload: %zu bytes left over",
		    c->rc.len - c->rc.pos);
		goto done;
	}
	rv = fba_rebuild(c, fs, err, errlen);
done:
	if (rv == -1)
		fap_stream_free(fs);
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
