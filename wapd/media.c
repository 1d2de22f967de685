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
 * Media of livemail-wapd: message media by capability URL and character
 * previews, with their MIME types, strong ETags (If-None-Match, 304),
 * byte ranges for video players (RFC 7233: 206, 416) and Cache-Control.
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/buffer.h>
#include <event2/http.h>

#include "http.h"
#include "log.h"
#include "media.h"
#include "negotiate.h"
#include "pcache.h"
#include "photo.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "wbmp.h"

/* The file extensions of message media: store kind and MIME type. */
static const struct media_type {
	const char	*ext;
	const char	*kind;
	const char	*mime;
} media_types[] = {
	{ "gif", "gif", "image/gif" },
	{ "3gp", "3gp", "video/3gpp" },
	{ "mp4", "mp4", "video/mp4" },
	{ "wav", "wav", "audio/wav" },
	/* MPEG-4 ASCII FAP file (ISO/IEC 14496-2 Annex C): plain text. */
	{ "fap", "fap", "text/plain; charset=us-ascii" },
	{ "png", "png", "image/png" },
	{ "wbmp", "wbmp", "image/vnd.wap.wbmp" },
	/* livemail-fba(5): the 3D message's FAP stream and its speech. */
	{ "fba", "fba", "application/x-livemail-fba" },
	{ "ogg", "ogg", "audio/ogg; codecs=opus" },
	{ "m4a", "m4a", "audio/mp4" },
	/* RFC 4867 section 5: the speech of a GIF MMS. */
	{ "amr", "amr", "audio/amr" },
};

/* The hex digits of a model's address (render/job.c makes them). */
#define MEDIA_MODEL_HASH	32

static void
media_free_bytes(const void *data, size_t len, void *arg)
{
	(void)data;
	(void)len;
	free(arg);
}

/*
 * The media cache (wapd media-cache): bytes by their ETag, which is new
 * whenever they change, so a hit is always current; any host's wapd
 * serves from its own copy without reading the database's.
 */
static void
media_key(const struct store_media *md, char *key, size_t len)
{
	snprintf(key, len, "%s|%s", md->kind, md->etag);
}

static int
media_cached(struct wreq *wr, const struct store_media *md, int range,
    uint64_t first, uint64_t last)
{
	struct evbuffer	*body = evhttp_request_get_output_buffer(wr->req);
	const char	*bytes;
	char		 key[STORE_TOKEN_MAX + 24];
	size_t		 len;
	int		 status;

	media_key(md, key, sizeof(key));
	if ((bytes = pcache_get(wr->w->mcache, key, &len, &status)) == NULL ||
	    len != md->len)
		return -1;
	if (range)
		evbuffer_add(body, bytes + first, (size_t)(last - first + 1));
	else
		evbuffer_add(body, bytes, len);
	log_debug("%" PRIu64 " wapd media-cached bytes=%zu", wr->id, len);
	return 0;
}

static void
media_keep(struct wreq *wr, const struct store_media *md)
{
	char	key[STORE_TOKEN_MAX + 24];

	media_key(md, key, sizeof(key));
	(void)pcache_put(wr->w->mcache, key, 200, (const char *)md->bytes,
	    md->len);
}

/*
 * Send media kind of message (or of character) as mime. HEAD and a
 * matching If-None-Match never load the bytes.
 */
static void
media_send(struct wreq *wr, int64_t message, int64_t character,
    const char *kind, const char *mime, const char *cache)
{
	struct store		*s = wr->w->store;
	struct evkeyvalq	*in = evhttp_request_get_input_headers(wr->req);
	struct evkeyvalq	*out;
	struct evbuffer		*body;
	struct store_media	 md;
	const char		*inm, *range, *ifr;
	char			 etag[STORE_TOKEN_MAX + 4], buf[96];
	uint64_t		 first = 0, last = 0;
	enum negotiate_range_rv	 rr = NEGOTIATE_RANGE_NONE;
	int			 rv;

	out = evhttp_request_get_output_headers(wr->req);
	body = evhttp_request_get_output_buffer(wr->req);
	rv = store_media_stat(s, message, character, kind, &md);
	if (rv == STORE_NOTFOUND) {
		reply_notice(wr, 404, "There is no such file (yet).");
		return;
	}
	if (rv != 0) {
		log_warnx("%" PRIu64 " wapd media-failed reason=\"%s\"",
		    wr->id, store_errmsg(s));
		reply_error(wr, 500);
		return;
	}
	snprintf(etag, sizeof(etag), "\"%s\"", md.etag);
	evhttp_add_header(out, "ETag", etag);
	evhttp_add_header(out, "Cache-Control", cache);
	evhttp_add_header(out, "Accept-Ranges", "bytes");
	evhttp_add_header(out, "X-Content-Type-Options", "nosniff");
	if (wr->w->stopping)
		evhttp_add_header(out, "Connection", "close");
	if ((inm = evhttp_find_header(in, "If-None-Match")) != NULL &&
	    negotiate_etag_match(inm, strlen(inm), md.etag)) {
		reply_send(wr, 304);
		return;
	}
	evhttp_add_header(out, "Content-Type", mime);
	range = evhttp_find_header(in, "Range");
	ifr = evhttp_find_header(in, "If-Range");
	/* If-Range: the range only if the client's copy is this one. */
	if (range != NULL && (ifr == NULL || strcmp(ifr, etag) == 0))
		rr = negotiate_range(range, strlen(range), md.len, &first,
		    &last);
	if (rr == NEGOTIATE_RANGE_UNSATISFIABLE) {
		snprintf(buf, sizeof(buf), "bytes */%zu", md.len);
		evhttp_add_header(out, "Content-Range", buf);
		reply_send(wr, 416);
		return;
	}
	if (evhttp_request_get_command(wr->req) == EVHTTP_REQ_HEAD) {
		/* evhttp sends no body for HEAD; say how long it would be. */
		snprintf(buf, sizeof(buf), "%zu", rr == NEGOTIATE_RANGE_OK ?
		    (size_t)(last - first + 1) : md.len);
		evhttp_add_header(out, "Content-Length", buf);
	} else if (media_cached(wr, &md, rr == NEGOTIATE_RANGE_OK, first,
	    last) == 0)
		;
	else {
		store_media_free(&md);
		if (store_media_get(s, message, character, kind, &md) != 0) {
			reply_error(wr, 500);
			return;
		}
		media_keep(wr, &md);
		if (rr == NEGOTIATE_RANGE_OK)
			evbuffer_add_reference(body, md.bytes + first,
			    (size_t)(last - first + 1), media_free_bytes,
			    md.bytes);
		else
			evbuffer_add_reference(body, md.bytes, md.len,
			    media_free_bytes, md.bytes);
		md.bytes = NULL;
	}
	log_debug("%" PRIu64 " wapd media kind=%s bytes=%zu range=%d",
	    wr->id, kind, md.len, (int)rr);
	if (rr == NEGOTIATE_RANGE_OK) {
		snprintf(buf, sizeof(buf), "bytes %" PRIu64 "-%" PRIu64 "/%zu",
		    first, last, md.len);
		evhttp_add_header(out, "Content-Range", buf);
	}
	reply_send(wr, rr == NEGOTIATE_RANGE_OK ? 206 : 200);
}

static void
media_message(struct wreq *wr, const char *token, const char *ext)
{
	struct store_message	*m;
	int64_t			 id;
	size_t			 i;

	for (i = 0; i < sizeof(media_types) / sizeof(media_types[0]); i++)
		if (strcmp(media_types[i].ext, ext) == 0)
			break;
	if (i == sizeof(media_types) / sizeof(media_types[0])) {
		reply_notice(wr, 404, "There is no such file.");
		return;
	}
	if ((m = malloc(sizeof(*m))) == NULL) {
		reply_error(wr, 503);
		return;
	}
	/* The token is the capability: whoever has it may look. */
	if (store_message_get(wr->w->store, token, m) != 0 ||
	    reply_hidden(wr, m)) {
		free(m);
		reply_notice(wr, 404, "There is no such message.");
		return;
	}
	id = m->id;
	free(m);
	media_send(wr, id, 0, media_types[i].kind, media_types[i].mime,
	    "private, max-age=86400");
}

/*
 * The WBMP preview, made from the GIF one the first time it is asked for
 * (characters are made with preview.gif only): 0, or -1 (none to make
 * it from, or it could not be made; the 404 or the log says which).
 */
static int
media_preview_wbmp(struct store *s, int64_t character)
{
	struct store_media	md;
	struct image		im;
	uint8_t			*out = NULL;
	size_t			 len;
	char			 err[256];
	int			 rv;

	if (store_media_stat(s, 0, character, "preview-wbmp", &md) == 0)
		return 0;
	if (store_media_get(s, 0, character, "preview", &md) != 0)
		return -1;
	rv = photo_decode(md.bytes, md.len, &im, NULL, err, sizeof(err));
	store_media_free(&md);
	if (rv != PHOTO_OK) {
		log_warnx("wapd preview-wbmp character=%" PRId64 " reason=\"%s\"",
		    character, err);
		return -1;
	}
	rv = wbmp_encode(&im, 0, &out, &len, err, sizeof(err));
	image_free(&im);
	if (rv == -1) {
		log_warnx("wapd preview-wbmp character=%" PRId64 " reason=\"%s\"",
		    character, err);
		return -1;
	}
	rv = store_media_put(s, 0, character, "preview-wbmp",
	    "image/vnd.wap.wbmp", out, len);
	free(out);
	return rv == 0 ? 0 : -1;
}

static void
media_preview(struct wreq *wr, const char *arg, const char *ext)
{
	struct store_character	ch;
	int64_t			character = strtoll(arg, NULL, 10);
	int			wbmp = strstr(wr->path, ".wbmp") != NULL;

	(void)ext;

	/* Private characters are shown only to their owner. */
	if (store_character_get(wr->w->store, character, &ch) != 0 ||
	    (!ch.public && (!wr->signed_in || ch.owner != wr->user.id))) {
		reply_notice(wr, 404, "There is no such character.");
		return;
	}
	if (wbmp)
		(void)media_preview_wbmp(wr->w->store, character);
	media_send(wr, 0, character, wbmp ? "preview-wbmp" : "preview",
	    wbmp ? "image/vnd.wap.wbmp" : "image/gif", ch.public ?
	    "public, max-age=3600" : "private, max-age=3600");
}

/*
 * A character's glTF model at its content's hash, /g/HASH.glb: the same
 * bytes forever, so cached for a year and immutable, and no character
 * id in sight (a private one's included: the hash is the capability).
 */
static void
media_model(struct wreq *wr, const char *hash, const char *ext)
{
	struct store_media	md;
	int64_t			character;

	if (strlen(hash) != MEDIA_MODEL_HASH || strcmp(ext, "glb") != 0 ||
	    store_media_find(wr->w->store, "glb", hash, &character,
	    &md) != 0) {
		reply_notice(wr, 404, "There is no such model.");
		return;
	}
	media_send(wr, 0, character, "glb", "model/gltf-binary",
	    "public, max-age=31536000, immutable");
}

/* livemail-wapd(8), URLS: media and previews. */
const struct route media_routes[] = {
	{ ROUTE_GET, "/c/", ROUTE_ARG_ID, "/preview.gif", 0, media_preview },
	{ ROUTE_GET, "/c/", ROUTE_ARG_ID, "/preview.wbmp", 0,
	    media_preview },
	{ ROUTE_GET, "/m/", ROUTE_ARG_TOKEN, NULL, 0, media_message },
	{ ROUTE_GET, "/g/", ROUTE_ARG_HEX, NULL, 0, media_model },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
