/* `viscodea fit`: data files -> points, with every bad-data class reported
 * as FILE:LINE (see docs/fit.md, "Data files"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fit/fit_cli.h"

const char *cli_fit_kind_name(vsc_fit_data_kind k) {
  return k == VSC_FIT_HISTORY ? "time history" : "cycle maxima";
}

int cli_fit_read_data(dataset *d, const char *config) {
  vsc_error err;
  memset(&err, 0, sizeof err);
  size_t xcol = 0;
  size_t ycol = 0;
  size_t vcol = 0;
  int rc = vsc_table_read(d->path, &d->table, &err);
  if (rc == VSC_OK) {
    rc = vsc_table_strain_columns(d->table, &d->kind, &xcol, &ycol, &vcol, &err);
  }
  if (rc != VSC_OK) {
    if (err.file[0] == '\0' && d->file_line > 0) {
      /* cannot be read: the line of the configuration that names it */
      fprintf(stderr, "%s:%d: [dataset.%s] file: %s\n", config, d->file_line, d->name, err.message);
    } else {
      cli_print_error(NULL, &err);
    }
    return cli_exit_for_status(rc);
  }
  const vsc_table *t = d->table;
  const size_t n_cols = vsc_table_cols(t);
  const double *values = vsc_table_data(t);
  d->vcol = vcol == (size_t)-1 ? -1 : (int)vcol;
  d->n = vsc_table_rows(t);
  d->x = malloc(d->n * sizeof *d->x);
  d->y = malloc(d->n * sizeof *d->y);
  if (d->x == NULL || d->y == NULL) {
    cli_errorf("fit: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  double t_end = 0.0;
  int cycles = 0;
  memset(&err, 0, sizeof err);
  if (vsc_config_run_span(&d->cfg, &t_end, &cycles, &err) != VSC_OK) {
    cli_errorf("dataset '%s': %s", d->name, err.message);
    return CLI_EXIT_USAGE;
  }
  for (size_t i = 0; i < d->n; i++) {
    d->x[i] = values[i * n_cols + xcol];
    d->y[i] = values[i * n_cols + ycol];
    const int line = vsc_table_line(t, i);
    if (i > 0 && !(d->x[i] > d->x[i - 1])) {
      fprintf(stderr, "%s:%d: %s %.10g%s after %.10g on line %d: must increase strictly\n", d->path, line,
              d->kind == VSC_FIT_HISTORY ? "time" : "cycle", d->x[i], d->kind == VSC_FIT_HISTORY ? " s" : "",
              d->x[i - 1], vsc_table_line(t, i - 1));
      return CLI_EXIT_USAGE;
    }
    if (d->kind == VSC_FIT_HISTORY && (d->x[i] < 0.0 || d->x[i] > t_end)) {
      fprintf(stderr, "%s:%d: time %.10g s is outside the configured run: 0 to %.10g s (%d cycle%s)\n",
              d->path, line, d->x[i], t_end, cycles, cycles == 1 ? "" : "s");
      return CLI_EXIT_USAGE;
    }
    if (d->kind == VSC_FIT_CYCLE_MAX && (d->x[i] != floor(d->x[i]) || d->x[i] < 1.0 || d->x[i] > cycles)) {
      fprintf(stderr, "%s:%d: cycle %.10g: expected a whole number from 1 to %d (the cycles of the run)\n",
              d->path, line, d->x[i], cycles);
      return CLI_EXIT_USAGE;
    }
  }
  return CLI_EXIT_OK;
}

/* The voltage column against the configured waveform, at the data times. */
int cli_fit_check_voltage(const dataset *d) {
  if (d->vcol < 0) {
    return CLI_EXIT_OK;
  }
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.sample_times_s = d->x;
  o.n_sample_times = d->n;
  vsc_result *res = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  const int rc = vsc_run(&d->cfg, &o, &res, &err);
  if (rc < 0) {
    cli_errorf("dataset '%s': the simulation fails at the starting values: %s", d->name, err.message);
    return CLI_EXIT_USAGE;
  }
  const size_t cols = vsc_result_history_cols(res);
  const double *rows = vsc_result_sample_data(res);
  const double tol = VOLTAGE_TOLERANCE * d->cfg.voltage.peak_V;
  int out = CLI_EXIT_OK;
  for (size_t i = 0; i < vsc_result_sample_rows(res); i++) {
    const double vd = vsc_table_data(d->table)[i * vsc_table_cols(d->table) + (size_t)d->vcol];
    const double vm = rows[i * cols + 1];
    if (fabs(vd - vm) > tol) {
      fprintf(stderr,
              "%s:%d: voltage %.6g V at t = %.6g s, but the configured waveform (%s, peak %g V) gives %.6g V "
              "there "
              "(tolerance %.3g V = %g %% of the peak): check [voltage] or the time origin\n",
              d->path, vsc_table_line(d->table, i), vd, d->x[i], vsc_waveform_name(d->cfg.voltage.waveform),
              d->cfg.voltage.peak_V, vm, tol, 100.0 * VOLTAGE_TOLERANCE);
      out = CLI_EXIT_USAGE;
      break;
    }
  }
  vsc_result_free(res);
  return out;
}
