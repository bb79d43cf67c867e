/* GSL rk8pd (explicit Runge-Kutta Prince-Dormand 8(9), 13 stages) with
 * the step-size loop of GSL's standard control around
 * gsl_odeiv2_step_apply; the step formula is the library's.
 *
 * Error test: max_i |err_i| / (rtol |y_i - rest_i| + atol_i) <= 1 over the
 * first n states only (the quadratures are integrated with the same stages
 * and never tested: docs/numerics.md). Step change as gsl_odeiv2_control
 * standard: h * max(0.2, 0.9 r^(-1/q)) after a rejection, h * min(5,
 * 0.9 r^(-1/(q+1))) when r < 0.5, q the method's order.
 *
 * First step of a piece: the remembered steps (slots, below); else the
 * step the controller wanted at the end of the previous piece (the
 * solution's scale does not change at a waveform's kink, only its
 * derivative); else, for the first piece, the initial-step estimate.
 *
 * Dense output: rk8pd has none, so the state at t inside the last step
 * [t_prev, t_cur] is a side step of length t - t_prev from the accepted
 * step's start (its state and derivative kept), taken by a second rk8pd
 * stepper: the main step sequence never sees it. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "integ_impl.h"

#define SAFETY 0.9
#define MAX_GROW 5.0
#define MAX_SHRINK 0.2
/* stretch of the remembered steps to end on the piece (below) */
#define SLOT_STRETCH 0.08
/* steps remembered per slot (integrator.h) */
#define SLOT_STEPS 128

typedef struct slot_mem {
  int n;                /* steps recorded, 0 .. SLOT_STEPS */
  double h[SLOT_STEPS]; /* step j to try the next time */
} slot_mem;
/* after a recoverable failure of f (e.g. an equilibrium solve past a fold
 * inside a trial step) */
#define FAIL_SHRINK 0.25
/* the smallest step, relative to the piece */
#define H_MIN_REL 1e-13

typedef struct rk_integ {
  vsc_integ base;
  gsl_odeiv2_step *main_step;
  gsl_odeiv2_step *side_step;
  gsl_odeiv2_system gsys;
  int n;   /* error-controlled states */
  int dim; /* n + nq */
  int order;
  double t1;           /* end of the piece */
  double h;            /* next step to try */
  double h_acc, e_acc; /* the last accepted step and its error (predictive control) */
  double carry;        /* the step the controller wanted at the last piece's end, 0 before the first */
  slot_mem *slots;     /* n_slots */
  int n_slots;
  int slot;          /* of the piece being integrated, -1 for none */
  int j;             /* steps accepted since the start */
  int slot_n;        /* what the slot held at the start */
  double slot_scale; /* the remembered steps stretched to end on the piece's end */
  double rtol;
  double *y, *f;       /* state and f at t */
  double *yp, *fp;     /* at t_prev */
  double *ytry, *yerr; /* trial step */
  double *atol, *rest; /* n each */
  int f_rc;            /* status of the last failed f */
} rk_integ;

static int gsl_f(double t, const double y[], double dydt[], void *params) {
  rk_integ *r = params;
  r->base.f_evals++;
  const int rc = r->base.p.f(r->base.p.user, t, y, dydt);
  if (rc != 0) {
    r->f_rc = rc;
    return GSL_EFAILED;
  }
  return GSL_SUCCESS;
}

/* max_i |e_i| / (rtol |y_i - rest_i| + atol_i) over the controlled states
 * (atol_i at least the rounding of y_i: integrator.h) */
static double wnorm(const rk_integ *r, const double *e, const double *y) {
  double m = 0.0;
  for (int i = 0; i < r->n; i++) {
    const double d = r->rtol * fabs(y[i] - r->rest[i]) + fmax(r->atol[i], VSC_INTEG_ROUNDING * fabs(y[i]));
    const double q = fabs(e[i]) / d;
    m = q > m ? q : m;
  }
  return m;
}

/* x^(1/q): three square roots for rk8pd's q = 8 */
static double root_q(double x, int q) { return q == 8 ? sqrt(sqrt(sqrt(x))) : pow(x, 1.0 / q); }

static int fail(vsc_error *err, int status, const char *msg) { return vsc_error_set(err, status, NULL, "%s", msg); }

static int f_failure(rk_integ *r, vsc_error *err) {
  if (r->f_rc < 0) {
    return fail(err, VSC_ENOEQUIL, "no equilibrium on the followed branch (equilibrium solve failed)");
  }
  return fail(err, VSC_ESOLVER, "rk8pd: the right-hand side cannot be evaluated for any step size");
}

/* Initial step (Hairer, Norsett & Wanner, Solving ODEs I, II.4), in the
 * error weights of the test. f at (t0, y0) is in r->f. At a state with
 * no scale of its own (at rest, or with f = 0: the seed's start at V = 0)
 * the first guess h0 = 1e-6 of the piece says nothing, and the step is
 * the estimate from the second derivative, h1, instead of Hairer's
 * min(100 h0, h1): 100 h0 started the seed's first ramp at 1e-4 of its
 * length, and the five-fold growth per step (and per cycle, through the
 * remembered steps) took six steps and five cycles to reach the steps the
 * error allows. */
static int initial_step(rk_integ *r, double t0, vsc_error *err) {
  const double len = r->t1 - t0;
  double d0 = 0.0;
  double d1 = 0.0;
  for (int i = 0; i < r->n; i++) {
    const double sc = r->rtol * fabs(r->y[i] - r->rest[i]) + fmax(r->atol[i], VSC_INTEG_ROUNDING * fabs(r->y[i]));
    d0 = fmax(d0, fabs(r->y[i] - r->rest[i]) / sc);
    d1 = fmax(d1, fabs(r->f[i]) / sc);
  }
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 * len : 0.01 * d0 / d1;
  h0 = fmin(h0, len);
  for (int i = 0; i < r->dim; i++) {
    r->ytry[i] = r->y[i] + h0 * r->f[i];
  }
  r->f_rc = 0;
  if (gsl_f(t0 + h0, r->ytry, r->yerr, r) != GSL_SUCCESS) {
    if (r->f_rc < 0) {
      return f_failure(r, err);
    }
    r->h = h0;
    return VSC_OK;
  }
  double d2 = 0.0;
  for (int i = 0; i < r->n; i++) {
    const double sc = r->rtol * fabs(r->y[i] - r->rest[i]) + fmax(r->atol[i], VSC_INTEG_ROUNDING * fabs(r->y[i]));
    d2 = fmax(d2, fabs(r->yerr[i] - r->f[i]) / sc / h0);
  }
  const double dm = fmax(d1, d2);
  const double h1 = dm <= 1e-15 ? fmax(1e-6 * len, 1e-3 * h0) : pow(0.01 / dm, 1.0 / (r->order + 1));
  const int guessed = d0 < 1e-5 || d1 < 1e-5;
  r->h = fmin(guessed ? h1 : fmin(100.0 * h0, h1), len);
  return VSC_OK;
}

static int rk_start(vsc_integ *in, double t0, double t1, const double *y0, double rtol, const double *atol,
                    const double *rest, int slot, vsc_error *err) {
  rk_integ *r = (rk_integ *)in;
  r->slot = slot >= 0 && slot < r->n_slots ? slot : -1;
  r->j = 0;
  r->slot_scale = 1.0;
  r->slot_n = r->slot >= 0 ? r->slots[r->slot].n : 0;
  r->t1 = t1;
  r->rtol = rtol;
  memcpy(r->atol, atol, (size_t)r->n * sizeof *atol);
  memcpy(r->rest, rest, (size_t)r->n * sizeof *rest);
  memcpy(r->y, y0, (size_t)r->dim * sizeof *y0);
  in->t = t0;
  in->t_prev = t0;
  memcpy(r->yp, r->y, (size_t)r->dim * sizeof *r->y);
  /* no gsl_odeiv2_step_reset: rk8pd keeps nothing from one apply to the
   * next (every stage is computed afresh from y and dydt_in) */
  r->h_acc = 0.0;
  r->e_acc = 0.0;
  r->f_rc = 0;
  if (gsl_f(t0, r->y, r->f, r) != GSL_SUCCESS) {
    return f_failure(r, err);
  }
  memcpy(r->fp, r->f, (size_t)r->dim * sizeof *r->f);
  if (!(t1 > t0)) {
    return VSC_OK;
  }
  if (r->slot_n > 0) {
    /* When the remembered steps stop short of the piece's end by a few
     * per cent, they are stretched to end on it (their errors grow by
     * (1 + SLOT_STRETCH)^8 at most) instead of a last sliver of a step. */
    const slot_mem *sm = &r->slots[r->slot];
    double sum = 0.0;
    for (int j = 0; j < r->slot_n; j++) {
      sum += sm->h[j];
    }
    const double gap = (t1 - t0) - sum;
    r->slot_scale = (gap > 0.0 && gap < SLOT_STRETCH * sum) ? (t1 - t0) / sum : 1.0;
    r->h = fmin(sm->h[0] * r->slot_scale, t1 - t0);
    return VSC_OK;
  }
  if (r->carry > 0.0) {
    /* not cut to the piece here: a piece shorter than the step ends in one
     * (rk_step cuts it) and hands the step on uncut, so that a run of short
     * pieces (a csv trace) does not shrink it for the long one after them */
    r->h = r->carry;
    return VSC_OK;
  }
  return initial_step(r, t0, err);
}

/* After an accepted step of size h with error e (last: it ended the
 * piece; planned: as the remembered steps planned it): the step to try
 * next, and the memory of this piece's steps for the next cycle. */
static void after_step(rk_integ *r, double h, double e, int last, int planned) {
  /* The next step from this one's error, and (Gustafsson's predictive
   * controller) from how the error grew since the last accepted step at
   * the last step size: on a ramp whose error keeps growing it shrinks
   * ahead instead of being rejected. */
  const double ek = e > 1e-300 ? root_q(e, r->order) : 0.0;
  double quot = ek / SAFETY;
  if (r->h_acc > 0.0 && r->e_acc > 0.0 && e > 0.0) {
    const double gus = (r->h_acc / h) * (ek * ek / root_q(r->e_acc, r->order)) / SAFETY;
    quot = gus > quot ? gus : quot;
  }
  quot = quot < 1.0 / MAX_GROW ? 1.0 / MAX_GROW : (quot > 1.0 / MAX_SHRINK ? 1.0 / MAX_SHRINK : quot);
  /* for the next piece: the larger of the step planned before the last one
   * was cut to the piece's end and what the last one's error allows */
  r->carry = last ? fmax(r->h, h / quot) : h / quot;
  r->h_acc = h;
  r->e_acc = e > 1e-10 ? e : 1e-10;
  if (r->slot >= 0) {
    /* the step the same piece will try first the next time: this one
     * adjusted by its own error (not at the piece's end, which is cut) */
    slot_mem *sm = &r->slots[r->slot];
    if (last && !planned) {
      sm->n = r->j < SLOT_STEPS ? r->j : SLOT_STEPS;
    } else if (r->j < SLOT_STEPS) {
      /* unstretched (the stretch is applied at every start), from the
       * error the unstretched step would have had, ~ e / s^(q+1) */
      const double en = r->slot_scale == 1.0 ? e : e / pow(r->slot_scale, r->order + 1);
      const double g = en > 1e-300 ? SAFETY / root_q(en, r->order) : MAX_GROW;
      sm->h[r->j] = h / r->slot_scale * (g > MAX_GROW ? MAX_GROW : (g < MAX_SHRINK ? MAX_SHRINK : g));
      if (last) {
        sm->n = r->j + 1;
      }
    }
  }
  r->j++;
  if (!last) {
    /* next: what this piece's next step was worth last time, else the
     * controller's */
    r->h = (r->slot >= 0 && r->j < r->slot_n && r->j < SLOT_STEPS) ? r->slots[r->slot].h[r->j] * r->slot_scale
                                                                   : h / quot;
  }
}

static int rk_step(vsc_integ *in, vsc_error *err) {
  rk_integ *r = (rk_integ *)in;
  const double t = in->t;
  const double len = r->t1 - t;
  if (!(len > 0.0)) {
    return fail(err, VSC_ESOLVER, "rk8pd: step requested at the end of the piece");
  }
  const double hmin = H_MIN_REL * fmax(fabs(t), fabs(r->t1));
  double h = r->h;
  for (;;) {
    int last = 0;
    int planned = 0; /* the last step as planned (the remembered steps stretched), not cut */
    if (h >= len * (1.0 - 1e-12)) {
      planned = h <= len * (1.0 + 1e-9);
      h = len;
      last = 1;
    }
    memcpy(r->ytry, r->y, (size_t)r->dim * sizeof *r->y);
    r->f_rc = 0;
    const int s = gsl_odeiv2_step_apply(r->main_step, t, h, r->ytry, r->yerr, r->f, NULL, &r->gsys);
    if (s != GSL_SUCCESS) {
      if (r->f_rc < 0) {
        return f_failure(r, err);
      }
      h *= FAIL_SHRINK;
      if (h < hmin) {
        return f_failure(r, err);
      }
      continue;
    }
    const double e = wnorm(r, r->yerr, r->ytry);
    if (!(e <= 1.0)) {
      const double fac = isfinite(e) ? SAFETY / root_q(e, r->order) : MAX_SHRINK;
      h *= fac < MAX_SHRINK ? MAX_SHRINK : fac;
      if (h < hmin) {
        return fail(err, VSC_ESOLVER, "rk8pd: step size below the smallest step (the solution is not smooth)");
      }
      continue;
    }
    /* accepted */
    double *tmp = r->yp;
    r->yp = r->y;
    r->y = r->ytry;
    r->ytry = tmp;
    tmp = r->fp;
    r->fp = r->f;
    r->f = tmp;
    in->t_prev = t;
    in->t = last ? r->t1 : t + h;
    in->steps++;
    r->f_rc = 0;
    if (gsl_f(in->t, r->y, r->f, r) != GSL_SUCCESS) {
      return f_failure(r, err);
    }
    after_step(r, h, e, last, planned);
    return VSC_OK;
  }
}

static const double *rk_y(const vsc_integ *in) { return ((const rk_integ *)in)->y; }

static int rk_dense(vsc_integ *in, double t, double *y, vsc_error *err) {
  rk_integ *r = (rk_integ *)in;
  if (t == in->t) {
    memcpy(y, r->y, (size_t)r->dim * sizeof *y);
    return VSC_OK;
  }
  memcpy(y, r->yp, (size_t)r->dim * sizeof *y);
  if (t == in->t_prev) {
    return VSC_OK;
  }
  if (!(t > in->t_prev && t < in->t)) {
    return fail(err, VSC_ESOLVER, "rk8pd: dense output requested outside the last step");
  }
  double *e = r->yerr; /* free between steps */
  r->f_rc = 0;
  if (gsl_odeiv2_step_apply(r->side_step, in->t_prev, t - in->t_prev, y, e, r->fp, NULL, &r->gsys) != GSL_SUCCESS) {
    return f_failure(r, err);
  }
  return VSC_OK;
}

static void rk_free(vsc_integ *in) {
  rk_integ *r = (rk_integ *)in;
  if (r->main_step) {
    gsl_odeiv2_step_free(r->main_step);
  }
  if (r->side_step) {
    gsl_odeiv2_step_free(r->side_step);
  }
  free(r->y);
  free(r->f);
  free(r->yp);
  free(r->fp);
  free(r->ytry);
  free(r->yerr);
  free(r->atol);
  free(r->rest);
  free(r->slots);
  free(r);
}

static int rk_set_slots(vsc_integ *in, int slots, vsc_error *err) {
  rk_integ *r = (rk_integ *)in;
  free(r->slots);
  r->slots = NULL;
  r->n_slots = 0;
  if (slots > 0) {
    r->slots = calloc((size_t)slots, sizeof *r->slots);
    if (r->slots == NULL) {
      return fail(err, VSC_ENOMEM, "out of memory allocating the integrator");
    }
    r->n_slots = slots;
  }
  r->carry = 0.0; /* a new run of pieces */
  return VSC_OK;
}

static const vsc_integ_vt rk_vt = {rk_start, rk_set_slots, rk_step, rk_y, rk_dense, rk_free};

int vsc_integ_rk_new(const vsc_integ_problem *p, vsc_integ **out, vsc_error *err) {
  rk_integ *r = calloc(1, sizeof *r);
  if (r == NULL) {
    return fail(err, VSC_ENOMEM, "out of memory allocating the integrator");
  }
  r->base.vt = &rk_vt;
  r->base.p = *p;
  r->n = p->n;
  r->dim = p->n + p->nq;
  const size_t d = (size_t)r->dim;
  const size_t nn = (size_t)(r->n > 0 ? r->n : 1);
  r->main_step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, d);
  r->side_step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, d);
  r->y = malloc(d * sizeof *r->y);
  r->f = malloc(d * sizeof *r->f);
  r->yp = malloc(d * sizeof *r->yp);
  r->fp = malloc(d * sizeof *r->fp);
  r->ytry = malloc(d * sizeof *r->ytry);
  r->yerr = malloc(d * sizeof *r->yerr);
  r->atol = malloc(nn * sizeof *r->atol);
  r->rest = malloc(nn * sizeof *r->rest);
  if (!r->main_step || !r->side_step || !r->y || !r->f || !r->yp || !r->fp || !r->ytry || !r->yerr || !r->atol ||
      !r->rest) {
    rk_free(&r->base);
    return fail(err, VSC_ENOMEM, "out of memory allocating the integrator");
  }
  r->order = (int)gsl_odeiv2_step_order(r->main_step);
  r->gsys.function = gsl_f;
  r->gsys.jacobian = NULL;
  r->gsys.dimension = d;
  r->gsys.params = r;
  *out = &r->base;
  return VSC_OK;
}
