/* A fit's measured points from a CSV table (vsc_fit_table_points,
 * viscodea.h): the columns by the library's rule for measured strain and
 * every point checked against the configuration, each error naming the
 * table's FILE:LINE. The checks of `viscodea fit` and of the Python
 * binding's fit(). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "input.h"
#include "viscodea/viscodea.h"

/* The voltage column against the configured waveform, at the data times:
 * a run at cfg's values sampled there. */
static int check_voltage(const vsc_table *t, const char *name, const vsc_config *cfg, const double *x, size_t vcol,
                         vsc_error *err) {
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_steady = 0;
  o.sample_times_s = x;
  o.n_sample_times = vsc_table_rows(t);
  vsc_result *res = NULL;
  int rc = vsc_run(cfg, &o, &res, err);
  if (rc < 0) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", err->message);
    vsc_result_free(res);
    return vsc_error_set(err, VSC_EINVAL, err->key, "dataset '%s': the simulation fails at the starting values: %s",
                         name, msg);
  }
  const size_t cols = vsc_result_history_cols(res);
  const double *rows = vsc_result_sample_data(res);
  const double tol = VSC_FIT_VOLTAGE_TOLERANCE * cfg->voltage.peak_V;
  rc = VSC_OK;
  for (size_t i = 0; i < vsc_result_sample_rows(res); i++) {
    const double vd = vsc_table_data(t)[i * vsc_table_cols(t) + vcol];
    const double vm = rows[i * cols + 1];
    if (fabs(vd - vm) > tol) {
      rc = vsc_error_at(err, VSC_EINVAL, "", vsc_table_file_name(t), vsc_table_line(t, i),
                        "voltage %.6g V at t = %.6g s, but the configured waveform (%s, peak %g V) gives %.6g V "
                        "there (tolerance %.3g V = %g %% of the peak): check [voltage] or the time origin",
                        vd, x[i], vsc_waveform_name(cfg->voltage.waveform), cfg->voltage.peak_V, vm, tol,
                        100.0 * VSC_FIT_VOLTAGE_TOLERANCE);
      break;
    }
  }
  vsc_result_free(res);
  return rc;
}

int vsc_fit_table_points(const vsc_table *t, const char *name, const vsc_config *cfg, vsc_fit_data_kind *kind,
                         double *x, double *y, vsc_error *err) {
  if (t == NULL || name == NULL || cfg == NULL || kind == NULL || (vsc_table_rows(t) > 0 && (x == NULL || y == NULL))) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_fit_table_points: NULL argument");
  }
  size_t xcol = 0, ycol = 0, vcol = 0;
  int rc = vsc_table_strain_columns(t, kind, &xcol, &ycol, &vcol, err);
  if (rc != VSC_OK) {
    return rc;
  }
  double t_end = 0.0;
  int cycles = 0;
  if ((rc = vsc_config_run_span(cfg, &t_end, &cycles, err)) != VSC_OK) {
    char msg[sizeof err->message];
    snprintf(msg, sizeof msg, "%s", err->message);
    return vsc_error_set(err, VSC_EINVAL, err->key, "dataset '%s': %s", name, msg);
  }
  const char *file = vsc_table_file_name(t);
  const size_t n_cols = vsc_table_cols(t);
  const double *values = vsc_table_data(t);
  const int hist = *kind == VSC_FIT_HISTORY;
  for (size_t i = 0; i < vsc_table_rows(t); i++) {
    x[i] = values[i * n_cols + xcol];
    y[i] = values[i * n_cols + ycol];
    const int line = vsc_table_line(t, i);
    if (i > 0 && !(x[i] > x[i - 1])) {
      return vsc_error_at(err, VSC_EINVAL, "", file, line, "%s %.10g%s after %.10g on line %d: must increase strictly",
                          hist ? "time" : "cycle", x[i], hist ? " s" : "", x[i - 1], vsc_table_line(t, i - 1));
    }
    if (hist && (x[i] < 0.0 || x[i] > t_end)) {
      return vsc_error_at(err, VSC_EINVAL, "", file, line,
                          "time %.10g s is outside the configured run: 0 to %.10g s (%d cycle%s)", x[i], t_end, cycles,
                          cycles == 1 ? "" : "s");
    }
    if (!hist && (x[i] != floor(x[i]) || x[i] < 1.0 || x[i] > cycles)) {
      return vsc_error_at(err, VSC_EINVAL, "", file, line,
                          "cycle %.10g: expected a whole number from 1 to %d (the cycles of the run)", x[i], cycles);
    }
  }
  if (hist && vcol != (size_t)-1 && vsc_table_rows(t) > 0) {
    return check_voltage(t, name, cfg, x, vcol, err);
  }
  return VSC_OK;
}
