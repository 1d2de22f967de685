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
 * livemail db copy --to postgresql://...: the embedded store (the
 * configuration's, or the data folder's livemail.db), media included,
 * onto an empty PostgreSQL database, each checked with store_check()
 * after the copy.
 */

#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "cmdline.h"
#include "conf.h"
#include "store.h"

/* store_check() of s, said on stdout as "NAME: ok" or on stderr. */
static int
cmd_db_checked(struct store *s, const char *name)
{
	char	err[1024];
	int	n;

	if ((n = store_check(s, err, sizeof(err))) == 0) {
		printf("%s: ok\n", name);
		return 0;
	}
	fprintf(stderr, "livemail: %s: %d problem%s: %s\n", name, n,
	    n == 1 ? "" : "s", err);
	return -1;
}

int
cmd_db_copy(struct cli *cli, int argc, char *argv[])
{
	struct store	*from = NULL, *to = NULL;
	char		 path[CONF_PATH + 32], err[1024];
	int		 rv = CLI_FAIL;

	if (argc != 3 || strcmp(argv[1], "--to") != 0 ||
	    strncmp(argv[2], "postgresql://", 13) != 0) {
		fprintf(stderr, "usage: livemail db copy --to "
		    "postgresql://...\n");
		return CLI_USAGE;
	}
	cmdline_db_path(&cli->conf, path, sizeof(path));
	if (strncmp(path, "postgres", 8) == 0) {
		fprintf(stderr, "livemail: db copy: the store is already "
		    "PostgreSQL\n");
		return CLI_FAIL;
	}
	if ((from = store_open(path, err, sizeof(err))) == NULL ||
	    (to = store_open(argv[2], err, sizeof(err))) == NULL)
		fprintf(stderr, "livemail: %s\n", err);
	else if (store_transfer(from, to, err, sizeof(err)) == -1)
		fprintf(stderr, "livemail: %s\n", err);
	else if (cmd_db_checked(from, "sqlite") == 0 &&
	    cmd_db_checked(to, "postgresql") == 0)
		rv = CLI_OK;
	store_close(to);
	store_close(from);
	return rv;
}
