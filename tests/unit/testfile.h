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
 * Whole files for the test programs: read one, read a test photo or
 * mask of tests/data/photo, write one into a folder. Header-only, as
 * tap.h is; each program includes it where it needs a file.
 */
#ifndef LM_TESTFILE_H
#define LM_TESTFILE_H

#include <stdio.h>
#include <stdlib.h>

/* The file at path, NUL-terminated after its *len bytes; NULL when it
 * cannot be read. */
static __attribute__((unused)) char *
testfile_read(const char *path, size_t *len)
{
	FILE	*fp;
	char	*buf;
	long	 n;

	if ((fp = fopen(path, "rb")) == NULL)
		return NULL;
	fseek(fp, 0, SEEK_END);
	n = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	if (n < 0 || (buf = malloc((size_t)n + 1)) == NULL) {
		fclose(fp);
		return NULL;
	}
	if (fread(buf, 1, (size_t)n, fp) != (size_t)n) {
		fclose(fp);
		free(buf);
		return NULL;
	}
	fclose(fp);
	buf[n] = '\0';
	*len = (size_t)n;
	return buf;
}

/* tests/data/photo/name under $top_srcdir (or .), as testfile_read();
 * *len is 0 when it cannot be read. */
static __attribute__((unused)) char *
testfile_photo(const char *name, size_t *len)
{
	char	path[1024];
	char	*buf;

	snprintf(path, sizeof(path), "%s/tests/data/photo/%s",
	    getenv("top_srcdir") ? getenv("top_srcdir") : ".", name);
	if ((buf = testfile_read(path, len)) == NULL)
		*len = 0;
	return buf;
}

/* p[0..n-1] into dir/name; -1, after perror(), when it cannot. */
static __attribute__((unused)) int
testfile_write(const char *dir, const char *name, const void *p, size_t n)
{
	char	 path[4096];
	FILE	*fp;

	snprintf(path, sizeof(path), "%s/%s", dir, name);
	if ((fp = fopen(path, "wb")) == NULL) {
		perror(path);
		return -1;
	}
	if (fwrite(p, 1, n, fp) != n || fclose(fp) != 0) {
		perror(path);
		return -1;
	}
	return 0;
}

#endif
