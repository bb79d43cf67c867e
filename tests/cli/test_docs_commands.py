"""Every command shown in README.md and docs/*.md runs as written (issue 16:
the docs had drifted from the program). The commands are extracted from the
fenced code blocks and run with bash in a scratch folder holding a copy of
examples/, `viscodea` (and build/viscodea) being the binary under test.

The convention (docs/cli.md, "Commands in the documentation"):
  - in a block tagged sh or bash, every line that starts with `viscodea`,
    `build/viscodea` or `./build/viscodea` is a command;
  - in any other block, only such a line after a `$ ` prompt is (the lines
    after it are its output); untagged blocks without a prompt are synopses
    or output and are not run;
  - a line ending in a backslash continues on the next;
  - `<!-- doc-test: exit N -->` on the line before a block: its commands
    exit with status N (default 0); `<!-- doc-test: skip REASON -->`: the
    block is not run;
  - the files a reader is assumed to have are provided: measured.csv and
    my-history.csv (a time history: examples/fit/grease.csv) and trace.csv
    (a voltage trace), and the folder docs/img/ (of the docs' figures).
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from cli_helpers import DOCS, EXAMPLES, VISCODEA

ROOT = DOCS.parent
DOC_FILES = [ROOT / "README.md"] + sorted(DOCS.glob("*.md"))
COMMAND = re.compile(r"^(viscodea|build/viscodea|\./build/viscodea)(\s|$)")
MARK = re.compile(r"<!--\s*doc-test:\s*(skip|exit)\s*([^>]*?)\s*-->")


def extract():
    """(id, command, expected exit status or None to skip) per command."""
    out = []
    for path in DOC_FILES:
        lines = path.read_text().splitlines()
        i = 0
        while i < len(lines):
            fence = re.match(r"^\s*```\s*([\w-]*)", lines[i])
            if not fence:
                i += 1
                continue
            lang = fence.group(1)
            mark = MARK.search(lines[i - 1]) if i > 0 else None
            expect = 0
            if mark and mark.group(1) == "skip":
                expect = None
            elif mark:
                expect = int(mark.group(2))
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            block = lines[i + 1:j]
            k = 0
            while k < len(block):
                line = block[k].strip()
                if lang in ("sh", "bash"):
                    line = re.sub(r"^\$ ", "", line)
                elif line.startswith("$ "):
                    line = line[2:]
                else:
                    k += 1
                    continue
                if COMMAND.match(line):
                    start = k
                    while line.endswith("\\") and k + 1 < len(block):
                        k += 1
                        line = line[:-1] + " " + block[k].strip()
                    out.append((f"{path.relative_to(ROOT)}:{i + 2 + start}", line, expect))
                k += 1
            i = j + 1
    return out


CASES = extract()


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    d = tmp_path_factory.mktemp("docs")
    shutil.copytree(EXAMPLES, d / "examples")
    (d / "build").mkdir()
    os.symlink(VISCODEA, d / "build" / "viscodea")
    (d / "bin").mkdir()
    os.symlink(VISCODEA, d / "bin" / "viscodea")
    shutil.copy(EXAMPLES / "fit" / "grease.csv", d / "measured.csv")
    shutil.copy(EXAMPLES / "fit" / "grease.csv", d / "my-history.csv")
    rows = ["time,voltage"] + [f"{t},{40.0 * (t % 40 if t % 40 <= 20 else 40 - t % 40) * 5:.1f}"
                               for t in range(0, 121)]
    (d / "trace.csv").write_text("\n".join(rows) + "\n")
    (d / "docs" / "img").mkdir(parents=True)  # the folder of the figures the docs regenerate
    return d


def test_the_docs_show_commands():
    assert len(CASES) >= 30
    assert any(c[2] is not None and c[2] != 0 for c in CASES)


@pytest.mark.parametrize("where, command, expect", CASES, ids=[c[0] for c in CASES])
def test_command_runs_as_written(scratch, where, command, expect):
    if expect is None:
        pytest.skip("marked <!-- doc-test: skip -->")
    env = {**os.environ, "PATH": f"{scratch / 'bin'}:{os.environ.get('PATH', '')}"}
    proc = subprocess.run(["bash", "-c", command], cwd=scratch, env=env, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == expect, f"{where}: {command}\nexit {proc.returncode}\n{proc.stderr[-2000:]}"
