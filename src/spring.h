/* Hyperelastic springs: every law's energy and stresses, under equibiaxial
 * stretch (the homogeneous model) and under a general in-plane stretch
 * (the circular model), all incompressible. Physics only; the laws, their
 * energies and the derivations are in docs/model.md, "Spring laws".
 *
 * Laws of the invariants (gent, neo-hookean, mooney-rivlin, yeoh,
 * arruda-boyce) are W = F(I1) + c01 (I2 - 3); ogden is a sum over the
 * principal stretches. Every derivative here is analytic. */
#ifndef VSC_SPRING_H
#define VSC_SPRING_H

#include "spring_laws.h" /* vsc_spring_given(), vsc_spring_ogden_terms() */
#include "viscodea/viscodea.h"

/* Equibiaxial Cauchy stress of a spring at in-plane stretch a and its first
 * two derivatives with respect to a, from the equibiaxial energy w(a):
 *   sigma(a) = (a/2) w'(a)                                           (Pa)
 * (Gent: mu (a^2 - a^-4) / (1 - (2 a^2 + a^-4 - 3) / J)).
 * Returns 0 inside the admissible range, -1 outside (a <= 0, at/after the
 * Gent limit or the Arruda-Boyce lock, or a stress that overflows); the
 * outputs are then untouched. d1/d2 may be NULL. */
int vsc_spring_eval(const vsc_spring *s, double a, double *sigma_Pa, double *d1_Pa, double *d2_Pa);

/* vsc_spring_eval with ia = 1/a given (a caller evaluating several springs
 * at related stretches shares one division between them): the Gent family
 * inline (vsc_gent_stress), the other laws through vsc_spring_eval. */
static inline int vsc_spring_eval_inv(const vsc_spring *s, double a, double ia, double *sigma_Pa, double *d1_Pa,
                                      double *d2_Pa) {
  if (!(a > 0.0)) {
    return -1;
  }
  if (s->model == VSC_SPRING_GENT || s->model == VSC_SPRING_NEO_HOOKEAN) {
    return vsc_gent_stress(s, a, ia, sigma_Pa, d1_Pa, d2_Pa);
  }
  return vsc_spring_eval(s, a, sigma_Pa, d1_Pa, d2_Pa);
}

/* Largest admissible equibiaxial stretch of the spring: the root of
 * 2 a^2 + a^-4 - 3 = J above 1 for Gent, of 2 a^2 + a^-4 = 3 lambda_L^2
 * for Arruda-Boyce; +inf for the laws without a lock. */
double vsc_spring_max_stretch(const vsc_spring *s);

/* The strain-stiffening limit (docs/model.md, "The strain-stiffening
 * limit"). A spring that locks (Gent: I1 - 3 < J = jlim; Arruda-Boyce:
 * I1 - 3 < J = 3 (lambda_L^2 - 1)) has the extensibility J - (I1 - 3)
 * left; this returns the part of what it has at rest that is left,
 *   (J - (i1 - 3)) / (J - (i1_rest - 3)),
 * 1 at rest, 0 at the lock (negative beyond it); +inf for the laws without
 * a lock. i1_rest is the spring's invariant in the rest state (the
 * equilibrium spring at the prestretch, 2 lp^2 + lp^-4; a branch or the
 * electrode spring unstretched, 3). */
double vsc_spring_lock_left(const vsc_spring *s, double i1, double i1_rest);

/* Below this lock_left a state is at the strain-stiffening limit: a
 * failure of the model (VSC_ELIMIT), never a result. */
#define VSC_LOCK_LEFT_MIN 1e-3

/* Strain energy per unit reference volume at equibiaxial stretch a, J/m^3,
 * w(a) = W(a, a, a^-2) (Gent: -(mu J / 2) ln(1 - (2 a^2 + a^-4 - 3)/J)).
 * NaN outside the admissible range. */
double vsc_spring_energy(const vsc_spring *s, double a);

/* The incompressible 2-D energy W(b1, b2) = W(b1, b2, 1/(b1 b2)) of the
 * principal in-plane stretches and its derivatives:
 *   w1[2] = (W_1, W_2)              (Pa: nominal stresses)
 *   w2[3] = (W_11, W_12, W_22)      (Pa; may be NULL)
 *   flow[3] = (phi, P_1, P_2)       (may be NULL), the spring's deviatoric
 *     principal Cauchy stresses: 2 t_i - t_j - t_3 = phi P_i (i, j = 1, 2,
 *     j != i), t_k = b_k dW/db_k of the unconstrained energy (the Cauchy
 *     stress up to the pressure). phi = 2 dW/dI1 (Pa) for the laws of the
 *     invariants, so that P_i = 2 b_i^2 - b_j^2 - b_3^2 when W_2 = 0; phi
 *     = the initial shear modulus for ogden. The 2-D dashpot law reads
 *     (dxi_i/dt)/xi_i = phi P_i / eta. Note 2 t_i - t_j - t_3
 *     = 2 b_i W_i - b_j W_j.
 * Returns 0, or -1 outside the admissible range (outputs then undefined). */
int vsc_spring_eval2(const vsc_spring *s, double b1, double b2, double *w1, double *w2, double *flow);

/* The 2-D energy W(b1, b2), J/m^3; -1 outside the admissible range. */
int vsc_spring_energy2(const vsc_spring *s, double b1, double b2, double *w_J_per_m3);

#endif
