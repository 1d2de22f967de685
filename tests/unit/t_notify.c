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

/* core/base/notify.c: wake-ups over unix datagram sockets in a folder. */

#include <sys/stat.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "notify.h"
#include "tap.h"

int
main(void)
{
	char		 tmpl[] = "/tmp/t_notify.XXXXXX", dir[256], path[256];
	char		 path2[256], buf[NOTIFY_MSG_MAX + 1], err[256];
	char		 longdir[300];
	struct stat	 st;
	int		 fd, fd2;

	if (mkdtemp(tmpl) == NULL)
		return 1;
	notify_dir(tmpl, dir, sizeof(dir));
	tap_ok(strstr(dir, "/notify") != NULL, "folder inside data: %s", dir);
	tap_ok(notify_post(dir, "abc", err, sizeof(err)) == 0,
	    "nobody waits yet: nobody reached");
	fd = notify_listen(dir, "gateway", path, sizeof(path), err,
	    sizeof(err));
	tap_ok(fd >= 0 && stat(path, &st) == 0 && S_ISSOCK(st.st_mode),
	    "listen binds a socket in the folder: %s", fd < 0 ? err : path);
	tap_ok(stat(dir, &st) == 0 && (st.st_mode & 0777) == 0700,
	    "the folder is made 0700");
	tap_ok(notify_recv(fd, buf, sizeof(buf)) == 0, "nothing pending");
	tap_ok(notify_post(dir, "ijjge36wmevccn3n3q6b7a4cfq", err,
	    sizeof(err)) == 1, "post reaches one socket");
	tap_ok(notify_recv(fd, buf, sizeof(buf)) == 26 &&
	    strcmp(buf, "ijjge36wmevccn3n3q6b7a4cfq") == 0,
	    "the token arrives");

	/* A listener whose process died: its file stays behind. */
	fd2 = notify_listen(dir, "dead", path2, sizeof(path2), err,
	    sizeof(err));
	close(fd2);
	tap_ok(stat(path2, &st) == 0, "a dead listener's file is left");
	tap_ok(notify_post(dir, "x", err, sizeof(err)) == 1,
	    "post reaches the live one only");
	tap_ok(stat(path2, &st) == -1, "and removes the dead one's file");
	tap_ok(notify_recv(fd, buf, sizeof(buf)) == 1, "the live one got it");
	memset(buf, 'a', sizeof(buf));
	buf[NOTIFY_MSG_MAX] = '\0';
	tap_ok(notify_post(dir, buf, err, sizeof(err)) == 1,
	    "a message of NOTIFY_MSG_MAX bytes");
	tap_ok(notify_recv(fd, buf, 10) == 9 && strlen(buf) == 9,
	    "recv cuts to its buffer");
	memset(longdir, 'm', sizeof(longdir) - 1);
	longdir[NOTIFY_MSG_MAX + 1] = '\0';
	tap_ok(notify_post(dir, longdir, err, sizeof(err)) == -1,
	    "a longer message is refused");

	/* A wake-up for one kind of daemon only (NOTIFY_MT). */
	fd2 = notify_listen(dir, "renderd", path2, sizeof(path2), err,
	    sizeof(err));
	tap_ok(notify_post_name(dir, NOTIFY_NAME_GATEWAY, NOTIFY_MT " 7", err,
	    sizeof(err)) == 1, "post_name reaches the gateway's socket only");
	tap_ok(notify_recv(fd, buf, sizeof(buf)) == 4 &&
	    strcmp(buf, "mt 7") == 0, "the gateway gets \"mt 7\"");
	tap_ok(notify_recv(fd2, buf, sizeof(buf)) == 0,
	    "renderd gets nothing");
	tap_ok(notify_post_name(dir, "gate", "x", err, sizeof(err)) == 0,
	    "a name is matched whole, not as a prefix");
	tap_ok(notify_post_name(dir, "../x", "x", err, sizeof(err)) == -1,
	    "a name with a slash is refused");
	tap_ok(notify_post(dir, "x", err, sizeof(err)) == 2 &&
	    notify_recv(fd2, buf, sizeof(buf)) == 1 &&
	    notify_recv(fd, buf, sizeof(buf)) == 1, "post still reaches all");
	notify_close(fd2, path2);

	memset(longdir, 'd', sizeof(longdir) - 1);
	longdir[0] = '/';
	longdir[sizeof(longdir) - 1] = '\0';
	tap_ok(notify_listen(longdir, "gateway", path2, sizeof(path2), err,
	    sizeof(err)) == -1, "a folder too long for sun_path: %s", err);
	notify_close(fd, path);
	tap_ok(stat(path, &st) == -1, "close removes the socket file");
	tap_ok(notify_post(dir, "x", err, sizeof(err)) == 0,
	    "nobody left to reach");
	rmdir(dir);
	rmdir(tmpl);
	return tap_done();
}
