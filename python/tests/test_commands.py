"""Every command of the binding against the CLI on the same input, to the
last bit: fit (`fit --json`), sweep (its CSV, written with the shortest
digits that read back exactly), stability (`stability -o`), run's radial
profiles (`run --profiles`, 17 digits); sweep threads; Config edits and
INI writing; errors with file and line; progress callbacks and the GIL.
Run with Debian's /usr/bin/python3 (numpy, pytest)."""
import csv
import json
import math
import os
import re
import subprocess
import threading
import time

import numpy as np
import pytest

import viscodea
from conftest import HYDROGEL, PULL_IN, ini_text

CLI = os.environ.get("VISCODEA_BIN", "")
EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", "")
needs_cli = pytest.mark.skipif(not CLI or not os.path.exists(CLI), reason="the CLI is not built")


def example(*name):
    path = os.path.join(EXAMPLES, *name)
    assert os.path.exists(path), "VISCODEA_EXAMPLES must point at the source tree's examples/"
    return path


def cli(*args, expect=(0,)):
    out = subprocess.run([CLI] + [str(a) for a in args], capture_output=True, text=True)
    assert out.returncode in expect, out.stderr
    return out


def number(cell):
    """A CSV cell as the binding has it: empty is None."""
    return None if cell == "" else float(cell)


# ---- fit ---------------------------------------------------------------------


@needs_cli
@pytest.mark.parametrize("free, options, expect", [
    # determined
    (["equilibrium.mu", "branch.beta.tau"], {}, 0),
    # electrode.mu has no effect on the grease data: an undetermined direction
    (["equilibrium.mu", "electrode.mu"], {}, 5),
    # the same, electrode.mu in linear space
    (["equilibrium.mu", "electrode.mu"], {"linear": ["electrode.mu"]}, 0),
    # only eps / H^2 is determined: a combination with its product form
    (["elastomer.permittivity", "elastomer.thickness"], {}, 5),
    # bounds, two starts, a seed
    (["equilibrium.mu", "branch.beta.mu"], {"bounds": {"branch.beta.mu": (1e4, None)}, "starts": 2, "seed": 3}, 0),
])
def test_fit_equals_cli_json(free, options, expect):
    path = example("fit", "joint.ini")
    args = ["fit", path, "--free", ",".join(free), "--json"]
    for key in options.get("linear", []):
        args += ["--linear", key]
    for key, (lo, hi) in options.get("bounds", {}).items():
        args += ["--bound", "%s=%s:%s" % (key, "" if lo is None else repr(lo), "" if hi is None else repr(hi))]
    if "starts" in options:
        args += ["--starts", options["starts"], "--seed", options["seed"]]
    want = json.loads(cli(*args, expect=(expect,)).stdout)
    got = viscodea.fit(path, free=free, **options)
    assert got.to_dict() == want
    assert got.identified == (expect == 0) and got.converged
    # the JSON has every double to the last bit: compare the numbers themselves too
    assert got.rms == want["rms"] and np.array_equal(got.correlation, np.array(want["correlation"], dtype=float),
                                                     equal_nan=True)
    assert isinstance(got.correlation, np.ndarray) and got.correlation.shape == (len(free), len(free))
    assert list(got.values) == free and all(got.values[k] == p.value for k, p in zip(free, got.parameters))


def test_fit_jobs_give_the_same_result():
    """jobs = 2 (the library's threads for the Jacobian's simulations) gives
    the fit of jobs = 1, every number to the last bit; jobs is checked."""
    free = ["equilibrium.mu", "branch.beta.mu", "branch.beta.tau", "electrode.mu"]
    path = example("fit", "joint.ini")
    one = viscodea.fit(path, free=free, jobs=1)
    two = viscodea.fit(path, free=free, jobs=2)
    assert one.converged and one.evaluations > 20 and one.iterations >= 3
    assert repr(two.to_dict()) == repr(one.to_dict())
    assert all(np.array_equal(two.models[d][2], one.models[d][2]) for d in one.models)
    for bad in (0, 10 ** 6):
        with pytest.raises(viscodea.ViscodeaError) as e:
            viscodea.fit(path, free=free, jobs=bad)
        assert "jobs = %d" % bad in e.value.message and "1 to 4096" in e.value.message
    for bad in (1.5, True, "2"):
        with pytest.raises(viscodea.ViscodeaError) as e:
            viscodea.fit(path, free=free, jobs=bad)
        assert "jobs" in e.value.message


@needs_cli
def test_fit_of_data_files_equals_cli(tmp_path):
    """Files given as data: a dataset each with the configuration as it
    is, named after the file, as the CLI's positional DATA.csv."""
    text = open(example("fit", "joint.ini")).read().split("[dataset.grease]")[0]
    cfg = tmp_path / "grease.ini"
    cfg.write_text(text)
    data = example("fit", "grease.csv")
    want = json.loads(cli("fit", cfg, data, "--free", "equilibrium.mu,branch.beta.mu", "--json").stdout)
    got = viscodea.fit(str(cfg), data=[data], free=["equilibrium.mu", "branch.beta.mu"])
    assert got.to_dict() == want
    assert got.datasets[0].name == "grease" and got.datasets[0].file == data
    x, measured, fitted = got.models["grease"]
    assert len(x) == len(measured) == len(fitted) == got.points
    assert math.isclose(math.sqrt(np.mean((fitted - measured) ** 2)), got.rms, rel_tol=1e-12)
    # the fitted configuration runs, and its keys are the fitted values
    assert got.config_fitted.number("equilibrium.mu") == got.values["equilibrium.mu"]


@needs_cli
def test_fit_of_data_by_name_equals_cli(tmp_path):
    """data={name: file}: the datasets named by the keys; otherwise the
    fit of the CLI's positional DATA.csv, bit for bit; a name taken by a
    [dataset.NAME] section, or a value that is not a path, is refused."""
    text = open(example("fit", "joint.ini")).read().split("[dataset.grease]")[0]
    cfg = tmp_path / "grease.ini"
    cfg.write_text(text)
    data = example("fit", "grease.csv")
    free = ["equilibrium.mu", "branch.beta.mu"]
    want = json.loads(cli("fit", cfg, data, "--free", ",".join(free), "--json").stdout)
    got = viscodea.fit(str(cfg), data={"slow ramp": data}, free=free)
    assert [d.name for d in got.datasets] == ["slow ramp"] and list(got.models) == ["slow ramp"]
    d = got.to_dict()
    assert d["datasets"][0]["name"] == "slow ramp"
    d["datasets"][0]["name"] = "grease"
    assert d == want
    with pytest.raises(viscodea.ViscodeaError, match=r"dataset 'grease' is also a \[dataset.grease\] section"):
        viscodea.fit(example("fit", "joint.ini"), data={"grease": data}, free=free)
    with pytest.raises(viscodea.ViscodeaError, match="expected {name: file}"):
        viscodea.fit(str(cfg), data={"a": 3}, free=free)


def test_fit_progress_and_stop():
    seen = []
    viscodea.fit(example("fit", "joint.ini"), free=["equilibrium.mu"], progress=seen.append)
    assert seen and seen[-1].start == 1 and set(seen[-1]["values"]) == {"equilibrium.mu"}
    assert all(b.iteration >= a.iteration for a, b in zip(seen, seen[1:]))
    # the library returns the fit as far as it went, saying why it stopped
    stopped = viscodea.fit(example("fit", "joint.ini"), free=["equilibrium.mu"], progress=lambda p: True)
    assert not stopped.converged and "stopped by the progress callback" in stopped.reason

    class Mine(Exception):
        pass

    def boom(p):
        raise Mine()

    with pytest.raises(Mine):
        viscodea.fit(example("fit", "joint.ini"), free=["equilibrium.mu"], progress=boom)


@needs_cli
@pytest.mark.parametrize("text, line", [
    ("time,areal_strain\n0,0\n2,0.1\n1,0.2\n", 4),               # not increasing
    ("time,areal_strain\n0,0\n2000,0.1\n", 3),                    # after the run (30 cycles of 32 s)
    ("time,areal_strain,voltage\n0,0,0\n16,0.2,1000\n", 3),       # the waveform gives 4 kV at 16 s
    ("cycle,max_strain\n1,0.3\n2.5,0.31\n", 3),                   # not a whole cycle
])
def test_fit_data_checks_name_file_and_line_as_the_cli(tmp_path, text, line):
    """The checks of the points are the library's (vsc_fit_table_points):
    the same message, file and line from Python as from the CLI."""
    bad = tmp_path / "bad.csv"
    bad.write_text(text)
    cfg = example("paper-hydrogel.ini")
    with pytest.raises(viscodea.ConfigError) as e:
        viscodea.fit(cfg, data=[bad], free=["equilibrium.mu"])
    assert (e.value.file, e.value.line) == (str(bad), line)
    err = cli("fit", cfg, bad, "--free", "equilibrium.mu", expect=(1,)).stderr
    assert err.strip() == str(e.value)


def test_fit_data_errors_name_file_and_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time,areal_strain\n1,0.1\n2,zero\n")
    cfg = viscodea.Config(example("paper-hydrogel.ini"))
    with pytest.raises(viscodea.InputFormatError) as e:
        viscodea.fit(cfg, data=[bad], free=["equilibrium.mu"])
    assert (e.value.file, e.value.line) == (str(bad), 3)
    assert str(e.value).startswith("%s:3: " % bad)
    with pytest.raises(viscodea.InputFileError) as e:
        viscodea.fit(cfg, data=[tmp_path / "absent.csv"], free=["equilibrium.mu"])
    assert isinstance(e.value, OSError)
    with pytest.raises(viscodea.ConfigError, match="no starting value|not a free"):
        viscodea.fit(cfg, data=[bad], free=["equilibrium.mu"], bounds={"branch.beta.tau": (1, 2)})


# ---- sweep -------------------------------------------------------------------


def sweep_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@needs_cli
@pytest.mark.parametrize("energy,stability", [(False, False), (True, False), (False, True)])
def test_sweep_equals_cli_csv(tmp_path, energy, stability):
    path = example("paper-hydrogel.ini")
    out = tmp_path / "sweep.csv"
    args = ["sweep", path, "--vary", "voltage.peak=2000,3000", "--vary", "voltage.ramp=250:1000:3",
            "--set", "voltage.cycles=3", "-o", out] + (["--energy"] if energy else []) + (["--stability"] if stability else [])
    cli(*args)
    want = sweep_rows(out)
    got = viscodea.sweep(path, vary={"voltage.peak": [2000, 3000], "voltage.ramp": "250:1000:3"},
                         set={"voltage.cycles": 3}, energy=energy, stability=stability)
    sc = viscodea._core.schema()
    column = {f.name: f.column for f in sc.group("sweep").fields}
    assert len(got) == len(want) == 6
    assert [column.get(k, k) for k in got.keys] == list(want[0].keys())
    for py, row in zip(got, want):
        for key in got.keys:
            cell = row[column.get(key, key)]
            if key in ("status", "error", "voltage.peak", "voltage.ramp"):
                assert py[key] == cell, key
            else:
                assert py[key] == number(cell), key
    cols = got.columns()
    assert cols["first_max_strain"].dtype == float and cols["case"].tolist() == [1, 2, 3, 4, 5, 6]


def test_sweep_threads_equal_one_thread():
    """jobs = 2 (the library's threads) gives the rows of jobs = 1 bit for bit."""
    cfg = viscodea.Config(example("paper-hydrogel.ini"), set={"voltage.cycles": 4})
    vary = {"branch.beta.tau": [100, 200, 400, 800], "voltage.ramp": [250, 500]}
    one = viscodea.sweep(cfg, vary=vary, jobs=1, energy=True)
    two = viscodea.sweep(cfg, vary=vary, jobs=2, energy=True)
    assert one.to_list() == two.to_list() and len(one) == 8
    assert all(r.status == "ok" for r in one)


def test_sweep_releases_the_gil_and_reports_progress():
    cfg = viscodea.Config(example("paper-hydrogel.ini"), set={"voltage.cycles": 30})
    ticks = []
    running = threading.Event()

    def count():
        running.wait()
        while running.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    running.set()
    try:
        t0 = time.perf_counter()
        rows = viscodea.sweep(cfg, vary={"branch.beta.tau": "100:900:1200"}, jobs=1)
        t1 = time.perf_counter()
    finally:
        running.clear()
        t.join()
    # The other thread ran while the library worked: a call holding the GIL
    # would leave it no tick between the call's first and last few ms.
    inside = [x for x in ticks if t0 + 0.02 < x < t1 - 0.02]
    assert len(rows) == 1200 and t1 - t0 > 0.1, "the sweep is too short to tell"
    assert len(inside) >= 10, (len(inside), t1 - t0)
    vary = {"branch.beta.tau": list(range(100, 900, 50))}
    seen = []
    viscodea.sweep(cfg, vary=vary, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(k, 16) for k in range(1, 17)]
    with pytest.raises(viscodea.StoppedError):
        viscodea.sweep(cfg, vary=vary, progress=lambda done, total: done >= 3)


def test_sweep_refuses_a_bad_key():
    with pytest.raises(viscodea.UnknownKeyError) as e:
        viscodea.sweep(example("paper-hydrogel.ini"), vary={"voltage.peek": [1, 2]})
    assert e.value.key == "voltage.peek" and "did you mean 'peak'" in str(e.value)


# ---- stability ---------------------------------------------------------------

@needs_cli
@pytest.mark.parametrize("which", ["hydrogel", "pull-in"])
def test_stability_equals_cli(tmp_path, which):
    path = tmp_path / "s.ini"
    path.write_text(ini_text(HYDROGEL if which == "hydrogel" else PULL_IN))
    out = tmp_path / "curves.csv"
    text = cli("stability", path, "--points", 60, "-o", out).stdout
    got = viscodea.stability(str(path), points=60)
    want = sweep_rows(out)
    sc = viscodea._core.schema()
    column = {f.name: f.column for f in sc.group("stability_point").fields}
    assert len(got.points) == len(want) == 60
    for py, row in zip(got.points, want):
        assert {k: py[k] for k in py} == {k: number(row[column[k]]) for k in py}
    # the curves: the report prints them with 6 digits
    for mode, label in (("instantaneous", "instantaneous"), ("relaxed", "fully relaxed")):
        c = got.curves[mode]
        m = re.search(r"^%s[^:]*: critical voltage (\S+) V" % label, text, re.M)
        assert c.exists == (m is not None) == (which == "pull-in")
        if m:
            assert "%.6g" % c.critical_voltage == m.group(1)
            # the fold is the highest voltage of the curve: no grid point above it
            grid = got.points.columns()["voltage_" + mode]
            assert np.nanmax(grid) <= c.critical_voltage * (1 + 1e-12)


# ---- run: radial profiles ----------------------------------------------------


@needs_cli
def test_profiles_equal_cli(tmp_path):
    cfg = dict(HYDROGEL, geometry={"shape": "circular", "electrode_radius": 0.01, "ring_radius": 0.03,
                                   "elements": 8})
    cfg["voltage"] = dict(cfg["voltage"], cycles=1)
    path = tmp_path / "c.ini"
    path.write_text(ini_text(cfg))
    out = tmp_path / "profiles.csv"
    want_json = json.loads(cli("run", path, "--json", "--profiles", out).stdout)
    got = viscodea.run(str(path), history=False, profiles=True)
    assert got.to_dict() == {k: v for k, v in want_json.items() if k != "parameters"}
    rows = sweep_rows(out)
    sc = viscodea._core.schema()
    assert len(list(rows[0])[4:]) == len(got.profiles[0].columns) == 8
    k = 0
    assert len(got.profiles) == 2
    for p in got.profiles:
        n = len(p.columns["R"])
        for i in range(n):
            row = rows[k + i]
            assert int(row["cycle"]) == p.cycle and row["at"] == p.at and float(row["time_s"]) == p.time
            for col in list(row)[4:]:  # the CSV's radial columns, named by the schema
                assert float(row[col]) == p.columns[sc.key("profile_column", col)][i], (col, i)
        k += n
    assert k == len(rows)


# ---- Config ------------------------------------------------------------------


def test_config_edit_write_and_read_back(tmp_path):
    src = example("paper-hydrogel.ini")
    cfg = viscodea.Config(src)
    cfg["branch.beta.tau"] = 150.0
    cfg["voltage.cycles"] = 3
    assert cfg["branch.beta.tau"] == "150" and cfg.number("branch.beta.tau") == 150.0
    out = tmp_path / "edited.ini"
    cfg.write(out)
    text = out.read_text()
    original = open(src).read()
    # the library's writer: only the edited lines change, comments kept
    changed = [(a, b) for a, b in zip(original.splitlines(), text.splitlines()) if a != b]
    assert len(original.splitlines()) == len(text.splitlines()) and len(changed) == 2
    assert all(b.strip().startswith(("tau = 150.0", "cycles = 3")) for _, b in changed)
    a = viscodea.run(cfg, history=False).to_dict()
    assert a == viscodea.run(str(out), history=False).to_dict()
    assert a == viscodea.run(src, set={"branch.beta.tau": 150.0, "voltage.cycles": 3}, history=False).to_dict()
    # the original Config is not changed by a command's set=
    viscodea.run(cfg, set={"voltage.cycles": 1}, history=False)
    assert cfg["voltage.cycles"] == "3"


def test_config_from_dict_writes_an_ini_that_reads_back(tmp_path, hydrogel):
    cfg = viscodea.Config(hydrogel)
    cfg["voltage.peak"] = 3500
    out = tmp_path / "d.ini"
    cfg.write(out)
    again = viscodea.Config(out)
    assert again.to_dict() == cfg.to_dict()
    assert viscodea.run(again, history=False).to_dict() == viscodea.run(cfg, history=False).to_dict()


def test_config_edits_are_checked_with_the_libraries_messages(hydrogel_ini):
    cfg = viscodea.Config(hydrogel_ini)
    with pytest.raises(viscodea.UnknownKeyError) as e:
        cfg["branch.beta.taux"] = 1
    assert e.value.key == "branch.beta.taux" and "did you mean 'tau'" in str(e.value)
    with pytest.raises(viscodea.ConfigError) as e:
        cfg["elastomer.thickness"] = "thin"
    assert "expected a number" in str(e.value) and isinstance(e.value, ValueError)
    with pytest.raises(viscodea.UnknownSectionError):
        cfg["elastomers.thickness"] = 1
    assert cfg["branch.beta.tau"] == "400"  # a refused edit changes nothing
    with pytest.raises(viscodea.ConfigError) as e:
        cfg["elastomer.thickness"] = -1.0  # out of its range
    assert str(e.value).startswith("set elastomer.thickness: ") and "must be > 0" in str(e.value)
    # what only the whole configuration can tell is checked when it is used, naming the edit
    # (lambda_p = 3: I1 - 3 at rest is 15.01, above jlim = 15)
    cfg["equilibrium.jlim"] = 15
    with pytest.raises(viscodea.ConfigError) as e:
        viscodea.run(cfg)
    assert e.value.key == "equilibrium.jlim" and str(e.value).startswith("set equilibrium.jlim: ")


@needs_cli
def test_error_in_a_file_names_its_line_as_the_cli_does(tmp_path, hydrogel):
    text = ini_text(hydrogel).replace("jlim = 110", "jlim = 15")
    path = tmp_path / "e.ini"
    path.write_text(text)
    line = 1 + text.split("\n").index("jlim = 15   ; a comment")
    for command in (viscodea.run, viscodea.stability):
        with pytest.raises(viscodea.ConfigError) as e:
            command(str(path))
        assert (e.value.file, e.value.line, e.value.key) == (str(path), line, "equilibrium.jlim")
    err = cli("run", path, expect=(1,)).stderr
    assert str(e.value) in err


def test_error_classes_follow_the_status():
    for name, cls in [("VSC_EUNKNOWN_KEY", viscodea.UnknownKeyError), ("VSC_EFORMAT", viscodea.InputFormatError),
                      ("VSC_EIO", viscodea.InputFileError), ("VSC_ENOCONV", viscodea.NoConvergenceError),
                      ("VSC_ESTOPPED", viscodea.StoppedError), ("VSC_ENOMEM", viscodea.OutOfMemoryError)]:
        assert viscodea.errors.for_status(name) is cls and issubclass(cls, viscodea.ViscodeaError)


def test_command_table():
    assert set(viscodea.COMMANDS) == {"run", "fit", "sweep", "stability", "response", "paper"}
    sc = viscodea._core.schema()
    # every command with result groups in the schema has its function
    assert {g.command for g in sc.groups.values() if g.command} <= set(viscodea.COMMANDS)


def test_frames_where_pandas_is_installed():
    res = viscodea.run(example("paper-hydrogel.ini"), history=False, set={"voltage.cycles": 2})
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            res.frame()
        return
    df = res.frame()
    assert list(df["max_strain"]) == [c.max_strain for c in res.cycles]


def test_schema_names_come_from_the_library():
    """The field flags and value types are the library's tables
    (vsc_schema_flag, vsc_schema_value_type): every field's type and flags
    are among them, and a name the library does not have is an error that
    says the versions differ, not a silent default."""
    sc = viscodea._core.schema()
    assert set(sc.types) == {"real", "count", "bool", "enum", "status", "text", "terms"}
    assert len(set(sc.types.values())) == len(sc.types)
    every_flag = 0
    for v in sc.flags.values():
        every_flag |= v
    for g in sc.groups.values():
        for f in g.fields:
            assert f.type in sc.types.values(), (g.name, f.name)
            assert f.flags & ~every_flag == 0, (g.name, f.name)
    with pytest.raises(viscodea.ViscodeaError, match="versions differ"):
        sc.type("complex")
    with pytest.raises(viscodea.ViscodeaError, match="versions differ"):
        sc.flag("no-such-flag")
