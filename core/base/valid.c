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

/* Validation of MSISDNs, addresses, PINs, names and ids. */

#include <ctype.h>
#include <stdint.h>
#include <string.h>

#include "utf8.h"
#include "valid.h"

int
valid_msisdn(const char *s, const char **why)
{
	size_t	n;

	if (s[0] != '+') {
		*why = "a phone number starts with + and the country code";
		return 0;
	}
	n = strlen(s + 1);
	if (n < 7 || n > 15 || strspn(s + 1, "0123456789") != n) {
		*why = "a phone number has 7 to 15 digits after the +";
		return 0;
	}
	if (s[1] == '0') {
		*why = "a country code does not start with 0";
		return 0;
	}
	return 1;
}

int
valid_atext(int c)
{
	if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	    (c >= '0' && c <= '9'))
		return 1;
	return c != '\0' && strchr("!#$%&'*+-/=?^_`{|}~", c) != NULL;
}

int
valid_host(const char *d, size_t len)
{
	size_t	i, label = 0;

	if (len == 0 || len > 253)
		return 0;
	for (i = 0; i < len; i++) {
		if (d[i] == '.') {
			if (label == 0 || d[i - 1] == '-')
				return 0;
			label = 0;
			continue;
		}
		if (d[i] == '-') {
			if (label == 0)
				return 0;
		} else if (!((d[i] >= 'a' && d[i] <= 'z') ||
		    (d[i] >= 'A' && d[i] <= 'Z') ||
		    (d[i] >= '0' && d[i] <= '9')))
			return 0;
		if (++label > 63)
			return 0;
	}
	return label > 0 && d[len - 1] != '-';
}

int
valid_addr_spec(const char *s, size_t len)
{
	const char	*at;
	size_t		 i, local;

	if (len == 0 || len > VALID_ADDR_MAX ||
	    (at = memchr(s, '@', len)) == NULL)
		return 0;
	local = (size_t)(at - s);
	if (local == 0 || local > VALID_LOCAL_MAX || s[0] == '.' ||
	    s[local - 1] == '.')
		return 0;
	/* A dot-atom (RFC 5322 §3.4.1): no quoted local parts. */
	for (i = 0; i < local; i++)
		if (!(valid_atext((unsigned char)s[i]) ||
		    (s[i] == '.' && s[i + 1] != '.')))
			return 0;
	return valid_host(at + 1, len - local - 1);
}

int
valid_email(const char *s, const char **why)
{
	const char	*at = strchr(s, '@'), *p;

	for (p = s; *p != '\0'; p++)
		if (!isgraph((unsigned char)*p) ||
		    strchr("<>()[],;:\\\"", *p) != NULL) {
			*why = "e-mail address with a character not allowed";
			return 0;
		}
	/* What delivery takes (mail_addr_valid()), at an Internet host. */
	if (!valid_addr_spec(s, strlen(s)) || strchr(at + 1, '.') == NULL) {
		*why = "not an e-mail address (name@domain)";
		return 0;
	}
	return 1;
}

int
valid_pin(const char *s, const char **why)
{
	size_t	n = strlen(s);

	if (n < 4 || n > 8 || strspn(s, "0123456789") != n) {
		*why = "a PIN is 4 to 8 digits";
		return 0;
	}
	return 1;
}

static int
valid_text(const char *s, size_t min, size_t max, const char **why,
    const char *what)
{
	size_t	n = strlen(s);

	if (n < min || n > max || valid_utf8(s, n) < 0) {
		*why = what;
		return 0;
	}
	for (; *s != '\0'; s++)
		if ((unsigned char)*s < 0x20 || *s == 0x7f) {
			*why = VALID_TEXT_CONTROL;
			return 0;
		}
	return 1;
}

int
valid_password(const char *s, const char **why)
{
	return valid_text(s, 8, 256, why,
	    "a password is 8 to 256 bytes of UTF-8");
}

int
valid_name(const char *s, const char **why)
{
	return valid_text(s, 1, 63, why, "a name is 1 to 63 bytes of UTF-8");
}

int
valid_id(const char *s, const char **why)
{
	size_t	n = strlen(s);

	if (n < 1 || n > 32 || strspn(s, "abcdefghijklmnopqrstuvwxyz"
	    "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") != n) {
		*why = "an id is 1 to 32 letters, digits, - and _";
		return 0;
	}
	return 1;
}

long
valid_utf8(const char *str, size_t len)
{
	return utf8_count(str, len);
}

long
valid_message_text(const char *s, size_t len, long max, const char **why)
{
	size_t	i, blank = 0;
	long	cps;

	for (i = 0; i < len; i++) {
		if (((unsigned char)s[i] < 0x20 && s[i] != '\t') ||
		    s[i] == 0x7f) {
			*why = VALID_TEXT_CONTROL;
			return VALID_TEXT_BAD;
		}
		if (s[i] == ' ' || s[i] == '\t')
			blank++;
	}
	if (blank == len) {
		*why = "text is empty";
		return VALID_TEXT_BAD;
	}
	if ((cps = utf8_count(s, len)) < 0) {
		*why = "text is not UTF-8";
		return VALID_TEXT_BAD;
	}
	if (cps > max) {
		*why = "text longer than the limit";
		return VALID_TEXT_LONG;
	}
	return cps;
}
