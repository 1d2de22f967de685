# The line protocol with the real render pool: a phone's whole path,
# LOGIN, MASK, CREATE (the face adapted), SEND, WAIT until
# livemail-renderd has rendered it, URL. TAP on stdout.
import os
import re
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import PAGE, Gateway, Tap, make_character  # noqa

t = Tap()
gw = Gateway(users=1)
t.ok(gw.up, "livemail-gateway up", gw.log())
rd = gw.renderd()
c = gw.line()
t.eq(c.cmd("LOGIN +385910000000 1234"), "OK", "LOGIN")
mask, r = make_character(c)
t.ok(mask.startswith("OK 11.4:"), "MASK gives a starting mask", mask)
t.ok(re.match(r"^OK \d+$", r), "CREATE adapts the face", r)
cid = r[3:]
t0 = time.time()
r = c.cmd("SEND %s - Hello, this is your talking face." % cid)
t.ok(re.match(r"^OK [a-z2-7]{26}$", r), "SEND with the new character", r)
msg = r[3:]
for _ in range(6):
    st = c.cmd("WAIT %s 20" % msg)
    if not st.startswith(("OK queued", "OK rendering")):
        break
t.eq(st, "OK ready 100 %s%s delivery=link:sent" % (PAGE, msg),
     "WAIT until livemail-renderd has rendered it (%.2f s)" %
     (time.time() - t0))
t.eq(c.cmd("URL %s gif" % msg), "OK %s%s.gif" % (PAGE, msg), "URL gif")
base = PAGE[:-len("/m/")]
r = c.cmd("URL %s 3d" % msg)
m3 = re.match(r"^OK (\S+)/g/([0-9a-f]{32})\.glb (\S+)/m/%s\.fba (\S+)/m/%s\.ogg$"
              % (msg, msg), r)
t.ok(m3 and m3.group(1) == base == m3.group(3) == m3.group(4),
     "URL 3d: one line, OK model-url fba-url speech-url", r)
t.eq(c.cmd("QUIT"), "OK bye", "QUIT")
rd.send_signal(signal.SIGTERM)
t.eq(rd.wait(20), 0, "livemail-renderd stops")
t.eq(gw.stop(), 0, "livemail-gateway stops")
sys.exit(t.done())
