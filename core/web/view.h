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
 * Views: each page is an XML document built from the store and turned
 * into WML 1.1, XHTML-MP 1.2 or HTML5 by a stylesheet of wml/, parsed
 * once (libxslt). Also the size of a WML deck once compiled to WBXML.
 */

#ifndef LM_VIEW_H
#define LM_VIEW_H

#include <stddef.h>

#include <libxml/tree.h>

#include "negotiate.h"

#define VIEW_WML_DECK_MAX	1400	/* bytes of a compiled deck */

struct view;

/* A page document under construction. */
struct view_doc {
	xmlDocPtr	doc;
	xmlNodePtr	root;		/* <page name="..."> */
	int		dollar;		/* WML: each '$' is "$$" */
	int		failed;		/* out of memory on the way */
};

/*
 * Parse dir/wml11.xsl, dir/xhtmlmp.xsl and dir/html5.xsl. The
 * transformations may read no file and open no network connection.
 * NULL with the reason in err.
 */
struct view	*view_open(const char *dir, char *err, size_t errlen);
void		 view_close(struct view *);

/*
 * Start the document of page for markup m: <page name="page"
 * markup="wml|xhtml|html">. -1 when out of memory.
 */
int		 view_doc_init(struct view_doc *, const char *page,
		    enum negotiate_markup m);
void		 view_doc_free(struct view_doc *);

/*
 * Add an element under parent (NULL: the root), an attribute, or text.
 * Values are user strings: invalid UTF-8 and characters XML cannot hold
 * become U+FFFD, and for WML '$' is doubled (WML 1.1 section 10.3.1).
 * Failures set d->failed and return NULL; a NULL parent is ignored
 * after a failure, so a page can be built without checking each call.
 */
xmlNodePtr	 view_node(struct view_doc *d, xmlNodePtr parent,
		    const char *name);
void		 view_attr(struct view_doc *d, xmlNodePtr n,
		    const char *name, const char *value);
void		 view_attr_int(struct view_doc *d, xmlNodePtr n,
		    const char *name, long long value);
void		 view_text(struct view_doc *d, xmlNodePtr n,
		    const char *text, size_t len);

/*
 * Transform d with the stylesheet of markup m into a malloc'd buffer
 * (*out, *len; free with free()). -1 with the reason in err.
 */
int		 view_render(struct view *, enum negotiate_markup m,
		    const struct view_doc *d, char **out, size_t *len,
		    char *err, size_t errlen);

/*
 * An upper bound of the size of a WML deck compiled to WBXML (WAP-192)
 * by a WAP gateway: tokens for tags and attribute starts, every string
 * inline. 0 when buf is not well-formed XML.
 */
size_t		 view_wml_size(const void *buf, size_t len);

#endif
