#define _POSIX_C_SOURCE 200809L
/* In-process cost of the homogeneous model's runs: thread CPU time per
 * case, the best of ROUNDS interleaved rounds (each round times every case
 * once over a batch of runs lasting a few milliseconds), so that other
 * load on a shared machine shows as noise in the worse rounds only. With
 * the solver's step, right-hand-side, event and equilibrium-solve counts.
 *
 * Cases (the targets of docs/numerics.md, "Performance"):
 *   seed hydrogel / carbon grease, 30 cycles + limit cycle, with and
 *     without energy accounting; 30 cycles alone;
 *   ten Maxwell branches, tau 4 s .. 4e4 s (log-spaced), 30 cycles + limit
 *     cycle;
 *   a 1000-case sweep of the seed (peak 3999 .. 4001 V), limit cycle on,
 *     energy off, as `viscodea sweep` runs it: cases per CPU-second.
 * Output: one JSON line per case, like bench/bench_scipy.py.
 *
 * BENCH_ROUNDS (default 30) sets the rounds; BENCH_ONCE=1 runs each case
 * once without timing (for callgrind: valgrind --tool=callgrind);
 * BENCH_CASE=K (0 .. 8, 8 the sweep) runs case K only, e.g. for the
 * instruction count of one case:
 *   BENCH_ONCE=1 BENCH_CASE=0 valgrind --tool=callgrind build/bench/bench_run */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "viscodea/viscodea.h"

static double cpu_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct bench_case {
  const char *name;
  vsc_config cfg;
  int steady, energy;
  int batch;   /* runs per timing */
  double best; /* s per run */
  vsc_stats st;
  double max_strain, steady_max; /* for the record: what was computed */
} bench_case;

static int run_once(bench_case *b, const vsc_config *cfg) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = b->steady;
  o.compute_energy = b->energy;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(cfg, &o, &r, &err) < 0) {
    fprintf(stderr, "bench_run: %s: %s\n", b->name, err.message);
    return -1;
  }
  b->st = *vsc_result_stats(r);
  b->max_strain = vsc_result_last_max_strain(r);
  b->steady_max = vsc_result_steady(r)->found ? vsc_result_steady(r)->max_strain : NAN;
  vsc_result_free(r);
  return 0;
}

static void ten_branches(vsc_config *c) {
  vsc_config_init_seed(c, VSC_SEED_HYDROGEL);
  const vsc_branch one = c->branch[0];
  c->n_branches = 10;
  for (int b = 0; b < 10; b++) {
    c->branch[b] = one;
    c->branch[b].spring.mu_Pa = one.spring.mu_Pa / 10.0;
    c->branch[b].tau_s = 4.0 * pow(10.0, 4.0 * b / 9.0);
    snprintf(c->branch[b].name, sizeof c->branch[b].name, "b%d", b);
  }
}

int main(void) {
  const char *env = getenv("BENCH_ROUNDS");
  const int rounds = env ? atoi(env) : 30;
  const int once = getenv("BENCH_ONCE") != NULL;
  const char *only_env = getenv("BENCH_CASE");
  const int only = only_env ? atoi(only_env) : -1;
  enum { N_CASES = 8, SWEEP = 1000 };
  bench_case bc[N_CASES];
  memset(bc, 0, sizeof bc);
  const char *names[N_CASES] = {"paper-hydrogel",         "paper-carbon-grease",   "paper-hydrogel",
                                "paper-carbon-grease",    "paper-hydrogel",        "paper-carbon-grease",
                                "ten-branches-tau-4-4e4", "ten-branches-tau-4-4e4"};
  const int steady[N_CASES] = {1, 1, 1, 1, 0, 0, 1, 0};
  const int energy[N_CASES] = {0, 0, 1, 1, 0, 0, 0, 0};
  for (int i = 0; i < N_CASES; i++) {
    bc[i].name = names[i];
    if (i >= 6) {
      ten_branches(&bc[i].cfg);
    } else {
      vsc_config_init_seed(&bc[i].cfg, i % 2 ? VSC_SEED_CARBON_GREASE : VSC_SEED_HYDROGEL);
    }
    bc[i].steady = steady[i];
    bc[i].energy = energy[i];
    bc[i].best = INFINITY;
    if (only >= 0 && i != only) {
      continue;
    }
    if (run_once(&bc[i], &bc[i].cfg) != 0) {
      return 1;
    }
    /* a batch of about 2 ms */
    const double t0 = cpu_s();
    run_once(&bc[i], &bc[i].cfg);
    const double one = cpu_s() - t0;
    bc[i].batch = one > 0.0 ? (int)fmax(1.0, fmin(200.0, 2e-3 / one)) : 1;
  }
  /* the sweep: the seed with peak 3999 .. 4001 V */
  bench_case sw = {.name = "sweep-1000-seed-cases", .steady = 1, .energy = 0, .best = INFINITY};
  vsc_config_init_seed(&sw.cfg, VSC_SEED_HYDROGEL);
  double sweep_best = INFINITY;
  for (int round = 0; round < (once ? 1 : rounds); round++) {
    for (int i = 0; i < N_CASES; i++) {
      if (only >= 0 && i != only) {
        continue;
      }
      const int batch = once ? 1 : bc[i].batch;
      const double t0 = cpu_s();
      for (int k = 0; k < batch; k++) {
        run_once(&bc[i], &bc[i].cfg);
      }
      const double dt = (cpu_s() - t0) / batch;
      bc[i].best = dt < bc[i].best ? dt : bc[i].best;
    }
    if (round < (once ? 1 : 3) && (only < 0 || only == N_CASES)) {
      /* three sweeps are plenty: 1000 cases each */
      const double t0 = cpu_s();
      for (int k = 0; k < (once ? 10 : SWEEP); k++) {
        vsc_config c = sw.cfg;
        c.voltage.peak_V = 3999.0 + 2.0 * k / (SWEEP - 1);
        run_once(&sw, &c);
      }
      const double dt = cpu_s() - t0;
      sweep_best = dt < sweep_best ? dt : sweep_best;
    }
  }
  for (int i = 0; i < N_CASES; i++) {
    if (only >= 0 && i != only) {
      continue;
    }
    const bench_case *b = &bc[i];
    printf("{\"impl\":\"c\",\"case\":\"%s\",\"cycles\":30,\"steady\":%s,\"energy\":%s,\"cpu_seconds\":%.6g,"
           "\"steps\":%ld,\"rhs_evals\":%ld,\"root_evals\":%ld,\"newton_iters\":%ld,\"max_strain_30\":%.10f,"
           "\"steady_max_strain\":%.10f}\n",
           b->name, b->steady ? "true" : "false", b->energy ? "true" : "false", b->best, b->st.steps, b->st.rhs_evals,
           b->st.root_evals, b->st.newton_iters, b->max_strain, b->steady_max);
  }
  if (only >= 0 && only != N_CASES) {
    return 0;
  }
  printf("{\"impl\":\"c\",\"case\":\"%s\",\"cycles\":30,\"steady\":true,\"energy\":false,\"cpu_seconds\":%.6g,"
         "\"cases_per_cpu_second\":%.0f}\n",
         sw.name, sweep_best, (once ? 10 : SWEEP) / sweep_best);
  return 0;
}
