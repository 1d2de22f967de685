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
 * The binary FAP stream (.fba, livemail-fba(5)): FAPs coded in the
 * manner of MPEG-4 FBA (ISO/IEC 14496-2 7.12): per-frame masks, a
 * quantisation step per FAP, intra frames and predicted frames, an
 * adaptive binary range coder; visemes and expressions carried as such.
 * Skipped frames are rebuilt by linear interpolation. No I/O.
 */

#ifndef LM_FBA_H
#define LM_FBA_H

#include <stddef.h>
#include <stdint.h>

#include "fap.h"

#define FBA_MAGIC		"LFBA"
#define FBA_VERSION		3
#define FBA_MAX_BYTES		(16u * 1024 * 1024)
#define FBA_MAX_INTRA		255	/* frames */
#define FBA_MAX_QUANT		127	/* step multiplier */

struct fba_opts {
	int	lossless;	/* 1: step 1, only exact skips: bit exact */
	int	intra;		/* I-frame period, frames; 0: 2 s (<= 255) */
	int	gap;		/* most frames from a coded one to the next */
	int	tol;		/* skip error allowed, quarter steps */
	/* Step of FAP 3..68 = quant[i] x the Table C-1 step; 0: default. */
	uint8_t	quant[FAP_COUNT + 1];
};

/*
 * The defaults, chosen so that a 25 fps speech track stays under 0.3
 * kbit/s and renders within 35 dB of the exact one (livemail-fba(5)).
 */
void	fba_opts_init(struct fba_opts *o);

/*
 * Codes fs into a malloc'd buffer (*out, *outlen; free() it). o may be
 * NULL (the defaults). -1 with a reason when a frame fails
 * fap_frame_check(), the name is not 1..255 printable bytes without
 * white space, the frame rate is not a whole number of thousandths, an
 * option is out of range, or memory runs out.
 */
int	fba_encode(const struct fap_stream *fs, const struct fba_opts *o,
	    uint8_t **out, size_t *outlen, char *err, size_t errlen);

/*
 * Decodes a .fba stream from memory. On success fills fs (free with
 * fap_stream_free()) and returns 0; else -1 with a reason in err and fs
 * left empty: a bad magic, version or header field, a check sum that
 * does not match, a payload that ends early or decodes to a value out of
 * range, trailing bytes. Work is bounded by the frame count the header
 * gives (at most FAP_FILE_MAX_FRAMES).
 */
int	fba_decode(const void *buf, size_t len, struct fap_stream *fs,
	    char *err, size_t errlen);

/* 1 if buf starts like a .fba stream (its magic), else 0. */
int	fba_sniff(const void *buf, size_t len);

/*
 * A FAP stream from memory by its content: .fba by its magic, else the
 * ASCII .fap (fap_file_parse()). Returns what they return.
 */
int	fba_parse_any(const void *buf, size_t len, struct fap_stream *fs,
	    char *err, size_t errlen);

/* CRC-32 (ISO 3309, the one of zlib and PNG) of len bytes. */
uint32_t	fba_crc32(const void *buf, size_t len);

#endif
