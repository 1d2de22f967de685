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
 * livemail say, play and render: the media pipeline from the command
 * line. Outputs are chosen by the extension of each --out.
 */

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "file.h"
#include "character.h"
#include "cli.h"
#include "face_render.h"
#include "face_tex.h"
#include "fap.h"
#include "fba.h"
#include "photo.h"
#include "pipeline.h"
#include "png.h"
#include "speech.h"
#include "wbmp.h"

#define CMD_FAP_MAX	(64 * 1024 * 1024)

/* "WxH" with both 16..4096; -1 if not. */
static int
cmd_size(const char *s, int *w, int *h)
{
	char	*end;
	long	 a, b;

	a = strtol(s, &end, 10);
	if (end == s || (*end != 'x' && *end != 'X'))
		return -1;
	s = end + 1;
	b = strtol(s, &end, 10);
	if (end == s || *end != '\0' || a < 16 || b < 16 || a > 4096 ||
	    b > 4096)
		return -1;
	*w = (int)a;
	*h = (int)b;
	return 0;
}

/* --size: WxH, or "photo" (0x0, the photo's own) where photo is set. */
static int
cmd_size_arg(const char *arg, int photo, int *w, int *h)
{
	if (photo && strcmp(arg, "photo") == 0) {
		*w = *h = 0;
		return 0;
	}
	if (cmd_size(arg, w, h) == 0)
		return 0;
	fprintf(stderr, "livemail: --size %s: want WxH (16 to 4096)%s\n", arg,
	    photo ? " or photo" : "");
	return -1;
}

/* --mode: photo or 3d, and face too where face is set (a still). */
static int
cmd_mode_arg(const char *arg, int face, enum face_render_mode *mode)
{
	int	k = face_render_mode_parse(arg);

	if (k == -1 || (!face && k == FACE_RENDER_FACE)) {
		fprintf(stderr, "livemail: --mode %s: want %s\n", arg, face ?
		    "photo, face or 3d" : "photo or 3d");
		return -1;
	}
	*mode = (enum face_render_mode)k;
	return 0;
}

/* An output we could not write is the caller's input: check first. */
static int
cmd_writable(const char *path)
{
	char	copy[PATH_MAX];

	if (access(path, F_OK) == 0)
		return access(path, W_OK);
	snprintf(copy, sizeof(copy), "%s", path);
	return access(dirname(copy), W_OK);
}

static int
cmd_read(const char *path, size_t max, char **buf, size_t *len)
{
	char	err[1024];

	if (file_read(path, max, buf, len, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		return -1;
	}
	return 0;
}

static int
cmd_load_fap(const char *path, struct fap_stream *fs)
{
	char	*buf, err[512];
	size_t	 len;
	int	 rv;

	if (cmd_read(path, CMD_FAP_MAX, &buf, &len) == -1)
		return -1;
	rv = fba_parse_any(buf, len, fs, err, sizeof(err));
	free(buf);
	if (rv == -1) {
		fprintf(stderr, "livemail: %s: %s\n", path, err);
		return -1;
	}
	return 0;
}

static void
cmd_quiet(struct cli *cli)
{
	cli_av_log(cli->verbose ? AV_LOG_WARNING : AV_LOG_QUIET);
}

/* What say and play were asked for (their flags). */
struct cmd_say_args {
	struct pipeline_out	 outs[PIPELINE_MAX_OUTS];
	struct pipeline_opts	 po;
	const char		*model, *text, *fap, *voice;
	size_t			 nouts;
};

/* One --out: its kind from the file name. */
static int
cmd_say_out(struct cmd_say_args *a, const char *path)
{
	int	k;

	if (a->nouts == PIPELINE_MAX_OUTS) {
		fprintf(stderr, "livemail: at most %d --out\n",
		    PIPELINE_MAX_OUTS);
		return -1;
	}
	if ((k = pipeline_kind_of(path)) == -1) {
		fprintf(stderr, "livemail: --out %s: unknown kind (gif 3gp mp4 "
		    "wav fap png wbmp)\n", path);
		return -1;
	}
	a->outs[a->nouts].kind = (enum pipeline_kind)k;
	a->outs[a->nouts++].path = path;
	return 0;
}

/* One flag of say or play; -1 (said why) or CLI_USAGE + 1 for usage. */
static int
cmd_say_flag(struct cmd_say_args *a, int ch, const char *arg)
{
	char	*end;

	switch (ch) {
	case 'm':
		a->model = arg;
		return 0;
	case 't':
		a->text = arg;
		return 0;
	case 'F':
		a->fap = arg;
		return 0;
	case 'o':
		return cmd_say_out(a, arg);
	case 'V':
		a->voice = arg;
		return 0;
	case 's':
		return cmd_size_arg(arg, 1, &a->po.w, &a->po.h);
	case 'r':
		a->po.fps = (int)strtol(arg, &end, 10);
		if (*arg == '\0' || *end != '\0' || a->po.fps < 10 ||
		    a->po.fps > 25) {
			fprintf(stderr, "livemail: --fps %s: want 10 to 25\n",
			    arg);
			return -1;
		}
		return 0;
	case 'M':
		return cmd_mode_arg(arg, 0, &a->po.mode);
	}
	return 1;
}

/* The flags of say (play = 0) or play; 0, -1 (said why) or 1 (usage). */
static int
cmd_say_args(struct cli *cli, struct cmd_say_args *a, int argc,
    char *argv[], int play)
{
	static const struct option opts[] = {
		{ "model", required_argument, NULL, 'm' },
		{ "text", required_argument, NULL, 't' },
		{ "fap", required_argument, NULL, 'F' },
		{ "out", required_argument, NULL, 'o' },
		{ "voice", required_argument, NULL, 'V' },
		{ "size", required_argument, NULL, 's' },
		{ "fps", required_argument, NULL, 'r' },
		{ "mode", required_argument, NULL, 'M' },
		{ NULL, 0, NULL, 0 }
	};
	size_t	i;
	int	ch, rv;

	memset(a, 0, sizeof(*a));
	pipeline_opts_init(&a->po);
	a->po.fps = cli->conf.render.fps;
	while ((ch = getopt_long(argc, argv, "", opts, NULL)) != -1)
		if ((rv = cmd_say_flag(a, ch, optarg)) != 0)
			return rv;
	if (optind != argc || a->model == NULL || a->nouts == 0 ||
	    (play ? (a->fap == NULL || a->text != NULL || a->voice != NULL) :
	    (a->text == NULL || a->fap != NULL)))
		return 1;
	for (i = 0; i < a->nouts; i++)
		if (cmd_writable(a->outs[i].path) == -1) {
			fprintf(stderr, "livemail: --out %s: %s\n",
			    a->outs[i].path, strerror(errno));
			return -1;
		}
	return 0;
}

/* The text checked and the voice loaded, before the model is read. */
static int
cmd_say_voice(struct cli *cli, const struct cmd_say_args *a)
{
	const char	*voice = a->voice ? a->voice :
			    cli->conf.render.default_voice;
	char		 err[1024];

	if (speech_check_text(a->text, err, sizeof(err)) < 0) {
		fprintf(stderr, "livemail: --text: %s\n", err);
		return -1;
	}
	return cli_voice(voice);
}

/* Frames done on a terminal (or with -v), once the work passes 1 s. */
struct cmd_progress {
	const struct cmd_say_args	*a;
	struct timespec			 t0, last;
	int				 w, h;	/* of the frames */
	int				 tty, verbose, shown, quarter;
};

static void	cmd_say_estimate(const struct cmd_progress *, size_t);

static double
cmd_since(const struct timespec *a, const struct timespec *b)
{
	return (double)(b->tv_sec - a->tv_sec) +
	    (double)(b->tv_nsec - a->tv_nsec) / 1e9;
}

static void
cmd_progress(void *arg, size_t done, size_t total)
{
	struct cmd_progress	*p = arg;
	struct timespec		 now;
	int			 q;

	clock_gettime(CLOCK_MONOTONIC, &now);
	if (done == 1)
		cmd_say_estimate(p, total);
	if (p->tty) {
		if (done < total && (cmd_since(&p->t0, &now) < 1.0 ||
		    (p->shown && cmd_since(&p->last, &now) < 0.2)))
			return;
		if (done == total && !p->shown)
			return;
		fprintf(stderr, "\rlivemail: frame %zu/%zu (%d%%)%s", done,
		    total, (int)(100 * done / total), done == total ? "\n" :
		    "");
		p->shown = 1;
		p->last = now;
	} else if (p->verbose && (q = (int)(4 * done / total)) > p->quarter) {
		fprintf(stderr, "livemail: frame %zu/%zu (%d%%)\n", done,
		    total, (int)(100 * done / total));
		p->quarter = q;
	}
}

/* A GIF over 1 MB is too large for an MMS or most e-mail. */
#define CMD_GIF_LARGE	(1024 * 1024)

static void
cmd_say_large(const struct cmd_say_args *a)
{
	struct stat	st;
	size_t		i;

	for (i = 0; i < a->nouts; i++)
		if (a->outs[i].kind == PIPELINE_GIF &&
		    stat(a->outs[i].path, &st) == 0 &&
		    st.st_size > CMD_GIF_LARGE)
			fprintf(stderr, "livemail: warning: %s is %.1f MB, "
			    "large for a GIF (over 1 MB will not go by MMS or "
			    "most e-mail): try a smaller --size or a shorter "
			    "text\n", a->outs[i].path,
			    (double)st.st_size / (1024 * 1024));
}

/* Before the work: a GIF of about (0.06 bytes a pixel) over 1 MB. */
static void
cmd_say_estimate(const struct cmd_progress *p, size_t frames)
{
	const struct cmd_say_args	*a = p->a;
	double				 w = p->w, h = p->h;
	size_t				 i;

	for (i = 0; i < a->nouts; i++)
		if (a->outs[i].kind == PIPELINE_GIF &&
		    w * h * (double)frames * 0.06 > CMD_GIF_LARGE)
			fprintf(stderr, "livemail: warning: %s will be about "
			    "%.0f MB (%zu frames of %.0fx%.0f)\n",
			    a->outs[i].path, w * h * (double)frames * 0.06 /
			    (1024 * 1024), frames, w, h);
}

static void
cmd_say_usage(int play)
{
	if (play)
		fprintf(stderr, "usage: livemail play --model DIR --fap FILE "
		    "--out FILE [--out FILE ...] [--size WxH|photo] "
		    "[--mode photo|3d]\n");
	else
		fprintf(stderr, "usage: livemail say --model DIR --text TEXT "
		    "--out FILE [--out FILE ...] [--voice V] "
		    "[--size WxH|photo] [--fps N] [--mode photo|3d]\n");
}

/* say and play share everything but the source of the animation. */
static int
cmd_say_play(struct cli *cli, int argc, char *argv[], int play)
{
	struct cmd_say_args	 a;
	struct pipeline_stats	 st;
	struct character	 c;
	struct fap_stream	 fs;
	struct cmd_progress	 prog;
	char			 err[1024];
	int			 rv;

	if ((rv = cmd_say_args(cli, &a, argc, argv, play)) != 0) {
		if (rv > 0)
			cmd_say_usage(play);
		return CLI_USAGE;
	}
	cmd_quiet(cli);
	if (!play) {
		if (cmd_say_voice(cli, &a) == -1)
			return CLI_USAGE;
	} else if (cmd_load_fap(a.fap, &fs) == -1)
		return CLI_USAGE;
	if (character_load(a.model, &c, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: --model %s: %s\n", a.model, err);
		if (play)
			fap_stream_free(&fs);
		return CLI_USAGE;
	}
	memset(&prog, 0, sizeof(prog));
	prog.a = &a;
	prog.w = a.po.w ? a.po.w : c.photo.w;
	prog.h = a.po.h ? a.po.h : c.photo.h;
	prog.tty = isatty(STDERR_FILENO);
	prog.verbose = cli->verbose;
	clock_gettime(CLOCK_MONOTONIC, &prog.t0);
	a.po.progress = cmd_progress;
	a.po.progress_arg = &prog;
	if (play) {
		rv = pipeline_play(&c, &fs, &a.po, a.outs, a.nouts, &st, err,
		    sizeof(err));
		fap_stream_free(&fs);
	} else
		rv = pipeline_say(&c, a.text, &a.po, a.outs, a.nouts, &st, err,
		    sizeof(err));
	character_free(&c);
	if (rv != 0) {
		fprintf(stderr, "livemail: %s\n", err);
		return rv == PIPELINE_EBAD ? CLI_USAGE : CLI_FAIL;
	}
	cmd_say_large(&a);
	if (cli->verbose)
		fprintf(stderr, "livemail: %zu frames, %.3f s; speech %.1f ms, "
		    "animation %.1f ms, frames %.1f ms, encoding %.1f ms\n",
		    st.nframes, st.duration, st.t_speech * 1e3,
		    st.t_anim * 1e3, st.t_frames * 1e3, st.t_encode * 1e3);
	return CLI_OK;
}

int
cmd_say(struct cli *cli, int argc, char *argv[])
{
	return cmd_say_play(cli, argc, argv, 0);
}

int
cmd_play(struct cli *cli, int argc, char *argv[])
{
	return cmd_say_play(cli, argc, argv, 1);
}

/* What render was asked for (its flags). */
struct cmd_render_args {
	struct face_render_opts	 fo;
	const char		*model, *out, *fap, *texture;
	long			 frame;
	int			 kind;
};

/* One flag of render; -1 (said why), 1 for usage. */
static int
cmd_render_flag(struct cmd_render_args *a, int ch, const char *arg)
{
	char	*end;

	switch (ch) {
	case 'm':
		a->model = arg;
		return 0;
	case 'o':
		a->out = arg;
		return 0;
	case 's':
		return cmd_size_arg(arg, 0, &a->fo.w, &a->fo.h);
	case 'M':
		return cmd_mode_arg(arg, 1, &a->fo.mode);
	case 'F':
		a->fap = arg;
		return 0;
	case 'T':
		a->texture = arg;
		return 0;
	case 'n':
		a->frame = strtol(arg, &end, 10);
		if (*arg == '\0' || *end != '\0' || a->frame < 0) {
			fprintf(stderr, "livemail: --frame %s: want a frame "
			    "number from 0\n", arg);
			return -1;
		}
		return 0;
	}
	return 1;
}

static int
cmd_render_args(struct cmd_render_args *a, int argc, char *argv[])
{
	static const struct option opts[] = {
		{ "model", required_argument, NULL, 'm' },
		{ "out", required_argument, NULL, 'o' },
		{ "size", required_argument, NULL, 's' },
		{ "mode", required_argument, NULL, 'M' },
		{ "fap", required_argument, NULL, 'F' },
		{ "frame", required_argument, NULL, 'n' },
		{ "texture", required_argument, NULL, 'T' },
		{ NULL, 0, NULL, 0 }
	};
	int	ch, rv;

	memset(a, 0, sizeof(*a));
	face_render_opts_defaults(&a->fo);
	a->fo.mode = FACE_RENDER_PHOTO;
	a->fo.w = a->fo.h = 0;
	a->frame = -1;
	while ((ch = getopt_long(argc, argv, "", opts, NULL)) != -1)
		if ((rv = cmd_render_flag(a, ch, optarg)) != 0)
			return rv;
	if (optind != argc || a->model == NULL || a->out == NULL ||
	    (a->fap == NULL) != (a->frame < 0))
		return 1;
	if (a->texture != NULL && a->fo.mode != FACE_RENDER_3D) {
		fprintf(stderr, "livemail: --texture goes with --mode 3d\n");
		return -1;
	}
	a->kind = pipeline_kind_of(a->out);
	if (a->kind != PIPELINE_PNG && a->kind != PIPELINE_WBMP) {
		fprintf(stderr, "livemail: --out %s: a still is .png or "
		    ".wbmp\n", a->out);
		return -1;
	}
	if (cmd_writable(a->out) == -1) {
		fprintf(stderr, "livemail: --out %s: %s\n", a->out,
		    strerror(errno));
		return -1;
	}
	return 0;
}

/*
 * The model deformed by f, rendered, and encoded as the still kind asks
 * into *buf. Only face mode has transparency to keep; the rest is RGB.
 */
static int
cmd_render_still(const struct cmd_render_args *a, struct character *c,
    const struct fap_frame *f, const struct image *tex,
    const struct face_tex_box *box, uint8_t **buf, size_t *len, char *err,
    size_t errlen)
{
	struct face_render	 fr;
	struct mesh		 cur;
	struct image		 rgb;
	const struct image	*im;
	int			 rv = -1;

	memset(&cur, 0, sizeof(cur));
	memset(&rgb, 0, sizeof(rgb));
	if (face_render_init(&fr, &a->fo, &c->model.mesh, tex != NULL ?
	    tex : &c->photo, err, errlen) == -1)
		return -1;
	if (face_model_mesh_init(&c->model, &cur) == -1 ||
	    face_model_deform(&c->model, f, &cur) == -1) {
		snprintf(err, errlen, "cannot deform the model");
		goto out;
	}
	/* face.jpg covers the head's box of the photo: its uv are the box's. */
	if (tex != NULL && face_tex_remap(&c->model, box, c->photo.w,
	    c->photo.h, &cur) == -1) {
		snprintf(err, errlen, "out of memory");
		goto out;
	}
	if (face_render_frame(&fr, &cur, err, errlen) == -1)
		goto out;
	im = &fr.t.color;
	if (a->fo.mode != FACE_RENDER_FACE) {
		if (image_alloc(&rgb, im->w, im->h, 3) == -1)
			goto out;
		for (int y = 0; y < im->h; y++)
			for (int x = 0; x < im->w; x++)
				memcpy(rgb.px + (size_t)y * rgb.stride + x * 3,
				    im->px + (size_t)y * im->stride + x * 4, 3);
		im = &rgb;
	}
	if (a->kind == PIPELINE_PNG)
		rv = png_encode(im, buf, len, err, errlen);
	else
		rv = wbmp_encode(im, 0, buf, len, err, errlen);
out:
	face_render_free(&fr);
	image_free(&rgb);
	mesh_free(&cur);
	return rv;
}

static int
cmd_render_write(const char *out, const uint8_t *buf, size_t len, char *err,
    size_t errlen)
{
	FILE	*fp = fopen(out, "wb");

	if (fp == NULL || fwrite(buf, 1, len, fp) != len || fclose(fp) != 0) {
		snprintf(err, errlen, "%s: %s", out, strerror(errno));
		return -1;
	}
	return 0;
}

/*
 * --texture: the character's face.jpg (or any image of its head's box,
 * face_tex.h), as face.glb carries it, for the 3d render.
 */
static int
cmd_render_texture(const char *path, const struct character *c,
    struct image *tex, struct face_tex_box *box, char *err, size_t errlen)
{
	char	*buf;
	size_t	 len;
	int	 r;

	if (face_tex_box(&c->model, c->photo.w, c->photo.h, box) == -1) {
		snprintf(err, errlen, "the model has no textured vertex");
		return -1;
	}
	if (file_read(path, CHARACTER_MAX_FILE, &buf, &len, err, errlen) == -1)
		return -1;
	r = photo_decode(buf, len, tex, NULL, err, errlen);
	free(buf);
	if (r != PHOTO_OK)
		return -1;
	if (tex->w != box->w || tex->h != box->h) {
		snprintf(err, errlen, "%dx%d, not the head's box %dx%d of this "
		    "character's photo", tex->w, tex->h, box->w, box->h);
		image_free(tex);
		return -1;
	}
	return 0;
}

int
cmd_render(struct cli *cli, int argc, char *argv[])
{
	struct cmd_render_args	 a;
	struct character	 c;
	struct fap_stream	 fs;
	struct fap_frame	 neutral;
	const struct fap_frame	*f = &neutral;
	struct image		 tex;
	struct face_tex_box	 box;
	char			 err[1024];
	uint8_t			*buf = NULL;
	size_t			 len = 0;
	int			 rv, have_fs = 0;

	if ((rv = cmd_render_args(&a, argc, argv)) != 0) {
		if (rv > 0)
			fprintf(stderr, "usage: livemail render --model DIR "
			    "--out FILE.png [--size WxH] [--mode photo|face|3d] "
			    "[--fap FILE --frame N] [--texture FILE]\n");
		return CLI_USAGE;
	}
	cmd_quiet(cli);
	fap_frame_clear(&neutral);
	if (a.fap != NULL) {
		if (cmd_load_fap(a.fap, &fs) == -1)
			return CLI_USAGE;
		have_fs = 1;
		if ((size_t)a.frame >= fs.nframes) {
			fprintf(stderr, "livemail: --frame %ld: %s has frames "
			    "0 to %zu\n", a.frame, a.fap, fs.nframes - 1);
			fap_stream_free(&fs);
			return CLI_USAGE;
		}
		f = &fs.frames[a.frame];
	}
	if (character_load(a.model, &c, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: --model %s: %s\n", a.model, err);
		if (have_fs)
			fap_stream_free(&fs);
		return CLI_USAGE;
	}
	rv = CLI_OK;
	memset(&tex, 0, sizeof(tex));
	if (a.texture != NULL && cmd_render_texture(a.texture, &c, &tex, &box,
	    err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: --texture %s: %s\n", a.texture, err);
		rv = CLI_USAGE;
	} else if (a.texture == NULL && a.fo.mode == FACE_RENDER_3D &&
	    face_tex_make(&c.model, &c.photo, &tex, &box, err,
	    sizeof(err)) == -1) {
		/* In 3D the head's own texture (face.jpg's, not JPEG'd). */
		fprintf(stderr, "livemail: %s\n", err);
		rv = CLI_FAIL;
	} else if (cmd_render_still(&a, &c, f, tex.px != NULL ? &tex : NULL,
	    &box,
	    &buf, &len, err, sizeof(err)) == -1 ||
	    cmd_render_write(a.out, buf, len, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		rv = CLI_FAIL;
	}
	image_free(&tex);
	free(buf);
	character_free(&c);
	if (have_fs)
		fap_stream_free(&fs);
	return rv;
}
