/* Checks shared by the model tests: a run that must succeed, the energy
 * balance of a run's cycles and a system's analytic Jacobian against
 * differences of its right-hand side. */
#ifndef VSC_TEST_CHECKS_H
#define VSC_TEST_CHECKS_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "system.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* A finite-linear branch of modulus g_Pa (key mu) and time tau_s. */
static inline vsc_branch checks_fl_branch(const char *name, double g_Pa, double tau_s) {
  vsc_branch b;
  memset(&b, 0, sizeof b);
  snprintf(b.name, sizeof b.name, "%s", name);
  b.kind = VSC_BRANCH_FINITE_LINEAR;
  b.spring.model = VSC_SPRING_NEO_HOOKEAN;
  b.spring.mu_Pa = g_Pa;
  b.spring.jlim = NAN;
  b.tau_s = tau_s;
  b.viscosity_Pa_s = NAN;
  return b;
}

/* Worst |We + Wm - dF - D| / largest term over the cycles of r; every
 * cycle must dissipate (D > 0). */
static inline double cycles_worst_imbalance(const vsc_result *r) {
  double worst = 0.0;
  for (int i = 0; i < vsc_result_n_cycles(r); i++) {
    const vsc_cycle *y = vsc_result_cycle(r, i);
    const double t[4] = {y->electrical_work_J_per_m3, y->mechanical_work_J_per_m3, y->stored_energy_change_J_per_m3,
                         y->dissipation_J_per_m3};
    CHECK(t[3] > 0.0);
    const double scale = fmax(fmax(fabs(t[0]), fabs(t[1])), fmax(fabs(t[2]), fabs(t[3])));
    worst = fmax(worst, fabs(t[0] + t[1] - t[2] - t[3]) / scale);
  }
  return worst;
}

/* vsc_run() of c with the default options but these (no profiles); it
 * must succeed (CHECK): NULL, with the reason on stderr, when it does not. */
static inline vsc_result *checks_run(const vsc_config *c, int energy, int steady, int history) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = history;
  o.record_profiles = 0;
  o.compute_steady = steady;
  o.compute_energy = energy;
  vsc_result *r = NULL;
  vsc_error e;
  memset(&e, 0, sizeof e);
  const int rc = vsc_run(c, &o, &r, &e);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "  run of %s: status %d %s\n", vsc_spring_model_name(c->equilibrium.model), rc, e.message);
    vsc_result_free(r);
    return NULL;
  }
  return r;
}

/* Worst |We + Wm - dF - D| / largest term over the cycles of a run of c
 * with the energy accounting (every cycle of it); INFINITY when it fails. */
static inline double run_worst_imbalance(const vsc_config *c) {
  vsc_result *r = checks_run(c, 1, 0, 0);
  if (r == NULL) {
    return INFINITY;
  }
  CHECK(vsc_result_n_cycles(r) == c->voltage.cycles);
  const double worst = cycles_worst_imbalance(r);
  vsc_result_free(r);
  return worst;
}

/* Largest difference of two runs' per-cycle maximum and residual strains
 * and their steady state's; INFINITY when a run is missing, their cycle
 * counts differ, one found a steady state and the other not, or
 * need_steady and neither found one. */
static inline double results_distance(const vsc_result *a, const vsc_result *b, int need_steady) {
  if (a == NULL || b == NULL || vsc_result_n_cycles(a) != vsc_result_n_cycles(b)) {
    return INFINITY;
  }
  double d = 0.0;
  for (int i = 0; i < vsc_result_n_cycles(a); i++) {
    const vsc_cycle *x = vsc_result_cycle(a, i);
    const vsc_cycle *y = vsc_result_cycle(b, i);
    d = fmax(d, fmax(fabs(x->max_strain - y->max_strain), fabs(x->residual_strain - y->residual_strain)));
  }
  const vsc_steady *sa = vsc_result_steady(a);
  const vsc_steady *sb = vsc_result_steady(b);
  if (sa->found != sb->found || (need_steady && !sa->found)) {
    return INFINITY;
  }
  if (sa->found) {
    d = fmax(d, fmax(fabs(sa->max_strain - sb->max_strain), fabs(sa->residual_strain - sb->residual_strain)));
  }
  return d;
}

/* Worst relative difference of sys's analytic Jacobian at (y, V, dV/dt)
 * to central differences of its right-hand side (entries of both below
 * 1e-12 skipped); the columns of the quadratures must be zero exactly (no
 * rate depends on a quadrature; a difference quotient there only sees the
 * equilibrium solve's rounding, amplified by 1/h). */
static inline double jacobian_worst(const vsc_system *sys, const double *y, double v, double dv) {
  const int n = sys->n;
  double jac[VSC_MAX_STATES * VSC_MAX_STATES];
  CHECK(sys->ops->jac(sys->ctx, 0.0, v, dv, y, jac) == 0);
  double worst = 0.0;
  const int nm = n - sys->n_quad;
  for (int j = 0; j < n; j++) {
    if (j >= nm) {
      for (int i = 0; i < n; i++) {
        CHECK(jac[j * n + i] == 0.0);
      }
      continue;
    }
    double yp[VSC_MAX_STATES];
    double ym[VSC_MAX_STATES];
    double fp[VSC_MAX_STATES];
    double fm[VSC_MAX_STATES];
    memcpy(yp, y, (size_t)n * sizeof *y);
    memcpy(ym, y, (size_t)n * sizeof *y);
    const double h = 1e-5 * fmax(fabs(y[j]), 1.0);
    yp[j] += h;
    ym[j] -= h;
    CHECK(sys->ops->rhs(sys->ctx, 0.0, v, dv, yp, fp) == 0);
    CHECK(sys->ops->rhs(sys->ctx, 0.0, v, dv, ym, fm) == 0);
    for (int i = 0; i < n; i++) {
      const double fd = (fp[i] - fm[i]) / (2.0 * h);
      const double an = jac[j * n + i];
      if (fabs(fd) > 1e-12 || fabs(an) > 1e-12) {
        const double rel = fabs(an - fd) / fabs(fd);
        if (rel > 1e-5) {
          fprintf(stderr, "  J[%d][%d]: analytic %.9g, FD %.9g\n", i, j, an, fd);
        }
        worst = fmax(worst, rel);
      }
    }
  }
  return worst;
}

#endif
