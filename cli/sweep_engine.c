/* Sweep engine (see sweep_engine.h). */
#include "sweep_engine.h"

#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

void sweep_run_one(const sweep_spec *s, const vsc_config *base, long case_index, sweep_row *row) {
  vsc_config cfg;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = sweep_spec_apply(s, case_index, base, &cfg, &err);
  if (rc != VSC_OK) {
    sweep_row_from_run(row, rc, NULL, &err);
    return;
  }
  vsc_run_options opt;
  vsc_run_options_default(&opt);
  opt.record_history = 0;
  opt.compute_steady = 1;
  /* what `viscodea run` computes when asked; off, the run is exactly the
   * one without energy accounting, at about 1/1.75 of the cost */
  opt.compute_energy = s->energy;
  vsc_result *res = NULL;
  rc = vsc_run(&cfg, &opt, &res, &err);
  sweep_row_from_run(row, rc, res, &err);
  vsc_result_free(res);
}

int sweep_max_threads(void) {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void sweep_run_cases(const sweep_spec *s, const vsc_config *base, long first, long stride, long count,
                     sweep_row *rows, int threads, sweep_progress_fn progress, void *progress_ctx) {
  if (threads < 1) {
    threads = 1;
  }
  long done = 0;
#ifdef _OPENMP
  /* dynamic: cases differ in cost (an early instability is cheap). */
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
#else
  (void)threads;
#endif
  for (long k = 0; k < count; k++) {
    sweep_run_one(s, base, first + k * stride, &rows[k]);
    if (progress) {
#ifdef _OPENMP
#pragma omp critical(sweep_progress)
#endif
      {
        done++;
        progress(progress_ctx, done, count);
      }
    }
  }
}
