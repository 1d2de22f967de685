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
 * Photo header sniffer: one small reader per format, each walking only
 * headers and chunk or marker structure, never pixel data.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "exif.h"
#include "photo_probe.h"

struct photo_probe_fmt {
	enum photo_format	 format;
	const char		*name;
	const char		*magic;
	size_t			 magiclen;
	int			(*probe)(const uint8_t *, size_t,
				    struct photo_info *, char *, size_t);
};

static int	photo_probe_jpeg(const uint8_t *, size_t, struct photo_info *,
		    char *, size_t);
static int	photo_probe_png(const uint8_t *, size_t, struct photo_info *,
		    char *, size_t);
static int	photo_probe_gif(const uint8_t *, size_t, struct photo_info *,
		    char *, size_t);
static int	photo_probe_bmp(const uint8_t *, size_t, struct photo_info *,
		    char *, size_t);
static int	photo_probe_webp(const uint8_t *, size_t, struct photo_info *,
		    char *, size_t);

/* Signatures: T.81 B.1.1.2 SOI, PNG 5.2, GIF89a section 17, BMP, RIFF. */
static const struct photo_probe_fmt photo_probe_fmts[] = {
	{ PHOTO_FORMAT_JPEG, "JPEG", "\xff\xd8\xff", 3, photo_probe_jpeg },
	{ PHOTO_FORMAT_PNG, "PNG", "\x89PNG\r\n\x1a\n", 8, photo_probe_png },
	{ PHOTO_FORMAT_GIF, "GIF", "GIF8", 4, photo_probe_gif },
	{ PHOTO_FORMAT_BMP, "BMP", "BM", 2, photo_probe_bmp },
	{ PHOTO_FORMAT_WEBP, "WebP", "RIFF", 4, photo_probe_webp },
};

#define PHOTO_NFMTS (sizeof(photo_probe_fmts) / sizeof(photo_probe_fmts[0]))

static uint32_t
photo_probe_be16(const uint8_t *p)
{
	return (uint32_t)p[0] << 8 | p[1];
}

static uint32_t
photo_probe_be32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
	    (uint32_t)p[2] << 8 | p[3];
}

static uint32_t
photo_probe_le16(const uint8_t *p)
{
	return (uint32_t)p[1] << 8 | p[0];
}

static uint32_t
photo_probe_le24(const uint8_t *p)
{
	return (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

static uint32_t
photo_probe_le32(const uint8_t *p)
{
	return (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[1] << 8 | p[0];
}

/* An EXIF block that cannot be read leaves the photo upright. */
static void
photo_probe_exif(const uint8_t *p, size_t len, struct photo_info *info)
{
	int	o;

	if (exif_orientation(p, len, &o, NULL, 0) == 0)
		info->orientation = o;
}

/*
 * JPEG (ITU-T T.81 annex B): markers up to the first SOS; the frame
 * header gives the size, the first Exif APP1 the orientation. After the
 * scan headers the entropy-coded data can only hold 0xFF followed by
 * 0x00 or RSTn, so the first FF D9 is the end of the image: without it
 * the file was cut short.
 */
static int
photo_probe_jpeg(const uint8_t *p, size_t len, struct photo_info *info,
    char *err, size_t errlen)
{
	size_t		 pos = 2, seg;
	const uint8_t	*q;
	int		 m, sof = 0, exif = 0;

	for (;;) {
		if (pos >= len)
			goto truncated;
		if (p[pos] != 0xff) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt JPEG: no marker at offset %zu", pos);
		}
		while (pos < len && p[pos] == 0xff)
			pos++;
		if (pos >= len)
			goto truncated;
		m = p[pos++];
		if (m == 0x01 || (m >= 0xd0 && m <= 0xd7))
			continue;	/* TEM, RSTn: no length */
		if (m == 0x00 || m == 0xd8 || m == 0xd9) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt JPEG: marker "
			    "FF%02X before the frame header", m);
		}
		if (len - pos < 2)
			goto truncated;
		seg = photo_probe_be16(p + pos);
		if (seg < 2) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt JPEG: segment FF%02X length %zu", m, seg);
		}
		if (len - pos < seg)
			goto truncated;
		q = p + pos + 2;
		seg -= 2;
		if (m >= 0xc0 && m <= 0xcf && m != 0xc4 && m != 0xc8 &&
		    m != 0xcc) {
			if (sof)
				goto next;	/* the decoder checks it */
			/* Huffman baseline, extended, progressive, lossless. */
			if (m > 0xc3) {
				return err_code(PHOTO_ERR_INPUT, err, errlen,
				    "unsupported JPEG "
				    "coding (SOF%d: arithmetic or "
				    "hierarchical)", m - 0xc0);
			}
			if (seg < 6 || seg < 6 + 3 * (size_t)q[5] ||
			    q[5] == 0) {
				return err_code(PHOTO_ERR_INPUT, err, errlen,
				    "corrupt JPEG: bad frame header");
			}
			info->depth = q[0];
			info->height = (int)photo_probe_be16(q + 1);
			info->width = (int)photo_probe_be16(q + 3);
			info->components = q[5];
			info->progressive = m == 0xc2;
			sof = 1;
		} else if (m == 0xe1 && !exif && seg >= 6 &&
		    memcmp(q, "Exif\0\0", 6) == 0) {
			photo_probe_exif(q, seg, info);
			exif = 1;
		} else if (m == 0xda) {
			if (!sof) {
				return err_code(PHOTO_ERR_INPUT, err, errlen,
				    "corrupt JPEG: "
				    "scan before the frame header");
			}
			pos += seg + 2;
			break;
		}
 next:
		pos += seg + 2;
	}
	for (; pos + 1 < len; pos++)
		if (p[pos] == 0xff && p[pos + 1] == 0xd9)
			return PHOTO_OK;
	return err_code(PHOTO_ERR_INPUT, err, errlen,
	    "truncated JPEG: no end-of-image marker");
 truncated:
	return err_code(PHOTO_ERR_INPUT, err, errlen, "truncated JPEG header");
}

/*
 * PNG (ISO/IEC 15948 sections 5 and 11): IHDR must come first; then
 * walk the chunk lengths to IEND, which also proves the file complete.
 * The CRCs are left to the decoder (AV_EF_CRCCHECK).
 */
static int
photo_probe_png(const uint8_t *p, size_t len, struct photo_info *info,
    char *err, size_t errlen)
{
	static const char	 depths[7][6] = {
		[0] = { 1, 2, 4, 8, 16 }, [2] = { 8, 16 },
		[3] = { 1, 2, 4, 8 }, [4] = { 8, 16 }, [6] = { 8, 16 },
	};
	static const int	 chans[7] = { 1, 0, 3, 1, 2, 0, 4 };
	size_t			 pos, clen;
	uint32_t		 w, h;
	int			 depth, ct, i, ok = 0, idat = 0;

	if (len < 8 + 8 + 13 + 4) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated PNG header");
	}
	if (photo_probe_be32(p + 8) != 13 || memcmp(p + 12, "IHDR", 4) != 0) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt PNG: IHDR is not the first chunk");
	}
	w = photo_probe_be32(p + 16);
	h = photo_probe_be32(p + 20);
	depth = p[24];
	ct = p[25];
	if (ct <= 6)
		for (i = 0; i < 6; i++)
			if (depths[ct][i] == depth && depth != 0)
				ok = 1;
	if (!ok || p[26] != 0 || p[27] != 0 || p[28] > 1) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt PNG: bad IHDR (depth %d,"
		    " colour type %d)", depth, ct);
	}
	info->width = w > PHOTO_MAX_DIM ? PHOTO_MAX_DIM + 1 : (int)w;
	info->height = h > PHOTO_MAX_DIM ? PHOTO_MAX_DIM + 1 : (int)h;
	if (w > PHOTO_MAX_DIM || h > PHOTO_MAX_DIM) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "photo is %ux%u pixels (%d..%d "
		    "allowed)", w, h, PHOTO_MIN_DIM, PHOTO_MAX_DIM);
	}
	info->depth = depth;
	info->components = chans[ct];
	info->alpha = ct == 4 || ct == 6;
	info->progressive = p[28];
	for (pos = 8; ; pos += 12 + clen) {
		if (len - pos < 12)
			break;
		clen = photo_probe_be32(p + pos);
		if (clen > 0x7fffffff || len - pos - 12 < clen)
			break;
		if (memcmp(p + pos + 4, "IDAT", 4) == 0)
			idat = 1;
		else if (memcmp(p + pos + 4, "tRNS", 4) == 0)
			info->alpha = 1;
		else if (memcmp(p + pos + 4, "eXIf", 4) == 0)
			photo_probe_exif(p + pos + 8, clen, info);
		else if (memcmp(p + pos + 4, "IEND", 4) == 0) {
			if (idat)
				return PHOTO_OK;
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt PNG: no image data");
		}
	}
	return err_code(PHOTO_ERR_INPUT, err, errlen,
	    "truncated PNG: no IEND chunk");
}

/* Skip GIF data sub-blocks (GIF89a section 15); 0 at the terminator. */
static int
photo_probe_gif_blocks(const uint8_t *p, size_t len, size_t *pos)
{
	while (*pos < len) {
		if (p[*pos] == 0) {
			(*pos)++;
			return 0;
		}
		*pos += 1 + (size_t)p[*pos];
	}
	return -1;
}

/*
 * GIF (GIF89a sections 17-22): the logical screen is what the decoder
 * draws into; walk extensions up to the end of the first image's data.
 */
static int
photo_probe_gif(const uint8_t *p, size_t len, struct photo_info *info,
    char *err, size_t errlen)
{
	size_t	pos;

	if (len < 13) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated GIF header");
	}
	if (memcmp(p, "GIF87a", 6) != 0 && memcmp(p, "GIF89a", 6) != 0) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt GIF: unknown version");
	}
	info->width = (int)photo_probe_le16(p + 6);
	info->height = (int)photo_probe_le16(p + 8);
	info->components = 3;
	info->depth = 8;
	pos = 13;
	if (p[10] & 0x80)
		pos += 3 * ((size_t)2 << (p[10] & 7));
	while (pos < len) {
		switch (p[pos]) {
		case 0x21:	/* extension: label, sub-blocks */
			if (len - pos >= 2 && p[pos + 1] == 0xf9)
				info->alpha = 1; /* a transparent index? */
			pos += 2;
			if (photo_probe_gif_blocks(p, len, &pos) == -1)
				goto truncated;
			break;
		case 0x2c:	/* image descriptor, LCT, LZW size, data */
			if (len - pos < 10)
				goto truncated;
			info->progressive = (p[pos + 9] & 0x40) != 0;
			if (p[pos + 9] & 0x80)
				pos += 3 * ((size_t)2 << (p[pos + 9] & 7));
			pos += 11;
			if (pos > len ||
			    photo_probe_gif_blocks(p, len, &pos) == -1)
				goto truncated;
			return PHOTO_OK;
		case 0x3b:
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt GIF: no image");
		default:
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt GIF: unknown "
			    "block 0x%02x at offset %zu", p[pos], pos);
		}
	}
 truncated:
	return err_code(PHOTO_ERR_INPUT, err, errlen, "truncated GIF");
}

/*
 * BMP: BITMAPFILEHEADER, then a BITMAPCOREHEADER (12 bytes, OS/2 1.x)
 * or a BITMAPINFOHEADER and its successors (40..124 bytes). A negative
 * height means rows top-down. Uncompressed pixel data must be present
 * in full.
 */
static int
photo_probe_bmp(const uint8_t *p, size_t len, struct photo_info *info,
    char *err, size_t errlen)
{
	uint32_t	hsize, off, bpp, comp = 0;
	int64_t		w, h;
	uint64_t	need;

	if (len < 18) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated BMP header");
	}
	hsize = photo_probe_le32(p + 14);
	off = photo_probe_le32(p + 10);
	if (hsize != 12 && (hsize < 40 || hsize > 124)) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt BMP: header size %u",
		    hsize);
	}
	if (len - 14 < hsize) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated BMP header");
	}
	if (hsize == 12) {
		w = photo_probe_le16(p + 18);
		h = photo_probe_le16(p + 20);
		bpp = photo_probe_le16(p + 24);
	} else {
		w = (int32_t)photo_probe_le32(p + 18);
		h = (int32_t)photo_probe_le32(p + 22);
		bpp = photo_probe_le16(p + 28);
		comp = photo_probe_le32(p + 30);
	}
	if (h < 0)
		h = -h;
	if (w < PHOTO_MIN_DIM || w > PHOTO_MAX_DIM || h < PHOTO_MIN_DIM ||
	    h > PHOTO_MAX_DIM) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "photo is %lldx%lld pixels "
		    "(%d..%d allowed)", (long long)w, (long long)h,
		    PHOTO_MIN_DIM, PHOTO_MAX_DIM);
	}
	info->width = (int)w;
	info->height = (int)h;
	info->depth = (int)bpp;
	info->components = bpp <= 8 ? 3 : bpp == 32 ? 4 : 3;
	info->alpha = bpp == 32;
	if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 &&
	    bpp != 32) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt BMP: %u bits per pixel",
		    bpp);
	}
	if (off < 14 + hsize || off > len) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated BMP: pixel data at "
		    "offset %u of %zu bytes", off, len);
	}
	/* BI_RGB and BI_BITFIELDS: rows padded to 4 bytes. */
	if (comp == 0 || comp == 3) {
		need = ((uint64_t)w * bpp + 31) / 32 * 4 * (uint64_t)h;
		if (need > len - off) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "truncated BMP: %llu bytes of pixels, %zu present",
			    (unsigned long long)need, len - off);
		}
	}
	return PHOTO_OK;
}

/*
 * WebP (RFC 9649): a RIFF container whose first chunk is VP8 (lossy,
 * RFC 6386 section 9.1), VP8L (lossless) or VP8X (extended: canvas size
 * and flags, then an optional EXIF chunk among the others).
 */
static int
photo_probe_webp(const uint8_t *p, size_t len, struct photo_info *info,
    char *err, size_t errlen)
{
	size_t		 riff, pos, clen;
	const uint8_t	*q;
	uint32_t	 v;

	if (len < 12 || memcmp(p + 8, "WEBP", 4) != 0) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    len < 12 ? "truncated RIFF "
		    "header" : "not an image: a RIFF file but not WebP");
	}
	riff = photo_probe_le32(p + 4);
	if (riff < 4 || riff > len - 8) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated WebP: RIFF size %zu, "
		    "%zu bytes present", riff, len - 8);
	}
	len = riff + 8;
	if (len < 20 || (clen = photo_probe_le32(p + 16)) > len - 20) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "truncated WebP header");
	}
	q = p + 20;
	info->components = 3;
	info->depth = 8;
	if (memcmp(p + 12, "VP8 ", 4) == 0) {
		if (clen < 10 || (q[0] & 1) != 0 ||
		    memcmp(q + 3, "\x9d\x01\x2a", 3) != 0) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt WebP: bad VP8 key frame header");
		}
		info->width = (int)(photo_probe_le16(q + 6) & 0x3fff);
		info->height = (int)(photo_probe_le16(q + 8) & 0x3fff);
		return PHOTO_OK;
	}
	if (memcmp(p + 12, "VP8L", 4) == 0) {
		if (clen < 5 || q[0] != 0x2f) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "corrupt WebP: bad VP8L header");
		}
		v = photo_probe_le32(q + 1);
		info->width = (int)(v & 0x3fff) + 1;
		info->height = (int)(v >> 14 & 0x3fff) + 1;
		info->alpha = (v >> 28 & 1) != 0;
		info->components = 4;
		return PHOTO_OK;
	}
	if (memcmp(p + 12, "VP8X", 4) != 0 || clen < 10) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "corrupt WebP: unknown first chunk");
	}
	if (q[0] & 0x02) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "animated WebP is not supported");
	}
	info->alpha = (q[0] & 0x10) != 0;
	info->width = (int)photo_probe_le24(q + 4) + 1;
	info->height = (int)photo_probe_le24(q + 7) + 1;
	/* Chunks are padded to an even size. */
	for (pos = 12; pos < len && len - pos >= 8;
	    pos += 8 + clen + (clen & 1)) {
		clen = photo_probe_le32(p + pos + 4);
		if (clen > len - pos - 8) {
			return err_code(PHOTO_ERR_INPUT, err, errlen,
			    "truncated WebP chunk");
		}
		if (memcmp(p + pos, "EXIF", 4) == 0)
			photo_probe_exif(p + pos + 8, clen, info);
	}
	return PHOTO_OK;
}

int
photo_probe(const void *buf, size_t len, struct photo_info *info, char *err,
    size_t errlen)
{
	const struct photo_probe_fmt	*f = NULL;
	const uint8_t			*p = buf;
	size_t				 i;
	int				 r;

	memset(info, 0, sizeof(*info));
	info->orientation = EXIF_ORIENT_NORMAL;
	if (p == NULL || len == 0) {
		return err_code(PHOTO_ERR_INPUT, err, errlen, "empty file");
	}
	if (len > PHOTO_MAX_BYTES) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "file is %zu bytes (at most %d)",
		    len, PHOTO_MAX_BYTES);
	}
	for (i = 0; i < PHOTO_NFMTS; i++)
		if (len >= photo_probe_fmts[i].magiclen &&
		    memcmp(p, photo_probe_fmts[i].magic,
		    photo_probe_fmts[i].magiclen) == 0) {
			f = &photo_probe_fmts[i];
			break;
		}
	if (f == NULL) {
		for (i = 0; i < PHOTO_NFMTS; i++)
			if (len < photo_probe_fmts[i].magiclen &&
			    memcmp(p, photo_probe_fmts[i].magic, len) == 0) {
				return err_code(PHOTO_ERR_INPUT, err, errlen,
				    "truncated %s "
				    "header", photo_probe_fmts[i].name);
			}
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "not an image (JPEG, PNG, GIF, BMP or WebP expected)");
	}
	info->format = f->format;
	if ((r = f->probe(p, len, info, err, errlen)) != PHOTO_OK)
		return r;
	if (info->width < PHOTO_MIN_DIM || info->width > PHOTO_MAX_DIM ||
	    info->height < PHOTO_MIN_DIM || info->height > PHOTO_MAX_DIM) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "photo is %dx%d pixels (%d..%d "
		    "allowed)", info->width, info->height, PHOTO_MIN_DIM,
		    PHOTO_MAX_DIM);
	}
	info->display_w = info->width;
	info->display_h = info->height;
	if (exif_swaps_axes(info->orientation)) {
		info->display_w = info->height;
		info->display_h = info->width;
	}
	return PHOTO_OK;
}

const char *
photo_probe_format_name(enum photo_format f)
{
	size_t	i;

	for (i = 0; i < PHOTO_NFMTS; i++)
		if (photo_probe_fmts[i].format == f)
			return photo_probe_fmts[i].name;
	return "unknown";
}
