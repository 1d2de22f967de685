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
 * Views (core/web/view.h): page documents with sanitised strings, the three
 * precompiled stylesheets of wml/ and the WBXML size bound of a deck.
 */

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxslt/security.h>
#include <libxslt/transform.h>
#include <libxslt/xsltInternals.h>
#include <libxslt/xsltutils.h>

#include "err.h"
#include "utf8.h"
#include "view.h"

#define VIEW_NSHEETS	3

static const char *view_files[VIEW_NSHEETS] = {
	"wml11.xsl", "xhtmlmp.xsl", "html5.xsl"
};

struct view {
	xsltStylesheetPtr	 sheet[VIEW_NSHEETS];
	xsltSecurityPrefsPtr	 sec;
};

/* Collects libxml2 and libxslt messages, which would go to stderr. */
struct view_errbuf {
	char	*buf;
	size_t	 len;
};

static void	view_error(void *, const char *, ...)
		    __attribute__((format(printf, 2, 3)));

static void
view_error(void *ctx, const char *fmt, ...)
{
	struct view_errbuf	*e = ctx;
	va_list			 ap;

	if (e == NULL || e->len == 0)
		return;
	va_start(ap, fmt);
	err_vcat(e->buf, e->len, fmt, ap);
	va_end(ap);
	/* Keep one line: the first message is the useful one. */
	e->buf[strcspn(e->buf, "\n")] = '\0';
}

static int
view_sheet_index(enum negotiate_markup m)
{
	switch (m) {
	case NEGOTIATE_WML:
		return 0;
	case NEGOTIATE_XHTMLMP:
		return 1;
	case NEGOTIATE_HTML:
	default:
		return 2;
	}
}

struct view *
view_open(const char *dir, char *err, size_t errlen)
{
	struct view		*v;
	struct view_errbuf	 e = { err, errlen };
	xmlGenericErrorFunc	 old_xml = xmlGenericError;
	void			*old_xml_ctx = xmlGenericErrorContext;
	xmlDocPtr		 doc;
	char			 path[4096];
	int			 i;

	if (errlen > 0)
		err[0] = '\0';
	xmlInitParser();
	if ((v = calloc(1, sizeof(*v))) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if ((v->sec = xsltNewSecurityPrefs()) == NULL ||
	    xsltSetSecurityPrefs(v->sec, XSLT_SECPREF_READ_FILE,
	    xsltSecurityForbid) != 0 ||
	    xsltSetSecurityPrefs(v->sec, XSLT_SECPREF_WRITE_FILE,
	    xsltSecurityForbid) != 0 ||
	    xsltSetSecurityPrefs(v->sec, XSLT_SECPREF_CREATE_DIRECTORY,
	    xsltSecurityForbid) != 0 ||
	    xsltSetSecurityPrefs(v->sec, XSLT_SECPREF_READ_NETWORK,
	    xsltSecurityForbid) != 0 ||
	    xsltSetSecurityPrefs(v->sec, XSLT_SECPREF_WRITE_NETWORK,
	    xsltSecurityForbid) != 0) {
		snprintf(err, errlen, "cannot set XSLT security preferences");
		view_close(v);
		return NULL;
	}
	xmlSetGenericErrorFunc(&e, view_error);
	xsltSetGenericErrorFunc(&e, view_error);
	for (i = 0; i < VIEW_NSHEETS; i++) {
		snprintf(path, sizeof(path), "%s/%s", dir, view_files[i]);
		doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
		if (doc == NULL || (v->sheet[i] =
		    xsltParseStylesheetDoc(doc)) == NULL) {
			char	why[512];

			snprintf(why, sizeof(why), "%s", err);
			snprintf(err, errlen, "%s: %s", path, why[0] ? why :
			    "cannot read stylesheet");
			if (doc != NULL)
				xmlFreeDoc(doc);
			break;
		}
	}
	xmlSetGenericErrorFunc(old_xml_ctx, old_xml);
	xsltSetGenericErrorFunc(NULL, NULL);
	if (i < VIEW_NSHEETS) {
		view_close(v);
		return NULL;
	}
	return v;
}

void
view_close(struct view *v)
{
	int	i;

	if (v == NULL)
		return;
	for (i = 0; i < VIEW_NSHEETS; i++)
		if (v->sheet[i] != NULL)
			xsltFreeStylesheet(v->sheet[i]);
	if (v->sec != NULL)
		xsltFreeSecurityPrefs(v->sec);
	free(v);
}

/* XML 1.0 section 2.2 Char. */
static int
view_xml_char(uint32_t c)
{
	return c == 0x9 || c == 0xa || c == 0xd || (c >= 0x20 &&
	    c <= 0xd7ff) || (c >= 0xe000 && c <= 0xfffd) ||
	    (c >= 0x10000 && c <= 0x10ffff);
}

/* A clean copy of len bytes of s, for the document (xmlFree it). */
static xmlChar *
view_clean(const struct view_doc *d, const char *s, size_t len)
{
	const unsigned char	*p = (const unsigned char *)s;
	xmlChar			*out, *o;
	uint32_t		 c;
	size_t			 i, n;
	int			 k;

	/* At worst each byte becomes U+FFFD (3 bytes) or "$$". */
	if (len > (SIZE_MAX - 1) / 3 ||
	    (out = xmlMalloc(len * 3 + 1)) == NULL)
		return NULL;
	o = out;
	for (i = 0; i < len; i += n) {
		k = utf8_decode(p + i, len - i, &c);
		n = k < 0 ? 0 : (size_t)k;
		if (n == 0 || !view_xml_char(c)) {
			*o++ = 0xef;
			*o++ = 0xbf;
			*o++ = 0xbd;
			if (n == 0)
				n = 1;
			continue;
		}
		if (c == '$' && d->dollar)
			*o++ = '$';
		memcpy(o, p + i, n);
		o += n;
	}
	*o = '\0';
	return out;
}

int
view_doc_init(struct view_doc *d, const char *page, enum negotiate_markup m)
{
	memset(d, 0, sizeof(*d));
	d->dollar = m == NEGOTIATE_WML;
	if ((d->doc = xmlNewDoc(BAD_CAST "1.0")) == NULL ||
	    (d->root = xmlNewNode(NULL, BAD_CAST "page")) == NULL) {
		view_doc_free(d);
		return -1;
	}
	xmlDocSetRootElement(d->doc, d->root);
	view_attr(d, d->root, "name", page);
	view_attr(d, d->root, "markup", negotiate_markup_name(m));
	return d->failed ? -1 : 0;
}

void
view_doc_free(struct view_doc *d)
{
	if (d->doc != NULL)
		xmlFreeDoc(d->doc);
	else if (d->root != NULL)
		xmlFreeNode(d->root);
	memset(d, 0, sizeof(*d));
}

xmlNodePtr
view_node(struct view_doc *d, xmlNodePtr parent, const char *name)
{
	xmlNodePtr	n;

	if (parent == NULL) {
		if (d->failed || d->root == NULL)
			return NULL;
		parent = d->root;
	}
	if ((n = xmlNewChild(parent, NULL, BAD_CAST name, NULL)) == NULL)
		d->failed = 1;
	return n;
}

void
view_attr(struct view_doc *d, xmlNodePtr n, const char *name,
    const char *value)
{
	xmlChar	*v;

	if (n == NULL)
		return;
	if ((v = view_clean(d, value, strlen(value))) == NULL) {
		d->failed = 1;
		return;
	}
	if (xmlSetProp(n, BAD_CAST name, v) == NULL)
		d->failed = 1;
	xmlFree(v);
}

void
view_attr_int(struct view_doc *d, xmlNodePtr n, const char *name,
    long long value)
{
	char	buf[32];

	snprintf(buf, sizeof(buf), "%lld", value);
	view_attr(d, n, name, buf);
}

void
view_text(struct view_doc *d, xmlNodePtr n, const char *text, size_t len)
{
	xmlNodePtr	 t;
	xmlChar		*v;

	if (n == NULL)
		return;
	if ((v = view_clean(d, text, len)) == NULL) {
		d->failed = 1;
		return;
	}
	if ((t = xmlNewText(v)) == NULL || xmlAddChild(n, t) == NULL) {
		xmlFreeNode(t);
		d->failed = 1;
	}
	xmlFree(v);
}

int
view_render(struct view *v, enum negotiate_markup m,
    const struct view_doc *d, char **out, size_t *len, char *err,
    size_t errlen)
{
	xsltStylesheetPtr	 sheet = v->sheet[view_sheet_index(m)];
	xsltTransformContextPtr	 ctxt;
	struct view_errbuf	 e = { err, errlen };
	xmlDocPtr		 res;
	xmlChar			*buf = NULL;
	int			 n = 0, rv = -1;

	*out = NULL;
	*len = 0;
	if (errlen > 0)
		err[0] = '\0';
	if (d->failed || d->doc == NULL) {
		snprintf(err, errlen, "page document incomplete");
		return -1;
	}
	if ((ctxt = xsltNewTransformContext(sheet, d->doc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	xsltSetTransformErrorFunc(ctxt, &e, view_error);
	if (xsltSetCtxtSecurityPrefs(v->sec, ctxt) != 0) {
		snprintf(err, errlen, "cannot set XSLT security preferences");
		xsltFreeTransformContext(ctxt);
		return -1;
	}
	res = xsltApplyStylesheetUser(sheet, d->doc, NULL, NULL, NULL, ctxt);
	if (res == NULL || ctxt->state != XSLT_STATE_OK) {
		if (errlen > 0 && err[0] == '\0')
			snprintf(err, errlen, "transformation failed");
		goto done;
	}
	if (xsltSaveResultToString(&buf, &n, res, sheet) != 0 || n < 0) {
		snprintf(err, errlen, "cannot serialise the page");
		goto done;
	}
	if ((*out = malloc((size_t)n + 1)) == NULL) {
		snprintf(err, errlen, "out of memory");
		goto done;
	}
	if (n > 0)
		memcpy(*out, buf, (size_t)n);
	(*out)[n] = '\0';
	*len = (size_t)n;
	rv = 0;
done:
	xmlFree(buf);
	if (res != NULL)
		xmlFreeDoc(res);
	xsltFreeTransformContext(ctxt);
	return rv;
}

/* Bytes of a string once compiled inline: STR_I, the bytes, NUL. */
static size_t
view_wml_str(const xmlChar *s)
{
	const xmlChar	*p;

	if (s == NULL)
		return 0;
	/* White space alone is dropped at element boundaries. */
	for (p = s; *p == ' ' || *p == '\t' || *p == '\n' || *p == '\r'; p++)
		;
	if (*p == '\0')
		return 0;
	return 2 + strlen((const char *)s);
}

static size_t
view_wml_walk(xmlNodePtr n, int depth)
{
	xmlAttrPtr	 a;
	xmlChar		*v;
	size_t		 s = 0;

	if (depth > 64)
		return SIZE_MAX / 4;	/* no deck nests this deep */
	for (; n != NULL; n = n->next) {
		switch (n->type) {
		case XML_ELEMENT_NODE:
			s += 1;				/* tag token */
			if (n->properties != NULL)
				s += 1;		/* END of attributes */
			for (a = n->properties; a != NULL; a = a->next) {
				s += 1;			/* ATTRSTART */
				v = xmlNodeListGetString(n->doc, a->children,
				    1);
				if (v != NULL && *v != '\0')
					s += 2 + strlen((const char *)v);
				xmlFree(v);
			}
			if (n->children != NULL)
				/* The content and its END. */
				s += 1 + view_wml_walk(n->children,
				    depth + 1);
			break;
		case XML_TEXT_NODE:
		case XML_CDATA_SECTION_NODE:
			s += view_wml_str(n->content);
			break;
		default:
			break;
		}
	}
	return s;
}

size_t
view_wml_size(const void *buf, size_t len)
{
	xmlDocPtr	doc;
	size_t		s;

	if (len > 1024 * 1024)
		return 0;
	doc = xmlReadMemory(buf, (int)len, "deck.wml", NULL, XML_PARSE_NONET |
	    XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
	if (doc == NULL)
		return 0;
	/* WBXML version, public id, charset, string table length. */
	s = 4 + view_wml_walk(xmlDocGetRootElement(doc), 0);
	xmlFreeDoc(doc);
	return s;
}
