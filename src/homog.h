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
 *
 * The viscous state xi (nv values, in the order of the branches): one
 * dashpot stretch xi_b per maxwell branch, sigma_b = sigma_spring(lambda/xi_b);
 * two per finite-linear branch, its internal tensor in the prestretched
 * frame (branch_fl.h), sigma_b = G (r^2 z_1 - r^-4 z_3), r = lambda/lambda_p.
 * With maxwell branches only, nv = nb and xi[b] is branch b's dashpot.
 */
#ifndef VSC_HOMOG_H
#define VSC_HOMOG_H

#include "branch_fl.h"
#include "viscodea/viscodea.h"

/* Most viscous states: two per branch (finite-linear). */
#define VSC_HOMOG_MAX_VISCOUS (2 * VSC_MAX_BRANCHES)

typedef struct vsc_homog {
  int nb;               /* number of branches */
  int nv;               /* viscous states: 1 per maxwell branch, 2 per finite-linear one */
  double lp;            /* prestretch */
  double c_F_per_m3;    /* eps / H0^2 */
  double w;             /* electrode weight H2 lp^2 / H0 */
  double load_Pa;       /* sigma_p / lp */
  double mu_ref_Pa;     /* scale for dimensionless residuals: sum of the initial shear moduli, Pa */
  double lam_max_alpha; /* admissible limit of spring alpha */
  double lam_max_gamma; /* admissible limit of lambda from gamma */
  vsc_spring alpha;
  vsc_spring gamma;
  vsc_spring beta[VSC_MAX_BRANCHES];
  double beta_max[VSC_MAX_BRANCHES]; /* admissible limit of lambda/xi_b */
  double eta_Pa_s[VSC_MAX_BRANCHES]; /* dashpot viscosities, Pa s (maxwell) */
  int off[VSC_MAX_BRANCHES];         /* index of branch b's first viscous state */
  int fl[VSC_MAX_BRANCHES];          /* 1: branch b is finite-linear (flb[b]) */
  vsc_fl flb[VSC_MAX_BRANCHES];      /* finite-linear branches */
} vsc_homog;

/* Precompute from a validated configuration. */
void vsc_homog_init(vsc_homog *m, const vsc_config *cfg);

/* The relaxed rest state (nv values): xi_b = lambda_p, z = 1. */
void vsc_homog_rest(const vsc_homog *m, double *xi);

/* 1 when xi is exactly the rest state. */
int vsc_homog_at_rest(const vsc_homog *m, const double *xi);

/* Supremum of admissible lambda at dashpot stretches xi (every spring below
 * its Gent limit or Arruda-Boyce lock; +inf when none locks). */
double vsc_homog_lambda_limit(const vsc_homog *m, const double *xi);

/* A and its first two lambda-derivatives (A2 may be NULL). Returns -1 when
 * lambda is outside the admissible range. Units Pa, Pa, Pa. */
int vsc_homog_A(const vsc_homog *m, double lam, const double *xi, double *A, double *A1, double *A2);

/* Rates of the viscous states (nv values, 1/s): dashpots dxi_b/dt =
 * (xi_b / eta_b) sigma_b(lambda/xi_b), finite-linear dz/dt = (r^-2 - z1,
 * r^4 - z3)/tau; and the partial derivatives needed for Jacobians and
 * dlambda/dt (each state's rate depends on lambda and itself only):
 *   dF_dlam[k] = dF_k/dlambda, dF_dxi[k] = dF_k/dxi_k (explicit part),
 *   dR_dxi[k]  = dR/dxi_k. Any of the derivative arrays may be NULL. */
int vsc_homog_dashpots(const vsc_homog *m, double lam, const double *xi, double *rate, double *dF_dlam, double *dF_dxi,
                       double *dR_dxi);

/* Viscous dissipation rate, W/m^3, from the states' rates: sum over the
 * maxwell branches of 2 sigma_b^2 / eta_b, over the finite-linear ones of
 * -dpsi/dz . dz/dt. */
/* (inline: an energy quadrature's integrand, in every right-hand side) */
static inline double vsc_homog_dissipation(const vsc_homog *m, double lam, const double *xi, const double *rate) {
  double d = 0.0;
  for (int b = 0; b < m->nb; b++) {
    const int k = m->off[b];
    if (m->fl[b]) {
      d += vsc_fl_dissipation(&m->flb[b], lam, xi + k, NULL, NULL);
      continue;
    }
    /* xi_b' = xi_b sigma_b / eta_b: 2 sigma_b^2 / eta_b = 2 eta_b (xi_b' / xi_b)^2 */
    const double r = rate[k] / xi[k];
    d += 2.0 * m->eta_Pa_s[b] * r * r;
  }
  return d;
}

/* f plus the stored energy of the branches, J/m^3: f + W_1 + W_2 + ...,
 * W_b(lambda/xi_b) of a maxwell branch, psi_b of a finite-linear one,
 * added in the order of the branches. */
double vsc_homog_add_branch_energy(const vsc_homog *m, double lam, const double *xi, double f);

/* The history's columns of the branches into row: xi_b of a maxwell
 * branch, the viscous stretches (xi, xi3) of a finite-linear one
 * (vsc_fl_viscous_stretches). Returns their number (nv). */
int vsc_homog_xi_columns(const vsc_homog *m, const double *xi, double *row);

/* Its inverse: the viscous states (nv) from the history's columns (a
 * maxwell branch's copied, a finite-linear one's to rounding). Returns
 * the number of columns read (nv). */
int vsc_homog_xi_from_columns(const vsc_homog *m, const double *row, double *xi);

/* Stored free energy per unit reference volume, J/m^3, at stretch lambda,
 * viscous states xi and film voltage V_f: the springs (the branches as in
 * vsc_homog_add_branch_energy), the electrode weighted by w, and the
 * electrostatic energy q V_f / 2 = c V_f^2 lambda^4 / 2 (docs/energy.md). */
double vsc_homog_free_energy(const vsc_homog *m, double lam, const double *xi, double film_V);

/* Areal strain (lambda/lambda_p)^2 - 1. */
double vsc_homog_strain(const vsc_homog *m, double lam);

#endif
