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
 * GET /mms/TOKEN: the m-retrieve-conf (WAP-209 §6.3) that a phone fetches
 * from the Content-Location of the gateway's m-notification-ind: a SMIL
 * slide, the message's 3GP or GIF as the phone takes it, and its text.
 */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <event2/http.h>

#include "fap.h"
#include "http.h"
#include "log.h"
#include "mms.h"
#include "mmsget.h"
#include "negotiate.h"
#include "reply.h"
#include "route.h"
#include "store.h"
#include "wbuf.h"

/*
 * Bound of a whole PDU: 300 KB is the largest message class of the OMA
 * MMS conformance document (Video Rich), which phones of the time
 * promise to retrieve; a 10 s message of the renderer is well inside.
 */
#define MMSGET_MAX_BYTES	(300 * 1024)
#define MMSGET_OVERHEAD		1024	/* headers and SMIL at most */
#define MMSGET_RETRY_AFTER	"5"	/* seconds, while it renders */
#define MMSGET_DUR_DEFAULT	10000	/* ms, if the FAP is unreadable */
#define MMSGET_VIDEO_W		176	/* the renderer's 3GP: QCIF */
#define MMSGET_VIDEO_H		144
/* Bump when the PDU's layout changes: older copies then do not match. */
#define MMSGET_ETAG_VERSION	"2"	/* 2: a GIF slide has its AMR */

/* The slide's media: store kind, part type, its name in the SMIL. */
static const struct mmsget_media {
	const char	*kind;
	const char	*type;
	const char	*location;
	int		 video;
} mmsget_media[] = {
	{ "3gp", "video/3gpp", "face.3gp", 1 },
	{ "gif", "image/gif", "face.gif", 0 },
};

/*
 * Does an Accept header say the phone plays video/3gpp? 1 or 0 when it
 * names video/3gpp, video/any or image/gif (an MMS client lists what it
 * shows), -1 when it says nothing (absent, or only star/star).
 */
static int
mmsget_accept_video(const char *accept)
{
	enum negotiate_spec	sp;
	int			q;

	if (accept == NULL || *accept == '\0')
		return -1;
	q = negotiate_accept_type(accept, strlen(accept), "video/3gpp", &sp);
	if (sp >= NEGOTIATE_SPEC_TYPE)
		return q > 0;
	(void)negotiate_accept_type(accept, strlen(accept), "image/gif", &sp);
	return sp >= NEGOTIATE_SPEC_TYPE ? 0 : -1;
}

/*
 * Video or a picture for the phone that fetches: its Accept, else the
 * device wapd last saw for its number (the trusted MSISDN header, or
 * the recipient's: the notification went to the recipient's phone),
 * else a GIF, which every MMS phone shows (MMS conformance: GIF89a).
 */
static int
mmsget_wants_video(struct wreq *wr, const struct store_message *m,
    const char **why)
{
	struct evkeyvalq	*in = evhttp_request_get_input_headers(wr->req);
	struct store_device	 dev;
	const char		*msisdn = NULL;
	int			 v;

	if ((v = mmsget_accept_video(evhttp_find_header(in, "Accept"))) !=
	    -1) {
		*why = "accept";
		return v;
	}
	if (wr->by_header && wr->user.msisdn[0] != '\0')
		msisdn = wr->user.msisdn;
	else if (m->recipient[0] == '+')
		msisdn = m->recipient;
	if (msisdn != NULL && store_device_get(wr->w->store, msisdn,
	    &dev) == 0 && (v = mmsget_accept_video(dev.accept)) != -1) {
		*why = "device";
		return v;
	}
	*why = "default";
	return 0;
}

/* The slide's length from the message's FAP stream (frames / fps). */
static unsigned
mmsget_duration(struct wreq *wr, int64_t message)
{
	struct store_media	md;
	struct fap_stream	fs;
	char			err[256];
	double			ms;

	memset(&md, 0, sizeof(md));
	if (store_media_get(wr->w->store, message, 0, "fap", &md) != 0)
		return MMSGET_DUR_DEFAULT;
	if (fap_file_parse(md.bytes, md.len, &fs, err, sizeof(err)) == -1) {
		log_warnx("%" PRIu64 " wapd mms-fap-bad message=%" PRId64
		    " reason=\"%s\"", wr->id, message, err);
		store_media_free(&md);
		return MMSGET_DUR_DEFAULT;
	}
	ms = (double)fs.nframes * 1000.0 / fs.fps;
	fap_stream_free(&fs);
	store_media_free(&md);
	return ms >= 1 && ms < 3600000 ? (unsigned)(ms + 0.5) :
	    MMSGET_DUR_DEFAULT;
}

/* A GIF's logical screen (GIF89a §18), or the video's size. */
static void
mmsget_size(const struct mmsget_media *mm, const struct store_media *md,
    unsigned *w, unsigned *h)
{
	const uint8_t	*b = md->bytes;

	*w = MMSGET_VIDEO_W;
	*h = MMSGET_VIDEO_H;
	if (mm->video || md->len < 10 || memcmp(b, "GIF8", 4) != 0)
		return;
	if (b[6] | b[7])
		*w = (unsigned)b[6] | (unsigned)b[7] << 8;
	if (b[8] | b[9])
		*h = (unsigned)b[8] | (unsigned)b[9] << 8;
}

/* An MMS address (WAP-209 §7.2.9): a number as PLMN, e-mail as it is. */
static void
mmsget_address(const char *a, char *buf, size_t len)
{
	if (a[0] == '+')
		snprintf(buf, len, "%s/TYPE=PLMN", a);
	else
		snprintf(buf, len, "%s", a);
}

/*
 * Does the request prove it comes from the recipient's phone? Only the
 * trusted MSISDN header (wapd msisdn-header, set by the operator's WAP
 * gateway, which strips it from what phones send) naming the recipient.
 */
static int
mmsget_recipient(struct wreq *wr, const struct store_message *m)
{
	return wr->by_header && m->recipient[0] == '+' &&
	    strcmp(wr->user.msisdn, m->recipient) == 0;
}

/* The m-retrieve-conf of m with medium mm (bytes in md) into out. */
static int
mmsget_pdu(struct wreq *wr, const struct store_message *m,
    const struct mmsget_media *mm, const struct store_media *md,
    struct wbuf *out, char *err, size_t errlen)
{
	struct store_user	 u;
	struct store_character	 ch;
	struct mms_part		 parts[4];
	struct mms_message	 mms;
	struct store_media	 amr;
	struct wbuf		 smil;
	char			 from[STORE_MSISDN_MAX + 16];
	char			 to[STORE_ADDR_MAX + 16];
	char			 subject[STORE_NAME_MAX + 32];
	unsigned		 w, h;
	int			 have_from = 0, rv, mine, sound = 0;

	/*
	 * Numbers only for the recipient's own phone, as its operator's
	 * gateway vouches (livemail-wapd(8), MMS): the link alone proves
	 * nothing about who holds it.
	 */
	mine = mmsget_recipient(wr, m);
	if (mine && m->sender != 0 && store_user_get(wr->w->store, m->sender,
	    &u) == 0 && u.msisdn[0] != '\0') {
		mmsget_address(u.msisdn, from, sizeof(from));
		snprintf(subject, sizeof(subject), "LiveMail from %s",
		    u.msisdn);
		have_from = 1;
	} else if (store_character_get(wr->w->store, m->character,
	    &ch) == 0)
		snprintf(subject, sizeof(subject), "LiveMail from %s",
		    ch.name);
	else
		snprintf(subject, sizeof(subject), "LiveMail");
	mmsget_address(m->recipient, to, sizeof(to));
	mmsget_size(mm, md, &w, &h);
	/* A GIF is silent: its slide plays the 3GP's AMR speech, if it fits. */
	memset(&amr, 0, sizeof(amr));
	if (!mm->video && store_media_get(wr->w->store, m->id, 0, "amr",
	    &amr) == 0)
		sound = md->len + amr.len + strlen(m->text) +
		    MMSGET_OVERHEAD <= MMSGET_MAX_BYTES;
	wbuf_init(&smil);
	/* The text below the picture: a fifth more height for it. */
	if (mms_smil_audio(&smil, mm->location, mm->video, sound ?
	    "face.amr" : NULL, "text.txt", mmsget_duration(wr, m->id), w,
	    h + h / 5, err, errlen) == -1) {
		wbuf_free(&smil);
		store_media_free(&amr);
		return -1;
	}
	/* The SMIL first: the start parameter names it (RFC 2387). */
	parts[0] = (struct mms_part){ "application/smil", NULL, "<smil>",
	    "smil.xml", smil.data, smil.len };
	parts[1] = (struct mms_part){ mm->type, NULL, "<face>", mm->location,
	    md->bytes, md->len };
	parts[2] = (struct mms_part){ "text/plain", "utf-8", "<text>",
	    "text.txt", (const uint8_t *)m->text, strlen(m->text) };
	parts[3] = (struct mms_part){ "audio/amr", NULL, "<audio>",
	    "face.amr", amr.bytes, amr.len };
	mms = (struct mms_message){ .message_id = m->token,
	    .date = (time_t)m->created, .from = have_from ? from : NULL,
	    .to = mine &&
	    m->recipient[0] != '\0' ? to : NULL, .subject = subject,
	    .parts = parts, .nparts = sound ? 4 : 3, .start = "<smil>" };
	rv = mms_retrieve_conf(&mms, out, err, errlen);
	wbuf_free(&smil);
	store_media_free(&amr);
	return rv;
}

/* Not ready: 503 while it renders (come back), 410 once it failed. */
static void
mmsget_not_ready(struct wreq *wr, const struct store_message *m)
{
	struct evkeyvalq	*out;
	char			 text[STORE_REASON_MAX + 96];

	out = evhttp_request_get_output_headers(wr->req);

	if (m->state == STORE_MSG_FAILED) {
		snprintf(text, sizeof(text), "This message could not be made "
		    "and never will be: %s.", m->reason[0] != '\0' ?
		    m->reason : "the render failed");
		reply_notice(wr, 410, text);
		return;
	}
	snprintf(text, sizeof(text), "This message is still being made "
	    "(%s, %d%%); try again in a few seconds.", m->state ==
	    STORE_MSG_QUEUED ? "waiting" : "rendering", m->progress);
	evhttp_add_header(out, "Retry-After", MMSGET_RETRY_AFTER);
	reply_notice(wr, 503, text);
}

/*
 * The medium to send: the first of the phone's kinds that exists and
 * fits MMSGET_MAX_BYTES with the text. 0 with *mm and md stat'ed, 1
 * when none exists, 2 when all are too large (sizes in text), -1.
 */
static int
mmsget_pick(struct wreq *wr, const struct store_message *m, int video,
    const struct mmsget_media **mm, struct store_media *md, char *text,
    size_t textlen)
{
	size_t	i, found = 0, o = 0, need;
	int	rv;

	text[0] = '\0';
	for (i = video ? 0 : 1; i < sizeof(mmsget_media) /
	    sizeof(mmsget_media[0]); i++) {
		rv = store_media_stat(wr->w->store, m->id, 0,
		    mmsget_media[i].kind, md);
		if (rv == STORE_NOTFOUND)
			continue;
		if (rv != 0)
			return -1;
		found++;
		need = md->len + strlen(m->text) + MMSGET_OVERHEAD;
		if (need <= MMSGET_MAX_BYTES) {
			*mm = &mmsget_media[i];
			return 0;
		}
		if (o < textlen)
			o += (size_t)snprintf(text + o, textlen - o,
			    "%s%s %zu KB", o ? ", " : "", mmsget_media[i].kind,
			    (need + 1023) / 1024);
	}
	return found ? 2 : 1;
}

static void
mmsget_get(struct wreq *wr, const char *token, const char *ext)
{
	struct evkeyvalq		*in, *out;
	const struct mmsget_media	*mm = NULL;
	struct store_message		*m;
	struct store_media		 md;
	struct wbuf			 pdu;
	const char			*why, *inm, *hdr;
	char				 tag[STORE_TOKEN_MAX + 16];
	char				 etag[STORE_TOKEN_MAX + 20];
	char				 vary[96];
	char				 sizes[128], text[CONF_STR + 256];
	char				 err[256], len[32];
	int				 video, rv;

	(void)ext;
	in = evhttp_request_get_input_headers(wr->req);
	out = evhttp_request_get_output_headers(wr->req);
	/* The token is the capability, as for /m/TOKEN. */
	if ((m = reply_message(wr, token, "There is no such message.")) ==
	    NULL)
		return;
	if (m->state != STORE_MSG_READY) {
		mmsget_not_ready(wr, m);
		free(m);
		return;
	}
	video = mmsget_wants_video(wr, m, &why);
	memset(&md, 0, sizeof(md));
	rv = mmsget_pick(wr, m, video, &mm, &md, sizes, sizeof(sizes));
	if (rv != 0) {
		if (rv == 2)
			snprintf(text, sizeof(text), "This message is too "
			    "large for MMS (%s; at most %d KB). See it at "
			    "%s/m/%s",
			    sizes, MMSGET_MAX_BYTES / 1024, wr->w->base_url,
			    m->token);
		else
			snprintf(text, sizeof(text), "%s", rv == 1 ? "This "
			    "message has no picture to send." : "Please try "
			    "again later.");
		log_info("%" PRIu64 " wapd mms-refused message=%" PRId64
		    " status=%d video=%d sizes=\"%s\"", wr->id, m->id,
		    rv == 2 ? 413 : rv == 1 ? 404 : 500, video, sizes);
		free(m);
		reply_notice(wr, rv == 2 ? 413 : rv == 1 ? 404 : 500, text);
		return;
	}
	/* The PDU varies with the medium chosen: it is in the tag. */
	snprintf(tag, sizeof(tag), "mms%s-%s-%s%s", MMSGET_ETAG_VERSION,
	    mm->kind, md.etag, mmsget_recipient(wr, m) ? "-r" : "");
	snprintf(etag, sizeof(etag), "\"%s\"", tag);
	if ((hdr = wr->w->conf.wapd.msisdn_header)[0] != '\0')
		snprintf(vary, sizeof(vary), "Accept, %s", hdr);
	else
		snprintf(vary, sizeof(vary), "Accept");
	evhttp_add_header(out, "ETag", etag);
	evhttp_add_header(out, "Vary", vary);
	if ((inm = evhttp_find_header(in, "If-None-Match")) != NULL &&
	    negotiate_etag_match(inm, strlen(inm), tag)) {
		free(m);
		reply_type(wr, 304, NULL, "private, max-age=86400", NULL,
		    0);
		return;
	}
	if (store_media_get(wr->w->store, m->id, 0, mm->kind, &md) != 0) {
		log_warnx("%" PRIu64 " wapd mms-failed reason=\"%s\"", wr->id,
		    store_errmsg(wr->w->store));
		free(m);
		reply_notice(wr, 500, "Please try again later.");
		return;
	}
	wbuf_init(&pdu);
	rv = mmsget_pdu(wr, m, mm, &md, &pdu, err, sizeof(err));
	store_media_free(&md);
	if (rv == -1 || pdu.len > MMSGET_MAX_BYTES) {
		log_warnx("%" PRIu64 " wapd mms-failed message=%" PRId64
		    " bytes=%zu reason=\"%s\"", wr->id, m->id, pdu.len,
		    rv == -1 ? err : "over the bound");
		wbuf_free(&pdu);
		free(m);
		reply_notice(wr, 500, "Please try again later.");
		return;
	}
	log_info("%" PRIu64 " wapd mms-retrieved message=%" PRId64
	    " part=%s why=%s bytes=%zu", wr->id, m->id, mm->kind, why,
	    pdu.len);
	free(m);
	if (evhttp_request_get_command(wr->req) == EVHTTP_REQ_HEAD) {
		/* evhttp sends no body for HEAD; say how long it would be. */
		snprintf(len, sizeof(len), "%zu", pdu.len);
		evhttp_add_header(out, "Content-Length", len);
		reply_type(wr, 200, MMS_CONTENT_TYPE,
		    "private, max-age=86400", NULL, 0);
	} else
		reply_type(wr, 200, MMS_CONTENT_TYPE,
		    "private, max-age=86400", pdu.data, pdu.len);
	wbuf_free(&pdu);
}

/* livemail-wapd(8), URLS: the MMS retrieval. */
const struct route mmsget_routes[] = {
	{ ROUTE_GET, "/mms/", ROUTE_ARG_TOKEN, "", 0, mmsget_get },
	{ 0, NULL, ROUTE_ARG_NONE, NULL, 0, NULL }
};
