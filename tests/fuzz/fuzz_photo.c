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
 * Fuzz target: the whole photo decoder (core/media/photo.c over libav*), and
 * mask detection on what it decodes. Inputs over 64 KiB are skipped to
 * keep runs fast; the size limits have their own unit tests. The 95 MB
 * landmark model is not loaded here (each input would take the HOG
 * detector's time): mask_detect() runs its skin-colour fallback, and
 * the landmark detector's working copy (mask_landmark_prepare) is
 * checked on every decoded photo.
 */

#include <stdint.h>
#include <string.h>

#include <libavutil/log.h>

#include "image.h"
#include "mask.h"
#include "mask_detect.h"
#include "mask_landmark.h"
#include "photo.h"

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	fuzz_valid;	/* the parser took the input (standalone.c counts) */

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct photo_info	info;
	struct image		rgb, grey;
	struct mask		m;
	char			err[256];
	double			scale;

	if (size > 64 * 1024)
		return 0;
	av_log_set_level(AV_LOG_QUIET);
	(void)mask_landmark_model("");
	if (photo_decode(data, size, &rgb, &info, err, sizeof(err)) !=
	    PHOTO_OK)
		return 0;
	fuzz_valid = 1;
	if (rgb.w != info.display_w || rgb.h != info.display_h ||
	    rgb.channels != 3)
		__builtin_trap();
	mask_detect(&rgb, &m);
	if (mask_validate(&m, rgb.w, rgb.h, err, sizeof(err)) != 0)
		__builtin_trap();
	if (mask_landmark_prepare(&rgb, &grey, &scale) != 0 ||
	    grey.w > MASK_LANDMARK_MAX_SIDE ||
	    grey.h > MASK_LANDMARK_MAX_SIDE ||
	    scale <= 0 || scale > MASK_LANDMARK_MAX_UP + 0.01)
		__builtin_trap();
	image_free(&grey);
	image_free(&rgb);
	return 0;
}
