# Sourced, after lib.sh, by the tests that open livemail-wapd's pages in
# Debian's headless Chromium driven by npm playwright-core (web_chromium,
# web_look, web_player, web_fallback); their browser's part imports
# chromium_lib.mjs. Missing chromium, node or the package: skip, but
# fail in CI.
#
# chromium_start NAME: $tmp (lm-NAME.XXXXXX), removed at exit with what
#   still runs of ours; $P a free port, $D the data folder, $tmp/lm.conf
#   (wapd on $P, no rate limits), $tmp/profile for the browser.
# chromium_renderd: livemail-renderd -w 1 on $D ($rpid), until ready.
# chromium_wapd [FLAG...]: livemail-wapd on $P ($wpid), its log wapd.log.
# chromium_ready TOKEN: wait (60 s) until the message is ready.
# chromium_node SCRIPT: run the browser's part with BASE and PROFILE;
#   its TAP lines go on from $n; then "the browser's script ran to its
#   end".
# chromium_stop: SIGTERM both daemons, each must stop cleanly.
# chromium_logs W R: after a failure, the last W lines of wapd's log and
#   R of renderd's.
. "$top_srcdir/tests/integ/node_lib.sh"

chromium_start() {
	CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
	[ -x "$CHROMIUM" ] || missing "no $CHROMIUM (apt-get install chromium)"
	node_modules_for playwright-core
	export CHROMIUM
	: "${LM_DATADIR:=$top_srcdir/data}"
	: "${LIVEMAIL_WML_DIR:=$top_srcdir/wml}"
	export LM_DATADIR LIVEMAIL_WML_DIR
	LM="$top_builddir/livemail"
	tmp=$(mktemp -d "/tmp/lm-$1.XXXXXX") || exit 1
	wpid="" rpid="" npid=""
	trap chromium_cleanup EXIT
	P=$(free_port)
	D="$tmp/d"
	mkdir -p "$D" "$tmp/profile"
	cat >"$tmp/lm.conf" <<CONF
wapd {
	listen 127.0.0.1:$P
}
limits {
	rate-limits no
}
CONF
}

# On the way out after a failure only: what is still running is ours,
# and the browser and renderd's workers are found by this run's folder.
chromium_cleanup() {
	for p in $npid $wpid $rpid; do kill -9 "$p" 2>/dev/null; done
	[ -n "$rpid" ] && pkill -9 -f "livemail-renderd.*$tmp" 2>/dev/null
	[ -n "$npid" ] && pkill -9 -f "chromium.*$tmp/profile" 2>/dev/null
	rm -rf "$tmp"
}

# renderd before wapd when both would make a new store: two processes
# creating one at once may both run its first migration (store_migrate
# reads user_version outside its transaction).
chromium_renderd() {
	"$top_builddir/livemail-renderd" -d -f "$tmp/lm.conf" -D "$D" -w 1 \
	    2>"$tmp/renderd.log" &
	rpid=$!
	wait_log "$tmp/renderd.log" "renderd ready" 10
}

chromium_wapd() {
	"$top_builddir/livemail-wapd" -d "$@" -f "$tmp/lm.conf" -D "$D" \
	    -u "http://127.0.0.1:$P" 2>"$tmp/wapd.log" &
	wpid=$!
	wait_port "$P" 10
}

chromium_ready() {
	i=0
	while ! "$LM" -D "$D" status "$1" 2>/dev/null | grep -q "^ready "; do
		i=$((i + 1))
		[ $i -gt 600 ] && break
		sleep 0.1
	done
	"$LM" -D "$D" status "$1" | grep -q "^ready "
}

chromium_node() {
	export BASE="http://127.0.0.1:$P" PROFILE="$tmp/profile"
	export TAP_COUNT="$tmp/count" TAP_START="$n"
	node "$1" &
	npid=$!
	wait "$npid"
	rc=$?
	npid=""
	n=$(cat "$tmp/count" 2>/dev/null || echo "$n")
	[ "$rc" -eq 0 ] || failures=$((failures + 1))
	[ "$rc" -le 1 ]
	ok $? "the browser's script ran to its end (exit $rc)"
}

chromium_stop() {
	for p in $wpid $rpid; do kill -TERM "$p"; done
	wait "$wpid"
	ok $? "wapd stops cleanly"
	wait "$rpid"
	ok $? "renderd stops cleanly"
	wpid="" rpid=""
}

chromium_logs() {
	[ "${failures:-0}" -ne 0 ] || return 0
	tail -"$1" "$tmp/wapd.log" | sed 's/^/# wapd: /'
	tail -"$2" "$tmp/renderd.log" | sed 's/^/# renderd: /'
}
