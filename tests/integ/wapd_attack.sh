#!/bin/sh
# An outsider against livemail-wapd and the line protocol (issue 12's
# attacker): cookies Secure behind https, CSRF tokens, another user's
# private characters and drafts, traversal in media names, garbled and
# oversized input, verbs before LOGIN, markup in texts (wapd_attack.py).
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
scratch wapd-attack
PW=$(free_port) PL=$(free_port) PH=$(free_port) PC=$(free_port)
DATA=$tmp/d
mkdir -p "$DATA"
SEEDS=$("$B/tests/integ/linep_helper" setup "$DATA" 1) ||
    missing "linep_helper cannot seed a store"
python3 -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); c.execute("UPDATE user SET verified = 1")
c.commit()' "$DATA/livemail.db"
cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$PW
	msisdn-header "X-MSISDN"
	msisdn-header-allow "127.0.0.2 ::1"
}
limits {
	requests-per-minute 100000
	logins-per-minute 1000
}
CONF
export LIVEMAIL_WML_DIR="$top_srcdir/wml"
# Behind TLS: the public address is https, wapd itself speaks HTTP.
"$B/livemail-wapd" -d -v -f "$tmp/lm.conf" -D "$DATA" \
    -u "https://lm.example.org" 2>"$tmp/wapd.log" &
pids="$pids $!" WAPD_PID=$!
"$B/livemail-gateway" -d -v -f "$tmp/lm.conf" -D "$DATA" \
    -u "https://lm.example.org" -L "127.0.0.1:$PL" -H "127.0.0.1:$PH" \
    -C "127.0.0.1:$PC" 2>"$tmp/gw.log" &
pids="$pids $!" GW_PID=$!
export DATA PW PL PH PC SEEDS WAPD_PID GW_PID
export LOGS="$tmp/wapd.log $tmp/gw.log"
python3 "$top_srcdir/tests/integ/wapd_attack.py"
