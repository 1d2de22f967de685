#!/bin/sh
# Contact sheets of the talking face (issue 13), for people to look at:
# every 10th frame, the face cropped and doubled, of livemail say with a
# 25-word text and of the five Xface expression files, on each test
# face. make sheets writes them to sheets/ in the build folder (or $1).
# Needs tests/integ/lipjudge (dlib) and ImageMagick's montage.
set -e
: "${top_srcdir:?}" "${top_builddir:?}"
out=${1:-$top_builddir/sheets}
LJ="$top_builddir/tests/integ/lipjudge"
P="$top_srcdir/tests/data/photo"
F="$top_srcdir/tests/data/fap"
TEXT="Maria, I am sending you this message to say that the party is \
tomorrow at my place, please bring some bread and maybe pop music."
mkdir -p "$out"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-sheets.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
for v in astronaut-512 hopper astronaut-256-roll; do
	"$top_builddir/livemail" adapt --photo "$P/$v.jpg" --mask "$P/$v.mask" \
	    --model "$top_srcdir/data/head.lmm" --out "$tmp/$v"
	for what in say anger disgust fear joy pride; do
		rm -rf "$tmp/f"
		mkdir "$tmp/f"
		if [ "$what" = say ]; then
			"$LJ" say "$tmp/$v" "$TEXT" "$tmp/f" >"$tmp/log" 2>&1 || :
		else
			"$LJ" play "$tmp/$v" "$F/$what.fap" "$tmp/f" \
			    >"$tmp/log" 2>&1 || :
		fi
		montage "$tmp"/f/*.png -tile 8x -geometry +2+2 \
		    -background gray20 "$out/$v-$what.png"
		echo "$out/$v-$what.png"
	done
done
