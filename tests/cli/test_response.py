"""`viscodea response`: the fields of the JSON and the CSV, the plot, the
exit statuses and the usage errors; the same numbers for any -j; and `run`
with [inertia] (snap-throughs in the JSON, the biased sine)."""

import csv
import math

import pytest

from cli_helpers import CARBON, EXAMPLES, HYDROGEL, run, sets, strict_json

LOUDSPEAKER = EXAMPLES / "loudspeaker-hydrogel.ini"

FIELDS = ["frequency", "status", "strain_mean", "strain_amplitude", "strain_max", "strain_min", "h1_amplitude",
          "h1_phase_deg", "h2_amplitude", "h2_phase_deg", "heat_per_cycle", "electrical_work_per_cycle",
          "floquet_max"]
COLUMNS = ["frequency_Hz", "status", "strain_mean", "strain_amplitude", "strain_max", "strain_min", "h1_amplitude",
           "h1_phase_deg", "h2_amplitude", "h2_phase_deg", "heat_per_cycle_J_per_m3",
           "electrical_work_per_cycle_J_per_m3", "floquet_max"]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("response")
    out = {}
    for jobs in (1, 2):
        csv_path = tmp / f"r{jobs}.csv"
        png = tmp / f"r{jobs}.png"
        proc = run("response", LOUDSPEAKER, "--frequencies", "1e-2:3e3:7", "--log", "-j", jobs, "--json", "-o",
                   csv_path, "--plot", png)
        assert proc.returncode == 0, proc.stderr
        out[jobs] = (strict_json(proc.stdout), csv_path, png)
    return out


def test_json_fields(sweep):
    doc, _, _ = sweep[1]
    assert isinstance(doc["natural_frequency"], float) and doc["natural_frequency"] > 0
    pts = doc["frequencies"]
    assert len(pts) == 7
    assert pts[0]["frequency"] == 1e-2 and pts[-1]["frequency"] == 3e3
    for p in pts:
        assert list(p)[:len(FIELDS)] == FIELDS
        assert p["status"] == "ok"
        assert set(p) == set(FIELDS)  # "multipliers" and "note" only when not ok
        assert p["strain_min"] <= p["strain_mean"] <= p["strain_max"]
        assert math.isclose(p["strain_amplitude"], 0.5 * (p["strain_max"] - p["strain_min"]), rel_tol=1e-12)
        assert -180.0 < p["h1_phase_deg"] <= 180.0 and -180.0 < p["h2_phase_deg"] <= 180.0
        assert 0.0 < p["floquet_max"] < 1.0
        assert p["heat_per_cycle"] > 0.0
    # below the resonance the strain follows the signal, above it the mass: the phase flips
    f0 = doc["natural_frequency"]
    below = [p for p in pts if p["frequency"] < 0.5 * f0 and p["frequency"] > 1.0]
    above = [p for p in pts if p["frequency"] > 2.0 * f0]
    assert below and above
    assert all(abs(p["h1_phase_deg"]) < 1.0 for p in below)
    assert all(abs(abs(p["h1_phase_deg"]) - 180.0) < 1.0 for p in above)
    # the mass line: the amplitude falls as f^-2 far above f0
    assert above[-1]["h1_amplitude"] < 0.1 * below[-1]["h1_amplitude"]


def test_csv_matches_json(sweep):
    doc, csv_path, _ = sweep[1]
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == COLUMNS
    for r, p in zip(rows, doc["frequencies"]):
        assert float(r["frequency_Hz"]) == p["frequency"]
        assert r["status"] == p["status"]
        assert float(r["h1_amplitude"]) == p["h1_amplitude"]
        assert float(r["heat_per_cycle_J_per_m3"]) == p["heat_per_cycle"]


def test_plot_is_a_png(sweep):
    _, _, png = sweep[1]
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_threads_give_the_same_numbers(sweep):
    with open(sweep[1][1]) as a, open(sweep[2][1]) as b:
        assert a.read() == b.read()


def test_without_inertia_the_natural_frequency_is_null(tmp_path):
    proc = run("response", CARBON, *sets("voltage.waveform=sine", "voltage.frequency=1"), "--frequencies",
               "1e-3,1e-2", "--json")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert doc["natural_frequency"] is None
    pts = doc["frequencies"]
    # the peak form: the raised cosine, V = peak/2 - (peak/2) cos: h2 and h1 both present
    assert all(p["status"] == "ok" for p in pts)
    # the viscoelastic loss: more heat at 1e-3 Hz than at 1e-2 Hz for tau = 400 s (f tau/6 ~ 1 near 2.4 mHz)
    assert pts[0]["heat_per_cycle"] > pts[1]["heat_per_cycle"]


def test_table_output():
    proc = run("response", LOUDSPEAKER, "--frequencies", "100")
    assert proc.returncode == 0, proc.stderr
    assert "natural frequency" in proc.stdout and "frequency_Hz" in proc.stdout


@pytest.mark.parametrize("args, message", [
    (["--frequencies", "1:10:5"], "not sine"),
    (["--frequencies", "0,10"], "frequency > 0"),
    (["--frequencies", "10:1"], "START:STOP:COUNT"),
    (["--frequencies", "1,10", "--log"], "--log spaces"),
    (["--frequencies", "1:10:x"], "COUNT"),
    ([], "--frequencies is required"),
    (["--frequencies", "1", "-j", "0"], "from 1 to 256"),
])
def test_usage_errors(args, message):
    config = CARBON if message == "not sine" else LOUDSPEAKER
    proc = run("response", config, *args)
    assert proc.returncode == 1
    if message == "not sine":
        assert "sine" in proc.stderr
    else:
        assert message in proc.stderr


def test_mixing_the_sine_forms_is_refused():
    proc = run("response", LOUDSPEAKER, "--frequencies", "10", *sets("voltage.peak=1000"))
    assert proc.returncode == 1
    assert "not both" in proc.stderr and "loudspeaker-hydrogel.ini" in proc.stderr


def test_inertia_needs_the_electrode_density():
    proc = run("run", HYDROGEL, *sets("inertia.density=960", "geometry.electrode_radius=0.01"))
    assert proc.returncode == 1
    assert "electrode.density" in proc.stderr


def test_run_with_inertia_json(tmp_path):
    ini = tmp_path / "snap.ini"
    ini.write_text("""[elastomer]
thickness = 1e-3
prestretch = 3
permittivity = 4.11e-11
[equilibrium]
model = gent
mu = 24.5e3
jlim = 300
[branch.beta]
model = gent
mu = 2e3
jlim = 300
tau = 2e-4
[voltage]
waveform = sine
offset = 3274
amplitude = 727
frequency = 5
cycles = 1
[geometry]
electrode_radius = 0.01
[inertia]
density = 960
""")
    proc = run("run", ini, "--json")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    snaps = doc["snap_throughs"]
    assert len(snaps) >= 2
    assert snaps[0]["direction"] == "out" and snaps[1]["direction"] == "back"
    assert all(s["cycle"] == 1 for s in snaps)
    assert doc["parameters"]["inertia"]["density"] == 960
    assert doc["parameters"]["voltage"]["offset"] == 3274 and doc["parameters"]["voltage"]["amplitude"] == 727
    assert "peak" not in doc["parameters"]["voltage"]


WANG_DYNAMIC = ["voltage.waveform=sine", "voltage.frequency=20", "voltage.cycles=1", "inertia.density=1000",
                "geometry.electrode_radius=0.01"]


def test_finite_linear_with_inertia(tmp_path):
    """Wang et al.'s preset (three finite-linear branches) with its density:
    `run` writes the branches' xi/xi3 columns and the stretch rate, closes
    the energy balance with the kinetic energy; `response` gives ok points
    below and above the resonance with heat = work where the loss is not
    tiny, and the natural frequency."""
    from cli_helpers import WANG
    hist = tmp_path / "h.csv"
    proc = run("run", WANG, *sets(*WANG_DYNAMIC), "--json", "-o", hist)
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    c = doc["cycles"][0]
    terms = [c["electrical_work"], c["mechanical_work"], c["stored_energy_change"], c["dissipation"]]
    assert abs(terms[0] + terms[1] - terms[2] - terms[3]) < 1e-6 * max(map(abs, terms))
    with open(hist) as fp:
        header = next(csv.reader(fp))
    assert header[:9] == ["time_s", "voltage_V", "stretch", "xi_b1", "xi3_b1", "xi_b2", "xi3_b2", "xi_b3",
                          "xi3_b3"]
    assert "stretch_rate_per_s" in header
    # one frequency a decade: each orbit the next one's start
    proc = run("response", WANG, *sets(*WANG_DYNAMIC), "--frequencies", "1e-3:1e2:6", "--log", "--json")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)
    assert 500 < doc["natural_frequency"] < 2000
    pts = doc["frequencies"]
    assert [p["status"] for p in pts] == ["ok"] * 6
    for p in pts[:5]:
        assert abs(p["heat_per_cycle"] - p["electrical_work_per_cycle"]) < 1e-5 * p["heat_per_cycle"]
        assert p["floquet_max"] < 1


def test_finite_linear_with_inertia_from_a_far_start():
    """Wang et al.'s preset with its density: every frequency alone (no
    previous orbit: the quasi-static orbit at its frequency is the start)
    and 1 Hz straight after 10 mHz (below f0/30: the same) give the orbit
    that a decade-by-decade sweep reaches, and it is within (f/f0)^2 of the
    quasi-static response (docs/dynamics.md). These ended `failed` (the step
    limit, rk8pd's smallest step) when a point started from the rest state
    or the previous frequency's orbit."""
    from cli_helpers import WANG

    def points(*freqs, inertia=True):
        extra = WANG_DYNAMIC if inertia else [s for s in WANG_DYNAMIC if not s.startswith("inertia.")]
        proc = run("response", WANG, *sets(*extra), "--frequencies", ",".join(map(str, freqs)), "--json")
        assert proc.returncode == 0, proc.stderr
        doc = strict_json(proc.stdout)
        assert all(p["status"] == "ok" for p in doc["frequencies"]), doc["frequencies"]
        return doc, {p["frequency"]: p for p in doc["frequencies"]}

    doc, swept = points(1e-2, 1e-1, 1, 10, 100)
    f0 = doc["natural_frequency"]
    _, jump = points(1e-2, 1)
    _, qs = points(1, inertia=False)
    for f in (1, 10, 100):
        _, alone = points(f)
        for other in ([jump[1]] if f == 1 else []) + [swept[f]]:
            assert abs(alone[f]["h1_amplitude"] - other["h1_amplitude"]) < 1e-7 * other["h1_amplitude"]
            assert abs(alone[f]["strain_mean"] - other["strain_mean"]) < 1e-7 * abs(other["strain_mean"])
    q = (1 / f0) ** 2
    assert abs(swept[1]["h1_amplitude"] - qs[1]["h1_amplitude"]) < 10 * q * qs[1]["h1_amplitude"]
