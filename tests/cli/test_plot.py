"""`viscodea run --plot` and `--data`: the figure in each format, clean --json
beside it, and line-numbered errors for a malformed measured-data file."""

import xml.etree.ElementTree as ET

import pytest

from cli_helpers import HYDROGEL, run, strict_json
from test_paper import read_png

# Two panels: plot.h's one-panel size plus half its height.
RUN_PNG_SIZE = (1200, 1350)


def measured_file(tmp_path, text, name="measured.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


GOOD = "time_s,areal_strain\n0,0\n16,0.31\n# a comment\n\n48, 0.33\n"


def test_png_with_measured_overlay_and_clean_json(tmp_path):
    out = tmp_path / "run.png"
    data = measured_file(tmp_path, GOOD)
    proc = run("run", HYDROGEL, "--plot", out, "--data", data, "--json")
    assert proc.returncode == 0, proc.stderr
    doc = strict_json(proc.stdout)  # nothing but the JSON on stdout
    assert len(doc["cycles"]) == 30
    width, height, _, _ = read_png(out)
    assert (width, height) == RUN_PNG_SIZE


def test_svg_and_pdf(tmp_path):
    svg, pdf = tmp_path / "run.svg", tmp_path / "run.PDF"
    assert run("run", HYDROGEL, "--plot", svg).returncode == 0
    assert ET.parse(svg).getroot().tag == "{http://www.w3.org/2000/svg}svg"
    assert run("run", HYDROGEL, "--plot", pdf).returncode == 0
    assert pdf.read_bytes()[:5] == b"%PDF-"


def test_unknown_extension_exits_1_and_writes_nothing(tmp_path):
    proc = run("run", HYDROGEL, "--plot", tmp_path / "run.gif")
    assert proc.returncode == 1
    assert ".png, .svg or .pdf" in proc.stderr and proc.stdout == ""
    assert list(tmp_path.iterdir()) == []


def test_data_needs_plot(tmp_path):
    proc = run("run", HYDROGEL, "--data", measured_file(tmp_path, GOOD))
    assert proc.returncode == 1 and "--plot" in proc.stderr


def test_plot_and_output_must_differ(tmp_path):
    proc = run("run", HYDROGEL, "--plot", tmp_path / "x.png", "-o", tmp_path / "x.png")
    assert proc.returncode == 1 and "same file" in proc.stderr


@pytest.mark.parametrize("text,line,what", [
    ("time_s,areal_strain\n0,0\n16,abc\n", 3, "strain: expected a finite number, got 'abc'"),
    ("time_s,areal_strain\n0,0\n\n# c\nx,0.1\n", 5, "time: expected a finite number, got 'x'"),
    ("time_s,areal_strain\n0,0\n16,0.3,7\n", 3, "expected 2 comma-separated columns"),
    ("time_s,areal_strain\n0,0\n16,nan\n", 3, "expected a finite number"),
    ("0,0\n16,0.3\n", 1, "expected a header"),
    ("voltage,current,other\n1,2,3\n", 1, "must name a time column"),
    ("time_s,areal_strain\n", 1, "no data row"),
    ("", 1, "empty file"),
], ids=["bad-strain", "bad-time", "columns", "nan", "no-header", "header-names", "header-only", "empty"])
def test_malformed_data_fails_with_its_line(tmp_path, text, line, what):
    data = measured_file(tmp_path, text)
    out = tmp_path / "run.png"
    proc = run("run", HYDROGEL, "--plot", out, "--data", data)
    assert proc.returncode == 1, proc.stderr
    assert f"{data}:{line}:" in proc.stderr and what in proc.stderr
    assert not out.exists() and proc.stdout == ""


def test_columns_found_by_name(tmp_path):
    data = measured_file(tmp_path, "voltage_V,Areal Strain,Time (s)\n0,0,0\n4000,0.3,16\n")
    proc = run("run", HYDROGEL, "--plot", tmp_path / "run.png", "--data", data)
    assert proc.returncode == 0, proc.stderr


def test_missing_data_file_exits_2(tmp_path):
    proc = run("run", HYDROGEL, "--plot", tmp_path / "run.png", "--data", tmp_path / "absent.csv")
    assert proc.returncode == 2 and "absent.csv" in proc.stderr
