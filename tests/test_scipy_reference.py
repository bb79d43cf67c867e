#!/usr/bin/python3
# Run with Debian's interpreter: /usr/bin/python3 -m pytest tests/test_scipy_reference.py
# (it has numpy, scipy and pytest from apt; the `python3` first on PATH has no numpy).
"""Cross-check of the C CLI against the independent scipy model
(tests/reference/model_scipy.py) on the seed paper's presets.

The C binary is $VISCODEA_BIN, by default build/viscodea under the repository
root; the comparisons are skipped (with a message) only when it does not
exist. The scipy reference is accurate to ~1e-11 in strain (see
`model_scipy.py FILE --self-check`), so the tolerances below measure the C code.
"""

import functools
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "reference"))
import model_scipy  # noqa: E402  (path set just above)

BIN = Path(os.environ.get("VISCODEA_BIN", REPO / "build" / "viscodea"))

PRESETS = {
    "paper-hydrogel": REPO / "examples" / "paper-hydrogel.ini",
    "paper-carbon-grease": REPO / "examples" / "paper-carbon-grease.ini",
}

# The instability case: carbon grease, lambda_p = 2, 7 kV at 10 V/s, one cycle.
INSTABILITY_SET = {"elastomer.prestretch": "2", "voltage.peak": "7000",
                   "voltage.ramp": "10", "voltage.cycles": "1"}

STRAIN_TOL = 2e-6      # max and residual strain, absolute
TIME_OF_MAX_TOL = 1e-3  # s
FOLD_TIME_TOL = 1e-3    # s, absolute
FOLD_TIME_RTOL = 1e-6   # relative
FOLD_STRETCH_TOL = 1e-4

# The seed paper's parameters (docs/model.md; lambda_p = 3 is the project's
# assumption), to check that the shipped examples really are the presets.
SEED_COMMON = {
    ("elastomer", "thickness"): 1e-3, ("elastomer", "prestretch"): 3.0,
    ("elastomer", "permittivity"): 4.11e-11,
    ("equilibrium", "mu"): 24.5e3, ("equilibrium", "jlim"): 110.0,
    ("branch.beta", "mu"): 40e3, ("branch.beta", "jlim"): 55.0,
    ("branch.beta", "tau"): 400.0,
    ("voltage", "peak"): 4000.0, ("voltage", "ramp"): 250.0,
    ("voltage", "cycles"): 30.0,
}
SEED_HYDROGEL = {("electrode", "thickness"): 0.5e-3, ("electrode", "mu"): 0.6e3,
                 ("electrode", "jlim"): 500.0}


def _seed_params(electrode_thickness_m):
    """The seed preset as a params dict, built without any INI file."""
    p = {}
    for (sec, key), val in {**SEED_COMMON, **SEED_HYDROGEL}.items():
        p.setdefault(sec, {})[key] = val
    for sec in ("equilibrium", "branch.beta", "electrode"):
        p[sec]["model"] = "gent"
    p["voltage"]["waveform"] = "triangle"
    p["electrode"]["thickness"] = electrode_thickness_m
    return p


def _pick(d, *names):
    """d[name] for the first name present (the C JSON may carry unit
    suffixes, e.g. time_of_max_s)."""
    for n in names:
        if n in d:
            return d[n]
    raise KeyError(f"none of {names} in JSON object with keys {sorted(d)}")


def _require_binary():
    if not BIN.exists():
        pytest.skip(f"C CLI not found at {BIN}: build it (build/viscodea) or "
                    "set VISCODEA_BIN to its path")


def _run_c(ini, sets=(), expect_status=0):
    cmd = [str(BIN), "run", str(ini), "--json"]
    for k, v in sets:
        cmd += ["--set", f"{k}={v}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert proc.returncode == expect_status, (
        f"{' '.join(cmd)} exited {proc.returncode}, expected {expect_status}\n"
        f"stderr:\n{proc.stderr}")
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError as exc:
        raise AssertionError(f"{' '.join(cmd)}: stdout is not JSON ({exc}):\n"
                             f"{proc.stdout[:2000]}") from exc


@functools.lru_cache(maxsize=None)
def _c_result(name):
    return _run_c(PRESETS[name])


@functools.lru_cache(maxsize=None)
def _scipy_result(name):
    return model_scipy.run_all(model_scipy.read_ini(PRESETS[name]))


# ---------------------------------------------------------------------------
# No binary needed
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(PRESETS))
def test_example_is_the_seed_preset(name):
    """The shipped INI holds the seed's parameters (the cross-check below
    reads the same file on both sides, so it could not see a typo)."""
    assert PRESETS[name].exists(), f"{PRESETS[name]} is missing (the C side ships it)"
    p = model_scipy.read_ini(PRESETS[name])
    expected = dict(SEED_COMMON)
    if name == "paper-hydrogel":
        expected.update(SEED_HYDROGEL)
    for (sec, key), val in expected.items():
        got = float(p[sec][key])
        assert math.isclose(got, val, rel_tol=1e-12), f"[{sec}] {key} = {got}, seed {val}"
    for sec in ("equilibrium", "branch.beta") + (("electrode",) if name == "paper-hydrogel" else ()):
        assert p[sec].get("model", "gent").lower() == "gent", f"[{sec}] model"
    assert sorted(s for s in p if s.startswith("branch.")) == ["branch.beta"]
    h2 = float(p.get("electrode", {}).get("thickness", 0.0))
    assert h2 == (0.5e-3 if name == "paper-hydrogel" else 0.0)


def test_reference_steady_state_is_the_limit_of_the_cycles():
    """Self-consistency of the reference: the fixed point of the cycle map is
    what 30 cycles approach, and the map residual is at round-off level."""
    p = _seed_params(0.5e-3)
    sim = model_scipy.simulate(p)
    st = model_scipy.steady_state(p)
    assert st["map_residual"] < 1e-10
    last = sim["cycles"][-1]
    assert abs(st["steady_max_strain"] - last["max_strain"]) < 1e-4
    assert st["steady_max_strain"] >= last["max_strain"]  # monotone approach
    assert abs(st["steady_residual_strain"] - last["residual_strain"]) < 1e-4


# ---------------------------------------------------------------------------
# C against scipy
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(PRESETS))
def test_cycles_match_scipy(name):
    _require_binary()
    c, ref = _c_result(name), _scipy_result(name)
    assert c.get("instability") in (None, {}, False), c.get("instability")
    cc, rc = c["cycles"], ref["cycles"]
    assert len(cc) == len(rc) == 30
    worst = {"max_strain": 0.0, "residual_strain": 0.0, "time_of_max": 0.0}
    for a, b in zip(cc, rc):
        assert int(a["cycle"]) == b["cycle"]
        d_max = abs(a["max_strain"] - b["max_strain"])
        d_res = abs(a["residual_strain"] - b["residual_strain"])
        d_t = abs(_pick(a, "time_of_max", "time_of_max_s") - b["time_of_max"])
        assert d_max < STRAIN_TOL, f"cycle {b['cycle']}: max_strain C {a['max_strain']} scipy {b['max_strain']}"
        assert d_res < STRAIN_TOL, f"cycle {b['cycle']}: residual C {a['residual_strain']} scipy {b['residual_strain']}"
        assert d_t < TIME_OF_MAX_TOL, f"cycle {b['cycle']}: time_of_max differs by {d_t} s"
        worst = {"max_strain": max(worst["max_strain"], d_max),
                 "residual_strain": max(worst["residual_strain"], d_res),
                 "time_of_max": max(worst["time_of_max"], d_t)}
    print(f"{name}: worst differences {worst}")


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_steady_state_matches_scipy(name):
    _require_binary()
    c, ref = _c_result(name), _scipy_result(name)
    for key in ("steady_max_strain", "steady_residual_strain"):
        assert c[key] is not None, f"C found no {key}"
        assert abs(c[key] - ref[key]) < STRAIN_TOL, f"{key}: C {c[key]} scipy {ref[key]}"
    assert abs(c["first_max_strain"] - ref["cycles"][0]["max_strain"]) < STRAIN_TOL
    assert abs(c["last_max_strain"] - ref["cycles"][-1]["max_strain"]) < STRAIN_TOL
    # shift = steady - first: on the C side by definition, against scipy
    # within the sum of the two tolerances.
    assert abs(c["shift"] - (c["steady_max_strain"] - c["first_max_strain"])) < 1e-12
    assert abs(c["shift"] - ref["shift"]) < 2 * STRAIN_TOL


def test_instability_matches_scipy():
    _require_binary()
    c = _run_c(PRESETS["paper-carbon-grease"], INSTABILITY_SET.items(),
               expect_status=3)
    params = model_scipy.read_ini(PRESETS["paper-carbon-grease"])
    for k, v in INSTABILITY_SET.items():
        model_scipy.apply_set(params, k, v)
    ref = model_scipy.simulate(params)["instability"]
    assert ref is not None, "scipy reference found no fold"
    ci = c.get("instability")
    assert ci, f"C JSON has no instability: {c}"
    t_c = _pick(ci, "time", "time_s")
    v_c = _pick(ci, "voltage", "voltage_V")
    assert int(ci["cycle"]) == ref["cycle"] == 1
    assert abs(t_c - ref["time"]) < FOLD_TIME_TOL, f"fold time C {t_c} scipy {ref['time']}"
    assert abs(t_c - ref["time"]) <= FOLD_TIME_RTOL * ref["time"], (
        f"fold time C {t_c} scipy {ref['time']}")
    assert abs(v_c - ref["voltage"]) <= FOLD_TIME_RTOL * ref["voltage"], (
        f"fold voltage C {v_c} scipy {ref['voltage']}")
    assert abs(ci["stretch"] - ref["stretch"]) < FOLD_STRETCH_TOL, (
        f"fold stretch C {ci['stretch']} scipy {ref['stretch']}")
    assert len(c.get("cycles", [])) == 0  # the only cycle did not complete
