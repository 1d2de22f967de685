#!/bin/sh
# The look of the HTML5 pages (wml/livemail.css) in Debian's headless
# Chromium, driven by npm playwright-core, against the real
# livemail-wapd and livemail-renderd: every page at 360x740 and at
# 1280x800, the stylesheet applied (a grid of faces, the face large,
# nothing wider than a phone), the stylesheet's own headers. The
# browser's part is web_look.mjs. LM_SCREENSHOTS=DIR keeps the
# screenshots (tests/data/screens/ holds a set). Missing chromium, node
# or the package: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/node_lib.sh"

CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
[ -x "$CHROMIUM" ] || missing "no $CHROMIUM (apt-get install chromium)"
node_modules_for playwright-core
export CHROMIUM
: "${LM_DATADIR:=$top_srcdir/data}"
: "${LIVEMAIL_WML_DIR:=$top_srcdir/wml}"
export LM_DATADIR LIVEMAIL_WML_DIR

tmp=$(mktemp -d /tmp/lm-web-look.XXXXXX) || exit 1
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
# renderd makes the store first (see web_chromium.sh), then the CLI
# fills it while renderd waits, then wapd.
"$top_builddir/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 \
    2>"$tmp/renderd.log" &
rpid=$!
wait_log "$tmp/renderd.log" "renderd ready" 10
lm() {
	"$top_builddir/livemail" -f "$tmp/lm.conf" -D "$D" "$@"
}
PH="$top_srcdir/tests/data/photo"
lm user add --msisdn +385911234567 --pin 4321 >/dev/null 2>&1 &&
    lm character add --owner +385911234567 --name Ann \
    --photo "$PH/astronaut-256.jpg" --mask "$PH/astronaut-256.mask" \
    --public >/dev/null &&
    lm character add --owner +385911234567 --name Grace \
    --photo "$PH/hopper.jpg" --mask "$PH/hopper.mask" --public >/dev/null &&
    lm character add --owner +385911234567 --name "Mirror Ann" \
    --photo "$PH/astronaut-256-mirror.jpg" \
    --mask "$PH/astronaut-256-mirror.mask" >/dev/null &&
    lm character add --owner +385911234567 --name "Sunny" \
    --photo "$PH/astronaut-256-bright.jpg" \
    --mask "$PH/astronaut-256-bright.mask" --public >/dev/null
ok $? "the CLI made a user and four characters"
TOKEN=$(lm send --from +385911234567 --character 2 --to +385911234567 \
    --text "Happy birthday! Have a wonderful day, and save me some cake :)")
[ -n "$TOKEN" ]
ok $? "the CLI sent a message to the user's own number ($TOKEN)"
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
export BASE="http://127.0.0.1:$P" SHOTS PROFILE="$tmp/profile" TOKEN
export PHOTO="$PH/astronaut-256.jpg"
export CSS="$LIVEMAIL_WML_DIR/livemail.css"
export TAP_COUNT="$tmp/count" TAP_START="$n"
node "$top_srcdir/tests/integ/web_look.mjs" &
npid=$!
wait "$npid"
rc=$?
npid=""
n=$(cat "$tmp/count" 2>/dev/null || echo "$n")
[ "$rc" -eq 0 ] || failures=$((failures + 1))
[ "$rc" -le 1 ]
ok $? "the browser's script ran to its end (exit $rc)"

grep -q "job-1 render done secs=" "$tmp/renderd.log"
ok $? "renderd rendered the message"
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
