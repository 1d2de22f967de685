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
 * Unit tests of core/mpeg4/viseme.c. Every English phoneme is taken from
 * espeak-ng itself: its compiled phoneme tables (phontab: en, en-* and
 * the tables they include) and what `espeak-ng -x` prints for a text.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "viseme.h"

#define PHONTAB_NAME	32	/* N_PHONEME_TAB_NAME in espeak-ng 1.51 */
#define PHONEME_TAB	16	/* sizeof(PHONEME_TAB) */

static const char corpus[] =
    "The quick brown fox jumps over the lazy dog. Pack my box with five "
    "dozen liquor jugs. She sells sea shells; Peter Piper picked a peck "
    "of pickled peppers. I thought, though, that through thorough "
    "toughness the thing would go. Church, judge, ship, vision, azure, "
    "loch, huge, human, yes, young. Water, butter, bottle, button, "
    "mountain. Car, bird, word, nurse, hair, near, poor, sure, tour. Boy, "
    "coin, house, now, go, show, fire, power, our, hour. Father, palm, "
    "bath, trap, bed, kit, fleece, goose, foot, strut, lot, thought, "
    "north, comma, happy. Rhythm, prism, wouldn't, didn't. Nation, "
    "nature, treasure, usual, decision. Genre, croissant, cafe, naive, "
    "garage. Ireland, Iowa, Ohio, Hawaii, Europe, Asia. Whale, what, "
    "when, which. Singer, finger, sing, thing, bank. Lure, pure, cure, "
    "jury, during. Idea, real, theatre, museum, video, area, Korea.";

/* "Data at: /usr/lib/.../espeak-ng-data" from `espeak-ng --version`. */
static int
data_dir(char *buf, size_t len)
{
	FILE	*p;
	char	 line[1024], *s, *e;
	int	 ok = 0;

	if ((p = popen("espeak-ng --version 2>/dev/null", "r")) == NULL)
		return -1;
	while (fgets(line, sizeof(line), p) != NULL)
		if ((s = strstr(line, "Data at: ")) != NULL) {
			s += strlen("Data at: ");
			if ((e = strpbrk(s, " \r\n")) != NULL)
				*e = '\0';
			snprintf(buf, len, "%s", s);
			ok = 1;
		}
	pclose(p);
	return ok ? 0 : -1;
}

struct phontab {
	uint8_t	*data;
	size_t	 len;
	int	 ntab;
	size_t	 off[256];	/* each table's first phoneme */
	int	 nph[256];
	int	 incl[256];	/* 1 + included table; 0 none */
	char	 name[256][PHONTAB_NAME + 1];
};

/* espeak-ng 1.51 LoadPhData(): count, then per table a 36-byte head. */
static int
phontab_load(struct phontab *pt, const char *path)
{
	FILE	*fp;
	long	 n;
	size_t	 p = 4;
	int	 i;

	memset(pt, 0, sizeof(*pt));
	if ((fp = fopen(path, "rb")) == NULL)
		return -1;
	fseek(fp, 0, SEEK_END);
	n = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	if (n < 4 || (pt->data = malloc((size_t)n)) == NULL ||
	    fread(pt->data, 1, (size_t)n, fp) != (size_t)n) {
		fclose(fp);
		return -1;
	}
	fclose(fp);
	pt->len = (size_t)n;
	pt->ntab = pt->data[0];
	for (i = 0; i < pt->ntab; i++) {
		if (p + 4 + PHONTAB_NAME > pt->len)
			return -1;
		pt->nph[i] = pt->data[p];
		pt->incl[i] = pt->data[p + 1];
		p += 4;
		memcpy(pt->name[i], pt->data + p, PHONTAB_NAME);
		p += PHONTAB_NAME;
		pt->off[i] = p;
		p += (size_t)pt->nph[i] * PHONEME_TAB;
		if (p > pt->len)
			return -1;
	}
	return 0;
}

static int
english(const char *name)
{
	return strcmp(name, "en") == 0 || strncmp(name, "en-", 3) == 0;
}

/* Every mnemonic of the English tables and the tables they include. */
static void
test_phontab(void)
{
	struct phontab	pt;
	char		dir[1024], path[1100], mn[5], missing[2048];
	int		use[256], i, j, k, n = 0, miss = 0, changed;
	struct viseme_info vi;

	if (data_dir(dir, sizeof(dir)) == -1) {
		tap_skip("espeak-ng --version does not say where its data is");
		return;
	}
	snprintf(path, sizeof(path), "%s/phontab", dir);
	if (phontab_load(&pt, path) == -1) {
		tap_ok(0, "read %s", path);
		return;
	}
	memset(use, 0, sizeof(use));
	for (i = 0; i < pt.ntab; i++)
		use[i] = english(pt.name[i]);
	do {
		changed = 0;
		for (i = 0; i < pt.ntab; i++)
			if (use[i] && pt.incl[i] > 0 && !use[pt.incl[i] - 1])
				changed = use[pt.incl[i] - 1] = 1;
	} while (changed);
	missing[0] = '\0';
	for (i = 0; i < pt.ntab; i++) {
		if (!use[i])
			continue;
		for (j = 0; j < pt.nph[i]; j++) {
			/* mnemonic: up to 4 bytes, the first in the low byte */
			memcpy(mn, pt.data + pt.off[i] +
			    (size_t)j * PHONEME_TAB, 4);
			mn[4] = '\0';
			if (mn[0] == '\0')
				continue;
			for (k = 0; mn[k] != '\0'; k++)
				if ((unsigned char)mn[k] < 0x20)
					break;
			if (mn[k] != '\0')
				continue;	/* an internal control code */
			n++;
			if (!viseme_lookup(mn, &vi)) {
				miss++;
				if (strlen(missing) + 16 < sizeof(missing)) {
					strcat(missing, " ");
					strcat(missing, mn);
					strcat(missing, "/");
					strcat(missing, pt.name[i]);
				}
			}
		}
	}
	tap_ok(n > 150, "phontab: %d phonemes in the English tables", n);
	tap_ok(miss == 0, "every one of them is in the viseme table");
	if (miss)
		tap_diag("missing:%s", missing);
	free(pt.data);
}

/* What espeak-ng -x prints for English text, voice by voice. */
static void
test_cli(const char *voice)
{
	FILE		*p;
	char		 cmd[4096], tok[64], missing[1024];
	int		 c, n = 0, len = 0, miss = 0;
	struct viseme_info vi;

	snprintf(cmd, sizeof(cmd), "espeak-ng -q -x --sep='|' -v %s '%s'",
	    voice, corpus);
	if ((p = popen(cmd, "r")) == NULL) {
		tap_ok(0, "run espeak-ng");
		return;
	}
	missing[0] = '\0';
	do {
		c = fgetc(p);
		if (c != EOF && c != '|' && c != ' ' && c != '\n' &&
		    c != '\r') {
			if (len < (int)sizeof(tok) - 1)
				tok[len++] = (char)c;
			continue;
		}
		tok[len] = '\0';
		if (len > 0) {
			n++;
			if (!viseme_lookup(tok, &vi)) {
				miss++;
				if (strlen(missing) + strlen(tok) + 2 <
				    sizeof(missing)) {
					strcat(missing, " ");
					strcat(missing, tok);
				}
			}
		}
		len = 0;
	} while (c != EOF);
	pclose(p);
	tap_ok(n > 250 && miss == 0, "espeak-ng -x -v %s: all %d phonemes "
	    "in the table", voice, n);
	if (miss)
		tap_diag("missing:%s", missing);
}

static void
check(const char *ph, int v0, int v1, int flags, int hit, const char *why)
{
	struct viseme_info	vi;
	int			h;

	h = viseme_lookup(ph, &vi);
	tap_ok(h == hit && vi.v[0] == v0 && (v1 < 0 || (vi.n > 1 &&
	    vi.v[1] == v1)) && (vi.flags & flags) == flags,
	    "\"%s\": %s", ph, why);
	if (!(h == hit && vi.v[0] == v0))
		tap_diag("hit %d n %d v %s %s flags %#x", h, vi.n,
		    viseme_name(vi.v[0]), viseme_name(vi.v[1]), vi.flags);
}

int
main(void)
{
	int	i, ok = 1;

	for (i = 0; viseme_table_phoneme(i) != NULL; i++) {
		struct viseme_info vi;

		if (!viseme_lookup(viseme_table_phoneme(i), &vi) ||
		    (vi.n == 0 && !(vi.flags & (VISEME_F_PAUSE |
		    VISEME_F_MARK))))
			ok = 0;
	}
	tap_ok(ok && i > 150, "%d table entries, each a shape, a pause or "
	    "a mark", i);
	test_phontab();
	test_cli("en");
	test_cli("en-us");
	test_cli("en-gb-scotland");

	/* Table C-5's own examples. */
	check("p", VISEME_PP, -1, VISEME_F_BILABIAL, 1, "PP, lips closed");
	check("b", VISEME_PP, -1, VISEME_F_BILABIAL, 1, "PP");
	check("m", VISEME_PP, -1, VISEME_F_BILABIAL, 1, "PP");
	check("f", VISEME_FF, -1, VISEME_F_LABIODENTAL, 1, "FF");
	check("D", VISEME_TH, -1, 0, 1, "TH");
	check("d", VISEME_DD, -1, 0, 1, "DD");
	check("g", VISEME_KK, -1, 0, 1, "kk");
	check("dZ", VISEME_CH, -1, 0, 1, "CH");
	check("S", VISEME_CH, -1, 0, 1, "CH");
	check("z", VISEME_SS, -1, 0, 1, "SS");
	check("l", VISEME_NN, -1, 0, 1, "nn");
	check("r", VISEME_RR, -1, 0, 1, "RR");
	check("A:", VISEME_AA, -1, VISEME_F_VOWEL, 1, "aa");
	check("E", VISEME_E, -1, VISEME_F_VOWEL, 1, "E");
	check("I", VISEME_IH, -1, VISEME_F_VOWEL, 1, "ih");
	check("0", VISEME_OH, -1, VISEME_F_ROUNDED, 1, "oh, rounded");
	check("U", VISEME_OU, -1, VISEME_F_ROUNDED, 1, "ou, rounded");
	check("aI", VISEME_AA, VISEME_IH, VISEME_F_VOWEL, 1, "aa then ih");
	check("oU", VISEME_OH, VISEME_OU, VISEME_F_ROUNDED, 1, "oh then ou");
	check("'oU", VISEME_OH, VISEME_OU, VISEME_F_ROUNDED, 1,
	    "a stress mark in front is skipped");
	check("_:", VISEME_NONE, -1, VISEME_F_PAUSE, 1, "a pause");
	check("'", VISEME_NONE, -1, VISEME_F_MARK, 1, "a stress mark");

	/* Rounded vowels, as the lip-sync test asks. */
	tap_ok(viseme_is_rounded("u:") && viseme_is_rounded("O:") &&
	    viseme_is_rounded("oU") && viseme_is_rounded("w") &&
	    viseme_is_rounded("U@"), "u: O: oU w U@ are rounded");
	tap_ok(!viseme_is_rounded("i:") && !viseme_is_rounded("A:") &&
	    !viseme_is_rounded("@") && !viseme_is_rounded("aI") &&
	    !viseme_is_rounded("t"), "i: A: @ aI t are not");
	tap_ok(viseme_is_bilabial("m-") && !viseme_is_bilabial("f"),
	    "m- is bilabial, f is not");

	/* Other languages: by letters, flagged. */
	check("y:", VISEME_OU, -1, VISEME_F_ROUNDED | VISEME_F_FALLBACK, 0,
	    "German y: rounds (fallback)");
	check("Y:", VISEME_OH, -1, VISEME_F_ROUNDED | VISEME_F_FALLBACK, 0,
	    "German Y: rounds");
	check("W~", VISEME_OH, -1, VISEME_F_ROUNDED, 0, "French W~ rounds");
	check("ja", VISEME_IH, VISEME_AA, VISEME_F_FALLBACK, 0,
	    "Russian ja: glide then open vowel");
	check("t_s\\", VISEME_SS, -1, VISEME_F_FALLBACK, 0,
	    "Japanese t_s\\: an affricate like s");
	check("pf", VISEME_FF, -1, VISEME_F_LABIODENTAL, 0,
	    "German pf ends labiodental");
	check("bh", VISEME_PP, -1, VISEME_F_BILABIAL, 0,
	    "Hindi bh: bilabial");
	check("_x", VISEME_NONE, -1, VISEME_F_PAUSE, 0, "an unknown pause");
	check("(en)", VISEME_NONE, -1, VISEME_F_MARK, 0,
	    "a language switch marks nothing");
	check("ei", VISEME_E, VISEME_IH, VISEME_F_VOWEL, 0,
	    "a diphthong by letters");

	TAP_STREQ(viseme_name(VISEME_PP), "PP", "name of viseme 1");
	TAP_STREQ(viseme_name(VISEME_OU), "ou", "name of viseme 14");
	TAP_STREQ(viseme_name(15), "?", "no viseme 15");
	return tap_done();
}
