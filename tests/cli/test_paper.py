"""`viscodea paper`: every file written, PNGs that decode to the expected size,
well-formed SVGs, CSVs and a report whose numbers are those of `viscodea run
--json` on the presets; progress only on a terminal."""

import csv
import re
import struct
import xml.etree.ElementTree as ET
import zlib

import pytest

from cli_helpers import CARBON, HYDROGEL, WANG, run, run_on_a_terminal, sets, strict_json

FIGURES = ["fig2a", "fig2b", "fig3a", "fig3b", "fig3c", "fig4", "fig5"]
# plot.h: CLI_PLOT_PNG_WIDTH x CLI_PLOT_PNG_HEIGHT (1200 x 900) for one
# panel; the second title line (what viscodea ran) adds 4 % of the height.
PNG_SIZE = (1200, 936)

# The seed's cases as the report names them: preset and overrides.
CASES = {
    "hydrogel-4kV-250": (HYDROGEL, 4000, 250),
    "hydrogel-4kV-500": (HYDROGEL, 4000, 500),
    "hydrogel-4kV-1000": (HYDROGEL, 4000, 1000),
    "carbon-grease-4kV-250": (CARBON, 4000, 250),
    "carbon-grease-4kV-500": (CARBON, 4000, 500),
    "carbon-grease-4kV-1000": (CARBON, 4000, 1000),
    "carbon-grease-3.5kV-250": (CARBON, 3500, 250),
    # the circular boundary-value problem, geometry assumed (docs/circular.md)
    "circular-carbon-grease-3.5kV-250": (CARBON, 3500, 250, "geometry.ring_radius=0.03"),
    "circular-carbon-grease-4kV-250": (CARBON, 4000, 250, "geometry.ring_radius=0.03"),
    "circular-hydrogel-4kV-250": (HYDROGEL, 4000, 250, "geometry.ring_radius=0.03"),
    "circular-ring100-carbon-grease-4kV-250": (CARBON, 4000, 250, "geometry.ring_radius=0.1"),
}


def read_png(path):
    """(width, height, raw scanlines) of a PNG, with the stdlib only: checks
    the signature, every chunk's CRC, and that the IDAT stream inflates to
    exactly height scanlines of (1 + width * bytes per pixel) bytes."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, ihdr, seen_end = 8, b"", None, False
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == crc, f"{path}: bad CRC in {kind}"
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            seen_end = True
        pos += 12 + length
    assert ihdr is not None and seen_end
    width, height, depth, colour = ihdr[:4]
    assert depth == 8
    channels = {2: 3, 6: 4}[colour]
    raw = zlib.decompress(idat)
    stride = 1 + width * channels
    assert len(raw) == height * stride
    return width, height, raw, channels


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper") / "out" / "nested"  # created by the command
    proc = run("paper", "-d", out)
    assert proc.returncode == 0, proc.stderr
    return out, proc


def test_writes_every_file(paper):
    out, proc = paper
    expected = {f"{f}.{e}" for f in FIGURES for e in ("png", "svg", "csv")} | {"report.md"}
    assert {p.name for p in out.iterdir()} == expected  # and no temporary left behind
    assert all((out / name).stat().st_size > 0 for name in expected)
    assert "report.md" in proc.stdout


def test_quiet_when_stderr_is_not_a_terminal(paper):
    assert paper[1].stderr == ""


def test_progress_on_a_terminal(tmp_path):
    returncode, text = run_on_a_terminal("paper", "-d", tmp_path)
    assert returncode == 0
    assert re.search(r"case 1 of \d+", text) and "case 7 of" in text


@pytest.mark.parametrize("name", FIGURES)
def test_png_decodes_with_the_expected_size_and_a_white_background(paper, name):
    path = paper[0] / f"{name}.png"
    width, height, _, _ = read_png(path)
    assert (width, height) == PNG_SIZE
    # pixels through an independent decoder (matplotlib's, via Pillow)
    from matplotlib import image
    px = image.imread(path)
    assert px.shape[:2] == (height, width)
    for y in (0, height - 1):  # the corners are the page background: opaque white
        for x in (0, width - 1):
            assert (px[y, x, :3] == 1.0).all() and (px.shape[2] == 3 or px[y, x, 3] == 1.0), (name, x, y)
    colours = {tuple(c) for c in (px[::5, ::5, :3] * 255).round().reshape(-1, 3).tolist()}
    assert len(colours) > 20  # something was drawn: text, axes, series (antialiased)


@pytest.mark.parametrize("name", FIGURES)
def test_svg_is_well_formed(paper, name):
    root = ET.parse(paper[0] / f"{name}.svg").getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert root.get("width") and root.get("height")
    assert len(list(root.iter())) > 50


def run_json(case, *extra):
    preset, peak, ramp, *ring = CASES[case]
    shape = ("geometry.shape=circular", "geometry.electrode_radius=0.01", ring[0]) if ring else ()
    proc = run("run", preset, *sets(f"voltage.peak={peak}", f"voltage.ramp={ramp}", *shape), "--json", *extra)
    assert proc.returncode == 0, proc.stderr
    return strict_json(proc.stdout)


@pytest.fixture(scope="module")
def runs():
    return {case: run_json(case) for case in CASES}


@pytest.fixture(scope="module")
def runs_with_history(tmp_path_factory):
    """The same runs recording their history, as `paper` does: the history's
    sample times are integration stops, which moves the solution within the
    solver's tolerance (about 1e-9), so only these match the CSVs bit for bit."""
    d = tmp_path_factory.mktemp("hist")
    return {case: run_json(case, "-o", d / f"{case}.csv") for case in CASES}


def report_table(text):
    """The rows of the per-case table: {case: {column: text}}."""
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("| case | electrode |"))
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = {}
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0]] = dict(zip(header, cells))
    return rows


def test_report_numbers_equal_run_json(paper, runs):
    text = (paper[0] / "report.md").read_text()
    rows = report_table(text)
    assert set(rows) == set(CASES)
    for case, doc in runs.items():
        row = rows[case]
        assert row["first max"] == f"{doc['first_max_strain']:.6f}", case
        assert row["cycle-30 max"] == f"{doc['last_max_strain']:.6f}", case
        assert row["steady max"] == f"{doc['steady_max_strain']:.6f}", case
        assert row["steady residual"] == f"{doc['steady_residual_strain']:.6f}", case
        assert row["shift"] == f"{doc['shift']:.6f}", case
        assert row["cycle-30 − first"] == f"{doc['last_max_strain'] - doc['first_max_strain']:.6f}", case
        assert float(row["period [s]"]) == doc["period"]


def test_report_states_the_assumption_and_every_claim(paper):
    text = (paper[0] / "report.md").read_text()
    assert "λp = 3" in text and "assumption" in text
    claims = re.findall(r"^\| ([1-6]) \|.*\| \*\*(agrees|does not agree|partly|not checked)\*\*", text, re.M)
    assert [c[0] for c in claims] == ["1", "2", "3", "4", "5", "6"]
    assert "what it would take" in text


def test_report_verdicts_follow_the_numbers(paper, runs):
    """Claims 2 and 3 compare steady maxima; the verdicts must match them."""
    text = (paper[0] / "report.md").read_text()
    hg = runs["hydrogel-4kV-250"]["steady_max_strain"]
    cg = runs["carbon-grease-4kV-250"]["steady_max_strain"]
    cg35 = runs["carbon-grease-3.5kV-250"]["steady_max_strain"]
    verdict = dict(re.findall(r"^\| ([1-6]) \|.*\| \*\*([a-z ]+)\*\*", text, re.M))
    assert verdict["2"] == ("agrees" if hg < 0.5 * cg else "does not agree")
    assert verdict["3"] == ("agrees" if hg < cg35 else "does not agree")


def test_maxima_csv_equal_run_json(paper, runs_with_history):
    runs = runs_with_history
    for name in ("fig3a", "fig3b", "fig3c"):
        with open(paper[0] / f"{name}.csv", newline="") as f:
            reader = csv.DictReader(f)
            assert reader.fieldnames[:6] == ["case", "electrode", "peak_V", "ramp_V_per_s", "cycle", "max_strain"]
            rows = list(reader)
        cases = sorted({r["case"] for r in rows})
        assert len(cases) == 3
        for case in cases:
            mine = [r for r in rows if r["case"] == case]
            doc = runs[case]
            assert [int(r["cycle"]) for r in mine] == [c["cycle"] for c in doc["cycles"]]
            assert [float(r["max_strain"]) for r in mine] == [c["max_strain"] for c in doc["cycles"]]
            assert [float(r["residual_strain"]) for r in mine] == [c["residual_strain"] for c in doc["cycles"]]
            assert {float(r["steady_max_strain"]) for r in mine} == {doc["steady_max_strain"]}


def test_history_csvs(paper, runs_with_history):
    runs = runs_with_history
    with open(paper[0] / "fig2b.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["case", "time_s", "voltage_V", "areal_strain"]
    t = [float(r["time_s"]) for r in rows]
    assert t == sorted(t) and t[0] == 0 and abs(t[-1] - 30 * 32.0) < 1e-9
    # the history's samples never exceed the located maxima
    doc = runs["hydrogel-4kV-250"]
    assert max(float(r["areal_strain"]) for r in rows) <= max(c["max_strain"] for c in doc["cycles"]) + 1e-12
    with open(paper[0] / "fig2a.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["case", "cycle", "time_s", "voltage_V", "areal_strain"]
    assert sorted({int(r["cycle"]) for r in rows}) == [1, 2, 30]
    for c in (1, 2, 30):
        mine = [r for r in rows if int(r["cycle"]) == c]
        t = [float(r["time_s"]) for r in mine]
        assert abs(t[0] - (c - 1) * 32.0) < 1e-9 and abs(t[-1] - c * 32.0) < 1e-9
        assert max(float(r["voltage_V"]) for r in mine) == pytest.approx(4000.0, rel=1e-12)


def test_unwritable_directory_exits_2(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory\n")
    proc = run("paper", "-d", blocker / "sub")
    assert proc.returncode == 2
    assert "output directory" in proc.stderr and proc.stdout == ""


def test_bad_usage_exits_1():
    proc = run("paper", "--frobnicate")
    assert proc.returncode == 1 and "frobnicate" in proc.stderr
    proc = run("paper", "-d")
    assert proc.returncode == 1


# The section "A published multi-branch VHB model": Wang et al.'s set
# (examples/vhb4910-wang2016.ini; the library embeds the file) at two
# prestretches, carbon grease and the seed's hydrogel layer, and the seed's
# carbon grease with one slow finite-linear branch. Each row against
# `viscodea run` of the preset file with the same keys set.
PUB_HYDROGEL = ("electrode.thickness=0.5e-3", "electrode.mu=600", "electrode.jlim=500")
RAMPS = (250, 500, 1000)
MEASURED_CG = (0.26, 0.17, 0.15)


def pub_cases():
    out = {}
    for lp in (4, 3):
        for electrode, extra in (("carbon grease", ()), ("hydrogel", PUB_HYDROGEL)):
            for ramp in RAMPS:
                out[(f"Wang et al. (λp = {lp})", electrode, ramp)] = (
                    WANG, (f"elastomer.prestretch={lp}", f"voltage.ramp={ramp}", *extra))
    for tau in (500, 2000):
        for ramp in RAMPS:
            out[("slow", tau, ramp)] = (CARBON, ("branch.slow.kind=finite-linear", "branch.slow.mu=10e3",
                                                 f"branch.slow.tau={tau}", f"voltage.ramp={ramp}"))
    return out


@pytest.fixture(scope="module")
def pub_runs():
    docs = {}
    for key, (preset, assignments) in pub_cases().items():
        proc = run("run", preset, *sets(*assignments), "--json")
        assert proc.returncode == 0, proc.stderr
        docs[key] = strict_json(proc.stdout)
    return docs


def table_after(text, header_start):
    """The rows of the table whose header line starts with header_start, as lists of cells."""
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith(header_start))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip("|").split("|")])
    return rows


def test_published_model_rows_equal_run_of_the_preset(paper, pub_runs):
    text = (paper[0] / "report.md").read_text()
    rows = {(r[0], r[1], r[2]): r for r in table_after(text, "| model | electrode | ramp [V/s] |")}
    seen = 0
    for (model, electrode, ramp), doc in pub_runs.items():
        if model == "slow":
            continue
        r = rows[(model, electrode, str(ramp))]
        first, last = doc["first_max_strain"], doc["last_max_strain"]
        assert r[3:8] == [f"{first:.6f}", f"{last:.6f}", f"{doc['steady_max_strain']:.6f}",
                          f"{doc['shift']:.6f}", f"{last - first:.6f}"], (model, electrode, ramp)
        seen += 1
    assert seen == 12
    slow = table_after(text, "| slow branch τ [s] |")
    assert [r[0] for r in slow] == ["500", "2000"]
    for r in slow:
        docs = [pub_runs[("slow", int(r[0]), ramp)] for ramp in RAMPS]
        assert r[1:4] == [f"{d['last_max_strain'] - d['first_max_strain']:.6f}" for d in docs]
        assert r[5:8] == [f"{d['shift']:.6f}" for d in docs]


def falls(values):
    return values[0] > values[1] > values[2]


def test_published_verdict_follows_the_numbers(paper, runs, pub_runs):
    """The section answers No exactly when no carbon-grease series falls with
    the ramp rate within 0.05 of each measured shift; each trend it names is
    the numbers'."""
    text = (paper[0] / "report.md").read_text()
    section = text[text.index("## A published multi-branch VHB model"):text.index("## Figures")]
    def s30(doc):
        return doc["last_max_strain"] - doc["first_max_strain"]
    series = [[s30(runs[f"carbon-grease-4kV-{r}"]) for r in RAMPS]]
    series += [[s30(pub_runs[(f"Wang et al. (λp = {lp})", "carbon grease", r)]) for r in RAMPS] for lp in (4, 3)]
    reproduces = any(falls(s) and all(abs(a - m) <= 0.05 for a, m in zip(s, MEASURED_CG)) for s in series)
    assert ("**What it shows.** No:" in section) == (not reproduces)
    for s in series[1:]:
        trend = "decreasing" if falls(s) else "increasing" if s[0] < s[1] < s[2] else "not monotonic"
        assert f"{s[0]:.3f}, {s[1]:.3f}, {s[2]:.3f} ({trend};" in section
    slow = table_after(text, "| slow branch τ [s] |")
    for r in slow:
        values = [float(v) for v in r[1:4]]
        assert r[4] == ("decreasing" if falls(values) else "increasing" if values[0] < values[1] < values[2]
                        else "not monotonic")


def test_shifts_csv_equal_the_runs(paper, runs, pub_runs):
    with open(paper[0] / "fig5.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    by = {(r["series"], float(r["ramp_V_per_s"])): r for r in rows}
    assert len(rows) == 3 * 6
    for i, ramp in enumerate(RAMPS):
        assert float(by[("measured", ramp)]["cycle30_shift"]) == MEASURED_CG[i]
        assert by[("measured", ramp)]["shift"] == ""
        doc = runs[f"carbon-grease-4kV-{ramp}"]
        assert float(by[("seed", ramp)]["shift"]) == doc["shift"]
        for lp in (4, 3):
            doc = pub_runs[(f"Wang et al. (λp = {lp})", "carbon grease", ramp)]
            row = by[(f"wang2016-prestretch-{lp}", ramp)]
            assert float(row["shift"]) == doc["shift"]
            assert float(row["cycle30_shift"]) == doc["last_max_strain"] - doc["first_max_strain"]
        for tau in (500, 2000):
            doc = pub_runs[("slow", tau, ramp)]
            assert float(by[(f"seed-slow-{tau}", ramp)]["shift"]) == doc["shift"]


@pytest.fixture(scope="module")
def paper_json(tmp_path_factory):
    proc = run("paper", "-d", tmp_path_factory.mktemp("json"), "--json")
    assert proc.returncode == 0, proc.stderr
    return strict_json(proc.stdout)


def test_json_cases_are_run_json_of_the_presets(paper_json, runs):
    """paper --json: each case's "result" is `viscodea run PRESET --set
    ... --json`, every key and number (the parameters too: the embedded
    seed set is the presets')."""
    assert [c["id"] for c in paper_json["cases"]] == list(CASES)
    for c in paper_json["cases"]:
        preset, peak, ramp, *ring = CASES[c["id"]]
        assert (c["peak"], c["ramp"], c["circular"]) == (peak, ramp, bool(ring))
        assert c["result"] == runs[c["id"]], c["id"]


def test_json_grids_are_run_json_of_the_preset(paper_json, pub_runs):
    """The wang2016 grid's rows (prestretch x electrode thickness x ramp,
    the last fastest) are `viscodea run` of examples/vhb4910-wang2016.ini
    with those keys set; the bisections are present and found."""
    grids = {g["name"]: g for g in paper_json["grids"]}
    assert list(grids) == ["relaxation_time", "prestretch", "wang2016", "slow_branch"]
    g = grids["wang2016"]
    assert [a["key"] for a in g["axes"]] == ["elastomer.prestretch", "electrode.thickness", "voltage.ramp"]
    assert [a["values"] for a in g["axes"]] == [[4, 3], [0, 0.0005], list(RAMPS)]
    k = 0
    for lp in (4, 3):
        for electrode in ("carbon grease", "hydrogel"):
            for ramp in RAMPS:
                row, doc = g["rows"][k], pub_runs[(f"Wang et al. (λp = {lp})", electrode, ramp)]
                for key in ("first_max_strain", "last_max_strain", "steady_max_strain", "shift"):
                    assert row[key] == doc[key], (lp, electrode, ramp, key)
                assert row["status"] == "ok" and row["instability_time"] is None
                k += 1
    for tau_i, tau in enumerate((500, 2000)):
        for r, ramp in enumerate(RAMPS):
            assert grids["slow_branch"]["rows"][3 * tau_i + r]["shift"] == pub_runs[("slow", tau, ramp)]["shift"]
    assert [b["note"] for b in paper_json["bisections"]] == [""] * 4
    assert all(b["achieved_max_strain"] <= b["target_max_strain"] for b in paper_json["bisections"])
    assert paper_json["runs"] == sum(b["runs"] for b in paper_json["bisections"]) + 2 * len(CASES) + sum(
        len(g["rows"]) for g in grids.values())
