/* A fit on several threads (vsc_fit_params.jobs, src/fit.c) gives the
 * report of a fit on one, bit for bit: the Jacobian's simulations run as
 * the tasks of a parallel for, and the counters, the first failure's
 * message and the one-sided fallback are reduced in the order of one
 * thread. Checked on examples/fit/joint.ini's two datasets (the fit the
 * issue measures), on a fit in which one side of every Jacobian column
 * fails (the fallback to a one-sided difference), and on a fit whose
 * datasets fail at the start at different speeds (the message must name
 * the first dataset, not the one that failed first in time). Also run
 * under ThreadSanitizer (`make tsan`). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit_synth.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

#ifndef VISCODEA_EXAMPLES_DIR
#define VISCODEA_EXAMPLES_DIR "examples"
#endif

/* The outcome of one fit: its return, message and report, and the model
 * of every dataset (owned copies). */
typedef struct outcome {
  int rc;
  vsc_error err;
  vsc_fit_report rep;
  int n_ds;
  double *model[4];
  size_t n_model[4];
} outcome;

static void outcome_free(outcome *o) {
  for (int d = 0; d < o->n_ds; d++) {
    free(o->model[d]);
  }
}

/* Runs fit f with jobs threads (other options as given) into o. */
static void run_with(vsc_fit *f, const vsc_fit_params *base, int jobs, outcome *o) {
  memset(o, 0, sizeof *o);
  vsc_fit_params p = *base;
  p.jobs = jobs;
  vsc_error e;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_OK);
  o->rc = vsc_fit_run(f, &o->err);
  o->rep = *vsc_fit_get_report(f);
  o->n_ds = vsc_fit_n_datasets(f);
  for (int d = 0; d < o->n_ds && d < 4; d++) {
    size_t n = 0;
    const double *m = vsc_fit_dataset_model(f, d, &n);
    if (m != NULL) {
      o->model[d] = malloc(n * sizeof *m);
      memcpy(o->model[d], m, n * sizeof *m);
      o->n_model[d] = n;
    }
  }
}

/* Every number of the two outcomes is the same, bit for bit. */
static void check_same(const char *what, const outcome *a, const outcome *b) {
  const vsc_fit_report *x = &a->rep, *y = &b->rep;
  int same = a->rc == b->rc && strcmp(a->err.message, b->err.message) == 0;
  same = same && x->iterations == y->iterations && x->evaluations == y->evaluations &&
         x->failed_evaluations == y->failed_evaluations && x->reason == y->reason && x->starts == y->starts;
  same = same && memcmp(&x->rms, &y->rms, sizeof x->rms) == 0 && memcmp(&x->ssr, &y->ssr, sizeof x->ssr) == 0;
  for (int j = 0; j < x->n_params; j++) {
    same = same && memcmp(&x->value[j], &y->value[j], sizeof(double)) == 0 &&
           memcmp(&x->std_error[j], &y->std_error[j], sizeof(double)) == 0 &&
           memcmp(&x->ci_low[j], &y->ci_low[j], sizeof(double)) == 0 &&
           memcmp(&x->ci_high[j], &y->ci_high[j], sizeof(double)) == 0;
  }
  /* and everything else the report holds (both were zeroed before the run) */
  same = same && memcmp(x, y, sizeof *x) == 0 && a->n_ds == b->n_ds;
  for (int d = 0; d < a->n_ds && d < 4; d++) {
    same = same && a->n_model[d] == b->n_model[d] &&
           (a->n_model[d] == 0 || memcmp(a->model[d], b->model[d], a->n_model[d] * sizeof(double)) == 0);
  }
  if (!same) {
    fprintf(stderr,
            "%s: the outcomes differ:\n  rc %d / %d, iterations %d / %d, evaluations %ld / %ld, failed %ld / %ld,\n"
            "  rms %.17g / %.17g, value[0] %.17g / %.17g\n  '%s'\n  '%s'\n",
            what, a->rc, b->rc, x->iterations, y->iterations, x->evaluations, y->evaluations, x->failed_evaluations,
            y->failed_evaluations, x->rms, y->rms, x->value[0], y->value[0], a->err.message, b->err.message);
  }
  CHECK(same);
}

/* ---- the joint fit of examples/fit/joint.ini ------------------------------ */

/* f with joint.ini's datasets (their files read as `viscodea fit` reads
 * them) and its four free parameters. 0 or -1. */
static int joint_fit(vsc_fit *f) {
  vsc_ini *ini = NULL;
  vsc_error e;
  vsc_config base;
  if (vsc_ini_read(VISCODEA_EXAMPLES_DIR "/fit/joint.ini", &ini, &e) != VSC_OK ||
      vsc_ini_config(ini, &base, VSC_INI_DATASETS, &e) != VSC_OK) {
    fprintf(stderr, "joint.ini: %s\n", e.message);
    vsc_ini_free(ini);
    return -1;
  }
  int rc = 0;
  for (int d = 0; d < vsc_ini_n_datasets(ini) && rc == 0; d++) {
    vsc_config dc;
    vsc_table *t = NULL;
    vsc_fit_data_kind kind;
    rc = vsc_ini_dataset_config(ini, d, &base, &dc, &e) == VSC_OK &&
                 vsc_table_read(vsc_ini_dataset_file(ini, d), &t, &e) == VSC_OK
             ? 0
             : -1;
    const size_t n = t ? vsc_table_rows(t) : 0;
    double *x = malloc((n + 1) * sizeof *x), *y = malloc((n + 1) * sizeof *y);
    if (rc == 0 && (vsc_fit_table_points(t, vsc_ini_dataset_name(ini, d), &dc, &kind, x, y, &e) != VSC_OK ||
                    vsc_fit_add_dataset(f, vsc_ini_dataset_name(ini, d), &dc, kind, x, y, n, &e) != VSC_OK)) {
      rc = -1;
    }
    if (rc != 0) {
      fprintf(stderr, "joint.ini, dataset %d: %s\n", d, e.message);
    }
    free(x);
    free(y);
    vsc_table_free(t);
  }
  vsc_ini_free(ini);
  const char *keys[] = {"equilibrium.mu", "branch.beta.mu", "branch.beta.tau", "electrode.mu"};
  for (int j = 0; j < 4 && rc == 0; j++) {
    rc = vsc_fit_add_parameter(f, keys[j], VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK ? 0 : -1;
  }
  return rc;
}

static void test_joint(void) {
  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  CHECK(joint_fit(f) == 0);
  CHECK(vsc_fit_n_datasets(f) == 2);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  CHECK(p.jobs == 1);
  outcome one, three;
  run_with(f, &p, 1, &one);
  run_with(f, &p, 3, &three);
  /* a real fit: it converged after several iterations, from wrong starts */
  CHECK(one.rc == VSC_OK && one.rep.converged && one.rep.iterations >= 3 && one.rep.evaluations > 20);
  CHECK(one.rep.identified && fabs(one.rep.value[2] / 400.0 - 1.0) < 0.1);
  check_same("joint fit, jobs 1 and 3", &one, &three);
  /* two starts (the second random) and 2 threads: the same again */
  p.starts = 2;
  outcome s1, s2;
  run_with(f, &p, 1, &s1);
  run_with(f, &p, 2, &s2);
  CHECK(s1.rep.starts == 2 && s1.rep.evaluations > one.rep.evaluations);
  check_same("joint fit, 2 starts, jobs 1 and 2", &s1, &s2);
  outcome_free(&one);
  outcome_free(&three);
  outcome_free(&s1);
  outcome_free(&s2);
  vsc_fit_free(f);
}

/* ---- failing simulations ---------------------------------------------------- */

/* A membrane that folds on the first ramp: no strain stiffening, a high
 * permittivity (pull-in near 1.9 kV, t ~ 7.7 s). */
static void soft_config(vsc_config *c) {
  vsc_config_init_seed(c, VSC_SEED_CARBON_GREASE);
  c->voltage.cycles = 2;
  c->permittivity_F_per_m *= 4.0;
  c->equilibrium.jlim = 1e4;
  c->branch[0].spring.jlim = 1e4;
}

/* When c ends in an instability (s), or -1 without one. */
static double fold_time(const vsc_config *c) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  vsc_result *r = NULL;
  vsc_error e;
  double t = -1.0;
  if (vsc_run(c, &o, &r, &e) >= 0 && vsc_result_instability(r)->occurred) {
    t = vsc_result_instability(r)->time_s;
  }
  vsc_result_free(r);
  return t;
}

/* The permittivity raised by e^h folds the membrane earlier (the pull-in
 * voltage goes as 1/sqrt(permittivity)): data that end just before the
 * start's fold make the + side of that column fail at every Jacobian, so
 * that the fit runs on one-sided differences there. */
static void test_one_sided(void) {
  vsc_config soft;
  soft_config(&soft);
  const double t_fold = fold_time(&soft);
  CHECK(t_fold > 5.0 && t_fold < 10.0);
  vsc_config truth = soft;
  truth.permittivity_F_per_m *= 0.99; /* folds later */
  enum { N = 40 };
  double t[N], y[N];
  for (int i = 0; i < N; i++) {
    t[i] = 0.99 * t_fold * (i + 1) / N;
  }
  CHECK(strain_at(&truth, t, N, y) == 0);
  /* a second dataset that never fails: two datasets per evaluation */
  vsc_config calm;
  vsc_config_init_seed(&calm, VSC_SEED_CARBON_GREASE);
  calm.voltage.cycles = 1;
  calm.permittivity_F_per_m = soft.permittivity_F_per_m;
  double tc[N], yc[N];
  for (int i = 0; i < N; i++) {
    tc[i] = 30.0 * (i + 1) / N;
  }
  vsc_config calm_truth = calm;
  calm_truth.permittivity_F_per_m = truth.permittivity_F_per_m;
  CHECK(strain_at(&calm_truth, tc, N, yc) == 0);

  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "soft", &soft, VSC_FIT_HISTORY, t, y, N, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "calm", &calm, VSC_FIT_HISTORY, tc, yc, N, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "elastomer.permittivity", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  p.fd_step = 0.05; /* permittivity x e^0.05: pull-in 2.5 % earlier */
  outcome one, two;
  run_with(f, &p, 1, &one);
  run_with(f, &p, 2, &two);
  /* the + side failed (every Jacobian, at least), and the fit still went on */
  CHECK(one.rep.failed_evaluations >= 1 && one.rep.evaluations > one.rep.failed_evaluations + 2);
  CHECK(one.rep.iterations >= 1 && isfinite(one.rep.rms));
  if (one.rep.failed_evaluations < 1) {
    fprintf(stderr, "one-sided: no side failed (rc %d: %s)\n", one.rc, one.err.message);
  }
  check_same("one-sided fallback, jobs 1 and 2", &one, &two);
  outcome_free(&one);
  outcome_free(&two);
  vsc_fit_free(f);
}

/* Both datasets fail at the starting values: "late" after a long creep
 * (27 cycles below the instantaneous pull-in voltage, ~20 times the steps,
 * at a tolerance 1000 times tighter), "early" on its first ramp. With two threads
 * "early" fails first in time, but the message is the first dataset's, as
 * one thread reports it. */
static void test_first_failure(void) {
  vsc_config late, early;
  soft_config(&early);
  late = early;
  late.voltage.cycles = 40;
  late.voltage.peak_V = 1850.0; /* pull-in at ~407 s, cycle 28 */
  late.solver.rtol = 1e-12;
  const double tl = fold_time(&late), te = fold_time(&early);
  CHECK(tl > 40.0 * te && te > 0.0);
  const double x_late[] = {0.5 * tl, 0.9 * tl, 1.1 * tl};
  const double x_early[] = {0.5 * te, 0.9 * te, 1.1 * te};
  const double y[] = {0.1, 0.2, 0.3};
  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "late", &late, VSC_FIT_HISTORY, x_late, y, 3, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "early", &early, VSC_FIT_HISTORY, x_early, y, 3, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  outcome one, two;
  run_with(f, &p, 1, &one);
  run_with(f, &p, 2, &two);
  CHECK(one.rc == VSC_EINVAL && strstr(one.err.message, "fails at the starting values") &&
        strstr(one.err.message, "dataset 'late'") && strstr(one.err.message, "instability"));
  check_same("first failure, jobs 1 and 2", &one, &two);
  outcome_free(&one);
  outcome_free(&two);
  vsc_fit_free(f);
}

/* ---- the option ---------------------------------------------------------- */

static void test_jobs_range(void) {
  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  p.jobs = 0;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_EINVAL && strcmp(e.key, "jobs") == 0 && strstr(e.message, "jobs = 0") &&
        strstr(e.message, "1 to 4096"));
  p.jobs = 1000000;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_EINVAL && strcmp(e.key, "jobs") == 0 &&
        strstr(e.message, "jobs = 1000000") && strstr(e.message, "1 to 4096"));
  p.jobs = 4096;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_OK);
  vsc_fit_free(f);
}

int main(void) {
  test_jobs_range();
  test_joint();
  test_one_sided();
  test_first_failure();
  VTEST_DONE();
}
