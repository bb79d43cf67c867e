/* Parameter identification: nonlinear least squares of simulated against
 * measured areal strain with GSL's trust-region Levenberg-Marquardt.
 *
 * Parameters. Each free key p is fitted through an unbounded variable u:
 *   g = ln p (log space) or g = p / s, s = |p0| (linear space; s = 1 when
 *   p0 = 0), so that g is dimensionless and O(1) steps mean O(1) relative
 *   changes whatever the key's unit;
 *   g = glo + (ghi - glo) / (1 + e^-u)  with two bounds,
 *   g = glo + e^u  /  g = ghi - e^u     with one,
 *   g = u                               with none.
 *
 * Jacobian. Every residual evaluation is a full simulation whose output
 * carries the integrator's error (rtol 1e-9 by default), so GSL's own
 * forward difference (step sqrt(eps) |u|) would be dominated by that noise.
 * We use central differences with step h = fd_step * max(1, |u|), or
 * fd_step for a log-space parameter without bounds (u = ln p): the
 * truncation error is O(h^2), ~1e-8 relative with the defaults (measured,
 * docs/fit.md), and the noise contributes O(rtol / h). If one side of a
 * difference fails (an instability, say), the other side is used alone.
 *
 * Threads. With vsc_fit_params.jobs > 1 the simulations of one Jacobian
 * (2 x parameters x datasets) or of one residual vector (its datasets)
 * run as the tasks of a parallel for (parallel.h), each into its own slice
 * of its own vector with its own error; the bookkeeping (the evaluation
 * and failure counters, the first failure's message, the one-sided
 * fallback) is then done on the calling thread in the order a single
 * thread runs them, so that every number of the report is the same for
 * any jobs. The minimiser, the callback and the errors stay on the
 * calling thread.
 *
 * Failed evaluations. A trial point at which a simulation fails or ends in
 * an instability before the last data point gets every residual equal to
 * FAIL_RESIDUAL (far above any strain misfit), so the trust-region step is
 * rejected and shrunk rather than the fit aborted.
 *
 * Errors. With J_u the Jacobian in u at the solution and D = dg/du, the
 * Jacobian in g is J_g = J_u D^-1 = U S V^T (SVD, one-sided Jacobi);
 * cov_g = sigma^2 V S^-2 V^T = sigma^2 (J_g^T J_g)^-1, sigma^2 = SSR / (n - p),
 * leaving out the directions whose singular value is zero within the
 * Jacobian's accuracy (VSC_FIT_RANK_RTOL). The 95 % interval is
 * g +- t_{0.975, n-p} sqrt(cov_g) mapped back to p (asymmetric in log
 * space) and kept inside the key's admissible range; the standard error of
 * p is the delta method's (p sigma_g in log space, s sigma_g in linear
 * space).
 *
 * Identifiability. Direction v_k is determined to a 95 % half-width
 * t sigma / s_k; it is undetermined when s_k <= VSC_FIT_RANK_RTOL s_1
 * (rank deficiency) or that half-width exceeds VSC_FIT_HALFWIDTH_MAX
 * (near-degeneracy). A parameter with a component in a rank-deficient
 * direction, or whose own half-width exceeds VSC_FIT_HALFWIDTH_MAX, is not
 * determined, and the combinations of such parameters orthogonal to the
 * undetermined directions are reported instead (docs/fit.md). */
#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "parallel.h"
#include "viscodea/viscodea.h"

/* Residual (areal strain) given to every point of a failed evaluation. */
#define FAIL_RESIDUAL 1e3
/* dg/du below this means the parameter sits on a bound. */
#define AT_BOUND_SLOPE 1e-8
/* Draws for a random start inside the bounds before falling back to the
 * configured start. */
#define START_DRAWS 100

typedef struct fit_dataset {
  char name[VSC_NAME_MAX];
  vsc_config cfg;
  vsc_fit_data_kind kind;
  double *x, *y, *model; /* n each */
  size_t n;
  size_t offset; /* first residual index */
} fit_dataset;

typedef struct fit_param {
  char key[96];
  vsc_fit_space space;
  double lower, upper; /* physical; NaN when absent */
  double p0, scale;
  int has_lo, has_hi;
  double glo, ghi;
} fit_param;

/* One evaluation of the residuals (every dataset at one parameter vector):
 * the unit a single thread runs in order and the reduction counts. */
typedef struct evaluation {
  double p[VSC_FIT_MAX_PARAMS]; /* physical parameters */
  double *r;                    /* n_points: its residual vector */
  atomic_int first_fail;        /* lowest dataset that failed so far; n_ds while none */
} evaluation;

struct vsc_fit {
  fit_dataset *ds;
  int n_ds, cap_ds;
  fit_param par[VSC_FIT_MAX_PARAMS];
  const char *keys[VSC_FIT_MAX_PARAMS];
  int n_par;
  vsc_fit_params prm;
  vsc_fit_callback cb;
  void *user;
  vsc_fit_report rep;
  int have_model;
  /* while running */
  size_t n_points;
  long evals, failed;
  char fail_msg[384]; /* first failure of the current run */
  double *scratch;    /* n_points: the start's and the best point's residuals, a one-sided difference's centre */
  /* the tasks of the parallel for: EVAL_SLOTS(n_par) evaluations (the
   * Jacobian's 2 n_par, then the residual vector's), n_ds tasks each */
  evaluation *ev;
  double *jac_r; /* 2 n_par x n_points: the Jacobian's residual vectors */
  int *task_rc;  /* per task (slot * n_ds + dataset) */
  vsc_error *task_err;
};

/* Evaluation slots: 2 per parameter for the Jacobian, the last for a
 * residual vector. */
#define EVAL_SLOTS(n_par) (2 * (n_par) + 1)

#define VSC_FIT_REASON_TEXT_(name, outcome, detail) outcome detail,
static const char *const reason_text[] = {VSC_FIT_REASON_TABLE(VSC_FIT_REASON_TEXT_)};
#undef VSC_FIT_REASON_TEXT_
/* the reason without its outcome, for "the fit did not converge: ..." */
#define VSC_FIT_REASON_DETAIL_(name, outcome, detail) detail,
static const char *const reason_detail[] = {VSC_FIT_REASON_TABLE(VSC_FIT_REASON_DETAIL_)};
#undef VSC_FIT_REASON_DETAIL_

const char *vsc_fit_reason_string(vsc_fit_reason reason) {
  const int n = (int)(sizeof reason_text / sizeof reason_text[0]);
  return ((int)reason >= 0 && (int)reason < n) ? reason_text[reason] : "unknown reason";
}

const char *vsc_fit_determination_name(vsc_fit_determination d) {
  static const char *const names[] = {"determined",        "no_effect", "combination_only",
                                      "poorly_determined", "at_bound",  "no_errors"};
  const int n = (int)(sizeof names / sizeof names[0]);
  return ((int)d >= 0 && (int)d < n) ? names[d] : "unknown";
}

void vsc_fit_params_default(vsc_fit_params *p) {
  p->max_iterations = 100;
  p->xtol = 1e-8;
  p->gtol = 1e-10;
  p->fd_step = 1e-4;
  p->starts = 1;
  p->start_spread = 0.5;
  p->seed = 1;
  p->jobs = 1;
}

int vsc_fit_new(vsc_fit **out, vsc_error *err) {
  if (out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_new: NULL output pointer");
  }
  *out = calloc(1, sizeof **out);
  if (*out == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  vsc_fit_params_default(&(*out)->prm);
  (*out)->rep.reason = VSC_FIT_NOT_RUN;
  return VSC_OK;
}

void vsc_fit_free(vsc_fit *fit) {
  if (fit == NULL) {
    return;
  }
  for (int d = 0; d < fit->n_ds; d++) {
    free(fit->ds[d].x);
    free(fit->ds[d].y);
    free(fit->ds[d].model);
  }
  free(fit->ds);
  free(fit->scratch);
  free(fit->ev);
  free(fit->jac_r);
  free(fit->task_rc);
  free(fit->task_err);
  free(fit);
}

/* ---- set-up ------------------------------------------------------------ */

/* The waveforms whose cycles repeat, so that a run can be shortened to the
 * cycles the data need; a step or a csv trace sets its own length. */
static int is_periodic(const vsc_config *cfg) {
  const vsc_waveform_kind k = cfg->voltage.waveform;
  return k == VSC_WAVE_TRIANGLE || k == VSC_WAVE_SINE || k == VSC_WAVE_TRAPEZOID;
}

static int check_points(const char *name, const vsc_config *cfg, vsc_fit_data_kind kind, const double *x,
                        const double *y, size_t n, vsc_error *err) {
  if (n == 0) {
    return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s': no data points", name);
  }
  double t_end = 0.0;
  int cycles = 0;
  const int rc = vsc_config_run_span(cfg, &t_end, &cycles, err);
  if (rc != VSC_OK) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", err->message);
    return vsc_error_set(err, rc, err->key, "dataset '%s': %s", name, msg);
  }
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(x[i]) || !isfinite(y[i])) {
      return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s', point %zu: x = %g, y = %g: values must be finite", name,
                           i, x[i], y[i]);
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s', point %zu: %s %.17g after %.17g: must increase strictly",
                           name, i, kind == VSC_FIT_HISTORY ? "time" : "cycle", x[i], x[i - 1]);
    }
    if (kind == VSC_FIT_HISTORY) {
      if (x[i] < 0.0 || x[i] > t_end) {
        return vsc_error_set(err, VSC_EINVAL, "",
                             "dataset '%s', point %zu: time %.17g s is outside the run [0, %.17g] s", name, i, x[i],
                             t_end);
      }
    } else if (x[i] != floor(x[i]) || x[i] < 1.0 || x[i] > cycles) {
      return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s', point %zu: cycle %g must be a whole number in 1 .. %d",
                           name, i, x[i], cycles);
    }
  }
  return VSC_OK;
}

int vsc_fit_add_dataset(vsc_fit *fit, const char *name, const vsc_config *cfg, vsc_fit_data_kind kind, const double *x,
                        const double *y, size_t n, vsc_error *err) {
  if (fit == NULL || cfg == NULL || name == NULL || (n > 0 && (x == NULL || y == NULL))) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_add_dataset: NULL argument");
  }
  if (name[0] == '\0' || strlen(name) >= VSC_NAME_MAX) {
    return vsc_error_set(err, VSC_EINVAL, "", "dataset name must have 1 to %d characters", VSC_NAME_MAX - 1);
  }
  if (kind != VSC_FIT_HISTORY && kind != VSC_FIT_CYCLE_MAX) {
    return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s': unknown data kind %d", name, (int)kind);
  }
  for (int d = 0; d < fit->n_ds; d++) {
    if (strcmp(fit->ds[d].name, name) == 0) {
      return vsc_error_set(err, VSC_EINVAL, "", "dataset '%s' added twice", name);
    }
  }
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", err->message);
    return vsc_error_set(err, rc, err->key, "dataset '%s': %s", name, msg);
  }
  if ((rc = check_points(name, cfg, kind, x, y, n, err)) != VSC_OK) {
    return rc;
  }
  if (fit->n_ds == fit->cap_ds) {
    const int cap = fit->cap_ds ? 2 * fit->cap_ds : 4;
    fit_dataset *p = realloc(fit->ds, (size_t)cap * sizeof *p);
    if (p == NULL) {
      return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
    }
    fit->ds = p;
    fit->cap_ds = cap;
  }
  fit_dataset *ds = &fit->ds[fit->n_ds];
  memset(ds, 0, sizeof *ds);
  ds->x = malloc(n * sizeof *ds->x);
  ds->y = malloc(n * sizeof *ds->y);
  ds->model = malloc(n * sizeof *ds->model);
  if (ds->x == NULL || ds->y == NULL || ds->model == NULL) {
    free(ds->x);
    free(ds->y);
    free(ds->model);
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  memcpy(ds->x, x, n * sizeof *x);
  memcpy(ds->y, y, n * sizeof *y);
  snprintf(ds->name, sizeof ds->name, "%s", name);
  ds->cfg = *cfg;
  ds->kind = kind;
  ds->n = n;
  fit->n_ds++;
  fit->have_model = 0;
  return VSC_OK;
}

/* The parameter's key must be real-valued and present in dataset d. */
static int check_key_in(const fit_param *fp, const fit_dataset *ds, double *value, vsc_error *err) {
  int rc = vsc_config_get_number(&ds->cfg, fp->key, value, err);
  if (rc != VSC_OK) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", err->message);
    return vsc_error_set(err, rc, fp->key, "free parameter %s, dataset '%s': %s", fp->key, ds->name, msg);
  }
  return VSC_OK;
}

int vsc_fit_add_parameter(vsc_fit *fit, const char *dotted_key, vsc_fit_space space, double lower, double upper,
                          vsc_error *err) {
  if (fit == NULL || dotted_key == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_add_parameter: NULL argument");
  }
  if (fit->n_par >= VSC_FIT_MAX_PARAMS) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "at most %d free parameters", VSC_FIT_MAX_PARAMS);
  }
  if (strlen(dotted_key) >= sizeof fit->par[0].key) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "key too long");
  }
  for (int j = 0; j < fit->n_par; j++) {
    if (strcmp(fit->par[j].key, dotted_key) == 0) {
      return vsc_error_set(err, VSC_EINVAL, dotted_key, "free parameter %s given twice", dotted_key);
    }
  }
  /* The key table decides what can be fitted: explain a refusal with the
   * library's own message (unknown key with a did-you-mean, "not a numeric
   * key"), probing an empty configuration (which has the tables' keys but
   * no branch, so only the key, not the branch, is checked). Whether every
   * dataset's configuration holds the key is checked here for the first
   * dataset, and by vsc_fit_run() for all. */
  if (!vsc_config_key_is_real(dotted_key)) {
    vsc_config probe;
    vsc_config_init(&probe);
    double dummy = 0.0;
    const int rc = vsc_config_get_number(&probe, dotted_key, &dummy, err);
    if (rc != VSC_OK) {
      return rc;
    }
    return vsc_error_set(err, VSC_EINVAL, dotted_key,
                         "%s is not a real-valued key (integers and choices cannot be fitted)", dotted_key);
  }
  if (fit->n_ds > 0) {
    fit_param tmp;
    snprintf(tmp.key, sizeof tmp.key, "%s", dotted_key);
    double dummy = 0.0;
    const int rc = check_key_in(&tmp, &fit->ds[0], &dummy, err);
    if (rc != VSC_OK) {
      return rc;
    }
  }
  if (space != VSC_FIT_AUTO && space != VSC_FIT_LOG && space != VSC_FIT_LINEAR) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s: unknown fit space %d", dotted_key, (int)space);
  }
  const int has_lo = !isnan(lower) && lower > -INFINITY;
  const int has_hi = !isnan(upper) && upper < INFINITY;
  if (has_lo && has_hi && !(lower < upper)) {
    return vsc_error_set(err, VSC_EINVAL, dotted_key, "%s: lower bound %g must be below the upper bound %g", dotted_key,
                         lower, upper);
  }
  fit_param *fp = &fit->par[fit->n_par];
  memset(fp, 0, sizeof *fp);
  snprintf(fp->key, sizeof fp->key, "%s", dotted_key);
  fp->space = space;
  fp->has_lo = has_lo;
  fp->has_hi = has_hi;
  fp->lower = has_lo ? lower : NAN;
  fp->upper = has_hi ? upper : NAN;
  fit->keys[fit->n_par] = fp->key;
  fit->n_par++;
  fit->have_model = 0;
  return VSC_OK;
}

int vsc_fit_set_params(vsc_fit *fit, const vsc_fit_params *p, vsc_error *err) {
  if (fit == NULL || p == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_set_params: NULL argument");
  }
  if (p->max_iterations < 1) {
    return vsc_error_set(err, VSC_EINVAL, "max_iterations", "max_iterations = %d: must be >= 1", p->max_iterations);
  }
  if (!(p->xtol > 0.0 && p->xtol < 1.0)) {
    return vsc_error_set(err, VSC_EINVAL, "xtol", "xtol = %g: must be in (0, 1)", p->xtol);
  }
  if (!(p->gtol > 0.0 && p->gtol < 1.0)) {
    return vsc_error_set(err, VSC_EINVAL, "gtol", "gtol = %g: must be in (0, 1)", p->gtol);
  }
  if (!(p->fd_step > 0.0 && p->fd_step < 0.1)) {
    return vsc_error_set(err, VSC_EINVAL, "fd_step", "fd_step = %g: must be in (0, 0.1)", p->fd_step);
  }
  if (p->starts < 1 || p->starts > 10000) {
    return vsc_error_set(err, VSC_EINVAL, "starts", "starts = %d: must be in 1 .. 10000", p->starts);
  }
  if (!(p->start_spread > 0.0 && isfinite(p->start_spread))) {
    return vsc_error_set(err, VSC_EINVAL, "start_spread", "start_spread = %g: must be > 0", p->start_spread);
  }
  if (p->jobs < 1 || p->jobs > VSC_PARALLEL_MAX_JOBS) {
    return vsc_error_set(err, VSC_EINVAL, "jobs", "jobs = %d: expected 1 to %d threads", p->jobs,
                         VSC_PARALLEL_MAX_JOBS);
  }
  fit->prm = *p;
  return VSC_OK;
}

void vsc_fit_set_callback(vsc_fit *fit, vsc_fit_callback cb, void *user) {
  if (fit) {
    fit->cb = cb;
    fit->user = user;
  }
}

/* ---- transforms ---------------------------------------------------------- */

static double g_of_p(const fit_param *fp, double p) { return fp->space == VSC_FIT_LOG ? log(p) : p / fp->scale; }

static double p_of_g(const fit_param *fp, double g) { return fp->space == VSC_FIT_LOG ? exp(g) : g * fp->scale; }

static double logistic(double u) { return u >= 0.0 ? 1.0 / (1.0 + exp(-u)) : exp(u) / (1.0 + exp(u)); }

static double g_of_u(const fit_param *fp, double u, double *dg_du) {
  if (fp->has_lo && fp->has_hi) {
    const double s = logistic(u);
    *dg_du = (fp->ghi - fp->glo) * s * (1.0 - s);
    return fp->glo + (fp->ghi - fp->glo) * s;
  }
  if (fp->has_lo) {
    *dg_du = exp(u);
    return fp->glo + exp(u);
  }
  if (fp->has_hi) {
    *dg_du = -exp(u);
    return fp->ghi - exp(u);
  }
  *dg_du = 1.0;
  return u;
}

/* Inverse of g_of_u for g strictly inside the bounds. */
static double u_of_g(const fit_param *fp, double g) {
  if (fp->has_lo && fp->has_hi) {
    const double s = (g - fp->glo) / (fp->ghi - fp->glo);
    return log(s / (1.0 - s));
  }
  if (fp->has_lo) {
    return log(g - fp->glo);
  }
  if (fp->has_hi) {
    return log(fp->ghi - g);
  }
  return g;
}

static double p_of_u(const fit_param *fp, double u) {
  double dg = 0.0;
  return p_of_g(fp, g_of_u(fp, u, &dg));
}

/* Resolve spaces, scales and transformed bounds from the starting values. */
static int prepare_params(vsc_fit *fit, vsc_error *err) {
  for (int j = 0; j < fit->n_par; j++) {
    fit_param *fp = &fit->par[j];
    double v = 0.0;
    int rc = check_key_in(fp, &fit->ds[0], &fp->p0, err);
    for (int d = 1; d < fit->n_ds && rc == VSC_OK; d++) {
      rc = check_key_in(fp, &fit->ds[d], &v, err);
    }
    if (rc != VSC_OK) {
      return rc;
    }
    if (isnan(fp->p0)) {
      return vsc_error_set(err, VSC_EMISSING, fp->key, "free parameter %s has no starting value in dataset '%s'",
                           fp->key, fit->ds[0].name);
    }
    vsc_fit_space space = fp->space;
    if (space == VSC_FIT_AUTO) {
      space = fp->p0 > 0.0 ? VSC_FIT_LOG : VSC_FIT_LINEAR;
    }
    if (space == VSC_FIT_LOG && !(fp->p0 > 0.0)) {
      return vsc_error_set(err, VSC_EINVAL, fp->key, "free parameter %s = %g: log space needs a positive start",
                           fp->key, fp->p0);
    }
    fp->scale = fp->p0 != 0.0 ? fabs(fp->p0) : 1.0;
    if ((fp->has_lo && !(fp->p0 > fp->lower)) || (fp->has_hi && !(fp->p0 < fp->upper))) {
      return vsc_error_set(err, VSC_EINVAL, fp->key,
                           "free parameter %s: start %g is not strictly inside its bounds [%g, %g]", fp->key, fp->p0,
                           fp->lower, fp->upper);
    }
    /* resolve AUTO once; the caller's choice stays in fp->space for the next run */
    fit_param resolved = *fp;
    resolved.space = space;
    int lo_ok = fp->has_lo;
    if (space == VSC_FIT_LOG && fp->has_lo && !(fp->lower > 0.0)) {
      lo_ok = 0; /* ln p > -inf is already a bound at 0 */
    }
    resolved.has_lo = lo_ok;
    resolved.glo = lo_ok ? g_of_p(&resolved, fp->lower) : NAN;
    resolved.ghi = fp->has_hi ? g_of_p(&resolved, fp->upper) : NAN;
    fit->rep.space[j] = space;
    fit->par[j].glo = resolved.glo;
    fit->par[j].ghi = resolved.ghi;
    fit->par[j].scale = resolved.scale;
    fit->par[j].has_lo = resolved.has_lo;
  }
  return VSC_OK;
}

/* The parameter with its resolved space (fp->space may be AUTO). */
static fit_param resolved_param(const vsc_fit *fit, int j) {
  fit_param fp = fit->par[j];
  fp.space = fit->rep.space[j];
  return fp;
}

/* ---- residuals ----------------------------------------------------------- */

typedef struct eval_ctx {
  vsc_fit *fit;
  int stop; /* the callback asked to stop */
} eval_ctx;

/* Simulate dataset ds with the parameters p (physical); model[i] gets the
 * simulated value at each point (NaN where the run ended early). Returns
 * VSC_OK when every point was simulated. */
/* Dataset ds's configuration with the parameters p (physical) written in
 * and the run cut to the cycles the data need. */
static int dataset_config(const vsc_fit *fit, const fit_dataset *ds, const double *p, vsc_config *cfg, vsc_error *err) {
  *cfg = ds->cfg;
  for (int j = 0; j < fit->n_par; j++) {
    int rc = vsc_config_set_number(cfg, fit->par[j].key, p[j], err);
    if (rc != VSC_OK) {
      return rc;
    }
  }
  /* Simulate only as many cycles as the data need (periodic waveforms: the
   * period is recomputed, since a free key may change it). */
  if (is_periodic(cfg)) {
    int cycles = cfg->voltage.cycles;
    if (ds->kind == VSC_FIT_HISTORY) {
      const double need = ceil(ds->x[ds->n - 1] / vsc_config_period_s(cfg));
      if (need >= 1.0 && need < cycles) {
        cycles = (int)need;
      }
    } else {
      cycles = (int)ds->x[ds->n - 1];
    }
    cfg->voltage.cycles = cycles;
  }
  return VSC_OK;
}

static int simulate(const vsc_fit *fit, const fit_dataset *ds, const double *p, double *model, vsc_error *err) {
  vsc_config cfg;
  int rc = dataset_config(fit, ds, p, &cfg, err);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  if (ds->kind == VSC_FIT_HISTORY) {
    o.sample_times_s = ds->x;
    o.n_sample_times = ds->n;
  }
  vsc_result *res = NULL;
  rc = vsc_run(&cfg, &o, &res, err);
  if (rc < 0) {
    return rc;
  }
  size_t got = 0;
  if (ds->kind == VSC_FIT_HISTORY) {
    /* the areal strain is not the last column with a circuit (film
     * voltage and charge follow it): find it by name */
    const size_t cols = vsc_result_history_cols(res);
    size_t col = cols - 1;
    for (size_t c = 0; c < cols; c++) {
      const char *name = vsc_result_history_name(res, c);
      col = name != NULL && strcmp(name, "areal_strain") == 0 ? c : col;
    }
    const double *rows = vsc_result_sample_data(res);
    got = vsc_result_sample_rows(res);
    for (size_t i = 0; i < ds->n; i++) {
      model[i] = i < got ? rows[i * cols + col] : NAN;
    }
  } else {
    const int nc = vsc_result_n_cycles(res);
    for (size_t i = 0; i < ds->n; i++) {
      const int c = (int)ds->x[i] - 1;
      model[i] = c < nc ? vsc_result_cycle(res, c)->max_strain : NAN;
      got += c < nc;
    }
  }
  int out = VSC_OK;
  if (got < ds->n) {
    const vsc_instability *in = vsc_result_instability(res);
    vsc_error_set(err, VSC_INSTABILITY, "",
                  "the run ended in an instability at t = %g s (cycle %d) before the last data point", in->time_s,
                  in->cycle);
    out = VSC_INSTABILITY;
  }
  vsc_result_free(res);
  return out;
}

static void physical(const vsc_fit *fit, const double *u, double *p) {
  for (int j = 0; j < fit->n_par; j++) {
    const fit_param fp = resolved_param(fit, j);
    p[j] = p_of_u(&fp, u[j]);
  }
}

/* ---- the simulations of evaluations, as tasks ------------------------- */

typedef struct sim_loop {
  vsc_fit *fit;
  int slot0; /* task t is dataset t % n_ds of evaluation slot0 + t / n_ds */
} sim_loop;

/* One task: dataset d of its evaluation, unless a lower dataset of the
 * same evaluation has failed already (the reduction stops there, as one
 * thread does: skipping it only saves the work). */
static void sim_task(void *ctx, int t, int thread) {
  (void)thread;
  const sim_loop *l = ctx;
  vsc_fit *fit = l->fit;
  const int slot = l->slot0 + t / fit->n_ds;
  const int d = t % fit->n_ds;
  const int k = slot * fit->n_ds + d;
  evaluation *ev = &fit->ev[slot];
  if (atomic_load(&ev->first_fail) < d) {
    fit->task_rc[k] = VSC_OK; /* not looked at */
    return;
  }
  const fit_dataset *ds = &fit->ds[d];
  memset(&fit->task_err[k], 0, sizeof fit->task_err[k]);
  fit->task_rc[k] = simulate(fit, ds, ev->p, ev->r + ds->offset, &fit->task_err[k]);
  if (fit->task_rc[k] != VSC_OK) {
    int low = atomic_load(&ev->first_fail);
    while (d < low && !atomic_compare_exchange_weak(&ev->first_fail, &low, d)) {
    }
  }
}

/* Sets evaluation slot up at u (its physical parameters, its vector r). */
static void eval_at(vsc_fit *fit, int slot, const double *u, double *r) {
  evaluation *ev = &fit->ev[slot];
  physical(fit, u, ev->p);
  ev->r = r;
  atomic_store(&ev->first_fail, fit->n_ds);
}

/* Runs evaluations slot0 .. slot0 + count - 1 on the fit's threads. */
static void run_evals(vsc_fit *fit, int slot0, int count) {
  sim_loop l = {fit, slot0};
  vsc_parallel_for(count * fit->n_ds, fit->prm.jobs, sim_task, &l);
}

/* The bookkeeping of evaluation slot once its tasks have run, as one
 * thread running its datasets in order does it: r = model - data, or
 * FAIL_RESIDUAL everywhere and the first failing dataset's status and
 * message (err, and fit->fail_msg for the run's first). */
static int reduce_eval(vsc_fit *fit, int slot, vsc_error *err) {
  const evaluation *ev = &fit->ev[slot];
  fit->evals++;
  for (int d = 0; d < fit->n_ds; d++) {
    const fit_dataset *ds = &fit->ds[d];
    const int k = slot * fit->n_ds + d;
    if (fit->task_rc[k] != VSC_OK) {
      fit->failed++;
      if (fit->fail_msg[0] == '\0') {
        snprintf(fit->fail_msg, sizeof fit->fail_msg, "dataset '%s': %.320s", ds->name, fit->task_err[k].message);
      }
      if (err != NULL) {
        *err = fit->task_err[k];
      }
      for (size_t i = 0; i < fit->n_points; i++) {
        ev->r[i] = FAIL_RESIDUAL;
      }
      return fit->task_rc[k];
    }
    double *ri = ev->r + ds->offset;
    for (size_t i = 0; i < ds->n; i++) {
      ri[i] -= ds->y[i];
    }
  }
  return VSC_OK;
}

/* r = model - data over all datasets (each a task). Returns VSC_OK, or the
 * first failure's status with r filled by FAIL_RESIDUAL. */
static int residuals(vsc_fit *fit, const double *u, double *r, vsc_error *err) {
  const int slot = EVAL_SLOTS(fit->n_par) - 1;
  eval_at(fit, slot, u, r);
  run_evals(fit, slot, 1);
  return reduce_eval(fit, slot, err);
}

static int f_cb(const gsl_vector *x, void *params, gsl_vector *f) {
  eval_ctx *ec = params;
  vsc_error err;
  memset(&err, 0, sizeof err);
  /* A failure is a (bad) value, not an error: see FAIL_RESIDUAL. */
  residuals(ec->fit, gsl_vector_const_ptr(x, 0), gsl_vector_ptr(f, 0), &err);
  return GSL_SUCCESS;
}

/* Central-difference step of parameter j at u. In log space without
 * bounds u = ln p, whose size is the key's unit (ln 4e-11 F/m = -24), not
 * a scale: the step is fd_step itself, a relative change of p. A step of
 * fd_step |u| there made the Jacobian's truncation error ~(fd_step u)^2
 * (6e-6 relative for the permittivity), above the level at which a
 * dependence between columns is detected. */
static double fd_step_of(const vsc_fit *fit, int j, double u) {
  const fit_param fp = resolved_param(fit, j);
  const int log_free = fp.space == VSC_FIT_LOG && !fp.has_lo && !fp.has_hi;
  return fit->prm.fd_step * (log_free ? 1.0 : fmax(1.0, fabs(u)));
}

/* The Jacobian: the 2 n_par evaluations u +- h_j e_j as one parallel
 * loop, then column by column in order: central differences, or one-sided
 * from the centre (evaluated then, as one thread does) when a side failed. */
static int df_cb(const gsl_vector *x, void *params, gsl_matrix *J) {
  eval_ctx *ec = params;
  vsc_fit *fit = ec->fit;
  const size_t n = fit->n_points;
  const int np = fit->n_par;
  double u[VSC_FIT_MAX_PARAMS], h[VSC_FIT_MAX_PARAMS];
  memcpy(u, gsl_vector_const_ptr(x, 0), (size_t)np * sizeof *u);
  for (int j = 0; j < np; j++) {
    h[j] = fd_step_of(fit, j, u[j]);
    const double uj = u[j];
    u[j] = uj + h[j];
    eval_at(fit, 2 * j, u, fit->jac_r + (size_t)(2 * j) * n);
    u[j] = uj - h[j];
    eval_at(fit, 2 * j + 1, u, fit->jac_r + (size_t)(2 * j + 1) * n);
    u[j] = uj;
  }
  run_evals(fit, 0, 2 * np);
  vsc_error err;
  for (int j = 0; j < np; j++) {
    const double *rp = fit->jac_r + (size_t)(2 * j) * n;
    const double *rm = fit->jac_r + (size_t)(2 * j + 1) * n;
    const int okp = reduce_eval(fit, 2 * j, &err) == VSC_OK;
    const int okm = reduce_eval(fit, 2 * j + 1, &err) == VSC_OK;
    double *r0 = NULL;
    if (!okp || !okm) {
      r0 = fit->scratch;
      if ((!okp && !okm) || residuals(fit, u, r0, &err) != VSC_OK) {
        return GSL_EBADFUNC;
      }
    }
    for (size_t i = 0; i < n; i++) {
      const double d = (okp && okm) ? (rp[i] - rm[i]) / (2.0 * h[j])
                       : okp        ? (rp[i] - r0[i]) / h[j]
                                    : (r0[i] - rm[i]) / h[j];
      gsl_matrix_set(J, i, (size_t)j, d);
    }
  }
  return GSL_SUCCESS;
}

/* ---- the fit -------------------------------------------------------------- */

typedef struct start_outcome {
  double u[VSC_FIT_MAX_PARAMS];
  double ssr;
  int iterations;
  int converged;
  vsc_fit_reason reason;
  int jac_ok; /* J at u is valid */
  gsl_matrix *J;
} start_outcome;

static double ssr_of(const gsl_vector *f) {
  double s = 0.0;
  gsl_blas_ddot(f, f, &s);
  return s;
}

static int report_progress(vsc_fit *fit, int start, int iteration, const double *u, double ssr) {
  if (fit->cb == NULL) {
    return 0;
  }
  double p[VSC_FIT_MAX_PARAMS];
  physical(fit, u, p);
  vsc_fit_progress pr = {start, iteration, sqrt(ssr / (double)fit->n_points), fit->n_par, p, fit->keys};
  return fit->cb(&pr, fit->user);
}

/* One Levenberg-Marquardt run from u0. */
static int one_start(vsc_fit *fit, int start, const double *u0, gsl_multifit_nlinear_workspace *w,
                     gsl_multifit_nlinear_fdf *fdf, start_outcome *out) {
  const size_t p = (size_t)fit->n_par;
  gsl_vector_const_view x0 = gsl_vector_const_view_array(u0, p);
  eval_ctx *ec = fdf->params;
  out->iterations = 0;
  out->converged = 0;
  out->jac_ok = 0;
  int status = gsl_multifit_nlinear_init(&x0.vector, fdf, w);
  if (status == GSL_SUCCESS && ssr_of(gsl_multifit_nlinear_residual(w)) >= FAIL_RESIDUAL * FAIL_RESIDUAL) {
    status = GSL_EBADFUNC; /* the starting point itself cannot be simulated */
  }
  if (status != GSL_SUCCESS) {
    memcpy(out->u, u0, p * sizeof *u0);
    out->ssr = INFINITY;
    out->reason = VSC_FIT_FAILED;
    return status;
  }
  if (report_progress(fit, start, 0, u0, ssr_of(gsl_multifit_nlinear_residual(w)))) {
    ec->stop = 1;
  }
  out->reason = VSC_FIT_MAX_ITERATIONS;
  while (!ec->stop && out->iterations < fit->prm.max_iterations) {
    status = gsl_multifit_nlinear_iterate(w);
    if (status == GSL_ENOPROG) {
      /* No reducing step: converged if the tests hold here, else stuck. */
      int info = 0;
      if (gsl_multifit_nlinear_test(fit->prm.xtol, fit->prm.gtol, 0.0, &info, w) == GSL_SUCCESS && info != 0) {
        out->converged = 1;
        out->reason = info == 1 ? VSC_FIT_SMALL_STEP : VSC_FIT_SMALL_GRADIENT;
      } else {
        out->reason = VSC_FIT_NO_PROGRESS;
      }
      break;
    }
    if (status != GSL_SUCCESS) {
      out->reason = VSC_FIT_FAILED;
      break;
    }
    out->iterations++;
    const gsl_vector *x = gsl_multifit_nlinear_position(w);
    if (report_progress(fit, start, out->iterations, gsl_vector_const_ptr(x, 0),
                        ssr_of(gsl_multifit_nlinear_residual(w)))) {
      ec->stop = 1;
      out->reason = VSC_FIT_STOPPED;
    }
    int info = 0;
    if (gsl_multifit_nlinear_test(fit->prm.xtol, fit->prm.gtol, 0.0, &info, w) == GSL_SUCCESS) {
      out->converged = 1;
      out->reason = info == 1 ? VSC_FIT_SMALL_STEP : VSC_FIT_SMALL_GRADIENT;
      break;
    }
  }
  if (ec->stop && out->reason != VSC_FIT_STOPPED && !out->converged) {
    out->reason = VSC_FIT_STOPPED;
  }
  const gsl_vector *x = gsl_multifit_nlinear_position(w);
  memcpy(out->u, gsl_vector_const_ptr(x, 0), p * sizeof *out->u);
  out->ssr = ssr_of(gsl_multifit_nlinear_residual(w));
  if (out->ssr >= FAIL_RESIDUAL * FAIL_RESIDUAL) {
    out->reason = VSC_FIT_FAILED;
    out->converged = 0;
  }
  /* The workspace's J is the one at the current position whenever the last
   * call succeeded (GSL evaluates J after accepting a step). */
  out->jac_ok = out->reason != VSC_FIT_FAILED;
  if (out->jac_ok) {
    gsl_matrix_memcpy(out->J, gsl_multifit_nlinear_jac(w));
  }
  return GSL_SUCCESS;
}

/* A random start: g0 + spread N(0,1), or uniform inside two bounds. */
static void random_start(const vsc_fit *fit, gsl_rng *rng, const double *u0, double *u) {
  for (int j = 0; j < fit->n_par; j++) {
    const fit_param fp = resolved_param(fit, j);
    double dg = 0.0;
    const double g0 = g_of_u(&fp, u0[j], &dg);
    u[j] = u0[j];
    for (int k = 0; k < START_DRAWS; k++) {
      double g;
      if (fp.has_lo && fp.has_hi) {
        g = fp.glo + (fp.ghi - fp.glo) * gsl_rng_uniform_pos(rng);
      } else {
        g = g0 + fit->prm.start_spread * gsl_ran_gaussian(rng, 1.0);
      }
      if ((!fp.has_lo || g > fp.glo) && (!fp.has_hi || g < fp.ghi)) {
        u[j] = u_of_g(&fp, g);
        break;
      }
    }
  }
}

/* ---- identifiability and errors --------------------------------------------- */

/* Whether value v of parameter j is admissible, the other parameters at
 * their values p: inside the parameter's bounds (if any) and accepted by
 * vsc_config_validate in every dataset.
 *
 * This is the one place that knows the keys' admissible ranges, through
 * validation (which also knows the limits that depend on other keys, e.g. a
 * prestretch below the Gent limit). When the key table exposes its ranges
 * (vsc_config_key_range), clip_end can first move the end inside that
 * range; this test stays for the limits that involve several keys. */
static int admissible(const vsc_fit *fit, int j, const double *p, double v) {
  const fit_param *fp = &fit->par[j];
  if (!isfinite(v) || (!isnan(fp->lower) && v < fp->lower) || (!isnan(fp->upper) && v > fp->upper)) {
    return 0;
  }
  for (int d = 0; d < fit->n_ds; d++) {
    vsc_config cfg = fit->ds[d].cfg;
    vsc_error e;
    for (int k = 0; k < fit->n_par; k++) {
      if (vsc_config_set_number(&cfg, fit->par[k].key, k == j ? v : p[k], &e) != VSC_OK) {
        return 0;
      }
    }
    if (vsc_config_validate(&cfg, &e) != VSC_OK) {
      return 0;
    }
  }
  return 1;
}

/* The end of parameter j's interval at g_end (the fitted value at g_hat):
 * itself when admissible, else the admissible value nearest to it on the
 * way from the fitted value, by bisection in g (*clipped set). */
static double clip_end(const vsc_fit *fit, int j, const double *p, double g_hat, double g_end, int *clipped) {
  const fit_param fp = resolved_param(fit, j);
  const double end = p_of_g(&fp, g_end);
  if (admissible(fit, j, p, end)) {
    return end;
  }
  *clipped = 1;
  double a = g_hat, b = g_end; /* a admissible, b not */
  for (int it = 0; it < 200 && fabs(b - a) > 1e-13 * fmax(1.0, fabs(a)); it++) {
    const double mid = 0.5 * (a + b);
    if (admissible(fit, j, p, p_of_g(&fp, mid))) {
      a = mid;
    } else {
      b = mid;
    }
  }
  return p_of_g(&fp, a);
}

/* A right singular vector's components below this are taken as zero when
 * deciding which parameters a null direction involves (the FD Jacobian's
 * error puts ~1e-6 in components that are exactly zero). */
#define INVOLVE_MIN 1e-2

/* Appends text to the note, "; "-separated. */
static size_t note_add(char *note, size_t size, size_t used, const char *text) {
  const char *parts[2] = {used ? "; " : "", text};
  for (int k = 0; k < 2; k++) {
    for (const char *c = parts[k]; *c && used + 1 < size; c++) {
      note[used++] = *c;
    }
  }
  note[used < size ? used : size - 1] = '\0';
  return used;
}

/* The combinations of the parameters in set[] (n_set of them) that the
 * undetermined directions leave fixed: the null space of those directions
 * restricted to set[], by Gauss-Jordan elimination with the largest pivot
 * of each direction. Fills r->combination, _value, _halfwidth.
 * vk[k * n_params + j] is component j of direction k (singular value
 * sk[k]; structural[k]: rank-deficient); the undetermined directions are
 * first_undet .. m_dirs - 1. */
static void combinations(vsc_fit_report *r, const int *set, int n_set, const double *g, const double *vk,
                         const double *sk, const int *structural, int m_dirs, int first_undet) {
  const int np = r->n_params;
  const int nu = m_dirs - first_undet;
  double a[VSC_FIT_MAX_PARAMS][VSC_FIT_MAX_PARAMS];
  int pivot_of_row[VSC_FIT_MAX_PARAMS];
  int is_pivot[VSC_FIT_MAX_PARAMS] = {0};
  for (int i = 0; i < nu; i++) {
    pivot_of_row[i] = -1;
  }
  for (int i = 0; i < nu; i++) {
    for (int b = 0; b < n_set; b++) {
      a[i][b] = vk[(first_undet + i) * np + set[b]];
    }
  }
  for (int i = 0; i < nu; i++) {
    int best = -1;
    for (int b = 0; b < n_set; b++) {
      if (!is_pivot[b] && (best < 0 || fabs(a[i][b]) > fabs(a[i][best]))) {
        best = b;
      }
    }
    if (best < 0 || fabs(a[i][best]) < INVOLVE_MIN) {
      continue; /* this direction hardly involves the set */
    }
    const double piv = a[i][best];
    for (int b = 0; b < n_set; b++) {
      a[i][b] /= piv;
    }
    for (int i2 = 0; i2 < nu; i2++) {
      if (i2 != i) {
        const double f = a[i2][best];
        for (int b = 0; b < n_set; b++) {
          a[i2][b] -= f * a[i][b];
        }
      }
    }
    is_pivot[best] = 1;
    pivot_of_row[i] = best;
  }
  r->n_combinations = 0;
  for (int f = 0; f < n_set; f++) {
    if (is_pivot[f]) {
      continue;
    }
    double c[VSC_FIT_MAX_PARAMS] = {0};
    c[set[f]] = 1.0;
    for (int i = 0; i < nu; i++) {
      if (pivot_of_row[i] >= 0) {
        c[set[pivot_of_row[i]]] = -a[i][f];
      }
    }
    /* scale: the smallest coefficient that matters becomes 1, the first positive */
    double cmax = 0.0;
    for (int j = 0; j < np; j++) {
      cmax = fmax(cmax, fabs(c[j]));
    }
    double cmin = cmax;
    int first = -1;
    for (int j = 0; j < np; j++) {
      if (fabs(c[j]) >= 1e-2 * cmax) {
        cmin = fmin(cmin, fabs(c[j]));
        first = first < 0 ? j : first;
      }
    }
    const double sign = first >= 0 && c[first] < 0.0 ? -1.0 : 1.0;
    double value = 0.0, var = 0.0;
    for (int j = 0; j < np; j++) {
      c[j] = sign * (c[j] / cmin); /* the smallest becomes exactly +-1 */
      value += c[j] * g[j];
    }
    for (int k = 0; k < m_dirs; k++) {
      if (!structural[k]) {
        double proj = 0.0;
        for (int j = 0; j < np; j++) {
          proj += c[j] * vk[k * np + j];
        }
        var += proj * proj / (sk[k] * sk[k]);
      }
    }
    const int i = r->n_combinations++;
    memcpy(r->combination + i * np, c, (size_t)np * sizeof *c);
    r->combination_value[i] = value;
    r->combination_halfwidth[i] = r->t_quantile * r->sigma * sqrt(var);
  }
}

/* Standard errors, intervals, correlations and the identifiability verdict
 * from J at the best point, through the singular value decomposition of
 * J_g = J_u diag(1 / (dg/du)) over the parameters not at a bound (see
 * docs/fit.md, "Identifiability"). */
static void errors(vsc_fit *fit, const start_outcome *best) {
  vsc_fit_report *r = &fit->rep;
  const int np = fit->n_par;
  const size_t n = fit->n_points;
  r->sigma = sqrt(r->ssr / r->dof);
  r->t_quantile = gsl_cdf_tdist_Pinv(0.975, (double)r->dof);
  const double t = r->t_quantile;
  double g[VSC_FIT_MAX_PARAMS], dgdu[VSC_FIT_MAX_PARAMS];
  int col[VSC_FIT_MAX_PARAMS], of_col[VSC_FIT_MAX_PARAMS];
  int m = 0, at_bound = 0;
  for (int j = 0; j < np; j++) {
    const fit_param fp = resolved_param(fit, j);
    g[j] = g_of_u(&fp, best->u[j], &dgdu[j]);
    r->value[j] = p_of_g(&fp, g[j]);
    const double scale = fp.has_lo && fp.has_hi ? fabs(fp.ghi - fp.glo) : fmax(1.0, fabs(g[j]));
    const int bound = fabs(dgdu[j]) < AT_BOUND_SLOPE * scale;
    at_bound += bound;
    col[j] = bound ? -1 : m;
    if (!bound) {
      of_col[m++] = j;
    }
    r->determination[j] = bound ? VSC_FIT_AT_BOUND : VSC_FIT_NO_ERRORS;
    r->identifiable[j] = 0;
    r->std_error[j] = r->ci_low[j] = r->ci_high[j] = r->halfwidth_g[j] = NAN;
    r->ci_clipped[j] = 0;
  }
  for (int k = 0; k < np * np; k++) {
    r->correlation[k] = NAN;
  }
  r->n_singular = r->rank = r->n_undetermined = r->n_combinations = 0;
  size_t used = strlen(r->note);
  gsl_matrix *a = m > 0 && best->jac_ok ? gsl_matrix_alloc(n, (size_t)m) : NULL;
  gsl_matrix *v = m > 0 ? gsl_matrix_alloc((size_t)m, (size_t)m) : NULL;
  gsl_vector *s = m > 0 ? gsl_vector_alloc((size_t)m) : NULL;
  double colnorm[VSC_FIT_MAX_PARAMS];
  int svd_ok = a != NULL && v != NULL && s != NULL;
  if (svd_ok) {
    for (int c = 0; c < m; c++) {
      const int j = of_col[c];
      double ss = 0.0;
      for (size_t i = 0; i < n; i++) {
        const double x = gsl_matrix_get(best->J, i, (size_t)j) / dgdu[j];
        gsl_matrix_set(a, i, (size_t)c, x);
        ss += x * x;
      }
      colnorm[c] = sqrt(ss);
    }
    /* one-sided Jacobi: small singular values to high relative accuracy */
    svd_ok = gsl_linalg_SV_decomp_jacobi(a, v, s) == GSL_SUCCESS;
  }
  if (m > 0 && !svd_ok) {
    used = note_add(r->note, sizeof r->note, used, "no Jacobian at the solution: no errors");
  }
  if (svd_ok) {
    /* singular values in descending order, vectors over all parameters */
    int order[VSC_FIT_MAX_PARAMS];
    for (int k = 0; k < m; k++) {
      order[k] = k;
    }
    for (int k = 1; k < m; k++) {
      for (int q = k; q > 0 && gsl_vector_get(s, (size_t)order[q]) > gsl_vector_get(s, (size_t)order[q - 1]); q--) {
        const int tmp = order[q];
        order[q] = order[q - 1];
        order[q - 1] = tmp;
      }
    }
    double sk[VSC_FIT_MAX_PARAMS];
    int structural[VSC_FIT_MAX_PARAMS];
    r->n_singular = m;
    const double s1 = gsl_vector_get(s, (size_t)order[0]);
    for (int k = 0; k < m; k++) {
      sk[k] = gsl_vector_get(s, (size_t)order[k]);
      r->singular_value[k] = sk[k];
      structural[k] = !(sk[k] > VSC_FIT_RANK_RTOL * s1);
      r->rank += !structural[k];
      const int undetermined = structural[k] || t * r->sigma / sk[k] > VSC_FIT_HALFWIDTH_MAX;
      r->n_undetermined += undetermined;
      /* sign: the largest component positive, for a reproducible report */
      int big = 0;
      for (int c = 1; c < m; c++) {
        big = fabs(gsl_matrix_get(v, (size_t)c, (size_t)order[k])) >
                      fabs(gsl_matrix_get(v, (size_t)big, (size_t)order[k]))
                  ? c
                  : big;
      }
      const double sign = gsl_matrix_get(v, (size_t)big, (size_t)order[k]) < 0.0 ? -1.0 : 1.0;
      for (int j = 0; j < np; j++) {
        r->singular_vector[k * np + j] = col[j] >= 0 ? sign * gsl_matrix_get(v, (size_t)col[j], (size_t)order[k]) : 0.0;
      }
    }
    const double *vk = r->singular_vector;
    /* per parameter: in a null direction, or its marginal half-width */
    double pvals[VSC_FIT_MAX_PARAMS];
    memcpy(pvals, r->value, (size_t)np * sizeof *pvals);
    for (int j = 0; j < np; j++) {
      if (col[j] < 0) {
        continue;
      }
      int in_null = 0;
      double var = 0.0;
      for (int k = 0; k < m; k++) {
        if (structural[k]) {
          in_null = in_null || fabs(vk[k * np + j]) >= INVOLVE_MIN;
        } else {
          var += vk[k * np + j] * vk[k * np + j] / (sk[k] * sk[k]);
        }
      }
      const double sg = r->sigma * sqrt(var);
      r->halfwidth_g[j] = in_null ? INFINITY : t * sg;
      if (in_null) {
        r->determination[j] = !(colnorm[col[j]] > VSC_FIT_RANK_RTOL * s1) ? VSC_FIT_NO_EFFECT : VSC_FIT_COMBINATION;
      } else if (t * sg > VSC_FIT_HALFWIDTH_MAX) {
        r->determination[j] = VSC_FIT_POORLY_DETERMINED;
      } else {
        r->determination[j] = VSC_FIT_DETERMINED;
        r->identifiable[j] = 1;
        const fit_param fp = resolved_param(fit, j);
        const double p = r->value[j];
        r->std_error[j] = fp.space == VSC_FIT_LOG ? p * sg : fp.scale * sg;
        int lo = 0, hi = 0;
        r->ci_low[j] = clip_end(fit, j, pvals, g[j], g[j] - t * sg, &lo);
        r->ci_high[j] = clip_end(fit, j, pvals, g[j], g[j] + t * sg, &hi);
        r->ci_clipped[j] = lo | (hi << 1);
      }
    }
    /* correlations of the determined parameters: (J_g^T J_g)^+ over the
     * directions that are not null */
    for (int i = 0; i < np; i++) {
      for (int j = 0; j < np; j++) {
        if (!r->identifiable[i] || !r->identifiable[j]) {
          continue;
        }
        double cij = 0.0, cii = 0.0, cjj = 0.0;
        for (int k = 0; k < m; k++) {
          if (!structural[k]) {
            const double w = 1.0 / (sk[k] * sk[k]);
            cij += vk[k * np + i] * vk[k * np + j] * w;
            cii += vk[k * np + i] * vk[k * np + i] * w;
            cjj += vk[k * np + j] * vk[k * np + j] * w;
          }
        }
        r->correlation[i * np + j] = i == j ? 1.0 : cij / sqrt(cii * cjj);
      }
    }
    /* what is determined among the parameters that are not determined alone */
    int set[VSC_FIT_MAX_PARAMS], n_set = 0;
    for (int j = 0; j < np; j++) {
      if (r->determination[j] == VSC_FIT_COMBINATION || r->determination[j] == VSC_FIT_POORLY_DETERMINED) {
        set[n_set++] = j;
      }
    }
    if (n_set > 0 && r->n_undetermined > 0) {
      combinations(r, set, n_set, g, vk, sk, structural, m, m - r->n_undetermined);
    }
  }
  gsl_matrix_free(a);
  gsl_matrix_free(v);
  gsl_vector_free(s);
  r->identified = 1;
  for (int j = 0; j < np; j++) {
    r->identified = r->identified && r->identifiable[j];
  }
  /* the note, in words */
  char list[3][256] = {"", "", ""};
  const vsc_fit_determination kinds[3] = {VSC_FIT_NO_EFFECT, VSC_FIT_COMBINATION, VSC_FIT_POORLY_DETERMINED};
  for (int q = 0; q < 3; q++) {
    size_t lu = 0;
    for (int j = 0; j < np && lu < sizeof list[q]; j++) {
      if (r->determination[j] == kinds[q]) {
        lu += (size_t)snprintf(list[q] + lu, sizeof list[q] - lu, "%s%s", lu ? ", " : "", fit->par[j].key);
      }
    }
  }
  char text[sizeof r->note];
  if (list[0][0]) {
    snprintf(text, sizeof text, "the data do not depend on %s", list[0]);
    used = note_add(r->note, sizeof r->note, used, text);
  }
  if (list[1][0] || list[2][0]) {
    char both[2 * sizeof list[0] + 4];
    snprintf(both, sizeof both, "%s%s%s", list[1], list[1][0] && list[2][0] ? ", " : "", list[2]);
    char comb[256] = "";
    for (int i = 0; i < r->n_combinations; i++) {
      const size_t cu = strlen(comb);
      if (cu < sizeof comb) {
        snprintf(comb + cu, sizeof comb - cu, "%s", i ? " and " : " (only ");
        vsc_fit_combination_string(fit, r->combination + i * np, comb + strlen(comb), sizeof comb - strlen(comb));
      }
    }
    if (r->n_combinations > 0 && strlen(comb) + 16 < sizeof comb) {
      strcat(comb, r->n_combinations == 1 ? " is determined)" : " are determined)");
    }
    snprintf(text, sizeof text, "not determined by the data: %.250s%s", both, comb);
    used = note_add(r->note, sizeof r->note, used, text);
  }
  if (at_bound) {
    snprintf(text, sizeof text, "%d parameter(s) at a bound", at_bound);
    note_add(r->note, sizeof r->note, used, text);
  }
}

int vsc_fit_run(vsc_fit *fit, vsc_error *err) {
  vsc_error local;
  if (err == NULL) {
    err = &local;
  }
  memset(err, 0, sizeof *err);
  if (fit == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_run: NULL fit");
  }
  vsc_gsl_quiet_once();
  vsc_fit_report *r = &fit->rep;
  memset(r, 0, sizeof *r);
  r->reason = VSC_FIT_NOT_RUN;
  fit->have_model = 0;
  fit->evals = fit->failed = 0;
  fit->fail_msg[0] = '\0';
  if (fit->n_ds == 0) {
    return vsc_error_set(err, VSC_EINVAL, "", "no dataset to fit");
  }
  if (fit->n_par == 0) {
    return vsc_error_set(err, VSC_EINVAL, "", "no free parameter");
  }
  size_t n = 0;
  for (int d = 0; d < fit->n_ds; d++) {
    fit->ds[d].offset = n;
    n += fit->ds[d].n;
  }
  fit->n_points = n;
  if (n <= (size_t)fit->n_par) {
    return vsc_error_set(err, VSC_EINVAL, "", "%zu data point(s) for %d free parameter(s): need at least %d", n,
                         fit->n_par, fit->n_par + 1);
  }
  int rc = prepare_params(fit, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const size_t p = (size_t)fit->n_par;
  r->n_points = n;
  r->n_params = fit->n_par;
  r->dof = (int)(n - p);

  free(fit->scratch);
  free(fit->ev);
  free(fit->jac_r);
  free(fit->task_rc);
  free(fit->task_err);
  const size_t slots = (size_t)EVAL_SLOTS(fit->n_par);
  fit->scratch = malloc(n * sizeof *fit->scratch);
  fit->ev = malloc(slots * sizeof *fit->ev);
  fit->jac_r = malloc(2 * p * n * sizeof *fit->jac_r);
  fit->task_rc = malloc(slots * (size_t)fit->n_ds * sizeof *fit->task_rc);
  fit->task_err = malloc(slots * (size_t)fit->n_ds * sizeof *fit->task_err);
  if (fit->scratch == NULL || fit->ev == NULL || fit->jac_r == NULL || fit->task_rc == NULL || fit->task_err == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
  }
  double u0[VSC_FIT_MAX_PARAMS];
  for (size_t j = 0; j < p; j++) {
    const fit_param fp = resolved_param(fit, (int)j);
    u0[j] = u_of_g(&fp, g_of_p(&fp, fp.p0));
  }
  /* The starting point must simulate: otherwise say why, now. */
  if ((rc = residuals(fit, u0, fit->scratch, err)) != VSC_OK) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", fit->fail_msg);
    return vsc_error_set(err, VSC_EINVAL, "", "the simulation fails at the starting values: %s", msg);
  }

  eval_ctx ec = {fit, 0};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = f_cb;
  fdf.df = df_cb;
  fdf.fvv = NULL;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &ec;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.trs = gsl_multifit_nlinear_trs_lm;
  gsl_multifit_nlinear_workspace *w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, p);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  start_outcome cur, best;
  cur.J = gsl_matrix_alloc(n, p);
  best.J = gsl_matrix_alloc(n, p);
  if (w == NULL || rng == NULL || cur.J == NULL || best.J == NULL) {
    rc = vsc_error_set(err, VSC_ENOMEM, "", "out of memory");
    goto done;
  }
  gsl_rng_set(rng, fit->prm.seed);
  best.ssr = INFINITY;
  best.reason = VSC_FIT_FAILED;
  best.converged = 0;
  best.iterations = 0;
  best.jac_ok = 0;
  memcpy(best.u, u0, p * sizeof *u0);
  for (int s = 0; s < fit->prm.starts && !ec.stop; s++) {
    double us[VSC_FIT_MAX_PARAMS];
    if (s == 0) {
      memcpy(us, u0, p * sizeof *us);
    } else {
      random_start(fit, rng, u0, us);
    }
    one_start(fit, s, us, w, &fdf, &cur);
    r->starts++;
    r->starts_converged += cur.converged;
    /* Lowest residual wins; a converged start beats an unconverged one
     * with the same residual. */
    if (cur.ssr < best.ssr || (cur.ssr == best.ssr && cur.converged && !best.converged)) {
      gsl_matrix *keep = best.J;
      best = cur;
      best.J = keep;
      gsl_matrix_memcpy(best.J, cur.J);
      r->best_start = s;
    }
  }
  r->converged = best.converged;
  r->reason = best.reason;
  r->iterations = best.iterations;
  r->ssr = best.ssr;
  r->rms = sqrt(best.ssr / (double)n);
  if (best.reason == VSC_FIT_FAILED && fit->fail_msg[0]) {
    snprintf(r->note, sizeof r->note, "%s", fit->fail_msg);
  }
  if (isfinite(best.ssr)) {
    errors(fit, &best);
    /* The model at the best point, for reports and plots. */
    if (residuals(fit, best.u, fit->scratch, err) == VSC_OK) {
      for (int d = 0; d < fit->n_ds; d++) {
        for (size_t i = 0; i < fit->ds[d].n; i++) {
          fit->ds[d].model[i] = fit->scratch[fit->ds[d].offset + i] + fit->ds[d].y[i];
        }
      }
      fit->have_model = 1;
    }
  } else {
    physical(fit, best.u, r->value);
    for (size_t j = 0; j < p; j++) {
      r->std_error[j] = r->ci_low[j] = r->ci_high[j] = NAN;
    }
  }
  r->evaluations = fit->evals;
  r->failed_evaluations = fit->failed;
  if (best.converged) {
    rc = VSC_OK;
    memset(err, 0, sizeof *err);
  } else {
    const char *why = reason_detail[best.reason];
    rc = vsc_error_set(err, VSC_ENOCONV, "", "the fit did not converge: %s%s%s", why, r->note[0] ? "; " : "", r->note);
  }
done:
  gsl_matrix_free(cur.J);
  gsl_matrix_free(best.J);
  gsl_rng_free(rng);
  gsl_multifit_nlinear_free(w);
  return rc;
}

/* ---- results --------------------------------------------------------------- */

const vsc_fit_report *vsc_fit_get_report(const vsc_fit *fit) { return fit ? &fit->rep : NULL; }

int vsc_fit_n_params(const vsc_fit *fit) { return fit ? fit->n_par : 0; }

const char *vsc_fit_param_key(const vsc_fit *fit, int i) {
  return (fit && i >= 0 && i < fit->n_par) ? fit->par[i].key : NULL;
}

int vsc_fit_n_datasets(const vsc_fit *fit) { return fit ? fit->n_ds : 0; }

const char *vsc_fit_dataset_name(const vsc_fit *fit, int d) {
  return (fit && d >= 0 && d < fit->n_ds) ? fit->ds[d].name : NULL;
}

int vsc_fit_apply(const vsc_fit *fit, vsc_config *cfg, vsc_error *err) {
  if (fit == NULL || cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_apply: NULL argument");
  }
  if (fit->rep.reason == VSC_FIT_NOT_RUN) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_apply: the fit has not been run");
  }
  for (int j = 0; j < fit->n_par; j++) {
    const int rc = vsc_config_set_number(cfg, fit->par[j].key, fit->rep.value[j], err);
    if (rc != VSC_OK) {
      return rc;
    }
  }
  return VSC_OK;
}

const double *vsc_fit_dataset_model(const vsc_fit *fit, int d, size_t *n) {
  if (fit == NULL || d < 0 || d >= fit->n_ds || !fit->have_model) {
    return NULL;
  }
  if (n) {
    *n = fit->ds[d].n;
  }
  return fit->ds[d].model;
}

int vsc_fit_dataset_config(const vsc_fit *fit, int d, vsc_config *out, vsc_error *err) {
  if (fit == NULL || out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_dataset_config: NULL argument");
  }
  if (fit->rep.reason == VSC_FIT_NOT_RUN) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_dataset_config: the fit has not been run");
  }
  if (d < 0 || d >= fit->n_ds) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_dataset_config: dataset %d out of range 0 .. %d", d,
                         fit->n_ds - 1);
  }
  return dataset_config(fit, &fit->ds[d], fit->rep.value, out, err);
}

/* Appends text at buf + *used (truncated to n), keeping in *used the
 * length the whole text needs, as snprintf counts. */
static void append(char *buf, size_t n, size_t *used, const char *text) {
  const size_t len = strlen(text);
  if (*used < n) {
    snprintf(buf + *used, n - *used, "%s", text);
  }
  *used += len;
}

int vsc_fit_combination_string(const vsc_fit *fit, const double *coef, char *buf, size_t n) {
  if (fit == NULL || coef == NULL || (buf == NULL && n > 0)) {
    return -1;
  }
  if (n > 0) {
    buf[0] = '\0';
  }
  double c[VSC_FIT_MAX_PARAMS], cmax = 0.0;
  for (int j = 0; j < fit->n_par; j++) {
    /* a linear-space g is p / |p0|: the coefficient on p itself */
    const vsc_fit_space sp = fit->rep.space[j] != VSC_FIT_AUTO ? fit->rep.space[j] : fit->par[j].space;
    c[j] = sp == VSC_FIT_LINEAR ? coef[j] / fit->par[j].scale : coef[j];
    cmax = fmax(cmax, fabs(coef[j]));
  }
  size_t used = 0;
  int terms = 0;
  for (int j = 0; j < fit->n_par; j++) {
    if (!(fabs(coef[j]) >= 1e-3 * cmax) || coef[j] == 0.0) {
      continue;
    }
    const vsc_fit_space sp = fit->rep.space[j] != VSC_FIT_AUTO ? fit->rep.space[j] : fit->par[j].space;
    const char *sign = c[j] < 0.0 ? (terms ? " - " : "-") : (terms ? " + " : "");
    append(buf, n, &used, sign);
    char piece[128];
    snprintf(piece, sizeof piece, "%.3g ", fabs(c[j]));
    if (strcmp(piece, "1 ") != 0) {
      append(buf, n, &used, piece);
    }
    if (sp == VSC_FIT_LINEAR) {
      append(buf, n, &used, fit->par[j].key);
    } else {
      snprintf(piece, sizeof piece, "ln(%s)", fit->par[j].key);
      append(buf, n, &used, piece);
    }
    terms++;
  }
  return (int)used;
}

/* ---- the results as schema records ---------------------------------------- */

/* 1 when there is nothing to report: no fit, no output, or not run yet. */
static int not_run(const vsc_fit *fit, const void *out) {
  return fit == NULL || out == NULL || fit->rep.reason == VSC_FIT_NOT_RUN;
}

int vsc_fit_get_summary(const vsc_fit *fit, vsc_fit_summary *out) {
  if (not_run(fit, out)) {
    return VSC_EINVAL;
  }
  const vsc_fit_report *r = &fit->rep;
  memset(out, 0, sizeof *out);
  out->converged = r->converged;
  snprintf(out->reason, sizeof out->reason, "%s", vsc_fit_reason_string(r->reason));
  out->identified = r->identified;
  snprintf(out->note, sizeof out->note, "%s", r->note);
  out->iterations = r->iterations;
  out->evaluations = r->evaluations;
  out->failed_evaluations = r->failed_evaluations;
  out->starts = r->starts;
  out->starts_converged = r->starts_converged;
  out->best_start = r->best_start + 1;
  out->points = (long)r->n_points;
  out->dof = r->dof;
  out->rms = r->rms;
  out->sigma = r->sigma;
  out->t_quantile = r->t_quantile;
  out->rank = r->rank;
  out->rank_rtol = VSC_FIT_RANK_RTOL;
  out->halfwidth_max = VSC_FIT_HALFWIDTH_MAX;
  return VSC_OK;
}

int vsc_fit_get_parameter(const vsc_fit *fit, int j, vsc_fit_parameter *out) {
  if (not_run(fit, out) || j < 0 || j >= fit->n_par) {
    return VSC_EINVAL;
  }
  const vsc_fit_report *r = &fit->rep;
  const fit_param *fp = &fit->par[j];
  memset(out, 0, sizeof *out);
  snprintf(out->key, sizeof out->key, "%s", fp->key);
  out->space = r->space[j];
  out->start = fp->p0;
  out->value = r->value[j];
  out->std_error = r->std_error[j];
  out->ci_low = r->ci_low[j];
  out->ci_high = r->ci_high[j];
  out->ci_low_clipped = (r->ci_clipped[j] & 1) != 0;
  out->ci_high_clipped = (r->ci_clipped[j] & 2) != 0;
  out->identifiable = r->identifiable[j];
  out->determination = (int)r->determination[j];
  out->halfwidth_g = r->halfwidth_g[j];
  out->lower_bound = fp->lower;
  out->upper_bound = fp->upper;
  return VSC_OK;
}

/* coef without the terms below 1e-3 of the largest (and NaN ones): the
 * terms a combination's text and its coefficients show. */
static void leading_terms(const vsc_fit *fit, const double *coef, double *out) {
  double cmax = 0.0;
  for (int j = 0; j < fit->n_par; j++) {
    cmax = fmax(cmax, fabs(coef[j]));
  }
  for (int j = 0; j < VSC_FIT_MAX_PARAMS; j++) {
    out[j] = (j < fit->n_par && fabs(coef[j]) >= 1e-3 * cmax) ? coef[j] : 0.0;
  }
}

int vsc_fit_n_directions(const vsc_fit *fit) {
  return (fit && fit->rep.reason != VSC_FIT_NOT_RUN) ? fit->rep.n_undetermined : 0;
}

int vsc_fit_get_direction(const vsc_fit *fit, int k, vsc_fit_direction *out) {
  if (not_run(fit, out) || k < 0 || k >= vsc_fit_n_directions(fit)) {
    return VSC_EINVAL;
  }
  const vsc_fit_report *r = &fit->rep;
  const int i = r->n_singular - r->n_undetermined + k;
  const double *v = r->singular_vector + (size_t)i * (size_t)r->n_params;
  memset(out, 0, sizeof *out);
  out->singular_value = r->singular_value[i];
  out->rank_deficient = !(out->singular_value > VSC_FIT_RANK_RTOL * r->singular_value[0]);
  out->halfwidth = out->singular_value > 0.0 ? r->t_quantile * r->sigma / out->singular_value : INFINITY;
  leading_terms(fit, v, out->coefficients);
  vsc_fit_combination_string(fit, v, out->text, sizeof out->text);
  return VSC_OK;
}

int vsc_fit_n_combinations(const vsc_fit *fit) {
  return (fit && fit->rep.reason != VSC_FIT_NOT_RUN) ? fit->rep.n_combinations : 0;
}

/* The product prod_j p_j^c_j that a combination of log-space parameters
 * (sum_j c_j ln p_j) stands for, into buf; 0 when a linear-space parameter
 * takes part (no product form) or it does not fit. */
static int product_form(const vsc_fit *fit, const double *c, char *buf, size_t n) {
  size_t used = 0;
  buf[0] = '\0';
  for (int j = 0; j < fit->n_par; j++) {
    if (c[j] == 0.0) {
      continue;
    }
    if (fit->rep.space[j] != VSC_FIT_LOG) {
      buf[0] = '\0';
      return 0;
    }
    char power[32] = "";
    snprintf(power, sizeof power, "^%.3g", c[j]);
    if (strcmp(power, "^1") == 0) {
      power[0] = '\0';
    }
    if (used < n) {
      used += (size_t)snprintf(buf + used, n - used, "%s%s%s", used ? " * " : "", fit->par[j].key, power);
    }
  }
  if (!(used > 0 && used < n)) {
    buf[0] = '\0';
    return 0;
  }
  return 1;
}

int vsc_fit_get_combination(const vsc_fit *fit, int i, vsc_fit_combination *out) {
  if (not_run(fit, out) || i < 0 || i >= vsc_fit_n_combinations(fit)) {
    return VSC_EINVAL;
  }
  const vsc_fit_report *r = &fit->rep;
  const double *c = r->combination + (size_t)i * (size_t)r->n_params;
  memset(out, 0, sizeof *out);
  leading_terms(fit, c, out->coefficients);
  vsc_fit_combination_string(fit, c, out->text, sizeof out->text);
  out->value = r->combination_value[i];
  out->halfwidth = r->combination_halfwidth[i];
  out->has_product = product_form(fit, out->coefficients, out->product_text, sizeof out->product_text);
  out->product_value = out->has_product ? exp(out->value) : NAN;
  out->product_low = out->has_product ? exp(out->value - out->halfwidth) : NAN;
  out->product_high = out->has_product ? exp(out->value + out->halfwidth) : NAN;
  return VSC_OK;
}

int vsc_fit_get_dataset(const vsc_fit *fit, int d, vsc_fit_dataset_result *out) {
  if (not_run(fit, out) || d < 0 || d >= fit->n_ds) {
    return VSC_EINVAL;
  }
  const fit_dataset *ds = &fit->ds[d];
  memset(out, 0, sizeof *out);
  snprintf(out->name, sizeof out->name, "%s", ds->name);
  out->kind = (int)ds->kind;
  out->points = (long)ds->n;
  out->rms = NAN;
  if (fit->have_model && ds->n > 0) {
    double ss = 0.0;
    for (size_t k = 0; k < ds->n; k++) {
      const double e = ds->model[k] - ds->y[k];
      ss += e * e;
    }
    out->rms = sqrt(ss / (double)ds->n);
  }
  return VSC_OK;
}
