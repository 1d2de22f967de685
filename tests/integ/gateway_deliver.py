# livemail-gateway delivering rendered messages (the real
# livemail-renderd) by e-mail through -M to Debian's aiosmtpd
# (tests/integ/smtp_server.py) and by MMS as an MM7 SubmitReq to the test
# MMSC (tests/integ/mmsc.py), both down at first: the deliveries wait,
# then go when the relay and the MMSC are back. TAP on stdout.
import email
import email.policy
import json
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import (PAGE, Gateway, Tap, free_port, helper,  # noqa
                       make_character)
from carrier_lib import Db, missing  # noqa
from wait_lib import wait_log  # noqa

T = os.environ.get("top_srcdir", ".")
t = Tap()
try:
    import aiosmtpd  # noqa
except ImportError:
    missing("python3-aiosmtpd is not installed")

sport, mport = free_port(), free_port()
gw = Gateway(users=1, gateway='retry-min 1\nretry-max 2\n'
             'default-device "3gp"\nshort-code "12345"\n'
             'mail-from "livemail@lm.test"\n'
             'mmsc "http://127.0.0.1:%d/mm7"\nmmsc-interface mm7\n'
             'mm7-vasp-id "lmvasp"\nmm7-vas-id "lmvas"\n'
             'carrier-secret "k4nnel-s3cret"\ncarrier-mm7-user "mmsc"\n'
             'carrier-mm7-password "mm7-pass"\n' % mport,
             args=["-M", "smtp://127.0.0.1:%d" % sport])
t.ok(gw.up, "livemail-gateway up with -M and an MM7 MMSC", gw.log())
db = Db(gw.data)
mlog = os.path.join(gw.tmp, "mmsc.log")
mmsc = subprocess.Popen([sys.executable, os.path.join(T, "tests", "integ",
                         "mmsc.py"), "--port", str(mport), "--log", mlog,
                         "--down", "--report-url",
                         "http://127.0.0.1:%d/mm7" % gw.cport,
                         "--report-auth", "mmsc:mm7-pass"],
                        stdout=subprocess.DEVNULL)
rd = gw.renderd()

c = gw.line()
t.eq(c.cmd("LOGIN +385910000000 1234"), "OK", "LOGIN")
r = make_character(c)[1]
t.ok(re.match(r"^OK \d+$", r), "CREATE a character from the photo", r)
cid = r[3:]
r1 = c.cmd("SEND %s friend@example.org Hello by mail." % cid)
r2 = c.cmd("SEND %s +385991230000 Hello by MMS." % cid)
t.ok(r1.startswith("OK ") and r2.startswith("OK "), "SEND to an e-mail "
     "address and to a phone", r1, r2)
mail_tok, mms_tok = r1[3:], r2[3:]
for tok in (mail_tok, mms_tok):
    for _ in range(6):
        st = c.cmd("WAIT %s 20" % tok)
        if not st.startswith(("OK queued", "OK rendering")):
            break
t.ok(st.startswith("OK ready"), "livemail-renderd renders them", st)

q = ("SELECT d.channel, d.state, d.reason FROM delivery d JOIN message m"
     " ON m.id = d.message WHERE m.token = ?")
end = time.time() + 15
while time.time() < end:
    a, b = db.q(q, mail_tok), db.q(q, mms_tok)
    if a and b and a[0][2] and b[0][2]:
        break
    time.sleep(0.1)
t.ok(a and a[0][:2] == ("email", "waiting") and
     "mail relay" in a[0][2] and "refused" in a[0][2],
     "with the relay down the e-mail waits, the reason recorded", a)
t.ok(b and b[0][:2] == ("mms", "waiting") and "4006" in b[0][2],
     "with the MMSC unavailable (4006) the MMS waits", b)
st = c.cmd("STATUS %s" % mail_tok)
t.ok(st.endswith("delivery=email:waiting"), "STATUS shows it waiting", st)

# Back: the relay starts, the MMSC takes requests again.
spool = os.path.join(gw.tmp, "spool")
smtp = subprocess.Popen([sys.executable, os.path.join(T, "tests", "integ",
                         "smtp_server.py"), str(sport), spool],
                        stdout=subprocess.PIPE, text=True)
t.eq(smtp.stdout.readline().strip(), "ready", "the aiosmtpd relay is up")
mmsc.send_signal(signal.SIGUSR1)
end = time.time() + 20
while time.time() < end:
    a, b = db.q(q, mail_tok), db.q(q, mms_tok)
    if a and b and a[0][1] != "waiting" and b[0][1] != "waiting" and \
            a[0][1] != "sending" and b[0][1] != "sending":
        break
    time.sleep(0.2)
t.eq(a[0][:2], ("email", "sent"), "the e-mail goes when the relay is back")
# (Its delivery report may already have made it delivered.)
t.ok(b[0][:2] in (("mms", "sent"), ("mms", "delivered")),
     "the MMS goes when the MMSC is back", b)
t.eq(c.cmd("STATUS %s" % mail_tok)[-len("delivery=email:sent"):],
     "delivery=email:sent", "STATUS shows it sent")

# The e-mail as the relay got it.
with open(os.path.join(spool, "1.json")) as f:
    envl = json.load(f)
t.eq((envl["mail_from"], envl["rcpt_tos"]),
     ("livemail@lm.test", ["friend@example.org"]), "the envelope")
with open(os.path.join(spool, "1.eml"), "rb") as f:
    msg = email.message_from_binary_file(f, policy=email.policy.default)
t.eq(msg.get_content_type(), "multipart/related", "multipart/related")
t.ok("LiveMail" in str(msg["Subject"]) and msg["Message-ID"] and
     msg["Date"], "with Subject, Message-ID and Date", dict(msg.items()))
text = msg.get_body(("plain",)).get_content()
t.ok(PAGE + mail_tok in text and "Hello by mail." in text,
     "the text has the words and the link", text)
gifs = [p for p in msg.walk() if p.get_content_type() == "image/gif"]
gif = db.q("SELECT bytes FROM media m JOIN message g ON g.id = m.message"
           " WHERE g.token = ? AND m.kind = 'gif'", mail_tok)[0][0]
t.ok(len(gifs) == 1 and gifs[0].get_content() == gif and
     gifs[0].get_content_disposition() == "inline",
     "the GIF is inline, byte for byte the rendered one (%d bytes)" %
     len(gif))
html = msg.get_body(("html",)).get_content()
cids = re.findall(r'src="cid:([^"]+)"', html)
t.ok(cids and gifs and gifs[0]["Content-ID"].strip("<>") == cids[0],
     "the HTML shows it by its Content-ID", cids)

# The MMSC's checks of the SubmitReq.
with open(mlog) as f:
    recs = [json.loads(l) for l in f]
checks = [r for r in recs if "check" in r]
bad = [r for r in checks if not r["ok"]]
names = set(r["check"] for r in checks)
t.ok(checks and not bad and "3gp-boxes" in names,
     "the MMSC checked the SOAP envelope, the MIME parts and the 3GP: "
     "%d checks, none failed" % len(checks), bad[:3], sorted(names)[:40])
sid = db.q("SELECT d.smsc_id FROM delivery d JOIN message m ON"
           " m.id = d.message WHERE m.token = ?", mms_tok)[0][0]
t.ok(sid != "", "the MMSC's MessageID is kept with the delivery", sid)

# The MMSC's DeliveryReportReq at the gateway's /mm7 marks it delivered.
q2 = ("SELECT d.state, r.status, r.final FROM delivery d JOIN message m ON"
      " m.id = d.message LEFT JOIN receipt r ON r.delivery = d.id"
      " WHERE m.token = ?")
t.eq(db.until(q2, [("delivered", "Retrieved", 1)], mms_tok),
     [("delivered", "Retrieved", 1)],
     "the MMSC's delivery report (MM7 DeliveryReportReq to /mm7) is "
     "stored and marks the MMS delivered")
# The row commits before our answer reaches the MMSC, which logs it then.
wait_log(mlog, "report-answered")
with open(mlog) as f:
    rep = [json.loads(l) for l in f if "report-answered" in l]
t.ok(rep and rep[-1]["ok"], "the MMSC found our DeliveryReportRsp right",
     rep)
import urllib.request  # noqa
import urllib.error  # noqa
import base64  # noqa


def mm7(body, port=None, auth="mmsc:mm7-pass"):
    """POST body to the gateway's /mm7 (on -C unless port); code, body."""
    h = {"Content-Type": "text/xml"}
    if auth:
        h["Authorization"] = "Basic " + base64.b64encode(
            auth.encode()).decode()
    try:
        r = urllib.request.urlopen(urllib.request.Request(
            "http://127.0.0.1:%d/mm7" % (port or gw.cport), data=body,
            headers=h), timeout=10)
        return r.status, r.read().decode("utf-8", "replace")
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode("utf-8", "replace")


code, body = mm7(b"<not-soap/>")
t.ok(code == 500 and "4004" in body,
     "a malformed MM7 request gets a 4004 DeliveryReportRsp", code, body)

# Forged reports: for a MessageID never sent, with wrong credentials,
# on the phones' -H: stored nowhere, the store the same byte for byte.
sys.path.insert(0, os.path.join(T, "tests", "integ"))
import mmsc as mmsc_mod  # noqa


def dump():
    return subprocess.run(["sqlite3", db.path, ".dump"], check=True,
                          capture_output=True, text=True).stdout


ns = mmsc_mod.MM7_PREFIX + "REL-5-MM7-1-0"
forged = mmsc_mod.report_req(ns, "5.3.0", "forged-1", "mmsc-999",
                             "+385991230000", "", "Retrieved")
mine = mmsc_mod.report_req(ns, "5.3.0", "forged-2", sid, "+385991230000",
                           "", "Rejected")
before = dump()
code, body = mm7(forged)
t.ok(code == 500 and "4004" in body and "forged-1" in body,
     "a report for a MessageID the gateway never sent gets 4004", code,
     body)
code, body = mm7(mine, auth="mmsc:wrong")
t.eq(code, 401, "a report with the wrong MM7 password gets 401")
code, body = mm7(mine, auth=None)
t.eq(code, 401, "a report without credentials gets 401")
code, body = mm7(mine, port=gw.hport)
t.eq(code, 404, "/mm7 on the phones' -H answers 404")
t.ok(dump() == before, "none of them changed a row of the store")
t.ok("mmsc:wrong" not in gw.log() and "bW1zYzp3cm9uZw" not in gw.log()
     and "carrier-refused addr=127.0.0.1 path=/mm7 code=401" in gw.log(),
     "the refusals are logged with the address, never the credentials")

t.eq(c.cmd("QUIT"), "OK bye", "QUIT")
rd.send_signal(signal.SIGTERM)
t.eq(rd.wait(20), 0, "livemail-renderd stops")
t.eq(gw.stop(), 0, "livemail-gateway stops")
smtp.send_signal(signal.SIGTERM)
smtp.wait(10)
mmsc.kill()
mmsc.wait()
r = helper("check", gw.data)
t.ok(r.returncode == 0, "the store is sound", r.stdout, r.stderr)
sys.exit(t.done())
