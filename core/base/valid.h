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
 * Validation of the small things users type everywhere: MSISDNs
 * (E.164), e-mail addresses, PINs, passwords, names and protocol ids.
 * Each returns 1 if valid, 0 if not, with a reason for the user in why.
 */

#ifndef LM_VALID_H
#define LM_VALID_H

#include <stddef.h>

#define VALID_ADDR_MAX		254	/* RFC 5321 §4.5.3.1.3, less <> */
#define VALID_LOCAL_MAX		64	/* RFC 5321 §4.5.3.1.1 */

/* "+" and 7 to 15 digits, the first not 0 (ITU-T E.164). */
int	valid_msisdn(const char *s, const char **why);
/*
 * 1 when the len bytes at s are an addr-spec we send to: a dot-atom
 * local part (RFC 5322 §3.4.1, no quoted forms) of at most 64 octets,
 * "@", a host name of letters, digits and inner hyphens in labels of 1
 * to 63 (RFC 1035); at most 254 octets in all. 0 otherwise. The one
 * check behind both valid_email() and mail_addr_valid().
 */
int	valid_addr_spec(const char *s, size_t len);
/* RFC 5322 §3.2.3 atext: a letter, digit or one of !#$%&'*+-/=?^_`{|}~. */
int	valid_atext(int c);
/* A host name: labels of letters, digits and inner hyphens (RFC 1035). */
int	valid_host(const char *s, size_t len);
/* A valid_addr_spec() whose domain has a dot (a user's mailbox). */
int	valid_email(const char *s, const char **why);
/* 4 to 8 digits. */
int	valid_pin(const char *s, const char **why);
/* 8 to 256 bytes of valid UTF-8 with no control characters. */
int	valid_password(const char *s, const char **why);
/* A character name: 1 to 63 bytes of UTF-8, no control characters. */
int	valid_name(const char *s, const char **why);
/* 1 to 32 letters, digits, "-" and "_" (livemail-protocol(7)). */
int	valid_id(const char *s, const char **why);
/*
 * The text of a message, in every interface (web, WAP, line protocol,
 * SMS): the len bytes at s, NULs counted (a form's %00 is refused, never
 * cut at), are UTF-8 without control characters but the tab, are not
 * only blanks, and hold at most max code points. Returns the code
 * points, or VALID_TEXT_BAD or VALID_TEXT_LONG with the reason in why.
 */
#define VALID_TEXT_BAD		(-1)
#define VALID_TEXT_LONG		(-2)
#define VALID_TEXT_CONTROL	"control character not allowed"
long	valid_message_text(const char *s, size_t len, long max,
	    const char **why);
/* Well-formed UTF-8 (no overlongs, surrogates or code points > U+10FFFF);
 * returns the number of code points, or -1. */
long	valid_utf8(const char *s, size_t len);

#endif
