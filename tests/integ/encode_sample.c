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
 * Write the synthetic talking face of tests/unit/media_synth.h as
 * DIR/s.wav, s.gif, s.3gp, s.mp4 and a still s-still.gif, for the
 * ffprobe checks in tests/integ/encoders_ffprobe.sh.
 * Usage: encode_sample DIR SECONDS [FPS]
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavutil/log.h>

#include "gif_enc.h"
#include "media_synth.h"
#include "video_enc.h"
#include "wav.h"
#include "testfile.h"

#define RATE	22050

int
main(int argc, char *argv[])
{
	struct video_enc	*v3, *v4;
	struct gif_enc		*g;
	struct image		 im;
	int16_t			*pcm;
	uint8_t			*buf;
	size_t			 n, len;
	char			 err[256], p3[1024], p4[1024];
	int			 fps, k, nframes;
	double			 secs;

	if (argc < 3 || (secs = atof(argv[2])) <= 0 || secs > 120) {
		fprintf(stderr, "usage: encode_sample DIR SECONDS [FPS]\n");
		return 2;
	}
	fps = argc > 3 ? atoi(argv[3]) : 12;
	av_log_set_level(AV_LOG_ERROR);
	n = (size_t)(secs * RATE);
	if ((pcm = malloc(n * sizeof(*pcm))) == NULL)
		return 1;
	media_synth_pcm(pcm, n, RATE, 0);
	if (wav_write(pcm, n, RATE, &buf, &len, err, sizeof(err)) == -1 ||
	    testfile_write(argv[1], "s.wav", buf, len) == -1) {
		fprintf(stderr, "wav: %s\n", err);
		return 1;
	}
	free(buf);
	snprintf(p3, sizeof(p3), "%s/s.3gp", argv[1]);
	snprintf(p4, sizeof(p4), "%s/s.mp4", argv[1]);
	if (image_alloc(&im, 176, 144, 3) == -1 ||
	    (g = gif_enc_open(176, 144, fps, GIF_ENC_LOOP_FOREVER, err,
	    sizeof(err))) == NULL ||
	    (v3 = video_enc_open(VIDEO_3GP, 176, 144, fps, RATE, p3, err,
	    sizeof(err))) == NULL ||
	    (v4 = video_enc_open(VIDEO_MP4, 176, 144, fps, RATE, p4, err,
	    sizeof(err))) == NULL) {
		fprintf(stderr, "open: %s\n", err);
		return 1;
	}
	/* The pipeline's order: all the speech first, then the frames. */
	if (video_enc_audio(v3, pcm, n, err, sizeof(err)) == -1 ||
	    video_enc_audio(v4, pcm, n, err, sizeof(err)) == -1) {
		fprintf(stderr, "audio: %s\n", err);
		return 1;
	}
	nframes = (int)(secs * fps + 0.5);
	for (k = 0; k < nframes; k++) {
		media_synth_face(&im, k, fps, 1);
		if (gif_enc_frame(g, &im, err, sizeof(err)) == -1 ||
		    video_enc_frame(v3, &im, err, sizeof(err)) == -1 ||
		    video_enc_frame(v4, &im, err, sizeof(err)) == -1) {
			fprintf(stderr, "frame %d: %s\n", k, err);
			return 1;
		}
	}
	if (video_enc_close(v3, err, sizeof(err)) == -1 ||
	    video_enc_close(v4, err, sizeof(err)) == -1 ||
	    gif_enc_close(g, &buf, &len, err, sizeof(err)) == -1 ||
	    testfile_write(argv[1], "s.gif", buf, len) == -1) {
		fprintf(stderr, "close: %s\n", err);
		return 1;
	}
	free(buf);
	media_synth_face(&im, 0, fps, 0);
	if (gif_enc_still(&im, &buf, &len, err, sizeof(err)) == -1 ||
	    testfile_write(argv[1], "s-still.gif", buf, len) == -1) {
		fprintf(stderr, "still: %s\n", err);
		return 1;
	}
	free(buf);
	image_free(&im);
	free(pcm);
	return 0;
}
