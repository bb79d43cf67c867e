"""The shipped presets (examples/): the seed's parameters, the hydrogel and
carbon-grease cases one key apart, and the instability case."""

import configparser

import pytest

from cli_helpers import CARBON, HYDROGEL, INSTABILITY_SETS, WANG, all_finite, run, sets, strict_json


def read_ini(path):
    cp = configparser.ConfigParser(comment_prefixes=(";", "#"), inline_comment_prefixes=(";", "#"),
                                   interpolation=None)
    cp.read(path)
    return {(s, k): v for s in cp.sections() for k, v in cp[s].items()}


def run_json(*args, code=0):
    proc = run("run", *args, "--json")
    assert proc.returncode == code, proc.stderr
    return strict_json(proc.stdout)


def test_presets_differ_only_in_electrode_thickness():
    h, c = read_ini(HYDROGEL), read_ini(CARBON)
    assert set(h) == set(c)
    assert {k for k in h if h[k] != c[k]} == {("electrode", "thickness")}
    assert float(h[("electrode", "thickness")]) == 0.5e-3 and float(c[("electrode", "thickness")]) == 0


def test_hydrogel_without_its_electrode_is_carbon_grease():
    carbon = run_json(CARBON)
    override = run_json(HYDROGEL, *sets("electrode.thickness=0"))
    hydrogel = run_json(HYDROGEL)
    assert override["cycles"] == carbon["cycles"]
    assert override == carbon  # the same configuration, so the same everything
    # ... and the electrode matters, or the comparison above proves nothing.
    assert hydrogel["cycles"] != carbon["cycles"]
    assert hydrogel["parameters"]["electrode"]["thickness"] == 0.5e-3


@pytest.mark.parametrize("path", [HYDROGEL, CARBON], ids=["hydrogel", "carbon-grease"])
def test_preset_runs(path):
    doc = run_json(path)
    assert len(doc["cycles"]) == 30 and doc["instability"] is None and all_finite(doc)
    assert doc["parameters"]["elastomer"]["prestretch"] == 3  # the project's stated assumption
    assert doc["shift"] is not None and doc["shift"] > 0


def test_instability_exits_3_with_the_fold(tmp_path):
    proc = run("run", CARBON, *sets(*INSTABILITY_SETS), "--json", "-o", tmp_path / "h.csv", "--cycles-csv",
               tmp_path / "c.csv")
    assert proc.returncode == 3, proc.stderr
    assert "instability" in proc.stderr
    doc = strict_json(proc.stdout)
    assert all_finite(doc)
    inst = doc["instability"]
    assert inst is not None
    assert set(inst) >= {"time", "voltage", "stretch", "cycle"}
    assert inst["cycle"] == 1
    assert 0 < inst["time"] < 1400  # within the first (only) cycle: 2 * 7000 V / 10 V/s
    assert 0 < inst["voltage"] <= 7000 and abs(inst["voltage"] - 10 * inst["time"]) < 1e-6 * inst["voltage"]
    assert inst["stretch"] > 2  # beyond the prestretch
    assert doc["cycles"] == []  # the only cycle did not complete
    assert doc["shift"] is None and doc["steady_max_strain"] is None and doc["first_max_strain"] is None
    # The outputs are still written, and the history stops at the fold.
    lines = (tmp_path / "h.csv").read_text().splitlines()
    assert lines[0].startswith("time_s,") and len(lines) > 2
    assert float(lines[-1].split(",")[0]) <= inst["time"] * (1 + 1e-12)
    assert (tmp_path / "c.csv").read_text() == (
        "cycle,max_strain,time_of_max_s,residual_strain,electrical_work_J_per_m3,dissipation_J_per_m3,"
        "mechanical_work_J_per_m3,stored_energy_change_J_per_m3,resistor_heat_J_per_m3,film_peak_voltage_V,"
        "max_stretch,residual_stretch,end_time_s\n")


def test_instability_text_report_exits_3():
    proc = run("run", CARBON, *sets(*INSTABILITY_SETS))
    assert proc.returncode == 3, proc.stderr
    assert "no cycle completed" in proc.stdout
    assert "instability" in proc.stdout and "in cycle 1" in proc.stdout


# The VHB 4910 set of Wang et al. (2016) as Stewart & Anand's FEniCS example
# DV06 uses it: the published numbers, typed here from the publication.
WANG_PUBLISHED = {
    "elastomer": {"thickness": 1e-3, "prestretch": 4, "relative_permittivity": 4.8},
    "equilibrium": {"model": "arruda-boyce", "mu": 15.36e3, "lambda_lock": 5.99},
    "branch.b1": {"kind": "finite-linear", "mu": 26.06e3, "tau": 0.6074},
    "branch.b2": {"kind": "finite-linear", "mu": 26.53e3, "tau": 6.56},
    "branch.b3": {"kind": "finite-linear", "mu": 10.83e3, "tau": 61.25},
}

# The independent scipy model (tests/reference/model_scipy.py, DOP853 at
# rtol 1e-11, the branches from the tensor formula) on the preset:
#   /usr/bin/python3 tests/reference/model_scipy.py examples/vhb4910-wang2016.ini --set voltage.cycles=3
# (45 s; it agrees with the C model at rtol 1e-12 to ~1e-12, see
# tests/test_scipy_finite_linear.py).
WANG_SCIPY = {
    "max_strain": [1.2531931539940624, 1.2602369151776673, 1.2629959450441586],
    "residual_strain": [0.06893045514318885, 0.07945329030586934, 0.08530807615797453],
    "steady_max_strain": 1.2673390321553701,
    "steady_residual_strain": 0.09460728307007238,
}


def test_wang2016_preset_is_the_published_set_and_matches_scipy():
    doc = run_json(WANG)
    p = doc["parameters"]
    for section, keys in WANG_PUBLISHED.items():
        assert p[section] == keys, section
    assert p["electrode"]["thickness"] == 0
    # the seed's drive
    assert p["voltage"] == {"waveform": "triangle", "peak": 4000, "ramp": 250, "cycles": 30}
    assert len(doc["cycles"]) == 30 and doc["instability"] is None and all_finite(doc)
    for i, c in enumerate(doc["cycles"][:3]):
        assert abs(c["max_strain"] - WANG_SCIPY["max_strain"][i]) < 2e-8, (i, c["max_strain"])
        assert abs(c["residual_strain"] - WANG_SCIPY["residual_strain"][i]) < 2e-8, (i, c["residual_strain"])
    for key in ("steady_max_strain", "steady_residual_strain"):
        assert abs(doc[key] - WANG_SCIPY[key]) < 2e-8, (key, doc[key])
    # the limit cycle: reached within the 30 cycles (the slowest branch's
    # 61 s against the 32 s period), its heat the electrical work
    assert abs(doc["cycles"][-1]["max_strain"] - doc["steady_max_strain"]) < 1e-6
    st = doc["steady"]
    assert abs(st["dissipation"] - st["electrical_work"]) < 1e-6 * st["dissipation"]
    for c in doc["cycles"]:
        terms = [c["electrical_work"], c["mechanical_work"], c["stored_energy_change"], c["dissipation"]]
        imbalance = terms[0] + terms[1] - terms[2] - terms[3]
        assert abs(imbalance) < 1e-6 * max(map(abs, terms)), c
    # the creep: positive, and a small share of the strain (fast branches)
    assert 0 < doc["shift"] < 0.02


def test_wang2016_preset_has_no_pull_in_at_its_peak():
    proc = run("stability", WANG)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("instantaneous") and "no pull-in" in lines[0]
    assert lines[1].startswith("fully relaxed") and "no pull-in" in lines[1]
