"""`viscodea paper` reproduces the committed docs/paper byte for byte: the
CSVs, report.md and the figures (PNG and SVG, which PLplot's cairo driver
writes deterministically: same data, same bytes).

report.md holds no timing: the command prints its wall and CPU times on
stdout, never into the report, and this test checks that (the lines with a
time would otherwise have to be left out of the comparison). When a change
of the model or of a figure is meant, regenerate the directory with
`build/viscodea paper -d docs/paper` and commit it with the change."""

import re

from cli_helpers import DOCS, run


def test_paper_reproduces_docs_paper_byte_for_byte(tmp_path):
    out = tmp_path / "paper"
    proc = run("paper", "-d", out)
    assert proc.returncode == 0, proc.stderr
    committed = DOCS / "paper"
    want = sorted(p.name for p in committed.iterdir() if p.is_file())
    got = sorted(p.name for p in out.iterdir() if p.is_file())
    assert got == want, "the files written differ from those committed in docs/paper"
    assert {"report.md", "fig2a.csv", "fig2a.png", "fig2a.svg"} <= set(got)
    # the timing goes to stdout, not into the report
    assert re.search(r"\d s \(CPU", proc.stdout), proc.stdout
    report = (out / "report.md").read_text()
    assert not re.search(r"\bCPU\b|elapsed|\d+(\.\d+)? s\)", report), "report.md holds a timing line"
    differ = [name for name in got if (out / name).read_bytes() != (committed / name).read_bytes()]
    assert differ == [], "differ from docs/paper (regenerate with viscodea paper -d docs/paper?): %s" % differ
