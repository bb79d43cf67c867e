/* CSV outputs: see csv_out.h. */
#include "csv_out.h"

#include "viscodea/viscodea.h"

int cli_csv_history(FILE *fp, const void *result) {
  const vsc_result *res = result;
  const size_t rows = vsc_result_history_rows(res);
  const size_t cols = vsc_result_history_cols(res);
  const double *data = vsc_result_history_data(res);
  for (size_t j = 0; j < cols; j++) {
    const char *name = vsc_result_history_name(res, j);
    fprintf(fp, "%s%s", j ? "," : "", name ? name : "?");
  }
  fputc('\n', fp);
  for (size_t i = 0; i < rows && !ferror(fp); i++) {
    for (size_t j = 0; j < cols; j++) {
      fprintf(fp, "%s%.17g", j ? "," : "", data[i * cols + j]);
    }
    fputc('\n', fp);
  }
  return ferror(fp) ? -1 : 0;
}

int cli_csv_cycles(FILE *fp, const void *result) {
  const vsc_result *res = result;
  fputs("cycle,max_strain,time_of_max_s,residual_strain,electrical_work_J_per_m3,dissipation_J_per_m3,"
        "mechanical_work_J_per_m3,stored_energy_change_J_per_m3,resistor_heat_J_per_m3,film_peak_V\n",
        fp);
  for (int i = 0; i < vsc_result_n_cycles(res); i++) {
    const vsc_cycle *c = vsc_result_cycle(res, i);
    fprintf(fp, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", c->cycle, c->max_strain,
            c->time_of_max_s, c->residual_strain, c->electrical_work_J_per_m3, c->dissipation_J_per_m3,
            c->mechanical_work_J_per_m3, c->stored_energy_change_J_per_m3, c->resistor_heat_J_per_m3,
            c->film_peak_V);
  }
  return ferror(fp) ? -1 : 0;
}

int cli_csv_profiles(FILE *fp, const void *result) {
  const vsc_result *res = result;
  const size_t rows = vsc_result_profile_rows(res);
  const size_t cols = vsc_result_profile_cols(res);
  fputs("cycle,at,time_s,voltage_V", fp);
  for (size_t j = 0; j < cols; j++) {
    const char *name = vsc_result_profile_name(res, j);
    fprintf(fp, ",%s", name ? name : "?");
  }
  fputc('\n', fp);
  for (size_t p = 0; p < vsc_result_n_profiles(res) && !ferror(fp); p++) {
    const vsc_profile *pr = vsc_result_profile(res, p);
    for (size_t i = 0; i < rows; i++) {
      fprintf(fp, "%d,%s,%.17g,%.17g", pr->cycle, pr->at_end ? "end" : "peak", pr->time_s, pr->voltage_V);
      for (size_t j = 0; j < cols; j++) {
        fprintf(fp, ",%.17g", pr->data[i * cols + j]);
      }
      fputc('\n', fp);
    }
  }
  return ferror(fp) ? -1 : 0;
}
