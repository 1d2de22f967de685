#!/bin/sh
# livemail-renderd: accepted messages render without loss whether renderd
# runs at submit time or starts later; a job child or a whole worker
# killed with SIGKILL mid-job is retried and the message still arrives; a
# message that cannot render fails with a reason the user sees.
. "$top_srcdir/tests/integ/lib.sh"
B=$top_builddir
LM="$B/livemail"
tmp=$(mktemp -d /tmp/lm-renderd.XXXXXX) || exit 1
pids=""
cleanup() {
	for p in $pids; do kill -9 "$p" 2>/dev/null; done
	pkill -9 -f "livemail-renderd.*$tmp" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT
D="$tmp/d"
printf 'render {\n\tlease 5s\n\tmax-attempts 3\n}\n' >"$tmp/lm.conf"
# LM_TEST_DATABASE (tests/integ/store_pg.sh): the same on that store.
[ -n "${LM_TEST_DATABASE:-}" ] &&
    printf 'database "%s"\n' "$LM_TEST_DATABASE" >>"$tmp/lm.conf"
P="$top_srcdir/tests/data/photo"

"$LM" -f "$tmp/lm.conf" -D "$D" user add --msisdn +385911234567 --pin 4321 >/dev/null
id=$("$LM" -f "$tmp/lm.conf" -D "$D" character add --owner +385911234567 --name Eileen \
    --photo "$P/astronaut-256.jpg" --mask "$P/astronaut-256.mask" --public)
ok $? "character add adapts the face"
[ -f "$D/characters/$id/character.lmm" ] && [ -f "$D/characters/$id/face.glb" ]
ok $? "the character folder is in the data folder"
"$LM" -f "$tmp/lm.conf" -D "$D" character add --owner +385911234567 --name Bad \
    --photo "$P/not-an-image.txt" --mask "$P/astronaut-256.mask" 2>"$tmp/err"
rc=$?
grep -q "not-an-image.txt" "$tmp/err"
ok $(( rc != 2 || $? )) "character add refuses a bad photo, naming it"
[ "$("$LM" -f "$tmp/lm.conf" -D "$D" character list | sed 1d | wc -l)" = 1 ]
ok $? "a refused character leaves nothing behind"
"$LM" -f "$tmp/lm.conf" -D "$D" character list >"$tmp/list"
[ "$(sed -n 1p "$tmp/list")" = "$(printf 'ID\tOWNER\tVISIBILITY\tNAME')" ]
ok $? "character list starts with a header line"
grep -q "^$id	+385911234567	" "$tmp/list"
ok $? "character list names the owner by MSISDN, as character add takes it"

# Accepted before renderd runs: nothing is lost.
t1=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "Peter bought a big map")
t2=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --to +385917654321 --text "Mama made apple pie")
"$LM" -f "$tmp/lm.conf" -D "$D" status "$t1" | grep -q "^queued 0 "
ok $? "a message waits queued while no renderd runs"
"$LM" -f "$tmp/lm.conf" -D "$D" status "$t1" | grep -q " delivery=link:waiting$"
ok $? "send without --to makes a link delivery, waiting while queued"

wait_state() {	# token state seconds
	i=0
	while [ $i -lt $(( $3 * 10 )) ]; do
		"$LM" -f "$tmp/lm.conf" -D "$D" status "$1" 2>/dev/null | grep -q "^$2 " && return 0
		sleep 0.1
		i=$((i + 1))
	done
	"$LM" -f "$tmp/lm.conf" -D "$D" status "$1" | sed 's/^/# /'
	return 1
}

"$B/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 2 2>"$tmp/rd.log" &
rpid=$!
pids="$pids $rpid"
wait_state "$t1" ready 30 && wait_state "$t2" ready 30
ok $? "renderd started later renders what was queued"
# bench/bench_render_pool reads these times.
grep -q "job-1 render done secs=[0-9.]* setup=.* cpu=[0-9.]* runq=" \
    "$tmp/rd.log"
ok $? "the done line says where the job's time went"
"$LM" -f "$tmp/lm.conf" -D "$D" status "$t2" | grep -q "delivery=sms:"
ok $? "status shows the delivery"
"$LM" -f "$tmp/lm.conf" -D "$D" status "$t1" | grep -q " delivery=link:sent$"
ok $? "a link-only delivery is sent once its message is ready"
"$LM" -f "$tmp/lm.conf" -D "$D" db check >/dev/null
ok $? "store sound after rendering"

# A job child killed mid-job: the attempt fails and is retried.
long="This message is long enough that the render takes a moment, so that the test can kill the process that renders it in the middle of its work."
t3=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "$long")
wait_log "$tmp/rd.log" "job-3 render started child=" 20
child=$(sed -n 's/.*job-3 render started child=\([0-9]*\).*/\1/p' "$tmp/rd.log" | head -1)
kill -9 "$child" 2>/dev/null
ok $? "killed the job's child ($child) mid-job"
wait_state "$t3" ready 60
ok $? "the message still arrives"
grep -q "job-3 render failed attempt=1 reason=\"render worker crashed (signal 9)\"" "$tmp/rd.log"
ok $? "the crash was recorded as one failed attempt"

# A whole worker killed mid-job: its job is requeued at once.
t4=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "$long again")
wait_log "$tmp/rd.log" "job-4 render claimed worker=" 20
w=$(sed -n 's/.*job-4 render claimed worker=w[0-9]*-\([0-9]*\).*/\1/p' "$tmp/rd.log" | head -1)
pkill -9 -P "$w" 2>/dev/null
kill -9 "$w"
ok $? "killed the worker ($w) that held the job"
wait_state "$t4" ready 60
ok $? "the message still arrives after its worker died"
grep -q "renderd requeued jobs=1" "$tmp/rd.log"
ok $? "the supervisor requeued the dead worker's job"

# A GIF over 1 MB (about 50 s of speech) is rendered, with a warning;
# the short ones before it were not warned about.
! grep -q "large-output" "$tmp/rd.log"
ok $? "no large-output warning for short messages"
big=$(python3 -c "print(('Happy birthday to you, my friend. ' * 30)[:990])")
tb=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "$big")
wait_state "$tb" ready 90 &&
    grep -q "job-[0-9]* render large-output kind=gif bytes=[0-9]* limit=1048576" \
    "$tmp/rd.log"
ok $? "a GIF over 1 MB is logged as large for its use"

# A message that cannot render fails with a reason.
mv "$D/characters/$id/character.lmm" "$D/characters/$id/character.lmm.off"
t5=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "Nobody will see this")
wait_state "$t5" failed 30
ok $? "a message whose character is broken fails"
"$LM" -f "$tmp/lm.conf" -D "$D" status "$t5" | grep -q 'reason="the character cannot be loaded"'
ok $? "with a reason the user sees"
mv "$D/characters/$id/character.lmm.off" "$D/characters/$id/character.lmm"

kill -TERM "$rpid"
wait "$rpid"
ok $? "SIGTERM stops renderd after its workers"

# Stopped right after a job, while the other worker is idle (sleeping
# until that job's lease would run out, or in its claim): each of five
# stops takes well under the 5 s lease. A SIGTERM that came while the
# idle worker was claiming once went unseen until the lease ran out.
slow=0
for k in 1 2 3 4 5; do
	tn=$("$LM" -f "$tmp/lm.conf" -D "$D" send --from +385911234567 --character "$id" --text "Stop number $k")
	"$B/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 2 2>>"$tmp/rd.log" &
	rpid=$!
	pids="$pids $rpid"
	wait_state "$tn" ready 30 || slow=$((slow + 1))
	t0=$(date +%s%N)
	kill -TERM "$rpid"
	wait "$rpid"
	ms=$(( ($(date +%s%N) - t0) / 1000000 ))
	[ "$ms" -lt 3000 ] || { diag "stop $k took $ms ms"; slow=$((slow + 1)); }
done
[ "$slow" = 0 ]
ok $? "five stops just after a job each end within 3 s (lease 5 s)"
! pgrep -f "livemail-renderd.*$tmp" >/dev/null
ok $? "no worker is left behind"
"$LM" -f "$tmp/lm.conf" -D "$D" db check >/dev/null
ok $? "store sound at the end"

done_testing
