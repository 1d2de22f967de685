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
 * Content negotiation (core/web/negotiate.h): Accept q-values, the local
 * User-Agent and UAProf tables, Range and If-None-Match. Pure functions.
 */

#include <ctype.h>
#include <stdint.h>
#include <string.h>
#include <strings.h>

#include "mime.h"
#include "negotiate.h"

static const char *negotiate_types[NEGOTIATE_T_MAX] = {
	[NEGOTIATE_T_WML] = "text/vnd.wap.wml",
	[NEGOTIATE_T_VNDXHTML] = "application/vnd.wap.xhtml+xml",
	[NEGOTIATE_T_XHTML] = "application/xhtml+xml",
	[NEGOTIATE_T_HTML] = "text/html",
};

static const char *negotiate_ctypes[NEGOTIATE_T_MAX] = {
	[NEGOTIATE_T_WML] = "text/vnd.wap.wml; charset=utf-8",
	[NEGOTIATE_T_VNDXHTML] = "application/vnd.wap.xhtml+xml; charset=utf-8",
	[NEGOTIATE_T_XHTML] = "application/xhtml+xml; charset=utf-8",
	[NEGOTIATE_T_HTML] = "text/html; charset=utf-8",
};

/*
 * Ties between types named with the same q: only WAP browsers name
 * application/vnd.wap.xhtml+xml or WML, and desktop browsers name
 * application/xhtml+xml beside text/html, so this order serves each
 * the markup made for it.
 */
static const int negotiate_rank[NEGOTIATE_T_MAX] = {
	[NEGOTIATE_T_VNDXHTML] = 3,
	[NEGOTIATE_T_WML] = 2,
	[NEGOTIATE_T_HTML] = 1,
	[NEGOTIATE_T_XHTML] = 0,
};

/*
 * Devices of the WAP era and what they render best, matched in order
 * (the first hit wins, so specific entries come before generic ones).
 * Operators with other devices extend this table.
 */
static const struct negotiate_hint negotiate_ua_table[] = {
	{ "UP.Browser/6", NEGOTIATE_XHTMLMP },	/* Openwave 6: XHTML-MP */
	{ "UP.Browser/7", NEGOTIATE_XHTMLMP },
	{ "UP.Browser/", NEGOTIATE_WML },	/* Openwave 3 to 5: WML */
	{ "Opera Mini", NEGOTIATE_HTML },
	{ "Opera Mobi", NEGOTIATE_HTML },
	{ "SymbianOS", NEGOTIATE_XHTMLMP },
	{ "Series60", NEGOTIATE_XHTMLMP },
	{ "Series40", NEGOTIATE_XHTMLMP },
	{ "NetFront", NEGOTIATE_XHTMLMP },
	{ "Obigo", NEGOTIATE_XHTMLMP },
	{ "Teleca", NEGOTIATE_XHTMLMP },
	{ "Profile/MIDP-2", NEGOTIATE_XHTMLMP },
	{ "Nokia7110", NEGOTIATE_WML },
	{ "Nokia6210", NEGOTIATE_WML },
	{ "Nokia6250", NEGOTIATE_WML },
	{ "Nokia3330", NEGOTIATE_WML },
	{ "Nokia6310", NEGOTIATE_WML },
	{ "Nokia8310", NEGOTIATE_WML },
	{ "Nokia-WAP-Toolkit", NEGOTIATE_WML },
	{ "Ericsson", NEGOTIATE_WML },
	{ "SIE-", NEGOTIATE_WML },
	{ "MOT-", NEGOTIATE_WML },
	{ "WinWAP", NEGOTIATE_WML },
	{ "fakewap", NEGOTIATE_WML },		/* Kannel's test phone */
	{ "Mozilla/", NEGOTIATE_HTML },
	{ NULL, NEGOTIATE_NONE }
};

/* Profiles (x-wap-profile URLs) of well-known devices. */
static const struct negotiate_hint negotiate_uaprof_table[] = {
	{ "nokia.com/uaprof/N6310", NEGOTIATE_WML },
	{ "nokia.com/uaprof/N7650", NEGOTIATE_WML },
	{ "nokia.com/uaprof/N", NEGOTIATE_XHTMLMP },
	{ "sonyericsson.com/UAprof/T68", NEGOTIATE_WML },
	{ "sonyericsson.com/UAprof/", NEGOTIATE_XHTMLMP },
	{ "openwave.com/uaprof/", NEGOTIATE_XHTMLMP },
	{ "uaprof.motorola.com/", NEGOTIATE_XHTMLMP },
	{ NULL, NEGOTIATE_NONE }
};

/* A qvalue: "0" ["." 0*3DIGIT] or "1" ["." 0*3("0")]; -1 if malformed. */
static int
negotiate_qvalue(const char *p, const char *end)
{
	int	q, scale = 100, n = 0;

	if (p >= end || (*p != '0' && *p != '1'))
		return -1;
	q = (*p++ - '0') * 1000;
	if (p < end && *p == '.') {
		for (p++; p < end && isdigit((unsigned char)*p) && n < 3;
		    p++, n++) {
			q += (*p - '0') * scale;
			scale /= 10;
		}
	}
	if (p != end || q > 1000)
		return -1;
	return q;
}

/* Skip a parameter value: a token or a quoted string. */
static const char *
negotiate_skip_value(const char *p, const char *end)
{
	if (p < end && *p == '"') {
		for (p++; p < end && *p != '"'; p++)
			if (*p == '\\' && p + 1 < end)
				p++;
		return p < end ? p + 1 : p;
	}
	while (p < end && mime_tchar((unsigned char)*p))
		p++;
	return p;
}

/* The q-values that types (ntypes of them) get from their ranges. */
struct negotiate_acc {
	const char *const	*types;
	int			 ntypes;
	int			*q;
	enum negotiate_spec	*spec;
	int			 present;
};

static void
negotiate_apply(struct negotiate_acc *a, const char *type, size_t tlen,
    const char *sub, size_t slen, int q)
{
	enum negotiate_spec	 spec;
	const char		*name, *slash;
	int			 t;

	for (t = 0; t < a->ntypes; t++) {
		name = a->types[t];
		if ((slash = strchr(name, '/')) == NULL)
			continue;
		if (tlen == 1 && *type == '*') {
			if (slen != 1 || *sub != '*')
				continue;	/* "*" / "x": not a range */
			spec = NEGOTIATE_SPEC_ANY;
		} else if (tlen != (size_t)(slash - name) ||
		    strncasecmp(type, name, tlen) != 0)
			continue;
		else if (slen == 1 && *sub == '*')
			spec = NEGOTIATE_SPEC_TYPE;
		else if (slen == strlen(slash + 1) &&
		    strncasecmp(sub, slash + 1, slen) == 0)
			spec = NEGOTIATE_SPEC_EXACT;
		else
			continue;
		/* The most specific range decides (RFC 7231 5.3.2). */
		if (spec > a->spec[t] || (spec == a->spec[t] && q > a->q[t])) {
			a->spec[t] = spec;
			a->q[t] = q;
		}
	}
}

static void
negotiate_parse(const void *buf, size_t len, struct negotiate_acc *out)
{
	const char	*p = buf, *end = p + len, *type, *sub, *name, *val;
	size_t		 tlen, slen, nlen;
	int		 q, n = 0, bad;

	while (p < end && n < NEGOTIATE_RANGES_MAX) {
		p = mime_ows(p, end);
		if (p < end && *p == ',') {
			p++;
			continue;
		}
		n++;
		bad = 0;
		q = 1000;
		type = p;
		while (p < end && mime_tchar((unsigned char)*p))
			p++;
		tlen = (size_t)(p - type);
		if (p < end && *p == '/')
			p++;
		else
			bad = 1;
		sub = p;
		while (p < end && mime_tchar((unsigned char)*p))
			p++;
		slen = (size_t)(p - sub);
		if (tlen == 0 || slen == 0)
			bad = 1;
		/* Parameters; q ends the media range (accept-ext follow). */
		for (;;) {
			p = mime_ows(p, end);
			if (p >= end || *p != ';')
				break;
			p = mime_ows(p + 1, end);
			name = p;
			while (p < end && mime_tchar((unsigned char)*p))
				p++;
			nlen = (size_t)(p - name);
			if (p >= end || *p != '=' || nlen == 0) {
				bad = 1;
				break;
			}
			val = ++p;
			p = negotiate_skip_value(p, end);
			if (nlen == 1 && (*name == 'q' || *name == 'Q') &&
			    (q = negotiate_qvalue(val, p)) == -1)
				bad = 1;
		}
		p = mime_ows(p, end);
		if (p < end && *p != ',') {
			bad = 1;
			/* Resynchronise at the next comma outside quotes. */
			while (p < end && *p != ',') {
				if (*p == '"')
					p = negotiate_skip_value(p, end);
				else
					p++;
			}
		}
		if (!bad) {
			out->present = 1;
			negotiate_apply(out, type, tlen, sub, slen, q);
		}
	}
}

int
negotiate_accept(const void *buf, size_t len, struct negotiate_accept *out)
{
	struct negotiate_acc	a;

	memset(out, 0, sizeof(*out));
	if (len > NEGOTIATE_HEADER_MAX)
		return -1;
	memset(&a, 0, sizeof(a));
	a.types = negotiate_types;
	a.ntypes = NEGOTIATE_T_MAX;
	a.q = out->q;
	a.spec = out->spec;
	negotiate_parse(buf, len, &a);
	out->present = a.present;
	return 0;
}

int
negotiate_accept_type(const void *buf, size_t len, const char *type,
    enum negotiate_spec *spec)
{
	struct negotiate_acc	 a;
	const char		*types[1];
	int			 q = 0;

	*spec = NEGOTIATE_SPEC_NONE;
	if (buf == NULL || len > NEGOTIATE_HEADER_MAX || type == NULL ||
	    strchr(type, '/') == NULL)
		return 0;
	types[0] = type;
	memset(&a, 0, sizeof(a));
	a.types = types;
	a.ntypes = 1;
	a.q = &q;
	a.spec = spec;
	negotiate_parse(buf, len, &a);
	return q;
}

static int
negotiate_contains(const char *hay, size_t hlen, const char *needle)
{
	size_t	nlen = strlen(needle), i;

	if (nlen == 0 || nlen > hlen)
		return 0;
	for (i = 0; i + nlen <= hlen; i++)
		if (strncasecmp(hay + i, needle, nlen) == 0)
			return 1;
	return 0;
}

static enum negotiate_markup
negotiate_match(const char *s, size_t len, const struct negotiate_hint *t)
{
	for (; t->pattern != NULL; t++)
		if (negotiate_contains(s, len, t->pattern))
			return t->markup;
	return NEGOTIATE_NONE;
}

enum negotiate_markup
negotiate_user_agent(const char *ua, const struct negotiate_hint *table)
{
	size_t	len;

	if (ua == NULL || (len = strlen(ua)) > NEGOTIATE_HEADER_MAX)
		return NEGOTIATE_NONE;
	return negotiate_match(ua, len, table ? table : negotiate_ua_table);
}

enum negotiate_markup
negotiate_uaprof(const char *profile, const struct negotiate_hint *table)
{
	const char	*p, *end, *url;

	if (profile == NULL || strlen(profile) > NEGOTIATE_HEADER_MAX)
		return NEGOTIATE_NONE;
	end = profile + strlen(profile);
	p = mime_ows(profile, end);
	/* profile = 1#( "\"" URL "\"" | URL | profile-diff-name ) */
	if (p < end && *p == '"') {
		url = ++p;
		while (p < end && *p != '"')
			p++;
	} else {
		url = p;
		while (p < end && *p != ',' && *p != ' ' && *p != '\t')
			p++;
	}
	return negotiate_match(url, (size_t)(p - url),
	    table ? table : negotiate_uaprof_table);
}

enum negotiate_markup
negotiate_markup_parse(const char *name)
{
	if (strcasecmp(name, "html") == 0)
		return NEGOTIATE_HTML;
	if (strcasecmp(name, "xhtml") == 0)
		return NEGOTIATE_XHTMLMP;
	if (strcasecmp(name, "wml") == 0)
		return NEGOTIATE_WML;
	return NEGOTIATE_NONE;
}

const char *
negotiate_markup_name(enum negotiate_markup m)
{
	switch (m) {
	case NEGOTIATE_WML:
		return "wml";
	case NEGOTIATE_XHTMLMP:
		return "xhtml";
	case NEGOTIATE_HTML:
	default:
		return "html";
	}
}

/* The type a markup is sent as, given what Accept says of each. */
static enum negotiate_type
negotiate_type_of(enum negotiate_markup m, const struct negotiate_accept *a)
{
	switch (m) {
	case NEGOTIATE_WML:
		return NEGOTIATE_T_WML;
	case NEGOTIATE_XHTMLMP:
		/* The WAP type unless only the W3C one is acceptable. */
		if (a->present && a->q[NEGOTIATE_T_VNDXHTML] == 0 &&
		    a->q[NEGOTIATE_T_XHTML] > 0)
			return NEGOTIATE_T_XHTML;
		return NEGOTIATE_T_VNDXHTML;
	case NEGOTIATE_HTML:
	default:
		return NEGOTIATE_T_HTML;
	}
}

static enum negotiate_markup
negotiate_markup_of(enum negotiate_type t)
{
	switch (t) {
	case NEGOTIATE_T_WML:
		return NEGOTIATE_WML;
	case NEGOTIATE_T_VNDXHTML:
	case NEGOTIATE_T_XHTML:
		return NEGOTIATE_XHTMLMP;
	case NEGOTIATE_T_HTML:
	default:
		return NEGOTIATE_HTML;
	}
}

/* May markup m be sent to a client that sent Accept a? */
static int
negotiate_acceptable(enum negotiate_markup m, const struct negotiate_accept *a)
{
	if (!a->present)
		return 1;
	if (m == NEGOTIATE_XHTMLMP)
		return a->q[NEGOTIATE_T_VNDXHTML] > 0 ||
		    a->q[NEGOTIATE_T_XHTML] > 0;
	return a->q[negotiate_type_of(m, a)] > 0;
}

static void
negotiate_set(struct negotiate_result *res, enum negotiate_markup m,
    const struct negotiate_accept *a, const char *why)
{
	res->markup = m;
	res->type = negotiate_type_of(m, a);
	res->ctype = negotiate_ctypes[res->type];
	res->why = why;
}

void
negotiate_markup(const char *accept, const char *user_agent,
    const char *uaprof, enum negotiate_markup dflt,
    struct negotiate_result *res)
{
	struct negotiate_accept	 a;
	enum negotiate_markup	 hint;
	int			 t, best = -1;

	if (dflt == NEGOTIATE_NONE)
		dflt = NEGOTIATE_HTML;
	memset(&a, 0, sizeof(a));
	if (accept != NULL && negotiate_accept(accept, strlen(accept),
	    &a) == -1)
		memset(&a, 0, sizeof(a));
	for (t = 0; t < NEGOTIATE_T_MAX; t++) {
		if (a.q[t] == 0)
			continue;
		if (best == -1 || a.q[t] > a.q[best] ||
		    (a.q[t] == a.q[best] && (a.spec[t] > a.spec[best] ||
		    (a.spec[t] == a.spec[best] &&
		    negotiate_rank[t] > negotiate_rank[best]))))
			best = t;
	}
	if (best != -1 && a.spec[best] == NEGOTIATE_SPEC_EXACT) {
		negotiate_set(res,
		    negotiate_markup_of((enum negotiate_type)best), &a,
		    "accept");
		if (best == NEGOTIATE_T_XHTML)
			res->type = NEGOTIATE_T_XHTML;
		res->ctype = negotiate_ctypes[res->type];
		return;
	}
	if ((hint = negotiate_uaprof(uaprof, NULL)) != NEGOTIATE_NONE &&
	    negotiate_acceptable(hint, &a)) {
		negotiate_set(res, hint, &a, "uaprof");
		return;
	}
	if ((hint = negotiate_user_agent(user_agent, NULL)) != NEGOTIATE_NONE &&
	    negotiate_acceptable(hint, &a)) {
		negotiate_set(res, hint, &a, "user-agent");
		return;
	}
	if (negotiate_acceptable(dflt, &a) || best == -1) {
		negotiate_set(res, dflt, &a, "default");
		return;
	}
	negotiate_set(res, negotiate_markup_of((enum negotiate_type)best), &a,
	    "accept");
}

static int
negotiate_uint(const char **pp, const char *end, uint64_t *v)
{
	const char	*p = *pp;
	uint64_t	 n = 0;

	if (p >= end || !isdigit((unsigned char)*p))
		return -1;
	for (; p < end && isdigit((unsigned char)*p); p++) {
		if (n > (UINT64_MAX - 9) / 10)
			return -1;
		n = n * 10 + (uint64_t)(*p - '0');
	}
	*v = n;
	*pp = p;
	return 0;
}

enum negotiate_range_rv
negotiate_range(const void *buf, size_t len, uint64_t size, uint64_t *first,
    uint64_t *last)
{
	const char	*p = buf, *end = p + len;
	uint64_t	 a, b;

	if (len > NEGOTIATE_HEADER_MAX)
		return NEGOTIATE_RANGE_NONE;
	p = mime_ows(p, end);
	if ((size_t)(end - p) < 6 || strncasecmp(p, "bytes=", 6) != 0)
		return NEGOTIATE_RANGE_NONE;
	p = mime_ows(p + 6, end);
	if (p < end && *p == '-') {
		/* suffix-byte-range-spec: the last b bytes. */
		p++;
		if (negotiate_uint(&p, end, &b) == -1 ||
		    mime_ows(p, end) != end)
			return NEGOTIATE_RANGE_NONE;
		if (b == 0 || size == 0)
			return NEGOTIATE_RANGE_UNSATISFIABLE;
		*first = b >= size ? 0 : size - b;
		*last = size - 1;
		return NEGOTIATE_RANGE_OK;
	}
	if (negotiate_uint(&p, end, &a) == -1 || p >= end || *p++ != '-')
		return NEGOTIATE_RANGE_NONE;
	if (p < end && isdigit((unsigned char)*p)) {
		if (negotiate_uint(&p, end, &b) == -1 || b < a)
			return NEGOTIATE_RANGE_NONE;
	} else
		b = UINT64_MAX;
	if (mime_ows(p, end) != end)
		return NEGOTIATE_RANGE_NONE;	/* several ranges: all */
	if (a >= size)
		return NEGOTIATE_RANGE_UNSATISFIABLE;
	*first = a;
	*last = b >= size ? size - 1 : b;
	return NEGOTIATE_RANGE_OK;
}

int
negotiate_etag_match(const void *buf, size_t len, const char *etag)
{
	const char	*p = buf, *end = p + len, *tag;
	size_t		 elen = strlen(etag);

	if (len > NEGOTIATE_HEADER_MAX)
		return 0;
	p = mime_ows(p, end);
	if (p < end && *p == '*')
		return mime_ows(p + 1, end) == end;
	while (p < end) {
		p = mime_ows(p, end);
		if (p < end && *p == ',') {
			p++;
			continue;
		}
		if ((size_t)(end - p) >= 2 && p[0] == 'W' && p[1] == '/')
			p += 2;
		if (p >= end || *p != '"')
			return 0;
		tag = ++p;
		while (p < end && *p != '"')
			p++;
		if (p >= end)
			return 0;
		if ((size_t)(p - tag) == elen && memcmp(tag, etag, elen) == 0)
			return 1;
		p++;
	}
	return 0;
}
