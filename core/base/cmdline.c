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

/* The common flags of every program and the configuration they make. */

#include <sys/stat.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cmdline.h"

int
cmdline_common(struct cmdline *cl, int ch, const char *arg)
{
	switch (ch) {
	case 'f':
		cl->conf_file = arg;
		return 1;
	case 'D':
		cl->data_dir = arg;
		return 1;
	case 'u':
		cl->base_url = arg;
		return 1;
	case 'd':
		cl->foreground = 1;
		return 1;
	case 'v':
		cl->verbose++;
		return 1;
	case 'n':
		cl->check_only = 1;
		return 1;
	}
	return 0;
}

int
cmdline_conf(const struct cmdline *cl, struct conf *c, char *err,
    size_t errlen)
{
	char	why[512], abs[CONF_PATH];

	conf_defaults(c);
	if (cl->conf_file != NULL &&
	    conf_load(c, cl->conf_file, err, errlen) == -1)
		return -1;
	if (cl->data_dir != NULL) {
		const char	*d = cl->data_dir;

		/* -D takes any path; the file's rule is for the file. */
		if (d[0] != '/' && d[0] != '.') {
			snprintf(abs, sizeof(abs), "./%s", d);
			d = abs;
		}
		if (conf_set_key(c, NULL, "data-dir", d, why,
		    sizeof(why)) == -1) {
			snprintf(err, errlen, "-D %s: %s", cl->data_dir, why);
			return -1;
		}
	}
	if (cl->base_url != NULL && conf_set_key(c, NULL, "base-url",
	    cl->base_url, why, sizeof(why)) == -1) {
		snprintf(err, errlen, "-u %s: %s", cl->base_url, why);
		return -1;
	}
	return 0;
}

void
cmdline_db_path(const struct conf *c, char *buf, size_t len)
{
	if (c->database[0] != '\0')
		snprintf(buf, len, "%s", c->database);
	else
		snprintf(buf, len, "%s/livemail.db", c->data_dir);
}

int
cmdline_data_dir(const struct conf *c, char *err, size_t errlen)
{
	char	path[CONF_PATH], *p;

	snprintf(path, sizeof(path), "%s", c->data_dir);
	for (p = path + 1; ; p++) {
		if (*p != '/' && *p != '\0')
			continue;
		{
			char	save = *p;

			*p = '\0';
			if (mkdir(path, 0750) == -1 && errno != EEXIST) {
				snprintf(err, errlen, "%s: %s", path,
				    strerror(errno));
				return -1;
			}
			*p = save;
		}
		if (*p == '\0')
			break;
	}
	return 0;
}
