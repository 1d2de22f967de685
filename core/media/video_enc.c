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
 * 3GP and MP4 writer. Frames become yuv420p (libswscale), speech is
 * resampled (libswresample) and encoded as AMR-NB by opencore-amrnb or
 * as AAC by libavcodec; libavformat's mov muxer writes the file with the
 * moov box first (ISO/IEC 14496-12, "faststart").
 */

#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
#include <opencore-amrnb/interf_enc.h>

#include "err.h"
#include "video_enc.h"

/* 3GPP TS 26.071: 8 kHz, 20 ms frames; MR122 is 31 bytes + the ToC. */
#define VIDEO_ENC_AMR_RATE	8000
#define VIDEO_ENC_AMR_FRAME	160
#define VIDEO_ENC_AMR_BYTES	64
/*
 * 100 KB per 10 s leaves ~65 kbit/s for H.263 after 12.2 kbit/s AMR and
 * the boxes; the h263 rate control overshoots without maxrate/bufsize.
 */
#define VIDEO_ENC_3GP_BITRATE	40000
#define VIDEO_ENC_3GP_MAXRATE	48000
#define VIDEO_ENC_3GP_BUFSIZE	96000
#define VIDEO_ENC_AAC_RATE	44100	/* if the PCM rate is not AAC's */
#define VIDEO_ENC_CHUNK		4096	/* samples resampled at once */

struct video_enc_amrpkt {
	uint8_t		len;
	uint8_t		b[VIDEO_ENC_AMR_BYTES];
};

struct video_enc {
	enum video_kind		 kind;
	int			 w, h, fps;
	int			 in_rate;	/* PCM rate; silent: out_rate */
	int			 silent;
	int			 failed;
	char			*path;

	AVFormatContext		*oc;
	AVStream		*vst, *ast;
	AVCodecContext		*vctx, *actx;	/* no actx: AMR-NB */
	void			*amr;
	AVPacket		*pkt;

	struct SwsContext	*sws;
	SwrContext		*swr;
	AVAudioFifo		*fifo;
	uint8_t			*abuf;		/* resampled */
	int			 abuf_samples;
	int			 out_rate, frame_size;
	int64_t			 apts;		/* samples encoded */
	uint64_t		 nsamples;	/* input samples given */

	AVFrame			**queue;	/* ahead of the audio */
	int			 qhead, qlen, qcap;
	size_t			 qbytes;
	AVFrame			*last;		/* last sent, to pad */
	AVFrame			*conv;		/* last converted, to share */

	/*
	 * AMR-NB is coded into apk, and the muxer takes the packets from
	 * there; a long stretch of speech is coded on a thread of its own
	 * while the frames come (video_enc_audio), which only touches
	 * swr, abuf, fifo, amr, apts and apk until joined.
	 */
	struct video_enc_amrpkt	*apk;
	size_t			 napk, capk, nout;
	pthread_t		 thr;
	int			 thr_live, thr_rv;
	int16_t			*thr_pcm;
	size_t			 thr_n;
	char			 thr_err[256];
	int64_t			 nin;		/* frames given */
	int64_t			 vpts;		/* frames encoded */
};

/* A failure of enc: the reason, after the file kind, in err. */
static int __attribute__((format(printf, 4, 5)))
video_enc_fail(struct video_enc *enc, char *err, size_t errlen,
    const char *fmt, ...)
{
	va_list	ap;

	enc->failed = 1;
	err_set(err, errlen, "%s: ", enc->kind == VIDEO_3GP ? "3gp" : "mp4");
	va_start(ap, fmt);
	err_vcat(err, errlen, fmt, ap);
	va_end(ap);
	return -1;
}

static int
video_enc_averr(struct video_enc *enc, const char *what, int code,
    char *err, size_t errlen)
{
	char	msg[AV_ERROR_MAX_STRING_SIZE];

	av_strerror(code, msg, sizeof(msg));
	return video_enc_fail(enc, err, errlen, "%s: %s", what, msg);
}

static int
video_enc_write(struct video_enc *enc, AVStream *st, AVRational tb,
    char *err, size_t errlen)
{
	int	ret;

	enc->pkt->stream_index = st->index;
	av_packet_rescale_ts(enc->pkt, tb, st->time_base);
	if ((ret = av_interleaved_write_frame(enc->oc, enc->pkt)) < 0)
		return video_enc_averr(enc, "write", ret, err, errlen);
	return 0;
}

/* Move every packet the encoder has ready into the muxer. */
static int
video_enc_receive(struct video_enc *enc, AVCodecContext *ctx, AVStream *st,
    char *err, size_t errlen)
{
	int	ret;

	for (;;) {
		ret = avcodec_receive_packet(ctx, enc->pkt);
		if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF)
			return 0;
		if (ret < 0)
			return video_enc_averr(enc, "encode", ret, err, errlen);
		/* The mov muxer takes the last sample's length from here. */
		if (ctx == enc->vctx && enc->pkt->duration == 0)
			enc->pkt->duration = 1;
		if (video_enc_write(enc, st, ctx->time_base, err, errlen) == -1)
			return -1;
	}
}

/* One AMR-NB frame from the fifo into apk; no state but the coder's. */
static int
video_enc_amr_frame(struct video_enc *enc, int n, char *err, size_t errlen)
{
	short			 speech[VIDEO_ENC_AMR_FRAME];
	void			*planes[1] = { speech };
	struct video_enc_amrpkt	*p;
	size_t			 cap;
	int			 len;

	memset(speech, 0, sizeof(speech));
	if (av_audio_fifo_read(enc->fifo, planes, n) != n)
		return err_set(err, errlen, "3gp: audio fifo");
	if (enc->napk == enc->capk) {
		cap = enc->capk ? enc->capk * 2 : 512;
		if ((p = realloc(enc->apk, cap * sizeof(*p))) == NULL)
			return err_set(err, errlen, "3gp: out of memory");
		enc->apk = p;
		enc->capk = cap;
	}
	p = &enc->apk[enc->napk];
	/* MR122 with DTX off: every frame is speech, which FFmpeg reads. */
	len = Encoder_Interface_Encode(enc->amr, MR122, speech, p->b, 0);
	if (len <= 0 || len > (int)sizeof(p->b))
		return err_set(err, errlen, "3gp: AMR-NB encoder");
	p->len = (uint8_t)len;
	enc->napk++;
	enc->apts += VIDEO_ENC_AMR_FRAME;
	return 0;
}

/* The AMR-NB packets coded since the last call into the muxer. */
static int
video_enc_amr_out(struct video_enc *enc, char *err, size_t errlen)
{
	int	ret;

	for (; enc->nout < enc->napk; enc->nout++) {
		if ((ret = av_new_packet(enc->pkt, enc->apk[enc->nout].len)) <
		    0)
			return video_enc_averr(enc, "packet", ret, err, errlen);
		memcpy(enc->pkt->data, enc->apk[enc->nout].b,
		    enc->apk[enc->nout].len);
		enc->pkt->pts = enc->pkt->dts = (int64_t)enc->nout *
		    VIDEO_ENC_AMR_FRAME;
		enc->pkt->duration = VIDEO_ENC_AMR_FRAME;
		enc->pkt->flags |= AV_PKT_FLAG_KEY;
		if (video_enc_write(enc, enc->ast,
		    (AVRational){ 1, VIDEO_ENC_AMR_RATE }, err, errlen) == -1)
			return -1;
	}
	return 0;
}

static int
video_enc_aac_frame(struct video_enc *enc, int n, char *err, size_t errlen)
{
	AVFrame	*f;
	int	 ret;

	if ((f = av_frame_alloc()) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	f->format = enc->actx->sample_fmt;
	f->sample_rate = enc->actx->sample_rate;
	f->nb_samples = n;
	if (n < enc->frame_size && !(enc->actx->codec->capabilities &
	    AV_CODEC_CAP_SMALL_LAST_FRAME))
		f->nb_samples = enc->frame_size;
	if ((ret = av_channel_layout_copy(&f->ch_layout,
	    &enc->actx->ch_layout)) < 0 ||
	    (ret = av_frame_get_buffer(f, 0)) < 0) {
		av_frame_free(&f);
		return video_enc_averr(enc, "audio frame", ret, err, errlen);
	}
	av_samples_set_silence(f->data, 0, f->nb_samples, 1, f->format);
	if (av_audio_fifo_read(enc->fifo, (void **)f->data, n) != n) {
		av_frame_free(&f);
		return video_enc_fail(enc, err, errlen, "audio fifo");
	}
	f->pts = enc->apts;
	enc->apts += f->nb_samples;
	ret = avcodec_send_frame(enc->actx, f);
	av_frame_free(&f);
	if (ret < 0)
		return video_enc_averr(enc, "audio encode", ret, err, errlen);
	return video_enc_receive(enc, enc->actx, enc->ast, err, errlen);
}

/*
 * Encode whole audio frames from the fifo; at the end the rest too.
 * Sets no enc->failed (the AMR-NB thread runs it): its callers do.
 */
static int
video_enc_drain(struct video_enc *enc, int final, char *err, size_t errlen)
{
	int	n, rv;

	while ((n = av_audio_fifo_size(enc->fifo)) >= enc->frame_size ||
	    (final && n > 0)) {
		if (n > enc->frame_size)
			n = enc->frame_size;
		rv = enc->kind == VIDEO_3GP ?
		    video_enc_amr_frame(enc, n, err, errlen) :
		    video_enc_aac_frame(enc, n, err, errlen);
		if (rv == -1)
			return -1;
	}
	return 0;
}

static int
video_enc_send(struct video_enc *enc, AVFrame *f, char *err, size_t errlen)
{
	int	ret;

	f->pts = enc->vpts++;
	if ((ret = avcodec_send_frame(enc->vctx, f)) < 0)
		return video_enc_averr(enc, "video encode", ret, err, errlen);
	av_frame_free(&enc->last);
	enc->last = f;
	return video_enc_receive(enc, enc->vctx, enc->vst, err, errlen);
}

/*
 * Frame i is due once the audio reaches its middle, (i + 0.5) / fps:
 * then round(audio * fps) frames are kept in the end.
 */
static int
video_enc_due(const struct video_enc *enc, int64_t i)
{
	return enc->silent || (uint64_t)(2 * i + 1) * (uint64_t)enc->in_rate <=
	    2 * (uint64_t)enc->fps * enc->nsamples;
}

static int
video_enc_flush_queue(struct video_enc *enc, char *err, size_t errlen)
{
	AVFrame	*f;

	while (enc->qlen > 0 && video_enc_due(enc, enc->vpts)) {
		f = enc->queue[enc->qhead];
		enc->queue[enc->qhead] = NULL;
		enc->qhead = (enc->qhead + 1) % enc->qcap;
		enc->qlen--;
		enc->qbytes -= (size_t)enc->w * (size_t)enc->h * 3 / 2;
		if (video_enc_send(enc, f, err, errlen) == -1) {
			av_frame_free(&f);
			return -1;
		}
	}
	return 0;
}

static int
video_enc_queue(struct video_enc *enc, AVFrame *f, char *err, size_t errlen)
{
	AVFrame	**q;
	int	  i, cap;

	if (enc->qbytes > VIDEO_ENC_MAX_QUEUE)
		return video_enc_fail(enc, err, errlen,
		    "frames run more than %u MiB ahead of the audio",
		    VIDEO_ENC_MAX_QUEUE >> 20);
	if (enc->qlen == enc->qcap) {
		cap = enc->qcap ? enc->qcap * 2 : 16;
		if ((q = calloc((size_t)cap, sizeof(*q))) == NULL)
			return video_enc_fail(enc, err, errlen,
			    "out of memory");
		for (i = 0; i < enc->qlen; i++)
			q[i] = enc->queue[(enc->qhead + i) % enc->qcap];
		free(enc->queue);
		enc->queue = q;
		enc->qcap = cap;
		enc->qhead = 0;
	}
	enc->queue[(enc->qhead + enc->qlen) % enc->qcap] = f;
	enc->qlen++;
	enc->qbytes += (size_t)enc->w * (size_t)enc->h * 3 / 2;
	return 0;
}

/* BT.601 limited range in integers: luma of a pixel, chroma of 4 summed. */
static inline uint8_t
video_enc_luma(int r, int g, int b)
{
	return (uint8_t)(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
}

static inline uint8_t
video_enc_cb4(int r, int g, int b)
{
	return (uint8_t)(((-38 * r - 74 * g + 112 * b + 512) >> 10) + 128);
}

static inline uint8_t
video_enc_cr4(int r, int g, int b)
{
	return (uint8_t)(((112 * r - 94 * g - 18 * b + 512) >> 10) + 128);
}

/*
 * RGB(A) to YUV 4:2:0 at the same size: BT.601 limited range in integer
 * arithmetic, chroma from each 2x2 block's mean; exact, so the same on
 * every CPU, in a fraction of the scaler's exact (non-SIMD) path.
 */
static inline __attribute__((always_inline)) void
video_enc_yuv_of(const struct image *im, AVFrame *f, const int c)
{
	const uint8_t	*p, *q;
	uint8_t		*yr, *u, *v;
	int		 x, y, r, g, b, k, k1, x1, y1;

	for (y = 0; y < im->h; y++) {
		p = im->px + (size_t)y * im->stride;
		yr = f->data[0] + (size_t)y * f->linesize[0];
		for (x = 0; x < im->w; x++, p += c)
			yr[x] = video_enc_luma(p[0], p[1], p[2]);
	}
	for (y = 0; y < (im->h + 1) / 2; y++) {
		y1 = 2 * y + 1 < im->h ? 2 * y + 1 : 2 * y;
		p = im->px + (size_t)(2 * y) * im->stride;
		q = im->px + (size_t)y1 * im->stride;
		u = f->data[1] + (size_t)y * f->linesize[1];
		v = f->data[2] + (size_t)y * f->linesize[2];
		for (x = 0; x < (im->w + 1) / 2; x++) {
			x1 = 2 * x + 1 < im->w ? 2 * x + 1 : 2 * x;
			k = 2 * x * c;
			k1 = x1 * c;
			r = p[k] + p[k1] + q[k] + q[k1];
			g = p[k + 1] + p[k1 + 1] + q[k + 1] + q[k1 + 1];
			b = p[k + 2] + p[k1 + 2] + q[k + 2] + q[k1 + 2];
			u[x] = video_enc_cb4(r, g, b);
			v[x] = video_enc_cr4(r, g, b);
		}
	}
}

/*
 * The renderer's frames: RGBA of even size. The same sums as above in
 * rows of 2x2 blocks, luma and chroma in one pass, no edge cases.
 */
static void
video_enc_yuv_rgba(const struct image *im, AVFrame *f)
{
	const uint8_t	*p, *q;
	uint8_t		*y0, *y1, *u, *v;
	int		 x, y, r, g, b;

	for (y = 0; y < im->h; y += 2) {
		p = im->px + (size_t)y * im->stride;
		q = p + im->stride;
		y0 = f->data[0] + (size_t)y * f->linesize[0];
		y1 = y0 + f->linesize[0];
		u = f->data[1] + (size_t)(y / 2) * f->linesize[1];
		v = f->data[2] + (size_t)(y / 2) * f->linesize[2];
		for (x = 0; x < im->w; x++)
			y0[x] = video_enc_luma(p[4 * x], p[4 * x + 1],
			    p[4 * x + 2]);
		for (x = 0; x < im->w; x++)
			y1[x] = video_enc_luma(q[4 * x], q[4 * x + 1],
			    q[4 * x + 2]);
		for (x = 0; x < im->w / 2; x++) {
			r = p[8 * x] + p[8 * x + 4] + q[8 * x] + q[8 * x + 4];
			g = p[8 * x + 1] + p[8 * x + 5] + q[8 * x + 1] +
			    q[8 * x + 5];
			b = p[8 * x + 2] + p[8 * x + 6] + q[8 * x + 2] +
			    q[8 * x + 6];
			u[x] = video_enc_cb4(r, g, b);
			v[x] = video_enc_cr4(r, g, b);
		}
	}
}

static void
video_enc_yuv(const struct image *im, AVFrame *f)
{
	if (im->channels == 4 && im->w % 2 == 0 && im->h % 2 == 0)
		video_enc_yuv_rgba(im, f);
	else if (im->channels == 4)
		video_enc_yuv_of(im, f, 4);
	else
		video_enc_yuv_of(im, f, im->channels);
}

/*
 * frame into f (yuv420p, the video's size): by the converter above at
 * the same size, else scaled by libswscale.
 */
static int
video_enc_convert(struct video_enc *enc, const struct image *frame,
    AVFrame *f, char *err, size_t errlen)
{
	const uint8_t		*src[4] = { NULL, NULL, NULL, NULL };
	int			 srcstride[4] = { 0, 0, 0, 0 };
	enum AVPixelFormat	 fmt;

	if (frame->w == enc->w && frame->h == enc->h && frame->channels >= 3) {
		video_enc_yuv(frame, f);
		return 0;
	}
	fmt = frame->channels == 1 ? AV_PIX_FMT_GRAY8 : frame->channels == 3 ?
	    AV_PIX_FMT_RGB24 : AV_PIX_FMT_RGBA;
	/* Exact arithmetic (no SIMD shortcuts): the same on every CPU. */
	enc->sws = sws_getCachedContext(enc->sws, frame->w, frame->h, fmt,
	    enc->w, enc->h, AV_PIX_FMT_YUV420P,
	    SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, NULL, NULL, NULL);
	if (enc->sws == NULL)
		return video_enc_fail(enc, err, errlen, "no scaler for %dx%d",
		    frame->w, frame->h);
	src[0] = frame->px;
	srcstride[0] = (int)frame->stride;
	sws_scale(enc->sws, src, srcstride, 0, frame->h, f->data, f->linesize);
	return 0;
}

static int	video_enc_take(struct video_enc *, AVFrame *, char *, size_t);

int
video_enc_frame(struct video_enc *enc, const struct image *frame,
    char *err, size_t errlen)
{
	AVFrame	*f;
	int	 ret;

	if (enc->failed)
		return video_enc_fail(enc, err, errlen,
		    "encoder failed before");
	if (frame->channels != 1 && frame->channels != 3 &&
	    frame->channels != 4)
		return video_enc_fail(enc, err, errlen, "frame has %d channels",
		    frame->channels);
	if (frame->w <= 0 || frame->h <= 0 || frame->w > IMAGE_MAX_DIM ||
	    frame->h > IMAGE_MAX_DIM || frame->px == NULL ||
	    frame->stride > INT32_MAX)
		return video_enc_fail(enc, err, errlen, "bad frame %dx%d",
		    frame->w, frame->h);
	if ((f = av_frame_alloc()) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	f->format = AV_PIX_FMT_YUV420P;
	f->width = enc->w;
	f->height = enc->h;
	if ((ret = av_frame_get_buffer(f, 0)) < 0) {
		av_frame_free(&f);
		return video_enc_averr(enc, "frame", ret, err, errlen);
	}
	if (video_enc_convert(enc, frame, f, err, errlen) == -1) {
		av_frame_free(&f);
		return -1;
	}
	return video_enc_take(enc, f, err, errlen);
}

int
video_enc_frame_like(struct video_enc *enc, const struct video_enc *like,
    const struct image *frame, char *err, size_t errlen)
{
	AVFrame	*f;

	if (like == NULL || like->conv == NULL || like->w != enc->w ||
	    like->h != enc->h || like->failed || enc->failed)
		return video_enc_frame(enc, frame, err, errlen);
	/* A new reference to the same buffers: encoders only read them. */
	if ((f = av_frame_clone(like->conv)) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	return video_enc_take(enc, f, err, errlen);
}

/* The converted frame f: sent now, or queued for its time. */
static int
video_enc_take(struct video_enc *enc, AVFrame *f, char *err, size_t errlen)
{
	av_frame_free(&enc->conv);
	if ((enc->conv = av_frame_clone(f)) == NULL) {
		av_frame_free(&f);
		return video_enc_fail(enc, err, errlen, "out of memory");
	}
	enc->nin++;
	if (enc->qlen == 0 && video_enc_due(enc, enc->vpts)) {
		if (video_enc_send(enc, f, err, errlen) == -1) {
			av_frame_free(&f);
			return -1;
		}
		return 0;
	}
	if (video_enc_queue(enc, f, err, errlen) == -1) {
		av_frame_free(&f);
		enc->failed = 1;
		return -1;
	}
	return 0;
}

static int
video_enc_resample(struct video_enc *enc, const int16_t *pcm, int n,
    char *err, size_t errlen)
{
	const uint8_t	*in[1] = { (const uint8_t *)pcm };
	uint8_t		*out[1] = { enc->abuf };
	char		 msg[AV_ERROR_MAX_STRING_SIZE];
	int		 got;

	got = swr_convert(enc->swr, out, enc->abuf_samples,
	    pcm != NULL ? in : NULL, n);
	if (got < 0) {
		av_strerror(got, msg, sizeof(msg));
		return err_set(err, errlen, "%s: resample: %s",
		    enc->kind == VIDEO_3GP ? "3gp" : "mp4", msg);
	}
	if (got > 0 && av_audio_fifo_write(enc->fifo, (void **)out, got) !=
	    got)
		return err_set(err, errlen, "%s: audio fifo full",
		    enc->kind == VIDEO_3GP ? "3gp" : "mp4");
	return got;
}

/* n samples through the resampler and the coder (no muxer, no flag). */
static int
video_enc_code(struct video_enc *enc, const int16_t *pcm, size_t n,
    char *err, size_t errlen)
{
	size_t	done, k;

	for (done = 0; done < n; done += k) {
		k = n - done > VIDEO_ENC_CHUNK ? VIDEO_ENC_CHUNK : n - done;
		if (video_enc_resample(enc, pcm + done, (int)k, err,
		    errlen) == -1 || video_enc_drain(enc, 0, err, errlen) == -1)
			return -1;
	}
	return 0;
}

static void *
video_enc_amr_thread(void *arg)
{
	struct video_enc	*enc = arg;

	enc->thr_rv = video_enc_code(enc, enc->thr_pcm, enc->thr_n,
	    enc->thr_err, sizeof(enc->thr_err));
	return NULL;
}

/* Wait for the AMR-NB thread, then mux what it coded. */
static int
video_enc_join(struct video_enc *enc, char *err, size_t errlen)
{
	if (enc->thr_live) {
		pthread_join(enc->thr, NULL);
		enc->thr_live = 0;
		free(enc->thr_pcm);
		enc->thr_pcm = NULL;
		if (enc->thr_rv == -1) {
			enc->failed = 1;
			return err_set(err, errlen, "%s", enc->thr_err);
		}
	}
	return enc->kind == VIDEO_3GP ? video_enc_amr_out(enc, err, errlen) :
	    0;
}

/*
 * A second of speech or more for the 3GP: coded by a thread while the
 * frames are drawn (the 25-word message's 30 ms of AMR-NB beside them
 * on the second core); the same packets, so the same file.
 */
static int
video_enc_audio_thread(struct video_enc *enc, const int16_t *pcm, size_t n)
{
	if (enc->kind != VIDEO_3GP || enc->silent ||
	    n < (size_t)enc->in_rate ||
	    (enc->thr_pcm = malloc(n * sizeof(*pcm))) == NULL)
		return -1;
	memcpy(enc->thr_pcm, pcm, n * sizeof(*pcm));
	enc->thr_n = n;
	if (pthread_create(&enc->thr, NULL, video_enc_amr_thread, enc) != 0) {
		free(enc->thr_pcm);
		enc->thr_pcm = NULL;
		return -1;
	}
	enc->thr_live = 1;
	return 0;
}

int
video_enc_audio(struct video_enc *enc, const int16_t *pcm, size_t n,
    char *err, size_t errlen)
{
	size_t	done, k;

	if (enc->failed)
		return video_enc_fail(enc, err, errlen,
		    "encoder failed before");
	if (n > 0 && pcm == NULL)
		return video_enc_fail(enc, err, errlen, "no samples");
	if (video_enc_join(enc, err, errlen) == -1)
		return -1;
	if (video_enc_audio_thread(enc, pcm, n) == 0) {
		enc->nsamples += n;
		return video_enc_flush_queue(enc, err, errlen);
	}
	for (done = 0; done < n; done += k) {
		k = n - done > VIDEO_ENC_CHUNK ? VIDEO_ENC_CHUNK : n - done;
		if (video_enc_code(enc, pcm + done, k, err, errlen) == -1) {
			enc->failed = 1;
			return -1;
		}
		if (enc->kind == VIDEO_3GP &&
		    video_enc_amr_out(enc, err, errlen) == -1)
			return -1;
		enc->nsamples += k;
		if (video_enc_flush_queue(enc, err, errlen) == -1)
			return -1;
	}
	return 0;
}

static void
video_enc_free(struct video_enc *enc)
{
	if (enc->queue != NULL)
		while (enc->qlen > 0) {
			av_frame_free(&enc->queue[enc->qhead]);
			enc->qhead = (enc->qhead + 1) % enc->qcap;
			enc->qlen--;
		}
	if (enc->thr_live)
		pthread_join(enc->thr, NULL);
	free(enc->thr_pcm);
	free(enc->apk);
	free(enc->queue);
	av_frame_free(&enc->last);
	av_frame_free(&enc->conv);
	avcodec_free_context(&enc->vctx);
	avcodec_free_context(&enc->actx);
	if (enc->amr != NULL)
		Encoder_Interface_exit(enc->amr);
	av_packet_free(&enc->pkt);
	sws_freeContext(enc->sws);
	swr_free(&enc->swr);
	if (enc->fifo != NULL)
		av_audio_fifo_free(enc->fifo);
	av_free(enc->abuf);
	if (enc->oc != NULL) {
		if (enc->oc->pb != NULL)
			avio_closep(&enc->oc->pb);
		avformat_free_context(enc->oc);
	}
	free(enc->path);
	free(enc);
}

void
video_enc_abort(struct video_enc *enc)
{
	char	*path;

	if (enc == NULL)
		return;
	path = enc->path;
	enc->path = NULL;
	video_enc_free(enc);
	if (path != NULL) {
		unlink(path);
		free(path);
	}
}

static int
video_enc_finish(struct video_enc *enc, char *err, size_t errlen)
{
	static const int16_t	 zero[VIDEO_ENC_CHUNK];
	AVFrame			*f;
	int64_t			 nframes, n;
	int			 ret, got;

	if (enc->failed)
		return video_enc_fail(enc, err, errlen,
		    "encoder failed before");
	if (enc->nin == 0)
		return video_enc_fail(enc, err, errlen, "no frames");
	if (video_enc_join(enc, err, errlen) == -1)
		return -1;
	if (enc->silent) {
		nframes = enc->nin;
		n = (nframes * enc->in_rate + enc->fps / 2) / enc->fps;
		while (n > 0) {
			got = n > VIDEO_ENC_CHUNK ? VIDEO_ENC_CHUNK : (int)n;
			if (video_enc_audio(enc, zero, (size_t)got, err,
			    errlen) == -1)
				return -1;
			n -= got;
		}
	} else
		nframes = (int64_t)((2 * enc->nsamples * (uint64_t)enc->fps +
		    (uint64_t)enc->in_rate) / (2 * (uint64_t)enc->in_rate));
	if (nframes < 1)
		nframes = 1;

	/* The resampler's tail, the short last frame, the encoder's tail. */
	do {
		if ((got = video_enc_resample(enc, NULL, 0, err, errlen)) < 0)
			return -1;
	} while (got > 0);
	if (video_enc_drain(enc, 1, err, errlen) == -1 ||
	    (enc->kind == VIDEO_3GP && video_enc_amr_out(enc, err,
	    errlen) == -1))
		return -1;
	if (enc->actx != NULL) {
		if ((ret = avcodec_send_frame(enc->actx, NULL)) < 0)
			return video_enc_averr(enc, "audio flush", ret, err,
			    errlen);
		if (video_enc_receive(enc, enc->actx, enc->ast, err,
		    errlen) == -1)
			return -1;
	}

	/* Cut the frames past the sound, or hold the last one to its end. */
	while (enc->qlen > 0 && enc->vpts < nframes) {
		f = enc->queue[enc->qhead];
		enc->queue[enc->qhead] = NULL;
		enc->qhead = (enc->qhead + 1) % enc->qcap;
		enc->qlen--;
		if (video_enc_send(enc, f, err, errlen) == -1) {
			av_frame_free(&f);
			return -1;
		}
	}
	while (enc->vpts < nframes) {
		if ((f = av_frame_clone(enc->last)) == NULL)
			return video_enc_fail(enc, err, errlen,
			    "out of memory");
		if (video_enc_send(enc, f, err, errlen) == -1) {
			av_frame_free(&f);
			return -1;
		}
	}
	if ((ret = avcodec_send_frame(enc->vctx, NULL)) < 0)
		return video_enc_averr(enc, "video flush", ret, err, errlen);
	if (video_enc_receive(enc, enc->vctx, enc->vst, err, errlen) == -1)
		return -1;
	if ((ret = av_write_trailer(enc->oc)) < 0)
		return video_enc_averr(enc, "trailer", ret, err, errlen);
	if ((ret = avio_closep(&enc->oc->pb)) < 0)
		return video_enc_averr(enc, "close", ret, err, errlen);
	return 0;
}

int
video_enc_close(struct video_enc *enc, char *err, size_t errlen)
{
	if (video_enc_finish(enc, err, errlen) == -1) {
		video_enc_abort(enc);
		return -1;
	}
	video_enc_free(enc);
	return 0;
}

static int
video_enc_open_video(struct video_enc *enc, char *err, size_t errlen)
{
	const AVCodec	*codec;
	const char	*opt[3] = { NULL, NULL, NULL };
	const char	*val[3] = { NULL, NULL, NULL };
	int		 ret, i;

	codec = enc->kind == VIDEO_3GP ?
	    avcodec_find_encoder(AV_CODEC_ID_H263) :
	    avcodec_find_encoder_by_name("libx264");
	if (codec == NULL)
		return video_enc_fail(enc, err, errlen,
		    "no %s encoder in libavcodec",
		    enc->kind == VIDEO_3GP ? "h263" : "libx264");
	if ((enc->vctx = avcodec_alloc_context3(codec)) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	enc->vctx->width = enc->w;
	enc->vctx->height = enc->h;
	enc->vctx->pix_fmt = AV_PIX_FMT_YUV420P;
	enc->vctx->time_base = (AVRational){ 1, enc->fps };
	enc->vctx->framerate = (AVRational){ enc->fps, 1 };
	enc->vctx->sample_aspect_ratio = (AVRational){ 1, 1 };
	enc->vctx->gop_size = enc->fps * 5;
	enc->vctx->thread_count = 1;	/* a process per job; same bytes */
	enc->vctx->flags |= AV_CODEC_FLAG_BITEXACT;
	if (enc->oc->oformat->flags & AVFMT_GLOBALHEADER)
		enc->vctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
	if (enc->kind == VIDEO_3GP) {
		/* Baseline H.263 (ITU-T H.263 without annexes). */
		enc->vctx->max_b_frames = 0;
		enc->vctx->bit_rate = VIDEO_ENC_3GP_BITRATE;
		enc->vctx->rc_max_rate = VIDEO_ENC_3GP_MAXRATE;
		enc->vctx->rc_buffer_size = VIDEO_ENC_3GP_BUFSIZE;
		enc->vctx->qmin = 2;
		enc->vctx->qmax = 31;
		/*
		 * Simple macroblock decisions: rate-distortion ones ("rd")
		 * gave the 25-word message 1 % fewer bytes at the same PSNR
		 * (41.3 dB) for 4 ms more of the render budget.
		 */
		opt[0] = "mbd";
		val[0] = "simple";
	} else {
		enc->vctx->color_range = AVCOL_RANGE_MPEG;
		enc->vctx->colorspace = AVCOL_SPC_SMPTE170M;
		enc->vctx->color_primaries = AVCOL_PRI_SMPTE170M;
		enc->vctx->color_trc = AVCOL_TRC_SMPTE170M;
		/*
		 * ultrafast with CABAC, the loop filter and B-frames back:
		 * 30 ms less CPU than veryfast for the 25-word message at
		 * QCIF, 0.4 dB better at crf 26 than veryfast at 23, for a
		 * quarter more bytes (livemail-renderd(8)).
		 */
		opt[0] = "preset";
		val[0] = "ultrafast";
		opt[1] = "crf";
		val[1] = "26";
		opt[2] = "x264-params";
		val[2] = "cabac=1:deblock=1:bframes=3:b-adapt=0";
	}
	/* Options move between the context and the codec across versions. */
	for (i = 0; i < 3 && opt[i] != NULL; i++)
		if ((ret = av_opt_set(enc->vctx, opt[i], val[i],
		    AV_OPT_SEARCH_CHILDREN)) < 0)
			return video_enc_averr(enc, opt[i], ret, err, errlen);
	if ((ret = avcodec_open2(enc->vctx, codec, NULL)) < 0)
		return video_enc_averr(enc, "open video encoder", ret, err,
		    errlen);
	if ((enc->vst = avformat_new_stream(enc->oc, NULL)) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	enc->vst->time_base = enc->vctx->time_base;
	if ((ret = avcodec_parameters_from_context(enc->vst->codecpar,
	    enc->vctx)) < 0)
		return video_enc_averr(enc, "video stream", ret, err, errlen);
	return 0;
}

/*
 * FFmpeg's AAC coder with its "fast" search: "twoloop", the default,
 * spends 20 times the CPU for speech nobody tells apart at 32 kbit/s
 * (livemail-renderd(8), the render budget).
 */
static const char	*video_enc_coder = "fast";

void
video_enc_aac_coder(const char *name)
{
	video_enc_coder = name != NULL ? name : "fast";
}

static int
video_enc_aac_open(AVCodecContext *ctx, const AVCodec *codec)
{
	AVDictionary	*d = NULL;
	int		 ret;

	if ((ret = av_dict_set(&d, "aac_coder", video_enc_coder, 0)) < 0)
		return ret;
	ret = avcodec_open2(ctx, codec, &d);
	av_dict_free(&d);
	return ret;
}

/* AAC keeps the PCM rate when AAC has it (22050 does), else 44.1 kHz. */
static int
video_enc_aac_rate(const AVCodec *codec, int rate)
{
	const int	*r;

	for (r = codec->supported_samplerates; r != NULL && *r != 0; r++)
		if (*r == rate)
			return rate;
	return VIDEO_ENC_AAC_RATE;
}

static int
video_enc_open_audio(struct video_enc *enc, int pcm_rate, char *err,
    size_t errlen)
{
	AVChannelLayout	 mono = AV_CHANNEL_LAYOUT_MONO;
	const AVCodec	*codec;
	enum AVSampleFormat fmt;
	int		 ret;

	if ((enc->ast = avformat_new_stream(enc->oc, NULL)) == NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	if (enc->kind == VIDEO_3GP) {
		if ((enc->amr = Encoder_Interface_init(0)) == NULL)
			return video_enc_fail(enc, err, errlen,
			    "3gp: AMR-NB encoder init");
		enc->out_rate = VIDEO_ENC_AMR_RATE;
		enc->frame_size = VIDEO_ENC_AMR_FRAME;
		fmt = AV_SAMPLE_FMT_S16;
		/*
		 * No libavcodec encoder: the mov muxer's samr/damr boxes
		 * (3GPP TS 26.244 6.5) are written from these fields.
		 */
		enc->ast->time_base = (AVRational){ 1, VIDEO_ENC_AMR_RATE };
		enc->ast->codecpar->codec_type = AVMEDIA_TYPE_AUDIO;
		enc->ast->codecpar->codec_id = AV_CODEC_ID_AMR_NB;
		enc->ast->codecpar->sample_rate = VIDEO_ENC_AMR_RATE;
		enc->ast->codecpar->frame_size = VIDEO_ENC_AMR_FRAME;
		enc->ast->codecpar->bit_rate = 12200;
		if ((ret = av_channel_layout_copy(
		    &enc->ast->codecpar->ch_layout, &mono)) < 0)
			return video_enc_averr(enc, "audio stream", ret, err,
			    errlen);
	} else {
		if ((codec = avcodec_find_encoder_by_name("aac")) == NULL)
			return video_enc_fail(enc, err, errlen,
			    "no aac encoder in libavcodec");
		if ((enc->actx = avcodec_alloc_context3(codec)) == NULL)
			return video_enc_fail(enc, err, errlen,
			    "out of memory");
		enc->out_rate = video_enc_aac_rate(codec,
		    pcm_rate ? pcm_rate : VIDEO_ENC_AAC_RATE);
		fmt = AV_SAMPLE_FMT_FLTP;
		enc->actx->sample_fmt = fmt;
		enc->actx->sample_rate = enc->out_rate;
		enc->actx->bit_rate = enc->out_rate <= 24000 ? 32000 : 48000;
		enc->actx->time_base = (AVRational){ 1, enc->out_rate };
		enc->actx->thread_count = 1;
		enc->actx->flags |= AV_CODEC_FLAG_BITEXACT;
		if (enc->oc->oformat->flags & AVFMT_GLOBALHEADER)
			enc->actx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
		if ((ret = av_channel_layout_copy(&enc->actx->ch_layout,
		    &mono)) < 0 ||
		    (ret = video_enc_aac_open(enc->actx, codec)) < 0)
			return video_enc_averr(enc, "open audio encoder", ret,
			    err, errlen);
		enc->frame_size = enc->actx->frame_size;
		enc->ast->time_base = enc->actx->time_base;
		if ((ret = avcodec_parameters_from_context(enc->ast->codecpar,
		    enc->actx)) < 0)
			return video_enc_averr(enc, "audio stream", ret, err,
			    errlen);
	}
	enc->silent = pcm_rate == 0;
	enc->in_rate = enc->silent ? enc->out_rate : pcm_rate;
	if ((ret = swr_alloc_set_opts2(&enc->swr, &mono, fmt, enc->out_rate,
	    &mono, AV_SAMPLE_FMT_S16, enc->in_rate, 0, NULL)) < 0 ||
	    (ret = swr_init(enc->swr)) < 0)
		return video_enc_averr(enc, "resampler", ret, err, errlen);
	/* Room for one chunk after resampling, plus the filter's tail. */
	enc->abuf_samples = (int)((int64_t)VIDEO_ENC_CHUNK * enc->out_rate /
	    enc->in_rate) + 256;
	if ((ret = av_samples_alloc(&enc->abuf, NULL, 1, enc->abuf_samples,
	    fmt, 0)) < 0)
		return video_enc_averr(enc, "audio buffer", ret, err, errlen);
	if ((enc->fifo = av_audio_fifo_alloc(fmt, 1, enc->frame_size * 4)) ==
	    NULL)
		return video_enc_fail(enc, err, errlen, "out of memory");
	return 0;
}

struct video_enc *
video_enc_open(enum video_kind kind, int w, int h, int fps, int pcm_rate,
    const char *path, char *err, size_t errlen)
{
	struct video_enc	*enc;
	AVDictionary		*opts = NULL;
	const char		*name = kind == VIDEO_3GP ? "3gp" : "mp4";
	int			 ret;

	if (kind != VIDEO_3GP && kind != VIDEO_MP4) {
		err_set(err, errlen, "unknown video kind %d", kind);
		return NULL;
	}
	if (kind == VIDEO_3GP && !((w == 128 && h == 96) ||
	    (w == 176 && h == 144) || (w == 352 && h == 288))) {
		err_set(err, errlen, "3gp: H.263 has no %dx%d "
		    "(128x96, 176x144 or 352x288)", w, h);
		return NULL;
	}
	if (kind == VIDEO_MP4 && (w < 16 || h < 16 || w > 4096 || h > 4096)) {
		err_set(err, errlen, "mp4: size %dx%d not in "
		    "16x16..4096x4096", w, h);
		return NULL;
	}
	if (fps < 1 || fps > VIDEO_ENC_MAX_FPS) {
		err_set(err, errlen, "%s: frame rate %d not in 1..%d",
		    name, fps, VIDEO_ENC_MAX_FPS);
		return NULL;
	}
	if (pcm_rate < 0 || pcm_rate > VIDEO_ENC_MAX_RATE ||
	    (pcm_rate > 0 && pcm_rate < 4000)) {
		err_set(err, errlen, "%s: PCM rate %d Hz", name,
		    pcm_rate);
		return NULL;
	}
	if (path == NULL || *path == '\0') {
		err_set(err, errlen, "%s: no output path", name);
		return NULL;
	}
	if ((enc = calloc(1, sizeof(*enc))) == NULL ||
	    (enc->path = strdup(path)) == NULL ||
	    (enc->pkt = av_packet_alloc()) == NULL) {
		if (enc != NULL)
			video_enc_free(enc);
		err_set(err, errlen, "%s: out of memory", name);
		return NULL;
	}
	enc->kind = kind;
	enc->w = kind == VIDEO_MP4 ? w & ~1 : w;
	enc->h = kind == VIDEO_MP4 ? h & ~1 : h;
	enc->fps = fps;
	if ((ret = avformat_alloc_output_context2(&enc->oc, NULL, name,
	    path)) < 0) {
		video_enc_averr(enc, "muxer", ret, err, errlen);
		video_enc_free(enc);
		return NULL;
	}
	/* No version strings or times in the file: same input, same bytes. */
	enc->oc->flags |= AVFMT_FLAG_BITEXACT;
	/*
	 * Interleave by time however far the AMR-NB thread lags the
	 * frames: the packets are held until each stream has one.
	 */
	enc->oc->max_interleave_delta = 0;
	if (video_enc_open_video(enc, err, errlen) == -1 ||
	    video_enc_open_audio(enc, pcm_rate, err, errlen) == -1) {
		video_enc_free(enc);
		return NULL;
	}
	if ((ret = avio_open(&enc->oc->pb, path, AVIO_FLAG_WRITE)) < 0) {
		video_enc_averr(enc, path, ret, err, errlen);
		video_enc_free(enc);
		return NULL;
	}
	/*
	 * moov first, so phones and browsers play while downloading; the
	 * muxer moves it there in av_write_trailer by rewriting the file.
	 */
	av_dict_set(&opts, "movflags", "+faststart", 0);
	ret = avformat_write_header(enc->oc, &opts);
	av_dict_free(&opts);
	if (ret < 0) {
		video_enc_averr(enc, "header", ret, err, errlen);
		video_enc_abort(enc);
		return NULL;
	}
	return enc;
}
