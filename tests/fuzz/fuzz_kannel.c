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
 * Fuzz target: what Kannel (or anyone reaching /kannel/mo and
 * /kannel/dlr) can send. The first octet picks the parser: a get-url
 * query, a dlr-url query, a -K URL, or a post-url request written as
 * "Name: value" lines, a blank line and the body. A parsed MO's text
 * must be valid UTF-8 that kannel_reply() and sendsms take.
 */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "gsm.h"
#include "kannel.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

static struct kannel_mo	mo;
static char		hbuf[4096], *hn[16], *hv[16];
static int		nh;

static const char *
hdr(void *arg, const char *name)
{
	int	i;

	for (i = 0; i < nh; i++)
		if (strcasecmp(hn[i], name) == 0)
			return hv[i];
	return NULL;
}

static void
check_mo(void)
{
	struct kannel_reply	r;
	struct kannel_conf	c;
	struct kannel_mt	mt;
	static char		out[KANNEL_URL_MAX * 8];
	char			err[128];

	fuzz_valid = 1;
	if (strlen(mo.text) != mo.text_len ||
	    !gsm_utf8_valid(mo.text, mo.text_len) ||
	    kannel_reply(mo.text, mo.text_len, &r, err, sizeof(err)) != 0)
		abort();
	memset(&c, 0, sizeof(c));
	strcpy(c.path, "/cgi-bin/sendsms");
	strcpy(c.dlr_url, "http://127.0.0.1/kannel/dlr");
	memset(&mt, 0, sizeof(mt));
	mt.from = mo.to;
	mt.to = mo.from;
	mt.text = mo.text;
	mt.text_len = mo.text_len;
	mt.id = mo.smsc;
	mt.want_receipt = 1;
	if (kannel_sendsms_path(&c, &mt, out, sizeof(out), err,
	    sizeof(err)) < 0)
		abort();
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct kannel_dlr	d;
	struct kannel_conf	c;
	char			err[256], url[1024], *p, *nl, *body;
	size_t			n;

	if (size < 1)
		return 0;
	switch (data[0] % 4) {
	case 0:
		if (kannel_mo_query(&mo, (const char *)data + 1, size - 1, err,
		    sizeof(err)) == 0)
			check_mo();
		break;
	case 1:
		kannel_dlr_parse(&d, (const char *)data + 1, size - 1, err,
		    sizeof(err));
		break;
	case 2:
		n = size - 1 < sizeof(url) - 1 ? size - 1 : sizeof(url) - 1;
		memcpy(url, data + 1, n);
		url[n] = '\0';
		kannel_url_parse(&c, url, err, sizeof(err));
		break;
	case 3:
		n = size - 1 < sizeof(hbuf) - 1 ? size - 1 : sizeof(hbuf) - 1;
		memcpy(hbuf, data + 1, n);
		hbuf[n] = '\0';
		nh = 0;
		body = hbuf + n;
		for (p = hbuf; *p && nh < 16; p = nl + 1) {
			if ((nl = strchr(p, '\n')) == NULL)
				break;
			*nl = '\0';
			if (*p == '\0') {
				body = nl + 1;
				break;
			}
			if ((hv[nh] = strchr(p, ':')) == NULL)
				continue;
			*hv[nh]++ = '\0';
			while (*hv[nh] == ' ')
				hv[nh]++;
			hn[nh++] = p;
		}
		if (kannel_mo_post(&mo, hdr, NULL, body, (size_t)(hbuf + n -
		    body), err, sizeof(err)) == 0)
			check_mo();
		break;
	}
	return 0;
}
