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
 * Phoneme to viseme: espeak-ng 1.51's English phoneme tables (en and its
 * dialects en-us, en-sc, en-rp, en-n, en-wm, en-wi, en-us-nyc, with the
 * base1 consonants they inherit) mapped onto ISO/IEC 14496-2 Table C-5.
 */

#include <string.h>

#include "viseme.h"

#define V	VISEME_F_VOWEL
#define R	(VISEME_F_VOWEL | VISEME_F_ROUNDED)
#define BI	VISEME_F_BILABIAL
#define LD	VISEME_F_LABIODENTAL
#define LF	VISEME_F_LIPFREE
#define P	VISEME_F_PAUSE
#define M	VISEME_F_MARK

struct viseme_entry {
	const char	*ph;
	int		 v[VISEME_TARGETS];
	int		 n;
	int		 flags;
};

/*
 * Diphthongs carry their targets in time order (aI: open then spread);
 * Table C-5's own examples are p/b/m, f/v, T/D, t/d, k/g, tS/dZ/S, s/z,
 * n/l, r, A:, e, I, Q, U. Where the table is silent: ŋ and the glottal
 * and velar sounds look like k/g; j and the palatal glide ";" like I;
 * w like U (rounded); the syllabic consonants like their consonant.
 */
static const struct viseme_entry viseme_table[] = {
	/* pauses: the mouth returns towards rest */
	{ "_", { 0 }, 0, P },
	{ "_:", { 0 }, 0, P },
	{ "_::", { 0 }, 0, P },
	{ "_!", { 0 }, 0, P },
	{ "_|", { 0 }, 0, P },
	{ "_^_", { 0 }, 0, P },
	{ "_X1", { 0 }, 0, P },
	{ "_;_", { 0 }, 0, P },
	{ "||", { 0 }, 0, P },
	/* stress, length and syllable marks, virtual phonemes */
	{ "'", { 0 }, 0, M },
	{ "''", { 0 }, 0, M },
	{ "'!", { 0 }, 0, M },
	{ ",", { 0 }, 0, M },
	{ ",,", { 0 }, 0, M },
	{ "%", { 0 }, 0, M },
	{ "%%", { 0 }, 0, M },
	{ "=", { 0 }, 0, M },
	{ "1", { 0 }, 0, M },		/* default tone */
	{ ":", { 0 }, 0, M },
	{ "-", { 0 }, 0, M },
	{ "#@", { 0 }, 0, M },
	{ "#a", { 0 }, 0, M },
	{ "#e", { 0 }, 0, M },
	{ "#i", { 0 }, 0, M },
	{ "#o", { 0 }, 0, M },
	{ "#u", { 0 }, 0, M },

	/* 1 PP: bilabials */
	{ "p", { VISEME_PP }, 1, BI },
	{ "b", { VISEME_PP }, 1, BI },
	{ "m", { VISEME_PP }, 1, BI },
	{ "m-", { VISEME_PP }, 1, BI },
	{ "B", { VISEME_PP }, 1, BI },
	/* 2 FF: labiodentals */
	{ "f", { VISEME_FF }, 1, LD },
	{ "v", { VISEME_FF }, 1, LD },
	{ "v#", { VISEME_FF }, 1, LD },
	/* 3 TH: dentals */
	{ "T", { VISEME_TH }, 1, LF },
	{ "D", { VISEME_TH }, 1, LF },
	{ "t[", { VISEME_TH }, 1, LF },
	{ "d[", { VISEME_TH }, 1, LF },
	/* 4 DD: alveolar stops and flaps */
	{ "t", { VISEME_DD }, 1, LF },
	{ "d", { VISEME_DD }, 1, LF },
	{ "t#", { VISEME_DD }, 1, LF },
	{ "t2", { VISEME_DD }, 1, LF },
	{ "d#", { VISEME_DD }, 1, LF },
	{ "*", { VISEME_DD }, 1, LF },
	/* 5 kk: velars, uvulars, glottals, palatal stops, ŋ */
	{ "k", { VISEME_KK }, 1, LF },
	{ "g", { VISEME_KK }, 1, LF },
	{ "x", { VISEME_KK }, 1, LF },
	{ "X", { VISEME_KK }, 1, LF },
	{ "q", { VISEME_KK }, 1, LF },
	{ "Q", { VISEME_KK }, 1, LF },
	{ "Q^", { VISEME_KK }, 1, LF },
	{ "Q\"", { VISEME_KK }, 1, LF },
	{ "c", { VISEME_KK }, 1, LF },
	{ "J", { VISEME_KK }, 1, LF },
	{ "N", { VISEME_KK }, 1, LF },
	{ "N-", { VISEME_KK }, 1, LF },
	{ "h", { VISEME_KK }, 1, LF },
	{ "?", { VISEME_KK }, 1, LF },
	{ "#X1", { VISEME_KK }, 1, LF },
	/* 6 CH: postalveolars and retroflex sibilants */
	{ "tS", { VISEME_CH }, 1, 0 },
	{ "dZ", { VISEME_CH }, 1, 0 },
	{ "S", { VISEME_CH }, 1, 0 },
	{ "Z", { VISEME_CH }, 1, 0 },
	{ "tS;", { VISEME_CH }, 1, 0 },
	{ "dZ;", { VISEME_CH }, 1, 0 },
	{ "S;", { VISEME_CH }, 1, 0 },
	{ "Z;", { VISEME_CH }, 1, 0 },
	{ "s.", { VISEME_CH }, 1, 0 },
	{ "z.", { VISEME_CH }, 1, 0 },
	/* 7 SS: alveolar and palatal fricatives */
	{ "s", { VISEME_SS }, 1, LF },
	{ "z", { VISEME_SS }, 1, LF },
	{ "z#", { VISEME_SS }, 1, LF },
	{ "z/2", { VISEME_SS }, 1, LF },
	{ "s;", { VISEME_SS }, 1, LF },
	{ "z;", { VISEME_SS }, 1, LF },
	{ "C", { VISEME_SS }, 1, LF },
	{ "J^", { VISEME_SS }, 1, LF },
	/* 8 nn: n and the laterals */
	{ "n", { VISEME_NN }, 1, LF },
	{ "n-", { VISEME_NN }, 1, LF },
	{ "n.", { VISEME_NN }, 1, LF },
	{ "n^", { VISEME_NN }, 1, LF },
	{ "l", { VISEME_NN }, 1, LF },
	{ "l-", { VISEME_NN }, 1, LF },
	{ "l/", { VISEME_NN }, 1, LF },
	{ "l/2", { VISEME_NN }, 1, LF },
	{ "l/3", { VISEME_NN }, 1, LF },
	{ "l^", { VISEME_NN }, 1, LF },
	{ "l.", { VISEME_NN }, 1, LF },
	{ "l#", { VISEME_NN }, 1, LF },
	{ "L", { VISEME_NN }, 1, LF },
	{ "L/", { VISEME_NN }, 1, LF },
	/* 9 RR: rhotics */
	{ "r", { VISEME_RR }, 1, 0 },
	{ "r-", { VISEME_RR }, 1, 0 },
	{ "r/", { VISEME_RR }, 1, 0 },
	{ "r.", { VISEME_RR }, 1, 0 },
	{ "r\"", { VISEME_RR }, 1, 0 },
	{ "R", { VISEME_RR }, 1, 0 },
	{ "R2", { VISEME_RR }, 1, 0 },
	{ "R3", { VISEME_RR }, 1, 0 },
	{ "**", { VISEME_RR }, 1, 0 },
	/* glides */
	{ "j", { VISEME_IH }, 1, LF },
	{ ";", { VISEME_IH }, 1, LF },
	{ "w", { VISEME_OU }, 1, VISEME_F_ROUNDED },
	{ "w#", { VISEME_OU }, 1, VISEME_F_ROUNDED },

	/* 10 aa: open vowels, and strut */
	{ "a", { VISEME_AA }, 1, V },
	{ "a#", { VISEME_AA }, 1, V },
	{ "a#2", { VISEME_AA }, 1, V },
	{ "a2", { VISEME_AA }, 1, V },
	{ "a/", { VISEME_AA }, 1, V },
	{ "aa", { VISEME_AA }, 1, V },
	{ "A:", { VISEME_AA }, 1, V },
	{ "A@", { VISEME_AA }, 1, V },
	{ "A#", { VISEME_AA }, 1, V },
	{ "A~", { VISEME_AA }, 1, V },
	{ "V", { VISEME_AA }, 1, V },
	{ "VR", { VISEME_AA }, 1, V },
	/* 11 E: mid vowels, schwa, nurse */
	{ "E", { VISEME_E }, 1, V },
	{ "E#", { VISEME_E }, 1, V },
	{ "E2", { VISEME_E }, 1, V },
	{ "e", { VISEME_E }, 1, V },
	{ "e:", { VISEME_E }, 1, V },
	{ "e#", { VISEME_E }, 1, V },
	{ "e@", { VISEME_E }, 1, V },
	{ "@", { VISEME_E }, 1, V },
	{ "@-", { VISEME_E }, 1, V },
	{ "@2", { VISEME_E }, 1, V },
	{ "@5", { VISEME_E }, 1, V },
	{ "@#", { VISEME_E }, 1, V },
	{ "3", { VISEME_E }, 1, V },
	{ "3:", { VISEME_E }, 1, V },
	{ "@L", { VISEME_E, VISEME_NN }, 2, V },
	{ "eI", { VISEME_E, VISEME_IH }, 2, V },
	/* 12 ih: close front vowels */
	{ "I", { VISEME_IH }, 1, V },
	{ "I2", { VISEME_IH }, 1, V },
	{ "I#", { VISEME_IH }, 1, V },
	{ "I2#", { VISEME_IH }, 1, V },
	{ "IR", { VISEME_IH }, 1, V },
	{ "i", { VISEME_IH }, 1, V },
	{ "i:", { VISEME_IH }, 1, V },
	{ "i@", { VISEME_IH, VISEME_E }, 2, V },
	{ "i@3", { VISEME_IH, VISEME_E }, 2, V },
	/* 13 oh: rounded open and mid back vowels */
	{ "0", { VISEME_OH }, 1, R },
	{ "0#", { VISEME_OH }, 1, R },
	{ "02", { VISEME_OH }, 1, R },
	{ "O", { VISEME_OH }, 1, R },
	{ "O:", { VISEME_OH }, 1, R },
	{ "O@", { VISEME_OH }, 1, R },
	{ "O2", { VISEME_OH }, 1, R },
	{ "O~", { VISEME_OH }, 1, R },
	{ "o", { VISEME_OH }, 1, R },
	{ "o:", { VISEME_OH }, 1, R },
	{ "o@", { VISEME_OH }, 1, R },
	{ "oU", { VISEME_OH, VISEME_OU }, 2, R },
	{ "oU#", { VISEME_OH, VISEME_OU }, 2, R },
	{ "OI", { VISEME_OH, VISEME_IH }, 2, R },
	/* 14 ou: close rounded vowels */
	{ "u", { VISEME_OU }, 1, R },
	{ "u:", { VISEME_OU }, 1, R },
	{ "U", { VISEME_OU }, 1, R },
	{ "U@", { VISEME_OU, VISEME_E }, 2, R },
	/* diphthongs from an open start */
	{ "aI", { VISEME_AA, VISEME_IH }, 2, V },
	{ "aI2", { VISEME_AA, VISEME_IH }, 2, V },
	{ "aI@", { VISEME_AA, VISEME_IH, VISEME_E }, 3, V },
	{ "aI3", { VISEME_AA, VISEME_IH, VISEME_E }, 3, V },
	{ "aU", { VISEME_AA, VISEME_OU }, 2, V },
	{ "aU@", { VISEME_AA, VISEME_OU, VISEME_E }, 3, V },
};

#define VISEME_NTABLE	(sizeof(viseme_table) / sizeof(viseme_table[0]))

static const char *const viseme_names[VISEME_COUNT] = {
	"none", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR",
	"aa", "E", "ih", "oh", "ou"
};

const char *
viseme_name(int v)
{
	if (v < 0 || v >= VISEME_COUNT)
		return "?";
	return viseme_names[v];
}

const char *
viseme_table_phoneme(int n)
{
	if (n < 0 || (size_t)n >= VISEME_NTABLE)
		return NULL;
	return viseme_table[n].ph;
}

/* The viseme a vowel letter stands for (Kirshenbaum-like ASCII), or -1. */
static int
viseme_vowel_letter(int c, int *rounded)
{
	*rounded = 0;
	switch (c) {
	case 'a': case 'A': case '&': case 'V': case '6':
		return VISEME_AA;
	case 'e': case 'E': case '@': case '3':
		return VISEME_E;
	case 'i': case 'I':
		return VISEME_IH;
	case 'o': case 'O': case '0': case 'Y': case 'W': case '8': case '9':
		*rounded = 1;
		return VISEME_OH;
	case 'u': case 'U': case 'y':
		*rounded = 1;
		return VISEME_OU;
	}
	return -1;
}

/*
 * The consonant a mnemonic starts with, by place of articulation:
 * lips, lip and teeth, teeth, ridge, palate, velum. -1 if unknown.
 */
static int
viseme_consonant(const char *s, int *flags)
{
	*flags = LF;
	if ((s[0] == 't' || s[0] == 'd') && (s[1] == 'S' || s[1] == 'Z')) {
		*flags = 0;
		return VISEME_CH;
	}
	if ((s[0] == 't' || s[0] == 'd') && (s[1] == 's' || s[1] == 'z'))
		return VISEME_SS;
	if (s[0] == 'p' && s[1] == 'f') {
		*flags = LD;
		return VISEME_FF;
	}
	switch (s[0]) {
	case 'p': case 'b': case 'm': case 'B':
		*flags = BI;
		return VISEME_PP;
	case 'f': case 'v': case 'F':
		*flags = LD;
		return VISEME_FF;
	case 'T': case 'D':
		return VISEME_TH;
	case 't': case 'd': case '*':
		return VISEME_DD;
	case 'k': case 'g': case 'x': case 'X': case 'q': case 'Q':
	case 'G': case 'c': case 'J': case 'N': case 'h': case 'H':
	case '?': case 'K':
		return VISEME_KK;
	case 'S': case 'Z':
		*flags = 0;
		return VISEME_CH;
	case 's': case 'z': case 'C':
		return VISEME_SS;
	case 'n': case 'l': case 'L':
		return VISEME_NN;
	case 'r': case 'R':
		*flags = 0;
		return VISEME_RR;
	case 'j': case ';':
		return VISEME_IH;
	case 'w':
		*flags = VISEME_F_ROUNDED;
		return VISEME_OU;
	}
	return -1;
}

static void
viseme_fallback(const char *ph, struct viseme_info *vi)
{
	const char	*p;
	char		 s[16];
	size_t		 n = 0;
	int		 v, r, r0 = 0, flags;

	vi->flags = VISEME_F_FALLBACK;
	if (ph[0] == '_' || strcmp(ph, "||") == 0) {
		vi->flags |= P;
		return;
	}
	/* X-SAMPA-style diacritics in other tables: "t_s\\", "r`". */
	for (p = ph; *p != '\0' && n < sizeof(s) - 1; p++)
		if (strchr("_\\`\"^", *p) == NULL)
			s[n++] = *p;
	s[n] = '\0';
	/* A vowel: one target per vowel letter, diphthongs in order. */
	if (viseme_vowel_letter((unsigned char)s[0], &r0) != -1) {
		vi->flags |= r0 ? R : V;
		for (p = s; *p != '\0' && vi->n < VISEME_TARGETS; p++) {
			if ((v = viseme_vowel_letter((unsigned char)*p,
			    &r)) == -1)
				continue;
			if (vi->n > 0 && vi->v[vi->n - 1] == v)
				continue;
			vi->v[vi->n++] = v;
		}
		return;
	}
	if ((v = viseme_consonant(s, &flags)) != -1) {
		vi->v[0] = v;
		vi->n = 1;
		vi->flags |= flags;
		/* A glide with its vowel in one mnemonic: "ja", "wa". */
		for (p = s + 1; *p != '\0' && vi->n < VISEME_TARGETS; p++)
			if ((v = viseme_vowel_letter((unsigned char)*p,
			    &r)) != -1 && v != vi->v[vi->n - 1])
				vi->v[vi->n++] = v;
		return;
	}
	if ((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z')) {
		/* Some other consonant: a neutral alveolar shape. */
		vi->v[0] = VISEME_DD;
		vi->n = 1;
		vi->flags |= LF;
		return;
	}
	vi->flags |= M;
}

int
viseme_lookup(const char *phoneme, struct viseme_info *vi)
{
	const struct viseme_entry	*e;
	size_t				 i;
	int				 k, pass;

	memset(vi, 0, sizeof(*vi));
	for (pass = 0; pass < 2; pass++) {
		for (i = 0; i < VISEME_NTABLE; i++) {
			e = &viseme_table[i];
			if (strcmp(e->ph, phoneme) != 0)
				continue;
			for (k = 0; k < e->n; k++)
				vi->v[k] = e->v[k];
			vi->n = e->n;
			vi->flags = e->flags;
			return 1;
		}
		/* Stress marks as `espeak-ng -x` prints them: "'oU". */
		while (phoneme[0] != '\0' && phoneme[1] != '\0' &&
		    strchr("',%=", phoneme[0]) != NULL)
			phoneme++;
	}
	viseme_fallback(phoneme, vi);
	return 0;
}

int
viseme_of(const char *phoneme)
{
	struct viseme_info	vi;

	viseme_lookup(phoneme, &vi);
	return vi.n > 0 ? vi.v[0] : VISEME_NONE;
}

int
viseme_is_rounded(const char *phoneme)
{
	struct viseme_info	vi;

	viseme_lookup(phoneme, &vi);
	return (vi.flags & VISEME_F_ROUNDED) != 0;
}

int
viseme_is_bilabial(const char *phoneme)
{
	struct viseme_info	vi;

	viseme_lookup(phoneme, &vi);
	return (vi.flags & VISEME_F_BILABIAL) != 0;
}
