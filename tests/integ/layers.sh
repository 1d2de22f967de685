#!/bin/sh
# The architecture of docs/ARCHITECTURE.md ("Layers"), checked on the
# sources and on the objects of this build: include layering, unique
# header names, no circle among modules, no function over 120 lines.
exec python3 "$top_srcdir/tests/integ/layers.py" "$top_srcdir" "$top_builddir"
