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
 * bench_linep: livemail-gateway's line protocol under load. Holds many
 * idle connections and reports the gateway's resident memory per
 * connection, then the request rate of PING and LIST over 100
 * connections, each sending its next request when the reply is in.
 *
 *   bench_linep [-g gateway] [-n idle] [-c conns] [-t seconds]
 */

#include <sys/epoll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <netinet/in.h>
#include <netinet/tcp.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"
#include "clock.h"
#include "store.h"

#define INFLIGHT	256	/* connects not yet greeted */

struct conn {
	int	fd;
	size_t	got;
	char	buf[512];
};

static struct sockaddr_in	addr;

static long
rss_kib(pid_t pid)
{
	char	path[64], line[256];
	FILE	*fp;
	long	 kb = -1;

	snprintf(path, sizeof(path), "/proc/%ld/status", (long)pid);
	if ((fp = fopen(path, "r")) == NULL)
		return -1;
	while (fgets(line, sizeof(line), fp) != NULL)
		if (sscanf(line, "VmRSS: %ld", &kb) == 1)
			break;
	fclose(fp);
	return kb;
}

/* Fewer idle connections than this: their memory is not judged. */
#define BENCH_LINEP_JUDGE	1000

static int
free_port(void)
{
	struct sockaddr_in	sin;
	socklen_t		len = sizeof(sin);
	int			fd = socket(AF_INET, SOCK_STREAM, 0), port;

	memset(&sin, 0, sizeof(sin));
	sin.sin_family = AF_INET;
	sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	if (bind(fd, (struct sockaddr *)&sin, sizeof(sin)) == -1 ||
	    getsockname(fd, (struct sockaddr *)&sin, &len) == -1)
		exit(1);
	port = ntohs(sin.sin_port);
	close(fd);
	return port;
}

static int
dial(int block)
{
	int	fd = socket(AF_INET, SOCK_STREAM | (block ? 0 : SOCK_NONBLOCK),
		    0), one = 1;

	if (fd == -1)
		return -1;
	setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
	if (connect(fd, (struct sockaddr *)&addr, sizeof(addr)) == -1 &&
	    errno != EINPROGRESS) {
		close(fd);
		return -1;
	}
	return fd;
}

/* Read into c; 1 when the reply (ending in end) is complete. */
static int
conn_read(struct conn *c, const char *end)
{
	ssize_t	n;
	size_t	el = strlen(end);

	while ((n = read(c->fd, c->buf + c->got, sizeof(c->buf) - 1 -
	    c->got)) > 0) {
		c->got += (size_t)n;
		c->buf[c->got] = '\0';
		if (c->got >= el && strcmp(c->buf + c->got - el, end) == 0)
			return 1;
		if (c->got == sizeof(c->buf) - 1)
			c->got = 0;	/* only the end matters */
	}
	if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK))
		return -1;
	return 0;
}

static int
wait_ready(void)
{
	double	end = clock_mono_sec() + 10;
	int	fd;

	while (clock_mono_sec() < end) {
		if ((fd = dial(1)) != -1) {
			close(fd);
			return 0;
		}
		usleep(20000);
	}
	return -1;
}

/* Open n connections and read each greeting; the fds go into fds. */
static int
hold(int n, int *fds)
{
	struct epoll_event	 ev, evs[256];
	struct conn		*c = calloc((size_t)n, sizeof(*c));
	int			 ep = epoll_create1(0), opened = 0;
	int			 inflight = 0, greeted = 0, i, k, r;
	double			 end = clock_mono_sec() + 60;

	while (greeted < n && clock_mono_sec() < end) {
		while (inflight < INFLIGHT && opened < n) {
			if ((c[opened].fd = dial(0)) == -1)
				return greeted;
			ev.events = EPOLLIN;
			ev.data.u32 = (uint32_t)opened;
			epoll_ctl(ep, EPOLL_CTL_ADD, c[opened].fd, &ev);
			opened++;
			inflight++;
		}
		k = epoll_wait(ep, evs, 256, 1000);
		for (i = 0; i < k; i++) {
			struct conn	*cc = &c[evs[i].data.u32];

			if ((r = conn_read(cc, "\r\n")) == 0)
				continue;
			epoll_ctl(ep, EPOLL_CTL_DEL, cc->fd, NULL);
			inflight--;
			if (r == 1 && strncmp(cc->buf, "LM 1 ", 5) == 0) {
				fds[greeted++] = cc->fd;
			} else {
				fprintf(stderr, "bench_linep: refused: %.40s\n",
				    cc->buf);
				close(cc->fd);
				n--;
			}
		}
	}
	close(ep);
	free(c);
	return greeted;
}

/* Closed-loop request rate of req over nconn connections for secs. */
static double
rate(const char *req, const char *end, int nconn, double secs)
{
	struct epoll_event	 ev, evs[256];
	struct conn		*c = calloc((size_t)nconn, sizeof(*c));
	int			*fds = calloc((size_t)nconn, sizeof(int));
	int			 ep = epoll_create1(0), i, k, r;
	long			 done = 0, fails = 0;
	double			 t0, t1;

	if (hold(nconn, fds) != nconn) {
		fprintf(stderr, "bench_linep: could not open %d\n", nconn);
		exit(1);
	}
	for (i = 0; i < nconn; i++) {
		c[i].fd = fds[i];
		ev.events = EPOLLIN;
		ev.data.u32 = (uint32_t)i;
		epoll_ctl(ep, EPOLL_CTL_ADD, c[i].fd, &ev);
		if (write(c[i].fd, req, strlen(req)) == -1)
			fails++;
	}
	t0 = clock_mono_sec();
	t1 = t0 + secs;
	while (clock_mono_sec() < t1) {
		k = epoll_wait(ep, evs, 256, 100);
		for (i = 0; i < k; i++) {
			struct conn	*cc = &c[evs[i].data.u32];

			if ((r = conn_read(cc, end)) == 0)
				continue;
			if (r == -1) {
				fails++;
				epoll_ctl(ep, EPOLL_CTL_DEL, cc->fd, NULL);
				continue;
			}
			done++;
			cc->got = 0;
			if (write(cc->fd, req, strlen(req)) == -1)
				fails++;
		}
	}
	t1 = clock_mono_sec();
	for (i = 0; i < nconn; i++)
		close(c[i].fd);
	close(ep);
	free(c);
	free(fds);
	if (fails)
		fprintf(stderr, "bench_linep: %ld failures\n", fails);
	return (double)done / (t1 - t0);
}

static void
setup(const char *data)
{
	struct store_character	 c;
	struct store		*s;
	char			 path[1024], err[1024];
	int64_t			 uid;
	int			 i;
	FILE			*fp;

	snprintf(path, sizeof(path), "%s/livemail.db", data);
	if ((s = store_open(path, err, sizeof(err))) == NULL) {
		fprintf(stderr, "bench_linep: %s\n", err);
		exit(1);
	}
	store_user_add(s, "+385990000001", NULL, "", NULL, &uid);
	for (i = 0; i < 5; i++) {
		memset(&c, 0, sizeof(c));
		c.owner = uid;
		c.public = 1;
		snprintf(c.name, sizeof(c.name), "Character %d", i + 1);
		store_character_add(s, &c);
	}
	store_close(s);
	snprintf(path, sizeof(path), "%s/gw.conf", data);
	if ((fp = fopen(path, "w")) == NULL)
		exit(1);
	fprintf(fp, "limits {\n\trate-limits no\n}\n");
	fclose(fp);
}

/*
 * Until the gateway's log (path) says the landmark model it loads at
 * start-up is loaded or unavailable (at most 60 s): its ~95 MB are not
 * the connections'.
 */
static void
wait_model(const char *path)
{
	char	 line[512];
	FILE	*fp;
	int	 i, found = 0;

	for (i = 0; i < 600 && !found; i++) {
		if ((fp = fopen(path, "r")) != NULL) {
			while (!found && fgets(line, sizeof(line), fp) != NULL)
				found = strstr(line, "landmark-model ") != NULL;
			fclose(fp);
		}
		if (!found)
			usleep(100000);
	}
}

int
main(int argc, char *argv[])
{
	const char	*gateway = "./livemail-gateway";
	char		 data[] = "/tmp/bench_linep.XXXXXX", conf[64];
	char		 lflag[64], hflag[64], cflag[64], cmd[128], glog[64];
	struct rlimit	 rl;
	pid_t		 pid;
	long		 before, after;
	double		 per, t0;
	int		 n = 10000, nconn = 100, lport, *fds, held, i;
	double		 secs = 2;
	const struct bench_opt	 opts[] = {
		{ .ch = 'g', .s = &gateway }, { .ch = 'n', .i = &n },
		{ .ch = 'c', .i = &nconn }, { .ch = 't', .d = &secs },
		{ .ch = 0 }
	};

	if (bench_getopt(argc, argv, opts, "usage: bench_linep [-g gateway] "
	    "[-n idle] [-c conns] [-t seconds]\n") == -1)
		return 2;
	if (getrlimit(RLIMIT_NOFILE, &rl) == 0) {
		rl.rlim_cur = rl.rlim_max;
		setrlimit(RLIMIT_NOFILE, &rl);
	}
	signal(SIGPIPE, SIG_IGN);
	if (mkdtemp(data) == NULL)
		return 1;
	setup(data);
	snprintf(conf, sizeof(conf), "%s/gw.conf", data);
	snprintf(glog, sizeof(glog), "%s/gw.log", data);
	lport = free_port();
	snprintf(lflag, sizeof(lflag), "127.0.0.1:%d", lport);
	snprintf(hflag, sizeof(hflag), "127.0.0.1:%d", free_port());
	snprintf(cflag, sizeof(cflag), "127.0.0.1:%d", free_port());
	memset(&addr, 0, sizeof(addr));
	addr.sin_family = AF_INET;
	addr.sin_port = htons((uint16_t)lport);
	addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	if ((pid = fork()) == 0) {
		int	logfd = open(glog, O_WRONLY | O_CREAT | O_TRUNC, 0600);

		dup2(logfd, 2);
		execl(gateway, gateway, "-d", "-f", conf, "-D", data, "-L",
		    lflag, "-H", hflag, "-C", cflag, (char *)NULL);
		_exit(127);
	}
	if (wait_ready() == -1) {
		fprintf(stderr, "bench_linep: %s did not start\n", gateway);
		return 1;
	}
	wait_model(glog);
	/* Warm up the allocator and the store on one connection. */
	rate("LIST\r\n", "\r\n.\r\n", 1, 0.2);
	usleep(200000);

	before = rss_kib(pid);
	fds = calloc((size_t)n, sizeof(int));
	t0 = clock_mono_sec();
	held = hold(n, fds);
	t0 = clock_mono_sec() - t0;
	usleep(500000);
	after = rss_kib(pid);
	per = held ? (after - before) * 1024.0 / held : 0;
	printf("idle connections held: %d of %d (opened in %.2f s)\n", held,
	    n, t0);
	printf("gateway RSS: %ld KiB before, %ld KiB after: %.0f bytes "
	    "(%.2f KiB) per connection\n", before, after, per, per / 1024);
	for (i = 0; i < held; i++)
		close(fds[i]);
	free(fds);
	usleep(500000);

	printf("PING at %d connections: %.0f requests/s\n", nconn,
	    rate("PING\r\n", "\r\n", nconn, secs));
	printf("LIST at %d connections: %.0f requests/s (5 characters)\n",
	    nconn, rate("LIST\r\n", "\r\n.\r\n", nconn, secs));

	kill(pid, SIGTERM);
	waitpid(pid, NULL, 0);
	snprintf(cmd, sizeof(cmd), "rm -rf %s", data);
	if (system(cmd) != 0)
		return 1;
	if (held != n)
		return 1;
	/*
	 * Under 1000 connections one arena or page of the gateway's heap
	 * (or a sanitizer's red zones) outweighs them: the figure is
	 * printed, not judged.
	 */
	if (n < BENCH_LINEP_JUDGE) {
		printf("per-connection target (<= 10 KiB) judged from %d "
		    "connections only\n", BENCH_LINEP_JUDGE);
		return 0;
	}
	printf("per-connection target <= 10 KiB: %s\n", per <= 10 * 1024 ?
	    "met" : "missed");
	return per <= 10 * 1024 ? 0 : 1;
}
