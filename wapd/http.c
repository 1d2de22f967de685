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
 * What livemail-wapd reads of a request: its parameters, its cookies
 * (RFC 6265 §5.4) and its urlencoded form body.
 */

#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <event2/buffer.h>
#include <event2/http.h>
#include <event2/keyvalq_struct.h>

#include "http.h"
#include "negotiate.h"

void
http_free(struct wreq *wr)
{
	evhttp_clear_headers(&wr->query);
	evhttp_clear_headers(&wr->form);
	free(wr->a_msg);
	explicit_bzero(wr->a_secret, sizeof(wr->a_secret));
	free(wr);
}

const char *
http_param(struct wreq *wr, const char *name)
{
	const char	*v;

	if ((v = evhttp_find_header(&wr->form, name)) != NULL)
		return v;
	return evhttp_find_header(&wr->query, name);
}

long long
http_int(struct wreq *wr, const char *name, long long def, long long max)
{
	const char	*v = http_param(wr, name);
	long long	 n = 0;

	if (v == NULL || *v == '\0' || strlen(v) > 18)
		return def;
	for (; *v != '\0'; v++) {
		if (!isdigit((unsigned char)*v))
			return def;
		n = n * 10 + (*v - '0');
	}
	return n > max ? def : n;
}

const char *
http_cookie(struct wreq *wr, const char *name, char *buf, size_t len)
{
	const char	*h, *p, *end;
	size_t		 nlen = strlen(name), vlen;

	h = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    "Cookie");
	if (h == NULL || strlen(h) > NEGOTIATE_HEADER_MAX)
		return NULL;
	for (p = h; *p != '\0'; p = *end ? end + 1 : end) {
		while (*p == ' ' || *p == '\t')
			p++;
		if ((end = strchr(p, ';')) == NULL)
			end = p + strlen(p);
		if ((size_t)(end - p) > nlen && strncmp(p, name, nlen) == 0 &&
		    p[nlen] == '=') {
			vlen = (size_t)(end - p) - nlen - 1;
			if (vlen >= len)
				return NULL;
			memcpy(buf, p + nlen + 1, vlen);
			buf[vlen] = '\0';
			return buf;
		}
	}
	return NULL;
}

/* Name the first field whose value decodes with a NUL in it. */
static void
http_form_nul(struct wreq *wr, char *body)
{
	char	*pair, *last = NULL, *eq, *v;
	size_t	 n;

	for (pair = strtok_r(body, "&", &last); pair != NULL;
	    pair = strtok_r(NULL, "&", &last)) {
		if ((eq = strchr(pair, '=')) == NULL)
			continue;
		*eq = '\0';
		if ((v = evhttp_uridecode(eq + 1, 1, &n)) == NULL)
			continue;
		if (memchr(v, '\0', n) != NULL && wr->form_nul[0] == '\0')
			snprintf(wr->form_nul, sizeof(wr->form_nul), "%s",
			    pair);
		free(v);
	}
}

int
http_form(struct wreq *wr, const char **why)
{
	struct evbuffer	*in = evhttp_request_get_input_buffer(wr->req);
	const char	*ct;
	size_t		 len = evbuffer_get_length(in);
	char		*body;
	int		 rv;

	ct = evhttp_find_header(evhttp_request_get_input_headers(wr->req),
	    "Content-Type");
	*why = NULL;
	if (len > HTTP_FORM_MAX) {
		*why = "That is too long.";
		return 413;
	}
	if (len > 0 && ct != NULL && strncasecmp(ct,
	    "application/x-www-form-urlencoded", 33) != 0) {
		*why = "Forms only.";
		return 415;
	}
	if ((body = malloc(len + 1)) == NULL) {
		*why = "out of memory";
		return 500;
	}
	evbuffer_copyout(in, body, len);
	body[len] = '\0';
	rv = strlen(body) != len || evhttp_parse_query_str(body,
	    &wr->form) == -1;
	if (!rv)
		http_form_nul(wr, body);
	free(body);
	if (rv) {
		*why = "The form did not arrive whole.";
		return 400;
	}
	return 0;
}
