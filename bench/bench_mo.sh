#!/bin/sh
# MOs a second through livemail-gateway on both back ends, in one run:
# bench_carrier.py (npm smpp's SMSC sends 2N HELP MOs at once over
# SMPP; each MO commits with its reply MT before its deliver_sm_resp,
# and is counted when its reply's last part arrives) over SQLite, then
# over PostgreSQL (a throwaway cluster, tests/integ/pg_lib.sh). Prints
# both figures and their ratio, PostgreSQL / SQLite.
#
#	cd BUILD && LM_NODE_DIR=SRC/tests sh SRC/bench/bench_mo.sh [N]
set -u
S=$(cd "$(dirname "$0")/.." && pwd)
top_srcdir=$S top_builddir=$(pwd)
LM_DATADIR=${LM_DATADIR:-$S/data} LIVEMAIL_WML_DIR=${LIVEMAIL_WML_DIR:-$S/wml}
export top_srcdir top_builddir LM_DATADIR LIVEMAIL_WML_DIR
N=${1:-200}
. "$S/tests/integ/lib.sh"
. "$S/tests/integ/pg_lib.sh"
[ -x "$PG_BIN/initdb" ] || { echo "bench_mo: PostgreSQL 15 missing" >&2; exit 2; }
scratch bench-mo
# fsync on, as SQLite commits with synchronous=FULL: the same durability.
PG_OPTS="-c fsync=on"
pg_start

# run NAME: bench_carrier.py, its lines prefixed with NAME.
run() {
	python3 "$S/bench/bench_carrier.py" "$N" >"$tmp/$1.out" 2>&1 ||
	    { cat "$tmp/$1.out" >&2; exit 1; }
	sed "s/^/$1: /" "$tmp/$1.out"
}
mos() { sed -n 's/.* = \([0-9.]*\) MO\/s$/\1/p' "$tmp/$1.out"; }

run sqlite
LM_TEST_DATABASE=$(pg_db bench_mo) || exit 1
export LM_TEST_DATABASE
run postgresql
a=$(mos sqlite) b=$(mos postgresql)
[ -n "$a" ] && [ -n "$b" ] || { echo "bench_mo: no MO/s figure" >&2; exit 1; }
echo "MO/s through the gateway ($((N * 2)) at once, SMPP): sqlite $a, postgresql $b"
awk -v a="$a" -v b="$b" 'BEGIN { printf "ratio postgresql/sqlite: %.2f\n", (a > 0 ? b / a : 0) }'
