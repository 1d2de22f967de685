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

/* The speech for the web (core/media/audio_enc.h). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>

#include "audio_enc.h"
#include "err.h"

#define AUDIO_ENC_OPUS_HZ	16000	/* wideband: speech needs no more */
#define AUDIO_ENC_AAC_BITS	32000
#define AUDIO_ENC_OPUS_EFFORT	"1"	/* libopus complexity, 0..10 */

struct audio_enc {
	AVFormatContext	*oc;
	AVCodecContext	*ctx;
	AVStream	*st;
	SwrContext	*swr;
	AVFrame		*frame;
	AVPacket	*pkt;
	int64_t		 pts;
	int		 opened;		/* avio open */
};

static int
audio_enc_averr(const char *what, int ret, char *err, size_t errlen)
{
	char	buf[AV_ERROR_MAX_STRING_SIZE];

	av_strerror(ret, buf, sizeof(buf));
	return err_set(err, errlen, "%s: %s", what, buf);
}

static void
audio_enc_free(struct audio_enc *a)
{
	if (a->oc != NULL && a->opened)
		avio_closep(&a->oc->pb);
	avformat_free_context(a->oc);
	avcodec_free_context(&a->ctx);
	swr_free(&a->swr);
	av_frame_free(&a->frame);
	av_packet_free(&a->pkt);
}

/* Every packet the coder has ready into the muxer. */
static int
audio_enc_drain(struct audio_enc *a, char *err, size_t errlen)
{
	int	ret;

	for (;;) {
		ret = avcodec_receive_packet(a->ctx, a->pkt);
		if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF)
			return 0;
		if (ret < 0)
			return audio_enc_averr("encode", ret, err, errlen);
		av_packet_rescale_ts(a->pkt, a->ctx->time_base,
		    a->st->time_base);
		a->pkt->stream_index = a->st->index;
		if ((ret = av_interleaved_write_frame(a->oc, a->pkt)) < 0)
			return audio_enc_averr("write", ret, err, errlen);
	}
}

static int
audio_enc_open(struct audio_enc *a, enum audio_kind kind, int rate,
    const char *path, char *err, size_t errlen)
{
	AVChannelLayout		 mono = AV_CHANNEL_LAYOUT_MONO;
	const AVCodec		*codec;
	AVDictionary		*d = NULL;
	int			 ret, hz;

	codec = avcodec_find_encoder_by_name(kind == AUDIO_OPUS ? "libopus" :
	    "aac");
	if (codec == NULL)
		return err_set(err, errlen, "no %s encoder in libavcodec",
		    kind == AUDIO_OPUS ? "libopus" : "aac");
	if ((ret = avformat_alloc_output_context2(&a->oc, NULL,
	    kind == AUDIO_OPUS ? "ogg" : "ipod", path)) < 0)
		return audio_enc_averr("muxer", ret, err, errlen);
	if ((a->ctx = avcodec_alloc_context3(codec)) == NULL ||
	    (a->st = avformat_new_stream(a->oc, NULL)) == NULL ||
	    (a->frame = av_frame_alloc()) == NULL ||
	    (a->pkt = av_packet_alloc()) == NULL)
		return err_set(err, errlen, "out of memory");
	hz = kind == AUDIO_OPUS ? AUDIO_ENC_OPUS_HZ : rate;
	a->ctx->sample_fmt = kind == AUDIO_OPUS ? AV_SAMPLE_FMT_S16 :
	    AV_SAMPLE_FMT_FLTP;
	a->ctx->sample_rate = hz;
	a->ctx->bit_rate = kind == AUDIO_OPUS ? AUDIO_ENC_OPUS_RATE :
	    AUDIO_ENC_AAC_BITS;
	a->ctx->time_base = (AVRational){ 1, hz };
	a->ctx->thread_count = 1;
	a->ctx->flags |= AV_CODEC_FLAG_BITEXACT;
	if (a->oc->oformat->flags & AVFMT_GLOBALHEADER)
		a->ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
	if (kind == AUDIO_OPUS) {
		av_dict_set(&d, "application", "voip", 0);
		/* Complexity 10 costs 4 times 1 for speech at 12 kbit/s. */
		av_dict_set(&d, "compression_level", AUDIO_ENC_OPUS_EFFORT, 0);
		/*
		 * 60 ms packets (RFC 6716 2.1.4): a file has no latency to
		 * keep, and the 25-word message takes 3 ms less and 7 %
		 * fewer bytes than with 20 ms ones.
		 */
		av_dict_set(&d, "frame_duration", "60", 0);
	}
	else
		av_dict_set(&d, "aac_coder", "fast", 0);
	if ((ret = av_channel_layout_copy(&a->ctx->ch_layout, &mono)) < 0 ||
	    (ret = avcodec_open2(a->ctx, codec, &d)) < 0) {
		av_dict_free(&d);
		return audio_enc_averr("open audio encoder", ret, err, errlen);
	}
	av_dict_free(&d);
	a->st->time_base = a->ctx->time_base;
	if ((ret = avcodec_parameters_from_context(a->st->codecpar,
	    a->ctx)) < 0 ||
	    (ret = swr_alloc_set_opts2(&a->swr, &mono, a->ctx->sample_fmt, hz,
	    &mono, AV_SAMPLE_FMT_S16, rate, 0, NULL)) < 0 ||
	    (ret = swr_init(a->swr)) < 0)
		return audio_enc_averr("audio set-up", ret, err, errlen);
	a->oc->flags |= AVFMT_FLAG_BITEXACT;
	if ((ret = avio_open(&a->oc->pb, path, AVIO_FLAG_WRITE)) < 0)
		return audio_enc_averr(path, ret, err, errlen);
	a->opened = 1;
	if ((ret = avformat_write_header(a->oc, NULL)) < 0)
		return audio_enc_averr("header", ret, err, errlen);
	return 0;
}

/* One frame of the coder's size from the resampler (NULL: its tail). */
static int
audio_enc_frame(struct audio_enc *a, const int16_t *in, int nin,
    int flush, char *err, size_t errlen)
{
	const uint8_t	*src[1] = { (const uint8_t *)in };
	int		 ret, fs = a->ctx->frame_size > 0 ? a->ctx->frame_size :
			    1024;

	if ((ret = swr_convert(a->swr, NULL, 0, in ? src : NULL, nin)) < 0)
		return audio_enc_averr("resample", ret, err, errlen);
	while (swr_get_out_samples(a->swr, 0) >= fs ||
	    (flush && swr_get_out_samples(a->swr, 0) > 0)) {
		av_frame_unref(a->frame);
		a->frame->format = a->ctx->sample_fmt;
		a->frame->nb_samples = fs;
		a->frame->sample_rate = a->ctx->sample_rate;
		if ((ret = av_channel_layout_copy(&a->frame->ch_layout,
		    &a->ctx->ch_layout)) < 0 ||
		    (ret = av_frame_get_buffer(a->frame, 0)) < 0)
			return audio_enc_averr("frame", ret, err, errlen);
		ret = swr_convert(a->swr, a->frame->data, fs, NULL, 0);
		if (ret < 0)
			return audio_enc_averr("resample", ret, err, errlen);
		if (ret == 0)
			break;
		/* A short last frame is padded with silence. */
		if (ret < fs)
			av_samples_set_silence(a->frame->data, ret, fs - ret, 1,
			    a->ctx->sample_fmt);
		a->frame->pts = a->pts;
		a->pts += fs;
		if ((ret = avcodec_send_frame(a->ctx, a->frame)) < 0)
			return audio_enc_averr("encode", ret, err, errlen);
		if (audio_enc_drain(a, err, errlen) == -1)
			return -1;
	}
	return 0;
}

int
audio_enc_write(enum audio_kind kind, const int16_t *pcm, size_t n,
    int rate, const char *path, char *err, size_t errlen)
{
	struct audio_enc	a;
	char			tmp[4096];
	size_t			i, chunk = 4096;
	int			ret, rv = -1;

	if (rate < 8000 || rate > 192000 || n > AUDIO_ENC_MAX_SAMPLES)
		return err_set(err, errlen, "%zu samples at %d Hz: out of "
		    "range", n, rate);
	memset(&a, 0, sizeof(a));
	snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid());
	if (audio_enc_open(&a, kind, rate, tmp, err, errlen) == -1)
		goto out;
	for (i = 0; i < n; i += chunk)
		if (audio_enc_frame(&a, pcm + i, (int)(n - i < chunk ? n - i :
		    chunk), 0, err, errlen) == -1)
			goto out;
	if (audio_enc_frame(&a, NULL, 0, 1, err, errlen) == -1)
		goto out;
	if ((ret = avcodec_send_frame(a.ctx, NULL)) < 0) {
		audio_enc_averr("flush", ret, err, errlen);
		goto out;
	}
	if (audio_enc_drain(&a, err, errlen) == -1)
		goto out;
	if ((ret = av_write_trailer(a.oc)) < 0) {
		audio_enc_averr("trailer", ret, err, errlen);
		goto out;
	}
	rv = 0;
out:
	audio_enc_free(&a);
	if (rv == 0 && rename(tmp, path) == -1)
		rv = err_set(err, errlen, "%s: cannot rename", path);
	if (rv != 0)
		unlink(tmp);
	return rv;
}

/* The output of audio_enc_remux(): muxer fmt with one track. */
static int
audio_enc_remux_open(AVFormatContext **oc, const AVStream *in,
    const char *fmt, const char *path, char *err, size_t errlen)
{
	AVStream	*st;
	int		 ret;

	if ((ret = avformat_alloc_output_context2(oc, NULL, fmt,
	    path)) < 0)
		return audio_enc_averr("muxer", ret, err, errlen);
	if ((st = avformat_new_stream(*oc, NULL)) == NULL)
		return err_set(err, errlen, "out of memory");
	if ((ret = avcodec_parameters_copy(st->codecpar, in->codecpar)) < 0)
		return audio_enc_averr("track", ret, err, errlen);
	st->codecpar->codec_tag = 0;
	st->time_base = in->time_base;
	(*oc)->flags |= AVFMT_FLAG_BITEXACT;
	if ((ret = avio_open(&(*oc)->pb, path, AVIO_FLAG_WRITE)) < 0)
		return audio_enc_averr(path, ret, err, errlen);
	if ((ret = avformat_write_header(*oc, NULL)) < 0)
		return audio_enc_averr("header", ret, err, errlen);
	return 0;
}

static int
audio_enc_remux_fmt(const char *mp4, const char *m4a, const char *fmt,
    char *err, size_t errlen)
{
	AVFormatContext	*ic = NULL, *oc = NULL;
	AVPacket	*pkt = av_packet_alloc();
	char		 tmp[4096];
	int		 ret, si, rv = -1;

	snprintf(tmp, sizeof(tmp), "%s.tmp%ld", m4a, (long)getpid());
	if (pkt == NULL) {
		err_set(err, errlen, "out of memory");
		goto out;
	}
	/* The moov box says all: no probing, no decoding. */
	if ((ret = avformat_open_input(&ic, mp4, NULL, NULL)) < 0) {
		audio_enc_averr(mp4, ret, err, errlen);
		goto out;
	}
	si = av_find_best_stream(ic, AVMEDIA_TYPE_AUDIO, -1, -1, NULL, 0);
	if (si < 0) {
		err_set(err, errlen, "%s: no audio track", mp4);
		goto out;
	}
	if (audio_enc_remux_open(&oc, ic->streams[si], fmt, tmp, err,
	    errlen) == -1)
		goto out;
	while ((ret = av_read_frame(ic, pkt)) >= 0) {
		if (pkt->stream_index == si) {
			av_packet_rescale_ts(pkt, ic->streams[si]->time_base,
			    oc->streams[0]->time_base);
			pkt->stream_index = 0;
			pkt->pos = -1;
			if ((ret = av_interleaved_write_frame(oc, pkt)) < 0) {
				audio_enc_averr("write", ret, err, errlen);
				goto out;
			}
		}
		av_packet_unref(pkt);
	}
	if ((ret = av_write_trailer(oc)) < 0) {
		audio_enc_averr("trailer", ret, err, errlen);
		goto out;
	}
	rv = 0;
out:
	av_packet_free(&pkt);
	avformat_close_input(&ic);
	if (oc != NULL) {
		avio_closep(&oc->pb);
		avformat_free_context(oc);
	}
	if (rv == 0 && rename(tmp, m4a) == -1)
		rv = err_set(err, errlen, "%s: cannot rename", m4a);
	if (rv != 0)
		unlink(tmp);
	return rv;
}

int
audio_enc_remux(const char *mp4, const char *m4a, char *err, size_t errlen)
{
	return audio_enc_remux_fmt(mp4, m4a, "ipod", err, errlen);
}

int
audio_enc_remux_amr(const char *gp3, const char *amr, char *err,
    size_t errlen)
{
	return audio_enc_remux_fmt(gp3, amr, "amr", err, errlen);
}
