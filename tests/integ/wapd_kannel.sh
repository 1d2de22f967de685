#!/bin/sh
# A WAP phone fetches livemail-wapd's WML decks through a real WAP stack:
# Kannel's bearerbox and wapbox (Debian's kannel), driven by Kannel's test
# phone fakewap (kannel-extras) over WSP/WTP. The phone must get WSP 200
# with a WBXML deck that wapbox's WML compiler made without an error or
# a warning. Kannel's WDP ports 9200/9201 are fixed, so it binds to a
# random 127.x.y.z address. Skipped when Kannel is not installed, failed
# under CI.
. "$top_srcdir/tests/integ/lib.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
SBIN=${KANNEL_SBIN:-/usr/sbin}
KTEST=${KANNEL_TEST:-/usr/lib/kannel/test}
for b in "$SBIN/bearerbox" "$SBIN/wapbox" "$KTEST/fakewap"; do
	[ -x "$b" ] || missing "no $b (apt-get install kannel kannel-extras)"
done
tmp=$(mktemp -d /tmp/lm-wapd-kannel.XXXXXX) || exit 1
wpid="" bpid="" xpid=""
cleanup() {
	stop_pid "$xpid" 50	# wapbox before bearerbox
	stop_pid "$bpid" 50
	stop_pid "$wpid" 50
	rm -rf "$tmp"
}
trap cleanup EXIT

# A loopback address whose UDP 9200 and 9201 are free, and TCP ports for
# wapd, the box connection and bearerbox's admin page.
set -- $("$PY" - <<'PY'
import random, socket
def tcp():
    s = socket.socket(); s.bind(("127.0.0.1", 0)); p = s.getsockname()[1]
    s.close(); return p
for _ in range(50):
    ip = "127.%d.%d.%d" % (random.randint(1, 254), random.randint(0, 255),
                           random.randint(1, 254))
    held = []
    try:
        for port in (9200, 9201):
            u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            u.bind((ip, port))
            held.append(u)
        ports = set()
        while len(ports) < 3:
            ports.add(tcp())
        print(ip, *sorted(ports))
        break
    except OSError:
        pass
    finally:
        for u in held:
            u.close()
PY
)
[ $# -eq 4 ] || missing "no loopback address with UDP 9200/9201 free"
IP=$1 WP=$2 ADMIN=$3 BOX=$4

LIVEMAIL_WML_DIR="$top_srcdir/wml" "$top_builddir/livemail-wapd" -d -v \
    -D "$tmp/d" -l "127.0.0.1:$WP" -u "http://127.0.0.1:$WP" \
    2>"$tmp/wapd.log" &
wpid=$!
cat >"$tmp/kannel.conf" <<CONF
group = core
admin-port = $ADMIN
admin-interface = 127.0.0.1
admin-password = lm-test
admin-deny-ip = "*.*.*.*"
admin-allow-ip = "127.0.0.1"
wapbox-port = $BOX
box-deny-ip = "*.*.*.*"
box-allow-ip = "127.0.0.1"
wdp-interface-name = "$IP"
udp-deny-ip = "*.*.*.*"
udp-allow-ip = "127.*.*.*"
log-file = "$tmp/bearerbox.log"
log-level = 0

group = wapbox
bearerbox-host = 127.0.0.1
log-file = "$tmp/wapbox.log"
log-level = 0
syslog-level = none
CONF
"$SBIN/bearerbox" "$tmp/kannel.conf" >"$tmp/bearerbox.out" 2>&1 &
bpid=$!
wait_log "$tmp/bearerbox.log" "Start-up done" 10
ok $? "bearerbox started on $IP"
"$SBIN/wapbox" "$tmp/kannel.conf" >"$tmp/wapbox.out" 2>&1 &
xpid=$!
wait_log "$tmp/wapbox.log" "Connected to bearerbox" 10
ok $? "wapbox connected to bearerbox"
# Ready when bearerbox lists the box on its status page.
i=0
until curl -s "http://127.0.0.1:$ADMIN/status.txt?password=lm-test" |
    grep -q "wapbox"; do
	i=$((i + 1))
	[ $i -gt 100 ] && break
	sleep 0.05
done
wait_port "$WP" 10
ok $? "livemail-wapd listens"

fetch() {
	name=$1 path=$2
	before=$(wc -l <"$tmp/wapbox.log")
	timeout 25 "$KTEST/fakewap" -g "$IP" -p 9201 -m 1 -w "$tmp/$name.wmlc" \
	    "http://127.0.0.1:$WP$path" >"$tmp/$name.fakewap" 2>&1
	# wapbox logs the conversion as it answers: wait for that line.
	i=0
	while [ $i -lt 40 ]; do
		tail -n +"$((before + 1))" "$tmp/wapbox.log" >"$tmp/$name.wapbox"
		grep -q "Content-type is now\|converters for\|WSP: .*failed" \
		    "$tmp/$name.wapbox" && break
		sleep 0.05
		i=$((i + 1))
	done
	grep -q "status code 200\|reply with status 200" "$tmp/$name.fakewap"
	ok $? "$path: the phone gets WSP 200"
	grep -q "Content-type is now <application/vnd.wap.wmlc>" \
	    "$tmp/$name.wapbox"
	ok $? "$path: wapbox compiled the WML to WMLC"
	! grep -q "WML compiler\|XML error\|WML compilation failed" \
	    "$tmp/$name.wapbox"
	ok $? "$path: the WML compiler had no error or warning"
	grep "WML compiler\|XML error" "$tmp/$name.wapbox" | head -3 |
	    sed 's/^/# /'
	[ "$(od -An -tx1 -N2 "$tmp/$name.wmlc" 2>/dev/null | tr -d ' ')" = 0104 ]
	ok $? "$path: the phone got WBXML 1.1 with WML 1.1's public id"
	size=$(wc -c <"$tmp/$name.wmlc" 2>/dev/null || echo 9999)
	[ "$size" -lt 1400 ]
	ok $? "$path: $size bytes, one WTP message's worth (< 1400)"
}
fetch home /
fetch signin /signin
fetch characters /c
grep -q "wapd reply status=200 markup=wml why=accept" "$tmp/wapd.log"
ok $? "wapd chose WML from wapbox's Accept header"
if [ "$failures" -gt 0 ]; then
	tail -20 "$tmp/wapbox.log" | sed 's/^/# /'
fi
done_testing
