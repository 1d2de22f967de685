# MO-to-reply latency of livemail-gateway -S against the npm smpp SMSC
# (tests/integ/smsc.mjs): for each MO, the time until the gateway's
# deliver_sm_resp (the MO is committed) and until the reply's submit_sm
# arrives, one MO at a time, then MOs a second with 50 in flight. The
# baseline, measured in the same run on the same disk, is the floor of
# "durable before the SMSC hears OK": one SQLite insert committed with
# WAL and synchronous=FULL, as the store commits.
# Run from the build folder:
#   LM_NODE_DIR=$top_srcdir/tests top_srcdir=... top_builddir=. \
#       python3 $top_srcdir/bench/bench_carrier.py [N]
import os
import sqlite3
import statistics
import sys
import time

here = os.path.join(os.environ.get("top_srcdir", "."), "tests", "integ")
sys.path.insert(0, here)
from linep_lib import Gateway  # noqa
from carrier_lib import Smsc  # noqa

N = int(sys.argv[1]) if len(sys.argv) > 1 else 200


def pct(v, p):
    v = sorted(v)
    return v[min(len(v) - 1, int(len(v) * p))]


smsc = Smsc("--no-dlr")
gw = Gateway(users=1, limits="rate-limits no",
             args=["-S", "smpp://bench:pw@127.0.0.1:%d?source=12345" %
                   smsc.port])
if not gw.up or smsc.wait(lambda e: e["event"] == "bind", 10) is None:
    print("bench_carrier: the gateway did not come up")
    sys.exit(1)
time.sleep(0.3)

base = []
bdb = sqlite3.connect(os.path.join(gw.tmp, "baseline.db"),
                      isolation_level=None)
bdb.execute("PRAGMA journal_mode = WAL")
bdb.execute("PRAGMA synchronous = FULL")
bdb.execute("CREATE TABLE t (id INTEGER PRIMARY KEY, v TEXT)")
for i in range(50):
    t0 = time.perf_counter()
    bdb.execute("BEGIN IMMEDIATE")
    bdb.execute("INSERT INTO t (v) VALUES (?)", ("HELP %d" % i,))
    bdb.execute("COMMIT")
    base.append(time.perf_counter() - t0)
bdb.close()

ack, rep = [], []
for i in range(N):
    to = "+38599%07d" % i
    t0 = time.perf_counter()
    smsc.cmd("mo %s 12345 HELP" % to)
    e = smsc.wait(lambda e: e["event"] == "deliver_resp", 10)
    t1 = time.perf_counter()
    s = smsc.wait(lambda e: e["event"] == "submit" and
                  e["to"] == to.lstrip("+"), 10)
    t2 = time.perf_counter()
    if e is None or s is None:
        print("bench_carrier: MO %d got no %s" % (i, "ack" if e is None
                                                  else "reply"))
        sys.exit(1)
    ack.append(t1 - t0)
    rep.append(t2 - t0)
    smsc.drain(0.0)

t0 = time.perf_counter()
M = N * 2
for i in range(M):
    smsc.cmd("mo +38598%07d 12345 HELP" % i)
got = 0
while got < M:
    e = smsc.wait(lambda e: e["event"] == "submit" and
                  e["udh"][-2:] == "01", 30)
    if e is None:
        break
    got += 1
burst = time.perf_counter() - t0

ms = 1000.0
print("bench_carrier: %d MOs one at a time, HELP (a 3-part reply)" % N)
print("  baseline: one durable SQLite commit: median %.2f ms" %
      (statistics.median(base) * ms))
print("  MO committed (deliver_sm_resp):   median %.2f ms  p99 %.2f ms"
      % (statistics.median(ack) * ms, pct(ack, 0.99) * ms))
print("  MO to reply submit_sm:            median %.2f ms  p99 %.2f ms"
      % (statistics.median(rep) * ms, pct(rep, 0.99) * ms))
print("  ratio committed / baseline:        %.1f" %
      (statistics.median(ack) / statistics.median(base)))
print("  ratio reply / baseline:            %.1f" %
      (statistics.median(rep) / statistics.median(base)))
print("  %d MOs at once: %d replies in %.2f s = %.0f MO/s" %
      (M, got, burst, got / burst))
gw.stop()
smsc.stop()
