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
 * livemail mask --photo FILE: print a starting mask (livemail-mask(5))
 * for the photo, the detected face or else the default one.
 */

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "cli.h"
#include "image.h"
#include "log.h"
#include "mask.h"
#include "mask_detect.h"
#include "photo.h"

static int
mask_usage(void)
{
	fprintf(stderr, "usage: livemail mask --photo FILE\n");
	return CLI_USAGE;
}

int
cmd_mask(struct cli *cli, int argc, char *argv[])
{
	struct image		 rgb;
	struct photo_info	 info;
	struct mask		 m;
	enum mask_detect_how	 how;
	const char		*photo = NULL;
	double			 conf;
	char			 err[256], out[MASK_FORMAT_MAX];
	uint8_t			*buf;
	size_t			 len;
	int			 r, n, found;
	const struct cli_opt	 opts[] = {
		{ "photo", &photo, NULL },
		{ NULL, NULL, NULL }
	};

	if (cli_opts(argc, argv, opts) == -1 || photo == NULL ||
	    optind != argc)
		return mask_usage();
	/* libav* logs through one global: quiet unless asked. */
	cli_av_log(cli->verbose > 1 ? AV_LOG_VERBOSE :
	    cli->verbose ? AV_LOG_WARNING : AV_LOG_QUIET);
	if ((r = cli_read_input(photo, PHOTO_MAX_BYTES, &buf, &len, err,
	    sizeof(err))) != 0) {
		fprintf(stderr, "livemail: %s: %s\n", photo, err);
		return r;
	}
	r = photo_decode(buf, len, &rgb, &info, err, sizeof(err));
	free(buf);
	if (r != PHOTO_OK) {
		fprintf(stderr, "livemail: %s: %s\n", photo, err);
		return r == PHOTO_ERR_INPUT ? CLI_USAGE : CLI_FAIL;
	}
	found = mask_detect_full(&rgb, &m, &conf, &how);
	image_free(&rgb);
	if (found == -1) {
		fprintf(stderr, "livemail: %s: out of memory\n", photo);
		return CLI_FAIL;
	}
	log_debug("mask photo=%s format=%s size=%dx%d orientation=%d "
	    "face=%s how=%s confidence=%.2f", photo,
	    photo_probe_format_name(info.format), info.display_w,
	    info.display_h, info.orientation, found ? "detected" : "default",
	    mask_detect_how_name(how), conf);
	if ((n = mask_format(&m, out, sizeof(out))) == -1) {
		fprintf(stderr, "livemail: %s: cannot format the mask\n",
		    photo);
		return CLI_FAIL;
	}
	if (fwrite(out, 1, (size_t)n, stdout) != (size_t)n ||
	    printf("# confidence %.2f\n", conf) < 0 ||
	    fflush(stdout) == EOF) {
		fprintf(stderr, "livemail: stdout: %s\n", strerror(errno));
		return CLI_FAIL;
	}
	/* Issue 17: the generic face is printed, but never silently. */
	if (!found) {
		fprintf(stderr, "livemail: %s: no face found: the generic "
		    "mask, place the points\n", photo);
		return CLI_NOFACE;
	}
	return CLI_OK;
}
