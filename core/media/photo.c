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
 * Photo decoding from memory: the probe checks the header, libavformat
 * reads the bytes through a custom AVIOContext, libavcodec decodes one
 * frame under a pixel budget, libswscale converts it to RGB, and the
 * EXIF orientation is applied last.
 */

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>

#include "err.h"
#include "exif.h"
#include "image.h"
#include "photo.h"
#include "photo_probe.h"

#define PHOTO_IOBUF	(64 * 1024)
/*
 * Decoders allocate frames with their widths rounded up for SIMD (the
 * mjpeg decoder asks for 320 pixels for a 300-pixel row), so the pixel
 * budget allows this much more on each side.
 */
#define PHOTO_PAD	256

/* The image2 pipe demuxer for each format: no probing of other formats. */
static const char *const photo_demuxers[] = {
	[PHOTO_FORMAT_JPEG] = "jpeg_pipe",
	[PHOTO_FORMAT_PNG] = "png_pipe",
	[PHOTO_FORMAT_GIF] = "gif_pipe",
	[PHOTO_FORMAT_BMP] = "bmp_pipe",
	[PHOTO_FORMAT_WEBP] = "webp_pipe",
};

struct photo_mem {
	const uint8_t	*p;
	size_t		 len, pos;
};

static int
photo_mem_read(void *opaque, uint8_t *buf, int size)
{
	struct photo_mem	*m = opaque;
	size_t			 n;

	if (size <= 0 || m->pos >= m->len)
		return AVERROR_EOF;
	n = m->len - m->pos;
	if (n > (size_t)size)
		n = (size_t)size;
	memcpy(buf, m->p + m->pos, n);
	m->pos += n;
	return (int)n;
}

static int64_t
photo_mem_seek(void *opaque, int64_t off, int whence)
{
	struct photo_mem	*m = opaque;
	int64_t			 base;

	if (whence & AVSEEK_SIZE)
		return (int64_t)m->len;
	switch (whence & ~AVSEEK_FORCE) {
	case SEEK_SET:
		base = 0;
		break;
	case SEEK_CUR:
		base = (int64_t)m->pos;
		break;
	case SEEK_END:
		base = (int64_t)m->len;
		break;
	default:
		return AVERROR(EINVAL);
	}
	if (off < -base || off > (int64_t)m->len - base)
		return AVERROR(EINVAL);
	m->pos = (size_t)(base + off);
	return (int64_t)m->pos;
}

static int
photo_averr(int r, const char *what, const struct photo_info *info,
    char *err, size_t errlen)
{
	char	msg[AV_ERROR_MAX_STRING_SIZE];

	if (r == AVERROR(ENOMEM)) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen, "out of memory");
	}
	av_strerror(r, msg, sizeof(msg));
	return err_code(PHOTO_ERR_INPUT, err, errlen, "corrupt %s: %s: %s",
	    photo_probe_format_name(info->format), what, msg);
}

/*
 * Demux and decode the first frame. The decoder's pixel budget is the
 * probed size (and a little alignment): a stream that claims more than
 * its header (a second frame header, a VP8 chunk larger than the VP8X
 * canvas) fails in ff_get_buffer() before allocating.
 */
static int
photo_decode_frame(const uint8_t *buf, size_t len,
    const struct photo_info *info, AVFrame *frame, char *err, size_t errlen)
{
	struct photo_mem	 mem = { buf, len, 0 };
	const AVInputFormat	*ifmt;
	const AVCodec		*codec;
	AVFormatContext		*fc = NULL;
	AVIOContext		*avio = NULL;
	AVCodecContext		*cc = NULL;
	AVPacket		*pkt = NULL;
	uint8_t			*iobuf;
	int			 r, ret = PHOTO_ERR_SYSTEM, eof = 0;

	if ((ifmt = av_find_input_format(photo_demuxers[info->format])) ==
	    NULL) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen,
		    "no %s demuxer in libavformat",
		    photo_demuxers[info->format]);
	}
	if ((iobuf = av_malloc(PHOTO_IOBUF)) == NULL)
		goto nomem;
	if ((avio = avio_alloc_context(iobuf, PHOTO_IOBUF, 0, &mem,
	    photo_mem_read, NULL, photo_mem_seek)) == NULL) {
		av_free(iobuf);
		goto nomem;
	}
	if ((fc = avformat_alloc_context()) == NULL ||
	    (pkt = av_packet_alloc()) == NULL)
		goto nomem;
	fc->pb = avio;
	fc->flags |= AVFMT_FLAG_CUSTOM_IO;
	if ((r = avformat_open_input(&fc, NULL, ifmt, NULL)) < 0) {
		ret = photo_averr(r, "demuxer", info, err, errlen);
		goto out;
	}
	if (fc->nb_streams < 1) {
		err_set(err, errlen, "corrupt %s: no image stream",
		    photo_probe_format_name(info->format));
		ret = PHOTO_ERR_INPUT;
		goto out;
	}
	if ((codec = avcodec_find_decoder(fc->streams[0]->codecpar->codec_id))
	    == NULL) {
		err_set(err, errlen, "no %s decoder in libavcodec",
		    photo_probe_format_name(info->format));
		goto out;
	}
	if ((cc = avcodec_alloc_context3(codec)) == NULL)
		goto nomem;
	if ((r = avcodec_parameters_to_context(cc,
	    fc->streams[0]->codecpar)) < 0) {
		ret = photo_averr(r, "codec parameters", info, err, errlen);
		goto out;
	}
	cc->thread_count = 1;
	cc->max_pixels = (int64_t)(info->width + PHOTO_PAD) *
	    (info->height + PHOTO_PAD);
	cc->err_recognition = AV_EF_CRCCHECK | AV_EF_BITSTREAM |
	    AV_EF_BUFFER | AV_EF_EXPLODE;
	if ((r = avcodec_open2(cc, codec, NULL)) < 0) {
		ret = photo_averr(r, "decoder", info, err, errlen);
		goto out;
	}
	for (;;) {
		r = avcodec_receive_frame(cc, frame);
		if (r == 0) {
			ret = PHOTO_OK;
			break;
		}
		if (r != AVERROR(EAGAIN) || eof) {
			ret = r == AVERROR_EOF ?
			    (err_set(err, errlen, "corrupt %s: no frame "
			    "decoded", photo_probe_format_name(info->format)),
			    PHOTO_ERR_INPUT) :
			    photo_averr(r, "decoding", info, err, errlen);
			break;
		}
		r = av_read_frame(fc, pkt);
		if (r == AVERROR_EOF) {
			eof = 1;
			r = avcodec_send_packet(cc, NULL);
		} else if (r < 0) {
			ret = photo_averr(r, "reading", info, err, errlen);
			break;
		} else {
			if (pkt->stream_index == 0)
				r = avcodec_send_packet(cc, pkt);
			av_packet_unref(pkt);
		}
		if (r < 0 && r != AVERROR_EOF) {
			ret = photo_averr(r, "decoding", info, err, errlen);
			break;
		}
	}
	goto out;
 nomem:
	err_set(err, errlen, "out of memory");
	ret = PHOTO_ERR_SYSTEM;
 out:
	av_packet_free(&pkt);
	avcodec_free_context(&cc);
	avformat_close_input(&fc);
	if (avio != NULL) {
		av_freep(&avio->buffer);
		avio_context_free(&avio);
	}
	return ret;
}

/*
 * Convert the decoded frame to RGB (RGBA where the format can carry
 * alpha, then composited over white) with libswscale.
 */
static int
photo_to_rgb(const AVFrame *frame, struct image *rgb, char *err,
    size_t errlen)
{
	const AVPixFmtDescriptor	*desc;
	struct SwsContext		*sws;
	struct image			 tmp;
	enum AVPixelFormat		 dfmt;
	uint8_t				*dst[4] = { NULL };
	int				 dstride[4] = { 0 };
	int				 alpha, x, y, a;
	const int			*coef;
	const uint8_t			*s;
	uint8_t				*d;

	if ((desc = av_pix_fmt_desc_get(frame->format)) == NULL) {
		return err_code(PHOTO_ERR_INPUT, err, errlen,
		    "decoder gave no pixel format");
	}
	alpha = (desc->flags & AV_PIX_FMT_FLAG_ALPHA) != 0;
	dfmt = alpha ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24;
	if (image_alloc(&tmp, frame->width, frame->height, alpha ? 4 : 3)
	    == -1) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen, "out of memory");
	}
	sws = sws_getContext(frame->width, frame->height, frame->format,
	    frame->width, frame->height, dfmt,
	    SWS_BILINEAR | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, NULL, NULL,
	    NULL);
	if (sws == NULL) {
		image_free(&tmp);
		return err_code(PHOTO_ERR_SYSTEM, err, errlen,
		    "no conversion from %s to RGB",
		    desc->name);
	}
	/* JPEG's YCbCr is full range (JFIF section 7) whatever its name. */
	if (frame->color_range == AVCOL_RANGE_JPEG &&
	    (desc->flags & AV_PIX_FMT_FLAG_RGB) == 0) {
		coef = sws_getCoefficients(SWS_CS_ITU601);
		sws_setColorspaceDetails(sws, coef, 1, coef, 1, 0, 1 << 16,
		    1 << 16);
	}
	dst[0] = tmp.px;
	dstride[0] = (int)tmp.stride;
	sws_scale(sws, (const uint8_t *const *)frame->data, frame->linesize,
	    0, frame->height, dst, dstride);
	sws_freeContext(sws);
	if (!alpha) {
		*rgb = tmp;
		return PHOTO_OK;
	}
	if (image_alloc(rgb, tmp.w, tmp.h, 3) == -1) {
		image_free(&tmp);
		return err_code(PHOTO_ERR_SYSTEM, err, errlen, "out of memory");
	}
	for (y = 0; y < tmp.h; y++) {
		s = tmp.px + (size_t)y * tmp.stride;
		d = rgb->px + (size_t)y * rgb->stride;
		for (x = 0; x < tmp.w; x++, s += 4, d += 3) {
			a = s[3];
			d[0] = (uint8_t)((s[0] * a + 255 * (255 - a) + 127) /
			    255);
			d[1] = (uint8_t)((s[1] * a + 255 * (255 - a) + 127) /
			    255);
			d[2] = (uint8_t)((s[2] * a + 255 * (255 - a) + 127) /
			    255);
		}
	}
	image_free(&tmp);
	return PHOTO_OK;
}

int
photo_decode(const void *buf, size_t len, struct image *rgb,
    struct photo_info *info, char *err, size_t errlen)
{
	struct photo_info	 pi;
	struct image		 stored;
	AVFrame			*frame;
	int			 r;

	memset(rgb, 0, sizeof(*rgb));
	if (info == NULL)
		info = &pi;
	if ((r = photo_probe(buf, len, info, err, errlen)) != PHOTO_OK)
		return r;
	if ((frame = av_frame_alloc()) == NULL) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen, "out of memory");
	}
	if ((r = photo_decode_frame(buf, len, info, frame, err, errlen)) !=
	    PHOTO_OK)
		goto out;
	if (frame->width != info->width || frame->height != info->height) {
		err_set(err, errlen, "corrupt %s: the decoder sees %dx%d, "
		    "the header says %dx%d",
		    photo_probe_format_name(info->format), frame->width,
		    frame->height, info->width, info->height);
		r = PHOTO_ERR_INPUT;
		goto out;
	}
	if ((r = photo_to_rgb(frame, &stored, err, errlen)) != PHOTO_OK)
		goto out;
	if (info->orientation == EXIF_ORIENT_NORMAL)
		*rgb = stored;
	else {
		if (photo_orient(&stored, info->orientation, rgb) == -1) {
			err_set(err, errlen, "out of memory");
			r = PHOTO_ERR_SYSTEM;
		}
		image_free(&stored);
	}
 out:
	av_frame_free(&frame);
	return r;
}

int
photo_orient(const struct image *src, int orientation, struct image *dst)
{
	int		 w = src->w, h = src->h, n = src->channels;
	int		 dw, dh, x, y, sx, sy;
	const uint8_t	*s;
	uint8_t		*d;

	if (orientation < EXIF_ORIENT_NORMAL ||
	    orientation > EXIF_ORIENT_ROT270)
		return -1;
	dw = exif_swaps_axes(orientation) ? h : w;
	dh = exif_swaps_axes(orientation) ? w : h;
	if (image_alloc(dst, dw, dh, n) == -1)
		return -1;
	/* Displayed (x, y) from stored (sx, sy): Exif 2.32 table 4.6.4. */
	for (y = 0; y < dh; y++) {
		d = dst->px + (size_t)y * dst->stride;
		for (x = 0; x < dw; x++, d += n) {
			switch (orientation) {
			case EXIF_ORIENT_MIRROR_H:
				sx = w - 1 - x, sy = y;
				break;
			case EXIF_ORIENT_ROT180:
				sx = w - 1 - x, sy = h - 1 - y;
				break;
			case EXIF_ORIENT_MIRROR_V:
				sx = x, sy = h - 1 - y;
				break;
			case EXIF_ORIENT_TRANSPOSE:
				sx = y, sy = x;
				break;
			case EXIF_ORIENT_ROT90:
				sx = y, sy = h - 1 - x;
				break;
			case EXIF_ORIENT_TRANSVERSE:
				sx = w - 1 - y, sy = h - 1 - x;
				break;
			case EXIF_ORIENT_ROT270:
				sx = w - 1 - y, sy = x;
				break;
			default:
				sx = x, sy = y;
				break;
			}
			s = src->px + (size_t)sy * src->stride +
			    (size_t)sx * (size_t)n;
			memcpy(d, s, (size_t)n);
		}
	}
	return 0;
}

static enum AVPixelFormat
photo_pixfmt(int channels)
{
	switch (channels) {
	case 1:
		return AV_PIX_FMT_GRAY8;
	case 3:
		return AV_PIX_FMT_RGB24;
	case 4:
		return AV_PIX_FMT_RGBA;
	default:
		return AV_PIX_FMT_NONE;
	}
}

int
photo_scale(const struct image *src, int w, int h, struct image *dst)
{
	struct SwsContext	*sws;
	enum AVPixelFormat	 fmt;
	const uint8_t		*sp[4] = { src->px, NULL, NULL, NULL };
	uint8_t			*dp[4] = { NULL };
	int			 ss[4] = { (int)src->stride, 0, 0, 0 };
	int			 ds[4] = { 0 };
	int			 flags;

	memset(dst, 0, sizeof(*dst));
	if ((fmt = photo_pixfmt(src->channels)) == AV_PIX_FMT_NONE ||
	    src->px == NULL || src->w <= 0 || src->h <= 0)
		return -1;
	if (image_alloc(dst, w, h, src->channels) == -1)
		return -1;
	flags = (w <= src->w && h <= src->h ? SWS_AREA : SWS_BILINEAR) |
	    SWS_ACCURATE_RND;
	if ((sws = sws_getContext(src->w, src->h, fmt, w, h, fmt, flags, NULL,
	    NULL, NULL)) == NULL) {
		image_free(dst);
		return -1;
	}
	dp[0] = dst->px;
	ds[0] = (int)dst->stride;
	sws_scale(sws, sp, ss, 0, src->h, dp, ds);
	sws_freeContext(sws);
	return 0;
}

/* libjpeg's quality scale (jcparam.c) mapped onto mjpeg's qscale. */
static int
photo_qscale(int quality)
{
	int	pct, q;

	if (quality < 1)
		quality = 1;
	if (quality > 100)
		quality = 100;
	pct = quality < 50 ? 5000 / quality : 200 - 2 * quality;
	q = (pct * 8 + 50) / 100;
	return q < 1 ? 1 : q > 31 ? 31 : q;
}

int
photo_encode_jpeg(const struct image *im, int quality, uint8_t **out,
    size_t *outlen, char *err, size_t errlen)
{
	const AVCodec		*codec;
	AVCodecContext		*cc = NULL;
	AVFrame			*frame = NULL;
	AVPacket		*pkt = NULL;
	struct SwsContext	*sws = NULL;
	enum AVPixelFormat	 fmt;
	const uint8_t		*sp[4] = { im->px, NULL, NULL, NULL };
	int			 ss[4] = { (int)im->stride, 0, 0, 0 };
	int			 r, ret = PHOTO_ERR_SYSTEM;

	*out = NULL;
	*outlen = 0;
	if ((fmt = photo_pixfmt(im->channels)) == AV_PIX_FMT_NONE ||
	    im->px == NULL || im->w <= 0 || im->h <= 0) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen,
		    "cannot encode a %d-channel image",
		    im->channels);
	}
	if ((codec = avcodec_find_encoder(AV_CODEC_ID_MJPEG)) == NULL) {
		return err_code(PHOTO_ERR_SYSTEM, err, errlen,
		    "no mjpeg encoder in libavcodec");
	}
	if ((cc = avcodec_alloc_context3(codec)) == NULL ||
	    (frame = av_frame_alloc()) == NULL ||
	    (pkt = av_packet_alloc()) == NULL)
		goto nomem;
	cc->width = im->w;
	cc->height = im->h;
	/* yuvj420p: full-range YCbCr 4:2:0 as JFIF baseline expects. */
	cc->pix_fmt = AV_PIX_FMT_YUVJ420P;
	cc->color_range = AVCOL_RANGE_JPEG;
	cc->time_base = (AVRational){ 1, 25 };
	cc->thread_count = 1;
	cc->flags |= AV_CODEC_FLAG_QSCALE;
	cc->qmin = 1;
	cc->qmax = 31;
	cc->global_quality = FF_QP2LAMBDA * photo_qscale(quality);
	if ((r = avcodec_open2(cc, codec, NULL)) < 0) {
		err_set(err, errlen, "mjpeg encoder: %s", av_err2str(r));
		goto out;
	}
	frame->format = cc->pix_fmt;
	frame->width = im->w;
	frame->height = im->h;
	frame->color_range = AVCOL_RANGE_JPEG;
	if (av_frame_get_buffer(frame, 0) < 0)
		goto nomem;
	if ((sws = sws_getContext(im->w, im->h, fmt, im->w, im->h,
	    cc->pix_fmt, SWS_BILINEAR | SWS_ACCURATE_RND, NULL, NULL,
	    NULL)) == NULL) {
		err_set(err, errlen, "no conversion to yuvj420p");
		goto out;
	}
	sws_scale(sws, sp, ss, 0, im->h, frame->data, frame->linesize);
	frame->pts = 0;
	frame->quality = cc->global_quality;
	if ((r = avcodec_send_frame(cc, frame)) < 0 ||
	    (r = avcodec_send_frame(cc, NULL)) < 0 ||
	    (r = avcodec_receive_packet(cc, pkt)) < 0) {
		err_set(err, errlen, "mjpeg encoder: %s", av_err2str(r));
		goto out;
	}
	if ((*out = malloc((size_t)pkt->size)) == NULL)
		goto nomem;
	memcpy(*out, pkt->data, (size_t)pkt->size);
	*outlen = (size_t)pkt->size;
	ret = PHOTO_OK;
	goto out;
 nomem:
	err_set(err, errlen, "out of memory");
	ret = PHOTO_ERR_SYSTEM;
 out:
	sws_freeContext(sws);
	av_packet_free(&pkt);
	av_frame_free(&frame);
	avcodec_free_context(&cc);
	return ret;
}
