# LiveMail: one non-recursive Makefile; each folder adds its part in local.mk.
ACLOCAL_AMFLAGS = -I m4
ARFLAGS = cr

# config.h (with _GNU_SOURCE) comes first in every file, by the compiler.
# Each core library (core/*/local.mk) compiles with LM_CPPFLAGS and the
# flags of its own dependencies only; programs and tests see them all.
LM_CPPFLAGS = -include $(top_builddir)/config.h \
	-I$(top_srcdir) \
	-I$(top_srcdir)/core/base -I$(top_srcdir)/core/mpeg4 \
	-I$(top_srcdir)/core/media -I$(top_srcdir)/core/store \
	-I$(top_srcdir)/core/msg -I$(top_srcdir)/core/web \
	-I$(top_srcdir)/core/face -I$(top_srcdir)/core/talk \
	-I$(top_srcdir)/core/pipeline \
	-DLM_DATADIR='"$(pkgdatadir)"' \
	-DLM_SYSCONFDIR='"$(sysconfdir)"' \
	-DLM_LOCALSTATEDIR='"$(localstatedir)"' \
	-DLM_LIBEXECDIR='"$(pkglibexecdir)"' \
	-DLM_BINDIR='"$(bindir)"' \
	-DLM_SBINDIR='"$(sbindir)"'
LM_DEPS_CFLAGS = $(EVENT_CFLAGS) $(SQLITE_CFLAGS) $(LIBPQ_CFLAGS) $(XML_CFLAGS) \
	$(XSLT_CFLAGS) $(ESPEAK_CFLAGS) $(AV_CFLAGS) $(GIF_CFLAGS) \
	$(AMRNB_CFLAGS) $(SODIUM_CFLAGS)
LM_DEPS_LIBS = $(EVENT_LIBS) $(SQLITE_LIBS) $(LIBPQ_LIBS) $(XSLT_LIBS) $(XML_LIBS) \
	$(ESPEAK_LIBS) $(AV_LIBS) $(GIF_LIBS) $(AMRNB_LIBS) $(SODIUM_LIBS) \
	-lpthread -lm
# Programs and tests: every dependency, and the programs' own folders
# (tests drive gateway and wapd code; tools/check-layers keeps the
# programs from including each other).
AM_CPPFLAGS = $(LM_CPPFLAGS) $(LM_DEPS_CFLAGS) \
	-I$(top_srcdir)/gateway -I$(top_srcdir)/wapd \
	-I$(top_srcdir)/tests/unit -I$(top_srcdir)/tests/integ \
	-DBENCH_SRCDIR='"$(abs_top_srcdir)"'
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)

# The core libraries, highest layer first (static link order).
LM_LIBS = core/pipeline/libpipeline.a core/face/libface.a \
	core/talk/libtalk.a core/msg/libmsg.a core/web/libweb.a \
	core/store/libstore.a core/media/libmedia.a core/mpeg4/libmpeg4.a \
	core/base/libbase.a $(LM_DEPS_LIBS)
# Every program links the same list; the linker takes what it uses.
LDADD = wapd/libwapd.a gateway/libgateway.a gateway/libcarrier.a $(LM_LIBS)

bin_PROGRAMS =
sbin_PROGRAMS =
noinst_LIBRARIES =
noinst_PROGRAMS =
EXTRA_PROGRAMS =
check_PROGRAMS =
TESTS =
EXTRA_DIST = LICENSE README.md scripts .ci
CLEANFILES =
# configure's own clean-up stops at "rm -f core" when core/ is a folder,
# which leaves confdefs.h behind in every build directory.
DISTCLEANFILES = confdefs.h
dist_man_MANS =
pkgdata_DATA =
nobase_dist_pkgdata_DATA =
sysconf_DATA =

include core/base/local.mk
include core/mpeg4/local.mk
include core/media/local.mk
include core/store/local.mk
include core/msg/local.mk
include core/web/local.mk
include core/face/local.mk
include core/talk/local.mk
include core/pipeline/local.mk
include cli/local.mk
include data/local.mk
include wapd/local.mk
include gateway/local.mk
include render/local.mk
include wml/local.mk
include etc/local.mk
include man/local.mk
include tests/local.mk
include bench/local.mk

# `make libs`: every library and nothing else (the fuzzing build's start).
libs: $(noinst_LIBRARIES)
.PHONY: libs
