#define _POSIX_C_SOURCE 200809L /* fmemopen */
/* Sweep specifications, case expansion, CSV rows and the threaded engine.
 * Expected values come from the definitions (nested-loop order, linspace),
 * from strtod, and from direct vsc_run calls set up through a different
 * path (vsc_config_set_number), never from the code under test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_engine.h"
#include "sweep_spec.h"
#include "vtest.h"

static void seed(vsc_config *c) {
  vsc_config_init_seed(c, VSC_SEED_HYDROGEL);
  c->voltage.cycles = 3; /* short: the tests are about bookkeeping */
}

static int add(sweep_spec *s, const char *arg, const vsc_config *base, char *msg) {
  return sweep_spec_add(s, arg, base, msg, 256);
}

static void test_lists_and_ranges(void) {
  vsc_config base;
  seed(&base);
  sweep_spec s;
  sweep_spec_init(&s);
  char msg[256] = "";
  CHECK(s.n_cases == 1);
  CHECK(add(&s, "elastomer.prestretch=2,2.5,3", &base, msg) == 0);
  CHECK(add(&s, "voltage.ramp=250:1000:4", &base, msg) == 0);
  CHECK(add(&s, "electrode.model=gent,neo-hookean", &base, msg) == 0);
  CHECK(s.n_axes == 3);
  CHECK(s.n_cases == 3 * 4 * 2);
  /* linspace 250:1000:4 = 250, 500, 750, 1000 */
  char buf[SWEEP_NUMBER_MAX];
  CHECK(strcmp(sweep_axis_value(&s.axis[1], 0, buf), "250") == 0);
  CHECK(strcmp(sweep_axis_value(&s.axis[1], 1, buf), "500") == 0);
  CHECK(strcmp(sweep_axis_value(&s.axis[1], 2, buf), "750") == 0);
  CHECK(strcmp(sweep_axis_value(&s.axis[1], 3, buf), "1000") == 0);
  CHECK(strcmp(sweep_axis_value(&s.axis[0], 1, buf), "2.5") == 0);
  CHECK(strcmp(sweep_axis_value(&s.axis[2], 1, buf), "neo-hookean") == 0);
  /* the last axis varies fastest: case 11 = (1, 1, 1) in a 3x4x2 product */
  int idx[SWEEP_MAX_AXES];
  sweep_spec_indices(&s, 11, idx);
  CHECK(idx[0] == 1 && idx[1] == 1 && idx[2] == 1);
  sweep_spec_indices(&s, 23, idx);
  CHECK(idx[0] == 2 && idx[1] == 3 && idx[2] == 1);
  vsc_config c;
  vsc_error err;
  CHECK(sweep_spec_apply(&s, 11, &base, &c, &err) == VSC_OK);
  CHECK(c.prestretch == 2.5);
  CHECK(c.voltage.ramp_V_per_s == 500.0);
  CHECK(c.electrode.model == VSC_SPRING_NEO_HOOKEAN);
  CHECK(c.thickness_m == base.thickness_m);
  sweep_spec_free(&s);

  /* non-round linspace values read back as start + i (stop-start)/(n-1) */
  sweep_spec_init(&s);
  CHECK(add(&s, "elastomer.thickness=1e-4:1e-3:7", &base, msg) == 0);
  for (int i = 0; i < 7; i++) {
    const double want = (i == 6) ? 1e-3 : 1e-4 + (1e-3 - 1e-4) * ((double)i / 6.0);
    CHECK(strtod(sweep_axis_value(&s.axis[0], i, buf), NULL) == want);
  }
  sweep_spec_free(&s);
  sweep_spec_init(&s);
  CHECK(add(&s, "voltage.peak=4000:4000:1", &base, msg) == 0);
  CHECK(s.n_cases == 1);
  CHECK(add(&s, "voltage.cycles=2:4:3", &base, msg) == 0);
  CHECK(s.n_cases == 3);
  sweep_spec_free(&s);
}

static void test_bad_specs(void) {
  vsc_config base;
  seed(&base);
  sweep_spec s;
  sweep_spec_init(&s);
  char msg[256] = "";
  CHECK(add(&s, "elastomer.prestretsh=2,3", &base, msg) != 0);
  CHECK(strstr(msg, "prestretsh") != NULL);
  CHECK(add(&s, "elastomer.prestretch", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=2,,3", &base, msg) != 0);
  CHECK(strstr(msg, "empty") != NULL);
  CHECK(add(&s, "elastomer.prestretch=2,abc", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=2:3", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=2:3:0", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=2:3:1", &base, msg) != 0);
  CHECK(add(&s, "elastomer.prestretch=2:x:3", &base, msg) != 0);
  CHECK(add(&s, "voltage.cycles=1.5,2", &base, msg) != 0);
  CHECK(add(&s, "voltage.cycles=1:2:3", &base, msg) != 0); /* 1, 1.5, 2 */
  CHECK(add(&s, "branch.nosuch.tau=1,2", &base, msg) != 0);
  CHECK(strstr(msg, "branch.nosuch") != NULL);
  CHECK(add(&s, "electrode.model=gent,rubber", &base, msg) != 0);
  CHECK(s.n_axes == 0 && s.n_cases == 1);
  /* an out-of-range value is not a usage error: that case fails alone */
  CHECK(add(&s, "elastomer.prestretch=0.5,3", &base, msg) == 0);
  CHECK(add(&s, "elastomer.prestretch=4", &base, msg) != 0); /* given twice */
  CHECK(add(&s, "branch.beta.tau=100,400", &base, msg) == 0);
  CHECK(s.n_cases == 4);
  sweep_spec_free(&s);
}

static void test_format(void) {
  char buf[40];
  const double vals[] = {0.1, 1.0 / 3.0, 4000.0, 1e-300, -2.5e-7, 0.30000000000000004};
  for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    sweep_format_double(buf, sizeof buf, vals[i]);
    CHECK(strtod(buf, NULL) == vals[i]);
  }
  sweep_format_double(buf, sizeof buf, 0.1);
  CHECK(strcmp(buf, "0.1") == 0);
  sweep_format_double(buf, sizeof buf, NAN);
  CHECK(buf[0] == '\0');

  /* a row with an error holding a comma and a quote is quoted per RFC 4180 */
  vsc_config base;
  seed(&base);
  sweep_spec s;
  sweep_spec_init(&s);
  char msg[256];
  CHECK(add(&s, "voltage.peak=1000,2000", &base, msg) == 0);
  sweep_row row;
  sweep_row_clear(&row);
  row.status = VSC_EINVAL;
  snprintf(row.error, sizeof row.error, "bad \"x\", really");
  char text[1024] = "";
  FILE *f = fmemopen(text, sizeof text, "w");
  CHECK(f != NULL);
  if (f) {
    CHECK(sweep_write_header(f, &s) == 0);
    CHECK(sweep_write_row(f, &s, 1, &row) == 0);
    fclose(f);
  }
  CHECK(strcmp(text,
               "case,voltage.peak,status,first_max_strain,last_max_strain,steady_max_strain,"
               "steady_residual_strain,shift,instability_time_s,instability_voltage_V,instability_cycle,error\n"
               "2,2000,error,,,,,,,,,\"bad \"\"x\"\", really\"\n") == 0);
  sweep_spec_free(&s);
}

/* Independent path: set the values with vsc_config_set_number and run. */
static void direct(const vsc_config *base, double prestretch, double peak, sweep_row *row) {
  vsc_config c = *base;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_config_set_number(&c, "elastomer.prestretch", prestretch, &err);
  rc = rc == VSC_OK ? vsc_config_set_number(&c, "voltage.peak", peak, &err) : rc;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  vsc_result *r = NULL;
  if (rc == VSC_OK) {
    rc = vsc_run(&c, &o, &r, &err);
  }
  sweep_row_from_run(row, rc, r, &err);
  vsc_result_free(r);
}

static int same_double(double a, double b) { return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0; }

static void test_engine(void) {
  vsc_config base;
  seed(&base);
  sweep_spec s;
  sweep_spec_init(&s);
  char msg[256];
  /* 0.5 is an impossible prestretch; at prestretch 2, 8 kV exceeds even
   * the instantaneous critical voltage (7.6 kV) and folds in cycle 1 */
  CHECK(add(&s, "elastomer.prestretch=0.5,2", &base, msg) == 0);
  CHECK(add(&s, "voltage.peak=3000,4000,8000", &base, msg) == 0);
  const long n = s.n_cases;
  sweep_row *r1 = calloc((size_t)n, sizeof *r1);
  sweep_row *r2 = calloc((size_t)n, sizeof *r2);
  CHECK(r1 && r2);
  if (!r1 || !r2) {
    return;
  }
  sweep_run_cases(&s, &base, 0, 1, n, r1, 1, NULL, NULL);
  sweep_run_cases(&s, &base, 0, 1, n, r2, 2, NULL, NULL);
  const double lp[] = {0.5, 2.0};
  const double peak[] = {3000.0, 4000.0, 8000.0};
  int n_err = 0;
  int n_inst = 0;
  for (long i = 0; i < n; i++) {
    sweep_row d;
    direct(&base, lp[i / 3], peak[i % 3], &d);
    CHECK(r1[i].status == d.status);
    CHECK(r2[i].status == d.status);
    CHECK(same_double(r1[i].first_max_strain, d.first_max_strain));
    CHECK(same_double(r1[i].last_max_strain, d.last_max_strain));
    CHECK(same_double(r1[i].steady_max_strain, d.steady_max_strain));
    CHECK(same_double(r1[i].steady_residual_strain, d.steady_residual_strain));
    CHECK(same_double(r1[i].shift, d.shift));
    CHECK(same_double(r1[i].inst_time_s, d.inst_time_s));
    CHECK(same_double(r1[i].inst_voltage_V, d.inst_voltage_V));
    CHECK(r1[i].inst_cycle == d.inst_cycle);
    CHECK(memcmp(&r1[i], &r2[i], sizeof r1[i]) == 0); /* thread count does not matter */
    n_err += r1[i].status < 0;
    n_inst += r1[i].status == VSC_INSTABILITY;
  }
  /* the three lambda_p = 0.5 cases fail, with the key in the message; the rest run */
  CHECK(n_err == 3);
  for (long i = 0; i < 3; i++) {
    CHECK(r1[i].status < 0 && strstr(r1[i].error, "prestretch") != NULL);
  }
  for (long i = 3; i < 5; i++) {
    CHECK(r1[i].status == VSC_OK && r1[i].n_cycles == 3 && isfinite(r1[i].steady_max_strain));
    CHECK(r1[i].inst_cycle == 0 && isnan(r1[i].inst_voltage_V));
  }
  CHECK(n_inst == 1);
  CHECK(r1[5].status == VSC_INSTABILITY && r1[5].inst_cycle == 1);
  CHECK(r1[5].inst_voltage_V > 0.0 && r1[5].inst_voltage_V < 8000.0);
  CHECK(isnan(r1[5].steady_max_strain));
  free(r1);
  free(r2);
  sweep_spec_free(&s);
}

int main(void) {
  test_lists_and_ranges();
  test_bad_specs();
  test_format();
  test_engine();
  VTEST_DONE();
}
