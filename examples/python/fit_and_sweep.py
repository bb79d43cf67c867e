#!/usr/bin/python3
# %% [markdown]
# # Fit the example data, then sweep the voltage
#
# A notebook in the "percent" format (Jupyter, VS Code and jupytext open
# it as cells) that also runs as a script:
#
#     PYTHONPATH=python VISCODEA_LIBRARY=build/libviscodea.so \
#         /usr/bin/python3 examples/python/fit_and_sweep.py [OUTDIR]
#
# It fits the seed paper's two experiments (examples/fit/joint.ini:
# carbon grease and hydrogel electrodes, synthetic data) for the shear
# moduli of the equilibrium spring, the branch spring and the hydrogel, and
# the relaxation time, draws the data against the fitted model, then sweeps
# the peak voltage of the fitted hydrogel actuator and draws the first-cycle
# and steady-state maximum strain against it, with the quasi-static
# critical voltage. Figures go to OUTDIR (default: the working directory).

# %%
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import viscodea

HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()
EXAMPLES = os.environ.get("VISCODEA_EXAMPLES", os.path.join(HERE, ".."))
OUTDIR = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else os.getcwd()

# %% [markdown]
# ## The fit
# The configuration's `[dataset.NAME]` sections name the data files and the
# keys in which each experiment differs (the electrode's thickness).

# %%
config = viscodea.Config(os.path.join(EXAMPLES, "fit", "joint.ini"))
fit = viscodea.fit(config, free=["equilibrium.mu", "branch.beta.mu", "branch.beta.tau", "electrode.mu"])
print("converged:", fit.converged, "| identified:", fit.identified, "| rms %.3g" % fit.rms)
for p in fit.parameters:
    print("  %-16s %12.6g   95 %% [%.6g, %.6g]   (start %.6g)" % (p.key, p.value, p.ci95.low, p.ci95.high, p.start))

# %%
fig, axes = plt.subplots(1, len(fit.models), figsize=(11, 4))
for ax, (name, (x, measured, fitted)) in zip(np.atleast_1d(axes), fit.models.items()):
    kind = next(d.kind for d in fit.datasets if d.name == name)
    ax.plot(x, measured, ".", ms=3, label="measured")
    ax.plot(x, fitted, "-", label="fitted model")
    ax.set_title(name)
    ax.set_xlabel("time [s]" if kind == "history" else "cycle")
    ax.set_ylabel("areal strain" if kind == "history" else "maximum areal strain")
    ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(OUTDIR, "fit.png"), dpi=100)

# %% [markdown]
# ## The voltage sweep of the fitted hydrogel actuator
# `sweep` runs the cases on the library's threads (`jobs`); each row has the
# fields of a `viscodea sweep` CSV row.

# %%
hydrogel = fit.dataset_config("hydrogel")
peaks = np.linspace(1000, 5000, 9)
rows = viscodea.sweep(hydrogel, vary={"voltage.peak": peaks}, jobs=2)
table = rows.columns()
critical = viscodea.stability(hydrogel).instantaneous.critical_voltage
for peak, status, first, steady in zip(peaks, table["status"], table["first_max_strain"], table["steady_max_strain"]):
    print("  peak %6.0f V: %-11s first max %.4f  steady max %.4f" % (peak, status, first, steady))

# %%
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(peaks, table["first_max_strain"], "o-", label="first cycle")
ax.plot(peaks, table["steady_max_strain"], "s-", label="steady state")
if critical is not None:
    ax.axvline(critical, color="k", ls="--", label="critical voltage (instantaneous)")
ax.set_xlabel("peak voltage [V]")
ax.set_ylabel("maximum areal strain")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(OUTDIR, "sweep.png"), dpi=100)
print("figures written to", os.path.join(OUTDIR, "fit.png"), "and", os.path.join(OUTDIR, "sweep.png"))
