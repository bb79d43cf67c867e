/* Binding of the homogeneous model (homog.c + equilibrium.c) to the
 * integrator's system interface. lambda is eliminated: at every instant it
 * is the root of (1') on the branch followed so far, so the ODE is in the
 * dashpot stretches only. */
#include "system_homog.h"

#include <stdio.h>

#include "equilibrium.h"

static int solve(vsc_homog_sys *hs, const double *xi, double voltage_V,
                 vsc_eq *eq) {
  if (vsc_eq_solve(&hs->m, xi, voltage_V, hs->hint, eq) != 0) {
    return -1;
  }
  hs->newton += eq->iters;
  hs->hint = eq->lam;
  return 0;
}

static int h_initial(void *ctx, double *y) {
  vsc_homog_sys *hs = ctx;
  for (int b = 0; b < hs->m.nb; b++) {
    y[b] = hs->m.lp;
  }
  hs->hint = hs->m.lp;
  return 0;
}

static int h_rhs(void *ctx, double t_s, double voltage_V, double dvdt,
                 const double *y, double *ydot) {
  (void)t_s;
  (void)dvdt;
  vsc_homog_sys *hs = ctx;
  vsc_eq eq;
  if (solve(hs, y, voltage_V, &eq) != 0) {
    return 1;
  }
  /* Past the fold the rate is continued with lambda held at the fold
   * stretch: the run is stopped at the fold event, this only keeps the
   * right-hand side continuous for the step that brackets it. */
  return vsc_homog_dashpots(&hs->m, eq.lam, y, ydot, NULL, NULL, NULL) == 0 ? 0 : 1;
}

static int h_jac(void *ctx, double t_s, double voltage_V, double dvdt,
                 const double *y, double *jac) {
  (void)t_s;
  (void)dvdt;
  vsc_homog_sys *hs = ctx;
  const int nb = hs->m.nb;
  vsc_eq eq;
  double rate[VSC_MAX_BRANCHES];
  double f_l[VSC_MAX_BRANCHES];
  double f_x[VSC_MAX_BRANCHES];
  double r_x[VSC_MAX_BRANCHES];
  if (solve(hs, y, voltage_V, &eq) != 0 ||
      vsc_homog_dashpots(&hs->m, eq.lam, y, rate, f_l, f_x, r_x) != 0) {
    return 1;
  }
  for (int c = 0; c < nb; c++) {
    /* dlambda/dxi_c from the implicit function theorem on R = 0 */
    const double dl = (eq.dR_dlam > 0.0) ? -r_x[c] / eq.dR_dlam : 0.0;
    for (int b = 0; b < nb; b++) {
      jac[c * nb + b] = f_l[b] * dl + (b == c ? f_x[b] : 0.0);
    }
  }
  return 0;
}

static int h_events(void *ctx, double t_s, double voltage_V, double dvdt,
                    const double *y, double *g) {
  (void)t_s;
  vsc_homog_sys *hs = ctx;
  vsc_eq eq;
  double rate[VSC_MAX_BRANCHES];
  double r_x[VSC_MAX_BRANCHES];
  if (solve(hs, y, voltage_V, &eq) != 0 ||
      vsc_homog_dashpots(&hs->m, eq.lam, y, rate, NULL, NULL, r_x) != 0) {
    return -1;
  }
  g[VSC_EVENT_MARGIN] = eq.margin;
  /* The dead load keeps the homogeneous membrane taut: it never wrinkles. */
  g[VSC_EVENT_WRINKLE] = 1.0;
  if (eq.beyond) {
    g[VSC_EVENT_DSTRAIN] = 1.0;
    return 0;
  }
  /* dlambda/dt = -(sum_b R_xi_b xi_b' + R_V V') / R_lambda with
   * R_lambda > 0 on the branch: keep the numerator, scaled to Pa/s per mu. */
  const double l2 = eq.lam * eq.lam;
  double num = 2.0 * hs->m.c_F_per_m3 * voltage_V * l2 * l2 * dvdt;
  for (int b = 0; b < hs->m.nb; b++) {
    num -= r_x[b] * rate[b];
  }
  g[VSC_EVENT_DSTRAIN] = num / hs->m.mu_ref_Pa;
  return 0;
}

int vsc_homog_sys_stretch(vsc_homog_sys *hs, double voltage_V,
                          const double *y, double *lam, int *beyond) {
  vsc_eq eq;
  if (solve(hs, y, voltage_V, &eq) != 0) {
    return -1;
  }
  *lam = eq.lam;
  *beyond = eq.beyond;
  return 0;
}

static int h_observe(void *ctx, double voltage_V, const double *y,
                     double *stretch, double *strain) {
  vsc_homog_sys *hs = ctx;
  int beyond = 0;
  if (vsc_homog_sys_stretch(hs, voltage_V, y, stretch, &beyond) != 0) {
    return -1;
  }
  *strain = vsc_homog_strain(&hs->m, *stretch);
  return 0;
}

static int h_history_row(void *ctx, double voltage_V, const double *y,
                         double *row) {
  vsc_homog_sys *hs = ctx;
  double lam = 0.0;
  double strain = 0.0;
  if (h_observe(ctx, voltage_V, y, &lam, &strain) != 0) {
    return -1;
  }
  row[0] = lam;
  for (int b = 0; b < hs->m.nb; b++) {
    row[1 + b] = y[b];
  }
  row[1 + hs->m.nb] = strain;
  return 0;
}

static const vsc_system_ops homog_ops = {
    .initial = h_initial,
    .rhs = h_rhs,
    .jac = h_jac,
    .events = h_events,
    .observe = h_observe,
    .history_row = h_history_row,
    .locate = NULL,
    .profile = NULL,
};

void vsc_homog_system(vsc_homog_sys *hs, const vsc_config *cfg,
                      vsc_system *sys) {
  vsc_homog_init(&hs->m, cfg);
  hs->hint = hs->m.lp;
  hs->newton = 0;
  const int nb = hs->m.nb;
  snprintf(hs->names[0], sizeof hs->names[0], "stretch");
  for (int b = 0; b < nb; b++) {
    snprintf(hs->names[1 + b], sizeof hs->names[1 + b], "xi_%s", cfg->branch[b].name);
  }
  snprintf(hs->names[1 + nb], sizeof hs->names[1 + nb], "areal_strain");
  for (int j = 0; j < nb + 2; j++) {
    hs->name_ptr[j] = hs->names[j];
  }
  sys->ops = &homog_ops;
  sys->ctx = hs;
  sys->n = nb;
  sys->n_hist = nb + 2;
  sys->hist_names = hs->name_ptr;
  sys->newton_iters = &hs->newton;
  sys->prof_rows = 0;
  sys->prof_cols = 0;
  sys->prof_names = NULL;
}
