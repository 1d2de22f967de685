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
 * The charging log (livemail.conf(5) gateway charging-log): one CSV line
 * for each MO, MT and delivery, for the operator's billing.
 */

#ifndef LM_CHARGING_H
#define LM_CHARGING_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#define CHARGING_LINE_MAX	1024

/* One record. Strings may be NULL (empty field). */
struct charging_rec {
	time_t		 when;
	const char	*event;		/* mo mt delivery receipt */
	int64_t		 id;		/* the MO, MT or delivery */
	const char	*msisdn;	/* the subscriber charged */
	const char	*peer;		/* the other end: short code, ... */
	const char	*channel;	/* sms wappush mms email link ... */
	int		 parts;		/* SMS (or 1) */
	const char	*status;	/* ok sent failed duplicate ... */
	const char	*via;		/* smpp kannel mm7 mm1 smtp */
};

/*
 * Format r as one CSV line (RFC 4180: a field with a comma, quote, CR or
 * LF quoted and its quotes doubled), ending in LF:
 * time,event,id,msisdn,peer,channel,parts,status,via with the time in
 * UTC as 2026-12-13T10:00:00Z. Returns the length, -1 if it does not
 * fit.
 */
int	charging_format(const struct charging_rec *r, char *buf, size_t len);

struct charging;

/* Open path for appending (created 0640); NULL with err. */
struct charging	*charging_open(const char *path, char *err, size_t errlen);

/* Append one line with one write(2) (O_APPEND: lines never mix). */
int	charging_write(struct charging *, const struct charging_rec *r);

/* Reopen after the file was rotated (SIGHUP). */
int	charging_reopen(struct charging *, char *err, size_t errlen);

void	charging_close(struct charging *);

/* The header line the file starts with when it is new. */
extern const char	charging_header[];

#endif
