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
 * Unit tests of core/media/video_enc.c, read back with libavformat and
 * libavcodec's decoders: codecs, sizes, sample rates, channels, track
 * durations against the speech, every frame decodable, moov before
 * mdat, the 3GP size budget, byte-identical output, cut and pad, errors.
 * (tests/integ/encoders_ffprobe.sh asks ffprobe the same questions.)
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>

#include "media_synth.h"
#include "tap.h"
#include "video_enc.h"

#define RATE	22050

enum feed {
	FEED_ALONG,		/* each frame's audio with it */
	FEED_AUDIO_FIRST,
	FEED_FRAMES_FIRST,
	FEED_SILENT		/* pcm_rate 0 */
};

struct info {
	char		 brand[16];
	enum AVCodecID	 vcodec, acodec;
	int		 w, h, pix_fmt;
	int		 rate, channels;
	double		 vdur, adur;
	int		 vframes, aframes;	/* decoded */
	int		 decode_errors;
	long		 bytes;
	int		 moov_first;
};

static char	tmpdir[64];

/* Frames fw x fh with channels, PCM at rate, into a w x h file. */
static int
encode_as(enum video_kind kind, int w, int h, int fw, int fh, int channels,
    int rate, int fps, double seconds, int nframes, enum feed feed,
    const char *path)
{
	struct video_enc	*enc;
	struct image		 im;
	int16_t			*pcm;
	size_t			 n, a, b;
	char			 err[256];
	int			 k, rv = 0;

	n = (size_t)(seconds * rate);
	if ((pcm = malloc(n * sizeof(*pcm) + 1)) == NULL)
		return -1;
	media_synth_pcm(pcm, n, rate, 0);
	image_alloc(&im, fw, fh, channels);
	enc = video_enc_open(kind, w, h, fps, feed == FEED_SILENT ? 0 : rate,
	    path, err, sizeof(err));
	if (enc == NULL) {
		tap_diag("open: %s", err);
		rv = -1;
		goto out;
	}
	if (feed == FEED_AUDIO_FIRST &&
	    video_enc_audio(enc, pcm, n, err, sizeof(err)) == -1)
		goto fail;
	for (k = 0; k < nframes; k++) {
		media_synth_face(&im, k, fps, 1);
		if (video_enc_frame(enc, &im, err, sizeof(err)) == -1)
			goto fail;
		if (feed != FEED_ALONG)
			continue;
		a = (size_t)((uint64_t)k * rate / fps);
		b = (size_t)((uint64_t)(k + 1) * rate / fps);
		if (a < n && video_enc_audio(enc, pcm + a, (b < n ? b : n) -
		    a, err, sizeof(err)) == -1)
			goto fail;
	}
	if (feed == FEED_ALONG && (size_t)((uint64_t)nframes * rate / fps) <
	    n) {
		a = (size_t)((uint64_t)nframes * rate / fps);
		if (video_enc_audio(enc, pcm + a, n - a, err, sizeof(err)) ==
		    -1)
			goto fail;
	}
	if (feed == FEED_FRAMES_FIRST &&
	    video_enc_audio(enc, pcm, n, err, sizeof(err)) == -1)
		goto fail;
	if (video_enc_close(enc, err, sizeof(err)) == -1) {
		tap_diag("close: %s", err);
		rv = -1;
	}
	goto out;
fail:
	tap_diag("encode: %s", err);
	video_enc_abort(enc);
	rv = -1;
out:
	image_free(&im);
	free(pcm);
	return rv;
}

static int
encode(enum video_kind kind, int w, int h, int fps, double seconds,
    int nframes, enum feed feed, const char *path)
{
	return encode_as(kind, w, h, w, h, 3, RATE, fps, seconds, nframes,
	    feed, path);
}

static int
decode_all(AVCodecContext *ctx, AVPacket *pkt, AVFrame *f, int *count)
{
	int	ret;

	if ((ret = avcodec_send_packet(ctx, pkt)) < 0)
		return -1;
	while ((ret = avcodec_receive_frame(ctx, f)) >= 0)
		(*count)++;
	return ret == AVERROR(EAGAIN) || ret == AVERROR_EOF ? 0 : -1;
}

/* Top-level ISO BMFF boxes: is moov before mdat? */
static int
moov_first(const char *path)
{
	FILE		*fp;
	unsigned char	 h[8];
	long		 off = 0, size;
	int		 rv = 0;

	if ((fp = fopen(path, "rb")) == NULL)
		return 0;
	while (fseek(fp, off, SEEK_SET) == 0 && fread(h, 1, 8, fp) == 8) {
		size = (long)h[0] << 24 | h[1] << 16 | h[2] << 8 | h[3];
		if (memcmp(h + 4, "moov", 4) == 0) {
			rv = 1;
			break;
		}
		if (memcmp(h + 4, "mdat", 4) == 0 || size < 8)
			break;
		off += size;
	}
	fclose(fp);
	return rv;
}

static int
probe(const char *path, struct info *in)
{
	AVFormatContext		*fc = NULL;
	AVCodecContext		*dec[2] = { NULL, NULL };
	AVDictionaryEntry	*e;
	AVPacket		*pkt;
	AVFrame			*f;
	AVStream		*st;
	const AVCodec		*c;
	unsigned		 i;
	int			 vi = -1, ai = -1;
	FILE			*fp;

	memset(in, 0, sizeof(*in));
	if ((fp = fopen(path, "rb")) != NULL) {
		fseek(fp, 0, SEEK_END);
		in->bytes = ftell(fp);
		fclose(fp);
	}
	in->moov_first = moov_first(path);
	if (avformat_open_input(&fc, path, NULL, NULL) < 0)
		return -1;
	if (avformat_find_stream_info(fc, NULL) < 0) {
		avformat_close_input(&fc);
		return -1;
	}
	if ((e = av_dict_get(fc->metadata, "major_brand", NULL, 0)) != NULL)
		snprintf(in->brand, sizeof(in->brand), "%s", e->value);
	for (i = 0; i < fc->nb_streams; i++) {
		st = fc->streams[i];
		if (st->codecpar->codec_type == AVMEDIA_TYPE_VIDEO && vi < 0) {
			vi = (int)i;
			in->vcodec = st->codecpar->codec_id;
			in->w = st->codecpar->width;
			in->h = st->codecpar->height;
			in->pix_fmt = st->codecpar->format;
			in->vdur = st->duration * av_q2d(st->time_base);
		} else if (st->codecpar->codec_type == AVMEDIA_TYPE_AUDIO &&
		    ai < 0) {
			ai = (int)i;
			in->acodec = st->codecpar->codec_id;
			in->rate = st->codecpar->sample_rate;
			in->channels = st->codecpar->ch_layout.nb_channels;
			in->adur = st->duration * av_q2d(st->time_base);
		} else
			continue;
		c = avcodec_find_decoder(st->codecpar->codec_id);
		dec[ai == (int)i] = avcodec_alloc_context3(c);
		avcodec_parameters_to_context(dec[ai == (int)i], st->codecpar);
		if (avcodec_open2(dec[ai == (int)i], c, NULL) < 0)
			in->decode_errors++;
	}
	pkt = av_packet_alloc();
	f = av_frame_alloc();
	while (av_read_frame(fc, pkt) >= 0) {
		if (pkt->stream_index == vi && dec[0] != NULL)
			in->decode_errors -= decode_all(dec[0], pkt, f,
			    &in->vframes);
		else if (pkt->stream_index == ai && dec[1] != NULL)
			in->decode_errors -= decode_all(dec[1], pkt, f,
			    &in->aframes);
		av_packet_unref(pkt);
	}
	for (i = 0; i < 2; i++)
		if (dec[i] != NULL)
			in->decode_errors -= decode_all(dec[i], NULL, f,
			    i ? &in->aframes : &in->vframes);
	av_frame_free(&f);
	av_packet_free(&pkt);
	avcodec_free_context(&dec[0]);
	avcodec_free_context(&dec[1]);
	avformat_close_input(&fc);
	return 0;
}

static int
same_file(const char *a, const char *b)
{
	FILE	*fa, *fb;
	int	 ca, cb, rv = 1;

	fa = fopen(a, "rb");
	fb = fopen(b, "rb");
	if (fa == NULL || fb == NULL)
		rv = 0;
	else
		do {
			ca = getc(fa);
			cb = getc(fb);
			if (ca != cb)
				rv = 0;
		} while (rv && ca != EOF);
	if (fa != NULL)
		fclose(fa);
	if (fb != NULL)
		fclose(fb);
	return rv;
}

static void
check_3gp(const char *name, double seconds, int fps, int nframes,
    enum feed feed, double want)
{
	struct info	in;
	char		path[128];

	snprintf(path, sizeof(path), "%s/a.3gp", tmpdir);
	if (encode(VIDEO_3GP, 176, 144, fps, seconds, nframes, feed,
	    path) == -1 || probe(path, &in) == -1) {
		tap_ok(0, "3gp %s: encodes and reads back", name);
		return;
	}
	tap_ok(1, "3gp %s: encodes and reads back (%ld bytes)", name,
	    in.bytes);
	tap_ok(strncmp(in.brand, "3gp", 3) == 0, "3gp %s: brand %s", name,
	    in.brand);
	tap_ok(in.vcodec == AV_CODEC_ID_H263 && in.w == 176 && in.h == 144,
	    "3gp %s: h263 %dx%d", name, in.w, in.h);
	tap_ok(in.acodec == AV_CODEC_ID_AMR_NB && in.rate == 8000 &&
	    in.channels == 1, "3gp %s: amr_nb %d Hz %d channel", name,
	    in.rate, in.channels);
	tap_ok(fabs(in.vdur - want) <= 0.1 && fabs(in.adur - want) <= 0.1,
	    "3gp %s: video %.3f s, audio %.3f s, speech %.3f s", name,
	    in.vdur, in.adur, want);
	tap_ok(in.decode_errors == 0 && in.vframes == (int)lround(want * fps)
	    && in.aframes == (int)ceil(want * 50 - 1e-9),
	    "3gp %s: %d video, %d AMR frames decode", name, in.vframes,
	    in.aframes);
	tap_ok(in.moov_first, "3gp %s: moov before mdat", name);
	unlink(path);
}

static void
check_mp4(const char *name, int w, int h, double seconds, int fps,
    int nframes, enum feed feed, double want)
{
	struct info	in;
	char		path[128];

	snprintf(path, sizeof(path), "%s/a.mp4", tmpdir);
	if (encode(VIDEO_MP4, w, h, fps, seconds, nframes, feed, path) == -1 ||
	    probe(path, &in) == -1) {
		tap_ok(0, "mp4 %s: encodes and reads back", name);
		return;
	}
	tap_ok(1, "mp4 %s: encodes and reads back (%ld bytes)", name,
	    in.bytes);
	tap_ok(in.vcodec == AV_CODEC_ID_H264 && in.w == (w & ~1) &&
	    in.h == (h & ~1) && in.pix_fmt == AV_PIX_FMT_YUV420P,
	    "mp4 %s: h264 yuv420p %dx%d", name, in.w, in.h);
	tap_ok(in.acodec == AV_CODEC_ID_AAC && in.channels == 1,
	    "mp4 %s: aac %d Hz %d channel", name, in.rate, in.channels);
	tap_ok(fabs(in.vdur - want) <= 0.1 && fabs(in.adur - want) <= 0.1,
	    "mp4 %s: video %.3f s, audio %.3f s, speech %.3f s", name,
	    in.vdur, in.adur, want);
	tap_ok(in.decode_errors == 0 && in.vframes == (int)lround(want * fps),
	    "mp4 %s: %d video frames decode", name, in.vframes);
	tap_ok(in.moov_first, "mp4 %s: moov before mdat (faststart)", name);
	unlink(path);
}

static void
check_budget_and_repeat(void)
{
	struct info	in;
	char		a[128], b[128];

	snprintf(a, sizeof(a), "%s/ten.3gp", tmpdir);
	snprintf(b, sizeof(b), "%s/ten2.3gp", tmpdir);
	if (encode(VIDEO_3GP, 176, 144, 12, 10, 120, FEED_ALONG, a) == 0 &&
	    probe(a, &in) == 0)
		tap_ok(in.bytes <= 100000 && fabs(in.vdur - 10) <= 0.1,
		    "3gp 10 s: %ld <= 100000 bytes", in.bytes);
	else
		tap_ok(0, "3gp 10 s encodes");
	tap_ok(encode(VIDEO_3GP, 176, 144, 12, 10, 120, FEED_ALONG, b) == 0 &&
	    same_file(a, b), "3gp re-encode is byte-identical");
	unlink(a);
	unlink(b);
	/* All the speech first: AMR-NB coded on a thread, the same file. */
	snprintf(a, sizeof(a), "%s/t.3gp", tmpdir);
	snprintf(b, sizeof(b), "%s/t2.3gp", tmpdir);
	tap_ok(encode(VIDEO_3GP, 176, 144, 12, 3, 36, FEED_ALONG, a) == 0 &&
	    encode(VIDEO_3GP, 176, 144, 12, 3, 36, FEED_AUDIO_FIRST, b) == 0 &&
	    same_file(a, b), "3gp re-encode is byte-identical (audio fed "
	    "along, or first and coded on a thread)");
	unlink(a);
	unlink(b);
	snprintf(a, sizeof(a), "%s/r.mp4", tmpdir);
	snprintf(b, sizeof(b), "%s/r2.mp4", tmpdir);
	tap_ok(encode(VIDEO_MP4, 176, 144, 12, 2, 24, FEED_ALONG, a) == 0 &&
	    encode(VIDEO_MP4, 176, 144, 12, 2, 24, FEED_AUDIO_FIRST, b) == 0 &&
	    same_file(a, b), "mp4 re-encode is byte-identical (audio fed "
	    "along or first)");
	unlink(a);
	unlink(b);
}

/*
 * An MP4 fed by video_enc_frame_like from a 3GP of the same frames is the
 * MP4 encoded alone, byte for byte; one of another size converts its own.
 */
static int
encode_like(int w, int h, const char *p3, const char *p4)
{
	struct video_enc	*v3, *v4;
	struct image		 im;
	int16_t			 pcm[RATE];
	char			 err[256];
	int			 k, rv = -1;

	media_synth_pcm(pcm, RATE, RATE, 0);
	image_alloc(&im, 176, 144, 3);
	v3 = video_enc_open(VIDEO_3GP, 176, 144, 12, RATE, p3, err,
	    sizeof(err));
	v4 = video_enc_open(VIDEO_MP4, w, h, 12, RATE, p4, err, sizeof(err));
	if (v3 == NULL || v4 == NULL ||
	    video_enc_audio(v3, pcm, RATE, err, sizeof(err)) == -1 ||
	    video_enc_audio(v4, pcm, RATE, err, sizeof(err)) == -1)
		goto out;
	for (k = 0; k < 12; k++) {
		media_synth_face(&im, k, 12, 1);
		if (video_enc_frame(v3, &im, err, sizeof(err)) == -1 ||
		    video_enc_frame_like(v4, v3, &im, err, sizeof(err)) == -1)
			goto out;
	}
	rv = video_enc_close(v3, err, sizeof(err)) == 0 &&
	    video_enc_close(v4, err, sizeof(err)) == 0 ? 0 : -1;
	v3 = v4 = NULL;
out:
	if (rv == -1)
		tap_diag("like: %s", err);
	video_enc_abort(v3);
	video_enc_abort(v4);
	image_free(&im);
	return rv;
}

static void
check_like(void)
{
	char	a[128], b[128], c[128];

	snprintf(a, sizeof(a), "%s/like.3gp", tmpdir);
	snprintf(b, sizeof(b), "%s/like.mp4", tmpdir);
	snprintf(c, sizeof(c), "%s/alone.mp4", tmpdir);
	tap_ok(encode_like(176, 144, a, b) == 0 &&
	    encode_as(VIDEO_MP4, 176, 144, 176, 144, 3, RATE, 12, 1, 12,
	    FEED_AUDIO_FIRST, c) == 0 && same_file(b, c),
	    "mp4 sharing the 3gp's YUV frames is the mp4 made alone");
	tap_ok(encode_like(320, 240, a, b) == 0 &&
	    encode_as(VIDEO_MP4, 320, 240, 176, 144, 3, RATE, 12, 1, 12,
	    FEED_AUDIO_FIRST, c) == 0 && same_file(b, c),
	    "mp4 of another size than its like scales its own frames");
	unlink(a);
	unlink(b);
	unlink(c);
}

/* Other input: frames of another size and RGBA, PCM at other rates. */
static void
check_inputs(void)
{
	struct info	in;
	char		path[128];

	snprintf(path, sizeof(path), "%s/i.3gp", tmpdir);
	tap_ok(encode_as(VIDEO_3GP, 176, 144, 200, 150, 4, 44100, 12, 1, 12,
	    FEED_ALONG, path) == 0 && probe(path, &in) == 0 &&
	    in.w == 176 && in.h == 144 && in.vframes == 12 &&
	    in.rate == 8000 && fabs(in.adur - 1) <= 0.1 &&
	    in.decode_errors == 0,
	    "3gp from 200x150 RGBA frames and 44.1 kHz PCM");
	unlink(path);
	snprintf(path, sizeof(path), "%s/i.mp4", tmpdir);
	tap_ok(encode_as(VIDEO_MP4, 320, 240, 176, 144, 1, 16000, 12, 1, 12,
	    FEED_ALONG, path) == 0 && probe(path, &in) == 0 &&
	    in.w == 320 && in.h == 240 && in.rate == 16000 &&
	    fabs(in.adur - 1) <= 0.1 && in.decode_errors == 0,
	    "mp4 320x240 from gray frames, AAC keeps 16 kHz");
	unlink(path);
	if (encode_as(VIDEO_MP4, 176, 144, 176, 144, 3, 11111, 12, 1, 12,
	    FEED_ALONG, path) == -1 || probe(path, &in) == -1)
		memset(&in, 0, sizeof(in));
	tap_ok(in.rate == 44100 && fabs(in.adur - 1) <= 0.1,
	    "mp4 from 11111 Hz PCM: AAC at 44.1 kHz (%d Hz, %.3f s)", in.rate,
	    in.adur);
	unlink(path);
}

static void
check_errors(void)
{
	struct video_enc	*enc;
	char			 err[256], path[128];

	snprintf(path, sizeof(path), "%s/e.3gp", tmpdir);
	err[0] = '\0';
	tap_ok(video_enc_open(VIDEO_3GP, 160, 120, 12, RATE, path, err,
	    sizeof(err)) == NULL && strstr(err, "176x144") != NULL,
	    "3gp refuses 160x120");
	tap_ok(video_enc_open(VIDEO_MP4, 8, 8, 12, RATE, path, err,
	    sizeof(err)) == NULL, "mp4 refuses 8x8");
	tap_ok(video_enc_open(VIDEO_3GP, 176, 144, 0, RATE, path, err,
	    sizeof(err)) == NULL && strstr(err, "frame rate") != NULL,
	    "refuses 0 fps");
	tap_ok(video_enc_open(VIDEO_3GP, 176, 144, 12, 100, path, err,
	    sizeof(err)) == NULL && strstr(err, "PCM rate") != NULL,
	    "refuses 100 Hz PCM");
	tap_ok(video_enc_open(VIDEO_3GP, 176, 144, 12, RATE,
	    "/nonexistent/dir/x.3gp", err, sizeof(err)) == NULL &&
	    strstr(err, "/nonexistent/dir/x.3gp") != NULL,
	    "unwritable path: \"%s\"", err);
	enc = video_enc_open(VIDEO_3GP, 176, 144, 12, RATE, path, err,
	    sizeof(err));
	tap_ok(enc != NULL && video_enc_close(enc, err, sizeof(err)) == -1 &&
	    strstr(err, "no frames") != NULL && access(path, F_OK) == -1,
	    "close without frames fails and removes the file");
	enc = video_enc_open(VIDEO_MP4, 64, 64, 12, RATE, path, err,
	    sizeof(err));
	if (enc != NULL)
		video_enc_abort(enc);
	tap_ok(enc != NULL && access(path, F_OK) == -1,
	    "abort removes the file");
}

/*
 * The first decoded frame's mean Y, U and V of the video in path, or -1.
 */
static int
first_yuv(const char *path, double *m)
{
	AVFormatContext	*fc = NULL;
	AVCodecContext	*dec = NULL;
	const AVCodec	*c;
	AVPacket	*pkt = av_packet_alloc();
	AVFrame		*f = av_frame_alloc();
	int		 vi = -1, rv = -1, p, x, y, got = 0;
	unsigned	 i;

	if (pkt == NULL || f == NULL ||
	    avformat_open_input(&fc, path, NULL, NULL) < 0)
		goto out;
	avformat_find_stream_info(fc, NULL);
	for (i = 0; i < fc->nb_streams && vi < 0; i++)
		if (fc->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO)
			vi = (int)i;
	if (vi < 0 || (c = avcodec_find_decoder(
	    fc->streams[vi]->codecpar->codec_id)) == NULL ||
	    (dec = avcodec_alloc_context3(c)) == NULL ||
	    avcodec_parameters_to_context(dec, fc->streams[vi]->codecpar) < 0 ||
	    avcodec_open2(dec, c, NULL) < 0)
		goto out;
	while (!got && av_read_frame(fc, pkt) >= 0) {
		if (pkt->stream_index == vi && avcodec_send_packet(dec, pkt) >= 0)
			got = avcodec_receive_frame(dec, f) >= 0;
		av_packet_unref(pkt);
	}
	if (!got && avcodec_send_packet(dec, NULL) >= 0)
		got = avcodec_receive_frame(dec, f) >= 0;
	if (!got || f->format != AV_PIX_FMT_YUV420P)
		goto out;
	for (p = 0; p < 3; p++) {
		int	pw = p ? (f->width + 1) / 2 : f->width;
		int	ph = p ? (f->height + 1) / 2 : f->height;

		m[p] = 0;
		for (y = 0; y < ph; y++)
			for (x = 0; x < pw; x++)
				m[p] += f->data[p][(size_t)y * f->linesize[p] + x];
		m[p] /= (double)pw * ph;
	}
	rv = 0;
out:
	av_frame_free(&f);
	av_packet_free(&pkt);
	avcodec_free_context(&dec);
	avformat_close_input(&fc);
	return rv;
}

/*
 * Flat RGB and RGBA frames the video's size come out in BT.601 limited
 * range (the colours the 3GP and MP4 say they carry), within the
 * coders' rounding.
 */
static void
check_colours(void)
{
	static const int	 rgb[3][3] = {
		{ 200, 100, 50 }, { 30, 160, 220 }, { 128, 128, 128 }
	};
	struct video_enc	*enc;
	struct image		 im;
	char			 path[128], err[256];
	double			 m[3], want[3];
	int			 k, n, x, y, c, kind, ok;

	for (kind = 0; kind < 2; kind++)
		for (k = 0; k < 3; k++) {
			int	 r = rgb[k][0], g = rgb[k][1], b = rgb[k][2];
			int	 ch = 3 + (k & 1);

			want[0] = 16 + (66 * r + 129 * g + 25 * b) / 256.0;
			want[1] = 128 + (-38 * r - 74 * g + 112 * b) / 256.0;
			want[2] = 128 + (112 * r - 94 * g - 18 * b) / 256.0;
			snprintf(path, sizeof(path), "%s/c%d%d.%s", tmpdir,
			    kind, k, kind ? "mp4" : "3gp");
			image_alloc(&im, 176, 144, ch);
			for (y = 0; y < im.h; y++)
				for (x = 0; x < im.w; x++)
					for (c = 0; c < ch; c++)
						im.px[(size_t)y * im.stride +
						    (size_t)x * ch + c] =
						    (uint8_t)(c < 3 ?
						    rgb[k][c] : 255);
			enc = video_enc_open(kind ? VIDEO_MP4 : VIDEO_3GP, 176,
			    144, 12, 0, path, err, sizeof(err));
			ok = enc != NULL;
			for (n = 0; ok && n < 6; n++)
				ok = video_enc_frame(enc, &im, err,
				    sizeof(err)) == 0;
			if (enc != NULL && ok)
				ok = video_enc_close(enc, err,
				    sizeof(err)) == 0;
			else if (enc != NULL)
				video_enc_abort(enc);
			image_free(&im);
			ok = ok && first_yuv(path, m) == 0;
			tap_ok(ok && fabs(m[0] - want[0]) <= 3 &&
			    fabs(m[1] - want[1]) <= 3 &&
			    fabs(m[2] - want[2]) <= 3, "%s: RGB%s %d %d %d "
			    "is YUV %.1f %.1f %.1f (BT.601: %.1f %.1f %.1f)",
			    kind ? "mp4" : "3gp", ch == 4 ? "A" : "", r, g, b,
			    ok ? m[0] : -1, ok ? m[1] : -1, ok ? m[2] : -1,
			    want[0], want[1], want[2]);
			unlink(path);
		}
}

int
main(void)
{
	av_log_set_level(AV_LOG_ERROR);
	snprintf(tmpdir, sizeof(tmpdir), "/tmp/t_video_enc.XXXXXX");
	if (mkdtemp(tmpdir) == NULL) {
		perror("mkdtemp");
		return 1;
	}
	check_3gp("3 s along", 3, 12, 36, FEED_ALONG, 3);
	check_3gp("3 s, 1 s of frames too many", 3, 12, 48, FEED_ALONG, 3);
	check_3gp("2.5 s, half the frames", 2.5, 10, 12, FEED_AUDIO_FIRST,
	    2.5);
	check_3gp("2 s frames first", 2, 15, 30, FEED_FRAMES_FIRST, 2);
	check_3gp("1.5 s silent", 1.5, 12, 18, FEED_SILENT, 1.5);
	check_mp4("3 s along", 176, 144, 3, 12, 36, FEED_ALONG, 3);
	check_mp4("2 s 15 fps, odd size", 161, 121, 2, 15, 40, FEED_ALONG,
	    2);
	check_mp4("1.5 s silent", 176, 144, 1.5, 12, 18, FEED_SILENT, 1.5);
	check_budget_and_repeat();
	check_like();
	check_colours();
	check_inputs();
	check_errors();
	rmdir(tmpdir);
	return tap_done();
}
