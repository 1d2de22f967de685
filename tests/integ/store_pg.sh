#!/bin/sh
# The store's unit tests on the PostgreSQL back end: each against a new
# database of a throwaway cluster (pg_lib.sh), their TAP lines passed
# on with the test's name; a test's own exit status counts too.
set -u
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/pg_lib.sh"
scratch store-pg
pg_start
for t in t_store t_store_carrier t_store_limit t_store_login t_store_wapd; do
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
done_testing
