# Shared helpers for the shell tests (TAP). Source it; needs $top_builddir.

# Debian's python3 starts in 50 ms; a pyenv shim on PATH can take 1.5 s.
if [ -x /usr/bin/python3 ]; then
	python3() { /usr/bin/python3 "$@"; }
fi
n=0
failures=0
ok() {
	tap_line "$1" "$2" || failures=$((failures + 1))
}
# todo STATUS NAME WHY: a known defect: "not ok" is an expected failure,
# "ok" an unexpected pass, which fails the suite until the TODO goes.
todo() {
	tap_line "$1" "$2 # TODO $3"
	return 0
}
# One TAP line, numbered; false when STATUS is not 0.
tap_line() {
	n=$((n + 1))
	if [ "$1" -eq 0 ]; then
		echo "ok $n - $2"
	else
		echo "not ok $n - $2"
		return 1
	fi
}
diag() {
	printf '%s\n' "$@" | sed 's/^/# /'
}
# missing REASON: a tool or peer the test needs is not there, or the
# product under test did not start: skip the whole test with the reason,
# but under CI (CI set non-empty), where scripts/deps-test.txt installed
# every peer, a failure. Call it before any other TAP line.
missing() {
	if [ -n "${CI:-}" ]; then
		echo "not ok 1 - $1"
		echo "1..1"
		exit 1
	fi
	echo "1..0 # SKIP $1"
	exit 0
}
# missing_check REASON: the same for one check of many: "ok # SKIP"
# outside CI, "not ok" under CI; the test goes on.
missing_check() {
	if [ -n "${CI:-}" ]; then
		ok 1 "$1"
	else
		n=$((n + 1))
		echo "ok $n # SKIP $1"
	fi
}

# scratch NAME: $tmp, a fresh folder removed at exit, when every process
# in $pids (the test adds its daemons) is killed too.
scratch() {
	tmp=$(mktemp -d "${TMPDIR:-/tmp}/lm-$1.XXXXXX") || exit 1
	pids=""
	trap 'for p in $pids; do kill -9 "$p" 2>/dev/null; done
	    rm -rf "$tmp"' EXIT
}

done_testing() {
	echo "1..$n"
	[ "$failures" -eq 0 ]
}
# A free TCP port on 127.0.0.1 (the kernel picks one; a small race).
# A port below the kernel's ephemeral range (32768-60999 on Linux), so
# no other test's outgoing connection can take it between our pick and
# the server's bind (Kannel's fake SMSC binds 0.0.0.0 without
# SO_REUSEADDR); checked free on every address.
free_port() {
	python3 -c '
import random, socket
for _ in range(200):
    p = random.randint(20000, 32767)
    s = socket.socket()
    try:
        s.bind(("0.0.0.0", p))
    except OSError:
        continue
    finally:
        s.close()
    print(p)
    break
else:
    raise SystemExit("no free port in 20000-32767")
'
}
# Wait until something listens on 127.0.0.1:$1 (at most $2 seconds);
# wait_closed: until nothing does any more.
wait_port() {
	port_wait open "$@"
}
wait_closed() {
	port_wait closed "$@"
}
port_wait() {
	python3 - "$1" "$2" "${3:-10}" <<'PY'
import socket, sys, time
want, port, limit = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
end = time.time() + limit
while time.time() < end:
    try:
        socket.create_connection(("127.0.0.1", port), 0.2).close()
        if want == "open":
            sys.exit(0)
    except OSError:
        if want == "closed":
            sys.exit(0)
    time.sleep(0.05)
sys.exit(1)
PY
}
# Stop process $1: SIGTERM, up to $2 tenths of a second (40) for it to
# go, then SIGKILL; reaped when it is our child.
stop_pid() {
	[ -n "$1" ] || return 0
	kill "$1" 2>/dev/null
	i=0
	while kill -0 "$1" 2>/dev/null && [ $i -lt "${2:-40}" ]; do
		sleep 0.1
		i=$((i + 1))
	done
	kill -9 "$1" 2>/dev/null
	wait "$1" 2>/dev/null
	return 0
}
# Wait until file $1 contains $2 (at most $3 seconds).
wait_log() {
	i=0
	while [ $i -lt $(( ${3:-10} * 20 )) ]; do
		grep -q "$2" "$1" 2>/dev/null && return 0
		sleep 0.05
		i=$((i + 1))
	done
	return 1
}
# Send lines to a line-protocol port and print what comes back; the
# text takes backslash escapes (\r\n).
line_chat() {
	python3 - "$1" "$2" <<'PY'
import socket, sys
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])), 5)
s.settimeout(5)
s.sendall(sys.argv[2].encode().decode("unicode_escape").encode("latin-1"))
data = b""
try:
    while True:
        b = s.recv(65536)
        if not b:
            break
        data += b
except socket.timeout:
    pass
sys.stdout.write(data.decode("utf-8", "replace"))
PY
}
