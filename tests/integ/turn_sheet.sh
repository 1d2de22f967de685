#!/bin/sh
# The contact sheet of the turned head (issue 14), for people to look
# at: livemail render --mode 3d with FAP 49 (yaw) -35, -15, 0, 15, 35
# degrees and FAP 48 (pitch) -15 and 15, a row for each test face.
# make turn-sheet writes it to sheets/turn.png in the build folder (or
# $1). Needs ImageMagick's montage.
set -e
: "${top_srcdir:?}" "${top_builddir:?}"
out=${1:-$top_builddir/sheets/turn.png}
LM="$top_builddir/livemail"
P="$top_srcdir/tests/data/photo"
poses="-35:0 -15:0 0:0 15:0 35:0 0:-15 0:15"
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-turn.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# One frame a pose: only FAPs 48 and 49 set, in AU (1e-5 rad).
mask=$(printf '%047d11%019d' 0 0)
{
	echo "2.1 turn 25 $(echo $poses | wc -w)"
	i=0
	for p in $poses; do
		echo "$mask"
		echo "$i $((${p#*:} * 174533 / 100)) $((${p%%:*} * 174533 / 100))"
		i=$((i + 1))
	done
} >"$tmp/turn.fap"
for v in astronaut-256 hopper; do
	"$LM" adapt --photo "$P/$v.jpg" --mask "$P/$v.mask" \
	    --model "$top_srcdir/data/head.lmm" --out "$tmp/$v" >/dev/null
	i=0
	for p in $poses; do
		"$LM" render --model "$tmp/$v" --out "$tmp/$v-$i.png" \
		    --size 256x256 --mode 3d --fap "$tmp/turn.fap" --frame $i
		i=$((i + 1))
	done
done
montage "$tmp"/astronaut-256-?.png "$tmp"/hopper-?.png -tile 7x2 \
    -geometry +2+2 -background gray20 "$out"
echo "$out"
