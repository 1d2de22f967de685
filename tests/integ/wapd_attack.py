# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# wapd_attack.sh: what an outsider tries against wapd and the line
# protocol, each answered as it must be. Prints TAP.
import http.client
import os
import re
import socket
import sys
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import CookieJar, done, ok, Resp, wait_port  # noqa: E402
from linep_lib import Line  # noqa: E402

PW, PL, PH, PC = (int(os.environ[k]) for k in ("PW", "PL", "PH", "PC"))
SEED = dict(kv.split("=") for kv in os.environ["SEEDS"].split())
OWNER, OTHER = "+385990000001", "+385990000002"


def req(method, path, body=None, headers=None, port=PW, src="127.0.0.1"):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30,
                                   source_address=(src, 0))
    c.request(method, path, body=body, headers=headers or {})
    r = Resp(c.getresponse())
    c.close()
    return r


def raw(data, port=PW):
    s = socket.create_connection(("127.0.0.1", port), 10)
    s.sendall(data)
    out = b""
    try:
        while True:
            b = s.recv(65536)
            if not b:
                break
            out += b
    except socket.timeout:
        pass
    s.close()
    return out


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

    def post(self, path, form, csrf=True):
        hd = self.hd({"Content-Type": "application/x-www-form-urlencoded"})
        if csrf:
            form = dict(form, csrf=self.csrf)
        return self.keep(req("POST", path, urllib.parse.urlencode(form), hd))


def signin(n):
    w = Web()
    w.get("/signin")
    r = w.post("/signin", {"n": n, "pin": "1234"})
    w.get("/")
    return w, r


ok(wait_port(PW) and wait_port(PL), "wapd and the gateway listen")

# Cookies: HttpOnly, SameSite and, the public address being https,
# Secure even without secure-cookies.
r = req("GET", "/signin", headers={"Accept": "text/html"})
ck = r.h("Set-Cookie") or ""
ok("HttpOnly" in ck and "SameSite=Lax" in ck and "; Secure" in ck,
   "behind https every cookie is HttpOnly, SameSite=Lax, Secure", ck)
ok("frame-ancestors 'none'" in (r.h("Content-Security-Policy") or ""),
   "HTML pages carry a CSP with frame-ancestors 'none'")

# CSRF: a form without its token, or with another's, changes nothing.
w, r = signin(OWNER)
ok("lm" in w.jar, "the owner signs in", r)
ck = [v for k, v in r.headers.items() if k.lower() == "set-cookie"]
ok(all("; Secure" in c and "HttpOnly" in c for c in ck),
   "the session cookie is Secure and HttpOnly too", ck)
r = w.post("/send", {"c": SEED["PUBLIC"], "to": "+385911112222",
                     "text": "csrf"}, csrf=False)
ok(r.status == 403, "POST /send without the CSRF token: 403", r)
o, _ = signin(OTHER)
r = w.post("/send", {"c": SEED["PUBLIC"], "to": "+385911112222",
                     "text": "csrf", "csrf": o.csrf}, csrf=False)
ok(r.status == 403, "  with another session's token: 403", r)
r = req("POST", "/signin", urllib.parse.urlencode(
    {"n": OWNER, "pin": "1234"}),
    {"Content-Type": "application/x-www-form-urlencoded",
     "Accept": "text/html"})
ok(r.status == 403 and not (r.h("Set-Cookie") or "").startswith("lm="),
   "a cross-site sign-in form (no token cookie): 403, no session", r)

# The trusted MSISDN header counts only from msisdn-header-allow (the
# operator's WAP gateway, here 127.0.0.2): from anywhere else it would
# sign anyone in as any number.
hd = {"Accept": "text/html", "X-MSISDN": OTHER}
r = req("GET", "/c", headers=hd, src="127.0.0.2")
ok(r.status == 200 and "Secret of two" in r.text,
   "X-MSISDN from the WAP gateway's address signs its number in", r)
r = req("GET", "/c", headers=hd)
ok("Secret of two" not in r.text and "/signout" not in r.text,
   "X-MSISDN from another address is ignored", r.text[:300])
ok(any("msisdn-header-refused addr=127.0.0.1" in x for x in
       open(os.environ["LOGS"].split()[0], errors="replace")),
   "  and logged with the peer's address")

# Another user's private character, anonymous or signed in.
for who, jar in (("anonymous", Web()), ("another user", w)):
    for p in ("/c/%s/preview.gif" % SEED["PRIVATE"],
              "/compose?c=%s" % SEED["PRIVATE"]):
        r = jar.get(p)
        ok(r.status in (403, 404) or "Secret of two" not in r.text,
           "%s: %s shows nothing of it" % (who, p), r)
    r = jar.post("/c/%s/delete" % SEED["PRIVATE"], {})
    ok(r.status in (303, 403, 404) and "Secret of two" in
       o.get("/c").text, "%s cannot delete it" % who, r)
r = w.post("/send", {"c": SEED["PRIVATE"], "to": "+385911112222",
                     "text": "as yours"})
ok(r.status in (403, 404), "nor send with it", r)

# Traversal and garbage in media names and ids.
for p in ("/m/../../etc/passwd", "/m/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
          "/m/aaaaaaaaaaaaaaaaaaaaaaaaaa/../../livemail.db",
          "/c/1%2f..%2f..%2flivemail.db/preview.gif",
          "/m/aaaaaaaaaaaaaaaaaaaaaaaaaa.gif%00.txt",
          "/create/..%2f..%2flivemail.db/photo",
          "/c/-1/preview.gif", "/c/99999999999999999999/preview.gif"):
    r = req("GET", p)
    ok(r.status in (400, 404) and b"SQLite" not in r.body,
       "GET %s: %d, nothing of the store" % (p, r.status), r)
r = req("GET", "/" + "a" * 20000)
ok(r.status in (400, 404, 414, 431), "a 20000-byte path is refused", r)
r = req("POST", "/send", b"x" * (8 << 20),
        {"Content-Type": "application/x-www-form-urlencoded"})
ok(r.status in (403, 413), "an 8 MB form is refused", r)
r = raw(b"GET / HTTP/1.1\r\nHost: x\r\nX: a\rb\r\n\r\n")
ok(r == b"" or r.startswith(b"HTTP/1.1 400"), "a bare CR in a header: 400",
   r[:80])

# A raw path with spaces, quotes and tabs forges no log field.
raw(b'GET /a addr=6.6.6.6" user=1\tx HTTP/1.1\r\nHost: x\r\n'
    b'Connection: close\r\n\r\n')
raw(b'POST /signin HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n'
    b'Connection: close\r\n\r\n')
time.sleep(0.3)
wlog = open(os.environ["LOGS"].split()[0], errors="replace").read()
forged = [x for x in wlog.splitlines() if "6.6.6.6" in x]
ok(forged and all('path="/a addr=6.6.6.6\\" user=1\\x09x" addr=' in x
                  for x in forged),
   "wapd logs a request's raw path quoted as log.c does", forged)

# Markup in texts is escaped (XSLT output), never a live element.
c = Line(PL)
c.cmd("LOGIN %s 1234" % OWNER)
a = c.cmd("SEND %s +385911112222 <script>alert(1)</script>\"'&x"
          % SEED["PUBLIC"])
c.close()
ok(a.startswith("OK "), "a text with markup is sent", a)
tok = a[3:].strip()
r = req("GET", "/m/" + tok, headers={"Accept": "text/html"})
ok(r.status == 200 and "<script>alert" not in r.text and
   "&lt;script&gt;alert(1)" in r.text,
   "/m/TOKEN shows it escaped", r.text[:200])
r = req("GET", "/m/" + tok, headers={"Accept": "text/vnd.wap.wml"})
ok("<script>" not in r.text, "  in WML too", r.text[:200])
r = o.post("/m/%s/delete" % tok, {})
ok(o.get("/outbox").status == 200 and req("GET", "/m/" + tok).status == 200,
   "another user cannot delete the owner's message", r)
r = Web().post("/m/%s/delete" % tok, {})
ok(r.status == 403 and req("GET", "/m/" + tok).status == 200,
   "  nor can anyone signed out", r)

# The line protocol before LOGIN: nothing that acts for anyone.
c = Line(PL)
for v in ("SEND %s +385911112222 hi" % SEED["PUBLIC"], "MASK 10",
          "CREATE x 10"):
    # The bytes a MASK or CREATE announces follow it on the wire.
    c.send(v + "\r\n" + ("0123456789" if v[0] in "MC" else "") +
           ("2.1:1,1\r\n" if v[0] == "C" else ""))
    a = c.get()
    ok(a.startswith("ERR 401"), "before LOGIN: %s: ERR 401" % v.split()[0],
       a)
a = c.cmd("LOGIN %s 1234\rQUIT" % OWNER)
ok(not a.startswith("OK"), "a bare CR inside a line logs nobody in", a)
c.close()
c = Line(PL)
a = c.cmd("SEND %s +385911112222 x" % SEED["PRIVATE"])
ok(a.startswith("ERR 401"), "another's private character: ERR 401", a)
c.cmd("LOGIN %s 1234" % OWNER)
a = c.cmd("SEND %s +385911112222 x" % SEED["PRIVATE"])
ok(a.startswith("ERR 4"), "  signed in as someone else: refused", a)
c.close()

# The carrier hooks are not on the phones' listener.
for p in ("/kannel/mo?from=%2B385990000001&text=LIST", "/kannel/dlr?id=t1",
          "/mm7"):
    r = req("GET", p, port=PH)
    ok(r.status == 404, "-H %s: 404" % p.split("?")[0], r)

reports = [f for f in os.environ.get("LOGS", "").split()
           if re.search(r"AddressSanitizer|runtime error|LeakSanitizer",
                        open(f, errors="replace").read())]
ok(not reports, "no sanitizer report", reports)
done()
