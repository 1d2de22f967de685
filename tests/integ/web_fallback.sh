#!/bin/sh
# The page's fallback without WebGL (issue 14): headless Chromium with
# WebGL and the 3D APIs turned off (--disable-webgl --disable-3d-apis)
# opens a real message page from real livemail-wapd and livemail-renderd,
# plain and with #3d: the photo-mode MP4 plays visibly (its frames
# decode, or its GIF shows), the "Turn the head" button stays hidden, no
# canvas appears, LmPlayer.open() refuses with "no WebGL", and the page
# logs no JavaScript error. The browser's part is web_fallback.mjs.
# Missing chromium, node or the package: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/node_lib.sh"

CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
[ -x "$CHROMIUM" ] || missing "no $CHROMIUM (apt-get install chromium)"
node_modules_for playwright-core
export CHROMIUM
: "${LM_DATADIR:=$top_srcdir/data}"
: "${LIVEMAIL_WML_DIR:=$top_srcdir/wml}"
export LM_DATADIR LIVEMAIL_WML_DIR
LM="$top_builddir/livemail"

tmp=$(mktemp -d /tmp/lm-web-fallback.XXXXXX) || exit 1
wpid="" rpid="" npid=""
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
printf 'wapd {\n\tlisten 127.0.0.1:%s\n}\nlimits {\n\trate-limits no\n}\n' \
    "$P" >"$tmp/lm.conf"
PH="$top_srcdir/tests/data/photo"
TEXT="Peter bought a big map of the old harbour"
"$LM" -D "$D" user add --msisdn +385911234567 --pin 4321 >/dev/null
id=$("$LM" -D "$D" character add --owner +385911234567 --name Eileen \
    --photo "${LM_PHOTO:-$PH/astronaut-256.jpg}" \
    --mask "${LM_MASK:-$PH/astronaut-256.mask}" --public)
ok $? "character add adapts the face"
CH="$D/characters/$id"
[ -f "$CH/face.glb" ] && [ -f "$CH/face.jpg" ]
ok $? "the character has face.glb and face.jpg"
tok=$("$LM" -D "$D" send --from +385911234567 --character "$id" \
    --text "$TEXT")
ok $? "the message is queued ($tok)"

"$top_builddir/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 \
    2>"$tmp/renderd.log" &
rpid=$!
wait_log "$tmp/renderd.log" "renderd ready" 10
"$top_builddir/livemail-wapd" -d -f "$tmp/lm.conf" -D "$D" \
    -u "http://127.0.0.1:$P" 2>"$tmp/wapd.log" &
wpid=$!
wait_port "$P" 10
ok $? "livemail-wapd listens"
i=0
while ! "$LM" -D "$D" status "$tok" 2>/dev/null | grep -q "^ready "; do
	i=$((i + 1))
	[ $i -gt 600 ] && break
	sleep 0.1
done
"$LM" -D "$D" status "$tok" | grep -q "^ready "
ok $? "renderd rendered the message"

mkdir -p "$tmp/profile"
export BASE="http://127.0.0.1:$P" TOKEN="$tok" PROFILE="$tmp/profile"
export TAP_COUNT="$tmp/count" TAP_START=$n
node "$top_srcdir/tests/integ/web_fallback.mjs" &
npid=$!
wait "$npid"
rc=$?
npid=""
n=$(cat "$tmp/count" 2>/dev/null || echo "$n")
[ "$rc" -eq 0 ] || failures=$((failures + 1))
[ "$rc" -le 1 ]
ok $? "the browser's script ran to its end (exit $rc)"

for p in $wpid $rpid; do kill -TERM "$p"; done
wait "$wpid"
ok $? "wapd stops cleanly"
wait "$rpid"
ok $? "renderd stops cleanly"
wpid="" rpid=""
if [ "${failures:-0}" -ne 0 ]; then
	tail -8 "$tmp/wapd.log" | sed 's/^/# wapd: /'
	tail -8 "$tmp/renderd.log" | sed 's/^/# renderd: /'
fi
done_testing
