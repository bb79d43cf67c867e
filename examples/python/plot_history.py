#!/usr/bin/python3
"""Strain history of the seed paper's actuator, drawn with matplotlib.

    PYTHONPATH=python VISCODEA_LIBRARY=build/libviscodea.so \\
        /usr/bin/python3 examples/python/plot_history.py [CONFIG.ini] [-o strain.png]

Runs CONFIG.ini (default: examples/paper-hydrogel.ini) once as given and
once with a shorter relaxation time, and plots the areal strain against
time with each cycle's maximum and the periodic steady state.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt

import viscodea

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config", nargs="?", default=os.path.join(HERE, "..", "paper-hydrogel.ini"))
    ap.add_argument("-o", "--output", default="strain-history.png")
    args = ap.parse_args()

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for tau in (None, 150.0):
        res = viscodea.run(args.config, set={"branch.beta.tau": tau} if tau else None)
        h = res.history()
        label = "as configured" if tau is None else "tau = %g s" % tau
        (line,) = ax.plot(h["time"], 100 * h["areal_strain"], lw=0.8, label=label)
        ax.plot([c["time_of_max"] for c in res.cycles], [100 * c["max_strain"] for c in res.cycles],
                "o", ms=3, color=line.get_color())
        if res.steady_max_strain is not None:
            ax.axhline(100 * res.steady_max_strain, ls="--", lw=0.8, color=line.get_color())
        print("%-14s first max %.4f %%  steady max %s  shift %s" % (
            label, 100 * res.first_max_strain,
            "%.4f %%" % (100 * res.steady_max_strain) if res.steady_max_strain is not None else "-",
            "%.4f %%" % (100 * res.shift) if res.shift is not None else "-"))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("areal strain [%]")
    ax.set_title("Areal strain under cyclic voltage (dots: cycle maxima, dashed: steady state)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
