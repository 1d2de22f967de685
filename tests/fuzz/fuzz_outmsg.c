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
 * Fuzz target: gateway/outmsg.c on fuzzed strings: the MMSC URL parser
 * (its fields bounded and consistent), the link SMS (always ends in the
 * URL, valid UTF-8 in, valid UTF-8 out) and the channel for a device.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"
#include "outmsg.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct outmsg_url	 u;
	const char		*ch;
	char			*s, err[256], out[1200];
	size_t			 half;

	if (size > 4096 || (s = malloc(size + 1)) == NULL)
		return 0;
	memcpy(s, data, size);
	s[size] = '\0';
	err[0] = '\0';
	if (outmsg_url_parse(s, &u, err, sizeof(err)) == 0) {
		fuzz_valid = 1;
		if (u.host[0] == '\0' || u.port < 1 || u.port > 65535 ||
		    u.path[0] != '/' || strlen(u.host) >= sizeof(u.host) ||
		    strchr(u.host, '/') != NULL || strchr(u.host, '@') != NULL)
			abort();
	} else if (err[0] == '\0')
		abort();	/* a refusal always says why */
	if (gsm_utf8_valid(s, strlen(s))) {
		/* The sender's half, cut back to a whole character. */
		half = strlen(s) / 2;
		while (half > 0 && ((unsigned char)s[half] & 0xC0) == 0x80)
			half--;
		outmsg_link_text(s + half, s, "http://lm.example/m/x", out,
		    sizeof(out));
		if (!gsm_utf8_valid(out, strlen(out)) ||
		    strstr(out, "http://lm.example/m/x") == NULL)
			abort();
	}
	ch = outmsg_channel(size & 1 ? "sms" : "mms", s, s);
	if (strcmp(ch, "sms") != 0 && strcmp(ch, "mms") != 0 &&
	    strcmp(ch, "wappush") != 0)
		abort();
	free(s);
	return 0;
}
