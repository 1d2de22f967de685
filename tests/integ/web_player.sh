#!/bin/sh
# The 3D player (wml/player.js) against the C player: headless Chromium
# (WebGL by SwiftShader) opens a real message from real livemail-wapd and
# livemail-renderd, plays it, holds five frames spread over it (the mouth
# at its widest and the head at its most turned among them) and each
# canvas must match `livemail render --mode 3d --texture face.jpg` of the
# same frame at 512x512: silhouettes (IoU) >= 99 %, PSNR >= 30 dB inside
# both away from a 2-pixel band along them. The frames are the message's
# own .fba when the page links one (with wml/fba.js); else, until wapd
# serves the 3D message, a page of this test's own over face.glb with the
# frames of `livemail say --out x.fap` for the same text (said as a
# diagnostic). The browser's part is web_player.mjs. LM_SCREENSHOTS=DIR
# keeps the frames (player-N.png, c-N.png); LM_PHOTO and LM_MASK play
# another face. Missing chromium, node or the
# package: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/chromium_lib.sh"

chromium_start web-player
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

chromium_renderd
chromium_wapd
ok $? "livemail-wapd listens"
chromium_ready "$tok"
ok $? "renderd rendered the message"

# The frames the C side renders: the page's .fba, or our own .fap.
"$LM" say --model "$CH" --text "$TEXT" --out "$tmp/own.fap" >/dev/null 2>&1
ok $? "livemail say writes the message's FAPs as .fap"

SHOTS=${LM_SCREENSHOTS:-$tmp/shots}
mkdir -p "$SHOTS"
export TOKEN="$tok" CHAR="$CH" LM SHOTS TMPD="$tmp" OWNFAP="$tmp/own.fap"
export WML="$LIVEMAIL_WML_DIR"
chromium_node "$top_srcdir/tests/integ/web_player.mjs"

chromium_stop
chromium_logs 8 8
done_testing
