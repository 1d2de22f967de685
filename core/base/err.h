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
 * One error formatter for every library function that reports why it
 * failed into a caller's buffer (char *err, size_t errlen): the house
 * convention of STYLE.md rule 10. err may be NULL or errlen 0.
 */
#ifndef LM_ERR_H
#define LM_ERR_H

#include <stdarg.h>
#include <stddef.h>

/* Format into err; returns rv (a parser's own error code). */
int	err_code(int rv, char *err, size_t errlen, const char *fmt, ...)
	    __attribute__((format(printf, 4, 5)));

/*
 * The same returning -1, so "return err_set(err, errlen, ...);"; a macro
 * because a variadic function cannot pass its arguments on.
 */
#define err_set(err, errlen, ...) \
	err_code(-1, (err), (errlen), __VA_ARGS__)

/* The va_list form, returning -1. */
int	err_vset(char *err, size_t errlen, const char *fmt, va_list ap)
	    __attribute__((format(printf, 3, 0)));

/*
 * Append to what err holds, truncating quietly (a prefix such as
 * "line 3: " first, or a list built up); returns -1.
 */
int	err_cat(char *err, size_t errlen, const char *fmt, ...)
	    __attribute__((format(printf, 3, 4)));
int	err_vcat(char *err, size_t errlen, const char *fmt, va_list ap)
	    __attribute__((format(printf, 3, 0)));

#endif
