# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# Acting for a number or an address that is not yours (accounts.sh):
# livemail-wapd and livemail-gateway on one store, driven as an outsider
# would. Prints TAP.
import http.client
import os
import re
import sqlite3
import subprocess
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import CookieJar, done, ok, Resp, wait_port  # noqa: E402
from linep_lib import Line, helper  # noqa: E402

B = os.environ.get("top_builddir", ".")
T = os.environ.get("top_srcdir", ".")
DATA, CONF = os.environ["DATA"], os.environ["CONF"]
PW, PL, PH = int(os.environ["PW"]), int(os.environ["PL"]), \
    int(os.environ["PH"])
PC = int(os.environ.get("PC") or PH)
DB = os.path.join(DATA, "livemail.db")
OWNER = "+385990000001"
PHOTO = open(os.path.join(T, "tests", "data", "photo",
                          "astronaut-256.jpg"), "rb").read()


def req(method, path, body=None, headers=None, src="127.0.0.1",
        port=PW):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30,
                                   source_address=(src, 0))
    c.request(method, path, body=body, headers=headers or {})
    r = Resp(c.getresponse())
    c.close()
    return r


class Web(CookieJar):
    def __init__(self, src="127.0.0.1"):
        CookieJar.__init__(self)
        self.src = src
        self.csrf = None

    def get(self, path):
        r = self.keep(req("GET", path, headers=self.hd(), src=self.src))
        m = re.search(r'name="csrf" value="([a-z2-7]{26})"', r.text)
        if m:
            self.csrf = m.group(1)
        return r

    def post(self, path, form, raw=None):
        if self.csrf is None:
            self.get(path if path in ("/signin", "/signup") else "/")
        hd = self.hd({"Content-Type": "application/x-www-form-urlencoded"})
        body = raw if raw is not None else urllib.parse.urlencode(
            dict(form, csrf=self.csrf))
        return self.keep(req("POST", path, body, hd, src=self.src))

    def upload(self, name):
        bnd = "----LiveMailAccounts"
        body = b""
        for k, v in (("name", name), ("csrf", self.csrf)):
            body += ("--%s\r\nContent-Disposition: form-data; name=\"%s\""
                     "\r\n\r\n%s\r\n" % (bnd, k, v)).encode()
        body += ("--%s\r\nContent-Disposition: form-data; name=\"photo\"; "
                 "filename=\"a.jpg\"\r\nContent-Type: image/jpeg\r\n\r\n"
                 % bnd).encode() + PHOTO + ("\r\n--%s--\r\n" % bnd).encode()
        hd = self.hd({"Content-Type": "multipart/form-data; boundary=" + bnd})
        return self.keep(req("POST", "/create", body, hd, src=self.src))


def db(sql, args=()):
    c = sqlite3.connect(DB, timeout=30)
    try:
        rows = c.execute(sql, args).fetchall()
        c.commit()
        return rows
    finally:
        c.close()


def line(src="127.0.0.1"):
    c = Line.__new__(Line)
    import socket
    c.s = socket.create_connection(("127.0.0.1", PL), 30, (src, 0))
    c.s.settimeout(30)
    c.f = c.s.makefile("rb")
    c.greeting = c.get()
    return c


def cli(*args):
    return subprocess.run([os.path.join(B, "livemail"), "-f", CONF, "-D",
                           DATA] + list(args), capture_output=True,
                          text=True, timeout=60)


def signin(n, pin, src="127.0.0.1"):
    w = Web(src)
    w.get("/signin")
    return w, w.post("/signin", {"n": n, "pin": pin})


def mo(frm, text):
    q = urllib.parse.urlencode({"from": frm, "to": "1234", "text": text,
                                "smsc": "carrier"})
    return req("GET", "/kannel/mo?" + q, port=PC)


def verified(n):
    r = db("SELECT verified FROM user WHERE msisdn = ? OR email = ?", (n, n))
    return r[0][0] if r else None


def attack_unverified_login():
    # issue 12 2: a web sign-up for someone else's number, then LOGIN.
    n = "+385919999001"
    w = Web()
    w.get("/signup")
    r = w.post("/signup", {"n": n, "pin": "4321"})
    ok(r.status in (302, 303) and verified(n) == 0,
       "sign-up for a number leaves it unverified", r)
    c = line()
    a = c.cmd("LOGIN %s 4321" % n)
    ok(a == "ERR 403 number not verified",
       "LOGIN of an unverified number: ERR 403", a)
    a2 = c.cmd("SEND %s - hello" % SEED["PUBLIC"])
    ok(a2.startswith("ERR 401"), "and SEND does not work as it", a2)
    b = c.cmd("LOGIN %s 9999" % n)
    ok(b == "ERR 401 bad msisdn or pin",
       "a wrong PIN of it stays ERR 401", b)
    c.close()
    # A second sign-up neither resets the PIN nor queues a second code.
    before = db("SELECT pin_hash FROM user WHERE msisdn = ?", (n,))
    w2 = Web()
    w2.get("/signup")
    w2.post("/signup", {"n": n, "pin": "1111"})
    after = db("SELECT pin_hash FROM user WHERE msisdn = ?", (n,))
    ok(before == after, "a second sign-up does not reset the PIN")
    codes = db("SELECT count(*) FROM mt WHERE kind = 'otp' AND dest = ?",
               (n,))[0][0]
    ok(codes == 1, "nor queue a second code within 10 minutes",
       "codes=%d" % codes)
    # An MO from the number proves it: verified, the pending code void.
    r = mo(n, "HELP")
    ok(r.status == 200 and verified(n) == 1,
       "an MO from the carrier verifies the number", r)
    ok(db("SELECT count(*) FROM otp WHERE msisdn = ?", (n,))[0][0] == 0,
       "and voids the pending sign-up's code")
    c = line()
    a = c.cmd("LOGIN %s 4321" % n)
    ok(a == "ERR 401 bad msisdn or pin",
       "and the PIN the sign-up set is void (whose was it?)", a)
    c.close()
    # The owner signs up: the PIN waits with the code, set once it is in.
    db("DELETE FROM limiter WHERE key LIKE 'code%'")
    w = Web()
    w.get("/signup")
    r = w.post("/signup", {"n": n, "pin": "8642"})
    ok(r.status in (302, 303) and "/verify" in r.h("Location") and
       db("SELECT pin_hash FROM user WHERE msisdn = ?", (n,))[0][0] == "",
       "the owner's sign-up leaves the PIN unset until the code", r)
    text = db("SELECT text FROM mt WHERE kind = 'otp' AND dest = ?"
              " ORDER BY id DESC LIMIT 1", (n,))
    code = re.search(r"(\d{6})", text[0][0] if text else "")
    vpath = "/verify" + r.h("Location").split("/verify", 1)[-1]
    w.get(vpath)
    r = w.post(vpath, {"code": code.group(1) if code else "000000"})
    c = line()
    a = c.cmd("LOGIN %s 8642" % n)
    c.close()
    ok(a == "OK", "the code in, the owner's PIN logs in", (r, a))


def attack_email_signup():
    # issue 12 3: sign up as the victim's address, read its inbox.
    victim = "victim.person@example.org"
    c = line()
    c.cmd("LOGIN %s 1234" % OWNER)
    sent = c.cmd("SEND %s %s for the victim only" % (SEED["PUBLIC"], victim))
    c.close()
    ok(sent.startswith("OK "), "a message goes to the address", sent)
    w = Web()
    w.get("/signup")
    r = w.post("/signup", {"email": victim, "password": "attacker pw 1"})
    box = w.get("/inbox")
    ok(sent[3:] not in box.text and "lm" not in w.jar,
       "e-mail sign-up does not sign in nor show the inbox", r)
    r = w.post("/signin", {"email": victim, "password": "attacker pw 1"})
    ok(r.status != 303 and "lm" not in w.jar,
       "nor does signing in before the link is followed", r)
    links = db("SELECT count(*) FROM email_link l JOIN user u ON"
               " u.id = l.user WHERE u.email = ?", (victim,))
    ok(links and links[0][0] == 1, "a link is kept (hashed) for it")
    r = cli("user", "verify", "--email", victim)
    ok(r.returncode == 0 and verified(victim) == 1,
       "livemail user verify --email proves it by hand", r.stderr)
    w = Web()
    w.get("/signin")
    w.post("/signin", {"email": victim, "password": "attacker pw 1"})
    ok(sent[3:] in w.get("/inbox").text,
       "after verification the inbox shows the message")


def guess_web(n, pin, src):
    return signin(n, pin, src)[1].status


def guess_line(n, pin, src):
    c = line(src)
    a = c.cmd("LOGIN %s %s" % (n, pin))
    c.close()
    return a


def attack_guesses():
    # issue 12 4: PIN guesses split between wapd and the gateway.
    n = "+385910000001"
    got = [guess_web(n, "0001", "127.0.0.1"), guess_line(n, "0002",
           "127.0.0.1"), guess_web(n, "0003", "127.0.0.1"),
           guess_line(n, "0004", "127.0.0.1"), guess_web(n, "0005",
           "127.0.0.1")]
    ok(got == [401, "ERR 401 bad msisdn or pin"] * 2 + [401],
       "five wrong PINs, wapd and gateway in turn", got)
    a, b = guess_line(n, "1234", "127.0.0.1"), guess_web(n, "1234",
                                                         "127.0.0.1")
    ok(a == "ERR 429 rate limited" and b == 429,
       "the sixth, even the right PIN, is 429 on both", (a, b))
    u = "+385917777777"
    got = [guess_line(u, "%04d" % i, "127.0.0.1") for i in range(5)]
    ok(got == ["ERR 401 bad msisdn or pin"] * 5 and
       guess_web(u, "0006", "127.0.0.1") == 429 and
       guess_line(u, "0007", "127.0.0.1") == "ERR 429 rate limited",
       "an unknown number is limited alike", got)
    a = guess_line(n, "1234", "127.0.0.2")
    ok(a == "OK", "the owner from another address still gets in", a)


def attack_create():
    # issue 12 4: CREATE has no per-account limit.
    c = line()
    c.cmd("LOGIN +385910000002 1234")
    got = []
    for i in range(4):
        c.send(b"MASK %d\r\n" % len(PHOTO) + PHOTO)
        mask = c.get(timeout=60)
        c.send(b"CREATE N%d %d\r\n" % (i, len(PHOTO)) + PHOTO +
               mask[3:].encode() + b"\r\n")
        got.append(c.get().split(" ")[0:2])
    c.close()
    ok([g[0] for g in got[:3]] == ["OK"] * 3 and got[3] == ["ERR", "429"],
       "the fourth CREATE in an hour is ERR 429", got)


def attack_drafts():
    # issue 12 4: a few accounts fill the shared drafts: 503 for others.
    statuses = []
    for i in range(3, 25):
        w, r = signin("+3859100%05d" % i, "1234")
        w.get("/create")
        for k in range(3):
            statuses.append(w.upload("D%d" % k).status)
    w, r = signin(OWNER, "1234")
    w.get("/create")
    r = w.upload("Mine")
    ok(r.status in (200, 303), "after 22 accounts' drafts another "
       "user's upload is taken", "%r %s" % (r, statuses[-8:]))


def attack_send_text():
    # issue 12 5: /send takes what the line protocol refuses.
    w, r = signin(OWNER, "1234")
    w.get("/compose?c=%s" % SEED["PUBLIC"])
    for name, text in (("whitespace-only", "   \t "),
                       ("a control character", "hi\x07there"),
                       ("%00", None)):
        if text is None:
            raw = "to=%%2B385911234567&text=cut%%00here&csrf=%s" % w.csrf
            r = w.post("/send?c=%s" % SEED["PUBLIC"], None, raw=raw)
        else:
            r = w.post("/send?c=%s" % SEED["PUBLIC"],
                       {"to": "+385911234567", "text": text})
        ok(r.status == 400, "web /send refuses %s text" % name, r)
    c = line()
    c.cmd("LOGIN %s 1234" % OWNER)
    a = c.cmd("SEND %s +385911234567 hi\x07there" % SEED["PUBLIC"])
    c.close()
    ok(a.startswith("ERR 400 ") and a[8:] in r.text,
       "with the line protocol's wording", (a, r.text[-300:]))


def attack_headers_tokens():
    w, r = signin(OWNER, "1234")
    r = w.get("/")
    csp = r.h("Content-Security-Policy")
    ok("frame-ancestors 'none'" in csp and r.h("X-Frame-Options") == "DENY",
       "HTML pages carry a CSP and X-Frame-Options", r.headers)
    # The look is wml/livemail.css alone: no page (the mask editor's
    # included) carries an inline style, and the CSP allows none.
    pages = [r.text, w.get("/create").text]
    m = re.search(r"/create/([a-z2-7]{26})", w.upload("Csp").h("Location")
                  or "")
    if m:
        pages.append(w.get("/create/" + m.group(1)).text)
    inline = [p for p in pages if re.search(r"<style|\sstyle=", p)]
    src = re.search(r"style-src ([^;]*)", csp)
    ok(m and not inline and src and src.group(1).strip() == "'self'" and
       all('/livemail.css"' in p for p in pages),
       "the pages link /livemail.css, carry no inline style, and the CSP "
       "allows styles from wapd only", (csp, len(inline)))
    tok = w.jar.get("lm", "")
    rows = db("SELECT count(*) FROM session WHERE token = ?", (tok,))
    ok(tok and rows[0][0] == 0, "the session token is not stored as is")


def attack_mms():
    c = line()
    c.cmd("LOGIN %s 1234" % OWNER)
    tok = c.cmd("SEND %s +385911112222 for the mms" % SEED["PUBLIC"])[3:]
    c.close()
    queued = db("SELECT count(*) FROM job WHERE state = 0")[0][0]
    helper("render", DATA, queued)
    mid = db("SELECT id FROM message WHERE token = ?", (tok,))[0][0]
    db("INSERT INTO media (message, kind, mime, etag, bytes, created)"
       " VALUES (?, 'gif', 'image/gif', 'e1', ?, 0)",
       (mid, open(os.path.join(T, "tests", "data", "photo",
                               "astronaut-256.jpg"), "rb").read()[:2000]))
    r = req("GET", "/mms/" + tok)
    ok(r.status == 200 and b"+385911112222" not in r.body and
       OWNER.encode() not in r.body,
       "/mms/TOKEN shows no MSISDN to anyone with the link", r)


ok(wait_port(PW) and wait_port(PL), "wapd and the gateway listen")
SEED = {}
for kv in os.environ["SEEDS"].split():
    k, v = kv.split("=")
    SEED[k] = v
for t in sys.argv[1:] or ["unverified_login", "email_signup", "guesses",
                          "create", "drafts", "send_text",
                          "headers_tokens", "mms"]:
    try:
        globals()["attack_" + t]()
    except Exception as e:  # an attack that broke the test is a failure
        ok(False, "attack %s ran" % t, repr(e))
# Both daemons stop cleanly, and no sanitizer spoke (under ASan).
for pid in (os.environ.get("WAPD_PID"), os.environ.get("GW_PID")):
    if pid:
        os.kill(int(pid), 15)
        for _ in range(100):
            if not os.path.exists("/proc/%s" % pid) or \
                    open("/proc/%s/stat" % pid).read().split()[2] == "Z":
                break
            time.sleep(0.1)
reports = [f for f in os.environ.get("LOGS", "").split()
           if re.search(r"AddressSanitizer|runtime error|LeakSanitizer",
                        open(f, errors="replace").read())]
ok(not reports, "no sanitizer report from either daemon", reports)
sys.exit(done())
