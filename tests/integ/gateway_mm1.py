# livemail-gateway with mmsc-interface mm1: an MMS delivery posted to an
# MMSC as an m-send-req (WAP-209), which tshark's MMSE dissector reads
# with nothing malformed; the MMSC's 2xx makes it sent, a 4xx failed.
# The MMSC here is a capture server in this test. TAP on stdout.
import http.server
import os
import sqlite3
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import Gateway, Tap, free_port, helper  # noqa
from carrier_lib import Db, missing  # noqa
import tshark_lib  # noqa

T = os.environ.get("top_srcdir", ".")
t = Tap()
if not any(os.access(os.path.join(d, "tshark"), os.X_OK)
           for d in os.environ.get("PATH", "").split(":")):
    missing("tshark is not installed")

posts = []
answer = [200]


class Mmsc(http.server.BaseHTTPRequestHandler):
    def log_message(self, *a):
        pass

    def do_POST(self):
        body = self.rfile.read(int(self.headers["Content-Length"]))
        posts.append((self.path, self.headers["Content-Type"], body))
        # m-send-conf: type, transaction id, version 1.0, status Ok.
        conf = b"\x8c\x81\x98lm\x00\x8d\x90\x92\x80"
        self.send_response(answer[0])
        self.send_header("Content-Type", tshark_lib.MMS)
        self.send_header("Content-Length", str(len(conf)))
        self.end_headers()
        self.wfile.write(conf)


mport = free_port()
srv = http.server.ThreadingHTTPServer(("127.0.0.1", mport), Mmsc)
threading.Thread(target=srv.serve_forever, daemon=True).start()
gw = Gateway(users=1, gateway='retry-min 1\ndefault-device "3gp"\n'
             'mmsc "http://127.0.0.1:%d/mm1"\nmmsc-interface mm1\n' % mport)
t.ok(gw.up, "livemail-gateway up with an MM1 MMSC", gw.log())
db = Db(gw.data)
pub = db.q("SELECT id FROM character WHERE name = 'Ana'")[0][0]
with open(os.path.join(T, "tests", "data", "photo", "gif-anim.gif"),
          "rb") as f:
    gif = f.read()


def send(text):
    c = gw.line()
    c.cmd("LOGIN +385910000000 1234")
    r = c.cmd("SEND %d +385991230000 %s" % (pub, text))
    c.cmd("QUIT")
    tok = r[3:]
    # The render, as far as the gateway can tell: media and ready.
    x = sqlite3.connect(db.path, timeout=10)
    mid = x.execute("SELECT id FROM message WHERE token = ?",
                    (tok,)).fetchone()[0]
    x.execute("INSERT INTO media (message, kind, mime, etag, bytes, created)"
              " VALUES (?, 'gif', 'image/gif', 'e1', ?, 0)", (mid, gif))
    x.commit()
    x.close()
    helper("state", gw.data, tok, "ready")
    return tok


def state(tok, limit=10):
    q = ("SELECT d.channel, d.state, d.reason FROM delivery d JOIN message"
         " m ON m.id = d.message WHERE m.token = ?")
    end = time.time() + limit
    while time.time() < end:
        r = db.q(q, tok)
        if r and r[0][1] in ("sent", "failed"):
            return r[0]
        time.sleep(0.1)
    return db.q(q, tok)


tok = send("Hello by MM1.")
st = state(tok)
t.eq(st[:2], ("mms", "sent"), "the MMSC's 200 makes the delivery sent")
t.ok(len(posts) == 1 and posts[0][0] == "/mm1" and
     posts[0][1] == tshark_lib.MMS,
     "one POST of application/vnd.wap.mms-message to the MMSC's path",
     [p[:2] for p in posts])
tree, bad = tshark_lib.dissect(gw.tmp, "send-req", posts[0][2])
t.ok(bad == "" and "X-Mms-Message-Type: m-send-req (0x80)" in tree,
     "tshark reads an m-send-req, nothing malformed, no warning",
     bad, tree[-600:])
t.ok("To: +385991230000/TYPE=PLMN" in tree, "to the recipient's number")
for want in ("application/smil", "image/gif", "text/plain"):
    t.ok(want in tree, "with its %s part" % want)
t.ok(posts[0][2].find(gif) > 0, "the GIF byte for byte")

answer[0] = 400
tok2 = send("Refused by the MMSC.")
st = state(tok2)
t.ok(st[:2] == ("mms", "failed") and "400" in st[2],
     "a 4xx from the MMSC fails it, with the reason", st)
t.eq(gw.stop(), 0, "livemail-gateway stops")
srv.shutdown()
sys.exit(t.done())
