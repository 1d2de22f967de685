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
 * bench_adapt: the adaptation alone (mask to adapted model, the paper's
 * 7.16 s step) and one frame of the player, median of many runs.
 * Usage: bench_adapt [model.lmm]; by default $LM_DATADIR/head.lmm.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "clock.h"
#include "face_adapt.h"
#include "face_model.h"
#include "mask.h"
#include "synth_face.h"

#define RUNS		1001
#define PAPER_ADAPT	7.16	/* s, Athlon XP 2800+ (MobiSys 2005) */

int
main(int argc, char *argv[])
{
	static double		 t[RUNS];
	struct face_model	 g, a;
	struct fap_frame	 f;
	struct mask		 mk;
	struct mesh		 cur;
	const char		*dir = getenv("LM_DATADIR");
	char			 path[1024], err[256];
	int			 i;

	if (argc > 1)
		snprintf(path, sizeof(path), "%s", argv[1]);
	else
		snprintf(path, sizeof(path), "%s/head.lmm",
		    dir != NULL ? dir : LM_DATADIR);
	if (face_model_load(path, &g, err, sizeof(err)) == -1) {
		fprintf(stderr, "bench_adapt: %s\n", err);
		return 1;
	}
	mask_default(512, 512, &mk);
	for (i = 0; i < RUNS; i++) {
		double	t0 = clock_mono_sec();

		if (face_adapt(&g, &mk, 512, 512, &a, err, sizeof(err)) != 0) {
			fprintf(stderr, "bench_adapt: %s\n", err);
			return 1;
		}
		t[i] = clock_mono_sec() - t0;
		if (i + 1 < RUNS)
			face_model_free(&a);
	}
	bench_sort(t, RUNS);
	printf("adapt: %zu vertices, %zu triangles, 512x512 mask: median "
	    "%.3f ms (min %.3f), %.0f times faster than the paper's %.2f s\n",
	    g.mesh.nverts, g.mesh.ntris, t[RUNS / 2] * 1e3, t[0] * 1e3,
	    PAPER_ADAPT / t[RUNS / 2], PAPER_ADAPT);

	/* One frame of the player: a viseme, an expression, 60 FAPs. */
	synth_face_busy_frame(&f, 10, 40, 50);
	face_model_mesh_init(&a, &cur);
	for (i = 0; i < RUNS; i++) {
		double	t0 = clock_mono_sec();

		face_model_deform(&a, &f, &cur);
		t[i] = clock_mono_sec() - t0;
	}
	bench_sort(t, RUNS);
	printf("deform: one frame with 62 FAPs: median %.1f us\n",
	    t[RUNS / 2] * 1e6);
	mesh_free(&cur);
	face_model_free(&a);
	face_model_free(&g);
	return 0;
}
