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
 * Measures for tests/integ/adapt.sh (issue 3, acceptance) on what
 * `livemail adapt` wrote and `livemail render` drew from a real photo.
 * Each check prints "pass<TAB>what" or "fail<TAB>what" ("todo-pass",
 * "todo-fail" for a known defect), each figure the golden file bounds
 * "value<TAB>name<TAB>number"; exit 0 when all passed, 1 when one
 * failed, 2 when the inputs could not be read.
 *
 *   adapt_measure points DIR MASK
 *   adapt_measure face DIR MASK PHOTO FACE.png
 *   adapt_measure jaw DIR MASK FAP NEUTRAL.png JAW.png [DUMP-DIR]
 *   adapt_measure all DIR MASK PHOTO FACE.png FAP NEUTRAL.png JAW.png
 *	(points, face and jaw in one run)
 *   adapt_measure counts DIR
 *   adapt_measure compare HAND.mask OTHER.mask
 */

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libavcodec/avcodec.h>
#include <libavutil/log.h>

#include "character.h"
#include "face_model.h"
#include "face_render.h"
#include "fap.h"
#include "mask.h"
#include "photo.h"
#include "png.h"
#include "raster.h"

/* Issue 3, acceptance: coverage of the mask's hull and PSNR there. */
#define MEASURE_COVER_MIN	0.99
#define MEASURE_PSNR_MIN	30.0
#define MEASURE_POINT_MAX	1.0	/* pixels, feature vertex to mask */
#define MEASURE_NEUTRAL_PSNR	40.0	/* photo mode, no FAP, whole frame */
/*
 * A chin band pixel "looks like the neutral chin" when the two agree:
 * the correlation of the band's luminance in the two frames stays below
 * this where the jaw has moved the chin away, for the renderer; a
 * projected-texture renderer or a half ghost comes out near 1.
 */
#define MEASURE_GHOST_CORR	0.35
#define MEASURE_GHOST_SIM	0.6	/* a simulated ghost must reach this */
#define MEASURE_EDGE_MIN	10.0	/* the neutral band has an edge */
#define MEASURE_DARK		80	/* luminance of a mouth opening */
#define MEASURE_TEETH_MIN	200	/* teeth: every channel this bright */
#define MEASURE_TEETH_TINT	40	/* and red - blue at most this */

static int	failed;

static void __attribute__((format(printf, 2, 3)))
check(int ok, const char *fmt, ...)
{
	va_list	ap;

	printf("%s\t", ok ? "pass" : "fail");
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	if (!ok)
		failed = 1;
}

static void
value(const char *name, double v)
{
	printf("value\t%s\t%.4f\n", name, v);
}

static void __attribute__((format(printf, 1, 2), noreturn))
die(const char *fmt, ...)
{
	va_list	ap;

	fputs("adapt_measure: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	exit(2);
}

/* The whole file, with AV_INPUT_BUFFER_PADDING_SIZE zeroes after it. */
static uint8_t *
measure_read(const char *path, size_t *len)
{
	FILE	*fp;
	uint8_t	*buf;
	long	 n;

	if ((fp = fopen(path, "rb")) == NULL)
		die("%s: %s", path, strerror(errno));
	if (fseek(fp, 0, SEEK_END) == -1 || (n = ftell(fp)) < 0 ||
	    fseek(fp, 0, SEEK_SET) == -1)
		die("%s: cannot size", path);
	if ((buf = calloc(1, (size_t)n + AV_INPUT_BUFFER_PADDING_SIZE)) ==
	    NULL || fread(buf, 1, (size_t)n, fp) != (size_t)n)
		die("%s: cannot read", path);
	fclose(fp);
	*len = (size_t)n;
	return buf;
}

/*
 * A PNG that livemail render wrote, as RGBA (photo_decode() would put
 * transparency over white, and face mode's alpha is what is measured).
 */
static void
measure_png(const char *path, struct image *im)
{
	const AVCodec	*codec;
	AVCodecContext	*cx;
	AVPacket	*pkt;
	AVFrame		*fr;
	uint8_t		*buf;
	size_t		 len;
	int		 x, y;

	buf = measure_read(path, &len);
	if ((codec = avcodec_find_decoder(AV_CODEC_ID_PNG)) == NULL ||
	    (cx = avcodec_alloc_context3(codec)) == NULL ||
	    avcodec_open2(cx, codec, NULL) < 0 ||
	    (pkt = av_packet_alloc()) == NULL ||
	    (fr = av_frame_alloc()) == NULL)
		die("no PNG decoder");
	pkt->data = buf;
	pkt->size = (int)len;
	if (avcodec_send_packet(cx, pkt) < 0 ||
	    avcodec_receive_frame(cx, fr) < 0)
		die("%s: not a PNG", path);
	if (fr->format != AV_PIX_FMT_RGBA && fr->format != AV_PIX_FMT_RGB24)
		die("%s: not 8-bit RGB or RGBA", path);
	if (image_alloc(im, fr->width, fr->height, 4) == -1)
		die("out of memory");
	for (y = 0; y < im->h; y++)
		for (x = 0; x < im->w; x++) {
			const uint8_t	*s = fr->data[0] + (size_t)y *
			    (size_t)fr->linesize[0];
			uint8_t		*d = im->px + (size_t)y * im->stride +
			    (size_t)x * 4;

			if (fr->format == AV_PIX_FMT_RGBA)
				memcpy(d, s + (size_t)x * 4, 4);
			else {
				memcpy(d, s + (size_t)x * 3, 3);
				d[3] = 255;
			}
		}
	av_frame_free(&fr);
	av_packet_free(&pkt);
	avcodec_free_context(&cx);
	free(buf);
}

static void
measure_photo(const char *path, struct image *im)
{
	uint8_t	*buf;
	size_t	 len;
	char	 err[256];

	buf = measure_read(path, &len);
	if (photo_decode(buf, len, im, NULL, err, sizeof(err)) != PHOTO_OK)
		die("%s: %s", path, err);
	free(buf);
}

static void
measure_mask(const char *path, struct mask *m)
{
	uint8_t	*buf;
	size_t	 len;
	char	 err[256];

	buf = measure_read(path, &len);
	if (mask_parse((const char *)buf, len, m, err, sizeof(err)) == -1)
		die("%s: %s", path, err);
	free(buf);
}

static void
measure_fap(const char *path, struct fap_stream *fs)
{
	uint8_t	*buf;
	size_t	 len;
	char	 err[256];

	buf = measure_read(path, &len);
	if (fap_file_parse(buf, len, fs, err, sizeof(err)) == -1)
		die("%s: %s", path, err);
	free(buf);
}

static const uint8_t *
at(const struct image *im, int x, int y)
{
	return im->px + (size_t)y * im->stride + (size_t)x *
	    (size_t)im->channels;
}

/* In an id render (measure_skin()): skin, or the mouth's inside. */
static int
is_skin(const struct image *id, int x, int y)
{
	return at(id, x, y)[3] != 0 && at(id, x, y)[0] == 255;
}

static int
is_inside(const struct image *id, int x, int y)
{
	return at(id, x, y)[3] != 0 && at(id, x, y)[0] == 0;
}

/* Rec. 601 luma of an RGB(A) pixel. */
static double
lum(const uint8_t *p)
{
	return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/* Where vertex v of mesh lands in the photo, in pixels (y down). */
static void
measure_project(const struct raster_camera *cam, const struct mesh *mesh,
    int v, double out[2])
{
	double	p[3], q[3];
	int	i;

	for (i = 0; i < 3; i++)
		p[i] = mesh->pos[3 * v + i];
	raster_camera_project(cam, p, q);
	out[0] = q[0];
	out[1] = q[1];
}

static int
measure_fdp(const struct face_model *fm, int k)
{
	int	v;

	v = face_model_fdp_vertex(fm, mask_points[k].group,
	    mask_points[k].index);
	if (v < 0)
		die("the model has no vertex for %s", mask_points[k].fdp);
	return v;
}

static void
measure_character(const char *dir, struct character *c,
    struct raster_camera *cam)
{
	char	err[512];

	if (character_load(dir, c, err, sizeof(err)) == -1)
		die("%s", err);
	if (raster_camera_ortho(cam, 0, 0, c->photo.w, c->photo.h,
	    c->photo.w, c->photo.h, RASTER_FIT_LETTERBOX) == -1)
		die("%s: no camera", dir);
}

/* Feature vertices onto their mask points (issue 3: within 1 pixel). */
static void
cmd_points(const char *dir, const char *maskf)
{
	struct character	c;
	struct raster_camera	cam;
	struct mask		m, saved;
	char			path[4096];
	double			p[2], e, worst = 0, sum = 0, dm = 0;
	int			k, kw = 0;

	measure_character(dir, &c, &cam);
	measure_mask(maskf, &m);
	for (k = 0; k < MASK_NPOINTS; k++) {
		measure_project(&cam, &c.model.mesh, measure_fdp(&c.model, k),
		    p);
		e = hypot(p[0] - m.x[k], p[1] - m.y[k]);
		sum += e;
		if (e > worst) {
			worst = e;
			kw = k;
		}
	}
	check(worst <= MEASURE_POINT_MAX, "26 feature vertices project "
	    "within %.3f px of their mask points (worst %s, mean %.3f px)",
	    worst, mask_points[kw].fdp, sum / MASK_NPOINTS);
	value("point_worst", worst);
	snprintf(path, sizeof(path), "%s/mask.txt", dir);
	measure_mask(path, &saved);
	for (k = 0; k < MASK_NPOINTS; k++) {
		e = hypot(saved.x[k] - m.x[k], saved.y[k] - m.y[k]);
		dm = e > dm ? e : dm;
	}
	check(dm <= 0.01, "mask.txt keeps the mask (within %.4f px)", dm);
	character_free(&c);
}

/* The convex hull of the mask (Andrew's monotone chain), clockwise. */
static int
measure_hull(const struct mask *m, double hx[], double hy[])
{
	int	idx[MASK_NPOINTS], i, j, t, n = 0, lo;

	for (i = 0; i < MASK_NPOINTS; i++)
		idx[i] = i;
	for (i = 1; i < MASK_NPOINTS; i++)
		for (j = i; j > 0 && (m->x[idx[j]] < m->x[idx[j - 1]] ||
		    (m->x[idx[j]] == m->x[idx[j - 1]] &&
		    m->y[idx[j]] < m->y[idx[j - 1]])); j--) {
			t = idx[j];
			idx[j] = idx[j - 1];
			idx[j - 1] = t;
		}
#define CROSS(a, b, c) ((hx[b] - hx[a]) * (m->y[c] - hy[a]) - \
	(hy[b] - hy[a]) * (m->x[c] - hx[a]))
	for (i = 0; i < MASK_NPOINTS; i++) {
		while (n >= 2 && CROSS(n - 2, n - 1, idx[i]) <= 0)
			n--;
		hx[n] = m->x[idx[i]];
		hy[n++] = m->y[idx[i]];
	}
	lo = n + 1;
	for (i = MASK_NPOINTS - 2; i >= 0; i--) {
		while (n >= lo && CROSS(n - 2, n - 1, idx[i]) <= 0)
			n--;
		hx[n] = m->x[idx[i]];
		hy[n++] = m->y[idx[i]];
	}
#undef CROSS
	return n - 1;	/* the last repeats the first */
}

static int
measure_inside(const double hx[], const double hy[], int n, double x,
    double y)
{
	int	i, j;

	for (i = 0; i < n; i++) {
		j = (i + 1) % n;
		if ((hx[j] - hx[i]) * (y - hy[i]) - (hy[j] - hy[i]) *
		    (x - hx[i]) < 0)
			return 0;
	}
	return 1;
}

/*
 * The neutral face-mode render against the photo inside the mask's hull
 * (issue 3: at least 99 % covered, PSNR at least 30 dB there).
 */
static void
cmd_face(const char *dir, const char *maskf, const char *photof,
    const char *facef)
{
	struct image	photo, face;
	struct mask	m;
	double		hx[2 * MASK_NPOINTS + 1], hy[2 * MASK_NPOINTS + 1];
	double		se = 0, d, psnr;
	long		in = 0, cov = 0, outside = 0;
	int		n, x, y, i;

	(void)dir;
	measure_mask(maskf, &m);
	measure_photo(photof, &photo);
	measure_png(facef, &face);
	if (face.w != photo.w || face.h != photo.h)
		die("%s is %dx%d, the photo %dx%d", facef, face.w, face.h,
		    photo.w, photo.h);
	n = measure_hull(&m, hx, hy);
	for (y = 0; y < face.h; y++)
		for (x = 0; x < face.w; x++) {
			const uint8_t	*f = at(&face, x, y);
			const uint8_t	*p = at(&photo, x, y);

			if (!measure_inside(hx, hy, n, x + 0.5, y + 0.5)) {
				outside += f[3] != 0;
				continue;
			}
			in++;
			cov += f[3] != 0;
			/* Uncovered pixels count with what they hold. */
			for (i = 0; i < 3; i++) {
				d = (double)f[i] - p[i];
				se += d * d;
			}
		}
	if (in == 0)
		die("%s: the hull holds no pixel", maskf);
	psnr = se > 0 ? 10 * log10(255.0 * 255.0 * 3 * (double)in / se) :
	    99;
	check((double)cov >= MEASURE_COVER_MIN * (double)in, "face mode "
	    "covers %.2f %% of the %ld pixels in the mask's hull", 100.0 *
	    (double)cov / (double)in, in);
	check(psnr >= MEASURE_PSNR_MIN, "face mode matches the photo in "
	    "the hull: PSNR %.2f dB", psnr);
	value("cover", 100.0 * (double)cov / (double)in);
	value("psnr", psnr);
	check(outside > 0, "face mode draws the head beyond the hull too "
	    "(%ld px)", outside);
	image_free(&photo);
	image_free(&face);
}

/* PSNR of a against b over the whole frame (RGB). */
static double
measure_psnr(const struct image *a, const struct image *b)
{
	double	se = 0, d;
	int	x, y, i;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++)
			for (i = 0; i < 3; i++) {
				d = (double)at(a, x, y)[i] - at(b, x, y)[i];
				se += d * d;
			}
	return se > 0 ? 10 * log10(255.0 * 255.0 * 3 * a->w * a->h / se) :
	    99;
}

/* The frame of the .fap to show: its first. */
static void
measure_deform(const struct character *c, const char *fapf,
    struct mesh *cur)
{
	struct fap_stream	fs;

	measure_fap(fapf, &fs);
	if (face_model_mesh_init(&c->model, cur) == -1 ||
	    face_model_deform(&c->model, &fs.frames[0], cur) == -1)
		die("%s: cannot deform", fapf);
	fap_stream_free(&fs);
}

/*
 * Which material each pixel of cur shows in face mode: the mesh drawn
 * with skin and eyes plain white and the mouth's inside (cavity, teeth,
 * tongue) plain black, alpha 0 where nothing is drawn.
 */
static void
measure_skin(struct face_render *fr, const struct mesh *cur,
    struct image *out)
{
	struct mesh	id;
	char		err[256];
	size_t		i;

	if (mesh_copy(&id, cur) == -1)
		die("out of memory");
	for (i = 0; i < id.nmaterials; i++) {
		int	skin = strcmp(id.materials[i].name, "skin") == 0 ||
		    strcmp(id.materials[i].name, "eye") == 0;
		float	v = skin;

		id.materials[i].textured = 0;
		id.materials[i].rgba[0] = id.materials[i].rgba[1] =
		    id.materials[i].rgba[2] = v;
		id.materials[i].rgba[3] = 1;
	}
	if (face_render_face(fr, &id, err, sizeof(err)) == -1 ||
	    image_copy(out, &fr->t.color) == -1)
		die("id render: %s", err);
	mesh_free(&id);
}

/* The face-mode frame of cur composited over the raw photo. */
static void
measure_over_photo(struct face_render *fr, const struct mesh *cur,
    const struct image *photo, struct image *out)
{
	char	err[256];
	int	x, y, i;

	if (face_render_face(fr, cur, err, sizeof(err)) == -1)
		die("render: %s", err);
	if (image_alloc(out, photo->w, photo->h, 4) == -1)
		die("out of memory");
	for (y = 0; y < photo->h; y++)
		for (x = 0; x < photo->w; x++) {
			const uint8_t	*f = at(&fr->t.color, x, y);
			const uint8_t	*p = at(photo, x, y);
			uint8_t		*d = (uint8_t *)at(out, x, y);

			for (i = 0; i < 3; i++)
				d[i] = (uint8_t)((f[i] * f[3] + p[i] *
				    (255 - f[3]) + 127) / 255);
			d[3] = 255;
		}
}

static void
measure_dump(const char *dir, const char *name, const struct image *im)
{
	char	 path[4096], err[256];
	uint8_t	*buf;
	size_t	 len;
	FILE	*fp;

	if (dir == NULL)
		return;
	snprintf(path, sizeof(path), "%s/%s", dir, name);
	if (png_encode(im, &buf, &len, err, sizeof(err)) == -1 ||
	    (fp = fopen(path, "wb")) == NULL)
		die("%s: cannot write", path);
	fwrite(buf, 1, len, fp);
	fclose(fp);
	free(buf);
}

/*
 * The chin band: pixels within d of the neutral chin line 2.14 - 2.1 -
 * 2.13 where the jaw has taken the chin at least 2 d away (so that the
 * real chin can no longer be in the band) and the frame shows the
 * moved skin, not the inside of the mouth. band[] gets 1 there.
 */
static long
measure_band(const struct character *c, const struct raster_camera *cam,
    const struct mask *m, const struct mesh *cur, const struct image *skin,
    double d, uint8_t *band, long *all)
{
	static const int	 line[3] = { MASK_FP_2_14, MASK_FP_2_1,
				    MASK_FP_2_13 };
	double			 px[3], py[3], mv[3], p0[2], p1[2];
	double			 ax, ay, t, qx, qy, e, best, mvb;
	long			 n = 0;
	int			 i, x, y, v, w = c->photo.w, h = c->photo.h;

	for (i = 0; i < 3; i++) {
		v = measure_fdp(&c->model, line[i]);
		measure_project(cam, &c->model.mesh, v, p0);
		measure_project(cam, cur, v, p1);
		px[i] = m->x[line[i]];
		py[i] = m->y[line[i]];
		mv[i] = hypot(p1[0] - p0[0], p1[1] - p0[1]);
	}
	*all = 0;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			best = 1e30;
			mvb = 0;
			for (i = 0; i < 2; i++) {
				ax = px[i + 1] - px[i];
				ay = py[i + 1] - py[i];
				t = ((x + 0.5 - px[i]) * ax + (y + 0.5 -
				    py[i]) * ay) / (ax * ax + ay * ay);
				t = t < 0 ? 0 : t > 1 ? 1 : t;
				qx = px[i] + t * ax;
				qy = py[i] + t * ay;
				e = hypot(x + 0.5 - qx, y + 0.5 - qy);
				if (e < best) {
					best = e;
					mvb = mv[i] + t * (mv[i + 1] - mv[i]);
				}
			}
			band[(size_t)y * w + x] = 0;
			if (best > d)
				continue;
			(*all)++;
			if (mvb >= 2 * d && is_skin(skin, x, y)) {
				band[(size_t)y * w + x] = 1;
				n++;
			}
		}
	return n;
}

/* Correlation of the luminance of a and b over band; *sa, *sb spreads. */
static double
measure_corr(const struct image *a, const struct image *b,
    const uint8_t *band, double *sa, double *sb)
{
	double	ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0, la, lb;
	long	n = 0;
	int	x, y;

	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++)
			if (band[(size_t)y * a->w + x]) {
				ma += lum(at(a, x, y));
				mb += lum(at(b, x, y));
				n++;
			}
	if (n == 0)
		return 0;
	ma /= (double)n;
	mb /= (double)n;
	for (y = 0; y < a->h; y++)
		for (x = 0; x < a->w; x++)
			if (band[(size_t)y * a->w + x]) {
				la = lum(at(a, x, y)) - ma;
				lb = lum(at(b, x, y)) - mb;
				sab += la * lb;
				saa += la * la;
				sbb += lb * lb;
			}
	*sa = sqrt(saa / (double)n);
	*sb = sqrt(sbb / (double)n);
	return saa > 0 && sbb > 0 ? sab / sqrt(saa * sbb) : 0;
}

/* a and b mixed half and half: a ghost of a at half strength. */
static void
measure_mix(const struct image *a, const struct image *b, struct image *out)
{
	size_t	i, n = (size_t)a->w * (size_t)a->h * 4;

	if (image_alloc(out, a->w, a->h, 4) == -1)
		die("out of memory");
	for (i = 0; i < n; i++)
		out->px[i] = (uint8_t)((a->px[i] + b->px[i] + 1) / 2);
}

/*
 * Pixels of the mouth's box (the outer lip points, widened by a quarter
 * of the mouth's width) that show a dark opening on skin: the original
 * mouth seen where the model's mouth is not.
 */
static long
measure_dark_on_skin(const struct image *im, const struct image *skin,
    const struct mask *m, int x0, int y0, int x1, int y1)
{
	long	n = 0;
	int	x, y;

	(void)m;
	for (y = y0; y < y1; y++)
		for (x = x0; x < x1; x++)
			if (is_skin(skin, x, y) &&
			    lum(at(im, x, y)) < MEASURE_DARK)
				n++;
	return n;
}

/*
 * Pixels of the box that look like the photo's teeth (bright, and
 * nearly as blue as red, unlike skin) and lie on the mesh's skin: the
 * lips, between the corners of the mouth.
 */
static long
measure_teeth_on_skin(const struct image *im, const struct image *skin,
    int x0, int y0, int x1, int y1)
{
	const uint8_t	*p;
	long		 n = 0;
	int		 x, y, lo;

	for (y = y0; y < y1; y++)
		for (x = x0; x < x1; x++) {
			if (!is_skin(skin, x, y))
				continue;
			p = at(im, x, y);
			lo = p[0] < p[1] ? p[0] : p[1];
			lo = p[2] < lo ? p[2] : lo;
			n += lo >= MEASURE_TEETH_MIN &&
			    p[0] - p[2] <= MEASURE_TEETH_TINT;
		}
	return n;
}

/* 8-connected components of the mouth's inside (black in skin). */
static int
measure_cavities(const struct image *skin, int x0, int y0, int x1, int y1,
    long *largest, long *total)
{
	int	*stack, w = x1 - x0, h = y1 - y0, ncomp = 0, sp, x, y, k, q;
	uint8_t	*seen;
	long	 size;

	*largest = *total = 0;
	if ((seen = calloc((size_t)w * h, 1)) == NULL ||
	    (stack = malloc(sizeof(int) * (size_t)w * h)) == NULL)
		die("out of memory");
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			if (seen[y * w + x] || !is_inside(skin, x0 + x, y0 + y))
				continue;
			ncomp++;
			size = 0;
			sp = 0;
			stack[sp++] = y * w + x;
			seen[y * w + x] = 1;
			while (sp > 0) {
				q = stack[--sp];
				size++;
				for (k = 0; k < 9; k++) {
					int	nx = q % w + k % 3 - 1;
					int	ny = q / w + k / 3 - 1;

					if (nx < 0 || ny < 0 || nx >= w ||
					    ny >= h || seen[ny * w + nx] ||
					    !is_inside(skin, x0 + nx,
					    y0 + ny))
						continue;
					seen[ny * w + nx] = 1;
					stack[sp++] = ny * w + nx;
				}
			}
			*total += size;
			if (size > *largest)
				*largest = size;
		}
	free(seen);
	free(stack);
	return ncomp;
}

/*
 * The measure has teeth: two naive renderers must fail it; without the
 * clean plate the renderer's own frame must come out.
 */
static void
cmd_jaw_naive(struct face_render *fr, struct character *c,
    struct mesh *cur, struct image *neu, struct image *jaw,
    const uint8_t *band, const char *dump)
{
	struct mesh		 proj;
	struct image		 naive, projected, half;
	double			 rp, rh, rn, s0, s1;
	long			 diff = 0;
	int			 x, y, i, w, h;

	w = c->photo.w;
	h = c->photo.h;
	/* Naive renderer 1: the photo projected onto the moved mesh. */
	if (mesh_copy(&proj, cur) == -1)
		die("out of memory");
	for (i = 0; i < (int)proj.nverts; i++) {
		proj.uv[2 * i] = proj.pos[3 * i] / w;
		proj.uv[2 * i + 1] = proj.pos[3 * i + 1] / h;
	}
	measure_over_photo(fr, &proj, &c->photo, &projected);
	measure_dump(dump, "naive-projected.png", &projected);
	rp = measure_corr(neu, &projected, band, &s0, &s1);
	check(rp >= MEASURE_GHOST_SIM, "the measure has teeth: a renderer "
	    "that projects the photo onto the moved mesh correlates %.2f",
	    rp);
	/* Naive renderer 2: the neutral frame showing through, half. */
	measure_mix(neu, jaw, &half);
	rh = measure_corr(neu, &half, band, &s0, &s1);
	check(rh >= MEASURE_GHOST_SIM, "the measure has teeth: half a "
	    "ghost correlates %.2f", rh);
	/*
	 * Without the clean plate: the moved face over the raw photo. Here
	 * the open jaw covers everything the neutral face did, so it must
	 * come out as the renderer's frame (the plate shows in head turns).
	 */
	measure_over_photo(fr, cur, &c->photo, &naive);
	measure_dump(dump, "naive-noplate.png", &naive);
	rn = measure_corr(neu, &naive, band, &s0, &s1);
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++)
			for (i = 0; i < 3; i++)
				if (abs(at(&naive, x, y)[i] -
				    at(jaw, x, y)[i]) > 8) {
					diff++;
					break;
				}
	check(rn <= MEASURE_GHOST_CORR, "without the plate the band "
	    "correlates %.2f (%ld px differ from the renderer's)", rn, diff);

	image_free(&naive);
	image_free(&projected);
	image_free(&half);
	mesh_free(&proj);
}

/* One mouth where the jaw opens, none on the skin, no second row of teeth. */
static void
cmd_jaw_mouth(const struct mask *m, struct image *skin,
    struct image *skin0, struct image *neu, struct image *jaw, double d,
    double lipgap, int w, int h)
{
	double			 mw;
	long			 dk0, dk1, big, tot;
	int			 x0, y0, x1, y1, ncav;

	mw = m->x[MASK_FP_8_3] - m->x[MASK_FP_8_4];
	x0 = (int)(m->x[MASK_FP_8_4] - mw / 4);
	x1 = (int)(m->x[MASK_FP_8_3] + mw / 4) + 1;
	y0 = (int)m->y[MASK_FP_9_3];
	y1 = (int)(m->y[MASK_FP_2_1] + 2 * d) + 1;
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 > w ? w : x1;
	y1 = y1 > h ? h : y1;
	ncav = measure_cavities(skin, x0, y0, x1, y1, &big, &tot);
	check(ncav >= 1 && big >= tot * 0.95 && big >= (long)(mw * mw / 8),
	    "jaw open: one mouth opening (%d parts, the largest %ld of "
	    "%ld px)", ncav, big, tot);
	dk0 = measure_dark_on_skin(neu, skin0, m, x0, y0, x1, y1);
	dk1 = measure_dark_on_skin(jaw, skin, m, x0, y0, x1, y1);
	check(dk1 <= dk0 + tot / 20, "no second opening on the skin: %ld "
	    "dark px on the skin around the mouth (neutral %ld)", dk1, dk0);
	/*
	 * Shut, or as far apart as the photo's lips are (a smile showing
	 * its teeth: the model's lipgap, face_lips.h).
	 */
	ncav = measure_cavities(skin0, x0, y0, x1, y1, &big, &tot);
	check(tot <= (long)(mw * mw / 50 + lipgap * mw), "neutral: the mouth "
	    "is shut or open as the photo's (%ld px of its inside show, "
	    "lipgap %.1f px)", tot, lipgap);
	/*
	 * The photo's own teeth, if it shows them, must not ride down on
	 * the lower lip as a second row under the model's teeth.
	 */
	x0 = (int)m->x[MASK_FP_8_4];
	x1 = (int)m->x[MASK_FP_8_3] + 1;
	dk0 = measure_teeth_on_skin(neu, skin0, x0, y0, x1, y1);
	dk1 = measure_teeth_on_skin(jaw, skin, x0, y0, x1, y1);
	/*
	 * The lips open on the photo's teeth (face_lips.h), which go with
	 * the model's teeth: none ride on the lips (issue 13).
	 */
	/*
	 * Where the neutral face's skin itself passes for teeth (a photo
	 * washed out to white), the measure cannot tell: reported only.
	 */
	if (dk0 > (long)(mw * mw / 4))
		printf("todo-%s\tno second row of teeth: %ld px of the photo's "
		    "teeth on the lips (neutral %ld: its skin looks like "
		    "teeth)\n", dk1 <= dk0 / 10 ? "pass" : "fail", dk1, dk0);
	else
		check(dk1 <= (dk0 / 10 > 2 ? dk0 / 10 : 2), "no second row "
		    "of teeth: %ld px of the photo's teeth on the lips "
		    "(neutral %ld; a tenth of it, or 2 px, allowed)", dk1, dk0);
}

/*
 * The jaw fully open in photo mode: no ghost of the original chin, one
 * mouth. The same measures on two renderers that do leave a ghost (the
 * photo projected onto the moved mesh instead of carried by it, and the
 * neutral frame mixed in at half strength) must fail, so they can fail.
 */
static void
cmd_jaw(const char *dir, const char *maskf, const char *fapf,
    const char *neutralf, const char *jawf, const char *dump)
{
	struct character	 c;
	struct raster_camera	 cam;
	struct face_render_opts	 fo;
	struct face_render	 fr;
	struct mask		 m;
	struct mesh		 cur;
	struct image		 neu, jaw, skin, skin0;
	uint8_t			*band;
	char			 err[256];
	double			 d, r, s0, s1, psnr;
	long			 n, all;
	int			 x, y, w, h;

	measure_character(dir, &c, &cam);
	w = c.photo.w;
	h = c.photo.h;
	measure_mask(maskf, &m);
	measure_png(neutralf, &neu);
	measure_png(jawf, &jaw);
	if (neu.w != w || neu.h != h || jaw.w != w || jaw.h != h)
		die("the renders are not at the photo's size");
	psnr = measure_psnr(&neu, &c.photo);
	check(psnr >= MEASURE_NEUTRAL_PSNR, "neutral photo mode reproduces "
	    "the photo: PSNR %.2f dB", psnr);
	value("neutral_psnr", psnr);
	measure_deform(&c, fapf, &cur);
	face_render_opts_defaults(&fo);
	fo.mode = FACE_RENDER_FACE;
	if (face_render_init(&fr, &fo, &c.model.mesh, &c.photo, err,
	    sizeof(err)) == -1)
		die("render: %s", err);
	measure_skin(&fr, &cur, &skin);
	measure_skin(&fr, &c.model.mesh, &skin0);
	measure_dump(dump, "skin.png", &skin);

	/* A fifth of the chin's height below the lower lip. */
	d = 0.2 * hypot(m.x[MASK_FP_2_1] - m.x[MASK_FP_8_2],
	    m.y[MASK_FP_2_1] - m.y[MASK_FP_8_2]);
	if ((band = calloc((size_t)w * h, 1)) == NULL)
		die("out of memory");
	n = measure_band(&c, &cam, &m, &cur, &skin, d, band, &all);
	r = measure_corr(&neu, &jaw, band, &s0, &s1);
	check(n >= all / 4 && n >= 20, "chin band: %ld of its %ld px (%.1f "
	    "px either side of 2.14-2.1-2.13) are moved skin", n, all, d);
	check(s0 >= MEASURE_EDGE_MIN, "the neutral chin band has an edge "
	    "(luminance spread %.1f)", s0);
	check(r <= MEASURE_GHOST_CORR, "jaw open: no ghost chin, the band "
	    "correlates %.2f with the neutral chin (spread %.1f)", r, s1);
	value("ghost_corr", r);
	if (dump != NULL) {
		struct image	show;

		image_copy(&show, &jaw);
		for (y = 0; y < h; y++)
			for (x = 0; x < w; x++)
				if (band[(size_t)y * w + x])
					((uint8_t *)at(&show, x, y))[0] = 255;
		measure_dump(dump, "band.png", &show);
		image_free(&show);
	}

	cmd_jaw_naive(&fr, &c, &cur, &neu, &jaw, band, dump);
	cmd_jaw_mouth(&m, &skin, &skin0, &neu, &jaw, d, c.model.lipgap, w, h);

	free(band);
	image_free(&neu);
	image_free(&jaw);
	image_free(&skin);
	image_free(&skin0);
	mesh_free(&cur);
	face_render_free(&fr);
	character_free(&c);
}

/* Vertices, triangles and textured triangles of the adapted model. */
static void
cmd_counts(const char *dir)
{
	struct character	 c;
	struct raster_camera	 cam;
	const struct mesh	*m;
	size_t			 i, tex = 0;

	measure_character(dir, &c, &cam);
	m = &c.model.mesh;
	for (i = 0; i < m->ntris; i++)
		tex += m->materials[m->mat[i]].textured != 0;
	printf("vertices %zu\ntriangles %zu\ntextured %zu\n", m->nverts,
	    m->ntris, tex);
	character_free(&c);
}

/*
 * How far a mask (livemail mask's guess) is from the hand-placed one,
 * in pupil distances: the mean must stay within a quarter.
 */
static void
cmd_compare(const char *handf, const char *otherf)
{
	struct mask	a, b;
	double		s, e, sum = 0, worst = 0;
	int		k, kw = 0;

	measure_mask(handf, &a);
	measure_mask(otherf, &b);
	s = hypot(a.x[MASK_FP_3_5] - a.x[MASK_FP_3_6],
	    a.y[MASK_FP_3_5] - a.y[MASK_FP_3_6]);
	for (k = 0; k < MASK_NPOINTS; k++) {
		e = hypot(a.x[k] - b.x[k], a.y[k] - b.y[k]) / s;
		sum += e;
		if (e > worst) {
			worst = e;
			kw = k;
		}
	}
	check(sum / MASK_NPOINTS <= 0.25, "the detected mask is %.3f pupil "
	    "distances from the hand-placed one on average (worst %s, "
	    "%.3f)", sum / MASK_NPOINTS, mask_points[kw].fdp, worst);
}

int
main(int argc, char *argv[])
{
	av_log_set_level(AV_LOG_QUIET);
	if (argc == 4 && strcmp(argv[1], "points") == 0)
		cmd_points(argv[2], argv[3]);
	else if (argc == 6 && strcmp(argv[1], "face") == 0)
		cmd_face(argv[2], argv[3], argv[4], argv[5]);
	else if ((argc == 7 || argc == 8) && strcmp(argv[1], "jaw") == 0)
		cmd_jaw(argv[2], argv[3], argv[4], argv[5], argv[6],
		    argc == 8 ? argv[7] : NULL);
	else if (argc == 9 && strcmp(argv[1], "all") == 0) {
		cmd_points(argv[2], argv[3]);
		cmd_face(argv[2], argv[3], argv[4], argv[5]);
		cmd_jaw(argv[2], argv[3], argv[6], argv[7], argv[8], NULL);
	} else if (argc == 3 && strcmp(argv[1], "counts") == 0)
		cmd_counts(argv[2]);
	else if (argc == 4 && strcmp(argv[1], "compare") == 0)
		cmd_compare(argv[2], argv[3]);
	else {
		fprintf(stderr, "usage: adapt_measure points DIR MASK\n"
		    "       adapt_measure face DIR MASK PHOTO FACE.png\n"
		    "       adapt_measure jaw DIR MASK FAP NEUTRAL.png "
		    "JAW.png [DUMP-DIR]\n"
		    "       adapt_measure all DIR MASK PHOTO FACE.png FAP "
		    "NEUTRAL.png JAW.png\n"
		    "       adapt_measure counts DIR\n"
		    "       adapt_measure compare HAND.mask OTHER.mask\n");
		return 2;
	}
	return failed;
}
