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
 * A software rasteriser: z-buffer, perspective-correct bilinear texture
 * mapping, homogeneous clipping, back-face culling and Lambert lighting,
 * drawing a struct mesh into an RGBA target with a coverage map.
 */

#ifndef LM_RASTER_H
#define LM_RASTER_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"
#include "mesh.h"

/*
 * What raster_draw() draws into. color is RGBA; depth holds the NDC z of
 * the nearest surface so far (smaller is nearer, +inf when clear);
 * covered is 0 where no triangle was drawn and 1 + the material index of
 * the triangle seen there otherwise. The scratch space is grown by
 * raster_draw() and reused, so drawing allocates nothing per frame.
 */
struct raster_target {
	struct image	 color;
	float		*depth;
	uint8_t		*covered;
	void		*scratch;
	size_t		 scratch_len;
};

/*
 * How an orthographic camera maps a rectangle of another aspect ratio
 * onto the output: LETTERBOX shows all of it with bars on two sides,
 * CROP fills the output and cuts the overflow, both centred.
 */
enum raster_fit {
	RASTER_FIT_LETTERBOX,
	RASTER_FIT_CROP
};

/*
 * World to clip space (row-major, clip = m * (x y z 1), OpenGL
 * conventions: NDC x right, y up, z in -1..1 from near to far) for an
 * output of w x h pixels. Screen pixel (0, 0) is the top-left corner and
 * pixel centres lie at half-integers. For orthographic cameras scale,
 * ox and oy say where the rectangle landed: output x = (x - x0) * scale
 * + ox, output y = (y0 + rh - y) * scale + oy.
 */
struct raster_camera {
	double	m[16];
	int	w, h;
	int	perspective;
	double	scale, ox, oy;
};

/* Flags of struct raster_opts. */
#define RASTER_CULL_BACK	0x01	/* skip triangles seen from behind */
#define RASTER_LIGHT		0x02	/* Lambert + ambient, vertex normals */
#define RASTER_NO_DEPTH		0x04	/* no depth test nor depth writes */

/*
 * How to draw a mesh. Materials with textured set sample tex (1, 3 or
 * 4 channels; the texture's alpha is ignored) with bilinear filtering
 * and clamp-to-edge; the others use their rgba, which mesh.h defines as
 * linear and which is converted to sRGB here. A mesh without materials
 * is textured when tex is given, light grey otherwise. light points
 * toward the light in world space; the intensity at a vertex is ambient +
 * diffuse * max(0, n . light), interpolated across the triangle
 * (perspective-correct) and clamped to 0..1 per pixel.
 */
struct raster_opts {
	const struct image	*tex;
	int			 flags;
	float			 light[3];
	float			 ambient, diffuse;
};

/* Allocate a w x h target (cleared to transparent black); -1 on failure. */
int	raster_target_init(struct raster_target *t, int w, int h);
void	raster_target_free(struct raster_target *t);
/* Fill the colour with rgba and reset depth and coverage. */
void	raster_target_clear(struct raster_target *t, const uint8_t rgba[4]);
/* Reset depth and coverage only, keeping a backdrop already in color. */
void	raster_target_clear_depth(struct raster_target *t);

/*
 * An orthographic camera looking down -z at the rectangle x0..x0+rw,
 * y0..y0+rh of the plane (y up), fitted into w x h output pixels as fit
 * says. Depth covers z = -2^20..2^20. With the photo's rectangle
 * (0, 0, photo_w, photo_h) and the photo's size, photo pixel centres map
 * onto output pixel centres: a mesh in photo space reproduces the photo.
 * Returns -1 for an empty rectangle or output.
 */
int	raster_camera_ortho(struct raster_camera *c, double x0, double y0,
	    double rw, double rh, int w, int h, enum raster_fit fit);

/*
 * A perspective camera at eye looking at at, with up roughly upward,
 * fovy degrees of vertical field of view, for w x h output pixels,
 * clipping at znear (> 0) and depth scaled to zfar. Returns -1 when the
 * parameters are degenerate.
 */
int	raster_camera_look_at(struct raster_camera *c, const double eye[3],
	    const double at[3], const double up[3], double fovy, int w, int h,
	    double znear, double zfar);

/*
 * Project world point p to output pixel coordinates (out[0], out[1],
 * continuous, top-left origin) and NDC depth out[2]. Returns -1 when the
 * point lies behind the near plane.
 */
int	raster_camera_project(const struct raster_camera *c, const double p[3],
	    double out[3]);

/* Default options: no texture, back faces culled, no lighting. */
void	raster_opts_defaults(struct raster_opts *o);

/*
 * Per-vertex unit normals of m (3 * nverts floats into n): the
 * area-weighted mean of the normals of the triangles around each vertex,
 * counter-clockwise triangles facing +z giving +z.
 */
void	raster_normals(const struct mesh *m, float *n);

/*
 * Draw m through camera c into t, whose size must be the camera's.
 * Coverage follows the top-left rule at pixel centres with 8 bits of
 * sub-pixel precision, so triangles sharing an edge leave neither gaps
 * nor pixels drawn twice. Triangles crossing the near plane are clipped,
 * not dropped. Returns -1 with a reason in err for a malformed mesh
 * (index or material out of range) or texture, or on allocation failure.
 */
int	raster_draw(struct raster_target *t, const struct raster_camera *c,
	    const struct mesh *m, const struct raster_opts *o, char *err,
	    size_t errlen);

#endif
