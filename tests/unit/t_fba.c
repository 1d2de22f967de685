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
 * core/mpeg4/fba.c: round trips (lossless exact, lossy within a step),
 * the same bytes twice, every truncation and byte flip refused, every
 * header field out of range refused by name, absurd sizes, a payload
 * corrupted under a good check sum decoded or refused but never hung,
 * the encoder's own refusals.
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fap.h"
#include "fba.h"
#include "tap.h"

/* Offsets of the fixed header with the default name (length 0). */
#define H_VERSION	4
#define H_NAMELEN	5
#define H_FPS		6
#define H_FRAMES	9
#define H_INTRA		12
#define H_GAP		13
#define H_PAYLOAD	14	/* the payload: the map in it since version 3 */

static uint32_t	rnd_state = 12345;

static uint32_t
rnd(void)
{
	rnd_state = rnd_state * 1103515245u + 12345u;
	return rnd_state >> 8;
}

/*
 * A stream like speech: smooth lips, jaw and head, a blink, visemes
 * changing every few frames, an expression in the middle, a FAP that
 * comes and goes.
 */
static void
make_stream(struct fap_stream *fs, size_t n, double fps)
{
	char	err[256];
	size_t	i;
	int	j;

	if (fap_stream_init(fs, "test", fps, n, err, sizeof(err)) == -1)
		abort();
	for (i = 0; i < n; i++) {
		struct fap_frame	*f = &fs->frames[i];
		double			 t = (double)i / fps;

		f->set[FAP_VISEME] = 1;
		f->viseme.select1 = (int)(i / 3) % FAP_VISEMES;
		f->viseme.select2 = (int)(i / 3 + 1) % FAP_VISEMES;
		f->viseme.blend = (int)(63 - 21 * (i % 3));
		if (i > n / 3 && i < 2 * n / 3) {
			f->set[FAP_EXPRESSION] = 1;
			f->expression.select1 = FAP_EXPR_JOY;
			f->expression.intensity1 = (int)(i % 64);
			f->expression.init_face = 1;
		}
		for (j = 3; j <= 13; j++) {
			f->set[j] = 1;
			f->value[j] = (int32_t)(200 * sin(t * 7 + j) +
			    (int32_t)(rnd() % 9) - 4);
		}
		f->set[FAP_CLOSE_T_L_EYELID] = f->set[FAP_CLOSE_T_R_EYELID] = 1;
		f->value[FAP_CLOSE_T_L_EYELID] = i % 40 < 4 ? 900 : 0;
		f->value[FAP_CLOSE_T_R_EYELID] = f->value[FAP_CLOSE_T_L_EYELID];
		for (j = FAP_HEAD_PITCH; j <= FAP_HEAD_ROLL; j++) {
			f->set[j] = 1;
			f->value[j] = (int32_t)(5000 * sin(t + j));
		}
		f->set[FAP_RAISE_L_EAR] = i % 50 < 25;
		f->value[FAP_RAISE_L_EAR] = f->set[FAP_RAISE_L_EAR] ?
		    (int32_t)(i % 50) * 3 : 0;
	}
}

/* Are a and b the same frames, field for field where set? */
static int
same_stream(const struct fap_stream *a, const struct fap_stream *b,
    size_t *bad)
{
	size_t	i;
	int	j;

	if (a->nframes != b->nframes || strcmp(a->name, b->name) != 0 ||
	    a->fps != b->fps)
		return 0;
	for (i = 0; i < a->nframes; i++) {
		const struct fap_frame	*x = &a->frames[i], *y = &b->frames[i];

		*bad = i;
		if (memcmp(x->set, y->set, sizeof(x->set)) != 0)
			return 0;
		if (x->set[1] && memcmp(&x->viseme, &y->viseme,
		    sizeof(x->viseme)) != 0)
			return 0;
		if (x->set[2] && memcmp(&x->expression, &y->expression,
		    sizeof(x->expression)) != 0)
			return 0;
		for (j = 3; j <= FAP_COUNT; j++)
			if (x->set[j] && x->value[j] != y->value[j])
				return 0;
	}
	return 1;
}

static void
fix_crc(uint8_t *p, size_t len)
{
	uint32_t	c = fba_crc32(p, len - 4);

	p[len - 4] = (uint8_t)(c >> 24);
	p[len - 3] = (uint8_t)(c >> 16);
	p[len - 2] = (uint8_t)(c >> 8);
	p[len - 1] = (uint8_t)c;
}

/* buf with byte off set to v (and the check sum fixed): refused with
 * a message holding want? */
static int
refused_with(const uint8_t *buf, size_t len, size_t off, int v,
    const char *want, char *err, size_t errlen)
{
	struct fap_stream	 fs;
	uint8_t			*p = malloc(len);
	int			 rv;

	memcpy(p, buf, len);
	p[off] = (uint8_t)v;
	fix_crc(p, len);
	rv = fba_decode(p, len, &fs, err, errlen);
	free(p);
	if (rv == 0) {
		fap_stream_free(&fs);
		snprintf(err, errlen, "accepted");
		return 0;
	}
	return strstr(err, want) != NULL;
}

/* The default step of FAP j (livemail-fba(5)). */
static int
default_step(int j)
{
	const struct fap_def	*d = fap_def(j);

	switch (d->group) {
	case 2:
	case 8:
		return 64 * d->step;
	case 3:
		return (d->unit == FAP_UNIT_AU ? 4 : 64) * d->step;
	case 4:
		return 48 * d->step;
	case 7:
		return 6 * d->step;
	default:
		return 8 * d->step;
	}
}

static void
test_round_trips(void)
{
	struct fap_stream	 fs, dec;
	struct fba_opts		 o;
	uint8_t			*a, *b;
	size_t			 la, lb, bad = 0, i;
	char			 err[256];
	int			 j, ok;
	int32_t			 d, worst = 0, lim = 1;

	make_stream(&fs, 300, 25);
	fba_opts_init(&o);
	o.lossless = 1;
	j = fba_encode(&fs, &o, &a, &la, err, sizeof(err));
	tap_ok(j == 0, "lossless encode (%zu bytes)", j == 0 ? la : 0);
	tap_ok(fba_decode(a, la, &dec, err, sizeof(err)) == 0,
	    "lossless decode: %s", err);
	tap_ok(same_stream(&fs, &dec, &bad), "lossless: every frame "
	    "decodes to the input exactly (first difference: %zu)", bad);
	fap_stream_free(&dec);
	tap_ok(fba_encode(&fs, &o, &b, &lb, err, sizeof(err)) == 0 &&
	    la == lb && memcmp(a, b, la) == 0, "the same stream gives the "
	    "same bytes");
	free(b);
	free(a);

	tap_ok(fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == 0 &&
	    fba_decode(a, la, &dec, err, sizeof(err)) == 0,
	    "default (lossy) round trip: %zu bytes", la);
	ok = dec.nframes == fs.nframes;
	for (i = 0; ok && i < fs.nframes; i++) {
		ok = memcmp(fs.frames[i].set, dec.frames[i].set,
		    sizeof(fs.frames[i].set)) == 0;
		for (j = 3; ok && j <= FAP_COUNT; j++) {
			if (!fs.frames[i].set[j])
				continue;
			/* A key is within half a step, a rebuilt frame
			 * within the tolerance (3 quarter steps). */
			lim = default_step(j);
			d = abs(dec.frames[i].value[j] - fs.frames[i].value[j]);
			if (d > worst)
				worst = d;
			ok = d <= lim;
		}
	}
	tap_ok(ok, "lossy: masks kept, every value within its step "
	    "(worst error %d FAPU)", (int)worst);
	fap_stream_free(&dec);
	free(a);
	fap_stream_free(&fs);
}

static void
test_shapes(void)
{
	static const double	rates[] = { 0.01, 1, 12, 25, 29.97, 1000 };
	struct fap_stream	fs, dec;
	struct fba_opts		o;
	uint8_t			*a;
	size_t			la, bad, i, n;
	char			err[256];
	int			ok = 1;

	fba_opts_init(&o);
	o.lossless = 1;
	for (i = 0; i < sizeof(rates) / sizeof(rates[0]); i++) {
		n = i == 0 ? 1 : 40;
		make_stream(&fs, n, rates[i]);
		if (fba_encode(&fs, &o, &a, &la, err, sizeof(err)) == -1 ||
		    fba_decode(a, la, &dec, err, sizeof(err)) == -1) {
			tap_diag("%g fps: %s", rates[i], err);
			ok = 0;
		} else {
			ok &= same_stream(&fs, &dec, &bad);
			fap_stream_free(&dec);
			free(a);
		}
		fap_stream_free(&fs);
	}
	tap_ok(ok, "lossless at 0.01 (one frame), 1, 12, 25, 29.97 and 1000 "
	    "fps");

	/* FAP 1 alone, and no FAP at all. */
	make_stream(&fs, 60, 25);
	for (i = 0; i < fs.nframes; i++) {
		memset(fs.frames[i].set + 2, 0, FAP_COUNT - 1);
		if (i % 7 == 0)
			fs.frames[i].set[1] = 0;
	}
	ok = fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == 0 &&
	    fba_decode(a, la, &dec, err, sizeof(err)) == 0;
	for (i = 0; ok && i < fs.nframes; i++)
		ok = memcmp(dec.frames[i].set, fs.frames[i].set,
		    sizeof(fs.frames[i].set)) == 0;
	tap_ok(ok, "visemes alone, coming and going: %zu bytes, masks kept "
	    "(%zu)", la, i);
	if (ok) {
		fap_stream_free(&dec);
		free(a);
	}
	for (i = 0; i < fs.nframes; i++)
		fap_frame_clear(&fs.frames[i]);
	ok = fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == 0 &&
	    fba_decode(a, la, &dec, err, sizeof(err)) == 0;
	tap_ok(ok && dec.nframes == 60, "no FAP set: %zu bytes", la);
	if (ok) {
		fap_stream_free(&dec);
		free(a);
	}
	fap_stream_free(&fs);
}

static void
test_truncated_flipped(const uint8_t *a, size_t la)
{
	struct fap_stream	 fs;
	uint8_t			*p = malloc(la);
	char			 err[256];
	size_t			 n, i, accepted = 0;
	int			 bit;

	for (n = 0; n < la; n++)
		if (fba_decode(a, n, &fs, err, sizeof(err)) == 0) {
			accepted++;
			fap_stream_free(&fs);
		}
	tap_ok(accepted == 0, "every truncation (0..%zu bytes) refused "
	    "(%zu accepted)", la - 1, accepted);
	for (i = 0; i < la; i++)
		for (bit = 0; bit < 8; bit++) {
			memcpy(p, a, la);
			p[i] ^= (uint8_t)(1 << bit);
			if (fba_decode(p, la, &fs, err, sizeof(err)) == 0) {
				accepted++;
				fap_stream_free(&fs);
			}
		}
	tap_ok(accepted == 0, "every one-bit flip of %zu bytes refused (%zu "
	    "accepted)", la, accepted);
	free(p);
}

static void
test_header_fields(const uint8_t *a, size_t la)
{
	static const struct {
		size_t		 off;
		int		 v;
		const char	*want, *what;
	} cases[] = {
		{ 0, 'X', "magic", "magic" },
		{ H_VERSION, 2, "version 2, not 3", "an old version 2 stream" },
		{ H_VERSION, 1, "version 1, not 3", "an old version 1 stream" },
		{ H_VERSION, 4, "version", "version 4" },
		{ H_VERSION, 0, "version", "version 0" },
		{ H_NAMELEN, 200, "name", "a name past the end" },
		{ H_FPS, 0xff, "frame rate", "16 million fps" },
		{ H_FRAMES, 0xff, "frames", "16 million frames" },
		{ H_INTRA, 0, "intra", "intra period 0" },
		{ H_INTRA, 51, "intra", "intra period over 2 s" },
		{ H_GAP, 0, "gap", "gap 0" },
		{ H_GAP, 60, "gap", "gap over the intra period" },
	};
	char	err[256];
	size_t	i;
	uint8_t	*p;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		int	ok = refused_with(a, la, cases[i].off, cases[i].v,
			    cases[i].want, err, sizeof(err));

		tap_ok(ok, "header: %s refused (%s)", cases[i].what, err);
	}
	p = malloc(la);
	memcpy(p, a, la);
	p[H_FPS] = p[H_FPS + 1] = 0;
	p[H_FPS + 2] = 9;
	fix_crc(p, la);
	{
		struct fap_stream	fs;

		tap_ok(fba_decode(p, la, &fs, err, sizeof(err)) == -1 &&
		    strstr(err, "frame rate") != NULL, "header: 0.009 fps "
		    "refused (%s)", err);
	}
	free(p);
	/* 300 frames are coded (0x00012c): 44 and 356 are not. */
	tap_ok(refused_with(a, la, H_FRAMES + 1, 0, "", err, sizeof(err)),
	    "fewer frames than coded: refused (%s)", err);
	tap_ok(refused_with(a, la, H_FRAMES + 2, 0x64, "", err, sizeof(err)),
	    "more frames than coded: refused (%s)", err);
	p = malloc(la + 1);
	memcpy(p, a, la);
	memmove(p + la - 3, p + la - 4, 4);
	p[la - 4] = 0;
	fix_crc(p, la + 1);
	{
		struct fap_stream	fs;

		tap_ok(fba_decode(p, la + 1, &fs, err, sizeof(err)) == -1 &&
		    strstr(err, "payload") != NULL, "a trailing byte refused "
		    "(%s)", err);
	}
	memcpy(p, a, la);
	p[la - 1] ^= 1;
	{
		struct fap_stream	fs;

		tap_ok(fba_decode(p, la, &fs, err, sizeof(err)) == -1 &&
		    strstr(err, "check sum") != NULL, "a wrong check sum "
		    "refused (%s)", err);
	}
	free(p);
}

/* Payload bytes changed under a good check sum: decoded or refused. */
static void
test_corrupt_payload(const uint8_t *a, size_t la)
{
	struct fap_stream	 fs;
	uint8_t			*p = malloc(la);
	char			 err[256];
	size_t			 t, k, refused = 0, valid = 0, broken = 0;
	clock_t			 t0 = clock();

	for (t = 0; t < 3000; t++) {
		memcpy(p, a, la);
		for (k = 0; k < 1 + t % 3; k++)
			p[H_PAYLOAD + rnd() % (la - H_PAYLOAD - 4)] ^=
			    (uint8_t)(1 + rnd() % 255);
		fix_crc(p, la);
		if (fba_decode(p, la, &fs, err, sizeof(err)) == -1) {
			refused++;
			continue;
		}
		for (k = 0; k < fs.nframes; k++)
			if (fap_frame_check(&fs.frames[k], err,
			    sizeof(err)) == -1)
				break;
		if (k == fs.nframes)
			valid++;
		else
			broken++;
		fap_stream_free(&fs);
	}
	tap_ok(broken == 0 && refused > 2000, "3000 corrupt payloads under "
	    "a good check sum: %zu refused, %zu decoded to valid frames, %zu "
	    "invalid; %.2f s", refused, valid, broken,
	    (double)(clock() - t0) / CLOCKS_PER_SEC);
	free(p);
}

/* A header claiming 100000 frames over a few bytes: refused, at once. */
static void
test_absurd(void)
{
	static uint8_t	p[64];
	struct fap_stream fs;
	char		err[256];
	size_t		len = H_PAYLOAD + 8 + 4;
	clock_t		t0 = clock();
	int		rv;

	memcpy(p, FBA_MAGIC, 4);
	p[H_VERSION] = FBA_VERSION;
	p[H_FPS + 1] = 0x61;		/* 25000 */
	p[H_FPS + 2] = 0xa8;
	p[H_FRAMES] = 0x01;		/* 100000 */
	p[H_FRAMES + 1] = 0x86;
	p[H_FRAMES + 2] = 0xa0;
	p[H_INTRA] = 50;
	p[H_GAP] = 50;
	p[H_PAYLOAD] = 0x5a;	/* 8 bytes of payload, not all zeros */
	fix_crc(p, len);
	rv = fba_decode(p, len, &fs, err, sizeof(err));
	tap_ok(rv == -1 && (double)(clock() - t0) / CLOCKS_PER_SEC < 1,
	    "100000 frames claimed over 8 bytes: refused in %.3f s (%s)",
	    (double)(clock() - t0) / CLOCKS_PER_SEC, err);
	if (rv == 0)
		fap_stream_free(&fs);
	tap_ok(fba_decode(p, FBA_MAX_BYTES + 1, &fs, err, sizeof(err)) == -1 &&
	    strstr(err, "bytes") != NULL, "more than %u bytes refused (%s)",
	    FBA_MAX_BYTES, err);
}

static void
test_encoder_refuses(void)
{
	struct fap_stream	fs;
	struct fba_opts		o;
	uint8_t			*a = NULL;
	size_t			la;
	char			err[256];

	make_stream(&fs, 30, 25);
	snprintf(fs.name, sizeof(fs.name), "two words");
	tap_ok(fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == -1 &&
	    strstr(err, "name") != NULL, "a name with a space refused (%s)",
	    err);
	snprintf(fs.name, sizeof(fs.name), "ok");
	fs.fps = 1.0 / 3;
	tap_ok(fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == -1 &&
	    strstr(err, "frame rate") != NULL, "1/3 fps refused (%s)", err);
	fs.fps = 25;
	fs.frames[3].value[3] = 1 << 22;
	tap_ok(fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == -1,
	    "a value out of range refused (%s)", err);
	fs.frames[3].value[3] = 0;
	fba_opts_init(&o);
	o.intra = 51;
	tap_ok(fba_encode(&fs, &o, &a, &la, err, sizeof(err)) == -1 &&
	    strstr(err, "intra") != NULL, "an intra period over 2 s refused "
	    "(%s)", err);
	fba_opts_init(&o);
	o.quant[3] = 200;
	tap_ok(fba_encode(&fs, &o, &a, &la, err, sizeof(err)) == -1,
	    "a step multiplier over %d refused (%s)", FBA_MAX_QUANT, err);
	fap_stream_free(&fs);
}

int
main(void)
{
	struct fap_stream	 fs, dec;
	uint8_t			*a;
	size_t			 la;
	char			 err[256];
	const char		*fap = "2.1 x 25 1\n1 0 1 0 0 0 0 0 0 0 0 0 0 "
				    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "
				    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "
				    "0 0 0 0 0 0 0 0 0 0 0 0 0\n0 3 4 40 0 100\n";

	test_round_trips();
	test_shapes();
	make_stream(&fs, 300, 25);
	/* The default name is coded as length 0: the offsets above. */
	snprintf(fs.name, sizeof(fs.name), "livemail");
	if (fba_encode(&fs, NULL, &a, &la, err, sizeof(err)) == -1) {
		tap_ok(0, "encode: %s", err);
		return tap_done();
	}
	fap_stream_free(&fs);
	tap_ok(fba_sniff(a, la) && !fba_sniff(fap, strlen(fap)) &&
	    !fba_sniff(a, 3), "sniff: the magic, not a .fap, not 3 bytes");
	tap_ok(fba_parse_any(a, la, &dec, err, sizeof(err)) == 0 &&
	    dec.nframes == 300, "parse_any reads .fba");
	fap_stream_free(&dec);
	tap_ok(fba_parse_any(fap, strlen(fap), &dec, err, sizeof(err)) == 0 &&
	    dec.frames[0].value[3] == 100, "parse_any reads .fap");
	fap_stream_free(&dec);
	tap_ok(fba_crc32("123456789", 9) == 0xcbf43926u, "CRC-32 check value");
	test_truncated_flipped(a, la);
	test_header_fields(a, la);
	test_corrupt_payload(a, la);
	free(a);
	test_absurd();
	test_encoder_refuses();
	return tap_done();
}
