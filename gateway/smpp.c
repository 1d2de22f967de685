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
 * The SMPP 3.4 ESME session: links to the SMSC as explicit state
 * machines, a window of submits keyed by sequence number, rate limit,
 * backoff, receipts and MOs; and the I/O-free helpers it is built on.
 */

#include <sys/queue.h>
#include <sys/socket.h>

#include <netinet/in.h>
#include <netinet/tcp.h>

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include <event2/buffer.h>
#include <event2/bufferevent.h>
#include <event2/dns.h>
#include <event2/event.h>

#include "clock.h"
#include "err.h"
#include "gsm.h"
#include "log.h"
#include "smpp.h"
#include "smpp_pdu.h"
#include "url.h"

#define SMPP_DUP_MAX		4096	/* MO keys remembered */
#define SMPP_DISCARD_MAX	(1024 * 1024)	/* oversized PDUs we skip */
#define SMPP_READ_HIGH		(4 * SMPP_PDU_MAX)
#define SMPP_SEQ_MAX		0x7FFFFFFFu	/* sequence_number's top */


static int
smpp_digits(const char *s)
{
	if (*s == '\0')
		return 0;
	for (; *s; s++)
		if (!isdigit((unsigned char)*s))
			return 0;
	return 1;
}

/* Copy without overflow; 0 if it fitted. */
static int
smpp_copy(char *dst, size_t dstsz, const char *src)
{
	size_t	n = strlen(src);

	if (n >= dstsz)
		return -1;
	memcpy(dst, src, n + 1);
	return 0;
}

void
smpp_conf_defaults(struct smpp_conf *c)
{
	memset(c, 0, sizeof(*c));
	c->port = SMPP_PORT;
	c->bind = SMPP_BIND_TRX;
	c->window = SMPP_WINDOW_DEFAULT;
	c->max_queue = SMPP_QUEUE_DEFAULT;
	c->enquire_ms = 30000;
	c->response_ms = 10000;
	c->reconnect_min_ms = 1000;
	c->reconnect_max_ms = 60000;
	c->throttle_ms = 1000;
	c->throttle_max_ms = 30000;
	c->dup_window = 120;
	c->reasm_timeout = 300;
	c->source_npi = SMPP_NPI_UNKNOWN;
}

/* %-decode n octets of s into out; no NULs, no control octets. */
static int
smpp_pct(const char *s, size_t n, char *out, size_t outsz)
{
	size_t		i, k = 0;
	unsigned	v;

	for (i = 0; i < n; i++) {
		if (s[i] == '%') {
			if (n - i < 3 || !isxdigit((unsigned char)s[i + 1]) ||
			    !isxdigit((unsigned char)s[i + 2]))
				return -1;
			sscanf(s + i + 1, "%2x", &v);
			i += 2;
		} else
			v = (unsigned char)s[i];
		if (v < 0x20 || v == 0x7F || k + 1 >= outsz)
			return -1;
		out[k++] = (char)v;
	}
	out[k] = '\0';
	return 0;
}

static void
smpp_source_ton(struct smpp_conf *c)
{
	size_t	n = strlen(c->source);

	if (c->source[0] == '+' && smpp_digits(c->source + 1)) {
		c->source_ton = SMPP_TON_INTERNATIONAL;
		c->source_npi = SMPP_NPI_E164;
		memmove(c->source, c->source + 1, n);
	} else if (smpp_digits(c->source) && n <= 8) {
		c->source_ton = SMPP_TON_NETWORK;
		c->source_npi = SMPP_NPI_UNKNOWN;
	} else if (smpp_digits(c->source)) {
		c->source_ton = SMPP_TON_INTERNATIONAL;
		c->source_npi = SMPP_NPI_E164;
	} else {
		c->source_ton = SMPP_TON_ALPHANUMERIC;
		c->source_npi = SMPP_NPI_UNKNOWN;
	}
}

static int
smpp_url_int(const char *v, int lo, int hi, int *out)
{
	char	*end;
	long	 n;

	if (!smpp_digits(v))
		return -1;
	errno = 0;
	n = strtol(v, &end, 10);
	if (errno || *end || n < lo || n > hi)
		return -1;
	*out = (int)n;
	return 0;
}

/* One key=value of the query. */
static int
smpp_url_param(struct smpp_conf *c, const char *key, const char *v,
    unsigned *seen, char *err, size_t errlen)
{
	static const char	*keys[] = {
		"source", "system_type", "bind", "tps", "window", "country",
		"address_range"
	};
	size_t			 i;

	for (i = 0; i < sizeof(keys) / sizeof(keys[0]); i++)
		if (strcmp(key, keys[i]) == 0)
			break;
	if (i == sizeof(keys) / sizeof(keys[0]))
		return err_set(err, errlen, "unknown parameter \"%s\"", key);
	if (*seen & (1u << i))
		return err_set(err, errlen, "%s given twice", key);
	*seen |= 1u << i;
	switch (i) {
	case 0:
		if (*v == '\0' || smpp_copy(c->source, sizeof(c->source), v))
			return err_set(err, errlen, "source must be 1 to 20 "
			    "characters");
		break;
	case 1:
		if (smpp_copy(c->system_type, sizeof(c->system_type), v)) {
			err_set(err, errlen, "system_type over 12 characters");
			return -1;
		}
		break;
	case 2:
		if (strcmp(v, "trx") == 0)
			c->bind = SMPP_BIND_TRX;
		else if (strcmp(v, "txrx") == 0)
			c->bind = SMPP_BIND_TXRX;
		else {
			return err_set(err, errlen, "bind must be trx or txrx");
		}
		break;
	case 3:
		if (smpp_url_int(v, 0, 100000, &c->tps))
			return err_set(err, errlen, "tps must be 0 to 100000");
		break;
	case 4:
		if (smpp_url_int(v, 1, SMPP_WINDOW_MAX, &c->window))
			return err_set(err, errlen, "window must be 1 to %d",
			    SMPP_WINDOW_MAX);
		break;
	case 5:
		if (!smpp_digits(v) || strlen(v) > 3 || v[0] == '0')
			return err_set(err, errlen, "country must be an E.164 "
			    "country code");
		smpp_copy(c->country_code, sizeof(c->country_code), v);
		break;
	case 6:
		if (smpp_copy(c->address_range, sizeof(c->address_range), v))
			return err_set(err, errlen, "address_range over 40 "
			    "characters");
		break;
	}
	return 0;
}

/* SYSTEM_ID:PASSWORD, each %-decoded (SMPP 3.4 §5.2.1, §5.2.2). */
static int
smpp_url_userinfo(struct smpp_conf *c, const struct url *u, char *err,
    size_t errlen)
{
	const char	*ui = u->userinfo, *colon;

	if (!u->has_userinfo || (colon = strchr(ui, ':')) == NULL)
		return err_set(err, errlen, "no SYSTEM_ID:PASSWORD@ before the "
		    "host");
	if (colon == ui || smpp_pct(ui, (size_t)(colon - ui), c->system_id,
	    sizeof(c->system_id)))
		return err_set(err, errlen, "system_id must be 1 to 15 "
		    "characters");
	if (smpp_pct(colon + 1, strlen(colon + 1), c->password,
	    sizeof(c->password)))
		return err_set(err, errlen, "password over 8 characters");
	return 0;
}

/* The query's KEY=VALUE&... (smpp_url_param() knows the keys). */
static int
smpp_url_query(struct smpp_conf *c, const char *p, char *err,
    size_t errlen)
{
	const char	*end, *q;
	char		 key[32], val[256];
	unsigned	 seen = 0;

	for (; *p; p = *end ? end + 1 : end) {
		end = p + strcspn(p, "&");
		q = memchr(p, '=', (size_t)(end - p));
		if (q == NULL || q == p || smpp_pct(p, (size_t)(q - p), key,
		    sizeof(key)))
			return err_set(err, errlen, "bad parameter \"%.*s\"",
			    (int)(end - p), p);
		if (smpp_pct(q + 1, (size_t)(end - q - 1), val, sizeof(val)))
			return err_set(err, errlen, "bad value of %s", key);
		if (smpp_url_param(c, key, val, &seen, err, errlen) == -1)
			return -1;
	}
	if (!(seen & 1))
		return err_set(err, errlen, "no source=SHORTCODE");
	return 0;
}

int
smpp_url_parse(struct smpp_conf *c, const char *url, char *err,
    size_t errlen)
{
	struct url	 u;
	char		 why[128];
	const char	*h;

	if (strlen(url) > SMPP_URL_MAX)
		return err_set(err, errlen, "URL longer than %d", SMPP_URL_MAX);
	if (strncasecmp(url, "smpp://", 7) != 0)
		return err_set(err, errlen, "not an smpp:// URL");
	if (url_parse(url, &u, why, sizeof(why)) == -1)
		return err_set(err, errlen, "%s", u.bad == URL_BAD_USERINFO ?
		    "bad system_id or password" : why);
	if (smpp_url_userinfo(c, &u, err, errlen) == -1)
		return -1;
	if (u.host[0] == '\0')
		return err_set(err, errlen, "no host");
	if (snprintf(c->host, sizeof(c->host), "%s", u.host) >=
	    (int)sizeof(c->host))
		return err_set(err, errlen, "no host");
	for (h = c->host; *h; h++)
		if (!isalnum((unsigned char)*h) && strchr(".-:_", *h) == NULL)
			return err_set(err, errlen, "bad host \"%s\"", c->host);
	if (u.port != -1 && (u.port < 1 || u.port > 65535))
		return err_set(err, errlen, "bad port \"%d\"", u.port);
	if (u.port != -1)
		c->port = u.port;
	if (strcmp(u.path, "") != 0 && strcmp(u.path, "/") != 0)
		return err_set(err, errlen, "a path is not allowed");
	if (!u.has_query)
		return err_set(err, errlen, "no ?source=SHORTCODE");
	if (smpp_url_query(c, u.query, err, errlen) == -1)
		return -1;
	smpp_source_ton(c);
	return 0;
}

/* "+" and 7 to 15 digits, the first not 0 (ITU-T E.164). */
static int
smpp_e164_ok(const char *digits)
{
	size_t	n = strlen(digits);

	return smpp_digits(digits) && n >= 7 && n <= 15 && digits[0] != '0';
}

int
smpp_addr_e164(const char *addr, int ton, int npi, const char *cc,
    char *out, size_t outsz)
{
	char		 d[SMPP_ADDR_MAX + 8];
	const char	*a = addr;
	int		 intl = 0, natl = 0;

	if (npi != SMPP_NPI_E164 && npi != SMPP_NPI_UNKNOWN)
		goto keep;
	if (ton == SMPP_TON_INTERNATIONAL || ton == SMPP_TON_UNKNOWN) {
		if (a[0] == '+') {
			a++;
			intl = 1;
		} else if (a[0] == '0' && a[1] == '0') {
			a += 2;
			intl = 1;
		} else if (ton == SMPP_TON_INTERNATIONAL)
			intl = 1;
		else if (a[0] == '0')
			natl = 1;
		else if (strlen(a) >= 9)
			intl = 1;
	} else if (ton == SMPP_TON_NATIONAL)
		natl = 1;
	if (natl) {
		if (cc == NULL || *cc == '\0')
			goto keep;
		if (a[0] == '0')
			a++;
		if (strlen(a) + strlen(cc) >= sizeof(d))
			goto keep;
		memcpy(d, cc, strlen(cc));
		memcpy(d + strlen(cc), a, strlen(a) + 1);
	} else if (intl) {
		if (strlen(a) >= sizeof(d))
			goto keep;
		memcpy(d, a, strlen(a) + 1);
	} else
		goto keep;
	if (!smpp_e164_ok(d))
		goto keep;
	if (strlen(d) + 2 > outsz)
		return -1;
	snprintf(out, outsz, "+%s", d);
	return 1;
keep:
	if (strlen(addr) + 1 > outsz)
		return -1;
	memcpy(out, addr, strlen(addr) + 1);
	return 0;
}

void
smpp_addr_ton(const char *addr, uint8_t *ton, uint8_t *npi,
    const char **digits)
{
	if (addr[0] == '+') {
		*ton = SMPP_TON_INTERNATIONAL;
		*npi = SMPP_NPI_E164;
		*digits = addr + 1;
	} else {
		*ton = SMPP_TON_UNKNOWN;
		*npi = SMPP_NPI_E164;
		*digits = addr;
	}
}

enum smpp_text_kind {
	SMPP_TX_GSM, SMPP_TX_LATIN1, SMPP_TX_UCS2, SMPP_TX_BINARY
};

/*
 * data_coding to an alphabet: §5.2.19's SMPP values 0-15, and the
 * GSM 03.38 (TS 23.038 §4) coding groups above them.
 */
static enum smpp_text_kind
smpp_dc_kind(uint8_t dc)
{
	unsigned	alphabet;

	switch (dc) {
	case SMPP_DC_DEFAULT:
		return SMPP_TX_GSM;
	case SMPP_DC_IA5:
	case SMPP_DC_LATIN1:
		return SMPP_TX_LATIN1;
	case SMPP_DC_UCS2:
		return SMPP_TX_UCS2;
	}
	if (dc < 0x10)
		return SMPP_TX_BINARY;
	if ((dc & 0xF0) == 0xF0)
		return (dc & 0x04) ? SMPP_TX_BINARY : SMPP_TX_GSM;
	if ((dc & 0xF0) == 0xC0 || (dc & 0xF0) == 0xD0)
		return SMPP_TX_GSM;
	if ((dc & 0xF0) == 0xE0)
		return SMPP_TX_UCS2;
	if ((dc & 0x80) == 0 && !(dc & 0x20)) {	/* 0x0-0x7, uncompressed */
		alphabet = (dc >> 2) & 3;
		return alphabet == 0 ? SMPP_TX_GSM : alphabet == 2 ?
		    SMPP_TX_UCS2 : SMPP_TX_BINARY;
	}
	return SMPP_TX_BINARY;
}

/* Decode data into mo->text by data_coding. */
static void
smpp_mo_text(struct smpp_mo *mo, uint8_t dc, const uint8_t *data,
    size_t len)
{
	long	n = 0;
	size_t	i, k;

	mo->text[0] = '\0';
	mo->binary = 0;
	switch (smpp_dc_kind(dc)) {
	case SMPP_TX_GSM:
		n = gsm_decode(data, len, mo->text, sizeof(mo->text));
		break;
	case SMPP_TX_LATIN1:
		n = gsm_latin1_decode(data, len, mo->text, sizeof(mo->text));
		break;
	case SMPP_TX_UCS2:
		n = gsm_ucs2_decode(data, len, mo->text, sizeof(mo->text));
		break;
	case SMPP_TX_BINARY:
		mo->binary = 1;
		break;
	}
	mo->truncated = n < 0;
	/* U+0000 (UCS-2 padding, say) would cut the C string: drop it. */
	n = n < 0 ? (long)strlen(mo->text) : n;
	for (i = k = 0; i < (size_t)n; i++)
		if (mo->text[i] != '\0')
			mo->text[k++] = mo->text[i];
	mo->text[k] = '\0';
	mo->text_len = k;
}

/* The message's octets: short_message, or message_payload if empty. */
static const uint8_t *
smpp_payload(const struct smpp_pdu *p, size_t *len)
{
	if (p->sm_length == 0 && SMPP_TLV_HAS(p, message_payload) &&
	    p->message_payload != NULL) {
		*len = p->message_payload_len;
		return p->message_payload;
	}
	*len = p->sm_length;
	return p->short_message;
}

static void
smpp_fnv(uint64_t *h, const void *p, size_t n)
{
	const uint8_t	*b = p;
	size_t		 i;

	for (i = 0; i < n; i++) {
		*h ^= b[i];
		*h *= 0x100000001b3ULL;
	}
}

static void
smpp_fnv_tlv(uint64_t *h, int present, unsigned v)
{
	uint8_t	b[5] = { (uint8_t)present, (uint8_t)(v >> 24),
	    (uint8_t)(v >> 16), (uint8_t)(v >> 8), (uint8_t)v };

	smpp_fnv(h, b, sizeof(b));
}

void
smpp_mo_key(const struct smpp_pdu *p, const char *from, const char *to,
    char key[SMPP_KEY_LEN + 1])
{
	uint64_t	 h = 0xcbf29ce484222325ULL;
	const uint8_t	*b;
	uint8_t		 f[4];
	size_t		 n;

	smpp_fnv(&h, from, strlen(from) + 1);
	smpp_fnv(&h, to, strlen(to) + 1);
	smpp_fnv(&h, p->service_type, strlen(p->service_type) + 1);
	f[0] = p->protocol_id;
	f[1] = p->esm_class;
	f[2] = p->data_coding;
	f[3] = 0;
	smpp_fnv(&h, f, sizeof(f));
	b = smpp_payload(p, &n);
	smpp_fnv_tlv(&h, 1, (unsigned)n);
	smpp_fnv(&h, b, n);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, sar_msg_ref_num), p->sar_msg_ref_num);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, sar_total_segments),
	    p->sar_total_segments);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, sar_segment_seqnum),
	    p->sar_segment_seqnum);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, source_port), p->source_port);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, destination_port),
	    p->destination_port);
	smpp_fnv_tlv(&h, SMPP_TLV_HAS(p, user_message_reference),
	    p->user_message_reference);
	snprintf(key, SMPP_KEY_LEN + 1, "%016llx", (unsigned long long)h);
}

int
smpp_mo_decode(const struct smpp_pdu *p, const char *cc, struct smpp_mo *mo,
    char *err, size_t errlen)
{
	const uint8_t	*b;
	size_t		 n;

	memset(mo, 0, sizeof(*mo));
	if (smpp_addr_e164(p->source_addr, p->source_addr_ton,
	    p->source_addr_npi, cc, mo->from, sizeof(mo->from)) == -1 ||
	    smpp_addr_e164(p->destination_addr, p->dest_addr_ton,
	    p->dest_addr_npi, cc, mo->to, sizeof(mo->to)) == -1)
		return err_set(err, errlen, "address too long");
	mo->data_coding = p->data_coding;
	mo->esm_class = p->esm_class;
	mo->protocol_id = p->protocol_id;
	mo->parts = 1;
	b = smpp_payload(p, &n);
	if (p->esm_class & SMPP_ESM_UDHI) {
		if (gsm_udh_parse(b, n, &mo->udh) == -1)
			return err_set(err, errlen, "bad user data header");
		b += mo->udh.len;
		n -= mo->udh.len;
	} else if (SMPP_TLV_HAS(p, sar_msg_ref_num) &&
	    SMPP_TLV_HAS(p, sar_total_segments) &&
	    SMPP_TLV_HAS(p, sar_segment_seqnum)) {
		/* §5.3.2.22-24: the same as a concatenation UDH. */
		if (p->sar_total_segments == 0 || p->sar_segment_seqnum == 0 ||
		    p->sar_segment_seqnum > p->sar_total_segments) {
			err_set(err, errlen, "bad sar_* segment numbers");
			return -1;
		}
		mo->udh.concat = 1;
		mo->udh.ref = p->sar_msg_ref_num;
		mo->udh.total = p->sar_total_segments;
		mo->udh.seq = p->sar_segment_seqnum;
	}
	mo->data = b;
	mo->data_len = n;
	smpp_mo_text(mo, p->data_coding, b, n);
	smpp_mo_key(p, mo->from, mo->to, mo->key);
	return 0;
}

/*
 * The value after "key:" in a receipt's text (Appendix B), up to the
 * next space ("text:" takes the rest); keys are matched without case,
 * at the start or after a space.
 */
static int
smpp_receipt_field(const char *t, const char *key, char *out, size_t outsz,
    int rest)
{
	size_t		 klen = strlen(key), n;
	const char	*p, *v;

	for (p = t; *p; p++) {
		if (p != t && p[-1] != ' ')
			continue;
		if (strncasecmp(p, key, klen) != 0)
			continue;
		v = p + klen;
		n = rest ? strlen(v) : strcspn(v, " ");
		if (n >= outsz)
			n = outsz - 1;
		memcpy(out, v, n);
		out[n] = '\0';
		return 1;
	}
	return 0;
}

static const struct {
	const char	*stat;
	int		 state;
} smpp_stats_names[] = {
	{ "ENROUTE", SMPP_STATE_ENROUTE }, { "DELIVRD", SMPP_STATE_DELIVERED },
	{ "EXPIRED", SMPP_STATE_EXPIRED }, { "DELETED", SMPP_STATE_DELETED },
	{ "UNDELIV", SMPP_STATE_UNDELIVERABLE },
	{ "ACCEPTD", SMPP_STATE_ACCEPTED }, { "UNKNOWN", SMPP_STATE_UNKNOWN },
	{ "REJECTD", SMPP_STATE_REJECTED }
};

int
smpp_receipt_parse(const struct smpp_pdu *p, struct smpp_receipt *r)
{
	const uint8_t	*b;
	char		 text[512];
	size_t		 n, i;
	unsigned	 type = p->esm_class & SMPP_ESM_TYPE_MASK;

	if (type != SMPP_ESM_RECEIPT && type != SMPP_ESM_INTERMEDIATE)
		return 0;
	memset(r, 0, sizeof(*r));
	b = smpp_payload(p, &n);
	if (n >= sizeof(text))
		n = sizeof(text) - 1;
	for (i = 0; i < n; i++)
		text[i] = b[i] == '\0' ? ' ' : (char)b[i];
	text[n] = '\0';
	smpp_receipt_field(text, "id:", r->message_id, sizeof(r->message_id),
	    0);
	smpp_receipt_field(text, "stat:", r->stat, sizeof(r->stat), 0);
	smpp_receipt_field(text, "err:", r->err, sizeof(r->err), 0);
	smpp_receipt_field(text, "submit date:", r->submit_date,
	    sizeof(r->submit_date), 0);
	smpp_receipt_field(text, "done date:", r->done_date,
	    sizeof(r->done_date), 0);
	if (SMPP_TLV_HAS(p, receipted_message_id) &&
	    p->receipted_message_id[0] != '\0')
		smpp_copy(r->message_id, sizeof(r->message_id),
		    p->receipted_message_id);
	for (i = 0; i < sizeof(smpp_stats_names) /
	    sizeof(smpp_stats_names[0]); i++)
		if (strcasecmp(r->stat, smpp_stats_names[i].stat) == 0)
			r->state = smpp_stats_names[i].state;
	if (SMPP_TLV_HAS(p, message_state))
		r->state = p->message_state;
	if (r->state == 0)
		r->state = SMPP_STATE_UNKNOWN;
	r->final = r->state != SMPP_STATE_ENROUTE &&
	    type != SMPP_ESM_INTERMEDIATE;
	smpp_copy(r->from, sizeof(r->from), p->source_addr);
	smpp_copy(r->to, sizeof(r->to), p->destination_addr);
	return r->message_id[0] == '\0' ? -1 : 1;
}

/*
 * The session. Each link (one transceiver, or a transmitter and a
 * receiver) is a state machine: idle -> connecting -> binding -> bound
 * -> unbinding -> idle (or closed when the session ends), moved by
 * smpp_conn_state(), with one timer for whatever it waits for next: the
 * reconnect, the bind or unbind response, the oldest submit_sm_resp, or
 * the next enquire_link. Reconnects back off from reconnect_min_ms,
 * doubling to reconnect_max_ms, and start over after a good bind.
 *
 * Submits wait in one queue, in order, and go out on the transmitting
 * link while fewer than window are in flight, at most tps a second
 * (GCRA with a burst of tps/20). Delivery is at least once: a submit
 * whose response never came (the link broke, or response_ms passed,
 * which breaks the link too) goes back to its place in the queue and is
 * sent again on the next link, reported with possible_dup set. One that
 * the SMSC refused with ESME_RTHROTTLED or ESME_RMSGQFUL is not a
 * duplicate: it is sent again after a pause that doubles while the
 * refusals go on. Any other refusal is final.
 *
 * MOs are acknowledged with what the application returns, so it can
 * store them first; parts of a concatenated MO are acknowledged as they
 * come and joined (SMPP_MO_PARTS_MAX parts at most). A PDU that does not
 * decode gets generic_nack with the status smpp_pdu_unpack() found, and
 * the link goes on; only a command_length that loses the framing
 * (under 4, or over SMPP_DISCARD_MAX) breaks it.
 */

/* One SMS to submit: the submit_sm's fields, kept until its response. */
struct smpp_msg {
	TAILQ_ENTRY(smpp_msg)	 m_entry;
	uint64_t		 m_order;	/* queue position, kept */
	void			*m_cookie;
	uint32_t		 m_seq;
	long			 m_sent;	/* ms, while in flight */
	int			 m_part;
	int			 m_nparts;
	int			 m_attempts;
	int			 m_dup;		/* a response was lost */
	char			 m_from[21];
	char			 m_to[21];
	uint8_t			 m_from_ton, m_from_npi;
	uint8_t			 m_to_ton, m_to_npi;
	uint8_t			 m_esm, m_dc, m_regdel;
	uint8_t			 m_len;
	uint8_t			 m_sm[254];
};
TAILQ_HEAD(smpp_msgq, smpp_msg);

enum smpp_role {
	SMPP_ROLE_TRX, SMPP_ROLE_TX, SMPP_ROLE_RX
};

/* A link's states; smpp_conn_state() moves between them and logs. */
enum smpp_cstate {
	SMPP_CS_IDLE,		/* waiting to (re)connect */
	SMPP_CS_CONNECTING,
	SMPP_CS_BINDING,	/* bind sent */
	SMPP_CS_BOUND,
	SMPP_CS_UNBINDING,	/* unbind sent, or unbind_resp leaving */
	SMPP_CS_CLOSED		/* for good: the session is closing */
};

static const char *smpp_cstate_names[] = {
	"idle", "connecting", "binding", "bound", "unbinding", "closed"
};
static const char *smpp_role_names[] = { "trx", "tx", "rx" };

struct smpp_conn {
	struct smpp		*c_sess;
	int			 c_index;
	enum smpp_role		 c_role;
	enum smpp_cstate	 c_state;
	char			 c_id[24];	/* "S1.trx" in logs */
	struct bufferevent	*c_bev;
	struct event		*c_timer;	/* the one timeout */
	uint32_t		 c_gen;		/* connections made */
	uint32_t		 c_seq;		/* last sequence number */
	uint32_t		 c_bind_seq;
	uint32_t		 c_enq_seq;
	long			 c_deadline;	/* connect, bind, unbind */
	long			 c_enq_sent;	/* 0: none outstanding */
	long			 c_last_rx;
	long			 c_retry_at;
	int			 c_backoff;
	int			 c_close_on_flush;
	int			 c_draining;	/* closing: unbind when empty */
	uint32_t		 c_discard;	/* of an oversized PDU */
	struct smpp_msgq	 c_inflight;	/* in the order sent */
	int			 c_ninflight;
};

struct smpp_dup {
	uint64_t	key;
	long		when;		/* ms; 0: free */
	uint64_t	token;		/* a deferred ack may clear it */
};

/* An MO whose parts are arriving (TS 23.040 §9.2.3.24.1). */
struct smpp_reasm {
	long		r_started;
	char		r_from[SMPP_ADDR_MAX];
	char		r_to[SMPP_ADDR_MAX];
	unsigned	r_ref, r_total;
	uint8_t		r_dc;
	uint32_t	r_have;		/* bit i-1 for part i */
	uint16_t	r_len[SMPP_MO_PARTS_MAX];
	uint8_t		r_data[SMPP_MO_PARTS_MAX][255];
};

struct smpp {
	struct event_base	*s_base;
	struct evdns_base	*s_dns;
	struct smpp_conf	 s_conf;
	struct smpp_cb		 s_cb;
	unsigned		 s_id;
	struct smpp_conn	 s_conn[2];
	int			 s_nconn;
	struct smpp_msgq	 s_queue;
	int			 s_nqueue;
	uint64_t		 s_order;
	struct event		*s_pump;	/* rate limit, throttle */
	int64_t			 s_tat_us;	/* GCRA's arrival time */
	long			 s_throttle_until;
	int			 s_throttle_ms;
	unsigned		 s_ref;		/* concatenation reference */
	int			 s_closing;
	int			 s_finishing;
	struct smpp_dup		 s_dup[SMPP_DUP_MAX];
	unsigned		 s_dup_next;
	struct smpp_reasm	*s_reasm[SMPP_REASM_MAX];
	struct smpp_stats	 s_st;
	struct smpp_pdu		 s_pdu;
	struct smpp_mo		 s_mo;
	struct gsm_part		 s_parts[GSM_PARTS_MAX];
	uint8_t			 s_in[SMPP_PDU_MAX];
	uint8_t			 s_out[SMPP_PDU_MAX];
};

static unsigned	smpp_next_id;

static void	smpp_conn_arm(struct smpp_conn *);
static void	smpp_conn_drop(struct smpp_conn *, const char *);
static void	smpp_conn_connect(struct smpp_conn *);
static void	smpp_pump(struct smpp *);
static void	smpp_close_check(struct smpp *);

static void
smpp_conn_state(struct smpp_conn *c, enum smpp_cstate st, const char *why)
{
	if (c->c_state == st)
		return;
	log_debug("%s smpp state from=%s to=%s why=\"%s\"", c->c_id,
	    smpp_cstate_names[c->c_state], smpp_cstate_names[st],
	    why ? why : "");
	c->c_state = st;
}

static struct smpp_conn *
smpp_tx(struct smpp *s)
{
	return &s->s_conn[0];	/* the transceiver or the transmitter */
}

static uint32_t
smpp_conn_seq(struct smpp_conn *c)
{
	if (++c->c_seq > SMPP_SEQ_MAX)
		c->c_seq = 1;
	return c->c_seq;
}

static int
smpp_conn_send(struct smpp_conn *c, const struct smpp_pdu *p)
{
	struct smpp	*s = c->c_sess;
	char		 err[256], dump[512];
	size_t		 n;

	if (c->c_bev == NULL)
		return -1;
	if (smpp_pdu_pack(p, s->s_out, sizeof(s->s_out), &n, err,
	    sizeof(err)) == -1) {
		log_warnx("%s smpp pack-failed reason=\"%s\"", c->c_id, err);
		return -1;
	}
	if (log_getverbose() > 1) {
		smpp_pdu_dump(p, dump, sizeof(dump));
		log_debug("%s smpp out %s", c->c_id, dump);
	}
	return bufferevent_write(c->c_bev, s->s_out, n);
}

static void
smpp_conn_reply(struct smpp_conn *c, uint32_t id, uint32_t seq,
    uint32_t status)
{
	struct smpp_pdu	p;

	smpp_pdu_init(&p, id, seq);
	p.command_status = status;
	smpp_conn_send(c, &p);
	if (id == SMPP_GENERIC_NACK)
		c->c_sess->s_st.nacks++;
}

/* Put m back in the queue at its place by order (it was taken first). */
static void
smpp_requeue(struct smpp *s, struct smpp_msg *m)
{
	struct smpp_msg	*it;

	TAILQ_FOREACH(it, &s->s_queue, m_entry)
		if (it->m_order > m->m_order)
			break;
	if (it == NULL)
		TAILQ_INSERT_TAIL(&s->s_queue, m, m_entry);
	else
		TAILQ_INSERT_BEFORE(it, m, m_entry);
	s->s_nqueue++;
}

static void
smpp_result(struct smpp *s, struct smpp_msg *m, uint32_t status,
    const char *msgid)
{
	struct smpp_result	r;

	memset(&r, 0, sizeof(r));
	r.status = status;
	r.message_id = msgid;
	r.part = m->m_part;
	r.nparts = m->m_nparts;
	r.attempts = m->m_attempts;
	r.possible_dup = m->m_dup;
	if (s->s_cb.submitted)
		s->s_cb.submitted(s->s_cb.arg, m->m_cookie, &r);
	free(m);
}

static void
smpp_conn_bind(struct smpp_conn *c)
{
	static const uint32_t	 ids[] = {
		SMPP_BIND_TRANSCEIVER, SMPP_BIND_TRANSMITTER, SMPP_BIND_RECEIVER
	};
	struct smpp		*s = c->c_sess;
	struct smpp_pdu		 p;

	smpp_pdu_init(&p, ids[c->c_role], smpp_conn_seq(c));
	smpp_copy(p.system_id, sizeof(p.system_id), s->s_conf.system_id);
	smpp_copy(p.password, sizeof(p.password), s->s_conf.password);
	smpp_copy(p.system_type, sizeof(p.system_type),
	    s->s_conf.system_type);
	smpp_copy(p.address_range, sizeof(p.address_range),
	    s->s_conf.address_range);
	c->c_bind_seq = p.sequence_number;
	smpp_conn_state(c, SMPP_CS_BINDING, smpp_pdu_name(p.command_id));
	c->c_deadline = clock_mono_ms() + s->s_conf.response_ms;
	smpp_conn_send(c, &p);
}

static void
smpp_conn_unbind(struct smpp_conn *c)
{
	struct smpp_pdu	p;

	smpp_pdu_init(&p, SMPP_UNBIND, smpp_conn_seq(c));
	smpp_conn_state(c, SMPP_CS_UNBINDING, "closing");
	c->c_deadline = clock_mono_ms() + c->c_sess->s_conf.response_ms;
	smpp_conn_send(c, &p);
	smpp_conn_arm(c);
}

static void
smpp_conn_submit(struct smpp_conn *c, struct smpp_msg *m)
{
	struct smpp	*s = c->c_sess;
	struct smpp_pdu	*p = &s->s_pdu;

	smpp_pdu_init(p, SMPP_SUBMIT_SM, smpp_conn_seq(c));
	p->source_addr_ton = m->m_from_ton;
	p->source_addr_npi = m->m_from_npi;
	memcpy(p->source_addr, m->m_from, sizeof(m->m_from));
	p->dest_addr_ton = m->m_to_ton;
	p->dest_addr_npi = m->m_to_npi;
	memcpy(p->destination_addr, m->m_to, sizeof(m->m_to));
	p->esm_class = m->m_esm;
	p->data_coding = m->m_dc;
	p->registered_delivery = m->m_regdel;
	p->sm_length = m->m_len;
	memcpy(p->short_message, m->m_sm, m->m_len);
	m->m_seq = p->sequence_number;
	m->m_sent = clock_mono_ms();
	if (m->m_attempts++ > 0)
		s->s_st.resent++;
	s->s_st.submitted++;
	TAILQ_INSERT_TAIL(&c->c_inflight, m, m_entry);
	c->c_ninflight++;
	if (m->m_dup)
		log_info("%s smpp resend seq=%u attempt=%d possible-dup=1",
		    c->c_id, m->m_seq, m->m_attempts);
	smpp_conn_send(c, p);
}

static void
smpp_pump_cb(evutil_socket_t fd, short ev, void *arg)
{
	smpp_pump(arg);
}

static void
smpp_pump_later(struct smpp *s, int64_t us)
{
	struct timeval	tv;

	if (us < 0)
		us = 0;
	tv.tv_sec = (time_t)(us / 1000000);
	tv.tv_usec = (suseconds_t)(us % 1000000);
	evtimer_add(s->s_pump, &tv);
}

/* Send what the window, the rate limit and any throttling allow. */
static void
smpp_pump(struct smpp *s)
{
	struct smpp_conn	*c = smpp_tx(s);
	struct smpp_msg		*m;
	int64_t			 now, interval, burst;
	long			 ms;

	if (s->s_closing || c->c_state != SMPP_CS_BOUND)
		return;
	interval = s->s_conf.tps > 0 ? 1000000 / s->s_conf.tps : 0;
	burst = interval * (s->s_conf.tps / 20 > 1 ? s->s_conf.tps / 20 : 1);
	while ((m = TAILQ_FIRST(&s->s_queue)) != NULL &&
	    c->c_ninflight < s->s_conf.window) {
		ms = clock_mono_ms();
		if (ms < s->s_throttle_until) {
			smpp_pump_later(s, (int64_t)(s->s_throttle_until - ms) *
			    1000);
			break;
		}
		if (interval > 0) {
			/* GCRA: a burst of tps/20, then one per interval. */
			now = clock_mono_us();
			if (s->s_tat_us - burst > now) {
				smpp_pump_later(s, s->s_tat_us - burst - now);
				break;
			}
			s->s_tat_us = (s->s_tat_us > now ? s->s_tat_us : now) +
			    interval;
		}
		TAILQ_REMOVE(&s->s_queue, m, m_entry);
		s->s_nqueue--;
		smpp_conn_submit(c, m);
	}
	smpp_conn_arm(c);
}

/*
 * ESME_RTHROTTLED: pause, twice as long each time it comes again after
 * a pause; the rest of a window refused during the pause adds nothing.
 */
static void
smpp_throttled(struct smpp *s)
{
	long	now = clock_mono_ms();

	s->s_st.throttled++;
	if (now < s->s_throttle_until)
		return;
	s->s_throttle_until = now + s->s_throttle_ms;
	log_info("S%u smpp throttled pause-ms=%d", s->s_id, s->s_throttle_ms);
	s->s_throttle_ms *= 2;
	if (s->s_throttle_ms > s->s_conf.throttle_max_ms)
		s->s_throttle_ms = s->s_conf.throttle_max_ms;
}

static struct smpp_msg *
smpp_conn_take(struct smpp_conn *c, uint32_t seq)
{
	struct smpp_msg	*m;

	TAILQ_FOREACH(m, &c->c_inflight, m_entry)
		if (m->m_seq == seq) {
			TAILQ_REMOVE(&c->c_inflight, m, m_entry);
			c->c_ninflight--;
			return m;
		}
	return NULL;
}

/* A submit_sm_resp, or a generic_nack for one of our submits. */
static void
smpp_conn_submit_resp(struct smpp_conn *c, struct smpp_msg *m,
    const struct smpp_pdu *p)
{
	struct smpp	*s = c->c_sess;
	uint32_t	 st = p->command_status;

	if (st == SMPP_ESME_ROK) {
		s->s_st.accepted++;
		s->s_throttle_ms = s->s_conf.throttle_ms;
		smpp_result(s, m, st, p->message_id);
	} else if (st == SMPP_ESME_RTHROTTLED || st == SMPP_ESME_RMSGQFUL) {
		/* Refused, so not a duplicate: send it again later. */
		smpp_requeue(s, m);
		smpp_throttled(s);
	} else {
		s->s_st.failed++;
		log_info("%s smpp submit-failed seq=%u status=%s",
		    c->c_id, p->sequence_number, smpp_pdu_status_name(st));
		smpp_result(s, m, st, NULL);
	}
	if (s->s_closing && c->c_draining && c->c_ninflight == 0)
		smpp_conn_unbind(c);
	else
		smpp_pump(s);
}

static int
smpp_dup_seen(struct smpp *s, uint64_t key, long now)
{
	long	win = (long)s->s_conf.dup_window * 1000;
	size_t	i;

	for (i = 0; i < SMPP_DUP_MAX; i++)
		if (s->s_dup[i].when != 0 && s->s_dup[i].key == key &&
		    now - s->s_dup[i].when <= win)
			return 1;
	return 0;
}

static void
smpp_dup_add(struct smpp *s, uint64_t key, uint64_t token, long now)
{
	struct smpp_dup	*d = &s->s_dup[s->s_dup_next++ % SMPP_DUP_MAX];

	d->key = key;
	d->when = now ? now : 1;
	d->token = token;
}

static void
smpp_dup_forget(struct smpp *s, uint64_t token)
{
	size_t	i;

	for (i = 0; i < SMPP_DUP_MAX; i++)
		if (s->s_dup[i].when != 0 && s->s_dup[i].token == token)
			s->s_dup[i].when = 0;
}

static uint64_t
smpp_token(struct smpp_conn *c, uint32_t seq, int data_sm)
{
	return (uint64_t)c->c_index << 63 | (uint64_t)(data_sm != 0) << 62 |
	    (uint64_t)(c->c_gen & 0x3FFFFFFF) << 32 | seq;
}

static void
smpp_reasm_free(struct smpp *s, int i)
{
	free(s->s_reasm[i]);
	s->s_reasm[i] = NULL;
}

/*
 * Add a part of a concatenated MO; when it completes the MO, return its
 * slot with mo->text set to the whole text; else -1 (and the part is
 * acknowledged). Parts that time out are dropped, with a log line.
 */
static int
smpp_reasm_add(struct smpp *s, struct smpp_mo *mo)
{
	struct smpp_reasm	*r;
	long			 now = clock_mono_ms();
	int			 i, slot = -1, oldest = 0;
	unsigned		 k;
	size_t			 n;
	uint8_t			 joined[SMPP_MO_PARTS_MAX * 255];

	for (i = 0; i < SMPP_REASM_MAX; i++) {
		if ((r = s->s_reasm[i]) == NULL)
			continue;
		if (now - r->r_started > (long)s->s_conf.reasm_timeout * 1000) {
			log_warnx("S%u smpp mo-parts-expired from=%s ref=%u "
			    "have=%x of=%u", s->s_id, r->r_from, r->r_ref,
			    r->r_have, r->r_total);
			smpp_reasm_free(s, i);
			continue;
		}
		if (r->r_ref == mo->udh.ref && r->r_total == mo->udh.total &&
		    strcmp(r->r_from, mo->from) == 0 &&
		    strcmp(r->r_to, mo->to) == 0)
			slot = i;
	}
	if (slot == -1) {
		for (i = 0; i < SMPP_REASM_MAX; i++) {
			if (s->s_reasm[i] == NULL)
				break;
			if (s->s_reasm[i]->r_started <
			    s->s_reasm[oldest]->r_started)
				oldest = i;
		}
		if (i == SMPP_REASM_MAX) {
			log_warnx("S%u smpp mo-parts-evicted from=%s",
			    s->s_id, s->s_reasm[oldest]->r_from);
			smpp_reasm_free(s, oldest);
			i = oldest;
		}
		if ((r = calloc(1, sizeof(*r))) == NULL)
			return -1;
		s->s_reasm[i] = r;
		slot = i;
		r->r_started = now;
		smpp_copy(r->r_from, sizeof(r->r_from), mo->from);
		smpp_copy(r->r_to, sizeof(r->r_to), mo->to);
		r->r_ref = mo->udh.ref;
		r->r_total = mo->udh.total;
		r->r_dc = mo->data_coding;
	}
	r = s->s_reasm[slot];
	k = mo->udh.seq - 1;
	n = mo->data_len < 255 ? mo->data_len : 255;
	memcpy(r->r_data[k], mo->data, n);
	r->r_len[k] = (uint16_t)n;
	r->r_have |= 1u << k;
	if (r->r_have != (r->r_total == 32 ? ~0u : (1u << r->r_total) - 1))
		return -1;
	for (n = 0, k = 0; k < r->r_total; k++) {
		memcpy(joined + n, r->r_data[k], r->r_len[k]);
		n += r->r_len[k];
	}
	smpp_mo_text(mo, r->r_dc, joined, n);
	mo->data = NULL;
	mo->data_len = 0;
	mo->parts = (int)r->r_total;
	return slot;
}

/* A deliver_sm or data_sm: a receipt or an MO. */
static void
smpp_conn_deliver(struct smpp_conn *c, const struct smpp_pdu *p)
{
	struct smpp		*s = c->c_sess;
	struct smpp_receipt	 r;
	struct smpp_mo		*mo = &s->s_mo;
	uint32_t		 resp = p->command_id | SMPP_RESP_BIT;
	uint64_t		 token, key;
	char			 err[256], q[64];
	long			 now = clock_mono_ms();
	int			 st, rv, slot = -1;

	token = smpp_token(c, p->sequence_number,
	    p->command_id == SMPP_DATA_SM);
	if ((rv = smpp_receipt_parse(p, &r)) != 0) {
		s->s_st.receipts++;
		r.token = token;
		if (rv == -1) {
			log_warnx("%s smpp receipt-without-id", c->c_id);
			st = SMPP_ESME_ROK;
		} else {
			log_debug("%s smpp receipt id=%s stat=%s", c->c_id,
			    r.message_id, r.stat);
			st = s->s_cb.receipt ? s->s_cb.receipt(s->s_cb.arg,
			    &r) : SMPP_ESME_ROK;
		}
		if (st != SMPP_DEFER)
			smpp_conn_reply(c, resp, p->sequence_number,
			    (uint32_t)st);
		return;
	}
	if (smpp_mo_decode(p, s->s_conf.country_code, mo, err,
	    sizeof(err)) == -1) {
		log_warnx("%s smpp mo-undecodable reason=\"%s\"", c->c_id,
		    err);
		smpp_conn_reply(c, resp, p->sequence_number,
		    SMPP_ESME_RX_P_APPN);
		return;
	}
	mo->token = token;
	key = strtoull(mo->key, NULL, 16);
	if (smpp_dup_seen(s, key, now)) {
		s->s_st.duplicates++;
		log_info("%s smpp mo-duplicate from=%s key=%s", c->c_id,
		    log_quote(q, sizeof(q), mo->from), mo->key);
		smpp_conn_reply(c, resp, p->sequence_number, SMPP_ESME_ROK);
		return;
	}
	if (mo->udh.concat && mo->udh.total > 1 &&
	    mo->udh.total <= SMPP_MO_PARTS_MAX) {
		if ((slot = smpp_reasm_add(s, mo)) == -1) {
			smpp_dup_add(s, key, token, now);
			smpp_conn_reply(c, resp, p->sequence_number,
			    SMPP_ESME_ROK);
			return;
		}
	}
	s->s_st.mo++;
	log_info("%s smpp mo from=%s to=%s dc=%u parts=%d len=%zu key=%s",
	    c->c_id, log_quote(q, sizeof(q), mo->from), mo->to,
	    mo->data_coding, mo->parts, mo->text_len, mo->key);
	st = s->s_cb.mo ? s->s_cb.mo(s->s_cb.arg, mo) : SMPP_ESME_ROK;
	if (st == SMPP_ESME_ROK || st == SMPP_DEFER) {
		smpp_dup_add(s, key, token, now);
		if (slot != -1)
			smpp_reasm_free(s, slot);
	}
	if (st != SMPP_DEFER)
		smpp_conn_reply(c, resp, p->sequence_number, (uint32_t)st);
}

static void
smpp_conn_bound(struct smpp_conn *c)
{
	struct smpp	*s = c->c_sess;

	smpp_conn_state(c, SMPP_CS_BOUND, "bind accepted");
	c->c_backoff = s->s_conf.reconnect_min_ms;
	s->s_st.binds++;
	log_info("%s smpp bound system_id=%s", c->c_id, s->s_pdu.system_id);
	if (s->s_cb.link)
		s->s_cb.link(s->s_cb.arg, 1, smpp_role_names[c->c_role]);
	if (c->c_role != SMPP_ROLE_RX)
		smpp_pump(s);
}

/* One whole PDU of len octets at s->s_in. */
static void
smpp_conn_pdu(struct smpp_conn *c, size_t len)
{
	struct smpp	*s = c->c_sess;
	struct smpp_pdu	*p = &s->s_pdu;
	struct smpp_msg	*m;
	char		 err[256], dump[512];
	uint32_t	 st;

	c->c_last_rx = clock_mono_ms();
	st = smpp_pdu_unpack(p, s->s_in, len, err, sizeof(err));
	if (st != SMPP_ESME_ROK) {
		log_warnx("%s smpp bad-pdu status=%s seq=%u reason=\"%s\"",
		    c->c_id, smpp_pdu_status_name(st), p->sequence_number,
		    err);
		smpp_conn_reply(c, SMPP_GENERIC_NACK, p->sequence_number, st);
		return;
	}
	if (log_getverbose() > 1) {
		smpp_pdu_dump(p, dump, sizeof(dump));
		log_debug("%s smpp in %s", c->c_id, dump);
	}
	switch (p->command_id) {
	case SMPP_BIND_TRANSCEIVER_RESP:
	case SMPP_BIND_TRANSMITTER_RESP:
	case SMPP_BIND_RECEIVER_RESP:
		if (c->c_state != SMPP_CS_BINDING ||
		    p->sequence_number != c->c_bind_seq)
			break;
		if (p->command_status != SMPP_ESME_ROK) {
			snprintf(err, sizeof(err), "bind refused: %s",
			    smpp_pdu_status_name(p->command_status));
			smpp_conn_drop(c, err);
			return;
		}
		smpp_conn_bound(c);
		break;
	case SMPP_SUBMIT_SM_RESP:
		if ((m = smpp_conn_take(c, p->sequence_number)) != NULL)
			smpp_conn_submit_resp(c, m, p);
		break;
	case SMPP_GENERIC_NACK:
		log_warnx("%s smpp generic-nack seq=%u status=%s", c->c_id,
		    p->sequence_number,
		    smpp_pdu_status_name(p->command_status));
		if ((m = smpp_conn_take(c, p->sequence_number)) != NULL)
			smpp_conn_submit_resp(c, m, p);
		else if (p->sequence_number == c->c_enq_seq)
			c->c_enq_sent = 0;
		else if (c->c_state == SMPP_CS_BINDING &&
		    p->sequence_number == c->c_bind_seq)
			smpp_conn_drop(c, "bind answered by generic_nack");
		break;
	case SMPP_ENQUIRE_LINK_RESP:
		if (p->sequence_number == c->c_enq_seq)
			c->c_enq_sent = 0;
		break;
	case SMPP_UNBIND_RESP:
		if (c->c_state == SMPP_CS_UNBINDING) {
			smpp_conn_drop(c, "unbound");
			return;
		}
		break;
	case SMPP_ENQUIRE_LINK:
		smpp_conn_reply(c, SMPP_ENQUIRE_LINK_RESP, p->sequence_number,
		    SMPP_ESME_ROK);
		break;
	case SMPP_UNBIND:
		/* §4.2: answer, then close; reconnect after the backoff. */
		smpp_conn_reply(c, SMPP_UNBIND_RESP, p->sequence_number,
		    SMPP_ESME_ROK);
		smpp_conn_state(c, SMPP_CS_UNBINDING, "unbind by the SMSC");
		c->c_close_on_flush = 1;
		c->c_deadline = clock_mono_ms() + s->s_conf.response_ms;
		break;
	case SMPP_DELIVER_SM:
	case SMPP_DATA_SM:
		smpp_conn_deliver(c, p);
		break;
	case SMPP_ALERT_NOTIFICATION:
		break;	/* §4.12: no response */
	default:
		if (!(p->command_id & SMPP_RESP_BIT))
			smpp_conn_reply(c, SMPP_GENERIC_NACK,
			    p->sequence_number, SMPP_ESME_RINVCMDID);
		break;
	}
	smpp_conn_arm(c);
}

static void
smpp_conn_read(struct bufferevent *bev, void *arg)
{
	struct smpp_conn	*c = arg;
	struct smpp		*s = c->c_sess;
	struct evbuffer		*in = bufferevent_get_input(bev);
	uint8_t			 h[SMPP_HEADER_LEN];
	uint32_t		 len, seq;
	size_t			 avail, n;
	int			 rv;

	while (c->c_bev == bev && c->c_state != SMPP_CS_CLOSED) {
		avail = evbuffer_get_length(in);
		if (c->c_discard > 0) {
			n = avail < c->c_discard ? avail : c->c_discard;
			evbuffer_drain(in, n);
			c->c_discard -= (uint32_t)n;
			if (c->c_discard > 0)
				return;
			continue;
		}
		if (avail < 4)
			return;
		evbuffer_copyout(in, h, avail < sizeof(h) ? avail : sizeof(h));
		rv = smpp_pdu_frame(h, avail, &len);
		if (rv == 1) {
			if (avail < len)
				return;
			evbuffer_remove(in, s->s_in, len);
			smpp_conn_pdu(c, len);
			continue;
		}
		/* command_length out of range: nack, skip it if we can. */
		if (len > SMPP_PDU_MAX && len <= SMPP_DISCARD_MAX) {
			if (avail < SMPP_HEADER_LEN)
				return;
			seq = (uint32_t)h[12] << 24 | (uint32_t)h[13] << 16 |
			    (uint32_t)h[14] << 8 | h[15];
			log_warnx("%s smpp bad-pdu status=ESME_RINVCMDLEN "
			    "seq=%u reason=\"command_length %u over %u\"",
			    c->c_id, seq, len, SMPP_PDU_MAX);
			smpp_conn_reply(c, SMPP_GENERIC_NACK, seq,
			    SMPP_ESME_RINVCMDLEN);
			c->c_discard = len;
			continue;
		}
		log_warnx("%s smpp bad-pdu status=ESME_RINVCMDLEN seq=0 "
		    "reason=\"command_length %u\"", c->c_id, len);
		smpp_conn_reply(c, SMPP_GENERIC_NACK, 0, SMPP_ESME_RINVCMDLEN);
		if (len < 4 || len > SMPP_DISCARD_MAX) {
			smpp_conn_drop(c, "lost the PDU framing");
			return;
		}
		c->c_discard = len;
	}
}

static void
smpp_conn_write(struct bufferevent *bev, void *arg)
{
	struct smpp_conn	*c = arg;

	if (c->c_close_on_flush)
		smpp_conn_drop(c, "unbound by the SMSC");
}

static void
smpp_conn_event(struct bufferevent *bev, short what, void *arg)
{
	struct smpp_conn	*c = arg;
	char			 why[128];
	int			 fd, one = 1;

	if (what & BEV_EVENT_CONNECTED) {
		if ((fd = bufferevent_getfd(bev)) != -1)
			setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one,
			    sizeof(one));
		smpp_conn_bind(c);
		smpp_conn_arm(c);
		return;
	}
	if (what & BEV_EVENT_EOF)
		snprintf(why, sizeof(why), "closed by the SMSC");
	else if (what & BEV_EVENT_ERROR) {
		int dnserr = bufferevent_socket_get_dns_error(bev);

		snprintf(why, sizeof(why), "%s", dnserr ?
		    evutil_gai_strerror(dnserr) :
		    evutil_socket_error_to_string(EVUTIL_SOCKET_ERROR()));
	} else
		snprintf(why, sizeof(why), "event 0x%x", what);
	smpp_conn_drop(c, why);
}

static void
smpp_conn_connect(struct smpp_conn *c)
{
	struct smpp	*s = c->c_sess;

	c->c_gen++;
	c->c_seq = 0;
	c->c_enq_sent = 0;
	c->c_discard = 0;
	c->c_close_on_flush = 0;
	c->c_bev = bufferevent_socket_new(s->s_base, -1,
	    BEV_OPT_CLOSE_ON_FREE);
	if (c->c_bev == NULL) {
		smpp_conn_drop(c, "out of memory");
		return;
	}
	bufferevent_setcb(c->c_bev, smpp_conn_read, smpp_conn_write,
	    smpp_conn_event, c);
	bufferevent_setwatermark(c->c_bev, EV_READ, 0, SMPP_READ_HIGH);
	bufferevent_enable(c->c_bev, EV_READ | EV_WRITE);
	smpp_conn_state(c, SMPP_CS_CONNECTING, s->s_conf.host);
	c->c_deadline = clock_mono_ms() + s->s_conf.response_ms;
	if (bufferevent_socket_connect_hostname(c->c_bev, s->s_dns, AF_UNSPEC,
	    s->s_conf.host, s->s_conf.port) == -1) {
		/* The event callback may have dropped it already. */
		if (c->c_bev != NULL && c->c_state == SMPP_CS_CONNECTING)
			smpp_conn_drop(c, "connect failed");
		return;
	}
	smpp_conn_arm(c);
}

/* The link is gone: free it, requeue its submits, retry after backoff. */
static void
smpp_conn_drop(struct smpp_conn *c, const char *why)
{
	struct smpp	*s = c->c_sess;
	struct smpp_msg	*m;
	int		 was_bound = c->c_state == SMPP_CS_BOUND ||
			    (c->c_state == SMPP_CS_UNBINDING && !s->s_closing);

	if (c->c_bev != NULL) {
		bufferevent_free(c->c_bev);
		c->c_bev = NULL;
	}
	while ((m = TAILQ_LAST(&c->c_inflight, smpp_msgq)) != NULL) {
		TAILQ_REMOVE(&c->c_inflight, m, m_entry);
		c->c_ninflight--;
		m->m_dup = 1;	/* sent, and its response lost */
		if (s->s_closing)
			smpp_result(s, m, SMPP_LOCAL_CLOSED, NULL);
		else
			smpp_requeue(s, m);
	}
	c->c_enq_sent = 0;
	c->c_discard = 0;
	c->c_close_on_flush = 0;
	if (s->s_closing) {
		smpp_conn_state(c, SMPP_CS_CLOSED, why);
		evtimer_del(c->c_timer);
		smpp_close_check(s);
		return;
	}
	if (was_bound) {
		s->s_st.drops++;
		log_info("%s smpp link-down reason=\"%s\" retry-ms=%d",
		    c->c_id, why, c->c_backoff);
		if (s->s_cb.link)
			s->s_cb.link(s->s_cb.arg, 0, why);
	} else
		log_info("%s smpp connect-failed reason=\"%s\" retry-ms=%d",
		    c->c_id, why, c->c_backoff);
	smpp_conn_state(c, SMPP_CS_IDLE, why);
	c->c_retry_at = clock_mono_ms() + c->c_backoff;
	c->c_backoff *= 2;
	if (c->c_backoff > s->s_conf.reconnect_max_ms)
		c->c_backoff = s->s_conf.reconnect_max_ms;
	smpp_conn_arm(c);
}

/* The earliest thing this link waits for, as the one timer. */
static void
smpp_conn_arm(struct smpp_conn *c)
{
	struct smpp		*s = c->c_sess;
	struct smpp_msg		*m;
	struct timeval		 tv;
	long			 at, t, now = clock_mono_ms();

	switch (c->c_state) {
	case SMPP_CS_IDLE:
		at = c->c_retry_at;
		break;
	case SMPP_CS_CONNECTING:
	case SMPP_CS_BINDING:
	case SMPP_CS_UNBINDING:
		at = c->c_deadline;
		break;
	case SMPP_CS_BOUND:
		at = c->c_enq_sent ? c->c_enq_sent + s->s_conf.response_ms :
		    c->c_last_rx + s->s_conf.enquire_ms;
		if ((m = TAILQ_FIRST(&c->c_inflight)) != NULL &&
		    (t = m->m_sent + s->s_conf.response_ms) < at)
			at = t;
		break;
	default:
		evtimer_del(c->c_timer);
		return;
	}
	t = at > now ? at - now : 0;
	tv.tv_sec = t / 1000;
	tv.tv_usec = (t % 1000) * 1000;
	evtimer_add(c->c_timer, &tv);
}

static void
smpp_conn_tick(evutil_socket_t fd, short ev, void *arg)
{
	struct smpp_conn	*c = arg;
	struct smpp		*s = c->c_sess;
	struct smpp_msg		*m;
	struct smpp_pdu		 p;
	long			 now = clock_mono_ms();

	switch (c->c_state) {
	case SMPP_CS_IDLE:
		if (now >= c->c_retry_at) {
			smpp_conn_connect(c);
			return;
		}
		break;
	case SMPP_CS_CONNECTING:
	case SMPP_CS_BINDING:
		if (now >= c->c_deadline) {
			smpp_conn_drop(c, c->c_state == SMPP_CS_BINDING ?
			    "no bind response" : "connect timed out");
			return;
		}
		break;
	case SMPP_CS_UNBINDING:
		if (now >= c->c_deadline) {
			smpp_conn_drop(c, "no unbind_resp");
			return;
		}
		break;
	case SMPP_CS_BOUND:
		if (c->c_enq_sent &&
		    now - c->c_enq_sent >= s->s_conf.response_ms) {
			smpp_conn_drop(c, "no enquire_link_resp");
			return;
		}
		if ((m = TAILQ_FIRST(&c->c_inflight)) != NULL &&
		    now - m->m_sent >= s->s_conf.response_ms) {
			smpp_conn_drop(c, "no submit_sm_resp");
			return;
		}
		if (!c->c_enq_sent &&
		    now - c->c_last_rx >= s->s_conf.enquire_ms) {
			smpp_pdu_init(&p, SMPP_ENQUIRE_LINK, smpp_conn_seq(c));
			c->c_enq_seq = p.sequence_number;
			c->c_enq_sent = now;
			smpp_conn_send(c, &p);
		}
		break;
	default:
		return;
	}
	smpp_conn_arm(c);
}

struct smpp *
smpp_open(struct event_base *base, const struct smpp_conf *conf,
    const struct smpp_cb *cb, char *err, size_t errlen)
{
	struct smpp		*s;
	struct smpp_conn	*c;
	int			 i;

	if (conf->host[0] == '\0' || conf->system_id[0] == '\0' ||
	    conf->source[0] == '\0') {
		err_set(err, errlen, "host, system_id and source are needed");
		return NULL;
	}
	if (conf->window < 1 || conf->window > SMPP_WINDOW_MAX ||
	    conf->response_ms < 1 || conf->enquire_ms < 1 ||
	    conf->reconnect_min_ms < 1 ||
	    conf->reconnect_max_ms < conf->reconnect_min_ms ||
	    conf->throttle_ms < 1 || conf->max_queue < 1) {
		err_set(err, errlen, "bad window, timer or queue settings");
		return NULL;
	}
	if ((s = calloc(1, sizeof(*s))) == NULL) {
		err_set(err, errlen, "out of memory");
		return NULL;
	}
	s->s_base = base;
	s->s_conf = *conf;
	if (cb)
		s->s_cb = *cb;
	s->s_id = ++smpp_next_id;
	s->s_throttle_ms = conf->throttle_ms;
	s->s_ref = (unsigned)clock_mono_ms() & 0xFF;
	TAILQ_INIT(&s->s_queue);
	s->s_dns = evdns_base_new(base, EVDNS_BASE_INITIALIZE_NAMESERVERS);
	if (s->s_dns == NULL)
		s->s_dns = evdns_base_new(base, 0);
	s->s_pump = evtimer_new(base, smpp_pump_cb, s);
	s->s_nconn = conf->bind == SMPP_BIND_TXRX ? 2 : 1;
	for (i = 0; i < s->s_nconn; i++) {
		c = &s->s_conn[i];
		c->c_sess = s;
		c->c_index = i;
		c->c_role = conf->bind == SMPP_BIND_TRX ? SMPP_ROLE_TRX :
		    i == 0 ? SMPP_ROLE_TX : SMPP_ROLE_RX;
		snprintf(c->c_id, sizeof(c->c_id), "S%u.%s", s->s_id,
		    smpp_role_names[c->c_role]);
		c->c_backoff = conf->reconnect_min_ms;
		TAILQ_INIT(&c->c_inflight);
		c->c_timer = evtimer_new(base, smpp_conn_tick, c);
		if (c->c_timer == NULL)
			break;
	}
	if (s->s_dns == NULL || s->s_pump == NULL || i < s->s_nconn) {
		err_set(err, errlen, "out of memory");
		smpp_free(s);
		return NULL;
	}
	for (i = 0; i < s->s_nconn; i++)
		smpp_conn_connect(&s->s_conn[i]);
	return s;
}

static int
smpp_queue(struct smpp *s, const char *from, const char *to, uint8_t dc,
    const uint8_t *udh, size_t udh_len, const uint8_t *data, size_t len,
    int want_receipt, void *cookie, int part, int nparts, char *err,
    size_t errlen)
{
	struct smpp_msg	*m;
	const char	*digits;

	if ((m = calloc(1, sizeof(*m))) == NULL)
		return err_set(err, errlen, "out of memory");
	if (from == NULL || strcmp(from, s->s_conf.source) == 0) {
		smpp_copy(m->m_from, sizeof(m->m_from), s->s_conf.source);
		m->m_from_ton = s->s_conf.source_ton;
		m->m_from_npi = s->s_conf.source_npi;
	} else {
		smpp_addr_ton(from, &m->m_from_ton, &m->m_from_npi, &digits);
		if (!smpp_digits(digits)) {
			m->m_from_ton = SMPP_TON_ALPHANUMERIC;
			m->m_from_npi = SMPP_NPI_UNKNOWN;
		}
		smpp_copy(m->m_from, sizeof(m->m_from), digits);
	}
	smpp_addr_ton(to, &m->m_to_ton, &m->m_to_npi, &digits);
	smpp_copy(m->m_to, sizeof(m->m_to), digits);
	m->m_dc = dc;
	m->m_regdel = want_receipt ? 1 : 0;
	if (udh_len > 0) {
		m->m_esm = SMPP_ESM_UDHI;
		memcpy(m->m_sm, udh, udh_len);
	}
	memcpy(m->m_sm + udh_len, data, len);
	m->m_len = (uint8_t)(udh_len + len);
	m->m_cookie = cookie;
	m->m_part = part;
	m->m_nparts = nparts;
	m->m_order = ++s->s_order;
	TAILQ_INSERT_TAIL(&s->s_queue, m, m_entry);
	s->s_nqueue++;
	return 0;
}

static int
smpp_check_addrs(struct smpp *s, const char *from, const char *to,
    char *err, size_t errlen)
{
	const char	*f = from ? from : s->s_conf.source;

	if (s->s_closing)
		return err_set(err, errlen, "the session is closing");
	if (to == NULL || to[0] == '\0' || strlen(to + (to[0] == '+')) > 20 ||
	    !smpp_digits(to + (to[0] == '+'))) {
		err_set(err, errlen, "bad destination \"%s\"", to ? to : "");
		return -1;
	}
	if (f[0] == '\0' || strlen(f + (f[0] == '+')) > 20)
		return err_set(err, errlen, "bad source \"%s\"", f);
	return 0;
}

int
smpp_submit(struct smpp *s, const char *from, const char *to,
    const char *text, size_t len, int want_receipt, void *cookie,
    char *err, size_t errlen)
{
	struct gsm_part		*parts = s->s_parts;
	enum gsm_coding		 coding;
	int			 n, i;
	uint8_t			 dc;

	if (smpp_check_addrs(s, from, to, err, errlen) == -1)
		return -1;
	n = gsm_split_text(text, len, s->s_ref, &coding, parts,
	    GSM_PARTS_MAX, err, errlen);
	if (n < 0)
		return -1;
	if (s->s_nqueue + n > s->s_conf.max_queue)
		return err_set(err, errlen, "queue full (%d SMS)", s->s_nqueue);
	if (n > 1)
		s->s_ref = (s->s_ref + 1) & 0xFF;
	dc = coding == GSM_CODING_UCS2 ? SMPP_DC_UCS2 : SMPP_DC_DEFAULT;
	for (i = 0; i < n; i++)
		if (smpp_queue(s, from, to, dc, parts[i].udh, parts[i].udh_len,
		    parts[i].data, parts[i].data_len, want_receipt, cookie,
		    i + 1, n, err, errlen) == -1)
			return -1;
	smpp_pump(s);
	return n;
}

int
smpp_submit_data(struct smpp *s, const char *from, const char *to,
    uint8_t dc, const uint8_t *udh, size_t udh_len, const uint8_t *data,
    size_t len, int want_receipt, void *cookie, char *err, size_t errlen)
{
	if (smpp_check_addrs(s, from, to, err, errlen) == -1)
		return -1;
	if (udh_len + len > 254 || (udh_len > 0 && (udh == NULL ||
	    (size_t)udh[0] + 1 != udh_len))) {
		err_set(err, errlen, "UDH and data over 254 octets, or a "
		    "UDH whose UDHL is wrong");
		return -1;
	}
	if (s->s_nqueue >= s->s_conf.max_queue)
		return err_set(err, errlen, "queue full (%d SMS)", s->s_nqueue);
	if (smpp_queue(s, from, to, dc, udh, udh_len, data, len, want_receipt,
	    cookie, 1, 1, err, errlen) == -1)
		return -1;
	smpp_pump(s);
	return 1;
}

int
smpp_ack(struct smpp *s, uint64_t token, uint32_t status)
{
	struct smpp_conn	*c = &s->s_conn[token >> 63];
	uint32_t		 gen = (uint32_t)(token >> 32) & 0x3FFFFFFF;
	uint32_t		 id = (token >> 62) & 1 ? SMPP_DATA_SM_RESP :
				    SMPP_DELIVER_SM_RESP;

	if (status != SMPP_ESME_ROK)
		smpp_dup_forget(s, token);
	if ((int)(token >> 63) >= s->s_nconn || c->c_bev == NULL ||
	    (c->c_gen & 0x3FFFFFFF) != gen)
		return -1;
	smpp_conn_reply(c, id, (uint32_t)token, status);
	return 0;
}

int
smpp_bound(const struct smpp *s)
{
	return s->s_conn[0].c_state == SMPP_CS_BOUND;
}

void
smpp_stats(const struct smpp *s, struct smpp_stats *st)
{
	int	i;

	*st = s->s_st;
	st->queued = (unsigned long)s->s_nqueue;
	st->inflight = 0;
	for (i = 0; i < s->s_nconn; i++)
		st->inflight += (unsigned long)s->s_conn[i].c_ninflight;
}

static void
smpp_finish(evutil_socket_t fd, short ev, void *arg)
{
	struct smpp	*s = arg;
	struct smpp_cb	 cb = s->s_cb;

	log_info("S%u smpp closed", s->s_id);
	smpp_free(s);
	if (cb.closed)
		cb.closed(cb.arg);
}

static void
smpp_close_check(struct smpp *s)
{
	struct timeval	tv = { 0, 0 };
	int		i;

	if (!s->s_closing || s->s_finishing)
		return;
	for (i = 0; i < s->s_nconn; i++)
		if (s->s_conn[i].c_state != SMPP_CS_CLOSED)
			return;
	s->s_finishing = 1;
	event_base_once(s->s_base, -1, EV_TIMEOUT, smpp_finish, s, &tv);
}

void
smpp_close(struct smpp *s)
{
	struct smpp_conn	*c;
	struct smpp_msg		*m;
	int			 i;

	if (s->s_closing)
		return;
	s->s_closing = 1;
	evtimer_del(s->s_pump);
	while ((m = TAILQ_FIRST(&s->s_queue)) != NULL) {
		TAILQ_REMOVE(&s->s_queue, m, m_entry);
		s->s_nqueue--;
		smpp_result(s, m, SMPP_LOCAL_CLOSED, NULL);
	}
	for (i = 0; i < s->s_nconn; i++) {
		c = &s->s_conn[i];
		if (c->c_state == SMPP_CS_BOUND && c->c_ninflight > 0)
			c->c_draining = 1;
		else if (c->c_state == SMPP_CS_BOUND)
			smpp_conn_unbind(c);
		else if (c->c_state != SMPP_CS_UNBINDING)
			smpp_conn_drop(c, "closing");
	}
	smpp_close_check(s);
}

void
smpp_free(struct smpp *s)
{
	struct smpp_conn	*c;
	struct smpp_msg		*m;
	int			 i;

	if (s == NULL)
		return;
	for (i = 0; i < s->s_nconn; i++) {
		c = &s->s_conn[i];
		if (c->c_bev)
			bufferevent_free(c->c_bev);
		if (c->c_timer)
			event_free(c->c_timer);
		while ((m = TAILQ_FIRST(&c->c_inflight)) != NULL) {
			TAILQ_REMOVE(&c->c_inflight, m, m_entry);
			free(m);
		}
	}
	while ((m = TAILQ_FIRST(&s->s_queue)) != NULL) {
		TAILQ_REMOVE(&s->s_queue, m, m_entry);
		free(m);
	}
	for (i = 0; i < SMPP_REASM_MAX; i++)
		free(s->s_reasm[i]);
	if (s->s_pump)
		event_free(s->s_pump);
	if (s->s_dns)
		evdns_base_free(s->s_dns, 0);
	free(s);
}
