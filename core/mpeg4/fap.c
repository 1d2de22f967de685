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
 * The 68 MPEG-4 FAPs (ISO/IEC 14496-2 Annex C, Table C-1) and the ASCII
 * .fap stream: an I/O-free reader and a writer into memory.
 */

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "fap.h"
#include "wbuf.h"

#define U	0		/* unidirectional */
#define B	1		/* bidirectional */
#define MNS	FAP_UNIT_MNS
#define MW	FAP_UNIT_MW
#define ENS	FAP_UNIT_ENS
#define ES	FAP_UNIT_ES
#define IRISD	FAP_UNIT_IRISD
#define AU	FAP_UNIT_AU

/* id, name, units, U/B, group, quantisation step, I-frame |min/max|. */
#define F(id, name, unit, dir, grp, step, qmax)				\
	{ id, name, unit, dir, grp, step, -(step) * (qmax), (step) * (qmax) }

/* ISO/IEC 14496-2 Table C-1, FAP definitions, group assignments and steps. */
static const struct fap_def fap_defs[FAP_COUNT + 1] = {
	{ 0, NULL, FAP_UNIT_NA, 0, 0, 0, 0, 0 },
	{ 1, "viseme", FAP_UNIT_NA, 0, 1, 1, 0, 0 },
	{ 2, "expression", FAP_UNIT_NA, 0, 1, 1, 0, 0 },
	F(3, "open_jaw", MNS, U, 2, 4, 1080),
	F(4, "lower_t_midlip", MNS, B, 2, 2, 600),
	F(5, "raise_b_midlip", MNS, B, 2, 2, 1860),
	F(6, "stretch_l_cornerlip", MW, B, 2, 2, 600),
	F(7, "stretch_r_cornerlip", MW, B, 2, 2, 600),
	F(8, "lower_t_lip_lm", MNS, B, 2, 2, 600),
	F(9, "lower_t_lip_rm", MNS, B, 2, 2, 600),
	F(10, "raise_b_lip_lm", MNS, B, 2, 2, 1860),
	F(11, "raise_b_lip_rm", MNS, B, 2, 2, 1860),
	F(12, "raise_l_cornerlip", MNS, B, 2, 2, 600),
	F(13, "raise_r_cornerlip", MNS, B, 2, 2, 600),
	F(14, "thrust_jaw", MNS, U, 2, 1, 600),
	F(15, "shift_jaw", MW, B, 2, 1, 1080),
	F(16, "push_b_lip", MNS, B, 2, 1, 1080),
	F(17, "push_t_lip", MNS, B, 2, 1, 1080),
	F(18, "depress_chin", MNS, B, 2, 1, 420),
	F(19, "close_t_l_eyelid", IRISD, B, 3, 1, 1080),
	F(20, "close_t_r_eyelid", IRISD, B, 3, 1, 1080),
	F(21, "close_b_l_eyelid", IRISD, B, 3, 1, 600),
	F(22, "close_b_r_eyelid", IRISD, B, 3, 1, 600),
	F(23, "yaw_l_eyeball", AU, B, 3, 128, 1200),
	F(24, "yaw_r_eyeball", AU, B, 3, 128, 1200),
	F(25, "pitch_l_eyeball", AU, B, 3, 128, 900),
	F(26, "pitch_r_eyeball", AU, B, 3, 128, 900),
	F(27, "thrust_l_eyeball", ES, B, 3, 1, 600),
	F(28, "thrust_r_eyeball", ES, B, 3, 1, 600),
	F(29, "dilate_l_pupil", IRISD, B, 3, 1, 420),
	F(30, "dilate_r_pupil", IRISD, B, 3, 1, 420),
	F(31, "raise_l_i_eyebrow", ENS, B, 4, 2, 900),
	F(32, "raise_r_i_eyebrow", ENS, B, 4, 2, 900),
	F(33, "raise_l_m_eyebrow", ENS, B, 4, 2, 900),
	F(34, "raise_r_m_eyebrow", ENS, B, 4, 2, 900),
	F(35, "raise_l_o_eyebrow", ENS, B, 4, 2, 900),
	F(36, "raise_r_o_eyebrow", ENS, B, 4, 2, 900),
	F(37, "squeeze_l_eyebrow", ES, B, 4, 1, 900),
	F(38, "squeeze_r_eyebrow", ES, B, 4, 1, 900),
	F(39, "puff_l_cheek", ES, B, 5, 2, 900),
	F(40, "puff_r_cheek", ES, B, 5, 2, 900),
	F(41, "lift_l_cheek", ENS, U, 5, 2, 600),
	F(42, "lift_r_cheek", ENS, U, 5, 2, 600),
	F(43, "shift_tongue_tip", MW, B, 6, 1, 1080),
	F(44, "raise_tongue_tip", MNS, B, 6, 1, 1080),
	F(45, "thrust_tongue_tip", MW, B, 6, 1, 1080),
	F(46, "raise_tongue", MNS, B, 6, 1, 1080),
	F(47, "tongue_roll", AU, U, 6, 512, 300),
	F(48, "head_pitch", AU, B, 7, 170, 1860),
	F(49, "head_yaw", AU, B, 7, 170, 1860),
	F(50, "head_roll", AU, B, 7, 170, 1860),
	F(51, "lower_t_midlip_o", MNS, B, 8, 2, 600),
	F(52, "raise_b_midlip_o", MNS, B, 8, 2, 1860),
	F(53, "stretch_l_cornerlip_o", MW, B, 8, 2, 600),
	F(54, "stretch_r_cornerlip_o", MW, B, 8, 2, 600),
	F(55, "lower_t_lip_lm_o", MNS, B, 8, 2, 600),
	F(56, "lower_t_lip_rm_o", MNS, B, 8, 2, 600),
	F(57, "raise_b_lip_lm_o", MNS, B, 8, 2, 1860),
	F(58, "raise_b_lip_rm_o", MNS, B, 8, 2, 1860),
	F(59, "raise_l_cornerlip_o", MNS, B, 8, 2, 600),
	F(60, "raise_r_cornerlip_o", MNS, B, 8, 2, 600),
	F(61, "stretch_l_nose", ENS, B, 9, 1, 540),
	F(62, "stretch_r_nose", ENS, B, 9, 1, 540),
	F(63, "raise_nose", ENS, B, 9, 1, 680),
	F(64, "bend_nose", ENS, B, 9, 1, 900),
	F(65, "raise_l_ear", ENS, B, 10, 1, 900),
	F(66, "raise_r_ear", ENS, B, 10, 1, 900),
	F(67, "pull_l_ear", ENS, B, 10, 1, 900),
	F(68, "pull_r_ear", ENS, B, 10, 1, 900),
};

/* The shortest frame: a mask word of 68 digits, "\n0\n". */
#define FAP_FILE_MIN_FRAME	(FAP_COUNT + 3)
/* Most values on a data line: 4 + 6 + 66, and the frame number. */
#define FAP_FILE_MAX_TOKENS	(4 + 6 + (FAP_COUNT - 2) + 1)

const struct fap_def *
fap_def(int id)
{
	if (id < 1 || id > FAP_COUNT)
		return NULL;
	return &fap_defs[id];
}

int
fap_lookup(const char *name)
{
	int	i;

	for (i = 1; i <= FAP_COUNT; i++)
		if (strcmp(fap_defs[i].name, name) == 0)
			return i;
	return 0;
}

const char *
fap_unit_name(int unit)
{
	static const char *const names[] = {
		"na", "MNS", "MW", "ENS", "ES", "IRISD", "AU"
	};

	if (unit < 0 || unit > FAP_UNIT_AU)
		return "?";
	return names[unit];
}

void
fap_frame_clear(struct fap_frame *f)
{
	memset(f, 0, sizeof(*f));
}

size_t
fap_frame_nvalues(const struct fap_frame *f)
{
	size_t	n = 0;
	int	i;

	for (i = 1; i <= FAP_COUNT; i++) {
		if (!f->set[i])
			continue;
		n += i == FAP_VISEME ? 4 : i == FAP_EXPRESSION ? 6 : 1;
	}
	return n;
}

static int
fap_in(long v, long lo, long hi)
{
	return v >= lo && v <= hi;
}

/* Both values of a pair (select1/2, intensity1/2, ...) in 0..hi. */
static int
fap_pair_in(long a, long b, long hi)
{
	return fap_in(a, 0, hi) && fap_in(b, 0, hi);
}

int
fap_frame_check(const struct fap_frame *f, char *err, size_t errlen)
{
	const struct fap_viseme		*v = &f->viseme;
	const struct fap_expression	*e = &f->expression;
	int				 i;

	/* Table C-5 (visemes 0..14) and Table C-3 (expressions 0..6). */
	if (f->set[FAP_VISEME]) {
		if (!fap_pair_in(v->select1, v->select2, FAP_VISEMES - 1))
			return err_set(err, errlen, "FAP 1 (viseme): "
			    "viseme_select %d/%d out of range 0..%d",
			    v->select1, v->select2, FAP_VISEMES - 1);
		if (!fap_in(v->blend, 0, FAP_BLEND_MAX))
			return err_set(err, errlen, "FAP 1 (viseme): "
			    "viseme_blend %d out of range 0..%d", v->blend,
			    FAP_BLEND_MAX);
		if (!fap_in(v->def, 0, 1))
			return err_set(err, errlen, "FAP 1 (viseme): "
			    "viseme_def %d is not 0 or 1", v->def);
	}
	if (f->set[FAP_EXPRESSION]) {
		if (!fap_pair_in(e->select1, e->select2, FAP_EXPRESSIONS - 1))
			return err_set(err, errlen, "FAP 2 (expression): "
			    "expression_select %d/%d out of range 0..%d",
			    e->select1, e->select2, FAP_EXPRESSIONS - 1);
		if (!fap_pair_in(e->intensity1, e->intensity2, FAP_BLEND_MAX))
			return err_set(err, errlen, "FAP 2 (expression): "
			    "expression_intensity %d/%d out of range 0..%d",
			    e->intensity1, e->intensity2, FAP_BLEND_MAX);
		if (!fap_pair_in(e->init_face, e->def, 1))
			return err_set(err, errlen, "FAP 2 (expression): "
			    "init_face/expression_def %d/%d not 0 or 1",
			    e->init_face, e->def);
	}
	for (i = 3; i <= FAP_COUNT; i++) {
		if (f->set[i] > 1)
			return err_set(err, errlen, "FAP %d (%s): mask "
			    "value %d is not 0 or 1", i, fap_defs[i].name,
			    f->set[i]);
		if (f->set[i] && !fap_in(f->value[i], fap_defs[i].min,
		    fap_defs[i].max))
			return err_set(err, errlen, "FAP %d (%s): value "
			    "%ld out of range %ld..%ld", i, fap_defs[i].name,
			    (long)f->value[i], (long)fap_defs[i].min,
			    (long)fap_defs[i].max);
	}
	return 0;
}

int
fap_stream_init(struct fap_stream *fs, const char *name, double fps,
    size_t nframes, char *err, size_t errlen)
{
	size_t	i;

	memset(fs, 0, sizeof(*fs));
	if (name == NULL)
		name = "livemail";
	if (strlen(name) >= sizeof(fs->name))
		return err_set(err, errlen, "stream name longer than %d "
		    "bytes", FAP_FILE_NAME_MAX - 1);
	if (!(fps >= FAP_FILE_MIN_FPS && fps <= FAP_FILE_MAX_FPS))
		return err_set(err, errlen, "frame rate out of range "
		    "[%g, %d]", FAP_FILE_MIN_FPS, FAP_FILE_MAX_FPS);
	if (nframes < 1 || nframes > FAP_FILE_MAX_FRAMES)
		return err_set(err, errlen, "%zu frames, not 1..%d",
		    nframes, FAP_FILE_MAX_FRAMES);
	if ((fs->frames = calloc(nframes, sizeof(*fs->frames))) == NULL)
		return err_set(err, errlen, "out of memory for %zu frames",
		    nframes);
	for (i = 0; i < nframes; i++)
		fap_frame_clear(&fs->frames[i]);
	snprintf(fs->name, sizeof(fs->name), "%s", name);
	fs->fps = fps;
	fs->nframes = nframes;
	return 0;
}

void
fap_stream_free(struct fap_stream *fs)
{
	free(fs->frames);
	memset(fs, 0, sizeof(*fs));
}

/* The reader's position: the bytes, where the next line starts, its number. */
struct fap_reader {
	const char	*buf;
	size_t		 len;
	size_t		 pos;
	unsigned long	 line;
	char		*err;
	size_t		 errlen;
};

static int __attribute__((format(printf, 2, 3)))
fap_rerror(struct fap_reader *r, const char *fmt, ...)
{
	va_list	ap;

	err_set(r->err, r->errlen, "line %lu: ", r->line);
	va_start(ap, fmt);
	err_vcat(r->err, r->errlen, fmt, ap);
	va_end(ap);
	return -1;
}

static int
fap_space(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/*
 * The next line that is neither blank nor a comment, split into at most
 * max words (pointers into the buffer, with lengths). 1 with a line, 0 at
 * the end, -1 on an error.
 */
static int
fap_next_line(struct fap_reader *r, const char **tok, size_t *toklen,
    size_t max, size_t *ntok)
{
	const char	*p, *end, *nl;
	size_t		 n;

	while (r->pos < r->len) {
		p = r->buf + r->pos;
		nl = memchr(p, '\n', r->len - r->pos);
		end = nl != NULL ? nl : r->buf + r->len;
		r->line++;
		r->pos = (size_t)(end - r->buf) + (nl != NULL);
		if ((size_t)(end - p) > FAP_FILE_MAX_LINE)
			return fap_rerror(r, "longer than %d bytes",
			    FAP_FILE_MAX_LINE);
		if (memchr(p, '\0', (size_t)(end - p)) != NULL)
			return fap_rerror(r, "NUL byte: not a text file");
		while (p < end && fap_space((unsigned char)*p))
			p++;
		if (p == end || *p == '#')
			continue;
		n = 0;
		while (p < end) {
			if (n == max)
				return fap_rerror(r, "more than %zu values",
				    max - 1);
			tok[n] = p;
			while (p < end && !fap_space((unsigned char)*p))
				p++;
			toklen[n] = (size_t)(p - tok[n]);
			n++;
			while (p < end && fap_space((unsigned char)*p))
				p++;
		}
		*ntok = n;
		return 1;
	}
	return 0;
}

/*
 * A decimal number: optional sign, digits, optional fraction; rounded
 * half away from zero into *v. Locale-free on purpose (strtod follows
 * LC_NUMERIC). frac says whether a fraction is allowed.
 */
static int
fap_number(const char *s, size_t len, int frac, long *v)
{
	size_t	i = 0, digits = 0;
	long	n = 0;
	int	neg = 0, up = 0;

	if (i < len && (s[i] == '-' || s[i] == '+'))
		neg = s[i++] == '-';
	for (; i < len && s[i] >= '0' && s[i] <= '9'; i++) {
		if (++digits > 9)
			return -1;
		n = n * 10 + (s[i] - '0');
	}
	if (i < len && s[i] == '.' && frac) {
		i++;
		if (i < len && s[i] >= '0' && s[i] <= '9') {
			up = s[i] >= '5';
			digits++;
		}
		while (i < len && s[i] >= '0' && s[i] <= '9')
			i++;
	}
	if (digits == 0 || i != len)
		return -1;
	n += up;
	*v = neg ? -n : n;
	return 0;
}

/* Frame rate: a positive decimal, e.g. 25 or 12.5, kept as a double. */
static int
fap_fps(const char *s, size_t len, double *fps)
{
	double	v = 0, scale = 1;
	size_t	i = 0, digits = 0;

	for (; i < len && s[i] >= '0' && s[i] <= '9'; i++, digits++)
		if (digits < 6)
			v = v * 10 + (s[i] - '0');
		else
			return -1;
	if (i < len && s[i] == '.')
		for (i++; i < len && s[i] >= '0' && s[i] <= '9'; i++) {
			scale /= 10;
			v += (s[i] - '0') * scale;
			digits++;
		}
	if (digits == 0 || i != len || !(v >= FAP_FILE_MIN_FPS &&
	    v <= FAP_FILE_MAX_FPS))
		return -1;
	*fps = v;
	return 0;
}

static int
fap_parse_header(struct fap_reader *r, struct fap_stream *fs, size_t *n)
{
	const char	*tok[FAP_FILE_MAX_TOKENS];
	size_t		 tlen[FAP_FILE_MAX_TOKENS], ntok;
	long		 v;
	int		 rv;

	if ((rv = fap_next_line(r, tok, tlen, FAP_FILE_MAX_TOKENS,
	    &ntok)) <= 0)
		return rv == 0 ? fap_rerror(r, "no header line "
		    "\"2.1 <name> <fps> <nframes>\"") : -1;
	if (ntok != 4)
		return fap_rerror(r, "header has %zu words, expected 4: "
		    "2.1 <name> <fps> <nframes>", ntok);
	if (tlen[0] != strlen(FAP_FILE_VERSION) ||
	    memcmp(tok[0], FAP_FILE_VERSION, tlen[0]) != 0)
		return fap_rerror(r, "version \"%.*s\" is not %s",
		    (int)(tlen[0] > 16 ? 16 : tlen[0]), tok[0],
		    FAP_FILE_VERSION);
	if (tlen[1] >= sizeof(fs->name))
		return fap_rerror(r, "name longer than %d bytes",
		    FAP_FILE_NAME_MAX - 1);
	memcpy(fs->name, tok[1], tlen[1]);
	fs->name[tlen[1]] = '\0';
	if (fap_fps(tok[2], tlen[2], &fs->fps) == -1)
		return fap_rerror(r, "frame rate \"%.*s\" is not a number in "
		    "[%g, %d]", (int)(tlen[2] > 16 ? 16 : tlen[2]), tok[2],
		    FAP_FILE_MIN_FPS, FAP_FILE_MAX_FPS);
	if (fap_number(tok[3], tlen[3], 0, &v) == -1 || v < 1 ||
	    v > FAP_FILE_MAX_FRAMES)
		return fap_rerror(r, "frame count \"%.*s\" is not 1..%d",
		    (int)(tlen[3] > 16 ? 16 : tlen[3]), tok[3],
		    FAP_FILE_MAX_FRAMES);
	/* Before allocating: can the rest of the file hold that many? */
	if ((size_t)v > (r->len - r->pos) / FAP_FILE_MIN_FRAME + 1)
		return fap_rerror(r, "header says %ld frames, the %zu bytes "
		    "after it cannot hold them", v, r->len - r->pos);
	*n = (size_t)v;
	return 0;
}

static int
fap_parse_mask(struct fap_reader *r, const char **tok, const size_t *tlen,
    size_t ntok, struct fap_frame *f)
{
	size_t	i;
	char	c;

	/* 68 words "0"/"1", or one word of 68 digits. */
	if (ntok == 1 && tlen[0] == FAP_COUNT) {
		for (i = 0; i < FAP_COUNT; i++) {
			if ((c = tok[0][i]) != '0' && c != '1')
				return fap_rerror(r, "mask digit %zu is "
				    "\"%c\", not 0 or 1", i + 1, c);
			f->set[i + 1] = c == '1';
		}
		return 0;
	}
	if (ntok != FAP_COUNT)
		return fap_rerror(r, "mask has %zu values, expected %d",
		    ntok, FAP_COUNT);
	for (i = 0; i < FAP_COUNT; i++) {
		if (tlen[i] != 1 || (tok[i][0] != '0' && tok[i][0] != '1'))
			return fap_rerror(r, "mask value %zu (FAP %zu) is "
			    "\"%.*s\", not 0 or 1", i + 1, i + 1,
			    (int)(tlen[i] > 16 ? 16 : tlen[i]), tok[i]);
		f->set[i + 1] = tok[i][0] == '1';
	}
	return 0;
}

static int
fap_parse_data(struct fap_reader *r, const char **tok, const size_t *tlen,
    size_t ntok, size_t frame, struct fap_frame *f)
{
	int	*hl[6];
	size_t	 i, k = 1, want, nhl, j;
	long	 v;
	char	 why[160];

	want = fap_frame_nvalues(f);
	if (fap_number(tok[0], tlen[0], 0, &v) == -1 || v < 0)
		return fap_rerror(r, "frame number \"%.*s\" is not a number",
		    (int)(tlen[0] > 16 ? 16 : tlen[0]), tok[0]);
	if ((size_t)v != frame)
		return fap_rerror(r, "frame number %ld, expected %zu", v,
		    frame);
	if (ntok - 1 != want)
		return fap_rerror(r, "frame %zu has %zu values, its mask asks "
		    "for %zu", frame, ntok - 1, want);
	for (i = 1; i <= FAP_COUNT; i++) {
		if (!f->set[i])
			continue;
		nhl = 0;
		if (i == FAP_VISEME) {
			hl[0] = &f->viseme.select1;
			hl[1] = &f->viseme.select2;
			hl[2] = &f->viseme.blend;
			hl[3] = &f->viseme.def;
			nhl = 4;
		} else if (i == FAP_EXPRESSION) {
			hl[0] = &f->expression.select1;
			hl[1] = &f->expression.intensity1;
			hl[2] = &f->expression.select2;
			hl[3] = &f->expression.intensity2;
			hl[4] = &f->expression.init_face;
			hl[5] = &f->expression.def;
			nhl = 6;
		}
		for (j = 0; j < nhl; j++, k++) {
			if (fap_number(tok[k], tlen[k], 0, &v) == -1 ||
			    v < -1000 || v > 1000)
				return fap_rerror(r, "FAP %zu (%s): \"%.*s\" "
				    "is not a small integer", i,
				    fap_defs[i].name,
				    (int)(tlen[k] > 16 ? 16 : tlen[k]), tok[k]);
			*hl[j] = (int)v;
		}
		if (nhl > 0)
			continue;
		if (fap_number(tok[k], tlen[k], 1, &v) == -1)
			return fap_rerror(r, "FAP %zu (%s): \"%.*s\" is not a "
			    "number", i, fap_defs[i].name,
			    (int)(tlen[k] > 16 ? 16 : tlen[k]), tok[k]);
		if (v < fap_defs[i].min || v > fap_defs[i].max)
			return fap_rerror(r, "FAP %zu (%s): value %ld out of "
			    "range %ld..%ld", i, fap_defs[i].name, v,
			    (long)fap_defs[i].min, (long)fap_defs[i].max);
		f->value[i] = (int32_t)v;
		k++;
	}
	if (fap_frame_check(f, why, sizeof(why)) == -1)
		return fap_rerror(r, "%s", why);
	return 0;
}

int
fap_file_parse(const void *buf, size_t len, struct fap_stream *fs,
    char *err, size_t errlen)
{
	struct fap_reader	 r;
	const char		*tok[FAP_FILE_MAX_TOKENS];
	size_t			 tlen[FAP_FILE_MAX_TOKENS], ntok, n = 0;
	size_t			 frame = 0;
	int			 rv;

	memset(fs, 0, sizeof(*fs));
	memset(&r, 0, sizeof(r));
	r.buf = buf;
	r.len = len;
	r.err = err;
	r.errlen = errlen;
	if (err != NULL && errlen > 0)
		err[0] = '\0';
	if (fap_parse_header(&r, fs, &n) == -1)
		goto fail;
	if ((fs->frames = calloc(n, sizeof(*fs->frames))) == NULL) {
		fap_rerror(&r, "out of memory for %zu frames", n);
		goto fail;
	}
	fs->nframes = n;
	for (;;) {
		rv = fap_next_line(&r, tok, tlen, FAP_FILE_MAX_TOKENS, &ntok);
		if (rv == -1)
			goto fail;
		if (rv == 0)
			break;
		if (frame == n) {
			fap_rerror(&r, "more frames than the header's %zu", n);
			goto fail;
		}
		if (fap_parse_mask(&r, tok, tlen, ntok, &fs->frames[frame]) ==
		    -1)
			goto fail;
		rv = fap_next_line(&r, tok, tlen, FAP_FILE_MAX_TOKENS, &ntok);
		if (rv == -1)
			goto fail;
		if (rv == 0) {
			fap_rerror(&r, "frame %zu: mask without a data line",
			    frame);
			goto fail;
		}
		if (fap_parse_data(&r, tok, tlen, ntok, frame,
		    &fs->frames[frame]) == -1)
			goto fail;
		frame++;
	}
	if (frame != n) {
		fap_rerror(&r, "header says %zu frames, the file has %zu", n,
		    frame);
		goto fail;
	}
	return 0;
fail:
	fap_stream_free(fs);
	return -1;
}

int
fap_file_write(const struct fap_stream *fs, char **out, size_t *outlen,
    char *err, size_t errlen)
{
	const struct fap_frame	*f;
	struct wbuf		 b;
	char			 why[160];
	size_t			 i, len;
	const char		*p;
	int			 k;

	*out = NULL;
	*outlen = 0;
	if (fs->name[0] == '\0')
		return err_set(err, errlen, "stream without a name");
	for (p = fs->name; *p != '\0'; p++)
		if (fap_space((unsigned char)*p) || *p == '\n')
			return err_set(err, errlen, "stream name \"%s\" "
			    "holds white space", fs->name);
	if (fs->nframes < 1 || fs->nframes > FAP_FILE_MAX_FRAMES ||
	    !(fs->fps >= FAP_FILE_MIN_FPS && fs->fps <= FAP_FILE_MAX_FPS))
		return err_set(err, errlen, "%zu frames at %g fps: not "
		    "1..%d frames at [%g, %d] fps", fs->nframes, fs->fps,
		    FAP_FILE_MAX_FRAMES, FAP_FILE_MIN_FPS, FAP_FILE_MAX_FPS);
	for (i = 0; i < fs->nframes; i++)
		if (fap_frame_check(&fs->frames[i], why, sizeof(why)) == -1)
			return err_set(err, errlen, "frame %zu: %s", i, why);

	wbuf_init(&b);
	wbuf_addstr(&b, FAP_FILE_VERSION " ");
	wbuf_addstr(&b, fs->name);
	wbuf_addc(&b, ' ');
	wbuf_fixed(&b, fs->fps, 3);
	wbuf_addc(&b, ' ');
	wbuf_uint(&b, fs->nframes);
	wbuf_addc(&b, '\n');
	for (i = 0; i < fs->nframes; i++) {
		f = &fs->frames[i];
		for (k = 1; k <= FAP_COUNT; k++) {
			wbuf_addc(&b, f->set[k] ? '1' : '0');
			wbuf_addc(&b, k == FAP_COUNT ? '\n' : ' ');
		}
		wbuf_uint(&b, i);
		if (f->set[FAP_VISEME])
			wbuf_printf(&b, " %d %d %d %d", f->viseme.select1,
			    f->viseme.select2, f->viseme.blend, f->viseme.def);
		if (f->set[FAP_EXPRESSION])
			wbuf_printf(&b, " %d %d %d %d %d %d",
			    f->expression.select1, f->expression.intensity1,
			    f->expression.select2, f->expression.intensity2,
			    f->expression.init_face, f->expression.def);
		for (k = 3; k <= FAP_COUNT; k++)
			if (f->set[k]) {
				wbuf_addc(&b, ' ');
				wbuf_int(&b, f->value[k]);
			}
		wbuf_addc(&b, '\n');
	}
	if (wbuf_failed(&b)) {
		wbuf_free(&b);
		return err_set(err, errlen, "out of memory writing %zu "
		    "frames", fs->nframes);
	}
	*out = (char *)wbuf_take(&b, &len);
	*outlen = len;
	return 0;
}
