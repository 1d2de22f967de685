# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# email_link.sh: the gateway purges the limiter alone; an e-mail
# sign-up's link arrives by mail and following it proves the address.
# Prints TAP.
import email
import email.policy
import http.client
import os
import re
import signal
import sqlite3
import subprocess
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import CookieJar, done, ok, Resp, wait_port  # noqa: E402

B = os.environ.get("top_builddir", ".")
T = os.environ.get("top_srcdir", ".")
DATA, CONF, TMP = os.environ["DATA"], os.environ["CONF"], os.environ["TMPD"]
PW, SPOOL = int(os.environ["PW"]), os.environ["SPOOL"]
DB = os.path.join(DATA, "livemail.db")


def req(method, path, body=None, headers=None):
    c = http.client.HTTPConnection("127.0.0.1", PW, timeout=30)
    c.request(method, path, body=body, headers=headers or {})
    r = Resp(c.getresponse())
    c.close()
    return r


class Web(CookieJar):
    def __init__(self):
        CookieJar.__init__(self)
        self.csrf = None

    def get(self, path):
        r = self.keep(req("GET", path, headers=self.hd()))
        m = re.search(r'name="csrf" value="([a-z2-7]{26})"', r.text)
        if m:
            self.csrf = m.group(1)
        return r

    def post(self, path, form):
        if self.csrf is None:
            self.get(path)
        hd = self.hd({"Content-Type": "application/x-www-form-urlencoded"})
        body = urllib.parse.urlencode(dict(form, csrf=self.csrf))
        return self.keep(req("POST", path, body, hd))


def db(sql, args=()):
    c = sqlite3.connect(DB, timeout=30)
    try:
        return c.execute(sql, args).fetchall()
    finally:
        c.close()


def until(f, secs):
    end = time.time() + secs
    while time.time() < end:
        v = f()
        if v:
            return v
        time.sleep(0.2)
    return f()


def keys():
    return sorted(k for (k,) in db("SELECT key FROM limiter"
                                   " WHERE key LIKE 'test:%'"))


# The gateway alone: its first tick purges, then one a minute.
ok(until(lambda: keys() == ["test:live"], 10),
   "the gateway alone purges the limiter's spent rows, keeps live ones",
   keys())

wlog = open(os.path.join(TMP, "wapd.log"), "wb")
wapd = subprocess.Popen([os.path.join(B, "livemail-wapd"), "-d", "-v",
                         "-f", CONF, "-D", DATA,
                         "-u", "http://127.0.0.1:%d" % PW], stderr=wlog)
ok(wait_port(PW), "wapd listens")
addr = "new.person@example.org"
w = Web()
w.get("/signup")
r = w.post("/signup", {"email": addr, "password": "a good password 1"})
ok(r.status == 202 and "lm" not in w.jar,
   "e-mail sign-up: 202, no session", r)
eml = os.path.join(SPOOL, "1.eml")
ok(until(lambda: os.path.exists(eml), 20), "the link's mail arrives")
msg = email.message_from_bytes(open(eml, "rb").read() if
                               os.path.exists(eml) else b"",
                               policy=email.policy.default)
env = open(os.path.join(SPOOL, "1.json")).read() \
    if os.path.exists(eml) else ""
ok(addr in env and "signup@livemail.test" in env and msg["To"] == addr,
   "to the address, from mail-from", env)
body = msg.get_body(("plain",)) if msg["To"] else None
text = body.get_content() if body is not None else ""
m = re.search(r"http://127\.0\.0\.1:%d(/confirm\?t=[a-z2-7]+)" % PW, text)
ok(m is not None, "its text holds the link to /confirm", text)
rows = db("SELECT kind, dest, state, text FROM mt WHERE dest = ?", (addr,))
ok(until(lambda: db("SELECT state, text FROM mt WHERE dest = ?",
                    (addr,)) == [("sent", "")], 10),
   "the MT is sent and its link forgotten", rows)
tok = m.group(1).split("=")[1] if m else "x"
ok(db("SELECT count(*) FROM email_link WHERE token_hash = ?",
      (tok,)) == [(0,)], "the store keeps only the link's hash")
r = w.post("/signin", {"email": addr, "password": "a good password 1"})
ok("lm" not in w.jar, "signing in before the link: no session", r)
r = req("GET", m.group(1) if m else "/confirm?t=x")
ok(r.status == 200 and db("SELECT verified FROM user WHERE email = ?",
                          (addr,)) == [(1,)],
   "following the link proves the address", r)
r = req("GET", m.group(1) if m else "/confirm?t=x")
ok(r.status == 404, "a second time it is used up", r)
w = Web()
w.get("/signin")
r = w.post("/signin", {"email": addr, "password": "a good password 1"})
ok(r.status in (302, 303) and "lm" in w.jar,
   "then signing in works", r)

for p in (wapd.pid, int(os.environ["GW_PID"])):
    os.kill(p, signal.SIGTERM)
wapd.wait(20)
for _ in range(100):
    pid = os.environ["GW_PID"]
    if not os.path.exists("/proc/%s" % pid) or \
            open("/proc/%s/stat" % pid).read().split()[2] == "Z":
        break
    time.sleep(0.1)
wlog.close()
reports = [f for f in ("wapd.log", "gw.log")
           if re.search(r"AddressSanitizer|runtime error|LeakSanitizer",
                        open(os.path.join(TMP, f), errors="replace").read())]
ok(not reports, "no sanitizer report from either daemon", reports)
done()
