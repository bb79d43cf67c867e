/* The circular membrane with inertia ([inertia] density, shape =
 * circular) as a vsc_system (docs/dynamics.md; the derivation in
 * docs/model.md, "Inertia").
 *
 * The finite-element model of circular.c with the radial inertia of the
 * membrane: the nodal radii r_j and their rates v_j are states, with the
 * lumped (row-sum) mass of the linear elements,
 *   m_j = sum over the elements e at node j of rho_e integral of R N_j dR
 *       = rho_e h_e (2 R_j + R_k) / 6   (R_k the element's other node),
 * rho_e = rho + w rho_electrode on the electroded disc (the electrode
 * layers move with it), rho outside; per 2 pi H0 the equations of motion
 * are m_j r_j'' = -g_j(r, xi, V), g the gradient of Pi / (2 pi H0) that
 * circular.c assembles. The centre and the ring are fixed.
 *
 * State y = (r_1 .. r_ni | v_1 .. v_ni | the dashpot stretches of
 * circular.h | Qv, Qd), ni = elements - 1; no equilibrium is solved while
 * integrating. The stored energy of a cycle includes the kinetic energy
 * sum_j m_j v_j^2 / A^2 per unit reference volume of the disc.
 *
 * Events: VSC_EVENT_MARGIN, the Hessian margin of Pi at the state's own
 * radii (circular.h, vsc_circ_tangent), falls through zero where the
 * membrane enters the region where Pi at frozen dashpots is not convex: a
 * snap-through, reported; the strain maxima (the electrode edge's velocity
 * falling through 0); wrinkling (the smallest principal stress reaching
 * zero), which stops the run as without inertia. */
#ifndef VSC_SYSTEM_CIRCULAR_DYN_H
#define VSC_SYSTEM_CIRCULAR_DYN_H

#include "circular.h"
#include "system.h"

typedef struct vsc_circ_dyn_sys {
  vsc_circ *m;
  int ni;           /* interior nodes: the radii's and the rates' states */
  int nx;           /* dashpot states */
  int stride;       /* dashpot states per element */
  int nq;           /* quadratures (0 or 2) */
  double *mass;     /* ni lumped masses per 2 pi H0, kg/m */
  double *r;        /* ne + 1 nodal radii of the evaluation in progress */
  double *g;        /* ni: gradient */
  double *atol_v;   /* per-state absolute tolerance scales */
  double v_start_V; /* supply voltage at t = 0: the start is the equilibrium there */
  double omega_ref; /* the lowest radial natural frequency at rest, rad/s: the rates' scale */
  long newton;
  /* the Jacobian by grouped differences (vsc_circ_dyn_jac_apply): the
   * group of every state, and for every state (row) and group the state of
   * that group its rate depends on (-1: none) */
  int n_groups;
  int *group;
  int *row_col;
  double *yp, *fp; /* scratch: the perturbed state and its rates */
  char (*names)[VSC_NAME_MAX + 16];
  const char **name_ptr;
} vsc_circ_dyn_sys;

/* Build for a validated configuration with shape = circular and [inertia];
 * energy != 0 adds the energy accounting; v_start_V the supply voltage at
 * t = 0. VSC_OK or VSC_ENOMEM. Free with vsc_circ_dyn_free. */
int vsc_circ_dyn_system(vsc_circ_dyn_sys *cd, const vsc_config *cfg, int energy, double v_start_V, vsc_system *sys,
                        vsc_error *err);
void vsc_circ_dyn_free(vsc_circ_dyn_sys *cd);

/* JS = J S for the model states (variational.h's vsc_jac_apply_fn), the
 * Jacobian J by differences grouped by the model's structure (a radius
 * moves its neighbours' accelerations and its two elements' dashpots, a
 * dashpot its element and that element's two nodes): 4 + 2 (dashpot states
 * per element) evaluations of the right-hand side, whatever the mesh. */
int vsc_circ_dyn_jac_apply(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s, const double *y,
                           const double *f, const double *s, double *js);

/* The lowest radial natural frequency (Hz) of the circular membrane with
 * [inertia], linearised about the equilibrium at voltage V with the
 * dashpots frozen at lambda_p: the smallest eigenvalue of K phi = omega^2 M
 * phi, K the tridiagonal Hessian of Pi, M the lumped mass. VSC_OK,
 * VSC_ENOEQUIL when there is no stable equilibrium at V. */
int vsc_circ_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, vsc_error *err);

#endif
