#!/bin/sh
# The 3D message's files end to end (livemail-fba(5), livemail(1)):
# livemail say writes .fba, .ogg and .m4a; play and render read .fba by
# its content; livemail fap converts both ways, losslessly on request;
# wml/fba.js decodes three streams to exactly the C decoder's frames
# (node), and both refuse a truncated or corrupted stream, never hang;
# the Opus speech is <= 13 kbit/s, the M4A is the MP4's own AAC packets,
# and both sound like the WAV (sox stats).
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
LM="$B/livemail"
P="$top_srcdir/tests/data/photo"
JS="$top_srcdir/tests/integ/fba_js.js"
command -v node >/dev/null || missing "node is not installed (nodejs)"
command -v ffprobe >/dev/null || missing "ffprobe is not installed (ffmpeg)"
command -v sox >/dev/null || missing "sox is not installed"
scratch fba
export top_srcdir

"$LM" adapt --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" \
    --out "$tmp/ch" --model "$top_srcdir/data/head.lmm" 2>"$tmp/err"
ok $? "adapt a character"

text="Please bring twelve purple balloons. Tomorrow evening little Robert \
turns eight; cousins, uncles and friends gather around grandma's garden \
table for chocolate cake, music, games."
"$LM" say --model "$tmp/ch" --text "$text" --fps 25 --out "$tmp/m.fba" \
    --out "$tmp/m.fap" --out "$tmp/m.ogg" --out "$tmp/m.mp4" \
    --out "$tmp/m.m4a" --out "$tmp/m.wav" 2>"$tmp/err"
ok $? "say writes fba, fap, ogg, mp4, m4a and wav"
diag "$(cat "$tmp/err")"
bytes=$(wc -c <"$tmp/m.fba")
secs=$(ffprobe -v error -show_entries format=duration -of csv=p=0 \
    "$tmp/m.wav")
diag "m.fba: $bytes bytes for $secs s: $(python3 -c 'import sys
print("%.3f" % (int(sys.argv[1]) * 8 / float(sys.argv[2]) / 1000))' \
    "$bytes" "$secs") kbit/s"
[ "$bytes" -gt 100 ] && [ "$bytes" -lt "$(wc -c <"$tmp/m.fap")" ]
ok $? "the .fba is a fraction of the .fap ($bytes bytes)"
# The product's stream, as say and renderd write it, against the
# paper's 0.3 kbit/s (issue 14): at 25 fps and at renderd's 12.
python3 -c 'import sys; sys.exit(int(sys.argv[1]) * 8 / float(sys.argv[2]) >
    300)' "$bytes" "$secs"
ok $? "say --fps 25 --out m.fba: $bytes bytes for $secs s <= 0.3 kbit/s"
"$LM" say --model "$tmp/ch" --text "$text" --out "$tmp/m12.fba" 2>"$tmp/err"
b12=$(wc -c <"$tmp/m12.fba")
python3 -c 'import sys; sys.exit(int(sys.argv[1]) * 8 / float(sys.argv[2]) >
    300)' "$b12" "$secs"
ok $? "say --out m.fba at the default 12 fps: $b12 bytes <= 0.3 kbit/s"

# Three streams: speech (lossy), emoticons at 12 fps (FAP 2), Xface's hand
# gesture losslessly.
"$LM" say --model "$tmp/ch" --text "Well done :) but I miss you :( wow :o" \
    --fps 12 --out "$tmp/e.fba" 2>"$tmp/err"
ok $? "say with emoticons at 12 fps writes .fba"
"$LM" fap --in "$top_srcdir/tests/data/fap/hand.fap" --out "$tmp/h.fba" \
    --lossless 2>"$tmp/err"
ok $? "livemail fap --lossless: .fap to .fba"
"$LM" fap --in "$top_srcdir/tests/data/fap/hand.fap" --out "$tmp/h0.fap" &&
    "$LM" fap --in "$tmp/h.fba" --out "$tmp/h.fap" &&
    cmp -s "$tmp/h0.fap" "$tmp/h.fap"
ok $? "lossless .fba decodes to the same .fap"
for s in m e h; do
	"$LM" fap --in "$tmp/$s.fba" --out "$tmp/$s.c.fap" 2>"$tmp/err" &&
	    why=$(timeout 30 node "$JS" same "$tmp/$s.fba" "$tmp/$s.c.fap")
	ok $? "fba.js decodes $s.fba to the C decoder's frames ($why)"
done

# play and render take .fba by content, whatever its name.
"$LM" play --model "$tmp/ch" --fap "$tmp/m.fba" --out "$tmp/p.gif" \
    2>"$tmp/err"
ok $? "play --fap x.fba"
cp "$tmp/m.fba" "$tmp/renamed.fap"
"$LM" play --model "$tmp/ch" --fap "$tmp/renamed.fap" --out "$tmp/p2.gif" \
    2>"$tmp/err" && cmp -s "$tmp/p.gif" "$tmp/p2.gif"
ok $? "play reads a .fba named .fap by its content"
"$LM" render --model "$tmp/ch" --fap "$tmp/m.fba" --frame 40 --mode 3d \
    --out "$tmp/r.png" 2>"$tmp/err"
ok $? "render --mode 3d --fap x.fba --frame 40"

# Truncated and corrupted: refused by both, with a reason, in time.
len=$(wc -c <"$tmp/m.fba")
head -c $((len - 1)) "$tmp/m.fba" >"$tmp/t.fba"
python3 -c 'import sys; b=bytearray(open(sys.argv[1],"rb").read());
b[len(b)//2]^=0x10; open(sys.argv[2],"wb").write(b)' "$tmp/m.fba" \
    "$tmp/c.fba"
for s in t c; do
	timeout 30 "$LM" fap --in "$tmp/$s.fba" --out "$tmp/$s.fap" \
	    2>"$tmp/err"
	rc=$?
	[ $rc -eq 2 ] && grep -q "$s.fba: " "$tmp/err"
	ok $? "C refuses $s.fba: exit $rc, $(cat "$tmp/err")"
	why=$(timeout 30 node "$JS" refuse "$tmp/$s.fba")
	ok $? "fba.js refuses $s.fba: $why"
done

# Payloads changed under a good check sum: the two decoders agree on
# each, refusing it or giving the same frames.
python3 - "$tmp/m.fba" "$tmp/v" <<'PY'
import os, random, struct, sys, zlib
b = open(sys.argv[1], "rb").read()
os.mkdir(sys.argv[2])
r = random.Random(7)
for k in range(60):
    v = bytearray(b[:-4])
    for _ in range(1 + k % 3):
        v[r.randrange(26, len(v))] ^= r.randrange(1, 256)
    v += struct.pack(">I", zlib.crc32(bytes(v)))
    open("%s/%02d.fba" % (sys.argv[2], k), "wb").write(v)
PY
agree=0 differ=0 took=0
for f in "$tmp"/v/*.fba; do
	if timeout 30 "$LM" fap --in "$f" --out "$f.fap" 2>/dev/null; then
		took=$((took + 1))
		timeout 30 node "$JS" same "$f" "$f.fap" >/dev/null
	else
		timeout 30 node "$JS" refuse "$f" >/dev/null
	fi && agree=$((agree + 1)) || differ=$((differ + 1))
done
[ "$differ" -eq 0 ]
ok $? "60 corrupt payloads under a good check sum: C and fba.js agree on \
$agree ($took decoded, the rest refused by both), differ on $differ"

# The speech for the web.
probe() {
	ffprobe -v error -select_streams a -show_entries "$2" -of csv=p=0 "$1" |
	    head -1
}
[ "$(probe "$tmp/m.ogg" stream=codec_name)" = opus ] &&
    [ "$(ffprobe -v error -show_entries format=format_name -of csv=p=0 \
    "$tmp/m.ogg")" = ogg ]
ok $? "m.ogg is Opus in Ogg"
kbps=$(python3 -c 'import sys; print("%.2f" % (int(sys.argv[1]) * 8 /
    float(sys.argv[2]) / 1000))' "$(wc -c <"$tmp/m.ogg")" \
    "$(ffprobe -v error -show_entries format=duration -of csv=p=0 \
    "$tmp/m.ogg")")
python3 -c "import sys; sys.exit(0 if $kbps <= 13 else 1)"
ok $? "Opus in Ogg at $kbps kbit/s, file and all (<= 13)"
[ "$(probe "$tmp/m.m4a" stream=codec_name)" = aac ] &&
    ffprobe -v error -show_entries format=format_name -of csv=p=0 \
    "$tmp/m.m4a" | grep -q mp4
ok $? "m.m4a is AAC in MP4"
ffprobe -v error -select_streams a -show_entries packet=size,pts \
    -of csv=p=0 "$tmp/m.mp4" >"$tmp/p.mp4.txt"
ffprobe -v error -select_streams a -show_entries packet=size,pts \
    -of csv=p=0 "$tmp/m.m4a" >"$tmp/p.m4a.txt"
[ -s "$tmp/p.mp4.txt" ] && cmp -s "$tmp/p.mp4.txt" "$tmp/p.m4a.txt"
ok $? "the M4A holds the MP4's AAC packets, not coded again \
($(wc -l <"$tmp/p.m4a.txt") packets)"
# By ear, as sox hears it: the level of each as the WAV's.
level() {
	ffmpeg -v error -i "$1" -ar 22050 -ac 1 -f wav - |
	    sox -t wav - -n stats 2>&1 | sed -n 's/^RMS lev dB *//p'
}
w=$(sox "$tmp/m.wav" -n stats 2>&1 | sed -n 's/^RMS lev dB *//p')
for f in ogg m4a; do
	l=$(level "$tmp/m.$f")
	python3 -c "import sys; sys.exit(0 if abs($l - ($w)) <= 1.5 else 1)"
	ok $? "m.$f sounds as loud as the WAV: RMS $l dB against $w dB"
done
done_testing
