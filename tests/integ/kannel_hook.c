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
 * A stand-in for the gateway's Kannel hooks on evhttp, built on
 * gateway/kannel.c, for tests/integ/kannel_sms.sh: /kannel/mo answers
 * "You said: TEXT" (the MO "UCS" gets a UCS-2 reply, "EMPTY" none),
 * /kannel/dlr records reports, "send TO TEXT" on stdin sends an MT
 * through Kannel's sendsms with a receipt, and "push TO URL" a WAP Push
 * SI for URL as binary SMS. One JSON line per event on stdout.
 * Usage: kannel_hook PORT SENDSMS-URL
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/event.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "gsm.h"
#include "kannel.h"
#include "wbuf.h"
#include "wsp.h"

static struct event_base	*base;
static struct kannel_conf	 kconf;
static struct kannel_mo		 mo;
static int			 nsent;

/* A JSON string: UTF-8 as it is, quotes, backslashes, controls escaped. */
static void
json_str(const char *s)
{
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			printf("\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			printf("\\u%04x", (unsigned char)*s);
		else
			putchar(*s);
	}
}

static const char *
hdr(void *arg, const char *name)
{
	return evhttp_find_header(arg, name);
}

static void
on_mo(struct evhttp_request *req, void *arg)
{
	struct kannel_reply	 r;
	struct evbuffer		*in = evhttp_request_get_input_buffer(req);
	struct evbuffer		*out = evbuffer_new();
	const char		*query, *reply;
	char			 err[256], text[KANNEL_TEXT_MAX + 32];
	int			 rv;

	if (evhttp_request_get_command(req) == EVHTTP_REQ_POST)
		rv = kannel_mo_post(&mo, hdr,
		    evhttp_request_get_input_headers(req),
		    evbuffer_pullup(in, -1), evbuffer_get_length(in), err,
		    sizeof(err));
	else {
		query = evhttp_uri_get_query(
		    evhttp_request_get_evhttp_uri(req));
		rv = kannel_mo_query(&mo, query ? query : "", query ?
		    strlen(query) : 0, err, sizeof(err));
	}
	if (rv == -1) {
		printf("{\"event\":\"bad-mo\",\"reason\":\"");
		json_str(err);
		printf("\"}\n");
		fflush(stdout);
		evhttp_send_reply(req, 400, "Bad Request", NULL);
		evbuffer_free(out);
		return;
	}
	printf("{\"event\":\"mo\",\"from\":\"");
	json_str(mo.from);
	printf("\",\"to\":\"");
	json_str(mo.to);
	printf("\",\"smsc\":\"");
	json_str(mo.smsc);
	printf("\",\"coding\":%d,\"charset\":\"", mo.coding);
	json_str(mo.charset);
	printf("\",\"method\":\"%s\",\"text\":\"",
	    evhttp_request_get_command(req) == EVHTTP_REQ_POST ? "post" :
	    "get");
	json_str(mo.text);
	printf("\"}\n");
	fflush(stdout);
	if (strcmp(mo.text, "EMPTY") == 0)
		reply = "";
	else if (strcmp(mo.text, "UCS") == 0)
		reply = "R\xc3\xa9ponse \xc3\xa7" "a va \xf0\x9f\x98\x80";
	else {
		snprintf(text, sizeof(text), "You said: %s", mo.text);
		reply = text;
	}
	kannel_reply(reply, strlen(reply), &r, err, sizeof(err));
	evhttp_add_header(evhttp_request_get_output_headers(req),
	    "Content-Type", r.content_type);
	if (r.coding)
		evhttp_add_header(evhttp_request_get_output_headers(req),
		    "X-Kannel-Coding", r.coding);
	evbuffer_add(out, reply, strlen(reply));
	evhttp_send_reply(req, 200, "OK", out);
	evbuffer_free(out);
}

static void
on_dlr(struct evhttp_request *req, void *arg)
{
	struct kannel_dlr	 d;
	const char		*query;
	char			 err[256], secret[64];

	query = evhttp_uri_get_query(evhttp_request_get_evhttp_uri(req));
	if (kannel_dlr_parse(&d, query ? query : "", query ? strlen(query) :
	    0, err, sizeof(err)) == -1) {
		printf("{\"event\":\"bad-dlr\",\"reason\":\"");
		json_str(err);
		printf("\"}\n");
		evhttp_send_reply(req, 400, "Bad Request", NULL);
	} else {
		printf("{\"event\":\"dlr\",\"id\":\"");
		json_str(d.id);
		printf("\",\"type\":%d,\"name\":\"%s\",\"final\":%d,"
		    "\"to\":\"", d.type, kannel_dlr_name(d.type), d.final);
		json_str(d.to);
		printf("\",\"answer\":\"");
		json_str(d.answer);
		/* The secret= our dlr-url carries, as Kannel calls it. */
		if (query == NULL || kannel_secret(query, strlen(query), secret,
		    sizeof(secret)) == -1)
			snprintf(secret, sizeof(secret), "(none)");
		printf("\",\"secret\":\"");
		json_str(secret);
		printf("\"}\n");
		evhttp_send_reply(req, 200, "OK", NULL);
	}
	fflush(stdout);
}

static void
on_sent(struct evhttp_request *req, void *arg)
{
	char	*id = arg;

	printf("{\"event\":\"sent\",\"id\":\"%s\",\"status\":%d}\n", id,
	    req ? evhttp_request_get_response_code(req) : 0);
	fflush(stdout);
	free(id);
}

static void
send_mt(const char *to, const char *text, const char *url)
{
	struct evhttp_connection	*cn;
	struct evhttp_request		*req;
	struct kannel_mt		 mt;
	struct wsp_si			 si;
	struct gsm_part			 part;
	struct wbuf			 b, push;
	char				 path[KANNEL_URL_MAX], err[256];
	char				*id;

	if (asprintf(&id, "d%d", ++nsent) == -1)
		return;
	memset(&mt, 0, sizeof(mt));
	mt.from = "1234";
	mt.to = to;
	mt.text = text;
	mt.text_len = text ? strlen(text) : 0;
	mt.id = id;
	mt.want_receipt = 1;
	if (url) {
		/* An SI in one binary SMS to port 2948. */
		memset(&si, 0, sizeof(si));
		si.href = url;
		si.text = "A talking face for you";
		wbuf_init(&b);
		wbuf_init(&push);
		wsp_si_encode(&si, &b, err, sizeof(err));
		wsp_push_encode(&push, 1, WSP_CT_SIC, WSP_APP_WML_UA, b.data,
		    b.len);
		if (wsp_push_sms(push.data, push.len, 0, &part, 1, err,
		    sizeof(err)) != 1) {
			printf("{\"event\":\"error\",\"reason\":\"%s\"}\n",
			    err);
			free(id);
			return;
		}
		wbuf_free(&b);
		wbuf_free(&push);
		mt.udh = part.udh;
		mt.udh_len = part.udh_len;
		mt.data = part.data;
		mt.data_len = part.data_len;
	}
	if (kannel_sendsms_path(&kconf, &mt, path, sizeof(path), err,
	    sizeof(err)) == -1) {
		printf("{\"event\":\"error\",\"reason\":\"%s\"}\n", err);
		free(id);
		return;
	}
	cn = evhttp_connection_base_new(base, NULL, kconf.host,
	    (unsigned short)kconf.port);
	req = evhttp_request_new(on_sent, id);
	evhttp_add_header(evhttp_request_get_output_headers(req), "Host",
	    kconf.host);
	evhttp_make_request(cn, req, EVHTTP_REQ_GET, path);
	evhttp_connection_free_on_completion(cn);
}

static void
on_stdin(struct bufferevent *bev, void *arg)
{
	char	*line, *to, *text;
	size_t	 n;

	while ((line = evbuffer_readln(bufferevent_get_input(bev), &n,
	    EVBUFFER_EOL_LF)) != NULL) {
		if (strncmp(line, "send ", 5) == 0 &&
		    (to = strtok(line + 5, " ")) != NULL &&
		    (text = strtok(NULL, "")) != NULL)
			send_mt(to, text, NULL);
		else if (strncmp(line, "push ", 5) == 0 &&
		    (to = strtok(line + 5, " ")) != NULL &&
		    (text = strtok(NULL, "")) != NULL)
			send_mt(to, NULL, text);
		else if (strcmp(line, "quit") == 0)
			event_base_loopexit(base, NULL);
		free(line);
	}
}

static void
on_stdin_event(struct bufferevent *bev, short what, void *arg)
{
	event_base_loopexit(base, NULL);
}

int
main(int argc, char *argv[])
{
	struct evhttp		*http;
	struct bufferevent	*in;
	char			 err[256];

	if (argc != 3) {
		fprintf(stderr, "usage: kannel_hook PORT SENDSMS-URL\n");
		return 2;
	}
	if (kannel_url_parse(&kconf, argv[2], err, sizeof(err)) == -1) {
		fprintf(stderr, "kannel_hook: %s\n", err);
		return 2;
	}
	base = event_base_new();
	http = evhttp_new(base);
	evhttp_set_max_body_size(http, 64 * 1024);
	evhttp_set_allowed_methods(http, EVHTTP_REQ_GET | EVHTTP_REQ_POST);
	snprintf(kconf.dlr_url, sizeof(kconf.dlr_url),
	    "http://127.0.0.1:%s/kannel/dlr?secret=hook-s3cret", argv[1]);
	evhttp_set_cb(http, "/kannel/mo", on_mo, NULL);
	evhttp_set_cb(http, "/kannel/dlr", on_dlr, NULL);
	if (evhttp_bind_socket(http, "127.0.0.1",
	    (unsigned short)atoi(argv[1])) == -1) {
		fprintf(stderr, "kannel_hook: cannot listen on %s\n", argv[1]);
		return 1;
	}
	in = bufferevent_socket_new(base, 0, 0);
	bufferevent_setcb(in, on_stdin, NULL, on_stdin_event, NULL);
	bufferevent_enable(in, EV_READ);
	printf("{\"event\":\"listening\",\"port\":%s}\n", argv[1]);
	fflush(stdout);
	event_base_dispatch(base);
	bufferevent_free(in);
	evhttp_free(http);
	event_base_free(base);
	return 0;
}
