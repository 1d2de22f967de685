# bench/: see README.md
EXTRA_DIST += bench/README.md

# Encoders: time per second of output and size, GIF/3GP/MP4 at 176x144.
noinst_PROGRAMS += bench/bench_encode
bench_bench_encode_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-I$(top_srcdir)/tests/unit
bench_bench_encode_LDADD = $(LM_LIBS)

# Rasteriser and render modes: frames per second at 176x144 and 512x512.
noinst_PROGRAMS += bench/bench_raster
bench_bench_raster_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-I$(top_srcdir)/tests/unit
bench_bench_raster_LDADD = $(LM_LIBS)

# Speech and animation: espeak-ng synthesis, forked synthesis, the FAP
# track and .fap for 5..25 words (paper Figure 12), then lip-sync figures.
noinst_PROGRAMS += bench/bench_speech
bench_bench_speech_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
bench_bench_speech_LDADD = $(LM_LIBS)

# Face adaptation alone (paper: 7.16 s) and one frame of the player.
noinst_PROGRAMS += bench/bench_adapt
bench_bench_adapt_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
bench_bench_adapt_LDADD = $(LM_LIBS)

# A message end to end (paper Figure 12): speech, animation, frames, GIF
# and 3GP for 5..25 words on one core; peak memory; two cores at once.
noinst_PROGRAMS += bench/bench_say
bench_bench_say_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-DBENCH_SRCDIR='"$(abs_top_srcdir)"'
bench_bench_say_LDADD = $(LM_LIBS)

# Line protocol: resident memory per idle connection of livemail-gateway
# (10,000 held), then PING and LIST request rates at 100 connections.
# Run from the build folder: bench/bench_linep [-g ./livemail-gateway].
noinst_PROGRAMS += bench/bench_linep
bench_bench_linep_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
bench_bench_linep_LDADD = $(LM_LIBS)

# SMPP: submit_sm throughput with a window of 10 and MO-to-reply latency
# against npm smpp (tests/integ/smsc.mjs):
#   LM_NODE_DIR=tests bench/bench_smpp node tests/integ/smsc.mjs
noinst_PROGRAMS += bench/bench_smpp
bench_bench_smpp_SOURCES = bench/bench_smpp.c tests/integ/smsc_peer.h
bench_bench_smpp_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-I$(top_srcdir)/gateway -I$(top_srcdir)/tests/integ
bench_bench_smpp_LDADD = $(CARRIER_LIBS)

# livemail-gateway -S: MO-to-reply latency (one at a time) and MOs a
# second (400 at once) against npm smpp, with one durable SQLite commit
# on the same disk as the baseline. Run from the build folder:
#   LM_NODE_DIR=$(top_srcdir)/tests top_srcdir=$(top_srcdir) #       top_builddir=. python3 $(top_srcdir)/bench/bench_carrier.py [N]
EXTRA_DIST += bench/bench_carrier.py

# livemail-wapd: wrk at 100 connections on the character list (XSLT over
# the store, page cache on and off) against bench_bare, a bare evhttp
# server sending the same bytes: requests per second, ratio, p99.
# Run from the build folder: sh $(top_srcdir)/bench/bench_wapd.sh
noinst_PROGRAMS += bench/bench_bare
bench_bench_bare_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS)
bench_bench_bare_LDADD = $(LM_LIBS)
EXTRA_DIST += bench/bench_wapd.sh

# The whole `livemail adapt` of a 512x512 JPEG (paper: 7.16 s, target
# 50 ms), as a process and in process. Run from the build folder.
noinst_PROGRAMS += bench/bench_adapt_cmd
bench_bench_adapt_cmd_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-DBENCH_SRCDIR='"$(abs_top_srcdir)"'
bench_bench_adapt_cmd_LDADD = $(LM_LIBS)

# livemail-renderd: messages rendered per second with 1 and 2 workers
# (target ratio >= 1.7), submit-to-ready latency, render time and CPU
# per message. Run from the build folder: bench/bench_render_pool [-r 3].
noinst_PROGRAMS += bench/bench_render_pool
bench_bench_render_pool_CFLAGS = $(AM_CFLAGS) $(LM_DEPS_CFLAGS) \
	-DBENCH_SRCDIR='"$(abs_top_srcdir)"'
bench_bench_render_pool_LDADD = $(LM_LIBS)
