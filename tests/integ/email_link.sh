#!/bin/sh
# An e-mail sign-up's one-time link goes out by the gateway's mail
# channel (issue 12): livemail-wapd queues it with the link it stores
# hashed, livemail-gateway mails it through -M to Debian's aiosmtpd
# (tests/integ/smtp_server.py), and following the link proves the
# address (email_link.py). First the gateway alone purges the
# limiter's spent rows (wapd does too, but a gateway may run without
# one). Needs python3-aiosmtpd: skip without it, fail in CI.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
python3 -c 'import aiosmtpd.controller' 2>/dev/null ||
    missing "aiosmtpd is not installed (apt-get install python3-aiosmtpd)"
scratch email-link
PW=$(free_port) PL=$(free_port) PH=$(free_port) PC=$(free_port)
PS=$(free_port)
DATA=$tmp/d SPOOL=$tmp/spool
mkdir -p "$DATA" "$SPOOL"
"$B/tests/integ/linep_helper" setup "$DATA" 1 >/dev/null ||
    missing "linep_helper cannot seed a store"
cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$PW
}
gateway {
	smtp smtp://127.0.0.1:$PS
	mail-from "LiveMail <signup@livemail.test>"
}
limits {
	requests-per-minute 100000
}
CONF
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
"$py" "$top_srcdir/tests/integ/smtp_server.py" "$PS" "$SPOOL" \
    >"$tmp/smtp.out" 2>&1 &
pids="$pids $!"
# A spent limiter row (expired an hour ago) and a live one.
python3 -c 'import sqlite3, sys, time
c = sqlite3.connect(sys.argv[1]); t = int(time.time())
c.execute("INSERT INTO limiter (key, n, since, expires) VALUES"
          " (?, 1, ?, ?)", ("test:spent", t - 7200, t - 3600))
c.execute("INSERT INTO limiter (key, n, since, expires) VALUES"
          " (?, 1, ?, ?)", ("test:live", t, t + 3600))
c.commit()' "$DATA/livemail.db"
export LIVEMAIL_WML_DIR="$top_srcdir/wml"
"$B/livemail-gateway" -d -v -f "$tmp/lm.conf" -D "$DATA" \
    -u "http://127.0.0.1:$PW" -L "127.0.0.1:$PL" -H "127.0.0.1:$PH" \
    -C "127.0.0.1:$PC" 2>"$tmp/gw.log" &
pids="$pids $!" GW_PID=$!
export DATA CONF="$tmp/lm.conf" PW PS SPOOL GW_PID TMPD="$tmp"
python3 "$top_srcdir/tests/integ/email_link.py"
