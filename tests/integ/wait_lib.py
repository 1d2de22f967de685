# Bounded waits on events for the Python integration tests: a port that
# listens or has closed, a line in a log. A test waits on what it needs
# to have happened, never on a fixed sleep.
import socket
import time


def wait_port(port, limit=10.0):
    """Until something listens on 127.0.0.1:port; False after limit s."""
    end = time.time() + limit
    while time.time() < end:
        try:
            socket.create_connection(("127.0.0.1", port), 0.2).close()
            return True
        except OSError:
            time.sleep(0.02)
    return False


def log_count(path, text):
    """How many times text is in the file at path (0 if it is not there)."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            return f.read().count(text)
    except OSError:
        return 0


def wait_log(path, text, after=0, limit=10.0):
    """Until the file at path holds text more than after times (after:
    a log_count taken before the event); False after limit s."""
    end = time.time() + limit
    while time.time() < end:
        if log_count(path, text) > after:
            return True
        time.sleep(0.02)
    return False
