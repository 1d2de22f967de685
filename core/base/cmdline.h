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
 * The flags every LiveMail program takes before its own: -f FILE, -D DIR,
 * -u BASE_URL, -d, -v, -n (livemail(1)); and the start-up they imply.
 */

#ifndef LM_CMDLINE_H
#define LM_CMDLINE_H

#include "conf.h"

#define CMDLINE_COMMON_OPTS	"f:D:u:dvn"

struct cmdline {
	const char	*conf_file;	/* -f */
	const char	*data_dir;	/* -D */
	const char	*base_url;	/* -u */
	int		 foreground;	/* -d */
	int		 verbose;	/* -v, repeatable */
	int		 check_only;	/* -n */
};

/* Record common option ch; 1 if it was one, 0 if not. */
int	cmdline_common(struct cmdline *, int ch, const char *arg);

/*
 * Build the configuration: defaults, then the file of -f, then -D and
 * -u. -1 with "file:line: reason" or the bad flag in err.
 */
int	cmdline_conf(const struct cmdline *, struct conf *, char *err,
	    size_t errlen);

/* The path of the database inside the data folder. */
void	cmdline_db_path(const struct conf *, char *buf, size_t len);

/* Create the data folder (and its parents) if missing; -1 on failure. */
int	cmdline_data_dir(const struct conf *, char *err, size_t errlen);

#endif
