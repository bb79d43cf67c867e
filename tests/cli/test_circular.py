"""`viscodea run` with geometry.shape = circular: the profiles CSV against
the JSON and the model's own invariants, the instability report of a
wrinkling membrane, and the usage errors of --profiles."""

import csv

import pytest

from cli_helpers import CARBON, run, sets, strict_json

CIRCULAR = ("geometry.shape=circular", "geometry.electrode_radius=0.01", "geometry.ring_radius=0.03")


@pytest.fixture(scope="module")
def circular(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("circular")
    prof = tmp / "profiles.csv"
    proc = run("run", CARBON, *sets(*CIRCULAR, "voltage.cycles=3", "geometry.elements=20"), "--json",
               "--profiles", prof)
    assert proc.returncode == 0, proc.stderr
    with open(prof, newline="") as f:
        rows = list(csv.DictReader(f))
    return strict_json(proc.stdout), rows


def test_profiles_two_snapshots_per_cycle(circular):
    doc, rows = circular
    assert len(rows) == 3 * 2 * 20
    for cyc in (1, 2, 3):
        for at in ("peak", "end"):
            snap = [r for r in rows if r["cycle"] == str(cyc) and r["at"] == at]
            assert len(snap) == 20
    assert list(rows[0])[:8] == ["cycle", "at", "time_s", "voltage_V", "R_m", "r_m", "lambda1", "lambda2"]
    assert list(rows[0])[-2:] == ["s1_Pa", "s2_Pa"]


def test_profiles_agree_with_the_cycle_metrics(circular):
    doc, rows = circular
    lp = doc["parameters"]["elastomer"]["prestretch"]
    for c in doc["cycles"]:
        peak = [r for r in rows if r["cycle"] == str(c["cycle"]) and r["at"] == "peak"]
        assert float(peak[0]["time_s"]) == pytest.approx(c["time_of_max"], abs=0.0)
        # the electroded disc deforms homogeneously: its stretch is the strain's
        lam = float(peak[0]["lambda1"])
        assert lam == pytest.approx(float(peak[0]["lambda2"]), rel=1e-12)
        assert (lam / lp) ** 2 - 1 == pytest.approx(c["max_strain"], rel=1e-9)
        end = [r for r in rows if r["cycle"] == str(c["cycle"]) and r["at"] == "end"]
        assert float(end[0]["voltage_V"]) == 0.0
        # the ring holds: the outermost element's outer node is the ring
        assert float(end[-1]["r_m"]) < 0.03


def test_wrinkling_is_reported_and_exits_3():
    proc = run("run", CARBON, *sets(*CIRCULAR, "voltage.peak=9000", "voltage.cycles=1",
                                   "geometry.elements=16"), "--json")
    assert proc.returncode == 3, proc.stderr
    inst = strict_json(proc.stdout)["instability"]
    assert inst["kind"] == "wrinkling" and inst["direction"] in ("radial", "hoop")
    assert 0 < inst["radius"] < 0.01
    assert "wrinkled" in proc.stderr


def test_profiles_need_circular(tmp_path):
    proc = run("run", CARBON, "--profiles", tmp_path / "p.csv")
    assert proc.returncode == 1
    assert "geometry.shape = circular" in proc.stderr
    assert not (tmp_path / "p.csv").exists()


def test_circular_with_resistance_is_refused():
    proc = run("run", CARBON, *sets(*CIRCULAR, "circuit.resistance=1e9"))
    assert proc.returncode == 1
    assert "circuit.resistance" in proc.stderr


def test_energy_per_cycle_balances_and_joules_are_reported(circular):
    """`run` accounts energy for the circular membrane too: numbers, not
    null; they balance (the ring does no work) to the default tolerance's
    accuracy, and the report gives the whole membrane's joules."""
    doc, _ = circular
    for c in doc["cycles"]:
        we, df, d = c["electrical_work"], c["stored_energy_change"], c["dissipation"]
        assert c["mechanical_work"] == 0
        assert d > 0
        assert abs(we - df - d) <= 1e-5 * max(abs(we), abs(df), d)
    st = doc["steady"]
    assert st["found"]
    assert st["electrical_work"] == pytest.approx(st["dissipation"], rel=1e-5)
    vol = doc["active_volume"]
    assert vol == pytest.approx(3.141592653589793 * (0.01 / doc["parameters"]["elastomer"]["prestretch"]) ** 2
                                * doc["parameters"]["elastomer"]["thickness"], rel=1e-12)
    proc = run("run", CARBON, *sets(*CIRCULAR, "voltage.cycles=3", "geometry.elements=20"))
    assert proc.returncode == 0, proc.stderr
    line = [l for l in proc.stdout.splitlines() if "heat per cycle (steady)" in l][0]
    assert "J for the whole membrane" in line
    joules = float(line.split("J/m^3 (")[1].split()[0])
    assert joules == pytest.approx(st["dissipation"] * vol, rel=1e-4)


def test_profiles_at_an_instability_in_cycle_1(tmp_path):
    """A run that ends at an instability before its first cycle completes
    writes the profile at the instability (before: a header without rows)."""
    prof = tmp_path / "p.csv"
    proc = run("run", CARBON, *sets(*CIRCULAR, "voltage.peak=9000", "voltage.cycles=1",
                                   "geometry.elements=16"), "--json", "--profiles", prof)
    assert proc.returncode == 3, proc.stderr
    inst = strict_json(proc.stdout)["instability"]
    with open(prof, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 16
    assert {r["at"] for r in rows} == {"instability"} and {r["cycle"] for r in rows} == {"1"}
    assert float(rows[0]["time_s"]) == inst["time"] and float(rows[0]["voltage_V"]) == inst["voltage"]
    # wrinkled: a principal stress is zero (to the event's tolerance) somewhere
    smin = min(min(abs(float(r["s1_Pa"])), abs(float(r["s2_Pa"]))) for r in rows)
    smax = max(max(abs(float(r["s1_Pa"])), abs(float(r["s2_Pa"]))) for r in rows)
    assert smin < 1e-6 * smax
