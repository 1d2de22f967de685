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

/* Loading a character folder (core/face/character.h). */

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "clock.h"
#include "file.h"
#include "character.h"
#include "face_adapt.h"
#include "face_lips.h"
#include "face_render.h"
#include "face_tex.h"
#include "gif_enc.h"
#include "gltf_model.h"
#include "mask.h"
#include "photo.h"
#include "png.h"
#include "vrml.h"

static int
character_read(const char *path, uint8_t **buf, size_t *len, char *err,
    size_t errlen)
{
	return file_read(path, CHARACTER_MAX_FILE, (char **)buf, len, err,
	    errlen);
}

int
character_load(const char *dir, struct character *c, char *err,
    size_t errlen)
{
	char	 path[4096], why[512];
	uint8_t	*buf;
	size_t	 len;
	int	 rv;

	memset(c, 0, sizeof(*c));
	snprintf(path, sizeof(path), "%s/%s", dir, CHARACTER_MODEL);
	if (character_read(path, &buf, &len, err, errlen) == -1)
		return -1;
	rv = face_model_parse(buf, len, &c->model, why, sizeof(why));
	free(buf);
	if (rv == -1) {
		snprintf(err, errlen, "%s: %s", path, why);
		return -1;
	}
	snprintf(path, sizeof(path), "%s/%s", dir, CHARACTER_PHOTO);
	if (character_read(path, &buf, &len, err, errlen) == -1) {
		face_model_free(&c->model);
		return -1;
	}
	rv = photo_decode(buf, len, &c->photo, NULL, why, sizeof(why));
	free(buf);
	if (rv != 0) {
		snprintf(err, errlen, "%s: %s", path, why);
		face_model_free(&c->model);
		return -1;
	}
	return 0;
}

void
character_free(struct character *c)
{
	face_model_free(&c->model);
	image_free(&c->photo);
}

/* Write DIR/name through a temporary file, so a reader never sees half. */
static int
character_write(const char *dir, const char *name, const void *buf, size_t len,
    char *err, size_t errlen)
{
	char	path[4096], tmp[4096];

	if ((size_t)snprintf(path, sizeof(path), "%s/%s", dir, name) >=
	    sizeof(path) || (size_t)snprintf(tmp, sizeof(tmp), "%s/.%s.tmp",
	    dir, name) >= sizeof(tmp)) {
		snprintf(err, errlen, "%s: path too long", dir);
		return -1;
	}
	return file_write(path, tmp, buf, len, err, errlen);
}

/*
 * The preview: the face cut from the photo with a margin, at the
 * preview's aspect ratio, shrunk to its size.
 */
static int
character_preview(const struct image *photo, const struct mask *m,
    struct image *out)
{
	struct image	crop;
	double		x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30, cw, ch;
	double		aspect = (double)CHARACTER_PREVIEW_W /
	    CHARACTER_PREVIEW_H;
	int		k, cx, cy, iw, ih, y, rv;

	for (k = 0; k < MASK_NPOINTS; k++) {
		x0 = m->x[k] < x0 ? m->x[k] : x0;
		x1 = m->x[k] > x1 ? m->x[k] : x1;
		y0 = m->y[k] < y0 ? m->y[k] : y0;
		y1 = m->y[k] > y1 ? m->y[k] : y1;
	}
	cw = (x1 - x0) * 1.3;
	ch = (y1 - y0) * 1.15;
	if (cw < ch * aspect)
		cw = ch * aspect;
	else
		ch = cw / aspect;
	if (cw > photo->w) {
		cw = photo->w;
		ch = cw / aspect;
	}
	if (ch > photo->h) {
		ch = photo->h;
		cw = ch * aspect;
	}
	iw = (int)cw < 1 ? 1 : (int)cw;
	ih = (int)ch < 1 ? 1 : (int)ch;
	cx = (int)((x0 + x1) / 2 - iw / 2.0);
	cy = (int)((y0 + y1) / 2 - ih / 2.0);
	cx = cx < 0 ? 0 : cx + iw > photo->w ? photo->w - iw : cx;
	cy = cy < 0 ? 0 : cy + ih > photo->h ? photo->h - ih : cy;
	if (image_alloc(&crop, iw, ih, photo->channels) == -1)
		return -1;
	for (y = 0; y < ih; y++)
		memcpy(crop.px + (size_t)y * crop.stride, photo->px +
		    (size_t)(cy + y) * photo->stride + (size_t)cx *
		    (size_t)photo->channels,
		    (size_t)iw * (size_t)photo->channels);
	rv = photo_scale(&crop, CHARACTER_PREVIEW_W, CHARACTER_PREVIEW_H, out);
	image_free(&crop);
	return rv;
}

const char *const character_files[] = {
	CHARACTER_MODEL, "lmm", "application/octet-stream",
	CHARACTER_PHOTO, "photo", "image/png",
	"face.glb", "glb", "model/gltf-binary",
	NULL
};

void
character_generic_path(char *buf, size_t len)
{
	const char	*dd = getenv("LM_DATADIR");

	snprintf(buf, len, "%s/head.lmm", dd != NULL && *dd != '\0' ? dd :
	    LM_DATADIR);
}

/* The texture: the photo as displayed, shrunk into tex if large. */
static int
character_texture(const struct image *rgb, struct image *tex, char *err,
    size_t errlen)
{
	int	tw = rgb->w, th = rgb->h;

	if (tw <= CHARACTER_TEXTURE_MAX && th <= CHARACTER_TEXTURE_MAX)
		return 0;
	if (tw >= th) {
		th = (int)((double)th * CHARACTER_TEXTURE_MAX / tw + 0.5);
		tw = CHARACTER_TEXTURE_MAX;
	} else {
		tw = (int)((double)tw * CHARACTER_TEXTURE_MAX / th + 0.5);
		th = CHARACTER_TEXTURE_MAX;
	}
	if (photo_scale(rgb, tw, th, tex) == -1) {
		snprintf(err, errlen, "cannot scale the texture");
		return -1;
	}
	return 0;
}

/* The mesh as VRML97, textured by texture.png. */
static int
character_meshes(const struct mesh *mesh, uint8_t **wrl, size_t *wrllen,
    char *err, size_t errlen)
{
	struct vrml_opts	 vo;

	memset(&vo, 0, sizeof(vo));
	vo.texture_url = "texture.png";
	vo.title = "LiveMail character";
	vo.size = 0.2;
	if (vrml_write(mesh, &vo, wrl, wrllen, err, errlen) == -1)
		return -1;
	return 0;
}

/*
 * face.glb (gltf_model.h) and its texture face.jpg: the head cropped
 * from the photo, the sides and back filled (face_tex.h), as JPEG.
 */
static int
character_glb(const struct face_model *m, const struct image *rgb,
    uint8_t **jpg, size_t *jpglen, uint8_t **glb, size_t *glblen, char *err,
    size_t errlen)
{
	struct gltf_model_opts	 go;
	struct face_render_opts	 fo;
	struct image		 tex;

	memset(&go, 0, sizeof(go));
	if (face_tex_make(m, rgb, &tex, &go.box, err, errlen) == -1)
		return -1;
	if (photo_encode_jpeg(&tex, CHARACTER_JPEG_QUALITY, jpg, jpglen, err,
	    errlen) != PHOTO_OK) {
		image_free(&tex);
		return -1;
	}
	image_free(&tex);
	face_render_opts_defaults(&fo);
	go.jpeg = *jpg;
	go.jpeglen = *jpglen;
	go.photo_w = rgb->w;
	go.photo_h = rgb->h;
	go.size = 0.2;
	memcpy(go.bg, fo.bg, 3);
	return gltf_model_write(m, &go, glb, glblen, err, errlen);
}

int
character_build(const void *photo, size_t photolen, const char *mtext_in,
    size_t masklen, const char *model_path, const char *dir,
    struct character_build_stats *st, char *err, size_t errlen)
{
	struct face_model	 generic, adapted;
	struct image		 rgb, tex, prev;
	struct photo_info	 info;
	struct mask		 m;
	char			 mtext[MASK_FORMAT_MAX];
	uint8_t			*png = NULL, *tpng = NULL, *wrl = NULL;
	uint8_t			*glb = NULL, *lmm = NULL, *gif = NULL;
	uint8_t			*jpg = NULL;
	size_t			 pnglen, tpnglen = 0, wrllen, glblen, lmmlen;
	size_t			 jpglen = 0;
	size_t			 giflen;
	double			 t0, t1, t2;
	int			 r, rv = -1, n;

	memset(&rgb, 0, sizeof(rgb));
	memset(&tex, 0, sizeof(tex));
	memset(&prev, 0, sizeof(prev));
	memset(&generic, 0, sizeof(generic));
	memset(&adapted, 0, sizeof(adapted));
	t0 = clock_mono_sec();
	r = photo_decode(photo, photolen, &rgb, &info, err, errlen);
	if (r != PHOTO_OK)
		return r == PHOTO_ERR_INPUT ? CHARACTER_EPHOTO : -1;
	if (mask_parse(mtext_in, masklen, &m, err, errlen) == -1 ||
	    mask_validate(&m, rgb.w, rgb.h, err, errlen) == -1) {
		rv = CHARACTER_EMASK;
		goto done;
	}
	if (face_model_load(model_path, &generic, err, errlen) == -1)
		goto done;
	t1 = clock_mono_sec();
	if ((r = face_adapt(&generic, &m, rgb.w, rgb.h, &adapted, err,
	    errlen)) != 0) {
		if (r == FACE_ADAPT_ERR_MASK)
			rv = CHARACTER_EMASK;
		goto done;
	}
	/* A smile showing its teeth: the lips apart as the photo's. */
	if (face_lips_fit(&adapted, &rgb, err, errlen) == -1)
		goto done;
	t2 = clock_mono_sec();
	if (mkdir(dir, 0755) == -1 && errno != EEXIST) {
		snprintf(err, errlen, "%s: %s", dir, strerror(errno));
		goto done;
	}
	if (character_texture(&rgb, &tex, err, errlen) == -1)
		goto done;
	if (png_encode(&rgb, &png, &pnglen, err, errlen) == -1 ||
	    (tex.px != NULL && png_encode(&tex, &tpng, &tpnglen, err,
	    errlen) == -1))
		goto done;
	if (tpng == NULL) {
		tpng = png;
		tpnglen = pnglen;
	}
	if (character_meshes(&adapted.mesh, &wrl, &wrllen, err, errlen) == -1 ||
	    character_glb(&adapted, &rgb, &jpg, &jpglen, &glb, &glblen, err,
	    errlen) == -1 ||
	    face_model_write(&adapted, &lmm, &lmmlen, err, errlen) == -1)
		goto done;
	if ((n = mask_format(&m, mtext, sizeof(mtext))) == -1 ||
	    character_preview(&rgb, &m, &prev) == -1 ||
	    gif_enc_still(&prev, &gif, &giflen, err, errlen) == -1) {
		snprintf(err, errlen, "cannot make the preview");
		goto done;
	}
	if (character_write(dir, "character.lmm", lmm, lmmlen, err,
	    errlen) == -1 ||
	    character_write(dir, "photo.png", png, pnglen, err, errlen) == -1 ||
	    character_write(dir, "texture.png", tpng, tpnglen, err,
	    errlen) == -1 ||
	    character_write(dir, "mask.txt", mtext, (size_t)n, err,
	    errlen) == -1 ||
	    character_write(dir, "face.wrl", wrl, wrllen, err, errlen) == -1 ||
	    character_write(dir, "face.glb", glb, glblen, err, errlen) == -1 ||
	    character_write(dir, "face.jpg", jpg, jpglen, err, errlen) == -1 ||
	    character_write(dir, "preview.gif", gif, giflen, err,
	    errlen) == -1)
		goto done;
	if (st != NULL) {
		st->w = rgb.w;
		st->h = rgb.h;
		st->nverts = adapted.mesh.nverts;
		st->ntris = adapted.mesh.ntris;
		st->t_decode = t1 - t0;
		st->t_adapt = t2 - t1;
		st->t_total = clock_mono_sec() - t0;
	}
	rv = 0;
done:
	if (tpng != png)
		free(tpng);
	free(png);
	free(wrl);
	free(glb);
	free(jpg);
	free(lmm);
	free(gif);
	image_free(&rgb);
	image_free(&tex);
	image_free(&prev);
	face_model_free(&generic);
	face_model_free(&adapted);
	return rv;
}
