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
 * Encoder bench: time per second of output and size for GIF, 3GP and
 * MP4 at 176x144 (default 12 fps, 10 s) on the synthetic talking face of
 * tests/unit/media_synth.h, frames made beforehand so only encoding is
 * timed. Prints the median of -n runs, wall and CPU.
 * Usage: bench_encode [-n runs] [-s seconds] [-f fps] [-w sway_pixels]
 */

#include <sys/resource.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "bench.h"
#include "clock.h"
#include "gif_enc.h"
#include "media_synth.h"
#include "video_enc.h"

#define RATE	22050
#define MAXRUNS	51

enum kind { KIND_GIF, KIND_3GP, KIND_MP4, KIND_N };

static const char *const kind_name[KIND_N] = { "gif", "3gp", "mp4" };

static long
encode(enum kind kind, struct image *frames, int nframes, int fps,
    const int16_t *pcm, size_t n, const char *path)
{
	struct video_enc	*v;
	struct gif_enc		*g;
	uint8_t			*buf;
	size_t			 len;
	char			 err[256];
	FILE			*fp;
	long			 size = -1;
	int			 k;

	if (kind == KIND_GIF) {
		if ((g = gif_enc_open(frames[0].w, frames[0].h, fps,
		    GIF_ENC_LOOP_FOREVER, err, sizeof(err))) == NULL)
			goto fail;
		for (k = 0; k < nframes; k++)
			if (gif_enc_frame(g, &frames[k], err,
			    sizeof(err)) == -1)
				break;
		if (gif_enc_close(g, &buf, &len, err, sizeof(err)) == -1)
			goto fail;
		free(buf);
		return (long)len;
	}
	if ((v = video_enc_open(kind == KIND_3GP ? VIDEO_3GP : VIDEO_MP4,
	    frames[0].w, frames[0].h, fps, RATE, path, err, sizeof(err))) ==
	    NULL)
		goto fail;
	if (video_enc_audio(v, pcm, n, err, sizeof(err)) == -1) {
		video_enc_abort(v);
		goto fail;
	}
	for (k = 0; k < nframes; k++)
		if (video_enc_frame(v, &frames[k], err, sizeof(err)) == -1) {
			video_enc_abort(v);
			goto fail;
		}
	if (video_enc_close(v, err, sizeof(err)) == -1)
		goto fail;
	if ((fp = fopen(path, "rb")) != NULL) {
		fseek(fp, 0, SEEK_END);
		size = ftell(fp);
		fclose(fp);
	}
	unlink(path);
	return size;
fail:
	fprintf(stderr, "bench_encode: %s: %s\n", kind_name[kind], err);
	return -1;
}

int
main(int argc, char *argv[])
{
	struct image	*frames;
	struct rusage	 ru;
	int16_t		*pcm;
	double		 wall[MAXRUNS], cpu[MAXRUNS], t0, c0;
	double		 secs = 10, sway = 1;
	char		 dir[64], path[128];
	size_t		 n;
	long		 size = 0;
	int		 runs = 5, fps = 12, nframes, k, r;
	enum kind	 kind;
	const struct bench_opt	 opts[] = {
		{ .ch = 'f', .i = &fps }, { .ch = 'n', .i = &runs },
		{ .ch = 's', .d = &secs }, { .ch = 'w', .d = &sway },
		{ .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, "usage: bench_encode [-n runs] "
	    "[-s seconds] [-f fps] [-w sway]\n") == -1)
		return 2;
	if (runs < 1 || runs > MAXRUNS || secs <= 0 || secs > 120 ||
	    fps < 1 || fps > 30) {
		fprintf(stderr, "bench_encode: bad arguments\n");
		return 2;
	}
	av_log_set_level(AV_LOG_ERROR);
	snprintf(dir, sizeof(dir), "/tmp/bench_encode.XXXXXX");
	if (mkdtemp(dir) == NULL) {
		perror("mkdtemp");
		return 1;
	}
	nframes = (int)(secs * fps + 0.5);
	n = (size_t)(secs * RATE);
	frames = calloc((size_t)nframes, sizeof(*frames));
	pcm = malloc(n * sizeof(*pcm));
	if (frames == NULL || pcm == NULL)
		return 1;
	for (k = 0; k < nframes; k++) {
		if (image_alloc(&frames[k], 176, 144, 3) == -1)
			return 1;
		media_synth_face(&frames[k], k, fps, sway);
	}
	media_synth_pcm(pcm, n, RATE, 0);
	printf("# bench_encode: 176x144, %d fps, %.1f s, head sway %.1f px, "
	    "median of %d runs\n", fps, secs, sway, runs);
	printf("%-4s %12s %12s %10s %10s %12s\n", "kind", "wall ms/s",
	    "cpu ms/s", "bytes", "kbit/s", "bytes/10 s");
	for (kind = 0; kind < KIND_N; kind++) {
		snprintf(path, sizeof(path), "%s/b.%s", dir, kind_name[kind]);
		for (r = 0; r < runs; r++) {
			t0 = clock_mono_sec();
			c0 = bench_cpu();
			size = encode(kind, frames, nframes, fps, pcm, n, path);
			wall[r] = (clock_mono_sec() - t0) * 1000 / secs;
			cpu[r] = (bench_cpu() - c0) * 1000 /
			    secs;
			if (size < 0)
				return 1;
		}
		printf("%-4s %12.2f %12.2f %10ld %10.1f %12.0f\n",
		    kind_name[kind], bench_median(wall, (size_t)runs),
		    bench_median(cpu, (size_t)runs), size,
		    size * 8 / secs / 1000, size * 10 / secs);
	}
	getrusage(RUSAGE_SELF, &ru);
	printf("# peak RSS %.1f MiB (frames held for timing: %.1f MiB)\n",
	    ru.ru_maxrss / 1024.0, nframes * 176.0 * 144 * 3 / 1048576);
	for (k = 0; k < nframes; k++)
		image_free(&frames[k]);
	free(frames);
	free(pcm);
	rmdir(dir);
	return 0;
}
