# tests/: unit (tests/unit), golden (tests/golden), integration
# (tests/integ) and fuzz (tests/fuzz), each tier in its own local.mk.
# Every test speaks TAP, so each case counts in the summary.
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	top_srcdir='$(abs_top_srcdir)'; export top_srcdir; \
	top_builddir='$(abs_top_builddir)'; export top_builddir; \
	LM_DATADIR='$(abs_top_srcdir)/data'; export LM_DATADIR; \
	LIVEMAIL_WML_DIR='$(abs_top_srcdir)/wml'; export LIVEMAIL_WML_DIR;
EXTRA_DIST += tests/unit/tap.h build-aux/tap-driver.sh \
	tests/data/photo tests/data/fap/hand.fap \
	tests/data/fap/README.md tests/data/fap/anger.fap \
	tests/data/fap/disgust.fap tests/data/fap/fear.fap \
	tests/data/fap/joy.fap tests/data/fap/pride.fap
# What the HTML5 pages look like (tests/integ/web_look.sh).
EXTRA_DIST += tests/data/screens

include tests/unit/local.mk
include tests/golden/local.mk
include tests/integ/local.mk
include tests/fuzz/local.mk
