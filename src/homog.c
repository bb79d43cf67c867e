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
  for (int b = 0; b < m->nb; b++) {
    m->beta[b] = cfg->branch[b].spring;
    m->beta_max[b] = vsc_spring_max_stretch(&cfg->branch[b].spring);
    m->eta_Pa_s[b] = vsc_branch_viscosity_Pa_s(&cfg->branch[b]);
    m->mu_ref_Pa += vsc_spring_shear_modulus_Pa(&cfg->branch[b].spring);
  }
}

double vsc_homog_lambda_limit(const vsc_homog *m, const double *xi) {
  double lim = fmin(m->lam_max_alpha, m->lam_max_gamma);
  for (int b = 0; b < m->nb; b++) {
    lim = fmin(lim, xi[b] * m->beta_max[b]);
  }
  return lim;
}

int vsc_homog_A(const vsc_homog *m, double lam, const double *xi, double *A,
                double *A1, double *A2) {
  double s = 0.0;
  double s1 = 0.0;
  double s2 = 0.0;
  if (vsc_spring_eval(&m->alpha, lam, &s, &s1, A2 ? &s2 : NULL) != 0) {
    return -1;
  }
  double a0 = s - m->load_Pa * lam;
  double a1 = s1 - m->load_Pa;
  double a2 = s2;
  for (int b = 0; b < m->nb; b++) {
    const double inv = 1.0 / xi[b];
    if (vsc_spring_eval(&m->beta[b], lam * inv, &s, &s1, A2 ? &s2 : NULL) != 0) {
      return -1;
    }
    a0 += s;
    a1 += s1 * inv;
    a2 += s2 * inv * inv;
  }
  if (m->w > 0.0) {
    const double inv = 1.0 / m->lp;
    if (vsc_spring_eval(&m->gamma, lam * inv, &s, &s1, A2 ? &s2 : NULL) != 0) {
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

int vsc_homog_dashpots(const vsc_homog *m, double lam, const double *xi,
                       double *rate, double *dF_dlam, double *dF_dxi,
                       double *dR_dxi) {
  for (int b = 0; b < m->nb; b++) {
    const double a = lam / xi[b];
    double s = 0.0;
    double s1 = 0.0;
    if (vsc_spring_eval(&m->beta[b], a, &s, &s1, NULL) != 0) {
      return -1;
    }
    const double inv_eta = 1.0 / m->eta_Pa_s[b];
    rate[b] = xi[b] * s * inv_eta;
    if (dF_dlam) {
      dF_dlam[b] = s1 * inv_eta;
    }
    if (dF_dxi) {
      dF_dxi[b] = (s - s1 * a) * inv_eta;
    }
    if (dR_dxi) {
      dR_dxi[b] = -s1 * a / xi[b];
    }
  }
  return 0;
}

double vsc_homog_strain(const vsc_homog *m, double lam) {
  const double r = lam / m->lp;
  return r * r - 1.0;
}

double vsc_homog_free_energy(const vsc_homog *m, double lam, const double *xi, double film_V) {
  double f = vsc_spring_energy(&m->alpha, lam);
  for (int b = 0; b < m->nb; b++) {
    f += vsc_spring_energy(&m->beta[b], lam / xi[b]);
  }
  if (m->w > 0.0) {
    f += m->w * vsc_spring_energy(&m->gamma, lam / m->lp);
  }
  const double l2 = lam * lam;
  return f + 0.5 * m->c_F_per_m3 * film_V * film_V * l2 * l2;
}

double vsc_homog_dissipation(const vsc_homog *m, const double *xi, const double *rate) {
  double d = 0.0;
  for (int b = 0; b < m->nb; b++) {
    const double sigma = rate[b] * m->eta_Pa_s[b] / xi[b];
    d += 2.0 * sigma * sigma / m->eta_Pa_s[b];
  }
  return d;
}
