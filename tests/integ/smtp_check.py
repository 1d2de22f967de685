#!/usr/bin/env python3
# Read one saved message (tests/integ/smtp_server.py) with Python's email
# package and print one "RC description" line per check (0 passed) for
# tests/integ/smtp_aiosmtpd.sh to turn into TAP.
# Usage: smtp_check.py EML JSON GIF LINK SUBJECT RCPT
import email.policy
import email.utils
import json
import sys
from email.parser import BytesParser

eml, env, gif_path, link, subject, rcpt = sys.argv[1:7]
raw = open(eml, "rb").read()
sent_gif = open(gif_path, "rb").read()
envelope = json.load(open(env))


def check(cond, what):
    print("%d %s" % (0 if cond else 1, what))


msg = BytesParser(policy=email.policy.default).parsebytes(raw)
check(msg.get_content_type() == "multipart/related" and
      msg.get_param("type") == "multipart/alternative",
      "multipart/related; type=multipart/alternative")
for h in ("From", "To", "Subject", "Date", "Message-ID", "MIME-Version"):
    check(msg[h] is not None, "header %s present" % h)
check(str(msg["Subject"]) == subject, "Subject decodes to the UTF-8 text")
check(str(msg["To"]) == rcpt, "To is the recipient")
check(msg["From"].addresses[0].addr_spec == "lm@example.org" and
      msg["From"].addresses[0].display_name == "LiveMail",
      "From: LiveMail <lm@example.org>")
try:
    d = email.utils.parsedate_to_datetime(str(msg["Date"]))
    check(d.utcoffset() is not None, "Date parses, with a zone")
except (TypeError, ValueError):
    check(False, "Date parses, with a zone")
mid = str(msg["Message-ID"])
check(mid.startswith("<") and mid.endswith("@lm.example.org>"),
      "Message-ID <...@lm.example.org>")

parts = list(msg.iter_parts())
check(len(parts) == 2 and parts[0].get_content_type() ==
      "multipart/alternative" and parts[1].get_content_type() ==
      "image/gif", "related: alternative, then image/gif")
alts = list(parts[0].iter_parts()) if parts else []
check([p.get_content_type() for p in alts] == ["text/plain", "text/html"],
      "alternative: text/plain, then text/html")
# The decoded text keeps the wire's CRLF line ends.
plain = alts[0].get_content().replace("\r\n", "\n") if alts else ""
html = alts[1].get_content() if len(alts) > 1 else ""
check(link in plain, "the text holds the link")
check("\n.a line with a leading dot\n" in plain,
      "a leading dot survives dot-stuffing")
check("From here on, \u20ac 5" in plain, "UTF-8 text (\u20ac) decodes")
check(alts and alts[0].get_content_charset() == "utf-8" and
      alts[0]["Content-Transfer-Encoding"] == "quoted-printable",
      "text/plain is UTF-8, quoted-printable")
img = parts[1] if len(parts) > 1 else None
cid = img["Content-ID"].strip("<>") if img is not None else "?"
check(('src="cid:%s"' % cid) in html, "the HTML shows the GIF by cid:")
check(link.replace("&", "&amp;") in html, "the HTML links the page")
check("&lt;b&gt;no&lt;/b&gt;" in html, "the HTML escapes the text")
check(img is not None and img.get_content_disposition() == "inline",
      "the GIF is inline")
check(img is not None and img.get_content() == sent_gif,
      "the GIF decodes byte-identical (%d octets)" % len(sent_gif))
check(sent_gif[:6] == b"GIF89a", "it is a GIF89a")

defects = [d for p in msg.walk() for d in p.defects]
check(not defects, "no MIME defects %s" % defects)
lines = raw.split(b"\r\n")
check(max(len(l) for l in lines) <= 78, "no line over 78 octets")
check(b"\n" not in raw.replace(b"\r\n", b""), "CRLF line ends only")
check(all(b < 0x80 for b in raw), "7-bit")
check(envelope["mail_from"] == "lm@example.org" and
      envelope["rcpt_tos"] == [rcpt], "envelope MAIL FROM and RCPT TO")
