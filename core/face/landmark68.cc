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

/* landmark68.h over dlib: no exception leaves this file. */

#include <cmath>
#include <cstdio>
#include <exception>
#include <new>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>

#include "landmark68.h"

struct landmark68 {
	dlib::frontal_face_detector	det;
	dlib::shape_predictor		sp;
};

extern "C" struct landmark68 *
landmark68_open(const char *path, char *err, size_t errlen)
{
	struct landmark68	*lm = NULL;

	if (path == NULL)
		path = LANDMARK68_DEFAULT_MODEL;
	try {
		lm = new landmark68;
		lm->det = dlib::get_frontal_face_detector();
		dlib::deserialize(path) >> lm->sp;
		if (lm->sp.num_parts() != LANDMARK68_N) {
			snprintf(err, errlen, "%s: %lu parts, not 68", path,
			    (unsigned long)lm->sp.num_parts());
			delete lm;
			return NULL;
		}
		return lm;
	} catch (const std::exception &e) {
		snprintf(err, errlen, "%s: %s", path, e.what());
	} catch (...) {
		snprintf(err, errlen, "%s: cannot load", path);
	}
	delete lm;
	return NULL;
}

/* The face nearest near (scaled), or the largest; -1 if none. */
static long
landmark68_pick(const std::vector<dlib::rectangle> &r, const double *near,
    double scale)
{
	double	d, bestd = 0;
	long	best = -1;
	size_t	i;

	for (i = 0; i < r.size(); i++) {
		if (near != NULL) {
			dlib::dpoint c = dlib::center(r[i]);

			d = -std::hypot(c.x() - near[0] * scale,
			    c.y() - near[1] * scale);
		} else
			d = (double)r[i].area();
		if (best < 0 || d > bestd) {
			best = (long)i;
			bestd = d;
		}
	}
	return best;
}

extern "C" int
landmark68_detect(struct landmark68 *lm, const uint8_t *px, int w, int h,
    size_t stride, int channels, const double *near,
    double pts[2 * LANDMARK68_N], double box[4], char *err, size_t errlen)
{
	if (lm == NULL || px == NULL || w < 1 || h < 1 ||
	    w > LANDMARK68_MAX_SIDE || h > LANDMARK68_MAX_SIDE ||
	    (channels != 3 && channels != 4) ||
	    stride < (size_t)w * (size_t)channels) {
		snprintf(err, errlen, "landmark68: bad image");
		return -1;
	}
	try {
		dlib::array2d<dlib::rgb_pixel>	img;
		std::vector<dlib::rectangle>	faces;
		double				scale = 1;
		long				best;
		int				x, y, i, k;

		img.set_size(h, w);
		for (y = 0; y < h; y++) {
			const uint8_t	*r = px + (size_t)y * stride;

			for (x = 0; x < w; x++, r += channels)
				img[y][x] = dlib::rgb_pixel(r[0], r[1], r[2]);
		}
		for (k = 0; ; k++) {
			faces = lm->det(img);
			if (!faces.empty() || k == 2 ||
			    (w < h ? w : h) * scale > 1024)
				break;
			dlib::pyramid_up(img);
			scale *= 2;
		}
		if ((best = landmark68_pick(faces, near, scale)) < 0)
			return 0;
		dlib::full_object_detection s = lm->sp(img,
		    faces[(size_t)best]);
		for (i = 0; i < LANDMARK68_N; i++) {
			pts[2 * i] = s.part(i).x() / scale;
			pts[2 * i + 1] = s.part(i).y() / scale;
		}
		if (box != NULL) {
			box[0] = faces[(size_t)best].left() / scale;
			box[1] = faces[(size_t)best].top() / scale;
			box[2] = faces[(size_t)best].right() / scale;
			box[3] = faces[(size_t)best].bottom() / scale;
		}
		return (int)faces.size();
	} catch (const std::exception &e) {
		snprintf(err, errlen, "landmark68: %s", e.what());
	} catch (...) {
		snprintf(err, errlen, "landmark68: failed");
	}
	return -1;
}

extern "C" int
landmark68_detect_grey(const struct landmark68 *lm, const uint8_t *px, int w,
    int h, size_t stride, double pts[2 * LANDMARK68_N], double box[4],
    double *score, char *err, size_t errlen)
{
	if (lm == NULL || px == NULL || w < 1 || h < 1 ||
	    w > LANDMARK68_MAX_SIDE || h > LANDMARK68_MAX_SIDE ||
	    stride < (size_t)w) {
		snprintf(err, errlen, "landmark68: bad image");
		return -1;
	}
	try {
		/* The detector keeps scratch state: a copy per call. */
		dlib::frontal_face_detector		det = lm->det;
		dlib::array2d<unsigned char>		img;
		std::vector<dlib::rect_detection>	faces;
		size_t					i, best = 0;
		int					x, y;

		img.set_size(h, w);
		for (y = 0; y < h; y++)
			for (x = 0; x < w; x++)
				img[y][x] = px[(size_t)y * stride + (size_t)x];
		det(img, faces);
		if (faces.empty())
			return 0;
		/* The clearest face: a portrait's false alarms score low. */
		for (i = 1; i < faces.size(); i++)
			if (faces[i].detection_confidence >
			    faces[best].detection_confidence)
				best = i;
		dlib::full_object_detection s = lm->sp(img, faces[best].rect);
		for (i = 0; i < LANDMARK68_N; i++) {
			pts[2 * i] = s.part((unsigned long)i).x();
			pts[2 * i + 1] = s.part((unsigned long)i).y();
		}
		if (box != NULL) {
			box[0] = faces[best].rect.left();
			box[1] = faces[best].rect.top();
			box[2] = faces[best].rect.right();
			box[3] = faces[best].rect.bottom();
		}
		if (score != NULL)
			*score = faces[best].detection_confidence;
		return (int)faces.size();
	} catch (const std::exception &e) {
		snprintf(err, errlen, "landmark68: %s", e.what());
	} catch (...) {
		snprintf(err, errlen, "landmark68: failed");
	}
	return -1;
}

extern "C" void
landmark68_close(struct landmark68 *lm)
{
	delete lm;
}
