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
 * A starting mask from the photo itself: find the face by its skin
 * colour, the pupils and the mouth as dark blobs inside it, and fit the
 * generic face to them. A guess for the user to correct, never trusted.
 */

#ifndef LM_MASK_DETECT_H
#define LM_MASK_DETECT_H

#include "image.h"
#include "mask.h"

/*
 * Fill m with a mask for the 3-channel RGB photo: the detected face if
 * one is found and the result passes mask_validate(), else
 * mask_default(). Returns 1 when detected, 0 for the default, -1 on
 * allocation failure (m then holds the default too).
 */
int	mask_detect(const struct image *rgb, struct mask *m);

#endif
