"""Every class of bad input: exit status 1 (2 for an unreadable file), one
message naming the file, the line and the key, and nothing written."""

import pytest

from cli_helpers import (CARBON, HYDROGEL, delete_line, insert_after, key_line, preset, replace_line,
                         replace_value, run, section_line, sets)

BASE = preset(HYDROGEL)


def value(section, key, new, *expect):
    """A case that sets [section] key = new."""
    def make():
        text, line = replace_value(BASE, section, key, new)
        return text, line, [f"[{section}] {key}", *expect]
    return make


def unknown_section():
    n = section_line(BASE, "elastomer")
    return replace_line(BASE, n, "[elastomr]"), n, ["[elastomr]", "did you mean 'elastomer'"]


def unknown_key():
    n = key_line(BASE, "elastomer", "thickness")
    return (replace_line(BASE, n, "thicknes = 1e-3"), n,
            ["[elastomer] thicknes", "did you mean 'thickness'"])


def missing_key():
    # The message points at the section the key belongs in.
    text = delete_line(BASE, key_line(BASE, "elastomer", "permittivity"))
    return text, section_line(text, "elastomer"), ["permittivity", "missing"]


def missing_branch_key():
    text = delete_line(BASE, key_line(BASE, "branch.beta", "tau"))
    return text, section_line(text, "branch.beta"), ["[branch.beta] tau", "missing"]


def duplicate_key():
    first = key_line(BASE, "elastomer", "prestretch")
    text = insert_after(BASE, first, "prestretch = 4")
    return text, first + 1, ["[elastomer] prestretch", "duplicate", f"line {first}"]


def syntax_error():
    n = key_line(BASE, "elastomer", "prestretch")
    return insert_after(BASE, n, "this line has no equals sign"), n + 1, ["this line has no equals sign"]


def unclosed_section():
    n = section_line(BASE, "voltage")
    return replace_line(BASE, n, "[voltage"), n, ["']'"]


def key_before_section():
    return "peak = 4000\n" + BASE, 1, ["peak", "outside any section"]


def empty_branch():
    # An empty [branch.NAME] declares a branch that lacks its keys; it must
    # not be dropped silently.
    text = BASE + "[branch.gamma]\n"
    return text, len(text.splitlines()), ["[branch.gamma] mu", "missing"]


def misspelt_named_section():
    # [datset.x]: did-you-mean for a section with a name too
    text = BASE + "[datset.grease]\nfile = g.csv\n"
    return text, len(BASE.splitlines()) + 1, ["[datset.grease]", "did you mean 'dataset.grease'"]


def fit_dataset_in_run():
    # `run` on a fit's configuration: a hint, not "unknown section" alone
    text = BASE + "[dataset.grease]\nfile = g.csv\n"
    return text, len(BASE.splitlines()) + 1, ["[dataset.grease]", "viscodea fit", "fit -o"]


def colon_separator():
    # the grammar is '=': "key: value" (which libinih took) is refused at its line
    n = key_line(BASE, "elastomer", "thickness")
    return replace_line(BASE, n, "thickness: 1e-3"), n, ["expected '[section]' or 'key = value'"]


def not_utf8():
    n = key_line(BASE, "elastomer", "thickness")
    return replace_line(BASE, n, "thickness = 1e-3 ; \udcff"), n, ["not UTF-8 text"]


CASES = {
    "misspelt_named_section": misspelt_named_section,
    "fit_dataset_in_run": fit_dataset_in_run,
    "colon_separator": colon_separator,
    "not_utf8": not_utf8,
    "unknown_section": unknown_section,
    "unknown_key": unknown_key,
    "missing_key": missing_key,
    "missing_branch_key": missing_branch_key,
    "duplicate_key": duplicate_key,
    "syntax_error": syntax_error,
    "unclosed_section": unclosed_section,
    "key_before_section": key_before_section,
    "empty_branch": empty_branch,
    "not_a_number": value("elastomer", "thickness", "1mm", "expected a number"),
    "nan": value("equilibrium", "mu", "nan", "finite"),
    "inf": value("voltage", "peak", "inf", "finite"),
    "minus_inf": value("voltage", "ramp", "-inf", "finite"),
    "overflow": value("elastomer", "permittivity", "1e999", "finite"),
    "thickness_zero": value("elastomer", "thickness", "0", "> 0"),
    "thickness_negative": value("elastomer", "thickness", "-1e-3", "> 0"),
    "electrode_thickness_negative": value("electrode", "thickness", "-1e-3", ">= 0"),
    "mu_zero": value("equilibrium", "mu", "0", "> 0"),
    "branch_mu_negative": value("branch.beta", "mu", "-40e3", "> 0"),
    "electrode_mu_zero": value("electrode", "mu", "0", "> 0"),
    "tau_zero": value("branch.beta", "tau", "0", "> 0"),
    # lambda_p = 3: I1 - 3 at rest = 2*9 + 1/81 - 3 = 15.0123
    "jlim_below_prestretch_invariant": value("equilibrium", "jlim", "15", "15.01"),
    "prestretch_one": value("elastomer", "prestretch", "1", "> 1"),
    "prestretch_below_one": value("elastomer", "prestretch", "0.9", "> 1"),
    "cycles_zero": value("voltage", "cycles", "0", "cycles"),
    "cycles_negative": value("voltage", "cycles", "-2", "cycles"),
    "cycles_fraction": value("voltage", "cycles", "2.5", "whole number"),
    "ramp_zero": value("voltage", "ramp", "0", "> 0"),
    "ramp_negative": value("voltage", "ramp", "-250", "> 0"),
    "peak_negative": value("voltage", "peak", "-1", ">= 0"),
    "bad_model": value("equilibrium", "model", "gnet", "gent"),
    "bad_waveform": value("voltage", "waveform", "sawtooth", "triangle"),
}


def assert_failed_cleanly(proc, out_dir, code=1):
    assert proc.returncode == code, proc.stderr
    assert proc.stdout == "", "nothing may be printed to stdout on failure"
    assert not (out_dir / "history.csv").exists(), "an output was written despite the failure"
    assert (out_dir / "cycles.csv").read_text() == "old\n", "an existing output was touched"
    assert len(proc.stderr.strip().splitlines()) == 1, f"expected one message:\n{proc.stderr}"


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_config_file(tmp_path, case):
    text, line, expect = CASES[case]()
    cfg = tmp_path / f"{case}.ini"
    cfg.write_bytes(text.encode("utf-8", "surrogateescape"))
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", cfg, "-o", tmp_path / "history.csv", "--cycles-csv", tmp_path / "cycles.csv", "--json")
    assert_failed_cleanly(proc, tmp_path)
    assert f"{cfg}:{line}:" in proc.stderr, f"file and line {line} not named:\n{proc.stderr}"
    for s in expect:
        assert s in proc.stderr, f"{s!r} not in:\n{proc.stderr}"


def test_missing_section_names_file_and_key(tmp_path):
    lines = BASE.splitlines()
    start = section_line(BASE, "voltage") - 1
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("[")), len(lines))
    cfg = tmp_path / "nosection.ini"
    cfg.write_text("\n".join(lines[:start] + lines[end:]) + "\n")
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", cfg, "-o", tmp_path / "history.csv", "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path)
    assert str(cfg) in proc.stderr and "voltage" in proc.stderr and "missing" in proc.stderr, proc.stderr
    assert "no [voltage] section" in proc.stderr, proc.stderr


def test_empty_file(tmp_path):
    cfg = tmp_path / "empty.ini"
    cfg.write_text("")
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", cfg, "-o", tmp_path / "history.csv", "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path)
    assert str(cfg) in proc.stderr and "elastomer.thickness" in proc.stderr, proc.stderr


# --set: syntax errors, values the library refuses at once, and values
# that only validation refuses: all must name the argument.
SET_CASES = {
    "no_equals": ("voltage.peak", "SECTION.KEY=VALUE"),
    "no_dot": ("peak=3", "SECTION.KEY"),
    "empty_key": ("=3", "SECTION.KEY"),
    "empty_section": (".peak=3", "SECTION.KEY"),
    "trailing_dot": ("voltage.=3", "SECTION.KEY"),
    "unknown_key": ("voltage.peek=3", "did you mean 'peak'"),
    "unknown_section": ("voltag.peak=3", "did you mean 'voltage'"),
    "not_a_number": ("voltage.peak=lots", "expected a number"),
    "nan": ("voltage.peak=nan", "finite"),
    "cycles_zero": ("voltage.cycles=0", "cycles"),
    "thickness_negative": ("elastomer.thickness=-1", "> 0"),
    "prestretch_one": ("elastomer.prestretch=1", "> 1"),
}


@pytest.mark.parametrize("case", sorted(SET_CASES))
def test_bad_set(tmp_path, case):
    arg, expect = SET_CASES[case]
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", HYDROGEL, *sets(arg), "-o", tmp_path / "history.csv", "--cycles-csv",
               tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path)
    assert f"--set {arg}:" in proc.stderr, proc.stderr
    assert expect in proc.stderr, proc.stderr


def test_set_makes_a_file_value_invalid_points_at_the_file_line(tmp_path):
    """Validation blames the value that is out of range: here the file's
    jlim, made too small by a --set prestretch."""
    cfg = tmp_path / "c.ini"
    cfg.write_text(BASE)
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", cfg, *sets("elastomer.prestretch=3.2", "equilibrium.jlim=17"), "-o",
               tmp_path / "history.csv", "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path)
    assert "--set equilibrium.jlim=17:" in proc.stderr, proc.stderr
    # lambda_p = 8: I1 - 3 at rest = 2*64 + 8^-4 - 3 = 125 > the file's jlim 110
    proc = run("run", cfg, *sets("elastomer.prestretch=8"), "-o", tmp_path / "history.csv", "--cycles-csv",
               tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path)
    line = key_line(BASE, "equilibrium", "jlim")
    assert f"{cfg}:{line}: [equilibrium] jlim" in proc.stderr, proc.stderr


def test_bad_usage():
    for args in (["run"], ["run", HYDROGEL, "--jsn"], ["run", HYDROGEL, "-o"], ["run", HYDROGEL, HYDROGEL],
                 ["frobnicate"]):
        proc = run(*args)
        assert proc.returncode == 1, (args, proc.stderr)
        assert proc.stdout == "" and proc.stderr.startswith("viscodea:"), (args, proc.stderr)


@pytest.mark.parametrize("kind", ["missing", "directory"])
def test_unreadable_config_exits_2(tmp_path, kind):
    cfg = tmp_path / "nope.ini"
    if kind == "directory":
        cfg.mkdir()
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", cfg, "-o", tmp_path / "history.csv", "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path, code=2)
    assert str(cfg) in proc.stderr, proc.stderr


def test_numerical_failure_exits_4(tmp_path):
    """The library's step limit (solver.max_steps, at its minimum) ends the
    run as a failure, not an instability: status 4, nothing written."""
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", HYDROGEL, *sets("solver.max_steps=100"), "--json", "-o", tmp_path / "history.csv",
               "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path, code=4)
    assert proc.stderr.startswith("viscodea: run failed: "), proc.stderr



@pytest.mark.parametrize("ini", [HYDROGEL, CARBON])
def test_stiffening_limit_is_a_failure_not_a_result(tmp_path, ini):
    """A peak of 1e9 V (a unit slip far past breakdown) pins the membrane at
    the springs' lock: a failure of the model (docs/model.md, "The
    strain-stiffening limit"), status 4, nothing written, the message naming
    the spring and what to check. Before: exit 0 and a table of strains."""
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", ini, *sets("voltage.peak=1e9"), "--json", "-o", tmp_path / "history.csv",
               "--cycles-csv", tmp_path / "cycles.csv")
    assert_failed_cleanly(proc, tmp_path, code=4)
    assert "strain-stiffening limit" in proc.stderr, proc.stderr
    assert "spring (gent, jlim = " in proc.stderr and "in its unit" in proc.stderr
