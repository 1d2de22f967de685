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
 * gateway/linep.c: framing, every verb with good and bad arguments, the
 * verb table, states, error counting, dot-stuffing and points lines.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gateway/linep.h"
#include "tap.h"

static struct linep_req	req;
static char		err[512];

static int
parse(const char *line)
{
	return linep_parse(line, strlen(line), NULL, &req, err, sizeof(err));
}

static int
parse_lim(const char *line, size_t max_photo, int max_text)
{
	struct linep_limits	lim = { max_photo, max_text };

	return linep_parse(line, strlen(line), &lim, &req, err, sizeof(err));
}

static void
test_frame(void)
{
	char	*big;
	size_t	 ll = 0, used = 0;

	tap_ok(linep_frame("PING\r\nX", 7, &ll, &used) == 1 && ll == 4 &&
	    used == 6, "frame: CR LF line");
	tap_ok(linep_frame("PING\nX", 6, &ll, &used) == 1 && ll == 4 &&
	    used == 5, "frame: bare LF accepted");
	tap_ok(linep_frame("\r\n", 2, &ll, &used) == 1 && ll == 0 &&
	    used == 2, "frame: empty line");
	tap_ok(linep_frame("PIN", 3, &ll, &used) == 0, "frame: partial line");
	tap_ok(linep_frame("", 0, &ll, &used) == 0, "frame: nothing yet");
	tap_ok(linep_frame("PING\r", 5, &ll, &used) == 0,
	    "frame: CR without LF yet");

	big = malloc(LINEP_LINE_MAX + 8);
	memset(big, 'a', LINEP_LINE_MAX + 8);
	memcpy(big + LINEP_LINE_MAX, "\r\n", 2);
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 2, &ll, &used) == 1 &&
	    ll == LINEP_LINE_MAX && used == LINEP_LINE_MAX + 2,
	    "frame: 4096 bytes and CR LF is a line");
	big[LINEP_LINE_MAX] = '\n';
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 1, &ll, &used) == 1 &&
	    ll == LINEP_LINE_MAX, "frame: 4096 bytes and LF is a line");
	memset(big, 'a', LINEP_LINE_MAX + 8);
	big[LINEP_LINE_MAX + 1] = '\n';
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 2, &ll, &used) == -1,
	    "frame: 4097 bytes and LF is too long");
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 1, &ll, &used) == 0,
	    "frame: 4097 bytes without LF may still end in CR LF");
	memset(big, 'a', LINEP_LINE_MAX + 8);
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 2, &ll, &used) == -1,
	    "frame: 4098 bytes without LF is too long");
	tap_ok(linep_frame(big, LINEP_LINE_MAX + 8, &ll, &used) == -1,
	    "frame: more without LF is too long");
	free(big);
}

static void
test_good(void)
{
	tap_ok(parse("LOGIN +385911234567 4321") == 0 &&
	    req.verb == LINEP_VERB_LOGIN && req.argc == 2 &&
	    strcmp(req.argv[0], "+385911234567") == 0 &&
	    strcmp(req.argv[1], "4321") == 0, "LOGIN msisdn pin");
	tap_ok(parse("login +385911234567 4321") == 0 &&
	    req.verb == LINEP_VERB_LOGIN, "verbs are case-insensitive");
	tap_ok(parse("  LoGiN\t+385911234567   12345678  ") == 0,
	    "blanks around and between words");
	tap_ok(parse("LIST") == 0 && req.verb == LINEP_VERB_LIST &&
	    req.argc == 0, "LIST");
	tap_ok(parse("SEND 12 - Hello  there, world!") == 0 &&
	    req.verb == LINEP_VERB_SEND && strcmp(req.argv[0], "12") == 0 &&
	    req.rcpt == LINEP_RCPT_LINK &&
	    strcmp(req.text, "Hello  there, world!") == 0 &&
	    req.textlen == strlen("Hello  there, world!"),
	    "SEND to - keeps the text as typed");
	tap_ok(parse("SEND 12 +385911234567 hi  \t") == 0 &&
	    req.rcpt == LINEP_RCPT_MSISDN && strcmp(req.text, "hi") == 0,
	    "SEND to an MSISDN, trailing blanks dropped");
	tap_ok(parse("SEND abc_D-9 ana@example.org Bok! :-)") == 0 &&
	    req.rcpt == LINEP_RCPT_EMAIL && strcmp(req.text, "Bok! :-)") == 0,
	    "SEND to an e-mail address");
	tap_ok(parse("SEND 1 - . starts with a dot") == 0 &&
	    req.text[0] == '.', "SEND text may start with a dot");
	tap_ok(parse("STATUS abcdefghijklmnopqrstuvwxyz") == 0 &&
	    req.verb == LINEP_VERB_STATUS &&
	    strcmp(req.argv[0], "abcdefghijklmnopqrstuvwxyz") == 0, "STATUS");
	tap_ok(parse("WAIT abc") == 0 && req.verb == LINEP_VERB_WAIT &&
	    req.seconds == LINEP_WAIT_DEFAULT, "WAIT defaults to 30 s");
	tap_ok(parse("WAIT abc 5") == 0 && req.seconds == 5, "WAIT 5");
	tap_ok(parse("WAIT abc 0") == 0 && req.seconds == 0, "WAIT 0");
	tap_ok(parse("WAIT abc 121") == 0 && req.seconds == 120,
	    "WAIT over 120 is capped");
	tap_ok(parse("WAIT abc 99999999999999999999999") == 0 &&
	    req.seconds == 120, "WAIT with a huge number is capped");
	tap_ok(parse("WAIT abc 0007") == 0 && req.seconds == 7,
	    "WAIT with leading zeros");
	tap_ok(parse("URL abc gif") == 0 && req.verb == LINEP_VERB_URL &&
	    req.media == LINEP_MEDIA_GIF, "URL gif");
	tap_ok(parse("url abc 3GP") == 0 && req.media == LINEP_MEDIA_3GP,
	    "URL kind is case-insensitive");
	tap_ok(parse("URL abc mp4") == 0 && req.media == LINEP_MEDIA_MP4 &&
	    parse("URL abc fap") == 0 && req.media == LINEP_MEDIA_FAP &&
	    parse("URL abc wav") == 0 && req.media == LINEP_MEDIA_WAV &&
	    parse("URL abc page") == 0 && req.media == LINEP_MEDIA_PAGE,
	    "URL mp4 fap wav page");
	tap_ok(parse("URL abc 3d") == 0 && req.media == LINEP_MEDIA_3D &&
	    parse("URL abc 3D") == 0 && req.media == LINEP_MEDIA_3D &&
	    parse("URL abc glb") != 0, "URL 3d (and no glb)");
	tap_ok(parse("MASK 1000") == 0 && req.verb == LINEP_VERB_MASK &&
	    req.nbytes == 1000 && req.points == 0 && !req.close, "MASK 1000");
	tap_ok(parse("MASK 10485760") == 0 && req.nbytes == 10485760,
	    "MASK at the photo limit");
	tap_ok(parse("CREATE Marko 2000") == 0 &&
	    req.verb == LINEP_VERB_CREATE && req.nbytes == 2000 &&
	    req.points == 1 && strcmp(req.argv[0], "Marko") == 0,
	    "CREATE name nbytes, then a points line");
	tap_ok(parse("CREATE Ćiro 10") == 0, "CREATE with a UTF-8 name");
	tap_ok(parse("PING") == 0 && req.verb == LINEP_VERB_PING, "PING");
	tap_ok(parse("help") == 0 && req.verb == LINEP_VERB_HELP, "HELP");
	tap_ok(parse("Quit") == 0 && req.verb == LINEP_VERB_QUIT, "QUIT");
	tap_ok(parse("") == LINEP_IGNORE && parse(" \t ") == LINEP_IGNORE,
	    "empty and blank lines are ignored");
}

static void
test_bad(void)
{
	char	*buf;
	size_t	 i;

	tap_ok(parse("FROB") == 400 && strcmp(err, "unknown verb") == 0,
	    "unknown verb is 400");
	tap_ok(parse("PINGPING") == 400 && parse("PIN") == 400,
	    "a verb matches whole");
	tap_ok(parse("LOGIN") == 400 && strstr(err, "usage: LOGIN") != NULL,
	    "LOGIN without arguments");
	tap_ok(parse("LOGIN +385911234567") == 400, "LOGIN without a pin");
	tap_ok(parse("LOGIN +385911234567 4321 x") == 400,
	    "LOGIN with too many arguments");
	tap_ok(parse("LOGIN 0911234567 4321") == 400 &&
	    strstr(err, "+") != NULL, "LOGIN with a number without +");
	tap_ok(parse("LOGIN +385911234567 12") == 400 &&
	    strstr(err, "PIN") != NULL, "LOGIN with a short pin");
	tap_ok(parse("LOGIN +385911234567 12ab") == 400,
	    "LOGIN with a pin not all digits");
	tap_ok(parse("LIST all") == 400 && strcmp(err, "usage: LIST") == 0,
	    "LIST takes no arguments");
	tap_ok(parse("PING x") == 400 && parse("HELP me") == 400 &&
	    parse("QUIT now") == 400, "PING HELP QUIT take no arguments");
	tap_ok(parse("SEND 12 -") == 400 && strstr(err, "usage: SEND"),
	    "SEND without a text");
	tap_ok(parse("SEND 12 -    ") == 400, "SEND with a blank text");
	tap_ok(parse("SEND 1$ - hi") == 400 &&
	    strstr(err, "character-id") != NULL, "SEND with a bad id");
	tap_ok(parse("SEND 123456789012345678901234567890123 - hi") == 400,
	    "SEND with a 33-character id");
	tap_ok(parse("SEND 12 bob hi") == 400 &&
	    strstr(err, "recipient") != NULL, "SEND to a bare word");
	tap_ok(parse("SEND 12 +12 hi") == 400, "SEND to a short MSISDN");
	tap_ok(parse("SEND 12 +38591x234567 hi") == 400,
	    "SEND to an MSISDN with a letter");
	tap_ok(parse("SEND 12 a@b hi") == 400, "SEND to a@b");
	tap_ok(parse("SEND 12 a@@b.c hi") == 400, "SEND to a@@b.c");

	buf = malloc(4096);
	strcpy(buf, "SEND 1 - ");
	for (i = 0; i < 1000; i++)
		strcat(buf, "\xc5\xbe");	/* U+017E, two bytes */
	tap_ok(parse(buf) == 0 && req.textlen == 2000,
	    "SEND with 1000 code points (2000 bytes)");
	strcat(buf, "z");
	tap_ok(parse(buf) == 413 && strstr(err, "1000") != NULL,
	    "SEND with 1001 code points is 413");
	tap_ok(parse_lim("SEND 1 - 12345678901", LINEP_PHOTO_MAX, 10) == 413,
	    "SEND over a configured max-text is 413");
	tap_ok(parse_lim("SEND 1 - 1234567890", LINEP_PHOTO_MAX, 10) == 0,
	    "SEND at a configured max-text");
	free(buf);

	tap_ok(parse("SEND 1 - \xc3\x28") == 400 &&
	    strstr(err, "UTF-8") != NULL, "invalid UTF-8 is 400");
	tap_ok(parse("SEND 1 - \xc0\xaf") == 400, "overlong UTF-8 is 400");
	tap_ok(parse("SEND 1 - \xed\xa0\x80") == 400,
	    "UTF-8 surrogate is 400");
	tap_ok(parse("SEND 1 - a\x01z") == 400 &&
	    strstr(err, "control") != NULL, "control character is 400");
	tap_ok(parse("PING\r") == 400, "a stray CR is a control character");
	tap_ok(parse("SEND 1 - a\x7fz") == 400, "DEL is 400");
	tap_ok(linep_parse("PI\0NG", 5, NULL, &req, err, sizeof(err)) == 400,
	    "NUL in a line is 400");
	buf = malloc(LINEP_LINE_MAX + 2);
	memset(buf, 'a', LINEP_LINE_MAX + 1);
	tap_ok(linep_parse(buf, LINEP_LINE_MAX + 1, NULL, &req, err,
	    sizeof(err)) == 413, "a line over 4096 bytes is 413");
	memcpy(buf, "PING ", 5);
	tap_ok(linep_parse(buf, LINEP_LINE_MAX, NULL, &req, err,
	    sizeof(err)) == 400, "a 4096-byte line is parsed");
	free(buf);

	tap_ok(parse("STATUS") == 400, "STATUS without an id");
	tap_ok(parse("STATUS a.b") == 400 && strstr(err, "message-id"),
	    "STATUS with a dot in the id");
	tap_ok(parse("STATUS 123456789012345678901234567890123") == 400,
	    "STATUS with a 33-character id");
	tap_ok(parse("STATUS a b") == 400, "STATUS with two ids");
	tap_ok(parse("WAIT abc -1") == 400 && parse("WAIT abc 1.5") == 400 &&
	    parse("WAIT abc x") == 400, "WAIT with bad seconds");
	tap_ok(parse("WAIT abc 1 2") == 400, "WAIT with too many arguments");
	tap_ok(parse("WAIT") == 400 && parse("WAIT a/b") == 400,
	    "WAIT without or with a bad id");
	tap_ok(parse("URL abc jpg") == 400 && strstr(err, "gif") != NULL,
	    "URL with an unknown kind");
	tap_ok(parse("URL abc") == 400 && parse("URL %% gif") == 400,
	    "URL without a kind or with a bad id");
}

/* MASK and CREATE: what to read after a refused command line. */
static void
test_bad_upload(void)
{
	tap_ok(parse("MASK") == 400 && req.nbytes == 0 && !req.close,
	    "MASK without nbytes");
	tap_ok(parse("MASK abc") == 400 && req.nbytes == 0 && !req.close,
	    "MASK with a word: nothing to read");
	tap_ok(parse("MASK -5") == 400 && req.nbytes == 0,
	    "MASK with a negative number");
	tap_ok(parse("MASK 0") == 400 && strstr(err, "empty") != NULL,
	    "MASK 0 is an empty photo");
	tap_ok(parse("MASK 10485761") == 413 && req.close,
	    "MASK over 10 MiB is 413 and closes");
	tap_ok(parse("MASK 999999999999999999999999999999") == 413 &&
	    req.close, "MASK with a huge number is 413 and closes");
	tap_ok(parse_lim("MASK 2000", 1000, 1000) == 413 && req.close,
	    "MASK over a configured max-upload");
	tap_ok(parse("MASK 5 6") == 400 && req.nbytes == 6 && !req.close,
	    "MASK with two numbers: still read the last");
	tap_ok(parse("CREATE 100") == 400 && req.nbytes == 100 &&
	    req.points == 1, "CREATE without a name: still read photo and "
	    "points");
	tap_ok(parse("CREATE my face 100") == 400 && req.nbytes == 100 &&
	    req.points == 1, "CREATE with a name of two words");
	tap_ok(parse("CREATE 1234567890123456789012345678901234567890123456"
	    "789012345678901234 100") == 400 && strstr(err, "name") != NULL &&
	    req.nbytes == 100 && req.points == 1,
	    "CREATE with a 64-byte name: still read");
	tap_ok(parse("CREATE x 20000000") == 413 && req.close,
	    "CREATE over 10 MiB is 413 and closes");
	tap_ok(parse("CREATE a b 20000000") == 413 && req.close,
	    "CREATE with bad words and a huge size closes");
	tap_ok(parse("CREATE x 0") == 400 && req.nbytes == 0 &&
	    req.points == 1, "CREATE 0: still read the points line");
	tap_ok(parse("CREATE x y") == 400 && req.nbytes == 0 &&
	    req.points == 0, "CREATE without a number: nothing to read");
}

static void
test_states(void)
{
	tap_ok(parse("SEND 1 - hi") == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 401,
	    "SEND before LOGIN is 401");
	tap_ok(linep_allowed(&req, LINEP_STATE_USER, err, sizeof(err)) == 0,
	    "SEND after LOGIN");
	tap_ok(parse("MASK 10") == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 401 &&
	    parse("CREATE x 10") == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 401,
	    "MASK and CREATE before LOGIN are 401");
	tap_ok(parse("LIST") == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 0 &&
	    linep_allowed(&req, LINEP_STATE_USER, err, sizeof(err)) == 0,
	    "LIST before and after LOGIN");
	tap_ok(parse("STATUS abc") == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 0,
	    "STATUS needs only the message id (a capability)");
	tap_ok(linep_allowed(&req, LINEP_STATE_BUSY, err, sizeof(err)) == 400,
	    "no verb while busy");
	tap_ok(linep_counts(400) && linep_counts(401) && linep_counts(403) &&
	    linep_counts(404) && linep_counts(413),
	    "client errors count toward 10 in a row");
	tap_ok(!linep_counts(409) && !linep_counts(429) &&
	    !linep_counts(500) && !linep_counts(503) && !linep_counts(0),
	    "409 429 500 503 do not count");
}

static void
test_table(void)
{
	int	i, j, ok = 1, order = 1;

	for (i = 0; i < LINEP_VERB_MAX; i++) {
		if (linep_verbs[i].verb != (enum linep_verb)i)
			order = 0;
		if (linep_verbs[i].name == NULL || linep_verbs[i].usage ==
		    NULL || linep_verbs[i].spec == NULL ||
		    strstr(linep_verbs[i].spec, "livemail-protocol(7)") ==
		    NULL || (linep_verbs[i].states & ~LINEP_ANYONE) != 0 ||
		    linep_verbs[i].states == 0)
			ok = 0;
		for (j = 0; j < i; j++)
			if (strcmp(linep_verbs[i].name,
			    linep_verbs[j].name) == 0)
				ok = 0;
	}
	tap_ok(LINEP_VERB_MAX == 12, "twelve verbs");
	tap_ok(order, "table rows in enum order");
	tap_ok(ok, "every row has a unique name, usage, spec and states");
	TAP_STREQ(linep_media_ext(LINEP_MEDIA_3GP), "3gp", "media ext 3gp");
	TAP_STREQ(linep_media_ext(LINEP_MEDIA_PAGE), "", "page has no ext");
	TAP_STREQ(linep_state_name(LINEP_STATE_WAIT), "wait", "state name");
}

static void
test_stuff(void)
{
	char	out[64];

	tap_ok(linep_stuff(".", 1, out, sizeof(out)) == 4 &&
	    strcmp(out, "..\r\n") == 0, "a lone dot is doubled");
	tap_ok(linep_stuff(".x", 2, out, sizeof(out)) == 5 &&
	    strcmp(out, "..x\r\n") == 0, "a leading dot is doubled");
	tap_ok(linep_stuff("x.", 2, out, sizeof(out)) == 4 &&
	    strcmp(out, "x.\r\n") == 0, "an inner dot is kept");
	tap_ok(linep_stuff("", 0, out, sizeof(out)) == 2 &&
	    strcmp(out, "\r\n") == 0, "an empty data line");
	tap_ok(linep_stuff(".abc", 4, out, 4) == 7 && strcmp(out, "..a") == 0,
	    "truncated like snprintf, length still told");
	tap_ok(linep_stuff("abc", 3, NULL, 0) == 5, "length only");
}

static void
test_points(void)
{
	struct mask	m, back;
	char		line[LINEP_LINE_MAX + 1], rev[LINEP_LINE_MAX + 1];
	char		*tok[MASK_NPOINTS], *p;
	int		n, i, same = 1;

	mask_default(320, 240, &m);
	n = linep_points_format(&m, line, sizeof(line));
	tap_ok(n > 0 && strncmp(line, "11.4:", 5) == 0 &&
	    strchr(line, '\r') == NULL, "format 26 points (%d bytes)", n);
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == 0, "parse them back: %s", err);
	for (i = 0; i < MASK_NPOINTS; i++)
		if (fabs(back.x[i] - m.x[i]) > 0.006 ||
		    fabs(back.y[i] - m.y[i]) > 0.006)
			same = 0;
	tap_ok(same, "the same points within 0.01");
	tap_ok(linep_points_format(&m, line, 20) == -1, "format: too small");

	/* Any order, any blanks. */
	linep_points_format(&m, rev, sizeof(rev));
	for (i = 0, p = strtok(rev, " "); p && i < MASK_NPOINTS;
	    p = strtok(NULL, " "))
		tok[i++] = p;
	line[0] = '\0';
	while (i-- > 0) {
		strcat(line, tok[i]);
		strcat(line, i % 2 ? "  " : "\t");
	}
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == 0, "points in reverse order with blanks: %s", err);

	tap_ok(linep_points_parse("11.4:1,2", 8, &back, err,
	    sizeof(err)) == -1 && strstr(err, "missing points: 11.1 2.1") ==
	    err, "missing points are named: %s", err);
	tap_ok(linep_points_parse("", 0, &back, err, sizeof(err)) == -1 &&
	    strstr(err, "8.4") != NULL, "an empty line misses all");
	tap_ok(linep_points_parse("3.5:1,2 3.5:3,4", 15, &back, err,
	    sizeof(err)) == -1 && strcmp(err, "repeated point 3.5") == 0,
	    "repeated point named");
	tap_ok(linep_points_parse("1.1:1,2", 7, &back, err,
	    sizeof(err)) == -1 && strcmp(err, "unknown point 1.1") == 0,
	    "unknown point named");
	tap_ok(linep_points_parse("3.5=1,2", 7, &back, err,
	    sizeof(err)) == -1 && strstr(err, "unknown point") == err,
	    "a point without a colon");
	/* Issue 17: MASK's added fields, which CREATE takes back. */
	n = linep_mask_format(&m, 1, 0.876, line, sizeof(line));
	tap_ok(n > 0 && strstr(line, " face=found confidence=0.88") != NULL &&
	    (size_t)n == strlen(line) && linep_points_parse(line, strlen(line),
	    &back, err, sizeof(err)) == 0,
	    "MASK reply with face=found confidence=0.88 parses back: %s", err);
	n = linep_mask_format(&m, 0, 0.5, line, sizeof(line));
	tap_ok(n > 0 && strstr(line, " face=none confidence=0.00") != NULL &&
	    linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == 0,
	    "no face: face=none confidence=0.00, whatever the number");
	tap_ok(linep_mask_format(&m, 1, 0.5, line, 40) == -1,
	    "MASK reply: too small");
	linep_points_format(&m, line, sizeof(line));
	strcat(line, " face=maybe");
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == -1 && strstr(err, "unknown point face=maybe") ==
	    err, "an unknown face= value refused: %s", err);
	linep_points_format(&m, line, sizeof(line));
	strcat(line, " confidence=1.5");
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == -1, "a confidence over 1 refused");
	linep_points_format(&m, line, sizeof(line));
	strcat(line, " confidence=");
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == -1, "an empty confidence refused");
	tap_ok(linep_points_parse("face=found confidence=0.5", 25, &back,
	    err, sizeof(err)) == -1 && strstr(err, "missing points: 11.4") ==
	    err, "the fields alone miss every point");
	tap_ok(linep_points_parse("3.5:1", 5, &back, err, sizeof(err)) == -1 &&
	    strstr(err, "3.5") != NULL, "a point without y");
	tap_ok(linep_points_parse("3.5:1,2,3", 9, &back, err,
	    sizeof(err)) == -1, "a point with three numbers");
	tap_ok(linep_points_parse("3.5:a,2", 7, &back, err,
	    sizeof(err)) == -1 && linep_points_parse("3.5:1.,2", 8, &back,
	    err, sizeof(err)) == -1 && linep_points_parse("3.5:.5,2", 8, &back,
	    err, sizeof(err)) == -1 && linep_points_parse("3.5:1e3,2", 9,
	    &back, err, sizeof(err)) == -1 && linep_points_parse("3.5:+1,2", 8,
	    &back, err, sizeof(err)) == -1, "only plain decimals");

	memset(&m, 0, sizeof(m));
	m.x[0] = 12;
	m.y[0] = 12.5;
	m.x[1] = 12.25;
	m.y[1] = -0.25;
	m.x[2] = 3.999;
	m.y[2] = -7;
	linep_points_format(&m, line, sizeof(line));
	tap_ok(strncmp(line, "11.4:12,12.5 11.1:12.25,-0.25 2.1:4,-7 ",
	    39) == 0,
	    "numbers without trailing zeros: %.40s", line);
	tap_ok(linep_points_parse(line, strlen(line), &back, err,
	    sizeof(err)) == 0 && back.y[1] == -0.25 && back.x[1] == 12.25,
	    "negative and fractional numbers parse");
}

/* SEND's optional voice=NAME word (livemail-protocol(7)). */
static void
test_voice(void)
{
	tap_ok(parse("SEND 12 - Hello") == 0 && req.voice == NULL,
	    "SEND without voice=: no voice (default-voice)");
	tap_ok(parse("SEND 12 +385911234567 voice=fr+f3 Bonjour  toi") == 0 &&
	    req.voice != NULL && strcmp(req.voice, "fr+f3") == 0 &&
	    strcmp(req.text, "Bonjour  toi") == 0 &&
	    req.textlen == strlen("Bonjour  toi"),
	    "SEND voice=fr+f3: the voice, then the text as typed");
	tap_ok(parse("SEND 12 - voice=en\tvoice=hr hi") == 0 &&
	    strcmp(req.voice, "en") == 0 &&
	    strcmp(req.text, "voice=hr hi") == 0,
	    "a text that starts with voice= after the word is text");
	tap_ok(parse("SEND 12 - Voice=en hi") == 0 && req.voice == NULL &&
	    strcmp(req.text, "Voice=en hi") == 0,
	    "the word is lower case: Voice=en is text");
	tap_ok(parse("SEND 12 - voice=klingonx hi") == 400 &&
	    strstr(err, "unknown voice \"klingonx\"") != NULL,
	    "SEND with an unknown voice: 400 naming it");
	tap_ok(parse("SEND 12 - voice=\"\\x hi") == 400 &&
	    strstr(err, "unknown voice \"\"") != NULL,
	    "an unknown voice is named back only up to a quote");
	tap_ok(parse("SEND 12 - voice=aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa hi")
	    == 400 && strstr(err, "\"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\"") != NULL,
	    "... and to 32 bytes");
	tap_ok(parse("SEND 12 - voice= hi") == 400, "SEND with voice= empty");
	tap_ok(parse("SEND 12 - voice=en") == 400 &&
	    strstr(err, "text") != NULL, "SEND voice=en without a text");
	tap_ok(parse("SEND 12 - voice=en    ") == 400,
	    "SEND voice=en with a blank text");
	tap_ok(parse("VOICES") == 0 && req.verb == LINEP_VERB_VOICES &&
	    req.argc == 0 &&
	    linep_allowed(&req, LINEP_STATE_ANON, err, sizeof(err)) == 0 &&
	    linep_allowed(&req, LINEP_STATE_USER, err, sizeof(err)) == 0,
	    "VOICES needs no LOGIN");
	tap_ok(parse("voices") == 0 && req.verb == LINEP_VERB_VOICES,
	    "voices in lower case");
	tap_ok(parse("VOICES en") == 400, "VOICES takes no argument");
	tap_ok(parse("SEND 12 - voice=nope hi") == 400 &&
	    strstr(err, "VOICES lists them") != NULL,
	    "an unknown voice points at VOICES");
}

/* CREATE's optional voice=NAME word, before the byte count. */
static void
test_create_voice(void)
{
	char	send_err[sizeof(err)];

	tap_ok(parse("CREATE Ann 2000") == 0 && req.voice == NULL &&
	    req.nbytes == 2000, "CREATE without voice=: no voice");
	tap_ok(parse("CREATE Ann voice=en+f3 2000") == 0 &&
	    req.voice != NULL && strcmp(req.voice, "en+f3") == 0 &&
	    strcmp(req.argv[0], "Ann") == 0 && req.nbytes == 2000 &&
	    req.points == 1, "CREATE Ann voice=en+f3 2000: name, voice, "
	    "bytes, then a points line");
	tap_ok(parse("create Ćiro\tvoice=hr  10") == 0 &&
	    strcmp(req.voice, "hr") == 0 && req.nbytes == 10,
	    "CREATE voice= between tabs and spaces");
	(void)parse("SEND 12 - voice=klingon hi");
	snprintf(send_err, sizeof(send_err), "%s", err);
	tap_ok(parse("CREATE Ann voice=klingon 100") == 400 &&
	    strcmp(err, send_err) == 0 && req.nbytes == 100 &&
	    req.points == 1, "CREATE with an unknown voice: SEND's 400 "
	    "naming it, the photo still read");
	tap_ok(parse("CREATE Ann voice= 100") == 400 && req.nbytes == 100,
	    "CREATE voice= empty: 400, still read");
	tap_ok(parse("CREATE Ann Voice=en 100") == 400 &&
	    strstr(err, "[voice=<name>]") != NULL && req.nbytes == 100,
	    "CREATE with another middle word: usage, still read");
	tap_ok(parse("CREATE Ann 100 voice=en") == 400 && req.nbytes == 0,
	    "voice= after the byte count is no byte count: nothing read");
	tap_ok(parse("CREATE Ann voice=en voice=fr 100") == 400 &&
	    req.nbytes == 100, "two voice= words: usage, still read");
	tap_ok(parse("CREATE Ann voice=en 20000000") == 413 && req.close,
	    "CREATE voice=en over 10 MiB is 413 and closes");
	tap_ok(parse("CREATE Ann voice=\"x 10") == 400 &&
	    strstr(err, "unknown voice \"\"") != NULL,
	    "an unknown voice is named back only up to a quote");
	tap_ok(parse("CREATE voice=en 10") == 0 && req.voice == NULL &&
	    strcmp(req.argv[0], "voice=en") == 0,
	    "with two words the first is the name, whatever it says");
}

int
main(void)
{
	test_frame();
	test_good();
	test_bad();
	test_bad_upload();
	test_states();
	test_table();
	test_stuff();
	test_points();
	test_voice();
	test_create_voice();
	return tap_done();
}
