/* The figure of `viscodea run --plot`: see run_plot.h. */
#include "plot/run_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double cli_voltage_unit(double v_max, const char **unit) {
  if (fabs(v_max) >= 1000.0) {
    *unit = "kV";
    return 1e-3;
  }
  *unit = "V";
  return 1.0;
}

static void voltage_text(double v, char *out, size_t n) {
  const char *unit;
  const double f = cli_voltage_unit(v, &unit);
  snprintf(out, n, "%.3g %s", v * f, unit);
}

void cli_instability_text(const vsc_instability *in, char *out, size_t n) {
  char v[32];
  voltage_text(in->voltage_V, v, sizeof v);
  if (in->kind == VSC_INSTAB_WRINKLING) {
    snprintf(out, n, "wrinkling (%s stress 0 at r = %.3g mm): t = %.4g s, V = %s",
             in->direction == 1 ? "radial" : "hoop", 1e3 * in->radius_m, in->time_s, v);
  } else {
    snprintf(out, n, "pull-in: t = %.4g s, V = %s", in->time_s, v);
  }
}

static const char *instability_word(const vsc_instability *in) {
  return in->kind == VSC_INSTAB_WRINKLING ? "wrinkling" : "pull-in";
}

/* The measured points of --data on panel p. 1, or 0 when out of memory. */
static int add_measured(cli_figure *fig, int p, const cli_run_plot *rp) {
  char label[320];
  snprintf(label, sizeof label, "measured (%s)", cli_base_name(rp->data));
  return cli_panel_series(fig, p, label, rp->measured->x, rp->measured->y, rp->measured->n, CLI_PLOT_MARKERS) >= 0;
}

/* The strain against time, the measured points of a history, the
 * instability. */
static int strain_panel(cli_figure *fig, int p, const cli_run_plot *rp) {
  const vsc_instability *in = vsc_result_instability(rp->res);
  char first[320];
  if (in->occurred) {
    snprintf(first, sizeof first, "%s: ended at %s in cycle %d", cli_base_name(rp->config), instability_word(in),
             in->cycle);
  } else {
    snprintf(first, sizeof first, "%s", cli_base_name(rp->config));
  }
  char title[1024];
  cli_fig_title(title, sizeof title, first, rp->sets, rp->n_sets);
  int ok = cli_panel_labels(fig, p, title, "Time [s]", "Areal strain [-]") == 0 &&
           cli_fig_strain_history(fig, p, rp->res, "simulation", CLI_PLOT_LINE) >= 0;
  const int measured_history = rp->measured != NULL && rp->measured->kind == VSC_FIT_HISTORY;
  if (ok && measured_history) {
    ok = add_measured(fig, p, rp);
  }
  if (ok && in->occurred) {
    char label[256];
    cli_instability_text(in, label, sizeof label);
    ok = cli_panel_vline(fig, p, in->time_s) == 0 &&
         cli_panel_marks(fig, p, label, &in->time_s, &in->strain, 1, CLI_MARK_CROSS, -1) == 0;
  }
  if (!measured_history && !in->occurred) {
    cli_panel_legend(fig, p, CLI_LEGEND_NONE);
  }
  return ok ? 0 : -1;
}

/* Column col of the history, times factor, into a new array. */
static double *history_column(const vsc_result *res, size_t col, double factor) {
  const size_t rows = vsc_result_history_rows(res);
  const size_t cols = vsc_result_history_cols(res);
  const double *d = vsc_result_history_data(res);
  double *out = malloc((rows ? rows : 1) * sizeof *out);
  if (out != NULL) {
    for (size_t i = 0; i < rows; i++) {
      out[i] = factor * d[i * cols + col];
    }
  }
  return out;
}

static double abs_max(const double *v, size_t n) {
  double m = 0.0;
  for (size_t i = 0; i < n; i++) {
    m = isfinite(v[i]) ? fmax(m, fabs(v[i])) : m;
  }
  return m;
}

/* The supply voltage (and the film's, behind a series resistance) against
 * time: a narrower panel. */
static int voltage_panel(cli_figure *fig, int p, const vsc_result *res) {
  const size_t rows = vsc_result_history_rows(res);
  const size_t vcol = cli_history_col(res, "voltage");
  const size_t fcol = cli_history_col(res, "film_voltage");
  double *t = history_column(res, cli_history_col(res, "time"), 1.0);
  double *v = history_column(res, vcol, 1.0);
  double *vf = fcol != (size_t)-1 ? history_column(res, fcol, 1.0) : NULL;
  int ok = t && v && (fcol == (size_t)-1 || vf);
  const vsc_instability *in = vsc_result_instability(res);
  if (ok) {
    const char *unit;
    const double f = cli_voltage_unit(fmax(abs_max(v, rows), vf ? abs_max(vf, rows) : 0.0), &unit);
    for (size_t i = 0; i < rows; i++) {
      v[i] *= f;
      if (vf) {
        vf[i] *= f;
      }
    }
    char ylabel[48];
    snprintf(ylabel, sizeof ylabel, "%s [%s]", vf ? "Voltage" : "Supply voltage", unit);
    ok = cli_panel_labels(fig, p, NULL, "Time [s]", ylabel) == 0 &&
         cli_panel_series(fig, p, "supply", t, v, rows, CLI_PLOT_LINE) >= 0 &&
         (vf == NULL ||
          cli_panel_series(fig, p, "film (behind the series resistance)", t, vf, rows, CLI_PLOT_LINE) >= 0);
    if (ok && in->occurred) {
      ok = cli_panel_vline(fig, p, in->time_s) == 0;
      if (ok && vf == NULL) {
        const double y = f * in->voltage_V;
        ok = cli_panel_marks(fig, p, NULL, &in->time_s, &y, 1, CLI_MARK_CROSS, -1) == 0;
      }
    }
    if (vf == NULL) {
      cli_panel_legend(fig, p, CLI_LEGEND_NONE);
    }
    cli_panel_height(fig, p, 0.6);
  }
  free(t);
  free(v);
  free(vf);
  return ok ? 0 : -1;
}

/* The maximum strain of each cycle, on whole-number ticks, measured
 * per-cycle maxima, and the cycle an instability did not complete. */
static int maxima_panel(cli_figure *fig, int p, const cli_run_plot *rp) {
  const vsc_result *res = rp->res;
  const vsc_instability *in = vsc_result_instability(res);
  const int n = vsc_result_n_cycles(res);
  int ok = cli_panel_labels(fig, p, NULL, "Cycle number [-]", "Maximum areal strain [-]") == 0 &&
           cli_fig_maxima(fig, p, res, "maximum of each cycle", 1, "periodic steady state") >= 0;
  double top = 0.0;
  for (int i = 0; i < n; i++) {
    top = fmax(top, fabs(vsc_result_cycle(res, i)->max_strain));
  }
  int last = n;
  if (ok && rp->measured != NULL && rp->measured->kind != VSC_FIT_HISTORY) {
    ok = add_measured(fig, p, rp);
    for (size_t i = 0; i < rp->measured->n; i++) {
      last = rp->measured->x[i] > last ? (int)ceil(rp->measured->x[i]) : last;
    }
  }
  if (ok && in->occurred) {
    /* the strain the unfinished cycle reached: at the event */
    char label[96];
    snprintf(label, sizeof label, "cycle %d: %s at strain %.3g (not completed)", in->cycle, instability_word(in),
             in->strain);
    const double x = in->cycle;
    ok = cli_panel_marks(fig, p, label, &x, &in->strain, 1, CLI_MARK_CROSS, -1) == 0;
    last = in->cycle > last ? in->cycle : last;
  }
  cli_panel_xinteger(fig, p);
  cli_panel_xrange(fig, p, 0.0, last + 1.0);
  /* changes far below the strain itself (at the solver's accuracy) stay flat */
  cli_panel_yspan_min(fig, p, 0.05 * top);
  return ok ? 0 : -1;
}

/* Fewer than two completed cycles: the strain against the voltage, up to
 * the instability. */
static int strain_voltage_panel(cli_figure *fig, int p, const vsc_result *res) {
  const size_t rows = vsc_result_history_rows(res);
  double *v = history_column(res, cli_history_col(res, "voltage"), 1.0);
  double *e = history_column(res, cli_history_col(res, "areal_strain"), 1.0);
  const vsc_instability *in = vsc_result_instability(res);
  int ok = v && e;
  if (ok) {
    const char *unit;
    const double f = cli_voltage_unit(abs_max(v, rows), &unit);
    for (size_t i = 0; i < rows; i++) {
      v[i] *= f;
    }
    char xlabel[48];
    snprintf(xlabel, sizeof xlabel, "Supply voltage [%s]", unit);
    ok = cli_panel_labels(fig, p, "Strain against voltage (fewer than two cycles completed)", xlabel,
                          "Areal strain [-]") == 0 &&
         cli_panel_series(fig, p, "simulation", v, e, rows, CLI_PLOT_LINE) >= 0;
    if (ok && in->occurred) {
      const double x = f * in->voltage_V;
      ok = cli_panel_marks(fig, p, NULL, &x, &in->strain, 1, CLI_MARK_CROSS, -1) == 0;
    }
    cli_panel_legend(fig, p, CLI_LEGEND_NONE);
  }
  free(v);
  free(e);
  return ok ? 0 : -1;
}

/* Two panels of the last recorded cycle's radial profiles (at its strain
 * maximum and its end) against the radius in the prestretched state, mm,
 * from the centre to the ring: the stretches, and the total nominal
 * stresses; a dotted line at the electrode's edge. */
/* What a snapshot is at, for a title or a legend. */
static const char *profile_at(const vsc_profile *pr) {
  if (pr->at_end == VSC_PROFILE_AT_INSTABILITY) {
    return "instability";
  }
  return pr->at_end ? "end" : "maximum";
}

static int profile_panels(cli_figure *fig, int p0, const vsc_config *cfg, const vsc_result *res) {
  const size_t np = vsc_result_n_profiles(res);
  const size_t rows = vsc_result_profile_rows(res);
  const size_t cols = vsc_result_profile_cols(res);
  double *buf = malloc(3 * (rows ? rows : 1) * sizeof *buf);
  if (buf == NULL) {
    return -1;
  }
  double *x = buf;
  double *y1 = buf + rows;
  double *y2 = buf + 2 * rows;
  const int cycle = vsc_result_profile(res, np - 1)->cycle;
  size_t k0 = np - 1;
  while (k0 > 0 && vsc_result_profile(res, k0 - 1)->cycle == cycle) {
    k0--;
  }
  char title[256];
  size_t used = (size_t)snprintf(title, sizeof title, "Radial profiles, cycle %d (", cycle);
  for (size_t k = k0; k < np && used < sizeof title; k++) {
    const vsc_profile *pr = vsc_result_profile(res, k);
    used += (size_t)snprintf(title + used, sizeof title - used, "%s%s: t = %.4g s", k > k0 ? ", " : "", profile_at(pr),
                             pr->time_s);
  }
  if (used < sizeof title) {
    snprintf(title + used, sizeof title - used, ")");
  }
  /* the columns by name (the schema's VSC_GROUP_PROFILE_COLUMN) */
  const size_t c_r = cli_profile_col(res, "R"), c_l1 = cli_profile_col(res, "lambda1"),
               c_l2 = cli_profile_col(res, "lambda2"), c_s1 = cli_profile_col(res, "s1"),
               c_s2 = cli_profile_col(res, "s2");
  int ok = cli_panel_labels(fig, p0, title, "Radius, prestretched state [mm]", "Stretch [-]") == 0 &&
           cli_panel_labels(fig, p0 + 1, NULL, "Radius, prestretched state [mm]", "Nominal stress [kPa]") == 0;
  for (size_t k = k0; ok && k < np; k++) {
    const vsc_profile *pr = vsc_result_profile(res, k);
    const char *at = profile_at(pr);
    for (size_t i = 0; i < rows; i++) {
      const double *row = pr->data + i * cols;
      x[i] = 1e3 * cfg->prestretch * row[c_r];
      y1[i] = row[c_l1];
      y2[i] = row[c_l2];
    }
    char l1[64];
    char l2[64];
    snprintf(l1, sizeof l1, "radial, %s", at);
    snprintf(l2, sizeof l2, "hoop, %s", at);
    ok = cli_panel_series(fig, p0, l1, x, y1, rows, CLI_PLOT_LINE) >= 0 &&
         cli_panel_series(fig, p0, l2, x, y2, rows, CLI_PLOT_LINE) >= 0;
    for (size_t i = 0; ok && i < rows; i++) {
      const double *row = pr->data + i * cols;
      y1[i] = 1e-3 * row[c_s1];
      y2[i] = 1e-3 * row[c_s2];
    }
    ok = ok && cli_panel_series(fig, p0 + 1, l1, x, y1, rows, CLI_PLOT_LINE) >= 0 &&
         cli_panel_series(fig, p0 + 1, l2, x, y2, rows, CLI_PLOT_LINE) >= 0;
  }
  for (int q = p0; ok && q < p0 + 2; q++) {
    cli_panel_xrange(fig, q, 0.0, 1e3 * cfg->geometry.ring_radius_m);
    cli_panel_height(fig, q, 0.8);
    cli_panel_legend(fig, q, CLI_LEGEND_OUTSIDE); /* four entries: too many to fit inside */
    ok = cli_panel_vline(fig, q, 1e3 * cfg->geometry.electrode_radius_m) == 0;
  }
  free(buf);
  return ok ? 0 : -1;
}

cli_figure *cli_run_figure(const cli_run_plot *rp) {
  const vsc_result *res = rp->res;
  const int prof = vsc_result_n_profiles(res) >= 1 && vsc_result_profile_rows(res) > 0;
  cli_figure *fig = cli_figure_new(prof ? 5 : 3);
  if (fig == NULL) {
    return NULL;
  }
  /* the per-cycle panel needs two cycles to show a trend, or measured maxima to compare */
  const int maxima = vsc_result_n_cycles(res) >= 2 || (rp->measured != NULL && rp->measured->kind != VSC_FIT_HISTORY);
  int ok = strain_panel(fig, 0, rp) == 0 && voltage_panel(fig, 1, res) == 0 &&
           (maxima ? maxima_panel(fig, 2, rp) : strain_voltage_panel(fig, 2, res)) == 0;
  if (ok && prof) {
    ok = profile_panels(fig, 3, rp->cfg, res) == 0;
  }
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}
