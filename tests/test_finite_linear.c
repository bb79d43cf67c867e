/* Finite-linear branches (kind = finite-linear; docs/model.md,
 * "Finite-linear branches"):
 *  - the branch's physics (src/branch_fl.c) against its definitions: the
 *    stress against the tensor formula G (F A F^T - (A:C)/3 I) and against
 *    differences of the energy psi = (G/2)(tr(A C) - 3 - ln det A), the
 *    rates against (C^-1 - A)/tau, the dissipation against -dpsi/dA : dA/dt
 *    by differences (>= 0, also for non-commuting C and A), every
 *    derivative against differences, the 2-D form equibiaxially against
 *    the equibiaxial one;
 *  - small strain: a finite-linear branch (G, tau) relaxes as a maxwell
 *    branch of modulus G and time 6 tau, the difference falling as the
 *    strain (both geometries), and not as one of time tau;
 *  - relaxed at the prestretch: V = 0 keeps the rest state exactly;
 *  - its limits: a ramp far faster than tau follows the instantaneous
 *    curve, a long hold ends on the relaxed one; the critical voltages;
 *  - the energy balance per cycle, both geometries, both integrators;
 *  - the BDF Jacobian against differences of the right-hand side;
 *  - convergence as the tolerance tightens (explicit and BDF), the limit
 *    cycle against a long run, the circular mesh order. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch_fl.h"
#include "checks.h"
#include "circular.h"
#include "homog.h"
#include "system_homog.h"
#include "viscodea/schema.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* A maxwell branch with a neo-Hookean spring. */
static vsc_branch nh_branch(const char *name, double mu_Pa, double tau_s) {
  vsc_branch b = checks_fl_branch(name, mu_Pa, tau_s);
  b.kind = VSC_BRANCH_MAXWELL;
  return b;
}

static void circular(vsc_config *c, int elements) {
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = 0.010;
  c->geometry.ring_radius_m = 0.030;
  c->geometry.elements = elements;
}

/* The seed's equilibrium and electrode with three branches: two
 * finite-linear ones (slow, fast) and the seed's maxwell branch softened. */
static void mixed(vsc_config *c, vsc_seed_case which) {
  vsc_config_init_seed(c, which);
  c->n_branches = 3;
  c->branch[0].spring.mu_Pa = 8e3;
  c->branch[0].tau_s = 40.0;
  c->branch[1] = checks_fl_branch("slow", 30e3, 60.0);
  c->branch[2] = checks_fl_branch("fast", 10e3, 0.8);
  c->voltage.peak_V = 3000.0;
  c->voltage.cycles = 3;
}

static vsc_result *run(const vsc_config *c, int energy, int steady) { return checks_run(c, energy, steady, 0); }

/* ---- the branch's physics ------------------------------------------------ */

/* d/dx of f at x by Richardson-extrapolated central differences. */
typedef double (*fun1)(const void *ctx, double x);
static double diff(fun1 f, const void *ctx, double x, double h) {
  const double d1 = (f(ctx, x + h) - f(ctx, x - h)) / (2.0 * h);
  const double d2 = (f(ctx, x + 0.5 * h) - f(ctx, x - 0.5 * h)) / h;
  return (4.0 * d2 - d1) / 3.0;
}

typedef struct probe {
  const vsc_fl *f;
  double lam, l1, l2;
  double z[3];
  int which; /* what the function returns, and which variable moves */
  int var;
} probe;

/* the equibiaxial quantities as functions of lambda (var -1) or z[var] */
static double eq_fun(const void *ctx, double x) {
  const probe *p = ctx;
  double lam = p->lam;
  double z[2] = {p->z[0], p->z[1]};
  if (p->var < 0) {
    lam = x;
  } else {
    z[p->var] = x;
  }
  double s = 0.0;
  double d1 = 0.0;
  double d2 = 0.0;
  double rate[2];
  double dd[2];
  (void)vsc_fl_stress(p->f, lam, z, &s, &d1, &d2, NULL);
  vsc_fl_rates(p->f, lam, z, rate, NULL);
  switch (p->which) {
  case 0:
    return vsc_fl_energy(p->f, lam, z);
  case 1:
    return s;
  case 2:
    return d1;
  case 3:
    return rate[0];
  case 4:
    return rate[1];
  default:
    return vsc_fl_dissipation(p->f, lam, z, NULL, dd);
  }
}

/* the 2-D quantities as functions of l1 (var -1), l2 (var -2) or z[var] */
static double c_fun(const void *ctx, double x) {
  const probe *p = ctx;
  double l1 = p->l1;
  double l2 = p->l2;
  double z[3] = {p->z[0], p->z[1], p->z[2]};
  if (p->var == -1) {
    l1 = x;
  } else if (p->var == -2) {
    l2 = x;
  } else {
    z[p->var] = x;
  }
  double w = 0.0;
  double w1[2] = {0.0, 0.0};
  (void)vsc_fl_energy2(p->f, l1, l2, z, &w);
  (void)vsc_fl_eval2(p->f, l1, l2, z, w1, NULL);
  return p->which == 0 ? w : w1[p->which - 1];
}

/* 3x3 helpers for the tensor checks */
static void mat_mul(const double *a, const double *b, double *c) {
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
}

static double mat_det(const double *a) {
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
}

static void mat_inv(const double *a, double *b) {
  const double d = mat_det(a);
  b[0] = (a[4] * a[8] - a[5] * a[7]) / d;
  b[1] = (a[2] * a[7] - a[1] * a[8]) / d;
  b[2] = (a[1] * a[5] - a[2] * a[4]) / d;
  b[3] = (a[5] * a[6] - a[3] * a[8]) / d;
  b[4] = (a[0] * a[8] - a[2] * a[6]) / d;
  b[5] = (a[2] * a[3] - a[0] * a[5]) / d;
  b[6] = (a[3] * a[7] - a[4] * a[6]) / d;
  b[7] = (a[1] * a[6] - a[0] * a[7]) / d;
  b[8] = (a[0] * a[4] - a[1] * a[3]) / d;
}

/* a random symmetric positive definite matrix: L L^T + 0.05 I */
static void spd(double *a, unsigned *seed) {
  double l[9] = {0};
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j <= i; j++) {
      *seed = *seed * 1103515245u + 12345u;
      l[3 * i + j] = ((double)(*seed >> 8) / 16777216.0) * 2.0 - 1.0;
    }
  }
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      a[3 * i + j] = (i == j ? 0.05 : 0.0);
      for (int k = 0; k < 3; k++) {
        a[3 * i + j] += l[3 * i + k] * l[3 * j + k];
      }
    }
  }
}

static double trace(const double *a) { return a[0] + a[4] + a[8]; }

/* psi(C, A + t (C^-1 - A)) for G = 1: the energy along the flow */
typedef struct nc_probe {
  const double *c, *a, *ci;
} nc_probe;

static double psi_along(const void *ctx, double t) {
  const nc_probe *p = ctx;
  double at[9];
  double m[9];
  for (int i = 0; i < 9; i++) {
    at[i] = p->a[i] + t * (p->ci[i] - p->a[i]);
  }
  mat_mul(p->c, at, m);
  return 0.5 * (trace(m) - 3.0 - log(mat_det(at)));
}

static void test_branch_physics(void) {
  const double lp = 4.0;
  vsc_branch br = checks_fl_branch("b", 26.06e3, 0.6074);
  vsc_fl f;
  vsc_fl_init(&f, &br, lp);
  const double pts[5][3] = {{4.0, 1.0, 1.0}, {4.9, 0.7, 1.9}, {3.3, 1.3, 0.4}, {6.2, 0.45, 3.1}, {5.5, 1.1, 1.4}};
  const double scale = br.spring.mu_Pa;
  double worst_fd = 0.0;
  double worst_tensor = 0.0;
  double worst_diss = 0.0;
  for (int p = 0; p < 5; p++) {
    probe pr = {.f = &f, .lam = pts[p][0], .z = {pts[p][1], pts[p][2], 0.0}};
    const double lam = pr.lam;
    double s = 0.0;
    double d1 = 0.0;
    double d2 = 0.0;
    double dsz[2];
    CHECK(vsc_fl_stress(&f, lam, pr.z, &s, &d1, &d2, dsz) == 0);
    /* the tensor form: F = diag(l, l, l^-2), A = Fp^-1 z Fp^-T */
    const double a[3] = {pr.z[0] / (lp * lp), pr.z[0] / (lp * lp), pr.z[1] * lp * lp * lp * lp};
    const double fl[3] = {lam, lam, 1.0 / (lam * lam)};
    double ac = 0.0;
    double t[3];
    for (int i = 0; i < 3; i++) {
      ac += a[i] * fl[i] * fl[i];
    }
    for (int i = 0; i < 3; i++) {
      t[i] = br.spring.mu_Pa * (fl[i] * a[i] * fl[i] - ac / 3.0);
    }
    /* plane stress: the in-plane Cauchy stress is t_11 - t_33 */
    worst_tensor = fmax(worst_tensor, fabs((t[0] - t[2]) - s) / fabs(t[0] - t[2]));
    /* the energy gives the stress: sigma = (lambda/2) dpsi/dlambda */
    pr.var = -1;
    pr.which = 0;
    const double s_fd = 0.5 * lam * diff(eq_fun, &pr, lam, 1e-3 * lam);
    pr.which = 1;
    const double d1_fd = diff(eq_fun, &pr, lam, 1e-3 * lam);
    pr.which = 2;
    const double d2_fd = diff(eq_fun, &pr, lam, 1e-3 * lam);
    worst_fd = fmax(worst_fd, fabs(s - s_fd) / scale);
    worst_fd = fmax(worst_fd, fabs(d1 - d1_fd) / fabs(d1));
    worst_fd = fmax(worst_fd, fabs(d2 - d2_fd) / scale);
    double rate[2];
    double drate[2];
    vsc_fl_rates(&f, lam, pr.z, rate, drate);
    /* (C^-1 - A)/tau in the prestretched frame: z_i = lp_i^2 a_i */
    const double lpi[3] = {lp, lp, 1.0 / (lp * lp)};
    const double want[2] = {lpi[0] * lpi[0] * (1.0 / (fl[0] * fl[0]) - a[0]) / br.tau_s,
                            lpi[2] * lpi[2] * (1.0 / (fl[2] * fl[2]) - a[2]) / br.tau_s};
    for (int i = 0; i < 2; i++) {
      worst_tensor = fmax(worst_tensor, fabs(rate[i] - want[i]) / fmax(fabs(want[i]), 1e-300));
      pr.which = 3 + i;
      pr.var = -1;
      worst_fd = fmax(worst_fd, fabs(drate[i] - diff(eq_fun, &pr, lam, 1e-3 * lam)) / fabs(drate[i]));
    }
    /* dsigma/dz and the dissipation -dpsi/dz . dz/dt */
    double dd_dlam = 0.0;
    double dd_dz[2];
    const double d = vsc_fl_dissipation(&f, lam, pr.z, &dd_dlam, dd_dz);
    double d_fd = 0.0;
    for (int i = 0; i < 2; i++) {
      pr.var = i;
      pr.which = 1;
      worst_fd = fmax(worst_fd, fabs(dsz[i] - diff(eq_fun, &pr, pr.z[i], 1e-3 * pr.z[i])) / fabs(dsz[i]));
      pr.which = 0;
      d_fd -= diff(eq_fun, &pr, pr.z[i], 1e-3 * pr.z[i]) * rate[i];
      pr.which = 5;
      const double dz_fd = diff(eq_fun, &pr, pr.z[i], 1e-3 * pr.z[i]);
      if (p > 0) {
        worst_fd = fmax(worst_fd, fabs(dd_dz[i] - dz_fd) / fabs(dz_fd));
      }
    }
    pr.var = -1;
    pr.which = 5;
    if (p > 0) {
      worst_fd = fmax(worst_fd, fabs(dd_dlam - diff(eq_fun, &pr, lam, 1e-3 * lam)) / fabs(dd_dlam));
      CHECK(d > 0.0);
      worst_diss = fmax(worst_diss, fabs(d - d_fd) / d);
    } else {
      /* at rest: no stress, no rate, no dissipation, exactly */
      CHECK(s == 0.0 && rate[0] == 0.0 && rate[1] == 0.0 && d == 0.0 && vsc_fl_energy(&f, lam, pr.z) == 0.0);
    }
  }
  printf("finite-linear, equibiaxial: tensor form %.1e, differences %.1e, dissipation against -dpsi/dz . dz/dt %.1e\n",
         worst_tensor, worst_fd, worst_diss);
  CHECK(worst_tensor < 1e-13);
  CHECK(worst_fd < 1e-8);
  CHECK(worst_diss < 1e-8);

  /* the 2-D form: principal stretches (l1, l2), z = (z1, z2, z3) */
  const double p2[4][5] = {
      {3.7, 4.6, 1.2, 0.8, 0.9}, {5.1, 3.3, 0.6, 1.5, 1.7}, {4.2, 4.2, 0.9, 0.9, 1.3}, {2.9, 5.8, 1.9, 0.4, 2.2}};
  double worst2 = 0.0;
  double worst_eq = 0.0;
  for (int p = 0; p < 4; p++) {
    probe pr = {.f = &f, .l1 = p2[p][0], .l2 = p2[p][1], .z = {p2[p][2], p2[p][3], p2[p][4]}};
    double w1[2];
    double w2[3];
    CHECK(vsc_fl_eval2(&f, pr.l1, pr.l2, pr.z, w1, w2) == 0);
    pr.which = 0;
    pr.var = -1;
    worst2 = fmax(worst2, fabs(w1[0] - diff(c_fun, &pr, pr.l1, 1e-3)) / scale);
    pr.var = -2;
    worst2 = fmax(worst2, fabs(w1[1] - diff(c_fun, &pr, pr.l2, 1e-3)) / scale);
    pr.which = 1;
    pr.var = -1;
    worst2 = fmax(worst2, fabs(w2[0] - diff(c_fun, &pr, pr.l1, 1e-3)) / scale);
    pr.var = -2;
    worst2 = fmax(worst2, fabs(w2[1] - diff(c_fun, &pr, pr.l2, 1e-3)) / scale);
    pr.which = 2;
    worst2 = fmax(worst2, fabs(w2[2] - diff(c_fun, &pr, pr.l2, 1e-3)) / scale);
    /* rates, the stresses' rate at fixed stretch, dissipation */
    double rate[3];
    double dsdt[2];
    double d = 0.0;
    vsc_fl_rates2(&f, pr.l1, pr.l2, pr.z, rate, dsdt, &d);
    double d_fd = 0.0;
    double ds_fd[2] = {0.0, 0.0};
    for (int i = 0; i < 3; i++) {
      pr.var = i;
      pr.which = 0;
      d_fd -= diff(c_fun, &pr, pr.z[i], 1e-3 * pr.z[i]) * rate[i];
      for (int k = 0; k < 2; k++) {
        pr.which = 1 + k;
        ds_fd[k] += diff(c_fun, &pr, pr.z[i], 1e-3 * pr.z[i]) * rate[i];
      }
    }
    CHECK(d > 0.0);
    worst2 = fmax(worst2, fabs(d - d_fd) / d);
    worst2 = fmax(worst2,
                  fmax(fabs(dsdt[0] - ds_fd[0]), fabs(dsdt[1] - ds_fd[1])) / fmax(fabs(dsdt[0]), fabs(dsdt[1])));
    /* equibiaxially the homogeneous form */
    const double lam = pr.l1;
    const double ze[3] = {pr.z[0], pr.z[0], pr.z[2]};
    const double zh[2] = {pr.z[0], pr.z[2]};
    double s = 0.0;
    double rh[2];
    double we = 0.0;
    CHECK(vsc_fl_stress(&f, lam, zh, &s, NULL, NULL, NULL) == 0);
    CHECK(vsc_fl_eval2(&f, lam, lam, ze, w1, NULL) == 0);
    CHECK(vsc_fl_energy2(&f, lam, lam, ze, &we) == 0);
    vsc_fl_rates(&f, lam, zh, rh, NULL);
    vsc_fl_rates2(&f, lam, lam, ze, rate, NULL, &d);
    worst_eq = fmax(worst_eq, fabs(lam * w1[0] - s) / fabs(s));
    worst_eq = fmax(worst_eq, fabs(we - vsc_fl_energy(&f, lam, zh)) / we);
    worst_eq = fmax(worst_eq, fabs(d - vsc_fl_dissipation(&f, lam, zh, NULL, NULL)) / d);
    worst_eq = fmax(worst_eq, fmax(fabs(rate[0] - rh[0]) / fabs(rh[0]), fabs(rate[2] - rh[1]) / fabs(rh[1])));
  }
  printf("finite-linear, 2-D: against differences %.1e, equibiaxially the homogeneous form %.1e\n", worst2, worst_eq);
  CHECK(worst2 < 1e-8);
  CHECK(worst_eq < 1e-13);

  /* Non-commuting C and A: psi >= 0 and the dissipation
   * (G/(2 tau))(tr M + tr M^-1 - 6) >= 0, M = C A, -dpsi/dA : dA/dt by
   * differences of psi along dA/dt. */
  unsigned seed = 7u;
  double worst_nc = 0.0;
  int nonneg = 1;
  for (int k = 0; k < 200; k++) {
    double c[9];
    double a[9];
    spd(c, &seed);
    spd(a, &seed);
    const double s3 = cbrt(mat_det(c));
    for (int i = 0; i < 9; i++) {
      c[i] /= s3; /* det C = 1: incompressible */
    }
    double m[9];
    double mi[9];
    double ci[9];
    mat_mul(c, a, m);
    mat_inv(m, mi);
    mat_inv(c, ci);
    const double psi = 0.5 * (trace(m) - 3.0 - log(mat_det(a)));
    const double diss = 0.5 * (trace(m) + trace(mi) - 6.0); /* G = tau = 1 */
    nonneg &= psi >= -1e-12 && diss >= -1e-12;
    /* -dpsi/dA : Adot, Adot = C^-1 - A, by differences along Adot */
    const nc_probe np = {c, a, ci};
    const double dpsi = diff(psi_along, &np, 0.0, 1e-5);
    worst_nc = fmax(worst_nc, fabs(-dpsi - diss) / fmax(diss, 1e-3));
  }
  printf("finite-linear, 200 random non-commuting (C, A): psi >= 0 and dissipation >= 0: %s; "
         "dissipation against -dpsi/dA : dA/dt %.1e\n",
         nonneg ? "yes" : "NO", worst_nc);
  CHECK(nonneg);
  CHECK(worst_nc < 1e-8);
}

/* ---- small strain: the maxwell branch of time 6 tau ---------------------- */

/* Largest difference of the per-cycle maxima and the steady maximum,
 * relative to the largest maximum. */
static double rel_distance(const vsc_result *a, const vsc_result *b) {
  if (a == NULL || b == NULL || vsc_result_n_cycles(a) != vsc_result_n_cycles(b)) {
    return INFINITY;
  }
  double d = 0.0;
  double s = 0.0;
  for (int i = 0; i < vsc_result_n_cycles(a); i++) {
    const vsc_cycle *x = vsc_result_cycle(a, i);
    const vsc_cycle *y = vsc_result_cycle(b, i);
    d = fmax(d, fmax(fabs(x->max_strain - y->max_strain), fabs(x->residual_strain - y->residual_strain)));
    s = fmax(s, fabs(y->max_strain));
  }
  d = fmax(d, fabs(vsc_result_steady(a)->max_strain - vsc_result_steady(b)->max_strain));
  return d / s;
}

static void test_small_strain(void) {
  for (int geo = 0; geo < 2; geo++) {
    double rel[2];
    double wrong = 0.0;
    for (int k = 0; k < 2; k++) {
      vsc_config c;
      vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
      c.voltage.peak_V = 100.0 * (k + 1);
      c.voltage.ramp_V_per_s = c.voltage.peak_V / 16.0; /* the seed's 32 s period */
      c.voltage.cycles = 3;
      c.solver.rtol = 1e-12;
      c.solver.atol = 1e-15;
      if (geo) {
        circular(&c, 16);
      }
      const double g = 40e3;
      const double tau = 5.0;
      vsc_config f = c;
      f.branch[0] = checks_fl_branch("beta", g, tau);
      vsc_config mx = c;
      mx.branch[0] = nh_branch("beta", g, 6.0 * tau);
      vsc_result *rf = run(&f, 0, 1);
      vsc_result *rm = run(&mx, 0, 1);
      rel[k] = rel_distance(rf, rm);
      if (k == 0) {
        vsc_config w = c;
        w.branch[0] = nh_branch("beta", g, tau);
        vsc_result *rw = run(&w, 0, 1);
        wrong = rel_distance(rf, rw);
        vsc_result_free(rw);
        printf("%s small strain: first max %.3e; finite-linear (G, tau) against maxwell (G, 6 tau): %.2e relative, "
               "against maxwell (G, tau): %.2e\n",
               geo ? "circular" : "homogeneous", rf ? vsc_result_cycle(rf, 0)->max_strain : NAN, rel[k], wrong);
      }
      vsc_result_free(rf);
      vsc_result_free(rm);
    }
    const double ratio = rel[1] / rel[0];
    printf("%s small strain: the difference at twice the voltage (four times the strain) is %.3f times larger\n",
           geo ? "circular" : "homogeneous", ratio);
    /* the difference is of the order of the strain (1e-4 here), and so
     * falls as V^2; a maxwell branch of time tau is not the limit */
    CHECK(rel[0] < 2e-3);
    CHECK(ratio > 3.6 && ratio < 4.4);
    CHECK(wrong > 0.05);
  }
}

/* ---- the rest state, the limits --------------------------------------------- */

static void test_rest(void) {
  for (int geo = 0; geo < 2; geo++) {
    for (int method = 0; method < 2; method++) {
      vsc_config c;
      mixed(&c, VSC_SEED_HYDROGEL);
      c.voltage.peak_V = 0.0;
      c.solver.method = method ? VSC_METHOD_BDF : VSC_METHOD_EXPLICIT;
      if (geo) {
        circular(&c, 16);
      }
      vsc_result *r = checks_run(&c, 1, 1, 1);
      if (r == NULL) {
        continue;
      }
      double worst = 0.0;
      for (int i = 0; i < vsc_result_n_cycles(r); i++) {
        const vsc_cycle *y = vsc_result_cycle(r, i);
        worst = fmax(worst, fmax(fabs(y->max_strain), fabs(y->residual_strain)));
        worst = fmax(worst, fabs(y->dissipation_J_per_m3));
      }
      /* the history: the viscous stretches stay the prestretch's */
      const size_t rows = vsc_result_history_rows(r);
      const size_t cols = vsc_result_history_cols(r);
      const double *h = vsc_result_history_data(r);
      double worst_xi = 0.0;
      for (size_t j = 0; j < cols; j++) {
        const char *name = vsc_result_history_name(r, j);
        const double want = strncmp(name, "xi3_", 4) == 0  ? 1.0 / (c.prestretch * c.prestretch)
                            : strncmp(name, "xi_", 3) == 0 ? c.prestretch
                                                           : NAN;
        for (size_t i = 0; i < rows && !isnan(want); i++) {
          worst_xi = fmax(worst_xi, fabs(h[i * cols + j] - want));
        }
      }
      printf("%s %s, V = 0: largest strain or dissipation %.1e, viscous stretches off the prestretch's %.1e\n",
             geo ? "circular" : "homogeneous", method ? "bdf" : "explicit", worst, worst_xi);
      if (geo) {
        CHECK(worst < 1e-13 && worst_xi < 1e-14);
      } else {
        CHECK(worst == 0.0 && worst_xi == 0.0);
      }
      CHECK(vsc_result_steady(r)->found && fabs(vsc_result_steady(r)->max_strain) <= (geo ? 1e-13 : 0.0));
      vsc_result_free(r);
    }
  }
  /* the model's own rest: zero force residual, zero rates */
  vsc_config c;
  mixed(&c, VSC_SEED_HYDROGEL);
  vsc_homog m;
  vsc_homog_init(&m, &c);
  double xi[VSC_HOMOG_MAX_VISCOUS];
  double rate[VSC_HOMOG_MAX_VISCOUS];
  vsc_homog_rest(&m, xi);
  double a = 1.0;
  double a1 = 0.0;
  CHECK(vsc_homog_A(&m, m.lp, xi, &a, &a1, NULL) == 0 && a == 0.0);
  CHECK(vsc_homog_dashpots(&m, m.lp, xi, rate, NULL, NULL, NULL) == 0);
  for (int k = 0; k < m.nv; k++) {
    CHECK(rate[k] == 0.0);
  }
  CHECK(m.nv == 5 && vsc_homog_at_rest(&m, xi));
}

/* The areal strain at stretch lam. */
static double strain_of(const vsc_config *c, double lam) { return pow(lam / c->prestretch, 2) - 1.0; }

static void test_limits(void) {
  for (int geo = 0; geo < 2; geo++) {
    /* far faster than every tau: the instantaneous curve at the peak */
    vsc_config c;
    mixed(&c, VSC_SEED_CARBON_GREASE);
    c.branch[0].tau_s = 1e10;
    c.branch[1].tau_s = 1e10;
    c.branch[2].tau_s = 1e10;
    c.voltage.cycles = 1;
    c.solver.rtol = 1e-12;
    if (geo) {
      circular(&c, 16);
    }
    double lam = NAN;
    vsc_error e;
    CHECK(vsc_equilibrium_stretch(&c, VSC_QS_INSTANTANEOUS, c.voltage.peak_V, &lam, &e) == VSC_OK);
    vsc_result *r = run(&c, 0, 0);
    const double d_inst = r ? fabs(vsc_result_cycle(r, 0)->max_strain - strain_of(&c, lam)) : INFINITY;
    vsc_result_free(r);
    /* a hold long against every tau: the relaxed curve */
    mixed(&c, VSC_SEED_CARBON_GREASE);
    c.voltage.waveform = VSC_WAVE_STEP;
    c.voltage.peak_V = 2500.0;
    c.voltage.rise_s = 10.0;
    c.voltage.hold_s = 3000.0; /* 50 of the slowest tau */
    c.solver.rtol = 1e-12;
    if (geo) {
      circular(&c, 16);
    }
    CHECK(vsc_equilibrium_stretch(&c, VSC_QS_RELAXED, c.voltage.peak_V, &lam, &e) == VSC_OK);
    r = run(&c, 0, 0);
    const double d_rel = r ? fabs(vsc_result_cycle(r, 0)->max_strain - strain_of(&c, lam)) : INFINITY;
    const double d_not = r ? fabs(vsc_result_cycle(r, 0)->max_strain - strain_of(&c, c.prestretch)) : 0.0;
    vsc_result_free(r);
    printf("%s limits: tau = 1e10 s against the instantaneous curve %.1e; a 3000 s hold against the relaxed "
           "curve %.1e (strain %.3f)\n",
           geo ? "circular" : "homogeneous", d_inst, d_rel, d_not);
    CHECK(d_inst < 1e-8);
    CHECK(d_rel < 1e-8);
    CHECK(d_not > 0.05);
  }
  /* the critical voltages: instantaneous as the maxwell branches of the
   * same moduli frozen at the prestretch (neo-Hookean of lambda/lambda_p),
   * relaxed without the branch */
  vsc_config c;
  mixed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 2.0;
  c.equilibrium.model = VSC_SPRING_NEO_HOOKEAN;
  vsc_config mx = c;
  mx.branch[1] = nh_branch("slow", 30e3, 360.0);
  mx.branch[2] = nh_branch("fast", 10e3, 4.8);
  for (int mode = 0; mode < 2; mode++) {
    int ex = 0;
    int exm = 0;
    double v = NAN;
    double vm = NAN;
    double l = NAN;
    double lm = NAN;
    vsc_error e;
    CHECK(vsc_critical_voltage(&c, (vsc_quasistatic)mode, &ex, &v, &l, &e) == VSC_OK);
    CHECK(vsc_critical_voltage(&mx, (vsc_quasistatic)mode, &exm, &vm, &lm, &e) == VSC_OK);
    printf("critical voltage, %s: finite-linear %.6f V at %.6f, maxwell of the same moduli %.6f V at %.6f\n",
           mode ? "relaxed" : "instantaneous", v, l, vm, lm);
    CHECK(ex && exm);
    CHECK_CLOSE(v, vm, 1e-10, 0.0);
    CHECK_CLOSE(l, lm, 1e-9, 0.0);
  }
}

/* ---- energy ------------------------------------------------------------------ */

static void test_energy_balance(void) {
  for (int geo = 0; geo < 2; geo++) {
    for (int k = 0; k < 4; k++) {
      vsc_config c;
      mixed(&c, k % 2 ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
      if (k == 2) {
        /* a trapezoid with holds, the maxwell branch given its viscosity */
        c.voltage.waveform = VSC_WAVE_TRAPEZOID;
        c.voltage.hold_high_s = 5.0;
        c.voltage.hold_low_s = 3.0;
        c.branch[0].viscosity_Pa_s = 3e5;
        c.branch[0].tau_s = NAN;
      }
      if (k == 3) {
        /* finite-linear branches only, a sine */
        c.n_branches = 2;
        c.branch[0] = c.branch[2];
        c.voltage.waveform = VSC_WAVE_SINE;
        c.voltage.frequency_Hz = 0.05;
      }
      if (geo) {
        circular(&c, 16);
      }
      double w[3];
      const double rtol[3] = {1e-7, 1e-9, geo ? 1e-13 : 1e-11};
      for (int t = 0; t < 3; t++) {
        c.solver.rtol = rtol[t];
        c.solver.atol = 1e-3 * rtol[t];
        w[t] = run_worst_imbalance(&c);
      }
      /* the dashpot formulation under BDF at the tight tolerance */
      c.solver.method = VSC_METHOD_BDF;
      c.solver.rtol = 1e-12;
      c.solver.atol = 1e-15;
      const double wb = run_worst_imbalance(&c);
      printf("%s case %d energy balance, worst |imbalance|/max term: rtol 1e-7 %.1e, 1e-9 %.1e, %.0e %.1e; "
             "bdf 1e-12 %.1e\n",
             geo ? "circular" : "homogeneous", k, w[0], w[1], rtol[2], w[2], wb);
      CHECK(w[2] < 1e-8);
      CHECK(w[2] < w[1] && w[1] < w[0]);
      CHECK(wb < 1e-7);
    }
  }
}

/* ---- the BDF Jacobian ------------------------------------------------------ */

static void test_jacobian(void) {
  for (int energy = 0; energy < 2; energy++) {
    for (int rcmode = 0; rcmode < 2; rcmode++) {
      vsc_config c;
      mixed(&c, VSC_SEED_HYDROGEL);
      if (rcmode) {
        c.geometry.electrode_radius_m = 0.02;
        c.circuit.resistance_ohm = 1e8;
      }
      vsc_homog_sys hs;
      vsc_system sys;
      vsc_homog_system(&hs, &c, energy, &sys);
      double y[VSC_MAX_STATES] = {0};
      sys.ops->initial(sys.ctx, y);
      /* a state away from rest: xi, then (z1, z3) twice */
      const double ys[5] = {3.1, 0.85, 1.3, 0.93, 1.1};
      memcpy(y, ys, sizeof ys);
      if (rcmode) {
        y[5] = 3000.0 * 100.0; /* u = V_f lambda^4 */
      }
      const double v = 3000.0;
      const double dv = 250.0;
      const double worst = jacobian_worst(&sys, y, v, dv);
      printf("finite-linear Jacobian (energy %d, resistance %d): worst against central differences %.1e\n", energy,
             rcmode, worst);
      CHECK(worst < 1e-5);
    }
  }
}

/* ---- convergence ------------------------------------------------------------ */

static double cycles_distance(const vsc_result *a, const vsc_result *b) { return results_distance(a, b, 1); }

static void test_tolerance(void) {
  vsc_config c;
  mixed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 5;
  c.solver.rtol = 1e-13;
  c.solver.atol = 1e-16;
  c.solver.method = VSC_METHOD_EXPLICIT;
  vsc_result *ref = run(&c, 0, 1);
  for (int method = 0; method < 2; method++) {
    double err[3];
    const double rtol[3] = {1e-6, 1e-8, 1e-10};
    for (int t = 0; t < 3; t++) {
      vsc_config d = c;
      d.solver.method = method ? VSC_METHOD_BDF : VSC_METHOD_EXPLICIT;
      d.solver.rtol = rtol[t];
      d.solver.atol = 1e-2 * rtol[t];
      vsc_result *r = run(&d, 0, 1);
      err[t] = cycles_distance(r, ref);
      vsc_result_free(r);
    }
    printf("finite-linear %s against rtol 1e-13: rtol 1e-6 %.1e, 1e-8 %.1e, 1e-10 %.1e\n", method ? "bdf" : "explicit",
           err[0], err[1], err[2]);
    CHECK(err[2] < err[1] && err[1] < err[0]);
    CHECK(err[1] < 1e-6 && err[2] < 1e-8);
  }
  /* the defaults, each integrator (and auto) */
  for (int method = 0; method < 3; method++) {
    vsc_config d;
    mixed(&d, VSC_SEED_HYDROGEL);
    d.voltage.cycles = 5;
    d.solver.method = method == 0 ? VSC_METHOD_AUTO : method == 1 ? VSC_METHOD_BDF : VSC_METHOD_ADAMS;
    vsc_result *r = run(&d, 0, 1);
    const double e = cycles_distance(r, ref);
    printf("finite-linear %s at the default tolerance: %.1e\n", vsc_method_name(d.solver.method), e);
    CHECK(e < 1e-6);
    vsc_result_free(r);
  }
  vsc_result_free(ref);
}

static void test_limit_cycle(void) {
  vsc_config c;
  mixed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 2; /* the limit cycle from the state after two cycles */
  vsc_result *r = run(&c, 1, 1);
  c.voltage.cycles = 400; /* the slowest relaxation (40 s) over the 32 s period */
  vsc_result *lr = run(&c, 1, 0);
  if (r == NULL || lr == NULL) {
    vsc_result_free(r);
    vsc_result_free(lr);
    return;
  }
  const vsc_steady *st = vsc_result_steady(r);
  const vsc_cycle *last = vsc_result_cycle(lr, vsc_result_n_cycles(lr) - 1);
  printf("finite-linear limit cycle: max %.12f against cycle 400 %.12f (%d iterations); heat %.6f against the "
         "electrical work %.6f J/m^3\n",
         st->max_strain, last->max_strain, st->iterations, st->dissipation_J_per_m3, st->electrical_work_J_per_m3);
  CHECK(st->found);
  CHECK(fabs(st->max_strain - last->max_strain) < 1e-8);
  CHECK(fabs(st->residual_strain - last->residual_strain) < 1e-8);
  CHECK_CLOSE(st->dissipation_J_per_m3, st->electrical_work_J_per_m3, 1e-5, 0.0);
  CHECK_CLOSE(last->dissipation_J_per_m3, st->dissipation_J_per_m3, 1e-6, 0.0);
  CHECK(st->iterations >= 1);
  vsc_result_free(r);
  vsc_result_free(lr);
}

static void test_mesh_order(void) {
  double s[4];
  for (int k = 0; k < 4; k++) {
    vsc_config c;
    mixed(&c, VSC_SEED_HYDROGEL);
    c.voltage.cycles = 3;
    c.solver.rtol = 1e-12;
    c.solver.atol = 1e-15;
    circular(&c, 12 << k);
    vsc_result *r = run(&c, 0, 0);
    s[k] = r ? vsc_result_cycle(r, 2)->max_strain : NAN;
    vsc_result_free(r);
  }
  const double p1 = log2((s[0] - s[1]) / (s[1] - s[2]));
  const double p2 = log2((s[1] - s[2]) / (s[2] - s[3]));
  printf("finite-linear circular mesh 12..96 elements: cycle-3 max strain %.9f, observed order %.3f %.3f\n", s[3], p1,
         p2);
  CHECK(p1 > 1.9 && p1 < 2.1 && p2 > 1.9 && p2 < 2.1);
}

/* the centre element of the circular model is the homogeneous model */
static void test_centre(void) {
  vsc_config c;
  mixed(&c, VSC_SEED_HYDROGEL);
  circular(&c, 16);
  vsc_circ *m = NULL;
  CHECK(vsc_circ_alloc(&c, &m, NULL) == VSC_OK);
  if (m == NULL) {
    return;
  }
  vsc_homog hm;
  vsc_homog_init(&hm, &c);
  const double lam = 3.4;
  /* circular: xi1 xi2 | z1 z2 z3 | z1 z2 z3; homogeneous: xi | z1 z3 | z1 z3 */
  const double xe[8] = {3.1, 3.1, 0.8, 0.8, 1.2, 0.9, 0.9, 1.1};
  const double xh[5] = {3.1, 0.8, 1.2, 0.9, 1.1};
  double rc[8];
  double rh[5];
  double d = 0.0;
  CHECK(vsc_circ_rates(m, 0, lam, lam, xe, 3000.0, 0.0, rc, NULL, &d) == 0);
  CHECK(vsc_homog_dashpots(&hm, lam, xh, rh, NULL, NULL, NULL) == 0);
  const int map[5] = {0, 2, 4, 5, 7};
  double worst = 0.0;
  for (int k = 0; k < 5; k++) {
    worst = fmax(worst, fabs(rc[map[k]] - rh[k]) / fabs(rh[k]));
  }
  worst = fmax(worst, fabs(d - vsc_homog_dissipation(&hm, lam, xh, rh)) / d);
  /* the element's stress: lambda s1 is the homogeneous A's branch part */
  double s[2];
  CHECK(vsc_circ_element(m, 0, lam, lam, xe, 0.0, s, NULL) == 0);
  double a = 0.0;
  double a1 = 0.0;
  CHECK(vsc_homog_A(&hm, lam, xh, &a, &a1, NULL) == 0);
  /* A = sum of Cauchy stresses + hydrogel - load; the element: the same
   * without the load (nominal stress times lambda) */
  const double cauchy = lam * s[0];
  const double want = a + hm.load_Pa * lam;
  worst = fmax(worst, fabs(cauchy - want) / fabs(want));
  printf("finite-linear centre element against the homogeneous model: %.1e\n", worst);
  CHECK(worst < 1e-13);
  vsc_circ_free(m);
}

/* Events: a strain maximum between the waveform's kinks (a sine's, after
 * the voltage's peak through the creep), located alike by both
 * integrators and above every sample of the history; pull-in at the
 * instantaneous critical voltage when the branches cannot relax. */
static void test_events(void) {
  double tmax[2];
  double smax[2];
  for (int method = 0; method < 2; method++) {
    vsc_config c;
    mixed(&c, VSC_SEED_HYDROGEL);
    c.voltage.waveform = VSC_WAVE_SINE;
    c.voltage.frequency_Hz = 0.05;
    c.voltage.cycles = 2;
    c.solver.rtol = 1e-12;
    c.solver.atol = 1e-15;
    c.solver.samples_per_segment = 400;
    c.solver.method = method ? VSC_METHOD_BDF : VSC_METHOD_EXPLICIT;
    vsc_result *r = checks_run(&c, 0, 0, 1);
    if (r == NULL) {
      return;
    }
    const vsc_cycle *y = vsc_result_cycle(r, 1);
    tmax[method] = y->time_of_max_s;
    smax[method] = y->max_strain;
    const size_t rows = vsc_result_history_rows(r);
    const size_t cols = vsc_result_history_cols(r);
    const double *h = vsc_result_history_data(r);
    double best = -INFINITY;
    for (size_t i = 0; i < rows; i++) {
      if (h[i * cols] > 20.0) {
        best = fmax(best, h[i * cols + cols - 1]);
      }
    }
    CHECK(y->max_strain >= best);
    CHECK(y->max_strain - best < 1e-6); /* the samples are 0.05 s apart */
    vsc_result_free(r);
  }
  printf("finite-linear sine, cycle-2 maximum at %.6f s (the voltage peaks at 30 s), explicit against bdf: "
         "%.1e in strain, %.1e s\n",
         tmax[0], fabs(smax[0] - smax[1]), fabs(tmax[0] - tmax[1]));
  CHECK(tmax[0] > 30.0 + 1e-3 && tmax[0] < 40.0);
  CHECK(fabs(smax[0] - smax[1]) < 1e-10);
  CHECK(fabs(tmax[0] - tmax[1]) < 1e-4);
  /* pull-in: the limits test's configuration at lambda_p = 2, frozen */
  vsc_config c;
  mixed(&c, VSC_SEED_CARBON_GREASE);
  c.prestretch = 2.0;
  c.equilibrium.model = VSC_SPRING_NEO_HOOKEAN;
  for (int b = 0; b < 3; b++) {
    c.branch[b].tau_s = 1e12;
  }
  c.voltage.peak_V = 9000.0;
  c.voltage.ramp_V_per_s = 100.0;
  c.voltage.cycles = 1;
  c.solver.rtol = 1e-11;
  int ex = 0;
  double vc = NAN;
  double lc = NAN;
  CHECK(vsc_critical_voltage(&c, VSC_QS_INSTANTANEOUS, &ex, &vc, &lc, NULL) == VSC_OK && ex);
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, &o, &r, NULL) == VSC_INSTABILITY);
  if (r != NULL) {
    const vsc_instability *in = vsc_result_instability(r);
    printf("finite-linear pull-in at %.6f V, stretch %.6f; the instantaneous curve's fold %.6f V at %.6f\n",
           in->voltage_V, in->stretch, vc, lc);
    CHECK(in->occurred && in->kind == VSC_INSTAB_PULL_IN);
    CHECK_CLOSE(in->voltage_V, vc, 1e-7, 0.0);
    CHECK_CLOSE(in->stretch, lc, 1e-4, 0.0);
  }
  vsc_result_free(r);
}

/* The history's and the profiles' columns of finite-linear branches are
 * the schema's (include/viscodea/schema.h): xi and xi3, xi1, xi2, xi3. */
static void test_schema_columns(void) {
  vsc_config c;
  mixed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 1;
  circular(&c, 8);
  vsc_result *r = NULL;
  CHECK(vsc_run(&c, NULL, &r, NULL) == VSC_OK); /* the defaults: history and profiles */
  if (r == NULL) {
    return;
  }
  const char *const hist[] = {"time",     "voltage", "stretch",  "xi_beta",     "xi_slow",
                              "xi3_slow", "xi_fast", "xi3_fast", "areal_strain"};
  const char *const prof[] = {"R",        "r",        "lambda1",  "lambda2",  "xi1_beta", "xi2_beta", "xi1_slow",
                              "xi2_slow", "xi3_slow", "xi1_fast", "xi2_fast", "xi3_fast", "s1",       "s2"};
  CHECK(vsc_result_history_cols(r) == sizeof hist / sizeof hist[0]);
  for (size_t j = 0; j < vsc_result_history_cols(r) && j < sizeof hist / sizeof hist[0]; j++) {
    char key[64] = "";
    CHECK(vsc_schema_match(VSC_GROUP_HISTORY, vsc_result_history_name(r, j), key, sizeof key) >= 0);
    CHECK(strcmp(key, hist[j]) == 0);
  }
  CHECK(vsc_result_profile_cols(r) == sizeof prof / sizeof prof[0]);
  for (size_t j = 0; j < vsc_result_profile_cols(r) && j < sizeof prof / sizeof prof[0]; j++) {
    char key[64] = "";
    CHECK(vsc_schema_match(VSC_GROUP_PROFILE_COLUMN, vsc_result_profile_name(r, j), key, sizeof key) >= 0);
    CHECK(strcmp(key, prof[j]) == 0);
  }
  vsc_result_free(r);
}

int main(void) {
  test_branch_physics();
  test_small_strain();
  test_rest();
  test_limits();
  test_energy_balance();
  test_jacobian();
  test_tolerance();
  test_limit_cycle();
  test_mesh_order();
  test_centre();
  test_events();
  test_schema_columns();
  VTEST_DONE();
}
