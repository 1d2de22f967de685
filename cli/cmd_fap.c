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
 * livemail fap: converts a FAP stream between the ASCII .fap and the
 * binary .fba (livemail-fba(5)); the input is told by its content, the
 * output by its extension.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "fap.h"
#include "fba.h"
#include "file.h"

#define CMD_FAP_IN_MAX	(64 * 1024 * 1024)

static int
cmd_fap_ext(const char *path, const char *ext)
{
	const char	*dot = strrchr(path, '.');

	return dot != NULL && strchr(dot, '/') == NULL &&
	    strcasecmp(dot + 1, ext) == 0;
}

/* fs written to out as its extension says. */
static int
cmd_fap_write(const struct fap_stream *fs, const char *out, int lossless,
    int verbose)
{
	struct fba_opts	 o;
	char		 err[1024], tmp[4096];
	uint8_t		*buf = NULL;
	char		*text = NULL;
	size_t		 len = 0;
	int		 rv;

	if (cmd_fap_ext(out, "fba")) {
		fba_opts_init(&o);
		o.lossless = lossless;
		rv = fba_encode(fs, &o, &buf, &len, err, sizeof(err));
	} else {
		rv = fap_file_write(fs, &text, &len, err, sizeof(err));
		buf = (uint8_t *)text;
	}
	if (rv == -1) {
		fprintf(stderr, "livemail: %s: %s\n", out, err);
		return CLI_USAGE;
	}
	snprintf(tmp, sizeof(tmp), "%s.tmp%ld", out, (long)getpid());
	rv = file_write(out, tmp, buf, len, err, sizeof(err));
	free(buf);
	if (rv == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		return CLI_FAIL;
	}
	if (verbose)
		fprintf(stderr, "livemail: %s: %zu frames at %g fps, %zu bytes, "
		    "%.3f kbit/s\n", out, fs->nframes, fs->fps, len,
		    len * 8.0 / (fs->nframes / fs->fps) / 1000);
	return CLI_OK;
}

int
cmd_fap(struct cli *cli, int argc, char *argv[])
{
	const char		*in = NULL, *out = NULL;
	int			 lossless = 0, rv;
	const struct cli_opt	 opts[] = {
		{ "in", &in, NULL }, { "out", &out, NULL },
		{ "lossless", NULL, &lossless }, { NULL, NULL, NULL }
	};
	struct fap_stream	 fs;
	uint8_t			*buf;
	size_t			 len;
	char			 err[1024];

	if (cli_opts(argc, argv, opts) == -1 || optind != argc ||
	    in == NULL || out == NULL || (!cmd_fap_ext(out, "fba") &&
	    !cmd_fap_ext(out, "fap"))) {
		fprintf(stderr, "usage: livemail fap --in FILE --out "
		    "FILE.fba|FILE.fap [--lossless]\n");
		return CLI_USAGE;
	}
	if ((rv = cli_read_input(in, CMD_FAP_IN_MAX, &buf, &len, err,
	    sizeof(err))) != 0) {
		fprintf(stderr, "livemail: %s: %s\n", in, err);
		return rv;
	}
	rv = fba_parse_any(buf, len, &fs, err, sizeof(err));
	free(buf);
	if (rv == -1) {
		fprintf(stderr, "livemail: %s: %s\n", in, err);
		return CLI_USAGE;
	}
	rv = cmd_fap_write(&fs, out, lossless, cli->verbose);
	fap_stream_free(&fs);
	return rv;
}
