#!/bin/sh
# Issue 3's acceptance on real portraits: skimage's public-domain
# astronaut at 256 and 512 pixels and variants of it (mirrored, brighter,
# cut off centre to 320x240, the head rolled 14 degrees), each with a
# mask placed by hand. livemail adapt writes the character; the neutral
# face-mode render covers the mask's hull and reproduces the photo there;
# every feature vertex lies on its mask point; with the jaw fully open no
# ghost of the original chin shows and there is one mouth (measured by
# adapt_measure, which also shows that renderers with a ghost fail the
# measure); face.wrl goes through tovrmlx3d and face.glb through the
# Khronos validator; every bad input of the issue exits 2 with one line;
# livemail mask finds the face. Figures are bounded by
# tests/golden/adapt.ref.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
LM="$B/livemail"
AM="$B/tests/integ/adapt_measure"
P="$top_srcdir/tests/data/photo"
GOLD="$top_srcdir/tests/golden/adapt.ref"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-adapt.XXXXXX") || exit 1
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
echo "# the figures golden() checked" >"$tmp/golden.seen"

# Bound a figure by the golden file: "photo figure low high". A figure
# with no bound there fails; golden_all (at the end) fails the bounds
# that no figure met.
golden() {
	bound=$(awk -v p="$1" -v k="$2" '$1 == p && $2 == k { print $3, $4 }' \
	    "$GOLD")
	echo "$1 $2" >>"$tmp/golden.seen"
	if [ -z "$bound" ]; then
		ok 1 "$1: $2 $3 has a bound in adapt.ref"
		return
	fi
	set -- "$1" "$2" "$3" $bound
	awk -v v="$3" -v lo="$4" -v hi="$5" 'BEGIN {
		exit !(lo != "" && hi != "" && v + 0 >= lo + 0 &&
		    v + 0 <= hi + 0) }'
	ok $? "$1: $2 $3 in $4..$5 (golden)"
}
golden_all() {
	unmet=$(awk 'NR == FNR { seen[$1 " " $2] = 1; next }
	    !/^#/ && NF && !(($1 " " $2) in seen) { printf " %s:%s", $1, $2 }' \
	    "$tmp/golden.seen" "$GOLD")
	[ -z "$unmet" ]
	ok $? "every bound of adapt.ref was measured${unmet:+ (not:$unmet)}"
}

# Each line adapt_measure prints is a test, or a figure for golden().
measure() {
	tag=$1
	shift
	"$AM" "$@" >"$tmp/m.out" 2>"$tmp/m.err"
	rc=$?
	# Not a measure's verdict: unreadable input, or a sanitizer's report.
	if [ $rc -gt 1 ] || [ -s "$tmp/m.err" ]; then
		ok 1 "$tag: adapt_measure $1 exits $rc"
		diag "$(head -20 "$tmp/m.err")"
		return
	fi
	while IFS='	' read -r verdict what rest; do
		case $verdict in
		pass)		ok 0 "$tag: $what" ;;
		fail)		ok 1 "$tag: $what" ;;
		todo-pass)	todo 0 "$tag: $what" "measure blind here" ;;
		todo-fail)	todo 1 "$tag: $what" "measure blind here" ;;
		value)		golden "$tag" "$what" "$rest" ;;
		esac
	done <"$tmp/m.out"
}

# FAP 3 (open_jaw) alone: frame 0 at 2048, the head's documented maximum
# (livemail-model(5): keyed up to 2048), frame 1 at 4320, the largest a
# .fap may carry (livemail-fap(5)), which the head clamps to 2048. The
# mask lines are the one-word form: FAPs 1 to 68, only the third set.
m68=00100000000000000000000000000000000000000000000000000000000000000000
cat >"$tmp/jaw.fap" <<EOF
# open_jaw at its maximum, written by hand from livemail-fap(5)
2.1 open-jaw 25 2
$m68
0 2048
$m68
1 4320
EOF

files="character.lmm photo.png texture.png mask.txt face.wrl face.glb"
files="$files face.jpg preview.gif"
for v in astronaut-256 astronaut-512 astronaut-256-mirror \
    astronaut-256-bright astronaut-crop astronaut-256-roll; do
	d="$tmp/$v"
	mkdir "$d"
	"$LM" adapt --photo "$P/$v.jpg" --mask "$P/$v.mask" --out "$d/ch" \
	    2>"$d/err"
	rc=$?
	[ $rc -eq 0 ] && [ ! -s "$d/err" ]
	ok $? "$v: livemail adapt exits 0, stderr empty"
	[ $rc -eq 0 ] || { diag "$(cat "$d/err")"; continue; }
	miss=
	for f in $files; do
		[ -s "$d/ch/$f" ] || miss="$miss $f"
	done
	[ -z "$miss" ]
	ok $? "$v: the folder has $files${miss:+ (missing:$miss)}"
	"$LM" render --model "$d/ch" --mode face --out "$d/face.png" &&
	    "$LM" render --model "$d/ch" --out "$d/neutral.png" &&
	    "$LM" render --model "$d/ch" --out "$d/jaw.png" \
	    --fap "$tmp/jaw.fap" --frame 0
	ok $? "$v: render face and photo mode, and the jaw open"
	measure "$v" all "$d/ch" "$P/$v.mask" "$P/$v.jpg" "$d/face.png" \
	    "$tmp/jaw.fap" "$d/neutral.png" "$d/jaw.png"
done
golden_all
# The measures can fail: the points 2 px off, the brighter photo.
d="$tmp/astronaut-256"
awk '!/^#/ { $2 += 2 } { print }' "$P/astronaut-256.mask" >"$tmp/off.mask"
"$AM" points "$d/ch" "$tmp/off.mask" >"$tmp/m.out"
[ $? -eq 1 ] && grep -q '^fail	26 feature vertices' "$tmp/m.out"
ok $? "points 2 px off fail: $(sed -n 's/^fail	//p' "$tmp/m.out" | head -1)"
"$AM" face "$d/ch" "$P/astronaut-256.mask" "$P/astronaut-256-bright.jpg" \
    "$d/face.png" >"$tmp/m.out"
[ $? -eq 1 ] && grep -q '^fail	face mode matches' "$tmp/m.out"
ok $? "another photo fails: $(sed -n 's/^fail	//p' "$tmp/m.out" | head -1)"
"$LM" render --model "$d/ch" --out "$d/jaw1.png" --fap "$tmp/jaw.fap" \
    --frame 1 && cmp -s "$d/jaw.png" "$d/jaw1.png"
ok $? "open_jaw 4320 draws as the head's maximum, 2048"

# preview.gif: a GIF of 88x72 for phone lists.
g="$tmp/astronaut-512/ch/preview.gif"
case $(head -c 6 "$g") in GIF87a | GIF89a) r=0 ;; *) r=1 ;; esac
[ $r -eq 0 ] && [ "$(od -An -tu1 -j6 -N4 "$g" | tr -s ' ')" = " 88 0 72 0" ]
ok $? "preview.gif is a GIF of 88x72"

# Vertex and face counts of the character, then of what a reader reads.
ch="$tmp/astronaut-256/ch"
"$AM" counts "$ch" >"$tmp/counts"
nv=$(awk '$1 == "vertices" { print $2 }' "$tmp/counts")
nt=$(awk '$1 == "triangles" { print $2 }' "$tmp/counts")
ntex=$(awk '$1 == "textured" { print $2 }' "$tmp/counts")
diag "the adapted head: $nv vertices, $nt triangles, $ntex textured"

. "$top_srcdir/tests/integ/vrml_lib.sh"
if command -v tovrmlx3d >/dev/null 2>&1; then
	(cd "$ch" && tovrmlx3d face.wrl >"$tmp/conv.x3dv" 2>"$tmp/conv.err")
	rc=$?
	[ $rc -eq 0 ] && [ ! -s "$tmp/conv.err" ]
	ok $? "tovrmlx3d converts face.wrl, nothing on stderr"
	[ -s "$tmp/conv.err" ] && diag "$(head -20 "$tmp/conv.err")"
	for f in "$ch/face.wrl" "$tmp/conv.x3dv"; do
		a=$(count_points '[ \t]Coordinate[ \t]*\{' 3 "$f")
		b=$(count_points 'TextureCoordinate[ \t]*\{' 2 "$f")
		c=$(count_faces coordIndex "$f")
		e=$(count_faces texCoordIndex "$f")
		what="$a vertices, $b uv, $c faces, $e textured"
		[ "$a $b $c $e" = "$nv $nv $nt $ntex" ]
		ok $? "$(basename "$f"): $what (model: $nv, $nt, $ntex)"
	done
else
	missing_check "tovrmlx3d is installed (apt-get install view3dscene)"
fi

# gltf-validator as tests/integ/gltf_validator.sh finds it; failing
# that (make distcheck) installed here, not to race that test's npm ci.
nodedir=
for d in "$top_srcdir/tests" "$top_builddir/tests"; do
	[ -f "$d/node_modules/gltf-validator/package.json" ] && nodedir=$d &&
	    break
done
if [ -z "$nodedir" ] && command -v npm >/dev/null 2>&1; then
	mkdir "$tmp/node" && cp "$top_srcdir/tests/package.json" \
	    "$top_srcdir/tests/package-lock.json" "$tmp/node/" &&
	    (cd "$tmp/node" && npm ci --no-audit --no-fund) \
	    >"$tmp/npm.log" 2>&1 && nodedir="$tmp/node"
	[ -n "$nodedir" ] || diag "$(tail -5 "$tmp/npm.log")"
fi
if command -v node >/dev/null 2>&1 && [ -n "$nodedir" ]; then
	LM_NODE_DIR=$nodedir node "$top_srcdir/tests/integ/gltf-validate.mjs" \
	    "$ch/face.glb" >"$tmp/report" 2>&1
	head -1 "$tmp/report" | grep -q '^errors 0 '
	ok $? "gltf-validator: face.glb: $(head -1 "$tmp/report")"
	grep -q "^info-summary .* triangles=$nt " "$tmp/report"
	ok $? "gltf-validator counts $nt triangles"
	sed -n '2,$p' "$tmp/report" | grep -v '^info-summary' | head -10 |
	    while read -r l; do diag "$l"; done
else
	missing_check "node and gltf-validator (cd tests && npm ci)"
fi

# livemail mask: a starting mask that adapt takes, near the hand's.
for v in astronaut-256 astronaut-512 astronaut-crop; do
	"$LM" mask --photo "$P/$v.jpg" >"$tmp/$v.guess" 2>"$tmp/err"
	[ $? -eq 0 ] && [ ! -s "$tmp/err" ] &&
	    [ "$(grep -c '^[0-9]' "$tmp/$v.guess")" -eq 26 ]
	ok $? "$v: livemail mask prints 26 points"
	"$LM" adapt --photo "$P/$v.jpg" --mask "$tmp/$v.guess" \
	    --out "$tmp/$v.gch" 2>"$tmp/err"
	ok $? "$v: livemail adapt accepts them"
	[ -s "$tmp/err" ] && diag "$(cat "$tmp/err")"
	measure "$v" compare "$P/$v.mask" "$tmp/$v.guess"
done

# Bad input: exit 2, one line on stderr naming the file and the problem,
# and no folder written.
bad() {
	want=$1
	shift
	rm -rf "$tmp/out"
	"$LM" adapt "$@" 2>"$tmp/err" >/dev/null
	rc=$?
	lines=$(wc -l <"$tmp/err")
	grep -q -- "$want" "$tmp/err"
	found=$?
	[ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ $found -eq 0 ] &&
	    [ ! -e "$tmp/out" ]
	ok $? "refused, exit $rc, $lines line: $(cat "$tmp/err")"
	[ $found -eq 0 ] || diag "wanted: $want"
}
M="$P/astronaut-256.mask"
J="$P/astronaut-256.jpg"
bad_mask() {
	bad "$1" --photo "$J" --mask "$2" --out "$tmp/out"
}
bad_photo() {
	bad "$1" --photo "$2" --mask "$M" --out "$tmp/out"
}
bad_out() {
	bad "$1" --photo "$J" --mask "$M" --out "$2"
}
# Rewrite the points named in $1 ("8.1=112,64.8 9.1=,64") of mask $2.
remask() {
	awk -v set="$1" 'BEGIN {
		n = split(set, kv, " ")
		for (i = 1; i <= n; i++) {
			split(kv[i], p, "="); split(p[2], c, ",")
			x[p[1]] = c[1]; y[p[1]] = c[2]
		}
	}
	!/^#/ && ($1 in y) {
		$0 = $1 " " (x[$1] != "" ? x[$1] : $2) " " y[$1]
	} { print }' "$2"
}
b="$tmp/bad"
mkdir "$b"
grep -v '^8\.3 ' "$M" >"$b/missing.mask"
{ cat "$M"; grep '^9\.3 ' "$M"; } >"$b/repeated.mask"
{ cat "$M"; echo "8.9 110 70"; } >"$b/unknown.mask"
remask "2.1=110,300" "$M" >"$b/outside.mask"
remask "3.5=,82 3.6=,82 3.7=,82 3.8=,82 3.11=,82 3.12=,82" "$M" \
    >"$b/eyes-below.mask"
# The subject's left points on the image's left, and the other way.
awk '!/^#/ { x[$1] = $2; y[$1] = $3; o[++n] = $1 }
END {
	split("2.13 2.14 5.3 5.4 4.1 4.2 4.3 4.4 4.5 4.6 3.5 3.6 3.7 3.12 " \
	    "3.11 3.8 9.1 9.2 8.3 8.4", s, " ")
	for (i = 1; i <= 20; i += 2) { m[s[i]] = s[i + 1]; m[s[i + 1]] = s[i] }
	for (i = 1; i <= n; i++) {
		k = o[i]; f = (k in m) ? m[k] : k
		print k, x[f], y[f]
	}
}' "$M" >"$b/swapped.mask"
# The upper lip on the nostrils' line: in order, but no triangle.
remask "9.1=,64 9.2=,64 9.3=,64 8.1=112,64.8" "$M" >"$b/collapsed.mask"

bad_mask "missing.mask: missing points: 8.3" "$b/missing.mask"
bad_mask "repeated.mask: repeated points: 9.3" "$b/repeated.mask"
bad_mask "unknown.mask: unknown points: 8.9" "$b/unknown.mask"
bad_mask "outside.mask: points outside the 256x256 photo: 2.1" "$b/outside.mask"
bad_mask "eyes-below.mask: the eyes (3.5 3.6 3.7 3.8 3.11 3.12) must be" \
    "$b/eyes-below.mask"
bad_mask "swapped.mask: left and right swapped.* 3.5/3.6 " "$b/swapped.mask"
bad_mask "collapsed.mask: collapsed triangle 9.2 9.1 8.1" "$b/collapsed.mask"
bad_mask "nope.mask: No such file" "$b/nope.mask"

size=$(wc -c <"$J")
head -c $((size / 2)) "$J" >"$b/truncated.jpg"
: >"$b/empty.jpg"
# Zeros over the middle of the entropy-coded data, headers intact. (A
# JPEG has no checksum: garbage that happens to decode is taken.)
{ head -c 4000 "$J"; head -c 2000 /dev/zero; tail -c +6001 "$J"; } \
    >"$b/corrupt.jpg"
# A Huffman table zeroed; a frame header claiming 4097x4097 pixels.
python3 - "$J" "$b" <<'PY'
import sys
d = bytearray(open(sys.argv[1], "rb").read())
i = d.index(b"\xff\xc4")
open(sys.argv[2] + "/corrupt-dht.jpg", "wb").write(d[:i + 4] +
    bytes(36) + d[i + 40:])
i = d.index(b"\xff\xc0")
d[i + 5:i + 9] = (4097).to_bytes(2, "big") * 2
open(sys.argv[2] + "/huge.jpg", "wb").write(d)
PY
# Ten megabytes and one byte: a JPEG with zeros after its end.
{ cat "$J"; head -c $((10 * 1024 * 1024 + 1 - size)) /dev/zero; } \
    >"$b/big.jpg"
bad_photo "truncated.jpg: truncated" "$b/truncated.jpg"
bad_photo "corrupt.jpg: corrupt JPEG" "$b/corrupt.jpg"
bad_photo "corrupt-dht.jpg: corrupt JPEG" "$b/corrupt-dht.jpg"
bad_photo "empty.jpg: empty file" "$b/empty.jpg"
bad_photo "not-an-image.txt: not an image" "$P/not-an-image.txt"
bad_photo "too-small.png: photo is 16x16 pixels (32..4096" \
    "$P/too-small.png"
bad_photo "huge.jpg: photo is 4097x4097 pixels (32..4096 allowed)" "$b/huge.jpg"
bad_photo "bomb-100000.png: photo is 100000x100000 pixels" "$P/bomb-100000.png"
bad_photo "big.jpg: file is 10485761 bytes (at most 10485760)" "$b/big.jpg"
bad_photo "nope.jpg: No such file" "$b/nope.jpg"
rm -f "$b/big.jpg"

: >"$b/file"
bad_out "file: not a directory" "$b/file"
bad_out "file/ch: Not a directory" "$b/file/ch"
bad_out "nonexistent/ch: cannot create it in .*nonexistent" "$b/nonexistent/ch"
if [ "$(id -u)" != 0 ]; then
	mkdir "$b/ro"
	chmod 555 "$b/ro"
	bad_out "ro/ch: cannot create it in .*ro: Permission denied" "$b/ro/ch"
	bad_out "ro: Permission denied" "$b/ro"
fi
bad "usage: livemail adapt" --photo "$J" --mask "$M"

done_testing
