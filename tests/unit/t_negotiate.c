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

/* Unit tests of core/web/negotiate.c: Accept, hints, Range, If-None-Match. */

#include <stdint.h>
#include <string.h>

#include "negotiate.h"
#include "tap.h"

static enum negotiate_markup
pick(const char *accept, const char *ua, const char *prof,
    enum negotiate_markup dflt, const char **ctype)
{
	struct negotiate_result	r;

	negotiate_markup(accept, ua, prof, dflt, &r);
	if (ctype != NULL)
		*ctype = r.ctype;
	return r.markup;
}

static void
test_accept(void)
{
	struct negotiate_accept	a;
	const char		*ct = NULL;
	const char		*h;

	h = "text/html;q=0.5, text/*;q=0.2, */*;q=0.1";
	tap_ok(negotiate_accept(h, strlen(h), &a) == 0 && a.present,
	    "Accept parses");
	tap_ok(a.q[NEGOTIATE_T_HTML] == 500 &&
	    a.spec[NEGOTIATE_T_HTML] == NEGOTIATE_SPEC_EXACT,
	    "named type has its own q");
	tap_ok(a.q[NEGOTIATE_T_WML] == 200 &&
	    a.spec[NEGOTIATE_T_WML] == NEGOTIATE_SPEC_TYPE,
	    "text/* beats */* for WML");
	tap_ok(a.q[NEGOTIATE_T_XHTML] == 100, "*/* for the rest");
	h = "TEXT/VND.WAP.WML ; Q=0.75";
	negotiate_accept(h, strlen(h), &a);
	tap_ok(a.q[NEGOTIATE_T_WML] == 750, "case-insensitive type and q");
	h = "text/html;level=1;q=0.3;ext=\"a,b\", text/vnd.wap.wml";
	negotiate_accept(h, strlen(h), &a);
	tap_ok(a.q[NEGOTIATE_T_HTML] == 300 && a.q[NEGOTIATE_T_WML] == 1000,
	    "parameters and quoted commas");
	h = "text/html;q=2, text/vnd.wap.wml;q=0.1234, bogus, ,;,";
	negotiate_accept(h, strlen(h), &a);
	tap_ok(a.q[NEGOTIATE_T_HTML] == 0 && a.q[NEGOTIATE_T_WML] == 0,
	    "malformed q-values skip their element");
	tap_ok(negotiate_accept(h, NEGOTIATE_HEADER_MAX + 1, &a) == -1 &&
	    !a.present, "over-long header refused");

	tap_ok(pick("*/*, text/vnd.wap.wml", NULL, NULL, NEGOTIATE_HTML,
	    &ct) == NEGOTIATE_WML, "*/*, text/vnd.wap.wml gets WML");
	TAP_STREQ(ct, "text/vnd.wap.wml; charset=utf-8", "WML content type");
	tap_ok(pick("*/*", NULL, NULL, NEGOTIATE_HTML, &ct) == NEGOTIATE_HTML,
	    "*/* alone gets the default");
	tap_ok(pick("*/*", NULL, NULL, NEGOTIATE_WML, NULL) == NEGOTIATE_WML,
	    "... whatever it is");
	tap_ok(pick(NULL, NULL, NULL, NEGOTIATE_HTML, &ct) == NEGOTIATE_HTML,
	    "no header gets the default");
	TAP_STREQ(ct, "text/html; charset=utf-8", "HTML content type");
	tap_ok(pick("text/html,application/xhtml+xml,application/xml;q=0.9,"
	    "*/*;q=0.8", NULL, NULL, NEGOTIATE_WML, NULL) == NEGOTIATE_HTML,
	    "desktop browser gets HTML");
	tap_ok(pick("application/vnd.wap.xhtml+xml, application/xhtml+xml, "
	    "text/html, text/vnd.wap.wml, */*", NULL, NULL, NEGOTIATE_HTML,
	    &ct) == NEGOTIATE_XHTMLMP, "WAP 2.0 browser gets XHTML-MP");
	TAP_STREQ(ct, "application/vnd.wap.xhtml+xml; charset=utf-8",
	    "XHTML-MP content type");
	tap_ok(pick("application/xhtml+xml", NULL, NULL, NEGOTIATE_HTML,
	    &ct) == NEGOTIATE_XHTMLMP, "application/xhtml+xml alone");
	TAP_STREQ(ct, "application/xhtml+xml; charset=utf-8",
	    "... sent as application/xhtml+xml");
	tap_ok(pick("text/vnd.wap.wml;q=0.5, text/html", NULL, NULL,
	    NEGOTIATE_WML, NULL) == NEGOTIATE_HTML, "higher q wins");
	tap_ok(pick("text/html;q=0, */*", NULL, NULL, NEGOTIATE_HTML,
	    NULL) != NEGOTIATE_HTML, "q=0 refuses the default");
	tap_ok(pick("image/png", NULL, NULL, NEGOTIATE_HTML, NULL) ==
	    NEGOTIATE_HTML, "nothing acceptable: the default");
}

static void
test_hints(void)
{
	tap_ok(negotiate_user_agent("Nokia7110/1.0 (05.01)", NULL) ==
	    NEGOTIATE_WML, "Nokia 7110 is WML");
	tap_ok(negotiate_user_agent("SIE-S45/4.0 UP.Browser/5.0.1 "
	    "(GUI)", NULL) == NEGOTIATE_WML, "UP.Browser 5 is WML");
	tap_ok(negotiate_user_agent("SAMSUNG-SGH-E250 UP.Browser/6.2.3.3",
	    NULL) == NEGOTIATE_XHTMLMP, "UP.Browser 6 is XHTML-MP");
	tap_ok(negotiate_user_agent("Nokia6600/1.0 SymbianOS/7.0s "
	    "Series60/2.0 Profile/MIDP-2.0", NULL) == NEGOTIATE_XHTMLMP,
	    "Series 60 is XHTML-MP");
	tap_ok(negotiate_user_agent("Mozilla/5.0 (X11; Linux x86_64)",
	    NULL) == NEGOTIATE_HTML, "Mozilla is HTML");
	tap_ok(negotiate_user_agent("curl/8.0", NULL) == NEGOTIATE_NONE &&
	    negotiate_user_agent(NULL, NULL) == NEGOTIATE_NONE,
	    "unknown or absent: no hint");
	tap_ok(negotiate_uaprof("\"http://nds1.nds.nokia.com/uaprof/"
	    "N6600r100.xml\", \"1-Pa3Q\"", NULL) == NEGOTIATE_XHTMLMP,
	    "quoted UAProf URL");
	tap_ok(negotiate_uaprof("http://wap.sonyericsson.com/UAprof/"
	    "T68R502.xml", NULL) == NEGOTIATE_WML, "bare UAProf URL");
	tap_ok(negotiate_uaprof("\"http://example.org/p.xml\"", NULL) ==
	    NEGOTIATE_NONE, "unknown profile: no hint");
	tap_ok(pick("*/*", "Nokia7110/1.0", NULL, NEGOTIATE_HTML, NULL) ==
	    NEGOTIATE_WML, "*/* with a WML phone's User-Agent");
	tap_ok(pick("*/*", "Mozilla/5.0", "http://nds1.nds.nokia.com/uaprof/"
	    "N6600r100.xml", NEGOTIATE_WML, NULL) == NEGOTIATE_XHTMLMP,
	    "UAProf before User-Agent");
	tap_ok(pick("text/html", "Nokia7110/1.0", NULL, NEGOTIATE_WML,
	    NULL) == NEGOTIATE_HTML, "Accept before hints");
	tap_ok(pick("text/*, image/*", "Nokia7110/1.0", NULL, NEGOTIATE_HTML,
	    NULL) == NEGOTIATE_WML, "wildcards leave it to the hint");
	tap_ok(pick("text/html, image/*;q=0.1", "Nokia6600 SymbianOS", NULL,
	    NEGOTIATE_HTML, NULL) == NEGOTIATE_HTML,
	    "a hint Accept refuses is not taken");
	tap_ok(negotiate_markup_parse("wml") == NEGOTIATE_WML &&
	    negotiate_markup_parse("XHTML") == NEGOTIATE_XHTMLMP &&
	    negotiate_markup_parse("html") == NEGOTIATE_HTML &&
	    negotiate_markup_parse("pdf") == NEGOTIATE_NONE,
	    "markup names");
}

static void
test_range(void)
{
	uint64_t	a = 0, b = 0;

#define R(s, size) negotiate_range(s, strlen(s), size, &a, &b)
	tap_ok(R("bytes=0-99", 1000) == NEGOTIATE_RANGE_OK && a == 0 &&
	    b == 99, "first 100 bytes");
	tap_ok(R("bytes=900-", 1000) == NEGOTIATE_RANGE_OK && a == 900 &&
	    b == 999, "open-ended range");
	tap_ok(R("bytes=-100", 1000) == NEGOTIATE_RANGE_OK && a == 900 &&
	    b == 999, "suffix range");
	tap_ok(R("bytes=-5000", 1000) == NEGOTIATE_RANGE_OK && a == 0 &&
	    b == 999, "suffix longer than the file");
	tap_ok(R("bytes=500-5000", 1000) == NEGOTIATE_RANGE_OK && b == 999,
	    "end clipped to the file");
	tap_ok(R("bytes=1000-", 1000) == NEGOTIATE_RANGE_UNSATISFIABLE,
	    "start past the end: 416");
	tap_ok(R("bytes=-0", 1000) == NEGOTIATE_RANGE_UNSATISFIABLE,
	    "empty suffix: 416");
	tap_ok(R("bytes=0-0", 0) == NEGOTIATE_RANGE_UNSATISFIABLE,
	    "empty file: 416");
	tap_ok(R("bytes=5-4", 1000) == NEGOTIATE_RANGE_NONE &&
	    R("items=0-1", 1000) == NEGOTIATE_RANGE_NONE &&
	    R("bytes=0-1,5-6", 1000) == NEGOTIATE_RANGE_NONE &&
	    R("bytes=x-1", 1000) == NEGOTIATE_RANGE_NONE &&
	    R("bytes=99999999999999999999999-", 1000) ==
	    NEGOTIATE_RANGE_NONE, "malformed and multiple ranges ignored");
#undef R
}

static void
test_etag(void)
{
#define E(s, t) negotiate_etag_match(s, strlen(s), t)
	tap_ok(E("\"abc\"", "abc"), "exact tag");
	tap_ok(E("W/\"abc\"", "abc"), "weak comparison");
	tap_ok(E("\"x\", \"abc\"", "abc"), "tag in a list");
	tap_ok(E("*", "abc"), "star");
	tap_ok(!E("\"abcd\"", "abc") && !E("abc", "abc") && !E("\"ab",
	    "ab") && !E("", "abc"), "no match, unquoted, unterminated");
#undef E
}

/* One media type's q (the MMS part wapd chooses by it). */
static void
test_accept_type(void)
{
	enum negotiate_spec	 sp;
	const char		*h;
	char			 big[NEGOTIATE_HEADER_MAX + 2];

#define Q(hdr, t) negotiate_accept_type(hdr, strlen(hdr), t, &sp)
	h = "application/vnd.wap.mms-message, image/gif, video/3gpp;q=0.8";
	tap_ok(Q(h, "video/3gpp") == 800 && sp == NEGOTIATE_SPEC_EXACT,
	    "an MMS client that names video/3gpp");
	tap_ok(Q(h, "image/gif") == 1000 && sp == NEGOTIATE_SPEC_EXACT,
	    "... and image/gif");
	tap_ok(Q("*/*", "video/3gpp") == 1000 && sp == NEGOTIATE_SPEC_ANY,
	    "*/* matches only as a wildcard");
	tap_ok(Q("video/*;q=0.5, */*", "video/3gpp") == 500 &&
	    sp == NEGOTIATE_SPEC_TYPE, "video/* beats */*");
	tap_ok(Q("VIDEO/3GPP;q=0, video/*", "video/3gpp") == 0 &&
	    sp == NEGOTIATE_SPEC_EXACT, "a named q=0 refuses it, any case");
	tap_ok(Q("image/gif", "video/3gpp") == 0 && sp == NEGOTIATE_SPEC_NONE,
	    "not matched at all");
	tap_ok(Q("video/3gpp2, video/3gp", "video/3gpp") == 0 &&
	    sp == NEGOTIATE_SPEC_NONE, "near names are other types");
	tap_ok(Q("video/3gpp;;;, image/gif", "video/3gpp") == 0 &&
	    sp == NEGOTIATE_SPEC_NONE && Q("video/3gpp;;;, image/gif",
	    "image/gif") == 1000, "a malformed range is skipped");
	tap_ok(negotiate_accept_type(NULL, 0, "video/3gpp", &sp) == 0 &&
	    sp == NEGOTIATE_SPEC_NONE && Q("*/*", "video") == 0,
	    "no header, or not a media type");
	memset(big, ' ', sizeof(big) - 1);
	memcpy(big, "video/3gpp", 10);
	big[sizeof(big) - 1] = '\0';
	tap_ok(Q(big, "video/3gpp") == 0 && sp == NEGOTIATE_SPEC_NONE,
	    "a header over NEGOTIATE_HEADER_MAX is ignored");
#undef Q
}

int
main(void)
{
	test_accept();
	test_accept_type();
	test_hints();
	test_range();
	test_etag();
	return tap_done();
}
