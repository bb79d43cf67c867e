/* The figures of the study (paper.h): their table, the CSVs of their
 * data, whose columns are the result schema's (time_s, voltage_V,
 * areal_strain of the history; max_strain, residual_strain of a cycle; the
 * summary's steady_max_strain, steady_residual_strain), and fig5's series.
 * Drawing them is the caller's. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paper.h"

const vsc_paper_figure paper_figures[PAPER_N_FIGURES] = {
    {"fig2a",
     "Fig. 2(a): hydrogel electrodes, 4 kV, 250 V/s",
     "areal strain against voltage in cycles 1, 2 and 30 (hydrogel, 4 kV, 250 V/s)",
     VSC_PAPER_FIG_STRAIN_VOLTAGE,
     {"hydrogel-4kV-250", NULL},
     {1, 2, 30, 0}},
    {"fig2b",
     "Fig. 2(b): hydrogel electrodes, 4 kV, 250 V/s",
     "areal strain against time over the 30 cycles (hydrogel, 4 kV, 250 V/s)",
     VSC_PAPER_FIG_STRAIN_TIME,
     {"hydrogel-4kV-250", NULL},
     {0}},
    {"fig3a",
     "Fig. 3(a): maximum strain per cycle, 250 V/s",
     "per-cycle maximum strain: hydrogel 4 kV, carbon grease 3.5 kV and 4 kV, all at 250 V/s; dashed: the "
     "periodic steady state; bracket left of cycle 1: the shift",
     VSC_PAPER_FIG_MAXIMA,
     {"hydrogel-4kV-250", "carbon-grease-3.5kV-250", "carbon-grease-4kV-250", NULL},
     {0}},
    {"fig3b",
     "Fig. 3(b): carbon grease, 4 kV",
     "per-cycle maximum strain at 250, 500 and 1000 V/s (carbon grease, 4 kV); dashed: the steady state; "
     "bracket left of cycle 1: the shift, from the first-cycle maximum to the steady state",
     VSC_PAPER_FIG_MAXIMA,
     {"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000", NULL},
     {0}},
    {"fig3c",
     "Fig. 3(c): hydrogel electrodes, 4 kV",
     "per-cycle maximum strain at 250, 500 and 1000 V/s (hydrogel, 4 kV); dashed: the steady state; bracket "
     "left of cycle 1: the shift, from the first-cycle maximum to the steady state",
     VSC_PAPER_FIG_MAXIMA,
     {"hydrogel-4kV-250", "hydrogel-4kV-500", "hydrogel-4kV-1000", NULL},
     {0}},
    {"fig4",
     "Homogeneous against circular, 4 kV, 250 V/s",
     "per-cycle maximum strain of the homogeneous model and of the circular boundary-value problem (electrode "
     "10 mm, ring 30 mm, assumed), carbon grease and hydrogel, 4 kV, 250 V/s; dashed: the steady state",
     VSC_PAPER_FIG_MAXIMA,
     {"carbon-grease-4kV-250", "circular-carbon-grease-4kV-250", "hydrogel-4kV-250", "circular-hydrogel-4kV-250"},
     {0}},
    {"fig5",
     "Carbon grease, 4 kV: the 30-cycle shift against the ramp rate",
     "cycle-30 max minus first max against the ramp rate (carbon grease, 4 kV): measured (the seed), the seed's "
     "model, Wang et al.'s three-branch VHB model at its prestretch 4 and at the seed's 3, the seed's with a slow "
     "finite-linear branch",
     VSC_PAPER_FIG_SHIFTS,
     {NULL},
     {0}},
};

int vsc_paper_n_figures(void) { return PAPER_N_FIGURES; }

const vsc_paper_figure *vsc_paper_figure_info(int i) {
  return (i >= 0 && i < PAPER_N_FIGURES) ? &paper_figures[i] : NULL;
}

int vsc_result_history_cycle_rows(const vsc_result *res, double period_s, int c, size_t *first, size_t *last) {
  const size_t rows = vsc_result_history_rows(res);
  const size_t cols = vsc_result_history_cols(res);
  const vsc_field_desc *tf = vsc_schema_field(VSC_GROUP_HISTORY, vsc_schema_find(VSC_GROUP_HISTORY, "time"));
  const size_t tcol = vsc_result_history_column(res, tf ? tf->column : NULL);
  if (rows == 0 || tcol >= cols) {
    return -1;
  }
  const double *d = vsc_result_history_data(res) + tcol;
  /* the sample at a cycle boundary belongs to both cycles: a relative
   * slack absorbs the rounding of the boundary times */
  const double slack = 1e-9 * period_s;
  const double t0 = (c - 1) * period_s - slack, t1 = c * period_s + slack;
  size_t i = 0;
  while (i < rows && d[i * cols] < t0) {
    i++;
  }
  size_t j = i;
  while (j < rows && d[j * cols] <= t1) {
    j++;
  }
  if (j <= i + 1 || d[(j - 1) * cols] < c * period_s - slack) {
    return -1;
  }
  *first = i;
  *last = j - 1;
  return 0;
}

/* fig5's series: the measured shifts, the seed's model, Wang et al.'s at
 * each prestretch, the seed's with each slow branch. */
#define SHIFT_SERIES (2 + PAPER_N_PUB_LP + PAPER_N_SLOW)

int vsc_paper_n_shift_series(void) { return SHIFT_SERIES; }

/* The case named id. */
static const vsc_paper_case *case_of(const char *id) { return vsc_paper_case_info(vsc_paper_case_find(id)); }

int vsc_paper_case_label(int i, const char *case_id, char *out, size_t n) {
  const vsc_paper_figure *f = vsc_paper_figure_info(i);
  const vsc_paper_case *c = case_id ? case_of(case_id) : NULL;
  if (out == NULL || n == 0 || f == NULL || c == NULL || f->case_ids[0] == NULL) {
    if (out != NULL && n > 0) {
      out[0] = '\0';
    }
    return VSC_ERANGE;
  }
  /* only what varies between the figure's cases (electrode, shape, peak,
   * ramp), so that the legend stays short */
  int vary_e = 0, vary_v = 0, vary_r = 0, vary_s = 0;
  const vsc_paper_case *c0 = case_of(f->case_ids[0]);
  for (int k = 1; k < VSC_PAPER_FIG_MAX_CASES && f->case_ids[k]; k++) {
    const vsc_paper_case *ck = case_of(f->case_ids[k]);
    vary_e |= strcmp(ck->electrode, c0->electrode) != 0;
    vary_v |= ck->peak_V != c0->peak_V;
    vary_r |= ck->ramp_V_per_s != c0->ramp_V_per_s;
    vary_s |= ck->circular != c0->circular;
  }
  out[0] = '\0';
  size_t used = 0;
  if (vary_e) {
    used += (size_t)snprintf(out + used, n - used, "%s", c->electrode);
  }
  if (vary_s && used < n) {
    used += (size_t)snprintf(out + used, n - used, "%s%s", used ? ", " : "", c->circular ? "circular" : "homogeneous");
  }
  if (vary_v && used < n) {
    used += (size_t)snprintf(out + used, n - used, "%s%g kV", used ? ", " : "", c->peak_V / 1000.0);
  }
  if ((vary_r || used == 0) && used < n) {
    snprintf(out + used, n - used, "%s%g V/s", used ? ", " : "", c->ramp_V_per_s);
  }
  return VSC_OK;
}

int vsc_paper_shift_series(const vsc_paper *p, int k, char *id, char *label, size_t n, double s30[3], double shift[3]) {
  static const char *const seed_ids[3] = {"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000"};
  if (p == NULL || k < 0 || k >= SHIFT_SERIES) {
    return VSC_ERANGE;
  }
  if (k == 0) {
    snprintf(id, n, "measured");
    snprintf(label, n, "measured (the seed)");
    for (int r = 0; r < 3; r++) {
      s30[r] = paper_seed_cg_shift[r];
      shift[r] = NAN;
    }
  } else if (k == 1) {
    snprintf(id, n, "seed");
    snprintf(label, n, "the seed's model");
    for (int r = 0; r < 3; r++) {
      const vsc_result *res = paper_result_of(p, seed_ids[r]);
      s30[r] = vsc_result_last_max_strain(res) - vsc_result_first_max_strain(res);
      shift[r] = vsc_result_shift(res);
    }
  } else if (k < 2 + PAPER_N_PUB_LP) {
    snprintf(id, n, "wang2016-prestretch-%g", paper_pub_prestretch[k - 2]);
    snprintf(label, n, "Wang et al. 2016, prestretch %g", paper_pub_prestretch[k - 2]);
    paper_row_shifts(p->pub[k - 2][0], s30, shift);
  } else {
    const int i = k - 2 - PAPER_N_PUB_LP;
    snprintf(id, n, "seed-slow-%g", paper_slow_tau_s[i]);
    snprintf(label, n, "the seed's + slow branch (%g kPa, %g s)", PAPER_SLOW_MU_PA / 1e3, paper_slow_tau_s[i]);
    paper_row_shifts(p->slow[i], s30, shift);
  }
  return VSC_OK;
}

/* A CSV field: the number, or nothing when it is not finite. */
static void put_number(paper_text *t, double v) {
  if (isfinite(v)) {
    paper_printf(t, ",%.17g", v);
  } else {
    paper_putc(t, ',');
  }
}

static void shifts_csv(paper_text *t, const vsc_paper *p) {
  paper_puts(t, "series,ramp_V_per_s,cycle30_shift,shift\n");
  for (int k = 0; k < SHIFT_SERIES; k++) {
    char id[96], label[96];
    double s30[3], shift[3];
    vsc_paper_shift_series(p, k, id, label, sizeof label, s30, shift);
    for (int r = 0; r < 3; r++) {
      paper_printf(t, "%s,%.17g", id, paper_ramps_V_per_s[r]);
      put_number(t, s30[r]);
      put_number(t, shift[r]);
      paper_putc(t, '\n');
    }
  }
}

/* The CSV column of the schema's field name in group. */
static const char *col(int group, const char *name) {
  const vsc_field_desc *f = vsc_schema_field(group, vsc_schema_find(group, name));
  return f ? f->column : "?";
}

/* The history column of res named by the schema's field name. */
static size_t history_col(const vsc_result *res, const char *name) {
  return vsc_result_history_column(res, col(VSC_GROUP_HISTORY, name));
}

/* The value of field name of a record of group, "%.17g". */
static void put(paper_text *t, int group, const char *name, const void *record) {
  paper_printf(t, ",%.17g", vsc_schema_number(vsc_schema_field(group, vsc_schema_find(group, name)), record));
}

int vsc_paper_figure_csv(const vsc_paper *p, int fi, char **out, vsc_error *err) {
  if (out != NULL) {
    *out = NULL;
  }
  if (p == NULL || out == NULL || fi < 0 || fi >= PAPER_N_FIGURES) {
    return vsc_error_set(err, VSC_ERANGE, "", "paper: no figure %d", fi);
  }
  const vsc_paper_figure *f = &paper_figures[fi];
  paper_text t = {0};
  const int h = VSC_GROUP_HISTORY;
  if (f->kind == VSC_PAPER_FIG_SHIFTS) {
    shifts_csv(&t, p);
    return paper_text_finish(&t, out, err);
  }
  int i0 = 0;
  paper_find_case(f->case_ids[0], &i0);
  const vsc_result *r0 = p->run[i0].hist;
  const double *d = vsc_result_history_data(r0);
  const size_t cols = vsc_result_history_cols(r0);
  const size_t tcol = history_col(r0, "time"), vcol = history_col(r0, "voltage"),
               ecol = history_col(r0, "areal_strain");
  switch (f->kind) {
  case VSC_PAPER_FIG_STRAIN_VOLTAGE: {
    const double period = vsc_config_period_s(&p->run[i0].cfg);
    paper_printf(&t, "case,%s,%s,%s,%s\n", col(VSC_GROUP_CYCLE, "cycle"), col(h, "time"), col(h, "voltage"),
                 col(h, "areal_strain"));
    for (int k = 0; k < 4 && f->cycles[k]; k++) {
      size_t a, b;
      if (vsc_result_history_cycle_rows(r0, period, f->cycles[k], &a, &b) != 0) {
        free(t.p);
        return vsc_error_set(err, VSC_EINVAL, "", "paper: %s: the history of %s has no cycle %d", f->name,
                             f->case_ids[0], f->cycles[k]);
      }
      for (size_t i = a; i <= b; i++) {
        paper_printf(&t, "%s,%d,%.17g,%.17g,%.17g\n", f->case_ids[0], f->cycles[k], d[i * cols + tcol],
                     d[i * cols + vcol], d[i * cols + ecol]);
      }
    }
    break;
  }
  case VSC_PAPER_FIG_STRAIN_TIME:
    paper_printf(&t, "case,%s,%s,%s\n", col(h, "time"), col(h, "voltage"), col(h, "areal_strain"));
    for (size_t i = 0; i < vsc_result_history_rows(r0); i++) {
      paper_printf(&t, "%s,%.17g,%.17g,%.17g\n", f->case_ids[0], d[i * cols + tcol], d[i * cols + vcol],
                   d[i * cols + ecol]);
    }
    break;
  case VSC_PAPER_FIG_MAXIMA:
    /* the case (its electrode, peak and ramp), then each cycle's and the
     * run's fields by their schema names */
    paper_printf(&t, "case,electrode,peak_V,ramp_V_per_s,%s,%s,%s,%s,%s\n", col(VSC_GROUP_CYCLE, "cycle"),
                 col(VSC_GROUP_CYCLE, "max_strain"), col(VSC_GROUP_CYCLE, "residual_strain"),
                 col(VSC_GROUP_SUMMARY, "steady_max_strain"), col(VSC_GROUP_SUMMARY, "steady_residual_strain"));
    for (int k = 0; k < VSC_PAPER_FIG_MAX_CASES && f->case_ids[k]; k++) {
      const vsc_paper_case *c = &paper_find_case(f->case_ids[k], NULL)->pub;
      const vsc_result *r = paper_history_of(p, c->id);
      vsc_summary sum;
      vsc_result_summary(r, &sum);
      for (int i = 0; i < vsc_result_n_cycles(r); i++) {
        const vsc_cycle *cy = vsc_result_cycle(r, i);
        paper_printf(&t, "%s,%s,%.17g,%.17g,%d", c->id, c->electrode, c->peak_V, c->ramp_V_per_s, cy->cycle);
        put(&t, VSC_GROUP_CYCLE, "max_strain", cy);
        put(&t, VSC_GROUP_CYCLE, "residual_strain", cy);
        put(&t, VSC_GROUP_SUMMARY, "steady_max_strain", &sum);
        put(&t, VSC_GROUP_SUMMARY, "steady_residual_strain", &sum);
        paper_putc(&t, '\n');
      }
    }
    break;
  default:
    break;
  }
  return paper_text_finish(&t, out, err);
}
