#!/bin/sh
# livemail-gateway -S against the npm smpp SMSC: see
# tests/integ/gateway_smpp.py. The package comes as for smpp_npm.sh.
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/node_lib.sh"
node_modules_for smpp
python3 "$top_srcdir/tests/integ/gateway_smpp.py"
