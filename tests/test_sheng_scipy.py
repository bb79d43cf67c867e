"""The undamped homogeneous membrane with inertia against an independent
integration of the dimensionless equation of Sheng et al. 2014 (eq. 20), as
the DielectricElastomers.jl example integrates it:

    x'' = -c x' + P + Vdc (1 + Vac sin(Omega t))^2 x^3
          - Jm (x - x^-5) / (Jm - 2 x^2 - x^-4 + 3),

x = lambda, P = S / mu (S the nominal dead-load stress sigma_p / lambda_p),
Vdc = eps Phi_dc^2 / (mu L3^2), time in units of sqrt(m / mu). With c = 0,
no Maxwell branch, compliant electrodes and a Gent spring it is viscodea's
force balance with inertia, m lambda lambda'' = (sigma_p/lambda_p) lambda +
eps (V/H0)^2 lambda^4 - sigma_alpha(lambda), divided by mu lambda, with
m = (R0^2/4) rho, R0 = electrode_radius / lambda_p and V = Phi_dc (1 + Vac
sin(omega t)): the bias offset = Phi_dc, the signal amplitude = Phi_dc Vac,
omega = Omega / sqrt(m / mu). The start is at rest on the equilibrium at V(0)
= Phi_dc. Debian's /usr/bin/python3 (scipy)."""
import csv
import json
import math
import os
import subprocess
import tempfile

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

VISCODEA = os.environ.get("VISCODEA_BIN", "build/viscodea")

MU = 24.5e3      # Pa
JM = 110.0
LP = 3.0
H0 = 1e-3        # m
EPS = 4.11e-11   # F/m
RHO = 960.0      # kg/m^3
R_E = 0.01       # electrode radius after prestretch, m
PHI_DC = 2500.0  # V
VAC = 0.3


def gent_sigma(a):
    """equibiaxial Cauchy stress of the Gent spring, Pa"""
    return MU * (a * a - a ** -4) / (1.0 - (2.0 * a * a + a ** -4 - 3.0) / JM)


def sheng_rhs(t, z, p, vdc, vac, omega):
    x, v = z
    drive = vdc * (1.0 + vac * math.sin(omega * t)) ** 2 * x ** 3
    spring = JM * (x - x ** -5) / (JM - 2.0 * x * x - x ** -4 + 3.0)
    return [v, p + drive - spring]


def ini(freq_hz, cycles):
    return f"""[elastomer]
thickness = {H0!r}
prestretch = {LP!r}
permittivity = {EPS!r}
[equilibrium]
model = gent
mu = {MU!r}
jlim = {JM!r}
[electrode]
thickness = 0
[voltage]
waveform = sine
offset = {PHI_DC!r}
amplitude = {PHI_DC * VAC!r}
frequency = {freq_hz!r}
cycles = {cycles}
[geometry]
electrode_radius = {R_E!r}
[inertia]
density = {RHO!r}
[solver]
rtol = 1e-11
atol = 1e-13
"""


def run_case(freq_hz, cycles):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "sheng.ini")
        hist = os.path.join(tmp, "hist.csv")
        with open(path, "w") as f:
            f.write(ini(freq_hz, cycles))
        out = subprocess.run([VISCODEA, "run", path, "--json", "-o", hist], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        res = json.loads(out.stdout)
        with open(hist) as f:
            rows = list(csv.DictReader(f))
    t = np.array([float(r["time_s"]) for r in rows])
    lam = np.array([float(r["stretch"]) for r in rows])
    return res, t, lam


def sheng(t_eval):
    # the dimensional groups of eq. 20
    sigma_p = gent_sigma(LP)
    p = (sigma_p / LP) / MU
    vdc = EPS * PHI_DC ** 2 / (MU * H0 * H0)
    r0 = R_E / LP
    m = 0.25 * r0 * r0 * RHO
    t_unit = math.sqrt(m / MU)
    # at rest on the equilibrium at V(0) = Phi_dc, on the branch from lambda_p
    x0 = brentq(lambda x: sheng_rhs(0.0, [x, 0.0], p, vdc, 0.0, 0.0)[1], LP, 1.5 * LP, xtol=1e-15, rtol=1e-15)
    return x0, t_unit, p, vdc


def test_undamped_membrane_against_sheng_eq20():
    freq = 300.0
    cycles = 6
    res, t, lam = run_case(freq, cycles)
    x0, t_unit, p, vdc = sheng(t)
    omega_dimless = 2.0 * math.pi * freq * t_unit
    sol = solve_ivp(sheng_rhs, (0.0, t[-1] / t_unit), [x0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14,
                    t_eval=t / t_unit, args=(p, vdc, VAC, omega_dimless))
    assert sol.success
    x = sol.y[0]
    # the start: the same equilibrium (an independent root of eq. 20 at rest)
    assert abs(lam[0] - x0) < 1e-12
    err = np.max(np.abs(lam - x))
    swing = np.max(x) - np.min(x)
    print(f"Sheng eq. 20: {len(t)} samples over {cycles} periods, swing {swing:.4f}, max |lambda - x| {err:.3e}")
    assert swing > 0.05  # a real oscillation, not the equilibrium
    assert err < 1e-8 * swing
    # no dissipation: the electrical work of a cycle is its stored change
    for c in res["cycles"]:
        bal = c["electrical_work"] + c["mechanical_work"] - c["stored_energy_change"]
        assert c["dissipation"] == 0.0
        assert abs(bal) < 1e-8 * max(abs(c["electrical_work"]), abs(c["stored_energy_change"]), 1.0)


if __name__ == "__main__":
    test_undamped_membrane_against_sheng_eq20()
