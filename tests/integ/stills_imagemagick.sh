#!/bin/sh
# The .png and .wbmp stills through ImageMagick: each reads back with the
# right format, size and channels, and the dithered WBMP keeps the grey
# level of the ramp it was made from. Missing tool: skip, fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

if ! command -v convert >/dev/null 2>&1 ||
    ! command -v identify >/dev/null 2>&1; then
	missing "ImageMagick (convert, identify) is not installed"
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-stills.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# In [lo, hi]? Both decimals; awk does the arithmetic.
within() {
	awk -v v="$1" -v lo="$2" -v hi="$3" \
	    'BEGIN { exit !(v >= lo && v <= hi) }'
}

for size in "176 144" "101 80" "1 1"; do
	set -- $size
	w=$1
	h=$2
	rm -f "$tmp"/still*
	"$top_builddir/tests/unit/mkstill" "$tmp" "$w" "$h"
	ok $? "mkstill writes ${w}x$h stills"
	for f in gray:gray graya:graya rgb:srgb rgba:srgba; do
		name=${f%%:*}
		want="PNG $w $h ${f#*:}"
		got=$(identify -format '%m %w %h %[channels]' \
		    "$tmp/still-$name.png" 2>&1)
		[ "$got" = "$want" ]
		ok $? "identify still-$name.png: $want (got $got)"
	done
	got=$(identify -format '%m %w %h' "$tmp/still.wbmp" 2>&1)
	[ "$got" = "WBMP $w $h" ]
	ok $? "identify still.wbmp: WBMP $w $h (got $got)"
done

# 176x144 ramp, black at the left, white at the right.
"$top_builddir/tests/unit/mkstill" "$tmp" 176 144
got=$(identify -format '%[pixel:p{0,0}] %[pixel:p{175,143}]' \
    "$tmp/still-rgb.png")
[ "$got" = "srgb(0,0,0) srgb(255,255,255)" ]
ok $? "PNG pixels: black left, white right (got $got)"
png=$(convert "$tmp/still-gray.png" -format '%[fx:mean]' info:)
wbmp=$(convert "$tmp/still.wbmp" -format '%[fx:mean]' info:)
d=$(awk -v a="$png" -v b="$wbmp" 'BEGIN { print (a > b) ? a - b : b - a }')
within "$d" 0 0.01
ok $? "dithered WBMP keeps the mean grey (PNG $png, WBMP $wbmp)"
left=$(convert "$tmp/still.wbmp" -crop 44x144+0+0 -format '%[fx:mean]' info:)
right=$(convert "$tmp/still.wbmp" -crop 44x144+132+0 -format '%[fx:mean]' info:)
within "$left" 0.08 0.16 && within "$right" 0.84 0.92
ok $? "and the ramp: left quarter $left (0.125), right quarter $right (0.875)"
got=$(convert "$tmp/still.wbmp" -format '%k' info:)
[ "$got" = 2 ]
ok $? "the WBMP holds two colours (got $got)"

done_testing
