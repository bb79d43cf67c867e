"""`viscodea paper`: every file written, PNGs that decode to the expected size,
well-formed SVGs, CSVs and a report whose numbers are those of `viscodea run
--json` on the presets; progress only on a terminal."""

import csv
import os
import pty
import re
import struct
import subprocess
import xml.etree.ElementTree as ET
import zlib

import pytest

from cli_helpers import CARBON, HYDROGEL, VISCODEA, run, sets, strict_json

FIGURES = ["fig2a", "fig2b", "fig3a", "fig3b", "fig3c", "fig4"]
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
    master, slave = pty.openpty()
    proc = subprocess.run([VISCODEA, "paper", "-d", str(tmp_path)], stdout=subprocess.PIPE, stderr=slave,
                          timeout=600)
    os.close(slave)
    chunks = []
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(master)
    assert proc.returncode == 0
    text = b"".join(chunks).decode()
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
