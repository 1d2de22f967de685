#!/bin/sh
# Request smuggling refused: a request framed two ways (two
# Content-Length, or Content-Length with Transfer-Encoding; RFC 9112
# §6.3) gets 400 from livemail-wapd and from both HTTP listeners of
# livemail-gateway (-H and -C), and the connection closes, so the
# request hidden after it is never answered (core/base/hdrcheck.c).
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
scratch http-framing
mkdir -p "$tmp/d"
wp=$(free_port); lp=$(free_port); hp=$(free_port); cp=$(free_port)
"$B/livemail-wapd" -d -D "$tmp/d" -l "127.0.0.1:$wp" 2>"$tmp/wapd.log" &
pids="$pids $!"
wait_port "$wp" 10
ok $? "livemail-wapd up"
"$B/livemail-gateway" -d -D "$tmp/d" -L "127.0.0.1:$lp" -H "127.0.0.1:$hp" \
    -C "127.0.0.1:$cp" 2>"$tmp/gw.log" &
pids="$pids $!"
wait_port "$hp" 10 && wait_port "$cp" 10
ok $? "livemail-gateway up with -H and -C"

# raw PORT HEADERS BODY: send a request whose headers are HEADERS (lines
# joined by |) and body BODY, with a second request hidden after it;
# print the status line of each answer, space separated.
raw() {
	python3 - "$@" <<'EOF'
import socket, sys
port, heads, body = int(sys.argv[1]), sys.argv[2].split("|"), sys.argv[3]
path = sys.argv[4] if len(sys.argv) > 4 else "/lmp"
hidden = ("POST %s HTTP/1.1\r\nHost: lm\r\nContent-Length: 6\r\n\r\n"
          "PING\r\n" % path)
req = "POST %s HTTP/1.1\r\nHost: lm\r\n" % path
req += "".join(h + "\r\n" for h in heads if h) + "\r\n" + body + hidden
s = socket.create_connection(("127.0.0.1", port), 5)
s.settimeout(5)
s.sendall(req.encode())
r = b""
try:
    while True:
        x = s.recv(65536)
        if not x:
            break
        r += x
except socket.timeout:
    r += b"\r\nTIMEOUT"
print(" ".join(l.split(b" ")[1].decode() for l in r.split(b"\r\n")
               if l.startswith(b"HTTP/1.")) + (" open" if
                                                 b"TIMEOUT" in r else ""))
EOF
}

r=$(raw "$hp" "Content-Length: 6|Connection: close" "PING\r\n")
[ "$r" = "200" ]
ok $? "gateway -H: one Content-Length is served" "$r"
for port in "$wp /" "$hp /lmp" "$cp /kannel/mo"; do
	set -- $port
	who="gateway -C"
	[ "$1" = "$wp" ] && who=wapd
	[ "$1" = "$hp" ] && who="gateway -H"
	r=$(raw "$1" "Content-Length: 3|Content-Length: 40" "abc" "$2")
	[ "$r" = "400" ]
	ok $? "$who: two different Content-Length get 400, the hidden request no answer" "$r"
	r=$(raw "$1" "Content-Length: 6|Content-Length: 6" "PING\r\n" "$2")
	[ "$r" = "400" ]
	ok $? "$who: two equal Content-Length get 400" "$r"
	r=$(raw "$1" "Content-Length: 6|Transfer-Encoding: chunked" "0\r\n\r\n" "$2")
	[ "$r" = "400" ]
	ok $? "$who: Content-Length with Transfer-Encoding gets 400" "$r"
done
grep -q "http-refused code=400 reason=\"more than one Content-Length\"" "$tmp/wapd.log" &&
    grep -q "http-refused code=400 reason=\"more than one Content-Length\"" "$tmp/gw.log" &&
    grep -q "carrier-refused addr=127.0.0.1 code=400" "$tmp/gw.log"
ok $? "each refusal is logged with its reason"
done_testing
