/* The finite-linear branch: stresses, rates, energy and dissipation in the
 * prestretched frame (branch_fl.h; docs/model.md, "Finite-linear
 * branches"). Every derivative is analytic. */
#include "branch_fl.h"

#include <math.h>

void vsc_fl_init(vsc_fl *f, const vsc_branch *br, double lp) {
  f->g_Pa = br->spring.mu_Pa;
  f->inv_tau = 1.0 / vsc_branch_tau_s(br);
  f->lp = lp;
}

void vsc_fl_rest(double *z, int n) {
  for (int i = 0; i < n; i++) {
    z[i] = 1.0;
  }
}

/* x - 1 - ln x, >= 0, 0 at x = 1 (written so that it keeps its absolute
 * accuracy there). */
static double phi(double x) { return (x - 1.0) - log1p(x - 1.0); }

/* (x - 1)^2 / x and its derivative 1 - 1/x^2. */
static double h(double x) { return (x - 1.0) * (x - 1.0) / x; }
static double dh(double x) { return 1.0 - 1.0 / (x * x); }

int vsc_fl_stress(const vsc_fl *f, double lam, const double *z, double *sigma, double *d1, double *d2, double *ds_dz) {
  if (!(lam > 0.0) || !(z[0] > 0.0) || !(z[1] > 0.0)) {
    return -1;
  }
  const double r = lam / f->lp;
  const double r2 = r * r;
  const double rm4 = 1.0 / (r2 * r2);
  const double x = r2 * z[0];
  const double x3 = rm4 * z[1];
  const double g = f->g_Pa;
  *sigma = g * (x - x3);
  if (d1) {
    *d1 = g * (2.0 * x + 4.0 * x3) / lam;
  }
  if (d2) {
    *d2 = g * (2.0 * x - 20.0 * x3) / (lam * lam);
  }
  if (ds_dz) {
    ds_dz[0] = g * r2;
    ds_dz[1] = -g * rm4;
  }
  return 0;
}

void vsc_fl_rates(const vsc_fl *f, double lam, const double *z, double *rate, double *drate_dlam) {
  const double r = lam / f->lp;
  const double r2 = r * r;
  const double rm2 = 1.0 / r2;
  const double r4 = r2 * r2;
  rate[0] = (rm2 - z[0]) * f->inv_tau;
  rate[1] = (r4 - z[1]) * f->inv_tau;
  if (drate_dlam) {
    drate_dlam[0] = -2.0 * rm2 * f->inv_tau / lam;
    drate_dlam[1] = 4.0 * r4 * f->inv_tau / lam;
  }
}

double vsc_fl_energy(const vsc_fl *f, double lam, const double *z) {
  if (!(lam > 0.0) || !(z[0] > 0.0) || !(z[1] > 0.0)) {
    return NAN;
  }
  const double r2 = (lam / f->lp) * (lam / f->lp);
  const double x = r2 * z[0];
  const double x3 = z[1] / (r2 * r2);
  return 0.5 * f->g_Pa * (2.0 * phi(x) + phi(x3));
}

double vsc_fl_dissipation(const vsc_fl *f, double lam, const double *z, double *dd_dlam, double *dd_dz) {
  const double r2 = (lam / f->lp) * (lam / f->lp);
  const double rm4 = 1.0 / (r2 * r2);
  const double x = r2 * z[0];
  const double x3 = rm4 * z[1];
  const double k = f->g_Pa * f->inv_tau;
  /* two in-plane components and the thickness one: (G/(2 tau)) sum h(x_i) */
  if (dd_dlam) {
    *dd_dlam = 2.0 * k * (dh(x) * x - dh(x3) * x3) / lam;
  }
  if (dd_dz) {
    dd_dz[0] = k * dh(x) * r2;
    dd_dz[1] = 0.5 * k * dh(x3) * rm4;
  }
  return k * (h(x) + 0.5 * h(x3));
}

/* x_i = r_i^2 z_i of the principal stretches (l1, l2, 1/(l1 l2)). */
static int xs(const vsc_fl *f, double l1, double l2, const double *z, double *x, double *r2) {
  if (!(l1 > 0.0) || !(l2 > 0.0) || !(z[0] > 0.0) || !(z[1] > 0.0) || !(z[2] > 0.0)) {
    return -1;
  }
  const double lp2 = f->lp * f->lp;
  r2[0] = l1 * l1 / lp2;
  r2[1] = l2 * l2 / lp2;
  r2[2] = 1.0 / (r2[0] * r2[1]); /* (lambda_3 lp^2)^2 */
  for (int i = 0; i < 3; i++) {
    x[i] = r2[i] * z[i];
  }
  return 0;
}

int vsc_fl_eval2(const vsc_fl *f, double l1, double l2, const double *z, double *w1, double *w2) {
  double x[3];
  double r2[3];
  if (xs(f, l1, l2, z, x, r2) != 0) {
    return -1;
  }
  const double g = f->g_Pa;
  w1[0] = g * (x[0] - x[2]) / l1;
  w1[1] = g * (x[1] - x[2]) / l2;
  if (w2) {
    w2[0] = g * (x[0] + 3.0 * x[2]) / (l1 * l1);
    w2[1] = 2.0 * g * x[2] / (l1 * l2);
    w2[2] = g * (x[1] + 3.0 * x[2]) / (l2 * l2);
  }
  return 0;
}

int vsc_fl_energy2(const vsc_fl *f, double l1, double l2, const double *z, double *w_J_per_m3) {
  double x[3];
  double r2[3];
  if (xs(f, l1, l2, z, x, r2) != 0) {
    return -1;
  }
  *w_J_per_m3 = 0.5 * f->g_Pa * (phi(x[0]) + phi(x[1]) + phi(x[2]));
  return 0;
}

void vsc_fl_rates2(const vsc_fl *f, double l1, double l2, const double *z, double *rate, double *dsdt,
                   double *diss_W_per_m3) {
  double x[3];
  double r2[3];
  const double lp2 = f->lp * f->lp;
  r2[0] = l1 * l1 / lp2;
  r2[1] = l2 * l2 / lp2;
  r2[2] = 1.0 / (r2[0] * r2[1]);
  for (int i = 0; i < 3; i++) {
    x[i] = r2[i] * z[i];
    rate[i] = (1.0 / r2[i] - z[i]) * f->inv_tau;
  }
  if (dsdt) {
    /* s_1 = G (x_1 - x_3) / l1, dx_i/dz_i = r_i^2 */
    const double g = f->g_Pa;
    const double d3 = r2[2] * rate[2];
    dsdt[0] = g * (r2[0] * rate[0] - d3) / l1;
    dsdt[1] = g * (r2[1] * rate[1] - d3) / l2;
  }
  if (diss_W_per_m3) {
    *diss_W_per_m3 = 0.5 * f->g_Pa * f->inv_tau * (h(x[0]) + h(x[1]) + h(x[2]));
  }
}

void vsc_fl_viscous_stretches(const vsc_fl *f, const double *z, int n, double *xi) {
  const double lp3 = 1.0 / (f->lp * f->lp); /* the prestretch's thickness stretch */
  for (int i = 0; i < n; i++) {
    const double lpi = (i == n - 1) ? lp3 : f->lp;
    xi[i] = lpi / sqrt(z[i]);
  }
}

void vsc_fl_states_from_stretches(const vsc_fl *f, const double *xi, int n, double *z) {
  const double lp3 = 1.0 / (f->lp * f->lp);
  for (int i = 0; i < n; i++) {
    const double q = ((i == n - 1) ? lp3 : f->lp) / xi[i];
    z[i] = q * q;
  }
}
