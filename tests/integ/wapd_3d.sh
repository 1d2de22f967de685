#!/bin/sh
# livemail-wapd serves the 3D message (livemail-wapd(8)): /m/TOKEN.fba,
# .ogg and .m4a with their MIME types, ETags and ranges; a character's
# model at /g/HASH.glb, immutable and without its id; /fba.js; and the
# message view gains <model>, <fba> and <speech> (seen through an
# identity stylesheet in place of html5.xsl). Checks in wapd_3d.py.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
scratch wapd-3d
"$B/tests/golden/wapd_pages" seed "$tmp/livemail.db" >"$tmp/seed" ||
    missing "wapd_pages cannot seed a store"
PORT=$(free_port)
mkdir "$tmp/wml"
cp "$top_srcdir"/wml/*.xsl "$top_srcdir"/wml/*.js "$tmp/wml/"
cat >"$tmp/wml/html5.xsl" <<'XSL'
<?xml version="1.0"?>
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform">
<xsl:output method="xml"/>
<xsl:template match="/"><xsl:copy-of select="/"/></xsl:template>
</xsl:stylesheet>
XSL
cat >"$tmp/wapd.conf" <<CONF
wapd {
	listen 127.0.0.1:$PORT
}
limits {
	rate-limits no
}
CONF
LIVEMAIL_WML_DIR="$tmp/wml" "$B/livemail-wapd" -d -v -f "$tmp/wapd.conf" \
    -D "$tmp" -u "http://127.0.0.1:$PORT" 2>"$tmp/wapd.log" &
pids="$pids $!"
export PORT SEED="$tmp/seed" DB="$tmp/livemail.db" LOG="$tmp/wapd.log"
python3 "$top_srcdir/tests/integ/wapd_3d.py"
