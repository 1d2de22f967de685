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
. "$top_srcdir/tests/integ/chromium_lib.sh"

chromium_start web-look
# renderd makes the store first (chromium_lib.sh), then the CLI fills
# it while renderd waits, then wapd.
chromium_renderd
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
if ! chromium_wapd -v || ! grep -q "renderd ready" "$tmp/renderd.log"
then
	tail -n 3 "$tmp/wapd.log" "$tmp/renderd.log" | sed 's/^/# /'
	missing "livemail-wapd or livemail-renderd did not start"
fi

SHOTS=${LM_SCREENSHOTS:-$tmp/shots}
mkdir -p "$SHOTS"
export SHOTS TOKEN PHOTO="$PH/astronaut-256.jpg"
export CSS="$LIVEMAIL_WML_DIR/livemail.css"
chromium_node "$top_srcdir/tests/integ/web_look.mjs"

grep -q "job-1 render done secs=" "$tmp/renderd.log"
ok $? "renderd rendered the message"
chromium_stop
! grep -q "Sanitizer" "$tmp/wapd.log" "$tmp/renderd.log"
ok $? "no sanitizer report from either daemon"
chromium_logs 15 8
done_testing
