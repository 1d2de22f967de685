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
 * The SMS command language of livemail-protocol(7), SMS COMMANDS: the
 * text of one MO SMS into a command, through linep_parse() wherever
 * the line protocol has the verb. No I/O.
 */

#ifndef LM_SMSCMD_H
#define LM_SMSCMD_H

#include <stddef.h>

#include "linep.h"

enum smscmd_verb {
	SMSCMD_HELP,
	SMSCMD_LIST,
	SMSCMD_SEND,
	SMSCMD_STOP,
	SMSCMD_START,
	SMSCMD_STATUS,
	SMSCMD_VERB_MAX
};

/* One parsed MO; nothing in it points into the caller's text. */
struct smscmd {
	enum smscmd_verb verb;
	int		 short_form;	/* SEND as "<character> <to> <text>" */
	/*
	 * What linep_parse() made of the command: for SEND argv[0] is the
	 * character (an id or a one-word name), argv[1] the recipient,
	 * text/textlen the text and rcpt its kind; for STATUS argv[0] is
	 * the message id. STOP and START have no line verb: req.verb is
	 * LINEP_VERB_MAX.
	 */
	struct linep_req req;
};

/*
 * Parse the text of one MO (len bytes of UTF-8, as decoded from GSM
 * 7-bit or UCS-2). Leading and trailing white space is dropped and CR,
 * LF, CR LF, tabs, VT, FF, U+00A0 and U+3000 read as one space each; a
 * trailing signature is not stripped (it stays in a SEND text; other
 * commands ignore words they do not take). A blank MO is HELP. Returns
 * 0, or an error code of linep.h (400 syntax, 413 too long) with the
 * reply for the phone in err: short, plain and in the GSM 7-bit
 * alphabet. On error c->verb and c->short_form still tell what was
 * tried. lim as for linep_parse() (NULL: the protocol's own).
 */
int	smscmd_parse(const char *text, size_t len,
	    const struct linep_limits *lim, struct smscmd *c, char *err,
	    size_t errlen);

/*
 * The reply to HELP: at most 3 concatenated SMS (459 septets), naming
 * LIST, SEND, the short form, STATUS, STOP and START.
 */
const char	*smscmd_help(void);

/* "HELP", "LIST", "SEND", "STOP", "START", "STATUS"; "?" otherwise. */
const char	*smscmd_verb_name(enum smscmd_verb);

#endif
