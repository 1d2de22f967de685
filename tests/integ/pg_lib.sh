# A throwaway PostgreSQL cluster for the tests (source after lib.sh and
# scratch): pg_start makes one in $tmp/pg with initdb, as an unprivileged
# user (nobody when run as root), on a random port of 127.0.0.1 with
# trust for that address only, fsync off (PG_OPTS: more -c settings);
# pg_db NAME creates a database and prints its postgresql:// URI; the
# cluster stops at exit. Without
# Debian's postgresql-15: missing (skips, or fails under CI).
PG_BIN=${PG_BIN:-/usr/lib/postgresql/15/bin}

pg_as() {
	if [ "$(id -u)" -eq 0 ]; then
		runuser -u nobody -- "$@"
	else
		"$@"
	fi
}

pg_start() {
	[ -x "$PG_BIN/initdb" ] && [ -x "$PG_BIN/pg_ctl" ] ||
	    missing "PostgreSQL 15 is not installed ($PG_BIN/initdb)"
	pg_dir=$tmp/pg
	mkdir -p "$pg_dir" && chmod 755 "$tmp" && chown "$(pg_owner)" "$pg_dir"
	pg_port=$(free_port)
	pg_as "$PG_BIN/initdb" -D "$pg_dir/data" -U lm -A trust --no-sync \
	    >"$pg_dir/initdb.log" 2>&1 ||
	    { cat "$pg_dir/initdb.log" >&2; missing "initdb failed"; }
	pg_as "$PG_BIN/pg_ctl" -D "$pg_dir/data" -l "$pg_dir/log" -w -t 30 \
	    -o "-p $pg_port -k $pg_dir -c listen_addresses=127.0.0.1 \
	    -c fsync=off -c max_connections=200 ${PG_OPTS:-}" start >/dev/null ||
	    { cat "$pg_dir/log" >&2; missing "pg_ctl start failed"; }
	trap 'pg_stop; for p in $pids; do kill -9 "$p" 2>/dev/null; done
	    rm -rf "$tmp"' EXIT
}

pg_owner() {
	if [ "$(id -u)" -eq 0 ]; then echo nobody; else id -un; fi
}

pg_stop() {
	[ -n "${pg_dir:-}" ] && [ -f "$pg_dir/data/postmaster.pid" ] &&
	    pg_as "$PG_BIN/pg_ctl" -D "$pg_dir/data" -m immediate -w stop \
	    >/dev/null 2>&1
	return 0
}

# pg_db NAME: a new empty database; its URI on stdout.
pg_db() {
	"$PG_BIN/createdb" -h 127.0.0.1 -p "$pg_port" -U lm "$1" >&2 || return 1
	echo "postgresql://lm@127.0.0.1:$pg_port/$1"
}
