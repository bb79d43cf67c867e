"""`viscodea sweep` and `viscodea stability` from the command line.

The sweep's rows are checked against separate `viscodea run --json` runs
of the same values (an independent path: --set, one process per case);
thread counts against each other byte for byte; the stability curves
against the closed form of the force balance (1') written out here in
numpy."""

import csv
import io
import itertools
import math

import numpy as np
import pytest

from cli_helpers import CARBON, HYDROGEL, run, sets, strict_json

METRICS = ["first_max_strain", "last_max_strain", "steady_max_strain", "steady_residual_strain", "shift"]
VARY = ["--vary", "elastomer.prestretch=0.5,2,3", "--vary", "voltage.peak=4000,7000", "--vary",
        "voltage.ramp=250:1000:2", "--energy"]  # --energy: the runs `viscodea run` makes, to the last bit
ENERGY = ["electrical_work", "dissipation", "mechanical_work", "stored_energy_change", "resistor_heat"]


def read_csv(text):
    return list(csv.DictReader(io.StringIO(text)))


def num(field):
    return float(field) if field != "" else None


@pytest.fixture(scope="module")
def sweep_j1(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "sweep.csv"
    proc = run("sweep", CARBON, *VARY, "-j", "1", "-o", out)
    assert proc.returncode == 0, proc.stderr
    return out.read_text(), proc.stderr


def test_rows_equal_single_runs(sweep_j1):
    text, _ = sweep_j1
    rows = read_csv(text)
    combos = list(itertools.product(["0.5", "2", "3"], ["4000", "7000"], ["250", "1000"]))
    assert len(rows) == len(combos) == 12
    for i, (row, (lp, peak, ramp)) in enumerate(zip(rows, combos)):
        assert row["case"] == str(i + 1)
        assert (row["elastomer.prestretch"], row["voltage.peak"], row["voltage.ramp"]) == (lp, peak, ramp)
        proc = run("run", CARBON, "--json", *sets(f"elastomer.prestretch={lp}", f"voltage.peak={peak}",
                                                  f"voltage.ramp={ramp}"))
        if lp == "0.5":
            # an impossible case: run refuses it; the sweep records why and goes on
            assert proc.returncode == 1
            assert row["status"] == "error"
            assert "prestretch" in row["error"] and "> 1" in row["error"]
            assert all(row[k] == "" for k in METRICS)
            continue
        assert proc.returncode in (0, 3), proc.stderr
        doc = strict_json(proc.stdout)
        assert row["status"] == doc["status"]
        assert row["error"] == ""
        for k in METRICS:
            assert num(row[k]) == doc[k], (i, k)  # exact: both print round-trip digits
        last = doc["cycles"][-1]
        for k in ENERGY:
            assert num(row[f"last_{k}_J_per_m3"]) == last[k], (i, k)
        inst = doc["instability"]
        if inst is None:
            assert row["instability_time_s"] == row["instability_voltage_V"] == row["instability_cycle"] == ""
        else:
            assert num(row["instability_time_s"]) == inst["time"]
            assert num(row["instability_voltage_V"]) == inst["voltage"]
            assert int(row["instability_cycle"]) == inst["cycle"]
    # the set covers the three outcomes
    assert {r["status"] for r in rows} == {"ok", "instability", "error"}


def test_without_energy_accounting(sweep_j1):
    """Without --energy the cases run without the energy integrals (faster):
    no energy columns, the same outcomes, and, for the runs without an
    instability, strains that agree with the energy-accounting runs to the
    accuracy verified at the default tolerances (1e-6 in strain,
    tests/test_convergence.c), not bit for bit. (The maximum strain of the
    cycle that ends at a fold is ill-conditioned, the stretch having an
    infinite slope in the voltage there: it is not compared.) Bit-for-bit
    equality with the library's runs without energy accounting is in
    tests/cli/test_sweep_spec.c."""
    text, _ = sweep_j1
    proc = run("sweep", CARBON, *[a for a in VARY if a != "--energy"], "-j", "2")
    assert proc.returncode == 0, proc.stderr
    plain, full = read_csv(proc.stdout), read_csv(text)
    assert not any(k.startswith("last_") and k.endswith("J_per_m3") for k in plain[0])
    assert [r["status"] for r in plain] == [r["status"] for r in full]
    assert [r["instability_cycle"] for r in plain] == [r["instability_cycle"] for r in full]
    n_ok = 0
    for a, b in zip(plain, full):
        if b["status"] != "ok":
            continue
        n_ok += 1
        for k in METRICS:
            assert abs(num(a[k]) - num(b[k])) <= 1e-6, k
    assert n_ok == 6


def test_summary_on_stderr(sweep_j1):
    _, err = sweep_j1
    assert "12 cases" in err and "4 failed" in err


@pytest.mark.parametrize("extra", [["-j", "2"], ["-j", "3"], ["-j", "1", "--chunk", "1"],
                                   ["-j", "2", "--chunk", "5"], ["-j", "3", "--chunk", "7"]])
def test_threads_and_chunks_do_not_change_output(sweep_j1, tmp_path, extra):
    text, _ = sweep_j1
    out = tmp_path / "out.csv"
    proc = run("sweep", CARBON, *VARY, *extra, "-o", out)
    assert proc.returncode == 0, proc.stderr
    assert out.read_text() == text


def test_stdout_when_no_output_file(sweep_j1):
    text, _ = sweep_j1
    proc = run("sweep", CARBON, *VARY, "-j", "2")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == text


@pytest.mark.parametrize("args, words", [
    (["--vary", "elastomer.prestretsh=2,3"], ["prestretsh", "did you mean"]),
    (["--vary", "voltage.peak=1000:2000"], ["start:stop:count"]),
    (["--vary", "voltage.cycles=1.5"], ["whole number"]),
    (["--vary", "branch.alpha.tau=1,2"], ["branch.alpha"]),
    ([], ["nothing to vary"]),
    (["--vary", "voltage.peak=1,2", "-j", "0"], ["-j 0"]),
    (["--vary", "voltage.peak=1,2", "--chunk", "0"], ["--chunk 0"]),
])
def test_usage_errors(args, words):
    proc = run("sweep", HYDROGEL, *args)
    assert proc.returncode == 1
    assert proc.stdout == ""
    for w in words:
        assert w in proc.stderr, proc.stderr


def test_bad_fixed_key_is_a_config_error(tmp_path):
    # a bad value of a key that is not varied would fail every case
    proc = run("sweep", HYDROGEL, "--set", "elastomer.thickness=-1", "--vary", "voltage.peak=1,2")
    assert proc.returncode == 1
    assert "thickness" in proc.stderr


# ---- stability ----------------------------------------------------------------

def gent(mu, jlim, a):
    return mu * (a**2 - a**-4) / (1.0 - (2 * a**2 + a**-4 - 3) / jlim)


def closed_form(lam, p, relaxed):
    """(1') solved for V: carbon-grease preset values, read from the INI."""
    lp, h0, eps = p["lp"], p["h0"], p["eps"]
    a = gent(p["mu_a"], p["j_a"], lam) - gent(p["mu_a"], p["j_a"], lp) * lam / lp
    if not relaxed:
        a = a + gent(p["mu_b"], p["j_b"], lam / lp)
    return np.sqrt(a * h0**2 / (eps * lam**4))


def carbon_params(lp):
    import configparser
    cp = configparser.ConfigParser(inline_comment_prefixes=(";", "#"), comment_prefixes=(";", "#"))
    cp.read(CARBON)
    branch = [s for s in cp.sections() if s.startswith("branch.")][0]
    assert float(cp["electrode"].get("thickness", "0")) == 0.0
    return dict(lp=lp, h0=float(cp["elastomer"]["thickness"]), eps=float(cp["elastomer"]["permittivity"]),
                mu_a=float(cp["equilibrium"]["mu"]), j_a=float(cp["equilibrium"]["jlim"]),
                mu_b=float(cp[branch]["mu"]), j_b=float(cp[branch]["jlim"]))


def test_stability_curves_match_closed_form(tmp_path):
    out = tmp_path / "st.csv"
    png = tmp_path / "st.png"
    proc = run("stability", CARBON, "--set", "elastomer.prestretch=2", "-o", out, "--plot", png, "--points", "500")
    assert proc.returncode == 0, proc.stderr
    rows = read_csv(out.read_text())
    assert len(rows) == 500
    p = carbon_params(2.0)
    lam = np.array([float(r["stretch"]) for r in rows])
    assert lam[0] == 2.0 and np.all(np.diff(lam) > 0)
    for relaxed, col in ((False, "voltage_instantaneous_V"), (True, "voltage_relaxed_V")):
        v = np.array([float(r[col]) for r in rows])
        ref = closed_form(lam, p, relaxed)
        assert np.allclose(v[1:], ref[1:], rtol=1e-11, atol=0)
        # the printed critical voltage is the first maximum of the closed form
        fine = np.linspace(2.0, 5.0, 300001)
        vf = closed_form(fine, p, relaxed)
        k = np.argmax(np.diff(vf) < 0)
        word = "relaxed" if relaxed else "instantaneous"
        line = [s for s in proc.stdout.splitlines() if s.startswith(word) or (relaxed and s.startswith("fully"))][0]
        vc = float(line.split("critical voltage ")[1].split(" V")[0])
        assert math.isclose(vc, vf[k], rel_tol=1e-5)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_stability_no_pull_in():
    proc = run("stability", HYDROGEL)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("no pull-in") == 2
    assert "strain-stiffening limit" in proc.stdout


def test_stability_bad_plot_name(tmp_path):
    proc = run("stability", HYDROGEL, "--plot", tmp_path / "x.gif")
    assert proc.returncode == 1
    assert ".png, .svg or .pdf" in proc.stderr
    assert not (tmp_path / "x.gif").exists()


@pytest.mark.parametrize("command, options", [
    ("sweep", ["--vary", "--set", "-j", "--threads", "--energy", "--chunk", "-o", "--output", "mpirun"]),
    ("stability", ["--set", "-o", "--output", "--plot", "--points"]),
    ("fit", ["--free", "--starts", "-j", "--threads", "--json"]),
])
def test_help_and_docs_cover_options(command, options):
    from cli_helpers import DOCS
    proc = run("help", command)
    assert proc.returncode == 0
    listing = run("--help").stdout
    assert f"  {command} " in listing
    man = (DOCS / "viscodea.1").read_text().replace("\\-", "-")
    md = (DOCS / "cli.md").read_text() + (DOCS / f"{command}.md").read_text()
    for opt in options:
        assert opt in proc.stdout, opt
        assert opt in md, opt
        if opt != "mpirun":
            assert opt in man, opt


def test_trace_file_beside_the_ini(tmp_path):
    """A relative [voltage] file in the INI names the file beside it, for
    sweep as for run, whatever the working directory."""
    d = tmp_path / "study"
    d.mkdir()
    (d / "trace.csv").write_text("time,voltage\n0,0\n8,2000\n16,0\n24,3000\n32,0\n")
    text = CARBON.read_text().replace("waveform = triangle", "waveform = csv\nfile = trace.csv\nperiod = 16")
    ini = d / "traced.ini"
    ini.write_text(text)
    proc = run("sweep", ini, "--vary", "branch.beta.tau=100,400", "--energy", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = read_csv(proc.stdout)
    assert [r["status"] for r in rows] == ["ok", "ok"]
    for row, tau in zip(rows, ["100", "400"]):
        doc = strict_json(run("run", ini, "--json", *sets(f"branch.beta.tau={tau}"), cwd=tmp_path).stdout)
        for k in METRICS:
            assert num(row[k]) == doc[k], k


def test_stability_columns_are_the_stability_commands():
    """sweep --stability: each case's critical voltages and strains, equal to
    `viscodea stability --json` for that case; empty without a pull-in; the
    columns absent without the flag."""
    import csv as _csv
    import io
    from cli_helpers import CARBON, run as _run, sets as _sets, strict_json as _json
    args = ["sweep", CARBON, "--vary", "elastomer.prestretch=1.5,2,3", *_sets("voltage.cycles=1")]
    rows = list(_csv.DictReader(io.StringIO(_run(*args, "--stability").stdout)))
    assert len(rows) == 3
    for r in rows:
        doc = _json(_run("stability", CARBON, *_sets(f"elastomer.prestretch={r['elastomer.prestretch']}"),
                         "--json").stdout)
        for c in doc["curves"]:
            v, e = r[f"{c['mode']}_critical_voltage_V"], r[f"{c['mode']}_critical_strain"]
            if c["exists"]:
                assert float(v) == c["critical_voltage"] and float(e) == c["critical_strain"]
            else:
                assert v == "" and e == ""
    plain = _run(*args).stdout.splitlines()[0]
    assert "critical" not in plain
