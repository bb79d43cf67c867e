/* Springs whose energy is a function of the invariants,
 *   W = F(I1) + c01 (I2 - 3),
 * other than Gent and neo-Hookean (spring_gent.c):
 *   mooney-rivlin  F = c10 (I1 - 3)                     (and c01)
 *   yeoh           F = c10 x + c20 x^2 + c30 x^3,        x = I1 - 3
 *   arruda-boyce   F = (mu/6) x - mu lambda_L^2 ln(1 - x / (3 (lambda_L^2 - 1))),
 * the last being the energy whose Cauchy stress is Cohen's Pade form
 * mu zeta dev B (docs/model.md derives it): 2 F' = mu zeta.
 *
 * Equibiaxial stretch a (b = (a, a, a^-2)): I1 = 2 a^2 + a^-4,
 * I2 = a^4 + 2 a^-2, and sigma = (a/2) dw/da = 2 N (F' + c01 a^2) with
 * N = a^2 - a^-4. */
#include <math.h>

#include "spring_laws.h"

static double or_zero(double v) { return isnan(v) ? 0.0 : v; }

double vsc_ab_jlock(const vsc_spring *s) { return 3.0 * (s->lambda_lock * s->lambda_lock - 1.0); }

/* F and its first three derivatives at x = I1 - 3 (f[0] = F, f[k] = d^k F /
 * dI1^k), and the coefficient of I2 - 3. -1 outside the admissible range
 * (Arruda-Boyce at or beyond its lock). */
static int law(const vsc_spring *s, double x, double *f, double *c01) {
  *c01 = 0.0;
  switch (s->model) {
  case VSC_SPRING_MOONEY_RIVLIN:
    f[0] = s->c10_Pa * x;
    f[1] = s->c10_Pa;
    f[2] = 0.0;
    f[3] = 0.0;
    *c01 = s->c01_Pa;
    return 0;
  case VSC_SPRING_YEOH: {
    const double c10 = s->c10_Pa;
    const double c20 = or_zero(s->c20_Pa);
    const double c30 = or_zero(s->c30_Pa);
    f[0] = x * (c10 + x * (c20 + x * c30));
    f[1] = c10 + x * (2.0 * c20 + 3.0 * c30 * x);
    f[2] = 2.0 * c20 + 6.0 * c30 * x;
    f[3] = 6.0 * c30;
    return 0;
  }
  case VSC_SPRING_ARRUDA_BOYCE: {
    /* u = 3 lambda_L^2 - I1 > 0: z = lambda_bar / lambda_L < 1. */
    const double j = vsc_ab_jlock(s);
    const double u = j - x;
    if (!(u > 0.0)) {
      return -1;
    }
    const double k = s->mu_Pa * s->lambda_lock * s->lambda_lock;
    const double iu = 1.0 / u;
    f[0] = s->mu_Pa * x / 6.0 - k * log1p(-x / j);
    f[1] = s->mu_Pa / 6.0 + k * iu;
    f[2] = k * iu * iu;
    f[3] = 2.0 * k * iu * iu * iu;
    return 0;
  }
  default:
    return -1;
  }
}

int vsc_inv_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa) {
  const double a2 = a * a;
  const double am4 = 1.0 / (a2 * a2);
  const double am5 = am4 / a;
  const double am6 = am4 / a2;
  double f[4];
  double c01;
  if (law(s, 2.0 * a2 + am4 - 3.0, f, &c01) != 0) {
    return -1;
  }
  /* N = a^2 - a^-4 and dI1/da, d2I1/da2 */
  const double n0 = a2 - am4;
  const double n1 = 2.0 * a + 4.0 * am5;
  const double n2 = 2.0 - 20.0 * am6;
  const double i1 = 4.0 * a - 4.0 * am5;
  const double i2 = 4.0 + 20.0 * am6;
  /* g = F'(I1(a)) + c01 a^2, sigma = 2 N g */
  const double g0 = f[1] + c01 * a2;
  const double g1 = f[2] * i1 + 2.0 * c01 * a;
  const double g2 = f[3] * i1 * i1 + f[2] * i2 + 2.0 * c01;
  const double sigma = 2.0 * n0 * g0;
  const double d1 = 2.0 * (n1 * g0 + n0 * g1);
  const double d2 = 2.0 * (n2 * g0 + 2.0 * n1 * g1 + n0 * g2);
  if (!isfinite(sigma) || !isfinite(d1) || !isfinite(d2)) {
    return -1;
  }
  *sigma_Pa = sigma;
  if (d1_Pa) {
    *d1_Pa = d1;
  }
  if (d2_Pa) {
    *d2_Pa = d2;
  }
  return 0;
}

double vsc_inv_energy(const vsc_spring *s, double a) {
  const double a2 = a * a;
  double f[4];
  double c01;
  if (law(s, 2.0 * a2 + 1.0 / (a2 * a2) - 3.0, f, &c01) != 0) {
    return NAN;
  }
  return f[0] + c01 * (a2 * a2 + 2.0 / a2 - 3.0);
}

/* I1 = b1^2 + b2^2 + b3^2, I2 = b1^-2 + b2^-2 + b3^-2 with b3 = 1/(b1 b2):
 *   W_i = F' I1_i + c01 I2_i,   W_ij = F' I1_ij + F'' I1_i I1_j + c01 I2_ij,
 *   t_k = 2 F' b_k^2 - 2 c01 b_k^-2. */
int vsc_inv_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow) {
  const double q1 = 1.0 / (b1 * b1);
  const double q2 = 1.0 / (b2 * b2);
  const double b3s = q1 * q2; /* b3^2 */
  double f[4];
  double c01;
  if (law(s, b1 * b1 + b2 * b2 + b3s - 3.0, f, &c01) != 0) {
    return -1;
  }
  const double p1 = 2.0 * b1 - 2.0 * b3s / b1; /* dI1/db1 */
  const double p2 = 2.0 * b2 - 2.0 * b3s / b2;
  const double r1 = 2.0 * b1 * b2 * b2 - 2.0 * q1 / b1; /* dI2/db1 */
  const double r2 = 2.0 * b1 * b1 * b2 - 2.0 * q2 / b2;
  w1[0] = f[1] * p1 + c01 * r1;
  w1[1] = f[1] * p2 + c01 * r2;
  int ok = isfinite(w1[0]) && isfinite(w1[1]);
  if (w2) {
    const double p11 = 2.0 + 6.0 * b3s * q1;
    const double p22 = 2.0 + 6.0 * b3s * q2;
    const double p12 = 4.0 * b3s / (b1 * b2);
    const double r11 = 6.0 * q1 * q1 + 2.0 * b2 * b2;
    const double r22 = 6.0 * q2 * q2 + 2.0 * b1 * b1;
    const double r12 = 4.0 * b1 * b2;
    w2[0] = f[1] * p11 + f[2] * p1 * p1 + c01 * r11;
    w2[1] = f[1] * p12 + f[2] * p1 * p2 + c01 * r12;
    w2[2] = f[1] * p22 + f[2] * p2 * p2 + c01 * r22;
    ok = ok && isfinite(w2[0]) && isfinite(w2[1]) && isfinite(w2[2]);
  }
  if (flow) {
    /* phi = 2 F' (> 0 for every admissible parameter set) */
    const double b1s = b1 * b1;
    const double b2s = b2 * b2;
    const double ratio = c01 / f[1];
    flow[0] = 2.0 * f[1];
    flow[1] = (2.0 * b1s - b2s - b3s) - ratio * (2.0 * q1 - q2 - 1.0 / b3s);
    flow[2] = (2.0 * b2s - b1s - b3s) - ratio * (2.0 * q2 - q1 - 1.0 / b3s);
    ok = ok && isfinite(flow[0]) && isfinite(flow[1]) && isfinite(flow[2]);
  }
  return ok ? 0 : -1;
}

int vsc_inv_energy2(const vsc_spring *s, double b1, double b2, double *w) {
  const double q1 = 1.0 / (b1 * b1);
  const double q2 = 1.0 / (b2 * b2);
  double f[4];
  double c01;
  if (law(s, b1 * b1 + b2 * b2 + q1 * q2 - 3.0, f, &c01) != 0) {
    return -1;
  }
  *w = f[0] + c01 * (q1 + q2 + b1 * b1 * b2 * b2 - 3.0);
  return isfinite(*w) ? 0 : -1;
}
