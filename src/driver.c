/* The driver (driver.h): pieces, steps, events, outputs. */
#include "driver.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The explicit method's controller runs at the requested tolerances times
 * the system's calibration F (system.h, vsc_explicit_tol), never looser
 * than RK_RTOL_MAX. rk8pd's error estimate is that of its 7th-order
 * embedded solution while the 8th-order one is propagated: the strains
 * come out far more accurate than the estimate asks, the energy
 * quadratures about as accurate (docs/numerics.md, docs/energy.md).
 * CVODE's estimate is of the propagated solution: its tolerances are used
 * as given. */
#define RK_RTOL_MAX 1e-3
/* most pieces per cycle whose steps are remembered (integrator.h) */
#define MAX_SLOTS 256

/* Root location: Brent's method down to CVODE's root tolerance,
 * 100 units of rounding of (|t| + |h|). */
#define ROOT_TOL_ULPS 100.0
#define ROOT_MAX_ITERS 100

/* What an event does when it is located (system.h): the default roles. */
enum { EV_TERMINAL = VSC_EVENT_ROLE_STOP, EV_REPORT = VSC_EVENT_ROLE_REPORT, EV_SWITCH = VSC_EVENT_ROLE_RESTART };
static const int default_role[VSC_MAX_EVENTS] = {
    [VSC_EVENT_MARGIN] = EV_TERMINAL,  [VSC_EVENT_DSTRAIN] = EV_REPORT, [VSC_EVENT_DFILM] = EV_REPORT,
    [VSC_EVENT_WRINKLE] = EV_TERMINAL, [VSC_EVENT_SWITCH] = EV_SWITCH,  [VSC_EVENT_RUNAWAY] = EV_TERMINAL,
    [VSC_EVENT_SNAP_BACK] = EV_REPORT};
/* reported events of one step: each event at most once, and a minimum */
#define MAX_REPORTS (VSC_MAX_EVENTS + 1)

struct vsc_driver {
  const vsc_system *sys;
  const vsc_waveform *wf;
  vsc_solver_params sp;
  vsc_integ_kind kind;
  vsc_integ *in;
  gsl_root_fsolver *root;
  int piece;      /* piece being integrated: selects V(t) */
  vsc_formula fm; /* its formula */
  int off;        /* 1: a dummy state ahead of the system's (a system with no state but quadratures) */
  int dim;        /* integrator's vector: off + sys->n */
  int n_ctl;      /* error-controlled states: off + sys->n - sys->n_quad (or the quadratures, quad_ctl) */
  int quad_ctl;   /* the quadratures are controlled states (a system with no other state) */
  int n_ev;
  int role[VSC_MAX_EVENTS]; /* each event's role: the system's, else the default */
  double *atol, *rest;      /* n_ctl each, at rtol_scale 1 */
  double *atol_s;           /* scaled */
  double *ybuf;             /* dim: dense output */
  double *ydot;             /* dim: scratch for quadrature rates */
  double *warm;             /* warm_len */
  double tol_factor;        /* the controller's tolerances over the requested ones (above) */
  int n_slots;              /* most pieces of a cycle (0: no step memory) */
  long root_evals;
  long steps_before; /* integrator steps counted at the last check */
};

static int fail(vsc_error *err, int status, const char *msg) { return vsc_error_set(err, status, NULL, "%s", msg); }

static int n_events(const vsc_system *sys) { return sys->n_events ? sys->n_events : 2; }

/* The system's own warm start: only the integrator's steps move it. */
static void warm_save(vsc_driver *d) {
  if (d->sys->warm_len > 0) {
    d->sys->ops->warm_save(d->sys->ctx, d->warm);
  }
}
static void warm_restore(vsc_driver *d) {
  if (d->sys->warm_len > 0) {
    d->sys->ops->warm_restore(d->sys->ctx, d->warm);
  }
}

static double volts(const vsc_driver *d, double t, double *dv) { return vsc_formula_eval(&d->fm, t, dv); }

static void set_piece(vsc_driver *d, int k) {
  d->piece = k;
  vsc_waveform_formula(d->wf, k, &d->fm);
}

static int drv_f(void *user, double t, const double *y, double *ydot) {
  vsc_driver *d = user;
  double dv = 0.0;
  const double v = volts(d, t, &dv);
  if (d->off) {
    ydot[0] = 0.0;
  }
  return d->sys->ops->rhs(d->sys->ctx, t, v, dv, y + d->off, ydot + d->off);
}

/* Quadrature rates on CVODE's steps: outside the integrator's own path. */
static int drv_fq(void *user, double t, const double *y, double *ydot) {
  vsc_driver *d = user;
  warm_save(d);
  const int rc = drv_f(user, t, y, ydot);
  warm_restore(d);
  return rc;
}

static int drv_jac(void *user, double t, const double *y, double *jac) {
  vsc_driver *d = user;
  double dv = 0.0;
  const double v = volts(d, t, &dv);
  return d->sys->ops->jac(d->sys->ctx, t, v, dv, y, jac);
}

/* The error weights' rest state (the initial one: the relaxed state at
 * V = 0) and absolute tolerances (in the system's units), and the explicit
 * method's calibration. */
static void set_weights(vsc_driver *d) {
  const vsc_system *sys = d->sys;
  warm_save(d);
  sys->ops->initial(sys->ctx, d->ybuf + d->off);
  warm_restore(d);
  for (int i = 0; i < d->n_ctl; i++) {
    const int j = i - d->off;
    d->atol[i] = d->sp.atol * (j >= 0 ? vsc_system_state_scale(sys, j) : 1.0);
    d->rest[i] = d->ybuf[i];
  }
  d->tol_factor = 1.0;
  if (d->kind == VSC_INTEG_RK8PD) {
    const vsc_explicit_tol *c = &sys->explicit_tol;
    double f = c->factor > 1.0 ? c->factor : 1.0;
    if (c->exact_rtol > 0.0) {
      f = fmin(f, pow(d->sp.rtol / c->exact_rtol, c->power > 0.0 ? c->power : 1.0));
    }
    f = fmin(f, RK_RTOL_MAX / d->sp.rtol);
    d->tol_factor = f > 1.0 ? f : 1.0;
  }
}

int vsc_driver_new(const vsc_system *sys, const vsc_waveform *wf, const vsc_solver_params *sp, vsc_integ_kind kind,
                   vsc_driver **out, vsc_error *err) {
  *out = NULL;
  const int nm = sys->n - sys->n_quad;
  /* (any number of quadratures: a tracker sums at most VSC_MAX_QUAD, the
   * variational equations' are read by their caller) */
  if (sys->n_quad < 0 || nm < 0 || (sys->n_events != 0 && sys->n_events < 2) || sys->n_events > VSC_MAX_EVENTS ||
      (sys->warm_len > 0 && (sys->ops->warm_save == NULL || sys->ops->warm_restore == NULL))) {
    return fail(err, VSC_EINVAL, "inconsistent system description for the integrator");
  }
  vsc_driver *d = calloc(1, sizeof *d);
  if (d == NULL) {
    return fail(err, VSC_ENOMEM, "out of memory allocating the integrator");
  }
  d->sys = sys;
  d->wf = wf;
  d->sp = *sp;
  d->kind = kind;
  d->n_ev = n_events(sys);
  for (int e = 0; e < VSC_MAX_EVENTS; e++) {
    d->role[e] = sys->event_role[e] != VSC_EVENT_ROLE_DEFAULT ? sys->event_role[e] : default_role[e];
    if (e < d->n_ev && d->role[e] == EV_SWITCH && sys->ops->restart == NULL) {
      free(d);
      return fail(err, VSC_EINVAL, "inconsistent system description for the integrator");
    }
  }
  /* A system without a state of its own (an elastic membrane in the
   * dashpot form) has only quadratures: they are what the steps must
   * resolve, so they are the controlled states (with energy accounting
   * off there is nothing to control: a constant dummy state). */
  d->off = sys->n == 0;
  d->dim = d->off + sys->n;
  d->n_ctl = d->off + (nm > 0 ? nm : sys->n);
  d->quad_ctl = nm == 0 && sys->n_quad > 0;
  const size_t nc = (size_t)d->n_ctl;
  d->atol = malloc(nc * sizeof *d->atol);
  d->rest = malloc(nc * sizeof *d->rest);
  d->atol_s = malloc(nc * sizeof *d->atol_s);
  d->ybuf = calloc((size_t)d->dim, sizeof *d->ybuf);
  d->ydot = calloc((size_t)d->dim, sizeof *d->ydot);
  d->warm = malloc((size_t)(sys->warm_len > 0 ? sys->warm_len : 1) * sizeof *d->warm);
  d->root = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  /* the slots of the step memory: a piece's place in its cycle (a csv
   * trace cut into cycles repeats them too) */
  d->n_slots = wf->periodic ? wf->n_seg : 0;
  if (!wf->periodic) {
    for (int c = 0; c < vsc_waveform_n_cycles(wf); c++) {
      int k0 = 0;
      int k1 = 0;
      vsc_waveform_cycle_pieces(wf, c, &k0, &k1);
      d->n_slots = k1 - k0 > d->n_slots ? k1 - k0 : d->n_slots;
    }
    if (d->n_slots > MAX_SLOTS) {
      d->n_slots = 0;
    }
  }
  if (!d->atol || !d->rest || !d->atol_s || !d->ybuf || !d->ydot || !d->warm || !d->root) {
    vsc_driver_free(d);
    return fail(err, VSC_ENOMEM, "out of memory allocating the integrator");
  }
  set_weights(d);
  vsc_integ_problem p = {
      .n = d->n_ctl,
      .nq = d->quad_ctl ? 0 : sys->n_quad,
      .f = drv_f,
      .fq = (sys->n_quad > 0 && !d->quad_ctl) ? drv_fq : NULL,
      .jac = (sys->ops->jac != NULL && !d->off) ? drv_jac : NULL,
      .user = d,
      .large = sys->large,
  };
  int rc = vsc_integ_new(kind, &p, &d->in, err);
  if (rc == VSC_OK) {
    rc = vsc_integ_set_slots(d->in, d->n_slots, err);
  }
  if (rc != VSC_OK) {
    vsc_driver_free(d);
    return rc;
  }
  *out = d;
  return VSC_OK;
}

void vsc_driver_free(vsc_driver *d) {
  if (d == NULL) {
    return;
  }
  vsc_integ_free(d->in);
  if (d->root) {
    gsl_root_fsolver_free(d->root);
  }
  free(d->atol);
  free(d->rest);
  free(d->atol_s);
  free(d->ybuf);
  free(d->ydot);
  free(d->warm);
  free(d);
}

double vsc_driver_rtol(const vsc_driver *d) { return d->sp.rtol; }

int vsc_driver_forget(vsc_driver *d, vsc_error *err) { return vsc_integ_set_slots(d->in, d->n_slots, err); }

void vsc_driver_stats(const vsc_driver *d, vsc_stats *st) {
  memset(st, 0, sizeof *st);
  vsc_integ_counts(d->in, &st->steps, &st->rhs_evals, &st->jac_evals);
  st->root_evals = d->root_evals;
  st->newton_iters = d->sys->newton_iters ? *d->sys->newton_iters : 0;
}

/* Event functions at (t, y) (y the integrator's vector), outside the
 * integrator's path. */
static int eval_events(vsc_driver *d, double t, const double *y, double *g, vsc_error *err) {
  double dv = 0.0;
  const double v = volts(d, t, &dv);
  d->root_evals++;
  warm_save(d);
  const int rc = d->sys->ops->events(d->sys->ctx, t, v, dv, y + d->off, g);
  warm_restore(d);
  if (rc != 0) {
    return fail(err, VSC_ENOEQUIL, "no equilibrium on the followed branch (equilibrium solve failed)");
  }
  return VSC_OK;
}

/* The state at t inside the last step into d->ybuf. */
static int state_at(vsc_driver *d, double t, vsc_error *err) {
  warm_save(d);
  const int rc = vsc_integ_dense(d->in, t, d->ybuf, err);
  warm_restore(d);
  return rc;
}

typedef struct root_ctx {
  vsc_driver *d;
  int event;
  int failed;
  vsc_error *err;
} root_ctx;

static double root_fn(double t, void *params) {
  root_ctx *rc = params;
  double g[VSC_MAX_EVENTS];
  if (state_at(rc->d, t, rc->err) != VSC_OK || eval_events(rc->d, t, rc->d->ybuf, g, rc->err) != VSC_OK) {
    rc->failed = 1;
    return NAN;
  }
  return g[rc->event];
}

/* Where event ev crosses from ga > 0 (at ta) to gb <= 0 (at tb): the end
 * of the final bracket on the side past the root, as CVODE reports it
 * (*t_before: the other end, before the root). */
static int locate(vsc_driver *d, int ev, double ta, double tb, double gb, double *t_root, double *t_before,
                  vsc_error *err) {
  *t_before = ta;
  if (gb == 0.0) {
    *t_root = tb;
    return VSC_OK;
  }
  root_ctx rc = {d, ev, 0, err};
  gsl_function fn = {root_fn, &rc};
  if (gsl_root_fsolver_set(d->root, &fn, ta, tb) != GSL_SUCCESS) {
    if (rc.failed) {
      return err->status;
    }
    *t_root = tb; /* no bracket after all (rounding): the step's end */
    return VSC_OK;
  }
  const double tol = ROOT_TOL_ULPS * DBL_EPSILON * (fabs(tb) + (tb - ta));
  double lo = ta;
  double hi = tb;
  for (int it = 0; it < ROOT_MAX_ITERS; it++) {
    const int s = gsl_root_fsolver_iterate(d->root);
    if (rc.failed) {
      return err->status;
    }
    if (s != GSL_SUCCESS) {
      break;
    }
    lo = gsl_root_fsolver_x_lower(d->root);
    hi = gsl_root_fsolver_x_upper(d->root);
    if (hi - lo <= tol) {
      break;
    }
  }
  *t_before = lo;
  *t_root = hi;
  return VSC_OK;
}

static int check_steps(vsc_driver *d, vsc_error *err) {
  long steps = 0;
  long fe = 0;
  long je = 0;
  vsc_integ_counts(d->in, &steps, &fe, &je);
  if (steps > d->sp.max_steps) {
    return fail(err, VSC_ESOLVER, "step limit reached (solver.max_steps)");
  }
  return VSC_OK;
}

/* Start (or restart) the integration of the current piece at (t0, y0);
 * slot: the piece's place in the cycle (-1: none). */
static int start(vsc_driver *d, double t0, double t1, const double *y0, double scale, int slot, double *ga,
                 vsc_error *err) {
  int rc = vsc_integ_start(d->in, t0, t1, y0, d->sp.rtol * scale * d->tol_factor, d->atol_s, d->rest, slot, err);
  if (rc == VSC_OK) {
    rc = eval_events(d, t0, y0, ga, err);
  }
  return rc;
}

/* A terminal event at t (t_before: just before it, where the event
 * function still had its old sign): the state there, where it happened,
 * and the report. The system locates it from the state at t after an
 * evaluation at t_before, in one warm start: a fold is told from a failed
 * solve by the margin of the last solve that succeeded (system.h). */
static int instability(vsc_driver *d, vsc_tracker *tr, int ev, double t, double t_before, double *y, vsc_error *err) {
  double g[VSC_MAX_EVENTS];
  double dv = 0.0;
  const double vb = volts(d, t_before, &dv);
  const double v = volts(d, t, &dv);
  vsc_event_site site = {NAN, NAN, 0, 1};
  const double *ys = d->ybuf + d->off;
  warm_save(d);
  int rc = vsc_integ_dense(d->in, t_before, d->ybuf, err);
  if (rc == VSC_OK) {
    d->root_evals++;
    (void)d->sys->ops->events(d->sys->ctx, t_before, vb, dv, ys, g);
    rc = vsc_integ_dense(d->in, t, d->ybuf, err);
  }
  if (rc == VSC_OK && d->sys->ops->locate != NULL && d->sys->ops->locate(d->sys->ctx, ev, v, ys, &site) != 0) {
    rc = fail(err, VSC_ENOEQUIL, "equilibrium solve failed locating an event");
  }
  if (rc == VSC_OK && !site.genuine) {
    rc = fail(err, VSC_ENOCONV,
              "the equilibrium solve failed while the Hessian was still well positive definite (not a fold): "
              "numerical failure");
  }
  if (rc == VSC_OK && tr != NULL) {
    rc = vsc_tracker_instability(tr, d->piece, ev, t, ys, &site, err);
  }
  warm_restore(d);
  if (rc != VSC_OK) {
    return rc;
  }
  memcpy(y, ys, (size_t)d->sys->n * sizeof *y);
  return VSC_INSTABILITY;
}

/* Outputs and reported events (e_ev: which) inside (ta, t_end], in time order. */
static int report(vsc_driver *d, vsc_tracker *tr, const double *t_ev, const int *e_ev, int n_ev, double t_end,
                  vsc_error *err) {
  int i = 0;
  for (;;) {
    const double te = i < n_ev ? t_ev[i] : INFINITY;
    const double to = vsc_tracker_next_time(tr);
    const double t = te < to ? te : to;
    if (!(t <= t_end)) {
      return VSC_OK;
    }
    int rc = state_at(d, t, err);
    if (rc != VSC_OK) {
      return rc;
    }
    warm_save(d);
    if (to <= te) {
      rc = vsc_tracker_output(tr, d->piece, t, d->ybuf + d->off, err);
    } else {
      rc = vsc_tracker_event(tr, d->piece, e_ev[i], t, d->ybuf + d->off, err);
      i++;
    }
    warm_restore(d);
    if (rc != VSC_OK) {
      return rc;
    }
  }
}

/* Sort the times t (and their events e alike). */
static void sort_times(double *t, int *e, int n) {
  for (int i = 1; i < n; i++) {
    for (int j = i; j > 0 && t[j] < t[j - 1]; j--) {
      const double x = t[j];
      t[j] = t[j - 1];
      t[j - 1] = x;
      const int k = e[j];
      e[j] = e[j - 1];
      e[j - 1] = k;
    }
  }
}

/* The events of the step [ta, tb] (event functions ga, gb at its ends):
 * the earliest stop (an instability or a formulation switch: *ev_stop,
 * -1 for none, located at *t_stop, *t_before just before it) and the
 * reported events (with report). A stop's own evaluation can hide another
 * event (a failed equilibrium solve past a fold reports the other
 * functions as +1): the functions are evaluated again just before the
 * stop, and what changed sign before it is located there. */
static int find_events(vsc_driver *d, const vsc_tracker *tr, double ta, double tb, const double *ga, const double *gb,
                       double *t_stop, double *t_before, int *ev_stop, double *t_rep, int *e_rep, int *n_rep,
                       vsc_error *err) {
  int located[VSC_MAX_EVENTS] = {0};
  double g_mid[VSC_MAX_EVENTS];
  double t_hi = tb;
  const double *g_hi = gb;
  const int report = tr != NULL;
  /* the minima (the strain rate rising through 0) when the tracker wants them */
  const int minima = tr != NULL && tr->track_minima;
  for (int pass = 0; pass <= d->n_ev; pass++) {
    int found = 0;
    for (int e = 0; e < d->n_ev; e++) {
      const int rising = minima && e == VSC_EVENT_DSTRAIN && ga[e] < 0.0 && g_hi[e] >= 0.0;
      if (located[e] || (!(ga[e] > 0.0 && g_hi[e] <= 0.0) && !rising) || (d->role[e] == EV_REPORT && !report)) {
        continue;
      }
      double t_root = t_hi;
      double t_b = ta;
      const int rc = locate(d, e, ta, t_hi, g_hi[e], &t_root, &t_b, err);
      if (rc != VSC_OK) {
        return rc;
      }
      located[e] = 1;
      found = 1;
      if (d->role[e] == EV_REPORT) {
        e_rep[*n_rep] = rising ? VSC_TRACK_MINIMUM : e;
        t_rep[(*n_rep)++] = t_root;
      } else if (t_root < *t_stop) {
        *t_stop = t_root;
        *t_before = t_b;
        *ev_stop = e;
      }
    }
    if (!found || *ev_stop < 0 || !(*t_before > ta)) {
      return VSC_OK;
    }
    int rc = state_at(d, *t_before, err);
    if (rc == VSC_OK) {
      rc = eval_events(d, *t_before, d->ybuf, g_mid, err);
    }
    if (rc != VSC_OK) {
      return rc;
    }
    t_hi = *t_before;
    g_hi = g_mid;
  }
  return VSC_OK;
}

/* One step towards the piece's end t1 and what happens in it: the outputs
 * and reported events to the tracker, a stop (VSC_INSTABILITY, y the state
 * there) or a formulation switch (the integration restarted there). ga:
 * the event functions at the step's start, updated to its end. */
static int one_step(vsc_driver *d, vsc_tracker *tr, double t1, double *y, double scale, double *ga, vsc_error *err) {
  const vsc_system *sys = d->sys;
  double gb[VSC_MAX_EVENTS];
  const double ta = vsc_integ_t(d->in);
  int rc;
  if ((rc = vsc_integ_step(d->in, err)) != VSC_OK) {
    /* a failed step at the stiffening limit (an overdriven membrane with
     * inertia, whose stiffness diverges there) is that limit */
    if (tr != NULL && rc == VSC_ESOLVER) {
      vsc_error why;
      memset(&why, 0, sizeof why);
      if (vsc_tracker_failure(tr, d->piece, ta, vsc_integ_y(d->in), &why) == VSC_ELIMIT) {
        *err = why;
        return VSC_ELIMIT;
      }
    }
    return rc;
  }
  if ((rc = check_steps(d, err)) != VSC_OK) {
    return rc;
  }
  const double tb = vsc_integ_t(d->in);
  if ((rc = eval_events(d, tb, vsc_integ_y(d->in), gb, err)) != VSC_OK) {
    return rc;
  }
  /* the first stop (an instability or a formulation switch), and the
   * reported events before it */
  double t_stop = INFINITY;
  double t_stop_before = ta;
  int ev_stop = -1;
  double t_rep[MAX_REPORTS];
  int e_rep[MAX_REPORTS];
  int n_rep = 0;
  if ((rc = find_events(d, tr, ta, tb, ga, gb, &t_stop, &t_stop_before, &ev_stop, t_rep, e_rep, &n_rep, err)) !=
      VSC_OK) {
    return rc;
  }
  sort_times(t_rep, e_rep, n_rep);
  while (n_rep > 0 && t_rep[n_rep - 1] > t_stop) {
    n_rep--;
  }
  if (tr != NULL && (rc = report(d, tr, t_rep, e_rep, n_rep, ev_stop >= 0 ? t_stop : tb, err)) != VSC_OK) {
    return rc;
  }
  if (ev_stop >= 0 && d->role[ev_stop] == EV_TERMINAL) {
    return instability(d, tr, ev_stop, t_stop, t_stop_before, y + d->off, err);
  }
  if (ev_stop < 0) {
    memcpy(ga, gb, VSC_MAX_EVENTS * sizeof *ga);
    return VSC_OK;
  }
  /* formulation switch: restart from the state at the root */
  if ((rc = state_at(d, t_stop, err)) != VSC_OK) {
    return rc;
  }
  double dv = 0.0;
  const double v = volts(d, t_stop, &dv);
  if (sys->ops->restart(sys->ctx, v, d->ybuf + d->off) != 0) {
    return fail(err, VSC_ENOEQUIL, "no equilibrium on the followed branch (equilibrium solve failed)");
  }
  memcpy(y, d->ybuf, (size_t)d->dim * sizeof *y);
  return start(d, t_stop, t1, y, scale, -1, ga, err);
}

/* One piece, from y (the integrator's vector) at its start to its end. */
static int one_piece(vsc_driver *d, int k, int first, double *y, double scale, vsc_tracker *tr, vsc_error *err) {
  const vsc_system *sys = d->sys;
  const vsc_piece pc = vsc_waveform_piece(d->wf, k);
  set_piece(d, k);
  double *ys = y + d->off;
  for (int i = sys->n - sys->n_quad; i < sys->n; i++) {
    ys[i] = 0.0; /* the quadratures restart with the piece */
  }
  int rc;
  if (sys->ops->project != NULL) {
    double dv = 0.0;
    const double v0 = volts(d, pc.t0_s, &dv);
    if (sys->ops->project(sys->ctx, v0, ys) != 0) {
      return fail(err, VSC_ENOEQUIL, "no equilibrium on the followed branch (equilibrium solve failed)");
    }
  }
  double ga[VSC_MAX_EVENTS];
  int slot = -1;
  if (d->n_slots > 0) {
    int k0 = 0;
    int k1 = 0;
    vsc_waveform_cycle_pieces(d->wf, pc.cycle, &k0, &k1);
    slot = k - k0;
  }
  if ((rc = start(d, pc.t0_s, pc.t1_s, y, scale, slot, ga, err)) != VSC_OK) {
    return rc;
  }
  if (tr != NULL) {
    warm_save(d);
    rc = vsc_tracker_piece_start(tr, k, first, ys, err);
    warm_restore(d);
    if (rc != VSC_OK) {
      return rc;
    }
  }
  while (vsc_integ_t(d->in) < pc.t1_s) {
    if ((rc = one_step(d, tr, pc.t1_s, y, scale, ga, err)) != VSC_OK ||
        (tr != NULL && (rc = vsc_tracker_step(tr, k, vsc_integ_t(d->in), err)) != VSC_OK)) {
      return rc;
    }
  }
  memcpy(y, vsc_integ_y(d->in), (size_t)d->dim * sizeof *y);
  if (tr != NULL) {
    warm_save(d);
    rc = vsc_tracker_piece_end(tr, k, ys, err);
    warm_restore(d);
  }
  return rc;
}

int vsc_driver_pieces(vsc_driver *d, int k0, int k1, double *y, double rtol_scale, vsc_tracker *tr, vsc_error *err) {
  for (int i = 0; i < d->n_ctl; i++) {
    d->atol_s[i] = d->atol[i] * rtol_scale * d->tol_factor;
  }
  double *v = malloc((size_t)d->dim * sizeof *v);
  if (v == NULL) {
    return fail(err, VSC_ENOMEM, "out of memory in the integrator");
  }
  v[0] = 0.0;
  memcpy(v + d->off, y, (size_t)d->sys->n * sizeof *y);
  int rc = VSC_OK;
  for (int k = k0; k < k1 && rc == VSC_OK; k++) {
    rc = one_piece(d, k, k == k0, v, rtol_scale, tr, err);
  }
  if (rc == VSC_OK) {
    memcpy(y, v + d->off, (size_t)d->sys->n * sizeof *y);
  } else if (rc == VSC_INSTABILITY) {
    memcpy(y, v + d->off, (size_t)d->sys->n * sizeof *y);
  }
  free(v);
  return rc;
}

const vsc_solver_params *vsc_driver_solver(const vsc_driver *d) { return &d->sp; }
