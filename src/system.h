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
  VSC_EVENT_WRINKLE = 2, /* smallest principal nominal stress (scaled): crosses 0 when the membrane slackens */
  VSC_N_EVENTS = 3
};

/* Where an event happened, for the report. */
typedef struct vsc_event_site {
  double radius_m;          /* prestretched-frame radius, m (NaN when not applicable) */
  double deformed_radius_m; /* current radius, m (NaN when not applicable) */
  int direction;            /* wrinkling: 1 radial, 2 hoop */
  int genuine;              /* pull-in: 1 when the equilibrium was lost at a vanishing Hessian
                               margin (a fold), 0 when the solve failed for another reason */
} vsc_event_site;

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
  /* Optional (may be NULL): where event `event` happened at state y. */
  int (*locate)(void *ctx, int event, double voltage_V, const double *y,
                vsc_event_site *site);
  /* Optional (may be NULL): the radial profile, prof_rows x prof_cols. */
  int (*profile)(void *ctx, double voltage_V, const double *y, double *rows);
} vsc_system_ops;

typedef struct vsc_system {
  const vsc_system_ops *ops;
  void *ctx;
  int n;         /* ODE state size */
  int n_hist;    /* history columns provided by history_row */
  const char *const *hist_names; /* n_hist names with units */
  long *newton_iters; /* counter the system increments, may be NULL */
  size_t prof_rows, prof_cols; /* profile size (0 without profiles) */
  const char *const *prof_names; /* prof_cols names with units */
} vsc_system;

#endif
