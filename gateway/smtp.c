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
 * The SMTP client (gateway/smtp.h): one transaction as an explicit
 * state machine on one bufferevent, with one timer for whatever it
 * waits for next; and the I/O-free reply parser, URL and DATA helpers.
 */

#include <sys/socket.h>

#include <arpa/inet.h>
#include <netinet/in.h>

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/dns.h>
#include <event2/event.h>
#include <event2/util.h>

#include "err.h"
#include "log.h"
#include "mail.h"
#include "smtp.h"
#include "url.h"
#include "wbuf.h"

#define SMTP_CHUNK	(64 * 1024)	/* DATA queued at once */
#define SMTP_READ_HIGH	(SMTP_REPLY_MAX + 4096)


void
smtp_conf_defaults(struct smtp_conf *c)
{
	memset(c, 0, sizeof(*c));
	c->port = SMTP_PORT;
	snprintf(c->helo, sizeof(c->helo), "localhost");
	c->timeout_ms = SMTP_TIMEOUT_MS;
}

const char *
smtp_result_name(enum smtp_result r)
{
	switch (r) {
	case SMTP_OK:
		return "ok";
	case SMTP_TEMPFAIL:
		return "tempfail";
	case SMTP_PERMFAIL:
		return "permfail";
	}
	return "unknown";
}

/* A host name as RFC 3986 reg-name allows it here: LDH and dots. */
static int
smtp_host_valid(const char *h, size_t n)
{
	size_t	i;

	if (n == 0 || n > 253)
		return 0;
	for (i = 0; i < n; i++)
		if (!((h[i] >= 'a' && h[i] <= 'z') ||
		    (h[i] >= 'A' && h[i] <= 'Z') ||
		    (h[i] >= '0' && h[i] <= '9') || h[i] == '-' ||
		    h[i] == '.' || h[i] == '_'))
			return 0;
	return 1;
}

int
smtp_url_parse(struct smtp_conf *c, const char *url, char *err,
    size_t errlen)
{
	struct url	u;

	if (url == NULL || strncasecmp(url, "smtp://", 7) != 0)
		return err_set(err, errlen, "not an smtp:// URL");
	if (strchr(url, '@') != NULL)
		return err_set(err, errlen, "user information is not "
		    "supported");
	if (url_parse(url, &u, err, errlen) == -1) {
		if (u.bad == URL_BAD_IPV6)
			err_set(err, errlen, "bad [IPv6] host");
		return -1;
	}
	if (!u.ipv6 && !smtp_host_valid(u.host, strlen(u.host)))
		return err_set(err, errlen, "bad host");
	if (u.port != -1 && (u.port < 1 || u.port > 65535))
		return err_set(err, errlen, "bad port");
	/* RFC 5321 has no path or query: smtp://HOST[:PORT][/]. */
	if ((u.path[0] != '\0' && strcmp(u.path, "/") != 0) || u.has_query)
		return err_set(err, errlen, "unexpected \"%.32s%s%.32s\" after "
		    "the host", u.path, u.has_query ? "?" : "", u.query);
	if (snprintf(c->host, sizeof(c->host), "%s", u.host) >=
	    (int)sizeof(c->host))
		return err_set(err, errlen, "host too long");
	c->port = u.port != -1 ? u.port : SMTP_PORT;
	return 0;
}

/*
 * The start of a reply line, as far as it has come: three digits, the
 * first 2 to 5, then '-', ' ' or the end. -1 when it cannot be one.
 */
static int
smtp_line_start(const char *l, size_t n, int *code, int *more)
{
	size_t	i;

	for (i = 0; i < 3 && i < n; i++)
		if (l[i] < '0' || l[i] > '9' || (i == 0 && (l[i] < '2' ||
		    l[i] > '5')))
			return -1;
	if (n > 3 && l[3] != '-' && l[3] != ' ')
		return -1;
	if (n >= 3)
		*code = (l[0] - '0') * 100 + (l[1] - '0') * 10 + (l[2] - '0');
	*more = n > 3 && l[3] == '-';
	return 0;
}

int
smtp_reply_parse(const char *buf, size_t len, int *code, char *text,
    size_t textlen)
{
	const char	*line, *nl;
	size_t		 off = 0, n, i, t = 0, lines = 0, avail;
	int		 c = 0, first = -1, more;

	if (text != NULL && textlen > 0)
		text[0] = '\0';
	for (;;) {
		line = buf + off;
		avail = len - off;
		nl = memchr(line, '\n', avail < SMTP_REPLY_LINE_MAX ? avail :
		    SMTP_REPLY_LINE_MAX);
		if (nl == NULL) {
			/* "250\r" may be "250\r\n" still coming. */
			n = avail == 4 && line[3] == '\r' ? 3 : avail;
			/* 512 octets and no end: too long (§4.5.3.1.5). */
			if (avail >= SMTP_REPLY_LINE_MAX ||
			    (avail > 0 && lines >= SMTP_REPLY_LINES_MAX) ||
			    smtp_line_start(line, n, &c, &more) == -1 ||
			    (avail >= 3 && first >= 0 && c != first))
				return -1;
			return 0;
		}
		n = (size_t)(nl - line);
		if (n > 0 && line[n - 1] == '\r')
			n--;
		if (n < 3 || smtp_line_start(line, n, &c, &more) == -1 ||
		    (first >= 0 && c != first) ||
		    ++lines > SMTP_REPLY_LINES_MAX)
			return -1;
		first = c;
		if (text != NULL && textlen > 0) {
			if (lines > 1 && t + 1 < textlen)
				text[t++] = '\n';
			for (i = 4; i < n && t + 1 < textlen; i++) {
				unsigned char ch = (unsigned char)line[i];

				text[t++] = ch < 0x20 || ch > 0x7E ? '?' :
				    (char)ch;
			}
			text[t] = '\0';
		}
		off = (size_t)(nl - buf) + 1;
		if (!more) {
			*code = c;
			return (int)off;
		}
	}
}

int
smtp_dot_stuff(const void *msg, size_t len, struct wbuf *out)
{
	const uint8_t	*p = msg;
	size_t		 i, start = 0;
	int		 bol = 1;

	for (i = 0; i < len; i++) {
		if (bol && p[i] == '.')
			wbuf_addc(out, '.');
		bol = 0;
		if (p[i] != '\r' && p[i] != '\n')
			continue;
		wbuf_add(out, p + start, i - start);
		wbuf_addstr(out, "\r\n");
		if (p[i] == '\r' && i + 1 < len && p[i + 1] == '\n')
			i++;
		start = i + 1;
		bol = 1;
	}
	wbuf_add(out, p + start, len - start);
	if (!bol)
		wbuf_addstr(out, "\r\n");
	wbuf_addstr(out, ".\r\n");
	return wbuf_failed(out) ? -1 : 0;
}

/*
 * A transaction's states (RFC 5321 §3.3, §4.1.1), changed only by
 * smtp_state(), which logs them. One timer covers whatever the state
 * waits for: the connection, the next reply, progress of the DATA.
 */
enum smtp_state {
	SMTP_S_RESOLVE,		/* the relay's name */
	SMTP_S_CONNECT,
	SMTP_S_GREETING,	/* 220 */
	SMTP_S_EHLO,
	SMTP_S_HELO,
	SMTP_S_MAIL,
	SMTP_S_RCPT,
	SMTP_S_DATA,		/* 354 */
	SMTP_S_BODY,		/* the message; then 250 */
	SMTP_S_QUIT,		/* 221; the outcome is known */
	SMTP_S_DONE		/* the callback is due */
};

static const char *const smtp_state_names[] = {
	"resolve", "connect", "greeting", "ehlo", "helo", "mail", "rcpt",
	"data", "body", "quit", "done"
};

/* What each state waits for, in reasons: "no reply to %s". */
static const char *const smtp_wait_names[] = {
	"the relay's address", "the connection", "the greeting", "EHLO",
	"HELO", "MAIL FROM", "RCPT TO", "DATA", "the end of the data", "QUIT",
	"nothing"
};

/*
 * A name being resolved. It outlives a transaction that ends first:
 * evdns may still call back after evdns_getaddrinfo_cancel(), and only
 * then may its evdns_base go (from a later turn of the loop).
 */
struct smtp_resolve {
	struct smtp_txn				*r_txn;
	struct event_base			*r_base;
	struct evdns_base			*r_dns;
	struct evdns_getaddrinfo_request	*r_req;
};

struct smtp_txn {
	unsigned		 t_id;
	enum smtp_state		 t_state;
	struct event_base	*t_base;
	struct smtp_conf	 t_conf;
	struct smtp_resolve	*t_resolve;
	struct evutil_addrinfo	*t_ai;	/* the relay's addresses */
	struct evutil_addrinfo	*t_ai_next;	/* to try next */
	struct sockaddr_storage	 t_ss;	/* a numeric host */
	int			 t_sslen;
	struct bufferevent	*t_bev;
	struct event		*t_timer;
	char			 t_from[MAIL_ADDR_MAX + 1];
	char			 t_rcpt[MAIL_ADDR_MAX + 1];
	uint8_t			*t_body;	/* dot-stuffed */
	size_t			 t_body_len;
	size_t			 t_body_off;	/* queued so far */
	int			 t_body_sent;
	int			 t_ext_size;	/* EHLO listed SIZE */
	size_t			 t_size_max;	/* 0: none */
	int			 t_starting;	/* inside smtp_send() */
	enum smtp_result	 t_result;
	int			 t_code;
	char			 t_reply[SMTP_REASON_MAX];
	smtp_done_fn		 t_done;
	void			*t_arg;
};

static unsigned	smtp_next_id;

static void	smtp_finish(struct smtp_txn *);
static void	smtp_connect_next(struct smtp_txn *);
static void	smtp_outcome(struct smtp_txn *, enum smtp_result, int,
		    const char *, ...) __attribute__((format(printf, 4, 5)));

static void
smtp_state(struct smtp_txn *t, enum smtp_state st)
{
	log_debug("M%u smtp state from=%s to=%s", t->t_id,
	    smtp_state_names[t->t_state], smtp_state_names[st]);
	t->t_state = st;
}

static void
smtp_arm(struct smtp_txn *t)
{
	struct timeval	tv;

	tv.tv_sec = t->t_conf.timeout_ms / 1000;
	tv.tv_usec = (t->t_conf.timeout_ms % 1000) * 1000;
	evtimer_add(t->t_timer, &tv);
}

/* Record the outcome; the first one recorded stands. */
static void
smtp_outcome(struct smtp_txn *t, enum smtp_result r, int code,
    const char *fmt, ...)
{
	va_list	ap;

	if (t->t_reply[0] != '\0')
		return;
	t->t_result = r;
	t->t_code = code;
	va_start(ap, fmt);
	vsnprintf(t->t_reply, sizeof(t->t_reply), fmt, ap);
	va_end(ap);
	if (t->t_reply[0] == '\0')
		snprintf(t->t_reply, sizeof(t->t_reply), "%d", code);
}

static void
smtp_dns_free(evutil_socket_t fd, short ev, void *arg)
{
	struct smtp_resolve	*r = arg;

	evdns_base_free(r->r_dns, 0);
	free(r);
}

/* Let go of the resolver: now if it is idle, else when evdns is done. */
static void
smtp_resolve_release(struct smtp_resolve *r)
{
	struct timeval	tv = { 0, 0 };

	r->r_txn = NULL;
	if (r->r_req != NULL) {
		evdns_getaddrinfo_cancel(r->r_req);
		return;
	}
	if (event_base_once(r->r_base, -1, EV_TIMEOUT, smtp_dns_free, r,
	    &tv) == -1)
		smtp_dns_free(-1, 0, r);
}

static void
smtp_close(struct smtp_txn *t)
{
	if (t->t_bev != NULL) {
		bufferevent_free(t->t_bev);
		t->t_bev = NULL;
	}
}

static void
smtp_free(struct smtp_txn *t)
{
	smtp_close(t);
	if (t->t_resolve != NULL)
		smtp_resolve_release(t->t_resolve);
	if (t->t_ai != NULL)
		evutil_freeaddrinfo(t->t_ai);
	if (t->t_timer != NULL)
		event_free(t->t_timer);
	free(t->t_body);
	free(t);
}

/* Free t, then tell its owner, who may start another at once. */
static void
smtp_done(struct smtp_txn *t)
{
	smtp_done_fn		 fn = t->t_done;
	void			*arg = t->t_arg;
	enum smtp_result	 r = t->t_result;
	int			 code = t->t_code;
	char			 reply[SMTP_REASON_MAX];

	memcpy(reply, t->t_reply, sizeof(reply));
	log_debug("M%u smtp done result=%s code=%d", t->t_id,
	    smtp_result_name(r), code);
	smtp_free(t);
	fn(arg, r, code, reply);
}

/*
 * The transaction is over (the outcome recorded): close, and call back
 * now, or from the loop when still inside smtp_send(). t is gone after.
 */
static void
smtp_finish(struct smtp_txn *t)
{
	smtp_close(t);
	smtp_state(t, SMTP_S_DONE);
	if (t->t_starting) {
		evtimer_del(t->t_timer);
		event_active(t->t_timer, EV_TIMEOUT, 1);
		return;
	}
	smtp_done(t);
}

static void
smtp_cmd(struct smtp_txn *t, enum smtp_state st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void
smtp_cmd(struct smtp_txn *t, enum smtp_state st, const char *fmt, ...)
{
	struct evbuffer	*out = bufferevent_get_output(t->t_bev);
	va_list		 ap;

	va_start(ap, fmt);
	evbuffer_add_vprintf(out, fmt, ap);
	va_end(ap);
	evbuffer_add(out, "\r\n", 2);
	smtp_state(t, st);
	smtp_arm(t);
}

/* Say QUIT and wait for its reply; the outcome is already recorded. */
static void
smtp_quit(struct smtp_txn *t)
{
	smtp_cmd(t, SMTP_S_QUIT, "QUIT");
}

/* The relay said no: 5xx is permanent, anything else worth a retry. */
static void
smtp_refused(struct smtp_txn *t, int code, const char *text)
{
	char	flat[SMTP_REASON_MAX];
	size_t	i;

	for (i = 0; text[i] != '\0' && i + 1 < sizeof(flat); i++)
		flat[i] = text[i] == '\n' ? ' ' : text[i];
	flat[i] = '\0';
	if (code / 100 == 5 || code / 100 == 4)
		smtp_outcome(t, code / 100 == 5 ? SMTP_PERMFAIL :
		    SMTP_TEMPFAIL, code, "%d%s%s", code, flat[0] ? " " : "",
		    flat);
	else
		smtp_outcome(t, SMTP_TEMPFAIL, code, "unexpected reply to "
		    "%s: %d %s", smtp_wait_names[t->t_state], code, flat);
	smtp_quit(t);
}

/* RFC 1870 SIZE in the EHLO reply's keyword lines. */
static void
smtp_ehlo_ext(struct smtp_txn *t, const char *text)
{
	const char		*l;
	unsigned long long	 v;
	char			*end;

	for (l = strchr(text, '\n'); l != NULL; l = strchr(l, '\n')) {
		l++;
		if (strncasecmp(l, "SIZE", 4) != 0 ||
		    (l[4] != ' ' && l[4] != '\n' && l[4] != '\0'))
			continue;
		t->t_ext_size = 1;
		if (l[4] == ' ') {
			errno = 0;
			v = strtoull(l + 5, &end, 10);
			if (errno == 0 && end != l + 5 && v <= SIZE_MAX)
				t->t_size_max = (size_t)v;
		}
	}
}

static void
smtp_mail(struct smtp_txn *t)
{
	if (t->t_ext_size && t->t_size_max > 0 &&
	    t->t_body_len > t->t_size_max) {
		smtp_outcome(t, SMTP_PERMFAIL, 0, "message of %zu octets is "
		    "over the relay's SIZE of %zu", t->t_body_len,
		    t->t_size_max);
		smtp_quit(t);
		return;
	}
	if (t->t_ext_size)
		smtp_cmd(t, SMTP_S_MAIL, "MAIL FROM:<%s> SIZE=%zu", t->t_from,
		    t->t_body_len);
	else
		smtp_cmd(t, SMTP_S_MAIL, "MAIL FROM:<%s>", t->t_from);
}

/* Queue the next piece of the DATA; the rest follows as it drains. */
static void
smtp_pump(struct smtp_txn *t)
{
	size_t	n = t->t_body_len - t->t_body_off;

	if (n > SMTP_CHUNK)
		n = SMTP_CHUNK;
	bufferevent_write(t->t_bev, t->t_body + t->t_body_off, n);
	t->t_body_off += n;
	smtp_arm(t);
}

/* One reply in t's state. */
static void
smtp_reply(struct smtp_txn *t, int code, const char *text)
{
	const char	*helo = t->t_conf.helo;

	log_debug("M%u smtp reply state=%s code=%d", t->t_id,
	    smtp_state_names[t->t_state], code);
	switch (t->t_state) {
	case SMTP_S_GREETING:
		if (code == 220) {
			smtp_cmd(t, SMTP_S_EHLO, "EHLO %s", helo);
			return;
		}
		break;
	case SMTP_S_EHLO:
		if (code == 250) {
			smtp_ehlo_ext(t, text);
			smtp_mail(t);
			return;
		}
		/* Not an ESMTP server (RFC 5321 §3.2). */
		if (code / 100 == 5) {
			smtp_cmd(t, SMTP_S_HELO, "HELO %s", helo);
			return;
		}
		break;
	case SMTP_S_HELO:
		if (code == 250) {
			smtp_mail(t);
			return;
		}
		break;
	case SMTP_S_MAIL:
		if (code == 250) {
			smtp_cmd(t, SMTP_S_RCPT, "RCPT TO:<%s>", t->t_rcpt);
			return;
		}
		break;
	case SMTP_S_RCPT:
		/* 251: not local, will forward (§4.2.2). */
		if (code == 250 || code == 251) {
			smtp_cmd(t, SMTP_S_DATA, "DATA");
			return;
		}
		break;
	case SMTP_S_DATA:
		if (code == 354) {
			smtp_state(t, SMTP_S_BODY);
			smtp_pump(t);
			return;
		}
		break;
	case SMTP_S_BODY:
		if (code == 250) {
			smtp_outcome(t, SMTP_OK, code, "%d %.*s", code,
			    (int)strcspn(text, "\n"), text);
			smtp_quit(t);
			return;
		}
		break;
	default:
		break;
	}
	smtp_refused(t, code, text);
}

static void
smtp_read(struct bufferevent *bev, void *arg)
{
	struct smtp_txn	*t = arg;
	struct evbuffer	*in = bufferevent_get_input(bev);
	char		 text[4096];
	size_t		 len;
	int		 code, n;

	while ((len = evbuffer_get_length(in)) > 0) {
		if (len > SMTP_REPLY_MAX)
			len = SMTP_REPLY_MAX;
		n = smtp_reply_parse((const char *)evbuffer_pullup(in,
		    (ev_ssize_t)len), len, &code, text, sizeof(text));
		if (n == 0)
			return;
		if (n < 0 || t->t_state < SMTP_S_GREETING) {
			smtp_outcome(t, SMTP_TEMPFAIL, 0, "malformed reply to "
			    "%s", smtp_wait_names[t->t_state]);
			smtp_finish(t);
			return;
		}
		evbuffer_drain(in, (size_t)n);
		if (t->t_state == SMTP_S_QUIT) {
			smtp_finish(t);
			return;
		}
		smtp_reply(t, code, text);
	}
}

static void
smtp_write(struct bufferevent *bev, void *arg)
{
	struct smtp_txn	*t = arg;

	if (t->t_state != SMTP_S_BODY || t->t_body_sent)
		return;
	if (t->t_body_off < t->t_body_len)
		smtp_pump(t);
	else {
		/* All of it is with the kernel: time the final reply. */
		t->t_body_sent = 1;
		smtp_arm(t);
	}
}

static void
smtp_event(struct bufferevent *bev, short what, void *arg)
{
	struct smtp_txn	*t = arg;
	int		 e = EVUTIL_SOCKET_ERROR(), dnserr;

	if (what & BEV_EVENT_CONNECTED) {
		log_debug("M%u smtp connected", t->t_id);
		smtp_state(t, SMTP_S_GREETING);
		smtp_arm(t);
		return;
	}
	if (t->t_state == SMTP_S_CONNECT) {
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "connect: %s", (what &
		    BEV_EVENT_ERROR) && e != 0 ?
		    evutil_socket_error_to_string(e) : "closed");
		/* Another address may answer; that one's reason counts. */
		if (t->t_ai_next != NULL) {
			t->t_reply[0] = '\0';
			smtp_connect_next(t);
			return;
		}
	} else if (t->t_state != SMTP_S_QUIT) {
		if (what & BEV_EVENT_EOF)
			smtp_outcome(t, SMTP_TEMPFAIL, 0, "closed by the relay "
			    "while waiting for %s",
			    smtp_wait_names[t->t_state]);
		else if ((dnserr = bufferevent_socket_get_dns_error(bev)) != 0)
			smtp_outcome(t, SMTP_TEMPFAIL, 0, "resolve: %s",
			    evutil_gai_strerror(dnserr));
		else
			smtp_outcome(t, SMTP_TEMPFAIL, 0, "connection: %s",
			    evutil_socket_error_to_string(e));
	}
	smtp_finish(t);
}

static void
smtp_tick(evutil_socket_t fd, short ev, void *arg)
{
	struct smtp_txn	*t = arg;

	switch (t->t_state) {
	case SMTP_S_DONE:
		smtp_done(t);
		return;
	case SMTP_S_QUIT:
		break;
	case SMTP_S_RESOLVE:
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "timeout: resolving %s took "
		    "over %d ms", t->t_conf.host, t->t_conf.timeout_ms);
		break;
	case SMTP_S_CONNECT:
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "timeout: connecting took "
		    "over %d ms", t->t_conf.timeout_ms);
		if (t->t_ai_next != NULL) {
			t->t_reply[0] = '\0';
			smtp_close(t);
			smtp_connect_next(t);
			return;
		}
		break;
	case SMTP_S_BODY:
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "timeout: %s within %d ms",
		    t->t_body_sent ? "no reply to the end of the data" :
		    "the data did not drain", t->t_conf.timeout_ms);
		break;
	default:
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "timeout: no reply to %s "
		    "within %d ms", smtp_wait_names[t->t_state],
		    t->t_conf.timeout_ms);
		break;
	}
	smtp_finish(t);
}

/* Connect to t_ss, or else to the next of the relay's addresses. */
static void
smtp_connect_next(struct smtp_txn *t)
{
	const struct sockaddr	*sa;
	int			 salen;

	smtp_close(t);
	if (t->t_ai_next != NULL) {
		sa = t->t_ai_next->ai_addr;
		salen = (int)t->t_ai_next->ai_addrlen;
		t->t_ai_next = t->t_ai_next->ai_next;
	} else {
		sa = (const struct sockaddr *)&t->t_ss;
		salen = t->t_sslen;
	}
	t->t_bev = bufferevent_socket_new(t->t_base, -1,
	    BEV_OPT_CLOSE_ON_FREE);
	if (t->t_bev == NULL) {
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "out of memory");
		smtp_finish(t);
		return;
	}
	bufferevent_setcb(t->t_bev, smtp_read, smtp_write, smtp_event, t);
	bufferevent_setwatermark(t->t_bev, EV_READ, 0, SMTP_READ_HIGH);
	bufferevent_enable(t->t_bev, EV_READ | EV_WRITE);
	smtp_state(t, SMTP_S_CONNECT);
	smtp_arm(t);
	/* On failure the event callback has run, or runs from the loop. */
	bufferevent_socket_connect(t->t_bev, (struct sockaddr *)sa, salen);
}

static void
smtp_resolved(int result, struct evutil_addrinfo *ai, void *arg)
{
	struct smtp_resolve	*r = arg;
	struct smtp_txn		*t = r->r_txn;

	r->r_req = NULL;
	if (t == NULL) {
		/* The transaction ended first. */
		if (ai != NULL)
			evutil_freeaddrinfo(ai);
		smtp_resolve_release(r);
		return;
	}
	if (result != 0 || ai == NULL) {
		if (ai != NULL)
			evutil_freeaddrinfo(ai);
		smtp_outcome(t, SMTP_TEMPFAIL, 0, "resolve %s: %s",
		    t->t_conf.host, evutil_gai_strerror(result));
		smtp_finish(t);
		return;
	}
	t->t_ai = t->t_ai_next = ai;
	smtp_connect_next(t);
}

static int
smtp_resolve_start(struct smtp_txn *t)
{
	struct evutil_addrinfo	 hints;
	struct smtp_resolve	*r;
	char			 port[8];

	if ((r = calloc(1, sizeof(*r))) == NULL)
		return -1;
	r->r_txn = t;
	r->r_base = t->t_base;
	r->r_dns = evdns_base_new(t->t_base,
	    EVDNS_BASE_INITIALIZE_NAMESERVERS);
	if (r->r_dns == NULL) {
		if ((r->r_dns = evdns_base_new(t->t_base, 0)) == NULL) {
			free(r);
			return -1;
		}
		evdns_base_load_hosts(r->r_dns, NULL);
	}
	t->t_resolve = r;
	memset(&hints, 0, sizeof(hints));
	hints.ai_family = AF_UNSPEC;
	hints.ai_socktype = SOCK_STREAM;
	hints.ai_protocol = IPPROTO_TCP;
	snprintf(port, sizeof(port), "%d", t->t_conf.port);
	smtp_state(t, SMTP_S_RESOLVE);
	smtp_arm(t);
	/* It may answer at once (/etc/hosts) and then returns NULL. */
	r->r_req = evdns_getaddrinfo(r->r_dns, t->t_conf.host, port, &hints,
	    smtp_resolved, r);
	return 0;
}

struct smtp_txn *
smtp_send(struct event_base *base, const struct smtp_conf *c,
    const char *mail_from, const char *rcpt_to, const void *msg, size_t len,
    smtp_done_fn done, void *arg, char *err, size_t errlen)
{
	struct smtp_txn	*t;
	struct wbuf	 body;
	char		 hp[sizeof(c->host) + 16];
	size_t		 i;

	if (base == NULL || c == NULL || done == NULL || (msg == NULL &&
	    len > 0) || mail_from == NULL || rcpt_to == NULL) {
		err_set(err, errlen, "missing argument");
		return NULL;
	}
	if (c->host[0] == '\0' || memchr(c->host, '\0', sizeof(c->host)) ==
	    NULL || c->port < 1 || c->port > 65535) {
		err_set(err, errlen, "no relay host and port");
		return NULL;
	}
	for (i = 0; i < sizeof(c->helo) && c->helo[i] != '\0'; i++)
		if ((unsigned char)c->helo[i] <= ' ' ||
		    (unsigned char)c->helo[i] > '~')
			break;
	if (i == sizeof(c->helo) || c->helo[i] != '\0') {
		err_set(err, errlen, "bad HELO name");
		return NULL;
	}
	if (mail_from[0] != '\0' && mail_addr_valid(mail_from) == -1) {
		err_set(err, errlen, "bad MAIL FROM address");
		return NULL;
	}
	if (mail_addr_valid(rcpt_to) == -1) {
		err_set(err, errlen, "bad RCPT TO address");
		return NULL;
	}
	if (len > SMTP_MSG_MAX) {
		err_set(err, errlen, "message larger than %u octets",
		    SMTP_MSG_MAX);
		return NULL;
	}
	if ((t = calloc(1, sizeof(*t))) == NULL) {
		err_set(err, errlen, "out of memory");
		return NULL;
	}
	t->t_id = ++smtp_next_id;
	t->t_base = base;
	t->t_conf = *c;
	if (t->t_conf.helo[0] == '\0')
		snprintf(t->t_conf.helo, sizeof(t->t_conf.helo), "localhost");
	if (t->t_conf.timeout_ms <= 0)
		t->t_conf.timeout_ms = SMTP_TIMEOUT_MS;
	snprintf(t->t_from, sizeof(t->t_from), "%s", mail_from);
	snprintf(t->t_rcpt, sizeof(t->t_rcpt), "%s", rcpt_to);
	t->t_done = done;
	t->t_arg = arg;
	wbuf_init(&body);
	if (smtp_dot_stuff(msg, len, &body) == -1 ||
	    (t->t_timer = evtimer_new(base, smtp_tick, t)) == NULL) {
		wbuf_free(&body);
		free(t);
		err_set(err, errlen, "out of memory");
		return NULL;
	}
	t->t_body = wbuf_take(&body, &t->t_body_len);
	log_debug("M%u smtp start relay=%s port=%d octets=%zu", t->t_id,
	    t->t_conf.host, t->t_conf.port, t->t_body_len);

	t->t_starting = 1;
	snprintf(hp, sizeof(hp), strchr(c->host, ':') ? "[%s]:%d" : "%s:%d",
	    c->host, c->port);
	t->t_sslen = (int)sizeof(t->t_ss);
	if (evutil_parse_sockaddr_port(hp, (struct sockaddr *)&t->t_ss,
	    &t->t_sslen) == 0)
		smtp_connect_next(t);
	else if (smtp_resolve_start(t) == -1) {
		smtp_free(t);
		err_set(err, errlen, "cannot start a resolver");
		return NULL;
	}
	t->t_starting = 0;
	return t;
}

void
smtp_cancel(struct smtp_txn *t)
{
	if (t == NULL)
		return;
	log_debug("M%u smtp cancel state=%s", t->t_id,
	    smtp_state_names[t->t_state]);
	smtp_free(t);
}
