#!/bin/sh
# A character made from a phone against the real livemail-wapd on
# loopback: an XHTML-MP browser (no cookies, no script) uploads a photo,
# sees the mask drawn on it as a GIF, nudges a point with links and
# creates the character, which is listed and speaks; WML 1.x is told to
# send the photo by MMS to the short code. The checks are in
# wapd_phone.py; each XHTML-MP page is checked against XHTML Basic 1.1
# with xmllint. Then Debian's headless Chromium renders the pages at
# 240x320 (LM_SCREENSHOTS=DIR keeps the PNGs).
. "$top_srcdir/tests/integ/lib.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
: "${LM_DATADIR:=$top_srcdir/data}"
: "${LIVEMAIL_WML_DIR:=$top_srcdir/wml}"
export LM_DATADIR LIVEMAIL_WML_DIR
tmp=$(mktemp -d /tmp/lm-wapd-phone.XXXXXX) || exit 1
pid=""
cleanup() {
	[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT

P=$(free_port)
mkdir -p "$tmp/d" "$tmp/pages"
cat >"$tmp/wapd.conf" <<CONF
wapd {
	listen 127.0.0.1:$P
	max-body 1M
}
gateway {
	short-code 54321
}
limits {
	rate-limits no
	max-upload 200K
}
CONF
lm="$top_builddir/livemail"
"$lm" -D "$tmp/d" user add --msisdn +385911234567 --pin 4321 \
    >/dev/null 2>&1 &&
    "$lm" -D "$tmp/d" user add --msisdn +385917654321 --pin 8765 \
    >/dev/null 2>&1
ok $? "two phone users (livemail user add)"
"$top_builddir/livemail-wapd" -d -v -f "$tmp/wapd.conf" -D "$tmp/d" \
    -u "http://127.0.0.1:$P" 2>"$tmp/wapd.log" &
pid=$!
if ! wait_port "$P" 10; then
	missing "livemail-wapd did not start: $(tail -1 "$tmp/wapd.log")"
fi

# XHTML-MP 1.2 against XHTML Basic 1.1 through a local catalog, as
# tests/golden/wapd.sh: nothing is fetched.
CATALOG=
dtd=$(find /usr/share/xml/w3c-sgml-lib -name xhtml-basic11.dtd 2>/dev/null |
    head -1)
if [ -n "$dtd" ] && command -v xmllint >/dev/null; then
	cat >"$tmp/catalog.xml" <<CAT
<?xml version="1.0"?>
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
<public publicId="-//WAPFORUM//DTD XHTML Mobile 1.2//EN" uri="file://$dtd"/>
<nextCatalog catalog="/usr/share/xml/w3c-sgml-lib/schema/dtd/catalog.xml"/>
</catalog>
CAT
	CATALOG=$tmp/catalog.xml
elif [ -n "${CI:-}" ]; then
	ok 1 "w3c-sgml-lib and xmllint (libxml2-utils) are installed"
fi
export PORT=$P DATA="$tmp/d" PAGES="$tmp/pages" CATALOG LOG="$tmp/wapd.log"
export PHOTOS="$top_srcdir/tests/data/photo"
export TAP_START=$n TAP_COUNT="$tmp/count"
"$PY" "$top_srcdir/tests/integ/wapd_phone.py"
[ $? -eq 0 ] || failures=$((failures + 1))
n=$(cat "$tmp/count" 2>/dev/null || echo "$n")

grep -q "wapd photo-uploaded user=1 .* size=256x256 face=detected" \
    "$tmp/wapd.log"
ok $? "wapd: the phone's photo was uploaded and its face found"
grep -q "wapd nudge-refused reason=\"unknown point 9.99\"" "$tmp/wapd.log"
ok $? "wapd logs a refused nudge with its reason"

# The pages as a 240x320 phone shows them: Chromium loads the saved
# XHTML-MP (the image comes from wapd, its session in the URL).
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
SHOTS=${LM_SCREENSHOTS:-$tmp/shots}
mkdir -p "$SHOTS"
if [ -x "$CHROMIUM" ]; then
	gifs=$(grep -c "type=image/gif" "$tmp/wapd.log")
	# NAME PAGE HEIGHT: the page at 240 x HEIGHT into phone-NAME.png.
	for shot in "create create 320" "mask shot-mask 320" \
	    "mask-noface mask-noface 320" "mask-whole shot-mask 1100"; do
		set -- $shot
		rm -f "$SHOTS/phone-$1.png"
		timeout 60 "$CHROMIUM" --headless=new --no-sandbox \
		    --disable-gpu --hide-scrollbars --no-first-run \
		    --user-data-dir="$tmp/profile" --window-size=240,"$3" \
		    --screenshot="$SHOTS/phone-$1.png" \
		    "file://$tmp/pages/$2.xhtml" >"$tmp/chromium.log" 2>&1
		# PNG: the IHDR's width and height at octets 16 to 23.
		size=$(od -An -tu4 --endian=big -j16 -N8 "$SHOTS/phone-$1.png" \
		    2>/dev/null | tr -s ' ' | sed 's/^ //')
		[ "$size" = "240 $3" ]
		ok $? "Chromium renders $2 at 240x$3 ($size)"
	done
	# The image came from wapd: the draft's owner's session in its URL.
	[ "$(grep -c "type=image/gif" "$tmp/wapd.log")" -ge $((gifs + 2)) ]
	ok $? "Chromium fetched the mask images from wapd (GIFs before: $gifs)"
	grep "image/gif" "$tmp/wapd.log" | tail -5 | sed "s/^/# /"
else
	missing_check "$CHROMIUM (apt-get install chromium)"
fi
done_testing
