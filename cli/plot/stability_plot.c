/* The figure of `viscodea stability` (see stability_plot.h). */
#include "plot/stability_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plot/figures.h"

/* Points of the curves in the pull-in panel, on their own grid: the
 * command's grid spans the range up to the stiffening limit and may put
 * only a few of its points on the folds. */
#define ZOOM_POINTS 400

static const char *const curve_name[2] = {"instantaneous (ξ = λp)", "relaxed (ξ = λ)"};

/* Curve m's voltage at a point. */
static double volts(const vsc_stability_point *p, int m) {
  return m == VSC_QS_INSTANTANEOUS ? p->voltage_instantaneous_V : p->voltage_relaxed_V;
}

static const vsc_stability_curve *curve(const vsc_stability *d, int m) { return vsc_stability_curve_of(d, m); }

/* The largest critical voltage and strain of the curves that fold; 0 when
 * neither does. */
static int folds(const vsc_stability *d, double *v_crit, double *strain_crit) {
  int any = 0;
  *v_crit = 0.0;
  *strain_crit = 0.0;
  for (int m = 0; m < 2; m++) {
    if (curve(d, m)->exists) {
      *v_crit = fmax(*v_crit, curve(d, m)->critical_voltage_V);
      *strain_crit = fmax(*strain_crit, curve(d, m)->critical_strain);
      any = 1;
    }
  }
  return any;
}

/* The full range's voltage axis (kV): the critical points and the peak
 * voltage in view, the steep rise towards the stiffening limit cut. */
static double full_top_kV(const vsc_stability *d, const vsc_config *cfg) {
  double v_crit, s_crit;
  double top = 0.0;
  if (folds(d, &v_crit, &s_crit)) {
    top = 1.5e-3 * fmax(v_crit, cfg->voltage.peak_V);
  } else {
    /* no fold: up to 85 % of the way to the stiffening limit */
    size_t n = 0;
    const vsc_stability_point *pts = vsc_stability_points(d, &n);
    const size_t i85 = (size_t)(0.85 * (double)(n - 1));
    const double v85 = fmax(volts(&pts[i85], 0), volts(&pts[i85], 1));
    top = 1.1e-3 * fmax(isfinite(v85) ? v85 : 0.0, cfg->voltage.peak_V);
  }
  return top > 0.0 ? top : 1.0;
}

/* Both curves (kV; NaN where a curve does not exist or runs far above the
 * window), their critical points and the peak voltage: over the whole
 * grid of d with x_hi <= 0 (--points), else on n points of stretch up to
 * the areal strain x_hi. */
static int add_curves(cli_figure *fig, int p, const vsc_stability *d, const vsc_config *cfg, double x_hi, double top_kV,
                      size_t n) {
  const double lp = vsc_stability_prestretch(d);
  const int own = x_hi > 0.0;
  const double end = vsc_stability_stretch_end(d);
  const double lam_hi = own ? fmin(lp * sqrt(1.0 + x_hi), end) : end;
  size_t n_grid = 0;
  const vsc_stability_point *pts = vsc_stability_points(d, &n_grid);
  n = own ? n : n_grid;
  double *x = malloc(n * sizeof *x);
  double *kv = malloc(n * sizeof *kv);
  int ok = x != NULL && kv != NULL;
  for (int m = 0; m < 2 && ok; m++) {
    for (size_t i = 0; i < n; i++) {
      const vsc_stability_point *pt = &pts[i < n_grid ? i : 0];
      double v = volts(pt, m);
      x[i] = pt->areal_strain;
      if (own) {
        const double lam = lp + (lam_hi - lp) * ((double)i / (double)(n - 1));
        if (vsc_equilibrium_voltage(cfg, (vsc_quasistatic)m, lam, &v, NULL) != VSC_OK) {
          v = NAN;
        }
        x[i] = (lam / lp) * (lam / lp) - 1.0;
      }
      v *= 1e-3;
      /* points far above the window would only stretch the line off it */
      kv[i] = (isfinite(v) && v <= 2.0 * top_kV) ? v : NAN;
    }
    char label[128];
    snprintf(label, sizeof label, "%s%s", curve_name[m], curve(d, m)->exists ? "" : ", no pull-in");
    ok = cli_panel_series(fig, p, label, x, kv, n, CLI_PLOT_LINE) >= 0;
  }
  for (int m = 0; m < 2 && ok; m++) {
    if (curve(d, m)->exists) {
      const double cx = curve(d, m)->critical_strain;
      const double cy = 1e-3 * curve(d, m)->critical_voltage_V;
      char label[128];
      snprintf(label, sizeof label, "pull-in, %s: %.4g kV at λ = %.4g",
               m == VSC_QS_INSTANTANEOUS ? "instantaneous" : "relaxed", cy, curve(d, m)->critical_stretch);
      ok = cli_panel_series(fig, p, label, &cx, &cy, 1, CLI_PLOT_MARKERS) >= 0;
    }
  }
  if (ok) {
    char label[64];
    snprintf(label, sizeof label, "peak voltage %.4g kV", 1e-3 * cfg->voltage.peak_V);
    ok = cli_panel_hline(fig, p, 1e-3 * cfg->voltage.peak_V, label, -1) == 0;
  }
  free(x);
  free(kv);
  return ok ? 0 : -1;
}

cli_figure *stab_plot_figure(const vsc_stability *d, const vsc_config *cfg, const char *config, const char *const *sets,
                             int n_sets) {
  size_t n_grid = 0;
  const vsc_stability_point *pts = vsc_stability_points(d, &n_grid);
  const double full_x = pts[n_grid - 1].areal_strain;
  double v_crit, s_crit;
  const int fold = folds(d, &v_crit, &s_crit);
  /* the pull-in region: twice the largest critical strain (the fold and
   * the branch beyond it), with the peak voltage's equilibrium */
  double zoom_x = full_x;
  if (fold) {
    zoom_x = fmin(full_x, 2.0 * s_crit);
  }
  /* without a stiffening limit (neo-Hookean) the grid ends at twice the
   * furthest fold anyway: one panel */
  const int limited = isfinite(curve(d, 0)->stretch_limit) || isfinite(curve(d, 1)->stretch_limit);
  const int two = fold && limited && zoom_x < 0.5 * full_x;
  cli_figure *fig = cli_figure_new(two ? 2 : 1);
  if (fig == NULL) {
    return NULL;
  }
  char first[320], title[1024];
  snprintf(first, sizeof first, "%s: quasi-static equilibrium, prestretch %.4g", cli_base_name(config),
           vsc_stability_prestretch(d));
  cli_fig_title(title, sizeof title, first, sets, n_sets);
  const char *xlabel = "Areal strain (λ/λp)² − 1 [-]";
  int ok = cli_panel_labels(fig, 0, title, xlabel, "Voltage [kV]") == 0;
  if (two) {
    const double top = 1.25e-3 * fmax(v_crit, cfg->voltage.peak_V);
    ok = ok && add_curves(fig, 0, d, cfg, zoom_x, top, n_grid > ZOOM_POINTS ? n_grid : ZOOM_POINTS) == 0;
    /* the y range from the data (0 to the highest fold), so that the
     * legend finds room above them */
    cli_panel_xrange(fig, 0, 0.0, zoom_x);
    cli_panel_height(fig, 0, 1.4);
    /* the whole range, to the stiffening limit, with the first panel's edge */
    const double full_top = full_top_kV(d, cfg);
    char t2[160];
    snprintf(t2, sizeof t2, "The whole range, to the stiffening limit (dotted: the range above)");
    ok = ok && cli_panel_labels(fig, 1, t2, xlabel, "Voltage [kV]") == 0 &&
         add_curves(fig, 1, d, cfg, 0.0, full_top, 0) == 0 && cli_panel_vline(fig, 1, zoom_x) == 0;
    cli_panel_legend(fig, 1, CLI_LEGEND_NONE); /* the same curves as above */
    cli_panel_xrange(fig, 1, 0.0, full_x);
    cli_panel_yrange(fig, 1, 0.0, full_top);
    cli_panel_height(fig, 1, 0.8);
  } else {
    const double top = full_top_kV(d, cfg);
    ok = ok && add_curves(fig, 0, d, cfg, 0.0, top, 0) == 0;
    cli_panel_xrange(fig, 0, 0.0, full_x);
    cli_panel_yrange(fig, 0, 0.0, top);
  }
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}
