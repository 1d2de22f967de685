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
 * Unit tests of core/mpeg4/fap.c: the FAP table, the .fap reader on a file
 * written by hand and on bad input, the writer by round trip.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fap.h"
#include "tap.h"
#include "testfile.h"

/* "0 0 ... 0" with FAPs a, b, c (0 = none) set, as a mask line. */
static void
mask(char *buf, size_t len, int a, int b, int c)
{
	size_t	o = 0;
	int	i;

	for (i = 1; i <= FAP_COUNT && o + 3 < len; i++) {
		buf[o++] = (i == a || i == b || i == c) ? '1' : '0';
		buf[o++] = i == FAP_COUNT ? '\n' : ' ';
	}
	buf[o] = '\0';
}

static int
parse(const char *text, struct fap_stream *fs, char *err, size_t errlen)
{
	err[0] = '\0';
	return fap_file_parse(text, strlen(text), fs, err, errlen);
}

static void
bad_len(const char *text, size_t len, const char *want, const char *name)
{
	struct fap_stream	fs;
	char			err[256];
	int			rv;

	err[0] = '\0';
	rv = fap_file_parse(text, len, &fs, err, sizeof(err));
	tap_refuses(1, rv, err, want, name);
	if (rv == 0)
		fap_stream_free(&fs);
}

static void
bad(const char *text, const char *want, const char *name)
{
	bad_len(text, strlen(text), want, name);
}

static void
test_table(void)
{
	const struct fap_def	*d;
	int			 i, ok = 1, names = 1;

	for (i = 1; i <= FAP_COUNT; i++) {
		d = fap_def(i);
		if (d == NULL || d->id != i || d->name == NULL)
			ok = 0;
		else if (fap_lookup(d->name) != i)
			names = 0;
		else if (i >= 3 && (d->min != -d->max || d->max <= 0 ||
		    d->step < 1 || d->group < 2 || d->group > 10))
			ok = 0;
	}
	tap_ok(ok, "Table C-1: 68 rows, ids in order, ranges symmetric");
	tap_ok(names, "every FAP name looks up to its id");
	tap_ok(fap_def(0) == NULL && fap_def(69) == NULL,
	    "no FAP 0 or 69");
	d = fap_def(FAP_OPEN_JAW);
	tap_ok(strcmp(d->name, "open_jaw") == 0 && d->unit == FAP_UNIT_MNS &&
	    !d->bidir && d->max == 4 * 1080, "open_jaw: MNS, "
	    "unidirectional, step 4 x 1080");
	d = fap_def(FAP_HEAD_ROLL);
	tap_ok(d->unit == FAP_UNIT_AU && d->bidir && d->max == 170 * 1860,
	    "head_roll: AU, bidirectional, step 170 x 1860");
	tap_ok(fap_def(FAP_PULL_R_EAR)->id == 68 &&
	    strcmp(fap_def(FAP_PULL_R_EAR)->name, "pull_r_ear") == 0,
	    "FAP 68 is pull_r_ear");
	TAP_STREQ(fap_unit_name(fap_def(FAP_CLOSE_T_L_EYELID)->unit),
	    "IRISD", "eyelids in IRISD");
}

static void
test_hand(void)
{
	struct fap_stream	 fs;
	const struct fap_frame	*f;
	const char		*top = getenv("top_srcdir");
	char			 path[1024], err[256];
	char			*buf;
	size_t			 len;

	snprintf(path, sizeof(path), "%s/tests/data/fap/hand.fap",
	    top ? top : ".");
	if ((buf = testfile_read(path, &len)) == NULL) {
		tap_ok(0, "read %s", path);
		return;
	}
	tap_ok(fap_file_parse(buf, len, &fs, err, sizeof(err)) == 0,
	    "parses the hand-written hand.fap");
	if (fs.frames == NULL) {
		tap_diag("%s", err);
		free(buf);
		return;
	}
	TAP_STREQ(fs.name, "hand-made", "header name");
	tap_ok(fs.fps == 10 && fs.nframes == 3, "10 fps, 3 frames");
	f = &fs.frames[0];
	tap_ok(f->set[1] && f->viseme.select1 == 1 &&
	    f->viseme.select2 == 10 && f->viseme.blend == 63 &&
	    f->viseme.def == 0, "frame 0: FAP 1 takes 4 values");
	tap_ok(f->set[3] && f->value[3] == 40 && f->set[19] && f->set[20] &&
	    f->set[48] && f->value[48] == -1745 && !f->set[2] && !f->set[4],
	    "frame 0: open_jaw 40, eyelids, head_pitch -1745");
	f = &fs.frames[1];
	tap_ok(f->viseme.select1 == 10 && f->viseme.blend == 32 &&
	    f->value[3] == 300 && f->value[19] == 450,
	    "frame 1 (CRLF) read");
	f = &fs.frames[2];
	tap_ok(f->set[2] && f->expression.select1 == FAP_EXPR_JOY &&
	    f->expression.intensity1 == 40 && !f->set[1] &&
	    f->value[3] == 520 && f->value[6] == -30 && f->value[7] == -30,
	    "frame 2: FAP 2 takes 6 values");
	fap_stream_free(&fs);
	free(buf);
}

/* A stream in the manner of Xface: a file path as the name, trailing
 * blanks, CRLF, low-level FAPs only. */
static void
test_foreign(void)
{
	struct fap_stream	fs;
	char			text[4096], m[256], err[256];

	mask(m, sizeof(m), 3, 48, 50);
	m[strlen(m) - 1] = '\0';
	snprintf(text, sizeof(text),
	    "2.1 C:\\Users\\x\\files\\TempFile 25 2\r\n"
	    "%s \r\n0 -6 1414 -3622 \r\n"
	    "%s \r\n1 315 0 0 \r\n", m, m);
	tap_ok(parse(text, &fs, err, sizeof(err)) == 0,
	    "another system's style: path name, trailing blanks, CRLF");
	if (fs.frames != NULL) {
		tap_ok(fs.frames[0].value[3] == -6 &&
		    fs.frames[0].value[50] == -3622 &&
		    fs.frames[1].value[3] == 315, "its values");
		TAP_STREQ(fs.name, "C:\\Users\\x\\files\\TempFile",
		    "a name is any word without white space");
		fap_stream_free(&fs);
	} else
		tap_diag("%s", err);

	/* One word of 68 digits as the mask; a fraction is rounded. */
	snprintf(text, sizeof(text), "2.1 x 12.5 1\n"
	    "00100000000000000000000000000000000000000000000000000000"
	    "000000000000\n0 12.5\n");
	tap_ok(parse(text, &fs, err, sizeof(err)) == 0 && fs.fps == 12.5 &&
	    fs.frames[0].value[3] == 13, "mask as one word, 12.5 fps, "
	    "12.5 rounds to 13");
	if (fs.frames != NULL)
		fap_stream_free(&fs);
	else
		tap_diag("%s", err);
}

static void
test_bad(void)
{
	static const struct tap_bad	refused[] = {
#include "t_fap_bad.def"
	};
	char	m1[256], m3[256], text[8192], big[6000];
	size_t	i;

	mask(m1, sizeof(m1), 1, 0, 0);
	mask(m3, sizeof(m3), 3, 0, 0);

	for (i = 0; i < sizeof(refused) / sizeof(refused[0]); i++)
		bad(refused[i].text, refused[i].want, refused[i].name);
	bad_len("2.1 x 25 1\n\0\n", 13, "line 2: NUL", "a NUL byte");

	snprintf(text, sizeof(text), "2.1 x 25 1\n0 0 1\n0\n");
	bad(text, "line 2: mask has 3 values, expected 68", "a short mask");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 1\n", m3);
	text[strlen("2.1 x 25 1\n") + 6] = '2';
	bad(text, "mask value 4 (FAP 4)", "a mask value 2");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 1 2\n", m3);
	bad(text, "line 3: frame 0 has 2 values, its mask asks for 1",
	    "too many values");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 1 2 63\n", m1);
	bad(text, "frame 0 has 3 values, its mask asks for 4",
	    "FAP 1 with 3 values");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s3 10\n", m3);
	bad(text, "frame number 3, expected 0", "a wrong frame number");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 4321\n", m3);
	bad(text, "line 3: FAP 3 (open_jaw): value 4321 out of range "
	    "-4320..4320", "open_jaw out of range");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 4320\n", m3);
	{
		struct fap_stream	fs;
		char			err[256];

		tap_ok(parse(text, &fs, err, sizeof(err)) == 0,
		    "open_jaw 4320, the top of its range, is fine");
		if (fs.frames != NULL)
			fap_stream_free(&fs);
	}
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 x\n", m3);
	bad(text, "FAP 3 (open_jaw): \"x\" is not a number", "a word value");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 15 0 63 0\n", m1);
	bad(text, "viseme_select 15/0 out of range", "viseme 15");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 1 0 64 0\n", m1);
	bad(text, "viseme_blend 64", "blend 64");
	mask(m1, sizeof(m1), 2, 0, 0);
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 7 10 0 0 0 0\n", m1);
	bad(text, "expression_select 7/0", "expression 7");
	snprintf(text, sizeof(text), "2.1 x 25 2\n%s0 1\n", m3);
	bad(text, "header says 2 frames, the file has 1", "too few frames");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s0 1\n%s1 1\n", m3, m3);
	bad(text, "line 4: more frames than the header's 1",
	    "too many frames for the header");
	snprintf(text, sizeof(text), "2.1 x 25 1\n%s", m3);
	bad(text, "mask without a data line", "a mask at the end");
	memset(big, 'a', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	snprintf(text, sizeof(text), "2.1 %s 25 1\n", big);
	bad(text, "line 1: longer than 4096 bytes", "an over-long line");
	memset(big, 'a', 300);
	big[300] = '\0';
	snprintf(text, sizeof(text), "2.1 %s 25 1\n", big);
	bad(text, "name longer than 255", "a name of 300 bytes");
}

static int
frames_equal(const struct fap_stream *a, const struct fap_stream *b)
{
	size_t	i;
	int	k;

	if (a->nframes != b->nframes || a->fps != b->fps ||
	    strcmp(a->name, b->name) != 0)
		return 0;
	for (i = 0; i < a->nframes; i++) {
		const struct fap_frame *x = &a->frames[i], *y = &b->frames[i];

		for (k = 1; k <= FAP_COUNT; k++) {
			if (x->set[k] != y->set[k])
				return 0;
			if (k >= 3 && x->set[k] && x->value[k] != y->value[k])
				return 0;
		}
		if (x->set[1] && memcmp(&x->viseme, &y->viseme,
		    sizeof(x->viseme)) != 0)
			return 0;
		if (x->set[2] && memcmp(&x->expression, &y->expression,
		    sizeof(x->expression)) != 0)
			return 0;
	}
	return 1;
}

static void
test_roundtrip(void)
{
	struct fap_stream	fs, back;
	struct fap_frame	*f;
	char			err[256], *out;
	size_t			len, i;
	int			k;

	tap_ok(fap_stream_init(&fs, "round-trip", 12.5, 40, err,
	    sizeof(err)) == 0, "fap_stream_init");
	for (i = 0; i < fs.nframes; i++) {
		f = &fs.frames[i];
		f->set[1] = 1;
		f->viseme.select1 = (int)(i % 15);
		f->viseme.select2 = (int)((i + 3) % 15);
		f->viseme.blend = (int)(i * 7 % 64);
		if (i % 3 == 0) {
			f->set[2] = 1;
			f->expression.select1 = (int)(i % 7);
			f->expression.intensity1 = (int)(i % 64);
			f->expression.select2 = 1;
			f->expression.intensity2 = 63;
		}
		for (k = 3; k <= FAP_COUNT; k++)
			if ((k + i) % 4 != 0) {
				f->set[k] = 1;
				f->value[k] = (int32_t)((k * 37 + (int)i * 11) %
				    (2 * fap_def(k)->max + 1)) -
				    fap_def(k)->max;
			}
	}
	tap_ok(fap_file_write(&fs, &out, &len, err, sizeof(err)) == 0,
	    "fap_file_write");
	tap_ok(len > 0 && strncmp(out, "2.1 round-trip 12.5 40\n", 23) == 0,
	    "writer header \"2.1 round-trip 12.5 40\"");
	tap_ok(fap_file_parse(out, len, &back, err, sizeof(err)) == 0,
	    "reader reads the writer's output");
	tap_ok(back.frames != NULL && frames_equal(&fs, &back),
	    "round trip keeps every frame");
	if (back.frames != NULL)
		fap_stream_free(&back);
	free(out);

	fs.frames[5].value[4] = 99999;
	tap_ok(fap_file_write(&fs, &out, &len, err, sizeof(err)) == -1 &&
	    strstr(err, "frame 5: FAP 4 (lower_t_midlip)") != NULL,
	    "writer refuses a value out of range");
	fs.frames[5].value[4] = 0;
	snprintf(fs.name, sizeof(fs.name), "two words");
	tap_ok(fap_file_write(&fs, &out, &len, err, sizeof(err)) == -1 &&
	    strstr(err, "white space") != NULL,
	    "writer refuses a name with a space");
	fap_stream_free(&fs);
	tap_ok(fap_stream_init(&fs, NULL, 25, 0, err, sizeof(err)) == -1,
	    "no stream of 0 frames");
}

int
main(void)
{
	test_table();
	test_hand();
	test_foreign();
	test_bad();
	test_roundtrip();
	return tap_done();
}
