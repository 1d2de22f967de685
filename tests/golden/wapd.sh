#!/bin/sh
# Golden pages of livemail-wapd: every page in every markup, rendered from
# fixed store content through the real stylesheets (wapd_pages), compared
# with tests/golden/wapd/*.ref; every WML deck compiled by Kannel's WML
# compiler (under 1400 bytes, under the bound wapd pages by) and libwbxml,
# every XHTML-MP page valid against XHTML Basic 1.1, every HTML5 page
# well-formed. UPDATE_GOLDEN=1 rewrites the .ref files.
. "$top_srcdir/tests/integ/lib.sh"
REF=$top_srcdir/tests/golden/wapd
WML_TESTER=${KANNEL_TEST:-/usr/lib/kannel/test}/wml_tester
tmp=$(mktemp -d /tmp/lm-golden.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

mkdir "$tmp/out"
"$top_builddir/tests/golden/wapd_pages" render "$top_srcdir/wml" "$tmp/out" \
    >"$tmp/render.log" 2>&1
ok $? "wapd_pages renders every page ($(cat "$tmp/render.log"))"

if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
	mkdir -p "$REF"
	rm -f "$REF"/*.ref
	for f in "$tmp"/out/*.wml "$tmp"/out/*.xhtml "$tmp"/out/*.html; do
		cp "$f" "$REF/$(basename "$f").ref"
	done
	diag "golden files rewritten in $REF"
fi

for ref in "$REF"/*.ref; do
	name=$(basename "$ref" .ref)
	if cmp -s "$ref" "$tmp/out/$name"; then
		ok 0 "$name matches its golden file"
	else
		ok 1 "$name matches its golden file"
		diff -u "$ref" "$tmp/out/$name" 2>&1 | head -20 | sed 's/^/# /'
	fi
done
for f in "$tmp"/out/*.wml "$tmp"/out/*.xhtml "$tmp"/out/*.html; do
	[ -f "$REF/$(basename "$f").ref" ]
	ok $? "$(basename "$f") has a golden file"
done

# WML: Kannel's compiler (the one wapbox runs) and libwbxml.
have_kannel=0
[ -x "$WML_TESTER" ] && have_kannel=1
have_wbxml=0
command -v xml2wbxml >/dev/null && command -v wbxml2xml >/dev/null &&
    have_wbxml=1
for f in "$tmp"/out/*.wml; do
	name=$(basename "$f")
	if [ $have_kannel = 1 ]; then
		"$WML_TESTER" "$f" >"$tmp/k.log" 2>&1
		rc=$?
		rm -f "$tmp/k.wmlc"
		"$WML_TESTER" -b -f "$tmp/k.wmlc" "$f" >/dev/null 2>&1
		size=$(wc -c <"$tmp/k.wmlc" 2>/dev/null || echo 0)
		bound=$(awk -v n="$name" '$1 == n { print $2 }' \
		    "$tmp/out/estimates.txt")
		[ $rc = 0 ] && ! grep -q 'ERROR\|WARNING' "$tmp/k.log" &&
		    [ "$size" -gt 0 ]
		ok $? "$name compiles with Kannel's WML compiler"
		grep 'ERROR\|WARNING' "$tmp/k.log" | head -3 | sed 's/^/# /'
		[ "$size" -lt 1400 ] && [ "$size" -le "${bound:-0}" ]
		ok $? "$name is $size bytes compiled (< 1400, bound $bound)"
	else
		missing_check "$name: Kannel's wml_tester (kannel-extras)"
	fi
	if [ $have_wbxml = 1 ]; then
		xml2wbxml -o "$tmp/w.wbxml" "$f" >"$tmp/w.log" 2>&1 &&
		    [ "$(od -An -tx1 -j1 -N1 "$tmp/w.wbxml" | tr -d ' ')" = 04 ] &&
		    wbxml2xml -o "$tmp/w.xml" "$tmp/w.wbxml" >>"$tmp/w.log" 2>&1
		ok $? "$name encodes as WML 1.1 with libwbxml and back"
	else
		missing_check "$name: libwbxml's tools (libwbxml2-utils)"
	fi
done

# XHTML-MP 1.2 against XHTML Basic 1.1 (the profile MP 1.2 follows),
# through a local catalog: nothing is fetched.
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
	for f in "$tmp"/out/*.xhtml; do
		XML_CATALOG_FILES="$tmp/catalog.xml" xmllint --noout --nonet \
		    --valid "$f" >"$tmp/x.log" 2>&1
		ok $? "$(basename "$f") is valid XHTML Basic 1.1"
		head -4 "$tmp/x.log" | sed 's/^/# /'
	done
else
	missing_check "w3c-sgml-lib and xmllint (libxml2-utils)"
fi

PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
"$PY" "$top_srcdir/tests/golden/wapd.py" "$tmp"/out/*.html >"$tmp/h.log" 2>&1
while IFS="$(printf '\t')" read -r name rc why; do
	ok "$rc" "$name is well-formed HTML5"
	[ -n "$why" ] && diag "$why"
done <"$tmp/h.log"
[ -s "$tmp/h.log" ]
ok $? "the HTML5 checker ran"
done_testing
