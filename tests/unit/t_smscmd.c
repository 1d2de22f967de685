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

/* Each word as written, lower, capitalised, and with extras after it. */
static void
test_keywords(void)
{
	static const struct {
		const char		*word;
		enum smscmd_verb	 verb;
		enum linep_verb		 lv;
	} kw[] = {
		{ "HELP", SMSCMD_HELP, LINEP_VERB_HELP },
		{ "INFO", SMSCMD_HELP, LINEP_VERB_HELP },
		{ "LIST", SMSCMD_LIST, LINEP_VERB_LIST },
		{ "STOP", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "STOPALL", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "UNSUBSCRIBE", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "CANCEL", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "END", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "QUIT", SMSCMD_STOP, LINEP_VERB_MAX },
		{ "START", SMSCMD_START, LINEP_VERB_MAX },
		{ "UNSTOP", SMSCMD_START, LINEP_VERB_MAX },
		{ "YES", SMSCMD_START, LINEP_VERB_MAX },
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
	want_verb("help?", SMSCMD_HELP, LINEP_VERB_HELP, "help?");
	want_verb("Stop sending me these!!", SMSCMD_STOP, LINEP_VERB_MAX,
	    "Stop sending me these!!");
	want_verb("STOP \xff\xfe garbage", SMSCMD_STOP, LINEP_VERB_MAX,
	    "STOP stops even before bad UTF-8");
	want_err("LIST\x01", LINEP_ERR_SYNTAX, R_UNREAD,
	    "a control character ends no word");
}

static void
test_keywords_not(void)
{
	/* Only the whole word counts; punctuation only at its end. */
	want_err("STOPPED", LINEP_ERR_SYNTAX, R_UNKNOWN, "STOPPED is no STOP");
	want_err("unstoppable", LINEP_ERR_SYNTAX, R_UNKNOWN,
	    "unstoppable is no UNSTOP");
	want_err("!STOP", LINEP_ERR_SYNTAX, R_UNKNOWN, "!STOP is no STOP");
	want_err("ST OP", LINEP_ERR_SYNTAX, R_UNKNOWN, "ST OP is no STOP");
	want_err("YES.please", LINEP_ERR_SYNTAX, R_UNKNOWN,
	    "YES.please is no YES");
	want_err("?", LINEP_ERR_SYNTAX, R_UNKNOWN, "a lone ?");
	/* A character named like a keyword is shadowed: SEND takes it. */
	want_verb("End - see you", SMSCMD_STOP, LINEP_VERB_MAX,
	    "End - ...: the keyword wins over the short form");
	want_send("SEND End - see you", 0, "End", "-", LINEP_RCPT_LINK,
	    "see you", "SEND End - ...: SEND reaches that character");
}

static void
test_blank(void)
{
	want_verb("", SMSCMD_HELP, LINEP_VERB_HELP, "empty MO");
	want_verb("   ", SMSCMD_HELP, LINEP_VERB_HELP, "blank MO");
	want_verb("\r\n\r\n\t", SMSCMD_HELP, LINEP_VERB_HELP, "CR LF tab MO");
	want_verb("\xc2\xa0\xe3\x80\x80", SMSCMD_HELP, LINEP_VERB_HELP,
	    "no-break and ideographic spaces only");
	tap_ok(smscmd_parse(NULL, 0, NULL, &c, err, sizeof(err)) == 0 &&
	    c.verb == SMSCMD_HELP, "NULL text of 0 bytes is HELP");
}

static void
test_list_status(void)
{
	want_verb("LIST please", SMSCMD_LIST, LINEP_VERB_LIST,
	    "LIST ignores the words after it");
	want_verb("list\r\n-- \r\nAna", SMSCMD_LIST, LINEP_VERB_LIST,
	    "list and a signature");

	tap_ok(parse("STATUS " EXAMPLE_ID) == 0 && c.verb == SMSCMD_STATUS &&
	    c.req.verb == LINEP_VERB_STATUS && c.req.argc == 1 &&
	    strcmp(c.req.argv[0], EXAMPLE_ID) == 0, "STATUS id");
	tap_ok(parse("status\r\n" EXAMPLE_ID "\r\nSent from my phone") == 0 &&
	    c.verb == SMSCMD_STATUS && c.req.argc == 1 &&
	    strcmp(c.req.argv[0], EXAMPLE_ID) == 0,
	    "status id and a signature: the id only");
	tap_ok(parse("Status abc_1-2") == 0 &&
	    strcmp(c.req.argv[0], "abc_1-2") == 0, "Status of a short id");
	want_err("STATUS", LINEP_ERR_SYNTAX, R_STATUSUSAGE, "STATUS alone");
	want_err("status  \r\n", LINEP_ERR_SYNTAX, R_STATUSUSAGE,
	    "status and blanks");
	want_err("STATUS what?", LINEP_ERR_SYNTAX, R_STATUSID,
	    "STATUS of a bad id");
	want_err("STATUS 0123456789012345678901234567890123", LINEP_ERR_SYNTAX,
	    R_STATUSID, "STATUS of a 34-character id");
	want_err("STATUS? " EXAMPLE_ID, LINEP_ERR_SYNTAX, R_UNKNOWN,
	    "STATUS? is not STATUS");
}

static void
test_send(void)
{
	want_send("SEND Eileen +447700900123 Hello there", 0, "Eileen",
	    "+447700900123", LINEP_RCPT_MSISDN, "Hello there", "SEND MSISDN");
	want_send("send 1 ana@example.com Hi!", 0, "1", "ana@example.com",
	    LINEP_RCPT_EMAIL, "Hi!", "send e-mail");
	want_send("Send ana_2 - Just a link", 0, "ana_2", "-",
	    LINEP_RCPT_LINK, "Just a link", "Send link only");
	want_send("SEND Eileen +447700900123 STOP", 0, "Eileen",
	    "+447700900123", LINEP_RCPT_MSISDN, "STOP",
	    "SEND with the text STOP is a SEND");
	want_send("SEND Eileen - Hi\r\n--\r\nBob", 0, "Eileen", "-",
	    LINEP_RCPT_LINK, "Hi -- Bob", "SEND keeps the signature");

	want_err("SEND", LINEP_ERR_SYNTAX, R_SENDUSAGE, "SEND alone");
	want_err("send Eileen", LINEP_ERR_SYNTAX, R_SENDUSAGE,
	    "send and a character");
	want_err("SEND Eileen +447700900123", LINEP_ERR_SYNTAX, R_SENDUSAGE,
	    "SEND without a text");
	want_err("SEND Eileen 07700900123 Hi", LINEP_ERR_SYNTAX, R_RCPT,
	    "SEND to a national number");
	want_err("SEND Eileen Bob Hi", LINEP_ERR_SYNTAX, R_RCPT,
	    "SEND to a name");
	want_err("SEND Eileen +12 Hi", LINEP_ERR_SYNTAX, "Bad number: a phone "
	    "number has 7 to 15 digits after the +, e.g. +447700900123.",
	    "SEND to a short number");
	want_err("SEND Eileen +0447700900123 Hi", LINEP_ERR_SYNTAX, "Bad "
	    "number: a country code does not start with 0, e.g. "
	    "+447700900123.", "SEND to +0...");
	want_err("SEND Eileen +44-7700 Hi", LINEP_ERR_SYNTAX, "Bad number: "
	    "a phone number has 7 to 15 digits after the +, e.g. "
	    "+447700900123.", "SEND to a number with a dash");
	want_err("SEND Eileen ana@ Hi", LINEP_ERR_SYNTAX, R_EMAIL,
	    "SEND to ana@");
	want_err("SEND Eileen a@b@c Hi", LINEP_ERR_SYNTAX, R_EMAIL,
	    "SEND to a@b@c");
	want_err("SEND Zo\xc3\xab - Hi", LINEP_ERR_SYNTAX, R_CHARACTER,
	    "SEND with a non-ASCII name");
	want_err("SEND a234567890123456789012345678901234 - Hi",
	    LINEP_ERR_SYNTAX, R_CHARACTER, "SEND with a 34-letter name");
}

static void
test_short(void)
{
	want_send("Eileen +447700900123 Happy birthday!", 1, "Eileen",
	    "+447700900123", LINEP_RCPT_MSISDN, "Happy birthday!",
	    "short form to an MSISDN");
	want_send("eileen ana@example.com See you at 8", 1, "eileen",
	    "ana@example.com", LINEP_RCPT_EMAIL, "See you at 8",
	    "short form to an e-mail address");
	want_send("1 - Hi", 1, "1", "-", LINEP_RCPT_LINK, "Hi",
	    "short form by id, link only");
	want_send("Ana - stop", 1, "Ana", "-", LINEP_RCPT_LINK, "stop",
	    "short form whose text is a keyword");
	want_send("Help_bot - hi", 1, "Help_bot", "-", LINEP_RCPT_LINK, "hi",
	    "short form of a name that starts like a keyword");

	want_err("Hi", LINEP_ERR_SYNTAX, R_UNKNOWN, "one word");
	want_err("Hello world", LINEP_ERR_SYNTAX, R_UNKNOWN, "two words");
	want_err("Hello there, how are you?", LINEP_ERR_SYNTAX, R_UNKNOWN,
	    "a chat message");
	want_err("Zo\xc3\xab says hi", LINEP_ERR_SYNTAX, R_UNKNOWN,
	    "a chat message with a non-ASCII first word");
	want_err("Eileen +447700900123", LINEP_ERR_SYNTAX, R_NOTEXT,
	    "short form without a text");
	want_err("Eileen -", LINEP_ERR_SYNTAX, R_NOTEXT,
	    "short form, link only, without a text");
	want_err("Eileen 07700900123 Hi", LINEP_ERR_SYNTAX, R_RCPT,
	    "short form to a national number");
	want_err("Eileen +1 Hi", LINEP_ERR_SYNTAX, "Bad number: a phone "
	    "number has 7 to 15 digits after the +, e.g. +447700900123.",
	    "short form to +1");
	want_err("Eileen ana@ Hi", LINEP_ERR_SYNTAX, R_EMAIL,
	    "short form to ana@");
	want_err("Zo\xc3\xab +447700900123 Hi", LINEP_ERR_SYNTAX, R_CHARACTER,
	    "short form with a non-ASCII name");
	want_err("Mary-Jane's - Hi", LINEP_ERR_SYNTAX, R_CHARACTER,
	    "short form with an apostrophe in the name");
}

static void
test_texts(void)
{
	want_send("Eileen +447700900123 Caf\xc3\xa9 cr\xc3\xa8me", 1,
	    "Eileen", "+447700900123", LINEP_RCPT_MSISDN,
	    "Caf\xc3\xa9 cr\xc3\xa8me", "text with accents");
	want_send("Eileen - \xe7\x94\x9f\xe6\x97\xa5\xe5\xbf\xab\xe4\xb9\x90",
	    1, "Eileen", "-", LINEP_RCPT_LINK,
	    "\xe7\x94\x9f\xe6\x97\xa5\xe5\xbf\xab\xe4\xb9\x90",
	    "Chinese text");
	want_send("SEND Eileen - \xf0\x9f\x8e\x82\xf0\x9f\x8e\x89 :-)", 0,
	    "Eileen", "-", LINEP_RCPT_LINK,
	    "\xf0\x9f\x8e\x82\xf0\x9f\x8e\x89 :-)", "emoji text");
	/* UCS-2 phones: CJK keyboards type U+3000 between words. */
	want_send("Eileen\xe3\x80\x80+447700900123\xe3\x80\x80"
	    "\xe4\xbd\xa0\xe5\xa5\xbd\xe3\x80\x80\xe4\xb8\x96", 1, "Eileen",
	    "+447700900123", LINEP_RCPT_MSISDN,
	    "\xe4\xbd\xa0\xe5\xa5\xbd \xe4\xb8\x96",
	    "ideographic spaces separate words");
	want_send("SEND\xc2\xa0" "Eileen - a\xc2\xa0" "b", 0, "Eileen", "-",
	    LINEP_RCPT_LINK, "a b", "no-break spaces separate words");
	want_send("Eileen - \xe3\x80\x81\xe3\x80\x82", 1, "Eileen", "-",
	    LINEP_RCPT_LINK, "\xe3\x80\x81\xe3\x80\x82",
	    "CJK punctuation is not white space");

	want_err("Eileen - \xff", LINEP_ERR_SYNTAX, R_UNREAD, "byte 0xff");
	want_err("SEND Eileen - \xc0\xaf", LINEP_ERR_SYNTAX, R_UNREAD,
	    "overlong slash");
	want_err("Eileen - \xe4\xbd", LINEP_ERR_SYNTAX, R_UNREAD,
	    "truncated sequence at the end");
	want_err("Eileen - \xed\xa0\xbd\xed\xb8\x80", LINEP_ERR_SYNTAX,
	    R_UNREAD, "CESU-8 surrogates of an emoji");
	want_err("Eileen - \xe4\xbd\xc2\xa0x", LINEP_ERR_SYNTAX, R_UNREAD,
	    "a truncated sequence before a no-break space stays invalid");
	want_err("STATUS \xf4\x90\x80\x80", LINEP_ERR_SYNTAX, R_UNREAD,
	    "STATUS of a code point above U+10FFFF");
	want_err("Eileen - Hi\x1b", LINEP_ERR_SYNTAX, R_UNREAD, "ESC in text");
	want_err_n("Eileen - Hi\0there", 17, LINEP_ERR_SYNTAX, R_UNREAD,
	    "NUL in text");
	want_err("Eileen - Hi\x7f", LINEP_ERR_SYNTAX, R_UNREAD, "DEL in text");
}

static void
test_space(void)
{
	want_send("  \r\n SEND\tEileen\r\n+447700900123  Hello\r\nworld \r\n",
	    0, "Eileen", "+447700900123", LINEP_RCPT_MSISDN, "Hello world",
	    "tabs, CR LF and runs of blanks are single spaces");
	want_send("Eileen\r-\rline one\rline two\n\nline three", 1,
	    "Eileen", "-", LINEP_RCPT_LINK, "line one line two line three",
	    "bare CR and LF are spaces");
	want_send("Eileen\v-\fpage", 1, "Eileen", "-", LINEP_RCPT_LINK,
	    "page", "VT and FF are spaces");
	want_verb("\t\tHELP\r\n", SMSCMD_HELP, LINEP_VERB_HELP,
	    "tab HELP CR LF");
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
		{ "LOGIN +447700900123 1234", "LOGIN" },
		{ "login", "LOGIN" },
		{ "Mask 1024", "MASK" },
		{ "CREATE Ana 1024", "CREATE" },
		{ "wait " EXAMPLE_ID " 60", "WAIT" },
		{ "URL " EXAMPLE_ID " gif", "URL" },
		{ "ping", "PING" },
		{ "PING\xff", NULL },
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
	return tap_done();
}
