#!/bin/sh
# The SMPP ESME (gateway/smpp.c) against npm smpp 0.5.1 as the SMSC
# (tests/integ/smsc.mjs, pinned in tests/package.json): binds, submits,
# receipts, MOs, and the faults: a link dropped with submits in flight,
# ESME_RTHROTTLED, bad PDUs. The driver tests/integ/smpp_esme prints the
# TAP. The package is installed with `npm ci` in tests/ when missing (in
# the build tree when the source tree is read-only). Missing node/npm:
# skip, but fail in CI.
. "$top_srcdir/tests/integ/lib.sh"

. "$top_srcdir/tests/integ/node_lib.sh"
node_modules_for smpp
exec "$top_builddir/tests/integ/smpp_esme" node \
    "$top_srcdir/tests/integ/smsc.mjs"
