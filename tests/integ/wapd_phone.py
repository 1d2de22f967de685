# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# The checks of wapd_phone.sh against one running livemail-wapd (PORT,
# data folder DATA): a character made from an XHTML-MP phone: the upload,
# the mask drawn on the photo (a GIF, decoded here), the nudges, Create,
# the character listed and speaking; bad input and someone else's draft.
# Every XHTML-MP page goes through xmllint against XHTML Basic 1.1 (the
# catalog CATALOG, as tests/golden/wapd.sh); pages for the screenshots
# are kept in PAGES. Prints TAP.
import http.client
import os
import re
import sqlite3
import struct
import subprocess
import sys
import time
import urllib.parse
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wapd_lib  # noqa
from wapd_lib import ok, Resp  # noqa
from mmsc import gif_frames  # noqa

PORT = int(os.environ["PORT"])
DATA = os.environ["DATA"]
PHOTOS = os.environ["PHOTOS"]
CATALOG = os.environ.get("CATALOG", "")
PAGES = os.environ["PAGES"]
LIVEMAIL = os.path.join(os.environ["top_builddir"], "livemail")
XHTML = "application/vnd.wap.xhtml+xml"
wapd_lib._n = int(os.environ.get("TAP_START", "0"))
WML = "text/vnd.wap.wml"


def req(method, path, body=None, headers=None, accept=XHTML, timeout=60):
    c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=timeout)
    hd = {"Accept": accept}
    hd.update(headers or {})
    t0 = time.time()
    c.request(method, path, body=body, headers=hd)
    r = Resp(c.getresponse(), t0)
    c.close()
    return r


class Phone:
    """An XHTML-MP browser: no cookies, the session in every link."""

    def __init__(self, msisdn, pin):
        r = req("POST", "/signin", urllib.parse.urlencode(
            {"n": msisdn, "pin": pin}),
            {"Content-Type": "application/x-www-form-urlencoded"})
        m = re.search(r"[?&]s=([a-z2-7]{26})", r.h("Location") or "")
        self.s = m.group(1) if m else ""

    def url(self, path, **q):
        q["s"] = self.s
        return path + ("&" if "?" in path else "?") + urllib.parse.urlencode(q)

    def get(self, path, **q):
        return req("GET", self.url(path, **q))

    def post(self, path, form):
        return req("POST", self.url(path), urllib.parse.urlencode(form),
                   {"Content-Type": "application/x-www-form-urlencoded"})

    def upload(self, fields, files):
        bnd = "----PhoneBoundary2005"
        body = b""
        for k, v in fields.items():
            body += ("--%s\r\nContent-Disposition: form-data; name=\"%s\""
                     "\r\n\r\n%s\r\n" % (bnd, k, v)).encode()
        for k, (fname, ctype, data) in files.items():
            body += ("--%s\r\nContent-Disposition: form-data; name=\"%s\"; "
                     "filename=\"%s\"\r\nContent-Type: %s\r\n\r\n"
                     % (bnd, k, fname, ctype)).encode() + data + b"\r\n"
        body += ("--%s--\r\n" % bnd).encode()
        return req("POST", self.url("/create"), body, {
            "Content-Type": "multipart/form-data; boundary=" + bnd})


nvalid = 0


def valid(name, r):
    """r's body is valid XHTML Basic 1.1; kept as PAGES/name.xhtml."""
    global nvalid
    path = os.path.join(PAGES, name + ".xhtml")
    with open(path, "wb") as f:
        f.write(r.body)
    if not CATALOG:
        ok(True, "%s # SKIP no xmllint or w3c-sgml-lib" % name)
        return
    p = subprocess.run(["xmllint", "--noout", "--nonet", "--valid", path],
                       env=dict(os.environ, XML_CATALOG_FILES=CATALOG),
                       capture_output=True, text=True)
    nvalid += 1
    ok(p.returncode == 0 and r.h("Content-Type").startswith(XHTML),
       "%s is XHTML-MP, valid XHTML Basic 1.1" % name, p.stderr[:300])


def csrf_of(text):
    m = re.search(r'name="csrf" value="([a-z2-7]{26})"', text)
    return m.group(1) if m else None


def flat_png(w, h, rgb):
    """A PNG of one colour (PNG 1.2: IHDR, one IDAT, IEND)."""
    def chunk(t, d):
        return (struct.pack(">I", len(d)) + t + d +
                struct.pack(">I", zlib.crc32(t + d) & 0xffffffff))
    raw = b"".join(b"\0" + bytes(rgb) * w for _ in range(h))
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def picked_at(text):
    m = re.search(r"Moving (\S+) .*?\(red, at (-?\d+),(-?\d+)\) by (\d+) "
                  r"or (\d+) px", text)
    if not m:
        return None
    return m.group(1), int(m.group(2)), int(m.group(3)), int(m.group(4)), \
        int(m.group(5))


def lzw_decode(data, mcs):
    """GIF LZW (GIF89a §22, Appendix F) to colour indices."""
    clear, eoi = 1 << mcs, (1 << mcs) + 1
    val, nbits, pos = int.from_bytes(data, "little"), len(data) * 8, 0
    size, prev, out = mcs + 1, None, bytearray()
    table = [bytes([i]) for i in range(clear)] + [b"", b""]
    while pos + size <= nbits:
        code = (val >> pos) & ((1 << size) - 1)
        pos += size
        if code == clear:
            table = [bytes([i]) for i in range(clear)] + [b"", b""]
            size, prev = mcs + 1, None
            continue
        if code == eoi:
            break
        if code < len(table):
            entry = table[code]
            if prev is not None and len(table) < 4096:
                table.append(prev + entry[:1])
        else:
            entry = prev + prev[:1]
            table.append(entry)
        out += entry
        prev = entry
        if len(table) == (1 << size) and size < 12:
            size += 1
    return bytes(out)


def gif_first(b):
    """(w, h, palette, indices) of a GIF's first image, not interlaced."""
    if b[:6] not in (b"GIF87a", b"GIF89a"):
        raise ValueError("no GIF signature")
    w, h, flags = struct.unpack("<HHB", b[6:11])
    p, pal = 13, []
    if flags & 0x80:
        n = 2 << (flags & 7)
        pal = [tuple(b[13 + 3 * i:16 + 3 * i]) for i in range(n)]
        p += 3 * n
    while b[p] == 0x21:
        p += 2
        while b[p]:
            p += b[p] + 1
        p += 1
    if b[p] != 0x2C:
        raise ValueError("no image descriptor")
    x, y, iw, ih, f = struct.unpack("<HHHHB", b[p + 1:p + 10])
    p += 10
    if f & 0x80:
        n = 2 << (f & 7)
        pal = [tuple(b[p + 3 * i:p + 3 + 3 * i]) for i in range(n)]
        p += 3 * n
    if (x, y, iw, ih) != (0, 0, w, h) or f & 0x40:
        raise ValueError("not one whole progressive frame")
    mcs, data = b[p], bytearray()
    p += 1
    while b[p]:
        data += b[p + 1:p + 1 + b[p]]
        p += b[p] + 1
    px = lzw_decode(bytes(data), mcs)
    if len(px) != w * h:
        raise ValueError("%d pixels, not %d" % (len(px), w * h))
    return w, h, pal, px


def red_centre(gif, near):
    """The centre of the red cross (255, 0, 40, as the GIF's palette keeps
    it) within 16 pixels of near in the GIF's first image."""
    w, h, pal, px = gif_first(gif)
    xs, ys = [], []
    for i, c in enumerate(px):
        r_, g_, b_ = pal[c]
        if (abs(i % w - near[0]) <= 16 and abs(i // w - near[1]) <= 16 and
                r_ > 200 and g_ < 70 and b_ < 110):
            xs.append(i % w)
            ys.append(i // w)
    if not xs:
        return w, h, None
    return w, h, (sorted(xs)[len(xs) // 2], sorted(ys)[len(ys) // 2])


ann = Phone("+385911234567", "4321")
ok(ann.s != "", "Ann signs in from an XHTML-MP phone (the session in the URL)")
bob = Phone("+385917654321", "8765")
ok(bob.s != "" and bob.s != ann.s, "so does Bob")

# --- The upload form and the WML 1.x answer ---------------------------------
r = ann.get("/")
ok("/create?s=" + ann.s in r.text, "the home page links to New character", r)
r = ann.get("/create")
ok(r.status == 200 and 'enctype="multipart/form-data"' in r.text and
   '<input type="file" name="photo"' in r.text and 'method="post"' in r.text,
   "XHTML-MP /create: a multipart form with a file input", r)
ok("by MMS to 54321" in r.text, "it names the short code for phones "
   "without upload", r)
ok('<select name="voice">' in r.text and
   '<option value="en+f3">English (UK), female</option>' in r.text,
   "the phone's form offers a voice, as the web's", r)
valid("create", r)
r = req("GET", "/create", accept=WML)
ok(r.status == 200 and r.h("Content-Type").startswith(WML) and
   "Send a photo of a face by MMS to 54321" in r.text,
   "WML 1.x /create: send the photo by MMS to the short code", r)
r = req("GET", "/create")
ok(r.status == 403 and "Sign in" in r.text, "signed out: 403, sign in", r)
valid("create-anon", r)

# --- Bad uploads ---------------------------------------------------------------
jpeg = open(os.path.join(PHOTOS, "astronaut-256.jpg"), "rb").read()
csrf = csrf_of(ann.get("/create").text)
ok(csrf is not None, "the form carries its token")
r = ann.upload({"name": "X", "voice": "en+f3", "csrf": csrf}, {})
ok(r.status == 400 and "Choose a photo" in r.text, "no image part: 400", r)
ok('<option value="en+f3" selected="selected">' in r.text,
   "the voice chosen stays chosen on the form again", r)
valid("create-error", r)
r = ann.upload({"name": "X", "csrf": csrf}, {"photo": (
    "n.txt", "text/plain",
    open(os.path.join(PHOTOS, "not-an-image.txt"), "rb").read())})
ok(r.status == 400 and "cannot be used" in r.text, "not an image: 400", r)
r = ann.upload({"name": "X", "csrf": csrf},
               {"photo": ("b.jpg", "image/jpeg", jpeg + b"\0" * 210000)})
ok(r.status == 413 and "200 kB at most" in r.text, "a huge image: 413", r)
r = ann.upload({"name": "X"}, {"photo": ("a.jpg", "image/jpeg", jpeg)})
ok(r.status == 403, "no form token: 403", r)

# --- Upload, the editor, the mask image ---------------------------------------
r = ann.upload({"name": "Phone Ann", "public": "1", "voice": "en+f3",
                "csrf": csrf},
               {"photo": ("a.jpg", "image/jpeg", jpeg)})
m = re.search(r"/create/([a-z2-7]{26})\?s=" + ann.s, r.h("Location") or "")
ok(r.status == 302 and m, "the upload goes to its draft (302, the session "
   "kept)", r)
tok = m.group(1) if m else "x"
r = ann.get("/create/" + tok)
ok(r.status == 200 and "No face found" not in r.text and
   len(re.findall(r'/create/%s\?p=[0-9.]+&amp;s=' % tok, r.text)) == 26,
   "the editor: 26 point links, the face found", r)
mimg = re.search(r'<img width="(\d+)" height="(\d+)"[^>]*src="([^"]+)"',
                 r.text)
ok(mimg and int(mimg.group(1)) <= 176 and int(mimg.group(2)) <= 208,
   "the mask image fits a phone (%s)" % ((mimg.groups()[:2] if mimg else "-"),))
valid("mask", r)
r = ann.get("/create/" + tok, p="2.1")
pk = picked_at(r.text)
ok(r.status == 200 and pk and pk[0] == "2.1" and "<strong>2.1 bottom of the "
   "chin</strong>" in r.text, "picking 2.1: its name, where it is, the "
   "steps (%s)" % (pk,), r)
valid("mask-picked", r)
ok(len(re.findall(r"/nudge\?p=2\.1&amp;d[xy]=", r.text)) == 8,
   "eight nudge links: up, down, left, right, small and large")
small, large = (pk[3], pk[4]) if pk else (1, 5)
ok(small >= 1 and large > small, "a small step %d px, a large %d px" %
   (small, large))
vu = re.search(r'src="http://127\.0\.0\.1:\d+(/create/%s/view\?[^"]+)"' % tok,
               r.text)
g = req("GET", vu.group(1).replace("&amp;", "&") if vu else "/x")
ok(g.status == 200 and g.h("Content-Type") == "image/gif" and
   "private" in (g.h("Cache-Control") or ""),
   "the mask image: a private GIF", g)
# The view is the face's region of the photo (wapd logs it).
cv = re.findall(r"photo-uploaded user=1 .* view=(\d+)x(\d+)\+(\d+)\+(\d+)",
                open(os.environ["LOG"]).read())
cw, ch, cx, cy = [int(v) for v in cv[-1]] if cv else (256, 256, 0, 0)
scale = int(mimg.group(1)) / float(cw) if mimg else 1
ok(cv and cw < 256 and scale > 176 / 256.0,
   "the view is the face's region, %dx%d at %d,%d of the photo, shown %.2f "
   "times" % (cw, ch, cx, cy, scale))
try:
    gw, gh, c0 = red_centre(g.body, ((pk[1] - cx) * scale,
                                     (pk[2] - cy) * scale))
except Exception as e:  # noqa
    gw, gh, c0 = 0, 0, None
    print("# GIF decode: %r" % e)
ok(gw == int(mimg.group(1)) and gh == int(mimg.group(2)) and c0 is not None,
   "it decodes, %dx%d as the page says, the picked point drawn in red at %s"
   % (gw, gh, c0))
ok(c0 and pk and abs(c0[0] - (pk[1] - cx) * scale) <= 1.5 and
   abs(c0[1] - (pk[2] - cy) * scale) <= 1.5,
   "the red cross is where the page says 2.1 is (scaled %.3f)" % scale)

# --- Nudges ---------------------------------------------------------------------
x0, y0 = pk[1], pk[2]
r = ann.get("/create/%s/nudge" % tok, p="2.1", dx="0", dy=str(-large))
ok(r.status == 302 and ("/create/%s?p=2.1" % tok) in (r.h("Location") or ""),
   "a nudge: 302 back to the editor with the point still picked", r)
r = ann.get("/create/" + tok, p="2.1")
p1 = picked_at(r.text)
ok(p1 and p1[1] == x0 and p1[2] == y0 - large,
   "UP moved 2.1 by the large step (%s -> %s)" % ((x0, y0), p1))
r = ann.get("/create/%s/nudge" % tok, p="2.1", dx=str(small), dy="0")
r = ann.get("/create/" + tok, p="2.1")
p2 = picked_at(r.text)
ok(p2 and p2[1] == x0 + small and p2[2] == y0 - large,
   "Right moved it by the small step (%s)" % (p2,))
vu2 = re.search(r'src="http://127\.0\.0\.1:\d+(/create/%s/view\?[^"]+)"' % tok,
                r.text)
ok(vu and vu2 and vu.group(1) != vu2.group(1),
   "the image's URL changed with the nudges (no stale cache)")
g2 = req("GET", vu2.group(1).replace("&amp;", "&") if vu2 else "/x")
try:
    _, _, c1 = red_centre(g2.body, ((p2[1] - cx) * scale,
                                    (p2[2] - cy) * scale))
except Exception:  # noqa
    c1 = None
ok(c1 and c0 and abs((c0[1] - c1[1]) - large * scale) <= 1.5 and
   abs((c1[0] - c0[0]) - small * scale) <= 1.5,
   "the image shows the cross moved (%s -> %s)" % (c0, c1))

# --- Bad nudges and someone else's draft ---------------------------------------
r = ann.get("/create/%s/nudge" % tok, p="9.99", dx="1", dy="0")
ok(r.status == 400 and "unknown point" in r.text, "an unknown point: 400", r)
valid("mask-error", r)
r = ann.get("/create/%s/nudge" % tok, p="2.1", dx="0", dy=str(-large - 1))
ok(r.status == 400 and "step out of range" in r.text,
   "a step over the large one: 400, step out of range", r)
r = ann.get("/create/%s/nudge" % tok, p="2.1", dx="1e3", dy="0")
ok(r.status == 400 and "whole number" in r.text, "a step not a number: 400", r)
r = ann.get("/create/%s/nudge" % tok, p="2.1", dx="0", dy="0")
ok(r.status == 400 and "step out of range" in r.text, "no step: 400", r)
for what, path in (("editor", "/create/" + tok),
                   ("image", "/create/%s/view" % tok),
                   ("nudge", "/create/%s/nudge?p=2.1&dx=5" % tok)):
    r = bob.get(path)
    ok(r.status == 404 and "gone" in r.text, "Bob and Ann's draft: %s 404"
       % what, r)
r = req("GET", "/create/%s/view" % tok)
ok(r.status == 403, "the image signed out: 403", r)
r = ann.get("/create/" + tok, p="2.1")
ok(picked_at(r.text) == p2, "Ann's point did not move for any of them")

# --- Create, listed, speaking ---------------------------------------------------
csrf = csrf_of(r.text)
r = ann.post("/create/" + tok, {"draft": "1", "csrf": bob.s})
ok(r.status == 403, "Create with a wrong token: 403", r)
r = ann.post("/create/" + tok, {"draft": "1", "csrf": csrf})
m = re.search(r"/compose\?c=(\d+)", r.h("Location") or "")
ok(r.status == 302 and m, "Create: 302 to compose the new character", r)
cid = int(m.group(1)) if m else 0
r = ann.get("/c")
ok(r.status == 200 and "Phone Ann" in r.text, "it is listed", r)
valid("characters", r)
r = ann.get("/compose", c=str(cid))
ok(r.status == 200 and "Phone Ann" in r.text and 'name="text"' in r.text,
   "and can be picked to send", r)
db = sqlite3.connect(os.path.join(DATA, "livemail.db"))
row = db.execute("SELECT mask, public, model, voice FROM character "
                 "WHERE id = ?", (cid,)).fetchone()
db.close()
mk = {}
for line in (row[0] if row else "").splitlines():
    f = line.split("#", 1)[0].split()
    if len(f) == 3:
        mk[f[0]] = (float(f[1]), float(f[2]))
ok(row and row[1] == 1 and "2.1" in mk and
   round(mk["2.1"][0]) == x0 + small and round(mk["2.1"][1]) == y0 - large,
   "stored public, with the nudged 2.1 (%s)" % (mk.get("2.1"),))
ok(row and row[3] == "en+f3", "with the voice chosen on the phone "
   "(%s): the draft kept it" % (row[3] if row else None,))
out = os.path.join(PAGES, "hello.gif")
t0 = time.time()
p = subprocess.run([LIVEMAIL, "-D", DATA, "say", "--model",
                    os.path.join(DATA, row[2] if row else "x"), "--text",
                    "Hi from my phone", "--out", out],
                   capture_output=True, text=True)
try:
    _, _, frames = gif_frames(open(out, "rb").read())
except Exception:  # noqa
    frames = 0
ok(p.returncode == 0 and frames > 5,
   "it speaks: livemail say renders %d frames in %.1f s" %
   (frames, time.time() - t0), p.stderr[-300:])
r = ann.get("/create/" + tok)
ok(r.status == 404, "the draft is gone once made", r)

# --- No face found --------------------------------------------------------------
csrf = csrf_of(ann.get("/create").text)
r = ann.upload({"name": "Wall", "csrf": csrf},
               {"photo": ("w.png", "image/png", flat_png(200, 240, (40, 90, 200)))})
m = re.search(r"/create/([a-z2-7]{26})", r.h("Location") or "")
tok2 = m.group(1) if m else "x"
r = ann.get("/create/" + tok2)
ok(r.status == 200 and "No face found, place the points." in r.text,
   "a photo without a face: no face found, place the points", r)
valid("mask-noface", r)

# --- For the screenshots: a draft that stays while Chromium looks -------------
r = ann.upload({"name": "Phone Ann", "csrf": csrf},
               {"photo": ("a.jpg", "image/jpeg", jpeg)})
m = re.search(r"/create/([a-z2-7]{26})", r.h("Location") or "")
r = ann.get("/create/%s/nudge" % (m.group(1) if m else "x"), p="3.5", dx="-5")
r = ann.get("/create/" + (m.group(1) if m else "x"), p="3.5")
ok(r.status == 200 and "Moving 3.5" in r.text, "a second draft, 3.5 picked "
   "and moved", r)
valid("shot-mask", r)
print("# %d pages validated" % nvalid)
# The shell goes on counting after these.
with open(os.environ["TAP_COUNT"], "w") as f:
    f.write("%d\n" % wapd_lib._n)
sys.exit(1 if wapd_lib._failed else 0)
