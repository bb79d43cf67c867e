/* The seed's homogeneous model: force balance (1') and dashpot law (2).
 *
 * Physics only: residuals, their derivatives and the dashpot rates. The
 * equilibrium solve that uses them lives in equilibrium.c.
 *
 * The force balance is used divided by phi1 (> 0):
 *   R(lambda; xi, V) = A(lambda; xi) - c V^2 lambda^4,
 *   A = sigma_a(lambda) + sum_b sigma_b(lambda/xi_b)
 *       + w sigma_g(lambda/lambda_p) - (sigma_p/lambda_p) lambda,
 *   c = eps / H0^2 (F/m^3),  w = phi2/phi1 = H2 lambda_p^2 / H0.
 */
#ifndef VSC_HOMOG_H
#define VSC_HOMOG_H

#include "viscodea/viscodea.h"

typedef struct vsc_homog {
  int nb;                          /* number of Maxwell branches */
  double lp;                       /* prestretch */
  double c_F_per_m3;               /* eps / H0^2 */
  double w;                        /* electrode weight H2 lp^2 / H0 */
  double load_Pa;                  /* sigma_p / lp */
  double mu_ref_Pa;                /* scale for dimensionless residuals: sum of the initial shear moduli, Pa */
  double lam_max_alpha;            /* admissible limit of spring alpha */
  double lam_max_gamma;            /* admissible limit of lambda from gamma */
  vsc_spring alpha;
  vsc_spring gamma;
  vsc_spring beta[VSC_MAX_BRANCHES];
  double beta_max[VSC_MAX_BRANCHES]; /* admissible limit of lambda/xi_b */
  double eta_Pa_s[VSC_MAX_BRANCHES]; /* dashpot viscosities, Pa s */
} vsc_homog;

/* Precompute from a validated configuration. */
void vsc_homog_init(vsc_homog *m, const vsc_config *cfg);

/* Supremum of admissible lambda at dashpot stretches xi (every spring below
 * its Gent limit or Arruda-Boyce lock; +inf when none locks). */
double vsc_homog_lambda_limit(const vsc_homog *m, const double *xi);

/* A and its first two lambda-derivatives (A2 may be NULL). Returns -1 when
 * lambda is outside the admissible range. Units Pa, Pa, Pa. */
int vsc_homog_A(const vsc_homog *m, double lam, const double *xi, double *A,
                double *A1, double *A2);

/* Dashpot rates dxi_b/dt = (xi_b / eta_b) sigma_b(lambda/xi_b), 1/s, and
 * the partial derivatives needed for Jacobians and dlambda/dt:
 *   dF_dlam[b] = dF_b/dlambda, dF_dxi[b] = dF_b/dxi_b (explicit part),
 *   dR_dxi[b]  = dR/dxi_b. Any of the derivative arrays may be NULL. */
int vsc_homog_dashpots(const vsc_homog *m, double lam, const double *xi,
                       double *rate, double *dF_dlam, double *dF_dxi,
                       double *dR_dxi);

/* Stored free energy per unit reference volume, J/m^3, at stretch lambda,
 * dashpot stretches xi and film voltage V_f: the springs, the electrode
 * weighted by w, and the electrostatic energy q V_f / 2 = c V_f^2 lambda^4 / 2
 * (docs/energy.md). */
double vsc_homog_free_energy(const vsc_homog *m, double lam, const double *xi, double film_V);

/* Viscous dissipation rate sum_b 2 sigma_b^2 / eta_b (W/m^3) from the
 * dashpot rates xi_b' = xi_b sigma_b / eta_b. */
double vsc_homog_dissipation(const vsc_homog *m, const double *xi, const double *rate);

/* Areal strain (lambda/lambda_p)^2 - 1. */
double vsc_homog_strain(const vsc_homog *m, double lam);

#endif
