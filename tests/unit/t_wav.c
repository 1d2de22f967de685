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

/* Unit tests of core/media/wav.c: the writer's exact bytes, round trips, every
 * reader error. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "wav.h"

/* 2 samples (1, -2) at 8000 Hz, written by hand from the RIFF spec. */
static const uint8_t golden[] = {
	'R', 'I', 'F', 'F', 40, 0, 0, 0, 'W', 'A', 'V', 'E',
	'f', 'm', 't', ' ', 16, 0, 0, 0, 1, 0, 1, 0,
	0x40, 0x1f, 0, 0, 0x80, 0x3e, 0, 0, 2, 0, 16, 0,
	'd', 'a', 't', 'a', 4, 0, 0, 0, 1, 0, 0xfe, 0xff
};

static void
put32(uint8_t *p, uint32_t v)
{
	p[0] = v & 0xff;
	p[1] = (v >> 8) & 0xff;
	p[2] = (v >> 16) & 0xff;
	p[3] = v >> 24;
}

/* Build a WAV from a fmt chunk body and a data body, with extra chunks. */
static size_t
build(uint8_t *buf, const uint8_t *fmt, size_t fmtlen, const uint8_t *data,
    size_t datalen, int list_first)
{
	size_t	n = 12;

	memcpy(buf, "RIFF\0\0\0\0WAVE", 12);
	if (list_first) {
		/* An odd-sized chunk and its pad byte before fmt. */
		memcpy(buf + n, "LIST\3\0\0\0abc\0", 12);
		n += 12;
	}
	memcpy(buf + n, "fmt ", 4);
	put32(buf + n + 4, (uint32_t)fmtlen);
	memcpy(buf + n + 8, fmt, fmtlen);
	n += 8 + fmtlen;
	memcpy(buf + n, "data", 4);
	put32(buf + n + 4, (uint32_t)datalen);
	memcpy(buf + n + 8, data, datalen);
	n += 8 + datalen;
	put32(buf + 4, (uint32_t)(n - 8));
	return n;
}

static void
bad(const uint8_t *buf, size_t len, const char *want, const char *name)
{
	struct wav	w;
	char		err[256] = "";
	int		rv = wav_parse(buf, len, &w, err, sizeof(err));

	tap_refuses(1, rv, err, want, name);
}

int
main(void)
{
	static const int16_t	 two[2] = { 1, -2 };
	static const uint8_t	 fmt8s[16] = { 1, 0, 2, 0, 0x22, 0x56, 0, 0,
	    0x44, 0xac, 0, 0, 2, 0, 8, 0 };
	static const uint8_t	 ext[40] = { 0xfe, 0xff, 1, 0, 0x40, 0x1f,
	    0, 0, 0x80, 0x3e, 0, 0, 2, 0, 16, 0, 22, 0, 16, 0, 4, 0, 0, 0,
	    1, 0, 0, 0, 0, 0, 0x10, 0, 0x80, 0, 0, 0xaa, 0, 0x38, 0x9b,
	    0x71 };
	/* One octet of the golden fmt chunk changed: what is refused. */
	static const struct {
		int		 at;
		uint8_t		 v;
		const char	*want, *name;
	} fmtbad[] = {
		{ 0, 3, "not PCM", "IEEE float" },
		{ 2, 0, "0 channels", "0 channels" },
		{ 14, 24, "24 bits", "24-bit samples" },
		{ 12, 4, "inconsistent", "a wrong block align" },
	};
	uint8_t			 data8[4] = { 128, 255, 0, 128 };
	uint8_t			*out, buf[256], fmt[40];
	int16_t			*pcm, big[1000];
	size_t			 len, n, i;
	struct wav		 w;
	char			 err[256];
	uint8_t			 hdr[WAV_HEADER_LEN];

	tap_ok(wav_write(two, 2, 8000, &out, &len, err, sizeof(err)) == 0 &&
	    len == sizeof(golden) && memcmp(out, golden, len) == 0,
	    "writes the hand-made 2-sample WAV byte for byte");
	free(out);
	tap_ok(wav_parse(golden, sizeof(golden), &w, err, sizeof(err)) == 0 &&
	    w.rate == 8000 && w.channels == 1 && w.bits == 16 &&
	    w.nframes == 2, "reads it back: 8000 Hz mono 16-bit 2 frames");
	tap_ok(wav_decode(&w, &pcm, &n, err, sizeof(err)) == 0 && n == 2 &&
	    pcm[0] == 1 && pcm[1] == -2, "decodes 1, -2");
	free(pcm);

	for (i = 0; i < 1000; i++)
		big[i] = (int16_t)(i * 65 - 32768);
	tap_ok(wav_write(big, 1000, 22050, &out, &len, err, sizeof(err)) ==
	    0 && wav_parse(out, len, &w, err, sizeof(err)) == 0 &&
	    wav_decode(&w, &pcm, &n, err, sizeof(err)) == 0 && n == 1000 &&
	    memcmp(pcm, big, sizeof(big)) == 0 && w.rate == 22050,
	    "1000 samples at 22050 Hz round-trip");
	free(pcm);
	tap_ok(len == WAV_HEADER_LEN + 2000 && out[4] == (uint8_t)(2036 &
	    0xff) && out[5] == 2036 >> 8, "RIFF size 2036 for 2000 data bytes");
	free(out);
	tap_ok(wav_write(NULL, 0, 8000, &out, &len, err, sizeof(err)) == 0 &&
	    len == WAV_HEADER_LEN && wav_parse(out, len, &w, err,
	    sizeof(err)) == 0 && w.nframes == 0 && wav_decode(&w, &pcm, &n,
	    err, sizeof(err)) == 0 && pcm == NULL && n == 0,
	    "an empty WAV is 44 bytes and reads back empty");
	free(out);
	tap_ok(wav_write(two, 2, 0, &out, &len, err, sizeof(err)) == -1 &&
	    out == NULL, "writer refuses rate 0");
	tap_ok(wav_header(hdr, (size_t)UINT32_MAX, 8000) == -1,
	    "header refuses 4 G samples");

	len = build(buf, fmt8s, 16, data8, 4, 1);
	tap_ok(wav_parse(buf, len, &w, err, sizeof(err)) == 0 &&
	    w.channels == 2 && w.bits == 8 && w.rate == 22050 &&
	    w.nframes == 2, "8-bit stereo after an odd LIST chunk");
	if (wav_decode(&w, &pcm, &n, err, sizeof(err)) == -1)
		n = 0;
	tap_ok(n == 2 && pcm[0] == (0 + 127 * 256) / 2 &&
	    pcm[1] == (-128 * 256 + 0) / 2,
	    "8-bit stereo decodes to the channels' mean (%d, %d)",
	    n == 2 ? pcm[0] : 0, n == 2 ? pcm[1] : 0);
	free(pcm);
	len = build(buf, ext, 40, (const uint8_t *)"\1\0\2\0", 4, 0);
	tap_ok(wav_parse(buf, len, &w, err, sizeof(err)) == 0 &&
	    w.nframes == 2, "WAVE_FORMAT_EXTENSIBLE with PCM");

	bad((const uint8_t *)"RIFX", 4, "not a RIFF WAVE", "a 4-byte file");
	bad((const uint8_t *)"RIFF\4\0\0\0WAVX", 12, "not a RIFF WAVE",
	    "WAVX");
	memcpy(buf, golden, sizeof(golden));
	bad(buf, sizeof(golden) - 1, "RIFF size", "a file cut by one byte");
	put32(buf + 4, 36 + 8);
	put32(buf + 40, 12);
	bad(buf, sizeof(golden) + 4, "truncated", "a data chunk past the end");
	for (i = 0; i < sizeof(fmtbad) / sizeof(fmtbad[0]); i++) {
		memcpy(fmt, golden + 20, 16);
		fmt[fmtbad[i].at] = fmtbad[i].v;
		len = build(buf, fmt, 16, data8, 4, 0);
		bad(buf, len, fmtbad[i].want, fmtbad[i].name);
	}
	memcpy(fmt, golden + 20, 16);
	put32(fmt + 4, 0);
	len = build(buf, fmt, 16, data8, 4, 0);
	bad(buf, len, "sample rate 0", "rate 0");
	len = build(buf, golden + 20, 14, data8, 4, 0);
	bad(buf, len, "fmt chunk of 14", "a 14-byte fmt chunk");
	memcpy(fmt, ext, 40);
	fmt[24] = 3;
	len = build(buf, fmt, 40, data8, 4, 0);
	bad(buf, len, "subformat", "an extensible float subformat");
	memcpy(buf, "RIFF\x10\0\0\0WAVEdata\4\0\0\0\1\0\2\0", 24);
	bad(buf, 24, "before fmt", "data before fmt");
	memcpy(buf, "RIFF\x1c\0\0\0WAVEfmt \x10\0\0\0", 20);
	memcpy(buf + 20, golden + 20, 16);
	bad(buf, 36, "no data", "no data chunk");
	bad((const uint8_t *)"RIFF\4\0\0\0WAVE", 12, "no fmt", "no chunks");
	len = build(buf, golden + 20, 16, data8, 4, 0);
	memmove(buf + 36, buf + 12, len - 12);
	memcpy(buf + 12, golden + 12, 24);
	put32(buf + 4, (uint32_t)(len + 24 - 8));
	bad(buf, len + 24, "two fmt", "two fmt chunks");
	bad(golden, (size_t)WAV_MAX_BYTES + 1, "limit", "more than the limit");
	return tap_done();
}
