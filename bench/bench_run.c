#define _POSIX_C_SOURCE 200809L
/* Time per 30-cycle seed case (best of several repetitions), with the
 * solver's step, right-hand-side and equilibrium-solve counts. Output: one
 * JSON line per case, like bench/bench_scipy.py, so both can be compared. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "viscodea/viscodea.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void bench(const char *name, const vsc_config *cfg, int steady, int energy, int reps) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = steady;
  o.compute_energy = energy;
  double best = 1e30;
  vsc_stats st;
  memset(&st, 0, sizeof st);
  for (int rep = 0; rep < 5; rep++) {
    const double t0 = now_s();
    for (int i = 0; i < reps; i++) {
      vsc_result *r = NULL;
      vsc_error err;
      if (vsc_run(cfg, &o, &r, &err) < 0) {
        fprintf(stderr, "bench: %s: %s\n", name, err.message);
        return;
      }
      st = *vsc_result_stats(r);
      vsc_result_free(r);
    }
    const double dt = (now_s() - t0) / reps;
    best = dt < best ? dt : best;
  }
  printf("{\"impl\":\"c\",\"case\":\"%s\",\"steady\":%s,\"energy\":%s,\"seconds\":%.6g,\"steps\":%ld,\"rhs_evals\":%ld,"
         "\"root_evals\":%ld,\"newton_iters\":%ld}\n",
         name, steady ? "true" : "false", energy ? "true" : "false", best, st.steps, st.rhs_evals, st.root_evals, st.newton_iters);
}

int main(void) {
  vsc_config hy;
  vsc_config cg;
  vsc_config_init_seed(&hy, VSC_SEED_HYDROGEL);
  vsc_config_init_seed(&cg, VSC_SEED_CARBON_GREASE);
  for (int steady = 0; steady < 2; steady++) {
    bench("paper-hydrogel", &hy, steady, 0, 100);
    bench("paper-carbon-grease", &cg, steady, 0, 100);
  }
  /* the cost of the energy accounting (docs/energy.md) */
  bench("paper-hydrogel", &hy, 0, 1, 100);
  bench("paper-carbon-grease", &cg, 0, 1, 100);
  return 0;
}
