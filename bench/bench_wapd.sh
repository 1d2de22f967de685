#!/bin/sh
# wrk on loopback at 100 connections against livemail-wapd's character
# list (XSLT from a seeded store; with the page cache, then without) and,
# in the same run, against bench_bare sending the same bytes with the
# same headers, each one process. Prints requests per second, the ratio
# (target >= 0.5) and p99 latency (target <= 20 ms).
#
#	cd BUILD && sh SRC/bench/bench_wapd.sh [seconds] [markup]
#
# markup: html (default), wml or xhtml (the Accept header sent).
set -e
B=$(pwd)
S=$(cd "$(dirname "$0")/.." && pwd)
SECS=${1:-5}
case ${2:-html} in
wml)	ACCEPT="text/vnd.wap.wml" ;;
xhtml)	ACCEPT="application/vnd.wap.xhtml+xml" ;;
*)	ACCEPT="text/html" ;;
esac
command -v wrk >/dev/null || { echo "bench_wapd: apt-get install wrk" >&2; exit 2; }
# Under make check (tests/integ/bench_smoke.sh) they are built already.
[ -n "${BENCH_NO_MAKE:-}" ] ||
    make -s livemail-wapd bench/bench_bare tests/golden/wapd_pages >/dev/null
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
tmp=$(mktemp -d /tmp/lm-bench-wapd.XXXXXX)
pids=""
trap 'for p in $pids; do kill $p 2>/dev/null; done; rm -rf "$tmp"' EXIT
set -- $("$PY" -c 'import socket
ss = [socket.socket() for _ in range(3)]
for s in ss: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in ss))')
PW=$1 PU=$2 PB=$3
mkdir -p "$tmp/d"
"$B/tests/golden/wapd_pages" seed "$tmp/d/livemail.db" >/dev/null
for v in yes no; do
	port=$PW
	[ $v = no ] && port=$PU
	cat >"$tmp/$v.conf" <<CONF
wapd {
	listen 127.0.0.1:$port
	page-cache $v
}
limits {
	rate-limits no
}
CONF
	LIVEMAIL_WML_DIR="$S/wml" "$B/livemail-wapd" -d -f "$tmp/$v.conf" \
	    -D "$tmp/d" -u "http://127.0.0.1:$PW" 2>"$tmp/$v.log" &
	pids="$pids $!"
done
wait_port() {
	i=0
	until curl -s -o /dev/null "http://127.0.0.1:$1/"; do
		i=$((i + 1)); [ $i -gt 100 ] && return 1; sleep 0.05
	done
}
wait_port "$PW"; wait_port "$PU"
curl -s -H "Accept: $ACCEPT" -D "$tmp/headers" -o "$tmp/page" \
    "http://127.0.0.1:$PW/c"
ctype=$(sed -n 's/^Content-Type: //p' "$tmp/headers" | tr -d '\r')
"$B/bench/bench_bare" "$PB" "$tmp/page" "$ctype" &
pids="$pids $!"
wait_port "$PB"

run() {
	wrk -t1 -c100 -d"${SECS}s" --latency -H "Accept: $ACCEPT" "$1" \
	    >"$tmp/wrk.out" 2>&1
	rps=$(awk '/^Requests\/sec/ { print $2 }' "$tmp/wrk.out")
	p99=$(awk '$1 == "99%" { print $2 }' "$tmp/wrk.out")
	echo "$rps $p99"
}
echo "page: /c ($(wc -c <"$tmp/page") bytes, $ctype), 100 connections," \
    "${SECS}s each, wrk -t1"
set -- $(run "http://127.0.0.1:$PB/c")
bare=$1
printf '%-26s %10s req/s  p99 %s\n' "bare evhttp" "$1" "$2"
set -- $(run "http://127.0.0.1:$PW/c")
cached=$1
printf '%-26s %10s req/s  p99 %s\n' "wapd, page cache" "$1" "$2"
set -- $(run "http://127.0.0.1:$PU/c")
printf '%-26s %10s req/s  p99 %s\n' "wapd, XSLT every time" "$1" "$2"
echo "ratio cached/bare: $(echo "$cached $bare" | awk '{ printf "%.2f", $1 / $2 }')" \
    "uncached/bare: $(echo "$1 $bare" | awk '{ printf "%.2f", $1 / $2 }')"
