/* Synthetic data for the fit tests (test_fit.c, test_fit_jobs.c): the
 * simulator's own areal strain at given times. */
#ifndef VSC_TEST_FIT_SYNTH_H
#define VSC_TEST_FIT_SYNTH_H

#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"

/* Areal strain of cfg at times t[0..n-1]; 0 on success (also when the
 * run ends in an instability after t[n-1]). */
static inline int strain_at(const vsc_config *cfg, const double *t, size_t n, double *out) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.sample_times_s = t;
  o.n_sample_times = n;
  vsc_result *r = NULL;
  vsc_error e;
  if (vsc_run(cfg, &o, &r, &e) < 0 || vsc_result_sample_rows(r) != n) {
    fprintf(stderr, "strain_at: %s\n", e.message);
    vsc_result_free(r);
    return -1;
  }
  /* by name: with a circuit, film voltage and charge follow the strain */
  const size_t cols = vsc_result_history_cols(r);
  size_t col = cols;
  for (size_t c = 0; c < cols; c++) {
    if (strcmp(vsc_result_history_name(r, c), "areal_strain") == 0) {
      col = c;
    }
  }
  if (col == cols) {
    vsc_result_free(r);
    return -1;
  }
  for (size_t i = 0; i < n; i++) {
    out[i] = vsc_result_sample_data(r)[i * cols + col];
  }
  vsc_result_free(r);
  return 0;
}

#endif
