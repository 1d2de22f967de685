# Shared by the carrier integration tests (gateway_*.py): the npm smpp
# SMSC of tests/integ/smsc.mjs driven over its stdin and stdout, and a
# look into the gateway's store.
import json
import os
import queue
import sqlite3
import subprocess
import sys
import threading
import time

T = os.environ.get("top_srcdir", ".")


def missing(reason):
    """A peer or tool the test needs is not there, or the product did not
    start: skip the whole test, but fail under CI (lib.sh's missing)."""
    if os.environ.get("CI"):
        print("not ok 1 - %s\n1..1" % reason)
        sys.exit(1)
    print("1..0 # SKIP %s" % reason)
    sys.exit(0)


def node_dir():
    """The folder whose node_modules holds smpp (the .sh wrapper sets it)."""
    return os.environ.get("LM_NODE_DIR", os.path.join(T, "tests"))


class Smsc:
    """tests/integ/smsc.mjs: events as dicts, commands as lines."""

    def __init__(self, *args):
        env = dict(os.environ)
        env["LM_NODE_DIR"] = node_dir()
        self.proc = subprocess.Popen(
            ["node", os.path.join(T, "tests", "integ", "smsc.mjs")] +
            list(args), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            text=True, env=env)
        self.events = queue.Queue()
        self.seen = []
        threading.Thread(target=self._read, daemon=True).start()
        ev = self.wait(lambda e: e["event"] == "listening", 15)
        self.port = ev["port"] if ev else 0

    def _read(self):
        for line in self.proc.stdout:
            try:
                self.events.put(json.loads(line))
            except ValueError:
                pass

    def cmd(self, line):
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()

    def wait(self, pred, limit=10.0):
        """The first event (new or already seen) that pred accepts."""
        for e in self.seen:
            if pred(e):
                self.seen.remove(e)
                return e
        end = time.time() + limit
        while time.time() < end:
            try:
                e = self.events.get(timeout=max(0.01, end - time.time()))
            except queue.Empty:
                break
            if pred(e):
                return e
            self.seen.append(e)
        return None

    def drain(self, limit=0.5):
        """Every event within limit seconds, seen ones first."""
        out, self.seen = self.seen, []
        end = time.time() + limit
        while time.time() < end:
            try:
                out.append(self.events.get(timeout=max(0.01,
                                                       end - time.time())))
            except queue.Empty:
                break
        return out

    def submit_to(self, to, limit=10.0, contains=None):
        return self.wait(lambda e: e["event"] == "submit" and
                         e["to"] == to and
                         (contains is None or contains in e["text"]), limit)

    def stop(self):
        try:
            self.cmd("quit")
            self.proc.wait(5)
        except Exception:
            self.proc.kill()


class Db:
    def __init__(self, data):
        self.path = os.path.join(data, "livemail.db")

    def q(self, sql, *args):
        db = sqlite3.connect(self.path, timeout=10)
        try:
            return db.execute(sql, args).fetchall()
        finally:
            db.close()

    def until(self, sql, want, *args, limit=15.0):
        """Poll sql until its rows equal want; the last rows."""
        end = time.time() + limit
        rows = None
        while time.time() < end:
            rows = self.q(sql, *args)
            if rows == want:
                return rows
            time.sleep(0.05)
        return rows
