#!/usr/bin/python3
# Run with Debian's interpreter: /usr/bin/python3 -m pytest tests/test_scipy_finite_linear.py
# (it has numpy, scipy and pytest from apt; the `python3` first on PATH has no numpy).
"""Cross-check of the C CLI's finite-linear branches against the
independent scipy model (tests/reference/model_scipy.py), which has them
as the issue states them: the internal tensor A itself (its diagonal in the
reference frame, A = C^-1 of the prestretch at rest) with dA/dt =
(C^-1 - A)/tau, and the stress from the tensor formula
G (F A F^T - (A:C)/3 I) under plane stress; the C code integrates A in the
prestretched frame with the stress G (x - x3) it derives (docs/model.md).

Two multi-branch cases with an Arruda-Boyce equilibrium spring: the VHB 4910
set of Wang et al. (2016) (three finite-linear branches) on a hydrogel
electrode, and finite-linear branches mixed with a maxwell branch (given
its viscosity) between them, carbon grease.
"""

import functools
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "reference"))
import compare  # noqa: E402  (path set just above)
import model_scipy  # noqa: E402

BIN = Path(os.environ.get("VISCODEA_BIN", REPO / "build" / "viscodea"))

# C at its default rtol 1e-9 (the reference at 1e-11): measured 1.0e-9 and
# 6.2e-9 (the mixed case's limit cycle: C's own error at the default, the
# reference agrees with C at rtol 1e-12 to 5e-13); C at rtol 1e-12:
# measured below 1e-11. A factor ~5-10 of margin each.
STRAIN_TOL = 3e-8
STRAIN_TOL_TIGHT = 1e-10
TIGHT = ("--set", "solver.rtol=1e-12", "--set", "solver.atol=1e-15")

AB = {"model": "arruda-boyce", "mu": "15.36e3", "lambda_lock": "5.99"}
CASES = {
    "wang2016-hydrogel": {
        "elastomer": {"thickness": "1e-3", "prestretch": "4", "relative_permittivity": "4.8"},
        "equilibrium": AB,
        "branch.b1": {"kind": "finite-linear", "mu": "26.06e3", "tau": "0.6074"},
        "branch.b2": {"kind": "finite-linear", "mu": "26.53e3", "tau": "6.56"},
        "branch.b3": {"kind": "finite-linear", "mu": "10.83e3", "tau": "61.25"},
        "electrode": {"thickness": "0.5e-3", "model": "gent", "mu": "600", "jlim": "500"},
        "voltage": {"waveform": "triangle", "peak": "3000", "ramp": "250", "cycles": "3"},
    },
    "mixed-carbon-grease": {
        "elastomer": {"thickness": "1e-3", "prestretch": "3", "permittivity": "4.11e-11"},
        "equilibrium": AB,
        "branch.slow": {"kind": "finite-linear", "mu": "30e3", "tau": "40"},
        "branch.beta": {"model": "gent", "mu": "10e3", "jlim": "55", "viscosity": "2e6"},
        "branch.fast": {"kind": "finite-linear", "mu": "12e3", "tau": "2"},
        "electrode": {"thickness": "0"},
        "voltage": {"waveform": "triangle", "peak": "4000", "ramp": "250", "cycles": "3"},
    },
}


def _write_ini(path, case):
    return compare.write_ini(path, CASES[case])


def _c_run(ini, *args):
    proc = subprocess.run([str(BIN), "run", str(ini), "--json", *args], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


@functools.lru_cache(maxsize=None)
def _case(case, tmp):
    ini = _write_ini(Path(tmp) / f"{case}.ini", case)
    return _c_run(ini), _c_run(ini, *TIGHT), model_scipy.run_all(model_scipy.read_ini(ini))


@pytest.fixture(scope="module")
def tmp(tmp_path_factory):
    return str(tmp_path_factory.mktemp("finite_linear"))


@pytest.mark.parametrize("case", sorted(CASES))
def test_finite_linear_matches_scipy(case, tmp):
    if not BIN.exists():
        pytest.skip(f"C CLI not found at {BIN}: build it or set VISCODEA_BIN")
    c, c_tight, ref = _case(case, tmp)
    kinds = [c["parameters"][k].get("kind", "maxwell") for k in c["parameters"] if k.startswith("branch.")]
    assert kinds.count("finite-linear") >= 2
    assert c["parameters"]["equilibrium"]["model"] == "arruda-boyce"
    assert c.get("instability") is None and ref["instability"] is None
    assert len(c["cycles"]) == len(ref["cycles"]) == 3
    worst = compare.worst_strain_difference(c, ref, STRAIN_TOL, case)
    worst_tight = compare.worst_strain_difference(c_tight, ref, STRAIN_TOL_TIGHT, case + " (C at rtol 1e-12)")
    # not trivially small: the membrane strains and creeps
    assert c["cycles"][0]["max_strain"] > 0.1
    assert c["steady_max_strain"] > c["cycles"][0]["max_strain"] + 0.01
    print(f"{case}: first max strain {c['first_max_strain']:.6f}, worst difference {worst:.2e} "
          f"(C at rtol 1e-12: {worst_tight:.2e})")
