#!/bin/sh
# Nobody acts for a number or an address that is not theirs: the real
# livemail-wapd and livemail-gateway on one store, attacked as an
# outsider would (accounts.py): unverified numbers, unproved e-mail
# addresses, PIN guesses split between both daemons, CREATE and draft
# floods, /send text, headers, stored tokens, /mms/TOKEN.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
scratch accounts
PW=$(free_port) PL=$(free_port) PH=$(free_port) PC=$(free_port)
DATA=$tmp/d
mkdir -p "$DATA"
SEEDS=$("$B/tests/integ/linep_helper" setup "$DATA" 30) ||
    missing "linep_helper cannot seed a store"
# The helper's users are verified, as an operator's would be.
python3 -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); c.execute("UPDATE user SET verified = 1")
c.commit()' "$DATA/livemail.db"
cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$PW
}
limits {
	requests-per-minute 100000
	logins-per-minute 1000
	characters-per-hour 3
}
CONF
# Keys this build does not know yet (before the fix) are left out.
"$B/livemail-wapd" -n -f "$tmp/lm.conf" -D "$DATA" >/dev/null 2>&1 ||
    sed -i '/characters-per-hour/d' "$tmp/lm.conf"
export LIVEMAIL_WML_DIR="$top_srcdir/wml"
"$B/livemail-wapd" -d -v -f "$tmp/lm.conf" -D "$DATA" \
    -u "http://127.0.0.1:$PW" 2>"$tmp/wapd.log" &
pids="$pids $!" WAPD_PID=$!
# The carrier's own listener where the gateway has one (-C).
if "$B/livemail-gateway" -n -f "$tmp/lm.conf" -D "$DATA" \
    -C "127.0.0.1:$PC" >/dev/null 2>&1; then
	carrier="-C 127.0.0.1:$PC"
else
	carrier="" PC=$PH
fi
"$B/livemail-gateway" -d -v -f "$tmp/lm.conf" -D "$DATA" \
    -u "http://127.0.0.1:$PW" -L "127.0.0.1:$PL" -H "127.0.0.1:$PH" \
    $carrier 2>"$tmp/gw.log" &
pids="$pids $!" GW_PID=$!
export DATA CONF="$tmp/lm.conf" PW PL PH PC SEEDS WAPD_PID GW_PID
export LOGS="$tmp/wapd.log $tmp/gw.log"
python3 "$top_srcdir/tests/integ/accounts.py" "$@"
rv=$?
[ $rv -eq 0 ] || [ -z "${ACCOUNTS_KEEP:-}" ] || cp "$tmp"/*.log /tmp/
exit $rv
