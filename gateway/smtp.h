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
 * An SMTP client (RFC 5321) on libevent bufferevents for the e-mail
 * delivery: one transaction to the configured relay per call; and the
 * I/O-free parts (the -M URL, replies, the DATA body) on their own.
 */

#ifndef LM_SMTP_H
#define LM_SMTP_H

#include <stddef.h>

#include "wbuf.h"

#define SMTP_PORT		25
#define SMTP_TIMEOUT_MS		60000	/* when timeout_ms <= 0 */
#define SMTP_REPLY_LINE_MAX	512	/* RFC 5321 §4.5.3.1.5 */
#define SMTP_REPLY_LINES_MAX	100	/* of one multi-line reply */
#define SMTP_REPLY_MAX	(SMTP_REPLY_LINE_MAX * SMTP_REPLY_LINES_MAX)
#define SMTP_REASON_MAX		512	/* the callback's reply */
#define SMTP_MSG_MAX		(64u * 1024 * 1024)

/* livemail-gateway(8) -M and livemail.conf(5): the mail relay. */
struct smtp_conf {
	char	host[256];	/* name, IPv4 or IPv6 address (no []) */
	int	port;
	char	helo[256];	/* our name in EHLO; "" is "localhost" */
	int	timeout_ms;	/* each reply; <= 0: SMTP_TIMEOUT_MS */
};

/* Port 25, helo "localhost", SMTP_TIMEOUT_MS, no host. */
void	smtp_conf_defaults(struct smtp_conf *c);

/*
 * Parse smtp://HOST[:PORT][/] into c's host and port (25 when absent;
 * [IPv6] hosts); helo and timeout_ms are left as they are. -1 with the
 * reason in err: another scheme, user info, a path or query, a bad host
 * or port.
 */
int	smtp_url_parse(struct smtp_conf *c, const char *url, char *err,
	    size_t errlen);

enum smtp_result {
	SMTP_OK,	/* the relay took the message (250 after the data) */
	SMTP_TEMPFAIL,	/* later: 4xx, refused, timeout, dropped */
	SMTP_PERMFAIL	/* 5xx: sending it again will not help */
};

/* "ok", "tempfail", "permfail". */
const char	*smtp_result_name(enum smtp_result r);

/*
 * The outcome, exactly once per smtp_send() that returned a
 * transaction. code is the relay's reply code, 0 when the reason is our
 * own; reply is "550 5.1.1 no such user" (the lines of a multi-line
 * reply joined by spaces, control and 8-bit octets as '?') or our
 * reason ("connect: Connection refused", "timeout: no reply to RCPT TO
 * within 500 ms"). The transaction is already freed: do not cancel it.
 */
typedef void	(*smtp_done_fn)(void *arg, enum smtp_result r, int code,
		    const char *reply);

struct smtp_txn;
struct event_base;

/*
 * Send one message: connect, EHLO (HELO when EHLO gets a 5xx), MAIL
 * FROM:<mail_from> (with SIZE= when the relay lists SIZE, and a
 * PERMFAIL of our own when the message is larger than that), RCPT
 * TO:<rcpt_to>, DATA, the message with its line ends made CRLF and
 * leading dots doubled, ".", QUIT (waiting for its reply, or the
 * timeout, before the callback). Replies 4xx, connection failures,
 * timeouts and malformed or unexpected replies are SMTP_TEMPFAIL, 5xx
 * SMTP_PERMFAIL. msg is copied. mail_from is "" (the null reverse-path)
 * or an address; rcpt_to an address (mail_addr_valid()). NULL with the
 * reason in err, and no callback, when it cannot start (bad arguments,
 * out of memory).
 */
struct smtp_txn	*smtp_send(struct event_base *base,
		    const struct smtp_conf *c, const char *mail_from,
		    const char *rcpt_to, const void *msg, size_t len,
		    smtp_done_fn done, void *arg, char *err, size_t errlen);

/* Stop a transaction and free it; its callback will not run. */
void	smtp_cancel(struct smtp_txn *t);

/*
 * One complete reply at buf (RFC 5321 §4.2: "250-..." lines then
 * "250 ..."; bare LF ends a line too): the code in *code, the text of
 * its lines joined by '\n' in text (truncated to textlen, control and
 * 8-bit octets as '?'). Returns the octets it took, 0 when the reply is
 * not complete yet, -1 when it is malformed: a code that is not three
 * digits from 200 to 599, a separator other than '-' or ' ', codes that
 * differ between lines, a line over SMTP_REPLY_LINE_MAX octets, more
 * than SMTP_REPLY_LINES_MAX lines. A malformed start is -1 before the
 * reply is complete.
 */
int	smtp_reply_parse(const char *buf, size_t len, int *code, char *text,
	    size_t textlen);

/*
 * The DATA body (RFC 5321 §4.5.2): msg with every line end (LF, CRLF
 * or CR) as CRLF, a '.' added before each line's leading '.', a CRLF at
 * the end when the message lacks one, and the final ".\r\n". Appended to
 * out; -1 when out has failed.
 */
int	smtp_dot_stuff(const void *msg, size_t len, struct wbuf *out);

#endif
