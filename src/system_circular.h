/* The circular actuator (circular.c) as a vsc_system, in two
 * formulations:
 * - dashpot form (vsc_circ_system, for CVODE): state y = the dashpot
 *   stretches (radial, hoop) of every branch at every element; the nodal
 *   radii r are eliminated by solving the equilibrium inside every
 *   evaluation (Newton, tridiagonal Hessian), warm-started from the last
 *   converged r;
 * - index-reduced form (vsc_circ_system_reduced, for the explicit
 *   method): y = (r_1 .. r_ne-1 | dashpot stretches | quadratures), the
 *   interior radii a state too, r' = -K^-1 (dg/dxi xi' + dg/dV V') from
 *   the time derivative of the equilibrium g(r, xi, V) = 0: one assembly
 *   and one tridiagonal solve per evaluation, no Newton iteration and no
 *   hidden warm start. r is projected back onto g = 0 at every piece start
 *   and every observable is taken at the projected r; near a fold
 *   (VSC_EVENT_SWITCH) the rest of the piece is integrated with r solved
 *   in every evaluation, as the homogeneous model does (system_homog.h). */
#ifndef VSC_SYSTEM_CIRCULAR_H
#define VSC_SYSTEM_CIRCULAR_H

#include "circular.h"
#include "system.h"

typedef struct vsc_circ_sys {
  vsc_circ *m;
  double *hint;         /* last converged nodal radii (ne + 1): warm start, never the answer */
  double *r;            /* nodal radii of the evaluation in progress (ne + 1) */
  double *r_cycle;      /* equilibrium radii at the last cycle end (ne + 1): warm start of the energy balance */
  int nq;               /* quadratures (0: energy accounting off, 2: on) */
  double *q;            /* scratch, ne values */
  double *rate;         /* scratch, nv values (circular.h) */
  double *rate_all;     /* index-reduced: scratch, nv ne values */
  double *dr;           /* index-reduced: scratch, ne values */
  double last_margin;   /* Hessian margin of the last converged solve */
  int last_crit;        /* node of its critical mode */
  long newton;          /* Newton iterations */
  int reduced;          /* 1: the index-reduced formulation */
  int ni;               /* interior nodes, ne - 1: the radii's states (index-reduced) */
  int newton_mode;      /* index-reduced: near a fold */
  double margin_switch; /* index-reduced: Newton mode below this Hessian margin */
  double *atol_v;       /* index-reduced: per-state absolute tolerance scales */
  char (*names)[VSC_NAME_MAX + 16]; /* history and profile column names */
  const char **name_ptr;
} vsc_circ_sys;

/* Build for a validated configuration with shape = circular; energy != 0
 * adds the energy accounting (two quadratures after the viscous state, and
 * cycle_energy). Returns VSC_OK or VSC_ENOMEM. Free with
 * vsc_circ_system_free. */
int vsc_circ_system(vsc_circ_sys *cs, const vsc_config *cfg, int energy, vsc_system *sys, vsc_error *err);
void vsc_circ_system_free(vsc_circ_sys *cs);

/* The history's columns of the branches (xi_NAME per branch, and xi3_NAME
 * per finite-linear one: vsc_circ_xi_columns of the centre) and the
 * profiles' columns (R_m, r_m, lambda1, lambda2, xi1_/xi2_(/xi3_)NAME,
 * s1_Pa, s2_Pa), for the circular models with and without inertia.
 * Return their number. */
int vsc_circ_branch_names(const vsc_circ *m, const vsc_config *cfg, char (*names)[VSC_NAME_MAX + 16]);
int vsc_circ_profile_names(const vsc_circ *m, const vsc_config *cfg, char (*p)[VSC_NAME_MAX + 16]);

/* The index-reduced formulation (above); as vsc_circ_system otherwise. */
int vsc_circ_system_reduced(vsc_circ_sys *cs, const vsc_config *cfg, int energy, vsc_system *sys, vsc_error *err);

/* The extremes (ops->extremes) of the circular membrane at the full nodal
 * radii r with the viscous states xi, stride doubles per element: the
 * quasi-static systems' and the inertial one's. */
void vsc_circ_extremes(const vsc_circ *m, const double *r, const double *xi, size_t stride, vsc_extremes *x);

/* The radial profile's rows (6 + nv columns per element: reference and
 * deformed mid-radius, m; the two stretches; the viscous columns of
 * vsc_circ_xi_columns; the radial and hoop stresses, Pa) at the full nodal
 * radii r, with the viscous states xi, stride doubles per element, at the
 * voltage V: the quasi-static systems' and the inertial one's. Returns 0, or
 * -1 when an element's stress cannot be evaluated. */
int vsc_circ_profile_rows(const vsc_circ *m, const double *r, const double *xi, size_t stride, double voltage_V,
                          double *rows);

int vsc_circ_sys_solve(vsc_circ_sys *cs, const double *y, double voltage_V, double *r, vsc_circ_eq *eq);

#endif
