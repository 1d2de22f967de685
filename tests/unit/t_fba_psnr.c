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
 * The .fba stream against its targets (livemail-fba(5)): the 25-word
 * message's FAP track at 25 fps coded with the defaults, its bit rate,
 * and its 3D render at 176x144 (the head framed) against the render of
 * the exact FAPs: PSNR >= 35 dB over all frames, >= 30 dB on each.
 */

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "fba.h"
#include "fba_psnr.h"
#include "tap.h"

#ifndef BENCH_SRCDIR
#define BENCH_SRCDIR	"."
#endif

/* The paper's 0.3 kbit/s (384 bytes over 10.24 s is 0.300). */
#define T_FBA_KBPS_MAX	0.3001

static int
rm_dir(const char *dir)
{
	char	cmd[1024];

	snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
	return system(cmd);
}

/*
 * More 25-word texts, other words and voice pace (issue 14): office
 * words at 8.3 s, and two of short words spoken fast, 25 in 7.0 and
 * 6.6 s, whose visemes change most often.
 */
static const char *const t_fba_texts[] = {
	"The meeting moved to Thursday at nine. Please send me the "
	    "quarterly report before lunch, and remind Peter Smith about "
	    "the new office keys, thanks.",
	"Dear Anna, thanks for the tea. I got home at ten and the cat was "
	    "fine. See you next week, love from Tom and Sue.",
	"My flight lands at six so I will take a cab to your place; keep "
	    "some soup warm for me, and tell the kids hello.",
};

/* Another text as the player deforms it: its rate and PSNR. */
static void
other_text(const struct character *c, const char *text)
{
	struct fap_stream	 fs, dec;
	uint8_t			*buf = NULL;
	size_t			 len = 0, worst;
	double			 secs, kbps, avg, min;
	char			 err[2048];

	if (fba_psnr_track(text, 25, &fs, &secs, err,
	    sizeof(err)) == -1 || fba_encode(&fs, NULL, &buf, &len, err,
	    sizeof(err)) == -1) {
		tap_ok(0, "\"%.20s...\": %s", text, err);
		return;
	}
	kbps = len * 8 / ((double)fs.nframes / fs.fps) / 1000;
	tap_ok(kbps <= T_FBA_KBPS_MAX, "\"%.20s...\", %.2f s: %zu bytes, "
	    "%.3f kbit/s <= 0.3", text, secs, len, kbps);
	if (fba_decode(buf, len, &dec, err, sizeof(err)) == -1 ||
	    fba_psnr_compare(c, &fs, &dec, 176, 144, FBA_PSNR_RENDER, &avg,
	    &min, &worst, err, sizeof(err)) == -1)
		tap_ok(0, "\"%.20s...\": %s", text, err);
	else {
		tap_ok(avg >= 35 && min >= 30, "\"%.20s...\" as the player "
		    "deforms: PSNR %.2f dB over all frames (>= 35), worst "
		    "frame %zu %.2f dB (>= 30)", text, avg, worst, min);
		fap_stream_free(&dec);
	}
	free(buf);
	fap_stream_free(&fs);
}

int
main(void)
{
	struct character	 c;
	struct fap_stream	 fs, dec;
	char			 dir[] = "/tmp/t_fba_psnr.XXXXXX", cdir[256];
	char			 err[2048];
	uint8_t			*buf;
	size_t			 len, worst, k;
	double			 secs, kbps, avg, min;
	int			 rule;

	if (mkdtemp(dir) == NULL) {
		tap_ok(0, "mkdtemp");
		return tap_done();
	}
	snprintf(cdir, sizeof(cdir), "%s/character", dir);
	if (fba_psnr_character(BENCH_SRCDIR, "astronaut-256", cdir, &c, err,
	    sizeof(err)) == -1 || fba_psnr_track(FBA_PSNR_TEXT, 25, &fs,
	    &secs, err, sizeof(err)) == -1) {
		tap_ok(0, "character and speech: %s", err);
		rm_dir(dir);
		return tap_done();
	}
	tap_ok(fs.nframes >= 200, "the 25-word message: %zu frames, %.2f s",
	    fs.nframes, secs);
	tap_ok(fba_encode(&fs, NULL, &buf, &len, err, sizeof(err)) == 0,
	    "encode with the defaults: %s", len ? "ok" : err);
	kbps = len * 8 / ((double)fs.nframes / fs.fps) / 1000;
	tap_ok(kbps <= T_FBA_KBPS_MAX, "%zu bytes: %.3f kbit/s <= %.2f "
	    "(the paper: 0.3)", len, kbps, T_FBA_KBPS_MAX);
	tap_ok(fba_decode(buf, len, &dec, err, sizeof(err)) == 0,
	    "decode: %s", "ok");
	free(buf);
	for (rule = FBA_PSNR_PIPELINE; rule <= FBA_PSNR_RENDER; rule++) {
		const char	*how = rule == FBA_PSNR_PIPELINE ? "as say/play "
				    "deform" : "as render and the player deform";

		if (fba_psnr_compare(&c, &fs, &dec, 176, 144, rule, &avg, &min,
		    &worst, err, sizeof(err)) == -1) {
			tap_ok(0, "render: %s", err);
			continue;
		}
		tap_ok(avg >= 35, "3D 176x144 %s, decoded against exact: "
		    "PSNR %.1f dB over all frames (>= 35)", how, avg);
		tap_ok(min >= 30, "%s: worst frame %zu: %.1f dB (>= 30)", how,
		    worst, min);
	}
	tap_ok(fba_psnr_compare(&c, &fs, &fs, 176, 144, FBA_PSNR_RENDER, &avg,
	    &min, &worst, err, sizeof(err)) == 0 && min == 99, "the "
	    "measure: the exact track against itself is identical");
	for (k = 0; k < sizeof(t_fba_texts) / sizeof(t_fba_texts[0]); k++)
		other_text(&c, t_fba_texts[k]);
	fap_stream_free(&dec);
	fap_stream_free(&fs);
	character_free(&c);
	rm_dir(dir);
	return tap_done();
}
