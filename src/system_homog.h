/* The homogeneous model as a vsc_system.
 *
 * Without a series resistance the film sees the supply voltage V and the
 * state is y = (xi_1 .. xi_nv | Qv, Qd): the viscous states (homog.h: the
 * dashpot stretches of maxwell branches, two per finite-linear one), then two
 * quadratures, Qv = integral of q dV (q = c V lambda^4, the charge per unit
 * reference volume; the electrical work follows by parts) and Qd = the
 * viscous dissipation.
 *
 * With a series resistance R the charge is a state: u = Q / C0, C0 =
 * eps A_ref / H0 the capacitance in the reference state, so the film
 * voltage is V_f = u / lambda^4 and du/dt = (V - V_f) / (R C0). Then
 * y = (xi_1 .. xi_nb, u | We, Qd, Qr): electrical work into the film,
 * dissipation, and the resistor's heat per unit reference volume. */
/* The index-reduced formulation (vsc_homog_system_reduced, for the
 * explicit Runge-Kutta method) has lambda as a state too:
 *   y = (lambda, xi_1 .. xi_nb [, u] | quadratures),
 *   lambda' = -(sum_b R_xi_b xi_b' + R_X X') / R_lambda   (X = V, or u),
 * with no equilibrium solve in the right-hand side; the driver projects
 * lambda back onto R = 0 at every piece start (ops->project) and every
 * observable is taken at the projected lambda. Near a fold R_lambda -> 0
 * and lambda' grows without bound: when the stability margin falls below
 * a fraction of its rest value (VSC_EVENT_SWITCH) the system switches to
 * Newton mode for the rest of the piece: lambda solved in every
 * evaluation as in the dashpot formulation (the state's lambda is then
 * only the warm start), continuous through the fold, whose event the
 * driver then locates. */
#ifndef VSC_SYSTEM_HOMOG_H
#define VSC_SYSTEM_HOMOG_H

#include "equilibrium.h" /* vsc_eq */
#include "homog.h"
#include "system.h"

typedef struct vsc_homog_sys {
  vsc_homog m;
  int rc;                           /* 1: series resistance, the charge u is a state */
  int nq;                           /* quadratures: 0 (no energy accounting), 2, or 3 with rc */
  int iu;                           /* index of u (rc) */
  int iq;                           /* index of the first quadrature */
  double c0_F;                      /* C0 = eps A_ref / H0, F */
  double k_per_s;                   /* 1 / (R C0), 1/s */
  double heat_per_ohm_m3;           /* 1 / (R V_ref): resistor power per unit reference volume per V^2, 1/(ohm m^3) */
  double hint;                      /* last equilibrium stretch: warm start, never the answer */
  long newton;                      /* Newton iterations */
  double obs_lam;                   /* the equilibrium stretch of the last observe (ops->extremes reuses it) */
  int ix;                           /* index of xi_1: 0, or 1 in the index-reduced formulation (y[0] = lambda) */
  int newton_mode;                  /* index-reduced: 1 near a fold (lambda solved in every evaluation) */
  double margin_switch;             /* index-reduced: Newton mode below this stability margin */
  double inv_lp;                    /* 1 / lambda_p */
  double inv_eta[VSC_MAX_BRANCHES]; /* 1 / eta_b, 1/(Pa s) (maxwell branches) */
  double mscale; /* scale of the stability margin (equilibrium.c): 1, lambda_p^-8 under charge control */
  /* index-reduced: the last projection (system_homog.c, project), whose
   * result a second one of the same state at the same voltage takes (a
   * piece's end observed, then projected as the next piece's start) */
  int proj_valid;
  double proj_v;                                          /* its voltage, V */
  double proj_y[VSC_MAX_STATES];                          /* its state (lambda, xi, u) */
  vsc_eq proj_eq;                                         /* its answer */
  long proj_iters;                                        /* the Newton iterations it took */
  char names[2 * VSC_MAX_BRANCHES + 4][VSC_NAME_MAX + 8]; /* history: xi_NAME (and xi3_NAME, finite-linear) */
  const char *name_ptr[2 * VSC_MAX_BRANCHES + 4];
} vsc_homog_sys;

/* energy = 0: no quadratures (the energy fields of the cycles stay NaN). */
void vsc_homog_system(vsc_homog_sys *hs, const vsc_config *cfg, int energy, vsc_system *sys);

/* The index-reduced formulation (above); energy as for vsc_homog_system. */
void vsc_homog_system_reduced(vsc_homog_sys *hs, const vsc_config *cfg, int energy, vsc_system *sys);

/* The order of the quadratures of the homogeneous systems (this one and
 * the inertial one, system_inertial.h): the electrical term, the viscous
 * dissipation, the resistor's heat (with a series resistance). */
enum { VSC_HQ_ELEC = 0, VSC_HQ_DISS = 1, VSC_HQ_HEAT = 2 };

/* The work terms of a cycle of a homogeneous membrane (all but the stored
 * energy, which is the system's): the mechanical work of the dead load,
 * the dissipation, the electrical work (without resistance by parts from
 * the integral of q dV: [V q] - integral of q dV, q = c V lambda^4; with
 * one the integral of V_f dq) and the resistor's heat; quad as above, rc 1
 * with a series resistance. */
/* The extremes (ops->extremes) of the homogeneous membrane at stretch lam
 * with the viscous states xi (the layout of homog.h): the quasi-static
 * system's and the inertial one's. */
void vsc_homog_extremes(const vsc_homog *m, double lam, const double *xi, vsc_extremes *x);

void vsc_homog_cycle_work(const vsc_homog *m, int rc, double v0, double lam0, double v1, double lam1,
                          const double *quad, vsc_cycle *cy);

/* Equilibrium stretch at state y and supply voltage V; returns 0, or -1
 * when the equilibrium solve failed. *beyond = 1 past the fold. */
int vsc_homog_sys_stretch(vsc_homog_sys *hs, double voltage_V, const double *y, double *lam, int *beyond);

#endif
