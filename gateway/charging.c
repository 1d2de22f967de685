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

/* The charging log: CSV lines appended with one write each. */

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "charging.h"

const char	charging_header[] =
    "time,event,id,msisdn,peer,channel,parts,status,via\n";

struct charging {
	int	fd;
	char	path[1024];
};

/* Append field f to buf at *off, quoted when it must be. */
static int
charging_field(char *buf, size_t len, size_t *off, const char *f, int comma)
{
	size_t	i;
	int	quote;

	if (f == NULL)
		f = "";
	quote = strpbrk(f, ",\"\r\n") != NULL;
	if (*off + strlen(f) * 2 + 4 >= len)
		return -1;
	if (comma)
		buf[(*off)++] = ',';
	if (quote)
		buf[(*off)++] = '"';
	for (i = 0; f[i] != '\0'; i++) {
		if (f[i] == '"')
			buf[(*off)++] = '"';
		buf[(*off)++] = f[i];
	}
	if (quote)
		buf[(*off)++] = '"';
	buf[*off] = '\0';
	return 0;
}

int
charging_format(const struct charging_rec *r, char *buf, size_t len)
{
	struct tm	tm;
	char		when[32], id[24], parts[16];
	size_t		off = 0;

	if (gmtime_r(&r->when, &tm) == NULL ||
	    strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", &tm) == 0)
		return -1;
	snprintf(id, sizeof(id), "%lld", (long long)r->id);
	snprintf(parts, sizeof(parts), "%d", r->parts);
	if (charging_field(buf, len, &off, when, 0) == -1 ||
	    charging_field(buf, len, &off, r->event, 1) == -1 ||
	    charging_field(buf, len, &off, id, 1) == -1 ||
	    charging_field(buf, len, &off, r->msisdn, 1) == -1 ||
	    charging_field(buf, len, &off, r->peer, 1) == -1 ||
	    charging_field(buf, len, &off, r->channel, 1) == -1 ||
	    charging_field(buf, len, &off, parts, 1) == -1 ||
	    charging_field(buf, len, &off, r->status, 1) == -1 ||
	    charging_field(buf, len, &off, r->via, 1) == -1 ||
	    off + 2 > len)
		return -1;
	buf[off++] = '\n';
	buf[off] = '\0';
	return (int)off;
}

static int
charging_openfd(struct charging *c, char *err, size_t errlen)
{
	off_t	end;

	c->fd = open(c->path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC,
	    0640);
	if (c->fd == -1) {
		snprintf(err, errlen, "%s: %s", c->path, strerror(errno));
		return -1;
	}
	if ((end = lseek(c->fd, 0, SEEK_END)) == 0 &&
	    write(c->fd, charging_header, sizeof(charging_header) - 1) !=
	    (ssize_t)(sizeof(charging_header) - 1)) {
		snprintf(err, errlen, "%s: %s", c->path, strerror(errno));
		close(c->fd);
		c->fd = -1;
		return -1;
	}
	return 0;
}

struct charging *
charging_open(const char *path, char *err, size_t errlen)
{
	struct charging	*c;

	if ((c = calloc(1, sizeof(*c))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (snprintf(c->path, sizeof(c->path), "%s", path) >=
	    (int)sizeof(c->path)) {
		snprintf(err, errlen, "%s: path too long", path);
		free(c);
		return NULL;
	}
	if (charging_openfd(c, err, errlen) == -1) {
		free(c);
		return NULL;
	}
	return c;
}

int
charging_write(struct charging *c, const struct charging_rec *r)
{
	char	line[CHARGING_LINE_MAX];
	int	n;

	if (c == NULL || c->fd == -1)
		return -1;
	if ((n = charging_format(r, line, sizeof(line))) == -1)
		return -1;
	return write(c->fd, line, (size_t)n) == n ? 0 : -1;
}

int
charging_reopen(struct charging *c, char *err, size_t errlen)
{
	if (c->fd != -1)
		close(c->fd);
	return charging_openfd(c, err, errlen);
}

void
charging_close(struct charging *c)
{
	if (c == NULL)
		return;
	if (c->fd != -1)
		close(c->fd);
	free(c);
}
