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
 * livemail(1): the subcommands. Each takes its own argv (argv[0] is the
 * subcommand name), parses its options with getopt_long, and returns the
 * exit status: 0 done, 1 runtime failure, 2 bad input or usage. Errors
 * go to stderr as one line naming the file and the problem.
 */

#ifndef LM_CLI_H
#define LM_CLI_H

#include <stddef.h>
#include <stdint.h>

#include "conf.h"

#define CLI_OK		0
#define CLI_FAIL	1
#define CLI_USAGE	2
#define CLI_NOFACE	3	/* livemail mask: no face found (issue 17) */

struct cli {
	struct conf	 conf;		/* after -f, -D, -u */
	int		 verbose;
	const char	*progname;
};

/*
 * Read at most max bytes of the file (or pipe) at path. Returns 0, or
 * CLI_USAGE (missing, a folder, too large) or CLI_FAIL with the reason in
 * err, for the caller to print after the file's name.
 */
int	cli_read_input(const char *path, size_t max, uint8_t **buf,
	    size_t *len, char *err, size_t errlen);

/* A command's long option: its argument kept in *arg, or else *flag = 1. */
struct cli_opt {
	const char	  *name;
	const char	 **arg;		/* required_argument; NULL: a flag */
	int		  *flag;	/* no_argument */
};

/*
 * getopt_long(3) over opts (at most CLI_OPTS_MAX, ended by a NULL name),
 * each argument kept where its entry says. Returns 0 with optind after
 * the options, or -1 at the first unknown option or missing argument
 * (getopt has said which).
 */
#define CLI_OPTS_MAX	16
int	cli_opts(int argc, char *argv[], const struct cli_opt *opts);

/*
 * FFmpeg's messages up to level (AV_LOG_*) through core/log.c, less a
 * known false alarm (cli/cli_env.c).
 */
void	cli_av_log(int level);

/*
 * Start espeak-ng with voice and refuse it unless espeak-ng lists it (it
 * would fall back to another): 0, or -1 having said why on stderr.
 */
int	cli_voice(const char *voice);

int	cmd_adapt(struct cli *, int, char *[]);		/* cli/cmd_adapt.c */
int	cmd_render(struct cli *, int, char *[]);	/* cli/cmd_render.c */
int	cmd_mask(struct cli *, int, char *[]);		/* cli/cmd_mask.c */
int	cmd_say(struct cli *, int, char *[]);		/* cli/cmd_say.c */
int	cmd_play(struct cli *, int, char *[]);		/* cli/cmd_say.c */
int	cmd_user(struct cli *, int, char *[]);		/* cli/cmd_store.c */
int	cmd_character(struct cli *, int, char *[]);	/* cli/cmd_store.c */
int	cmd_db(struct cli *, int, char *[]);		/* cli/cmd_store.c */
int	cmd_db_copy(struct cli *, int, char *[]);	/* cli/cmd_db.c */
int	cmd_send(struct cli *, int, char *[]);		/* cli/cmd_store.c */
int	cmd_status(struct cli *, int, char *[]);	/* cli/cmd_store.c */
int	cmd_run(struct cli *, int, char *[]);		/* cli/cmd_run.c */
int	cmd_fap(struct cli *, int, char *[]);		/* cli/cmd_fap.c */

#endif
