# livemail-gateway -S against the npm smpp SMSC (tests/integ/smsc.mjs):
# MOs in the SMS language (HELP, LIST, SEND, the short form, STOP and
# START, quotas, UCS-2, national numbers, a duplicate), replies by
# submit_sm, the delivery of a rendered message by SMS, WAP Push and MMS
# notification, receipts stored, one-time codes, the charging log, and
# the faults: a link dropped with a submit in flight, ESME_RTHROTTLED,
# bad PDUs. TAP on stdout.
import os
import re
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import Gateway, Tap, helper  # noqa
from carrier_lib import Db, Smsc  # noqa

t = Tap()
smsc = Smsc("--system-id", "lmgw", "--password", "secret")
t.ok(smsc.port > 0, "the npm smpp SMSC listens")
ctmp = tempfile.mkdtemp(prefix="lm-charge.")
charge = os.path.join(ctmp, "charging.csv")
gw = Gateway(users=1, gateway='retry-min 1\n'
             'charging-log "%s"\n' % charge,
             limits="rate-limits yes\nsms-per-hour 6\n"
             "messages-per-hour 1000\nrequests-per-minute 100000",
             args=["-S", "smpp://lmgw:secret@127.0.0.1:%d?source=12345"
                   "&bind=trx" % smsc.port])
t.ok(gw.up, "livemail-gateway up with -S", gw.log())
db = Db(gw.data)
pub = db.q("SELECT id FROM character WHERE name = 'Ana'")[0][0]

b = smsc.wait(lambda e: e["event"] == "bind", 10)
t.ok(b is not None and b["mode"] == "transceiver" and
     b["system_id"] == "lmgw" and b["status"] == 0,
     "binds as a transceiver with the URL's system_id and password", b)
time.sleep(0.2)


def reply(to, contains=None, limit=8.0):
    """The next SMS to to, its parts joined (UDH 00 03 ref n i)."""
    first = smsc.submit_to(to.lstrip("+"), limit, contains)
    if first is None or not first["udh"].startswith("0003"):
        return first
    ref, n = first["udh"][4:6], int(first["udh"][6:8], 16)
    parts = {int(first["udh"][8:10], 16): first["text"]}
    while len(parts) < n:
        e = smsc.wait(lambda e: e["event"] == "submit" and
                      e["to"] == to.lstrip("+") and
                      e["udh"][:6] == "0003" + ref, limit)
        if e is None:
            return None
        parts[int(e["udh"][8:10], 16)] = e["text"]
    first = dict(first)
    first["text"] = "".join(parts[i] for i in sorted(parts))
    first["parts"] = n
    return first


def log_until(gw, pattern, limit=15.0):
    """Poll the gateway's log until pattern matches a line; the match."""
    end = time.time() + limit
    while True:
        m = pattern.search(gw.log())
        if m is not None or time.time() >= end:
            return m
        time.sleep(0.05)


def mo(frm, text, kind="mo"):
    smsc.cmd("%s %s 12345 %s" % (kind, frm, text))


# HELP, LIST.
mo("+385991111111", "help")
r = reply("+385991111111")
t.ok(r is not None and "LIST" in r["text"] and "STOP" in r["text"] and
     r["from"] == "12345" and r.get("parts", 1) <= 3,
     "HELP is answered by submit_sm from the short code, in at most 3 "
     "concatenated SMS", r)
mo("+385990000001", "LIST")
r = reply("+385990000001")
t.ok(r is not None and "Ana (%d)" % pub in r["text"],
     "LIST names the characters with their ids", r)

# The short form: a message, then its delivery by SMS with a receipt.
mo("+385990000001", "Ana +385992222222 Hello there, friend")
r = reply("+385990000001")
m = re.search(r"/m/([a-z2-7]{26})", r["text"]) if r else None
t.ok(m is not None and "+385992222222" in r["text"],
     "the short form sends a message and answers with its page", r)
tok = m.group(1) if m else ""
rows = db.q("SELECT m.recipient, m.text, d.channel, d.state FROM message m"
            " JOIN delivery d ON d.message = m.id WHERE m.token = ?", tok)
t.eq(rows, [("+385992222222", "Hello there, friend", "sms", "waiting")],
     "the message and its SMS delivery are stored, waiting for the render")
t.ok(helper("render", gw.data, 1).returncode == 0, "the message is rendered")
r = reply("+385992222222", "/m/" + tok)
t.ok(r is not None and r["regdel"] == 1 and
     "LiveMail from +385990000001" in r["text"] and
     "Hello there, friend" in r["text"],
     "the recipient gets an SMS with the link, asking for a receipt", r)
rows = db.until("SELECT d.state FROM delivery d JOIN message m ON"
                " m.id = d.message WHERE m.token = ?", [("delivered",)], tok)
t.eq(rows, [("delivered",)], "the receipt marks the delivery delivered")
rows = db.q("SELECT r.status, r.final FROM receipt r JOIN delivery d ON"
            " d.id = r.delivery JOIN message m ON m.id = d.message"
            " WHERE m.token = ?", tok)
t.eq(rows, [("DELIVRD", 1)], "the receipt is stored against the delivery")

# SEND with an id, from a number with no account yet.
mo("+385993333333", "SEND %d - Hi from a new number" % pub)
r = reply("+385993333333")
t.ok(r is not None and "/m/" in r["text"],
     "SEND by a number with no account answers with the page", r)
t.eq(db.q("SELECT count(*) FROM user WHERE msisdn = '+385993333333'"),
     [(1,)], "the carrier's number became an account")

# Errors get a reply that says what is wrong.
mo("+385990000001", "Nobody +385992222222 hi")
r = reply("+385990000001")
t.ok(r is not None and "no character" in r["text"].lower(),
     "an unknown character is named in the reply", r)
mo("+385990000001", "Ana 12ab hi")
r = reply("+385990000001")
t.ok(r is not None and "recipient" in r["text"].lower(),
     "a bad recipient is named in the reply", r)

# A duplicate (the SMSC lost our deliver_sm_resp): one MO, one reply.
mo("+385994444444", "HELP twice", "mo-twice")
r = reply("+385994444444")
again = reply("+385994444444", limit=1.5)
t.ok(r is not None and again is None,
     "an MO delivered twice is answered once", again)
t.eq(db.q("SELECT count(*) FROM mo WHERE source = '+385994444444'"),
     [(1,)], "and stored once")

# STOP and START.
mo("+385995555555", "Stop")
r = reply("+385995555555")
t.ok(r is not None and "START" in r["text"], "STOP is confirmed once", r)
mo("+385995555555", "HELP")
t.ok(reply("+385995555555", limit=1.5) is None,
     "a STOPped number gets no more replies")
mo("+385990000001", "Ana +385995555555 are you there")
r = reply("+385990000001")
t.ok(r is not None and "does not take" in r["text"],
     "messages to a STOPped number are refused", r)
mo("+385995555555", "START")
r = reply("+385995555555")
t.ok(r is not None and "welcome back" in r["text"], "START undoes STOP", r)

# The per-sender quota: 6 an hour answered, one notice, then silence.
for i in range(8):
    mo("+385996666666", "HELP %d" % i)
got = []
while True:
    r = reply("+385996666666", limit=2.0)
    if r is None:
        break
    got.append(r["text"])
t.eq(len(got), 7, "6 MOs answered, then one notice")
t.ok(len(got) == 7 and "this hour" in got[-1], "the notice says why",
     got[-1:])
t.eq(db.q("SELECT count(*) FROM mo WHERE source = '+385996666666'"),
     [(8,)], "every MO over the quota is still stored")

# UCS-2 and national numbers.
text = "Zdravo, čćžšđ 😀 你好"
mo("+385990000001", "Ana - " + text, "mo-ucs2")
r = reply("+385990000001")
t.ok(r is not None and "/m/" in r["text"], "a UCS-2 MO sends a message", r)
t.eq(db.q("SELECT text FROM message ORDER BY id DESC LIMIT 1"), [(text,)],
     "its text arrives intact")
mo("0997654321", "HELP", "mo-national")
r = reply("+385997654321")
t.ok(r is not None and r["to_ton"] == 1,
     "a national number is answered as +385... (E.164, TON 1)", r)

# WAP Push and MMS by the device wapd saw for the number.
db2 = __import__("sqlite3").connect(db.path, timeout=10)
db2.execute("INSERT INTO device (msisdn, user_agent, accept, seen) VALUES"
            " ('+385997000001', 'Nokia6230', 'text/vnd.wap.wml, image/gif',"
            " 0), ('+385997000002', 'SonyEricssonK750i', 'application/"
            "vnd.wap.mms-message, video/3gpp', 0)")
db2.commit()
db2.close()
# (Another sender: +385990000001 has had its 6 MOs of the hour.)
mo("+385990000009", "Ana +385997000001 push me")
r1 = reply("+385990000009")
mo("+385990000009", "Ana +385997000002 mms me")
r2 = reply("+385990000009")
t.ok(r1 and r2 and "/m/" in r1["text"] and "/m/" in r2["text"],
     "two more messages are sent", r1, r2)
queued = db.q("SELECT count(*) FROM job WHERE state = 0")[0][0]
t.ok(helper("render", gw.data, queued).returncode == 0,
     "they are rendered (with the %d before them)" % (queued - 2))
p = reply("+385997000001")
# (npm smpp hands the UDH over without its length octet.)
t.ok(p is not None and p["udh"].startswith("05040b8423f0") and
     p["dc"] == 4 and re.match("^[0-9a-f]{2}06[0-9a-f]{2}aeaf82",
                              p["text"]) is not None,
     "a WML phone gets a WAP Push SI: port 2948, 8-bit, WSP push of "
     "application/vnd.wap.sic", p)
p = reply("+385997000002")
t.ok(p is not None and p["udh"].startswith("05040b8423f0") and
     re.match("^[0-9a-f]{2}06[0-9a-f]{2}beaf84", p["text"]) is not None
     and "8c82" in p["text"],
     "an MMS phone gets an m-notification-ind by WAP Push", p)
t.eq(db.q("SELECT d.channel FROM delivery d WHERE d.address IN"
          " ('+385997000001', '+385997000002') ORDER BY d.address"),
     [("wappush",), ("mms",)], "the channel chosen is recorded")

# One-time codes queued by wapd go out by SMS; the code is then forgotten.
db2 = __import__("sqlite3").connect(db.path, timeout=10)
db2.execute("INSERT INTO mt (kind, dest, text, created, updated) VALUES"
            " ('otp', '+385998888888', 'LiveMail code: 424242', 0, 0)")
db2.commit()
db2.close()
r = reply("+385998888888", limit=5)
t.ok(r is not None and "424242" in r["text"], "a queued OTP is sent", r)
t.eq(db.until("SELECT text, state FROM mt WHERE kind = 'otp'",
              [("", "delivered")]), [("", "delivered")],
     "its code is cleared once it is out")

# Faults. Throttled: back off and go on.
smsc.cmd("throttle 2")
mo("+385999000001", "HELP")
r = reply("+385999000001", limit=15)
th = [e for e in smsc.drain(0.2) if e["event"] == "throttled"]
t.ok(r is not None, "after ESME_RTHROTTLED twice the reply still goes", r)
# The link drops with a submit in flight: resent after the reconnect.
smsc.cmd("hold")
mo("+385999000002", "HELP")
first = reply("+385999000002")
smsc.cmd("kill")
b = smsc.wait(lambda e: e["event"] == "bind", 10)
second = reply("+385999000002", limit=10)
t.ok(first is not None and b is not None and second is not None,
     "a submit in flight when the link drops is sent again after the "
     "reconnect", first, second)
# Its own MT (the store's id, the gateway's log line), not another's.
ids = db.q("SELECT id FROM mt WHERE dest = '+385999000002'")
mtid = ids[0][0] if len(ids) == 1 else 0
t.eq(db.until("SELECT state FROM mt WHERE id = ?", [("delivered",)], mtid),
     [("delivered",)], "and gets through")
dup = re.compile(r"gateway mt id=%d .*possible-duplicate=1" % mtid)
t.ok(log_until(gw, dup) is not None,
     "the resend is logged as a possible duplicate", ids)
# The receipts of its parts may reach the store before the outcome of
# the send that carries the reason: wait for the row to say so.
t.eq(db.until("SELECT state, instr(reason, 'possible duplicate') > 0"
              " FROM mt WHERE id = ?", [("delivered", 1)], mtid),
     [("delivered", 1)], "and marked so in the store")
# Bad PDUs: generic_nack, and the session goes on.
time.sleep(0.3)
for kind in ("wrong-length", "unknown-id", "truncated-tlv", "oversized"):
    smsc.cmd("bad " + kind)
nacks = []
end = time.time() + 5
while len(nacks) < 4 and time.time() < end:
    e = smsc.wait(lambda e: e["event"] == "nack", 1)
    if e:
        nacks.append(e)
t.eq(len(nacks), 4, "each bad PDU gets a generic_nack")
mo("+385999000003", "HELP")
t.ok(reply("+385999000003") is not None, "and the session goes on")

# The charging log.
with open(charge) as f:
    lines = f.read().splitlines()
t.eq(lines[0], "time,event,id,msisdn,peer,channel,parts,status,via",
     "the charging log starts with its header")
kinds = set(l.split(",")[1] for l in lines[1:])
t.ok({"mo", "mt", "delivery", "receipt"} <= kinds,
     "it has MO, MT, delivery and receipt records", sorted(kinds))
t.ok(any(re.match(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ,delivery,\d+,"
                  r"\+385992222222,d\d+,sms,1,sent,smpp$", l)
         for l in lines), "a delivery's record",
     [l for l in lines if "delivery" in l][:3])

# Shutdown: unbind.
t.eq(gw.stop(), 0, "livemail-gateway stops on SIGTERM")
t.ok(smsc.wait(lambda e: e["event"] == "unbind", 5) is not None,
     "and unbinds first")
r = helper("check", gw.data)
t.ok(r.returncode == 0, "the store is sound", r.stdout, r.stderr)
smsc.stop()
shutil.rmtree(ctmp, ignore_errors=True)
sys.exit(t.done())
