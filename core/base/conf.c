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
 * The livemail.conf(5) parser: line by line, "key value", "section {"
 * and "}", with one table of every key, its type and its bounds.
 */

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "allow.h"
#include "conf.h"
#include "err.h"
#include "file.h"
#include "log.h"

enum conf_type {
	CONF_T_STR,
	CONF_T_INT,
	CONF_T_SIZE,		/* bytes, with K or M */
	CONF_T_TIME,		/* seconds, with s, m or h */
	CONF_T_BOOL,
	CONF_T_LISTEN,
	CONF_T_URL,		/* scheme:// or empty */
	CONF_T_PATH,
	CONF_T_CHOICE		/* one of the words in choices */
};

struct conf_key {
	const char	*section;	/* NULL: top level */
	const char	*key;
	enum conf_type	 type;
	size_t		 off;
	size_t		 size;		/* strings: buffer size */
	long		 min, max;
	const char	*choices;	/* CONF_T_STR/URL: allowed, or NULL */
};

#define O(f)	offsetof(struct conf, f), sizeof(((struct conf *)0)->f)

static const struct conf_key conf_keys[] = {
	{ NULL, "data-dir", CONF_T_PATH, O(data_dir), 0, 0, NULL },
	{ NULL, "base-url", CONF_T_URL, O(base_url), 0, 0, "http https" },
	{ NULL, "user", CONF_T_STR, O(user), 0, 0, NULL },
	{ NULL, "server-name", CONF_T_STR, O(server_name), 0, 0, NULL },
	{ NULL, "database", CONF_T_STR, O(database), 0, 0, NULL },
	{ NULL, "database-pool", CONF_T_INT, O(database_pool), 1, 32, NULL },

	{ "wapd", "listen", CONF_T_LISTEN, O(wapd.listen), 0, 0, NULL },
	{ "wapd", "max-body", CONF_T_SIZE, O(wapd.max_body), 1024,
	    64L * 1024 * 1024, NULL },
	{ "wapd", "max-headers", CONF_T_SIZE, O(wapd.max_headers), 1024,
	    1024 * 1024, NULL },
	{ "wapd", "timeout", CONF_T_TIME, O(wapd.timeout), 1, 3600, NULL },
	{ "wapd", "max-connections", CONF_T_INT, O(wapd.max_connections),
	    1, 100000, NULL },
	{ "wapd", "media-cache", CONF_T_SIZE, O(wapd.media_cache), 0,
	    4096L * 1024 * 1024, NULL },
	{ "wapd", "page-cache", CONF_T_BOOL, O(wapd.page_cache), 0, 1,
	    NULL },
	{ "wapd", "default-markup", CONF_T_CHOICE, O(wapd.default_markup),
	    0, 0, "html xhtml wml" },
	{ "wapd", "msisdn-header", CONF_T_STR, O(wapd.msisdn_header), 0, 0,
	    NULL },
	{ "wapd", "msisdn-header-allow", CONF_T_STR,
	    O(wapd.msisdn_header_allow), 0, 0, NULL },
	{ "wapd", "secure-cookies", CONF_T_BOOL, O(wapd.secure_cookies), 0,
	    1, NULL },

	{ "gateway", "listen", CONF_T_LISTEN, O(gateway.line_listen), 0, 0,
	    NULL },
	{ "gateway", "http-listen", CONF_T_LISTEN, O(gateway.http_listen),
	    0, 0, NULL },
	{ "gateway", "max-sessions", CONF_T_INT, O(gateway.max_sessions), 1,
	    19000, NULL },
	{ "gateway", "idle-timeout", CONF_T_TIME, O(gateway.idle_timeout),
	    1, 86400, NULL },
	{ "gateway", "line-timeout", CONF_T_TIME, O(gateway.line_timeout),
	    1, 3600, NULL },
	{ "gateway", "smpp", CONF_T_URL, O(gateway.smpp), 0, 0, "smpp" },
	{ "gateway", "kannel", CONF_T_URL, O(gateway.kannel), 0, 0,
	    "http https" },
	{ "gateway", "smtp", CONF_T_URL, O(gateway.smtp), 0, 0, "smtp" },
	{ "gateway", "mail-from", CONF_T_STR, O(gateway.mail_from), 0, 0,
	    NULL },
	{ "gateway", "country-code", CONF_T_INT, 0, 0, 1, 999, NULL },
	{ "gateway", "default-device", CONF_T_CHOICE,
	    O(gateway.default_device), 0, 0, "link gif 3gp" },
	{ "gateway", "charging-log", CONF_T_PATH, O(gateway.charging_log),
	    0, 0, NULL },
	{ "gateway", "mmsc", CONF_T_URL, O(gateway.mmsc), 0, 0,
	    "http https" },
	{ "gateway", "mmsc-interface", CONF_T_CHOICE,
	    O(gateway.mmsc_interface), 0, 0, "push mm7 mm1" },
	{ "gateway", "mm7-vasp-id", CONF_T_STR, O(gateway.mm7_vasp_id), 0, 0,
	    NULL },
	{ "gateway", "mm7-vas-id", CONF_T_STR, O(gateway.mm7_vas_id), 0, 0,
	    NULL },
	{ "gateway", "short-code", CONF_T_STR, O(gateway.short_code), 0, 0,
	    NULL },
	{ "gateway", "retry-min", CONF_T_TIME, O(gateway.retry_min), 1,
	    86400, NULL },
	{ "gateway", "retry-max", CONF_T_TIME, O(gateway.retry_max), 1,
	    7 * 86400, NULL },
	{ "gateway", "delivery-attempts", CONF_T_INT,
	    O(gateway.delivery_attempts), 1, 1000, NULL },
	{ "gateway", "carrier-listen", CONF_T_LISTEN,
	    O(gateway.carrier_listen), 0, 0, NULL },
	{ "gateway", "carrier-allow", CONF_T_STR, O(gateway.carrier_allow),
	    0, 0, NULL },
	{ "gateway", "carrier-secret", CONF_T_STR,
	    O(gateway.carrier_secret), 0, 0, NULL },
	{ "gateway", "carrier-mm7-user", CONF_T_STR,
	    O(gateway.carrier_mm7_user), 0, 0, NULL },
	{ "gateway", "carrier-mm7-password", CONF_T_STR,
	    O(gateway.carrier_mm7_password), 0, 0, NULL },

	{ "render", "workers", CONF_T_INT, O(render.workers), 0, 64, NULL },
	{ "render", "max-attempts", CONF_T_INT, O(render.max_attempts), 1,
	    100, NULL },
	{ "render", "lease", CONF_T_TIME, O(render.lease), 5, 86400, NULL },
	{ "render", "default-voice", CONF_T_STR, O(render.default_voice), 0,
	    0, NULL },
	{ "render", "fps", CONF_T_INT, O(render.fps), 10, 15, NULL },

	{ "limits", "rate-limits", CONF_T_BOOL, O(limits.rate_limits), 0, 1,
	    NULL },
	{ "limits", "requests-per-minute", CONF_T_INT,
	    O(limits.requests_per_minute), 1, 1000000, NULL },
	{ "limits", "messages-per-hour", CONF_T_INT,
	    O(limits.messages_per_hour), 1, 1000000, NULL },
	{ "limits", "logins-per-minute", CONF_T_INT,
	    O(limits.logins_per_minute), 1, 1000000, NULL },
	{ "limits", "max-upload", CONF_T_SIZE, O(limits.max_upload), 1024,
	    10L * 1024 * 1024, NULL },
	{ "limits", "max-text", CONF_T_INT, O(limits.max_text), 1, 1000,
	    NULL },
	{ "limits", "sms-per-hour", CONF_T_INT, O(limits.sms_per_hour), 1,
	    1000000, NULL },
	{ "limits", "login-guesses", CONF_T_INT, O(limits.login_guesses), 1,
	    1000, NULL },
	{ "limits", "login-window", CONF_T_TIME, O(limits.login_window), 1,
	    86400, NULL },
	{ "limits", "account-guesses", CONF_T_INT,
	    O(limits.account_guesses), 1, 100000, NULL },
	{ "limits", "characters-per-hour", CONF_T_INT,
	    O(limits.characters_per_hour), 1, 1000000, NULL },
	{ "limits", "uploads-per-hour", CONF_T_INT,
	    O(limits.uploads_per_hour), 1, 1000000, NULL },
	{ "limits", "drafts-per-account", CONF_T_INT,
	    O(limits.drafts_per_account), 1, 16, NULL },
	{ "limits", "codes-per-day", CONF_T_INT, O(limits.codes_per_day), 1,
	    1000, NULL },
	{ "limits", "code-interval", CONF_T_TIME, O(limits.code_interval), 0,
	    86400, NULL },
};

static const char *conf_sections[] = { "wapd", "gateway", "render",
    "limits" };

void
conf_defaults(struct conf *c)
{
	memset(c, 0, sizeof(*c));
	snprintf(c->data_dir, sizeof(c->data_dir), "%s/lib/livemail",
	    LM_LOCALSTATEDIR);
	snprintf(c->base_url, sizeof(c->base_url), "http://127.0.0.1:8080");
	/* No user: run as whoever starts us (the embedded default). */
	snprintf(c->server_name, sizeof(c->server_name), "livemail");

	snprintf(c->wapd.listen.host, sizeof(c->wapd.listen.host),
	    "127.0.0.1");
	c->wapd.listen.port = 8080;
	c->wapd.max_body = 11L * 1024 * 1024;
	c->wapd.max_headers = 16 * 1024;
	c->wapd.timeout = 30;
	c->wapd.max_connections = 4096;
	c->wapd.page_cache = 1;
	c->wapd.media_cache = 64L * 1024 * 1024;
	snprintf(c->wapd.msisdn_header_allow,
	    sizeof(c->wapd.msisdn_header_allow), "127.0.0.1/8 ::1");
	snprintf(c->wapd.default_markup, sizeof(c->wapd.default_markup),
	    "html");

	snprintf(c->gateway.line_listen.host,
	    sizeof(c->gateway.line_listen.host), "127.0.0.1");
	c->gateway.line_listen.port = 7070;
	snprintf(c->gateway.http_listen.host,
	    sizeof(c->gateway.http_listen.host), "127.0.0.1");
	c->gateway.http_listen.port = 8081;
	c->gateway.max_sessions = 15000;
	c->gateway.idle_timeout = 300;
	c->gateway.line_timeout = 60;
	snprintf(c->gateway.mail_from, sizeof(c->gateway.mail_from),
	    "livemail@localhost");
	snprintf(c->gateway.country_code, sizeof(c->gateway.country_code),
	    "385");
	snprintf(c->gateway.default_device,
	    sizeof(c->gateway.default_device), "link");
	snprintf(c->gateway.mmsc_interface,
	    sizeof(c->gateway.mmsc_interface), "push");
	snprintf(c->gateway.mm7_vasp_id, sizeof(c->gateway.mm7_vasp_id),
	    "livemail");
	snprintf(c->gateway.mm7_vas_id, sizeof(c->gateway.mm7_vas_id),
	    "livemail");
	c->gateway.retry_min = 30;
	c->gateway.retry_max = 3600;
	c->gateway.delivery_attempts = 20;
	snprintf(c->gateway.carrier_listen.host,
	    sizeof(c->gateway.carrier_listen.host), "127.0.0.1");
	c->gateway.carrier_listen.port = 8082;
	snprintf(c->gateway.carrier_allow, sizeof(c->gateway.carrier_allow),
	    "127.0.0.1/8 ::1");

	c->render.workers = 0;
	c->database_pool = 2;
	c->render.max_attempts = 3;
	c->render.lease = 120;
	snprintf(c->render.default_voice, sizeof(c->render.default_voice),
	    "en");
	c->render.fps = 12;

	c->limits.rate_limits = 1;
	c->limits.requests_per_minute = 600;
	c->limits.messages_per_hour = 60;
	c->limits.logins_per_minute = 10;
	c->limits.max_upload = 10L * 1024 * 1024;
	c->limits.max_text = 1000;
	c->limits.sms_per_hour = 30;
	c->limits.login_guesses = 5;
	c->limits.login_window = 900;
	c->limits.account_guesses = 20;
	c->limits.characters_per_hour = 10;
	c->limits.uploads_per_hour = 20;
	c->limits.drafts_per_account = 2;
	c->limits.codes_per_day = 3;
	c->limits.code_interval = 600;
}

static int LM_PRINTF(5, 6)
conf_error(char *err, size_t errlen, const char *fname, int line,
    const char *fmt, ...)
{
	va_list	ap;

	err_set(err, errlen, "%s:%d: ", fname, line);
	va_start(ap, fmt);
	err_vcat(err, errlen, fmt, ap);
	va_end(ap);
	return -1;
}

int
conf_parse_listen(struct conf_listen *l, const char *s)
{
	const char	*colon;
	char		*end;
	size_t		 hlen;
	long		 port;

	if (*s == '[') {
		const char *close = strchr(s, ']');

		if (close == NULL || close[1] != ':')
			return -1;
		hlen = (size_t)(close - s - 1);
		s++;
		colon = close + 1;
	} else {
		colon = strrchr(s, ':');
		if (colon == NULL)
			return -1;
		hlen = (size_t)(colon - s);
		if (memchr(s, ':', hlen) != NULL)
			return -1;
	}
	if (hlen == 0 || hlen >= sizeof(l->host))
		return -1;
	errno = 0;
	port = strtol(colon + 1, &end, 10);
	if (colon[1] == '\0' || *end != '\0' || errno != 0 || port < 0 ||
	    port > 65535)
		return -1;
	memcpy(l->host, s, hlen);
	l->host[hlen] = '\0';
	for (size_t i = 0; i < hlen; i++) {
		unsigned char ch = (unsigned char)l->host[i];

		if (!isalnum(ch) && ch != '.' && ch != '-' && ch != ':' &&
		    ch != '_')
			return -1;
	}
	l->port = (int)port;
	return 0;
}

/* Number with an optional unit suffix; -1 on error. */
static int
conf_number(const char *s, enum conf_type t, long *out)
{
	char	*end;
	long	 v, mul = 1;

	if (!isdigit((unsigned char)*s))
		return -1;
	errno = 0;
	v = strtol(s, &end, 10);
	if (errno != 0)
		return -1;
	if (t == CONF_T_SIZE) {
		if (strcmp(end, "K") == 0 || strcmp(end, "k") == 0)
			mul = 1024;
		else if (strcmp(end, "M") == 0 || strcmp(end, "m") == 0)
			mul = 1024 * 1024;
		else if (*end != '\0')
			return -1;
	} else if (t == CONF_T_TIME) {
		if (strcmp(end, "s") == 0)
			mul = 1;
		else if (strcmp(end, "m") == 0)
			mul = 60;
		else if (strcmp(end, "h") == 0)
			mul = 3600;
		else if (*end != '\0')
			return -1;
	} else if (*end != '\0')
		return -1;
	if (v > LONG_MAX / mul)
		return -1;
	*out = v * mul;
	return 0;
}

static int
conf_word_in(const char *word, const char *list)
{
	size_t	n = strlen(word);

	while (*list != '\0') {
		size_t	m = strcspn(list, " ");

		if (m == n && strncmp(list, word, n) == 0)
			return 1;
		list += m;
		while (*list == ' ')
			list++;
	}
	return 0;
}

/*
 * The carrier listener's keys (livemail-gateway(8)): an allow list that
 * parses, a secret that sits in a URL as it is.
 */
static int
conf_check_carrier(const char *key, const char *v, char *why, size_t len)
{
	struct allow	a;

	if (strcmp(key, "carrier-allow") == 0 ||
	    strcmp(key, "msisdn-header-allow") == 0)
		return allow_parse(&a, v, why, len);
	/* The store (store_open()): an SQLite file or libpq's URI. */
	if (strcmp(key, "database") == 0 && *v != '\0' &&
	    strncmp(v, "sqlite:", 7) != 0 &&
	    strncmp(v, "postgresql://", 13) != 0 &&
	    strncmp(v, "postgres://", 11) != 0)
		return err_set(why, len, "neither \"sqlite:PATH\" nor "
		    "\"postgresql://...\"");
	if (strcmp(key, "database") == 0 && strncmp(v, "sqlite:", 7) == 0 &&
	    v[7] != '/' && v[7] != '.')
		return err_set(why, len, "sqlite: path must be absolute or "
		    "start with ./");
	if (strcmp(key, "carrier-secret") == 0 && v[strspn(v,
	    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
	    "0123456789-._~")] != '\0')
		return err_set(why, len, "only letters, digits and - . _ ~");
	return 0;
}

static int
conf_set(struct conf *c, const struct conf_key *k, const char *v,
    const char *fname, int line, char *err, size_t errlen)
{
	char	*dst = (char *)c + k->off;
	char	 why[256];
	long	 n;

	switch (k->type) {
	case CONF_T_STR:
	case CONF_T_PATH:
		if (strlen(v) >= k->size)
			return conf_error(err, errlen, fname, line,
			    "%s: value too long (at most %zu bytes)", k->key,
			    k->size - 1);
		if (k->type == CONF_T_PATH && *v != '\0' && *v != '/' &&
		    *v != '.')
			return conf_error(err, errlen, fname, line,
			    "%s: path must be absolute or start with ./",
			    k->key);
		for (const char *p = v; *p != '\0'; p++)
			if ((unsigned char)*p < 0x20)
				return conf_error(err, errlen, fname, line,
				    "%s: control character in value", k->key);
		if (conf_check_carrier(k->key, v, why, sizeof(why)) == -1)
			return conf_error(err, errlen, fname, line, "%s: %s",
			    k->key, why);
		memcpy(dst, v, strlen(v) + 1);
		return 0;
	case CONF_T_CHOICE:
		if (!conf_word_in(v, k->choices))
			return conf_error(err, errlen, fname, line,
			    "%s: \"%s\" is not one of: %s", k->key, v,
			    k->choices);
		snprintf(dst, k->size, "%s", v);
		return 0;
	case CONF_T_URL: {
		const char	*sep = strstr(v, "://");
		char		 scheme[16];

		if (*v == '\0') {
			*dst = '\0';
			return 0;
		}
		if (sep == NULL || sep == v || (size_t)(sep - v) >=
		    sizeof(scheme) || sep[3] == '\0')
			return conf_error(err, errlen, fname, line,
			    "%s: \"%s\" is not a URL", k->key, v);
		memcpy(scheme, v, (size_t)(sep - v));
		scheme[sep - v] = '\0';
		if (!conf_word_in(scheme, k->choices))
			return conf_error(err, errlen, fname, line,
			    "%s: scheme \"%s\" not allowed (want %s)", k->key,
			    scheme, k->choices);
		if (strlen(v) >= k->size)
			return conf_error(err, errlen, fname, line,
			    "%s: URL too long", k->key);
		for (const char *p = v; *p != '\0'; p++)
			if ((unsigned char)*p <= 0x20 || *p == 0x7f)
				return conf_error(err, errlen, fname, line,
				    "%s: space or control character in URL",
				    k->key);
		memcpy(dst, v, strlen(v) + 1);
		/* base-url is used as a prefix: keep no trailing slash. */
		if (strcmp(k->key, "base-url") == 0) {
			size_t	len = strlen(dst);

			while (len > 0 && dst[len - 1] == '/' &&
			    dst + len > strstr(dst, "://") + 3)
				dst[--len] = '\0';
		}
		return 0;
	}
	case CONF_T_BOOL:
		if (strcmp(v, "yes") == 0 || strcmp(v, "on") == 0 ||
		    strcmp(v, "true") == 0)
			*(int *)dst = 1;
		else if (strcmp(v, "no") == 0 || strcmp(v, "off") == 0 ||
		    strcmp(v, "false") == 0)
			*(int *)dst = 0;
		else
			return conf_error(err, errlen, fname, line,
			    "%s: \"%s\" is not yes or no", k->key, v);
		return 0;
	case CONF_T_LISTEN:
		if (conf_parse_listen((struct conf_listen *)dst, v) == -1)
			return conf_error(err, errlen, fname, line,
			    "%s: \"%s\" is not ADDRESS:PORT", k->key, v);
		return 0;
	case CONF_T_INT:
	case CONF_T_SIZE:
	case CONF_T_TIME:
		if (conf_number(v, k->type, &n) == -1)
			return conf_error(err, errlen, fname, line,
			    "%s: \"%s\" is not a %s", k->key, v,
			    k->type == CONF_T_SIZE ? "size" :
			    k->type == CONF_T_TIME ? "duration" : "number");
		if (n < k->min || n > k->max)
			return conf_error(err, errlen, fname, line,
			    "%s: %ld out of range %ld to %ld", k->key, n,
			    k->min, k->max);
		if (k->size == 0) {
			/* country-code is stored as text. */
			snprintf(c->gateway.country_code,
			    sizeof(c->gateway.country_code), "%ld", n);
		} else if (k->size == sizeof(long))
			*(long *)dst = n;
		else
			*(int *)dst = (int)n;
		return 0;
	}
	return conf_error(err, errlen, fname, line, "internal error");
}

/*
 * Split one line into at most 3 tokens; quoted strings may hold spaces
 * and the escapes \" and \\. Returns the token count or -1.
 */
static int
conf_tokens(char *line, char *tok[3], const char **why)
{
	char	*p = line, *o;
	int	 n = 0;

	for (;;) {
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || *p == '#')
			return n;
		if (n == 3) {
			*why = "too many words on the line";
			return -1;
		}
		if (*p == '"') {
			tok[n++] = o = ++p;
			for (;;) {
				if (*p == '\0') {
					*why = "unterminated quoted string";
					return -1;
				}
				if (*p == '"')
					break;
				if (*p == '\\' && (p[1] == '"' || p[1] == '\\'))
					p++;
				*o++ = *p++;
			}
			p++;
			*o = '\0';
			if (*p == '\0' || *p == '#')
				return n;
			if (*p != ' ' && *p != '\t') {
				*why = "text after closing quote";
				return -1;
			}
		} else {
			tok[n++] = p;
			while (*p != '\0' && *p != ' ' && *p != '\t' &&
			    *p != '#')
				p++;
			if (*p == '#') {
				*p = '\0';
				return n;
			}
			if (*p != '\0')
				*p++ = '\0';
		}
	}
}

int
conf_parse(struct conf *c, const char *buf, size_t len, const char *fname,
    char *err, size_t errlen)
{
	char		 line[CONF_MAX_LINE + 1];
	char		*tok[3];
	const char	*section = NULL, *why;
	unsigned char	 seen[sizeof(conf_keys) / sizeof(conf_keys[0])];
	size_t		 pos = 0, i;
	int		 lineno = 0, sect_line = 0, n;

	memset(seen, 0, sizeof(seen));
	if (len > CONF_MAX_FILE)
		return conf_error(err, errlen, fname, 0,
		    "file larger than %d bytes", CONF_MAX_FILE);
	while (pos < len) {
		const char	*nl = memchr(buf + pos, '\n', len - pos);
		size_t		 ll = nl ? (size_t)(nl - (buf + pos)) :
		    len - pos;

		lineno++;
		if (ll > CONF_MAX_LINE)
			return conf_error(err, errlen, fname, lineno,
			    "line longer than %d bytes", CONF_MAX_LINE);
		memcpy(line, buf + pos, ll);
		line[ll] = '\0';
		pos += ll + (nl ? 1 : 0);
		if (ll > 0 && line[ll - 1] == '\r')
			line[--ll] = '\0';
		if (memchr(line, '\0', ll) != NULL)
			return conf_error(err, errlen, fname, lineno,
			    "NUL byte in line");
		if ((n = conf_tokens(line, tok, &why)) == -1)
			return conf_error(err, errlen, fname, lineno, "%s",
			    why);
		if (n == 0)
			continue;
		if (n == 1 && strcmp(tok[0], "}") == 0) {
			if (section == NULL)
				return conf_error(err, errlen, fname, lineno,
				    "\"}\" without an open section");
			section = NULL;
			continue;
		}
		if (n == 2 && strcmp(tok[1], "{") == 0) {
			if (section != NULL)
				return conf_error(err, errlen, fname, lineno,
				    "section \"%s\" inside section \"%s\"",
				    tok[0], section);
			for (i = 0; i < sizeof(conf_sections) /
			    sizeof(conf_sections[0]); i++)
				if (strcmp(tok[0], conf_sections[i]) == 0)
					section = conf_sections[i];
			if (section == NULL)
				return conf_error(err, errlen, fname, lineno,
				    "unknown section \"%s\"", tok[0]);
			sect_line = lineno;
			continue;
		}
		if (n != 2)
			return conf_error(err, errlen, fname, lineno,
			    n == 1 ? "\"%s\" needs a value" :
			    "\"%s\" takes one value (quote it)", tok[0]);
		for (i = 0; i < sizeof(conf_keys) / sizeof(conf_keys[0]); i++) {
			const struct conf_key *k = &conf_keys[i];

			if (strcmp(k->key, tok[0]) != 0)
				continue;
			if ((k->section == NULL) != (section == NULL) ||
			    (section && strcmp(k->section, section) != 0))
				continue;
			break;
		}
		if (i == sizeof(conf_keys) / sizeof(conf_keys[0]))
			return conf_error(err, errlen, fname, lineno,
			    "unknown key \"%s\"%s%s", tok[0],
			    section ? " in section " : "",
			    section ? section : "");
		if (seen[i])
			return conf_error(err, errlen, fname, lineno,
			    "\"%s\" set twice", tok[0]);
		seen[i] = 1;
		if (conf_set(c, &conf_keys[i], tok[1], fname, lineno, err,
		    errlen) == -1)
			return -1;
	}
	if (section != NULL)
		return conf_error(err, errlen, fname, sect_line,
		    "section \"%s\" not closed", section);
	return 0;
}

int
conf_set_key(struct conf *c, const char *section, const char *key,
    const char *value, char *err, size_t errlen)
{
	size_t	i;

	for (i = 0; i < sizeof(conf_keys) / sizeof(conf_keys[0]); i++) {
		const struct conf_key *k = &conf_keys[i];

		if (strcmp(k->key, key) != 0 ||
		    (k->section == NULL) != (section == NULL) ||
		    (section && strcmp(k->section, section) != 0))
			continue;
		return conf_set(c, k, value, "command line", 0, err, errlen);
	}
	snprintf(err, errlen, "unknown key \"%s\"", key);
	return -1;
}

int
conf_load(struct conf *c, const char *path, char *err, size_t errlen)
{
	char	*buf;
	size_t	 len;
	int	 rv;

	if (file_read(path, CONF_MAX_FILE, &buf, &len, err, errlen) == -1) {
		if (errno == EFBIG)
			snprintf(err, errlen, "%s:0: file larger than %d bytes",
			    path, CONF_MAX_FILE);
		return -1;
	}
	rv = conf_parse(c, buf, len, path, err, errlen);
	free(buf);
	if (rv == 0)
		snprintf(c->path, sizeof(c->path), "%s", path);
	return rv;
}

int
conf_dump(const struct conf *c, char *buf, size_t len)
{
	const char	*cur = NULL;
	size_t		 o = 0, i;
	int		 n;

#define OUT(...) do {							\
	n = snprintf(buf + o, len > o ? len - o : 0, __VA_ARGS__);	\
	if (n < 0)							\
		return -1;						\
	o += (size_t)n;							\
} while (0)
	for (i = 0; i < sizeof(conf_keys) / sizeof(conf_keys[0]); i++) {
		const struct conf_key	*k = &conf_keys[i];
		const char		*p = (const char *)c + k->off;

		if (k->section != cur) {
			if (cur != NULL)
				OUT("}\n");
			if (k->section != NULL)
				OUT("%s%s {\n", cur ? "" : "\n", k->section);
			cur = k->section;
		}
		OUT("%s%s ", cur ? "\t" : "", k->key);
		switch (k->type) {
		case CONF_T_STR:
		case CONF_T_PATH:
		case CONF_T_URL:
		case CONF_T_CHOICE:
			OUT("\"%s\"\n", p);
			break;
		case CONF_T_BOOL:
			OUT("%s\n", *(const int *)p ? "yes" : "no");
			break;
		case CONF_T_LISTEN: {
			const struct conf_listen *l = (const void *)p;

			OUT(strchr(l->host, ':') ? "[%s]:%d\n" : "%s:%d\n",
			    l->host, l->port);
			break;
		}
		default:
			if (k->size == 0)
				OUT("%s\n", c->gateway.country_code);
			else if (k->size == sizeof(long))
				OUT("%ld\n", *(const long *)p);
			else
				OUT("%d\n", *(const int *)p);
			break;
		}
	}
	if (cur != NULL)
		OUT("}\n");
#undef OUT
	return o < len ? 0 : -1;
}
