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
 * Fuzz target: core/msg/gsm.c's decoders (septets, UCS-2, Latin-1, the UDH)
 * on any octets, and its encoders on what they produce: decoded text
 * is valid UTF-8, text the alphabet takes encodes and decodes to
 * itself, and split parts join to the whole.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static char		text[4 * 4096 + 1], back[4 * 4096 + 1];
static uint8_t		enc[2 * 4096 * 2], sept[4096], packed[4096];
static struct gsm_part	parts[GSM_PARTS_MAX];

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct gsm_udh	h;
	enum gsm_coding	c;
	long		n, m;
	size_t		i, k, np;
	int		nparts;

	if (size > 4096)
		size = 4096;
	gsm_udh_parse(data, size, &h);
	if ((n = gsm_decode(data, size, text, sizeof(text))) < 0)
		abort();
	if (gsm_ucs2_encode(text, (size_t)n, enc, sizeof(enc), NULL, 0) < 0)
		abort();
	if ((n = gsm_ucs2_decode(data, size, text, sizeof(text))) < 0)
		abort();
	m = gsm_ucs2_encode(text, (size_t)n, enc, sizeof(enc), NULL, 0);
	if (m < 0 || gsm_ucs2_decode(enc, (size_t)m, back, sizeof(back)) != n ||
	    strcmp(back, text) != 0)
		abort();
	if (gsm_latin1_decode(data, size, text, sizeof(text)) < 0)
		abort();

	/* Septets: pack and unpack. */
	for (i = 0; i < size; i++)
		sept[i] = data[i] & 0x7F;
	np = gsm_pack(sept, size, size % 7, packed, sizeof(packed));
	if (np == 0 && size > 0)
		abort();
	if (gsm_unpack(packed, np, size % 7, enc, size) != size ||
	    memcmp(enc, sept, size) != 0)
		abort();

	/* The input as UTF-8 text. */
	if ((n = gsm_encode((const char *)data, size, sept, sizeof(sept), NULL,
	    0)) >= 0) {
		if (gsm_decode(sept, (size_t)n, text, sizeof(text)) !=
		    (long)size || memcmp(text, data, size) != 0)
			abort();
	}
	nparts = gsm_split_text((const char *)data, size, size, &c, parts,
	    GSM_PARTS_MAX, NULL, 0);
	if (nparts > 0) {
		for (k = 0, i = 0; i < (size_t)nparts; i++) {
			if (parts[i].udh_len > 0 && (gsm_udh_parse(parts[i].udh,
			    parts[i].udh_len, &h) == -1 || (nparts > 1 &&
			    (!h.concat || h.seq != i + 1))))
				abort();
			memcpy(enc + k, parts[i].data, parts[i].data_len);
			k += parts[i].data_len;
		}
		if (c == GSM_CODING_7BIT)
			n = gsm_decode(enc, k, text, sizeof(text));
		else
			n = gsm_ucs2_decode(enc, k, text, sizeof(text));
		if (n != (long)size || memcmp(text, data, size) != 0)
			abort();
	}
	return 0;
}
