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
 * Unit tests of core/media/png.c: every channel count, read back through
 * libavcodec's PNG decoder pixel for pixel; the chunks written; errors.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>

#include "image.h"
#include "png.h"
#include "tap.h"

static uint32_t
rd32be(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
	    (uint32_t)p[2] << 8 | p[3];
}

/* The chunk types in order, "IHDR IDAT IEND"; -1 if the framing is bad. */
static int
chunks(const uint8_t *p, size_t len, char *list, size_t listlen)
{
	size_t	off = 8, n;

	list[0] = '\0';
	while (off + 12 <= len) {
		n = rd32be(p + off);
		if (n > len - off - 12)
			return -1;
		if (strlen(list) + 6 < listlen) {
			if (list[0] != '\0')
				strcat(list, " ");
			strncat(list, (const char *)p + off + 4, 4);
		}
		off += 12 + n;
	}
	return off == len ? 0 : -1;
}

/* Decode with libavcodec and compare with im; 1 if identical. */
static int
same_pixels(const uint8_t *png, size_t len, const struct image *im)
{
	const AVCodec	*c = avcodec_find_decoder(AV_CODEC_ID_PNG);
	AVCodecContext	*ctx = avcodec_alloc_context3(c);
	AVPacket	*pkt = av_packet_alloc();
	AVFrame		*fr = av_frame_alloc();
	int		 ok = 0, y;

	if (ctx == NULL || pkt == NULL || fr == NULL ||
	    avcodec_open2(ctx, c, NULL) < 0)
		goto done;
	pkt->data = (uint8_t *)png;
	pkt->size = (int)len;
	if (avcodec_send_packet(ctx, pkt) < 0 ||
	    avcodec_receive_frame(ctx, fr) < 0)
		goto done;
	if (fr->width != im->w || fr->height != im->h)
		goto done;
	ok = 1;
	for (y = 0; y < im->h; y++)
		if (memcmp(fr->data[0] + (size_t)y * (size_t)fr->linesize[0],
		    im->px + (size_t)y * im->stride,
		    (size_t)im->w * (size_t)im->channels) != 0)
			ok = 0;
done:
	pkt->data = NULL;
	pkt->size = 0;
	av_frame_free(&fr);
	av_packet_free(&pkt);
	avcodec_free_context(&ctx);
	return ok;
}

int
main(void)
{
	static const int	 ctype[5] = { -1, 0, 4, 2, 6 };
	struct image		 im, bad;
	uint8_t			*out, *out2;
	size_t			 len, len2;
	char			 err[256], list[128];
	int			 ch, x, y, k;

	for (ch = 1; ch <= 4; ch++) {
		if (image_alloc(&im, 37, 23, ch) == -1)
			return 1;
		for (y = 0; y < im.h; y++)
			for (x = 0; x < im.w; x++)
				for (k = 0; k < ch; k++)
					im.px[(size_t)y * im.stride +
					    (size_t)(x * ch + k)] =
					    (uint8_t)(x * 7 + y * 11 + k * 60);
		tap_ok(png_encode(&im, &out, &len, err, sizeof(err)) == 0,
		    "%d channels: encodes", ch);
		tap_diag("%d channels: %zu bytes", ch, len);
		tap_ok(len > 33 && memcmp(out, "\x89PNG\r\n\x1a\n", 8) == 0 &&
		    memcmp(out + 12, "IHDR", 4) == 0 &&
		    rd32be(out + 16) == 37 && rd32be(out + 20) == 23 &&
		    out[24] == 8 && out[25] == ctype[ch],
		    "%d channels: IHDR 37x23, 8 bits, colour type %d", ch,
		    ctype[ch]);
		tap_ok(chunks(out, len, list, sizeof(list)) == 0 &&
		    strcmp(list, "IHDR pHYs IDAT IEND") == 0,
		    "%d channels: only IHDR pHYs IDAT IEND (%s)", ch, list);
		tap_ok(memcmp(out + 37, "pHYs\0\0\0\x01\0\0\0\x01\0", 13)
		    == 0, "%d channels: square pixels", ch);
		tap_ok(same_pixels(out, len, &im), "%d channels: decodes to "
		    "the same pixels", ch);
		tap_ok(png_encode(&im, &out2, &len2, err, sizeof(err)) == 0 &&
		    len2 == len && memcmp(out, out2, len) == 0,
		    "%d channels: deterministic", ch);
		free(out);
		free(out2);
		image_free(&im);
	}

	/* A sub-image: stride wider than the row. */
	if (image_alloc(&im, 64, 8, 3) == -1)
		return 1;
	memset(im.px, 200, im.stride * 8);
	im.w = 10;
	tap_ok(png_encode(&im, &out, &len, err, sizeof(err)) == 0 &&
	    rd32be(out + 16) == 10 && same_pixels(out, len, &im),
	    "honours the stride");
	free(out);
	im.w = 64;
	image_free(&im);

	memset(&bad, 0, sizeof(bad));
	tap_ok(png_encode(&bad, &out, &len, err, sizeof(err)) == -1 &&
	    out == NULL && strstr(err, "bad image"), "refuses an empty image");
	image_alloc(&bad, 4, 4, 3);
	bad.channels = 5;
	tap_ok(png_encode(&bad, &out, &len, err, sizeof(err)) == -1,
	    "refuses 5 channels");
	bad.channels = 3;
	bad.stride = 2;
	tap_ok(png_encode(&bad, &out, &len, err, sizeof(err)) == -1,
	    "refuses a stride shorter than a row");
	bad.stride = 12;
	image_free(&bad);
	return tap_done();
}
