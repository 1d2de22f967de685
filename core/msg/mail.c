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
 * The message as an e-mail (core/msg/mail.h): RFC 5322 headers folded to 78
 * columns, RFC 2047 encoded-words, quoted-printable and base64 bodies.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "err.h"
#include "mail.h"
#include "mime.h"
#include "rand.h"
#include "utf8.h"
#include "valid.h"
#include "wbuf.h"

#define MAIL_QP_LINE	76	/* RFC 2045 §6.7 (5), the '=' included */
#define MAIL_B64_LINE	76	/* RFC 2045 §6.8 */
/*
 * Octets of UTF-8 in one encoded-word: 42 make 56 base64 characters, a
 * 68-character "=?UTF-8?B?...?=" that fits after "Subject: " in 78
 * columns (RFC 2047 §2 allows 75).
 */
#define MAIL_EW_OCTETS	42
/* A word longer than this cannot be folded onto a line of 78. */
#define MAIL_WORD_MAX	69

int
mail_addr_valid(const char *s)
{
	if (s == NULL)
		return -1;
	return valid_addr_spec(s, strnlen(s, MAIL_ADDR_MAX + 1)) ? 0 : -1;
}

static int	mail_split_from(const char *, const char **, size_t *,
		    const char **, size_t *);

int
mail_from_addr(const char *from, char *out, size_t outsz)
{
	const char	*name, *addr;
	size_t		 namelen, addrlen;

	if (from == NULL || mail_split_from(from, &name, &namelen, &addr,
	    &addrlen) == -1 || !valid_addr_spec(addr, addrlen) ||
	    addr + addrlen + (addr != from) != from + strlen(from) ||
	    addrlen >= outsz)
		return -1;
	memcpy(out, addr, addrlen);
	out[addrlen] = '\0';
	return 0;
}

/*
 * A header being written: folding (RFC 5322 §2.2.3) puts a CRLF before
 * the space that precedes a token that would pass column 78. A token
 * longer than a line (a very long address) keeps a line of its own.
 */
struct mail_hdr {
	struct wbuf	*b;
	size_t		 col;
	size_t		 name;	/* the "Name:" columns */
};

static void
mail_hdr_start(struct mail_hdr *h, struct wbuf *b, const char *name)
{
	h->b = b;
	wbuf_addstr(b, name);
	wbuf_addc(b, ':');
	h->name = h->col = strlen(name) + 1;
}

static void
mail_hdr_token(struct mail_hdr *h, const char *tok, size_t len)
{
	if (h->col > h->name && h->col + 1 + len > MAIL_LINE_MAX) {
		wbuf_addstr(h->b, "\r\n");
		h->col = 0;
	}
	wbuf_addc(h->b, ' ');
	wbuf_add(h->b, tok, len);
	h->col += 1 + len;
}

static void
mail_hdr_end(struct mail_hdr *h)
{
	wbuf_addstr(h->b, "\r\n");
}

/*
 * UTF-8 as "=?UTF-8?B?...?=" words (RFC 2047 §4.1), each of whole
 * characters (§5 (3)); the space between two words is not part of the
 * text when it is decoded (§6.2).
 */
static void
mail_hdr_encoded(struct mail_hdr *h, const char *s, size_t len)
{
	char	word[128];
	size_t	i = 0, n, w;

	while (i < len) {
		n = len - i < MAIL_EW_OCTETS ? len - i : MAIL_EW_OCTETS;
		/* Back up to the start of a character. */
		while (i + n < len && n > 1 &&
		    ((unsigned char)s[i + n] & 0xC0) == 0x80)
			n--;
		memcpy(word, "=?UTF-8?B?", 10);
		w = 10 + mime_base64(s + i, n, word + 10);
		memcpy(word + w, "?=", 2);
		mail_hdr_token(h, word, w + 2);
		i += n;
	}
}

/*
 * Text as plain words when that is safe and fits, else as encoded-
 * words. phrase: a display name, whose words must be atoms.
 */
static void
mail_hdr_words(struct mail_hdr *h, const char *s, size_t len, int phrase)
{
	size_t	i, start, word = 0;
	int	plain = 1;

	for (i = 0; i < len && plain; i++) {
		unsigned char c = (unsigned char)s[i];

		if (c == ' ') {
			word = 0;
			continue;
		}
		if (c < 0x21 || c > 0x7E || (phrase && !valid_atext(c)) ||
		    ++word > MAIL_WORD_MAX ||
		    (c == '=' && i + 1 < len && s[i + 1] == '?'))
			plain = 0;
	}
	if (!plain) {
		mail_hdr_encoded(h, s, len);
		return;
	}
	/* Split at each space: folding keeps it, unfolding restores it. */
	for (start = i = 0; i <= len; i++)
		if (i == len || s[i] == ' ') {
			mail_hdr_token(h, s + start, i - start);
			start = i + 1;
		}
}

/*
 * Quoted-printable (RFC 2045 §6.7) of UTF-8 text whose line breaks are
 * LF, CRLF or CR, with CRLF hard breaks and '=' soft breaks.
 */
static void
mail_qp(struct wbuf *b, const char *s, size_t len)
{
	static const char	hex[] = "0123456789ABCDEF";
	char			tok[3];
	size_t			i, col = 0, n;
	unsigned char		c;
	int			eol, from;

	for (i = 0; i < len; i++) {
		c = (unsigned char)s[i];
		if (c == '\r' || c == '\n') {
			if (c == '\r' && i + 1 < len && s[i + 1] == '\n')
				i++;
			wbuf_addstr(b, "\r\n");
			col = 0;
			continue;
		}
		eol = i + 1 == len || s[i + 1] == '\r' || s[i + 1] == '\n';
		/* mbox writers turn a line's "From " into ">From ". */
		from = col == 0 && c == 'F' && len - i >= 5 &&
		    memcmp(s + i, "From ", 5) == 0;
		if ((c >= 33 && c <= 126 && c != '=' && !from) ||
		    ((c == ' ' || c == '\t') && !eol)) {
			tok[0] = (char)c;
			n = 1;
		} else {
			tok[0] = '=';
			tok[1] = hex[c >> 4];
			tok[2] = hex[c & 15];
			n = 3;
		}
		/* Room for a soft break's '=' unless the line ends here. */
		if (col + n > MAIL_QP_LINE - (eol ? 0 : 1)) {
			wbuf_addstr(b, "=\r\n");
			col = 0;
		}
		wbuf_add(b, tok, n);
		col += n;
	}
}

/* HTML text: the five specials escaped, line breaks as <br>. */
static const char *const mail_html_esc[256] = {
	['&'] = "&amp;", ['<'] = "&lt;", ['>'] = "&gt;", ['"'] = "&quot;",
	['\''] = "&#39;", ['\r'] = "<br>\n", ['\n'] = "<br>\n",
};

static void
mail_html_text(struct wbuf *b, const char *s, size_t len)
{
	const char	*cr;

	/* CRLF is one line break, not two. */
	while ((cr = memmem(s, len, "\r\n", 2)) != NULL) {
		wbuf_addesc(b, s, (size_t)(cr - s), mail_html_esc);
		len -= (size_t)(cr + 1 - s);
		s = cr + 1;
	}
	wbuf_addesc(b, s, len, mail_html_esc);
}

/* RFC 5322 §3.3 in UTC, with English names whatever the locale. */
static int
mail_date(struct wbuf *b, time_t t)
{
	static const char	*wday[] = { "Sun", "Mon", "Tue", "Wed", "Thu",
				    "Fri", "Sat" };
	static const char	*mon[] = { "Jan", "Feb", "Mar", "Apr", "May",
				    "Jun", "Jul", "Aug", "Sep", "Oct", "Nov",
				    "Dec" };
	struct tm		 tm;

	if (gmtime_r(&t, &tm) == NULL || tm.tm_year + 1900 > 9999)
		return -1;
	wbuf_printf(b, "Date: %s, %02d %s %04d %02d:%02d:%02d +0000\r\n",
	    wday[tm.tm_wday], tm.tm_mday, mon[tm.tm_mon], tm.tm_year + 1900,
	    tm.tm_hour, tm.tm_min, tm.tm_sec);
	return 0;
}

/* Check a UTF-8 field: its limit, its encoding, control characters. */
static int
mail_check_text(const char *what, const char *s, size_t max, int controls,
    char *err, size_t errlen)
{
	size_t	len = strnlen(s, max + 1), i;
	long	bad;

	if (len > max) {
		err_set(err, errlen, "%s: longer than %zu octets", what, max);
		return -1;
	}
	if ((bad = utf8_bad(s, len)) >= 0) {
		err_set(err, errlen, "%s: bad UTF-8 at octet %ld", what, bad);
		return -1;
	}
	for (i = 0; i < len && !controls; i++)
		if ((unsigned char)s[i] < 0x20 || s[i] == 0x7F) {
			err_set(err, errlen, "%s: control character 0x%02x at "
			    "octet %zu", what, (unsigned char)s[i], i);
			return -1;
		}
	return 0;
}

/* From: "Name <addr>" or "addr"; the name's span goes to *name. */
static int
mail_split_from(const char *from, const char **name, size_t *namelen,
    const char **addr, size_t *addrlen)
{
	const char	*lt, *end;
	size_t		 len;

	len = strnlen(from, MAIL_NAME_MAX + MAIL_ADDR_MAX + 8);
	end = from + len;
	if ((lt = memchr(from, '<', len)) == NULL) {
		*name = from;
		*namelen = 0;
		*addr = from;
		*addrlen = len;
		return 0;
	}
	if (len < 2 || end[-1] != '>')
		return -1;
	*addr = lt + 1;
	*addrlen = (size_t)(end - 1 - *addr);
	*name = from;
	*namelen = (size_t)(lt - from);
	while (*namelen > 0 && (*name)[0] == ' ') {
		(*name)++;
		(*namelen)--;
	}
	while (*namelen > 0 && (*name)[*namelen - 1] == ' ')
		(*namelen)--;
	/* "LiveMail" <lm@example.org>: the quotes are not the name. */
	if (*namelen >= 2 && (*name)[0] == '"' &&
	    (*name)[*namelen - 1] == '"') {
		(*name)++;
		*namelen -= 2;
	}
	return 0;
}

/* Width and height from the GIF's logical screen descriptor. */
static int
mail_gif_size(const uint8_t *p, size_t len, int *w, int *h)
{
	if (p == NULL || len < 13 || (memcmp(p, "GIF87a", 6) != 0 &&
	    memcmp(p, "GIF89a", 6) != 0))
		return -1;
	*w = p[6] | p[7] << 8;
	*h = p[8] | p[9] << 8;
	return 0;
}

static void
mail_part_head(struct wbuf *b, const char *bound, const char *type)
{
	wbuf_printf(b, "\r\n--%s\r\nContent-Type: %s\r\n", bound, type);
}


/* An http(s):// URL of printable ASCII, at most MAIL_LINK_MAX octets. */
static int
mail_check_link(const char *what, const char *link, char *err, size_t errlen)
{
	size_t	n = strnlen(link, MAIL_LINK_MAX + 1);

	if (n > MAIL_LINK_MAX)
		return err_set(err, errlen, "%s: longer than %d octets", what,
		    MAIL_LINK_MAX);
	if (strncasecmp(link, "http://", 7) != 0 &&
	    strncasecmp(link, "https://", 8) != 0)
		return err_set(err, errlen, "%s: not an http:// or https:// "
		    "URL", what);
	for (n = 0; link[n] != '\0'; n++)
		if ((unsigned char)link[n] < 0x21 ||
		    (unsigned char)link[n] > 0x7E)
			return err_set(err, errlen, "%s: octet 0x%02x at %zu",
			    what, (unsigned char)link[n], n);
	return 0;
}
static int
mail_check(const struct mail_msg *m, char *err, size_t errlen)
{
	const char	*name, *addr, *missing = NULL;
	size_t		 namelen, addrlen, n;

	if (m == NULL)
		missing = "message";
	else if (m->from == NULL)
		missing = "from";
	else if (m->to == NULL)
		missing = "to";
	else if (m->subject == NULL)
		missing = "subject";
	else if (m->text == NULL)
		missing = "text";
	else if (m->link == NULL)
		missing = "link";
	else if (m->message_id_domain == NULL)
		missing = "message_id_domain";
	else if (m->date <= 0)
		missing = "date";
	if (missing != NULL)
		return err_set(err, errlen, "missing field: %s", missing);
	if (mail_split_from(m->from, &name, &namelen, &addr, &addrlen) == -1 ||
	    !valid_addr_spec(addr, addrlen) ||
	    addr + addrlen + (addr != m->from) != m->from + strlen(m->from))
		return err_set(err, errlen, "From: not an address we send to");
	if (namelen > MAIL_NAME_MAX)
		return err_set(err, errlen, "From: display name longer than %d "
		    "octets", MAIL_NAME_MAX);
	for (n = 0; n < namelen; n++)
		if ((unsigned char)name[n] < 0x20 || name[n] == 0x7F ||
		    name[n] == '"' || name[n] == '\\') {
			err_set(err, errlen, "From: display name holds 0x%02x",
			    (unsigned char)name[n]);
			return -1;
		}
	if (utf8_bad(name, namelen) >= 0)
		return err_set(err, errlen, "From: display name: bad UTF-8");
	if (mail_addr_valid(m->to) == -1)
		return err_set(err, errlen, "To: not an address we send to");
	if (mail_check_text("subject", m->subject, MAIL_SUBJECT_MAX, 0, err,
	    errlen) == -1 ||
	    mail_check_text("text", m->text, MAIL_TEXT_MAX, 1, err,
	    errlen) == -1)
		return -1;
	if (mail_check_link("link", m->link, err, errlen) == -1 ||
	    (m->link3d != NULL && mail_check_link("link3d", m->link3d, err,
	    errlen) == -1))
		return -1;
	if (!valid_host(m->message_id_domain,
	    strnlen(m->message_id_domain, 254))) {
		err_set(err, errlen, "message_id_domain: not a host name");
		return -1;
	}
	if (m->gif != NULL && m->gif_len > MAIL_GIF_MAX)
		return err_set(err, errlen, "picture: larger than %u octets",
		    MAIL_GIF_MAX);
	return 0;
}

/* The message header (RFC 5322 §3.6), folded, and the preamble. */
static void
mail_headers(struct wbuf *out, const struct mail_msg *m, const char *mid,
    const char *rel, const char *alt, int with_gif)
{
	struct mail_hdr	 h;
	char		 buf[MAIL_ADDR_MAX + 3];	/* "<addr>" */
	const char	*name, *addr;
	size_t		 namelen, addrlen;

	mail_split_from(m->from, &name, &namelen, &addr, &addrlen);
	mail_hdr_start(&h, out, "From");
	if (namelen > 0) {
		mail_hdr_words(&h, name, namelen, 1);
		snprintf(buf, sizeof(buf), "<%.*s>", (int)addrlen, addr);
		mail_hdr_token(&h, buf, addrlen + 2);
	} else
		mail_hdr_token(&h, addr, addrlen);
	mail_hdr_end(&h);
	mail_hdr_start(&h, out, "To");
	mail_hdr_token(&h, m->to, strlen(m->to));
	mail_hdr_end(&h);
	mail_hdr_start(&h, out, "Subject");
	if (m->subject[0] != '\0')
		mail_hdr_words(&h, m->subject, strlen(m->subject), 0);
	mail_hdr_end(&h);
	mail_hdr_start(&h, out, "Message-ID");
	wbuf_printf(out, " <%s@%s>\r\n", mid, m->message_id_domain);
	wbuf_addstr(out, "MIME-Version: 1.0\r\n");
	mail_hdr_start(&h, out, "Content-Type");
	if (with_gif) {
		mail_hdr_token(&h, "multipart/related;", 18);
		snprintf(buf, sizeof(buf), "boundary=\"%s\";", rel);
		mail_hdr_token(&h, buf, strlen(buf));
		mail_hdr_token(&h, "type=\"multipart/alternative\"", 28);
	} else {
		mail_hdr_token(&h, "multipart/alternative;", 22);
		snprintf(buf, sizeof(buf), "boundary=\"%s\"", alt);
		mail_hdr_token(&h, buf, strlen(buf));
	}
	mail_hdr_end(&h);
	wbuf_addstr(out, "\r\nThis is a MIME message with a LiveMail message "
	    "in it.\r\n");
}

/* The text/plain part: the text, then the link unless the text has it. */
static void
mail_text_part(struct wbuf *out, const struct mail_msg *m, const char *alt)
{
	size_t	n;

	mail_part_head(out, alt, "text/plain; charset=UTF-8");
	wbuf_addstr(out, "Content-Transfer-Encoding: quoted-printable\r\n"
	    "\r\n");
	mail_qp(out, m->text, strlen(m->text));
	if (strstr(m->text, m->link) == NULL) {
		n = strlen(m->text);
		wbuf_addstr(out, n > 0 && (m->text[n - 1] == '\n' ||
		    m->text[n - 1] == '\r') ? "\r\n" : "\r\n\r\n");
		mail_qp(out, m->link, strlen(m->link));
	}
	if (m->link3d != NULL) {
		char	line[sizeof(MAIL_3D_TEXT) + MAIL_LINK_MAX];

		snprintf(line, sizeof(line), "%s%s", MAIL_3D_TEXT, m->link3d);
		wbuf_addstr(out, "\r\n\r\n");
		mail_qp(out, line, strlen(line));
	}
}

/* The text/html part; with a picture, cid names it (RFC 2392). */
static void
mail_html_part(struct wbuf *out, const struct mail_msg *m, const char *alt,
    const char *cid, int w, int hgt)
{
	struct wbuf	 html;

	wbuf_init(&html);
	wbuf_addstr(&html, "<!DOCTYPE html>\n<html><head>"
	    "<meta charset=\"UTF-8\"><title>");
	mail_html_text(&html, m->subject, strlen(m->subject));
	wbuf_addstr(&html, "</title></head>\n<body>\n<p>");
	mail_html_text(&html, m->text, strlen(m->text));
	wbuf_addstr(&html, "</p>\n");
	if (cid != NULL) {
		wbuf_addstr(&html, "<p><a href=\"");
		mail_html_text(&html, m->link, strlen(m->link));
		wbuf_printf(&html, "\"><img src=\"cid:%s@%s\" width=\"%d\" "
		    "height=\"%d\" alt=\"LiveMail message\"></a></p>\n", cid,
		    m->message_id_domain, w, hgt);
	}
	wbuf_addstr(&html, "<p><a href=\"");
	mail_html_text(&html, m->link, strlen(m->link));
	wbuf_addstr(&html, "\">");
	mail_html_text(&html, m->link, strlen(m->link));
	wbuf_addstr(&html, "</a></p>\n");
	if (m->link3d != NULL) {
		wbuf_addstr(&html, "<p><a href=\"");
		mail_html_text(&html, m->link3d, strlen(m->link3d));
		wbuf_addstr(&html, "\">");
		mail_html_text(&html, MAIL_3D_HTML, strlen(MAIL_3D_HTML));
		wbuf_addstr(&html, "</a></p>\n");
	}
	wbuf_addstr(&html, "</body></html>\n");
	mail_part_head(out, alt, "text/html; charset=UTF-8");
	wbuf_addstr(out, "Content-Transfer-Encoding: quoted-printable\r\n"
	    "\r\n");
	if (wbuf_failed(&html))
		out->failed = 1;
	else
		mail_qp(out, (const char *)html.data, html.len);
	wbuf_free(&html);
}

int
mail_build(const struct mail_msg *m, struct wbuf *out, char *err,
    size_t errlen)
{
	char		 tok[RAND_TOKEN_LEN + 1], rel[48], alt[48];
	char		 mid[RAND_TOKEN_LEN + 1], cid[RAND_TOKEN_LEN + 1];
	size_t		 start;
	int		 w = 0, hgt = 0, with_gif;

	if (out == NULL || wbuf_failed(out))
		return err_set(err, errlen, "the output buffer has failed");
	start = out->len;
	if (mail_check(m, err, errlen) == -1)
		return -1;
	with_gif = m->gif != NULL;
	if (with_gif && mail_gif_size(m->gif, m->gif_len, &w, &hgt) == -1)
		return err_set(err, errlen, "picture: not a GIF");
	if (rand_token(tok, sizeof(tok)) == -1 ||
	    rand_token(mid, sizeof(mid)) == -1 ||
	    rand_token(cid, sizeof(cid)) == -1)
		return err_set(err, errlen, "no random bytes");
	/*
	 * "=_" cannot occur in quoted-printable or base64 (RFC 2045 §5.1's
	 * advice), so the boundaries never appear in a body.
	 */
	snprintf(rel, sizeof(rel), "=_lm_r_%s", tok);
	snprintf(alt, sizeof(alt), "=_lm_a_%s", tok);

	if (mail_date(out, m->date) == -1) {
		err_set(err, errlen, "date: not representable");
		out->len = start;
		return -1;
	}
	mail_headers(out, m, mid, rel, alt, with_gif);
	if (with_gif) {
		wbuf_printf(out, "\r\n--%s\r\nContent-Type: "
		    "multipart/alternative;\r\n boundary=\"%s\"\r\n", rel,
		    alt);
	}
	mail_text_part(out, m, alt);
	mail_html_part(out, m, alt, with_gif ? cid : NULL, w, hgt);
	wbuf_printf(out, "\r\n--%s--\r\n", alt);

	if (with_gif) {
		mail_part_head(out, rel, "image/gif; name=\"livemail.gif\"");
		wbuf_printf(out, "Content-Transfer-Encoding: base64\r\n"
		    "Content-ID: <%s@%s>\r\n"
		    "Content-Disposition: inline; filename=\"livemail.gif\"\r\n"
		    "\r\n", cid, m->message_id_domain);
		mime_base64_lines(out, m->gif, m->gif_len, MAIL_B64_LINE);
		wbuf_printf(out, "--%s--\r\n", rel);
	}
	if (wbuf_failed(out)) {
		err_set(err, errlen, "out of memory");
		/* The sticky error belongs to this call: undo it too. */
		out->failed = 0;
		out->len = start < out->len ? start : out->len;
		return -1;
	}
	return 0;
}
