"""The binding against `viscodea run --json`: the same numbers to the last
digit (the CLI prints every double in a form that reads back exactly, and
its CSV history with %.17g), the same library messages."""
import json
import os
import subprocess

import numpy as np
import pytest

import viscodea

CLI = os.environ.get("VISCODEA_BIN", "")
EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", "")

pytestmark = pytest.mark.skipif(
    not CLI or not os.path.exists(CLI), reason="the CLI is not built (VISCODEA_BUILD_CLI=OFF)"
)


def example(name):
    path = os.path.join(EXAMPLES, name)
    assert os.path.exists(path), "VISCODEA_EXAMPLES must point at the source tree's examples/"
    return path


def cli_run(path, sets=(), history=None, expect_rc=(0,)):
    cmd = [CLI, "run", path, "--json"]
    for dotted, value in sets:
        cmd += ["--set", "%s=%s" % (dotted, value)]
    if history:
        cmd += ["-o", history]
    out = subprocess.run(cmd, capture_output=True, text=True)
    assert out.returncode in expect_rc, out.stderr
    return json.loads(out.stdout)


def without_parameters(d):
    return {k: v for k, v in d.items() if k != "parameters"}


def test_hydrogel_with_override_equals_cli():
    path = example("paper-hydrogel.ini")
    cli = cli_run(path, [("branch.beta.tau", "150.0")])
    # The CLI records a history only with -o: so does this run.
    py = viscodea.run(path, set={"branch.beta.tau": 150.0}, history=False)
    assert py.to_dict() == without_parameters(cli)
    # Key by key, so that a difference would be named.
    assert py.cycles == cli["cycles"]
    for key in ("first_max_strain", "steady_max_strain", "shift", "instability"):
        assert getattr(py, key) == cli[key], key
    assert len(py.cycles) == cli["parameters"]["voltage"]["cycles"] == 30


def test_carbon_grease_with_history_equals_cli(tmp_path):
    path = example("paper-carbon-grease.ini")
    csv = tmp_path / "history.csv"
    cli = cli_run(path, history=str(csv))
    py = viscodea.run(path, history=True)
    assert py.to_dict() == without_parameters(cli)
    with open(csv) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    h = py.history()
    rename = {"time_s": "time", "voltage_V": "voltage"}
    assert sorted(rename.get(n, n) for n in names) == sorted(h)
    for j, n in enumerate(names):
        assert np.array_equal(h[rename.get(n, n)], data[:, j]), n


def test_instability_equals_cli():
    path = example("paper-hydrogel.ini")
    sets = [("elastomer.prestretch", "1.5"), ("equilibrium.model", "neo-hookean"),
            ("branch.beta.model", "neo-hookean"), ("electrode.thickness", "0"), ("voltage.peak", "12000")]
    cli = cli_run(path, sets, expect_rc=(3,))
    py = viscodea.run(path, set=dict(sets), history=False)
    assert cli["status"] == "instability" and cli["instability"] is not None
    assert py.to_dict() == without_parameters(cli)


def test_bad_key_same_message_as_cli():
    path = example("paper-hydrogel.ini")
    out = subprocess.run([CLI, "run", path, "--set", "branch.beta.taux=150"], capture_output=True, text=True)
    assert out.returncode == 1
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(path, set={"branch.beta.taux": 150})
    library_message = e.value.message.split(": ", 1)[1]  # after "set branch.beta.taux"
    assert "did you mean 'tau'" in library_message
    assert library_message in out.stderr


# Every spring law in one configuration: an Ogden equilibrium spring, an
# Arruda-Boyce branch with a relaxation time, a Mooney-Rivlin branch with a
# viscosity, a Yeoh hydrogel, the relative permittivity.
LAWS = {
    "elastomer": {"thickness": 1e-3, "prestretch": 3, "relative_permittivity": 4.64},
    "equilibrium": {"model": "ogden", "mu1": 20.825e3, "alpha1": 1.3, "mu2": 3.626e3, "alpha2": -2},
    "branch.beta": {"model": "arruda-boyce", "mu": 39.2e3, "lambda_lock": 5.99, "tau": 400},
    "branch.fast": {"model": "mooney-rivlin", "c10": 4e3, "c01": 1e3, "viscosity": 1e5},
    "electrode": {"thickness": 0.5e-3, "model": "yeoh", "c10": 300, "c20": -1, "c30": 1},
    "voltage": {"peak": 3000, "ramp": 250, "cycles": 3},
}


def test_spring_laws_equal_cli(tmp_path):
    """A configuration of the new laws, as a dict through the binding and
    as a file through the CLI: the same numbers to the last digit."""
    from conftest import ini_text

    path = tmp_path / "laws.ini"
    path.write_text(ini_text(LAWS))
    cli = cli_run(str(path))
    assert cli["parameters"]["equilibrium"] == LAWS["equilibrium"] | {"model": "ogden"}
    py = viscodea.run_config(LAWS, history=False)
    assert py.to_dict() == without_parameters(cli)
    assert py.first_max_strain > 0.02 and py.steady_max_strain > py.first_max_strain
    assert viscodea.read_ini(str(path))["branch.fast"]["viscosity"] == "100000.0"
    # an Ogden term varied from Python as sweep --vary would
    stiffer = viscodea.run_config(LAWS, set={"equilibrium.mu2": 6e3}, history=False)
    assert stiffer.first_max_strain < py.first_max_strain


def test_key_of_another_law_refused():
    bad = {s: dict(k) for s, k in LAWS.items()}
    bad["equilibrium"]["jlim"] = 110
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(bad)
    assert e.value.key == "equilibrium.jlim"
    assert "not a key of model = ogden" in e.value.message


def trace_config(tmp_path):
    """A configuration in a subfolder whose [voltage] names a csv trace
    beside it (relative path), with units and a BOM in the trace."""
    sub = tmp_path / "sub"
    sub.mkdir()
    text = open(example("paper-hydrogel.ini")).read()
    head, _, rest = text.partition("[voltage]")
    tail = rest[rest.find("\n["):] if "\n[" in rest else ""
    ini = sub / "case.ini"
    ini.write_text(head + "[voltage]\nwaveform = csv\nfile = trace.csv   ; beside this file\nperiod = 10\n" + tail)
    (sub / "trace.csv").write_text("\ufefftime (ms),voltage_kV\r\n0,0\r\n5000,2\r\n10000,0\r\n15000,2\r\n20000,0\r\n")
    return ini


def test_relative_trace_in_a_subfolder_equals_cli(tmp_path):
    """Issue 15: the CLI and the binding resolve a relative trace the same
    way (the library does it), from a working directory that is neither
    the configuration's nor the source tree; the results agree bit for bit."""
    ini = trace_config(tmp_path)
    cwd = os.getcwd()
    os.chdir(str(tmp_path))  # not the configuration's folder
    try:
        cli = cli_run(os.path.relpath(str(ini)))
        py = viscodea.run(os.path.relpath(str(ini)), history=False)
        py_abs = viscodea.run(str(ini), history=False)
    finally:
        os.chdir(cwd)
    assert py.to_dict() == without_parameters(cli)
    assert py_abs.to_dict() == py.to_dict()
    assert len(py.cycles) == 2 and py.cycles[0]["time_of_max"] == 5.0
    # read_ini gives the resolved path: the dict runs from anywhere
    d = viscodea.read_ini(str(ini))
    assert d["voltage"]["file"] == str(tmp_path / "sub" / "trace.csv")
    assert viscodea.run_config(d, history=False).to_dict() == py.to_dict()


def test_missing_trace_is_an_io_error_naming_the_line(tmp_path):
    """A trace file that does not exist: exit 2 in the CLI, VSC_EIO in the
    binding, both naming the file and the INI line that names it."""
    ini = trace_config(tmp_path)
    (tmp_path / "sub" / "trace.csv").unlink()
    out = subprocess.run([CLI, "run", str(ini)], capture_output=True, text=True)
    line = 1 + open(str(ini)).read().split("\n").index("file = trace.csv   ; beside this file")
    assert out.returncode == 2, out.stderr
    assert out.stderr.startswith("%s:%d: [voltage] file: cannot read the voltage trace" % (ini, line)), out.stderr
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(ini))
    assert e.value.status == viscodea.STATUS["VSC_EIO"]
    assert (e.value.file, e.value.line, e.value.key) == (str(ini), line, "voltage.file")
    assert e.value.message == out.stderr.strip()


def test_finite_linear_branches_equal_the_cli(tmp_path):
    """A configuration with finite-linear branches (kind, mu, tau) through
    run_config(), run() of its file and the CLI: the same numbers, the
    history with the branches' viscous stretches."""
    config = {
        "elastomer": {"thickness": 1e-3, "prestretch": 4, "relative_permittivity": 4.8},
        "equilibrium": {"model": "arruda-boyce", "mu": 15.36e3, "lambda_lock": 5.99},
        "branch": {"b1": {"kind": "finite-linear", "mu": 26.06e3, "tau": 0.6074},
                   "beta": {"model": "neo-hookean", "mu": 10e3, "tau": 40.0},
                   "b3": {"kind": "finite-linear", "mu": 10.83e3, "tau": 61.25}},
        "electrode": {"thickness": 0},
        "voltage": {"peak": 2000, "ramp": 250, "cycles": 3},
    }
    a = viscodea.run_config(config)
    path = tmp_path / "fl.ini"
    lines = []
    for section, keys in [(s, k) for s, k in config.items() if s != "branch"] + [
            ("branch." + n, k) for n, k in config["branch"].items()]:
        lines.append("[%s]" % section)
        lines += ["%s = %s" % (k, repr(v) if isinstance(v, float) else v) for k, v in keys.items()]
    path.write_text("\n".join(lines) + "\n")
    b = viscodea.run(str(path))
    c = cli_run(str(path), history=str(tmp_path / "h.csv"))
    assert a.to_dict() == b.to_dict() == without_parameters(c)
    assert c["parameters"]["branch.b1"] == {"kind": "finite-linear", "mu": 26.06e3, "tau": 0.6074}
    h = a.history()
    assert {"xi_b1", "xi3_b1", "xi_beta", "xi_b3", "xi3_b3"} <= set(h)
    assert h["xi_b1"][0] == 4 and h["xi3_b1"][0] == 1 / 16
    data = np.genfromtxt(str(tmp_path / "h.csv"), delimiter=",", names=True)
    assert np.array_equal(data["xi3_b3"], h["xi3_b3"])
    # the modulus and time of a branch by override, a bad key by name
    d = viscodea.run_config(config, set={"branch.b1.tau": 0.3}, history=False)
    assert d.first_max_strain > a.first_max_strain
    with pytest.raises(viscodea.ViscodeaError, match="not a key of kind = finite-linear"):
        viscodea.run_config(config, set={"branch.b1.jlim": 50})


def cli_response(path, freq_args, sets=(), expect_rc=(0,)):
    cmd = [CLI, "response", path, "--json"] + list(freq_args)
    for dotted, value in sets:
        cmd += ["--set", "%s=%s" % (dotted, value)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    assert out.returncode in expect_rc, out.stderr
    return json.loads(out.stdout)


def test_response_equals_cli():
    """viscodea.response() against `viscodea response --json`: the
    loudspeaker with inertia through its resonance, every field equal."""
    path = example("loudspeaker-hydrogel.ini")
    cli = cli_response(path, ["--frequencies", "1e-3:1e4:8", "--log"])
    freq = [p["frequency"] for p in cli["frequencies"]]
    py = viscodea.response(path, freq)
    assert py.to_dict() == without_parameters(cli)
    assert py.natural_frequency == cli["natural_frequency"] and 100 < py.natural_frequency < 1000
    assert list(py.h1_phase_deg) == [p["h1_phase_deg"] for p in cli["frequencies"]]


def test_response_instability_equals_cli():
    """A neo-Hookean membrane biased past its fold: every point an
    instability with its note, no natural frequency; as the CLI has it."""
    path = example("loudspeaker-hydrogel.ini")
    sets = [("equilibrium.model", "neo-hookean"), ("branch.beta.model", "neo-hookean"),
            ("electrode.thickness", "0"), ("voltage.offset", "4000"), ("voltage.amplitude", "1500")]
    cli = cli_response(path, ["--frequencies", "10,100"], sets, expect_rc=(3,))
    py = viscodea.response(path, [10, 100], set=dict(sets))
    assert py.status == ["instability"] * 2 and py.natural_frequency is None
    assert all(n for n in py.note) and np.isnan(py.h1_amplitude).all()
    assert py.to_dict() == without_parameters(cli)


def test_response_finite_linear_with_inertia_equals_cli():
    """Wang et al.'s preset (three finite-linear branches) made a sine with
    its density: viscodea.response() against `viscodea response --json`,
    every field equal, every point ok; a run's history with inertia has the
    branches' xi3 columns and the stretch rate, as the CLI's."""
    path = example("vhb4910-wang2016.ini")
    sets = [("voltage.waveform", "sine"), ("voltage.frequency", "1"), ("inertia.density", "1000"),
            ("geometry.electrode_radius", "0.01")]
    cli = cli_response(path, ["--frequencies", "1e-3:1e2:6", "--log"], sets)
    freq = [p["frequency"] for p in cli["frequencies"]]
    py = viscodea.response(path, freq, set=dict(sets))
    assert py.to_dict() == without_parameters(cli)
    assert py.status == ["ok"] * 6 and 500 < py.natural_frequency < 2000
    h = viscodea.run(path, set=dict(sets + [("voltage.cycles", "1"), ("voltage.frequency", "20")])).history()
    assert {"xi_b1", "xi3_b1", "xi3_b3", "stretch_rate"} <= set(h)
    assert h["xi3_b2"][0] == 1 / 16 and h["stretch_rate"][0] == 0
