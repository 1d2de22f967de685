#!/bin/sh
# E-mail delivery (core/msg/mail.c, gateway/smtp.c) to Debian's aiosmtpd
# (tests/integ/smtp_server.py) on loopback, driven by
# tests/integ/smtp_send: the relay down (tempfail, naming the refusal)
# and the same message going out once it is back; the message read back
# by Python's email package (tests/integ/smtp_check.py); a 550 on RCPT
# (permfail); a relay slower than the timeout (tempfail); a relay that
# refuses EHLO (HELO). Needs python3-aiosmtpd: skip without it, fail
# in CI.
. "$top_srcdir/tests/integ/lib.sh"

python3 -c 'import aiosmtpd.controller' 2>/dev/null ||
    missing "aiosmtpd is not installed (apt-get install python3-aiosmtpd)"

send="$top_builddir/tests/integ/smtp_send"
# lib.sh's python3 is a shell function: a background job of it would
# leave $! naming the subshell, and the relay would outlive the test.
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-smtp.XXXXXX") || exit 1
spool=$tmp/spool
server=
driver=
cleanup() {
	for p in $driver $server; do
		stop_pid "$p" 20
	done
	[ -n "${LM_KEEP:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT

port=$(free_port)
helo_port=$(free_port)
subject=$(printf 'Gr\303\274\303\237e von Bob \360\237\230\200')
link='https://lm.example.org/m/4f2a?k=1&v=2'

# The relay is down: the first attempt fails for now, then the same
# message is tried every 200 ms (the delivery queue's job) ...
"$send" -r 50 -t 2000 127.0.0.1 "$port" alice@example.net \
    "$tmp/sent.gif" >"$tmp/retry.out" 2>"$tmp/retry.err" &
driver=$!
wait_log "$tmp/retry.out" "^attempt=1 " 5
ok $? "relay down: the first attempt returns"
first=$(sed -n 1p "$tmp/retry.out")
diag "$first"
case $first in
*"result=tempfail code=0 "*"reply=connect: Connection refused") r=0 ;;
*) r=1 ;;
esac
ok $r "relay down: tempfail, \"connect: Connection refused\""

# ... until the relay is back.
mkdir -p "$spool"
"$py" "$top_srcdir/tests/integ/smtp_server.py" "$port" "$spool" \
    "$helo_port" >"$tmp/server.out" 2>&1 &
server=$!
wait_log "$tmp/server.out" "^ready" 10 && wait_port "$port" 5
ok $? "aiosmtpd listens on 127.0.0.1:$port"
wait "$driver"
rc=$?
driver=
last=$(tail -1 "$tmp/retry.out")
diag "$last" "attempts: $(wc -l <"$tmp/retry.out")"
case $last in
*"result=ok code=250 "*"queued as 1") r=0 ;;
*) r=1 ;;
esac
[ "$rc" -eq 0 ] || r=1
ok $r "relay back: the same message goes out (250)"
[ "$(wc -l <"$tmp/retry.out")" -ge 2 ] && [ -f "$spool/1.eml" ] &&
    [ ! -f "$spool/2.eml" ]
ok $? "after several attempts, exactly one copy arrives"
grep -q '"SIZE=' "$spool/1.json" 2>/dev/null
ok $? "ESMTP: MAIL FROM carried SIZE="

if [ -f "$spool/1.eml" ]; then
	python3 "$top_srcdir/tests/integ/smtp_check.py" "$spool/1.eml" \
	    "$spool/1.json" "$tmp/sent.gif" "$link" "$subject" \
	    alice@example.net >"$tmp/check.out" 2>&1
	[ -s "$tmp/check.out" ] || echo "1 smtp_check.py printed nothing" \
	    >"$tmp/check.out"
	while read -r rc what; do
		case $rc in
		0|1) ok "$rc" "email package: $what" ;;
		*) diag "$rc $what"; ok 1 "smtp_check.py ran" ;;
		esac
	done <"$tmp/check.out"
fi

# sent RC PATTERN NAME ARGS...: smtp_send ARGS exits RC and prints what
# the shell PATTERN matches (kept in $out; * is the only wildcard used).
sent() {
	rcwant=$1 pat=$2 name=$3
	shift 3
	out=$("$send" "$@")
	rc=$?
	diag "$out"
	case $out in
	$pat) r=0 ;;
	*) r=1 ;;
	esac
	[ "$rc" -eq "$rcwant" ] || r=1
	ok $r "$name"
}

# A 550 on RCPT: permanent.
want='*result=permfail code=550 *reply=550 5.1.1 <refuse@example.net>:*'
sent 2 "$want" "550 on RCPT: permfail with the relay's words" \
    127.0.0.1 "$port" refuse@example.net "$tmp/g2.gif"
[ ! -f "$spool/2.eml" ]
ok $? "  and nothing was delivered"

# A relay slower than our timeout: temporary.
want='*result=tempfail code=0 *reply=timeout: no reply to RCPT TO within'
sent 1 "$want 300 ms" "slow relay: tempfail after the 300 ms timeout" \
    -t 300 127.0.0.1 "$port" slow@example.net "$tmp/g3.gif"
ms=$(printf '%s\n' "$out" | sed -n 's/.* ms=\([0-9]*\) .*/\1/p')
[ -n "$ms" ] && [ "$ms" -ge 250 ] && [ "$ms" -lt 1500 ]
ok $? "  in ${ms:-?} ms"

# A relay that answers EHLO with 502: HELO, no SIZE.
out=$("$send" 127.0.0.1 "$helo_port" bob@example.net "$tmp/g4.gif")
rc=$?
diag "$out"
[ "$rc" -eq 0 ] && [ -f "$spool/2.json" ] &&
    grep -q '"relay": "helo"' "$spool/2.json" &&
    grep -q '"helo": "gw.livemail.test"' "$spool/2.json" &&
    grep -q '"mail_options": \[\]' "$spool/2.json"
ok $? "EHLO refused: HELO gw.livemail.test, MAIL without SIZE"
if [ -f "$spool/2.eml" ]; then
	python3 "$top_srcdir/tests/integ/smtp_check.py" "$spool/2.eml" \
	    "$spool/2.json" "$tmp/g4.gif" "$link" "$subject" \
	    bob@example.net >"$tmp/check2.out" 2>&1
	grep -q '^1 ' "$tmp/check2.out"
	[ $? -ne 0 ] && [ -s "$tmp/check2.out" ]
	ok $? "  that message passes the same checks"
	grep '^1 ' "$tmp/check2.out" | sed 's/^/# /'
fi

kill "$server" 2>/dev/null
done_testing
