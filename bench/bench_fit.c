#define _POSIX_C_SOURCE 200809L
/* Time of a three-parameter fit (equilibrium.mu, branch.beta.mu,
 * branch.beta.tau) to a 30-cycle carbon-grease history: 300 points, noise
 * 1e-3 in strain, started 30 %, -30 % and x2 away from the truth, on one
 * thread and on two (vsc_fit_params.jobs). Best of five repetitions each,
 * interleaved, with the iterations and residual evaluations (each one
 * 30-cycle vsc_run), wall and CPU time (of every thread). Output: one JSON
 * line per jobs, like bench_run; exit 1 if the two reports differ. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "viscodea/viscodea.h"

static double clock_s(clockid_t id) {
  struct timespec t;
  clock_gettime(id, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Wall time, and the process's CPU time: on a shared machine the second is
 * the one that does not depend on the other jobs. */
static double now_s(void) { return clock_s(CLOCK_MONOTONIC); }
static double cpu_s(void) { return clock_s(CLOCK_PROCESS_CPUTIME_ID); }

/* Deterministic Gaussian noise (64-bit LCG, Box-Muller). */
static double gaussian(unsigned long long *s) {
  double u[2];
  for (int k = 0; k < 2; k++) {
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    u[k] = ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
  }
  return sqrt(-2.0 * log(u[0])) * cos(6.283185307179586 * u[1]);
}

int main(void) {
  enum { N = 300 };
  static double t[N], y[N];
  vsc_config truth;
  vsc_config_init_seed(&truth, VSC_SEED_CARBON_GREASE);
  const double t_end = vsc_config_period_s(&truth) * truth.voltage.cycles;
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
  if (vsc_run(&truth, &o, &r, &err) != VSC_OK) {
    fprintf(stderr, "bench_fit: %s\n", err.message);
    return 1;
  }
  const size_t cols = vsc_result_history_cols(r);
  unsigned long long seed = 12345;
  for (int i = 0; i < N; i++) {
    y[i] = vsc_result_sample_data(r)[i * cols + cols - 1] + 1e-3 * gaussian(&seed);
  }
  vsc_result_free(r);
  vsc_config start = truth;
  start.equilibrium.mu_Pa *= 1.3;
  start.branch[0].spring.mu_Pa *= 0.7;
  start.branch[0].tau_s *= 2.0;
  const char *keys[] = {"equilibrium.mu", "branch.beta.mu", "branch.beta.tau"};
  /* jobs = 1, then 2 (vsc_fit_params.jobs: the Jacobian's 6 simulations
   * on two threads; the report is the same) */
  double best[2] = {1e30, 1e30}, best_cpu[2] = {1e30, 1e30};
  vsc_fit_report rep[2];
  for (int k = 0; k < 10; k++) {
    const int jj = k % 2; /* interleaved */
    vsc_fit *f = NULL;
    vsc_fit_params prm;
    vsc_fit_params_default(&prm);
    prm.jobs = jj + 1;
    if (vsc_fit_new(&f, &err) != VSC_OK || vsc_fit_set_params(f, &prm, &err) != VSC_OK ||
        vsc_fit_add_dataset(f, "grease", &start, VSC_FIT_HISTORY, t, y, N, &err) != VSC_OK) {
      fprintf(stderr, "bench_fit: %s\n", err.message);
      return 1;
    }
    for (int j = 0; j < 3; j++) {
      vsc_fit_add_parameter(f, keys[j], VSC_FIT_AUTO, NAN, NAN, &err);
    }
    const double t0 = now_s();
    const double c0 = cpu_s();
    const int rc = vsc_fit_run(f, &err);
    const double dt = now_s() - t0;
    const double dc = cpu_s() - c0;
    best_cpu[jj] = dc < best_cpu[jj] ? dc : best_cpu[jj];
    if (rc != VSC_OK) {
      fprintf(stderr, "bench_fit: %s\n", err.message);
      vsc_fit_free(f);
      return 1;
    }
    rep[jj] = *vsc_fit_get_report(f);
    vsc_fit_free(f);
    best[jj] = dt < best[jj] ? dt : best[jj];
  }
  /* one residual evaluation alone, for scale */
  double one = 1e30;
  const double c0 = cpu_s();
  for (int k = 0; k < 20; k++) {
    const double t0 = now_s();
    vsc_run(&truth, &o, &r, &err);
    const double dt = now_s() - t0;
    vsc_result_free(r);
    one = dt < one ? dt : one;
  }
  const double one_cpu = (cpu_s() - c0) / 20;
  for (int jj = 0; jj < 2; jj++) {
    printf("{\"impl\":\"c\",\"case\":\"fit-3-params-30-cycles\",\"jobs\":%d,\"points\":%d,\"seconds\":%.6g,"
           "\"cpu_seconds\":%.6g,"
           "\"iterations\":%d,\"evaluations\":%ld,\"cpu_seconds_per_evaluation\":%.6g,\"one_run_seconds\":%.6g,"
           "\"one_run_cpu_seconds\":%.6g,\"rms\":%.4g,\"tau_s\":%.6g,\"tau_ci95\":[%.6g,%.6g]}\n",
           jj + 1, N, best[jj], best_cpu[jj], rep[jj].iterations, rep[jj].evaluations,
           best_cpu[jj] / (double)rep[jj].evaluations, one, one_cpu, rep[jj].rms, rep[jj].value[2], rep[jj].ci_low[2],
           rep[jj].ci_high[2]);
  }
  if (memcmp(&rep[0], &rep[1], sizeof rep[0]) != 0) {
    fprintf(stderr, "bench_fit: the reports of jobs 1 and 2 differ\n");
    return 1;
  }
  return 0;
}
