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
 * A character as the renderers use it: the folder that `livemail adapt`
 * writes (character.lmm, the adapted model with its morph targets, and
 * photo.png, the photo as displayed), loaded back into memory.
 */

#ifndef LM_CHARACTER_H
#define LM_CHARACTER_H

#include <stddef.h>

#include "face_model.h"
#include "image.h"

#define CHARACTER_MODEL		"character.lmm"
#define CHARACTER_PHOTO		"photo.png"
#define CHARACTER_MAX_FILE	(32 * 1024 * 1024)
#define CHARACTER_TEXTURE_MAX	1024	/* texture.png's longest side */
#define CHARACTER_JPEG_QUALITY	90	/* face.jpg, face.glb's texture */
#define CHARACTER_PREVIEW_W	88	/* preview.gif, for phone lists */
#define CHARACTER_PREVIEW_H	72

/* What character_build() refused, so callers can name the input. */
#define CHARACTER_EPHOTO	(-2)
#define CHARACTER_EMASK		(-3)

struct character {
	struct face_model	model;		/* adapted, in photo space */
	struct image		photo;		/* RGB, as displayed */
};

struct character_build_stats {
	int	w, h;			/* the photo as displayed */
	size_t	nverts, ntris;
	double	t_decode, t_adapt, t_total;	/* seconds */
};

/*
 * Make a character from a photo (bytes as uploaded) and its mask
 * (livemail-mask(5) text) with the generic model at model_path: adapt
 * the head and write dir/character.lmm, photo.png, texture.png,
 * mask.txt, face.wrl, face.glb, face.jpg (its texture) and preview.gif
 * (dir is created). The
 * photo is re-encoded from its pixels, so no EXIF or GPS data is kept.
 * Returns 0, CHARACTER_EPHOTO or CHARACTER_EMASK for bad input, or -1
 * on a runtime failure, with the reason in err. stats may be NULL.
 */
int	character_build(const void *photo, size_t photolen, const char *mask,
	    size_t masklen, const char *model_path, const char *dir,
	    struct character_build_stats *stats, char *err, size_t errlen);

/*
 * The generic head model: $LM_DATADIR/head.lmm when that is set (the
 * build tree's tests), else the installed $(pkgdatadir)/head.lmm.
 */
void	character_generic_path(char *buf, size_t len);

/*
 * The files of a character's folder a render host needs, as triples
 * {file, store media kind, MIME type} ending in NULL: with a shared
 * store (PostgreSQL) the folder travels in it (store_media_put_files()).
 */
extern const char *const character_files[];

/*
 * Load the character in folder dir. Returns 0, or -1 with a reason
 * naming the file (a missing or damaged folder is the caller's input).
 */
int	character_load(const char *dir, struct character *c, char *err,
	    size_t errlen);
void	character_free(struct character *c);

#endif
