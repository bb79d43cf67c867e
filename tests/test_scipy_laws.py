#!/usr/bin/python3
# Run with Debian's interpreter: /usr/bin/python3 -m pytest tests/test_scipy_laws.py
# (it has numpy, scipy and pytest from apt; the `python3` first on PATH has no numpy).
"""Cross-check of the C CLI against the independent scipy model
(tests/reference/model_scipy.py) for every spring law: one multi-branch
case per law, the law in the equilibrium spring, a slow branch and the
hydrogel electrode, and a fast branch of another law (given a viscosity in
some cases, a relaxation time in others). The reference has the laws as
their energies (complex-step stress) or, for Arruda-Boyce, Cohen's stress
as the issue writes it: nothing from the C code's derivations.

Both sides read the same INI file; the C binary is $VISCODEA_BIN (default
build/viscodea), the comparisons are skipped only when it does not exist.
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

# Both sides agree to ~1e-10 in strain (measured: C at its default rtol
# 1e-9, the reference at 1e-11); the tolerance leaves a factor ~100.
STRAIN_TOL = 1e-8

ELASTOMER = {"thickness": "1e-3", "prestretch": "3"}
VOLTAGE = {"waveform": "triangle", "peak": "3000", "ramp": "250", "cycles": "3"}

# law -> (equilibrium, slow branch, electrode) sections at the seed's
# moduli (24.5 kPa, 40 kPa, 0.6 kPa), and the fast branch of another law.
CASES = {
    "gent": {
        "equilibrium": {"model": "gent", "mu": "24.5e3", "jlim": "110"},
        "branch.beta": {"model": "gent", "mu": "40e3", "jlim": "55", "tau": "400"},
        "branch.fast": {"model": "ogden", "mu1": "9e3", "alpha1": "1.5", "mu2": "1e3", "alpha2": "-2",
                        "viscosity": "2e5"},
        "electrode": {"thickness": "0.5e-3", "model": "gent", "mu": "600", "jlim": "500"},
    },
    "neo-hookean": {
        "equilibrium": {"model": "neo-hookean", "mu": "24.5e3"},
        "branch.beta": {"model": "neo-hookean", "mu": "40e3", "tau": "400"},
        "branch.fast": {"model": "mooney-rivlin", "c10": "4e3", "c01": "1e3", "tau": "20"},
        "electrode": {"thickness": "0"},
    },
    "mooney-rivlin": {
        "equilibrium": {"model": "mooney-rivlin", "c10": "10.3e3", "c01": "1.96e3"},
        "branch.beta": {"model": "mooney-rivlin", "c10": "16.8e3", "c01": "3.2e3", "tau": "400"},
        "branch.fast": {"model": "arruda-boyce", "mu": "9.8e3", "lambda_lock": "4", "tau": "20"},
        "electrode": {"thickness": "0.5e-3", "model": "mooney-rivlin", "c10": "250", "c01": "50"},
    },
    "yeoh": {
        "equilibrium": {"model": "yeoh", "c10": "12.25e3", "c20": "-98", "c30": "2.45"},
        "branch.beta": {"model": "yeoh", "c10": "20e3", "c20": "-160", "c30": "4", "tau": "400"},
        "branch.fast": {"model": "neo-hookean", "mu": "10e3", "viscosity": "2e5"},
        "electrode": {"thickness": "0.5e-3", "model": "yeoh", "c10": "300", "c30": "1"},
    },
    "ogden": {
        "equilibrium": {"model": "ogden", "mu1": "20.825e3", "alpha1": "1.3", "mu2": "49", "alpha2": "5",
                        "mu3": "3.626e3", "alpha3": "-2"},
        "branch.beta": {"model": "ogden", "mu1": "34e3", "alpha1": "1.3", "mu2": "80", "alpha2": "5",
                        "mu3": "5.92e3", "alpha3": "-2", "tau": "400"},
        "branch.fast": {"model": "yeoh", "c10": "5e3", "c20": "-40", "c30": "1", "viscosity": "2e5"},
        "electrode": {"thickness": "0.5e-3", "model": "ogden", "mu1": "600", "alpha1": "2"},
    },
    "arruda-boyce": {
        "equilibrium": {"model": "arruda-boyce", "mu": "15.36e3", "lambda_lock": "5.99"},
        "branch.beta": {"model": "arruda-boyce", "mu": "26.06e3", "lambda_lock": "5.99", "tau": "60"},
        "branch.fast": {"model": "gent", "mu": "10e3", "jlim": "80", "tau": "6"},
        "electrode": {"thickness": "0.5e-3", "model": "arruda-boyce", "mu": "600", "lambda_lock": "3"},
    },
}


def _write_ini(path, law):
    sections = {"elastomer": dict(ELASTOMER), **CASES[law], "voltage": VOLTAGE}
    # one case gives the relative permittivity, the others the absolute one
    if law == "mooney-rivlin":
        sections["elastomer"]["relative_permittivity"] = "4.64"
    else:
        sections["elastomer"]["permittivity"] = "4.11e-11"
    return compare.write_ini(path, sections)


@functools.lru_cache(maxsize=None)
def _case(law, tmp):
    ini = _write_ini(Path(tmp) / f"{law}.ini", law)
    proc = subprocess.run([str(BIN), "run", str(ini), "--json"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout), model_scipy.run_all(model_scipy.read_ini(ini))


@pytest.fixture(scope="module")
def tmp(tmp_path_factory):
    return str(tmp_path_factory.mktemp("laws"))


@pytest.mark.parametrize("law", sorted(CASES))
def test_law_matches_scipy(law, tmp):
    if not BIN.exists():
        pytest.skip(f"C CLI not found at {BIN}: build it or set VISCODEA_BIN")
    c, ref = _case(law, tmp)
    assert c["parameters"]["equilibrium"]["model"] == law
    assert c.get("instability") is None, c.get("instability")
    assert len(c["cycles"]) == len(ref["cycles"]) == 3
    worst = compare.worst_strain_difference(c, ref, STRAIN_TOL, law)
    # the case is not trivially small: the membrane strains and creeps
    assert c["cycles"][0]["max_strain"] > 0.02
    assert c["steady_max_strain"] > c["cycles"][0]["max_strain"]
    print(f"{law}: first max strain {c['first_max_strain']:.6f}, worst difference {worst:.2e}")
