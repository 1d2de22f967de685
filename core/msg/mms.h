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
 * MMS encapsulation (WAP-209, MMS 1.0): m-notification-ind (sent by WAP
 * Push), m-retrieve-conf (what wapd serves the phone) and m-send-req
 * (MM1 to an MMSC), with a WSP multipart body (WAP-230 §8.5) and a
 * SMIL presentation. Encoders only, into a struct wbuf.
 */

#ifndef LM_MMS_H
#define LM_MMS_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "wbuf.h"

#define MMS_CONTENT_TYPE	"application/vnd.wap.mms-message"
#define MMS_VERSION_10		0x10	/* major << 4 | minor */

/* X-Mms-Message-Type values (WAP-209 §7, assigned numbers). */
#define MMS_M_SEND_REQ		0x80
#define MMS_M_NOTIFICATION_IND	0x82
#define MMS_M_RETRIEVE_CONF	0x84

/* One part of the body. */
struct mms_part {
	const char	*content_type;	/* "image/gif", "application/smil" */
	const char	*charset;	/* "utf-8" for text, else NULL */
	const char	*content_id;	/* "<smil>"; NULL for none */
	const char	*location;	/* "face.gif"; NULL for none */
	const uint8_t	*data;
	size_t		 len;
};

/* WAP-209 §6.2: tells the phone where to fetch the message. */
struct mms_notification {
	const char	*transaction_id;
	const char	*from;		/* "+447700900123/TYPE=PLMN"; NULL */
	const char	*subject;	/* NULL for none */
	uint32_t	 size;		/* X-Mms-Message-Size, octets */
	uint32_t	 expiry;	/* seconds from now */
	const char	*location;	/* the m-retrieve-conf's URL */
};

/* A message with its parts, for m-retrieve-conf and m-send-req. */
struct mms_message {
	const char		*transaction_id;	/* NULL: none */
	const char		*message_id;		/* NULL: none */
	time_t			 date;
	const char		*from;	/* NULL: insert-address-token */
	const char		*to;	/* "+447700900123/TYPE=PLMN" */
	const char		*subject;
	const struct mms_part	*parts;
	size_t			 nparts;
	const char		*start;	/* the SMIL's Content-ID, or NULL:
					 * multipart.mixed */
};

/*
 * Each encoder appends one PDU to out; -1 with err when a mandatory
 * field is missing or a string is not UTF-8.
 */
int	mms_notification_ind(const struct mms_notification *n,
	    struct wbuf *out, char *err, size_t errlen);
int	mms_retrieve_conf(const struct mms_message *m, struct wbuf *out,
	    char *err, size_t errlen);
int	mms_send_req(const struct mms_message *m, struct wbuf *out,
	    char *err, size_t errlen);

/*
 * A SMIL 1.0 presentation for one slide of dur_ms: the picture or video
 * (media, is_video) above the text (text_src, NULL for none), laid out
 * for a width x height screen.
 */
int	mms_smil(struct wbuf *out, const char *media, int is_video,
	    const char *text_src, unsigned dur_ms, unsigned width,
	    unsigned height, char *err, size_t errlen);

/*
 * The same with a sound played with the picture (audio_src, NULL for
 * none): the AMR speech of a GIF slide (OMA MMS SMIL, <audio> in the
 * slide's <par>).
 */
int	mms_smil_audio(struct wbuf *out, const char *media, int is_video,
	    const char *audio_src, const char *text_src, unsigned dur_ms,
	    unsigned width, unsigned height, char *err, size_t errlen);

#endif
