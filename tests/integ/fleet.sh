#!/bin/sh
# A fleet in network namespaces, one a host, on one bridge (10.77.0.0/24):
#   h1 10.77.0.1  PostgreSQL
#   h2 10.77.0.2  livemail-gateway + livemail-wapd (the front end)
#   h3 10.77.0.3  livemail-renderd -w 1
#   h4 10.77.0.4  livemail-renderd -w 1
# Each host has its own data folder; they share only the database.
# 200 messages go through the line protocol on h2: the first 100 are
# rendered by h3 and h4 in roughly equal shares; during the next 100 h3
# is killed whole (SIGKILL) mid-job and PostgreSQL restarts. Every
# accepted message is rendered exactly once and served by h2's wapd.
# Needs root (ip netns) and PostgreSQL 15: skips without, never in CI.
set -u
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
[ "$(id -u)" -eq 0 ] || missing "not root: ip netns needs it"
command -v ip >/dev/null && ip netns list >/dev/null 2>&1 ||
    missing "ip netns is not available"
. "$top_srcdir/tests/integ/pg_lib.sh"
[ -x "$PG_BIN/initdb" ] || missing "PostgreSQL 15 is not installed"
scratch fleet
. "$top_srcdir/tests/integ/netns_lib.sh"
netns_up || missing "ip netns: the namespaces and veth pairs failed"
ip -n "$H4" addr show eth0 | grep -q "inet $net.4/"
ok $? "four hosts on a bridge ($net.1 to $net.4)"
netns_pg fleet &&
    ip netns exec "$H2" psql -At -h $net.1 -U lm postgres -c 'SELECT 1' \
    >/dev/null
ok $? "h1: PostgreSQL listens on $net.1:5432, h2 reaches it"
uri="postgresql://lm@$net.1:5432/fleet"
netns_conf "$uri"
lm() { ip netns exec "$H2" "$B/livemail" -f "$tmp/lm.conf" -D "$tmp/h2" "$@"; }
P="$top_srcdir/tests/data/photo"
lm user add --msisdn +385911234567 --pin 4321 >/dev/null 2>&1 &&
    cid=$(lm character add --owner +385911234567 --name Eileen \
    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" --public)
ok $? "the operator's user and character, made from h2 ($cid)"

# h2: the front end; h3 and h4: one render worker each.
netns_front && netns_render 3 && netns_render 4
ok $? "h2: gateway and wapd; h3, h4: renderd -w 1"

done_count() { grep -c 'render done' "$tmp/r$1.log"; }
ready_count() {
	q "SELECT count(*) FROM message WHERE state = 2" 2>/dev/null |
	    grep -x '[0-9][0-9]*' || echo 0
}
wait_ready() {
	i=0
	while [ "$(ready_count)" -lt "$1" ] && [ $i -lt $(($2 * 5)) ]; do
		sleep 0.2
		i=$((i + 1))
	done
	[ "$(ready_count)" -ge "$1" ]
}

# Phase 1: 100 messages, both render hosts.
t0=$(date +%s.%N)
ip netns exec "$H2" python3 "$top_srcdir/tests/integ/fleet_send.py" \
    $net.2 7070 100 "$cid" 200 >"$tmp/tok1" 2>"$tmp/send1.log"
ok $? "h2: 100 SENDs accepted on the line protocol"
wait_ready 100 150
ok $? "all 100 rendered ($(ready_count) ready)"
t1=$(date +%s.%N)
d3=$(done_count 3) d4=$(done_count 4)
[ "$d3" -ge 30 ] && [ "$d4" -ge 30 ]
ok $? "in roughly equal shares: h3 $d3, h4 $d4 ($(echo "100 / ($t1 - $t0)" | bc -l | cut -c1-5) messages/s)"

# Phase 2: 100 more, 20 a second; h3 dies whole mid-job, then
# PostgreSQL restarts under everybody.
ip netns exec "$H2" python3 "$top_srcdir/tests/integ/fleet_send.py" \
    $net.2 7070 100 "$cid" 20 >"$tmp/tok2" 2>"$tmp/send2.log" &
spid=$!
pids="$pids $spid"
i=0
while [ $i -lt 200 ]; do
	c3=$(grep -c 'render claimed' "$tmp/r3.log")
	[ "$c3" -gt "$(done_count 3)" ] && [ "$c3" -gt "$d3" ] && break
	sleep 0.02
	i=$((i + 1))
done
mid=$(grep 'render claimed' "$tmp/r3.log" | tail -1 | sed 's/.*job-\([0-9]*\) .*/\1/')
host_kill "$H3"
ok 0 "h3 killed whole with SIGKILL holding job $mid"
sleep 1
pg_ctl_h1 -m fast restart
ok $? "PostgreSQL restarted mid-run"
wait "$spid"
ok $? "the second 100 accepted ($(grep -c . "$tmp/tok2") OK; $(grep -c retry "$tmp/send2.log") SENDs sent again)"
wait_ready 200 200
ok $? "every accepted message rendered ($(ready_count) ready)"
att=$(q "SELECT attempts FROM job WHERE id = ${mid:-0} AND state = 2")
[ "${att:-0}" -ge 2 ]
ok $? "h3's job $mid: its lease ran out, h4 rendered it (attempt ${att:-none})"
[ "$(q "SELECT count(*) FROM message")" = 200 ] &&
    [ "$(sort -u "$tmp/tok1" "$tmp/tok2" | grep -c .)" = 200 ]
ok $? "200 messages in the store, 200 distinct tokens acknowledged: none lost, none twice"
[ "$(q "SELECT count(*) FROM (SELECT message FROM media WHERE kind = 'gif'
    GROUP BY message HAVING count(*) = 1) x")" = 200 ] &&
    [ "$(q "SELECT count(*) FROM job WHERE state != 2")" = 0 ]
ok $? "each message rendered exactly once: one GIF each, every job done"
bad=0
for t in $(cat "$tmp/tok1" "$tmp/tok2"); do
	code=$(ip netns exec "$H2" curl -s -o "$tmp/m.gif" -w '%{http_code}' \
	    "http://$net.2:8080/m/$t.gif")
	[ "$code" = 200 ] && [ "$(head -c 6 "$tmp/m.gif")" = GIF89a ] ||
	    bad=$((bad + 1))
done
ok $bad "h2's wapd serves all 200 GIFs from the database ($bad failed)"
grep -q 'listen-again' "$tmp/r4.log" && grep -q 'listen-again' "$tmp/gw.log"
ok $? "renderd (h4) and the gateway LISTEN again after the restart"
apps=$(q "SELECT string_agg(DISTINCT application_name || '@' ||
    host(client_addr), ' ' ORDER BY application_name || '@' ||
    host(client_addr)) FROM pg_stat_activity WHERE client_addr IS NOT NULL
    AND application_name LIKE 'livemail%'")
case "$apps" in
*livemail-gateway@$net.2*livemail-renderd@$net.4*livemail-wapd@$net.2*) r=0 ;;
*) r=1 ;;
esac
ok $r "connected again under their own names: $apps"
lm db check >"$tmp/check" 2>&1
ok $? "livemail db check: $(head -1 "$tmp/check")"
for f in gw wapd r4; do
	grep -i 'fatal\|assert' "$tmp/$f.log" | head -3 | sed "s/^/# $f: /"
done
done_testing
