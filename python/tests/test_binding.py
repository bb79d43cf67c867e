"""The Python binding over libviscodea: results, configuration, errors."""
import math
import os
import re
import subprocess
import sys
import threading

import numpy as np
import pytest

import viscodea
from conftest import PULL_IN, REF_FIRST_MAX, REF_TOL, ini_text


def test_library_location():
    """The library is the one the environment designates: the installed
    prefix's (install test) or VISCODEA_LIBRARY's (build tree)."""
    lib = os.path.realpath(viscodea.library_path())
    prefix = os.environ.get("VISCODEA_EXPECT_PREFIX")
    if prefix:
        prefix = os.path.realpath(prefix)
        assert os.path.realpath(viscodea.__file__).startswith(prefix + os.sep)
        assert lib.startswith(prefix + os.sep)
        assert "VISCODEA_LIBRARY" not in os.environ
    else:
        assert lib == os.path.realpath(os.environ["VISCODEA_LIBRARY"])
    assert re.fullmatch(r"\d+\.\d+\.\d+", viscodea.version())


def test_missing_library_is_reported(tmp_path):
    """An explicit VISCODEA_LIBRARY that does not exist is an error naming
    it, not a silent fall-back to another library."""
    missing = str(tmp_path / "no-such-libviscodea.so")
    code = "import viscodea\ntry:\n    viscodea.version()\nexcept viscodea.ViscodeaError as e:\n    print(e)\n"
    env = dict(os.environ, VISCODEA_LIBRARY=missing)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert missing in out.stdout and "no such file" in out.stdout


def test_first_cycle_against_scipy(hydrogel_ini):
    """Cycle-1 maximum areal strain of both seed cases against the
    independent scipy reference."""
    res = viscodea.run(hydrogel_ini, set={"voltage.cycles": 1}, history=False, steady=False)
    assert abs(res.first_max_strain - REF_FIRST_MAX["hydrogel"]) <= REF_TOL
    res = viscodea.run(
        hydrogel_ini, set={"voltage.cycles": 1, "electrode.thickness": 0}, history=False, steady=False
    )
    assert abs(res.first_max_strain - REF_FIRST_MAX["grease"]) <= REF_TOL


def test_result_fields(hydrogel_ini):
    res = viscodea.run(hydrogel_ini)
    assert res.status == "ok" and res.instability is None
    assert [c["cycle"] for c in res.cycles] == [1, 2, 3]
    # the cycle fields of the schema (docs/output.md): max_stretch,
    # residual_stretch and end_time are new keys
    assert set(res.cycles[0]) == {"cycle", "max_strain", "time_of_max", "residual_strain", "electrical_work",
                                  "dissipation", "mechanical_work", "stored_energy_change", "resistor_heat",
                                  "film_peak_voltage", "max_stretch", "residual_stretch", "end_time"}
    assert res.first_max_strain == res.cycles[0]["max_strain"]
    assert res.last_max_strain == res.cycles[-1]["max_strain"]
    assert res.last_residual_strain == res.cycles[-1]["residual_strain"]
    assert res.steady["found"] is True
    assert res.shift == res.steady_max_strain - res.first_max_strain
    # Creep under a repeated load: maxima rise towards the limit cycle.
    maxima = [c["max_strain"] for c in res.cycles]
    assert maxima[0] < maxima[1] < maxima[2] < res.steady_max_strain
    # Triangle wave 0 -> 4 kV -> 0 at 250 V/s: period 32 s.
    assert res.period == 32.0  # renamed from period_s (docs/output.md)
    for c in res.cycles:
        assert (c["cycle"] - 1) * 32.0 < c["time_of_max"] <= c["cycle"] * 32.0
    assert res.stats["steps"] > 0


def test_history(hydrogel_ini):
    res = viscodea.run(hydrogel_ini)
    h = res.history()
    assert {"time", "voltage", "stretch", "areal_strain", "xi_beta"} <= set(h)
    t, v, lam, eps = h["time"], h["voltage"], h["stretch"], h["areal_strain"]
    assert all(isinstance(a, np.ndarray) and a.shape == t.shape for a in h.values())
    assert t[0] == 0.0 and t[-1] == pytest.approx(3 * 32.0, rel=1e-15)
    assert np.all(np.diff(t) >= 0)
    # The voltage is the triangle wave, in closed form.
    phase = np.mod(t, 32.0)
    expect = np.where(phase <= 16.0, 250.0 * phase, 4000.0 - 250.0 * (phase - 16.0))
    expect[np.isclose(t, 96.0)] = 0.0
    assert np.max(np.abs(v - expect)) <= 1e-9 * 4000.0
    # Areal strain relative to the prestretched state (docs/model.md): (lam/lp)^2 - 1.
    assert np.max(np.abs(eps - ((lam / 3.0) ** 2 - 1.0))) <= 1e-14
    # Samples lie on the continuous solution: none above a cycle's maximum.
    for c in res.cycles:
        inside = (t >= (c["cycle"] - 1) * 32.0) & (t <= c["cycle"] * 32.0)
        assert np.max(eps[inside]) <= c["max_strain"] * (1 + 1e-12)
        assert np.max(eps[inside]) >= c["max_strain"] - 1e-4
    # history() hands out copies: changing one leaves the result intact.
    h["time"][:] = -1.0
    assert res.history()["time"][0] == 0.0


def test_no_history():
    res = viscodea.run_config(
        {"elastomer": {"thickness": 1e-3, "prestretch": 3, "permittivity": 4.11e-11},
         "equilibrium": {"mu": 24.5e3, "jlim": 110},
         "branch.beta": {"mu": 40e3, "jlim": 55, "tau": 400},
         "electrode": {"thickness": 0, "mu": 0.6e3, "jlim": 500},
         "voltage": {"peak": 4000, "ramp": 250, "cycles": 1}},
        history=False, steady=False)
    assert res.steady["found"] is False and res.steady_max_strain is None and res.shift is None
    with pytest.raises(viscodea.ViscodeaError, match="history=False"):
        res.history()


def test_run_config_equals_run(hydrogel, hydrogel_ini):
    a = viscodea.run(hydrogel_ini)
    b = viscodea.run_config(hydrogel)
    assert a.to_dict() == b.to_dict()
    for k, v in a.history().items():
        assert np.array_equal(v, b.history()[k])
    # {"branch": {"beta": {...}}} is the same as {"branch.beta": {...}}.
    nested = dict(hydrogel)
    nested["branch"] = {"beta": nested.pop("branch.beta")}
    assert viscodea.run_config(nested, history=False).to_dict() == viscodea.run_config(
        hydrogel, history=False).to_dict()


def test_set_equals_edited_file(hydrogel, hydrogel_ini, tmp_path):
    """set={"branch.beta.tau": 150.0} is the file with tau = 150."""
    edited = dict(hydrogel)
    edited["branch.beta"] = dict(edited["branch.beta"], tau=150)
    path = tmp_path / "tau150.ini"
    path.write_text(ini_text(edited))
    a = viscodea.run(hydrogel_ini, set={"branch.beta.tau": 150.0}, history=False)
    b = viscodea.run(str(path), history=False)
    c = viscodea.run(hydrogel_ini, history=False)
    assert a.to_dict() == b.to_dict()
    # ...and it changes the result: the branch relaxes faster, the membrane
    # is softer over a cycle, the first maximum is larger.
    assert a.first_max_strain > c.first_max_strain


def test_floats_reach_the_library_exactly(hydrogel):
    """A float is passed in its shortest round-trip form: 0.1 + 0.2 is
    0.30000000000000004, not 0.3."""
    base = dict(hydrogel, voltage=dict(hydrogel["voltage"], cycles=1))
    x = 400.0 * (1 + 2.0 ** -50)
    a = viscodea.run_config(base, set={"branch.beta.tau": x}, history=False, steady=False)
    b = viscodea.run_config(base, set={"branch.beta.tau": repr(x)}, history=False, steady=False)
    c = viscodea.run_config(base, set={"branch.beta.tau": "%.12g" % x}, history=False, steady=False)
    assert a.to_dict() == b.to_dict()
    assert "%.12g" % x == "400"  # c is tau = 400 exactly, a differs from it in the last bits
    assert c.first_max_strain == viscodea.run_config(base, history=False, steady=False).first_max_strain


def test_bad_key_in_set_raises_with_its_name(hydrogel_ini):
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(hydrogel_ini, set={"branch.beta.taux": 150.0})
    assert e.value.key == "branch.beta.taux"
    assert e.value.status == viscodea.STATUS["VSC_EUNKNOWN_KEY"]
    assert "taux" in str(e.value) and "did you mean 'tau'" in e.value.message


def test_bad_key_in_file_names_file_line_and_key(hydrogel, tmp_path):
    path = tmp_path / "bad.ini"
    text = ini_text(hydrogel).replace("permittivity =", "permitivity =")
    path.write_text(text)
    line = 1 + text.split("\n").index(next(l for l in text.split("\n") if l.startswith("permitivity")))
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path))
    assert e.value.key == "elastomer.permitivity"
    assert str(e.value).startswith("%s:%d: [elastomer] permitivity: unknown key" % (path, line))
    assert "did you mean 'permittivity'" in str(e.value)


def test_bad_value_and_range(hydrogel):
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(hydrogel, set={"elastomer.thickness": "thin"})
    assert e.value.key == "elastomer.thickness" and e.value.status == viscodea.STATUS["VSC_EINVAL"]
    assert "expected a number" in e.value.message
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(hydrogel, set={"elastomer.thickness": -1e-3})
    assert e.value.key == "elastomer.thickness" and e.value.status == viscodea.STATUS["VSC_EINVAL"]
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(hydrogel, set={"voltage.cycles": True})
    assert e.value.key == "voltage.cycles"
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(hydrogel, set={"tau": 1})
    assert "SECTION.KEY" in e.value.message


def test_missing_key(hydrogel):
    del hydrogel["elastomer"]["permittivity"]
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(hydrogel)
    assert e.value.status == viscodea.STATUS["VSC_EMISSING"]
    assert e.value.key == "elastomer.permittivity"


@pytest.mark.parametrize(
    "text, message",
    [
        ("thickness = 1\n", r":1: thickness: key outside any section"),
        ("[elastomer]\nthickness = 1\nthickness = 2\n", r":3: \[elastomer\] thickness: duplicate key, already set on line 2"),
        ("[elastomer\n", r":1: a section header needs a closing"),
        ("[elastomers]\n", r":1: \[elastomers\]: unknown section"),
        ("[elastomer]\njust words\n", r":2: expected '\[section\]' or 'key = value'"),
    ],
)
def test_ini_syntax_errors(tmp_path, text, message):
    path = tmp_path / "syntax.ini"
    path.write_text(text)
    with pytest.raises(viscodea.ViscodeaError, match=re.escape(str(path)) + message):
        viscodea.run(str(path))


def test_unreadable_file(tmp_path):
    with pytest.raises(viscodea.ViscodeaError, match="cannot read configuration") as e:
        viscodea.run(str(tmp_path / "absent.ini"))
    assert e.value.status == viscodea.STATUS["VSC_EIO"]


def test_errors_carry_status_file_and_line(hydrogel, tmp_path):
    """Error identity is the status (never the text); file and line are
    fields of the error."""
    path = tmp_path / "e.ini"
    path.write_text("[elastomer]\nthickness = 1e-3\n[datset.x]\n")
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path))
    assert e.value.status == viscodea.STATUS["VSC_EUNKNOWN_SECTION"]
    assert (e.value.file, e.value.line) == (str(path), 3)
    assert "did you mean 'dataset.x'" in e.value.message
    path.write_text("[elastomer]\nthickness: 1e-3\n")
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path))
    assert e.value.status == viscodea.STATUS["VSC_EFORMAT"] and e.value.line == 2
    # a validation error points at the line that set the key
    # (lambda_p = 3: I1 - 3 at rest is 15.01, above jlim = 15)
    text = ini_text(hydrogel).replace("jlim = 110", "jlim = 15")
    path.write_text(text)
    line = 1 + text.split("\n").index("jlim = 15   ; a comment")
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path))
    assert (e.value.status, e.value.key, e.value.line) == (viscodea.STATUS["VSC_EINVAL"], "equilibrium.jlim", line)
    assert e.value.message.startswith("%s:%d: [equilibrium] jlim: " % (path, line))
    # ... or at the override
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path), set={"equilibrium.jlim": 14.5})
    assert e.value.message.startswith("set equilibrium.jlim: ") and e.value.line == 0


def test_fit_config_hint(hydrogel, tmp_path):
    """A fit's configuration run as a simulation: a hint, not a guess."""
    path = tmp_path / "fit.ini"
    path.write_text(ini_text(hydrogel) + "\n[dataset.a]\nfile = a.csv\n")
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run(str(path))
    assert e.value.status == viscodea.STATUS["VSC_EUNKNOWN_SECTION"] and "viscodea fit" in e.value.message


def test_empty_section_in_a_dict(hydrogel):
    """{"branch.slow": {}} declares a branch that lacks its keys, as an
    empty [branch.slow] does in a file; an unknown one is refused."""
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(dict(hydrogel, **{"branch.slow": {}}))
    assert e.value.status == viscodea.STATUS["VSC_EMISSING"] and e.value.key == "branch.slow.mu"
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.run_config(dict(hydrogel, elastomers={}))
    assert e.value.status == viscodea.STATUS["VSC_EUNKNOWN_SECTION"]


def test_ini_comments_and_blanks(hydrogel, tmp_path):
    """Comments after a blank, indented lines and '#' comments are read as
    the CLI reads them; a ';' not after a blank is part of the value."""
    plain = tmp_path / "plain.ini"
    plain.write_text(ini_text(hydrogel, comments=False))
    fancy = tmp_path / "fancy.ini"
    fancy.write_text("\ufeff# header\n" + ini_text(hydrogel).replace("\n", "\n   ").replace("= ", "=\t")
                     + "\n  ; trailing comment\n")
    assert viscodea.run(str(plain), history=False).to_dict() == viscodea.run(str(fancy), history=False).to_dict()
    bad = tmp_path / "semicolon.ini"
    bad.write_text(ini_text(hydrogel, comments=False).replace("tau = 400", "tau = 400;s"))
    with pytest.raises(viscodea.ViscodeaError, match="400;s"):
        viscodea.run(str(bad))


def test_read_ini_round_trip(hydrogel_ini):
    cfg = viscodea.read_ini(hydrogel_ini)
    assert cfg["branch.beta"]["tau"] == "400"
    assert viscodea.run_config(cfg, history=False).to_dict() == viscodea.run(hydrogel_ini, history=False).to_dict()


def test_instability():
    """Neo-Hookean springs at a low prestretch pull in: the run stops at
    the fold with a result, not an exception."""
    res = viscodea.run_config(PULL_IN)
    assert res.status == "instability"
    inst = res.instability
    # every field of the schema's instability (radius_m, deformed_radius_m
    # renamed radius, deformed_radius; direction null for a pull-in)
    assert set(inst) == {"time", "voltage", "stretch", "cycle", "strain", "kind", "radius", "deformed_radius",
                         "direction"}
    # the homogeneous model folds (pull-in) and has no radius
    assert inst["kind"] == "pull-in" and inst["radius"] is None and inst["deformed_radius"] is None
    assert inst["direction"] is None
    assert inst["cycle"] == 1 and res.cycles == []
    assert res.first_max_strain is None and res.shift is None
    # On the rising ramp of cycle 1: V = 250 V/s * t, below the peak.
    assert inst["voltage"] == pytest.approx(250.0 * inst["time"], rel=1e-12)
    assert 0 < inst["voltage"] < 12000
    assert inst["strain"] == pytest.approx((inst["stretch"] / 1.5) ** 2 - 1, rel=1e-12)
    # The history ends at the fold.
    assert res.history()["time"][-1] == pytest.approx(inst["time"], rel=1e-12)


def test_threads(hydrogel):
    """The library is reentrant and ctypes releases the GIL: runs in threads
    give the serial results to the last bit."""
    cases = [dict(hydrogel, electrode=dict(hydrogel["electrode"], thickness=h)) for h in (0.5e-3, 0.0, 0.25e-3)]
    serial = [viscodea.run_config(c, history=False).to_dict() for c in cases]
    out = [None] * len(cases)

    def work(i):
        out[i] = viscodea.run_config(cases[i], history=False).to_dict()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == serial
    assert len({s["first_max_strain"] for s in serial}) == 3


def test_plot_example(tmp_path):
    """examples/python/plot_history.py draws the strain history."""
    script = os.path.join(os.environ["VISCODEA_EXAMPLES"], "python", "plot_history.py")
    png = tmp_path / "strain.png"
    ini = os.path.join(os.environ["VISCODEA_EXAMPLES"], "paper-hydrogel.ini")
    out = subprocess.run([sys.executable, script, ini, "-o", str(png)], capture_output=True, text=True,
                         cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    first = float(re.search(r"as configured\s+first max (\S+) %", out.stdout).group(1)) / 100
    assert abs(first - REF_FIRST_MAX["hydrogel"]) <= REF_TOL + 5e-7  # printed to 4 decimals of a percent


def test_layout_mismatch_is_detected():
    """The binding reads result fields at the offsets the library reports;
    a field the library lacks, or of another type, is an error, not garbage."""
    lib = viscodea._lib()
    with pytest.raises(viscodea.ViscodeaError, match="versions differ"):
        lib.field("vsc_cycle", "no_such_field", viscodea._DOUBLE)
    with pytest.raises(viscodea.ViscodeaError, match="versions differ"):
        lib.field("vsc_cycle", "max_strain", viscodea._INT)
    with pytest.raises(viscodea.ViscodeaError, match="does not describe"):
        lib.size("vsc_result")


def _sine(config, **voltage):
    out = {s: dict(k) for s, k in config.items()}
    out["voltage"] = dict({"waveform": "sine", "frequency": 1, "cycles": 1}, **voltage)
    return out


def test_response_without_inertia_is_the_loss_spectrum(hydrogel):
    """Without [inertia]: no natural frequency; the heat per cycle of the
    Maxwell branch (tau = 400 s) peaks near f tau ~ 1 and equals the
    electrical work per cycle on every limit cycle, whose multipliers are
    inside the unit circle."""
    f = np.logspace(-4, 0, 9)
    r = viscodea.response_config(_sine(hydrogel, offset=2000, amplitude=200), f)
    assert r.natural_frequency is None and len(r) == 9
    assert r.status == ["ok"] * 9
    assert isinstance(r.h1_amplitude, np.ndarray) and r.h1_amplitude.dtype == np.float64
    assert np.array_equal(r.frequency, f)
    assert not r.inertial.any()
    peak = int(np.argmax(r.heat_per_cycle))
    assert 0 < peak < 8 and 0.1 <= f[peak] * 400 <= 10
    assert np.all(np.abs(r.heat_per_cycle - r.electrical_work_per_cycle) <= 1e-5 * r.heat_per_cycle)
    assert np.all(r.floquet_max < 1)
    assert np.all(r.strain_max >= r.strain_mean) and np.all(r.strain_mean >= r.strain_min)
    assert np.allclose(r.strain_amplitude, (r.strain_max - r.strain_min) / 2, rtol=1e-12, atol=0)
    assert all(len(m) >= 1 and np.max(np.abs(m)) == pytest.approx(fm, rel=1e-12)
               for m, fm in zip(r.multipliers, r.floquet_max))


def test_response_threads_give_the_same_numbers(hydrogel):
    c = _sine(hydrogel, offset=2000, amplitude=200)
    a = viscodea.response_config(c, [1e-3, 1e-1], jobs=1)
    b = viscodea.response_config(c, [1e-3, 1e-1], jobs=2)
    assert a.to_dict() == b.to_dict()


def test_response_errors(hydrogel, hydrogel_ini):
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.response(hydrogel_ini, [1.0])  # a triangle
    assert e.value.key == "voltage.waveform" and "sine" in e.value.message
    c = _sine(hydrogel, offset=2000, amplitude=200)
    for bad in ([], [0.0], [1.0, -2.0], [math.nan], "ten"):
        with pytest.raises(viscodea.ViscodeaError):
            viscodea.response_config(c, bad)
    with pytest.raises(viscodea.ViscodeaError):
        viscodea.response_config(c, [1.0], qs_ratio=0)
    with pytest.raises(viscodea.ViscodeaError):
        viscodea.response_config(c, [1.0], jobs=0)
    with pytest.raises(viscodea.ViscodeaError) as e:
        viscodea.response_config(c, [1.0], set={"voltage.peak": 100})  # both forms of a sine
    assert "not both" in e.value.message
