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
 * livemail adapt --photo FILE --mask FILE --out DIR: adapt the generic
 * head to a photo and write the character folder (livemail-character(5)).
 */

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <libgen.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libavutil/log.h>

#include "character.h"
#include "cli.h"
#include "log.h"
#include "mask.h"
#include "photo.h"



/*
 * The output folder is the caller's input, like render's --out: refuse
 * one that is not a folder or cannot be made or written before any
 * work, with exit status 2. Returns 0, or -1 with the reason in err.
 */
static int
adapt_check_out(const char *dir, char *err, size_t errlen)
{
	struct stat	 st;
	char		 copy[PATH_MAX];
	const char	*parent;
	int		 e;

	if (stat(dir, &st) == 0) {
		if (!S_ISDIR(st.st_mode)) {
			snprintf(err, errlen, "not a directory");
			return -1;
		}
		if (access(dir, W_OK | X_OK) == -1) {
			snprintf(err, errlen, "%s", strerror(errno));
			return -1;
		}
		return 0;
	}
	if (errno != ENOENT) {
		snprintf(err, errlen, "%s", strerror(errno));
		return -1;
	}
	snprintf(copy, sizeof(copy), "%s", dir);
	parent = dirname(copy);
	if (stat(parent, &st) == -1)
		e = errno;
	else if (!S_ISDIR(st.st_mode))
		e = ENOTDIR;
	else if (access(parent, W_OK | X_OK) == -1)
		e = errno;
	else
		return 0;
	snprintf(err, errlen, "cannot create it in %s: %s", parent,
	    strerror(e));
	return -1;
}

static int
adapt_usage(void)
{
	fprintf(stderr, "usage: livemail adapt --photo FILE --mask FILE "
	    "--out DIR [--model FILE]\n");
	return CLI_USAGE;
}


int
cmd_adapt(struct cli *cli, int argc, char *argv[])
{
	struct character_build_stats	 st;
	const char			*photo = NULL, *maskf = NULL;
	const char			*dir = NULL, *model = NULL;
	char				 err[1024], mpath[4096];
	uint8_t				*pbuf = NULL, *mbuf = NULL;
	size_t				 plen, mlen;
	int				 r;
	const struct cli_opt		 opts[] = {
		{ "photo", &photo, NULL },
		{ "mask", &maskf, NULL },
		{ "out", &dir, NULL },
		{ "model", &model, NULL },
		{ NULL, NULL, NULL }
	};

	if (cli_opts(argc, argv, opts) == -1 || photo == NULL ||
	    maskf == NULL || dir == NULL || optind != argc)
		return adapt_usage();
	cli_av_log(cli->verbose > 1 ? AV_LOG_VERBOSE :
	    cli->verbose ? AV_LOG_WARNING : AV_LOG_QUIET);
	if (adapt_check_out(dir, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s: %s\n", dir, err);
		return CLI_USAGE;
	}
	if ((r = cli_read_input(photo, PHOTO_MAX_BYTES, &pbuf, &plen, err,
	    sizeof(err))) != 0) {
		fprintf(stderr, "livemail: %s: %s\n", photo, err);
		return r;
	}
	if ((r = cli_read_input(maskf, MASK_MAX_BYTES, &mbuf, &mlen, err,
	    sizeof(err))) != 0) {
		fprintf(stderr, "livemail: %s: %s\n", maskf, err);
		free(pbuf);
		return r;
	}
	if (model == NULL) {
		character_generic_path(mpath, sizeof(mpath));
		model = mpath;
	}
	r = character_build(pbuf, plen, (const char *)mbuf, mlen, model, dir,
	    &st, err, sizeof(err));
	free(pbuf);
	free(mbuf);
	switch (r) {
	case 0:
		log_debug("adapt photo=%s size=%dx%d vertices=%zu "
		    "triangles=%zu decode_ms=%.2f adapt_ms=%.3f total_ms=%.2f",
		    photo, st.w, st.h, st.nverts, st.ntris, st.t_decode * 1e3,
		    st.t_adapt * 1e3, st.t_total * 1e3);
		return CLI_OK;
	case CHARACTER_EPHOTO:
		fprintf(stderr, "livemail: %s: %s\n", photo, err);
		return CLI_USAGE;
	case CHARACTER_EMASK:
		fprintf(stderr, "livemail: %s: %s\n", maskf, err);
		return CLI_USAGE;
	default:
		fprintf(stderr, "livemail: %s\n", err);
		return CLI_FAIL;
	}
}
