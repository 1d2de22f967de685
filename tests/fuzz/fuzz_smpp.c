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
 * Fuzz target: what an SMSC can send us. Each input is one PDU through
 * smpp_pdu_unpack(); one that decodes must pack again, and the packed
 * form must decode and pack to itself. deliver_sm bodies then go
 * through the MO and receipt decoders of gateway/smpp.c.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"
#include "smpp.h"
#include "smpp_pdu.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static uint8_t	out1[2 * SMPP_PDU_MAX], out2[2 * SMPP_PDU_MAX];

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct smpp_pdu		 p, q;
	struct smpp_mo		 mo;
	struct smpp_receipt	 r;
	char			 err[256], dump[4096];
	size_t			 n1, n2;
	uint32_t		 len;

	if (smpp_pdu_frame(data, size, &len) == 1 && len < size)
		size = len;
	if (smpp_pdu_unpack(&p, data, size, err, sizeof(err)) != 0)
		return 0;
	fuzz_valid = 1;
	smpp_pdu_dump(&p, dump, sizeof(dump));
	if (smpp_pdu_pack(&p, out1, sizeof(out1), &n1, err, sizeof(err)) != 0)
		abort();
	if (smpp_pdu_unpack(&q, out1, n1, err, sizeof(err)) != 0)
		abort();
	if (smpp_pdu_pack(&q, out2, sizeof(out2), &n2, err, sizeof(err)) != 0 ||
	    n1 != n2 || memcmp(out1, out2, n1) != 0)
		abort();
	if (p.command_id == SMPP_DELIVER_SM || p.command_id == SMPP_DATA_SM) {
		if (smpp_mo_decode(&p, "44", &mo, err, sizeof(err)) == 0 &&
		    (strlen(mo.text) != mo.text_len ||
		    !gsm_utf8_valid(mo.text, mo.text_len)))
			abort();
		smpp_receipt_parse(&p, &r);
	}
	return 0;
}
