/* The circular membrane with inertia (system_circular_dyn.h), over the
 * physics of circular.c: element stresses (vsc_circ_element), dashpot
 * rates (vsc_circ_rates), stored energy (vsc_circ_stored), the Hessian and
 * its margin (vsc_circ_tangent), the equilibrium (vsc_circ_equilibrium).
 *
 * Energy, per unit reference volume of the disc: with E the elastic
 * energy, C(r) the capacitance and the equations of motion M r'' = -dE/dr
 * + (V^2/2) dC/dr, d(E + T)/dt = (V^2/2) dC/dt - D, so that as without
 * inertia V dQ = d(F + T) + D dt, F = E + C V^2 / 2: the ring and the
 * centre do no work. */
#include "system_circular_dyn.h"

#include "system_circular.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_VALUE 3.14159265358979323846

enum { Q_ELEC = 0, Q_DISS = 1, N_QUAD = 2 };

/* the lowest eigenvalue by bisection: this many halvings of the bracket */
#define EIG_BISECTIONS 200

/* The full nodal radii from the state. */
static void radii(const vsc_circ_dyn_sys *cd, const double *y, double *r) {
  r[0] = 0.0;
  memcpy(r + 1, y, (size_t)cd->ni * sizeof *r);
  r[cd->m->ne] = cd->m->ring_m;
}

static const double *dashpots(const vsc_circ_dyn_sys *cd, const double *y) { return y + 2 * cd->ni; }

/* The lumped masses per 2 pi H0 (kg/m): the row sums of the consistent
 * mass of linear elements, rho_e integral of R N_j dR. */
static void lumped_mass(const vsc_circ *m, double rho, double rho_disc, double *mass) {
  const int ni = m->ne - 1;
  for (int j = 0; j < ni; j++) {
    mass[j] = 0.0;
  }
  for (int e = 0; e < m->ne; e++) {
    const double ra = m->rn[e];
    const double rb = m->rn[e + 1];
    const double h = m->h[e];
    const double re = e < m->ne_disc ? rho_disc : rho;
    if (e - 1 >= 0) {
      mass[e - 1] += re * h * (2.0 * ra + rb) / 6.0; /* node e */
    }
    if (e < ni) {
      mass[e] += re * h * (ra + 2.0 * rb) / 6.0; /* node e + 1 */
    }
  }
}

/* The densities of a configuration: the elastomer's, and the disc's with
 * the electrode layers (w rho_e per unit reference elastomer volume). */
static void densities(const vsc_config *cfg, double *rho, double *rho_disc) {
  const double lp = cfg->prestretch;
  const double w = cfg->electrode_thickness_m * lp * lp / cfg->thickness_m;
  *rho = cfg->inertia.density_kg_per_m3;
  *rho_disc = *rho + (w > 0.0 ? w * cfg->electrode_density_kg_per_m3 : 0.0);
}

/* The smallest eigenvalue of the symmetric tridiagonal D^-1/2 K D^-1/2 (K
 * with diagonal kd and off-diagonal ko, D = diag(mass)), by bisection on
 * the Sturm sequence; rad^2/s^2. */
static double lowest_eigenvalue(const double *kd, const double *ko, const double *mass, int n) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (int j = 0; j < n; j++) {
    /* Gershgorin */
    const double d = kd[j] / mass[j];
    double off = 0.0;
    if (j > 0) {
      off += fabs(ko[j - 1]) / sqrt(mass[j - 1] * mass[j]);
    }
    if (j < n - 1) {
      off += fabs(ko[j]) / sqrt(mass[j] * mass[j + 1]);
    }
    lo = fmin(lo, d - off);
    hi = fmax(hi, d + off);
  }
  for (int it = 0; it < EIG_BISECTIONS && hi - lo > 1e-15 * fabs(hi); it++) {
    const double x = 0.5 * (lo + hi);
    /* eigenvalues below x: negative pivots of T - x I */
    int count = 0;
    double q = 1.0;
    for (int j = 0; j < n; j++) {
      const double b2 = j > 0 ? ko[j - 1] * ko[j - 1] / (mass[j - 1] * mass[j]) : 0.0;
      q = kd[j] / mass[j] - x - (j > 0 ? b2 / q : 0.0);
      if (q == 0.0) {
        q = -DBL_MIN;
      }
      count += q < 0.0;
    }
    if (count >= 1) {
      hi = x;
    } else {
      lo = x;
    }
  }
  return 0.5 * (lo + hi);
}

int vsc_circ_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, vsc_error *err) {
  *f0_Hz = NAN;
  vsc_circ *m = NULL;
  int rc = vsc_circ_alloc(cfg, &m, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const int n = vsc_circ_n_state(m);
  const int ni = m->ne - 1;
  double *xi = malloc((size_t)(n > 0 ? n : 1) * sizeof *xi);
  double *r = malloc((size_t)(m->ne + 1) * sizeof *r);
  double *mass = malloc((size_t)ni * sizeof *mass);
  if (xi == NULL || r == NULL || mass == NULL) {
    rc = vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the natural frequency");
  }
  if (rc == VSC_OK) {
    vsc_circ_rest(m, xi);
    vsc_circ_uniform(m, r);
    vsc_circ_eq eq;
    double margin = 0.0;
    if (vsc_circ_equilibrium(m, xi, voltage_V, r, &eq) != 0 ||
        vsc_circ_tangent(m, xi, voltage_V, r, &margin, NULL) != 0) {
      rc = vsc_error_set(err, VSC_ENOEQUIL, NULL,
                         "no stable equilibrium of the circular membrane at %g V with the dashpots at the "
                         "prestretch: no natural frequency",
                         voltage_V);
    } else {
      double rho = 0.0;
      double rho_disc = 0.0;
      densities(cfg, &rho, &rho_disc);
      lumped_mass(m, rho, rho_disc, mass);
      const double w2 = lowest_eigenvalue(m->kd, m->ko, mass, ni);
      *f0_Hz = w2 > 0.0 ? sqrt(w2) / (2.0 * PI_VALUE) : NAN;
    }
  }
  free(xi);
  free(r);
  free(mass);
  vsc_circ_free(m);
  return rc;
}

/* ---- the system ------------------------------------------------------------- */

static int d_initial(void *ctx, double *y) {
  vsc_circ_dyn_sys *cd = ctx;
  vsc_circ *m = cd->m;
  double *xi = y + 2 * cd->ni;
  vsc_circ_rest(m, xi);
  vsc_circ_uniform(m, cd->r);
  if (cd->v_start_V != 0.0) {
    vsc_circ_eq eq;
    if (vsc_circ_equilibrium(m, xi, cd->v_start_V, cd->r, &eq) != 0) {
      vsc_circ_uniform(m, cd->r);
    }
    cd->newton += eq.iters;
  }
  memcpy(y, cd->r + 1, (size_t)cd->ni * sizeof *y);
  for (int j = 0; j < cd->ni; j++) {
    y[cd->ni + j] = 0.0;
  }
  for (int i = 0; i < cd->nq; i++) {
    y[2 * cd->ni + cd->nx + i] = 0.0;
  }
  return 0;
}

static int d_rhs(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *ydot) {
  (void)t_s;
  vsc_circ_dyn_sys *cd = ctx;
  vsc_circ *m = cd->m;
  const int ni = cd->ni;
  const double *xi = dashpots(cd, y);
  double *xid = ydot + 2 * ni;
  radii(cd, y, cd->r);
  for (int j = 0; j < ni; j++) {
    cd->g[j] = 0.0;
  }
  double diss = 0.0;
  double area = 0.0;
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double s[2];
    double de = 0.0;
    vsc_circ_stretches(m, cd->r, e, &l1, &l2);
    const double *xe = xi + (size_t)e * cd->stride;
    if (vsc_circ_element(m, e, l1, l2, xe, voltage_V, s, NULL) != 0 ||
        vsc_circ_rates(m, e, l1, l2, xe, voltage_V, 0.0, xid + (size_t)e * cd->stride, NULL, cd->nq ? &de : NULL) !=
            0) {
      return 1; /* outside the admissible range: a trial step too long */
    }
    /* the gradient of Pi / (2 pi H0), as circular.c assembles it */
    const double rr = m->rm[e];
    const double hh = m->h[e];
    if (e - 1 >= 0) {
      cd->g[e - 1] += -rr * s[0] + 0.5 * hh * s[1];
    }
    if (e < ni) {
      cd->g[e] += rr * s[0] + 0.5 * hh * s[1];
    }
    if (cd->nq) {
      const double om = vsc_circ_weight(m, e);
      diss += om * de;
      if (e < m->ne_disc) {
        area += om * l1 * l1 * l2 * l2;
      }
    }
  }
  for (int j = 0; j < ni; j++) {
    ydot[j] = y[ni + j];
    ydot[ni + j] = -cd->g[j] / cd->mass[j];
  }
  if (cd->nq) {
    const int iq = 2 * ni + cd->nx;
    ydot[iq + Q_ELEC] = m->c_F_per_m3 * voltage_V * area * dvdt; /* q dV/dt: the work follows by parts */
    ydot[iq + Q_DISS] = diss;
  }
  return 0;
}

/* A rate exactly 0 counts as rising: a state at rest is no maximum. */
static double nonzero(double g) { return g == 0.0 ? DBL_MIN : g; }

/* The smallest principal stress of the elements at the radii cd->r (Pa),
 * its element and its direction (1 radial, 2 hoop; left as they are when
 * no stress is below *smin); -1 when an element cannot be evaluated. */
static int least_stress(vsc_circ_dyn_sys *cd, const double *y, double voltage_V, double *smin, int *element,
                        int *direction) {
  vsc_circ *m = cd->m;
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double s[2];
    vsc_circ_stretches(m, cd->r, e, &l1, &l2);
    if (vsc_circ_element(m, e, l1, l2, dashpots(cd, y) + (size_t)e * cd->stride, voltage_V, s, NULL) != 0) {
      return -1;
    }
    for (int i = 0; i < 2; i++) {
      if (s[i] < *smin) {
        *smin = s[i];
        if (element != NULL) {
          *element = e;
        }
        if (direction != NULL) {
          *direction = i + 1;
        }
      }
    }
  }
  return 0;
}

static int d_events(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, double *g) {
  (void)t_s;
  (void)dvdt;
  vsc_circ_dyn_sys *cd = ctx;
  vsc_circ *m = cd->m;
  radii(cd, y, cd->r);
  double margin = -1.0;
  /* the Hessian at the state's radii: the stresses of m->s are assembled
   * even when it is not positive definite */
  (void)vsc_circ_tangent(m, dashpots(cd, y), voltage_V, cd->r, &margin, NULL);
  double smin = INFINITY;
  if (least_stress(cd, y, voltage_V, &smin, NULL, NULL) != 0) {
    return -1;
  }
  g[VSC_EVENT_MARGIN] = margin;
  g[VSC_EVENT_DSTRAIN] = nonzero(y[cd->ni + m->ne_disc - 1] / (m->a_ref_m * cd->omega_ref));
  g[VSC_EVENT_DFILM] = 1.0;
  g[VSC_EVENT_WRINKLE] = smin / m->mu_ref_Pa;
  g[VSC_EVENT_SWITCH] = 1.0;
  return 0;
}

static void edge(const vsc_circ_dyn_sys *cd, const double *y, double *stretch, double *strain) {
  const vsc_circ *m = cd->m;
  *stretch = y[m->ne_disc - 1] / m->a_ref_m;
  const double q = *stretch / m->lp;
  *strain = q * q - 1.0;
}

static int d_observe(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V) {
  edge(ctx, y, stretch, strain);
  *film_V = voltage_V;
  return 0;
}

/* ops->extremes: the quasi-static model's at the state's radii. */
static int d_extremes(void *ctx, double voltage_V, const double *y, vsc_extremes *x) {
  (void)voltage_V;
  vsc_circ_dyn_sys *cd = ctx;
  radii(cd, y, cd->r);
  vsc_circ_extremes(cd->m, cd->r, dashpots(cd, y), (size_t)cd->stride, x);
  return 0;
}

static int d_history_row(void *ctx, double voltage_V, const double *y, double *row) {
  (void)voltage_V;
  vsc_circ_dyn_sys *cd = ctx;
  double strain = 0.0;
  edge(cd, y, &row[0], &strain);
  /* the centre element, radial = hoop there */
  const int nx = vsc_circ_xi_columns(cd->m, dashpots(cd, y), 1, row + 1);
  row[1 + nx] = strain;
  row[2 + nx] = y[cd->ni + cd->m->ne_disc - 1]; /* the electrode edge's velocity */
  return 0;
}

static int d_profile(void *ctx, double voltage_V, const double *y, double *rows) {
  vsc_circ_dyn_sys *cd = ctx;
  radii(cd, y, cd->r);
  return vsc_circ_profile_rows(cd->m, cd->r, dashpots(cd, y), (size_t)cd->stride, voltage_V, rows);
}

/* Stored energy: free energy at the state's radii and the kinetic energy,
 * per unit reference volume of the disc; q the charge. */
static int stored(vsc_circ_dyn_sys *cd, const double *y, double voltage_V, double *f, double *q) {
  radii(cd, y, cd->r);
  if (vsc_circ_stored(cd->m, cd->r, dashpots(cd, y), voltage_V, f, q) != 0) {
    return -1;
  }
  const double a2 = cd->m->a_ref_m * cd->m->a_ref_m;
  for (int j = 0; j < cd->ni; j++) {
    const double v = y[cd->ni + j];
    *f += cd->mass[j] * v * v / a2;
  }
  return 0;
}

static int d_cycle_energy(void *ctx, double v0, double lam0, const double *y0, double v1, double lam1, const double *y1,
                          const double *quad, vsc_cycle *cy) {
  (void)lam0;
  (void)lam1;
  vsc_circ_dyn_sys *cd = ctx;
  double f0 = 0.0;
  double q0 = 0.0;
  double f1 = 0.0;
  double q1 = 0.0;
  if (stored(cd, y0, v0, &f0, &q0) != 0 || stored(cd, y1, v1, &f1, &q1) != 0) {
    return -1;
  }
  cy->stored_energy_change_J_per_m3 = f1 - f0;
  cy->mechanical_work_J_per_m3 = 0.0; /* the ring is fixed */
  cy->dissipation_J_per_m3 = quad[Q_DISS];
  cy->electrical_work_J_per_m3 = v1 * q1 - v0 * q0 - quad[Q_ELEC];
  cy->resistor_heat_J_per_m3 = 0.0;
  return 0;
}

/* Where: the electrode edge for a snap-through, the slack point for
 * wrinkling. */
static int d_locate(void *ctx, int event, double voltage_V, const double *y, vsc_event_site *site) {
  vsc_circ_dyn_sys *cd = ctx;
  vsc_circ *m = cd->m;
  site->genuine = 1;
  site->direction = 0;
  radii(cd, y, cd->r);
  if (event == VSC_EVENT_MARGIN) {
    site->direction = y[cd->ni + m->ne_disc - 1] >= 0.0 ? 1 : -1;
    site->radius_m = m->lp * m->a_ref_m;
    site->deformed_radius_m = cd->r[m->ne_disc];
    return 0;
  }
  int where = 0;
  double smin = INFINITY;
  if (least_stress(cd, y, voltage_V, &smin, &where, &site->direction) != 0) {
    return -1;
  }
  site->radius_m = m->lp * m->rm[where];
  site->deformed_radius_m = 0.5 * (cd->r[where] + cd->r[where + 1]);
  return 0;
}

static const vsc_system_ops dyn_ops = {
    .initial = d_initial,
    .rhs = d_rhs,
    .events = d_events,
    .observe = d_observe,
    .extremes = d_extremes,
    .history_row = d_history_row,
    .cycle_energy = d_cycle_energy,
    .locate = d_locate,
    .profile = d_profile,
};

void vsc_circ_dyn_free(vsc_circ_dyn_sys *cd) {
  if (cd == NULL) {
    return;
  }
  vsc_circ_free(cd->m);
  free(cd->mass);
  free(cd->r);
  free(cd->g);
  free(cd->atol_v);
  free(cd->names);
  free(cd->name_ptr);
  free(cd->group);
  free(cd->row_col);
  free(cd->yp);
  free(cd->fp);
  memset(cd, 0, sizeof *cd);
}

/* ---- the Jacobian by grouped differences --------------------------------------- */

/* States: r_j (j < ni), v_j (ni + j), the dashpots of element e (2 ni + e
 * stride + c). Groups: r by j mod 3, every v together, a dashpot state by
 * (e mod 2, c). Two states of one group never move the same rate. */
static int build_groups(vsc_circ_dyn_sys *cd) {
  const int ni = cd->ni;
  const int n = 2 * ni + cd->nx;
  const int st = cd->stride;
  cd->n_groups = 4 + 2 * st;
  const int g = cd->n_groups;
  cd->group = malloc((size_t)n * sizeof *cd->group);
  cd->row_col = malloc((size_t)n * (size_t)g * sizeof *cd->row_col);
  cd->yp = malloc((size_t)(n + cd->nq) * sizeof *cd->yp);
  cd->fp = malloc((size_t)(n + cd->nq) * sizeof *cd->fp);
  if (!cd->group || !cd->row_col || !cd->yp || !cd->fp) {
    return -1;
  }
  for (size_t i = 0; i < (size_t)n * (size_t)g; i++) {
    cd->row_col[i] = -1;
  }
#define MARK_(row, col)                                                      \
  do {                                                                       \
    cd->row_col[(size_t)(row) * (size_t)g + (size_t)cd->group[col]] = (col); \
  } while (0)
  for (int j = 0; j < ni; j++) {
    cd->group[j] = j % 3;
    cd->group[ni + j] = 3;
  }
  for (int e = 0; e < cd->m->ne; e++) {
    for (int c = 0; c < st; c++) {
      cd->group[2 * ni + e * st + c] = 4 + (e % 2) * st + c;
    }
  }
  for (int j = 0; j < ni; j++) {
    /* r_j: the accelerations of nodes j-1, j, j+1 and the dashpots of
     * elements j and j+1 (the node is j + 1 of the mesh) */
    for (int k = j - 1; k <= j + 1; k++) {
      if (k >= 0 && k < ni) {
        MARK_(ni + k, j);
      }
    }
    for (int e = j; e <= j + 1; e++) {
      for (int c = 0; c < st; c++) {
        MARK_(2 * ni + e * st + c, j);
      }
    }
    /* v_j: r_j' */
    MARK_(j, ni + j);
  }
  for (int e = 0; e < cd->m->ne; e++) {
    for (int c = 0; c < st; c++) {
      const int col = 2 * ni + e * st + c;
      /* the accelerations of the element's nodes e and e + 1 (interior
       * indices e - 1 and e) and the element's own dashpots */
      for (int k = e - 1; k <= e; k++) {
        if (k >= 0 && k < ni) {
          MARK_(ni + k, col);
        }
      }
      for (int c2 = 0; c2 < st; c2++) {
        MARK_(2 * ni + e * st + c2, col);
      }
    }
  }
#undef MARK_
  return 0;
}

int vsc_circ_dyn_jac_apply(void *ctx, double t_s, double voltage_V, double dvdt, const double *y, const double *f,
                           const double *s, double *js) {
  vsc_circ_dyn_sys *cd = ctx;
  const int ni = cd->ni;
  const int n = 2 * ni + cd->nx;
  if (cd->group == NULL && build_groups(cd) != 0) {
    return -1;
  }
  memset(js, 0, (size_t)n * (size_t)n * sizeof *js);
  const double ring = cd->m->ring_m;
  for (int grp = 0; grp < cd->n_groups; grp++) {
    memcpy(cd->yp, y, (size_t)(n + cd->nq) * sizeof *cd->yp);
    for (int j = 0; j < n; j++) {
      if (cd->group[j] == grp) {
        const double scale = j < ni ? ring : j < 2 * ni ? ring * cd->omega_ref : 1.0;
        cd->yp[j] = y[j] + 1e-7 * fmax(fabs(y[j]), scale);
      }
    }
    if (d_rhs(cd, t_s, voltage_V, dvdt, cd->yp, cd->fp) != 0) {
      return -1;
    }
    for (int i = 0; i < n; i++) {
      const int col = cd->row_col[(size_t)i * (size_t)cd->n_groups + (size_t)grp];
      if (col < 0) {
        continue;
      }
      const double jv = (cd->fp[i] - f[i]) / (cd->yp[col] - y[col]);
      const double *srow = s + (size_t)col * (size_t)n;
      double *out = js + (size_t)i * (size_t)n;
      for (int k = 0; k < n; k++) {
        out[k] += jv * srow[k];
      }
    }
  }
  return 0;
}

int vsc_circ_dyn_system(vsc_circ_dyn_sys *cd, const vsc_config *cfg, int energy, double v_start_V, vsc_system *sys,
                        vsc_error *err) {
  memset(cd, 0, sizeof *cd);
  memset(sys, 0, sizeof *sys);
  int rc = vsc_circ_alloc(cfg, &cd->m, err);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_circ *m = cd->m;
  const int nb = m->nb;
  cd->ni = m->ne - 1;
  cd->nx = vsc_circ_n_state(m);
  cd->stride = cd->nx / m->ne;
  cd->nq = energy ? N_QUAD : 0;
  cd->v_start_V = v_start_V;
  const int n = 2 * cd->ni + cd->nx + cd->nq;
  int n_fl = 0;
  for (int b = 0; b < nb; b++) {
    n_fl += m->fl[b];
  }
  /* history as the quasi-static circular model's and the edge's velocity */
  const int n_hist = nb + n_fl + 3;
  const int n_prof = 6 + m->nv;
  cd->mass = malloc((size_t)cd->ni * sizeof *cd->mass);
  cd->r = malloc((size_t)(m->ne + 1) * sizeof *cd->r);
  cd->g = malloc((size_t)cd->ni * sizeof *cd->g);
  cd->atol_v = malloc((size_t)n * sizeof *cd->atol_v);
  cd->names = calloc((size_t)(n_hist + n_prof), sizeof *cd->names);
  cd->name_ptr = calloc((size_t)(n_hist + n_prof), sizeof *cd->name_ptr);
  if (!cd->mass || !cd->r || !cd->g || !cd->atol_v || !cd->names || !cd->name_ptr) {
    vsc_circ_dyn_free(cd);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory building the circular model");
  }
  double rho = 0.0;
  double rho_disc = 0.0;
  densities(cfg, &rho, &rho_disc);
  lumped_mass(m, rho, rho_disc, cd->mass);
  double f_ref = NAN;
  cd->omega_ref = vsc_circ_natural_frequency(cfg, 0.0, &f_ref, NULL) == VSC_OK && f_ref > 0.0 ? 2.0 * PI_VALUE * f_ref
                                                                                              : 1.0;
  int j = 0;
  snprintf(cd->names[j++], sizeof cd->names[0], "stretch");
  j += vsc_circ_branch_names(m, cfg, cd->names + j);
  snprintf(cd->names[j++], sizeof cd->names[0], "areal_strain");
  snprintf(cd->names[j++], sizeof cd->names[0], "edge_velocity_m_per_s");
  vsc_circ_profile_names(m, cfg, cd->names + n_hist);
  for (int i = 0; i < n_hist + n_prof; i++) {
    cd->name_ptr[i] = cd->names[i];
  }
  for (int i = 0; i < n; i++) {
    /* radii in m; their rates ~ omega_ref m; stretches; energies in units of the modulus */
    cd->atol_v[i] = i < cd->ni                ? m->ring_m
                    : i < 2 * cd->ni          ? m->ring_m * cd->omega_ref
                    : i < 2 * cd->ni + cd->nx ? 1.0
                                              : m->mu_ref_Pa;
  }
  sys->ops = &dyn_ops;
  sys->energy = energy;
  sys->ctx = cd;
  sys->n = n;
  sys->n_quad = cd->nq;
  sys->large = 1;
  sys->atol_scale_v = cd->atol_v;
  sys->jac_apply = vsc_circ_dyn_jac_apply;
  sys->jac_ctx = cd;
  sys->n_events = VSC_EVENT_SWITCH + 1;
  sys->event_role[VSC_EVENT_MARGIN] = VSC_EVENT_ROLE_REPORT;
  sys->event_role[VSC_EVENT_SWITCH] = VSC_EVENT_ROLE_REPORT;
  sys->n_hist = n_hist;
  sys->hist_names = cd->name_ptr;
  sys->newton_iters = &cd->newton;
  sys->prof_rows = (size_t)m->ne;
  sys->prof_cols = (size_t)n_prof;
  sys->prof_names = cd->name_ptr + n_hist;
  return VSC_OK;
}
