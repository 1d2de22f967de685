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
 * face_tex.c (the head's box, its uv, the fill) and gltf_model.c (the
 * GLB it writes; gltf_validator.sh and web_player.sh check the rest
 * with the Khronos validator and a WebGL player).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face_adapt.h"
#include "face_model.h"
#include "face_tex.h"
#include "file.h"
#include "gltf_model.h"
#include "image.h"
#include "tap.h"

#define T_W	256
#define T_H	256

/* The generic head adapted to the astronaut's mask (a 256x256 photo). */
static struct face_model	generic;

/* A photo of two colours: left half red, right half blue. */
static void
t_photo(struct image *im)
{
	int	x, y;

	if (image_alloc(im, T_W, T_H, 3) == -1)
		abort();
	for (y = 0; y < T_H; y++)
		for (x = 0; x < T_W; x++) {
			uint8_t	*p = im->px + (size_t)y * im->stride + 3 * x;

			p[0] = x < T_W / 2 ? 200 : 10;
			p[1] = 40;
			p[2] = x < T_W / 2 ? 10 : 200;
		}
}

static void
t_box(void)
{
	struct face_tex_box	b = { 0, 0, 0, 0 };
	const struct mesh	*m = &generic.mesh;
	float			 uv[2], lo = 1, hi = 0;
	size_t			 i;
	int			 inside = 1;
	struct mesh		 cur;
	int			 r = face_tex_box(&generic, T_W, T_H, &b);

	tap_ok(r == 0 && b.w > 0 && b.h > 0 &&
	    b.x0 >= 0 && b.y0 >= 0 && b.x0 + b.w <= T_W &&
	    b.y0 + b.h <= T_H, "the box %dx%d at %d,%d is in the photo", b.w,
	    b.h, b.x0, b.y0);
	memset(&cur, 0, sizeof(cur));
	if (mesh_copy(&cur, m) == -1 ||
	    face_tex_remap(&generic, &b, T_W, T_H, &cur) == -1)
		abort();
	for (i = 0; i < m->ntris * 3; i++) {
		if (!m->materials[m->mat[i / 3]].textured)
			continue;
		uv[0] = cur.uv[2 * cur.tris[i]];
		uv[1] = cur.uv[2 * cur.tris[i] + 1];
		lo = fminf(lo, fminf(uv[0], uv[1]));
		hi = fmaxf(hi, fmaxf(uv[0], uv[1]));
		/* Beyond the box only where it meets the photo's edge. */
		inside &= (uv[0] >= 0 || b.x0 == 0) &&
		    (uv[0] <= 1 || b.x0 + b.w == T_W) &&
		    (uv[1] >= 0 || b.y0 + b.h == T_H) &&
		    (uv[1] <= 1 || b.y0 == 0);
	}
	tap_ok(inside, "every textured vertex maps inside it or past the "
	    "photo's edge (uv %.3f to %.3f)", lo, hi);
	mesh_free(&cur);
	uv[0] = (float)b.x0 / T_W;
	uv[1] = 1 - (float)b.y0 / T_H;
	face_tex_uv(&b, T_W, T_H, uv, uv);
	tap_ok(fabsf(uv[0]) < 1e-6 && fabsf(uv[1] - 1) < 1e-6,
	    "its top-left corner is uv (0, 1)");
	tap_ok(face_tex_box(&generic, 0, T_H, &b) == -1,
	    "no box for an empty photo");
}

/* The fill: what the photo shows stays, the rest comes from it. */
static void
t_fill(struct image *tex, struct face_tex_box *b)
{
	struct image	photo;
	char		err[256];
	int		x, y, same = 0, n = 0, mixed = 0;

	t_photo(&photo);
	x = face_tex_make(&generic, &photo, tex, b, err, sizeof(err));
	tap_ok(x == 0 && tex->w == b->w && tex->h == b->h,
	    "face_tex_make: %dx%d", tex->w, tex->h);
	for (y = 0; y < tex->h; y++)
		for (x = 0; x < tex->w; x++) {
			const uint8_t	*t = tex->px + (size_t)y * tex->stride +
			    3 * x;
			const uint8_t	*p = photo.px + (size_t)(b->y0 + y) *
			    photo.stride + 3 * (size_t)(b->x0 + x);

			n++;
			same += memcmp(t, p, 3) == 0;
			mixed += t[0] > 10 && t[0] < 200 && t[1] == 40;
		}
	tap_ok(same > n / 4 && same < n, "%d of %d texels are the photo's, "
	    "the rest filled", same, n);
	tap_ok(mixed > 0, "the fill blends the two sides (%d texels)", mixed);
	image_free(&photo);
	image_free(tex);
	memset(&photo, 0, sizeof(photo));
	photo.w = T_W;
	tap_ok(face_tex_make(&generic, &photo, tex, b, err,
	    sizeof(err)) == -1, "no photo: refused (%s)", err);
}

static uint32_t
t_le32(const uint8_t *p)
{
	return p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[3] << 24;
}

static void
t_glb(void)
{
	static const uint8_t	 jpeg[8] = { 0xff, 0xd8, 0xff, 0xe0, 0, 0,
	    0xff, 0xd9 };
	struct gltf_model_opts	 o;
	uint8_t			*out = NULL, *out2 = NULL;
	size_t			 len = 0, len2 = 0;
	char			 err[256], *json;
	uint32_t		 jl;

	memset(&o, 0, sizeof(o));
	o.jpeg = jpeg;
	o.jpeglen = sizeof(jpeg);
	o.photo_w = T_W;
	o.photo_h = T_H;
	o.size = 0.2;
	face_tex_box(&generic, T_W, T_H, &o.box);
	jl = (uint32_t)gltf_model_write(&generic, &o, &out, &len, err,
	    sizeof(err));
	tap_ok(jl == 0, "gltf_model_write: %zu bytes", len);
	tap_ok(len > 28 && t_le32(out) == 0x46546c67 && t_le32(out + 4) == 2 &&
	    t_le32(out + 8) == len && len % 4 == 0, "a GLB header, its length");
	jl = t_le32(out + 12);
	tap_ok(jl % 4 == 0 && 20 + jl + 8 <= len &&
	    t_le32(out + 16) == 0x4e4f534a &&
	    t_le32(out + 24 + jl) == 0x004e4942, "a JSON then a BIN chunk");
	if ((json = malloc(jl + 1)) == NULL)
		abort();
	memcpy(json, out + 20, jl);
	json[jl] = '\0';
	tap_ok(strstr(json, "\"extensionsRequired\":[\"KHR_mesh_quantization"
	    "\"]") != NULL, "KHR_mesh_quantization required");
	tap_ok(strstr(json, "\"viseme14_") != NULL &&
	    strstr(json, "\"expression6_surprise\"") != NULL &&
	    strstr(json, "\"fap3_0_256\"") != NULL &&
	    strstr(json, "\"fap4_-1024_1024\"") != NULL,
	    "targets: visemes, expressions, pieces (open_jaw's first, "
	    "lower_t_midlip's line through 0)");
	tap_ok(strstr(json, "\"skins\":[{") != NULL &&
	    strstr(json, "\"name\":\"head\"") != NULL, "a skin, a head joint");
	tap_ok(memmem(out, len, jpeg, sizeof(jpeg)) != NULL,
	    "the JPEG is in the BIN");
	free(json);
	gltf_model_write(&generic, &o, &out2, &len2, err, sizeof(err));
	tap_ok(len2 == len && memcmp(out, out2, len) == 0,
	    "the same model gives the same bytes");
	free(out);
	free(out2);
	o.jpeg = NULL;
	tap_ok(gltf_model_write(&generic, &o, &out, &len, err,
	    sizeof(err)) == -1 && out == NULL, "no texture: refused (%s)", err);
	o.jpeg = jpeg;
	o.box.w = 0;
	tap_ok(gltf_model_write(&generic, &o, &out, &len, err,
	    sizeof(err)) == -1, "an empty box: refused");
}

int
main(void)
{
	const char		*dir = getenv("LM_DATADIR");
	char			 path[1024], err[256];
	struct image		 tex;
	struct face_tex_box	 b;

	const char		*src = getenv("top_srcdir");
	struct face_model	 head;
	struct mask		 mask;
	char			*mt;
	size_t			 ml;

	snprintf(path, sizeof(path), "%s/head.lmm", dir ? dir : "data");
	if (face_model_load(path, &head, err, sizeof(err)) == -1) {
		tap_ok(0, "load %s", path);
		tap_diag("%s", err);
		return tap_done();
	}
	snprintf(path, sizeof(path), "%s/tests/data/photo/astronaut-256.mask",
	    src ? src : ".");
	if (file_read(path, 65536, &mt, &ml, err, sizeof(err)) == -1 ||
	    mask_parse(mt, ml, &mask, err, sizeof(err)) == -1 ||
	    face_adapt(&head, &mask, T_W, T_H, &generic, err,
	    sizeof(err)) != 0) {
		tap_ok(0, "adapt the head to %s", path);
		tap_diag("%s", err);
		return tap_done();
	}
	free(mt);
	face_model_free(&head);
	t_box();
	t_fill(&tex, &b);
	t_glb();
	face_model_free(&generic);
	return tap_done();
}
