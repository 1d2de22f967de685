#!/bin/sh
# livemail mask (issue 17): the landmark model's mask with "# confidence
# N"; a photo without a face (a meadow, a coffee cup, a cat) still gets
# the generic mask on standard output, but exit 3 and one line on
# standard error, and confidence 0.00. The masks found pass livemail
# adapt's checks.
. "$top_srcdir/tests/integ/lib.sh"
LM="$top_builddir/livemail"
P="$top_srcdir/tests/data/photo"
scratch mask-cli

if ! grep -q '^#define HAVE_DLIB 1' "$top_builddir/config.h" ||
    [ ! -r /usr/share/dlib/shape_predictor_68_face_landmarks.dat ]; then
	missing "dlib and libdlib-data (scripts/deps-build.txt)"
fi

for v in hopper astronaut-256 astronaut-crop astronaut-256-roll; do
	"$LM" mask --photo "$P/$v.jpg" >"$tmp/$v.mask" 2>"$tmp/err"
	rc=$?
	conf=$(sed -n 's/^# confidence \([0-9.]*\)$/\1/p' "$tmp/$v.mask")
	[ $rc -eq 0 ] && [ ! -s "$tmp/err" ] &&
	    [ "$(grep -c '^[0-9]' "$tmp/$v.mask")" -eq 26 ] &&
	    awk -v c="$conf" 'BEGIN { exit !(c != "" && c >= 0.5 && c <= 1) }'
	ok $? "$v: exit $rc, 26 points, # confidence $conf"
	"$LM" adapt --photo "$P/$v.jpg" --mask "$tmp/$v.mask" \
	    --out "$tmp/$v.ch" 2>"$tmp/err"
	ok $? "$v: livemail adapt accepts the mask $(head -1 "$tmp/err")"
done

for v in noface-meadow noface-coffee noface-cat; do
	"$LM" mask --photo "$P/$v.jpg" >"$tmp/$v.mask" 2>"$tmp/err"
	rc=$?
	[ $rc -eq 3 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
	    grep -q "^livemail: .*$v.jpg: no face found" "$tmp/err" &&
	    [ "$(grep -c '^[0-9]' "$tmp/$v.mask")" -eq 26 ] &&
	    grep -qx '# confidence 0.00' "$tmp/$v.mask"
	ok $? "$v: exit $rc, the generic mask, confidence 0.00: $(cat "$tmp/err")"
done

# Bad input is still exit 2, not 3.
"$LM" mask --photo "$P/not-an-image.txt" >/dev/null 2>"$tmp/err"
ok $(( $? != 2 )) "not a photo: exit 2 ($(cat "$tmp/err"))"
done_testing
