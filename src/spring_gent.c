/* Gent and neo-Hookean springs, the seed's laws:
 *   W = -(mu J/2) ln(1 - (I1 - 3)/J),   neo-Hookean W = (mu/2)(I1 - 3).
 * The equibiaxial stress is vsc_gent_stress (spring_laws.h), inline for
 * the model's right-hand sides. */
#include <math.h>

#include "spring_laws.h"

int vsc_gent_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa) {
  return vsc_gent_stress(s, a, 1.0 / a, sigma_Pa, d1_Pa, d2_Pa);
}

double vsc_i1_limit_stretch(double j) {
  /* 2 a^2 + a^-4 - 3 - J is increasing for a > 1: bisect on [1, amax]. */
  double lo = 1.0;
  double hi = sqrt((j + 3.0) / 2.0) + 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    const double m2 = mid * mid;
    if (2.0 * m2 + 1.0 / (m2 * m2) - 3.0 < j) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

double vsc_gent_energy(const vsc_spring *s, double a) {
  const double a2 = a * a;
  const double i1m3 = 2.0 * a2 + 1.0 / (a2 * a2) - 3.0;
  if (s->model == VSC_SPRING_NEO_HOOKEAN) {
    return 0.5 * s->mu_Pa * i1m3;
  }
  return -0.5 * s->mu_Pa * s->jlim * log1p(-i1m3 / s->jlim);
}

/* W_1 = mu (b1 - b1^-3 b2^-2) / D,   D = 1 - (I - 3)/J,
 * W_ij = (mu/2) (I_ij / D + I_i I_j / (J D^2)),
 * 2 t_i - t_j - t_3 = (mu/D) (2 b_i^2 - b_j^2 - b_3^2). */
int vsc_gent_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow) {
  const double q1 = 1.0 / (b1 * b1);
  const double q2 = 1.0 / (b2 * b2);
  const double b3sq = q1 * q2; /* b3^2 */
  const double i1 = 2.0 * b1 - 2.0 * b3sq / b1;
  const double i2 = 2.0 * b2 - 2.0 * b3sq / b2;
  double id = 1.0;
  double ij = 0.0;
  if (s->model == VSC_SPRING_GENT) {
    const double d = 1.0 - (b1 * b1 + b2 * b2 + b3sq - 3.0) / s->jlim;
    if (!(d > 0.0)) {
      return -1;
    }
    id = 1.0 / d;
    ij = id * id / s->jlim;
  }
  const double hm = 0.5 * s->mu_Pa;
  w1[0] = hm * i1 * id;
  w1[1] = hm * i2 * id;
  if (w2) {
    const double i11 = 2.0 + 6.0 * b3sq * q1;
    const double i22 = 2.0 + 6.0 * b3sq * q2;
    const double i12 = 4.0 * b3sq / (b1 * b2);
    w2[0] = hm * (i11 * id + i1 * i1 * ij);
    w2[1] = hm * (i12 * id + i1 * i2 * ij);
    w2[2] = hm * (i22 * id + i2 * i2 * ij);
  }
  if (flow) {
    const double b1s = b1 * b1;
    const double b2s = b2 * b2;
    const double b3s = 1.0 / (b1s * b2s);
    flow[0] = s->mu_Pa * id;
    flow[1] = 2.0 * b1s - b2s - b3s;
    flow[2] = 2.0 * b2s - b1s - b3s;
  }
  return 0;
}

int vsc_gent_energy2(const vsc_spring *s, double b1, double b2, double *w) {
  const double i1 = b1 * b1 + b2 * b2 + 1.0 / (b1 * b1 * b2 * b2);
  if (s->model != VSC_SPRING_GENT) {
    *w = 0.5 * s->mu_Pa * (i1 - 3.0);
    return 0;
  }
  const double d = 1.0 - (i1 - 3.0) / s->jlim;
  if (!(d > 0.0)) {
    return -1;
  }
  *w = -0.5 * s->mu_Pa * s->jlim * log(d);
  return 0;
}
