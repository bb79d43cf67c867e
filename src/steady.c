/* Limit cycle: fixed point of the one-cycle map P of the state.
 *
 * Small systems (the homogeneous model): Newton on F(x) = P(x) - x over
 * the free states x (the dashpot stretches and the charge; lambda of the
 * index-reduced formulation is projected from them at the cycle's start,
 * sys->n_alg), with P integrated at the run's own accuracy. The Jacobian
 * of F starts from a secant: the run's last two cycle ends (x_prev ->
 * x_guess = P(x_prev)) already give one, so for one free state the first
 * Newton step is Aitken's extrapolation and costs no extra cycle; for
 * more, forward differences of P. Later iterates update it by Broyden's
 * rank-one secant formula (the scalar secant method for one branch);
 * differences replace it when the iteration stalls.
 *
 * The map contracts slowly when tau >> period, which amplifies the
 * integration error of P in the fixed point by 1/(1 - P'), and that can
 * exceed any fixed tolerance (tau / period = 3e7: the map is the identity
 * to 3e-8). So a converged fixed point is checked: one Newton step with P
 * integrated ten times tighter must move it by less than
 * STEADY_MAX_REL_ERROR. If not, or if the iteration stalls at the noise
 * floor of P, the solve is repeated from there with P ten times tighter,
 * at most STEADY_LEVELS times and never below the tolerance the
 * integrators can honour; past that the limit cycle is reported as not
 * found, with the reason, rather than as an inaccurate number. The
 * checking cycle is tracked: its metrics are the limit cycle's.
 *
 * Large systems (the circular model: a viscous state per element) use
 * Anderson acceleration of y <- P(y) (below). */
#include "steady.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixed_point.h"
#include "variational.h"
#include "viscodea/viscodea.h"

#define STEADY_MAX_ITERS 40
#define FD_REL_STEP 1e-6
/* converged: the next Newton step below STEADY_XTOL of the state (it is
 * taken without evaluating the map there), or the map's residual below
 * STEADY_FTOL of it */
#define STEADY_XTOL 1e-9
#define STEADY_FTOL 1e-14
/* stalled at the noise floor of P: the step no longer halves; accepted
 * for the accuracy check when already below STEADY_STALL_XTOL */
#define STEADY_STALL_XTOL 1e-8
/* a Newton step from which the map cannot be integrated is halved */
#define STEADY_HALVINGS 6
/* Accuracy check and refinement (see above): each level integrates P ten
 * times tighter; a fixed point is accepted when a Newton step with a map
 * ten times tighter still moves it by at most STEADY_MAX_REL_ERROR of its
 * size (~1e-6 in the strain). RTOL_FLOOR: the smallest relative tolerance
 * asked of the integrators (a few hundred units of rounding). */
#define STEADY_LEVELS 4
#define STEADY_REFINE 0.1
#define STEADY_MAX_REL_ERROR 1e-6
#define STEADY_RTOL_FLOOR 1e-14
/* Large states: Anderson acceleration of the fixed-point iteration
 * y <- P(y), one cycle per iteration, with the last AA_DEPTH differences;
 * for a linear map this is equivalent to GMRES on (P' - I). */
#define AA_DEPTH 6
#define AA_MAX_ITERS 80
/* Stop when max |P(y) - y| <= AA_TOL max |y|, the map integrated at
 * AA_TOL_SCALE times the run's tolerance (relative tolerance 1e-10 at the
 * default), so its noise is about AA_TOL; the fixed point then agrees with
 * a 300-cycle run at the same tolerance to 5e-10 in strain
 * (tests/test_circular.c). */
#define AA_TOL 1e-9
#define AA_TOL_SCALE 1e-2

/* The monodromy of a large system with a Jacobian (sys->jac_apply) from
 * its variational equations: the wrapper, its own driver (the explicit
 * method), work. */
typedef struct var_map {
  vsc_variational v;
  vsc_driver *d;
  double *full; /* v.sys.n */
  double *px;   /* n */
  double *m;    /* n x n */
} var_map;

typedef struct map_ctx {
  vsc_driver *d;
  const vsc_system *sys;
  const vsc_waveform *wf;
  double tol_scale;
  double *full;        /* sys->n: the integrator's state (model, then quadratures) */
  const double *base;  /* sys->n: the states fixed by projection (and the rest) */
  int first, n;        /* free states: full[first .. first + n) */
  int unstable;        /* the map reached a fold */
  int failed;          /* the integration failed */
  int evals;           /* cycles of the map */
  const double *scale; /* n: a step's size is max |dx_j| / max(|x_j|, scale_j); NULL: max |dx| / max |x| */
  var_map *var;        /* the Jacobian from the variational equations; NULL: by differences */
  vsc_error err;
} map_ctx;

static int n_model(const vsc_system *sys) { return sys->n - sys->n_quad; }

/* x1 = P(x0) over the free states; tr (may be NULL) tracks the cycle. */
static int eval_map(map_ctx *mc, const double *x0, double *x1, vsc_tracker *tr) {
  memcpy(mc->full, mc->base, (size_t)mc->sys->n * sizeof *mc->full);
  memcpy(mc->full + mc->first, x0, (size_t)mc->n * sizeof *x0);
  for (int i = n_model(mc->sys); i < mc->sys->n; i++) {
    mc->full[i] = 0.0;
  }
  int k0 = 0;
  int k1 = 0;
  vsc_waveform_cycle_pieces(mc->wf, 0, &k0, &k1);
  mc->evals++;
  const int rc = vsc_driver_pieces(mc->d, k0, k1, mc->full, mc->tol_scale, tr, &mc->err);
  memcpy(x1, mc->full + mc->first, (size_t)mc->n * sizeof *x1);
  if (rc == VSC_INSTABILITY) {
    mc->unstable = 1;
    return -1;
  }
  if (rc != VSC_OK) {
    mc->failed = 1;
    return -1;
  }
  return 0;
}

/* F(x) = P(x) - x */
static int eval_f(map_ctx *mc, const double *x, double *f, vsc_tracker *tr) {
  if (eval_map(mc, x, f, tr) != 0) {
    return -1;
  }
  for (int i = 0; i < mc->n; i++) {
    f[i] -= x[i];
  }
  return 0;
}

/* Forward-difference Jacobian of F at x (f = F(x)). */
static int fd_jacobian(map_ctx *mc, const double *x, const double *f, gsl_matrix *jac, double *xt, double *ft) {
  const int n = mc->n;
  for (int j = 0; j < n; j++) {
    memcpy(xt, x, (size_t)n * sizeof *x);
    const double h = FD_REL_STEP * fmax(fabs(x[j]), 1.0);
    xt[j] += h;
    if (eval_f(mc, xt, ft, NULL) != 0) {
      return -1;
    }
    for (int i = 0; i < n; i++) {
      gsl_matrix_set(jac, (size_t)i, (size_t)j, (ft[i] - f[i]) / h);
    }
  }
  return 0;
}

/* The map of the Newton-Broyden iteration (fixed_point.h). */
static int fp_eval(void *ctx, const double *x, double *f) { return eval_f(ctx, x, f, NULL); }

/* F' = M - I, M the monodromy from the variational equations. */
static int var_jacobian(map_ctx *mc, const double *x, gsl_matrix *jac) {
  var_map *vm = mc->var;
  int k0 = 0;
  int k1 = 0;
  vsc_waveform_cycle_pieces(mc->wf, 0, &k0, &k1);
  mc->evals++;
  const int rc = vsc_variational_period(&vm->v, vm->d, k0, k1, x, vm->full, mc->tol_scale, vm->px, vm->m, &mc->err);
  if (rc != VSC_OK) {
    mc->unstable |= rc == VSC_INSTABILITY;
    mc->failed |= rc != VSC_INSTABILITY;
    return -1;
  }
  const int n = mc->n;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      gsl_matrix_set(jac, (size_t)i, (size_t)j, vm->m[(size_t)i * (size_t)n + (size_t)j] - (i == j ? 1.0 : 0.0));
    }
  }
  return 0;
}

static int fp_jacobian(void *ctx, const double *x, const double *f, gsl_matrix *jac) {
  map_ctx *mc = ctx;
  if (mc->var != NULL) {
    return var_jacobian(mc, x, jac);
  }
  double xt[VSC_MAX_STATES];
  double ft[VSC_MAX_STATES];
  return fd_jacobian(mc, x, f, jac, xt, ft);
}

/* the step relative to the state (or weighted by each state's scale) */
static double fp_size(void *ctx, const double *dx, const double *x) {
  const map_ctx *mc = ctx;
  if (mc->scale != NULL) {
    double m = 0.0;
    for (int j = 0; j < mc->n; j++) {
      m = fmax(m, fabs(dx[j]) / fmax(fabs(x[j]), mc->scale[j]));
    }
    return m;
  }
  const double step = vsc_fp_vmax(dx, mc->n);
  const double xm = vsc_fp_vmax(x, mc->n);
  return xm > 0.0 ? step / xm : (step > 0.0 ? INFINITY : 0.0);
}

static void fp_clear(void *ctx) {
  map_ctx *mc = ctx;
  mc->failed = 0;
  mc->unstable = 0;
}

static const vsc_fp_params newton = {.max_iters = STEADY_MAX_ITERS,
                                     .xtol = STEADY_XTOL,
                                     .stall_xtol = STEADY_STALL_XTOL,
                                     .ftol = STEADY_FTOL,
                                     .halvings = STEADY_HALVINGS,
                                     .trust_step = INFINITY,
                                     .refresh_blocked = 0,
                                     .rearm = 0};

/* The cycle's metrics into the steady state. */
static void steady_from_cycle(vsc_steady *out, const vsc_cycle *c) {
  out->max_strain = c->max_strain;
  out->time_of_max_s = c->time_of_max_s;
  out->residual_strain = c->residual_strain;
  out->dissipation_J_per_m3 = c->dissipation_J_per_m3;
  out->electrical_work_J_per_m3 = c->electrical_work_J_per_m3;
  out->resistor_heat_J_per_m3 = c->resistor_heat_J_per_m3;
  out->film_peak_V = c->film_peak_V;
}

/* One tracked cycle from the free state x at the map's tolerance: its
 * metrics are the limit cycle's; a failure means there is no usable limit
 * cycle (out->found = 0). F, when not NULL, receives P(x) - x. */
static int tracked_cycle(map_ctx *mc, const double *x, double *f, vsc_steady *out) {
  vsc_cycle c;
  memset(&c, 0, sizeof c);
  vsc_tracker tr;
  double *scratch = f ? NULL : malloc((size_t)(mc->n > 0 ? mc->n : 1) * sizeof *scratch);
  if ((f == NULL && scratch == NULL) || vsc_tracker_init_one(&tr, mc->sys, mc->wf, &c, &mc->err) != VSC_OK) {
    free(scratch);
    mc->failed = 1;
    return -1;
  }
  const int rc = eval_f(mc, x, f ? f : scratch, &tr);
  const int done = tr.one_done;
  vsc_tracker_free(&tr);
  free(scratch);
  if (rc != 0 || !done) {
    out->found = 0;
    snprintf(out->note, sizeof out->note, "%s",
             mc->unstable ? "no limit cycle: the periodic state reaches the instability"
                          : "integration of the limit cycle failed");
    return -1;
  }
  steady_from_cycle(out, &c);
  return 0;
}

/* ---- small systems --------------------------------------------------------- */

/* The secant through the run's last cycle: F(x_prev) = x - x_prev (the run
 * computed P(x_prev) = x) and F(x), evaluated into f; the Jacobian as
 * Broyden's update of -I with it, which for one free state is the secant
 * itself. Returns -1 when the map cannot be evaluated. */
static int secant_from_run(map_ctx *mc, const double *x, const double *x_prev, double *f, vsc_fp_work *w) {
  const int n = mc->n;
  if (eval_f(mc, x, f, NULL) != 0) {
    return -1;
  }
  double dx[VSC_MAX_STATES];
  double df[VSC_MAX_STATES];
  for (int i = 0; i < n; i++) {
    dx[i] = x[i] - x_prev[i];
    df[i] = f[i] - dx[i]; /* F(x) - F(x_prev) */
  }
  gsl_matrix_set_identity(w->jac);
  gsl_matrix_scale(w->jac, -1.0);
  vsc_fp_broyden(w->jac, dx, df, n);
  w->jac_ok = 1;
  for (int i = 0; i < n * n; i++) {
    w->jac_ok = w->jac_ok && isfinite(w->jac->data[i]);
  }
  return 0;
}

/* The accuracy check of a converged x: one Newton step with the map ten
 * times tighter (that cycle tracked: the limit cycle's metrics into out).
 * Returns the step's size, INFINITY when it cannot be taken, -1 when the
 * map cannot be evaluated. */
static double check_fixed_point(map_ctx *mc, const double *x, const double *f, vsc_fp_work *w, vsc_steady *out) {
  if (!w->jac_ok) {
    if (fp_jacobian(mc, x, f, w->jac) != 0) {
      return -1.0;
    }
    w->jac_ok = 1;
  }
  const double scale = mc->tol_scale;
  mc->tol_scale = scale * STEADY_REFINE;
  double *ft = w->work; /* free between solves */
  double *dx = w->work + mc->n;
  const int rc = tracked_cycle(mc, x, ft, out);
  mc->tol_scale = scale;
  if (rc != 0) {
    return -1.0;
  }
  return vsc_fp_newton_step(w, ft, dx) == 0 ? fp_size(mc, dx, x) : INFINITY;
}

/* Why the limit cycle was not found. */
static void not_found_note(vsc_steady *out, const map_ctx *mc, double fp_err) {
  if (out->note[0] != '\0') {
    return;
  }
  if (mc->unstable) {
    snprintf(out->note, sizeof out->note, "no limit cycle: cycling from the candidate states reaches the instability");
  } else if (mc->failed) {
    snprintf(out->note, sizeof out->note, "no limit cycle: integration of the cycle map failed: %.100s",
             mc->err.message);
  } else if (isfinite(fp_err) && fp_err >= 0.0) {
    snprintf(out->note, sizeof out->note,
             "limit cycle not determined to accuracy: the cycle map is too close to the identity "
             "(tau >> period); a tighter integration still moves it by %.2g",
             fp_err);
  } else {
    snprintf(out->note, sizeof out->note, "steady-state iteration did not converge in %d iterations", out->iterations);
  }
}

/* Newton-Broyden on the cycle map from y_guess: a small system with its
 * Jacobian by differences, or (var) a large one with the variational
 * equations' and its steps weighted by scale. */
static int steady_newton(vsc_driver *d, const vsc_system *sys, const vsc_waveform *wf, const double *y_guess,
                         const double *y_prev, double map_tol_scale, var_map *var, const double *scale, vsc_steady *out,
                         vsc_error *err) {
  const int n = n_model(sys) - sys->n_alg;
  const size_t sn = (size_t)(n > 0 ? n : 1);
  double *full = calloc(2 * (size_t)sys->n + 2 * sn, sizeof *full);
  if (full == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory in the steady-state solver");
  }
  double *base = full + sys->n;
  double *x = base + sys->n;
  double *f = x + sn;
  memcpy(base, y_guess, (size_t)sys->n * sizeof *base);
  map_ctx mc = {.d = d,
                .sys = sys,
                .wf = wf,
                .tol_scale = map_tol_scale,
                .full = full,
                .base = base,
                .first = sys->n_alg,
                .n = n,
                .scale = scale,
                .var = var};
  const vsc_fp_map map = {.ctx = &mc, .eval = fp_eval, .jacobian = fp_jacobian, .size = fp_size, .clear = fp_clear};
  memcpy(x, y_guess + sys->n_alg, (size_t)n * sizeof *x);
  if (n == 0) {
    /* purely elastic: every cycle is the same; the first one is the limit */
    out->found = tracked_cycle(&mc, x, NULL, out) == 0;
    free(full);
    return VSC_OK;
  }
  vsc_fp_work w;
  if (vsc_fp_work_alloc(&w, n) != 0) {
    free(full);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory in the steady-state solver");
  }
  /* One free state: the secant through the run's last cycle is the
   * Jacobian. For more, Broyden's update of -I with it was measured slower
   * than differences (ten branches: 19 cycles of the map against 14). */
  double x_prev[VSC_MAX_STATES];
  int have_prev = y_prev != NULL && n == 1;
  if (have_prev) {
    x_prev[0] = y_prev[sys->n_alg];
    have_prev = x[0] != x_prev[0];
  }
  const double rtol = vsc_driver_rtol(d);
  double fp_err = NAN;
  int converged = 0;
  for (int level = 0; level < STEADY_LEVELS; level++) {
    mc.tol_scale = map_tol_scale * pow(STEADY_REFINE, level);
    const int more = level + 1 < STEADY_LEVELS && rtol * mc.tol_scale * STEADY_REFINE >= STEADY_RTOL_FLOOR;
    const int have_f = level == 0 && have_prev;
    if (have_f && secant_from_run(&mc, x, x_prev, f, &w) != 0) {
      break;
    }
    converged = vsc_fp_solve(&map, &newton, &w, x, f, have_f);
    out->iterations = w.iterations;
    out->map_residual = w.residual;
    if (mc.unstable || mc.failed || (!converged && !more)) {
      converged = 0;
      break;
    }
    if (!converged) {
      continue; /* stalled: retry with P more accurate */
    }
    if (rtol * mc.tol_scale * STEADY_REFINE < STEADY_RTOL_FLOOR) {
      /* no tighter map to check against: the metrics at this tolerance */
      converged = tracked_cycle(&mc, x, NULL, out) == 0;
      break;
    }
    fp_err = check_fixed_point(&mc, x, f, &w, out);
    if (fp_err >= 0.0 && fp_err <= STEADY_MAX_REL_ERROR) {
      break; /* accurate */
    }
    converged = 0;
    if (fp_err < 0.0 || !more) {
      break;
    }
  }
  vsc_fp_work_free(&w);
  free(full);
  out->found = converged;
  if (!converged) {
    not_found_note(out, &mc, fp_err);
  }
  return VSC_OK;
}

/* ---- large systems ---------------------------------------------------------- */

/* Anderson acceleration (Walker & Ni 2011, type II): with F = P(y) - y,
 *   y_{k+1} = P(y_k) - dG gamma,  gamma = argmin |F_k - dF gamma|_2,
 * dF, dG the differences of the last m values of F and P(y). Result in y;
 * returns the number of cycles of the map evaluated. */
static int anderson(map_ctx *mc, double *y, vsc_steady *out) {
  const int n = mc->n;
  const int mdep = AA_DEPTH;
  double *buf = malloc((size_t)n * (size_t)(2 * (mdep + 1) + 1) * sizeof *buf);
  gsl_matrix *a = gsl_matrix_alloc((size_t)n, (size_t)mdep);
  gsl_vector *tau = gsl_vector_alloc((size_t)mdep);
  gsl_vector *gam = gsl_vector_alloc((size_t)mdep);
  gsl_vector *res = gsl_vector_alloc((size_t)n);
  gsl_vector *rhs = gsl_vector_alloc((size_t)n);
  int iter = 0;
  if (buf == NULL || a == NULL || tau == NULL || gam == NULL || res == NULL || rhs == NULL) {
    mc->failed = 1;
    snprintf(mc->err.message, sizeof mc->err.message, "out of memory");
    goto done;
  }
  /* ring buffers of F and P(y): slot k % (mdep + 1) */
  double *fh = buf;
  double *gh = buf + (size_t)n * (mdep + 1);
  double *g = gh + (size_t)n * (mdep + 1);
  for (iter = 0; iter < AA_MAX_ITERS; iter++) {
    if (eval_map(mc, y, g, NULL) != 0) {
      goto done;
    }
    const int slot = iter % (mdep + 1);
    double *fk = fh + (size_t)slot * n;
    double *gk = gh + (size_t)slot * n;
    for (int i = 0; i < n; i++) {
      fk[i] = g[i] - y[i];
      gk[i] = g[i];
    }
    out->map_residual = vsc_fp_vmax(fk, n);
    if (out->map_residual <= AA_TOL * vsc_fp_vmax(y, n)) {
      out->found = 1;
      iter++;
      break;
    }
    const int mk = iter < mdep ? iter : mdep;
    memcpy(y, g, (size_t)n * sizeof *y);
    if (mk == 0) {
      continue;
    }
    /* columns j: F_{k-j} - F_{k-j-1} */
    gsl_matrix_view av = gsl_matrix_submatrix(a, 0, 0, (size_t)n, (size_t)mk);
    for (int j = 0; j < mk; j++) {
      const double *fa = fh + (size_t)((iter - j) % (mdep + 1)) * n;
      const double *fb = fh + (size_t)((iter - j - 1) % (mdep + 1)) * n;
      for (int i = 0; i < n; i++) {
        gsl_matrix_set(&av.matrix, (size_t)i, (size_t)j, fa[i] - fb[i]);
      }
    }
    for (int i = 0; i < n; i++) {
      gsl_vector_set(rhs, (size_t)i, fk[i]);
    }
    gsl_vector_view tv = gsl_vector_subvector(tau, 0, (size_t)mk);
    gsl_vector_view gv = gsl_vector_subvector(gam, 0, (size_t)mk);
    if (gsl_linalg_QR_decomp(&av.matrix, &tv.vector) != GSL_SUCCESS ||
        gsl_linalg_QR_lssolve(&av.matrix, &tv.vector, rhs, &gv.vector, res) != GSL_SUCCESS) {
      continue; /* degenerate differences: a plain fixed-point step */
    }
    for (int j = 0; j < mk; j++) {
      const double gj = gsl_vector_get(&gv.vector, (size_t)j);
      const double *ga = gh + (size_t)((iter - j) % (mdep + 1)) * n;
      const double *gb = gh + (size_t)((iter - j - 1) % (mdep + 1)) * n;
      if (!isfinite(gj)) {
        continue;
      }
      for (int i = 0; i < n; i++) {
        y[i] -= gj * (ga[i] - gb[i]);
      }
    }
  }
done:
  free(buf);
  gsl_matrix_free(a);
  gsl_vector_free(tau);
  gsl_vector_free(gam);
  gsl_vector_free(res);
  gsl_vector_free(rhs);
  return iter;
}

static int steady_large(vsc_driver *d, const vsc_system *sys, const vsc_waveform *wf, const double *y_guess,
                        double map_tol_scale, vsc_steady *out, vsc_error *err) {
  const int n = n_model(sys) - sys->n_alg;
  double *full = malloc((size_t)sys->n * sizeof *full);
  double *x = malloc((size_t)(n > 0 ? n : 1) * sizeof *x);
  if (full == NULL || x == NULL) {
    free(full);
    free(x);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory in the steady-state solver");
  }
  map_ctx mc = {.d = d,
                .sys = sys,
                .wf = wf,
                .tol_scale = map_tol_scale * AA_TOL_SCALE,
                .full = full,
                .base = y_guess,
                .first = sys->n_alg,
                .n = n};
  memcpy(x, y_guess + sys->n_alg, (size_t)n * sizeof *x);
  out->iterations = anderson(&mc, x, out);
  if (!out->found) {
    if (mc.unstable) {
      snprintf(out->note, sizeof out->note,
               "no limit cycle: cycling from the candidate states reaches the instability");
    } else if (mc.failed) {
      snprintf(out->note, sizeof out->note, "no limit cycle: integration of the cycle map failed: %.100s",
               mc.err.message);
    } else {
      snprintf(out->note, sizeof out->note,
               "steady-state (Anderson) iteration did not converge in %d cycles (residual %.3g)", out->iterations,
               out->map_residual);
    }
  } else if (tracked_cycle(&mc, x, NULL, out) != 0) {
    out->found = 0;
  }
  free(full);
  free(x);
  return VSC_OK;
}

/* A large system with its Jacobian and every model state free (the
 * circular membrane with inertia): Newton on the cycle map with the
 * monodromy from the variational equations, steps weighted by the states'
 * absolute-tolerance scales. Anderson's iteration stalls there: the
 * lightly damped radial modes are multipliers close to the unit circle. */
static int steady_shooting(vsc_driver *d, const vsc_system *sys, const vsc_waveform *wf, const double *y_guess,
                           double map_tol_scale, vsc_steady *out, vsc_error *err) {
  const int n = n_model(sys);
  var_map vm;
  memset(&vm, 0, sizeof vm);
  double *scale = malloc((size_t)n * sizeof *scale);
  int rc = scale != NULL ? vsc_variational_new(&vm.v, sys, err)
                         : vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory in the steady-state solver");
  if (rc == VSC_OK) {
    rc = vsc_driver_new(&vm.v.sys, wf, vsc_driver_solver(d), VSC_INTEG_RK8PD, &vm.d, err);
  }
  if (rc == VSC_OK) {
    vm.full = malloc(((size_t)vm.v.sys.n + (size_t)n + (size_t)n * (size_t)n) * sizeof *vm.full);
    rc = vm.full != NULL ? VSC_OK : vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory in the steady-state solver");
  }
  if (rc == VSC_OK) {
    vm.px = vm.full + vm.v.sys.n;
    vm.m = vm.px + n;
    for (int i = 0; i < n; i++) {
      scale[i] = vsc_system_state_scale(sys, i);
    }
    rc = steady_newton(d, sys, wf, y_guess, NULL, map_tol_scale, &vm, scale, out, err);
  }
  free(vm.full);
  vsc_driver_free(vm.d);
  vsc_variational_free(&vm.v);
  free(scale);
  return rc;
}

int vsc_steady_solve(vsc_driver *d, const vsc_system *sys, const vsc_waveform *wf, const double *y_guess,
                     const double *y_prev, double map_tol_scale, vsc_steady *out, vsc_error *err) {
  memset(out, 0, sizeof *out);
  if (sys->large && sys->jac_apply != NULL && sys->n_alg == 0) {
    return steady_shooting(d, sys, wf, y_guess, map_tol_scale, out, err);
  }
  if (sys->large || sys->n > VSC_MAX_STATES) {
    return steady_large(d, sys, wf, y_guess, map_tol_scale, out, err);
  }
  return steady_newton(d, sys, wf, y_guess, y_prev, map_tol_scale, NULL, NULL, out, err);
}
