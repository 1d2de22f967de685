# A fleet of hosts in network namespaces for fleet.sh and
# bench/bench_fleet.sh (source after lib.sh and pg_lib.sh, with $tmp):
# netns_up makes h1..h4 ($H1..$H4) on one bridge in a namespace of its
# own, $net.1 to $net.4; netns_pg starts PostgreSQL on h1 ($net.1:5432,
# trusting the fleet) and creates database $1; netns_conf writes
# $tmp/lm.conf for it; netns_front starts gateway and wapd on h2,
# netns_render N renderd -w 1 on hN. Everything goes at exit.
pfx=lm$$
net=10.77.0
H1=${pfx}h1 H2=${pfx}h2 H3=${pfx}h3 H4=${pfx}h4

# Everything in a host's namespace, SIGKILLed: a host that dies.
host_kill() {
	for p in $(ip netns pids "$1" 2>/dev/null); do
		kill -9 "$p" 2>/dev/null
	done
}

netns_down() {
	for h in $H1 $H2 $H3 $H4; do host_kill "$h"; done
	for h in $H1 $H2 $H3 $H4 ${pfx}sw; do
		ip netns del "$h" 2>/dev/null
	done
	rm -rf "$tmp"
}

netns_up() {
	trap netns_down EXIT
	trap 'exit 1' INT TERM HUP
	ip netns add ${pfx}sw || return 1
	ip -n ${pfx}sw link add br0 type bridge &&
	    ip -n ${pfx}sw link set br0 up || return 1
	i=1
	for h in $H1 $H2 $H3 $H4; do
		ip netns add "$h" &&
		    ip link add ${pfx}a$i netns "$h" type veth peer name \
		    ${pfx}b$i netns ${pfx}sw &&
		    ip -n "$h" link set ${pfx}a$i name eth0 &&
		    ip -n "$h" addr add $net.$i/24 dev eth0 &&
		    ip -n "$h" link set eth0 up && ip -n "$h" link set lo up &&
		    ip -n ${pfx}sw link set ${pfx}b$i master br0 up || return 1
		i=$((i + 1))
	done
}

pg_ctl_h1() {
	ip netns exec "$H1" runuser -u nobody -- "$PG_BIN/pg_ctl" \
	    -D "$pg_dir/data" -l "$pg_dir/log" -w -t 30 -o "-p 5432 \
	    -k $pg_dir -c listen_addresses=$net.1 -c fsync=off \
	    -c max_connections=100" "$@" >/dev/null
}

netns_pg() {
	pg_dir=$tmp/pg
	mkdir -p "$pg_dir" && chmod 755 "$tmp" && chown nobody "$pg_dir"
	runuser -u nobody -- "$PG_BIN/initdb" -D "$pg_dir/data" -U lm \
	    -A trust --no-sync >"$pg_dir/initdb.log" 2>&1 || return 1
	echo "host all all $net.0/24 trust" >>"$pg_dir/data/pg_hba.conf"
	pg_ctl_h1 start &&
	    ip netns exec "$H2" "$PG_BIN/createdb" -h $net.1 -U lm "$1"
}

# q SQL [DB]: one query from h2.
q() {
	ip netns exec "$H2" psql -At -h $net.1 -U lm "${2:-fleet}" -c "$1"
}

# netns_conf DATABASE-URI: the fleet's livemail.conf, short leases.
netns_conf() {
	cat >"$tmp/lm.conf" <<CONF
database "$1"
render {
	lease 5s
	fps 10
}
wapd {
	listen $net.2:8080
}
limits {
	rate-limits no
}
CONF
}

netns_front() {
	ip netns exec "$H2" "$top_builddir/livemail-gateway" -d \
	    -f "$tmp/lm.conf" -D "$tmp/h2" -u http://$net.2:8080 \
	    -L $net.2:7070 -H $net.2:8081 -C 127.0.0.1:8082 \
	    2>"$tmp/gw.log" &
	ip netns exec "$H2" "$top_builddir/livemail-wapd" -d \
	    -f "$tmp/lm.conf" -D "$tmp/h2" -u http://$net.2:8080 \
	    2>"$tmp/wapd.log" &
	wait_log "$tmp/gw.log" "gateway listening" 20 &&
	    wait_log "$tmp/wapd.log" "wapd listening" 20
}

# netns_render N [WORKERS]: renderd on hN, its log in $tmp/rN.log.
netns_render() {
	eval "h=\$H$1"
	ip netns exec "$h" "$top_builddir/livemail-renderd" -d \
	    -f "$tmp/lm.conf" -D "$tmp/h$1" -w "${2:-1}" 2>"$tmp/r$1.log" &
	wait_log "$tmp/r$1.log" "worker-ready" 20
}
