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
 * WAV (RIFF WAVE, Microsoft/IBM Multimedia Programming Interface 1.0,
 * 1991): the speech as 16-bit PCM mono, written into memory, and a
 * reader that does no I/O for tests and tools.
 */

#ifndef LM_WAV_H
#define LM_WAV_H

#include <stddef.h>
#include <stdint.h>

#define WAV_HEADER_LEN	44	/* RIFF, fmt (16 bytes), data headers */
#define WAV_MAX_BYTES	(64u * 1024 * 1024)	/* reader's limit */
#define WAV_MAX_RATE	384000
#define WAV_MAX_CHANNELS 8

/* A parsed WAV: points into the caller's buffer, which must outlive it. */
struct wav {
	int		 rate;		/* sample frames per second */
	int		 channels;	/* 1 .. WAV_MAX_CHANNELS */
	int		 bits;		/* 8 (unsigned) or 16 */
	size_t		 nframes;	/* sample frames in data */
	const uint8_t	*data;		/* little-endian */
};

/*
 * Fill hdr with the header of a 16-bit PCM mono WAV holding n samples at
 * rate Hz, for writers that stream the samples after it. -1 if n or rate
 * do not fit the 32-bit RIFF sizes.
 */
int	wav_header(uint8_t hdr[WAV_HEADER_LEN], size_t n, int rate);

/*
 * Write n samples at rate Hz as a 16-bit PCM mono WAV into a new buffer
 * (*out, *len; the caller frees *out). -1 and a reason in err on bad
 * arguments or out of memory.
 */
int	wav_write(const int16_t *pcm, size_t n, int rate, uint8_t **out,
	    size_t *len, char *err, size_t errlen);

/*
 * Parse a WAV file held in buf: PCM (format 1, or WAVE_FORMAT_EXTENSIBLE
 * with the PCM subformat), 8 or 16 bits, 1 to WAV_MAX_CHANNELS channels.
 * Chunks other than "fmt " and "data" are skipped. -1 and a reason in err
 * on anything else, a truncated file or more than WAV_MAX_BYTES.
 */
int	wav_parse(const void *buf, size_t len, struct wav *w, char *err,
	    size_t errlen);

/*
 * Decode a parsed WAV to 16-bit signed mono (channels averaged) in a new
 * buffer (*pcm, *n samples; the caller frees *pcm; NULL when n is 0).
 * -1 and a reason in err when out of memory.
 */
int	wav_decode(const struct wav *w, int16_t **pcm, size_t *n, char *err,
	    size_t errlen);

#endif
