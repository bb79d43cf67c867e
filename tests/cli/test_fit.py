"""viscodea fit: recovery of known parameters from synthetic data (the
example in examples/fit/ and data made here by `viscodea run`), the outputs,
and every class of bad data: exit status 1 (2 for an unreadable file), a
message with the file and the line."""

import os
import pty
import subprocess
from pathlib import Path

import pytest

from cli_helpers import CARBON, EXAMPLES, VISCODEA, preset, run, sets, strict_json

FIT = EXAMPLES / "fit"
JOINT = FIT / "joint.ini"
FOUR = "equilibrium.mu,branch.beta.mu,branch.beta.tau,electrode.mu"
TRUTH = {"equilibrium.mu": 24.5e3, "branch.beta.mu": 40e3, "branch.beta.tau": 400.0, "electrode.mu": 600.0}


def params(js):
    return {p["key"]: p for p in js["parameters"]}


# ---- recovery ------------------------------------------------------------------

def test_threads_give_the_same_json_byte_for_byte():
    """fit -j N runs the Jacobian's simulations on N threads and reduces them
    in one order: every number of --json is the same for any N."""
    outs = {}
    for j in ("1", "2", "3"):
        r = run("fit", JOINT, "--free", FOUR, "--json", "-j", j)
        assert r.returncode == 0, r.stderr
        outs[j] = r.stdout
    js = strict_json(outs["1"])
    assert js["converged"] is True and js["evaluations"] > 20 and js["iterations"] >= 3
    assert outs["2"] == outs["1"] and outs["3"] == outs["1"]
    # the default (OMP_NUM_THREADS, else the cores) and the long name: the same
    r = run("fit", JOINT, "--free", FOUR, "--json", "--threads", "2")
    assert r.returncode == 0 and r.stdout == outs["1"]
    r = run("fit", JOINT, "--free", FOUR, "--json")
    assert r.returncode == 0 and r.stdout == outs["1"]
    for bad in ("0", "4097", "two"):
        r = run("fit", JOINT, "--free", FOUR, "-j", bad)
        assert r.returncode == 1 and "-j " + bad in r.stderr and "1 to 4096" in r.stderr, r.stderr


def test_joint_example_recovers_the_seed(tmp_path):
    out = tmp_path / "fitted.ini"
    plot = tmp_path / "fit.png"
    res = tmp_path / "residuals.csv"
    r = run("fit", JOINT, "--free", FOUR, "--json", "-o", out, "--plot", plot, "--residuals", res)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # progress only on a terminal
    js = strict_json(r.stdout)
    assert js["converged"] is True and js["reason"].startswith("converged")
    assert js["points"] == 510 and js["dof"] == 506
    assert [d["name"] for d in js["datasets"]] == ["grease", "hydrogel"]
    assert js["datasets"][1]["overrides"] == {"electrode.thickness": "0.5e-3"}
    # the noise of the synthetic data is 1e-3
    assert 0.9e-3 < js["sigma"] < 1.1e-3
    p = params(js)
    # well posed: identified, full rank, nothing left undetermined
    assert js["identified"] is True
    ident = js["identifiability"]
    assert ident["rank"] == 4 and len(ident["singular_values"]) == 4
    assert ident["undetermined_directions"] == [] and ident["determined_combinations"] == []
    for key, truth in TRUTH.items():
        assert p[key]["identifiable"] and p[key]["determination"] == "determined"
        assert 0 < p[key]["halfwidth_g"] < 0.05
        assert not p[key]["ci95"]["low_clipped"] and not p[key]["ci95"]["high_clipped"]
        assert p[key]["ci95"]["low"] <= truth <= p[key]["ci95"]["high"], key
        assert p[key]["std_error"] < 0.02 * truth
    c = js["correlation"]
    assert all(abs(c[i][i] - 1) < 1e-12 for i in range(4))
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the residual CSV: one row per point; its rms per dataset is the reported one
    import csv
    rows = list(csv.DictReader(res.open()))
    assert len(rows) == 510 and rows[0].keys() == {"dataset", "kind", "x", "measured", "fitted", "residual"}
    for d in js["datasets"]:
        rr = [float(x["fitted"]) - float(x["measured"]) for x in rows if x["dataset"] == d["name"]]
        assert all(abs(float(x["residual"]) - (float(x["fitted"]) - float(x["measured"]))) < 1e-15
                   for x in rows if x["dataset"] == d["name"])
        assert len(rr) == d["points"]
        assert (sum(v * v for v in rr) / len(rr)) ** 0.5 == pytest.approx(d["rms"], rel=1e-9)
    # the fitted configuration runs, with the fitted values
    text = out.read_text()
    assert not any(l.startswith("[dataset.") for l in text.splitlines()) and "fitted: std error" in text
    r2 = run("run", out, "--json")
    assert r2.returncode == 0, r2.stderr
    got = strict_json(r2.stdout)["parameters"]
    assert got["equilibrium"]["mu"] == pytest.approx(p["equilibrium.mu"]["value"], rel=1e-9)
    assert got["branch.beta"]["tau"] == pytest.approx(p["branch.beta.tau"]["value"], rel=1e-9)
    assert got["electrode"]["mu"] == pytest.approx(p["electrode.mu"]["value"], rel=1e-9)


@pytest.fixture(scope="module")
def history(tmp_path_factory):
    """A noise-free 10-cycle history of the carbon-grease preset."""
    d = tmp_path_factory.mktemp("hist")
    h = d / "hist.csv"
    r = run("run", CARBON, *sets("voltage.cycles=10"), "-o", h)
    assert r.returncode == 0, r.stderr
    return h


TIGHT = ["solver.rtol=1e-12", "solver.atol=1e-14"]


def test_run_output_is_data_and_recovery_converges(history, tmp_path):
    """A `viscodea run -o` history is read as is (time_s, voltage_V, ...,
    areal_strain). `run` also integrates the energy quadratures and records a
    history, which change no step of the integration (docs/numerics.md,
    output independence): its history is the fit's simulation bit for bit at
    the same tolerance, so the parameters are recovered to the rounding of
    the least-squares solve at the default tolerance as at a tight one.
    (Until the output-independent core, the energy quadratures changed the
    steps and the recovery only converged with the tolerance.)"""
    tight = tmp_path / "tight.csv"
    assert run("run", CARBON, *sets("voltage.cycles=10", *TIGHT), "-o", tight).returncode == 0
    start = ["voltage.cycles=10", "equilibrium.mu=30e3", "branch.beta.tau=250"]
    err = {}
    for name, data, extra in [("default", history, []), ("tight", tight, TIGHT)]:
        r = run("fit", CARBON, data, "--free", "equilibrium.mu,branch.beta.tau", "--json", *sets(*start, *extra))
        assert r.returncode == 0, r.stderr
        js = strict_json(r.stdout)
        p = params(js)
        assert p["equilibrium.mu"]["start"] == 30e3
        err[name] = (abs(p["equilibrium.mu"]["value"] / 24.5e3 - 1), abs(p["branch.beta.tau"]["value"] / 400 - 1),
                     js["rms"])
    d, t = err["default"], err["tight"]
    assert d[2] < 1e-7 and t[2] < 1e-10          # the misfit is the integrator's error
    assert t[0] < 1e-8 and t[1] < 1e-8          # recovery at rtol 1e-12
    assert d[0] < 1e-10 and d[1] < 1e-10        # and at the default: the same simulation


def test_text_report(history):
    r = run("fit", CARBON, history, "--free", "equilibrium.mu,branch.beta.tau",
            *sets("voltage.cycles=10", "equilibrium.mu=30e3"))
    assert r.returncode == 0, r.stderr
    for word in ["hist", "time history", "converged", "95 % interval", "correlation", "branch.beta.tau",
                 "degrees of freedom", "[1]", "[2]"]:
        assert word in r.stdout


def test_bounds_linear_and_starts(history):
    r = run("fit", CARBON, history, "--free", "branch.beta.tau", "--bound", "branch.beta.tau=100:350",
            "--json", *sets("voltage.cycles=10", "branch.beta.tau=200"))
    # the truth (400 s) lies outside the bounds: the fit ends at the bound
    js = strict_json(r.stdout)
    p = params(js)["branch.beta.tau"]
    assert 349 < p["value"] < 350 and p["identifiable"] is False and p["upper_bound"] == 350
    # a value on a bound is not a result: exit 5, as for any undetermined parameter
    assert r.returncode == 5 and p["determination"] == "at_bound" and js["identified"] is False
    r = run("fit", CARBON, history, "--free", "equilibrium.mu", "--linear", "equilibrium.mu", "--starts", "3",
            "--seed", "7", "--json", *sets("voltage.cycles=10", "equilibrium.mu=20e3"))
    assert r.returncode == 0, r.stderr
    js = strict_json(r.stdout)
    assert js["starts"] == 3 and params(js)["equilibrium.mu"]["space"] == "linear"
    # the history comes from `run` (see test_run_output_is_data_and_recovery_converges)
    assert params(js)["equilibrium.mu"]["value"] == pytest.approx(24.5e3, rel=1e-6)


def test_not_converged_exits_4_and_writes_no_config(history, tmp_path):
    out = tmp_path / "fitted.ini"
    r = run("fit", CARBON, history, "--free", "equilibrium.mu", "--max-iter", "1", "-o", out,
            *sets("voltage.cycles=10", "equilibrium.mu=60e3"))
    assert r.returncode == 4
    assert "did not converge" in r.stderr and "max_iterations" in r.stderr
    assert "not written" in r.stderr and not out.exists()
    assert "not converged" in r.stdout


def test_progress_on_a_terminal(history):
    master, slave = pty.openpty()
    p = subprocess.run([VISCODEA, "fit", str(CARBON), str(history), "--free", "equilibrium.mu",
                        "--set", "voltage.cycles=10", "--set", "equilibrium.mu=30e3", "--starts", "2"],
                       stdout=subprocess.PIPE, stderr=slave, timeout=300)
    os.close(slave)
    err = b""
    try:
        while True:
            chunk = os.read(master, 4096)
            if not chunk:
                break
            err += chunk
    except OSError:
        pass
    os.close(master)
    assert p.returncode == 0
    assert b"iteration   0" in err and b"equilibrium.mu=" in err
    # the elapsed time on every line; an ETA once the first start has ended
    lines = err.decode().splitlines()
    first = [l for l in lines if "start 1/2" in l]
    second = [l for l in lines if "start 2/2" in l]
    assert first and second, err
    assert all(l.rstrip().endswith(" s)") for l in first + second), err
    assert not any("ETA" in l for l in first) and all("ETA" in l for l in second), err


# ---- identifiability ----------------------------------------------------------------

GREASE = FIT / "grease.csv"
COMBINATION = "ln(elastomer.permittivity) - 2 ln(elastomer.thickness)"


def noisy_history(tmp_path, name, sd, seed, *assignments, every=4):
    """`viscodea run` of the carbon-grease preset with the assignments, every
    `every`-th history row, plus Gaussian noise of standard deviation sd
    (Python's seeded generator: the same file on every run)."""
    import csv
    import random
    h = tmp_path / (name + "-run.csv")
    r = run("run", CARBON, *sets(*assignments), "-o", h)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(h.open()))[1::every]
    rng = random.Random(seed)
    out = tmp_path / (name + ".csv")
    with out.open("w") as f:
        f.write("time,areal_strain\n")
        for row in rows:
            f.write("%s,%.9f\n" % (row["time_s"], float(row["areal_strain"]) + sd * rng.gauss(0.0, 1.0)))
    return out


def test_rank_deficient_exits_5_names_the_combination_and_writes_no_config(tmp_path):
    """With compliant electrodes the data depend on the permittivity and the
    thickness only through eps / H0^2 (the electrostatic pressure
    eps V^2 lambda^4 / H0^2): each alone is undetermined, the combination is
    determined, and it is the true one (4.11e-11 / (1e-3)^2)."""
    out, plot = tmp_path / "fitted.ini", tmp_path / "fit.png"
    r = run("fit", CARBON, GREASE, "--free", "elastomer.permittivity,elastomer.thickness", "-o", out,
            "--plot", plot, "--json", *sets("elastomer.permittivity=3.5e-11", "elastomer.thickness=1.2e-3"))
    assert r.returncode == 5, r.stderr
    assert not out.exists()                       # -o is not written
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # the plot is
    assert COMBINATION in r.stderr and "not written" in r.stderr
    js = strict_json(r.stdout)
    assert js["converged"] is True and js["identified"] is False
    for p in js["parameters"]:
        assert p["determination"] == "combination_only" and p["identifiable"] is False
        assert p["std_error"] is None and p["ci95"]["low"] is None and p["ci95"]["high"] is None
    assert js["correlation"][0][1] is None
    ident = js["identifiability"]
    assert ident["rank"] == 1
    sv = ident["singular_values"]
    assert sv[1] < ident["rank_rtol"] * sv[0]
    (d,) = ident["undetermined_directions"]
    assert d["rank_deficient"] is True
    assert d["coefficients"]["elastomer.permittivity"] == pytest.approx(2 / 5 ** 0.5, abs=1e-4)
    assert d["coefficients"]["elastomer.thickness"] == pytest.approx(1 / 5 ** 0.5, abs=1e-4)
    (c,) = ident["determined_combinations"]
    assert c["text"] == COMBINATION
    assert c["coefficients"]["elastomer.permittivity"] == 1
    assert c["coefficients"]["elastomer.thickness"] == pytest.approx(-2, abs=1e-4)
    pr = c["product"]
    assert pr["text"] == "elastomer.permittivity * elastomer.thickness^-2"
    assert pr["low"] <= 4.11e-11 / 1e-6 <= pr["high"] and pr["high"] / pr["low"] < 1.02

    # the same in the text report: no invented intervals, the combination named
    r = run("fit", CARBON, GREASE, "--free", "elastomer.permittivity,elastomer.thickness", "-o", out,
            *sets("elastomer.permittivity=3.5e-11", "elastomer.thickness=1.2e-3"))
    assert r.returncode == 5 and not out.exists()
    assert "NOT IDENTIFIED" in r.stdout and f"determined: {COMBINATION} = " in r.stdout
    assert "each alone is not determined" in r.stdout and "fix 1 of them" in r.stdout
    assert "fitted configuration written" not in r.stdout


def test_the_reported_case_three_moduli_and_the_permittivity(tmp_path):
    """The user's case: equilibrium.mu, branch.beta.mu and the permittivity
    enter only through their ratios, tau is determined. It printed intervals
    like [1e-62, 3e70], correlations of 1.0000 and exit 0."""
    out = tmp_path / "fitted.ini"
    r = run("fit", CARBON, GREASE, "--free", "equilibrium.mu,branch.beta.mu,branch.beta.tau,elastomer.permittivity",
            "--json", "-o", out, *sets("equilibrium.mu=20e3", "branch.beta.mu=50e3", "branch.beta.tau=300"))
    assert r.returncode == 5 and not out.exists()
    js = strict_json(r.stdout)
    p = params(js)
    assert p["branch.beta.tau"]["determination"] == "determined"
    assert p["branch.beta.tau"]["ci95"]["low"] <= 400 <= p["branch.beta.tau"]["ci95"]["high"]
    for key in ("equilibrium.mu", "branch.beta.mu", "elastomer.permittivity"):
        assert p[key]["determination"] == "combination_only" and p[key]["ci95"]["low"] is None
    (d,) = js["identifiability"]["undetermined_directions"]
    # the free direction scales the three together, 1/sqrt(3) each
    for key in ("equilibrium.mu", "branch.beta.mu", "elastomer.permittivity"):
        assert d["coefficients"][key] == pytest.approx(3 ** -0.5, abs=1e-3)
    texts = [c["text"] for c in js["identifiability"]["determined_combinations"]]
    assert texts == ["ln(equilibrium.mu) - ln(branch.beta.mu)", "ln(branch.beta.mu) - ln(elastomer.permittivity)"]


def test_near_degenerate_exits_5_and_well_posed_twin_exits_0(tmp_path):
    """A weak Maxwell branch (500 Pa) is all that separates the permittivity
    from the equilibrium modulus: the noise-free data determine both (exit 0,
    -o written); with noise 1e-3 each 95 % interval is wider than a factor e
    either way (exit 5, no -o), and about ln(mu) - ln(eps) is determined."""
    common = ["branch.beta.mu=500", "voltage.cycles=2"]
    exact = noisy_history(tmp_path, "exact", 0.0, 1, *common)
    noisy = noisy_history(tmp_path, "noisy", 1e-3, 3, *common)
    start = [*common, "equilibrium.mu=20e3"]
    out = tmp_path / "fitted.ini"
    r = run("fit", CARBON, exact, "--free", "equilibrium.mu,elastomer.permittivity", "--json", "-o", out,
            *sets(*start))
    assert r.returncode == 0, r.stderr
    js = strict_json(r.stdout)
    assert js["identified"] is True and js["identifiability"]["rank"] == 2 and out.exists()
    assert params(js)["equilibrium.mu"]["value"] == pytest.approx(24.5e3, rel=1e-4)
    out.unlink()
    r = run("fit", CARBON, noisy, "--free", "equilibrium.mu,elastomer.permittivity", "--json", "-o", out,
            *sets(*start))
    assert r.returncode == 5, r.stderr
    assert not out.exists()
    js = strict_json(r.stdout)
    assert js["converged"] is True and js["identified"] is False
    ident = js["identifiability"]
    assert ident["rank"] == 2  # not rank-deficient: too wide
    for p in js["parameters"]:
        assert p["determination"] == "poorly_determined" and p["halfwidth_g"] > ident["halfwidth_max"]
    (d,) = ident["undetermined_directions"]
    assert d["rank_deficient"] is False and d["halfwidth"] > 1
    (c,) = ident["determined_combinations"]
    assert c["text"].startswith("ln(equilibrium.mu) - ") and c["text"].endswith(" ln(elastomer.permittivity)")
    assert c["coefficients"]["elastomer.permittivity"] == pytest.approx(-1, abs=0.05)
    assert c["halfwidth"] < 0.1
    assert "not determined by the data: equilibrium.mu, elastomer.permittivity" in r.stderr


def test_interval_stays_in_the_admissible_range(tmp_path):
    """A prestretch near 1 fitted to noisy data: the 95 % interval g +- t
    sigma_g reaches below 1 (what the user saw printed); it ends at the
    admissible limit (prestretch > 1), marked in the report."""
    data = noisy_history(tmp_path, "pre", 3e-3, 4, "elastomer.prestretch=1.05", "voltage.cycles=1", every=8)
    args = ["fit", CARBON, data, "--free", "elastomer.prestretch", *sets("elastomer.prestretch=1.05",
                                                                       "voltage.cycles=1")]
    r = run(*args, "--json")
    assert r.returncode == 0, r.stderr
    p = params(strict_json(r.stdout))["elastomer.prestretch"]
    import math
    half = strict_json(r.stdout)["t_quantile"] * p["std_error"] / p["value"]
    assert p["value"] * math.exp(-half) < 1  # the unclipped end
    assert p["ci95"]["low_clipped"] is True and p["ci95"]["high_clipped"] is False
    assert 1 < p["ci95"]["low"] < 1 + 1e-9
    assert p["ci95"]["high"] == pytest.approx(p["value"] * math.exp(half), rel=1e-12)
    r = run(*args)
    assert "[1*, " in r.stdout and "admissible range" in r.stdout


def test_plot_draws_the_continuous_model(tmp_path):
    """The fitted model is a history run (64 samples per ramp, 30 cycles:
    3841 points), not a line through the 480 data times: the model's lines
    (the first series' colour, 0 114 178, drawn 2.5 wide) have thousands of
    segments. The measured points are markers in the second colour."""
    import re
    svg = tmp_path / "fit.svg"
    r = run("fit", JOINT, "--free", "equilibrium.mu", "--plot", svg, *sets("equilibrium.mu=24.5e3"))
    assert r.returncode == 0, r.stderr
    blue = "stroke-width:2.5;stroke-linecap:butt;stroke-linejoin:bevel;stroke:rgb(0%,44.705882%,69.803922%)"
    segments = sum(d.count(" L ") for style, d in re.findall(r'<path style="([^"]*)" d="([^"]*)"', svg.read_text())
                   if blue in style)
    assert segments > 3800, segments  # grease: 3840 segments; hydrogel: 29


def test_circuit_history_is_fitted_and_drawn_as_strain(tmp_path):
    """With a series resistor the history's last columns are the film voltage
    and the charge, not the areal strain: the fit recovers mu from a `run -o`
    history all the same (it compared the charge before), and the plot's model
    curve spans the measured points' height (it drew the charge, ~1e-7)."""
    import re
    circuit = ["circuit.resistance=1e6", "geometry.electrode_radius=0.01", "voltage.cycles=2"]
    h = tmp_path / "circuit.csv"
    assert run("run", CARBON, *sets(*circuit), "-o", h).returncode == 0
    svg = tmp_path / "fit.svg"
    r = run("fit", CARBON, h, "--free", "equilibrium.mu", "--json", "--plot", svg,
            *sets(*circuit, "equilibrium.mu=20e3"))
    assert r.returncode == 0, r.stderr
    assert params(strict_json(r.stdout))["equilibrium.mu"]["value"] == pytest.approx(24.5e3, rel=1e-5)
    blue = "stroke-width:2.5;stroke-linecap:butt;stroke-linejoin:bevel;stroke:rgb(0%,44.705882%,69.803922%)"
    orange = "rgb(83.529412%,36.862745%,0%)"
    ys = {"model": [], "data": []}
    for style, d in re.findall(r'<path style="([^"]*)" d="([^"]*)"', svg.read_text()):
        kind = "model" if blue in style else ("data" if orange in style else None)
        if kind:
            nums = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", d)]
            ys[kind] += nums[1::2]
    span = {k: max(v) - min(v) for k, v in ys.items()}
    assert span["model"] > 0.8 * span["data"], span


# ---- bad data ---------------------------------------------------------------------

def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


GOOD_HIST = "time,areal_strain\n1,0.01\n2,0.02\n3,0.03\n4,0.04\n5,0.05\n"

BAD_DATA = {
    # name: (file content, line in the message, words in the message)
    "missing columns": ("t,strain\n1,0.1\n2,0.2\n", 1, ["expected the columns", "found: t, strain"]),
    "missing strain": ("time,voltage\n1,0\n2,0\n", 1, ["areal_strain"]),
    "missing max_strain": ("cycle,strain\n1,0.1\n", 1, ["'cycle' and 'max_strain'"]),
    "both kinds": ("time,cycle,areal_strain,max_strain\n1,1,0.1,0.1\n", 1, ["both 'time' and 'cycle'"]),
    "non-numeric": ("time,areal_strain\n1,0.1\n2,abc\n", 3, ["'areal_strain'", "'abc' is not a number"]),
    "nan": ("time,areal_strain\n1,0.1\n2,nan\n", 3, ["not a finite number"]),
    "inf": ("time,areal_strain\n1,inf\n", 2, ["not a finite number"]),
    "empty cell": ("time,areal_strain\n1,\n", 2, ["is empty"]),
    "too many cells": ("time,areal_strain\n1,0.1,7\n", 2, ["3 cells", "2 columns"]),
    "too few cells": ("time,areal_strain\n1,0.1\n2\n", 3, ["missing 'areal_strain'"]),
    "time not increasing": ("time,areal_strain\n1,0.1\n3,0.2\n# note\n2,0.3\n", 5, ["must increase strictly",
                                                                                   "line 3"]),
    "time repeated": ("time,areal_strain\n1,0.1\n1,0.2\n", 3, ["must increase strictly"]),
    "time after the run": ("time,areal_strain\n1,0.1\n961,0.2\n", 3, ["outside the configured run", "960"]),
    "negative time": ("time,areal_strain\n-1,0.1\n", 2, ["outside the configured run"]),
    "fractional cycle": ("cycle,max_strain\n1,0.3\n2.5,0.3\n", 3, ["whole number from 1 to 30"]),
    "cycle too large": ("cycle,max_strain\n1,0.3\n31,0.3\n", 3, ["whole number from 1 to 30"]),
    "duplicate column": ("time,time,areal_strain\n1,1,0.1\n", 1, ["appears twice"]),
    "empty header name": ("time,,areal_strain\n1,1,0.1\n", 1, ["has no name"]),
    "header only": ("# made by hand\ntime,areal_strain\n", 2, ["no data rows"]),
    "voltage mismatch": ("time,voltage,areal_strain\n1,250,0.01\n2,900,0.02\n", 3,
                         ["voltage 900 V", "gives 500 V", "waveform"]),
}


@pytest.mark.parametrize("case", sorted(BAD_DATA))
def test_bad_data(tmp_path, case):
    text, line, words = BAD_DATA[case]
    data = write(tmp_path, "data.csv", text)
    r = run("fit", CARBON, data, "--free", "equilibrium.mu")
    assert r.returncode == 1, (r.stdout, r.stderr)
    assert f"{data}:{line}:" in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1


def test_no_header(tmp_path):
    for text in ["", "\n\n# only a comment\n"]:
        data = write(tmp_path, "empty.csv", text)
        r = run("fit", CARBON, data, "--free", "equilibrium.mu")
        assert r.returncode == 1 and f"{data}: no header line" in r.stderr


def test_nul_byte(tmp_path):
    data = tmp_path / "bin.csv"
    data.write_bytes(b"time,areal_strain\n1,0\x00.1\n")
    r = run("fit", CARBON, data, "--free", "equilibrium.mu")
    assert r.returncode == 1 and f"{data}:2:" in r.stderr and "NUL" in r.stderr


def test_fewer_points_than_parameters(tmp_path):
    data = write(tmp_path, "few.csv", "time,areal_strain\n1,0.1\n2,0.2\n")
    r = run("fit", CARBON, data, "--free", "equilibrium.mu,branch.beta.mu")
    assert r.returncode == 1
    assert f"{data}: 2 data points for 2 free parameters: need at least 3" in r.stderr


@pytest.mark.parametrize("key,words", [
    ("equilibrium.muu", ["unknown key", "did you mean 'mu'"]),
    ("equilibrium.model", ["not a numeric key"]),
    ("voltage.cycles", ["not a real-valued key"]),
    ("branch.gamma.tau", ["no [branch.gamma] section"]),
    ("mu", ["SECTION.KEY"]),
])
def test_bad_free_key(tmp_path, key, words):
    data = write(tmp_path, "d.csv", GOOD_HIST)
    r = run("fit", CARBON, data, "--free", key)
    assert r.returncode == 1, r.stderr
    assert f"--free {key}" in r.stderr
    for w in words:
        assert w in r.stderr, r.stderr


def test_bad_options(tmp_path):
    data = write(tmp_path, "d.csv", GOOD_HIST)
    cases = [
        (["--free", "equilibrium.mu", "--bound", "branch.beta.tau=1:2"], "not a --free parameter"),
        (["--free", "equilibrium.mu", "--bound", "equilibrium.mu=1"], "expected KEY=LO:HI"),
        (["--free", "equilibrium.mu", "--bound", "equilibrium.mu=3e4:4e4"], "inside its bounds"),
        (["--free", "equilibrium.mu", "--linear", "electrode.mu"], "not a --free parameter"),
        (["--free", "equilibrium.mu,,branch.beta.tau"], "expected KEY[,KEY...]"),
        (["--free", "equilibrium.mu", "--free", "equilibrium.mu"], "given twice"),
        (["--free", "equilibrium.mu", "--starts", "0"], "--starts 0"),
        (["--free", "equilibrium.mu", "--xtol", "abc"], "--xtol abc"),
        (["--free", "equilibrium.mu", "--plot", str(tmp_path / "x.gif")], ".png, .svg or .pdf"),
        (["--free", "equilibrium.mu", "-o", str(tmp_path / "x"), "--residuals", str(tmp_path / "x")],
         "name the same file"),
        ([], "no --free"),
    ]
    for args, words in cases:
        r = run("fit", CARBON, data, *args)
        assert r.returncode == 1, (args, r.stderr)
        assert words in r.stderr, (args, r.stderr)
    r = run("fit", CARBON, "--free", "equilibrium.mu")
    assert r.returncode == 1 and "no data" in r.stderr
    r = run("fit", CARBON, tmp_path / "absent.csv", "--free", "equilibrium.mu")
    assert r.returncode == 2 and "absent.csv" in r.stderr
    r = run("fit", CARBON, data, "--free", "equilibrium.mu", "-o", data)
    assert r.returncode == 1


def dataset_config(tmp_path, extra):
    (tmp_path / "d.csv").write_text(GOOD_HIST)
    text = preset(CARBON) + extra
    p = tmp_path / "c.ini"
    p.write_text(text)
    return p, len(preset(CARBON).splitlines())


@pytest.mark.parametrize("extra,offset,words", [
    ("[dataset.a]\nelectrode.thickness = 0\n", 1, ["[dataset.a]", "no 'file = DATA.csv'"]),
    ("[dataset.a]\nfile = d.csv\nelectrode.thicknes = 0\n", 3, ["did you mean 'thickness'"]),
    ("[dataset.a]\nfile = d.csv\nthickness = 0\n", 3, ["'file = DATA.csv' or an override"]),
    ("[dataset.a]\nfile = d.csv\nelectrode.thickness = thin\n", 3, ["expected a number"]),
    ("[dataset.a]\nfile = d.csv\nequilibrium.mu = 3e4\n", 3, ["is a --free parameter"]),
    ("[dataset.a]\nfile = d.csv\nelectrode.thickness = -1\n", 3, ["electrode.thickness"]),
    ("[dataset.a b]\nfile = d.csv\n", 1, ["dataset name"]),
    ("[dataset.a]\nfile = d.csv\nfile = d.csv\n", 3, ["duplicate key"]),
])
def test_bad_dataset_section(tmp_path, extra, offset, words):
    cfg, n = dataset_config(tmp_path, extra)
    r = run("fit", cfg, "--free", "equilibrium.mu")
    assert r.returncode == 1, r.stderr
    assert f"{cfg}:{n + offset}:" in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr


def test_misspelt_dataset_file_names_the_ini_line(tmp_path):
    cfg, n = dataset_config(tmp_path, "[dataset.a]\nfile = d.cvs\n")
    r = run("fit", cfg, "--free", "equilibrium.mu")
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{cfg}:{n + 2}: [dataset.a] file: cannot read '{tmp_path / 'd.cvs'}'"), r.stderr


def test_data_units_are_converted(tmp_path):
    """A history in ms and % is the same data as one in s and fractions."""
    base = write(tmp_path, "s.csv", "time,areal_strain\n16,0.30\n48,0.31\n80,0.32\n")
    ms = write(tmp_path, "ms.csv", "time (ms),areal_strain [%]\n16000,30\n48000,31\n80000,32\n")
    out = []
    for data in (base, ms):
        r = run("fit", CARBON, data, "--free", "equilibrium.mu", "--max-iter", "2", "--json")
        assert r.returncode in (0, 4), r.stderr
        js = strict_json(r.stdout)
        out.append((js["rms"], [p["value"] for p in js["parameters"]]))
    assert out[0] == out[1]


def test_dataset_file_relative_to_config(tmp_path):
    cfg, _ = dataset_config(tmp_path, "[dataset.a]\nfile = d.csv\nvoltage.cycles = 1\n")
    r = run("fit", cfg, "--free", "equilibrium.mu", "--json", cwd="/")
    # the data are made up: what matters is that the file was found and read
    assert r.returncode in (0, 4, 5), r.stderr
    js = strict_json(r.stdout)
    assert js["datasets"][0]["file"] == str(tmp_path / "d.csv")
    assert js["datasets"][0]["overrides"] == {"voltage.cycles": "1"}


def test_run_refuses_dataset_sections():
    # [dataset.*] belongs to `fit`; `run` keeps refusing unknown sections
    r = run("run", JOINT)
    assert r.returncode == 1 and "dataset.grease" in r.stderr
