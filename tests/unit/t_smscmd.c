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
 * gateway/smscmd.c: every keyword in several cases, SEND and its short
 * form, recipients, non-Latin texts, white space, limits, bad UTF-8,
 * line-only verbs and the exact text of every reply.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gsm.h"
#include "smscmd.h"
#include "tap.h"

#define EXAMPLE_ID	"jsdamjvtci4zgnqf4cho23o6ny"

#define R_UNKNOWN	"Unknown command. Send HELP for help."
#define R_UNREAD	"Sorry, we could not read your message. " \
			"Send HELP for help."
#define R_TOOLONG	"Too long: a text may have at most 1000 characters."
#define R_SENDUSAGE	"SEND needs a character, a recipient and a text: " \
			"SEND Eileen +447700900123 Hello"
#define R_NOTEXT	"Add a text after the recipient: " \
			"Eileen +447700900123 Hello"
#define R_CHARACTER	"The character is its id or one-word name " \
			"(letters, digits, - and _). Send LIST to see them."
#define R_RCPT		"Write the recipient as a number with + and " \
			"country code (+447700900123), an e-mail address, " \
			"or - for a link only."
#define R_EMAIL		"Bad e-mail address: write it as name@domain."
#define R_STATUSUSAGE	"STATUS needs the message id from our reply: " \
			"STATUS jsdamjvtci4zgnqf4cho23o6ny"
#define R_STATUSID	"That is not a message id. Send STATUS and the id " \
			"from our reply."

static struct smscmd	c;
static char		err[512];

static int
parse_n(const char *s, size_t len)
{
	memset(err, 'x', sizeof(err) - 1);
	err[sizeof(err) - 1] = '\0';
	return smscmd_parse(s, len, NULL, &c, err, sizeof(err));
}

static int
parse(const char *s)
{
	return parse_n(s, strlen(s));
}

/* Fits one SMS in the GSM 7-bit alphabet (3GPP TS 23.038). */
static int
one_sms(const char *s)
{
	long	n = gsm_septets(s, strlen(s));

	return n > 0 && n <= GSM_SEPTETS_MAX;
}

static void
want_verb(const char *in, enum smscmd_verb v, enum linep_verb lv,
    const char *name)
{
	int	rc = parse(in);

	tap_ok(rc == 0 && c.verb == v && c.req.verb == lv && !c.short_form,
	    "%s: %s", name, smscmd_verb_name(v));
	if (rc != 0)
		tap_diag("rc %d: %s", rc, err);
}

static void
want_err_n(const char *in, size_t len, int code, const char *reply,
    const char *name)
{
	int	rc = parse_n(in, len);

	tap_ok(rc == code, "%s: code %d", name, code);
	if (rc != code)
		tap_diag("got %d", rc);
	TAP_STREQ(err, reply, name);
	tap_ok(one_sms(err), "%s: the reply is one GSM 7-bit SMS", name);
}

static void
want_err(const char *in, int code, const char *reply, const char *name)
{
	want_err_n(in, strlen(in), code, reply, name);
}

static void
want_send(const char *in, int short_form, const char *who, const char *to,
    enum linep_rcpt rcpt, const char *text, const char *name)
{
	int	rc = parse(in);

	tap_ok(rc == 0 && c.verb == SMSCMD_SEND &&
	    c.req.verb == LINEP_VERB_SEND && c.short_form == short_form &&
	    c.req.argc == 3 && strcmp(c.req.argv[0], who) == 0 &&
	    strcmp(c.req.argv[1], to) == 0 && c.req.rcpt == rcpt &&
	    c.req.textlen == strlen(text) && strcmp(c.req.text, text) == 0,
	    "%s", name);
	if (rc != 0)
		tap_diag("rc %d: %s", rc, err);
	else if (c.req.text != NULL && strcmp(c.req.text, text) != 0)
		tap_diag("text \"%s\"", c.req.text);
}

/*
 * SEND's voice=NAME word over SMS is the line protocol's (same parser,
 * same arguments, livemail-protocol(7)); an unknown one is named.
 */
static void
test_voice(void)
{
	tap_ok(parse("SEND Eileen +447700900123 voice=fr+f3 Bonjour") == 0 &&
	    c.req.voice != NULL && strcmp(c.req.voice, "fr+f3") == 0 &&
	    strcmp(c.req.text, "Bonjour") == 0, "SEND voice=fr+f3 over SMS");
	tap_ok(parse("Eileen +447700900123 voice=de Hallo du") == 0 &&
	    c.short_form && c.req.voice != NULL &&
	    strcmp(c.req.voice, "de") == 0 &&
	    strcmp(c.req.text, "Hallo du") == 0,
	    "the short form takes voice= too");
	tap_ok(parse("Eileen +447700900123 Hello") == 0 && c.req.voice == NULL,
	    "without the word: no voice (the character's)");
	want_err("Eileen +447700900123 voice=klingon Hello", LINEP_ERR_SYNTAX,
	    "Unknown voice \"klingon\". Voices: en en+f3 en-us en-us+f3 hr "
	    "hr+f3 de de+f3 fr fr+f3 es it nl pl pt-br ru",
	    "an unknown voice is named, with the ones there are");
	want_err("Eileen +447700900123 voice=kl` Hello", LINEP_ERR_SYNTAX,
	    "Unknown voice. Voices: en en+f3 en-us en-us+f3 hr hr+f3 de de+f3 "
	    "fr fr+f3 es it nl pl pt-br ru",
	    "a voice name outside GSM 03.38 is not named back");
	want_err("Eileen +447700900123 voice=aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa "
	    "Hello", LINEP_ERR_SYNTAX, "Unknown voice. Voices: en en+f3 en-us "
	    "en-us+f3 hr hr+f3 de de+f3 fr fr+f3 es it nl pl pt-br ru",
	    "nor a long one");
	want_err("SEND 3 - voice=en", LINEP_ERR_SYNTAX, "Add a text after "
	    "voice=en: SEND 1 +447700900123 voice=en Hello",
	    "voice=en without a text");
}

/* A row of t_smscmd_cases.def. */
enum { CASE_VERB, CASE_ERR, CASE_SEND };

static const struct smscase {
	int			 group, kind;
	const char		*in;
	enum smscmd_verb	 verb;
	enum linep_verb		 lv;
	int			 len, code;	/* len -1: strlen(in) */
	const char		*reply;
	int			 short_form;
	const char		*who, *to;
	enum linep_rcpt		 rcpt;
	const char		*text, *name;
} smscases[] = {
#define VERB(g, a, b, c, n)	{ .group = g, .kind = CASE_VERB, .in = a, \
	.verb = b, .lv = c, .name = n },
#define ERR(g, a, b, c, d, n)	{ .group = g, .kind = CASE_ERR, .in = a, \
	.len = b, .code = c, .reply = d, .name = n },
#define SEND(g, a, b, c, d, e, f, n) { .group = g, .kind = CASE_SEND, \
	.in = a, .short_form = b, .who = c, .to = d, .rcpt = e, .text = f, \
	.name = n },
#include "t_smscmd_cases.def"
#undef VERB
#undef ERR
#undef SEND
};

/* The rows of one group, each checked by its want_*(). */
static void
cases(int group)
{
	const struct smscase	*k;
	size_t			 i;

	for (i = 0; i < sizeof(smscases) / sizeof(smscases[0]); i++) {
		k = &smscases[i];
		if (k->group != group)
			continue;
		if (k->kind == CASE_VERB)
			want_verb(k->in, k->verb, k->lv, k->name);
		else if (k->kind == CASE_ERR)
			want_err_n(k->in, k->len == -1 ? strlen(k->in) :
			    (size_t)k->len, k->code, k->reply, k->name);
		else
			want_send(k->in, k->short_form, k->who, k->to,
			    k->rcpt, k->text, k->name);
	}
}

/* Each word as written, lower, capitalised, and with extras after it. */
static void
test_keywords(void)
{
	static const struct {
		const char		*word;
		enum smscmd_verb	 verb;
		enum linep_verb		 lv;
	} kw[] = {
#define KEYWORD(w, v, l)	{ w, v, l },
#include "t_smscmd_keywords.def"
#undef KEYWORD
	};
	char	in[128], name[160];
	size_t	i, j;

	for (i = 0; i < sizeof(kw) / sizeof(kw[0]); i++) {
		want_verb(kw[i].word, kw[i].verb, kw[i].lv, kw[i].word);
		for (j = 0; kw[i].word[j] != '\0'; j++)
			in[j] = (char)(kw[i].word[j] | 0x20);
		in[j] = '\0';
		snprintf(name, sizeof(name), "lower %s", in);
		want_verb(in, kw[i].verb, kw[i].lv, name);
		in[0] &= ~0x20;
		snprintf(name, sizeof(name), "capitalised %s", in);
		want_verb(in, kw[i].verb, kw[i].lv, name);
		in[1] &= ~0x20;
		snprintf(name, sizeof(name), "mixed %s", in);
		want_verb(in, kw[i].verb, kw[i].lv, name);
		snprintf(in, sizeof(in), " \r\n%s  sent from my Nokia 3310\r\n",
		    kw[i].word);
		snprintf(name, sizeof(name), "%s: a signature after it",
		    kw[i].word);
		want_verb(in, kw[i].verb, kw[i].lv, name);
		snprintf(in, sizeof(in), "%s!", kw[i].word);
		want_verb(in, kw[i].verb, kw[i].lv, in);
		snprintf(in, sizeof(in), "%s.", kw[i].word);
		want_verb(in, kw[i].verb, kw[i].lv, in);
	}
	cases(1);
}

static void
test_keywords_not(void)
{
	/* Only the whole word counts; punctuation only at its end. */
	cases(2);
}

static void
test_blank(void)
{
	cases(3);
	tap_ok(smscmd_parse(NULL, 0, NULL, &c, err, sizeof(err)) == 0 &&
	    c.verb == SMSCMD_HELP, "NULL text of 0 bytes is HELP");
}

static void
test_list_status(void)
{
	cases(4);

	tap_ok(parse("STATUS " EXAMPLE_ID) == 0 && c.verb == SMSCMD_STATUS &&
	    c.req.verb == LINEP_VERB_STATUS && c.req.argc == 1 &&
	    strcmp(c.req.argv[0], EXAMPLE_ID) == 0, "STATUS id");
	tap_ok(parse("status\r\n" EXAMPLE_ID "\r\nSent from my phone") == 0 &&
	    c.verb == SMSCMD_STATUS && c.req.argc == 1 &&
	    strcmp(c.req.argv[0], EXAMPLE_ID) == 0,
	    "status id and a signature: the id only");
	tap_ok(parse("Status abc_1-2") == 0 &&
	    strcmp(c.req.argv[0], "abc_1-2") == 0, "Status of a short id");
	cases(5);
}

static void
test_send(void)
{
	cases(6);
}

static void
test_short(void)
{
	cases(7);
}

static void
test_texts(void)
{
	cases(8);
}

static void
test_space(void)
{
	cases(9);
}

static void
test_long(void)
{
	const struct linep_limits	 five = { 1024, 5 };
	char				*big;
	size_t				 i, n;
	int				 rc;

	big = malloc(16384);

	/* 1000 emoji: 4000 bytes, within both limits. */
	n = (size_t)snprintf(big, 64, "Eileen - ");
	for (i = 0; i < 1000; i++, n += 4)
		memcpy(big + n, "\xf0\x9f\x98\x80", 4);
	big[n] = '\0';
	rc = parse(big);
	tap_ok(rc == 0 && c.short_form && c.req.textlen == 4000,
	    "1000 emoji are a text");
	memcpy(big + n, "\xf0\x9f\x98\x80", 5);
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG, "1001 emoji are too long");

	n = (size_t)snprintf(big, 64, "SEND 1 - ");
	memset(big + n, 'a', 1001);
	big[n + 1001] = '\0';
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG, "SEND of 1001 letters");
	big[n + 1000] = '\0';
	tap_ok(parse(big) == 0 && c.req.textlen == 1000,
	    "SEND of 1000 letters");

	/* A deployment's own max-text in the reply. */
	rc = smscmd_parse("Eileen - abcdef", 15, &five, &c, err, sizeof(err));
	tap_ok(rc == LINEP_ERR_TOOLONG, "max-text 5: 6 letters are too long");
	TAP_STREQ(err, "Too long: a text may have at most 5 characters.",
	    "max-text 5: the reply says 5");
	tap_ok(smscmd_parse("Eileen - abcde", 14, &five, &c, err,
	    sizeof(err)) == 0, "max-text 5: 5 letters");

	/* Over the line limit: 5000 bytes. */
	n = (size_t)snprintf(big, 64, "Eileen - ");
	memset(big + n, 'a', 5000);
	big[n + 5000] = '\0';
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG, "short form of 5000 bytes");
	memcpy(big, "SEND 1 -", 8);
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG, "SEND of 5000 bytes");
	memcpy(big, "STATUS x", 8);
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG, "STATUS of 5000 bytes");
	memcpy(big, "STOP now", 8);
	want_verb(big, SMSCMD_STOP, LINEP_VERB_MAX,
	    "STOP and 5000 bytes still stops");
	memcpy(big, "HELP me ", 8);
	want_verb(big, SMSCMD_HELP, LINEP_VERB_HELP,
	    "HELP and 5000 bytes still helps");
	memcpy(big, "LOGIN  x", 8);
	want_err(big, LINEP_ERR_SYNTAX, "LOGIN is for the LiveMail app only, "
	    "not for SMS. Send HELP for help.", "LOGIN and 5000 bytes");

	/* Short form: "SEND " makes a line of 4091 + 5 bytes at most. */
	n = (size_t)snprintf(big, 300, "Eileen %.*s@example.com ", 240,
	    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
	    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
	    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
	    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa");
	for (i = 0; i < 1000 && n + 4 <= LINEP_LINE_MAX; i++, n += 4)
		memcpy(big + n, "\xf0\x9f\x98\x80", 4);
	big[n] = '\0';
	tap_ok(n <= LINEP_LINE_MAX && n + 5 > LINEP_LINE_MAX,
	    "a short form that fits alone but not after SEND (%zu)", n);
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG,
	    "short form over the line limit after SEND");
	memmove(big + 5, big, n + 1);
	memcpy(big, "SEND ", 5);
	want_err(big, LINEP_ERR_TOOLONG, R_TOOLONG,
	    "SEND over the line limit");

	/* The limit applies after white space is folded. */
	n = (size_t)snprintf(big, 64, "Eileen");
	for (i = 0; i < 3000; i++)
		memcpy(big + n + 2 * i, "\r\n", 2);
	n += 6000;
	memcpy(big + n, "- Hi", 5);
	want_send(big, 1, "Eileen", "-", LINEP_RCPT_LINK, "Hi",
	    "6000 bytes of CR LF fold to one space");
	memset(big, ' ', 9000);
	memcpy(big + 9000, "STOP", 4);
	memset(big + 9004, ' ', 7000);
	big[16004] = '\0';
	want_verb(big, SMSCMD_STOP, LINEP_VERB_MAX,
	    "STOP between 16000 blanks");
	free(big);
}

static void
test_line_only(void)
{
	static const struct {
		const char	*in, *verb;
	} lo[] = {
#define LINE_ONLY(in, verb)	{ in, verb },
#include "t_smscmd_lineonly.def"
#undef LINE_ONLY
	};
	char	reply[256], name[128];
	size_t	i;

	for (i = 0; i < sizeof(lo) / sizeof(lo[0]); i++) {
		snprintf(name, sizeof(name), "line only: %s", lo[i].in);
		if (lo[i].verb == NULL) {
			want_err(lo[i].in, LINEP_ERR_SYNTAX, R_UNREAD, name);
			continue;
		}
		snprintf(reply, sizeof(reply), "%s is for the LiveMail app "
		    "only, not for SMS. Send HELP for help.", lo[i].verb);
		want_err(lo[i].in, LINEP_ERR_SYNTAX, reply, name);
	}
}

/* The caller's bytes stay as they were, and c does not point at them. */
static void
test_const(void)
{
	const char	orig[] = "  Eileen\r\n-  Hi there  \r\n";
	char		text[sizeof(orig)];

	memcpy(text, orig, sizeof(orig));
	tap_ok(parse(text) == 0 && memcmp(text, orig, sizeof(orig)) == 0,
	    "the text is not modified");
	memset(text, 'z', sizeof(text) - 1);
	TAP_STREQ(c.req.text, "Hi there", "the result does not point into it");
	tap_ok(c.req.text >= c.req.line &&
	    c.req.text < c.req.line + sizeof(c.req.line),
	    "the text is in req.line");

	tap_ok(parse_n("STOPXYZ", 4) == 0 && c.verb == SMSCMD_STOP,
	    "only len bytes are read (STOP of STOPXYZ)");
	tap_ok(parse_n("Eileen - Hi there", 11) == 0 &&
	    strcmp(c.req.text, "Hi") == 0, "only len bytes are read (Hi)");
}

/* The short form is exactly linep_parse() of "SEND " and the text. */
static void
test_same_parser(void)
{
	static const char *in[] = {
		"1 - Hi", "Eileen +447700900123 Hello there",
		"a_b ana@example.com x",
	};
	struct linep_req	 r;
	char			 line[128], e2[256];
	size_t			 i;
	int			 rc, rc2, same, j;

	for (i = 0; i < sizeof(in) / sizeof(in[0]); i++) {
		rc = parse(in[i]);
		snprintf(line, sizeof(line), "SEND %s", in[i]);
		rc2 = linep_parse(line, strlen(line), NULL, &r, e2, sizeof(e2));
		same = rc == rc2 && r.verb == c.req.verb &&
		    r.argc == c.req.argc && r.rcpt == c.req.rcpt &&
		    r.textlen == c.req.textlen;
		for (j = 0; same && j < r.argc; j++)
			same = strcmp(r.argv[j], c.req.argv[j]) == 0;
		tap_ok(same, "same as linep_parse: %s", in[i]);
	}
}

static void
test_errbuf(void)
{
	char	small[8];

	tap_ok(smscmd_parse("Hi", 2, NULL, &c, small, sizeof(small)) ==
	    LINEP_ERR_SYNTAX && strcmp(small, "Unknown") == 0,
	    "a small err buffer gets the reply's start");
	tap_ok(smscmd_parse("Hi", 2, NULL, &c, NULL, 0) == LINEP_ERR_SYNTAX,
	    "no err buffer at all");
	tap_ok(smscmd_parse("LIST", 4, NULL, &c, small, sizeof(small)) == 0 &&
	    small[0] == '\0', "err is empty on success");
	tap_ok(parse("Hi") != 0 && c.verb == SMSCMD_SEND && c.short_form,
	    "a failed short form still says SEND, short form");
	tap_ok(parse("STATUS") != 0 && c.verb == SMSCMD_STATUS,
	    "a failed STATUS still says STATUS");
}

static void
test_help(void)
{
	const char	*h = smscmd_help(), *nl;
	long		 n = gsm_septets(h, strlen(h));
	static const char *need[] = {
		"LIST", "SEND <character> <to> <text>", "Short form:",
		"STATUS <id>", "STOP", "START", "HELP",
	};
	size_t		 i;

	tap_ok(n > 0 && n <= 3 * GSM_CONCAT_SEPTETS,
	    "HELP is 3 SMS at most in GSM 7-bit (%ld septets)", n);
	for (i = 0; i < sizeof(need) / sizeof(need[0]); i++)
		tap_ok(strstr(h, need[i]) != NULL, "HELP mentions %s", need[i]);
	for (; (nl = strchr(h, '\n')) != NULL; h = nl + 1)
		tap_diag("%.*s", (int)(nl - h), h);
	tap_diag("%s", h);
}

static void
test_names(void)
{
	TAP_STREQ(smscmd_verb_name(SMSCMD_HELP), "HELP", "name HELP");
	TAP_STREQ(smscmd_verb_name(SMSCMD_LIST), "LIST", "name LIST");
	TAP_STREQ(smscmd_verb_name(SMSCMD_SEND), "SEND", "name SEND");
	TAP_STREQ(smscmd_verb_name(SMSCMD_STOP), "STOP", "name STOP");
	TAP_STREQ(smscmd_verb_name(SMSCMD_START), "START", "name START");
	TAP_STREQ(smscmd_verb_name(SMSCMD_STATUS), "STATUS", "name STATUS");
	TAP_STREQ(smscmd_verb_name(SMSCMD_VERB_MAX), "?", "name of no verb");
}

int
main(void)
{
	test_keywords();
	test_keywords_not();
	test_blank();
	test_list_status();
	test_send();
	test_short();
	test_texts();
	test_space();
	test_long();
	test_line_only();
	test_const();
	test_same_parser();
	test_errbuf();
	test_help();
	test_names();
	test_voice();
	return tap_done();
}
