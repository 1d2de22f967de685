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
 * The e-mail that carries a finished message (RFC 5322, MIME RFC 2045-
 * 2047, RFC 2387 multipart/related, RFC 2392 cid: URLs): the words and
 * the link as text and HTML, and the animated GIF inline. No I/O.
 */

#ifndef LM_MAIL_H
#define LM_MAIL_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "valid.h"
#include "wbuf.h"

/* Limits in octets: the address as RFC 5321 §4.5.3.1.3 (without <>). */
#define MAIL_ADDR_MAX		VALID_ADDR_MAX
#define MAIL_LOCAL_MAX		VALID_LOCAL_MAX
#define MAIL_NAME_MAX		128	/* From's display name */
#define MAIL_SUBJECT_MAX	512
#define MAIL_TEXT_MAX		(64u * 1024)
#define MAIL_LINK_MAX		2048
#define MAIL_GIF_MAX		(16u * 1024 * 1024)
#define MAIL_LINE_MAX		78	/* RFC 5322 §2.1.1, no CRLF */
/* Before the 3D link in the text part, and its words in the HTML. */
#define MAIL_3D_TEXT		"Turn the head in 3D: "
#define MAIL_3D_HTML		"Turn the head in 3D"


struct mail_msg {
	const char	*from;	/* "LiveMail <lm@example.org>", addr */
	const char	*to;	/* addr-spec */
	const char	*subject;	/* UTF-8; "" is allowed */
	const char	*text;	/* UTF-8; LF, CRLF or CR line breaks */
	const char	*link;	/* http(s):// URL of the page */
	const char	*link3d;	/* NULL, or the page's 3D player */
	const uint8_t	*gif;	/* NULL: no picture */
	size_t		 gif_len;
	const char	*message_id_domain;	/* "example.org" */
	time_t		 date;	/* > 0 */
};

/*
 * Append the whole message (headers and body, CRLF line ends, no line
 * over MAIL_LINE_MAX octets, 7-bit) to out:
 *   multipart/related; type="multipart/alternative"
 *     multipart/alternative
 *       text/plain; charset=UTF-8, quoted-printable: the text, then the
 *         link on a line of its own unless the text holds it already,
 *         then link3d after MAIL_3D_TEXT when there is one
 *       text/html; charset=UTF-8, quoted-printable: the text and the
 *         link escaped, the picture as <img src="cid:..."> in a link
 *     image/gif, base64, Content-ID, Content-Disposition: inline
 * Without a picture the message is the multipart/alternative alone.
 * Date (UTC), From, To, Subject (RFC 2047 B encoded-words when not
 * plain printable ASCII or too long to fold), Message-ID, MIME-Version.
 * Boundaries and ids are random (core/base/rand.h). -1 with the reason in
 * err, out as it was: a missing field, an address mail_addr_valid()
 * refuses, a display name or subject with control characters, bad
 * UTF-8, a link that is not an http(s) URL of printable ASCII, a
 * message-id domain that is not a host name, a field over its limit.
 */
int	mail_build(const struct mail_msg *m, struct wbuf *out, char *err,
	    size_t errlen);

/*
 * 0 when s is an addr-spec we send to: local@domain in printable ASCII
 * with no spaces, CR, LF, "<>()[],;:\ or quotes; a dot-atom local part
 * of at most 64 octets; a domain of letters, digits, '-' and dots in
 * labels of 1 to 63; at most 254 octets in all (valid_addr_spec()).
 * -1 otherwise.
 */
int	mail_addr_valid(const char *s);

/*
 * The addr-spec of a From value ("Name <addr>", "\"Name\" <addr>" or
 * "addr") into out, for MAIL FROM and the Message-ID's domain. -1 when
 * it holds no address mail_addr_valid() takes, or outsz is too small.
 */
int	mail_from_addr(const char *from, char *out, size_t outsz);

#endif
