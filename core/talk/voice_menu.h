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
 * The short list of espeak-ng voices that the compose pages offer, each
 * with a name people read ("English (UK), female"). No espeak-ng here: a
 * unit test checks every entry against espeak-ng's own list.
 */

#ifndef LM_VOICE_MENU_H
#define LM_VOICE_MENU_H

#include <stddef.h>

struct voice_menu_entry {
	const char	*id;		/* as speech_init() takes it: "en+f3" */
	const char	*label;		/* "English (UK), female" */
};

extern const struct voice_menu_entry	voice_menu[];
extern const size_t			voice_menu_len;

/* The entry of id (exactly as listed), or NULL. */
const struct voice_menu_entry	*voice_menu_find(const char *id);

#endif
