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
 * The three parts of a LiveMail MMS, as wapd and the gateway send one:
 * the SMIL, the face (a GIF or a 3GP) and the text. Header-only, as
 * tap.h is, for the tests that build messages.
 */
#ifndef LM_TESTMMS_H
#define LM_TESTMMS_H

#include <string.h>

#include "mms.h"
#include "wbuf.h"

/* parts[0..2]: smil, the face of type and file name, text (UTF-8). */
static __attribute__((unused)) void
testmms_parts(struct mms_part parts[3], const struct wbuf *smil,
    const char *type, const char *name, const uint8_t *face, size_t len,
    const char *text)
{
	memset(parts, 0, 3 * sizeof(parts[0]));
	parts[0].content_type = "application/smil";
	parts[0].content_id = "<smil>";
	parts[0].location = "smil.xml";
	parts[0].data = smil->data;
	parts[0].len = smil->len;
	parts[1].content_type = type;
	parts[1].content_id = "<face>";
	parts[1].location = name;
	parts[1].data = face;
	parts[1].len = len;
	parts[2].content_type = "text/plain";
	parts[2].charset = "utf-8";
	parts[2].content_id = "<text>";
	parts[2].location = "text.txt";
	parts[2].data = (const uint8_t *)text;
	parts[2].len = strlen(text);
}

#endif
