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
 * The speech alone for the web: Opus in Ogg (RFC 7845) at 12 kbit/s,
 * and AAC in M4A, either coded here or remuxed, not coded again, from
 * the AAC track of an MP4 (video_enc.h). Through libavcodec/libavformat.
 */

#ifndef LM_AUDIO_ENC_H
#define LM_AUDIO_ENC_H

#include <stddef.h>
#include <stdint.h>

enum audio_kind {
	AUDIO_OPUS,	/* libopus, 16 kHz mono, 12 kbit/s VBR, voip, Ogg */
	AUDIO_AAC	/* FFmpeg's aac ("fast" coder), 32 kbit/s, M4A */
};

#define AUDIO_ENC_OPUS_RATE	12000	/* bit/s, the paper's 13 kbit/s */
#define AUDIO_ENC_MAX_SAMPLES	(192000u * 600)

/*
 * Write n samples of 16-bit mono PCM at rate Hz (8000..192000) as kind
 * to path (through a temporary name). -1 and a reason in err.
 */
int	audio_enc_write(enum audio_kind kind, const int16_t *pcm, size_t n,
	    int rate, const char *path, char *err, size_t errlen);

/*
 * Copy the first audio track of the MP4 at mp4 into an M4A at m4a,
 * packet for packet. -1 and a reason in err (no audio track included).
 */
int	audio_enc_remux(const char *mp4, const char *m4a, char *err,
	    size_t errlen);

/*
 * The same for the AMR-NB track of a 3GP, into the AMR file format of
 * RFC 4867 section 5 ("#!AMR\n" and the frames), as MMS carries it.
 */
int	audio_enc_remux_amr(const char *gp3, const char *amr, char *err,
	    size_t errlen);

#endif
