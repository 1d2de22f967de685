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
. "$top_srcdir/tests/integ/chromium_lib.sh"

chromium_start web-fallback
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

export TOKEN="$tok"
chromium_node "$top_srcdir/tests/integ/web_fallback.mjs"

chromium_stop
chromium_logs 8 8
done_testing
