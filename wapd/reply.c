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
 * The replies of livemail-wapd (reply.h): every page, notice and
 * redirect leaves through here, with the same headers.
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/buffer.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "http.h"
#include "log.h"
#include "negotiate.h"
#include "page.h"
#include "reply.h"
#include "store.h"

/* The statuses wapd sends (RFC 9110 §15, RFC 6585 §4 for 429). */
static const struct reply_status {
	int		 status;
	const char	*reason;
} reply_statuses[] = {
	{ 200, "OK" },
	{ 206, "Partial Content" },
	{ 302, "Found" },
	{ 303, "See Other" },
	{ 304, "Not Modified" },
	{ 400, "Bad Request" },
	{ 401, "Unauthorized" },
	{ 403, "Forbidden" },
	{ 404, "Not Found" },
	{ 405, "Method Not Allowed" },
	{ 409, "Conflict" },
	{ 410, "Gone" },
	{ 413, "Payload Too Large" },
	{ 414, "URI Too Long" },
	{ 415, "Unsupported Media Type" },
	{ 416, "Range Not Satisfiable" },
	{ 429, "Too Many Requests" },
	{ 503, "Service Unavailable" },
};

const char *
reply_reason(int status)
{
	size_t	i;

	for (i = 0; i < sizeof(reply_statuses) / sizeof(reply_statuses[0]);
	    i++)
		if (reply_statuses[i].status == status)
			return reply_statuses[i].reason;
	return "Internal Server Error";
}

/*
 * The policy of the HTML and XHTML pages: scripts and style sheets only
 * from files of this server (wml/livemail.css; the pages carry no inline
 * style, CSP Level 2 §4.2.4, tests/integ/accounts.py), no framing
 * anywhere (clickjacking).
 */
#define REPLY_CSP "default-src 'none'; script-src 'self'; style-src" \
	" 'self'; img-src 'self' data:; media-src 'self'; connect-src" \
	" 'self'; form-action 'self'; base-uri 'none'; frame-ancestors" \
	" 'none'"

static void
reply_headers(struct wreq *wr, const char *ctype)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);

	if (ctype != NULL)
		evhttp_add_header(h, "Content-Type", ctype);
	if (ctype != NULL && (strncmp(ctype, "text/html", 9) == 0 ||
	    strncmp(ctype, "application/xhtml+xml", 21) == 0 ||
	    strncmp(ctype, "application/vnd.wap.xhtml+xml", 29) == 0)) {
		evhttp_add_header(h, "Content-Security-Policy", REPLY_CSP);
		evhttp_add_header(h, "X-Frame-Options", "DENY");
	}
	evhttp_add_header(h, "X-Content-Type-Options", "nosniff");
	/* Session ids and capabilities travel in URLs: never refer. */
	evhttp_add_header(h, "Referrer-Policy", "no-referrer");
	if (wr->cookie[0] != '\0')
		evhttp_add_header(h, "Set-Cookie", wr->cookie);
	if (wr->w->stopping)
		evhttp_add_header(h, "Connection", "close");
}

/*
 * What a POST changed this wapd's next page sees: the page cache asks
 * the store for the generation again rather than trust an announcement
 * (lm_generation) still on its way.
 */
static void
reply_posted(struct wreq *wr)
{
	if (evhttp_request_get_command(wr->req) == EVHTTP_REQ_POST)
		wr->w->gen_live = 0;
}

void
reply_send(struct wreq *wr, int status)
{
	reply_posted(wr);
	evhttp_send_reply(wr->req, status, reply_reason(status), NULL);
	http_free(wr);
}

void
reply_error(struct wreq *wr, int status)
{
	reply_posted(wr);
	evhttp_send_error(wr->req, status, reply_reason(status));
	http_free(wr);
}

void
reply_fail(struct wreq *wr, const char *why)
{
	char	q[2 * WREQ_PATH_MAX + 3];

	log_warnx("%" PRIu64 " wapd error path=%s reason=\"%s\"", wr->id,
	    log_quote(q, sizeof(q), wr->path), why);
	reply_error(wr, 500);
}

void
reply_body(struct wreq *wr, int status, const char *body, size_t len)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);

	reply_headers(wr, wr->neg.ctype);
	evhttp_add_header(h, "Vary", "Accept, User-Agent, X-Wap-Profile, "
	    "Cookie");
	evhttp_add_header(h, "Cache-Control", "private, no-cache");
	if (status == 429)
		evhttp_add_header(h, "Retry-After", "60");
	evbuffer_add(evhttp_request_get_output_buffer(wr->req), body, len);
	log_debug("%" PRIu64 " wapd reply status=%d markup=%s why=%s "
	    "bytes=%zu", wr->id, status, negotiate_markup_name(wr->neg.markup),
	    wr->neg.why, len);
	reply_send(wr, status);
}

void
reply_type(struct wreq *wr, int status, const char *ctype,
    const char *cache, const void *body, size_t len)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);

	reply_headers(wr, ctype);
	if (cache != NULL)
		evhttp_add_header(h, "Cache-Control", cache);
	if (len > 0)
		evbuffer_add(evhttp_request_get_output_buffer(wr->req), body,
		    len);
	log_debug("%" PRIu64 " wapd reply status=%d type=%s bytes=%zu",
	    wr->id, status, ctype, len);
	reply_send(wr, status);
}

void
reply_page(struct wreq *wr, struct page_out *po)
{
	reply_body(wr, po->status, po->body, po->len);
	page_out_free(po);
}

void
reply_built(struct wreq *wr, int rv, struct page_out *po, const char *err)
{
	if (rv == -1) {
		page_out_free(po);
		reply_fail(wr, err);
		return;
	}
	reply_page(wr, po);
}

void
reply_page_ctx(struct wreq *wr, struct page_ctx *c)
{
	memset(c, 0, sizeof(*c));
	c->store = wr->w->store;
	c->view = wr->w->view;
	c->base = wr->w->base_url;
	c->markup = wr->neg.markup;
	c->short_code = wr->w->conf.gateway.short_code;
	if (wr->signed_in) {
		c->user = &wr->user;
		c->csrf = wr->ses.csrf;
		if (wr->url_session)
			c->session = wr->ses.token;
	} else if (wr->pre[0] != '\0')
		c->csrf = wr->pre;
}

void
reply_notice(struct wreq *wr, int status, const char *text)
{
	struct page_ctx	c;
	struct page_out	po;
	char		err[256];

	reply_page_ctx(wr, &c);
	reply_built(wr, page_notice(&c, status, text, &po, err, sizeof(err)),
	    &po, err);
}

void
reply_busy(struct wreq *wr)
{
	reply_notice(wr, 503, "Busy; please try again in a moment.");
}

struct store_message *
reply_message(struct wreq *wr, const char *token, const char *notfound)
{
	struct store_message	*m;

	if ((m = malloc(sizeof(*m))) == NULL) {
		reply_busy(wr);
		return NULL;
	}
	if (store_message_get(wr->w->store, token, m) != 0 ||
	    reply_hidden(wr, m)) {
		free(m);
		reply_notice(wr, 404, notfound);
		return NULL;
	}
	return m;
}

int
reply_hidden(const struct wreq *wr, const struct store_message *m)
{
	return m->preview && (!wr->signed_in || m->sender == 0 ||
	    wr->user.id != m->sender);
}

void
reply_redirect(struct wreq *wr, const char *path)
{
	struct evkeyvalq	*h = evhttp_request_get_output_headers(wr->req);
	char			 loc[CONF_STR + WREQ_PATH_MAX + 64];
	int			 status;

	if (wr->signed_in && wr->url_session)
		snprintf(loc, sizeof(loc), "%s%s%cs=%s", wr->w->base_url, path,
		    strchr(path, '?') ? '&' : '?', wr->ses.token);
	else
		snprintf(loc, sizeof(loc), "%s%s", wr->w->base_url, path);
	/* WAP 1.x browsers know 302; 303 says "GET it" to the web. */
	status = wr->neg.markup == NEGOTIATE_HTML ? 303 : 302;
	reply_headers(wr, NULL);
	evhttp_add_header(h, "Location", loc);
	evhttp_add_header(h, "Cache-Control", "no-store");
	log_debug("%" PRIu64 " wapd redirect status=%d to=%s", wr->id, status,
	    path);
	reply_send(wr, status);
}

void
reply_cookie(struct wreq *wr, const char *name, const char *value,
    int max_age)
{
	char	age[32] = "";

	if (max_age >= 0)
		snprintf(age, sizeof(age), "; Max-Age=%d", max_age);
	snprintf(wr->cookie, sizeof(wr->cookie), "%s=%s; Path=%s%s; HttpOnly; "
	    "SameSite=Lax%s", name, value, wr->w->cookie_path, age,
	    wr->w->secure_cookie ? "; Secure" : "");
}
