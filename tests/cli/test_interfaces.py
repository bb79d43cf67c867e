"""The messages and interfaces a new user meets (issue 16): a --set without
'=', --unset, stability --json, stability on a circular membrane, a fit
configuration given to run."""

import re

import pytest

from cli_helpers import CARBON, EXAMPLES, HYDROGEL, run, sets, strict_json


def test_set_without_equals_says_what_was_meant():
    proc = run("run", HYDROGEL, "--set", "voltage.peak", "3000")
    assert proc.returncode == 1 and proc.stdout == ""
    assert "did you mean '--set voltage.peak=3000'?" in proc.stderr, proc.stderr
    proc = run("sweep", HYDROGEL, "--vary", "voltage.peak", "1000,2000")
    assert proc.returncode == 1 and "--vary voltage.peak=1000,2000" in proc.stderr


def test_unset_drops_a_section_as_if_it_were_not_in_the_file(tmp_path):
    """--unset branch.beta gives the elastomer without its Maxwell branch:
    the same cycles, bit for bit, as the file with those lines deleted."""
    text = HYDROGEL.read_text()
    start = text.index("[branch.beta]")
    end = text.index("\n[", start + 1)
    cut = tmp_path / "no-branch.ini"
    cut.write_text(text[:start] + text[end + 1:])
    a = strict_json(run("run", HYDROGEL, "--unset", "branch.beta", *sets("voltage.cycles=3"), "--json").stdout)
    b = strict_json(run("run", cut, *sets("voltage.cycles=3"), "--json").stdout)
    assert "branch.beta" not in a["parameters"] and a["cycles"] == b["cycles"]
    # a key: the file's value dropped, so a required one is missing, at its section's line
    proc = run("run", HYDROGEL, "--unset", "elastomer.thickness")
    assert proc.returncode == 1 and "missing required key elastomer.thickness" in proc.stderr
    proc = run("run", HYDROGEL, "--unset", "branch.gamma")
    assert proc.returncode == 1
    assert "--unset branch.gamma: " in proc.stderr and "branch.beta" in proc.stderr


def test_run_on_a_fit_configuration_says_how():
    joint = EXAMPLES / "fit" / "joint.ini"
    proc = run("run", joint)
    assert proc.returncode == 1
    assert "--unset dataset." in proc.stderr and "vsc_" not in proc.stderr, proc.stderr
    names = re.findall(r"^\[(dataset\.[^\]]+)\]", joint.read_text(), re.M)
    unsets = [w for n in names for w in ("--unset", n)]
    proc = run("run", joint, *unsets, *sets("voltage.cycles=1"))
    assert proc.returncode == 0, proc.stderr


def test_stability_json_matches_the_text():
    args = ["stability", CARBON, *sets("elastomer.prestretch=1.5")]
    doc = strict_json(run(*args, "--json").stdout)
    text = run(*args).stdout
    assert [c["mode"] for c in doc["curves"]] == ["instantaneous", "relaxed"]
    assert doc["peak_voltage"] == doc["parameters"]["voltage"]["peak"]
    shown = [float(v) for v in re.findall(r"critical voltage ([0-9.e+]+) V", text)]
    assert len(shown) == 2
    for c, v in zip(doc["curves"], shown):
        assert c["exists"] and c["critical_voltage"] == pytest.approx(v, rel=1e-5)
        assert c["critical_strain"] == pytest.approx((c["critical_stretch"] / 1.5) ** 2 - 1, rel=1e-12)
    # no pull-in: null critical values, the stiffening limit
    doc = strict_json(run("stability", HYDROGEL, "--json").stdout)
    assert all(not c["exists"] and c["critical_voltage"] is None and c["stretch_limit"] > 3
               for c in doc["curves"])


def test_stability_on_a_circular_membrane_names_no_c_function():
    proc = run("stability", HYDROGEL, *sets("geometry.shape=circular", "geometry.electrode_radius=0.01",
                                            "geometry.ring_radius=0.03"))
    assert proc.returncode == 1
    assert "--set geometry.shape=circular" in proc.stderr and "viscodea run" in proc.stderr
    assert "vsc_" not in proc.stderr, proc.stderr
