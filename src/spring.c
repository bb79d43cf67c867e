/* Springs: dispatch to the laws (spring_gent.c, spring_invariant.c,
 * spring_ogden.c), initial shear moduli and the branches' viscosities. */
#include "spring.h"

#include <math.h>

#include "spring_laws.h"

static int is_gent_family(const vsc_spring *s) {
  return s->model == VSC_SPRING_GENT || s->model == VSC_SPRING_NEO_HOOKEAN;
}

int vsc_spring_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa) {
  if (!(a > 0.0)) {
    return -1;
  }
  if (is_gent_family(s)) {
    return vsc_gent_eval(s, a, sigma_Pa, d1_Pa, d2_Pa);
  }
  if (s->model == VSC_SPRING_OGDEN) {
    return vsc_ogden_eval(s, a, sigma_Pa, d1_Pa, d2_Pa);
  }
  return vsc_inv_eval(s, a, sigma_Pa, d1_Pa, d2_Pa);
}

double vsc_spring_stress(const vsc_spring *spring, double a) {
  double sigma = NAN;
  if (spring == NULL || vsc_spring_eval(spring, a, &sigma, NULL, NULL) != 0) {
    return NAN;
  }
  return sigma;
}

double vsc_spring_max_stretch(const vsc_spring *s) {
  switch (s->model) {
  case VSC_SPRING_GENT:
    return vsc_i1_limit_stretch(s->jlim);
  case VSC_SPRING_ARRUDA_BOYCE:
    return vsc_i1_limit_stretch(vsc_ab_jlock(s));
  default:
    return INFINITY;
  }
}

double vsc_spring_lock_left(const vsc_spring *s, double i1, double i1_rest) {
  double j = INFINITY;
  if (s->model == VSC_SPRING_GENT) {
    j = s->jlim;
  } else if (s->model == VSC_SPRING_ARRUDA_BOYCE) {
    j = vsc_ab_jlock(s);
  }
  if (!isfinite(j)) {
    return INFINITY;
  }
  return (j - (i1 - 3.0)) / (j - (i1_rest - 3.0));
}

double vsc_spring_energy(const vsc_spring *s, double a) {
  if (!(a > 0.0)) {
    return NAN;
  }
  if (is_gent_family(s)) {
    return vsc_gent_energy(s, a);
  }
  if (s->model == VSC_SPRING_OGDEN) {
    return vsc_ogden_energy(s, a);
  }
  return vsc_inv_energy(s, a);
}

int vsc_spring_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow) {
  if (!(b1 > 0.0) || !(b2 > 0.0)) {
    return -1;
  }
  if (is_gent_family(s)) {
    return vsc_gent_eval2(s, b1, b2, w1, w2, flow);
  }
  if (s->model == VSC_SPRING_OGDEN) {
    return vsc_ogden_eval2(s, b1, b2, w1, w2, flow);
  }
  return vsc_inv_eval2(s, b1, b2, w1, w2, flow);
}

int vsc_spring_energy2(const vsc_spring *s, double b1, double b2, double *w_J_per_m3) {
  if (!(b1 > 0.0) || !(b2 > 0.0)) {
    return -1;
  }
  if (is_gent_family(s)) {
    return vsc_gent_energy2(s, b1, b2, w_J_per_m3);
  }
  if (s->model == VSC_SPRING_OGDEN) {
    return vsc_ogden_energy2(s, b1, b2, w_J_per_m3);
  }
  return vsc_inv_energy2(s, b1, b2, w_J_per_m3);
}

double vsc_spring_shear_modulus_Pa(const vsc_spring *s) {
  if (s == NULL) {
    return NAN;
  }
  switch (s->model) {
  case VSC_SPRING_GENT:
  case VSC_SPRING_NEO_HOOKEAN:
    return s->mu_Pa;
  case VSC_SPRING_MOONEY_RIVLIN:
    return 2.0 * (s->c10_Pa + s->c01_Pa);
  case VSC_SPRING_YEOH:
    return 2.0 * s->c10_Pa;
  case VSC_SPRING_OGDEN: {
    double g = 0.0;
    const int n = vsc_spring_ogden_terms(s);
    for (int p = 0; p < n; p++) {
      g += s->ogden_mu_Pa[p];
    }
    return g;
  }
  case VSC_SPRING_ARRUDA_BOYCE: {
    /* 2 dW/dI1 at I1 = 3: mu/3 + 2 mu lambda_L^2 / (3 (lambda_L^2 - 1)) */
    const double l2 = s->lambda_lock * s->lambda_lock;
    return s->mu_Pa * (3.0 * l2 - 1.0) / (3.0 * (l2 - 1.0));
  }
  }
  return NAN;
}

double vsc_branch_viscosity_Pa_s(const vsc_branch *b) {
  if (b == NULL || b->kind == VSC_BRANCH_FINITE_LINEAR) {
    return NAN; /* no dashpot */
  }
  if (vsc_spring_given(b->viscosity_Pa_s)) {
    return b->viscosity_Pa_s;
  }
  return b->tau_s * vsc_spring_shear_modulus_Pa(&b->spring);
}

double vsc_branch_tau_s(const vsc_branch *b) {
  if (b == NULL) {
    return NAN;
  }
  if (vsc_spring_given(b->tau_s)) {
    return b->tau_s;
  }
  return b->viscosity_Pa_s / vsc_spring_shear_modulus_Pa(&b->spring);
}
