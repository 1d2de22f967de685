#!/bin/sh
# The web client as a person uses it, in Debian's headless Chromium
# driven by npm playwright-core (tests/package.json): sign up, upload a
# photo, drag a mask point, make the character, compose, send, and watch
# the finished GIF play, against the real livemail-wapd and
# livemail-renderd on a temporary data folder. The browser's part is
# web_chromium.mjs. LM_SCREENSHOTS=DIR keeps the screenshots it takes
# (editor.png, message.png). Missing chromium, node or the package:
# skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/node_lib.sh"

CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
[ -x "$CHROMIUM" ] || missing "no $CHROMIUM (apt-get install chromium)"
node_modules_for playwright-core
export CHROMIUM
: "${LM_DATADIR:=$top_srcdir/data}"
: "${LIVEMAIL_WML_DIR:=$top_srcdir/wml}"
export LM_DATADIR LIVEMAIL_WML_DIR

tmp=$(mktemp -d /tmp/lm-web-chromium.XXXXXX) || exit 1
wpid="" rpid="" npid=""
# On the way out after a failure only: what is still running is ours,
# and the browser and renderd's workers are found by this run's folder.
cleanup() {
	for p in $npid $wpid $rpid; do kill -9 "$p" 2>/dev/null; done
	[ -n "$rpid" ] && pkill -9 -f "livemail-renderd.*$tmp" 2>/dev/null
	[ -n "$npid" ] && pkill -9 -f "chromium.*$tmp/profile" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT

P=$(free_port)
D="$tmp/d"
mkdir -p "$D"
cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$P
}
limits {
	rate-limits no
}
CONF
# renderd first: two processes creating a new store at once may both
# run its first migration (store_migrate reads user_version outside its
# transaction), so wapd starts once renderd has made it.
"$top_builddir/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 \
    2>"$tmp/renderd.log" &
rpid=$!
wait_log "$tmp/renderd.log" "renderd ready" 10
"$top_builddir/livemail-wapd" -d -v -f "$tmp/lm.conf" -D "$D" \
    -u "http://127.0.0.1:$P" 2>"$tmp/wapd.log" &
wpid=$!
if ! wait_port "$P" 10 || ! grep -q "renderd ready" "$tmp/renderd.log"
then
	tail -n 3 "$tmp/wapd.log" "$tmp/renderd.log" | sed 's/^/# /'
	missing "livemail-wapd or livemail-renderd did not start"
fi

SHOTS=${LM_SCREENSHOTS:-$tmp/shots}
mkdir -p "$SHOTS" "$tmp/profile"
export BASE="http://127.0.0.1:$P" DATA="$D" SHOTS PROFILE="$tmp/profile"
export PHOTO="$top_srcdir/tests/data/photo/astronaut-256.jpg"
export TAP_COUNT="$tmp/count"
node "$top_srcdir/tests/integ/web_chromium.mjs" &
npid=$!
wait "$npid"
rc=$?
npid=""
n=$(cat "$tmp/count" 2>/dev/null || echo 0)
[ "$rc" -eq 0 ] || failures=$((failures + 1))
[ "$rc" -le 1 ]
ok $? "the browser's script ran to its end (exit $rc)"

# What the daemons say about it.
grep -q "wapd photo-uploaded user=1 .* size=256x256 face=detected" \
    "$tmp/wapd.log"
ok $? "wapd: the photo was uploaded and its face found"
grep -q "wapd character-created id=1 " "$tmp/wapd.log"
ok $? "wapd: the character was made"
grep -q "job-1 render done secs=" "$tmp/renderd.log"
ok $? "renderd rendered the message"
[ -z "$(ls "$D/tmp")" ]
ok $? "no draft is left in the data folder"
for p in $wpid $rpid; do kill -TERM "$p"; done
wait "$wpid"
ok $? "wapd stops cleanly"
wait "$rpid"
ok $? "renderd stops cleanly"
wpid="" rpid=""
! grep -q "Sanitizer" "$tmp/wapd.log" "$tmp/renderd.log"
ok $? "no sanitizer report from either daemon"
if [ "${failures:-0}" -ne 0 ]; then
	tail -15 "$tmp/wapd.log" | sed 's/^/# wapd: /'
	tail -8 "$tmp/renderd.log" | sed 's/^/# renderd: /'
fi
done_testing
