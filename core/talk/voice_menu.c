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

/* The compose pages' voices (core/talk/voice_menu.h). */

#include <string.h>

#include "voice_menu.h"

const struct voice_menu_entry	voice_menu[] = {
	{ "en", "English (UK), male" },
	{ "en+f3", "English (UK), female" },
	{ "en-us", "English (US), male" },
	{ "en-us+f3", "English (US), female" },
	{ "hr", "Croatian, male" },
	{ "hr+f3", "Croatian, female" },
	{ "de", "German, male" },
	{ "de+f3", "German, female" },
	{ "fr", "French, male" },
	{ "fr+f3", "French, female" },
	{ "es", "Spanish, male" },
	{ "it", "Italian, male" },
	{ "nl", "Dutch, male" },
	{ "pl", "Polish, male" },
	{ "pt-br", "Portuguese (Brazil), male" },
	{ "ru", "Russian, male" },
};

const size_t	voice_menu_len = sizeof(voice_menu) / sizeof(voice_menu[0]);

const struct voice_menu_entry *
voice_menu_find(const char *id)
{
	size_t	i;

	if (id == NULL)
		return NULL;
	for (i = 0; i < voice_menu_len; i++)
		if (strcmp(voice_menu[i].id, id) == 0)
			return &voice_menu[i];
	return NULL;
}
