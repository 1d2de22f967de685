# Shared by the line protocol integration tests (linep_*.py): TAP
# output, a livemail-gateway started on free loopback ports with its own
# data folder, a line client and an HTTP client. Needs $top_builddir.
import atexit
import os
import re
import resource
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

import db_lib
from wait_lib import log_count, wait_log, wait_port  # noqa: F401

B = os.environ.get("top_builddir", ".")
GATEWAY = os.path.join(B, "livemail-gateway")
HELPER = os.path.join(B, "tests", "integ", "linep_helper")
BASE = "http://lm.test:99/"
PAGE = "http://lm.test:99/m/"
# LOGIN's answer; the first user and the owner linep_helper setup makes.
TOKEN = re.compile(r"^OK [a-z2-7]{26}$")
USER = "+385910000000"
OWNER = "+385990000001"


class Tap:
    def __init__(self):
        self.n = 0
        self.failed = 0

    def ok(self, cond, name, *diag):
        self.n += 1
        print("%s %d - %s" % ("ok" if cond else "not ok", self.n, name))
        if not cond:
            self.failed += 1
            for d in diag:
                for line in str(d).splitlines():
                    print("# " + line)
        sys.stdout.flush()
        return cond

    def eq(self, got, want, name):
        return self.ok(got == want, name, "got:  %r" % (got,),
                       "want: %r" % (want,))

    def done(self):
        print("1..%d" % self.n)
        return 1 if self.failed else 0


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


# On PostgreSQL (LM_TEST_DATABASE) each Gateway's data folder has its
# own database: the first the one given, the next ones made beside it.
URIS = {}


def store_uri(data):
    """The postgresql:// URI of data's store; "" on SQLite."""
    if not db_lib.pg():
        return ""
    if data not in URIS:
        uri = db_lib.PG
        if URIS:
            name = "%s_g%d" % (uri.rsplit("/", 1)[1].split("?")[0],
                               len(URIS))
            db_lib.query(None, "CREATE DATABASE " + name)
            uri = uri.rsplit("/", 1)[0] + "/" + name
        URIS[data] = uri
    return URIS[data]


def store_query(data, sql, args=()):
    """sql's rows in data's store, on either back end (db_lib)."""
    return db_lib.query(os.path.join(data, "livemail.db"), sql, args,
                        store_uri(data))


def helper(*args):
    env = dict(os.environ)
    if len(args) > 1 and db_lib.pg():
        env["LM_TEST_DATABASE"] = store_uri(str(args[1]))
    return subprocess.run([HELPER] + [str(a) for a in args], env=env,
                          capture_output=True, text=True, timeout=120)


class Gateway:
    """A livemail-gateway with users and characters made by linep_helper."""

    def __init__(self, users=3, gateway="", limits="rate-limits no",
                 nofile=None, data=None, args=(), env=None):
        self.tmp = tempfile.mkdtemp(prefix="lm-linep.")
        self.data = data or os.path.join(self.tmp, "d")
        os.makedirs(self.data, exist_ok=True)
        self.ids = {}
        if data is None:
            r = helper("setup", self.data, users)
            for kv in r.stdout.split():
                k, v = kv.split("=")
                self.ids[k] = v
        self.lport, self.hport = free_port(), free_port()
        # The carrier's hooks (-C): Kannel's /kannel/*, the MMSC's /mm7.
        self.cport = free_port()
        self.conf = os.path.join(self.tmp, "gw.conf")
        with open(self.conf, "w") as f:
            f.write('server-name "lm-test"\n'
                    "gateway {\n%s\n}\nlimits {\n%s\n}\n" % (gateway, limits))
            if store_uri(self.data):
                f.write('database "%s"\n' % store_uri(self.data))
        self.logpath = os.path.join(self.tmp, "gw.log")
        pre = None
        if nofile:
            def pre():
                resource.setrlimit(resource.RLIMIT_NOFILE, (nofile, nofile))
        self.proc = subprocess.Popen(
            [GATEWAY, "-d", "-v", "-f", self.conf, "-D", self.data,
             "-u", BASE, "-L", "127.0.0.1:%d" % self.lport,
             "-H", "127.0.0.1:%d" % self.hport,
             "-C", "127.0.0.1:%d" % self.cport] + list(args),
            stderr=open(self.logpath, "w"), preexec_fn=pre, env=env)
        atexit.register(self.kill)
        self.up = wait_port(self.lport) and wait_port(self.hport) and \
            wait_port(self.cport)

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        # Kept for a look when LINEP_KEEP is set.
        if not os.environ.get("LINEP_KEEP"):
            shutil.rmtree(self.tmp, ignore_errors=True)

    def renderd(self, workers=1):
        """livemail-renderd on this gateway's data folder, its log in
        rd.log. Under ASan renderd does not free ev_notify and ev_chld at
        exit (its own issue, reported): only the gateway's leaks count."""
        env = dict(os.environ)
        env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + \
            ":detect_leaks=0"
        return subprocess.Popen(
            [os.path.join(B, "livemail-renderd"), "-d"] +
            (["-f", self.conf] if store_uri(self.data) else []) +
            ["-D", self.data,
             "-w", str(workers)], env=env,
            stderr=open(os.path.join(self.tmp, "rd.log"), "w"))

    def log(self):
        with open(self.logpath) as f:
            return f.read()

    def mark(self, text):
        """How many times text is in the log now, for wait_log."""
        return log_count(self.logpath, text)

    def wait_log(self, text, after, limit=10.0):
        """Until the log holds text more than after (a mark) times."""
        return wait_log(self.logpath, text, after, limit)

    def cpu(self):
        with open("/proc/%d/stat" % self.proc.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return -9

    def line(self):
        return Line(self.lport)

    def http(self, body, token=None, method="POST", path="/lmp"):
        if isinstance(body, str):
            body = body.encode()
        req = urllib.request.Request(
            "http://127.0.0.1:%d%s" % (self.hport, path),
            data=body if method == "POST" else None, method=method,
            headers={"Content-Type": "text/plain"})
        if token:
            req.add_header("X-LM-Token", token)
        try:
            with urllib.request.urlopen(req, timeout=30) as r:
                return r.status, r.headers, r.read().decode("utf-8")
        except urllib.error.HTTPError as e:
            return e.code, e.headers, e.read().decode("utf-8", "replace")


class Line:
    """A line protocol client: one reply line at a time."""

    def __init__(self, port, timeout=10):
        self.s = socket.create_connection(("127.0.0.1", port), timeout)
        self.s.settimeout(timeout)
        self.f = self.s.makefile("rb")
        self.greeting = self.get()

    def send(self, data):
        if isinstance(data, str):
            data = data.encode()
        self.s.sendall(data)

    def get(self, timeout=None):
        """A line without its CR LF; None at EOF. timeout: seconds for
        this line alone (the first MASK loads the 95 MB landmark model,
        issue 17, which on a loaded machine takes more than 10 s)."""
        if timeout is not None:
            old = self.s.gettimeout()
            self.s.settimeout(timeout)
            try:
                return self.get()
            finally:
                self.s.settimeout(old)
        b = self.f.readline()
        if not b:
            return None
        return b.decode("utf-8", "replace").rstrip("\r\n")

    def cmd(self, text):
        self.send(text + "\r\n")
        return self.get()

    def data(self):
        """The data lines of a multi-line reply, dot-stuffing undone."""
        out = []
        while True:
            line = self.get()
            if line is None or line == ".":
                return out
            out.append(line[1:] if line.startswith(".") else line)

    def multi(self, text):
        first = self.cmd(text)
        return first, self.data() if first and first.startswith("OK") \
            else []

    def eof(self, limit=5.0):
        """True if the server closes within limit seconds."""
        self.s.settimeout(limit)
        try:
            while True:
                b = self.f.readline()
                if not b:
                    return True
        except (socket.timeout, ConnectionResetError):
            return False

    def close(self):
        self.f.close()
        self.s.close()


def http_lines(body):
    """Reply body to lines; multi-line data kept as they are."""
    return body.replace("\r\n", "\n").rstrip("\n").split("\n")


def photo():
    top = os.environ.get("top_srcdir", ".")
    with open(os.path.join(top, "tests", "data", "photo",
                           "astronaut-256.jpg"), "rb") as f:
        return f.read()


def make_character(c, name="Astro"):
    """MASK, then CREATE with that mask, of the test photo on line c (a
    logged-in Line): the two replies."""
    ph = photo()
    c.send(b"MASK %d\r\n" % len(ph) + ph)
    mask = c.get(timeout=60)
    c.send(b"CREATE %s %d\r\n" % (name.encode(), len(ph)) + ph +
           mask[3:].encode() + b"\r\n")
    return mask, c.get()


def break_store(data):
    """Make every SEND fail inside the store (a 500 for the client)."""
    store_query(data, "ALTER TABLE job RENAME TO job_broken_by_test")
