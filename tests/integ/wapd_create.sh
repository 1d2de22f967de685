#!/bin/sh
# livemail-wapd's web-only parts against the real daemon on loopback:
# making a character from an uploaded photo (multipart/form-data, bad
# uploads, the mask editor's page and its errors, EXIF and GPS gone from
# everything stored), drafts and deleting that are not yours, deleting
# your own, the scripts it serves, and the progress page's long poll
# woken through the notify folder or by polling the store. The checks
# are in wapd_create.py; no renderd runs, so messages wait where put.
. "$top_srcdir/tests/integ/lib.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
tmp=$(mktemp -d /tmp/lm-wapd-create.XXXXXX) || exit 1
pid=""
cleanup() {
	[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT

P=$(free_port)
mkdir -p "$tmp/d"
# A small max-upload and max-body to try them; a short timeout, so the
# long poll's own timeout (timeout - 2 s) comes quickly.
cat >"$tmp/wapd.conf" <<CONF
wapd {
	listen 127.0.0.1:$P
	max-body 1M
	timeout 5s
}
limits {
	rate-limits no
	max-upload 200K
}
CONF
"$top_builddir/livemail-wapd" -d -v -f "$tmp/wapd.conf" -D "$tmp/d" \
    -u "http://127.0.0.1:$P" 2>"$tmp/wapd.log" &
pid=$!
if ! wait_port "$P" 10; then
	missing "livemail-wapd did not start: $(tail -1 "$tmp/wapd.log")"
fi
export PORT=$P PID=$pid DATA="$tmp/d" LOG="$tmp/wapd.log"
export PHOTOS="$top_srcdir/tests/data/photo"
"$PY" "$top_srcdir/tests/integ/wapd_create.py"
