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
 * The line protocol parser (livemail-protocol(7)): framing, verbs and
 * their arguments, points lines and dot-stuffing, all without I/O.
 */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "err.h"
#include "linep.h"
#include "valid.h"
#include "voice_menu.h"

#define LINEP_SPACE(c)	((c) == ' ' || (c) == '\t')

#define LINEP_CHECK(name) static int name(struct linep_req *,	\
	    const struct linep_limits *, char *, size_t)

LINEP_CHECK(linep_check_login);
LINEP_CHECK(linep_check_send);
LINEP_CHECK(linep_check_message);
LINEP_CHECK(linep_check_wait);
LINEP_CHECK(linep_check_url);
LINEP_CHECK(linep_check_mask);
LINEP_CHECK(linep_check_create);

const struct linep_verb_info linep_verbs[LINEP_VERB_MAX] = {
#define LINEP_VERB(v, st, nmin, nmax, rest, check, run, usage, sec) \
	{ #v, LINEP_VERB_##v, st, nmin, nmax, rest, check, usage, sec },
#include "linep_verbs.def"
#undef LINEP_VERB
};

static const char *linep_media_names[LINEP_MEDIA_MAX] = {
	"gif", "3gp", "mp4", "fap", "wav", "page", "3d"
};

static const char *linep_state_names[LINEP_STATE_MAX] = {
	"anon", "user", "body", "points", "busy", "wait", "closing"
};


void
linep_limits_default(struct linep_limits *lim)
{
	lim->max_photo = LINEP_PHOTO_MAX;
	lim->max_text = LINEP_TEXT_MAX;
}

int
linep_frame(const void *buf, size_t len, size_t *linelen, size_t *used)
{
	const char	*p = buf, *lf;
	size_t		 scan, n;

	/* A line may hold LINEP_LINE_MAX bytes, then CR and LF. */
	scan = len < LINEP_LINE_MAX + 2 ? len : LINEP_LINE_MAX + 2;
	if ((lf = memchr(p, '\n', scan)) == NULL)
		return len >= LINEP_LINE_MAX + 2 ? -1 : 0;
	n = (size_t)(lf - p);
	*used = n + 1;
	if (n > 0 && p[n - 1] == '\r')
		n--;
	if (n > LINEP_LINE_MAX)
		return -1;
	*linelen = n;
	return 1;
}

/*
 * The photo size of a MASK or CREATE header, so that the bytes can be
 * read even when the request is refused (#6 2: "the announced bytes
 * are always read"). A number over the limit cannot be read: close.
 */
static int
linep_body(struct linep_req *req, const char *tok, int points,
    const struct linep_limits *lim, char *err, size_t errlen)
{
	size_t	n = strlen(tok), i, v = 0;

	if (n == 0 || strspn(tok, "0123456789") != n)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "nbytes is a number of bytes");
	for (i = 0; i < n; i++) {
		if (v > lim->max_photo)
			break;
		v = v * 10 + (size_t)(tok[i] - '0');
	}
	if (v > lim->max_photo) {
		req->close = 1;
		return err_code(LINEP_ERR_TOOLONG, err, errlen,
		    "photo larger than %zu bytes", lim->max_photo);
	}
	req->nbytes = v;
	req->points = points;
	if (v == 0)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "empty photo");
	return LINEP_OK;
}

static int
linep_check_login(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	const char	*why;

	(void)lim;
	if (!valid_msisdn(req->argv[0], &why) ||
	    !valid_pin(req->argv[1], &why))
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "%s", why);
	return LINEP_OK;
}

/*
 * The NAME of a voice=NAME word (SEND, CREATE): one of the compose
 * pages' voices (core/talk/voice_menu.h). 0 (req->voice set), or 2 an
 * unknown voice (req->voice the name, cut to a printable 32 bytes for
 * the reply).
 */
static int
linep_voice_name(struct linep_req *req, char *v)
{
	size_t	n;

	req->voice = v;
	if (voice_menu_find(v) != NULL)
		return 0;
	for (n = 0; v[n] != '\0'; n++)
		if (n == 32 || v[n] < 0x21 || v[n] > 0x7e || v[n] == '"' ||
		    v[n] == '\\') {
			v[n] = '\0';
			break;
		}
	return 2;
}

/* The reply to an unknown voice, the same for every verb. */
static int
linep_voice_unknown(const struct linep_req *req, char *err, size_t errlen)
{
	return err_code(LINEP_ERR_SYNTAX, err, errlen, "unknown voice \"%s\" "
	    "(VOICES lists them)", req->voice);
}

/*
 * SEND's optional first word of the text, voice=NAME. 0 (req->voice
 * set, or NULL without the word), 1 no text after it, 2 an unknown
 * voice (linep_voice_name()).
 */
static int
linep_send_voice(struct linep_req *req)
{
	char	*t = req->argv[2], *v;
	size_t	 n;

	req->voice = NULL;
	if (strncmp(t, "voice=", 6) != 0)
		return 0;
	v = t + 6;
	for (n = 0; v[n] != '\0' && !LINEP_SPACE(v[n]); n++)
		;
	t = v + n;
	while (*t != '\0' && LINEP_SPACE(*t))
		t++;
	v[n] = '\0';
	if (linep_voice_name(req, v) != 0)
		return 2;
	if (*t == '\0')
		return 1;
	req->argv[2] = t;
	return 0;
}

static int
linep_check_send(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	const char	*why, *r = req->argv[1];
	long		 cps;
	size_t		 n;

	if (!valid_id(req->argv[0], &why))
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "character-id: %s", why);
	if (strcmp(r, "-") == 0)
		req->rcpt = LINEP_RCPT_LINK;
	else if (r[0] == '+') {
		if (!valid_msisdn(r, &why))
			return err_code(LINEP_ERR_SYNTAX, err, errlen,
			    "recipient: %s", why);
		req->rcpt = LINEP_RCPT_MSISDN;
	} else if (strchr(r, '@') != NULL) {
		if (!valid_email(r, &why))
			return err_code(LINEP_ERR_SYNTAX, err, errlen,
			    "recipient: %s", why);
		req->rcpt = LINEP_RCPT_EMAIL;
	} else
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "recipient is "
		    "an MSISDN (+ and digits), an e-mail address or -");
	if ((n = linep_send_voice(req)) == 1)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "voice=NAME needs a text after it");
	if (n == 2)
		return linep_voice_unknown(req, err, errlen);
	/* Trailing blanks are the phone's keyboard, not the message. */
	n = strlen(req->argv[2]);
	while (n > 0 && LINEP_SPACE(req->argv[2][n - 1]))
		req->argv[2][--n] = '\0';
	req->text = req->argv[2];
	req->textlen = n;
	/* The one check of a message's text (core/base/valid.h). */
	if ((cps = valid_message_text(req->text, n, lim->max_text,
	    &why)) == VALID_TEXT_LONG)
		return err_code(LINEP_ERR_TOOLONG, err, errlen,
		    "text longer than %d characters", lim->max_text);
	if (cps < 0)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "%s", why);
	return LINEP_OK;
}

static int
linep_check_message(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	const char	*why;

	(void)lim;
	if (!valid_id(req->argv[0], &why))
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "message-id: %s", why);
	return LINEP_OK;
}

static int
linep_check_wait(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	const char	*s;
	size_t		 n, i;
	int		 rv;

	if ((rv = linep_check_message(req, lim, err, errlen)) != LINEP_OK)
		return rv;
	req->seconds = LINEP_WAIT_DEFAULT;
	if (req->argc < 2)
		return LINEP_OK;
	s = req->argv[1];
	n = strlen(s);
	if (strspn(s, "0123456789") != n)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "seconds is a whole number");
	/* More than the maximum is capped, however many digits. */
	req->seconds = 0;
	for (i = 0; i < n && req->seconds <= LINEP_WAIT_MAX; i++)
		req->seconds = req->seconds * 10 + (s[i] - '0');
	if (req->seconds > LINEP_WAIT_MAX)
		req->seconds = LINEP_WAIT_MAX;
	return LINEP_OK;
}

static int
linep_check_url(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	int	rv, i;

	if ((rv = linep_check_message(req, lim, err, errlen)) != LINEP_OK)
		return rv;
	for (i = 0; i < LINEP_MEDIA_MAX; i++)
		if (strcasecmp(req->argv[1], linep_media_names[i]) == 0) {
			req->media = (enum linep_media)i;
			return LINEP_OK;
		}
	return err_code(LINEP_ERR_SYNTAX, err, errlen,
	    "kind is one of gif 3gp mp4 fap wav page");
}

static int
linep_check_mask(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	return linep_body(req, req->argv[0], 0, lim, err, errlen);
}

static int
linep_check_create(struct linep_req *req, const struct linep_limits *lim,
    char *err, size_t errlen)
{
	const char	*why;
	int		 rv;

	/* The byte count is the last word, with or without voice=. */
	if ((rv = linep_body(req, req->argv[req->argc - 1], 1, lim, err,
	    errlen)) != LINEP_OK)
		return rv;
	if (!valid_name(req->argv[0], &why))
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "name: %s",
		    why);
	req->voice = NULL;
	if (req->argc < 3)
		return LINEP_OK;
	if (strncmp(req->argv[1], "voice=", 6) != 0)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "usage: CREATE "
		    "%s", linep_verbs[LINEP_VERB_CREATE].usage);
	if (linep_voice_name(req, req->argv[1] + 6) != 0)
		return linep_voice_unknown(req, err, errlen);
	return LINEP_OK;
}

int
linep_parse(const void *buf, size_t len, const struct linep_limits *lim,
    struct linep_req *req, char *err, size_t errlen)
{
	const struct linep_verb_info	*vi = NULL;
	struct linep_limits		 def;
	const unsigned char		*u = buf;
	char				*p, *verb, *last = NULL;
	size_t				 i, n;
	int				 extra = 0, rv;

	memset(req, 0, sizeof(*req) - sizeof(req->line));
	req->line[0] = '\0';
	req->verb = LINEP_VERB_MAX;
	if (lim == NULL) {
		linep_limits_default(&def);
		lim = &def;
	}
	if (len > LINEP_LINE_MAX)
		return err_code(LINEP_ERR_TOOLONG, err, errlen,
		    "line too long");
	for (i = 0; i < len; i++)
		if ((u[i] < 0x20 && u[i] != '\t') || u[i] == 0x7f)
			return err_code(LINEP_ERR_SYNTAX, err, errlen,
			    "%s", VALID_TEXT_CONTROL);
	if (valid_utf8(buf, len) < 0)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "line is not UTF-8");
	memcpy(req->line, buf, len);
	req->line[len] = '\0';

	for (p = req->line; LINEP_SPACE(*p); p++)
		;
	if (*p == '\0')
		return LINEP_IGNORE;
	for (verb = p; *p != '\0' && !LINEP_SPACE(*p); p++)
		;
	n = (size_t)(p - verb);
	for (i = 0; i < LINEP_VERB_MAX; i++)
		if (strlen(linep_verbs[i].name) == n &&
		    strncasecmp(linep_verbs[i].name, verb, n) == 0) {
			vi = &linep_verbs[i];
			break;
		}
	if (vi == NULL)
		return err_code(LINEP_ERR_SYNTAX, err, errlen,
		    "unknown verb");
	req->verb = vi->verb;
	if (*p != '\0')
		*p++ = '\0';

	for (;;) {
		while (LINEP_SPACE(*p))
			p++;
		if (*p == '\0')
			break;
		if (vi->rest && req->argc == vi->nmax - 1) {
			req->argv[req->argc++] = p;
			break;
		}
		last = p;
		if (req->argc < vi->nmax)
			req->argv[req->argc++] = p;
		else
			extra++;
		while (*p != '\0' && !LINEP_SPACE(*p))
			p++;
		if (*p != '\0')
			*p++ = '\0';
	}
	if (extra > 0 || req->argc < vi->nmin) {
		/* A header's byte count is its last word: still read them. */
		if ((req->verb == LINEP_VERB_MASK ||
		    req->verb == LINEP_VERB_CREATE) && last != NULL &&
		    (rv = linep_body(req, last, req->verb ==
		    LINEP_VERB_CREATE, lim, err, errlen)) == LINEP_ERR_TOOLONG)
			return rv;
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "usage: %s%s%s",
		    vi->name, vi->usage[0] ? " " : "", vi->usage);
	}
	if (vi->check != NULL)
		return vi->check(req, lim, err, errlen);
	return LINEP_OK;
}

int
linep_allowed(const struct linep_req *req, enum linep_state state,
    char *err, size_t errlen)
{
	if (req->verb >= LINEP_VERB_MAX || state >= LINEP_STATE_MAX)
		return err_code(LINEP_ERR_SYNTAX, err, errlen, "unknown verb");
	if (linep_verbs[req->verb].states & LINEP_IN(state))
		return LINEP_OK;
	if (state == LINEP_STATE_ANON)
		return err_code(LINEP_ERR_LOGIN, err, errlen, "log in first");
	return err_code(LINEP_ERR_SYNTAX, err, errlen, "not now");
}

int
linep_counts(int code)
{
	switch (code) {
	case LINEP_ERR_SYNTAX:
	case LINEP_ERR_LOGIN:
	case LINEP_ERR_NOTYOURS:
	case LINEP_ERR_NOTFOUND:
	case LINEP_ERR_TOOLONG:
		return 1;
	}
	return 0;
}

size_t
linep_stuff(const char *line, size_t len, char *out, size_t outlen)
{
	size_t	need = len + 2 + (len > 0 && line[0] == '.'), i = 0;

	if (outlen == 0)
		return need;
	/* RFC 5321 4.5.2 style: a data line may not look like the end. */
	if (len > 0 && line[0] == '.' && i + 1 < outlen)
		out[i++] = '.';
	if (len > outlen - 1 - i)
		len = outlen - 1 - i;
	memcpy(out + i, line, len);
	i += len;
	if (i + 1 < outlen)
		out[i++] = '\r';
	if (i + 1 < outlen)
		out[i++] = '\n';
	out[i] = '\0';
	return need;
}

/* A plain decimal: [-]digits[.digits], at most 12 digits each side. */
static int
linep_decimal(const char *s, size_t len, double *v)
{
	size_t	i = 0, nint = 0, nfrac = 0;
	double	x = 0, scale = 1;
	int	neg = 0;

	if (i < len && s[i] == '-') {
		neg = 1;
		i++;
	}
	for (; i < len && s[i] >= '0' && s[i] <= '9'; i++, nint++)
		x = x * 10 + (s[i] - '0');
	if (i < len && s[i] == '.') {
		for (i++; i < len && s[i] >= '0' && s[i] <= '9'; i++, nfrac++) {
			scale /= 10;
			x += (s[i] - '0') * scale;
		}
		if (nfrac == 0)
			return -1;
	}
	if (i != len || nint == 0 || nint > 12 || nfrac > 12)
		return -1;
	*v = neg ? -x : x;
	return 0;
}

/*
 * The fields MASK adds after the points (issue 17): CREATE takes the
 * MASK reply back whole, so they are skipped there. 0 if tok is one.
 */
static int
linep_points_field(const char *tok, size_t n)
{
	double	v;

	if ((n == 10 && memcmp(tok, "face=found", 10) == 0) ||
	    (n == 9 && memcmp(tok, "face=none", 9) == 0))
		return 0;
	if (n > 11 && n < 24 && memcmp(tok, "confidence=", 11) == 0 &&
	    linep_decimal(tok + 11, n - 11, &v) == 0 && v >= 0 && v <= 1)
		return 0;
	return -1;
}

int
linep_points_parse(const char *buf, size_t len, struct mask *m, char *err,
    size_t errlen)
{
	unsigned char	 seen[MASK_NPOINTS];
	const char	*p = buf, *end = buf + len, *tok, *colon, *comma;
	size_t		 n, off;
	int		 i, missing = 0;

	memset(seen, 0, sizeof(seen));
	memset(m, 0, sizeof(*m));
	for (;;) {
		while (p < end && LINEP_SPACE(*p))
			p++;
		if (p == end)
			break;
		for (tok = p; p < end && !LINEP_SPACE(*p); p++)
			;
		n = (size_t)(p - tok);
		colon = memchr(tok, ':', n);
		if (colon == NULL && linep_points_field(tok, n) == 0)
			continue;
		if (colon == NULL || (i = mask_lookup(tok,
		    (size_t)(colon - tok))) < 0) {
			if (colon != NULL)
				n = (size_t)(colon - tok);
			snprintf(err, errlen, "unknown point %.*s",
			    (int)(n > 16 ? 16 : n), tok);
			return -1;
		}
		if (seen[i]) {
			snprintf(err, errlen, "repeated point %s",
			    mask_points[i].fdp);
			return -1;
		}
		seen[i] = 1;
		colon++;
		comma = memchr(colon, ',', (size_t)(p - colon));
		if (comma == NULL || linep_decimal(colon,
		    (size_t)(comma - colon), &m->x[i]) == -1 ||
		    linep_decimal(comma + 1, (size_t)(p - comma - 1),
		    &m->y[i]) == -1) {
			snprintf(err, errlen, "point %s: coordinates are x,y "
			    "in decimal", mask_points[i].fdp);
			return -1;
		}
	}
	off = (size_t)snprintf(err, errlen, "missing points:");
	for (i = 0; i < MASK_NPOINTS; i++) {
		if (seen[i])
			continue;
		missing++;
		if (off < errlen)
			off += (size_t)snprintf(err + off, errlen - off, " %s",
			    mask_points[i].fdp);
	}
	if (missing)
		return -1;
	if (errlen > 0)
		err[0] = '\0';
	return 0;
}

/* x rounded to 0.01, without trailing zeros: "12", "12.5", "-0.25". */
static int
linep_number(double x, char *buf, size_t len)
{
	long long	v;
	const char	*sign = "";

	if (!isfinite(x) || fabs(x) > 1e12)
		x = 0;
	v = llround(x * 100);
	if (v < 0) {
		sign = "-";
		v = -v;
	}
	if (v % 100 == 0)
		return snprintf(buf, len, "%s%lld", sign, v / 100);
	if (v % 10 == 0)
		return snprintf(buf, len, "%s%lld.%lld", sign, v / 100,
		    (v % 100) / 10);
	return snprintf(buf, len, "%s%lld.%02lld", sign, v / 100, v % 100);
}

int
linep_points_format(const struct mask *m, char *buf, size_t len)
{
	char	x[32], y[32];
	size_t	off = 0;
	int	i, n;

	if (len == 0)
		return -1;
	buf[0] = '\0';
	for (i = 0; i < MASK_NPOINTS; i++) {
		linep_number(m->x[i], x, sizeof(x));
		linep_number(m->y[i], y, sizeof(y));
		n = snprintf(buf + off, len - off, "%s%s:%s,%s",
		    i ? " " : "", mask_points[i].fdp, x, y);
		if (n < 0 || (size_t)n >= len - off)
			return -1;
		off += (size_t)n;
	}
	return (int)off;
}

int
linep_mask_format(const struct mask *m, int found, double confidence,
    char *buf, size_t len)
{
	char	c[32];
	int	n, k;

	if ((n = linep_points_format(m, buf, len)) == -1)
		return -1;
	if (!found || !(confidence > 0))
		confidence = 0;
	snprintf(c, sizeof(c), "%.2f", confidence > 1 ? 1 : confidence);
	k = snprintf(buf + n, len - (size_t)n, " face=%s confidence=%s",
	    found ? "found" : "none", c);
	if (k < 0 || (size_t)k >= len - (size_t)n)
		return -1;
	return n + k;
}

const char *
linep_media_ext(enum linep_media k)
{
	if (k >= LINEP_MEDIA_PAGE)
		return "";
	return linep_media_names[k];
}

const char *
linep_state_name(enum linep_state st)
{
	return st < LINEP_STATE_MAX ? linep_state_names[st] : "?";
}
