"""examples/python/fit_and_sweep.py: as a script, and as a Jupyter notebook
(its "# %%" cells, executed by nbclient with the python3 kernel) when
Debian's python3-nbclient and python3-ipykernel are installed."""
import os
import re
import subprocess
import sys

import pytest

import viscodea

EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", "")
SCRIPT = os.path.join(EXAMPLES, "python", "fit_and_sweep.py")
TRUTH = {"equilibrium.mu": 24.5e3, "branch.beta.mu": 40e3, "branch.beta.tau": 400.0, "electrode.mu": 0.6e3}
PNG = b"\x89PNG\r\n\x1a\n"


def check_output(text, outdir):
    # the truth of the synthetic data (examples/fit/generate.py) lies in every printed interval
    for key, truth in TRUTH.items():
        m = re.search(r"^\s+%s\s+(\S+)\s+95 %% \[(\S+), (\S+)\]" % re.escape(key), text, re.M)
        assert m, key
        assert float(m.group(2)) <= truth <= float(m.group(3)), (key, m.groups())
    assert "converged: True | identified: True" in text
    peaks = re.findall(r"peak\s+(\d+) V: ok\s+first max (\S+)\s+steady max (\S+)", text)
    assert len(peaks) == 9
    steady = [float(s) for _, _, s in peaks]
    assert steady == sorted(steady) and all(float(f) < float(s) for _, f, s in peaks)
    for name in ("fit.png", "sweep.png"):
        with open(os.path.join(outdir, name), "rb") as f:
            assert f.read(8) == PNG


def test_script(tmp_path):
    out = subprocess.run([sys.executable, SCRIPT, str(tmp_path)], capture_output=True, text=True, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr
    check_output(out.stdout, str(tmp_path))
    # the script's numbers are the binding's
    fit = viscodea.fit(os.path.join(EXAMPLES, "fit", "joint.ini"), free=list(TRUTH))
    for p in fit.parameters:
        assert "%12.6g" % p.value in out.stdout


def cells(path):
    """The "# %%" cells of a percent-format script: (kind, source)."""
    out, kind, lines = [], None, []
    for line in open(path, encoding="utf-8").read().splitlines():
        if line.startswith("# %%"):
            if kind is not None:
                out.append((kind, "\n".join(lines).strip("\n")))
            kind, lines = ("markdown" if "[markdown]" in line else "code"), []
        elif kind == "markdown":
            lines.append(line[2:] if line.startswith("# ") else line.lstrip("#"))
        elif kind is not None:
            lines.append(line)
    out.append((kind, "\n".join(lines).strip("\n")))
    return out


def test_notebook(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    nb = nbformat.v4.new_notebook()
    for kind, src in cells(SCRIPT):
        nb.cells.append(nbformat.v4.new_markdown_cell(src) if kind == "markdown" else nbformat.v4.new_code_cell(src))
    assert sum(c.cell_type == "code" for c in nb.cells) >= 4
    # the kernel runs in tmp_path: the figures land there
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}},
                            ).execute()
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    check_output(text, str(tmp_path))
