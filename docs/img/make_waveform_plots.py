#!/usr/bin/python3
"""Regenerates the plots of docs/waveforms.md and docs/energy.md from
viscodea's own CSV output (run from the repository root, after building):
    /usr/bin/python3 docs/img/make_waveform_plots.py
Each case is examples/paper-hydrogel.ini with --set overrides, so the page
and the plot show the same command."""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

REPO = Path(__file__).resolve().parents[2]
VISCODEA = str(REPO / "build" / "viscodea")
PRESET = str(REPO / "examples" / "paper-hydrogel.ini")
OUT = REPO / "docs" / "img"

CASES = {
    "triangle": ["voltage.cycles=3"],
    "sine": ["voltage.waveform=sine", "voltage.frequency=0.05", "voltage.cycles=3"],
    "sine-bipolar": ["voltage.waveform=sine", "voltage.frequency=0.05", "voltage.bipolar=true",
                     "voltage.cycles=3"],
    "trapezoid": ["voltage.waveform=trapezoid", "voltage.hold_high=20", "voltage.hold_low=10",
                  "voltage.cycles=3"],
    "step": ["voltage.waveform=step", "voltage.rise=16", "voltage.hold=1200"],
    "csv": ["voltage.waveform=csv", "voltage.file={trace}", "voltage.period=40"],
    "resistance": ["voltage.cycles=3", "geometry.electrode_radius=0.02", "circuit.resistance=2e9"],
}


def trace_file(tmp):
    """A 'measured' trace: three 40 s cycles of an uneven ramp, 1 s rows, with noise."""
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 120.0 + 0.5, 1.0)
    ph = np.mod(t, 40.0)
    v = np.where(ph < 12, 4000 * ph / 12, np.where(ph < 20, 4000.0, np.where(ph < 32, 4000 * (32 - ph) / 12, 0.0)))
    v = np.clip(v + rng.normal(0, 40, t.size), 0, None)
    v[0] = 0.0
    path = Path(tmp) / "trace.csv"
    with open(path, "w") as fh:
        fh.write("time,voltage\n")
        for a, b in zip(t, v):
            fh.write(f"{a:g},{b:.1f}\n")
    return path


def run_case(name, sets, tmp):
    hist = Path(tmp) / f"{name}.csv"
    args = [VISCODEA, "run", PRESET, "--json", "-o", str(hist)]
    for s in sets:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        sys.exit(f"{name}: {proc.stderr}")
    with open(hist) as fh:
        header = fh.readline().strip().split(",")
    data = np.loadtxt(hist, delimiter=",", skiprows=1)
    return json.loads(proc.stdout), {h: data[:, i] for i, h in enumerate(header)}


def plot_history(name, doc, h):
    fig, ax = plt.subplots(figsize=(7.0, 3.5), dpi=110)
    ax.plot(h["time_s"], h["voltage_V"] / 1e3, color="tab:blue", lw=1.2, label="supply voltage")
    if "film_voltage_V" in h:
        ax.plot(h["time_s"], h["film_voltage_V"] / 1e3, color="tab:cyan", lw=1.2, ls="--",
                label="film voltage")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("voltage [kV]", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(h["time_s"], h["areal_strain"], color="tab:red", lw=1.4, label="areal strain")
    for c in doc["cycles"]:
        ax2.plot([c["time_of_max"]], [c["max_strain"]], "o", ms=4, color="black")
    ax2.set_ylabel("areal strain", color="tab:red")
    lines = ax.get_lines() + ax2.get_lines()[:2]
    labels = [l.get_label() for l in lines[:-1]] + ["per-cycle maximum (event-located)"]
    fig.legend(lines, labels, loc="lower center", ncol=len(lines), fontsize=8, frameon=False)
    ax.set_title(f"{name}: paper-hydrogel preset", fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(OUT / f"waveform-{name}.png")
    plt.close(fig)


def plot_energy(doc, h):
    cyc = doc["cycles"]
    k = [c["cycle"] for c in cyc]
    fig, (a, b) = plt.subplots(1, 2, figsize=(8.5, 3.3), dpi=110)
    a.plot(k, [c["electrical_work"] for c in cyc], "o-", ms=3, label="electrical work")
    a.plot(k, [c["dissipation"] for c in cyc], "s-", ms=3, label="dissipation (heat)")
    a.plot(k, [c["stored_energy_change"] - c["mechanical_work"] for c in cyc], "^-", ms=3,
           label="stored change - load work")
    a.axhline(doc["steady"]["dissipation"], color="gray", ls=":", label="limit cycle heat")
    a.set_xlabel("cycle")
    a.set_ylabel("J per m$^3$ of elastomer")
    a.legend(fontsize=7)
    a.set_title("energy per cycle", fontsize=9)
    # charge per unit reference volume q = eps V lambda^4 / H0^2: over a cycle
    # from 0 V to 0 V, the electrical work is -(loop integral of q dV), the
    # area under q_down(V) - q_up(V)
    eps, h0 = 4.11e-11, 1e-3
    q = eps * h["voltage_V"] * h["stretch"] ** 4 / h0 ** 2
    t, v = h["time_s"], h["voltage_V"]
    per = doc["period_s"]
    for cyc_i, style in ((0, "-"), (29, "--")):
        up = (t >= cyc_i * per) & (t <= (cyc_i + 0.5) * per)
        down = (t >= (cyc_i + 0.5) * per) & (t <= (cyc_i + 1) * per)
        grid = np.linspace(0.0, v[up].max(), 400)
        q_up = np.interp(grid, v[up], q[up])
        q_down = np.interp(grid, v[down][::-1], q[down][::-1])
        area = np.trapz(q_down - q_up, grid)
        b.plot(grid / 1e3, q_down - q_up, style, lw=1.2,
               label=f"cycle {cyc_i + 1}: area {area:.0f} J/m$^3$ "
                     f"(reported {cyc[cyc_i]['electrical_work']:.0f})")
    b.set_xlabel("voltage [kV]")
    b.set_ylabel("q$_{down}$ - q$_{up}$ [C/m$^3$]")
    b.legend(fontsize=7)
    b.set_title("charge lag between ramp down and ramp up", fontsize=9)
    fig.tight_layout()
    fig.savefig(OUT / "energy-per-cycle.png")
    plt.close(fig)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        trace = trace_file(tmp)
        for name, sets in CASES.items():
            sets = [s.format(trace=trace) for s in sets]
            doc, h = run_case(name, sets, tmp)
            plot_history(name, doc, h)
            print(name, "cycles", len(doc["cycles"]), "max", [round(c["max_strain"], 4) for c in doc["cycles"]])
        doc, h = run_case("energy", [], tmp)
        plot_energy(doc, h)


if __name__ == "__main__":
    main()
