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
 * WSP encodings, the push PDU and the WBXML Service Indication, for WAP
 * Push SI and the MMS notification over SMS.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "err.h"
#include "gsm.h"
#include "utf8.h"
#include "wbuf.h"
#include "wsp.h"

/* WBXML global tokens, WAP-192 §7.1. */
#define WBXML_END		0x01
#define WBXML_STR_I		0x03
#define WBXML_OPAQUE		0xC3
#define WBXML_VERSION_12	0x02
#define WBXML_HAS_ATTRS		0x80
#define WBXML_HAS_CONTENT	0x40

/* WAP-167 §8.3: SI tag and attribute tokens; public id 0x05. */
#define SI_PUBLIC_ID		0x05
#define SI_TAG_SI		0x05
#define SI_TAG_INDICATION	0x06
#define SI_ATTR_CREATED		0x0A
#define SI_ATTR_HREF		0x0B
#define SI_ATTR_SI_EXPIRES	0x10
#define SI_ATTR_SI_ID		0x11

void
wsp_uintvar(struct wbuf *b, uint32_t v)
{
	wbuf_uintvar(b, v);
}

int
wsp_uintvar_decode(const uint8_t *p, size_t len, uint32_t *v, size_t *used)
{
	uint64_t	x = 0;
	size_t		i;

	for (i = 0; i < len && i < 5; i++) {
		x = x << 7 | (p[i] & 0x7F);
		if (!(p[i] & 0x80)) {
			if (x > UINT32_MAX)
				return -1;
			*v = (uint32_t)x;
			*used = i + 1;
			return 0;
		}
	}
	return -1;
}

void
wsp_value_length(struct wbuf *b, size_t n)
{
	if (n <= 30)
		wbuf_addc(b, (int)n);
	else {
		wbuf_addc(b, 31);
		wsp_uintvar(b, (uint32_t)n);
	}
}

void
wsp_short_int(struct wbuf *b, unsigned v)
{
	wbuf_addc(b, (int)(0x80 | (v & 0x7F)));
}

void
wsp_long_int(struct wbuf *b, uint64_t v)
{
	uint8_t	o[8];
	int	n = 0, i;

	do {
		o[n++] = (uint8_t)v;
		v >>= 8;
	} while (v != 0);
	wbuf_addc(b, n);
	for (i = n - 1; i >= 0; i--)
		wbuf_addc(b, o[i]);
}

void
wsp_integer(struct wbuf *b, uint64_t v)
{
	if (v < 128)
		wsp_short_int(b, (unsigned)v);
	else
		wsp_long_int(b, v);
}

void
wsp_text(struct wbuf *b, const char *s)
{
	if ((unsigned char)s[0] >= 0x80)
		wbuf_addc(b, 0x7F);
	wbuf_add(b, s, strlen(s) + 1);
}

void
wsp_quoted(struct wbuf *b, const char *s)
{
	wbuf_addc(b, '"');
	wbuf_add(b, s, strlen(s) + 1);
}

static void
wsp_wbxml_str(struct wbuf *b, const char *s)
{
	wbuf_addc(b, WBXML_STR_I);
	wbuf_add(b, s, strlen(s) + 1);
}

/*
 * WAP-167 §8.2.2: a date as opaque data, each two decimal digits of
 * YYYYMMDDhhmmss one octet, trailing zero octets left out.
 */
static void
wsp_si_date(struct wbuf *b, int attr, time_t t)
{
	struct tm	tm;
	uint8_t		o[7];
	int		v[7], n, i;

	gmtime_r(&t, &tm);
	v[0] = (tm.tm_year + 1900) / 100;
	v[1] = (tm.tm_year + 1900) % 100;
	v[2] = tm.tm_mon + 1;
	v[3] = tm.tm_mday;
	v[4] = tm.tm_hour;
	v[5] = tm.tm_min;
	v[6] = tm.tm_sec;
	for (i = 0; i < 7; i++)
		o[i] = (uint8_t)((v[i] / 10) << 4 | v[i] % 10);
	for (n = 7; n > 0 && o[n - 1] == 0; n--)
		;
	wbuf_addc(b, attr);
	wbuf_addc(b, WBXML_OPAQUE);
	wsp_uintvar(b, (uint32_t)n);
	wbuf_add(b, o, (size_t)n);
}

int
wsp_si_encode(const struct wsp_si *si, struct wbuf *out, char *err,
    size_t errlen)
{
	/* WAP-167 §8.3.2: href start tokens, longest prefix first. */
	static const struct {
		const char	*prefix;
		uint8_t		 token;
	} hrefs[] = {
		{ "https://www.", 0x0F }, { "http://www.", 0x0D },
		{ "https://", 0x0E }, { "http://", 0x0C }, { "", SI_ATTR_HREF }
	};
	/* §8.3.2 action tokens, in the order of enum wsp_si_action. */
	static const uint8_t	actions[] = { 0x07, 0x05, 0x06, 0x08, 0x09 };
	size_t			i;

	if (si->href == NULL || si->text == NULL ||
	    utf8_bad(si->href, strlen(si->href)) >= 0 ||
	    utf8_bad(si->text, strlen(si->text)) >= 0 ||
	    (si->si_id && utf8_bad(si->si_id, strlen(si->si_id)) >= 0)) {
		err_set(err, errlen, "an SI needs an href and a text, in "
		    "UTF-8");
		return -1;
	}
	if ((unsigned)si->action >= sizeof(actions))
		return err_set(err, errlen, "bad SI action");
	wbuf_addc(out, WBXML_VERSION_12);
	wsp_uintvar(out, SI_PUBLIC_ID);
	wsp_uintvar(out, WSP_CHARSET_UTF8);
	wsp_uintvar(out, 0);				/* string table */
	wbuf_addc(out, SI_TAG_SI | WBXML_HAS_CONTENT);
	wbuf_addc(out, SI_TAG_INDICATION | WBXML_HAS_ATTRS |
	    WBXML_HAS_CONTENT);
	for (i = 0; i < sizeof(hrefs) / sizeof(hrefs[0]); i++)
		if (strncmp(si->href, hrefs[i].prefix,
		    strlen(hrefs[i].prefix)) == 0)
			break;
	wbuf_addc(out, hrefs[i].token);
	if (si->href[strlen(hrefs[i].prefix)] != '\0')
		wsp_wbxml_str(out, si->href + strlen(hrefs[i].prefix));
	wbuf_addc(out, SI_ATTR_SI_ID);
	wsp_wbxml_str(out, si->si_id ? si->si_id : si->href);
	if (si->created)
		wsp_si_date(out, SI_ATTR_CREATED, si->created);
	if (si->expires)
		wsp_si_date(out, SI_ATTR_SI_EXPIRES, si->expires);
	wbuf_addc(out, actions[si->action]);
	wbuf_addc(out, WBXML_END);			/* attributes */
	if (si->text[0] != '\0')
		wsp_wbxml_str(out, si->text);
	wbuf_addc(out, WBXML_END);			/* indication */
	wbuf_addc(out, WBXML_END);			/* si */
	if (wbuf_failed(out))
		return err_set(err, errlen, "out of memory");
	return 0;
}

void
wsp_push_encode(struct wbuf *out, uint8_t tid, unsigned content_type,
    unsigned app, const uint8_t *body, size_t len)
{
	/* Headers: the content type, then X-Wap-Application-Id (0x2F). */
	uint8_t	hdr[3] = { (uint8_t)(0x80 | content_type), 0x80 | 0x2F,
	    (uint8_t)(0x80 | app) };

	wbuf_addc(out, tid);
	wbuf_addc(out, WSP_PDU_PUSH);
	wsp_uintvar(out, sizeof(hdr));
	wbuf_add(out, hdr, sizeof(hdr));
	wbuf_add(out, body, len);
}

int
wsp_push_sms(const uint8_t *pdu, size_t len, unsigned ref,
    struct gsm_part *parts, size_t maxparts, char *err, size_t errlen)
{
	/* TS 23.040 §9.2.3.24.4: 16-bit ports, destination first. */
	static const uint8_t	ports[] = {
		GSM_IEI_PORT16, 4, WSP_PORT_PUSH >> 8, WSP_PORT_PUSH & 0xFF,
		WSP_PORT_WAP >> 8, WSP_PORT_WAP & 0xFF
	};

	return gsm_split(GSM_CODING_8BIT, pdu, len, ports, sizeof(ports),
	    ref, parts, maxparts, err, errlen);
}
