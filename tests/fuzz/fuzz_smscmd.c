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
 * Fuzz the SMS command parser (gateway/smscmd.c) as the gateway drives
 * it with an MO's text: the input is never written, a result points
 * only into its own line, every reply is short GSM 7-bit text, and a
 * parsed SEND or STATUS parses again the same through linep_parse().
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"
#include "smscmd.h"

#define FUZZ_MAX	(64 * 1024)

int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static void
fuzz_inside(const struct linep_req *r, const char *p)
{
	if (p != NULL && (p < r->line || p >= r->line + sizeof(r->line)))
		abort();
}

static void
fuzz_one(const char *text, size_t len, const struct linep_limits *lim)
{
	static struct smscmd	 c;
	static struct linep_req	 again;
	const struct linep_req	*r = &c.req;
	char			 err[512], e2[512], line[LINEP_LINE_MAX + 1];
	long			 sept;
	int			 rc, i, n;

	memset(err, 0, sizeof(err));
	rc = smscmd_parse(text, len, lim, &c, err, sizeof(err));
	fuzz_valid |= rc == 0;
	if (c.verb >= SMSCMD_VERB_MAX || (c.short_form &&
	    c.verb != SMSCMD_SEND))
		abort();
	if (rc != 0) {
		if ((rc != LINEP_ERR_SYNTAX && rc != LINEP_ERR_TOOLONG) ||
		    err[0] == '\0')
			abort();
		sept = gsm_septets(err, strlen(err));
		if (sept <= 0 || sept > 160)
			abort();
		return;
	}
	if (err[0] != '\0')
		abort();
	switch (c.verb) {
	case SMSCMD_HELP:
	case SMSCMD_LIST:
		if (r->verb != (c.verb == SMSCMD_HELP ? LINEP_VERB_HELP :
		    LINEP_VERB_LIST))
			abort();
		break;
	case SMSCMD_STOP:
	case SMSCMD_START:
		if (r->verb != LINEP_VERB_MAX || r->argc != 0)
			abort();
		break;
	case SMSCMD_STATUS:
		if (r->verb != LINEP_VERB_STATUS || r->argc != 1)
			abort();
		break;
	case SMSCMD_SEND:
		if (r->verb != LINEP_VERB_SEND || r->argc != 3 ||
		    r->text == NULL || r->textlen == 0 ||
		    strlen(r->text) != r->textlen)
			abort();
		fuzz_inside(r, r->text);
		/* The text holds no white space but single spaces. */
		for (i = 0; (size_t)i < r->textlen; i++)
			if ((unsigned char)r->text[i] < 0x20 ||
			    (r->text[i] == ' ' && (i == 0 ||
			    r->text[i - 1] == ' ')))
				abort();
		break;
	default:
		abort();
	}
	for (i = 0; i < r->argc; i++) {
		fuzz_inside(r, r->argv[i]);
		if (strchr(r->argv[i], '\r') || strchr(r->argv[i], '\n'))
			abort();
	}
	/* The same parser: rebuild the line and parse it again. */
	if (c.verb == SMSCMD_SEND || c.verb == SMSCMD_STATUS) {
		/* A text that starts with voice= needs the word (contract). */
		if (c.verb == SMSCMD_SEND && r->voice != NULL)
			n = snprintf(line, sizeof(line), "SEND %s %s voice=%s %s",
			    r->argv[0], r->argv[1], r->voice, r->text);
		else if (c.verb == SMSCMD_SEND)
			n = snprintf(line, sizeof(line), "SEND %s %s %s",
			    r->argv[0], r->argv[1], r->text);
		else
			n = snprintf(line, sizeof(line), "STATUS %s",
			    r->argv[0]);
		if (n < 0 || (size_t)n >= sizeof(line) ||
		    linep_parse(line, (size_t)n, lim, &again, e2,
		    sizeof(e2)) != LINEP_OK || again.argc != r->argc ||
		    again.rcpt != r->rcpt || again.textlen != r->textlen)
			abort();
		for (i = 0; i < r->argc; i++)
			if (strcmp(again.argv[i], r->argv[i]) != 0)
				abort();
		if ((again.voice == NULL) != (r->voice == NULL) ||
		    (r->voice != NULL && strcmp(again.voice, r->voice) != 0))
			abort();
	}
}

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const struct linep_limits small = { 100, 5 };
	char	*copy;

	if (size > FUZZ_MAX)
		return 0;
	/* An exact-size copy, so ASan sees any read past len. */
	if ((copy = malloc(size ? size : 1)) == NULL)
		return 0;
	memcpy(copy, data, size);
	fuzz_one(copy, size, NULL);
	fuzz_one(copy, size, &small);
	if (memcmp(copy, data, size) != 0)
		abort();
	free(copy);
	return 0;
}
