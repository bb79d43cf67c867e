/* A model as seen by the integrator: an ODE in its internal state y driven
 * by the voltage, plus the observables and events the driver tracks.
 *
 * The homogeneous model is one implementation (system_homog.c); the radial
 * boundary-value problem and the series-resistance circuit plug in the same
 * way, so the driver (pieces, events, cycle metrics, steady state) is shared.
 */
#ifndef VSC_SYSTEM_H
#define VSC_SYSTEM_H

#include <stddef.h>

/* Indices of the event functions every system provides. */
enum {
  VSC_EVENT_MARGIN = 0, /* stability margin: > 0 stable, crosses 0 at a fold */
  VSC_EVENT_DSTRAIN = 1, /* has the sign of d(strain)/dt */
  VSC_N_EVENTS = 2
};

typedef struct vsc_system_ops {
  /* Initial state. */
  int (*initial)(void *ctx, double *y);
  /* dy/dt. Returns 0, > 0 for a recoverable failure (CVODE retries with a
   * smaller step), < 0 for a fatal one. */
  int (*rhs)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s,
             const double *y, double *ydot);
  /* Dense Jacobian d(ydot)/dy, column-major n x n. May be NULL. */
  int (*jac)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s,
             const double *y, double *jac);
  /* Event functions g[VSC_N_EVENTS]. */
  int (*events)(void *ctx, double t_s, double voltage_V, double dvdt_V_per_s,
                const double *y, double *g);
  /* The tracked observable: stretch and areal strain of the actuator. */
  int (*observe)(void *ctx, double voltage_V, const double *y,
                 double *stretch, double *strain);
  /* History columns after time and voltage (n_hist of them). */
  int (*history_row)(void *ctx, double voltage_V, const double *y,
                     double *row);
} vsc_system_ops;

typedef struct vsc_system {
  const vsc_system_ops *ops;
  void *ctx;
  int n;         /* ODE state size */
  int n_hist;    /* history columns provided by history_row */
  const char *const *hist_names; /* n_hist names with units */
  long *newton_iters; /* counter the system increments, may be NULL */
} vsc_system;

#endif
