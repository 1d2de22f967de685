#!/bin/sh
# face.wrl through a real VRML97 reader: view3dscene's tovrmlx3d converts
# the test mesh with nothing on stderr (it exits 0 even on parse errors),
# and the converted file keeps the vertex, uv and face counts. The .glb
# goes through the same reader (its glTF importer) as a second opinion.
# tovrmlx3d needs no display. Missing tool: skip, but fail under CI.
. "$top_srcdir/tests/integ/lib.sh"

if ! command -v tovrmlx3d >/dev/null 2>&1; then
	missing "tovrmlx3d is not installed (apt-get install view3dscene)"
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-vrml.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

. "$top_srcdir/tests/integ/vrml_lib.sh"

# Triangles in IndexedTriangleSet "index [ ... ]" lists (the glb import).
count_tri_index() {
	awk '
	/(^|[ \t])index[ \t]*\[/ { inx = 1; sub(/.*\[/, "") }
	inx {
		line = $0
		if ((e = index(line, "]")) > 0) {
			line = substr(line, 1, e - 1); inx = 0
		}
		gsub(/,/, " ", line); n += split(line, a, " ")
	}
	END { print (n % 3 == 0) ? n / 3 : -1 }' "$1"
}

"$top_builddir/tests/unit/mkmesh" "$tmp" >"$tmp/counts" 2>"$tmp/mkmesh.err"
ok $? "mkmesh writes face.wrl, face.glb and texture.png"
nv=$(awk '$1 == "vertices" { print $2 }' "$tmp/counts")
nt=$(awk '$1 == "triangles" { print $2 }' "$tmp/counts")
ntex=$(awk '$1 == "textured" { print $2 }' "$tmp/counts")
diag "test mesh: $nv vertices, $nt triangles, $ntex textured"

(cd "$tmp" && tovrmlx3d face.wrl >conv.x3dv 2>conv.err)
ok $? "tovrmlx3d face.wrl exits 0"
[ ! -s "$tmp/conv.err" ]
ok $? "tovrmlx3d prints nothing on stderr"
[ -s "$tmp/conv.err" ] && diag "$(head -20 "$tmp/conv.err")"

got=$(count_points '[ \t]Coordinate[ \t]*\{' 3 "$tmp/conv.x3dv")
[ "$got" = "$nv" ]
ok $? "converted Coordinate has $nv points (got $got)"
got=$(count_points 'TextureCoordinate[ \t]*\{' 2 "$tmp/conv.x3dv")
[ "$got" = "$nv" ]
ok $? "converted TextureCoordinate has $nv points (got $got)"
got=$(count_faces coordIndex "$tmp/conv.x3dv")
[ "$got" = "$nt" ]
ok $? "converted coordIndex lists $nt triangles (got $got)"
got=$(count_faces texCoordIndex "$tmp/conv.x3dv")
[ "$got" = "$ntex" ]
ok $? "converted texCoordIndex lists $ntex triangles (got $got)"
grep -q 'url "texture.png"' "$tmp/conv.x3dv"
ok $? "ImageTexture still names texture.png"

# Normalised to a 0.2 m head: the Transform must parse too.
mkdir "$tmp/norm"
"$top_builddir/tests/unit/mkmesh" "$tmp/norm" 0.2 >/dev/null &&
    (cd "$tmp/norm" && tovrmlx3d face.wrl >conv.x3dv 2>conv.err) &&
    [ ! -s "$tmp/norm/conv.err" ] &&
    grep -q 'scale 0.000833' "$tmp/norm/conv.x3dv"
ok $? "the centring and scaling Transform reads back, stderr empty"

# The check has teeth: a comma decimal (commas are white space in VRML97,
# so "420,5" is two numbers and the triples slip) and a stray token both
# show on stderr.
for bad in '256 420,5 0,' '256 420 zero,'; do
	sed "0,/^\\(\t*\\)256 420 0,\$/s//\\1$bad/" "$tmp/face.wrl" \
	    >"$tmp/bad.wrl"
	(cd "$tmp" && tovrmlx3d bad.wrl >/dev/null 2>bad.err)
	! cmp -s "$tmp/face.wrl" "$tmp/bad.wrl" && [ -s "$tmp/bad.err" ]
	ok $? "a point written as \"$bad\" shows on stderr"
done

(cd "$tmp" && tovrmlx3d face.glb >glb.x3dv 2>glb.err)
[ $? -eq 0 ] && [ ! -s "$tmp/glb.err" ]
ok $? "tovrmlx3d reads face.glb with nothing on stderr"
[ -s "$tmp/glb.err" ] && diag "$(head -20 "$tmp/glb.err")"
got=$(count_tri_index "$tmp/glb.x3dv")
[ "$got" = "$nt" ]
ok $? "face.glb imports with $nt triangles (got $got)"

done_testing
