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
 * Reading a whole small file, bounded before anything is allocated: the
 * one way LiveMail's programs read photos, masks, models and streams;
 * whole-buffer I/O on a descriptor, writing a file atomically, and
 * removing a flat folder of such files.
 */

#ifndef LM_FILE_H
#define LM_FILE_H

#include <sys/types.h>

#include <stddef.h>

/*
 * Read the regular file at path, of at most max bytes, into a malloc'd
 * buffer with a NUL after the last byte (*buf, *len; free() it).
 * Returns 0, or -1 with "path: reason" in err; errno tells why.
 */
int	file_read(const char *path, size_t max, char **buf, size_t *len,
	    char *err, size_t errlen);

/*
 * Read from fd until len bytes are in buf or the end of the file (a
 * read(2) that EINTR cut short is tried again). Returns the bytes read,
 * or -1 with errno set.
 */
ssize_t	file_read_fd(int fd, void *buf, size_t len);

/*
 * Remove folder dir and the files directly in it (a character's or a
 * draft's folder: flat, no subfolders); best effort, errors ignored.
 */
void	file_rmdir(const char *dir);

/*
 * All len bytes through f, read(2) or file_vwrite, across EINTR and
 * short counts (OpenSSH's atomicio). Returns 0, or -1 on an error (errno
 * tells) or at end of file.
 */
int	file_all(ssize_t (*f)(int, void *, size_t), int fd, void *buf,
	    size_t len);
/* write(2) in read(2)'s type, for file_all. */
ssize_t	file_vwrite(int fd, void *buf, size_t len);

/*
 * Write buf to path through tmp, a name in the same folder, renamed over
 * path at the end (rename(2) is atomic), so no reader sees half a file.
 * Returns 0, or -1 with "file: reason" in err.
 */
int	file_write(const char *path, const char *tmp, const void *buf,
	    size_t len, char *err, size_t errlen);

#endif
