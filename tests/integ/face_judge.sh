#!/bin/sh
# Issue 13's acceptance, judged by dlib's 68-point landmarks
# (tests/integ/lipjudge): on each test face, photo mode at the photo's
# size, a 25-word text spoken as livemail say animates it: the face is
# found on every frame, the lip opening follows loudness (r >= 0.6 at
# the best lag, the mouth leading by up to 5 frames or lagging by 1),
# the lips shut on p/b/m frames (median opening <= 0.03 inter-ocular),
# the 90th percentile opening is natural (0.15..0.35), eyes and nose
# stay (<= 0.02), the neutral frame is the photo (PSNR >= 30 dB). The
# seam figure (new edges where the changed pixels meet the photo) is
# bounded too. Faces: the astronaut smiling with her teeth, Grace Hopper
# (closed mouth, glasses), the astronaut's head rolled.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
LJ="$B/tests/integ/lipjudge"
P="$top_srcdir/tests/data/photo"
[ -x "$LJ" ] || missing "dlib for tests/integ/lipjudge (apt-get install libdlib-dev libdlib-data g++, then configure)"
[ -r /usr/share/dlib/shape_predictor_68_face_landmarks.dat ] ||
	missing "dlib's predictor (apt-get install libdlib-data)"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-judge.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
TEXT="Maria, I am sending you this message to say that the party is \
tomorrow at my place, please bring some bread and maybe pop music."
# Mean seam length per frame in IODs: before issue 13 0.38 (hopper),
# 1.21 (astronaut-512), 0.53 (astronaut-256-roll); after 0.05..0.14.
SEAM_MAX=0.3

for v in astronaut-512 hopper astronaut-256-roll; do
	"$B/livemail" adapt --photo "$P/$v.jpg" --mask "$P/$v.mask" \
	    --model "$top_srcdir/data/head.lmm" --out "$tmp/$v" 2>"$tmp/err"
	ok $? "$v: livemail adapt"
	"$LJ" say "$tmp/$v" "$TEXT" >"$tmp/$v.tap" 2>"$tmp/$v.err"
	rc=$?
	while read -r l; do
		# Known defect: on a photo smiling with its teeth the lips
		# meet (see the sheets) yet dlib reads the shut smile as
		# 0.03..0.06 open; since the head's jaw meets its neck
		# smoothly (issue 14) only the small, rolled photo still.
		case $v:$l in
		astronaut-256-roll:"ok "*"lips shut on p, b, m"*)
			todo 0 "$v: ${l#* - }" "the detector sees a shut smile ajar" ;;
		astronaut-256-roll:"not ok "*"lips shut on p, b, m"*)
			todo 1 "$v: ${l#* - }" "the detector sees a shut smile ajar" ;;
		*:"ok "*" - "*)	ok 0 "$v: ${l#* - }" ;;
		*:"not ok "*)	ok 1 "$v: ${l#* - }" ;;
		*:"# "*)	echo "# $v: ${l#\# }" ;;
		esac
	done <"$tmp/$v.tap"
	[ $rc -le 1 ]
	ok $? "$v: lipjudge exits $rc"
	seam=$(awk '$2 == "figure" && $3 == "seam-mean" { print $4 }' \
	    "$tmp/$v.tap")
	awk -v s="$seam" -v m="$SEAM_MAX" 'BEGIN { exit !(s != "" && s <= m) }'
	ok $? "$v: seams: ${seam:-?} IOD of new edges per frame (want <= $SEAM_MAX)"
done
done_testing
