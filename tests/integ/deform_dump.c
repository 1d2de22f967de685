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
 * deform_dump MODEL.lmm FILE.fap: every frame of the stream through
 * face_model_deform(), the vertex positions as native float32 on
 * standard output (frames x vertices x 3), for player_deform.sh to hold
 * wml/player.js's deformation against.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_model.h"
#include "fap.h"
#include "file.h"

int
main(int argc, char *argv[])
{
	struct face_model	 m;
	struct fap_stream	 fs;
	struct mesh		 cur;
	char			 err[512], *buf;
	size_t			 len, k;

	if (argc != 3) {
		fprintf(stderr, "usage: deform_dump MODEL.lmm FILE.fap\n");
		return 2;
	}
	if (face_model_load(argv[1], &m, err, sizeof(err)) == -1 ||
	    file_read(argv[2], 16 << 20, &buf, &len, err, sizeof(err)) == -1) {
		fprintf(stderr, "deform_dump: %s\n", err);
		return 1;
	}
	if (fap_file_parse(buf, len, &fs, err, sizeof(err)) == -1) {
		fprintf(stderr, "deform_dump: %s: %s\n", argv[2], err);
		return 1;
	}
	free(buf);
	memset(&cur, 0, sizeof(cur));
	if (face_model_mesh_init(&m, &cur) == -1)
		return 1;
	for (k = 0; k < fs.nframes; k++) {
		if (face_model_deform(&m, &fs.frames[k], &cur) == -1)
			return 1;
		fwrite(cur.pos, sizeof(float), cur.nverts * 3, stdout);
	}
	mesh_free(&cur);
	fap_stream_free(&fs);
	face_model_free(&m);
	return fflush(stdout) == 0 ? 0 : 1;
}
