#!/bin/sh
# The store's unit tests on the PostgreSQL back end: each against a new
# database of a throwaway cluster (pg_lib.sh), their TAP lines passed
# on with the test's name; a test's own exit status counts too.
set -u
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/pg_lib.sh"
scratch store-pg
pg_start
for t in t_store t_store_carrier t_store_limit t_store_login t_store_wapd \
    t_store_kill; do
	uri=$(pg_db "$t") || { ok 1 "$t: createdb"; continue; }
	LM_TEST_DATABASE=$uri "$top_builddir/tests/unit/$t" \
	    >"$tmp/$t.out" 2>&1
	rc=$?
	total=$(grep -c '^ok ' "$tmp/$t.out")
	bad=$(grep -c '^not ok ' "$tmp/$t.out")
	grep '^not ok \|^# ' "$tmp/$t.out" | head -20 | sed "s/^/# $t: /"
	ok $((rc + bad)) "$t on PostgreSQL: $total passed, $bad failed"
	[ "$total" -gt 10 ]
	ok $? "$t on PostgreSQL ran its checks ($total)"
done

# The integration tests of renderd, the line protocol and wapd on
# PostgreSQL (LM_TEST_DATABASE; the Python ones look in through db_lib).
for t in renderd.sh linep_tcp.sh linep_http.sh linep_render.sh \
    wapd_http.sh; do
	LM_TEST_DATABASE=$(pg_db "i_${t%.sh}") sh "$top_srcdir/tests/integ/$t" \
	    >"$tmp/$t.out" 2>&1
	rc=$?
	total=$(grep -c '^ok ' "$tmp/$t.out")
	bad=$(grep -c '^not ok ' "$tmp/$t.out")
	grep '^not ok ' "$tmp/$t.out" | head -10 | sed "s/^/# $t: /"
	ok $((rc + bad)) "$t on PostgreSQL: $total passed, $bad failed"
	[ "$total" -gt 10 ]
	ok $? "$t on PostgreSQL ran its checks ($total)"
done

# One message end to end on PostgreSQL: the CLI accepts it, renderd
# renders it, wapd serves its GIF from the database; no SQLite file.
B=$top_builddir
LM="$B/livemail"
P="$top_srcdir/tests/data/photo"
D="$tmp/d"
uri=$(pg_db e2e)
wp=$(free_port)
printf 'database "%s"\nrender {\n\tlease 5s\n}\nwapd {\n\tlisten 127.0.0.1:%s\n}\n' \
    "$uri" "$wp" >"$tmp/lm.conf"
"$LM" -f "$tmp/lm.conf" -D "$D" user add --msisdn +385911234567 \
    --pin 4321 >/dev/null
id=$("$LM" -f "$tmp/lm.conf" -D "$D" character add --owner +385911234567 \
    --name Eileen --photo "$P/astronaut-256.jpg" \
    --mask "$P/astronaut-256.mask" --public)
ok $? "character add on PostgreSQL"
tok=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 \
    --character "$id" --to +385917654321 --text "Peter bought a big map")
ok $? "send on PostgreSQL ($tok)"
"$B/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 2>"$tmp/rd.log" &
rpid=$!
pids="$pids $rpid"
"$B/livemail-wapd" -d -f "$tmp/lm.conf" -D "$D" -u http://lm.test:99 \
    2>"$tmp/wapd.log" &
wpid=$!
pids="$pids $wpid"
i=0
while [ $i -lt 600 ]; do
	"$LM" -f "$tmp/lm.conf" -D "$D" status "$tok" 2>/dev/null |
	    grep -q '^ready ' && break
	sleep 0.1
	i=$((i + 1))
done
"$LM" -f "$tmp/lm.conf" -D "$D" status "$tok" | grep -q '^ready '
ok $? "renderd renders it from PostgreSQL ($((i / 10)) s)"
wait_port "$wp" 10
code=$(curl -s -o "$tmp/m.gif" -w '%{http_code}' \
    "http://127.0.0.1:$wp/m/$tok.gif")
[ "$code" = 200 ] && [ "$(head -c 6 "$tmp/m.gif")" = GIF89a ]
ok $? "wapd serves its GIF from PostgreSQL (HTTP $code)"
nm=$(psql -At -h 127.0.0.1 -p "$pg_port" -U lm e2e -c \
    "SELECT count(*) FROM media WHERE message IS NOT NULL")
[ "${nm:-0}" -gt 0 ] && [ ! -e "$D/livemail.db" ]
ok $? "the media are in PostgreSQL ($nm), no SQLite file in the data folder"
"$LM" -f "$tmp/lm.conf" -D "$D" db check >"$tmp/check" 2>&1
ok $? "livemail db check on PostgreSQL: $(head -1 "$tmp/check")"
# PostgreSQL restarts under them: renderd's worker connects again.
pg_as "$PG_BIN/pg_ctl" -D "$pg_dir/data" -m fast -w restart >/dev/null 2>&1
ok $? "PostgreSQL restarted"
tok2=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 \
    --character "$id" --to +385917654321 --text "Mama made apple pie")
i=0
while [ $i -lt 600 ]; do
	"$LM" -f "$tmp/lm.conf" -D "$D" status "$tok2" 2>/dev/null |
	    grep -q '^ready ' && break
	sleep 0.1
	i=$((i + 1))
done
"$LM" -f "$tmp/lm.conf" -D "$D" status "$tok2" | grep -q '^ready '
ok $? "after the restart renderd reconnects and renders the next one"
na=$(psql -At -h 127.0.0.1 -p "$pg_port" -U lm e2e -c \
    "SELECT count(*) FROM pg_stat_activity WHERE application_name =
    'livemail-renderd' AND query = 'LISTEN lm_job'")
[ "${na:-0}" -ge 1 ]
ok $? "renderd LISTENs for jobs under its own application_name ($na)"
# SIGTERM: renderd stops its workers (a SIGKILL would leave them).
kill -TERM "$rpid" "$wpid"
wait "$rpid"
ok $? "renderd stops on SIGTERM"
wait "$wpid"
# Moving up: an embedded store, media included, copied onto PostgreSQL.
E="$tmp/e"
"$LM" -D "$E" user add --msisdn +385911234568 --pin 4321 >/dev/null
cid=$("$LM" -D "$E" character add --owner +385911234568 --name Ana \
    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" --public)
etok=$("$LM" -D "$E" send --from +385911234568 --character "$cid" \
    --to +385917654322 --text "Mama made apple pie")
"$LM" -D "$E" db copy --to "$(pg_db moved)" >"$tmp/copy" 2>&1
rc=$?
grep -q '^sqlite: ok' "$tmp/copy" && grep -q '^postgresql: ok' "$tmp/copy"
ok $((rc + $?)) "db copy --to postgresql://: both stores check ok"
sed 's/^/# /' "$tmp/copy"
q() { psql -At -h 127.0.0.1 -p "$pg_port" -U lm moved -c "$1"; }
lite() { sqlite3 "$E/livemail.db" "$1"; }
s1="SELECT count(*), coalesce(sum(length(bytes)), 0) FROM media"
[ "$(q "$s1")" = "$(lite "$s1" | tr , '|')" ] &&
    [ "$(q "SELECT token FROM message")" = "$etok" ] &&
    [ "$(q "SELECT count(*) FROM job")" = 1 ]
ok $? "the media ($(q "$s1")), the message and its job came over"
printf 'database "postgresql://lm@127.0.0.1:%s/moved"\n' "$pg_port" \
    >"$tmp/moved.conf"
"$LM" -f "$tmp/moved.conf" -D "$E" status "$etok" | grep -q '^queued '
ok $? "the moved store serves the CLI: the message waits queued"
"$LM" -D "$E" db copy --to "postgresql://lm@127.0.0.1:$pg_port/moved" \
    2>"$tmp/copy2"
[ $? -ne 0 ] && grep -q 'not empty' "$tmp/copy2"
ok $? "a second copy onto a store in use is refused"
# The wake-up bench runs (bench/bench_notify), so it never rots.
"$B/bench/bench_notify" -n 5 "$(pg_db bench)" >"$tmp/bn" 2>&1 &&
    grep -q '^wake-up after COMMIT: median [0-9.]* ms' "$tmp/bn"
ok $? "bench_notify: $(grep '^wake-up' "$tmp/bn")"
[ -s "$tmp/rd.log" ] && grep 'warn\|fail' "$tmp/rd.log" | head -5 | sed 's/^/# /'
done_testing
