"""docs/python.md (and the README's Python lines) run as written: its ```python blocks as one session,
its ```sh blocks in a shell (the build tree's library in place of
$PWD/build/libviscodea.so when the tests run on another build)."""
import os
import re
import shutil
import subprocess
import sys

import pytest

EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", "")
ROOT = os.path.dirname(os.path.abspath(EXAMPLES))
DOC = os.path.join(ROOT, "docs", "python.md")


def blocks(lang, doc=DOC):
    text = open(doc, encoding="utf-8").read()
    return [m.group(1) for m in re.finditer(r"^```%s\n(.*?)^```" % lang, text, flags=re.S | re.M)]


def test_python_blocks(tmp_path):
    code = "\n".join(blocks("python"))
    assert code.count("viscodea.") >= 10
    os.symlink(os.path.join(ROOT, "examples"), tmp_path / "examples")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert "branch.beta.taux -7" in out.stdout and "True" in out.stdout


def test_readme_python_block(tmp_path):
    """The README's Python lines (every ```python block of README.md)."""
    code = "\n".join(blocks("python", os.path.join(ROOT, "README.md")))
    assert "viscodea.fit(" in code and "viscodea.sweep(" in code
    os.symlink(os.path.join(ROOT, "examples"), tmp_path / "examples")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr


def test_sh_blocks(tmp_path):
    sh = blocks("sh")
    assert len(sh) == 2
    lib = os.environ.get("VISCODEA_LIBRARY")
    build_tree = sh[0].replace("$PWD/build/libviscodea.so", lib) if lib else sh[0]
    # the build tree's package and library; the script's figures go to /tmp
    out = subprocess.run(["bash", "-euc", build_tree], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert "figures written to /tmp/fit.png" in out.stdout
    if subprocess.run([sys.executable, "-m", "pip", "--version"], capture_output=True).returncode != 0:
        pytest.skip("no pip (python3-pip)")
    # pip in a copy of python/ (it builds in python/build/)
    shutil.copytree(os.path.join(ROOT, "python"), tmp_path / "python",
                    ignore=shutil.ignore_patterns("tests", "__pycache__", "build", "*.egg-info"))
    out = subprocess.run(["bash", "-euc", sh[1]], capture_output=True, text=True, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr + out.stdout
    env = dict(os.environ, VISCODEA_LIBRARY=lib) if lib else dict(os.environ)
    env.pop("PYTHONPATH", None)
    out = subprocess.run([str(tmp_path / "venv" / "bin" / "python"), "-c",
                          "import viscodea; print(viscodea.__file__)"], capture_output=True, text=True,
                         cwd=str(tmp_path), env=env)
    assert out.returncode == 0 and out.stdout.startswith(str(tmp_path / "venv")), out.stderr + out.stdout
