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
 * espeak-ng phoneme mnemonics to the 14 MPEG-4 visemes (ISO/IEC 14496-2
 * Table C-5): a table for every English phoneme, a fallback by letters.
 */

#ifndef LM_VISEME_H
#define LM_VISEME_H

/* viseme_select values, Table C-5 (the example phonemes in comments). */
enum viseme {
	VISEME_NONE,		/* silence, the neutral face */
	VISEME_PP,		/* p b m */
	VISEME_FF,		/* f v */
	VISEME_TH,		/* T D */
	VISEME_DD,		/* t d */
	VISEME_KK,		/* k g */
	VISEME_CH,		/* tS dZ S */
	VISEME_SS,		/* s z */
	VISEME_NN,		/* n l */
	VISEME_RR,		/* r */
	VISEME_AA,		/* A: (car) */
	VISEME_E,		/* e (bed) */
	VISEME_IH,		/* I (tip) */
	VISEME_OH,		/* Q (top) */
	VISEME_OU,		/* U (book) */
	VISEME_COUNT
};

#define VISEME_TARGETS	3	/* most targets in one phoneme (aI@) */

/* Flags of a phoneme. */
#define VISEME_F_PAUSE		0x01	/* silence: the mouth rests */
#define VISEME_F_MARK		0x02	/* stress, length, syllable
					   marks: no shape of their own */
#define VISEME_F_VOWEL		0x04
#define VISEME_F_ROUNDED	0x08	/* rounded vowel or w: lips round */
#define VISEME_F_BILABIAL	0x10	/* lips closed: p b m */
#define VISEME_F_LABIODENTAL	0x20	/* lower lip to upper teeth */
#define VISEME_F_LIPFREE	0x40	/* lips free to anticipate the next
					   vowel's rounding (t k s n ...) */
#define VISEME_F_FALLBACK	0x80	/* not in the table: by letters */

struct viseme_info {
	int	v[VISEME_TARGETS];	/* targets in time order */
	int	n;			/* 1..3; 0 for pauses and marks */
	int	flags;			/* VISEME_F_* */
};

/*
 * Classifies an espeak-ng phoneme mnemonic as espeak-ng reports it in
 * phoneme events or `espeak-ng -x` prints it ("oU", "tS", "@L"; leading
 * stress marks ' , % = are skipped). English phonemes come from the
 * table; anything else from its letters (bilabial, labiodental, dental,
 * rounded or open vowel ...) with VISEME_F_FALLBACK set. Always fills
 * vi; returns 1 for a table hit, 0 for a fallback.
 */
int	viseme_lookup(const char *phoneme, struct viseme_info *vi);

/* The main (first) viseme of a phoneme, VISEME_NONE for pauses. */
int	viseme_of(const char *phoneme);

/* 1 if espeak-ng's phoneme is a rounded vowel (or w): lips rounded. */
int	viseme_is_rounded(const char *phoneme);

/* 1 for p, b, m and their variants: the lips close. */
int	viseme_is_bilabial(const char *phoneme);

/* The short name of a viseme ("PP", "aa", "ou"), "?" out of range. */
const char	*viseme_name(int v);

/*
 * The English table itself, for tests and documentation: the n-th
 * mnemonic (0-based), or NULL past the end.
 */
const char	*viseme_table_phoneme(int n);

#endif
