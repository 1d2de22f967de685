#!/bin/sh
# face.glb through the Khronos glTF validator (npm gltf-validator, pinned
# in tests/package.json and tests/package-lock.json): no errors allowed;
# warnings, infos and hints are reported as diagnostics. The package is
# installed with `npm ci` in tests/ when missing (in the build tree when
# the source tree is read-only). Missing node/npm: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/node_lib.sh"
node_modules_for gltf-validator

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-gltf.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# validate FILE NAME: run the validator, report, then test for 0 errors.
validate() {
	node "$top_srcdir/tests/integ/gltf-validate.mjs" "$1" >"$tmp/report" \
	    2>"$tmp/report.err"
	rc=$?
	head -1 "$tmp/report" | grep -q '^errors 0 '
	ok $? "$2: no errors ($(head -1 "$tmp/report"))"
	[ $rc -eq 2 ] && diag "$(cat "$tmp/report.err")"
	sed -n '2,$p' "$tmp/report" | grep -v '^info-summary' |
	    while read -r l; do
		diag "$l"
	    done
	if ! head -1 "$tmp/report" | grep -q ' warnings 0 '; then
		diag "WARNING: $2 has validator warnings"
	fi
}

"$top_builddir/tests/unit/mkmesh" "$tmp" >"$tmp/counts"
ok $? "mkmesh writes face.glb"
nt=$(awk '$1 == "triangles" { print $2 }' "$tmp/counts")

validate "$tmp/face.glb" "face.glb"
grep -q "^info-summary .* triangles=$nt " "$tmp/report"
ok $? "the validator counts $nt triangles"
grep -q "^info-summary .*drawCalls=3 .*materials=3" "$tmp/report"
ok $? "three primitives, three materials"

mkdir "$tmp/norm"
"$top_builddir/tests/unit/mkmesh" "$tmp/norm" 0.2 >/dev/null
validate "$tmp/norm/face.glb" "face.glb scaled to 0.2 m"

# The characters' face.glb (gltf_model.c): clean, within the sizes of
# issue 14 (64 KiB for a 256x256 photo, 96 KiB for 512x512; the 320x240
# crop shows the face larger), with a target per viseme and expression
# and the FAP tables' pieces, the texture a JPEG the same as face.jpg.
: "${LM_DATADIR:=$top_srcdir/data}"
export LM_DATADIR
P="$top_srcdir/tests/data/photo"
for v in astronaut-256:65536 astronaut-512:98304 astronaut-256-roll:65536 \
    astronaut-crop:98304; do
	ph=${v%%:*} max=${v#*:}
	"$top_builddir/livemail" adapt --photo "$P/$ph.jpg" \
	    --mask "$P/$ph.mask" --out "$tmp/$ph" 2>"$tmp/err"
	ok $? "$ph: livemail adapt writes face.glb"
	validate "$tmp/$ph/face.glb" "$ph face.glb"
	head -1 "$tmp/report" | grep -q ' warnings 0 '
	ok $? "$ph face.glb: no warnings either"
	size=$(wc -c <"$tmp/$ph/face.glb")
	[ "$size" -le "$max" ]
	ok $? "$ph face.glb: $size bytes, at most $max"
	node -e '
const fs = require("fs"), b = fs.readFileSync(process.argv[1]);
const jl = b.readUInt32LE(12), j = JSON.parse(b.toString("utf8", 20, 20 + jl));
const names = j.meshes[0].extras.targetNames, bin = b.subarray(28 + jl);
const vis = names.filter((s) => /^viseme([1-9]|1[0-4])_/.test(s)).length;
const ex = names.filter((s) => /^expression[1-6]_/.test(s)).length;
const fap = names.filter((s) => /^fap[0-9]+_-?[0-9.]+_-?[0-9.]+$/.test(s)).length;
const iv = j.bufferViews[j.images[0].bufferView];
const img = bin.subarray(iv.byteOffset, iv.byteOffset + iv.byteLength);
const same = img.equals(fs.readFileSync(process.argv[2]));
const rot = j.meshes[0].extras.livemail.rotations.map((r) => r.fap).join(",");
console.log(`${vis} ${ex} ${fap} ${same} ${j.skins.length} ${rot}`);
' "$tmp/$ph/face.glb" "$tmp/$ph/face.jpg" >"$tmp/t" 2>&1
	read -r nv ne nf same nskin rot <"$tmp/t"
	[ "$nv" = 14 ] && [ "$ne" = 6 ] && [ "$nf" -ge 40 ] &&
	    [ "$same" = true ] && [ "$nskin" = 1 ] &&
	    [ "$rot" = "23,24,25,26,48,49,50" ]
	ok $? "$ph face.glb: $nv visemes, $ne expressions, $nf FAP pieces, skin for FAPs $rot, image = face.jpg ($same)"
done

# The check has teeth: a GLB cut short is an error.
size=$(wc -c <"$tmp/face.glb")
head -c $((size - 8)) "$tmp/face.glb" >"$tmp/cut.glb"
node "$top_srcdir/tests/integ/gltf-validate.mjs" "$tmp/cut.glb" \
    >"$tmp/report" 2>&1
[ $? -eq 1 ] && ! head -1 "$tmp/report" | grep -q '^errors 0 '
ok $? "a truncated GLB fails ($(head -1 "$tmp/report"))"

done_testing
