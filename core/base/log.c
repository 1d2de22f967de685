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

/* The log API of core/base/log.h: stderr with a timestamp, or syslog. */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <syslog.h>
#include <time.h>
#include <unistd.h>

#include "log.h"

static const char	*log_progname = "livemail";
static int		 log_foreground = 1;
static int		 log_verbose;

void
log_init(const char *progname, int foreground, int verbose)
{
	log_progname = progname;
	log_foreground = foreground;
	log_verbose = verbose;
	if (!foreground)
		openlog(progname, LOG_PID | LOG_NDELAY, LOG_DAEMON);
	tzset();
}

void
log_setverbose(int verbose)
{
	log_verbose = verbose;
}

int
log_getverbose(void)
{
	return log_verbose;
}

void
log_vlog(enum log_level level, const char *fmt, va_list ap)
{
	static const char	*names[] = { "warn", "info", "debug" };
	static const int	 prio[] = { LOG_WARNING, LOG_INFO, LOG_DEBUG };
	char			 msg[2048], stamp[32];
	struct timespec		 ts;
	struct tm		 tm;

	if (level == LOG_LEVEL_DEBUG && log_verbose < 1)
		return;
	vsnprintf(msg, sizeof(msg), fmt, ap);
	if (!log_foreground) {
		syslog(prio[level], "%s", msg);
		return;
	}
	clock_gettime(CLOCK_REALTIME, &ts);
	gmtime_r(&ts.tv_sec, &tm);
	strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%S", &tm);
	fprintf(stderr, "%s.%03ldZ %s[%ld] %s %s\n", stamp,
	    ts.tv_nsec / 1000000, log_progname, (long)getpid(),
	    names[level], msg);
}

static void	log_with_errno(enum log_level, int, const char *, va_list)
		    __attribute__((format(printf, 3, 0)));

static void
log_with_errno(enum log_level level, int saved, const char *fmt,
    va_list ap)
{
	char	buf[1536], err[256];

	vsnprintf(buf, sizeof(buf), fmt, ap);
	log_quote(err, sizeof(err), strerror(saved));
	log_log(level, "%s error=%s", buf, err);
}

void
log_warn(const char *fmt, ...)
{
	va_list	ap;
	int	saved = errno;

	va_start(ap, fmt);
	log_with_errno(LOG_LEVEL_WARN, saved, fmt, ap);
	va_end(ap);
	errno = saved;
}

void
log_log(enum log_level level, const char *fmt, ...)
{
	va_list	ap;

	va_start(ap, fmt);
	log_vlog(level, fmt, ap);
	va_end(ap);
}

void
fatalx(const char *fmt, ...)
{
	va_list	ap;

	va_start(ap, fmt);
	log_vlog(LOG_LEVEL_WARN, fmt, ap);
	va_end(ap);
	exit(1);
}

const char *
log_quote(char *buf, size_t bufsz, const char *s)
{
	size_t		 i, o = 0;
	int		 bare = (*s != '\0');
	const char	*p;

	for (p = s; *p != '\0'; p++)
		if (*p == ' ' || *p == '"' || *p == '\\' || *p == '=' ||
		    (unsigned char)*p < 0x20 || *p == 0x7f)
			bare = 0;
	if (bufsz == 0)
		return buf;
	if (bare) {
		snprintf(buf, bufsz, "%s", s);
		return buf;
	}
	if (o + 1 < bufsz)
		buf[o++] = '"';
	for (i = 0; s[i] != '\0' && o + 3 < bufsz; i++) {
		unsigned char	c = (unsigned char)s[i];

		if (c == '"' || c == '\\') {
			buf[o++] = '\\';
			buf[o++] = (char)c;
		} else if (c < 0x20 || c == 0x7f) {
			if (o + 5 >= bufsz)
				break;
			o += (size_t)snprintf(buf + o, bufsz - o, "\\x%02x", c);
		} else
			buf[o++] = (char)c;
	}
	if (o + 1 < bufsz)
		buf[o++] = '"';
	buf[o] = '\0';
	return buf;
}
