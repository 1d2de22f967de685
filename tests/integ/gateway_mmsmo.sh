#!/bin/sh
# Characters from phones' MMS: the MMSC's MM7 DeliverReq to
# livemail-gateway's /mm7 and the SMS reply through the npm smpp SMSC;
# see tests/integ/gateway_mmsmo.py. The package comes as for smpp_npm.sh.
. "$top_srcdir/tests/integ/lib.sh"
. "$top_srcdir/tests/integ/node_lib.sh"
node_modules_for smpp
python3 "$top_srcdir/tests/integ/gateway_mmsmo.py"
