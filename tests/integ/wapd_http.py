# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# The HTTP checks of wapd_http.sh against three running livemail-wapd:
# A (PA) the main one, B (PB) with a tiny request limit, C (PC) with rate
# limits off and X-MSISDN trusted. Prints TAP.
import http.client
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import db_lib  # noqa
from wapd_lib import (CookieJar, done, log_count, ok, Resp,  # noqa
                      wait_log, wait_port)

PA, PB, PC = int(os.environ["PA"]), int(os.environ["PB"]), int(os.environ["PC"])
SEED = dict(l.strip().split("=", 1) for l in open(os.environ["SEED"]) if "=" in l)
WML = "text/vnd.wap.wml"
XHTML = "application/vnd.wap.xhtml+xml"




def req(port, method, path, body=None, headers=None, accept=None, conn=None):
    hd = dict(headers or {})
    if accept is not None:
        hd["Accept"] = accept
    if isinstance(body, dict):
        body = urllib.parse.urlencode(body)
        hd.setdefault("Content-Type", "application/x-www-form-urlencoded")
    c = conn or http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    c.request(method, path, body=body, headers=hd)
    r = Resp(c.getresponse())
    if conn is None:
        c.close()
    return r


def get(port, path, **kw):
    return req(port, "GET", path, **kw)


def post(port, path, form, **kw):
    return req(port, "POST", path, body=form, **kw)


class Web(CookieJar):
    """A browser with cookies, on one daemon."""

    def __init__(self, port):
        CookieJar.__init__(self)
        self.port = port

    def get(self, path, extra=None):
        return self.keep(get(self.port, path, headers=self.hd(extra)))

    def post(self, path, form, extra=None):
        return self.keep(post(self.port, path, form, headers=self.hd(extra)))


def csrf_of(text):
    m = re.search(r'name="csrf" value="([a-z2-7]{26})"', text) or \
        re.search(r'<postfield name="csrf" value="([a-z2-7]{26})"', text)
    return m.group(1) if m else None


def session_of(location):
    m = re.search(r"[?&]s=([a-z2-7]{26})", location or "")
    return m.group(1) if m else None


def otp_mts(msisdn):
    """The SMS wapd queued for the gateway with msisdn's codes, oldest first."""
    return store_a("SELECT id, text, state FROM mt WHERE kind = 'otp'"
                   " AND dest = ? ORDER BY id", (msisdn,))


def store_a(sql, args=()):
    """sql's rows in A's store, SQLite or PostgreSQL (DB_URI_a)."""
    return db_lib.query(os.environ["DB_a"], sql, args,
                        os.environ.get("DB_URI_a"))


def otp_code(row):
    m = re.match(r"^LiveMail code: (\d{6})\. It expires in 10 minutes\.$",
                 row[1] if row else "")
    return m.group(1) if m else None


class PgListen:
    """Stand in for livemail-gateway on PostgreSQL: a psql LISTENing on
    the MT channel; recv() the payload of the first notification."""

    def __init__(self, uri):
        self.p = subprocess.Popen(["psql", "-X", "-q", uri],
                                  stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, text=True)
        self.p.stdin.write("LISTEN lm_mt;\n")
        self.p.stdin.flush()

    def recv(self, n):
        self.p.stdin.write("SELECT 1;\n")
        self.p.stdin.flush()
        end = time.time() + 5
        while time.time() < end:
            line = self.p.stdout.readline()
            m = re.search(r'notification "lm_mt" with payload "(\d+)"', line)
            if m:
                return ("mt " + m.group(1)).encode()
        raise OSError("no notification on lm_mt")

    def close(self):
        self.p.stdin.close()
        self.p.wait()


def gateway_socket():
    """Stand in for livemail-gateway: its socket in A's notify folder."""
    if os.environ.get("DB_URI_a"):
        return PgListen(os.environ["DB_URI_a"]), None
    d = os.path.join(os.path.dirname(os.environ["DB_a"]), "notify")
    os.makedirs(d, mode=0o700, exist_ok=True)
    path = os.path.join(d, "gateway-%d.sock" % os.getpid())
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.bind(path)
    s.settimeout(5)
    return s, path


def links(text):
    return re.findall(r'(?:href|src|action|ontimer)="([^"]*)"', text)


for p in (PA, PB, PC):
    ok(wait_port(p), "livemail-wapd listens on %d" % p)
A = PA
BASE = "http://127.0.0.1:%d" % A

# --- Negotiation ----------------------------------------------------------
r = get(A, "/", accept="*/*, text/vnd.wap.wml")
ok(r.status == 200 and r.h("Content-Type") == WML + "; charset=utf-8",
   "*/*, text/vnd.wap.wml gets WML with charset", r)
ok("Accept" in r.h("Vary") and "User-Agent" in r.h("Vary"), "Vary names what chose it", r)
ok(r.text.startswith("<?xml") and "<!DOCTYPE wml" in r.text, "a WML deck", r)
r = get(A, "/", accept="*/*")
ok(r.h("Content-Type") == "text/html; charset=utf-8", "*/* alone gets HTML", r)
r = get(A, "/")
ok(r.h("Content-Type") == "text/html; charset=utf-8", "no Accept gets HTML", r)
r = get(A, "/", accept="application/vnd.wap.xhtml+xml, text/html, */*")
ok(r.h("Content-Type") == XHTML + "; charset=utf-8", "XHTML-MP by Accept", r)
r = get(A, "/", accept="*/*", headers={"User-Agent": "Nokia7110/1.0 (05.01)"})
ok(r.h("Content-Type").startswith(WML), "WML by User-Agent", r)
r = get(A, "/", accept="*/*", headers={
    "X-Wap-Profile": '"http://nds1.nds.nokia.com/uaprof/N6600r100.xml"'})
ok(r.h("Content-Type").startswith(XHTML), "XHTML-MP by UAProf (never fetched)", r)
bad = [u for u in links(get(A, "/c").text) if not u.startswith(BASE)]
ok(not bad, "every link starts with base-url", bad)

# --- Web sessions (cookies) and CSRF ---------------------------------------
ann = Web(A)
r = ann.get("/signin")
form = csrf_of(r.text)
ok(form is not None and "lmf" in ann.jar and ann.jar["lmf"] == form,
   "anonymous web form carries its cookie's token", r)
ok("HttpOnly" in r.h("Set-Cookie") and "SameSite=Lax" in r.h("Set-Cookie"),
   "form cookie is HttpOnly SameSite=Lax", r)
r = post(A, "/signin", {"email": "ann@example.org", "password": "correct horse"},
         accept="text/html")
ok(r.status == 403, "web sign-in without form token refused (login CSRF)", r)
r = ann.post("/signin", {"email": "ann@example.org", "password": "correct horse",
                         "csrf": "a" * 26})
ok(r.status == 403, "web sign-in with a wrong token refused", r)
r = ann.post("/signin", {"email": "ann@example.org", "password": "wrong password",
                         "csrf": form})
ok(r.status == 401 and "Wrong" in r.text, "wrong password: 401 and the form again", r)
r = ann.post("/signin", {"email": "ANN@example.org", "password": "correct horse",
                         "csrf": form})
cookie = r.h("Set-Cookie")
ok(r.status == 303 and r.h("Location") == BASE + "/", "web sign-in: 303 home", r)
ok(cookie.startswith("lm=") and "HttpOnly" in cookie and "SameSite=Lax" in cookie,
   "session cookie HttpOnly SameSite=Lax", cookie)
r = ann.get("/")
ok("+385911234567" in r.text and not re.search(r"[?&]s=", r.text),
   "signed in; no session in URLs", re.findall(r".{40}[?&]s=.{30}", r.text))
ann_csrf = csrf_of(r.text)
ok(ann_csrf is not None and ann_csrf != form, "signed-in forms carry the session's token", r)
r = get(A, "/?s=" + ann.jar["lm"], accept=WML)
ok(ann.jar["lm"] not in r.text and "Sign in" in r.text,
   "a cookie session is not accepted in the URL", r)

# --- WAP sessions (in the URL) ---------------------------------------------
r = post(A, "/signin", {"n": "+385917654321", "pin": "9876"}, accept=WML)
bob_s = session_of(r.h("Location"))
ok(r.status == 302 and bob_s is not None, "WAP sign-in: 302 with a URL session", r)
r = get(A, "/?s=%s" % bob_s, accept=WML)
ok(r.status == 200 and "+385917654321" in r.text, "URL session signs the deck in", r)
bad = [u for u in links(r.text) if "s=" + bob_s not in u]
ok(not bad, "every link of the deck carries the session", bad)
bob_csrf = csrf_of(r.text)
r = get(A, "/", headers={"Cookie": "lm=" + bob_s})
ok("+385917654321" not in r.text, "a URL session is not accepted as a cookie", r)
r = post(A, "/signin", {"n": "385917654321", "pin": "1111"}, accept=WML)
ok(r.status == 401, "wrong PIN: 401", r)

# --- Sign-up with a one-time code ------------------------------------------
gw_sock, gw_path = gateway_socket()
r = post(A, "/signup", {"n": "+38598111222", "pin": "2468"}, accept=WML)
ok(r.status == 302 and "/verify?n=%2B38598111222&p=" in r.h("Location"),
   "WAP sign-up goes to the code, on a page of its own", r)
vpath = "/verify" + r.h("Location").split("/verify", 1)[-1]
r = get(A, vpath, accept=WML)
ok(r.status == 200 and vpath.split("?")[1].replace("&", "&amp;") in r.text,
   "the code's page carries its nonce in the form", r)
mts = otp_mts("+38598111222")
ok(len(mts) == 1 and mts[0][2] == "waiting" and otp_code(mts[0]),
   "one SMS of kind otp to the number is queued, its text the code", mts)
otp_codes = [otp_code(mts[0])] if mts else []
try:
    woke = gw_sock.recv(200).decode()
except OSError as e:
    woke = repr(e)
ok(mts and woke == "mt %d" % mts[0][0], "the gateway is woken: \"%s\"" % woke)
r = post(A, "/signin", {"n": "+38598111222", "pin": "2468"}, accept=WML)
ok(r.status == 429 and "A code went out" in r.text,
   "an unverified number signs in only through a code: the pending one", r)
mts = otp_mts("+38598111222")
ok(len(mts) == 1, "... with the code still pending: no second SMS within "
   "code-interval", mts)
code = otp_code(mts[-1]) if mts else None
otp_codes.append(code)
wrong = "%06d" % ((int(code or 0) + 1) % 1000000)
r = post(A, vpath, {"code": wrong}, accept=WML)
ok(r.status == 400, "wrong code refused", r)
r = post(A, "/verify?n=%2B38598111222", {"code": code}, accept=WML)
ok(r.status == 400, "the right code without the page that asked for it "
   "refused", r)
r = post(A, vpath, {"code": code}, accept=WML)
ok(r.status == 302 and session_of(r.h("Location")), "right code: signed in", r)
r = post(A, vpath, {"code": code}, accept=WML)
ok(r.status == 400, "a code works once", r)
gw_sock.close()
if gw_path:
    os.unlink(gw_path)
r = post(A, "/signup", {"n": "+385911234567", "pin": "1234"}, accept=WML)
ok(r.status == 409, "sign-up of a verified number: 409", r)
web = Web(A)
f = csrf_of(web.get("/signup").text)
r = web.post("/signup", {"email": "new@example.org", "password": "long enough",
                         "csrf": f})
ok(r.status == 202 and not web.jar.get("lm"),
   "web sign-up with e-mail and password: a link to prove it first", r)
cli = subprocess.run([os.path.join(os.environ["top_builddir"], "livemail"),
                      "-f", os.environ["CONF_a"],
                      "-D", os.path.dirname(os.environ["DB_a"]), "user",
                      "verify", "--email", "new@example.org"],
                     capture_output=True, text=True)
f = csrf_of(web.get("/signin").text)
r = web.post("/signin", {"email": "new@example.org", "password": "long enough",
                         "csrf": f})
ok(cli.returncode == 0 and r.status == 303 and web.jar.get("lm"),
   "proved by hand, it signs in", (cli.stderr, r))

# --- CSRF on signed-in forms -------------------------------------------------
r = post(A, "/send?s=%s&c=%s" % (bob_s, SEED["CHAR_BOB"]),
         {"to": "+385911234567", "text": "hi"}, accept=WML)
ok(r.status == 403, "send without the form token refused", r)
r = post(A, "/send?s=%s&c=%s" % (bob_s, SEED["CHAR_BOB"]),
         {"to": "+385911234567", "text": "hi", "csrf": ann_csrf}, accept=WML)
ok(r.status == 403, "send with another session's token refused", r)
r = post(A, "/send?c=%s" % SEED["CHAR_BOB"], {"to": "+385911234567", "text": "hi",
                                              "csrf": ann_csrf})
ok(r.status == 403, "send without a session refused", r)

# --- Ownership -----------------------------------------------------------------
r = ann.get("/c")
ok("Secret $5" in r.text and "Hidden" not in r.text,
   "Ann lists her private character, not Bob's", r)
deck, path = "", "/c?s=" + bob_s
for _ in range(10):
    r = get(A, path, accept=WML)
    deck += r.text
    m = re.search(r'href="%s(/c\?o=\d+&amp;s=[a-z2-7]+)">More' % BASE, r.text)
    if not m:
        break
    path = m.group(1).replace("&amp;", "&")
ok("Hidden" in deck and "Secret" not in deck, "Bob the other way round (all decks)", r)
r = get(A, "/c")
ok("Hidden" not in r.text and "Secret" not in r.text, "anonymous: public ones only", r)
allnames = "".join(get(A, "/c?o=%d" % o).text for o in range(0, 40, 20))
ok("Hidden" not in allnames and "Secret" not in allnames, "... on every page", r)
r = get(A, "/compose?c=%s&s=%s" % (SEED["CHAR_SECRET"], bob_s), accept=WML)
ok(r.status == 404, "Bob cannot compose with Ann's private character", r)
r = post(A, "/send?s=%s&c=%s" % (bob_s, SEED["CHAR_SECRET"]),
         {"to": "+385911234567", "text": "hi", "csrf": bob_csrf}, accept=WML)
ok(r.status == 404, "... nor send with it", r)
r = get(A, "/c/%s/preview.gif?s=%s" % (SEED["CHAR_SECRET"], bob_s))
ok(r.status == 404, "... nor see its preview", r)
r = ann.get("/c/%s/preview.gif" % SEED["CHAR_SECRET"])
ok(r.status == 200 and r.h("Content-Type") == "image/gif" and
   r.h("Cache-Control").startswith("private"), "Ann sees her private preview", r)
r = get(A, "/c/%s/preview.wbmp" % SEED["CHAR_HIDDEN"])
ok(r.status == 404, "anonymous: no private preview", r)
r = get(A, "/c/%s/preview.wbmp" % SEED["CHAR_ANN"])
ok(r.status == 200 and r.h("Content-Type") == "image/vnd.wap.wbmp" and
   r.h("Cache-Control").startswith("public"), "public WBMP preview", r)
r = post(A, "/c/%s/delete?s=%s" % (SEED["CHAR_ANN"], bob_s), {"csrf": bob_csrf},
         accept=WML)
ok(r.status == 403, "Bob cannot delete Ann's character", r)
r = post(A, "/c/%s/delete?s=%s" % (SEED["CHAR_SECRET"], bob_s), {"csrf": bob_csrf},
         accept=WML)
ok(r.status == 404, "... and her private one does not exist for him", r)
ok("Ann" in get(A, "/c").text, "Ann's character is still there")
r = post(A, "/m/%s/delete?s=%s" % (SEED["TOK_ready"], bob_s), {"csrf": bob_csrf},
         accept=WML)
ok(r.status == 403, "Bob cannot delete a message Ann sent", r)
for path in ("/m/" + "a" * 26, "/p/" + "a" * 26, "/m/abc", "/m/%s.gif" % ("b" * 26),
             "/m/" + SEED["TOK_ready"][:-1] +
             ("b" if SEED["TOK_ready"][-1] == "a" else "a")):
    r = get(A, path)
    ok(r.status == 404, "guessing %s: 404" % path, r)
r = get(A, "/inbox?s=" + bob_s, accept=WML)
ok(r.status == 200 and "Hello Bob" in r.text, "Bob's inbox has Ann's message", r)
r = get(A, "/outbox?s=" + bob_s, accept=WML)
ok("Hello Bob" not in r.text and "Hi Ann" in r.text, "Bob's outbox has only his", r)
r = get(A, "/inbox")
ok(r.status == 403, "no inbox without signing in", r)

# --- Send and progress -----------------------------------------------------
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321",
                                              "text": "Price $5 & more", "csrf": ann_csrf})
loc = r.h("Location")
tok = re.search(r"/p/([a-z2-7]{26})$", loc)
ok(r.status == 303 and tok, "send: 303 to the progress page", r)
tok = tok.group(1) if tok else ""
db = db_lib.connect(os.environ["DB_a"], os.environ.get("DB_URI_a"))
row = db.execute("SELECT m.text, j.state FROM message m JOIN job j ON j.message = m.id"
                 " WHERE m.token = ?", (tok,)).fetchone()
ok(row is not None and row[0] == "Price $5 & more" and row[1] == 0,
   "the message and its job are in the store before the answer", row)
r = ann.get("/p/" + tok)
ok(r.status == 200 and 'http-equiv="refresh"' in r.text and "Waiting" in r.text,
   "progress page refreshes itself", r)
r = get(A, "/p/%s?s=%s" % (tok, bob_s), accept=WML)
ok("<timer" in r.text and "ontimer=" in r.text, "WML progress deck has a timer", r)
db.execute("UPDATE message SET state = 2, progress = 100 WHERE token = ?", (tok,))
db.commit()
r = get(A, "/p/" + tok)
ok("refresh" not in r.text and "Ready" in r.text, "no refresh once ready", r)
r = get(A, "/m/%s" % tok, accept=WML)
ok("Price $$5 &amp; more" in r.text, "'$' doubled in WML", r)
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "12", "text": "x", "csrf": ann_csrf})
ok(r.status == 400 and "country code" in r.text, "bad recipient: 400 with the form", r)
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321", "text": "",
                                              "csrf": ann_csrf})
ok(r.status == 400, "empty text: 400", r)

# --- Voices: the compose pages offer a short list; /send keeps the choice --------
row = db.execute("SELECT voice FROM message WHERE token = ?", (tok,)).fetchone()
ok(row is not None and row[0] == "en", "no voice chosen: default-voice (en)", row)
for acc, name in ((None, "HTML5"), (XHTML, "XHTML-MP"), (WML, "WML")):
    r = ann.get("/compose?c=%s" % SEED["CHAR_ANN"], extra={"Accept": acc} if acc else None)
    sel = re.search(r'<select[^>]*name="voice"[^>]*>(.*?)</select>', r.text, re.S)
    opts = re.findall(r'<option value="([^"]*)"[^>]*>\s*([^<]*?)\s*</option>',
                      sel.group(1) if sel else "")
    ok(r.status == 200 and len(opts) > 10 and opts[0][0] == "" and
       ("en+f3", "English (UK), female") in opts and ("hr", "Croatian, male") in opts,
       "%s compose: a voice menu, the usual voice first" % name, opts[:3])
r = ann.get("/compose?c=%s" % SEED["CHAR_ANN"], extra={"Accept": WML})
ok('<postfield name="voice" value="$(voice)"/>' in r.text, "WML compose posts the voice", r)
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321", "text": "Bonjour",
                                              "voice": "fr+f3", "csrf": ann_csrf})
tv = re.search(r"/p/([a-z2-7]{26})$", r.h("Location") or "")
row = db.execute("SELECT voice FROM message WHERE token = ?",
                 (tv.group(1) if tv else "",)).fetchone()
ok(r.status == 303 and row is not None and row[0] == "fr+f3",
   "send with voice=fr+f3: the message keeps it for renderd", row)
n0 = db.execute("SELECT count(*) FROM message").fetchone()[0]
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321", "text": "Qapla",
                                              "voice": "klingonx", "csrf": ann_csrf})
ok(r.status == 400 and 'Unknown voice "klingonx"' in r.text and "Qapla" in r.text and
   db.execute("SELECT count(*) FROM message").fetchone()[0] == n0,
   "an unknown voice: 400 naming it, the form kept, nothing stored", r)
r = ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321", "text": "x",
                                              "voice": "<b>" + "x" * 300, "csrf": ann_csrf})
ok(r.status == 400 and 'Unknown voice "?"' in r.text and "<b>" not in r.text,
   "a voice that is no word is not echoed", r)

# --- The page cache follows the store exactly ---------------------------------
r1 = get(A, "/c?o=20")
r2 = get(A, "/c?o=20")
ok(r1.text == r2.text and "Zelda" not in r1.text, "the character list, twice (cached)")
db.execute("INSERT INTO character (owner, name, public, created) VALUES (?, 'Zelda', 1, 0)",
           (int(SEED["ANN_ID"]),))
db.commit()
r = get(A, "/c?o=20")
ok("Zelda" in r.text, "a character another process adds shows at once", r)
db.execute("UPDATE character SET name = 'Zorro' WHERE name = 'Zelda'")
db.commit()
r = get(A, "/c?o=20")
ok("Zorro" in r.text and "Zelda" not in r.text, "... and so does a rename", r)
db.execute("UPDATE character SET public = 0 WHERE name = 'Zorro'")
db.commit()
r = get(A, "/c?o=20")
ok("Zorro" not in r.text, "... and making it private", r)

# --- Media ------------------------------------------------------------------
t = SEED["TOK_ready"]
r = get(A, "/m/%s.gif" % t)
etag = r.h("ETag")
ok(r.status == 200 and r.h("Content-Type") == "image/gif" and r.body[:6] == b"GIF89a",
   "GIF by capability URL", r)
ok(re.match(r'^"[a-z2-7]{26}"$', etag) and "max-age" in r.h("Cache-Control"),
   "ETag and Cache-Control", r)
r = get(A, "/m/%s.gif" % t, headers={"If-None-Match": etag})
ok(r.status == 304 and r.body == b"", "If-None-Match: 304", r)
r = get(A, "/m/%s.gif" % t, headers={"If-None-Match": '"other"'})
ok(r.status == 200, "another ETag: 200", r)
r = get(A, "/m/%s.mp4" % t, headers={"Range": "bytes=0-99"})
ok(r.status == 206 and r.h("Content-Range") == "bytes 0-99/20000" and
   r.body == bytes(i % 251 for i in range(100)), "Range: 206 with the right bytes", r)
r = get(A, "/m/%s.mp4" % t, headers={"Range": "bytes=-10"})
ok(r.status == 206 and r.body == bytes(i % 251 for i in range(19990, 20000)),
   "suffix range", r)
r = get(A, "/m/%s.3gp" % t, headers={"Range": "bytes=30000-"})
ok(r.status == 416 and r.h("Content-Range") == "bytes */20000", "past the end: 416", r)
r = get(A, "/m/%s.mp4" % t, headers={"Range": "bytes=0-99", "If-Range": '"old"'})
ok(r.status == 200 and len(r.body) == 20000, "If-Range of another version: all", r)
for ext, mime in (("3gp", "video/3gpp"), ("mp4", "video/mp4"), ("wav", "audio/wav"),
                  ("wbmp", "image/vnd.wap.wbmp")):
    r = get(A, "/m/%s.%s" % (t, ext))
    ok(r.status == 200 and r.h("Content-Type") == mime and
       r.h("Accept-Ranges") == "bytes", ".%s is %s" % (ext, mime), r)
ok(get(A, "/m/%s.png" % t).status == 404, "media not made yet: 404")
ok(get(A, "/m/%s.exe" % t).status == 404, "unknown extension: 404")
r = req(A, "HEAD", "/m/%s.mp4" % t)
ok(r.status == 200 and r.h("Content-Length") == "20000" and r.body == b"",
   "HEAD: the length, no body", r)
r = get(A, "/m/" + t)
ok("/m/%s.gif" % t in r.text and "/m/%s.mp4" % t in r.text, "message page links its media", r)

# --- Limits and connections ----------------------------------------------------
r = post(A, "/signin", "n=" + "1" * 100000, accept=WML,
         headers={"Content-Type": "application/x-www-form-urlencoded"})
ok(r.status == 413, "a 100 kB form: 413", r)
try:
    r = post(A, "/signin", "n=" + "1" * 1200000, accept=WML,
             headers={"Content-Type": "application/x-www-form-urlencoded"})
    st = r.status
except (ConnectionError, http.client.HTTPException, OSError):
    st = "closed"
ok(st in (413, "closed"), "a body over max-body refused (%s)" % st)
c = http.client.HTTPConnection("127.0.0.1", A, timeout=10)
r1 = req(A, "GET", "/", conn=c)
sock1 = c.sock
r2 = req(A, "GET", "/c", conn=c)
ok(r1.status == 200 and r2.status == 200 and c.sock is sock1 and sock1 is not None,
   "keep-alive: two requests on one connection")
c.close()
r = get(A, "/nope")
ok(r.status == 404 and "no such page" in r.text, "unknown path: 404 page", r)
r = req(A, "POST", "/c", body={})
ok(r.status == 405 and "GET" in r.h("Allow"), "wrong method: 405 with Allow", r)
r = req(A, "PUT", "/")
ok(r.status in (405, 501), "PUT refused (%d)" % r.status)

# Messages: 3 an hour per account (A); Ann sent two above (one with a voice).
codes = [ann.post("/send?c=%s" % SEED["CHAR_ANN"], {"to": "+385917654321",
                                                   "text": "n%d" % i, "csrf": ann_csrf}).status
         for i in range(2)]
ok(codes == [303, 429], "message rate limit: 429 (%s)" % codes)
# B: logins 3 and requests 8 a minute per address.
codes = [post(PB, "/signin", {"n": "+385911234567", "pin": "0000"}, accept=WML).status
         for _ in range(4)]
ok(codes == [401, 401, 401, 429], "login rate limit: 429 (%s)" % codes)
codes = [get(PB, "/").status for _ in range(5)]
ok(codes == [200] * 4 + [429], "request rate limit: 429 (%s)" % codes)
# C: limits off.
codes = [get(PC, "/").status for _ in range(8)]
codes += [post(PC, "/signin", {"n": "+385911234567", "pin": "0000"},
               accept=WML).status for _ in range(4)]
ok(429 not in codes, "rate-limits no: no 429 (%s)" % codes)

# --- Trusted MSISDN header (C) ---------------------------------------------------
r = get(PC, "/", accept=WML, headers={"X-MSISDN": "385911234567",
                                      "User-Agent": "Nokia7110/1.0"})
s = re.search(r"s=([a-z2-7]{26})", r.text)
ok(r.status == 200 and "+385911234567" in r.text and s, "X-MSISDN signs Ann in", r)
r2 = get(PC, "/c?s=" + (s.group(1) if s else ""), accept=WML,
         headers={"X-MSISDN": "385911234567"})
ok("Secret" in r2.text and s.group(1) in r2.text, "... keeping its session", r2)
r3 = get(PC, "/", accept=WML, headers={"X-MSISDN": "385911234567"})
# Sessions are stored as hashes: an old one's token cannot be handed out.
s3 = re.search(r"s=([a-z2-7]{26})", r3.text)
ok(r3.status == 200 and "+385911234567" in r3.text and s3 and
   get(PC, "/c?s=" + s3.group(1), accept=WML).status == 200,
   "a bookmark without s= signs in with a fresh session", r3)
r = get(PC, "/", accept=WML, headers={"X-MSISDN": "+38599000111"})
ok("+38599000111" in r.text, "a new number gets an account", r)
r = get(PA, "/", accept=WML, headers={"X-MSISDN": "+385911234567"})
ok("+385911234567" not in r.text, "the header is ignored where not configured", r)

# --- SIGTERM with an action in flight ---------------------------------------------
res = {}


def slow_signup():
    try:
        res["r"] = post(A, "/signup", {"n": "+38598777666", "pin": "1357"}, accept=WML)
    except Exception as e:  # noqa: BLE001
        res["e"] = e


w = log_count(os.environ["LOG_a"], " path=/signup ")
th = threading.Thread(target=slow_signup)
th.start()
wait_log(os.environ["LOG_a"], " path=/signup ", w)
os.kill(int(os.environ["PID_a"]), signal.SIGTERM)
th.join(15)
r = res.get("r")
ok(r is not None and r.status == 302, "SIGTERM: the action in flight is answered",
   res.get("e") or r)
end = time.time() + 10
while time.time() < end and "livemail-wapd stopped" not in open(
        os.environ["LOG_a"], encoding="utf-8", errors="replace").read():
    time.sleep(0.05)
ok(not wait_port(A, 0.3), "... and the daemon is gone")
log = open(os.environ["LOG_a"], encoding="utf-8", errors="replace").read()
ok("wapd stopped" in log, "it logged its stop", log[-400:])
leaks = [l for l in log.splitlines() if "code=" in l or any(
    c and re.search(r"(?<!\d)%s(?!\d)" % c, l) for c in otp_codes)]
ok(otp_codes and None not in otp_codes and "otp-issued msisdn=+38598111222 mt=" in log and
   not leaks, "no log line (-v) holds a one-time code", leaks)
db = db_lib.connect(os.environ["DB_a"], os.environ.get("DB_URI_a"))
ok(db.execute("SELECT count(*) FROM user WHERE msisdn = '+38598777666'").fetchone()[0] == 1,
   "what it accepted is in the store")

sys.exit(done())
