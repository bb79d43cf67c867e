#!/usr/bin/python3
"""Functions longer than a limit (default 80 lines), for the structure
measurements of docs (issue 15): `scripts/long_functions.py [--limit N] DIR...`.

A C function is counted from the line that opens its definition (a line at
column 0 that is not a preprocessor line, a comment or a declaration, and
whose definition reaches a '{' before any ';') to its closing '}' at column
0, both included: the project's style (clang-format, functions at column 0)
makes that exact. A Python function (def or async def, methods included) is
counted from its 'def' line to its last line (ast end_lineno). Prints one
line per long function, longest first, then the count; exit status 0.
Standard library only (any python3).
"""

import argparse
import ast
import os
import re
import sys

C_START = re.compile(r"^[A-Za-z_][\w \t\*,()\[\]]*\(")


def c_functions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    out = []
    i = 0
    n = len(lines)
    while i < n:
        line = lines[i]
        if not C_START.match(line) or line.startswith(("typedef", "struct", "enum", "union", "#")):
            i += 1
            continue
        # the signature runs until '{' (a definition) or ';' (a declaration)
        j = i
        kind = None
        while j < n:
            text = lines[j]
            if "{" in text:
                kind = "def"
                break
            if ";" in text:
                kind = "decl"
                break
            j += 1
        if kind != "def":
            i = j + 1
            continue
        # the body ends at the first '}' at column 0
        k = j
        while k < n and not (lines[k].startswith("}")):
            k += 1
        name = re.search(r"(\w+)\s*\(", line)
        out.append((k - i + 1, path, i + 1, name.group(1) if name else "?"))
        i = k + 1
    return out


def py_functions(path):
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read(), path)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out.append((node.end_lineno - node.lineno + 1, path, node.lineno, node.name))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--limit", type=int, default=80)
    ap.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    found = []
    for d in a.dirs:
        for root, _, files in os.walk(d):
            for name in sorted(files):
                p = os.path.join(root, name)
                if name.endswith(".c"):
                    found += c_functions(p)
                elif name.endswith(".py"):
                    found += py_functions(p)
    long_ = sorted((f for f in found if f[0] > a.limit), reverse=True)
    for n, path, line, name in long_:
        print("%5d  %s:%d  %s" % (n, path, line, name))
    print("%d functions over %d lines (of %d)" % (len(long_), a.limit, len(found)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
