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
 * SMS text: the GSM 7-bit default alphabet and its extension table
 * (3GPP TS 23.038 §6.2.1), UCS-2 as UTF-16BE, septet packing, the user
 * data header (3GPP TS 23.040 §9.2.3.24) and splitting long texts into
 * concatenated parts. Pure functions over buffers.
 */

#ifndef LM_GSM_H
#define LM_GSM_H

#include <stddef.h>
#include <stdint.h>

#define GSM_UD_MAX		140	/* TP-UD octets, TS 23.040 §9.2.3.16 */
#define GSM_SEPTETS_MAX		160	/* 7-bit characters in one SMS */
#define GSM_UCS2_MAX		70	/* UTF-16 units in one SMS */
#define GSM_CONCAT_SEPTETS	153	/* a part under a 6-octet UDH */
#define GSM_CONCAT_UNITS	67
#define GSM_CONCAT_OCTETS	134
#define GSM_PARTS_MAX		255	/* the concatenation IE counts to 255 */
#define GSM_UDH_MAX		GSM_UD_MAX	/* UDHL octet included */
#define GSM_ESC			0x1B	/* to the extension table */

/* Information elements, TS 23.040 §9.2.3.24. */
#define GSM_IEI_CONCAT8		0x00	/* 8-bit reference, n, i */
#define GSM_IEI_PORT8		0x04
#define GSM_IEI_PORT16		0x05	/* destination, source port */
#define GSM_IEI_CONCAT16	0x08	/* 16-bit reference, n, i */

enum gsm_coding {
	GSM_CODING_7BIT,	/* default alphabet, one septet per octet */
	GSM_CODING_8BIT,	/* binary */
	GSM_CODING_UCS2		/* UTF-16BE */
};

/*
 * Septets the UTF-8 text takes in the default alphabet (extension
 * characters count 2); -1 when it holds a character the alphabet lacks
 * or is not valid UTF-8.
 */
long	gsm_septets(const char *s, size_t len);

/* 1 when s is strict UTF-8 (RFC 3629), else 0. */
int	gsm_utf8_valid(const char *s, size_t len);

/* GSM_CODING_7BIT when gsm_septets() can take s, else GSM_CODING_UCS2. */
enum gsm_coding	gsm_choose(const char *s, size_t len);

/*
 * UTF-8 to septets, one per octet (0x00-0x7F; 0x1B before an extension
 * character). Returns the septets written, or -1 with the reason in err
 * (a character outside the alphabet, bad UTF-8, outsz too small).
 */
long	gsm_encode(const char *s, size_t len, uint8_t *out, size_t outsz,
	    char *err, size_t errlen);

/*
 * Septets (one per octet) to NUL-terminated UTF-8. An escape before a
 * code the extension table lacks yields the default table's character
 * (TS 23.038 §6.2.1.1); octets over 0x7F become U+FFFD. Returns the
 * length, or -1 when outsz cannot hold it all (out then holds what
 * fitted, whole characters only).
 */
long	gsm_decode(const uint8_t *sept, size_t n, char *out, size_t outsz);

/*
 * Pack n septets, TS 23.038 §6.1.2.1.1, starting fill bits (0-6) into
 * the first octet, as after a UDH (§9.2.3.24 of TS 23.040). Returns the
 * octets written; 0 if outsz is too small.
 */
size_t	gsm_pack(const uint8_t *sept, size_t n, unsigned fill, uint8_t *out,
	    size_t outsz);

/* Unpack n septets from packed octets after fill bits; returns how many. */
size_t	gsm_unpack(const uint8_t *in, size_t inlen, unsigned fill,
	    uint8_t *sept, size_t n);

/* Fill bits after a UDH of udh_len octets (UDHL included). */
unsigned	gsm_fill_bits(size_t udh_len);

/*
 * UTF-8 to UTF-16BE, characters past U+FFFF as surrogate pairs. Returns
 * the octets written, or -1 with the reason in err.
 */
long	gsm_ucs2_encode(const char *s, size_t len, uint8_t *out,
	    size_t outsz, char *err, size_t errlen);

/*
 * UTF-16BE to NUL-terminated UTF-8; a lone surrogate or a trailing odd
 * octet becomes U+FFFD. Returns the length or -1 as gsm_decode().
 */
long	gsm_ucs2_decode(const uint8_t *in, size_t n, char *out,
	    size_t outsz);

/* ISO 8859-1 to NUL-terminated UTF-8 (data_coding 3); as gsm_decode(). */
long	gsm_latin1_decode(const uint8_t *in, size_t n, char *out,
	    size_t outsz);

/*
 * What a user data header says, TS 23.040 §9.2.3.24: the concatenation
 * and port addressing elements; others are skipped.
 */
struct gsm_udh {
	size_t		len;		/* UDHL + 1: octets before the text */
	int		concat;		/* 1 when a concatenation IE was seen */
	unsigned	ref;		/* 8- or 16-bit reference */
	unsigned	total;		/* parts, 1..255 */
	unsigned	seq;		/* this part, 1..total */
	int		ports;		/* 1 with a port addressing IE */
	unsigned	dst_port;
	unsigned	src_port;
};

/*
 * Parse the UDH at the start of ud (len octets, UDHI set). 0 on success;
 * -1 when the header overruns the data or an element its own length,
 * or a concatenation IE is inconsistent (n = 0, i = 0 or i > n).
 */
int	gsm_udh_parse(const uint8_t *ud, size_t len, struct gsm_udh *h);

/*
 * One SMS of a split message: its UDH (UDHL octet first; udh_len 0 for
 * none) and its text, septets one per octet for 7-bit, else octets.
 */
struct gsm_part {
	uint8_t	udh[GSM_UDH_MAX];
	size_t	udh_len;
	uint8_t	data[GSM_UD_MAX * 8 / 7];
	size_t	data_len;
};

/*
 * Split a payload already in its coding (septets for 7-bit, UTF-16BE
 * for UCS-2, octets for 8-bit) into parts of one SMS each. ies are
 * information elements every part carries (e.g. 05 04 0B 84 23 F0 for
 * WAP Push, without the UDHL), may be NULL. When one SMS is not enough
 * each part gets a concatenation IE with reference ref (8-bit when
 * ref < 256, else 16-bit). 7-bit parts never end inside an escape pair,
 * UCS-2 parts never inside a surrogate pair. Returns the parts, or -1
 * with the reason in err when more than maxparts (or 255) are needed.
 */
int	gsm_split(enum gsm_coding coding, const uint8_t *payload, size_t len,
	    const uint8_t *ies, size_t ies_len, unsigned ref,
	    struct gsm_part *parts, size_t maxparts, char *err, size_t errlen);

/*
 * UTF-8 text to parts: the coding is gsm_choose()'s (stored in *coding),
 * then gsm_split() without extra elements. -1 with err as gsm_split().
 */
int	gsm_split_text(const char *s, size_t len, unsigned ref,
	    enum gsm_coding *coding, struct gsm_part *parts, size_t maxparts,
	    char *err, size_t errlen);

#endif
