# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# A character from a phone's MMS: the MMSC's MM7 DeliverReq (built by
# the test MMSC's mmsc.deliver_req, a JPEG inside SOAP with attachments)
# posted to livemail-gateway's /mm7 makes a character for the sender,
# and the SMS reply leaves through the npm smpp SMSC; bad requests get
# 4004, bad photos a clear SMS. TAP on stdout.
import base64
import http.client
import os
import re
import subprocess
import struct
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import B, Gateway, Tap, free_port, wait_port  # noqa
from carrier_lib import Db, Smsc  # noqa
import mmsc  # noqa

T = os.environ.get("top_srcdir", ".")
NS = mmsc.MM7_PREFIX + "REL-5-MM7-1-0"
t = Tap()
smsc = Smsc("--system-id", "lmgw", "--password", "secret")
t.ok(smsc.port > 0, "the npm smpp SMSC listens")
gw = Gateway(users=1, gateway='retry-min 1\nshort-code "54321"\n'
             'carrier-mm7-user "mmsc"\ncarrier-mm7-password "mm7-pass"\n',
             limits="rate-limits no\nmax-upload 200K",
             args=["-S", "smpp://lmgw:secret@127.0.0.1:%d?source=54321"
                   "&bind=trx" % smsc.port])
t.ok(gw.up, "livemail-gateway up with -S and the MM7 door", gw.log())
db = Db(gw.data)
b = smsc.wait(lambda e: e["event"] == "bind", 10)
t.ok(b is not None and b["status"] == 0, "bound to the SMSC", b)
jpeg = open(os.path.join(T, "tests", "data", "photo", "astronaut-256.jpg"),
            "rb").read()


def flat_png(w, h, rgb):
    def chunk(tag, d):
        return (struct.pack(">I", len(d)) + tag + d +
                struct.pack(">I", zlib.crc32(tag + d) & 0xffffffff))
    raw = b"".join(b"\0" + bytes(rgb) * w for _ in range(h))
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def post(ctype, body, auth="mmsc:mm7-pass"):
    h = {"Content-Type": ctype, "SOAPAction": '""'}
    if auth:
        h["Authorization"] = "Basic " + base64.b64encode(
            auth.encode()).decode()
    try:
        r = urllib.request.urlopen(urllib.request.Request(
            "http://127.0.0.1:%d/mm7" % gw.cport, data=body, headers=h),
            timeout=60)
        return r.status, r.read().decode("utf-8", "replace")
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode("utf-8", "replace")


def mms(tid, sender, parts, subject="", **kw):
    ct, body = mmsc.deliver_req(NS, tid, sender, "54321", subject, parts,
                                **kw)
    return post(ct, body)


def rsp_ok(code, body, tid, status=1000):
    return (code == (200 if status < 2000 else 500) and
            "<DeliverRsp" in body and
            "<StatusCode>%d</StatusCode>" % status in body and
            ">%s</mm7:TransactionID>" % tid in body)


def sms(to, contains=None, limit=15.0):
    return smsc.submit_to(to.lstrip("+"), limit, contains)


# --- A photo with a face: a character, an SMS with its link --------------------
t0 = time.time()
code, body = mms("mo-1", "+385910000000", [("image/jpeg", jpeg),
                                           ("text/plain", b"me!")],
                 subject="Astro")
t.ok(rsp_ok(code, body, "mo-1"), "a DeliverReq with a JPEG: DeliverRsp "
     "1000 with its TransactionID (%.1f s)" % (time.time() - t0), code, body)
row = db.q("SELECT c.id, c.owner, c.name, c.model, u.msisdn FROM character c "
           "JOIN user u ON u.id = c.owner WHERE c.name = 'Astro'")
t.ok(len(row) == 1 and row[0][4] == "+385910000000" and
     row[0][3] == "characters/%d" % row[0][0],
     "the character is the sender's, named by the Subject", row)
cid = row[0][0] if row else 0
t.ok(os.path.exists(os.path.join(gw.data, "characters", str(cid),
                                 "character.lmm")),
     "its model is on disk (DATA/characters/%d)" % cid)
m = db.q("SELECT mask FROM character WHERE id = ?", cid)
t.ok(m and m[0][0].count("\n") >= 26, "with the automatic mask")
e = sms("+385910000000", "Astro")
t.ok(e is not None and ("compose?c=%d" % cid) in e["text"] and
     ("number %d" % cid) in e["text"],
     "the SMS reply goes out with its number and link", e)
t.ok(db.q("SELECT count(*) FROM media WHERE character = ? AND kind = "
          "'preview'", cid)[0][0] == 1, "its preview is stored for the lists")

# --- A sender the store does not know: the MMSC vouches, as for an SMS ------
code, body = mms("mo-2", "+385915550000", [("image/jpeg", jpeg)])
t.ok(rsp_ok(code, body, "mo-2"), "an unknown sender: 1000", code, body)
u = db.q("SELECT u.verified, count(c.id) FROM user u LEFT JOIN character c "
         "ON c.owner = u.id WHERE u.msisdn = '+385915550000'")
t.ok(u and u[0][0] == 1 and u[0][1] == 1,
     "gets an account, proved by the MO as an SMS MO proves it, and a "
     "character named 'My photo'", u)
e = sms("+385915550000", "My photo")
t.ok(e is not None, "and the SMS", e)

# --- Bad photos: 1000, a clear SMS, no character ------------------------------
n0 = db.q("SELECT count(*) FROM character")[0][0]
for tid, parts, want, what in (
        ("mo-3", [("text/plain", b"hello")], "send a photo of a face",
         "no image part"),
        ("mo-4", [("image/jpeg", b"not a jpeg at all" * 10)],
         "cannot be used", "a non-image as image/jpeg"),
        ("mo-5", [("image/jpeg", jpeg + b"\0" * 220000)], "over 200 kB",
         "a photo over max-upload"),
        ("mo-6", [("image/png", flat_png(200, 240, (40, 90, 200)))],
         "no face found", "a photo with no face")):
    code, body = mms(tid, "+385910000000", parts)
    e = sms("+385910000000", want)
    t.ok(rsp_ok(code, body, tid) and e is not None,
         "%s: 1000 and an SMS saying %r" % (what, want), code, body[:300], e)
mt = re.search(r"/create/mms/([a-z2-7]{26})", e["text"] if e else "")
t.ok(e is not None and "place the points" in e["text"] and mt,
     "no face: the SMS says place the points, with the link to its draft", e)
drafts = [f for f in os.listdir(os.path.join(gw.data, "tmp"))
          if f.startswith("mms-")]
t.ok(len(drafts) == 1 and drafts[0].endswith(".jpg") and
     open(os.path.join(gw.data, "tmp", drafts[0]), "rb").read(2) ==
     b"\xff\xd8", "the photo waits as a JPEG for its owner", drafts)
t.eq(db.q("SELECT count(*) FROM character")[0][0], n0,
     "no character from any of them")

# --- Requests that cannot be read: 4004, nothing stored, no SMS ---------------
mt0 = db.q("SELECT count(*) FROM mt")[0][0]
code, body = mms("mo-7", "not a number", [("image/jpeg", jpeg)])
t.ok(rsp_ok(code, body, "mo-7", 4004) and "E.164" in body,
     "a sender that is not E.164: 4004", code, body[:400])
ct, raw = mmsc.deliver_req(NS, "mo-8", "+385910000000", "54321", "",
                           [("image/jpeg", jpeg)])
code, body = post(ct, raw.replace(b'href="cid:mms-content"',
                                  b'href="cid:nope"'))
t.ok(rsp_ok(code, body, "mo-8", 4004) and "nope" in body,
     "a Content href to no part: 4004", code, body[:400])
code, body = mms("mo-9", "+385910000000",
                 [("text/plain", b"x")] * 17)
t.ok(rsp_ok(code, body, "mo-9", 4004) and "parts" in body,
     "more than 16 parts: 4004", code, body[:400])
code, body = post(ct, raw, auth="mmsc:wrong")
t.eq(code, 401, "wrong MM7 credentials: 401")
time.sleep(0.5)
t.eq(db.q("SELECT count(*) FROM mt")[0][0], mt0, "none of them is answered "
     "by SMS")
t.eq(db.q("SELECT count(*) FROM character")[0][0], n0, "nor makes a "
     "character")
t.ok("gateway mms-mo from=+385910000000 parts=3 photo=" in gw.log() and
     "mms-mo-refused" in gw.log(), "the gateway logs each MMS and refusal")

# --- The nudge page of that draft, in livemail-wapd on the same data -------
wport = free_port()
wapd = subprocess.Popen(
    [os.path.join(B, "livemail-wapd"), "-d", "-v", "-D", gw.data, "-f",
     gw.conf, "-l", "127.0.0.1:%d" % wport, "-u", "http://127.0.0.1:%d" %
     wport], stderr=open(os.path.join(gw.tmp, "wapd.log"), "w"))
t.ok(wait_port(wport), "livemail-wapd on the gateway's data folder")
XH = {"Accept": "application/vnd.wap.xhtml+xml"}


def wget(path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", wport, timeout=30)
    h = dict(XH)
    if body is not None:
        h["Content-Type"] = "application/x-www-form-urlencoded"
    c.request("POST" if body is not None else "GET", path, body=body,
              headers=h)
    r = c.getresponse()
    out = (r.status, r.getheader("Location") or "",
           r.read().decode("utf-8", "replace"))
    c.close()
    return out


def session(n, pin):
    st, loc, _ = wget("/signin", urllib.parse.urlencode({"n": n, "pin": pin}))
    m2 = re.search(r"s=([a-z2-7]{26})", loc)
    return m2.group(1) if m2 else ""


subprocess.run([os.path.join(B, "livemail"), "-D", gw.data, "user", "add",
                "--msisdn", "+385917777777", "--pin", "7777"],
               capture_output=True)
ses = session("+385910000000", "1234")
other = session("+385917777777", "7777")
tok = mt.group(1) if mt else "x"
st, loc, body = wget("/create/mms/%s?s=%s" % (tok, other))
t.ok(st == 404, "another account's phone: 404", st, body[:300])
st, loc, body = wget("/create/mms/%s?s=%s" % (tok, ses))
m2 = re.search(r"/create/([a-z2-7]{26})\?s=", loc)
t.ok(st == 302 and m2, "the sender's phone: the photo becomes a draft", st,
     loc, body[:300])
st, loc, body = wget("/create/%s?s=%s" % (m2.group(1) if m2 else "x", ses))
t.ok(st == 200 and "No face found, place the points." in body and
     "/nudge" not in body and "?p=2.1" in body,
     "its nudge page: no face found, place the points", st, body[:300])
st, loc, body = wget("/create/mms/%s?s=%s" % (tok, ses))
t.ok(st == 404, "the link works once", st)
wapd.terminate()
wapd.wait()
t.eq(gw.stop(), 0, "livemail-gateway stops")
smsc.stop()
sys.exit(t.done())
