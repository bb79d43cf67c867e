/* The finite-linear branch (Linder, Tkachuk & Miehe 2011; the
 * non-equilibrium branches of Stewart & Anand's dielectric-viscoelastomer
 * examples): physics only. Derivation, energy and dissipation:
 * docs/model.md, "Finite-linear branches".
 *
 * An internal tensor A (symmetric positive definite) with
 *   dA/dt = (C^-1 - A) / tau,
 *   Cauchy stress G (F A F^T - (A:C)/3 I)  (+ the pressure),
 *   free energy psi = (G/2)(tr(A C) - 3 - ln det A),
 *   dissipation -dpsi/dA : dA/dt = (G/(2 tau)) (tr(M) + tr(M^-1) - 6) >= 0, M = C A.
 * Every deformation here is diagonal in the principal axes (equibiaxial,
 * or radial/hoop/thickness), and so is A: A = diag(a_1, a_2, a_3).
 *
 * The state is A in the prestretched frame, z = Fp A Fp^T with
 * Fp = diag(lp, lp, lp^-2): z_i = lp_i^2 a_i, 1 in the state relaxed at the
 * prestretch (A = C^-1 there), of the size of 1 wherever the membrane goes
 * (so that the limit cycle's and the error test's norms treat it like a
 * stretch). With r_i = lambda_i / lp_i and x_i = r_i^2 z_i = lambda_i^2 a_i
 * (the eigenvalues of M; incompressible, lambda_3 = 1/(lambda_1 lambda_2)):
 *   psi = (G/2) sum_i (x_i - 1 - ln x_i),
 *   dz_i/dt = (r_i^-2 - z_i) / tau,
 *   dissipation (G/(2 tau)) sum_i (x_i - 1)^2 / x_i.
 * Equibiaxially z = (z_1 = z_2, z_3): 2 states; in the circular model
 * (z_1, z_2, z_3): 3 states per element. */
#ifndef VSC_BRANCH_FL_H
#define VSC_BRANCH_FL_H

#include "viscodea/viscodea.h"

#define VSC_FL_STATES_HOMOG 2 /* (z_in-plane, z_thickness) */
#define VSC_FL_STATES_CIRC 3  /* (z_radial, z_hoop, z_thickness) per element */

typedef struct vsc_fl {
  double g_Pa;    /* G, Pa: key mu */
  double inv_tau; /* 1 / tau, 1/s */
  double lp;      /* the prestretch, where the branch is relaxed */
} vsc_fl;

/* From a validated finite-linear branch and the prestretch. */
void vsc_fl_init(vsc_fl *f, const vsc_branch *br, double lp);

/* The state relaxed at the prestretch: z = 1 (n values). */
void vsc_fl_rest(double *z, int n);

/* ---- equibiaxial (homogeneous model): z = (z1, z3) ------------------------ */

/* Equibiaxial Cauchy stress sigma = G (x - x3), x = r^2 z1, x3 = r^-4 z3,
 * r = lambda / lp, and its first two derivatives in lambda (Pa; d2 may be
 * NULL); ds_dz[2] = dsigma/dz (Pa; may be NULL). -1 when lambda or a state
 * is not positive. */
int vsc_fl_stress(const vsc_fl *f, double lam, const double *z, double *sigma, double *d1, double *d2, double *ds_dz);

/* dz/dt (1/s) and, when drate_dlam is not NULL, d(dz_k/dt)/dlambda; the
 * rate of z_k depends on z_k only, d(dz_k/dt)/dz_k = -1/tau. */
void vsc_fl_rates(const vsc_fl *f, double lam, const double *z, double *rate, double *drate_dlam);

/* Stored energy psi per unit reference volume, J/m^3 (NaN for a state that
 * is not positive). */
double vsc_fl_energy(const vsc_fl *f, double lam, const double *z);

/* Dissipation -dpsi/dz . dz/dt, W/m^3 (>= 0), and its derivatives in
 * lambda and z (either may be NULL). */
double vsc_fl_dissipation(const vsc_fl *f, double lam, const double *z, double *dd_dlam, double *dd_dz);

/* ---- principal in-plane stretches (circular model): z = (z1, z2, z3) ------ */

/* The 2-D energy's nominal stresses w1 = (dpsi/dl1, dpsi/dl2) and tangent
 * w2 = (psi_11, psi_12, psi_22) (may be NULL), Pa. -1 when a stretch or a
 * state is not positive. */
int vsc_fl_eval2(const vsc_fl *f, double l1, double l2, const double *z, double *w1, double *w2);

/* psi at (l1, l2), J/m^3; -1 outside the admissible range. */
int vsc_fl_energy2(const vsc_fl *f, double l1, double l2, const double *z, double *w_J_per_m3);

/* dz/dt (3 values, 1/s); with dsdt (may be NULL) the rate of the nominal
 * stresses at fixed stretches that it causes (Pa/s); with diss (may be
 * NULL) the dissipation, W/m^3. */
void vsc_fl_rates2(const vsc_fl *f, double l1, double l2, const double *z, double *rate, double *dsdt,
                   double *diss_W_per_m3);

/* The viscous stretches of the state for outputs: xi_i = a_i^-1/2, the
 * principal stretches of the intermediate configuration C_v = A^-1
 * (lambda_i when relaxed; the prestretch's at rest), from n = 2
 * (equibiaxial: xi, xi3) or 3 states (xi1, xi2, xi3). */
void vsc_fl_viscous_stretches(const vsc_fl *f, const double *z, int n, double *xi);

/* Its inverse: the states z_i = (lp_i / xi_i)^2 from the viscous
 * stretches (to rounding). */
void vsc_fl_states_from_stretches(const vsc_fl *f, const double *xi, int n, double *z);

#endif
