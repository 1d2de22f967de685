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
 * What goes out to a phone, decided without I/O: the channel for its
 * device, the SMS that carries a message's link, the backoff between
 * attempts. For gateway/deliver.c and the unit tests.
 */

#ifndef LM_OUTMSG_H
#define LM_OUTMSG_H

#include <stddef.h>

/*
 * The channel for a phone by what wapd last saw of it (accept and
 * user_agent both NULL: unknown): MMS when it takes
 * application/vnd.wap.mms-message, WAP Push when it takes WML or other
 * WAP content, else an SMS with the link. Only sms, wappush and mms
 * change; an unknown device keeps channel.
 */
const char	*outmsg_channel(const char *channel, const char *accept,
		    const char *user_agent);

/*
 * The SMS that carries a message's link: who it is from (NULL or "": a
 * friend), as much of its text as leaves the whole within one SMS (160
 * GSM characters, 70 when it needs UCS-2; at least a few words), cut at
 * a character, and the page.
 */
void	outmsg_link_text(const char *from, const char *text,
	    const char *url, char *out, size_t len);

/* An MMSC's URL (livemail.conf(5) mmsc): http://[USER:PASS@]HOST[:PORT]/PATH. */
struct outmsg_url {
	char	host[256];
	int	port;		/* 80 when absent */
	char	path[1024];	/* "/" when absent */
	char	auth[256];	/* "USER:PASS" for Basic, or "" */
};

/*
 * Parse url into u; -1 with the reason in err: not http://, no host, a
 * bad port, a part too long, white space or control characters.
 */
int	outmsg_url_parse(const char *url, struct outmsg_url *u, char *err,
	    size_t errlen);

/* Seconds before attempt n + 1 (n >= 1): min doubling, at most max. */
long	outmsg_backoff(int attempts, int min, int max);

#endif
