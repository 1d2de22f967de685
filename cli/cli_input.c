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
 * Reading the options and the files a user names on the command line
 * (cli/cli.h).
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

#include "cli.h"
#include "file.h"

/*
 * Read at most max bytes of path. Returns 0, or CLI_USAGE (missing, not
 * a file, too large) or CLI_FAIL with the reason in err.
 */
int
cli_read_input(const char *path, size_t max, uint8_t **buf, size_t *len,
    char *err, size_t errlen)
{
	struct stat	 st;
	uint8_t		*p;
	size_t		 n;
	ssize_t		 r;
	int		 fd;

	*buf = NULL;
	if ((fd = open(path, O_RDONLY | O_CLOEXEC)) == -1) {
		snprintf(err, errlen, "%s", strerror(errno));
		return errno == ENOENT || errno == EACCES || errno == ENOTDIR ?
		    CLI_USAGE : CLI_FAIL;
	}
	if (fstat(fd, &st) == -1 || S_ISDIR(st.st_mode)) {
		snprintf(err, errlen, "is a directory");
		close(fd);
		return CLI_USAGE;
	}
	if (S_ISREG(st.st_mode) && (uintmax_t)st.st_size > max) {
		snprintf(err, errlen, "file is %jd bytes (at most %zu)",
		    (intmax_t)st.st_size, max);
		close(fd);
		return CLI_USAGE;
	}
	if ((p = malloc(max + 1)) == NULL) {
		snprintf(err, errlen, "out of memory");
		close(fd);
		return CLI_FAIL;
	}
	/* One byte past max tells a pipe or a growing file too large. */
	if ((r = file_read_fd(fd, p, max + 1)) == -1) {
		snprintf(err, errlen, "%s", strerror(errno));
		free(p);
		close(fd);
		return CLI_FAIL;
	}
	close(fd);
	n = (size_t)r;
	if (n > max) {
		snprintf(err, errlen, "file is more than %zu bytes", max);
		free(p);
		return CLI_USAGE;
	}
	*buf = p;
	*len = n;
	return 0;
}

int
cli_opts(int argc, char *argv[], const struct cli_opt *opts)
{
	struct option	lo[CLI_OPTS_MAX + 1];
	size_t		n;
	int		ch;

	/* Values past any character, so none is taken for getopt's '?'. */
	for (n = 0; n < CLI_OPTS_MAX && opts[n].name != NULL; n++) {
		lo[n].name = opts[n].name;
		lo[n].has_arg = opts[n].arg != NULL ? required_argument :
		    no_argument;
		lo[n].flag = NULL;
		lo[n].val = 256 + (int)n;
	}
	memset(&lo[n], 0, sizeof(lo[n]));
	while ((ch = getopt_long(argc, argv, "", lo, NULL)) != -1) {
		if (ch < 256 || (size_t)(ch - 256) >= n)
			return -1;
		if (opts[ch - 256].arg != NULL)
			*opts[ch - 256].arg = optarg;
		else
			*opts[ch - 256].flag = 1;
	}
	return 0;
}
