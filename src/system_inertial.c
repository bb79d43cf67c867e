/* The homogeneous membrane with inertia as a vsc_system (system_inertial.h).
 *
 * Physics from homog.c (the force balance's A, the dashpot rates, the free
 * energy) and equilibrium.c (f_p and its slope for the snap-through margin,
 * the start's equilibrium); no equilibrium is solved while integrating.
 *
 * Energy per unit reference volume (docs/model.md, "Inertia"): the force
 * balance with its inertial term, times 2 lambda', reads
 *   d(W + m lambda'^2)/dt = 2 (sigma_p/lambda_p) lambda' + 2 c X^2 lambda^3 lambda'
 *                           - sum_b 2 sigma_b^2 / eta_b,
 * so V dq + (2 sigma_p/lambda_p) dlambda = d(F + T) + D dt as without
 * inertia, with the kinetic energy T = m lambda'^2 in the stored energy. */
#include "system_inertial.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "equilibrium.h"
#include "spring.h"
#include "system_homog.h"

#define PI_VALUE 3.14159265358979323846

/* quadrature slots after is->iq, as the quasi-static model's */
enum { Q_ELEC = VSC_HQ_ELEC, Q_DISS = VSC_HQ_DISS, Q_HEAT = VSC_HQ_HEAT };

/* the state's layout */
enum { I_LAM = 0, I_VEL = 1, I_XI = 2 };

double vsc_inertial_mass(const vsc_config *cfg) {
  const double lp = cfg->prestretch;
  const double r0 = cfg->geometry.electrode_radius_m / lp;
  const double w = cfg->electrode_thickness_m * lp * lp / cfg->thickness_m;
  const double rho = cfg->inertia.density_kg_per_m3 + (w > 0.0 ? w * cfg->electrode_density_kg_per_m3 : 0.0);
  return 0.25 * r0 * r0 * rho;
}

/* The electrical drive: V, or u behind a resistance. */
static double drive(const vsc_inertial_sys *is, double voltage_V, const double *y) {
  return is->rc ? y[is->iu] : voltage_V;
}

static int power(const vsc_inertial_sys *is) { return is->rc ? VSC_EQ_CHARGE : VSC_EQ_VOLTAGE; }

/* R = A - c X^2 lambda^p at the state; -1 outside the admissible range. */
static int residual(const vsc_inertial_sys *is, double voltage_V, const double *y, double *r) {
  const double lam = y[I_LAM];
  double a = 0.0;
  if (vsc_homog_A(&is->m, lam, y + I_XI, &a, NULL, NULL) != 0) {
    return -1;
  }
  const double x = drive(is, voltage_V, y);
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  const double cx2 = is->m.c_F_per_m3 * x * x;
  *r = is->rc ? a - cx2 / l4 : a - cx2 * l4;
  return 0;
}

static double film_voltage(const vsc_inertial_sys *is, double voltage_V, const double *y) {
  if (!is->rc) {
    return voltage_V;
  }
  const double l2 = y[I_LAM] * y[I_LAM];
  return y[is->iu] / (l2 * l2);
}

static int i_initial(void *ctx, double *y) {
  vsc_inertial_sys *is = ctx;
  const vsc_homog *m = &is->m;
  vsc_homog_rest(m, y + I_XI);
  y[I_VEL] = 0.0;
  y[I_LAM] = m->lp;
  if (is->rc) {
    y[is->iu] = 0.0; /* the film starts uncharged, as without inertia */
  }
  /* at rest on the equilibrium at the start's drive (the prestretch itself
   * at zero drive: exactly, as the quasi-static model's projection) */
  const double x = is->rc ? 0.0 : is->v_start_V;
  if (x != 0.0) {
    vsc_eq eq;
    if (vsc_eq_solve(m, y + I_XI, x, power(is), m->lp, &eq) == 0 && !eq.beyond) {
      y[I_LAM] = eq.lam;
      is->newton += eq.iters;
    }
  }
  for (int i = 0; i < is->nq; i++) {
    y[is->iq + i] = 0.0;
  }
  return 0;
}

static int i_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_inertial_sys *is = ctx;
  const vsc_homog *m = &is->m;
  const double lam = y[I_LAM];
  double rate[VSC_HOMOG_MAX_VISCOUS];
  double r = 0.0;
  if (residual(is, voltage_V, y, &r) != 0 || vsc_homog_dashpots(m, lam, y + I_XI, rate, NULL, NULL, NULL) != 0) {
    return 1; /* outside the admissible range: a trial step too long */
  }
  ydot[I_LAM] = y[I_VEL];
  ydot[I_VEL] = -r / (is->mass_Pa_s2 * lam);
  for (int k = 0; k < m->nv; k++) {
    ydot[I_XI + k] = rate[k];
  }
  const double c = m->c_F_per_m3;
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  double udot = 0.0;
  double vf = voltage_V;
  if (is->rc) {
    vf = y[is->iu] / l4;
    udot = is->k_per_s * (voltage_V - vf);
    ydot[is->iu] = udot;
  }
  if (is->nq == 0) {
    return 0;
  }
  ydot[is->iq + Q_DISS] = vsc_homog_dissipation(m, lam, y + I_XI, rate);
  if (!is->rc) {
    ydot[is->iq + Q_ELEC] = c * l4 * voltage_V * dvdt; /* q dV/dt: the work follows by parts */
  } else {
    const double e = voltage_V - vf;
    ydot[is->iq + Q_ELEC] = c * vf * udot; /* V_f dq/dt, q = c u */
    ydot[is->iq + Q_HEAT] = is->heat_per_ohm_m3 * e * e;
  }
  return 0;
}

/* A rate exactly 0 counts as rising: a state at rest is no maximum. */
static double nonzero(double g) { return g == 0.0 ? DBL_MIN : g; }

/* D = lambda A' - p A (the sign of f_p') and D' = lambda A'' + (1 - p) A'. */
static int eval_d(const vsc_inertial_sys *is, double lam, const double *xi, double *d, double *dd) {
  double a = 0.0;
  double a1 = 0.0;
  double a2 = 0.0;
  if (vsc_homog_A(&is->land, lam, xi, &a, &a1, &a2) != 0) {
    return -1;
  }
  const int p = power(is);
  *d = lam * a1 - p * a;
  *dd = lam * a2 + (1 - p) * a1;
  return 0;
}

/* stationary points of f_p: relative step and iterations of their Newton
 * iteration, relative step of the scan that brackets them otherwise */
#define STAT_TOL 1e-13
#define STAT_ITERS 30
#define SCAN_REL 0.02

/* The zero of D near lam (a stationary point of f_p), by Newton from lam:
 * a maximum of f_p (want_max: D' < 0 there) or a minimum; -1 when the
 * iteration leaves (lo, hi), does not converge or finds the other kind. */
static int stationary_newton(const vsc_inertial_sys *is, const double *xi, double lam, double lo, double hi,
                             int want_max, double *out) {
  for (int it = 0; it < STAT_ITERS; it++) {
    double d = 0.0;
    double dd = 0.0;
    if (eval_d(is, lam, xi, &d, &dd) != 0 || dd == 0.0) {
      return -1;
    }
    const double next = lam - d / dd;
    if (!(next > lo && next < hi)) {
      return -1;
    }
    if (fabs(next - lam) <= STAT_TOL * lam) {
      if (want_max ? !(dd < 0.0) : !(dd > 0.0)) {
        return -1;
      }
      *out = next;
      return 0;
    }
    lam = next;
  }
  return -1;
}

/* The zero of D in [lo, hi] where it changes sign (bisection). */
static int stationary_bisect(const vsc_inertial_sys *is, const double *xi, double lo, double hi, double *out) {
  double d_lo = 0.0;
  double dd = 0.0;
  if (eval_d(is, lo, xi, &d_lo, &dd) != 0) {
    return -1;
  }
  for (int it = 0; it < 200 && hi - lo > STAT_TOL * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    double d = 0.0;
    if (eval_d(is, mid, xi, &d, &dd) != 0) {
      return -1;
    }
    if ((d > 0.0) == (d_lo > 0.0)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  *out = 0.5 * (lo + hi);
  return 0;
}

/* The first stationary point of f_p above lam where D changes sign from
 * positive to negative (want_max: a maximum) or from negative to positive
 * (a minimum), by a scan in steps of SCAN_REL up to the admissible limit
 * or the runaway bound; INFINITY when none. */
static int stationary_scan(const vsc_inertial_sys *is, const double *xi, double lam, int want_max, double *out) {
  const double lim = fmin(vsc_homog_lambda_limit(&is->land, xi), is->lam_run);
  double d0 = 0.0;
  double dd = 0.0;
  *out = INFINITY;
  if (!(lam < lim) || eval_d(is, lam, xi, &d0, &dd) != 0) {
    return -1;
  }
  double x = lam;
  while (x < lim) {
    double next = fmin(x * (1.0 + SCAN_REL), 0.5 * (x + lim));
    if (next - x <= STAT_TOL * x) {
      break;
    }
    double d = 0.0;
    if (eval_d(is, next, xi, &d, &dd) != 0) {
      return -1;
    }
    if (want_max ? (d0 > 0.0 && !(d > 0.0)) : (!(d0 > 0.0) && d > 0.0)) {
      return stationary_bisect(is, xi, x, next, out);
    }
    d0 = d;
    x = next;
  }
  return 0;
}

/* The fold (the first maximum of f_p above lambda_p / 2) and the minimum
 * after it at dashpot stretches xi, by Newton from their stretches at
 * rest, or by the scan. The result depends on the state alone (no hidden
 * warm start). *lam_f = INFINITY when f_p has no fold at these dashpots
 * (one basin). */
/* The lowest stretch the scan starts from: lambda_p / 2, or, when a
 * spring locks there (a branch whose dashpot has crept far: its spring in
 * compression), just above the lowest admissible stretch below anchor (an
 * admissible one, the state's). */
static double scan_start(const vsc_inertial_sys *is, const double *xi, double anchor) {
  double lo = 0.5 * is->land.lp;
  double d = 0.0;
  double dd = 0.0;
  if (lo >= anchor || eval_d(is, lo, xi, &d, &dd) == 0) {
    return fmin(lo, anchor);
  }
  double hi = anchor;
  for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    if (eval_d(is, mid, xi, &d, &dd) == 0) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

static int stationary_points(const vsc_inertial_sys *is, const double *xi, double anchor, double *lam_f,
                             double *lam_m) {
  const double lim = fmin(vsc_homog_lambda_limit(&is->land, xi), is->lam_run);
  *lam_m = INFINITY;
  if (stationary_newton(is, xi, is->lam_fold0, 1.0, lim, 1, lam_f) != 0 &&
      stationary_scan(is, xi, scan_start(is, xi, anchor), 1, lam_f) != 0) {
    return -1;
  }
  if (!isfinite(*lam_f)) {
    return 0;
  }
  if (!isfinite(is->lam_min0) || stationary_newton(is, xi, is->lam_min0, *lam_f, lim, 0, lam_m) != 0 ||
      !(*lam_m > *lam_f * (1.0 + STAT_TOL))) {
    if (stationary_scan(is, xi, *lam_f * (1.0 + 1e-9), 0, lam_m) != 0) {
      return -1;
    }
  }
  return 0;
}

/* The saddle stretch at state y (system_inertial.h): the root of f_p = L
 * between the fold and the minimum of f_p; continued linearly in L below
 * the fold stretch when L is above the fold's f_p, above the minimum's
 * stretch when L is below its f_p, so that it is continuous in the state. */
/* The landscape's viscous states (is->land's layout) from the model's. */
static void land_states(const vsc_inertial_sys *is, const double *xi_m, double *xi) {
  for (int k = 0; k < is->land.nb; k++) {
    const int b = is->land_branch[k];
    const int n = is->m.fl[b] ? VSC_FL_STATES_HOMOG : 1;
    for (int i = 0; i < n; i++) {
      xi[is->land.off[k] + i] = xi_m[is->m.off[b] + i];
    }
  }
}

static int saddle(const vsc_inertial_sys *is, double voltage_V, const double *y, double *lam_s) {
  double xi[VSC_HOMOG_MAX_VISCOUS];
  land_states(is, y + I_XI, xi);
  const int p = power(is);
  double lf = 0.0;
  double lm = 0.0;
  if (stationary_points(is, xi, y[I_LAM], &lf, &lm) != 0) {
    return -1;
  }
  if (!isfinite(lf)) {
    /* no fold at these dashpots: one basin, the lower one's */
    *lam_s = INFINITY;
    return 0;
  }
  const double x = drive(is, voltage_V, y);
  const double level = is->land.c_F_per_m3 * x * x;
  double ff = 0.0;
  double fp = 0.0;
  if (vsc_eq_f(&is->land, lf, xi, p, &ff, &fp) != 0) {
    return -1;
  }
  if (level >= ff) {
    *lam_s = lf - (lf - is->land.lp) * (level - ff) / ff;
    return 0;
  }
  double fm = 0.0;
  if (isfinite(lm)) {
    if (vsc_eq_f(&is->land, lm, xi, p, &fm, &fp) != 0) {
      return -1;
    }
    if (level <= fm) {
      *lam_s = lm + (lm - is->land.lp) * (fm - level) / ff;
      return 0;
    }
  }
  /* f_p falls from ff at lf to fm at lm (or towards the bound): bisection
   * on f_p - L, Newton steps inside the bracket */
  double lo = lf;
  double hi = isfinite(lm) ? lm : fmin(vsc_homog_lambda_limit(&is->land, xi), is->lam_run);
  double lam = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && hi - lo > STAT_TOL * hi; it++) {
    double f = 0.0;
    if (vsc_eq_f(&is->land, lam, xi, p, &f, &fp) != 0) {
      return -1;
    }
    if (f > level) {
      lo = lam;
    } else {
      hi = lam;
    }
    double next = fp < 0.0 ? lam - (f - level) / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    if (fabs(next - lam) <= STAT_TOL * lam) {
      lam = next;
      break;
    }
    lam = next;
  }
  *lam_s = lam;
  return 0;
}

static int i_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  (void)t_s;
  (void)dvdt;
  vsc_inertial_sys *is = ctx;
  const double lam = y[I_LAM];
  g[VSC_EVENT_MARGIN] = 1.0;
  g[VSC_EVENT_SNAP_BACK] = -1.0;
  if (is->has_fold) {
    double lam_s = 0.0;
    if (saddle(is, voltage_V, y, &lam_s) != 0) {
      return -1;
    }
    /* out of the lower basin, and back into it (a single basin: inert) */
    if (isfinite(lam_s)) {
      g[VSC_EVENT_MARGIN] = (lam_s - lam) / is->m.lp;
      g[VSC_EVENT_SNAP_BACK] = (lam - lam_s) / is->m.lp;
    }
  }
  g[VSC_EVENT_DSTRAIN] = nonzero(y[I_VEL] / is->omega_ref);
  g[VSC_EVENT_DFILM] = 1.0;
  g[VSC_EVENT_WRINKLE] = 1.0;
  g[VSC_EVENT_SWITCH] = 1.0;
  g[VSC_EVENT_RUNAWAY] = (is->lam_run - lam) / is->lam_run;
  if (is->rc) {
    /* V_f = u / lambda^4: V_f' = u' / lambda^4 - 4 u lambda' / lambda^5 */
    const double l2 = lam * lam;
    const double l4 = l2 * l2;
    const double u = y[is->iu];
    const double udot = is->k_per_s * (voltage_V - u / l4);
    const double dvf = udot / l4 - 4.0 * u * y[I_VEL] / (l4 * lam);
    g[VSC_EVENT_DFILM] = nonzero((u >= 0.0 ? dvf : -dvf) / is->k_per_s);
  }
  return 0;
}

static int i_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  vsc_inertial_sys *is = ctx;
  *stretch = y[I_LAM];
  *strain = vsc_homog_strain(&is->m, y[I_LAM]);
  *film_V = film_voltage(is, voltage_V, y);
  return 0;
}

/* ops->extremes: the quasi-static model's at the state's stretch. */
static int i_extremes(void *ctx, double voltage_V, const double *y, vsc_extremes *x) {
  (void)voltage_V;
  vsc_inertial_sys *is = ctx;
  vsc_homog_extremes(&is->m, y[I_LAM], y + I_XI, x);
  return 0;
}

static int i_history_row(void *ctx, double voltage_V, const double *y, double *row) {
  vsc_inertial_sys *is = ctx;
  row[0] = y[I_LAM];
  const int nx = vsc_homog_xi_columns(&is->m, y + I_XI, row + 1);
  row[1 + nx] = vsc_homog_strain(&is->m, y[I_LAM]);
  int j = 2 + nx;
  if (is->rc) {
    row[j++] = film_voltage(is, voltage_V, y);
    row[j++] = is->c0_F * y[is->iu];
  }
  row[j] = y[I_VEL];
  return 0;
}

/* Stored energy: the free energy (springs, electrode, electrostatic) and
 * the kinetic energy m lambda'^2, J/m^3. */
static double stored(const vsc_inertial_sys *is, double voltage_V, const double *y) {
  const double v = y[I_VEL];
  return vsc_homog_free_energy(&is->m, y[I_LAM], y + I_XI, film_voltage(is, voltage_V, y)) + is->mass_Pa_s2 * v * v;
}

static int i_cycle_energy(void *ctx, double v0, double lam0, const double *y0, double v1, double lam1, const double *y1,
                          const double *quad, vsc_cycle *cy) {
  vsc_inertial_sys *is = ctx;
  cy->stored_energy_change_J_per_m3 = stored(is, v1, y1) - stored(is, v0, y0);
  vsc_homog_cycle_work(&is->m, is->rc, v0, lam0, v1, lam1, quad, cy);
  return 0;
}

/* A snap-through's direction: out of the lower basin +1, back -1. */
static int i_locate(void *ctx, int event, double voltage_V, const double *y, vsc_event_site *site) {
  (void)ctx;
  (void)voltage_V;
  (void)y;
  site->radius_m = NAN;
  site->deformed_radius_m = NAN;
  site->genuine = 1;
  site->direction = event == VSC_EVENT_MARGIN ? 1 : event == VSC_EVENT_SNAP_BACK ? -1 : 0;
  return 0;
}

static const vsc_system_ops inertial_ops = {
    .initial = i_initial,
    .rhs = i_rhs,
    .events = i_events,
    .observe = i_observe,
    .extremes = i_extremes,
    .history_row = i_history_row,
    .cycle_energy = i_cycle_energy,
    .locate = i_locate,
};

int vsc_inertial_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, double *lam0,
                                   vsc_error *err) {
  vsc_homog m;
  vsc_homog_init(&m, cfg);
  double xi[VSC_HOMOG_MAX_VISCOUS];
  vsc_homog_rest(&m, xi);
  vsc_eq eq;
  if (vsc_eq_solve(&m, xi, voltage_V, VSC_EQ_VOLTAGE, m.lp, &eq) != 0 || eq.beyond || !(eq.dR_dlam > 0.0)) {
    return vsc_error_set(err, VSC_ENOEQUIL, NULL,
                         "no stable equilibrium at %g V with the dashpots at the prestretch (beyond the fold): "
                         "no natural frequency",
                         voltage_V);
  }
  const double mass = vsc_inertial_mass(cfg);
  *f0_Hz = sqrt(eq.dR_dlam / (mass * eq.lam)) / (2.0 * PI_VALUE);
  if (lam0) {
    *lam0 = eq.lam;
  }
  return VSC_OK;
}

void vsc_inertial_system(vsc_inertial_sys *is, const vsc_config *cfg, int energy, double v_start_V, vsc_system *sys) {
  memset(sys, 0, sizeof *sys);
  memset(is, 0, sizeof *is);
  vsc_homog *m = &is->m;
  vsc_homog_init(m, cfg);
  const int nb = m->nb;
  is->mass_Pa_s2 = vsc_inertial_mass(cfg);
  is->v_start_V = v_start_V;
  is->lam_run = VSC_RUNAWAY_RATIO * m->lp;
  is->rc = cfg->circuit.resistance_ohm > 0.0;
  is->iu = I_XI + m->nv;
  is->iq = is->iu + is->rc;
  is->nq = energy ? (is->rc ? 3 : 2) : 0;
  const double l2 = m->lp * m->lp;
  if (is->rc) {
    const double r_ref = cfg->geometry.electrode_radius_m / cfg->prestretch;
    const double area_ref = PI_VALUE * r_ref * r_ref;
    is->c0_F = vsc_config_permittivity_F_per_m(cfg) * area_ref / cfg->thickness_m;
    is->k_per_s = 1.0 / (cfg->circuit.resistance_ohm * is->c0_F);
    is->heat_per_ohm_m3 = 1.0 / (cfg->circuit.resistance_ohm * area_ref * cfg->thickness_m);
  }
  /* the velocity's scale: the natural frequency at rest */
  {
    double xi[VSC_HOMOG_MAX_VISCOUS];
    vsc_homog_rest(m, xi);
    double a = 0.0;
    double a1 = 0.0;
    is->omega_ref = 1.0;
    if (vsc_homog_A(m, m->lp, xi, &a, &a1, NULL) == 0 && a1 > 0.0) {
      is->omega_ref = sqrt(a1 / (is->mass_Pa_s2 * m->lp));
    }
  }
  int j = 0;
  snprintf(is->names[j++], sizeof is->names[0], "stretch");
  for (int b = 0; b < nb; b++) {
    snprintf(is->names[j++], sizeof is->names[0], "xi_%s", cfg->branch[b].name);
    if (m->fl[b]) {
      /* the thickness viscous stretch of a finite-linear branch */
      snprintf(is->names[j++], sizeof is->names[0], "xi3_%s", cfg->branch[b].name);
    }
  }
  snprintf(is->names[j++], sizeof is->names[0], "areal_strain");
  if (is->rc) {
    snprintf(is->names[j++], sizeof is->names[0], "film_voltage_V");
    snprintf(is->names[j++], sizeof is->names[0], "charge_C");
  }
  snprintf(is->names[j++], sizeof is->names[0], "stretch_rate_per_s");
  for (int i = 0; i < j; i++) {
    is->name_ptr[i] = is->names[i];
  }
  sys->ops = &inertial_ops;
  sys->energy = energy;
  sys->ctx = is;
  sys->n_quad = is->nq;
  sys->n = is->iq + is->nq;
  sys->n_events = VSC_EVENT_SNAP_BACK + 1;
  /* a fold is a snap-through, not an end; no formulation switch (its slot
   * is inert, and reported so that the driver needs no restart op) */
  sys->event_role[VSC_EVENT_MARGIN] = VSC_EVENT_ROLE_REPORT;
  sys->event_role[VSC_EVENT_SWITCH] = VSC_EVENT_ROLE_REPORT;
  /* the fold and the minimum of f_p at rest: the starts of their Newton
   * iterations at every state */
  {
    int found = 0;
    double ff = 0.0;
    /* the landscape: the force balance with the branches that are frozen
     * on the membrane's time scale (relaxation time tau' = eta / 6 G0 at
     * least 1 / omega_ref; a finite-linear branch's is its tau, at which
     * its tensor and so its stress relax); a faster branch is relaxed
     * there: no stress */
    is->land = *m;
    is->land.nb = 0;
    is->land.nv = 0;
    for (int b = 0; b < nb; b++) {
      const double taup = m->fl[b] ? 1.0 / m->flb[b].inv_tau
                                   : m->eta_Pa_s[b] / (6.0 * vsc_spring_shear_modulus_Pa(&m->beta[b]));
      if (taup * is->omega_ref >= 1.0) {
        const int k = is->land.nb++;
        is->land_branch[k] = b;
        is->land.beta[k] = m->beta[b];
        is->land.beta_max[k] = m->beta_max[b];
        is->land.eta_Pa_s[k] = m->eta_Pa_s[b];
        is->land.fl[k] = m->fl[b];
        is->land.flb[k] = m->flb[b];
        is->land.off[k] = is->land.nv;
        is->land.nv += m->fl[b] ? VSC_FL_STATES_HOMOG : 1;
      }
    }
    double xi[VSC_HOMOG_MAX_VISCOUS];
    vsc_homog_rest(&is->land, xi);
    is->has_fold = vsc_eq_fold(&is->land, xi, power(is), m->lp, &found, &is->lam_fold0, &ff) == 0 && found;
    is->lam_min0 = INFINITY;
    if (is->has_fold && stationary_scan(is, xi, is->lam_fold0 * (1.0 + 1e-9), 0, &is->lam_min0) != 0) {
      is->lam_min0 = INFINITY;
    }
  }
  for (int i = 0; i < sys->n; i++) {
    /* stretches 1; the stretch rate ~ omega_ref per unit stretch; u ~ V lambda^4;
     * energies in units of the modulus */
    sys->atol_scale[i] = i == I_VEL                ? is->omega_ref
                         : i < is->iu              ? 1.0
                         : (is->rc && i == is->iu) ? l2 * l2
                                                   : m->mu_ref_Pa;
  }
  sys->n_hist = j;
  sys->hist_names = is->name_ptr;
  sys->newton_iters = &is->newton;
}
