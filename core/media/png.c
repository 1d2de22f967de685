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
 * PNG through libavcodec (AV_CODEC_ID_PNG): one frame in, one packet
 * out. Single-threaded and with fixed options so the bytes are stable.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavutil/frame.h>
#include <libavutil/opt.h>

#include "png.h"

static int
png_fail(char *err, size_t errlen, const char *what, int averr)
{
	char	msg[128];

	if (averr < 0) {
		av_strerror(averr, msg, sizeof(msg));
		snprintf(err, errlen, "png: %s: %s", what, msg);
	} else
		snprintf(err, errlen, "png: %s", what);
	return -1;
}

int
png_encode(const struct image *im, uint8_t **out, size_t *outlen,
    char *err, size_t errlen)
{
	static const enum AVPixelFormat	 fmts[5] = {
		AV_PIX_FMT_NONE, AV_PIX_FMT_GRAY8, AV_PIX_FMT_YA8,
		AV_PIX_FMT_RGB24, AV_PIX_FMT_RGBA
	};
	const AVCodec			*codec;
	AVCodecContext			*ctx = NULL;
	AVFrame				*fr = NULL;
	AVPacket			*pkt = NULL;
	int				 rv = -1, r;

	*out = NULL;
	*outlen = 0;
	if (im->px == NULL || im->w <= 0 || im->h <= 0 ||
	    im->w > IMAGE_MAX_DIM || im->h > IMAGE_MAX_DIM ||
	    im->channels < 1 || im->channels > 4 ||
	    im->stride < (size_t)im->w * (size_t)im->channels ||
	    im->stride > (size_t)IMAGE_MAX_DIM * 4)
		return png_fail(err, errlen, "bad image", 0);
	if ((codec = avcodec_find_encoder(AV_CODEC_ID_PNG)) == NULL)
		return png_fail(err, errlen, "libavcodec has no png encoder",
		    0);
	if ((ctx = avcodec_alloc_context3(codec)) == NULL ||
	    (fr = av_frame_alloc()) == NULL ||
	    (pkt = av_packet_alloc()) == NULL) {
		png_fail(err, errlen, "out of memory", 0);
		goto done;
	}
	ctx->width = im->w;
	ctx->height = im->h;
	ctx->pix_fmt = fmts[im->channels];
	ctx->time_base = (AVRational){ 1, 1 };
	ctx->thread_count = 1;
	/*
	 * Unspecified colour properties: no gAMA, cHRM or sRGB chunks, which
	 * the glTF validator flags. The encoder always writes pHYs; left at
	 * 0:1 it would claim non-square pixels, so say 1:1.
	 *
	 * Speed over the last few per cent: on a 512x512 photo zlib level 1
	 * with the Average filter (PNG §9.2 type 3) takes ~13 ms for 464 KB,
	 * level 9 with per-row adaptive filters ~75 ms for 449 KB, and the
	 * texture is on the 50 ms path of `livemail adapt`.
	 */
	ctx->sample_aspect_ratio = (AVRational){ 1, 1 };
	ctx->compression_level = 1;
	av_opt_set(ctx->priv_data, "pred", "avg", 0);
	if ((r = avcodec_open2(ctx, codec, NULL)) < 0) {
		png_fail(err, errlen, "cannot open the encoder", r);
		goto done;
	}
	fr->format = ctx->pix_fmt;
	fr->width = im->w;
	fr->height = im->h;
	/* The encoder reads the frame and never writes it. */
	fr->data[0] = im->px;
	fr->linesize[0] = (int)im->stride;
	if ((r = avcodec_send_frame(ctx, fr)) < 0 ||
	    (r = avcodec_receive_packet(ctx, pkt)) < 0) {
		png_fail(err, errlen, "encoding failed", r);
		goto done;
	}
	if ((*out = malloc(pkt->size > 0 ? (size_t)pkt->size : 1)) == NULL) {
		png_fail(err, errlen, "out of memory", 0);
		goto done;
	}
	memcpy(*out, pkt->data, (size_t)pkt->size);
	*outlen = (size_t)pkt->size;
	rv = 0;
done:
	if (fr != NULL)
		fr->data[0] = NULL;
	av_packet_free(&pkt);
	av_frame_free(&fr);
	avcodec_free_context(&ctx);
	return rv;
}
