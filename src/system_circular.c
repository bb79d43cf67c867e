/* Binding of the circular actuator (circular.c) to the integrator's system
 * interface.
 *
 * Energy accounting (optional; docs/energy.md, docs/circular.md), per unit
 * reference volume of the electroded disc (pi A^2 H0): with E the elastic
 * energy and C(r) the capacitance of the discretised membrane, equilibrium
 * at the interior nodes (the centre and the ring are fixed) gives
 *   V dQ = dF + D dt,  F = E + C V^2 / 2,  D = -dE/dxi . dxi/dt >= 0,
 * exactly for the discrete model; the ring does no work. */
#include "system_circular.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spring.h"

/* A failed equilibrium solve counts as a fold only when the Hessian margin
 * of the last converged solve was already this small: the margin vanishes
 * like the square root of the distance to a fold, and the root finder
 * brackets the fold tightly before it reports it. */
#define FOLD_MARGIN 1e-3

/* the explicit method's calibration (system.h, docs/numerics.md) */
#define CIRC_TOL_FACTOR 1000.0
#define CIRC_TOL_EXACT 1e-13

/* quadrature slots after the model state */
enum { Q_ELEC = 0, Q_DISS = 1, N_QUAD = 2 };

int vsc_circ_sys_solve(vsc_circ_sys *cs, const double *y, double voltage_V, double *r, vsc_circ_eq *eq) {
  const int n1 = cs->m->ne + 1;
  if (r != cs->hint) {
    memcpy(r, cs->hint, (size_t)n1 * sizeof *r);
  }
  const int rc = vsc_circ_equilibrium(cs->m, y, voltage_V, r, eq);
  cs->newton += eq->iters;
  if (rc != 0) {
    return -1;
  }
  if (r != cs->hint) {
    memcpy(cs->hint, r, (size_t)n1 * sizeof *r);
  }
  cs->last_margin = eq->margin;
  cs->last_crit = eq->crit_node;
  return 0;
}

static int c_initial(void *ctx, double *y) {
  vsc_circ_sys *cs = ctx;
  const int n = vsc_circ_n_state(cs->m);
  vsc_circ_rest(cs->m, y);
  for (int i = 0; i < cs->nq; i++) {
    y[n + i] = 0.0;
  }
  vsc_circ_uniform(cs->m, cs->hint);
  vsc_circ_uniform(cs->m, cs->r_cycle);
  cs->last_margin = 1.0;
  return 0;
}

static int c_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_circ_sys *cs = ctx;
  vsc_circ *m = cs->m;
  vsc_circ_eq eq;
  /* Past a fold there is no equilibrium on the branch: the rate is
   * continued with r held at the last converged solution. The run stops at
   * the fold event; this only keeps the right-hand side defined for the
   * step that brackets it. */
  const double *r = cs->r;
  if (vsc_circ_sys_solve(cs, y, voltage_V, cs->r, &eq) != 0) {
    r = cs->hint;
  }
  const int stride = m->nv;
  if (cs->nq == 0) {
    for (int e = 0; e < m->ne; e++) {
      double l1;
      double l2;
      vsc_circ_stretches(m, r, e, &l1, &l2);
      if (vsc_circ_rates(m, e, l1, l2, y + (size_t)e * stride, voltage_V, 0.0, ydot + (size_t)e * stride, NULL, NULL) !=
          0) {
        return 1;
      }
    }
    return 0;
  }
  double diss = 0.0;
  double area = 0.0; /* sum over the disc of weight x l1^2 l2^2 */
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double de = 0.0;
    vsc_circ_stretches(m, r, e, &l1, &l2);
    if (vsc_circ_rates(m, e, l1, l2, y + (size_t)e * stride, voltage_V, 0.0, ydot + (size_t)e * stride, NULL, &de) !=
        0) {
      return 1;
    }
    const double om = vsc_circ_weight(m, e);
    diss += om * de;
    if (e < m->ne_disc) {
      area += om * l1 * l1 * l2 * l2;
    }
  }
  const int iq = vsc_circ_n_state(m);
  /* q dV/dt, q = c V area: the electrical work follows by parts */
  ydot[iq + Q_ELEC] = m->c_F_per_m3 * voltage_V * area * dvdt;
  ydot[iq + Q_DISS] = diss;
  return 0;
}

static int c_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  (void)t_s;
  vsc_circ_sys *cs = ctx;
  vsc_circ *m = cs->m;
  vsc_circ_eq eq;
  if (vsc_circ_sys_solve(cs, y, voltage_V, cs->r, &eq) != 0) {
    g[VSC_EVENT_MARGIN] = -1.0;
    g[VSC_EVENT_DSTRAIN] = 1.0;
    g[VSC_EVENT_DFILM] = 1.0;
    g[VSC_EVENT_WRINKLE] = 1.0;
    return 0;
  }
  g[VSC_EVENT_MARGIN] = eq.margin;
  /* No circuit: the film voltage is the supply's, tracked elsewhere. */
  g[VSC_EVENT_DFILM] = 1.0;
  /* Smallest principal stress, from the element stresses of the solve. */
  double smin = INFINITY;
  for (int e = 0; e < m->ne; e++) {
    smin = fmin(smin, fmin(m->s[2 * e], m->s[2 * e + 1]));
  }
  g[VSC_EVENT_WRINKLE] = smin / m->mu_ref_Pa;
  /* dr/dt = -K^-1 q, q = d(gradient)/dt at fixed r from the dashpot rates
   * and dV/dt; the strain rises with r at the electrode edge. */
  const int ni = m->ne - 1;
  const int stride = m->nv;
  for (int j = 0; j < ni; j++) {
    cs->q[j] = 0.0;
  }
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double ds[2];
    vsc_circ_stretches(m, cs->r, e, &l1, &l2);
    if (vsc_circ_rates(m, e, l1, l2, y + (size_t)e * stride, voltage_V, dvdt, cs->rate, ds, NULL) != 0) {
      return -1;
    }
    const double rr = m->rm[e];
    const double hh = m->h[e];
    if (e - 1 >= 0) {
      cs->q[e - 1] += -rr * ds[0] + 0.5 * hh * ds[1];
    }
    if (e < ni) {
      cs->q[e] += rr * ds[0] + 0.5 * hh * ds[1];
    }
  }
  vsc_circ_hessian_solve(m, cs->q);
  g[VSC_EVENT_DSTRAIN] = -cs->q[m->ne_disc - 1] / m->a_ref_m;
  return 0;
}

/* The areal strain of the electroded disc at the radii in cs->r. */
static void edge_strain(const vsc_circ_sys *cs, double *stretch, double *strain) {
  *stretch = cs->r[cs->m->ne_disc] / cs->m->a_ref_m;
  const double q = *stretch / cs->m->lp;
  *strain = q * q - 1.0;
}

static int c_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  vsc_circ_sys *cs = ctx;
  *film_V = voltage_V;
  vsc_circ_eq eq;
  if (vsc_circ_sys_solve(cs, y, voltage_V, cs->r, &eq) != 0) {
    if (!(cs->last_margin < FOLD_MARGIN)) {
      return -1;
    }
    /* Just past a fold (the state the root finder returns): report the
     * last equilibrium, a hair before it. */
    memcpy(cs->r, cs->hint, (size_t)(cs->m->ne + 1) * sizeof *cs->r);
  }
  edge_strain(cs, stretch, strain);
  return 0;
}

static int cr_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V);

/* Both formulations: the edge's stretch, the centre's dashpots, the strain. */
static int c_history_row(void *ctx, double voltage_V, const double *y, double *row) {
  vsc_circ_sys *cs = ctx;
  double lam = 0.0;
  double strain = 0.0;
  double film = 0.0;
  if ((cs->reduced ? cr_observe : c_observe)(ctx, voltage_V, y, &lam, &strain, &film) != 0) {
    return -1;
  }
  const double *xi = y + (cs->reduced ? cs->ni : 0);
  row[0] = lam;
  /* the centre element, radial = hoop there */
  const int nx = vsc_circ_xi_columns(cs->m, xi, 1, row + 1);
  row[1 + nx] = strain;
  return 0;
}

int vsc_circ_branch_names(const vsc_circ *m, const vsc_config *cfg, char (*names)[VSC_NAME_MAX + 16]) {
  int j = 0;
  for (int b = 0; b < m->nb; b++) {
    snprintf(names[j++], sizeof names[0], "xi_%s", cfg->branch[b].name);
    if (m->fl[b]) {
      snprintf(names[j++], sizeof names[0], "xi3_%s", cfg->branch[b].name);
    }
  }
  return j;
}

int vsc_circ_profile_names(const vsc_circ *m, const vsc_config *cfg, char (*p)[VSC_NAME_MAX + 16]) {
  int j = 0;
  snprintf(p[j++], sizeof p[0], "R_m");
  snprintf(p[j++], sizeof p[0], "r_m");
  snprintf(p[j++], sizeof p[0], "lambda1");
  snprintf(p[j++], sizeof p[0], "lambda2");
  for (int b = 0; b < m->nb; b++) {
    snprintf(p[j++], sizeof p[0], "xi1_%s", cfg->branch[b].name);
    snprintf(p[j++], sizeof p[0], "xi2_%s", cfg->branch[b].name);
    if (m->fl[b]) {
      snprintf(p[j++], sizeof p[0], "xi3_%s", cfg->branch[b].name);
    }
  }
  snprintf(p[j++], sizeof p[0], "s1_Pa");
  snprintf(p[j++], sizeof p[0], "s2_Pa");
  return j;
}

int vsc_circ_profile_rows(const vsc_circ *m, const double *r, const double *xi, size_t stride, double voltage_V,
                          double *rows) {
  const size_t cols = 6 + (size_t)m->nv; /* a column per viscous state (vsc_circ_xi_columns) */
  for (int e = 0; e < m->ne; e++) {
    double *row = rows + (size_t)e * cols;
    double l1;
    double l2;
    double s[2];
    vsc_circ_stretches(m, r, e, &l1, &l2);
    const double *xe = xi + (size_t)e * stride;
    if (vsc_circ_element(m, e, l1, l2, xe, voltage_V, s, NULL) != 0) {
      return -1;
    }
    row[0] = m->rm[e];
    row[1] = 0.5 * (r[e] + r[e + 1]);
    row[2] = l1;
    row[3] = l2;
    const int nx = vsc_circ_xi_columns(m, xe, 0, row + 4);
    row[4 + nx] = s[0];
    row[5 + nx] = s[1];
  }
  return 0;
}

/* I1 of the in-plane stretches (b1, b2), incompressible. */
static double i1_plane(double b1, double b2) {
  const double b3 = 1.0 / (b1 * b2);
  return b1 * b1 + b2 * b2 + b3 * b3;
}

/* One spring at (b1, b2) of element e against the closest so far. */
static void lock_candidate(const vsc_circ *m, vsc_extremes *x, const vsc_spring *s, double b1, double b2,
                           double i1_rest, int which, int e) {
  const double left = vsc_spring_lock_left(s, i1_plane(b1, b2), i1_rest);
  if (left < x->lock_left) {
    x->lock_left = left;
    x->lock_spring = which;
    x->lock_radius_m = m->rm[e] * m->lp;
  }
}

void vsc_circ_extremes(const vsc_circ *m, const double *r, const double *xi, size_t stride, vsc_extremes *x) {
  const int nb = m->nb;
  const double lp = m->lp;
  const double i1_alpha = i1_plane(lp, lp);
  x->lock_left = INFINITY;
  x->lock_spring = VSC_LOCK_NONE;
  x->lock_radius_m = NAN;
  x->area_stretch = 0.0;
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    vsc_circ_stretches(m, r, e, &l1, &l2);
    lock_candidate(m, x, &m->alpha, l1, l2, i1_alpha, VSC_LOCK_EQUILIBRIUM, e);
    const double *xe = xi + (size_t)e * stride;
    for (int b = 0; b < nb; b++) {
      if (!m->fl[b]) { /* a finite-linear branch's law does not lock */
        lock_candidate(m, x, &m->beta[b], l1 / xe[m->off[b]], l2 / xe[m->off[b] + 1], 3.0, b, e);
      }
    }
    if (e < m->ne_disc) {
      if (m->w > 0.0) {
        lock_candidate(m, x, &m->gamma, l1 / lp, l2 / lp, 3.0, VSC_LOCK_ELECTRODE, e);
      }
      if (l1 * l2 > x->area_stretch) {
        x->area_stretch = l1 * l2;
      }
    }
  }
}

/* ops->extremes, right after observe: at the radii in cs->r. */
static int c_extremes(void *ctx, double voltage_V, const double *y, vsc_extremes *x) {
  (void)voltage_V;
  vsc_circ_sys *cs = ctx;
  vsc_circ_extremes(cs->m, cs->r, y + (cs->reduced ? cs->ni : 0), (size_t)cs->m->nv, x);
  return 0;
}

static int r_solve(vsc_circ_sys *cs, const double *y, double voltage_V, vsc_circ_eq *eq);
static int cr_project_solve(vsc_circ_sys *cs, double voltage_V, const double *y, vsc_circ_eq *eq);

/* The equilibrium at state y into cs->r, either formulation: from the
 * warm start (dashpot form) or from the state's radii (index-reduced). */
static int solve_either(vsc_circ_sys *cs, const double *y, double voltage_V, vsc_circ_eq *eq) {
  return cs->reduced ? r_solve(cs, y, voltage_V, eq) : vsc_circ_sys_solve(cs, y, voltage_V, cs->r, eq);
}

static int c_profile(void *ctx, double voltage_V, const double *y, double *rows) {
  vsc_circ_sys *cs = ctx;
  vsc_circ_eq eq;
  if (solve_either(cs, y, voltage_V, &eq) != 0) {
    /* at a pull-in (the state just past the fold): the equilibrium the
     * observation reports there, the last one before the fold */
    double stretch = 0.0;
    double strain = 0.0;
    double film = 0.0;
    if ((cs->reduced ? cr_observe : c_observe)(ctx, voltage_V, y, &stretch, &strain, &film) != 0) {
      return -1;
    }
  }
  return vsc_circ_profile_rows(cs->m, cs->r, y + (cs->reduced ? cs->ni : 0), (size_t)cs->m->nv, voltage_V, rows);
}

/* Where the membrane slackens: the smallest principal stress of the last
 * assembly (an equilibrium at the radii in cs->r). */
static int wrinkle_site(vsc_circ_sys *cs, vsc_event_site *site) {
  vsc_circ *m = cs->m;
  int where = 0;
  double smin = INFINITY;
  for (int e = 0; e < m->ne; e++) {
    for (int i = 0; i < 2; i++) {
      if (m->s[2 * e + i] < smin) {
        smin = m->s[2 * e + i];
        where = e;
        site->direction = i + 1;
      }
    }
  }
  site->radius_m = m->lp * m->rm[where];
  site->deformed_radius_m = 0.5 * (cs->r[where] + cs->r[where + 1]);
  return 0;
}

static int c_locate(void *ctx, int event, double voltage_V, const double *y, vsc_event_site *site) {
  vsc_circ_sys *cs = ctx;
  vsc_circ *m = cs->m;
  site->radius_m = NAN;
  site->deformed_radius_m = NAN;
  site->direction = 0;
  site->genuine = 1;
  if (event == VSC_EVENT_MARGIN) {
    /* the fold: told by the margin of the last equilibrium found (the
     * driver evaluated the events just before it), where its critical
     * mode is largest; cs->hint holds that equilibrium */
    (void)y;
    (void)voltage_V;
    site->genuine = cs->last_margin < FOLD_MARGIN;
    const int node = cs->last_crit;
    site->radius_m = m->lp * m->rn[node];
    site->deformed_radius_m = cs->hint[node];
    return 0;
  }
  vsc_circ_eq eq;
  if ((cs->reduced ? cr_project_solve(cs, voltage_V, y, &eq) : vsc_circ_sys_solve(cs, y, voltage_V, cs->r, &eq)) != 0) {
    return -1;
  }
  return wrinkle_site(cs, site);
}

static void state_radii(const vsc_circ_sys *cs, const double *y, double *r);

/* Free energy and charge at (y, V), the equilibrium solved into
 * cs->r_cycle from its warm start there. Leaves cs->hint alone: the
 * integration continues from exactly where it was. */
static int stored_at(vsc_circ_sys *cs, const double *y, double voltage_V, double *f, double *q) {
  vsc_circ_eq eq;
  const double *xi = y + (cs->reduced ? cs->ni : 0);
  const int rc = vsc_circ_equilibrium(cs->m, xi, voltage_V, cs->r_cycle, &eq);
  cs->newton += eq.iters;
  if (rc != 0) {
    return -1;
  }
  return vsc_circ_stored(cs->m, cs->r_cycle, xi, voltage_V, f, q);
}

static int c_cycle_energy(void *ctx, double v0, double lam0, const double *y0, double v1, double lam1, const double *y1,
                          const double *quad, vsc_cycle *cy) {
  (void)lam0;
  (void)lam1;
  vsc_circ_sys *cs = ctx;
  double f0;
  double q0;
  double f1;
  double q1;
  /* Warm starts close to each root (a stiff membrane's Newton iteration
   * from a far start can leave the admissible range): the index-reduced
   * form's own radii; in the dashpot form, for the cycle's start the
   * equilibrium at the end of the last cycle (r_cycle), for its end the
   * integration's last root. */
  if (cs->reduced) {
    state_radii(cs, y0, cs->r_cycle);
  }
  if (stored_at(cs, y0, v0, &f0, &q0) != 0) {
    return -1;
  }
  if (cs->reduced) {
    state_radii(cs, y1, cs->r_cycle);
  } else {
    memcpy(cs->r_cycle, cs->hint, (size_t)(cs->m->ne + 1) * sizeof *cs->r_cycle);
  }
  if (stored_at(cs, y1, v1, &f1, &q1) != 0) {
    return -1;
  }
  cy->stored_energy_change_J_per_m3 = f1 - f0;
  cy->mechanical_work_J_per_m3 = 0.0; /* the ring is fixed: it does no work */
  cy->dissipation_J_per_m3 = quad[Q_DISS];
  /* integral of V dq = [V q] - integral of q dV */
  cy->electrical_work_J_per_m3 = v1 * q1 - v0 * q0 - quad[Q_ELEC];
  cy->resistor_heat_J_per_m3 = 0.0;
  return 0;
}

/* The warm start of the equilibrium solves: the last converged radii and
 * what the fold test keeps of that solve. */
static void c_warm_save(const void *ctx, double *buf) {
  const vsc_circ_sys *cs = ctx;
  const int n1 = cs->m->ne + 1;
  memcpy(buf, cs->hint, (size_t)n1 * sizeof *buf);
  buf[n1] = cs->last_margin;
  buf[n1 + 1] = cs->last_crit;
}

static void c_warm_restore(void *ctx, const double *buf) {
  vsc_circ_sys *cs = ctx;
  const int n1 = cs->m->ne + 1;
  memcpy(cs->hint, buf, (size_t)n1 * sizeof *buf);
  cs->last_margin = buf[n1];
  cs->last_crit = (int)buf[n1 + 1];
}

static const vsc_system_ops circ_ops = {
    .initial = c_initial,
    .rhs = c_rhs,
    .jac = NULL,
    .events = c_events,
    .observe = c_observe,
    .history_row = c_history_row,
    .cycle_energy = c_cycle_energy,
    .locate = c_locate,
    .profile = c_profile,
    .extremes = c_extremes,
    .warm_save = c_warm_save,
    .warm_restore = c_warm_restore,
};

/* ---- the index-reduced formulation ------------------------------------- */

/* Newton mode below this fraction of the Hessian margin at rest, as the
 * homogeneous model (system_homog.c) */
#define MARGIN_SWITCH_REL 0.05
/* absolute tolerance of the radii: of the stretches', times the ring
 * radius (m), tighter as lambda's (their drift off g = 0 is not damped) */
#define RADIUS_ATOL_SCALE 1e-3

/* The full nodal radii from the state. */
static void state_radii(const vsc_circ_sys *cs, const double *y, double *r) {
  r[0] = 0.0;
  memcpy(r + 1, y, (size_t)cs->ni * sizeof *r);
  r[cs->m->ne] = cs->m->ring_m;
}

/* The equilibrium from the state's own radii (no hidden warm start):
 * cs->r receives it (the state's radii when it fails). */
static int r_solve(vsc_circ_sys *cs, const double *y, double voltage_V, vsc_circ_eq *eq) {
  state_radii(cs, y, cs->r);
  const int rc = vsc_circ_equilibrium(cs->m, y + cs->ni, voltage_V, cs->r, eq);
  cs->newton += eq->iters;
  return rc;
}

/* The rates of the state at radii r (the stresses and the factorised
 * Hessian at r in m): ydot's dashpot part, and with dr (may be NULL) the
 * radii's rates -K^-1 q, q the rate of the gradient at fixed r; the
 * dissipation and the disc's area sum_disc weight l1^2 l2^2. */
static int r_rates(vsc_circ_sys *cs, const double *r, const double *xi, double voltage_V, double dvdt, double *xid,
                   double *dr, double *diss, double *area) {
  vsc_circ *m = cs->m;
  const int stride = m->nv;
  const int ni = cs->ni;
  for (int j = 0; j < ni && dr; j++) {
    cs->q[j] = 0.0;
  }
  double d = 0.0;
  double a = 0.0;
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double ds[2];
    double de = 0.0;
    vsc_circ_stretches(m, r, e, &l1, &l2);
    if (vsc_circ_rates(m, e, l1, l2, xi + (size_t)e * stride, voltage_V, dvdt, xid + (size_t)e * stride, dr ? ds : NULL,
                       &de) != 0) {
      return -1;
    }
    const double om = vsc_circ_weight(m, e);
    d += om * de;
    if (e < m->ne_disc) {
      a += om * l1 * l1 * l2 * l2;
    }
    if (dr) {
      const double rr = m->rm[e];
      const double hh = m->h[e];
      if (e - 1 >= 0) {
        cs->q[e - 1] += -rr * ds[0] + 0.5 * hh * ds[1];
      }
      if (e < ni) {
        cs->q[e] += rr * ds[0] + 0.5 * hh * ds[1];
      }
    }
  }
  if (dr) {
    vsc_circ_hessian_solve(m, cs->q);
    for (int j = 0; j < ni; j++) {
      dr[j] = -cs->q[j];
    }
  }
  *diss = d;
  *area = a;
  return 0;
}

static int cr_initial(void *ctx, double *y) {
  vsc_circ_sys *cs = ctx;
  vsc_circ_uniform(cs->m, cs->r);
  memcpy(y, cs->r + 1, (size_t)cs->ni * sizeof *y);
  const int n = vsc_circ_n_state(cs->m);
  vsc_circ_rest(cs->m, y + cs->ni);
  for (int i = 0; i < cs->nq; i++) {
    y[cs->ni + n + i] = 0.0;
  }
  vsc_circ_uniform(cs->m, cs->r_cycle);
  cs->newton_mode = 0;
  return 0;
}

static int cr_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_circ_sys *cs = ctx;
  vsc_circ *m = cs->m;
  const int ni = cs->ni;
  const double *xi = y + ni;
  double *xid = ydot + ni;
  double diss = 0.0;
  double area = 0.0;
  double margin = 0.0;
  state_radii(cs, y, cs->r);
  if (!cs->newton_mode && vsc_circ_tangent(m, xi, voltage_V, cs->r, &margin, NULL) == 0) {
    if (r_rates(cs, cs->r, xi, voltage_V, dvdt, xid, ydot, &diss, &area) != 0) {
      return 1;
    }
  } else {
    /* near a fold (or a trial state past it): the radii from the
     * equilibrium, held at the state's beyond it; the state's radii are
     * only the warm start */
    vsc_circ_eq eq;
    if (r_solve(cs, y, voltage_V, &eq) != 0) {
      state_radii(cs, y, cs->r);
    }
    if (r_rates(cs, cs->r, xi, voltage_V, dvdt, xid, NULL, &diss, &area) != 0) {
      return 1;
    }
    for (int j = 0; j < ni; j++) {
      ydot[j] = 0.0;
    }
  }
  if (cs->nq > 0) {
    const int iq = ni + vsc_circ_n_state(m);
    /* q dV/dt, q = c V area: the electrical work follows by parts */
    ydot[iq + Q_ELEC] = m->c_F_per_m3 * voltage_V * area * dvdt;
    ydot[iq + Q_DISS] = diss;
  }
  return 0;
}

static int cr_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  (void)t_s;
  vsc_circ_sys *cs = ctx;
  vsc_circ *m = cs->m;
  const int ni = cs->ni;
  const double *xi = y + ni;
  double margin = -1.0;
  double diss = 0.0;
  double area = 0.0;
  g[VSC_EVENT_DFILM] = 1.0; /* no circuit: the film voltage is the supply's */
  int ok;
  int crit = 1;
  if (!cs->newton_mode) {
    state_radii(cs, y, cs->r);
    ok = vsc_circ_tangent(m, xi, voltage_V, cs->r, &margin, &crit) == 0;
  } else {
    vsc_circ_eq eq;
    ok = r_solve(cs, y, voltage_V, &eq) == 0;
    margin = eq.margin;
    crit = eq.crit_node;
  }
  if (ok) {
    /* what a fold found later is told by, and its radii (c_locate,
     * cr_project_solve) */
    cs->last_margin = margin;
    cs->last_crit = crit;
    memcpy(cs->hint, cs->r, (size_t)(m->ne + 1) * sizeof *cs->hint);
  }
  if (!ok) {
    g[VSC_EVENT_MARGIN] = -1.0;
    g[VSC_EVENT_DSTRAIN] = 1.0;
    g[VSC_EVENT_WRINKLE] = 1.0;
    g[VSC_EVENT_SWITCH] = 1.0;
    return 0;
  }
  g[VSC_EVENT_MARGIN] = margin;
  g[VSC_EVENT_SWITCH] = cs->newton_mode ? 1.0 : margin - cs->margin_switch;
  double smin = INFINITY;
  for (int e = 0; e < m->ne; e++) {
    smin = fmin(smin, fmin(m->s[2 * e], m->s[2 * e + 1]));
  }
  g[VSC_EVENT_WRINKLE] = smin / m->mu_ref_Pa;
  /* the strain rises with r at the electrode edge */
  if (r_rates(cs, cs->r, xi, voltage_V, dvdt, cs->rate_all, cs->dr, &diss, &area) != 0) {
    return -1;
  }
  g[VSC_EVENT_DSTRAIN] = cs->dr[m->ne_disc - 1] / m->a_ref_m;
  return 0;
}

/* Observables at the equilibrium projected from the state. */
static int cr_project_solve(vsc_circ_sys *cs, double voltage_V, const double *y, vsc_circ_eq *eq) {
  if (r_solve(cs, y, voltage_V, eq) == 0) {
    return 0;
  }
  /* just past a fold (the state the root finder returns): the last
   * equilibrium found, a hair before it (cr_events keeps it) */
  if (!(cs->last_margin < FOLD_MARGIN)) {
    return -1;
  }
  memcpy(cs->r, cs->hint, (size_t)(cs->m->ne + 1) * sizeof *cs->r);
  return 0;
}

static int cr_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  vsc_circ_sys *cs = ctx;
  *film_V = voltage_V;
  vsc_circ_eq eq;
  if (cr_project_solve(cs, voltage_V, y, &eq) != 0) {
    return -1;
  }
  edge_strain(cs, stretch, strain);
  return 0;
}

static int cr_project(void *ctx, double voltage_V, double *y) {
  vsc_circ_sys *cs = ctx;
  vsc_circ_eq eq;
  if (r_solve(cs, y, voltage_V, &eq) != 0) {
    return -1;
  }
  memcpy(y, cs->r + 1, (size_t)cs->ni * sizeof *y);
  cs->newton_mode = !(eq.margin > 2.0 * cs->margin_switch);
  return 0;
}

static int cr_restart(void *ctx, double voltage_V, double *y) {
  (void)voltage_V;
  (void)y;
  vsc_circ_sys *cs = ctx;
  cs->newton_mode = 1;
  return 0;
}

static const vsc_system_ops circ_reduced_ops = {
    .initial = cr_initial,
    .rhs = cr_rhs,
    .events = cr_events,
    .observe = cr_observe,
    .history_row = c_history_row,
    .cycle_energy = c_cycle_energy,
    .locate = c_locate,
    .profile = c_profile,
    .extremes = c_extremes,
    .project = cr_project,
    .restart = cr_restart,
};

void vsc_circ_system_free(vsc_circ_sys *cs) {
  if (cs == NULL) {
    return;
  }
  vsc_circ_free(cs->m);
  free(cs->hint);
  free(cs->r);
  free(cs->r_cycle);
  free(cs->q);
  free(cs->rate);
  free(cs->rate_all);
  free(cs->dr);
  free(cs->atol_v);
  free(cs->names);
  free(cs->name_ptr);
  memset(cs, 0, sizeof *cs);
}

int vsc_circ_system(vsc_circ_sys *cs, const vsc_config *cfg, int energy, vsc_system *sys, vsc_error *err) {
  memset(cs, 0, sizeof *cs);
  int rc = vsc_circ_alloc(cfg, &cs->m, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const vsc_circ *m = cs->m;
  const int nb = m->nb;
  int n_fl = 0;
  for (int b = 0; b < nb; b++) {
    n_fl += m->fl[b];
  }
  /* history: xi per maxwell branch, xi and xi3 per finite-linear one;
   * profiles: a column per viscous state (vsc_circ_xi_columns) */
  const int n_hist = nb + n_fl + 2;
  const int n_prof = 6 + m->nv;
  cs->hint = malloc((size_t)(m->ne + 1) * sizeof *cs->hint);
  cs->r = malloc((size_t)(m->ne + 1) * sizeof *cs->r);
  cs->r_cycle = malloc((size_t)(m->ne + 1) * sizeof *cs->r_cycle);
  cs->q = malloc((size_t)m->ne * sizeof *cs->q);
  cs->rate = malloc((size_t)(m->nv + 1) * sizeof *cs->rate);
  cs->names = calloc((size_t)(n_hist + n_prof), sizeof *cs->names);
  cs->name_ptr = calloc((size_t)(n_hist + n_prof), sizeof *cs->name_ptr);
  if (!cs->hint || !cs->r || !cs->r_cycle || !cs->q || !cs->rate || !cs->names || !cs->name_ptr) {
    vsc_circ_system_free(cs);
    if (err) {
      vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory building the circular model");
    }
    return VSC_ENOMEM;
  }
  vsc_circ_uniform(m, cs->hint);
  vsc_circ_uniform(m, cs->r_cycle);
  cs->last_margin = 1.0;
  cs->nq = energy ? N_QUAD : 0;
  /* history: as the homogeneous model */
  int j = 0;
  snprintf(cs->names[j++], sizeof cs->names[0], "stretch");
  j += vsc_circ_branch_names(m, cfg, cs->names + j);
  snprintf(cs->names[j++], sizeof cs->names[0], "areal_strain");
  vsc_circ_profile_names(m, cfg, cs->names + n_hist);
  for (int i = 0; i < n_hist + n_prof; i++) {
    cs->name_ptr[i] = cs->names[i];
  }
  sys->ops = &circ_ops;
  sys->energy = energy;
  sys->ctx = cs;
  sys->n = vsc_circ_n_state(m) + cs->nq;
  sys->n_quad = cs->nq;
  sys->warm_len = m->ne + 3;
  sys->large = 1;
  sys->n_events = VSC_EVENT_WRINKLE + 1; /* margin, strain maxima, (film: inert), wrinkling */
  sys->n_hist = n_hist;
  sys->hist_names = cs->name_ptr;
  sys->newton_iters = &cs->newton;
  sys->prof_rows = (size_t)m->ne;
  sys->prof_cols = (size_t)n_prof;
  sys->prof_names = cs->name_ptr + n_hist;
  return VSC_OK;
}

int vsc_circ_system_reduced(vsc_circ_sys *cs, const vsc_config *cfg, int energy, vsc_system *sys, vsc_error *err) {
  int rc = vsc_circ_system(cs, cfg, energy, sys, err);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_circ *m = cs->m;
  cs->reduced = 1;
  cs->ni = m->ne - 1;
  const int nx = vsc_circ_n_state(m);
  sys->n = cs->ni + nx + cs->nq;
  cs->rate_all = malloc((size_t)(nx > 0 ? nx : 1) * sizeof *cs->rate_all);
  cs->dr = malloc((size_t)m->ne * sizeof *cs->dr);
  cs->atol_v = malloc((size_t)sys->n * sizeof *cs->atol_v);
  if (!cs->rate_all || !cs->dr || !cs->atol_v) {
    vsc_circ_system_free(cs);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory building the circular model");
  }
  for (int i = 0; i < sys->n; i++) {
    /* radii in m; stretches; energies in units of the modulus */
    cs->atol_v[i] = i < cs->ni ? RADIUS_ATOL_SCALE * m->ring_m : i < cs->ni + nx ? 1.0 : m->mu_ref_Pa;
  }
  sys->ops = &circ_reduced_ops;
  sys->energy = energy;
  sys->atol_scale_v = cs->atol_v;
  sys->warm_len = 0;
  sys->n_alg = cs->ni;
  sys->n_events = VSC_EVENT_SWITCH + 1;
  /* the switch margin: a fraction of the Hessian margin at rest */
  double *y = malloc((size_t)sys->n * sizeof *y);
  if (y == NULL) {
    vsc_circ_system_free(cs);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory building the circular model");
  }
  cr_initial(cs, y);
  double margin = 0.0;
  state_radii(cs, y, cs->r);
  cs->margin_switch = vsc_circ_tangent(m, y + cs->ni, 0.0, cs->r, &margin, NULL) == 0 ? MARGIN_SWITCH_REL * margin
                                                                                      : 0.0;
  free(y);
  /* the explicit method's calibration (system.h, docs/numerics.md) */
  sys->explicit_tol = (vsc_explicit_tol){CIRC_TOL_FACTOR, CIRC_TOL_EXACT, 1.0};
  return VSC_OK;
}
