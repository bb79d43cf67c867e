#!/usr/bin/python3
# Run with Debian's interpreter /usr/bin/python3: it has numpy and scipy from
# apt. The `python3` first on PATH is a different build without numpy.
"""Independent Python/scipy reference model of viscodea.

Homogeneous equibiaxial viscoelastic dielectric-elastomer membrane under a
triangular voltage, as fixed by docs/model.md. This file shares no
code with the C library: it exists to cross-check it (tests/test_scipy_reference.py)
and to benchmark it (bench/bench_scipy.py). SI units throughout.

Model
-----
Gent spring at equibiaxial stretch a (neo-Hookean: J = inf):

    sigma(mu, J, a) = mu (a^2 - a^-4) / (1 - (2 a^2 + a^-4 - 3) / J)      [Pa]

The other laws (mooney-rivlin, yeoh, ogden) are written here as their
energies W(lambda1, lambda2, lambda3) only, as the issue states them; the
equibiaxial stress sigma = (a/2) dw/da of w(a) = W(a, a, a^-2) is taken by
complex-step differentiation (exact to rounding), its derivative by
Richardson-extrapolated central differences of that stress. Arruda-Boyce
is Cohen's Pade stress mu zeta (a^2 - a^-4) as the issue writes it. The
initial shear modulus of a branch's spring (its viscosity is tau times
it) is sigma'(1)/6 of that stress. Nothing here comes from the C code's
derivations (docs/model.md).

Force balance (docs/model.md eq. 1', divided by phi1; phi2/phi1 = H2 lp^2 / H0):

    R(lam; xi, V) = A(lam; xi) - c V^2 lam^4 = 0,          c = eps / H0^2  [F/m^3]
    A(lam; xi)    = sigma_a(lam) + sum_b sigma_b(lam/xi_b)
                    + (H2 lp^2/H0) sigma_g(lam/lp) - sigma_p lam/lp       [Pa]
    sigma_p       = sigma_a(lp)                                           [Pa]

Dashpots: d xi_b/dt = (xi_b / eta_b) sigma_b(lam/xi_b), eta_b = tau_b G0_b [Pa s]
(or the viscosity given), G0_b the spring's initial shear modulus.

Finite-linear branches ([branch.NAME] kind = finite-linear, keys mu = G and
tau), as the issue states them: an internal tensor A with
dA/dt = (C^-1 - A)/tau and Cauchy stress G (F A F^T - (A:C)/3 I), relaxed at
the prestretch (A = C^-1 there). The state here is the diagonal of A itself,
(A_11 = A_22, A_33) in the reference frame; the branch's equibiaxial stress
is the in-plane Cauchy stress of that tensor formula under plane stress,
T_11 - T_33, written with 3x3 numpy arrays; its derivatives in lam and A by
complex step.

Numerical method
----------------
The state integrated in time is xi (one dashpot stretch per Maxwell branch);
lam is algebraic (index-1 DAE). At every right-hand-side call lam is solved
from R = 0 by Newton from the last lam found, and accepted only if it lies on
the same increasing piece of the curve V^2 = F(lam) := A(lam; xi)/(c lam^4)
as that guess (i.e. continuous with the past); otherwise a bracketing solve
on that piece is used. The fold (pull-in) of the branch is the first local
maximum of F above the current lam; the run stops when V^2 reaches it. Time
integration: scipy.integrate.solve_ivp, DOP853, rtol 1e-11, atol 1e-13, one
call per smooth piece of the waveform (restart at every kink). Per-cycle
maxima are located with an event on d lam/dt = 0 (dense output), compared
with the values at the kinks.
"""

import argparse
import configparser
import json
import math
import sys
import time

import numpy as np
from scipy import integrate, optimize

DEFAULT_RTOL = 1e-11
DEFAULT_ATOL = 1e-13

# Points of the grid used to scan F(lam) for its first local maximum above the
# current stretch. The scan only has to bracket a sign change of dF/dlam; the
# fold itself is then found by brentq. A max-min pair narrower than one grid
# cell would be missed; nothing in this model comes close to that.
FOLD_SCAN_POINTS = 400

# Smallest relative tolerance scipy.optimize.brentq accepts (4 eps).
_BRENT_RTOL = 4.0 * np.finfo(float).eps


# ---------------------------------------------------------------------------
# Springs
# ---------------------------------------------------------------------------

def gent_stress(mu_Pa, jlim, a):
    """Equibiaxial Cauchy stress of a Gent spring at stretch a, Pa.
    jlim = math.inf gives neo-Hookean. Works on floats and numpy arrays."""
    a2 = a * a
    am4 = 1.0 / (a2 * a2)
    return mu_Pa * (a2 - am4) / (1.0 - (2.0 * a2 + am4 - 3.0) / jlim)


def gent_stress_da(mu_Pa, jlim, a):
    """d sigma / d a of a Gent spring, Pa (quotient rule on N/D)."""
    a2 = a * a
    am4 = 1.0 / (a2 * a2)
    am5 = am4 / a
    num = a2 - am4
    dnum = 2.0 * a + 4.0 * am5
    den = 1.0 - (2.0 * a2 + am4 - 3.0) / jlim
    dden = -(4.0 * a - 4.0 * am5) / jlim
    return mu_Pa * (dnum * den - num * dden) / (den * den)


def gent_limits(jlim):
    """Stretches (a_min < 1 < a_max) where the Gent denominator vanishes,
    i.e. 2 a^2 + a^-4 - 3 = J. (0, inf) for neo-Hookean."""
    if math.isinf(jlim):
        return 0.0, math.inf
    f = lambda a: 2.0 * a * a + a ** -4 - 3.0 - jlim
    a_max = optimize.brentq(f, 1.0, math.sqrt((jlim + 3.0) / 2.0) + 1.0,
                            xtol=1e-15, rtol=_BRENT_RTOL)
    a_min = optimize.brentq(f, 1e-3, 1.0, xtol=1e-15, rtol=_BRENT_RTOL)
    return a_min, a_max


def _invariants(l1, l2, l3):
    """I1 and I2 of the principal stretches."""
    return (l1 * l1 + l2 * l2 + l3 * l3,
            l1 * l1 * l2 * l2 + l2 * l2 * l3 * l3 + l3 * l3 * l1 * l1)


def mooney_rivlin_energy(c10, c01):
    """W = c10 (I1 - 3) + c01 (I2 - 3), J/m^3."""
    def w(l1, l2, l3):
        i1, i2 = _invariants(l1, l2, l3)
        return c10 * (i1 - 3.0) + c01 * (i2 - 3.0)
    return w


def yeoh_energy(c10, c20, c30):
    """W = c10 (I1 - 3) + c20 (I1 - 3)^2 + c30 (I1 - 3)^3, J/m^3."""
    def w(l1, l2, l3):
        x = _invariants(l1, l2, l3)[0] - 3.0
        return c10 * x + c20 * x ** 2 + c30 * x ** 3
    return w


def ogden_energy(terms):
    """W = sum (2 mu/alpha^2)(l1^alpha + l2^alpha + l3^alpha - 3), J/m^3."""
    def w(l1, l2, l3):
        return sum(2.0 * mu / al ** 2 * (l1 ** al + l2 ** al + l3 ** al - 3.0) for mu, al in terms)
    return w


def arruda_boyce_stress(mu, lock):
    """Cohen's Pade form: sigma = mu zeta (a^2 - a^-4), zeta = (lambda_L /
    (3 lambda_bar)) z (3 - z^2)/(1 - z^2), z = lambda_bar / lambda_L,
    lambda_bar = sqrt(I1/3)."""
    def s(a):
        a = np.asarray(a)  # float or complex (complex_derivative)
        i1 = 2.0 * a * a + a ** -4
        lbar = np.sqrt(i1 / 3.0)
        z = lbar / lock
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = lock / (3.0 * lbar) * z * (3.0 - z * z) / (1.0 - z * z)
        out = mu * zeta * (a * a - a ** -4)
        # locked at and beyond z = 1: no stress (NaN), as the Gent limit
        return np.where(np.real(z) < 1.0, out, np.nan)
    return s


def complex_derivative(f):
    """f'(a) by complex step, for an f written for complex arguments."""
    h = 1e-30

    def d(a):
        return np.imag(f(np.asarray(a, dtype=float) + 1j * h)) / h
    return d


def equibiaxial_stress(energy):
    """sigma(a) = (a/2) d/da W(a, a, a^-2) by complex step, Pa."""
    h = 1e-30

    def s(a):
        if np.ndim(a) == 0:  # Python complex arithmetic: 10x faster on scalars
            a = float(a)
            z = complex(a, h)
            return 0.5 * a * energy(z, z, z ** -2).imag / h
        a = np.asarray(a, dtype=float)
        z = a + 1j * h
        return 0.5 * a * np.imag(energy(z, z, z ** -2)) / h
    return s


def derivative(f, richardson=False):
    """f'(a) by central differences: step 1e-5 a (error ~1e-10 relative,
    enough for Newton and the fold scan), or Richardson-extrapolated with
    step 1e-3 a (O(h^4), ~1e-12: the initial shear modulus)."""
    def d(a):
        if np.ndim(a) != 0:
            a = np.asarray(a, dtype=float)
        if not richardson:
            h = 1e-5 * a
            return (f(a + h) - f(a - h)) / (2.0 * h)
        h = 1e-3 * a
        d1 = (f(a + h) - f(a - h)) / (2.0 * h)
        d2 = (f(a + 0.5 * h) - f(a - 0.5 * h)) / h
        return (4.0 * d2 - d1) / 3.0
    return d


class Spring:
    """A spring: model 'gent' or 'neo-hookean' (mu in Pa, jlim
    dimensionless) by their closed forms; 'mooney-rivlin' (c10, c01),
    'yeoh' (c10, c20, c30), 'ogden' (mu1, alpha1, ... mu6, alpha6) from
    their energies, 'arruda-boyce' (mu, lambda_lock) from Cohen's stress."""

    def __init__(self, section, where):
        model = str(section.get("model", "gent")).strip().lower()
        num = lambda k, default=None: float(section[k]) if k in section else default
        self.jlim = math.inf
        if model in ("gent", "neo-hookean", "neohookean", "neo_hookean"):
            self.mu_Pa = float(section["mu"])
            if model == "gent":
                self.jlim = float(section["jlim"])
            if not (self.mu_Pa > 0.0 and self.jlim > 0.0):
                raise ValueError(f"[{where}] needs mu > 0 and jlim > 0")
            self._stress = lambda a: gent_stress(self.mu_Pa, self.jlim, a)
            self._stress_da = lambda a: gent_stress_da(self.mu_Pa, self.jlim, a)
        else:
            if model == "mooney-rivlin":
                self._stress = equibiaxial_stress(mooney_rivlin_energy(num("c10"), num("c01")))
            elif model == "yeoh":
                self._stress = equibiaxial_stress(yeoh_energy(num("c10"), num("c20", 0.0), num("c30", 0.0)))
            elif model == "ogden":
                terms = []
                while f"mu{len(terms) + 1}" in section:
                    p = len(terms) + 1
                    terms.append((num(f"mu{p}"), num(f"alpha{p}")))
                self._stress = equibiaxial_stress(ogden_energy(terms))
            elif model == "arruda-boyce":
                lock = num("lambda_lock")
                stress = arruda_boyce_stress(num("mu"), lock)
                self._stress = lambda a, f=stress: np.real(f(a))
                self._stress_da = complex_derivative(stress)
                # locked where I1 = 3 lambda_L^2: the Gent limit J = 3 lambda_L^2 - 3
                self.jlim = 3.0 * lock * lock - 3.0
            else:
                raise ValueError(f"[{where}] model: unknown spring model {model!r}")
            if model != "arruda-boyce":
                # the energy laws have no lock: the differences cross none
                self._stress_da = derivative(self._stress)
            # initial shear modulus: sigma'(1) = 6 G0 (equibiaxial, incompressible)
            if model == "arruda-boyce":
                self.mu_Pa = float(self._stress_da(1.0)) / 6.0
            else:
                self.mu_Pa = float(derivative(self._stress, richardson=True)(1.0)) / 6.0
        self.a_min, self.a_max = gent_limits(self.jlim)

    def stress(self, a):
        return self._stress(a)

    def stress_da(self, a):
        return self._stress_da(a)


# ---------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------

def read_ini(path):
    """Read a viscodea INI file into the nested params dict (values as text;
    Model converts them). ';' and '#' start comments, also at the end of a
    line. Sections other than those the model uses (e.g. [solver]) are kept
    and ignored by Model."""
    cp = configparser.ConfigParser(comment_prefixes=(";", "#"),
                                   inline_comment_prefixes=(";", "#"),
                                   interpolation=None)
    with open(path, encoding="utf-8") as fh:
        cp.read_file(fh)
    return {name: {k: v.strip() for k, v in cp[name].items()}
            for name in cp.sections()}


def apply_set(params, dotted, value):
    """params["section"]["key"] = value for dotted = "section.key" (the last
    dot separates the key, so "branch.beta.tau" works)."""
    section, _, key = dotted.rpartition(".")
    if not section or not key:
        raise ValueError(f"--set needs section.key=value, got {dotted!r}")
    params.setdefault(section, {})[key] = value


class FiniteLinear:
    """A finite-linear branch: G (Pa), tau (s); its state is (A_11, A_33)."""

    nstates = 2

    def __init__(self, section, where):
        self.G_Pa = float(section["mu"])
        self.tau_s = float(section["tau"])
        if not (self.G_Pa > 0.0 and self.tau_s > 0.0):
            raise ValueError(f"[{where}] needs mu > 0 and tau > 0")

    def stress(self, lam, a):
        """T_11 - T_33 of T = G (F A F^T - (A:C)/3 I), F = diag(lam, lam, lam^-2),
        A = diag(a0, a0, a1), C = F^T F; lam (a number or an array) and a may
        be complex (complex step). F and A are diagonal, so every product is:
        (F A F^T)_ii = F_ii^2 A_ii, A:C = sum_i A_ii C_ii."""
        f = (lam, lam, lam ** -2)
        d = (a[0], a[0], a[1])
        fafT = [f[i] * d[i] * f[i] for i in range(3)]
        a_c = sum(d[i] * f[i] * f[i] for i in range(3))
        T = [self.G_Pa * (fafT[i] - a_c / 3.0) for i in range(3)]
        return T[0] - T[2]

    def rates(self, lam, a):
        """dA/dt = (C^-1 - A)/tau on the diagonal, 1/s."""
        return [(lam ** -2 - a[0]) / self.tau_s, (lam ** 4 - a[1]) / self.tau_s]

    def rest(self, lp):
        """A = C^-1 of the prestretch."""
        return [lp ** -2, lp ** 4]


def _cstep(f, x):
    """f'(x) by complex step (x a number or an array)."""
    h = 1e-30
    return np.imag(f(np.asarray(x, dtype=float) + 1j * h)) / h


class Model:
    """Physical parameters, derived constants and the equilibrium solver."""

    def __init__(self, params):
        el = params["elastomer"]
        self.H0_m = float(el["thickness"])              # unstretched DE thickness, m
        self.lp = float(el["prestretch"])               # equibiaxial prestretch
        if "relative_permittivity" in el:               # permittivity, F/m
            self.eps_F_per_m = float(el["relative_permittivity"]) * 8.8541878128e-12
        else:
            self.eps_F_per_m = float(el["permittivity"])
        self.c = self.eps_F_per_m / self.H0_m ** 2      # eps/H0^2, F/m^3 (Pa/V^2)

        self.alpha = Spring(params["equilibrium"], "equilibrium")
        self.sigma_p_Pa = self.alpha.stress(self.lp)     # prestress, held constant

        # Branches, in file order: maxwell (a Spring and a dashpot, one
        # state xi) or finite-linear (two states, the diagonal of A).
        self.branch_names = []
        self.branches = []     # Spring objects (maxwell)
        self.eta_Pa_s = []     # dashpot viscosities tau * G0 (or given), Pa s
        self.fl = []           # FiniteLinear branches
        self.layout = []       # per branch in file order: ("m", index) or ("f", index)
        for name, sec in params.items():
            if name.startswith("branch.") and str(sec.get("kind", "maxwell")).strip() == "finite-linear":
                self.branch_names.append(name[len("branch."):])
                self.layout.append(("f", len(self.fl)))
                self.fl.append(FiniteLinear(sec, name))
                continue
            if name.startswith("branch."):
                self.layout.append(("m", len(self.branches)))
                s = Spring(sec, name)
                if "viscosity" in sec:
                    eta = float(sec["viscosity"])
                else:
                    eta = float(sec["tau"]) * s.mu_Pa
                if not eta > 0.0:
                    raise ValueError(f"[{name}] tau (or viscosity) must be > 0")
                self.branch_names.append(name[len("branch."):])
                self.branches.append(s)
                self.eta_Pa_s.append(eta)
        self.nb = len(self.branches)
        # the state: the maxwell branches' xi, then two per finite-linear branch
        self.nstates = self.nb + FiniteLinear.nstates * len(self.fl)

        # Electrode layer: weight phi2/phi1 = H2 lp^2 / H0; none if H2 = 0.
        elec = params.get("electrode", {})
        self.H2_m = float(elec.get("thickness", 0.0))
        self.w_g = self.H2_m * self.lp ** 2 / self.H0_m
        self.gamma = Spring(elec, "electrode") if self.w_g > 0.0 else None

        v = params["voltage"]
        wave = str(v.get("waveform", "triangle")).strip().lower()
        if wave != "triangle":
            raise ValueError(f"[voltage] waveform {wave!r}: only triangle")
        self.peak_V = float(v["peak"])                   # V
        self.ramp_V_per_s = float(v["ramp"])             # V/s
        self.cycles = int(float(v["cycles"]))
        self.period_s = 2.0 * self.peak_V / self.ramp_V_per_s
        self.reset_stats()

    def reset_stats(self):
        self.nfev = 0          # right-hand-side evaluations (all solve_ivp calls)
        self._lam_guess = self.lp

    # -- mechanics -----------------------------------------------------------

    def initial_state(self):
        """The relaxed rest state: xi = lp, A = C^-1 of the prestretch."""
        y = [self.lp] * self.nb
        for f in self.fl:
            y += f.rest(self.lp)
        return np.asarray(y, float)

    def _fl_state(self, y, k):
        """Finite-linear branch k's (A_11, A_33) in the state y."""
        i = self.nb + FiniteLinear.nstates * k
        return y[i:i + FiniteLinear.nstates]

    def _fl_terms(self, lam, y):
        """Per finite-linear branch: (branch, its state, stress, dstress/dlam)."""
        out = []
        for k, f in enumerate(self.fl):
            a = self._fl_state(y, k)
            s = np.real(f.stress(lam, a))
            ds = _cstep(lambda l: f.stress(l, a), lam)
            if np.ndim(lam) == 0:
                s, ds = float(s), float(ds)
            out.append((f, a, s, ds))
        return out

    def mech(self, lam, xi):
        """A(lam; xi) (Pa) and dA/dlam (Pa). lam: float or numpy array."""
        A = self.alpha.stress(lam) - self.sigma_p_Pa * lam / self.lp
        dA = self.alpha.stress_da(lam) - self.sigma_p_Pa / self.lp
        for s, x in zip(self.branches, xi):
            a = lam / x
            A = A + s.stress(a)
            dA = dA + s.stress_da(a) / x
        for _, _, s, ds in self._fl_terms(lam, xi):
            A = A + s
            dA = dA + ds
        if self.gamma is not None:
            a = lam / self.lp
            A = A + self.w_g * self.gamma.stress(a)
            dA = dA + self.w_g * self.gamma.stress_da(a) / self.lp
        return A, dA

    def lam_bounds(self, xi):
        """Open interval of lam where every spring is inside its Gent limits."""
        lo = self.alpha.a_min
        hi = self.alpha.a_max
        for s, x in zip(self.branches, xi):
            lo = max(lo, s.a_min * x)
            hi = min(hi, s.a_max * x)
        if self.gamma is not None:
            lo = max(lo, self.gamma.a_min * self.lp)
            hi = min(hi, self.gamma.a_max * self.lp)
        return lo, hi

    def dF_sign(self, lam, xi):
        """G = lam dA/dlam - 4 A: same sign as dF/dlam, F = A/(c lam^4)."""
        A, dA = self.mech(lam, xi)
        return lam * dA - 4.0 * A

    def F(self, lam, xi):
        """V^2 on the equilibrium curve at fixed xi, V^2."""
        return self.mech(lam, xi)[0] / (self.c * lam ** 4)

    def fold_above(self, lam, xi):
        """First local maximum of F above lam at fixed xi: (lam_fold, F_max),
        or (None, inf) when F increases up to the Gent limit."""
        lo_b, hi_b = self.lam_bounds(xi)
        # Neo-Hookean springs have no upper limit; F -> 0 eventually, so the
        # maximum lies well below 50 lam.
        upper = min(hi_b * (1.0 - 1e-12), 50.0 * lam)
        if self.dF_sign(lam, xi) <= 0.0:
            return lam, self.F(lam, xi)
        grid = np.linspace(lam, upper, FOLD_SCAN_POINTS)
        g = self.dF_sign(grid, xi)
        bad = np.nonzero(~(g > 0.0))[0]  # also catches NaN
        if bad.size == 0:
            return None, math.inf
        i = bad[0]
        lf = optimize.brentq(lambda l: self.dF_sign(l, xi), grid[i - 1], grid[i],
                             xtol=1e-15, rtol=_BRENT_RTOL, maxiter=200)
        return lf, self.F(lf, xi)

    def local_min_below(self, lam, xi):
        """Lower end of the increasing piece of F containing lam: the first
        local minimum of F below lam, or the lower Gent limit."""
        lo_b, _ = self.lam_bounds(xi)
        lower = max(lo_b * (1.0 + 1e-12), 0.02 * lam)
        grid = np.linspace(lam, lower, FOLD_SCAN_POINTS)
        g = self.dF_sign(grid, xi)
        bad = np.nonzero(~(g > 0.0))[0]
        if bad.size == 0:
            return lower
        i = bad[0]
        if i == 0:
            return lam
        return optimize.brentq(lambda l: self.dF_sign(l, xi), grid[i], grid[i - 1],
                               xtol=1e-15, rtol=_BRENT_RTOL, maxiter=200)

    def solve_lam(self, xi, V, guess):
        """Equilibrium stretch at dashpot stretches xi and voltage V (V), on the
        increasing piece of F that contains guess. Returns (lam, past_fold):
        past_fold is True when V^2 exceeds the fold of that piece, and then
        lam is the fold stretch (a clamp; the caller must stop there)."""
        cV2 = self.c * V * V
        lam = guess
        ok = False
        for _ in range(60):
            A, dA = self.mech(lam, xi)
            r = A - cV2 * lam ** 4
            dr = dA - 4.0 * cV2 * lam ** 3
            if not dr > 0.0:        # at or past a fold, or NaN: bracket instead
                break
            step = r / dr
            lam_new = lam - step
            if not lam_new > 0.0:
                break
            lam = lam_new
            if abs(step) <= 1e-14 * lam:
                # one more step for the last bits
                A, dA = self.mech(lam, xi)
                lam -= (A - cV2 * lam ** 4) / (dA - 4.0 * cV2 * lam ** 3)
                ok = True
                break
        if ok and lam != guess:
            # Continuity: F must increase all the way from guess to the root,
            # otherwise Newton crossed a fold and landed on another branch.
            pts = np.linspace(min(lam, guess), max(lam, guess), 7)
            ok = bool(np.all(self.dF_sign(pts, xi) > 0.0))
        if ok:
            return lam, False
        return self._solve_lam_bracket(xi, V, guess)

    def branch_piece(self, xi, guess):
        """The increasing piece [lo, hi] of F(.; xi) that holds the branch the
        stretch guess came from. If guess lies on a decreasing piece (a stale
        guess from before xi moved, or a point past the fold), the branch is
        the increasing piece just below it. Returns (lo, hi, F(hi)); hi is the
        fold, or the Gent limit with F(hi) = inf."""
        lo_b, hi_b = self.lam_bounds(xi)
        guess = min(max(guess, lo_b * (1.0 + 1e-9)), hi_b * (1.0 - 1e-9))
        if self.dF_sign(guess, xi) > 0.0:
            hi, fmax = self.fold_above(guess, xi)
            if hi is None:
                hi = hi_b * (1.0 - 1e-12)
            return self.local_min_below(guess, xi), hi, fmax
        lower = max(lo_b * (1.0 + 1e-12), 0.02 * guess)
        grid = np.linspace(guess, lower, FOLD_SCAN_POINTS)
        good = np.nonzero(self.dF_sign(grid, xi) > 0.0)[0]
        if good.size == 0:
            raise RuntimeError(f"no increasing piece of F below {guess}")
        i = good[0]
        hi = optimize.brentq(lambda l: self.dF_sign(l, xi), grid[i], grid[i - 1],
                             xtol=1e-15, rtol=_BRENT_RTOL, maxiter=200)
        return self.local_min_below(grid[i], xi), hi, self.F(hi, xi)

    def _solve_lam_bracket(self, xi, V, guess):
        lo, hi, fmax = self.branch_piece(xi, guess)
        V2 = V * V
        if V2 >= fmax:
            return hi, True
        rfun = lambda l: self.mech(l, xi)[0] - self.c * V2 * l ** 4
        if rfun(lo) > 0.0:
            raise RuntimeError("equilibrium lies below the current branch "
                               f"(V={V}, xi={list(xi)}, guess={guess})")
        if lo == hi:
            return lo, False
        return optimize.brentq(rfun, lo, hi, xtol=1e-15, rtol=_BRENT_RTOL,
                               maxiter=200), False

    def lam_at(self, xi, V):
        """solve_lam continuing from the last stretch found (cached)."""
        lam, past = self.solve_lam(xi, V, self._lam_guess)
        self._lam_guess = lam
        return lam, past

    def xi_rate(self, lam, xi):
        """d xi_b / dt = xi_b sigma_b(lam/xi_b) / eta_b, 1/s; then the
        finite-linear branches' dA/dt."""
        out = [x * s.stress(lam / x) / eta
               for s, x, eta in zip(self.branches, xi, self.eta_Pa_s)]
        for k, f in enumerate(self.fl):
            out += f.rates(lam, self._fl_state(xi, k))
        return out

    def lam_rate(self, lam, xi, V, dVdt):
        """d lam/dt on the equilibrium branch (implicit differentiation of R),
        1/s:  R_lam lam' = -(sum_b R_xi_b xi_b' + R_V V')."""
        _, dA = self.mech(lam, xi)
        R_lam = dA - 4.0 * self.c * V * V * lam ** 3
        num = 2.0 * self.c * V * dVdt * lam ** 4
        for s, x, eta in zip(self.branches, xi, self.eta_Pa_s):
            a = lam / x
            # R_xi = -sigma_b'(a) a / xi ;  xi' = xi sigma_b(a) / eta
            num += s.stress_da(a) * a * s.stress(a) / eta
        for k, f in enumerate(self.fl):
            st = np.asarray(self._fl_state(xi, k), float)
            rates = f.rates(lam, st)
            for i in range(FiniteLinear.nstates):
                def s_of(ai, i=i):
                    v = st.astype(complex)
                    v[i] = ai
                    return f.stress(lam, v)
                num -= float(_cstep(s_of, st[i])) * rates[i]
        return num / R_lam

    def strain(self, lam):
        """Areal strain relative to the prestretched, voltage-off state."""
        return (lam / self.lp) ** 2 - 1.0


# ---------------------------------------------------------------------------
# Time integration
# ---------------------------------------------------------------------------

class _Segment:
    """One smooth piece of the triangle: V = V0 + dVdt (t - t0) on [t0, t1]."""

    def __init__(self, t0, t1, V0, dVdt, cycle):
        self.t0, self.t1, self.V0, self.dVdt, self.cycle = t0, t1, V0, dVdt, cycle

    def V(self, t):
        return max(self.V0 + self.dVdt * (t - self.t0), 0.0)


def _cycle_segments(m, k):
    """The two pieces of cycle k (1-based): ramp up, ramp down."""
    t0 = (k - 1) * m.period_s
    th = t0 + 0.5 * m.period_s
    return (_Segment(t0, th, 0.0, m.ramp_V_per_s, k),
            _Segment(th, k * m.period_s, m.peak_V, -m.ramp_V_per_s, k))


def _integrate(m, seg, xi0, t_end, rtol, atol, events=(), dense=False):
    """solve_ivp on the dashpot stretches over [seg.t0, t_end]."""
    if m.nstates == 0:
        raise ValueError("a model without Maxwell branches has no dynamics")

    def rhs(t, y):
        lam, _ = m.lam_at(y, seg.V(t))
        return m.xi_rate(lam, y)

    sol = integrate.solve_ivp(rhs, (seg.t0, t_end), np.asarray(xi0, float),
                              method="DOP853", rtol=rtol, atol=atol,
                              events=list(events) or None, dense_output=dense)
    m.nfev += sol.nfev
    if sol.status < 0:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol


def _fold_margin(m, seg, t, y):
    """F_max(xi) - V^2 (V^2): positive while the branch still exists."""
    lam, past = m.lam_at(y, seg.V(t))
    _, fmax = m.fold_above(lam, y)
    if past:  # lam is clamped at the fold: make sure the sign says so
        return min(fmax - seg.V(t) ** 2, -1e-300)
    if math.isinf(fmax):  # F rises to the Gent limit: no fold
        return 1e300
    return fmax - seg.V(t) ** 2


def _locate_fold(m, seg, sol, rtol, atol):
    """Refine the fold time found by the event: root find in t of
    F_max(xi(t)) - V(t)^2, where xi(t) comes from a fresh integration that
    ends exactly at t (so no right-hand side evaluated past the fold enters),
    started from an accepted step point before the event.
    Returns (t_fold (s), xi at t_fold, stretch at the fold)."""
    t_ev = float(sol.t_events[0][0])
    before = sol.t[sol.t < t_ev]
    ts = float(before[-2] if before.size >= 2 else before[-1])
    xs = sol.sol(ts)
    lam_s, past = m.solve_lam(xs, seg.V(ts), m._lam_seg_start)
    if past:
        raise RuntimeError("fold refinement started past the fold")
    memo = {}

    def state(t):
        if t not in memo:
            if t <= ts:
                memo[t] = xs
            else:
                sub = _Segment(ts, t, seg.V(ts), seg.dVdt, seg.cycle)
                m._lam_guess = lam_s
                memo[t] = _integrate(m, sub, xs, t, rtol, atol).y[:, -1]
        return memo[t]

    def margin(t):
        m._lam_guess = lam_s
        return _fold_margin(m, seg, t, state(t))

    # bracket [a, b] with margin(a) > 0 >= margin(b)
    a = ts
    b = min(t_ev + 1e-6 * max(1.0, t_ev - ts), seg.t1)
    while margin(b) > 0.0 and b < seg.t1:
        b = min(seg.t1, b + 2.0 * (b - a))
    if margin(b) > 0.0:
        raise RuntimeError("could not bracket the fold time")
    t_f = optimize.brentq(margin, a, b, xtol=1e-12, rtol=1e-15, maxiter=200)
    x_f = state(t_f)
    # The stretch at the fold: first maximum of F(.; xi(t_f)) above a point of
    # the branch safely below it (the branch at xi(t_f) and the voltage V(ts)).
    lam_b, past = m.solve_lam(x_f, seg.V(ts), lam_s)
    if past:
        raise RuntimeError("fold refinement: branch lost below the fold")
    lam_f, _ = m.fold_above(lam_b, x_f)
    return t_f, x_f, lam_f


def _run_cycle(m, xi0, lam0, k, rtol, atol):
    """Integrate cycle k from dashpot stretches xi0 (and stretch lam0 at V=0).
    Returns a dict with xi_end, lam_end, max_strain, time_of_max,
    residual_strain, and instability (None or a dict)."""
    xi = np.asarray(xi0, float)
    lam = lam0
    best_s, best_t = m.strain(lam), (k - 1) * m.period_s
    for seg in _cycle_segments(m, k):
        m._lam_guess = lam
        m._lam_seg_start = lam

        def ev_fold(t, y, seg=seg):
            return _fold_margin(m, seg, t, y)
        ev_fold.terminal = True
        ev_fold.direction = -1

        def ev_max(t, y, seg=seg):
            l, _ = m.lam_at(y, seg.V(t))
            return m.lam_rate(l, y, seg.V(t), seg.dVdt)
        ev_max.terminal = False
        ev_max.direction = -1      # + to -: a local maximum of lam

        sol = _integrate(m, seg, xi, seg.t1, rtol, atol,
                         events=(ev_fold, ev_max), dense=True)

        if sol.status == 1:  # the fold was reached
            t_f, _, lam_f = _locate_fold(m, seg, sol, rtol, atol)
            return {"instability": {"time": t_f, "voltage": seg.V(t_f),
                                    "stretch": lam_f, "strain": m.strain(lam_f),
                                    "cycle": k}}

        # Candidates for the cycle maximum: local maxima inside the piece.
        for t_e, y_e in zip(sol.t_events[1], sol.y_events[1]):
            m._lam_guess = lam
            l_e, _ = m.lam_at(y_e, seg.V(t_e))
            if m.strain(l_e) > best_s:
                best_s, best_t = m.strain(l_e), float(t_e)
        # ... and the end of the piece (the peak kink, the cycle end).
        xi = sol.y[:, -1]
        lam, past = m.lam_at(xi, seg.V(seg.t1))
        if past:
            raise RuntimeError("past the fold without the event firing")
        if m.strain(lam) > best_s:
            best_s, best_t = m.strain(lam), seg.t1
    return {"instability": None, "xi_end": xi, "lam_end": lam,
            "max_strain": best_s, "time_of_max": best_t,
            "residual_strain": m.strain(lam)}


def simulate(params, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, model=None):
    """Run all cycles of params. Returns {"cycles": [{"cycle", "max_strain",
    "time_of_max" (s, from t=0), "residual_strain"}, ...], "instability":
    None or {"time" (s), "voltage" (V), "stretch", "strain", "cycle"},
    "nfev": right-hand-side evaluations}."""
    m = model or Model(params)
    m.reset_stats()
    xi = m.initial_state()
    lam = m.lp
    out = {"cycles": [], "instability": None}
    for k in range(1, m.cycles + 1):
        r = _run_cycle(m, xi, lam, k, rtol, atol)
        if r["instability"] is not None:
            out["instability"] = r["instability"]
            break
        out["cycles"].append({"cycle": k, "max_strain": r["max_strain"],
                              "time_of_max": r["time_of_max"],
                              "residual_strain": r["residual_strain"]})
        xi, lam = r["xi_end"], r["lam_end"]
    out["nfev"] = m.nfev
    return out


def steady_state(params, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, model=None):
    """Periodic steady state: the fixed point xi* = P(xi*) of the one-cycle map
    P: xi(0) -> xi(T) (V = 0 at both ends), by scipy.optimize.root (hybr)
    started from P(lp). Returns {"steady_max_strain", "steady_residual_strain",
    "steady_time_of_max" (s from the cycle start), "xi", "map_residual",
    "nfev"}. Raises RuntimeError when the limit cycle meets the fold."""
    m = model or Model(params)
    m.reset_stats()

    def one_cycle(xi0):
        lam0, past = m.solve_lam(xi0, 0.0, m.lp)
        if past:
            raise RuntimeError("no equilibrium at V = 0")
        r = _run_cycle(m, xi0, lam0, 1, rtol, atol)
        if r["instability"] is not None:
            raise RuntimeError("the cycle map meets the fold: no steady state")
        return r

    x0 = one_cycle(m.initial_state())["xi_end"]
    # Forward-difference Jacobian with step sqrt(1e-12)*|x| = 1e-6 |x|: well
    # above the ~1e-11 noise of one cycle map evaluation.
    sol = optimize.root(lambda x: one_cycle(x)["xi_end"] - x, x0, method="hybr",
                        options={"xtol": 1e-14, "eps": 1e-12})
    r = one_cycle(sol.x)
    res = float(np.max(np.abs(r["xi_end"] - sol.x)))
    if not (sol.success or res < 1e-10):
        raise RuntimeError(f"steady state not found: {sol.message}")
    return {"steady_max_strain": r["max_strain"],
            "steady_residual_strain": r["residual_strain"],
            "steady_time_of_max": r["time_of_max"],
            "xi": [float(x) for x in sol.x], "map_residual": res,
            "nfev": m.nfev}


def run_all(params, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, steady=True):
    """simulate + steady_state, merged into the C CLI's JSON layout."""
    out = simulate(params, rtol, atol)
    cyc = out["cycles"]
    out["first_max_strain"] = cyc[0]["max_strain"] if cyc else None
    out["last_max_strain"] = cyc[-1]["max_strain"] if cyc else None
    out["steady_max_strain"] = out["steady_residual_strain"] = None
    out["shift"] = None
    if steady and out["instability"] is None:
        try:
            st = steady_state(params, rtol, atol)
        except RuntimeError as exc:
            out["steady_note"] = str(exc)
        else:
            out["steady_max_strain"] = st["steady_max_strain"]
            out["steady_residual_strain"] = st["steady_residual_strain"]
            out["steady_map_residual"] = st["map_residual"]
            if cyc:
                out["shift"] = st["steady_max_strain"] - cyc[0]["max_strain"]
    return out


def self_check(params, steady=True):
    """Accuracy estimate: rerun at 100x tighter tolerances and report the
    largest differences. The default run is accurate to about this much."""
    a = run_all(params, DEFAULT_RTOL, DEFAULT_ATOL, steady)
    b = run_all(params, DEFAULT_RTOL * 1e-2, DEFAULT_ATOL * 1e-2, steady)
    d = {"rtol": [DEFAULT_RTOL, DEFAULT_RTOL * 1e-2]}
    if a["cycles"]:
        d["max_strain"] = max(abs(x["max_strain"] - y["max_strain"])
                              for x, y in zip(a["cycles"], b["cycles"]))
        d["residual_strain"] = max(abs(x["residual_strain"] - y["residual_strain"])
                                   for x, y in zip(a["cycles"], b["cycles"]))
        d["time_of_max_s"] = max(abs(x["time_of_max"] - y["time_of_max"])
                                 for x, y in zip(a["cycles"], b["cycles"]))
    for key in ("steady_max_strain", "steady_residual_strain"):
        if a[key] is not None and b[key] is not None:
            d[key] = abs(a[key] - b[key])
    if a["instability"] and b["instability"]:
        for key in ("time", "voltage", "stretch"):
            d["instability_" + key] = abs(a["instability"][key]
                                          - b["instability"][key])
    return d


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ini", help="viscodea INI file")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override a key (repeatable)")
    ap.add_argument("--rtol", type=float, default=DEFAULT_RTOL)
    ap.add_argument("--atol", type=float, default=DEFAULT_ATOL)
    ap.add_argument("--no-steady", action="store_true",
                    help="skip the periodic steady state")
    ap.add_argument("--self-check", action="store_true",
                    help="compare against a 100x tighter run; print the differences")
    args = ap.parse_args(argv)
    params = read_ini(args.ini)
    for s in args.set:
        key, eq, val = s.partition("=")
        if not eq:
            ap.error(f"--set needs SECTION.KEY=VALUE, got {s!r}")
        apply_set(params, key.strip(), val.strip())
    t0 = time.perf_counter()
    if args.self_check:
        out = self_check(params, not args.no_steady)
    else:
        out = run_all(params, args.rtol, args.atol, not args.no_steady)
    out["seconds"] = time.perf_counter() - t0
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
