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
 * livemail.conf(5): a strict "key value" format with sections in braces.
 * The parser does no I/O; conf_load() reads a file and calls it.
 */

#ifndef LM_CONF_H
#define LM_CONF_H

#include <stddef.h>

#define CONF_MAX_FILE	(1024 * 1024)
#define CONF_MAX_LINE	4096
#define CONF_STR	256
#define CONF_PATH	1024

struct conf_listen {
	char	host[CONF_STR];		/* numeric address or name */
	int	port;
};

struct conf_wapd {
	struct conf_listen	listen;
	long			max_body;	/* bytes */
	long			max_headers;	/* bytes */
	int			timeout;	/* seconds */
	int			max_connections;
	int			page_cache;	/* bool */
	long			media_cache;	/* bytes, 0 = none */
	char			default_markup[16]; /* html, xhtml, wml */
	char			msisdn_header[64];  /* "" = none trusted */
	char			msisdn_header_allow[1024]; /* its senders */
	int			secure_cookies;	/* bool */
};

struct conf_gateway {
	struct conf_listen	line_listen;
	struct conf_listen	http_listen;
	int			max_sessions;
	int			idle_timeout;	/* seconds */
	int			line_timeout;	/* seconds, partial line */
	char			smpp[CONF_PATH];   /* smpp:// URL or "" */
	char			kannel[CONF_PATH]; /* sendsms URL or "" */
	char			smtp[CONF_PATH];   /* smtp:// URL or "" */
	char			mail_from[CONF_STR];
	char			country_code[8];   /* E.164 prefix, no + */
	char			default_device[16]; /* link, gif, 3gp */
	char			charging_log[CONF_PATH];
	char			mmsc[CONF_PATH];   /* MM7 or MM1 URL or "" */
	char			mmsc_interface[8]; /* push mm7 mm1 */
	char			mm7_vasp_id[CONF_STR];
	char			mm7_vas_id[CONF_STR];
	char			short_code[32];	   /* our sender, MM7 */
	int			retry_min;	   /* seconds, doubling */
	int			retry_max;
	int			delivery_attempts;
	struct conf_listen	carrier_listen;	   /* -C: carrier */
	char			carrier_allow[1024]; /* addresses, CIDRs */
	char			carrier_secret[CONF_STR];
	char			carrier_mm7_user[CONF_STR];
	char			carrier_mm7_password[CONF_STR];
};

struct conf_render {
	int	workers;		/* 0 = number of cores */
	int	max_attempts;
	int	lease;			/* seconds */
	char	default_voice[64];
	int	fps;
};

struct conf_limits {
	int	rate_limits;		/* bool: off turns all below off */
	int	requests_per_minute;	/* per address */
	int	messages_per_hour;	/* per account */
	int	logins_per_minute;	/* per address */
	long	max_upload;		/* bytes */
	int	max_text;		/* characters */
	int	sms_per_hour;		/* MOs answered per number */
	int	login_guesses;		/* per account and address */
	int	login_window;		/* seconds */
	int	account_guesses;	/* per account, every address */
	int	characters_per_hour;	/* per account */
	int	uploads_per_hour;	/* per account */
	int	drafts_per_account;
	int	codes_per_day;		/* one-time codes per number */
	int	code_interval;		/* seconds between two */
};

struct conf {
	char			path[CONF_PATH];	/* "" = defaults only */
	char			data_dir[CONF_PATH];
	char			database[CONF_PATH];	/* "" = data_dir's */
	int			database_pool;	/* connections a front end */
	char			base_url[CONF_STR];
	char			user[64];
	char			server_name[64];
	struct conf_wapd	wapd;
	struct conf_gateway	gateway;
	struct conf_render	render;
	struct conf_limits	limits;
};

/* Fill c with the built-in defaults (livemail.conf(5)). */
void	conf_defaults(struct conf *c);

/*
 * Parse the configuration text buf (len bytes, from file fname for
 * messages) over c, which should hold the defaults. On error return -1
 * with "fname:line: reason" in err.
 */
int	conf_parse(struct conf *c, const char *buf, size_t len,
	    const char *fname, char *err, size_t errlen);

/* Read and parse the file at path; -1 with the reason in err. */
int	conf_load(struct conf *c, const char *path, char *err,
	    size_t errlen);

/*
 * Set one key as the file would (section NULL for the top level): the
 * same checks, for command-line overrides such as -D and -u.
 */
int	conf_set_key(struct conf *c, const char *section, const char *key,
	    const char *value, char *err, size_t errlen);

/* Parse "host:port" or "[v6]:port" into l; -1 on error. */
int	conf_parse_listen(struct conf_listen *l, const char *s);

/* Write the effective configuration, in the file's own format. */
int	conf_dump(const struct conf *c, char *buf, size_t len);

#endif
