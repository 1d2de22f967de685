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
 * livemail run: start every daemon in the foreground for the embedded
 * default (one data folder, one SQLite file), print where they listen,
 * restart one that dies, and stop them all on SIGINT or SIGTERM.
 */

#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cmdline.h"
#include "log.h"
#include "store.h"

struct run_child {
	const char	*prog;
	pid_t		 pid;
	time_t		 started;
	int		 restarts;
};

static volatile sig_atomic_t	run_quit;

static void
run_signal(int sig)
{
	(void)sig;
	run_quit = 1;
}

/* The folder of our own executable: the daemons are installed beside. */
static void
run_progdir(char *buf, size_t len)
{
	char	self[PATH_MAX];
	ssize_t	n;

	n = readlink("/proc/self/exe", self, sizeof(self) - 1);
	if (n > 0) {
		self[n] = '\0';
		*strrchr(self, '/') = '\0';
		snprintf(buf, len, "%s", self);
	} else
		snprintf(buf, len, "%s", LM_BINDIR);
}

static pid_t
run_spawn(const char *dir, const char *prog, struct cli *cli,
    const char *conf_file)
{
	char	path[PATH_MAX + 64];
	char	*argv[16];
	int	argc = 0;
	pid_t	pid;

	snprintf(path, sizeof(path), "%s/%s", dir, prog);
	if (access(path, X_OK) == -1)
		snprintf(path, sizeof(path), "%s/%s", LM_SBINDIR, prog);
	argv[argc++] = path;
	argv[argc++] = "-d";
	if (cli->verbose)
		argv[argc++] = "-v";
	if (conf_file != NULL) {
		argv[argc++] = "-f";
		argv[argc++] = (char *)conf_file;
	}
	argv[argc++] = "-D";
	argv[argc++] = cli->conf.data_dir;
	argv[argc++] = "-u";
	argv[argc++] = cli->conf.base_url;
	argv[argc] = NULL;
	if ((pid = fork()) == -1)
		return -1;
	if (pid == 0) {
		execv(path, argv);
		fprintf(stderr, "livemail run: %s: %s\n", path,
		    strerror(errno));
		_exit(127);
	}
	return pid;
}

int
cmd_run(struct cli *cli, int argc, char *argv[])
{
	struct run_child	 kids[] = {
		{ "livemail-renderd", 0, 0, 0 },
		{ "livemail-wapd", 0, 0, 0 },
		{ "livemail-gateway", 0, 0, 0 },
	};
	const size_t		 nkids = sizeof(kids) / sizeof(kids[0]);
	struct sigaction	 sa;
	struct store		*s;
	const char		*conf_file;
	char			 dir[PATH_MAX], db[CONF_PATH + 32], err[1024];
	size_t			 i;
	int			 status;
	pid_t			 pid;

	(void)argv;
	if (argc != 1) {
		fprintf(stderr, "usage: livemail run\n");
		return CLI_USAGE;
	}
	/* Migrate once here so the daemons never race to create tables. */
	if (cmdline_data_dir(&cli->conf, err, sizeof(err)) == -1) {
		fprintf(stderr, "livemail: %s\n", err);
		return CLI_FAIL;
	}
	cmdline_db_path(&cli->conf, db, sizeof(db));
	if ((s = store_open(db, err, sizeof(err))) == NULL) {
		fprintf(stderr, "livemail: %s\n", err);
		return CLI_FAIL;
	}
	store_close(s);
	conf_file = cli->conf.path[0] ? cli->conf.path : NULL;
	run_progdir(dir, sizeof(dir));

	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = run_signal;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);

	for (i = 0; i < nkids; i++) {
		kids[i].pid = run_spawn(dir, kids[i].prog, cli, conf_file);
		kids[i].started = time(NULL);
	}
	printf("LiveMail is running (data in %s)\n"
	    "  web and WAP:    %s/\n"
	    "  WAP (WML):      %s/ with Accept: text/vnd.wap.wml\n"
	    "  line protocol:  %s:%d (telnet or nc)\n"
	    "  gateway HTTP:   http://%s:%d/lmp\n"
	    "  carrier hooks:  http://%s:%d/kannel/mo, /kannel/dlr, /mm7\n"
	    "Stop with Ctrl-C.\n", cli->conf.data_dir, cli->conf.base_url,
	    cli->conf.base_url, cli->conf.gateway.line_listen.host,
	    cli->conf.gateway.line_listen.port,
	    cli->conf.gateway.http_listen.host,
	    cli->conf.gateway.http_listen.port,
	    cli->conf.gateway.carrier_listen.host,
	    cli->conf.gateway.carrier_listen.port);
	fflush(stdout);

	while (!run_quit) {
		pid = waitpid(-1, &status, 0);
		if (pid == -1) {
			if (errno == EINTR)
				continue;
			break;
		}
		for (i = 0; i < nkids; i++) {
			if (kids[i].pid != pid)
				continue;
			kids[i].pid = 0;
			if (run_quit)
				break;
			log_warnx("run %s exited status=%d", kids[i].prog,
			    WIFEXITED(status) ? WEXITSTATUS(status) :
			    128 + WTERMSIG(status));
			/* A daemon that dies at once is broken: stop. */
			if (time(NULL) - kids[i].started < 2 &&
			    ++kids[i].restarts > 3) {
				log_warnx("run %s keeps failing; stopping",
				    kids[i].prog);
				run_quit = 1;
				break;
			}
			sleep(1);
			kids[i].pid = run_spawn(dir, kids[i].prog, cli,
			    conf_file);
			kids[i].started = time(NULL);
		}
	}
	for (i = 0; i < nkids; i++)
		if (kids[i].pid > 0)
			kill(kids[i].pid, SIGTERM);
	while (waitpid(-1, &status, 0) > 0 || errno == EINTR)
		;
	return CLI_OK;
}
