"""Outputs are complete or absent: written to a temporary file beside the
target and renamed; never over an input; nothing left behind on failure."""

import os
import resource
import signal

import pytest

from cli_helpers import EXAMPLES, HYDROGEL, preset, run


@pytest.fixture
def cfg(tmp_path):
    path = tmp_path / "cfg.ini"
    path.write_text(preset(HYDROGEL))
    return path


def files_in(d):
    return sorted(p.name for p in d.iterdir())


@pytest.mark.parametrize("spelling", ["same", "dot-slash", "symlink", "hardlink"])
@pytest.mark.parametrize("option", ["-o", "--cycles-csv"])
def test_output_equal_to_input_is_refused(tmp_path, cfg, spelling, option):
    original = cfg.read_bytes()
    target = {"same": str(cfg), "dot-slash": "./cfg.ini", "symlink": "link.ini", "hardlink": "hard.ini"}[spelling]
    if spelling == "symlink":
        os.symlink("cfg.ini", tmp_path / "link.ini")
    if spelling == "hardlink":
        os.link(cfg, tmp_path / "hard.ini")
    before = files_in(tmp_path)
    proc = run("run", "cfg.ini", option, target, cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    assert "input" in proc.stderr and target in proc.stderr, proc.stderr
    assert cfg.read_bytes() == original
    assert files_in(tmp_path) == before


def test_the_two_outputs_must_differ(tmp_path, cfg):
    proc = run("run", "cfg.ini", "-o", "a.csv", "--cycles-csv", "./a.csv", cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    assert files_in(tmp_path) == ["cfg.ini"]


@pytest.mark.parametrize("target", ["missing-dir/h.csv", ".", "/dev/null"])
def test_unwritable_target_exits_2_before_running(tmp_path, cfg, target):
    (tmp_path / "cycles.csv").write_text("old\n")
    proc = run("run", "cfg.ini", "--cycles-csv", "cycles.csv", "-o", target, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert target in proc.stderr and proc.stdout == ""
    assert (tmp_path / "cycles.csv").read_text() == "old\n"
    assert files_in(tmp_path) == ["cfg.ini", "cycles.csv"]


def test_failure_while_writing_leaves_targets_and_no_temporaries(tmp_path, cfg):
    """A write that fails half-way (here: a 16 KiB file-size limit, EFBIG,
    against a history of some 400 KB) must leave both targets as they were
    and remove the temporary files."""
    (tmp_path / "history.csv").write_text("old history\n")
    (tmp_path / "cycles.csv").write_text("old cycles\n")

    def limit_file_size():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # get EFBIG, not a signal
        resource.setrlimit(resource.RLIMIT_FSIZE, (16384, 16384))

    proc = run("run", "cfg.ini", "--json", "--cycles-csv", "cycles.csv", "-o", "history.csv", cwd=tmp_path,
               preexec_fn=limit_file_size)
    assert proc.returncode == 2, proc.stderr
    assert "history.csv" in proc.stderr and proc.stdout == ""
    assert (tmp_path / "history.csv").read_text() == "old history\n"
    assert (tmp_path / "cycles.csv").read_text() == "old cycles\n"
    assert files_in(tmp_path) == ["cfg.ini", "cycles.csv", "history.csv"]


def test_success_replaces_targets_and_leaves_no_temporaries(tmp_path, cfg):
    (tmp_path / "history.csv").write_text("old\n")
    old_umask = os.umask(0o022)
    try:
        proc = run("run", "cfg.ini", "--cycles-csv", "cycles.csv", "-o", "history.csv", cwd=tmp_path)
    finally:
        os.umask(old_umask)
    assert proc.returncode == 0, proc.stderr
    assert files_in(tmp_path) == ["cfg.ini", "cycles.csv", "history.csv"]
    assert (tmp_path / "history.csv").read_text().startswith("time_s,")
    # An ordinary file (mkstemp alone would leave 0600).
    for name in ("history.csv", "cycles.csv"):
        assert (tmp_path / name).stat().st_mode & 0o777 == 0o644, name


def test_output_through_a_symlinked_directory(tmp_path, cfg):
    (tmp_path / "real").mkdir()
    os.symlink("real", tmp_path / "via")
    proc = run("run", "cfg.ini", "--cycles-csv", "via/cycles.csv", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert files_in(tmp_path / "real") == ["cycles.csv"]


def test_killed_run_leaves_the_old_target_or_the_complete_new_one(tmp_path, cfg):
    """A run killed at any moment (SIGKILL: no clean-up possible) leaves the
    target either as it was or complete, never half-written; at most a
    hidden temporary '.history.csv.XXXXXX' beside it. Kill times are spread
    over the whole run, the writing phase included (~120k history rows)."""
    import subprocess
    import time
    from cli_helpers import VISCODEA
    args = [VISCODEA, "run", "cfg.ini", "--set", "solver.samples_per_segment=2000", "-o", "history.csv"]
    t0 = time.monotonic()
    ref = subprocess.run(args, cwd=tmp_path, capture_output=True)
    duration = time.monotonic() - t0
    assert ref.returncode == 0, ref.stderr
    complete = (tmp_path / "history.csv").read_bytes()
    assert complete.count(b"\n") > 100000
    for i in range(12):
        (tmp_path / "history.csv").write_bytes(b"old\n")
        proc = subprocess.Popen(args, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(duration * 1.5 * i / 11)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        got = (tmp_path / "history.csv").read_bytes()
        assert got in (b"old\n", complete), f"kill {i}: {len(got)} bytes, neither old nor complete"
        for leftover in tmp_path.iterdir():
            assert leftover.name in ("cfg.ini", "history.csv") or leftover.name.startswith(".history.csv."), \
                leftover.name
            if leftover.name.startswith(".history.csv."):
                leftover.unlink()


def test_dash_is_standard_output(tmp_path):
    """`-` is stdout for every output (issue 16: `-o -` made a file named
    `-`): the CSV alone on stdout, no report, no file; --json with it and
    two outputs `-` are refused."""
    from cli_helpers import sets
    proc = run("run", HYDROGEL, *sets("voltage.cycles=2"), "--cycles-csv", "-", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("cycle,max_strain,") and len(lines) == 3
    assert not (tmp_path / "-").exists()
    proc = run("stability", HYDROGEL, "-o", "-", cwd=tmp_path)
    assert proc.returncode == 0 and proc.stdout.startswith("stretch,areal_strain,")
    assert "critical" not in proc.stdout
    proc = run("sweep", HYDROGEL, "--vary", "voltage.peak=1000,2000", *sets("voltage.cycles=2"), "-o", "-",
               cwd=tmp_path)
    assert proc.returncode == 0 and len(proc.stdout.splitlines()) == 3
    proc = run("run", HYDROGEL, "--json", "-o", "-", cwd=tmp_path)
    assert proc.returncode == 1 and proc.stdout == "" and "standard output" in proc.stderr
    proc = run("run", HYDROGEL, "-o", "-", "--cycles-csv", "-", cwd=tmp_path)
    assert proc.returncode == 1 and proc.stdout == ""
    proc = run("response", EXAMPLES / "loudspeaker-hydrogel.ini", "--frequencies", "10", "--json", "-o", "-",
               cwd=tmp_path)
    assert proc.returncode == 1 and proc.stdout == "" and "standard output" in proc.stderr
    assert list(tmp_path.iterdir()) == []
