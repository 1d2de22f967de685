#!/bin/sh
# Replay each fuzz target's seed corpus once (TAP): every parser must
# survive every seed, under ASan too; and a target that reports its
# verdicts (standalone.c: fuzz_valid) must accept at least one seed and
# reject at least one, since each such corpus holds both kinds: a
# parser that takes nothing, or everything, is broken even if it never
# crashes. Targets: $FUZZ_TARGETS.
. "$top_srcdir/tests/integ/lib.sh"
for t in $FUZZ_TARGETS; do
	"$top_builddir/tests/fuzz/fuzz_$t" "$top_srcdir/tests/fuzz/corpus/$t" \
	    >fuzz-$t.out 2>fuzz-$t.err
	rc=$?
	ok $rc "fuzz_$t replays its corpus"
	[ $rc -eq 0 ] || sed 's/^/# /' fuzz-$t.err | head -40
	last=$(tail -1 fuzz-$t.out)
	case $last in
	*": no verdicts")
		;;
	*" accepted, "*" rejected")
		set -- $(echo "$last" | tr -dc '0-9 ')
		[ "${2:-0}" -ge 1 ] && [ "${3:-0}" -ge 1 ]
		ok $? "fuzz_$t: $last (at least one of each)"
		;;
	*)
		ok 1 "fuzz_$t reports its inputs (got: $last)"
		;;
	esac
	rm -f fuzz-$t.out fuzz-$t.err
done
done_testing
