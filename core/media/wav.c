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

/* WAV writer (16-bit PCM mono, into memory) and an I/O-free reader. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "wav.h"

#define WAV_FMT_PCM		0x0001
#define WAV_FMT_EXTENSIBLE	0xfffe

/* The 14 bytes that follow the format tag in KSDATAFORMAT_SUBTYPE_PCM. */
static const uint8_t wav_pcm_guid_tail[14] = {
	0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80, 0x00,
	0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71
};

static void
wav_put16(uint8_t *p, unsigned v)
{
	p[0] = v & 0xff;
	p[1] = (v >> 8) & 0xff;
}

static void
wav_put32(uint8_t *p, uint32_t v)
{
	p[0] = v & 0xff;
	p[1] = (v >> 8) & 0xff;
	p[2] = (v >> 16) & 0xff;
	p[3] = (v >> 24) & 0xff;
}

static unsigned
wav_get16(const uint8_t *p)
{
	return (unsigned)p[0] | (unsigned)p[1] << 8;
}

static uint32_t
wav_get32(const uint8_t *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[3] << 24;
}

/*
 * The canonical header: RIFF, a 16-byte PCM fmt chunk (no cbSize, as
 * format 1 has none), then data; every reader since 1991 takes it.
 */
int
wav_header(uint8_t hdr[WAV_HEADER_LEN], size_t n, int rate)
{
	if (rate <= 0 || rate > WAV_MAX_RATE ||
	    n > (UINT32_MAX - WAV_HEADER_LEN) / 2)
		return -1;
	memcpy(hdr, "RIFF", 4);
	wav_put32(hdr + 4, (uint32_t)(WAV_HEADER_LEN - 8 + n * 2));
	memcpy(hdr + 8, "WAVEfmt ", 8);
	wav_put32(hdr + 16, 16);
	wav_put16(hdr + 20, WAV_FMT_PCM);
	wav_put16(hdr + 22, 1);			/* mono */
	wav_put32(hdr + 24, (uint32_t)rate);
	wav_put32(hdr + 28, (uint32_t)rate * 2);	/* byte rate */
	wav_put16(hdr + 32, 2);			/* block align */
	wav_put16(hdr + 34, 16);		/* bits per sample */
	memcpy(hdr + 36, "data", 4);
	wav_put32(hdr + 40, (uint32_t)(n * 2));
	return 0;
}

int
wav_write(const int16_t *pcm, size_t n, int rate, uint8_t **out,
    size_t *len, char *err, size_t errlen)
{
	uint8_t	 hdr[WAV_HEADER_LEN], *buf, *p;
	size_t	 i;

	*out = NULL;
	*len = 0;
	if (n > 0 && pcm == NULL)
		return err_set(err, errlen, "wav: no samples");
	if (wav_header(hdr, n, rate) == -1)
		return err_set(err, errlen,
		    "wav: %zu samples at %d Hz do not fit a WAV file", n, rate);
	if ((buf = malloc(WAV_HEADER_LEN + n * 2)) == NULL)
		return err_set(err, errlen, "wav: out of memory");
	memcpy(buf, hdr, WAV_HEADER_LEN);
	/* Samples are little-endian whatever the host's byte order. */
	for (i = 0, p = buf + WAV_HEADER_LEN; i < n; i++, p += 2)
		wav_put16(p, (uint16_t)pcm[i]);
	*out = buf;
	*len = WAV_HEADER_LEN + n * 2;
	return 0;
}

static int
wav_parse_fmt(const uint8_t *p, uint32_t size, struct wav *w, char *err,
    size_t errlen)
{
	unsigned	tag, align;
	uint32_t	rate, byterate;

	if (size < 16)
		return err_set(err, errlen, "wav: fmt chunk of %u bytes",
		    (unsigned)size);
	tag = wav_get16(p);
	if (tag == WAV_FMT_EXTENSIBLE) {
		/* WAVEFORMATEXTENSIBLE: cbSize 22, then the subformat. */
		if (size < 40 || wav_get16(p + 16) < 22)
			return err_set(err, errlen,
			    "wav: short WAVE_FORMAT_EXTENSIBLE fmt chunk");
		if (wav_get16(p + 24) != WAV_FMT_PCM ||
		    memcmp(p + 26, wav_pcm_guid_tail,
		    sizeof(wav_pcm_guid_tail)) != 0)
			return err_set(err, errlen,
			    "wav: extensible subformat is not PCM");
	} else if (tag != WAV_FMT_PCM)
		return err_set(err, errlen,
		    "wav: format 0x%04x is not PCM", tag);
	w->channels = (int)wav_get16(p + 2);
	rate = wav_get32(p + 4);
	byterate = wav_get32(p + 8);
	align = wav_get16(p + 12);
	w->bits = (int)wav_get16(p + 14);
	if (w->channels < 1 || w->channels > WAV_MAX_CHANNELS)
		return err_set(err, errlen, "wav: %d channels", w->channels);
	if (rate < 1 || rate > WAV_MAX_RATE)
		return err_set(err, errlen, "wav: sample rate %lu",
		    (unsigned long)rate);
	if (w->bits != 8 && w->bits != 16)
		return err_set(err, errlen, "wav: %d bits per sample",
		    w->bits);
	w->rate = (int)rate;
	if (align != (unsigned)(w->channels * w->bits / 8) ||
	    byterate != rate * align)
		return err_set(err, errlen,
		    "wav: block align %u or byte rate %lu inconsistent",
		    align, (unsigned long)byterate);
	return 0;
}

int
wav_parse(const void *buf, size_t len, struct wav *w, char *err,
    size_t errlen)
{
	const uint8_t	*p = buf, *end;
	uint32_t	 riff, size;
	int		 have_fmt = 0;

	memset(w, 0, sizeof(*w));
	if (len > WAV_MAX_BYTES)
		return err_set(err, errlen, "wav: %zu bytes, limit %u", len,
		    WAV_MAX_BYTES);
	if (len < 12 || memcmp(p, "RIFF", 4) != 0 ||
	    memcmp(p + 8, "WAVE", 4) != 0)
		return err_set(err, errlen, "wav: not a RIFF WAVE file");
	/*
	 * A RIFF size past the end means a cut file; bytes after the RIFF
	 * chunk (tags some tools append) are ignored.
	 */
	riff = wav_get32(p + 4);
	if (riff < 4 || riff > len - 8)
		return err_set(err, errlen,
		    "wav: RIFF size %lu, file has %zu bytes",
		    (unsigned long)riff, len);
	end = p + 8 + riff;
	p += 12;
	/* Chunks are id, size, data, and a pad byte after odd sizes. */
	while (end - p >= 8) {
		size = wav_get32(p + 4);
		if (size > (size_t)(end - p) - 8)
			return err_set(err, errlen,
			    "wav: chunk \"%.4s\" truncated", (const char *)p);
		if (memcmp(p, "fmt ", 4) == 0) {
			if (have_fmt)
				return err_set(err, errlen,
				    "wav: two fmt chunks");
			if (wav_parse_fmt(p + 8, size, w, err, errlen) == -1)
				return -1;
			have_fmt = 1;
		} else if (memcmp(p, "data", 4) == 0) {
			if (!have_fmt)
				return err_set(err, errlen,
				    "wav: data chunk before fmt");
			/* A trailing partial sample frame is dropped. */
			w->data = p + 8;
			w->nframes = size / (size_t)(w->channels * w->bits / 8);
			return 0;
		}
		p += 8 + (size_t)size;
		if ((size & 1) && p < end)
			p++;
	}
	return err_set(err, errlen, "wav: no %s chunk",
	    have_fmt ? "data" : "fmt");
}

int
wav_decode(const struct wav *w, int16_t **pcm, size_t *n, char *err,
    size_t errlen)
{
	const uint8_t	*p = w->data;
	int16_t		*out;
	size_t		 i;
	long		 sum;
	int		 c;

	*pcm = NULL;
	*n = 0;
	if (w->nframes == 0)
		return 0;
	if ((out = calloc(w->nframes, sizeof(*out))) == NULL)
		return err_set(err, errlen, "wav: out of memory");
	for (i = 0; i < w->nframes; i++) {
		sum = 0;
		for (c = 0; c < w->channels; c++) {
			if (w->bits == 8) {
				/* 8-bit samples are unsigned. */
				sum += ((long)*p - 128) * 256;
				p++;
			} else {
				sum += (int16_t)wav_get16(p);
				p += 2;
			}
		}
		out[i] = (int16_t)(sum / w->channels);
	}
	*pcm = out;
	*n = w->nframes;
	return 0;
}
