/* Force balance (1') and dashpot law (2) of the homogeneous model. */
#include "homog.h"

#include <math.h>

#include "spring.h"

void vsc_homog_init(vsc_homog *m, const vsc_config *cfg) {
  const double lp = cfg->prestretch;
  const double h0 = cfg->thickness_m;
  double sigma_p = 0.0;
  (void)vsc_spring_eval(&cfg->equilibrium, lp, &sigma_p, NULL, NULL);
  m->nb = cfg->n_branches;
  m->lp = lp;
  m->c_F_per_m3 = vsc_config_permittivity_F_per_m(cfg) / (h0 * h0);
  m->w = cfg->electrode_thickness_m * lp * lp / h0;
  m->load_Pa = sigma_p / lp;
  m->alpha = cfg->equilibrium;
  m->gamma = cfg->electrode;
  m->mu_ref_Pa = vsc_spring_shear_modulus_Pa(&cfg->equilibrium);
  m->lam_max_alpha = vsc_spring_max_stretch(&cfg->equilibrium);
  m->lam_max_gamma = m->w > 0.0 ? lp * vsc_spring_max_stretch(&cfg->electrode) : INFINITY;
  m->nv = 0;
  for (int b = 0; b < m->nb; b++) {
    m->beta[b] = cfg->branch[b].spring;
    m->beta_max[b] = vsc_spring_max_stretch(&cfg->branch[b].spring);
    m->eta_Pa_s[b] = vsc_branch_viscosity_Pa_s(&cfg->branch[b]);
    m->mu_ref_Pa += vsc_spring_shear_modulus_Pa(&cfg->branch[b].spring);
    m->off[b] = m->nv;
    m->fl[b] = cfg->branch[b].kind == VSC_BRANCH_FINITE_LINEAR;
    if (m->fl[b]) {
      vsc_fl_init(&m->flb[b], &cfg->branch[b], lp);
      m->beta_max[b] = INFINITY; /* no lock */
    }
    m->nv += m->fl[b] ? VSC_FL_STATES_HOMOG : 1;
  }
}

void vsc_homog_rest(const vsc_homog *m, double *xi) {
  for (int b = 0; b < m->nb; b++) {
    if (m->fl[b]) {
      vsc_fl_rest(xi + m->off[b], VSC_FL_STATES_HOMOG);
    } else {
      xi[m->off[b]] = m->lp;
    }
  }
}

int vsc_homog_at_rest(const vsc_homog *m, const double *xi) {
  double rest[VSC_HOMOG_MAX_VISCOUS];
  vsc_homog_rest(m, rest);
  for (int k = 0; k < m->nv; k++) {
    if (xi[k] != rest[k]) {
      return 0;
    }
  }
  return 1;
}

double vsc_homog_lambda_limit(const vsc_homog *m, const double *xi) {
  double lim = fmin(m->lam_max_alpha, m->lam_max_gamma);
  for (int b = 0; b < m->nb; b++) {
    if (!m->fl[b]) {
      lim = fmin(lim, xi[m->off[b]] * m->beta_max[b]);
    }
  }
  return lim;
}

int vsc_homog_A(const vsc_homog *m, double lam, const double *xi, double *A, double *A1, double *A2) {
  double s = 0.0;
  double s1 = 0.0;
  double s2 = 0.0;
  const double il = 1.0 / lam; /* every spring's 1/stretch from it (vsc_spring_eval_inv) */
  if (vsc_spring_eval_inv(&m->alpha, lam, il, &s, &s1, A2 ? &s2 : NULL) != 0) {
    return -1;
  }
  double a0 = s - m->load_Pa * lam;
  double a1 = s1 - m->load_Pa;
  double a2 = s2;
  for (int b = 0; b < m->nb; b++) {
    const double *x = xi + m->off[b];
    if (m->fl[b]) {
      if (vsc_fl_stress(&m->flb[b], lam, x, &s, &s1, &s2, NULL) != 0) {
        return -1;
      }
      a0 += s;
      a1 += s1;
      a2 += s2;
      continue;
    }
    const double inv = 1.0 / x[0];
    if (vsc_spring_eval_inv(&m->beta[b], lam * inv, x[0] * il, &s, &s1, A2 ? &s2 : NULL) != 0) {
      return -1;
    }
    a0 += s;
    a1 += s1 * inv;
    a2 += s2 * inv * inv;
  }
  if (m->w > 0.0) {
    const double inv = 1.0 / m->lp;
    if (vsc_spring_eval_inv(&m->gamma, lam * inv, m->lp * il, &s, &s1, A2 ? &s2 : NULL) != 0) {
      return -1;
    }
    a0 += m->w * s;
    a1 += m->w * s1 * inv;
    a2 += m->w * s2 * inv * inv;
  }
  *A = a0;
  if (A1) {
    *A1 = a1;
  }
  if (A2) {
    *A2 = a2;
  }
  return 0;
}

/* A finite-linear branch's two states in vsc_homog_dashpots(). */
static int fl_dashpots(const vsc_fl *f, double lam, const double *z, double *rate, double *dF_dlam, double *dF_dxi,
                       double *dR_dxi) {
  double s = 0.0;
  double ds_dz[2];
  if (vsc_fl_stress(f, lam, z, &s, NULL, NULL, ds_dz) != 0) {
    return -1;
  }
  vsc_fl_rates(f, lam, z, rate, dF_dlam);
  for (int i = 0; i < VSC_FL_STATES_HOMOG; i++) {
    if (dF_dxi) {
      dF_dxi[i] = -f->inv_tau;
    }
    if (dR_dxi) {
      dR_dxi[i] = ds_dz[i];
    }
  }
  return 0;
}

int vsc_homog_dashpots(const vsc_homog *m, double lam, const double *xi, double *rate, double *dF_dlam, double *dF_dxi,
                       double *dR_dxi) {
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      if (fl_dashpots(&m->flb[b], lam, xi + k, rate + k, dF_dlam ? dF_dlam + k : NULL, dF_dxi ? dF_dxi + k : NULL,
                      dR_dxi ? dR_dxi + k : NULL) != 0) {
        return -1;
      }
      continue;
    }
    const double a = lam / xi[k];
    double s = 0.0;
    double s1 = 0.0;
    if (vsc_spring_eval(&m->beta[b], a, &s, &s1, NULL) != 0) {
      return -1;
    }
    const double inv_eta = 1.0 / m->eta_Pa_s[b];
    rate[k] = xi[k] * s * inv_eta;
    if (dF_dlam) {
      dF_dlam[k] = s1 * inv_eta;
    }
    if (dF_dxi) {
      dF_dxi[k] = (s - s1 * a) * inv_eta;
    }
    if (dR_dxi) {
      dR_dxi[k] = -s1 * a / xi[k];
    }
  }
  return 0;
}

double vsc_homog_add_branch_energy(const vsc_homog *m, double lam, const double *xi, double f) {
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    f += m->fl[b] ? vsc_fl_energy(&m->flb[b], lam, xi + k) : vsc_spring_energy(&m->beta[b], lam / xi[k]);
  }
  return f;
}

double vsc_homog_strain(const vsc_homog *m, double lam) {
  const double r = lam / m->lp;
  return r * r - 1.0;
}

int vsc_homog_xi_columns(const vsc_homog *m, const double *xi, double *row) {
  int j = 0;
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      vsc_fl_viscous_stretches(&m->flb[b], xi + k, VSC_FL_STATES_HOMOG, row + j);
      j += VSC_FL_STATES_HOMOG;
    } else {
      row[j++] = xi[k];
    }
  }
  return j;
}

int vsc_homog_xi_from_columns(const vsc_homog *m, const double *row, double *xi) {
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      vsc_fl_states_from_stretches(&m->flb[b], row + k, VSC_FL_STATES_HOMOG, xi + k);
    } else {
      xi[k] = row[k];
    }
  }
  return m->nv;
}

double vsc_homog_free_energy(const vsc_homog *m, double lam, const double *xi, double film_V) {
  double f = vsc_homog_add_branch_energy(m, lam, xi, vsc_spring_energy(&m->alpha, lam));
  if (m->w > 0.0) {
    f += m->w * vsc_spring_energy(&m->gamma, lam / m->lp);
  }
  const double l2 = lam * lam;
  return f + 0.5 * m->c_F_per_m3 * film_V * film_V * l2 * l2;
}
