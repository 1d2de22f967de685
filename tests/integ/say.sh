#!/bin/sh
# livemail say, play and render end to end on a character adapted from a
# real portrait: ffprobe reads every output as the issue's contract
# says, the GIF loops and lasts as long as the speech, the same inputs
# give the same bytes, lip sync is measured from the pixels, and bad
# input exits 2 with one line naming the problem.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
LM="$B/livemail"
tmp=$(mktemp -d /tmp/lm-say.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT
P="$top_srcdir/tests/data/photo"

command -v ffprobe >/dev/null || missing "ffprobe is not installed (ffmpeg)"
command -v gifbuild >/dev/null ||
    missing "gifbuild is not installed (giflib-tools)"

"$LM" adapt --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" \
    --out "$tmp/ch" --model "$top_srcdir/data/head.lmm" 2>"$tmp/err"
ok $? "adapt a character from a real portrait"

text="Peter bought a big map, and mama made apple pie for everybody :)"
"$LM" say --model "$tmp/ch" --text "$text" --out "$tmp/m.gif" \
    --out "$tmp/m.3gp" --out "$tmp/m.mp4" --out "$tmp/m.wav" \
    --out "$tmp/m.fap" --out "$tmp/m.png" --out "$tmp/m.wbmp" 2>"$tmp/err"
ok $? "say writes gif, 3gp, mp4, wav, fap, png and wbmp"
diag "$(cat "$tmp/err")"

probe() {
	ffprobe -v error -select_streams "$2" -show_entries "$3" \
	    -of default=noprint_wrappers=1:nokey=1 "$1" | head -1
}
wav_d=$(probe "$tmp/m.wav" a stream=duration)
[ -n "$wav_d" ]
ok $? "ffprobe reads the WAV ($wav_d s)"

[ "$(probe "$tmp/m.3gp" v stream=codec_name)" = h263 ] &&
    [ "$(probe "$tmp/m.3gp" v stream=width)" = 176 ] &&
    [ "$(probe "$tmp/m.3gp" v stream=height)" = 144 ]
ok $? "3GP video is h263 176x144"
[ "$(probe "$tmp/m.3gp" a stream=codec_name)" = amr_nb ] &&
    [ "$(probe "$tmp/m.3gp" a stream=sample_rate)" = 8000 ] &&
    [ "$(probe "$tmp/m.3gp" a stream=channels)" = 1 ]
ok $? "3GP audio is amr_nb 8000 Hz mono"
ffprobe -v error -show_entries format=format_name -of default=nw=1:nk=1 \
    "$tmp/m.3gp" | grep -q 3gp
ok $? "3GP container"
[ "$(probe "$tmp/m.mp4" v stream=codec_name)" = h264 ] &&
    [ "$(probe "$tmp/m.mp4" a stream=codec_name)" = aac ] &&
    [ "$(probe "$tmp/m.mp4" v stream=pix_fmt)" = yuv420p ]
ok $? "MP4 is h264 yuv420p plus aac"
python3 - "$tmp/m.mp4" <<'PY'
import sys
d = open(sys.argv[1], "rb").read()
sys.exit(0 if 0 <= d.find(b"moov") < d.find(b"mdat") else 1)
PY
ok $? "MP4 has its moov atom first"

within() {
	python3 -c "import sys; sys.exit(0 if abs(float('$1') - float('$2')) <= $3 else 1)"
}
for f in 3gp mp4; do
	for s in v a; do
		d=$(probe "$tmp/m.$f" "$s" stream=duration)
		within "$d" "$wav_d" 0.1
		ok $? "$f $s duration $d s within 100 ms of the WAV's"
	done
done

gifbuild -d "$tmp/m.gif" >"$tmp/gif.txt" 2>&1
grep -q "netscape loop 0" "$tmp/gif.txt"
ok $? "GIF has the NETSCAPE2.0 loop extension"
delays=$(ffprobe -v error -show_entries frame=pkt_duration_time -of csv=p=0 \
    "$tmp/m.gif" | awk '{s += $1} END {print s}')
within "$delays" "$wav_d" 0.15
ok $? "GIF frame delays add up to $delays s, within 150 ms of the WAV"
[ "$(probe "$tmp/m.gif" v stream=width)" = 176 ] &&
    [ "$(probe "$tmp/m.gif" v stream=height)" = 144 ]
ok $? "GIF is 176x144 by default"
grep -q '^2.1 ' "$tmp/m.fap"
ok $? ".fap header 2.1"
[ "$(head -c 2 "$tmp/m.png" | od -An -c | tr -d ' ')" = "211P" ]
ok $? "PNG still"

# Luma range (max - min) of columns x0..x1-1 of a 176x144 video's first
# frame: bars are flat, a picture is not.
luma_range() {
	ffmpeg -v error -i "$1" -frames:v 1 -f rawvideo -pix_fmt gray - |
	    python3 -c "
import sys
d = sys.stdin.buffer.read()
v = [d[y * 176 + x] for y in range(144) for x in range($2, $3)]
print(max(v) - min(v))"
}
r=$(luma_range "$tmp/m.3gp" 0 12)
[ "$r" -gt 40 ]
ok $? "176x144 photo mode frames the head: no bars at the sides (range $r)"
"$LM" say --model "$tmp/ch" --text "Hello" --size photo \
    --out "$tmp/sp.3gp" 2>"$tmp/err"
l=$(luma_range "$tmp/sp.3gp" 0 12)
m=$(luma_range "$tmp/sp.3gp" 80 96)
[ "$l" -le 8 ] && [ "$m" -gt 40 ]
ok $? "3GP of square --size photo frames: letterboxed, not stretched (bars $l, picture $m)"

"$LM" say --model "$tmp/ch" --text "$text" --out "$tmp/n.gif" \
    --out "$tmp/n.3gp" --out "$tmp/n.mp4" --out "$tmp/n.wav" 2>/dev/null
cmp -s "$tmp/m.gif" "$tmp/n.gif" && cmp -s "$tmp/m.3gp" "$tmp/n.3gp" &&
    cmp -s "$tmp/m.mp4" "$tmp/n.mp4" && cmp -s "$tmp/m.wav" "$tmp/n.wav"
ok $? "the same inputs give byte-identical outputs"

# Ten seconds of speech stays inside the MMS size budgets.
long="This is a longer message to check that ten seconds of talking face stay small enough for a multimedia message on an old phone, with sound."
"$LM" say --model "$tmp/ch" --text "$long" --out "$tmp/l.gif" \
    --out "$tmp/l.3gp" --out "$tmp/l.wav" 2>/dev/null
ld=$(probe "$tmp/l.wav" a stream=duration)
g=$(stat -c %s "$tmp/l.gif")
v=$(stat -c %s "$tmp/l.3gp")
python3 -c "import sys; d=$ld; sys.exit(0 if $g <= 300000 * max(d, 1) / 10 else 1)"
ok $? "GIF $g bytes for $ld s: at most 300 KB per 10 s"
python3 -c "import sys; d=$ld; sys.exit(0 if $v <= 100000 * max(d, 1) / 10 else 1)"
ok $? "3GP $v bytes for $ld s: at most 100 KB per 10 s"

# Play a .fap written by our writer, and one from the hand-written file.
"$LM" play --model "$tmp/ch" --fap "$tmp/m.fap" --out "$tmp/p.gif" \
    --out "$tmp/p.mp4" 2>"$tmp/err"
ok $? "play our own .fap"
fr=$(ffprobe -v error -count_frames -select_streams v -show_entries \
    stream=nb_read_frames -of csv=p=0 "$tmp/p.mp4")
nf=$(head -1 "$tmp/m.fap" | awk '{print $4}')
fps=$(head -1 "$tmp/m.fap" | awk '{print $3}')
[ "$fr" = "$nf" ]
ok $? "play keeps the stream's frame count ($fr of $nf at $fps fps)"
"$LM" play --model "$tmp/ch" --fap "$top_srcdir/tests/data/fap/hand.fap" \
    --out "$tmp/h.gif" 2>"$tmp/err"
ok $? "play a hand-written .fap"

"$LM" render --model "$tmp/ch" --out "$tmp/r.png" 2>"$tmp/err"
ok $? "render a neutral still"
[ "$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$tmp/r.png")" = "256,256" ]
ok $? "render defaults to the photo's own size"
"$LM" render --model "$tmp/ch" --out "$tmp/r3.png" --mode 3d --size 128x128 \
    --fap "$tmp/m.fap" --frame 5 2>"$tmp/err"
ok $? "render frame 5 of a .fap in 3d mode"

bad() {
	want=$1
	shift
	"$LM" "$@" 2>"$tmp/err" >/dev/null
	rc=$?
	lines=$(wc -l <"$tmp/err")
	grep -q "$want" "$tmp/err"
	ok $(( rc != 2 || lines != 1 || $? )) "refused with 2, one line: $want"
	[ "$rc" = 2 ] || diag "rc $rc: $(cat "$tmp/err")"
}
bad "text" say --model "$tmp/ch" --text "" --out "$tmp/x.gif"
bad "text" say --model "$tmp/ch" --text "$(head -c 1001 /dev/zero | tr '\0' a)" --out "$tmp/x.gif"
bad "text" say --model "$tmp/ch" --text "$(printf 'bad \377 utf8')" --out "$tmp/x.gif"
bad "voice" say --model "$tmp/ch" --text "hello" --voice "no-such-voice" --out "$tmp/x.gif"
bad "en+nobody" say --model "$tmp/ch" --text "hello" --voice "en+nobody" --out "$tmp/x.gif"
bad "en+" say --model "$tmp/ch" --text "hello" --voice "en+" --out "$tmp/x.gif"
# espeak-ng's own names, in any of the forms it lists, speak that voice.
"$LM" say --model "$tmp/ch" --text "hello there" --voice en-us --out "$tmp/v1.wav" &&
"$LM" say --model "$tmp/ch" --text "hello there" --voice "English (America)" \
    --out "$tmp/v2.wav" &&
"$LM" say --model "$tmp/ch" --text "hello there" --voice gmw/en-US --out "$tmp/v3.wav" &&
"$LM" say --model "$tmp/ch" --text "hello there" --voice de+adam --out "$tmp/v4.wav" &&
cmp -s "$tmp/v1.wav" "$tmp/v2.wav" && cmp -s "$tmp/v1.wav" "$tmp/v3.wav" &&
! cmp -s "$tmp/v1.wav" "$tmp/v4.wav"
ok $? "a voice by file, language or name is the same voice; a variant another"
bad "nonexistent" say --model "$tmp/ch" --text "hello" --out "/nonexistent/x.gif"
bad "unknown kind" say --model "$tmp/ch" --text "hello" --out "$tmp/x.doc"
bad "model" say --model "$tmp/nope" --text "hello" --out "$tmp/x.gif"
printf '2.1 x 25 2\n' >"$tmp/short.fap"
printf '0 0 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 10 10\n' >>"$tmp/short.fap"
bad "short.fap" play --model "$tmp/ch" --fap "$tmp/short.fap" --out "$tmp/x.gif"
printf '2.1 x 25 1\n0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 99999999\n' >"$tmp/range.fap"
bad "range" play --model "$tmp/ch" --fap "$tmp/range.fap" --out "$tmp/x.gif"

# -v: progress by quarters on a pipe; a large GIF warned before and after.
"$LM" -v say --model "$tmp/ch" --text "Peter bought a big map, and mama made apple pie." \
    --size 900x900 --out "$tmp/big.gif" 2>"$tmp/err" </dev/null
rc=$?
grep -q "^livemail: frame [0-9]*/[0-9]* (100%)$" "$tmp/err" &&
grep -q "warning: $tmp/big.gif will be about" "$tmp/err" &&
grep -q "warning: $tmp/big.gif is [0-9.]* MB" "$tmp/err" &&
[ "$(stat -c %s "$tmp/big.gif")" -gt 1048576 ]
ok $(( rc || $? )) "say -v reports frames and warns of a GIF over 1 MB"
diag "$(cat "$tmp/err")"
"$LM" say --model "$tmp/ch" --text "hello" --out "$tmp/q.gif" 2>"$tmp/err"
ok $(( $? || $(wc -c <"$tmp/err") )) "a short say on a pipe says nothing"

"$B/tests/integ/lipsync" "$tmp/ch" "Peter bought a big map. Mama made apple pie, and we all ate it happily by the open window." >"$tmp/lip.tap"
rc=$?
grep '^#' "$tmp/lip.tap"
grep -q "^ok 2 " "$tmp/lip.tap" && grep -q "^ok 3 " "$tmp/lip.tap"
ok $(( rc || $? )) "lip sync from the pixels: $(sed -n 's/^ok 2 - //p' "$tmp/lip.tap")"

done_testing
