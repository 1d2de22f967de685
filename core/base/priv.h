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
 * Process set-up for the daemons: detach, and drop root to the
 * configured user after binding.
 */

#ifndef LM_PRIV_H
#define LM_PRIV_H

#include <stddef.h>

/*
 * If running as root and user is not empty, switch to user (groups,
 * gid, uid; checked after), first giving it the data folder. Not root:
 * nothing to do. 0 or -1.
 */
int	priv_drop(const char *user, const char *data_dir, char *err,
	    size_t errlen);

/* Detach from the terminal (fork, setsid, stdio to /dev/null). */
int	priv_daemonize(char *err, size_t errlen);

#endif
