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
 * WAP Push: the WSP value encodings (WAP-230 §8.4), the connectionless
 * push PDU (WAP-230 §8.2.4), a Service Indication tokenised as WBXML
 * (WAP-167, WAP-192) and its carriage in binary SMS to WDP port 2948
 * (WDP over GSM SMS, WAP-259). Encoders only, into a struct wbuf.
 */

#ifndef LM_WSP_H
#define LM_WSP_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "gsm.h"
#include "wbuf.h"

#define WSP_PDU_PUSH		0x06	/* WAP-230 Table 34 */
#define WSP_PORT_PUSH		2948	/* WDP, connectionless push */
#define WSP_PORT_WAP		9200	/* the source port */

/* Well-known content types, WAP-230 Table 40 (assigned numbers). */
#define WSP_CT_TEXT_PLAIN	0x03
#define WSP_CT_MULTIPART_MIXED	0x23
#define WSP_CT_MULTIPART_RELATED 0x33
#define WSP_CT_IMAGE_GIF	0x1D
#define WSP_CT_SIC		0x2E	/* application/vnd.wap.sic */
#define WSP_CT_MMS		0x3E	/* application/vnd.wap.mms-message */

/* X-Wap-Application-Id values (WINA registry). */
#define WSP_APP_WML_UA		0x02	/* x-wap-application:wml.ua */
#define WSP_APP_MMS_UA		0x04	/* x-wap-application:mms.ua */

/* The IANA MIBenum of UTF-8, as WSP's Charset. */
#define WSP_CHARSET_UTF8	106

/* §8.1.2 uintvar: 7 bits an octet, the top bit set on all but the last. */
void	wsp_uintvar(struct wbuf *b, uint32_t v);

/* Value-length (§8.4.2.2): one octet up to 30, else 31 and a uintvar. */
void	wsp_value_length(struct wbuf *b, size_t n);

/* Short-integer (§8.4.2.1): v | 0x80, v < 128. */
void	wsp_short_int(struct wbuf *b, unsigned v);

/* Long-integer: Short-length then the octets, big-endian, no leading 0. */
void	wsp_long_int(struct wbuf *b, uint64_t v);

/* Integer-value: a Short-integer under 128, else a Long-integer. */
void	wsp_integer(struct wbuf *b, uint64_t v);

/* Text-string: the octets and a NUL; 0x7F first if the first >= 128. */
void	wsp_text(struct wbuf *b, const char *s);

/* Quoted-string: 0x22, the text and a NUL (Content-ID). */
void	wsp_quoted(struct wbuf *b, const char *s);

/*
 * Decode a uintvar at p; store it and the octets used. -1 when it runs
 * past len or past 32 bits. For the tests and any decoder.
 */
int	wsp_uintvar_decode(const uint8_t *p, size_t len, uint32_t *v,
	    size_t *used);

/* WAP-167 §5.2.1 action. */
enum wsp_si_action {
	WSP_SI_SIGNAL_MEDIUM,	/* the DTD's default */
	WSP_SI_SIGNAL_NONE,
	WSP_SI_SIGNAL_LOW,
	WSP_SI_SIGNAL_HIGH,
	WSP_SI_DELETE
};

struct wsp_si {
	const char		*href;		/* the message page */
	const char		*si_id;		/* NULL: href stands in */
	const char		*text;		/* shown to the user */
	time_t			 created;	/* 0: left out */
	time_t			 expires;	/* 0: left out */
	enum wsp_si_action	 action;
};

/*
 * The SI as WBXML 1.2 (public id 0x05, UTF-8, no string table), with
 * the tokens of WAP-167 §8.3 and dates as opaque BCD (§8.2.2). -1 with
 * err when href or text is missing or not UTF-8.
 */
int	wsp_si_encode(const struct wsp_si *si, struct wbuf *out, char *err,
	    size_t errlen);

/*
 * A connectionless WSP Push PDU (§8.2.4.1): transaction id tid, the
 * content type (a well-known code above), X-Wap-Application-Id app and
 * the body.
 */
void	wsp_push_encode(struct wbuf *out, uint8_t tid, unsigned content_type,
	    unsigned app, const uint8_t *body, size_t len);

/*
 * A push PDU as binary SMS to port 2948 from 9200: UDH 05 04 0B 84 23
 * F0, and a concatenation element with reference ref when one SMS is
 * not enough (TS 23.040 §9.2.3.24). Returns the parts, -1 with err.
 */
int	wsp_push_sms(const uint8_t *pdu, size_t len, unsigned ref,
	    struct gsm_part *parts, size_t maxparts, char *err, size_t errlen);

#endif
