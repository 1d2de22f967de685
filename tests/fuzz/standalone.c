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
 * main() for fuzz targets in builds without libFuzzer: feed each file
 * named on the command line (or each file in each named folder) to
 * LLVMFuzzerTestOneInput once, so `make check` replays the corpus.
 *
 * A target that defines `int fuzz_valid;` and sets it when its parser
 * accepts the input gets its verdicts counted: the last line says how
 * many inputs were accepted and how many rejected, which replay.sh
 * checks (a target rejecting every seed parses nothing). The empty
 * input fed at the end is not counted. libFuzzer ignores the variable.
 */

#include <sys/stat.h>

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
extern int	fuzz_valid __attribute__((weak));

static int	accepted, rejected;

static int
standalone_file(const char *path)
{
	FILE	*fp;
	uint8_t	*buf;
	long	 n;

	if ((fp = fopen(path, "rb")) == NULL)
		return -1;
	fseek(fp, 0, SEEK_END);
	n = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	if (n < 0 || (buf = malloc((size_t)n + 1)) == NULL) {
		fclose(fp);
		return -1;
	}
	if (fread(buf, 1, (size_t)n, fp) != (size_t)n) {
		free(buf);
		fclose(fp);
		return -1;
	}
	fclose(fp);
	if (&fuzz_valid != NULL)
		fuzz_valid = 0;
	LLVMFuzzerTestOneInput(buf, (size_t)n);
	if (&fuzz_valid != NULL) {
		accepted += fuzz_valid != 0;
		rejected += fuzz_valid == 0;
	}
	free(buf);
	return 0;
}

int
main(int argc, char *argv[])
{
	struct stat	 st;
	struct dirent	*de;
	DIR		*d;
	char		 path[4096];
	int		 i, count = 0;

	for (i = 1; i < argc; i++) {
		if (stat(argv[i], &st) == -1) {
			perror(argv[i]);
			return 1;
		}
		if (!S_ISDIR(st.st_mode)) {
			if (standalone_file(argv[i]) == -1)
				return 1;
			count++;
			continue;
		}
		if ((d = opendir(argv[i])) == NULL)
			return 1;
		while ((de = readdir(d)) != NULL) {
			if (de->d_name[0] == '.')
				continue;
			snprintf(path, sizeof(path), "%s/%s", argv[i],
			    de->d_name);
			if (standalone_file(path) == -1) {
				closedir(d);
				return 1;
			}
			count++;
		}
		closedir(d);
	}
	/* Also the empty input, which every parser must survive. */
	LLVMFuzzerTestOneInput((const uint8_t *)"", 0);
	if (&fuzz_valid != NULL)
		printf("%d inputs: %d accepted, %d rejected\n", count,
		    accepted, rejected);
	else
		printf("%d inputs: no verdicts\n", count);
	return 0;
}
