"""viscodea.paper(): the library's study in-process, against the CLI
(`viscodea paper -d`: report.md and the CSVs byte for byte; `paper --json`:
every number), against independent runs of the binding (a case is run()
of its preset; a figure's series is the case's history), the PNGs drawn
with matplotlib, progress and its stop, the all-or-none writing.
Run with Debian's /usr/bin/python3 (numpy, pytest, matplotlib)."""
import json
import os
import subprocess

import numpy as np
import pytest

import viscodea

CLI = os.environ.get("VISCODEA_BIN", "")
EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", "")
needs_cli = pytest.mark.skipif(not CLI or not os.path.exists(CLI), reason="the CLI is not built")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper") / "py" / "nested"  # created by paper()
    steps = []
    res = viscodea.paper(out, progress=lambda done, total, what: steps.append((done, total, what)))
    return out, res, steps


@pytest.fixture(scope="module")
def cli_paper(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper") / "cli"
    proc = subprocess.run([CLI, "paper", "-d", str(out), "--json"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out, json.loads(proc.stdout)


@needs_cli
def test_files_equal_the_cli_byte_for_byte(study, cli_paper):
    out, res, _ = study
    cli_out, _ = cli_paper
    texts = sorted(p.name for p in cli_out.iterdir() if p.suffix in (".csv", ".md"))
    assert "report.md" in texts and len(texts) == 1 + len(res.figures)
    assert sorted(p.name for p in out.iterdir() if p.suffix in (".csv", ".md")) == texts
    for name in texts:
        assert (out / name).read_bytes() == (cli_out / name).read_bytes(), name
    assert res.report == (cli_out / "report.md").read_text()


@needs_cli
def test_to_dict_equals_paper_json(study, cli_paper):
    _, res, _ = study
    _, want = cli_paper
    for case in want["cases"]:
        assert "parameters" in case["result"]
        del case["result"]["parameters"]  # Result.to_dict() has run --json's keys but "parameters"
    assert res.to_dict() == want
    assert [c["id"] for c in want["cases"]] == list(res.cases)
    assert [b["name"] for b in want["bisections"]] == ["electrode_mu_half", "electrode_mu_35",
                                                       "electrode_thickness_half", "electrode_thickness_35"]


def test_a_case_is_run_of_its_preset(study):
    _, res, _ = study
    preset = os.path.join(EXAMPLES, "paper-carbon-grease.ini")
    want = viscodea.run(preset, set={"voltage.ramp": 500}, history=False)
    assert res.cases["carbon-grease-4kV-500"].to_dict() == want.to_dict()
    with_history = viscodea.run(preset, set={"voltage.ramp": 500})
    got = res.histories["carbon-grease-4kV-500"]
    assert got.to_dict() == with_history.to_dict()
    assert np.array_equal(got.history()["areal_strain"], with_history.history()["areal_strain"])
    info = res.case_info["carbon-grease-4kV-500"]
    assert (info.electrode, info.peak, info.ramp, info.circular) == ("carbon grease", 4000.0, 500.0, False)


def test_series_are_the_histories(study):
    _, res, _ = study
    s = res.series("fig2b")
    h = res.histories["hydrogel-4kV-250"].history()
    assert np.array_equal(s["time_s"], h["time"]) and np.array_equal(s["areal_strain"], h["areal_strain"])
    m = res.series("fig3b")
    for case in res.figures["fig3b"].cases:
        rows = m["case"] == case
        assert np.array_equal(m["max_strain"][rows], [c.max_strain for c in res.histories[case].cycles])
    shifts = res.series("fig5")
    assert list(shifts["cycle30_shift"][shifts["series"] == "measured"]) == [0.26, 0.17, 0.15]
    assert np.isnan(shifts["shift"][shifts["series"] == "measured"]).all()


def test_bisections_and_grids(study):
    _, res, _ = study
    for b in res.bisections:
        assert b.value is not None and b.note == ""
        assert b.achieved_max_strain <= b.target_max_strain
    g = res.grids["relaxation_time"]
    assert list(g.axes) == ["branch.beta.tau", "voltage.ramp"] and g.axes["voltage.ramp"] == [250, 500, 1000]
    assert len(g.rows) == len(g.axes["branch.beta.tau"]) * 3
    # the shift at (tau, 500 V/s) equals (2 tau, 250 V/s): the model's tau/T scaling (docs/paper.md)
    shift = g.rows.columns()["shift"].reshape(-1, 3)
    assert np.allclose(shift[:-1, 1], shift[1:, 0], rtol=0, atol=1e-6)
    assert {r.status for r in res.grids["wang2016"].rows} == {"ok"}


def test_legend_labels_are_the_clis(study):
    """The legends say what varies between a figure's cases (the library's
    vsc_paper_case_label, which the CLI draws too), and fig5's series are
    named by the library's labels, not the CSV's ids."""
    _, res, _ = study
    assert res.figures["fig3a"].labels == {"hydrogel-4kV-250": "hydrogel, 4 kV",
                                           "carbon-grease-3.5kV-250": "carbon grease, 3.5 kV",
                                           "carbon-grease-4kV-250": "carbon grease, 4 kV"}
    assert list(res.figures["fig3b"].labels.values()) == ["250 V/s", "500 V/s", "1000 V/s"]
    fig5 = res.figures["fig5"].labels
    ids = list(dict.fromkeys(res.series("fig5")["series"]))
    assert sorted(fig5) == sorted(ids)
    assert all(fig5[i] and fig5[i] != i for i in ids if i != "measured")


def test_pngs_drawn_with_matplotlib(study):
    pytest.importorskip("matplotlib")
    from matplotlib import image

    out, res, _ = study
    for name in res.figures:
        px = image.imread(out / (name + ".png"))
        assert px.shape[:2] == (550, 800)
        assert px[0, 0, :3].tolist() == [1.0, 1.0, 1.0]  # white background
        assert px.std() > 0.05  # something drawn


def test_progress(study):
    _, res, steps = study
    total = len(res.cases) + 5
    assert [s[0] for s in steps] == list(range(total)) and {s[1] for s in steps} == {total}
    assert steps[0][2] == "hydrogel-4kV-250"


def test_progress_stops_and_raises(tmp_path):
    with pytest.raises(viscodea.StoppedError):
        viscodea.paper(tmp_path / "a", progress=lambda done, total, what: done >= 1)
    assert not (tmp_path / "a").exists()

    class Boom(Exception):
        pass

    def boom(done, total, what):
        raise Boom()

    with pytest.raises(Boom):
        viscodea.paper(progress=boom)


def test_write_all_or_none(study, tmp_path):
    _, res, _ = study
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OSError):
        res.write(blocker / "sub")
    out = tmp_path / "out"
    out.mkdir()
    (out / "fig5.png").mkdir()  # a directory where a figure goes: renaming onto it fails
    with pytest.raises(OSError):
        res.write(out, figures=True)
    assert sorted(p.name for p in out.iterdir()) == ["fig5.png"]  # nothing written, no temporary left
    written = res.write(tmp_path / "texts", figures=False)
    assert sorted(os.path.basename(p) for p in written) == sorted(["report.md"] + [n + ".csv" for n in res.figures])
