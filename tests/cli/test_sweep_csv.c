#define _POSIX_C_SOURCE 200809L /* fmemopen */
/* The sweep's CSV (cli/sweep/sweep_csv.c): its header from the schema
 * (the column names of docs/output.md, written out here), the fewest
 * digits that read back, empty cells for values that do not exist, and an
 * error quoted as RFC 4180 requires. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sweep/sweep_csv.h"
#include "vtest.h"

static void test_format(void) {
  char buf[40];
  const double vals[] = {0.1, 1.0 / 3.0, 4000.0, 1e-300, -2.5e-7, 0.30000000000000004};
  for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    cli_format_double(buf, sizeof buf, vals[i]);
    CHECK(strtod(buf, NULL) == vals[i]);
  }
  cli_format_double(buf, sizeof buf, 0.1);
  CHECK(strcmp(buf, "0.1") == 0);
  cli_format_double(buf, sizeof buf, NAN);
  CHECK(buf[0] == '\0');
  cli_format_double(buf, sizeof buf, INFINITY);
  CHECK(buf[0] == '\0');
}

/* The reference: snprintf at 15, 16, 17 digits, the first that strtod
 * reads back. */
static void reference_format(char *buf, size_t n, double v) {
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, n, "%.*g", digits, v);
    if (strtod(buf, NULL) == v) {
      return;
    }
  }
}

static int same_as_reference(double v) {
  char got[40];
  char want[40];
  cli_format_double(got, sizeof got, v);
  reference_format(want, sizeof want, v);
  if (strcmp(got, want) != 0) {
    fprintf(stderr, "cli_format_double(%a): '%s', snprintf: '%s'\n", v, got, want);
    return 0;
  }
  return 1;
}

/* cli_format_double rounds the 17-digit text itself: byte for byte what
 * snprintf prints, on random bit patterns, on values of few digits, on
 * ties at 17 digits, carries (9.99..), the ends of %g's fixed notation
 * and the extremes. */
static void test_format_as_snprintf(void) {
  const double special[] = {0.0,
                            -0.0,
                            1.0,
                            -1.0,
                            0.5,
                            9.5,
                            0.1,
                            0.2,
                            0.3,
                            1e15,
                            1e16,
                            1e17,
                            123456789012345.0,
                            1234567890123456.0,
                            12345678901234567.0,
                            9.999999999999999,
                            99999.99999999999,
                            0.0001,
                            0.00012345678901234,
                            1e-5,
                            9.9999999999999995e-5,
                            999999999999999.9,
                            5e-324,
                            2.2250738585072014e-308,
                            1.7976931348623157e308,
                            4000.0,
                            250.0,
                            0.3605291069,
                            0.30000000000000004,
                            1.0 / 3.0,
                            2.0 / 3.0,
                            1e100,
                            1e-100,
                            1.5e300,
                            0.125,
                            2.5e-7};
  int bad = 0;
  for (size_t i = 0; i < sizeof special / sizeof special[0]; i++) {
    bad += !same_as_reference(special[i]) + !same_as_reference(-special[i]);
  }
  /* random bits (a fixed LCG: reproducible), and random decimals of 1 .. 17 digits */
  unsigned long long x = 88172645463325252ULL;
  for (int i = 0; i < 200000 && bad < 10; i++) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    double v;
    memcpy(&v, &x, sizeof v);
    if (isfinite(v)) {
      bad += !same_as_reference(v);
    }
    char dec[40];
    const int digits = 1 + (int)((x >> 7) % 17);
    const int exp10 = (int)((x >> 13) % 40) - 20;
    snprintf(dec, sizeof dec, "%.*fe%d", digits - 1, (double)(x >> 11) / 9007199254740992.0 * 9.0 + 1.0, exp10);
    bad += !same_as_reference(strtod(dec, NULL));
    /* a half at the 17th digit: d.ddddddddddddddd5e+X read back */
    snprintf(dec, sizeof dec, "%.15f5e%d", (double)(x >> 11) / 9007199254740992.0 * 9.0 + 1.0, exp10);
    bad += !same_as_reference(strtod(dec, NULL));
  }
  CHECK(bad == 0);
}

static void test_rows(void) {
  vsc_config base;
  vsc_config_init_seed(&base, VSC_SEED_HYDROGEL);
  vsc_sweep *s = NULL;
  vsc_error err;
  CHECK(vsc_sweep_new(&base, &s, &err) == VSC_OK);
  CHECK(vsc_sweep_add(s, "voltage.peak=1000,2000", &err) == VSC_OK);
  /* a failed case: every value empty, the error quoted */
  vsc_sweep_row row;
  memset(&row, 0, sizeof row);
  row.status = VSC_EINVAL;
  row.summary.first_max_strain = row.summary.last_max_strain = row.summary.steady_max_strain = NAN;
  row.summary.steady_residual_strain = row.summary.shift = NAN;
  row.last_cycle.electrical_work_J_per_m3 = NAN;
  snprintf(row.error, sizeof row.error, "bad \"x\", really");
  /* an ok case with an instability and energies */
  vsc_sweep_row ok;
  memset(&ok, 0, sizeof ok);
  ok.status = VSC_INSTABILITY;
  ok.summary.first_max_strain = 0.1;
  ok.summary.last_max_strain = 1.0 / 3.0;
  ok.summary.steady_max_strain = ok.summary.steady_residual_strain = ok.summary.shift = NAN;
  ok.instability.occurred = 1;
  ok.instability.time_s = 12.5;
  ok.instability.voltage_V = 4000.0;
  ok.instability.cycle = 2;
  ok.last_cycle.electrical_work_J_per_m3 = 7.0;
  ok.last_cycle.dissipation_J_per_m3 = 6.0;
  ok.last_cycle.mechanical_work_J_per_m3 = 0.0;
  ok.last_cycle.stored_energy_change_J_per_m3 = 1.0;
  ok.last_cycle.resistor_heat_J_per_m3 = 0.0;
  char text[2048] = "";
  FILE *f = fmemopen(text, sizeof text, "w");
  CHECK(f != NULL);
  if (f) {
    CHECK(sweep_csv_header(f, s, 0) == 0);
    CHECK(sweep_csv_row(f, s, 0, 1, &row) == 0);
    CHECK(sweep_csv_row(f, s, 0, 0, &ok) == 0);
    CHECK(sweep_csv_header(f, s, VSC_FIELD_ENERGY) == 0);
    CHECK(sweep_csv_row(f, s, VSC_FIELD_ENERGY, 0, &ok) == 0);
    fclose(f);
  }
  CHECK(strcmp(text, "case,voltage.peak,status,first_max_strain,last_max_strain,steady_max_strain,"
                     "steady_residual_strain,shift,instability_time_s,instability_voltage_V,instability_cycle,error\n"
                     "2,2000,error,,,,,,,,,\"bad \"\"x\"\", really\"\n"
                     "1,1000,instability,0.1,0.3333333333333333,,,,12.5,4000,2,\n"
                     "case,voltage.peak,status,first_max_strain,last_max_strain,steady_max_strain,"
                     "steady_residual_strain,shift,instability_time_s,instability_voltage_V,instability_cycle,"
                     "last_electrical_work_J_per_m3,last_dissipation_J_per_m3,last_mechanical_work_J_per_m3,"
                     "last_stored_energy_change_J_per_m3,last_resistor_heat_J_per_m3,error\n"
                     "1,1000,instability,0.1,0.3333333333333333,,,,12.5,4000,2,7,6,0,1,0,\n") == 0);
  if (strstr(text, "0.3333333333333333,") == NULL) {
    fprintf(stderr, "%s", text);
  }
  vsc_sweep_free(s);
}

int main(void) {
  test_format();
  test_format_as_snprintf();
  test_rows();
  VTEST_DONE();
}
