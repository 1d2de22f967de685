# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# The checks of wapd_create.sh against one running livemail-wapd (PORT,
# data folder DATA): character creation on the web, deleting, the
# scripts and the long poll. Prints TAP.
import glob
import http.client
import os
import re
import signal
import socket
import sqlite3
import struct
import subprocess
import sys
import threading
import time
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import CookieJar, done, log_count, ok, Resp, wait_log  # noqa

PORT = int(os.environ["PORT"])
DATA = os.environ["DATA"]
LOG = os.environ["LOG"]
PHOTOS = os.environ["PHOTOS"]
BASE = "http://127.0.0.1:%d" % PORT
SECRET = b"GPS-SECRET-45.8150N-15.9819E"



def req(method, path, body=None, headers=None, timeout=15):
    c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=timeout)
    t0 = time.time()
    c.request(method, path, body=body, headers=headers or {})
    r = Resp(c.getresponse(), t0)
    c.close()
    return r


class Web(CookieJar):
    """A browser with cookies."""

    def get(self, path, extra=None, **kw):
        return self.keep(req("GET", path, headers=self.hd(extra), **kw))

    def post(self, path, form, extra=None):
        hd = self.hd(extra)
        hd["Content-Type"] = "application/x-www-form-urlencoded"
        return self.keep(req("POST", path, urllib.parse.urlencode(form), hd))

    def upload(self, fields, files, ctype=None, raw=None):
        bnd = "----LiveMailTestBoundary7Q2x"
        body = raw
        if body is None:
            body = b""
            for k, v in fields.items():
                body += ("--%s\r\nContent-Disposition: form-data; name=\"%s\""
                         "\r\n\r\n%s\r\n" % (bnd, k, v)).encode()
            for k, (fname, data) in files.items():
                body += ("--%s\r\nContent-Disposition: form-data; name=\"%s\"; "
                         "filename=\"%s\"\r\nContent-Type: image/jpeg\r\n\r\n"
                         % (bnd, k, fname)).encode() + data + b"\r\n"
            body += ("--%s--\r\n" % bnd).encode()
        hd = self.hd()
        hd["Content-Type"] = ctype or "multipart/form-data; boundary=" + bnd
        # The first photo loads the landmark model (issue 17): 1.5 s,
        # more on a loaded machine.
        return self.keep(req("POST", "/create", body, hd, timeout=60))


def csrf_of(text):
    m = re.search(r'name="csrf" value="([a-z2-7]{26})"', text)
    return m.group(1) if m else None


def signup(email):
    """Sign up, prove the address by hand (livemail user verify, as an
    operator without a mail relay does), sign in."""
    w = Web()
    f = csrf_of(w.get("/signup").text)
    r = w.post("/signup", {"email": email, "password": "long enough pw",
                           "csrf": f})
    v = subprocess.run([os.path.join(os.environ["top_builddir"], "livemail"),
                        "-D", DATA, "user", "verify", "--email", email],
                       capture_output=True, text=True)
    f = csrf_of(w.get("/signin").text)
    r = w.post("/signin", {"email": email, "password": "long enough pw",
                           "csrf": f})
    if v.returncode != 0:
        r.status = -v.returncode
    w.csrf = csrf_of(w.get("/").text)
    return w, r


def with_exif_gps(jpeg):
    """The JPEG with an Exif APP1 carrying GPS tags and SECRET (TIFF 6.0,
    Exif 2.3: IFD0 with ImageDescription and a GPSInfo IFD)."""
    le = "<"
    desc = SECRET + b"\0"
    # TIFF header, IFD0 (2 entries) at 8, GPS IFD after it, then data.
    ifd0 = 8
    gps = ifd0 + 2 + 2 * 12 + 4
    gps_n = 2
    data = gps + 2 + gps_n * 12 + 4
    desc_off = data
    lat_off = desc_off + len(desc)
    t = b"II*\0" + struct.pack(le + "I", ifd0)
    t += struct.pack(le + "H", 2)
    t += struct.pack(le + "HHII", 0x010E, 2, len(desc), desc_off)
    t += struct.pack(le + "HHII", 0x8825, 4, 1, gps)
    t += struct.pack(le + "I", 0)
    t += struct.pack(le + "H", gps_n)
    t += struct.pack(le + "HHI", 0x0001, 2, 2) + b"N\0\0\0"
    t += struct.pack(le + "HHII", 0x0002, 5, 3, lat_off)
    t += struct.pack(le + "I", 0)
    t += desc + struct.pack(le + "IIIIII", 45, 1, 48, 1, 54, 1)
    app1 = b"Exif\0\0" + t
    seg = b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1
    return jpeg[:2] + seg + jpeg[2:]


def sof_size(jpeg):
    i = 2
    while i < len(jpeg) - 9:
        if jpeg[i] != 0xFF:
            return None
        marker = jpeg[i + 1]
        seglen = struct.unpack(">H", jpeg[i + 2:i + 4])[0]
        if marker in (0xC0, 0xC1, 0xC2):
            h, w = struct.unpack(">HH", jpeg[i + 5:i + 9])
            return w, h
        i += 2 + seglen
    return None


def png_size(png):
    return struct.unpack(">II", png[16:24]) if png[:8] == b"\x89PNG\r\n\x1a\n" else None


def points(text):
    m = re.search(r'<textarea[^>]*name="mask"[^>]*>(.*?)</textarea>', text, re.S)
    raw = m.group(1) if m else ""
    raw = raw.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")
    pts = {}
    for line in raw.splitlines():
        f = line.split("#", 1)[0].split()
        if len(f) == 3:
            pts[f[0]] = (float(f[1]), float(f[2]))
    return raw, pts


def mask_text(pts):
    return "".join("%s %.2f %.2f\n" % (k, v[0], v[1]) for k, v in pts.items())


def stored_files():
    out = []
    for root, _, files in os.walk(DATA):
        for f in files:
            if f.endswith(".sock"):
                continue
            out.append(os.path.join(root, f))
    return out


def notify_all(token):
    sent = 0
    for path in glob.glob(os.path.join(DATA, "notify", "*.sock")):
        s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        try:
            s.sendto(token.encode(), path)
            sent += 1
        except OSError:
            pass
        s.close()
    return sent


ann, r = signup("ann@example.org")
ok(r.status == 303 and "lm" in ann.jar, "Ann signs up on the web", r)
bob, r = signup("bob@example.org")
ok(r.status == 303 and ann.csrf and bob.csrf, "so does Bob", r)

# --- The upload form ---------------------------------------------------------
r = req("GET", "/create", headers={"Accept": "text/html"})
ok(r.status == 403 and "Sign in" in r.text, "GET /create signed out: 403 and a link", r)
r = req("GET", "/create", headers={"Accept": "text/vnd.wap.wml"})
ok("made on the web" in r.text and r.h("Content-Type").startswith("text/vnd.wap.wml"),
   "a WAP phone is sent to the web", r)
r = ann.get("/create")
ok(r.status == 200 and 'enctype="multipart/form-data"' in r.text and
   'type="file" name="photo"' in r.text and "200 kB at most" in r.text,
   "the upload form: multipart, a file input, the size it takes", r)
ok("/create" in ann.get("/c").text and "/create" in ann.get("/").text,
   "the character list and home link to it")

jpeg = open(os.path.join(PHOTOS, "astronaut-256.jpg"), "rb").read()
gps_jpeg = with_exif_gps(jpeg)
ok(SECRET in gps_jpeg and b"Exif" in gps_jpeg, "a test photo with EXIF GPS tags")

# --- Bad uploads ---------------------------------------------------------------
r = ann.upload({"name": "X"}, {"photo": ("a.jpg", jpeg)})
ok(r.status == 403 and "expired" in r.text, "upload without its form token: 403", r)
r = ann.upload({"name": "X", "csrf": bob.csrf}, {"photo": ("a.jpg", jpeg)})
ok(r.status == 403, "upload with another session's token: 403", r)
r = req("POST", "/create", urllib.parse.urlencode({"name": "X", "csrf": ann.csrf}),
        ann.hd({"Content-Type": "application/x-www-form-urlencoded"}))
ok(r.status == 415 and "with this form" in r.text, "an urlencoded upload: 415", r)
r = bob.upload({"name": "X", "csrf": ann.csrf}, {"photo": ("a.jpg", jpeg)})
ok(r.status == 403, "Bob with Ann's token: 403", r)
r = req("POST", "/create", b"--x\r\n", {"Accept": "text/html",
        "Content-Type": "multipart/form-data; boundary=x"})
ok(r.status == 403, "signed out: 403", r)
r = ann.upload({"name": "X", "csrf": ann.csrf}, {})
ok(r.status == 400 and "Choose a photo" in r.text, "no photo: 400", r)
r = ann.upload({"name": "", "csrf": ann.csrf}, {"photo": ("a.jpg", jpeg)})
ok(r.status == 400 and "name" in r.text, "no name: 400", r)
r = ann.upload({"name": "Txt", "csrf": ann.csrf},
               {"photo": ("n.txt", open(os.path.join(PHOTOS, "not-an-image.txt"),
                                        "rb").read())})
ok(r.status == 400 and "cannot be used" in r.text and 'value="Txt"' in r.text,
   "not an image: 400 with the reason, the form kept", r)
r = ann.upload({"name": "Big", "csrf": ann.csrf}, {"photo": ("b.jpg", jpeg + b"\0" * 210000)})
ok(r.status == 413 and "200 kB at most" in r.text, "a photo over max-upload: 413", r)
bnd = "----LiveMailTestBoundary7Q2x"
cut = ("--%s\r\nContent-Disposition: form-data; name=\"csrf\"\r\n\r\n%s\r\n--%s\r\n"
       "Content-Disposition: form-data; name=\"photo\"; filename=\"a.jpg\"\r\n\r\n"
       % (bnd, ann.csrf, bnd)).encode() + jpeg[:5000]
r = ann.upload({}, {}, raw=cut)
ok(r.status == 400 and "did not arrive whole" in r.text, "a body cut short: 400", r)
try:
    r = ann.upload({"name": "Huge", "csrf": ann.csrf}, {"photo": ("h.jpg", b"\0" * 1200000)})
    st = r.status
except (ConnectionError, http.client.HTTPException, OSError):
    st = "closed"
ok(st in (413, "closed"), "a body over max-body refused (%s)" % st)
ok(not glob.glob(os.path.join(DATA, "tmp", "*")), "refused uploads leave nothing in tmp")

# --- A good upload -------------------------------------------------------------
r = ann.get("/create")
ok(r.status == 200 and 'name="voice"' in r.text and
   '<option value="en+f3">English (UK), female</option>' in r.text,
   "the upload form offers the voices by name", r)
r = ann.upload({"name": "Klingon", "voice": "klingon", "csrf": ann.csrf},
               {"photo": ("astronaut.jpg", gps_jpeg)})
ok(r.status == 400 and "Unknown voice" in r.text, "an unknown voice: 400", r)
r = ann.upload({"name": "Astro <Ann>", "public": "1", "voice": "en+f3",
                "csrf": ann.csrf}, {"photo": ("astronaut.jpg", gps_jpeg)})
m = re.match(re.escape(BASE) + r"/create/([a-z2-7]{26})$", r.h("Location"))
ok(r.status == 303 and m, "upload: 303 to the mask editor", r)
draft = m.group(1) if m else "x"
drafts = glob.glob(os.path.join(DATA, "tmp", "draft-*"))
ok(len(drafts) == 1 and oct(os.stat(drafts[0]).st_mode & 0o777) == "0o600",
   "one draft file in DATA/tmp, mode 0600", drafts)
ok(drafts and SECRET not in open(drafts[0], "rb").read() and
   b"Exif" not in open(drafts[0], "rb").read(), "the draft holds no EXIF nor GPS")
r = ann.get("/create/" + draft)
ok(r.status == 200 and r.text.count('class="lm-pt') == 26 and
   "We found the face" in r.text, "the editor: 26 handles, the face found", r)
ok('data-w="256" data-h="256"' in r.text and "/create/%s/photo" % draft in r.text and
   "/editor.js" in r.text and "Astro &lt;Ann&gt;" in r.text,
   "the photo's size, its URL, the script, the name escaped", r)
raw, pts = points(r.text)
ok(len(pts) == 26 and 80 < pts["2.1"][1] < 100 and 95 < pts["9.3"][0] < 130,
   "the text holds the detected mask (chin at %s)" % (pts.get("2.1"),), raw[:300])
ok(all(re.search(r'data-fdp="%s" data-name="[^"]+"' % re.escape(k), r.text)
       for k in pts), "every handle is labelled with its point and name")
r = ann.get("/create/%s/photo" % draft)
ok(r.status == 200 and r.h("Content-Type") == "image/png" and
   png_size(r.body) == (256, 256) and SECRET not in r.body and
   r.h("Cache-Control").startswith("private"), "the draft photo: PNG, 256x256, private", r)

# A photo with EXIF orientation 6 is shown turned, and masked turned.
r = ann.upload({"name": "Turned", "csrf": ann.csrf},
               {"photo": ("t.jpg", open(os.path.join(PHOTOS, "astronaut-192-exif6.jpg"),
                                        "rb").read())})
turned = r.h("Location").rsplit("/", 1)[-1]
stored = sof_size(open(os.path.join(PHOTOS, "astronaut-192-exif6.jpg"), "rb").read())
r = ann.get("/create/" + turned)
# The photo is stored on its side: only turned upright is the face found.
ok(stored and 'data-w="%d" data-h="%d"' % (stored[1], stored[0]) in r.text and
   "We found the face" in r.text,
   "EXIF orientation 6: the editor has the photo upright, its face found", r)

# --- Drafts are their owner's -----------------------------------------------------
r = bob.get("/create/" + draft)
ok(r.status == 404, "Bob cannot open Ann's draft", r)
r = bob.get("/create/%s/photo" % draft)
ok(r.status == 404 and r.h("Content-Type") != "image/png", "... nor see its photo", r)
r = bob.post("/create/" + draft, {"mask": mask_text(pts), "csrf": bob.csrf})
ok(r.status == 404, "... nor make it into his character", r)
r = req("GET", "/create/%s/photo" % draft)
ok(r.status == 404, "anonymous: no draft photo", r)
r = ann.get("/create/" + "a" * 26)
ok(r.status == 404, "a guessed draft: 404", r)

# --- Mask errors name the points -----------------------------------------------------
r = ann.post("/create/" + draft, {"mask": mask_text(pts)})
ok(r.status == 403, "mask without its form token: 403", r)
few = dict(pts)
del few["8.3"], few["9.2"]
r = ann.post("/create/" + draft, {"mask": mask_text(few), "csrf": ann.csrf})
ok(r.status == 400 and re.search(r"missing points?: [^<]*8\.3", r.text) and "9.2" in r.text,
   "missing points: 400 naming them", re.findall(r'role="alert">[^<]*', r.text))
ok(points(r.text)[0] == mask_text(few), "... with the user's own text kept")
bad = dict(pts)
bad["3.5"], bad["3.6"] = pts["3.6"], pts["3.5"]
r = ann.post("/create/" + draft, {"mask": mask_text(bad), "csrf": ann.csrf})
alert = "".join(re.findall(r'role="alert">([^<]*)', r.text))
ok(r.status == 400 and "3.5" in alert and "3.6" in alert,
   "eyes swapped: 400 naming 3.5 and 3.6 (%s)" % alert, r)
off = dict(pts)
off["11.4"] = (pts["11.4"][0], -5.0)
r = ann.post("/create/" + draft, {"mask": mask_text(off), "csrf": ann.csrf})
alert = "".join(re.findall(r'role="alert">([^<]*)', r.text))
ok(r.status == 400 and "11.4" in alert, "a point off the photo: 400 naming it (%s)" % alert)
r = ann.post("/create/" + draft, {"mask": "11.4 x y\n", "csrf": ann.csrf})
ok(r.status == 400 and "line 1" in r.text, "a syntax error: its line", r)

# --- Making the character ---------------------------------------------------------------
moved = dict(pts)
moved["2.1"] = (pts["2.1"][0], round(pts["2.1"][1] + 2.5, 2))
t0 = time.time()
r = ann.post("/create/" + draft, {"mask": mask_text(moved), "csrf": ann.csrf})
build_s = time.time() - t0
m = re.match(re.escape(BASE) + r"/compose\?c=(\d+)$", r.h("Location"))
ok(r.status == 303 and m, "a good mask: 303 to compose with the new character "
   "(%.2f s)" % build_s, r)
cid = m.group(1) if m else "0"
cdir = os.path.join(DATA, "characters", cid)
ok(os.path.isfile(os.path.join(cdir, "character.lmm")) and
   os.path.isfile(os.path.join(cdir, "photo.png")), "DATA/characters/%s holds the face" % cid)
mt = open(os.path.join(cdir, "mask.txt")).read() if os.path.isfile(
    os.path.join(cdir, "mask.txt")) else ""
chin = re.search(r"^2\.1 ([\d.]+) ([\d.]+)", mt, re.M)
ok(chin and abs(float(chin.group(2)) - moved["2.1"][1]) < 0.02,
   "the stored mask has the point where it was moved", mt[:300])
db = sqlite3.connect(os.path.join(DATA, "livemail.db"))
row = db.execute("SELECT name, public, model, owner, voice FROM character"
                 " WHERE id = ?", (int(cid),)).fetchone()
ok(row and row[0] == "Astro <Ann>" and row[1] == 1 and row[2] == "characters/" + cid,
   "the store row: name, public, model", row)
ok(row and row[4] == "en+f3", "... and the voice chosen at creation", row)
leaks = [f for f in stored_files() if SECRET in open(f, "rb").read() or
         (f.endswith(".png") and b"eXIf" in open(f, "rb").read())]
ok(not leaks, "no stored file holds the EXIF GPS data (%d files looked at)"
   % len(stored_files()), leaks)
ok(not os.path.exists(drafts[0]), "the draft file is gone")
r = ann.get("/c/%s/preview.gif" % cid)
ok(r.status == 200 and r.body[:6] in (b"GIF87a", b"GIF89a"), "its preview is in the store",
   r.status)
gif = r.body


def wbmp_dims(b):
    """Type 0, fixed header 0, then width and height as multi-byte ints."""
    if b[:2] != b"\x00\x00":
        return None
    i, dims = 2, []
    for _ in range(2):
        v = 0
        while i < len(b):
            v = (v << 7) | (b[i] & 0x7f)
            i += 1
            if not b[i - 1] & 0x80:
                break
        dims.append(v)
    return dims[0], dims[1], len(b) - i


r = ann.get("/c/%s/preview.wbmp" % cid)
d = wbmp_dims(r.body) if r.status == 200 else None
gw, gh = (gif[6] | gif[7] << 8, gif[8] | gif[9] << 8) if len(gif) > 10 else (0, 0)
ok(r.status == 200 and r.h("Content-Type").startswith("image/vnd.wap.wbmp") and d and
   d[:2] == (gw, gh) and d[2] == (gw + 7) // 8 * gh,
   "preview.wbmp: a WBMP of the GIF preview's size, made on first request", (r.status, d, gw, gh))
r2 = req("GET", "/c/%s/preview.wbmp" % cid)
ok(r2.status == 200 and r2.body == r.body and r2.h("ETag") == r.h("ETag") and
   "public" in r2.h("Cache-Control"),
   "... kept in the store: the same bytes for anyone, the character is public", r2.status)
r = ann.get("/compose?c=" + cid)
ok(r.status == 200 and "Astro &lt;Ann&gt;" in r.text, "compose with it", r)
r = ann.post("/create/" + draft, {"mask": mask_text(moved), "csrf": ann.csrf})
ok(r.status == 404, "a draft makes one character only", r)
log = open(os.environ["LOG"], encoding="utf-8", errors="replace").read()
ok(re.search(r"wapd character-created id=%s user=\d+ size=256x256" % cid, log),
   "the log line", log[-500:])

# --- The scripts ---------------------------------------------------------------------------
r = req("GET", "/editor.js")
etag = r.h("ETag")
ok(r.status == 200 and r.h("Content-Type").startswith("text/javascript") and
   "pointerdown" in r.text and re.match(r'^"[0-9a-f]{32}"$', etag), "GET /editor.js", r)
r = req("GET", "/editor.js", headers={"If-None-Match": etag})
ok(r.status == 304, "If-None-Match: 304", r)
r = req("GET", "/progress.js")
ok(r.status == 200 and "fetch(" in r.text, "GET /progress.js", r)

# --- The long poll ---------------------------------------------------------------------------
r = ann.post("/send?c=" + cid, {"to": "bob@example.org", "text": "Hello Bob",
                                "csrf": ann.csrf})
tok = r.h("Location").rsplit("/", 1)[-1]
ok(r.status == 303 and re.match(r"^[a-z2-7]{26}$", tok), "send with the new character", r)
r = ann.post("/send?c=" + cid, {"to": "bob@example.org", "text": "Hello again",
                                "csrf": ann.csrf})
tok2 = r.h("Location").rsplit("/", 1)[-1]
r = ann.get("/p/" + tok)
ok('data-wait="%s/p/%s/wait"' % (BASE, tok) in r.text and "/progress.js" in r.text and
   '<noscript><meta http-equiv="refresh"' in r.text,
   "the progress page: the long poll for scripts, meta refresh without", r)
r = req("GET", "/p/%s/wait" % tok)
ok(r.status == 200 and r.h("Content-Type") == "application/json" and
   '"state":"queued"' in r.text and r.seconds < 0.5, "a page that says nothing: at once", r)
r = req("GET", "/p/%s/wait?state=rendering&progress=10" % tok)
ok('"state":"queued"' in r.text and r.seconds < 0.5, "a page that is behind: at once", r)
r = req("GET", "/p/%s/wait?state=queued&progress=0" % ("a" * 26))
ok(r.status == 404 and "error" in r.text, "an unknown token: 404 in JSON", r)

res = {}


def wait(key, query):
    res[key] = req("GET", "/p/%s/wait?%s" % (tok, query))
    res[key + "_t"] = time.time()


def long_poll(key, query):
    """wait() in a thread, returned once wapd logs it waiting."""
    w = log_count(LOG, " wapd wait token=")
    th = threading.Thread(target=wait, args=(key, query))
    th.start()
    wait_log(LOG, " wapd wait token=", w)
    return th


th = long_poll("n", "state=queued&progress=0")
db.execute("UPDATE message SET state = 1, progress = 40 WHERE token = ?", (tok,))
db.commit()
sent_at = time.time()
sent = notify_all(tok)
th.join(10)
r = res.get("n")
lat = (res.get("n_t", 0) - sent_at) * 1000
ok(r is not None and '"state":"rendering"' in r.text and '"progress":40' in r.text,
   "the notify datagram wakes the waiter with the news", r)
ok(sent >= 1 and lat < 100, "... within 100 ms (%.1f ms, %d sockets)" % (lat, sent))

th = long_poll("p", "state=rendering&progress=40")
db.execute("UPDATE message SET progress = 70 WHERE token = ?", (tok,))
db.commit()
changed_at = time.time()
th.join(10)
r = res.get("p")
lat = res.get("p_t", 0) - changed_at
ok(r is not None and '"progress":70' in r.text and lat < 1.6,
   "without a datagram the store poll finds it (%.2f s)" % lat, r)

r = req("GET", "/p/%s/wait?state=rendering&progress=70" % tok)
ok(r.status == 200 and '"progress":70' in r.text and 2.5 < r.seconds < 4.5,
   "nothing new: the wait ends before evhttp's timeout (%.1f s)" % r.seconds, r)

# --- Deleting ------------------------------------------------------------------------------------
r = bob.post("/m/%s/delete" % tok, {"csrf": bob.csrf})
ok(r.status == 403, "Bob cannot delete Ann's message", r)
r = bob.post("/c/%s/delete" % cid, {"csrf": bob.csrf})
ok(r.status == 403, "nor her public character", r)
r = ann.post("/m/%s/delete" % tok, {})
ok(r.status == 403, "Ann without her form token: 403", r)
r = req("POST", "/m/%s/delete" % tok, "", {"Accept": "text/html"})
ok(r.status == 403, "signed out: 403", r)
r = ann.post("/m/%s/delete" % tok, {"csrf": ann.csrf})
ok(r.status == 303 and r.h("Location") == BASE + "/outbox", "Ann deletes her message", r)
ok(req("GET", "/m/" + tok).status == 404 and "Hello Bob" not in ann.get("/outbox").text,
   "... it is gone")
r = ann.post("/m/%s/delete" % tok, {"csrf": ann.csrf})
ok(r.status == 404, "deleting it again: 404", r)
db.execute("UPDATE character SET public = 0 WHERE id = ?", (int(cid),))
db.commit()
r = bob.post("/c/%s/delete" % cid, {"csrf": bob.csrf})
ok(r.status == 404, "her private character does not exist for Bob", r)
r = ann.post("/c/%s/delete" % cid, {"csrf": ann.csrf})
ok(r.status == 303 and r.h("Location") == BASE + "/c", "Ann deletes her character", r)
ok("Astro" not in ann.get("/c").text and ann.get("/compose?c=" + cid).status == 404,
   "... gone from the list and from compose")
ok(not os.path.exists(cdir), "... and its folder with the photo", cdir)
r = ann.post("/c/%s/delete" % cid, {"csrf": ann.csrf})
ok(r.status == 404, "deleting it again: 404", r)

# --- SIGTERM answers the waiters ---------------------------------------------------------------------
tok = tok2
th = long_poll("s", "state=queued&progress=0")
t0 = time.time()
os.kill(int(os.environ["PID"]), signal.SIGTERM)
th.join(10)
r = res.get("s")
ok(r is not None and r.status == 200 and '"state":"queued"' in r.text and
   time.time() - t0 < 2, "SIGTERM answers a waiting long poll at once", r)


def exited(pid):
    """Gone, or a zombie its shell has yet to reap: stderr is all out."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except OSError:
        return True


end = time.time() + 15
while time.time() < end and not exited(int(os.environ["PID"])):
    time.sleep(0.05)
log = open(os.environ["LOG"], encoding="utf-8", errors="replace").read()
ok("livemail-wapd stopped" in log, "wapd stopped cleanly", log[-300:])
ok("Sanitizer" not in log, "no sanitizer report",
   log[log.find("Sanitizer") - 200:][:1500] if "Sanitizer" in log else None)
ok(not glob.glob(os.path.join(DATA, "tmp", "draft-*")), "its drafts are removed on the way out")
ok(not glob.glob(os.path.join(DATA, "notify", "wapd-*.sock")), "and its notify socket")

sys.exit(done())
