# The fleet test's phone (fleet.sh): LOGIN on the line protocol, then N
# SENDs of character C, RATE a second, each token on stdout as its OK
# comes. A SEND that fails (ERR, a cut connection, the database away) is
# sent again on a new connection: only an OK counts as accepted. RATE 0
# (bench/bench_fleet.sh): one at a time, each WAITed for until ready,
# "token seconds" on stdout (submit to ready).
import socket
import sys
import time

host, port, n, char, rate = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), \
    sys.argv[4], float(sys.argv[5])
MSISDN, PIN = "+385911234567", "4321"


class Line:
    def __init__(self):
        self.s = socket.create_connection((host, port), 5)
        self.f = self.s.makefile("rb")
        if not self.f.readline().startswith(b"LM 1 "):
            raise OSError("greeting")
        if self.cmd("LOGIN %s %s" % (MSISDN, PIN)) != "OK":
            raise OSError("login")

    def cmd(self, line):
        self.s.sendall(line.encode() + b"\r\n")
        r = self.f.readline()
        if not r:
            raise OSError("closed")
        return r.decode().rstrip("\r\n")


c = None
sent = retried = 0
end = time.time() + 150
while sent < n and time.time() < end:
    try:
        if c is None:
            c = Line()
        t0 = time.time()
        r = c.cmd("SEND %s +385917654321 Fleet message %d" % (char, sent))
        if not r.startswith("OK "):
            raise OSError(r)
        if rate == 0:
            st = ""
            while not st.startswith("OK ready") and time.time() < end:
                st = c.cmd("WAIT %s 20" % r[3:])
            print("%s %.4f" % (r[3:], time.time() - t0), flush=True)
        else:
            print(r[3:], flush=True)
            time.sleep(1.0 / rate)
        sent += 1
    except OSError as e:
        retried += 1
        print("# retry after: %s" % e, file=sys.stderr, flush=True)
        c = None
        time.sleep(0.2)
print("# sent=%d retried=%d" % (sent, retried), file=sys.stderr)
sys.exit(0 if sent == n else 1)
