# The checks of tests/integ/wapd_preview.sh. TAP on stdout.
import http.client
import os
import re
import sqlite3
import subprocess
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import CookieJar, done, ok, Resp, wait_port  # noqa

PORT = int(os.environ["PORT"])
BASE = "http://127.0.0.1:%d" % PORT
SEED = dict(l.strip().split("=", 1) for l in open(os.environ["SEED"]) if "=" in l)
TOK = SEED["TOK_preview"]
WML = "text/vnd.wap.wml"
XHTML = "application/vnd.wap.xhtml+xml"


def start():
    log = open(os.environ["LOG"], "a")
    p = subprocess.Popen([os.environ["WAPD"], "-d", "-v", "-f", os.environ["CONF"],
                          "-D", os.environ["DATA"], "-u", BASE],
                         stderr=log)
    ok(wait_port(PORT, 10), "livemail-wapd listens")
    return p


def stop(p):
    p.terminate()
    try:
        p.wait(10)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()


class Web(CookieJar):
    def req(self, method, path, form=None, accept=None):
        hd = self.hd({"Accept": accept} if accept else None)
        body = None
        if form is not None:
            body = urllib.parse.urlencode(form)
            hd["Content-Type"] = "application/x-www-form-urlencoded"
        c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=10)
        c.request(method, path, body=body, headers=hd)
        r = self.keep(Resp(c.getresponse()))
        c.close()
        return r

    def get(self, path, accept=None):
        return self.req("GET", path, accept=accept)

    def post(self, path, form):
        return self.req("POST", path, form)


def csrf_of(text):
    m = re.search(r'name="csrf" value="([a-z2-7]{26})"', text)
    return m.group(1) if m else None


def signin(form):
    w = Web()
    r = w.get("/signin")
    form["csrf"] = csrf_of(r.text)
    r = w.post("/signin", form)
    ok(r.status == 303 and "lm" in w.jar, "%s signs in" % list(form.values())[0], r)
    r = w.get("/")
    w.csrf = csrf_of(r.text)
    return w


def row(sql, *args):
    db = sqlite3.connect(os.environ["DB"], timeout=10)
    try:
        return db.execute(sql, args).fetchone()
    finally:
        db.close()


wapd = start()
anon = Web()
ann = signin({"email": "ann@example.org", "password": "correct horse"})
bob = signin({"n": "+385917654321", "pin": "9876"})

# --- Another's preview is none at all ----------------------------------------
for who, w in (("signed out", anon), ("Bob", bob)):
    r = w.get("/m/" + TOK)
    ok(r.status == 404, "%s: the preview page is 404" % who, r)
    r = w.get("/m/%s.gif" % TOK)
    ok(r.status == 404, "%s: its GIF is 404" % who, r)
    r = w.get("/p/%s/wait" % TOK)
    ok(r.status == 404, "%s: its progress is 404" % who, r)
    r = w.get("/m/%s/edit" % TOK)
    ok(r.status == 404, "%s: its Edit is 404" % who, r)
r = anon.get("/mms/" + TOK)
ok(r.status == 404, "no MMS fetch of a preview", r)
r = bob.post("/m/%s/send" % TOK, {"csrf": bob.csrf})
ok(r.status == 404, "Bob cannot send Ann's preview", r)

# --- Its sender sees it in every markup ----------------------------------------
# Ann on a phone too: no cookies, the session in every URL.
phone = Web()
phone.keep = lambda r: r
r = phone.req("POST", "/signin", {"email": "ann@example.org",
                                  "password": "correct horse"}, XHTML)
m = re.search(r"[?&]s=([a-z2-7]{26})", r.h("Location"))
ann_s = m.group(1) if m else ""
ok(r.status in (302, 303) and m, "Ann signs in on a phone (session in the URL)", r)
r = ann.get("/m/" + TOK)
ok(r.status == 200 and "<title>Preview</title>" in r.text and
   "Not sent yet. To +385917654321" in r.text and
   "/m/%s/send" % TOK in r.text and "/m/%s/edit" % TOK in r.text,
   "Ann sees her preview (HTML5): Send and Edit", r)
for accept, what in ((XHTML, "XHTML-MP"), (WML, "WML")):
    r = ann.get("/m/" + TOK, accept=accept)
    ok(r.status == 200 and "Not sent yet" in r.text and
       "/m/%s.3gp" % TOK in r.text and "/m/%s/send" % TOK in r.text,
       "... and in %s, with the 3GP link" % what, r)
    # A phone keeps no cookies: the session in the page's media links
    # is what lets it show its own preview.
    r = phone.req("GET", "/m/%s?s=%s" % (TOK, ann_s), accept=accept)
    links = [u.replace("&amp;", "&") for u in re.findall(
        r'(?:src|href)="%s(/m/%s\.(?:gif|wbmp|3gp|mp4)[^"]*)"' %
        (re.escape(BASE), TOK), r.text)]
    got = [(u, phone.req("GET", u, accept=accept).status) for u in links]
    ok(r.status == 200 and len(got) >= 2 and
       all(st == 200 for u, st in got),
       "... whose media links open on a phone without cookies (%s)" %
       what, got or r)
r = ann.get("/m/%s.gif" % TOK)
ok(r.status == 200 and r.body[:4] == b"GIF8", "... and its GIF", r)
r = ann.get("/m/%s/edit" % TOK)
ok(r.status == 200 and "Preview me, $5 &amp; &lt;all&gt;" in r.text and
   'value="+385917654321"' in r.text and
   re.search(r'<option value="en\+f3" selected', r.text) is not None,
   "Edit: compose with its text, recipient and voice", r)

# --- Send: the same media, delivered once -------------------------------------
mid, jobs0 = row("SELECT m.id, (SELECT count(*) FROM job WHERE message = m.id)"
                 " FROM message m WHERE token = ?", TOK)
r = ann.post("/m/%s/send" % TOK, {"csrf": ann.csrf})
ok(r.status == 303 and r.h("Location") == "%s/m/%s" % (BASE, TOK),
   "Send: 303 to the message", r)
p, state, nd = row("SELECT preview, state, ndeliveries FROM message WHERE id = ?", mid)
d = row("SELECT channel, address, state FROM delivery WHERE message = ?", mid)
jobs = row("SELECT count(*) FROM job WHERE message = ?", mid)[0]
ok(p == 0 and state == 2 and nd == 1 and d == ("sms", "+385917654321", "waiting"),
   "it is a message now, ready, with its delivery (%s)" % (d,))
ok(jobs == jobs0 == 1, "no second render: still %d job" % jobs)
r = ann.post("/m/%s/send" % TOK, {"csrf": ann.csrf})
ok(r.status == 404, "a preview is sent once", r)
r = bob.get("/m/" + TOK)
ok(r.status == 200, "sent, its link is a capability again", r)

# --- Compose's Preview, and the hour ----------------------------------------------
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321",
             "text": "Look first", "voice": "de", "preview": "1", "csrf": ann.csrf})
m = re.match(r"^%s/p/([a-z2-7]{26})$" % re.escape(BASE), r.h("Location") or "")
ok(r.status == 303 and m, "compose's Preview: 303 to its progress", r)
new = m.group(1) if m else ""
got = row("SELECT preview, voice, ndeliveries, (SELECT count(*) FROM delivery"
          " WHERE message = message.id), (SELECT count(*) FROM job WHERE"
          " message = message.id) FROM message WHERE token = ?", new)
ok(got == (1, "de", 0, 0, 1), "a preview: its voice, no delivery, one job", got)
ok(anon.get("/m/" + new).status == 404, "signed out, it is 404")
outbox = ann.get("/outbox")
ok(new not in outbox.text and "Look first" not in outbox.text,
   "not in the outbox", outbox)
stop(wapd)
db = sqlite3.connect(os.environ["DB"], timeout=10)
db.execute("UPDATE message SET created = created - 3601 WHERE token = ?", (new,))
db.commit()
db.close()
wapd = start()
for _ in range(100):
    if row("SELECT count(*) FROM message WHERE token = ?", new)[0] == 0:
        break
    time.sleep(0.1)
ok(row("SELECT count(*) FROM message WHERE token = ?", new)[0] == 0 and
   row("SELECT count(*) FROM message WHERE token = ?", TOK)[0] == 1,
   "after its hour an unsent preview is purged, a sent one stays")
stop(wapd)
sys.exit(done())
