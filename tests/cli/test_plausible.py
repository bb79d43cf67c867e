"""Unit slips (issue 16): the nominal and true field in the summary and the
JSON, checked against bounds computed here from the cycles, and the warnings
for implausible values (docs/cli.md, "Warnings for implausible values"):
run as given, exit status unchanged, one warning naming the value."""

import pytest

from cli_helpers import HYDROGEL, run, run_on_a_terminal, sets, strict_json


def test_seed_run_reports_its_fields_without_a_warning():
    proc = run("run", HYDROGEL, *sets("voltage.cycles=3"), "--json")
    assert proc.returncode == 0 and proc.stderr == ""
    doc = strict_json(proc.stdout)
    p = doc["parameters"]
    peak, h0 = p["voltage"]["peak"], p["elastomer"]["thickness"]
    assert doc["nominal_field"] == peak / h0
    # true field = V lambda^2 / H0 (homogeneous, R = 0): at least that at
    # each cycle's strain maximum (V there from the triangle), at most the
    # peak voltage with the largest stretch
    ramp = p["voltage"]["ramp"]
    period = 2 * peak / ramp
    lower = 0.0
    for c in doc["cycles"]:
        tau = c["time_of_max"] % period
        v = ramp * tau if tau <= period / 2 else ramp * (period - tau)
        lower = max(lower, v * c["max_stretch"] ** 2 / h0)
    upper = peak * max(c["max_stretch"] for c in doc["cycles"]) ** 2 / h0
    assert lower * (1 - 1e-12) <= doc["true_field"] <= upper * (1 + 1e-12)
    text = run("run", HYDROGEL, *sets("voltage.cycles=3")).stdout
    assert "nominal field at the peak" in text and "true field at the peak" in text


@pytest.mark.parametrize("assignment, words", [
    ("elastomer.thickness=1", ["--set elastomer.thickness=1", "outside the 1e-06-0.01 m", "metres"]),
    ("voltage.peak=4", ["true field at the peak is only", "far below any actuation", "in V"]),
    ("voltage.peak=20000", ["above the breakdown strengths reported for VHB"]),
])
def test_implausible_values_run_with_a_warning(assignment, words):
    proc = run("run", HYDROGEL, *sets(assignment, "voltage.cycles=1"))
    assert proc.returncode == 0, proc.stderr
    assert "summary" in proc.stdout
    warnings = [l for l in proc.stderr.splitlines() if l.startswith("viscodea: warning: ")]
    assert warnings and all(w in proc.stderr for w in words), proc.stderr


def test_thickness_warning_names_the_line(tmp_path):
    text = HYDROGEL.read_text().replace("thickness = 1e-3", "thickness = 1", 1)
    assert "\nthickness = 1 " in text
    cfg = tmp_path / "mm-as-m.ini"
    cfg.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if l.startswith("thickness = 1"))
    proc = run("stability", cfg)
    assert proc.returncode == 0, proc.stderr
    assert f"{cfg}:{line}: [elastomer] thickness: 1 m is outside" in proc.stderr, proc.stderr


def test_expected_cost_warning(tmp_path):
    """A value that makes a run very long is run, with a warning giving the
    expected cost (docs/cli.md); the run itself is not started here: the
    output directory does not exist, so `run` stops (exit 2) after loading."""
    circ = ["geometry.shape=circular", "geometry.electrode_radius=0.01", "geometry.ring_radius=0.03"]
    proc = run("run", HYDROGEL, *sets(*circ, "geometry.elements=100000"), "-o", tmp_path / "no" / "h.csv")
    assert proc.returncode == 2
    assert "--set geometry.elements=100000: 100000 elements: a run may take about" in proc.stderr, proc.stderr
    proc = run("run", HYDROGEL, *sets("voltage.cycles=10000000"), "-o", tmp_path / "no" / "h.csv")
    assert proc.returncode == 2
    assert "--set voltage.cycles=10000000: 10000000 cycles: a run may take about" in proc.stderr
    # commands that do not integrate the configured cycles do not warn of them
    for cmd in (["stability"], ["response", "--frequencies", "1"]):
        extra = [] if cmd[0] == "stability" else ["voltage.waveform=sine", "voltage.frequency=1"]
        proc = run(cmd[0], HYDROGEL, *cmd[1:], *sets("voltage.cycles=10000000", *extra))
        assert proc.returncode == 0, proc.stderr
        assert "may take" not in proc.stderr, proc.stderr
    # the presets and the default mesh: no warning
    for extra in ([], circ):
        proc = run("stability" if not extra else "run", HYDROGEL, *sets(*extra, "voltage.cycles=2"))
        assert proc.returncode == 0 and proc.stderr == "", proc.stderr


def test_progress_on_a_terminal_only():
    """`run` draws its progress (percentage, cycle, ETA) on stderr when it is
    a terminal and clears it at the end; in a pipe it prints nothing (every
    other test)."""
    import os
    circ = ["geometry.shape=circular", "geometry.electrode_radius=0.01", "geometry.ring_radius=0.03",
            "voltage.cycles=300"]
    returncode, text = run_on_a_terminal("run", HYDROGEL, *sets(*circ),
                                         env={**os.environ, "VISCODEA_PROGRESS_AFTER": "0"})
    assert returncode == 0
    assert "run: " in text and "ETA" in text and "cycle " in text and " of 300" in text, text
    assert text.endswith("\r\x1b[K"), repr(text[-40:])
