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
 * The scripts of the web pages (wml/editor.js, wml/progress.js, the 3D
 * player wml/player.js and .css with its decoder wml/fba.js) and their
 * stylesheet wml/livemail.css, read
 * from the stylesheet folder at start and on SIGHUP and served from
 * memory with a strong ETag: wapd serves everything its pages use.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <sodium.h>

#include <event2/http.h>

#include "asset.h"
#include "file.h"
#include "http.h"
#include "negotiate.h"
#include "reply.h"
#include "route.h"

#define ASSET_MAX_BYTES		(256 * 1024)
#define ASSET_N			6

struct asset {
	char	*body;
	size_t	 len;
	char	 etag[40];
};

struct assets {
	struct asset	a[ASSET_N];
};

static const struct asset_file {
	const char	*path;		/* URL path, and the file's name */
	const char	*mime;
	int		 optional;	/* a 404 when the file is not there */
} asset_files[ASSET_N] = {
	{ "/editor.js", "text/javascript; charset=utf-8", 0 },
	{ "/progress.js", "text/javascript; charset=utf-8", 0 },
	{ "/fba.js", "text/javascript; charset=utf-8", 0 },
	/* The player comes with the page that opens it (wml/README). */
	{ "/player.js", "text/javascript; charset=utf-8", 1 },
	{ "/player.css", "text/css; charset=utf-8", 1 },
	/* The look of every HTML5 page (wml/livemail.css); they read without. */
	{ "/livemail.css", "text/css; charset=utf-8", 1 },
};

struct assets *
asset_load(const char *dir, char *err, size_t errlen)
{
	struct assets	*as;
	struct asset	*a;
	unsigned char	 h[16];
	char		 path[CONF_PATH + 32];
	int		 i;

	if ((as = calloc(1, sizeof(*as))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	for (i = 0; i < ASSET_N; i++) {
		a = &as->a[i];
		snprintf(path, sizeof(path), "%s%s", dir, asset_files[i].path);
		if (asset_files[i].optional && access(path, F_OK) == -1)
			continue;
		if (file_read(path, ASSET_MAX_BYTES, &a->body, &a->len, err,
		    errlen) == -1) {
			asset_free(as);
			return NULL;
		}
		/* The content's hash: the same bytes, the same ETag. */
		crypto_generichash(h, sizeof(h), (unsigned char *)a->body,
		    a->len, NULL, 0);
		a->etag[0] = '"';
		sodium_bin2hex(a->etag + 1, sizeof(a->etag) - 2, h, sizeof(h));
		strncat(a->etag, "\"", sizeof(a->etag) - strlen(a->etag) - 1);
	}
	return as;
}

void
asset_free(struct assets *as)
{
	int	i;

	if (as == NULL)
		return;
	for (i = 0; i < ASSET_N; i++)
		free(as->a[i].body);
	free(as);
}

static void
asset_get(struct wreq *wr, const char *arg, const char *ext)
{
	struct evkeyvalq	*in, *out;
	const struct asset	*a;
	const char		*inm;
	char			 bare[sizeof(a->etag)];
	int			 i;

	(void)arg;
	(void)ext;
	in = evhttp_request_get_input_headers(wr->req);
	out = evhttp_request_get_output_headers(wr->req);
	for (i = 0; i < ASSET_N; i++)
		if (strcmp(wr->path, asset_files[i].path) == 0)
			break;
	if (i == ASSET_N || wr->w->assets == NULL ||
	    wr->w->assets->a[i].body == NULL) {
		reply_notice(wr, 404, "There is no such page.");
		return;
	}
	a = &wr->w->assets->a[i];
	evhttp_add_header(out, "ETag", a->etag);
	/* negotiate_etag_match() wants the tag without its quotes. */
	if ((inm = evhttp_find_header(in, "If-None-Match")) != NULL) {
		snprintf(bare, sizeof(bare), "%.*s", (int)strlen(a->etag) - 2,
		    a->etag + 1);
		if (negotiate_etag_match(inm, strlen(inm), bare)) {
			reply_type(wr, 304, NULL, "no-cache", NULL, 0);
			return;
		}
	}
	reply_type(wr, 200, asset_files[i].mime, "no-cache", a->body,
	    a->len);
}

/* livemail-wapd(8), URLS: the scripts. */
const struct route asset_routes[] = {
	{ ROUTE_GET, "/editor.js", ROUTE_ARG_NONE, "", 0, asset_get },
	{ ROUTE_GET, "/progress.js", ROUTE_ARG_NONE, "", 0, asset_get },
	{ ROUTE_GET, "/fba.js", ROUTE_ARG_NONE, "", 0, asset_get },
	{ ROUTE_GET, "/player.js", ROUTE_ARG_NONE, "", 0, asset_get },
	{ ROUTE_GET, "/player.css", ROUTE_ARG_NONE, "", 0, asset_get },
	{ ROUTE_GET, "/livemail.css", ROUTE_ARG_NONE, "", 0, asset_get },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
