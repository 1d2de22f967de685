# The store a Python integration test looks into: the data folder's
# SQLite file, or with LM_TEST_DATABASE (a postgresql:// URI, given by
# tests/integ/store_pg.sh) that PostgreSQL database through psql, so the
# same checks run on both back ends. Placeholders are ? in both; on
# PostgreSQL the values go in as quoted literals, tables PostgreSQL
# reserves ("user", "character") quoted.
import os
import re
import sqlite3
import subprocess

PG = os.environ.get("LM_TEST_DATABASE", "")
RESERVED = re.compile(r"\b(FROM|JOIN|UPDATE|INTO|TABLE)\s+(user|character)\b",
                      re.I)


def pg():
    """Whether the tests run on PostgreSQL."""
    return PG.startswith("postgresql://")


def _literal(v):
    if v is None:
        return "NULL"
    if isinstance(v, (int, float)):
        return str(v)
    return "'" + str(v).replace("'", "''") + "'"


def _pg_sql(sql, args):
    parts = sql.split("?")
    if len(parts) != len(args) + 1:
        raise ValueError("placeholders and arguments differ: " + sql)
    out = parts[0]
    for a, p in zip(args, parts[1:]):
        out += _literal(a) + p
    return RESERVED.sub(lambda m: '%s "%s"' % (m.group(1), m.group(2)), out)


def _typed(v):
    if v == "":
        return None
    return int(v) if re.fullmatch(r"-?[1-9][0-9]{0,17}|0", v) else v


def query(path, sql, args=(), uri=None):
    """The rows of sql (a list of tuples) on the SQLite file at path, or
    on PostgreSQL (uri, else LM_TEST_DATABASE). On PostgreSQL numbers
    come back as int, empty fields as None."""
    uri = uri or PG
    if not uri.startswith("postgresql://"):
        db = sqlite3.connect(path, timeout=10)
        try:
            rows = db.execute(sql, args).fetchall()
            db.commit()
            return rows
        finally:
            db.close()
    r = subprocess.run(["psql", "-X", "-q", "-At", "-F", "\x1f", "-v",
                        "ON_ERROR_STOP=1", uri, "-c", _pg_sql(sql, args)],
                       capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise RuntimeError("psql: " + r.stderr.strip())
    return [tuple(_typed(f) for f in line.split("\x1f"))
            for line in r.stdout.splitlines()]


def one(path, sql, args=(), uri=None):
    """The first row of sql, or None."""
    rows = query(path, sql, args, uri)
    return rows[0] if rows else None


class _Cursor:
    def __init__(self, rows):
        self.rows = rows

    def fetchone(self):
        return self.rows[0] if self.rows else None

    def fetchall(self):
        return self.rows


class _PgConn:
    """sqlite3's execute, fetchone, fetchall and commit over psql: each
    statement its own transaction."""

    def __init__(self, uri):
        self.uri = uri

    def execute(self, sql, args=()):
        return _Cursor(query(None, sql, args, self.uri))

    def commit(self):
        pass

    def close(self):
        pass


def connect(path, uri=None):
    """A sqlite3 connection to path, or on PostgreSQL (uri, else
    LM_TEST_DATABASE) its stand-in."""
    uri = uri or PG
    if uri.startswith("postgresql://"):
        return _PgConn(uri)
    return sqlite3.connect(path)
