#!/bin/sh
# wml/player.js deforms the face as the C player does: for the frames of
# a spoken message (visemes, expressions, head motion), hand.fap and the
# head turned and pitched with the jaw open, Model.deform() on face.glb
# against face_model_deform() on character.lmm (deform_dump), within
# 0.1 pixel: face.glb's positions and targets are quantised to 1/64
# pixel (or finer), and a FAP's pieces add their roundings.
# Missing node: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

command -v node >/dev/null 2>&1 || missing "node is not installed"
: "${LM_DATADIR:=$top_srcdir/data}"
export LM_DATADIR WML="$top_srcdir/wml"
scratch player-deform
LM="$top_builddir/livemail"
PH="$top_srcdir/tests/data/photo"

m68() {	# the 68-FAP mask with FAPs $@ set
	awk -v s=" $* " 'BEGIN { for (i = 1; i <= 68; i++)
	    printf "%s%s", (index(s, " " i " ") ? 1 : 0), (i < 68 ? " " : "\n") }'
}
{
	echo "2.1 turned 25 6"
	for f in "0 -61087 2048" "1 61087 1024" "2 0 -1500" "3 26180 600" \
	    "4 -26180 -400" "5 157080 2048"; do
		set -- $f
		m68 3 48 49
		echo "$1 $3 $2 $2"
	done
} >"$tmp/turned.fap"

for ph in astronaut-256 astronaut-512; do
	"$LM" adapt --photo "$PH/$ph.jpg" --mask "$PH/$ph.mask" \
	    --out "$tmp/$ph" 2>"$tmp/err"
	ok $? "$ph: livemail adapt"
	"$LM" say --model "$tmp/$ph" --text "Peter bought a big map, oh joy" \
	    --out "$tmp/$ph/say.fap" >/dev/null 2>&1
	ok $? "$ph: livemail say --out say.fap"
	for f in "$tmp/$ph/say.fap" "$top_srcdir/tests/data/fap/hand.fap" \
	    "$tmp/turned.fap"; do
		b=$(basename "$f")
		"$top_builddir/tests/integ/deform_dump" \
		    "$tmp/$ph/character.lmm" "$f" >"$tmp/dump" 2>"$tmp/err"
		ok $? "$ph $b: the C player deforms every frame"
		node "$top_srcdir/tests/integ/player_deform.mjs" \
		    "$tmp/$ph/face.glb" "$f" "$tmp/dump" >"$tmp/out" 2>&1
		ok $? "$ph $b: player.js the same: $(cat "$tmp/out")"
	done
done

# The check has teeth: another model's frames differ.
node "$top_srcdir/tests/integ/player_deform.mjs" \
    "$tmp/astronaut-256/face.glb" "$tmp/turned.fap" "$tmp/dump" \
    >"$tmp/out" 2>&1
[ $? -eq 1 ]
ok $? "another face's positions fail: $(cat "$tmp/out")"
done_testing
