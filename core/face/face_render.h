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
 * The three ways to show a character (issue 3 item 6): "photo" (the face
 * over its own photo, with a clean plate behind it), "face" (the model
 * alone on transparency, in the photo's camera) and "3d" (lit, on a plain
 * background, through a perspective camera).
 */

#ifndef LM_FACE_RENDER_H
#define LM_FACE_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "image.h"
#include "mesh.h"
#include "face_mouth.h"
#include "face_warp.h"
#include "raster.h"

enum face_render_mode {
	FACE_RENDER_PHOTO,
	FACE_RENDER_FACE,
	FACE_RENDER_3D
};

/*
 * Output size and framing. w and h 0 mean the photo's own size. When
 * the output's aspect differs from the photo's, photo and face modes
 * keep the aspect and either letterbox (the whole photo shows, bars of bg
 * in photo mode, transparent in face mode) or crop (the output is filled
 * and the photo's overflow cut, centred); 3d mode frames the head for any
 * aspect. bg is the 3d background and the photo-mode bars.
 */
struct face_render_opts {
	enum face_render_mode	 mode;
	int			 w, h;
	enum raster_fit		 fit;
	uint8_t			 bg[3];
};

/* A run of pixels x0..x1-1 of row y. */
struct face_render_span {
	int	y, x0, x1;
};

/*
 * A renderer for one character at one output size: the cameras, the
 * frame, the photo prefiltered for the output scale and, for photo mode,
 * the clean plate. neutral and photo are borrowed and must outlive it.
 * Frames are left in t.color (RGBA, w x h); t.covered says where the
 * model is. Not shared between threads.
 */
struct face_render {
	struct face_render_opts	 o;
	const struct mesh	*neutral;
	const struct image	*photo;
	struct raster_camera	 cam;		/* ortho, photo framing */
	struct raster_camera	 cam3d;		/* perspective, the head */
	struct raster_target	 t;
	struct image		 tex;		/* photo shrunk, when smaller */
	const struct image	*texp;		/* tex or photo */
	int			 plated;
	struct image		 backdrop;	/* photo framed in the output */
	struct image		 plate;		/* backdrop, face filled in */
	uint8_t			*region;	/* neutral face, holes filled */
	int			 rx0, ry0, rx1, ry1;	/* its bounds */
	struct face_render_span	*spans;		/* the band by its outline */
	size_t			 nspans;
	uint16_t		*dist;		/* per-frame work space */
	int			 margin, feather;	/* pixels */
	struct face_warp	 warp;		/* the photo around the face */
	struct face_mouth	 mouth;		/* the inner mouth's shading */
	int			 wx0, wy0, wx1, wy1;	/* where it reaches */
};

/* Defaults: photo mode, the photo's size, letterbox, grey background. */
void	face_render_opts_defaults(struct face_render_opts *o);

/* "photo", "face" or "3d" to a mode; -1 for anything else. */
int	face_render_mode_parse(const char *name);

/*
 * Set fr up for neutral (the adapted mesh in photo space: x right and y
 * up in pixels, z toward the viewer, uv its projection) and the photo it
 * was adapted to (1, 3 or 4 channels). In photo mode this also builds the
 * plate. Returns -1 with a reason in err.
 */
int	face_render_init(struct face_render *fr,
	    const struct face_render_opts *o, const struct mesh *neutral,
	    const struct image *photo, char *err, size_t errlen);

/*
 * Build the clean plate once (later calls return at once): the photo
 * with the neutral face's area, its holes (the mouth) and a margin of
 * about 3 % of the face filled by a membrane (Laplace) interpolation of
 * its border, computed by pull-push with relaxation at each level. A
 * frame shows the plate only where the current face uncovers what the
 * neutral face covered (and within the margin of that), so the neutral
 * frame reproduces the photo and a moved jaw or cheek uncovers smooth
 * colour, never the photo's own features. Around the face, the photo
 * follows the face's border (face_warp.h): what the moved face leaves
 * or covers near its outline shows the photo displaced with it, fading
 * out a band away, so hair, neck and background never tear or smear.
 */
int	face_render_plate(struct face_render *fr, char *err, size_t errlen);

/*
 * Render cur (the current deformed mesh: same vertices and triangles as
 * neutral, uv unchanged) in one mode. The result is in fr->t.color.
 */
int	face_render_photo(struct face_render *fr, const struct mesh *cur,
	    char *err, size_t errlen);
int	face_render_face(struct face_render *fr, const struct mesh *cur,
	    char *err, size_t errlen);
int	face_render_3d(struct face_render *fr, const struct mesh *cur,
	    char *err, size_t errlen);
/* Render cur in the mode fr was set up with. */
int	face_render_frame(struct face_render *fr, const struct mesh *cur,
	    char *err, size_t errlen);

void	face_render_free(struct face_render *fr);

#endif
