# Shared by the wapd integration tests (wapd_http.py, wapd_mms.py,
# wapd_create.py): TAP lines, waiting for a port, an HTTP answer read
# whole, a browser's cookie jar.
import sys
import time

from wait_lib import log_count, wait_log, wait_port  # noqa: F401

_n = 0
_failed = 0


def ok(cond, name, diag=None):
    """One TAP line; diag (up to 12 lines) when it fails."""
    global _n, _failed
    _n += 1
    if not cond:
        _failed += 1
    print("%sok %d - %s" % ("" if cond else "not ", _n, name))
    if not cond and diag is not None:
        for line in str(diag).splitlines()[:12]:
            print("# " + line)
    sys.stdout.flush()


def done():
    """The plan line; the exit status."""
    print("1..%d" % _n)
    return 1 if _failed else 0


class Resp:
    """An http.client response, read whole; seconds since t0 if given."""

    def __init__(self, r, t0=None):
        self.status = r.status
        self.headers = r.headers
        self.body = r.read()
        self.text = self.body.decode("utf-8", "replace")
        self.seconds = time.time() - t0 if t0 is not None else 0.0

    def h(self, name):
        return self.headers.get(name) or ""

    def __repr__(self):
        return "%d %s\n%s" % (self.status, dict(self.headers),
                              self.text[:600])


class CookieJar:
    """A browser's cookies: sent with each request, kept from answers."""

    def __init__(self):
        self.jar = {}

    def hd(self, extra=None):
        hd = {"Accept": "text/html,application/xhtml+xml;q=0.9,*/*;q=0.8"}
        if self.jar:
            hd["Cookie"] = "; ".join("%s=%s" % kv for kv in self.jar.items())
        hd.update(extra or {})
        return hd

    def keep(self, r):
        for k, v in r.headers.items():
            if k.lower() == "set-cookie":
                name, val = v.split(";", 1)[0].split("=", 1)
                if val:
                    self.jar[name] = val
                else:
                    self.jar.pop(name, None)
        return r
