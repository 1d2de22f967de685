#!/bin/sh
# livemail-gateway with Kannel (Debian's bearerbox and smsbox, fakesmsc
# as the carrier): MOs through smsbox's get-url and post-url to the
# gateway's /kannel/mo, answered in the HTTP reply; a rendered message
# delivered by SMS through -K (sendsms) with its reports at /kannel/dlr;
# smsbox down, then back: the delivery waits and goes. Bad hook requests
# get 400 naming the problem. The hooks are on the carrier listener (-C)
# only, behind carrier-allow and carrier-secret: smsbox's get-url,
# post-url and our dlr-url carry secret=; forged MOs and reports (from
# 127.0.0.9, with a wrong secret, for deliveries never sent) change no
# row of the store.
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/kannel_lib.sh"

helper="$top_builddir/tests/integ/linep_helper"
data="$tmp/data"
mkdir -p "$data"
"$helper" setup "$data" 1 >"$tmp/ids" || { echo "Bail out! setup"; exit 1; }
line=$(free_port); http=$(free_port); cport=$(free_port)
secret=kannel-hook-s3cret
cat >"$tmp/gw.conf" <<EOF
gateway {
	retry-min 1
	retry-max 2
	short-code "1234"
	charging-log "$tmp/charging.csv"
	carrier-allow "127.0.0.1/32 ::1"
	carrier-secret "$secret"
}
limits {
	rate-limits no
}
EOF
"$top_builddir/livemail-gateway" -d -v -f "$tmp/gw.conf" -D "$data" \
    -u http://lm.test:99 -L "127.0.0.1:$line" -H "127.0.0.1:$http" \
    -C "127.0.0.1:$cport" \
    -K "http://lm:secret@127.0.0.1:$sendsms/cgi-bin/sendsms" \
    2>"$tmp/gw.log" &
gwpid=$!
pids="$gwpid"
wait_port "$http" 10 && wait_port "$cport" 10
ok $? "livemail-gateway up with -K and -C"

sql() {
	python3 - "$data/livemail.db" "$1" <<'EOF'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1], timeout=10)
for row in db.execute(sys.argv[2]):
    print("|".join(str(v) for v in row))
EOF
}

# sql_until QUERY WANT: poll until the query prints WANT (10 s)
sql_until() {
	i=0
	while [ "$(sql "$1")" != "$2" ] && [ $i -lt 100 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	[ "$(sql "$1")" = "$2" ]
}

up "get-url = \"http://127.0.0.1:$cport/kannel/mo?$moq&id=%I&secret=$secret\""
ok $? "bearerbox, smsbox and fakesmsc are up"

# 1. LIST by 7-bit MO; the answer is the reply SMS.
mo "+385990000001" 1234 text "LIST"
wait_log "$tmp/fakesmsc.out" "Characters:" 10
grep -q "1234 +385990000001 text Characters: .*Ana ([0-9]*)" "$tmp/fakesmsc.out"
ok $? "LIST through get-url is answered in the reply SMS"
[ "$(sql "SELECT length(dup_key), substr(dup_key, 1, 1) FROM mo ORDER BY id LIMIT 1")" = "37|K" ]
ok $? "with id=%I the MO is keyed by Kannel's own id" "$(sql "SELECT dup_key FROM mo")"

# 2. A UCS-2 MO with the short form: the message keeps its text.
mo "+385990000001" 1234 ucs2 \
    "%00A%00n%00a%00%20%00-%00%20%00%E7%00a%00%20%20%AC%D8%3D%DE%00"
wait_log "$tmp/fakesmsc.out" "speaks your words" 10
ok $? "a UCS-2 MO sends a message"
[ "$(sql "SELECT text FROM message ORDER BY id DESC LIMIT 1")" = \
    "$(printf '\303\247a \342\202\254\360\237\230\200')" ]
ok $? "its text arrives intact (ça €😀)"

# 3. A message to a phone: rendered, sent through sendsms, reported.
mo "+385990000001" 1234 text "Ana +385997770001 Hello from Kannel"
wait_log "$tmp/fakesmsc.out" "will say it to +385997770001" 10
ok $? "the short form is answered"
"$helper" render "$data" 2 >/dev/null
ok $? "the messages are rendered"
wait_log "$tmp/fakesmsc.out" "+385997770001 text LiveMail from +385990000001" 15
ok $? "the recipient gets the link through Kannel's sendsms"
q="SELECT d.state FROM delivery d JOIN message m ON m.id = d.message WHERE m.recipient = '+385997770001'"
sql_until "$q" delivered
ok $? "Kannel's delivered report at /kannel/dlr marks it delivered"
[ "$(sql "SELECT count(*) FROM receipt r JOIN delivery d ON d.id = r.delivery WHERE d.address = '+385997770001' AND r.final = 1")" -ge 1 ]
ok $? "the reports are stored against the delivery"

# 4. smsbox down: the delivery waits; back: it goes.
smsboxpid=$(echo $pids | awk '{ print $2 }')
kill "$smsboxpid"
wait "$smsboxpid" 2>/dev/null
pids=$(echo $pids | sed "s/ $smsboxpid / /")
mo_direct() {	# the hook without Kannel
	python3 - "$cport" "$1" <<'EOF'
import sys, urllib.parse, urllib.request, urllib.error
q = urllib.parse.urlencode({"from": "+385990000001", "to": "1234",
                            "text": sys.argv[2], "smsc": "carrier",
                            "coding": "0", "charset": "UTF-8"})
try:
    r = urllib.request.urlopen("http://127.0.0.1:%s/kannel/mo?%s"
                               "&secret=kannel-hook-s3cret" %
                               (sys.argv[1], q), timeout=10)
    print(r.status, r.read().decode())
except urllib.error.HTTPError as e:
    print(e.code, e.read().decode())
EOF
}
r=$(mo_direct "Ana +385997770002 while Kannel is down")
case $r in "200 LiveMail: Ana will say it"*) true ;; *) false ;; esac
ok $? "/kannel/mo answers in its HTTP reply" "$r"
"$helper" render "$data" 1 >/dev/null
q2="SELECT d.state, d.attempts > 0, d.reason LIKE 'Kannel:%' FROM delivery d WHERE d.address = '+385997770002'"
sql_until "$q2" "waiting|1|1"
ok $? "with smsbox down the delivery waits, the reason recorded" "$(sql "$q2")"
start smsbox "$SBIN/smsbox" "$tmp/kannel.conf"
wait_port "$sendsms" 15
wait_log "$tmp/fakesmsc.out" "+385997770002 text LiveMail from" 20
ok $? "when smsbox is back the delivery goes out"
sql_until "SELECT state FROM delivery WHERE address = '+385997770002'" delivered
ok $? "and is delivered"

# 5. Bad hook requests.
r=$(python3 -c "
import urllib.request, urllib.error
try:
    urllib.request.urlopen('http://127.0.0.1:$cport/kannel/mo?to=1234&text=hi&secret=$secret', timeout=5)
except urllib.error.HTTPError as e:
    print(e.code, e.read().decode())")
case $r in "400 "*from*) true ;; *) false ;; esac
ok $? "an MO without from gets 400 naming it" "$r"
r=$(python3 -c "
import urllib.request, urllib.error
try:
    urllib.request.urlopen('http://127.0.0.1:$cport/kannel/dlr?id=x9&type=1&secret=$secret', timeout=5)
except urllib.error.HTTPError as e:
    print(e.code, e.read().decode())")
case $r in "400 "*) true ;; *) false ;; esac
ok $? "a report with an id that is not ours gets 400" "$r"

# 6. post-url.
kannel_again "$gwpid" "http://127.0.0.1:$cport/kannel/mo?secret=$secret"
# (Not "LIST" again: the same text within 120 s is taken for a copy.)
mo "+385990000001" 1234 text "list please"
wait_log "$tmp/fakesmsc.out" "Characters:" 10
ok $? "post-url: LIST is answered"

# 7. Forgeries: each answered, none changes a row of the store.
dump() { sqlite3 "$data/livemail.db" .dump; }
# hook SRC PORT PATH [BODY]: "CODE BODY" of a request from address SRC
hook() {
	python3 - "$@" <<'EOF'
import socket, sys
src, port, path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
body = sys.argv[4].encode() if len(sys.argv) > 4 else b""
s = socket.socket()
s.bind((src, 0))
s.settimeout(10)
s.connect(("127.0.0.1", port))
s.sendall(("%s %s HTTP/1.1\r\nHost: lm\r\nConnection: close\r\n"
           "Content-Length: %d\r\n\r\n" % ("POST" if body else "GET", path,
                                         len(body))).encode() + body)
r = b""
while True:
    x = s.recv(65536)
    if not x:
        break
    r += x
head, _, b = r.partition(b"\r\n\r\n")
print(head.split(b" ")[1].decode(), b.decode("utf-8", "replace").strip())
EOF
}
# What forged reports aim at: a delivery by SMS (sent, delivered), one by
# e-mail that never went (no -M).
r=$(mo_direct "Ana friend@example.org Hello by mail")
case $r in "200 "*) true ;; *) false ;; esac
ok $? "an MO sends a message to an e-mail address" "$r"
sms=$(sql "SELECT id FROM delivery WHERE address = '+385997770002'")
mail=$(sql "SELECT d.id FROM delivery d JOIN message m ON m.id = d.message WHERE d.channel = 'email' LIMIT 1")
before=$(dump)
mo_list="/kannel/mo?from=%2B385990000001&to=1234&text=LIST+again"
r=$(hook 127.0.0.9 "$cport" "$mo_list&secret=$secret")
case $r in "403 "*) true ;; *) false ;; esac
ok $? "an MO from 127.0.0.9 (not in carrier-allow) gets 403" "$r"
r=$(hook 127.0.0.9 "$cport" "/kannel/dlr?id=d$sms&type=2&secret=$secret")
case $r in "403 "*) true ;; *) false ;; esac
ok $? "a report from 127.0.0.9 gets 403" "$r"
r=$(hook 127.0.0.1 "$cport" "$mo_list&secret=wrong")
case $r in "401 "*) true ;; *) false ;; esac
ok $? "an MO with a wrong secret gets 401" "$r"
r=$(hook 127.0.0.1 "$cport" "$mo_list&secret=wrong&secret=$secret")
case $r in "401 "*) true ;; *) false ;; esac
ok $? "an MO with two secrets gets 401" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/mo?secret=wrong" "STOP")
case $r in "401 "*) true ;; *) false ;; esac
ok $? "a post-url STOP with a wrong secret gets 401" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/dlr?id=d$sms&type=2")
case $r in "401 "*) true ;; *) false ;; esac
ok $? "a report without the secret gets 401" "$r"
r=$(hook 127.0.0.1 "$http" "$mo_list&secret=$secret")
case $r in "404 "*) true ;; *) false ;; esac
ok $? "/kannel/mo on the phones' -H answers 404" "$r"
r=$(hook 127.0.0.1 "$http" "/kannel/dlr?id=d$sms&type=2&secret=$secret")
case $r in "404 "*) true ;; *) false ;; esac
ok $? "/kannel/dlr on -H answers 404" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/dlr?id=d999999&type=1&secret=$secret")
[ "$r" = "200 " ]
ok $? "with the secret, a report for an id never sent gets 200, empty" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/dlr?id=d${mail:-0}&type=2&secret=$secret")
[ -n "$mail" ] && [ "$r" = "200 " ]
ok $? "a report failing an e-mail delivery (d$mail) gets 200, empty" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/mo?from=%2B385919999004+stored%3D1+verb%3Dfake&to=1234&text=HELP&secret=$secret")
case $r in "400 "*E.164*) true ;; *) false ;; esac
ok $? "an MO from a sender that is not E.164 gets 400" "$r"
r=$(hook 127.0.0.1 "$cport" "/kannel/mo?from=LiveMail&to=1234&text=HELP&secret=$secret")
case $r in "400 "*E.164*) true ;; *) false ;; esac
ok $? "an MO from an alphanumeric sender gets 400" "$r"
[ "$(dump)" = "$before" ]
ok $? "none of them changed a row of the store (sqlite3 .dump)"
grep -q 'mo-refused via=kannel from="+385919999004 stored=1 verb=fake"' "$tmp/gw.log" &&
    ! grep -q "from=+385919999004 stored=1" "$tmp/gw.log"
ok $? "the forged sender is logged quoted, as one value"
grep -q "carrier-refused addr=127.0.0.9 code=403" "$tmp/gw.log" &&
    grep -q "carrier-refused addr=127.0.0.1 path=/kannel/mo code=401" "$tmp/gw.log" &&
    ! grep -q "secret=wrong\|$secret" "$tmp/gw.log"
ok $? "refusals are logged with the address, never the secret"
r=$(hook 127.0.0.1 "$cport" "/kannel/mo?from=00385990000001&to=1234&text=help+me&secret=$secret")
case $r in "200 "*) true ;; *) false ;; esac
ok $? "an MO from 00385... is taken" "$r"
[ "$(sql "SELECT source FROM mo ORDER BY id DESC LIMIT 1")" = "+385990000001" ]
ok $? "its sender stored as E.164"

# 6. An SMS's message wakes the render pool at once, as the line
# protocol's SEND does: an idle renderd on SQLite sleeps until woken
# (or an hour), so without the wake-up it would not start it.
"$top_builddir/livemail-renderd" -d -f "$tmp/gw.conf" -D "$data" -w 1 \
    2>"$tmp/renderd.log" &
rpid=$!
pids="$pids $rpid"
wait_log "$tmp/renderd.log" "worker-ready" 20
ok $? "livemail-renderd up on the same store"
r=$(mo_direct "Ana +385997770003 wake the renderer")
case $r in "200 LiveMail: Ana will say it"*) true ;; *) false ;; esac
ok $? "an MO's message is taken" "$r"
j=$(sql "SELECT j.id FROM job j JOIN message m ON m.id = j.message WHERE m.recipient = '+385997770003'")
wait_log "$tmp/renderd.log" "job-$j render claimed" 15
ok $? "renderd claims its job at once (the gateway woke it)" "$(tail -3 "$tmp/renderd.log")"
stop_pid "$rpid"
pids=$(echo $pids | sed "s/ $rpid//")
grep -q ",mo,.*,+385990000001,1234,sms,1,LIST,kannel" "$tmp/charging.csv"
ok $? "MOs are in the charging log"
grep -q ",delivery,.*,+385997770001,d[0-9]*,sms,1,sent,kannel" "$tmp/charging.csv"
ok $? "so are deliveries"
kill "$gwpid"
wait "$gwpid"
ok $? "livemail-gateway stops cleanly"
pids=$(echo $pids | sed "s/$gwpid//")
"$helper" check "$data" >/dev/null
ok $? "the store is sound"
if [ $failures -gt 0 ]; then
	diag "gateway:" "$(tail -30 "$tmp/gw.log")"
	diag "fakesmsc:" "$(cat "$tmp/fakesmsc-get.out" "$tmp/fakesmsc.out" 2>/dev/null | tail -20)"
fi
done_testing
