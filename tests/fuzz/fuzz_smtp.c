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
 * Fuzz target: what a relay can answer (smtp_reply_parse), the -M URL,
 * the DATA body, and mail_build() on fields cut from the input. The
 * first octet picks; every path checks the invariants its header
 * promises and aborts when one fails.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mail.h"
#include "smtp.h"
#include "wbuf.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);

static void
fuzz_reply(const char *buf, size_t len)
{
	char	text[600];
	int	code = 0, r, code2;
	size_t	i;

	r = smtp_reply_parse(buf, len, &code, text, sizeof(text));
	if (r < -1 || (r > 0 && (size_t)r > len))
		abort();
	if (r <= 0)
		return;
	if (code < 200 || code > 599 || strlen(text) >= sizeof(text) ||
	    buf[r - 1] != '\n')
		abort();
	for (i = 0; text[i] != '\0'; i++)
		if (((unsigned char)text[i] < 0x20 && text[i] != '\n') ||
		    (unsigned char)text[i] > 0x7E)
			abort();
	/* The reply alone parses the same; a part of it is incomplete. */
	if (smtp_reply_parse(buf, (size_t)r, &code2, NULL, 0) != r ||
	    code2 != code || smtp_reply_parse(buf, (size_t)r - 1, &code2,
	    NULL, 0) != 0 || smtp_reply_parse(buf, (size_t)r / 2, &code2,
	    NULL, 0) != 0)
		abort();
}

static void
fuzz_url(const char *buf, size_t len)
{
	struct smtp_conf	c;
	char			url[600], err[128];

	if (len >= sizeof(url))
		len = sizeof(url) - 1;
	memcpy(url, buf, len);
	url[len] = '\0';
	smtp_conf_defaults(&c);
	if (smtp_url_parse(&c, url, err, sizeof(err)) == 0 &&
	    (c.host[0] == '\0' || c.port < 1 || c.port > 65535 ||
	    strlen(c.host) >= sizeof(c.host)))
		abort();
}

static void
fuzz_stuff(const uint8_t *buf, size_t len)
{
	struct wbuf	b;
	size_t		i, bol = 0;

	wbuf_init(&b);
	if (smtp_dot_stuff(buf, len, &b) == -1)
		abort();
	if (b.len < 3 || memcmp(b.data + b.len - 3, ".\r\n", 3) != 0 ||
	    (b.len > 3 && b.data[b.len - 4] != '\n'))
		abort();
	/* CRLF only, and no line "." but the last. */
	for (i = 0; i < b.len; i++) {
		if (b.data[i] == '\r' && (i + 1 == b.len ||
		    b.data[i + 1] != '\n'))
			abort();
		if (b.data[i] == '\n') {
			if (i == 0 || b.data[i - 1] != '\r')
				abort();
			if (i - bol == 2 && b.data[bol] == '.' &&
			    i + 1 != b.len)
				abort();
			bol = i + 1;
		}
	}
	wbuf_free(&b);
}

/* Header names mail_build() writes: anything else is an injection. */
static int
known_header(const char *l)
{
	static const char	*names[] = { "Date:", "From:", "To:",
				    "Subject:", "Message-ID:", "MIME-Version:",
				    "Content-Type:" };
	size_t			 i;

	if (l[0] == ' ')
		return 1;
	for (i = 0; i < sizeof(names) / sizeof(names[0]); i++)
		if (strncmp(l, names[i], strlen(names[i])) == 0)
			return 1;
	return 0;
}

static void
fuzz_mail(const uint8_t *data, size_t size)
{
	static const uint8_t	 gif[] =
	    "GIF89a\x02\x00\x02\x00\x00\x00\x00;";
	struct mail_msg		 m;
	struct wbuf		 b;
	char			*buf, *f[5], err[256];
	size_t			 i, k = 0, col = 0;
	int			 in_hdr = 1;

	/* from, to, subject, text, link: NUL-separated. */
	if ((buf = malloc(size + 1)) == NULL)
		return;
	memcpy(buf, data, size);
	buf[size] = '\0';
	f[k++] = buf;
	for (i = 0; i < size && k < 5; i++)
		if (buf[i] == '\0')
			f[k++] = buf + i + 1;
	while (k < 5)
		f[k++] = "";
	memset(&m, 0, sizeof(m));
	m.from = f[0];
	m.to = f[1];
	m.subject = f[2];
	m.text = f[3];
	m.link = f[4];
	m.gif = size % 2 ? gif : NULL;
	m.gif_len = sizeof(gif) - 1;
	m.message_id_domain = "example.org";
	m.date = 1772368496;
	wbuf_init(&b);
	if (mail_build(&m, &b, err, sizeof(err)) == 0) {
		wbuf_addc(&b, '\0');
		for (i = 0; i + 1 < b.len; i++) {
			unsigned char c = b.data[i];

			if (c > 0x7E || (c == '\r' && b.data[i + 1] != '\n') ||
			    (c == '\n' && (i == 0 || b.data[i - 1] != '\r')))
				abort();
			if (col == 0 && in_hdr) {
				if (c == '\r')
					in_hdr = 0;
				else if (!known_header((char *)b.data + i))
					abort();
			}
			col = c == '\n' ? 0 : col + 1;
			/* Only an address or id too long to fold is longer. */
			if (col > MAIL_LINE_MAX + 1 && !in_hdr)
				abort();
		}
	}
	wbuf_free(&b);
	free(buf);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size < 1)
		return 0;
	switch (data[0] % 4) {
	case 0:
		fuzz_reply((const char *)data + 1, size - 1);
		break;
	case 1:
		fuzz_url((const char *)data + 1, size - 1);
		break;
	case 2:
		fuzz_stuff(data + 1, size - 1);
		break;
	case 3:
		fuzz_mail(data + 1, size - 1);
		break;
	}
	return 0;
}
