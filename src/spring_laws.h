/* The spring laws by family, behind the dispatch of spring.h (spring.c).
 * Same conventions as spring.h: equibiaxial stretch a, principal in-plane
 * stretches (b1, b2), incompressible; -1 outside the admissible range. */
#ifndef VSC_SPRING_LAWS_H
#define VSC_SPRING_LAWS_H

#include <math.h>

#include "viscodea/viscodea.h"

/* 1 when a parameter value is given: neither NaN (a configuration's unset
 * key) nor 0 (a zero-initialised struct's). */
static inline int vsc_spring_given(double v) { return !isnan(v) && v != 0.0; }

/* Number of Ogden terms: the leading p with a mu_p or alpha_p given
 * (spring_ogden.c). */
int vsc_spring_ogden_terms(const vsc_spring *s);

/* Gent and neo-Hookean (spring_gent.c): the seed's laws. */

/* The Gent family's equibiaxial stress at stretch a and its first two
 * derivatives (as vsc_spring_eval), from a and ia = 1/a, which a caller
 * evaluating several springs shares between them: one division, the
 * denominator's. With N = a^2 - a^-4 and E = J - (2 a^2 + a^-4 - 3)
 * (J times Gent's denominator D), sigma = mu J f, f = N / E, and from
 * f E = N: f' = (N' - f E') / E, f'' = (N'' - 2 f' E' - f E'') / E
 * (mu J / E evaluated as mu (J / E)).
 * Gent with J = +inf is neo-Hookean (sigma = mu N). Returns -1 at and
 * past the Gent limit (outputs untouched); d1/d2 may be NULL. */
static inline int vsc_gent_stress(const vsc_spring *s, double a, double ia, double *sigma_Pa, double *d1_Pa,
                                  double *d2_Pa) {
  const double a2 = a * a;
  const double ia2 = ia * ia;
  const double am4 = ia2 * ia2;
  const double am5 = am4 * ia;
  const double n0 = a2 - am4;
  const double n1 = 2.0 * a + 4.0 * am5;
  if (s->model == VSC_SPRING_NEO_HOOKEAN || isinf(s->jlim)) {
    *sigma_Pa = s->mu_Pa * n0;
    if (d1_Pa) {
      *d1_Pa = s->mu_Pa * n1;
    }
    if (d2_Pa) {
      *d2_Pa = s->mu_Pa * (2.0 - 20.0 * am4 * ia2);
    }
    return 0;
  }
  const double e0 = s->jlim - (2.0 * a2 + am4 - 3.0);
  if (!(e0 > 0.0)) {
    return -1;
  }
  const double ie = 1.0 / e0;
  const double jd = s->jlim * ie; /* J / E = 1 / D: mu J alone could overflow for a huge J */
  const double e1 = 4.0 * (am5 - a);
  const double f = n0 * ie;
  const double q1 = n1 - f * e1; /* f' = q1 / E */
  *sigma_Pa = s->mu_Pa * n0 * jd;
  if (d1_Pa) {
    *d1_Pa = s->mu_Pa * q1 * jd;
  }
  if (d2_Pa) {
    const double am6 = am4 * ia2;
    *d2_Pa = s->mu_Pa * ((2.0 - 20.0 * am6) - 2.0 * q1 * ie * e1 + f * (4.0 + 20.0 * am6)) * jd;
  }
  return 0;
}

int vsc_gent_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa);
double vsc_gent_energy(const vsc_spring *s, double a);
int vsc_gent_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow);
int vsc_gent_energy2(const vsc_spring *s, double b1, double b2, double *w);

/* Largest equibiaxial stretch with 2 a^2 + a^-4 - 3 < j (the limit of a
 * law of I1 that locks at I1 - 3 = j), by bisection. */
double vsc_i1_limit_stretch(double j);

/* Mooney-Rivlin, Yeoh and Arruda-Boyce (spring_invariant.c):
 * W = F(I1) + c01 (I2 - 3). */
int vsc_inv_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa);
double vsc_inv_energy(const vsc_spring *s, double a);
int vsc_inv_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow);
int vsc_inv_energy2(const vsc_spring *s, double b1, double b2, double *w);
/* Arruda-Boyce: the lock as an extension limit of I1 - 3, 3 (lambda_L^2 - 1). */
double vsc_ab_jlock(const vsc_spring *s);

/* Ogden (spring_ogden.c). */
int vsc_ogden_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa);
double vsc_ogden_energy(const vsc_spring *s, double a);
int vsc_ogden_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow);
int vsc_ogden_energy2(const vsc_spring *s, double b1, double b2, double *w);

#endif
