# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# email_link.sh: the gateway purges the limiter alone; an e-mail
# sign-up's link arrives by mail and following it (its form, with the
# sign-up's password) proves the address; a squatter's sign-up neither
# blocks the owner's nor takes the address over (issue 12). Prints TAP.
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


def req(method, path, body=None, headers=None, src="127.0.0.1"):
    c = http.client.HTTPConnection("127.0.0.1", PW, timeout=30,
                                   source_address=(src, 0))
    c.request(method, path, body=body, headers=headers or {})
    r = Resp(c.getresponse())
    c.close()
    return r


class Web(CookieJar):
    def __init__(self, src="127.0.0.1"):
        CookieJar.__init__(self)
        self.csrf = None
        self.src = src

    def get(self, path):
        r = self.keep(req("GET", path, headers=self.hd(), src=self.src))
        m = re.search(r'name="csrf" value="([a-z2-7]{26})"', r.text)
        if m:
            self.csrf = m.group(1)
        return r

    def post(self, path, form):
        if self.csrf is None:
            self.get(path)
        hd = self.hd({"Content-Type": "application/x-www-form-urlencoded"})
        body = urllib.parse.urlencode(dict(form, csrf=self.csrf))
        return self.keep(req("POST", path, body, hd, src=self.src))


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
link = m.group(1) if m else "/confirm?t=x"
r = w.get(link)
ok(r.status == 200 and 'name="password"' in r.text and tok in r.text and
   db("SELECT verified FROM user WHERE email = ?", (addr,)) == [(0,)],
   "following the link shows its form and proves nothing yet", r)
r = w.post("/confirm", {"t": tok, "password": "a wrong password"})
ok(r.status == 401 and "lm" not in w.jar and
   db("SELECT verified FROM user WHERE email = ?", (addr,)) == [(0,)],
   "the form with a wrong password proves nothing", r)
r = w.post("/confirm", {"t": tok, "password": "a good password 1"})
ok(r.status in (302, 303) and "lm" in w.jar and
   db("SELECT verified FROM user WHERE email = ?", (addr,)) == [(1,)],
   "the form with the sign-up's password proves it and signs in", r)
w = Web()
w.get(link)
r = w.post("/confirm", {"t": tok, "password": "a good password 1"})
ok(r.status == 404, "a second time it is used up", r)
w = Web()
w.get("/signin")
r = w.post("/signin", {"email": addr, "password": "a good password 1"})
ok(r.status in (302, 303) and "lm" in w.jar,
   "then signing in works", r)

NMAIL = [1]


def link_mail():
    # The next mail the gateway sends: its text and its link's token.
    NMAIL[0] += 1
    f = os.path.join(SPOOL, "%d.eml" % NMAIL[0])
    if not until(lambda: os.path.exists(f), 20):
        return "", "x"
    t = email.message_from_bytes(open(f, "rb").read(),
                                 policy=email.policy.default)
    t = t.get_body(("plain",)).get_content()
    m = re.search(r"/confirm\?t=([a-z2-7]+)", t)
    return t, m.group(1) if m else "x"


def state(a):
    return (db("SELECT id, verified, pw_hash FROM user WHERE email = ?",
               (a,)),
            db("SELECT l.token_hash, l.expires FROM email_link l"
               " JOIN user u ON u.id = l.user WHERE u.email = ?"
               " ORDER BY 1", (a,)))


def confirm(tok, pw, src):
    c = Web(src)
    g = c.get("/confirm?t=" + tok)
    r = c.post("/confirm", {"t": tok, "password": pw})
    return c, g, r


def signup(a, pw, src):
    c = Web(src)
    c.get("/signup")
    return c.post("/signup", {"email": a, "password": pw})


def attacks():
    # The squat: an attacker signs up the victim's address first.
    ATT, VIC = "127.0.0.2", "127.0.0.3"
    victim = "squatted.person@example.org"
    r = signup(victim, "attacker pw 1", ATT)
    ok(r.status == 202, "the attacker's sign-up for the address: 202", r)
    _, atok = link_mail()
    r = signup(victim, "victim pw 22", VIC)
    ok(r.status == 202 and "24 hours" in r.text,
       "the owner's own sign-up is not refused, the page says what happens",
       r)
    vtext, vtok = link_mail()
    ok("password you chose" in vtext and "24 hours" in vtext,
       "the mail says what the link does", vtext)
    before = state(victim)
    ok(len(before[1]) == 2, "two sign-ups wait, each with its link", before)
    c = Web(ATT)
    r = c.get("/confirm?t=" + vtok)
    r2 = req("GET", "/confirm?t=" + atok)
    ok(r.status == 200 and r2.status == 200 and state(victim) == before,
       "GET /confirm (a mail scanner) changes nothing", state(victim))
    _, _, r = confirm(vtok, "attacker pw 1", ATT)
    ok(r.status == 401 and state(victim) == before,
       "the owner's link with the attacker's password proves nothing", r)
    v, _, r = confirm(vtok, "victim pw 22", VIC)
    ok(r.status in (302, 303) and "lm" in v.jar and
       state(victim)[0][0][1] == 1, "the owner proves it with own link and "
       "password", r)
    a, _, r = confirm(atok, "attacker pw 1", ATT)
    ok(r.status == 404 and "lm" not in a.jar and state(victim)[1] == [],
       "then the attacker's link fails (voided)", r)
    a = Web(ATT)
    a.get("/signin")
    r = a.post("/signin", {"email": victim, "password": "attacker pw 1"})
    ok(r.status == 401 and "lm" not in a.jar,
       "the attacker's password does not sign in", r)
    v = Web(VIC)
    v.get("/signin")
    r = v.post("/signin", {"email": victim, "password": "victim pw 22"})
    ok(r.status in (302, 303) and "lm" in v.jar, "the owner's does", r)
    r = signup(victim, "attacker pw 3", ATT)
    ok(r.status == 409, "a proved address: a new sign-up gets 409", r)

    # An unproved account and its links expire after 24 hours.
    gone = "expired.person@example.org"
    signup(gone, "attacker pw 1", ATT)
    _, otok = link_mail()
    old = state(gone)
    day = int(time.time()) - 86401
    c = sqlite3.connect(DB, timeout=30)
    c.execute("UPDATE user SET created = ? WHERE email = ?", (day, gone))
    c.execute("UPDATE email_link SET expires = ? WHERE user IN (SELECT id FROM"
              " user WHERE email = ?)", (day, gone))
    c.commit()
    c.close()
    r = signup(gone, "victim pw 22", VIC)
    _, ntok = link_mail()
    new = state(gone)
    ok(r.status == 202 and old[0] and new[0] and old[1] and
       new[0][0][2] != old[0][0][2] and len(new[1]) == 1 and
       new[1][0][0] != old[1][0][0] and
       db("SELECT created > ? FROM user WHERE email = ?",
          (day, gone)) == [(1,)],
       "an expired unproved account is freed: the sign-up makes a new one",
       (old, new))
    _, _, r = confirm(otok, "attacker pw 1", ATT)
    ok(r.status == 404, "the expired account's link fails", r)
    v, _, r = confirm(ntok, "victim pw 22", VIC)
    ok(r.status in (302, 303) and "lm" in v.jar, "the new one proves it", r)


try:
    attacks()
except Exception as e:  # a failure still stops the daemons
    ok(False, "the squat and expiry steps ran", repr(e))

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
