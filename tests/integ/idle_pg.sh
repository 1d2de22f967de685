#!/bin/sh
# No polling in the steady state on PostgreSQL: gateway, wapd and
# renderd idle on one database (a long poll parked in wapd, a job held
# by another worker's lease) for 10 s while the server logs every
# statement (log_statement=all); the programs may run a handful of
# them at most. Then the wake-ups still arrive by LISTEN/NOTIFY: the
# job released wakes renderd, its progress the parked long poll, and a
# character renamed behind wapd's back the page cache (lm_generation).
set -u
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
. "$top_srcdir/tests/integ/pg_lib.sh"
scratch idle-pg
PG_OPTS="-c log_statement=all -c log_line_prefix=%a:"
pg_start
uri=$(pg_db idle) || missing "createdb failed"
q() { psql -X -At -h 127.0.0.1 -p "$pg_port" -U lm idle -c "$1"; }
wp=$(free_port) lp=$(free_port) cp=$(free_port)
D="$tmp/d"
printf 'database "%s"\nwapd {\n\tlisten 127.0.0.1:%s\n}\nlimits {\n\trate-limits no\n}\n' \
    "$uri" "$wp" >"$tmp/lm.conf"
lm() { "$B/livemail" -f "$tmp/lm.conf" -D "$D" "$@"; }
P="$top_srcdir/tests/data/photo"
lm user add --msisdn +385911234567 --pin 4321 >/dev/null &&
    cid=$(lm character add --owner +385911234567 --name Eileen \
    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" \
    --public) &&
    tok=$(lm send --from +385911234567 --character "$cid" \
    --to +385917654321 --text "Peter bought a big map")
ok $? "a user, a character and a queued message ($tok)"
# Another worker holds the job for an hour: the message stays queued.
q "UPDATE job SET state = 1, lease_until = extract(epoch FROM now())::bigint
    + 3600, worker = 'held' WHERE message = (SELECT id FROM message
    WHERE token = '$tok')" >/dev/null
ok $? "its job is leased to another worker"

"$B/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 2>"$tmp/rd.log" &
rpid=$!
pids="$pids $rpid"
"$B/livemail-wapd" -d -f "$tmp/lm.conf" -D "$D" -u http://lm.test:99 \
    2>"$tmp/wapd.log" &
pids="$pids $!"
"$B/livemail-gateway" -d -f "$tmp/lm.conf" -D "$D" -u http://lm.test:99 \
    -L 127.0.0.1:$lp -C 127.0.0.1:$cp -K http://lm:pw@127.0.0.1:9/cgi-bin/sendsms \
    2>"$tmp/gw.log" &
pids="$pids $!"
wait_log "$tmp/rd.log" worker-ready 20 && wait_port "$wp" 20 &&
    wait_port "$lp" 20
ok $? "renderd, wapd and the gateway run on PostgreSQL"
# Each has its LISTEN connection up (renderd's workers too).
i=0
while [ $i -lt 100 ]; do
	nl=$(q "SELECT count(*) FROM pg_stat_activity WHERE
	    (application_name = 'livemail-wapd' AND query LIKE 'LISTEN lm_gen%')
	    OR (application_name = 'livemail-gateway' AND query LIKE 'LISTEN lm_mt')
	    OR (application_name = 'livemail-renderd' AND query LIKE 'LISTEN lm_job')")
	[ "${nl:-0}" -ge 3 ] && break
	sleep 0.1
	i=$((i + 1))
done
[ "${nl:-0}" -ge 3 ]
ok $? "all three LISTEN ($nl connections)"

# A page twice: the second comes from the cache without the store.
curl -s -o "$tmp/c1.html" "http://127.0.0.1:$wp/c" &&
    curl -s -o "$tmp/c2.html" "http://127.0.0.1:$wp/c" &&
    grep -q Eileen "$tmp/c2.html"
ok $? "the characters page lists Eileen"

# A long poll parks on the queued message (20 s at most).
curl -s -m 30 -o "$tmp/wait.json" \
    "http://127.0.0.1:$wp/p/$tok/wait?state=queued&progress=0" &
cpid=$!
pids="$pids $cpid"
sleep 1
# The programs' statements over 10 idle seconds.
log="$pg_dir/log"
from=$(wc -l <"$log")
sleep 10
ns=$(tail -n +"$((from + 1))" "$log" | grep -c '^livemail-[a-z]*:.*LOG:  \(statement\|execute\)')
tail -n +"$((from + 1))" "$log" | grep '^livemail-[a-z]*:.*LOG:  \(statement\|execute\)' |
    cut -c1-110 | sort | uniq -c | sort -rn | head -8 | sed 's/^/# /'
# wapd's and the gateway's purges (once a minute) may fall in it.
[ "$ns" -le 10 ]
ok $? "idle for 10 s the programs ran $ns statements (<= 10: no polling)"
kill -0 "$cpid" 2>/dev/null
ok $? "the long poll is still parked"

# Wake-ups: the job released wakes renderd; its progress the long poll.
t0=$(date +%s%N)
q "UPDATE job SET state = 0, lease_until = 0, worker = '' WHERE state = 1;
    SELECT pg_notify('lm_job', '')" >/dev/null
wait "$cpid"
t1=$(date +%s%N)
grep -q '"state":"\(rendering\|ready\)"' "$tmp/wait.json"
ok $? "the long poll answers with the new state ($(( (t1 - t0) / 1000000 )) ms after the release: $(head -c 60 "$tmp/wait.json"))"
[ $(( (t1 - t0) / 1000000 )) -lt 3000 ]
ok $? "woken, not polled: within 3 s"

# The page cache: a rename behind wapd's back (no POST through it) is
# announced on lm_generation and the next page shows it.
from=$(wc -l <"$log")
curl -s -o "$tmp/c3.html" "http://127.0.0.1:$wp/c"
ng=$(tail -n +"$((from + 1))" "$log" | grep -c '^livemail-wapd:.*FROM generation')
[ "$ng" -eq 0 ]
ok $? "a cached page asks the store nothing for the generation ($ng)"
q "UPDATE \"character\" SET name = 'Marija' WHERE id = $cid" >/dev/null
i=0
while [ $i -lt 50 ]; do
	curl -s -o "$tmp/c4.html" "http://127.0.0.1:$wp/c"
	grep -q Marija "$tmp/c4.html" && break
	sleep 0.1
	i=$((i + 1))
done
grep -q Marija "$tmp/c4.html"
ok $? "the page shows the new name after $i retries (lm_generation)"
grep 'warn\|fatal' "$tmp/wapd.log" "$tmp/gw.log" "$tmp/rd.log" |
    grep -v 'carrier\|kannel\|smsc\|landmark' | head -5 | sed 's/^/# /'
# renderd killed whole once the message is ready: its idle worker,
# whose wake pipe is now at its end, stops instead of spinning on it.
i=0
while [ $i -lt 600 ] && [ "$(q "SELECT state FROM message
    WHERE token = '$tok'")" != 2 ]; do
	sleep 0.1
	i=$((i + 1))
done
wk=$(pgrep -P "$rpid" | head -1)
kill -9 "$rpid"
i=0
while [ -n "$wk" ] && kill -0 "$wk" 2>/dev/null && [ $i -lt 50 ]; do
	sleep 0.1
	i=$((i + 1))
done
[ -n "$wk" ] && ! kill -0 "$wk" 2>/dev/null
ok $? "a worker whose supervisor was killed stops (${wk:-none}, $((i * 100)) ms)"
[ -n "$wk" ] && kill -9 "$wk" 2>/dev/null
for p in $pids; do stop_pid "$p"; done
done_testing
