#define _POSIX_C_SOURCE 200809L
/* The frequency response (vsc_response_run): thread CPU time of
 *  - the seed's hydrogel actuator with inertia and a 10 mm electrode
 *    (examples/loudspeaker-hydrogel.ini), 61 log-spaced frequencies from
 *    1e-3 Hz to 10 kHz (target: under 5 s on one core);
 *  - the same membrane as a circular actuator on a 30 mm ring (default
 *    mesh), 21 log-spaced frequencies over the same range (target: under
 *    30 s);
 * one thread each (jobs = 1), and the first case again with 2 threads
 * (wall time: the monodromy's columns). One JSON line per measurement,
 * with the statuses and the periods integrated. Thread CPU time, since the
 * machine may be shared: re-measure on an idle one.
 * Usage: bench_response [EXAMPLES_DIR] */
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

static double wall_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int measure(const char *name, const vsc_config *cfg, int n, int jobs) {
  double *f = malloc((size_t)n * sizeof *f);
  vsc_response_point *pts = calloc((size_t)n, sizeof *pts);
  if (f == NULL || pts == NULL) {
    free(f);
    free(pts);
    return 1;
  }
  for (int i = 0; i < n; i++) {
    f[i] = pow(10.0, -3.0 + 7.0 * i / (n - 1));
  }
  vsc_response_options o;
  vsc_response_options_default(&o);
  o.jobs = jobs;
  vsc_error err;
  const double c0 = cpu_s();
  const double w0 = wall_s();
  const int rc = vsc_response_run(cfg, f, (size_t)n, &o, pts, &err);
  const double cpu = cpu_s() - c0;
  const double wall = wall_s() - w0;
  int counts[5] = {0};
  long periods = 0;
  long steps = 0;
  for (int i = 0; i < n; i++) {
    counts[pts[i].status >= 0 && pts[i].status < 5 ? pts[i].status : 3]++;
    periods += pts[i].periods;
    steps += pts[i].steps;
  }
  double f0 = NAN;
  vsc_response_natural_frequency(cfg, &f0, NULL);
  char f0_text[32] = "null"; /* JSON has no NaN: none without inertia */
  if (isfinite(f0)) {
    snprintf(f0_text, sizeof f0_text, "%.6g", f0);
  }
  printf("{\"bench\": \"%s\", \"frequencies\": %d, \"jobs\": %d, \"thread_cpu_s\": %.3f, \"wall_s\": %.3f, "
         "\"natural_frequency_Hz\": %s, \"ok\": %d, \"instability\": %d, \"not_periodic\": %d, \"failed\": %d, "
         "\"periods\": %ld, \"steps\": %ld, \"rc\": %d}\n",
         name, n, jobs, cpu, wall, f0_text, counts[0], counts[1], counts[2], counts[3], periods, steps, rc);
  fflush(stdout);
  free(f);
  free(pts);
  return rc != VSC_OK;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "examples";
  char path[1024];
  snprintf(path, sizeof path, "%s/loudspeaker-hydrogel.ini", dir);
  vsc_config cfg;
  vsc_error err;
  if (vsc_config_read_ini(&cfg, path, &err) != VSC_OK) {
    fprintf(stderr, "%s\n", err.message);
    return 1;
  }
  int bad = measure("homogeneous, inertia, 10 mm electrode", &cfg, 61, 1);
  bad |= measure("homogeneous, inertia, 10 mm electrode", &cfg, 61, 2);
  vsc_config circ = cfg;
  circ.geometry.shape = VSC_SHAPE_CIRCULAR;
  circ.geometry.ring_radius_m = 0.03;
  bad |= measure("circular, inertia, 10 mm electrode, 30 mm ring", &circ, 21, 1);
  /* without inertia: the quasi-static model's loss spectrum */
  vsc_config qs = cfg;
  qs.inertia.density_kg_per_m3 = NAN;
  bad |= measure("homogeneous, quasi-static", &qs, 61, 1);
  return bad;
}
