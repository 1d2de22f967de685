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
 * livemail(1): the command line. Common flags first, then a subcommand
 * from the table below.
 */

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cmdline.h"
#include "log.h"

struct cli_command {
	const char	*name;
	int		(*fn)(struct cli *, int, char *[]);
	const char	*usage;
};

static const struct cli_command cli_commands[] = {
	{ "user", cmd_user, "user add --msisdn MSISDN --pin PIN "
	    "[--email ADDR --password PW] | user list | "
	    "user verify --email ADDR | --msisdn MSISDN" },
	{ "character", cmd_character, "character add --owner MSISDN "
	    "--name NAME --photo FILE --mask FILE [--public] [--voice V] | "
	    "character list" },
	{ "send", cmd_send, "send --from MSISDN --character ID --text TEXT "
	    "[--to RECIPIENT] [--voice V]" },
	{ "status", cmd_status, "status MESSAGE-ID" },
	{ "db", cmd_db, "db migrate | db check | db copy --to URI" },
	{ "mask", cmd_mask, "mask --photo FILE" },
	{ "adapt", cmd_adapt, "adapt --photo FILE --mask FILE --out DIR "
	    "[--model FILE]" },
	{ "render", cmd_render, "render --model DIR --out FILE.png "
	    "[--size WxH] [--mode photo|face|3d] [--fap FILE --frame N] "
	    "[--texture FILE]" },
	{ "say", cmd_say, "say --model DIR --text TEXT --out FILE "
	    "[--out FILE ...] [--voice V] [--size WxH|photo] [--fps N] "
	    "[--mode photo|3d]" },
	{ "play", cmd_play, "play --model DIR --fap FILE --out FILE "
	    "[--out FILE ...] [--size WxH|photo] [--mode photo|3d]" },
	{ "fap", cmd_fap, "fap --in FILE --out FILE.fba|FILE.fap "
	    "[--lossless]" },
	{ "run", cmd_run, "run" },
};

static void
usage_print(FILE *fp)
{
	size_t	i;

	fprintf(fp, "usage: livemail [-dnv] [-D dir] [-f file] "
	    "[-u base-url] command [args]\n");
	fprintf(fp, "       livemail help [command] | -h | --help\n");
	for (i = 0; i < sizeof(cli_commands) / sizeof(cli_commands[0]); i++)
		fprintf(fp, "       livemail %s\n", cli_commands[i].usage);
}

static void __attribute__((noreturn))
usage(void)
{
	usage_print(stderr);
	exit(CLI_USAGE);
}

static const struct cli_command *
command_find(const char *name)
{
	size_t	i;

	for (i = 0; i < sizeof(cli_commands) / sizeof(cli_commands[0]); i++)
		if (strcmp(name, cli_commands[i].name) == 0)
			return &cli_commands[i];
	return NULL;
}

static int
is_help(const char *arg)
{
	return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0;
}

/*
 * "help [command]", "COMMAND --help" and "COMMAND VERB --help" (user add
 * --help): the usage on stdout, exit 0. Returns -1 if argv asks none.
 */
static int
help(int argc, char *argv[])
{
	const struct cli_command	*c;
	const char			*name;

	if (strcmp(argv[0], "help") == 0) {
		if (argc == 1) {
			usage_print(stdout);
			return CLI_OK;
		}
		name = argv[1];
	} else if ((argc >= 2 && is_help(argv[1])) || (argc >= 3 &&
	    argv[1][0] != '-' && is_help(argv[2])))
		name = argv[0];
	else
		return -1;
	if ((c = command_find(name)) == NULL) {
		fprintf(stderr, "livemail: unknown command \"%s\"\n", name);
		usage();
	}
	printf("usage: livemail %s\n", c->usage);
	return CLI_OK;
}

int
main(int argc, char *argv[])
{
	struct cmdline	 cl;
	struct cli	 cli;
	const struct cli_command	*c;
	char		 err[1024];
	int		 ch;

	memset(&cl, 0, sizeof(cl));
	memset(&cli, 0, sizeof(cli));
	cli.progname = "livemail";
	if (argc >= 2 && is_help(argv[1])) {
		usage_print(stdout);
		return CLI_OK;
	}
	/* "+": stop at the subcommand, whose options are its own. */
	while ((ch = getopt(argc, argv, "+" CMDLINE_COMMON_OPTS)) != -1)
		if (!cmdline_common(&cl, ch, optarg))
			usage();
	argc -= optind;
	argv += optind;
	if (argc >= 1 && (ch = help(argc, argv)) != -1)
		return ch;
	log_init("livemail", 1, cl.verbose);
	if (cmdline_conf(&cl, &cli.conf, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		return CLI_FAIL;
	}
	cli.verbose = cl.verbose;
	if (cl.check_only) {
		fprintf(stderr, "configuration OK\n");
		return CLI_OK;
	}
	if (argc < 1)
		usage();
	if ((c = command_find(argv[0])) != NULL) {
		optind = 1;	/* reset getopt for the subcommand */
		return c->fn(&cli, argc, argv);
	}
	fprintf(stderr, "livemail: unknown command \"%s\"\n", argv[0]);
	usage();
}
