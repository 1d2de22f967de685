#!/bin/sh
# livemail-gateway posting an MMS by MM1: see tests/integ/gateway_mm1.py.
. "$top_srcdir/tests/integ/lib.sh"
python3 "$top_srcdir/tests/integ/gateway_mm1.py"
