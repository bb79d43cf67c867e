/* Parameter identification (src/fit.c) and the sample times of vsc_run it
 * relies on. The fits run on synthetic data made by the simulator with
 * known parameters: a fit must give those parameters back (exactly without
 * noise, inside its reported intervals with noise), and its standard
 * errors must match the scatter of the estimates over noise realisations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit_synth.h"
#include "viscodea/viscodea.h"
#include "vtest.h"

/* ---- helpers ------------------------------------------------------------- */

/* Independent Gent stress (Pa) at equibiaxial stretch a. */
static double gent(double mu, double jlim, double a) {
  const double i1m3 = 2.0 * a * a + pow(a, -4.0) - 3.0;
  return mu * (a * a - pow(a, -4.0)) / (1.0 - i1m3 / jlim);
}

/* Closed form of (1') for V at stretch lam, no branches, compliant electrodes. */
static double volts_elastic(const vsc_config *c, double lam) {
  const double lp = c->prestretch;
  const double h0 = c->thickness_m;
  const double a = gent(c->equilibrium.mu_Pa, c->equilibrium.jlim, lam) -
                   gent(c->equilibrium.mu_Pa, c->equilibrium.jlim, lp) * lam / lp;
  return sqrt(a * h0 * h0 / (c->permittivity_F_per_m * pow(lam, 4.0)));
}

/* The triangle waveform, written out here. */
static double triangle(const vsc_config *c, double t) {
  const double period = 2.0 * c->voltage.peak_V / c->voltage.ramp_V_per_s;
  const double tc = fmod(t, period);
  return tc <= 0.5 * period ? c->voltage.ramp_V_per_s * tc
                            : c->voltage.peak_V - c->voltage.ramp_V_per_s * (tc - 0.5 * period);
}

/* Deterministic Gaussian noise: a 64-bit LCG and Box-Muller. */
typedef struct noise_gen {
  unsigned long long s;
} noise_gen;

static double uniform01(noise_gen *g) {
  g->s = g->s * 6364136223846793005ULL + 1442695040888963407ULL;
  return ((double)(g->s >> 11) + 0.5) / 9007199254740992.0;
}

static double gaussian(noise_gen *g) {
  const double u1 = uniform01(g);
  const double u2 = uniform01(g);
  return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

/* Per-cycle maxima of cfg. */
static int cycle_max(const vsc_config *cfg, double *cyc, double *out) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  vsc_result *r = NULL;
  vsc_error e;
  if (vsc_run(cfg, &o, &r, &e) != VSC_OK) {
    vsc_result_free(r);
    return -1;
  }
  for (int i = 0; i < vsc_result_n_cycles(r); i++) {
    cyc[i] = i + 1;
    out[i] = vsc_result_cycle(r, i)->max_strain;
  }
  vsc_result_free(r);
  return 0;
}

static void uniform_times(const vsc_config *c, size_t n, double *t) {
  const double t_end = vsc_config_period_s(c) * c->voltage.cycles;
  for (size_t i = 0; i < n; i++) {
    t[i] = t_end * (double)(i + 1) / (double)n;
  }
}

static int inside(const vsc_fit_report *r, int j, double truth) {
  return r->ci_low[j] <= truth && truth <= r->ci_high[j];
}

/* ---- sample times ---------------------------------------------------------- */

static void test_samples_elastic(void) {
  /* No branch: the stretch is the elastic equilibrium at V(t), in closed form. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.n_branches = 0;
  c.voltage.peak_V = 2500.0;
  c.voltage.cycles = 2;
  const double t[] = {0.0, 1.234, 5.0, 10.0, 10.000001, 17.5, 20.0, 33.3, 40.0};
  const size_t n = sizeof t / sizeof t[0];
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.sample_times_s = t;
  o.n_sample_times = n;
  vsc_result *r = NULL;
  vsc_error e;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_OK);
  CHECK(vsc_result_sample_rows(r) == n);
  const size_t cols = vsc_result_history_cols(r);
  const double *s = vsc_result_sample_data(r);
  for (size_t i = 0; i < n && s; i++) {
    CHECK_CLOSE(s[i * cols + 0], t[i], 0.0, 0.0);
    CHECK_CLOSE(s[i * cols + 1], triangle(&c, t[i]), 1e-12, 1e-9);
    const double lam = s[i * cols + 2];
    if (t[i] > 0.0) {
      CHECK_CLOSE(volts_elastic(&c, lam), s[i * cols + 1], 1e-8, 1e-3);
    }
    CHECK_CLOSE(s[i * cols + cols - 1], lam * lam / (c.prestretch * c.prestretch) - 1.0, 1e-12, 1e-15);
  }
  vsc_result_free(r);
}

static void test_samples_match_history(void) {
  /* Samples at history times are the same CVODE output as the history. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 3;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.compute_steady = 0;
  vsc_result *h = NULL;
  vsc_error e;
  CHECK(vsc_run(&c, &o, &h, &e) == VSC_OK);
  const size_t rows = vsc_result_history_rows(h);
  const size_t cols = vsc_result_history_cols(h);
  const double *hd = vsc_result_history_data(h);
  double t[16];
  size_t n = 0;
  double last = -1.0;
  for (size_t i = 7; i < rows && n < 16; i += rows / 15) {
    if (hd[i * cols] > last) {
      t[n++] = hd[i * cols];
      last = hd[i * cols];
    }
  }
  o.sample_times_s = t;
  o.n_sample_times = n;
  vsc_result *s = NULL;
  CHECK(vsc_run(&c, &o, &s, &e) == VSC_OK);
  /* the extra stops do not change the history */
  CHECK(vsc_result_history_rows(s) == rows);
  for (size_t k = 0; k < n; k++) {
    for (size_t i = 0; i < rows; i++) {
      if (hd[i * cols] == t[k]) {
        for (size_t j = 0; j < cols; j++) {
          CHECK_CLOSE(vsc_result_sample_data(s)[k * cols + j], hd[i * cols + j], 1e-12, 1e-14);
        }
        break;
      }
    }
  }
  vsc_result_free(h);
  vsc_result_free(s);
}

static void test_samples_bad(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_HYDROGEL);
  c.voltage.cycles = 2;
  vsc_run_options o;
  vsc_run_options_default(&o);
  vsc_result *r = NULL;
  vsc_error e;
  const double late[] = {1.0, 64.5};     /* the run ends at 64 s */
  const double back[] = {1.0, 2.0, 2.0}; /* not strictly increasing */
  const double neg[] = {-1.0};
  const double nan_t[] = {NAN};
  o.sample_times_s = late;
  o.n_sample_times = 2;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_EINVAL && r == NULL && strstr(e.message, "outside the run"));
  o.sample_times_s = back;
  o.n_sample_times = 3;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_EINVAL && strstr(e.message, "increase strictly"));
  o.sample_times_s = neg;
  o.n_sample_times = 1;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_EINVAL);
  o.sample_times_s = nan_t;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_EINVAL);
  o.sample_times_s = NULL;
  CHECK(vsc_run(&c, &o, &r, &e) == VSC_EINVAL);
}

/* ---- recovery ----------------------------------------------------------------- */

static const char *const three_keys[] = {"equilibrium.mu", "branch.beta.mu", "branch.beta.tau"};

static vsc_fit *three_param_fit(const vsc_config *truth, const double *t, const double *y, size_t n) {
  vsc_config start = *truth;
  start.equilibrium.mu_Pa *= 1.3;
  start.branch[0].spring.mu_Pa *= 0.7;
  start.branch[0].tau_s *= 2.0;
  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "synthetic", &start, VSC_FIT_HISTORY, t, y, n, &e) == VSC_OK);
  for (int j = 0; j < 3; j++) {
    CHECK(vsc_fit_add_parameter(f, three_keys[j], VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  }
  return f;
}

static void truth_values(const vsc_config *c, double *v) {
  for (int j = 0; j < 3; j++) {
    vsc_config_get_number(c, three_keys[j], &v[j], NULL);
  }
}

typedef struct progress_log {
  int calls;
  int last_iteration;
  int monotone; /* rms never rises between accepted iterations of start 0 */
  double last_rms;
  int stop_after;
} progress_log;

static int on_progress(const vsc_fit_progress *p, void *user) {
  progress_log *log = user;
  if (p->start == 0) {
    if (log->calls > 0 && p->rms > log->last_rms * (1.0 + 1e-12)) {
      log->monotone = 0;
    }
    log->last_rms = p->rms;
    log->last_iteration = p->iteration;
  }
  log->calls++;
  return log->stop_after > 0 && log->calls >= log->stop_after;
}

static void test_recover_noise_free(void) {
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 10;
  enum { N = 120 };
  double t[N], y[N], v[3];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  truth_values(&truth, v);
  vsc_fit *f = three_param_fit(&truth, t, y, N);
  progress_log log = {0, 0, 1, 0.0, 0};
  vsc_fit_set_callback(f, on_progress, &log);
  vsc_error e;
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(r->converged == 1);
  CHECK(r->reason == VSC_FIT_SMALL_STEP || r->reason == VSC_FIT_SMALL_GRADIENT);
  CHECK(r->n_points == N && r->n_params == 3 && r->dof == N - 3);
  /* well posed: full rank, every parameter determined, no combination to name */
  CHECK(r->identified && r->rank == 3 && r->n_singular == 3 && r->n_undetermined == 0 && r->n_combinations == 0);
  CHECK(r->singular_value[0] >= r->singular_value[1] && r->singular_value[1] >= r->singular_value[2] &&
        r->singular_value[2] > 1e3 * VSC_FIT_RANK_RTOL * r->singular_value[0]);
  CHECK(log.calls == r->iterations + 1 && log.last_iteration == r->iterations && log.monotone);
  /* the data are the simulator's own output: the misfit is at round-off */
  CHECK(r->rms < 1e-9);
  for (int j = 0; j < 3; j++) {
    CHECK(r->space[j] == VSC_FIT_LOG);
    /* Exact recovery: the only misfit left is the integrator's round-off
     * (rms ~ 1e-13), so the intervals collapse to ~1e-13 relative and the
     * "inside the interval" test belongs to the noisy cases below. */
    CHECK_CLOSE(r->value[j], v[j], 1e-10, 0.0);
    CHECK(r->identifiable[j] && r->ci_high[j] - r->ci_low[j] < 1e-10 * v[j]);
    CHECK(r->correlation[j * 3 + j] == 1.0 || fabs(r->correlation[j * 3 + j] - 1.0) < 1e-12);
  }
  /* the model at the fit reproduces the data; apply() writes the values */
  size_t nm = 0;
  const double *m = vsc_fit_dataset_model(f, 0, &nm);
  CHECK(m != NULL && nm == N);
  for (size_t i = 0; m && i < N; i++) {
    CHECK_CLOSE(m[i], y[i], 0.0, 1e-9);
  }
  vsc_config out;
  vsc_config_init_seed(&out, VSC_SEED_HYDROGEL);
  CHECK(vsc_fit_apply(f, &out, &e) == VSC_OK);
  CHECK_CLOSE(out.branch[0].tau_s, r->value[2], 0.0, 0.0);
  CHECK(vsc_fit_n_params(f) == 3 && strcmp(vsc_fit_param_key(f, 1), "branch.beta.mu") == 0);
  CHECK(vsc_fit_param_key(f, 3) == NULL && vsc_fit_dataset_model(f, 1, NULL) == NULL);
  /* the configuration the model was simulated with: the fitted values in,
   * and simulated again at the data times, the same model */
  vsc_config dc;
  CHECK(vsc_fit_dataset_config(f, 0, &dc, &e) == VSC_OK);
  CHECK(dc.equilibrium.mu_Pa == r->value[0] && dc.branch[0].tau_s == r->value[2] && dc.voltage.cycles == 10);
  double again[N];
  CHECK(strain_at(&dc, t, N, again) == 0);
  for (size_t i = 0; m && i < N; i++) {
    CHECK(again[i] == m[i]);
  }
  CHECK(vsc_fit_dataset_config(f, 1, &dc, &e) == VSC_EINVAL);
  vsc_fit_free(f);
}

static void test_recover_noisy(void) {
  /* 30 cycles, 300 points, noise 1e-3 in strain (about 0.5 % of the signal). */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  enum { N = 300 };
  double t[N], y[N], v[3];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  truth_values(&truth, v);
  noise_gen g = {12345};
  const double sigma = 1e-3;
  for (int i = 0; i < N; i++) {
    y[i] += sigma * gaussian(&g);
  }
  vsc_fit *f = three_param_fit(&truth, t, y, N);
  vsc_error e;
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(r->converged);
  /* the residual is the noise: sigma estimated within 15 % (chi^2, 297 dof: 8 % is 2 sd) */
  CHECK_CLOSE(r->sigma, sigma, 0.15, 0.0);
  CHECK_CLOSE(r->t_quantile, 1.968, 1e-3, 0.0); /* t_{0.975, 297} from tables */
  for (int j = 0; j < 3; j++) {
    CHECK(inside(r, j, v[j]));
    CHECK(r->std_error[j] > 0.0 && r->std_error[j] < 0.02 * v[j]);
    /* the interval is g +- t se in log space: its geometric centre is the value */
    CHECK_CLOSE(sqrt(r->ci_low[j] * r->ci_high[j]), r->value[j], 1e-12, 0.0);
    CHECK_CLOSE(log(r->ci_high[j] / r->value[j]), r->t_quantile * r->std_error[j] / r->value[j], 1e-12, 0.0);
  }
  /* correlations are a symmetric matrix with unit diagonal, entries in [-1, 1] */
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      CHECK(fabs(r->correlation[i * 3 + j] - r->correlation[j * 3 + i]) < 1e-14);
      CHECK(fabs(r->correlation[i * 3 + j]) <= 1.0 + 1e-12);
    }
  }
  vsc_fit_free(f);
}

static void test_error_calibration(void) {
  /* Over R noise realisations, the scatter of the estimates must match the
   * reported standard errors and the 95 % intervals must cover the truth
   * about 95 % of the time. Two parameters, 4 cycles, per-cycle-free
   * history data: small enough to repeat. */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 4;
  enum { N = 60, R = 24 };
  double t[N], y0[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y0) == 0);
  const double sigma = 2e-3;
  noise_gen g = {777};
  double sum = 0.0, sum2 = 0.0, se_mean = 0.0;
  int covered = 0, ok = 0;
  for (int k = 0; k < R; k++) {
    for (int i = 0; i < N; i++) {
      y[i] = y0[i] + sigma * gaussian(&g);
    }
    vsc_config start = truth;
    start.equilibrium.mu_Pa *= 1.1;
    start.branch[0].spring.mu_Pa *= 0.9;
    vsc_fit *f = NULL;
    vsc_fit_new(&f, NULL);
    vsc_fit_add_dataset(f, "d", &start, VSC_FIT_HISTORY, t, y, N, NULL);
    vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_LINEAR, NAN, NAN, NULL);
    vsc_fit_add_parameter(f, "branch.beta.mu", VSC_FIT_LINEAR, NAN, NAN, NULL);
    if (vsc_fit_run(f, NULL) == VSC_OK) {
      const vsc_fit_report *r = vsc_fit_get_report(f);
      ok++;
      sum += r->value[0];
      sum2 += r->value[0] * r->value[0];
      se_mean += r->std_error[0];
      covered += inside(r, 0, truth.equilibrium.mu_Pa);
      covered += inside(r, 1, truth.branch[0].spring.mu_Pa);
    }
    vsc_fit_free(f);
  }
  CHECK(ok == R);
  const double mean = sum / ok;
  const double sd = sqrt((sum2 - ok * mean * mean) / (ok - 1));
  se_mean /= ok;
  /* sd of R = 24 draws is within ~30 % of the true sd at 2 sigma */
  CHECK_CLOSE(sd, se_mean, 0.35, 0.0);
  /* unbiased to within the standard error of the mean */
  CHECK(fabs(mean - truth.equilibrium.mu_Pa) < 3.0 * se_mean / sqrt((double)ok));
  /* 48 intervals at 95 %: P(covered < 41) ~ 1 % */
  CHECK(covered >= 41);
}

static void test_joint_electrode(void) {
  /* The seed's situation: one carbon-grease (compliant) and one hydrogel
   * experiment share the elastomer; only the hydrogel one sees the
   * electrode. Grease: time history; hydrogel: per-cycle maxima. */
  vsc_config grease, gel;
  vsc_config_init_seed(&grease, VSC_SEED_CARBON_GREASE);
  vsc_config_init_seed(&gel, VSC_SEED_HYDROGEL);
  enum { N = 150 };
  double t[N], yg[N], cyc[30], yh[30];
  uniform_times(&grease, N, t);
  CHECK(strain_at(&grease, t, N, yg) == 0);
  CHECK(cycle_max(&gel, cyc, yh) == 0);
  noise_gen g = {99};
  for (int i = 0; i < N; i++) {
    yg[i] += 5e-4 * gaussian(&g);
  }
  for (int i = 0; i < 30; i++) {
    yh[i] += 5e-4 * gaussian(&g);
  }
  const double mu_e = gel.electrode.mu_Pa;
  /* start: every free value off by 20-50 % */
  vsc_config sg = grease, sh = gel;
  sg.equilibrium.mu_Pa = sh.equilibrium.mu_Pa = 20e3;
  sg.branch[0].spring.mu_Pa = sh.branch[0].spring.mu_Pa = 50e3;
  sg.branch[0].tau_s = sh.branch[0].tau_s = 300.0;
  sg.electrode.mu_Pa = sh.electrode.mu_Pa = 1.2e3;
  vsc_fit *f = NULL;
  vsc_error e;
  vsc_fit_new(&f, &e);
  CHECK(vsc_fit_add_dataset(f, "grease", &sg, VSC_FIT_HISTORY, t, yg, N, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "hydrogel", &sh, VSC_FIT_CYCLE_MAX, cyc, yh, 30, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "branch.beta.mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "branch.beta.tau", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  CHECK(vsc_fit_add_parameter(f, "electrode.mu", VSC_FIT_AUTO, 10.0, 1e5, &e) == VSC_OK);
  const int rc = vsc_fit_run(f, &e);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "joint fit: %s\n", e.message);
  }
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(r->n_points == N + 30);
  CHECK(r->identified && r->rank == 4 && r->n_undetermined == 0);
  CHECK(r->identifiable[3] && inside(r, 3, mu_e));
  CHECK(r->std_error[3] < 0.2 * mu_e);
  CHECK(inside(r, 0, grease.equilibrium.mu_Pa) && inside(r, 1, grease.branch[0].spring.mu_Pa) &&
        inside(r, 2, grease.branch[0].tau_s));
  CHECK(vsc_fit_n_datasets(f) == 2 && strcmp(vsc_fit_dataset_name(f, 1), "hydrogel") == 0);
  vsc_fit_free(f);

  /* the grease data alone cannot see the electrode: reported, not invented */
  vsc_fit_new(&f, &e);
  vsc_fit_add_dataset(f, "grease", &sg, VSC_FIT_HISTORY, t, yg, N, &e);
  vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e);
  vsc_fit_add_parameter(f, "electrode.mu", VSC_FIT_AUTO, NAN, NAN, &e);
  vsc_fit_run(f, &e);
  r = vsc_fit_get_report(f);
  CHECK(r->identifiable[0] && !r->identifiable[1] && isnan(r->std_error[1]));
  CHECK(r->determination[0] == VSC_FIT_DETERMINED && r->determination[1] == VSC_FIT_NO_EFFECT);
  CHECK(!r->identified && r->rank == 1 && r->n_undetermined == 1 && r->n_combinations == 0);
  CHECK(strstr(r->note, "the data do not depend on electrode.mu") != NULL);
  /* the null direction is electrode.mu alone */
  CHECK(fabs(r->singular_vector[1 * 2 + 1]) > 0.999 && r->singular_value[1] == 0.0);
  vsc_fit_free(f);
}

static void test_other_waveforms(void) {
  /* The run's span: cycles x period, or the step's own length. */
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  double end = 0.0;
  int cycles = 0;
  vsc_error e;
  CHECK(vsc_config_run_span(&c, &end, &cycles, &e) == VSC_OK && cycles == 30);
  CHECK_CLOSE(end, 30 * 2 * 4000.0 / 250.0, 1e-15, 0.0);
  vsc_config step = c;
  step.voltage.waveform = VSC_WAVE_STEP;
  step.voltage.rise_s = 10.0;
  step.voltage.hold_s = 50.0;
  CHECK(vsc_config_run_span(&step, &end, &cycles, &e) == VSC_OK && cycles == 1);
  CHECK_CLOSE(end, 60.0, 1e-15, 0.0);

  /* A creep test (step) and a raised-cosine history give tau back. */
  vsc_config sine = c;
  sine.voltage.waveform = VSC_WAVE_SINE;
  sine.voltage.frequency_Hz = 1.0 / 32.0;
  sine.voltage.cycles = 4;
  step.voltage.peak_V = 3000.0;
  const vsc_config *cases[] = {&sine, &step};
  for (int k = 0; k < 2; k++) {
    enum { N = 50 };
    double t[N], y[N];
    CHECK(vsc_config_run_span(cases[k], &end, NULL, &e) == VSC_OK);
    for (int i = 0; i < N; i++) {
      t[i] = end * (i + 1) / N;
    }
    CHECK(strain_at(cases[k], t, N, y) == 0);
    vsc_config start = *cases[k];
    start.branch[0].tau_s = 250.0;
    vsc_fit *f = NULL;
    vsc_fit_new(&f, &e);
    CHECK(vsc_fit_add_dataset(f, "w", &start, VSC_FIT_HISTORY, t, y, N, &e) == VSC_OK);
    CHECK(vsc_fit_add_parameter(f, "branch.beta.tau", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
    CHECK(vsc_fit_run(f, &e) == VSC_OK);
    CHECK_CLOSE(vsc_fit_get_report(f)->value[0], 400.0, 1e-9, 0.0);
    vsc_fit_free(f);
    /* a time past the end of the run is refused */
    t[N - 1] = end * 1.001;
    vsc_fit_new(&f, &e);
    CHECK(vsc_fit_add_dataset(f, "w", &start, VSC_FIT_HISTORY, t, y, N, &e) == VSC_EINVAL &&
          strstr(e.message, "outside the run"));
    vsc_fit_free(f);
  }
}

/* ---- options ------------------------------------------------------------------ */

static void test_bounds_and_starts(void) {
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 4;
  enum { N = 40 };
  double t[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  vsc_config start = truth;
  start.branch[0].tau_s = 150.0;
  vsc_error e;

  /* bounds around the truth: recovered; outside it: stuck at the bound */
  const double lo[] = {100.0, 100.0};
  const double hi[] = {1000.0, 300.0};
  for (int k = 0; k < 2; k++) {
    vsc_fit *f = NULL;
    vsc_fit_new(&f, &e);
    vsc_fit_add_dataset(f, "d", &start, VSC_FIT_HISTORY, t, y, N, &e);
    CHECK(vsc_fit_add_parameter(f, "branch.beta.tau", VSC_FIT_LOG, lo[k], hi[k], &e) == VSC_OK);
    vsc_fit_run(f, &e);
    const vsc_fit_report *r = vsc_fit_get_report(f);
    if (k == 0) {
      CHECK(r->converged && r->identifiable[0]);
      CHECK_CLOSE(r->value[0], 400.0, 1e-6, 0.0);
    } else {
      CHECK(r->value[0] < 300.0 && r->value[0] > 299.0);
      CHECK(!r->identifiable[0] && strstr(r->note, "bound") != NULL);
    }
    vsc_fit_free(f);
  }

  /* several starts: deterministic, the best one kept */
  double first = 0.0;
  for (int k = 0; k < 2; k++) {
    vsc_fit *f = NULL;
    vsc_fit_new(&f, &e);
    vsc_fit_add_dataset(f, "d", &start, VSC_FIT_HISTORY, t, y, N, &e);
    vsc_fit_add_parameter(f, "branch.beta.tau", VSC_FIT_LOG, 10.0, 1e4, &e);
    vsc_fit_params p;
    vsc_fit_params_default(&p);
    p.starts = 3;
    p.seed = 5;
    CHECK(vsc_fit_set_params(f, &p, &e) == VSC_OK);
    CHECK(vsc_fit_run(f, &e) == VSC_OK);
    const vsc_fit_report *r = vsc_fit_get_report(f);
    CHECK(r->starts == 3 && r->starts_converged >= 1 && r->best_start >= 0 && r->best_start < 3);
    CHECK_CLOSE(r->value[0], 400.0, 1e-6, 0.0);
    if (k == 0) {
      first = r->value[0];
    } else {
      CHECK(r->value[0] == first);
    }
    vsc_fit_free(f);
  }
}

static void test_not_converged(void) {
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 3;
  enum { N = 30 };
  double t[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  vsc_config start = truth;
  start.equilibrium.mu_Pa = 40e3;
  vsc_error e;
  vsc_fit *f = NULL;
  vsc_fit_new(&f, &e);
  vsc_fit_add_dataset(f, "d", &start, VSC_FIT_HISTORY, t, y, N, &e);
  vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  p.max_iterations = 1;
  vsc_fit_set_params(f, &p, &e);
  CHECK(vsc_fit_run(f, &e) == VSC_ENOCONV);
  CHECK(strstr(e.message, "did not converge") != NULL);
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(!r->converged && r->reason == VSC_FIT_MAX_ITERATIONS && r->iterations == 1);

  /* the callback can stop it */
  p.max_iterations = 100;
  vsc_fit_set_params(f, &p, &e);
  progress_log log = {0, 0, 1, 0.0, 2};
  vsc_fit_set_callback(f, on_progress, &log);
  CHECK(vsc_fit_run(f, &e) == VSC_ENOCONV);
  r = vsc_fit_get_report(f);
  CHECK(r->reason == VSC_FIT_STOPPED && log.calls == 2);
  vsc_fit_free(f);
  CHECK(strcmp(vsc_fit_reason_string(VSC_FIT_NO_PROGRESS),
               "not converged: no step reduces the residual (trust region collapsed)") == 0);
}

/* ---- identifiability ------------------------------------------------------------ */

/* A fit of keys[0..n_keys-1] (log space, no bounds) to data y at times t
 * from cfg, with the starts in start[]. */
static vsc_fit *keys_fit(const vsc_config *cfg, const double *t, const double *y, size_t n, const char *const *keys,
                         const double *start, int n_keys) {
  vsc_config c = *cfg;
  vsc_error e;
  for (int j = 0; j < n_keys; j++) {
    CHECK(vsc_config_set_number(&c, keys[j], start[j], &e) == VSC_OK);
  }
  vsc_fit *f = NULL;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "d", &c, VSC_FIT_HISTORY, t, y, n, &e) == VSC_OK);
  for (int j = 0; j < n_keys; j++) {
    CHECK(vsc_fit_add_parameter(f, keys[j], VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  }
  return f;
}

/* The schema records of a rank-deficient fit of (eps, H0) (getters of
 * viscodea.h: what `fit --json` and the Python binding write) against the
 * report and what the test below knows of the answer. */
static void check_records(const vsc_fit *f, size_t n_points) {
  const vsc_fit_report *r = vsc_fit_get_report(f);
  vsc_fit_summary sum;
  CHECK(vsc_fit_get_summary(f, &sum) == VSC_OK);
  CHECK(sum.converged == 1 && sum.identified == 0 && sum.rank == 1 && sum.best_start == r->best_start + 1);
  CHECK(strcmp(sum.reason, vsc_fit_reason_string(r->reason)) == 0 && sum.points == (long)n_points);
  CHECK(sum.rms == r->rms && sum.rank_rtol == VSC_FIT_RANK_RTOL && sum.halfwidth_max == VSC_FIT_HALFWIDTH_MAX);
  for (int j = 0; j < 2; j++) {
    vsc_fit_parameter p;
    CHECK(vsc_fit_get_parameter(f, j, &p) == VSC_OK);
    CHECK(strcmp(p.key, vsc_fit_param_key(f, j)) == 0 && p.value == r->value[j] && p.space == VSC_FIT_LOG);
    CHECK(p.determination == VSC_FIT_COMBINATION && !p.identifiable && isnan(p.std_error) && isnan(p.ci_low));
    CHECK(isnan(p.lower_bound) && isnan(p.upper_bound) && !p.ci_low_clipped && !p.ci_high_clipped);
  }
  vsc_fit_parameter p;
  CHECK(vsc_fit_get_parameter(f, 2, &p) == VSC_EINVAL && vsc_fit_get_parameter(f, -1, &p) == VSC_EINVAL);
  CHECK(vsc_fit_n_directions(f) == 1);
  vsc_fit_direction d;
  CHECK(vsc_fit_get_direction(f, 0, &d) == VSC_OK && vsc_fit_get_direction(f, 1, &d) == VSC_EINVAL);
  CHECK(vsc_fit_get_direction(f, 0, &d) == VSC_OK);
  CHECK(d.singular_value == r->singular_value[1] && d.rank_deficient == 1);
  CHECK(fabs(fabs(d.coefficients[0]) - 2.0 / sqrt(5.0)) < 1e-4 &&
        fabs(fabs(d.coefficients[1]) - 1.0 / sqrt(5.0)) < 1e-4);
  CHECK(d.coefficients[2] == 0.0 && strstr(d.text, "ln(elastomer.permittivity)") != NULL);
  CHECK(vsc_fit_n_combinations(f) == 1);
  vsc_fit_combination c;
  CHECK(vsc_fit_get_combination(f, 0, &c) == VSC_OK && vsc_fit_get_combination(f, 1, &c) == VSC_EINVAL);
  CHECK(c.coefficients[0] == 1.0 && fabs(c.coefficients[1] + 2.0) < 1e-4 && c.value == r->combination_value[0]);
  CHECK(strcmp(c.text, "ln(elastomer.permittivity) - 2 ln(elastomer.thickness)") == 0);
  /* both terms in log space: the product eps H0^-2 */
  CHECK(c.has_product == 1 && strcmp(c.product_text, "elastomer.permittivity * elastomer.thickness^-2") == 0);
  CHECK(c.product_value == exp(c.value) && c.product_low == exp(c.value - c.halfwidth) &&
        c.product_high == exp(c.value + c.halfwidth));
  vsc_fit_dataset_result ds;
  CHECK(vsc_fit_get_dataset(f, 0, &ds) == VSC_OK && vsc_fit_get_dataset(f, 1, &ds) == VSC_EINVAL);
  size_t n = 0;
  const double *m = vsc_fit_dataset_model(f, 0, &n);
  CHECK(strcmp(ds.name, "d") == 0 && ds.kind == VSC_FIT_HISTORY && ds.points == (long)n_points && n == n_points);
  /* one dataset: its rms is the fit's */
  CHECK(m != NULL && fabs(ds.rms - r->rms) <= 1e-12 * r->rms);
}

static void test_rank_deficient(void) {
  /* With compliant electrodes the data depend on the permittivity and the
   * thickness only through eps V^2 / h^2 = eps V^2 lambda^4 / H0^2: the
   * fit must say that ln(eps) - 2 ln(H0) is determined and neither alone,
   * with noise (the combination's interval then covers the truth) and
   * without (where only the rank test can see it). */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 4;
  enum { N = 80 };
  double t[N], y0[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y0) == 0);
  noise_gen g = {7};
  for (int i = 0; i < N; i++) {
    y[i] = y0[i] + 1e-3 * gaussian(&g);
  }
  const char *const keys[] = {"elastomer.permittivity", "elastomer.thickness"};
  const double start[] = {3.5e-11, 1.2e-3};
  const double truth_comb = log(truth.permittivity_F_per_m) - 2.0 * log(truth.thickness_m);
  for (int noisy = 1; noisy >= 0; noisy--) {
    vsc_fit *f = keys_fit(&truth, t, noisy ? y : y0, N, keys, start, 2);
    vsc_error e;
    CHECK(vsc_fit_run(f, &e) == VSC_OK); /* it converges: the verdict is not about convergence */
    const vsc_fit_report *r = vsc_fit_get_report(f);
    CHECK(r->converged && !r->identified);
    for (int j = 0; j < 2; j++) {
      CHECK(r->determination[j] == VSC_FIT_COMBINATION && !r->identifiable[j]);
      CHECK(isnan(r->std_error[j]) && isnan(r->ci_low[j]) && isnan(r->ci_high[j]) && isinf(r->halfwidth_g[j]));
      CHECK(isnan(r->correlation[j * 2 + (1 - j)]));
    }
    CHECK(r->n_singular == 2 && r->rank == 1 && r->n_undetermined == 1);
    CHECK(r->singular_value[1] < VSC_FIT_RANK_RTOL * r->singular_value[0]);
    /* the free direction keeps eps / H0^2: (2, 1) / sqrt 5 */
    CHECK_CLOSE(r->singular_vector[2 + 0], 2.0 / sqrt(5.0), 0.0, 1e-4);
    CHECK_CLOSE(r->singular_vector[2 + 1], 1.0 / sqrt(5.0), 0.0, 1e-4);
    /* the determined combination, scaled to ln(eps) - 2 ln(H0) */
    CHECK(r->n_combinations == 1);
    CHECK(r->combination[0] == 1.0);
    CHECK_CLOSE(r->combination[1], -2.0, 0.0, 1e-4);
    CHECK_CLOSE(r->combination_value[0], log(r->value[0]) + r->combination[1] * log(r->value[1]), 1e-14, 0.0);
    CHECK(r->combination_halfwidth[0] > 0.0 && r->combination_halfwidth[0] < 0.05);
    /* noise-free: as close as the small-step test lets LM get (xtol |u|, |u| ~ 24) */
    CHECK(fabs(r->combination_value[0] - truth_comb) <= (noisy ? r->combination_halfwidth[0] : 1e-5));
    char text[200];
    CHECK(vsc_fit_combination_string(f, r->combination, text, sizeof text) ==
          (int)strlen("ln(elastomer.permittivity) - 2 ln(elastomer.thickness)"));
    CHECK(strcmp(text, "ln(elastomer.permittivity) - 2 ln(elastomer.thickness)") == 0);
    CHECK(strstr(r->note, "ln(elastomer.permittivity) - 2 ln(elastomer.thickness) is determined") != NULL);
    /* truncated output still reports the length it needed */
    char small[8];
    CHECK(vsc_fit_combination_string(f, r->combination, small, sizeof small) == (int)strlen(text) &&
          strlen(small) == 7);
    check_records(f, N);
    vsc_fit_free(f);
  }
}

static void test_near_degenerate(void) {
  /* A weak Maxwell branch (beta mu = 500 Pa against 24.5 kPa) is all that
   * separates the permittivity from the equilibrium modulus (the rest of
   * the model depends on eps / mu): identifiable in principle, and the
   * noise-free fit finds both, but with noise 1e-3 on two cycles each 95 %
   * interval is wider than the value (a factor e either way). */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 2;
  truth.branch[0].spring.mu_Pa = 500.0;
  enum { N = 64 };
  double t[N], y0[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y0) == 0);
  noise_gen g = {11};
  for (int i = 0; i < N; i++) {
    y[i] = y0[i] + 1e-3 * gaussian(&g);
  }
  const char *const keys[] = {"equilibrium.mu", "elastomer.permittivity"};
  const double start[] = {20e3, 4.11e-11};
  vsc_error e;

  vsc_fit *f = keys_fit(&truth, t, y0, N, keys, start, 2);
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(r->identified && r->rank == 2 && r->n_undetermined == 0);
  CHECK_CLOSE(r->value[0], truth.equilibrium.mu_Pa, 1e-7, 0.0);
  /* ... though badly conditioned */
  CHECK(r->singular_value[0] / r->singular_value[1] > 300.0);
  vsc_fit_free(f);

  f = keys_fit(&truth, t, y, N, keys, start, 2);
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  r = vsc_fit_get_report(f);
  CHECK(r->converged && !r->identified && r->rank == 2 && r->n_undetermined == 1);
  for (int j = 0; j < 2; j++) {
    CHECK(r->determination[j] == VSC_FIT_POORLY_DETERMINED && !r->identifiable[j] && isnan(r->ci_low[j]));
    CHECK(isfinite(r->halfwidth_g[j]) && r->halfwidth_g[j] > VSC_FIT_HALFWIDTH_MAX);
  }
  /* the poorly determined direction: both up together (eps / mu fixed) */
  CHECK(r->singular_vector[2 + 0] > 0.6 && r->singular_vector[2 + 1] > 0.6);
  CHECK(r->t_quantile * r->sigma / r->singular_value[1] > VSC_FIT_HALFWIDTH_MAX);
  /* what the data do determine: about ln(mu) - ln(eps), to well under 1 */
  CHECK(r->n_combinations == 1 && r->combination[0] == 1.0 && fabs(r->combination[1] + 1.0) < 0.05);
  CHECK(r->combination_halfwidth[0] < 0.1 * VSC_FIT_HALFWIDTH_MAX);
  CHECK(strstr(r->note, "not determined by the data: equilibrium.mu, elastomer.permittivity") != NULL);
  vsc_fit_free(f);
}

static void test_interval_admissible(void) {
  /* A prestretch of 1.05 fitted to noisy data: g +- t sigma_g reaches below
   * 1, which no configuration accepts (elastomer.prestretch must be > 1).
   * The interval ends at the admissible limit instead, marked clipped. */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 1;
  truth.prestretch = 1.05;
  enum { N = 16 };
  double t[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  noise_gen g = {2};
  for (int i = 0; i < N; i++) {
    y[i] += 3e-3 * gaussian(&g);
  }
  const char *const keys[] = {"elastomer.prestretch"};
  const double start[] = {1.05};
  vsc_fit *f = keys_fit(&truth, t, y, N, keys, start, 1);
  vsc_error e;
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  const vsc_fit_report *r = vsc_fit_get_report(f);
  CHECK(r->identified && r->identifiable[0]);
  const double half = r->t_quantile * r->std_error[0] / r->value[0]; /* in ln p */
  CHECK(r->value[0] * exp(-half) < 1.0);                             /* the unclipped end is inadmissible */
  CHECK(r->ci_clipped[0] == 1);
  CHECK(r->ci_low[0] > 1.0 && r->ci_low[0] < 1.0 + 1e-9);
  CHECK_CLOSE(r->ci_high[0], r->value[0] * exp(half), 1e-12, 0.0);
  vsc_fit_free(f);

  /* an upper --bound clips the other end the same way */
  vsc_config c = truth;
  vsc_fit_new(&f, &e);
  vsc_fit_add_dataset(f, "d", &c, VSC_FIT_HISTORY, t, y, N, &e);
  CHECK(vsc_fit_add_parameter(f, "elastomer.prestretch", VSC_FIT_LOG, NAN, 1.1, &e) == VSC_OK);
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  r = vsc_fit_get_report(f);
  CHECK(r->identifiable[0] && r->ci_clipped[0] == 3 && r->ci_low[0] > 1.0);
  CHECK(r->ci_high[0] <= 1.1 && r->ci_high[0] > 1.1 - 1e-9);
  vsc_fit_free(f);
}

static void test_circuit_strain(void) {
  /* With a series resistor the history has film voltage and charge after
   * the areal strain: the fit compares the strain all the same. */
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  truth.voltage.cycles = 2;
  truth.circuit.resistance_ohm = 1e6;
  truth.geometry.electrode_radius_m = 0.01;
  enum { N = 40 };
  double t[N], y[N];
  uniform_times(&truth, N, t);
  CHECK(strain_at(&truth, t, N, y) == 0);
  const char *const keys[] = {"equilibrium.mu"};
  const double start[] = {20e3};
  vsc_fit *f = keys_fit(&truth, t, y, N, keys, start, 1);
  vsc_error e;
  CHECK(vsc_fit_run(f, &e) == VSC_OK);
  CHECK_CLOSE(vsc_fit_get_report(f)->value[0], 24.5e3, 1e-8, 0.0);
  vsc_fit_free(f);
}

/* ---- bad input ------------------------------------------------------------------- */

static void test_bad_input(void) {
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 2; /* the run ends at 64 s */
  const double t[] = {1.0, 2.0, 3.0, 4.0};
  const double y[] = {0.1, 0.2, 0.3, 0.4};
  vsc_fit *f = NULL;
  vsc_error e;
  CHECK(vsc_fit_new(&f, &e) == VSC_OK);

  const double t_nan[] = {1.0, NAN, 3.0};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t_nan, y, 3, &e) == VSC_EINVAL &&
        strstr(e.message, "point 1"));
  const double y_inf[] = {0.1, 0.2, INFINITY};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t, y_inf, 3, &e) == VSC_EINVAL &&
        strstr(e.message, "point 2"));
  const double t_back[] = {1.0, 3.0, 2.0};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t_back, y, 3, &e) == VSC_EINVAL &&
        strstr(e.message, "increase"));
  const double t_late[] = {1.0, 65.0};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t_late, y, 2, &e) == VSC_EINVAL &&
        strstr(e.message, "outside"));
  const double cyc_frac[] = {1.0, 1.5};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_CYCLE_MAX, cyc_frac, y, 2, &e) == VSC_EINVAL &&
        strstr(e.message, "whole"));
  const double cyc_big[] = {1.0, 3.0};
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_CYCLE_MAX, cyc_big, y, 2, &e) == VSC_EINVAL &&
        strstr(e.message, "1 .. 2"));
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t, y, 0, &e) == VSC_EINVAL);
  CHECK(vsc_fit_add_dataset(f, "", &c, VSC_FIT_HISTORY, t, y, 4, &e) == VSC_EINVAL);
  vsc_config bad = c;
  bad.equilibrium.mu_Pa = -1.0;
  CHECK(vsc_fit_add_dataset(f, "a", &bad, VSC_FIT_HISTORY, t, y, 4, &e) == VSC_EINVAL &&
        strstr(e.message, "dataset 'a'") && strcmp(e.key, "equilibrium.mu") == 0);

  CHECK(vsc_fit_run(f, &e) == VSC_EINVAL && strstr(e.message, "no dataset"));
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t, y, 4, &e) == VSC_OK);
  CHECK(vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t, y, 4, &e) == VSC_EINVAL && strstr(e.message, "twice"));
  CHECK(vsc_fit_run(f, &e) == VSC_EINVAL && strstr(e.message, "no free parameter"));

  /* keys that cannot be fitted */
  CHECK(vsc_fit_add_parameter(f, "equilibrium.muu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EUNKNOWN_KEY);
  CHECK(vsc_fit_add_parameter(f, "equilibrium.model", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EINVAL &&
        strstr(e.message, "not a numeric key"));
  CHECK(vsc_fit_add_parameter(f, "voltage.cycles", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EINVAL &&
        strstr(e.message, "not a real-valued key"));
  CHECK(vsc_fit_add_parameter(f, "branch.gamma.tau", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EUNKNOWN_KEY &&
        strstr(e.message, "no [branch.gamma]"));
  CHECK(vsc_fit_add_parameter(f, "mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EINVAL);
  CHECK(vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, 2.0, 1.0, &e) == VSC_EINVAL &&
        strstr(e.message, "below the upper"));

  /* fewer points than parameters + 1 */
  const char *keys[] = {"equilibrium.mu", "equilibrium.jlim", "branch.beta.mu", "branch.beta.tau"};
  for (int j = 0; j < 4; j++) {
    CHECK(vsc_fit_add_parameter(f, keys[j], VSC_FIT_AUTO, NAN, NAN, &e) == VSC_OK);
  }
  CHECK(vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e) == VSC_EINVAL &&
        strstr(e.message, "twice"));
  CHECK(vsc_fit_run(f, &e) == VSC_EINVAL && strstr(e.message, "4 data point(s) for 4 free parameter(s)"));
  vsc_fit_free(f);

  /* log space needs a positive start; a start outside its bounds */
  vsc_fit_new(&f, &e);
  vsc_config zero = c;
  zero.electrode_thickness_m = 0.0;
  vsc_fit_add_dataset(f, "a", &zero, VSC_FIT_HISTORY, t, y, 4, &e);
  vsc_fit_add_parameter(f, "electrode.thickness", VSC_FIT_LOG, NAN, NAN, &e);
  CHECK(vsc_fit_run(f, &e) == VSC_EINVAL && strstr(e.message, "positive start"));
  vsc_fit_free(f);
  vsc_fit_new(&f, &e);
  vsc_fit_add_dataset(f, "a", &c, VSC_FIT_HISTORY, t, y, 4, &e);
  vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, 30e3, 40e3, &e);
  CHECK(vsc_fit_run(f, &e) == VSC_EINVAL && strstr(e.message, "inside its bounds"));
  vsc_fit_free(f);

  /* a key missing from a later dataset's configuration */
  vsc_fit_new(&f, &e);
  vsc_config nob = c;
  nob.n_branches = 0;
  vsc_fit_add_dataset(f, "with", &c, VSC_FIT_HISTORY, t, y, 4, &e);
  vsc_fit_add_parameter(f, "branch.beta.tau", VSC_FIT_AUTO, NAN, NAN, &e);
  vsc_fit_add_dataset(f, "without", &nob, VSC_FIT_HISTORY, t, y, 4, &e);
  CHECK(vsc_fit_run(f, &e) == VSC_EUNKNOWN_KEY && strstr(e.message, "dataset 'without'"));
  vsc_fit_free(f);

  /* the simulation fails at the start (the membrane folds before the data end) */
  vsc_fit_new(&f, &e);
  vsc_config soft = c;
  soft.permittivity_F_per_m *= 4.0;
  soft.equilibrium.jlim = 1e4; /* no strain stiffening: pull-in at ~1.9 kV, t ~ 7.7 s */
  soft.branch[0].spring.jlim = 1e4;
  const double t_fold[] = {5.0, 10.0, 15.0, 20.0};
  CHECK(vsc_fit_add_dataset(f, "a", &soft, VSC_FIT_HISTORY, t_fold, y, 4, &e) == VSC_OK);
  vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &e);
  int rc = vsc_fit_run(f, &e);
  CHECK(rc == VSC_EINVAL && strstr(e.message, "fails at the starting values") && strstr(e.message, "instability"));
  vsc_fit_free(f);

  /* options */
  vsc_fit_new(&f, &e);
  vsc_fit_params p;
  vsc_fit_params_default(&p);
  p.starts = 0;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_EINVAL && strcmp(e.key, "starts") == 0);
  vsc_fit_params_default(&p);
  p.fd_step = 0.0;
  CHECK(vsc_fit_set_params(f, &p, &e) == VSC_EINVAL && strcmp(e.key, "fd_step") == 0);
  CHECK(vsc_fit_apply(f, &c, &e) == VSC_EINVAL); /* not run yet */
  CHECK(vsc_fit_get_report(f)->reason == VSC_FIT_NOT_RUN);
  vsc_fit_summary sum;
  CHECK(vsc_fit_get_summary(f, &sum) == VSC_EINVAL && vsc_fit_n_directions(f) == 0 && vsc_fit_n_combinations(f) == 0);
  vsc_fit_free(f);
  vsc_fit_free(NULL);
}

int main(void) {
  test_samples_elastic();
  test_samples_match_history();
  test_samples_bad();
  test_recover_noise_free();
  test_recover_noisy();
  test_error_calibration();
  test_joint_electrode();
  test_other_waveforms();
  test_bounds_and_starts();
  test_not_converged();
  test_rank_deficient();
  test_near_degenerate();
  test_interval_admissible();
  test_circuit_strain();
  test_bad_input();
  VTEST_DONE();
}
