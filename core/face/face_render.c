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
 * Photo, face and 3d renders of a character; the clean plate that keeps
 * the photo's own features from showing where the face moved away.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_render.h"

#define FACE_RENDER_FOVY	25.0	/* degrees: a portrait lens */
#define FACE_RENDER_ROOM	1.15	/* framing room for head turns */
#define FACE_RENDER_SHRINK	0.75	/* prefilter below this scale */
#define FACE_RENDER_ITERS	12	/* relaxation sweeps per level */
#define FACE_RENDER_FAR		65535	/* chamfer "infinity" */
#define FACE_RENDER_IN		0x01	/* region: the neutral face */
#define FACE_RENDER_BAND	0x02	/* region: near its outline */

/* Index of pixel x, y in the distance map, padded by one pixel. */
#define FACE_RENDER_PAD(x, y)	((size_t)((y) + 1) * (w + 2) + (x) + 1)

struct face_render_level {
	int	 w, h;
	float	*c;		/* RGB per pixel */
	uint8_t	*known;
	int32_t	*todo;		/* indices of the unknown pixels */
	uint8_t	*nb;		/* their neighbours inside the level */
	size_t	 ntodo;
};

static int	face_render_backdrop(struct face_render *, char *, size_t);

void
face_render_opts_defaults(struct face_render_opts *o)
{
	memset(o, 0, sizeof(*o));
	o->mode = FACE_RENDER_PHOTO;
	o->fit = RASTER_FIT_LETTERBOX;
	o->bg[0] = o->bg[1] = o->bg[2] = 96;
}

/* The names face_render_mode_parse knows, by enum face_render_mode. */
static const char *const face_render_modes[] = {
	[FACE_RENDER_PHOTO] = "photo",
	[FACE_RENDER_FACE] = "face",
	[FACE_RENDER_3D] = "3d",
};

int
face_render_mode_parse(const char *name)
{
	size_t	i;

	for (i = 0; i < sizeof(face_render_modes) /
	    sizeof(face_render_modes[0]); i++)
		if (strcmp(name, face_render_modes[i]) == 0)
			return (int)i;
	return -1;
}

/*
 * Output cell j of a shrink by r covers [a, b) of the source, which
 * touches source cells i0 .. i1 - 1 (of n).
 */
static void
face_render_span(int j, double r, int n, double *a, double *b, int *i0,
    int *i1)
{
	*a = j * r;
	*b = *a + r;
	*i0 = (int)*a;
	*i1 = (int)ceil(*b);
	if (*i1 > n)
		*i1 = n;
}

/* Area-average src into a dw x dh image (separable box filter). */
static int
face_render_shrink(const struct image *src, struct image *dst, int dw,
    int dh)
{
	float	*tmp, *acc;
	double	 rx, ry, a, b, wt;
	int	 ch, x, y, i, k, i0, i1;

	ch = src->channels;
	if (image_alloc(dst, dw, dh, ch) == -1)
		return -1;
	tmp = malloc((size_t)dw * (size_t)src->h * (size_t)ch * sizeof(float));
	acc = calloc((size_t)dw * (size_t)ch, sizeof(float));
	if (tmp == NULL || acc == NULL) {
		free(tmp);
		free(acc);
		image_free(dst);
		return -1;
	}
	rx = (double)src->w / dw;
	ry = (double)src->h / dh;
	for (y = 0; y < src->h; y++) {
		const uint8_t	*row = src->px + (size_t)y * src->stride;
		float		*out = tmp + (size_t)y * dw * ch;

		for (x = 0; x < dw; x++) {
			face_render_span(x, rx, src->w, &a, &b, &i0, &i1);
			for (k = 0; k < ch; k++)
				out[x * ch + k] = 0;
			for (i = i0; i < i1; i++) {
				wt = fmin(b, i + 1) - fmax(a, i);
				for (k = 0; k < ch; k++)
					out[x * ch + k] += (float)(wt *
					    row[i * ch + k]);
			}
			for (k = 0; k < ch; k++)
				out[x * ch + k] /= (float)rx;
		}
	}
	for (y = 0; y < dh; y++) {
		uint8_t	*row = dst->px + (size_t)y * dst->stride;

		face_render_span(y, ry, src->h, &a, &b, &i0, &i1);
		memset(acc, 0, (size_t)dw * ch * sizeof(float));
		for (i = i0; i < i1; i++) {
			const float	*in = tmp + (size_t)i * dw * ch;

			wt = fmin(b, i + 1) - fmax(a, i);
			for (x = 0; x < dw * ch; x++)
				acc[x] += (float)(wt * in[x]);
		}
		for (x = 0; x < dw * ch; x++) {
			long	v = lrint(acc[x] / ry);

			row[x] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
		}
	}
	free(tmp);
	free(acc);
	return 0;
}

/* Frame the neutral head's bounding box; *scale: output px per unit. */
static int
face_render_cam3d(struct face_render *fr, int w, int h, double *scale)
{
	const struct mesh	*m = fr->neutral;
	double			 lo[3], hi[3], c[3], e[3], eye[3], r, d;
	double			 ty, tx;
	static const double	 up[3] = { 0, 1, 0 };
	size_t			 i;
	int			 k, any = 0;

	for (k = 0; k < 3; k++) {
		lo[k] = INFINITY;
		hi[k] = -INFINITY;
	}
	for (i = 0; i < m->nverts; i++) {
		const float	*p = m->pos + 3 * i;

		if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2]))
			continue;
		any = 1;
		for (k = 0; k < 3; k++) {
			lo[k] = fmin(lo[k], p[k]);
			hi[k] = fmax(hi[k], p[k]);
		}
	}
	if (!any)
		return -1;
	for (k = 0; k < 3; k++) {
		c[k] = (lo[k] + hi[k]) / 2;
		e[k] = (hi[k] - lo[k]) / 2;
	}
	if (!(e[0] > 0) || !(e[1] > 0))
		return -1;
	r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
	ty = tan(FACE_RENDER_FOVY * M_PI / 360);
	tx = ty * w / h;
	/* Fit the front of the box, with room for turns, in both axes. */
	d = fmax(e[0] / tx, e[1] / ty) * FACE_RENDER_ROOM + e[2];
	eye[0] = c[0];
	eye[1] = c[1];
	eye[2] = c[2] + d;
	if (raster_camera_look_at(&fr->cam3d, eye, c, up, FACE_RENDER_FOVY,
	    w, h, d * 0.05, d + 4 * r + 1) == -1)
		return -1;
	*scale = (h / 2.0) / (d * ty);
	return 0;
}

int
face_render_init(struct face_render *fr, const struct face_render_opts *o,
    const struct mesh *neutral, const struct image *photo, char *err,
    size_t errlen)
{
	const struct image	*p = photo;
	double			 s, s3;
	int			 w, h;

	memset(fr, 0, sizeof(*fr));
	fr->o = *o;
	fr->neutral = neutral;
	fr->photo = photo;
	if (p->px == NULL || p->w <= 0 || p->h <= 0 ||
	    p->w > IMAGE_MAX_DIM || p->h > IMAGE_MAX_DIM ||
	    (p->channels != 1 && p->channels != 3 && p->channels != 4)) {
		snprintf(err, errlen, "render: bad photo");
		return -1;
	}
	if (neutral->nverts == 0 || neutral->ntris == 0) {
		snprintf(err, errlen, "render: empty mesh");
		return -1;
	}
	if ((o->w == 0) != (o->h == 0) || o->w < 0 || o->h < 0 ||
	    o->w > IMAGE_MAX_DIM || o->h > IMAGE_MAX_DIM) {
		snprintf(err, errlen, "render: bad output size %dx%d", o->w,
		    o->h);
		return -1;
	}
	if (o->mode != FACE_RENDER_PHOTO && o->mode != FACE_RENDER_FACE &&
	    o->mode != FACE_RENDER_3D) {
		snprintf(err, errlen, "render: unknown mode %d", o->mode);
		return -1;
	}
	w = o->w ? o->w : p->w;
	h = o->h ? o->h : p->h;
	fr->o.w = w;
	fr->o.h = h;
	if (raster_camera_ortho(&fr->cam, 0, 0, p->w, p->h, w, h,
	    o->fit) == -1 || face_render_cam3d(fr, w, h, &s3) == -1) {
		snprintf(err, errlen, "render: the mesh has no extent");
		return -1;
	}
	if (raster_target_init(&fr->t, w, h) == -1) {
		snprintf(err, errlen, "render: out of memory for %dx%d", w,
		    h);
		return -1;
	}
	/*
	 * Bilinear sampling of a much larger texture aliases (it reads 4
	 * texels of many per pixel): shrink the photo to about the output
	 * scale first. uv are normalised, so any texture size fits.
	 */
	s = o->mode == FACE_RENDER_3D ? s3 : fr->cam.scale;
	fr->texp = photo;
	if (s < FACE_RENDER_SHRINK) {
		int	tw = (int)ceil(p->w * s), th = (int)ceil(p->h * s);

		if (face_render_shrink(p, &fr->tex, tw < 1 ? 1 : tw,
		    th < 1 ? 1 : th) == -1) {
			snprintf(err, errlen, "render: out of memory");
			face_render_free(fr);
			return -1;
		}
		fr->texp = &fr->tex;
	}
	if (o->mode == FACE_RENDER_PHOTO &&
	    face_render_plate(fr, err, errlen) == -1) {
		face_render_free(fr);
		return -1;
	}
	/* Face mode: the photo framed too, for the mouth's inside. */
	if (o->mode == FACE_RENDER_FACE &&
	    face_render_backdrop(fr, err, errlen) == -1) {
		face_render_free(fr);
		return -1;
	}
	if (o->mode != FACE_RENDER_3D && face_mouth_init(&fr->mouth, neutral,
	    &fr->backdrop, &fr->cam) == -1) {
		snprintf(err, errlen, "render: out of memory");
		face_render_free(fr);
		return -1;
	}
	return 0;
}

void
face_render_free(struct face_render *fr)
{
	raster_target_free(&fr->t);
	image_free(&fr->tex);
	image_free(&fr->backdrop);
	image_free(&fr->plate);
	free(fr->region);
	free(fr->dist);
	free(fr->spans);
	face_warp_free(&fr->warp);
	face_mouth_free(&fr->mouth);
	memset(fr, 0, sizeof(*fr));
}

static int
face_render_check(const struct face_render *fr, const struct mesh *cur,
    char *err, size_t errlen)
{
	if (fr->t.color.px == NULL) {
		snprintf(err, errlen, "render: not initialised");
		return -1;
	}
	if (cur->nverts != fr->neutral->nverts ||
	    cur->ntris != fr->neutral->ntris) {
		snprintf(err, errlen, "render: mesh has %zu vertices and %zu "
		    "triangles, the neutral one %zu and %zu", cur->nverts,
		    cur->ntris, fr->neutral->nverts, fr->neutral->ntris);
		return -1;
	}
	return 0;
}

static void
face_render_ropts(const struct face_render *fr, struct raster_opts *ro,
    int lit)
{
	raster_opts_defaults(ro);
	ro->tex = fr->texp;
	if (lit)
		ro->flags |= RASTER_LIGHT;
}

#define FR_MIN(a, b)	do { if ((b) < (a)) (a) = (b); } while (0)

/* The forward pass over n pixels of a row from p, left to right. */
static inline void
face_render_chamfer_fwd(uint16_t *p, int ds, int n)
{
	int	v;

	for (; n > 0; n--, p++) {
		if ((v = *p) == 0)
			continue;
		FR_MIN(v, p[-1] + 3);
		FR_MIN(v, p[-ds] + 3);
		FR_MIN(v, p[-ds - 1] + 4);
		FR_MIN(v, p[-ds + 1] + 4);
		*p = (uint16_t)(v > FACE_RENDER_FAR ? FACE_RENDER_FAR : v);
	}
}

/* The backward pass over n pixels of a row ending at p, right to left. */
static inline void
face_render_chamfer_back(uint16_t *p, int ds, int n)
{
	int	v;

	for (; n > 0; n--, p--) {
		if ((v = *p) == 0)
			continue;
		FR_MIN(v, p[1] + 3);
		FR_MIN(v, p[ds] + 3);
		FR_MIN(v, p[ds + 1] + 4);
		FR_MIN(v, p[ds - 1] + 4);
		*p = (uint16_t)(v > FACE_RENDER_FAR ? FACE_RENDER_FAR : v);
	}
}
#undef FR_MIN

/*
 * Two-pass 3-4 chamfer distance (Borgefors 1986) inside the rectangle
 * x0..x1-1, y0..y1-1 of the padded map d (pixel x, y at (y + 1) * ds +
 * x + 1), whose seeds hold 0 and the rest FACE_RENDER_FAR. The ring
 * around the rectangle is set far here, so the passes need no bounds
 * tests. Distances come out in thirds of a pixel.
 */
static void
face_render_chamfer(uint16_t *d, int ds, int x0, int y0, int x1, int y1)
{
	int	x, y;

	for (x = x0 - 1; x <= x1; x++) {
		d[(size_t)y0 * ds + x + 1] = FACE_RENDER_FAR;
		d[(size_t)(y1 + 1) * ds + x + 1] = FACE_RENDER_FAR;
	}
	for (y = y0; y < y1; y++) {
		d[(size_t)(y + 1) * ds + x0] = FACE_RENDER_FAR;
		d[(size_t)(y + 1) * ds + x1 + 1] = FACE_RENDER_FAR;
	}
	for (y = y0; y < y1; y++)
		face_render_chamfer_fwd(d + (size_t)(y + 1) * ds + x0 + 1, ds,
		    x1 - x0);
	for (y = y1 - 1; y >= y0; y--)
		face_render_chamfer_back(d + (size_t)(y + 1) * ds + x1, ds,
		    x1 - x0);
}

/*
 * Mark as region the pixels no 4-connected path of non-region pixels
 * links to the image border: the mouth and eye openings of a mesh with
 * holes belong to the face.
 */
static int
face_render_fill_holes(uint8_t *r, int w, int h)
{
	int32_t	*q;
	size_t	 n, head = 0, tail = 0, i;
	int	 x, y;

	n = (size_t)w * h;
	if ((q = malloc(n * sizeof(*q))) == NULL)
		return -1;
#define FR_PUSH(xx, yy) do {						\
	size_t j_ = (size_t)(yy) * w + (xx);				\
	if (r[j_] == 0) {						\
		r[j_] = 2;						\
		q[tail++] = (int32_t)j_;				\
	}								\
} while (0)
	for (x = 0; x < w; x++) {
		FR_PUSH(x, 0);
		FR_PUSH(x, h - 1);
	}
	for (y = 0; y < h; y++) {
		FR_PUSH(0, y);
		FR_PUSH(w - 1, y);
	}
	while (head < tail) {
		i = (size_t)q[head++];
		x = (int)(i % w);
		y = (int)(i / w);
		if (x > 0)
			FR_PUSH(x - 1, y);
		if (x + 1 < w)
			FR_PUSH(x + 1, y);
		if (y > 0)
			FR_PUSH(x, y - 1);
		if (y + 1 < h)
			FR_PUSH(x, y + 1);
	}
#undef FR_PUSH
	for (i = 0; i < n; i++)
		r[i] = r[i] != 2;
	free(q);
	return 0;
}

static void
face_render_levels_free(struct face_render_level *lv, int n)
{
	int	i;

	for (i = 0; i < n; i++) {
		free(lv[i].c);
		free(lv[i].known);
		free(lv[i].todo);
		free(lv[i].nb);
	}
}

static int
face_render_level_alloc(struct face_render_level *l, int w, int h)
{
	size_t	n = (size_t)w * h;

	l->w = w;
	l->h = h;
	l->ntodo = 0;
	l->c = malloc(n * 3 * sizeof(float));
	l->known = malloc(n);
	l->todo = malloc(n * sizeof(int32_t));
	l->nb = malloc(n);
	return l->c == NULL || l->known == NULL || l->todo == NULL ||
	    l->nb == NULL ? -1 : 0;
}

/* Which 4-neighbours of pixel j of level l lie inside it. */
static uint8_t
face_render_nb(const struct face_render_level *l, int32_t j)
{
	int	x = j % l->w, y = j / l->w;

	return (uint8_t)((x > 0) | (x + 1 < l->w) << 1 | (y > 0) << 2 |
	    (y + 1 < l->h) << 3);
}

/* Gauss-Seidel sweeps of the Laplace equation over the unknown pixels. */
static void
face_render_relax(struct face_render_level *l, int iters)
{
	size_t	i;
	int	it, k, w = l->w;
	float	s[3];

	for (it = 0; it < iters; it++)
		for (i = 0; i < l->ntodo; i++) {
			float	*c = l->c + 3 * (size_t)l->todo[i];
			uint8_t	 nb = l->nb[i];

			if (nb == 0x0f) {	/* interior: the usual case */
				for (k = 0; k < 3; k++)
					c[k] = (c[k - 3] + c[k + 3] +
					    c[k - 3 * w] + c[k + 3 * w]) *
					    0.25f;
				continue;
			}
			s[0] = s[1] = s[2] = 0;
#define FR_ADD(bit, off) do {						\
	if (nb & (bit)) {						\
		const float *p_ = c + 3 * (off);			\
		s[0] += p_[0]; s[1] += p_[1]; s[2] += p_[2];		\
	}								\
} while (0)
			FR_ADD(1, -1);
			FR_ADD(2, 1);
			FR_ADD(4, -w);
			FR_ADD(8, w);
#undef FR_ADD
			k = (nb & 1) + (nb >> 1 & 1) + (nb >> 2 & 1) +
			    (nb >> 3 & 1);
			if (k > 0) {
				s[0] /= k;
				s[1] /= k;
				s[2] /= k;
				memcpy(c, s, sizeof(s));
			}
		}
}

/* Level b, half of a: each pixel the mean of the known ones below it. */
static void
face_render_level_down(const struct face_render_level *a,
    struct face_render_level *b)
{
	int	x, y, i, j, k;

	for (y = 0; y < b->h; y++)
		for (x = 0; x < b->w; x++) {
			float	s[3] = { 0, 0, 0 };
			int	cnt = 0;
			size_t	q = (size_t)y * b->w + x;

			for (j = 2 * y; j < 2 * y + 2 && j < a->h; j++)
				for (i = 2 * x; i < 2 * x + 2 && i < a->w;
				    i++) {
					size_t	r = (size_t)j * a->w + i;

					if (!a->known[r])
						continue;
					for (k = 0; k < 3; k++)
						s[k] += a->c[3 * r + k];
					cnt++;
				}
			b->known[q] = cnt > 0;
			for (k = 0; k < 3; k++)
				b->c[3 * q + k] = cnt ? s[k] / cnt : 128;
			if (!cnt) {
				b->nb[b->ntodo] = face_render_nb(b,
				    (int32_t)q);
				b->todo[b->ntodo++] = (int32_t)q;
			}
		}
}

/* The unknown pixels of a, bilinear from the coarser level b. */
static void
face_render_level_up(struct face_render_level *a,
    const struct face_render_level *b)
{
	int	w = b->w, h = b->h, k;
	size_t	t;

	for (t = 0; t < a->ntodo; t++) {
		int32_t	q = a->todo[t];
		float	fx = ((q % a->w) + 0.5f) / 2 - 0.5f;
		float	fy = ((q / a->w) + 0.5f) / 2 - 0.5f;
		int	x0, y0, x1, y1;
		float	gx, gy;

		fx = fx < 0 ? 0 : fx > w - 1 ? (float)(w - 1) : fx;
		fy = fy < 0 ? 0 : fy > h - 1 ? (float)(h - 1) : fy;
		x0 = (int)fx;
		y0 = (int)fy;
		x1 = x0 + 1 < w ? x0 + 1 : x0;
		y1 = y0 + 1 < h ? y0 + 1 : y0;
		gx = fx - x0;
		gy = fy - y0;
		for (k = 0; k < 3; k++) {
			const float	*r0 = b->c + 3 * (size_t)y0 * w;
			const float	*r1 = b->c + 3 * (size_t)y1 * w;
			float		 c00 = r0[3 * x0 + k];
			float		 c01 = r0[3 * x1 + k];
			float		 c10 = r1[3 * x0 + k];
			float		 c11 = r1[3 * x1 + k];

			a->c[3 * (size_t)q + k] =
			    (c00 * (1 - gx) + c01 * gx) * (1 - gy) +
			    (c10 * (1 - gx) + c11 * gx) * gy;
		}
	}
}

/*
 * Fill the pixels of im (RGBA) where fill is set from the others:
 * pull (average the known pixels down a pyramid), then push (each level's
 * unknown pixels start from the coarser level, bilinearly, and relax
 * towards the membrane). A cascadic multigrid for Laplace's equation
 * with the known pixels as boundary.
 */
static int
face_render_inpaint(struct image *im, const uint8_t *fill)
{
	struct face_render_level	 lv[16];
	int				 n = 0, x, y, k, i;
	size_t				 t;

	memset(lv, 0, sizeof(lv));
	if (face_render_level_alloc(&lv[0], im->w, im->h) == -1)
		goto fail;
	n = 1;
	for (y = 0; y < im->h; y++)
		for (x = 0; x < im->w; x++) {
			size_t		 q = (size_t)y * im->w + x;
			const uint8_t	*p = im->px + (size_t)y * im->stride +
			    4 * (size_t)x;

			for (k = 0; k < 3; k++)
				lv[0].c[3 * q + k] = p[k];
			lv[0].known[q] = !fill[q];
			if (fill[q]) {
				lv[0].nb[lv[0].ntodo] = face_render_nb(&lv[0],
				    (int32_t)q);
				lv[0].todo[lv[0].ntodo++] = (int32_t)q;
			}
		}
	while (lv[n - 1].ntodo > 0 && (lv[n - 1].w > 1 || lv[n - 1].h > 1) &&
	    n < 16) {
		struct face_render_level	*a = &lv[n - 1], *b = &lv[n];

		if (face_render_level_alloc(b, (a->w + 1) / 2,
		    (a->h + 1) / 2) == -1)
			goto fail;
		n++;
		face_render_level_down(a, b);
	}
	/* Nothing known at all: the grey of the no-information case stays. */
	for (i = n - 2; i >= 0; i--) {
		struct face_render_level	*a = &lv[i], *b = &lv[i + 1];

		face_render_level_up(a, b);
		/*
		 * The coarse levels carry the long-range shape; the fine
		 * ones start from a smooth guess and need few sweeps.
		 */
		face_render_relax(a, i == 0 ? FACE_RENDER_ITERS / 3 :
		    i == 1 ? FACE_RENDER_ITERS / 2 : FACE_RENDER_ITERS);
	}
	for (t = 0; t < lv[0].ntodo; t++) {
		int32_t	 q = lv[0].todo[t];
		uint8_t	*p = im->px + (size_t)(q / im->w) * im->stride +
		    4 * (size_t)(q % im->w);

		for (k = 0; k < 3; k++) {
			long	v = lrintf(lv[0].c[3 * (size_t)q + k]);

			p[k] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
		}
		p[3] = 255;
	}
	face_render_levels_free(lv, n);
	return 0;
fail:
	face_render_levels_free(lv, n + 1 < 16 ? n + 1 : 16);
	return -1;
}

/* The photo framed in the output: a textured quad over the photo plane. */
static int
face_render_backdrop(struct face_render *fr, char *err, size_t errlen)
{
	struct mesh		q;
	struct raster_opts	ro;
	uint8_t			bg[4];
	float			pw = (float)fr->photo->w;
	float			ph = (float)fr->photo->h;
	static const uint32_t	tris[6] = { 0, 1, 2, 0, 2, 3 };
	int			rv;

	if (mesh_alloc(&q, 4, 2) == -1) {
		snprintf(err, errlen, "render: out of memory");
		return -1;
	}
	q.pos[3] = pw;
	q.pos[6] = pw;
	q.pos[7] = ph;
	q.pos[10] = ph;
	q.uv[2] = 1;
	q.uv[4] = 1;
	q.uv[5] = 1;
	q.uv[7] = 1;
	memcpy(q.tris, tris, sizeof(tris));
	memcpy(bg, fr->o.bg, 3);
	bg[3] = 255;
	raster_target_clear(&fr->t, bg);
	raster_opts_defaults(&ro);
	ro.tex = fr->texp;
	rv = raster_draw(&fr->t, &fr->cam, &q, &ro, err, errlen);
	mesh_free(&q);
	if (rv == -1)
		return -1;
	if (image_copy(&fr->backdrop, &fr->t.color) == -1) {
		snprintf(err, errlen, "render: out of memory");
		return -1;
	}
	return 0;
}

/* The band's pixels as row spans, in raster order. */
static int
face_render_spans(struct face_render *fr)
{
	struct face_render_span	*sp;
	size_t			 cap = 0;
	int			 w = fr->t.color.w, h = fr->t.color.h, x, y, x0;

	fr->nspans = 0;
	for (y = 0; y < h; y++) {
		const uint8_t	*r = fr->region + (size_t)y * w;

		for (x = 0; x < w; x++) {
			if (!(r[x] & FACE_RENDER_BAND))
				continue;
			for (x0 = x; x < w && (r[x] & FACE_RENDER_BAND); x++)
				;
			if (fr->nspans == cap) {
				cap = cap ? 2 * cap : 256;
				if (cap > SIZE_MAX / sizeof(*sp) ||
				    (sp = realloc(fr->spans, cap *
				    sizeof(*sp))) == NULL)
					return -1;
				fr->spans = sp;
			}
			sp = &fr->spans[fr->nspans++];
			sp->y = y;
			sp->x0 = x0;
			sp->x1 = x;
		}
	}
	return 0;
}

/* The bounding box of the face's region, [rx0, rx1) x [ry0, ry1). */
static void
face_render_region_box(struct face_render *fr, int w, int h)
{
	int	x, y;

	fr->rx0 = w;
	fr->ry0 = h;
	fr->rx1 = fr->ry1 = 0;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++)
			if (fr->region[(size_t)y * w + x]) {
				if (x < fr->rx0)
					fr->rx0 = x;
				if (x >= fr->rx1)
					fr->rx1 = x + 1;
				if (y < fr->ry0)
					fr->ry0 = y;
				if (y >= fr->ry1)
					fr->ry1 = y + 1;
			}
}

/*
 * The band either side of the region's outline, reach thirds of a pixel
 * (face_render_chamfer()'s unit) each way, marked in the region; fill
 * gets the region and its outer band, for the inpainting.
 */
static void
face_render_band(struct face_render *fr, uint8_t *fill, int w, int h,
    int reach)
{
	int	bx0, by0, bx1, by1, x, y, r = fr->margin + fr->feather;
	size_t	i;

	bx0 = fr->rx0 - r < 0 ? 0 : fr->rx0 - r;
	by0 = fr->ry0 - r < 0 ? 0 : fr->ry0 - r;
	bx1 = fr->rx1 + r > w ? w : fr->rx1 + r;
	by1 = fr->ry1 + r > h ? h : fr->ry1 + r;
	/* Outside: the fill reaches reach / 3 pixels out. */
	for (y = by0; y < by1; y++)
		for (x = bx0; x < bx1; x++)
			fr->dist[FACE_RENDER_PAD(x, y)] =
			    fr->region[(size_t)y * w + x] ? 0 :
			    FACE_RENDER_FAR;
	face_render_chamfer(fr->dist, w + 2, bx0, by0, bx1, by1);
	for (y = by0; y < by1; y++)
		for (x = bx0; x < bx1; x++) {
			i = (size_t)y * w + x;
			fill[i] = fr->dist[FACE_RENDER_PAD(x, y)] <= reach;
			if (fill[i] && !fr->region[i])
				fr->region[i] |= FACE_RENDER_BAND;
		}
	/* Inside: as deep as a vacated pixel can matter outside. */
	for (y = by0; y < by1; y++)
		for (x = bx0; x < bx1; x++)
			fr->dist[FACE_RENDER_PAD(x, y)] =
			    fr->region[(size_t)y * w + x] & FACE_RENDER_IN ?
			    FACE_RENDER_FAR : 0;
	face_render_chamfer(fr->dist, w + 2, bx0, by0, bx1, by1);
	for (y = by0; y < by1; y++)
		for (x = bx0; x < bx1; x++) {
			i = (size_t)y * w + x;
			if ((fr->region[i] & FACE_RENDER_IN) &&
			    fr->dist[FACE_RENDER_PAD(x, y)] <= reach)
				fr->region[i] |= FACE_RENDER_BAND;
		}
}

/* The warp around the face and the box it reaches. */
static int
face_render_warp_init(struct face_render *fr, int size, int w, int h)
{
	int	r;

	if (face_warp_init(&fr->warp, fr->neutral, &fr->cam, size) == -1)
		return -1;
	r = (fr->warp.reach + 1) * fr->warp.cs;
	fr->wx0 = fr->rx0 - r < 0 ? 0 : fr->rx0 - r;
	fr->wy0 = fr->ry0 - r < 0 ? 0 : fr->ry0 - r;
	fr->wx1 = fr->rx1 + r > w ? w : fr->rx1 + r;
	fr->wy1 = fr->ry1 + r > h ? h : fr->ry1 + r;
	return 0;
}

int
face_render_plate(struct face_render *fr, char *err, size_t errlen)
{
	struct raster_opts	 ro;
	uint8_t			*fill = NULL;
	size_t			 n, i;
	int			 w, h, size, reach;

	if (fr->plated)
		return 0;
	if (fr->t.color.px == NULL) {
		snprintf(err, errlen, "render: not initialised");
		return -1;
	}
	w = fr->t.color.w;
	h = fr->t.color.h;
	n = (size_t)w * h;
	if (face_render_backdrop(fr, err, errlen) == -1)
		return -1;

	/* Where the neutral face lies in the output, holes included. */
	raster_target_clear_depth(&fr->t);
	face_render_ropts(fr, &ro, 0);
	if (raster_draw(&fr->t, &fr->cam, fr->neutral, &ro, err,
	    errlen) == -1)
		return -1;
	fr->region = malloc(n);
	fr->dist = malloc((size_t)(w + 2) * (h + 2) * sizeof(uint16_t));
	fill = malloc(n);
	if (fr->region == NULL || fr->dist == NULL || fill == NULL)
		goto oom;
	for (i = 0; i < n; i++)
		fr->region[i] = fr->t.covered[i] != 0;
	if (face_render_fill_holes(fr->region, w, h) == -1)
		goto oom;
	face_render_region_box(fr, w, h);

	/*
	 * The margin takes in what straddles the face's outline in the
	 * photo (the chin's shadow line, the cheek's edge); the feather
	 * blends the plate back into the photo beyond it.
	 */
	size = fr->rx1 > fr->rx0 ? fr->rx1 - fr->rx0 : 0;
	if (fr->ry1 - fr->ry0 > size)
		size = fr->ry1 - fr->ry0;
	fr->margin = (int)lrint(size * 0.03);
	if (fr->margin < 2)
		fr->margin = 2;
	fr->feather = (int)lrint(size * 0.02);
	if (fr->feather < 2)
		fr->feather = 2;
	reach = 3 * (fr->margin + fr->feather);

	if (image_copy(&fr->plate, &fr->backdrop) == -1)
		goto oom;
	if (size > 0) {
		memset(fill, 0, n);
		face_render_band(fr, fill, w, h, reach);
		if (face_render_inpaint(&fr->plate, fill) == -1 ||
		    face_render_spans(fr) == -1)
			goto oom;
	}
	for (i = 0; i < (size_t)(w + 2) * (h + 2); i++)
		fr->dist[i] = FACE_RENDER_FAR;
	free(fill);
	if (size > 0 && face_render_warp_init(fr, size, w, h) == -1) {
		snprintf(err, errlen, "render: out of memory for the plate");
		return -1;
	}
	memcpy(fr->t.color.px, fr->backdrop.px, (size_t)h * fr->t.color.stride);
	raster_target_clear_depth(&fr->t);
	fr->plated = 1;
	return 0;
oom:
	free(fill);
	snprintf(err, errlen, "render: out of memory for the plate");
	return -1;
}

/*
 * The chamfer passes of face_render_chamfer() over the band's spans
 * only; every pixel off the band holds FACE_RENDER_FAR for good.
 */
static void
face_render_chamfer_spans(const struct face_render *fr)
{
	const struct face_render_span	*sp;
	uint16_t			*row;
	int				 ds = fr->t.color.w + 2;
	size_t				 k;

	for (k = 0; k < fr->nspans; k++) {
		sp = &fr->spans[k];
		row = fr->dist + (size_t)(sp->y + 1) * ds;
		face_render_chamfer_fwd(row + sp->x0 + 1, ds, sp->x1 - sp->x0);
	}
	for (k = fr->nspans; k-- > 0;) {
		sp = &fr->spans[k];
		row = fr->dist + (size_t)(sp->y + 1) * ds;
		face_render_chamfer_back(row + sp->x1, ds, sp->x1 - sp->x0);
	}
}

/* Bilinear RGB of the RGBA im at continuous pixel position (x, y). */
static void
face_render_sample(const struct image *im, float x, float y, uint8_t *o)
{
	float		 fx, fy;
	int		 x0, y0, x1, y1, c;
	const uint8_t	*a, *b, *p, *q;

	x -= 0.5f;
	y -= 0.5f;
	x = x < 0 ? 0 : x > im->w - 1 ? (float)(im->w - 1) : x;
	y = y < 0 ? 0 : y > im->h - 1 ? (float)(im->h - 1) : y;
	x0 = (int)x;
	y0 = (int)y;
	x1 = x0 + 1 < im->w ? x0 + 1 : x0;
	y1 = y0 + 1 < im->h ? y0 + 1 : y0;
	fx = x - x0;
	fy = y - y0;
	a = im->px + (size_t)y0 * im->stride;
	b = im->px + (size_t)y1 * im->stride;
	p = a + 4 * (size_t)x0;
	q = a + 4 * (size_t)x1;
	a = b + 4 * (size_t)x0;
	b = b + 4 * (size_t)x1;
	for (c = 0; c < 3; c++)
		o[c] = (uint8_t)lrintf((p[c] * (1 - fx) + q[c] * fx) *
		    (1 - fy) + (a[c] * (1 - fx) + b[c] * fx) * fy);
}

/*
 * The frame where the face moved: around it, the photo displaced by the
 * warp field; what the face vacated deep inside, the plate.
 */
static void
face_render_warped(struct face_render *fr)
{
	const struct face_warp	*wp = &fr->warp;
	const uint8_t		*reg, *cov, *pl, *live;
	uint8_t			*o;
	float			 dx, dy;
	int			 w = fr->t.color.w, x, y, in, gx;

	for (y = fr->wy0; y < fr->wy1; y++) {
		reg = fr->region + (size_t)y * w;
		cov = fr->t.covered + (size_t)y * w;
		o = fr->t.color.px + (size_t)y * fr->t.color.stride;
		pl = fr->plate.px + (size_t)y * fr->plate.stride;
		in = y >= fr->ry0 && y < fr->ry1;
		/* face_warp_live(), its row looked up once. */
		live = wp->moved && y / wp->cs < wp->gh ? wp->live +
		    (size_t)(y / wp->cs) * wp->gw : NULL;
		for (x = fr->wx0; x < fr->wx1; x++) {
			if (cov[x])
				continue;
			if (in && (reg[x] & FACE_RENDER_IN) &&
			    !(reg[x] & FACE_RENDER_BAND)) {
				memcpy(o + 4 * x, pl + 4 * x, 3);
				continue;
			}
			if (live == NULL || (gx = x / wp->cs) >= wp->gw ||
			    !live[gx])
				continue;
			face_warp_at(&fr->warp, x + 0.5, y + 0.5, &dx, &dy);
			if (fabsf(dx) + fabsf(dy) < 0.25f)
				continue;
			face_render_sample(&fr->backdrop, x + 0.5f - dx,
			    y + 0.5f - dy, o + 4 * x);
		}
	}
}

int
face_render_photo(struct face_render *fr, const struct mesh *cur,
    char *err, size_t errlen)
{
	struct raster_opts	 ro;
	const uint8_t		*reg, *cov, *pl;
	uint8_t			*o;
	size_t			 k;
	int			 w, h, x, y, m, f, reach, any = 0;

	if (face_render_check(fr, cur, err, errlen) == -1 ||
	    face_render_plate(fr, err, errlen) == -1)
		return -1;
	w = fr->t.color.w;
	h = fr->t.color.h;
	memcpy(fr->t.color.px, fr->backdrop.px, (size_t)h * fr->t.color.stride);
	raster_target_clear_depth(&fr->t);
	face_render_ropts(fr, &ro, 0);
	if (raster_draw(&fr->t, &fr->cam, cur, &ro, err, errlen) == -1)
		return -1;
	face_mouth_shade(&fr->mouth, &fr->t, cur, &fr->cam);
	if (fr->warp.gw > 0 && face_warp_field(&fr->warp, fr->neutral, cur,
	    &fr->cam)) {
		face_render_warped(fr);
		return 0;
	}
	/*
	 * Vacated: covered by the neutral face, not by this one. Deep
	 * inside the face it shows the plate outright; near the outline
	 * the plate also spreads margin pixels beyond it, then fades.
	 */
	for (y = fr->ry0; y < fr->ry1; y++) {
		reg = fr->region + (size_t)y * w;
		cov = fr->t.covered + (size_t)y * w;
		o = fr->t.color.px + (size_t)y * fr->t.color.stride;
		pl = fr->plate.px + (size_t)y * fr->plate.stride;
		for (x = fr->rx0; x < fr->rx1; x++) {
			if (!(reg[x] & FACE_RENDER_IN) || cov[x])
				continue;
			any = 1;
			if (!(reg[x] & FACE_RENDER_BAND))
				memcpy(o + 4 * x, pl + 4 * x, 3);
		}
	}
	if (!any)
		return 0;
	for (k = 0; k < fr->nspans; k++) {
		const struct face_render_span	*sp = &fr->spans[k];
		uint16_t			*d = fr->dist +
		    FACE_RENDER_PAD(sp->x0, sp->y);

		reg = fr->region + (size_t)sp->y * w;
		cov = fr->t.covered + (size_t)sp->y * w;
		for (x = sp->x0; x < sp->x1; x++)
			*d++ = (reg[x] & FACE_RENDER_IN) && !cov[x] ? 0 :
			    FACE_RENDER_FAR;
	}
	face_render_chamfer_spans(fr);
	m = fr->margin;
	f = fr->feather;
	reach = 3 * (m + f);
	for (k = 0; k < fr->nspans; k++) {
		const struct face_render_span	*sp = &fr->spans[k];
		const uint16_t			*d = fr->dist +
		    FACE_RENDER_PAD(sp->x0, sp->y);

		cov = fr->t.covered + (size_t)sp->y * w;
		o = fr->t.color.px + (size_t)sp->y * fr->t.color.stride;
		pl = fr->plate.px + (size_t)sp->y * fr->plate.stride;
		for (x = sp->x0; x < sp->x1; x++, d++) {
			int	a, c;

			if (cov[x] || *d >= reach)
				continue;
			a = *d <= 3 * m ? 256 : (reach - *d) * 256 / (3 * f);
			for (c = 0; c < 3; c++)
				o[4 * x + c] = (uint8_t)((o[4 * x + c] *
				    (256 - a) + pl[4 * x + c] * a + 128) >> 8);
		}
	}
	return 0;
}

int
face_render_face(struct face_render *fr, const struct mesh *cur,
    char *err, size_t errlen)
{
	static const uint8_t	 clear[4] = { 0, 0, 0, 0 };
	struct raster_opts	 ro;

	if (face_render_check(fr, cur, err, errlen) == -1)
		return -1;
	raster_target_clear(&fr->t, clear);
	face_render_ropts(fr, &ro, 0);
	if (raster_draw(&fr->t, &fr->cam, cur, &ro, err, errlen) == -1)
		return -1;
	face_mouth_shade(&fr->mouth, &fr->t, cur, &fr->cam);
	return 0;
}

int
face_render_3d(struct face_render *fr, const struct mesh *cur, char *err,
    size_t errlen)
{
	struct raster_opts	 ro;
	uint8_t			 bg[4];

	if (face_render_check(fr, cur, err, errlen) == -1)
		return -1;
	memcpy(bg, fr->o.bg, 3);
	bg[3] = 255;
	raster_target_clear(&fr->t, bg);
	face_render_ropts(fr, &ro, 1);
	return raster_draw(&fr->t, &fr->cam3d, cur, &ro, err, errlen);
}

int
face_render_frame(struct face_render *fr, const struct mesh *cur,
    char *err, size_t errlen)
{
	switch (fr->o.mode) {
	case FACE_RENDER_FACE:
		return face_render_face(fr, cur, err, errlen);
	case FACE_RENDER_3D:
		return face_render_3d(fr, cur, err, errlen);
	default:
		return face_render_photo(fr, cur, err, errlen);
	}
}
