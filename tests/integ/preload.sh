#!/bin/sh
# The landmark model (about 95 MB) is loaded when livemail-wapd and
# livemail-gateway start, not on the first photo: each logs
# "landmark-model loaded ms=N" (or why it is unavailable) by itself; a
# photo uploaded after that does not pay for the load (it takes less
# than half of it); TERM during the load stops a daemon at once.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
: "${LM_DATADIR:=$top_srcdir/data}"
export LM_DATADIR LIVEMAIL_WML_DIR="$top_srcdir/wml"
scratch preload
PW=$(free_port) PL=$(free_port) PH=$(free_port) PC=$(free_port)
cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$PW
}
limits {
	rate-limits no
}
CONF
"$B/livemail" -D "$tmp/d" user add --msisdn +385911234567 --pin 4321 \
    >/dev/null 2>&1
ok $? "a user (livemail user add)"

# $1 daemon, $2 log: start it with the ports of lm.conf.
start() {
	case $1 in
	wapd)	"$B/livemail-wapd" -d -v -f "$tmp/lm.conf" -D "$tmp/d" \
		    -u "http://127.0.0.1:$PW" 2>"$2" & ;;
	gateway) "$B/livemail-gateway" -d -v -f "$tmp/lm.conf" -D "$tmp/d" \
		    -u "http://127.0.0.1:$PW" -L "127.0.0.1:$PL" \
		    -H "127.0.0.1:$PH" -C "127.0.0.1:$PC" 2>"$2" & ;;
	esac
	pid=$!
	pids="$pids $pid"
}

# TERM while the model loads: gone within 3 s, exit 0, no crash.
for d in wapd gateway; do
	start "$d" "$tmp/$d-stop.log"
	[ "$d" = wapd ] && port=$PW || port=$PL
	wait_port "$port" 20
	t0=$(date +%s%N)
	kill "$pid"
	i=0
	while kill -0 "$pid" 2>/dev/null && [ $i -lt 100 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	kill -0 "$pid" 2>/dev/null
	ok $((! $?)) "livemail-$d stops on TERM during the model's load \
(in $(( ($(date +%s%N) - t0) / 1000000 )) ms)"
	wait "$pid"
	ok $? "and exits 0"
	grep -q "livemail-$d stopped" "$tmp/$d-stop.log"
	ok $? "and logs that it stopped"
done

# Loaded at start-up, by itself, in both daemons.
for d in gateway wapd; do
	start "$d" "$tmp/$d.log"
	wait_log "$tmp/$d.log" "$d landmark-model " 60
	ok $? "livemail-$d loads the landmark model at start-up: $(grep -o \
	    "landmark-model .*" "$tmp/$d.log")"
	[ "$d" = gateway ] && stop_pid "$pid"
done
ms=$(sed -n 's/.*landmark-model loaded ms=\([0-9]*\).*/\1/p' "$tmp/wapd.log")
if [ -z "$ms" ]; then
	ok 0 "# SKIP no landmark model here: $(grep -o \
	    "landmark-model .*" "$tmp/wapd.log")"
else
	python3 - "$PW" "$top_srcdir/tests/data/photo/astronaut-256.jpg" \
	    >"$tmp/up" <<'PY'
import http.client, re, sys, time, urllib.parse
port, photo = int(sys.argv[1]), sys.argv[2]
def req(m, p, b=None, h=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    hd = {"Accept": "application/vnd.wap.xhtml+xml"}
    hd.update(h or {})
    c.request(m, p, body=b, headers=hd)
    r = c.getresponse()
    body = r.read().decode("utf-8", "replace")
    c.close()
    return r.status, r.getheader("Location") or "", body
_, loc, _ = req("POST", "/signin", urllib.parse.urlencode(
    {"n": "+385911234567", "pin": "4321"}),
    {"Content-Type": "application/x-www-form-urlencoded"})
s = re.search(r"s=([a-z2-7]{26})", loc).group(1)
csrf = re.search(r'name="csrf" value="([a-z2-7]{26})"',
                 req("GET", "/create?s=" + s)[2]).group(1)
b = "----Preload"
body = ("--%s\r\nContent-Disposition: form-data; name=\"name\"\r\n\r\nA\r\n"
        "--%s\r\nContent-Disposition: form-data; name=\"csrf\"\r\n\r\n%s\r\n"
        "--%s\r\nContent-Disposition: form-data; name=\"photo\"; "
        "filename=\"a.jpg\"\r\nContent-Type: image/jpeg\r\n\r\n"
        % (b, b, csrf, b)).encode() + open(photo, "rb").read() + \
    ("\r\n--%s--\r\n" % b).encode()
t0 = time.time()
st, loc, _ = req("POST", "/create?s=" + s, body,
                 {"Content-Type": "multipart/form-data; boundary=" + b})
print(st, int((time.time() - t0) * 1000))
PY
	read -r st up <"$tmp/up"
	[ "$st" = 302 ] && [ "${up:-99999}" -lt $((ms / 2)) ]
	ok $? "the first photo after it takes ${up:-?} ms (status \
${st:-?}), not the load's $ms ms"
	grep -q "photo-uploaded .* face=detected" "$tmp/wapd.log"
	ok $? "its face was found by the landmark model"
fi
stop_pid "$pid"
done_testing
