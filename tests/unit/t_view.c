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
 * Unit tests of core/web/view.c with the real stylesheets of wml/: every
 * markup renders, user strings are escaped (including '$' in WML), bad
 * UTF-8 is replaced, and the WBXML size bound behaves.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "view.h"

static struct view *
open_view(void)
{
	char		 dir[4096], err[512];
	struct view	*v;
	const char	*top = getenv("top_srcdir");

	snprintf(dir, sizeof(dir), "%s/wml", top ? top : ".");
	if ((v = view_open(dir, err, sizeof(err))) == NULL)
		tap_diag("view_open: %s", err);
	return v;
}

static char *
render(struct view *v, enum negotiate_markup m, const char *name,
    size_t *len)
{
	struct view_doc	 d;
	xmlNodePtr	 n;
	char		*out = NULL, err[256];

	if (view_doc_init(&d, "notice", m) == -1)
		return NULL;
	view_attr(&d, d.root, "base", "http://h.example");
	n = view_node(&d, NULL, "notice");
	view_text(&d, n, name, strlen(name));
	if (view_render(v, m, &d, &out, len, err, sizeof(err)) == -1)
		tap_diag("view_render: %s", err);
	view_doc_free(&d);
	return out;
}

int
main(void)
{
	struct view	*v;
	char		*out, err[256], dir[64];
	size_t		 len, small, big;
	const char	*evil = "<b>Bob</b> & $HOME \"q\" \xc0\xaf ok\x01";
	const char	*deck;

	tap_ok((v = open_view()) != NULL, "stylesheets parse");
	if (v == NULL)
		return tap_done();

	out = render(v, NEGOTIATE_WML, evil, &len);
	tap_ok(out != NULL && strstr(out, "<!DOCTYPE wml PUBLIC "
	    "\"-//WAPFORUM//DTD WML 1.1//EN\"") != NULL, "WML 1.1 deck");
	tap_ok(out != NULL && strstr(out, "&lt;b&gt;Bob&lt;/b&gt; &amp; "
	    "$$HOME") != NULL, "markup escaped, '$' doubled in WML");
	tap_ok(out != NULL && strstr(out, "\xef\xbf\xbd\xef\xbf\xbd ok"
	    "\xef\xbf\xbd") != NULL, "bad UTF-8 and controls become U+FFFD");
	tap_ok(out != NULL && strstr(out, "href=\"http://h.example/\"") !=
	    NULL, "links start with base-url");
	small = out ? view_wml_size(out, len) : 0;
	tap_ok(small > 20 && small < len, "WBXML bound of a small deck");
	free(out);

	out = render(v, NEGOTIATE_XHTMLMP, evil, &len);
	tap_ok(out != NULL && strstr(out, "-//WAPFORUM//DTD XHTML Mobile "
	    "1.2//EN") != NULL && strstr(out, "xmlns=\"http://www.w3.org/"
	    "1999/xhtml\"") != NULL, "XHTML-MP 1.2 page");
	tap_ok(out != NULL && strstr(out, "$HOME") != NULL &&
	    strstr(out, "$$") == NULL, "'$' as it is outside WML");
	free(out);

	out = render(v, NEGOTIATE_HTML, evil, &len);
	tap_ok(out != NULL && strncmp(out, "<!DOCTYPE html>", 15) == 0,
	    "HTML5 page");
	tap_ok(out != NULL && strstr(out, "&lt;b&gt;Bob") != NULL,
	    "markup escaped in HTML");
	free(out);

	deck = "<wml><card id=\"c\"><p>x</p></card></wml>";
	small = view_wml_size(deck, strlen(deck));
	deck = "<wml><card id=\"c\"><p>xxxxxxxxxx</p></card></wml>";
	big = view_wml_size(deck, strlen(deck));
	tap_ok(small > 0 && big == small + 9, "bound grows with the text");
	deck = "<wml><card><p>x</card></wml>";
	tap_ok(view_wml_size(deck, strlen(deck)) == 0, "malformed deck: 0");
	deck = "<wml>\n  <card>\n  </card>\n</wml>";
	tap_ok(view_wml_size(deck, strlen(deck)) == 4 + 2 + 2,
	    "white space between elements costs nothing");
	view_close(v);

	snprintf(dir, sizeof(dir), "/nonexistent");
	tap_ok(view_open(dir, err, sizeof(err)) == NULL &&
	    strstr(err, "wml11.xsl") != NULL, "missing stylesheet named");
	return tap_done();
}
