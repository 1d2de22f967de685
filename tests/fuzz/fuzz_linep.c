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
 * Fuzz the line protocol parser (gateway/linep.c) as a session drives
 * it: frame the input into lines, parse each with the protocol's limits
 * and with small ones, check states, dot-stuff it, read it as a points
 * line, and round-trip any points line and any CREATE that parses.
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gateway/linep.h"
#include "voice_menu.h"

int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

/*
 * A CREATE that parsed, written again as a client would send it (with
 * its voice=NAME word where it had one), parses to the same name, voice
 * and byte count.
 */
static void
fuzz_create_again(const struct linep_req *req)
{
	static struct linep_req	 again;
	char			 line[LINEP_LINE_MAX + 64], err[512];
	int			 n;

	n = snprintf(line, sizeof(line), "CREATE %s%s%s %zu", req->argv[0],
	    req->voice != NULL ? " voice=" : "", req->voice != NULL ?
	    req->voice : "", req->nbytes);
	if (n < 0 || (size_t)n >= sizeof(line))
		abort();
	if (linep_parse(line, (size_t)n, NULL, &again, err,
	    sizeof(err)) != LINEP_OK || again.verb != LINEP_VERB_CREATE ||
	    strcmp(again.argv[0], req->argv[0]) != 0 ||
	    again.nbytes != req->nbytes || (again.voice == NULL) !=
	    (req->voice == NULL) || (req->voice != NULL &&
	    strcmp(again.voice, req->voice) != 0))
		abort();
}

static void
fuzz_line(const char *p, size_t len)
{
	static struct linep_req		 req;
	static const struct linep_limits small = { 100, 5 };
	struct mask			 m, back;
	char				 err[512], out[LINEP_LINE_MAX + 8];
	char				 fmt[LINEP_LINE_MAX + 1];
	int				 rc, st, i;

	rc = linep_parse(p, len, NULL, &req, err, sizeof(err));
	if (rc == LINEP_OK) {
		fuzz_valid = 1;
		if (req.verb >= LINEP_VERB_MAX || req.argc < 0 ||
		    req.argc > LINEP_ARGV_MAX)
			abort();
		for (i = 0; i < req.argc; i++)
			if (req.argv[i] < req.line ||
			    req.argv[i] > req.line + len)
				abort();
		/* VOICES has no argument; SEND's voice is a menu one. */
		if (req.verb == LINEP_VERB_VOICES && req.argc != 0)
			abort();
		if (req.verb == LINEP_VERB_SEND && req.voice != NULL &&
		    (voice_menu_find(req.voice) == NULL || req.textlen == 0))
			abort();
		/* CREATE's voice too; the line sent again says the same. */
		if (req.verb == LINEP_VERB_CREATE && req.voice != NULL &&
		    voice_menu_find(req.voice) == NULL)
			abort();
		if (req.verb == LINEP_VERB_CREATE)
			fuzz_create_again(&req);
		if (req.verb == LINEP_VERB_WAIT && (req.seconds < 0 ||
		    req.seconds > LINEP_WAIT_MAX))
			abort();
		if ((req.verb == LINEP_VERB_MASK ||
		    req.verb == LINEP_VERB_CREATE) &&
		    (req.nbytes == 0 || req.nbytes > LINEP_PHOTO_MAX))
			abort();
		for (st = 0; st < LINEP_STATE_MAX; st++)
			(void)linep_allowed(&req, (enum linep_state)st, err,
			    sizeof(err));
	} else if (rc != LINEP_IGNORE && (rc < 400 || rc > 599 ||
	    strlen(err) == 0))
		abort();
	if (req.close && rc != LINEP_ERR_TOOLONG)
		abort();
	(void)linep_parse(p, len, &small, &req, err, sizeof(err));
	if (linep_stuff(p, len, out, sizeof(out)) < len + 2)
		abort();
	if (linep_points_parse(p, len, &m, err, sizeof(err)) == 0) {
		/* The MASK reply (issue 17) parses back as its points. */
		if (linep_mask_format(&m, len % 2, (double)(len % 101) / 100,
		    fmt, sizeof(fmt)) < 0 || linep_points_parse(fmt,
		    strlen(fmt), &back, err, sizeof(err)) != 0)
			abort();
		if (linep_points_format(&m, fmt, sizeof(fmt)) < 0 ||
		    linep_points_parse(fmt, strlen(fmt), &back, err,
		    sizeof(err)) != 0)
			abort();
		for (i = 0; i < MASK_NPOINTS; i++)
			if (fabs(back.x[i] - m.x[i]) > 0.0051 ||
			    fabs(back.y[i] - m.y[i]) > 0.0051)
				abort();
	}
}

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char	*p = (const char *)data;
	size_t		 ll, used, n;
	int		 rc;

	while (size > 0) {
		rc = linep_frame(p, size, &ll, &used);
		if (rc == 0) {
			/* The end of input ends the last line. */
			fuzz_line(p, size);
			break;
		}
		if (rc == -1) {
			/* A session drops the line up to its LF. */
			const char *lf = memchr(p, '\n', size);

			n = lf ? (size_t)(lf - p) + 1 : size;
			p += n;
			size -= n;
			continue;
		}
		if (ll > LINEP_LINE_MAX || used > size || used < ll + 1)
			abort();
		fuzz_line(p, ll);
		p += used;
		size -= used;
	}
	return 0;
}
