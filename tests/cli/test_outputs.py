"""What a successful `viscodea run` prints and writes: the JSON object, the
two CSV files and the text report, and that they agree with each other."""

import configparser
import re

import numpy as np
import pytest

from cli_helpers import HYDROGEL, all_finite, run, sets, strict_json

# The schema's order (docs/output.md): the cycles, the summary's fields,
# then the instability, the steady state and the solver's counters.
FIRST_KEYS = ["parameters", "cycles", "first_max_strain", "last_max_strain", "steady_max_strain",
              "steady_residual_strain", "shift", "last_residual_strain"]
LATER_KEYS = ["status", "version", "period", "active_volume", "instability", "steady", "stats"]


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    """One run of the hydrogel preset with every output; the tests below
    read different parts of it."""
    tmp = tmp_path_factory.mktemp("outputs")
    proc = run("run", HYDROGEL, "--json", "-o", tmp / "history.csv", "--cycles-csv", tmp / "cycles.csv")
    assert proc.returncode == 0, proc.stderr
    return strict_json(proc.stdout), tmp / "history.csv", tmp / "cycles.csv"


def read_ini(path):
    cp = configparser.ConfigParser(comment_prefixes=(";", "#"), inline_comment_prefixes=(";", "#"),
                                   interpolation=None)
    cp.read(path)
    return {s: dict(cp[s]) for s in cp.sections()}


def test_json_top_level_keys_in_order(outputs):
    doc, _, _ = outputs
    keys = list(doc)
    assert keys[:len(FIRST_KEYS)] == FIRST_KEYS
    for k in LATER_KEYS:
        assert k in keys[len(FIRST_KEYS):], k
    for k in ("found", "iterations", "map_residual", "time_of_max", "note"):
        assert k in doc["steady"], k
    assert set(doc["stats"]) >= {"steps", "rhs_evals", "jac_evals", "root_evals", "newton_iters"}


def test_json_values(outputs):
    doc, _, _ = outputs
    assert all_finite(doc)
    assert len(doc["cycles"]) == 30  # the preset's cycles
    assert [c["cycle"] for c in doc["cycles"]] == list(range(1, 31))
    for c in doc["cycles"]:
        assert set(c) >= {"cycle", "max_strain", "time_of_max", "residual_strain"}
        assert 0 < c["residual_strain"] < c["max_strain"] < 1
    assert doc["instability"] is None
    assert doc["steady"]["found"] is True
    assert doc["first_max_strain"] == doc["cycles"][0]["max_strain"]
    assert doc["last_max_strain"] == doc["cycles"][-1]["max_strain"]
    assert doc["last_residual_strain"] == doc["cycles"][-1]["residual_strain"]
    assert doc["shift"] == doc["steady_max_strain"] - doc["first_max_strain"]
    # Fig. 2 of the seed: the per-cycle maximum grows towards the steady one.
    maxima = [c["max_strain"] for c in doc["cycles"]]
    assert maxima == sorted(maxima) and maxima[-1] <= doc["steady_max_strain"]


def test_json_parameters_mirror_the_ini(outputs):
    doc, _, _ = outputs
    params = doc["parameters"]
    ini = read_ini(HYDROGEL)
    for section, keys in ini.items():
        assert section in params, section
        for key, text in keys.items():
            got = params[section][key]
            if isinstance(got, str):
                assert got == text, (section, key)
            else:
                assert got == float(text), (section, key, got, text)
    for section in ("elastomer", "equilibrium", "branch.beta", "electrode", "voltage", "solver"):
        assert section in params
    assert set(params["solver"]) >= {"rtol", "atol", "max_steps", "samples_per_segment"}


def test_history_csv(outputs):
    doc, history, _ = outputs
    with open(history) as fh:
        header = fh.readline().strip()
    assert header == "time_s,voltage_V,stretch,xi_beta,areal_strain"
    data = np.loadtxt(history, delimiter=",", skiprows=1)
    t, v, lam, xi, strain = data.T
    p = doc["parameters"]
    peak, ramp, n = p["voltage"]["peak"], p["voltage"]["ramp"], p["voltage"]["cycles"]
    period = 2 * peak / ramp
    assert np.all(np.diff(t) >= 0)
    assert t[0] == 0 and lam[0] == p["elastomer"]["prestretch"] and strain[0] == 0
    assert abs(t[-1] - n * period) <= 1e-9 * period
    # Every cycle's peak (k odd) and end (k even), t = k T/2, is a sample.
    for k in range(2 * n + 1):
        i = int(np.argmin(np.abs(t - k * period / 2)))
        assert abs(t[i] - k * period / 2) <= 1e-9 * period, f"no sample at t = {k * period / 2}"
        assert abs(v[i] - (peak if k % 2 else 0.0)) <= 1e-9 * peak
        if k and k % 2 == 0:
            assert abs(strain[i] - doc["cycles"][k // 2 - 1]["residual_strain"]) < 1e-9
    assert np.allclose(strain, (lam / p["elastomer"]["prestretch"]) ** 2 - 1, rtol=0, atol=1e-12)
    assert strain.max() <= doc["cycles"][-1]["max_strain"] + 1e-12


def test_cycles_csv_equals_json_exactly(outputs):
    """17 significant digits in the CSV, round-trip exact numbers in the
    JSON: the two must agree bit for bit."""
    doc, _, cycles = outputs
    lines = cycles.read_text().splitlines()
    # film_peak_V was renamed film_peak_voltage_V (docs/output.md: the JSON
    # key and the unit); max_stretch, residual_stretch, end_time_s are new
    assert lines[0] == ("cycle,max_strain,time_of_max_s,residual_strain,electrical_work_J_per_m3,dissipation_J_per_m3,"
                        "mechanical_work_J_per_m3,stored_energy_change_J_per_m3,resistor_heat_J_per_m3,"
                        "film_peak_voltage_V,max_stretch,residual_stretch,end_time_s")
    assert len(lines) == 1 + len(doc["cycles"])
    for line, c in zip(lines[1:], doc["cycles"]):
        k, mx, tmax, res, we, d, wm, df, rh, vf, lmax, lres, tend = line.split(",")
        assert float(lmax) == c["max_stretch"] and float(lres) == c["residual_stretch"]
        assert float(tend) == c["end_time"]
        assert int(k) == c["cycle"]
        assert float(mx) == c["max_strain"]
        assert float(tmax) == c["time_of_max"]
        assert float(res) == c["residual_strain"]
        assert float(we) == c["electrical_work"] and float(d) == c["dissipation"]
        assert float(wm) == c["mechanical_work"] and float(df) == c["stored_energy_change"]
        assert float(rh) == c["resistor_heat"] == 0.0 and float(vf) == c["film_peak_voltage"]


def test_text_report(outputs):
    doc, _, _ = outputs
    proc = run("run", HYDROGEL)
    assert proc.returncode == 0, proc.stderr
    rows = re.findall(r"^\s+(\d+)\s+([-\d.]+)\s+([-\d.]+)\s+([-\d.]+)\s*$", proc.stdout, re.M)
    assert len(rows) == 30
    for (k, mx, tmax, res), c in zip(rows, doc["cycles"]):
        assert int(k) == c["cycle"]
        assert abs(float(mx) - c["max_strain"]) <= 5e-7
        assert abs(float(tmax) - c["time_of_max"]) <= 5e-4
        assert abs(float(res) - c["residual_strain"]) <= 5e-7
    m = re.search(r"steady max strain\s+([\d.]+)", proc.stdout)
    assert m and abs(float(m.group(1)) - doc["steady_max_strain"]) <= 5e-7
    m = re.search(r"shift \(steady - first\)\s+([\d.]+)", proc.stdout)
    assert m and abs(float(m.group(1)) - doc["shift"]) <= 5e-7
    assert re.search(r"instability\s+none", proc.stdout)
    assert "prestretch = 3" in proc.stdout  # every report names the assumed prestretch


def test_set_overrides_and_last_wins():
    proc = run("run", HYDROGEL, "--json", *sets("voltage.cycles=2"), "--set=voltage.cycles=3",
               *sets("branch.beta.tau=150"))
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert len(doc["cycles"]) == 3
    assert doc["parameters"]["voltage"]["cycles"] == 3
    assert doc["parameters"]["branch.beta"]["tau"] == 150


def test_new_branch_from_set():
    """--set may add a branch, as a [branch.NAME] section would."""
    proc = run("run", HYDROGEL, "--json", *sets("voltage.cycles=2", "branch.slow.mu=5e3",
                                                  "branch.slow.jlim=80", "branch.slow.tau=4000"))
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert doc["parameters"]["branch.slow"] == {"model": "gent", "mu": 5e3, "jlim": 80, "tau": 4000}
    base = strict_json(run("run", HYDROGEL, "--json", *sets("voltage.cycles=2")).stdout)
    assert doc["cycles"][0]["max_strain"] < base["cycles"][0]["max_strain"]  # a stiffer membrane
