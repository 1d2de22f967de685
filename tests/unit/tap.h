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
 * A small TAP producer for the unit tests: each check prints one
 * "ok N - name" or "not ok N - name" line; tap_done() prints the plan
 * and returns the exit status.
 */

#ifndef LM_TAP_H
#define LM_TAP_H

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int	tap_n, tap_failed;

static void __attribute__((format(printf, 2, 3)))
tap_ok(int cond, const char *fmt, ...)
{
	va_list	ap;

	tap_n++;
	if (!cond)
		tap_failed++;
	printf("%sok %d - ", cond ? "" : "not ", tap_n);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
	fflush(stdout);
}

static void __attribute__((format(printf, 1, 2), unused))
tap_diag(const char *fmt, ...)
{
	va_list	ap;

	printf("# ");
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
}

static void __attribute__((format(printf, 1, 2), unused))
tap_skip(const char *fmt, ...)
{
	va_list	ap;

	tap_n++;
	printf("ok %d # SKIP ", tap_n);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
}

static int
tap_done(void)
{
	printf("1..%d\n", tap_n);
	return tap_failed ? 1 : 0;
}

/*
 * A refusal: ok (what else the caller checks), rv -1 and err holding want;
 * the check "refuses NAME", and on failure what came instead.
 */
static void __attribute__((unused))
tap_refuses(int ok, int rv, const char *err, const char *want,
    const char *name)
{
	ok = ok && rv == -1 && strstr(err, want) != NULL;
	tap_ok(ok, "refuses %s", name);
	if (!ok)
		tap_diag("rv %d err \"%s\", want \"%s\"", rv, err, want);
}

/* A row of a table of refused inputs, tests/unit/t_*_bad.def. */
struct tap_bad {
	const char	*text, *want, *name;
};
#define TAP_BAD(text, want, name)	{ text, want, name },

#define TAP_STREQ(a, b, name) do {					\
	const char *tap_a_ = (a), *tap_b_ = (b);			\
	tap_ok(tap_a_ && tap_b_ && strcmp(tap_a_, tap_b_) == 0, "%s", name);\
	if (!(tap_a_ && tap_b_ && strcmp(tap_a_, tap_b_) == 0))		\
		tap_diag("got \"%s\", want \"%s\"", tap_a_ ? tap_a_ : "(null)",\
		    tap_b_ ? tap_b_ : "(null)");			\
} while (0)

#endif
