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

# The check has teeth: a GLB cut short is an error.
size=$(wc -c <"$tmp/face.glb")
head -c $((size - 8)) "$tmp/face.glb" >"$tmp/cut.glb"
node "$top_srcdir/tests/integ/gltf-validate.mjs" "$tmp/cut.glb" \
    >"$tmp/report" 2>&1
[ $? -eq 1 ] && ! head -1 "$tmp/report" | grep -q '^errors 0 '
ok $? "a truncated GLB fails ($(head -1 "$tmp/report"))"

done_testing
