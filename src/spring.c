/* Gent and neo-Hookean springs under equibiaxial stretch. */
#include "spring.h"

#include <math.h>

int vsc_spring_eval(const vsc_spring *s, double a, double *sigma_Pa,
                    double *d1_Pa, double *d2_Pa) {
  if (!(a > 0.0)) {
    return -1;
  }
  const double a2 = a * a;
  const double am4 = 1.0 / (a2 * a2);
  const double am5 = am4 / a;
  const double am6 = am4 / a2;
  /* numerator N(a) = a^2 - a^-4 and its derivatives */
  const double n0 = a2 - am4;
  const double n1 = 2.0 * a + 4.0 * am5;
  const double n2 = 2.0 - 20.0 * am6;
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    *sigma_Pa = s->mu_Pa * n0;
    if (d1_Pa) {
      *d1_Pa = s->mu_Pa * n1;
    }
    if (d2_Pa) {
      *d2_Pa = s->mu_Pa * n2;
    }
    return 0;
  }
  /* denominator D(a) = 1 - (2 a^2 + a^-4 - 3)/J and its derivatives */
  const double inv_j = 1.0 / s->jlim;
  const double d0 = 1.0 - (2.0 * a2 + am4 - 3.0) * inv_j;
  if (!(d0 > 0.0)) {
    return -1;
  }
  const double d1 = -(4.0 * a - 4.0 * am5) * inv_j;
  const double d2 = -(4.0 + 20.0 * am6) * inv_j;
  const double inv_d = 1.0 / d0;
  const double q = (n1 * d0 - n0 * d1) * inv_d * inv_d; /* (N/D)' */
  *sigma_Pa = s->mu_Pa * n0 * inv_d;
  if (d1_Pa) {
    *d1_Pa = s->mu_Pa * q;
  }
  if (d2_Pa) {
    /* (N/D)'' = (N'' D - N D'') / D^2 - 2 D' (N/D)' / D */
    *d2_Pa = s->mu_Pa * ((n2 * d0 - n0 * d2) * inv_d * inv_d - 2.0 * d1 * q * inv_d);
  }
  return 0;
}

double vsc_spring_stress(const vsc_spring *spring, double a) {
  double sigma = NAN;
  if (spring == NULL || vsc_spring_eval(spring, a, &sigma, NULL, NULL) != 0) {
    return NAN;
  }
  return sigma;
}

double vsc_spring_max_stretch(const vsc_spring *s) {
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    return INFINITY;
  }
  /* 2 a^2 + a^-4 - 3 - J is increasing for a > 1: bisect on [1, amax]. */
  double lo = 1.0;
  double hi = sqrt((s->jlim + 3.0) / 2.0) + 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    const double m2 = mid * mid;
    if (2.0 * m2 + 1.0 / (m2 * m2) - 3.0 < s->jlim) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

double vsc_spring_energy(const vsc_spring *s, double a) {
  const double a2 = a * a;
  const double i1m3 = 2.0 * a2 + 1.0 / (a2 * a2) - 3.0;
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    return 0.5 * s->mu_Pa * i1m3;
  }
  return -0.5 * s->mu_Pa * s->jlim * log1p(-i1m3 / s->jlim);
}
