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
. "$top_srcdir/tests/integ/chromium_lib.sh"

chromium_start web-chromium
chromium_renderd
if ! chromium_wapd -v || ! grep -q "renderd ready" "$tmp/renderd.log"
then
	tail -n 3 "$tmp/wapd.log" "$tmp/renderd.log" | sed 's/^/# /'
	missing "livemail-wapd or livemail-renderd did not start"
fi

SHOTS=${LM_SCREENSHOTS:-$tmp/shots}
mkdir -p "$SHOTS"
export DATA="$D" SHOTS
export PHOTO="$top_srcdir/tests/data/photo/astronaut-256.jpg"
chromium_node "$top_srcdir/tests/integ/web_chromium.mjs"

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
chromium_stop
! grep -q "Sanitizer" "$tmp/wapd.log" "$tmp/renderd.log"
ok $? "no sanitizer report from either daemon"
chromium_logs 15 8
done_testing
