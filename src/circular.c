/* Radial boundary-value problem: nominal stresses and dashpot rates from
 * the springs' 2-D energies (spring.h), element assembly, Newton with a
 * tridiagonal Hessian. */
#include "circular.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spring.h"

/* Grading of the mesh toward the electrode edge: elements next to the edge
 * are (1 - GRADE)/(1 + GRADE) times the size of those at the far end of
 * each sub-domain. The map is smooth, so the mesh family keeps the second
 * order of the uniform one. */
#define GRADE 0.6
#define NEWTON_MAX_ITERS 40
#define NEWTON_MAX_HALVINGS 40
/* Newton converges quadratically: a step below this (relative to the ring
 * radius) leaves an error of its square, far below the integrator's
 * tolerances, and is the last one. */
#define NEWTON_STEP_TOL 1e-7

/* Nodes of a sub-domain [x0, x1] with n elements, finest at x1 when
 * fine_at_end, else at x0: x(s) = x0 + L g(s), g smooth and monotone. */
static void grade(double *x, int n, double x0, double x1, int fine_at_end) {
  const double len = x1 - x0;
  for (int i = 0; i <= n; i++) {
    const double s = (double)i / n;
    double g;
    if (fine_at_end) {
      g = (1.0 + GRADE) * s - GRADE * s * s; /* g'(1) = 1 - GRADE */
    } else {
      g = (1.0 - GRADE) * s + GRADE * s * s; /* g'(0) = 1 - GRADE */
    }
    x[i] = x0 + len * g;
  }
  x[0] = x0;
  x[n] = x1;
}

void vsc_circ_free(vsc_circ *m) {
  if (m == NULL) {
    return;
  }
  free(m->rn);
  free(m->rm);
  free(m->h);
  free(m->g);
  free(m->kd);
  free(m->ko);
  free(m->piv);
  free(m->mul);
  free(m->dx);
  free(m->rt);
  free(m->rc);
  free(m->s);
  free(m->k);
  free(m);
}

int vsc_circ_alloc(const vsc_config *cfg, vsc_circ **out, vsc_error *err) {
  *out = NULL;
  vsc_circ *m = calloc(1, sizeof *m);
  if (m == NULL) {
    goto nomem;
  }
  const double lp = cfg->prestretch;
  const double h0 = cfg->thickness_m;
  m->nb = cfg->n_branches;
  m->lp = lp;
  m->c_F_per_m3 = vsc_config_permittivity_F_per_m(cfg) / (h0 * h0);
  m->w = cfg->electrode_thickness_m * lp * lp / h0;
  m->alpha = cfg->equilibrium;
  m->gamma = cfg->electrode;
  m->mu_ref_Pa = vsc_spring_shear_modulus_Pa(&cfg->equilibrium);
  m->nv = 0;
  for (int b = 0; b < m->nb; b++) {
    m->beta[b] = cfg->branch[b].spring;
    m->eta_Pa_s[b] = vsc_branch_viscosity_Pa_s(&cfg->branch[b]);
    m->mu_ref_Pa += vsc_spring_shear_modulus_Pa(&cfg->branch[b].spring);
    m->off[b] = m->nv;
    m->fl[b] = cfg->branch[b].kind == VSC_BRANCH_FINITE_LINEAR;
    if (m->fl[b]) {
      vsc_fl_init(&m->flb[b], &cfg->branch[b], lp);
    }
    m->nv += m->fl[b] ? VSC_FL_STATES_CIRC : 2;
  }
  m->a_ref_m = cfg->geometry.electrode_radius_m / lp;
  m->b_ref_m = cfg->geometry.ring_radius_m / lp;
  m->ring_m = cfg->geometry.ring_radius_m;
  int ne = cfg->geometry.elements > 0 ? cfg->geometry.elements : VSC_CIRC_DEFAULT_ELEMENTS;
  if (ne < 4) {
    ne = 4;
  }
  /* Elements shared by length, at least two per sub-domain. */
  int nd = (int)lround(ne * m->a_ref_m / m->b_ref_m);
  nd = nd < 2 ? 2 : (nd > ne - 2 ? ne - 2 : nd);
  m->ne = ne;
  m->ne_disc = nd;
  const size_t n1 = (size_t)ne + 1;
  const size_t ni = (size_t)ne; /* >= interior node count ne - 1 */
  m->rn = malloc(n1 * sizeof *m->rn);
  m->rm = malloc(ni * sizeof *m->rm);
  m->h = malloc(ni * sizeof *m->h);
  m->g = malloc(ni * sizeof *m->g);
  m->kd = malloc(ni * sizeof *m->kd);
  m->ko = malloc(ni * sizeof *m->ko);
  m->piv = malloc(ni * sizeof *m->piv);
  m->mul = malloc(ni * sizeof *m->mul);
  m->dx = malloc(ni * sizeof *m->dx);
  m->rt = malloc(n1 * sizeof *m->rt);
  m->rc = malloc(n1 * sizeof *m->rc);
  m->s = malloc(2 * ni * sizeof *m->s);
  m->k = malloc(3 * ni * sizeof *m->k);
  if (!m->rn || !m->rm || !m->h || !m->g || !m->kd || !m->ko || !m->piv || !m->mul || !m->dx || !m->rt || !m->rc ||
      !m->s || !m->k) {
    goto nomem;
  }
  grade(m->rn, nd, 0.0, m->a_ref_m, 1);
  grade(m->rn + nd, ne - nd, m->a_ref_m, m->b_ref_m, 0);
  for (int e = 0; e < ne; e++) {
    m->h[e] = m->rn[e + 1] - m->rn[e];
    m->rm[e] = 0.5 * (m->rn[e] + m->rn[e + 1]);
  }
  *out = m;
  return VSC_OK;
nomem:
  vsc_circ_free(m);
  if (err) {
    vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory allocating the radial mesh");
  }
  return VSC_ENOMEM;
}

int vsc_circ_n_state(const vsc_circ *m) { return m->nv * m->ne; }

void vsc_circ_rest(const vsc_circ *m, double *xi) {
  for (int e = 0; e < m->ne; e++) {
    double *x = xi + (size_t)e * m->nv;
    for (int b = 0; b < m->nb; b++) {
      if (m->fl[b]) {
        vsc_fl_rest(x + m->off[b], VSC_FL_STATES_CIRC);
      } else {
        x[m->off[b]] = m->lp;
        x[m->off[b] + 1] = m->lp;
      }
    }
  }
}

int vsc_circ_xi_columns(const vsc_circ *m, const double *xi_e, int centre, double *row) {
  int j = 0;
  for (int b = 0; b < m->nb; b++) {
    const double *x = xi_e + m->off[b];
    if (!m->fl[b]) {
      row[j++] = x[0];
      if (!centre) {
        row[j++] = x[1];
      }
      continue;
    }
    double v[VSC_FL_STATES_CIRC];
    vsc_fl_viscous_stretches(&m->flb[b], x, VSC_FL_STATES_CIRC, v);
    row[j++] = v[0];
    if (!centre) {
      row[j++] = v[1];
    }
    row[j++] = v[2];
  }
  return j;
}

void vsc_circ_uniform(const vsc_circ *m, double *r) {
  for (int i = 0; i <= m->ne; i++) {
    r[i] = m->lp * m->rn[i];
  }
  r[m->ne] = m->ring_m;
}

void vsc_circ_stretches(const vsc_circ *m, const double *r, int e, double *l1, double *l2) {
  *l1 = (r[e + 1] - r[e]) / m->h[e];
  *l2 = (r[e] + r[e + 1]) / (2.0 * m->rm[e]);
}

int vsc_circ_element(const vsc_circ *m, int e, double l1, double l2, const double *xi_e, double voltage_V, double *s,
                     double *k) {
  double w1[2];
  double w2[3];
  double *pw2 = k ? w2 : NULL;
  if (vsc_spring_eval2(&m->alpha, l1, l2, w1, pw2, NULL) != 0) {
    return -1;
  }
  double s1 = w1[0];
  double s2 = w1[1];
  double k11 = 0.0;
  double k12 = 0.0;
  double k22 = 0.0;
  if (k) {
    k11 = w2[0];
    k12 = w2[1];
    k22 = w2[2];
  }
  for (int b = 0; b < m->nb; b++) {
    const double *xb = xi_e + m->off[b];
    if (m->fl[b]) {
      if (vsc_fl_eval2(&m->flb[b], l1, l2, xb, w1, pw2) != 0) {
        return -1;
      }
      s1 += w1[0];
      s2 += w1[1];
      if (k) {
        k11 += w2[0];
        k12 += w2[1];
        k22 += w2[2];
      }
      continue;
    }
    const double x1 = xb[0];
    const double x2 = xb[1];
    if (vsc_spring_eval2(&m->beta[b], l1 / x1, l2 / x2, w1, pw2, NULL) != 0) {
      return -1;
    }
    s1 += w1[0] / x1;
    s2 += w1[1] / x2;
    if (k) {
      k11 += w2[0] / (x1 * x1);
      k12 += w2[1] / (x1 * x2);
      k22 += w2[2] / (x2 * x2);
    }
  }
  if (e < m->ne_disc) {
    if (m->w > 0.0) {
      const double il = 1.0 / m->lp;
      if (vsc_spring_eval2(&m->gamma, l1 * il, l2 * il, w1, pw2, NULL) != 0) {
        return -1;
      }
      s1 += m->w * w1[0] * il;
      s2 += m->w * w1[1] * il;
      if (k) {
        k11 += m->w * w2[0] * il * il;
        k12 += m->w * w2[1] * il * il;
        k22 += m->w * w2[2] * il * il;
      }
    }
    const double cv = m->c_F_per_m3 * voltage_V * voltage_V;
    s1 -= cv * l1 * l2 * l2;
    s2 -= cv * l1 * l1 * l2;
    if (k) {
      k11 -= cv * l2 * l2;
      k12 -= 2.0 * cv * l1 * l2;
      k22 -= cv * l1 * l1;
    }
  }
  s[0] = s1;
  s[1] = s2;
  if (k) {
    k[0] = k11;
    k[1] = k12;
    k[2] = k22;
  }
  return 0;
}

int vsc_circ_rates(const vsc_circ *m, int e, double l1, double l2, const double *xi_e, double voltage_V,
                   double dvdt_V_per_s, double *rate, double *dsdt, double *diss_W_per_m3) {
  double ds1 = 0.0;
  double ds2 = 0.0;
  double diss = 0.0;
  for (int b = 0; b < m->nb; b++) {
    const int o = m->off[b];
    if (m->fl[b]) {
      double ds[2];
      double de = 0.0;
      vsc_fl_rates2(&m->flb[b], l1, l2, xi_e + o, rate + o, dsdt ? ds : NULL, &de);
      diss += de;
      if (dsdt) {
        ds1 += ds[0];
        ds2 += ds[1];
      }
      continue;
    }
    const vsc_spring *sp = &m->beta[b];
    const double x1 = xi_e[o];
    const double x2 = xi_e[o + 1];
    const double b1 = l1 / x1;
    const double b2 = l2 / x2;
    double w1[2];
    double w2[3];
    double flow[3];
    if (vsc_spring_eval2(sp, b1, b2, w1, dsdt ? w2 : NULL, flow) != 0) {
      return -1;
    }
    /* (dxi_i/dt)/xi_i = (2 t_i - t_j - t_3)/eta = phi P_i / eta */
    const double f = flow[0] / m->eta_Pa_s[b];
    const double r1 = x1 * f * flow[1];
    const double r2 = x2 * f * flow[2];
    rate[o] = r1;
    rate[o + 1] = r2;
    /* -dW_b/dxi . dxi/dt = sum_i W_i b_i (dxi_i/dt)/xi_i = sum_i (t_i - t_3) d_i
     * = 3 |dev t|^2 / eta >= 0 (d_i the dashpot's stretching rates) */
    diss += w1[0] * b1 * r1 / x1 + w1[1] * b2 * r2 / x2;
    if (dsdt) {
      /* s_i = W_i(b)/xi_i with b_j = l_j/xi_j:
       * ds_i/dxi_k = -delta_ik W_i/xi_i^2 - W_ik b_k/(xi_i xi_k). */
      const double d11 = -w1[0] / (x1 * x1) - w2[0] * b1 / (x1 * x1);
      const double d12 = -w2[1] * b2 / (x1 * x2);
      const double d21 = -w2[1] * b1 / (x2 * x1);
      const double d22 = -w1[1] / (x2 * x2) - w2[2] * b2 / (x2 * x2);
      ds1 += d11 * r1 + d12 * r2;
      ds2 += d21 * r1 + d22 * r2;
    }
  }
  if (dsdt) {
    if (e < m->ne_disc) {
      const double cv = 2.0 * m->c_F_per_m3 * voltage_V * dvdt_V_per_s;
      ds1 -= cv * l1 * l2 * l2;
      ds2 -= cv * l1 * l1 * l2;
    }
    dsdt[0] = ds1;
    dsdt[1] = ds2;
  }
  if (diss_W_per_m3) {
    *diss_W_per_m3 = diss;
  }
  return 0;
}

double vsc_circ_weight(const vsc_circ *m, int e) { return 2.0 * m->rm[e] * m->h[e] / (m->a_ref_m * m->a_ref_m); }

int vsc_circ_stored(const vsc_circ *m, const double *r, const double *xi, double voltage_V, double *free_J_per_m3,
                    double *charge_C_per_m3) {
  const int stride = m->nv;
  double f = 0.0;
  double a = 0.0; /* sum over the disc of weight x l1^2 l2^2 */
  for (int e = 0; e < m->ne; e++) {
    double l1;
    double l2;
    double w;
    vsc_circ_stretches(m, r, e, &l1, &l2);
    if (vsc_spring_energy2(&m->alpha, l1, l2, &w) != 0) {
      return -1;
    }
    double we = w;
    const double *x = xi + (size_t)e * stride;
    for (int b = 0; b < m->nb; b++) {
      const double *xb = x + m->off[b];
      if ((m->fl[b] ? vsc_fl_energy2(&m->flb[b], l1, l2, xb, &w)
                    : vsc_spring_energy2(&m->beta[b], l1 / xb[0], l2 / xb[1], &w)) != 0) {
        return -1;
      }
      we += w;
    }
    const double om = vsc_circ_weight(m, e);
    if (e < m->ne_disc) {
      if (m->w > 0.0) {
        if (vsc_spring_energy2(&m->gamma, l1 / m->lp, l2 / m->lp, &w) != 0) {
          return -1;
        }
        we += m->w * w;
      }
      a += om * l1 * l1 * l2 * l2;
    }
    f += om * we;
  }
  const double q = m->c_F_per_m3 * voltage_V * a;
  *free_J_per_m3 = f + 0.5 * q * voltage_V;
  *charge_C_per_m3 = q;
  return 0;
}

/* Gradient and tridiagonal Hessian of Pi / (2 pi H0) over interior nodes
 * j = 1..ne-1 (stored at j - 1). Element e (nodes e, e+1) contributes
 *   g_e   += -R s1 + h s2 / 2,      g_e+1 += R s1 + h s2 / 2,
 *   K_e,e = R k11/h - k12 + h k22/(4R), K_e+1,e+1 = R k11/h + k12 + h k22/(4R),
 *   K_e,e+1 = -R k11/h + h k22/(4R),
 * with R the element midpoint and h its length. Also stores the element
 * stresses and tangents. Returns -1 outside the admissible range. */
static int assemble(vsc_circ *m, const double *r, const double *xi, double voltage_V) {
  const int ne = m->ne;
  const int ni = ne - 1;
  for (int j = 0; j < ni; j++) {
    m->g[j] = 0.0;
    m->kd[j] = 0.0;
    m->ko[j] = 0.0;
  }
  const int stride = m->nv;
  for (int e = 0; e < ne; e++) {
    double l1;
    double l2;
    vsc_circ_stretches(m, r, e, &l1, &l2);
    double *s = m->s + 2 * e;
    double *k = m->k + 3 * e;
    if (vsc_circ_element(m, e, l1, l2, xi + (size_t)e * stride, voltage_V, s, k) != 0) {
      return -1;
    }
    const double rr = m->rm[e];
    const double hh = m->h[e];
    const double a = rr * k[0] / hh;
    const double c = hh * k[2] / (4.0 * rr);
    /* interior indices of the element's nodes */
    const int jl = e - 1;
    const int jr = e;
    if (jl >= 0) {
      m->g[jl] += -rr * s[0] + 0.5 * hh * s[1];
      m->kd[jl] += a - k[1] + c;
    }
    if (jr < ni) {
      m->g[jr] += rr * s[0] + 0.5 * hh * s[1];
      m->kd[jr] += a + k[1] + c;
    }
    if (jl >= 0 && jr < ni) {
      m->ko[jl] += -a + c;
    }
  }
  return 0;
}

/* LDL^T of the tridiagonal Hessian (top-down pivots d+), plus the
 * bottom-up pivots d- of the twisted factorisation, which give every
 *   gamma_j = d+_j + d-_j - K_jj = 1 / (K^-1)_jj
 * in O(n). For a positive definite K, lambda_min <= gamma_j, and at the
 * node where the lowest mode phi is largest gamma_j <= lambda_min / phi_j^2
 * <= n lambda_min: min_j gamma_j / K_jj vanishes with lambda_min, wherever
 * the critical mode lives. (A single pivot does not: the last one stays
 * large until extremely close to a fold whose mode decays toward the ring.)
 * Returns the number of non-positive pivots d+; *margin = min gamma_j/K_jj,
 * *crit = the j of the smallest gamma_j (interior index). */
static int factor(vsc_circ *m, double *margin, int *crit) {
  const int ni = m->ne - 1;
  int bad = 0;
  for (int j = 0; j < ni; j++) {
    double d = m->kd[j];
    if (j > 0) {
      d -= m->mul[j - 1] * m->ko[j - 1];
    }
    m->piv[j] = d;
    if (!(d > 0.0)) {
      bad++;
    }
    if (j < ni - 1) {
      m->mul[j] = m->ko[j] / d;
    }
  }
  if (bad) {
    *margin = -1.0;
    return bad;
  }
  double mg = INFINITY;
  double gmin = INFINITY;
  double dm = 0.0;
  for (int j = ni - 1; j >= 0; j--) {
    dm = (j == ni - 1) ? m->kd[j] : m->kd[j] - m->ko[j] * m->ko[j] / dm;
    const double gam = m->piv[j] + dm - m->kd[j];
    const double ratio = gam / m->kd[j];
    if (ratio < mg) {
      mg = ratio;
    }
    if (gam < gmin) {
      gmin = gam;
      *crit = j;
    }
  }
  *margin = mg;
  return 0;
}

int vsc_circ_tangent(vsc_circ *m, const double *xi, double voltage_V, const double *r, double *margin, int *crit) {
  *margin = -1.0;
  int c = 0;
  if (assemble(m, r, xi, voltage_V) != 0 || factor(m, margin, &c) != 0) {
    return -1;
  }
  if (crit) {
    *crit = c + 1;
  }
  return 0;
}

void vsc_circ_hessian_solve(const vsc_circ *m, double *b) {
  const int ni = m->ne - 1;
  for (int j = 1; j < ni; j++) {
    b[j] -= m->mul[j - 1] * b[j - 1];
  }
  b[ni - 1] /= m->piv[ni - 1];
  for (int j = ni - 2; j >= 0; j--) {
    b[j] = b[j] / m->piv[j] - m->mul[j] * b[j + 1];
  }
}

static double gnorm(const vsc_circ *m) {
  double g = 0.0;
  for (int j = 0; j < m->ne - 1; j++) {
    g = fmax(g, fabs(m->g[j]));
  }
  return g;
}

int vsc_circ_equilibrium(vsc_circ *m, const double *xi, double voltage_V, double *r, vsc_circ_eq *out) {
  const int ne = m->ne;
  const int ni = ne - 1;
  double *rt = m->rt;
  double *rc = m->rc;
  out->iters = 0;
  out->stable = 0;
  out->margin = -1.0;
  r[0] = 0.0;
  r[ne] = m->ring_m;
  memcpy(rc, r, (size_t)(ne + 1) * sizeof *rc);
  memcpy(rt, r, (size_t)(ne + 1) * sizeof *rt);
  double margin = -1.0;
  int crit = 0;
  if (assemble(m, rc, xi, voltage_V) != 0 || factor(m, &margin, &crit) != 0) {
    /* No minimum near the start: past a fold of the branch followed (or a
     * start outside the admissible set). */
    return -1;
  }
  double gn = gnorm(m);
  const double tol = NEWTON_STEP_TOL * m->ring_m;
  for (int it = 0; it < NEWTON_MAX_ITERS; it++) {
    for (int j = 0; j < ni; j++) {
      m->dx[j] = -m->g[j];
    }
    vsc_circ_hessian_solve(m, m->dx);
    double step = 0.0;
    for (int j = 0; j < ni; j++) {
      step = fmax(step, fabs(m->dx[j]));
    }
    out->iters++;
    if (step <= tol) {
      for (int j = 0; j < ni; j++) {
        r[j + 1] = rc[j + 1] + m->dx[j];
      }
      out->stable = 1;
      out->margin = margin;
      out->crit_node = crit + 1;
      return 0;
    }
    /* Full step unless the trial leaves the admissible set, raises the
     * residual, or has an indefinite Hessian: near a fold the region of
     * stable states narrows, and a full step can overshoot it although a
     * stable equilibrium exists. */
    double t = 1.0;
    int ok = 0;
    for (int hv = 0; hv < NEWTON_MAX_HALVINGS; hv++) {
      for (int j = 0; j < ni; j++) {
        rt[j + 1] = rc[j + 1] + t * m->dx[j];
      }
      if (assemble(m, rt, xi, voltage_V) == 0 && factor(m, &margin, &crit) == 0) {
        const double gt = gnorm(m);
        if (gt < gn || t * step <= 1e3 * tol) {
          gn = gt;
          ok = 1;
          break;
        }
      }
      t *= 0.5;
    }
    if (!ok) {
      return -1;
    }
    /* Iterate on a copy: the caller's guess stays intact on failure. */
    memcpy(rc, rt, (size_t)(ne + 1) * sizeof *rc);
  }
  return -1;
}
