# data/: the generic head model, made by headgen from its own numbers.
# `make headgen-regen` rewrites the checked-in file after a change
# to headgen.c; tests/unit/t_headgen.sh checks the two still agree.
noinst_PROGRAMS += data/headgen
data_headgen_SOURCES = data/headgen.c
# No fused multiply-add: the same bytes come out on every machine.
data_headgen_CFLAGS = $(AM_CFLAGS) -ffp-contract=off

pkgdata_DATA += data/head.lmm
EXTRA_DIST += data/head.lmm

headgen-regen: data/headgen$(EXEEXT)
	./data/headgen$(EXEEXT) $(top_srcdir)/data/head.lmm

# The demo character that scripts/run creates (a NASA portrait, public domain).
demodir = $(pkgdatadir)/demo
dist_demo_DATA = data/demo/astronaut.jpg data/demo/astronaut.mask
