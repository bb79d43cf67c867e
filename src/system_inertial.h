/* The homogeneous membrane with inertia ([inertia] density) as a
 * vsc_system (docs/dynamics.md; the derivation in docs/model.md).
 *
 * The kinetic energy of the homogeneous radial velocity field v = lambda' R
 * over the electroded disc of reference radius R0 (and of the electrode
 * layers, which move with it) is, per unit reference volume of elastomer,
 * T = m lambda'^2 with m = (R0^2 / 4)(rho + w rho_e), w = H2 lambda_p^2 / H0;
 * Lagrange's equation is the force balance (1') with an inertial term:
 *   m lambda lambda'' = -R(lambda; xi, X),   R = A(lambda; xi) - c X^2 lambda^p
 * (homog.h; X = V, p = 4, or the charge u behind a resistance, p = -4),
 * and the dashpots are the seed's eq. (2). lambda is a free state: no
 * equilibrium solve, no projection.
 *
 * State y = (lambda, v = lambda', xi_1 .. xi_nb [, u] | quadratures): as the
 * quasi-static model's (system_homog.h), Qv (the integral of q dV; with a
 * resistance the work into the film) and Qd (the dissipation) [, Qr the
 * resistor's heat]. The stored energy of a cycle includes the kinetic one.
 *
 * Events: a snap-through is the state crossing the boundary between the
 * basins of the lower and the stiffened branch of the force balance at
 * frozen dashpots and drive (the branches slower than the membrane's
 * oscillation frozen, the faster ones relaxed) (equilibrium.c's f_p = A lambda^-p, the drive
 * L = c X^2): the saddle stretch lambda_s, the root of f_p = L between the
 * fold (the maximum of f_p) and the minimum of f_p after it; where L is
 * above the fold the lower branch is gone (lambda_s continued below the
 * fold stretch), below the minimum the stiffened one. VSC_EVENT_MARGIN,
 * (lambda_s - lambda)/lambda_p, falls through zero out of the lower basin,
 * VSC_EVENT_SNAP_BACK, its negative, back into it: both reported, not an
 * end (in the slow limit the first is the quasi-static pull-in). Also the
 * strain maxima (v falling through 0), the film voltage's maxima behind a
 * resistance and the runaway (the stretch past VSC_RUNAWAY_RATIO
 * lambda_p), which stops the run. Without a fold (f_p increasing up to the
 * lock or the runaway bound) the snap events are inert. */
#ifndef VSC_SYSTEM_INERTIAL_H
#define VSC_SYSTEM_INERTIAL_H

#include "homog.h"
#include "system.h"

typedef struct vsc_inertial_sys {
  vsc_homog m;
  double mass_Pa_s2;      /* m = (R0^2/4)(rho + w rho_e): kinetic energy m lambda'^2 per unit reference volume,
                         J s^2/m^3 = Pa s^2 */
  double omega_ref;       /* natural angular frequency at rest (V = 0, dashpots at lambda_p), rad/s: the
                         velocity's scale */
  double v_start_V;       /* supply voltage at t = 0: the start is the equilibrium there (set before use) */
  double lam_run;         /* runaway bound VSC_RUNAWAY_RATIO lambda_p */
  int rc;                 /* 1: series resistance, the charge u is a state */
  int nq;                 /* quadratures: 0, 2, or 3 with rc */
  int iu;                 /* index of u (rc) */
  int iq;                 /* index of the first quadrature */
  double c0_F;            /* C0 = eps A_ref / H0, F */
  double k_per_s;         /* 1 / (R C0), 1/s */
  double heat_per_ohm_m3; /* 1 / (R V_ref), 1/(ohm m^3) */
  vsc_homog land;         /* the landscape of the snap-throughs: m with only the branches frozen on the
                         membrane's time scale (tau' omega_ref >= 1); the faster ones are relaxed */
  int land_branch[VSC_MAX_BRANCHES]; /* their indices in m */
  int has_fold;                      /* f_p has a fold at the dashpots' rest state (lambda_p): snap-throughs possible */
  double lam_fold0;                  /* the fold's stretch there: the start of its Newton iteration at every state */
  double lam_min0;                   /* the stretch of the minimum of f_p after it (INFINITY: none) */
  long newton;                       /* Newton iterations (the start's equilibrium only) */
  char names[2 * VSC_MAX_BRANCHES + 5][VSC_NAME_MAX + 8]; /* history: xi_NAME (and xi3_NAME, finite-linear) */
  const char *name_ptr[2 * VSC_MAX_BRANCHES + 5];
} vsc_inertial_sys;

/* Build from a validated configuration with [inertia] (homogeneous shape).
 * energy = 0: no quadratures. v_start_V: the supply voltage at t = 0. */
void vsc_inertial_system(vsc_inertial_sys *is, const vsc_config *cfg, int energy, double v_start_V, vsc_system *sys);

/* The mass m (Pa s^2) of a configuration with [inertia]:
 * (R0^2/4)(rho + w rho_e), R0 = electrode_radius / lambda_p. */
double vsc_inertial_mass(const vsc_config *cfg);

/* Undamped natural frequency (Hz) of the homogeneous membrane linearised
 * about the equilibrium at voltage V with the dashpots frozen at lambda_p
 * (voltage control): omega^2 = R_lambda / (m lambda0). *lam0 (may be NULL)
 * receives the equilibrium stretch. VSC_OK, or VSC_ENOEQUIL beyond the
 * fold. */
int vsc_inertial_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, double *lam0,
                                   vsc_error *err);

#endif
