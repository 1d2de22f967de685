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
 * mkmesh DIR: write the writers' test mesh as DIR/face.wrl, DIR/face.glb
 * and DIR/texture.png for the integration tests (view3dscene's
 * tovrmlx3d, the Khronos glTF validator), and print its counts.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gltf_model.h"
#include "image.h"
#include "mesh.h"
#include "png.h"
#include "testmesh.h"
#include "vrml.h"
#include "testfile.h"

int
main(int argc, char *argv[])
{
	struct mesh		 m;
	struct image		 tex;
	struct vrml_opts	 vo;
	struct gltf_model_mesh_opts	 go;
	uint8_t			*png, *wrl, *glb;
	size_t			 pnglen, wrllen, glblen, i, ntex = 0;
	char			 err[256];
	double			 size = 0;

	if (argc < 2 || argc > 3) {
		fprintf(stderr, "usage: mkmesh DIR [size-in-metres]\n");
		return 2;
	}
	if (argc == 3)
		size = strtod(argv[2], NULL);
	if (testmesh_make(&m, 14, 20) == -1 ||
	    testmesh_texture(&tex, 256, 256) == -1) {
		fprintf(stderr, "mkmesh: out of memory\n");
		return 1;
	}
	memset(&vo, 0, sizeof(vo));
	vo.size = size;
	if (png_encode(&tex, &png, &pnglen, err, sizeof(err)) == -1 ||
	    vrml_write(&m, &vo, &wrl, &wrllen, err, sizeof(err)) == -1) {
		fprintf(stderr, "mkmesh: %s\n", err);
		return 1;
	}
	memset(&go, 0, sizeof(go));
	go.png = png;
	go.pnglen = pnglen;
	go.size = size;
	if (gltf_model_write_mesh(&m, &go, &glb, &glblen, err, sizeof(err)) == -1) {
		fprintf(stderr, "mkmesh: %s\n", err);
		return 1;
	}
	if (testfile_write(argv[1], "texture.png", png, pnglen) == -1 ||
	    testfile_write(argv[1], "face.wrl", wrl, wrllen) == -1 ||
	    testfile_write(argv[1], "face.glb", glb, glblen) == -1)
		return 1;
	for (i = 0; i < m.ntris; i++)
		ntex += m.materials[m.mat[i]].textured != 0;
	printf("vertices %zu\ntriangles %zu\ntextured %zu\n", m.nverts,
	    m.ntris, ntex);
	free(png);
	free(wrl);
	free(glb);
	image_free(&tex);
	mesh_free(&m);
	return 0;
}
