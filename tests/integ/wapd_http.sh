#!/bin/sh
# livemail-wapd over HTTP, the real daemon on loopback: negotiation,
# cookie and URL sessions, CSRF refusals, ownership (reading, listing,
# guessing and changing what is not yours), rate limits on and off, the
# trusted MSISDN header, media with ETag and Range, oversized bodies,
# keep-alive and a clean SIGTERM with an action in flight. The checks
# are in wapd_http.py; this script starts three daemons over seeded
# stores (tests/golden/wapd_pages seed).
. "$top_srcdir/tests/integ/lib.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
B=$top_builddir
scratch wapd-http

set -- $("$PY" -c 'import socket
ss = [socket.socket() for _ in range(3)]
for s in ss: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in ss))')
PA=$1 PB=$2 PC=$3
# LM_TEST_DATABASE (tests/integ/store_pg.sh): a on that PostgreSQL
# database, b and c on two made beside it; DB_URI_a for the checks.
DB_URI_a=${LM_TEST_DATABASE:-}
for d in a b c; do
	mkdir -p "$tmp/$d"
	db="$tmp/$d/livemail.db"
	if [ -n "$DB_URI_a" ]; then
		db=$DB_URI_a
		[ $d = a ] || { psql -Xq "$DB_URI_a" -c "CREATE DATABASE \
		    ${DB_URI_a##*/}_$d" && db=${DB_URI_a}_$d; } ||
		    missing "cannot create a database beside $DB_URI_a"
	fi
	eval DB_$d=\$db
	"$B/tests/golden/wapd_pages" seed "$db" >"$tmp/$d/seed" ||
	    missing "wapd_pages cannot seed a store"
done
# a: the main one (only messages-per-hour low); b: requests 8 and
# logins 3 a minute; c: rate limits off and a trusted header.
cat >"$tmp/a.conf" <<CONF
wapd {
	listen 127.0.0.1:$PA
	max-body 1M
}
limits {
	requests-per-minute 100000
	logins-per-minute 1000
	messages-per-hour 3
}
CONF
cat >"$tmp/b.conf" <<CONF
wapd {
	listen 127.0.0.1:$PB
}
limits {
	requests-per-minute 8
	logins-per-minute 3
}
CONF
cat >"$tmp/c.conf" <<CONF
wapd {
	listen 127.0.0.1:$PC
	msisdn-header "X-MSISDN"
}
limits {
	rate-limits no
	requests-per-minute 5
	logins-per-minute 1
}
CONF
export LIVEMAIL_WML_DIR="$top_srcdir/wml"
for d in a b c; do
	eval "db=\$DB_$d"
	[ -z "$DB_URI_a" ] || printf 'database "%s"\n' "$db" >>"$tmp/$d.conf"
	eval port=\$P$(echo $d | tr a-c A-C)
	"$B/livemail-wapd" -d -v -f "$tmp/$d.conf" -D "$tmp/$d" \
	    -u "http://127.0.0.1:$port" 2>"$tmp/$d.log" &
	pids="$pids $!"
	eval PID_$d=$!
done
export PA PB PC PID_a PID_b PID_c
export LOG_a="$tmp/a.log" LOG_b="$tmp/b.log" LOG_c="$tmp/c.log"
export SEED="$tmp/a/seed" DB_a="$tmp/a/livemail.db" DB_URI_a CONF_a="$tmp/a.conf"
"$PY" "$top_srcdir/tests/integ/wapd_http.py"
