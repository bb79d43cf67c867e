/* Binding of the homogeneous model (homog.c + equilibrium.c) to the
 * integrator's system interface, in two formulations (system_homog.h):
 * - dashpot form: lambda is eliminated: at every instant it is the root
 *   of (1') on the branch followed so far, so the ODE is in the dashpot
 *   stretches (and the charge, behind a resistance) only;
 * - index-reduced form: lambda is a state whose rate follows from
 *   differentiating (1') in time, projected back onto it at every piece
 *   start; observables are taken at the projected lambda.
 *
 * Energy per unit reference volume of elastomer (docs/energy.md): with
 * dW/dlambda = 2 sigma / lambda for every equibiaxial spring, (1') times
 * 2/lambda reads dW/dlambda = 2 sigma_p/lambda_p + 2 c V^2 lambda^3, whence
 *   V dq + (2 sigma_p/lambda_p) dlambda = dF + sum_b (2 sigma_b^2/eta_b) dt,
 *   F = W_alpha(lambda) + sum_b W_b(lambda/xi_b) + w W_gamma(lambda/lambda_p)
 *       + c V^2 lambda^4 / 2,   q = c V lambda^4. */
#include "system_homog.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch_fl.h"
#include "equilibrium.h"
#include "spring.h"

#define PI_VALUE 3.14159265358979323846

/* quadrature slots after hs->iq */
enum { Q_ELEC = VSC_HQ_ELEC, Q_DISS = VSC_HQ_DISS, Q_HEAT = VSC_HQ_HEAT };

/* The index-reduced formulation in one pass over the springs: A and
 * dA/dlambda at lambda (as vsc_homog_A), the dashpot rates and dR/dxi_b
 * (as vsc_homog_dashpots), and (drate, may be NULL) d rate_b / d lambda.
 * Returns -1 outside the admissible range. */
static inline __attribute__((always_inline)) int reduced_terms(const vsc_homog_sys *hs, double lam, const double *xi,
                                                               double *A, double *A1, double *rate, double *dR_dxi,
                                                               double *drate) {
  const vsc_homog *m = &hs->m;
  double s = 0.0;
  double s1 = 0.0;
  /* every spring's 1/stretch from 1/lambda: lambda_p / lambda, xi_b / lambda */
  const double il = 1.0 / lam;
  if (vsc_spring_eval_inv(&m->alpha, lam, il, &s, &s1, NULL) != 0) {
    return -1;
  }
  double a0 = s - m->load_Pa * lam;
  double a1 = s1 - m->load_Pa;
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      /* finite-linear: its stress, the rates of its two states and dR/dz */
      if (vsc_fl_stress(&m->flb[b], lam, xi + k, &s, &s1, NULL, dR_dxi + k) != 0) {
        return -1;
      }
      a0 += s;
      a1 += s1;
      vsc_fl_rates(&m->flb[b], lam, xi + k, rate + k, drate ? drate + k : NULL);
      continue;
    }
    const double inv = 1.0 / xi[k];
    const double a = lam * inv;
    if (vsc_spring_eval_inv(&m->beta[b], a, xi[k] * il, &s, &s1, NULL) != 0) {
      return -1;
    }
    a0 += s;
    a1 += s1 * inv;
    rate[k] = xi[k] * s * hs->inv_eta[b];
    dR_dxi[k] = -s1 * a * inv;
    if (drate) {
      drate[k] = s1 * hs->inv_eta[b]; /* d rate_b / d lambda */
    }
  }
  if (m->w > 0.0) {
    if (vsc_spring_eval_inv(&m->gamma, lam * hs->inv_lp, m->lp * il, &s, &s1, NULL) != 0) {
      return -1;
    }
    a0 += m->w * s;
    a1 += m->w * s1 * hs->inv_lp;
  }
  *A = a0;
  *A1 = a1;
  return 0;
}

/* The electrical drive of the equilibrium: V, or u behind a resistance. */
static double drive(const vsc_homog_sys *hs, double voltage_V, const double *y) {
  return hs->rc ? y[hs->iu] : voltage_V;
}

static int power(const vsc_homog_sys *hs) { return hs->rc ? VSC_EQ_CHARGE : VSC_EQ_VOLTAGE; }

/* The equilibrium on the branch at state y: from the last root (dashpot
 * form), or from the state's own lambda (index-reduced form, which keeps
 * no hidden warm start). */
static int solve(vsc_homog_sys *hs, const double *y, double voltage_V, vsc_eq *eq) {
  double hint = hs->hint;
  if (hs->ix) {
    /* the state's lambda; past the admissible limit (a near-rigid spring,
     * rounding), the admissible stretch closest to it */
    hint = y[0];
    const double lim = vsc_homog_lambda_limit(&hs->m, y + 1);
    if (!(hint < lim)) {
      hint = nextafter(lim, 0.0);
    }
  }
  if (vsc_eq_solve(&hs->m, y + hs->ix, drive(hs, voltage_V, y), power(hs), hint, eq) != 0) {
    return -1;
  }
  hs->newton += eq->iters;
  if (!hs->ix) {
    hs->hint = eq->lam;
  }
  return 0;
}

/* a start this close to the root (relative) makes one solve exact */
#define PROJECT_EXACT_REL 1e-12

/* The projection of the index-reduced state onto (1'): solved to
 * rounding, however far the state's lambda has drifted (the solve's early
 * exit assumes a start close to the root; a second solve from its answer
 * takes its full step). The dashpot form's solve starts from the last root
 * and needs no second one. */
static int project_solve(vsc_homog_sys *hs, const double *y, double voltage_V, vsc_eq *eq) {
  double z[VSC_MAX_STATES];
  if (hs->ix) {
    memcpy(z, y, (size_t)(hs->iu + hs->rc) * sizeof *z);
    /* At zero drive with every dashpot at the prestretch the equilibrium
     * is the prestretch itself (the load is defined so): exactly, where a
     * solve resolves it only to the rounding of A near its root. */
    if (drive(hs, voltage_V, y) == 0.0 && vsc_homog_at_rest(&hs->m, y + 1)) {
      z[0] = hs->m.lp;
      y = z;
    }
  }
  if (solve(hs, y, voltage_V, eq) != 0) {
    return -1;
  }
  /* the state was on (1') to rounding already: the solve's first update
   * was its answer */
  if (!hs->ix || eq->beyond || fabs(eq->lam - y[0]) <= PROJECT_EXACT_REL * eq->lam) {
    return 0;
  }
  z[0] = eq->lam;
  return solve(hs, z, voltage_V, eq);
}

/* project_solve, or (index-reduced) the last one's answer when the state
 * it reads (lambda, xi, u) and the voltage are bitwise those of the last
 * one: the same answer and the same Newton count as solving again. */
static int project(vsc_homog_sys *hs, const double *y, double voltage_V, vsc_eq *eq) {
  const size_t nk = (size_t)(hs->iu + hs->rc);
  if (!hs->ix) {
    return project_solve(hs, y, voltage_V, eq);
  }
  if (hs->proj_valid && memcmp(&voltage_V, &hs->proj_v, sizeof voltage_V) == 0 &&
      memcmp(y, hs->proj_y, nk * sizeof *y) == 0) {
    *eq = hs->proj_eq;
    hs->newton += hs->proj_iters;
    return 0;
  }
  const long n0 = hs->newton;
  hs->proj_valid = 0;
  if (project_solve(hs, y, voltage_V, eq) != 0) {
    return -1;
  }
  hs->proj_valid = 1;
  hs->proj_v = voltage_V;
  memcpy(hs->proj_y, y, nk * sizeof *y);
  hs->proj_eq = *eq;
  hs->proj_iters = hs->newton - n0;
  return 0;
}

static int h_initial(void *ctx, double *y) {
  vsc_homog_sys *hs = ctx;
  if (hs->ix) {
    y[0] = hs->m.lp;
    hs->newton_mode = 0;
  }
  vsc_homog_rest(&hs->m, y + hs->ix);
  if (hs->rc) {
    y[hs->iu] = 0.0;
  }
  for (int i = 0; i < hs->nq; i++) {
    y[hs->iq + i] = 0.0;
  }
  hs->hint = hs->m.lp;
  return 0;
}

static int h_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_homog_sys *hs = ctx;
  vsc_eq eq;
  if (solve(hs, y, voltage_V, &eq) != 0) {
    return 1;
  }
  /* Past the fold the rate is continued with lambda held at the fold
   * stretch: the run is stopped at the fold event, this only keeps the
   * right-hand side continuous for the step that brackets it. */
  if (vsc_homog_dashpots(&hs->m, eq.lam, y, ydot, NULL, NULL, NULL) != 0) {
    return 1;
  }
  const double c = hs->m.c_F_per_m3;
  const double l2 = eq.lam * eq.lam;
  const double l4 = l2 * l2;
  if (hs->nq > 0) {
    ydot[hs->iq + Q_DISS] = vsc_homog_dissipation(&hs->m, eq.lam, y, ydot);
  }
  if (!hs->rc) {
    if (hs->nq > 0) {
      ydot[hs->iq + Q_ELEC] = c * l4 * voltage_V * dvdt; /* q dV/dt: the work follows by parts */
    }
    return 0;
  }
  const double u = y[hs->iu];
  const double vf = u / l4;
  const double e = voltage_V - vf;
  const double udot = hs->k_per_s * e;
  ydot[hs->iu] = udot;
  if (hs->nq > 0) {
    ydot[hs->iq + Q_ELEC] = c * vf * udot; /* V_f dq/dt, q = c u */
    ydot[hs->iq + Q_HEAT] = hs->heat_per_ohm_m3 * e * e;
  }
  return 0;
}

static int h_jac(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *jac) {
  (void)t_s;
  vsc_homog_sys *hs = ctx;
  const vsc_homog *m = &hs->m;
  const int nv = m->nv;
  const int n = hs->iq + hs->nq;
  const int nq = hs->nq;
  vsc_eq eq;
  double rate[VSC_HOMOG_MAX_VISCOUS];
  double f_l[VSC_HOMOG_MAX_VISCOUS];
  double f_x[VSC_HOMOG_MAX_VISCOUS];
  double r_x[VSC_HOMOG_MAX_VISCOUS];
  if (solve(hs, y, voltage_V, &eq) != 0 || vsc_homog_dashpots(m, eq.lam, y, rate, f_l, f_x, r_x) != 0) {
    return 1;
  }
  const double lam = eq.lam;
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  const double c = m->c_F_per_m3;
  /* dlambda/dy_j from the implicit function theorem on R = 0 (0 past the
   * fold, where lambda is held). */
  double dl[VSC_MAX_STATES] = {0};
  double lrow[VSC_MAX_STATES] = {0}; /* d(ydot_i)/dlambda at fixed y */
  for (int i = 0; i < n * n; i++) {
    jac[i] = 0.0;
  }
  const int ok = eq.dR_dlam > 0.0;
  for (int k = 0; k < nv; k++) {
    dl[k] = ok ? -r_x[k] / eq.dR_dlam : 0.0;
    lrow[k] = f_l[k];
    jac[k * n + k] = f_x[k];
  }
  /* dissipation: sum_b 2 sigma_b^2 / eta_b with sigma_b = sigma(lambda/xi_b);
   * a finite-linear branch's from branch_fl.c */
  for (int b = 0; b < m->nb && nq > 0; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      double dd_dlam = 0.0;
      double dd_dz[VSC_FL_STATES_HOMOG];
      (void)vsc_fl_dissipation(&m->flb[b], lam, y + k, &dd_dlam, dd_dz);
      lrow[hs->iq + Q_DISS] += dd_dlam;
      for (int i = 0; i < VSC_FL_STATES_HOMOG; i++) {
        jac[(k + i) * n + hs->iq + Q_DISS] = dd_dz[i];
      }
      continue;
    }
    const double eta = m->eta_Pa_s[b];
    const double sigma = rate[k] * eta / y[k];
    const double s1 = f_l[k] * eta; /* d sigma_b / d(lambda/xi_b) */
    lrow[hs->iq + Q_DISS] += 4.0 * sigma * s1 / (y[k] * eta);
    jac[k * n + hs->iq + Q_DISS] = -4.0 * sigma * s1 * lam / (y[k] * y[k] * eta);
  }
  if (!hs->rc) {
    if (nq > 0) {
      lrow[hs->iq + Q_ELEC] = 4.0 * c * l2 * lam * voltage_V * dvdt;
    }
  } else {
    const int iu = hs->iu;
    const double u = y[iu];
    const double k = hs->k_per_s;
    const double l5 = l4 * lam;
    /* R_u = -2 c u / lambda^4 */
    dl[iu] = ok ? 2.0 * c * u / l4 / eq.dR_dlam : 0.0;
    jac[iu * n + iu] = -k / l4;
    lrow[iu] = 4.0 * k * u / l5;
  }
  if (hs->rc && nq > 0) {
    const int iu = hs->iu;
    const double u = y[iu];
    const double k = hs->k_per_s;
    const double l5 = l4 * lam;
    const double e = voltage_V - u / l4;
    /* c k (u V / lambda^4 - u^2 / lambda^8) */
    jac[iu * n + hs->iq + Q_ELEC] = c * k * (voltage_V / l4 - 2.0 * u / (l4 * l4));
    lrow[hs->iq + Q_ELEC] = c * k * (-4.0 * u * voltage_V / l5 + 8.0 * u * u / (l5 * l4));
    /* heat (V - u / lambda^4)^2 / (R V_ref) */
    jac[iu * n + hs->iq + Q_HEAT] = -2.0 * hs->heat_per_ohm_m3 * e / l4;
    lrow[hs->iq + Q_HEAT] = 8.0 * hs->heat_per_ohm_m3 * e * u / l5;
  }
  for (int j = 0; j < n; j++) {
    if (dl[j] == 0.0) {
      continue;
    }
    for (int i = 0; i < n; i++) {
      jac[j * n + i] += lrow[i] * dl[j];
    }
  }
  return 0;
}

/* lambda' = num / R_lambda, num = -(sum_b R_xi_b xi_b' + R_X X'): the
 * numerator, and u' behind a resistance. */
static inline double rate_numerator(const vsc_homog_sys *hs, double voltage_V, double dvdt, double lam, const double *y,
                                    const double *rate, const double *r_x, double *udot) {
  const double c = hs->m.c_F_per_m3;
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  double num;
  if (!hs->rc) {
    num = 2.0 * c * voltage_V * l4 * dvdt;
  } else {
    const double u = y[hs->iu];
    *udot = hs->k_per_s * (voltage_V - u / l4);
    num = 2.0 * c * u / l4 * *udot;
  }
  for (int k = 0; k < hs->m.nv; k++) {
    num -= r_x[k] * rate[k];
  }
  return num;
}

/* A rate that is exactly 0 (a creep relaxed to rounding, a hold with no
 * dashpot) counts as rising: a flat stretch is no maximum. */
static double nonzero(double g) { return g == 0.0 ? DBL_MIN : g; }

/* The equilibrium quantities the events need at the index-reduced
 * state's own lambda (no solve: the state is on the force balance to the
 * integration's accuracy): as vsc_eq_solve would report them there.
 * Returns -1 when the state is outside the admissible range or past its
 * fold (the caller then solves). */
static int at_state(const vsc_homog_sys *hs, double voltage_V, const double *y, vsc_eq *eq, double *rate, double *r_x) {
  const vsc_homog *m = &hs->m;
  const double lam = y[0];
  double a = 0.0;
  double a1 = 0.0;
  if (reduced_terms(hs, lam, y + 1, &a, &a1, rate, r_x, NULL) != 0) {
    return -1;
  }
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  const double x = drive(hs, voltage_V, y);
  const double cx2 = m->c_F_per_m3 * x * x;
  /* f = A lambda^-p, lambda f' = (lambda A' - p A) lambda^-p */
  double lfp;
  if (hs->rc) {
    eq->dR_dlam = a1 + 4.0 * cx2 / (l4 * lam);
    lfp = (lam * a1 + 4.0 * a) * l4;
  } else {
    eq->dR_dlam = a1 - 4.0 * cx2 * l2 * lam;
    lfp = (lam * a1 - 4.0 * a) / l4;
  }
  if (!(eq->dR_dlam > 0.0) || !(lfp > 0.0)) {
    return -1;
  }
  eq->lam = lam;
  eq->margin = lfp * hs->mscale / m->mu_ref_Pa;
  eq->beyond = 0;
  eq->iters = 0;
  return 0;
}

static int h_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  (void)t_s;
  vsc_homog_sys *hs = ctx;
  vsc_eq eq;
  double rate[VSC_HOMOG_MAX_VISCOUS];
  double r_x[VSC_HOMOG_MAX_VISCOUS];
  if ((!hs->ix || hs->newton_mode || at_state(hs, voltage_V, y, &eq, rate, r_x) != 0) &&
      (solve(hs, y, voltage_V, &eq) != 0 ||
       vsc_homog_dashpots(&hs->m, eq.lam, y + hs->ix, rate, NULL, NULL, r_x) != 0)) {
    return -1;
  }
  g[VSC_EVENT_MARGIN] = eq.margin;
  if (hs->ix) {
    /* index-reduced: Newton mode below the switch margin (never back
     * inside a piece); slots 2-3 inert unless set below */
    g[VSC_EVENT_DFILM] = 1.0;
    g[VSC_EVENT_WRINKLE] = 1.0;
    g[VSC_EVENT_SWITCH] = hs->newton_mode ? 1.0 : eq.margin - hs->margin_switch;
  }
  if (eq.beyond) {
    g[VSC_EVENT_DSTRAIN] = 1.0;
    if (hs->rc) {
      g[VSC_EVENT_DFILM] = 1.0;
    }
    return 0;
  }
  /* dlambda/dt = -(sum_b R_xi_b xi_b' + R_X X') / R_lambda with
   * R_X = -2 c X lambda^p and R_lambda > 0 on the branch: keep the
   * numerator, scaled to Pa/s per mu. */
  const double l2 = eq.lam * eq.lam;
  const double l4 = l2 * l2;
  double udot = 0.0;
  const double num = rate_numerator(hs, voltage_V, dvdt, eq.lam, y, rate, r_x, &udot);
  g[VSC_EVENT_DSTRAIN] = nonzero(num / hs->m.mu_ref_Pa);
  if (hs->rc) {
    /* V_f = u / lambda^4: V_f' = u' / lambda^4 - 4 u lambda' / lambda^5 */
    const double u = y[hs->iu];
    const double ldot = num / eq.dR_dlam;
    const double dvf = udot / l4 - 4.0 * u * ldot / (l4 * eq.lam);
    /* d|V_f|/dt, scaled to V per RC time */
    g[VSC_EVENT_DFILM] = nonzero((u >= 0.0 ? dvf : -dvf) / hs->k_per_s);
  }
  return 0;
}

int vsc_homog_sys_stretch(vsc_homog_sys *hs, double voltage_V, const double *y, double *lam, int *beyond) {
  vsc_eq eq;
  if (project(hs, y, voltage_V, &eq) != 0) {
    return -1;
  }
  *lam = eq.lam;
  *beyond = eq.beyond;
  return 0;
}

static double film_voltage(const vsc_homog_sys *hs, double voltage_V, double lam, const double *y) {
  if (!hs->rc) {
    return voltage_V;
  }
  const double l2 = lam * lam;
  return y[hs->iu] / (l2 * l2);
}

static int h_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  vsc_homog_sys *hs = ctx;
  int beyond = 0;
  if (vsc_homog_sys_stretch(hs, voltage_V, y, stretch, &beyond) != 0) {
    return -1;
  }
  hs->obs_lam = *stretch;
  *strain = vsc_homog_strain(&hs->m, *stretch);
  *film_V = film_voltage(hs, voltage_V, *stretch, y);
  return 0;
}

/* I1 of an equibiaxial stretch a. */
static double i1_equibiaxial(double a) {
  const double a2 = a * a;
  return 2.0 * a2 + 1.0 / (a2 * a2);
}

/* One spring at stretch a against the closest so far. */
static void lock_candidate(vsc_extremes *x, const vsc_spring *s, double a, double i1_rest, int which) {
  const double left = vsc_spring_lock_left(s, i1_equibiaxial(a), i1_rest);
  if (left < x->lock_left) {
    x->lock_left = left;
    x->lock_spring = which;
  }
}

void vsc_homog_extremes(const vsc_homog *m, double lam, const double *xi, vsc_extremes *x) {
  x->lock_left = INFINITY;
  x->lock_spring = VSC_LOCK_NONE;
  x->lock_radius_m = NAN;
  x->area_stretch = lam * lam;
  lock_candidate(x, &m->alpha, lam, i1_equibiaxial(m->lp), VSC_LOCK_EQUILIBRIUM);
  for (int b = 0; b < m->nb; b++) {
    if (!m->fl[b]) { /* a finite-linear branch's law does not lock */
      lock_candidate(x, &m->beta[b], lam / xi[m->off[b]], 3.0, b);
    }
  }
  if (m->w > 0.0) {
    lock_candidate(x, &m->gamma, lam / m->lp, 3.0, VSC_LOCK_ELECTRODE);
  }
}

/* ops->extremes, right after h_observe: at its stretch (no second solve,
 * so the warm start and the Newton count stay those of the run). */
static int h_extremes(void *ctx, double voltage_V, const double *y, vsc_extremes *x) {
  (void)voltage_V;
  vsc_homog_sys *hs = ctx;
  vsc_homog_extremes(&hs->m, hs->obs_lam, y + hs->ix, x);
  return 0;
}

static int h_history_row(void *ctx, double voltage_V, const double *y, double *row) {
  vsc_homog_sys *hs = ctx;
  double lam = 0.0;
  double strain = 0.0;
  double film = 0.0;
  if (h_observe(ctx, voltage_V, y, &lam, &strain, &film) != 0) {
    return -1;
  }
  row[0] = lam;
  const int nx = vsc_homog_xi_columns(&hs->m, y + hs->ix, row + 1);
  row[1 + nx] = strain;
  if (hs->rc) {
    row[2 + nx] = film;
    row[3 + nx] = hs->c0_F * y[hs->iu];
  }
  return 0;
}

/* Stored free energy per unit reference volume, J/m^3: the springs, the
 * hydrogel weighted by w = H2 lambda_p^2 / H0, and the electrostatic
 * energy q V_f / 2 = c V_f^2 lambda^4 / 2. */
static double free_energy(const vsc_homog_sys *hs, double voltage_V, double lam, const double *y) {
  return vsc_homog_free_energy(&hs->m, lam, y + hs->ix, film_voltage(hs, voltage_V, lam, y));
}

static int h_cycle_energy(void *ctx, double v0, double lam0, const double *y0, double v1, double lam1, const double *y1,
                          const double *quad, vsc_cycle *cy) {
  vsc_homog_sys *hs = ctx;
  cy->stored_energy_change_J_per_m3 = free_energy(hs, v1, lam1, y1) - free_energy(hs, v0, lam0, y0);
  vsc_homog_cycle_work(&hs->m, hs->rc, v0, lam0, v1, lam1, quad, cy);
  return 0;
}

void vsc_homog_cycle_work(const vsc_homog *m, int rc, double v0, double lam0, double v1, double lam1,
                          const double *quad, vsc_cycle *cy) {
  const double c = m->c_F_per_m3;
  cy->mechanical_work_J_per_m3 = 2.0 * m->load_Pa * (lam1 - lam0);
  cy->dissipation_J_per_m3 = quad[Q_DISS];
  if (!rc) {
    /* integral of V dq = [V q] - integral of q dV */
    const double q0 = c * v0 * lam0 * lam0 * lam0 * lam0;
    const double q1 = c * v1 * lam1 * lam1 * lam1 * lam1;
    cy->electrical_work_J_per_m3 = v1 * q1 - v0 * q0 - quad[Q_ELEC];
    cy->resistor_heat_J_per_m3 = 0.0;
  } else {
    cy->electrical_work_J_per_m3 = quad[Q_ELEC];
    cy->resistor_heat_J_per_m3 = quad[Q_HEAT];
  }
}

/* ---- the index-reduced formulation ------------------------------------- */

/* Switch to Newton mode below this fraction of the stability margin at
 * rest; back to the reduced form at a piece start above twice that. */
#define MARGIN_SWITCH_REL 0.05
/* the explicit method's calibration (system.h): F = min(1000, rtol / 2e-13) */
#define EXPLICIT_TOL_FACTOR 1000.0
#define EXPLICIT_TOL_EXACT 2e-13
/* absolute tolerance of lambda relative to the dashpot stretches' */
#define LAMBDA_ATOL_SCALE 1e-3

/* Quadrature rates at lambda, from the dashpot rates. */
static void quad_rates(const vsc_homog_sys *hs, double voltage_V, double dvdt, double lam, const double *y,
                       const double *rate, double *ydot) {
  if (hs->nq == 0) {
    return;
  }
  const double c = hs->m.c_F_per_m3;
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  ydot[hs->iq + Q_DISS] = vsc_homog_dissipation(&hs->m, lam, y + hs->ix, rate);
  if (!hs->rc) {
    ydot[hs->iq + Q_ELEC] = c * l4 * voltage_V * dvdt; /* q dV/dt: the work follows by parts */
    return;
  }
  const double vf = y[hs->iu] / l4;
  const double e = voltage_V - vf;
  ydot[hs->iq + Q_ELEC] = c * vf * hs->k_per_s * e; /* V_f dq/dt, q = c u */
  ydot[hs->iq + Q_HEAT] = hs->heat_per_ohm_m3 * e * e;
}

static int r_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_homog_sys *hs = ctx;
  const vsc_homog *m = &hs->m;
  double *rate = ydot + 1; /* the dashpots' rates, in place */
  double r_x[VSC_HOMOG_MAX_VISCOUS];
  double udot = 0.0;
  double lam = y[0];
  double lam_rate = 0.0;
  int reduced = !hs->newton_mode;
  if (reduced) {
    double a = 0.0;
    double a1 = 0.0;
    double drate[VSC_HOMOG_MAX_VISCOUS];
    if (reduced_terms(hs, lam, y + 1, &a, &a1, rate, r_x, drate) == 0) {
      const double l2 = lam * lam;
      const double l4 = l2 * l2;
      const double x = drive(hs, voltage_V, y);
      const double cx2 = m->c_F_per_m3 * x * x;
      /* R = A - c X^2 lambda^p and dR/dlambda, p = +4 (voltage) or -4 (charge) */
      const double r = hs->rc ? a - cx2 / l4 : a - cx2 * l4;
      const double r_lam = hs->rc ? a1 + 4.0 * cx2 / (l4 * lam) : a1 - 4.0 * cx2 * l2 * lam;
      if (r_lam > 0.0) {
        /* The rates at lambda corrected by one Newton step onto R = 0
         * (to first order, from the springs' derivatives already at
         * hand): the state's drift off (1') then reaches the dashpots and
         * the energy integrands only at second order. */
        const double ir = 1.0 / r_lam;
        const double dl = -r * ir;
        for (int k = 0; k < m->nv; k++) {
          rate[k] += drate[k] * dl;
        }
        lam += dl;
        lam_rate = rate_numerator(hs, voltage_V, dvdt, lam, y, rate, r_x, &udot) * ir;
      } else {
        reduced = 0;
      }
    } else {
      reduced = 0;
    }
  }
  if (!reduced) {
    /* near a fold, or a trial state outside the admissible range (a spring
     * at its Gent limit): lambda from the equilibrium, continued at the
     * fold stretch beyond it; the state's lambda is only the warm start */
    vsc_eq eq;
    if (solve(hs, y, voltage_V, &eq) != 0 || vsc_homog_dashpots(m, eq.lam, y + 1, rate, NULL, NULL, r_x) != 0) {
      return 1;
    }
    lam = eq.lam;
    const double num = rate_numerator(hs, voltage_V, dvdt, lam, y, rate, r_x, &udot);
    lam_rate = (hs->newton_mode || eq.beyond || !(eq.dR_dlam > 0.0)) ? 0.0 : num / eq.dR_dlam;
  }
  ydot[0] = lam_rate;
  if (hs->rc) {
    ydot[hs->iu] = udot;
  }
  quad_rates(hs, voltage_V, dvdt, lam, y, rate, ydot);
  return 0;
}

static int r_project(void *ctx, double voltage_V, double *y) {
  vsc_homog_sys *hs = ctx;
  vsc_eq eq;
  if (project(hs, y, voltage_V, &eq) != 0 || eq.beyond) {
    return -1;
  }
  y[0] = eq.lam;
  /* the projected state is its own projection (on (1') to rounding): the
   * piece start's observation takes it from here, not from one more
   * Newton step that moves lambda by a unit of rounding */
  hs->proj_y[0] = eq.lam;
  hs->proj_iters = 0;
  hs->newton_mode = !(eq.margin > 2.0 * hs->margin_switch);
  return 0;
}

static int r_restart(void *ctx, double voltage_V, double *y) {
  (void)voltage_V;
  (void)y;
  vsc_homog_sys *hs = ctx;
  hs->newton_mode = 1;
  return 0;
}

/* ---- the dashpot formulation's warm start ------------------------------- */

static void h_warm_save(const void *ctx, double *buf) { buf[0] = ((const vsc_homog_sys *)ctx)->hint; }
static void h_warm_restore(void *ctx, const double *buf) { ((vsc_homog_sys *)ctx)->hint = buf[0]; }

static const vsc_system_ops reduced_ops = {
    .initial = h_initial,
    .rhs = r_rhs,
    .events = h_events,
    .observe = h_observe,
    .extremes = h_extremes,
    .history_row = h_history_row,
    .cycle_energy = h_cycle_energy,
    .project = r_project,
    .restart = r_restart,
};

static const vsc_system_ops homog_ops = {
    .initial = h_initial,
    .rhs = h_rhs,
    .jac = h_jac,
    .events = h_events,
    .observe = h_observe,
    .extremes = h_extremes,
    .history_row = h_history_row,
    .cycle_energy = h_cycle_energy,
    .warm_save = h_warm_save,
    .warm_restore = h_warm_restore,
};

/* What both formulations share; ix = 0 (dashpot form) or 1 (lambda first). */
static void build(vsc_homog_sys *hs, const vsc_config *cfg, int energy, int ix, vsc_system *sys) {
  memset(sys, 0, sizeof *sys);
  memset(hs, 0, sizeof *hs);
  vsc_homog_init(&hs->m, cfg);
  hs->hint = hs->m.lp;
  hs->newton = 0;
  hs->ix = ix;
  hs->newton_mode = 0;
  hs->inv_lp = 1.0 / hs->m.lp;
  for (int b = 0; b < hs->m.nb; b++) {
    hs->inv_eta[b] = hs->m.fl[b] ? 0.0 : 1.0 / hs->m.eta_Pa_s[b]; /* finite-linear: no dashpot */
  }
  {
    const double l2 = hs->m.lp * hs->m.lp;
    hs->mscale = cfg->circuit.resistance_ohm > 0.0 ? 1.0 / (l2 * l2 * l2 * l2) : 1.0;
  }
  const int nb = hs->m.nb;
  hs->rc = cfg->circuit.resistance_ohm > 0.0;
  hs->iu = ix + hs->m.nv;
  hs->iq = hs->iu + hs->rc;
  hs->nq = energy ? (hs->rc ? 3 : 2) : 0;
  if (hs->rc) {
    const double r_ref = cfg->geometry.electrode_radius_m / cfg->prestretch;
    const double area_ref = PI_VALUE * r_ref * r_ref;
    hs->c0_F = vsc_config_permittivity_F_per_m(cfg) * area_ref / cfg->thickness_m;
    hs->k_per_s = 1.0 / (cfg->circuit.resistance_ohm * hs->c0_F);
    hs->heat_per_ohm_m3 = 1.0 / (cfg->circuit.resistance_ohm * area_ref * cfg->thickness_m);
  } else {
    hs->c0_F = 0.0;
    hs->k_per_s = 0.0;
    hs->heat_per_ohm_m3 = 0.0;
  }
  int j = 0;
  snprintf(hs->names[j++], sizeof hs->names[0], "stretch");
  for (int b = 0; b < nb; b++) {
    snprintf(hs->names[j++], sizeof hs->names[0], "xi_%s", cfg->branch[b].name);
    if (hs->m.fl[b]) {
      /* the thickness viscous stretch of a finite-linear branch */
      snprintf(hs->names[j++], sizeof hs->names[0], "xi3_%s", cfg->branch[b].name);
    }
  }
  snprintf(hs->names[j++], sizeof hs->names[0], "areal_strain");
  if (hs->rc) {
    snprintf(hs->names[j++], sizeof hs->names[0], "film_voltage_V");
    snprintf(hs->names[j++], sizeof hs->names[0], "charge_C");
  }
  for (int i = 0; i < j; i++) {
    hs->name_ptr[i] = hs->names[i];
  }
  sys->ctx = hs;
  sys->n_quad = hs->nq;
  sys->n = hs->iq + sys->n_quad;
  sys->n_events = hs->rc ? 3 : 2;
  const double l2 = hs->m.lp * hs->m.lp;
  for (int i = 0; i < sys->n; i++) {
    /* stretches: 1; u ~ V lambda^4 (V); energies in units of the modulus */
    sys->atol_scale[i] = (i < hs->iu) ? 1.0 : (hs->rc && i == hs->iu) ? l2 * l2 : hs->m.mu_ref_Pa;
  }
  sys->n_hist = j;
  sys->hist_names = hs->name_ptr;
  sys->newton_iters = &hs->newton;
}

void vsc_homog_system(vsc_homog_sys *hs, const vsc_config *cfg, int energy, vsc_system *sys) {
  build(hs, cfg, energy, 0, sys);
  sys->ops = &homog_ops;
  sys->energy = energy;
  sys->warm_len = 1;
}

void vsc_homog_system_reduced(vsc_homog_sys *hs, const vsc_config *cfg, int energy, vsc_system *sys) {
  build(hs, cfg, energy, 1, sys);
  sys->ops = &reduced_ops;
  sys->energy = energy;
  sys->n_events = VSC_EVENT_SWITCH + 1;
  sys->n_alg = 1;
  /* lambda's drift off (1') is not damped by the index-reduced equations
   * and feeds every dashpot: its absolute tolerance is tighter (a near-
   * rigid spring, tests/test_robustness.c, moves lambda by 1e-16) */
  sys->atol_scale[0] = LAMBDA_ATOL_SCALE;
  /* measured (docs/numerics.md): strains 1e3 .. 1e5 times better than
   * the estimate over the accuracy sweep; the electrical work, a small
   * difference of the charge and discharge integrals, follows it */
  sys->explicit_tol = (vsc_explicit_tol){EXPLICIT_TOL_FACTOR, EXPLICIT_TOL_EXACT, 1.0};
  /* the switch margin: a fraction of the margin at rest (V = 0, xi = lambda_p) */
  double y[VSC_MAX_STATES] = {0};
  h_initial(hs, y);
  vsc_eq eq;
  hs->margin_switch = 0.0;
  if (solve(hs, y, 0.0, &eq) == 0 && !eq.beyond) {
    hs->margin_switch = MARGIN_SWITCH_REL * eq.margin;
  }
  hs->newton = 0;
}
