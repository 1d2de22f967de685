# core/web/: content negotiation and XML views through the XSLT stylesheets.
# Includes base only.
noinst_LIBRARIES += core/web/libweb.a
core_web_libweb_a_CPPFLAGS = $(LM_CPPFLAGS) $(XML_CFLAGS) $(XSLT_CFLAGS)
core_web_libweb_a_SOURCES = \
	core/web/negotiate.c core/web/negotiate.h core/web/view.c \
	core/web/view.h
