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
 * speech_voice_known(): espeak-ng's own names in each form it lists are
 * known; anything else, which espeak-ng would speak with some other
 * voice, is not (core/talk/speech.c).
 */

#include <string.h>

#include "speech.h"
#include "tap.h"
#include "voice_menu.h"

int
main(void)
{
	static const char	*good[] = { "en", "EN-US", "gmw/en-US",
	    "English (America)", "de", "piqd", "klingon", "en+adam",
	    "en+f3", "de+Alicia" };
	static const char	*bad[] = { "", "xyzzy", "en+", "+adam",
	    "en+nobody", "adam", "en-zz", "en+adam+f3", "gmw/", "/en",
	    "en ", " en" };
	char			 err[256], long_name[SPEECH_VOICE_MAX + 8];
	size_t			 i;

	tap_ok(speech_voice_known("en") == -1, "before speech_init: -1");
	tap_ok(speech_init("en", err, sizeof(err)) == 0, "speech_init");
	for (i = 0; i < sizeof(good) / sizeof(good[0]); i++)
		tap_ok(speech_voice_known(good[i]) == 1, "known: \"%s\"",
		    good[i]);
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
		tap_ok(speech_voice_known(bad[i]) == 0, "unknown: \"%s\"",
		    bad[i]);
	tap_ok(speech_voice_known(NULL) == 0, "unknown: NULL");
	/* Every voice the compose pages offer is espeak-ng's. */
	for (i = 0; i < voice_menu_len; i++)
		tap_ok(speech_voice_known(voice_menu[i].id) == 1 &&
		    voice_menu_find(voice_menu[i].id) == &voice_menu[i] &&
		    voice_menu[i].label[0] != '\0', "menu: %s \"%s\"",
		    voice_menu[i].id, voice_menu[i].label);
	tap_ok(voice_menu_find("xyzzy") == NULL && voice_menu_find(NULL) ==
	    NULL && voice_menu_find("EN") == NULL, "menu: only its own ids");
	memset(long_name, 'e', sizeof(long_name) - 1);
	long_name[sizeof(long_name) - 1] = '\0';
	tap_ok(speech_voice_known(long_name) == 0, "unknown: %zu bytes",
	    strlen(long_name));
	return tap_done();
}
