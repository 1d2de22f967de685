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
 * Fuzz target: core/msg/wsp.c's one decoder (uintvar) against its encoder,
 * and the SI and MMS encoders on any strings (user text and names end
 * up there): they must refuse or produce a well-formed frame.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mms.h"
#include "wbuf.h"
#include "wsp.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct wsp_si		si;
	struct mms_notification	n;
	struct mms_message	m;
	struct mms_part		part;
	struct wbuf		b, c;
	char			s[3][256], err[128];
	uint32_t		v, w;
	size_t			used, used2, i, k, at = 0;

	if (wsp_uintvar_decode(data, size, &v, &used) == 0) {
		wbuf_init(&b);
		wsp_uintvar(&b, v);
		if (wsp_uintvar_decode(b.data, b.len, &w, &used2) != 0 ||
		    w != v || used2 != b.len || b.len > used)
			abort();
		wbuf_free(&b);
	}
	/* Three NUL-separated strings from the input. */
	for (k = 0; k < 3; k++) {
		for (i = 0; at < size && data[at] != 0 && i < 255; at++)
			s[k][i++] = (char)data[at];
		s[k][i] = '\0';
		at++;
	}
	memset(&si, 0, sizeof(si));
	si.href = s[0];
	si.si_id = s[1][0] ? s[1] : NULL;
	si.text = s[2];
	si.created = (time_t)size * 100000;
	si.action = (enum wsp_si_action)(size % 6);
	wbuf_init(&b);
	if (wsp_si_encode(&si, &b, err, sizeof(err)) == 0 &&
	    (b.len < 8 || memcmp(b.data, "\x02\x05\x6a\x00\x45\xc6", 6) ||
	    memcmp(b.data + b.len - 2, "\x01\x01", 2)))
		abort();
	wbuf_free(&b);

	memset(&n, 0, sizeof(n));
	n.transaction_id = s[0];
	n.subject = s[1];
	n.location = s[2];
	n.from = s[1][0] ? s[1] : NULL;
	n.size = (uint32_t)size;
	wbuf_init(&b);
	if (mms_notification_ind(&n, &b, err, sizeof(err)) == 0 &&
	    (b.len < 4 || b.data[0] != 0x8c || b.data[1] != 0x82))
		abort();
	wbuf_free(&b);

	memset(&part, 0, sizeof(part));
	part.content_type = s[0][0] ? s[0] : "text/plain";
	part.location = s[1][0] ? s[1] : NULL;
	part.data = data;
	part.len = size;
	memset(&m, 0, sizeof(m));
	m.transaction_id = "t";
	m.to = s[2][0] ? s[2] : "+1/TYPE=PLMN";
	m.subject = s[1];
	m.parts = &part;
	m.nparts = 1;
	m.start = s[0][0] ? s[0] : NULL;
	wbuf_init(&b);
	wbuf_init(&c);
	if (mms_send_req(&m, &b, err, sizeof(err)) == 0 && b.len < size)
		abort();
	mms_smil(&c, s[0], (int)(size & 1), s[1][0] ? s[1] : NULL,
	    (unsigned)size, 176, 144, err, sizeof(err));
	wbuf_free(&b);
	wbuf_free(&c);
	return 0;
}
