/* Convergence as the tolerance tightens, and the accuracy of the defaults:
 * every per-cycle metric of the seed's cases within 1e-6 (absolute strain)
 * of a run at rtol = 1e-12. */
#include <math.h>
#include <stdio.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static vsc_result *run(const vsc_config *c) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  vsc_result *r = NULL;
  vsc_error err;
  if (vsc_run(c, &o, &r, &err) != VSC_OK) {
    fprintf(stderr, "vsc_run failed: %s\n", err.message);
    return NULL;
  }
  return r;
}

/* Largest difference in any per-cycle metric or steady value. */
static double max_diff(const vsc_result *a, const vsc_result *b) {
  double e = 0.0;
  for (int k = 0; k < vsc_result_n_cycles(a); k++) {
    e = fmax(e, fabs(vsc_result_cycle(a, k)->max_strain - vsc_result_cycle(b, k)->max_strain));
    e = fmax(e, fabs(vsc_result_cycle(a, k)->residual_strain - vsc_result_cycle(b, k)->residual_strain));
  }
  e = fmax(e, fabs(vsc_result_steady(a)->max_strain - vsc_result_steady(b)->max_strain));
  e = fmax(e, fabs(vsc_result_steady(a)->residual_strain - vsc_result_steady(b)->residual_strain));
  return e;
}

int main(void) {
  struct {
    vsc_seed_case which;
    double peak_V, ramp_V_per_s;
  } cases[] = {
      {VSC_SEED_HYDROGEL, 4000, 250},       {VSC_SEED_HYDROGEL, 4000, 500},      {VSC_SEED_HYDROGEL, 4000, 1000},
      {VSC_SEED_CARBON_GREASE, 4000, 250},  {VSC_SEED_CARBON_GREASE, 3500, 250}, {VSC_SEED_CARBON_GREASE, 4000, 500},
      {VSC_SEED_CARBON_GREASE, 4000, 1000},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    vsc_config c;
    vsc_config_init_seed(&c, cases[i].which);
    c.voltage.peak_V = cases[i].peak_V;
    c.voltage.ramp_V_per_s = cases[i].ramp_V_per_s;
    vsc_result *def = run(&c);
    vsc_config tight = c;
    tight.solver.rtol = 1e-12;
    tight.solver.atol = 1e-14;
    vsc_result *ref = run(&tight);
    CHECK(def != NULL && ref != NULL);
    if (def == NULL || ref == NULL) {
      continue;
    }
    const double e_def = max_diff(def, ref);
    printf("case %zu: default tolerances: max error %.2e\n", i, e_def);
    CHECK(e_def < 1e-6);
    /* the error shrinks as the tolerance tightens */
    double prev = INFINITY;
    const double tols[] = {1e-6, 1e-8, 1e-10};
    for (int k = 0; k < 3; k++) {
      vsc_config t = c;
      t.solver.rtol = tols[k];
      t.solver.atol = tols[k] * 1e-2;
      vsc_result *r = run(&t);
      CHECK(r != NULL);
      if (r) {
        const double e = max_diff(r, ref);
        printf("  rtol %g: %.2e\n", tols[k], e);
        CHECK(e < prev);
        CHECK(e < 1e4 * tols[k]);
        prev = e;
        vsc_result_free(r);
      }
    }
    vsc_result_free(def);
    vsc_result_free(ref);
  }
  VTEST_DONE();
}
