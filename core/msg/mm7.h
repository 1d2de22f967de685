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
 * MM7 (3GPP TS 23.140 §8.7, the VASP to MMSC interface): the SubmitReq
 * that hands a message to an operator's MMSC as SOAP 1.1 with MIME
 * attachments, and a parser for the MMSC's SubmitRsp or fault. No I/O.
 */

#ifndef LM_MM7_H
#define LM_MM7_H

#include <stddef.h>
#include <stdint.h>

#include "mms.h"
#include "wbuf.h"

/* SOAP 1.1 §4.1.2 envelope namespace. */
#define MM7_NS_SOAP_ENV	"http://schemas.xmlsoap.org/soap/envelope/"
/*
 * The MM7 schema namespaces all start with this; the default is the
 * REL-5-MM7-1-0 schema that came with 23.140 v5.3.0, hence MM7Version
 * 5.3.0 (what Mbuni's mmsbox and most MMSCs speak by default).
 */
#define MM7_NS_PREFIX \
	"http://www.3gpp.org/ftp/Specs/archive/23_series/23.140/schema/"
#define MM7_NS_DEFAULT	MM7_NS_PREFIX "REL-5-MM7-1-0"
#define MM7_VERSION_DEFAULT	"5.3.0"

/*
 * The HTTP request also needs "SOAPAction: """ (SOAP 1.1 §6.1.1: the
 * header is mandatory, MM7 gives it no value) and, at the MMSC's
 * wish, Basic authentication; the caller's HTTP client adds them.
 */
#define MM7_SOAP_ACTION	"\"\""

/* Content-IDs of the SOAP part (the start) and of the content part. */
#define MM7_SOAP_CID	"<soap-start>"
#define MM7_CONTENT_CID	"<mm7-content>"

/* Limits, checked before anything is written. */
#define MM7_ID_MAX	127	/* TransactionID, VASPID, VASID, ... */
#define MM7_SUBJECT_MAX	160	/* octets of UTF-8 */
#define MM7_PARTS_MAX	16
#define MM7_CONTENT_MAX	(4u * 1024 * 1024)	/* octets of all parts */
#define MM7_RSP_MAX	(64u * 1024)	/* an MMSC's answer */

struct mm7_submit {
	const char	*transaction_id;	/* SOAP Header TransactionID */
	const char	*vasp_id;	/* SenderIdentification/VASPID */
	const char	*vas_id;	/* .../VASID; NULL or "": none */
	const char	*sender;	/* our short code: SenderAddress/
					 * ShortCode */
	/*
	 * "+" and 1 to 15 digits (E.164). Recipients/To/Number gets the
	 * digits without the "+", the international form most MMSCs ask
	 * for (the schema's Number is a plain string); keep_plus keeps it.
	 */
	const char	*to;
	const char	*subject;	/* NULL: none */
	const char	*service_code;	/* NULL: none */
	int		 delivery_report;	/* DeliveryReport true/false */
	/*
	 * The SMIL (application/smil, from mms_smil()) first, then the
	 * media (image/gif or video/3gpp), then text/plain. A part with
	 * no content_id gets "<smil>" (the first) or "<partN>".
	 */
	const struct mms_part	*parts;
	size_t			 nparts;
	/* Added to the first API: */
	const char	*mm7_ns;	/* NULL: MM7_NS_DEFAULT */
	const char	*mm7_version;	/* NULL: MM7_VERSION_DEFAULT */
	int		 keep_plus;	/* Number as "+4477..." */
};

/*
 * Append the whole HTTP request body to out and write the value of its
 * Content-Type header into ctype:
 *   multipart/related; boundary="..."; type="text/xml";
 *       start="<soap-start>"
 *     text/xml: the SOAP 1.1 Envelope, Header/TransactionID with
 *       mustUnderstand="1", Body/SubmitReq with MM7Version,
 *       SenderIdentification, Recipients, ServiceCode, DeliveryReport,
 *       Subject and Content href="cid:mm7-content"
 *     multipart/related; type="application/smil"; start=<the SMIL's id>,
 *       Content-ID <mm7-content>: the parts in their order
 * Media and anything not text go base64 (RFC 2045 §6.8, 76 columns):
 * every MMSC takes that, while Content-Transfer-Encoding: binary is
 * refused by some. Text parts (and the SMIL) go 7bit or 8bit when they
 * keep to RFC 2045 §2.7-2.8 (no NUL, CRLF line ends, lines of at most
 * 998 octets), base64 otherwise. The boundaries are derived from the
 * transaction id and the media and checked against the text, so the
 * same message gives the same bytes. Text is escaped for XML (&, <, >).
 * -1 with the reason in err, out as it was (but for out of memory): a
 * missing field, a field over its limit, bad UTF-8, a control
 * character or one XML 1.0 does not allow (§2.2), a malformed number,
 * charset, Content-ID or Content-Location, a first part that is not
 * the SMIL, a part declared UTF-8 that is not, ctype too small.
 */
int	mm7_submit_req(const struct mm7_submit *s, struct wbuf *out,
	    char *ctype, size_t ctypelen, char *err, size_t errlen);

struct mm7_submit_rsp {
	int	status_code;		/* Status/StatusCode */
	char	status_text[256];	/* Status/StatusText, or faultstring */
	char	message_id[128];	/* MessageID; "" when none */
	char	transaction_id[128];	/* Header/TransactionID; "" if none */
	int	fault;			/* 1: a SOAP Fault or RSErrorRsp */
};

/*
 * Parse the MMSC's answer to a SubmitReq (the HTTP body, at most
 * MM7_RSP_MAX octets; a fault comes with HTTP 500, SOAP 1.1 §6.2, so
 * give that body too; a body that is not SOAP, say a 401 or 503 page,
 * is malformed and the HTTP status has to decide): a SubmitRsp, a SOAP
 * Fault (with an RSErrorRsp or VASPErrorRsp in its detail, or none), or
 * an RSErrorRsp in the Body; as XML, or as the first part of a
 * multipart body. MM7 elements may be in any MM7_NS_PREFIX namespace or
 * in none. A Fault with no usable MM7 status gets 2000 (faultcode
 * Client) or 3000 (Server, or anything else). A success with no
 * MessageID is still a success (message_id ""): refusing it would only
 * send the message twice. libxml2 with no network, no DTD (SOAP 1.1
 * §3 forbids one; it is refused before any entity is declared) and no
 * entity expansion. -1 with the reason in err on anything malformed, r
 * zeroed.
 */
int	mm7_submit_rsp_parse(const void *buf, size_t len,
	    struct mm7_submit_rsp *r, char *err, size_t errlen);

enum mm7_class {
	MM7_OK,		/* 1xxx: accepted */
	MM7_TEMPFAIL,	/* try again later */
	MM7_PERMFAIL	/* the same request will fail again */
};

/*
 * What a StatusCode means for the delivery queue (23.140 §8.7.1 and its
 * table of MM7 request status codes): 1xxx success; 2xxx client errors
 * are permanent; 3000 Server Error is temporary, 3001-3004 (not
 * possible, rejected, multiple addresses or application addressing
 * not supported) permanent; in 4xxx, 4000, 4005 and 4006 (general
 * service error, service error, service unavailable) are temporary and
 * 4001-4004, 4007, 4008 (identification, version, operation,
 * validation, service or application denied) permanent. Other codes:
 * by class, 2xxx permanent, anything else temporary.
 */
enum mm7_class	mm7_status_class(int code);

/* The status text 23.140 gives a code ("Validation error"), or NULL. */
const char	*mm7_status_name(int code);

/*
 * MM7 DeliveryReportReq (23.140 §8.7.5): the MMSC tells the VASP what
 * became of a message it submitted with DeliveryReport true. Strings
 * are trimmed UTF-8 with control characters made spaces.
 */
struct mm7_report {
	char	transaction_id[128];	/* SOAP Header TransactionID */
	char	message_id[128];	/* MessageID of the SubmitRsp it
					 * reports on */
	char	recipient[128];		/* Recipient/Number (or
					 * RFC2822Address/ShortCode), as
					 * given */
	char	sender[128];		/* Sender/...; "" when absent */
	/*
	 * MMStatus in the schema's spelling (mmDeliveryStatusType, read
	 * without regard to case): Retrieved, Rejected, Expired, Deferred,
	 * Indeterminate, Forwarded, Unrecognised, DeliveryConditionNotMet.
	 */
	char	status[32];
	char	status_text[256];	/* StatusText if any */
	long	date;			/* Date (xs:dateTime) as Unix time,
					 * 0 when absent */
	/*
	 * final: no later report will follow. Everything but Deferred
	 * (the phone put off the download and may still fetch it).
	 * Indeterminate is final: the MMSC says it cannot learn more
	 * (the phone sends no reports, or the message left its network).
	 */
	int	final;
	/*
	 * delivered: the recipient has the message. Retrieved, and
	 * Forwarded (the recipient sent it on without fetching it: it
	 * reached them and they acted on it; nothing to retry).
	 */
	int	delivered;
	/* Added to the first API: what mm7_report_rsp() should echo. */
	char	mm7_ns[256];		/* the request's MM7 namespace, "" if
					 * it used none */
	char	mm7_version[16];	/* its MM7Version */
};

/*
 * Parse a DeliveryReportReq (23.140 §8.7.5, the REL-5/REL-6 schemas):
 * the HTTP body (at most MM7_RSP_MAX octets) with the value of its
 * Content-Type header: text/xml (application/xml, and NULL or "" for
 * no header, are taken alike), or multipart/related whose start part
 * (the first part when there is no start parameter) is the SOAP
 * envelope as text/xml in 7bit, 8bit or binary. The Header must hold
 * a TransactionID, the Body a DeliveryReportReq with a MessageID, a
 * Recipient address and a known MMStatus; a Date, when there, must
 * be an xs:dateTime (YYYY-MM-DDThh:mm:ss[.s][Z|+hh:mm]; no zone is
 * taken as UTC).
 * MM7 elements may be in any MM7_NS_PREFIX namespace or in none.
 * libxml2 with no network, no DTD and no entity expansion, as
 * mm7_submit_rsp_parse(). -1 with the reason in err on anything
 * malformed or not a DeliveryReportReq; r is then zeroed but for
 * transaction_id and mm7_ns, kept when they could be read, so that the
 * 4004 answer can carry them.
 */
int	mm7_report_parse(const void *buf, size_t len,
	    const char *content_type, struct mm7_report *r, char *err,
	    size_t errlen);

/*
 * Append the answer to a DeliveryReportReq to out: a SOAP 1.1 envelope
 * (text/xml; charset="utf-8", HTTP 200) with Header/TransactionID
 * (mustUnderstand="1"; no Header when transaction_id is NULL or "",
 * the request had none we could read) and Body/DeliveryReportRsp with
 * MM7Version (5.3.0 for a REL-5 namespace, 6.8.0 for REL-6 and later)
 * and Status/StatusCode status_code (1000 to 4999) with StatusText:
 * status_text, or mm7_status_name(), or none. mm7_ns NULL or "":
 * MM7_NS_DEFAULT. A refusal stays a DeliveryReportRsp with its code
 * (4004 Validation error), not a SOAP Fault: the MMSC only needs to
 * know the report was not taken. -1 with the reason in err, out as it
 * was: a transaction id or text XML cannot carry, a bad namespace or
 * code, out of memory.
 */
int	mm7_report_rsp(const char *transaction_id, const char *mm7_ns,
	    int status_code, const char *status_text, struct wbuf *out,
	    char *err, size_t errlen);

/*
 * DeliverReq (23.140 §8.7.3, MM7_deliver.REQ): a phone's MMS to our
 * short code, SOAP with attachments (multipart/related, the SOAP part
 * first or named by start=, its Content href="cid:..." naming the
 * message's part: one image, or a multipart/mixed or related of at most
 * MM7_PARTS_MAX parts). The first image/jpeg, image/png, image/gif or
 * image/bmp part of at most photo_max octets (binary, 8bit or base64)
 * is decoded into photo (malloc'd; NULL when the message has none).
 */
#define MM7_DELIVER_MAX	(MM7_CONTENT_MAX + 64u * 1024)	/* a request */

struct mm7_deliver {
	char	transaction_id[128];	/* SOAP Header TransactionID */
	char	mm7_ns[256];		/* to echo, "" if none */
	char	sender[128];		/* Sender/Number (or RFC2822Address,
					 * ShortCode), as given */
	char	recipient[128];		/* Recipients/To/..., "" if none */
	char	linked_id[128];		/* LinkedID, "" if none */
	char	subject[MM7_SUBJECT_MAX + 1];	/* "" if none */
	int	nparts;			/* media parts of the message */
	char	photo_type[64];		/* the image's, "" when none */
	uint8_t	*photo;			/* malloc'd, NULL when none */
	size_t	 photo_len;
};

/*
 * 0 with d filled (free d->photo), or -1 with err: the transaction and
 * namespace are kept in d when they were read, for the answer's 4004.
 * A message whose parts hold no image parses: d->photo is NULL.
 * -2: the image is over photo_max octets (d->photo NULL, d->nparts set).
 */
int	mm7_deliver_parse(const void *buf, size_t len,
	    const char *content_type, size_t photo_max, struct mm7_deliver *d,
	    char *err, size_t errlen);

/* DeliverRsp (23.140 §8.7.3) for a DeliverReq, as mm7_report_rsp. */
int	mm7_deliver_rsp(const char *transaction_id, const char *mm7_ns,
	    int status_code, const char *status_text, struct wbuf *out,
	    char *err, size_t errlen);

#endif
