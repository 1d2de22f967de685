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

/* The media pipeline (core/pipeline/pipeline.h). */

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "anim.h"
#include "audio_enc.h"
#include "clock.h"
#include "fba.h"
#include "file.h"
#include "gif_enc.h"
#include "pipeline.h"
#include "png.h"
#include "video_enc.h"
#include "wav.h"
#include "wbmp.h"

static const struct {
	const char	*ext;
	const char	*mime;
} pipeline_kinds[PIPELINE_NKINDS] = {
	[PIPELINE_GIF] = { "gif", "image/gif" },
	[PIPELINE_3GP] = { "3gp", "video/3gpp" },
	[PIPELINE_MP4] = { "mp4", "video/mp4" },
	[PIPELINE_WAV] = { "wav", "audio/wav" },
	[PIPELINE_FAP] = { "fap", "text/plain" },
	[PIPELINE_PNG] = { "png", "image/png" },
	[PIPELINE_WBMP] = { "wbmp", "image/vnd.wap.wbmp" },
	[PIPELINE_FBA] = { "fba", "application/x-livemail-fba" },
	[PIPELINE_OGG] = { "ogg", "audio/ogg; codecs=opus" },
	[PIPELINE_M4A] = { "m4a", "audio/mp4" },
	[PIPELINE_AMR] = { "amr", "audio/amr" },
};

/*
 * The framing of a head (pipeline_frame_rect()): its height is this
 * share of the frame's, with PIPELINE_FRAME_ABOVE of it above the skull,
 * and the frame at least PIPELINE_FRAME_WIDE times as wide as the head.
 */
#define PIPELINE_FRAME_HEAD	(2.0 / 3.0)
#define PIPELINE_FRAME_ABOVE	0.2
#define PIPELINE_FRAME_WIDE	1.3
#define PIPELINE_MMS_W		176	/* 3GP for MMS: QCIF only */
#define PIPELINE_MMS_H		144

/*
 * A renderer at one output size. Framed on the head, it renders a crop
 * of the photo: the mesh moved into the crop's space, uv onto the crop.
 */
struct pipeline_view {
	struct face_render	 fr;
	int			 live;		/* fr set up */
	int			 cropped;
	struct image		 photo;		/* the crop */
	struct mesh		 neutral;	/* in the crop's space */
	struct mesh		 cur;		/* this frame, there */
	float			 dx, dy;	/* crop origin, photo space */
};

/* One run: the encoders of every output, fed frame by frame. */
struct pipeline_run {
	const struct pipeline_out	*outs;
	size_t				 nouts;
	struct gif_enc			*gif[PIPELINE_MAX_OUTS];
	struct video_enc		*video[PIPELINE_MAX_OUTS];
	struct image			 still;	/* the middle frame */
};

int
pipeline_kind_of(const char *path)
{
	const char	*dot = strrchr(path, '.');
	int		 k;

	if (dot == NULL || strchr(dot, '/') != NULL)
		return -1;
	for (k = 0; k < PIPELINE_NKINDS; k++)
		if (strcasecmp(dot + 1, pipeline_kinds[k].ext) == 0)
			return k;
	return -1;
}

const char *
pipeline_kind_ext(enum pipeline_kind k)
{
	return pipeline_kinds[k].ext;
}

const char *
pipeline_kind_mime(enum pipeline_kind k)
{
	return pipeline_kinds[k].mime;
}

void
pipeline_opts_init(struct pipeline_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->mode = FACE_RENDER_PHOTO;
	o->w = 176;
	o->h = 144;
	o->fps = 12;
	o->seed = 1;
	speech_opts_init(&o->speech);
}

static double
pipeline_clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

int
pipeline_frame_rect(int pw, int ph, const double head[4], int w, int h,
    int rect[4])
{
	double	hh = head[3] - head[1], hw = head[2] - head[0], vw, vh;
	int	cw, ch;

	if (pw <= 0 || ph <= 0 || w <= 0 || h <= 0 || !(hh > 0) ||
	    !(hw > 0) || !(hh < 1e6) || !(hw < 1e6))
		return -1;
	vh = fmax(hh / PIPELINE_FRAME_HEAD, PIPELINE_FRAME_WIDE * hw * h / w);
	vw = vh * w / h;
	/* No bigger than the photo: the largest such rectangle in it. */
	if (vh > ph) {
		vh = ph;
		vw = vh * w / h;
	}
	if (vw > pw) {
		vw = pw;
		vh = vw * h / w;
	}
	cw = (int)pipeline_clamp(lround(vw), 1, pw);
	ch = (int)pipeline_clamp(lround(vh), 1, ph);
	rect[0] = (int)lround(pipeline_clamp((head[0] + head[2] - cw) / 2, 0,
	    pw - cw));
	rect[1] = (int)lround(pipeline_clamp(head[1] - PIPELINE_FRAME_ABOVE *
	    hh, 0, ph - ch));
	rect[2] = cw;
	rect[3] = ch;
	return cw == pw && ch == ph ? 0 : 1;
}

/*
 * The head in photo pixels (origin top left): from the top of the skull
 * (FDP 11.4) to the chin (2.1), as wide as the mesh between them.
 */
static int
pipeline_head_box(const struct character *c, double box[4])
{
	const struct face_model	*m = &c->model;
	const float		*p;
	double			 top, chin;
	size_t			 i;
	int			 vt, vc;

	vt = face_model_fdp_vertex(m, 11, 4);
	vc = face_model_fdp_vertex(m, 2, 1);
	if (vt < 0 || vc < 0)
		return -1;
	top = m->mesh.pos[3 * vt + 1];
	chin = m->mesh.pos[3 * vc + 1];
	if (!(top > chin))
		return -1;
	box[0] = INFINITY;
	box[2] = -INFINITY;
	for (i = 0; i < m->mesh.nverts; i++) {
		p = &m->mesh.pos[3 * i];
		if (p[1] >= chin && p[1] <= top) {
			box[0] = fmin(box[0], p[0]);
			box[2] = fmax(box[2], p[0]);
		}
	}
	/* Photo space has y up (face_render.h). */
	box[1] = c->photo.h - top;
	box[3] = c->photo.h - chin;
	return box[2] > box[0] ? 0 : -1;
}

/* Cut rect out of the photo and move the mesh into it. */
static int
pipeline_view_crop(struct pipeline_view *v, const struct character *c,
    const int rect[4])
{
	const struct image	*p = &c->photo;
	size_t			 i, row = (size_t)rect[2] * p->channels;
	float			 pw = (float)p->w, ph = (float)p->h;
	int			 y;

	if (image_alloc(&v->photo, rect[2], rect[3], p->channels) == -1)
		return -1;
	for (y = 0; y < rect[3]; y++)
		memcpy(v->photo.px + (size_t)y * v->photo.stride, p->px +
		    (size_t)(rect[1] + y) * p->stride + (size_t)rect[0] *
		    p->channels, row);
	v->dx = (float)rect[0];
	v->dy = (float)(p->h - rect[1] - rect[3]);
	if (mesh_copy(&v->neutral, &c->model.mesh) == -1 ||
	    mesh_copy(&v->cur, &c->model.mesh) == -1)
		return -1;
	for (i = 0; i < v->neutral.nverts; i++) {
		v->neutral.pos[3 * i] -= v->dx;
		v->neutral.pos[3 * i + 1] -= v->dy;
		/* uv stay the projection: the same texel, in the crop. */
		v->neutral.uv[2 * i] = (v->neutral.uv[2 * i] * pw - v->dx) /
		    (float)rect[2];
		v->neutral.uv[2 * i + 1] = (v->neutral.uv[2 * i + 1] * ph -
		    v->dy) / (float)rect[3];
	}
	memcpy(v->cur.uv, v->neutral.uv, v->neutral.nverts * 2 *
	    sizeof(float));
	v->cropped = 1;
	return 0;
}

static void
pipeline_view_free(struct pipeline_view *v)
{
	if (v->live)
		face_render_free(&v->fr);
	image_free(&v->photo);
	mesh_free(&v->neutral);
	mesh_free(&v->cur);
	memset(v, 0, sizeof(*v));
}

/*
 * Set v up for w x h (0 0: the photo's size), framed on the head when
 * frame says so and the mode shows the photo's camera.
 */
static int
pipeline_view_init(struct pipeline_view *v, const struct character *c,
    enum face_render_mode mode, int w, int h, int frame, char *err,
    size_t errlen)
{
	struct face_render_opts	fo;
	double			box[4];
	int			rect[4];

	memset(v, 0, sizeof(*v));
	face_render_opts_defaults(&fo);
	fo.mode = mode;
	fo.w = w;
	fo.h = h;
	if (frame && mode != FACE_RENDER_3D && w > 0 && h > 0 &&
	    pipeline_head_box(c, box) == 0 &&
	    pipeline_frame_rect(c->photo.w, c->photo.h, box, w, h,
	    rect) == 1) {
		if (pipeline_view_crop(v, c, rect) == -1) {
			snprintf(err, errlen, "out of memory");
			pipeline_view_free(v);
			return -1;
		}
		/* The rectangle has the aspect to a pixel: fill, no bars. */
		fo.fit = RASTER_FIT_CROP;
	}
	if (face_render_init(&v->fr, &fo, v->cropped ? &v->neutral :
	    &c->model.mesh, v->cropped ? &v->photo : &c->photo, err,
	    errlen) == -1) {
		pipeline_view_free(v);
		return -1;
	}
	v->live = 1;
	return 0;
}

/* Render the frame of mesh cur (photo space) into v->fr.t.color. */
static int
pipeline_view_frame(struct pipeline_view *v, const struct mesh *cur,
    char *err, size_t errlen)
{
	size_t	i;

	if (!v->cropped)
		return face_render_frame(&v->fr, cur, err, errlen);
	for (i = 0; i < cur->nverts; i++) {
		v->cur.pos[3 * i] = cur->pos[3 * i] - v->dx;
		v->cur.pos[3 * i + 1] = cur->pos[3 * i + 1] - v->dy;
		v->cur.pos[3 * i + 2] = cur->pos[3 * i + 2];
	}
	return face_render_frame(&v->fr, &v->cur, err, errlen);
}

/* Write a whole file through a temporary name, so no half file shows. */
static int
pipeline_write(const char *path, const void *buf, size_t len, char *err,
    size_t errlen)
{
	char	tmp[4096];

	snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid());
	return file_write(path, tmp, buf, len, err, errlen);
}

static void
pipeline_abort(struct pipeline_run *run)
{
	size_t	i;

	for (i = 0; i < run->nouts; i++) {
		if (run->gif[i] != NULL)
			gif_enc_close(run->gif[i], NULL, NULL, NULL, 0);
		if (run->video[i] != NULL)
			video_enc_abort(run->video[i]);
		run->gif[i] = NULL;
		run->video[i] = NULL;
	}
	image_free(&run->still);
}

static int
pipeline_open(struct pipeline_run *run, int w, int h, int fps,
    const int16_t *pcm, size_t nsamples, int rate, char *err, size_t errlen)
{
	size_t	i;

	for (i = 0; i < run->nouts; i++) {
		const struct pipeline_out	*o = &run->outs[i];

		switch (o->kind) {
		case PIPELINE_GIF:
			run->gif[i] = gif_enc_open(w, h, fps,
			    GIF_ENC_LOOP_FOREVER, err, errlen);
			if (run->gif[i] == NULL)
				return -1;
			break;
		case PIPELINE_3GP:
		case PIPELINE_MP4:
			/* MMS video is 176x144 whatever the frames are. */
			run->video[i] = video_enc_open(o->kind == PIPELINE_3GP ?
			    VIDEO_3GP : VIDEO_MP4, o->kind == PIPELINE_3GP ?
			    PIPELINE_MMS_W : (w & ~1), o->kind ==
			    PIPELINE_3GP ? PIPELINE_MMS_H : (h & ~1), fps,
			    pcm ? rate : 0, o->path, err, errlen);
			if (run->video[i] == NULL)
				return -1;
			/* Speech first: the encoder pairs frames with it. */
			if (pcm != NULL && video_enc_audio(run->video[i], pcm,
			    nsamples, err, errlen) == -1)
				return -1;
			break;
		default:
			break;
		}
	}
	return 0;
}

/* frame to every output but 3GP, which takes mms (176x144). */
static int
pipeline_frame(struct pipeline_run *run, const struct image *frame,
    const struct image *mms, int keep, char *err, size_t errlen)
{
	const struct image	*im, *took = NULL;
	struct video_enc	*like = NULL;
	size_t			 i;

	for (i = 0; i < run->nouts; i++) {
		if (run->gif[i] != NULL &&
		    gif_enc_frame(run->gif[i], frame, err, errlen) == -1)
			return -1;
		if (run->video[i] == NULL)
			continue;
		/* The 3GP and MP4 of one image: converted to YUV once. */
		im = run->outs[i].kind == PIPELINE_3GP ? mms : frame;
		if (video_enc_frame_like(run->video[i], im == took ? like :
		    NULL, im, err, errlen) == -1)
			return -1;
		if (like == NULL) {
			like = run->video[i];
			took = im;
		}
	}
	if (keep) {
		image_free(&run->still);
		if (image_copy(&run->still, frame) == -1) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
	}
	return 0;
}

/*
 * The speech alone: Opus in Ogg, or AAC in M4A, remuxed from the MP4
 * of this run when there is one (closed by then), else coded.
 * A FAP stream has no speech: silence as long as the stream.
 */
static int
pipeline_audio(struct pipeline_run *run, const struct pipeline_out *o,
    const struct fap_stream *fs, const int16_t *pcm, size_t nsamples,
    int rate, char *err, size_t errlen)
{
	int16_t	*z = NULL;
	size_t	 i;
	int	 rv;

	if (o->kind == PIPELINE_M4A)
		for (i = 0; i < run->nouts; i++)
			if (run->outs[i].kind == PIPELINE_MP4)
				return audio_enc_remux(run->outs[i].path,
				    o->path, err, errlen);
	/* AMR-NB only from a 3GP of the same run: the MMS's own speech. */
	if (o->kind == PIPELINE_AMR) {
		for (i = 0; i < run->nouts; i++)
			if (run->outs[i].kind == PIPELINE_3GP)
				return audio_enc_remux_amr(run->outs[i].path,
				    o->path, err, errlen);
		snprintf(err, errlen, "an .amr is made with a .3gp output");
		return -1;
	}
	if (pcm == NULL) {
		nsamples = (size_t)llround((double)fs->nframes / fs->fps *
		    SPEECH_SAMPLE_RATE);
		rate = SPEECH_SAMPLE_RATE;
		if ((z = calloc(nsamples ? nsamples : 1, sizeof(*z))) == NULL) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		pcm = z;
	}
	rv = audio_enc_write(o->kind == PIPELINE_OGG ? AUDIO_OPUS : AUDIO_AAC,
	    pcm, nsamples, rate, o->path, err, errlen);
	free(z);
	return rv;
}

static int
pipeline_close(struct pipeline_run *run, const struct fap_stream *fs,
    const int16_t *pcm, size_t nsamples, int rate, char *err, size_t errlen)
{
	uint8_t	*buf;
	char	*text;
	size_t	 len, i;
	int	 rv;

	for (i = 0; i < run->nouts; i++) {
		const struct pipeline_out	*o = &run->outs[i];

		buf = NULL;
		text = NULL;
		len = 0;
		switch (o->kind) {
		case PIPELINE_GIF:
			rv = gif_enc_close(run->gif[i], &buf, &len, err,
			    errlen);
			run->gif[i] = NULL;
			break;
		case PIPELINE_3GP:
		case PIPELINE_MP4:
			rv = video_enc_close(run->video[i], err, errlen);
			run->video[i] = NULL;
			if (rv == -1)
				return -1;
			continue;
		case PIPELINE_WAV:
			if (pcm != NULL)
				rv = wav_write(pcm, nsamples, rate, &buf, &len,
				    err, errlen);
			else {
				/* A FAP stream has no speech: silence. */
				size_t	 n = (size_t)llround((double)
				    fs->nframes / fs->fps * SPEECH_SAMPLE_RATE);
				int16_t	*z = calloc(n ? n : 1, sizeof(*z));

				if (z == NULL) {
					snprintf(err, errlen, "out of memory");
					return -1;
				}
				rv = wav_write(z, n, SPEECH_SAMPLE_RATE, &buf,
				    &len, err, errlen);
				free(z);
			}
			break;
		case PIPELINE_FAP:
			rv = fap_file_write(fs, &text, &len, err, errlen);
			buf = (uint8_t *)text;
			break;
		case PIPELINE_FBA:
			rv = fba_encode(fs, NULL, &buf, &len, err, errlen);
			break;
		case PIPELINE_OGG:
		case PIPELINE_M4A:
		case PIPELINE_AMR:
			continue;	/* below, after the MP4 and 3GP */
		case PIPELINE_PNG:
			rv = png_encode(&run->still, &buf, &len, err, errlen);
			break;
		case PIPELINE_WBMP:
			rv = wbmp_encode(&run->still, 0, &buf, &len, err,
			    errlen);
			break;
		default:
			rv = -1;
			snprintf(err, errlen, "unknown output");
			break;
		}
		if (rv == 0)
			rv = pipeline_write(o->path, buf, len, err, errlen);
		free(buf);
		if (rv == -1)
			return -1;
	}
	for (i = 0; i < run->nouts; i++)
		if ((run->outs[i].kind == PIPELINE_OGG ||
		    run->outs[i].kind == PIPELINE_M4A ||
		    run->outs[i].kind == PIPELINE_AMR) &&
		    pipeline_audio(run, &run->outs[i], fs, pcm, nsamples, rate,
		    err, errlen) == -1)
			return -1;
	image_free(&run->still);
	return 0;
}

/*
 * Render the frames of fs at out_fps (resampling by time), feed them to
 * every output, and close the outputs.
 */
static int
pipeline_run(const struct character *c, const struct fap_stream *fs,
    int out_fps, const int16_t *pcm, size_t nsamples, int rate,
    const struct pipeline_opts *o, const struct pipeline_out *outs,
    size_t nouts, struct pipeline_stats *st, char *err, size_t errlen)
{
	struct pipeline_run	 run;
	struct pipeline_view	 v, vm;
	struct mesh		 cur;
	struct fap_frame	 f;
	const struct image	*mms;
	double			 t0, t_enc = 0, t1, t_open;
	size_t			 n, i, idx;
	int			 rv = -1, frame, need_mms = 0;
	int			 moving = 0, still = 0;

	memset(&run, 0, sizeof(run));
	memset(&cur, 0, sizeof(cur));
	memset(&v, 0, sizeof(v));
	memset(&vm, 0, sizeof(vm));
	run.outs = outs;
	run.nouts = nouts;
	if (nouts == 0 || nouts > PIPELINE_MAX_OUTS) {
		snprintf(err, errlen, "between 1 and %d outputs",
		    PIPELINE_MAX_OUTS);
		return PIPELINE_EBAD;
	}
	/* WAV and .fap need no frames, stills only the middle one. */
	for (i = 0; i < nouts; i++) {
		moving |= outs[i].kind == PIPELINE_GIF ||
		    outs[i].kind == PIPELINE_3GP ||
		    outs[i].kind == PIPELINE_MP4;
		still |= outs[i].kind == PIPELINE_PNG ||
		    outs[i].kind == PIPELINE_WBMP;
	}
	frame = !o->whole_photo && o->w > 0 && o->h > 0;
	if ((moving || still) && pipeline_view_init(&v, c, o->mode, o->w,
	    o->h, frame, err, errlen) == -1)
		return -1;
	/* 3GP frames of their own where ours are not QCIF. */
	for (i = 0; i < nouts; i++)
		if (outs[i].kind == PIPELINE_3GP &&
		    (v.fr.t.color.w != PIPELINE_MMS_W ||
		    v.fr.t.color.h != PIPELINE_MMS_H))
			need_mms = 1;
	if (need_mms && pipeline_view_init(&vm, c, o->mode, PIPELINE_MMS_W,
	    PIPELINE_MMS_H, frame, err, errlen) == -1) {
		pipeline_view_free(&v);
		return -1;
	}
	mms = need_mms ? &vm.fr.t.color : &v.fr.t.color;
	if (face_model_mesh_init(&c->model, &cur) == -1) {
		snprintf(err, errlen, "out of memory");
		goto done;
	}
	t1 = clock_mono_sec();
	if (pipeline_open(&run, v.fr.t.color.w, v.fr.t.color.h, out_fps, pcm,
	    nsamples, rate, err, errlen) == -1)
		goto done;
	t_open = clock_mono_sec() - t1;
	/* As many frames as the stream lasts at the output's rate. */
	n = (size_t)llround((double)fs->nframes / fs->fps * out_fps);
	if (n == 0)
		n = 1;
	t0 = clock_mono_sec();
	for (i = 0; i < n; i++) {
		if (!moving && (!still || i != n / 2))
			continue;
		idx = (size_t)floor((double)i * fs->fps / out_fps + 1e-9);
		if (idx >= fs->nframes)
			idx = fs->nframes - 1;
		/*
		 * A viseme (FAP 1) and the low-level lip and jaw FAPs both
		 * shape the mouth: where a frame has both, the low-level
		 * ones draw it, or the mouth would open twice.
		 */
		f = fs->frames[idx];
		if (f.set[1] && (f.set[3] || f.set[4] || f.set[5]))
			f.set[1] = 0;
		if (face_model_deform(&c->model, &f, &cur) == -1) {
			snprintf(err, errlen, "frame %zu: deform failed", idx);
			goto done;
		}
		if (pipeline_view_frame(&v, &cur, err, errlen) == -1 ||
		    (need_mms && pipeline_view_frame(&vm, &cur, err,
		    errlen) == -1))
			goto done;
		t1 = clock_mono_sec();
		if (pipeline_frame(&run, &v.fr.t.color, mms, i == n / 2, err,
		    errlen) == -1)
			goto done;
		t_enc += clock_mono_sec() - t1;
		if (o->progress != NULL)
			o->progress(o->progress_arg, i + 1, n);
	}
	t1 = clock_mono_sec();
	if (pipeline_close(&run, fs, pcm, nsamples, rate, err, errlen) == -1)
		goto done;
	t_enc += clock_mono_sec() - t1;
	if (st != NULL) {
		st->t_frames = clock_mono_sec() - t0 - t_enc;
		st->t_encode = t_enc + t_open;
		st->nframes = n;
		st->duration = (double)fs->nframes / fs->fps;
	}
	rv = 0;
done:
	if (rv != 0)
		pipeline_abort(&run);
	mesh_free(&cur);
	pipeline_view_free(&vm);
	pipeline_view_free(&v);
	return rv;
}

int
pipeline_say(const struct character *c, const char *text,
    const struct pipeline_opts *o, const struct pipeline_out *outs,
    size_t nouts, struct pipeline_stats *st, char *err, size_t errlen)
{
	struct anim_emoticon	 emo[ANIM_EMOTICONS_MAX];
	struct speech_result	 sr;
	struct anim_opts	 ao;
	struct fap_stream	 fs;
	char			*spoken;
	size_t			 nemo = 0, len = strlen(text);
	double			 t0;
	int			 rv;

	if (st != NULL)
		memset(st, 0, sizeof(*st));
	if (speech_check_text(text, err, errlen) < 0)
		return PIPELINE_EBAD;
	if (o->fps < ANIM_FPS_MIN || o->fps > ANIM_FPS_MAX) {
		snprintf(err, errlen, "frame rate %d outside %d to %d", o->fps,
		    ANIM_FPS_MIN, ANIM_FPS_MAX);
		return PIPELINE_EBAD;
	}
	if ((spoken = malloc(len + 1)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	/* Emoticons become expressions, not words. */
	if (anim_strip_emoticons(text, spoken, len + 1, emo, ANIM_EMOTICONS_MAX,
	    &nemo, err, errlen) == -1) {
		free(spoken);
		return -1;
	}
	if (strspn(spoken, " \t\r\n") == strlen(spoken)) {
		/* Only emoticons: a pause to show the face on. */
		snprintf(spoken, len + 1, "%s", ".");
	}
	t0 = clock_mono_sec();
	memset(&sr, 0, sizeof(sr));
	if (speech_synth(spoken, &o->speech, &sr, err, errlen) == -1) {
		free(spoken);
		/* The text was checked: what is left is voice, rate, pitch. */
		return PIPELINE_EBAD;
	}
	free(spoken);
	if (st != NULL)
		st->t_speech = clock_mono_sec() - t0;
	t0 = clock_mono_sec();
	anim_opts_init(&ao);
	ao.fps = o->fps;
	ao.seed = o->seed;
	memset(&fs, 0, sizeof(fs));
	if (anim_build(&sr, emo, nemo, &ao, &fs, err, errlen) == -1) {
		speech_result_free(&sr);
		return -1;
	}
	if (st != NULL)
		st->t_anim = clock_mono_sec() - t0;
	rv = pipeline_run(c, &fs, o->fps, sr.pcm, sr.nsamples,
	    SPEECH_SAMPLE_RATE, o, outs, nouts, st, err, errlen);
	if (st != NULL)
		st->duration = speech_duration(&sr);
	fap_stream_free(&fs);
	speech_result_free(&sr);
	return rv;
}

int
pipeline_play(const struct character *c, const struct fap_stream *fs,
    const struct pipeline_opts *o, const struct pipeline_out *outs,
    size_t nouts, struct pipeline_stats *st, char *err, size_t errlen)
{
	int	fps;

	if (st != NULL)
		memset(st, 0, sizeof(*st));
	if (fs->nframes == 0 || fs->fps <= 0) {
		snprintf(err, errlen, "empty FAP stream");
		return PIPELINE_EBAD;
	}
	/* The stream's own rate where it is whole and the output allows. */
	fps = (int)llround(fs->fps);
	if (fabs(fs->fps - fps) > 1e-6 || fps > PIPELINE_VIDEO_FPS_MAX)
		fps = fs->fps > PIPELINE_VIDEO_FPS_MAX ?
		    PIPELINE_VIDEO_FPS_MAX : (fps < 1 ? 1 : fps);
	return pipeline_run(c, fs, fps, NULL, 0, 0, o, outs, nouts, st, err,
	    errlen);
}
