# livemail-protocol(7) over TCP against the real livemail-gateway: every
# verb, every error code (400 401 403 404 409 413 429 500 503), the
# framing and the limits (10 errors, line and idle timeouts, session
# cap, accept paused on EMFILE). TAP on stdout.
import os
import re
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import (HELPER, OWNER, PAGE, TOKEN, USER, Gateway,  # noqa
                       Tap, break_store, helper, photo,
                       store_query)

t = Tap()
BLOCKED = "+385990000003"

gw = Gateway(users=3, gateway="idle-timeout 3s\nline-timeout 1s")
t.ok(gw.up, "livemail-gateway listens on -L and -H", gw.log())
ids = gw.ids

# Framing and the simple verbs.
c = gw.line()
t.eq(c.greeting, "LM 1 lm-test ready", "greeting: LM 1 <server-name> ready")
t.eq(c.cmd("PING"), "OK PONG", "PING")
c.send("ping\n")
t.eq(c.get(), "OK PONG", "verbs case-insensitive, bare LF accepted")
first, help_lines = c.multi("HELP")
t.eq(first, "OK 12", "HELP: OK <n>")
t.ok(len(help_lines) == 12 and help_lines[0] == "LOGIN <msisdn> <pin>" and
     "SEND <character-id> <recipient> [voice=<name>] <text>" in help_lines and
     "VOICES" in help_lines and
     "WAIT <message-id> [<seconds>]" in help_lines and
     "CREATE <name> [voice=<name>] <nbytes>" in help_lines, "HELP lists <verb> <arguments>",
     help_lines)
c.send("PING\r\n\r\n  \r\nPING\r\n")
t.ok(c.get() == "OK PONG" and c.get() == "OK PONG",
     "empty lines get no reply")
c.send("PING\r\n" * 500)
t.ok([c.get() for _ in range(500)] == ["OK PONG"] * 500,
     "500 pipelined requests")
r = c.cmd("FROB x")
t.eq(r, "ERR 400 unknown verb", "unknown verb: ERR 400, session goes on")
t.eq(c.cmd("PING"), "OK PONG", "still serving after an error")
c.send("PING " + "x" * 5000 + "\r\nPING\r\n")
t.eq(c.get(), "ERR 413 line too long", "a line over 4096 bytes: ERR 413")
t.eq(c.get(), "OK PONG", "the next line is read after a long one")
c.send("PING " + "y" * 4091 + "\r\n")
t.eq(c.get(), "ERR 400 usage: PING", "a 4096-byte line is still a line")
c.send(b"SEND 1 - \xc3\x28\r\n")
t.eq(c.get(), "ERR 400 line is not UTF-8", "a line is checked before the "
     "state: 400")
t.eq(c.cmd("SEND 1 - hello"), "ERR 401 log in first", "SEND before LOGIN: "
     "401")
c.send(b"PING \xc3\x28\r\n")
t.eq(c.get(), "ERR 400 line is not UTF-8", "invalid UTF-8: 400")

# LIST before LOGIN: public characters only.
first, rows = c.multi("LIST")
t.eq(first, "OK 2", "LIST before LOGIN: public ones")
names = dict(x.split(" ", 1) for x in rows)
t.ok(names.get(ids["PUBLIC"]) == "Ana" and
     names.get(ids["DOT"]) == ".dot name", "<character-id> <name> lines",
     rows)

# VOICES: no LOGIN needed; OK n, n "name language description" lines, ".".
first, rows = c.multi("VOICES")
t.ok(first == "OK %d" % len(rows) and len(rows) >= 10 and
     "en+f3 en English (UK), female" in rows and
     all(len(x.split(" ", 2)) == 3 and
         x.split(" ")[0].split("+")[0] == x.split(" ")[1] for x in rows),
     "VOICES before LOGIN: OK n, then name language description", rows)

# LOGIN.
t.ok(c.cmd("LOGIN 0911234567 1234").startswith("ERR 400"),
     "LOGIN with a malformed number: 400")
t.ok(c.cmd("LOGIN %s 12" % USER).startswith("ERR 400"),
     "LOGIN with a malformed pin: 400")
t.eq(c.cmd("LOGIN %s 9999" % USER), "ERR 401 bad msisdn or pin",
     "LOGIN with a wrong pin: 401")
t.eq(c.cmd("LOGIN +385919999999 1234"), "ERR 401 bad msisdn or pin",
     "LOGIN of an unknown number: the same 401")
t.eq(c.cmd("LOGIN %s 5678" % BLOCKED), "ERR 401 bad msisdn or pin",
     "LOGIN of a blocked user: 401")
t.eq(c.cmd("LOGIN %s 1234" % OWNER), "OK", "LOGIN: OK")
first, rows = c.multi("LIST")
t.ok(first == "OK 3" and any(x == ids["OWN"] + " Mine" for x in rows) and
     not any(x.startswith(ids["PRIVATE"] + " ") for x in rows),
     "LIST after LOGIN: own and public, not others' private", rows)

# SEND.
r = c.cmd("SEND %s - Hello from the test, :-) šđčćž" % ids["PUBLIC"])
t.ok(TOKEN.match(r or ""), "SEND: OK <message-id> (a 128-bit token)", r)
msg = r[3:]
r2 = c.cmd("SEND %s +385911234567 To a phone" % ids["OWN"])
t.ok(TOKEN.match(r2 or "") and r2 != r, "SEND own private to an MSISDN", r2)
r3 = c.cmd("SEND %s ana@example.org To a mailbox" % ids["DOT"])
t.ok(TOKEN.match(r3 or ""), "SEND to an e-mail address", r3)
t.eq(c.cmd("SEND %s - not mine" % ids["PRIVATE"]),
     "ERR 403 not your character", "SEND with another's private: 403")
t.eq(c.cmd("SEND 999999 - nobody"), "ERR 404 no such character",
     "SEND with an unknown character: 404")
t.eq(c.cmd("SEND abc - nobody"), "ERR 404 no such character",
     "SEND with a well-formed id not of this store: 404")
t.ok(c.cmd("SEND %s bob hi" % ids["PUBLIC"]).startswith("ERR 400"),
     "SEND to a bad recipient: 400")
t.ok(c.cmd("SEND %s" % ids["PUBLIC"]).startswith("ERR 400 usage"),
     "SEND without text: 400")
t.eq(c.cmd("SEND %s - %s" % (ids["PUBLIC"], "ž" * 1001)),
     "ERR 413 text longer than 1000 characters",
     "SEND with 1001 characters: 413")
r = c.cmd("SEND %s - %s" % (ids["PUBLIC"], "ž" * 1000))
t.ok(TOKEN.match(r or ""), "SEND with 1000 characters (2000 bytes)", r)
# SEND's voice=NAME word: kept in the message for renderd; unknown: 400.
rv = c.cmd("SEND %s - voice=hr+f3 Bok, kako si?" % ids["PUBLIC"])
row = (store_query(gw.data, "SELECT voice, text FROM message WHERE token = ?",
                   ((rv or "")[3:],)) or [None])[0]
t.ok(TOKEN.match(rv or "") and row == ("hr+f3", "Bok, kako si?"),
     "SEND voice=hr+f3: the message keeps the voice, the text without the word", row)
row = (store_query(gw.data, "SELECT voice FROM message WHERE token = ?",
                   (msg,)) or [None])[0]
t.ok(row == ("en",), "SEND without voice=: default-voice", row)
t.eq(c.cmd("SEND %s - voice=klingonx Qapla" % ids["PUBLIC"]),
     'ERR 400 unknown voice "klingonx" (VOICES lists them)',
     "SEND with an unknown voice: 400 naming it")

# STATUS and URL while queued.
t.eq(c.cmd("STATUS " + msg), "OK queued 0 delivery=link:waiting",
     "STATUS: OK <state> <percent> delivery=<channel>:<state>")
st2 = c.cmd("STATUS " + r2[3:])
t.eq(st2, "OK queued 0 delivery=sms:waiting",
     "an MSISDN recipient gets an sms delivery (default-device link)")
t.eq(c.cmd("STATUS " + r3[3:]), "OK queued 0 delivery=email:waiting",
     "an e-mail recipient gets an email delivery")
t.eq(c.cmd("STATUS nosuchmessage"), "ERR 404 no such message",
     "STATUS of an unknown id: 404")
t.ok(c.cmd("STATUS a.b").startswith("ERR 400"), "STATUS of a bad id: 400")
t.eq(c.cmd("URL %s gif" % msg), "ERR 409 not ready", "URL while queued: 409")
t.ok(c.cmd("URL %s jpg" % msg).startswith("ERR 400"), "URL bad kind: 400")
t.eq(c.cmd("URL nosuchmessage gif"), "ERR 404 no such message",
     "URL of an unknown id: 404")

# WAIT: out of time, woken by a notification, woken by the poll.
t0 = time.time()
t.eq(c.cmd("WAIT %s 1" % msg), "OK queued 0 delivery=link:waiting",
     "WAIT runs out: the STATUS reply")
t.ok(0.9 <= time.time() - t0 < 2.0, "after about its seconds (%.2f s)" %
     (time.time() - t0))
t.eq(c.cmd("WAIT %s 0" % msg), "OK queued 0 delivery=link:waiting",
     "WAIT 0 answers at once")
t.ok(c.cmd("WAIT %s soon" % msg).startswith("ERR 400"),
     "WAIT with bad seconds: 400")
w = gw.mark("to=wait")
c.send("WAIT %s 5\r\n" % msg)
gw.wait_log("to=wait", w)
hp = subprocess.Popen([HELPER, "state", gw.data, msg, "ready"],
                      stdout=subprocess.PIPE, text=True)
r = c.get()
woke = time.time()
woke -= float(hp.communicate()[0].split("=")[1])
t.eq(r, "OK ready 100 %s%s delivery=link:sent" % (PAGE, msg),
     "WAIT answers when ready, with the page URL")
t.ok(woke < 0.1, "woken within 100 ms of the notification (%.1f ms)" %
     (woke * 1000))
t.eq(c.cmd("WAIT " + msg), "OK ready 100 %s%s delivery=link:sent" %
     (PAGE, msg), "WAIT on a ready message answers at once")
w = gw.mark("to=wait")
c.send("WAIT %s 10\r\n" % r3[3:])
gw.wait_log("to=wait", w)
hr = helper("state-quiet", gw.data, r3[3:], "failed", "no voice")
changed = float(hr.stdout.split("=")[1])
r = c.get()
# The delivery queue, polling the store too, may fail the e-mail first.
t.ok(r in ('OK failed 0 reason="no voice" delivery=email:waiting',
           'OK failed 0 reason="no voice" delivery=email:failed'),
     "WAIT on failure: reason=...", r)
t.ok(time.time() - changed < 1.6, "without a notification the poll wakes "
     "it (%.2f s)" % (time.time() - changed))
# Whichever came first, the failed message's delivery must end failed.
deadline = time.time() + 10
st = c.cmd("STATUS " + r3[3:])
while not st.endswith("delivery=email:failed") and time.time() < deadline:
    time.sleep(0.05)
    st = c.cmd("STATUS " + r3[3:])
t.eq(st, 'OK failed 0 reason="no voice" delivery=email:failed',
     "the failed message's e-mail delivery fails too")
w = gw.mark("to=wait")
c.send("WAIT %s 500\r\nPING\r\n" % r2[3:])
gw.wait_log("to=wait", w)
helper("state", gw.data, r2[3:], "rendering")
# Not a wait for readiness: time for the progress to reach the waiter
# first, which must keep waiting (the check holds without it, weaker).
time.sleep(0.2)
helper("state", gw.data, r2[3:], "ready")
t.ok(c.get().startswith("OK ready 100 ") and c.get() == "OK PONG",
     "WAIT over 120 s is capped, sleeps through progress, pipelining kept")

# URL when ready.
for kind in ("gif", "3gp", "mp4", "fap", "wav"):
    t.eq(c.cmd("URL %s %s" % (msg, kind)), "OK %s%s.%s" % (PAGE, msg, kind),
         "URL %s starts with base-url" % kind)
t.eq(c.cmd("URL %s page" % msg), "OK %s%s" % (PAGE, msg), "URL page")

# MASK and CREATE.
ph = photo()
c.send(b"MASK %d\r\n" % len(ph) + ph)
r = c.get(timeout=60)
pts = r[3:] if r else ""
# Issue 17: the 26 points, then face=found confidence=N (0 to 1).
fields = pts.split(" ")
t.ok(r and r.startswith("OK 11.4:") and len(fields) == 28 and
     all(re.match(r"^\d+\.\d+:-?\d+(\.\d+)?,-?\d+(\.\d+)?$", p)
         for p in fields[:26]) and fields[26] == "face=found" and
     re.match(r"^confidence=(0\.\d\d|1\.00)$", fields[27]) and
     float(fields[27][11:]) >= 0.5,
     "MASK: OK, 26 points fdp:x,y, face=found confidence=N", r)
# A photo with no face: the generic points, and the reply says so.
with open(os.path.join(os.environ.get("top_srcdir", "."), "tests", "data",
                       "photo", "noface-meadow.jpg"), "rb") as f:
    meadow = f.read()
c.send(b"MASK %d\r\n" % len(meadow) + meadow)
r = c.get() or ""
t.ok(r.startswith("OK 11.4:") and len(r.split(" ")) == 29 and
     r.endswith(" face=none confidence=0.00"),
     "MASK of a meadow: the generic points, face=none confidence=0.00", r)
c.send(b"MASK 10\r\n0123456789PING\r\n")
t.ok(c.get().startswith("ERR 400 photo:") and c.get() == "OK PONG",
     "MASK of bytes that are no photo: 400, and resynchronised")
t.eq(c.cmd("MASK 0"), "ERR 400 empty photo", "MASK 0: 400")
c.send(b"CREATE Astro %d\r\n" % len(ph) + ph + pts.encode() + b"\r\n")
r = c.get()
t.ok(r and re.match(r"^OK \d+$", r), "CREATE: OK <character-id>", r)
new_id = r[3:] if r else ""
t.ok(os.path.exists(os.path.join(gw.data, "characters", new_id,
                                 "character.lmm")),
     "the face is adapted into DATA/characters/<id>")
t.ok(not [x for x in os.listdir(os.path.join(gw.data, "characters"))
          if x.startswith(".")], "no half-built folder left")
first, rows = c.multi("LIST")
t.ok(new_id + " Astro" in rows, "the new character is listed", rows)
# CREATE's voice=NAME: the character's own voice, which SEND speaks with.
c.send(b"CREATE Vox voice=fr+f3 %d\r\n" % len(ph) + ph + pts.encode() +
       b"\r\n")
r = c.get(timeout=60)
t.ok(r and re.match(r"^OK \d+$", r), "CREATE Vox voice=fr+f3: OK", r)
vox = r[3:] if r else "0"
rows = store_query(gw.data, "SELECT id, voice FROM character WHERE id IN "
                   "(?, ?) ORDER BY id", (int(new_id or 0), int(vox)))
t.ok([tuple("" if v is None else str(v) for v in x) for x in rows] ==
     [(new_id, ""), (vox, "fr+f3")],
     "the store keeps its voice; one made without it has none", rows)
first, rows = c.multi("LIST")
t.ok(vox + " Vox" in rows, "... and it is listed", rows)
rv = c.cmd("SEND %s - Bonjour" % vox)
row = (store_query(gw.data, "SELECT voice FROM message WHERE token = ?",
                   (rv[3:],)) or [None])[0] if rv.startswith("OK ") else rv
t.ok(row == ("fr+f3",), "a SEND without voice= speaks with it", row)
rv = c.cmd("SEND %s - voice=de Guten Tag" % vox)
row = (store_query(gw.data, "SELECT voice FROM message WHERE token = ?",
                   (rv[3:],)) or [None])[0] if rv.startswith("OK ") else rv
t.ok(row == ("de",), "a SEND with voice= still chooses another", row)
send_err = c.cmd("SEND %s - voice=klingonx hi" % vox)
c.send(b"CREATE Klingon voice=klingonx %d\r\n" % len(ph) + ph +
       pts.encode() + b"\r\nPING\r\n")
r = c.get()
t.ok(r == send_err == 'ERR 400 unknown voice "klingonx" (VOICES lists '
     'them)' and c.get() == "OK PONG", "CREATE with an unknown voice: "
     "SEND's 400 naming it, photo and points read", (r, send_err))
t.eq(store_query(gw.data, "SELECT count(*) FROM character WHERE name = ?",
                 ("Klingon",)), [(0,)], "... and no character made")
c.send(b"CREATE Half %d\r\n" % len(ph) + ph + b"3.5:1,2 3.6:3,4\r\n")
r = c.get()
t.ok(r and r.startswith("ERR 400 missing points: 11.4 11.1"),
     "CREATE with missing points: 400 naming them", r)
bad = " ".join(p if not p.startswith("3.5:") else "3.5:9000,9000"
               for p in pts.split(" "))
c.send(b"CREATE Off %d\r\n" % len(ph) + ph + bad.encode() + b"\r\n")
r = c.get()
t.ok(r and r.startswith("ERR 400") and "3.5" in r,
     "CREATE with a point off the photo: 400 naming it", r)
c.send(b"CREATE my face %d\r\n" % len(ph) + ph + pts.encode() +
       b"\r\nPING\r\n")
t.ok(c.get().startswith("ERR 400 usage: CREATE") and c.get() == "OK PONG",
     "a refused CREATE still reads photo and points")

# Anonymous MASK/CREATE: 401, bytes still read.
a = gw.line()
a.send(b"MASK %d\r\n" % len(ph) + ph + b"PING\r\n")
t.ok(a.get() == "ERR 401 log in first" and a.get() == "OK PONG",
     "MASK before LOGIN: 401, photo read anyway")
a.send(b"CREATE X %d\r\n" % len(ph) + ph + pts.encode() + b"\r\nPING\r\n")
t.ok(a.get() == "ERR 401 log in first" and a.get() == "OK PONG",
     "CREATE before LOGIN: 401, photo and points read anyway")
a.send(b"MASK 10485761\r\n")
t.ok(a.get() == "ERR 413 photo larger than 10485760 bytes" and a.eof(),
     "MASK over 10 MiB: 413 and closed")
b2 = gw.line()
b2.cmd("LOGIN %s 1234" % USER)
b2.send(b"CREATE Big 99999999\r\n")
t.ok(b2.get() == "ERR 413 photo larger than 10485760 bytes" and b2.eof(),
     "CREATE over 10 MiB: 413 and closed")

# Ten errors in a row.
e = gw.line()
for i in range(9):
    e.send("NOPE\r\n")
r = [e.get() for _ in range(9)]
t.ok(all(x == "ERR 400 unknown verb" for x in r) and
     e.cmd("PING") == "OK PONG", "nine errors, then OK: still open")
e.send("NOPE\r\n" * 10)
r = [e.get() for _ in range(11)]
t.ok(r[:10] == ["ERR 400 unknown verb"] * 10 and
     r[10] == "ERR 400 too many errors" and e.eof(),
     "ten errors in a row: ERR 400 too many errors, closed", r)
o = gw.line()
t.eq(o.cmd("PING"), "OK PONG", "other sessions undisturbed")

# QUIT.
t.eq(c.cmd("QUIT"), "OK bye", "QUIT: OK bye")
t.ok(c.eof(), "then the server closes")

# Partial-line and idle timeouts (line-timeout 1s, idle-timeout 3s).
p = gw.line()
idle = gw.line()
t0 = time.time()
p.send("PIN")
t.ok(p.eof(4), "a partial line is closed after line-timeout (%.1f s)" %
     (time.time() - t0))
t.ok(idle.eof(6) and time.time() - t0 >= 2.5,
     "an idle session is closed after idle-timeout (%.1f s)" %
     (time.time() - t0))

# 500: the store fails; nothing of it reaches the client.
z = gw.line()
z.cmd("LOGIN %s 1234" % OWNER)
break_store(gw.data)
r = z.cmd("SEND %s - after the break" % ids["PUBLIC"])
t.eq(r, "ERR 500 internal error", "a store failure: ERR 500 internal error")
t.ok("job_broken" not in r and "internal-error verb=SEND" in gw.log(),
     "the reason is logged, not sent")
t.eq(z.cmd("PING"), "OK PONG", "the session goes on after a 500")
t.eq(gw.stop(), 0, "SIGTERM stops the gateway with status 0")

# Rate limits (429) and the session cap (503).
rl = Gateway(users=2, gateway="max-sessions 2",
             limits="rate-limits yes\nlogins-per-minute 2\n"
                    "messages-per-hour 1\nrequests-per-minute 25")
t.ok(rl.up, "a gateway with rate limits and max-sessions 2")
x = rl.line()
t.eq(x.cmd("LOGIN %s 9999" % USER), "ERR 401 bad msisdn or pin", "login 1")
t.eq(x.cmd("LOGIN %s 1234" % USER), "OK", "login 2")
t.eq(x.cmd("LOGIN %s 1234" % USER), "ERR 429 rate limited",
     "the third login in a minute: 429")
t.ok(TOKEN.match(x.cmd("SEND %s - one" % rl.ids["PUBLIC"]) or ""),
     "the first message of the hour")
t.eq(x.cmd("SEND %s - two" % rl.ids["PUBLIC"]), "ERR 429 rate limited",
     "the second: 429")
y = rl.line()
busy = socket.create_connection(("127.0.0.1", rl.lport), 5)
busy.settimeout(5)
t.eq(busy.recv(100), b"ERR 503 busy\r\n", "over max-sessions: ERR 503 busy")
t.eq(busy.recv(100), b"", "and closed")
busy.close()
replies = [x.cmd("PING") for _ in range(25)]
t.ok("ERR 429 rate limited" in replies and replies[0] == "OK PONG",
     "requests-per-minute per address: 429", replies[-3:])
t.eq(y.cmd("PING"), "ERR 429 rate limited", "the limit is per address")
t.eq(rl.stop(), 0, "stopped")

# EMFILE: with descriptors gone, accept pauses instead of spinning.
fd = Gateway(users=1, nofile=96, gateway="max-sessions 1000")
t.ok(fd.up, "a gateway with 96 descriptors")
hold = []
try:
    for i in range(120):
        s = socket.create_connection(("127.0.0.1", fd.hport), 2)
        hold.append(s)
except OSError:
    pass
fd.wait_log("accept-paused", 0)
late = socket.create_connection(("127.0.0.1", fd.lport), 5)
late.settimeout(5)
time.sleep(0.3)
cpu0 = fd.cpu()
time.sleep(1.0)
spent = fd.cpu() - cpu0
t.ok("accept-paused" in fd.log(), "descriptors exhausted: accept paused",
     fd.log()[-2000:])
t.ok(spent < 0.3, "not spinning while paused (%.2f s CPU in 1 s)" % spent)
for s in hold:
    s.close()
try:
    g = late.recv(100)
except socket.timeout:
    g = b""
t.ok(g.startswith(b"LM 1 lm-test ready") or g == b"ERR 503 busy\r\n",
     "descriptors back: the waiting connection is served", g)
late.close()
t.eq(fd.stop(), 0, "stopped")
sys.exit(t.done())
