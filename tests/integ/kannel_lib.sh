# Sourced by the tests that stand Kannel up (kannel_sms.sh,
# gateway_kannel.sh): bearerbox and smsbox on loopback with fakesmsc as
# the carrier's SMSC; up URL-LINES starts them with an sms-service whose
# get-url or post-url is URL-LINES; mo FROM TO TYPE DATA injects an MO;
# count and wait_count read the logs. Skips without Kannel (fails in CI).
# The caller may add pids to $pids before sourcing ends; cleanup on exit.
SBIN=${KANNEL_SBIN:-/usr/sbin}
FAKESMSC=${KANNEL_FAKESMSC:-/usr/lib/kannel/test/fakesmsc}
[ -x "$SBIN/bearerbox" ] && [ -x "$SBIN/smsbox" ] ||
    missing "Kannel is not installed (apt-get install kannel)"
[ -x "$FAKESMSC" ] || missing "fakesmsc is not installed (kannel-extras)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-kannel.XXXXXX") || exit 1
pids=
cleanup() {
	# fakesmsc first, then smsbox, then bearerbox (it waits for smsbox).
	for p in $pids; do
		stop_pid "$p"
	done
	exec 3>&- 2>/dev/null
	[ -n "${LM_KEEP:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT

admin=$(free_port); box=$(free_port); sendsms=$(free_port)
carrier=$(free_port); inject=$(free_port); hook=$(free_port)
moq='from=%p&to=%P&text=%b&smsc=%i&coding=%c&charset=%C'

write_conf() {	# $1: the sms-service's url lines
	cat >"$tmp/kannel.conf" <<EOF
group = core
admin-port = $admin
admin-interface = 127.0.0.1
admin-password = "lmadmin"
admin-deny-ip = "*.*.*.*"
admin-allow-ip = "127.0.0.1"
smsbox-port = $box
smsbox-interface = 127.0.0.1
box-deny-ip = "*.*.*.*"
box-allow-ip = "127.0.0.1"
dlr-storage = internal
log-file = "$tmp/bearerbox.log"
log-level = 0
access-log = "$tmp/access.log"

group = smsc
smsc = fake
smsc-id = carrier
smsc-admin-id = carrier
port = $carrier
our-host = 127.0.0.1
connect-allow-ip = 127.0.0.1

group = smsc
smsc = fake
smsc-id = carrier
smsc-admin-id = mo-inject
port = $inject
our-host = 127.0.0.1
connect-allow-ip = 127.0.0.1
allowed-smsc-id = "nothing-goes-here"

group = smsbox
bearerbox-host = 127.0.0.1
bearerbox-port = $box
sendsms-port = $sendsms
sendsms-interface = 127.0.0.1
log-file = "$tmp/smsbox.log"
log-level = 0

group = sendsms-user
username = "lm"
password = "secret"
concatenation = true
max-messages = 10

group = sms-service
keyword = default
concatenation = true
max-messages = 10
omit-empty = true
accept-x-kannel-headers = true
$1
EOF
}

# start NAME CMD...: run in the background, logs in $tmp/NAME.out
start() {
	name=$1
	shift
	"$@" >"$tmp/$name.out" 2>&1 &
	pids="$! $pids"
}

# count FILE PATTERN: lines of FILE with PATTERN (0 for no file)
count() {
	c=$(grep -c "$2" "$1" 2>/dev/null)
	echo "${c:-0}"
}

# wait_count FILE PATTERN N: until FILE has more than N such lines
wait_count() {
	i=0
	while [ "$(count "$1" "$2")" -le "$3" ] && [ $i -lt 200 ]; do
		sleep 0.05
		i=$((i + 1))
	done
	[ $i -lt 200 ]
}

# mo FROM TO TYPE DATA: one MO through a fakesmsc of its own, until
# bearerbox has logged it
mo() {
	before=$(count "$tmp/access.log" "Receive SMS")
	"$FAKESMSC" -H 127.0.0.1 -r "$inject" -m 1 "$1 $2 $3 $4" \
	    >>"$tmp/inject.out" 2>&1 &
	mopid=$!
	wait_count "$tmp/access.log" "Receive SMS" "$before"
	kill -INT $mopid 2>/dev/null
	wait $mopid 2>/dev/null
}

up() {
	write_conf "$1"
	start bearerbox "$SBIN/bearerbox" "$tmp/kannel.conf"
	wait_log "$tmp/bearerbox.log" "Start-up done" 15 ||
	    { diag "$(tail -5 "$tmp/bearerbox.log")"; return 1; }
	start smsbox "$SBIN/smsbox" "$tmp/kannel.conf"
	wait_log "$tmp/smsbox.log" "Connected to bearerbox" 15 &&
	    wait_port "$sendsms" 15 ||
	    { diag "$(tail -5 "$tmp/smsbox.log")"; return 1; }
	start fakesmsc "$FAKESMSC" -H 127.0.0.1 -r "$carrier" -m 0 \
	    "0 0 text unused"
	wait_log "$tmp/bearerbox.log" "Client connected from <127.0.0.1>" 10
}

# kannel_again KEEP URL: stop every process of $pids but KEEP (the
# test's own peer), newest first as started, put the first run's logs
# aside as NAME-get.EXT, and start Kannel again with a post-url service
# to URL (with the sender): a test line.
kannel_again() {
	for p in $pids; do
		[ "$p" = "$1" ] && continue
		kill "$p" 2>/dev/null
		wait "$p" 2>/dev/null
	done
	pids=$1
	for f in fakesmsc.out access.log bearerbox.log smsbox.log; do
		[ -f "$tmp/$f" ] && mv "$tmp/$f" "$tmp/${f%.*}-get.${f##*.}"
	done
	up "post-url = \"$2\"
send-sender = true"
	ok $? "Kannel again with a post-url service"
}
