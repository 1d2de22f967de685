#!/bin/sh
# The fleet's cost and gain (root: ip netns; PostgreSQL 15), in the
# namespaces of tests/integ/fleet.sh: N messages through the line
# protocol on h2, rendered
#   - over PostgreSQL by two render hosts of one worker (h3, h4),
#   - over PostgreSQL by one of them (h3),
#   - over SQLite by one host with two workers (h2, the baseline),
# as messages a second from the first SEND to the last ready; then M
# messages one at a time, SEND to WAIT's "ready", median and p99, on
# both back ends. Targets: fleet/SQLite >= 0.85, two hosts/one >= 1.7.
# FFmpeg runs one thread a job already (render/job.c).
#
#	cd BUILD && sh SRC/bench/bench_fleet.sh [N [M]]
set -u
S=$(cd "$(dirname "$0")/.." && pwd)
top_srcdir=$S top_builddir=$(pwd)
LM_DATADIR=${LM_DATADIR:-$S/data} LIVEMAIL_WML_DIR=${LIVEMAIL_WML_DIR:-$S/wml}
export top_srcdir top_builddir LM_DATADIR LIVEMAIL_WML_DIR
N=${1:-60} M=${2:-15}
. "$S/tests/integ/lib.sh"
. "$S/tests/integ/pg_lib.sh"
[ "$(id -u)" -eq 0 ] || { echo "bench_fleet: run as root (ip netns)" >&2; exit 2; }
[ -x "$PG_BIN/initdb" ] || { echo "bench_fleet: PostgreSQL 15 missing" >&2; exit 2; }
scratch bench-fleet
. "$S/tests/integ/netns_lib.sh"
netns_up && netns_pg fleet || { echo "bench_fleet: set-up failed" >&2; exit 1; }
P="$S/tests/data/photo"
SEND="$S/tests/integ/fleet_send.py"
now() { date +%s.%N; }

# char CONF DATA: the sender and a character, made on h2.
char() {
	ip netns exec "$H2" "$top_builddir/livemail" -f "$1" -D "$2" user add \
	    --msisdn +385911234567 --pin 4321 >/dev/null 2>&1
	ip netns exec "$H2" "$top_builddir/livemail" -f "$1" -D "$2" \
	    character add --owner +385911234567 --name Eileen \
	    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" \
	    --public 2>/dev/null
}
# ready DB: messages ready, on PostgreSQL (q) or SQLite (sqlite3).
ready() {
	case $1 in
	pg) q "SELECT count(*) FROM message WHERE state >= 2" ;;
	*) sqlite3 "$1" "SELECT count(*) FROM message WHERE state >= 2" ;;
	esac 2>/dev/null | grep -x '[0-9][0-9]*' || echo 0
}
# run NAME DB COUNT: N SENDs at once, the time until COUNT are ready.
run() {
	t0=$(now)
	ip netns exec "$H2" python3 "$SEND" $net.2 7070 "$N" "$cid" 1000 \
	    >/dev/null 2>&1
	i=0
	while [ "$(ready "$2")" -lt "$3" ] && [ $i -lt 3000 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	t1=$(now)
	rate=$(echo "$N / ($t1 - $t0)" | bc -l)
	printf '%-40s %3d messages %6.2f s %6.3f messages/s\n' "$1" "$N" \
	    "$(echo "$t1 - $t0" | bc -l)" "$rate"
	eval "rate_$4=$rate"
}
# lat NAME: M messages one at a time, SEND to ready.
lat() {
	ip netns exec "$H2" python3 "$SEND" $net.2 7070 "$M" "$cid" 0 \
	    2>/dev/null | awk '{ print $2 }' | sort -n >"$tmp/lat"
	k=$(grep -c . "$tmp/lat")
	med=$(sed -n "$(((k + 1) / 2))p" "$tmp/lat")
	p99=$(sed -n "$(((k * 99 + 99) / 100))p" "$tmp/lat")
	printf '%-40s median %.0f ms, p99 %.0f ms (%d)\n' "$1" \
	    "$(echo "1000 * ${med:-0}" | bc -l)" \
	    "$(echo "1000 * ${p99:-0}" | bc -l)" "$k"
}

echo "# $N messages a run, $M for latency; load $(cut -d' ' -f1 /proc/loadavg)"
netns_conf "postgresql://lm@$net.1:5432/fleet"
cid=$(char "$tmp/lm.conf" "$tmp/h2")
netns_front && netns_render 3 && netns_render 4 ||
    { echo "bench_fleet: daemons failed" >&2; exit 1; }
run "postgresql, 2 render hosts x 1 worker" pg "$N" pg2
lat "postgresql, submit to ready"
host_kill "$H4"
done1=$(ready pg)
run "postgresql, 1 render host x 1 worker" pg $((done1 + N)) pg1
host_kill "$H2"
host_kill "$H3"

# The baseline: one host, SQLite, two workers.
sed '/^database/d' "$tmp/lm.conf" >"$tmp/lite.conf"
cid=$(char "$tmp/lite.conf" "$tmp/s2")
cp "$tmp/lite.conf" "$tmp/lm.conf"
rm -rf "$tmp/h2" && mv "$tmp/s2" "$tmp/h2"
netns_front && ip netns exec "$H2" "$top_builddir/livemail-renderd" -d \
    -f "$tmp/lm.conf" -D "$tmp/h2" -w 2 2>"$tmp/rs.log" &
wait_log "$tmp/rs.log" "worker-ready" 20
run "sqlite, 1 host x 2 workers" "$tmp/h2/livemail.db" "$N" lite
lat "sqlite, submit to ready"
echo "ratio fleet (pg 2x1) / sqlite (1x2): $(echo "$rate_pg2 / $rate_lite" | bc -l | cut -c1-5) (target >= 0.85)"
echo "ratio 2 render hosts / 1: $(echo "$rate_pg2 / $rate_pg1" | bc -l | cut -c1-5) (target >= 1.7)"
