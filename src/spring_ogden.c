/* Ogden springs, in the form of Abaqus and COMSOL:
 *   W = sum_p (2 mu_p / alpha_p^2) (lambda1^alpha_p + lambda2^alpha_p + lambda3^alpha_p - 3),
 * initial shear modulus sum_p mu_p. Powers are written lambda^alpha =
 * 1 + expm1(alpha ln lambda), so that the stresses and the energy keep
 * their relative accuracy near the reference state.
 *
 * Equibiaxial (a, a, a^-2):
 *   w = sum (2 mu/alpha^2)(2 a^alpha + a^-2alpha - 3),
 *   sigma = (a/2) w' = sum (2 mu/alpha)(a^alpha - a^-2alpha). */
#include <math.h>

#include "spring_laws.h"

int vsc_spring_ogden_terms(const vsc_spring *s) {
  int n = 0;
  while (n < VSC_OGDEN_MAX_TERMS && (vsc_spring_given(s->ogden_mu_Pa[n]) || vsc_spring_given(s->ogden_alpha[n]))) {
    n++;
  }
  return n;
}

int vsc_ogden_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa) {
  const int n = vsc_spring_ogden_terms(s);
  const double la = log(a);
  double sigma = 0.0;
  double d1 = 0.0;
  double d2 = 0.0;
  for (int p = 0; p < n; p++) {
    const double mu = s->ogden_mu_Pa[p];
    const double al = s->ogden_alpha[p];
    const double e1 = expm1(al * la);        /* a^alpha - 1 */
    const double e2 = expm1(-2.0 * al * la); /* a^-2alpha - 1 */
    sigma += 2.0 * mu / al * (e1 - e2);
    d1 += 2.0 * mu * ((1.0 + e1) + 2.0 * (1.0 + e2));
    d2 += 2.0 * mu * ((al - 1.0) * (1.0 + e1) - 2.0 * (2.0 * al + 1.0) * (1.0 + e2));
  }
  d1 /= a;
  d2 /= a * a;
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

double vsc_ogden_energy(const vsc_spring *s, double a) {
  const int n = vsc_spring_ogden_terms(s);
  const double la = log(a);
  double w = 0.0;
  for (int p = 0; p < n; p++) {
    const double al = s->ogden_alpha[p];
    w += 2.0 * s->ogden_mu_Pa[p] / (al * al) * (2.0 * expm1(al * la) + expm1(-2.0 * al * la));
  }
  return isfinite(w) ? w : NAN;
}

/* With A_k = b_k^alpha (b3 = 1/(b1 b2)) and c = 2 mu/alpha, per term:
 *   W_1 = c (A1 - A3)/b1,   W_11 = c ((alpha - 1) A1 + (alpha + 1) A3)/b1^2,
 *   W_12 = 2 mu A3/(b1 b2),  t_k = c A_k. */
int vsc_ogden_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow) {
  const int n = vsc_spring_ogden_terms(s);
  const double l1 = log(b1);
  const double l2 = log(b2);
  const double l3 = -(l1 + l2);
  double g1 = 0.0;
  double g2 = 0.0;
  double h11 = 0.0;
  double h12 = 0.0;
  double h22 = 0.0;
  double dev1 = 0.0;
  double dev2 = 0.0;
  double g0 = 0.0;
  for (int p = 0; p < n; p++) {
    const double mu = s->ogden_mu_Pa[p];
    const double al = s->ogden_alpha[p];
    const double c = 2.0 * mu / al;
    const double e1 = expm1(al * l1);
    const double e2 = expm1(al * l2);
    const double e3 = expm1(al * l3);
    const double a3 = 1.0 + e3;
    g1 += c * (e1 - e3);
    g2 += c * (e2 - e3);
    h11 += c * ((al - 1.0) * (1.0 + e1) + (al + 1.0) * a3);
    h22 += c * ((al - 1.0) * (1.0 + e2) + (al + 1.0) * a3);
    h12 += 2.0 * mu * a3;
    dev1 += c * (2.0 * e1 - e2 - e3);
    dev2 += c * (2.0 * e2 - e1 - e3);
    g0 += mu;
  }
  w1[0] = g1 / b1;
  w1[1] = g2 / b2;
  int ok = isfinite(w1[0]) && isfinite(w1[1]);
  if (w2) {
    w2[0] = h11 / (b1 * b1);
    w2[1] = h12 / (b1 * b2);
    w2[2] = h22 / (b2 * b2);
    ok = ok && isfinite(w2[0]) && isfinite(w2[1]) && isfinite(w2[2]);
  }
  if (flow) {
    flow[0] = g0;
    flow[1] = dev1 / g0;
    flow[2] = dev2 / g0;
    ok = ok && isfinite(flow[1]) && isfinite(flow[2]);
  }
  return ok ? 0 : -1;
}

int vsc_ogden_energy2(const vsc_spring *s, double b1, double b2, double *w) {
  const int n = vsc_spring_ogden_terms(s);
  const double l1 = log(b1);
  const double l2 = log(b2);
  const double l3 = -(l1 + l2);
  double sum = 0.0;
  for (int p = 0; p < n; p++) {
    const double al = s->ogden_alpha[p];
    sum += 2.0 * s->ogden_mu_Pa[p] / (al * al) * (expm1(al * l1) + expm1(al * l2) + expm1(al * l3));
  }
  *w = sum;
  return isfinite(sum) ? 0 : -1;
}
