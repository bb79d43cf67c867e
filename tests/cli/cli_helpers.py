"""Shared by the tests of the viscodea command-line tool (tests/cli/).

ctest sets VISCODEA (the binary), VISCODEA_EXAMPLES and VISCODEA_DOCS; run
by hand from the repository root, the defaults point at build/viscodea:
    /usr/bin/python3 -m pytest tests/cli
"""

import json
import math
import os
import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
VISCODEA = os.environ.get("VISCODEA", str(REPO / "build" / "viscodea"))
EXAMPLES = Path(os.environ.get("VISCODEA_EXAMPLES", REPO / "examples"))
DOCS = Path(os.environ.get("VISCODEA_DOCS", REPO / "docs"))
HYDROGEL = EXAMPLES / "paper-hydrogel.ini"
CARBON = EXAMPLES / "paper-carbon-grease.ini"
WANG = EXAMPLES / "vhb4910-wang2016.ini"

INSTABILITY_SETS = ["elastomer.prestretch=2", "voltage.peak=7000", "voltage.ramp=10", "voltage.cycles=1"]


def run(*args, cwd=None, preexec_fn=None):
    """Runs `viscodea ARGS...`; returns the CompletedProcess (text)."""
    return subprocess.run([VISCODEA, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=600, preexec_fn=preexec_fn)


def run_on_a_terminal(*args, env=None):
    """Runs `viscodea ARGS...` with stderr a pseudo-terminal (stdout a
    pipe); returns (returncode, what it drew on the terminal, as text)."""
    import pty
    master, slave = pty.openpty()
    try:
        proc = subprocess.run([VISCODEA, *map(str, args)], stdout=subprocess.PIPE, stderr=slave, timeout=600,
                              env=env)
        os.close(slave)
        chunks = []
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                break
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(master)
    return proc.returncode, b"".join(chunks).decode()


def sets(*assignments):
    """["--set", "a.b=1", "--set", ...] for run()."""
    out = []
    for a in assignments:
        out += ["--set", a]
    return out


def strict_json(text):
    """json.loads that refuses NaN and Infinity, which are not JSON."""
    def refuse(name):
        raise ValueError(f"non-JSON constant {name} in output")
    return json.loads(text, parse_constant=refuse)


def numbers(obj):
    """Every number in a parsed JSON value."""
    if isinstance(obj, bool):
        return
    if isinstance(obj, (int, float)):
        yield obj
    elif isinstance(obj, dict):
        for v in obj.values():
            yield from numbers(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from numbers(v)


def all_finite(obj):
    return all(math.isfinite(x) for x in numbers(obj))


def key_line(text, section, key):
    """1-based line of `key = ...` inside [section] of an INI text."""
    current = None
    for i, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        m = re.match(r"\[\s*([^\]]*?)\s*\]", s)
        if m:
            current = m.group(1)
        elif current == section and re.match(rf"{re.escape(key)}\s*=", s):
            return i
    raise KeyError(f"[{section}] {key} not in the text")


def section_line(text, section):
    for i, line in enumerate(text.splitlines(), 1):
        if line.strip() == f"[{section}]":
            return i
    raise KeyError(f"[{section}] not in the text")


def replace_value(text, section, key, value):
    """text with [section] key's value replaced (its comment dropped), and
    the line number."""
    n = key_line(text, section, key)
    lines = text.splitlines()
    lines[n - 1] = f"{key} = {value}"
    return "\n".join(lines) + "\n", n


def replace_line(text, n, new):
    lines = text.splitlines()
    lines[n - 1] = new
    return "\n".join(lines) + "\n"


def delete_line(text, n):
    lines = text.splitlines()
    del lines[n - 1]
    return "\n".join(lines) + "\n"


def insert_after(text, n, new):
    lines = text.splitlines()
    lines.insert(n, new)
    return "\n".join(lines) + "\n"


def preset(path=HYDROGEL):
    return Path(path).read_text()
