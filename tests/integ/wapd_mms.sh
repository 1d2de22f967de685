#!/bin/sh
# GET /mms/TOKEN of livemail-wapd: a message rendered by the real
# livemail-renderd, fetched as an m-retrieve-conf and read by tshark's
# MMS dissector (no malformed packet, no expert warning), as a GIF or a
# 3GP by the phone's Accept and by its device record; 503 while it
# renders, 410 once it failed, 413 when too large, 404, ETag and HEAD.
# The checks are in wapd_mms.py. Missing tshark: skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

command -v tshark >/dev/null 2>&1 || missing "tshark is not installed"

B=$top_builddir
LM="$B/livemail"
P="$top_srcdir/tests/data/photo"
scratch wapd-mms
D="$tmp/d"
HOME=$tmp	# no user Wireshark profile
export HOME
# renderd does not free all it holds at exit (see linep_render.py).
RD_ASAN="${ASAN_OPTIONS:-}:detect_leaks=0"

"$LM" -D "$D" user add --msisdn +385911234567 --pin 4321 >/dev/null &&
    id=$("$LM" -D "$D" character add --owner +385911234567 --name Eileen \
    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" --public) ||
    missing "livemail cannot make a character"
# About ten seconds of speech (espeak-ng at its default 175 words a minute).
ten="Hello Bob, this is Ann. I made this talking face from one photo, and it reads my message aloud to you. Call me tonight when you are home from work, and bring the big map for Sunday."
T1=$("$LM" -D "$D" send --from +385911234567 --character "$id" \
    --to +385917654321 --text "$ten")
ASAN_OPTIONS=$RD_ASAN "$B/livemail-renderd" -d -D "$D" -w 1 \
    2>"$tmp/rd.log" &
rpid=$!
pids="$pids $rpid"
i=0
until "$LM" -D "$D" status "$T1" 2>/dev/null | grep -q "^ready "; do
	i=$((i + 1))
	if [ $i -gt 600 ]; then
		echo "not ok 1 - renderd renders the message"
		sed 's/^/# /' "$tmp/rd.log" | tail -5
		echo "1..1"
		exit 1
	fi
	sleep 0.1
done
kill -TERM "$rpid"
wait "$rpid" 2>/dev/null
# Accepted while no renderd runs: they stay queued (the test moves them on).
T2=$("$LM" -D "$D" send --from +385911234567 --character "$id" \
    --to +385917654321 --text "Not yet")
T3=$("$LM" -D "$D" send --from +385911234567 --character "$id" \
    --to bob@example.org --text "Doomed")
T4=$("$LM" -D "$D" send --from +385911234567 --character "$id" \
    --to +385917654321 --text "A big video")

PORT=$(free_port)
cat >"$tmp/wapd.conf" <<CONF
wapd {
	listen 127.0.0.1:$PORT
	msisdn-header "X-MSISDN"
}
limits {
	rate-limits no
}
CONF
LIVEMAIL_WML_DIR="$top_srcdir/wml" "$B/livemail-wapd" -d -v \
    -f "$tmp/wapd.conf" -D "$D" -u "http://127.0.0.1:$PORT" \
    2>"$tmp/wapd.log" &
pids="$pids $!"
export PORT T1 T2 T3 T4 TMP="$tmp" DB="$D/livemail.db" LOG="$tmp/wapd.log"
python3 "$top_srcdir/tests/integ/wapd_mms.py"
