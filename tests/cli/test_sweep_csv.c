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
    CHECK(sweep_csv_header(f, s, 1) == 0);
    CHECK(sweep_csv_row(f, s, 1, 0, &ok) == 0);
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
  test_rows();
  VTEST_DONE();
}
