/* Statistical check of the fit's uncertainties, too slow for ctest (R fits,
 * about 30 ms each): R noise realisations (sigma 2e-3) of a 4-cycle
 * carbon-grease history of 60 points, two parameters (equilibrium.mu,
 * branch.beta.mu, linear space). Prints, per parameter, the spread of the
 * estimates against the mean reported standard error, and how many 95 %
 * intervals cover the truth. Usage: fit_calibration [R (default 200)]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "viscodea/viscodea.h"

static double gaussian(unsigned long long *s) {
  double u[2];
  for (int k = 0; k < 2; k++) {
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    u[k] = ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
  }
  return sqrt(-2.0 * log(u[0])) * cos(6.283185307179586 * u[1]);
}

int main(int argc, char **argv) {
  const int R = argc > 1 ? atoi(argv[1]) : 200;
  enum { N = 60 };
  double t[N], y0[N], y[N];
  vsc_config c;
  vsc_config_init_seed(&c, VSC_SEED_CARBON_GREASE);
  c.voltage.cycles = 4;
  const double t_end = vsc_config_period_s(&c) * c.voltage.cycles;
  for (int i = 0; i < N; i++) {
    t[i] = t_end * (i + 1) / N;
  }
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.sample_times_s = t;
  o.n_sample_times = N;
  vsc_result *r = NULL;
  vsc_error err;
  if (R < 2 || vsc_run(&c, &o, &r, &err) != VSC_OK) {
    fprintf(stderr, "fit_calibration: usage: fit_calibration [R >= 2]\n");
    return 1;
  }
  const size_t cols = vsc_result_history_cols(r);
  for (int i = 0; i < N; i++) {
    y0[i] = vsc_result_sample_data(r)[i * cols + cols - 1];
  }
  vsc_result_free(r);
  const double truth[2] = {c.equilibrium.mu_Pa, c.branch[0].spring.mu_Pa};
  const char *keys[2] = {"equilibrium.mu", "branch.beta.mu"};
  double sum[2] = {0, 0}, sum2[2] = {0, 0}, se[2] = {0, 0};
  int cover[2] = {0, 0}, ok = 0;
  unsigned long long seed = 777;
  for (int k = 0; k < R; k++) {
    for (int i = 0; i < N; i++) {
      y[i] = y0[i] + 2e-3 * gaussian(&seed);
    }
    vsc_config start = c;
    start.equilibrium.mu_Pa *= 1.1;
    start.branch[0].spring.mu_Pa *= 0.9;
    vsc_fit *f = NULL;
    vsc_fit_new(&f, NULL);
    vsc_fit_add_dataset(f, "d", &start, VSC_FIT_HISTORY, t, y, N, NULL);
    for (int j = 0; j < 2; j++) {
      vsc_fit_add_parameter(f, keys[j], VSC_FIT_LINEAR, NAN, NAN, NULL);
    }
    if (vsc_fit_run(f, NULL) == VSC_OK) {
      const vsc_fit_report *rep = vsc_fit_get_report(f);
      ok++;
      for (int j = 0; j < 2; j++) {
        sum[j] += rep->value[j];
        sum2[j] += rep->value[j] * rep->value[j];
        se[j] += rep->std_error[j];
        cover[j] += rep->ci_low[j] <= truth[j] && truth[j] <= rep->ci_high[j];
      }
    }
    vsc_fit_free(f);
  }
  printf("%d of %d fits converged\n", ok, R);
  for (int j = 0; j < 2 && ok > 1; j++) {
    const double mean = sum[j] / ok;
    printf("%-15s truth %g  mean %.6g  spread (sd) %.4g  mean reported std error %.4g  95 %% intervals "
           "covering the "
           "truth %d/%d\n",
           keys[j], truth[j], mean, sqrt((sum2[j] - ok * mean * mean) / (ok - 1)), se[j] / ok, cover[j], ok);
  }
  return 0;
}
