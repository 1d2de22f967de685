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
 * Kannel-compatible hooks, all without I/O: the MO that smsbox's
 * sms-service hands us (get-url or post-url), the text/plain reply it
 * sends back as the SMS, the sendsms request for an MT, and the
 * dlr-url callback. Kannel 1.4 (smsbox, sendsms) semantics.
 */

#ifndef LM_KANNEL_H
#define LM_KANNEL_H

#include <stddef.h>
#include <stdint.h>

#define KANNEL_TEXT_MAX		8192	/* UTF-8 octets of an MO's text */
#define KANNEL_DATA_MAX		(255 * 140)	/* octets of an MO's body */
#define KANNEL_ADDR_MAX		66
#define KANNEL_URL_MAX		(16 * 1024)	/* a sendsms request */
#define KANNEL_ID_MAX		64		/* our delivery id */

/* Kannel's coding (%c, X-Kannel-Coding, sendsms coding=). */
#define KANNEL_CODING_7BIT	0
#define KANNEL_CODING_8BIT	1
#define KANNEL_CODING_UCS2	2

/*
 * An MO as an sms-service hands it over. text is UTF-8 whatever the
 * charset was (%C: UTF-8 for 7-bit, UTF-16BE for UCS-2 with the raw
 * octets in %b); 8-bit MOs are binary, with the octets in data only.
 */
struct kannel_mo {
	char		from[KANNEL_ADDR_MAX];	/* %p */
	char		to[KANNEL_ADDR_MAX];	/* %P */
	char		smsc[64];		/* %i */
	char		id[64];			/* %I: Kannel's id, or "" */
	char		charset[32];		/* %C */
	int		coding;			/* %c */
	int		binary;
	uint8_t		udh[140];		/* %u or X-Kannel-UDH */
	size_t		udh_len;
	uint8_t		data[KANNEL_DATA_MAX];	/* %b as it came */
	size_t		data_len;
	char		text[KANNEL_TEXT_MAX];
	size_t		text_len;
};

/*
 * Parse a get-url query (without the "?"): from, to, text, smsc,
 * coding, charset, udh and id, as ?from=%p&to=%P&text=%b&smsc=%i
 * &coding=%c&charset=%C&udh=%u&id=%I writes them (form encoded: + is a space). -1 with
 * the reason in err: no from, text that is not valid in its charset,
 * values too long, a charset we do not know.
 */
int	kannel_mo_query(struct kannel_mo *mo, const char *query, size_t len,
	    char *err, size_t errlen);

/* How kannel_mo_post() reads a request header: NULL when absent. */
typedef const char	*(*kannel_header_fn)(void *arg, const char *name);

/*
 * Parse a post-url request: the body is the text, in the charset of its
 * Content-Type; X-Kannel-From, X-Kannel-To (smsbox sends From only with
 * send-sender = true), X-Kannel-SMSC, X-Kannel-Coding and X-Kannel-UDH
 * (hex) say the rest. -1 with err as kannel_mo_query().
 */
int	kannel_mo_post(struct kannel_mo *mo, kannel_header_fn hdr, void *arg,
	    const void *body, size_t len, char *err, size_t errlen);

/*
 * The text/plain answer smsbox sends back as the SMS: UTF-8, and with
 * X-Kannel-Coding: 2 when the text is not all GSM 7-bit, which smsbox
 * obeys only with accept-x-kannel-headers = true in the sms-service.
 */
struct kannel_reply {
	const char	*content_type;	/* "text/plain; charset=UTF-8" */
	const char	*coding;	/* X-Kannel-Coding's value, or NULL */
};

/* Fill r for the UTF-8 text; -1 with err when it is not UTF-8. */
int	kannel_reply(const char *text, size_t len, struct kannel_reply *r,
	    char *err, size_t errlen);

/* livemail-gateway(8) -K: Kannel's sendsms interface. */
struct kannel_conf {
	char	host[256];
	int	port;
	char	path[256];		/* "/cgi-bin/sendsms" */
	char	user[64];
	char	pass[64];
	char	dlr_url[512];		/* our /kannel/dlr, "" for none */
	int	dlr_mask;		/* default 1 | 2 | 8 | 16 = 27 */
	char	smsc[64];		/* smsc= to route by, "" for any */
};

/*
 * Parse http://USER:PASS@HOST:PORT/cgi-bin/sendsms over c (user and
 * password %-decoded; port 80 when absent; [IPv6] hosts). -1 with err.
 */
int	kannel_url_parse(struct kannel_conf *c, const char *url, char *err,
	    size_t errlen);

/* One MT: text (UTF-8), or data with an optional UDH for binary SMS. */
struct kannel_mt {
	const char	*from;		/* NULL: Kannel's default sender */
	const char	*to;
	const char	*text;
	size_t		 text_len;
	const uint8_t	*udh;		/* UDHL first, as sendsms takes it */
	size_t		 udh_len;
	const uint8_t	*data;		/* binary (coding 1) when not NULL */
	size_t		 data_len;
	const char	*id;		/* our delivery id, for the dlr-url */
	int		 want_receipt;
};

/*
 * The request path and query for sendsms (user, pass, from, to, text,
 * coding, charset=UTF-8, udh, smsc, dlr-mask and dlr-url carrying id
 * and Kannel's %d %A %T %p %P %i escapes), %-encoded. UCS-2 is
 * charset=UTF-8&coding=2 with the text in UTF-8, as smsbox wants it.
 * Returns the length, -1 with err when it does not fit in outsz.
 */
int	kannel_sendsms_path(const struct kannel_conf *c,
	    const struct kannel_mt *mt, char *out, size_t outsz, char *err,
	    size_t errlen);

/* Kannel's DLR types (the %d escape), as bits. */
#define KANNEL_DLR_DELIVERED	1
#define KANNEL_DLR_FAILED	2
#define KANNEL_DLR_BUFFERED	4
#define KANNEL_DLR_SMSC_ACK	8
#define KANNEL_DLR_SMSC_NACK	16

/* A dlr-url callback, as kannel_sendsms_path() asked for it. */
struct kannel_dlr {
	char	id[KANNEL_ID_MAX];	/* our delivery id */
	int	type;			/* KANNEL_DLR_* */
	int	final;			/* delivered or failed: no more */
	char	answer[256];		/* %A: the SMSC's words */
	char	to[KANNEL_ADDR_MAX];	/* %p: the handset */
	char	from[KANNEL_ADDR_MAX];	/* %P */
	char	smsc[64];		/* %i */
	long	ts;			/* %T, Unix time */
};

/* Parse the callback's query; -1 with err when id or type is bad. */
int	kannel_dlr_parse(struct kannel_dlr *d, const char *query, size_t len,
	    char *err, size_t errlen);

/*
 * The secret= parameter the sms-service's get-url or post-url and our
 * dlr-url carry (livemail-gateway(8)), decoded into out: 0 when there
 * is exactly one, -1 when there is none, more than one, or a bad one.
 */
int	kannel_secret(const char *query, size_t len, char *out,
	    size_t outsz);

/* "delivered", "failed", "buffered", "smsc-ack", "smsc-nack". */
const char	*kannel_dlr_name(int type);

#endif
