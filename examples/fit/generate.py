#!/usr/bin/python3
"""Makes the synthetic measurements of examples/fit/ with the simulator.

The "true" parameters are the seed paper's (examples/paper-*.ini): alpha
mu = 24.5 kPa, beta mu = 40 kPa, tau = 400 s, hydrogel electrode mu = 0.6 kPa.
  grease.csv    carbon-grease membrane, time history: every 8th row of
                `viscodea run -o` (480 points over 30 cycles), with voltage,
                Gaussian noise of standard deviation 1e-3 on the strain
  hydrogel.csv  hydrogel membrane, per-cycle maxima (30 cycles), noise 1e-3
joint.ini starts the fit away from those values. Regenerate with
    /usr/bin/python3 examples/fit/generate.py build/viscodea
(numpy's seeded generator: the files are reproducible).
"""
import csv
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
EXAMPLES = HERE.parent
NOISE = 1e-3


def run(viscodea, ini, *args):
    subprocess.run([viscodea, "run", str(ini), *args], check=True, stdout=subprocess.DEVNULL)


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    viscodea = sys.argv[1] if len(sys.argv) > 1 else "build/viscodea"
    rng = np.random.default_rng(20240601)
    with tempfile.TemporaryDirectory() as tmp:
        hist = Path(tmp) / "h.csv"
        cyc = Path(tmp) / "c.csv"
        run(viscodea, EXAMPLES / "paper-carbon-grease.ini", "-o", hist)
        run(viscodea, EXAMPLES / "paper-hydrogel.ini", "--cycles-csv", cyc)
        h = read(hist)
        c = read(cyc)
    # every 8th row of the regular samples, strictly increasing times
    keep = np.arange(8, len(h["time_s"]), 8)
    t = h["time_s"][keep]
    keep = keep[np.concatenate(([True], np.diff(t) > 0))]
    with open(HERE / "grease.csv", "w") as f:
        f.write("# synthetic: viscodea run examples/paper-carbon-grease.ini, every 8th sample,\n")
        f.write(f"# areal strain + N(0, {NOISE:g}) noise (examples/fit/generate.py)\n")
        f.write("time,voltage,areal_strain\n")
        for i in keep:
            f.write(f"{h['time_s'][i]:.6f},{h['voltage_V'][i]:.3f},"
                    f"{h['areal_strain'][i] + NOISE * rng.standard_normal():.6f}\n")
    with open(HERE / "hydrogel.csv", "w") as f:
        f.write("# synthetic: viscodea run examples/paper-hydrogel.ini, per-cycle maxima,\n")
        f.write(f"# + N(0, {NOISE:g}) noise (examples/fit/generate.py)\n")
        f.write("cycle,max_strain\n")
        for k, m in zip(c["cycle"], c["max_strain"]):
            f.write(f"{int(k)},{m + NOISE * rng.standard_normal():.6f}\n")


if __name__ == "__main__":
    main()
