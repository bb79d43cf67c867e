/* The figures of `viscodea paper` (paper.h), drawn with the plot helper
 * (plot/plot.h) from the library's study (vsc_paper_*): the series of each
 * are those of its CSV (vsc_paper_figure_csv()). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "paper/paper.h"
#include "plot/figures.h"

/* The case named id. */
static const vsc_paper_case *case_of(const char *id) { return vsc_paper_case_info(vsc_paper_case_find(id)); }

/* The figure's title: the seed's figure and case, then what viscodea ran
 * for it: the model (homogeneous membrane, or the circular actuator with
 * its assumed geometry) and the prestretch, which the seed does not give. */
static void figure_title(const vsc_paper *p, const vsc_paper_figure *f, char *out, size_t n) {
  int homogeneous = 0;
  const vsc_config *circ = NULL; /* a circular case's */
  double lp = NAN;
  for (int k = 0; k < VSC_PAPER_FIG_MAX_CASES && f->case_ids[k]; k++) {
    const vsc_config *cfg = vsc_paper_case_config(p, vsc_paper_case_find(f->case_ids[k]));
    lp = cfg->prestretch;
    if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
      circ = cfg;
    } else {
      homogeneous = 1;
    }
  }
  if (circ != NULL) {
    snprintf(out, n, "%s\nviscodea: %s, %g mm electrode, %g mm ring, prestretch %g (all assumed)", f->title,
             homogeneous ? "homogeneous and circular" : "circular actuator", 1e3 * circ->geometry.electrode_radius_m,
             1e3 * circ->geometry.ring_radius_m, lp);
  } else {
    snprintf(out, n, "%s\nviscodea: homogeneous membrane; prestretch %g (assumed: the seed gives none)", f->title, lp);
  }
}

/* The steady maximum strain; NaN without a steady state. */
static double steady_max(const vsc_result *r) {
  const vsc_steady *st = vsc_result_steady(r);
  return st->found ? st->max_strain : NAN;
}

/* fig5: the 30-cycle shift of each series against the ramp rate. */
static cli_figure *build_shifts(const vsc_paper *p, const vsc_paper_figure *f) {
  cli_figure *fig = cli_figure_new(1);
  if (fig == NULL) {
    return NULL;
  }
  char title[256];
  snprintf(title, sizeof title, "%s\nviscodea: homogeneous membrane, 30 cycles; nothing fitted", f->title);
  int ok = cli_panel_labels(fig, 0, title, "Ramp rate [V/s]", "Cycle-30 max - first max [-]") == 0;
  for (int k = 0; ok && k < vsc_paper_n_shift_series(); k++) {
    char id[96], label[96];
    double s30[3], shift[3];
    ok = vsc_paper_shift_series(p, k, id, label, sizeof label, s30, shift) == VSC_OK &&
         cli_panel_series(fig, 0, label, vsc_paper_ramps(), s30, 3,
                          k == 0 ? CLI_PLOT_MARKERS : CLI_PLOT_LINE | CLI_PLOT_MARKERS) >= 0;
  }
  cli_panel_xrange(fig, 0, 0.0, 1100.0);
  cli_panel_legend(fig, 0, CLI_LEGEND_AUTO);
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}

cli_figure *paper_build_figure(const vsc_paper *p, int fi) {
  const vsc_paper_figure *f = vsc_paper_figure_info(fi);
  if (f->kind == VSC_PAPER_FIG_SHIFTS) {
    return build_shifts(p, f);
  }
  cli_figure *fig = cli_figure_new(1);
  if (fig == NULL) {
    return NULL;
  }
  int ok = 1;
  const int i0 = vsc_paper_case_find(f->case_ids[0]);
  const vsc_result *r0 = vsc_paper_case_history(p, i0);
  const double period = vsc_config_period_s(vsc_paper_case_config(p, i0));
  char title[512];
  figure_title(p, f, title, sizeof title);
  switch (f->kind) {
  case VSC_PAPER_FIG_STRAIN_VOLTAGE:
    ok = cli_panel_labels(fig, 0, title, "Voltage [V]", "Areal strain [-]") == 0;
    for (int k = 0; ok && k < 4 && f->cycles[k]; k++) {
      char label[32];
      snprintf(label, sizeof label, "cycle %d", f->cycles[k]);
      ok = cli_fig_strain_voltage(fig, 0, r0, period, f->cycles[k], label, CLI_PLOT_LINE | CLI_PLOT_MARKERS) >= 0;
    }
    cli_panel_legend(fig, 0, CLI_LEGEND_TOP_LEFT);
    break;
  case VSC_PAPER_FIG_STRAIN_TIME:
    ok = cli_panel_labels(fig, 0, title, "Time [s]", "Areal strain [-]") == 0 &&
         cli_fig_strain_history(fig, 0, r0, "simulation", CLI_PLOT_LINE) >= 0;
    cli_panel_legend(fig, 0, CLI_LEGEND_NONE);
    break;
  case VSC_PAPER_FIG_MAXIMA: {
    ok = cli_panel_labels(fig, 0, title, "Cycle number [-]", "Maximum areal strain [-]") == 0;
    cli_panel_xinteger(fig, 0);
    for (int k = 0; ok && k < VSC_PAPER_FIG_MAX_CASES && f->case_ids[k]; k++) {
      const vsc_paper_case *c = case_of(f->case_ids[k]);
      const vsc_result *r = vsc_paper_case_history(p, vsc_paper_case_find(c->id));
      char what[80], label[128];
      vsc_paper_case_label(fi, c->id, what, sizeof what);
      snprintf(label, sizeof label, "%s: shift %.3f", what, vsc_result_shift(r));
      const int si = cli_fig_maxima(fig, 0, r, label, 1, NULL);
      ok = si >= 0;
      /* the shift, drawn as a bracket left of cycle 1: first max to steady */
      ok = ok && cli_panel_bracket(fig, 0, 0.3 + 0.25 * k, vsc_result_first_max_strain(r), steady_max(r), si) == 0;
      cli_panel_xrange(fig, 0, 0.0, vsc_result_n_cycles(r) + 1.0);
    }
    /* one legend entry for the dashed steady-state lines */
    ok = ok && cli_panel_hline(fig, 0, NAN, "periodic steady state", -1) == 0;
    break;
  }
  default: /* VSC_PAPER_FIG_SHIFTS: build_shifts() */
    break;
  }
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}
