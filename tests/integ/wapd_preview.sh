#!/bin/sh
# Previews on the real livemail-wapd (livemail-wapd(8), PREVIEW): only
# their signed-in sender sees the page and the media; Send delivers the
# media already rendered (no second job), once; compose's Preview makes
# a message with no delivery; an unsent one is gone after its hour. The
# checks are in wapd_preview.py, over a seeded store.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
scratch wapd-preview
"$B/tests/golden/wapd_pages" seed "$tmp/livemail.db" >"$tmp/seed" ||
    missing "wapd_pages cannot seed a store"
PORT=$(free_port)
cat >"$tmp/wapd.conf" <<CONF
wapd {
	listen 127.0.0.1:$PORT
}
limits {
	rate-limits no
}
CONF
export LIVEMAIL_WML_DIR="$top_srcdir/wml"
export PORT SEED="$tmp/seed" DB="$tmp/livemail.db" LOG="$tmp/wapd.log"
export WAPD="$B/livemail-wapd" CONF="$tmp/wapd.conf" DATA="$tmp"
python3 "$top_srcdir/tests/integ/wapd_preview.py"
