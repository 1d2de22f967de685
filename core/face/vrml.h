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
 * The character as VRML97 (ISO/IEC 14772-1:1997), the paper's format:
 * one IndexedFaceSet Shape per material under a Transform, the textured
 * ones naming an ImageTexture file beside the .wrl.
 */

#ifndef LM_VRML_H
#define LM_VRML_H

#include <stddef.h>
#include <stdint.h>

#include "mesh.h"

#define VRML_TEXTURE_URL	"texture.png"
#define VRML_POS_DECIMALS	3	/* photo pixels: a thousandth will do */
#define VRML_UV_DECIMALS	5	/* 0.04 px on a 4096 px texture */

struct vrml_opts {
	const char	*texture_url;	/* NULL: VRML_TEXTURE_URL */
	const char	*title;		/* WorldInfo; NULL: "LiveMail face" */
	/*
	 * > 0: the Transform centres the mesh's bounding box on the origin
	 * and scales its largest extent to this many metres (0.2 is a
	 * life-size head); 0: identity, coordinates stay photo pixels.
	 * The points themselves are always written in photo space.
	 */
	double		 size;
	int		 pos_decimals;	/* 0: VRML_POS_DECIMALS */
	int		 uv_decimals;	/* 0: VRML_UV_DECIMALS */
};

/*
 * Write m as a VRML97 UTF-8 file into a malloc'd buffer (*out, *outlen;
 * the caller frees it). o may be NULL for the defaults. Materials that
 * no triangle uses are left out. Returns 0, or -1 with a reason in err.
 */
int	vrml_write(const struct mesh *m, const struct vrml_opts *o,
	    uint8_t **out, size_t *outlen, char *err, size_t errlen);

#endif
