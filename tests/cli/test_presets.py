"""The shipped presets (examples/): the seed's parameters, the hydrogel and
carbon-grease cases one key apart, and the instability case."""

import configparser

import pytest

from cli_helpers import CARBON, HYDROGEL, INSTABILITY_SETS, all_finite, run, sets, strict_json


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
