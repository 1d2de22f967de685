#!/usr/bin/env python3
# The architecture, checked (docs/ARCHITECTURE.md, "Layers"):
#  1. every #include "x.h" of a folder obeys the layering table below;
#  2. no circle among modules (x.c with x.h) outside tests/: no A that
#     includes or calls something of B while B, directly or through
#     others, includes or calls something of A. Calls come from the
#     object files' symbols (nm), includes from the sources;
#  3. no function longer than MAX_LINES lines, tests included (house
#     style: the return type on its own line, the name at column 0, "}"
#     at column 0);
#  4. every header name once on the include path.
# Usage: layers.py SRCDIR BUILDDIR. Prints TAP.
import os
import re
import subprocess
import sys

MAX_LINES = 120

# Which folders each folder may include; a folder may include itself.
CORE = ["core/base", "core/mpeg4", "core/media", "core/store", "core/msg",
        "core/web", "core/face", "core/talk", "core/pipeline"]
ALLOWED = {
    "core/base": [],
    "core/mpeg4": ["core/base"],
    "core/media": ["core/base"],
    "core/store": ["core/base"],
    "core/msg": ["core/base"],
    "core/web": ["core/base"],
    "core/face": ["core/base", "core/mpeg4", "core/media"],
    "core/talk": ["core/base", "core/mpeg4"],
    "core/pipeline": ["core/base", "core/mpeg4", "core/media", "core/face",
                      "core/talk"],
    # Programs: all of core, their own folder, nothing of each other.
    "cli": CORE, "render": CORE, "wapd": CORE, "gateway": CORE,
    "data": CORE, "bench": CORE + ["gateway", "tests/unit", "tests/integ"],
}
# Where "x.h" is looked for, as the compiler does (Makefile.am).
SEARCH = CORE + ["gateway", "wapd", "tests/unit", "tests/integ", ""]
SOURCE_DIRS = CORE + ["cli", "render", "wapd", "gateway", "data", "bench"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)

n = 0
failed = 0


def ok(cond, what, detail=()):
    global n, failed
    n += 1
    print("%s %d - %s" % ("ok" if cond else "not ok", n, what))
    for d in detail:
        print("# " + d)
    if not cond:
        failed += 1


def sources(src):
    for d in SOURCE_DIRS:
        for f in sorted(os.listdir(os.path.join(src, d))):
            if f.endswith((".c", ".h")):
                yield d + "/" + f


def resolve(src, folder, name):
    for d in [folder] + SEARCH:
        p = os.path.normpath(os.path.join(d, name))
        if os.path.isfile(os.path.join(src, p)):
            return p
    return None


def module(path):
    return os.path.splitext(path)[0]


def folder_of(path):
    return os.path.dirname(path)


def check_names(src):
    """Every header name once on the include path: "x.h" means one file."""
    seen, bad = {}, []
    for d in SEARCH:
        full = os.path.join(src, d)
        for f in sorted(os.listdir(full)) if os.path.isdir(full) else []:
            if f.endswith(".h"):
                if f in seen:
                    bad.append("%s/%s and %s/%s" % (seen[f], f, d, f))
                else:
                    seen[f] = d
    ok(not bad, "every header name is unique on the include path", bad)


def check_includes(src, graph):
    bad = []
    for f in sources(src):
        text = open(os.path.join(src, f), errors="replace").read()
        for name in INCLUDE.findall(text):
            if name == "config.h":
                continue
            p = resolve(src, folder_of(f), name)
            if p is None:
                continue
            graph.setdefault(module(f), set()).add(module(p))
            fd, td = folder_of(f), folder_of(p)
            if fd != td and td not in ALLOWED.get(fd, []):
                bad.append("%s includes %s (%s may not include %s)" %
                           (f, p, fd, td))
    ok(not bad, "every include obeys the layering table", bad)


def object_source(src, build, obj):
    """The source a .o was compiled from: libx_a-name.o, prog-name.o."""
    d, b = os.path.split(os.path.relpath(obj, build))
    b = b[:-2]
    cands = [b] + ([b.split("-", 1)[1]] if "-" in b else [])
    for c in reversed(cands):
        if os.path.isfile(os.path.join(src, d, c + ".c")):
            return d + "/" + c + ".c"
    return None


def check_calls(src, build, graph):
    defs, uses = {}, {}
    for root, _, files in os.walk(build):
        for f in files:
            if not f.endswith(".o"):
                continue
            s = object_source(src, build, os.path.join(root, f))
            if s is None or not s.startswith(tuple(SOURCE_DIRS)):
                continue
            out = subprocess.run(["nm", os.path.join(root, f)],
                                 capture_output=True, text=True).stdout
            for line in out.splitlines():
                parts = line.split()
                if len(parts) == 2 and parts[0] == "U":
                    uses.setdefault(module(s), set()).add(parts[1])
                elif len(parts) == 3 and parts[1] in "TDBRC":
                    defs.setdefault(parts[2], set()).add(module(s))
    ok(len(uses) > 20, "object files found in the build (%d)" % len(uses))
    for m, syms in uses.items():
        for s in syms:
            for d in defs.get(s, ()):
                # A symbol defined in two places (a program's own copy
                # of a test helper) says nothing about layering.
                if d != m and len(defs[s]) == 1:
                    graph.setdefault(m, set()).add(d)


def cycles(graph):
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]
    sys.setrecursionlimit(10000)

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))
    for v in list(graph):
        if v not in index:
            visit(v)
    return out


def check_lengths(src):
    long_ = []
    start = name = None
    tests = ["tests/unit", "tests/integ", "tests/golden", "tests/fuzz"]
    files = list(sources(src)) + [d + "/" + f for d in tests
                                  for f in sorted(os.listdir(
                                      os.path.join(src, d)))]
    for f in files:
        if not f.endswith(".c"):
            continue
        for i, line in enumerate(open(os.path.join(src, f),
                                      errors="replace"), 1):
            m = re.match(r"^([a-z_][a-z0-9_]*)\(", line)
            if m:
                start, name = i, m.group(1)
            elif start is not None and line.startswith("}"):
                if i - start + 1 > MAX_LINES:
                    long_.append("%s:%d %s is %d lines" %
                                 (f, start, name, i - start + 1))
                start = None
    ok(not long_, "no function over %d lines, tests included" % MAX_LINES,
       long_)


def main():
    src, build = sys.argv[1], sys.argv[2]
    graph = {}
    check_names(src)
    check_includes(src, graph)
    check_calls(src, build, graph)
    found = cycles(graph)
    ok(not found, "no circle among modules outside tests",
       [" <-> ".join(c) for c in found])
    check_lengths(src)
    print("1..%d" % n)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
