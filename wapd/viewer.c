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
 * Who is asking livemail-wapd (livemail-wapd(8), Sessions): a trusted
 * MSISDN header, the web's cookie or a WAP browser's URL session; and
 * the sessions and anonymous form tokens handed out.
 */

#include <sys/socket.h>

#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "http.h"
#include "allow.h"
#include "log.h"
#include "negotiate.h"
#include "page.h"
#include "rand.h"
#include "reply.h"
#include "store.h"
#include "valid.h"
#include "viewer.h"

int
viewer_session_new(struct store *s, int64_t user, const char *kind,
    struct store_session *ses)
{
	memset(ses, 0, sizeof(*ses));
	if (rand_token(ses->token, sizeof(ses->token)) == -1 ||
	    rand_token(ses->csrf, sizeof(ses->csrf)) == -1)
		return -1;
	ses->user = user;
	snprintf(ses->kind, sizeof(ses->kind), "%s", kind);
	ses->expires = (int64_t)time(NULL) + HTTP_SESSION_TTL;
	return store_session_add(s, ses->token, user, kind, ses->csrf,
	    HTTP_SESSION_TTL) == 0 ? 0 : -1;
}

int
viewer_msisdn(const char *in, char *out, size_t len)
{
	const char	*why;

	if (in == NULL || strlen(in) + 2 > len)
		return -1;
	snprintf(out, len, "%s%s", in[0] == '+' ? "" : "+", in);
	return valid_msisdn(out, &why) ? 0 : -1;
}

/* Remember the device a number uses, for choosing its media later. */
static void
viewer_device(struct wreq *wr, const char *msisdn)
{
	struct evkeyvalq	*h = evhttp_request_get_input_headers(wr->req);
	struct store_device	 d, old;
	const char		*v;

	memset(&d, 0, sizeof(d));
	if ((v = evhttp_find_header(h, "User-Agent")) != NULL)
		snprintf(d.user_agent, sizeof(d.user_agent), "%s", v);
	if ((v = evhttp_find_header(h, "X-Wap-Profile")) != NULL)
		snprintf(d.uaprof, sizeof(d.uaprof), "%s", v);
	if ((v = evhttp_find_header(h, "Accept")) != NULL)
		snprintf(d.accept, sizeof(d.accept), "%s", v);
	if (store_device_get(wr->w->store, msisdn, &old) == 0 &&
	    strcmp(old.user_agent, d.user_agent) == 0 &&
	    strcmp(old.uaprof, d.uaprof) == 0 &&
	    strcmp(old.accept, d.accept) == 0)
		return;
	if (store_device_put(wr->w->store, msisdn, &d) != 0)
		log_warnx("%" PRIu64 " wapd device-failed reason=\"%s\"",
		    wr->id, store_errmsg(wr->w->store));
}

/*
 * The trusted gateway's MSISDN header signs the user in (creating the
 * account the first time: the operator's gateway vouches for the
 * number). A session still carries the form token.
 */
static void
viewer_trusted_msisdn(struct wreq *wr, const char *value)
{
	struct wapd	*w = wr->w;
	struct store	*s = w->store;
	const char	*t;
	char		 msisdn[STORE_MSISDN_MAX];
	int64_t		 id;
	int		 rv;

	if (viewer_msisdn(value, msisdn, sizeof(msisdn)) == -1) {
		log_info("%" PRIu64 " wapd msisdn-header-bad", wr->id);
		return;
	}
	rv = store_user_by_msisdn(s, msisdn, &wr->user);
	if (rv == STORE_NOTFOUND) {
		if (store_user_add(s, msisdn, NULL, "", "", &id) != 0 ||
		    store_user_set_flags(s, id, 1, 0) != 0 ||
		    store_user_get(s, id, &wr->user) != 0) {
			log_warnx("%" PRIu64 " wapd user-add-failed "
			    "reason=\"%s\"", wr->id, store_errmsg(s));
			return;
		}
		log_info("%" PRIu64 " wapd user-added msisdn=%s via=header",
		    wr->id, msisdn);
	} else if (rv != 0)
		return;
	if (wr->user.blocked)
		return;
	/*
	 * The gateway proves the number, as an MO does: a PIN set by a
	 * sign-up nobody proved is void (store_user_proved()).
	 */
	if (!wr->user.verified && store_user_proved(s, msisdn) == 1)
		wr->user.verified = 1;
	/*
	 * An MMS client's fetch tells less about the phone than its
	 * browser (often no Accept at all), and mmsget.c reads the record
	 * the browser left: it does not overwrite it.
	 */
	if (strncmp(wr->path, "/mms/", 5) != 0)
		viewer_device(wr, msisdn);
	snprintf(wr->addr, sizeof(wr->addr), "%s", msisdn);
	wr->url_session = 1;
	t = evhttp_find_header(&wr->query, "s");
	if (t != NULL && page_token_ok(t) && store_session_get(s, t,
	    &wr->ses) == 0 && wr->ses.user == wr->user.id) {
		wr->signed_in = 1;
		return;
	}
	/*
	 * A bookmark without s= gets a new session: stored sessions are
	 * hashes, so an old one's token cannot be handed out again.
	 */
	if (viewer_session_new(s, wr->user.id, "wap", &wr->ses) == 0)
		wr->signed_in = 1;
}

/*
 * The trusted MSISDN header's value, only from a peer in
 * msisdn-header-allow (the operator's WAP gateway): anyone else who
 * reaches the port could name any number. NULL otherwise.
 */
const char *
viewer_msisdn_header(struct wreq *wr)
{
	struct wapd			*w = wr->w;
	struct evhttp_connection	*conn;
	const struct sockaddr		*sa;
	const char			*h;

	if (w->conf.wapd.msisdn_header[0] == '\0' ||
	    (h = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    w->conf.wapd.msisdn_header)) == NULL)
		return NULL;
	conn = evhttp_request_get_connection(wr->req);
	sa = conn != NULL ? evhttp_connection_get_addr(conn) : NULL;
	if (sa == NULL || !allow_match(&w->msisdn_allow, sa,
	    sizeof(struct sockaddr_storage))) {
		log_info("%" PRIu64 " wapd msisdn-header-refused addr=%s "
		    "reason=\"not in msisdn-header-allow\"", wr->id, wr->addr);
		return NULL;
	}
	return h;
}

void
viewer_identify(struct wreq *wr)
{
	struct wapd	*w = wr->w;
	const char	*t, *h;
	char		 buf[STORE_TOKEN_MAX + 8];

	if (http_cookie(wr, HTTP_FORM_COOKIE, buf, sizeof(buf)) != NULL &&
	    page_token_ok(buf))
		memcpy(wr->pre, buf, RAND_TOKEN_LEN + 1);
	if ((h = viewer_msisdn_header(wr)) != NULL) {
		viewer_trusted_msisdn(wr, h);
		if (wr->signed_in) {
			wr->by_header = 1;
			return;
		}
	}
	if ((t = http_cookie(wr, HTTP_COOKIE, buf, sizeof(buf))) != NULL &&
	    page_token_ok(t) && store_session_get(w->store, t,
	    &wr->ses) == 0 && strcmp(wr->ses.kind, "web") == 0)
		wr->url_session = 0;
	else if ((t = evhttp_find_header(&wr->query, "s")) != NULL &&
	    page_token_ok(t) && store_session_get(w->store, t,
	    &wr->ses) == 0 && strcmp(wr->ses.kind, "wap") == 0)
		wr->url_session = 1;
	else
		return;
	if (store_user_get(w->store, wr->ses.user, &wr->user) != 0 ||
	    wr->user.blocked)
		return;
	wr->signed_in = 1;
}

void
viewer_form_token(struct wreq *wr)
{
	if (wr->signed_in || wr->neg.markup != NEGOTIATE_HTML ||
	    wr->pre[0] != '\0')
		return;
	if (rand_token(wr->pre, sizeof(wr->pre)) == -1) {
		wr->pre[0] = '\0';
		return;
	}
	reply_cookie(wr, HTTP_FORM_COOKIE, wr->pre, -1);
}
