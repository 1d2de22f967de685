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
 * face.glb: the Khronos glTF 2.0 specification's "GLB File Format", with
 * "Morph Targets" as sparse accessors ("Sparse Accessors") and "Skins".
 * The JSON is written by hand in a fixed order, so the same model always
 * gives the same bytes.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "gltf_model.h"
#include "raster.h"
#include "utf8.h"
#include "viseme.h"
#include "wbuf.h"

#define GM_MAGIC	0x46546c67u	/* "glTF" */
#define GM_CHUNK_JSON	0x4e4f534au
#define GM_CHUNK_BIN	0x004e4942u
#define GM_SBYTE	5120
#define GM_BYTE		5121
#define GM_USHORT	5123
#define GM_UINT		5125
#define GM_SHORT	5122
#define GM_FLOAT	5126
#define GM_ARRAY	34962
#define GM_ELEMENTS	34963
#define GM_LINEAR	9729
#define GM_LINEAR_MIPMAP 9987
#define GM_CLAMP	33071

/* face_render.c's 3d framing (FACE_RENDER_FOVY and FACE_RENDER_ROOM). */
#define GM_FOVY		25.0
#define GM_ROOM		1.15

#define GM_QSTEPS	64	/* quantisation steps a pixel, at most */
#define GM_MAX_JOINTS	(FACE_MODEL_MAX_PIVOTS + 1)

enum gm_kind { GM_SEGMENT, GM_VISEME, GM_EXPRESSION };

/* One morph target: a piece of a FAP's table, a viseme, an expression. */
struct gm_target {
	enum gm_kind	 kind;
	int		 n;		/* FAP, viseme or expression */
	float		 lo, hi;	/* GM_SEGMENT: the piece */
	float		*d;		/* 3 * nverts displacements */
};

/* The BIN chunk and the JSON of its views and accessors, as written. */
struct gm_out {
	struct wbuf	bin, views, acc;
	int		nviews, nacc;
};

struct gm_doc {
	const struct face_model		*m;
	const struct gltf_model_opts	*o;
	struct gm_out			 w;
	struct gm_target		*t;
	size_t				 nt;
	/* KHR_mesh_quantization: position = q / qs + qc, q a SHORT. */
	double				 qc[3], qs;
	/* Skin: joint node per pivot (-1: none), the head's pivot. */
	int				 njoints, joint[FACE_MODEL_MAX_PIVOTS];
	int				 head;
	int				 wacc[FDP_FAP_COUNT + 1];
	int				 a_pos, a_uv, a_jnt, a_wgt, a_ibm;
	int				 a_tex, a_plain[MESH_MAX_MATERIALS];
	int				 tex_mat, nplain, *a_tgt, v_img;
	uint8_t				*plain_vert;	/* nverts */
	uint8_t				*in_plain;	/* nt */
};

static const char *const gm_expr_name[FAP_EXPRESSIONS] = {
	"neutral", "joy", "sadness", "anger", "fear", "disgust", "surprise"
};

/*
 * A JSON string (RFC 8259 7) of at most max bytes of s; bytes that are
 * not UTF-8 become '?'.
 */
static void
gm_string(struct wbuf *b, const char *s, size_t max)
{
	size_t	n = strnlen(s, max), i;
	int	utf8 = utf8_bad(s, n) < 0;

	wbuf_addc(b, '"');
	for (i = 0; i < n; i++) {
		unsigned char	c = (unsigned char)s[i];

		if (c == '"' || c == '\\') {
			wbuf_addc(b, '\\');
			wbuf_addc(b, c);
		} else if (c < 0x20)
			wbuf_printf(b, "\\u%04x", c);
		else if (c >= 0x80 && !utf8)
			wbuf_addc(b, '?');
		else
			wbuf_addc(b, c);
	}
	wbuf_addc(b, '"');
}

static void
gm_floats(struct wbuf *b, const float *v, int n)
{
	int	k;

	wbuf_addc(b, '[');
	for (k = 0; k < n; k++) {
		if (k > 0)
			wbuf_addc(b, ',');
		wbuf_float(b, v[k]);
	}
	wbuf_addc(b, ']');
}

static void
gm_doubles(struct wbuf *b, const double *v, int n)
{
	float	f[16];
	int	k;

	for (k = 0; k < n && k < 16; k++)
		f[k] = (float)v[k];
	gm_floats(b, f, n);
}

/* A bufferView of the BIN bytes from off to now; 4-aligns the BIN. */
static int
gm_view(struct gm_out *w, size_t off, int target)
{
	wbuf_addstr(&w->views, w->nviews ? "," : "");
	wbuf_printf(&w->views, "{\"buffer\":0,\"byteOffset\":%zu,"
	    "\"byteLength\":%zu", off, w->bin.len - off);
	if (target)
		wbuf_printf(&w->views, ",\"target\":%d", target);
	wbuf_addc(&w->views, '}');
	wbuf_fill(&w->bin, 0, (4 - w->bin.len % 4) % 4);
	return w->nviews++;
}

/* Start an accessor's JSON; the caller adds the rest and the brace. */
static int
gm_acc(struct gm_out *w, int view, int ctype, size_t count, const char *type)
{
	wbuf_addstr(&w->acc, w->nacc ? "," : "");
	wbuf_addc(&w->acc, '{');
	if (view >= 0)
		wbuf_printf(&w->acc, "\"bufferView\":%d,", view);
	wbuf_printf(&w->acc, "\"componentType\":%d,\"count\":%zu,"
	    "\"type\":\"%s\"", ctype, count, type);
	return w->nacc++;
}

/* ", min, max" of n vecK SHORTs, with zero when zeros count too. */
static void
gm_minmax(struct wbuf *b, const int16_t *v, size_t n, int k, int zero)
{
	int	lo[4], hi[4], c;
	size_t	i;

	for (c = 0; c < k; c++)
		lo[c] = hi[c] = zero || n == 0 ? 0 : v[c];
	for (i = 0; i < n; i++)
		for (c = 0; c < k; c++) {
			lo[c] = lo[c] < v[k * i + c] ? lo[c] : v[k * i + c];
			hi[c] = hi[c] > v[k * i + c] ? hi[c] : v[k * i + c];
		}
	for (c = 0; c < 2 * k; c++)
		wbuf_printf(b, "%s%d%s", c == 0 ? ",\"min\":[" : c == k ?
		    "],\"max\":[" : ",", c < k ? lo[c] : hi[c - k],
		    c == 2 * k - 1 ? "]" : "");
}

/* The SHORT of a displacement or a position's offset from qc. */
static int16_t
gm_q(const struct gm_doc *d, double v)
{
	long	q = lrint(v * d->qs);

	return (int16_t)(q < -32767 ? -32767 : q > 32767 ? 32767 : q);
}

void
gltf_model_camera(const struct mesh *m, struct gltf_model_camera *c)
{
	float	lo[3], hi[3];
	double	e[3], r, dist, ty;
	int	k;

	mesh_bounds(m, lo, hi);
	for (k = 0; k < 3; k++) {
		c->at[k] = ((double)lo[k] + hi[k]) / 2;
		e[k] = ((double)hi[k] - lo[k]) / 2;
	}
	r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
	ty = tan(GM_FOVY * M_PI / 360);
	dist = fmax(e[0] / ty, e[1] / ty) * GM_ROOM + e[2];
	c->eye[0] = c->at[0];
	c->eye[1] = c->at[1];
	c->eye[2] = c->at[2] + dist;
	c->fovy = GM_FOVY;
	c->znear = dist * 0.05;
	c->zfar = dist + 4 * r + 1;
}

/* The displacement of FAP table t at key k (-1: at 0, which is none). */
static void
gm_disp(const struct face_model_target *t, int k, size_t nverts,
    float *out)
{
	size_t	j;
	int	c;

	memset(out, 0, nverts * 3 * sizeof(float));
	if (k < 0)
		return;
	for (j = 0; j < t->n; j++)
		for (c = 0; c < 3; c++)
			out[3 * t->vert[j] + c] =
			    t->scaled[((size_t)k * t->n + j) * 3 + c];
}

static struct gm_target *
gm_new_target(struct gm_doc *d, enum gm_kind kind, int n, float lo, float hi)
{
	struct gm_target	*t, *nt;

	nt = realloc(d->t, (d->nt + 1) * sizeof(*d->t));
	if (nt == NULL)
		return NULL;
	d->t = nt;
	t = &d->t[d->nt];
	t->kind = kind;
	t->n = n;
	t->lo = lo;
	t->hi = hi;
	if ((t->d = calloc(d->m->mesh.nverts * 3, sizeof(float))) == NULL)
		return NULL;
	d->nt++;
	return t;
}

/* Does FAP table t bend at key k (its slopes differ on either side)? */
static int
gm_bends(const struct face_model_target *t, size_t k)
{
	double	s0, s1, w0 = (double)t->key[k] - t->key[k - 1];
	double	w1 = (double)t->key[k + 1] - t->key[k];
	size_t	j;

	for (j = 0; j < 3 * t->n; j++) {
		s0 = (t->disp[k * 3 * t->n + j] -
		    t->disp[(k - 1) * 3 * t->n + j]) / w0;
		s1 = (t->disp[(k + 1) * 3 * t->n + j] -
		    t->disp[k * 3 * t->n + j]) / w1;
		if (fabs(s0 - s1) > 1e-9 * (1 + fabs(s0)))
			return 1;
	}
	return 0;
}

/*
 * The linear pieces of FAP n's table: its segments, neighbours with the
 * same slopes joined. A piece above 0 moves by D(hi) - D(lo) at weight
 * 1, one below 0 by D(lo) - D(hi), one across 0 (linear through it, as
 * D(0) = 0) by D(hi) at weight v / hi; the weight is the part of the
 * piece the value covers, so the weighted sum is face_model_deform()'s.
 */
static int
gm_segments(struct gm_doc *d, int n, float *a, float *b)
{
	const struct face_model_target	*ft = &d->m->target[n];
	size_t				 nv = d->m->mesh.nverts, i, k, e;
	struct gm_target		*t;
	float				 lo, hi;

	for (k = 0; k + 1 < ft->nkeys; k = e) {
		for (e = k + 1; e + 1 < ft->nkeys && !gm_bends(ft, e); e++)
			;
		lo = ft->key[k];
		hi = ft->key[e];
		if ((t = gm_new_target(d, GM_SEGMENT, n, lo, hi)) == NULL)
			return -1;
		gm_disp(ft, (int)k, nv, a);
		gm_disp(ft, (int)e, nv, b);
		for (i = 0; i < 3 * nv; i++)
			t->d[i] = lo >= 0 ? b[i] - a[i] : hi <= 0 ?
			    a[i] - b[i] : b[i];
	}
	return 0;
}

/* Viseme or expression k at full, through face_model_deform(). */
static int
gm_mix(struct gm_doc *d, enum gm_kind kind, int k, struct mesh *cur)
{
	struct fap_frame	 f;
	struct gm_target	*t;
	size_t			 i;

	fap_frame_clear(&f);
	if (kind == GM_VISEME) {
		f.set[1] = 1;
		f.viseme.select1 = k;
		f.viseme.blend = FAP_BLEND_MAX;
	} else {
		f.set[2] = 1;
		f.expression.select1 = k;
		f.expression.intensity1 = FAP_BLEND_MAX;
	}
	if (face_model_deform(d->m, &f, cur) == -1 ||
	    (t = gm_new_target(d, kind, k, 0, 1)) == NULL)
		return -1;
	for (i = 0; i < 3 * cur->nverts; i++)
		t->d[i] = cur->pos[i] - d->m->mesh.pos[i];
	return 0;
}

static int
gm_targets(struct gm_doc *d)
{
	size_t		 nv = d->m->mesh.nverts;
	struct mesh	 cur;
	float		*a, *b;
	int		 n, rv = -1;

	memset(&cur, 0, sizeof(cur));
	a = calloc(nv * 3, sizeof(float));
	b = calloc(nv * 3, sizeof(float));
	if (a == NULL || b == NULL || face_model_mesh_init(d->m, &cur) == -1)
		goto out;
	for (n = 3; n <= FDP_FAP_COUNT; n++)
		if (d->m->target[n].kind == FACE_MODEL_MORPH &&
		    gm_segments(d, n, a, b) == -1)
			goto out;
	for (n = 1; n < FAP_VISEMES; n++)
		if (gm_mix(d, GM_VISEME, n, &cur) == -1)
			goto out;
	for (n = 1; n < FAP_EXPRESSIONS; n++)
		if (gm_mix(d, GM_EXPRESSION, n, &cur) == -1)
			goto out;
	rv = 0;
out:
	free(a);
	free(b);
	mesh_free(&cur);
	return rv;
}

/*
 * KHR_mesh_quantization's scale: positions about the box's centre and
 * every displacement as SHORTs, at a power of two steps per pixel.
 */
static void
gm_quant(struct gm_doc *d)
{
	const struct mesh	*me = &d->m->mesh;
	float			 lo[3], hi[3];
	double			 big = 1e-3;
	size_t			 i, k;

	mesh_bounds(me, lo, hi);
	for (k = 0; k < 3; k++)
		d->qc[k] = ((double)lo[k] + hi[k]) / 2;
	for (i = 0; i < me->nverts; i++)
		for (k = 0; k < 3; k++)
			big = fmax(big, fabs(me->pos[3 * i + k] - d->qc[k]));
	for (k = 0; k < d->nt; k++)
		for (i = 0; i < 3 * me->nverts; i++)
			big = fmax(big, fabs(d->t[k].d[i]));
	/* 1/64 pixel is far below what a render shows. */
	d->qs = fmin(GM_QSTEPS, exp2(floor(log2(32000 / big))));
}

/* Does target t move vertex i (or, for a FAP's piece, may it)? */
static int
gm_moves(const struct gm_doc *d, const struct gm_target *t, size_t i)
{
	const struct face_model_target	*ft;
	size_t				 j;

	if (t->kind != GM_SEGMENT)
		return gm_q(d, t->d[3 * i]) != 0 ||
		    gm_q(d, t->d[3 * i + 1]) != 0 ||
		    gm_q(d, t->d[3 * i + 2]) != 0;
	ft = &d->m->target[t->n];
	for (j = 0; j < ft->n; j++)
		if (ft->vert[j] == i)
			return 1;
	return 0;
}

/*
 * The targets as sparse accessors over zeros (glTF "Sparse Accessors"):
 * the pieces of one FAP share one index list (the vertices its table
 * lists), visemes and expressions have their own. At least one entry
 * each, as the specification requires.
 */
static void
gm_write_targets(struct gm_doc *d)
{
	struct wbuf	 ib, vb;
	size_t		 nv = d->m->mesh.nverts, i, k, nz, ioff = 0, off;
	int16_t		*q;
	int		 vi = d->w.nviews, vv = vi + 1, c, prev = -1;

	wbuf_init(&ib);
	wbuf_init(&vb);
	if ((q = calloc(nv * 3, sizeof(*q))) == NULL) {
		d->w.bin.failed = 1;
		return;
	}
	for (k = 0; k < d->nt; k++) {
		const struct gm_target	*t = &d->t[k];
		int			 share = t->kind == GM_SEGMENT &&
		    prev == t->n, big = 0;

		if (!share)
			ioff = ib.len;
		for (i = 0; i < 3 * nv; i++) {
			q[i] = gm_q(d, t->d[i]);
			big = abs(q[i]) > big ? abs(q[i]) : big;
		}
		/* A small target's values fit BYTEs (KHR_mesh_quantization). */
		nz = 0;
		for (i = 0; i < nv; i++) {
			if (!gm_moves(d, t, i) && !(i + 1 == nv && nz == 0))
				continue;
			if (!share)
				wbuf_le16(&ib, (uint16_t)i);
			for (c = 0; c < 3; c++)
				if (big > 127)
					wbuf_le16(&vb, (uint16_t)q[3 * i + c]);
				else
					wbuf_addc(&vb, (uint8_t)q[3 * i + c]);
			nz++;
		}
		wbuf_fill(&ib, 0, (4 - ib.len % 4) % 4);
		prev = t->kind == GM_SEGMENT ? t->n : -1;
		d->a_tgt[k] = gm_acc(&d->w, -1, big > 127 ? GM_SHORT :
		    GM_SBYTE, nv, "VEC3");
		gm_minmax(&d->w.acc, q, nv, 3, 0);
		wbuf_printf(&d->w.acc, ",\"sparse\":{\"count\":%zu,\"indices\":"
		    "{\"bufferView\":%d,\"byteOffset\":%zu,\"componentType\":"
		    "%d},\"values\":{\"bufferView\":%d,\"byteOffset\":%zu}}}",
		    nz, vi, ioff, GM_USHORT, vv, vb.len - (big > 127 ? 6 : 3) *
		    nz);
		wbuf_fill(&vb, 0, (4 - vb.len % 4) % 4);
	}
	free(q);
	off = d->w.bin.len;
	wbuf_add(&d->w.bin, ib.data, ib.len);
	gm_view(&d->w, off, 0);
	off = d->w.bin.len;
	wbuf_add(&d->w.bin, vb.data, vb.len);
	gm_view(&d->w, off, 0);
	if (wbuf_failed(&ib) || wbuf_failed(&vb))
		d->w.bin.failed = 1;
	wbuf_free(&ib);
	wbuf_free(&vb);
}

/* Is FAP n a rotation of the head (as opposed to an eyeball)? */
static int
gm_is_head(int n)
{
	return n == FAP_HEAD_PITCH || n == FAP_HEAD_YAW || n == FAP_HEAD_ROLL;
}

/*
 * The skin's joints: node 1 the neck (still), then one per pivot a
 * rotation turns about, the head's first; the others (the eyes) are
 * children of the head. Node numbers: 0 the root, 1 the neck, 2.. the
 * pivots, then the mesh's node.
 */
static void
gm_joints(struct gm_doc *d)
{
	const struct face_model	*m = d->m;
	size_t			 p;
	int			 n;

	d->head = -1;
	for (p = 0; p < FACE_MODEL_MAX_PIVOTS; p++)
		d->joint[p] = -1;
	for (n = 3; n <= FDP_FAP_COUNT; n++)
		if (m->target[n].kind == FACE_MODEL_ROTATE && gm_is_head(n))
			d->head = m->target[n].pivot;
	d->njoints = 0;
	for (n = 3; n <= FDP_FAP_COUNT; n++)
		if (m->target[n].kind == FACE_MODEL_ROTATE)
			d->njoints = 1;
	if (d->njoints == 0)
		return;
	if (d->head >= 0)
		d->joint[d->head] = 1 + d->njoints++;
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*t = &m->target[n];

		if (t->kind == FACE_MODEL_ROTATE && d->joint[t->pivot] < 0)
			d->joint[t->pivot] = 1 + d->njoints++;
	}
}

/* Per vertex: the joints and weights (of 255) a skinning viewer blends. */
static void
gm_skin_vertex(const struct gm_doc *d, const float *wv, size_t i,
    uint8_t j[4], uint8_t w[4])
{
	const struct face_model	*m = d->m;
	float			 h = 0;
	long			 b;
	int			 p, n;

	memset(j, 0, 4);
	memset(w, 0, 4);
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*t = &m->target[n];

		if (t->kind != FACE_MODEL_ROTATE)
			continue;
		p = t->pivot;
		if (p != d->head && wv[(size_t)n * m->mesh.nverts + i] > 0) {
			j[0] = (uint8_t)(d->joint[p] - 1);
			w[0] = 255;
			return;
		}
		if (p == d->head)
			h = fmaxf(h, wv[(size_t)n * m->mesh.nverts + i]);
	}
	b = lrintf(fminf(1, h) * 255);
	if (b > 0) {
		j[0] = (uint8_t)(d->joint[d->head] - 1);
		w[0] = (uint8_t)b;
		w[1] = (uint8_t)(255 - b);
	} else
		w[0] = 255;
}

/* Weights as normalised USHORTs, sparse when few are not 0 (the eyes). */
static void
gm_write_weights(struct gm_doc *d, const float *w, int *acc)
{
	size_t	nv = d->m->mesh.nverts, i, nz = 0, off = d->w.bin.len;
	int	vi;

	for (i = 0; i < nv; i++)
		nz += w[i] != 0;
	if (nz == 0 || 2 * nz >= nv) {
		for (i = 0; i < nv; i++)
			wbuf_le16(&d->w.bin, (uint16_t)lrintf(w[i] * 65535));
		*acc = gm_acc(&d->w, gm_view(&d->w, off, 0), GM_USHORT, nv,
		    "SCALAR");
		wbuf_addstr(&d->w.acc, ",\"normalized\":true}");
		return;
	}
	for (i = 0; i < nv; i++)
		if (w[i] != 0)
			wbuf_le16(&d->w.bin, (uint16_t)i);
	vi = gm_view(&d->w, off, 0);
	off = d->w.bin.len;
	for (i = 0; i < nv; i++)
		if (w[i] != 0)
			wbuf_le16(&d->w.bin, (uint16_t)lrintf(w[i] * 65535));
	*acc = gm_acc(&d->w, -1, GM_USHORT, nv, "SCALAR");
	wbuf_printf(&d->w.acc, ",\"normalized\":true,\"sparse\":{\"count\":%zu,"
	    "\"indices\":{\"bufferView\":%d,\"componentType\":%d},"
	    "\"values\":{\"bufferView\":%d}}}", nz, vi, GM_USHORT,
	    gm_view(&d->w, off, 0));
}

/* Each rotation's weights as normalised USHORTs, one per distinct table. */
static void
gm_write_rotweights(struct gm_doc *d, float *wv)
{
	const struct face_model	*m = d->m;
	size_t			 nv = m->mesh.nverts, i;
	int			 n, e;

	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*t = &m->target[n];

		d->wacc[n] = -1;
		if (t->kind != FACE_MODEL_ROTATE)
			continue;
		for (i = 0; i < t->n; i++)
			wv[(size_t)n * nv + t->vert[i]] =
			    fminf(1, fmaxf(0, t->weight[i]));
		for (e = 3; e < n && d->wacc[n] < 0; e++)
			if (d->wacc[e] >= 0 && memcmp(wv + (size_t)e * nv,
			    wv + (size_t)n * nv, nv * sizeof(float)) == 0)
				d->wacc[n] = d->wacc[e];
		if (d->wacc[n] >= 0)
			continue;
		gm_write_weights(d, wv + (size_t)n * nv, &d->wacc[n]);
	}
}

/*
 * The rotations' weights, JOINTS_0 and WEIGHTS_0, and the inverse bind
 * matrices: a joint's space is the quantised mesh's, dequantised and
 * moved to the pivot; the root node scales the whole.
 */
static int
gm_write_skin(struct gm_doc *d)
{
	const struct face_model	*m = d->m;
	size_t			 nv = m->mesh.nverts, i, off;
	float			*wv, ibm[16];
	uint8_t			 j[4], w[4];
	int			 e, p, k, pass;

	if ((wv = calloc((FDP_FAP_COUNT + 1) * nv, sizeof(float))) == NULL)
		return -1;
	gm_write_rotweights(d, wv);
	for (pass = 0; pass < 2; pass++) {
		off = d->w.bin.len;
		for (i = 0; i < nv; i++) {
			gm_skin_vertex(d, wv, i, j, w);
			wbuf_add(&d->w.bin, pass ? w : j, 4);
		}
		k = gm_acc(&d->w, gm_view(&d->w, off, GM_ARRAY), GM_BYTE, nv,
		    "VEC4");
		wbuf_addstr(&d->w.acc, pass ? ",\"normalized\":true}" : "}");
		if (pass)
			d->a_wgt = k;
		else
			d->a_jnt = k;
	}
	off = d->w.bin.len;
	for (k = 0; k < d->njoints; k++) {
		memset(ibm, 0, sizeof(ibm));
		ibm[0] = ibm[5] = ibm[10] = (float)(1 / d->qs);
		ibm[15] = 1;
		for (e = 0; e < 3; e++)
			ibm[12 + e] = (float)d->qc[e];
		for (p = 0; p < (int)m->npivots; p++)
			if (d->joint[p] == 1 + k)
				for (e = 0; e < 3; e++)
					ibm[12 + e] = (float)(d->qc[e] -
					    m->pivot[p].p[e]);
		for (e = 0; e < 16; e++)
			wbuf_lef32(&d->w.bin, ibm[e]);
	}
	d->a_ibm = gm_acc(&d->w, gm_view(&d->w, off, 0), GM_FLOAT,
	    (size_t)d->njoints, "MAT4");
	wbuf_addc(&d->w.acc, '}');
	free(wv);
	return 0;
}

/* The indices of the triangles whose material is in (textured) or k. */
static int
gm_indices(struct gm_doc *d, int k)
{
	const struct mesh	*me = &d->m->mesh;
	size_t			 t, c, used = 0, off = d->w.bin.len;
	int			 a;

	for (t = 0; t < me->ntris; t++) {
		if (k < 0 ? !me->materials[me->mat[t]].textured :
		    me->mat[t] != k)
			continue;
		for (c = 0; c < 3; c++) {
			wbuf_le16(&d->w.bin, (uint16_t)me->tris[3 * t + c]);
			if (k >= 0)
				d->plain_vert[me->tris[3 * t + c]] = 1;
		}
		used++;
	}
	if (used == 0)
		return -1;
	a = gm_acc(&d->w, gm_view(&d->w, off, GM_ELEMENTS), GM_USHORT, 3 * used,
	    "SCALAR");
	wbuf_addc(&d->w.acc, '}');
	return a;
}

/* POSITION, TEXCOORD_0 (the head texture's), the indices. */
static int
gm_write_mesh(struct gm_doc *d)
{
	const struct mesh		*me = &d->m->mesh;
	const struct gltf_model_opts	*o = d->o;
	size_t				 nv = me->nverts, i, k, off;
	struct mesh			 tm;
	int16_t				*q;
	float				 uv[2];
	int				 c;

	if ((q = calloc(nv * 3, sizeof(*q))) == NULL)
		return -1;
	off = d->w.bin.len;
	for (i = 0; i < nv; i++) {
		for (c = 0; c < 3; c++) {
			q[3 * i + c] = gm_q(d, me->pos[3 * i + c] - d->qc[c]);
			wbuf_le16(&d->w.bin, (uint16_t)q[3 * i + c]);
		}
		wbuf_le16(&d->w.bin, 0);
	}
	d->a_pos = gm_acc(&d->w, gm_view(&d->w, off, GM_ARRAY), GM_SHORT, nv,
	    "VEC3");
	gm_minmax(&d->w.acc, q, nv, 3, 0);
	wbuf_addstr(&d->w.acc, ",\"byteOffset\":0}");
	free(q);
	/* Views of vertex attributes: 4-aligned elements, hence a stride. */
	d->w.views.len -= 1;
	wbuf_addstr(&d->w.views, ",\"byteStride\":8}");
	/* The head texture's uv (face_tex.h); "Images": (0, 0) top-left. */
	memset(&tm, 0, sizeof(tm));
	if (mesh_copy(&tm, me) == -1 || face_tex_remap(d->m, &o->box,
	    o->photo_w, o->photo_h, &tm) == -1) {
		mesh_free(&tm);
		return -1;
	}
	off = d->w.bin.len;
	for (i = 0; i < nv; i++) {
		uv[0] = tm.uv[2 * i];
		uv[1] = 1 - tm.uv[2 * i + 1];
		for (c = 0; c < 2; c++)
			wbuf_le16(&d->w.bin, (uint16_t)lrintf(
			    fminf(1, fmaxf(0, uv[c])) * 65535));
	}
	mesh_free(&tm);
	d->a_uv = gm_acc(&d->w, gm_view(&d->w, off, GM_ARRAY), GM_USHORT, nv,
	    "VEC2");
	wbuf_addstr(&d->w.acc, ",\"normalized\":true}");
	d->tex_mat = -1;
	for (k = 0; k < me->nmaterials; k++)
		if (me->materials[k].textured && d->tex_mat < 0)
			d->tex_mat = (int)k;
	d->a_tex = d->tex_mat >= 0 ? gm_indices(d, -1) : -1;
	for (k = 0; k < me->nmaterials; k++)
		d->a_plain[k] = me->materials[k].textured ? -1 :
		    gm_indices(d, (int)k);
	return 0;
}

/*
 * A node's translation and scale that centre m's bounding box on the
 * origin and scale its largest extent to size metres, when size > 0.
 */
static void
gm_transform(struct wbuf *j, const struct mesh *m, double size)
{
	float	lo[3], hi[3], ext = 0, tr[3], s;
	int	k;

	if (!(size > 0))
		return;
	mesh_bounds(m, lo, hi);
	for (k = 0; k < 3; k++)
		ext = fmaxf(ext, hi[k] - lo[k]);
	s = ext > 0 ? (float)(size / ext) : 1.0f;
	for (k = 0; k < 3; k++)
		tr[k] = -s * (lo[k] + hi[k]) / 2;
	wbuf_addstr(j, ",\"translation\":");
	gm_floats(j, tr, 3);
	wbuf_addstr(j, ",\"scale\":");
	gm_floats(j, (float[3]){ s, s, s }, 3);
}

/* The root (scaled to o->size metres when that is > 0). */
static void
gm_root(const struct gm_doc *d, struct wbuf *j)
{
	wbuf_addstr(j, "{\"name\":\"face\",\"children\":[1]");
	gm_transform(j, &d->m->mesh, d->o->size);
	wbuf_addc(j, '}');
}

/* A joint about pivot p: its place relative to its parent, children. */
static void
gm_joint_node(const struct gm_doc *d, struct wbuf *j, int p)
{
	const struct face_model	*m = d->m;
	float			 tr[3];
	int			 q, first = 1, sub = p == d->head;

	wbuf_addstr(j, ",{\"name\":");
	gm_string(j, m->pivot[p].name, sizeof(m->pivot[p].name));
	for (q = 0; q < 3; q++)
		tr[q] = (float)(m->pivot[p].p[q] - (sub || d->head < 0 ? 0 :
		    m->pivot[d->head].p[q]));
	wbuf_addstr(j, ",\"translation\":");
	gm_floats(j, tr, 3);
	for (q = 0; q < (int)m->npivots && sub; q++)
		if (q != p && d->joint[q] > 0) {
			wbuf_addstr(j, first ? ",\"children\":[" : ",");
			wbuf_uint(j, (uint64_t)d->joint[q]);
			first = 0;
		}
	wbuf_addstr(j, first ? "}" : "]}");
}

/*
 * Nodes: 0 the root, 1 the neck (still), 2.. a joint per pivot, the
 * head's first and the eyes its children; then the two skinned meshes'
 * nodes (the skin, root nodes as glTF wants). Without rotations: the
 * root and one node dequantising the mesh.
 */
static void
gm_nodes(const struct gm_doc *d, struct wbuf *j)
{
	const struct face_model	*m = d->m;
	int			 k, p, mn = 1 + d->njoints;
	float			 c[3];

	if (d->njoints == 0) {
		for (k = 0; k < 3; k++)
			c[k] = (float)d->qc[k];
		wbuf_addstr(j, ",\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
		    "\"nodes\":[");
		gm_root(d, j);
		wbuf_addstr(j, ",{\"name\":\"face_mesh\",\"mesh\":0,"
		    "\"translation\":");
		gm_floats(j, c, 3);
		wbuf_addstr(j, ",\"scale\":");
		c[0] = c[1] = c[2] = (float)(1 / d->qs);
		gm_floats(j, c, 3);
		wbuf_addstr(j, d->nplain ? ",\"children\":[2]}" : "}");
		if (d->nplain)
			wbuf_addstr(j, ",{\"name\":\"mouth_mesh\",\"mesh\":1}");
		wbuf_addc(j, ']');
		return;
	}
	wbuf_printf(j, ",\"scene\":0,\"scenes\":[{\"nodes\":[0,%d", mn);
	if (d->nplain)
		wbuf_printf(j, ",%d", mn + 1);
	wbuf_addstr(j, "]}],\"nodes\":[");
	gm_root(d, j);
	wbuf_addstr(j, ",{\"name\":\"neck\",\"children\":[");
	if (d->head >= 0)
		wbuf_uint(j, (uint64_t)d->joint[d->head]);
	for (k = 2; d->head < 0 && k <= d->njoints; k++)
		wbuf_printf(j, "%s%d", k == 2 ? "" : ",", k);
	wbuf_addstr(j, "]}");
	for (k = 2; k <= d->njoints; k++) {
		for (p = 0; p < (int)m->npivots && d->joint[p] != k; p++)
			;
		gm_joint_node(d, j, p);
	}
	wbuf_addstr(j, ",{\"name\":\"face_mesh\",\"mesh\":0,\"skin\":0}");
	if (d->nplain)
		wbuf_addstr(j, ",{\"name\":\"mouth_mesh\",\"mesh\":1,"
		    "\"skin\":0}");
	wbuf_addc(j, ']');
	wbuf_printf(j, ",\"skins\":[{\"inverseBindMatrices\":%d,"
	    "\"skeleton\":1,\"joints\":[", d->a_ibm);
	for (k = 1; k <= d->njoints; k++)
		wbuf_printf(j, "%s%d", k > 1 ? "," : "", k);
	wbuf_addstr(j, "]}]");
}

/* The target's name: fap3_0_256 (FAP, piece), viseme1_PP, expression1_joy. */
static void
gm_target_name(struct wbuf *j, const struct gm_target *t)
{
	wbuf_addc(j, '"');
	if (t->kind == GM_SEGMENT) {
		wbuf_printf(j, "fap%d_", t->n);
		wbuf_float(j, t->lo);
		wbuf_addc(j, '_');
		wbuf_float(j, t->hi);
	} else if (t->kind == GM_VISEME)
		wbuf_printf(j, "viseme%d_%s", t->n, viseme_name(t->n));
	else
		wbuf_printf(j, "expression%d_%s", t->n, gm_expr_name[t->n]);
	wbuf_addc(j, '"');
}

/* One row of the viseme or expression table: {"FAP":value,...}. */
static void
gm_row(struct wbuf *j, const float *row)
{
	int	n, first = 1;

	wbuf_addc(j, '{');
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		if (row[n] == 0)
			continue;
		wbuf_printf(j, "%s\"%d\":", first ? "" : ",", n);
		wbuf_float(j, row[n]);
		first = 0;
	}
	wbuf_addc(j, '}');
}

/* The rotations: FAP, axis (signed), pivot, range, weights, joint. */
static void
gm_rotations(const struct gm_doc *d, struct wbuf *j)
{
	const struct face_model	*m = d->m;
	double			 ax[3];
	int			 n, k, first = 1;

	wbuf_addstr(j, ",\"rotations\":[");
	for (n = 3; n <= FDP_FAP_COUNT; n++) {
		const struct face_model_target	*t = &m->target[n];

		if (t->kind != FACE_MODEL_ROTATE)
			continue;
		for (k = 0; k < 3; k++)
			ax[k] = m->axes[t->axis][k] * t->sign;
		wbuf_printf(j, "%s{\"fap\":%d,\"axis\":", first ? "" : ",", n);
		gm_doubles(j, ax, 3);
		wbuf_addstr(j, ",\"pivot\":");
		gm_doubles(j, m->pivot[t->pivot].p, 3);
		wbuf_addstr(j, ",\"lo\":");
		wbuf_float(j, t->lo);
		wbuf_addstr(j, ",\"hi\":");
		wbuf_float(j, t->hi);
		wbuf_printf(j, ",\"weights\":%d,\"joint\":%d}", d->wacc[n],
		    d->joint[t->pivot]);
		first = 0;
	}
	wbuf_addc(j, ']');
}

/* mesh.extras.livemail: what a player needs beyond the targets. */
static void
gm_extras(const struct gm_doc *d, struct wbuf *j)
{
	static const int		 order[] = { 25, 23, 26, 24, 47, 50, 48,
	    49 };
	const struct face_model		*m = d->m;
	struct gltf_model_camera	 cam;
	struct raster_opts		 ro;
	int				 k;

	wbuf_addstr(j, ",\"livemail\":{\"version\":1,\"quantization\":"
	    "{\"offset\":");
	gm_doubles(j, d->qc, 3);
	wbuf_addstr(j, ",\"scale\":");
	wbuf_float(j, (float)(1 / d->qs));
	wbuf_addstr(j, "},\"visemes\":[");
	for (k = 0; k < FAP_VISEMES; k++) {
		wbuf_addstr(j, k ? "," : "");
		gm_row(j, m->viseme[k]);
	}
	wbuf_addstr(j, "],\"expressions\":[");
	for (k = 0; k < FAP_EXPRESSIONS; k++) {
		wbuf_addstr(j, k ? "," : "");
		gm_row(j, m->expression[k]);
	}
	wbuf_addc(j, ']');
	gm_rotations(d, j);
	wbuf_addstr(j, ",\"order\":[");
	for (k = 0; k < (int)(sizeof(order) / sizeof(order[0])); k++)
		wbuf_printf(j, "%s%d", k ? "," : "", order[k]);
	wbuf_addstr(j, "],\"au\":");
	wbuf_float(j, (float)m->fapu[FDP_UNIT_AU]);
	gltf_model_camera(&m->mesh, &cam);
	wbuf_addstr(j, ",\"camera\":{\"eye\":");
	gm_doubles(j, cam.eye, 3);
	wbuf_addstr(j, ",\"at\":");
	gm_doubles(j, cam.at, 3);
	wbuf_addstr(j, ",\"fovy\":");
	wbuf_float(j, (float)cam.fovy);
	wbuf_addstr(j, ",\"znear\":");
	wbuf_float(j, (float)cam.znear);
	wbuf_addstr(j, ",\"zfar\":");
	wbuf_float(j, (float)cam.zfar);
	raster_opts_defaults(&ro);
	wbuf_addstr(j, "},\"light\":{\"dir\":");
	gm_floats(j, ro.light, 3);
	wbuf_addstr(j, ",\"ambient\":");
	wbuf_float(j, ro.ambient);
	wbuf_addstr(j, ",\"diffuse\":");
	wbuf_float(j, ro.diffuse);
	wbuf_printf(j, "},\"background\":[%d,%d,%d]", d->o->bg[0],
	    d->o->bg[1], d->o->bg[2]);
	/* The photo's lips apart at rest, closed as face_model_deform(). */
	if (m->lipgap > 0 && m->fapu[FDP_UNIT_MNS] > 0) {
		wbuf_addstr(j, ",\"lipgap\":{\"gap\":");
		wbuf_float(j, (float)(m->lipgap / m->fapu[FDP_UNIT_MNS]));
		wbuf_printf(j, ",\"speak\":%d,\"press\":%d}",
		    FACE_MODEL_SPEAK, FACE_MODEL_PRESS);
	}
	wbuf_addc(j, '}');
}

/*
 * A material: the texture (unlit, the photo has its light baked in,
 * unless lit) or a flat colour (alphaMode BLEND when alpha < 1).
 */
static void
gm_material(struct wbuf *j, const struct mesh_material *mt, int lit)
{
	int	k;

	wbuf_addstr(j, "{\"name\":");
	gm_string(j, mt->name, sizeof(mt->name));
	wbuf_addstr(j, ",\"pbrMetallicRoughness\":{");
	if (mt->textured) {
		wbuf_addstr(j, "\"baseColorTexture\":{\"index\":0},"
		    "\"metallicFactor\":0,\"roughnessFactor\":1}");
		if (!lit)
			wbuf_addstr(j, ",\"extensions\":"
			    "{\"KHR_materials_unlit\":{}}");
		wbuf_addc(j, '}');
		return;
	}
	wbuf_addstr(j, "\"baseColorFactor\":[");
	for (k = 0; k < 4; k++) {
		wbuf_addstr(j, k ? "," : "");
		/* pbrMetallicRoughness: each factor in [0, 1]. */
		wbuf_fixed(j, fmin(1, fmax(0, mt->rgba[k])), 6);
	}
	wbuf_addstr(j, "],\"metallicFactor\":0,\"roughnessFactor\":0.7}");
	if (mt->rgba[3] < 1)
		wbuf_addstr(j, ",\"alphaMode\":\"BLEND\"");
	wbuf_addc(j, '}');
}

/* A primitive: the shared attributes, its indices, its targets. */
static void
gm_primitive(const struct gm_doc *d, struct wbuf *j, int idx, int mat,
    int textured, int all)
{
	size_t	i;
	int	first = 1;

	wbuf_printf(j, "{\"attributes\":{\"POSITION\":%d", d->a_pos);
	if (textured)
		wbuf_printf(j, ",\"TEXCOORD_0\":%d", d->a_uv);
	if (d->njoints)
		wbuf_printf(j, ",\"JOINTS_0\":%d,\"WEIGHTS_0\":%d", d->a_jnt,
		    d->a_wgt);
	wbuf_printf(j, "},\"indices\":%d,\"material\":%d,\"targets\":[", idx,
	    mat);
	for (i = 0; i < d->nt; i++)
		if (all || d->in_plain[i]) {
			wbuf_printf(j, "%s{\"POSITION\":%d}", first ? "" : ",",
			    d->a_tgt[i]);
			first = 0;
		}
	wbuf_addstr(j, "]}");
}

/* Mesh 0's or 1's target names (all, or the inner mouth's). */
static void
gm_mesh_tail(const struct gm_doc *d, struct wbuf *j, int all)
{
	size_t	i;
	int	first = 1;

	wbuf_addstr(j, "],\"extras\":{\"targetNames\":[");
	for (i = 0; i < d->nt; i++)
		if (all || d->in_plain[i]) {
			wbuf_addstr(j, first ? "" : ",");
			gm_target_name(j, &d->t[i]);
			first = 0;
		}
	wbuf_addc(j, ']');
	if (all)
		gm_extras(d, j);
	wbuf_addstr(j, "}}");
}

/*
 * Mesh 0, the head (its textured triangles, every target), and mesh 1,
 * the inner mouth (a primitive per plain material, the targets that
 * move it): all primitives of a mesh need the same targets, and this
 * keeps the JSON small. Then materials, texture, image, sampler.
 */
static void
gm_meshes(struct gm_doc *d, struct wbuf *j)
{
	const struct mesh	*me = &d->m->mesh;
	size_t			 i, v;
	int			 k, first = 1, gm = 1;

	for (i = 0; i < d->nt; i++)
		for (v = 0; v < me->nverts && !d->in_plain[i]; v++)
			if (d->plain_vert[v] && gm_moves(d, &d->t[i], v))
				d->in_plain[i] = 1;
	wbuf_addstr(j, ",\"meshes\":[{\"name\":\"face\",\"primitives\":[");
	gm_primitive(d, j, d->a_tex, 0, 1, 1);
	gm_mesh_tail(d, j, 1);
	if (d->nplain) {
		wbuf_addstr(j, ",{\"name\":\"mouth\",\"primitives\":[");
		for (k = 0; k < (int)me->nmaterials; k++)
			if (d->a_plain[k] >= 0) {
				wbuf_addstr(j, first ? "" : ",");
				gm_primitive(d, j, d->a_plain[k], gm++, 0, 0);
				first = 0;
			}
		gm_mesh_tail(d, j, 0);
	}
	wbuf_addstr(j, "],\"materials\":[");
	gm_material(j, &me->materials[d->tex_mat], 0);
	for (k = 0; k < (int)me->nmaterials; k++)
		if (d->a_plain[k] >= 0) {
			wbuf_addc(j, ',');
			gm_material(j, &me->materials[k], 0);
		}
	/* No mipmaps: the 3d render samples the texture bilinearly too. */
	wbuf_printf(j, "],\"textures\":[{\"sampler\":0,\"source\":0}],"
	    "\"images\":[{\"bufferView\":%d,\"mimeType\":\"image/jpeg\"}],"
	    "\"samplers\":[{\"magFilter\":%d,\"minFilter\":%d,\"wrapS\":%d,"
	    "\"wrapT\":%d}]", d->v_img, GM_LINEAR, GM_LINEAR, GM_CLAMP,
	    GM_CLAMP);
}

/* GLB "Header", then the JSON and BIN chunks. */
static int
gm_glb(struct wbuf *j, struct wbuf *bin, uint8_t **out, size_t *outlen)
{
	struct wbuf	b;

	wbuf_fill(j, ' ', (4 - j->len % 4) % 4);
	wbuf_fill(bin, 0, (4 - bin->len % 4) % 4);
	if (wbuf_failed(j) || wbuf_failed(bin) ||
	    12 + 16 + j->len + bin->len > 0xffffffffu)
		return -1;
	wbuf_init(&b);
	wbuf_le32(&b, GM_MAGIC);
	wbuf_le32(&b, 2);
	wbuf_le32(&b, (uint32_t)(12 + 8 + j->len + 8 + bin->len));
	wbuf_le32(&b, (uint32_t)j->len);
	wbuf_le32(&b, GM_CHUNK_JSON);
	wbuf_add(&b, j->data, j->len);
	wbuf_le32(&b, (uint32_t)bin->len);
	wbuf_le32(&b, GM_CHUNK_BIN);
	wbuf_add(&b, bin->data, bin->len);
	return wbuf_finish(&b, out, outlen);
}

/*
 * A document begun: the binary, views and accessors empty, the JSON j
 * opened with its asset (generator, or LiveMail's name) still open.
 */
static void
gm_out_open(struct gm_out *w, struct wbuf *j, const char *generator)
{
	wbuf_init(&w->bin);
	wbuf_init(&w->views);
	wbuf_init(&w->acc);
	wbuf_init(j);
	wbuf_addstr(j, "{\"asset\":{\"version\":\"2.0\",\"generator\":");
	gm_string(j, generator ? generator : "LiveMail " PACKAGE_VERSION, 256);
}

/*
 * The document ended: its accessors, views and the buffer of binlen
 * bytes (the data, without padding) into j, then the GLB in *out.
 */
static int
gm_out_glb(struct gm_out *w, struct wbuf *j, size_t binlen, uint8_t **out,
    size_t *outlen)
{
	wbuf_addstr(j, ",\"accessors\":[");
	wbuf_add(j, w->acc.data, w->acc.len);
	wbuf_addstr(j, "],\"bufferViews\":[");
	wbuf_add(j, w->views.data, w->views.len);
	wbuf_printf(j, "],\"buffers\":[{\"byteLength\":%zu}]}", binlen);
	if (wbuf_failed(&w->acc) || wbuf_failed(&w->views))
		return -1;
	return gm_glb(j, &w->bin, out, outlen);
}

static void
gm_out_free(struct gm_out *w)
{
	wbuf_free(&w->bin);
	wbuf_free(&w->views);
	wbuf_free(&w->acc);
}

static void
gm_free(struct gm_doc *d)
{
	size_t	i;

	for (i = 0; i < d->nt; i++)
		free(d->t[i].d);
	free(d->t);
	free(d->a_tgt);
	free(d->plain_vert);
	free(d->in_plain);
	gm_out_free(&d->w);
}

/* The BIN and the accessors: mesh, skin, targets, image. */
static int
gm_build(struct gm_doc *d)
{
	size_t	off, k;

	gm_joints(d);
	if (gm_targets(d) == -1 ||
	    (d->a_tgt = calloc(d->nt + 1, sizeof(int))) == NULL ||
	    (d->in_plain = calloc(d->nt + 1, 1)) == NULL ||
	    (d->plain_vert = calloc(d->m->mesh.nverts, 1)) == NULL)
		return -1;
	gm_quant(d);
	if (gm_write_mesh(d) == -1 || d->a_tex < 0 ||
	    (d->njoints && gm_write_skin(d) == -1))
		return -1;
	for (k = 0; k < d->m->mesh.nmaterials; k++)
		d->nplain += d->a_plain[k] >= 0;
	gm_write_targets(d);
	off = d->w.bin.len;
	wbuf_add(&d->w.bin, d->o->jpeg, d->o->jpeglen);
	d->v_img = gm_view(&d->w, off, 0);
	return 0;
}

int
gltf_model_write(const struct face_model *m, const struct gltf_model_opts *o,
    uint8_t **out, size_t *outlen, char *err, size_t errlen)
{
	struct gm_doc	 d;
	struct wbuf	 j;
	int		 rv = -1;

	*out = NULL;
	*outlen = 0;
	if (mesh_check(&m->mesh, err, errlen) == -1)
		return -1;
	if (m->mesh.nverts > 65535 || o->jpeg == NULL || o->jpeglen < 4 ||
	    o->box.w <= 0 || o->box.h <= 0 || o->photo_w <= 0 ||
	    o->photo_h <= 0 || !(o->size >= 0) || !isfinite(o->size)) {
		snprintf(err, errlen, "gltf: more than 65535 vertices, no "
		    "texture or a bad size");
		return -1;
	}
	memset(&d, 0, sizeof(d));
	d.m = m;
	d.o = o;
	gm_out_open(&d.w, &j, o->generator);
	if (gm_build(&d) == -1)
		goto out;
	wbuf_addstr(&j, "},\"extensionsUsed\":[\"KHR_materials_unlit\","
	    "\"KHR_mesh_quantization\"],\"extensionsRequired\":"
	    "[\"KHR_mesh_quantization\"]");
	gm_nodes(&d, &j);
	gm_meshes(&d, &j);
	/* The buffer's byteLength is the data, without the JPEG's padding. */
	if (gm_out_glb(&d.w, &j, d.w.bin.len - (4 - o->jpeglen % 4) % 4,
	    out, outlen) == -1)
		goto out;
	rv = 0;
out:
	if (rv == -1)
		snprintf(err, errlen, "gltf: no textured triangle, out of "
		    "memory or too large");
	wbuf_free(&j);
	gm_free(&d);
	return rv;
}

/* A plain mesh being written (gltf_model_write_mesh()). */
struct gm_plain {
	const struct mesh			*m;
	const struct gltf_model_mesh_opts	*o;
	struct gm_out				 w;
	size_t		used[MESH_MAX_MATERIALS];	/* triangles */
	int		gmat[MESH_MAX_MATERIALS];	/* glTF's, or -1 */
	int		idx[MESH_MAX_MATERIALS];	/* its indices */
	int		textured, ushort, v_img;
	size_t		binlen;		/* without the padding */
};

/* The materials triangles use, and whether the PNG a texture needs is. */
static int
gm_plain_plan(struct gm_plain *d, char *err, size_t errlen)
{
	static const uint8_t	 pngsig[8] = {
		0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'
	};
	const struct mesh	*m = d->m;
	size_t			 i, t;
	int			 ngmat = 0;

	for (t = 0; t < m->ntris; t++)
		d->used[m->mat[t]]++;
	for (i = 0; i < m->nmaterials; i++) {
		d->gmat[i] = -1;
		if (d->used[i] == 0)
			continue;
		d->gmat[i] = ngmat++;
		if (m->materials[i].textured)
			d->textured = 1;
	}
	if (d->textured && (d->o->png == NULL || d->o->pnglen <
	    sizeof(pngsig) || memcmp(d->o->png, pngsig, sizeof(pngsig)) != 0)) {
		snprintf(err, errlen, "gltf: a textured material needs the "
		    "texture as PNG");
		return -1;
	}
	if (d->textured && d->o->pnglen > WBUF_MAX / 2) {
		snprintf(err, errlen, "gltf: texture too large");
		return -1;
	}
	/*
	 * "Meshes": indices must not hold the type's largest value (65535
	 * for UNSIGNED_SHORT, kept for primitive restart).
	 */
	d->ushort = m->nverts <= 65535;
	return 0;
}

/* Area-weighted vertex normals; (0, 0, 1) where the faces cancel out. */
static int
gm_normals(const struct mesh *m, struct wbuf *bin)
{
	double		*acc, e1[3], e2[3], n[3], len, *v;
	const float	*a, *b, *c;
	size_t		 i, t;
	int		 k;

	if ((acc = calloc(m->nverts * 3, sizeof(*acc))) == NULL)
		return -1;
	for (t = 0; t < m->ntris; t++) {
		a = m->pos + 3 * m->tris[3 * t];
		b = m->pos + 3 * m->tris[3 * t + 1];
		c = m->pos + 3 * m->tris[3 * t + 2];
		for (k = 0; k < 3; k++) {
			e1[k] = (double)b[k] - a[k];
			e2[k] = (double)c[k] - a[k];
		}
		n[0] = e1[1] * e2[2] - e1[2] * e2[1];
		n[1] = e1[2] * e2[0] - e1[0] * e2[2];
		n[2] = e1[0] * e2[1] - e1[1] * e2[0];
		for (i = 0; i < 3; i++)
			for (k = 0; k < 3; k++)
				acc[3 * m->tris[3 * t + i] + k] += n[k];
	}
	for (i = 0; i < m->nverts; i++) {
		v = acc + 3 * i;
		len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
		if (!(len > 1e-12)) {
			v[0] = v[1] = 0;
			v[2] = len = 1;
		}
		for (k = 0; k < 3; k++)
			wbuf_lef32(bin, (float)(v[k] / len));
	}
	free(acc);
	return 0;
}

/*
 * BIN and accessors: 0 POSITION, 1 NORMAL, [2 TEXCOORD_0 with v flipped
 * to glTF's top-left origin], the indices of each material used (one
 * view), the PNG; views 0, 1, [2], then indices and image.
 */
static int
gm_plain_bin(struct gm_plain *d)
{
	const struct mesh	*m = d->m;
	struct gm_out		*w = &d->w;
	size_t			 i, t, off, ioff[MESH_MAX_MATERIALS];
	float			 lo[3], hi[3], f;
	int			 k, v;

	for (i = 0; i < 3 * m->nverts; i++)
		wbuf_lef32(&w->bin, m->pos[i]);
	mesh_bounds(m, lo, hi);
	gm_acc(w, gm_view(w, 0, GM_ARRAY), GM_FLOAT, m->nverts, "VEC3");
	wbuf_addstr(&w->acc, ",\"min\":");
	gm_floats(&w->acc, lo, 3);
	wbuf_addstr(&w->acc, ",\"max\":");
	gm_floats(&w->acc, hi, 3);
	wbuf_addc(&w->acc, '}');
	off = w->bin.len;
	if (gm_normals(m, &w->bin) == -1)
		return -1;
	gm_acc(w, gm_view(w, off, GM_ARRAY), GM_FLOAT, m->nverts, "VEC3");
	wbuf_addc(&w->acc, '}');
	if (d->textured) {
		lo[0] = lo[1] = INFINITY;
		hi[0] = hi[1] = -INFINITY;
		off = w->bin.len;
		for (i = 0; i < m->nverts; i++)
			for (k = 0; k < 2; k++) {
				/* "Images": uv (0, 0) is the top-left. */
				f = k == 0 ? m->uv[2 * i] :
				    1.0f - m->uv[2 * i + 1];
				wbuf_lef32(&w->bin, f);
				lo[k] = fminf(lo[k], f);
				hi[k] = fmaxf(hi[k], f);
			}
		gm_acc(w, gm_view(w, off, GM_ARRAY), GM_FLOAT, m->nverts,
		    "VEC2");
		wbuf_addstr(&w->acc, ",\"min\":");
		gm_floats(&w->acc, lo, 2);
		wbuf_addstr(&w->acc, ",\"max\":");
		gm_floats(&w->acc, hi, 2);
		wbuf_addc(&w->acc, '}');
	}
	off = w->bin.len;
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		ioff[i] = w->bin.len - off;
		for (t = 0; t < m->ntris; t++)
			for (k = 0; k < 3 && m->mat[t] == i; k++)
				if (d->ushort)
					wbuf_le16(&w->bin,
					    (uint16_t)m->tris[3 * t + k]);
				else
					wbuf_le32(&w->bin, m->tris[3 * t + k]);
		wbuf_fill(&w->bin, 0, (4 - w->bin.len % 4) % 4);
	}
	d->binlen = w->bin.len;
	v = gm_view(w, off, GM_ELEMENTS);
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		d->idx[i] = gm_acc(w, v, d->ushort ? GM_USHORT : GM_UINT,
		    3 * d->used[i], "SCALAR");
		wbuf_printf(&w->acc, ",\"byteOffset\":%zu}", ioff[i]);
	}
	if (d->textured) {
		off = w->bin.len;
		wbuf_add(&w->bin, d->o->png, d->o->pnglen);
		d->binlen = w->bin.len;
		d->v_img = gm_view(w, off, 0);
	}
	return 0;
}

/* Node, mesh (a primitive per material used), materials, texture. */
static void
gm_plain_json(const struct gm_plain *d, struct wbuf *j, const char *name)
{
	const struct mesh	*m = d->m;
	size_t			 i;
	int			 first = 1;

	wbuf_addstr(j, ",\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
	    "\"nodes\":[{\"name\":");
	gm_string(j, name, 256);
	wbuf_addstr(j, ",\"mesh\":0");
	gm_transform(j, m, d->o->size);
	wbuf_addstr(j, "}],\"meshes\":[{\"name\":");
	gm_string(j, name, 256);
	wbuf_addstr(j, ",\"primitives\":[");
	for (i = 0; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		wbuf_printf(j, "%s{\"attributes\":{\"POSITION\":0,"
		    "\"NORMAL\":1%s},\"indices\":%d,\"material\":%d,"
		    "\"mode\":4}", first ? "" : ",", m->materials[i].textured ?
		    ",\"TEXCOORD_0\":2" : "", d->idx[i], d->gmat[i]);
		first = 0;
	}
	wbuf_addstr(j, "]}],\"materials\":[");
	for (i = 0, first = 1; i < m->nmaterials; i++) {
		if (d->used[i] == 0)
			continue;
		wbuf_addstr(j, first ? "" : ",");
		gm_material(j, &m->materials[i], d->o->lit);
		first = 0;
	}
	wbuf_addc(j, ']');
	/* Clamped: the photo's border must not wrap round. */
	if (d->textured)
		wbuf_printf(j, ",\"textures\":[{\"sampler\":0,\"source\":0}],"
		    "\"images\":[{\"bufferView\":%d,"
		    "\"mimeType\":\"image/png\"}],\"samplers\":[{"
		    "\"magFilter\":%d,\"minFilter\":%d,"
		    "\"wrapS\":%d,\"wrapT\":%d}]", d->v_img, GM_LINEAR,
		    GM_LINEAR_MIPMAP, GM_CLAMP, GM_CLAMP);
}

int
gltf_model_write_mesh(const struct mesh *m,
    const struct gltf_model_mesh_opts *o, uint8_t **out, size_t *outlen,
    char *err, size_t errlen)
{
	struct gltf_model_mesh_opts	 def;
	struct gm_plain			 d;
	struct wbuf			 j;
	int				 rv = -1;

	*out = NULL;
	*outlen = 0;
	if (o == NULL) {
		memset(&def, 0, sizeof(def));
		o = &def;
	}
	if (mesh_check(m, err, errlen) == -1)
		return -1;
	if (!(o->size >= 0) || !isfinite(o->size)) {
		snprintf(err, errlen, "gltf: bad size");
		return -1;
	}
	memset(&d, 0, sizeof(d));
	d.m = m;
	d.o = o;
	if (gm_plain_plan(&d, err, errlen) == -1)
		return -1;
	gm_out_open(&d.w, &j, o->generator);
	if (gm_plain_bin(&d) == -1)
		goto out;
	wbuf_addc(&j, '}');
	if (d.textured && !o->lit)
		wbuf_addstr(&j, ",\"extensionsUsed\":"
		    "[\"KHR_materials_unlit\"]");
	gm_plain_json(&d, &j, o->name ? o->name : "face");
	if (gm_out_glb(&d.w, &j, d.binlen, out, outlen) == -1)
		goto out;
	rv = 0;
out:
	if (rv == -1)
		snprintf(err, errlen, "gltf: out of memory or too large");
	wbuf_free(&j);
	gm_out_free(&d.w);
	return rv;
}
