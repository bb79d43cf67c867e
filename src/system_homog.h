/* The homogeneous model as a vsc_system.
 *
 * Without a series resistance the film sees the supply voltage V and the
 * state is y = (xi_1 .. xi_nb | Qv, Qd): the dashpot stretches, then two
 * quadratures, Qv = integral of q dV (q = c V lambda^4, the charge per unit
 * reference volume; the electrical work follows by parts) and Qd = the
 * viscous dissipation.
 *
 * With a series resistance R the charge is a state: u = Q / C0, C0 =
 * eps A_ref / H0 the capacitance in the reference state, so the film
 * voltage is V_f = u / lambda^4 and du/dt = (V - V_f) / (R C0). Then
 * y = (xi_1 .. xi_nb, u | We, Qd, Qr): electrical work into the film,
 * dissipation, and the resistor's heat per unit reference volume. */
#ifndef VSC_SYSTEM_HOMOG_H
#define VSC_SYSTEM_HOMOG_H

#include "homog.h"
#include "system.h"

typedef struct vsc_homog_sys {
  vsc_homog m;
  int rc;            /* 1: series resistance, the charge u is a state */
  int nq;            /* quadratures: 0 (no energy accounting), 2, or 3 with rc */
  int iu;            /* index of u (rc) */
  int iq;            /* index of the first quadrature */
  double c0_F;       /* C0 = eps A_ref / H0, F */
  double k_per_s;    /* 1 / (R C0), 1/s */
  double heat_per_ohm_m3; /* 1 / (R V_ref): resistor power per unit reference volume per V^2, 1/(ohm m^3) */
  double hint;     /* last equilibrium stretch: warm start, never the answer */
  long newton;     /* Newton iterations */
  char names[VSC_MAX_BRANCHES + 4][VSC_NAME_MAX + 8];
  const char *name_ptr[VSC_MAX_BRANCHES + 4];
} vsc_homog_sys;

/* energy = 0: no quadratures (the energy fields of the cycles stay NaN). */
void vsc_homog_system(vsc_homog_sys *hs, const vsc_config *cfg, int energy,
                      vsc_system *sys);

/* Equilibrium stretch at state y and supply voltage V; returns 0, or -1
 * when the equilibrium solve failed. *beyond = 1 past the fold. */
int vsc_homog_sys_stretch(vsc_homog_sys *hs, double voltage_V,
                          const double *y, double *lam, int *beyond);

#endif
