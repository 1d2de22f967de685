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
 * Fuzz target: the .fba decoder (livemail-fba(5)). Each input is tried
 * as it is and with its check sum made right, so the mutations reach
 * the payload; whatever decodes must pass fap_frame_check(), and code
 * losslessly back to the same frames.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fap.h"
#include "fba.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static void
fuzz_fba_one(const uint8_t *data, size_t size)
{
	struct fap_stream	fs, back;
	struct fba_opts		o;
	char			err[256];
	uint8_t			*out;
	size_t			len, i;
	int			k;

	if (fba_decode(data, size, &fs, err, sizeof(err)) == -1)
		return;
	fuzz_valid = 1;
	for (i = 0; i < fs.nframes; i++)
		if (fap_frame_check(&fs.frames[i], err, sizeof(err)) == -1)
			abort();
	fba_opts_init(&o);
	o.lossless = 1;
	if (fba_encode(&fs, &o, &out, &len, err, sizeof(err)) == -1 ||
	    fba_decode(out, len, &back, err, sizeof(err)) == -1 ||
	    back.nframes != fs.nframes)
		abort();
	for (i = 0; i < fs.nframes; i++)
		for (k = 1; k <= FAP_COUNT; k++)
			if (fs.frames[i].set[k] != back.frames[i].set[k] ||
			    (k > 2 && fs.frames[i].set[k] &&
			    fs.frames[i].value[k] != back.frames[i].value[k]))
				abort();
	fap_stream_free(&back);
	fap_stream_free(&fs);
	free(out);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	uint8_t		*p;
	uint32_t	 c;

	fuzz_fba_one(data, size);
	if (size < 8 || size > FBA_MAX_BYTES || (p = malloc(size)) == NULL)
		return 0;
	memcpy(p, data, size);
	c = fba_crc32(p, size - 4);
	p[size - 4] = (uint8_t)(c >> 24);
	p[size - 3] = (uint8_t)(c >> 16);
	p[size - 2] = (uint8_t)(c >> 8);
	p[size - 1] = (uint8_t)c;
	fuzz_fba_one(p, size);
	free(p);
	return 0;
}
