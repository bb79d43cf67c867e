#define _POSIX_C_SOURCE 200809L
/* The circular actuator (geometry.shape = circular): wall time of the
 * seed's carbon-grease case, 30 cycles at 4 kV / 250 V/s, on the default
 * mesh (best of 5 repetitions of 5 runs), with the areal-strain error of
 * that mesh against a Richardson extrapolation of 128/256 elements
 * (second order: docs/circular.md), so the timing is of a mesh converged
 * to the stated accuracy. Geometry: electrode radius 10 mm, ring 30 mm in
 * the prestretched state (the project's assumption). One JSON line per
 * measurement. The energy cases add the energy accounting
 * (vsc_run_options.compute_energy, as `viscodea run` does). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "viscodea/viscodea.h"

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void seed(vsc_config *c, int elements) {
  vsc_config_init_seed(c, VSC_SEED_CARBON_GREASE);
  c->geometry.shape = VSC_SHAPE_CIRCULAR;
  c->geometry.electrode_radius_m = 0.010;
  c->geometry.ring_radius_m = 0.030;
  c->geometry.elements = elements;
}

static double last_strain(int elements, int cycles) {
  vsc_config c;
  seed(&c, elements);
  c.voltage.cycles = cycles;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.record_profiles = 0;
  vsc_result *r = NULL;
  if (vsc_run(&c, &o, &r, NULL) < 0) {
    return NAN;
  }
  const double s = vsc_result_last_max_strain(r);
  vsc_result_free(r);
  return s;
}

static void bench(const char *name, int elements, int steady, int profiles, int energy) {
  vsc_config c;
  seed(&c, elements);
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = steady;
  o.record_profiles = profiles;
  o.compute_energy = energy;
  double best = 1e30;
  vsc_stats st;
  memset(&st, 0, sizeof st);
  const int reps = 5;
  for (int rep = 0; rep < 5; rep++) {
    const double t0 = now_s();
    for (int i = 0; i < reps; i++) {
      vsc_result *r = NULL;
      vsc_error err;
      if (vsc_run(&c, &o, &r, &err) < 0) {
        fprintf(stderr, "bench_circular: %s: %s\n", name, err.message);
        return;
      }
      st = *vsc_result_stats(r);
      vsc_result_free(r);
    }
    const double dt = (now_s() - t0) / reps;
    best = dt < best ? dt : best;
  }
  printf("{\"impl\":\"c\",\"case\":\"%s\",\"elements\":%d,\"steady\":%s,\"profiles\":%s,\"energy\":%s,\"seconds\":%.6g,"
         "\"steps\":%ld,\"rhs_evals\":%ld,\"root_evals\":%ld,\"newton_iters\":%ld}\n",
         name, elements, steady ? "true" : "false", profiles ? "true" : "false", energy ? "true" : "false", best,
         st.steps, st.rhs_evals, st.root_evals, st.newton_iters);
}

int main(void) {
  const double s128 = last_strain(128, 30);
  const double s256 = last_strain(256, 30);
  const double limit = s256 + (s256 - s128) / 3.0;
  const double s_def = last_strain(0, 30);
  printf("{\"case\":\"circular-carbon-grease-4kV\",\"cycle30_max_strain_default_mesh\":%.10f,"
         "\"richardson_limit\":%.10f,\"mesh_error\":%.3g}\n",
         s_def, limit, s_def - limit);
  bench("circular-carbon-grease-4kV", 0, 0, 0, 0);
  bench("circular-carbon-grease-4kV", 0, 0, 1, 0);
  bench("circular-carbon-grease-4kV", 0, 1, 1, 0);
  bench("circular-carbon-grease-4kV", 0, 0, 0, 1);
  bench("circular-carbon-grease-4kV", 0, 1, 1, 1);
  return 0;
}
