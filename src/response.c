/* The frequency response (viscodea.h, vsc_response_*; docs/dynamics.md).
 *
 * At every frequency the periodic steady state is the fixed point of the
 * one-period map P of the free states x (the whole state of an inertial
 * model; the dashpot stretches and the charge of a quasi-static one, whose
 * stretch is projected from them), found by Newton's method on
 * F(x) = P(x) - x:
 *   - the Jacobian F' = M - I by forward differences of P (M the monodromy
 *     matrix), updated by Broyden's formula, refreshed when the iteration
 *     stalls; a step from which the period cannot be integrated is halved;
 *   - a converged x is checked as steady.c does: the monodromy by central
 *     differences with the map ten times tighter, and one Newton step with
 *     it must move x by at most CHECK_TOL (weighted); if not, the solve is
 *     repeated with the map tighter, at most LEVELS times. That monodromy
 *     gives the Floquet multipliers (gsl_eigen_nonsymm);
 *   - the next frequency starts from this orbit; an inertial point well
 *     below f0 (f < f0 / QS_SEED_RATIO), or with no previous orbit, from
 *     the quasi-static orbit at its own frequency, found first (the rest
 *     state is a worse start): its slow dashpot states are already those
 *     of the orbit, which a previous frequency's are not, and a Newton step
 *     that moves them far also throws the fast mechanical pair far from its
 *     quasi-static path (Wang et al.'s finite-linear set at 1-3 Hz with
 *     f0 = 851 Hz wandered towards the lock and ran out of steps).
 * Every evaluation of P starts the integrator afresh (vsc_driver_forget):
 * P is a function of x and the tolerance alone, so that the columns of the
 * monodromy matrix, computed on jobs threads each with its own model and
 * driver, give the same numbers for any number of threads.
 *
 * The orbit is then integrated once more, tracked: its extrema (located
 * maxima and minima of the continuous solution), the energies of the cycle,
 * and the strain at RESP_SAMPLES uniform times of the period, taken from the
 * integrator's dense output, from which the mean and the harmonics are the
 * trapezoidal rule: for a smooth periodic integrand it is exact up to the
 * aliasing of harmonics RESP_SAMPLES - k and above.
 *
 * With [inertia], frequencies below f0 / VSC_RESPONSE_QS_RATIO are the
 * quasi-static model's (the inertial force is (f/f0)^2 <= 1e-6 of the
 * elastic one there; integrating the membrane's oscillation at f0 over
 * 1e3 .. 1e6 of its periods per drive period would be the cost). The
 * mechanical pair of multipliers is then the adiabatic estimate
 * exp(integral over the period of Re sigma(t) dt), sigma(t) the eigenvalue
 * of the frozen-coefficient inertial model with the largest imaginary part
 * along the orbit (docs/dynamics.md). */
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "driver.h"
#include "fixed_point.h"
#include "internal.h"
#include "model.h"
#include "parallel.h"
#include "result.h"
#include "system_circular_dyn.h"
#include "tracker.h"
#include "variational.h"
#include "viscodea/viscodea.h"

#define PI_VALUE 3.14159265358979323846
#define MAX_JOBS 256
/* samples of the strain per period for the mean and the harmonics */
#define RESP_SAMPLES 256
/* samples of the frozen-coefficient eigenvalues per period (adiabatic
 * multiplier of the quasi-static points) */
#define ADIABATIC_SAMPLES 32
/* Newton: converged when the next step is below XTOL (weighted norm);
 * stalled when it no longer halves; step halvings when the period cannot
 * be integrated from a trial state */
#define XTOL 1e-9
#define STALL_XTOL 1e-8
#define MAX_ITERS 40
#define HALVINGS 12
/* a Newton step larger than this (weighted) from a Jacobian not computed
 * at the iterate (the previous frequency's, or Broyden's) is first
 * recomputed with a fresh one */
#define TRUST_STEP 1e-2
/* forward and central difference steps, relative to the weights */
#define FD_FORWARD 1e-6
#define FD_CENTRAL 1e-5
/* accuracy check and refinement levels, as steady.c */
#define LEVELS 4
#define REFINE 0.1
#define CHECK_TOL 1e-6
#define RTOL_FLOOR 1e-14
/* the map's tolerance: the run's own (explicit), 100 times tighter (CVODE) */
#define TOL_SCALE_EXPLICIT 1.0
#define TOL_SCALE_CVODE 1e-2
/* the tolerance scale of the tracked period (at most; never below the
 * integrators' floor) */
#define TRACK_TOL_SCALE 1e-3
/* a multiplier counts as outside the unit circle beyond this (the
 * monodromy's difference error is ~1e-8) */
#define FLOQUET_TOL 1e-5
/* an inertial point below f0 / QS_SEED_RATIO starts from the quasi-static
 * orbit at its frequency (above) */
#define QS_SEED_RATIO 30.0

const char *vsc_response_status_name(int status) {
  switch (status) {
  case VSC_RESPONSE_OK:
    return "ok";
  case VSC_RESPONSE_INSTABILITY:
    return "instability";
  case VSC_RESPONSE_NOT_PERIODIC:
    return "not periodic";
  case VSC_RESPONSE_FAILED:
    return "failed";
  default:
    break;
  }
  return "not run";
}

void vsc_response_options_default(vsc_response_options *o) {
  o->jobs = 1;
  o->qs_ratio = 0.0;
  o->progress = NULL;
  o->user = NULL;
}

/* The sine's offset: the bias of the biased form, the mean of the peak
 * forms (peak/2 raised cosine, 0 bipolar). */
static double sine_offset(const vsc_voltage_params *v) {
  if (v->waveform != VSC_WAVE_SINE) {
    return 0.0; /* another waveform: at rest */
  }
  if (vsc_voltage_biased(v)) {
    return isnan(v->offset_V) ? 0.0 : v->offset_V;
  }
  return v->bipolar ? 0.0 : 0.5 * v->peak_V;
}

int vsc_response_natural_frequency(const vsc_config *cfg, double *f0_Hz, vsc_error *err) {
  if (cfg == NULL || f0_Hz == NULL) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_response_natural_frequency: NULL argument");
  }
  *f0_Hz = NAN;
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK || !vsc_config_inertial(cfg)) {
    return rc;
  }
  vsc_gsl_quiet_once();
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
    return vsc_circ_natural_frequency(cfg, sine_offset(&cfg->voltage), f0_Hz, err);
  }
  return vsc_inertial_natural_frequency(cfg, sine_offset(&cfg->voltage), f0_Hz, NULL, err);
}

/* ---- one model and driver per thread ----------------------------------- */

typedef struct worker {
  vsc_model model;
  vsc_driver *d;
  double *full; /* sys.n: the integrator's state */
  long periods; /* maps integrated */
  vsc_error err;
} worker;

/* One frequency's problem: its configuration and waveform, the free states
 * and their weights, the workers. */
typedef struct problem {
  vsc_config cfg;
  vsc_waveform wf;
  int wf_ok;
  int inertial;
  worker *w;
  int n_w;
  int first, n;  /* free states: full[first .. first + n) */
  double *base;  /* sys.n: the state the free ones are put into (its algebraic part a warm start) */
  double *scale; /* n: weights of the norm and difference steps */
  double tol0;   /* the map's tolerance scale at level 0 */
  int k0, k1;    /* the period's pieces */
  int unstable;  /* a map reached a stop event */
  int failed;    /* a map failed */
  vsc_error err; /* the first failure's message */
  /* a large inertial model: the monodromy from the variational equations
   * (variational.h) on a model of its own, and the previous point's
   * monodromy as the first Jacobian */
  int use_var;
  vsc_model var_model;
  vsc_variational var;
  vsc_driver *var_d;
  double *var_full;
  const double *jac_guess; /* n x n, or NULL */
} problem;

static const vsc_system *psys(const problem *p) { return &p->w[0].model.sys; }

static void worker_free(worker *w) {
  vsc_driver_free(w->d);
  vsc_model_free(&w->model);
  free(w->full);
  w->d = NULL;
  w->full = NULL;
}

static void problem_free(problem *p) {
  for (int i = 0; i < p->n_w && p->w; i++) {
    worker_free(&p->w[i]);
  }
  if (p->use_var) {
    vsc_driver_free(p->var_d);
    vsc_variational_free(&p->var);
    vsc_model_free(&p->var_model);
    free(p->var_full);
  }
  free(p->w);
  free(p->base);
  free(p->scale);
  if (p->wf_ok) {
    vsc_waveform_free(&p->wf);
  }
  memset(p, 0, sizeof *p);
}

/* The problem at frequency f: cfg0 driven at f for one cycle, with inertia
 * or its quasi-static limit. */
static int problem_new(problem *p, const vsc_config *cfg0, double f, int inertial, int jobs, vsc_error *err) {
  memset(p, 0, sizeof *p);
  p->cfg = *cfg0;
  p->cfg.voltage.frequency_Hz = f;
  p->cfg.voltage.cycles = 1;
  p->inertial = inertial;
  if (!inertial) {
    p->cfg.inertia.density_kg_per_m3 = NAN;
  }
  int rc = vsc_waveform_init(&p->wf, &p->cfg.voltage, err);
  if (rc != VSC_OK) {
    return rc;
  }
  p->wf_ok = 1;
  vsc_waveform_cycle_pieces(&p->wf, 0, &p->k0, &p->k1);
  p->n_w = jobs;
  p->w = calloc((size_t)jobs, sizeof *p->w);
  if (p->w == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
  }
  for (int i = 0; i < jobs; i++) {
    worker *w = &p->w[i];
    if ((rc = vsc_model_build(&w->model, &p->cfg, &p->wf, 1, err)) != VSC_OK ||
        (rc = vsc_driver_new(&w->model.sys, &p->wf, &p->cfg.solver, w->model.kind, &w->d, err)) != VSC_OK) {
      return rc;
    }
    w->full = calloc((size_t)w->model.sys.n, sizeof *w->full);
    if (w->full == NULL) {
      return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
    }
  }
  const vsc_system *sys = psys(p);
  p->first = sys->n_alg;
  p->n = sys->n - sys->n_quad - sys->n_alg;
  p->base = calloc((size_t)sys->n, sizeof *p->base);
  p->scale = calloc((size_t)(p->n > 0 ? p->n : 1), sizeof *p->scale);
  if (p->base == NULL || p->scale == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
  }
  sys->ops->initial(sys->ctx, p->base);
  for (int j = 0; j < p->n; j++) {
    p->scale[j] = vsc_system_state_scale(sys, p->first + j);
  }
  p->tol0 = p->w[0].model.kind == VSC_INTEG_RK8PD ? TOL_SCALE_EXPLICIT : TOL_SCALE_CVODE;
  /* a large inertial model (the circular membrane): the variational
   * equations, integrated by the explicit method with the model's steps */
  if (inertial && sys->large && p->w[0].model.kind == VSC_INTEG_RK8PD && cfg0->geometry.shape == VSC_SHAPE_CIRCULAR) {
    p->use_var = 1;
    if ((rc = vsc_model_build(&p->var_model, &p->cfg, &p->wf, 0, err)) != VSC_OK ||
        (rc = vsc_variational_new(&p->var, &p->var_model.sys, err)) != VSC_OK ||
        (rc = vsc_driver_new(&p->var.sys, &p->wf, &p->cfg.solver, VSC_INTEG_RK8PD, &p->var_d, err)) != VSC_OK) {
      return rc;
    }
    p->var_full = calloc((size_t)p->var.sys.n, sizeof *p->var_full);
    if (p->var_full == NULL) {
      return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
    }
  }
  return VSC_OK;
}

/* P(x) and the monodromy dP/dx (row-major n x n into m) from the
 * variational equations, piece by piece: M = Phi_k ... Phi_1. 0 or -1
 * (p records the failure). */
static int map_variational(problem *p, const double *x, double *px, double ts, double *m) {
  vsc_error e;
  p->w[0].periods++;
  const int rc = vsc_variational_period(&p->var, p->var_d, p->k0, p->k1, x, p->var_full, ts, px, m, &e);
  if (rc != VSC_OK) {
    if (!p->unstable && !p->failed) {
      p->err = e;
    }
    p->unstable |= rc == VSC_INSTABILITY;
    p->failed |= rc != VSC_INSTABILITY;
    return -1;
  }
  return 0;
}

/* x1 = P(x0) on worker w, at tolerance scale ts; tr (may be NULL) tracks
 * it. Returns VSC_OK, VSC_INSTABILITY (a stop event) or a failure. */
static int map_on(const problem *p, worker *w, const double *x0, double *x1, double ts, vsc_tracker *tr,
                  vsc_error *err) {
  const vsc_system *sys = &w->model.sys;
  memcpy(w->full, p->base, (size_t)sys->n * sizeof *w->full);
  memcpy(w->full + p->first, x0, (size_t)p->n * sizeof *x0);
  for (int i = sys->n - sys->n_quad; i < sys->n; i++) {
    w->full[i] = 0.0;
  }
  int rc = vsc_driver_forget(w->d, err);
  if (rc == VSC_OK) {
    w->periods++;
    rc = vsc_driver_pieces(w->d, p->k0, p->k1, w->full, ts, tr, err);
  }
  if (x1 != NULL) {
    memcpy(x1, w->full + p->first, (size_t)p->n * sizeof *x1);
  }
  return rc;
}

/* F(x) = P(x) - x on the main worker; records a failure in p. 0 or -1. */
static int eval_f(problem *p, const double *x, double *f, double ts) {
  vsc_error e;
  const int rc = map_on(p, &p->w[0], x, f, ts, NULL, &e);
  if (rc != VSC_OK) {
    p->err = e;
    p->unstable = rc == VSC_INSTABILITY;
    p->failed = rc != VSC_INSTABILITY;
    if (p->unstable) {
      snprintf(p->err.message, sizeof p->err.message, "a stop event (%s)",
               psys(p)->n_events > VSC_EVENT_WRINKLE && p->cfg.geometry.shape == VSC_SHAPE_CIRCULAR
                   ? "wrinkling or pull-in"
                   : "pull-in or a runaway");
    }
    return -1;
  }
  for (int j = 0; j < p->n; j++) {
    f[j] -= x[j];
  }
  return 0;
}

/* weighted max-norm */
static double wnorm(const problem *p, const double *dx, const double *x) {
  double m = 0.0;
  for (int j = 0; j < p->n; j++) {
    m = fmax(m, fabs(dx[j]) / fmax(fabs(x[j]), p->scale[j]));
  }
  return m;
}

/* ---- the monodromy matrix by differences, on the workers --------------- */

typedef struct fd_task {
  problem *p;
  int stripe;       /* columns stripe, stripe + n_w, ... */
  const double *x;  /* the point */
  const double *px; /* P(x) (forward differences) */
  double ts;
  int central;
  double *m; /* n x n row-major: dP/dx */
  int rc;
  vsc_error err;
} fd_task;

/* One stripe of columns (task) on the worker of the thread that runs it:
 * P does not depend on the worker (every map starts afresh). */
static void fd_columns(void *ctx, int task, int thread) {
  fd_task *t = (fd_task *)ctx + task;
  problem *p = t->p;
  worker *w = &p->w[thread];
  const int n = p->n;
  double *buf = malloc((size_t)(3 * n) * sizeof *buf);
  if (buf == NULL) {
    t->rc = vsc_error_set(&t->err, VSC_ENOMEM, NULL, "out of memory for the monodromy matrix");
    return;
  }
  double *xp = buf;
  double *pa = buf + n;
  double *pb = buf + 2 * n;
  for (int j = t->stripe; j < n && t->rc == VSC_OK; j += p->n_w) {
    const double h = (t->central ? FD_CENTRAL : FD_FORWARD) * fmax(fabs(t->x[j]), p->scale[j]);
    memcpy(xp, t->x, (size_t)n * sizeof *xp);
    xp[j] = t->x[j] + h;
    t->rc = map_on(p, w, xp, pa, t->ts, NULL, &t->err);
    if (t->rc == VSC_OK && t->central) {
      xp[j] = t->x[j] - h;
      t->rc = map_on(p, w, xp, pb, t->ts, NULL, &t->err);
    }
    if (t->rc != VSC_OK) {
      break;
    }
    for (int i = 0; i < n; i++) {
      t->m[i * n + j] = t->central ? (pa[i] - pb[i]) / (2.0 * h) : (pa[i] - t->px[i]) / h;
    }
  }
  free(buf);
}

/* dP/dx at x into m (row-major n x n): forward differences from px = P(x),
 * or central ones; the columns in n_w stripes on as many threads
 * (parallel.h), one worker each. 0 or -1 (the lowest failing stripe's
 * message in p->err). */
static int monodromy(problem *p, const double *x, const double *px, double ts, int central, double *m) {
  fd_task task[MAX_JOBS];
  const int nt = p->n_w < p->n ? p->n_w : (p->n > 0 ? p->n : 1);
  for (int k = 0; k < nt; k++) {
    task[k] = (fd_task){.p = p, .stripe = k, .x = x, .px = px, .ts = ts, .central = central, .m = m, .rc = VSC_OK};
  }
  vsc_parallel_for(nt, nt, fd_columns, task);
  for (int k = 0; k < nt; k++) {
    if (task[k].rc != VSC_OK) {
      if (!p->unstable && !p->failed) {
        p->err = task[k].err;
      }
      p->unstable |= task[k].rc == VSC_INSTABILITY;
      p->failed |= task[k].rc != VSC_INSTABILITY;
      return -1;
    }
  }
  return 0;
}

/* ---- Newton ----------------------------------------------------------------- */

/* The shooting iteration (fixed_point.h) on F(x) = P(x) - x with the
 * map at the tolerance scale ts, its Jacobian M - I from the monodromy M
 * (by differences on the workers, or the variational equations). */
typedef struct newton {
  vsc_fp_work fp;
  double *m;   /* n x n: the last monodromy */
  double *cf;  /* n: F at the accuracy check's tolerance */
  double *cdx; /* n: the check's Newton step */
  problem *p;
  double ts;
} newton;

static void newton_free(newton *nw) {
  vsc_fp_work_free(&nw->fp);
  free(nw->m);
  free(nw->cf);
}

static int newton_alloc(newton *nw, problem *p) {
  memset(nw, 0, sizeof *nw);
  const int n = p->n;
  const size_t sn = (size_t)(n > 0 ? n : 1);
  nw->p = p;
  nw->m = malloc(sn * sn * sizeof *nw->m);
  nw->cf = malloc(2 * sn * sizeof *nw->cf);
  if (vsc_fp_work_alloc(&nw->fp, n) != 0) {
    free(nw->m);
    free(nw->cf);
    return -1;
  }
  if (nw->m == NULL || nw->cf == NULL) {
    newton_free(nw);
    return -1;
  }
  nw->cdx = nw->cf + sn;
  return 0;
}

/* jac = M - I from m */
static void set_jac(gsl_matrix *jac, const double *m, int n) {
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      gsl_matrix_set(jac, (size_t)i, (size_t)j, m[i * n + j] - (i == j ? 1.0 : 0.0));
    }
  }
}

static int fp_eval(void *ctx, const double *x, double *f) {
  newton *nw = ctx;
  return eval_f(nw->p, x, f, nw->ts);
}

/* The Jacobian at x (f = F(x)): the monodromy by forward differences or
 * the variational equations. */
static int fp_jacobian(void *ctx, const double *x, const double *f, gsl_matrix *jac) {
  newton *nw = ctx;
  problem *p = nw->p;
  const int n = p->n;
  double *px = nw->cdx; /* free until the check */
  for (int i = 0; i < n; i++) {
    px[i] = f[i] + x[i];
  }
  if ((p->use_var ? map_variational(p, x, px, nw->ts, nw->m) : monodromy(p, x, px, nw->ts, 0, nw->m)) != 0) {
    return -1;
  }
  set_jac(jac, nw->m, n);
  return 0;
}

static double fp_size(void *ctx, const double *dx, const double *x) { return wnorm(((newton *)ctx)->p, dx, x); }

static void fp_clear(void *ctx) {
  problem *p = ((newton *)ctx)->p;
  p->failed = 0;
  p->unstable = 0;
}

static const vsc_fp_params shooting = {.max_iters = MAX_ITERS,
                                       .xtol = XTOL,
                                       .stall_xtol = STALL_XTOL,
                                       .ftol = 0.0,
                                       .halvings = HALVINGS,
                                       .trust_step = TRUST_STEP,
                                       .refresh_blocked = 1,
                                       .rearm = 1};

/* Newton-Broyden from x at tolerance scale ts: 1 converged (x the fixed
 * point, f = F there), 0 stalled or failed (p->unstable / p->failed). */
static int newton_solve(newton *nw, double *x, double *f, double ts) {
  problem *p = nw->p;
  const int n = p->n;
  nw->ts = ts;
  if (eval_f(p, x, f, ts) != 0) {
    return 0;
  }
  if (!nw->fp.jac_ok && p->jac_guess != NULL) {
    /* the previous frequency's monodromy: refreshed when it stalls */
    memcpy(nw->m, p->jac_guess, (size_t)n * (size_t)n * sizeof *nw->m);
    set_jac(nw->fp.jac, nw->m, n);
    nw->fp.jac_ok = 1;
    p->jac_guess = NULL;
  }
  const vsc_fp_map map = {.ctx = nw, .eval = fp_eval, .jacobian = fp_jacobian, .size = fp_size, .clear = fp_clear};
  return vsc_fp_solve(&map, &shooting, &nw->fp, x, f, 1);
}

/* The accuracy check of a converged x (steady.c's): the monodromy by
 * central differences and F with the map REFINE times tighter, and the
 * Newton step with them. Returns its weighted size, INFINITY when it
 * cannot be taken, -1 when a map failed. nw->m holds that monodromy. */
static double check(newton *nw, const double *x, double ts) {
  problem *p = nw->p;
  const int n = p->n;
  double *f = nw->cf;
  double *dx = nw->cdx;
  if (p->use_var) {
    /* P and its monodromy in one integration */
    if (map_variational(p, x, f, ts * REFINE, nw->m) != 0) {
      return -1.0;
    }
    for (int i = 0; i < n; i++) {
      f[i] -= x[i];
    }
  } else if (monodromy(p, x, NULL, ts * REFINE, 1, nw->m) != 0 || eval_f(p, x, f, ts * REFINE) != 0) {
    return -1.0;
  }
  set_jac(nw->fp.jac, nw->m, n);
  nw->fp.jac_ok = 1;
  return vsc_fp_newton_step(&nw->fp, f, dx) == 0 ? wnorm(p, dx, x) : INFINITY;
}

/* The fixed point from x (in place): 1 found, 0 not (p says why, *note
 * when it is the accuracy). *ts_out: the tolerance of the checked map. */
static int shoot(newton *nw, double *x, double *f, double *ts_out, char *note, size_t note_n) {
  problem *p = nw->p;
  const double rtol = p->cfg.solver.rtol;
  double err_fp = NAN;
  for (int level = 0; level < LEVELS; level++) {
    const double ts = p->tol0 * pow(REFINE, level);
    *ts_out = ts * REFINE;
    const int more = level + 1 < LEVELS && rtol * ts * REFINE * REFINE >= RTOL_FLOOR;
    const int conv = newton_solve(nw, x, f, ts);
    if (p->unstable || p->failed) {
      return 0;
    }
    if (!conv) {
      if (more) {
        nw->fp.jac_ok = 0;
        continue;
      }
      snprintf(note, note_n, "the shooting iteration did not converge (%d iterations)", nw->fp.iterations);
      return 0;
    }
    err_fp = check(nw, x, ts);
    if (err_fp < 0.0) {
      return 0;
    }
    if (err_fp <= CHECK_TOL) {
      /* the check's Newton step, with the tighter map, is taken: the
       * orbit's start to the accuracy of that map */
      const double *dx = nw->cdx;
      for (int i = 0; i < p->n; i++) {
        x[i] += dx[i];
      }
      return 1;
    }
    if (!more) {
      break;
    }
  }
  snprintf(note, note_n,
           "periodic orbit not determined to accuracy: a tighter integration still moves it by %.2g (weighted)",
           err_fp);
  return 0;
}

/* ---- the orbit's metrics --------------------------------------------------- */

/* Floquet multipliers: the eigenvalues of m (n x n), the largest by
 * modulus into pt; floquet_max their largest modulus. 0 or -1. */
static int multipliers(const double *m, int n, vsc_response_point *pt) {
  pt->n_multipliers = 0;
  pt->floquet_max = 0.0;
  if (n == 0) {
    return 0;
  }
  gsl_matrix *a = gsl_matrix_alloc((size_t)n, (size_t)n);
  gsl_vector_complex *ev = gsl_vector_complex_alloc((size_t)n);
  gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc((size_t)n);
  int rc = -1;
  if (a && ev && w) {
    memcpy(a->data, m, (size_t)n * (size_t)n * sizeof *m);
    if (gsl_eigen_nonsymm(a, ev, w) == 0) {
      rc = 0;
      /* sort by modulus, descending (a few; selection) */
      int used[VSC_MAX_STATES] = {0};
      int *usedp = n <= VSC_MAX_STATES ? used : calloc((size_t)n, sizeof *usedp);
      if (usedp == NULL) {
        rc = -1;
      }
      for (int k = 0; rc == 0 && k < VSC_RESPONSE_MULTIPLIERS && k < n; k++) {
        int best = -1;
        double bm = -1.0;
        for (int i = 0; i < n; i++) {
          const double mod = gsl_complex_abs(gsl_vector_complex_get(ev, (size_t)i));
          if (!usedp[i] && mod > bm) {
            bm = mod;
            best = i;
          }
        }
        usedp[best] = 1;
        const gsl_complex z = gsl_vector_complex_get(ev, (size_t)best);
        pt->multiplier_re[k] = GSL_REAL(z);
        pt->multiplier_im[k] = GSL_IMAG(z);
        pt->n_multipliers++;
        if (k == 0) {
          pt->floquet_max = bm;
        }
      }
      if (usedp != used) {
        free(usedp);
      }
    }
  }
  gsl_matrix_free(a);
  gsl_vector_complex_free(ev);
  gsl_eigen_nonsymm_free(w);
  return rc;
}

/* Insert the multiplier z (modulus order) into pt. */
static void add_multiplier(vsc_response_point *pt, double re, double im) {
  const double mod = hypot(re, im);
  int k = pt->n_multipliers;
  while (k > 0 && hypot(pt->multiplier_re[k - 1], pt->multiplier_im[k - 1]) < mod) {
    k--;
  }
  if (k >= VSC_RESPONSE_MULTIPLIERS) {
    return;
  }
  const int last = pt->n_multipliers < VSC_RESPONSE_MULTIPLIERS ? pt->n_multipliers : VSC_RESPONSE_MULTIPLIERS - 1;
  for (int i = last; i > k; i--) {
    pt->multiplier_re[i] = pt->multiplier_re[i - 1];
    pt->multiplier_im[i] = pt->multiplier_im[i - 1];
  }
  pt->multiplier_re[k] = re;
  pt->multiplier_im[k] = im;
  if (pt->n_multipliers < VSC_RESPONSE_MULTIPLIERS) {
    pt->n_multipliers++;
  }
  pt->floquet_max = fmax(pt->floquet_max, mod);
}

/* A phase in degrees in (-180, 180]. */
static double degrees(double rad) {
  double d = rad * 180.0 / PI_VALUE;
  if (d <= -180.0) {
    d += 360.0;
  }
  return d;
}

/* The column of the history named name, or -1. */
static int column(const vsc_system *sys, const char *name) {
  for (int j = 0; j < sys->n_hist; j++) {
    if (strcmp(sys->hist_names[j], name) == 0) {
      return 2 + j;
    }
  }
  return -1;
}

/* The adiabatic multiplier of the membrane's oscillation along a
 * quasi-static orbit (samples: rows of time, voltage, stretch, xi..,
 * strain, [film voltage, charge]): exp(integral of Re sigma dt), sigma the
 * eigenvalue of the frozen-coefficient inertial model with the largest
 * imaginary part. */
static int adiabatic(const vsc_config *cfg0, const problem *p, const vsc_result *res, double period, double *re,
                     double *im) {
  vsc_inertial_sys is;
  vsc_system sys;
  vsc_config c = p->cfg;
  c.inertia = cfg0->inertia;
  vsc_inertial_system(&is, &c, 0, 0.0, &sys);
  const int n = sys.n;
  gsl_matrix *a = gsl_matrix_alloc((size_t)n, (size_t)n);
  gsl_vector_complex *ev = gsl_vector_complex_alloc((size_t)n);
  gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc((size_t)n);
  double y[VSC_MAX_STATES];
  double y1[VSC_MAX_STATES];
  double f0[VSC_MAX_STATES];
  double f1[VSC_MAX_STATES];
  int rc = (a && ev && w) ? 0 : -1;
  double sum_re = 0.0;
  double sum_im = 0.0;
  const size_t stride = res->samp_rows / ADIABATIC_SAMPLES > 0 ? res->samp_rows / ADIABATIC_SAMPLES : 1;
  size_t count = 0;
  for (size_t r = 0; rc == 0 && r < res->samp_rows; r += stride) {
    const double *row = res->samp + r * res->cols;
    const double t = row[0];
    const double v = row[1];
    y[0] = row[2];
    y[1] = 0.0;
    const int nx = vsc_homog_xi_from_columns(&is.m, row + 3, y + 2);
    if (is.rc) {
      y[is.iu] = row[5 + nx] / is.c0_F; /* the charge column, C */
    }
    if (sys.ops->rhs(&is, t, v, 0.0, y, f0) != 0) {
      rc = -1;
      break;
    }
    for (int j = 0; j < n; j++) {
      memcpy(y1, y, (size_t)n * sizeof *y1);
      const double h = 1e-7 * fmax(fabs(y[j]), j == 1 ? is.omega_ref : 1.0);
      y1[j] += h;
      if (sys.ops->rhs(&is, t, v, 0.0, y1, f1) != 0) {
        rc = -1;
        break;
      }
      for (int i = 0; i < n; i++) {
        gsl_matrix_set(a, (size_t)i, (size_t)j, (f1[i] - f0[i]) / h);
      }
    }
    if (rc != 0 || gsl_eigen_nonsymm(a, ev, w) != 0) {
      rc = -1;
      break;
    }
    int best = 0;
    for (int i = 1; i < n; i++) {
      if (fabs(GSL_IMAG(gsl_vector_complex_get(ev, (size_t)i))) >
          fabs(GSL_IMAG(gsl_vector_complex_get(ev, (size_t)best)))) {
        best = i;
      }
    }
    const gsl_complex z = gsl_vector_complex_get(ev, (size_t)best);
    sum_re += GSL_REAL(z);
    sum_im += fabs(GSL_IMAG(z));
    count++;
  }
  gsl_matrix_free(a);
  gsl_vector_complex_free(ev);
  gsl_eigen_nonsymm_free(w);
  if (rc != 0 || count == 0) {
    return -1;
  }
  /* the trapezoidal rule of a periodic function on a uniform grid */
  const double mod = exp(period * sum_re / (double)count);
  const double phase = fmod(period * sum_im / (double)count, 2.0 * PI_VALUE);
  *re = mod * cos(phase);
  *im = mod * sin(phase);
  return 0;
}

/* Integrate the orbit from x once more, tracked, at tolerance ts: the
 * point's metrics. */
static int orbit_metrics(const vsc_config *cfg0, problem *p, const double *x, double ts, vsc_response_point *pt,
                         vsc_error *err) {
  const vsc_system *sys = psys(p);
  const double period = 1.0 / p->cfg.voltage.frequency_Hz;
  double t_samp[RESP_SAMPLES];
  for (int i = 0; i < RESP_SAMPLES; i++) {
    t_samp[i] = period * (double)i / RESP_SAMPLES;
  }
  vsc_result *res = calloc(1, sizeof *res);
  if (res == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
  }
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  opt.record_profiles = 0;
  opt.sample_times_s = t_samp;
  opt.n_sample_times = RESP_SAMPLES;
  vsc_tracker tr;
  int rc = vsc_tracker_init(&tr, sys, &p->wf, res, &opt, 1, err);
  if (rc != VSC_OK) {
    vsc_result_free(res);
    return rc;
  }
  tr.track_minima = 1;
  rc = map_on(p, &p->w[0], x, NULL, ts, &tr, err);
  const double smin = tr.min_strain;
  vsc_tracker_free(&tr);
  const int col = column(sys, "areal_strain");
  if (rc == VSC_INSTABILITY) {
    const vsc_instability *in = &res->inst;
    pt->status = VSC_RESPONSE_INSTABILITY;
    snprintf(pt->note, sizeof pt->note, "the orbit reaches %s at t = %.6g s of the period (V = %.6g V)",
             in->kind == VSC_INSTAB_RUNAWAY     ? "a runaway (unbounded motion)"
             : in->kind == VSC_INSTAB_WRINKLING ? "wrinkling"
                                                : "the fold (pull-in)",
             in->time_s, in->voltage_V);
    vsc_result_free(res);
    return VSC_OK;
  }
  if (rc != VSC_OK || res->n_cycles != 1 || res->samp_rows != RESP_SAMPLES || col < 0) {
    pt->status = VSC_RESPONSE_FAILED;
    snprintf(pt->note, sizeof pt->note, "integration of the orbit failed: %.200s",
             rc != VSC_OK ? err->message : "incomplete period");
    vsc_result_free(res);
    return VSC_OK;
  }
  const vsc_cycle *c = &res->cycles[0];
  pt->strain_max = c->max_strain;
  pt->strain_min = smin;
  pt->strain_amplitude = 0.5 * (c->max_strain - smin);
  pt->heat_per_cycle_J_per_m3 = c->dissipation_J_per_m3;
  pt->electrical_work_per_cycle_J_per_m3 = c->electrical_work_J_per_m3;
  /* the mean and the harmonics by the trapezoidal rule */
  double mean = 0.0;
  double a[3] = {0.0, 0.0, 0.0};
  double b[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < RESP_SAMPLES; i++) {
    const double s = res->samp[(size_t)i * res->cols + (size_t)col];
    mean += s;
    for (int k = 1; k <= 2; k++) {
      const double ph = 2.0 * PI_VALUE * (double)k * (double)i / RESP_SAMPLES;
      a[k] += s * sin(ph);
      b[k] += s * cos(ph);
    }
  }
  pt->strain_mean = mean / RESP_SAMPLES;
  for (int k = 1; k <= 2; k++) {
    /* s ~ A sin(k w t + phi) = A cos(phi) sin(k w t) + A sin(phi) cos(k w t) */
    const double sa = 2.0 * a[k] / RESP_SAMPLES;
    const double cb = 2.0 * b[k] / RESP_SAMPLES;
    const double amp = hypot(sa, cb);
    const double phase = degrees(atan2(cb, sa));
    if (k == 1) {
      pt->h1_amplitude = amp;
      pt->h1_phase_deg = phase;
    } else {
      pt->h2_amplitude = amp;
      pt->h2_phase_deg = phase;
    }
  }
  if (res->n_snaps > 0) {
    snprintf(pt->note, sizeof pt->note, "%zu snap-through%s per period", res->n_snaps, res->n_snaps > 1 ? "s" : "");
  }
  if (!p->inertial && vsc_config_inertial(cfg0) && cfg0->geometry.shape == VSC_SHAPE_HOMOGENEOUS) {
    double re = 0.0;
    double im = 0.0;
    if (adiabatic(cfg0, p, res, period, &re, &im) == 0) {
      add_multiplier(pt, re, im);
    }
  }
  vsc_result_free(res);
  return VSC_OK;
}

/* ---- guesses between frequencies ---------------------------------------------- */

/* The previous point's orbit, as the start of the next one: the stretch,
 * its rate, the dashpot stretches and the charge of the homogeneous model,
 * the radii, their rates and the dashpots of the circular one (a
 * quasi-static orbit's rates are its own, the circular one's 0); and for a
 * large inertial model the monodromy matrix at the orbit, the next
 * point's first Jacobian. */
typedef struct orbit {
  int valid;
  int inertial;
  int nv, rc; /* homogeneous: viscous states (homog.h) */
  double lam, vel, u;
  double xi[VSC_HOMOG_MAX_VISCOUS];
  int ni, nx; /* circular: interior nodes, dashpot states */
  double *rad, *rate, *cxi;
  double *jac; /* n x n of the large inertial model, or NULL */
  int jac_n;
} orbit;

static void orbit_free(orbit *o) {
  free(o->rad);
  free(o->rate);
  free(o->cxi);
  free(o->jac);
  memset(o, 0, sizeof *o);
}

/* The full model state of p at the orbit's start from x. */
static void full_state(const problem *p, const double *x, double *full) {
  const vsc_system *sys = psys(p);
  memcpy(full, p->base, (size_t)sys->n * sizeof *full);
  memcpy(full + p->first, x, (size_t)p->n * sizeof *x);
}

static int orbit_save_circular(orbit *o, problem *p, const double *x, const double *m) {
  const vsc_system *sys = psys(p);
  const vsc_model *mod = &p->w[0].model;
  const vsc_circ *c = p->inertial ? mod->cd.m : mod->cs.m;
  const int ni = c->ne - 1;
  const int nx = vsc_circ_n_state(c);
  double *full = malloc((size_t)sys->n * sizeof *full);
  if (full == NULL) {
    return -1;
  }
  full_state(p, x, full);
  if (o->ni != ni || o->nx != nx || o->rad == NULL) {
    free(o->rad);
    free(o->rate);
    free(o->cxi);
    o->rad = malloc((size_t)ni * sizeof *o->rad);
    o->rate = malloc((size_t)ni * sizeof *o->rate);
    o->cxi = malloc((size_t)nx * sizeof *o->cxi);
    o->ni = ni;
    o->nx = nx;
  }
  int ok = o->rad && o->rate && o->cxi;
  if (ok && p->inertial) {
    memcpy(o->rad, full, (size_t)ni * sizeof *o->rad);
    memcpy(o->rate, full + ni, (size_t)ni * sizeof *o->rate);
    memcpy(o->cxi, full + 2 * ni, (size_t)nx * sizeof *o->cxi);
  } else if (ok) {
    /* the quasi-static orbit's radii: projected (the reduced form) or
     * solved (the dashpot form) at the start */
    double dv = 0.0;
    const double v0 = vsc_waveform_eval(&p->wf, p->k0, 0.0, &dv);
    vsc_circ_sys *cs = (vsc_circ_sys *)&mod->cs;
    if (cs->reduced) {
      ok = sys->ops->project(sys->ctx, v0, full) == 0;
      memcpy(o->rad, full, (size_t)ni * sizeof *o->rad);
      memcpy(o->cxi, full + ni, (size_t)nx * sizeof *o->cxi);
    } else {
      vsc_circ_eq eq;
      double *r = malloc((size_t)(ni + 2) * sizeof *r);
      ok = r != NULL && vsc_circ_sys_solve(cs, full, v0, r, &eq) == 0;
      if (ok) {
        memcpy(o->rad, r + 1, (size_t)ni * sizeof *o->rad);
      }
      free(r);
      memcpy(o->cxi, full, (size_t)nx * sizeof *o->cxi);
    }
    for (int j = 0; j < ni; j++) {
      o->rate[j] = 0.0;
    }
  }
  free(o->jac);
  o->jac = NULL;
  o->jac_n = 0;
  if (ok && p->use_var && m != NULL) {
    o->jac = malloc((size_t)p->n * (size_t)p->n * sizeof *o->jac);
    if (o->jac != NULL) {
      memcpy(o->jac, m, (size_t)p->n * (size_t)p->n * sizeof *o->jac);
      o->jac_n = p->n;
    }
  }
  free(full);
  return ok ? 0 : -1;
}

static void orbit_save(orbit *o, problem *p, const double *x, const double *m) {
  const vsc_system *sys = psys(p);
  const vsc_model *mod = &p->w[0].model;
  o->valid = 0;
  o->inertial = p->inertial;
  if (p->cfg.geometry.shape == VSC_SHAPE_CIRCULAR) {
    o->valid = orbit_save_circular(o, p, x, m) == 0;
    return;
  }
  double full[VSC_MAX_STATES];
  full_state(p, x, full);
  if (p->inertial) {
    const vsc_inertial_sys *is = &mod->is;
    o->nv = is->m.nv;
    o->rc = is->rc;
    o->lam = full[0];
    o->vel = full[1];
    memcpy(o->xi, full + 2, (size_t)o->nv * sizeof *o->xi);
    o->u = is->rc ? full[is->iu] : 0.0;
  } else {
    const vsc_homog_sys *hs = &mod->hs;
    vsc_homog_sys *hsw = (vsc_homog_sys *)hs;
    o->nv = hs->m.nv;
    o->rc = hs->rc;
    memcpy(o->xi, full + hs->ix, (size_t)o->nv * sizeof *o->xi);
    o->u = hs->rc ? full[hs->iu] : 0.0;
    double dv = 0.0;
    const double v0 = vsc_waveform_eval(&p->wf, p->k0, 0.0, &dv);
    int beyond = 0;
    if (vsc_homog_sys_stretch(hsw, v0, full, &o->lam, &beyond) != 0) {
      return;
    }
    o->vel = 0.0;
    if (hs->ix) {
      /* the reduced form's rate of lambda at the start */
      double ydot[VSC_MAX_STATES];
      full[0] = o->lam;
      if (sys->ops->rhs(sys->ctx, 0.0, v0, dv, full, ydot) == 0) {
        o->vel = ydot[0];
      }
    }
  }
  o->valid = 1;
}

static void orbit_load(const orbit *o, problem *p, double *x) {
  const vsc_model *mod = &p->w[0].model;
  double *full = p->base;
  if (o->valid && p->cfg.geometry.shape == VSC_SHAPE_CIRCULAR) {
    const int ni = o->ni;
    const vsc_circ *c = p->inertial ? mod->cd.m : mod->cs.m;
    if (c->ne - 1 == ni && vsc_circ_n_state(c) == o->nx) {
      if (p->inertial) {
        memcpy(full, o->rad, (size_t)ni * sizeof *full);
        memcpy(full + ni, o->rate, (size_t)ni * sizeof *full);
        memcpy(full + 2 * ni, o->cxi, (size_t)o->nx * sizeof *full);
        if (o->jac != NULL && o->jac_n == p->n && o->inertial) {
          p->jac_guess = o->jac;
        }
      } else if (mod->cs.reduced) {
        memcpy(full, o->rad, (size_t)ni * sizeof *full);
        memcpy(full + ni, o->cxi, (size_t)o->nx * sizeof *full);
      } else {
        memcpy(full, o->cxi, (size_t)o->nx * sizeof *full);
      }
    }
  } else if (o->valid) {
    if (p->inertial) {
      const vsc_inertial_sys *is = &mod->is;
      full[0] = o->lam;
      full[1] = o->vel;
      memcpy(full + 2, o->xi, (size_t)o->nv * sizeof *o->xi);
      if (is->rc) {
        full[is->iu] = o->u;
      }
    } else {
      const vsc_homog_sys *hs = &mod->hs;
      if (hs->ix) {
        full[0] = o->lam;
      }
      memcpy(full + hs->ix, o->xi, (size_t)o->nv * sizeof *o->xi);
      if (hs->rc) {
        full[hs->iu] = o->u;
      }
    }
  }
  memcpy(x, p->base + p->first, (size_t)p->n * sizeof *x);
}

/* ---- one frequency ------------------------------------------------------------ */

static void nan_fields(vsc_response_point *pt) {
  pt->strain_mean = pt->strain_amplitude = pt->strain_max = pt->strain_min = NAN;
  pt->h1_amplitude = pt->h1_phase_deg = pt->h2_amplitude = pt->h2_phase_deg = NAN;
  pt->heat_per_cycle_J_per_m3 = pt->electrical_work_per_cycle_J_per_m3 = NAN;
}

static int one_point(const vsc_config *cfg0, double f, int inertial, int jobs, orbit *prev, vsc_response_point *pt,
                     vsc_error *err) {
  memset(pt, 0, sizeof *pt);
  pt->frequency_Hz = f;
  pt->inertial = inertial;
  pt->floquet_max = NAN;
  nan_fields(pt);
  problem p;
  int rc = problem_new(&p, cfg0, f, inertial, jobs, err);
  newton nw;
  if (rc == VSC_OK && newton_alloc(&nw, &p) != 0) {
    rc = vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
  }
  if (rc != VSC_OK) {
    problem_free(&p);
    return rc;
  }
  const int n = p.n;
  double *x = malloc((size_t)(2 * (n > 0 ? n : 1)) * sizeof *x);
  if (x == NULL) {
    newton_free(&nw);
    problem_free(&p);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory for the response");
  }
  double *fx = x + n;
  orbit_load(prev, &p, x);
  double ts = p.tol0;
  int found = 1;
  if (n > 0) {
    found = shoot(&nw, x, fx, &ts, pt->note, sizeof pt->note);
  }
  pt->periods = 0;
  if (!found) {
    pt->status = p.unstable ? VSC_RESPONSE_INSTABILITY : VSC_RESPONSE_FAILED;
    if (p.unstable || p.failed) {
      snprintf(pt->note, sizeof pt->note, "%s: %.160s",
               p.unstable ? "the iteration's periods reach an instability (no orbit was found)"
                          : "integration of a period failed",
               p.err.message);
    }
    prev->valid = 0;
  } else {
    if (n > 0) {
      pt->map_residual = wnorm(&p, nw.cf, x); /* F at the check's tolerance */
      if (multipliers(nw.m, n, pt) != 0) {
        pt->floquet_max = NAN;
      }
    } else {
      pt->floquet_max = 0.0;
    }
    /* the tracked period tight: its energies are small differences of the
     * charging integrals, which follow the explicit method's estimate */
    const double ts_track = fmax(fmin(ts, TRACK_TOL_SCALE), RTOL_FLOOR / p.cfg.solver.rtol);
    rc = orbit_metrics(cfg0, &p, x, ts_track, pt, err);
    if (rc == VSC_OK && pt->status == VSC_RESPONSE_OK && pt->floquet_max > 1.0 + FLOQUET_TOL) {
      pt->status = VSC_RESPONSE_NOT_PERIODIC;
      snprintf(pt->note, sizeof pt->note,
               "the orbit of the drive's period is unstable: a Floquet multiplier of modulus %.6g (%.6g%+.6gi)",
               pt->floquet_max, pt->multiplier_re[0], pt->multiplier_im[0]);
    }
    if (pt->status != VSC_RESPONSE_OK) {
      nan_fields(pt);
    }
    if (pt->status == VSC_RESPONSE_OK || pt->status == VSC_RESPONSE_NOT_PERIODIC) {
      orbit_save(prev, &p, x, n > 0 ? nw.m : NULL);
    } else {
      prev->valid = 0;
    }
  }
  for (int i = 0; i < p.n_w; i++) {
    vsc_stats st;
    vsc_driver_stats(p.w[i].d, &st);
    pt->periods += (int)p.w[i].periods;
    pt->steps += st.steps;
  }
  free(x);
  newton_free(&nw);
  problem_free(&p);
  return rc;
}

int vsc_response_run(const vsc_config *cfg, const double *freq, size_t n, const vsc_response_options *opt,
                     vsc_response_point *out, vsc_error *err) {
  vsc_error local;
  if (err == NULL) {
    err = &local;
  }
  memset(err, 0, sizeof *err);
  if (cfg == NULL || (n > 0 && (freq == NULL || out == NULL))) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_response_run: NULL argument");
  }
  vsc_response_options o;
  vsc_response_options_default(&o);
  if (opt) {
    o = *opt;
  }
  if (o.jobs < 1 || o.jobs > MAX_JOBS) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_response_run: jobs = %d: expected 1 to %d", o.jobs, MAX_JOBS);
  }
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (cfg->voltage.waveform != VSC_WAVE_SINE) {
    return vsc_error_set(err, VSC_EINVAL, "voltage.waveform",
                         "voltage.waveform = %s: the frequency response needs a sine (waveform = sine, with "
                         "offset and amplitude, or peak)",
                         vsc_waveform_name(cfg->voltage.waveform));
  }
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR && cfg->circuit.resistance_ohm > 0.0) {
    return vsc_error_set(err, VSC_EINVAL, "circuit.resistance",
                         "circuit.resistance > 0 is available for geometry.shape = homogeneous only");
  }
  for (size_t i = 0; i < n; i++) {
    if (!(freq[i] > 0.0) || !isfinite(freq[i])) {
      return vsc_error_set(err, VSC_EINVAL, NULL, "frequency %zu = %g Hz: must be a finite number > 0", i, freq[i]);
    }
  }
  vsc_gsl_quiet_once();
  double f0 = NAN;
  if (vsc_config_inertial(cfg) && vsc_response_natural_frequency(cfg, &f0, NULL) != VSC_OK) {
    f0 = NAN; /* no equilibrium at the offset: every point with inertia */
  }
  for (size_t i = 0; i < n; i++) {
    memset(&out[i], 0, sizeof out[i]);
    out[i].frequency_Hz = freq[i];
    out[i].status = VSC_RESPONSE_NOT_RUN;
    out[i].floquet_max = NAN;
    nan_fields(&out[i]);
  }
  orbit prev;
  memset(&prev, 0, sizeof prev);
  const double ratio = o.qs_ratio > 0.0                            ? o.qs_ratio
                       : cfg->geometry.shape == VSC_SHAPE_CIRCULAR ? VSC_RESPONSE_QS_RATIO_CIRCULAR
                                                                   : VSC_RESPONSE_QS_RATIO;
  for (size_t i = 0; i < n; i++) {
    const int inertial = vsc_config_inertial(cfg) && !(freq[i] < f0 / ratio);
    if (inertial && (freq[i] < f0 / QS_SEED_RATIO || !prev.valid)) {
      /* the quasi-static orbit at this frequency as the start (above); its
       * cost counts in the point's */
      vsc_response_point seed;
      rc = one_point(cfg, freq[i], 0, o.jobs, &prev, &seed, err);
      if (rc != VSC_OK) {
        break;
      }
      rc = one_point(cfg, freq[i], 1, o.jobs, &prev, &out[i], err);
      out[i].periods += seed.periods;
      out[i].steps += seed.steps;
    } else {
      rc = one_point(cfg, freq[i], inertial, o.jobs, &prev, &out[i], err);
    }
    if (rc != VSC_OK) {
      break;
    }
    if (!inertial && vsc_config_inertial(cfg) && out[i].status == VSC_RESPONSE_OK && out[i].note[0] == '\0') {
      /* what the quasi-static limit leaves out, when it is more than 1e-6 */
      const double q = (freq[i] / f0) * (freq[i] / f0);
      const int circular = cfg->geometry.shape == VSC_SHAPE_CIRCULAR;
      if (q > 1e-6 || circular) {
        snprintf(out[i].note, sizeof out[i].note,
                 "quasi-static limit: the inertial force is (f/f0)^2 = %.2g of the elastic one%s", q,
                 circular ? "; the radial modes' multipliers are not in floquet_max" : "");
      }
    }
    if (o.progress && o.progress(i + 1, n, o.user) != 0) {
      break;
    }
  }
  orbit_free(&prev);
  return rc;
}
