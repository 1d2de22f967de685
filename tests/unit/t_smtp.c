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
 * Unit tests of gateway/smtp.c: the reply parser, the -M URL, the DATA
 * body, and transactions against a scripted relay on loopback for the
 * replies a real server seldom gives (tests/integ/smtp_aiosmtpd.sh has
 * the real one).
 */

#include <sys/socket.h>

#include <netinet/in.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/event.h>
#include <event2/listener.h>

#include "smtp.h"
#include "tap.h"
#include "wbuf.h"

static int
parse(const char *s, int *code, char *text, size_t textlen)
{
	return smtp_reply_parse(s, strlen(s), code, text, textlen);
}

static void
test_reply_good(void)
{
	char	text[600], line[600], big[100 * 20 + 1];
	int	code = 0, i;

	tap_ok(parse("220 mx.example.org ESMTP ready\r\n", &code, text,
	    sizeof(text)) == 32 && code == 220, "a one-line reply");
	TAP_STREQ(text, "mx.example.org ESMTP ready", "  its text");
	tap_ok(parse("250-mx.example.org\r\n250-SIZE 1000\r\n250 HELP\r\n"
	    "354 more", &code, text, sizeof(text)) == 45 && code == 250,
	    "a multi-line reply, and only it");
	TAP_STREQ(text, "mx.example.org\nSIZE 1000\nHELP",
	    "  its lines joined by newlines");
	tap_ok(parse("250\r\n", &code, text, sizeof(text)) == 5 &&
	    code == 250 && text[0] == '\0', "a code alone");
	tap_ok(parse("250 ok\n", &code, text, sizeof(text)) == 7,
	    "a bare LF ends a line");
	tap_ok(parse("550 a\x01\xff" "b\r\n", &code, text, sizeof(text)) > 0,
	    "control and 8-bit octets ...");
	TAP_STREQ(text, "a??b", "  ... become '?'");
	tap_ok(parse("250 abcdefgh\r\n", &code, text, 4) == 14 &&
	    strcmp(text, "abc") == 0, "text truncated to its buffer");
	tap_ok(parse("250 x\r\n", &code, NULL, 0) == 7, "text may be NULL");
	tap_ok(parse("250-a\r\n250 b", &code, text, sizeof(text)) == 0,
	    "incomplete: no end of the last line");
	tap_ok(parse("250-a\r\n", &code, text, sizeof(text)) == 0,
	    "incomplete: a continuation");
	/* Found by fuzz_smtp: "250\r" was taken for a bad separator. */
	tap_ok(parse("250-a\r\n250\r", &code, text, sizeof(text)) == 0,
	    "incomplete: a code alone whose LF is still to come");
	tap_ok(parse("25", &code, text, sizeof(text)) == 0 &&
	    parse("", &code, text, sizeof(text)) == 0, "incomplete: nothing "
	    "or a part of the code");
	/* 512 octets with the CRLF is the limit, not over it. */
	memset(line, 'x', 510);
	memcpy(line, "250 ", 4);
	memcpy(line + 510, "\r\n", 3);
	tap_ok(parse(line, &code, text, sizeof(text)) == 512,
	    "a line of 512 octets");
	big[0] = '\0';
	for (i = 0; i < 100; i++)
		strcat(big, i < 99 ? "250-line\r\n" : "250 last\r\n");
	tap_ok(parse(big, &code, NULL, 0) == 1000, "100 lines");
}

static void
test_reply_bad(void)
{
	static const char	*bad[] = {
		"abc\r\n", "2500 x\r\n", "250x\r\n", "25\r\n", "\r\n",
		"650 x\r\n", "150 x\r\n", "099 x\r\n", "2a0 x\r\n",
		"250-a\r\n251 b\r\n", "250-a\r\n25x b\r\n", "x",
		"250-a\r\nab", "250-a\r\n251", "250\tx\r\n",
	};
	char	 line[600], big[101 * 10 + 8];
	int	 code, i;
	size_t	 k;

	for (k = 0; k < sizeof(bad) / sizeof(bad[0]); k++)
		tap_ok(parse(bad[k], &code, NULL, 0) == -1, "malformed #%zu",
		    k);
	memset(line, 'x', 511);
	memcpy(line, "250 ", 4);
	memcpy(line + 511, "\r\n", 3);
	tap_ok(parse(line, &code, NULL, 0) == -1, "a line of 513 octets");
	line[511] = '\0';
	line[512] = '\0';
	memset(line + 4, 'x', 507);
	tap_ok(smtp_reply_parse(line, 512, &code, NULL, 0) == -1,
	    "512 octets and no line end yet");
	big[0] = '\0';
	for (i = 0; i < 101; i++)
		strcat(big, i < 100 ? "250-line\r\n" : "250 last\r\n");
	tap_ok(parse(big, &code, NULL, 0) == -1, "101 lines");
	big[1000] = '\0';
	strcat(big, "25");
	tap_ok(parse(big, &code, NULL, 0) == -1,
	    "100 continuations and a 101st begun");
}

static void
test_url(void)
{
	static const char	*bad[] = {
		"http://relay", "smtp://", "smtp://:25", "smtp://h:0",
		"smtp://h:65536", "smtp://h:abc", "smtp://u:p@h", "smtp://h/x",
		"smtp://h?x=1", "smtp://[::1", "smtp://[zz]:25", "smtp://h:25x",
		"smtp://h h", "smtp://h:", "smtp:/h", "smtp://h:99999999999",
	};
	struct smtp_conf	 c;
	char			 err[128];
	size_t			 i;

	smtp_conf_defaults(&c);
	tap_ok(c.port == 25 && strcmp(c.helo, "localhost") == 0 &&
	    c.timeout_ms == SMTP_TIMEOUT_MS, "defaults");
	snprintf(c.helo, sizeof(c.helo), "gw.example.org");
	c.timeout_ms = 1234;
	tap_ok(smtp_url_parse(&c, "smtp://relay.example.org", err,
	    sizeof(err)) == 0 && strcmp(c.host, "relay.example.org") == 0 &&
	    c.port == 25, "smtp://HOST: port 25");
	tap_ok(strcmp(c.helo, "gw.example.org") == 0 && c.timeout_ms == 1234,
	    "  helo and timeout untouched");
	tap_ok(smtp_url_parse(&c, "smtp://127.0.0.1:2525", err,
	    sizeof(err)) == 0 && strcmp(c.host, "127.0.0.1") == 0 &&
	    c.port == 2525, "smtp://IPv4:PORT");
	tap_ok(smtp_url_parse(&c, "smtp://[::1]:26", err, sizeof(err)) == 0 &&
	    strcmp(c.host, "::1") == 0 && c.port == 26, "smtp://[IPv6]:PORT");
	tap_ok(smtp_url_parse(&c, "SMTP://mx/", err, sizeof(err)) == 0 &&
	    strcmp(c.host, "mx") == 0 && c.port == 25,
	    "the scheme in capitals, a trailing slash");
	for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		err[0] = '\0';
		tap_ok(smtp_url_parse(&c, bad[i], err, sizeof(err)) == -1 &&
		    err[0] != '\0', "refused: %s (%s)", bad[i], err);
	}
	tap_ok(strcmp(c.host, "mx") == 0, "a refused URL leaves c alone");
}

/* RFC 5321 §4.5.2 transparency, and the lines made CRLF. */
static const struct {
	const char	*in, *want, *name;
} stuff_cases[] = {
	{ "a\n.b\r\n..c\rd", "a\r\n..b\r\n...c\r\nd\r\n.\r\n",
	    "dot-stuffing, LF, CRLF and CR made CRLF, a last CRLF added" },
	{ "", ".\r\n", "an empty message" },
	{ "x\r\n", "x\r\n.\r\n", "a message ending in CRLF" },
	{ ".", "..\r\n.\r\n", "a lone dot" },
	{ "\r\n.\r\n", "\r\n..\r\n.\r\n", "the end-of-data line inside" },
	{ "a\r\r\nb", "a\r\n\r\nb\r\n.\r\n", "CR then CRLF: two lines" },
};

static void
test_stuff(void)
{
	struct wbuf	b;
	char		got[256];
	size_t		i;

	for (i = 0; i < sizeof(stuff_cases) / sizeof(stuff_cases[0]); i++) {
		wbuf_init(&b);
		smtp_dot_stuff(stuff_cases[i].in, strlen(stuff_cases[i].in),
		    &b);
		snprintf(got, sizeof(got), "%.*s", (int)b.len,
		    (char *)b.data);
		TAP_STREQ(got, stuff_cases[i].want, stuff_cases[i].name);
		wbuf_free(&b);
	}
	TAP_STREQ(smtp_result_name(SMTP_OK), "ok", "result names");
	TAP_STREQ(smtp_result_name(SMTP_PERMFAIL), "permfail", "  permfail");
}

/*
 * A scripted relay. Each step checks the start of the line it gets and
 * answers; a reply of NULL closes the connection, "" says nothing, and
 * '|' in a reply sends what comes before it 20 ms early.
 */
struct step {
	const char	*expect;
	const char	*reply;
};

static struct {
	struct event_base	*base;
	struct evconnlistener	*lis;
	int			 port;
	const struct step	*steps;
	int			 at;
	int			 in_data;
	char			 data[8192];
	size_t			 data_len;
	char			 lines[2048];	/* lines read */
	int			 mismatch;
	struct bufferevent	*bev;
	const char		*rest;	/* of a reply, still to go */
	struct event		*later;
} fk;

static struct {
	int			 calls;
	enum smtp_result	 r;
	int			 code;
	char			 reply[SMTP_REASON_MAX];
} got;

static void
fake_drop(void)
{
	if (fk.bev != NULL)
		bufferevent_free(fk.bev);
	fk.bev = NULL;
}

static void
fake_send(const char *s)
{
	const char	*bar = strchr(s, '|');
	struct timeval	 tv = { 0, 20000 };

	if (bar == NULL) {
		bufferevent_write(fk.bev, s, strlen(s));
		return;
	}
	bufferevent_write(fk.bev, s, (size_t)(bar - s));
	fk.rest = bar + 1;
	evtimer_add(fk.later, &tv);
}

static void
fake_later(evutil_socket_t fd, short ev, void *arg)
{
	if (fk.bev != NULL && fk.rest != NULL)
		fake_send(fk.rest);
}

static void
fake_step(void)
{
	const struct step	*s = &fk.steps[fk.at];

	if (s->expect == NULL && s->reply == NULL && fk.at > 0) {
		/* Past the script: take whatever as QUIT. */
		fake_send("221 bye\r\n");
		return;
	}
	fk.at++;
	if (s->reply == NULL) {
		fake_drop();
		return;
	}
	fake_send(s->reply);
}

static void
fake_read(struct bufferevent *bev, void *arg)
{
	char	*line;
	size_t	 n;

	while (fk.bev != NULL && (line = evbuffer_readln(
	    bufferevent_get_input(bev), &n, EVBUFFER_EOL_CRLF_STRICT)) !=
	    NULL) {
		if (fk.in_data) {
			if (strcmp(line, ".") == 0) {
				fk.in_data = 0;
				fake_step();
			} else if (fk.data_len + n + 2 < sizeof(fk.data)) {
				memcpy(fk.data + fk.data_len, line, n);
				memcpy(fk.data + fk.data_len + n, "\r\n", 2);
				fk.data_len += n + 2;
			}
			free(line);
			continue;
		}
		if (strlen(fk.lines) + n + 2 < sizeof(fk.lines)) {
			strcat(fk.lines, line);
			strcat(fk.lines, "\n");
		}
		if (fk.steps[fk.at].expect != NULL && strncasecmp(line,
		    fk.steps[fk.at].expect,
		    strlen(fk.steps[fk.at].expect)) != 0)
			fk.mismatch++;
		if (strncasecmp(line, "DATA", 4) == 0 &&
		    fk.steps[fk.at].reply != NULL &&
		    strncmp(fk.steps[fk.at].reply, "354", 3) == 0)
			fk.in_data = 1;
		free(line);
		fake_step();
	}
}

static void
fake_event(struct bufferevent *bev, short what, void *arg)
{
	fake_drop();
}

static void
fake_accept(struct evconnlistener *l, evutil_socket_t fd,
    struct sockaddr *sa, int salen, void *arg)
{
	fake_drop();
	fk.bev = bufferevent_socket_new(fk.base, fd, BEV_OPT_CLOSE_ON_FREE);
	bufferevent_setcb(fk.bev, fake_read, NULL, fake_event, NULL);
	bufferevent_enable(fk.bev, EV_READ | EV_WRITE);
	fk.at = 0;
	fake_step();
}

static void
done(void *arg, enum smtp_result r, int code, const char *reply)
{
	got.calls++;
	got.r = r;
	got.code = code;
	snprintf(got.reply, sizeof(got.reply), "%s", reply);
	event_base_loopbreak(fk.base);
}

static void
stop_cb(evutil_socket_t fd, short ev, void *arg)
{
	event_base_loopbreak(fk.base);
}

/* Run the event loop for ms milliseconds. */
static void
spin(int ms)
{
	struct event	*stop;
	struct timeval	 tv = { ms / 1000, ms % 1000 * 1000 };

	stop = evtimer_new(fk.base, stop_cb, NULL);
	evtimer_add(stop, &tv);
	event_base_dispatch(fk.base);
	event_free(stop);
}

/* Reset the outcome and the fake relay to steps; c to reach it. */
static void
setup(struct smtp_conf *c, const struct step *steps, const char *host,
    int port)
{
	memset(&got, 0, sizeof(got));
	fk.steps = steps;
	fk.at = fk.in_data = fk.mismatch = 0;
	fk.data_len = 0;
	fk.lines[0] = '\0';
	fk.rest = NULL;
	smtp_conf_defaults(c);
	snprintf(c->host, sizeof(c->host), "%s", host ? host : "127.0.0.1");
	c->port = port ? port : fk.port;
}

/* Run one transaction against steps; the outcome goes to got. */
static void
run(const struct step *steps, const char *msg, int timeout_ms, int port,
    const char *host)
{
	struct smtp_conf	 c;
	struct smtp_txn		*t;
	char			 err[128];

	setup(&c, steps, host, port);
	c.timeout_ms = timeout_ms;
	snprintf(c.helo, sizeof(c.helo), "gw.test");
	t = smtp_send(fk.base, &c, "lm@example.org", "alice@example.net", msg,
	    strlen(msg), done, NULL, err, sizeof(err));
	if (t == NULL) {
		tap_diag("smtp_send: %s", err);
		return;
	}
	spin(5000);
	fake_drop();
}

static const char ehlo_size[] = "250-relay.test\r\n250-PIPELINING\r\n"
    "250-SIZE 100000\r\n250 8BITMIME\r\n";

/* The relay scripts: what the fake relay says to each line. */
static const struct step	happy[] = {
	{ NULL, "220-relay.test ESMTP|\r\n220 ready\r\n" },
	{ "EHLO gw.test", ehlo_size },
	{ "MAIL FROM:<lm@example.org> SIZE=", "250 2.1.0 ok\r\n" },
	{ "RCPT TO:<alice@example.net>", "250 2.1.5 ok\r\n" },
	{ "DATA", "354 go ahead\r\n" },
	{ NULL, "250 2.0.0 queued as 4711\r\n" },
	{ "QUIT", "221 bye\r\n" },
	{ NULL, NULL }
};
static const struct step	helo[] = {
	{ NULL, "220 old relay\r\n" },
	{ "EHLO", "502 5.5.1 what?\r\n" },
	{ "HELO gw.test", "250 hi\r\n" },
	{ "MAIL FROM:<lm@example.org>", "250 ok\r\n" },
	{ "RCPT", "250 ok\r\n" },
	{ "DATA", "354 go\r\n" },
	{ NULL, "250 ok\r\n" },
	{ "QUIT", "221 bye\r\n" },
	{ NULL, NULL }
};
static const struct step	g554[] = {
	{ NULL, "554 5.7.1 no service for you\r\n" },
	{ "QUIT", "221 bye\r\n" }, { NULL, NULL }
};
static const struct step	g421[] = {
	{ NULL, "421 4.3.2 busy, try later\r\n" },
	{ "QUIT", NULL }, { NULL, NULL }
};
static const struct step	r550[] = {
	{ NULL, "220 hi\r\n" }, { "EHLO", "250 relay\r\n" },
	{ "MAIL FROM:<lm@example.org>", "250 ok\r\n" },
	{ "RCPT", "550-5.1.1 no such user\r\n550 5.1.1 really\r\n" },
	{ "QUIT", "221 bye\r\n" }, { NULL, NULL }
};
static const struct step	r451[] = {
	{ NULL, "220 hi\r\n" }, { "EHLO", "250 relay\r\n" },
	{ "MAIL", "250 ok\r\n" },
	{ "RCPT", "451 4.7.1 greylisted\r\n" },
	{ "QUIT", "221 bye\r\n" }, { NULL, NULL }
};
static const struct step	d552[] = {
	{ NULL, "220 hi\r\n" }, { "EHLO", "250 relay\r\n" },
	{ "MAIL", "250 ok\r\n" }, { "RCPT", "250 ok\r\n" },
	{ "DATA", "354 go\r\n" }, { NULL, "552 5.3.4 too big\r\n" },
	{ "QUIT", "221 bye\r\n" }, { NULL, NULL }
};
static const struct step	small[] = {
	{ NULL, "220 hi\r\n" },
	{ "EHLO", "250-relay\r\n250 SIZE 10\r\n" },
	{ "QUIT", "221 bye\r\n" }, { NULL, NULL }
};
static const struct step	junk[] = {
	{ NULL, "hello there\r\n" }, { NULL, NULL }
};
static const struct step	drop[] = {
	{ NULL, "220 hi\r\n" }, { "EHLO", "250 relay\r\n" },
	{ "MAIL", "250 ok\r\n" }, { "RCPT", NULL }, { NULL, NULL }
};
static const struct step	silent[] = {
	{ NULL, "" }, { NULL, NULL }
};
static const struct step	noquit[] = {
	{ NULL, "220 hi\r\n" }, { "EHLO", "250 relay\r\n" },
	{ "MAIL", "250 ok\r\n" }, { "RCPT", "250 ok\r\n" },
	{ "DATA", "354 go\r\n" }, { NULL, "250 ok\r\n" },
	{ "QUIT", "" }, { NULL, NULL }
};

static void
test_sessions(void)
{
	run(happy, "Subject: x\n\n.one\n..two\nend", 2000, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_OK && got.code == 250,
	    "a message goes through (%s)", got.reply);
	TAP_STREQ(got.reply, "250 2.0.0 queued as 4711", "  the relay's words");
	tap_ok(fk.mismatch == 0 && fk.at == 7, "  EHLO, MAIL with SIZE=, RCPT, "
	    "DATA, QUIT in order; a greeting in two pieces");
	TAP_STREQ(fk.data, "Subject: x\r\n\r\n..one\r\n...two\r\nend\r\n",
	    "  the data CRLF'd and dot-stuffed");
	tap_ok(strstr(fk.lines, "SIZE=37\n") != NULL,
	    "  SIZE= the octets sent");

	run(helo, "x", 2000, 0, NULL);
	tap_ok(got.r == SMTP_OK && fk.mismatch == 0 &&
	    strstr(fk.lines, "MAIL FROM:<lm@example.org>\n") != NULL,
	    "EHLO 502: HELO, and MAIL without SIZE (%s)", got.reply);

	run(g554, "x", 2000, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_PERMFAIL && got.code == 554,
	    "a 554 greeting: permfail");
	TAP_STREQ(got.reply, "554 5.7.1 no service for you", "  its words");
	tap_ok(strstr(fk.lines, "QUIT") != NULL, "  and we said QUIT");

	run(g421, "x", 2000, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_TEMPFAIL && got.code == 421,
	    "a 421 greeting: tempfail, closed at QUIT (%s)", got.reply);

	run(r550, "x", 2000, 0, NULL);
	tap_ok(got.r == SMTP_PERMFAIL && got.code == 550,
	    "550 on RCPT: permfail");
	TAP_STREQ(got.reply, "550 5.1.1 no such user 5.1.1 really",
	    "  a multi-line reply's lines joined");
	run(r451, "x", 2000, 0, NULL);
	tap_ok(got.r == SMTP_TEMPFAIL && got.code == 451,
	    "451 on RCPT: tempfail (%s)", got.reply);
	run(d552, "x", 2000, 0, NULL);
	tap_ok(got.r == SMTP_PERMFAIL && got.code == 552,
	    "552 after the data: permfail (%s)", got.reply);

	run(small, "0123456789abc", 2000, 0, NULL);
	tap_ok(got.r == SMTP_PERMFAIL && got.code == 0 &&
	    strstr(fk.lines, "MAIL") == NULL,
	    "over the relay's SIZE: permfail before MAIL (%s)", got.reply);

	run(junk, "x", 2000, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_TEMPFAIL && got.code == 0,
	    "a malformed greeting: tempfail");
	TAP_STREQ(got.reply, "malformed reply to the greeting", "  its reason");

	run(drop, "x", 2000, 0, NULL);
	tap_ok(got.r == SMTP_TEMPFAIL, "dropped at RCPT: tempfail");
	TAP_STREQ(got.reply, "closed by the relay while waiting for RCPT TO",
	    "  its reason");

	run(silent, "x", 200, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_TEMPFAIL, "no greeting: "
	    "tempfail");
	TAP_STREQ(got.reply, "timeout: no reply to the greeting within 200 ms",
	    "  its reason");

	run(noquit, "x", 200, 0, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_OK && got.code == 250,
	    "no reply to QUIT: still ok, once (%s)", got.reply);
}

/* A port where nothing listens; a host name resolved. */
static void
test_sessions_connect(void)
{
	struct sockaddr_in	 sin;
	int			 closed_port, s;

	s = socket(AF_INET, SOCK_STREAM, 0);
	memset(&sin, 0, sizeof(sin));
	sin.sin_family = AF_INET;
	sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	bind(s, (struct sockaddr *)&sin, sizeof(sin));
	{
		socklen_t	sl = sizeof(sin);

		getsockname(s, (struct sockaddr *)&sin, &sl);
	}
	closed_port = ntohs(sin.sin_port);
	close(s);
	run(happy, "x", 2000, closed_port, NULL);
	tap_ok(got.calls == 1 && got.r == SMTP_TEMPFAIL && got.code == 0,
	    "nothing listening: tempfail");
	TAP_STREQ(got.reply, "connect: Connection refused", "  its reason");

	run(happy, "x", 2000, 0, "localhost");
	tap_ok(got.calls == 1 && got.r == SMTP_OK,
	    "a host name through evdns and /etc/hosts (%s)", got.reply);
}

/* Cancelled sessions; sessions refused before they start. */
static void
test_sessions_cancel(void)
{
	struct smtp_conf	 c;
	struct smtp_txn		*t;
	char			 err[128];

	setup(&c, happy, NULL, 0);
	t = smtp_send(fk.base, &c, "", "alice@example.net", "x", 1, done,
	    NULL, err, sizeof(err));
	tap_ok(t != NULL, "a null reverse-path is allowed");
	smtp_cancel(t);
	spin(100);
	fake_drop();
	tap_ok(got.calls == 0, "cancelled: no callback");
	snprintf(c.host, sizeof(c.host), "localhost");
	t = smtp_send(fk.base, &c, "", "alice@example.net", "x", 1, done,
	    NULL, err, sizeof(err));
	smtp_cancel(t);
	spin(100);
	tap_ok(got.calls == 0, "cancelled while resolving: no callback");

	snprintf(c.host, sizeof(c.host), "127.0.0.1");
	tap_ok(smtp_send(fk.base, &c, "lm@example.org", "bob", "x", 1, done,
	    NULL, err, sizeof(err)) == NULL && strcmp(err,
	    "bad RCPT TO address") == 0, "refused to start: %s", err);
	tap_ok(smtp_send(fk.base, &c, "a\r\nb@c", "b@c", "x", 1, done, NULL,
	    err, sizeof(err)) == NULL && strcmp(err, "bad MAIL FROM address")
	    == 0, "refused to start: %s", err);
	snprintf(c.helo, sizeof(c.helo), "two words");
	tap_ok(smtp_send(fk.base, &c, "a@b", "b@c", "x", 1, done, NULL, err,
	    sizeof(err)) == NULL && strcmp(err, "bad HELO name") == 0,
	    "refused to start: %s", err);
	c.helo[0] = '\0';
	c.port = 0;
	tap_ok(smtp_send(fk.base, &c, "a@b", "b@c", "x", 1, done, NULL, err,
	    sizeof(err)) == NULL && strcmp(err, "no relay host and port") == 0,
	    "refused to start: %s", err);
	tap_ok(got.calls == 0, "  and no callback for those");
}

int
main(void)
{
	struct sockaddr_in	sin;
	socklen_t		sl = sizeof(sin);

	test_reply_good();
	test_reply_bad();
	test_url();
	test_stuff();

	fk.base = event_base_new();
	fk.later = evtimer_new(fk.base, fake_later, NULL);
	memset(&sin, 0, sizeof(sin));
	sin.sin_family = AF_INET;
	sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	fk.lis = evconnlistener_new_bind(fk.base, fake_accept, NULL,
	    LEV_OPT_CLOSE_ON_FREE | LEV_OPT_REUSEABLE, 16,
	    (struct sockaddr *)&sin, sizeof(sin));
	if (fk.lis == NULL) {
		printf("Bail out! no listener on 127.0.0.1\n");
		return 1;
	}
	getsockname(evconnlistener_get_fd(fk.lis), (struct sockaddr *)&sin,
	    &sl);
	fk.port = ntohs(sin.sin_port);
	test_sessions();
	test_sessions_connect();
	test_sessions_cancel();
	evconnlistener_free(fk.lis);
	event_free(fk.later);
	event_base_free(fk.base);
	return tap_done();
}
