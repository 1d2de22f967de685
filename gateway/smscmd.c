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
 * The SMS command language (livemail-protocol(7), SMS COMMANDS; #7 2):
 * keywords by table, everything the line protocol also has through
 * linep_parse(), and replies a phone user can act on.
 */

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "err.h"
#include "smscmd.h"
#include "valid.h"
#include "voice_menu.h"

#define SMSCMD_REST	-1	/* the whole text goes to linep_parse() */
#define SMSCMD_PREFIX	"SEND "	/* put in front of the short form */
#define SMSCMD_PREFIXLEN	(sizeof(SMSCMD_PREFIX) - 1)

#define SMSCMD_UNKNOWN	"Unknown command. Send HELP for help."
#define SMSCMD_EXAMPLE	"Eileen +447700900123 Hello"
#define SMSCMD_VOICE_ECHO	16	/* bytes of an unknown voice named back */

/*
 * The first word of an MO, in any case. Opt-out and opt-in words are
 * the CTIA Short Code Monitoring Handbook's and the carriers' default
 * keyword lists; they and HELP, INFO and LIST ignore any words after
 * them and may end in . ! or ?, so "Stop!" and a signature still stop.
 * line is the line protocol verb parsed in its place (NULL: SMS only),
 * nargs how many of the following words linep_parse() gets.
 */
static const struct smscmd_word {
	const char	*word;
	enum smscmd_verb verb;
	const char	*line;
	int		 nargs;
	const char	*spec;
} smscmd_words[] = {
	{ "HELP",	 SMSCMD_HELP,	"HELP",	  0, "CTIA HELP; #7 2" },
	{ "INFO",	 SMSCMD_HELP,	"HELP",	  0, "CTIA HELP" },
	{ "LIST",	 SMSCMD_LIST,	"LIST",	  0, "protocol(7) LIST; #7 2" },
	{ "SEND",	 SMSCMD_SEND,	"SEND",	  SMSCMD_REST,
	    "protocol(7) SEND; #7 2" },
	{ "STATUS",	 SMSCMD_STATUS,	"STATUS", 1, "protocol(7) STATUS" },
	{ "STOP",	 SMSCMD_STOP,	NULL,	  0, "CTIA opt-out; #7 2" },
	{ "STOPALL",	 SMSCMD_STOP,	NULL,	  0, "CTIA opt-out" },
	{ "UNSUBSCRIBE", SMSCMD_STOP,	NULL,	  0, "CTIA opt-out" },
	{ "CANCEL",	 SMSCMD_STOP,	NULL,	  0, "CTIA opt-out" },
	{ "END",	 SMSCMD_STOP,	NULL,	  0, "CTIA opt-out" },
	{ "QUIT",	 SMSCMD_STOP,	NULL,	  0, "CTIA opt-out" },
	{ "START",	 SMSCMD_START,	NULL,	  0, "CTIA opt-in" },
	{ "UNSTOP",	 SMSCMD_START,	NULL,	  0, "CTIA opt-in" },
	{ "YES",	 SMSCMD_START,	NULL,	  0, "CTIA opt-in" },
};

static const char *smscmd_names[SMSCMD_VERB_MAX] = {
	"HELP", "LIST", "SEND", "STOP", "START", "STATUS"
};

/* 3 parts of 153 septets; checked by tests/unit/t_smscmd.c. */
static const char smscmd_help_text[] =
    "LiveMail: your text, spoken by a talking face.\n"
    "LIST - your characters\n"
    "SEND <character> <to> <text> - e.g. SEND " SMSCMD_EXAMPLE "!\n"
    "voice=<name> before the text: another voice, e.g. voice=en+f3\n"
    "Short form: " SMSCMD_EXAMPLE "!\n"
    "<to>: a number with + and country code, an e-mail, or - for a link\n"
    "STATUS <id> - how a message is doing\n"
    "STOP - no more SMS from us. START - SMS again\n"
    "HELP - this text. Msg&data rates may apply.";


/*
 * Bytes of the white-space character at p, 0 if none: the ASCII ones
 * (GSM 03.38 has LF, CR and FF), no-break space and the ideographic
 * space of CJK keyboards.
 */
static size_t
smscmd_space(const unsigned char *p, size_t n)
{
	if (p[0] == ' ' || (p[0] >= '\t' && p[0] <= '\r'))
		return 1;
	if (n >= 2 && p[0] == 0xc2 && p[1] == 0xa0)
		return 2;
	if (n >= 3 && p[0] == 0xe3 && p[1] == 0x80 && p[2] == 0x80)
		return 3;
	return 0;
}

/*
 * Copy text into out as words separated by single spaces, without
 * leading or trailing ones. A complete sequence is replaced by one
 * byte, so an invalid sequence stays invalid. Returns the length; at
 * most max bytes are written and *over is set if more would follow.
 */
static size_t
smscmd_normalise(const char *text, size_t len, char *out, size_t max,
    int *over)
{
	const unsigned char	*u = (const unsigned char *)text;
	size_t			 i = 0, n = 0, sp;
	int			 gap = 0;

	*over = 0;
	while (i < len) {
		if ((sp = smscmd_space(u + i, len - i)) > 0) {
			gap = n > 0;
			i += sp;
			continue;
		}
		if (n + (size_t)gap + 1 > max) {
			*over = 1;
			break;
		}
		if (gap)
			out[n++] = ' ';
		gap = 0;
		out[n++] = text[i++];
	}
	out[n] = '\0';
	return n;
}

static const struct smscmd_word *
smscmd_lookup(const char *w, size_t n)
{
	const struct smscmd_word	*e;
	size_t				 i, bare = n, k;

	while (bare > 1 && (w[bare - 1] == '.' || w[bare - 1] == '!' ||
	    w[bare - 1] == '?'))
		bare--;
	for (i = 0; i < sizeof(smscmd_words) / sizeof(smscmd_words[0]);
	    i++) {
		e = &smscmd_words[i];
		k = e->nargs == 0 ? bare : n;
		if (strlen(e->word) == k && strncasecmp(e->word, w, k) == 0)
			return e;
	}
	return NULL;
}

/* The line protocol's verbs that SMS does not take (LOGIN, MASK ...). */
static const char *
smscmd_line_only(const char *w, size_t n)
{
	int	i;

	for (i = 0; i < LINEP_VERB_MAX; i++)
		if (strlen(linep_verbs[i].name) == n &&
		    strncasecmp(linep_verbs[i].name, w, n) == 0)
			return linep_verbs[i].name;
	return NULL;
}

/* Over the line or the text limit: to a person, the text is too long. */
static int
smscmd_toolong(const struct linep_limits *lim, char *err, size_t errlen)
{
	return err_code(LINEP_ERR_TOOLONG, err, errlen, "Too long: a text "
	    "may have at most %d characters.", lim != NULL ? lim->max_text :
	    LINEP_TEXT_MAX);
}

/* A word the user meant as a recipient, right or wrong. */
static int
smscmd_rcpt_meant(const char *r)
{
	return r[0] == '+' || (r[0] >= '0' && r[0] <= '9') ||
	    strcmp(r, "-") == 0 || strchr(r, '@') != NULL;
}

static int
smscmd_rcpt_err(const char *r, char *err, size_t errlen)
{
	const char	*why;

	if (r[0] == '+' && !valid_msisdn(r, &why))
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "Bad number: %s, e.g. +447700900123.", why);
	if (strchr(r, '@') != NULL)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "Bad e-mail address: write it as name@domain.");
	return err_code(LINEP_ERR_SYNTAX, err, errlen,
	    "Write the recipient as a number with + and country code "
	    "(+447700900123), an e-mail address, or - for a link only.");
}

/*
 * SEND's voice=NAME was refused (the parser keeps the name, cut): an
 * unknown voice named, with the ones to choose from; or no text after.
 */
static int
smscmd_voice_err(const char *v, char *err, size_t errlen)
{
	size_t	i, n;

	if (voice_menu_find(v) != NULL)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "Add a text "
		    "after voice=%s: SEND 1 +447700900123 voice=%s Hello", v,
		    v);
	/* Named back only as a short plain word: the reply is one SMS. */
	n = strlen(v);
	if (n > 0 && n <= SMSCMD_VOICE_ECHO && strspn(v, "abcdefghijklmnopqrs"
	    "tuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789+-") == n)
		n = (size_t)snprintf(err, errlen, "Unknown voice \"%s\". "
		    "Voices:", v);
	else
		n = (size_t)snprintf(err, errlen, "Unknown voice. Voices:");
	for (i = 0; i < voice_menu_len && n < errlen; i++)
		n += (size_t)snprintf(err + n, errlen - n, " %s",
		    voice_menu[i].id);
	return LINEP_ERR_SYNTAX;
}

/*
 * The reply to a SEND that linep_parse() refused with rc. The short
 * form was perhaps no command at all: then the reply is the unknown
 * command's, unless the second word was plainly meant as a recipient.
 */
static int
smscmd_send_err(const struct smscmd *c, int rc,
    const struct linep_limits *lim, char *err, size_t errlen)
{
	const struct linep_req	*r = &c->req;
	const char		*why;

	if (rc == LINEP_ERR_TOOLONG)
		return smscmd_toolong(lim, err, errlen);
	if (r->argc == 3 && r->voice != NULL)
		return smscmd_voice_err(r->voice, err, errlen);
	if (r->argc < 3) {
		if (!c->short_form)
			return err_code(rc, err, errlen, "SEND needs a "
			    "character, a recipient and a text: SEND "
			    SMSCMD_EXAMPLE);
		if (r->argc == 2 && smscmd_rcpt_meant(r->argv[1]))
			return err_code(rc, err, errlen, "Add a text after "
			    "the recipient: " SMSCMD_EXAMPLE);
		return err_code(rc, err, errlen, SMSCMD_UNKNOWN);
	}
	if (c->short_form && !smscmd_rcpt_meant(r->argv[1]))
		return err_code(rc, err, errlen, SMSCMD_UNKNOWN);
	if (!valid_id(r->argv[0], &why))
		return err_code(rc, err, errlen, "The character is its id "
		    "or one-word name (letters, digits, - and _). Send LIST "
		    "to see them.");
	return smscmd_rcpt_err(r->argv[1], err, errlen);
}

static void
smscmd_req_clear(struct linep_req *req)
{
	memset(req, 0, sizeof(*req) - sizeof(req->line));
	req->verb = LINEP_VERB_MAX;
	req->line[0] = '\0';
}

int
smscmd_parse(const char *text, size_t len, const struct linep_limits *lim,
    struct smscmd *c, char *err, size_t errlen)
{
	const struct smscmd_word *e;
	const unsigned char	*u;
	const char		*only;
	char			 buf[SMSCMD_PREFIXLEN + LINEP_LINE_MAX + 1];
	char			 why[256], *line = buf + SMSCMD_PREFIXLEN;
	size_t			 n, wn, i, end;
	int			 over, rc;

	c->verb = SMSCMD_HELP;
	c->short_form = 0;
	smscmd_req_clear(&c->req);
	if (errlen > 0)
		err[0] = '\0';

	/* Folding white space shortens it: the line limit applies after. */
	n = smscmd_normalise(text, len, line, LINEP_LINE_MAX, &over);
	if (n == 0)
		return linep_parse("HELP", 4, lim, &c->req, err, errlen);
	for (wn = 0; wn < n && line[wn] != ' '; wn++)
		;

	/* The first word decides, before the rest is looked at. */
	if ((e = smscmd_lookup(line, wn)) != NULL) {
		c->verb = e->verb;
		if (e->nargs == 0)
			return e->line == NULL ? 0 : linep_parse(e->line,
			    strlen(e->line), lim, &c->req, err, errlen);
	} else if ((only = smscmd_line_only(line, wn)) != NULL)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "%s is for "
		    "the LiveMail app only, not for SMS. Send HELP for help.",
		    only);
	else {
		c->verb = SMSCMD_SEND;
		c->short_form = 1;
	}

	if (over)
		return smscmd_toolong(lim, err, errlen);
	u = (const unsigned char *)line;
	for (i = 0; i < n; i++)
		if (u[i] < 0x20 || u[i] == 0x7f)
			break;
	if (i < n || valid_utf8(line, n) < 0)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "Sorry, we "
		    "could not read your message. Send HELP for help.");

	if (c->verb == SMSCMD_STATUS) {
		/* The id, and not what a signature adds after it. */
		for (end = wn < n ? wn + 1 : n; end < n && line[end] != ' ';
		    end++)
			;
		if (linep_parse(line, end, lim, &c->req, why, sizeof(why)) ==
		    LINEP_OK)
			return 0;
		if (c->req.argc == 0)
			return err_code(LINEP_ERR_SYNTAX, err, errlen,
			    "STATUS needs the message id from our reply: "
			    "STATUS jsdamjvtci4zgnqf4cho23o6ny");
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "That is not "
		    "a message id. Send STATUS and the id from our reply.");
	}

	/* SEND as written, or the short form as "SEND " and the text. */
	if (c->short_form) {
		memcpy(buf, SMSCMD_PREFIX, SMSCMD_PREFIXLEN);
		rc = linep_parse(buf, SMSCMD_PREFIXLEN + n, lim, &c->req, why,
		    sizeof(why));
	} else
		rc = linep_parse(line, n, lim, &c->req, why, sizeof(why));
	if (rc == LINEP_OK)
		return 0;
	return smscmd_send_err(c, rc, lim, err, errlen);
}

const char *
smscmd_help(void)
{
	return smscmd_help_text;
}

const char *
smscmd_verb_name(enum smscmd_verb v)
{
	return v < SMSCMD_VERB_MAX ? smscmd_names[v] : "?";
}
