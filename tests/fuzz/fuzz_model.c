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

/* Fuzz target: the livemail-model(5) parser, writer and player. */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "face_model.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct face_model	 m, m2;
	struct fap_frame	 f;
	struct mesh		 cur;
	uint8_t			*out;
	size_t			 outlen, i;
	char			 err[256];
	int			 n;

	if (face_model_parse(data, size, &m, err, sizeof(err)) == -1)
		return 0;
	fuzz_valid = 1;
	if (face_model_write(&m, &out, &outlen, err, sizeof(err)) == 0) {
		/* What the writer writes, the parser reads. */
		if (face_model_parse(out, outlen, &m2, err, sizeof(err)) == -1)
			abort();
		face_model_free(&m2);
		free(out);
	}
	memset(&f, 0, sizeof(f));
	for (n = 1, i = 0; n <= FAP_COUNT; n++, i++) {
		f.set[n] = 1;
		f.value[n] = (int32_t)(data[i % size] * 97) - 12000;
	}
	f.viseme.select1 = data[0] % 20;
	f.viseme.blend = data[size / 2] % 80;
	f.expression.select1 = data[size - 1] % 9;
	f.expression.intensity1 = data[size / 3] % 70;
	if (face_model_mesh_init(&m, &cur) == 0) {
		face_model_deform(&m, &f, &cur);
		mesh_free(&cur);
	}
	face_model_free(&m);
	return 0;
}
