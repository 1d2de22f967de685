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
 * HTTP request headers that choose what to send, with no I/O: the markup
 * from Accept (RFC 7231 section 5.3.2), User-Agent and UAProf hints (a
 * local table, never fetched), byte ranges (RFC 7233) and If-None-Match
 * (RFC 7232 section 3.2).
 */

#ifndef LM_NEGOTIATE_H
#define LM_NEGOTIATE_H

#include <stddef.h>
#include <stdint.h>

#define NEGOTIATE_HEADER_MAX	4096	/* bytes of a header we parse */
#define NEGOTIATE_RANGES_MAX	64	/* media ranges of one Accept */

enum negotiate_markup {
	NEGOTIATE_NONE = 0,
	NEGOTIATE_WML,		/* WML 1.1 */
	NEGOTIATE_XHTMLMP,	/* XHTML Mobile Profile 1.2 */
	NEGOTIATE_HTML		/* HTML5 */
};

/* The four media types a page can be sent as. */
enum negotiate_type {
	NEGOTIATE_T_WML = 0,	/* text/vnd.wap.wml */
	NEGOTIATE_T_VNDXHTML,	/* application/vnd.wap.xhtml+xml */
	NEGOTIATE_T_XHTML,	/* application/xhtml+xml */
	NEGOTIATE_T_HTML,	/* text/html */
	NEGOTIATE_T_MAX
};

/* How closely an Accept media range named a type. */
enum negotiate_spec {
	NEGOTIATE_SPEC_NONE = 0,	/* not matched at all */
	NEGOTIATE_SPEC_ANY,		/* by star/star */
	NEGOTIATE_SPEC_TYPE,		/* by type/star */
	NEGOTIATE_SPEC_EXACT		/* named */
};

struct negotiate_accept {
	int			present;	/* a usable header came */
	int			q[NEGOTIATE_T_MAX];	/* 0 to 1000 */
	enum negotiate_spec	spec[NEGOTIATE_T_MAX];
};

/* A hint: a case-insensitive substring of a header, and its markup. */
struct negotiate_hint {
	const char		*pattern;
	enum negotiate_markup	 markup;
};

struct negotiate_result {
	enum negotiate_markup	 markup;
	enum negotiate_type	 type;
	const char		*ctype;		/* with its charset */
	const char		*why;		/* accept, user-agent,
						   uaprof, default */
};

/*
 * Parse an Accept header of len bytes (not NUL-terminated) into the
 * q-value each of the four types gets from its most specific media
 * range. Returns 0, or -1 when the header is longer than
 * NEGOTIATE_HEADER_MAX (out then says no header). Malformed elements
 * are skipped; elements past NEGOTIATE_RANGES_MAX are ignored.
 */
int	negotiate_accept(const void *buf, size_t len,
	    struct negotiate_accept *out);

/*
 * The q-value (0 to 1000) an Accept header of len bytes gives one media
 * type such as "video/3gpp", from its most specific matching range,
 * with how closely that range named it in *spec (a phone that lists
 * video/3gpp takes it; one that sends only star/star has said nothing).
 * 0 with NEGOTIATE_SPEC_NONE when no range matches, buf is NULL or the
 * header is longer than NEGOTIATE_HEADER_MAX.
 */
int	negotiate_accept_type(const void *buf, size_t len, const char *type,
	    enum negotiate_spec *spec);

/*
 * The markup the first matching hint of table gives s (NULL-terminated
 * table; NULL for the built-in one), or NEGOTIATE_NONE.
 */
enum negotiate_markup	negotiate_user_agent(const char *ua,
			    const struct negotiate_hint *table);

/*
 * The same for an x-wap-profile header (WAP-248 UAProf section 9.2.2):
 * its first URL, quoted or not, is matched; profile-diff digests are
 * ignored. The URL is never fetched.
 */
enum negotiate_markup	negotiate_uaprof(const char *profile,
			    const struct negotiate_hint *table);

/*
 * Choose the markup of a page: a type the Accept header names (highest q,
 * then the most specific range, then XHTML-MP over WML over HTML over
 * application/xhtml+xml) wins; when only wildcards match, the UAProf and
 * then the User-Agent hint decide, then dflt; a markup Accept refuses
 * with q=0 is never chosen while another is acceptable. Any argument may
 * be NULL (header absent).
 */
void	negotiate_markup(const char *accept, const char *user_agent,
	    const char *uaprof, enum negotiate_markup dflt,
	    struct negotiate_result *res);

/* "html", "xhtml", "wml" to a markup; NEGOTIATE_NONE if unknown. */
enum negotiate_markup	negotiate_markup_parse(const char *name);
/* The markup's short name: "html", "xhtml" or "wml". */
const char		*negotiate_markup_name(enum negotiate_markup);

enum negotiate_range_rv {
	NEGOTIATE_RANGE_NONE = 0,	/* absent or ignored: send it all */
	NEGOTIATE_RANGE_OK,		/* 206 with [*first, *last] */
	NEGOTIATE_RANGE_UNSATISFIABLE	/* 416 */
};

/*
 * A Range header of len bytes against a representation of size bytes.
 * One byte-range-spec is honoured ("a-b", "a-", "-n"); several ranges,
 * other units and malformed headers are ignored (RFC 7233 section 3.1
 * lets a server do so).
 */
enum negotiate_range_rv	negotiate_range(const void *buf, size_t len,
			    uint64_t size, uint64_t *first, uint64_t *last);

/*
 * 1 if an If-None-Match header of len bytes matches the entity tag etag
 * (given without quotes), by the weak comparison of RFC 7232 section
 * 2.3.2, or is "*"; 0 otherwise, malformed included.
 */
int	negotiate_etag_match(const void *buf, size_t len, const char *etag);

#endif
