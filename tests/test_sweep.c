/* The library's sweeps (vsc_sweep_*): specifications, case expansion and
 * the threaded runs. Expected values come from the definitions
 * (nested-loop order, linspace), from strtod, and from direct vsc_run
 * calls set up through a different path (vsc_config_set_number), never
 * from the code under test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"

static void seed(vsc_config *c) {
  vsc_config_init_seed(c, VSC_SEED_HYDROGEL);
  c->voltage.cycles = 3; /* short: the tests are about bookkeeping */
}

static vsc_sweep *new_sweep(const vsc_config *base) {
  vsc_sweep *s = NULL;
  vsc_error err;
  CHECK(vsc_sweep_new(base, &s, &err) == VSC_OK);
  return s;
}

static int add(vsc_sweep *s, const char *spec, vsc_error *err) {
  memset(err, 0, sizeof *err);
  return vsc_sweep_add(s, spec, err);
}

static const char *value(const vsc_sweep *s, int a, int i) {
  static char buf[VSC_SWEEP_VALUE_MAX];
  const char *v = vsc_sweep_axis_value(s, a, i, buf, sizeof buf);
  return v ? v : "(null)";
}

static void test_lists_and_ranges(void) {
  vsc_config base;
  seed(&base);
  vsc_sweep *s = new_sweep(&base);
  vsc_error err;
  CHECK(vsc_sweep_n_cases(s) == 1);
  CHECK(add(s, "elastomer.prestretch=2,2.5,3", &err) == VSC_OK);
  CHECK(add(s, "voltage.ramp=250:1000:4", &err) == VSC_OK);
  CHECK(add(s, "electrode.model=gent,neo-hookean", &err) == VSC_OK);
  CHECK(vsc_sweep_n_axes(s) == 3);
  CHECK(vsc_sweep_n_cases(s) == 3 * 4 * 2);
  CHECK(strcmp(vsc_sweep_axis_key(s, 1), "voltage.ramp") == 0 && vsc_sweep_axis_size(s, 1) == 4);
  /* linspace 250:1000:4 = 250, 500, 750, 1000 */
  CHECK(strcmp(value(s, 1, 0), "250") == 0);
  CHECK(strcmp(value(s, 1, 1), "500") == 0);
  CHECK(strcmp(value(s, 1, 2), "750") == 0);
  CHECK(strcmp(value(s, 1, 3), "1000") == 0);
  CHECK(strcmp(value(s, 0, 1), "2.5") == 0);
  CHECK(strcmp(value(s, 2, 1), "neo-hookean") == 0);
  CHECK(vsc_sweep_axis_value(s, 2, 2, (char[8]){0}, 8) == NULL); /* out of range */
  /* the last axis varies fastest: case 11 = (1, 1, 1) in a 3x4x2 product */
  int idx[VSC_SWEEP_MAX_AXES];
  vsc_sweep_case_indices(s, 11, idx);
  CHECK(idx[0] == 1 && idx[1] == 1 && idx[2] == 1);
  vsc_sweep_case_indices(s, 23, idx);
  CHECK(idx[0] == 2 && idx[1] == 3 && idx[2] == 1);
  vsc_config c;
  CHECK(vsc_sweep_case_config(s, 11, &c, &err) == VSC_OK);
  CHECK(c.prestretch == 2.5);
  CHECK(c.voltage.ramp_V_per_s == 500.0);
  CHECK(c.electrode.model == VSC_SPRING_NEO_HOOKEAN);
  CHECK(c.thickness_m == base.thickness_m);
  CHECK(vsc_sweep_case_config(s, 24, &c, &err) == VSC_ERANGE);
  vsc_sweep_free(s);

  /* non-round linspace values read back as start + i (stop-start)/(n-1) */
  s = new_sweep(&base);
  CHECK(add(s, "elastomer.thickness=1e-4:1e-3:7", &err) == VSC_OK);
  for (int i = 0; i < 7; i++) {
    const double want = (i == 6) ? 1e-3 : 1e-4 + (1e-3 - 1e-4) * ((double)i / 6.0);
    CHECK(strtod(value(s, 0, i), NULL) == want);
  }
  vsc_sweep_free(s);
  s = new_sweep(&base);
  CHECK(add(s, "voltage.peak=4000:4000:1", &err) == VSC_OK);
  CHECK(vsc_sweep_n_cases(s) == 1);
  CHECK(add(s, "voltage.cycles=2:4:3", &err) == VSC_OK);
  CHECK(vsc_sweep_n_cases(s) == 3);
  /* the same axis from values given one by one */
  const char *const taus[] = {"100", "400"};
  CHECK(vsc_sweep_add_values(s, "branch.beta.tau", taus, 2, &err) == VSC_OK);
  CHECK(vsc_sweep_n_cases(s) == 6 && strcmp(value(s, 2, 1), "400") == 0);
  CHECK(vsc_sweep_add_values(s, "voltage.ramp", taus, 0, &err) == VSC_EINVAL);
  vsc_sweep_free(s);
}

static void test_bad_specs(void) {
  vsc_config base;
  seed(&base);
  vsc_sweep *s = new_sweep(&base);
  vsc_error err;
  CHECK(add(s, "elastomer.prestretsh=2,3", &err) == VSC_EUNKNOWN_KEY);
  CHECK(strstr(err.message, "prestretsh") != NULL);
  CHECK(add(s, "elastomer.prestretch", &err) != VSC_OK);
  CHECK(add(s, "elastomer.prestretch=", &err) != VSC_OK);
  CHECK(add(s, "elastomer.prestretch=2,,3", &err) != VSC_OK);
  CHECK(strstr(err.message, "empty") != NULL);
  CHECK(add(s, "elastomer.prestretch=2,abc", &err) != VSC_OK);
  CHECK(add(s, "elastomer.prestretch=2:3", &err) != VSC_OK);
  CHECK(strstr(err.message, "start:stop:count") != NULL);
  CHECK(add(s, "elastomer.prestretch=2:3:0", &err) != VSC_OK);
  CHECK(add(s, "elastomer.prestretch=2:3:1", &err) != VSC_OK);
  CHECK(add(s, "elastomer.prestretch=2:x:3", &err) != VSC_OK);
  CHECK(add(s, "voltage.cycles=1.5,2", &err) != VSC_OK);
  CHECK(add(s, "voltage.cycles=1:2:3", &err) != VSC_OK); /* 1, 1.5, 2 */
  CHECK(add(s, "branch.nosuch.tau=1,2", &err) != VSC_OK);
  CHECK(strstr(err.message, "branch.nosuch") != NULL);
  CHECK(add(s, "electrode.model=gent,rubber", &err) != VSC_OK);
  CHECK(vsc_sweep_n_axes(s) == 0 && vsc_sweep_n_cases(s) == 1);
  /* an out-of-range value is not an error: that case fails alone */
  CHECK(add(s, "elastomer.prestretch=0.5,3", &err) == VSC_OK);
  CHECK(add(s, "elastomer.prestretch=4", &err) != VSC_OK); /* given twice */
  CHECK(add(s, "branch.beta.tau=100,400", &err) == VSC_OK);
  CHECK(vsc_sweep_n_cases(s) == 4);
  vsc_sweep_free(s);
}

/* Independent path: set the values with vsc_config_set_number and run. */
static int direct(const vsc_config *base, double prestretch, double peak, vsc_result **r) {
  vsc_config c = *base;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_config_set_number(&c, "elastomer.prestretch", prestretch, &err);
  rc = rc == VSC_OK ? vsc_config_set_number(&c, "voltage.peak", peak, &err) : rc;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  *r = NULL;
  if (rc == VSC_OK) {
    rc = vsc_run(&c, &o, r, &err);
  }
  return rc;
}

static int same_double(double a, double b) { return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0; }

/* Counts the calls; stops after stop_after of them (0: never). */
typedef struct counter {
  long calls, last_done, stop_after;
} counter;

static int count_progress(long done, long total, void *user) {
  counter *c = user;
  c->calls++;
  CHECK(done == c->last_done + 1 && done <= total); /* never concurrently: one at a time, in order */
  c->last_done = done;
  return c->stop_after > 0 && c->calls >= c->stop_after;
}

static void test_engine(void) {
  vsc_config base;
  seed(&base);
  vsc_sweep *s = new_sweep(&base);
  vsc_error err;
  /* 0.5 is an impossible prestretch; at prestretch 2, 8 kV exceeds even
   * the instantaneous critical voltage (7.6 kV) and folds in cycle 1 */
  CHECK(add(s, "elastomer.prestretch=0.5,2", &err) == VSC_OK);
  CHECK(add(s, "voltage.peak=3000,4000,8000", &err) == VSC_OK);
  const long n = vsc_sweep_n_cases(s);
  vsc_sweep_row *r1 = calloc((size_t)n, sizeof *r1);
  vsc_sweep_row *r2 = calloc((size_t)n, sizeof *r2);
  CHECK(r1 && r2);
  if (!r1 || !r2) {
    return;
  }
  vsc_sweep_options o;
  vsc_sweep_options_default(&o);
  CHECK(o.jobs == 1 && o.compute_energy == 0 && o.progress == NULL);
  counter cnt = {0, 0, 0};
  o.progress = count_progress;
  o.user = &cnt;
  CHECK(vsc_sweep_run(s, &o, 0, 1, n, r1, &err) == VSC_OK);
  CHECK(cnt.calls == n);
  o.jobs = 3;
  cnt = (counter){0, 0, 0};
  CHECK(vsc_sweep_run(s, &o, 0, 1, n, r2, &err) == VSC_OK);
  CHECK(cnt.calls == n);
  const double lp[] = {0.5, 2.0};
  const double peak[] = {3000.0, 4000.0, 8000.0};
  int n_err = 0;
  int n_inst = 0;
  for (long i = 0; i < n; i++) {
    vsc_result *r = NULL;
    const int rc = direct(&base, lp[i / 3], peak[i % 3], &r);
    CHECK(r1[i].status == rc);
    CHECK(r2[i].status == rc);
    CHECK(same_double(r1[i].summary.first_max_strain, vsc_result_first_max_strain(r)));
    CHECK(same_double(r1[i].summary.last_max_strain, vsc_result_last_max_strain(r)));
    CHECK(same_double(r1[i].summary.shift, vsc_result_shift(r)));
    const vsc_steady *st = r ? vsc_result_steady(r) : NULL;
    CHECK(same_double(r1[i].summary.steady_max_strain, st && st->found ? st->max_strain : NAN));
    CHECK(same_double(r1[i].summary.steady_residual_strain, st && st->found ? st->residual_strain : NAN));
    const vsc_instability *in = r ? vsc_result_instability(r) : NULL;
    CHECK(r1[i].instability.occurred == (in && in->occurred));
    if (in && in->occurred) {
      CHECK(r1[i].instability.cycle == in->cycle && same_double(r1[i].instability.voltage_V, in->voltage_V));
    }
    const int nc = vsc_result_n_cycles(r);
    CHECK(r1[i].summary.n_cycles == nc);
    CHECK(nc == 0 ? r1[i].last_cycle.cycle == 0 && isnan(r1[i].last_cycle.max_strain)
                  : same_double(r1[i].last_cycle.max_strain, vsc_result_cycle(r, nc - 1)->max_strain));
    /* no energy accounting: NaN energies */
    CHECK(isnan(r1[i].last_cycle.dissipation_J_per_m3));
    CHECK(memcmp(&r1[i], &r2[i], sizeof r1[i]) == 0); /* the thread count does not matter */
    n_err += r1[i].status < 0;
    n_inst += r1[i].status == VSC_INSTABILITY;
    vsc_result_free(r);
  }
  /* the three lambda_p = 0.5 cases fail, with the key in the message; the rest run */
  CHECK(n_err == 3);
  for (long i = 0; i < 3; i++) {
    CHECK(r1[i].status < 0 && strstr(r1[i].error, "prestretch") != NULL);
    CHECK(isnan(r1[i].summary.first_max_strain) && !r1[i].instability.occurred);
  }
  for (long i = 3; i < 5; i++) {
    CHECK(r1[i].status == VSC_OK && r1[i].summary.n_cycles == 3 && isfinite(r1[i].summary.steady_max_strain));
    CHECK(r1[i].error[0] == '\0');
  }
  CHECK(n_inst == 1);
  CHECK(r1[5].status == VSC_INSTABILITY && r1[5].instability.cycle == 1);
  CHECK(r1[5].instability.voltage_V > 0.0 && r1[5].instability.voltage_V < 8000.0);
  CHECK(isnan(r1[5].summary.steady_max_strain));

  /* a share of the cases (first 1, stride 2) is those rows, bit for bit */
  vsc_sweep_row share[3];
  o.jobs = 2;
  o.progress = NULL;
  CHECK(vsc_sweep_run(s, &o, 1, 2, 3, share, &err) == VSC_OK);
  for (int k = 0; k < 3; k++) {
    CHECK(memcmp(&share[k], &r1[1 + 2 * k], sizeof share[k]) == 0);
  }
  /* energy accounting: the last cycle's energies exist */
  o.compute_energy = 1;
  CHECK(vsc_sweep_run(s, &o, 3, 1, 1, share, &err) == VSC_OK);
  CHECK(isfinite(share[0].last_cycle.dissipation_J_per_m3) && share[0].last_cycle.dissipation_J_per_m3 > 0.0);
  /* a callback that stops: the cases not run say so */
  o.compute_energy = 0;
  o.jobs = 1;
  cnt = (counter){0, 0, 2};
  o.progress = count_progress;
  o.user = &cnt;
  CHECK(vsc_sweep_run(s, &o, 0, 1, n, r2, &err) == VSC_ESTOPPED);
  CHECK(cnt.calls == 2 && r2[0].status == r1[0].status && r2[1].status == r1[1].status);
  for (long i = 2; i < n; i++) {
    CHECK(r2[i].status == VSC_ESTOPPED && strstr(r2[i].error, "not run") != NULL);
  }
  /* bad arguments */
  CHECK(vsc_sweep_run(s, &o, 0, 1, n + 1, r2, &err) == VSC_EINVAL);
  o.jobs = 0;
  CHECK(vsc_sweep_run(s, &o, 0, 1, 1, r2, &err) == VSC_EINVAL);
  free(r1);
  free(r2);
  vsc_sweep_free(s);
}

int main(void) {
  test_lists_and_ranges();
  test_bad_specs();
  test_engine();
  VTEST_DONE();
}
