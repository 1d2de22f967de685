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
 * bench_raster: frames per second of the rasteriser and of the three
 * render modes for a ~500-triangle face at 176x144 (MMS) and 512x512.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "clock.h"
#include "face_render.h"
#include "raster.h"
#include "synth_face.h"

#define RUNS	400

static void
report(const char *what, int w, int h, double *t, int n)
{
	double	m = bench_median(t, (size_t)n);

	printf("%-28s %4dx%-4d %8.3f ms/frame %9.0f fps\n", what, w, h,
	    m * 1e3, 1 / m);
}

/* A jaw that opens and closes over the runs, so frames differ. */
static void
animate(const struct synth_face *s, const struct mesh *neutral,
    struct mesh *cur, int i)
{
	memcpy(cur->pos, neutral->pos, neutral->nverts * 3 * sizeof(float));
	synth_face_jaw(s, cur, 1 + 0.25 * sin(i * 0.3));
}

static int
bench_size(const struct synth_face *s, const struct image *photo,
    const struct mesh *neutral, int w, int h)
{
	struct raster_target	 t;
	struct raster_camera	 c;
	struct raster_opts	 ro;
	struct face_render_opts	 o;
	struct face_render	 fr;
	struct mesh		 cur;
	static const uint8_t	 clr[4] = { 0, 0, 0, 0 };
	static const int	 modes[3] = { FACE_RENDER_PHOTO,
				    FACE_RENDER_FACE, FACE_RENDER_3D };
	static const char	*names[3] = { "face_render photo (jaw)",
				    "face_render face", "face_render 3d" };
	double			 tm[RUNS], t0;
	char			 err[256];
	int			 i, k;

	if (raster_target_init(&t, w, h) == -1 ||
	    raster_camera_ortho(&c, 0, 0, photo->w, photo->h, w, h,
	    RASTER_FIT_LETTERBOX) == -1 || mesh_copy(&cur, neutral) == -1) {
		fprintf(stderr, "bench_raster: out of memory\n");
		return -1;
	}
	raster_opts_defaults(&ro);
	ro.tex = photo;
	for (i = 0; i < RUNS; i++) {
		animate(s, neutral, &cur, i);
		t0 = clock_mono_sec();
		raster_target_clear(&t, clr);
		raster_draw(&t, &c, &cur, &ro, err, sizeof(err));
		tm[i] = clock_mono_sec() - t0;
	}
	report("clear + raster_draw", w, h, tm, RUNS);
	raster_target_free(&t);

	for (k = 0; k < 3; k++) {
		face_render_opts_defaults(&o);
		o.mode = modes[k];
		o.w = w;
		o.h = h;
		t0 = clock_mono_sec();
		if (face_render_init(&fr, &o, neutral, photo, err,
		    sizeof(err)) == -1) {
			fprintf(stderr, "bench_raster: %s\n", err);
			return -1;
		}
		if (k == 0)
			printf("%-28s %4dx%-4d %8.3f ms (once per character)"
			    "\n", "face_render_init + plate", w, h,
			    (clock_mono_sec() - t0) * 1e3);
		for (i = 0; i < RUNS; i++) {
			animate(s, neutral, &cur, i);
			if (k == 2)
				synth_face_yaw(s, &cur, 20 * sin(i * 0.2));
			t0 = clock_mono_sec();
			face_render_frame(&fr, &cur, err, sizeof(err));
			tm[i] = clock_mono_sec() - t0;
		}
		report(names[k], w, h, tm, RUNS);
		face_render_free(&fr);
	}
	mesh_free(&cur);
	return 0;
}

int
main(void)
{
	struct synth_face	s;
	struct image		photo;
	struct mesh		neutral;

	synth_face_defaults(&s, 512, 512);
	s.sectors = 24;
	s.rings = 11;
	if (synth_face_photo(&s, &photo) == -1 ||
	    synth_face_mesh(&s, &neutral) == -1) {
		fprintf(stderr, "bench_raster: out of memory\n");
		return 1;
	}
	printf("bench_raster: %zu triangles, %zu vertices, photo %dx%d, "
	    "median of %d frames\n", neutral.ntris, neutral.nverts, photo.w,
	    photo.h, RUNS);
	if (bench_size(&s, &photo, &neutral, 176, 144) == -1 ||
	    bench_size(&s, &photo, &neutral, 512, 512) == -1)
		return 1;
	mesh_free(&neutral);
	image_free(&photo);
	return 0;
}
