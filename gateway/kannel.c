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
 * Kannel's sms-service requests and replies, sendsms requests and
 * dlr-url callbacks, parsed and built from bytes.
 */

#include <ctype.h>
#include <errno.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "err.h"
#include "gsm.h"
#include "kannel.h"
#include "url.h"


/* The value of hex digit c (either case), or -1. */
static int
kannel_hex(int c)
{
	static const char	 digits[] = "0123456789abcdef";
	const char		*d;

	if (c == '\0' ||
	    (d = strchr(digits, tolower((unsigned char)c))) == NULL)
		return -1;
	return (int)(d - digits);
}

/*
 * Form-decode n octets (RFC 3986 %XX, + for a space) into out; returns
 * the octets, -1 on a bad escape or when outsz is too small.
 */
static long
kannel_unescape(const char *s, size_t n, uint8_t *out, size_t outsz)
{
	size_t	i, k = 0;
	int	hi, lo;

	for (i = 0; i < n; i++) {
		if (k == outsz)
			return -1;
		if (s[i] == '+')
			out[k++] = ' ';
		else if (s[i] == '%') {
			if (n - i < 3 || (hi = kannel_hex(s[i + 1])) < 0 ||
			    (lo = kannel_hex(s[i + 2])) < 0)
				return -1;
			out[k++] = (uint8_t)(hi << 4 | lo);
			i += 2;
		} else
			out[k++] = (uint8_t)s[i];
	}
	return (long)k;
}

/* A decoded value as a C string: no NULs or control octets. */
static int
kannel_str(const char *s, size_t n, char *out, size_t outsz)
{
	long	k, i;

	if (outsz == 0 || (k = kannel_unescape(s, n, (uint8_t *)out,
	    outsz - 1)) < 0)
		return -1;
	for (i = 0; i < k; i++)
		if ((unsigned char)out[i] < 0x20 || out[i] == 0x7F)
			return -1;
	out[k] = '\0';
	return 0;
}

/* Hex octets (X-Kannel-UDH, or udh= when Kannel writes it so). */
static long
kannel_unhex(const char *s, uint8_t *out, size_t outsz)
{
	size_t	n = strlen(s), i;
	int	hi, lo;

	if (n % 2 || n / 2 > outsz)
		return -1;
	for (i = 0; i < n; i += 2) {
		if ((hi = kannel_hex(s[i])) < 0 || (lo = kannel_hex(s[i + 1])) <
		    0)
			return -1;
		out[i / 2] = (uint8_t)(hi << 4 | lo);
	}
	return (long)(n / 2);
}

/* The text in mo->data as UTF-8, by coding and charset. */
static int
kannel_mo_text(struct kannel_mo *mo, char *err, size_t errlen)
{
	const char	*cs = mo->charset;
	long		 n;
	size_t		 i, k;

	mo->text[0] = '\0';
	mo->text_len = 0;
	if (mo->coding == KANNEL_CODING_8BIT) {
		mo->binary = 1;
		return 0;
	}
	if (mo->coding == KANNEL_CODING_UCS2 || strcasecmp(cs, "UTF-16BE") ==
	    0 || strcasecmp(cs, "UCS-2") == 0 || strcasecmp(cs, "UTF-16") == 0)
		n = gsm_ucs2_decode(mo->data, mo->data_len, mo->text,
		    sizeof(mo->text));
	else if (strcasecmp(cs, "ISO-8859-1") == 0 ||
	    strcasecmp(cs, "latin1") == 0)
		n = gsm_latin1_decode(mo->data, mo->data_len, mo->text,
		    sizeof(mo->text));
	else if (*cs == '\0' || strcasecmp(cs, "UTF-8") == 0) {
		if (!gsm_utf8_valid((const char *)mo->data, mo->data_len))
			return err_set(err, errlen, "the text is not UTF-8");
		if (mo->data_len >= sizeof(mo->text))
			return err_set(err, errlen, "text over %d octets",
			    KANNEL_TEXT_MAX - 1);
		memcpy(mo->text, mo->data, mo->data_len);
		mo->text[mo->data_len] = '\0';
		n = (long)mo->data_len;
	} else {
		return err_set(err, errlen, "unknown charset \"%s\"", cs);
	}
	if (n < 0)
		return err_set(err, errlen, "text over %d octets",
		    KANNEL_TEXT_MAX - 1);
	/* U+0000 (UCS-2 padding, say) would cut the C string: drop it. */
	for (i = k = 0; i < (size_t)n; i++)
		if (mo->text[i] != '\0')
			mo->text[k++] = mo->text[i];
	mo->text[k] = '\0';
	mo->text_len = k;
	return 0;
}

static int
kannel_coding(const char *v, int *coding)
{
	if (*v == '\0') {
		*coding = KANNEL_CODING_7BIT;
		return 0;
	}
	if (v[1] != '\0' || v[0] < '0' || v[0] > '2')
		return -1;
	*coding = v[0] - '0';
	return 0;
}

/*
 * The get-url's plain string fields, as the sms-service's escapes write
 * them (Kannel's userguide, "get-url"); id is %I, a UUID that stays the
 * same when smsbox tries again.
 */
static const struct kannel_mo_field {
	const char	*key;
	size_t		 off, size;
} kannel_mo_fields[] = {
#define KANNEL_MO_FIELD(k) { #k, offsetof(struct kannel_mo, k), \
	sizeof(((struct kannel_mo *)0)->k) }
	KANNEL_MO_FIELD(from),
	KANNEL_MO_FIELD(to),
	KANNEL_MO_FIELD(smsc),
	KANNEL_MO_FIELD(charset),
	KANNEL_MO_FIELD(id),
#undef KANNEL_MO_FIELD
	{ NULL, 0, 0 }
};

int
kannel_mo_query(struct kannel_mo *mo, const char *query, size_t len,
    char *err, size_t errlen)
{
	const char	*p = query, *end = query + len, *amp, *eq;
	char		 key[32], v[512];
	const struct kannel_mo_field	*f;
	long		 n;

	memset(mo, 0, sizeof(*mo));
	for (; p < end; p = amp + 1) {
		if ((amp = memchr(p, '&', (size_t)(end - p))) == NULL)
			amp = end;
		if (amp == p)
			continue;
		if ((eq = memchr(p, '=', (size_t)(amp - p))) == NULL)
			eq = amp;
		if (kannel_str(p, (size_t)(eq - p), key, sizeof(key)) == -1)
			continue;	/* not one of ours */
		if (eq < amp)
			eq++;
		if (strcmp(key, "text") == 0) {
			n = kannel_unescape(eq, (size_t)(amp - eq), mo->data,
			    sizeof(mo->data));
			if (n < 0) {
				err_set(err, errlen, "bad or too long text");
				return -1;
			}
			mo->data_len = (size_t)n;
			continue;
		}
		if (strcmp(key, "udh") == 0) {
			n = kannel_unescape(eq, (size_t)(amp - eq), mo->udh,
			    sizeof(mo->udh));
			if (n < 0)
				return err_set(err, errlen, "bad udh");
			mo->udh_len = (size_t)n;
			continue;
		}
		if (kannel_str(eq, (size_t)(amp - eq), v, sizeof(v)) == -1)
			return err_set(err, errlen, "bad value of %s", key);
		/* A raw + (not %2B) became a space: no number has one. */
		if ((strcmp(key, "from") == 0 || strcmp(key, "to") == 0) &&
		    v[0] == ' ')
			v[0] = '+';
		if (strcmp(key, "coding") == 0 &&
		    kannel_coding(v, &mo->coding) == -1)
			return err_set(err, errlen, "coding must be 0, 1 or 2");
		for (f = kannel_mo_fields; f->key != NULL; f++)
			if (strcmp(key, f->key) == 0)
				break;
		if (f->key == NULL)
			continue;
		if (strlen(v) >= f->size)
			return err_set(err, errlen, "%s too long", key);
		strcpy((char *)mo + f->off, v);
	}
	if (mo->from[0] == '\0')
		return err_set(err, errlen, "no from");
	return kannel_mo_text(mo, err, errlen);
}

int
kannel_mo_post(struct kannel_mo *mo, kannel_header_fn hdr, void *arg,
    const void *body, size_t len, char *err, size_t errlen)
{
	const char	*v, *cs;
	size_t		 n;
	long		 k;

	memset(mo, 0, sizeof(*mo));
	if ((v = hdr(arg, "X-Kannel-From")) == NULL || *v == '\0' ||
	    strlen(v) >= sizeof(mo->from))
		return err_set(err, errlen, "no X-Kannel-From (send-sender = "
		    "true in the sms-service)");
	strcpy(mo->from, v);
	if ((v = hdr(arg, "X-Kannel-To")) != NULL &&
	    strlen(v) < sizeof(mo->to))
		strcpy(mo->to, v);
	if ((v = hdr(arg, "X-Kannel-SMSC")) != NULL &&
	    strlen(v) < sizeof(mo->smsc))
		strcpy(mo->smsc, v);
	if ((v = hdr(arg, "X-Kannel-Coding")) != NULL &&
	    kannel_coding(v, &mo->coding) == -1) {
		err_set(err, errlen, "X-Kannel-Coding must be 0, 1 or 2");
		return -1;
	}
	if ((v = hdr(arg, "X-Kannel-UDH")) != NULL) {
		if ((k = kannel_unhex(v, mo->udh, sizeof(mo->udh))) < 0)
			return err_set(err, errlen, "bad X-Kannel-UDH");
		mo->udh_len = (size_t)k;
	}
	/* "text/plain; charset=UTF-16BE" */
	if ((v = hdr(arg, "Content-Type")) != NULL &&
	    (cs = strcasestr(v, "charset=")) != NULL) {
		cs += 8;
		if (*cs == '"')
			cs++;
		n = strcspn(cs, "\"; ");
		if (n >= sizeof(mo->charset))
			return err_set(err, errlen, "charset too long");
		memcpy(mo->charset, cs, n);
		mo->charset[n] = '\0';
	}
	if (len > sizeof(mo->data)) {
		err_set(err, errlen, "body over %d octets", KANNEL_DATA_MAX);
		return -1;
	}
	memcpy(mo->data, body, len);
	mo->data_len = len;
	return kannel_mo_text(mo, err, errlen);
}

int
kannel_reply(const char *text, size_t len, struct kannel_reply *r,
    char *err, size_t errlen)
{
	if (!gsm_utf8_valid(text, len))
		return err_set(err, errlen, "the reply is not UTF-8");
	r->content_type = "text/plain; charset=UTF-8";
	r->coding = gsm_choose(text, len) == GSM_CODING_7BIT ? NULL : "2";
	return 0;
}

int
kannel_url_parse(struct kannel_conf *c, const char *url, char *err,
    size_t errlen)
{
	const char	*colon;
	char		 why[128];
	struct url	 u;

	memset(c, 0, sizeof(*c));
	c->dlr_mask = KANNEL_DLR_DELIVERED | KANNEL_DLR_FAILED |
	    KANNEL_DLR_SMSC_ACK | KANNEL_DLR_SMSC_NACK;
	if (strncasecmp(url, "http://", 7) != 0)
		return err_set(err, errlen, "not an http:// URL");
	if (url_parse(url, &u, why, sizeof(why)) == -1)
		return err_set(err, errlen, "%s", u.bad == URL_BAD_USERINFO ?
		    "bad user or password" : why);
	/* Kannel's sendsms-user (user.txt "username", "password"). */
	if (!u.has_userinfo || (colon = strchr(u.userinfo, ':')) == NULL)
		return err_set(err, errlen, "no USER:PASS@ before the host");
	if (colon == u.userinfo || kannel_str(u.userinfo,
	    (size_t)(colon - u.userinfo), c->user, sizeof(c->user)) == -1 ||
	    kannel_str(colon + 1, strlen(colon + 1), c->pass,
	    sizeof(c->pass)) == -1)
		return err_set(err, errlen, "bad user or password");
	if (u.host[0] == '\0' || snprintf(c->host, sizeof(c->host), "%s",
	    u.host) >= (int)sizeof(c->host))
		return err_set(err, errlen, "no host");
	if (u.port != -1 && (u.port < 1 || u.port > 65535))
		return err_set(err, errlen, "bad port \"%d\"", u.port);
	c->port = u.port != -1 ? u.port : 80;
	if (u.path[0] != '/' || u.has_query || snprintf(c->path,
	    sizeof(c->path), "%s", u.path) >= (int)sizeof(c->path))
		return err_set(err, errlen, "the URL needs a path such as "
		    "/cgi-bin/sendsms, and no query");
	return 0;
}

/* A writer that %-encodes all but RFC 3986's unreserved characters. */
struct kannel_out {
	char	*buf;
	size_t	 size;
	size_t	 len;
	int	 full;
};

static void
kannel_raw(struct kannel_out *o, const char *s)
{
	size_t	n = strlen(s);

	if (o->full || o->size - o->len <= n) {
		o->full = 1;
		return;
	}
	memcpy(o->buf + o->len, s, n + 1);
	o->len += n;
}

static void
kannel_enc(struct kannel_out *o, const void *p, size_t n)
{
	static const char	 hex[] = "0123456789ABCDEF";
	const uint8_t		*b = p;
	char			 e[4];
	size_t			 i;

	for (i = 0; i < n && !o->full; i++) {
		/* strchr() finds the NUL too: test it first. */
		if (isalnum(b[i]) || (b[i] != '\0' &&
		    strchr("-_.~", b[i]) != NULL)) {
			e[0] = (char)b[i];
			e[1] = '\0';
		} else {
			e[0] = '%';
			e[1] = hex[b[i] >> 4];
			e[2] = hex[b[i] & 15];
			e[3] = '\0';
		}
		kannel_raw(o, e);
	}
}

static void
kannel_param(struct kannel_out *o, const char *key, const void *v, size_t n)
{
	kannel_raw(o, o->len == 0 || o->buf[o->len - 1] == '?' ? "" : "&");
	kannel_raw(o, key);
	kannel_raw(o, "=");
	kannel_enc(o, v, n);
}

int
kannel_sendsms_path(const struct kannel_conf *c, const struct kannel_mt *mt,
    char *out, size_t outsz, char *err, size_t errlen)
{
	struct kannel_out	 o = { out, outsz, 0, 0 };
	char			 dlr[1024], mask[16];
	int			 coding;

	if (outsz > 0)
		out[0] = '\0';
	if (mt->to == NULL || *mt->to == '\0')
		return err_set(err, errlen, "no recipient");
	if (mt->data == NULL && !gsm_utf8_valid(mt->text, mt->text_len))
		return err_set(err, errlen, "the text is not UTF-8");
	kannel_raw(&o, c->path);
	kannel_raw(&o, "?");
	kannel_param(&o, "user", c->user, strlen(c->user));
	kannel_param(&o, "pass", c->pass, strlen(c->pass));
	if (mt->from)
		kannel_param(&o, "from", mt->from, strlen(mt->from));
	kannel_param(&o, "to", mt->to, strlen(mt->to));
	if (mt->data != NULL) {
		coding = KANNEL_CODING_8BIT;
		kannel_param(&o, "text", mt->data, mt->data_len);
	} else {
		coding = gsm_choose(mt->text, mt->text_len) ==
		    GSM_CODING_7BIT ? KANNEL_CODING_7BIT : KANNEL_CODING_UCS2;
		kannel_param(&o, "text", mt->text, mt->text_len);
		kannel_param(&o, "charset", "UTF-8", 5);
	}
	snprintf(mask, sizeof(mask), "%d", coding);
	kannel_param(&o, "coding", mask, strlen(mask));
	if (mt->udh_len > 0)
		kannel_param(&o, "udh", mt->udh, mt->udh_len);
	if (c->smsc[0])
		kannel_param(&o, "smsc", c->smsc, strlen(c->smsc));
	if (mt->want_receipt && c->dlr_url[0] && mt->id) {
		/* Kannel fills in the %-escapes when it calls us back. */
		if (snprintf(dlr, sizeof(dlr), "%s%sid=", c->dlr_url,
		    strchr(c->dlr_url, '?') ? "&" : "?") >= (int)sizeof(dlr))
			return err_set(err, errlen, "dlr-url too long");
		{
			struct kannel_out d = { dlr, sizeof(dlr),
			    strlen(dlr), 0 };

			kannel_enc(&d, mt->id, strlen(mt->id));
			kannel_raw(&d, "&type=%d&answer=%A&ts=%T&to=%p"
			    "&from=%P&smsc=%i");
			if (d.full)
				return err_set(err, errlen, "dlr-url too long");
		}
		snprintf(mask, sizeof(mask), "%d", c->dlr_mask);
		kannel_param(&o, "dlr-mask", mask, strlen(mask));
		kannel_param(&o, "dlr-url", dlr, strlen(dlr));
	}
	if (o.full)
		return err_set(err, errlen, "sendsms request over %zu octets",
		    outsz);
	return (int)o.len;
}

int
kannel_dlr_parse(struct kannel_dlr *d, const char *query, size_t len,
    char *err, size_t errlen)
{
	const char	*p = query, *end = query + len, *amp, *eq;
	char		 key[32], v[512], *e;
	long		 n;
	int		 have_type = 0;

	memset(d, 0, sizeof(*d));
	for (; p < end; p = amp + 1) {
		if ((amp = memchr(p, '&', (size_t)(end - p))) == NULL)
			amp = end;
		if ((eq = memchr(p, '=', (size_t)(amp - p))) == NULL)
			continue;
		if (kannel_str(p, (size_t)(eq - p), key, sizeof(key)) == -1 ||
		    kannel_str(eq + 1, (size_t)(amp - eq - 1), v,
		    sizeof(v)) == -1)
			continue;
		if (strcmp(key, "id") == 0 && strlen(v) < sizeof(d->id))
			strcpy(d->id, v);
		else if (strcmp(key, "type") == 0) {
			errno = 0;
			n = strtol(v, &e, 10);
			if (errno || *e || v[0] == '\0' || n < 1 || n > 31) {
				err_set(err, errlen, "bad type \"%s\"", v);
				return -1;
			}
			d->type = (int)n;
			have_type = 1;
		} else if (strcmp(key, "answer") == 0)
			snprintf(d->answer, sizeof(d->answer), "%.*s",
			    (int)sizeof(d->answer) - 1, v);
		else if (strcmp(key, "to") == 0 && strlen(v) < sizeof(d->to))
			strcpy(d->to, v);
		else if (strcmp(key, "from") == 0 &&
		    strlen(v) < sizeof(d->from))
			strcpy(d->from, v);
		else if (strcmp(key, "smsc") == 0)
			snprintf(d->smsc, sizeof(d->smsc), "%.*s",
			    (int)sizeof(d->smsc) - 1, v);
		else if (strcmp(key, "ts") == 0)
			d->ts = strtol(v, NULL, 10);
	}
	if (d->id[0] == '\0' || !have_type)
		return err_set(err, errlen, "no id or no type");
	d->final = (d->type & (KANNEL_DLR_DELIVERED | KANNEL_DLR_FAILED |
	    KANNEL_DLR_SMSC_NACK)) != 0;
	return 0;
}

int
kannel_secret(const char *query, size_t len, char *out, size_t outsz)
{
	const char	*p = query, *end = query + len, *amp, *eq;
	char		 key[32];
	int		 n = 0;

	if (outsz == 0)
		return -1;
	out[0] = '\0';
	for (; p < end; p = amp + 1) {
		if ((amp = memchr(p, '&', (size_t)(end - p))) == NULL)
			amp = end;
		if ((eq = memchr(p, '=', (size_t)(amp - p))) == NULL)
			eq = amp;
		if (kannel_str(p, (size_t)(eq - p), key, sizeof(key)) == -1 ||
		    strcmp(key, "secret") != 0)
			continue;
		/* Two of them: which one would smsbox have meant? */
		if (++n > 1 || eq == amp || kannel_str(eq + 1,
		    (size_t)(amp - eq - 1), out, outsz) == -1) {
			out[0] = '\0';
			return -1;
		}
	}
	return n == 1 ? 0 : -1;
}

const char *
kannel_dlr_name(int type)
{
	if (type & KANNEL_DLR_DELIVERED)
		return "delivered";
	if (type & KANNEL_DLR_FAILED)
		return "failed";
	if (type & KANNEL_DLR_SMSC_NACK)
		return "smsc-nack";
	if (type & KANNEL_DLR_BUFFERED)
		return "buffered";
	if (type & KANNEL_DLR_SMSC_ACK)
		return "smsc-ack";
	return "unknown";
}
