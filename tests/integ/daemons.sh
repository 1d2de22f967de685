#!/bin/sh
# The daemons start, wait for readiness by port, serve, reload on SIGHUP
# (refusing a broken file and keeping the running configuration), and stop
# cleanly on SIGTERM; `livemail run` brings up all three and stops them.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
tmp=$(mktemp -d /tmp/lm-daemons.XXXXXX) || exit 1
pids=""
cleanup() {
	for p in $pids; do kill -9 "$p" 2>/dev/null; done
	rm -rf "$tmp"
}
trap cleanup EXIT

wp=$(free_port)
printf 'wapd {\n\tlisten 127.0.0.1:%s\n}\n' "$wp" >"$tmp/w.conf"
"$B/livemail-wapd" -d -f "$tmp/w.conf" -D "$tmp/d" -u http://lm.test:99 \
    2>"$tmp/wapd.log" &
wpid=$!
pids="$pids $wpid"
wait_port "$wp" 10
ok $? "livemail-wapd listens on the configured port"
body=$(curl -s "http://127.0.0.1:$wp/")
echo "$body" | grep -q 'href="http://lm.test:99/"'
ok $? "links in pages start with base-url (-u)"
code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$wp/nope")
[ "$code" = 404 ]
ok $? "unknown path is 404"
big=$(head -c 20000 /dev/zero | tr '\0' a)
code=$(curl -s -o /dev/null -w '%{http_code}' -H "X-Big: $big" "http://127.0.0.1:$wp/")
[ "$code" != 200 ]
ok $? "oversized headers are refused ($code)"
printf 'wapd {\n\tlisten 127.0.0.1:%s\n\tbogus 1\n}\n' "$wp" >"$tmp/w.conf"
kill -HUP "$wpid"
wait_log "$tmp/wapd.log" "reload-refused" 5
ok $? "SIGHUP with a broken file is refused and logged"
grep "reload-refused" "$tmp/wapd.log" | grep -q "w.conf:3"
ok $? "the refusal names file:line"
code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$wp/")
[ "$code" = 200 ]
ok $? "still serving after a refused reload"
printf 'wapd {\n\tlisten 127.0.0.1:%s\n\ttimeout 10s\n}\n' "$wp" >"$tmp/w.conf"
kill -HUP "$wpid"
wait_log "$tmp/wapd.log" "wapd reload" 5
ok $? "SIGHUP with a good file reloads"
kill -TERM "$wpid"
wait "$wpid"
ok $? "SIGTERM stops livemail-wapd with status 0"

# Started as root with a user in the file: bind, then drop to it.
if [ "$(id -u)" = 0 ] && id nobody >/dev/null 2>&1; then
	wp=$(free_port)
	printf 'user nobody\nwapd {\n\tlisten 127.0.0.1:%s\n}\n' "$wp" >"$tmp/u.conf"
	"$B/livemail-wapd" -d -f "$tmp/u.conf" -D "$tmp/du" 2>"$tmp/u.log" &
	upid=$!
	pids="$pids $upid"
	wait_port "$wp" 10
	# The port opens before the drop (bind, then drop): give it 5 s.
	i=0
	while uid=$(awk '/^Uid:/ {print $2 "," $3 "," $4}' \
	    "/proc/$upid/status") && [ "${uid%%,*}" = 0 ] && [ $i -lt 50 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	nob=$(id -u nobody)
	[ "$uid" = "$nob,$nob,$nob" ]
	ok $? "as root, livemail-wapd drops to the configured user ($uid)"
	[ "$(stat -c %U "$tmp/du")" = nobody ]
	ok $? "and gives it the data folder"
	kill -TERM "$upid"
	wait "$upid"
else
	ok 0 "# SKIP not root: no privileges to drop"
	ok 0 "# SKIP not root"
fi

lp=$(free_port)
hp=$(free_port)
cp=$(free_port)
"$B/livemail-gateway" -d -D "$tmp/d" -L "127.0.0.1:$lp" -H "127.0.0.1:$hp" \
    -C "127.0.0.1:$cp" 2>"$tmp/gw.log" &
gpid=$!
pids="$pids $gpid"
wait_port "$lp" 10
ok $? "livemail-gateway listens on -L"
wait_port "$cp" 10
ok $? "and on -C, the carrier's listener"
out=$(line_chat "$lp" 'PING\r\nping\nNOSUCH\r\nQUIT\r\n')
echo "$out" | head -1 | grep -q '^LM 1 livemail ready'
ok $? "greeting LM 1 <server-name> ready"
echo "$out" | grep -c '^OK PONG' | grep -q '^2$'
ok $? "PING answered, case-insensitive, bare LF accepted"
echo "$out" | grep -q '^ERR 400'
ok $? "unknown verb gets ERR 400 and the session goes on"
echo "$out" | tail -1 | grep -q '^OK bye'
ok $? "QUIT answers OK bye and closes"
kill -TERM "$gpid"
wait "$gpid"
ok $? "SIGTERM stops livemail-gateway with status 0"

"$B/livemail-renderd" -d -D "$tmp/d" -w 2 2>"$tmp/rd.log" &
rpid=$!
pids="$pids $rpid"
wait_log "$tmp/rd.log" "renderd ready workers=2" 10
ok $? "livemail-renderd starts with -w 2"
kill -TERM "$rpid"
wait "$rpid"
ok $? "SIGTERM stops livemail-renderd with status 0"

wp=$(free_port)
lp=$(free_port)
hp=$(free_port)
cp=$(free_port)
printf 'wapd {\n listen 127.0.0.1:%s\n}\ngateway {\n listen 127.0.0.1:%s\n http-listen 127.0.0.1:%s\n carrier-listen 127.0.0.1:%s\n}\n' \
    "$wp" "$lp" "$hp" "$cp" >"$tmp/run.conf"
"$B/livemail" -f "$tmp/run.conf" -D "$tmp/run" run >"$tmp/run.out" 2>"$tmp/run.log" &
runpid=$!
pids="$pids $runpid"
wait_port "$wp" 10 && wait_port "$lp" 10
ok $? "livemail run brings up wapd and gateway"
wait_log "$tmp/run.log" "renderd ready" 10
ok $? "livemail run brings up renderd"
grep -q "127.0.0.1:$lp" "$tmp/run.out"
ok $? "livemail run prints the line-protocol address"
[ -f "$tmp/run/livemail.db" ]
ok $? "the embedded SQLite database is in the data folder"
kill -TERM "$runpid"
wait "$runpid"
ok $? "SIGTERM stops livemail run"
wait_closed "$wp" 10
ok $? "its daemons are gone"

done_testing
