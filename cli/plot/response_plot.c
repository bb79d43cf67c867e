/* The figure of `viscodea response` (response_plot.h).
 *
 * The plot helper draws linear axes; a logarithmic one is drawn as
 * log10 of the value on a linear axis whose ticks, one per decade, are
 * labelled with the decade's value (cli_panel_axis_names). */
#include "plot/response_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plot/figures.h"

/* at most this many decades on a logarithmic axis */
#define MAX_DECADES 40

/* "1e-3", "0.01", "1", "100", "1e4": the label of decade k */
static void decade_label(int k, char *buf, size_t n) {
  if (k >= -2 && k <= 3) {
    snprintf(buf, n, "%g", pow(10.0, k));
  } else {
    snprintf(buf, n, "1e%d", k);
  }
}

/* A logarithmic axis over [lo, hi] (> 0): the decades k0 .. k0 + count - 1
 * as categories 0 .. count - 1, so that a value v is drawn at
 * log10(v) - k0. */
typedef struct log_axis {
  int k0, count;
  char labels[MAX_DECADES][16];
  const char *names[MAX_DECADES];
} log_axis;

static int log_axis_of(double lo, double hi, log_axis *ax) {
  if (!(lo > 0.0) || !(hi >= lo) || !isfinite(hi)) {
    return -1;
  }
  ax->k0 = (int)floor(log10(lo) + 1e-9);
  const int k1 = (int)ceil(log10(hi) - 1e-9);
  ax->count = k1 - ax->k0 + 1;
  if (ax->count < 2) {
    ax->count = 2;
  }
  if (ax->count > MAX_DECADES) {
    return -1;
  }
  for (int i = 0; i < ax->count; i++) {
    decade_label(ax->k0 + i, ax->labels[i], sizeof ax->labels[i]);
    ax->names[i] = ax->labels[i];
  }
  return 0;
}

static double on_axis(const log_axis *ax, double v) { return v > 0.0 ? log10(v) - ax->k0 : NAN; }

/* The range of the positive finite values of v[0 .. n). */
static int positive_range(const double *v, size_t n, double *lo, double *hi) {
  *lo = INFINITY;
  *hi = 0.0;
  for (size_t i = 0; i < n; i++) {
    if (isfinite(v[i]) && v[i] > 0.0) {
      *lo = fmin(*lo, v[i]);
      *hi = fmax(*hi, v[i]);
    }
  }
  return *hi > 0.0 ? 0 : -1;
}

/* One panel of y against the frequency; log_y: y on a logarithmic axis
 * (when its positive values span at least one decade). The points that are
 * not ok are crossed on the bottom edge. */
static int add_panel(cli_figure *fig, int p, const log_axis *fx, const vsc_response_point *pts, size_t n,
                     const double *y, int log_y, double f0) {
  double *x = calloc(n, sizeof *x);
  double *yy = calloc(n, sizeof *yy);
  double *bad_x = calloc(n, sizeof *bad_x);
  double *bad_y = calloc(n, sizeof *bad_y);
  int ok = x && yy && bad_x && bad_y;
  size_t n_bad = 0;
  log_axis fy;
  double lo = 0.0;
  double hi = 0.0;
  const int use_log = ok && log_y && positive_range(y, n, &lo, &hi) == 0 && hi >= 10.0 * lo &&
                      log_axis_of(lo, hi, &fy) == 0;
  for (size_t i = 0; ok && i < n; i++) {
    x[i] = on_axis(fx, pts[i].frequency_Hz);
    yy[i] = use_log ? on_axis(&fy, y[i]) : y[i];
    if (pts[i].status != VSC_RESPONSE_OK) {
      bad_x[n_bad] = x[i];
      bad_y[n_bad++] = NAN;
    }
  }
  ok = ok && cli_panel_series(fig, p, NULL, x, yy, n, CLI_PLOT_LINE | CLI_PLOT_MARKERS) >= 0;
  if (ok && n_bad > 0) {
    ok = cli_panel_marks(fig, p, "not ok (see the table)", bad_x, bad_y, n_bad, CLI_MARK_CROSS, -1) == 0;
  }
  ok = ok && cli_panel_axis_names(fig, p, 'x', fx->names, (size_t)fx->count) == 0;
  cli_panel_xrange(fig, p, -0.05, fx->count - 1 + 0.05);
  if (ok && use_log) {
    ok = cli_panel_axis_names(fig, p, 'y', fy.names, (size_t)fy.count) == 0;
    cli_panel_yrange(fig, p, -0.05, fy.count - 1 + 0.05);
  }
  if (ok && isfinite(f0)) {
    ok = cli_panel_vline(fig, p, on_axis(fx, f0)) == 0;
  }
  free(x);
  free(yy);
  free(bad_x);
  free(bad_y);
  return ok ? 0 : -1;
}

cli_figure *resp_plot_figure(const vsc_response_point *pts, size_t n, double f0_Hz, const char *config,
                             const char *const *sets, int n_sets) {
  double flo = INFINITY;
  double fhi = 0.0;
  for (size_t i = 0; i < n; i++) {
    flo = fmin(flo, pts[i].frequency_Hz);
    fhi = fmax(fhi, pts[i].frequency_Hz);
  }
  if (isfinite(f0_Hz)) {
    flo = fmin(flo, f0_Hz);
    fhi = fmax(fhi, f0_Hz);
  }
  log_axis fx;
  if (n == 0 || log_axis_of(flo, fhi, &fx) != 0) {
    return NULL;
  }
  double *amp = malloc((n ? n : 1) * sizeof *amp);
  double *phase = malloc((n ? n : 1) * sizeof *phase);
  double *heat = malloc((n ? n : 1) * sizeof *heat);
  cli_figure *fig = cli_figure_new(3);
  int ok = amp && phase && heat && fig;
  for (size_t i = 0; ok && i < n; i++) {
    amp[i] = pts[i].h1_amplitude;
    phase[i] = pts[i].h1_phase_deg;
    heat[i] = pts[i].heat_per_cycle_J_per_m3;
  }
  char first[320];
  char title[1024];
  if (isfinite(f0_Hz)) {
    snprintf(first, sizeof first, "%s: frequency response (dotted: f0 = %.4g Hz)", cli_base_name(config), f0_Hz);
  } else {
    snprintf(first, sizeof first, "%s: frequency response (quasi-static: no inertia)", cli_base_name(config));
  }
  cli_fig_title(title, sizeof title, first, sets, n_sets);
  const char *xl = "Frequency [Hz]";
  ok = ok && cli_panel_labels(fig, 0, title, xl, "Strain, 1st harmonic [-]") == 0 &&
       add_panel(fig, 0, &fx, pts, n, amp, 1, f0_Hz) == 0;
  ok = ok && cli_panel_labels(fig, 1, NULL, xl, "1st harmonic, phase [deg]") == 0 &&
       add_panel(fig, 1, &fx, pts, n, phase, 0, f0_Hz) == 0;
  ok = ok && cli_panel_labels(fig, 2, NULL, xl, "Heat per cycle [J/m³]") == 0 &&
       add_panel(fig, 2, &fx, pts, n, heat, 1, f0_Hz) == 0;
  if (ok) {
    cli_panel_yrange(fig, 1, -185.0, 185.0);
  }
  free(amp);
  free(phase);
  free(heat);
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}
