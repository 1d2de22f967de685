#!/usr/bin/env python3
# Copyright (c) 2026 The LiveMail authors
#
# Permission to use, copy, modify, and distribute this software for any
# purpose with or without fee is hereby granted, provided that the above
# copyright notice and this permission notice appear in all copies.
#
# THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
# WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
# MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
# ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
# WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
# ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
# OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.

"""A test MMSC for MM7 SubmitReq (3GPP TS 23.140 §8.7.1), stdlib only.

It takes POSTs, checks the SOAP 1.1 envelope and the MIME structure of
"SOAP Messages with Attachments" strictly, decodes the GIF (LZW, every
frame) and walks the 3GP's ISO boxes, writes each check as one JSON line
to --log, and answers a SubmitRsp (1000, a MessageID), or, at the first
problem, an HTTP 500 SOAP Fault with an RSErrorRsp 4004 whose Details
name it. --status N answers N after the checks pass (a SubmitRsp below
2000, else a Fault); --down answers every POST with HTTP 503 and a Fault
carrying 4006, and SIGUSR1 toggles that at run time.

--report-url URL: about 0.2 s after accepting a SubmitReq, POST a
DeliveryReportReq (23.140 §8.7.5; SOAP 1.1 text/xml, SOAPAction "") for
its MessageID and recipient to URL, with MMStatus --report-status
(Retrieved), and log {"check": "report-answered", ...}: ok when the
answer is HTTP 200 and a DeliveryReportRsp with StatusCode 1000 and the
same TransactionID (mustUnderstand="1").

Usage: mmsc.py --port N [--port-file F] --log FILE [--status N] [--down]
       [--report-url URL [--report-status S]]
(--port 0 takes any free port and writes it to F once listening.)
"""

import argparse
import base64
import email
import email.policy
import json
import os
import re
import signal
import struct
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
import xml.etree.ElementTree as ET
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

ENV = "http://schemas.xmlsoap.org/soap/envelope/"
MM7_PREFIX = "http://www.3gpp.org/ftp/Specs/archive/23_series/23.140/schema/"
MM7_NS = re.compile(re.escape(MM7_PREFIX) + r"REL-([56])-MM7-1-[0-9]+$")
MAX_BODY = 8 * 1024 * 1024
# The xs:sequence of SubmitReq in the REL-5/REL-6 MM7 schemas.
ORDER = ["MM7Version", "SenderIdentification", "Recipients", "ServiceCode",
         "LinkedID", "MessageClass", "TimeStamp", "ReplyCharging",
         "EarliestDeliveryTime", "ExpiryDate", "DeliveryReport",
         "ReadReply", "Priority", "Subject", "ChargedParty",
         "ChargedPartyID", "DistributionIndicator", "DeliveryCondition",
         "ApplicID", "ReplyApplicID", "AuxApplicInfo", "ContentClass",
         "DRMContent", "Content"]


class Problem(Exception):
    def __init__(self, check, detail):
        super().__init__(check)
        self.check, self.detail = check, detail


class State:
    def __init__(self, args):
        self.args, self.down = args, args.down
        self.lock, self.count, self.reports = threading.Lock(), 0, 0

    def log(self, rec):
        with self.lock:
            with open(self.args.log, "a", encoding="utf-8") as f:
                f.write(json.dumps(rec, sort_keys=True) + "\n")


class Checks:
    def __init__(self, state):
        self.state = state

    def __call__(self, name, cond, detail=""):
        rec = {"check": name, "ok": bool(cond)}
        if detail:
            rec["detail"] = detail
        self.state.log(rec)
        if not cond:
            raise Problem(name, detail)


def lzw_pixels(data, mcs):
    """The number of pixels GIF LZW data decodes to (GIF89a §22-23)."""
    if not 2 <= mcs <= 8:
        raise ValueError("LZW minimum code size %d" % mcs)
    clear, eoi = 1 << mcs, (1 << mcs) + 1
    size, table, prev, out = mcs + 1, None, None, 0
    val, nbits, pos = int.from_bytes(data, "little"), len(data) * 8, 0

    def reset():
        return [bytes([i]) for i in range(clear)] + [b"", b""]
    table = reset()
    while pos + size <= nbits:
        code = (val >> pos) & ((1 << size) - 1)
        pos += size
        if code == clear:
            table, size, prev = reset(), mcs + 1, None
            continue
        if code == eoi:
            return out
        if code < len(table):
            entry = table[code]
            if prev is not None and len(table) < 4096:
                table.append(prev + entry[:1])
        elif code == len(table) and prev is not None:
            entry = prev + prev[:1]
            table.append(entry)
        else:
            raise ValueError("LZW code %d out of the table" % code)
        out += len(entry)
        prev = entry
        if len(table) == (1 << size) and size < 12:
            size += 1
    raise ValueError("LZW data without an end code")


def gif_decode(b):
    """(width, height, frames) of a GIF whose every frame decodes."""
    try:
        return gif_frames(b)
    except (IndexError, struct.error):
        raise ValueError("the GIF ends early (%d octets)" % len(b))


def gif_frames(b):
    if b[:6] not in (b"GIF87a", b"GIF89a"):
        raise ValueError("no GIF signature")
    w, h, flags = struct.unpack("<HHB", b[6:11])
    p = 13 + (3 * (2 << (flags & 7)) if flags & 0x80 else 0)
    frames = 0
    while True:
        c = b[p]
        p += 1
        if c == 0x3B:
            break
        if c == 0x21:
            p += 1
            while b[p]:
                p += b[p] + 1
            p += 1
        elif c == 0x2C:
            x, y, iw, ih, f = struct.unpack("<HHHHB", b[p:p + 9])
            p += 9
            if x + iw > w or y + ih > h or iw == 0 or ih == 0:
                raise ValueError("frame %d outside the screen" % frames)
            if f & 0x80:
                p += 3 * (2 << (f & 7))
            mcs, data = b[p], bytearray()
            p += 1
            while b[p]:
                data += b[p + 1:p + 1 + b[p]]
                p += b[p] + 1
            p += 1
            n = lzw_pixels(bytes(data), mcs)
            if n != iw * ih:
                raise ValueError("frame %d: %d pixels, not %d"
                                 % (frames, n, iw * ih))
            frames += 1
        else:
            raise ValueError("block 0x%02x at %d" % (c, p - 1))
    if frames == 0:
        raise ValueError("no image")
    return w, h, frames


def boxes(b, start, end):
    """ISO/IEC 14496-12 §4.2 boxes from start to end, exactly."""
    out, p = [], start
    while p < end:
        if end - p < 8:
            raise ValueError("truncated box header at %d" % p)
        size, typ = struct.unpack(">I4s", b[p:p + 8])
        hdr = 8
        if size == 1:
            size, hdr = struct.unpack(">Q", b[p + 8:p + 16])[0], 16
        elif size == 0:
            size = end - p
        if size < hdr or p + size > end:
            raise ValueError("box %r overruns its parent" % typ)
        out.append((typ.decode("latin-1"), p + hdr, p + size))
        p += size
    return out


def threegp_check(b):
    """The handler types of a 3GP (3GPP TS 26.244) file's tracks."""
    top = boxes(b, 0, len(b))
    if not top or top[0][0] != "ftyp":
        raise ValueError("no ftyp box first")
    _, s, e = top[0]
    brands = [b[s:s + 4]] + [b[i:i + 4] for i in range(s + 8, e, 4)]
    if not any(x.startswith(b"3g") for x in brands):
        raise ValueError("no 3GP brand in %r" % brands)
    names = [t for t, _, _ in top]
    if "moov" not in names or "mdat" not in names:
        raise ValueError("moov or mdat missing: %r" % names)
    _, s, e = top[names.index("moov")]
    handlers = []
    for t, ts, te in boxes(b, s, e):
        if t != "trak":
            continue
        kids = dict((k, (ks, ke)) for k, ks, ke in boxes(b, ts, te))
        if "tkhd" not in kids or "mdia" not in kids:
            raise ValueError("trak without tkhd or mdia")
        mdia = dict((k, (ks, ke)) for k, ks, ke in boxes(b, *kids["mdia"]))
        if "hdlr" not in mdia or "minf" not in mdia:
            raise ValueError("mdia without hdlr or minf")
        hs = mdia["hdlr"][0]
        handlers.append(b[hs + 8:hs + 12].decode("latin-1"))
    if "vide" not in handlers:
        raise ValueError("no video track: %r" % handlers)
    return handlers


def cid_of(part):
    v = part.get("Content-ID")
    return v.strip() if v else None


def decode(part):
    """The octets of a part by its Content-Transfer-Encoding, strictly."""
    cte = (part.get("Content-Transfer-Encoding") or "7bit").strip().lower()
    if part.is_multipart():
        raise ValueError("a multipart where content was expected")
    if cte == "base64":
        raw = part.get_payload(decode=False)
        if any(ord(c) >= 0x80 for c in raw):
            raise ValueError("8-bit octet in base64")
        lines = raw.encode("ascii").split(b"\r\n")
        if any(len(x) > 76 for x in lines):
            raise ValueError("base64 line over 76 columns")
        return base64.b64decode(b"".join(lines), validate=True)
    # compat32 hands 7bit/8bit octets back as they came (surrogateescape).
    octets = part.get_payload(decode=True)
    if cte == "7bit":
        if any(c >= 0x80 for c in octets):
            raise ValueError("8-bit octet in a 7bit part")
        return octets
    if cte in ("8bit", "binary"):
        return octets
    if cte == "quoted-printable":
        return part.get_payload(decode=True)
    raise ValueError("unknown Content-Transfer-Encoding %s" % cte)


def text_of(el):
    return (el.text or "").strip() if el is not None else ""


def check_request(headers, body, ck):
    """Runs every check; returns the TransactionID and the namespace."""
    ck("soapaction", headers.get("SOAPAction") is not None,
       "SOAPAction: %s (SOAP 1.1 §6.1.1 wants one)"
       % headers.get("SOAPAction"))
    ctype = headers.get("Content-Type") or ""
    msg = email.message_from_bytes(
        b"MIME-Version: 1.0\r\nContent-Type: " + ctype.encode("latin-1") +
        b"\r\n\r\n" + body, policy=email.policy.compat32)
    ck("content-type", msg.get_content_type() == "multipart/related",
       ctype)
    ck("type-text-xml", msg.get_param("type") == "text/xml",
       "type=%r" % msg.get_param("type"))
    start = msg.get_param("start")
    ck("start-param", bool(start), "start=%r" % start)
    defects = [str(d) for p in msg.walk() for d in p.defects]
    parts = msg.get_payload()
    ck("mime-parse", not defects and isinstance(parts, list) and
       len(parts) >= 2, "; ".join(defects) or "%d parts" % len(parts))
    soap = [p for p in parts if cid_of(p) == start]
    ck("start-part", len(soap) == 1 and soap[0] is parts[0] and
       soap[0].get_content_type() == "text/xml",
       "start %s names %d parts" % (start, len(soap)))
    try:
        xml = decode(soap[0])
        if b"<!DOCTYPE" in xml:
            raise ET.ParseError("a DTD (SOAP 1.1 §3 forbids it)")
        env = ET.fromstring(xml)
        err = ""
    except (ET.ParseError, ValueError) as e:
        env, err = None, str(e)
    ck("soap-xml", env is not None, err)
    ck("envelope", env.tag == "{%s}Envelope" % ENV, env.tag)
    header = env.find("{%s}Header" % ENV)
    tid = None
    for el in list(header) if header is not None else []:
        if el.tag.endswith("}TransactionID"):
            tid = el
    ns = tid.tag[1:tid.tag.index("}")] if tid is not None else ""
    ck("header-transaction-id", tid is not None and MM7_NS.match(ns) and
       text_of(tid), "TransactionID in %r" % ns)
    ck("must-understand", tid.get("{%s}mustUnderstand" % ENV) == "1",
       "mustUnderstand=%r" % tid.get("{%s}mustUnderstand" % ENV))
    bodyel = env.find("{%s}Body" % ENV)
    req = list(bodyel)[0] if bodyel is not None and len(bodyel) else None
    ck("submitreq", req is not None and req.tag == "{%s}SubmitReq" % ns,
       req.tag if req is not None else "empty Body")
    q = "{%s}" % ns
    version = text_of(req.find(q + "MM7Version"))
    ck("mm7-version", re.fullmatch(r"\d+\.\d+\.\d+", version) and
       version.split(".")[0] == MM7_NS.match(ns).group(1),
       "MM7Version %r in %s" % (version, ns))
    names = [c.tag[len(q):] if c.tag.startswith(q) else c.tag for c in req]
    idx = [ORDER.index(n) if n in ORDER else -1 for n in names]
    ck("element-order", -1 not in idx and idx == sorted(set(idx)),
       " ".join(names))
    sid = req.find(q + "SenderIdentification")
    addr = sid.find(q + "SenderAddress") if sid is not None else None
    ck("sender-identification", sid is not None and
       text_of(sid.find(q + "VASPID")) and
       (addr is None or len(addr) == 1 and text_of(addr[0])),
       "VASPID %r" % text_of(sid.find(q + "VASPID") if sid is not None
                             else None))
    number = text_of(req.find(q + "Recipients/" + q + "To/" + q + "Number"))
    ck("recipient-number", re.fullmatch(r"\+?[1-9][0-9]{0,14}", number),
       "Number %r" % number)
    dr = req.find(q + "DeliveryReport")
    ck("delivery-report", dr is None or text_of(dr) in ("true", "false"),
       text_of(dr))
    content = req.find(q + "Content")
    href = content.get("href", "") if content is not None else ""
    target = "<%s>" % urllib.parse.unquote(href[4:])
    mm = [p for p in parts if cid_of(p) == target]
    ck("content-href", href.startswith("cid:") and len(mm) == 1,
       "href %r" % href)
    c = mm[0]
    inner = c.get_payload()
    istart = c.get_param("start")
    sm = [p for p in inner if cid_of(p) == istart] \
        if isinstance(inner, list) else []
    ck("content-multipart", c.get_content_type() == "multipart/related"
       and isinstance(inner, list) and len(sm) == 1 and
       c.get_param("type") == sm[0].get_content_type(),
       "%s start=%r type=%r" % (c.get_content_type(), istart,
                                c.get_param("type")))
    ck("smil-start", sm[0].get_content_type() == "application/smil",
       sm[0].get_content_type())
    octets = {}
    for p in inner:
        try:
            octets[id(p)] = decode(p)
        except ValueError as e:
            ck("part-encoding", False, "%s: %s" % (cid_of(p), e))
    ck("part-encoding", True, "%d parts" % len(inner))
    try:
        smil = ET.fromstring(octets[id(sm[0])])
        err = ""
    except ET.ParseError as e:
        smil, err = None, str(e)
    ck("smil-xml", smil is not None and smil.tag.endswith("smil"), err)
    missing = []
    for el in smil.iter():
        src = el.get("src")
        if src is None:
            continue
        if src.startswith("cid:"):
            hit = [p for p in inner
                   if cid_of(p) == "<%s>" % urllib.parse.unquote(src[4:])]
        else:
            hit = [p for p in inner
                   if (p.get("Content-Location") or "").strip() == src]
        if len(hit) != 1:
            missing.append(src)
    ck("smil-refs", not missing, "unresolved: %s" % " ".join(missing)
       if missing else "every src names a part")
    for p in inner:
        t, o = p.get_content_type(), octets[id(p)]
        if t == "image/gif":
            try:
                w, h, n = gif_decode(o)
                ok, detail = True, "%dx%d, %d frames" % (w, h, n)
            except ValueError as e:
                ok, detail = False, "%s: %s" % (cid_of(p), e)
            ck("gif-decodes", ok, detail)
        elif t == "video/3gpp":
            try:
                ok, detail = True, "tracks " + " ".join(threegp_check(o))
            except (ValueError, struct.error) as e:
                ok, detail = False, "%s: %s" % (cid_of(p), e)
            ck("3gp-boxes", ok, detail)
        elif t.startswith("text/") and t != "text/xml":
            try:
                o.decode(p.get_content_charset() or "us-ascii")
                ok, detail = True, p.get_content_charset() or "us-ascii"
            except (LookupError, UnicodeDecodeError) as e:
                ok, detail = False, str(e)
            ck("text-decodes", ok, detail)
    sender = text_of(addr[0]) if addr is not None and len(addr) else ""
    return text_of(tid), ns, version, number, sender


def envelope(ns, tid, body):
    head = ""
    if tid:
        head = ('<env:Header><mm7:TransactionID xmlns:mm7="%s" '
                'env:mustUnderstand="1">%s</mm7:TransactionID></env:Header>'
                % (ns, escape(tid)))
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<env:Envelope '
            'xmlns:env="%s">%s<env:Body>%s</env:Body></env:Envelope>\n'
            % (ENV, head, body)).encode("utf-8")


def escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


NAMES = {1000: "Success", 2007: "Message format corrupt",
         3000: "Server Error", 4004: "Validation error",
         4006: "Service unavailable"}


def fault(ns, tid, code, details):
    fc = "env:Server" if 3000 <= code < 4000 or code == 4006 else \
        "env:Client"
    return envelope(ns, tid, (
        '<env:Fault><faultcode>%s</faultcode><faultstring>%s</faultstring>'
        '<detail><RSErrorRsp xmlns="%s"><MM7Version>5.3.0</MM7Version>'
        '<Status><StatusCode>%d</StatusCode><StatusText>%s</StatusText>'
        '<Details>%s</Details></Status></RSErrorRsp></detail></env:Fault>'
        % (fc, "Server error" if fc == "env:Server" else "Client error", ns,
           code, NAMES.get(code, "Error"), escape(details))))


class Handler(BaseHTTPRequestHandler):
    server_version = "lm-test-mmsc/1"

    def log_message(self, fmt, *args):
        pass

    def answer(self, code, body):
        self.send_response(code)
        self.send_header("Content-Type", 'text/xml; charset="utf-8"')
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def do_POST(self):
        st = self.server.state
        ns = st.args.ns
        n = self.headers.get("Content-Length")
        if n is None or not n.isdigit() or int(n) > MAX_BODY:
            st.log({"verdict": "refused", "problem": "content-length"})
            self.answer(411 if n is None else 413, fault(
                ns, None, 2007, "Content-Length missing or too large"))
            return
        body = self.rfile.read(int(n))
        st.log({"request": self.path, "octets": len(body)})
        if st.down:
            st.log({"verdict": "down"})
            self.answer(503, fault(ns, None, 4006, "the MMSC is down"))
            return
        try:
            tid, ns, version, number, sender = check_request(
                self.headers, body, Checks(st))
        except Problem as p:
            st.log({"verdict": "refused", "problem": p.check,
                    "detail": p.detail})
            self.answer(500, fault(ns, None, 4004, "%s: %s"
                                   % (p.check, p.detail)))
            return
        except Exception as e:  # a bug here, not in the request
            st.log({"verdict": "error", "detail": repr(e)})
            self.answer(500, fault(ns, None, 3000, "test MMSC: %r" % e))
            raise
        with st.lock:
            st.count += 1
            mid = "mmsc-%d" % st.count
        code = st.args.status
        if code >= 2000:
            st.log({"verdict": "refused", "status": code,
                    "transaction_id": tid})
            self.answer(500, fault(ns, tid, code, "as asked by --status"))
            return
        st.log({"verdict": "accepted", "message_id": mid, "status": code,
                "transaction_id": tid})
        if st.args.report_url:
            threading.Thread(target=send_report, daemon=True, args=(
                st, ns, version, mid, number, sender)).start()
        self.answer(200, envelope(ns, tid, (
            '<SubmitRsp xmlns="%s"><MM7Version>5.3.0</MM7Version><Status>'
            '<StatusCode>%d</StatusCode><StatusText>%s</StatusText>'
            '</Status><MessageID>%s</MessageID></SubmitRsp>'
            % (ns, code, NAMES.get(code, "Success"), mid))))


def report_req(ns, version, tid, mid, number, sender, status):
    """A DeliveryReportReq in the schema's order (REL-5/REL-6)."""
    when = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    snd = ("<Sender><ShortCode>%s</ShortCode></Sender>" % escape(sender)
           if sender else "")
    return envelope(ns, tid, (
        '<DeliveryReportReq xmlns="%s"><MM7Version>%s</MM7Version>'
        '<MMSRelayServerID>lm-test-mmsc</MMSRelayServerID>'
        '<MessageID>%s</MessageID><Recipient><Number>%s</Number>'
        '</Recipient>%s<Date>%s</Date><MMStatus>%s</MMStatus>'
        '<StatusText>as asked by --report-status</StatusText>'
        '</DeliveryReportReq>'
        % (ns, escape(version), escape(mid), escape(number), snd, when,
           escape(status))))


def deliver_req(ns, tid, sender, recipient, subject, parts,
                content_cid="mms-content"):
    """An MMSC's DeliverReq (23.140 §8.7.3; a phone's MMS to a short
    code) as SOAP with attachments: (content-type, body). parts is a list
    of (content-type, bytes); a binary part goes in base64 (RFC 2045
    §6.8), the message as a multipart/related with a SMIL first, as
    phones send it."""
    snd = "<Sender><Number>%s</Number></Sender>" % escape(sender)
    subj = "<Subject>%s</Subject>" % escape(subject) if subject else ""
    soap = envelope(ns, tid, (
        '<DeliverReq xmlns="%s"><MM7Version>5.3.0</MM7Version>'
        '<MMSRelayServerID>lm-test-mmsc</MMSRelayServerID>'
        '<LinkedID>lm-linked-%s</LinkedID>%s<Recipients><To><ShortCode>%s'
        '</ShortCode></To></Recipients>%s<Priority>Normal</Priority>'
        '<Content href="cid:%s"/></DeliverReq>'
        % (ns, escape(tid), snd, escape(recipient), subj,
           escape(content_cid))))
    inner_b = "=_lm_test_inner_" + tid
    inner = b""
    smil = (b'<smil><body><par dur="5s"><img src="photo"/></par></body>'
            b'</smil>')
    for i, (ct, data) in enumerate([("application/smil", smil)] + parts):
        inner += ("--%s\r\nContent-Type: %s\r\nContent-ID: <p%d>\r\n"
                  % (inner_b, ct, i)).encode()
        if ct.startswith("text/") or ct == "application/smil":
            inner += b"\r\n" + data + b"\r\n"
        else:
            inner += (b"Content-Transfer-Encoding: base64\r\n\r\n" +
                      base64.encodebytes(data).replace(b"\n", b"\r\n") +
                      b"\r\n")
    inner += ("--%s--\r\n" % inner_b).encode()
    outer_b = "=_lm_test_outer_" + tid
    body = ("--%s\r\nContent-Type: text/xml; charset=\"utf-8\"\r\n"
            "Content-ID: <soap-start>\r\n\r\n" % outer_b).encode()
    body += soap + ("\r\n--%s\r\nContent-Type: multipart/related; "
                    "boundary=\"%s\"; type=\"application/smil\"\r\n"
                    "Content-ID: <%s>\r\n\r\n"
                    % (outer_b, inner_b, content_cid)).encode()
    body += inner + ("\r\n--%s--\r\n" % outer_b).encode()
    ctype = ('multipart/related; boundary="%s"; type="text/xml"; '
             'start="<soap-start>"' % outer_b)
    return ctype, body


def check_report_rsp(code, data, tid):
    """'' when data is a DeliveryReportRsp 1000 for tid, else why not."""
    if code != 200:
        return "HTTP %d" % code
    if b"<!DOCTYPE" in data:
        return "a DTD in the answer"
    try:
        env = ET.fromstring(data)
    except ET.ParseError as e:
        return "not XML: %s" % e
    if env.tag != "{%s}Envelope" % ENV:
        return "root %s" % env.tag
    got = [el for el in env.iterfind("{%s}Header/*" % ENV)
           if el.tag.endswith("}TransactionID") and
           MM7_NS.match(el.tag[1:el.tag.index("}")])]
    if len(got) != 1 or text_of(got[0]) != tid:
        return "TransactionID %r, not %r" % (
            [text_of(g) for g in got], tid)
    if got[0].get("{%s}mustUnderstand" % ENV) != "1":
        return "TransactionID without mustUnderstand=\"1\""
    body = env.find("{%s}Body" % ENV)
    rsp = list(body)[0] if body is not None and len(body) else None
    if rsp is None or not rsp.tag.endswith("}DeliveryReportRsp"):
        return "Body holds %s" % (rsp.tag if rsp is not None else "nothing")
    q = rsp.tag[:rsp.tag.index("}") + 1]
    sc = text_of(rsp.find(q + "Status/" + q + "StatusCode"))
    if sc != "1000":
        return "StatusCode %r (%s)" % (sc, text_of(
            rsp.find(q + "Status/" + q + "StatusText")))
    version = text_of(rsp.find(q + "MM7Version"))
    if not re.fullmatch(r"\d+\.\d+\.\d+", version):
        return "MM7Version %r" % version
    return ""


def send_report(st, ns, version, mid, number, sender):
    time.sleep(0.2)
    with st.lock:
        st.reports += 1
        tid = "mmsc-dr-%d" % st.reports
    body = report_req(ns, version, tid, mid, number, sender,
                      st.args.report_status)
    headers = {"Content-Type": 'text/xml; charset="utf-8"',
               "SOAPAction": '""'}
    if st.args.report_auth:
        # The VASP's credentials, as RFC 7617 §2 sends them.
        headers["Authorization"] = "Basic " + base64.b64encode(
            st.args.report_auth.encode("utf-8")).decode("ascii")
    req = urllib.request.Request(st.args.report_url, data=body,
                                 headers=headers)
    try:
        r = urllib.request.urlopen(req, timeout=5)
        code, data = r.status, r.read()
    except urllib.error.HTTPError as e:
        code, data = e.code, e.read()
    except OSError as e:
        code, data = 0, str(e).encode()
    why = check_report_rsp(code, data, tid) if code else data.decode()
    st.log({"check": "report-answered", "ok": not why, "detail": why or
            "DeliveryReportRsp 1000 for %s (%s %s)" % (
                tid, mid, st.args.report_status),
            "message_id": mid, "transaction_id": tid})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--port", type=int, required=True,
                    help="0: any free port, written to --port-file")
    ap.add_argument("--port-file")
    ap.add_argument("--log", required=True)
    ap.add_argument("--status", type=int, default=1000)
    ap.add_argument("--down", action="store_true")
    ap.add_argument("--ns", default=MM7_PREFIX + "REL-5-MM7-1-0")
    ap.add_argument("--report-url")
    ap.add_argument("--report-status", default="Retrieved")
    ap.add_argument("--report-auth", metavar="USER:PASSWORD",
                    help="HTTP Basic credentials for --report-url")
    args = ap.parse_args()
    srv = ThreadingHTTPServer(("127.0.0.1", args.port), Handler)
    srv.daemon_threads = True
    srv.state = State(args)
    if args.port_file:
        with open(args.port_file + ".tmp", "w") as f:
            f.write("%d\n" % srv.server_address[1])
        os.rename(args.port_file + ".tmp", args.port_file)

    def toggle(signum, frame):
        srv.state.down = not srv.state.down
    signal.signal(signal.SIGUSR1, toggle)
    signal.signal(signal.SIGTERM, lambda s, f: sys.exit(0))
    try:
        srv.serve_forever()
    except (KeyboardInterrupt, SystemExit):
        pass


if __name__ == "__main__":
    main()
