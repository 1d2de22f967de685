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
 * Fuzz target: the .fap reader (livemail-fap(5)). Whatever it accepts
 * must pass fap_frame_check(), write, and read back to the same frames.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fap.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct fap_stream	fs, back;
	char			err[256], *out;
	size_t			len, i;
	int			k;

	if (fap_file_parse(data, size, &fs, err, sizeof(err)) == -1)
		return 0;
	fuzz_valid = 1;
	for (i = 0; i < fs.nframes; i++)
		if (fap_frame_check(&fs.frames[i], err, sizeof(err)) == -1)
			abort();
	if (fap_file_write(&fs, &out, &len, err, sizeof(err)) == -1)
		abort();
	if (fap_file_parse(out, len, &back, err, sizeof(err)) == -1 ||
	    back.nframes != fs.nframes)
		abort();
	for (i = 0; i < fs.nframes; i++)
		for (k = 3; k <= FAP_COUNT; k++)
			if (fs.frames[i].set[k] != back.frames[i].set[k] ||
			    (fs.frames[i].set[k] && fs.frames[i].value[k] !=
			    back.frames[i].value[k]))
				abort();
	fap_stream_free(&back);
	fap_stream_free(&fs);
	free(out);
	return 0;
}
