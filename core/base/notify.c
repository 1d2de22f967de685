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

/* Unix datagram wake-ups between processes (core/base/notify.h). */

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "notify.h"

void
notify_dir(const char *data_dir, char *buf, size_t len)
{
	snprintf(buf, len, "%s/%s", data_dir, NOTIFY_DIR);
}

static int
notify_addr(struct sockaddr_un *sun, const char *path)
{
	memset(sun, 0, sizeof(*sun));
	sun->sun_family = AF_UNIX;
	if (strlen(path) >= sizeof(sun->sun_path))
		return -1;
	memcpy(sun->sun_path, path, strlen(path) + 1);
	return 0;
}

int
notify_listen(const char *dir, const char *name, char *path, size_t pathlen,
    char *err, size_t errlen)
{
	struct sockaddr_un	sun;
	int			fd, n;

	if (mkdir(dir, 0700) == -1 && errno != EEXIST) {
		snprintf(err, errlen, "%s: %s", dir, strerror(errno));
		return -1;
	}
	n = snprintf(path, pathlen, "%s/%s-%ld.sock", dir, name,
	    (long)getpid());
	if (n < 0 || (size_t)n >= pathlen || notify_addr(&sun, path) == -1) {
		snprintf(err, errlen, "%s: path too long for a unix socket",
		    dir);
		return -1;
	}
	if ((fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC,
	    0)) == -1) {
		snprintf(err, errlen, "socket: %s", strerror(errno));
		return -1;
	}
	/* A file left by a process of the same pid that died. */
	(void)unlink(path);
	if (bind(fd, (struct sockaddr *)&sun, sizeof(sun)) == -1) {
		snprintf(err, errlen, "%s: %s", path, strerror(errno));
		close(fd);
		return -1;
	}
	return fd;
}

int
notify_recv(int fd, char *buf, size_t len)
{
	ssize_t	n;

	if (len == 0)
		return -1;
	n = recv(fd, buf, len - 1, MSG_DONTWAIT);
	if (n == -1)
		return errno == EAGAIN || errno == EWOULDBLOCK ||
		    errno == EINTR ? 0 : -1;
	buf[n] = '\0';
	return (int)n;
}

/* Send msg to the sockets of dir, all of them or those of name. */
static int
notify_send(const char *dir, const char *name, const char *msg, char *err,
    size_t errlen)
{
	struct sockaddr_un	 sun;
	struct dirent		*de;
	DIR			*d;
	char			 path[sizeof(sun.sun_path) + 1];
	size_t			 len = strlen(msg), nl, namelen;
	int			 fd, reached = 0;

	namelen = name != NULL ? strlen(name) : 0;
	if (len > NOTIFY_MSG_MAX) {
		snprintf(err, errlen, "notification longer than %d bytes",
		    NOTIFY_MSG_MAX);
		return -1;
	}
	if ((d = opendir(dir)) == NULL) {
		/* Nobody has ever waited: nobody to wake. */
		if (errno == ENOENT)
			return 0;
		snprintf(err, errlen, "%s: %s", dir, strerror(errno));
		return -1;
	}
	if ((fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0)) == -1) {
		snprintf(err, errlen, "socket: %s", strerror(errno));
		closedir(d);
		return -1;
	}
	while ((de = readdir(d)) != NULL) {
		nl = strlen(de->d_name);
		if (nl < 6 || strcmp(de->d_name + nl - 5, ".sock") != 0)
			continue;
		/* "<name>-<pid>.sock" (notify_listen()). */
		if (name != NULL && (strncmp(de->d_name, name, namelen) != 0 ||
		    de->d_name[namelen] != '-'))
			continue;
		if ((size_t)snprintf(path, sizeof(path), "%s/%s", dir,
		    de->d_name) >= sizeof(path) ||
		    notify_addr(&sun, path) == -1)
			continue;
		if (sendto(fd, msg, len, MSG_DONTWAIT, (struct sockaddr *)&sun,
		    sizeof(sun)) == (ssize_t)len) {
			reached++;
			continue;
		}
		/* Bound by nobody: its process is gone. */
		if (errno == ECONNREFUSED)
			(void)unlink(path);
	}
	close(fd);
	closedir(d);
	return reached;
}

int
notify_post(const char *dir, const char *msg, char *err, size_t errlen)
{
	return notify_send(dir, NULL, msg, err, errlen);
}

int
notify_post_name(const char *dir, const char *name, const char *msg,
    char *err, size_t errlen)
{
	if (name == NULL || *name == '\0' || strchr(name, '/') != NULL) {
		snprintf(err, errlen, "bad listener name");
		return -1;
	}
	return notify_send(dir, name, msg, err, errlen);
}

void
notify_close(int fd, const char *path)
{
	if (fd != -1)
		close(fd);
	if (path != NULL && path[0] != '\0')
		(void)unlink(path);
}
