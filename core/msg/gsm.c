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
 * SMS text codings (3GPP TS 23.038) and the user data header and
 * concatenation of 3GPP TS 23.040.
 */

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "err.h"
#include "gsm.h"
#include "utf8.h"

/* TS 23.038 §6.2.1: the default alphabet, septet to Unicode. */
static const uint16_t gsm_default[128] = {
	0x0040, 0x00A3, 0x0024, 0x00A5, 0x00E8, 0x00E9, 0x00F9, 0x00EC,
	0x00F2, 0x00C7, 0x000A, 0x00D8, 0x00F8, 0x000D, 0x00C5, 0x00E5,
	0x0394, 0x005F, 0x03A6, 0x0393, 0x039B, 0x03A9, 0x03A0, 0x03A8,
	0x03A3, 0x0398, 0x039E, 0x00A0, 0x00C6, 0x00E6, 0x00DF, 0x00C9,
	0x0020, 0x0021, 0x0022, 0x0023, 0x00A4, 0x0025, 0x0026, 0x0027,
	0x0028, 0x0029, 0x002A, 0x002B, 0x002C, 0x002D, 0x002E, 0x002F,
	0x0030, 0x0031, 0x0032, 0x0033, 0x0034, 0x0035, 0x0036, 0x0037,
	0x0038, 0x0039, 0x003A, 0x003B, 0x003C, 0x003D, 0x003E, 0x003F,
	0x00A1, 0x0041, 0x0042, 0x0043, 0x0044, 0x0045, 0x0046, 0x0047,
	0x0048, 0x0049, 0x004A, 0x004B, 0x004C, 0x004D, 0x004E, 0x004F,
	0x0050, 0x0051, 0x0052, 0x0053, 0x0054, 0x0055, 0x0056, 0x0057,
	0x0058, 0x0059, 0x005A, 0x00C4, 0x00D6, 0x00D1, 0x00DC, 0x00A7,
	0x00BF, 0x0061, 0x0062, 0x0063, 0x0064, 0x0065, 0x0066, 0x0067,
	0x0068, 0x0069, 0x006A, 0x006B, 0x006C, 0x006D, 0x006E, 0x006F,
	0x0070, 0x0071, 0x0072, 0x0073, 0x0074, 0x0075, 0x0076, 0x0077,
	0x0078, 0x0079, 0x007A, 0x00E4, 0x00F6, 0x00F1, 0x00FC, 0x00E0
};

/* TS 23.038 §6.2.1.1: the extension table, after an escape. */
static const struct {
	uint8_t		sept;
	uint16_t	cp;
} gsm_ext[] = {
	{ 0x0A, 0x000C }, { 0x14, 0x005E }, { 0x28, 0x007B },
	{ 0x29, 0x007D }, { 0x2F, 0x005C }, { 0x3C, 0x005B },
	{ 0x3D, 0x007E }, { 0x3E, 0x005D }, { 0x40, 0x007C },
	{ 0x65, 0x20AC }
};

#define GSM_NEXT	(sizeof(gsm_ext) / sizeof(gsm_ext[0]))
#define GSM_REPLACEMENT	0xFFFD

/* The septets of cp: 1, 2 (escape first) or 0 when it has none. */
static int
gsm_lookup(uint32_t cp, uint8_t out[2])
{
	size_t	i;

	for (i = 0; i < 128; i++)
		if (gsm_default[i] == cp && i != GSM_ESC) {
			out[0] = (uint8_t)i;
			return 1;
		}
	for (i = 0; i < GSM_NEXT; i++)
		if (gsm_ext[i].cp == cp) {
			out[0] = GSM_ESC;
			out[1] = gsm_ext[i].sept;
			return 2;
		}
	return 0;
}

long
gsm_septets(const char *s, size_t len)
{
	const uint8_t	*u = (const uint8_t *)s;
	uint8_t		 sept[2];
	uint32_t	 cp;
	size_t		 i = 0;
	long		 n = 0;
	int		 k, m;

	while (i < len) {
		if ((m = utf8_decode(u + i, len - i, &cp)) < 0)
			return -1;
		i += (size_t)m;
		if ((k = gsm_lookup(cp, sept)) == 0)
			return -1;
		n += k;
	}
	return n;
}

int
gsm_utf8_valid(const char *s, size_t len)
{
	return utf8_bad(s, len) < 0;
}

enum gsm_coding
gsm_choose(const char *s, size_t len)
{
	return gsm_septets(s, len) >= 0 ? GSM_CODING_7BIT : GSM_CODING_UCS2;
}

long
gsm_encode(const char *s, size_t len, uint8_t *out, size_t outsz,
    char *err, size_t errlen)
{
	const uint8_t	*u = (const uint8_t *)s;
	uint8_t		 sept[2];
	uint32_t	 cp;
	size_t		 i = 0, n = 0;
	int		 k, m;

	while (i < len) {
		if ((m = utf8_decode(u + i, len - i, &cp)) < 0)
			return err_set(err, errlen, "bad UTF-8 at octet %zu",
			    i);
		i += (size_t)m;
		if ((k = gsm_lookup(cp, sept)) == 0) {
			err_set(err, errlen, "U+%04X is not in the GSM 7-bit "
			    "alphabet", (unsigned)cp);
			return -1;
		}
		if ((size_t)k > outsz - n) {
			err_set(err, errlen, "more than %zu septets", outsz);
			return -1;
		}
		memcpy(out + n, sept, (size_t)k);
		n += (size_t)k;
	}
	return (long)n;
}

/* UTF-8 output that stops before a character that does not fit. */
struct gsm_out {
	char	*buf;
	size_t	 size;
	size_t	 len;
	int	 full;
};

static void
gsm_put(struct gsm_out *o, uint32_t cp)
{
	char	b[4];
	size_t	n;

	/* Every caller passes a scalar value; surrogates became U+FFFD. */
	n = (size_t)utf8_encode(cp, b);
	if (o->full || o->size == 0 || o->size - 1 - o->len < n) {
		o->full = 1;
		return;
	}
	memcpy(o->buf + o->len, b, n);
	o->len += n;
}

static long
gsm_out_end(struct gsm_out *o)
{
	if (o->size > 0)
		o->buf[o->len] = '\0';
	return o->full ? -1 : (long)o->len;
}

long
gsm_decode(const uint8_t *sept, size_t n, char *out, size_t outsz)
{
	struct gsm_out	o = { out, outsz, 0, 0 };
	size_t		i, k;
	uint32_t	cp;

	for (i = 0; i < n && !o.full; i++) {
		if (sept[i] > 0x7F) {
			gsm_put(&o, GSM_REPLACEMENT);
			continue;
		}
		if (sept[i] != GSM_ESC) {
			gsm_put(&o, gsm_default[sept[i]]);
			continue;
		}
		if (++i == n)
			break;		/* a lone escape at the end */
		if (sept[i] > 0x7F) {
			gsm_put(&o, GSM_REPLACEMENT);
			continue;
		}
		cp = sept[i] == GSM_ESC ? 0x20 : gsm_default[sept[i]];
		for (k = 0; k < GSM_NEXT; k++)
			if (gsm_ext[k].sept == sept[i])
				cp = gsm_ext[k].cp;
		gsm_put(&o, cp);
	}
	return gsm_out_end(&o);
}

unsigned
gsm_fill_bits(size_t udh_len)
{
	return (unsigned)((7 - (udh_len * 8) % 7) % 7);
}

size_t
gsm_pack(const uint8_t *sept, size_t n, unsigned fill, uint8_t *out,
    size_t outsz)
{
	size_t		need = (fill + 7 * n + 7) / 8, bit, i;

	if (need > outsz || fill > 6)
		return 0;
	memset(out, 0, need);
	for (i = 0, bit = fill; i < n; i++, bit += 7) {
		out[bit / 8] |= (uint8_t)((sept[i] & 0x7F) << (bit % 8));
		if (bit % 8 > 1)
			out[bit / 8 + 1] |= (uint8_t)((sept[i] & 0x7F) >>
			    (8 - bit % 8));
	}
	return need;
}

size_t
gsm_unpack(const uint8_t *in, size_t inlen, unsigned fill, uint8_t *sept,
    size_t n)
{
	size_t		i, bit;
	unsigned	v;

	if (fill > 6)
		return 0;
	for (i = 0, bit = fill; i < n; i++, bit += 7) {
		if ((bit + 6) / 8 >= inlen)
			break;
		v = in[bit / 8] >> (bit % 8);
		if (bit % 8 > 1)
			v |= (unsigned)in[bit / 8 + 1] << (8 - bit % 8);
		sept[i] = (uint8_t)(v & 0x7F);
	}
	return i;
}

long
gsm_ucs2_encode(const char *s, size_t len, uint8_t *out, size_t outsz,
    char *err, size_t errlen)
{
	const uint8_t	*u = (const uint8_t *)s;
	uint32_t	 cp, hi, lo;
	size_t		 i = 0, n = 0;
	int		 m;

	while (i < len) {
		if ((m = utf8_decode(u + i, len - i, &cp)) < 0)
			return err_set(err, errlen, "bad UTF-8 at octet %zu",
			    i);
		i += (size_t)m;
		if (outsz < n || outsz - n < (cp > 0xFFFF ? 4u : 2u)) {
			err_set(err, errlen, "more than %zu octets of UCS-2",
			    outsz);
			return -1;
		}
		if (cp > 0xFFFF) {
			hi = 0xD800 + ((cp - 0x10000) >> 10);
			lo = 0xDC00 + ((cp - 0x10000) & 0x3FF);
			out[n++] = (uint8_t)(hi >> 8);
			out[n++] = (uint8_t)hi;
			out[n++] = (uint8_t)(lo >> 8);
			out[n++] = (uint8_t)lo;
		} else {
			out[n++] = (uint8_t)(cp >> 8);
			out[n++] = (uint8_t)cp;
		}
	}
	return (long)n;
}

long
gsm_ucs2_decode(const uint8_t *in, size_t n, char *out, size_t outsz)
{
	struct gsm_out	o = { out, outsz, 0, 0 };
	uint32_t	u, lo;
	size_t		i;

	for (i = 0; i + 1 < n && !o.full; i += 2) {
		u = (uint32_t)in[i] << 8 | in[i + 1];
		if (u >= 0xD800 && u <= 0xDBFF && i + 3 < n) {
			lo = (uint32_t)in[i + 2] << 8 | in[i + 3];
			if (lo >= 0xDC00 && lo <= 0xDFFF) {
				gsm_put(&o, 0x10000 + ((u - 0xD800) << 10) +
				    (lo - 0xDC00));
				i += 2;
				continue;
			}
		}
		if (u >= 0xD800 && u <= 0xDFFF)
			u = GSM_REPLACEMENT;
		gsm_put(&o, u);
	}
	if (n % 2 == 1)
		gsm_put(&o, GSM_REPLACEMENT);
	return gsm_out_end(&o);
}

long
gsm_latin1_decode(const uint8_t *in, size_t n, char *out, size_t outsz)
{
	struct gsm_out	o = { out, outsz, 0, 0 };
	size_t		i;

	for (i = 0; i < n && !o.full; i++)
		gsm_put(&o, in[i]);
	return gsm_out_end(&o);
}

int
gsm_udh_parse(const uint8_t *ud, size_t len, struct gsm_udh *h)
{
	size_t		end, i, iel;
	const uint8_t	*v;

	memset(h, 0, sizeof(*h));
	if (len < 1 || (size_t)ud[0] + 1 > len)
		return -1;
	end = (size_t)ud[0] + 1;
	h->len = end;
	for (i = 1; i < end; i += 2 + iel) {
		if (end - i < 2)
			return -1;
		iel = ud[i + 1];
		if (end - i - 2 < iel)
			return -1;
		v = ud + i + 2;
		switch (ud[i]) {
		case GSM_IEI_CONCAT8:
		case GSM_IEI_CONCAT16:
			if (iel != (ud[i] == GSM_IEI_CONCAT8 ? 3u : 4u))
				return -1;
			if (ud[i] == GSM_IEI_CONCAT8)
				h->ref = v[0];
			else {
				h->ref = (unsigned)v[0] << 8 | v[1];
				v++;
			}
			h->total = v[1];
			h->seq = v[2];
			if (h->total == 0 || h->seq == 0 || h->seq > h->total)
				return -1;
			h->concat = 1;
			break;
		case GSM_IEI_PORT8:
			if (iel != 2)
				return -1;
			h->dst_port = v[0];
			h->src_port = v[1];
			h->ports = 1;
			break;
		case GSM_IEI_PORT16:
			if (iel != 4)
				return -1;
			h->dst_port = (unsigned)v[0] << 8 | v[1];
			h->src_port = (unsigned)v[2] << 8 | v[3];
			h->ports = 1;
			break;
		}
	}
	return 0;
}

/* Characters (septets or octets) one part carries under a UDH. */
static size_t
gsm_capacity(enum gsm_coding coding, size_t udh_len)
{
	if (udh_len >= GSM_UD_MAX)
		return 0;
	if (coding == GSM_CODING_7BIT)
		return (GSM_UD_MAX * 8 - udh_len * 8) / 7;
	if (coding == GSM_CODING_UCS2)
		return (GSM_UD_MAX - udh_len) & ~(size_t)1;
	return GSM_UD_MAX - udh_len;
}

int
gsm_split(enum gsm_coding coding, const uint8_t *payload, size_t len,
    const uint8_t *ies, size_t ies_len, unsigned ref,
    struct gsm_part *parts, size_t maxparts, char *err, size_t errlen)
{
	size_t	udh1, udhn, cap, off, take, n, i, k, cie;
	uint8_t	u;

	if (maxparts > GSM_PARTS_MAX)
		maxparts = GSM_PARTS_MAX;
	if (coding == GSM_CODING_UCS2 && len % 2 != 0)
		return err_set(err, errlen, "UCS-2 of an odd %zu octets", len);
	cie = ref < 256 ? 5 : 6;
	if (ies_len > GSM_UD_MAX - 2 - 1 - cie) {
		err_set(err, errlen, "a UDH of %zu octets leaves no room",
		    1 + ies_len + cie);
		return -1;
	}
	udh1 = ies_len ? 1 + ies_len : 0;
	udhn = 1 + ies_len + cie;
	if (len <= gsm_capacity(coding, udh1)) {
		if (maxparts < 1)
			return err_set(err, errlen, "no room for a part");
		memset(&parts[0], 0, sizeof(parts[0]));
		if (udh1) {
			parts[0].udh[0] = (uint8_t)ies_len;
			memcpy(parts[0].udh + 1, ies, ies_len);
			parts[0].udh_len = udh1;
		}
		if (len > 0)
			memcpy(parts[0].data, payload, len);
		parts[0].data_len = len;
		return 1;
	}
	cap = gsm_capacity(coding, udhn);
	for (n = 0, off = 0; off < len; n++, off += take) {
		take = len - off < cap ? len - off : cap;
		if (off + take < len) {
			if (coding == GSM_CODING_7BIT &&
			    payload[off + take - 1] == GSM_ESC)
				take--;
			else if (coding == GSM_CODING_UCS2 &&
			    (payload[off + take - 2] & 0xFC) == 0xD8)
				take -= 2;
		}
		if (n == maxparts) {
			err_set(err, errlen, "more than %zu parts", maxparts);
			return -1;
		}
		memset(&parts[n], 0, sizeof(parts[n]));
		memcpy(parts[n].data, payload + off, take);
		parts[n].data_len = take;
	}
	for (i = 0; i < n; i++) {
		u = (uint8_t)(ies_len + cie);
		parts[i].udh[0] = u;
		if (ies_len)
			memcpy(parts[i].udh + 1, ies, ies_len);
		k = 1 + ies_len;
		if (cie == 5) {
			parts[i].udh[k++] = GSM_IEI_CONCAT8;
			parts[i].udh[k++] = 3;
		} else {
			parts[i].udh[k++] = GSM_IEI_CONCAT16;
			parts[i].udh[k++] = 4;
			parts[i].udh[k++] = (uint8_t)(ref >> 8);
		}
		parts[i].udh[k++] = (uint8_t)ref;
		parts[i].udh[k++] = (uint8_t)n;
		parts[i].udh[k++] = (uint8_t)(i + 1);
		parts[i].udh_len = k;
	}
	return (int)n;
}

int
gsm_split_text(const char *s, size_t len, unsigned ref,
    enum gsm_coding *coding, struct gsm_part *parts, size_t maxparts,
    char *err, size_t errlen)
{
	static const size_t	 most = GSM_PARTS_MAX * GSM_UD_MAX * 8 / 7;
	uint8_t			 buf[GSM_PARTS_MAX * GSM_UD_MAX * 8 / 7];
	long			 n;

	*coding = gsm_choose(s, len);
	if (*coding == GSM_CODING_7BIT)
		n = gsm_encode(s, len, buf, most, err, errlen);
	else
		n = gsm_ucs2_encode(s, len, buf, most, err, errlen);
	if (n < 0)
		return -1;
	return gsm_split(*coding, buf, (size_t)n, NULL, 0, ref, parts,
	    maxparts, err, errlen);
}
