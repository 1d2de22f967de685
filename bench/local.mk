# bench/: see README.md. `make bench` builds them; `make check` builds
# them too and tests/integ/bench_smoke.sh runs each briefly, so none rots.
LM_BENCHES =
EXTRA_PROGRAMS += $(LM_BENCHES)
check_PROGRAMS += $(LM_BENCHES)
bench: $(LM_BENCHES)
.PHONY: bench
EXTRA_DIST += bench/README.md
# Options, timing, medians, files: bench/bench.h, header-only.
EXTRA_DIST += bench/bench.h

# Encoders: time per second of output and size, GIF/3GP/MP4 at 176x144.
LM_BENCHES += bench/bench_encode

# Rasteriser and render modes: frames per second at 176x144 and 512x512.
LM_BENCHES += bench/bench_raster

# Speech and animation: espeak-ng synthesis, forked synthesis, the FAP
# track and .fap for 5..25 words (paper Figure 12), then lip-sync figures.
LM_BENCHES += bench/bench_speech

# Face adaptation alone (paper: 7.16 s) and one frame of the player.
LM_BENCHES += bench/bench_adapt

# A message end to end (paper Figure 12): speech, animation, frames, GIF
# and 3GP for 5..25 words on one core; peak memory; two cores at once.
LM_BENCHES += bench/bench_say

# Line protocol: resident memory per idle connection of livemail-gateway
# (10,000 held), then PING and LIST request rates at 100 connections.
# Run from the build folder: bench/bench_linep [-g ./livemail-gateway].
LM_BENCHES += bench/bench_linep

# SMPP: submit_sm throughput with a window of 10 and MO-to-reply latency
# against npm smpp (tests/integ/smsc.mjs):
#   LM_NODE_DIR=tests bench/bench_smpp node tests/integ/smsc.mjs
LM_BENCHES += bench/bench_smpp
bench_bench_smpp_SOURCES = bench/bench_smpp.c tests/integ/smsc_peer.h

# livemail-gateway -S: MO-to-reply latency (one at a time) and MOs a
# second (400 at once) against npm smpp, with one durable SQLite commit
# on the same disk as the baseline. Run from the build folder:
#   LM_NODE_DIR=$(top_srcdir)/tests top_srcdir=$(top_srcdir) #       top_builddir=. python3 $(top_srcdir)/bench/bench_carrier.py [N]
EXTRA_DIST += bench/bench_carrier.py
# The same MOs a second on both back ends in one run, and their ratio
# (PostgreSQL / SQLite). Run from the build folder:
#   LM_NODE_DIR=$(top_srcdir)/tests sh $(top_srcdir)/bench/bench_mo.sh [N]
EXTRA_DIST += bench/bench_mo.sh

# livemail-wapd: wrk at 100 connections on the character list (XSLT over
# the store, page cache on and off) against bench_bare, a bare evhttp
# server sending the same bytes: requests per second, ratio, p99.
# Run from the build folder: sh $(top_srcdir)/bench/bench_wapd.sh
LM_BENCHES += bench/bench_bare
EXTRA_DIST += bench/bench_wapd.sh

# The whole `livemail adapt` of a 512x512 JPEG (paper: 7.16 s, target
# 50 ms), as a process and in process. Run from the build folder.
LM_BENCHES += bench/bench_adapt_cmd

# livemail-renderd: messages rendered per second with 1 and 2 workers
# (target ratio >= 1.7), submit-to-ready latency, render time and CPU
# per message. Run from the build folder: bench/bench_render_pool [-r 3].
LM_BENCHES += bench/bench_render_pool

# The 3D message: the 25-word FAP track as .fba (bit rate, PSNR of the 3D
# render against the unquantised track), and for 10 s of speech the bytes
# of model, stream and Opus speech against the paper and 3GP/MP4.
LM_BENCHES += bench/bench_fba
bench_bench_fba_SOURCES = bench/bench_fba.c tests/unit/fba_psnr.h

# PostgreSQL's LISTEN/NOTIFY wake-up latency through the store (a job
# queued, its listener woken): bench/bench_notify postgresql://...
LM_BENCHES += bench/bench_notify

# The fleet of tests/integ/fleet.sh measured against one SQLite host
# (root, ip netns, PostgreSQL 15). Run from the build folder:
#   sh $(top_srcdir)/bench/bench_fleet.sh [messages [latency-messages]]
EXTRA_DIST += bench/bench_fleet.sh
