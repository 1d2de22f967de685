#!/bin/sh
# Issue 4's acceptance checks on the encoders, asked of ffprobe (FFmpeg):
# the 3GP is h263 176x144 + amr_nb 8000 Hz mono, the MP4 h264 + aac with
# moov first, both as long as the WAV within 100 ms; the GIF loops and
# its delays add up to the WAV within 150 ms; size budgets at 10 s; the
# same input gives the same bytes. Files from tests/integ/encode_sample.
. "$top_srcdir/tests/integ/lib.sh"
command -v ffprobe >/dev/null 2>&1 ||
    missing "ffprobe is not installed (Debian: ffmpeg)"
T=$(mktemp -d "${TMPDIR:-/tmp}/t_encoders.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
SAMPLE="$top_builddir/tests/integ/encode_sample"

# probe FILE STREAM KEY: a field of the first video (v) or audio (a)
# stream, or of the format (f); one ffprobe run per file, kept in FILE.p.
probe() {
	[ -f "$1.p" ] || ffprobe -v error -show_entries \
	    stream=codec_type,codec_name,width,height,pix_fmt,sample_rate,channels,duration:format_tags=major_brand \
	    -of flat "$1" > "$1.p"
	case $2 in
	v) t=video ;;
	a) t=audio ;;
	*) sed -n "s/^format\.tags\.$3=\"\(.*\)\"$/\1/p" "$1.p"; return ;;
	esac
	i=$(sed -n "s/^streams\.stream\.\([0-9]*\)\.codec_type=\"$t\"$/\1/p" "$1.p" | head -1)
	sed -n "s/^streams\.stream\.$i\.$3=\"*\([^\"]*\)\"*$/\1/p" "$1.p"
}
# near A B TOLERANCE: |A - B| <= TOLERANCE
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'
}

for secs in 3 10; do
	d="$T/$secs"
	mkdir -p "$d"
	"$SAMPLE" "$d" "$secs" 12
	ok $? "encode_sample writes $secs s of WAV, GIF, 3GP and MP4"
	wav=$(probe "$d/s.wav" a duration)
	[ "$(probe "$d/s.wav" a codec_name)/$(probe "$d/s.wav" a sample_rate)/$(probe "$d/s.wav" a channels)" = pcm_s16le/22050/1 ]
	ok $? "$secs s: WAV is pcm_s16le 22050 Hz mono, $wav s"

	f="$d/s.3gp"
	got="$(probe "$f" v codec_name) $(probe "$f" v width)x$(probe "$f" v height)"
	[ "$got" = "h263 176x144" ]
	ok $? "$secs s: 3GP video is $got"
	got="$(probe "$f" a codec_name) $(probe "$f" a sample_rate) $(probe "$f" a channels)"
	[ "$got" = "amr_nb 8000 1" ]
	ok $? "$secs s: 3GP audio is $got (amr_nb, Hz, channels)"
	brand=$(probe "$f" f major_brand)
	case $brand in 3gp*) r=0 ;; *) r=1 ;; esac
	ok $r "$secs s: 3GP brand $brand"
	vd=$(probe "$f" v duration)
	ad=$(probe "$f" a duration)
	near "$vd" "$wav" 0.1 && near "$ad" "$wav" 0.1
	ok $? "$secs s: 3GP video $vd s, audio $ad s, WAV $wav s (within 0.1 s)"

	f="$d/s.mp4"
	got="$(probe "$f" v codec_name) $(probe "$f" v pix_fmt) $(probe "$f" a codec_name)"
	[ "$got" = "h264 yuv420p aac" ]
	ok $? "$secs s: MP4 is $got"
	vd=$(probe "$f" v duration)
	ad=$(probe "$f" a duration)
	near "$vd" "$wav" 0.1 && near "$ad" "$wav" 0.1
	ok $? "$secs s: MP4 video $vd s, audio $ad s, WAV $wav s (within 0.1 s)"
	# moov before mdat: the first top-level box after ftyp (ISO/IEC 14496-12).
	second=$(od -An -tx1 -j "$(od -An -tu4 --endian=big -N4 "$f" | tr -d ' ')" -N8 "$f" | tr -d ' \n' | cut -c9-16)
	[ "$second" = 6d6f6f76 ]
	ok $? "$secs s: MP4 has moov right after ftyp (faststart)"

	f="$d/s.gif"
	got="$(probe "$f" v codec_name) $(probe "$f" v width)x$(probe "$f" v height)"
	[ "$got" = "gif 176x144" ]
	ok $? "$secs s: GIF is $got"
	od -An -tx1 -v "$f" | tr -d ' \n' | grep -q '21ff0b4e45545343415045322e300301000000'
	ok $? "$secs s: GIF has the NETSCAPE2.0 block, loop count 0"
	sum=$(ffprobe -v error -show_entries packet=duration_time -of csv=p=0 "$f" | awk '{ s += $1 } END { printf "%.3f", s }')
	near "$sum" "$wav" 0.15
	ok $? "$secs s: GIF delays add up to $sum s, WAV $wav s (within 0.15 s)"
done

b3=$(wc -c < "$T/10/s.3gp")
[ "$b3" -le 100000 ]
ok $? "10 s 3GP: $b3 <= 100000 bytes"
bg=$(wc -c < "$T/10/s.gif")
[ "$bg" -le 300000 ]
ok $? "10 s GIF at 176x144: $bg <= 300000 bytes"
[ "$(probe "$T/3/s-still.gif" v width)" = 176 ]
ok $? "still GIF reads as 176 wide"

mkdir -p "$T/again"
"$SAMPLE" "$T/again" 3 12 &&
    cmp -s "$T/3/s.gif" "$T/again/s.gif" &&
    cmp -s "$T/3/s.3gp" "$T/again/s.3gp" &&
    cmp -s "$T/3/s.mp4" "$T/again/s.mp4" &&
    cmp -s "$T/3/s.wav" "$T/again/s.wav"
ok $? "a second run gives byte-identical GIF, 3GP, MP4 and WAV"
done_testing
