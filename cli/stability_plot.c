/* The figure of `viscodea stability` (see stability_plot.h). */
#include "stability_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The y range (kV) keeps the critical points and the peak voltage in view
 * and cuts the steep rise towards the stiffening limit. */
static double y_top_kV(const stab_data *d, const vsc_config *cfg) {
  double v_crit = 0.0;
  for (int m = 0; m < 2; m++) {
    if (d->curve[m].exists) {
      v_crit = fmax(v_crit, d->curve[m].critical_V);
    }
  }
  double top = 0.0;
  if (v_crit > 0.0) {
    top = 1.5e-3 * fmax(v_crit, cfg->voltage.peak_V);
  } else {
    /* no fold: up to 85 % of the way to the stiffening limit */
    const size_t i85 = (size_t)(0.85 * (double)(d->n - 1));
    const double v85 = fmax(d->curve[0].voltage_V[i85], d->curve[1].voltage_V[i85]);
    top = 1.1e-3 * fmax(isfinite(v85) ? v85 : 0.0, cfg->voltage.peak_V);
  }
  return top > 0.0 ? top : 1.0;
}

cli_figure *stab_plot_figure(const stab_data *d, const vsc_config *cfg) {
  cli_figure *fig = cli_figure_new(1);
  double *kv = malloc(d->n * sizeof *kv);
  if (fig == NULL || kv == NULL) {
    free(kv);
    cli_figure_free(fig);
    return NULL;
  }
  char title[96];
  snprintf(title, sizeof title, "Quasi-static equilibrium, prestretch %.3g", d->prestretch);
  int ok = cli_panel_labels(fig, 0, title, "Areal strain (λ/λp)² − 1 [-]", "Voltage [kV]") == 0;
  const double top = y_top_kV(d, cfg);
  static const char *const name[2] = {"instantaneous (ξ = λp)", "relaxed (ξ = λ)"};
  int series[2] = {-1, -1};
  for (int m = 0; m < 2 && ok; m++) {
    /* points far above the window would only stretch the line off it */
    for (size_t i = 0; i < d->n; i++) {
      const double v = 1e-3 * d->curve[m].voltage_V[i];
      kv[i] = (isfinite(v) && v <= 2.0 * top) ? v : NAN;
    }
    char label[128];
    snprintf(label, sizeof label, "%s%s", name[m], d->curve[m].exists ? "" : ", no pull-in");
    series[m] = cli_panel_series(fig, 0, label, d->strain, kv, d->n, CLI_PLOT_LINE);
    ok = series[m] >= 0;
  }
  for (int m = 0; m < 2 && ok; m++) {
    if (d->curve[m].exists) {
      const double x = d->curve[m].critical_strain;
      const double y = 1e-3 * d->curve[m].critical_V;
      char label[96];
      snprintf(label, sizeof label, "pull-in at %.0f V (%s)", d->curve[m].critical_V,
               m == VSC_QS_INSTANTANEOUS ? "instantaneous" : "relaxed");
      ok = cli_panel_series(fig, 0, label, &x, &y, 1, CLI_PLOT_MARKERS) >= 0;
    }
  }
  if (ok) {
    char label[64];
    snprintf(label, sizeof label, "peak voltage %.0f V", cfg->voltage.peak_V);
    ok = cli_panel_hline(fig, 0, 1e-3 * cfg->voltage.peak_V, label, -1) == 0;
  }
  free(kv);
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  cli_panel_xrange(fig, 0, 0.0, d->strain[d->n - 1]);
  cli_panel_yrange(fig, 0, 0.0, top);
  return fig;
}
