# Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
# The checks of wapd_mms.sh: GET /mms/TOKEN of a running livemail-wapd
# over a store with a message livemail-renderd rendered (T1) and three it
# did not (T2-T4, moved on here through SQLite). Each m-retrieve-conf is
# read by tshark's MMSE dissector as the body of an HTTP POST in a
# synthetic capture, the approach of mms_tshark.sh. Prints TAP.
import http.client
import os
import re
import socket
import sqlite3
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tshark_lib  # noqa
from wapd_lib import done, ok, Resp, wait_port  # noqa

PORT = int(os.environ["PORT"])
T1, T2, T3, T4 = (os.environ[k] for k in ("T1", "T2", "T3", "T4"))
TMP, DB, LOG = os.environ["TMP"], os.environ["DB"], os.environ["LOG"]
MMS = "application/vnd.wap.mms-message"
LIMIT = 300 * 1024




def get(path, method="GET", **hd):
    c = http.client.HTTPConnection("127.0.0.1", PORT, timeout=20)
    c.request(method, path, headers={k.replace("_", "-"): v for k, v in hd.items()})
    r = Resp(c.getresponse())
    c.close()
    return r


def dissect(name, body):
    """tshark's tree of body, and what it found malformed or warned of."""
    return tshark_lib.dissect(TMP, name, body)


def parts_of(tree):
    """The multipart body as tshark shows it: type, location, SMIL srcs."""
    parts, cur = [], None
    for line in tree.splitlines():
        m = re.match(r"\s*Part: (\d+), content-type: (\S+)", line)
        if m:
            cur = {"n": int(m.group(1)), "type": m.group(2), "location": None,
                   "ctype": None, "srcs": []}
            parts.append(cur)
            continue
        if cur is None:
            continue
        m = re.match(r"\s*Content-Location: (.*)$", line)
        if m and cur["location"] is None:
            cur["location"] = m.group(1).strip()
        m = re.match(r"\s*Content-Type: (.*)$", line)
        if m and cur["ctype"] is None:
            cur["ctype"] = m.group(1).strip()
        cur["srcs"] += re.findall(r'\bsrc="([^"]*)"', line)
    return parts


def check_pdu(label, body, media_type, media_loc, mine=False):
    """mine: fetched by the recipient's phone (the trusted header names
    it), which alone is shown the numbers."""
    tree, bad = dissect(label, body)
    ok(bad == "" and "m-retrieve-conf" in tree,
       "%s: tshark decodes it, nothing malformed, no warning" % label, bad or tree[-800:])
    created = db.execute("SELECT created FROM message WHERE token = ?",
                         (T1,)).fetchone()[0]
    date = time.strftime("%b %e, %Y %H:%M:%S", time.gmtime(created))
    want = ["X-Mms-Message-Type: m-retrieve-conf (0x84)",
            "X-Mms-MMS-Version: 1.0",
            "Message-Id: " + T1,
            "Date: %s.000000000 UTC" % date,
            "Content-Type: application/vnd.wap.multipart.related; "
            "type=application/smil; Start=<smil>"]
    nums = ["From: +385911234567/TYPE=PLMN", "To: +385917654321/TYPE=PLMN",
            "Subject: LiveMail from +385911234567"]
    if mine:
        want += nums
    else:
        want.append("Subject: LiveMail from Eileen")
    miss = [w for w in want if w not in tree]
    ok(not miss, "%s: Message-Id the token, Date, %sSubject, "
       "multipart.related starting with the SMIL" %
       (label, "From, To, " if mine else ""), miss)
    if not mine:
        ok(b"+38591" not in body and b"38591" not in body,
           "%s: no MSISDN for whoever has the link" % label)
    ps = parts_of(tree)
    types = [p["type"] for p in ps]
    # A GIF is silent: its slide carries the speech as AMR-NB too.
    sound = media_type == "image/gif"
    want = ["application/smil", media_type, "text/plain"]
    ok(types == want + (["audio/amr"] if sound else []),
       "%s: parts SMIL, %s, text/plain%s" % (label, media_type,
       ", audio/amr" if sound else ""), types)
    if len(ps) != len(want) + sound:
        return tree
    if sound:
        amr = ps.pop()
        ok(amr["location"] == "face.amr" and
           re.search(r'<audio\b[^\n]*\n\s*src="face.amr"', tree) is not None,
           "%s: the SMIL plays face.amr with the picture" % label, amr)
    smil, media, text = ps
    if sound:
        smil["srcs"] = [x for x in smil["srcs"] if x != "face.amr"]
    locs = set(p["location"] for p in ps[1:])
    ok(smil["srcs"] and set(smil["srcs"]) == locs and
       media["location"] == media_loc,
       "%s: the SMIL's srcs %s name the parts %s" % (label, smil["srcs"], sorted(locs)))
    tag = "<video" if media_type == "video/3gpp" else "<img"
    ok(re.search(r'%s\b[^\n]*\n\s*src="%s"' % (tag, re.escape(media_loc)), tree) is not None,
       "%s: the SMIL shows %s as %s>" % (label, media_loc, tag))
    ok(text["ctype"] == "text/plain; charset=UTF-8" and
       "Hello Bob, this is Ann." in tree,
       "%s: the text part, UTF-8" % label, text)
    return tree


ok(wait_port(PORT), "livemail-wapd listens")
db = sqlite3.connect(DB)

# --- A rendered message, as a GIF and as a 3GP by Accept -------------------------
GIF_ACCEPT = MMS + ", image/gif, image/jpeg, text/plain, application/smil"
VID_ACCEPT = MMS + ", image/gif, video/3gpp, text/plain, application/smil"
g = get("/mms/" + T1, Accept=GIF_ACCEPT)
ok(g.status == 200 and g.h("Content-Type") == MMS and 0 < len(g.body) <= LIMIT,
   "GIF phone: 200 %s, %d bytes (at most %d)" % (MMS, len(g.body), LIMIT), g)
v = get("/mms/" + T1, Accept=VID_ACCEPT)
ok(v.status == 200 and v.h("Content-Type") == MMS and 0 < len(v.body) <= LIMIT,
   "3GP phone: 200, %d bytes" % len(v.body), v)
gif_len = db.execute("SELECT length(m.bytes) FROM media m JOIN message g ON "
                     "g.id = m.message WHERE g.token = ? AND m.kind = 'gif'",
                     (T1,)).fetchone()[0]
tgp_len = db.execute("SELECT length(m.bytes) FROM media m JOIN message g ON "
                     "g.id = m.message WHERE g.token = ? AND m.kind = '3gp'",
                     (T1,)).fetchone()[0]
amr = db.execute("SELECT m.bytes FROM media m JOIN message g ON "
                 "g.id = m.message WHERE g.token = ? AND m.kind = 'amr'",
                 (T1,)).fetchone()
amr = amr[0] if amr else b""
ok(amr[:6] == b"#!AMR\n" and len(amr) > 6 + 32 * 40 and amr in g.body and
   amr not in v.body,
   "the GIF's PDU carries the message's AMR-NB speech (%d bytes), the 3GP's not"
   % len(amr))
ok(gif_len + len(amr) < len(g.body) < gif_len + len(amr) + 1024 and
   tgp_len < len(v.body) < tgp_len + 1024,
   "each is the renderer's files and under 1 KB around them (GIF %d + AMR %d, 3GP %d)" %
   (gif_len, len(amr), tgp_len))
print("# m-retrieve-conf of the 10 s message: GIF %d bytes, 3GP %d bytes" %
      (len(g.body), len(v.body)))
tree = check_pdu("gif", g.body, "image/gif", "face.gif")
ok("Compuserve GIF, Version: GIF89a" in tree, "the GIF part is dissected as a GIF")
dur = re.search(r'dur="(\d+)ms"', tree)
wav = db.execute("SELECT m.bytes FROM media m JOIN message g ON g.id = m.message"
                 " WHERE g.token = ? AND m.kind = 'wav'", (T1,)).fetchone()[0]
k, wav_ms = 12, None
while k + 8 <= len(wav):   # RIFF chunks: fmt's byte rate, data's length
    cid, clen = wav[k:k + 4], struct.unpack("<I", wav[k + 4:k + 8])[0]
    if cid == b"fmt ":
        rate = struct.unpack("<I", wav[k + 16:k + 20])[0]
    elif cid == b"data":
        wav_ms = clen * 1000.0 / rate
        break
    k += 8 + clen + (clen & 1)
ok(dur and wav_ms and 9500 <= wav_ms <= 12000 and abs(int(dur.group(1)) - wav_ms) <= 150,
   "the slide lasts as long as the speech (%s ms, WAV %.0f ms)" %
   (dur.group(1) if dur else "?", wav_ms or 0))
check_pdu("3gp", v.body, "video/3gpp", "face.3gp")
ok(b"ftyp3gp" in v.body and b"GIF89a" not in v.body, "... the 3GP itself, no GIF")
ok(g.h("ETag") and v.h("ETag") and g.h("ETag") != v.h("ETag") and
   "Accept" in g.h("Vary"), "ETags differ by medium, Vary: Accept",
   (g.h("ETag"), v.h("ETag"), g.h("Vary")))
r = get("/mms/" + T1, Accept=GIF_ACCEPT, If_None_Match=g.h("ETag"))
ok(r.status == 304 and r.body == b"", "If-None-Match: 304", r)
r = get("/mms/" + T1, Accept=VID_ACCEPT, If_None_Match=g.h("ETag"))
ok(r.status == 200 and r.body == v.body, "the GIF's ETag does not match the 3GP", r)
r = get("/mms/" + T1, "HEAD", Accept=VID_ACCEPT)
ok(r.status == 200 and r.body == b"" and r.h("Content-Length") == str(len(v.body)),
   "HEAD: the length, no body", r)
r = get("/mms/" + T1, Accept=MMS + ", image/gif, video/3gpp;q=0")
ok(r.status == 200 and b"video/3gpp" not in r.body, "video/3gpp;q=0: the GIF", r)

# --- No Accept that says: the device record, else the GIF --------------------
r = get("/mms/" + T1, Accept="*/*")
ok(r.status == 200 and r.body == g.body, "only */*, no device seen: the GIF", r)
r = get("/", Accept="text/vnd.wap.wml, video/3gpp, */*", X_MSISDN="385917654321",
        User_Agent="Nokia6600/1.0")
ok(r.status == 200, "the recipient's phone seen through the trusted header", r)
r = get("/mms/" + T1, Accept="*/*")
ok(r.status == 200 and r.body == v.body, "now */* gets the 3GP (its device record)", r)
r = get("/mms/" + T1)
ok(r.status == 200 and r.body == v.body, "... and so does no Accept at all", r)
r = get("/mms/" + T1, Accept="*/*", X_MSISDN="385917654321")
ok(r.status == 200 and b"video/3gpp" in r.body and r.body != v.body,
   "the fetcher named by the trusted header: its record", r)
check_pdu("3gp, by the recipient's phone", r.body, "video/3gpp", "face.3gp",
          mine=True)
r = get("/mms/" + T1, Accept="*/*", X_MSISDN="385911234567")
ok(r.status == 200 and r.body == g.body, "another number without a record: the GIF", r)
dev = db.execute("SELECT accept FROM device WHERE msisdn = '+385917654321'").fetchone()
ok(dev and "video/3gpp" in dev[0], "an MMS fetch leaves the browser's record as it was",
   dev)
log = open(LOG, encoding="utf-8", errors="replace").read()
ok(re.search(r"mms-retrieved message=\d+ part=gif why=accept", log) and
   re.search(r"mms-retrieved message=\d+ part=gif why=default", log) and
   re.search(r"mms-retrieved message=\d+ part=3gp why=device", log),
   "the log says what chose the part (accept, device, default)")

# --- Not ready, failed, unknown --------------------------------------------------
r = get("/mms/" + T2, Accept=GIF_ACCEPT)
ok(r.status == 503 and r.h("Retry-After") == "5" and "still being made" in r.text,
   "queued: 503 with Retry-After and why", r)
db.execute("UPDATE message SET state = 1, progress = 40 WHERE token = ?", (T2,))
db.commit()
r = get("/mms/" + T2, Accept=GIF_ACCEPT)
ok(r.status == 503 and "rendering, 40%" in r.text, "rendering: 503, how far", r)
db.execute("UPDATE message SET state = 3, reason = 'speech synthesis failed'"
           " WHERE token = ?", (T3,))
db.commit()
r = get("/mms/" + T3, Accept=GIF_ACCEPT)
ok(r.status == 410 and "speech synthesis failed" in r.text, "failed: 410 with the reason", r)
for path in ("/mms/" + "a" * 26, "/mms/abc", "/mms/", "/mms/%s.gif" % T1):
    r = get(path)
    ok(r.status == 404, "%s: 404" % path, r)
r = get("/mms/" + T1, "POST")
ok(r.status == 405, "POST: 405", r)

# --- Too large ---------------------------------------------------------------------
mid = db.execute("SELECT id FROM message WHERE token = ?", (T4,)).fetchone()[0]
gif = db.execute("SELECT m.bytes FROM media m JOIN message g ON g.id = m.message"
                 " WHERE g.token = ? AND m.kind = 'gif'", (T1,)).fetchone()[0]
db.execute("UPDATE message SET state = 2, progress = 100 WHERE id = ?", (mid,))
db.execute("INSERT INTO media (message, kind, mime, etag, bytes, created) VALUES"
           " (?, '3gp', 'video/3gpp', 'bigvideoaaaaaaaaaaaaaaaaaa', zeroblob(400000), 0)",
           (mid,))
db.execute("INSERT INTO media (message, kind, mime, etag, bytes, created) VALUES"
           " (?, 'gif', 'image/gif', 'smallgifaaaaaaaaaaaaaaaaaa', ?, 0)", (mid, gif))
db.commit()
r = get("/mms/" + T4, Accept=VID_ACCEPT)
ok(r.status == 200 and b"GIF89a" in r.body and b"video/3gpp" not in r.body,
   "a 3GP over 300 KB: the GIF stands in", r)
db.execute("UPDATE media SET bytes = zeroblob(350000) WHERE message = ? AND kind = 'gif'",
           (mid,))
db.commit()
r = get("/mms/" + T4, Accept=VID_ACCEPT)
ok(r.status == 413 and "too large" in r.text and "3gp 392 KB" in r.text and
   "gif 343 KB" in r.text and "/m/" + T4 in r.text,
   "nothing fits: 413 with the sizes and the message page", r)

sys.exit(done())
