/* A model as seen by the integrator: an ODE in its internal state y driven
 * by the voltage, plus the observables and events the driver reports.
 *
 * The homogeneous model is one implementation (system_homog.c, with or
 * without the series-resistance circuit), in two formulations: the
 * dashpot stretches with lambda solved in every evaluation (for CVODE),
 * and the index-reduced one with lambda a state (for the explicit
 * Runge-Kutta method). The radial boundary-value problem
 * (system_circular.c, a viscous state per element) plugs in the same way,
 * so the driver (pieces, events, steady state) and the tracker (cycle
 * metrics, history) are shared.
 *
 * Warm starts: a system whose evaluations solve an equilibrium from the
 * last solution (ops->warm_save/warm_restore, warm_len doubles) has that
 * hidden state moved by the integrator's own steps only: the driver saves
 * it before anything else it evaluates (events, outputs, observables,
 * quadratures on CVODE's steps) and restores it afterwards, so recording
 * a history or energies never changes a later step.
 *
 * State layout: y[0 .. n - n_quad) is the model state (what the limit cycle
 * is a fixed point of); y[n - n_quad .. n) are quadratures: integrals whose
 * rates depend on the model state but never on the quadratures themselves.
 * The driver sets the quadratures to 0 at the start of every waveform piece
 * and sums them per cycle, so each is an integral over one piece (error
 * control relative to that piece's own integral) and none carries the
 * whole run's history into the cycle map.
 */
#ifndef VSC_SYSTEM_H
#define VSC_SYSTEM_H

#include <stddef.h>

#include "viscodea/viscodea.h"

/* Indices of the event functions. The first two every system provides;
 * VSC_EVENT_DFILM only a system whose film voltage is not the supply's. */
enum {
  VSC_EVENT_MARGIN = 0,    /* stability margin: > 0 stable, crosses 0 at a fold */
  VSC_EVENT_DSTRAIN = 1,   /* has the sign of d(strain)/dt */
  VSC_EVENT_DFILM = 2,     /* has the sign of d|V_film|/dt */
  VSC_EVENT_WRINKLE = 3,   /* smallest principal nominal stress (scaled): crosses 0 when the membrane slackens */
  VSC_EVENT_SWITCH = 4,    /* crosses 0 when the system must change its formulation (ops->restart):
                            the index-reduced model near a fold */
  VSC_EVENT_RUNAWAY = 5,   /* an inertial model: crosses 0 when the motion is unbounded (the stretch passes
                            the runaway bound, docs/dynamics.md); the run stops */
  VSC_EVENT_SNAP_BACK = 6, /* an inertial model: crosses 0 when the state goes back into the basin of the
                              lower branch (a snap-back; VSC_EVENT_MARGIN, reported, is the snap-through out
                              of it); reported */
  VSC_MAX_EVENTS = 7
};

/* What the driver does when an event function crosses zero (falling):
 * stop the run (an instability), report it to the tracker (a maximum), or
 * restart the integration after ops->restart. VSC_EVENT_ROLE_DEFAULT:
 * stop for the margin, wrinkling and a runaway, report for the maxima,
 * restart for the switch. A system overrides it in vsc_system.event_role
 * (an inertial model, whose fold is a snap-through and not an end, reports
 * its margin: the tracker records it as a snap-through). */
enum { VSC_EVENT_ROLE_DEFAULT = 0, VSC_EVENT_ROLE_STOP = 1, VSC_EVENT_ROLE_REPORT = 2, VSC_EVENT_ROLE_RESTART = 3 };

/* Where an event happened, for the report. */
typedef struct vsc_event_site {
  double radius_m;          /* prestretched-frame radius, m (NaN when not applicable) */
  double deformed_radius_m; /* current radius, m (NaN when not applicable) */
  int direction;            /* wrinkling: 1 radial, 2 hoop; a snap-through: +1 outward (the stretch growing),
                               -1 inward */
  int genuine;              /* pull-in: 1 when the equilibrium was lost at a vanishing Hessian
                               margin (a fold), 0 when the solve failed for another reason */
} vsc_event_site;

/* Which spring of a state is closest to its strain-stiffening limit
 * (vsc_extremes.lock_spring): a branch's index (>= 0), or one of these. */
enum { VSC_LOCK_NONE = -3, VSC_LOCK_ELECTRODE = -2, VSC_LOCK_EQUILIBRIUM = -1 };

/* The extremes of a state over the springs and the electroded elastomer
 * (ops->extremes): how close a spring is to its strain-stiffening limit,
 * and the largest thinning, for the true electric field. */
typedef struct vsc_extremes {
  double lock_left;     /* smallest vsc_spring_lock_left() of any spring anywhere (+inf when none locks) */
  int lock_spring;      /* which spring (VSC_LOCK_*, or the branch index) */
  double lock_radius_m; /* circular: the element's radius in the prestretched frame, m; NaN homogeneous */
  double area_stretch;  /* largest in-plane area stretch lambda1 lambda2 of the electroded elastomer
                           (homogeneous: lambda^2): the true field there is V_film area_stretch / H0 */
} vsc_extremes;

/* Largest small state: lambda (and its rate, with inertia), the branches'
 * viscous states (two per finite-linear branch), a charge, and quadratures. */
#define VSC_MAX_QUAD 4
#define VSC_MAX_STATES (2 * VSC_MAX_BRANCHES + 3 + VSC_MAX_QUAD)

typedef struct vsc_system_ops {
  /* Initial state (quadratures 0). */
  int (*initial)(void *ctx, double *y);
  /* dy/dt (all n values, the quadratures' rates included). Returns 0, > 0
   * for a recoverable failure (the integrator retries with a smaller
   * step), < 0 for a fatal one. */
  int (*rhs)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s, const double *y, double *ydot);
  /* Dense Jacobian d(ydot)/dy, column-major n x n. May be NULL. */
  int (*jac)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s, const double *y, double *jac);
  /* Event functions g[n_events]. */
  int (*events)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s, const double *y, double *g);
  /* The tracked observables: stretch and areal strain of the actuator and
   * the voltage across the elastomer (the supply voltage when there is no
   * circuit), V. */
  int (*observe)(void *ctx, double voltage_V, const double *y, double *stretch, double *strain, double *film_V);
  /* History columns after time and voltage (n_hist of them). */
  int (*history_row)(void *ctx, double voltage_V, const double *y, double *row);
  /* Energy of one cycle into c's energy fields, from the supply voltage and
   * stretch at the cycle's start (v0, lam0, y0) and end (v1, lam1, y1) and
   * the quadratures summed over the cycle (quad[n_quad]). May be NULL (the
   * fields are then NaN). */
  int (*cycle_energy)(void *ctx, double v0, double lam0, const double *y0, double v1, double lam1, const double *y1,
                      const double *quad, vsc_cycle *c);
  /* Optional (may be NULL): where event `event` happened at state y. */
  int (*locate)(void *ctx, int event, double voltage_V, const double *y, vsc_event_site *site);
  /* Optional (may be NULL): the radial profile, prof_rows x prof_cols. */
  int (*profile)(void *ctx, double voltage_V, const double *y, double *rows);
  /* Optional: put y onto the algebraic constraint (the index-reduced
   * model: lambda onto the force balance) before a piece is integrated.
   * Returns 0, or -1 when there is no equilibrium. */
  int (*project)(void *ctx, double voltage_V, double *y);
  /* Optional: at a VSC_EVENT_SWITCH root, change formulation; the driver
   * then restarts the integrator from y at that time. 0 or -1. */
  int (*restart)(void *ctx, double voltage_V, double *y);
  /* Optional (may be NULL: no check of the limit, no true field): the
   * extremes of state y. Called right after observe at the same voltage
   * and state, whose equilibrium it may reuse. 0 or -1. */
  int (*extremes)(void *ctx, double voltage_V, const double *y, vsc_extremes *out);
  /* Optional: copy the warm start of the equilibrium solves out of / into
   * buf (warm_len doubles). */
  void (*warm_save)(const void *ctx, double *buf);
  void (*warm_restore)(void *ctx, const double *buf);
} vsc_system_ops;

/* The explicit method's calibration (driver.c): its controller runs at the
 * requested tolerances times F = min(factor, (rtol / exact_rtol)^power)
 * (at least 1; power 0 means 1, exact_rtol 0 no ramp): how much more
 * accurate than rk8pd's estimate the system's observables come out,
 * falling to 1 at tight tolerances, where the energy quadratures (which
 * follow the estimate) are wanted tight too. Measured per system:
 * docs/numerics.md. All zero: F = 1. */
typedef struct vsc_explicit_tol {
  double factor;
  double exact_rtol;
  double power;
} vsc_explicit_tol;

/* JS = J(t, y) S for the n model states of a system (S, JS: n x n,
 * row-major: S[i n + j] = dy_i/dy0_j), f the right-hand side at y; 0, or
 * -1 when the Jacobian cannot be evaluated (variational.h). */
typedef int (*vsc_jac_apply_fn)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s, const double *y,
                                const double *f, const double *s, double *js);

/* A zero-initialised field means its default: n_quad 0 (no quadratures),
 * n_events 0 (the two every system provides), atol_scale[i] 0 (1: a
 * stretch-like state), energy 0 (no accounting: energies NaN). */
typedef struct vsc_system {
  const vsc_system_ops *ops;
  void *ctx;
  int n;        /* state size, quadratures included */
  int n_quad;   /* the last n_quad states are quadratures */
  int n_events; /* 2, 3 with VSC_EVENT_DFILM, 4 with VSC_EVENT_WRINKLE (circular), 5 with VSC_EVENT_SWITCH */
  int event_role[VSC_MAX_EVENTS]; /* per event, VSC_EVENT_ROLE_* (0: the default above) */
  int n_alg;                      /* the first n_alg states are fixed by ops->project from the others: not unknowns of
                    the limit cycle (0 for the dashpot formulation, 1 for the index-reduced one) */
  int warm_len;                   /* doubles of warm start (ops->warm_save), 0 for none */
  int energy; /* 1: energy accounting (the quadratures integrated, ops->cycle_energy called); 0: energies NaN */
  vsc_explicit_tol explicit_tol;     /* the explicit method's calibration (above) */
  int large;                         /* 1: no dense Jacobian (CVODE: fixed point or Newton-GMRES; the limit cycle:
                    Anderson acceleration instead of Newton on the cycle map) */
  double atol_scale[VSC_MAX_STATES]; /* absolute tolerance of y[i] = solver.atol * atol_scale[i];
                                        states beyond VSC_MAX_STATES (large systems) use 1; the
                                        quadratures are never in the error test */
  const double *atol_scale_v;        /* when not NULL: the scales of all n states, instead of atol_scale */
  vsc_jac_apply_fn jac_apply;        /* a large system with every model state free (n_alg = 0): its Jacobian
                                 applied to a matrix, for the monodromy of its period map (the limit
                                 cycle by Newton, variational.h); NULL: none */
  void *jac_ctx;
  int n_hist;                    /* history columns provided by history_row */
  const char *const *hist_names; /* n_hist names with units */
  long *newton_iters;            /* counter the system increments, may be NULL */
  size_t prof_rows, prof_cols;   /* profile size (0 without profiles) */
  const char *const *prof_names; /* prof_cols names with units */
} vsc_system;

/* The absolute-tolerance scale of state i: atol_scale_v[i] when given and
 * positive, else atol_scale[i] when positive, else 1 (a stretch-like
 * state). The driver's error weights, and the weights of the period maps'
 * steps (steady.c, response.c, variational.c), are this. */
static inline double vsc_system_state_scale(const vsc_system *sys, int i) {
  if (sys->atol_scale_v != NULL && sys->atol_scale_v[i] > 0.0) {
    return sys->atol_scale_v[i];
  }
  return (i < VSC_MAX_STATES && sys->atol_scale[i] > 0.0) ? sys->atol_scale[i] : 1.0;
}

#endif
