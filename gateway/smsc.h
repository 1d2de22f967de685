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
 * The SMSC behind one ops table: an SMPP 3.4 session (gateway/smpp.c)
 * or Kannel's sendsms interface (gateway/kannel.c over gateway/httpc.c).
 * The delivery queue and the MO handling talk to a struct smsc only.
 */

#ifndef LM_SMSC_H
#define LM_SMSC_H

#include <stddef.h>
#include <stdint.h>

#define SMSC_ID_MAX	65
#define SMSC_ADDR_MAX	66
#define SMSC_TEXT_MAX	8192

enum smsc_result {
	SMSC_OK,		/* accepted by the SMSC */
	SMSC_TEMPFAIL,		/* try again later */
	SMSC_PERMFAIL		/* refused for good */
};

/* The outcome of one SMS of a submit. */
struct smsc_sent {
	enum smsc_result	 result;
	const char		*smsc_id;	/* the SMSC's id, or "" */
	int			 part, nparts;
	int			 possible_dup;
	const char		*reason;	/* "" when accepted */
};

/* An MO, whichever way it came. */
struct smsc_mo {
	char		via[8];			/* smpp kannel */
	char		from[SMSC_ADDR_MAX];	/* E.164 where it could be */
	char		to[SMSC_ADDR_MAX];
	char		text[SMSC_TEXT_MAX];	/* UTF-8 */
	size_t		text_len;
	int		binary;
	char		key[40];		/* duplicate key (STORE_TOKEN_MAX) */
	uint64_t	token;			/* for smsc_ack() */
};

/* A delivery receipt from the SMSC. */
struct smsc_receipt {
	char		smsc_id[SMSC_ID_MAX];
	char		status[32];		/* DELIVRD, UNDELIV, Retrieved */
	int		final;
	int		delivered;
	char		text[160];
	char		handset[SMSC_ADDR_MAX];
	uint64_t	token;
};

#define SMSC_DEFER	(-1)	/* an mo or receipt callback answers later */

struct smsc_cb {
	void	(*sent)(void *arg, void *cookie, const struct smsc_sent *);
	/* Return 0 (stored), a temporary-error status, or SMSC_DEFER. */
	int	(*mo)(void *arg, const struct smsc_mo *);
	int	(*receipt)(void *arg, const struct smsc_receipt *);
	void	(*link)(void *arg, int up, const char *why);
	/* close() finished: the struct smsc is gone. */
	void	(*closed)(void *arg);
	void	*arg;
};

struct smsc;

struct smsc_ops {
	const char	*name;
	/* 1 while it can take SMS now (bound). */
	int	(*ready)(struct smsc *);
	/* Queue a text; parts go to cb.sent with cookie. ref: our id. */
	int	(*text)(struct smsc *, const char *to, const char *text,
		    size_t len, int receipt, const char *ref, void *cookie,
		    char *err, size_t errlen);
	/* One binary SMS (8-bit, with UDH: WAP Push). */
	int	(*binary)(struct smsc *, const char *to, const uint8_t *udh,
		    size_t udh_len, const uint8_t *data, size_t len,
		    int receipt, const char *ref, void *cookie, char *err,
		    size_t errlen);
	/* Answer a deferred MO or receipt: ok 1 stored, 0 try later. */
	void	(*ack)(struct smsc *, uint64_t token, int ok);
	/* Finish what is in flight (its outcomes reported), then closed. */
	void	(*close)(struct smsc *);
	/* Free at once: no more callbacks of any kind. */
	void	(*free)(struct smsc *);
};

struct smsc {
	const struct smsc_ops	*ops;
	struct smsc_cb		 cb;
	void			*impl;
	char			 desc[128];	/* for logs */
};

struct event_base;

/*
 * -S smpp://... (SMPP 3.4; cc: the country code for national numbers)
 * or -K http://USER:PASS@HOST:PORT/cgi-bin/sendsms with dlr_url (our
 * /kannel/dlr) and from (our short code; NULL: Kannel's global-sender).
 * NULL with err.
 */
struct smsc	*smsc_open_smpp(struct event_base *, const char *url,
		    const char *cc, const struct smsc_cb *, char *err,
		    size_t errlen);
struct smsc	*smsc_open_kannel(struct event_base *, const char *url,
		    const char *dlr_url, const char *from,
		    const struct smsc_cb *, char *err, size_t errlen);

/* The SMPP session's counters, in key=value words for logs and STATUS. */
void	smsc_stats(struct smsc *, char *buf, size_t len);

#endif
