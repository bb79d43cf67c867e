/* Responses to each waveform against hand-computable cases:
 *  - an elastic neo-Hookean membrane follows V(lambda) in closed form, so
 *    the maximum stretch of every waveform is the one whose closed-form
 *    voltage is the peak, reached when the supply peaks;
 *  - a slow sine approaches the relaxed quasi-static curve, the gap
 *    falling as f^2 (the lag is O(f), but at the peak the strain rate
 *    vanishes, so the maximum is off by O(f^2));
 *  - a small step (creep test) follows the closed form of the linearised
 *    model, with a relative error falling as V^2 (the linearisation's). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

#define MU 25e3
#define LP 3.0
#define H0 1e-3
#define EPS 4.11e-11

/* Elastic neo-Hookean membrane under the prestretch load: closed form of
 * (1') solved for V: c V^2 lambda^4 = mu (l^2 - l^-4) - (sigma_p / lp) l. */
static double closed_voltage(double l) {
  const double sp = MU * (LP * LP - pow(LP, -4.0));
  const double a = MU * (l * l - pow(l, -4.0)) - sp / LP * l;
  return sqrt(a / (EPS / (H0 * H0) * pow(l, 4.0)));
}

static void elastic(vsc_config *cfg) {
  vsc_config_init(cfg);
  cfg->thickness_m = H0;
  cfg->prestretch = LP;
  cfg->permittivity_F_per_m = EPS;
  cfg->equilibrium = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = MU, .jlim = NAN};
  cfg->voltage.peak_V = 2500.0;
  cfg->voltage.ramp_V_per_s = 100.0;
  cfg->voltage.cycles = 2;
}

static void check_elastic(const vsc_config *cfg, double t_peak, const char *what) {
  vsc_result *r = NULL;
  vsc_error err;
  const int rc = vsc_run(cfg, NULL, &r, &err);
  CHECK(rc == VSC_OK);
  if (rc != VSC_OK) {
    fprintf(stderr, "%s: %s\n", what, err.message);
    return;
  }
  const vsc_cycle *c = vsc_result_cycle(r, 0);
  CHECK_CLOSE(closed_voltage(c->max_stretch), 2500.0, 1e-9, 0.0);
  /* a bipolar sine has two equal peaks, T/4 and 3T/4: either is exact */
  CHECK(fabs(c->time_of_max_s - t_peak) <= 1e-12 * t_peak ||
        (strcmp(what, "sine+-") == 0 && fabs(c->time_of_max_s - 3.0 * t_peak) <= 1e-12 * t_peak));
  CHECK_CLOSE(c->max_strain, (c->max_stretch / LP) * (c->max_stretch / LP) - 1.0, 1e-14, 0.0);
  CHECK_CLOSE(c->film_peak_V, 2500.0, 1e-14, 0.0);
  printf("%-10s max stretch %.12f (closed-form V %.9f V) at %.6f s\n", what, c->max_stretch,
         closed_voltage(c->max_stretch), c->time_of_max_s);
  vsc_result_free(r);
}

static void test_elastic_every_waveform(void) {
  vsc_config cfg;
  elastic(&cfg);
  check_elastic(&cfg, 25.0, "triangle");
  elastic(&cfg);
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.frequency_Hz = 0.02;
  check_elastic(&cfg, 25.0, "sine");
  cfg.voltage.bipolar = 1;
  check_elastic(&cfg, 12.5, "sine+-"); /* +peak at T/4 first; -peak gives the same strain later */
  elastic(&cfg);
  cfg.voltage.waveform = VSC_WAVE_TRAPEZOID;
  cfg.voltage.hold_high_s = 10.0;
  cfg.voltage.hold_low_s = 5.0;
  check_elastic(&cfg, 25.0, "trapezoid"); /* constant over the hold: first reached at 25 s */
  elastic(&cfg);
  cfg.voltage.waveform = VSC_WAVE_STEP;
  cfg.voltage.rise_s = 3.0;
  cfg.voltage.hold_s = 7.0;
  check_elastic(&cfg, 3.0, "step");
  elastic(&cfg);
  FILE *f = fopen("wr_trace.csv", "w");
  if (f) {
    fprintf(f, "time,voltage\n0,0\n2,1000\n5,2500\n6,100\n9,0\n");
    fclose(f);
  }
  cfg.voltage.waveform = VSC_WAVE_CSV;
  snprintf(cfg.voltage.file, sizeof cfg.voltage.file, "wr_trace.csv");
  check_elastic(&cfg, 5.0, "csv");
  remove("wr_trace.csv");
}

/* Seed carbon-grease model with a 400 s dashpot: a sine much slower than
 * tau reaches the relaxed curve (xi = lambda) at its peak. */
static void test_slow_sine(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.peak_V = 3000.0;
  cfg.voltage.cycles = 1;
  cfg.voltage.frequency_Hz = 1e-4;
  double lam_relaxed = 0.0;
  vsc_error err;
  const int qrc = vsc_equilibrium_stretch(&cfg, VSC_QS_RELAXED, 3000.0, &lam_relaxed, &err);
  CHECK(qrc == VSC_OK);
  if (qrc != VSC_OK) {
    fprintf(stderr, "relaxed curve: %s\n", err.message);
  }
  const double e_relaxed = (lam_relaxed / LP) * (lam_relaxed / LP) - 1.0;
  double prev = INFINITY;
  const double freqs[] = {1e-4, 1e-5, 1e-6};
  for (int i = 0; i < 3; i++) {
    cfg.voltage.frequency_Hz = freqs[i];
    vsc_run_options o;
    vsc_run_options_default(&o);
    o.record_history = 0;
    vsc_result *r = NULL;
    CHECK(vsc_run(&cfg, &o, &r, &err) == VSC_OK);
    if (r == NULL) {
      return;
    }
    const double gap = e_relaxed - vsc_result_cycle(r, 0)->max_strain;
    printf("sine f = %g Hz: max strain %.10f, relaxed curve %.10f, gap %.3e\n", freqs[i],
           vsc_result_cycle(r, 0)->max_strain, e_relaxed, gap);
    CHECK(gap > 0.0);                                           /* the dashpot lags: below the relaxed curve */
    CHECK(i == 0 || (gap < 0.02 * prev && gap > 0.005 * prev)); /* ~ f^2: x100 per decade */
    prev = gap;
    vsc_result_free(r);
  }
  CHECK(prev < 1e-4 * e_relaxed);
}

/* Linearised creep of a neo-Hookean model (alpha, one branch beta) about
 * the prestretch: with d = lambda - lp, z = xi - lp, s = c V^2 lp^4,
 *   (k_inf + k_b) d - k_b z = s,  z' = (6/tau)(d - z),
 *   k_b = 6 mu_b / lp,  k_inf = sigma_a'(lp) - sigma_p/lp,
 * so z' = -a z + b s(t), a = k_inf / (T K), b = 1 / (T K), T = tau/6,
 * K = k_inf + k_b; a linear rise of V makes s = s_p (t/r)^2. */
static double creep_d(double t, double s_p, double r, double tau, double mu_a, double mu_b) {
  const double ds_a = mu_a * (2.0 * LP + 4.0 * pow(LP, -5.0));
  const double sp = mu_a * (LP * LP - pow(LP, -4.0));
  const double k_inf = ds_a - sp / LP;
  const double k_b = 6.0 * mu_b / LP;
  const double kk = k_inf + k_b;
  const double tt = tau / 6.0;
  const double a = k_inf / (tt * kk);
  const double b = 1.0 / (tt * kk);
  const double tr = fmin(t, r);
  double z = b * s_p / (r * r) * (tr * tr / a - 2.0 * tr / (a * a) + 2.0 / (a * a * a) * (1.0 - exp(-a * tr)));
  double s = s_p * (tr / r) * (tr / r);
  if (t > r) {
    const double z_inf = s_p / k_inf;
    z = z_inf + (z - z_inf) * exp(-a * (t - r));
    s = s_p;
  }
  return (s + k_b * z) / kk;
}

static double creep_error(double peak_V) {
  const double mu_a = 25e3;
  const double mu_b = 40e3;
  const double tau = 50.0;
  vsc_config cfg;
  elastic(&cfg);
  cfg.equilibrium.mu_Pa = mu_a;
  cfg.n_branches = 1;
  snprintf(cfg.branch[0].name, sizeof cfg.branch[0].name, "beta");
  cfg.branch[0].spring = (vsc_spring){.model = VSC_SPRING_NEO_HOOKEAN, .mu_Pa = mu_b, .jlim = NAN};
  cfg.branch[0].tau_s = tau;
  cfg.voltage.waveform = VSC_WAVE_STEP;
  cfg.voltage.peak_V = peak_V;
  cfg.voltage.rise_s = 20.0;
  cfg.voltage.hold_s = 300.0;
  cfg.solver.rtol = 1e-11;
  cfg.solver.atol = 1e-14;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(&cfg, NULL, &r, &err) != VSC_OK) {
    fprintf(stderr, "creep run: %s %s\n", err.key, err.message);
    CHECK(0);
    return INFINITY;
  }
  const double s_p = EPS / (H0 * H0) * peak_V * peak_V * pow(LP, 4.0);
  const size_t rows = vsc_result_history_rows(r);
  const size_t cols = vsc_result_history_cols(r);
  const double *h = vsc_result_history_data(r);
  double worst = 0.0;
  double dmax = 0.0;
  for (size_t i = 0; i < rows; i++) {
    const double t = h[i * cols];
    const double d = h[i * cols + 2] - LP;
    const double dl = creep_d(t, s_p, 20.0, tau, mu_a, mu_b);
    worst = fmax(worst, fabs(d - dl));
    dmax = fmax(dmax, fabs(dl));
  }
  vsc_result_free(r);
  printf("creep at %g V: max |d| %.4e, max |d - linearised| %.3e (relative %.3e)\n", peak_V, dmax, worst, worst / dmax);
  return worst / dmax;
}

static void test_creep(void) {
  const double e1 = creep_error(100.0);
  const double e2 = creep_error(50.0);
  CHECK(e1 < 1e-3);
  /* the error is the linearisation's: relative error ~ s ~ V^2, so
   * halving V quarters it */
  CHECK(e2 < 0.3 * e1 && e2 > 0.2 * e1);
}

int main(void) {
  test_elastic_every_waveform();
  test_slow_sine();
  test_creep();
  VTEST_DONE();
}
