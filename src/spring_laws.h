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
