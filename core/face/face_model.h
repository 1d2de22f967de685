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
 * The face model (livemail-model(5)): a head mesh with its feature
 * points, FAP units and MPEG-4 style face animation tables, and the
 * player that deforms it for one frame of FAPs (the paper's section 5).
 */

#ifndef LM_FACE_MODEL_H
#define LM_FACE_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "fap.h"
#include "fdp.h"
#include "mesh.h"

#define FACE_MODEL_MAX_BYTES	(16 * 1024 * 1024)	/* a .lmm at most */
#define FACE_MODEL_MAX_LINE	1024
#define FACE_MODEL_MAX_VERTS	65536
#define FACE_MODEL_MAX_TRIS	131072
#define FACE_MODEL_MAX_KEYS	17	/* segment borders of one FAP */
#define FACE_MODEL_MAX_PIVOTS	8
#define FACE_MODEL_MAX_ENTRIES	(4 * 1024 * 1024) /* d and w lines */
#define FACE_MODEL_NAME		32
#define FACE_MODEL_PRESS	40	/* MNS: a press that shuts a lipgap */
#define FACE_MODEL_SPEAK	300	/* MNS: a jaw that leaves it open */
#define FACE_MODEL_MAX_LIPGAP	4096	/* model units */

enum face_model_kind {
	FACE_MODEL_NONE,	/* the model does not show this FAP */
	FACE_MODEL_MORPH,	/* piecewise-linear vertex displacements */
	FACE_MODEL_ROTATE	/* rotation about a pivot, weighted */
};

/*
 * One FAP's table. A MORPH holds, for each segment border key[k], the
 * displacement of each listed vertex at that FAP value in the face's
 * own axes and in multiples of the FAP's unit (the file gives slopes
 * per segment; the parser sums them from 0). A ROTATE turns the listed
 * vertices about a pivot by value * AU * weight radians.
 */
struct face_model_target {
	enum face_model_kind	 kind;
	size_t			 n;		/* vertices moved */
	uint32_t		*vert;		/* n vertex indices */
	size_t			 nkeys;		/* MORPH: borders, ascending */
	float			 key[FACE_MODEL_MAX_KEYS];
	double			*disp;		/* MORPH: nkeys * n * 3 */
	float			*scaled;	/* MORPH: disp in model units */
	float			*weight;	/* ROTATE: n weights */
	int			 axis;		/* ROTATE: 0 x, 1 y, 2 z */
	int			 sign;		/* ROTATE: +1 or -1 */
	int			 pivot;		/* ROTATE: index into pivots */
	float			 lo, hi;	/* ROTATE: value clamped */
};

struct face_model_pivot {
	char	name[FACE_MODEL_NAME];
	double	p[3];
};

struct face_model {
	char			 name[FACE_MODEL_NAME];
	struct mesh		 mesh;		/* the neutral face */
	/*
	 * Per vertex, the model point (x, y) whose projection gives the
	 * vertex its texture coordinate when adapted to a photo: the
	 * vertex itself, or for the back of the head a point on the rim.
	 */
	float			*anchor;	/* 2 * nverts */
	int			 fdp[FDP_COUNT];	/* vertex, or -1 */
	size_t			 npivots;
	struct face_model_pivot	 pivot[FACE_MODEL_MAX_PIVOTS];
	struct face_model_target target[FDP_FAP_COUNT + 1];	/* [3..68] */
	/* Low-level FAP values of each viseme and expression at full. */
	float			 viseme[FAP_VISEMES][FDP_FAP_COUNT + 1];
	float			 expression[FAP_EXPRESSIONS][FDP_FAP_COUNT + 1];
	/*
	 * The photo's own lip opening at rest (a smile showing its teeth),
	 * in model units, 0 for a shut mouth ("lipgap" in livemail-model(5)):
	 * face_model_deform() closes it as far as the FAPs press the lips.
	 */
	float			 lipgap;
	/* Derived by face_model_update() from the feature points: */
	double			 fapu[FDP_UNIT_COUNT];	/* model units */
	double			 axes[3][3];	/* the face's right, up, out */
};

/*
 * Parse a .lmm model. No I/O. Checks every limit before allocating,
 * every index, that each required feature point (groups 2-5 and 8-11)
 * is tied to a vertex and that the FAP units are positive. Returns 0,
 * or -1 with "line N: reason" in err; m is then empty.
 */
int	face_model_parse(const void *buf, size_t len, struct face_model *m,
	    char *err, size_t errlen);

/* Read a file (at most FACE_MODEL_MAX_BYTES) and parse it. */
int	face_model_load(const char *path, struct face_model *m, char *err,
	    size_t errlen);

/*
 * Write m in the .lmm format into a malloc'ed buffer (*out, *outlen;
 * free() it). Numbers are written without the C locale. Returns 0, or
 * -1 on allocation failure.
 */
int	face_model_write(const struct face_model *m, uint8_t **out,
	    size_t *outlen, char *err, size_t errlen);

/*
 * Recompute the FAP units and the face's axes from the feature points
 * and rescale the displacement tables into model units; call it after
 * moving vertices (face_adapt() does). -1 if a FAPU is not positive.
 */
int	face_model_update(struct face_model *m, char *err, size_t errlen);

/* Deep copy; -1 on allocation failure (dst is then empty). */
int	face_model_copy(struct face_model *dst, const struct face_model *src);

void	face_model_free(struct face_model *m);

/*
 * Prepare out for face_model_deform(): a copy of the neutral mesh.
 * -1 on allocation failure.
 */
int	face_model_mesh_init(const struct face_model *m, struct mesh *out);

/*
 * Deform the model for one frame: out->pos becomes the neutral
 * positions moved by every FAP of f (out must come from
 * face_model_mesh_init(); nothing else in it changes). Each low-level
 * FAP interpolates its table linearly from the neutral face and their
 * displacements add up. FAP 1 blends its two visemes (weight
 * blend / 63 for select1) and FAP 2 adds its two expressions scaled by
 * intensity / 63; both give low-level FAP values, averaged where the
 * viseme and the expression move the same FAP, then added to the
 * low-level FAPs sent. A model with a lipgap (its neutral lips apart,
 * as the photo's) then, in a frame that sets FAP 3, closes them as far
 * as the FAPs leave the jaw shut: with g = FAP 3 - FAP 4 - FAP 5 (the
 * lip gap the FAPs ask for, MNS), c = clamp((FACE_MODEL_SPEAK - g) /
 * (FACE_MODEL_SPEAK + FACE_MODEL_PRESS), 0, 1) (1 when the lips press,
 * 0 on an open vowel) and G = lipgap / MNS, FAPs 4, 8, 9 become
 * v * (1 - 0.9 c) + 0.25 c G and FAPs 5, 10, 11 v * (1 - 0.9 c) +
 * 0.45 c G (the FAPs' own press is for lips that start shut), and
 * 51, 55, 56 get 0.21 c G added, 52, 57, 58 0.31 c G, before the tables
 * are applied; all of it is MORPH, no rotation. Rotations come last:
 * the eyeballs, then the head
 * (roll, pitch, yaw) about its pivot. FAPs the model does not show are
 * ignored. Returns -1 only if out does not match the model.
 */
int	face_model_deform(const struct face_model *m, const struct fap_frame *f,
	    struct mesh *out);

/*
 * The FAP values the model accepts for FAP n (values beyond are
 * clamped); 0 with *lo = *hi = 0 when it does not show n.
 */
int	face_model_range(const struct face_model *m, int n, float *lo,
	    float *hi);

/* The vertex tied to feature point "group.index", or -1. */
int	face_model_fdp_vertex(const struct face_model *m, int group, int index);

#endif
