# The checks of tests/integ/wapd_3d.sh. TAP on stdout.
import hashlib
import http.client
import os
import re
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wapd_lib import done, ok, Resp, wait_port  # noqa

PORT = int(os.environ["PORT"])
SEED = dict(l.strip().split("=", 1) for l in open(os.environ["SEED"]) if "=" in l)
ok(wait_port(PORT, 10), "livemail-wapd listens")


def get(path, headers=None, method="GET"):
    c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=10)
    c.request(method, path, headers=headers or {})
    r = Resp(c.getresponse())
    c.close()
    return r


db = sqlite3.connect(os.environ["DB"])
tok = SEED["TOK_ready"]
mid, cid = db.execute("SELECT id, character FROM message WHERE token = ?",
                      (tok,)).fetchone()
fba = bytes(range(256)) * 3
ogg, m4a = b"OggS" + bytes(5000), b"\0\0\0\x20ftypM4A " + bytes(3000)
glb = b"glTF" + bytes(range(200)) * 10
ghash = hashlib.sha256(glb).hexdigest()[:32]
secret = int(SEED["CHAR_SECRET"])
sglb = b"glTF secret" + bytes(100)
shash = hashlib.sha256(sglb).hexdigest()[:32]
for kind, mime, data in (("fba", "application/x-livemail-fba", fba),
                         ("ogg", "audio/ogg; codecs=opus", ogg),
                         ("m4a", "audio/mp4", m4a)):
    db.execute("INSERT INTO media (message, kind, mime, etag, bytes, created)"
               " VALUES (?, ?, ?, 'e' || ?, ?, 0)", (mid, kind, mime, kind, data))
for c, h, data in ((cid, ghash, glb), (secret, shash, sglb)):
    db.execute("INSERT INTO media (character, kind, mime, etag, bytes, created)"
               " VALUES (?, 'glb', 'model/gltf-binary', ?, ?, 0)", (c, h, data))
db.commit()

# --- The stream and the speech by capability URL ----------------------------
for ext, mime, data in (("fba", "application/x-livemail-fba", fba),
                        ("ogg", "audio/ogg; codecs=opus", ogg),
                        ("m4a", "audio/mp4", m4a)):
    r = get("/m/%s.%s" % (tok, ext))
    ok(r.status == 200 and r.h("Content-Type") == mime and r.body == data and
       r.h("ETag") == '"e%s"' % ext and r.h("Accept-Ranges") == "bytes",
       "/m/TOKEN.%s: %s, its ETag, ranges" % (ext, mime), r)
    r = get("/m/%s.%s" % (tok, ext), {"Range": "bytes=4-9"})
    ok(r.status == 206 and r.body == data[4:10] and
       r.h("Content-Range") == "bytes 4-9/%d" % len(data), ".%s: Range 206" % ext, r)
    r = get("/m/%s.%s" % (tok, ext), {"If-None-Match": '"e%s"' % ext})
    ok(r.status == 304, ".%s: If-None-Match 304" % ext, r)
ok(get("/m/%s.fba" % SEED["TOK_queued"]).status == 404,
   "a message without its stream: 404")

# --- The model at its hash ---------------------------------------------------
r = get("/g/%s.glb" % ghash)
ok(r.status == 200 and r.body == glb and r.h("Content-Type") == "model/gltf-binary" and
   r.h("ETag") == '"%s"' % ghash, "/g/HASH.glb: the bytes, model/gltf-binary, "
   "ETag the hash", r)
cc = r.h("Cache-Control") or ""
ok("immutable" in cc and "max-age=31536000" in cc and "public" in cc,
   "immutable, a year, public: %s" % cc, r)
r = get("/g/%s.glb" % ghash, {"If-None-Match": '"%s"' % ghash})
ok(r.status == 304, "If-None-Match: 304", r)
r = get("/g/%s.glb" % ghash, {"Range": "bytes=0-3"})
ok(r.status == 206 and r.body == b"glTF", "Range: 206", r)
r = get("/g/%s.glb" % shash)
ok(r.status == 200 and r.body == sglb, "a private character's model by its hash, "
   "signed out", r)
hdrs = " ".join("%s: %s" % kv for kv in r.headers.items())
ok("/c/" not in hdrs and "character" not in hdrs.lower(),
   "nothing in the reply names the character", hdrs)
for path in ("/g/%s.glb" % ("0" * 32), "/g/%s.glb" % ghash.upper(),
             "/g/%s.glb" % ghash[:31], "/g/%s.gif" % ghash, "/g/%s" % ghash,
             "/g/%s.glb" % (ghash + "0"), "/g/x%s.glb" % ghash[1:]):
    r = get(path)
    ok(r.status == 404, "%s: 404" % path, r)

# --- The view and the scripts ---------------------------------------------------
r = get("/m/" + tok)
x = r.text
ok(r.status == 200 and
   '<model href="/g/%s.glb" type="model/gltf-binary"/>' % ghash in x and
   '<fba href="/m/%s.fba" type="application/x-livemail-fba"/>' % tok in x and
   '<speech href="/m/%s.ogg" type="audio/ogg; codecs=opus"/>' % tok in x and
   '<speech href="/m/%s.m4a" type="audio/mp4"/>' % tok in x,
   "the message view has model, fba and both speech elements", x)
r = get("/m/" + SEED["TOK_queued"])
ok(r.status == 200 and "<fba " not in r.text and "<speech " not in r.text and
   '<model href="/g/%s.glb"' % shash in r.text,
   "a message not rendered yet: its character's model, no stream", r.text)
r = get("/fba.js")
ok(r.status == 200 and "LmFba" in r.text and "javascript" in r.h("Content-Type"),
   "/fba.js is served", r)
sys.exit(done())
