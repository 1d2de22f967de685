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
 * One log API for every program: one line per event, written as
 * "<id> <subsystem> <event> key=value ...", to stderr in the foreground
 * (-d) or to syslog when detached.
 */

#ifndef LM_LOG_H
#define LM_LOG_H

#include <stdarg.h>
#include <stddef.h>

#define LM_PRINTF(a, b) __attribute__((format(printf, a, b)))

enum log_level {
	LOG_LEVEL_WARN = 0,
	LOG_LEVEL_INFO = 1,
	LOG_LEVEL_DEBUG = 2
};

/* Start logging as progname; foreground logs to stderr, else syslog. */
void	log_init(const char *progname, int foreground, int verbose);

/* Change verbosity: 0 warnings and info, 1 adds debug. */
void	log_setverbose(int verbose);
int	log_getverbose(void);

/* log_warn appends ": strerror(errno)"; the x forms do not. */
void	log_warn(const char *fmt, ...) LM_PRINTF(1, 2);
void	log_log(enum log_level level, const char *fmt, ...) LM_PRINTF(2, 3);
/* Macros over log_log: a variadic function cannot pass its arguments on. */
#define log_warnx(...)	log_log(LOG_LEVEL_WARN, __VA_ARGS__)
#define log_info(...)	log_log(LOG_LEVEL_INFO, __VA_ARGS__)
#define log_debug(...)	log_log(LOG_LEVEL_DEBUG, __VA_ARGS__)
void	log_vlog(enum log_level level, const char *fmt, va_list ap)
	    LM_PRINTF(2, 0);

/*
 * Only programs call this, at start-up or on a broken invariant: the
 * library returns errors instead.
 */
void	fatalx(const char *fmt, ...) LM_PRINTF(1, 2)
	    __attribute__((noreturn));

/*
 * Copy s into buf quoted for a key=value field: bare when it has no
 * space, quote, backslash or control character, else in double quotes
 * with those escaped. Truncates to fit; returns buf.
 */
const char *log_quote(char *buf, size_t bufsz, const char *s);

#endif
