#!/bin/sh
# Every bench of bench/ run once with the smallest figures its options
# take (one run, one second, one message): it exits 0 and prints its
# figures, so none rots between the times someone measures with it. The
# figures themselves are not judged here; bench/README.md says how to
# read them. Needs node and npm smpp for bench_smpp and bench_carrier.py,
# wrk for bench_wapd.sh: skipped without them, failed under CI.
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/node_lib.sh"
B=$top_builddir
S=$top_srcdir
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-bench-smoke.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
# bench_wapd.sh: the programs are built already; no make from a test.
BENCH_NO_MAKE=1
export BENCH_NO_MAKE

# bench NAME PATTERN... -- COMMAND...: COMMAND, run from the build
# folder, exits 0 within five minutes and prints a line matching each
# extended regular expression.
bench() {
	name=$1
	shift
	: >"$tmp/$name.pats"
	while [ "$1" != -- ]; do
		printf '%s\n' "$1" >>"$tmp/$name.pats"
		shift
	done
	shift
	(cd "$B" && timeout 300 "$@") >"$tmp/$name.out" 2>"$tmp/$name.err"
	rc=$?
	miss=
	while IFS= read -r p; do
		grep -Eq -- "$p" "$tmp/$name.out" || miss="$miss '$p'"
	done <"$tmp/$name.pats"
	[ $rc -eq 0 ] && [ -z "$miss" ]
	ok $? "$name exits $rc and prints its figures${miss:+ (not:$miss)}"
	if [ $rc -ne 0 ] || [ -n "$miss" ]; then
		diag "$(tail -5 "$tmp/$name.out")" "$(tail -10 "$tmp/$name.err")"
	fi
}

bench bench_encode '^gif +[0-9.]+ +[0-9.]+ +[0-9]+' '^3gp +[0-9.]+' \
    '^mp4 +[0-9.]+' '^# peak RSS' -- bench/bench_encode -n 1 -s 1 -f 1
bench bench_raster '^clear \+ raster_draw +512x512 .* fps$' \
    '^face_render 3d +512x512 .* fps$' -- bench/bench_raster
bench bench_speech '^ +25 +[0-9.]+ +[0-9.]+ +[0-9]+ \|' \
    '^ 10 +[0-9.]+ %' -- bench/bench_speech -n 1
bench bench_adapt '^adapt: .* median [0-9.]+ ms' \
    '^deform: .* median [0-9.]+ us' -- bench/bench_adapt
bench bench_adapt_cmd '^  the command .* median [0-9.]+ ms' \
    '^  in process .* median [0-9.]+ ms' -- bench/bench_adapt_cmd -n 20
bench bench_fba '^default +[0-9]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+' \
    '^before \(7 outputs, twoloop\) [0-9.]+ ms; after \(10, fast\)' \
    '^all 10 together [0-9.]+ ms' \
    '^FAP stream \(.fba, 25 fps\) +[0-9]+' -- bench/bench_fba -n 1
bench bench_say '^ +25 +[0-9.]+ +[0-9.]+ +[0-9]+ \|' \
    '^gif\+3gp\+mp4 +[0-9.]+' 'ratio sequential/parallel +[0-9.]+' \
    '^   gif\+3gp\+mp4 +[0-9.]+ \(' -- bench/bench_say -n 1
bench bench_linep 'per connection' '^PING at 2 connections: [0-9]+ ' \
    '^LIST at 2 connections: [0-9]+ ' -- \
    bench/bench_linep -g ./livemail-gateway -n 10 -c 2 -t 0.2
bench bench_render_pool '^workers=1 messages=1 wall=' \
    '^workers=2 messages=1 wall=' '^round 1: ratio 2:1 workers = [0-9.]+' \
    -- bench/bench_render_pool -b . -l 0 -m 1

# The npm smpp SMSC, found (or installed) as the SMPP tests find it.
nodedir=$(node_modules_for smpp >/dev/null 2>&1 && echo "$LM_NODE_DIR")
if [ -n "$nodedir" ]; then
	LM_NODE_DIR=$nodedir
	export LM_NODE_DIR
	bench bench_smpp '^codec: .* [0-9]+ per second' \
	    '^submit_sm: 1 with window 1 ' \
	    '^MO to its reply.* median [0-9.]+ ms' -- \
	    bench/bench_smpp -n 1 -w 1 node "$S/tests/integ/smsc.mjs"
	bench bench_carrier.py 'one durable SQLite commit: median [0-9.]+ ms' \
	    'MO to reply submit_sm: +median [0-9.]+ ms' \
	    '[0-9]+ MOs at once: [0-9]+ replies' -- \
	    python3 "$S/bench/bench_carrier.py" 1
	bench bench_mo.sh '^MO/s through the gateway .*: sqlite [0-9.]+, postgresql [0-9.]+$' \
	    '^ratio postgresql/sqlite: [0-9.]+$' -- sh "$S/bench/bench_mo.sh" 1
else
	missing_check "bench_smpp: node and npm smpp (cd tests && npm ci)"
	missing_check "bench_carrier.py: node and npm smpp (cd tests && npm ci)"
fi
if command -v wrk >/dev/null 2>&1; then
	bench bench_wapd.sh '^bare evhttp +[0-9.]+ req/s' \
	    '^wapd, page cache +[0-9.]+ req/s' \
	    '^ratio cached/bare: [0-9.]+' -- sh "$S/bench/bench_wapd.sh" 1
else
	missing_check "bench_wapd.sh: wrk is installed (apt-get install wrk)"
fi
done_testing
