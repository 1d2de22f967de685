# livemail-protocol(7) over HTTP (POST /lmp on the -H listener) against
# the real livemail-gateway: every verb, LOGIN's token and X-LM-Token,
# every error code (400 401 403 404 409 413 429 500 503). TAP on stdout.
import os
import re
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from linep_lib import (OWNER, PAGE, TOKEN, USER, Gateway, Tap,  # noqa
                       break_store, helper, http_lines, photo)

t = Tap()

gw = Gateway(users=2)
t.ok(gw.up, "livemail-gateway listens on -H", gw.log())
ids = gw.ids


def post(body, token=None):
    code, hdr, text = gw.http(body, token)
    return code, hdr, http_lines(text)


code, hdr, lines = post("PING\r\n")
t.ok(code == 200 and lines == ["OK PONG"], "POST /lmp PING: OK PONG",
     code, lines)
t.ok(hdr.get("Content-Type", "").startswith("text/plain"),
     "replies are text/plain")
code, hdr, lines = post("PING")
t.eq(lines, ["OK PONG"], "the last line needs no line end")
code, _, lines = post("ping\nHELP\r\n")
t.ok(lines[0] == "OK PONG" and lines[1] == "OK 12" and lines[-1] == "." and
     len(lines) == 15, "several lines, several replies", lines)
code, _, lines = post("VOICES\n")
t.ok(code == 200 and lines[0] == "OK %d" % (len(lines) - 2) and
     lines[-1] == "." and "en+f3 en English (UK), female" in lines,
     "VOICES over HTTP without LOGIN: OK n, the voices, .", lines)
_, _, lines = post("PING\r\n" * 1000)
t.ok(lines == ["OK PONG"] * 1000, "a body of 1000 requests, answered in "
     "turns")
code, _, text = gw.http(b"", method="GET")
t.eq(code, 405, "GET /lmp: 405")
code, _, text = gw.http("PING", path="/other")
t.eq(code, 404, "another path: 404")

# Anonymous.
_, _, lines = post("LIST\r\n")
t.ok(lines[0] == "OK 2" and "%s Ana" % ids["PUBLIC"] in lines and
     lines[-1] == ".", "LIST without a token: public ones", lines)
_, _, lines = post("SEND %s - hi\r\n" % ids["PUBLIC"])
t.eq(lines, ["ERR 401 log in first"], "SEND without a token: 401")
_, _, lines = post("SEND %s - hi\r\n" % ids["PUBLIC"], token="nosuchtoken")
t.eq(lines, ["ERR 401 log in first"], "SEND with an unknown token: 401")

# LOGIN gives a token.
_, _, lines = post("LOGIN %s 0000\r\n" % USER)
t.eq(lines, ["ERR 401 bad msisdn or pin"], "LOGIN with a wrong pin: 401")
_, _, lines = post("LOGIN %s 1234\r\n" % OWNER)
t.ok(len(lines) == 1 and TOKEN.match(lines[0]), "LOGIN: OK <token>", lines)
tok = lines[0][3:]
_, _, lines = post("LIST\r\n", tok)
t.ok(lines[0] == "OK 3" and "%s Mine" % ids["OWN"] in lines,
     "LIST with X-LM-Token: own and public", lines)
_, _, lines = post("SEND %s - over HTTP\r\nSEND %s - x\r\nSEND 424242 - x"
                   "\r\nSEND %s - %s\r\n" % (ids["OWN"], ids["PRIVATE"],
                                             ids["PUBLIC"], "x" * 1001), tok)
t.ok(TOKEN.match(lines[0]), "SEND with X-LM-Token: OK <message-id>", lines)
t.eq(lines[1:], ["ERR 403 not your character", "ERR 404 no such character",
                 "ERR 413 text longer than 1000 characters"],
     "403, 404 and 413 in one body")
msg = lines[0][3:]
_, _, lines = post("STATUS %s\r\nURL %s gif\r\nSTATUS nope\r\nURL %s x\r\n"
                   % (msg, msg, msg))
t.eq(lines, ["OK queued 0 delivery=link:waiting", "ERR 409 not ready",
             "ERR 404 no such message",
             "ERR 400 kind is one of gif 3gp mp4 fap wav page"],
     "STATUS and URL need no token: queued, 409, 404, 400")

# WAIT over HTTP, woken by the renderer's notification.
res = {}


def waiter():
    t0 = time.time()
    res["lines"] = post("WAIT %s 10\r\nURL %s mp4\r\n" % (msg, msg))[2]
    res["at"] = time.time()
    res["took"] = time.time() - t0


w = gw.mark("to=wait")
th = threading.Thread(target=waiter)
th.start()
gw.wait_log("to=wait", w)
hr = helper("state", gw.data, msg, "ready")
t.ok(hr.returncode == 0, "the renderer marks it ready", hr.stderr)
th.join(15)
t.eq(res.get("lines"), ["OK ready 100 %s%s delivery=link:sent" %
                        (PAGE, msg), "OK %s%s.mp4" % (PAGE, msg)],
     "WAIT holds the request until ready, then the next line runs")
changed = float(hr.stdout.split("=")[1]) if hr.returncode == 0 else 0
t.ok(res.get("at", 1e9) - changed < 0.1,
     "answered %.1f ms after the notification" %
     ((res.get("at", 1e9) - changed) * 1000))

# LOGIN and use in one body; QUIT ends the token.
_, _, lines = post("LOGIN %s 1234\r\nSEND %s - same body\r\nQUIT\r\nPING\r\n"
                   % (USER, ids["PUBLIC"]))
t.ok(len(lines) == 3 and TOKEN.match(lines[0]) and TOKEN.match(lines[1]) and
     lines[2] == "OK bye", "LOGIN, SEND, QUIT in one body; nothing after QUIT",
     lines)
t2 = lines[0][3:]
_, _, lines = post("SEND %s - after quit\r\n" % ids["PUBLIC"], t2)
t.eq(lines, ["ERR 401 log in first"], "a token ended by QUIT: 401")
_, _, lines = post("QUIT\r\n", tok)
t.eq(lines, ["OK bye"], "QUIT with X-LM-Token")
_, _, lines = post("LIST\r\n", tok)
t.eq(lines[0], "OK 2", "the token is gone: public ones only")

# Photos in the body.
_, _, lines = post("LOGIN %s 1234\r\n" % OWNER)
tok = lines[0][3:]
ph = photo()
_, _, lines = post(b"MASK %d\r\n" % len(ph) + ph + b"PING\r\n", tok)
t.ok(len(lines) == 2 and lines[0].startswith("OK 11.4:") and
     len(lines[0].split(" ")) == 29 and
     lines[0].split(" ")[27] == "face=found" and lines[1] == "OK PONG",
     "MASK in a body: 26 points, face=found confidence=N, then the next "
     "line", lines[:1])
pts = lines[0][3:]
_, _, lines = post(b"CREATE Webby %d\r\n" % len(ph) + ph + pts.encode() +
                   b"\r\nLIST\r\n", tok)
t.ok(re.match(r"^OK \d+$", lines[0]) and
     "%s Webby" % lines[0][3:] in lines, "CREATE in a body, then LIST", lines)
_, _, lines = post(b"MASK %d\r\n" % len(ph) + ph[:100], tok)
t.eq(lines, ["ERR 400 photo cut short"], "a body shorter than nbytes: 400")
_, _, lines = post(b"MASK 20000000\r\nPING\r\n", tok)
t.eq(lines, ["ERR 413 photo larger than 10485760 bytes"],
     "MASK over 10 MiB: 413, the rest of the body dropped")
_, _, lines = post(b"MASK %d\r\n" % len(ph) + ph + b"PING\r\n")
t.eq(lines, ["ERR 401 log in first", "OK PONG"],
     "MASK without a token: 401, photo skipped")

# Ten errors in one body.
_, _, lines = post("NOPE\r\n" * 12 + "PING\r\n")
t.ok(lines == ["ERR 400 unknown verb"] * 10 + ["ERR 400 too many errors"],
     "ten errors in a row end the body's processing", lines)

# 500.
break_store(gw.data)
_, _, lines = post("SEND %s - broken\r\n" % ids["PUBLIC"], tok)
t.eq(lines, ["ERR 500 internal error"], "a store failure: 500, nothing "
     "leaked")
t.eq(gw.stop(), 0, "SIGTERM stops the gateway with status 0")

# 429 and 503 over HTTP.
rl = Gateway(users=1, gateway="max-sessions 2",
             limits="rate-limits yes\nlogins-per-minute 1\n"
                    "requests-per-minute 100")
t.ok(rl.up, "a gateway with rate limits and max-sessions 2")
code, _, text = rl.http("LOGIN %s 1234\r\nLOGIN %s 1234\r\n" % (USER, USER))
lines = http_lines(text)
t.ok(TOKEN.match(lines[0]) and lines[1] == "ERR 429 rate limited",
     "the second login in a minute: 429", lines)
a, b = rl.line(), rl.line()
code, _, text = rl.http("PING\r\n")
t.ok(code == 503 and text == "ERR 503 busy\r\n",
     "sessions at max-sessions: HTTP 503, ERR 503 busy", code, text)
w = rl.mark("linep closed")
a.close()
b.close()
rl.wait_log("linep closed", w + 1)
code, _, text = rl.http("PING\r\n")
t.ok(code == 200 and text == "OK PONG\r\n", "served again after they left",
     code, text)
t.eq(rl.stop(), 0, "stopped")
sys.exit(t.done())
