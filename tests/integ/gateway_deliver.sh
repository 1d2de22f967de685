#!/bin/sh
# livemail-gateway delivering by e-mail and MM7: see
# tests/integ/gateway_deliver.py.
. "$top_srcdir/tests/integ/lib.sh"
python3 "$top_srcdir/tests/integ/gateway_deliver.py"
