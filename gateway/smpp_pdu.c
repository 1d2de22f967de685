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
 * SMPP v3.4 PDU codec: smpp_pdu.def becomes descriptor tables, and one
 * interpreter walks them to pack, unpack and dump every PDU.
 */

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "err.h"
#include "smpp_pdu.h"

enum smpp_pdu_kind {
	SMPP_K_INT1, SMPP_K_INT2, SMPP_K_INT4, SMPP_K_CSTR, SMPP_K_TIME,
	SMPP_K_SM, SMPP_K_OSTR, SMPP_K_BUF, SMPP_K_FLAG
};

struct smpp_pdu_field {
	const char	*name;
	uint8_t		 kind;
	uint16_t	 store;
	uint16_t	 max;
	uint32_t	 status;
	size_t		 off;
};

enum smpp_pdu_field_index {
#define SMPP_FIELD(name, kind, store, max, status) SMPP_FI_##name,
#include "smpp_pdu.def"
	SMPP_FI_END
};

static const struct smpp_pdu_field smpp_pdu_fields[] = {
#define SMPP_FIELD(name, kind, store, max, status) \
	{ #name, SMPP_K_##kind, store, max, SMPP_##status, \
	    offsetof(struct smpp_pdu, name) },
#include "smpp_pdu.def"
};

/* A PDU's body: its fields in wire order, each with its limit. */
struct smpp_pdu_ent {
	uint8_t	fi;
	uint8_t	max;	/* 0: the field's own */
};

#define F(n)		{ SMPP_FI_##n, 0 },
#define FL(n, m)	{ SMPP_FI_##n, m },
#define SMPP_PDU(SYM, name, id, flags, body, section)			\
	static const struct smpp_pdu_ent smpp_pdu_body_##name[] = {	\
		body { SMPP_FI_END, 0 } };
#include "smpp_pdu.def"
#undef F
#undef FL

struct smpp_pdu_desc {
	uint32_t			 id;
	const char			*name;
	const char			*section;
	unsigned			 flags;
	const struct smpp_pdu_ent	*body;
};

static const struct smpp_pdu_desc smpp_pdu_descs[] = {
#define SMPP_PDU(SYM, name, id, flags, body, section) \
	{ id, #name, section, flags, smpp_pdu_body_##name },
#include "smpp_pdu.def"
};

struct smpp_pdu_tlv {
	const char	*name;
	uint16_t	 tag;
	uint8_t		 kind;
	uint16_t	 min;
	uint16_t	 max;
	uint8_t		 index;
	size_t		 off;
	size_t		 lenoff;
};

#define SMPP_TOFF_INT1(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_INT2(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_INT4(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_CSTR(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_OSTR(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_BUF(n)	offsetof(struct smpp_pdu, n)
#define SMPP_TOFF_FLAG(n)	0
#define SMPP_TLEN_INT1(n)	0
#define SMPP_TLEN_INT2(n)	0
#define SMPP_TLEN_INT4(n)	0
#define SMPP_TLEN_CSTR(n)	0
#define SMPP_TLEN_OSTR(n)	offsetof(struct smpp_pdu, n##_len)
#define SMPP_TLEN_BUF(n)	offsetof(struct smpp_pdu, n##_len)
#define SMPP_TLEN_FLAG(n)	0

static const struct smpp_pdu_tlv smpp_pdu_tlvs[] = {
#define SMPP_TLV(name, tag, kind, min, max) \
	{ #name, tag, SMPP_K_##kind, min, max, SMPP_TLVI_##name, \
	    SMPP_TOFF_##kind(name), SMPP_TLEN_##kind(name) },
#include "smpp_pdu.def"
};

struct smpp_pdu_status {
	uint32_t	 code;
	const char	*sym;
	const char	*text;
};

static const struct smpp_pdu_status smpp_pdu_statuses[] = {
#define SMPP_STATUS(sym, code, text) { code, #sym, text },
#include "smpp_pdu.def"
};

#define NELEM(a)	(sizeof(a) / sizeof((a)[0]))


static const struct smpp_pdu_desc *
smpp_pdu_desc(uint32_t id)
{
	size_t	i;

	for (i = 0; i < NELEM(smpp_pdu_descs); i++)
		if (smpp_pdu_descs[i].id == id)
			return &smpp_pdu_descs[i];
	return NULL;
}

static const struct smpp_pdu_tlv *
smpp_pdu_tlv(uint16_t tag)
{
	size_t	i;

	for (i = 0; i < NELEM(smpp_pdu_tlvs); i++)
		if (smpp_pdu_tlvs[i].tag == tag)
			return &smpp_pdu_tlvs[i];
	return NULL;
}

static uint32_t
smpp_pdu_get32(const uint8_t *b)
{
	return (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 |
	    (uint32_t)b[2] << 8 | b[3];
}

const char *
smpp_pdu_name(uint32_t id)
{
	const struct smpp_pdu_desc	*d = smpp_pdu_desc(id);

	return d ? d->name : NULL;
}

const char *
smpp_pdu_section(uint32_t id)
{
	const struct smpp_pdu_desc	*d = smpp_pdu_desc(id);

	return d ? d->section : NULL;
}

const char *
smpp_pdu_status_name(uint32_t status)
{
	size_t	i;

	for (i = 0; i < NELEM(smpp_pdu_statuses); i++)
		if (smpp_pdu_statuses[i].code == status)
			return smpp_pdu_statuses[i].sym;
	return "ESME_R?";
}

const char *
smpp_pdu_status_text(uint32_t status)
{
	size_t	i;

	for (i = 0; i < NELEM(smpp_pdu_statuses); i++)
		if (smpp_pdu_statuses[i].code == status)
			return smpp_pdu_statuses[i].text;
	return "unknown status";
}

void
smpp_pdu_init(struct smpp_pdu *p, uint32_t id, uint32_t seq)
{
	memset(p, 0, sizeof(*p));
	p->command_id = id;
	p->sequence_number = seq;
	if (id == SMPP_BIND_RECEIVER || id == SMPP_BIND_TRANSMITTER ||
	    id == SMPP_BIND_TRANSCEIVER)
		p->interface_version = SMPP_VERSION;
}

int
smpp_pdu_frame(const void *buf, size_t avail, uint32_t *len)
{
	if (avail < 4)
		return 0;
	*len = smpp_pdu_get32(buf);
	if (*len < SMPP_HEADER_LEN || *len > SMPP_PDU_MAX)
		return -1;
	return 1;
}

/*
 * §7.1 time format "YYMMDDhhmmsstnnp": 12 digits, tenths, the quarter
 * hours from UTC and p one of + - (absolute) or R (relative).
 */
static int
smpp_pdu_time_ok(const char *s)
{
	size_t	i;

	if (s[0] == '\0')
		return 1;
	if (strlen(s) != 16)
		return 0;
	for (i = 0; i < 15; i++)
		if (s[i] < '0' || s[i] > '9')
			return 0;
	return s[15] == '+' || s[15] == '-' || s[15] == 'R';
}

/* A C-Octet String of at most max octets, NUL included (§3.1). */
static uint32_t
smpp_pdu_get_cstr(const struct smpp_pdu_field *f, unsigned max,
    const uint8_t *b, size_t avail, char *dst, size_t *used,
    const char *pdu, char *err, size_t errlen)
{
	size_t	i, lim = avail < max ? avail : max;

	for (i = 0; i < lim; i++)
		if (b[i] == '\0')
			break;
	if (i == lim) {
		if (avail < max) {
			err_set(err, errlen, "%s: the body ends inside "
			    "%s", pdu, f->name);
			return SMPP_ESME_RINVCMDLEN;
		}
		err_set(err, errlen, "%s: %s longer than %u octets",
		    pdu, f->name, max - 1);
		return f->status;
	}
	memcpy(dst, b, i);
	dst[i] = '\0';
	*used = i + 1;
	if (f->kind == SMPP_K_TIME && !smpp_pdu_time_ok(dst)) {
		err_set(err, errlen, "%s: %s is not a §7.1 time", pdu,
		    f->name);
		return f->status;
	}
	return SMPP_ESME_ROK;
}

static uint32_t
smpp_pdu_get_tlvs(struct smpp_pdu *p, const uint8_t *b, size_t off,
    size_t len, const char *pdu, char *err, size_t errlen)
{
	const struct smpp_pdu_tlv	*t;
	uint8_t				*base = (uint8_t *)p;
	uint32_t			 v;
	uint16_t			 tag, tl;
	size_t				 i, n;

	while (off < len) {
		if (len - off < 4) {
			err_set(err, errlen, "%s: %zu octets left, "
			    "too few for a TLV", pdu, len - off);
			return SMPP_ESME_RINVOPTPARSTREAM;
		}
		tag = (uint16_t)(b[off] << 8 | b[off + 1]);
		tl = (uint16_t)(b[off + 2] << 8 | b[off + 3]);
		off += 4;
		if (tl > len - off) {
			err_set(err, errlen, "%s: TLV 0x%04x of %u "
			    "octets, %zu left", pdu, tag, tl, len - off);
			return SMPP_ESME_RINVOPTPARSTREAM;
		}
		if ((t = smpp_pdu_tlv(tag)) == NULL) {
			p->tlv_unknown++;
			off += tl;
			continue;
		}
		if (tl < t->min || tl > t->max) {
			err_set(err, errlen, "%s: %s of %u octets, not "
			    "%u..%u", pdu, t->name, tl, t->min, t->max);
			return SMPP_ESME_RINVPARLEN;
		}
		switch (t->kind) {
		case SMPP_K_INT1:
		case SMPP_K_INT2:
		case SMPP_K_INT4:
			for (v = 0, i = 0; i < tl; i++)
				v = v << 8 | b[off + i];
			if (t->kind == SMPP_K_INT1)
				base[t->off] = (uint8_t)v;
			else if (t->kind == SMPP_K_INT2) {
				uint16_t v16 = (uint16_t)v;
				memcpy(base + t->off, &v16, 2);
			} else
				memcpy(base + t->off, &v, 4);
			break;
		case SMPP_K_CSTR:
			/* Some SMSCs leave the NUL out; read both. */
			for (n = 0; n < tl && b[off + n] != '\0'; n++)
				;
			if (n >= t->max) {
				err_set(err, errlen, "%s: %s longer than "
				    "%u octets", pdu, t->name, t->max - 1);
				return SMPP_ESME_RINVPARLEN;
			}
			memcpy(base + t->off, b + off, n);
			base[t->off + n] = '\0';
			break;
		case SMPP_K_OSTR:
			memcpy(base + t->off, b + off, tl);
			memcpy(base + t->lenoff, &tl, 2);
			break;
		case SMPP_K_BUF: {
			const uint8_t *ptr = b + off;
			memcpy(base + t->off, &ptr, sizeof(ptr));
			memcpy(base + t->lenoff, &tl, 2);
			break;
		}
		case SMPP_K_FLAG:
			break;
		}
		p->tlv_present |= (uint64_t)1 << t->index;
		off += tl;
	}
	return SMPP_ESME_ROK;
}

uint32_t
smpp_pdu_unpack(struct smpp_pdu *p, const void *buf, size_t len, char *err,
    size_t errlen)
{
	const struct smpp_pdu_desc	*d;
	const struct smpp_pdu_ent	*e;
	const struct smpp_pdu_field	*f;
	const uint8_t			*b = buf;
	uint8_t				*base = (uint8_t *)p;
	uint32_t			 st;
	size_t				 off, used = 0;
	unsigned			 max;

	memset(p, 0, sizeof(*p));
	if (len < SMPP_HEADER_LEN) {
		err_set(err, errlen, "%zu octets, fewer than a header",
		    len);
		return SMPP_ESME_RINVCMDLEN;
	}
	p->command_length = smpp_pdu_get32(b);
	p->command_id = smpp_pdu_get32(b + 4);
	p->command_status = smpp_pdu_get32(b + 8);
	p->sequence_number = smpp_pdu_get32(b + 12);
	if (p->command_length != len || len > SMPP_PDU_MAX) {
		err_set(err, errlen, "command_length %u for a PDU of "
		    "%zu octets (limit %u)", p->command_length, len,
		    SMPP_PDU_MAX);
		return SMPP_ESME_RINVCMDLEN;
	}
	if ((d = smpp_pdu_desc(p->command_id)) == NULL) {
		err_set(err, errlen, "unknown command_id 0x%08x",
		    p->command_id);
		return SMPP_ESME_RINVCMDID;
	}
	off = SMPP_HEADER_LEN;
	if ((d->flags & SMPP_PF_RESP) && p->command_status != 0 &&
	    off == len)
		return SMPP_ESME_ROK;
	for (e = d->body; e->fi != SMPP_FI_END; e++) {
		f = &smpp_pdu_fields[e->fi];
		max = e->max ? e->max : f->max;
		if (off >= len) {
			err_set(err, errlen, "%s: the body ends before "
			    "%s", d->name, f->name);
			return SMPP_ESME_RINVCMDLEN;
		}
		switch (f->kind) {
		case SMPP_K_INT1:
			base[f->off] = b[off++];
			break;
		case SMPP_K_CSTR:
		case SMPP_K_TIME:
			st = smpp_pdu_get_cstr(f, max, b + off, len - off,
			    (char *)base + f->off, &used, d->name, err,
			    errlen);
			if (st != SMPP_ESME_ROK)
				return st;
			off += used;
			break;
		case SMPP_K_SM:
			p->sm_length = b[off++];
			if (p->sm_length > max) {
				err_set(err, errlen, "%s: sm_length %u "
				    "over %u", d->name, p->sm_length, max);
				return f->status;
			}
			if (p->sm_length > len - off) {
				err_set(err, errlen, "%s: sm_length %u, "
				    "%zu octets left", d->name, p->sm_length,
				    len - off);
				return SMPP_ESME_RINVCMDLEN;
			}
			memcpy(base + f->off, b + off, p->sm_length);
			off += p->sm_length;
			break;
		}
	}
	if (off < len && !(d->flags & SMPP_PF_TLV)) {
		err_set(err, errlen, "%s: %zu octets after the body",
		    d->name, len - off);
		return SMPP_ESME_RINVCMDLEN;
	}
	return smpp_pdu_get_tlvs(p, b, off, len, d->name, err, errlen);
}

/* An output cursor: writes stop, and ovf is set, at the end. */
struct smpp_pdu_out {
	uint8_t	*buf;
	size_t	 size;
	size_t	 off;
	int	 ovf;
};

static void
smpp_pdu_put(struct smpp_pdu_out *o, const void *p, size_t n)
{
	if (o->ovf || n > o->size - o->off) {
		o->ovf = 1;
		return;
	}
	if (n > 0)
		memcpy(o->buf + o->off, p, n);
	o->off += n;
}

static void
smpp_pdu_put_be(struct smpp_pdu_out *o, uint32_t v, int octets)
{
	uint8_t	b[4];
	int	i;

	for (i = 0; i < octets; i++)
		b[i] = (uint8_t)(v >> (8 * (octets - 1 - i)));
	smpp_pdu_put(o, b, (size_t)octets);
}

static int
smpp_pdu_put_tlvs(const struct smpp_pdu *p, struct smpp_pdu_out *o,
    const char *pdu, char *err, size_t errlen)
{
	const struct smpp_pdu_tlv	*t;
	const uint8_t			*base = (const uint8_t *)p;
	const uint8_t			*ptr;
	uint16_t			 v16, n16;
	uint32_t			 v32;
	size_t				 i, n;

	for (i = 0; i < NELEM(smpp_pdu_tlvs); i++) {
		t = &smpp_pdu_tlvs[i];
		if (!((p->tlv_present >> t->index) & 1))
			continue;
		smpp_pdu_put_be(o, t->tag, 2);
		switch (t->kind) {
		case SMPP_K_INT1:
			smpp_pdu_put_be(o, 1, 2);
			smpp_pdu_put_be(o, base[t->off], 1);
			break;
		case SMPP_K_INT2:
			memcpy(&v16, base + t->off, 2);
			smpp_pdu_put_be(o, 2, 2);
			smpp_pdu_put_be(o, v16, 2);
			break;
		case SMPP_K_INT4:
			memcpy(&v32, base + t->off, 4);
			smpp_pdu_put_be(o, 4, 2);
			smpp_pdu_put_be(o, v32, 4);
			break;
		case SMPP_K_CSTR:
			n = strnlen((const char *)base + t->off, t->max);
			if (n + 1 > t->max) {
				err_set(err, errlen, "%s: %s longer than "
				    "%u octets", pdu, t->name, t->max - 1);
				return -1;
			}
			smpp_pdu_put_be(o, (uint32_t)n + 1, 2);
			smpp_pdu_put(o, base + t->off, n + 1);
			break;
		case SMPP_K_OSTR:
		case SMPP_K_BUF:
			memcpy(&n16, base + t->lenoff, 2);
			if (n16 < t->min || n16 > t->max)
				return err_set(err, errlen, "%s: %s of %u "
				    "octets, not %u..%u", pdu, t->name, n16,
				    t->min, t->max);
			if (t->kind == SMPP_K_BUF)
				memcpy(&ptr, base + t->off, sizeof(ptr));
			else
				ptr = base + t->off;
			if (ptr == NULL && n16 > 0)
				return err_set(err, errlen, "%s: %s has no "
				    "octets", pdu, t->name);
			smpp_pdu_put_be(o, n16, 2);
			smpp_pdu_put(o, ptr, n16);
			break;
		case SMPP_K_FLAG:
			smpp_pdu_put_be(o, 0, 2);
			break;
		}
	}
	return 0;
}

int
smpp_pdu_pack(const struct smpp_pdu *p, uint8_t *buf, size_t bufsz,
    size_t *len, char *err, size_t errlen)
{
	const struct smpp_pdu_desc	*d;
	const struct smpp_pdu_ent	*e;
	const struct smpp_pdu_field	*f;
	const uint8_t			*base = (const uint8_t *)p;
	struct smpp_pdu_out		 o = { buf, bufsz, 0, 0 };
	const char			*s;
	size_t				 n;
	unsigned			 max;

	if ((d = smpp_pdu_desc(p->command_id)) == NULL)
		return err_set(err, errlen, "unknown command_id 0x%08x",
		    p->command_id);
	smpp_pdu_put_be(&o, 0, 4);	/* command_length, set below */
	smpp_pdu_put_be(&o, p->command_id, 4);
	smpp_pdu_put_be(&o, p->command_status, 4);
	smpp_pdu_put_be(&o, p->sequence_number, 4);
	/* A failed response goes without its body, as §4.4.2 says. */
	if ((d->flags & SMPP_PF_RESP) && p->command_status != 0)
		goto done;
	for (e = d->body; e->fi != SMPP_FI_END; e++) {
		f = &smpp_pdu_fields[e->fi];
		max = e->max ? e->max : f->max;
		switch (f->kind) {
		case SMPP_K_INT1:
			smpp_pdu_put(&o, base + f->off, 1);
			break;
		case SMPP_K_CSTR:
		case SMPP_K_TIME:
			s = (const char *)base + f->off;
			n = strnlen(s, f->store);
			if (n + 1 > max) {
				err_set(err, errlen, "%s: %s longer than "
				    "%u octets", d->name, f->name, max - 1);
				return -1;
			}
			if (f->kind == SMPP_K_TIME && !smpp_pdu_time_ok(s))
				return err_set(err, errlen, "%s: %s is not a "
				    "§7.1 time", d->name, f->name);
			smpp_pdu_put(&o, s, n + 1);
			break;
		case SMPP_K_SM:
			if (p->sm_length > max)
				return err_set(err, errlen, "%s: sm_length %u "
				    "over %u", d->name, p->sm_length, max);
			smpp_pdu_put(&o, &p->sm_length, 1);
			smpp_pdu_put(&o, base + f->off, p->sm_length);
			break;
		}
	}
	if (p->tlv_present != 0) {
		if (!(d->flags & SMPP_PF_TLV))
			return err_set(err, errlen, "%s takes no TLVs",
			    d->name);
		if (smpp_pdu_put_tlvs(p, &o, d->name, err, errlen) == -1)
			return -1;
	}
done:
	if (o.ovf || o.off > SMPP_PDU_MAX)
		return err_set(err, errlen, "%s: longer than the buffer of %zu "
		    "octets or the limit of %u", d->name, bufsz, SMPP_PDU_MAX);
	buf[0] = (uint8_t)(o.off >> 24);
	buf[1] = (uint8_t)(o.off >> 16);
	buf[2] = (uint8_t)(o.off >> 8);
	buf[3] = (uint8_t)o.off;
	*len = o.off;
	return 0;
}

/* snprintf-like appending: len counts what would have been written. */
struct smpp_pdu_text {
	char	*buf;
	size_t	 size;
	size_t	 len;
};

static void	smpp_pdu_text(struct smpp_pdu_text *, const char *, ...)
		    __attribute__((format(printf, 2, 3)));

static void
smpp_pdu_text(struct smpp_pdu_text *t, const char *fmt, ...)
{
	va_list	ap;
	int	n;
	size_t	room = t->len < t->size ? t->size - t->len : 0;

	va_start(ap, fmt);
	n = vsnprintf(room ? t->buf + t->len : NULL, room, fmt, ap);
	va_end(ap);
	if (n > 0)
		t->len += (size_t)n;
}

/* Octets as a quoted string when printable, else as hex. */
static void
smpp_pdu_text_bytes(struct smpp_pdu_text *t, const char *key,
    const uint8_t *b, size_t n)
{
	size_t	i;
	int	plain = 1;

	if (n == 0) {
		smpp_pdu_text(t, " %s=\"\"", key);
		return;
	}
	for (i = 0; i < n; i++)
		if (b[i] < 0x20 || b[i] > 0x7e || b[i] == '"' || b[i] == '\\')
			plain = 0;
	if (plain) {
		smpp_pdu_text(t, " %s=\"%.*s\"", key, (int)n,
		    (const char *)b);
		return;
	}
	smpp_pdu_text(t, " %s=hex:", key);
	for (i = 0; i < n; i++)
		smpp_pdu_text(t, "%02x", b[i]);
}

size_t
smpp_pdu_dump(const struct smpp_pdu *p, char *buf, size_t bufsz)
{
	const struct smpp_pdu_desc	*d = smpp_pdu_desc(p->command_id);
	const struct smpp_pdu_ent	*e;
	const struct smpp_pdu_field	*f;
	const struct smpp_pdu_tlv	*t;
	const uint8_t			*base = (const uint8_t *)p;
	const uint8_t			*ptr;
	struct smpp_pdu_text		 tx = { buf, bufsz, 0 };
	uint16_t			 v16, n16;
	uint32_t			 v32;
	size_t				 i;

	if (bufsz > 0)
		buf[0] = '\0';
	if (d == NULL)
		smpp_pdu_text(&tx, "command_id=0x%08x", p->command_id);
	else
		smpp_pdu_text(&tx, "%s", d->name);
	smpp_pdu_text(&tx, " seq=%u status=%s", p->sequence_number,
	    smpp_pdu_status_name(p->command_status));
	if (d == NULL)
		return tx.len;
	for (e = d->body; e->fi != SMPP_FI_END; e++) {
		f = &smpp_pdu_fields[e->fi];
		switch (f->kind) {
		case SMPP_K_INT1:
			smpp_pdu_text(&tx, " %s=%u", f->name, base[f->off]);
			break;
		case SMPP_K_CSTR:
		case SMPP_K_TIME:
			smpp_pdu_text_bytes(&tx, f->name, base + f->off,
			    strnlen((const char *)base + f->off, f->store));
			break;
		case SMPP_K_SM:
			smpp_pdu_text(&tx, " sm_length=%u", p->sm_length);
			smpp_pdu_text_bytes(&tx, f->name, base + f->off,
			    p->sm_length);
			break;
		}
	}
	for (i = 0; i < NELEM(smpp_pdu_tlvs); i++) {
		t = &smpp_pdu_tlvs[i];
		if (!((p->tlv_present >> t->index) & 1))
			continue;
		switch (t->kind) {
		case SMPP_K_INT1:
			smpp_pdu_text(&tx, " %s=%u", t->name, base[t->off]);
			break;
		case SMPP_K_INT2:
			memcpy(&v16, base + t->off, 2);
			smpp_pdu_text(&tx, " %s=%u", t->name, v16);
			break;
		case SMPP_K_INT4:
			memcpy(&v32, base + t->off, 4);
			smpp_pdu_text(&tx, " %s=%u", t->name, v32);
			break;
		case SMPP_K_CSTR:
			smpp_pdu_text_bytes(&tx, t->name, base + t->off,
			    strnlen((const char *)base + t->off, t->max));
			break;
		case SMPP_K_OSTR:
		case SMPP_K_BUF:
			memcpy(&n16, base + t->lenoff, 2);
			if (t->kind == SMPP_K_BUF)
				memcpy(&ptr, base + t->off, sizeof(ptr));
			else
				ptr = base + t->off;
			if (ptr == NULL)
				n16 = 0;
			smpp_pdu_text_bytes(&tx, t->name, ptr, n16);
			break;
		case SMPP_K_FLAG:
			smpp_pdu_text(&tx, " %s", t->name);
			break;
		}
	}
	if (p->tlv_unknown)
		smpp_pdu_text(&tx, " tlv_unknown=%u", p->tlv_unknown);
	return tx.len;
}
