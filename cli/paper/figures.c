/* The figures of `viscodea paper` (paper.h), drawn with the plot helper
 * (plot/plot.h), and the CSVs of their data, whose columns are the result
 * schema's (time_s, voltage_V, areal_strain of the history; max_strain,
 * residual_strain of a cycle; the summary's steady_max_strain,
 * steady_residual_strain). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "paper/paper.h"
#include "plot/figures.h"

const paper_figure paper_figures[PAPER_N_FIGURES] = {
    {"fig2a", "Fig. 2(a): hydrogel electrodes, 4 kV, 250 V/s",
     "areal strain against voltage in cycles 1, 2 and 30 (hydrogel, 4 kV, 250 V/s)", FIG_STRAIN_VOLTAGE,
     {"hydrogel-4kV-250", NULL}, {1, 2, 30, 0}},
    {"fig2b", "Fig. 2(b): hydrogel electrodes, 4 kV, 250 V/s",
     "areal strain against time over the 30 cycles (hydrogel, 4 kV, 250 V/s)", FIG_STRAIN_TIME,
     {"hydrogel-4kV-250", NULL}, {0}},
    {"fig3a", "Fig. 3(a): maximum strain per cycle, 250 V/s",
     "per-cycle maximum strain: hydrogel 4 kV, carbon grease 3.5 kV and 4 kV, all at 250 V/s; dashed: the "
     "periodic steady state; bracket left of cycle 1: the shift",
     FIG_MAXIMA, {"hydrogel-4kV-250", "carbon-grease-3.5kV-250", "carbon-grease-4kV-250", NULL}, {0}},
    {"fig3b", "Fig. 3(b): carbon grease, 4 kV",
     "per-cycle maximum strain at 250, 500 and 1000 V/s (carbon grease, 4 kV); dashed: the steady state; "
     "bracket left of cycle 1: the shift, from the first-cycle maximum to the steady state",
     FIG_MAXIMA, {"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000", NULL}, {0}},
    {"fig3c", "Fig. 3(c): hydrogel electrodes, 4 kV",
     "per-cycle maximum strain at 250, 500 and 1000 V/s (hydrogel, 4 kV); dashed: the steady state; bracket "
     "left of cycle 1: the shift, from the first-cycle maximum to the steady state",
     FIG_MAXIMA, {"hydrogel-4kV-250", "hydrogel-4kV-500", "hydrogel-4kV-1000", NULL}, {0}},
    {"fig4", "Homogeneous against circular, 4 kV, 250 V/s",
     "per-cycle maximum strain of the homogeneous model and of the circular boundary-value problem (electrode "
     "10 mm, ring 30 mm, assumed), carbon grease and hydrogel, 4 kV, 250 V/s; dashed: the steady state",
     FIG_MAXIMA,
     {"carbon-grease-4kV-250", "circular-carbon-grease-4kV-250", "hydrogel-4kV-250", "circular-hydrogel-4kV-250"},
     {0}},
};

/* The legend label of case c in figure f: only what varies between the
 * figure's cases (electrode, peak, ramp), so the legend stays short. */
static void series_label(const paper_figure *f, const paper_case *c, char *out, size_t n) {
  int vary_e = 0, vary_v = 0, vary_r = 0, vary_s = 0;
  const paper_case *c0 = paper_find_case(f->case_ids[0], NULL);
  for (int k = 1; k < FIG_MAX_CASES && f->case_ids[k]; k++) {
    const paper_case *ck = paper_find_case(f->case_ids[k], NULL);
    vary_e |= strcmp(ck->electrode, c0->electrode) != 0;
    vary_v |= ck->peak_V != c0->peak_V;
    vary_r |= ck->ramp_V_per_s != c0->ramp_V_per_s;
    vary_s |= ck->adjust != c0->adjust;
  }
  out[0] = '\0';
  size_t used = 0;
  if (vary_e) {
    used += (size_t)snprintf(out + used, n - used, "%s", c->electrode);
  }
  if (vary_s && used < n) {
    used += (size_t)snprintf(out + used, n - used, "%s%s", used ? ", " : "",
                             c->adjust == NULL ? "homogeneous" : "circular");
  }
  if (vary_v && used < n) {
    used += (size_t)snprintf(out + used, n - used, "%s%g kV", used ? ", " : "", c->peak_V / 1000.0);
  }
  if ((vary_r || used == 0) && used < n) {
    snprintf(out + used, n - used, "%s%g V/s", used ? ", " : "", c->ramp_V_per_s);
  }
}

/* The figure's title: the seed's figure and case, then what viscodea ran
 * for it: the model (homogeneous membrane, or the circular actuator with
 * its assumed geometry) and the prestretch, which the seed does not give. */
static void figure_title(const paper *p, const paper_figure *f, char *out, size_t n) {
  int homogeneous = 0;
  const vsc_config *circ = NULL; /* a circular case's */
  double lp = NAN;
  for (int k = 0; k < FIG_MAX_CASES && f->case_ids[k]; k++) {
    int i = 0;
    paper_find_case(f->case_ids[k], &i);
    const vsc_config *cfg = &p->run[i].cfg;
    lp = cfg->prestretch;
    if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
      circ = cfg;
    } else {
      homogeneous = 1;
    }
  }
  if (circ != NULL) {
    snprintf(out, n, "%s\nviscodea: %s (%g mm electrode, %g mm ring); assumed: prestretch %g, geometry", f->title,
             homogeneous ? "homogeneous and circular" : "circular actuator", 1e3 * circ->geometry.electrode_radius_m,
             1e3 * circ->geometry.ring_radius_m, lp);
  } else {
    snprintf(out, n, "%s\nviscodea: homogeneous membrane; prestretch %g (assumed: the seed gives none)", f->title, lp);
  }
}

cli_figure *paper_build_figure(const paper *p, const paper_figure *f) {
  cli_figure *fig = cli_figure_new(1);
  if (fig == NULL) {
    return NULL;
  }
  int ok = 1;
  const paper_case *c0 = paper_find_case(f->case_ids[0], NULL);
  const vsc_result *r0 = paper_history_of(p, f->case_ids[0]);
  const double period = vsc_config_period_s(&p->run[c0 - paper_cases].cfg);
  char title[512];
  figure_title(p, f, title, sizeof title);
  switch (f->kind) {
  case FIG_STRAIN_VOLTAGE:
    ok = cli_panel_labels(fig, 0, title, "Voltage [V]", "Areal strain [-]") == 0;
    for (int k = 0; ok && k < 4 && f->cycles[k]; k++) {
      char label[32];
      snprintf(label, sizeof label, "cycle %d", f->cycles[k]);
      ok = cli_fig_strain_voltage(fig, 0, r0, period, f->cycles[k], label, CLI_PLOT_LINE | CLI_PLOT_MARKERS) >= 0;
    }
    cli_panel_legend(fig, 0, CLI_LEGEND_TOP_LEFT);
    break;
  case FIG_STRAIN_TIME:
    ok = cli_panel_labels(fig, 0, title, "Time [s]", "Areal strain [-]") == 0 &&
         cli_fig_strain_history(fig, 0, r0, "simulation", CLI_PLOT_LINE) >= 0;
    cli_panel_legend(fig, 0, CLI_LEGEND_NONE);
    break;
  case FIG_MAXIMA: {
    ok = cli_panel_labels(fig, 0, title, "Cycle number [-]", "Maximum areal strain [-]") == 0;
    cli_panel_xinteger(fig, 0);
    for (int k = 0; ok && k < FIG_MAX_CASES && f->case_ids[k]; k++) {
      const paper_case *c = paper_find_case(f->case_ids[k], NULL);
      const vsc_result *r = paper_history_of(p, c->id);
      char what[80], label[128];
      series_label(f, c, what, sizeof what);
      snprintf(label, sizeof label, "%s: shift %.3f", what, vsc_result_shift(r));
      const int si = cli_fig_maxima(fig, 0, r, label, 1, NULL);
      ok = si >= 0;
      /* the shift, drawn as a bracket left of cycle 1: first max to steady */
      ok = ok && cli_panel_bracket(fig, 0, 0.3 + 0.25 * k, vsc_result_first_max_strain(r), paper_steady_max(r), si) == 0;
      cli_panel_xrange(fig, 0, 0.0, vsc_result_n_cycles(r) + 1.0);
    }
    /* one legend entry for the dashed steady-state lines */
    ok = ok && cli_panel_hline(fig, 0, NAN, "periodic steady state", -1) == 0;
    break;
  }
  }
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}

/* The CSV column of the schema's field name in group. */
static const char *col(int group, const char *name) {
  const vsc_field_desc *f = vsc_schema_field(group, vsc_schema_find(group, name));
  return f ? f->column : "?";
}

/* The value of field name of a record of group, "%.17g". */
static void put(FILE *fp, int group, const char *name, const void *record) {
  fprintf(fp, ",%.17g", vsc_schema_number(vsc_schema_field(group, vsc_schema_find(group, name)), record));
}

int paper_write_figure_csv(FILE *fp, const void *ctx) {
  const fig_csv *fc = ctx;
  const paper_figure *f = fc->f;
  const paper *p = fc->p;
  const vsc_result *r0 = paper_history_of(p, f->case_ids[0]);
  const double *d = vsc_result_history_data(r0);
  const size_t cols = vsc_result_history_cols(r0);
  const size_t tcol = cli_history_col(r0, "time"), vcol = cli_history_col(r0, "voltage"),
               ecol = cli_history_col(r0, "areal_strain");
  const int h = VSC_GROUP_HISTORY;
  switch (f->kind) {
  case FIG_STRAIN_VOLTAGE: {
    int i0 = 0;
    paper_find_case(f->case_ids[0], &i0);
    const double period = vsc_config_period_s(&p->run[i0].cfg);
    fprintf(fp, "case,%s,%s,%s,%s\n", col(VSC_GROUP_CYCLE, "cycle"), col(h, "time"), col(h, "voltage"),
            col(h, "areal_strain"));
    for (int k = 0; k < 4 && f->cycles[k]; k++) {
      size_t a, b;
      if (cli_history_cycle_rows(r0, period, f->cycles[k], &a, &b) != 0) {
        return -1;
      }
      for (size_t i = a; i <= b; i++) {
        fprintf(fp, "%s,%d,%.17g,%.17g,%.17g\n", f->case_ids[0], f->cycles[k], d[i * cols + tcol],
                d[i * cols + vcol], d[i * cols + ecol]);
      }
    }
    break;
  }
  case FIG_STRAIN_TIME:
    fprintf(fp, "case,%s,%s,%s\n", col(h, "time"), col(h, "voltage"), col(h, "areal_strain"));
    for (size_t i = 0; i < vsc_result_history_rows(r0); i++) {
      fprintf(fp, "%s,%.17g,%.17g,%.17g\n", f->case_ids[0], d[i * cols + tcol], d[i * cols + vcol],
              d[i * cols + ecol]);
    }
    break;
  case FIG_MAXIMA:
    /* the case (its electrode, peak and ramp), then each cycle's and the
     * run's fields by their schema names */
    fprintf(fp, "case,electrode,peak_V,ramp_V_per_s,%s,%s,%s,%s,%s\n", col(VSC_GROUP_CYCLE, "cycle"),
            col(VSC_GROUP_CYCLE, "max_strain"), col(VSC_GROUP_CYCLE, "residual_strain"),
            col(VSC_GROUP_SUMMARY, "steady_max_strain"), col(VSC_GROUP_SUMMARY, "steady_residual_strain"));
    for (int k = 0; k < FIG_MAX_CASES && f->case_ids[k]; k++) {
      const paper_case *c = paper_find_case(f->case_ids[k], NULL);
      const vsc_result *r = paper_history_of(p, c->id);
      vsc_summary sum;
      vsc_result_summary(r, &sum);
      for (int i = 0; i < vsc_result_n_cycles(r); i++) {
        const vsc_cycle *cy = vsc_result_cycle(r, i);
        fprintf(fp, "%s,%s,%.17g,%.17g,%d", c->id, c->electrode, c->peak_V, c->ramp_V_per_s, cy->cycle);
        put(fp, VSC_GROUP_CYCLE, "max_strain", cy);
        put(fp, VSC_GROUP_CYCLE, "residual_strain", cy);
        put(fp, VSC_GROUP_SUMMARY, "steady_max_strain", &sum);
        put(fp, VSC_GROUP_SUMMARY, "steady_residual_strain", &sum);
        fputc('\n', fp);
      }
    }
    break;
  }
  return ferror(fp) ? -1 : 0;
}
