/* `viscodea fit`: data files -> points, with every bad-data class reported
 * as FILE:LINE (see docs/fit.md, "Data files"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fit_cli.h"
#include "read_file.h"

const char *cli_fit_kind_name(vsc_fit_data_kind k) {
  return k == VSC_FIT_HISTORY ? "time history" : "cycle maxima";
}

static int col_any(const cli_csv_table *t, const char *a, const char *b) {
  const int i = cli_csv_column(t, a);
  return i >= 0 ? i : cli_csv_column(t, b);
}

static void list_columns(const cli_csv_table *t, char *out, size_t n) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < t->n_cols && used + 4 < n; i++) {
    const int w = snprintf(out + used, n - used, "%s%s", i ? ", " : "", t->names[i]);
    if (w < 0) {
      break;
    }
    used += (size_t)w;
  }
}

int cli_fit_read_data(dataset *d) {
  char msg[CLI_MSG_MAX];
  char *text = NULL;
  size_t len = 0;
  int rc = cli_read_file(d->path, "", CLI_DATA_MAX_BYTES, "", &text, &len, msg, sizeof msg);
  if (rc != CLI_EXIT_OK) {
    cli_errorf("%s", msg);
    return rc;
  }
  const int prc = cli_csv_parse(text, len, d->path, &d->table, msg, sizeof msg);
  free(text);
  if (prc != 0) {
    fprintf(stderr, "%s\n", msg);
    return prc == -2 ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
  }
  const cli_csv_table *t = d->table;
  const int tcol = col_any(t, "time", "time_s");
  const int scol = cli_csv_column(t, "areal_strain");
  const int ccol = cli_csv_column(t, "cycle");
  const int mcol = cli_csv_column(t, "max_strain");
  int xcol, ycol;
  char cols[256];
  list_columns(t, cols, sizeof cols);
  if (ccol >= 0 && tcol >= 0) {
    fprintf(stderr,
            "%s:%d: both 'time' and 'cycle' columns: a file is either a time history (time, "
            "areal_strain) or per-cycle maxima (cycle, max_strain)\n",
            d->path, t->header_line);
    return CLI_EXIT_USAGE;
  }
  if (ccol >= 0 || mcol >= 0) {
    if (ccol < 0 || mcol < 0) {
      fprintf(stderr, "%s:%d: per-cycle maxima need the columns 'cycle' and 'max_strain'; found: %s\n",
              d->path, t->header_line, cols);
      return CLI_EXIT_USAGE;
    }
    d->kind = VSC_FIT_CYCLE_MAX;
    xcol = ccol;
    ycol = mcol;
  } else if (tcol >= 0 || scol >= 0) {
    if (tcol < 0 || scol < 0) {
      fprintf(stderr,
              "%s:%d: a time history needs the columns 'time' (or 'time_s') and 'areal_strain'; found: %s\n",
              d->path, t->header_line, cols);
      return CLI_EXIT_USAGE;
    }
    d->kind = VSC_FIT_HISTORY;
    xcol = tcol;
    ycol = scol;
    d->vcol = col_any(t, "voltage", "voltage_V");
  } else {
    fprintf(stderr,
            "%s:%d: expected the columns 'time,areal_strain' (a time history) or 'cycle,max_strain' "
            "(per-cycle maxima); found: %s\n",
            d->path, t->header_line, cols);
    return CLI_EXIT_USAGE;
  }
  d->n = t->n_rows;
  d->lines = t->lines;
  d->x = malloc(d->n * sizeof *d->x);
  d->y = malloc(d->n * sizeof *d->y);
  if (d->x == NULL || d->y == NULL) {
    cli_errorf("fit: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  double t_end = 0.0;
  int cycles = 0;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_config_run_span(&d->cfg, &t_end, &cycles, &err) != VSC_OK) {
    cli_errorf("dataset '%s': %s", d->name, err.message);
    return CLI_EXIT_USAGE;
  }
  for (size_t i = 0; i < d->n; i++) {
    d->x[i] = t->values[i * t->n_cols + (size_t)xcol];
    d->y[i] = t->values[i * t->n_cols + (size_t)ycol];
    const int line = t->lines[i];
    if (i > 0 && !(d->x[i] > d->x[i - 1])) {
      fprintf(stderr, "%s:%d: %s %.10g after %.10g on line %d: must increase strictly\n", d->path, line,
              t->names[xcol], d->x[i], d->x[i - 1], t->lines[i - 1]);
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
    const double vd = d->table->values[i * d->table->n_cols + (size_t)d->vcol];
    const double vm = rows[i * cols + 1];
    if (fabs(vd - vm) > tol) {
      fprintf(stderr,
              "%s:%d: voltage %.6g V at t = %.6g s, but the configured waveform (%s, peak %g V) gives %.6g V "
              "there "
              "(tolerance %.3g V = %g %% of the peak): check [voltage] or the time origin\n",
              d->path, d->lines[i], vd, d->x[i], vsc_waveform_name(d->cfg.voltage.waveform),
              d->cfg.voltage.peak_V, vm, tol, 100.0 * VOLTAGE_TOLERANCE);
      out = CLI_EXIT_USAGE;
      break;
    }
  }
  vsc_result_free(res);
  return out;
}
